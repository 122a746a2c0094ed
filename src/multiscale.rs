//! The two ends of the Mason number, at a cost independent of a: what the
//! claims and the `period` command call.
//!
//! * **Large a** ([`stroboscopic_state`], [`drift_rate_multiscale`]): the
//!   transient onto the slow manifold by stroboscopic averaging of the full
//!   (sysQ) ([`crate::integrate::stroboscopic`]), then the periodic orbit
//!   relative to the field by Newton's method on its return map at the
//!   working precision ([`crate::measure::drift::orbit_drift`]), a few
//!   one-period integrations. The averaging error enters only the start of
//!   Newton's method, which converges to the orbit of the full equation
//!   whatever that start is inside its basin: the drift rate it gives carries
//!   the integration error of the working precision alone.
//! * **Small a** ([`stiff_period`]): the period measured on the dense output
//!   of the L-stable Radau IIA method ([`crate::integrate::radau`]), whose
//!   steps follow the slow motion instead of the fast relaxation.
//! * **Out of reach** ([`check_reach`]): a request whose cost, extrapolated
//!   from the step rate of a short probe run, exceeds the budget is refused
//!   at once with that estimate.

use crate::measure::drift::{OrbitDrift, orbit_drift, orthonormalised, q_on_family};
use crate::measure::return_map::{orbit_point, orbit_point_from_afar};
use crate::measure::transient::high_a as transient_time;
use crate::dynamics::{Form, Model, QColumns};
use crate::error::{ClaimError, IntegrationError};
use crate::integrate::radau::{Radau5, RadauOptions};
use crate::integrate::stroboscopic::{StroboscopicOptions, StroboscopicResult, advance};
use crate::integrate::{Limits, Stepper};
use crate::linalg::{Mat3, Vec3};
use crate::memo::Key;
use crate::period::{PeriodOptions, PeriodResult, find_period};
use crate::real::Real;
use crate::sim::{Accuracy, Sim, SimReal};
use crate::tolerances::{MULTISCALE_DIRECT_TURNS, MULTISCALE_PROBE_SECONDS, MULTISCALE_PROBE_STEPS, STROBOSCOPIC_MICRO_TOL, STROBOSCOPIC_NOISE_MARGIN, STROBOSCOPIC_START_TOL};

/// Q(t) from Q(0) = q0 at the first multiple NT of the field period at or
/// after `t`, by stroboscopic averaging in f64 (micro-integrator
/// [`STROBOSCOPIC_MICRO_TOL`], macro tolerance [`macro_tol`]): the start of
/// Newton's method on the periodic orbit.
pub fn stroboscopic_state(
    model: &Model<f64>,
    q0: &Mat3<f64>,
    t: f64,
    tol: f64,
    limits: &Limits,
) -> Result<StroboscopicResult<f64>, IntegrationError> {
    stroboscopic_state_with(model, q0, t, StartAveraging { tol, half_stencil: 3, from_afar: false }, limits)
}

/// [`stroboscopic_state`] with the macro tolerance and the half stencil of
/// `how`.
pub fn stroboscopic_state_with(
    model: &Model<f64>,
    q0: &Mat3<f64>,
    t: f64,
    how: StartAveraging,
    limits: &Limits,
) -> Result<StroboscopicResult<f64>, IntegrationError> {
    let period = std::f64::consts::TAU / model.params.a;
    let n = (t / period).ceil().max(0.0) as u64;
    let micro = Accuracy::TaylorF64 { tol: STROBOSCOPIC_MICRO_TOL };
    if n <= MULTISCALE_DIRECT_TURNS {
        return direct_turns(model, q0, n, micro, limits);
    }
    let mut opts = StroboscopicOptions::new(micro, macro_tol(model.params.a, how.tol));
    opts.half_stencil = how.half_stencil;
    advance(model, q0, n, &opts, limits)
}

/// How the transient that starts Newton's method at large a is averaged
/// ([`stroboscopic_state_with`]): the local tolerance of the macro steps and
/// the half stencil n of the averaged field (central differences of order
/// 2n, 2n field turns integrated an evaluation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartAveraging {
    /// Local tolerance of the macro steps ([`macro_tol`] applies its floor).
    pub tol: f64,
    /// n, 1 ≤ n ≤ 3.
    pub half_stencil: usize,
    /// The start is far enough off the orbit for Newton's method to begin
    /// in f64 ([`crate::measure::return_map::orbit_point_from_afar`]).
    pub from_afar: bool,
}

