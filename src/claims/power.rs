//! The power of a study: which wrong predictions its measurements refute.
//!
//! A verification is judged by what it says about a wrong formula. After a
//! study, [`power`] re-judges the same measurements — nothing is integrated
//! again — against perturbed predictions, with the same rule
//! ([`super::engine`]):
//!
//! * **relative changes** pred·(1 ± δ) for δ = 10⁻¹, 10⁻², …, 10⁻⁸; a
//!   change counts as detected when both signs are refuted. The smallest δ
//!   detected is `smallest_relative_detected`: a printed constant off by less
//!   than that could pass this study unnoticed.
//! * **sign flips**: each component of the prediction negated at every point
//!   of the study — in every sample, when the prediction is a vector of
//!   samples of one quantity (along a period, over blocks; the claim gives
//!   the number of components of a sample), as a formula's sign error would. A component whose flip changes the prediction
//!   by less than [`SIGNIFICANT_FLIP`] of its norm at one of the
//!   [`crate::tolerances::TAIL_POINTS`] points nearest the limit (where a
//!   study decides) is skipped:
//!   0 on the paper's helix by symmetry, or one sample of hundreds near a
//!   zero of its curve, its sign is a smaller change than a formula's sign
//!   error, which flips a term at every sample.
//!   `sign_flips_detected` of `sign_flips` are refuted.
//!
//! * **terms**: a prediction made of several terms (or factors a misprint
//!   would touch: [`super::Term`]) has each of them changed by ±δ for the
//!   same δ, the prediction becoming pred ± δ·term, and flipped (pred −
//!   2·term). Per term, the smallest δ refuted (both signs) and whether its
//!   flip is refuted (`terms`). The row's `smallest_relative_detected` is
//!   the weakest term's: a small term wrong by a few per cent is not hidden
//!   behind the leading term's power. A prediction without terms is one term,
//!   `prediction`. A term 0 at every point (by a symmetry of the swimmer)
//!   cannot be seen and is reported as vanishing, not counted.
//! * **exponents**: an exponent claim is re-judged with its claimed exponent
//!   shifted by ±Δ for Δ in [`EXPONENT_SHIFTS`]; the smallest Δ refuted both
//!   ways is `smallest_exponent_shift_detected`.
//!
//! The perturbed error at a point is ‖(pred − meas) + Δpred‖, from the
//! difference computed at the working precision; the integration error
//! estimate and the rung stay those of the measurement. Claims whose
//! prediction is 0 everywhere have no relative change to make (their
//! quantity itself vanishes); bounds and classifications have no prediction
//! to perturb in this sense and get no power.
//!
//! Re-judging is the power of the study only where the measurement does not
//! use the formula under test. Where it does (the measurement subtracts or
//! starts from the printed formula), the claim says so
//! ([`super::Claim::power_kind`]) and the power is marked
//! [`PowerKind::FormulaDependent`]: a wrong formula would also move the
//! measurement, which re-judging does not see. Such a claim names what its
//! measurement uses ([`super::Claim::formula_uses`]), and its power against
//! an error there is measured by re-running the study with the use changed
//! ([`super::rerun`], `verify --rerun-power`).

use super::ClaimKind;
use super::results::{ClaimResult, PointResult, Verdict};
pub use super::results::{Power, PowerKind, RerunPower, TermPower, UseRole};
use super::verdict::combine;
use crate::tolerances::INTEGRATION_MARGIN;

/// A sign flip is tried when it changes the prediction by at least this
/// fraction of its norm at some point of the study (5 %: five times the
/// relative change every study must refute).
pub const SIGNIFICANT_FLIP: f64 = 5e-2;

/// The relative changes tried, largest first.
pub const RELATIVE_CHANGES: [f64; 8] = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8];

/// The shifts of a claimed exponent tried, largest first.
pub const EXPONENT_SHIFTS: [f64; 7] = [0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3, 3e-4];

/// A term is taken to vanish when its contribution is below this fraction
/// of the prediction at every point (rounding of a term that is 0 by a
/// symmetry of the swimmer).
pub const VANISHING_TERM: f64 = 1e-12;

/// The relative error of a term every study must see: 1 %.
pub const TERM_POWER_REQUIRED: f64 = 1e-2;


/// Re-judges `r`'s points with every prediction replaced by `f(point, k,
/// pred_k)` for component k.
fn rejudge(r: &ClaimResult, f: &dyn Fn(&PointResult, usize, f64) -> f64) -> Verdict {
    rejudge_as(&r.kind, r, f)
}

fn rejudge_as(kind: &ClaimKind, r: &ClaimResult, f: &dyn Fn(&PointResult, usize, f64) -> f64) -> Verdict {
    let mut points: Vec<PointResult> = r.points.iter().map(|p| perturbed(kind, p, f)).collect();
    combine(kind, &mut points).0
}

