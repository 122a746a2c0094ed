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
//! The perturbed error at a point is ‖(pred − meas) + Δpred‖, from the
//! difference computed at the working precision; the integration error
//! estimate and the rung stay those of the measurement. Claims whose
//! prediction is 0 everywhere have no relative change to make (their
//! quantity itself vanishes); bounds, exponents and classifications have no
//! prediction to perturb in this sense and get no power.

use super::ClaimKind;
use super::engine::{ClaimResult, PointResult, Verdict, combine};
use crate::tolerances::INTEGRATION_MARGIN;

/// A sign flip is tried when it changes the prediction by at least this
/// fraction of its norm at some point of the study (5 %: five times the
/// relative change every study must refute).
pub const SIGNIFICANT_FLIP: f64 = 5e-2;

/// The relative changes tried, largest first.
pub const RELATIVE_CHANGES: [f64; 8] = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8];

/// What a study's measurements refute.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Power {
    /// The smallest relative change of the prediction (both signs) the study
    /// refutes, from [`RELATIVE_CHANGES`]; `None` when it refutes none, or
    /// when the prediction is 0 everywhere.
    pub smallest_relative_detected: Option<f64>,
    /// Sign flips of a prediction component that the study refutes.
    pub sign_flips_detected: usize,
    /// Sign flips tried (components not 0 everywhere).
    pub sign_flips: usize,
    /// The verdict of the unperturbed re-judgement (must equal the study's).
    pub unperturbed: Verdict,
}

impl Power {
    /// Short text for the report's "detects" column: `1e-3 ±4/4`.
    pub fn short(&self) -> String {
        let rel = self.smallest_relative_detected.map(|d| format!("{d:.0e}")).unwrap_or_else(|| "—".into());
        format!("{rel} ±{}/{}", self.sign_flips_detected, self.sign_flips)
    }
}

/// Re-judges `r`'s points with every prediction replaced by `f(point, k,
/// pred_k)` for component k.
fn rejudge(r: &ClaimResult, f: &dyn Fn(usize, f64) -> f64) -> Verdict {
    let mut points: Vec<PointResult> = r.points.iter().map(|p| perturbed(&r.kind, p, f)).collect();
    combine(&r.kind, &mut points).0
}

fn perturbed(kind: &ClaimKind, p: &PointResult, f: &dyn Fn(usize, f64) -> f64) -> PointResult {
    let mut q = p.clone();
    if p.predicted.is_empty() || p.difference.len() != p.predicted.len() {
        return q;
    }
    let mut d2 = 0.0;
    for (k, (pred, diff)) in p.predicted.iter().zip(&p.difference).enumerate() {
        let new_pred = f(k, *pred);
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

/// The power of a finished study, for asymptotic and identity claims.
pub fn power(r: &ClaimResult) -> Option<Power> {
    if !matches!(r.kind, ClaimKind::Asymptotic { .. } | ClaimKind::Identity) {
        return None;
    }
    if r.points.iter().all(|p| p.predicted.is_empty()) {
        return None;
    }
    let unperturbed = rejudge(r, &|_, v| v);
    let nonzero = r.points.iter().any(|p| p.predicted.iter().any(|v| *v != 0.0));
    let smallest_relative_detected = if nonzero {
        RELATIVE_CHANGES
            .iter()
            .copied()
            .take_while(|d| {
                rejudge(r, &|_, v| v * (1.0 + d)) == Verdict::Refuted && rejudge(r, &|_, v| v * (1.0 - d)) == Verdict::Refuted
            })
            .last()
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
        if rejudge(r, &|j, v| if in_class(j, k) { -v } else { v }) == Verdict::Refuted {
            detected += 1;
        }
    }
    Some(Power { smallest_relative_detected, sign_flips_detected: detected, sign_flips: tried, unperturbed })
}
