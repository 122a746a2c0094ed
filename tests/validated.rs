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
/// values, and stability is proved (the cycle is strongly attracting); with
/// `tight_multipliers` (DP over K(X₂) instead of X) they are a thousandfold
/// tighter and still hold them.
#[test]
fn multipliers_hold_the_shooting_values() {
    let sw = Swimmer::paper_helix();
    let loose = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(53)).unwrap();
    let mut opts = ProveOptions::at(53);
    opts.tight_multipliers = true;
    let tight = certify_period_str(&sw, "0.0159", "2.80", &opts).unwrap();
    let radius = |c: &magswim::validated::PeriodCertificate| {
        c.multipliers.iter().map(|m| if let Multiplier::Disc { radius } = m { *radius } else { f64::NAN }).fold(0.0, f64::max)
    };
    assert!(radius(&tight) < 1e-6 && radius(&tight) * 1e3 < radius(&loose), "{} against {}", radius(&tight), radius(&loose));
    let b = continue_swimmer(&sw, &BranchSpec::psi(0.0159, 2.80, 2.81).starting(StartFrom::LowAFormula)).unwrap();
    let p = &b.branch.points[0];
    let shoot = p.floquet.nontrivial();
    assert_eq!(shoot.len(), 2);
    for c in [&loose, &tight] {
        assert_eq!(c.stable, Some(true));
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

// ------------------------------------------------------------ precision

/// The radii are doubles: 2^−prec is carried exactly up to 1000 bits, and
/// above the bound stays 2⁻¹⁰⁰⁰ (larger than the true error, so sound).
/// 1/3 at 1010 bits: its rounding error (≈ 2⁻¹⁰¹²) lies inside the radius —
/// a radius of 2⁻¹⁰⁷⁴ (the smallest subnormal, the old floor) would not
/// hold it. The commands refuse more than 1000 bits with the reason.
#[test]
fn precision_cap_is_sound_and_refused_above() {
    use magswim::validated::interval::{MAX_PRECISION, check_precision, unit_roundoff};
    assert_eq!(MAX_PRECISION, 1000);
    assert_eq!(unit_roundoff(1000), 2f64.powi(-1000));
    assert_eq!(unit_roundoff(1010), 2f64.powi(-1000));
    assert_eq!(unit_roundoff(53), 2f64.powi(-53));
    assert!(check_precision(1000).is_ok());
    let e = check_precision(1001).unwrap_err();
    assert!(e.to_string().contains("1000") && e.to_string().contains("radii"), "{e}");
    for prec in [999u32, 1000, 1010, 2000] {
        let third = BMp::exact(1.0, prec).div(&BMp::exact(3.0, prec));
        let exact = rug::Float::with_val(4096, rug::Rational::from((1, 3)));
        let err = rug::Float::with_val(4096, &third.m - &exact).abs();
        assert!(err > 0 && err <= third.r, "{prec} bits: error {err:e} > radius {:e}", third.r);
        if prec <= 1010 {
            assert!(err > 5e-324, "the planted floor 2^-1074 would miss it at {prec} bits");
        }
    }
    // the proof and the command refuse 1010 bits
    let sw = Swimmer::paper_helix();
    let e = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(1010)).unwrap_err();
    assert!(matches!(e, ProofError::Precision(_)), "{e}");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_magswim"))
        .args(["prove-orbit", "--a", "0.0159", "--psi", "2.80", "--precision", "1010"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("precision 1010 bits exceeds 1000 bits") && err.contains("--precision 1000"), "{err}");
}

// ------------------------------------------------------ validated model

use magswim::validated::equilibrium::{certify_equilibrium, certify_no_equilibrium};
use magswim::validated::model::{ValidatedModel, ball_holds, verified_inverse};

/// The enclosure of P from the decimals holds the P that MPFR computes at
/// 1024 bits from the same decimals, for every shipped swimmer, and is
/// narrow (radius < 10⁻⁷⁰ at 288 bits).
#[test]
fn validated_p_holds_the_high_precision_p() {
    for name in magswim::swimmer::file::shipped_names() {
        let sw = magswim::swimmer::file::shipped(name).unwrap();
        let m = ValidatedModel::new(&sw, 288).unwrap();
        let d = sw.derived_at::<Mpfr>(1024).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                assert!(ball_holds(&m.p[i][j], &d.p.0[i][j].0), "{name} P[{i}][{j}]");
                assert!(m.p[i][j].r < 1e-70, "{name} P[{i}][{j}] radius {:e}", m.p[i][j].r);
            }
        }
        assert!(ball_holds(&m.cos_iota, &d.cos_iota.0), "{name} cos ι {:?} vs {}", m.cos_iota, d.cos_iota.0);
        assert!(ball_holds(&m.iota, &d.iota.0), "{name} ι {:?} vs {}", m.iota, d.iota.0);
        // the planted error: the largest entry of P moved by 10⁻¹⁵ relative is outside
        let (i, j) = (0..9).map(|k| (k / 3, k % 3)).max_by(|x, y| d.p.0[x.0][x.1].0.to_f64().abs().total_cmp(&d.p.0[y.0][y.1].0.to_f64().abs())).unwrap();
        let moved = rug::Float::with_val(1024, &d.p.0[i][j].0 * rug::Float::with_val(1024, 1.0 + 1e-15));
        assert!(!ball_holds(&m.p[i][j], &moved), "{name}");
    }
}

