//! From measurements to verdicts.
//!
//! # The accuracy ladder
//! A measurement is taken at two successive rungs of [`LADDER`]; the second
//! is reported, with |v_{k+1} − v_k| (plus the measurement's own error
//! estimate) as its integration error. While the claim's error is not at
//! least [`INTEGRATION_MARGIN`] times that integration error, the engine
//! climbs one rung (up to the claim's last rung). A point whose error stays
//! unresolved is `inconclusive`.
//!
//! # Verdicts
//! * **Asymptotic** (study): the errors e(p) at the resolved points are fitted
//!   by e ≈ C pᵠ (log–log least squares). `confirmed` when
//!   q ≥ claimed − [`ORDER_SLACK`] − 3 s(q) and the smallest relative error is
//!   below [`RELATIVE_ERROR_CEILING`]; `refuted` otherwise; `inconclusive`
//!   with fewer than three resolved points. A measured order above the
//!   claimed one is reported as it is, and confirms.
//! * **Exponent**: the measured quantity itself is fitted; `confirmed` when
//!   |q − claimed| ≤ [`ORDER_SLACK`] + 3 s(q).
//! * **Identity**: `confirmed` when the residual is within
//!   [`IDENTITY_ULPS`] ulps of the working precision (times the scale of the
//!   measured value), `refuted` otherwise.
//! * **Bound**: `confirmed` when measured + integration error ≤ bound,
//!   `refuted` when measured − integration error > bound.
//! * **Classification**: the labels agree or they do not.
//!
//! A single-point `check` of an asymptotic or exponent claim runs the same
//! rule on a local study of three points: the point and its asymptotic
//! parameter doubled and quadrupled (halved and quartered when doubling
//! leaves the regime).

use std::time::Instant;

use super::{AsymptoticParam, Claim, ClaimKind, ErrorNorm, Point, RawF};
use crate::error::ClaimError;
use crate::fit::{PowerFit, power_law};
use crate::real::{Mpfr, Real};
use crate::sim::LADDER;
use crate::swimmer::Swimmer;
use crate::tolerances::{IDENTITY_ULPS, INTEGRATION_MARGIN, ORDER_SLACK, RELATIVE_ERROR_CEILING};

/// A verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The numbers agree with the claim at its order.
    Confirmed,
    /// The numbers disagree beyond what the order allows.
    Refuted,
    /// The claim applies, but the numbers cannot decide (integration error,
    /// too few resolved points, a fit too noisy to judge).
    Inconclusive,
    /// The claim does not apply here: the point is outside its regime, or
    /// the statement is about another swimmer.
    #[serde(rename = "not-applicable")]
    NotApplicable,
    /// Proved exactly, for every swimmer in the claim's domain (exact
    /// rational-function algebra, not a sample).
    Proved,
}

impl Verdict {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Confirmed => "confirmed",
            Verdict::Refuted => "refuted",
            Verdict::Inconclusive => "inconclusive",
            Verdict::NotApplicable => "not-applicable",
            Verdict::Proved => "proved",
        }
    }
}

