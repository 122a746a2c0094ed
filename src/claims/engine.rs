//! From measurements to verdicts.
//!
//! # The accuracy ladder
//! A measurement is taken at two successive rungs of [`crate::sim::LADDER`] ([`Rung`]); the second
//! is reported, with |v_{k+1} − v_k| (plus the measurement's own error
//! estimate) as its integration error. While the claim's error is not at
//! least [`INTEGRATION_MARGIN`] times that integration error, the engine
//! climbs one rung (up to the claim's last rung). A point whose error stays
//! unresolved is `inconclusive`.
//!
//! # Verdicts
//! A point outside the claim's regime, or a claim about another swimmer, is
//! `not-applicable`; a claim none of whose points applies is too. A claim
//! that applies but whose numbers cannot decide is `inconclusive`. An exact
//! proof for every swimmer is `proved` (see `crate::proofs`).
//!
//! * **Asymptotic** (study): the errors e(p) at the resolved points are fitted
//!   by e ≈ C pᵠ (log–log least squares) over each run of [`TAIL_POINTS`]
//!   consecutive parameter values; the run nearest the limit is the tail.
//!   - `refuted` when the smallest error is above [`RELATIVE_ERROR_CEILING`]
//!     of the measured quantity (for a nonzero prediction, in either norm:
//!     predicting 0, or any O(1) wrong value, for a quantity of size 1
//!     fails);
//!   - an error of a scalar quantity that changes sign inside the study is
//!     pre-asymptotic up to the change: only the points a factor
//!     [`SIGN_CHANGE_MARGIN`] beyond the last change are fitted;
//!   - `refuted` when the whole-study order (at least five values) is short
//!     of claimed − [`ORDER_SLACK`] even two standard errors up: an error
//!     that does not shrink is refuted whatever its scatter — unless it is
//!     still converging (the exception below), which is `inconclusive`;
//!   - `inconclusive` when fewer than [`MIN_STUDY_POINTS`] values are left,
//!     or the tail fit is too noisy to decide (standard error above
//!     [`FIT_NOISE_LIMIT`]). The fit's uncertainty never widens the
//!     acceptance: the slack is fixed, and a noisy fit is not confirmed;
//!   - `confirmed` when the tail order is at least claimed − [`ORDER_SLACK`]
//!     (a measured order above the claimed one is reported as it is, and
//!     confirms);
//!   - `inconclusive` when the tail is short by less than twice the slack
//!     while the whole study is not (the scatter of local orders of a vector
//!     of samples whose phases move with the parameter); the study extends;
//!   - otherwise `refuted`: a wrong constant or term makes the error stop
//!     shrinking where the wrong part dominates, and it dominates first at
//!     the smallest parameter, so the local order falls towards 0 there. The
//!     one exception is an error still converging — the tail order closer to
//!     the claimed one than the preceding window's by more than
//!     [`CONVERGING_ORDER_STEP`], and positive — which is `inconclusive`.
//!   Before giving up, a study that cannot decide extends itself, up to
//!   [`STUDY_EXTENSION_ROUNDS`] times, by [`STUDY_EXTENSION`] points towards
//!   the limit in each undecided block (also when another block confirms),
//!   and a confirmed study that cannot see a 1 % error in some term of its
//!   prediction ([`super::power`]) extends every block the same way. A
//!   prediction that is not a real number at a point of the regime refutes
//!   the claim.
//!   A study of several blocks (ψ and π − ψ, several a of a sweep in sin ψ)
//!   with enough points in each is judged block by block: refuted when one
//!   block is, confirmed when one block is and none refutes (the report names
//!   the blocks that cannot decide), inconclusive otherwise. The fit over the
//!   whole study is reported beside the tail's.
//! * **Exponent**: the measured quantity itself is fitted, by the same
//!   windows; the tail exponent q is judged by its own precision, δq =
//!   [`EXPONENT_STDERRS`] standard errors plus [`EXPONENT_NEXT_ORDER_FACTOR`]
//!   times the change of q from the preceding window (the next-order
//!   correction left in the tail), at least [`EXPONENT_PRECISION_FLOOR`]:
//!   `refuted` when |q − claimed| > δq,
//!   `confirmed` when |q − claimed| ≤ δq ≤ [`EXPONENT_RESOLUTION`],
//!   `inconclusive` (and the study extends) when δq is coarser than that.
//! * **Identity**: `confirmed` when the residual is within
//!   [`IDENTITY_ULPS`] ulps of the working precision (times the scale of the
//!   measured value), `refuted` otherwise.
//! * **Bound**: `confirmed` when measured + integration error ≤ bound,
//!   `refuted` when measured − integration error > bound.
//! * **Classification**: the labels agree or they do not.
//!
//! A single-point `check` of an asymptotic or exponent claim runs the same
//! rule on a local study of five points: the point and its asymptotic
//! parameter doubled up to sixteen times (halved, when doubling leaves the
//! regime).
//!
//! What each study would refute is measured by [`super::power`]: the same
//! measurements re-judged against perturbed predictions.

use std::time::Instant;

use super::{AsymptoticParam, Claim, ClaimKind, Compared, ErrorNorm, Point, PointReason};
use crate::error::ClaimError;
use crate::fit::{PowerFit, power_law};
use crate::real::{Mpfr, Real};
use crate::sim::{Rung, Rungs};
use crate::swimmer::Swimmer;
use crate::tolerances::{
    CONVERGING_ORDER_STEP, EXPONENT_NEXT_ORDER_FACTOR, EXPONENT_PRECISION_FLOOR, EXPONENT_RESOLUTION, EXPONENT_STDERRS, FIT_NOISE_LIMIT, IDENTITY_ULPS, INTEGRATION_MARGIN, MIN_STUDY_POINTS, ORDER_SLACK, RELATIVE_ERROR_CEILING,
    SIGN_CHANGE_ANGLE_COS, SIGN_CHANGE_MARGIN, STIFF_A_MAX, STUDY_EXTENSION, STUDY_EXTENSION_ROUNDS, TAIL_POINTS,
};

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
    /// The exact proof and the measurement disagree (proved for every
    /// swimmer, refuted by the numbers here): one of them is defective.
    Contradiction,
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
            Verdict::Contradiction => "contradiction",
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
    /// pred − meas by component, computed at the working precision.
    #[serde(skip)]
    pub difference: Vec<f64>,
    /// Components per sample of the vectors (0: unrelated components).
    #[serde(skip)]
    pub stride: usize,
    /// The prediction's terms, for the power of the study (empty: the
    /// prediction is one term).
    #[serde(skip)]
    pub terms: Vec<super::TermValues>,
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
    /// Why, with the numbers that decided it.
    pub reason: PointReason,
    /// Labels, for classifications.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub labels: Option<super::Labels>,
    /// Remark.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// The quantity itself, when `predicted` and `measured` are normalised.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub physical: Option<super::Physical>,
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
    /// What the study's measurements would refute ([`super::power`]).
    pub power: Option<super::power::Power>,
    /// A certificate of the verdict, when asked for (`magswim verify
    /// --certify`; [`crate::validated::certify`]): a rigorous enclosure at
    /// one of the study's points, or an exact counterexample.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certificate: Option<Certificate>,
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
fn target(kind: &ClaimKind, r: &Compared) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } => r.rel_error,
        ClaimKind::Asymptotic { norm: ErrorNorm::Absolute, .. } => r.abs_error,
        ClaimKind::Exponent { .. } => r.measured_norm,
        ClaimKind::Bound => r.abs_error,
        ClaimKind::Identity | ClaimKind::Classification => f64::INFINITY,
    }
}

fn in_norm(kind: &ClaimKind, r: &Compared, abs_err: f64) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } if r.measured_norm > 0.0 => abs_err / r.measured_norm,
        _ => abs_err,
    }
}

