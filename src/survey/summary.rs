//! `magswim survey report`: per claim, the fraction of swimmers on which it
//! is confirmed, refuted, inconclusive, not applicable or proved, the worst
//! error, the distribution of the fitted order, where it fails in the
//! (ι, σ₂/σ₁) plane, and the figures (verdict over that plane, order
//! histogram) drawn by [`crate::figures::render()`].

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::{Row, SurveyError, SurveySpec};
use crate::figures::render::{Format, render};
use crate::figures::{Figure, Panel, Series, Style};

/// The verdict names, in the order of the tables.
/// `contradiction` is a claim whose step is proved exactly while the numbers
/// refute it on the swimmer (`crate::proofs`).
pub const VERDICTS: [&str; 6] = ["confirmed", "proved", "refuted", "contradiction", "inconclusive", "not-applicable"];

/// Where a claim is refuted by the numbers (`refuted`, or `contradiction`:
/// a proved step the numbers refute).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Failures {
    /// Smallest and largest ι of the refuting swimmers.
    pub iota: (f64, f64),
    /// Smallest and largest σ₂/σ₁ of the refuting swimmers.
    pub sigma_ratio: (f64, f64),
    /// The same ranges over every swimmer of the claim, to compare with.
    pub population_iota: (f64, f64),
    /// σ₂/σ₁ over every swimmer of the claim.
    pub population_sigma_ratio: (f64, f64),
    /// The refuting jobs, in order.
    pub jobs: Vec<usize>,
    /// The refuting job with the largest headline error (the first refuting
    /// job when none has one): the example.
    pub example_job: usize,
    /// Its ι and σ₂/σ₁.
    pub example_at: (f64, f64),
    /// Its reason.
    pub example_reason: String,
}

/// The order that decides a study: the fit over the values nearest the
/// limit, as the engine's reason states it ("at the N values nearest the
/// limit q ± s"); else the whole study's fitted order.
pub fn deciding_order(r: &Row) -> Option<f64> {
    tail_order(&r.reason).or(r.measured_order)
}

/// The tail order in a study's reason, if it states one.
fn tail_order(reason: &str) -> Option<f64> {
    let (_, rest) = reason.split_once("values nearest the limit ")?;
    let num: String = rest.chars().take_while(|c| c.is_ascii_digit() || matches!(c, '-' | '.' | 'e' | '+')).collect();
    num.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// The distribution of the deciding order ([`deciding_order`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Orders {
    /// Rows with a fitted order.
    pub count: usize,
    /// Smallest.
    pub min: f64,
    /// 10th percentile.
    pub p10: f64,
    /// Median.
    pub median: f64,
    /// 90th percentile.
    pub p90: f64,
    /// Largest.
    pub max: f64,
}

/// One claim over the survey.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ClaimSummary {
    /// Claim id.
    pub claim: String,
    /// Swimmers (rows) seen.
    pub swimmers: usize,
    /// Count per verdict, in the order of [`VERDICTS`].
    pub counts: [usize; 6],
    /// Claimed order (when the claim has one).
    pub claimed_order: Option<f64>,
    /// The largest headline error, its kind and the job.
    pub worst_error: Option<(f64, String, usize)>,
    /// Deciding (tail) orders.
    pub orders: Option<Orders>,
    /// Where it is refuted.
    pub failures: Option<Failures>,
}

impl ClaimSummary {
    /// Count of `verdict`.
    pub fn count(&self, verdict: &str) -> usize {
        VERDICTS.iter().position(|v| *v == verdict).map_or(0, |i| self.counts[i])
    }
    /// Confirmed or proved on every swimmer.
    pub fn holds_everywhere(&self) -> bool {
        self.count("confirmed") + self.count("proved") == self.swimmers
    }
}

