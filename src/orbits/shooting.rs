//! Multiple shooting with Newton's method, for any [`CycleProblem`].
//!
//! A cycle is m segment starts X₀ … X_{m−1}, a period T and a parameter p;
//! segment i runs from X_i for T/m to Y_i = φ_{T/m}(X_i). The unknowns are
//! chart corrections δv_i at each X_i (X_i ← X_i exp(δv_i) on SO(3)), δT
//! and, in continuation, δp. The equations:
//!
//! * closure, measured in the charts: r_i = chart(X_{i+1}, Y_i) = 0
//!   (X_m = X₀; on SO(3) r_i = Log(X_{i+1}ᵀ Y_i), the rotation that is left);
//! * phase (Poincaré): ⟨chart(X_ref, X₀), f̂_ref⟩ = 0, the section through a
//!   reference point normal to the unit velocity there, re-centred by the
//!   caller at every continuation step;
//! * in continuation, pseudo-arclength: ⟨x ⊖ x_pred, τ⟩_w = 0, with the
//!   weighted inner product of [`StepNorm`].
//!
//! Linearised: δr_i = M_i δv_i − δv_{i+1} + f(Y_i) δT/m + s_i δp, with M_i,
//! s_i from the variational equations. The charts are re-centred on the
//! current iterate at every Newton step, so each correction starts from 0.
//! m = 1 is single shooting; more segments keep each M_i moderate when the
//! cycle is unstable (a multiplier of 10¹¹ spread over 4 segments is 560
//! per segment).

use nalgebra::{DMatrix, DVector};

use super::error::OrbitError;
use super::floquet::{Floquet, multipliers};
use super::problem::{CycleProblem, Flow};

/// A (candidate) cycle.
#[derive(Clone, Debug)]
pub struct Cycle<S> {
    /// Segment starts X₀ … X_{m−1}.
    pub points: Vec<S>,
    /// Period T.
    pub period: f64,
    /// Continuation parameter p.
    pub param: f64,
}

impl<S: Clone> Cycle<S> {
    /// Number of segments m.
    pub fn segments(&self) -> usize {
        self.points.len()
    }
}

/// A displacement of a cycle: chart components at each segment start, δT, δp.
#[derive(Clone, Debug, PartialEq)]
pub struct Direction {
    /// δv_i, in the chart at X_i.
    pub v: Vec<Vec<f64>>,
    /// δT.
    pub t: f64,
    /// δp.
    pub p: f64,
}

/// The weighted inner product of continuation steps: the period enters as
/// its relative change, times `period_weight`,
/// ⟨a, b⟩_w = (1/m) Σᵢ a.vᵢ·b.vᵢ + (θ/T_ref)² a.t b.t + a.p b.p.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepNorm {
    /// θ: weight of the relative period change.
    pub period_weight: f64,
    /// T_ref: the period the change is relative to.
    pub t_ref: f64,
}

impl StepNorm {
    /// ⟨a, b⟩_w.
    pub fn dot(&self, a: &Direction, b: &Direction) -> f64 {
        let m = a.v.len().max(1) as f64;
        let v: f64 = a.v.iter().zip(&b.v).map(|(x, y)| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>()).sum();
        let wt = self.period_weight / self.t_ref;
        v / m + wt * wt * a.t * b.t + a.p * b.p
    }
    /// ‖a‖_w.
    pub fn norm(&self, a: &Direction) -> f64 {
        self.dot(a, a).sqrt()
    }
    fn weight_t(&self) -> f64 {
        let wt = self.period_weight / self.t_ref;
        wt * wt
    }
}

/// Newton's options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonOptions {
    /// Most iterations.
    pub max_iter: usize,
    /// Converged when every residual (closure, phase, arclength) is below this.
    pub tol: f64,
    /// Iterations taken even when the residual is already below `tol` (to
    /// re-converge a cycle at another integration tolerance).
    pub min_iter: usize,
    /// Largest accepted chart correction per iteration (radians on SO(3)):
    /// a larger one means the iterate left the basin and the step is refused.
    pub max_correction: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions { max_iter: 10, tol: crate::tolerances::CYCLE_CLOSURE_TOL, min_iter: 0, max_correction: 0.5 }
    }
}

/// The section of the phase condition: a reference point and the unit
/// velocity there.
#[derive(Clone, Debug)]
pub struct Phase<S> {
    /// X_ref.
    pub point: S,
    /// f̂_ref.
    pub normal: Vec<f64>,
}

impl<S: Clone> Phase<S> {
    /// The section through `x` normal to the flow there.
    pub fn at<P: CycleProblem<State = S>>(problem: &P, x: &S) -> Result<Self, OrbitError> {
        let f = problem.velocity(x);
        let n = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(n > 0.0 && n.is_finite()) {
            return Err(OrbitError::Start(format!(
                "the velocity vanishes at the reference point (|f| = {n:e}): an equilibrium, not a point of a cycle"
            )));
        }
        Ok(Phase { point: x.clone(), normal: f.iter().map(|v| v / n).collect() })
    }
}

