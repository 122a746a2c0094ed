//! Integrators: adaptive DOP853 in f64 ([`dop853`]), an arbitrary-order
//! Taylor method generic over [`Real`] ([`taylor`]), and what they share: the
//! [`OdeSystem`] they integrate, the [`Stepper`] interface with dense output,
//! event location on the dense output ([`events`]) and statistics; for the
//! two limits of the Mason number, stroboscopic averaging ([`stroboscopic`],
//! large a) and the implicit Radau IIA method ([`radau`], small a).

pub mod dop853;
pub mod dop853_tableau;
pub mod events;
pub mod radau;
mod radau_tableau;
pub mod stroboscopic;
pub mod taylor;

use crate::error::IntegrationError;
use crate::real::Real;

/// A first-order system y' = f(t, y).
pub trait OdeSystem<R: Real>: Sync {
    /// Dimension of y.
    fn dim(&self) -> usize;
    /// Writes f(t, y) into `dy`.
    fn rhs(&self, t: &R, y: &[R], dy: &mut [R]);
}

impl<R: Real, S: OdeSystem<R> + ?Sized> OdeSystem<R> for &S {
    fn dim(&self) -> usize {
        (**self).dim()
    }
    fn rhs(&self, t: &R, y: &[R], dy: &mut [R]) {
        (**self).rhs(t, y, dy)
    }
}

/// Counters every integrator keeps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    /// Right-hand-side evaluations (for Taylor: evaluations of the
    /// coefficient recurrence, one per step).
    pub rhs_evaluations: u64,
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
}

/// Limits that keep every run bounded.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// Most accepted + rejected steps per call of [`Stepper::step`]-driven
    /// loops ([`integrate_to`], the period finder).
    pub max_steps: usize,
    /// Wall-clock budget in seconds (`None`: unlimited).
    pub timeout_seconds: Option<f64>,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_steps: crate::tolerances::DEFAULT_MAX_STEPS, timeout_seconds: None }
    }
}

/// A process-wide budget that every [`integrate_to`] loop obeys besides its
/// own [`Limits`]: a wall-clock deadline and a cap on the steps of any one
/// loop. The command line sets it from `--timeout` / `--max-steps` for every
/// command that integrates (`period`, `simulate`, `check`, `verify`,
/// `figures`), so that no command runs unbounded. Once the deadline has passed, every
/// integration stops at its next budget check with
/// [`IntegrationError::Timeout`] (a claim's point then becomes
/// `inconclusive` with that reason, never a wrong number).
#[derive(Clone, Copy, Debug)]
struct GlobalBudget {
    start: std::time::Instant,
    seconds: Option<f64>,
    max_steps: Option<usize>,
}

static GLOBAL_BUDGET: std::sync::Mutex<Option<GlobalBudget>> = std::sync::Mutex::new(None);

/// Sets the process-wide budget: `seconds` of wall clock from now and at
/// most `max_steps` steps per integration loop (`None`: no global limit).
pub fn set_global_budget(seconds: Option<f64>, max_steps: Option<usize>) {
    let mut g = GLOBAL_BUDGET.lock().unwrap_or_else(|e| e.into_inner());
    *g = Some(GlobalBudget { start: std::time::Instant::now(), seconds, max_steps });
}

fn global_budget() -> Option<GlobalBudget> {
    *GLOBAL_BUDGET.lock().unwrap_or_else(|e| e.into_inner())
}

/// An integrator that advances one accepted step at a time and interpolates
/// inside the last step.
pub trait Stepper<R: Real> {
    /// Current time (end of the last step).
    fn t(&self) -> &R;
    /// Current state.
    fn y(&self) -> &[R];
    /// Start of the last accepted step.
    fn t_prev(&self) -> &R;
    /// Takes one accepted step, never beyond `t_end` (the direction of
    /// integration is that of `t_end − t`).
    fn step(&mut self, t_end: &R) -> Result<(), IntegrationError>;
    /// State at `t` within the last step, by the method's dense output.
    fn dense(&self, t: &R, out: &mut [R]);
    /// Time derivative of the dense output at `t`.
    fn dense_derivative(&self, t: &R, out: &mut [R]);
    /// The dense output at `t_prev + tau`, evaluated in f64 from the last
    /// step's data rounded to f64 (an approximation of [`Stepper::dense`] to
    /// about 10⁻¹⁴ of the state, for sign tests far from zero), when the
    /// method keeps such data; `false` (and `out` untouched) otherwise.
    fn dense_f64(&self, _tau: f64, _out: &mut [f64]) -> bool {
        false
    }
    /// The state at [`Stepper::t_prev`], the start of the last step,
    /// rounded to f64 (the value the dense output takes there, to
    /// rounding), when the method keeps it; `false` (and `out` untouched)
    /// otherwise.
    fn start_f64(&self, _out: &mut [f64]) -> bool {
        false
    }
    /// Statistics so far.
    fn stats(&self) -> Stats;
    /// The local tolerance the stepper works to (for error messages).
    fn tolerance(&self) -> f64;
}

/// Integrates to `t_end`, calling `observe(stepper)` after each accepted step.
pub fn integrate_to<R: Real, S: Stepper<R> + ?Sized>(
    stepper: &mut S,
    t_end: &R,
    limits: &Limits,
    mut observe: impl FnMut(&S) -> std::ops::ControlFlow<()>,
) -> Result<(), IntegrationError> {
    let start = std::time::Instant::now();
    let forward = *t_end >= *stepper.t();
    let global = global_budget();
    let max_steps = match global.and_then(|g| g.max_steps) {
        Some(m) => m.min(limits.max_steps),
        None => limits.max_steps,
    };
    // The clock is read at every step at first, then at a stride that keeps
    // the reads about 10 ms apart (a DOP853 step in f64 takes ~0.5 µs, a
    // Taylor step at 4096 bits seconds): cheap, and never late by more than
    // one stride.
    let (mut steps, mut next_check) = (0usize, 0usize);
    loop {
        let done = if forward { *stepper.t() >= *t_end } else { *stepper.t() <= *t_end };
        if done {
            return Ok(());
        }
        if steps >= max_steps {
            return Err(IntegrationError::MaxSteps { max_steps, t_reached: stepper.t().to_f64(), t_end: t_end.to_f64() });
        }
        if steps >= next_check {
            let elapsed = start.elapsed().as_secs_f64();
            if let Some(s) = limits.timeout_seconds
                && elapsed > s
            {
                return Err(IntegrationError::Timeout { seconds: s, t_reached: stepper.t().to_f64() });
            }
            // read afresh: a budget lowered while this loop runs stops it too
            if let Some(GlobalBudget { start: g0, seconds: Some(s), .. }) = global_budget()
                && g0.elapsed().as_secs_f64() > s
            {
                return Err(IntegrationError::Timeout { seconds: s, t_reached: stepper.t().to_f64() });
            }
            let per_step = if steps == 0 { f64::INFINITY } else { elapsed / steps as f64 };
            let stride = (0.01 / per_step).clamp(1.0, 4096.0) as usize;
            next_check = steps + stride;
        }
        stepper.step(t_end)?;
        steps += 1;
        if observe(stepper).is_break() {
            return Ok(());
        }
    }
}
