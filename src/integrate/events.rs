//! Event location on the dense output, generic over [`Real`]: the same code
//! serves DOP853 in f64 and the Taylor integrator at any MPFR precision.
//!
//! After each accepted step the event function g is evaluated at the step
//! end and at [`EventWatcher::samples`] equally spaced interior points of the
//! step on the dense output (default [`DEFAULT_SAMPLES`]), so that a pair of
//! crossings inside one long step (a Taylor step at high precision can span
//! a good part of a period) is not hidden by equal signs at the two ends. The
//! first sub-interval with a sign change in the requested direction brackets
//! a root, which is then found by Newton's method on g(dense(t)) with the derivative
//! g'(t) = ∇g · dense'(t), safeguarded by bisection so that it never leaves
//! the bracket. The located time is accurate to a few units of the working
//! precision relative to the step length.

use super::Stepper;
use crate::real::Real;

/// Which sign changes count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// g goes from negative to positive.
    Rising,
    /// g goes from positive to negative.
    Falling,
    /// Either.
    Either,
}

/// A scalar function of the state whose zeros are events.
pub trait EventFn<R: Real> {
    /// g(t, y).
    fn value(&self, t: &R, y: &[R]) -> R;
    /// dg/dt along the solution, given y and y'.
    fn derivative(&self, t: &R, y: &[R], dy: &[R]) -> R;
}

/// A located event.
#[derive(Clone, Debug, PartialEq)]
pub struct Crossing<R> {
    /// Time of the zero.
    pub t: R,
    /// State there (dense output).
    pub y: Vec<R>,
    /// Newton/bisection iterations used.
    pub iterations: u32,
}

/// Interior sample points per step at which g is evaluated besides the step
/// end: with 3, two crossings of a sinusoidal g are seen as long as the step
/// is shorter than about 0.8 of g's period (the endpoint test alone needs
/// less than half a period).
pub const DEFAULT_SAMPLES: usize = 3;

/// Watches an event function across steps.
pub struct EventWatcher<R: Real, E: EventFn<R>> {
    /// The event function.
    pub event: E,
    /// Direction filter.
    pub direction: Direction,
    /// Interior sample points per step (0: the step end only).
    pub samples: usize,
    last: Option<R>,
    /// The dense-output state at a sample point (kept: no allocation per step).
    scratch: Vec<R>,
}

impl<R: Real, E: EventFn<R>> EventWatcher<R, E> {
    /// New watcher; call [`EventWatcher::start`] with the initial state.
    pub fn new(event: E, direction: Direction) -> Self {
        EventWatcher { event, direction, samples: DEFAULT_SAMPLES, last: None, scratch: Vec::new() }
    }

    /// The same with `samples` interior points per step.
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }

    /// Records g at the initial state.
    pub fn start(&mut self, t: &R, y: &[R]) {
        self.last = Some(self.event.value(t, y));
    }

    /// After an accepted step: the first crossing inside it in the requested
    /// direction, if any (at most one per step: a second crossing later in
    /// the same step is not reported).
    pub fn check<S: Stepper<R> + ?Sized>(&mut self, stepper: &S) -> Option<Crossing<R>> {
        let g1 = self.event.value(stepper.t(), stepper.y());
        let g0 = self.last.replace(g1.clone())?;
        let zero = g1.zero_like();
        let wanted = |ga: &R, gb: &R| {
            let rising = *ga < zero && *gb >= zero;
            let falling = *ga > zero && *gb <= zero;
            match self.direction {
                Direction::Rising => rising,
                Direction::Falling => falling,
                Direction::Either => rising || falling,
            }
        };
        let (t0, t1) = (stepper.t_prev().clone(), stepper.t().clone());
        let parts = self.samples + 1;
        let mut y = std::mem::take(&mut self.scratch);
        y.resize(stepper.y().len(), zero.clone());
        let (mut ta, mut ga) = (t0.clone(), g0);
        for k in 1..=parts {
            let (tb, gb) = if k == parts {
                (t1.clone(), g1.clone())
            } else {
                let mut tb = (t1.clone() - &t0) * &zero.like(k as f64);
                tb.div_u32(parts as u32);
                let tb = tb + &t0;
                stepper.dense(&tb, &mut y);
                let gb = self.event.value(&tb, &y);
                (tb, gb)
            };
            if wanted(&ga, &gb) {
                self.scratch = y;
                return Some(locate_in(stepper, &self.event, ta, tb, ga, gb));
            }
            ta = tb;
            ga = gb;
        }
        self.scratch = y;
        None
    }
}