/// One evaluated point.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PointResult {
    /// a.
    pub a: f64,
    /// ψ.
    pub psi: f64,
    /// ε, for claims that have one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
    /// Value of the asymptotic parameter.
    pub param: f64,
    /// Prediction.
    pub predicted: Vec<f64>,
    /// Measurement.
    pub measured: Vec<f64>,
    /// Measurement with every digit of its precision.
    pub measured_decimal: Vec<String>,
    /// ‖pred − meas‖.
    pub abs_error: f64,
    /// ‖pred − meas‖/‖meas‖.
    pub rel_error: f64,
    /// Integration error estimate, in the claim's norm (absolute or relative).
    pub integration_error: f64,
    /// The rung that produced the reported value.
    pub accuracy: String,
    /// Whether the error is resolved above the integration error.
    pub resolved: bool,
    /// This point's verdict (for point-wise kinds) or its status.
    pub verdict: Verdict,
    /// Why.
    pub reason: String,
    /// Labels, for classifications.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub labels: Option<(String, String)>,
    /// Remark.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// A claim's result: a study or a local check.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ClaimResult {
    /// Claim id.
    pub claim: String,
    /// Paper label.
    pub label: String,
    /// Section.
    pub section: String,
    /// Statement.
    pub statement: String,
    /// How it is judged.
    pub kind: ClaimKind,
    /// Verdict.
    pub verdict: Verdict,
    /// Why, in words.
    pub reason: String,
    /// Claimed order or exponent.
    pub claimed_order: Option<f64>,
    /// Fitted order or exponent.
    pub measured_order: Option<f64>,
    /// The fit.
    pub fit: Option<PowerFit>,
    /// Largest relative error over the points.
    pub max_rel_error: Option<f64>,
    /// The headline error: the largest relative error (relative claims),
    /// absolute error or residual (absolute and identity claims), or
    /// measured/bound (bounds); none for classifications.
    pub max_error: Option<f64>,
    /// What `max_error` is: `rel`, `abs`, `residual`, `of bound`.
    pub max_error_kind: String,
    /// Points.
    pub points: Vec<PointResult>,
    /// The printed claim this one corrects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub corrects: Option<String>,
    /// Wall time in seconds.
    pub seconds: f64,
    /// For an asymptotic claim: `proved` when its predicted formula follows
    /// exactly from the lower-order solution, `refuted` when the exact
    /// algebra shows it does not (set by `crate::proofs::apply`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivation: Option<String>,
}

fn diff_norm(a: &[String], b: &[String]) -> f64 {
    let p = 400;
    let mut s = Mpfr::from_f64(0.0, p);
    for (x, y) in a.iter().zip(b) {
        let (Some(x), Some(y)) = (Mpfr::parse_decimal(x, p), Mpfr::parse_decimal(y, p)) else {
            return f64::INFINITY;
        };
        let d = x - &y;
        s.add_mul(&d, &d);
    }
    Real::sqrt(&s).to_f64()
}

/// The error quantity the integration error must be small against.
fn target(kind: &ClaimKind, r: &RawF) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } => r.rel_error,
        ClaimKind::Asymptotic { norm: ErrorNorm::Absolute, .. } => r.abs_error,
        ClaimKind::Exponent { .. } => r.measured_norm,
        ClaimKind::Bound => r.abs_error,
        ClaimKind::Identity | ClaimKind::Classification => f64::INFINITY,
    }
}

fn in_norm(kind: &ClaimKind, r: &RawF, abs_err: f64) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } if r.measured_norm > 0.0 => abs_err / r.measured_norm,
        _ => abs_err,
    }
}