/// The whole report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SurveyReport {
    /// Seed.
    pub seed: u64,
    /// Swimmers asked.
    pub swimmers: usize,
    /// Distinct swimmers present.
    pub swimmers_present: usize,
    /// Quick studies.
    pub quick: bool,
    /// Selection.
    pub only: String,
    /// One summary per claim, in registry order.
    pub claims: Vec<ClaimSummary>,
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (pos - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Summarises sorted rows of one survey.
pub fn summarise(spec: &SurveySpec, rows: &[Row]) -> SurveyReport {
    let mut claims = Vec::new();
    for id in spec.claim_ids() {
        let rs: Vec<&Row> = rows.iter().filter(|r| r.claim == id).collect();
        if rs.is_empty() {
            continue;
        }
        let mut counts = [0usize; 6];
        for r in &rs {
            if let Some(i) = VERDICTS.iter().position(|v| *v == r.verdict) {
                counts[i] += 1;
            }
        }
        let worst_error = rs
            .iter()
            .filter_map(|r| r.max_error.map(|e| (e, r.max_error_kind.clone(), r.job)))
            .fold(None, |m: Option<(f64, String, usize)>, x| match m {
                Some(m) if m.0 >= x.0 => Some(m),
                _ => Some(x),
            });
        let mut ord: Vec<f64> = rs.iter().filter_map(|r| deciding_order(r)).collect();
        ord.sort_by(f64::total_cmp);
        let orders = (!ord.is_empty()).then(|| Orders {
            count: ord.len(),
            min: ord[0],
            p10: quantile(&ord, 0.1),
            median: quantile(&ord, 0.5),
            p90: quantile(&ord, 0.9),
            max: ord[ord.len() - 1],
        });
        let refuted: Vec<&Row> = rs.iter().copied().filter(|r| r.verdict == "refuted" || r.verdict == "contradiction").collect();
        let range = |rows: &[&Row], f: &dyn Fn(&Row) -> f64| {
            rows.iter().map(|r| f(r)).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
        };
        let failures = refuted.first().map(|first| {
            let example = refuted
                .iter()
                .filter(|r| r.max_error.is_some())
                .max_by(|x, y| x.max_error.unwrap_or(0.0).total_cmp(&y.max_error.unwrap_or(0.0)))
                .unwrap_or(first);
            Failures {
                iota: range(&refuted, &|r| r.iota),
                sigma_ratio: range(&refuted, &|r| r.sigma2 / r.sigma1),
                population_iota: range(&rs, &|r| r.iota),
                population_sigma_ratio: range(&rs, &|r| r.sigma2 / r.sigma1),
                jobs: refuted.iter().map(|r| r.job).collect(),
                example_job: example.job,
                example_at: (example.iota, example.sigma2 / example.sigma1),
                example_reason: example.reason.clone(),
            }
        });
        claims.push(ClaimSummary {
            claim: id,
            swimmers: rs.len(),
            counts,
            claimed_order: rs.iter().find_map(|r| r.claimed_order),
            worst_error,
            orders,
            failures,
        });
    }
    let present: std::collections::BTreeSet<usize> = rows.iter().map(|r| r.job).collect();
    SurveyReport { seed: spec.seed, swimmers: spec.swimmers, swimmers_present: present.len(), quick: spec.quick, only: spec.only.clone(), claims }
}

fn pct(n: usize, of: usize) -> String {
    if n == 0 { "·".into() } else { format!("{:.1}", 100.0 * n as f64 / of as f64) }
}

fn sci(x: f64) -> String {
    format!("{x:.2e}")
}

/// `text` cut at spaces into lines of at most `width` characters (a word
/// longer than that is a line of its own).
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let n = line.chars().count();
        if n > 0 && n + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Appends `text` wrapped to `width`, the first line after `first`, the
/// others indented by `indent` spaces.
fn paragraph(s: &mut String, first: &str, indent: usize, text: &str, width: usize) {
    let pad = " ".repeat(indent);
    let lines = wrap(text, width.saturating_sub(indent).max(30));
    for (k, line) in lines.iter().enumerate() {
        let _ = writeln!(s, "{}{line}", if k == 0 { first } else { pad.as_str() });
    }
}

/// The plain-text report, laid out in `width` columns (a claim whose row
/// does not fit has its numbers on the next line; the text is wrapped at
/// words).
pub fn render_table(r: &SurveyReport, width: usize) -> String {
    let mut s = String::new();
    let head = format!(
        "survey of {} random swimmers (seed {}, {} studies{}): {} swimmers present",
        r.swimmers,
        r.seed,
        if r.quick { "quick" } else { "full" },
        if r.only.is_empty() { String::new() } else { format!(", claims {}", r.only) },
        r.swimmers_present
    );
    paragraph(&mut s, "", 0, &head, width);
    paragraph(&mut s, "", 0, "verdicts in % of the swimmers; the order is the one that decides, fitted at the values nearest the limit", width);
    // the contradiction column only when some claim has one (the table
    // keeps its 80 columns otherwise)
    let contra = r.claims.iter().any(|c| c.counts[3] > 0);
    let verdict_cols = |c: &ClaimSummary| -> String {
        let shown: Vec<usize> = if contra { vec![0, 1, 2, 3, 4, 5] } else { vec![0, 1, 2, 4, 5] };
        shown.iter().map(|&i| format!("{:>5}", pct(c.counts[i], c.swimmers))).collect::<Vec<_>>().join(" ")
    };
    let numbers = |c: &ClaimSummary| {
        let worst = c.worst_error.as_ref().map_or("—".into(), |(e, k, _)| format!("{} {k}", sci(*e)));
        let ord = c.orders.as_ref().map_or("—".into(), |o| format!("{:.2}/{:.2}/{:.2}", o.min, o.median, o.max));
        format!(
            "{:>5} {} {:>17} {:>7} {:>16}",
            c.swimmers,
            verdict_cols(c),
            worst,
            c.claimed_order.map_or("—".into(), |o| format!("{o:.2}")),
            ord
        )
    };
    let names: Vec<&str> = if contra { vec!["conf", "prov", "ref", "contr", "inc", "n/a"] } else { vec!["conf", "prov", "ref", "inc", "n/a"] };
    let header = format!(
        "{:>5} {} {:>17} {:>7} {:>16}",
        "n",
        names.iter().map(|n| format!("{n:>5}")).collect::<Vec<_>>().join(" "),
        "worst error",
        "claimed",
        "order lo/med/hi"
    );
    let nw = header.chars().count();
    let w = r.claims.iter().map(|c| c.claim.chars().count()).max().unwrap_or(5).max(5);
    // one line per claim when it fits, else the id and, below it, the numbers
    let one_line = w + 1 + nw <= width;
    if one_line {
        let _ = writeln!(s, "{:<w$} {header}", "claim");
        let _ = writeln!(s, "{}", "-".repeat(w + 1 + nw));
    } else {
        let _ = writeln!(s, "claim\n  {header}");
        let _ = writeln!(s, "{}", "-".repeat((nw + 2).min(width)));
    }
    for c in &r.claims {
        if one_line {
            let _ = writeln!(s, "{:<w$} {}", c.claim, numbers(c));
        } else {
            let _ = writeln!(s, "{}\n  {}", c.claim, numbers(c));
        }
    }
    let holds: Vec<&str> = r.claims.iter().filter(|c| c.holds_everywhere()).map(|c| c.claim.as_str()).collect();
    s.push('\n');
    paragraph(&mut s, "", 2, &format!("confirmed or proved on every swimmer ({} claims): {}", holds.len(), holds.join(", ")), width);
    let refuted = r.claims.iter().filter(|c| c.failures.is_some()).count();
    let _ = writeln!(s, "\nrefuted by the numbers on some swimmer ({refuted} claims){}", if refuted == 0 { ": none" } else { ":" });
    for c in r.claims.iter().filter(|c| c.failures.is_some()) {
        if let Some(f) = &c.failures {
            let jobs: Vec<String> = f.jobs.iter().take(8).map(|j| j.to_string()).collect();
            let more = if f.jobs.len() > 8 { format!(" and {} more", f.jobs.len() - 8) } else { String::new() };
            let text = format!(
                "{} on {} of {} swimmers{} (jobs {}{more}), where ι ∈ [{:.3}, {:.3}] and σ₂/σ₁ ∈ [{:.3}, {:.3}] (all its swimmers: ι ∈ [{:.3}, {:.3}], σ₂/σ₁ ∈ [{:.3}, {:.3}]). Worst: job {} (ι = {:.3}, σ₂/σ₁ = {:.3}; `magswim swimmer random --seed {} --index {} --out s.toml` writes it): {}",
                c.claim,
                c.count("refuted") + c.count("contradiction"),
                c.swimmers,
                match c.count("contradiction") {
                    0 => String::new(),
                    1 => " (1 of them a contradiction: the claim's step is proved exactly and the numbers refute it)".to_string(),
                    n => format!(" ({n} of them contradictions: the claim's step is proved exactly and the numbers refute it)"),
                },
                jobs.join(", "),
                f.iota.0,
                f.iota.1,
                f.sigma_ratio.0,
                f.sigma_ratio.1,
                f.population_iota.0,
                f.population_iota.1,
                f.population_sigma_ratio.0,
                f.population_sigma_ratio.1,
                f.example_job,
                f.example_at.0,
                f.example_at.1,
                r.seed,
                f.example_job,
                f.example_reason
            );
            paragraph(&mut s, "  ", 4, &text, width);
        }
    }
    let other: Vec<String> = r
        .claims
        .iter()
        .filter(|c| !c.holds_everywhere() && c.failures.is_none())
        .map(|c| {
            format!("{} ({} inconclusive, {} not applicable)", c.claim, c.count("inconclusive"), c.count("not-applicable"))
        })
        .collect();
    if !other.is_empty() {
        s.push('\n');
        paragraph(&mut s, "", 2, &format!("never refuted, but not decided on every swimmer: {}", other.join(", ")), width);
    }
    s
}

/// A Markdown table (for notes and READMEs).
pub fn render_markdown(r: &SurveyReport) -> String {
    let mut s = String::from("| claim | n | confirmed % | proved % | refuted % | contradiction % | inconclusive % | n/a % | worst error | deciding order min / median / max |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for c in &r.claims {
        let worst = c.worst_error.as_ref().map_or("—".into(), |(e, k, _)| format!("{} {k}", sci(*e)));
        let ord = c.orders.as_ref().map_or("—".into(), |o| format!("{:.2} / {:.2} / {:.2}", o.min, o.median, o.max));
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            c.claim,
            c.swimmers,
            pct(c.counts[0], c.swimmers),
            pct(c.counts[1], c.swimmers),
            pct(c.counts[2], c.swimmers),
            pct(c.counts[3], c.swimmers),
            pct(c.counts[4], c.swimmers),
            pct(c.counts[5], c.swimmers),
            worst,
            ord
        );
    }
    s
}

