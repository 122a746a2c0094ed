//! An adaptive Taylor-series integrator of arbitrary order, generic over
//! [`Real`] (f64 or MPFR at any precision).
//!
//! The normalised Taylor coefficients x⁽ᵏ⁾ = x^{(k)}(t₀)/k! of the solution
//! are computed by the automatic-differentiation recurrences of the system
//! ([`TaylorSystem`]), Cauchy products of already known coefficients, into
//! storage allocated once: the step loop allocates nothing.
//!
//! * **Order** from the tolerance ε by Jorba's rule, as heyoka does:
//!   p = ⌈−ln ε / 2⌉ + 1.
//! * **Step** from the last two coefficients (Jorba & Zou 2005; the rule of
//!   TaylorIntegration.jl): with ε̃ = ε·max(1, ‖x⁽⁰⁾‖∞),
//!   h = safety · min_{k ∈ {p−1, p}} (ε̃ / ‖x⁽ᵏ⁾‖∞)^{1/k}, safety = 0.9.
//! * **Dense output** is the step polynomial itself, evaluated by Horner's
//!   rule; its derivative likewise. Events are located on it by
//!   [`super::events`], at the working precision.
//! * **Time** is kept at the working precision, so long runs at 256 bits do
//!   not lose digits to an f64 clock, and each step advances the state by
//!   exactly the step the clock takes, (t + h) − t, so that the rounding of
//!   t + h (an ulp of t, large against an ulp of h late in a long run) does
//!   not accumulate as a phase error.
//!
//! References: À. Jorba, M. Zou, "A software package for the numerical
//! integration of ODEs by means of high-order Taylor methods", Exp. Math. 14
//! (2005) 99–117; F. Biscani, D. Izzo, "Revisiting high-order Taylor methods
//! for astrodynamics and celestial mechanics", MNRAS 504 (2021) 2614–2628.

use super::{Stats, Stepper};
use crate::error::IntegrationError;
use crate::real::{Mpfr, Real};

/// |x| as (m, e) with |x| = m·2^e, for comparisons and one logarithm: for
/// MPFR m ∈ [0.5, 1) and e the binary exponent (any exponent survives), for
/// f64 (|x|, 0). Zero is (0, i64::MIN), below everything.
fn magnitude<R: Real>(x: &R) -> (f64, i64) {
    let any = x as &dyn std::any::Any;
    let (m, e) = if let Some(v) = any.downcast_ref::<f64>() {
        (v.abs(), 0)
    } else if let Some(v) = any.downcast_ref::<Mpfr>() {
        let (m, e) = v.0.to_f64_exp();
        (m.abs(), i64::from(e))
    } else {
        (x.abs().to_f64(), 0)
    };
    if m > 0.0 { (m, e) } else { (0.0, i64::MIN) }
}

/// ln of the largest |x| (−∞ if all vanish), with one logarithm.
fn ln_max_abs<'a, R: Real>(xs: impl Iterator<Item = &'a R>) -> f64 {
    let mut best = (0.0, i64::MIN);
    for x in xs {
        let (m, e) = magnitude(x);
        if e > best.1 || (e == best.1 && m > best.0) {
            best = (m, e);
        }
    }
    if best.1 == i64::MIN { f64::NEG_INFINITY } else { best.0.ln() + best.1 as f64 * std::f64::consts::LN_2 }
}

/// ln |x| in f64 (−∞ for 0), at any exponent.
#[cfg(test)]
fn ln_abs<R: Real>(x: &R) -> f64 {
    ln_max_abs(std::iter::once(x))
}