/// Measures `claim` at `pt`, climbing the accuracy ladder until the error is
/// resolved (see the module docs). The verdict field is provisional.
pub fn evaluate(claim: &dyn Claim, sw: &Swimmer, pt: &Point) -> Result<PointResult, ClaimError> {
    let info = claim.info();
    let param = claim.param_value(sw, pt);
    if let Err(why) = claim.applies(sw, pt) {
        return Ok(PointResult {
            a: pt.a,
            psi: pt.psi,
            eps: pt.eps,
            param,
            predicted: vec![],
            measured: vec![],
            measured_decimal: vec![],
            abs_error: f64::NAN,
            rel_error: f64::NAN,
            integration_error: f64::NAN,
            accuracy: String::new(),
            resolved: false,
            verdict: Verdict::Inconclusive,
            reason: format!("outside the claim's regime: {why}"),
            labels: None,
            note: None,
        });
    }
    let (first, last) = (claim.first_rung().min(LADDER.len() - 1), claim.last_rung().min(LADDER.len() - 1));
    let mut prev = claim.measure_at(sw, pt, LADDER[first])?;
    let mut rung = first;
    let mut ie = in_norm(&info.kind, &prev, prev.own_error);
    let mut cur = prev.clone();
    let single = matches!(info.kind, ClaimKind::Identity | ClaimKind::Classification) || first == last;
    if !single {
        loop {
            let next = rung + 1;
            cur = claim.measure_at(sw, pt, LADDER[next])?;
            rung = next;
            let d = diff_norm(&prev.measured_decimal, &cur.measured_decimal);
            ie = in_norm(&info.kind, &cur, d + cur.own_error);
            if target(&info.kind, &cur) >= INTEGRATION_MARGIN * ie || rung >= last {
                break;
            }
            prev = cur.clone();
        }
    }
    let resolved = target(&info.kind, &cur) >= INTEGRATION_MARGIN * ie;
    let reason = if resolved || single {
        String::new()
    } else {
        format!(
            "integration error {ie:.2e} is not {INTEGRATION_MARGIN:.0e}× below the error {:.2e}, even at {}",
            target(&info.kind, &cur),
            LADDER[rung].label()
        )
    };
    Ok(PointResult {
        a: pt.a,
        psi: pt.psi,
        eps: pt.eps,
        param,
        predicted: cur.predicted,
        measured: cur.measured,
        measured_decimal: cur.measured_decimal,
        abs_error: cur.abs_error,
        rel_error: cur.rel_error,
        integration_error: ie,
        accuracy: LADDER[rung].label(),
        resolved: resolved || single,
        verdict: Verdict::Inconclusive,
        reason,
        labels: cur.labels,
        note: cur.note,
    })
}

/// A claim whose accuracy ladder starts at a chosen rung (`magswim check
/// --precision`): the measurements start there instead of at the claim's
/// own first rung, and may climb one rung above it (so that the integration
/// error is still estimated by a recomputation).
pub struct StartingAt<'a> {
    /// The claim.
    pub claim: &'a dyn Claim,
    /// The first rung asked ([`LADDER`] index).
    pub rung: usize,
}

impl StartingAt<'_> {
    /// The ladder rung of a precision in bits: the first rung with at least
    /// that many bits, but never the top one (it needs a rung above it).
    /// `None` for 53 bits (the claim's own start) and above the top rung.
    pub fn rung_of_bits(bits: u32) -> Option<usize> {
        if bits <= 53 {
            return None;
        }
        let top = LADDER.len() - 1;
        LADDER.iter().position(|acc| acc.bits() >= bits).map(|r| r.min(top - 1))
    }
}

impl crate::claims::Measured for StartingAt<'_> {
    fn measure_at(&self, sw: &Swimmer, pt: &Point, acc: crate::sim::Accuracy) -> Result<crate::claims::RawF, ClaimError> {
        self.claim.measure_at(sw, pt, acc)
    }
}

impl Claim for StartingAt<'_> {
    fn info(&self) -> &crate::claims::ClaimInfo {
        self.claim.info()
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), String> {
        self.claim.applies(sw, pt)
    }
    fn param_value(&self, sw: &Swimmer, pt: &Point) -> f64 {
        self.claim.param_value(sw, pt)
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        self.claim.study_points(sw, quick)
    }
    fn local_points(&self, sw: &Swimmer, pt: &Point) -> Vec<Point> {
        self.claim.local_points(sw, pt)
    }
    fn first_rung(&self) -> usize {
        self.claim.first_rung().max(self.rung)
    }
    fn last_rung(&self) -> usize {
        self.claim.last_rung().max(self.first_rung() + 1).min(LADDER.len() - 1)
    }
}

