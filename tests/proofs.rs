//! The exact proofs (`magswim::proofs`): every step with its expected
//! verdict, for every swimmer (the generic swimmer of
//! `magswim::exact::swimmer`), and a planted error turning a proof into a
//! refutation. The Markdown derivations name these tests.

use rayon::prelude::*;

use magswim::claims::engine::Verdict;
use magswim::exact::swimmer::generic;
use magswim::exact::{Sym, Var};
use magswim::linalg::Vec3;
use magswim::paper::small_psi::{self, FirstOrder, SecondOrder};
use magswim::paper::{high_a, low_a, model, so3};
use magswim::proofs::check::Checker;
use magswim::proofs::{Formulas, ProofResult, STEPS, Step, run_step, run_step_with};
use magswim::real::Real;
use magswim::swimmer::Derived;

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
proved!(low_a_equilibrium, "low-a/equilibrium");
proved!(low_a_period, "low-a/period");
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

// ------------------------------------------------------------ planted errors

/// 1 + 10⁻³.
fn k() -> Sym {
    Sym::frac(1001, 1000)
}

fn neg_zeta(d: &Derived<Sym>) -> Derived<Sym> {
    let mut d = d.clone();
    d.zeta = -d.zeta.clone();
    d
}

fn scale0(mut v: Vec3<Sym>, i: usize) -> Vec3<Sym> {
    v.0[i] = v.0[i].clone() * &k();
    v
}

fn negate(mut v: Vec3<Sym>, i: usize) -> Vec3<Sym> {
    v.0[i] = -v.0[i].clone();
    v
}

