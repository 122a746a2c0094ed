//! `high-a/alignment` and `high-a/mismatch`: e₃ → ς m and the first-order mismatch x of (govguideo1).

use super::*;
use crate::multiscale::OrbitReading;

/// `high-a/alignment` (sec-higha): e₃ = ς m + O(1/a). From Q(0) = I, after
/// the transient of [`transient::high_a`], the largest angle between e₃ and ς m
/// over one field period ([`PERIOD_SAMPLES`] samples) is measured; predicted
/// 0, absolute error O(1/a). The study's ψ = π − 0.5 has ς = −1 and starts
/// 0.17 rad from the repelling family (e₃(0) = d₃ is near +m on the paper's
/// helix), so the transient includes the escape.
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
        let mut worst = sim.num(0.0);
        let (samples, how) = orbit_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES, ALIGN_INFO.id, (pt.a >= MULTISCALE_A_MIN).then_some(OrbitReading::Phase))?;
        for (_, q) in samples {
            worst = worst.max_of(angle(&q.col(2), &target));
        }
        let w = worst.to_f64();
        Ok(Comparison::scalar(sim.num(0.0), worst).with_note(format!("{how}; a·angle = {:.5}", w * pt.a)))
    }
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
        let (s, how) = orbit_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES, MISMATCH_INFO.id, (pt.a >= MULTISCALE_A_MIN).then_some(OrbitReading::Orbit))?;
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
