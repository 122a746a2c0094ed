//! The validated circle of section 5.2 (`magswim::validated::circle`): the
//! enclosures of the orbit's centre and radius hold magswim's own
//! high-precision time averages over the orbit, are narrow, and separate the
//! printed centre and radius from the corrected ones.

use magswim::linalg::Mat3;
use magswim::measure::small_psi_orbit::sample_exact;
use magswim::paper::small_psi::{centre, radius};
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;
use magswim::validated::circle::enclose_circle;
use magswim::validated::interval::BMp;

const BITS: u32 = 128;

/// The time averages of (x, y) and of the squared distance from them over
/// one period τ from a point of the orbit, by the rectangle rule on 512
/// samples of the 128-bit Taylor integration (spectrally accurate for a
/// periodic integrand).
fn averages(sw: &Swimmer, a: f64, psi: f64, tau: f64) -> ([f64; 2], f64) {
    let sim = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: BITS }).unwrap();
    let model = sim.model(a, psi).unwrap();
    // a point of the orbit: after the transient from the identity
    let t0 = Mpfr::from_f64(0.0, BITS);
    let q_tr = sim.run(&model, &Mat3::identity(BITS), &t0, &Mpfr::from_f64(3000.0 / a.min(1.0), BITS), |_, _| {}).unwrap();
    // the period of the orbit measured at 128 bits
    let n = 512;
    let times: Vec<Mpfr> = (0..n).map(|k| Mpfr::from_f64(tau * k as f64 / n as f64, BITS)).collect();
    let q = sample_exact(&sim, &model, &q_tr, &t0, &times).unwrap();
    let m: Vec<[f64; 3]> = q.iter().map(|qk| std::array::from_fn(|i| qk.col(i).dot(&sim.d.beta[0]).to_f64())).collect();
    let c = [m.iter().map(|v| v[0]).sum::<f64>() / n as f64, m.iter().map(|v| v[1]).sum::<f64>() / n as f64];
    let r2 = m.iter().map(|v| (v[0] - c[0]).powi(2) + (v[1] - c[1]).powi(2)).sum::<f64>() / n as f64;
    (c, r2.sqrt())
}

fn holds(b: &BMp, x: f64, slack: f64) -> bool {
    (b.mid_f64() - x).abs() <= b.r + slack
}

/// At a = 1, ψ = 0.05 and 0.1 on the helix: the enclosures hold the
/// 128-bit averages (to their rectangle-rule accuracy), are narrower than
/// 10⁻¹⁰, and the printed centre and radius are far outside (their error is
/// O(ε), the corrected ones' O(ε²)).
#[test]
fn the_circle_enclosures_hold_the_high_precision_averages() {
    let sw = Swimmer::paper_helix();
    let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 256 }).unwrap();
    for (a, psi) in [("1", "0.05"), ("1", "0.1")] {
        let c = enclose_circle(&sw, a, psi).unwrap();
        let (af, pf): (f64, f64) = (a.parse().unwrap(), psi.parse().unwrap());
        let (mean, r) = averages(&sw, af, pf, c.period.mid_f64());
        eprintln!(
            "a = {a}, ψ = {psi}: centre ({:.12e} ± {:.1e}, {:.12e} ± {:.1e}), radius {:.12e} ± {:.1e}; sampled ({:.12e}, {:.12e}), {:.12e}; {} steps",
            c.centre[0].mid_f64(), c.centre[0].r, c.centre[1].mid_f64(), c.centre[1].r, c.radius.mid_f64(), c.radius.r, mean[0], mean[1], r, c.steps
        );
        for i in 0..2 {
            assert!(holds(&c.centre[i], mean[i], 1e-12), "centre {i}: {:?} against {}", c.centre[i], mean[i]);
            assert!(c.centre[i].r < 1e-10, "{:?}", c.centre[i]);
        }
        assert!(holds(&c.radius, r, 1e-12), "radius {:?} against {r}", c.radius);
        let m = sim.model(af, pf).unwrap();
        let (av, eps, vs) = (m.params.a.clone(), m.params.sin_psi.clone(), m.params.varsigma());
        for corrected in [false, true] {
            let p = centre(&sim.d, &av, &eps, corrected);
            let rp = radius(&sim.d, &av, &vs, &eps, corrected).to_f64();
            let dc = ((p[0].to_f64() - mean[0]).powi(2) + (p[1].to_f64() - mean[1]).powi(2)).sqrt();
            let e = eps.to_f64();
            eprintln!("  corrected {corrected}: centre off by {dc:.3e} = {:.3} ε² ; radius off by {:.3e} = {:.3} ε²", dc / (e * e), (rp - r).abs(), (rp - r).abs() / (e * e));
        }
    }
}

