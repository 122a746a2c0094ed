//! Computer-assisted proofs of periodic orbits (`magswim::validated`): the
//! enclosures hold magswim's own high-precision periods, shrink with the
//! precision, hold the shooting code's multipliers, and a wrong candidate
//! or a wrong claim is not proved.

use magswim::orbits::branch::{BranchSpec, StartFrom, continue_swimmer};
use magswim::period::PeriodOptions;
use magswim::real::Mpfr;
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;
use magswim::validated::krawczyk::Multiplier;
use magswim::validated::{ProofError, ProveOptions, certify_period_str};
use magswim::validated::certificate::{ProvedVerdict, formula_certificate, formula_relative_error};
use magswim::validated::interval::BMp;

/// magswim's non-rigorous period at 256 bits (Taylor in MPFR).
fn period_256(sw: &Swimmer, a: f64, psi: f64) -> BMp {
    let sim = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: 256 }).unwrap();
    let m = sim.model(a, psi).unwrap();
    let tr = magswim::measure::transient::inner_layer(&sim.d, 256);
    let r = sim
        .period(&m, &magswim::linalg::Mat3::identity(256), &PeriodOptions { transient: tr, periods: 2, max_time: 1e5 })
        .unwrap();
    BMp::from_float(&r.period.0, 256)
}

fn contains(enclosure: &BMp, x: &BMp) -> bool {
    x.point().subset_of(enclosure)
}

/// At a = 0.0159, ψ = 2.80: the f64 and 128-bit enclosures hold the 256-bit
/// period, the 128-bit one is ≥ 10¹⁰ times narrower, and the planted error
/// (the 256-bit period moved by 10 widths of the 128-bit enclosure) is
/// outside it.
#[test]
fn enclosures_hold_the_256_bit_period_and_shrink_with_precision() {
    let sw = Swimmer::paper_helix();
    let t256 = period_256(&sw, 0.0159, 2.80);
    let c53 = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(53)).unwrap();
    let c128 = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(128)).unwrap();
    assert!(c53.proved && c128.proved);
    assert!(contains(&c53.period, &t256), "f64: [{}, {}] vs {}", c53.period_lo, c53.period_hi, t256.m);
    assert!(contains(&c128.period, &t256), "128: [{}, {}] vs {}", c128.period_lo, c128.period_hi, t256.m);
    assert!(c53.relative_width < 1e-9, "{}", c53.relative_width);
    assert!(c128.width < 1e-10 * c53.width, "{} vs {}", c128.width, c53.width);
    let moved = t256.add(&BMp::exact(10.0 * c128.width, 256));
    assert!(!contains(&c128.period, &moved));
    // the printed bounds are the enclosure's, rounded outward
    let lo: f64 = c53.period_lo.parse().unwrap();
    let hi: f64 = c53.period_hi.parse().unwrap();
    assert!(lo <= t256.mid_f64() && t256.mid_f64() <= hi && hi - lo < 1e-8 * hi);
}

/// A candidate box that misses the orbit is not proved: the box centred
/// 20 radii away from the fixed point does not contract.
#[test]
fn a_wrong_candidate_fails_to_prove() {
    let sw = Swimmer::paper_helix();
    let mut opts = ProveOptions::at(53);
    opts.shift = [20.0 * opts.box_radius, 0.0];
    let e = certify_period_str(&sw, "0.0159", "2.80", &opts).unwrap_err();
    assert!(matches!(e, ProofError::NotContracting(_)), "{e}");
    // the same with the shift inside the box proves
    opts.shift = [0.25 * opts.box_radius, 0.0];
    assert!(certify_period_str(&sw, "0.0159", "2.80", &opts).is_ok());
}

/// The enclosures of the non-trivial multipliers hold the shooting code's
/// values, and stability is proved (the cycle is strongly attracting).
#[test]
fn multipliers_hold_the_shooting_values() {
    let sw = Swimmer::paper_helix();
    let c = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(53)).unwrap();
    assert_eq!(c.stable, Some(true));
    let b = continue_swimmer(&sw, &BranchSpec::psi(0.0159, 2.80, 2.81).starting(StartFrom::LowAFormula)).unwrap();
    let p = &b.branch.points[0];
    let shoot = p.floquet.nontrivial();
    assert_eq!(shoot.len(), 2);
    for z in shoot {
        let inside = c.multipliers.iter().any(|m| match m {
            Multiplier::Disc { radius } => z.norm() <= *radius,
            Multiplier::Real { lo, hi } => z.im.abs() < 1e-12 && *lo <= z.re && z.re <= *hi,
            Multiplier::Complex { modulus_lo, modulus_hi } => *modulus_lo <= z.norm() && z.norm() <= *modulus_hi,
        });
        assert!(inside, "shooting multiplier {z} not in {:?}", c.multipliers);
    }
    // the planted error: a multiplier of modulus 0.5 is outside every enclosure
    assert!(c.multipliers.iter().all(|m| match m {
        Multiplier::Disc { radius } => *radius < 0.5,
        _ => true,
    }));
}