/// The decimals are enclosed as written, not as their doubles: 0.1736 (the
/// paper helix's moment) is inside its ball and the double 0.1736 is not.
#[test]
fn decimals_are_enclosed_as_typed() {
    let sw = Swimmer::paper_helix();
    let m = ValidatedModel::new(&sw, 256).unwrap();
    let typed = rug::Float::with_val(1024, rug::Float::parse("0.1736").unwrap());
    let as_double = rug::Float::with_val(1024, 0.1736f64);
    let b = magswim::validated::model::enclose_decimal(&sw.moment_input[1], "m", 256).unwrap();
    assert!(ball_holds(&b, &typed));
    assert!(!ball_holds(&b, &as_double), "the f64 parse must not be what is enclosed");
    assert!(m.inverse_residual.unwrap() < 1e-60);
    // a decimal whose text is not its value is refused
    let mut bad = sw.clone();
    bad.matrix[0][0].text = "12.4655".into();
    assert!(matches!(ValidatedModel::new(&bad, 128), Err(ProofError::Unvalidated(_))));
}

/// A matrix that cannot be validated is refused: singular, or so wide that
/// ‖I − R·X‖∞ ≥ 1.
#[test]
fn unvalidated_matrices_are_refused() {
    let b = |x: f64, r: f64| BMp::new(rug::Float::with_val(128, x), r);
    let singular = vec![vec![b(1.0, 0.0), b(1.0, 0.0)], vec![b(1.0, 0.0), b(1.0, 0.0)]];
    assert!(matches!(verified_inverse(&singular, 128, "X"), Err(ProofError::Unvalidated(_))));
    // [[1 ± 1.2, 0], [0, 1]] holds singular matrices
    let wide = vec![vec![b(1.0, 1.2), b(0.0, 0.0)], vec![b(0.0, 0.0), b(1.0, 0.0)]];
    let e = verified_inverse(&wide, 128, "X").unwrap_err();
    assert!(e.to_string().contains("cannot be validated"), "{e}");
    // a well-conditioned one: the inverse of [[2, 1], [1, 3]] is [[3, −1], [−1, 2]]/5
    let ok = vec![vec![b(2.0, 0.0), b(1.0, 0.0)], vec![b(1.0, 0.0), b(3.0, 0.0)]];
    let (x, beta) = verified_inverse(&ok, 128, "X").unwrap();
    assert!(beta < 1e-30);
    let fifth = |n: i32| rug::Float::with_val(512, rug::Rational::from((n, 5)));
    assert!(ball_holds(&x[0][0], &fifth(3)) && ball_holds(&x[0][1], &fifth(-1)) && ball_holds(&x[1][1], &fifth(2)));
    assert!(!ball_holds(&x[0][0], &rug::Float::with_val(512, 0.6f64)));
}