/// Point-wise verdicts for the kinds that have them.
fn point_verdict(kind: &ClaimKind, p: &mut PointResult, bits: u32) {
    if !p.reason.is_empty() && p.predicted.is_empty() {
        return; // outside the regime
    }
    match kind {
        ClaimKind::Identity => {
            let eps = 2f64.powi(1 - bits as i32);
            let scale = p.measured.iter().chain(&p.predicted).fold(1.0f64, |m, x| m.max(x.abs()));
            let tol = IDENTITY_ULPS * eps * scale;
            if p.abs_error <= tol {
                p.verdict = Verdict::Confirmed;
                p.reason = format!("residual {:.2e} ≤ {tol:.1e} ({IDENTITY_ULPS:.0e} ulps at {bits} bits)", p.abs_error);
            } else {
                p.verdict = Verdict::Refuted;
                p.reason = format!("residual {:.3e} exceeds {tol:.1e} ({IDENTITY_ULPS:.0e} ulps at {bits} bits)", p.abs_error);
            }
        }
        ClaimKind::Bound => {
            let (b, m) = (p.predicted[0], p.measured[0]);
            let ie = p.integration_error;
            if m + ie <= b {
                p.verdict = Verdict::Confirmed;
                p.reason = format!("{m:.4e} ≤ bound {b:.4e}");
            } else if m - ie > b {
                p.verdict = Verdict::Refuted;
                p.reason = format!("{m:.4e} exceeds the bound {b:.4e}");
            } else {
                p.verdict = Verdict::Inconclusive;
                p.reason = format!("{m:.4e} is within the integration error {ie:.1e} of the bound {b:.4e}");
            }
        }
        ClaimKind::Classification => match &p.labels {
            Some((pred, meas)) if meas == "unresolved" => {
                p.verdict = Verdict::Inconclusive;
                p.reason = format!("predicted {pred}, the long-time behaviour is unresolved");
            }
            Some((pred, meas)) if pred == meas => {
                p.verdict = Verdict::Confirmed;
                p.reason = format!("{meas}, as predicted");
            }
            Some((pred, meas)) => {
                p.verdict = Verdict::Refuted;
                p.reason = format!("predicted {pred}, measured {meas}");
            }
            None => {
                p.verdict = Verdict::Inconclusive;
                p.reason = "no labels".into();
            }
        },
        ClaimKind::Asymptotic { .. } | ClaimKind::Exponent { .. } => {
            p.verdict = if p.resolved { Verdict::Confirmed } else { Verdict::Inconclusive };
            if p.resolved && p.reason.is_empty() {
                p.reason = "error resolved".into();
            }
        }
    }
}

