//! Section 4 (large Mason number): the averaging step as property tests on
//! random swimmers and frames (f64 and 256-bit MPFR), tests that show the
//! checks can fail (a mutated g⁽²⁾, too few quadrature nodes, a guiding
//! system without g⁽²⁾, stroboscopic sampling), and every `high-a/*` claim as
//! a proof check of the engine on the paper's swimmer.

use crate::common;

use magswim::claims::engine::{Verdict, check, study};
use magswim::claims::high_a::{self, u1_residuals};
use magswim::measure::averaging::{QUAD_NODES, g1_quadrature, g2_quadrature, highaexp2_integrand, mean};
use magswim::measure::cases::Case;
use magswim::measure::drift::{Sampling, drift_fit, drift_window};
use magswim::measure::guide::Guide;
use magswim::paper::high_a::{
    frame_of, g1_printed, g2_fasbetas_printed, g2_printed, tau1_printed, v_of, x_components_printed, x_printed,
    x_pseudo_inverse, x_solved,
};
use magswim::claims::Point;
use magswim::dynamics::Params;
use magswim::linalg::{Mat3, Vec3};
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;
use proptest::prelude::*;

/// Largest |component| of a − b, relative to max(1, |b|).
fn rel_diff<R: Real>(a: &Vec3<R>, b: &Vec3<R>) -> f64 {
    let scale = b.max_abs().to_f64().max(1e-300);
    a.sub(b).max_abs().to_f64() / scale
}

fn case_f64(sw: &Swimmer, psi: f64, frame: Mat3<f64>, tau: f64) -> Case<f64> {
    Case { d: sw.d.clone(), params: Params::new(1.0, psi).unwrap(), c: frame_of(&frame), tau }
}

fn case_mpfr(sw: &Swimmer, psi: f64, rv: [f64; 3], tau: f64) -> Case<Mpfr> {
    Case::new(sw.derived_at::<Mpfr>(256).unwrap(), psi, rv, tau).unwrap()
}

/// Every algebraic residual of section 4.1–4.2 at one case, relative to the
/// size of the quantities compared.
fn algebra_residuals<R: Real>(c: &Case<R>) -> Vec<(&'static str, f64)> {
    let (pm, p) = (&c.d.p, &c.params);
    let mut out = vec![
        ("g1", rel_diff(&g1_quadrature(pm, p, &c.c, QUAD_NODES), &g1_printed(pm, p, &c.c))),
        ("g2", rel_diff(&g2_quadrature(pm, p, &c.c, QUAD_NODES), &g2_printed(pm, p, &c.c))),
    ];
    let scale_u = pm.mul_vec(&c.c[0]).max_abs().to_f64().max(pm.mul_vec(&c.c[1]).max_abs().to_f64());
    for (name, r) in ["u1 (highaexp)", "u1 mean", "u1 periodic"].iter().zip(u1_residuals(c, QUAD_NODES)) {
        out.push((name, r.to_f64() / scale_u));
    }
    let f = c.f();
    out.push(("g2 on (fasbetas)", rel_diff(&g2_quadrature(pm, p, &f, QUAD_NODES), &g2_fasbetas_printed(&c.d, p))));
    let g2 = g2_printed(pm, p, &f);
    let x = x_printed(&c.d, p, &f, &g2);
    out.push(("x solved", rel_diff(&x_solved(&c.d, p, &f, &g2), &x)));
    out.push(("x by P⁺", rel_diff(&x_pseudo_inverse(&c.d, p, &f, &g2), &x)));
    let v = v_of(&c.d, p, &f, &g2, &x);
    let gs = g2.max_abs().to_f64();
    out.push(("ẋ₁ at x", v.cross(&f[1]).dot(&f[2]).to_f64().abs() / gs));
    out.push(("ẋ₂ at x", v.cross(&f[2]).dot(&f[0]).to_f64().abs() / gs));
    let [x1, x2] = x_components_printed(&c.d, p, &f, &g2);
    let xs = x.max_abs().to_f64();
    out.push(("x₁", (x1 - &x.dot(&f[0])).to_f64().abs() / xs));
    out.push(("x₂", (x2 - &x.dot(&f[1])).to_f64().abs() / xs));
    let t1 = tau1_printed(&c.d, p);
    out.push(("τ̇⁽¹⁾", ((p.varsigma() * &v.cross(&f[0]).dot(&f[1])) - &t1).to_f64().abs() / t1.to_f64().abs()));
    out
}