/// The rungs a measurement at `pt` may climb: in the stiff regime a <
/// [`STIFF_A_MAX`] a claim that starts on the f64 rungs (there Radau IIA,
/// [`crate::sim::Sim::stepper`]) stays on them. The MPFR rungs integrate with
/// the explicit Taylor method, whose steps the fast relaxation holds O(1):
/// its cost grows like 1/a (68 530 steps of 128 bits per period at a = 10⁻⁶,
/// about 20 s). A point the f64 rungs do not resolve there is unresolved,
/// and the study decides on the points it resolves.
fn stiff_cap(rungs: Rungs, pt: &Point) -> Rungs {
    if pt.a < STIFF_A_MAX && rungs.first <= Rung::TaylorF64 {
        Rungs::new(rungs.first, rungs.last.min(Rung::TaylorF64))
    } else {
        rungs
    }
}

/// Measures `claim` at `pt`, climbing the accuracy ladder until the error is
/// resolved (see the module docs). The verdict field is provisional.
pub fn evaluate(claim: &dyn Claim, sw: &Swimmer, pt: &Point) -> Result<PointResult, ClaimError> {
    evaluate_on(claim, sw, pt, claim.rungs())
}

/// [`evaluate`] on the given rungs of the ladder.
pub fn evaluate_on(claim: &dyn Claim, sw: &Swimmer, pt: &Point, rungs: Rungs) -> Result<PointResult, ClaimError> {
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
            difference: vec![],
            stride: 0,
            terms: vec![],
            abs_error: f64::NAN,
            rel_error: f64::NAN,
            integration_error: f64::NAN,
            accuracy: String::new(),
            resolved: false,
            verdict: Verdict::NotApplicable,
            reason: PointReason::OutOfRegime(why),
            labels: None,
            note: None,
            physical: None,
        });
    }
    let rungs = claim.rungs_at(pt, rungs);
    let (first, last) = (rungs.first, stiff_cap(rungs, pt).last.max(rungs.first));
    let mut prev = claim.measure_at(sw, pt, first.accuracy())?;
    let mut rung = first;
    let mut ie = in_norm(&info.kind, &prev, prev.own_error);
    let mut cur = prev.clone();
    // a prediction that is not a real number refutes the claim at any rung:
    // there is nothing to resolve by climbing
    let single = matches!(info.kind, ClaimKind::Identity | ClaimKind::Classification)
        || first == last
        || undefined_prediction(&prev.predicted, &prev.measured).is_some();
    if !single {
        while let Some(next) = rung.next() {
            cur = claim.measure_at(sw, pt, next.accuracy())?;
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
        PointReason::None
    } else {
        PointReason::Unresolved { integration_error: ie, error: target(&info.kind, &cur), rung: rung.accuracy().label_at(pt.a) }
    };
    Ok(PointResult {
        a: pt.a,
        psi: pt.psi,
        eps: pt.eps,
        param,
        predicted: cur.predicted,
        measured: cur.measured,
        measured_decimal: cur.measured_decimal,
        difference: cur.difference,
        stride: cur.stride,
        terms: cur.terms,
        abs_error: cur.abs_error,
        rel_error: cur.rel_error,
        integration_error: ie,
        accuracy: rung.accuracy().label_at(pt.a),
        resolved: resolved || single,
        verdict: Verdict::Inconclusive,
        reason,
        labels: cur.labels,
        note: cur.note,
        physical: cur.physical,
    })
}

/// A certificate of a claim's verdict (`verify --certify`): an enclosure of
/// the true period by a validated integration (interval arithmetic,
/// Krawczyk) and hence of the printed formula's relative error (`kind`
/// "period"), or another validated or exact statement (`statement`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Certificate {
    /// "period", "exact" (a counterexample of exact algebra),
    /// "equilibrium" (a validated relative equilibrium), "integral-sign".
    pub kind: String,
    /// Whether `statement` is a theorem (false: the proof failed or was not
    /// attempted, and `statement` says why).
    pub proved: bool,
    /// What is proved, with its numbers.
    pub statement: String,
    /// Mason number of the point (null where the statement has none).
    pub a: f64,
    /// Cone angle of the point.
    pub psi: f64,
    /// Working precision of the enclosure.
    pub bits: u32,
    /// Lower end of the enclosure of the period (decimal).
    pub period_lo: String,
    /// Upper end of the enclosure of the period (decimal).
    pub period_hi: String,
    /// Lower bound of the formula's relative error (T_formula − T)/T.
    pub relative_error_lo: f64,
    /// Upper bound of the formula's relative error.
    pub relative_error_hi: f64,
    /// The bound the claim states at this point, if any.
    pub bound: Option<f64>,
    /// `proved`, `refuted (proved)`, `undecided` (against the bound), or
    /// `enclosed` (no bound: the error itself is enclosed); `failed: …` when
    /// the proof did not succeed, with its reason.
    pub decision: String,
}

/// The number of components of a prediction that are not real numbers (NaN
/// or infinite) when every component of the measurement is finite, if any:
/// inside the claim's regime such a formula predicts nothing, and is refuted
/// ([`PointReason::UndefinedPrediction`]). A measurement that is not finite
/// is a failed measurement instead, and decides nothing.
pub(crate) fn undefined_prediction(predicted: &[f64], measured: &[f64]) -> Option<PointReason> {
    let undefined = predicted.iter().filter(|v| !v.is_finite()).count();
    (undefined > 0 && !measured.is_empty() && measured.iter().all(|v| v.is_finite()))
        .then_some(PointReason::UndefinedPrediction { undefined, components: predicted.len() })
}

/// Point-wise verdicts for the kinds that have them.
fn point_verdict(kind: &ClaimKind, p: &mut PointResult, bits: u32) {
    if p.verdict == Verdict::NotApplicable || p.reason.is_failure() {
        return; // outside the regime, or the measurement failed
    }
    if let Some(why) = undefined_prediction(&p.predicted, &p.measured) {
        p.verdict = Verdict::Refuted;
        p.reason = why;
        return;
    }
    match kind {
        ClaimKind::Identity => {
            let eps = 2f64.powi(1 - bits as i32);
            let scale = p.measured.iter().chain(&p.predicted).fold(1.0f64, |m, x| m.max(x.abs()));
            let tol = IDENTITY_ULPS * eps * scale;
            p.verdict = if p.abs_error <= tol { Verdict::Confirmed } else { Verdict::Refuted };
            p.reason = PointReason::Residual { residual: p.abs_error, tolerance: tol, bits };
        }
        ClaimKind::Bound => {
            let (b, m) = (p.predicted[0], p.measured[0]);
            let ie = p.integration_error;
            p.verdict = bound_verdict(m, ie, b);
            p.reason = PointReason::Bound { measured: m, bound: b, integration_error: ie, verdict: p.verdict };
        }
        ClaimKind::Classification => match &p.labels {
            Some(l) => {
                p.verdict = match &l.observed {
                    super::Observed::Unresolved => Verdict::Inconclusive,
                    super::Observed::Label(meas) if *meas == l.predicted => Verdict::Confirmed,
                    super::Observed::Label(_) => Verdict::Refuted,
                };
                p.reason = PointReason::Labels { predicted: l.predicted.clone(), observed: l.observed.clone() };
            }
            None => {
                p.verdict = Verdict::Inconclusive;
                p.reason = PointReason::NoLabels;
            }
        },
        ClaimKind::Asymptotic { .. } | ClaimKind::Exponent { .. } => {
            p.verdict = if p.resolved { Verdict::Confirmed } else { Verdict::Inconclusive };
            if p.resolved && p.reason.is_empty() {
                p.reason = PointReason::Resolved;
            }
        }
    }
}

