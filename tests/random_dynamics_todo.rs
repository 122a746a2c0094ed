//! TODO (lead, after merging the high-a and small-psi claims): quick
//! property versions of `high-a/drift-rate` and `small-psi/u1` over random
//! swimmers, like `low_a_period_converges_at_order_one` in
//! `tests/random_swimmers.rs`: draw a case with the crate's `HighA` /
//! `SmallPsi` (quickcheck) or `common::swimmer_wide()` (proptest), run the
//! claim's local study with `engine::run_points` on three points of its
//! asymptotic parameter, and require `Verdict::Confirmed`; 6–8 cases.

#[test]
#[ignore = "waits for the high-a / small-psi claims"]
fn high_a_drift_rate_on_random_swimmers() {
    // let r = run_points(&high_a::DriftRate, &sw, &[1/a, 1/(2a), 1/(4a)]) → Confirmed
    panic!("not connected yet: the claim high-a/drift-rate is in another branch");
}

#[test]
#[ignore = "waits for the high-a / small-psi claims"]
fn small_psi_u1_on_random_swimmers() {
    // let r = run_points(&small_psi::U1, &sw, &[ε, ε/2, ε/4]) → Confirmed
    panic!("not connected yet: the claim small-psi/u1 is in another branch");
}