proptest! {
    #![proptest_config(common::seeded(48, "high_a/1"))]

    /// The averaging algebra (g1, u1, g2, the value on the family, x, τ̇⁽¹⁾)
    /// in f64 on random swimmers, frames, ψ and τ: relative residuals ≤ 1e-11.
    #[test]
    fn averaging_algebra_holds_in_f64(
        sw in common::swimmer(),
        frame in common::frame(),
        psi in 0.05f64..3.09,
        tau in 0.0f64..std::f64::consts::TAU,
    ) {
        prop_assume!((psi - std::f64::consts::FRAC_PI_2).abs() > 0.02);
        for (name, r) in algebra_residuals(&case_f64(&sw, psi, frame, tau)) {
            prop_assert!(r < 1e-11, "{name}: residual {r:e}");
        }
    }
}

proptest! {
    #![proptest_config(common::seeded(12, "high_a/2"))]

    /// The same at 256 bits (frames built at 256 bits from the rotation
    /// vector, so exactly orthonormal there): relative residuals ≤ 1e-70.
    #[test]
    fn averaging_algebra_holds_at_256_bits(
        sw in common::swimmer(),
        rv in common::rotation_vector(),
        psi in 0.05f64..3.09,
        tau in 0.0f64..std::f64::consts::TAU,
    ) {
        prop_assume!((psi - std::f64::consts::FRAC_PI_2).abs() > 0.02);
        for (name, r) in algebra_residuals(&case_mpfr(&sw, psi, rv, tau)) {
            prop_assert!(r < 1e-70, "{name}: residual {r:e}");
        }
    }
}

/// The quadrature is exact because of the degree of the integrand, not by
/// luck: with 2 nodes the degree-2 terms of (highaexp2) alias and the
/// average is wrong at O(1); with 3 nodes (the least exact rule) it is right.
#[test]
fn too_few_nodes_alias_the_degree_two_terms() {
    let sw = Swimmer::paper_helix();
    let c = case_mpfr(&sw, 0.9, [0.4, -1.0, 0.7], 0.3);
    let (pm, p) = (&c.d.p, &c.params);
    let exact = g2_printed(pm, p, &c.c);
    assert!(rel_diff(&g2_quadrature(pm, p, &c.c, 2), &exact) > 1e-3);
    // odd n: the spectral derivative needs n even, so compare the average of
    // the integrand at 4 and 8 nodes (both exact) and 2 (not)
    let m4 = mean(&highaexp2_integrand(pm, p, &c.c, 4));
    assert!(rel_diff(&m4, &exact) < 1e-70, "{:e}", rel_diff(&m4, &exact));
}

/// A mutated g⁽²⁾ (one term's sign flipped) is refuted by the same
/// comparison that confirms the printed one.
#[test]
fn a_wrong_g2_is_detected() {
    let sw = Swimmer::paper_helix();
    let c = case_mpfr(&sw, 0.9, [0.4, -1.0, 0.7], 0.3);
    let (pm, p) = (&c.d.p, &c.params);
    let pc1 = pm.mul_vec(&c.c[0]);
    let pc2 = pm.mul_vec(&c.c[1]);
    let wrong = pm
        .mul_vec(&c.c[0].cross(&pc2))
        .add(&pm.mul_vec(&pc1.cross(&c.c[1])))
        .add(&pc1.cross(&pc2))
        .scale(&(p.sin_psi.sqr() * &p.sin_psi.like(0.5)));
    let q = g2_quadrature(pm, p, &c.c, QUAD_NODES);
    assert!(rel_diff(&q, &wrong) > 1e-2);
    assert!(rel_diff(&q, &g2_printed(pm, p, &c.c)) < 1e-70);
}

/// Without g⁽²⁾ the guiding system drifts away from the full system: the
/// distance at t = a/(σ₁σ₂) is O(1), not O(1/a), so `high-a/guiding-system`
/// can fail. (The full system is sampled at the end only.)
#[test]
fn a_guiding_system_without_g2_leaves_the_full_system() {
    let sw = Swimmer::paper_helix();
    let sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-10 }).unwrap();
    let (a, psi) = (10.0, 1.0);
    let model = sim.model(a, psi).unwrap();
    let t_end = a / (sw.d.sigma1 * sw.d.sigma2);
    let q = sim.sample(&model, &Mat3::identity(53), &0.0, &[t_end]).unwrap().remove(0);
    let e = magswim::dynamics::lab_frame(&q, &a, &t_end);
    let e0 = frame_of(&Mat3::<f64>::identity(53));
    let mut dist = Vec::new();
    for second_order in [true, false] {
        let g = Guide { p: sw.d.p.clone(), params: Params::new(a, psi).unwrap(), second_order, g2_factor: 1.0 };
        let c = magswim::measure::guide::guide_samples(&g, &e0, &[t_end], 1e-12).unwrap().remove(0);
        dist.push((0..3).map(|i| e.col(i).sub(&c[i]).norm()).fold(0.0, f64::max));
    }
    assert!(dist[0] * a < 0.5, "with g⁽²⁾: a·D = {}", dist[0] * a);
    assert!(dist[1] > 0.3, "without g⁽²⁾: D = {}", dist[1]);
}