impl StartAveraging {
    /// [`STROBOSCOPIC_START_TOL`], n = 3, Newton's method at the working
    /// precision from it: the start of `high-a/mismatch` and
    /// `high-a/drift-rate`, whose section (and so the phase of the
    /// mismatch's samples) passes through it.
    pub const STANDARD: Self = StartAveraging { tol: STROBOSCOPIC_START_TOL, half_stencil: 3, from_afar: false };
    /// [`crate::tolerances::ALIGNMENT_START_TOL`], n =
    /// [`crate::tolerances::ALIGNMENT_START_STENCIL`], Newton's method begun
    /// in f64: the start of `high-a/alignment`, which reads a property of the
    /// whole orbit.
    pub const ALIGNMENT: Self = StartAveraging { tol: crate::tolerances::ALIGNMENT_START_TOL, half_stencil: crate::tolerances::ALIGNMENT_START_STENCIL, from_afar: true };
}

/// The macro tolerance of [`stroboscopic_state`] asked for `tol` at Mason
/// number `a`: `tol`, or [`STROBOSCOPIC_NOISE_MARGIN`] times the error the
/// averaged field carries from its strobes, 0.3 a ×
/// [`STROBOSCOPIC_MICRO_TOL`], where that is larger (for
/// [`crate::tolerances::STROBOSCOPIC_MACRO_TOL`], a > 1.1·10⁴; for [`STROBOSCOPIC_START_TOL`],
/// a > 1.1·10⁶). Below that floor the step control chases the strobes'
/// rounding: at a = 10⁶ and 10⁻¹⁰ it took 4755 macro steps (2.6·10⁵ field
/// turns) and still reached only 2·10⁻⁷.
pub fn macro_tol(a: f64, tol: f64) -> f64 {
    tol.max(STROBOSCOPIC_NOISE_MARGIN * 0.3 * a * STROBOSCOPIC_MICRO_TOL)
}

/// How a run of [`stroboscopic_state`] reached its time, for the notes of
/// the measurements: "stroboscopic averaging (M macro steps, K of N field
/// turns integrated, state error ≤ E)" or "direct integration in f64 (N field
/// turns)".
pub fn transient_method(sam: &StroboscopicResult<f64>) -> String {
    if sam.macro_steps == 0 {
        format!("direct integration in f64 ({} field turns)", sam.periods)
    } else {
        format!(
            "stroboscopic averaging ({} macro steps, {} of {} field turns integrated, state error ≤ {:.1e})",
            sam.macro_steps, sam.micro_periods, sam.periods, sam.error_estimate
        )
    }
}

/// Q at t = NT from Q(0) = q0 by direct integration of (sysQ) with the
/// micro-integrator of the averaging, `micro`: what [`stroboscopic_state`]
/// does for N ≤ [`MULTISCALE_DIRECT_TURNS`]. The result says so by
/// `macro_steps` = 0 and `micro_periods` = N; its error estimate is NaN
/// (the integrator's local tolerance is `micro`'s).
fn direct_turns(
    model: &Model<f64>,
    q0: &Mat3<f64>,
    n: u64,
    micro: Accuracy,
    limits: &Limits,
) -> Result<StroboscopicResult<f64>, IntegrationError> {
    let form = QColumns(model.clone());
    let t_end = std::f64::consts::TAU / model.params.a * n as f64;
    let y0 = form.state(&0.0, q0);
    let mut st = f64::stepper(&form, 0.0, &y0, micro)?;
    if n > 0 {
        crate::integrate::integrate_to(&mut *st, &t_end, limits, |_| std::ops::ControlFlow::Continue(()))?;
    }
    let q = form.rotation(st.t(), st.y());
    Ok(StroboscopicResult {
        q,
        t: *st.t(),
        periods: n,
        macro_steps: 0,
        rejected: 0,
        field_evaluations: 0,
        micro_periods: n,
        error_estimate: f64::NAN,
        stencil_error: f64::NAN,
    })
}