/// A planted error in the non-rigorous derived data (every P of
/// `swimmer/derived.rs` multiplied by 1 + 10⁻⁵) reaches the candidate orbit
/// but not the proof: the proved enclosure still holds the unplanted 256-bit
/// period, more than 10⁴ of its widths away from where the planted P puts it;
/// the planted P lies outside the validated enclosure of P.
#[test]
fn a_planted_error_in_the_derived_p_does_not_reach_the_proof() {
    use magswim::swimmer::derived::with_planted_p_error;
    let sw = Swimmer::paper_helix();
    let t256 = period_256(&sw, 0.0159, 2.80);
    let (c, planted_p, planted_t) = with_planted_p_error(1e-5, || {
        let c = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(53)).unwrap();
        (c, sw.derived_at::<Mpfr>(512).unwrap().p, period_256(&sw, 0.0159, 2.80))
    });
    assert!(contains(&c.period, &t256), "[{}, {}] vs {}", c.period_lo, c.period_hi, t256.m);
    // the plant did reach the non-rigorous path …
    let shift = planted_t.sub(&t256).mag() / t256.mid_f64();
    assert!(shift > 1e-7 && shift > 1e4 * c.relative_width, "{shift:e}");
    assert!(!contains(&c.period, &planted_t));
    // … and the old route (P from derived_at with a margin) would have taken it
    let m = ValidatedModel::new(&sw, 85).unwrap();
    assert!(!ball_holds(&m.p[0][1], &planted_p.0[0][1].0));
}

// ------------------------------------------------------ formula (periodlowa)

/// (periodlowa) enclosed on the validated model holds the formula evaluated
/// at 1024 bits; at the band edge ψ = π/2 − ι (nearest double) and inside
/// the band it is refused, not evaluated.
#[test]
fn formula_enclosure_and_its_refusal_at_the_band_edge() {
    use magswim::validated::model::FormulaEnclosure;
    let sw = Swimmer::paper_helix();
    let m = ValidatedModel::new(&sw, 200).unwrap();
    let f: FormulaEnclosure = m.period_formula("0.0159", "2.80").unwrap();
    let d = sw.derived_at::<Mpfr>(1024).unwrap();
    let p = magswim::dynamics::Params::<Mpfr>::new(
        <Mpfr as magswim::real::Real>::parse_decimal("0.0159", 1024).unwrap(),
        <Mpfr as magswim::real::Real>::parse_decimal("2.80", 1024).unwrap(),
    )
    .unwrap();
    let t = magswim::paper::low_a::period_formula(&d, &p);
    assert!(ball_holds(&f.period, &t.0));
    assert!(f.relative_width() < 1e-50 && f.product_lo > 0.0);
    // the edge π/2 − ι to 70 digits: closer than the enclosure of ι resolves
    let d400 = sw.derived_at::<Mpfr>(400).unwrap();
    let edge_f = rug::Float::with_val(400, rug::Float::with_val(400, rug::float::Constant::Pi) / 2u32) - &d400.iota.0;
    let edge = edge_f.to_string_radix(10, Some(70));
    for psi in [edge.as_str(), "1.2", "1.5707963"] {
        let e = m.period_formula("0.0159", psi).unwrap_err();
        assert!(matches!(e, ProofError::FormulaSingular(_)), "{psi}: {e}");
    }
    // close to the edge but provably outside: enclosed, and wider
    let near = format!("{:?}", std::f64::consts::FRAC_PI_2 - sw.d.iota - 1e-6);
    let g = m.period_formula("0.0159", &near).unwrap();
    assert!(g.product_lo > 0.0 && g.product_lo < 1e-5 && g.relative_width() > f.relative_width());
}

