//! From measurements to verdicts: the study runner. The result types are in
//! [`super::results`] and the verdict rules stated below in
//! [`super::verdict`]; both are re-exported here.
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
//!     fails) — unless the relative error's local order is positive and
//!     rising towards the limit (a true law whose remainder's constant is
//!     large against the quantity, which has started to fall), which is
//!     `inconclusive` and extends; a wrong value makes that order fall
//!     towards 0 as the study extends;
//!   - an error of a scalar quantity that changes sign inside the study is
//!     pre-asymptotic up to the change: only the points a factor
//!     [`SIGN_CHANGE_MARGIN`] beyond the last change are fitted;
//!   - `refuted` when the whole-study order (at least five values) is short
//!     of claimed − [`ORDER_SLACK`] even two standard errors up: an error
//!     that does not shrink is refuted whatever its scatter — unless it is
//!     still converging (the exception below), which is `inconclusive`, or
//!     its tail confirms with a standard error of at most
//!     [`APPROACH_TAIL_STDERR`] while the local order approaches the claimed
//!     one (a long pre-asymptotic range, which the tail decides; a wrong
//!     constant or term makes the local order fall towards the limit);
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
//!   a confirmed study that cannot see a 1 % error in some term of its
//!   prediction ([`super::power`]) extends every block the same way, and a
//!   block confirmed by its tail while the fit over the whole block is short
//!   of the claimed order by more than [`ORDER_SLACK`] (an approach to the
//!   limit one grid away from either verdict) extends until the two agree. A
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
//!   correction left in the tail), at least [`EXPONENT_NEXT_ORDER_SPAN`]
//!   times the last parameter over the first (the next order's bound) and
//!   at least [`EXPONENT_PRECISION_FLOOR`]:
//!   `refuted` when |q − claimed| > δq,
//!   `confirmed` when |q − claimed| ≤ δq ≤ [`EXPONENT_RESOLUTION`],
//!   `inconclusive` (and the study extends) when δq is coarser than that.
//!   A claim whose prediction is the quantity's leading term, with a
//!   relative error O(pᵏ) that the theory gives (`leading_term: Some(k)`,
//!   the guiding system's distance), is also decided by that term when its
//!   own exponent does not confirm: a quantity whose relative distance to
//!   the leading term is confirmed O(pᵏ) (by the asymptotic rule, on the
//!   points where that distance is resolved) has the leading term's
//!   exponent in the limit, so the claim is `confirmed` when that exponent
//!   (fitted like the quantity's) matches the claimed one and `refuted`
//!   when it does not; a quantity that does not approach its leading term
//!   is judged by its own exponent, and a refutation by its own exponent
//!   while the approach to a leading term of the claimed exponent is
//!   undecided waits for more points (the study extends).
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
//!
//! [`TAIL_POINTS`]: crate::tolerances::TAIL_POINTS
//! [`RELATIVE_ERROR_CEILING`]: crate::tolerances::RELATIVE_ERROR_CEILING
//! [`SIGN_CHANGE_MARGIN`]: crate::tolerances::SIGN_CHANGE_MARGIN
//! [`APPROACH_TAIL_STDERR`]: crate::tolerances::APPROACH_TAIL_STDERR
//! [`FIT_NOISE_LIMIT`]: crate::tolerances::FIT_NOISE_LIMIT
//! [`CONVERGING_ORDER_STEP`]: crate::tolerances::CONVERGING_ORDER_STEP
//! [`EXPONENT_STDERRS`]: crate::tolerances::EXPONENT_STDERRS
//! [`EXPONENT_NEXT_ORDER_FACTOR`]: crate::tolerances::EXPONENT_NEXT_ORDER_FACTOR
//! [`EXPONENT_NEXT_ORDER_SPAN`]: crate::tolerances::EXPONENT_NEXT_ORDER_SPAN
//! [`EXPONENT_PRECISION_FLOOR`]: crate::tolerances::EXPONENT_PRECISION_FLOOR
//! [`EXPONENT_RESOLUTION`]: crate::tolerances::EXPONENT_RESOLUTION
//! [`IDENTITY_ULPS`]: crate::tolerances::IDENTITY_ULPS

use std::time::Instant;

