//! Claims of appendix A: the second-order expansion of a curve in SO(3).
//!
//! For a smooth curve ε ↦ R(ε) = \[e₁ e₂ e₃\] in SO(3), the appendix defines
//! u(ε) by \[u×\] = R′Rᵀ (R ex 1st order), expands u = u⁽¹⁾ + 2ε u⁽²⁾ + O(ε²),
//! and concludes (app-exp SO3)
//!
//! $$ e_i = e_i^{(0)} + ε\\, u^{(1)}×e_i^{(0)} + ε^2 \\big(u^{(2)}×e_i^{(0)} + \\tfrac12 u^{(1)}×(u^{(1)}×e_i^{(0)})\\big) + O(ε^3). $$
//!
//! Between the two it prints the matrix form
//! R = R⁽⁰⁾ + ε\[u⁽¹⁾×\]R⁽⁰⁾ + ε²\[u⁽²⁾×\]R⁽⁰⁾ + O(ε³), which drops the
//! ½\[u⁽¹⁾×\]²R⁽⁰⁾ its own previous line (R⁽²⁾ = \[u⁽²⁾×\]R⁽⁰⁾ + ½\[u⁽¹⁾×\]²R⁽⁰⁾)
//! contains. Both are encoded as printed (`so3/expansion`,
//! `so3/expansion-matrix-form`), and the matrix form with the term restored
//! as `so3/expansion-matrix-form/corrected` (derivation in
//! `derivations/so3.md`).
//!
//! # How it is checked
//! The curves are products of exponentials,
//! R(ε) = Π_k exp(\[ε v₁ₖ + ε² v₂ₖ + ε³ v₃ₖ\]×) R₀, with random vₖ and R₀ from
//! a fixed seed ([`Curve::random`]). u⁽¹⁾ and u⁽²⁾ are obtained *as the
//! appendix defines them*: the Taylor coefficients R⁽¹⁾ = R′(0),
//! R⁽²⁾ = ½R″(0) are computed exactly by truncated power-series arithmetic
//! ([`Curve::jet`]), then u⁽¹⁾ = u(0) = vee(R′Rᵀ)(0) and
//! u⁽²⁾ = ½u′(0) = ½ vee(R″Rᵀ + R′R′ᵀ)(0) (the derivative of R′Rᵀ). The
//! residual ‖R(ε) − expansion‖ is measured at ε = 10⁻¹ … 10⁻¹⁰ at 256 bits
//! (R(ε) by Rodrigues' formula), where an O(ε³) residual of 10⁻³⁰ is still
//! 10⁴⁷ times the rounding error, and its order is fitted by the engine.

use super::table::{Design, Param, Row};
use super::regime::{OutOfRegime, Regime};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Comparison};
use crate::error::ClaimError;
pub use crate::paper::so3::Variant;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::Swimmer;
use crate::swimmer::random::SplitMix64;

/// All claims of appendix A.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        Expansion { variant: Variant::FrameForm }.row(),
        Expansion { variant: Variant::MatrixFormPrinted }.row(),
        Expansion { variant: Variant::MatrixFormCorrected }.row(),
    ]
}

/// One factor exp(\[ε v₁ + ε² v₂ + ε³ v₃\]×) of a curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor<R> {
    /// v₁, v₂, v₃.
    pub v: [Vec3<R>; 3],
}

/// A smooth curve ε ↦ R(ε) = F₁(ε) F₂(ε) ⋯ F_n(ε) R₀ in SO(3).
#[derive(Clone, Debug, PartialEq)]
pub struct Curve<R> {
    /// The factors, left to right.
    pub factors: Vec<Factor<R>>,
    /// R₀ = R(0).
    pub r0: Mat3<R>,
}

/// vee of the skew part: S ↦ ½(S₃₂ − S₂₃, S₁₃ − S₃₁, S₂₁ − S₁₂), so that
/// vee(\[u×\]) = u.
pub fn vee<R: Real>(s: &Mat3<R>) -> Vec3<R> {
    let m = &s.0;
    let half = m[0][0].like(0.5);
    Vec3::new(
        (m[2][1].clone() - &m[1][2]) * &half,
        (m[0][2].clone() - &m[2][0]) * &half,
        (m[1][0].clone() - &m[0][1]) * &half,
    )
}

/// A matrix-valued power series truncated after ε²: (J₀, J₁, J₂).
type Jet<R> = [Mat3<R>; 3];

