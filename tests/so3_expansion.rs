//! `so3/expansion` (appendix A) over random curves in SO(3): for
//! R(ε) = Π exp(\[ε v₁ + ε² v₂ + ε³ v₃\]×) R₀ with u⁽¹⁾, u⁽²⁾ obtained as the
//! appendix defines them (\[u×\] = R′Rᵀ, u = u⁽¹⁾ + 2εu⁽²⁾ + …, from the exact
//! Taylor coefficients of R), the residual of the second-order frame
//! expansion, fitted over ε = 10⁻¹ … 10⁻¹⁰ at 256 bits, has order 3; the
//! printed matrix form (which drops ½\[u⁽¹⁾×\]²R⁽⁰⁾) has order 2 whenever
//! u⁽¹⁾ ≠ 0, so the check can fail; restoring the term gives order 3.

mod common;

use magswim::claims::so3::{Variant, study_eps};
use magswim::fit::power_law;
use magswim::real::{Mpfr, Real};
use magswim::tolerances::ORDER_SLACK;
use proptest::prelude::*;

fn fitted(c: &magswim::claims::so3::Curve<Mpfr>, v: Variant) -> (f64, f64) {
    let eps = study_eps(false);
    let res: Vec<f64> = eps.iter().map(|&e| c.residual(v, &Mpfr::from_f64(e, 256)).to_f64()).collect();
    let f = power_law(&eps, &res).expect("residuals are positive");
    (f.order, f.order_stderr)
}

proptest! {
    #![proptest_config(common::seeded(48, "so3_expansion/1"))]

    #[test]
    fn second_order_expansion_has_a_third_order_residual(data in common::so3_curve()) {
        let c = common::curve_at::<Mpfr>(&data, 256);
        let (u1, _, defect) = c.u1_u2();
        // R′Rᵀ is skew at ε = 0 (and so is its derivative): the jet is on SO(3)
        prop_assert!(defect.to_f64() < 1e-70, "defect {:e}", defect.to_f64());
        let (q, s) = fitted(&c, Variant::FrameForm);
        prop_assert!(q >= 3.0 - ORDER_SLACK - 3.0 * s, "frame form: order {q} ± {s} for {data:?}");
        let (q, s) = fitted(&c, Variant::MatrixFormCorrected);
        prop_assert!(q >= 3.0 - ORDER_SLACK - 3.0 * s, "corrected matrix form: order {q} ± {s} for {data:?}");
        // the printed matrix form: its ε² term misses ½[u⁽¹⁾×]²R₀, of size
        // ~|u⁽¹⁾|²/2, so its residual is O(ε²) (not better) when u⁽¹⁾ ≠ 0
        if u1.norm().to_f64() > 0.05 {
            let (q, s) = fitted(&c, Variant::MatrixFormPrinted);
            prop_assert!((q - 2.0).abs() <= ORDER_SLACK + 3.0 * s, "printed matrix form: order {q} ± {s} for {data:?}");
        }
    }
}
