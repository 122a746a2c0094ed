//! Claims of section 4: asymptotic dynamics at large Mason number a.
//!
//! With $T = a t$ and $\varepsilon = 1/a$, (govhigha) is averaged by the
//! near-identity transformation
//!
//! $$e_i = c_i + \varepsilon\\, u^{(1)}\times c_i + \dots \qquad \text{(nearidentity)},$$
//!
//! which turns it into the guiding system (guide) for the frame $c_i$:
//!
//! $$\frac{dc_i}{dt} = \big(g^{(1)} + \varepsilon\\, g^{(2)}\big)\times c_i, \qquad g^{(1)} = -\cos\psi\\, P c_3 \qquad \text{(g1)},$$
//!
//! $$g^{(2)} = \tfrac12 \sin^2\psi\\, \big(P(c_1\times P c_2) + P(P c_1\times c_2) - P c_1\times P c_2\big) \qquad \text{(g2)},$$
//!
//! with $u^{(1)} = \sin\psi\\, (-\sin T\\, P c_1 + \cos T\\, P c_2)$ (u1). The guiding
//! system relaxes to $c_3 = \varsigma \beta_0$ ($\varsigma = \operatorname{sign}\cos\psi$),
//! where the frame drifts slowly about the average field: $e_3 = \varsigma m + O(1/a)$,
//! the mismatch $x$ of (govguideo1), and
//!
//! $$\dot\tau = -\varsigma\\, \frac{\sigma_1\sigma_2\sin^2\psi}{2 a\cos\iota} \qquad \text{(tau eq)}.$$
//!
//! # The claims
//! | id | kind | what is measured |
//! |---|---|---|
//! | `high-a/g1` | identity | ⟨−P B⋆⟩_T by an exact quadrature vs (g1) |
//! | `high-a/u1` | identity | ∂_T u⁽¹⁾ + P B⋆ + g⁽¹⁾ (spectral derivative), ⟨u⁽¹⁾⟩, periodicity |
//! | `high-a/g2` | identity | ⟨right side of (highaexp2)⟩_T vs (g2), and vs g⁽²⁾(f) on (fasbetas) |
//! | `high-a/x-equilibrium` | identity | the printed x vs the equilibrium of the x equations of (govguideo1) |
//! | `high-a/tau1` | identity | h(f₁)·f₂ at the printed x vs the printed τ̇⁽¹⁾ |
//! | `high-a/guiding-system` | exponent | max distance between (guide) and (govhigha) on t ≤ a/(σ₁σ₂), ∝ 1/a |
//! | `high-a/alignment` | asymptotic | angle(e₃, ς m) after the transient, O(1/a) |
//! | `high-a/mismatch` | asymptotic | a f₃ × (ē₃ − f₃) vs the printed x, absolute O(1/a) |
//! | `high-a/drift-rate` | asymptotic | fitted slope of τ(t) vs (tau eq), relative O(1/a) |
//!
//! The identity claims are algebra and are checked at 256 bits (the last
//! rung) at fixed-seed random frames, angles ψ and swimmers (the given
//! swimmer and two random ones); `tests/high_a.rs` adds proptest cases. The
//! averages over T are of trigonometric polynomials of degree ≤ 2 in T, and
//! the uniform rule with [`QUAD_NODES`] nodes is exact for degree ≤ 7, so the
//! quadrature adds nothing but rounding.
//!
//! # The regime of the dynamic claims
//! 1/a ≤ [`REGIME_FACTOR`](crate::tolerances::REGIME_FACTOR)·|cos ψ|/σ₁ (the expansion parameter is σ₁/a, and
//! the first-order mismatch x carries 1/cos ψ) and |cos ψ| ≥
//! [`HIGH_A_MIN_COS_PSI`](crate::tolerances::HIGH_A_MIN_COS_PSI). The studies use a = a₀·2ᵏ with a₀ = 25σ₁ rounded
//! to one significant digit (5 for the paper's helix): the problem is
//! invariant under P → λP, a → λa, t → t/λ, so a/σ₁ is what matters, and
//! the studies cost the same on every swimmer of the same σ₁/σ₂.
//! Derivation and findings: `derivations/high-a.md`.

use std::f64::consts::{PI, TAU};

