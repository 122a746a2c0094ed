//! The SO(3) period at a point (a, ψ) typed as decimals: what `magswim
//! period` and the Python `magswim.period` report, computed here once.
//!
//! In f64 the period is measured by DOP853 at 10⁻¹², or below
//! [`STIFF_A_MAX`] by Radau IIA at 10⁻¹² (the problem is stiff there:
//! relaxation at rate O(1), motion at rate a). At a precision above 53 bits
//! it is measured by the Taylor method in MPFR and again at 64 more bits,
//! and the digits the two share are reported ([`confirmed_period`]). The
//! transient skipped is, unless given, the relaxation of the inner layer to
//! the working precision ([`transient::inner_layer`]); the search gives up
//! after `max_time` (default [`default_max_time`]). A request the step or
//! time budget cannot reach (the transient and three periods) is refused
//! before it starts, with the budget it would need.

use std::f64::consts::{PI, TAU};

use thiserror::Error;

use crate::dynamics::Model;
use crate::error::{ClaimError, IntegrationError};
use crate::integrate::{Limits, Stats};
use crate::linalg::Mat3;
use crate::measure::transient;
use crate::multiscale::{check_sim_reach, stiff_period};
use crate::paper::low_a::period_formula;
use crate::parse::ParseError;
use crate::period::PeriodOptions;
use crate::real::{Mpfr, Real};
use crate::sim::{Accuracy, Sim, confirmed_period};
use crate::swimmer::Swimmer;
use crate::tolerances::STIFF_A_MAX;

/// What to measure.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodRequest<'a> {
    /// Mason number a, a decimal read exactly as typed.
    pub a: &'a str,
    /// Cone angle ψ, a decimal read exactly as typed.
    pub psi: &'a str,
    /// Working precision in bits: `None` (or 53) for f64, else MPFR.
    pub precision: Option<u32>,
    /// Time skipped before the measurement (default: the inner layer's
    /// relaxation to the working precision).
    pub transient: Option<f64>,
    /// Give up when no period closed by this time after the transient
    /// (default [`default_max_time`]).
    pub max_time: Option<f64>,
}

/// The measured period.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodAnswer {
    /// The period, rounded to f64.
    pub period: f64,
    /// The period as a decimal: every digit of the f64, or the confirmed
    /// digits at MPFR precision.
    pub decimal: String,
    /// Error estimate: the spread of successive periods, plus at MPFR
    /// precision the difference from the run at 64 more bits.
    pub error: f64,
    /// Confirmed significant digits (MPFR only).
    pub digits: Option<usize>,
    /// Integrator statistics of the run reported.
    pub stats: Stats,
    /// The integrator, e.g. `dop853(1e-12)`, `radau5(1e-12)`, `taylor-mpfr(128)`.
    pub method: String,
}

/// Who asks, for the wording of the hints in a refusal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Caller {
    /// The command line (`--max-steps`, `--precision`).
    Cli,
    /// The Python package (`max_steps=`, `precision=`).
    Python,
}

impl Caller {
    fn budget(self) -> &'static str {
        match self {
            Caller::Cli => "raise --max-steps / --timeout",
            Caller::Python => "raise max_steps / timeout",
        }
    }
    fn f64_choice(self) -> &'static str {
        match self {
            Caller::Cli => "use f64 (no --precision)",
            Caller::Python => "use precision=None",
        }
    }
}