use super::{AsymptoticParam, Claim, ClaimKind, ErrorNorm, Point, PointReason};
use crate::error::ClaimError;
use crate::real::Real;
use crate::sim::{Rung, Rungs};
use crate::swimmer::Swimmer;
use crate::tolerances::{
    INTEGRATION_MARGIN, MIN_STUDY_POINTS, ORDER_SLACK, STIFF_A_MAX, STUDY_EXTENSION, STUDY_EXTENSION_ROUNDS,
};

pub use super::results::{Certificate, ClaimResult, PointResult, Verdict};
pub use super::verdict::{ExternalMeasurement, bound_verdict, judge_measurements};
use super::verdict::*;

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
    crate::measure::return_map::on_one_ladder(|| ladder(claim, sw, pt, rungs))
}

/// The accuracy ladder of [`evaluate_on`], run inside
/// [`crate::measure::return_map::on_one_ladder`] (a periodic orbit found at one
/// rung starts Newton's method at the next).
fn ladder(claim: &dyn Claim, sw: &Swimmer, pt: &Point, rungs: Rungs) -> Result<PointResult, ClaimError> {
    let info = claim.info();
    let param = claim.param_value(sw, pt);
    if let Err(why) = claim.applies(sw, pt) {
        let mut out = failed_point(claim, sw, pt, PointReason::OutOfRegime(why));
        out.verdict = Verdict::NotApplicable;
        return Ok(out);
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
        accuracy: cur.method.clone().unwrap_or_else(|| rung.accuracy().label_at(pt.a)),
        resolved: resolved || single,
        verdict: Verdict::Inconclusive,
        reason,
        labels: cur.labels,
        note: cur.note,
        physical: cur.physical,
    })
}


/// Runs `claim` over `points` and judges the whole.
pub fn run_points(claim: &dyn Claim, sw: &Swimmer, points: &[Point]) -> Result<ClaimResult, ClaimError> {
    run_points_on(claim, sw, points, claim.rungs())
}

/// [`run_points`] on the given rungs of the ladder.
pub fn run_points_on(claim: &dyn Claim, sw: &Swimmer, points: &[Point], rungs: Rungs) -> Result<ClaimResult, ClaimError> {
    run_points_memo(claim, sw, points, rungs, &mut Vec::new())
}

/// The points of a study already measured, with what their measurement
/// gave before the study was judged: a study that extends itself
/// ([`extend_study`]) judges its old points again with the new ones, and a
/// measurement depends only on the claim, the swimmer, the point and the
/// rungs, so it is not repeated.
type Measured = Vec<(Point, PointResult)>;