fn jet_mul<R: Real>(a: &Jet<R>, b: &Jet<R>) -> Jet<R> {
    [
        a[0].mul_mat(&b[0]),
        a[0].mul_mat(&b[1]).add(&a[1].mul_mat(&b[0])),
        a[0].mul_mat(&b[2]).add(&a[1].mul_mat(&b[1])).add(&a[2].mul_mat(&b[0])),
    ]
}

impl<R: Real> Curve<R> {
    /// A random curve of `n_factors` factors (seeded, so the same seed gives
    /// the same curve at every precision): components of vⱼₖ uniform in
    /// \[−1, 1\], R₀ uniform on SO(3) (its quaternion drawn in f64, the
    /// rotation computed at `prec`). The f64 draws are exact at any
    /// precision.
    pub fn random(seed: u64, n_factors: usize, prec: u32) -> Self {
        let mut rng = SplitMix64::new(seed);
        let vec = |rng: &mut SplitMix64| {
            let v = [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)];
            Vec3::from_f64(v, prec)
        };
        let factors = (0..n_factors.max(1)).map(|_| Factor { v: [vec(&mut rng), vec(&mut rng), vec(&mut rng)] }).collect();
        // R₀ from a unit quaternion at the working precision, so that it is
        // orthogonal to that precision (an f64 rotation is only to 10⁻¹⁶)
        let q = rng.quaternion().map(|x| R::from_f64(x, prec));
        let r0 = crate::dynamics::quat_to_rotation(&q);
        Curve { factors, r0 }
    }

    /// R(ε), by Rodrigues' formula for each factor.
    pub fn eval(&self, eps: &R) -> Mat3<R> {
        let e2 = eps.sqr();
        let e3 = e2.clone() * eps;
        let mut r = Mat3::identity(eps.prec());
        for f in &self.factors {
            let x = f.v[0].scale(eps).add(&f.v[1].scale(&e2)).add(&f.v[2].scale(&e3));
            r = r.mul_mat(&Mat3::exp_so3(&x));
        }
        r.mul_mat(&self.r0)
    }

    /// The Taylor coefficients (R⁽⁰⁾, R⁽¹⁾ = R′(0), R⁽²⁾ = ½R″(0)), exact:
    /// exp(εX₁ + ε²X₂ + …) = I + εX₁ + ε²(X₂ + ½X₁²) + O(ε³), multiplied as
    /// truncated series.
    pub fn jet(&self) -> Jet<R> {
        let prec = self.r0.prec();
        let half = R::from_f64(0.5, prec);
        let mut acc: Jet<R> = [Mat3::identity(prec), Mat3::zeros(prec), Mat3::zeros(prec)];
        for f in &self.factors {
            let x1 = f.v[0].cross_matrix();
            let x2 = f.v[1].cross_matrix();
            let e: Jet<R> = [Mat3::identity(prec), x1.clone(), x2.add(&x1.mul_mat(&x1).scale(&half))];
            acc = jet_mul(&acc, &e);
        }
        let z = Mat3::zeros(prec);
        jet_mul(&acc, &[self.r0.clone(), z.clone(), z])
    }

    /// u⁽¹⁾ and u⁽²⁾ as the appendix defines them: \[u×\] = R′Rᵀ,
    /// u = u⁽¹⁾ + 2ε u⁽²⁾ + O(ε²). With the jet, u(0) = vee(R⁽¹⁾R⁽⁰⁾ᵀ) and
    /// u′(0) = vee(R″(0)R⁽⁰⁾ᵀ + R′(0)R′(0)ᵀ) = vee(2R⁽²⁾R⁽⁰⁾ᵀ + R⁽¹⁾R⁽¹⁾ᵀ).
    /// Also returns the largest entry of the symmetric parts of R′Rᵀ and of
    /// its derivative at 0, which vanish on SO(3) (a check of the jet).
    pub fn u1_u2(&self) -> (Vec3<R>, Vec3<R>, R) {
        let [r0, r1, r2] = self.jet();
        let two = r0.0[0][0].like(2.0);
        let s1 = r1.mul_mat(&r0.transpose());
        let s2 = r2.mul_mat(&r0.transpose()).scale(&two).add(&r1.mul_mat(&r1.transpose()));
        let sym = |s: &Mat3<R>| s.add(&s.transpose()).max_abs();
        let defect = sym(&s1).max_of(sym(&s2));
        (vee(&s1), vee(&s2).scale(&two.like(0.5)), defect)
    }

    /// The expansion of `variant` at ε ([`crate::paper::so3::expansion`]).
    pub fn expansion(&self, variant: Variant, eps: &R) -> Mat3<R> {
        let (u1, u2, _) = self.u1_u2();
        crate::paper::so3::expansion(variant, &self.r0, &u1, &u2, eps)
    }

    /// ‖R(ε) − expansion‖ (largest entry).
    pub fn residual(&self, variant: Variant, eps: &R) -> R {
        self.eval(eps).sub(&self.expansion(variant, eps)).max_abs()
    }
}

