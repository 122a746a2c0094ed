//! The exact proofs (`magswim::proofs`): every step with its expected
//! verdict, for every swimmer (the generic swimmer of
//! `magswim::exact::swimmer`), and a planted error turning a proof into a
//! refutation. The Markdown derivations name these tests.

use magswim::claims::engine::Verdict;
use magswim::paper::small_psi;
use magswim::exact::swimmer::generic;
use magswim::exact::{Sym, Var};
use magswim::proofs::check::Checker;
use magswim::proofs::{ProofResult, STEPS, run_step};

/// The step's result, from the one parallel run of every step per process
/// (`proofs::all`, the run `magswim verify` uses).
fn run(claim: &str) -> ProofResult {
    assert!(STEPS.iter().any(|s| s.claim == claim), "no step for {claim}");
    let r = magswim::proofs::for_claim(claim).unwrap().clone();
    eprintln!(
        "{claim}: {} in {:.2} s, largest polynomial {} terms, degree {}",
        r.verdict.name(),
        r.seconds,
        r.max_terms,
        r.max_degree
    );
    r
}

fn proved(claim: &str) {
    let r = run(claim);
    assert_eq!(r.verdict, Verdict::Proved, "{claim}: {:?} {:?}", r.remainder, r.failure);
}

/// A refuted step must say why (the remainder's leading term) and where (a
/// rational point).
fn refuted(claim: &str) -> ProofResult {
    let r = run(claim);
    assert_eq!(r.verdict, Verdict::Refuted, "{claim}: {:?}", r.failure);
    assert!(r.remainder.is_some(), "{claim}: no remainder");
    assert!(r.counterexample.is_some(), "{claim}: no counterexample");
    r
}

macro_rules! proved {
    ($name:ident, $claim:expr) => {
        #[test]
        fn $name() {
            proved($claim);
        }
    };
}

proved!(svd_frames, "swimmer/svd-frames");
proved!(iota_zeta, "swimmer/iota-zeta");
proved!(pb1, "low-a/pb1");
proved!(lambda_ode, "low-a/lambda-ode");
proved!(g1, "high-a/g1");
proved!(u1, "high-a/u1");
proved!(g2, "high-a/g2");
proved!(x_equilibrium, "high-a/x-equilibrium");
proved!(tau1_high_a, "high-a/tau1");
proved!(rhs_expansion_corrected, "small-psi/rhs-expansion/corrected");
proved!(zeroth_sol_corrected, "small-psi/zeroth-sol/corrected");
proved!(first_order_eq_corrected, "small-psi/first-order-eq/corrected");
proved!(u1_small_psi, "small-psi/u1");
proved!(tau1_small_psi_corrected, "small-psi/tau1/corrected");
proved!(det_identity, "small-psi/det-identity");
proved!(second_order_eq_corrected, "small-psi/second-order-eq/corrected");
proved!(magnetic_frame_first_order, "small-psi/magnetic-frame");
proved!(magnetic_frame_second_order_corrected, "small-psi/second-order/corrected");
proved!(circle_centre_corrected, "small-psi/circle-centre/corrected");
proved!(circle_radius_corrected, "small-psi/circle-radius/corrected");
proved!(field_corrected, "small-psi/field-magnetic-frame/corrected");
proved!(so3_frame_form, "so3/expansion");
proved!(so3_matrix_corrected, "so3/expansion-matrix-form/corrected");

/// The printed expansions hold to the order the numbers measured, and no
/// further: the remainder's first nonzero coefficient is at that power.
#[test]
fn printed_expansions_are_refuted_at_the_measured_order() {
    for (claim, power) in [
        ("small-psi/rhs-expansion", "ε^2"),
        ("small-psi/field-magnetic-frame", "ε^2"),
        ("small-psi/zeroth-sol", "ε^1"),
        ("small-psi/circle-centre", "ε^1"),
        ("small-psi/circle-radius", "ε^2"),
        ("so3/expansion-matrix-form", "ε^2"),
        ("small-psi/second-order", "ε^2"),
    ] {
        let r = refuted(claim);
        assert!(r.remainder.as_deref().unwrap().contains(&format!("the {power} coefficient")), "{claim}: {:?}", r.remainder);
    }
}

#[test]
fn printed_first_order_equation_and_tau_tilde_are_refuted() {
    let r = refuted("small-psi/first-order-eq");
    // the spurious ς: the counterexample has ς = −1
    assert!(r.counterexample.as_deref().unwrap().contains("ς = -1"), "{:?}", r.counterexample);
    refuted("small-psi/second-order-eq");
    let r = refuted("small-psi/tau1");
    assert!(r.checked.iter().any(|c| c.contains("τ̃(printed) + τ̃(corrected)")));
}

/// Every step ran to a verdict, and a step run again gives the same one.
/// (Their times are reported by `magswim prove` and measured by the benches;
/// a wall-clock bound here would fail on a loaded machine, not on a slow
/// proof.)
#[test]
fn all_steps_run_to_a_verdict() {
    let all = magswim::proofs::all();
    assert_eq!(all.len(), STEPS.len());
    assert!(all.iter().all(|r| r.verdict != Verdict::Inconclusive));
    let total: f64 = all.iter().map(|r| r.seconds).sum();
    eprintln!("sum of the step times {total:.2} s");
    // one step alone, run again on this thread, is deterministic
    let again = run_step(STEPS.iter().find(|s| s.claim == "high-a/g1").unwrap());
    assert_eq!(again.verdict, Verdict::Proved);
}

/// A planted sign error in a proved identity is refuted, with a remainder
/// and a counterexample: det(a²I + A²) with −a⁴ for +a⁴, and g⁽¹⁾ with a
/// factor 2.
#[test]
fn planted_errors_are_refuted() {
    let mut c = Checker::new();
    let d = generic();
    let a = Sym::var(Var::A);
    let (lhs, rhs) = small_psi::det_identity_sides(&d, &a);
    let a4 = a.clone() * &a * &a * &a;
    c.zero("det identity with −a⁴", &[lhs.clone() - &(rhs.clone() - &(Sym::int(2) * &a4))]);
    let o = c.finish();
    assert!(!o.holds);
    assert!(o.remainder.as_deref().unwrap().contains("a^4"), "{:?}", o.remainder);
    assert!(o.counterexample.is_some());
    // and the same identity unplanted holds
    let mut c = Checker::new();
    let d = generic();
    let (lhs, rhs) = small_psi::det_identity_sides(&d, &a);
    c.zero("det identity", &[lhs - &rhs]);
    assert!(c.finish().holds);
    // a factor error in g⁽¹⁾
    let mut c = Checker::new();
    let d = generic();
    let p = magswim::exact::swimmer::params();
    let f = magswim::exact::swimmer::generic_frame();
    let fr = [f.col(0), f.col(1), f.col(2)];
    let bs = magswim::paper::high_a::b_star(&p, &fr, &Sym::var(Var::PHI));
    let avg = magswim::exact::average_vec(&d.p.mul_vec(&bs).neg()).unwrap();
    let g1 = magswim::paper::high_a::g1_printed(&d.p, &p, &fr).scale(&Sym::int(2));
    c.zero("⟨−PB⋆⟩ − 2g⁽¹⁾", &avg.sub(&g1).0);
    let o = c.finish();
    assert!(!o.holds && o.counterexample.is_some(), "{o:?}");
}