/// A measurement made outside the accuracy ladder, for the engine to judge
/// by the rules of a study: along a continuation branch, where the cycle is
/// corrected by Newton's method and its integration error comes from the
/// same cycle recomputed at a tighter tolerance.
#[derive(Clone, Debug, PartialEq)]
pub struct ExternalMeasurement {
    /// a.
    pub a: f64,
    /// ψ.
    pub psi: f64,
    /// The value of the claim's asymptotic parameter.
    pub param: f64,
    /// Prediction.
    pub predicted: Vec<f64>,
    /// Measurement.
    pub measured: Vec<f64>,
    /// Integration error, in the claim's norm (relative for a relative
    /// claim, in the units of the measured quantity otherwise).
    pub integration_error: f64,
    /// Where the measurement comes from, shown as the point's accuracy.
    pub source: &'static str,
}

impl ExternalMeasurement {
    fn point(&self, kind: &ClaimKind) -> PointResult {
        let c: Compared = super::Comparison::vector(self.predicted.clone(), self.measured.clone()).into();
        let error = target(kind, &c);
        let resolved = error >= INTEGRATION_MARGIN * self.integration_error;
        PointResult {
            a: self.a,
            psi: self.psi,
            eps: None,
            param: self.param,
            predicted: c.predicted,
            measured: c.measured,
            measured_decimal: c.measured_decimal,
            difference: c.difference,
            stride: 0,
            terms: vec![],
            abs_error: c.abs_error,
            rel_error: c.rel_error,
            integration_error: self.integration_error,
            accuracy: self.source.into(),
            resolved,
            verdict: Verdict::Inconclusive,
            reason: if resolved {
                PointReason::None
            } else {
                PointReason::Unresolved { integration_error: self.integration_error, error, rung: self.source.into() }
            },
            labels: None,
            note: None,
            physical: None,
        }
    }
}

/// The engine's verdict on measurements made outside it: each becomes a
/// point of a study of a claim of kind `kind`, judged by `combine` (the
/// tail fit, the order slack, the size ceiling, the sign-change rule, as for
/// every study). Returns the verdict, its reason and the fit.
pub fn judge_measurements(kind: &ClaimKind, measurements: &[ExternalMeasurement]) -> (Verdict, String, Option<PowerFit>) {
    let mut points: Vec<PointResult> = measurements.iter().map(|m| m.point(kind)).collect();
    combine(kind, &mut points)
}

/// The verdict on a bound: confirmed when the measured quantity plus its
/// integration error is within the bound, refuted when the measured quantity
/// minus its integration error exceeds it, inconclusive in between.
pub fn bound_verdict(measured: f64, integration_error: f64, bound: f64) -> Verdict {
    if measured + integration_error <= bound {
        Verdict::Confirmed
    } else if measured - integration_error > bound {
        Verdict::Refuted
    } else {
        Verdict::Inconclusive
    }
}

/// Combines point verdicts (pointwise kinds) or fits (asymptotic kinds).
pub(crate) fn combine(kind: &ClaimKind, points: &mut [PointResult]) -> (Verdict, String, Option<PowerFit>) {
    for p in points.iter_mut() {
        let bits = p.accuracy.split('(').nth(1).and_then(|s| s.trim_end_matches(')').parse::<u32>().ok());
        let bits = if p.accuracy.starts_with("taylor-mpfr") { bits.unwrap_or(53) } else { 53 };
        point_verdict(kind, p, bits);
    }
    let applicable = points.iter().filter(|p| p.verdict != Verdict::NotApplicable).count();
    if applicable == 0 {
        let why = points.first().map(|p| p.reason.to_string()).unwrap_or_else(|| "no points".into());
        return (Verdict::NotApplicable, format!("no point of the study is in the claim's domain: {why}"), None);
    }
    // a prediction that is not a real number inside the regime refutes every
    // kind of claim, whatever the other points say
    let undefined: Vec<&PointResult> = points.iter().filter(|p| matches!(p.reason, PointReason::UndefinedPrediction { .. })).collect();
    if let Some(u) = undefined.first() {
        let at = match u.eps {
            Some(e) => format!("a = {}, ψ = {}, ε = {e}", u.a, u.psi),
            None => format!("a = {}, ψ = {}", u.a, u.psi),
        };
        return (Verdict::Refuted, format!("{} of {applicable} points refute it; e.g. at {at}: {}", undefined.len(), u.reason), None);
    }
    match kind {
        ClaimKind::Identity | ClaimKind::Bound | ClaimKind::Classification => {
            let refuted: Vec<&PointResult> = points.iter().filter(|p| p.verdict == Verdict::Refuted).collect();
            let confirmed = points.iter().filter(|p| p.verdict == Verdict::Confirmed).count();
            if let Some(r) = refuted.first() {
                (
                    Verdict::Refuted,
                    format!("{} of {} points refute it; e.g. at a = {}, ψ = {}: {}", refuted.len(), applicable, r.a, r.psi, r.reason),
                    None,
                )
            } else if confirmed == applicable {
                (Verdict::Confirmed, format!("all {confirmed} points agree"), None)
            } else {
                (Verdict::Inconclusive, format!("{confirmed} of {applicable} points decide; the others cannot"), None)
            }
        }
        ClaimKind::Asymptotic { order, .. } | ClaimKind::Exponent { exponent: order, .. } => judge_fit(kind, *order, points),
    }
}

/// The values a study fits: the error (asymptotic claims) or the measured
/// quantity (exponent claims), at the resolved points.
fn fitted_values(kind: &ClaimKind, points: &[PointResult]) -> (Vec<f64>, Vec<f64>) {
    let exponent_kind = matches!(kind, ClaimKind::Exponent { .. });
    points
        .iter()
        .filter(|p| p.resolved && !p.predicted.is_empty() && p.verdict != Verdict::NotApplicable)
        .map(|p| (p.param, if exponent_kind { vec_norm(&p.measured) } else { study_error(kind, p) }))
        .filter(|(x, y)| *x > 0.0 && x.is_finite() && *y > 0.0 && y.is_finite())
        .unzip()
}

/// The coordinates of a point other than its asymptotic parameter: points
/// that share them form one block of a study (one ψ of a study in a, one
/// side of ψ = π/2 of a study in sin ψ, …).
fn block_key(param: AsymptoticParam, p: &PointResult) -> (u64, u64, u64) {
    let bits = |x: f64| x.to_bits();
    let h = std::f64::consts::FRAC_PI_2;
    let eps = p.eps.map_or(0, bits);
    match param {
        AsymptoticParam::A | AsymptoticParam::InvA => (0, bits(p.psi), eps),
        // a sweep in ε carries its ε as the point's eps: the parameter, not
        // a coordinate of the block
        AsymptoticParam::SinPsi | AsymptoticParam::DeltaPsi => (bits(p.a), u64::from(p.psi > h), 0),
        AsymptoticParam::Eps => (bits(p.a), bits(p.psi), 0),
    }
}