/// Copies of the paper's formulas with one function wrapped by a planted
/// error: (what was planted, the formulas). Two per function: a factor
/// 1 + 10⁻³ on one term and one sign flipped (the sign of ζ where the
/// formula has one, invisible on the paper's helix, where ζ = π). Plants
/// named "(full phase)" change the phase's ετ⁽¹⁾ only.
fn plants(field: &str) -> Vec<(String, Formulas)> {
    let mut out: Vec<(String, Formulas)> = Vec::new();
    let mut add = |what: &str, set: &dyn Fn(&mut Formulas)| {
        let mut f = Formulas::paper();
        set(&mut f);
        out.push((format!("{field}: {what}"), f));
    };
    match field {
        "iota_zeta_components" => {
            add("factor on sin ι sin ζ", &|f| {
                f.iota_zeta_components = Box::new(|d| {
                    let mut c = model::iota_zeta_components(d);
                    c[1] = c[1].clone() * &k();
                    c
                })
            });
            add("sign of ζ", &|f| f.iota_zeta_components = Box::new(|d| model::iota_zeta_components(&neg_zeta(d))));
        }
        "pb1_formula" => {
            add("factor on the β₀ term", &|f| f.pb1_formula = Box::new(|d, p, l| scale0(low_a::pb1_formula(d, p, l), 0)));
            add("sign of ζ", &|f| f.pb1_formula = Box::new(|d, p, l| low_a::pb1_formula(&neg_zeta(d), p, l)));
        }
        "c_k" => {
            add("factor on k", &|f| {
                f.c_k = Box::new(|d, p| {
                    let (c, kk) = low_a::c_k(d, p);
                    (c, kk * &k())
                })
            });
            add("sign of k", &|f| {
                f.c_k = Box::new(|d, p| {
                    let (c, kk) = low_a::c_k(d, p);
                    (c, -kk)
                })
            });
        }
        "lambda_rate" => {
            add("factor on c", &|f| f.lambda_rate = Box::new(|c, kk, z, l| low_a::lambda_rate(&(c.clone() * &k()), kk, z, l)));
            add("sign of ζ", &|f| f.lambda_rate = Box::new(|c, kk, z, l| low_a::lambda_rate(c, kk, &-z.clone(), l)));
        }
        "equilibrium_lambdas" => {
            add("factor on the arccos argument", &|f| {
                f.equilibrium_lambdas = Box::new(|d, p| {
                    let mut q = p.clone();
                    q.cos_psi = q.cos_psi.clone() * &k();
                    low_a::equilibrium_lambdas(d, &q)
                })
            });
            add("sign of the arccos in λ₊", &|f| {
                f.equilibrium_lambdas = Box::new(|d, p| {
                    let (a, _) = low_a::equilibrium_lambdas(d, p);
                    (a.clone(), a)
                })
            });
            add("sign of ζ", &|f| f.equilibrium_lambdas = Box::new(|d, p| low_a::equilibrium_lambdas(&neg_zeta(d), p)));
        }
        "period_formula" => {
            add("factor", &|f| f.period_formula = Box::new(|d, p| low_a::period_formula(d, p) * &k()));
            add("sign of ψ in one cosine", &|f| {
                f.period_formula = Box::new(|d, p| {
                    // 2π cos ι/(a√(cos(ι+ψ) cos(ι+ψ))): cos(ι − ψ) with the sign of ψ flipped
                    let two_pi = <Sym as Real>::pi(0) * &Sym::int(2);
                    let c = (d.iota.clone() + &p.psi).cos();
                    two_pi * &d.cos_iota / &(p.a.clone() * &(c.clone() * &c).sqrt())
                })
            });
        }
        "b_star" => {
            // (the β₀ component and the sign of T are invisible to P and to the average)
            add("factor on one component", &|f| f.b_star = Box::new(|p, c, t| scale0(high_a::b_star(p, c, t), 1)));
            add("sign of the cos ψ term", &|f| {
                f.b_star = Box::new(|p, c, t| {
                    let mut q = p.clone();
                    q.cos_psi = -q.cos_psi.clone();
                    high_a::b_star(&q, c, t)
                })
            });
        }
        "g1_printed" => {
            add("factor on one component", &|f| f.g1_printed = Box::new(|m, p, c| scale0(high_a::g1_printed(m, p, c), 0)));
            add("sign", &|f| f.g1_printed = Box::new(|m, p, c| high_a::g1_printed(m, p, c).neg()));
        }
        "u1_printed" => {
            add("factor on one component", &|f| f.u1_printed = Box::new(|m, p, c, t| scale0(high_a::u1_printed(m, p, c, t), 0)));
            add("sign of T", &|f| f.u1_printed = Box::new(|m, p, c, t| high_a::u1_printed(m, p, c, &-t.clone())));
        }
        "g2_printed" => {
            add("factor on one component", &|f| f.g2_printed = Box::new(|m, p, c| scale0(high_a::g2_printed(m, p, c), 0)));
            add("sign of one component", &|f| f.g2_printed = Box::new(|m, p, c| negate(high_a::g2_printed(m, p, c), 1)));
        }
        "g2_fasbetas_printed" => {
            add("factor on one component", &|f| f.g2_fasbetas_printed = Box::new(|d, p| scale0(high_a::g2_fasbetas_printed(d, p), 0)));
            add("sign of one component", &|f| f.g2_fasbetas_printed = Box::new(|d, p| negate(high_a::g2_fasbetas_printed(d, p), 1)));
        }
        "x_printed" => {
            add("factor on one component", &|f| f.x_printed = Box::new(|d, p, c, g| scale0(high_a::x_printed(d, p, c, g), 1)));
            add("sign", &|f| f.x_printed = Box::new(|d, p, c, g| high_a::x_printed(d, p, c, g).neg()));
        }
        "x_components_printed" => {
            add("factor on x₁", &|f| {
                f.x_components_printed = Box::new(|d, p, c, g| {
                    let [a, b] = high_a::x_components_printed(d, p, c, g);
                    [a * &k(), b]
                })
            });
            add("sign of x₂", &|f| {
                f.x_components_printed = Box::new(|d, p, c, g| {
                    let [a, b] = high_a::x_components_printed(d, p, c, g);
                    [a, -b]
                })
            });
        }
        "tau1_printed" => {
            add("factor", &|f| f.tau1_printed = Box::new(|d, p| high_a::tau1_printed(d, p) * &k()));
            add("sign", &|f| f.tau1_printed = Box::new(|d, p| -high_a::tau1_printed(d, p)));
        }
        "rhs_expansion" => {
            add("factor on one component", &|f| {
                f.rhs_expansion = Box::new(|m, es, e, vs, c, s, corr| {
                    let mut r = small_psi::rhs_expansion(m, es, e, vs, c, s, corr);
                    r[0] = scale0(r[0].clone(), 0);
                    r
                })
            });
            add("sign of the ε² term", &|f| f.rhs_expansion = Box::new(|m, es, e, vs, c, s, corr| small_psi::rhs_expansion(m, es, e, vs, c, s, !corr)));
        }
        "zeroth_sol" => {
            add("factor on one component", &|f| {
                f.zeroth_sol = Box::new(|d, t0, t1, e, vs, corr| {
                    let mut r = small_psi::zeroth_sol(d, t0, t1, e, vs, corr);
                    r[0] = scale0(r[0].clone(), 1);
                    r
                })
            });
            add("sign of τ⁽¹⁾", &|f| f.zeroth_sol = Box::new(|d, t0, t1, e, vs, corr| small_psi::zeroth_sol(d, t0, &-t1.clone(), e, vs, corr)));
        }
        "first_order_rhs" => {
            add("factor on one component", &|f| f.first_order_rhs = Box::new(|d, u, c, s, vs, corr| scale0(small_psi::first_order_rhs(d, u, c, s, vs, corr), 1)));
            add("sign (the printed ς)", &|f| f.first_order_rhs = Box::new(|d, u, c, s, vs, corr| small_psi::first_order_rhs(d, u, c, s, vs, !corr)));
        }
        "first_order" => {
            add("factor on one term of U_c", &|f| {
                f.first_order = Box::new(|d, a, vs| {
                    let mut fo = FirstOrder::new(d, a, vs)?;
                    fo.uc[0] = fo.uc[0].clone() * &k();
                    Some(fo)
                })
            });
            add("sign of one term of U_s", &|f| {
                f.first_order = Box::new(|d, a, vs| {
                    let mut fo = FirstOrder::new(d, a, vs)?;
                    fo.us[1] = -fo.us[1].clone();
                    Some(fo)
                })
            });
        }
        "tau_tilde" => {
            add("factor on τ̃₁", &|f| {
                f.tau_tilde = Box::new(|d, fo, corr| {
                    let (a, b) = small_psi::tau_tilde(d, fo, corr);
                    (a * &k(), b)
                })
            });
            add("sign (the printed τ̃)", &|f| f.tau_tilde = Box::new(|d, fo, corr| small_psi::tau_tilde(d, fo, !corr)));
        }
        "second_order" => {
            add("factor on one term of u₀", &|f| {
                f.second_order = Box::new(|d, a, vs| {
                    let mut so = SecondOrder::new(d, a, vs)?;
                    so.u0[0] = so.u0[0].clone() * &k();
                    Some(so)
                })
            });
            add("sign of the drift", &|f| {
                f.second_order = Box::new(|d, a, vs| {
                    let mut so = SecondOrder::new(d, a, vs)?;
                    so.drift = -so.drift.clone();
                    Some(so)
                })
            });
        }
        "second_order_rhs_corrected" => {
            add("factor on one component", &|f| {
                f.second_order_rhs_corrected = Box::new(|d, u2, t1, c, s, vs| scale0(small_psi::second_order_rhs_corrected(d, u2, t1, c, s, vs), 1))
            });
            add("sign of τ⁽¹⁾", &|f| {
                f.second_order_rhs_corrected = Box::new(|d, u2, t1, c, s, vs| small_psi::second_order_rhs_corrected(d, u2, &-t1.clone(), c, s, vs))
            });
        }
        "second_order_angular_velocity" => {
            add("factor on one component", &|f| {
                f.second_order_angular_velocity = Box::new(|b0, u1, du1, du2, dt1, dt2, vs| scale0(small_psi::second_order_angular_velocity(b0, u1, du1, du2, dt1, dt2, vs), 1))
            });
            add("sign of τ̇⁽¹⁾", &|f| {
                f.second_order_angular_velocity = Box::new(|b0, u1, du1, du2, dt1, dt2, vs| small_psi::second_order_angular_velocity(b0, u1, du1, du2, &-dt1.clone(), dt2, vs))
            });
        }
        "det_identity_sides" => {
            add("factor on the right side", &|f| {
                f.det_identity_sides = Box::new(|d, a| {
                    let (l, r) = small_psi::det_identity_sides(d, a);
                    (l, r * &k())
                })
            });
            add("sign of a⁴", &|f| {
                f.det_identity_sides = Box::new(|d, a| {
                    let (l, r) = small_psi::det_identity_sides(d, a);
                    let a4 = a.clone() * a * a * a;
                    (l, r - &(Sym::int(2) * &a4))
                })
            });
        }
        "m_inner" => {
            add("factor on one component", &|f| f.m_inner = Box::new(|u1, u2, vs, e| scale0(small_psi::m_inner(u1, u2, vs, e), 0)));
            add("sign of u₁⁽¹⁾", &|f| f.m_inner = Box::new(|u1, u2, vs, e| small_psi::m_inner(&[-u1[0].clone(), u1[1].clone()], u2, vs, e)));
        }
        "m_phase" => {
            add("sign of the phase", &|f| f.m_phase = Box::new(|phi, e, t| -small_psi::m_phase(phi, e, t)));
            add("factor on τ⁽¹⁾ (full phase)", &|f| f.m_phase = Box::new(|phi, e, t| small_psi::m_phase(phi, e, t.map(|x| x.clone() * &k()).as_ref())));
            add("sign of τ⁽¹⁾ (full phase)", &|f| f.m_phase = Box::new(|phi, e, t| small_psi::m_phase(phi, e, t.map(|x| -x.clone()).as_ref())));
        }
        "m_first" => {
            add("factor on one component", &|f| f.m_first = Box::new(|fo, phi, e| scale0(small_psi::m_first(fo, phi, e), 0)));
            // (a reflection of the curve keeps its radius: the sign is flipped inside)
            add("sign of u₂ inside", &|f| {
                f.m_first = Box::new(|fo, phi, e| {
                    let u = fo.u(phi);
                    small_psi::rot3_t(phi, &small_psi::m_inner(&[u[0].clone(), -u[1].clone()], None, &fo.varsigma, e))
                })
            });
        }
        "centre" => {
            add("factor on x", &|f| {
                f.centre = Box::new(|d, a, e, corr| {
                    let [x, y] = small_psi::centre(d, a, e, corr);
                    [x * &k(), y]
                })
            });
            add("sign of y", &|f| {
                f.centre = Box::new(|d, a, e, corr| {
                    let [x, y] = small_psi::centre(d, a, e, corr);
                    [x, -y]
                })
            });
        }
        "radius" => {
            add("factor", &|f| f.radius = Box::new(|d, a, vs, e, corr| small_psi::radius(d, a, vs, e, corr) * &k()));
            add("the printed form", &|f| f.radius = Box::new(|d, a, vs, e, corr| small_psi::radius(d, a, vs, e, !corr)));
        }
        "field_in_magnetic_frame" => {
            add("factor on the ε² term", &|f| {
                f.field_in_magnetic_frame = Box::new(|e, vs, corr| {
                    let mut b = small_psi::field_in_magnetic_frame(e, vs, corr);
                    b[2] = b[2].clone() - &(vs.clone() * e * e * &Sym::frac(1, 2000));
                    b
                })
            });
            add("sign of the ε² term", &|f| f.field_in_magnetic_frame = Box::new(|e, vs, corr| small_psi::field_in_magnetic_frame(e, vs, !corr)));
        }
        "so3_expansion" => {
            add("factor on one entry", &|f| {
                f.so3_expansion = Box::new(|v, r0, u1, u2, e| {
                    let mut m = so3::expansion(v, r0, u1, u2, e);
                    m.0[0][1] = m.0[0][1].clone() * &k();
                    m
                })
            });
            add("sign of u⁽²⁾", &|f| f.so3_expansion = Box::new(|v, r0, u1, u2, e| so3::expansion(v, r0, u1, &u2.neg(), e)));
        }
        other => panic!("no planted errors for {other}"),
    }
    out
}