/// The start of Newton's method at large a: Q from Q(0) = `q0` at the first
/// multiple of the field period at or after `t_tr` by stroboscopic averaging
/// in f64 ([`stroboscopic_state`]), re-orthonormalised at the working
/// precision of `sim`; and the averaging run.
fn averaged_start<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    q0: &Mat3<f64>,
    t_tr: f64,
    how: StartAveraging,
) -> Result<(Mat3<R>, StroboscopicResult<f64>), ClaimError> {
    let m64 = Model::new(Mat3(sim.d.p.to_f64()), crate::dynamics::Params::new(model.params.a.to_f64(), model.params.psi.to_f64())?);
    // the run's inputs, bit for bit: P, Q(0), a, ψ, the end time, the
    // tolerance, the stencil and the step limit
    let key = Key::of(m64.p.0.iter().flatten().chain(q0.0.iter().flatten()).copied())
        .and([m64.params.a, m64.params.psi, t_tr, how.tol])
        .and_int([how.half_stencil as u64, sim.limits.max_steps as u64]);
    let sam = match AVERAGED.get(&key) {
        Some(r) => r,
        None => {
            let r = stroboscopic_state_with(&m64, q0, t_tr, how, &sim.limits)?;
            AVERAGED.put(key, r.clone());
            r
        }
    };
    Ok((orthonormalised(&Mat3::from_f64(sam.q.0, sim.prec())), sam))
}

/// The newest 32 f64 averaging runs of [`averaged_start`] made in this
/// process. The run depends only on its f64 inputs (its key), so the
/// rungs of one point (128 and 192 bits, [`crate::claims::high_a::ORBIT_NEWTON_RUNGS`])
/// share it: only Newton's method and the orbit run at each precision.
static AVERAGED: crate::memo::Kept<Key, StroboscopicResult<f64>> = crate::memo::Kept::new(32);

/// A point of the periodic orbit at large a, at a cost independent of a:
/// from Q(0) = `q0` (f64), the transient to `t_tr` by stroboscopic averaging
/// in f64 ([`stroboscopic_state`] at the macro tolerance `tol`,
/// [`STROBOSCOPIC_START_TOL`] or the alignment's
/// [`crate::tolerances::ALIGNMENT_START_TOL`]; the run ends
/// at the first multiple t of the field period at or after `t_tr`), then the
/// orbit near that state by Newton's method on the return map at the
/// working precision of `sim` ([`orbit_point`]). Returns t, the point of the
/// orbit (to be read as the state at t) and the averaging run. The orbit
/// carries the integration error of the working precision alone; where on
/// it the point lies follows the averaged start, so what the claims read
/// of it does not depend on that: a mean over a field period, a rate, the
/// largest angle over a whole period (the mismatch of `high-a/mismatch`
/// moved by 6·10⁻¹³ of itself between starts averaged at 10⁻¹⁰ and 10⁻⁸).
/// `claim` names the measurement in the errors.
pub fn orbit_multiscale<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    q0: &Mat3<f64>,
    t_tr: f64,
    how: StartAveraging,
    claim: &str,
) -> Result<(R, Mat3<R>, StroboscopicResult<f64>), ClaimError> {
    let (q_star, sam) = averaged_start(sim, model, q0, t_tr, how)?;
    let pt = if how.from_afar { orbit_point_from_afar(sim, model, &q_star, claim)? } else { orbit_point(sim, model, &q_star, claim)? };
    let period = R::pi(sim.prec()) * &model.params.a.like(2.0) / &model.params.a;
    let t = period * &model.params.a.like(sam.periods as f64);
    Ok((t, pt.q, sam))
}

/// The drift rate of `high-a/drift-rate` at large a, at a cost independent
/// of a: from the family frame at τ = 0, the transient of
/// [`transient_time`] by stroboscopic averaging in f64, then the orbit by
/// Newton at the working precision of `sim` and τ fitted over `periods`
/// section crossings ([`orbit_drift`]). Returns the orbit's drift and the
/// averaging run.
pub fn drift_rate_multiscale<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    periods: usize,
) -> Result<(OrbitDrift<R>, StroboscopicResult<f64>), ClaimError> {
    let q0 = Mat3(q_on_family(&sim.d, &model.params).to_f64());
    let t_tr = transient_time(&sim.d, model.params.psi.to_f64(), &Vec3(q0.col(2).0));
    let (q_star, sam) = averaged_start(sim, model, &q0, t_tr, StartAveraging::STANDARD)?;
    let o = orbit_drift(sim, model, &q_star, periods)?;
    Ok((o, sam))
}

