//! The exact proofs (`magswim::proofs`): every step with its expected
//! verdict, for every swimmer (the generic swimmer of
//! `magswim::exact::swimmer`), and a planted error turning a proof into a
//! refutation. The Markdown derivations name these tests.

use magswim::claims::engine::Verdict;
use magswim::claims::small_psi;
use magswim::exact::swimmer::generic;
use magswim::exact::{Sym, Var};
use magswim::proofs::check::Checker;
use magswim::proofs::{ProofResult, STEPS, run_step};

fn run(claim: &str) -> ProofResult {
    let s = STEPS.iter().find(|s| s.claim == claim).unwrap_or_else(|| panic!("no step for {claim}"));
    let r = run_step(s);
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
    let r = refuted("small-psi/tau1");
    assert!(r.checked.iter().any(|c| c.contains("τ̃(printed) + τ̃(corrected)")));
}

/// Every step together, in parallel, well under the 10 s budget.
#[test]
fn all_steps_run_fast() {
    let t = std::time::Instant::now();
    let all = magswim::proofs::prove("");
    assert_eq!(all.len(), STEPS.len());
    assert!(all.iter().all(|r| r.verdict != Verdict::Inconclusive));
    assert!(t.elapsed().as_secs_f64() < 10.0, "{:.1} s", t.elapsed().as_secs_f64());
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
    let bs = magswim::claims::high_a::b_star(&p, &fr, &Sym::var(Var::PHI));
    let avg = magswim::exact::average_vec(&d.p.mul_vec(&bs).neg()).unwrap();
    let g1 = magswim::claims::high_a::g1_printed(&d.p, &p, &fr).scale(&Sym::int(2));
    c.zero("⟨−PB⋆⟩ − 2g⁽¹⁾", &avg.sub(&g1).0);
    let o = c.finish();
    assert!(!o.holds && o.counterexample.is_some(), "{o:?}");
}
