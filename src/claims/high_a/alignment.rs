//! `high-a/alignment` and `high-a/mismatch`: e₃ → ς m and the first-order mismatch x of (govguideo1).

use super::*;

/// `high-a/alignment` (sec-higha): e₃ = ς m + O(1/a). From Q(0) = I, after
/// the transient of [`transient::high_a`], the largest angle between e₃ and ς m
/// over one field period t_tr ≤ t ≤ t_tr + 2π/a is measured
/// (`largest_angle`: [`PERIOD_SAMPLES`] samples locate it, the angle's
/// critical point is then found by regula falsi); predicted 0, absolute
/// error O(1/a). The study's ψ = π − 0.5 has ς = −1 and starts 0.17 rad
/// from the repelling family (e₃(0) = d₃ is near +m on the paper's helix),
/// so the transient includes the escape.
///
/// The largest value over the whole period, not over the samples, is what
/// makes the measurement a property of the orbit alone: on the orbit the
/// motion repeats with the field's period up to an O(1/a³) slip, so the
/// largest angle over one period does not depend on where on the orbit the
/// period starts, while the largest of 32 samples at given times does (by
/// 1.8·10⁻⁴ of itself at a = 160 between two phases). From
/// [`MULTISCALE_A_MIN`] on, the averaged start of Newton's method therefore
/// needs only to lie inside its basin, as for the mismatch, and its
/// averaging ([`StartAveraging::ALIGNMENT`]) runs at
/// [`ALIGNMENT_START_TOL`](crate::tolerances::ALIGNMENT_START_TOL) with a
/// stencil of order 4, looser than the mismatch's, since the transient from
/// Q(0) = I (the escape included) is where the averaging spends its macro
/// steps.
pub struct Alignment;

pub(super) static ALIGN_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/alignment",
    label: "sec-higha",
    section: "4.2",
    statement: "after the transient e₃ = ς m + O(1/a), ς = sign cos ψ: ∠(e₃, ς m)·a → constant",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::InvA, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

/// ψ of the alignment study (ς = −1).
pub(super) const ALIGN_PSI: f64 = PI - 0.5;

impl Measure for Alignment {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let q0 = Mat3::identity(sim.prec());
        let t_tr = transient::high_a(d, pt.psi, &Vec3([0.0, 0.0, 1.0]));
        let target = d.beta[0].scale(&model.params.varsigma());
        let (samples, how) = orbit_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES, ALIGN_INFO.id, (pt.a >= MULTISCALE_A_MIN).then_some(StartAveraging::ALIGNMENT))?;
        let worst = largest_angle(sim, &model, &samples, &target)?;
        let w = worst.to_f64();
        Ok(Comparison::scalar(sim.num(0.0), worst).with_note(format!("{how}; a·angle = {:.5}", w * pt.a)))
    }
}

/// The largest angle between e₃ = Q e₃ and `target` over the field period
/// that `samples` (Q at t₀ + k·(2π/a)/n, k < n) cover, t₀ ≤ t ≤ t₀ + 2π/a.
/// The angle is largest where f = e₃·target is smallest (both are unit vectors); f′ = (w × e₃)·target
/// with w the angular velocity of (sysQ), exact at any state. Between two
/// samples where f′ goes from negative to positive, the minimum of f is the
/// root of f′, found by the Illinois variant of regula falsi (superlinear,
/// and the root stays bracketed), each iterate integrated afresh from the
/// sample before it at the working precision, until the iterates move by
/// less than √ε of the sample spacing (f is then within ε·f″ of its
/// minimum). The end of the period, Q(t₀ + 2π/a), is integrated from the
/// last sample. The result is the largest of the refined angles and of the
/// angles at the samples and the period's ends.
pub(super) fn largest_angle<R: SimReal>(sim: &Sim<R>, model: &Model<R>, samples: &[(R, Mat3<R>)], target: &Vec3<R>) -> Result<R, ClaimError> {
    let Some((t_last, q_last)) = samples.last() else {
        return Ok(sim.num(0.0));
    };
    let n = samples.len();
    let a = &model.params.a;
    let spacing = R::pi(sim.prec()) * &a.like(2.0) / &(a.clone() * &a.like(n as f64));
    let t_end = t_last.clone() + &spacing;
    let q_end = sim.run(model, q_last, t_last, &t_end, |_, _| {})?;
    let mut pts: Vec<(R, Mat3<R>)> = samples.to_vec();
    pts.push((t_end, q_end));
    let fp = |q: &Mat3<R>| model.w(&q.col(0), &q.col(2)).cross(&q.col(2)).dot(target);
    let mut worst = pts.iter().fold(sim.num(0.0), |m, (_, q)| m.max_of(angle(&q.col(2), target)));
    let zero = sim.num(0.0);
    let tol = spacing.clone() * &R::epsilon(sim.prec()).sqrt();
    for w in pts.windows(2) {
        let ((t0, q0), (t1, q1)) = (&w[0], &w[1]);
        let (mut lo, mut f_lo) = (t0.clone(), fp(q0));
        let (mut hi, mut f_hi) = (t1.clone(), fp(q1));
        if !(f_lo < zero && f_hi > zero) {
            continue;
        }
        let mut prev = lo.clone();
        let mut side = 0i8;
        let mut best = None;
        for _ in 0..100 {
            let c = (lo.clone() * &f_hi - &(hi.clone() * &f_lo)) / &(f_hi.clone() - &f_lo);
            let qc = sim.run(model, q0, t0, &c, |_, _| {})?;
            let fc = fp(&qc);
            let moved = (c.clone() - &prev).abs();
            prev = c.clone();
            best = Some(qc);
            if fc > zero {
                hi = c;
                f_hi = fc;
                if side == 1 {
                    f_lo = f_lo / &zero.like(2.0);
                }
                side = 1;
            } else if fc < zero {
                lo = c;
                f_lo = fc;
                if side == -1 {
                    f_hi = f_hi / &zero.like(2.0);
                }
                side = -1;
            } else {
                break;
            }
            if moved <= tol {
                break;
            }
        }
        if let Some(q) = best {
            worst = worst.max_of(angle(&q.col(2), target));
        }
    }
    Ok(worst)
}

