//! Quick property versions of the dynamic claims of sections 4 and 5 over
//! random swimmers: `high-a/drift-rate` and `small-psi/u1` run
//! their quick convergence study (the same points, rungs and verdict rules
//! as `magswim verify --quick`) on swimmers drawn by
//! `common::swimmer_wide()` (σ₂ ≥ 0.05, σ₁/σ₂ ≥ 1.05, every ι and ζ), and
//! must be `confirmed`. The low-a period is the third, in
//! `tests/random_swimmers.rs`. A failing case is a finding: proptest shrinks
//! it and writes it to `tests/random_dynamics.proptest-regressions`.

mod common;

use magswim::claims::engine::{Verdict, run_points};
use magswim::claims::registry;
use proptest::prelude::*;

fn claim(id: &str) -> Box<dyn magswim::claims::Claim> {
    registry::all().into_iter().find(|c| c.info().id == id).expect("a registered claim")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// `high-a/drift-rate` (tau eq): the slow rotation rate of the body
    /// about the average field is −ς σ₁σ₂ sin²ψ / (2 a cos ι) to O(1/a²)
    /// relative, measured by section sampling over a ∝ 2ᵏ · max(σ₁, 1).
    #[test]
    fn high_a_drift_rate_on_random_swimmers(sw in common::swimmer_wide()) {
        let c = claim("high-a/drift-rate");
        let r = run_points(c.as_ref(), &sw, &c.study_points(&sw, true)).unwrap();
        prop_assert_eq!(r.verdict, Verdict::Confirmed, "{} (order {:?}) for {:?}", r.reason, r.measured_order, sw);
    }

    /// `small-psi/u1` (smallpsi-u1): the printed first-order tilt u⁽¹⁾ of
    /// the body against the measured one, O(ε) relative, over the quick ε
    /// sweep at the largest a of the quick study.
    #[test]
    fn small_psi_u1_on_random_swimmers(sw in common::swimmer_wide()) {
        let c = claim("small-psi/u1");
        let r = run_points(c.as_ref(), &sw, &c.study_points(&sw, true)).unwrap();
        prop_assert_eq!(r.verdict, Verdict::Confirmed, "{} (order {:?}) for {:?}", r.reason, r.measured_order, sw);
    }
}