/// Finds the zero of g(dense(t)) in the last step, given g at both ends with
/// opposite signs (or a zero at the right end).
pub fn locate<R: Real, S: Stepper<R> + ?Sized, E: EventFn<R>>(
    stepper: &S,
    event: &E,
    g0: R,
    g1: R,
) -> Crossing<R> {
    locate_in(stepper, event, stepper.t_prev().clone(), stepper.t().clone(), g0, g1)
}

/// Finds the zero of g(dense(t)) in [ta, tb] inside the last step, given g
/// at both ends with opposite signs (or a zero at tb).
pub fn locate_in<R: Real, S: Stepper<R> + ?Sized, E: EventFn<R>>(
    stepper: &S,
    event: &E,
    ta: R,
    tb: R,
    ga: R,
    gb: R,
) -> Crossing<R> {
    let n = stepper.y().len();
    let (mut ta, mut tb) = (ta, tb);
    let (mut ga, mut gb) = (ga, gb);
    let zero = ga.zero_like();
    let prec = ga.prec();
    let mut y = vec![zero.clone(); n];
    let mut dy = vec![zero.clone(); n];
    if gb == zero {
        stepper.dense(&tb, &mut y);
        return Crossing { t: tb, y, iterations: 0 };
    }
    let width0 = (tb.clone() - &ta).abs();
    let scale = tb.abs().max_of(width0.clone());
    let tol_t = scale * &R::epsilon(prec) * &zero.like(4.0);
    // regula falsi start
    let mut t = ta.clone() - ga.clone() * &(tb.clone() - &ta) / &(gb.clone() - &ga);
    let mut iterations = 0u32;
    for _ in 0..200 {
        iterations += 1;
        if !(t > ta.clone().min_of(tb.clone()) && t < ta.clone().max_of(tb.clone())) {
            t = (ta.clone() + &tb) / &zero.like(2.0);
        }
        stepper.dense(&t, &mut y);
        let g = event.value(&t, &y);
        if g == zero {
            break;
        }
        // shrink the bracket
        if (g < zero) == (ga < zero) {
            ta = t.clone();
            ga = g.clone();
        } else {
            tb = t.clone();
            gb = g.clone();
        }
        if (tb.clone() - &ta).abs() <= tol_t {
            break;
        }
        stepper.dense_derivative(&t, &mut dy);
        let dg = event.derivative(&t, &y, &dy);
        let newton = if dg != zero && dg.is_finite() { Some(t.clone() - g.clone() / &dg) } else { None };
        let lo = ta.clone().min_of(tb.clone());
        let hi = ta.clone().max_of(tb.clone());
        let next = match newton {
            Some(tn) if tn > lo && tn < hi => tn,
            _ => (ta.clone() + &tb) / &zero.like(2.0),
        };
        let step = (next.clone() - &t).abs();
        t = next;
        if step <= tol_t {
            stepper.dense(&t, &mut y);
            break;
        }
    }
    let _ = gb;
    Crossing { t, y, iterations }
}

/// An affine event g(y) = Σ cᵢ yᵢ + d (time-independent).
#[derive(Clone, Debug)]
pub struct LinearEvent<R> {
    /// Coefficients cᵢ.
    pub coefficients: Vec<R>,
    /// Offset d.
    pub offset: R,
}

