//! The verification report: every claim's study on a swimmer, rendered as a
//! table, Markdown, JSON, or the stable text kept in the snapshots.

use std::fmt::Write as _;

use rayon::prelude::*;

use crate::claims::engine::{ClaimResult, Verdict, study};
use crate::claims::registry;
use crate::error::ClaimError;
use crate::swimmer::Swimmer;

/// The swimmer's headline numbers.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SwimmerSummary {
    /// Name.
    pub name: String,
    /// σ₁.
    pub sigma1: f64,
    /// σ₂.
    pub sigma2: f64,
    /// ι.
    pub iota: f64,
    /// ζ.
    pub zeta: f64,
}

impl SwimmerSummary {
    /// From a swimmer.
    pub fn of(sw: &Swimmer) -> Self {
        SwimmerSummary { name: sw.name.clone(), sigma1: sw.d.sigma1, sigma2: sw.d.sigma2, iota: sw.d.iota, zeta: sw.d.zeta }
    }
}

/// The whole report.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct VerifyReport {
    /// Swimmer.
    pub swimmer: SwimmerSummary,
    /// Quick studies?
    pub quick: bool,
    /// One result per claim, in registry order.
    pub claims: Vec<ClaimResult>,
    /// Wall time.
    pub seconds: f64,
}

impl VerifyReport {
    /// Number of claims with this verdict.
    pub fn count(&self, v: Verdict) -> usize {
        self.claims.iter().filter(|c| c.verdict == v).count()
    }
}

/// Runs every registered claim's study on `sw` (in parallel; the result does
/// not depend on the thread count). `progress` is called once per finished
/// claim with its id.
pub fn verify(sw: &Swimmer, quick: bool, progress: &(dyn Fn(&str) + Sync)) -> Result<VerifyReport, ClaimError> {
    verify_claims(sw, quick, &registry::all(), &|event| {
        if let Progress::Finished(id) = event {
            progress(id)
        }
    })
}

