//! Branches of the swimmer's cycles: start, continue, and the rows that
//! the CLI, the checks and the figures read.

use std::time::Instant;

use super::continuation::{Branch, BranchPoint, ContinuationOptions, SpecialKind, SpecialPoint, Termination, continue_branch_observed};
use super::error::OrbitError;
use super::problem::CycleProblem;
use super::shooting::{Cycle, cycle_from_trajectory};
use super::swimmer_cycles::{SwimmerCycles, SwimmerParam};
use super::start::{from_direct_integration, from_low_a_formula};
use crate::linalg::Mat3;
use crate::swimmer::Swimmer;

/// Where the first cycle comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StartFrom {
    /// The period finder, from Q(0) = I past the transient.
    Direct,
    /// Section 3's formula (B = β₀, λ = ζ, period (periodlowa)).
    LowAFormula,
}

/// What to continue.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchSpec {
    /// Mason number at the start.
    pub a: f64,
    /// Cone angle at the start.
    pub psi: f64,
    /// The parameter continued.
    pub param: SwimmerParam,
    /// Its end value (ψ, or a — not ln a).
    pub end: f64,
    /// The first cycle.
    pub start: StartFrom,
    /// DOP853 tolerance.
    pub tol: f64,
    /// Continuation options (their `p_end` is set from `end`).
    pub options: ContinuationOptions,
}

impl BranchSpec {
    /// A ψ-branch at Mason number `a` from `psi_from` to `psi_to`.
    pub fn psi(a: f64, psi_from: f64, psi_to: f64) -> Self {
        BranchSpec {
            a,
            psi: psi_from,
            param: SwimmerParam::Psi,
            end: psi_to,
            start: StartFrom::Direct,
            tol: 1e-12,
            options: ContinuationOptions::to(psi_to),
        }
    }
    /// An a-branch at cone angle `psi` from `a_from` to `a_to`.
    pub fn a(psi: f64, a_from: f64, a_to: f64) -> Self {
        let mut o = ContinuationOptions::to(a_to.ln());
        o.h_max = 0.1;
        BranchSpec { a: a_from, psi, param: SwimmerParam::LnA, end: a_to, start: StartFrom::Direct, tol: 1e-12, options: o }
    }
    /// With the first cycle from `s`.
    pub fn starting(mut self, s: StartFrom) -> Self {
        self.start = s;
        self
    }
}

/// A continued branch of the swimmer with its problem.
#[derive(Clone, Debug)]
pub struct SwimmerBranch {
    /// The problem at the start.
    pub problem: SwimmerCycles,
    /// The branch.
    pub branch: Branch<Mat3<f64>>,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// One branch point as the CLI prints it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Row {
    /// ψ.
    pub psi: f64,
    /// a.
    pub a: f64,
    /// SO(3) period.
    pub period: f64,
    /// Multipliers \[re, im\], the trivial one first.
    pub multipliers: Vec<[f64; 2]>,
    /// ln |μ| of each (kept where |μ| underflows).
    pub ln_moduli: Vec<f64>,
    /// All non-trivial multipliers inside the unit circle.
    pub stable: bool,
    /// The non-trivial multipliers are resolved individually.
    pub resolved: bool,
    /// Closure residual (rad).
    pub closure: f64,
    /// |μ₁ − 1|.
    pub trivial_deviation: f64,
    /// Lift sign in the unit quaternions: −1 for a cycle symmetric in the double cover.
    pub lift: i8,
    /// Shooting segments.
    pub segments: usize,
    /// Labels of the special points located just before this point.
    pub labels: Vec<String>,
}

/// A special point as the CLI prints it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SpecialRow {
    /// Kind.
    pub kind: SpecialKind,
    /// MatCont label.
    pub label: String,
    /// ψ.
    pub psi: f64,
    /// a.
    pub a: f64,
    /// Period.
    pub period: f64,
    /// Multipliers there.
    pub multipliers: Vec<[f64; 2]>,
    /// Located by bisection.
    pub located: bool,
    /// Bracket of the continued parameter (ψ, or a).
    pub bracket: [f64; 2],
}