/// Palette index of a verdict.
fn colour(v: &str) -> usize {
    match v {
        "confirmed" => 2,
        "proved" => 0,
        "refuted" => 1,
        "contradiction" => 3,
        "inconclusive" => 4,
        _ => 5,
    }
}

/// The figure of one claim: its verdict over the (ι, σ₂/σ₁) plane, and the
/// histogram of its fitted order (when it has one) with the claimed order.
pub fn claim_figure(rows: &[Row], claim: &str) -> Figure {
    let rs: Vec<&Row> = rows.iter().filter(|r| r.claim == claim).collect();
    let mut plane = Panel {
        title: "verdict per swimmer".into(),
        x_label: "ι".into(),
        y_label: "σ₂/σ₁".into(),
        series: vec![],
        markers: vec![],
        shading: None,
        equal_aspect: false,
        min_y_span: 0.0,
    };
    for v in VERDICTS {
        let pts: Vec<(f64, f64)> = rs.iter().filter(|r| r.verdict == v).map(|r| (r.iota, r.sigma2 / r.sigma1)).collect();
        if !pts.is_empty() {
            plane.series.push(Series { name: format!("{v} ({})", pts.len()), points: pts, style: Style::Points, color: colour(v) });
        }
    }
    let mut panels = vec![plane];
    let ord: Vec<f64> = rs.iter().filter_map(|r| deciding_order(r)).collect();
    if !ord.is_empty() {
        let claimed = rs.iter().find_map(|r| r.claimed_order);
        let lo = ord.iter().copied().fold(f64::INFINITY, f64::min).min(claimed.unwrap_or(f64::INFINITY));
        let hi = ord.iter().copied().fold(f64::NEG_INFINITY, f64::max).max(claimed.unwrap_or(f64::NEG_INFINITY));
        let bins = 30usize;
        let width = ((hi - lo) / bins as f64).max(1e-3);
        let mut counts = vec![0usize; bins];
        for x in &ord {
            counts[(((x - lo) / width) as usize).min(bins - 1)] += 1;
        }
        let mut outline = vec![(lo, 0.0)];
        for (i, c) in counts.iter().enumerate() {
            let (x0, x1) = (lo + i as f64 * width, lo + (i + 1) as f64 * width);
            outline.extend([(x0, *c as f64), (x1, *c as f64)]);
        }
        outline.push((lo + bins as f64 * width, 0.0));
        let top = *counts.iter().max().unwrap_or(&1) as f64;
        let mut hist = Panel {
            title: "deciding order (values nearest the limit)".into(),
            x_label: "order".into(),
            y_label: "swimmers".into(),
            series: vec![Series { name: format!("fitted ({})", ord.len()), points: outline, style: Style::Solid, color: 0 }],
            markers: vec![],
            shading: None,
            equal_aspect: false,
            min_y_span: 0.0,
        };
        if let Some(c) = claimed {
            hist.series.push(Series { name: format!("claimed {c}"), points: vec![(c, 0.0), (c, top)], style: Style::Dashed, color: 1 });
        }
        panels.push(hist);
    }
    let columns = panels.len();
    Figure { name: format!("survey-{}", claim.replace('/', "_")), title: format!("{claim} over {} swimmers", rs.len()), panels, columns }
}