/// The rule for asymptotic and exponent claims (module docs): a study made
/// of several blocks, each with enough points of its own, is judged block by
/// block (a block's constant is its own, and pooling blocks with different
/// constants blurs the fit); it is refuted when a block is, confirmed when a
/// block is and none refutes.
fn judge_fit(kind: &ClaimKind, order: f64, points: &[PointResult]) -> (Verdict, String, Option<PowerFit>) {
    let param = match kind {
        ClaimKind::Asymptotic { param, .. } | ClaimKind::Exponent { param, .. } => *param,
        _ => return judge_block(kind, order, points),
    };
    let mut blocks: Vec<((u64, u64, u64), Vec<PointResult>)> = Vec::new();
    for p in points.iter().filter(|p| p.verdict != Verdict::NotApplicable) {
        let k = block_key(param, p);
        match blocks.iter_mut().find(|(key, _)| *key == k) {
            Some((_, v)) => v.push(p.clone()),
            None => blocks.push((k, vec![p.clone()])),
        }
    }
    let enough = |v: &[PointResult]| {
        let (x, _) = fitted_values(kind, v);
        let mut d = x;
        d.sort_by(f64::total_cmp);
        d.dedup();
        d.len() >= MIN_STUDY_POINTS
    };
    if blocks.len() < 2 || !blocks.iter().all(|(_, v)| enough(v)) {
        return judge_block(kind, order, points);
    }
    let name = |v: &[PointResult]| {
        let p = &v[0];
        match param {
            AsymptoticParam::A | AsymptoticParam::InvA => format!("ψ = {}", p.psi),
            AsymptoticParam::Eps => format!("a = {}, ψ = {}", p.a, p.psi),
            _ => format!("a = {}, ψ {} π/2", p.a, if p.psi > std::f64::consts::FRAC_PI_2 { ">" } else { "<" }),
        }
    };
    let judged: Vec<(String, (Verdict, String, Option<PowerFit>))> =
        blocks.iter().map(|(_, v)| (name(v), judge_block(kind, order, v))).collect();
    if let Some((n, (v, r, f))) = judged.iter().find(|(_, j)| j.0 == Verdict::Refuted) {
        return (*v, format!("block {n}: {r}"), *f);
    }
    let confirmed: Vec<&(String, (Verdict, String, Option<PowerFit>))> =
        judged.iter().filter(|(_, j)| j.0 == Verdict::Confirmed).collect();
    let undecided: Vec<&(String, (Verdict, String, Option<PowerFit>))> =
        judged.iter().filter(|(_, j)| j.0 != Verdict::Confirmed).collect();
    if confirmed.is_empty() {
        let (n, (v, r, f)) = undecided[0];
        return (*v, format!("block {n}: {r}"), *f);
    }
    // no block refutes: report the confirming block with the lowest order,
    // and name the blocks whose numbers cannot decide
    let (n, (_, r, f)) = confirmed
        .iter()
        .min_by(|a, b| {
            let o = |j: &(Verdict, String, Option<PowerFit>)| j.2.map_or(f64::INFINITY, |f| f.order);
            o(&a.1).total_cmp(&o(&b.1))
        })
        .expect("at least one confirming block");
    let rest = if undecided.is_empty() {
        String::new()
    } else {
        format!("; undecided: {}", undecided.iter().map(|(n, (_, r, _))| format!("block {n}: {r}")).collect::<Vec<_>>().join("; "))
    };
    (Verdict::Confirmed, format!("{} of {} blocks confirm, none refutes; lowest, {n}: {r}{rest}", confirmed.len(), judged.len()), *f)
}

/// The rule on one block of points (module docs).
fn judge_block(kind: &ClaimKind, order: f64, points: &[PointResult]) -> (Verdict, String, Option<PowerFit>) {
    let exponent_kind = matches!(kind, ClaimKind::Exponent { .. });
    // the size of the error relative to the quantity: a prediction that does
    // not approach the measurement fails whatever the slope (not for claims
    // whose prediction is 0: their quantity itself vanishes)
    let predicts_something = points.iter().any(|p| p.predicted.iter().any(|v| *v != 0.0));
    let min_rel = points
        .iter()
        .filter(|p| p.resolved && !p.predicted.is_empty())
        .map(|p| p.rel_error)
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min);
    if !exponent_kind && predicts_something && min_rel.is_finite() && min_rel > RELATIVE_ERROR_CEILING {
        let (x, y) = fitted_values(kind, points);
        return (
            Verdict::Refuted,
            format!(
                "the error stays above {RELATIVE_ERROR_CEILING} of the quantity (smallest relative error {min_rel:.3e}): the prediction does not approach the measurement"
            ),
            power_law(&x, &y),
        );
    }
    // an error that changes sign inside the study is pre-asymptotic up to
    // the change: only the points a factor SIGN_CHANGE_MARGIN beyond the last
    // change (towards the limit) are fitted
    let (kept, crossing) = if exponent_kind { (points.to_vec(), None) } else { beyond_sign_change(points) };
    let (x, y) = fitted_values(kind, &kept);
    let mut distinct = x.clone();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    let crossing_text = crossing.map(|c| format!("the error changes sign near p = {c:.3e}; ")).unwrap_or_default();
    if distinct.len() < MIN_STUDY_POINTS {
        let why = points.iter().find(|p| !p.reason.is_empty() && !p.resolved).map(|p| p.reason.to_string()).unwrap_or_default();
        return (
            Verdict::Inconclusive,
            format!(
                "{crossing_text}only {} of {} points resolve the error{} (at least {MIN_STUDY_POINTS} values needed){}",
                x.len(),
                points.len(),
                if crossing.is_some() { " beyond it" } else { "" },
                if why.is_empty() { String::new() } else { format!("; {why}") }
            ),
            power_law(&x, &y),
        );
    }
    let Some(fit) = power_law(&x, &y) else {
        return (Verdict::Inconclusive, "the fit failed (parameter values coincide)".into(), None);
    };
    let windows = local_orders(&x, &y);
    let Some(&tail_fit) = windows.last() else {
        return (Verdict::Inconclusive, "the fit failed (parameter values coincide)".into(), Some(fit));
    };
    let previous = windows.len().checked_sub(2).map(|i| windows[i]);
    let what = if exponent_kind { "exponent" } else { "order" };
    let described = |f: &PowerFit| format!("{:.3} ± {:.3}", f.order, f.order_stderr);
    let summary = format!("over the study {}; at the {TAIL_POINTS} values nearest the limit {}", described(&fit), described(&tail_fit));
    if exponent_kind {
        let (v, why) = judge_exponent(order, &tail_fit, previous.as_ref(), &summary);
        return (v, why, Some(fit));
    }
    // an error that does not shrink over the study, whatever its scatter, is
    // refuted: even the fit's most favourable reading (two standard errors
    // up) is short of the claimed order
    let significantly_short =
        if exponent_kind { (fit.order - order).abs() - 2.0 * fit.order_stderr > ORDER_SLACK } else { fit.order + 2.0 * fit.order_stderr < order - ORDER_SLACK };
    let off = |q: f64| if exponent_kind { (q - order).abs() } else { order - q };
    // an error still converging: the local order nearest the limit closer to
    // the claimed one than the preceding window's by more than
    // CONVERGING_ORDER_STEP, within twice the slack, and positive. A wrong
    // constant or term does the opposite (its local order falls towards 0),
    // so this defers only a study whose error is still approaching its law
    // (a swimmer whose O(ε) remainder has a large constant); more points
    // decide, and a study that stays short after its extension is refuted
    let converging = previous.is_some_and(|prev| {
        off(tail_fit.order) < off(prev.order) - CONVERGING_ORDER_STEP
            && off(tail_fit.order) <= 2.0 * ORDER_SLACK
            && (exponent_kind || tail_fit.order > 0.0)
    });
    if significantly_short && distinct.len() >= MIN_STUDY_POINTS + 1 && !converging {
        return (
            Verdict::Refuted,
            format!(
                "{crossing_text}fitted {what} over the study {} is short of {order} by more than {ORDER_SLACK} even two standard errors up: the {} does not follow the claimed law ({summary})",
                described(&fit),
                if exponent_kind { "quantity" } else { "error" }
            ),
            Some(fit),
        );
    }
    // the tail decides; the whole-study fit is reported (its curvature is the
    // approach to the limit, not evidence about it)
    if tail_fit.order_stderr > FIT_NOISE_LIMIT {
        return (
            Verdict::Inconclusive,
            format!("{crossing_text}the fit is too noisy to decide: standard error above {FIT_NOISE_LIMIT} ({summary})"),
            Some(fit),
        );
    }
    if off(tail_fit.order) <= ORDER_SLACK && !significantly_short {
        let beat = if !exponent_kind && tail_fit.order > order + ORDER_SLACK { " (better than claimed)" } else { "" };
        return (
            Verdict::Confirmed,
            format!(
                "{crossing_text}fitted {what} nearest the limit {} {} {order}{}{beat} ({summary}){}",
                described(&tail_fit),
                if exponent_kind { "matches" } else { "≥" },
                if exponent_kind { format!(" within ± {ORDER_SLACK}") } else { format!(" − {ORDER_SLACK}") },
                if exponent_kind { String::new() } else { format!("; error ≈ {:.3e}·p^{:.2}", fit.constant, fit.order) }
            ),
            Some(fit),
        );
    }
    // short of the claim nearest the limit, but by less than twice the slack
    // while the whole study is not short: the scatter of local orders of a
    // vector of samples (±0.3 between halvings when the samples' phases move
    // with the parameter) can do that; more points decide
    if off(tail_fit.order) <= 2.0 * ORDER_SLACK && off(fit.order) <= ORDER_SLACK {
        return (
            Verdict::Inconclusive,
            format!(
                "{crossing_text}the {what} nearest the limit {} is short of {order} by less than {:.1} while the study's is not: the study does not decide ({summary})",
                described(&tail_fit),
                2.0 * ORDER_SLACK
            ),
            Some(fit),
        );
    }
    // short of the claim nearest the limit: refuted, unless the local order
    // is still moving towards the claimed one (an error still converging,
    // e.g. past a sign change), where more points decide
    if let Some(prev) = previous {
        let towards =
            off(tail_fit.order) < off(prev.order) - CONVERGING_ORDER_STEP && off(tail_fit.order) <= 2.0 * ORDER_SLACK;
        let decreasing = exponent_kind || tail_fit.order > 0.0;
        if towards && decreasing {
            return (
                Verdict::Inconclusive,
                format!(
                    "{crossing_text}the local {what} is still moving towards {order} ({:.3} before, {:.3} nearest the limit): the study does not reach the limit ({summary})",
                    prev.order, tail_fit.order
                ),
                Some(fit),
            );
        }
    }
    let rule = if exponent_kind { format!("differs from {order} by more than {ORDER_SLACK}") } else { format!("is below {order} − {ORDER_SLACK}") };
    (
        Verdict::Refuted,
        format!(
            "{crossing_text}fitted {what} nearest the limit {} {rule}: the {} does not follow the claimed law ({summary})",
            described(&tail_fit),
            if exponent_kind { "quantity" } else { "error" }
        ),
        Some(fit),
    )
}