impl SwimmerBranch {
    /// (ψ, a) of a parameter value of this branch.
    pub fn psi_a(&self, p: f64) -> (f64, f64) {
        match self.problem.param {
            SwimmerParam::Psi => (p, self.problem.a),
            SwimmerParam::LnA => (self.problem.psi, p.exp()),
        }
    }
    /// The continued parameter in user units (ψ, or a).
    pub fn user_param(&self, p: f64) -> f64 {
        match self.problem.param {
            SwimmerParam::Psi => p,
            SwimmerParam::LnA => p.exp(),
        }
    }
    /// The branch points.
    pub fn rows(&self) -> Vec<Row> {
        self.branch
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let (psi, a) = self.psi_a(p.cycle.param);
                let labels = self.branch.special.iter().filter(|s| s.after_point + 1 == i).map(|s| s.kind.label().to_string()).collect();
                Row {
                    psi,
                    a,
                    period: p.cycle.period,
                    multipliers: p.floquet.as_pairs(),
                    ln_moduli: p.floquet.ln_moduli.clone(),
                    stable: p.floquet.stable,
                    resolved: p.floquet.resolved,
                    closure: p.closure,
                    trivial_deviation: p.floquet.trivial_deviation,
                    lift: p.lift,
                    segments: p.cycle.points.len(),
                    labels,
                }
            })
            .collect()
    }
    /// The special points.
    pub fn special_rows(&self) -> Vec<SpecialRow> {
        self.branch.special.iter().map(|s| self.special_row(s)).collect()
    }
    fn special_row(&self, s: &SpecialPoint) -> SpecialRow {
        let (psi, a) = self.psi_a(s.param);
        SpecialRow {
            kind: s.kind,
            label: s.kind.label().into(),
            psi,
            a,
            period: s.period,
            multipliers: s.floquet.as_pairs(),
            located: s.located,
            bracket: [self.user_param(s.bracket.0), self.user_param(s.bracket.1)],
        }
    }
    /// Why it ended, in words.
    pub fn termination_text(&self) -> String {
        match &self.branch.termination {
            Termination::ReachedEnd => "reached the end of the range".into(),
            Termination::MaxPoints => format!("stopped after {} points (raise --max-points)", self.branch.points.len()),
            Termination::LeftBounds { param } => format!("left the parameter bounds at {:.8}", self.user_param(*param)),
            Termination::PeriodLimit { period } => {
                format!("the period {period:.6e} passed the limit (approach of an infinite-period orbit)")
            }
            Termination::StepTooSmall { param, h, reason } => {
                format!("stopped at {} = {:.8}: the step fell to {h:.1e} ({reason})", self.problem.param_name(), self.user_param(*param))
            }
            Termination::MultiplierGate { param, deviation } => format!(
                "stopped at {} = {:.8}: the next point's trivial multiplier was {deviation:.2e} from 1 (accuracy gate)",
                self.problem.param_name(),
                self.user_param(*param)
            ),
        }
    }
}

/// The first cycle of `spec`, on one segment.
pub fn first_cycle(sw: &Swimmer, spec: &BranchSpec, problem: &SwimmerCycles) -> Result<Cycle<Mat3<f64>>, OrbitError> {
    let (q, t) = match spec.start {
        StartFrom::Direct => from_direct_integration(sw, spec.a, spec.psi, spec.tol.max(1e-13), None)?,
        StartFrom::LowAFormula => from_low_a_formula(sw, spec.a, spec.psi)?,
    };
    cycle_from_trajectory(problem, &q, t, 1)
}

/// Starts and continues the branch of `spec`.
pub fn continue_swimmer(sw: &Swimmer, spec: &BranchSpec) -> Result<SwimmerBranch, OrbitError> {
    continue_swimmer_observed(sw, spec, &|_| {})
}

/// [`continue_swimmer`], calling `on_point` with every point added to the
/// branch (its parameter is ψ, or ln a for an a-branch).
pub fn continue_swimmer_observed(sw: &Swimmer, spec: &BranchSpec, on_point: &dyn Fn(&BranchPoint<Mat3<f64>>)) -> Result<SwimmerBranch, OrbitError> {
    let clock = Instant::now();
    let problem = SwimmerCycles::new(sw, spec.a, spec.psi, spec.param, spec.tol)?;
    let mut opts = spec.options.clone();
    opts.p_end = match spec.param {
        SwimmerParam::Psi => spec.end,
        SwimmerParam::LnA => {
            if !(spec.end > 0.0 && spec.end.is_finite()) {
                return Err(crate::error::ParamError::Mason(spec.end).into());
            }
            spec.end.ln()
        }
    };
    if spec.param == SwimmerParam::Psi && !problem.param_valid(spec.end) {
        return Err(crate::error::ParamError::Psi(spec.end).into());
    }
    let c = first_cycle(sw, spec, &problem)?;
    let branch = continue_branch_observed(&problem, c, &opts, on_point)?;
    Ok(SwimmerBranch { problem, branch, seconds: clock.elapsed().as_secs_f64() })
}