use super::regime::Regime;
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, Comparison, ErrorNorm, FormulaUse, Measure, Point};
use super::power::UseRole;
use crate::dynamics::{Model, Params, lab_frame};
use crate::error::ClaimError;
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::{Stepper, integrate_to};
use crate::linalg::{Mat3, Vec3};
use crate::measure::averaging::*;
use crate::measure::cases::*;
use crate::measure::drift::*;
use crate::measure::guide::*;
use crate::measure::transient;
use crate::paper::high_a::*;
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::Swimmer;
use crate::multiscale::StartAveraging;
use crate::tolerances::{GUIDE_HORIZON, GUIDE_SAMPLES_PER_TURN, MULTISCALE_A_MIN};

mod algebra;
pub use algebra::*;
mod guiding;
pub use guiding::*;
mod alignment;
pub use alignment::*;
mod drift_rate;
pub use drift_rate::*;

/// All claims of section 4.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        Row::identity(&G1_INFO, G1).boxed(),
        Row::identity(&U1_INFO, U1).boxed(),
        Row::identity(&G2_INFO, G2).boxed(),
        guiding_system_with_g2_factor(1.0),
        // up to Taylor in f64: DOP853 at 10⁻¹² does not resolve the O(1/a)
        // error against its own 10⁻⁹ run beyond a ≈ 8a₀ (the transient spans
        // 10⁴–10⁵ field turns there); the Taylor rung does, at a cost ∝ a;
        // from a = 100 on the orbit is reached by averaging and Newton, and
        // the studies go on to a = 10³ and 10⁴
        Row::new(
            &ALIGN_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| with_far_as(study_grid_n(sw, quick, ALIGN_PSI, if quick { 6 } else { 7 }))),
            Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64),
            Alignment,
        )
        .with_rungs_from(MULTISCALE_A_MIN, ORBIT_NEWTON_RUNGS)
        .boxed(),
        Row::identity(&XEQ_INFO, XEquilibrium).boxed(),
        Row::new(
            &MISMATCH_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| with_far_as(study_grid_n(sw, quick, MISMATCH_PSI, if quick { 6 } else { 7 }))),
            Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64),
            Mismatch,
        )
        .with_rungs_from(MULTISCALE_A_MIN, ORBIT_NEWTON_RUNGS)
        .boxed(),
        Row::identity(&TAU1_INFO, Tau1).boxed(),
        // both signs of cos ψ in the quick study too: ς enters the drift rate
        Row::new(
            &DRIFT_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| {
                with_far_as(
                    DRIFT_PSIS
                        .iter()
                        .flat_map(|&psi| study_grid(sw, quick, psi).into_iter().filter(move |p| (p.psi - psi).abs() < 1e-15))
                        .collect(),
                )
            }),
            Rungs::new(Rung::Dop853Fine, Rung::Mpfr192),
            DriftRate,
        )
        .with_rungs_from(crate::tolerances::DRIFT_ORBIT_A_MIN, ORBIT_NEWTON_RUNGS)
        .boxed(),
    ]
}

// ------------------------------------------------------- the dynamic claims

/// The rungs of the measurements on the orbit by averaging and Newton's
/// method (from [`MULTISCALE_A_MIN`] on): 128 bits, checked at 192. In f64
/// the orbit is ill-conditioned there: the return map contracts by only
/// 1 − r·2π/a per field turn (r the relaxation rate), so Newton's stopping
/// residual 2·10⁻¹³ leaves the fixed point off by 2·10⁻¹³·a/(2πr), an error
/// every f64 rung shares, as they share the start. Measured on the triaxial
/// ellipsoid at a = 10⁴: the f64 mismatch 10⁻⁷ off the O(1/a) law while its
/// two f64 rungs agreed to 4·10⁻¹¹.
pub const ORBIT_NEWTON_RUNGS: Rungs = Rungs::new(Rung::Mpfr128, Rung::Mpfr192);