/// A system whose Taylor coefficients can be computed by recurrences.
pub trait TaylorSystem<R: Real>: Sync {
    /// Dimension.
    fn dim(&self) -> usize;
    /// Scratch values the recurrence needs for a given order.
    fn scratch_len(&self, order: usize) -> usize;
    /// With x⁽⁰⁾ in `c[i·(order+1)]`, fills `c[i·(order+1) + k]` for
    /// k = 1 … order. `scratch` has [`TaylorSystem::scratch_len`] values at the
    /// working precision.
    fn taylor_coefficients(&self, t0: &R, order: usize, c: &mut [R], scratch: &mut [R]);
}

/// Options of [`Taylor`].
#[derive(Clone, Debug, PartialEq)]
pub struct TaylorOptions {
    /// ln ε of the tolerance ε (absolute for |x| ≤ 1, relative above); kept as
    /// a logarithm so that 2⁻⁴⁰⁹⁶ is representable.
    pub ln_tol: f64,
    /// Order; `None` for Jorba's rule.
    pub order: Option<usize>,
    /// Safety factor on the step, in (0, 1] (checked by [`Taylor::new`]).
    pub safety: f64,
    /// Largest step.
    pub h_max: f64,
}

impl TaylorOptions {
    /// Tolerance `tol`, order by Jorba's rule.
    pub fn with_tol(tol: f64) -> Self {
        TaylorOptions { ln_tol: tol.ln(), order: None, safety: 0.9, h_max: f64::INFINITY }
    }
    /// The tolerance that matches a precision: ε = 64 · 2^(−bits), the
    /// round-off of a few dozen operations.
    pub fn for_precision(bits: u32) -> Self {
        TaylorOptions {
            ln_tol: (6.0 - f64::from(bits)) * std::f64::consts::LN_2,
            order: None,
            safety: 0.9,
            h_max: f64::INFINITY,
        }
    }
    /// The tolerance ε as f64 (0 when it underflows).
    pub fn tol(&self) -> f64 {
        self.ln_tol.exp()
    }
    /// The order Jorba's rule gives for `tol`.
    pub fn jorba_order(tol: f64) -> usize {
        Self::jorba_order_ln(tol.ln())
    }
    /// Jorba's rule from ln ε.
    pub fn jorba_order_ln(ln_tol: f64) -> usize {
        ((-ln_tol / 2.0).ceil() as usize + 1).max(2)
    }
}

/// The Taylor stepper.
pub struct Taylor<R: Real, S: TaylorSystem<R>> {
    sys: S,
    n: usize,
    order: usize,
    opts: TaylorOptions,
    t: R,
    t_prev: R,
    y: Vec<R>,
    /// Coefficients of the last step, `c[i·(order+1) + k]`.
    coeffs: Vec<R>,
    /// The coefficients rounded to f64 for [`Stepper::dense_f64`], and the
    /// step (accepted-step count) they belong to.
    coeffs64: std::cell::RefCell<(u64, Vec<f64>)>,
    scratch: Vec<R>,
    h_last: R,
    stats: Stats,
    prec: u32,
}