// ------------------------------------------------------ equilibria, integral sign

/// `low-a/equilibrium-interval-iota` predicts periodic orbits at ψ = π/4 <
/// ι (paper helix, ι ≈ 1.128); a stable relative equilibrium is proved
/// there. Planted: the same guess at ψ = 0.3 (outside the band: no
/// equilibrium) is not proved.
#[test]
fn a_stable_relative_equilibrium_is_proved_where_the_interval_predicts_orbits() {
    let sw = Swimmer::paper_helix();
    let model = ValidatedModel::new(&sw, 85).unwrap();
    let a = 0.05 * sw.d.sigma2;
    let psi = std::f64::consts::FRAC_PI_4;
    let m = magswim::dynamics::Model::new(sw.d.p.clone(), magswim::dynamics::Params::new(a, psi).unwrap());
    let eqs = magswim::fixed_points::all_equilibria(&m, &sw.d);
    let stable = eqs.iter().find(|e| e.stable).expect("a stable equilibrium");
    let c = certify_equilibrium(&model, &format!("{a:?}"), &format!("{psi:?}"), &stable.q).unwrap();
    assert_eq!(c.stable, Some(true), "{c:?}");
    assert!(c.radius < 1e-10 && c.hurwitz_lo.iter().all(|&h| h > 0.0));
    // the unstable one is proved unstable
    if let Some(u) = eqs.iter().find(|e| !e.stable) {
        let cu = certify_equilibrium(&model, &format!("{a:?}"), &format!("{psi:?}"), &u.q).unwrap();
        assert_eq!(cu.stable, Some(false), "{cu:?}");
    }
    assert!(certify_equilibrium(&model, &format!("{a:?}"), "0.3", &stable.q).is_err());
    // the exclusion of equilibria fails where one was just proved
    assert!(certify_no_equilibrium(&model, &format!("{a:?}"), &format!("{psi:?}")).is_err());
}

/// On the generic body (ι < π/4) the closing sentence predicts stable
/// equilibria at ψ = π/4 ∈ [ι, π − ι]; it is proved that no relative
/// equilibrium exists there. Planted: at ψ = π/2, inside the band, where
/// equilibria exist, the exclusion fails.
#[test]
fn no_relative_equilibrium_is_proved_where_the_interval_predicts_one() {
    let sw = magswim::swimmer::file::shipped("generic-body").unwrap();
    assert!(sw.d.iota < std::f64::consts::FRAC_PI_4 && (std::f64::consts::FRAC_PI_4 - std::f64::consts::FRAC_PI_2).abs() > sw.d.iota);
    let model = ValidatedModel::new(&sw, 85).unwrap();
    let a = format!("{:?}", 0.05 * sw.d.sigma2);
    let n = certify_no_equilibrium(&model, &a, &format!("{:?}", std::f64::consts::FRAC_PI_4)).unwrap();
    assert!(n.cells >= 6);
    // the non-rigorous search agrees: no equilibrium at π/4, some at π/2
    let at = |psi: f64| {
        let m = magswim::dynamics::Model::new(sw.d.p.clone(), magswim::dynamics::Params::new(0.05 * sw.d.sigma2, psi).unwrap());
        magswim::fixed_points::all_equilibria(&m, &sw.d).len()
    };
    assert_eq!(at(std::f64::consts::FRAC_PI_4), 0);
    assert!(at(std::f64::consts::FRAC_PI_2) > 0);
    assert!(certify_no_equilibrium(&model, &a, &format!("{:?}", std::f64::consts::FRAC_PI_2)).is_err());
}

// ------------------------------------------------------ verify --certify