/// The extra equation besides closure and phase.
#[derive(Clone, Copy, Debug)]
pub enum Constraint<'a, S> {
    /// p is fixed (correction of a single cycle).
    FixedParam,
    /// Pseudo-arclength: ⟨x ⊖ pred, dir⟩_w = 0.
    Arclength {
        /// The predicted cycle.
        pred: &'a Cycle<S>,
        /// The direction (unit in `norm`).
        dir: &'a Direction,
        /// The step norm.
        norm: StepNorm,
    },
}

/// A cycle evaluated: its segment flows and residuals.
#[derive(Clone, Debug)]
pub struct Evaluated<S> {
    /// One flow per segment.
    pub flows: Vec<Flow<S>>,
    /// r_i = chart(X_{i+1}, Y_i).
    pub residuals: Vec<Vec<f64>>,
    /// max ‖r_i‖₂: the closure residual (radians on SO(3)).
    pub closure: f64,
    /// The lift sign: +1 when the cycle closes in the double cover, −1 when
    /// it is symmetric there (q(T) = −q(0)); +1 without a cover.
    pub lift: i8,
}

impl<S> Evaluated<S> {
    /// The Floquet multipliers.
    pub fn floquet(&self) -> Floquet {
        multipliers(&self.flows)
    }
    /// Accepted integration steps of all segments.
    pub fn steps(&self) -> u64 {
        self.flows.iter().map(|f| f.steps).sum()
    }
}

/// Integrates every segment of `c` at the problem's parameter.
pub fn evaluate<P: CycleProblem>(problem: &P, c: &Cycle<P::State>) -> Result<Evaluated<P::State>, OrbitError> {
    let m = c.points.len();
    if m == 0 {
        return Err(OrbitError::Options("a cycle needs at least one segment".into()));
    }
    if !(c.period.is_finite() && c.period > 0.0) {
        return Err(OrbitError::Start(format!("period T = {} must be finite and positive", c.period)));
    }
    let dt = c.period / m as f64;
    let mut flows = Vec::with_capacity(m);
    for x in &c.points {
        flows.push(problem.flow(x, dt)?);
    }
    let mut residuals = Vec::with_capacity(m);
    let mut closure = 0.0f64;
    let mut lift = 1i8;
    for (i, f) in flows.iter().enumerate() {
        let next = &c.points[(i + 1) % m];
        let r = problem.chart(next, &f.end);
        closure = closure.max(r.iter().map(|v| v * v).sum::<f64>().sqrt());
        lift *= problem.cover_sign(f, next);
        residuals.push(r);
    }
    Ok(Evaluated { flows, residuals, closure, lift })
}

/// A cycle from one point and a period guess: the segment starts are
/// taken on the integrated trajectory from `x0`.
pub fn cycle_from_trajectory<P: CycleProblem>(problem: &P, x0: &P::State, period: f64, m: usize) -> Result<Cycle<P::State>, OrbitError> {
    let m = m.max(1);
    let mut points = vec![x0.clone()];
    for _ in 1..m {
        let last = points.last().expect("non-empty");
        points.push(problem.flow(last, period / m as f64)?.end);
    }
    Ok(Cycle { points, period, param: problem.param() })
}

/// The same cycle on k times as many segments: each segment is cut into
/// k by integrating from its start (accurate whatever the stability, as
/// each piece is shorter than the segment it comes from).
pub fn resegment<P: CycleProblem>(problem: &P, c: &Cycle<P::State>, k: usize) -> Result<Cycle<P::State>, OrbitError> {
    let k = k.max(1);
    let m = c.points.len();
    let dt = c.period / (m * k) as f64;
    let mut points = Vec::with_capacity(m * k);
    for x in &c.points {
        points.push(x.clone());
        for _ in 1..k {
            let last = points.last().expect("non-empty");
            points.push(problem.flow(last, dt)?.end);
        }
    }
    Ok(Cycle { points, period: c.period, param: c.param })
}

/// The number of segments for which no segment multiplies a perturbation
/// by more than `growth` or less than 1/`growth`: ⌈Σ |ln |μᵢ|| / ln growth⌉
/// over the non-trivial multipliers (for a stable cycle whose multipliers
/// are not resolved individually, Σ |ln |μᵢ|| = |ln det M| exactly).
pub fn suggested_segments(f: &Floquet, growth: f64) -> usize {
    let total: f64 = if f.resolved { f.ln_moduli[1..].iter().map(|l| l.abs()).sum() } else { f.log_det.abs() };
    let m = (total / growth.ln()).ceil();
    if m.is_finite() && m >= 1.0 { m as usize } else { 1 }
}