/// A claim's study starting or finishing, as [`verify_claims`] reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress<'a> {
    /// The study of this claim starts.
    Started(&'a str),
    /// The study of this claim is done.
    Finished(&'a str),
}

/// Runs the studies of `claims` on `sw` in parallel, in the order given, and
/// reports each start and end to `progress`.
pub fn verify_claims(
    sw: &Swimmer,
    quick: bool,
    claims: &[Box<dyn crate::claims::Claim>],
    progress: &(dyn Fn(Progress<'_>) + Sync),
) -> Result<VerifyReport, ClaimError> {
    let start = std::time::Instant::now();
    let results: Result<Vec<ClaimResult>, ClaimError> = claims
        .par_iter()
        .map(|c| {
            progress(Progress::Started(c.info().id));
            let r = study(c.as_ref(), sw, quick);
            progress(Progress::Finished(c.info().id));
            r
        })
        .collect();
    let mut claims = results?;
    // the exact proofs (swimmer-independent, computed once per process)
    crate::proofs::apply(&mut claims);
    Ok(VerifyReport { swimmer: SwimmerSummary::of(sw), quick, claims, seconds: start.elapsed().as_secs_f64() })
}

/// A local study as JSON (`magswim check --format json`; the Python
/// `check` returns the same text): the claim, the swimmer and the point, the
/// quantity predicted and measured at the point (the physical quantity where
/// the study normalises it, with the study's values and the normalisation
/// beside), its errors and accuracy, the verdict with its reason and orders,
/// and every point of the local study.
pub fn check_json(r: &ClaimResult, swimmer: &str, pt: &crate::claims::Point) -> serde_json::Value {
    let p0 = r.points.first();
    serde_json::json!({
        "claim": r.claim,
        "label": r.label,
        "statement": r.statement,
        "swimmer": swimmer,
        "a": pt.a,
        "psi": pt.psi,
        "eps": pt.eps,
        // the quantity itself; a study's normalised values beside it
        "predicted": p0.map(|p| p.physical.as_ref().map_or_else(|| p.predicted.clone(), |q| q.predicted.clone())),
        "measured": p0.map(|p| p.physical.as_ref().map_or_else(|| p.measured.clone(), |q| q.measured.clone())),
        "study_predicted": p0.and_then(|p| p.physical.as_ref().map(|_| p.predicted.clone())),
        "study_measured": p0.and_then(|p| p.physical.as_ref().map(|_| p.measured.clone())),
        "normalisation": p0.and_then(|p| p.physical.as_ref().map(|q| q.normalisation.clone())),
        "abs_error": p0.map(|p| p.abs_error),
        "rel_error": p0.map(|p| p.rel_error),
        "integration_error": p0.map(|p| p.integration_error),
        "accuracy": p0.map(|p| p.accuracy.clone()),
        "verdict": r.verdict,
        "reason": r.reason,
        "claimed_order": r.claimed_order,
        "measured_order": r.measured_order,
        "local_study": r.points,
        "seconds": r.seconds,
    })
}

/// "1 proved, 40 confirmed, …": every verdict that occurs, in a fixed order.
pub fn counts(r: &VerifyReport) -> String {
    let all = [Verdict::Proved, Verdict::Confirmed, Verdict::Refuted, Verdict::Contradiction, Verdict::Inconclusive, Verdict::NotApplicable];
    let parts: Vec<String> = all
        .iter()
        .filter(|v| **v == Verdict::Confirmed || **v == Verdict::Refuted || r.count(**v) > 0)
        .map(|v| format!("{} {}", r.count(*v), v.name()))
        .collect();
    parts.join(", ")
}

/// The power of a claim's study, as the report's "detects" column.
fn detects(c: &ClaimResult) -> String {
    match (&c.power, c.verdict) {
        (Some(p), Verdict::Confirmed | Verdict::Proved) => p.short(),
        _ => "—".into(),
    }
}

fn order(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.2}")).unwrap_or_else(|| "—".into())
}

fn sci(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.2e}")).unwrap_or_else(|| "—".into())
}

/// Plain-text table.
pub fn render_table(r: &VerifyReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "magswim verification of `{}`  (σ₁ = {:.6}, σ₂ = {:.6}, ι = {:.6}, ζ = {:.6}){}",
        r.swimmer.name,
        r.swimmer.sigma1,
        r.swimmer.sigma2,
        r.swimmer.iota,
        r.swimmer.zeta,
        if r.quick { "  [quick]" } else { "" }
    );
    // the claim column is as wide as the longest id (ids are ASCII)
    let w = r.claims.iter().map(|c| c.claim.len()).max().unwrap_or(5).max(5);
    let _ = writeln!(
        s,
        "{:<w$} {:<28} {:<14} {:>7} {:>8} {:>19} {:>12} {:>7}",
        "claim", "label", "verdict", "claimed", "measured", "max error", "detects", "time/s"
    );
    let _ = writeln!(s, "{}", "-".repeat(w + 102));
    for c in &r.claims {
        let label: String = c.label.chars().take(28).collect();
        let _ = writeln!(
            s,
            "{:<w$} {:<28} {:<14} {:>7} {:>8} {:>19} {:>12} {:>7.2}",
            c.claim,
            label,
            c.verdict.name(),
            order(c.claimed_order),
            order(c.measured_order),
            format!("{} {}", sci(c.max_error), c.max_error_kind),
            detects(c),
            c.seconds
        );
    }
    let _ = writeln!(s, "\n{}, in {:.1} s", counts(r), r.seconds);
    let _ = writeln!(
        s,
        "detects: the smallest relative change of the prediction the study refutes, and the sign flips of its components it refutes"
    );
    let derived = |v: &str| r.claims.iter().filter(|c| c.derivation.as_deref() == Some(v)).count();
    if derived("proved") + derived("refuted") > 0 {
        let _ = writeln!(
            s,
            "exact derivations (`magswim prove`): {} asymptotic formulas follow exactly from the lower order, {} printed ones do not",
            derived("proved"),
            derived("refuted")
        );
    }
    for c in r.claims.iter().filter(|c| !matches!(c.verdict, Verdict::Confirmed | Verdict::Proved)) {
        let _ = writeln!(s, "  {} {}: {}", c.verdict.name(), c.claim, c.reason);
    }
    s.push_str(&render_certificates(r));
    s
}

