//! The period of a periodic motion on SO(3), measured by section crossings,
//! generic over the integrator and the precision.
//!
//! After a transient, the state Q_ref is taken as the origin of a Poincaré
//! section: the hyperplane of 3×3 matrices through Q_ref normal to
//! Q̇_ref, g(Q) = ⟨Q − Q_ref, Q̇_ref⟩_F, crossed with g rising. Crossings are
//! located on the dense output. A crossing closes the orbit when its rotation
//! distance to the last closing crossing, |Log(Q Q_refᵀ)|, is below
//! [`PERIOD_CLOSURE_ANGLE`]; the time between two closing crossings is one
//! period, and the section is re-centred on each closing crossing.
//!
//! Because closure is tested on the rotation Q, not on a quaternion, the
//! period is the period in SO(3): a symmetric cycle of the quaternion form,
//! for which q(t + T) = −q(t), is measured with its SO(3) period T, not 2T
//! (section 6 of the paper halves the quaternion period by hand).
//!
//! The error estimate is the spread (largest minus smallest) of the
//! successive periods measured, at least a few units of the time resolution.

use crate::dynamics::Form;
use crate::error::IntegrationError;
use crate::integrate::events::{Direction, EventFn, EventWatcher};
use crate::integrate::{Limits, Stats, Stepper, integrate_to};
use crate::linalg::Mat3;
use crate::real::Real;
use crate::tolerances::PERIOD_CLOSURE_ANGLE;

/// How to measure a period.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodOptions {
    /// Time skipped before the measurement starts.
    pub transient: f64,
    /// Number of successive periods to measure (≥ 2: the spread needs two).
    pub periods: usize,
    /// Give up when no period closed by this time (after the transient).
    pub max_time: f64,
}

/// A measured period.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodResult<R> {
    /// The last measured period.
    pub period: R,
    /// Spread of the successive periods.
    pub error_estimate: R,
    /// All successive periods.
    pub periods: Vec<R>,
    /// Times of the closing crossings.
    pub closing_times: Vec<R>,
    /// Q at the last closing crossing.
    pub q_at_closing: Mat3<R>,
    /// Section crossings per period (1 unless the orbit folds over the section).
    pub crossings_per_period: usize,
    /// Integrator statistics.
    pub stats: Stats,
}

struct Section<'a, R: Real, F: Form<R>> {
    form: &'a F,
    q_ref: Mat3<R>,
    normal: Mat3<R>,
}

impl<R: Real, F: Form<R>> EventFn<R> for Section<'_, R, F> {
    fn value(&self, t: &R, y: &[R]) -> R {
        let q = self.form.rotation(t, y);
        frob(&q.sub(&self.q_ref), &self.normal)
    }
    fn derivative(&self, t: &R, y: &[R], _dy: &[R]) -> R {
        let q = self.form.rotation(t, y);
        frob(&self.form.model().q_dot(&q), &self.normal)
    }
}

fn frob<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> R {
    let mut s = a.0[0][0].zero_like();
    for i in 0..3 {
        for j in 0..3 {
            s.add_mul(&a.0[i][j], &b.0[i][j]);
        }
    }
    s
}

/// Rotation angle between two rotations, |Log(A Bᵀ)|.
pub fn rotation_distance<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> R {
    a.mul_mat(&b.transpose()).log_so3().norm()
}