impl<R: Real> EventFn<R> for LinearEvent<R> {
    fn value(&self, _t: &R, y: &[R]) -> R {
        let mut s = self.offset.clone();
        for (c, x) in self.coefficients.iter().zip(y) {
            s.add_mul(c, x);
        }
        s
    }
    fn derivative(&self, _t: &R, _y: &[R], dy: &[R]) -> R {
        let mut s = self.offset.zero_like();
        for (c, x) in self.coefficients.iter().zip(dy) {
            s.add_mul(c, x);
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::dop853::{Dop853, Dop853Options};
    use crate::integrate::{Limits, OdeSystem, integrate_to};

    /// Harmonic oscillator: y₀ = cos t crosses zero rising at t = 3π/2 + 2kπ.
    struct Osc;
    impl OdeSystem<f64> for Osc {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: &f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -y[0];
        }
    }

    #[test]
    fn event_times_are_located_to_near_machine_precision() {
        let mut s = Dop853::new(Osc, 0.0, &[1.0, 0.0], Dop853Options::with_tol(1e-13)).unwrap();
        let ev = LinearEvent { coefficients: vec![1.0, 0.0], offset: 0.0 };
        let mut w = EventWatcher::new(ev, Direction::Rising);
        w.start(&0.0, &[1.0, 0.0]);
        let mut found = Vec::new();
        integrate_to(&mut s, &20.0, &Limits::default(), |st| {
            if let Some(c) = w.check(st) {
                found.push(c.t);
            }
            std::ops::ControlFlow::Continue(())
        })
        .unwrap();
        let pi = std::f64::consts::PI;
        let exact = [1.5 * pi, 3.5 * pi, 5.5 * pi];
        assert_eq!(found.len(), exact.len());
        for (f, e) in found.iter().zip(exact) {
            assert!((f - e).abs() < 1e-11, "{f} vs {e}");
        }
    }

    /// A rising and a falling crossing inside one step: g = y₀ − 0.9 on the
    /// oscillator from y₀ = cos t, one Taylor step from t = −0.6 to 0.6
    /// (y₀ rises above 0.9 at −0.451 and falls back at 0.451). The ends
    /// have equal signs (order 40, so that the step reaches 0.6); the
    /// interior samples find the rising one, and the
    /// endpoint test alone (samples = 0) misses it, so the test can fail.
    #[test]
    fn a_crossing_pair_inside_one_step_is_found() {
        use crate::integrate::taylor::{Taylor, TaylorOptions, TaylorSystem};
        struct OscT;
        impl TaylorSystem<f64> for OscT {
            fn dim(&self) -> usize {
                2
            }
            fn scratch_len(&self, _order: usize) -> usize {
                0
            }
            fn taylor_coefficients(&self, _t: &f64, order: usize, c: &mut [f64], _s: &mut [f64]) {
                // component-major: c[i·(order+1) + k]
                let m = order + 1;
                for k in 0..order {
                    c[k + 1] = c[m + k] / (k + 1) as f64;
                    c[m + k + 1] = -c[k] / (k + 1) as f64;
                }
            }
        }
        let t0 = -0.6f64;
        let y0 = [t0.cos(), -t0.sin()];
        let ev = LinearEvent { coefficients: vec![1.0, 0.0], offset: -0.9 };
        for (samples, expect) in [(3usize, true), (0, false)] {
            let opts = TaylorOptions { h_max: 1.2, order: Some(40), ..TaylorOptions::with_tol(1e-15) };
            let mut s = Taylor::new(OscT, t0, &y0, opts).unwrap();
            let mut w = EventWatcher::new(ev.clone(), Direction::Rising).with_samples(samples);
            w.start(&t0, &y0);
            s.step(&0.6).unwrap();
            assert!((s.t() - 0.6).abs() < 1e-15, "one step to 0.6, reached {}", s.t());
            let c = w.check(&s);
            assert_eq!(c.is_some(), expect, "samples = {samples}");
            if let Some(c) = c {
                assert!((c.t + 0.9f64.acos()).abs() < 1e-12, "{} vs {}", c.t, -0.9f64.acos());
            }
        }
    }
}