/// The a beyond a study grid ending at `last` where the drift rate is
/// measured at a cost independent of a ([`crate::multiscale`], above
/// [`crate::tolerances::MULTISCALE_A_MIN`]): 10², 10³, 10⁴ where they
/// exceed 2·`last`, else `last`·10 and `last`·100. There the printed rate's
/// error (O(1/a²), 10⁻⁷ … 10⁻¹¹ relative on the paper's helix) is smallest,
/// and a wrong constant or term shows most.
pub fn drift_far_as(last: f64) -> Vec<f64> {
    let v: Vec<f64> = [1e2, 1e3, 1e4].into_iter().filter(|&a| a > 2.0 * last).collect();
    if v.len() >= 2 { v } else { vec![10.0 * last, 100.0 * last] }
}

/// `points` with, for each ψ among them, the a of [`drift_far_as`] beyond
/// their largest a: measured on the orbit by averaging and Newton's method
/// ([`orbit_field_period`]), where the O(1/a) error is smallest and a wrong
/// constant or term shows most.
fn with_far_as(points: Vec<Point>) -> Vec<Point> {
    let mut psis: Vec<f64> = Vec::new();
    for p in &points {
        if !psis.iter().any(|q| (q - p.psi).abs() < 1e-15) {
            psis.push(p.psi);
        }
    }
    let mut out = Vec::with_capacity(points.len() + 2 * psis.len());
    for psi in psis {
        let grid: Vec<Point> = points.iter().filter(|p| (p.psi - psi).abs() < 1e-15).copied().collect();
        let last = grid.iter().map(|p| p.a).fold(0.0, f64::max);
        out.extend(grid);
        out.extend(drift_far_as(last).into_iter().map(|a| Point::new(a, psi)));
    }
    out
}

/// a₀ = 25σ₁ rounded to one significant digit: the first a of the studies
/// (5 for the paper's helix, whose σ₁ = 0.199).
pub fn study_a0(sw: &Swimmer) -> f64 {
    let x = 25.0 * sw.d.sigma1;
    let e = 10f64.powf(x.log10().floor());
    (x / e).round() * e
}

/// The points of a large-a study at ψ and π − ψ (the other sign of cos ψ):
/// the quick study a₀/2 … 4a₀, the full one a₀ … 8a₀,
/// four values each (the cost of a point of the drift rate grows like
/// a^1.7).
pub fn study_grid(sw: &Swimmer, quick: bool, psi: f64) -> Vec<Point> {
    study_grid_n(sw, quick, psi, 4)
}

/// As [`study_grid`] with `n` values of a per ψ, for the claims whose cost
/// grows only like a (one field period after an a-independent transient):
/// their O(1/a) error must fall below a wrong constant of 1 %, which takes
/// a up to 16a₀ (quick) and 64a₀ (full).
pub fn study_grid_n(sw: &Swimmer, quick: bool, psi: f64, n: usize) -> Vec<Point> {
    let a0 = study_a0(sw);
    // both signs of cos ψ in the quick study too: ς enters every large-a
    // formula, and a sign error in how it does shows on one side only
    let first = if quick { 0.5 * a0 } else { a0 };
    let psis = [psi, PI - psi];
    psis.into_iter().flat_map(|psi| (0..n).map(move |k| Point::new(first * 2f64.powi(k as i32), psi))).collect()
}

/// a₀·2ᵏ, k = 0 … n−1.
pub fn study_as(sw: &Swimmer, n: usize) -> Vec<f64> {
    let a0 = study_a0(sw);
    (0..n).map(|k| a0 * 2f64.powi(k as i32)).collect()
}

/// Q at t₁ + k·(2π/a)/n, k = 0 … n−1 (one field period), from Q(t₀) = q0,
/// t₀ ≤ t₁.
fn one_field_period<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q0: &Mat3<R>, t0: &R, t1: &R, n: usize) -> Result<TimedStates<R>, ClaimError> {
    let a = model.params.a.clone();
    let two_pi = R::pi(sim.prec()) * &a.like(2.0);
    let times: Vec<R> = (0..n).map(|k| t1.clone() + &(two_pi.clone() * &a.like(k as f64) / &(a.clone() * &a.like(n as f64)))).collect();
    let qs = sim.sample(model, q0, t0, &times)?;
    Ok(times.into_iter().zip(qs).collect())
}

/// States Q(t) with their times.
type TimedStates<R> = Vec<(R, Mat3<R>)>;