/// Combines point verdicts (pointwise kinds) or fits (asymptotic kinds).
fn combine(kind: &ClaimKind, points: &mut [PointResult]) -> (Verdict, String, Option<PowerFit>) {
    for p in points.iter_mut() {
        let bits = p.accuracy.split('(').nth(1).and_then(|s| s.trim_end_matches(')').parse::<u32>().ok());
        let bits = if p.accuracy.starts_with("taylor-mpfr") { bits.unwrap_or(53) } else { 53 };
        point_verdict(kind, p, bits);
    }
    match kind {
        ClaimKind::Identity | ClaimKind::Bound | ClaimKind::Classification => {
            let refuted: Vec<&PointResult> = points.iter().filter(|p| p.verdict == Verdict::Refuted).collect();
            let confirmed = points.iter().filter(|p| p.verdict == Verdict::Confirmed).count();
            if let Some(r) = refuted.first() {
                (
                    Verdict::Refuted,
                    format!("{} of {} points refute it; e.g. at a = {}, ψ = {}: {}", refuted.len(), points.len(), r.a, r.psi, r.reason),
                    None,
                )
            } else if confirmed == points.len() && !points.is_empty() {
                (Verdict::Confirmed, format!("all {confirmed} points agree"), None)
            } else {
                (Verdict::Inconclusive, format!("{confirmed} of {} points decide; the others cannot", points.len()), None)
            }
        }
        ClaimKind::Asymptotic { order, .. } | ClaimKind::Exponent { exponent: order, .. } => {
            let exponent_kind = matches!(kind, ClaimKind::Exponent { .. });
            let used: Vec<&PointResult> = points
                .iter()
                .filter(|p| p.resolved && !p.predicted.is_empty())
                .filter(|p| if exponent_kind { p.measured_norm_ok() } else { p.abs_error > 0.0 })
                .collect();
            if used.len() < 3 {
                let why = points.iter().find(|p| !p.reason.is_empty() && !p.resolved).map(|p| p.reason.clone()).unwrap_or_default();
                return (
                    Verdict::Inconclusive,
                    format!("only {} of {} points resolve the error; {why}", used.len(), points.len()),
                    None,
                );
            }
            let x: Vec<f64> = used.iter().map(|p| p.param).collect();
            let y: Vec<f64> = used
                .iter()
                .map(|p| if exponent_kind { vec_norm(&p.measured) } else { study_error(kind, p) })
                .collect();
            let Some(fit) = power_law(&x, &y) else {
                return (Verdict::Inconclusive, "the fit failed (parameter values coincide)".into(), None);
            };
            let slack = ORDER_SLACK + 3.0 * fit.order_stderr;
            if exponent_kind {
                if (fit.order - order).abs() <= slack {
                    (
                        Verdict::Confirmed,
                        format!("fitted exponent {:.3} ± {:.3} matches {order} (allowed ± {slack:.2})", fit.order, fit.order_stderr),
                        Some(fit),
                    )
                } else {
                    (
                        Verdict::Refuted,
                        format!("fitted exponent {:.3} ± {:.3} differs from {order} by more than {slack:.2}", fit.order, fit.order_stderr),
                        Some(fit),
                    )
                }
            } else {
                // the ceiling applies to relative errors; an absolute error
                // of a quantity predicted to vanish has relative error 1
                let relative = matches!(kind, ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. });
                let min_rel =
                    if relative { used.iter().map(|p| p.rel_error).fold(f64::INFINITY, f64::min) } else { 0.0 };
                if fit.order >= order - slack && min_rel <= RELATIVE_ERROR_CEILING {
                    let beat = if fit.order > order + slack { " (better than claimed)" } else { "" };
                    (
                        Verdict::Confirmed,
                        format!(
                            "fitted order {:.3} ± {:.3} ≥ {order} − {slack:.2}{beat}; error ≈ {:.3e}·p^{:.2}",
                            fit.order, fit.order_stderr, fit.constant, fit.order
                        ),
                        Some(fit),
                    )
                } else if min_rel > RELATIVE_ERROR_CEILING {
                    (
                        Verdict::Refuted,
                        format!("the relative error stays above {RELATIVE_ERROR_CEILING} (smallest {min_rel:.3e}): the prediction does not approach the measurement"),
                        Some(fit),
                    )
                } else {
                    (
                        Verdict::Refuted,
                        format!(
                            "fitted order {:.3} ± {:.3} is below the claimed {order} − {slack:.2}: the error does not shrink at the claimed rate",
                            fit.order, fit.order_stderr
                        ),
                        Some(fit),
                    )
                }
            }
        }
    }
}

fn vec_norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn study_error(kind: &ClaimKind, p: &PointResult) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } => p.rel_error,
        _ => p.abs_error,
    }
}

impl PointResult {
    fn measured_norm_ok(&self) -> bool {
        vec_norm(&self.measured) > 0.0
    }
}