/// The curves of the claims: single exponentials and products of two and
/// three, from fixed seeds.
pub fn claim_curves<R: Real>(prec: u32) -> Vec<Curve<R>> {
    [(11u64, 1usize), (12, 1), (21, 2), (31, 3)].iter().map(|&(s, n)| Curve::random(s, n, prec)).collect()
}

/// The ε of the study: 10⁻¹ … 10⁻¹⁰ (quick: every other decade).
pub fn study_eps(quick: bool) -> Vec<f64> {
    let step = if quick { 2 } else { 1 };
    (1..=10).step_by(step).map(|k| 10f64.powi(-k)).collect()
}

/// `so3/expansion` and the matrix forms (app-exp SO3, R ex 1st order, ex
/// 2nd order); the variant decides which (see [`Variant`]). Measured: the
/// entries of R(ε) for each curve of [`claim_curves`]; predicted: the same
/// entries of the expansion; absolute error O(ε³) claimed.
pub struct Expansion {
    /// Which form.
    pub variant: Variant,
}

static FRAME_INFO: ClaimInfo = ClaimInfo {
    id: "so3/expansion",
    label: "app-exp SO3, R ex 1st order, ex 2nd order",
    section: "appendix A",
    statement: "eᵢ = eᵢ⁽⁰⁾ + ε u⁽¹⁾×eᵢ⁽⁰⁾ + ε²(u⁽²⁾×eᵢ⁽⁰⁾ + ½u⁽¹⁾×(u⁽¹⁾×eᵢ⁽⁰⁾)) + O(ε³) for any smooth curve in SO(3), [u×] = R′Rᵀ = [(u⁽¹⁾ + 2εu⁽²⁾ + …)×]",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::Eps, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

static MATRIX_INFO: ClaimInfo = ClaimInfo {
    id: "so3/expansion-matrix-form",
    label: "app-exp SO3 (R approx)",
    section: "appendix A",
    statement: "R = R⁽⁰⁾ + ε[u⁽¹⁾×]R⁽⁰⁾ + ε²[u⁽²⁾×]R⁽⁰⁾ + O(ε³) (the matrix form as printed)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::Eps, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

static MATRIX_CORR_INFO: ClaimInfo = ClaimInfo {
    id: "so3/expansion-matrix-form/corrected",
    label: "app-exp SO3 (R approx)",
    section: "appendix A",
    statement: "R = R⁽⁰⁾ + ε[u⁽¹⁾×]R⁽⁰⁾ + ε²([u⁽²⁾×] + ½[u⁽¹⁾×]²)R⁽⁰⁾ + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::Eps, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("so3/expansion-matrix-form"),
};

impl Measure for Expansion {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let eps = sim.num(pt.eps.unwrap_or(1e-3));
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut defect = eps.zero_like();
        for c in claim_curves::<R>(sim.prec()) {
            let r = c.eval(&eps);
            let e = c.expansion(self.variant, &eps);
            defect = defect.max_of(c.u1_u2().2);
            for i in 0..3 {
                pred.extend(e.0[i].iter().cloned());
                meas.extend(r.0[i].iter().cloned());
            }
        }
        Ok(Comparison::vector(pred, meas).with_note(format!(
            "4 random curves (1, 1, 2, 3 factors); symmetric part of R′Rᵀ and its derivative at 0: {:.1e}",
            defect.to_f64()
        )))
    }
}

impl Variant {
    /// The claim on this form.
    pub fn info(self) -> &'static ClaimInfo {
        match self {
            Variant::FrameForm => &FRAME_INFO,
            Variant::MatrixFormPrinted => &MATRIX_INFO,
            Variant::MatrixFormCorrected => &MATRIX_CORR_INFO,
        }
    }
}

