//! Starting cycles for the swimmer, and the time-reversal partner of a cycle.
//!
//! * [`from_direct_integration`]: the period finder ([`crate::period`])
//!   integrates from Q(0) = I past the transient; its last closing point
//!   and period are the guess.
//! * [`from_low_a_formula`]: section 3's cycle, B = β₀ and
//!   e₃ = cos ψ β₀ + sin ψ (cos λ β₁ + sin λ β₂) (deflambdalowa) at λ = ζ,
//!   with the period of (periodlowa). It is O(a) off the cycle.
//! * [`partner`]: the symmetry of (subsec-numsol), Q(t) ↦ Q(−t) R₂(π),
//!   maps a cycle X(t) of period T onto the cycle X̃(t) = X(−t) R₂(π) of the
//!   same period, run backwards: its multipliers are the inverses.

use super::error::OrbitError;
use super::shooting::{Cycle, cycle_from_trajectory};
use super::swimmer_cycles::SwimmerCycles;
use crate::measure::transient::inner_layer as transient;
use crate::paper::low_a::period_formula;
use crate::dynamics::{Params, q_from_e3_b, time_reversal_partner};
use crate::linalg::Mat3;
use crate::period::PeriodOptions;
use crate::sim::{Accuracy, Sim};
use crate::swimmer::Swimmer;

/// A point on the attracting cycle at (a, ψ) and its period, by direct
/// integration from Q(0) = I at DOP853 tolerance `tol`. `max_time` bounds
/// the search after the transient (default: 20 periods of the low-a
/// formula, or 20·2π/a where it does not apply).
pub fn from_direct_integration(sw: &Swimmer, a: f64, psi: f64, tol: f64, max_time: Option<f64>) -> Result<(Mat3<f64>, f64), OrbitError> {
    let sim = Sim::<f64>::new(sw, Accuracy::Dop853 { tol })?;
    let model = sim.model(a, psi)?;
    let guess = period_formula(&sim.d, &model.params);
    let scale = if guess.is_finite() { guess } else { 2.0 * std::f64::consts::PI / a };
    let opts = PeriodOptions { transient: transient(&sim.d, 53), periods: 2, max_time: max_time.unwrap_or(20.0 * scale + 1e3) };
    let r = sim.period(&model, &Mat3::identity(53), &opts)?;
    Ok((r.q_at_closing, r.period))
}

/// Section 3's approximate cycle at (a, ψ): the rotation with B = β₀ and
/// λ = ζ, and the period of (periodlowa). Fails inside [π/2 − ι, π/2 + ι].
pub fn from_low_a_formula(sw: &Swimmer, a: f64, psi: f64) -> Result<(Mat3<f64>, f64), OrbitError> {
    let d = &sw.d;
    let p = Params::<f64>::new(a, psi)?;
    let t = period_formula(d, &p);
    if !t.is_finite() {
        return Err(OrbitError::Start(format!(
            "ψ = {psi} is inside [π/2 − ι, π/2 + ι] = [{:.4}, {:.4}]: the low-a formula has no cycle there",
            std::f64::consts::FRAC_PI_2 - d.iota,
            std::f64::consts::FRAC_PI_2 + d.iota
        )));
    }
    let lam = d.zeta;
    let e3 = d.beta[0].scale(&p.cos_psi).add(&d.beta[1].scale(&(p.sin_psi * lam.cos()))).add(&d.beta[2].scale(&(p.sin_psi * lam.sin())));
    Ok((q_from_e3_b(&e3, &d.beta[0], &p), t))
}

/// The time-reversal partner of a cycle, with `m` segments: the cycle is
/// re-sampled on `m` equal segments by integrating from its first point
/// (accurate when it is stable), and X̃_j = X_{(m−j) mod m} R₂(π).
pub fn partner(problem: &SwimmerCycles, c: &Cycle<Mat3<f64>>, m: usize) -> Result<Cycle<Mat3<f64>>, OrbitError> {
    let prob = crate::orbits::problem::CycleProblem::with_param(problem, c.param)?;
    let fine = if c.points.len() == m.max(1) { c.clone() } else { cycle_from_trajectory(&prob, &c.points[0], c.period, m)? };
    let mm = fine.points.len();
    let points = (0..mm).map(|j| time_reversal_partner(&fine.points[(mm - j) % mm])).collect();
    Ok(Cycle { points, period: c.period, param: c.param })
}