/// The precision of an exponent measured by a study: [`EXPONENT_STDERRS`]
/// standard errors of the tail fit plus [`EXPONENT_NEXT_ORDER_FACTOR`] times
/// the change of the local exponent from the preceding window to the tail
/// (the estimate of the next-order correction still in the tail), at least
/// [`EXPONENT_PRECISION_FLOOR`]; infinite when the study has a single
/// window.
pub(crate) fn exponent_tolerance(claimed: f64, tail: &PowerFit, previous: Option<&PowerFit>) -> f64 {
    match previous {
        Some(prev) => (EXPONENT_STDERRS * tail.order_stderr + EXPONENT_NEXT_ORDER_FACTOR * next_order_change(claimed, tail, prev))
            .max(EXPONENT_PRECISION_FLOOR),
        None => f64::INFINITY,
    }
}

/// The change of the local exponent from the window before to the tail (the
/// next-order correction a true law still carries there).
fn next_order_change(claimed: f64, tail: &PowerFit, prev: &PowerFit) -> f64 {
    // either way: at the end of a study the local exponent of a true law can
    // also leave the claimed one (the generic body's infinite period, −0.484
    // → −0.459, where the O(a) shift of the boundary starts to matter); such
    // a study is then too imprecise to decide, not refuted
    let _ = claimed;
    (tail.order - prev.order).abs()
}

/// The rule for exponent claims: the exponent nearest the limit is compared
/// with the claimed one within its own precision ([`exponent_tolerance`]).
/// Refuted when it is further off than that; confirmed when it is within it
/// and the precision is at least [`EXPONENT_RESOLUTION`] (so that an exponent
/// off by twice that is refuted); inconclusive otherwise (the study extends).
fn judge_exponent(claimed: f64, tail: &PowerFit, previous: Option<&PowerFit>, summary: &str) -> (Verdict, String) {
    let tol = exponent_tolerance(claimed, tail, previous);
    let off = (tail.order - claimed).abs();
    let precision = match previous {
        Some(prev) => format!(
            "±{tol:.3} = max({EXPONENT_STDERRS}·{:.4} (standard error) + {EXPONENT_NEXT_ORDER_FACTOR}·{:.4} (change from the preceding window, {:.4}), {EXPONENT_PRECISION_FLOOR})",
            tail.order_stderr,
            next_order_change(claimed, tail, prev),
            prev.order
        ),
        None => "unknown (a single window)".into(),
    };
    if off > tol {
        return (
            Verdict::Refuted,
            format!(
                "fitted exponent nearest the limit {:.4} differs from {claimed} by {off:.3}, more than its precision {precision}: the quantity does not follow the claimed law ({summary})",
                tail.order
            ),
        );
    }
    if tol > EXPONENT_RESOLUTION {
        return (
            Verdict::Inconclusive,
            format!(
                "fitted exponent nearest the limit {:.4} is within its precision {precision} of {claimed}, but that precision is coarser than {EXPONENT_RESOLUTION}: the study does not decide ({summary})",
                tail.order
            ),
        );
    }
    (
        Verdict::Confirmed,
        format!("fitted exponent nearest the limit {:.4} matches {claimed} within its precision {precision} ({summary})", tail.order),
    )
}

/// The points of a block beyond its last sign change of the error (towards
/// the limit, by a factor [`SIGN_CHANGE_MARGIN`] in the parameter), and the
/// parameter value before that change, for a scalar quantity: its error
/// changes sign between two consecutive parameter values when the cosine of
/// their differences is below [`SIGN_CHANGE_ANGLE_COS`].
fn beyond_sign_change(points: &[PointResult]) -> (Vec<PointResult>, Option<f64>) {
    let mut used: Vec<&PointResult> = points
        .iter()
        .filter(|p| p.resolved && !p.difference.is_empty() && p.param.is_finite() && p.param > 0.0 && p.abs_error > 0.0)
        .collect();
    // only a scalar quantity has a sign that means the same at every point:
    // the components of a vector of samples are other phases of the motion
    // at each parameter value
    if used.iter().any(|p| p.difference.len() != 1) {
        return (points.to_vec(), None);
    }
    used.sort_by(|a, b| b.param.total_cmp(&a.param));
    let cos = |a: &PointResult, b: &PointResult| {
        let dot: f64 = a.difference.iter().zip(&b.difference).map(|(x, y)| x * y).sum();
        let na: f64 = a.difference.iter().map(|x| x * x).sum::<f64>().sqrt();
        let nb: f64 = b.difference.iter().map(|x| x * x).sum::<f64>().sqrt();
        if na > 0.0 && nb > 0.0 && a.difference.len() == b.difference.len() { dot / (na * nb) } else { 1.0 }
    };
    let mut crossing = None;
    for w in used.windows(2) {
        if cos(w[0], w[1]) < SIGN_CHANGE_ANGLE_COS {
            crossing = Some(w[0].param);
        }
    }
    match crossing {
        None => (points.to_vec(), None),
        Some(c) => (points.iter().filter(|p| p.param <= c / SIGN_CHANGE_MARGIN * (1.0 + 1e-12)).cloned().collect(), Some(c)),
    }
}

/// Fits over every run of [`TAIL_POINTS`] consecutive distinct parameter
/// values, from the largest values to those nearest the limit (the last is
/// the tail fit).
fn local_orders(x: &[f64], y: &[f64]) -> Vec<PowerFit> {
    let mut distinct: Vec<f64> = x.to_vec();
    distinct.sort_by(|a, b| b.total_cmp(a));
    distinct.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs());
    let mut out = Vec::new();
    for w in distinct.windows(TAIL_POINTS) {
        let (hi, lo) = (w[0] * (1.0 + 1e-12), w[TAIL_POINTS - 1] * (1.0 - 1e-12));
        let (wx, wy): (Vec<f64>, Vec<f64>) = x.iter().zip(y).filter(|(p, _)| **p <= hi && **p >= lo).map(|(p, e)| (*p, *e)).unzip();
        if let Some(f) = power_law(&wx, &wy) {
            out.push(f);
        }
    }
    out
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