impl<R: Real, S: TaylorSystem<R>> Taylor<R, S> {
    /// Starts at (t0, y0); precision is that of `y0`.
    pub fn new(sys: S, t0: R, y0: &[R], opts: TaylorOptions) -> Result<Self, IntegrationError> {
        let n = sys.dim();
        if y0.len() != n {
            return Err(IntegrationError::InitialState(format!(
                "state has {} components, the system {}",
                y0.len(),
                n
            )));
        }
        if !y0.iter().all(Real::is_finite) || !t0.is_finite() {
            return Err(IntegrationError::InitialState("non-finite initial state".into()));
        }
        if !(opts.ln_tol < 0.0 && opts.ln_tol.is_finite()) {
            return Err(IntegrationError::InitialState(format!("tolerance e^{} must lie in (0, 1)", opts.ln_tol)));
        }
        if !(opts.safety > 0.0 && opts.safety <= 1.0) {
            return Err(IntegrationError::InitialState(format!("safety factor {} must lie in (0, 1]", opts.safety)));
        }
        if opts.h_max.is_nan() || opts.h_max <= 0.0 {
            return Err(IntegrationError::InitialState(format!("largest step {} must be positive", opts.h_max)));
        }
        let prec = y0.first().map_or(t0.prec(), Real::prec);
        // The smallest tolerance a p-bit Taylor step can meet: 4 units of
        // 2^(−p) (the magswim ladder asks 64·2^(−p) in MPFR and 1e-15 ≈
        // 4.5·2^(−52) in f64). Below it the step-size rule only shrinks the
        // step without reducing the error.
        let ln_floor = (2.0 - f64::from(prec)) * std::f64::consts::LN_2;
        if opts.ln_tol < ln_floor {
            let log10 = |ln: f64| ln / std::f64::consts::LN_10;
            return Err(IntegrationError::ToleranceBelowPrecision {
                tol_log10: log10(opts.ln_tol),
                bits: prec,
                floor_log10: log10(ln_floor),
            });
        }
        let order = opts.order.unwrap_or_else(|| TaylorOptions::jorba_order_ln(opts.ln_tol)).max(2);
        let zero = R::from_f64(0.0, prec);
        let coeffs = vec![zero.clone(); n * (order + 1)];
        let scratch = vec![zero.clone(); sys.scratch_len(order)];
        let t0 = R::from_f64(0.0, prec) + &t0;
        Ok(Taylor {
            sys,
            n,
            order,
            t_prev: t0.clone(),
            t: t0,
            y: y0.to_vec(),
            coeffs,
            coeffs64: std::cell::RefCell::new((u64::MAX, Vec::new())),
            scratch,
            h_last: zero.clone(),
            opts,
            stats: Stats::default(),
            prec,
        })
    }

    /// Order of the method.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Jorba–Zou step from the last two coefficients. The norms enter only
    /// through their logarithms, taken in f64 from the value's f64 mantissa
    /// and binary exponent (no MPFR `ln`/`exp`, and no f64 underflow at any
    /// precision): the step needs a few digits, not the working precision.
    fn step_size(&self) -> R {
        let p = self.order;
        let norm_ln = |k: usize| ln_max_abs((0..self.n).map(|i| &self.coeffs[i * (p + 1) + k]));
        // ε̃ = ε·max(1, ‖x⁽⁰⁾‖∞)
        let ln_eps = self.opts.ln_tol + norm_ln(0).max(0.0);
        let mut ln_h = f64::INFINITY;
        for k in [p - 1, p] {
            let m = norm_ln(k);
            if m > f64::NEG_INFINITY {
                ln_h = ln_h.min((ln_eps - m) / k as f64);
            }
        }
        // all coefficients zero: the solution is a constant polynomial
        if ln_h == f64::INFINITY {
            return R::from_f64(self.opts.h_max.min(1e3) * self.opts.safety, self.prec).min_of(R::from_f64(self.opts.h_max, self.prec));
        }
        let ln_h = ln_h + self.opts.safety.ln();
        let h = if ln_h.abs() < 700.0 { R::from_f64(ln_h.exp(), self.prec) } else { R::from_f64(ln_h, self.prec).exp() };
        h.min_of(R::from_f64(self.opts.h_max, self.prec))
    }

    fn horner(&self, tau: &R, out: &mut [R]) {
        let p = self.order;
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            let c = &self.coeffs[i * (p + 1)..(i + 1) * (p + 1)];
            o.set(&c[p]);
            for k in (0..p).rev() {
                *o *= tau;
                *o += &c[k];
            }
        }
    }
}

impl<R: Real, S: TaylorSystem<R>> Stepper<R> for Taylor<R, S> {
    fn t(&self) -> &R {
        &self.t
    }
    fn y(&self) -> &[R] {
        &self.y
    }
    fn t_prev(&self) -> &R {
        &self.t_prev
    }
    fn tolerance(&self) -> f64 {
        self.opts.tol()
    }
    fn stats(&self) -> Stats {
        self.stats
    }

