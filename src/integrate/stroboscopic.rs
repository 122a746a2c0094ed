//! Stroboscopic averaging of (sysQ) for large Mason numbers: the full
//! equation, integrated over many field periods at a cost independent of a.
//!
//! **The map.** (sysQ) is autonomous, and its fast part Q̇ = a \[Q e₃×\] Q
//! turns Q about its third axis with the field period T = 2π/a. At the
//! stroboscopic times t = kT the lab frame E = Q R₃(−at) equals Q, so the
//! sequence Xₖ = Φᵏ(X₀), Φ the time-T flow of (sysQ), is the lab-frame
//! attitude sampled once per field turn. Φ is close to the identity
//! (Φ(X) = X + O(T)).
//!
//! **Stroboscopic averaging** (M. P. Calvo, P. Chartier, A. Murua and
//! J. M. Sanz-Serna, *Numerical stroboscopic averaging for ODEs and DAEs*,
//! Appl. Numer. Math. 61 (2011) 1077–1095): there is a smooth autonomous
//! vector field F (the stroboscopically averaged field, a formal series in T)
//! whose time-T flow is Φ, so the Xₖ lie on one smooth trajectory X(t) of
//! Ẋ = F(X) at t = kT. F is never formed analytically: at any state X it is
//! the derivative at t = 0 of that trajectory, computed from the samples
//! X₋ₙ … Xₙ by the central difference of order 2n,
//!
//! F(X) ≈ Fₙ(X) = (1/T) Σₖ₌₁ⁿ dₖ (Φᵏ(X) − Φ⁻ᵏ(X)),
//! d = (1/2) (n = 1), (2/3, −1/12) (n = 2), (3/4, −3/20, 1/60) (n = 3),
//!
//! with error O(T²ⁿ X⁽²ⁿ⁺¹⁾): the derivatives of the smooth trajectory are
//! those of the slow motion (rates O(1), independent of a), so the error is
//! O(a⁻²ⁿ). The micro-integrations Φ^{±k}(X) are full integrations of
//! (sysQ) over k field turns, forward and backward, by any rung of
//! [`crate::sim::LADDER`] (DOP853 or Taylor in f64, Taylor in MPFR).
//!
//! The macro-integration is Dormand–Prince 5(4) on Ẋ = Fₙ(X) with its
//! embedded error control, from t = 0 to an integer number N of field
//! periods (the last macro step is cut to land on NT exactly). Each macro
//! step costs 6 evaluations of Fₙ (first same as last), i.e. 12n field turns
//! of micro-integration, whatever a is; the macro steps follow the slow
//! motion (the relaxation of the attitude onto its slow manifold, rate
//! O(1)), so their number is also independent of a.
//!
//! **Error estimate** (the quantity [`StroboscopicResult::error_estimate`]):
//! the sum of the embedded estimates of the accepted macro steps (the error
//! of the fourth-order solution, an upper estimate for the fifth-order one
//! kept), plus NT times the largest |Fₙ − Fₙ₋₁| met (the error of the
//! stencil of order 2n − 2, an upper estimate for the one used; the micro
//! error, amplified by Σ|dₖ|·2/T, is inside this difference). The
//! multi-revolution composition methods of P. Chartier, J. Makazaga,
//! A. Murua and G. Vilmart (*Multi-revolution composition methods for
//! highly oscillatory differential equations*, Numer. Math. 128 (2014)
//! 167–192) rest on the same map Φ and the same smooth interpolating
//! trajectory; averaging was chosen here because its macro-integrator is an
//! ordinary adaptive Runge–Kutta method with standard error control.
//!
//! It integrates the full (sysQ), never the paper's averaged or guiding
//! system, so it stays an independent measurement of the high-a claims.
//! Validation against direct integration: `tests/multiscale.rs` and
//! `derivations/multiscale-integration.md`.

use crate::dynamics::{Form, Model, QColumns};
use crate::error::IntegrationError;
use crate::integrate::{Limits, integrate_to};
use crate::linalg::Mat3;
use crate::sim::{Accuracy, SimReal};