/// One field period of the orbit reached from Q(0) = q0 after the transient
/// to `t_tr` ([`PERIOD_SAMPLES`]-style: Q at t₀ + k·(2π/a)/n, k < n), and a
/// note saying how: integrated directly, or (`averaged`: how the transient
/// is averaged, the claims' choice from [`MULTISCALE_A_MIN`] on) by stroboscopic averaging and
/// Newton's method on the orbit at the working precision
/// ([`crate::multiscale::orbit_multiscale`]), at a cost independent of a
/// (the averaging ends at the last multiple of the field period before
/// `t_tr`, and the orbit is integrated from there to `t_tr`). Where on the
/// orbit the samples fall then follows the averaged start: the claims read
/// only what does not depend on it (a mean over the period, the largest
/// angle over the whole period).
fn orbit_field_period<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    q0: &Mat3<R>,
    t_tr: f64,
    n: usize,
    claim: &str,
    averaged: Option<StartAveraging>,
) -> Result<(TimedStates<R>, String), ClaimError> {
    let Some(how) = averaged else {
        return Ok((one_field_period(sim, model, q0, &sim.num(0.0), &sim.num(t_tr), n)?, format!("after t = {t_tr:.1}")));
    };
    // the averaging ends at the last multiple t₀ of the field period at or
    // before t_tr, so that the samples fall at the same times as the direct
    // ones
    let field_period = TAU / model.params.a.to_f64();
    let (t0, q, sam) = crate::multiscale::orbit_multiscale(sim, model, &Mat3(q0.to_f64()), t_tr - field_period, how, claim)?;
    let samples = one_field_period(sim, model, &q, &t0, &sim.num(t_tr).max_of(t0.clone()), n)?;
    let note = format!(
        "transient to t = {:.1} by {}, then the orbit by Newton's method",
        t0.to_f64(),
        crate::multiscale::transient_method(&sam)
    );
    Ok((samples, note))
}

