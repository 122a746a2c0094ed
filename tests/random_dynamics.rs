//! Quick property versions of the dynamic claims of sections 4 and 5 over
//! random swimmers: `high-a/drift-rate` and `small-psi/u1` run
//! their quick convergence study (the same points, rungs and verdict rules
//! as `magswim verify --quick`) on swimmers drawn by
//! `common::swimmer_wide()` (σ₂ ≥ 0.05, σ₁/σ₂ ≥ 1.05, every ι and ζ), and
//! must be `confirmed`. The low-a period is the third, in
//! `tests/random_swimmers.rs`. A failing case is a finding: proptest shrinks
//! it and writes it to `tests/random_dynamics.proptest-regressions`.

use crate::common;

use magswim::claims::engine::{Verdict, run_points};
use magswim::claims::registry;
use proptest::prelude::*;

fn claim(id: &str) -> Box<dyn magswim::claims::Claim> {
    registry::all().into_iter().find(|c| c.info().id == id).expect("a registered claim")
}

proptest! {
    #![proptest_config(common::seeded(16, "random_dynamics/1"))]

    /// `high-a/drift-rate` (tau eq): the slow rotation rate of the body
    /// about the average field is −ς σ₁σ₂ sin²ψ / (2 a cos ι) to O(1/a²)
    /// relative, measured by section sampling over a ∝ 2ᵏ · max(σ₁, 1).
    #[test]
    fn high_a_drift_rate_on_random_swimmers(sw in common::swimmer_wide()) {
        let c = claim("high-a/drift-rate");
        let r = run_points(c.as_ref(), &sw, &c.study_points(&sw, true)).unwrap();
        prop_assert_eq!(r.verdict, Verdict::Confirmed, "{} (order {:?}) for {:?}", r.reason, r.measured_order, sw);
    }

    /// `small-psi/u1` (smallpsi-u1): the printed first-order tilt u⁽¹⁾ of
    /// the body against the measured one, O(ε) relative, over the quick ε
    /// sweep at the largest a of the quick study.
    #[test]
    fn small_psi_u1_on_random_swimmers(sw in common::swimmer_wide()) {
        let c = claim("small-psi/u1");
        let r = run_points(c.as_ref(), &sw, &c.study_points(&sw, true)).unwrap();
        prop_assert_eq!(r.verdict, Verdict::Confirmed, "{} (order {:?}) for {:?}", r.reason, r.measured_order, sw);
    }
}


/// Inconclusive verdicts per claim over the swimmers of
/// `every_claim_on_random_swimmers`.
static INCONCLUSIVE: std::sync::Mutex<std::collections::BTreeMap<String, usize>> = std::sync::Mutex::new(std::collections::BTreeMap::new());

/// At most one of the three swimmers may leave a claim inconclusive (every
/// claim: `low-a/infinite-period`, once exempt, decides since its study
/// runs at a ≪ its smallest δψ, `tolerances::INFINITE_PERIOD_A_PER_DELTA`).
const MAX_INCONCLUSIVE_PER_CLAIM: usize = 1;


