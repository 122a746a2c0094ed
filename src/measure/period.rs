//! The SO(3) period of the motion at small a, measured after the inner layer.

use std::f64::consts::PI;

use super::transient;
use crate::dynamics::Model;
use crate::error::ClaimError;
use crate::linalg::Mat3;
use crate::paper::low_a::period_formula;
use crate::period::PeriodOptions;
use crate::sim::{Sim, SimReal};

/// The measured SO(3) period and its spread, from Q(0) = I after the
/// transient of [`transient::inner_layer`]; the printed period (periodlowa)
/// only bounds the time allowed (four periods and 100).
pub fn measured_period<R: SimReal>(sim: &Sim<R>, model: &Model<R>) -> Result<(R, f64), ClaimError> {
    let d = &sim.d;
    let t_tr = transient::inner_layer(d, sim.prec());
    let guess = period_formula(d, &model.params).to_f64();
    let guess = if guess.is_finite() { guess } else { 2.0 * PI / model.params.a.to_f64() };
    let opts = PeriodOptions { transient: t_tr, periods: 2, max_time: 4.0 * guess + 100.0 };
    let r = sim.period(model, &Mat3::identity(sim.prec()), &opts)?;
    Ok((r.period, r.error_estimate.to_f64()))
}