/// Measures the SO(3) period of the motion integrated by `stepper` (whose
/// state `form` maps to Q).
pub fn find_period<R: Real, F: Form<R>, S: Stepper<R> + ?Sized>(
    stepper: &mut S,
    form: &F,
    opts: &PeriodOptions,
    limits: &Limits,
) -> Result<PeriodResult<R>, IntegrationError> {
    let prec = stepper.y()[0].prec();
    let t_tr = R::from_f64(opts.transient, prec) + stepper.t();
    integrate_to(stepper, &t_tr, limits, |_| std::ops::ControlFlow::Continue(()))?;
    let q_ref = form.rotation(stepper.t(), stepper.y());
    let normal = form.model().q_dot(&q_ref);
    let speed = normal.norm();
    let tiny = R::epsilon(prec).sqrt() * &R::from_f64(1e-3, prec);
    if speed <= tiny {
        return Err(IntegrationError::NoPeriod(format!(
            "relative equilibrium: |dQ/dt| = {:.3e} after the transient (t = {:.6e})",
            speed.to_f64(),
            stepper.t().to_f64()
        )));
    }
    let mut watcher = EventWatcher::new(Section { form, q_ref: q_ref.clone(), normal }, Direction::Rising);
    watcher.start(stepper.t(), stepper.y());
    let mut last_close = stepper.t().clone();
    let mut closing_times = vec![last_close.clone()];
    let mut periods: Vec<R> = Vec::new();
    let mut crossings_since = 0usize;
    let mut crossings_per_period = 0usize;
    let mut q_close = q_ref;
    let closure = R::from_f64(PERIOD_CLOSURE_ANGLE, prec);
    let t_max = R::from_f64(opts.max_time, prec) + stepper.t();
    let want = opts.periods.max(2);
    integrate_to(stepper, &t_max, limits, |st| {
        if let Some(c) = watcher.check(st) {
            crossings_since += 1;
            let q = form.rotation(&c.t, &c.y);
            if rotation_distance(&q, &q_close) < closure {
                periods.push(c.t.clone() - &last_close);
                crossings_per_period = crossings_since;
                crossings_since = 0;
                last_close = c.t.clone();
                closing_times.push(c.t.clone());
                // re-centre the section on the closing point
                let normal = form.model().q_dot(&q);
                watcher = EventWatcher::new(Section { form, q_ref: q.clone(), normal }, Direction::Rising);
                watcher.start(st.t(), st.y());
                q_close = q;
                if periods.len() >= want {
                    return std::ops::ControlFlow::Break(());
                }
            }
        }
        std::ops::ControlFlow::Continue(())
    })?;
    if periods.len() < want {
        // a motion that settled on a relative equilibrium after the transient
        // (slow relaxation, e.g. inside the band π/2 ± ι at small a) is said
        // as such, not as a missing period
        let q_end = form.rotation(stepper.t(), stepper.y());
        let speed_end = form.model().q_dot(&q_end).norm();
        if speed_end <= tiny {
            return Err(IntegrationError::NoPeriod(format!(
                "relative equilibrium: |dQ/dt| fell from {:.3e} after the transient to {:.3e} at t = {:.6e} (`magswim equilibria` lists them)",
                speed.to_f64(),
                speed_end.to_f64(),
                stepper.t().to_f64()
            )));
        }
        return Err(IntegrationError::NoPeriod(format!(
            "{} of {} periods closed (closure: rotation distance < {:.0e} rad) by t = {:.6e}; the motion may be quasi-periodic, still in its transient, or slower than --max-time allows",
            periods.len(),
            want,
            PERIOD_CLOSURE_ANGLE,
            stepper.t().to_f64()
        )));
    }
    let mut lo = periods[0].clone();
    let mut hi = periods[0].clone();
    for p in &periods[1..] {
        lo = lo.min_of(p.clone());
        hi = hi.max_of(p.clone());
    }
    let period = periods.last().cloned().expect("want ≥ 2");
    let floor = period.abs() * &R::epsilon(prec) * &R::from_f64(16.0, prec);
    let spread = (hi - &lo).max_of(floor);
    Ok(PeriodResult {
        period,
        error_estimate: spread,
        periods,
        closing_times,
        q_at_closing: q_close,
        crossings_per_period: crossings_per_period.max(1),
        stats: stepper.stats(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Model, Params, QColumns, QuatForm};
    use crate::integrate::dop853::{Dop853, Dop853Options};
    use crate::swimmer::Swimmer;

    /// With P = 0 the motion is Q₀ R₃(a t): period 2π/a exactly.
    #[test]
    fn pure_rotation_has_period_two_pi_over_a() {
        let m = Model::new(Mat3::zeros(53), Params::new(0.5, 0.7).unwrap());
        let form = QColumns(m);
        let y0 = form.state(&0.0, &Mat3::identity(53));
        let mut s = Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(1e-12)).unwrap();
        let r = find_period(&mut s, &form, &PeriodOptions { transient: 1.0, periods: 3, max_time: 100.0 }, &Limits::default())
            .unwrap();
        let exact = 2.0 * std::f64::consts::PI / 0.5;
        assert!((r.period - exact).abs() < 1e-9, "{} vs {exact}", r.period);
        assert!(r.error_estimate < 1e-8);
    }

    /// A symmetric quaternion cycle: the SO(3) period, not twice it.
    #[test]
    fn quaternion_double_cover_does_not_double_the_period() {
        let m = Model::new(Mat3::zeros(53), Params::new(0.5, 0.7).unwrap());
        let form = QuatForm { model: m, corrected: true };
        let y0 = form.state(&0.0, &Mat3::identity(53));
        let mut s = Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(1e-12)).unwrap();
        let r = find_period(&mut s, &form, &PeriodOptions { transient: 1.0, periods: 2, max_time: 100.0 }, &Limits::default())
            .unwrap();
        assert!((r.period - 4.0 * std::f64::consts::PI).abs() < 1e-9, "{}", r.period);
    }

    #[test]
    fn relative_equilibrium_is_reported_not_timed() {
        // ψ inside (π/2 − ι, π/2 + ι) at small a: the motion settles on a
        // relative equilibrium (section 3)
        let sw = Swimmer::paper_helix();
        let m = Model::new(sw.d.p.clone(), Params::new(1e-3, 1.5).unwrap());
        let form = QColumns(m);
        let y0 = form.state(&0.0, &Mat3::identity(53));
        let mut s = Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(1e-10)).unwrap();
        let e = find_period(&mut s, &form, &PeriodOptions { transient: 3000.0, periods: 2, max_time: 1e5 }, &Limits::default());
        assert!(matches!(e, Err(IntegrationError::NoPeriod(_))), "{e:?}");
    }
}