/// The angle between two vectors, atan2(|u × v|, u·v).
fn angle<R: Real>(u: &Vec3<R>, v: &Vec3<R>) -> R {
    u.cross(v).norm().atan2(&u.dot(v))
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use crate::measure::transient::guide_relaxation_rate;
    use super::*;
    use crate::real::Mpfr;

    #[test]
    fn spectral_derivative_is_exact_up_to_degree_n_over_2_minus_1() {
        let n = 8;
        let t = nodes::<f64>(n, 53);
        let f = |t: f64, k: f64| Vec3([(k * t).sin(), (k * t).cos(), 0.3]);
        for k in [1.0, 2.0, 3.0] {
            let v: Vec<Vec3<f64>> = t.iter().map(|&tj| f(tj, k)).collect();
            for (tj, d) in t.iter().zip(spectral_derivative(&v)) {
                let exact = Vec3([k * (k * tj).cos(), -k * (k * tj).sin(), 0.0]);
                assert!(d.sub(&exact).max_abs() < 1e-13, "degree {k}");
            }
        }
        // degree 5 aliases to degree 3 on 8 nodes: the derivative is wrong
        let v: Vec<Vec3<f64>> = t.iter().map(|&tj| f(tj, 5.0)).collect();
        let worst = t.iter().zip(spectral_derivative(&v)).map(|(tj, d)| (d.0[0] - 5.0 * (5.0 * tj).cos()).abs()).fold(0.0, f64::max);
        assert!(worst > 1.0, "{worst}");
    }

    /// The central difference with step 1 in [`highaexp2_integrand`] equals
    /// the derivative because the printed u⁽¹⁾ is linear in the cⱼ: compare
    /// with a step of 10⁻²⁰ at 256 bits.
    #[test]
    fn the_directional_derivative_of_u1_is_exact() {
        let sw = Swimmer::paper_helix();
        let c = Case::new(sw.derived_at::<Mpfr>(256).unwrap(), 0.8, [0.2, 1.1, -0.4], 0.0).unwrap();
        let (pm, p) = (&c.d.p, &c.params);
        let g1 = g1_printed(pm, p, &c.c);
        let v: Frame<Mpfr> = [g1.cross(&c.c[0]), g1.cross(&c.c[1]), g1.cross(&c.c[2])];
        let t = Mpfr::from_f64(0.7, 256);
        let dir = |h: f64| {
            let h = Mpfr::from_f64(h, 256);
            let plus: Frame<Mpfr> = [c.c[0].axpy(&h, &v[0]), c.c[1].axpy(&h, &v[1]), c.c[2].axpy(&h, &v[2])];
            let minus: Frame<Mpfr> = [c.c[0].axpy(&-h.clone(), &v[0]), c.c[1].axpy(&-h.clone(), &v[1]), c.c[2].axpy(&-h.clone(), &v[2])];
            u1_printed(pm, p, &plus, &t).sub(&u1_printed(pm, p, &minus, &t)).scale(&(Mpfr::from_f64(0.5, 256) / &h))
        };
        // rounding in the small step costs ε|u|/h ≈ 10⁻⁷⁷/10⁻²⁰
        let d = dir(1.0).sub(&dir(1e-20)).max_abs().to_f64();
        assert!(d < 1e-50, "{d:e}");
    }

    /// The relaxation rate of the guiding system at c₃ = ςβ₀: the Jacobian of
    /// ċ₃ = −cos ψ (Pc₃) × c₃ on the plane ⊥ β₀, by central differences, has
    /// eigenvalues −|cos ψ| eig(A), on both sides of π/2.
    #[test]
    fn guide_relaxation_rate_is_cos_psi_times_the_eigenvalues_of_a() {
        let sw = Swimmer::paper_helix();
        let d = &sw.d;
        for psi in [0.5, 2.6] {
            let cp: f64 = psi.cos();
            let vs = cp.signum();
            let f = |c3: &Vec3<f64>| d.p.mul_vec(c3).cross(c3).scale(&(-cp));
            let base = d.beta[0].scale(&vs);
            let h = 1e-6;
            let mut j = [[0.0; 2]; 2];
            for (l, dir) in d.beta[1..].iter().enumerate() {
                let fp = f(&base.axpy(&h, dir));
                let fm = f(&base.axpy(&-h, dir));
                let df = fp.sub(&fm).scale(&(0.5 / h));
                for (k, bk) in d.beta[1..].iter().enumerate() {
                    j[k][l] = df.dot(bk);
                }
            }
            let tr = j[0][0] + j[1][1];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let disc = (tr * tr - 4.0 * det).max(0.0).sqrt();
            let slowest = -(tr + disc) / 2.0; // the eigenvalue closest to 0, negated
            let rate = guide_relaxation_rate(d, psi);
            assert!((slowest - rate).abs() < 1e-8, "ψ {psi}: {slowest} vs {rate}");
            assert!(tr < 0.0 && det > 0.0, "stable at c₃ = ςβ₀");
        }
    }

    /// τ of [`tau_lab`] advances by exactly α when the body turns by α about
    /// the lab axis, even with e₃ tilted away from β₀.
    #[test]
    fn tau_lab_is_exactly_the_rotation_about_the_lab_axis() {
        let sw = Swimmer::paper_helix();
        let e = Mat3::exp_so3(&Vec3([0.05, -0.03, 0.9]));
        let vs = 1.0;
        let t0 = tau_lab(&sw.d, &e, &vs);
        for alpha in [0.1, 1.0, -0.7] {
            let t1 = tau_lab(&sw.d, &e.mul_mat(&Mat3::rot3(&-alpha)), &vs);
            let dt = (t1 - t0 + PI).rem_euclid(TAU) - PI;
            assert!((dt + alpha).abs() < 1e-14, "α {alpha}: Δτ = {dt}");
        }
    }

    #[test]
    fn studies_start_at_a_5_for_the_paper_helix_and_respect_the_regime() {
        let sw = Swimmer::paper_helix();
        assert!((study_a0(&sw) - 5.0).abs() < 1e-12);
        assert!(crate::claims::regime::large_a(&sw, &Point::new(5.0, 0.5)).is_ok());
        assert!(crate::claims::regime::large_a(&sw, &Point::new(0.5, 0.5)).is_err());
        assert!(crate::claims::regime::large_a(&sw, &Point::new(50.0, FRAC_PI_2 + 0.05)).is_err());
        assert!(crate::claims::regime::large_a(&sw, &Point::new(50.0, f64::NAN)).is_err());
    }

    /// The period of the orbit sampled after the transient by averaging and
    /// Newton's method at 128 bits (what the claims measure from
    /// [`MULTISCALE_A_MIN`] on) agrees with direct integration in f64 where
    /// both are affordable (a = 160, the largest direct a of the full
    /// alignment and mismatch studies on the paper's helix). The largest
    /// angle over the period agrees to 10⁻⁶ of itself (measured: 1.8·10⁻⁸
    /// from Q(0) = I, the tail of the direct transient; the largest of the
    /// 32 samples is 1.9·10⁻⁴ below it) and a·ē₃ to 10⁻⁵ (measured 3·10⁻⁶
    /// and 6·10⁻¹⁰), against O(1/a) errors of 3·10⁻⁴ and 10⁻⁴. Neither
    /// reading depends on where on the orbit the period starts: with the
    /// Newton point labelled at the transient's end instead of the
    /// averaging's, the largest angle is the same to the last digit printed
    /// and a·ē₃ moves by 2·10⁻⁸. The averaged start itself in place of the
    /// Newton point (state error 1.8·10⁻⁶ at the tolerance of 10⁻⁶ once
    /// used for the alignment) moved the angle by 5.6·10⁻⁵ of itself and
    /// failed; at today's start (3·10⁻³) it is farther off
    /// (`the_alignment_is_the_same_from_either_averaged_start` measures it).
    #[test]
    fn orbit_by_averaging_and_newton_agrees_with_direct_integration() {
        let sw = Swimmer::paper_helix();
        let sim = Sim::<f64>::new(&sw, crate::sim::Accuracy::Dop853 { tol: 1e-12 }).unwrap();
        let s128 = Sim::<Mpfr>::new(&sw, crate::sim::Accuracy::Mpfr { bits: 128 }).unwrap();
        let a = 160.0;
        for (psi, family, start) in [(ALIGN_PSI, false, StartAveraging::ALIGNMENT), (MISMATCH_PSI, true, StartAveraging::STANDARD)] {
            let model = sim.model(a, psi).unwrap();
            let m128 = s128.model(a, psi).unwrap();
            let q0 = if family { q_on_family(&sim.d, &model.params) } else { Mat3::identity(53) };
            let t_tr = transient::high_a(&sim.d, psi, &Vec3(q0.col(2).0));
            let (direct, _) = orbit_field_period(&sim, &model, &q0, t_tr, PERIOD_SAMPLES, "test", None).unwrap();
            let q128 = Mat3::from_f64(q0.0, 128);
            let (multi128, note) = orbit_field_period(&s128, &m128, &q128, t_tr, PERIOD_SAMPLES, "test", Some(start)).unwrap();
            let multi: Vec<(f64, Mat3<f64>)> = multi128.iter().map(|(t, q)| (t.to_f64(), Mat3(q.to_f64()))).collect();
            let target = sim.d.beta[0].scale(&model.params.varsigma());
            let wd = largest_angle(&sim, &model, &direct, &target).unwrap();
            let wm = largest_angle(&s128, &m128, &multi128, &s128.d.beta[0].scale(&m128.params.varsigma())).unwrap().to_f64();
            let sampled = |s: &[(f64, Mat3<f64>)]| s.iter().map(|(_, q)| angle(&q.col(2), &target)).fold(0.0, f64::max);
            let mean_e3 = |s: &[(f64, Mat3<f64>)]| {
                let es: Vec<Vec3<f64>> = s.iter().map(|(t, q)| lab_frame(q, &a, t).col(2)).collect();
                mean(&es)
            };
            let de3 = mean_e3(&direct).sub(&mean_e3(&multi)).max_abs() * a;
            println!(
                "ψ = {psi}: largest angle direct {wd:.12e}, multiscale {wm:.12e} (over the samples {:.12e}, {:.12e}); a·|Δē₃| = {de3:.1e} ({note})",
                sampled(&direct),
                sampled(&multi)
            );
            assert!((wd - wm).abs() < 1e-6 * wd, "alignment {wd} vs {wm}");
            assert!(de3 < 1e-5, "mismatch {de3:e}");
        }
    }

    /// The alignment's averaged start ([`StartAveraging::ALIGNMENT`]) and
    /// the mismatch's tighter one ([`StartAveraging::STANDARD`]) lead
    /// Newton's method to the same orbit, and the largest angle over the
    /// field period is the same to 10⁻²⁵ of itself at 128 bits (measured
    /// 8·10⁻³³ and 1.1·10⁻³⁰), with fewer field turns integrated by the
    /// looser averaging (17 148 → 2 576 and 4 692 → 656). On the paper's
    /// helix at a = 10³ from Q(0) = I, both ψ of the study. The averaged
    /// start itself in place of the Newton point moves the angle by
    /// 5.5·10⁻³ and 1.3·10⁻³ of itself (the averaging's state error) and
    /// fails.
    #[test]
    fn the_alignment_is_the_same_from_either_averaged_start() {
        let sw = Swimmer::paper_helix();
        let s128 = Sim::<Mpfr>::new(&sw, crate::sim::Accuracy::Mpfr { bits: 128 }).unwrap();
        let a = 1e3;
        for psi in [ALIGN_PSI, PI - ALIGN_PSI] {
            let model = s128.model(a, psi).unwrap();
            let target = s128.d.beta[0].scale(&model.params.varsigma());
            let t_tr = transient::high_a(&sw.d, psi, &Vec3([0.0, 0.0, 1.0]));
            let run = |how: StartAveraging| {
                let (s, note) = orbit_field_period(&s128, &model, &Mat3::identity(128), t_tr, PERIOD_SAMPLES, "test", Some(how)).unwrap();
                (largest_angle(&s128, &model, &s, &target).unwrap(), note)
            };
            let ((tight, tight_note), (loose, loose_note)) = (run(StartAveraging::STANDARD), run(StartAveraging::ALIGNMENT));
            let rel = ((tight.clone() - &loose) / &tight).abs().to_f64();
            println!("ψ = {psi}: largest angle {} ({tight_note}), {} ({loose_note}): relative difference {rel:.1e}", tight.to_decimal(30), loose.to_decimal(30));
            assert!(rel < 1e-25, "{rel:.1e}");
            // the two averaging runs (those of `orbit_field_period`, which
            // ends them a field period before t_tr)
            let m64 = Model::new(Mat3(sw.d.p.to_f64()), Params::new(a, psi).unwrap());
            let average = |how: StartAveraging| {
                crate::multiscale::stroboscopic_state_with(&m64, &Mat3::identity(53), t_tr - TAU / a, how, &Default::default()).unwrap()
            };
            let (sam, tight_run) = (average(StartAveraging::ALIGNMENT), average(StartAveraging::STANDARD));
            assert!(sam.macro_steps < tight_run.macro_steps, "{} / {} macro steps", sam.macro_steps, tight_run.macro_steps);
            assert!(sam.micro_periods < tight_run.micro_periods, "{} / {} field turns", sam.micro_periods, tight_run.micro_periods);
            // the planted error: the averaged start read as the orbit
            let sim64 = Sim::<f64>::new(&sw, crate::sim::Accuracy::TaylorF64 { tol: 1e-15 }).unwrap();
            let m = sim64.model(a, psi).unwrap();
            let s = one_field_period(&sim64, &m, &sam.q, &sam.t, &sam.t, PERIOD_SAMPLES).unwrap();
            let unrefined = largest_angle(&sim64, &m, &s, &sim64.d.beta[0].scale(&m.params.varsigma())).unwrap();
            let off = (unrefined - tight.to_f64()).abs() / tight.to_f64();
            println!("  the averaged start read as the orbit: {off:.1e} of the angle");
            assert!(off > 1e-10, "{off:.1e}");
        }
    }

    /// The fixed cases are deterministic and cover both signs of cos ψ.
    #[test]
    fn fixed_cases_are_deterministic_and_two_sided() {
        let sw = Swimmer::paper_helix();
        let sim = Sim::<f64>::new(&sw, crate::sim::Accuracy::Dop853 { tol: 1e-9 }).unwrap();
        let a = cases(&sim, 0.7, 4, 2).unwrap();
        let b = cases(&sim, 0.7, 4, 2).unwrap();
        assert_eq!(a.len(), 8);
        for (x, y) in a.iter().zip(&b) {
            assert!(x.c[0].sub(&y.c[0]).max_abs() < 1e-300 && (x.tau - y.tau).abs() < 1e-300);
        }
        assert!(a.iter().any(|c| c.params.cos_psi > 0.0) && a.iter().any(|c| c.params.cos_psi < 0.0));
    }
}