/// The (n m + 1) × (n m + 2) Jacobian of closure and phase in
/// (δv₀, …, δv_{m−1}, δT, δp).
fn jacobian_core<S>(ev: &Evaluated<S>, normal: &[f64], n: usize) -> DMatrix<f64> {
    let m = ev.flows.len();
    let nm = n * m;
    let mut j = DMatrix::<f64>::zeros(nm + 1, nm + 2);
    for (i, f) in ev.flows.iter().enumerate() {
        let r0 = i * n;
        let next = ((i + 1) % m) * n;
        for a in 0..n {
            for b in 0..n {
                j[(r0 + a, i * n + b)] += f.monodromy[(a, b)];
            }
            j[(r0 + a, next + a)] -= 1.0;
            j[(r0 + a, nm)] = f.velocity_end[a] / m as f64;
            j[(r0 + a, nm + 1)] = f.dparam[a];
        }
    }
    for (b, nv) in normal.iter().enumerate() {
        j[(nm, b)] = *nv;
    }
    j
}

fn residual_phase<P: CycleProblem>(problem: &P, phase: &Phase<P::State>, x0: &P::State) -> f64 {
    problem.chart(&phase.point, x0).iter().zip(&phase.normal).map(|(a, b)| a * b).sum()
}

/// The displacement x ⊖ base: chart(base_i, X_i), T − T_base, p − p_base.
pub fn difference<P: CycleProblem>(problem: &P, base: &Cycle<P::State>, x: &Cycle<P::State>) -> Direction {
    Direction {
        v: base.points.iter().zip(&x.points).map(|(b, p)| problem.chart(b, p)).collect(),
        t: x.period - base.period,
        p: x.param - base.param,
    }
}

/// base ⊕ h·dir.
pub fn displace<P: CycleProblem>(problem: &P, base: &Cycle<P::State>, dir: &Direction, h: f64) -> Cycle<P::State> {
    Cycle {
        points: base.points.iter().zip(&dir.v).map(|(x, v)| problem.retract(x, &v.iter().map(|c| c * h).collect::<Vec<_>>())).collect(),
        period: base.period + h * dir.t,
        param: base.param + h * dir.p,
    }
}

/// A corrected cycle with its final evaluation.
#[derive(Clone, Debug)]
pub struct Corrected<S> {
    /// The cycle.
    pub cycle: Cycle<S>,
    /// Its segment flows and residuals (at the returned cycle).
    pub eval: Evaluated<S>,
    /// Newton iterations taken.
    pub iterations: usize,
}