/// Plants a statement cannot see, by its mathematics: the first-order
/// magnetic frame has no ετ⁽¹⁾ in its phase, and the period depends on k
/// through k² only.
fn invisible(claim: &str, plant: &str) -> bool {
    (claim == "small-psi/magnetic-frame" && plant.contains("(full phase)")) || (claim == "low-a/period" && plant == "c_k: sign of k")
}

/// Every step is built from the claim's own function: for every proved
/// step and every function it evaluates, each planted error (a factor
/// 1 + 10⁻³ on one term, one sign flipped) refutes the step.
#[test]
fn every_step_refutes_planted_errors_in_its_functions() {
    let jobs: Vec<(&'static Step, String, Formulas)> = STEPS
        .iter()
        .filter(|s| magswim::proofs::for_claim(s.claim).is_some_and(|r| r.verdict == Verdict::Proved))
        .flat_map(|s| {
            s.uses.iter().flat_map(move |u| {
                plants(u).into_iter().filter(move |(w, _)| !invisible(s.claim, w)).map(move |(w, f)| (s, w, f))
            })
        })
        .collect();
    let missed: Vec<String> = jobs
        .par_iter()
        .filter_map(|(s, what, f)| {
            let r = run_step_with(s, f);
            (r.verdict != Verdict::Refuted).then(|| format!("{} with {what}: {} {:?}", s.claim, r.verdict.name(), r.failure))
        })
        .collect();
    eprintln!("{} planted errors in {} steps", jobs.len(), STEPS.len());
    assert!(missed.is_empty(), "planted errors not refuted:\n{}", missed.join("\n"));
}

/// Every proved step evaluates at least one `paper::` function, except the
/// frames of section 2.2, which are the generic swimmer's own construction.
#[test]
fn every_proved_step_names_the_functions_it_evaluates() {
    for s in STEPS {
        if s.claim != "swimmer/svd-frames" {
            assert!(!s.uses.is_empty(), "{} evaluates no paper function", s.claim);
        }
        assert!(!s.hypotheses.is_empty(), "{} states no hypotheses", s.claim);
        let r = magswim::proofs::for_claim(s.claim).unwrap();
        assert!(r.evaluates.iter().all(|e| !e.ends_with('?')), "{}: {:?}", s.claim, r.evaluates);
    }
}

// ------------------------------------------------------------ verdicts

fn result(claim: &str, verdict: Verdict) -> magswim::claims::engine::ClaimResult {
    use magswim::claims::{AsymptoticParam, ClaimKind, ErrorNorm};
    magswim::claims::engine::ClaimResult {
        claim: claim.into(),
        label: String::new(),
        section: String::new(),
        statement: String::new(),
        kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative },
        verdict,
        reason: "the numbers".into(),
        claimed_order: Some(1.0),
        measured_order: Some(1.0),
        fit: None,
        max_rel_error: None,
        max_error: None,
        max_error_kind: "rel".into(),
        points: Vec::new(),
        corrects: None,
        power: None,
        certificate: None,
        seconds: 0.0,
        derivation: None,
    }
}