/// Why a period was not measured.
#[derive(Debug, Error)]
pub enum PointPeriodError {
    /// a or ψ is not a decimal.
    #[error(transparent)]
    Parse(#[from] ParseError),
    /// Bad parameters, a swimmer problem, or an integration that failed or
    /// would exceed the budget.
    #[error(transparent)]
    Claim(#[from] ClaimError),
}

impl From<IntegrationError> for PointPeriodError {
    fn from(e: IntegrationError) -> Self {
        PointPeriodError::Claim(e.into())
    }
}

impl From<crate::error::SwimmerError> for PointPeriodError {
    fn from(e: crate::error::SwimmerError) -> Self {
        PointPeriodError::Claim(e.into())
    }
}

/// The default give-up time of a period search after the transient:
/// 200π/min(a, 1) + 10⁴ (a hundred field turns, or a hundred slow times).
pub fn default_max_time(a: f64) -> f64 {
    200.0 * PI / a.min(1.0) + 1e4
}

/// The time the budget must reach: the transient and three periods (the
/// printed period as a guess, else 2π/a), capped at the give-up time.
fn time_needed(guess: f64, a: f64, transient: f64, max_time: f64) -> f64 {
    let period = if guess.is_finite() { guess } else { TAU / a };
    (transient + 3.0 * period).min(transient + max_time)
}

/// The SO(3) period at `req` (module docs), within the budget `lim`.
pub fn period_at_point(sw: &Swimmer, req: &PeriodRequest<'_>, lim: &Limits, caller: Caller) -> Result<PeriodAnswer, PointPeriodError> {
    match req.precision {
        None | Some(53) => period_f64(sw, req, lim, caller),
        Some(bits) => period_mpfr(sw, req, bits, lim, caller),
    }
}

fn period_f64(sw: &Swimmer, req: &PeriodRequest<'_>, lim: &Limits, caller: Caller) -> Result<PeriodAnswer, PointPeriodError> {
    let acc = Accuracy::Dop853 { tol: 1e-12 };
    let mut sim = Sim::<f64>::new(sw, acc)?;
    sim.limits = lim.clone();
    let params = crate::parse::params::<f64>(req.a, req.psi, 53)?;
    let a = params.a;
    let model = Model::new(sim.d.p.clone(), params);
    let tr = req.transient.unwrap_or_else(|| transient::inner_layer(&sim.d, 53));
    let mt = req.max_time.unwrap_or_else(|| default_max_time(a));
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
    let q0 = Mat3::identity(53);
    let (r, method) = if a < STIFF_A_MAX {
        (stiff_period(&sim, &model, &q0, &opts, 1e-12)?, "radau5(1e-12)".to_string())
    } else {
        let hint = if a >= 1.0 {
            format!("{}: at large a every field turn 2π/a is resolved, so the steps grow like a", caller.budget())
        } else {
            format!("{}, or {}, which is stiff-aware below a = {STIFF_A_MAX:e}", caller.budget(), caller.f64_choice())
        };
        let need = time_needed(period_formula(&sim.d, &model.params), a, tr, mt);
        check_sim_reach(&sim, &model, &q0, need, &hint)?;
        (sim.period(&model, &q0, &opts)?, acc.label())
    };
    Ok(PeriodAnswer { period: r.period, decimal: format!("{:?}", r.period), error: r.error_estimate, digits: None, stats: r.stats, method })
}

fn period_mpfr(sw: &Swimmer, req: &PeriodRequest<'_>, bits: u32, lim: &Limits, caller: Caller) -> Result<PeriodAnswer, PointPeriodError> {
    let acc = Accuracy::Mpfr { bits };
    // the run at 64 more bits confirms the digits: the budget must reach it
    let mut probe = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: bits + 64 })?;
    probe.limits = lim.clone();
    let params = crate::parse::params::<Mpfr>(req.a, req.psi, bits + 64)?;
    let a = params.a.to_f64();
    let model = Model::new(probe.d.p.clone(), params);
    let tr = req.transient.unwrap_or_else(|| transient::inner_layer(&probe.d, bits));
    let mt = req.max_time.unwrap_or_else(|| default_max_time(a));
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
    let need = time_needed(period_formula(&probe.d, &model.params).to_f64(), a, tr, mt);
    let hint = format!(
        "the MPFR Taylor method is explicit: its steps stay O(1) at small a; {}, whose Radau IIA integrator is stiff-aware below a = {STIFF_A_MAX:e}",
        caller.f64_choice()
    );
    check_sim_reach(&probe, &model, &Mat3::identity(bits + 64), need, &hint)?;
    let c = confirmed_period(sw, req.a, req.psi, bits, &opts, lim)?;
    Ok(PeriodAnswer {
        period: c.value.to_f64(),
        decimal: c.value.to_decimal(c.digits.max(1)),
        error: c.error,
        digits: Some(c.digits),
        stats: c.stats,
        method: acc.label(),
    })
}