/// How to average.
#[derive(Clone, Debug, PartialEq)]
pub struct StroboscopicOptions {
    /// The micro-integrator of the field turns.
    pub micro: Accuracy,
    /// n: the stencil X₋ₙ … Xₙ, of order 2n (1 ≤ n ≤ 3).
    pub half_stencil: usize,
    /// Local tolerance of the macro steps (max-abs over Q e₁, Q e₃).
    pub macro_tol: f64,
    /// Most macro steps (accepted + rejected).
    pub max_macro_steps: usize,
}

impl StroboscopicOptions {
    /// n = 3, micro-integration by `micro`, macro tolerance `macro_tol`.
    pub fn new(micro: Accuracy, macro_tol: f64) -> Self {
        StroboscopicOptions { micro, half_stencil: 3, macro_tol, max_macro_steps: 10_000 }
    }
}

/// What [`advance`] returns.
#[derive(Clone, Debug)]
pub struct StroboscopicResult<R> {
    /// Q at t = NT (= the lab frame E there).
    pub q: Mat3<R>,
    /// The time NT reached.
    pub t: R,
    /// N.
    pub periods: u64,
    /// Accepted macro steps.
    pub macro_steps: usize,
    /// Rejected macro steps.
    pub rejected: usize,
    /// Evaluations of the averaged field Fₙ.
    pub field_evaluations: usize,
    /// Field turns integrated by the micro-integrator.
    pub micro_periods: u64,
    /// The error estimate of the state (module docs), max-abs.
    pub error_estimate: f64,
    /// The largest |Fₙ − Fₙ₋₁| (the stencil part of the estimate).
    pub stencil_error: f64,
}

/// Central-difference weights dₖ·(denominator) for the half stencil n, and
/// the denominator.
fn weights(n: usize) -> (&'static [i64], i64) {
    match n {
        1 => (&[1], 2),
        2 => (&[8, -1], 12),
        _ => (&[45, -9, 1], 60),
    }
}

/// The averaged field of (sysQ) at one state (the engine of [`advance`]).
pub struct AveragedField<'a, R: SimReal> {
    form: QColumns<R>,
    period: R,
    opts: &'a StroboscopicOptions,
    limits: &'a Limits,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Largest |Fₙ − Fₙ₋₁| so far.
    pub stencil_error: f64,
}

impl<'a, R: SimReal> AveragedField<'a, R> {
    /// For `model`, with the micro-integrator and stencil of `opts`.
    pub fn new(model: &Model<R>, opts: &'a StroboscopicOptions, limits: &'a Limits) -> Self {
        let a = model.params.a.clone();
        let period = R::pi(a.prec()) * &a.like(2.0) / &a;
        AveragedField { form: QColumns(model.clone()), period, opts, limits, evaluations: 0, stencil_error: 0.0 }
    }
    /// The field period T = 2π/a at the working precision.
    pub fn period(&self) -> &R {
        &self.period
    }
    /// Φᵏ(y) for k = 1 … n in direction `sign` (±1).
    fn strobes(&self, y: &[R], sign: i64, n: usize) -> Result<Vec<Vec<R>>, IntegrationError> {
        let zero = self.period.zero_like();
        let mut st = R::stepper(&self.form, zero.clone(), y, self.opts.micro)?;
        let mut out = Vec::with_capacity(n);
        for k in 1..=n {
            let t_k = self.period.clone() * &zero.like((sign * k as i64) as f64);
            integrate_to(&mut *st, &t_k, self.limits, |_| std::ops::ControlFlow::Continue(()))?;
            out.push(st.y().to_vec());
        }
        Ok(out)
    }
    /// Fₙ(y) (the stencil of `opts`), and |Fₙ − Fₙ₋₁| (max-abs; 0 for n = 1).
    pub fn eval(&mut self, y: &[R]) -> Result<(Vec<R>, f64), IntegrationError> {
        let n = self.opts.half_stencil.clamp(1, 3);
        let fwd = self.strobes(y, 1, n)?;
        let bwd = self.strobes(y, -1, n)?;
        self.evaluations += 1;
        let zero = self.period.zero_like();
        let stencil = |m: usize| -> Vec<R> {
            let (w, den) = weights(m);
            let scale = zero.like(1.0) / &(self.period.clone() * &zero.like(den as f64));
            (0..y.len())
                .map(|i| {
                    let mut s = zero.clone();
                    for (k, &wk) in w.iter().enumerate() {
                        let diff = fwd[k][i].clone() - &bwd[k][i];
                        s += &(diff * &zero.like(wk as f64));
                    }
                    s * &scale
                })
                .collect()
        };
        let f = stencil(n);
        let est = if n > 1 {
            let g = stencil(n - 1);
            f.iter().zip(&g).map(|(x, y)| (x.clone() - y).abs().to_f64()).fold(0.0, f64::max)
        } else {
            0.0
        };
        if !est.is_finite() || f.iter().any(|v| !v.is_finite()) {
            return Err(IntegrationError::NonFinite { t: 0.0 });
        }
        self.stencil_error = self.stencil_error.max(est);
        Ok((f, est))
    }
}