/// The expansion parameter given, in (0, 0.5].
fn eps_given(_sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    match pt.eps {
        Some(e) if e > 0.0 && e <= 0.5 => Ok(()),
        _ => Err(OutOfRegime::ParameterRange { hint: "give the expansion parameter as --eps in (0, 0.5]".into() }),
    }
}

impl Expansion {
    /// The claim's row: ε of [`study_eps`] at a = 1, ψ = 1; a local check at
    /// ε uses ε, ε/10, … ε/10⁴ (the default doubling would leave the regime
    /// for ε near 0.5 and resolve less). 256 bits only: the residual at
    /// ε = 10⁻¹⁰ is 10⁻³⁰, out of reach of f64.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::with_local(
            |_, quick| study_eps(quick).into_iter().map(|e| Point::with_eps(1.0, 1.0, e)).collect(),
            |_, pt| {
                let e = pt.eps.unwrap_or(1e-3);
                [1.0, 0.1, 0.01, 1e-3, 1e-4].iter().map(|f| Point::with_eps(pt.a, pt.psi, e * f)).collect()
            },
        );
        let rungs = Rungs::new(Rung::Mpfr256, Rung::Mpfr256);
        Row::new(self.variant.info(), Regime::Custom(eps_given), Param::OwnEps, design, rungs, self).boxed()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fit::power_law;
    use crate::real::Mpfr;

    fn order(c: &Curve<Mpfr>, v: Variant) -> f64 {
        let eps = study_eps(false);
        let res: Vec<f64> = eps.iter().map(|&e| c.residual(v, &Mpfr::from_f64(e, 256)).to_f64()).collect();
        power_law(&eps, &res).unwrap().order
    }

    #[test]
    fn u1_u2_of_a_single_exponential_are_v1_v2() {
        // exp(A(ε)), A = εV₁ + ε²V₂ + …: R′Rᵀ = dexp_A(A′) = A′ + ½[A, A′] + …,
        // so u = v₁ + 2εv₂ + O(ε²)
        let c = Curve::<Mpfr>::random(5, 1, 256);
        let (u1, u2, defect) = c.u1_u2();
        assert!(u1.sub(&c.factors[0].v[0]).max_abs().to_f64() < 1e-70);
        assert!(u2.sub(&c.factors[0].v[1]).max_abs().to_f64() < 1e-70);
        assert!(defect.to_f64() < 1e-70);
    }

    #[test]
    fn u1_u2_of_a_product_follow_the_product_rule() {
        // exp(A)exp(B)R₀: u = u_A + exp(A) u_B, so u⁽¹⁾ = a₁ + b₁ and
        // u⁽²⁾ = a₂ + b₂ + ½ a₁ × b₁
        let c = Curve::<Mpfr>::random(6, 2, 256);
        let (u1, u2, _) = c.u1_u2();
        let [a, b] = [&c.factors[0].v, &c.factors[1].v];
        assert!(u1.sub(&a[0].add(&b[0])).max_abs().to_f64() < 1e-70);
        let half = Mpfr::from_f64(0.5, 256);
        let want = a[1].add(&b[1]).add(&a[0].cross(&b[0]).scale(&half));
        assert!(u2.sub(&want).max_abs().to_f64() < 1e-70);
    }

    #[test]
    fn frame_form_is_third_order_and_dropping_the_half_term_makes_it_second() {
        for (s, n) in [(1u64, 1usize), (2, 2), (3, 3)] {
            let c = Curve::<Mpfr>::random(s, n, 256);
            let q = order(&c, Variant::FrameForm);
            assert!((q - 3.0).abs() < 0.1, "frame form order {q}");
            let q = order(&c, Variant::MatrixFormCorrected);
            assert!((q - 3.0).abs() < 0.1, "corrected matrix form order {q}");
            let q = order(&c, Variant::MatrixFormPrinted);
            assert!((q - 2.0).abs() < 0.1, "printed matrix form order {q}");
        }
    }

    #[test]
    fn the_claims_verdicts() {
        let sw = Swimmer::paper_helix();
        for (variant, want) in [
            (Variant::FrameForm, crate::claims::engine::Verdict::Confirmed),
            (Variant::MatrixFormPrinted, crate::claims::engine::Verdict::Refuted),
            (Variant::MatrixFormCorrected, crate::claims::engine::Verdict::Confirmed),
        ] {
            let r = crate::claims::engine::study(Expansion { variant }.row().as_ref(), &sw, true).unwrap();
            assert_eq!(r.verdict, want, "{variant:?}: {}", r.reason);
        }
    }
}