/// The README's example, `verify --quick --only low-a/p --certify`: it
/// finishes, every refuted claim carries a certificate, the proved ones say
/// `proved: true`, and the certificates take seconds.
#[test]
fn readme_certify_example_certifies_every_refutation() {
    let (code, v) = run_cli(&["verify", "--quick", "--only", "low-a/p", "--certify", "--format", "json"]);
    assert_eq!(code, 0, "{v}");
    let claims = v["claims"].as_array().unwrap();
    let certify_s = v["certify_seconds"].as_f64().unwrap();
    let certify_cpu = v["certify_cpu_seconds"].as_f64().unwrap();
    for c in claims {
        if c["verdict"] == "refuted" {
            assert!(!c["certificate"].is_null(), "{} refuted without a certificate", c["claim"]);
            assert_eq!(c["certificate"]["proved"], true, "{}: {}", c["claim"], c["certificate"]);
        }
    }
    let get = |id: &str| claims.iter().find(|c| c["claim"] == id).unwrap();
    let peb = &get("low-a/paper-error-bounds")["certificate"];
    assert_eq!(peb["decision"], "refuted (proved)", "{peb}");
    let per = &get("low-a/period")["certificate"];
    assert_eq!(per["proved"], true, "{per}");
    let st = per["statement"].as_str().unwrap();
    assert!(st.contains("measured error lies inside") && !st.contains("OUTSIDE"), "{per}");
    assert!(st.contains("local order"), "{per}");
    let pi = &get("low-a/period-integral")["certificate"];
    assert_eq!(pi["kind"], "integral-sign", "{pi}");
    // the certificates within 30 s of the report: in CPU seconds (all
    // threads), which a machine shared with other builds does not inflate
    assert!(certify_cpu < 30.0, "the certificates took {certify_cpu:.1} s of CPU ({certify_s:.1} s wall)");
}

/// Where the orbit is only mildly attracting (generic body, a = 0.5,
/// ψ = 0.6) the tight stage places its point by Newton's method on
/// P(u) − u, so that 128 bits give a 128-bit enclosure (relative width
/// below 10⁻³³, it was 6·10⁻¹⁹ by iterating P), holding the 256-bit period;
/// planted: that period moved by 10 widths is outside.
#[test]
fn a_mildly_attracting_orbit_is_enclosed_to_the_working_precision() {
    let sw = magswim::swimmer::file::shipped("generic-body").unwrap();
    let c = certify_period_str(&sw, "0.5", "0.6", &ProveOptions::at(128)).unwrap();
    assert!(c.relative_width < 1e-33, "{}", c.relative_width);
    let t256 = period_256(&sw, 0.5, 0.6);
    assert!(contains(&c.period, &t256), "[{}, {}] vs {}", c.period_lo, c.period_hi, t256.m);
    assert!(!contains(&c.period, &t256.add(&BMp::exact(10.0 * c.width, 256))));
}

/// The largest box: uniqueness is proved in boxes ten, a hundred, … times
/// the default until one fails, and the first that fails is named; the
/// period and multipliers are those of the default box. The first box the
/// search cannot prove, given directly as the box, is not proved either:
/// the search's bound is a real limit of the method, not a formality.
#[test]
fn uniqueness_is_proved_in_the_largest_box_the_search_reaches() {
    let sw = Swimmer::paper_helix();
    let plain = certify_period_str(&sw, "0.0159", "2.80", &ProveOptions::at(53)).unwrap();
    let mut opts = ProveOptions::at(53);
    opts.largest_box = true;
    let c = certify_period_str(&sw, "0.0159", "2.80", &opts).unwrap();
    assert!(c.uniqueness_radius >= 100.0 * plain.uniqueness_radius, "{}", c.uniqueness_radius);
    assert_eq!((c.period_lo.as_str(), c.period_hi.as_str()), (plain.period_lo.as_str(), plain.period_hi.as_str()));
    let (failed, why) = c.uniqueness_not_proved.clone().expect("the search stops at a box it cannot prove");
    assert!((failed / c.uniqueness_radius - 10.0).abs() < 1e-9 && !why.is_empty(), "{failed} {why}");
    let mut big = ProveOptions::at(53);
    big.box_radius = failed;
    assert!(certify_period_str(&sw, "0.0159", "2.80", &big).is_err(), "the box of radius {failed} proved directly");
}
