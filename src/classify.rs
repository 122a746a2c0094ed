//! Classification of the long-time behaviour: relative equilibrium, periodic
//! orbit (in SO(3)), or unresolved.
//!
//! Criteria, in order:
//! 1. integrate to `t_settle`; if |dQ/dt| < [`EQUILIBRIUM_SPEED`]·a there,
//!    and it is smaller than at half that time (still decaying) or was
//!    already below that threshold at half that time (decayed to the
//!    integrator's noise floor, where it no longer decreases monotonically),
//!    the state is on a **relative equilibrium**;
//! 2. otherwise the period finder runs from there (transient 0) for at most
//!    `t_search`; if two successive periods close on SO(3) it is a **periodic
//!    orbit** with that period;
//! 3. otherwise **unresolved** (quasi-periodic, chaotic, or slower than the
//!    budget).

use crate::dynamics::{Form, Model, QColumns};
use crate::error::IntegrationError;
use crate::integrate::integrate_to;
use crate::linalg::Mat3;
use crate::period::{PeriodOptions, find_period};
use crate::sim::{Sim, SimReal};
use crate::tolerances::EQUILIBRIUM_SPEED;

/// The long-time behaviour.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "behaviour", rename_all = "snake_case")]
pub enum Behaviour {
    /// A relative equilibrium (Q constant).
    Equilibrium {
        /// Q there (row-major f64).
        q: [[f64; 3]; 3],
        /// |dQ/dt| at the end.
        speed: f64,
    },
    /// A periodic orbit in SO(3).
    Periodic {
        /// Its period.
        period: f64,
        /// Spread of successive periods.
        spread: f64,
    },
    /// Neither within the budget.
    Unresolved {
        /// Why.
        reason: String,
    },
}

impl Behaviour {
    /// `equilibrium`, `periodic` or `unresolved`.
    pub fn label(&self) -> &'static str {
        match self {
            Behaviour::Equilibrium { .. } => "equilibrium",
            Behaviour::Periodic { .. } => "periodic",
            Behaviour::Unresolved { .. } => "unresolved",
        }
    }
}

/// Classifies the motion from Q(0) = q0 (see the module docs).
pub fn classify<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    q0: &Mat3<R>,
    t_settle: f64,
    t_search: f64,
) -> Result<Behaviour, IntegrationError> {
    let form = QColumns(model.clone());
    let t0 = sim.num(0.0);
    let y0 = form.state(&t0, q0);
    let mut st = sim.stepper(&form, t0, &y0)?;
    let half = sim.num(t_settle / 2.0);
    integrate_to(&mut *st, &half, &sim.limits, |_| std::ops::ControlFlow::Continue(()))?;
    let speed_half = model.q_dot(&form.rotation(st.t(), st.y())).max_abs().to_f64();
    let end = sim.num(t_settle);
    integrate_to(&mut *st, &end, &sim.limits, |_| std::ops::ControlFlow::Continue(()))?;
    let q = form.rotation(st.t(), st.y());
    let speed = model.q_dot(&q).max_abs().to_f64();
    let a = model.params.a.to_f64();
    let threshold = EQUILIBRIUM_SPEED * a;
    if speed < threshold && (speed <= speed_half || speed_half < threshold) {
        return Ok(Behaviour::Equilibrium { q: q.to_f64(), speed });
    }
    let opts = PeriodOptions { transient: 0.0, periods: 2, max_time: t_search };
    match find_period(&mut *st, &form, &opts, &sim.limits) {
        Ok(p) => Ok(Behaviour::Periodic { period: p.period.to_f64(), spread: p.error_estimate.to_f64() }),
        Err(IntegrationError::NoPeriod(why)) => Ok(Behaviour::Unresolved { reason: why }),
        Err(e) => Err(e),
    }
}