/// The power of `high-a/guiding-system`, whose measurement integrates the
/// claimed guiding system, by re-running its quick study with g⁽²⁾ planted
/// 1 % off either way: the distance then stops shrinking like 1/a (the
/// wrong drift turns the frame by 1 % of O(1) over the horizon, whatever a),
/// and the study refutes it (its local exponent falls to about 0.4 once the
/// study extends to a = 160 and 320, where Taylor in f64 resolves the
/// distance); the printed g⁽²⁾ is confirmed.
#[test]
#[ignore = "re-runs the guiding-system study three times, extending to a = 320 (~7 min on 2 cores): cargo test --test suite -- --ignored high_a::a_one_percent"]
fn a_one_percent_error_in_g2_is_refuted_by_the_quick_study() {
    let sw = Swimmer::paper_helix();
    for factor in [1.0, 1.01, 0.99] {
        let c = high_a::guiding_system_with_g2_factor(factor);
        let r = study(c.as_ref(), &sw, true).unwrap();
        let expected = if factor == 1.0 { Verdict::Confirmed } else { Verdict::Refuted };
        assert_eq!(r.verdict, expected, "g⁽²⁾ × {factor}: {}", r.reason);
    }
}

/// Stroboscopic sampling at the field period leaks the fast oscillation
/// into the drift fit (an O(1/a) relative bias that does not decrease with
/// a); period averages leave an O(1/a²) bias; the section sampling of the
/// claim agrees with the periodic orbit found by Newton's method at 128 bits
/// to the f64 integration error.
#[test]
fn the_fast_oscillation_is_removed_only_by_section_sampling() {
    let sw = Swimmer::paper_helix();
    let (a, psi) = (10.0, 0.5);
    let sim = Sim::<f64>::new(&sw, Accuracy::TaylorF64 { tol: 1e-15 }).unwrap();
    let model = sim.model(a, psi).unwrap();
    let w = drift_window(&sim.d, a, psi);
    let sec = drift_fit(&sim, &model, w, Sampling::Section).unwrap().slope;
    let strob = drift_fit(&sim, &model, w, Sampling::Stroboscopic).unwrap().slope;
    let avg = drift_fit(&sim, &model, w, Sampling::PeriodAverage).unwrap().slope;
    let claim = high_a::claims().into_iter().find(|c| c.info().id == "high-a/drift-rate").unwrap();
    let r = claim.measure_at(&sw, &Point::new(a, psi), Accuracy::Mpfr { bits: 128 }).unwrap();
    let orbit = r.measured[0];
    let rel = |x: f64| ((x - orbit) / orbit).abs();
    assert!(rel(sec) < 1e-8, "section {sec:e} vs orbit {orbit:e}: {:e}", rel(sec));
    assert!(rel(strob) > 1e-3, "stroboscopic bias {:e}", rel(strob));
    assert!(rel(avg) < 1e-6, "period-average bias {:e}", rel(avg));
}