/// The power of every study (`magswim verify --power`): per claim, the
/// smallest relative change of the prediction that its measurements refute
/// (both signs) and the sign flips of the prediction's components they
/// refute (see `claims::power`).
pub fn render_power(r: &VerifyReport) -> String {
    use crate::claims::power::PowerKind;
    let mut s = String::new();
    let w = r.claims.iter().map(|c| c.claim.len()).max().unwrap_or(5).max(5);
    let _ = writeln!(s, "\npower of the studies (the same measurements against perturbed predictions)");
    let _ = writeln!(s, "{:<w$} {:<14} {:>22} {:>20}  {}", "claim", "verdict", "smallest change refuted", "sign flips refuted", "kind");
    let rel_text = |d: Option<f64>, zero: bool| match d {
        Some(d) => format!("{d:.0e}"),
        None if zero => "(predicts 0)".into(),
        None => "none ≥ 1e-1".into(),
    };
    for c in &r.claims {
        let Some(p) = &c.power else { continue };
        let zero = c.points.iter().all(|q| q.predicted.iter().all(|v| *v == 0.0));
        let kind = match p.kind {
            PowerKind::Rejudged => "re-judged",
            PowerKind::FormulaDependent if p.rerun.is_empty() => "formula-dependent (re-judged; the measurement uses the formula: re-run with --rerun-power)",
            PowerKind::FormulaDependent => "formula-dependent (re-judged, and re-run with the formula changed below)",
        };
        if let Some(d) = p.smallest_exponent_shift_detected.or(if matches!(c.kind, crate::claims::ClaimKind::Exponent { .. }) { Some(f64::NAN) } else { None }) {
            let shift = if d.is_nan() { "none ≤ 0.3".to_string() } else { format!("exponent ±{d}") };
            let _ = writeln!(s, "{:<w$} {:<14} {:>22} {:>20}  {kind}", c.claim, c.verdict.name(), shift, "—");
            render_rerun(&mut s, p);
            continue;
        }
        let rel = rel_text(p.smallest_relative_detected, zero);
        let _ = writeln!(s, "{:<w$} {:<14} {:>22} {:>20}  {kind}", c.claim, c.verdict.name(), rel, format!("{}/{}", p.sign_flips_detected, p.sign_flips));
        if p.terms.len() > 1 || p.terms.iter().any(|t| t.name != "prediction") {
            for t in &p.terms {
                let rel = if t.vanishes { "(vanishes here)".into() } else { rel_text(t.smallest_relative_detected, false) };
                let flip = if t.vanishes { "—" } else if t.sign_flip_detected { "refuted" } else { "not refuted" };
                let _ = writeln!(s, "{:<w$} {:<14} {:>22} {:>20}", format!("  term {}", t.name), "", rel, flip);
            }
        }
        render_rerun(&mut s, p);
    }
    s
}

/// The re-runs of a study with a use of its formula changed
/// (`claims::rerun`), one line each.
fn render_rerun(s: &mut String, p: &crate::claims::power::Power) {
    use crate::claims::power::UseRole;
    for r in &p.rerun {
        let change = if r.factor == -1.0 { "sign flipped".to_string() } else { format!("× {}", r.factor) };
        let need = match r.role {
            UseRole::Formula => "must be refuted",
            UseRole::Weight => "must not move",
        };
        let _ = writeln!(
            s,
            "  re-run (quick grid), {} {change}: {} ({need}: {})",
            r.term,
            r.verdict.name(),
            if r.as_required { "as required" } else { "NOT as required" }
        );
    }
}

