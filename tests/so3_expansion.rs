//! `so3/expansion` (appendix A) over random curves in SO(3): for
//! R(ε) = Π exp(\[ε v₁ + ε² v₂ + ε³ v₃\]×) R₀ with u⁽¹⁾, u⁽²⁾ obtained as the
//! appendix defines them (\[u×\] = R′Rᵀ, u = u⁽¹⁾ + 2εu⁽²⁾ + …, from the exact
//! Taylor coefficients of R), the residual of the second-order frame
//! expansion, fitted over ε = 10⁻¹ … 10⁻¹⁰ at 256 bits, has order 3; the
//! printed matrix form (which drops ½\[u⁽¹⁾×\]²R⁽⁰⁾) has order 2 whenever
//! u⁽¹⁾ ≠ 0, so the check can fail; restoring the term gives order 3.

use crate::common;

use magswim::claims::engine::{ExternalMeasurement, Verdict, judge_measurements};
use magswim::claims::so3::{Variant, study_eps};
use magswim::claims::{AsymptoticParam, ClaimKind, ErrorNorm};
use magswim::linalg::{Mat3, Vec3};
use magswim::real::{Mpfr, Real};
use proptest::prelude::*;

/// The residuals of `v` over the study's ε, judged by the engine's rule for
/// a claim of order `order` (the tail fit, the fixed slack, the noise limit:
/// the fit's standard error never widens the acceptance).
fn judged(c: &magswim::claims::so3::Curve<Mpfr>, v: Variant, order: f64) -> (Verdict, String) {
    let eps = study_eps(false);
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::Eps, order, norm: ErrorNorm::Absolute };
    let m: Vec<ExternalMeasurement> = eps
        .iter()
        .map(|&e| {
            let r = c.residual(v, &Mpfr::from_f64(e, 256)).to_f64();
            ExternalMeasurement { a: 1.0, psi: 1.0, param: e, predicted: vec![r], measured: vec![0.0], integration_error: 0.0, source: "256 bits" }
        })
        .collect();
    let (verdict, reason, _) = judge_measurements(&kind, &m);
    (verdict, reason)
}

proptest! {
    #![proptest_config(common::seeded(48, "so3_expansion/1"))]

    #[test]
    fn second_order_expansion_has_a_third_order_residual(data in common::so3_curve()) {
        let c = common::curve_at::<Mpfr>(&data, 256);
        let (u1, _, defect) = c.u1_u2();
        // R′Rᵀ is skew at ε = 0 (and so is its derivative): the jet is on SO(3)
        prop_assert!(defect.to_f64() < 1e-70, "defect {:e}", defect.to_f64());
        let (v, why) = judged(&c, Variant::FrameForm, 3.0);
        prop_assert_eq!(v, Verdict::Confirmed, "frame form: {} for {:?}", why, data);
        let (v, why) = judged(&c, Variant::MatrixFormCorrected, 3.0);
        prop_assert_eq!(v, Verdict::Confirmed, "corrected matrix form: {} for {:?}", why, data);
        // the printed matrix form: its ε² term misses ½[u⁽¹⁾×]²R₀, of size
        // ~|u⁽¹⁾|²/2, so its residual is O(ε²) (not better) when u⁽¹⁾ ≠ 0:
        // refuted at order 3, confirmed at order 2
        if u1.norm().to_f64() > 0.05 {
            let (v, why) = judged(&c, Variant::MatrixFormPrinted, 3.0);
            prop_assert_eq!(v, Verdict::Refuted, "printed matrix form: {} for {:?}", why, data);
            let (v, why) = judged(&c, Variant::MatrixFormPrinted, 2.0);
            prop_assert_eq!(v, Verdict::Confirmed, "printed matrix form at order 2: {} for {:?}", why, data);
        }
    }
}

/// The small-angle branch of the SO(3) exponential (the series for
/// sin θ/θ and (1 − cos θ)/θ² below θ = ε^(1/4)) against the closed form at
/// 512 bits, in f64 and at 256 bits, at angles from just below the switch
/// down to 10⁻³⁰⁰, and just above it: within 4 ulps of the entries' scale
/// (the branch's truncation error θ⁶/5040 is far below an ulp there).
#[test]
fn the_small_angle_exponential_is_exact_to_the_working_precision() {
    let axis = [0.48, -0.6, 0.64];
    let reference = |theta: f64| -> Mat3<Mpfr> {
        // at 512 bits the switch is at 2^(−128) ≈ 3·10⁻³⁹: angles above it
        // take the closed form
        let v = Vec3::from_f64([axis[0] * theta, axis[1] * theta, axis[2] * theta], 512);
        Mat3::exp_so3(&v)
    };
    // the switch of the f64 branch: ε^(1/4) = 2⁻¹³
    let switch_f64 = f64::EPSILON.sqrt().sqrt();
    for theta in [switch_f64 * 0.999, switch_f64 * 1.001, 1e-5, 2e-9, 1e-12, 1e-20, 1e-30] {
        let v = Vec3([axis[0] * theta, axis[1] * theta, axis[2] * theta]);
        let m = Mat3::exp_so3(&v);
        let r = reference(theta);
        for i in 0..3 {
            for j in 0..3 {
                let d = (m.0[i][j] - r.0[i][j].to_f64()).abs();
                assert!(d <= 4.0 * f64::EPSILON, "θ = {theta:e}: entry ({i},{j}) off by {d:e}");
                // the off-diagonal entries are ~θ: on the series branch
                // they are accurate relative to their size too (above the
                // switch the closed form's 1 − cos θ cancels: ~ε/θ relative)
                if i != j && theta < switch_f64 {
                    let rel = d / r.0[i][j].to_f64().abs();
                    assert!(rel <= 8.0 * f64::EPSILON, "θ = {theta:e}: entry ({i},{j}) relative error {rel:e}");
                }
            }
        }
    }
    // at 256 bits the switch is at 2^(−64) ≈ 5.4·10⁻²⁰
    let eps256 = 2f64.powi(-255);
    for theta in [5.4e-20 * 0.99, 1e-25, 1e-35] {
        let v = Vec3::from_f64([axis[0] * theta, axis[1] * theta, axis[2] * theta], 256);
        let m = Mat3::<Mpfr>::exp_so3(&v);
        let r = reference(theta);
        for i in 0..3 {
            for j in 0..3 {
                let d = (m.0[i][j].clone() - &r.0[i][j]).abs().to_f64();
                assert!(d <= 4.0 * eps256, "θ = {theta:e} at 256 bits: entry ({i},{j}) off by {d:e}");
            }
        }
    }
}