/// Newton's method on closure + phase + `constraint`, from `guess`.
pub fn correct<P: CycleProblem>(
    base: &P,
    guess: Cycle<P::State>,
    phase: &Phase<P::State>,
    constraint: Constraint<'_, P::State>,
    opts: &NewtonOptions,
) -> Result<Corrected<P::State>, OrbitError> {
    let n = base.dim();
    let m = guess.points.len();
    let nm = n * m;
    let mut c = guess;
    let mut prev_res = f64::INFINITY;
    let fail = |c: &Cycle<P::State>, it: usize, res: f64, why: String| OrbitError::NewtonFailed {
        param_name: base.param_name(),
        param: c.param,
        iterations: it,
        residual: res,
        tolerance: opts.tol,
        reason: why,
    };
    for it in 0..=opts.max_iter {
        if !base.param_valid(c.param) {
            return Err(fail(&c, it, prev_res, format!("the parameter left its domain ({} = {})", base.param_name(), c.param)));
        }
        let prob = base.with_param(c.param)?;
        let ev = evaluate(&prob, &c)?;
        let ph = residual_phase(&prob, phase, &c.points[0]);
        let arc = match constraint {
            Constraint::FixedParam => 0.0,
            Constraint::Arclength { pred, dir, norm } => norm.dot(&difference(&prob, pred, &c), dir),
        };
        let res = ev.closure.max(ph.abs()).max(arc.abs());
        if !res.is_finite() {
            return Err(fail(&c, it, res, "the residual is not finite".into()));
        }
        if res <= opts.tol && it >= opts.min_iter {
            return Ok(Corrected { cycle: c, eval: ev, iterations: it });
        }
        if it == opts.max_iter {
            return Err(fail(&c, it, res, "too many iterations".into()));
        }
        if it >= 2 && res > 2.0 * prev_res && res > opts.tol {
            return Err(fail(&c, it, res, format!("diverged (residual grew from {prev_res:.3e})")));
        }
        prev_res = res;
        let core = jacobian_core(&ev, &phase.normal, n);
        let (jm, rhs) = match constraint {
            Constraint::FixedParam => {
                let jm = core.columns(0, nm + 1).into_owned();
                let mut rhs = DVector::<f64>::zeros(nm + 1);
                for (i, r) in ev.residuals.iter().enumerate() {
                    for a in 0..n {
                        rhs[i * n + a] = -r[a];
                    }
                }
                rhs[nm] = -ph;
                (jm, rhs)
            }
            Constraint::Arclength { dir, norm, .. } => {
                let mut jm = DMatrix::<f64>::zeros(nm + 2, nm + 2);
                jm.rows_mut(0, nm + 1).copy_from(&core);
                for (i, v) in dir.v.iter().enumerate() {
                    for a in 0..n {
                        jm[(nm + 1, i * n + a)] = v[a] / m as f64;
                    }
                }
                jm[(nm + 1, nm)] = norm.weight_t() * dir.t;
                jm[(nm + 1, nm + 1)] = dir.p;
                let mut rhs = DVector::<f64>::zeros(nm + 2);
                for (i, r) in ev.residuals.iter().enumerate() {
                    for a in 0..n {
                        rhs[i * n + a] = -r[a];
                    }
                }
                rhs[nm] = -ph;
                rhs[nm + 1] = -arc;
                (jm, rhs)
            }
        };
        let delta = jm.lu().solve(&rhs).ok_or(OrbitError::Singular { param_name: base.param_name(), param: c.param })?;
        if !delta.iter().all(|v| v.is_finite()) {
            return Err(OrbitError::Singular { param_name: base.param_name(), param: c.param });
        }
        let biggest = (0..m).map(|i| (0..n).map(|a| delta[i * n + a].powi(2)).sum::<f64>().sqrt()).fold(0.0, f64::max);
        if biggest > opts.max_correction {
            return Err(fail(
                &c,
                it,
                res,
                format!("a correction of {biggest:.3} exceeds {} (the guess is outside the basin)", opts.max_correction),
            ));
        }
        c.points =
            c.points.iter().enumerate().map(|(i, x)| prob.retract(x, &(0..n).map(|a| delta[i * n + a]).collect::<Vec<_>>())).collect();
        c.period += delta[nm];
        if let Constraint::Arclength { .. } = constraint {
            c.param += delta[nm + 1];
        }
        if c.period.is_nan() || c.period <= 0.0 {
            return Err(fail(&c, it, res, format!("the period became {} ≤ 0", c.period)));
        }
    }
    unreachable!("the loop returns")
}

/// The unit tangent of the branch at a corrected cycle: the null vector of
/// the closure and phase Jacobian (phase normal to the velocity at X₀),
/// oriented along `prev` or, at the first point, toward increasing p when
/// `sign_p > 0`.
pub fn tangent<P: CycleProblem>(
    problem: &P,
    c: &Corrected<P::State>,
    prev: Option<&Direction>,
    sign_p: f64,
    norm: StepNorm,
) -> Result<Direction, OrbitError> {
    let n = problem.dim();
    let m = c.cycle.points.len();
    let nm = n * m;
    let phase = Phase::at(problem, &c.cycle.points[0])?;
    let core = jacobian_core(&c.eval, &phase.normal, n);
    let mut jm = DMatrix::<f64>::zeros(nm + 2, nm + 2);
    jm.rows_mut(0, nm + 1).copy_from(&core);
    match prev {
        Some(d) => {
            for (i, v) in d.v.iter().enumerate() {
                for a in 0..n {
                    jm[(nm + 1, i * n + a)] = v[a] / m as f64;
                }
            }
            jm[(nm + 1, nm)] = norm.weight_t() * d.t;
            jm[(nm + 1, nm + 1)] = d.p;
        }
        None => jm[(nm + 1, nm + 1)] = 1.0,
    }
    let mut rhs = DVector::<f64>::zeros(nm + 2);
    rhs[nm + 1] = 1.0;
    let sol = jm.lu().solve(&rhs).ok_or(OrbitError::Singular { param_name: problem.param_name(), param: c.cycle.param })?;
    let mut d = Direction { v: (0..m).map(|i| (0..n).map(|a| sol[i * n + a]).collect()).collect(), t: sol[nm], p: sol[nm + 1] };
    let len = norm.norm(&d);
    if !(len.is_finite() && len > 0.0) {
        return Err(OrbitError::Singular { param_name: problem.param_name(), param: c.cycle.param });
    }
    let sign = match prev {
        Some(pd) => norm.dot(&d, pd).signum(),
        None => {
            if d.p * sign_p >= 0.0 {
                1.0
            } else {
                -1.0
            }
        }
    };
    let k = sign / len;
    for v in &mut d.v {
        for x in v.iter_mut() {
            *x *= k;
        }
    }
    d.t *= k;
    d.p *= k;
    Ok(d)
}