    fn step(&mut self, t_end: &R) -> Result<(), IntegrationError> {
        let p = self.order;
        let span = t_end.clone() - &self.t;
        let zero = span.zero_like();
        if span == zero {
            return Ok(());
        }
        for i in 0..self.n {
            self.coeffs[i * (p + 1)].set(&self.y[i]);
        }
        self.sys.taylor_coefficients(&self.t, p, &mut self.coeffs, &mut self.scratch);
        self.stats.rhs_evaluations += 1;
        let mut h = self.step_size();
        if !h.is_finite() || h <= zero {
            return Err(IntegrationError::NonFinite { t: self.t.to_f64() });
        }
        let eps_t = self.t.abs() * &R::epsilon(self.prec);
        if h <= eps_t {
            return Err(IntegrationError::StepSizeUnderflow {
                t: self.t.to_f64(),
                h: h.to_f64(),
                tol: self.opts.tol(),
            });
        }
        let forward = span > zero;
        let last = h >= span.abs();
        if last {
            h = span.abs();
        }
        let h_signed = if forward { h } else { -h };
        // the step the clock takes: t_new − t is h up to the rounding of
        // t + h (an ulp of t, which at t ≫ h is far more than an ulp of h);
        // the state is advanced by exactly that step
        let t_new = if last { t_end.clone() } else { self.t.clone() + &h_signed };
        let h_signed = t_new.clone() - &self.t;
        let mut y_new = std::mem::take(&mut self.y);
        self.horner(&h_signed, &mut y_new);
        if !y_new.iter().all(Real::is_finite) {
            self.y = y_new;
            return Err(IntegrationError::NonFinite { t: self.t.to_f64() });
        }
        self.y = y_new;
        self.t_prev.set(&self.t);
        self.t = t_new;
        self.h_last = h_signed;
        self.stats.accepted_steps += 1;
        Ok(())
    }

    fn dense(&self, t: &R, out: &mut [R]) {
        let tau = t.clone() - &self.t_prev;
        self.horner(&tau, out);
    }

