//! The verdict rules: a point's verdict from its numbers, a study's verdict
//! from its points (the fits, the blocks, the exponents), and the rules for
//! measurements made outside the ladder. The rules are stated in
//! [`super::engine`]'s documentation.


use super::{AsymptoticParam, ClaimKind, Compared, ErrorNorm, PointReason};
use crate::fit::{PowerFit, power_law};
use crate::real::{Mpfr, Real};
use crate::tolerances::{
    APPROACH_TAIL_STDERR, CONVERGING_ORDER_STEP, EXPONENT_NEXT_ORDER_FACTOR, EXPONENT_NEXT_ORDER_SPAN, EXPONENT_PRECISION_FLOOR, EXPONENT_RESOLUTION, EXPONENT_STDERRS, FIT_NOISE_LIMIT, IDENTITY_ULPS, INTEGRATION_MARGIN, MIN_STUDY_POINTS, ORDER_SLACK, RELATIVE_ERROR_CEILING,
    SIGN_CHANGE_ANGLE_COS, SIGN_CHANGE_MARGIN, TAIL_POINTS,
};
use super::results::{PointResult, Verdict};

pub(crate) fn diff_norm(a: &[String], b: &[String]) -> f64 {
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
pub(crate) fn target(kind: &ClaimKind, r: &Compared) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } => r.rel_error,
        ClaimKind::Asymptotic { norm: ErrorNorm::Absolute, .. } => r.abs_error,
        ClaimKind::Exponent { .. } => r.measured_norm,
        ClaimKind::Bound => r.abs_error,
        ClaimKind::Identity | ClaimKind::Classification => f64::INFINITY,
    }
}