/// Runs `claim` over `points` and judges the whole.
pub fn run_points(claim: &dyn Claim, sw: &Swimmer, points: &[Point]) -> Result<ClaimResult, ClaimError> {
    run_points_on(claim, sw, points, claim.rungs())
}

/// [`run_points`] on the given rungs of the ladder.
pub fn run_points_on(claim: &dyn Claim, sw: &Swimmer, points: &[Point], rungs: Rungs) -> Result<ClaimResult, ClaimError> {
    let start = Instant::now();
    let info = claim.info();
    let mut results = Vec::with_capacity(points.len());
    for pt in points {
        match evaluate_on(claim, sw, pt, rungs) {
            Ok(r) => results.push(r),
            Err(ClaimError::Integration(e)) => results.push(failed_point(claim, sw, pt, PointReason::IntegrationFailed(e.to_string()))),
            Err(ClaimError::NotApplicable { reason, .. }) => {
                // the statement says nothing at this point (no equilibrium to
                // check): the point is not counted for or against the claim
                let mut p = failed_point(claim, sw, pt, PointReason::NothingToCheck(reason));
                p.verdict = Verdict::NotApplicable;
                results.push(p)
            }
            Err(ClaimError::Measurement { reason, .. }) => results.push(failed_point(claim, sw, pt, PointReason::MeasurementFailed(reason))),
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
    let mut result = ClaimResult {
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
        power: None,
        certificate: None,
        seconds: start.elapsed().as_secs_f64(),
        derivation: None,
    };
    result.power = super::power::power(&result).map(|mut p| {
        p.kind = claim.power_kind();
        p
    });
    Ok(result)
}

fn failed_point(claim: &dyn Claim, sw: &Swimmer, pt: &Point, reason: PointReason) -> PointResult {
    PointResult {
        a: pt.a,
        psi: pt.psi,
        eps: pt.eps,
        param: claim.param_value(sw, pt),
        predicted: vec![],
        measured: vec![],
        measured_decimal: vec![],
        difference: vec![],
        stride: 0,
        terms: vec![],
        abs_error: f64::NAN,
        rel_error: f64::NAN,
        integration_error: f64::NAN,
        accuracy: String::new(),
        resolved: false,
        verdict: Verdict::Inconclusive,
        reason,
        labels: None,
        note: None,
        physical: None,
    }
}

/// The convergence study (or sweep) of `claim` on `sw`. An asymptotic or
/// exponent study that cannot decide (too few resolved points, a fit too
/// noisy, a block undecided) extends itself ([`extend_study`]).
pub fn study(claim: &dyn Claim, sw: &Swimmer, quick: bool) -> Result<ClaimResult, ClaimError> {
    let points = claim.study_points(sw, quick);
    let r = run_points(claim, sw, &points)?;
    extend_study(claim, sw, points, r)
}

/// Extends a finished study towards the limit ([`extension`]) when it cannot
/// decide, or when it is confirmed by some blocks while others cannot
/// decide, up to [`STUDY_EXTENSION_ROUNDS`] times; a refuted study, or one
/// confirmed in every block, is final.
pub fn extend_study(claim: &dyn Claim, sw: &Swimmer, mut points: Vec<Point>, mut r: ClaimResult) -> Result<ClaimResult, ClaimError> {
    let first = points.len();
    let mut seconds = r.seconds;
    for _ in 0..STUDY_EXTENSION_ROUNDS {
        if r.verdict == Verdict::Refuted || r.verdict == Verdict::NotApplicable {
            break;
        }
        let extra: Vec<Point> = extension(claim, sw, &r.points, false).into_iter().filter(|q| !points.contains(q)).collect();
        if extra.is_empty() {
            break;
        }
        points.extend(extra);
        r = run_points(claim, sw, &points)?;
        seconds += r.seconds;
    }
    let extended = points.len() - first;
    // a confirmed study whose grid cannot see a 1 % error in some term of
    // its prediction extends towards the limit in every block until it can
    // (the term then says whether it is seen)
    for _ in 0..STUDY_EXTENSION_ROUNDS {
        if r.verdict != Verdict::Confirmed || !r.power.as_ref().is_some_and(|p| p.terms.iter().any(|t| !t.vanishes && !t.one_percent_detected)) {
            break;
        }
        let extra: Vec<Point> = extension(claim, sw, &r.points, true).into_iter().filter(|q| !points.contains(q)).collect();
        if extra.is_empty() {
            break;
        }
        points.extend(extra);
        r = run_points(claim, sw, &points)?;
        seconds += r.seconds;
    }
    let for_terms = points.len() - first - extended;
    if extended > 0 {
        r.reason = format!("{} (the study was extended by {extended} points towards the limit)", r.reason);
    }
    if for_terms > 0 {
        r.reason = format!("{} (extended by {for_terms} points towards the limit to see a 1 % error in every term)", r.reason);
    }
    r.seconds = seconds;
    Ok(r)
}

/// Up to [`STUDY_EXTENSION`] points beyond the smallest parameter value of
/// each block of an asymptotic or exponent study that does not decide on
/// its own (`every_block`: of every block), on the geometric sequence of the
/// block's two smallest values, that are in the claim's regime.
fn extension(claim: &dyn Claim, sw: &Swimmer, done: &[PointResult], every_block: bool) -> Vec<Point> {
    let kind = claim.info().kind;
    let (param, order) = match kind {
        ClaimKind::Asymptotic { param, order, .. } | ClaimKind::Exponent { param, exponent: order } => (param, order),
        _ => return vec![],
    };
    let mut blocks: Vec<((u64, u64, u64), Vec<&PointResult>)> = Vec::new();
    for p in done.iter().filter(|p| p.verdict != Verdict::NotApplicable && p.param.is_finite() && p.param > 0.0) {
        let k = block_key(param, p);
        match blocks.iter_mut().find(|(key, _)| *key == k) {
            Some((_, v)) => v.push(p),
            None => blocks.push((k, vec![p])),
        }
    }
    let mut out = Vec::new();
    for (_, mut v) in blocks {
        // a block that decides on its own needs no more points
        let owned: Vec<PointResult> = v.iter().map(|p| (*p).clone()).collect();
        if !every_block && matches!(judge_block(&kind, order, &owned).0, Verdict::Confirmed | Verdict::Refuted) {
            continue;
        }
        v.sort_by(|a, b| a.param.total_cmp(&b.param));
        v.dedup_by(|a, b| a.param.total_cmp(&b.param).is_eq());
        let [smallest, next, ..] = v[..] else {
            continue;
        };
        let ratio = smallest.param / next.param;
        if !(ratio > 0.0 && ratio < 1.0) {
            continue;
        }
        let base = Point { a: smallest.a, psi: smallest.psi, eps: smallest.eps };
        out.extend(
            (1..=STUDY_EXTENSION)
                .map(|k| set_param(param, sw, &base, smallest.param * ratio.powi(k as i32)))
                .filter(|q| claim.applies(sw, q).is_ok()),
        );
    }
    out
}

/// The local study of `check`: the point and its asymptotic parameter
/// doubled up to 16 times (or halved, when doubling leaves the regime), five
/// points, so that the end of the study nearest the limit has its own fit.
const LOCAL_FACTORS: [f64; 5] = [1.0, 2.0, 4.0, 8.0, 16.0];

/// Moves the asymptotic parameter of `pt` to `value`.
pub fn set_param(param: AsymptoticParam, sw: &Swimmer, pt: &Point, value: f64) -> Point {
    let mut p = *pt;
    match param {
        AsymptoticParam::A => p.a = value,
        AsymptoticParam::InvA => p.a = 1.0 / value,
        // a sweep in ε (the point's eps) moves ε; a block moves ψ
        AsymptoticParam::SinPsi if pt.eps.is_some() => p.eps = Some(value),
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
    check_from(claim, sw, pt, None)
}

/// [`check`] with the measurements started no lower than `start` (`magswim
/// check --precision`), and allowed one rung above it, so that the
/// integration error is still estimated by a recomputation.
pub fn check_from(claim: &dyn Claim, sw: &Swimmer, pt: &Point, start: Option<Rung>) -> Result<ClaimResult, ClaimError> {
    let rungs = start.map_or(claim.rungs(), |r| claim.rungs().starting_at(r));
    let info = claim.info();
    let points = match info.kind {
        ClaimKind::Asymptotic { param, .. } | ClaimKind::Exponent { param, .. } => {
            let custom = claim.local_points(sw, pt);
            if custom.len() >= MIN_STUDY_POINTS {
                custom
            } else {
                let v = claim.param_value(sw, pt);
                let up: Vec<Point> = LOCAL_FACTORS.iter().map(|f| set_param(param, sw, pt, v * f)).collect();
                if up.iter().all(|q| claim.applies(sw, q).is_ok()) {
                    up
                } else {
                    LOCAL_FACTORS.iter().map(|f| set_param(param, sw, pt, v / f)).collect()
                }
            }
        }
        _ => vec![*pt],
    };
    run_points_on(claim, sw, &points, rungs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::claims::{ClaimInfo, Measure, Comparison};
    use crate::sim::{Sim, SimReal};

    /// A synthetic claim: prediction 1 + a, measurement e^a − a²/2·(1 − k)…:
    /// the error is (a²/2)·k + O(a³), order 2.
    struct Synthetic {
        info: ClaimInfo,
        /// 0: error ~ a² (order 2); 1: a wrong formula (error ~ a); 2: noisy
        mode: u8,
    }
    impl Measure for Synthetic {
        fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
            let a = sim.num(pt.a);
            let one = a.like(1.0);
            let exact = a.exp();
            let pred = match self.mode {
                0 => one + &a,                 // exp(a) − (1 + a) ~ a²/2
                1 => one + &(a.clone() * &a.like(0.5)), // ~ 0.5 a: order 1
                // the right formula with a planted relative error of 10⁻³:
                // the error stops at 10⁻³ below a ≈ 0.045
                3 => (one + &a) * &a.like(1.0 + 1e-3),
                // a true order-2 law whose error changes sign at a = 0.05:
                // exp a − pred = a² − 20a³ + O(a³)
                4 => one + &a + &(a.clone() * &a * &a.like(-0.5)) + &(a.clone() * &a * &a * &a.like(20.0 - 1.0 / 6.0)),
                // a formula whose radicand turns negative below a = 0.01:
                // right (to O(a²)) above it, not a real number below
                5 => one + &a + &((a.clone() - &a.like(0.01)).sqrt() * &a.like(1e-9)),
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
            Ok(Comparison::scalar(pred, meas))
        }
    }
    impl Claim for Synthetic {
        fn info(&self) -> &ClaimInfo {
            &self.info
        }
        fn applies(&self, _sw: &Swimmer, _pt: &Point) -> Result<(), crate::claims::OutOfRegime> {
            Ok(())
        }
        fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
            pt.a
        }
        fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
            let start = if self.mode == 4 { 0.2 } else { 0.1 };
            (0..7).map(|k| Point::new(start / 2f64.powi(k), 1.0)).collect()
        }
        fn rungs(&self) -> Rungs {
            Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64)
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

    /// Measurements made outside the ladder are judged by the study rule:
    /// a relative error C·a is confirmed at order 1, a constant one (a
    /// wrong factor 1.002) refuted, and an error below the integration
    /// error leaves the points unresolved.
    #[test]
    fn external_measurements_are_judged_by_the_study_rule() {
        let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative };
        let series = |factor: &dyn Fn(f64) -> f64, ie: f64| -> Vec<ExternalMeasurement> {
            (0..10)
                .map(|k| {
                    let a = 0.02 / 2f64.powi(k);
                    ExternalMeasurement { a, psi: 0.2, param: a, predicted: vec![10.0 * factor(a)], measured: vec![10.0], integration_error: ie, source: "test" }
                })
                .collect()
        };
        assert_eq!(judge_measurements(&kind, &series(&|a| 1.0 + 3.0 * a, 1e-12)).0, Verdict::Confirmed);
        assert_eq!(judge_measurements(&kind, &series(&|a| 1.002 + 3.0 * a, 1e-12)).0, Verdict::Refuted);
        assert_eq!(judge_measurements(&kind, &series(&|a| 1.0 + 3.0 * a, 1e-3)).0, Verdict::Inconclusive);
    }

    /// An error still approaching its O(ε) law (local orders 0.07, 0.14,
    /// 0.48, 0.88 towards the limit: the corrected τ̃ on a fat helix with
    /// ι = 0.0012, whose O(ε) remainder has a constant near 130) is not
    /// refuted by the whole-study order, 0.37: the study does not decide. The
    /// errors of a wrong term, flattening towards a constant (local orders
    /// 0.25, 0.35, 0.25, 0.06), are refuted.
    #[test]
    fn an_error_still_converging_is_not_refuted_but_one_that_flattens_is() {
        let kind = ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative };
        let series = |errors: &[f64]| -> Vec<ExternalMeasurement> {
            errors
                .iter()
                .enumerate()
                .map(|(k, e)| {
                    let eps = 0.1 / 10f64.powf(0.5 * k as f64);
                    ExternalMeasurement { a: 100.0, psi: eps.asin(), param: eps, predicted: vec![10.0 * (1.0 + e)], measured: vec![10.0], integration_error: 1e-12, source: "test" }
                })
                .collect()
        };
        let converging = judge_measurements(&kind, &series(&[0.794, 0.7305, 0.6246, 0.3603, 0.1312]));
        assert_eq!(converging.0, Verdict::Inconclusive, "{}", converging.1);
        let flattening = judge_measurements(&kind, &series(&[0.4, 0.3, 0.2, 0.15, 0.14]));
        assert_eq!(flattening.0, Verdict::Refuted, "{}", flattening.1);
    }

    /// A claim of a given kind whose study is given: the error of
    /// prediction 1 + x against e^x (order 2, absolute), x the asymptotic
    /// parameter read off the point as the engine moves it ([`set_param`]);
    /// for an exponent claim, the quantity x(1 + x) (exponent 1).
    struct Extending {
        info: ClaimInfo,
        points: Vec<Point>,
    }
    impl Extending {
        fn x(&self, pt: &Point) -> f64 {
            match self.info.kind {
                ClaimKind::Asymptotic { param, .. } | ClaimKind::Exponent { param, .. } => match param {
                    AsymptoticParam::A => pt.a,
                    AsymptoticParam::InvA => 1.0 / pt.a,
                    AsymptoticParam::SinPsi => pt.eps.unwrap_or_else(|| pt.psi.sin()),
                    AsymptoticParam::Eps => pt.eps.unwrap_or(f64::NAN),
                    AsymptoticParam::DeltaPsi => std::f64::consts::FRAC_PI_2 - pt.psi,
                },
                _ => f64::NAN,
            }
        }
    }
    impl Measure for Extending {
        fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
            let x = sim.num(self.x(pt));
            let one = x.like(1.0);
            if matches!(self.info.kind, ClaimKind::Exponent { .. }) {
                return Ok(Comparison::scalar(x.clone(), x.clone() * &(one + &x)));
            }
            Ok(Comparison::scalar(one + &x, x.exp()))
        }
    }
    impl Claim for Extending {
        fn info(&self) -> &ClaimInfo {
            &self.info
        }
        fn applies(&self, _sw: &Swimmer, _pt: &Point) -> Result<(), crate::claims::OutOfRegime> {
            Ok(())
        }
        fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
            self.x(pt)
        }
        fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
            self.points.clone()
        }
        fn rungs(&self) -> Rungs {
            Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64)
        }
    }
    fn extending(kind: ClaimKind, points: Vec<Point>) -> Extending {
        Extending {
            info: ClaimInfo { id: "test/extending", label: "none", section: "none", statement: "e^x = 1 + x + O(x²)", kind, corrects: None },
            points,
        }
    }

    /// Each kind of study that cannot decide (three parameter values, one
    /// fewer than a study needs) extends towards its limit and decides: a
    /// study in a, in 1/a, a sweep in ε (the point's ε moves, not ψ), a block
    /// in sin ψ on either side of π/2, and an exponent study.
    #[test]
    fn an_undecided_study_of_each_kind_extends_and_decides() {
        let sw = Swimmer::paper_helix();
        let asym = |param| ClaimKind::Asymptotic { param, order: 2.0, norm: ErrorNorm::Absolute };
        let xs = [0.1, 0.05, 0.025];
        let cases: Vec<(&str, ClaimKind, Vec<Point>)> = vec![
            ("a", asym(AsymptoticParam::A), xs.iter().map(|&x| Point::new(x, 1.0)).collect()),
            ("1/a", asym(AsymptoticParam::InvA), xs.iter().map(|&x| Point::new(1.0 / x, 1.0)).collect()),
            ("ε sweep", asym(AsymptoticParam::SinPsi), xs.iter().map(|&x| Point::with_eps(1.0, 0.01f64.asin(), x)).collect()),
            ("sin ψ < π/2", asym(AsymptoticParam::SinPsi), xs.iter().map(|&x| Point::new(1.0, x.asin())).collect()),
            ("sin ψ > π/2", asym(AsymptoticParam::SinPsi), xs.iter().map(|&x| Point::new(1.0, std::f64::consts::PI - x.asin())).collect()),
            ("exponent", ClaimKind::Exponent { param: AsymptoticParam::A, exponent: 1.0 }, xs.iter().map(|&x| Point::new(x, 1.0)).collect()),
        ];
        for (name, kind, points) in cases {
            let c = extending(kind, points.clone());
            let before = run_points(&c, &sw, &points).unwrap();
            assert_eq!(before.verdict, Verdict::Inconclusive, "{name}: {}", before.reason);
            let r = study(&c, &sw, true).unwrap();
            assert_eq!(r.verdict, Verdict::Confirmed, "{name}: {}", r.reason);
            assert!(r.reason.contains("extended"), "{name}: {}", r.reason);
            let mut x: Vec<f64> = r.points.iter().map(|p| p.param).collect();
            x.sort_by(f64::total_cmp);
            assert!(x.len() > 3 && x[0] < 0.02 && (x[0] - 0.025 * 0.5f64.powi(x.len() as i32 - 3)).abs() < 1e-12, "{name}: {x:?}");
        }
    }

    /// A block that cannot decide extends although another block confirms
    /// the claim.
    #[test]
    fn an_undecided_block_extends_beside_a_confirming_one() {
        let sw = Swimmer::paper_helix();
        let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 2.0, norm: ErrorNorm::Absolute };
        let mut points: Vec<Point> = (0..6).map(|k| Point::new(0.1 / 2f64.powi(k), 0.5)).collect();
        points.extend((0..3).map(|k| Point::new(0.1 / 2f64.powi(k), 2.5)));
        let c = extending(kind, points);
        let r = study(&c, &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
        let second = r.points.iter().filter(|p| p.psi == 2.5).count();
        assert!(second >= MIN_STUDY_POINTS, "{second} points at ψ = 2.5: {}", r.reason);
        assert_eq!(r.points.iter().filter(|p| p.psi == 0.5).count(), 6);
    }

    /// Exponents are judged by their measured precision: a quantity
    /// x^(−1/2)(1 + 0.3x) is confirmed at −1/2 and an exponent off by 0.1
    /// either way (the planted exponent) is refuted; the power of the study
    /// detects a shift of 0.01.
    #[test]
    fn an_exponent_off_by_a_tenth_is_refuted() {
        let series = |exponent: f64| -> (Verdict, String, Option<PowerFit>) {
            let kind = ClaimKind::Exponent { param: AsymptoticParam::DeltaPsi, exponent };
            let m: Vec<ExternalMeasurement> = (0..6)
                .map(|k| {
                    let x = 0.2 / 2f64.powi(k);
                    let y = x.powf(-0.5) * (1.0 + 0.3 * x);
                    ExternalMeasurement { a: 1e-3, psi: 0.4, param: x, predicted: vec![x.powf(-0.5)], measured: vec![y], integration_error: 1e-12, source: "test" }
                })
                .collect();
            judge_measurements(&kind, &m)
        };
        let (v, why, _) = series(-0.5);
        assert_eq!(v, Verdict::Confirmed, "{why}");
        for planted in [-0.4, -0.6] {
            let (v, why, _) = series(planted);
            assert_eq!(v, Verdict::Refuted, "{planted}: {why}");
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
    fn a_planted_relative_error_of_a_thousandth_is_refuted() {
        let sw = Swimmer::paper_helix();
        let r = study(&synthetic(3), &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
        assert!(r.reason.contains("nearest the limit"), "{}", r.reason);
    }

    /// A prediction that is not a real number at some points of the regime
    /// (a negative radicand) refutes the claim, although the points where it
    /// is defined follow the claimed law; the points are not climbed.
    #[test]
    fn an_undefined_prediction_is_refuted() {
        let sw = Swimmer::paper_helix();
        let r = study(&synthetic(5), &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
        assert!(r.reason.contains("not a real number"), "{}", r.reason);
        let undefined: Vec<&PointResult> = r.points.iter().filter(|p| p.a < 0.01).collect();
        assert!(!undefined.is_empty());
        assert!(undefined.iter().all(|p| p.verdict == Verdict::Refuted && p.accuracy == Rung::Dop853Coarse.accuracy().label_at(p.a)), "{:?}", undefined[0]);
        assert_eq!(r.power.as_ref().map(|p| p.unperturbed), Some(Verdict::Refuted));
    }

    #[test]
    fn a_true_law_whose_error_changes_sign_is_not_refuted() {
        let sw = Swimmer::paper_helix();
        let r = study(&synthetic(4), &sw, true).unwrap();
        assert_ne!(r.verdict, Verdict::Refuted, "{}", r.reason);
        assert!(r.reason.contains("changes sign"), "{}", r.reason);
    }

    #[test]
    fn power_of_a_clean_study_detects_small_changes_and_sign_flips() {
        let sw = Swimmer::paper_helix();
        let r = study(&synthetic(0), &sw, true).unwrap();
        let p = r.power.clone().expect("an asymptotic claim has a power");
        assert_eq!(p.unperturbed, r.verdict);
        // the smallest error of the study is a²/2 ≈ 5·10⁻⁶ at a = 1.6·10⁻³
        assert!(p.smallest_relative_detected.is_some_and(|d| d <= 1e-3), "{p:?}");
        assert_eq!((p.sign_flips_detected, p.sign_flips), (1, 1), "{p:?}");
    }

    #[test]
    fn check_judges_from_five_points() {
        let sw = Swimmer::paper_helix();
        let r = check(&synthetic(0), &sw, &Point::new(1e-3, 1.0)).unwrap();
        assert_eq!(r.points.len(), 5);
        assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    }

    #[test]
    fn too_coarse_an_integrator_is_inconclusive() {
        let sw = Swimmer::paper_helix();
        let r = check(&synthetic(2), &sw, &Point::new(1e-3, 1.0)).unwrap();
        assert_eq!(r.verdict, Verdict::Inconclusive, "{}", r.reason);
        assert!(r.points.iter().all(|p| !p.resolved));
    }
}
