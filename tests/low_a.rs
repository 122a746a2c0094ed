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

/// The quick study classifies 10⁻⁵ either side of each boundary at
/// a = 10⁻⁶ σ₂ (from the equilibrium set; the boundary's O(a) shift is
/// 3·10⁻⁷ at most there) and 10⁻³ either side of π/2 ± ι at a = 3·10⁻⁴ σ₂
/// (by the long-time motion): a boundary misplaced by 2·10⁻⁵ either way is
/// refuted, on the paper's helix (whose shift is O(a²)), on `generic-body`
/// (O(a), 0.27 a/σ₂) and on the random swimmer (seed 2026, 947), whose ι is
/// 8·10⁻⁴ from π/4, and a misplacement by 2·10⁻³ too.
#[test]
fn a_boundary_misplaced_by_two_hundred_thousandths_is_refuted() {
    use magswim::claims::low_a::RegimeBoundary;
    let random = magswim::swimmer::random::InvariantSpec::nth(2026, 947).build().unwrap();
    for sw in [Swimmer::paper_helix(), magswim::swimmer::file::shipped("generic-body").unwrap(), random] {
        for shift in [0.0, 2e-5, -2e-5, 2e-3, -2e-3] {
            let c = RegimeBoundary { closing_sentence: false, iota_shift: shift }.row();
            let r = study(c.as_ref(), &sw, true).unwrap();
            let expected = if shift == 0.0 { Verdict::Confirmed } else { Verdict::Refuted };
            assert_eq!(r.verdict, expected, "ι {shift:+e} on {}: {}", sw.name, r.reason);
        }
    }
}