    fn start_f64(&self, out: &mut [f64]) -> bool {
        // the zeroth coefficient of each component's series is its value at t_prev
        let p = self.order;
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            *o = self.coeffs[i * (p + 1)].to_f64();
        }
        true
    }
    fn dense_f64(&self, tau: f64, out: &mut [f64]) -> bool {
        let p = self.order;
        let mut cache = self.coeffs64.borrow_mut();
        let step = self.stats.accepted_steps;
        if cache.0 != step {
            cache.1.clear();
            cache.1.extend(self.coeffs.iter().map(Real::to_f64));
            cache.0 = step;
        }
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            let c = &cache.1[i * (p + 1)..(i + 1) * (p + 1)];
            let mut v = c[p];
            for k in (0..p).rev() {
                v = v * tau + c[k];
            }
            *o = v;
        }
        true
    }

    fn dense_derivative(&self, t: &R, out: &mut [R]) {
        let p = self.order;
        let tau = t.clone() - &self.t_prev;
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            let c = &self.coeffs[i * (p + 1)..(i + 1) * (p + 1)];
            o.set(&c[p]);
            o.mul_i32(p as i32);
            for k in (1..p).rev() {
                *o *= &tau;
                let mut term = c[k].clone();
                term.mul_i32(k as i32);
                *o += &term;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{Limits, integrate_to};
    use crate::real::Mpfr;

    /// Logistic equation x' = x(1 − x), x(0) = ½: x = 1/(1 + e^{−t}).
    /// Recurrence: x⁽ᵏ⁺¹⁾ = (x⁽ᵏ⁾ − Σⱼ x⁽ʲ⁾x⁽ᵏ⁻ʲ⁾)/(k+1).
    struct Logistic;
    impl<R: Real> TaylorSystem<R> for Logistic {
        fn dim(&self) -> usize {
            1
        }
        fn scratch_len(&self, _order: usize) -> usize {
            1
        }
        fn taylor_coefficients(&self, _t0: &R, order: usize, c: &mut [R], s: &mut [R]) {
            for k in 0..order {
                s[0].set(&c[k]);
                for j in 0..=k {
                    let (a, b) = (c[j].clone(), c[k - j].clone());
                    s[0].sub_mul(&a, &b);
                }
                s[0].div_u32(k as u32 + 1);
                c[k + 1].set(&s[0]);
            }
        }
    }

    #[test]
    fn logarithms_of_norms_survive_any_exponent() {
        let tiny = Mpfr(rug::Float::with_val(128, 3) >> 5000u32);
        let huge = Mpfr(rug::Float::with_val(128, -3) << 5000u32);
        let l3 = 3f64.ln();
        let ln2 = std::f64::consts::LN_2;
        assert!((ln_abs(&tiny) - (l3 - 5000.0 * ln2)).abs() < 1e-9);
        assert!((ln_abs(&huge) - (l3 + 5000.0 * ln2)).abs() < 1e-9);
        let l0 = ln_abs(&Mpfr::from_f64(0.0, 128));
        assert!(l0.is_infinite() && l0 < 0.0);
        assert!((ln_abs(&-0.25f64) + 4f64.ln()).abs() < 1e-15);
    }

    #[test]
    fn bad_safety_and_largest_step_are_typed_errors() {
        for (safety, h_max) in [(0.0, 1.0), (1.5, 1.0), (f64::NAN, 1.0), (0.9, 0.0), (0.9, f64::NAN)] {
            let opts = TaylorOptions { safety, h_max, ..TaylorOptions::with_tol(1e-10) };
            let e = Taylor::new(Logistic, 0.0, &[0.5], opts).err();
            assert!(matches!(e, Some(IntegrationError::InitialState(_))), "safety {safety}, h_max {h_max}");
        }
    }

    #[test]
    fn jorba_order_rule() {
        assert_eq!(TaylorOptions::jorba_order(1e-12), 15);
        assert_eq!(TaylorOptions::jorba_order(1e-16), 20);
    }

    #[test]
    fn logistic_to_sixty_digits() {
        let prec = 256;
        let tol = 1e-66;
        let y0 = [Mpfr::parse_decimal("0.5", prec).unwrap()];
        let mut s = Taylor::new(Logistic, Mpfr::from_f64(0.0, prec), &y0, TaylorOptions::with_tol(tol)).unwrap();
        let t_end = Mpfr::from_f64(10.0, prec);
        integrate_to(&mut s, &t_end, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        let one = Mpfr::from_f64(1.0, prec);
        let exact = one.clone() / &(one + &Real::exp(&(-t_end)));
        let err = (s.y()[0].clone() - &exact).abs().to_f64();
        assert!(err < 1e-60, "error {err:e}");
    }

    #[test]
    fn f64_logistic_and_dense_output() {
        let mut s = Taylor::new(Logistic, 0.0, &[0.5], TaylorOptions::with_tol(1e-15)).unwrap();
        let mut worst: f64 = 0.0;
        integrate_to(&mut s, &8.0, &Limits::default(), |st| {
            let (t0, t1) = (*st.t_prev(), *st.t());
            let mut y = [0.0];
            let mut dy = [0.0];
            for k in 0..=8 {
                let t = t0 + (t1 - t0) * f64::from(k) / 8.0;
                st.dense(&t, &mut y);
                st.dense_derivative(&t, &mut dy);
                let ex = 1.0 / (1.0 + (-t).exp());
                worst = worst.max((y[0] - ex).abs()).max((dy[0] - ex * (1.0 - ex)).abs());
            }
            std::ops::ControlFlow::Continue(())
        })
        .unwrap();
        assert!(worst < 1e-13, "worst {worst:e}");
    }
}