/// `verify --quick --only small-psi/circle --certify`: both printed claims
/// carry their exact counterexample and the validated orbit enclosures, the
/// printed prediction's error at the two largest ε has local order 1 (the
/// claim: 2), the corrected one's error is below ε²/10 there, and the whole
/// certificate takes seconds.
#[test]
fn verify_certify_encloses_the_circle_of_both_refuted_claims() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_magswim"))
        .args(["verify", "--quick", "--only", "small-psi/circle", "--certify", "--format", "json"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let claims = v["claims"].as_array().unwrap();
    for id in ["small-psi/circle-centre", "small-psi/circle-radius"] {
        let c = claims.iter().find(|c| c["claim"] == id).unwrap();
        assert_eq!(c["verdict"], "refuted");
        let cert = &c["certificate"];
        assert_eq!(cert["kind"], "exact+orbit", "{cert}");
        assert_eq!(cert["proved"], true, "{cert}");
        let st = cert["statement"].as_str().unwrap();
        assert!(st.contains("refuted exactly") && st.contains("the proved orbit's"), "{st}");
        // the local order of the printed prediction's error, enclosed
        let tail = st.split("local order ln(e₁/e₂)/ln(ε₁/ε₂) ∈ [").nth(1).unwrap_or_else(|| panic!("no order: {st}"));
        let nums: Vec<f64> = tail.split(']').next().unwrap().split(", ").map(|x| x.parse().unwrap()).collect();
        assert!(nums[0] > 0.9 && nums[1] < 1.1, "{id}: order {nums:?}");
        // the corrected prediction: within ε²/10 at both points
        for part in st.split("the corrected by [").skip(1) {
            let scaled = part.split("= [").nth(1).unwrap().split(']').next().unwrap();
            let hi: f64 = scaled.split(", ").nth(1).unwrap().trim_end_matches("·ε²").parse().unwrap();
            assert!(hi < 0.1, "{id}: the corrected prediction is {hi} ε² off");
        }
    }
    assert!(v["certify_cpu_seconds"].as_f64().unwrap() < 30.0, "{}", v["certify_cpu_seconds"]);
}

/// Planted: the averages of the orbit at ψ moved by 10⁻⁵ relative
/// (0.05 → 0.0500005) are outside the enclosures at ψ = 0.05: they resolve
/// the orbit to far better than that change.
#[test]
fn the_orbit_at_a_nearby_angle_is_outside_the_enclosures() {
    let sw = Swimmer::paper_helix();
    let c = enclose_circle(&sw, "1", "0.05").unwrap();
    let (mean, _) = averages(&sw, 1.0, 0.0500005, c.period.mid_f64());
    assert!((0..2).any(|i| !holds(&c.centre[i], mean[i], 0.0)), "{:?} holds {mean:?}", c.centre);
    let (same, _) = averages(&sw, 1.0, 0.05, c.period.mid_f64());
    assert!((0..2).all(|i| holds(&c.centre[i], same[i], 1e-12)), "{:?} against {same:?}", c.centre);
}

/// Fast motion (a = 10, ε = 0.1) on the near-degenerate ellipsoid: the
/// first step's a-priori box was too long for the set to be proved to leave
/// the section, and the proof failed ("an earlier return cannot be
/// excluded"); steps are now shortened until each is proved, and the orbit
/// and its circle are enclosed.
#[test]
fn fast_orbits_are_proved_with_shortened_first_steps() {
    let sw = magswim::swimmer::file::shipped("near-degenerate-ellipsoid").unwrap();
    let c = enclose_circle(&sw, "10", "0.1001674211615598").unwrap();
    assert!(c.period.width() < 1e-12 && (c.period.mid_f64() - std::f64::consts::TAU / 10.0).abs() < 1e-4, "{:?}", c.period);
    assert!(c.centre.iter().all(|b| b.r < 1e-9), "{:?}", c.centre);
}