/// `low-a/paper-error-bounds` at a = 0.0159, ψ = 2.80: the formula's
/// relative error is proved to exceed the paper's bound 0.0198; at
/// a = 0.0208 the bound 0.0291 is refuted at ψ = 2.85 and holds at ψ = 0.2,
/// so the verdict follows the enclosure, not a fixed answer.
#[test]
fn the_refutation_of_the_paper_bound_at_0_0159_is_proved() {
    let sw = Swimmer::paper_helix();
    let c = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(53)).unwrap();
    let e = formula_relative_error(&sw, &c).unwrap();
    assert!(e.mig() > 0.0198, "relative error ∈ {:?}", e.bounds_decimal(12));
    let f = formula_certificate(&sw, &c).unwrap();
    assert_eq!(f.paper_bound, Some(0.0198));
    assert_eq!(f.paper_bound_verdict, Some(ProvedVerdict::RefutedProved));
    assert!(f.relative_error_lo <= e.mid_f64() && e.mid_f64() <= f.relative_error_hi);
    // the planted claim: the formula's error is within 10⁻³ of the enclosure's
    // centre, which the certificate proves; 10⁻¹⁰ off is refuted
    assert!(e.sub(&BMp::exact(e.mid_f64(), 256)).mag() < 1e-3);
    assert!(e.sub(&BMp::exact(e.mid_f64() + 1e-10, 256)).mig() > 0.0);
    // a = 0.0208: refuted near the right end of its range (ψ = 2.85), proved
    // to hold on the left (ψ = 0.2)
    for (psi, want) in [("2.85", ProvedVerdict::RefutedProved), ("0.2", ProvedVerdict::Proved)] {
        let c = certify_period_str(&sw, "0.0208", psi, &ProveOptions::at(53)).unwrap();
        let f = formula_certificate(&sw, &c).unwrap();
        assert_eq!(f.paper_bound, Some(0.0291));
        assert_eq!(f.paper_bound_verdict, Some(want), "ψ = {psi}: {f:?}");
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let sw = Swimmer::paper_helix();
    for (a, psi) in [("-1", "0.2"), ("0.01", "3.5"), ("x", "0.2"), ("0.01", "nan")] {
        let e = certify_period_str(&sw, a, psi, &ProveOptions::at(53)).unwrap_err();
        assert!(matches!(e, ProofError::Input(_)), "{a} {psi}: {e}");
    }
    // a relative equilibrium (inside the band π/2 ± ι at small a) has no orbit
    let e = certify_period_str(&sw, "1e-3", "1.5", &ProveOptions::at(53)).unwrap_err();
    assert!(matches!(e, ProofError::NoCandidate(_)), "{e}");
}


fn run_cli(args: &[&str]) -> (i32, serde_json::Value) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_magswim")).args(args).output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null);
    (out.status.code().unwrap_or(-1), v)
}

/// `magswim prove-orbit --format json`: the documented fields for a proof;
/// `"proved": false`, a reason and exit status 1 for a point without an
/// orbit, never a number presented as a proof.
#[test]
fn prove_orbit_command_json() {
    let (code, v) = run_cli(&["prove-orbit", "--a", "0.0208", "--psi", "0.2", "--format", "json"]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["proved"], true);
    for k in ["period_lo", "period_hi", "width", "multipliers", "stable", "seconds"] {
        assert!(!v[k].is_null(), "{k} missing in {v}");
    }
    let lo: f64 = v["period_lo"].as_str().unwrap().parse().unwrap();
    let hi: f64 = v["period_hi"].as_str().unwrap().parse().unwrap();
    assert!(lo < hi && hi - lo < 1e-8 * hi);
    let (code, v) = run_cli(&["prove-orbit", "--a", "1e-3", "--psi", "1.5", "--format", "json"]);
    assert_eq!(code, 1, "{v}");
    assert_eq!(v["proved"], false);
    assert!(v["reason"].as_str().unwrap().contains("candidate"), "{v}");
    assert!(v.get("period_lo").is_none());
}

/// `verify --certify`: the refutation of the paper's bound carries a proof at
/// its refuting point, and the period claim an enclosure of its error.
#[test]
fn verify_certify_proves_the_refutation() {
    let (code, v) = run_cli(&["verify", "--quick", "--only", "low-a/pa", "--certify", "--format", "json"]);
    assert_eq!(code, 0);
    let c = v["claims"].as_array().unwrap().iter().find(|c| c["claim"] == "low-a/paper-error-bounds").unwrap();
    assert_eq!(c["verdict"], "refuted");
    let k = &c["certificate"];
    assert_eq!(k["decision"], "refuted (proved)", "{k}");
    assert!(k["relative_error_lo"].as_f64().unwrap() > k["bound"].as_f64().unwrap());
    // the measured error at the point (the bound claim's measurement is the
    // relative error itself) lies inside the proved enclosure
    let p = c["points"].as_array().unwrap().iter().find(|p| p["a"] == k["a"] && p["psi"] == k["psi"]).unwrap();
    let e = p["measured"][0].as_f64().unwrap();
    let (lo, hi) = (k["relative_error_lo"].as_f64().unwrap(), k["relative_error_hi"].as_f64().unwrap());
    assert!(lo.abs().min(hi.abs()) <= e * (1.0 + 1e-6) && e <= lo.abs().max(hi.abs()) * (1.0 + 1e-6), "{e} vs [{lo}, {hi}]");
}