/// `high-a/mismatch` (govguideo1): the equilibrium
/// x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾)/(σ₁σ₂ cos ψ cos ι) is the mismatch of
/// (expandc), cᵢ = fᵢ + ε x × fᵢ. Averaged over one field period, e₃ = c₃ +
/// O(ε²) (u⁽¹⁾ has zero mean), so x_meas = a f₃ × (ē₃ − f₃) = x + O(1/a).
/// From the family frame at τ = 0, after the transient; ē₃ by the uniform
/// rule with [`PERIOD_SAMPLES`] nodes; f at the τ of ē₁. Absolute error
/// O(1/a), as (expandc) states it (cᵢ = fᵢ + ε x × fᵢ + O(ε²)). A relative
/// norm was tried first and is wrong for this claim: on a nearly
/// axisymmetric body x nearly vanishes (|x| = 1.7·10⁻⁵ on the
/// near-degenerate ellipsoid), the O(1/a) term then dominates the measured
/// |x_meas| that a relative error divides by, and the relative error
/// flattens (0.83, 0.65, 0.44, 0.24 at a = 0.5…4) although the absolute error
/// falls as 1/a (3.5·10⁻⁵ … 4.2·10⁻⁶) — see `derivations/high-a.md`.
pub struct Mismatch;

pub(super) static MISMATCH_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/mismatch",
    label: "govguideo1",
    section: "4.2",
    statement: "the mismatch of cᵢ = fᵢ + ε x × fᵢ is x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾) / (σ₁σ₂ cos ψ cos ι): a f₃ × (ē₃ − f₃) = x + O(1/a)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::InvA, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

/// ψ of the mismatch study: |x| ∝ sin²ψ/|cos ψ| is 9·10⁻³ at ψ = 0.5 and
/// 4·10⁻² at ψ = 1 on the paper's helix, against an O(1/a) correction of
/// the same structure; ψ = 1 keeps the relaxation rate at 0.54 λ_min(A).
pub(super) const MISMATCH_PSI: f64 = 1.0;

impl Measure for Mismatch {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let p = &model.params;
        let q0 = q_on_family(d, p);
        let t_tr = transient::high_a(d, pt.psi, &Vec3(q0.col(2).to_f64()));
        let (s, how) = orbit_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES, MISMATCH_INFO.id, (pt.a >= MULTISCALE_A_MIN).then_some(StartAveraging::STANDARD))?;
        let es: Vec<Mat3<R>> = s.iter().map(|(t, q)| lab_frame(q, &p.a, t)).collect();
        let e1 = mean(&es.iter().map(|e| e.col(0)).collect::<Vec<_>>());
        let e3 = mean(&es.iter().map(|e| e.col(2)).collect::<Vec<_>>());
        let tau = e1.dot(&d.beta[2]).atan2(&e1.dot(&d.beta[1]));
        let f = f_frame(d, &tau, &p.varsigma());
        let x_meas = f[2].cross(&e3.sub(&f[2])).scale(&p.a);
        let g2 = g2_printed(&d.p, p, &f);
        let x = x_printed(d, p, &f, &g2);
        Ok(Comparison::vector(x.0.to_vec(), x_meas.0.to_vec()).with_note(format!("{how}, τ = {:.4}", tau.to_f64())))
    }
}