/// The SO(3) period from Q(0) = q0 by Radau IIA at `tol` (f64), with the
/// limits of `sim`.
pub fn stiff_period(
    sim: &Sim<f64>,
    model: &Model<f64>,
    q0: &Mat3<f64>,
    opts: &PeriodOptions,
    tol: f64,
) -> Result<PeriodResult<f64>, IntegrationError> {
    let form = QColumns(model.clone());
    let y0 = form.state(&0.0, q0);
    let mut st = Radau5::new(&form, 0.0, &y0, RadauOptions::with_tol(tol))?;
    find_period(&mut st, &form, opts, &sim.limits)
}

/// The cost of integrating to `t_needed`, extrapolated from a probe run of
/// the stepper `make` builds: at most [`MULTISCALE_PROBE_STEPS`] steps or
/// [`MULTISCALE_PROBE_SECONDS`] s, the rate (time advanced and wall clock per
/// step) measured over the probe's second half, after the initial transient
/// of the step size. Returns (steps, seconds); (0, 0) when the probe reaches
/// `t_needed` itself.
pub fn estimate_cost<'s, R: Real>(
    mut make: impl FnMut() -> Result<Box<dyn Stepper<R> + 's>, IntegrationError>,
    t_needed: f64,
) -> Result<(f64, f64), IntegrationError> {
    let mut st = make()?;
    let t_start = st.t().to_f64();
    let target = R::from_f64(t_start + t_needed, st.y()[0].prec());
    let clock = std::time::Instant::now();
    let (mut mid_t, mut mid_clock, mut mid_steps) = (t_start, 0.0, 0usize);
    let mut steps = 0usize;
    while steps < MULTISCALE_PROBE_STEPS {
        if *st.t() >= target {
            return Ok((0.0, 0.0));
        }
        st.step(&target)?;
        steps += 1;
        let el = clock.elapsed().as_secs_f64();
        if steps == MULTISCALE_PROBE_STEPS / 2 || (mid_steps == 0 && el > 0.5 * MULTISCALE_PROBE_SECONDS) {
            (mid_t, mid_clock, mid_steps) = (st.t().to_f64(), el, steps);
        }
        if el > MULTISCALE_PROBE_SECONDS && mid_steps > 0 && steps > mid_steps {
            break;
        }
    }
    let (dt, dsteps, dclock) =
        (st.t().to_f64() - mid_t, (steps - mid_steps) as f64, clock.elapsed().as_secs_f64() - mid_clock);
    if !(dt > 0.0) || dsteps < 1.0 {
        return Ok((f64::INFINITY, f64::INFINITY));
    }
    let remaining = t_start + t_needed - st.t().to_f64();
    let est_steps = steps as f64 + remaining / dt * dsteps;
    let est_seconds = clock.elapsed().as_secs_f64() + remaining / dt * dclock;
    Ok((est_steps, est_seconds))
}

/// Refuses, with the estimate of [`estimate_cost`], a request to integrate to
/// `t_needed` that would exceed `limits` (steps or seconds).
pub fn check_reach<'s, R: Real>(
    make: impl FnMut() -> Result<Box<dyn Stepper<R> + 's>, IntegrationError>,
    t_needed: f64,
    limits: &Limits,
    hint: &str,
) -> Result<(), IntegrationError> {
    let (steps, seconds) = estimate_cost(make, t_needed)?;
    let over_steps = steps > limits.max_steps as f64;
    let over_time = limits.timeout_seconds.is_some_and(|s| seconds > s);
    if over_steps || over_time {
        return Err(IntegrationError::OutOfReach {
            t_end: t_needed,
            estimated_steps: steps,
            estimated_seconds: seconds,
            max_steps: limits.max_steps,
            timeout: limits.timeout_seconds.map_or("no time limit".into(), |s| format!("{s} s")),
            hint: hint.into(),
        });
    }
    Ok(())
}

/// [`check_reach`] for the steppers of a [`Sim`] on (sysQ) from Q(0) = q0.
pub fn check_sim_reach<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    q0: &Mat3<R>,
    t_needed: f64,
    hint: &str,
) -> Result<(), IntegrationError> {
    let form = QColumns(model.clone());
    let zero = R::from_f64(0.0, sim.prec());
    let y0 = form.state(&zero, q0);
    check_reach(|| sim.stepper(&form, zero.clone(), &y0), t_needed, &sim.limits, hint)
}