/// [`run_points_on`], taking the points already in `memo` from it and adding
/// the others.
fn run_points_memo(claim: &dyn Claim, sw: &Swimmer, points: &[Point], rungs: Rungs, memo: &mut Measured) -> Result<ClaimResult, ClaimError> {
    let start = Instant::now();
    let info = claim.info();
    let mut results = Vec::with_capacity(points.len());
    for pt in points {
        if let Some((_, r)) = memo.iter().find(|(q, _)| q == pt) {
            results.push(r.clone());
            continue;
        }
        let before = results.len();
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
        if let Some(r) = results.get(before) {
            memo.push((*pt, r.clone()));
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

/// A point without a measurement: `inconclusive` for `reason` (the caller
/// makes it `not-applicable` when the point is outside the regime).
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
    let mut memo = Measured::new();
    let r = run_points_memo(claim, sw, &points, claim.rungs(), &mut memo)?;
    extend_study_memo(claim, sw, points, r, &mut memo)
}

/// Extends a finished study towards the limit, [`STUDY_EXTENSION`] points
/// per block and round on the geometric sequence of the block's two
/// smallest values, up to [`STUDY_EXTENSION_ROUNDS`] times each: when it
/// cannot decide, or when it is confirmed by some blocks while others
/// cannot decide; when a block is confirmed by its tail while its
/// whole-study order is short of the claimed one by more than
/// [`ORDER_SLACK`]; and when a confirmed study cannot see a 1 % error in
/// some term of its prediction. A refuted study is final, and a round that
/// resolves no new point is the last of its kind.
pub fn extend_study(claim: &dyn Claim, sw: &Swimmer, points: Vec<Point>, r: ClaimResult) -> Result<ClaimResult, ClaimError> {
    extend_study_memo(claim, sw, points, r, &mut Measured::new())
}

/// [`extend_study`], each point measured once: those in `memo` are taken
/// from it.
fn extend_study_memo(claim: &dyn Claim, sw: &Swimmer, mut points: Vec<Point>, mut r: ClaimResult, memo: &mut Measured) -> Result<ClaimResult, ClaimError> {
    let mut seconds = r.seconds;
    let resolved = |r: &ClaimResult| r.points.iter().filter(|p| p.resolved && p.verdict != Verdict::NotApplicable).count();
    // rounds of `which` extension while `go` holds; the number of points added
    let mut rounds = |which: Extend, go: &dyn Fn(&ClaimResult) -> bool, points: &mut Vec<Point>, r: &mut ClaimResult| -> Result<usize, ClaimError> {
        let before = points.len();
        for _ in 0..STUDY_EXTENSION_ROUNDS {
            if !go(r) {
                break;
            }
            let extra: Vec<Point> = extension(claim, sw, &r.points, which).into_iter().filter(|q| !points.contains(q)).collect();
            if extra.is_empty() {
                break;
            }
            points.extend(extra);
            let resolved_before = resolved(r);
            *r = run_points_memo(claim, sw, points, claim.rungs(), memo)?;
            seconds += r.seconds;
            // a round whose points all stay unresolved would be followed
            // by points further towards the limit, dearer and no likelier
            // to resolve: stop
            if resolved(r) == resolved_before {
                break;
            }
        }
        Ok(points.len() - before)
    };
    let extended = rounds(Extend::Undecided, &|r| r.verdict != Verdict::Refuted && r.verdict != Verdict::NotApplicable, &mut points, &mut r)?;
    // a block confirmed by its tail while its whole-study order is short of
    // the claimed one extends towards the limit until they agree
    let for_agreement = rounds(Extend::Disagreeing, &|r| r.verdict == Verdict::Confirmed, &mut points, &mut r)?;
    // a confirmed study whose grid cannot see a 1 % error in some term of
    // its prediction extends towards the limit in every block until it can
    // (the term then says whether it is seen)
    let unseen_term = |r: &ClaimResult| r.power.as_ref().is_some_and(|p| p.terms.iter().any(|t| !t.vanishes && !t.one_percent_detected));
    let for_terms = rounds(Extend::EveryBlock, &|r| r.verdict == Verdict::Confirmed && unseen_term(r), &mut points, &mut r)?;
    if extended > 0 {
        r.reason = format!("{} (the study was extended by {extended} points towards the limit)", r.reason);
    }
    if for_agreement > 0 {
        let still = if extension(claim, sw, &r.points, Extend::Disagreeing).is_empty() { "" } else { "; a block's whole-study order is still short" };
        r.reason = format!(
            "{} (extended by {for_agreement} points towards the limit where the whole-study order was short of the claimed one by more than {ORDER_SLACK} while the tail's was not{still})",
            r.reason
        );
    }
    if for_terms > 0 {
        r.reason = format!("{} (extended by {for_terms} points towards the limit to see a 1 % error in every term)", r.reason);
    }
    r.seconds = seconds;
    Ok(r)
}

/// Which blocks of a study [`extension`] extends.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Extend {
    /// Those that do not decide on their own.
    Undecided,
    /// Every block.
    EveryBlock,
    /// Those of an asymptotic claim confirmed by their tail whose fit over
    /// the whole block is short of the claimed order by more than
    /// [`ORDER_SLACK`].
    Disagreeing,
}

/// Up to [`STUDY_EXTENSION`] points beyond the smallest parameter value of
/// each block of an asymptotic or exponent study chosen by `which`, on the
/// geometric sequence of the block's two smallest values, that are in the
/// claim's regime.
fn extension(claim: &dyn Claim, sw: &Swimmer, done: &[PointResult], which: Extend) -> Vec<Point> {
    let kind = claim.info().kind;
    let (param, order) = match kind {
        ClaimKind::Asymptotic { param, order, .. } | ClaimKind::Exponent { param, exponent: order, .. } => (param, order),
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
        let extends = match which {
            Extend::EveryBlock => true,
            Extend::Undecided => !matches!(judge_block(&kind, order, &owned).0, Verdict::Confirmed | Verdict::Refuted),
            Extend::Disagreeing => {
                matches!(kind, ClaimKind::Asymptotic { .. })
                    && matches!(judge_block(&kind, order, &owned), (Verdict::Confirmed, _, Some(fit)) if fit.order < order - ORDER_SLACK)
            }
        };
        if !extends {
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
mod tests;