/// Dormand–Prince 5(4): the nodes' matrix (rows 2–7), as rationals.
const DP_A: [&[(i64, i64)]; 6] = [
    &[(1, 5)],
    &[(3, 40), (9, 40)],
    &[(44, 45), (-56, 15), (32, 9)],
    &[(19372, 6561), (-25360, 2187), (64448, 6561), (-212, 729)],
    &[(9017, 3168), (-355, 33), (46732, 5247), (49, 176), (-5103, 18656)],
    &[(35, 384), (0, 1), (500, 1113), (125, 192), (-2187, 6784), (11, 84)],
];
/// b − b̂ of Dormand–Prince 5(4) (the error weights; b is the last row of
/// [`DP_A`], first same as last).
const DP_E: [(i64, i64); 7] = [(71, 57600), (0, 1), (-71, 16695), (71, 1920), (-17253, 339200), (22, 525), (-1, 40)];

/// Largest max-abs of a stage state (whose columns are unit vectors on
/// SO(3)) before the step is rejected unintegrated.
const MAX_STAGE_NORM: f64 = 1.5;

/// Advances Q from t = 0 by `periods` field turns by stroboscopic averaging
/// (module docs). The estimate of the error of the result is in the result.
pub fn advance<R: SimReal>(
    model: &Model<R>,
    q0: &Mat3<R>,
    periods: u64,
    opts: &StroboscopicOptions,
    limits: &Limits,
) -> Result<StroboscopicResult<R>, IntegrationError> {
    if !(opts.macro_tol > 0.0 && opts.macro_tol.is_finite()) {
        return Err(IntegrationError::InitialState(format!("macro tolerance {} is not positive", opts.macro_tol)));
    }
    if !(1..=3).contains(&opts.half_stencil) {
        return Err(IntegrationError::InitialState(format!("half stencil {} outside 1…3", opts.half_stencil)));
    }
    let start = std::time::Instant::now();
    let mut field = AveragedField::new(model, opts, limits);
    let prec = q0.prec();
    let zero = R::from_f64(0.0, prec);
    let r = |(p, q): (i64, i64)| R::from_i64(p, prec) / &R::from_i64(q, prec);
    let a_coef: Vec<Vec<R>> = DP_A.iter().map(|row| row.iter().map(|&x| r(x)).collect()).collect();
    let e_coef: Vec<R> = DP_E.iter().map(|&x| r(x)).collect();
    let t_end = field.period().clone() * &R::from_f64(periods as f64, prec);
    let mut y = field.form.state(&zero, q0);
    let dim = y.len();
    let mut t = zero.clone();
    let (mut k1, _) = field.eval(&y)?;
    // first step (Hairer, Nørsett & Wanner, Solving ODEs I, II.4): from ‖F‖
    // and a difference estimate of its derivative along the flow
    let t_end64 = t_end.to_f64();
    let norm = |v: &[R]| v.iter().map(|x| x.abs().to_f64()).fold(0.0, f64::max);
    let (d0, d1) = (norm(&y), norm(&k1));
    let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    let h0 = h0.min(t_end64);
    let y1: Vec<R> = y.iter().zip(&k1).map(|(yi, fi)| yi.clone() + &(fi.clone() * &R::from_f64(h0, prec))).collect();
    let (f1, _) = field.eval(&y1)?;
    let d2 = f1.iter().zip(&k1).map(|(a, b)| (a.clone() - b).abs().to_f64()).fold(0.0, f64::max) / h0;
    let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(0.2) };
    let mut h = (100.0 * h0).min(h1).min(t_end64);
    let (mut accepted, mut rejected) = (0usize, 0usize);
    let mut err_sum = 0.0f64;
    while t < t_end {
        if accepted + rejected >= opts.max_macro_steps {
            return Err(IntegrationError::MaxSteps { max_steps: opts.max_macro_steps, t_reached: t.to_f64(), t_end: t_end64 });
        }
        if let Some(s) = limits.timeout_seconds
            && start.elapsed().as_secs_f64() > s
        {
            return Err(IntegrationError::Timeout { seconds: s, t_reached: t.to_f64() });
        }
        let remaining = t_end.clone() - &t;
        let last = h >= remaining.to_f64() * (1.0 - 1e-12);
        let hr = if last { remaining.clone() } else { R::from_f64(h, prec) };
        let mut ks: Vec<Vec<R>> = vec![k1.clone()];
        let mut y_new = y.clone();
        let mut off_manifold = false;
        for row in &a_coef {
            let mut ys = y.clone();
            for (i, yi) in ys.iter_mut().enumerate() {
                let mut s = zero.clone();
                for (aj, kj) in row.iter().zip(&ks) {
                    s.add_mul(aj, &kj[i]);
                }
                *yi += &(s * &hr);
            }
            if ks.len() == 6 {
                y_new = ys.clone();
            }
            // a stage far from SO(3) (unit columns) means a step far too
            // long: reject it without integrating that state (its rates grow
            // with its size, and so would the micro-integration's cost)
            if norm(&ys) > MAX_STAGE_NORM {
                off_manifold = true;
                break;
            }
            let (k, _) = field.eval(&ys)?;
            ks.push(k);
        }
        if off_manifold {
            rejected += 1;
            h = 0.2 * hr.to_f64();
            continue;
        }
        let err = (0..dim)
            .map(|i| {
                let mut s = zero.clone();
                for (ej, kj) in e_coef.iter().zip(&ks) {
                    s.add_mul(ej, &kj[i]);
                }
                (s * &hr).abs().to_f64()
            })
            .fold(0.0, f64::max);
        if !err.is_finite() {
            return Err(IntegrationError::NonFinite { t: t.to_f64() });
        }
        let hf = hr.to_f64();
        let fac = if err > 0.0 { (0.9 * (opts.macro_tol / err).powf(0.2)).clamp(0.2, 5.0) } else { 5.0 };
        if err <= opts.macro_tol {
            accepted += 1;
            err_sum += err;
            t = if last { t_end.clone() } else { t + &hr };
            y = y_new;
            k1 = ks.pop().expect("seven stages");
            h = hf * fac;
        } else {
            rejected += 1;
            h = hf * fac.min(1.0);
            if h < 1e-300 {
                return Err(IntegrationError::StepSizeUnderflow { t: t.to_f64(), h, tol: opts.macro_tol });
            }
        }
    }
    let q = field.form.rotation(&t, &y);
    let stencil_error = field.stencil_error;
    let n = opts.half_stencil as u64;
    Ok(StroboscopicResult {
        q,
        t,
        periods,
        macro_steps: accepted,
        rejected,
        field_evaluations: field.evaluations,
        micro_periods: 2 * n * field.evaluations as u64,
        error_estimate: err_sum + t_end64 * stencil_error,
        stencil_error,
    })
}
