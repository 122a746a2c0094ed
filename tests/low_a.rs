//! Section 3 (small Mason number) as proof checks on the paper's helix: every
//! `low-a/*` claim's quick study, with the verdict the numbers give. A
//! printed claim the numbers refute is asserted refuted (and its correction
//! confirmed): a change of formula, integrator or swimmer that flips a
//! verdict fails here. See derivations/low-a.md.

use magswim::claims::engine::{ClaimResult, Verdict, check, study};
use magswim::claims::{Point, registry};
use magswim::swimmer::Swimmer;

fn run(id: &str) -> ClaimResult {
    let c = registry::find(id).unwrap_or_else(|| panic!("claim {id} is registered"));
    study(c.as_ref(), &Swimmer::paper_helix(), true).unwrap()
}

fn assert_verdict(id: &str, v: Verdict) -> ClaimResult {
    let r = run(id);
    assert_eq!(r.verdict, v, "{id}: {} — {:?}", r.reason, r.points.iter().map(|p| (&p.reason, p.rel_error)).collect::<Vec<_>>());
    r
}

#[test]
fn inner_alignment_is_first_order() {
    let r = assert_verdict("low-a/inner-alignment", Verdict::Confirmed);
    assert!((r.measured_order.unwrap() - 1.0).abs() < 0.2);
}

#[test]
fn pb1_is_first_order() {
    assert_verdict("low-a/pb1", Verdict::Confirmed);
}

#[test]
fn lambda_ode_is_first_order() {
    assert_verdict("low-a/lambda-ode", Verdict::Confirmed);
}

#[test]
fn regime_boundary_is_pi_over_two_plus_minus_iota() {
    assert_verdict("low-a/regime-boundary", Verdict::Confirmed);
}

/// The closing sentence of section 3 puts the boundary at ι and π − ι: the
/// classification at ψ = π/4 (between π/2 − ι = 0.443 and ι = 1.128 for the
/// paper helix) finds an equilibrium where it predicts a periodic orbit.
#[test]
fn the_closing_sentence_interval_is_refuted() {
    let r = assert_verdict("low-a/equilibrium-interval-iota", Verdict::Refuted);
    let p = r.points.iter().find(|p| (p.psi - std::f64::consts::FRAC_PI_4).abs() < 1e-12).unwrap();
    assert_eq!(p.labels.as_ref().unwrap(), &("periodic".to_string(), "equilibrium".to_string()));
}

#[test]
fn equilibria_and_their_stability() {
    assert_verdict("low-a/equilibrium", Verdict::Confirmed);
}

/// The period formula holds, and its error is in fact O(a²).
#[test]
fn period_formula_is_confirmed_at_second_order() {
    let r = assert_verdict("low-a/period", Verdict::Confirmed);
    let q = r.measured_order.unwrap();
    assert!(q > 1.8, "measured order {q}");
}

/// As printed, the period integral equals a positive closed form; for
/// ψ > π/2 + ι the integrand is negative. The sign-corrected identity holds
/// to 256 bits.
#[test]
fn period_integral_sign() {
    let r = assert_verdict("low-a/period-integral", Verdict::Refuted);
    for p in &r.points {
        let refuted = p.verdict == Verdict::Refuted;
        assert_eq!(refuted, p.psi > std::f64::consts::FRAC_PI_2, "ψ = {}", p.psi);
    }
    assert_verdict("low-a/period-integral/corrected", Verdict::Confirmed);
}

#[test]
fn infinite_period_grows_like_inverse_square_root() {
    let r = assert_verdict("low-a/infinite-period", Verdict::Confirmed);
    assert!((r.measured_order.unwrap() + 0.5).abs() < 0.1);
}

/// The quick sweep of section 6.3's bounds stays inside the ranges where
/// they hold; the full sweep (and `check` at a = 0.0159, ψ = 2.80) finds the
/// bound 0.0198 exceeded near the right end of its stated range.
#[test]
fn paper_error_bounds() {
    assert_verdict("low-a/paper-error-bounds", Verdict::Confirmed);
    let c = registry::find("low-a/paper-error-bounds").unwrap();
    let r = check(c.as_ref(), &Swimmer::paper_helix(), &Point::new(0.0159, 2.80)).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    let m = r.points[0].measured[0];
    assert!((m - 0.0353).abs() < 5e-4, "relative error {m}");
}

/// A point outside the regime is inconclusive, not refuted.
#[test]
fn outside_the_regime_is_inconclusive() {
    let c = registry::find("low-a/period").unwrap();
    let r = check(c.as_ref(), &Swimmer::paper_helix(), &Point::new(0.5, 0.2)).unwrap();
    assert_eq!(r.verdict, Verdict::Inconclusive, "{}", r.reason);
}
