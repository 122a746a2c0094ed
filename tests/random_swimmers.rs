//! Property tests over random swimmers for the algebraic claims of section 2.

mod common;

use magswim::claims::model::{iota_zeta_residuals, svd_residuals};
use magswim::real::{Mpfr, Real};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// `swimmer/svd-frames` in f64 on random swimmers, to 1e-12.
    #[test]
    fn svd_frames_hold_in_f64(sw in common::swimmer()) {
        for r in svd_residuals(&sw.d) {
            prop_assert!(r < 1e-12, "residual {r:e} for {:?}", sw.description);
        }
    }

    /// `swimmer/iota-zeta` in f64.
    #[test]
    fn iota_zeta_reconstruct_eta0(sw in common::swimmer()) {
        for r in iota_zeta_residuals(&sw.d) {
            prop_assert!(r < 1e-12, "residual {r:e}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// `swimmer/svd-frames` at 256 bits, to 1e-70 (the decimals of the
    /// swimmer are re-parsed at 256 bits).
    #[test]
    fn svd_frames_hold_in_mpfr(sw in common::swimmer()) {
        let d = sw.derived_at::<Mpfr>(256).unwrap();
        for r in svd_residuals(&d) {
            prop_assert!(r.to_f64() < 1e-70, "residual {:e}", r.to_f64());
        }
    }
}