/// A wrong sign of ζ in `pb1_formula` is invisible on the paper's helix
/// (ζ = π) but refuted exactly; `verify` then reports the claim refuted on
/// every swimmer, saying that it happens to hold on the one at hand when
/// the numbers confirm it there. A proof that the numbers refute is a
/// contradiction, never proved.
#[test]
fn an_exact_refutation_refutes_on_every_swimmer_and_a_disagreement_is_a_contradiction() {
    let step = STEPS.iter().find(|s| s.claim == "low-a/pb1").unwrap();
    let mut f = Formulas::paper();
    f.pb1_formula = Box::new(|d, p, l| low_a::pb1_formula(&neg_zeta(d), p, l));
    let wrong = run_step_with(step, &f);
    assert_eq!(wrong.verdict, Verdict::Refuted);
    let mut r = result("low-a/pb1", Verdict::Confirmed);
    magswim::proofs::apply_one(&mut r, &wrong);
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    assert!(r.reason.contains("happens to hold on this swimmer"), "{}", r.reason);
    assert!(r.reason.contains("refuted exactly"), "{}", r.reason);
    assert_eq!(r.derivation.as_deref(), Some("refuted"));
    let right = run_step(step);
    let mut r = result("low-a/pb1", Verdict::Refuted);
    magswim::proofs::apply_one(&mut r, &right);
    assert_eq!(r.verdict, Verdict::Contradiction, "{}", r.reason);
    let mut r = result("low-a/pb1", Verdict::Confirmed);
    magswim::proofs::apply_one(&mut r, &right);
    assert_eq!((r.verdict, r.derivation.as_deref()), (Verdict::Confirmed, Some("proved")));
}