/// The point `p` with its predictions replaced, as the verdict rules read
/// it: without what they do not read (the decimals of the measurement, the
/// note, the terms, the quantity before normalisation), which a re-judged study would
/// otherwise copy for every point at every change tried.
fn perturbed(kind: &ClaimKind, p: &PointResult, f: &dyn Fn(&PointResult, usize, f64) -> f64) -> PointResult {
    let mut q = PointResult {
        a: p.a,
        psi: p.psi,
        eps: p.eps,
        param: p.param,
        predicted: p.predicted.clone(),
        measured: p.measured.clone(),
        measured_decimal: Vec::new(),
        difference: p.difference.clone(),
        stride: p.stride,
        terms: Vec::new(),
        abs_error: p.abs_error,
        rel_error: p.rel_error,
        integration_error: p.integration_error,
        accuracy: p.accuracy.clone(),
        resolved: p.resolved,
        verdict: p.verdict,
        reason: p.reason.clone(),
        labels: p.labels.clone(),
        note: None,
        physical: None,
    };
    if p.predicted.is_empty() || p.difference.len() != p.predicted.len() {
        return q;
    }
    let mut d2 = 0.0;
    for (k, (pred, diff)) in p.predicted.iter().zip(&p.difference).enumerate() {
        let new_pred = f(p, k, *pred);
        let d = diff + (new_pred - pred);
        d2 += d * d;
        q.predicted[k] = new_pred;
        q.difference[k] = d;
    }
    let m2: f64 = p.measured.iter().map(|m| m * m).sum();
    q.abs_error = d2.sqrt();
    q.rel_error = if m2 > 0.0 { q.abs_error / m2.sqrt() } else { q.abs_error };
    // the point was measured at the same rung; a larger error is still
    // resolved against the same integration error, a smaller one may not be
    let target = match kind {
        ClaimKind::Asymptotic { norm: super::ErrorNorm::Relative, .. } => q.rel_error,
        _ => q.abs_error,
    };
    if matches!(kind, ClaimKind::Asymptotic { .. }) && p.integration_error.is_finite() {
        q.resolved = target >= INTEGRATION_MARGIN * p.integration_error;
    }
    q.verdict = Verdict::Inconclusive;
    q.reason = super::PointReason::None;
    q
}

/// The smallest δ of [`RELATIVE_CHANGES`] for which `changed(δ)` and
/// `changed(−δ)` are both refuted, the ladder stopping at the first δ that
/// is not.
type Change<'a> = Box<dyn Fn(&PointResult, usize, f64) -> f64 + 'a>;

fn smallest_refuted<'a>(r: &ClaimResult, changed: &dyn Fn(f64) -> Change<'a>) -> Option<f64> {
    RELATIVE_CHANGES
        .iter()
        .copied()
        .take_while(|d| rejudge(r, &*changed(*d)) == Verdict::Refuted && rejudge(r, &*changed(-*d)) == Verdict::Refuted)
        .last()
}

/// The value of term `name` at component k of point p (0 when the point
/// does not have it).
fn term_at(p: &PointResult, name: &str, k: usize) -> f64 {
    p.terms.iter().find(|t| t.name == name).and_then(|t| t.values.get(k)).copied().unwrap_or(0.0)
}

/// The power of each term of the prediction ([`super::Term`]).
fn term_powers(r: &ClaimResult) -> Vec<TermPower> {
    let mut names: Vec<&'static str> = Vec::new();
    for p in &r.points {
        for t in &p.terms {
            if !names.contains(&t.name) {
                names.push(t.name);
            }
        }
    }
    names
        .into_iter()
        .map(|name| {
            let vanishes = r.points.iter().filter(|p| !p.predicted.is_empty()).all(|p| {
                let n = p.predicted.iter().map(|v| v * v).sum::<f64>().sqrt();
                let t = (0..p.predicted.len()).map(|k| term_at(p, name, k).powi(2)).sum::<f64>().sqrt();
                !(t > VANISHING_TERM * n)
            });
            if vanishes {
                return TermPower { name: name.into(), smallest_relative_detected: None, sign_flip_detected: false, one_percent_detected: false, vanishes };
            }
            let smallest = smallest_refuted(r, &|d| Box::new(move |p: &PointResult, k, v| v + d * term_at(p, name, k)));
            let flip = rejudge(r, &|p, k, v| v - 2.0 * term_at(p, name, k)) == Verdict::Refuted;
            let one_percent_detected = smallest.is_some_and(|d| d <= TERM_POWER_REQUIRED);
            TermPower { name: name.into(), smallest_relative_detected: smallest, sign_flip_detected: flip, one_percent_detected, vanishes }
        })
        .collect()
}