/// Runs `claim` over `points` and judges the whole.
pub fn run_points(claim: &dyn Claim, sw: &Swimmer, points: &[Point]) -> Result<ClaimResult, ClaimError> {
    let start = Instant::now();
    let info = claim.info();
    let mut results = Vec::with_capacity(points.len());
    for pt in points {
        match evaluate(claim, sw, pt) {
            Ok(r) => results.push(r),
            Err(ClaimError::Integration(e)) => results.push(failed_point(claim, sw, pt, format!("integration failed: {e}"))),
            Err(ClaimError::NotApplicable { reason, .. }) => {
                results.push(failed_point(claim, sw, pt, format!("outside the claim's regime: {reason}")))
            }
            Err(e) => return Err(e),
        }
    }
    let (verdict, reason, fit) = combine(&info.kind, &mut results);
    let fold_max = |it: &mut dyn Iterator<Item = f64>| it.filter(|x| x.is_finite()).fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
    let max_rel = fold_max(&mut results.iter().map(|p| p.rel_error));
    let (max_error, max_error_kind) = match info.kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } => (max_rel, "rel"),
        ClaimKind::Asymptotic { norm: ErrorNorm::Absolute, .. } => (fold_max(&mut results.iter().map(|p| p.abs_error)), "abs"),
        ClaimKind::Exponent { .. } => (max_rel, "rel"),
        ClaimKind::Identity => (fold_max(&mut results.iter().map(|p| p.abs_error)), "residual"),
        ClaimKind::Bound => (
            fold_max(&mut results.iter().filter(|p| !p.predicted.is_empty()).map(|p| p.measured[0] / p.predicted[0])),
            "of bound",
        ),
        ClaimKind::Classification => (None, ""),
    };
    Ok(ClaimResult {
        claim: info.id.into(),
        label: info.label.into(),
        section: info.section.into(),
        statement: info.statement.into(),
        kind: info.kind,
        verdict,
        reason,
        claimed_order: info.kind.claimed_order(),
        measured_order: fit.map(|f| f.order),
        fit,
        max_rel_error: max_rel,
        max_error,
        max_error_kind: max_error_kind.into(),
        points: results,
        corrects: info.corrects.map(String::from),
        seconds: start.elapsed().as_secs_f64(),
        derivation: None,
    })
}

fn failed_point(claim: &dyn Claim, sw: &Swimmer, pt: &Point, reason: String) -> PointResult {
    PointResult {
        a: pt.a,
        psi: pt.psi,
        eps: pt.eps,
        param: claim.param_value(sw, pt),
        predicted: vec![],
        measured: vec![],
        measured_decimal: vec![],
        abs_error: f64::NAN,
        rel_error: f64::NAN,
        integration_error: f64::NAN,
        accuracy: String::new(),
        resolved: false,
        verdict: Verdict::Inconclusive,
        reason,
        labels: None,
        note: None,
    }
}

/// The convergence study (or sweep) of `claim` on `sw`.
pub fn study(claim: &dyn Claim, sw: &Swimmer, quick: bool) -> Result<ClaimResult, ClaimError> {
    run_points(claim, sw, &claim.study_points(sw, quick))
}

/// Moves the asymptotic parameter of `pt` to `value`.
pub fn set_param(param: AsymptoticParam, sw: &Swimmer, pt: &Point, value: f64) -> Point {
    let mut p = *pt;
    match param {
        AsymptoticParam::A => p.a = value,
        AsymptoticParam::InvA => p.a = 1.0 / value,
        AsymptoticParam::SinPsi => {
            let s = value.clamp(0.0, 1.0).asin();
            p.psi = if pt.psi > std::f64::consts::FRAC_PI_2 { std::f64::consts::PI - s } else { s };
        }
        AsymptoticParam::Eps => p.eps = Some(value),
        AsymptoticParam::DeltaPsi => {
            let iota = sw.d.iota;
            let h = std::f64::consts::FRAC_PI_2;
            p.psi = if pt.psi < h { h - iota - value } else { h + iota + value };
        }
    }
    p
}