/// Draws one figure per claim of the report into `dir`.
pub fn figures(rows: &[Row], report: &SurveyReport, dir: &Path, format: Format) -> Result<Vec<PathBuf>, SurveyError> {
    report.claims.iter().map(|c| render(&claim_figure(rows, &c.claim), dir, format).map_err(SurveyError::Figure)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_deciding_order_is_the_tail_fit_of_the_reason() {
        let reason = "confirmed: over the study 0.480 ± 0.020; at the 4 values nearest the limit 1.003 ± 0.004 (claimed 1)";
        assert_eq!(tail_order(reason), Some(1.003));
        assert_eq!(tail_order("the fit failed (parameter values coincide)"), None);
        assert_eq!(tail_order("at the 4 values nearest the limit -0.250 ± 0.1"), Some(-0.25));
        // the verdict rules state the tail fit in these words
        let engine = include_str!("../claims/verdict.rs");
        assert!(engine.contains("values nearest the limit {}"), "the engine's reason no longer names the tail fit");
    }

    #[test]
    fn wrapped_lines_fit_and_keep_words() {
        let text = "a b ".repeat(60) + "unbreakable_word_longer_than_the_width_of_the_line";
        for line in wrap(&text, 30) {
            assert!(line.chars().count() <= 30 || !line.contains(' '), "{line}");
        }
        assert!(wrap(&text, 30).last().unwrap().starts_with("unbreakable"));
    }
}