/// The power of an exponent claim: the smallest shift of the claimed
/// exponent refuted both ways.
fn exponent_power(r: &ClaimResult) -> Option<Power> {
    let ClaimKind::Exponent { param, exponent, leading_term } = r.kind else { return None };
    if r.points.iter().all(|p| p.predicted.is_empty()) {
        return None;
    }
    let unperturbed = rejudge(r, &|_, _, v| v);
    let shifted = |d: f64| rejudge_as(&ClaimKind::Exponent { param, exponent: exponent + d, leading_term }, r, &|_, _, v| v);
    let shift = EXPONENT_SHIFTS.iter().copied().take_while(|d| shifted(*d) == Verdict::Refuted && shifted(-*d) == Verdict::Refuted).last();
    Some(Power {
        smallest_relative_detected: None,
        whole_prediction_detected: None,
        sign_flips_detected: 0,
        sign_flips: 0,
        terms: Vec::new(),
        smallest_exponent_shift_detected: shift,
        kind: PowerKind::Rejudged,
        unperturbed,
        rerun: Vec::new(),
    })
}

/// The power of a finished study, for asymptotic, identity and exponent
/// claims.
pub fn power(r: &ClaimResult) -> Option<Power> {
    if matches!(r.kind, ClaimKind::Exponent { .. }) {
        return exponent_power(r);
    }
    if !matches!(r.kind, ClaimKind::Asymptotic { .. } | ClaimKind::Identity) {
        return None;
    }
    if r.points.iter().all(|p| p.predicted.is_empty()) {
        return None;
    }
    let unperturbed = rejudge(r, &|_, _, v| v);
    let nonzero = r.points.iter().any(|p| p.predicted.iter().any(|v| *v != 0.0));
    let whole = if nonzero { smallest_refuted(r, &|d| Box::new(move |_: &PointResult, _, v| v * (1.0 + d))) } else { None };
    let mut terms = if nonzero { term_powers(r) } else { Vec::new() };
    if nonzero && terms.is_empty() {
        // the prediction is its one term
        let flip = rejudge(r, &|_, _, v| -v) == Verdict::Refuted;
        let one_percent_detected = whole.is_some_and(|d| d <= TERM_POWER_REQUIRED);
        terms.push(TermPower { name: "prediction".into(), smallest_relative_detected: whole, sign_flip_detected: flip, one_percent_detected, vanishes: false });
    }
    let counted: Vec<&TermPower> = terms.iter().filter(|t| !t.vanishes).collect();
    let smallest_relative_detected = if counted.is_empty() {
        whole
    } else if counted.iter().all(|t| t.smallest_relative_detected.is_some()) {
        counted.iter().filter_map(|t| t.smallest_relative_detected).fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.max(d))))
    } else {
        None
    };
    let width = r.points.iter().map(|p| p.predicted.len()).max().unwrap_or(0);
    // a flip is one component of the quantity, in every sample when the
    // vectors are samples of it (stride), else one entry
    let stride = r.points.iter().map(|p| p.stride).max().unwrap_or(0);
    let classes = if stride > 0 { stride.min(width) } else { width };
    let in_class = |j: usize, k: usize| if stride > 0 { j % stride == k } else { j == k };
    // the points nearest the limit decide a study: a flip counts when it is
    // significant at each of them (for studies without a parameter, at every
    // point)
    let mut nearest: Vec<&PointResult> = r.points.iter().filter(|p| !p.predicted.is_empty()).collect();
    nearest.sort_by(|a, b| a.param.total_cmp(&b.param));
    if nearest.iter().all(|p| p.param.is_finite()) {
        nearest.truncate(crate::tolerances::TAIL_POINTS);
    }
    let mut tried = 0;
    let mut detected = 0;
    for k in 0..classes {
        let significant = !nearest.is_empty()
            && nearest.iter().all(|p| {
                let n = p.predicted.iter().map(|v| v * v).sum::<f64>().sqrt();
                let flipped =
                    p.predicted.iter().enumerate().filter(|(j, _)| in_class(*j, k)).map(|(_, v)| v * v).sum::<f64>().sqrt();
                n > 0.0 && 2.0 * flipped >= SIGNIFICANT_FLIP * n
            });
        if !significant {
            continue;
        }
        tried += 1;
        if rejudge(r, &|_, j, v| if in_class(j, k) { -v } else { v }) == Verdict::Refuted {
            detected += 1;
        }
    }
    Some(Power {
        smallest_relative_detected,
        whole_prediction_detected: whole,
        sign_flips_detected: detected,
        sign_flips: tried,
        terms,
        smallest_exponent_shift_detected: None,
        kind: PowerKind::Rejudged,
        unperturbed,
        rerun: Vec::new(),
    })
}