/// One claim at one point: the point's numbers and a verdict. For
/// asymptotic and exponent claims the verdict comes from a local study
/// (module docs).
pub fn check(claim: &dyn Claim, sw: &Swimmer, pt: &Point) -> Result<ClaimResult, ClaimError> {
    let info = claim.info();
    let points = match info.kind {
        ClaimKind::Asymptotic { param, .. } | ClaimKind::Exponent { param, .. } => {
            let custom = claim.local_points(sw, pt);
            if custom.len() >= 3 {
                custom
            } else {
                let v = claim.param_value(sw, pt);
                let up: Vec<Point> = [1.0, 2.0, 4.0].iter().map(|f| set_param(param, sw, pt, v * f)).collect();
                if up.iter().all(|q| claim.applies(sw, q).is_ok()) {
                    up
                } else {
                    [1.0, 0.5, 0.25].iter().map(|f| set_param(param, sw, pt, v * f)).collect()
                }
            }
        }
        _ => vec![*pt],
    };
    run_points(claim, sw, &points)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::claims::{ClaimInfo, Measure, Raw};
    use crate::sim::{Sim, SimReal};

    /// A synthetic claim: prediction 1 + a, measurement e^a − a²/2·(1 − k)…:
    /// the error is (a²/2)·k + O(a³), order 2.
    struct Synthetic {
        info: ClaimInfo,
        /// 0: error ~ a² (order 2); 1: a wrong formula (error ~ a); 2: noisy
        mode: u8,
    }
    impl Measure for Synthetic {
        fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
            let a = sim.num(pt.a);
            let one = a.like(1.0);
            let exact = a.exp();
            let pred = match self.mode {
                0 => one + &a,                 // exp(a) − (1 + a) ~ a²/2
                1 => one + &(a.clone() * &a.like(0.5)), // ~ 0.5 a: order 1
                _ => one + &a,
            };
            // mode 2: a "measurement" whose value depends on the rung by
            // more than its error: integration too coarse
            let meas = if self.mode == 2 {
                exact + &a.like(match sim.acc {
                    crate::sim::Accuracy::Dop853 { tol } => tol * 1e9,
                    crate::sim::Accuracy::TaylorF64 { tol } => tol * 1e9,
                    crate::sim::Accuracy::Mpfr { .. } => 1e-3,
                })
            } else {
                exact
            };
            Ok(Raw::scalar(pred, meas))
        }
    }
    impl Claim for Synthetic {
        fn info(&self) -> &ClaimInfo {
            &self.info
        }
        fn applies(&self, _sw: &Swimmer, _pt: &Point) -> Result<(), String> {
            Ok(())
        }
        fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
            pt.a
        }
        fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
            (0..6).map(|k| Point::new(0.1 / 2f64.powi(k), 1.0)).collect()
        }
        fn last_rung(&self) -> usize {
            2
        }
    }
    fn synthetic(mode: u8) -> Synthetic {
        Synthetic {
            info: ClaimInfo {
                id: "test/synthetic",
                label: "none",
                section: "none",
                statement: "exp a = 1 + a + O(a²)",
                kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 2.0, norm: ErrorNorm::Absolute },
                corrects: None,
            },
            mode,
        }
    }

    #[test]
    fn a_known_error_law_is_measured_at_its_order_and_confirmed() {
        let sw = Swimmer::paper_helix();
        let r = study(&synthetic(0), &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
        let q = r.measured_order.unwrap();
        assert!((q - 2.0).abs() < 0.1, "order {q}");
    }

    #[test]
    fn a_wrong_formula_is_refuted() {
        let sw = Swimmer::paper_helix();
        let r = study(&synthetic(1), &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
        assert!((r.measured_order.unwrap() - 1.0).abs() < 0.15, "{:?}", r.measured_order);
    }

    #[test]
    fn too_coarse_an_integrator_is_inconclusive() {
        let sw = Swimmer::paper_helix();
        let r = check(&synthetic(2), &sw, &Point::new(1e-3, 1.0)).unwrap();
        assert_eq!(r.verdict, Verdict::Inconclusive, "{}", r.reason);
        assert!(r.points.iter().all(|p| !p.resolved));
    }
}
