//! The power of a study whose measurement uses the formula under test.
//!
//! Re-judging ([`super::power`]) perturbs the prediction against fixed
//! measurements. Where the measurement itself integrates the claimed system
//! (`high-a/guiding-system`), subtracts a printed formula
//! (`small-psi/second-order-eq`, which subtracts the first-order right side),
//! starts Newton's method from the prediction (`low-a/equilibrium`) or weights
//! its blocks by a printed amplitude (the absolute small-ψ orbit claims), a
//! wrong formula would move the measurement too, and re-judging does not see
//! that. [`rerun_power`] runs the study again, on the quick grid, with each
//! such use ([`super::FormulaUse`]) multiplied by 1 ± [`TERM_POWER_REQUIRED`]
//! and, for a formula, with its sign flipped:
//!
//! * a [`UseRole::Formula`] changed is a wrong claim: the re-run must be
//!   `refuted`;
//! * a [`UseRole::Weight`] changed must leave the verdict as it is.
//!
//! `magswim verify --rerun-power` attaches the re-runs to the row's power
//! (JSON `power.rerun`).

use std::time::Instant;

use super::engine::{self, ClaimResult, Verdict};
use super::power::{RerunPower, TERM_POWER_REQUIRED, UseRole};
use super::Claim;
use crate::error::ClaimError;
use crate::swimmer::Swimmer;

/// The factors a use is multiplied by in its re-runs: 1 ± 1 % for every
/// use, and −1 (the sign flipped) for a formula.
pub fn rerun_factors(role: UseRole) -> &'static [f64] {
    const FORMULA: [f64; 3] = [1.0 + TERM_POWER_REQUIRED, 1.0 - TERM_POWER_REQUIRED, -1.0];
    const WEIGHT: [f64; 2] = [1.0 + TERM_POWER_REQUIRED, 1.0 - TERM_POWER_REQUIRED];
    match role {
        UseRole::Formula => &FORMULA,
        UseRole::Weight => &WEIGHT,
    }
}

/// The quick studies of `claim` on `sw` with each use of its formula
/// changed ([`rerun_factors`]). `quick_verdict` is the verdict of the
/// unchanged quick study, which a changed weight must reproduce (`None`: it
/// is run here when a weight needs it). Empty for a claim whose measurement
/// uses no formula.
pub fn rerun_power(claim: &dyn Claim, sw: &Swimmer, quick_verdict: Option<Verdict>) -> Result<Vec<RerunPower>, ClaimError> {
    let uses = claim.formula_uses();
    let unchanged = match quick_verdict {
        Some(v) => Some(v),
        None if uses.iter().any(|u| u.role == UseRole::Weight) => Some(engine::study(claim, sw, true)?.verdict),
        None => None,
    };
    let mut out = Vec::new();
    for u in uses {
        for &factor in rerun_factors(u.role) {
            let Some(planted) = claim.planted(u.name, factor) else { continue };
            let t = Instant::now();
            let r = engine::study(planted.as_ref(), sw, true)?;
            let as_required = match u.role {
                UseRole::Formula => r.verdict == Verdict::Refuted,
                UseRole::Weight => Some(r.verdict) == unchanged,
            };
            out.push(RerunPower { term: u.name.into(), role: u.role, factor, verdict: r.verdict, as_required, seconds: t.elapsed().as_secs_f64() });
        }
    }
    Ok(out)
}

/// Attaches [`rerun_power`] to the power of each result of `results` whose
/// claim (found in `claims` by id) uses its formula. `quick`: the results
/// are of quick studies, so their verdicts are the unchanged ones.
pub fn attach_rerun_power(sw: &Swimmer, claims: &[Box<dyn Claim>], results: &mut [ClaimResult], quick: bool) -> Result<(), ClaimError> {
    for r in results.iter_mut() {
        let Some(claim) = claims.iter().find(|c| c.info().id == r.claim) else { continue };
        if claim.formula_uses().is_empty() {
            continue;
        }
        let rerun = rerun_power(claim.as_ref(), sw, quick.then_some(r.verdict))?;
        if let Some(p) = r.power.as_mut() {
            p.rerun = rerun;
        }
    }
    Ok(())
}