proptest! {
    // a quick `verify` of every claim takes 3–5 s per swimmer on 2 cores
    #![proptest_config(ProptestConfig { max_shrink_iters: 4, ..common::seeded(3, "random_dynamics/every-claim") })]

    /// Every claim's quick study on a random swimmer: no claim outside the
    /// paper's misprints is refuted, re-judging the unperturbed measurements
    /// gives the same verdict, and every confirmed asymptotic study with a
    /// nonzero prediction refutes every sign flip of a component that carries
    /// 5 % of it, and a 1 % change of its prediction (both signs) wherever its
    /// own error nearest the limit is below 0.1 % of the quantity, and the
    /// same of every term of its prediction; a claim may be inconclusive on
    /// at most one of the swimmers (a study
    /// whose asymptotic error is still larger cannot see 1 %: it must see
    /// 10 %; e.g. the mismatch x of a body with small ι, whose O(1/a) error is
    /// large against x itself).
    #[test]
    fn every_claim_on_random_swimmers(sw in common::swimmer_wide()) {
        let rep = magswim::report::verify(&sw, true, &|_| {}).unwrap();
        let mut weak = Vec::new();
        for c in &rep.claims {
            if !common::PRINTED_MISPRINTS.contains(&c.claim.as_str()) {
                prop_assert_ne!(c.verdict, Verdict::Refuted, "{}: {} for {:?}", c.claim, c.reason, sw);
            }
            if let Some(p) = &c.power {
                let numeric = if c.verdict == Verdict::Proved { Verdict::Confirmed } else { c.verdict };
                prop_assert_eq!(p.unperturbed, numeric, "{}", c.claim);
                let nonzero = c.points.iter().any(|q| q.predicted.iter().any(|v| *v != 0.0));
                let asymptotic = matches!(c.kind, magswim::claims::ClaimKind::Asymptotic { .. });
                let nearest = c
                    .points
                    .iter()
                    .filter(|q| q.resolved && q.param.is_finite())
                    .min_by(|a, b| a.param.total_cmp(&b.param))
                    .map_or(f64::INFINITY, |q| q.rel_error);
                let required = if nearest <= 1e-3 { 1e-2 } else { 1e-1 };
                if c.verdict == Verdict::Confirmed && nonzero && asymptotic
                    && (!p.smallest_relative_detected.is_some_and(|d| d <= required) || p.sign_flips_detected < p.sign_flips)
                {
                    weak.push(format!("{}: {:?}", c.claim, p));
                }
                // every term of a confirmed study's prediction: its sign flip
                // is refuted, and 1 % of it wherever the study's own error
                // allows 1 % of the whole
                if c.verdict == Verdict::Confirmed && nonzero && asymptotic {
                    for t in p.terms.iter().filter(|t| !t.vanishes) {
                        if !t.sign_flip_detected || (required <= 1e-2 && !t.one_percent_detected) {
                            weak.push(format!("{}: term {}: {:?}", c.claim, t.name, t));
                        }
                    }
                }
            }
            // a claim that applies decides: inconclusive only where its
            // numbers cannot (counted over the swimmers, bounded below)
            if c.verdict == Verdict::Inconclusive {
                let mut n = INCONCLUSIVE.lock().unwrap();
                *n.entry(c.claim.clone()).or_insert(0) += 1;
                prop_assert!(n[&c.claim] <= MAX_INCONCLUSIVE_PER_CLAIM, "{} inconclusive on {} swimmers (at most {MAX_INCONCLUSIVE_PER_CLAIM}): {}", c.claim, n[&c.claim], c.reason);
            }
        }
        eprintln!("{:?}: σ₁ {:.4} σ₂ {:.4} ι {:.4} ζ {:.4}\n{}", sw.spec, sw.d.sigma1, sw.d.sigma2, sw.d.iota, sw.d.zeta, magswim::report::render_snapshot(&rep));
        prop_assert!(weak.is_empty(), "weak studies for {:?}:\n{}", sw, weak.join("\n"));
    }
}

/// The deep run: the quick study of every claim on the 200 survey swimmers
/// of seed 2026 (jobs 0–199, `magswim survey --swimmers 200 --seed 2026
/// --quick`, the swimmers `magswim swimmer random` writes), judged as the
/// population check of `docs/population.md`: no claim outside the printed
/// misprints refuted on any swimmer, and at most 5 % of the swimmers
/// inconclusive per claim. About 15 minutes on 2 cores:
/// `cargo test --release --test suite -- --ignored --nocapture random_dynamics::deep_run`.
#[test]
#[ignore = "200 swimmers, every claim's quick study: about 15 minutes on 2 cores"]
fn deep_run_every_claim_on_200_survey_swimmers() {
    use magswim::survey::{SurveySpec, run_job};
    use rayon::prelude::*;
    let n = 200;
    let spec = SurveySpec::new(n, 2026, None, true).unwrap();
    let claims = spec.claims();
    let start = std::time::Instant::now();
    let rows: Vec<_> = (0..n).into_par_iter().flat_map_iter(|j| run_job(&spec, &claims, j).unwrap()).collect();
    let mut refuted = Vec::new();
    let mut inconclusive: std::collections::BTreeMap<&str, usize> = std::collections::BTreeMap::new();
    for r in &rows {
        if r.verdict == "refuted" && !common::PRINTED_MISPRINTS.contains(&r.claim.as_str()) {
            refuted.push(format!("job {} {}: {}", r.job, r.claim, r.reason));
        }
        if r.verdict == "inconclusive" || r.verdict == "contradiction" {
            *inconclusive.entry(r.claim.as_str()).or_insert(0) += 1;
        }
    }
    eprintln!(
        "deep run: {} rows of {n} swimmers in {:.0} s; refutations outside the misprints: {}; inconclusive or contradiction per claim: {inconclusive:?}",
        rows.len(),
        start.elapsed().as_secs_f64(),
        refuted.len()
    );
    assert!(refuted.is_empty(), "refuted outside the printed misprints:\n{}", refuted.join("\n"));
    for (claim, k) in &inconclusive {
        assert!(*k * 20 <= n, "{claim} inconclusive on {k} of {n} swimmers (at most 5 %)");
    }
}