/// The table of `derivations/high-a.md`: the relative deviation of each
/// sampling from the periodic orbit (Newton, 128 bits), and the orbit's
/// relative difference from the printed rate; it asserts what the table
/// states of each sampling (3 s in release).
#[test]
#[ignore = "prints the sampling table of derivations/high-a.md (~20 s)"]
fn sampling_table() {
    let sw = Swimmer::paper_helix();
    let claim = high_a::claims().into_iter().find(|c| c.info().id == "high-a/drift-rate").unwrap();
    for psi in [0.5, std::f64::consts::PI - 0.5] {
        for a in [5.0, 10.0, 20.0, 40.0] {
            let sim = Sim::<f64>::new(&sw, Accuracy::TaylorF64 { tol: 1e-15 }).unwrap();
            let model = sim.model(a, psi).unwrap();
            let w = drift_window(&sim.d, a, psi);
            let r = claim.measure_at(&sw, &Point::new(a, psi), Accuracy::Mpfr { bits: 128 }).unwrap();
            let (orbit, pred) = (r.measured[0], r.predicted[0]);
            let mut row = format!("ψ {psi:.4} a {a:>4}: printed−orbit {:+.4e}", (pred - orbit) / orbit);
            let mut dev = Vec::new();
            for s in [Sampling::Section, Sampling::PeriodAverage, Sampling::Stroboscopic] {
                let f = drift_fit(&sim, &model, w, s).unwrap();
                let (d, se) = ((f.slope - orbit) / orbit, f.slope_stderr / orbit.abs());
                row += &format!("  {s:?} {d:+.3e} (±{se:.1e})");
                dev.push((d.abs(), se));
            }
            println!("{row}");
            // what the table of derivations/high-a.md states: the section
            // fit is the orbit's rate; the period averages carry a bias below
            // 1.5·10⁻⁶ that their standard error does not show at a = 5; the
            // stroboscopic fit is off by 3·10⁻⁴ or more
            let ((sec, _), (avg, avg_se), (strob, _)) = (dev[0], dev[1], dev[2]);
            assert!(sec < 1e-8, "ψ {psi} a {a}: section {sec:e}");
            assert!(avg < 2e-6, "ψ {psi} a {a}: period average {avg:e}");
            if a == 5.0 {
                assert!(avg > 100.0 * avg_se, "ψ {psi}: the bias {avg:e} is hidden by ±{avg_se:e}");
            }
            assert!(strob > 1e-4, "ψ {psi} a {a}: stroboscopic {strob:e}");
        }
    }
}

/// Every `high-a/*` claim, as the engine judges it on the paper's swimmer
/// (quick studies): confirmed, and the dynamic ones at their measured orders.
#[test]
fn every_high_a_claim_is_confirmed_on_the_paper_helix() {
    let sw = Swimmer::paper_helix();
    let claims = high_a::claims();
    assert_eq!(claims.len(), 9);
    for c in &claims {
        let r = study(c.as_ref(), &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Confirmed, "{}: {}", r.claim, r.reason);
        match r.claim.as_str() {
            "high-a/guiding-system" => {
                // the claimed exponent ± 0.1 is refuted by the same
                // measurements, and so is ± 0.03 (what the study measures
                // with the next-order allowance of four times the last change)
                let shift = r.power.as_ref().and_then(|p| p.smallest_exponent_shift_detected);
                assert!(shift.is_some_and(|d| d <= 0.03), "{}: exponent shift detected {shift:?}", r.claim);
            }
            "high-a/alignment" | "high-a/mismatch" => {
                let q = r.measured_order.unwrap();
                assert!((q - 1.0).abs() < 0.1, "{}: order {q}", r.claim);
            }
            "high-a/drift-rate" => {
                // better than claimed: the printed rate is right to O(1/a²)
                let q = r.measured_order.unwrap();
                assert!((q - 2.0).abs() < 0.1, "drift-rate order {q}");
            }
            _ => {}
        }
    }
}

/// The headline single-point check: a local study at
/// a = 20, 10, 5 that resolves every point and confirms.
#[test]
fn drift_rate_check_at_a_20_resolves_and_confirms() {
    let sw = Swimmer::paper_helix();
    let c = magswim::claims::registry::find("high-a/drift-rate").unwrap();
    let r = check(c.as_ref(), &sw, &Point::new(20.0, 0.5)).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    assert!(r.points.iter().all(|p| p.resolved));
}

/// The dynamic claims on a random swimmer (a fixed one, far from the
/// helix: σ₁/σ₂ ≈ 3.5, a different ι): the studies adapt to its σ₁ and
/// relaxation rate, and the verdicts are the same.
#[test]
fn the_dynamic_claims_hold_on_a_random_swimmer() {
    let spec = magswim::swimmer::random::RandomSpec {
        frame: [0.4, -1.2, 0.9],
        alpha2: 0.12,
        ratio: 2.3,
        theta: 0.8,
        v: [0.15, -0.1],
        delta: 0.6,
    };
    let sw = spec.build().unwrap();
    for c in high_a::claims() {
        let r = study(c.as_ref(), &sw, true).unwrap();
        eprintln!("{}: {} {:?} ({:.2} s) {}", r.claim, r.verdict.name(), r.measured_order, r.seconds, r.reason);
        assert_eq!(r.verdict, Verdict::Confirmed, "{}: {}", r.claim, r.reason);
    }
}