/// On the random swimmer (seed 2026, 947) ι = 0.78621 is 8.1·10⁻⁴ from
/// π/4, so the closing sentence's boundaries ι, π − ι and the true ones
/// π/2 ∓ ι are 1.6·10⁻³ apart: only the points near a boundary see the
/// difference (those 10⁻⁵ from it at a = 10⁻⁶ σ₂, and those 10⁻³ from
/// π/2 ∓ ι, 6.2·10⁻⁴ from ι), and they refute the closing sentence; each
/// point 10⁻⁵ from a boundary notes the change of class nearest to it,
/// bisected, at π/2 ∓ ι.
#[test]
fn the_closing_sentence_is_refuted_where_its_boundaries_are_a_thousandth_from_the_true_ones() {
    use magswim::claims::low_a::RegimeBoundary;
    let sw = magswim::swimmer::random::InvariantSpec::nth(2026, 947).build().unwrap();
    let iota = sw.d.iota;
    assert!((iota - std::f64::consts::FRAC_PI_4).abs() < 1e-3, "ι = {iota}");
    let r = study(RegimeBoundary { closing_sentence: true, iota_shift: 0.0 }.row().as_ref(), &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    let refuting: Vec<_> = r.points.iter().filter(|p| p.verdict == Verdict::Refuted).collect();
    let pi = std::f64::consts::PI;
    let near_iota = |p: &&&magswim::claims::results::PointResult| (p.psi - iota).abs().min((p.psi - (pi - iota)).abs()) < 2e-3;
    assert!(!refuting.is_empty() && refuting.iter().all(|p| near_iota(&p)), "{:?}", refuting.iter().map(|p| (p.a, p.psi)).collect::<Vec<_>>());
    // the bisected change nearest to a point beside ι is at π/2 − ι
    let beside = refuting.iter().find(|p| (p.psi - iota).abs() < 2e-5).expect("a refuting point beside ι");
    let note = beside.note.as_deref().unwrap();
    let at: f64 = note.split("the class changes at ψ = ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!((at - (std::f64::consts::FRAC_PI_2 - iota)).abs() < 1e-6, "{note}");
}

/// The closing sentence of section 3 puts the boundary at ι and π − ι: the
/// classification at ψ = π/4 (between π/2 − ι = 0.443 and ι = 1.128 for the
/// paper helix) finds an equilibrium where it predicts a periodic orbit.
#[test]
fn the_closing_sentence_interval_is_refuted() {
    let r = assert_verdict("low-a/equilibrium-interval-iota", Verdict::Refuted);
    let p = r.points.iter().find(|p| (p.psi - std::f64::consts::FRAC_PI_4).abs() < 1e-12).unwrap();
    assert_eq!(p.labels.as_ref().unwrap(), &magswim::claims::Labels::new("periodic", magswim::claims::Observed::Label("equilibrium".into())));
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
    // the claimed exponent −1/2 shifted by ±0.1 is refuted by the same
    // measurements (and by less: the power of the study)
    let shift = r.power.as_ref().and_then(|p| p.smallest_exponent_shift_detected);
    assert!(shift.is_some_and(|d| d <= 0.1), "exponent shift detected {shift:?}: {}", r.reason);
}

/// The sweep of section 6.3's bounds, quick and full, samples each range
/// from its end at the regime boundary (where the error is largest): both
/// find the bounds 0.0198 (a = 0.0159) and 0.0291 (a = 0.0208) exceeded at
/// the start of their right ranges, the others hold; `check` at a = 0.0159,
/// ψ = 2.80 refutes it too.
#[test]
fn paper_error_bounds() {
    let r = assert_verdict("low-a/paper-error-bounds", Verdict::Refuted);
    let refuting: Vec<(f64, f64)> = r.points.iter().filter(|p| p.verdict == Verdict::Refuted).map(|p| (p.a, p.psi)).collect();
    assert!(!refuting.is_empty() && refuting.iter().all(|(a, psi)| (*a == 0.0159 || *a == 0.0208) && *psi > 2.7), "{refuting:?}");
    let full = study(registry::find("low-a/paper-error-bounds").unwrap().as_ref(), &Swimmer::paper_helix(), false).unwrap();
    assert_eq!(full.verdict, Verdict::Refuted, "{}", full.reason);
    let c = registry::find("low-a/paper-error-bounds").unwrap();
    let r = check(c.as_ref(), &Swimmer::paper_helix(), &Point::new(0.0159, 2.80)).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    let m = r.points[0].measured[0];
    assert!((m - 0.0353).abs() < 5e-4, "relative error {m}");
}

/// A point outside the regime is not applicable, neither refuted nor
/// confirmed; a claim about the paper's helix does not apply to another
/// swimmer.
#[test]
fn outside_the_regime_is_not_applicable() {
    let c = registry::find("low-a/period").unwrap();
    let r = check(c.as_ref(), &Swimmer::paper_helix(), &Point::new(0.5, 0.2)).unwrap();
    assert_eq!(r.verdict, Verdict::NotApplicable, "{}", r.reason);
    let other = magswim::swimmer::file::shipped("generic-body").unwrap();
    let c = registry::find("low-a/paper-error-bounds").unwrap();
    assert_eq!(study(c.as_ref(), &other, true).unwrap().verdict, Verdict::NotApplicable);
}

/// Every rung measures the same quantity: the claims that sample the motion
/// at given times after the inner layer (`inner-alignment`, `pb1`,
/// `lambda-ode`) wait the same transient at every precision, so their f64
/// and 128-bit measurements differ by the integration error only. With a
/// transient that depends on the working precision the two rungs sample
/// times about 10³ apart on the paper helix, and P(B − β₀)/a moves by O(1)
/// between them at a = 10⁻³: the comparison of rungs, the engine's
/// integration error, would be the motion along the orbit.
#[test]
fn f64_and_mpfr_rungs_sample_the_same_times() {
    use magswim::sim::Accuracy;
    let sw = Swimmer::paper_helix();
    let pt = Point::new(1e-3, 0.2);
    for id in ["low-a/inner-alignment", "low-a/pb1", "low-a/lambda-ode"] {
        let c = registry::find(id).unwrap();
        let lo = c.measure_at(&sw, &pt, Accuracy::TaylorF64 { tol: 1e-15 }).unwrap();
        let hi = c.measure_at(&sw, &pt, Accuracy::Mpfr { bits: 128 }).unwrap();
        assert_eq!(lo.measured.len(), hi.measured.len(), "{id}");
        let diff = lo.measured.iter().zip(&hi.measured).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        let size = hi.measured.iter().map(|y| y.abs()).fold(0.0, f64::max);
        assert!(diff <= 1e-7 * size.max(1.0), "{id}: f64 and 128-bit measurements differ by {diff:.3e} (size {size:.3e})");
    }
}