pub(crate) fn in_norm(kind: &ClaimKind, r: &Compared, abs_err: f64) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } if r.measured_norm > 0.0 => abs_err / r.measured_norm,
        _ => abs_err,
    }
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
pub(crate) fn point_verdict(kind: &ClaimKind, p: &mut PointResult, bits: u32) {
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
pub(crate) fn fitted_values(kind: &ClaimKind, points: &[PointResult]) -> (Vec<f64>, Vec<f64>) {
    let exponent_kind = matches!(kind, ClaimKind::Exponent { .. });
    study_values(points, |p| if exponent_kind { vec_norm(&p.measured) } else { study_error(kind, p) })
}

/// (parameter, `value`) at the resolved points of a study that have a
/// prediction, where both are positive and finite: what a power law is
/// fitted to.
pub(crate) fn study_values(points: &[PointResult], value: impl Fn(&PointResult) -> f64) -> (Vec<f64>, Vec<f64>) {
    points
        .iter()
        .filter(|p| p.resolved && !p.predicted.is_empty() && p.verdict != Verdict::NotApplicable)
        .map(|p| (p.param, value(p)))
        .filter(|(x, y)| *x > 0.0 && x.is_finite() && *y > 0.0 && y.is_finite())
        .unzip()
}

/// The fit of the window nearest the limit and of the one before it
/// ([`local_orders`]), `None` when there is no window.
pub(crate) fn tail_windows(x: &[f64], y: &[f64]) -> Option<(PowerFit, Option<PowerFit>)> {
    let windows = local_orders(x, y);
    let tail = *windows.last()?;
    Some((tail, windows.len().checked_sub(2).map(|i| windows[i])))
}

/// The parameter value nearest the limit over the study's first (the
/// smallest over the largest; NaN for no positive value).
pub(crate) fn param_span(x: &[f64]) -> f64 {
    let (near, first) = (x.iter().copied().fold(f64::INFINITY, f64::min), x.iter().copied().fold(0.0, f64::max));
    if first > 0.0 { near / first } else { f64::NAN }
}

/// "over the study q ± s; at the N values nearest the limit q ± s".
pub(crate) fn fit_summary(fit: &PowerFit, tail: &PowerFit) -> String {
    let described = |f: &PowerFit| format!("{:.3} ± {:.3}", f.order, f.order_stderr);
    format!("over the study {}; at the {TAIL_POINTS} values nearest the limit {}", described(fit), described(tail))
}

/// The coordinates of a point other than its asymptotic parameter: points
/// that share them form one block of a study (one ψ of a study in a, one
/// side of ψ = π/2 of a study in sin ψ, …).
pub(crate) fn block_key(param: AsymptoticParam, p: &PointResult) -> (u64, u64, u64) {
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
pub(crate) fn judge_fit(kind: &ClaimKind, order: f64, points: &[PointResult]) -> (Verdict, String, Option<PowerFit>) {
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
pub(crate) fn judge_block(kind: &ClaimKind, order: f64, points: &[PointResult]) -> (Verdict, String, Option<PowerFit>) {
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
        if let Some((prev, tail)) = relative_error_still_falling(points) {
            return (
                Verdict::Inconclusive,
                format!(
                    "the error is still above {RELATIVE_ERROR_CEILING} of the quantity (smallest relative error {min_rel:.3e}) but falls faster towards the limit (local order of the relative error {:.3} before, {:.3} ± {:.3} nearest the limit): the study has not reached the prediction's regime",
                    prev.order, tail.order, tail.order_stderr
                ),
                power_law(&x, &y),
            );
        }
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
    let Some((tail_fit, previous)) = tail_windows(&x, &y) else {
        return (Verdict::Inconclusive, "the fit failed (parameter values coincide)".into(), Some(fit));
    };
    let what = if exponent_kind { "exponent" } else { "order" };
    let described = |f: &PowerFit| format!("{:.3} ± {:.3}", f.order, f.order_stderr);
    let summary = fit_summary(&fit, &tail_fit);
    if exponent_kind {
        // the parameter nearest the limit in units of the study's first
        let (v, why) = judge_exponent(order, &tail_fit, previous.as_ref(), param_span(&x), &summary);
        if let (ClaimKind::Exponent { param, leading_term: Some(k), .. }, false) = (kind, v == Verdict::Confirmed) {
            let lead = judge_leading_term(*param, order, *k, points);
            return match lead {
                Some((LeadingTerm::Confirmed, lwhy)) => (
                    Verdict::Confirmed,
                    format!("the quantity approaches its leading term, whose exponent is the claimed one: {lwhy} (the quantity's own exponent is still pre-asymptotic: {why})"),
                    Some(fit),
                ),
                Some((LeadingTerm::Refuted, lwhy)) => (
                    Verdict::Refuted,
                    format!("the quantity approaches its leading term, whose exponent is not the claimed one: {lwhy} (the quantity's own exponent: {why})"),
                    Some(fit),
                ),
                Some((LeadingTerm::Undecided, lwhy)) if v == Verdict::Refuted => (
                    Verdict::Inconclusive,
                    format!("{why}; the quantity may still be approaching its leading term, which the study does not decide: {lwhy}"),
                    Some(fit),
                ),
                Some((_, lwhy)) => (v, format!("{why}; {lwhy}"), Some(fit)),
                None => (v, why, Some(fit)),
            };
        }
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
    // a tail that confirms precisely while the local order approaches the
    // claimed one: the error reaching its law after a long pre-asymptotic
    // range (APPROACH_TAIL_STDERR); the tail decides
    let approached = !exponent_kind
        && off(tail_fit.order) <= ORDER_SLACK
        && tail_fit.order_stderr <= APPROACH_TAIL_STDERR
        && previous.is_some_and(|prev| off(tail_fit.order) <= off(prev.order));
    if significantly_short && distinct.len() > MIN_STUDY_POINTS && !converging && !approached {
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
    if off(tail_fit.order) <= ORDER_SLACK && (!significantly_short || approached) {
        let beat = if !exponent_kind && tail_fit.order > order + ORDER_SLACK { " (better than claimed)" } else { "" };
        let beat = if significantly_short {
            format!("{beat}; the whole study is short of the claimed order while the local order approaches it towards the limit")
        } else {
            beat.to_string()
        };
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

/// The windows before and nearest the limit of the relative error's local
/// order when that order is positive (by two standard errors) and rising
/// towards the limit: a true law whose O(p) remainder has a large constant
/// (a relative error near 1 that has started to fall, its local order
/// rising towards the claimed one), where a prediction of a wrong value
/// makes the local order fall towards 0. `None` otherwise.
pub(crate) fn relative_error_still_falling(points: &[PointResult]) -> Option<(PowerFit, PowerFit)> {
    let (x, y) = study_values(points, |p| p.rel_error);
    let (tail, prev) = tail_windows(&x, &y)?;
    let prev = prev?;
    (tail.order - 2.0 * tail.order_stderr > 0.0 && tail.order > prev.order).then_some((prev, tail))
}

/// The leading-term route of an exponent claim whose prediction is the
/// quantity's leading term with a relative error O(pᵏ) (`leading_term:
/// Some(k)`): if the quantity approaches its leading term (relative error
/// O(pᵏ), judged as an asymptotic claim of order k on the points whose
/// difference from the leading term is resolved) and the leading term's own
/// exponent is the claimed one (judged like the quantity's), then the
/// quantity has the claimed exponent in the limit; if it approaches a
/// leading term of another exponent, it has that one ([`LeadingTerm`]);
/// `None` when the block has no predictions to fit.
pub(crate) fn judge_leading_term(param: AsymptoticParam, claimed: f64, k: f64, points: &[PointResult]) -> Option<(LeadingTerm, String)> {
    let (x, y) = study_values(points, |p| vec_norm(&p.predicted));
    let (tail, previous) = tail_windows(&x, &y)?;
    let fit = power_law(&x, &y)?;
    let (ev, ewhy) = judge_exponent(claimed, &tail, previous.as_ref(), param_span(&x), &fit_summary(&fit, &tail));
    // the difference from the leading term must itself be resolved
    let approach: Vec<PointResult> = points
        .iter()
        .map(|p| {
            let mut q = p.clone();
            q.resolved = q.resolved && q.abs_error >= INTEGRATION_MARGIN * q.integration_error;
            q
        })
        .collect();
    let relative = ClaimKind::Asymptotic { param, order: k, norm: ErrorNorm::Relative };
    let (av, awhy, _) = judge_block(&relative, k, &approach);
    let verdict = match (av, ev) {
        (Verdict::Confirmed, Verdict::Confirmed) => LeadingTerm::Confirmed,
        (Verdict::Confirmed, Verdict::Refuted) => LeadingTerm::Refuted,
        (Verdict::Refuted, _) => LeadingTerm::Silent,
        // undecided approach to a leading term of another exponent: nothing
        // could rescue the claimed exponent
        (_, Verdict::Refuted) => LeadingTerm::Silent,
        _ => LeadingTerm::Undecided,
    };
    Some((verdict, format!("relative distance to the leading term O(p^{k}): {awhy}; leading term's exponent: {ewhy}")))
}

/// What the leading-term route of an exponent claim decides
/// ([`judge_leading_term`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LeadingTerm {
    /// The quantity approaches its leading term, whose exponent is the
    /// claimed one: the claim is confirmed.
    Confirmed,
    /// The quantity approaches its leading term, whose exponent is not the
    /// claimed one: the claim is refuted.
    Refuted,
    /// The quantity does not approach the leading term, or the study does
    /// not decide whether it approaches a leading term whose exponent is not
    /// the claimed one: the route decides nothing, and the quantity's own
    /// exponent decides.
    Silent,
    /// The study does not decide whether the quantity approaches its
    /// leading term, whose exponent is (or may be) the claimed one: a
    /// refutation by the quantity's own exponent waits for more points (the
    /// study extends).
    Undecided,
}

/// The precision of an exponent measured by a study: [`EXPONENT_STDERRS`]
/// standard errors of the tail fit plus [`EXPONENT_NEXT_ORDER_FACTOR`] times
/// the change of the local exponent from the preceding window to the tail
/// (the estimate of the next-order correction still in the tail), at least
/// [`EXPONENT_NEXT_ORDER_SPAN`] times `span`, the parameter nearest the
/// limit over the study's first (the next order's bound), and at least
/// [`EXPONENT_PRECISION_FLOOR`]; infinite when the study has a single
/// window.
pub(crate) fn exponent_tolerance(claimed: f64, tail: &PowerFit, previous: Option<&PowerFit>, span: f64) -> f64 {
    match previous {
        Some(prev) => (EXPONENT_STDERRS * tail.order_stderr + EXPONENT_NEXT_ORDER_FACTOR * next_order_change(claimed, tail, prev))
            .max(next_order_bound(span))
            .max(EXPONENT_PRECISION_FLOOR),
        None => f64::INFINITY,
    }
}

/// [`EXPONENT_NEXT_ORDER_SPAN`]·span (0 for a span that is not in (0, 1]).
fn next_order_bound(span: f64) -> f64 {
    if span > 0.0 && span <= 1.0 { EXPONENT_NEXT_ORDER_SPAN * span } else { 0.0 }
}

/// The change of the local exponent from the window before to the tail (the
/// next-order correction a true law still carries there).
pub(crate) fn next_order_change(claimed: f64, tail: &PowerFit, prev: &PowerFit) -> f64 {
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
pub(crate) fn judge_exponent(claimed: f64, tail: &PowerFit, previous: Option<&PowerFit>, span: f64, summary: &str) -> (Verdict, String) {
    let tol = exponent_tolerance(claimed, tail, previous, span);
    let off = (tail.order - claimed).abs();
    let precision = match previous {
        Some(prev) => format!(
            "±{tol:.3} = max({EXPONENT_STDERRS}·{:.4} (standard error) + {EXPONENT_NEXT_ORDER_FACTOR}·{:.4} (change from the preceding window, {:.4}), {EXPONENT_NEXT_ORDER_SPAN}·{span:.4} (next order, the last parameter over the first), {EXPONENT_PRECISION_FLOOR})",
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
pub(crate) fn beyond_sign_change(points: &[PointResult]) -> (Vec<PointResult>, Option<f64>) {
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
pub(crate) fn local_orders(x: &[f64], y: &[f64]) -> Vec<PowerFit> {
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

pub(crate) fn vec_norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

pub(crate) fn study_error(kind: &ClaimKind, p: &PointResult) -> f64 {
    match kind {
        ClaimKind::Asymptotic { norm: ErrorNorm::Relative, .. } => p.rel_error,
        _ => p.abs_error,
    }
}