/// Markdown.
pub fn render_markdown(r: &VerifyReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Verification of `{}`\n", r.swimmer.name);
    let _ = writeln!(
        s,
        "σ₁ = {:.6}, σ₂ = {:.6}, ι = {:.6}, ζ = {:.6}{}\n",
        r.swimmer.sigma1,
        r.swimmer.sigma2,
        r.swimmer.iota,
        r.swimmer.zeta,
        if r.quick { " (quick studies)" } else { "" }
    );
    let _ = writeln!(s, "| claim | label | verdict | claimed order | measured order | max error | detects | reason |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for c in &r.claims {
        let _ = writeln!(
            s,
            "| `{}` | {} | **{}** | {} | {} | {} | {} | {} |",
            c.claim,
            c.label,
            c.verdict.name(),
            order(c.claimed_order),
            order(c.measured_order),
            format!("{} {}", sci(c.max_error), c.max_error_kind),
            detects(c),
            c.reason.replace('|', "\\|")
        );
    }
    let _ = writeln!(s, "\n{}.", counts(r));
    s.push_str(&render_certificates(r));
    s
}

/// Rounds to `digits` significant digits, as text.
pub fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return "—".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    format!("{:.*e}", digits.saturating_sub(1), x)
}

/// The text kept in `snapshots/`: verdicts, orders to one decimal, errors
/// to one significant digit (as a decade: the exponent of the largest
/// relative error; "ulps" for a confirmed identity, whose residual at the
/// working precision is rounding noise), and point counts. Timings and
/// full-precision numbers are
/// left out, so the text is stable across machines, thread counts and
/// debug/release builds while still changing when a formula, an integrator
/// or a swimmer does.
pub fn render_snapshot(r: &VerifyReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "swimmer {}: sigma1 {} sigma2 {} iota {} zeta {}",
        r.swimmer.name,
        sig(r.swimmer.sigma1, 6),
        sig(r.swimmer.sigma2, 6),
        sig(r.swimmer.iota, 6),
        sig(r.swimmer.zeta, 6)
    );
    for c in &r.claims {
        let resolved = c.points.iter().filter(|p| p.resolved).count();
        // a confirmed identity holds to the working precision: its residual
        // (0 or a few ulps at 256 bits) is rounding noise, shown as "ulps"
        let identity_holds =
            matches!(c.kind, crate::claims::ClaimKind::Identity) && matches!(c.verdict, Verdict::Confirmed | Verdict::Proved);
        let decade = if identity_holds {
            "ulps".to_string()
        } else {
            c.max_error.filter(|x| *x > 0.0).map(|x| format!("1e{}", x.log10().floor() as i32)).unwrap_or("—".into())
        };
        let _ = writeln!(
            s,
            "{:<40} {:<14} claimed {:>5} measured {:>5} max-error-decade {:>6} {:<9} points {}/{} detects {}",
            c.claim,
            c.verdict.name(),
            c.claimed_order.map(|v| format!("{v:.1}")).unwrap_or("—".into()),
            c.measured_order.map(|v| format!("{v:.1}")).unwrap_or("—".into()),
            decade,
            c.max_error_kind,
            resolved,
            c.points.len(),
            detects(c)
        );
    }
    s
}

/// The certificates of a report (`verify --certify`), one line each.
pub fn render_certificates(r: &VerifyReport) -> String {
    let mut s = String::new();
    for c in r.claims.iter() {
        let Some(k) = &c.certificate else { continue };
        let _ = if k.kind != "period" {
            writeln!(s, "  certificate {} ({}): {}", c.claim, if k.proved { "proved" } else { "not proved" }, k.statement)
        } else if k.decision.starts_with("failed") {
            writeln!(s, "  certificate {} at a = {}, ψ = {}: {}", c.claim, k.a, k.psi, k.decision)
        } else {
            let bound = k.bound.map(|b| format!(" against the bound {b}")).unwrap_or_default();
            writeln!(
                s,
                "  certificate {} at a = {}, ψ = {}: T ∈ [{}, {}] ({} bits, validated); relative error of (periodlowa) ∈ [{:.6e}, {:.6e}]{bound}: {}",
                c.claim, k.a, k.psi, k.period_lo, k.period_hi, k.bits, k.relative_error_lo, k.relative_error_hi, k.decision
            )
        };
    }
    s
}
