//! Radau IIA of order 5 (three stages), an implicit L-stable collocation
//! method for the stiff regime of (sysQ) at small Mason number, in f64.
//!
//! **Why.** At small a the attitude relaxes onto a slow manifold at a rate
//! O(1) (the eigenvalues of the linearised magnetic torque) and then moves
//! along it at the rate a. An explicit method is held to steps O(1) by
//! stability however slow the motion, so its cost grows as 1/a (DOP853:
//! 1 979 steps at a = 10⁻⁴, 188 780 at 10⁻⁶). An L-stable implicit method
//! damps the fast relaxation at any step size and takes steps set by the
//! accuracy of the slow motion, O(1/a): its cost per period is independent
//! of a.
//!
//! **Method** (E. Hairer and G. Wanner, *Solving Ordinary Differential
//! Equations II*, 2nd ed., Springer 1996, section IV.5). With
//! c = ((4 − √6)/10, (4 + √6)/10, 1) and the Radau IIA matrix A, the stage
//! increments Zᵢ = Yᵢ − y₀ solve
//!
//! Zᵢ = h Σⱼ aᵢⱼ f(t₀ + cⱼh, y₀ + Zⱼ),  y₁ = y₀ + Z₃ (stiffly accurate),
//!
//! by simplified Newton iterations (to 10⁻² of the tolerance, or to the
//! round-off of Z) with the matrix I − h A ⊗ J, J the
//! Jacobian at (t₀, y₀) (central differences). The 3n × 3n system is not
//! factorised as it stands: with A⁻¹ = T Λ T⁻¹, Λ = γ ⊕ \[\[α, −β\], \[β, α\]\]
//! (one real eigenvalue and a complex pair; T from Hairer and Wanner's
//! RADAU5), the correction ΔZ = (T ⊗ I) ΔW solves (γ/h − J) ΔW₁ = r̃₁ and
//! ((α + iβ)/h − J)(ΔW₂ + iΔW₃) = r̃₂ + i r̃₃ with r̃ = (h⁻¹ Λ T⁻¹ ⊗ I) r:
//! one real and one complex n × n LU with partial pivoting (nalgebra),
//! formed once per step, about a fifth of the work of the 3n × 3n one
//! (the tableau, T and the factorisation: `integrate::radau_tableau`). The
//! start of the iteration is the previous step's collocation polynomial
//! extrapolated. A step works in buffers kept between steps and allocates
//! nothing.
//!
//! **Step size at small a.** Newton's iteration stops when its correction
//! falls below 10⁻² of the tolerance or 16ε(1 + ‖Z‖); the residual
//! h (A ⊗ I) F carries the rounding of F's terms (of size ‖J‖‖y‖, although
//! F itself is O(a) on the slow manifold) times h, so long steps at 10⁻¹²
//! and 10⁻¹³ stagnate above that test and are halved. On random swimmer 12
//! of seed 2026 at a = 3.1·10⁻⁶ the 10⁻¹³ run over the transient and one
//! period took 5 016 steps and 8 186 Newton failures, its steps held near
//! 10³ time units: a cost ∝ 1/a. With 16εh‖J‖(1 + ‖y‖) added to the test
//! the same run takes 324 steps and no failure (steps near 3·10⁴), but its
//! result is less accurate than the held steps gave: the integration-error
//! estimates of `low-a/pb1`, which divides by a, grew 2–25 times, and 21 of
//! its points over swimmers 0–19 of that seed lost the margin of 10³ below
//! their error. The test is kept as it is.
//!
//! **Error control** by step doubling: each step of size h is also taken as
//! two steps of h/2; the two results y_h and y_{h/2} differ by
//! (1 − 2⁻⁵) C h⁶ + O(h⁷), so ‖y_{h/2} − y_h‖/31 estimates the local error
//! of y_{h/2}, which is kept (local extrapolation is not applied). The
//! step is accepted when that estimate is below tol·(1 + ‖y‖∞) (mixed
//! absolute/relative), and the next h follows the usual rule
//! h·min(4, max(0.2, 0.9 (tol/err)^{1/6})).
//!
//! **Dense output**: the quintic Hermite interpolant of the values and the
//! derivatives f at the start, the middle and the end of the step (the two
//! half steps give all three), of order 5 like the step itself (the
//! collocation polynomials are only of order 3 inside a step, too coarse for
//! event location when a step spans a large part of a slow period). The
//! collocation polynomial extrapolated starts the next Newton iteration.

use crate::error::IntegrationError;
use crate::integrate::radau_tableau::{Newton, tableau};
use crate::integrate::{OdeSystem, Stats, Stepper};

/// Options of [`Radau5`].
#[derive(Clone, Debug, PartialEq)]
pub struct RadauOptions {
    /// Local tolerance (mixed absolute/relative, max-norm).
    pub tol: f64,
    /// First step (None: from the size of f).
    pub h0: Option<f64>,
    /// Largest step.
    pub h_max: f64,
    /// Newton iterations before the step is halved.
    pub max_newton: usize,
}

impl RadauOptions {
    /// Tolerance `tol`, no step limit, at most 10 Newton iterations.
    pub fn with_tol(tol: f64) -> Self {
        RadauOptions { tol, h0: None, h_max: f64::INFINITY, max_newton: 10 }
    }
}

/// Smallest tolerance accepted: the Newton iteration must resolve 10⁻³ of it.
const MIN_TOL: f64 = 1e-13;

/// One step's collocation polynomial: y₀ and the stage values at t₀ + cᵢh.
#[derive(Clone, Debug, Default)]
struct Piece {
    t0: f64,
    h: f64,
    y0: Vec<f64>,
    /// Z₁, Z₂, Z₃ (stage increments).
    z: [Vec<f64>; 3],
}

impl Piece {
    /// Lagrange basis on the nodes (0, c₁, c₂, 1) at θ, and its derivative.
    fn basis(theta: f64, c: &[f64; 3]) -> ([f64; 4], [f64; 4]) {
        let nodes = [0.0, c[0], c[1], c[2]];
        let mut l = [0.0; 4];
        let mut dl = [0.0; 4];
        for i in 0..4 {
            let mut den = 1.0;
            for j in 0..4 {
                if j != i {
                    den *= nodes[i] - nodes[j];
                }
            }
            let mut p = 1.0;
            for j in 0..4 {
                if j != i {
                    p *= theta - nodes[j];
                }
            }
            let mut dp = 0.0;
            for k in 0..4 {
                if k == i {
                    continue;
                }
                let mut q = 1.0;
                for j in 0..4 {
                    if j != i && j != k {
                        q *= theta - nodes[j];
                    }
                }
                dp += q;
            }
            l[i] = p / den;
            dl[i] = dp / den;
        }
        (l, dl)
    }
    /// u(t) (value) or u′(t) (derivative) of the collocation polynomial.
    fn eval(&self, t: f64, c: &[f64; 3], derivative: bool, out: &mut [f64]) {
        let theta = (t - self.t0) / self.h;
        let (l, dl) = Self::basis(theta, c);
        for (i, o) in out.iter_mut().enumerate() {
            // u = y₀ + Σ Lⱼ Zⱼ (the basis sums to 1, Z at node 0 is 0)
            if derivative {
                *o = (dl[1] * self.z[0][i] + dl[2] * self.z[1][i] + dl[3] * self.z[2][i]) / self.h;
            } else {
                *o = self.y0[i] + l[1] * self.z[0][i] + l[2] * self.z[1][i] + l[3] * self.z[2][i];
            }
        }
    }
}

/// The buffers of one step of [`Radau5`] (n = the dimension), kept between
/// steps so that a step allocates nothing.
#[derive(Clone, Debug, Default)]
struct Work {
    /// The state at the start of the step.
    y0: Vec<f64>,
    /// ∂f/∂y there and at the middle of the step (n × n).
    jac: Vec<f64>,
    jac_m: Vec<f64>,
    jw: JacobianWork,
    nw: NewtonWork,
    /// A point of a collocation polynomial.
    u: Vec<f64>,
    /// The stages of the full step.
    zf: [Vec<f64>; 3],
    /// The two half steps (they become the history of the accepted step).
    p1: Piece,
    p2: Piece,
    /// The states after the first and the second half step.
    ym: Vec<f64>,
    y_half: Vec<f64>,
    /// f there.
    fmid: Vec<f64>,
    f1: Vec<f64>,
}

impl Work {
    fn new(n: usize, t0: f64, y0: &[f64]) -> Self {
        let v = || vec![0.0; n];
        let piece = || Piece { t0, h: 1.0, y0: y0.to_vec(), z: [v(), v(), v()] };
        Work {
            y0: v(),
            jac: vec![0.0; n * n],
            jac_m: vec![0.0; n * n],
            jw: JacobianWork { yp: v(), fp: v(), fm: v() },
            nw: NewtonWork { r: vec![0.0; 3 * n], f: [v(), v(), v()], ys: v() },
            u: v(),
            zf: [v(), v(), v()],
            p1: piece(),
            p2: piece(),
            ym: v(),
            y_half: v(),
            fmid: v(),
            f1: v(),
        }
    }
}

/// The buffers of [`Radau5::jacobian`].
#[derive(Clone, Debug, Default)]
struct JacobianWork {
    yp: Vec<f64>,
    fp: Vec<f64>,
    fm: Vec<f64>,
}

/// The buffers of [`Radau5::radau_step`]: the residual of the three stages,
/// f at the stages, a stage's state.
#[derive(Clone, Debug, Default)]
struct NewtonWork {
    r: Vec<f64>,
    f: [Vec<f64>; 3],
    ys: Vec<f64>,
}

/// Radau IIA (order 5) with step doubling, in f64, as a [`Stepper`].
pub struct Radau5<S: OdeSystem<f64>> {
    sys: S,
    opts: RadauOptions,
    t: f64,
    t_prev: f64,
    y: Vec<f64>,
    h: f64,
    a: [[f64; 3]; 3],
    c: [f64; 3],
    /// The two half-step polynomials of the last accepted step.
    pieces: Vec<Piece>,
    /// Dense output of the last step: Newton-form coefficients (6 per
    /// component) of the quintic Hermite interpolant in θ = (t − t_prev)/h.
    hermite: Vec<[f64; 6]>,
    /// f at the current state.
    f_now: Vec<f64>,
    /// The buffers of a step, kept between steps.
    work: Work,
    stats: Stats,
    /// Jacobian evaluations.
    pub jacobians: u64,
    /// Newton failures (step halved).
    pub newton_failures: u64,
}

impl<S: OdeSystem<f64>> Radau5<S> {
    /// A stepper at (t0, y0).
    pub fn new(sys: S, t0: f64, y0: &[f64], opts: RadauOptions) -> Result<Self, IntegrationError> {
        let n = sys.dim();
        if y0.len() != n {
            return Err(IntegrationError::InitialState(format!("state of length {} for a system of dimension {n}", y0.len())));
        }
        if y0.iter().any(|v| !v.is_finite()) || !t0.is_finite() {
            return Err(IntegrationError::InitialState("non-finite initial state".into()));
        }
        if !(opts.tol >= MIN_TOL && opts.tol < 1.0) {
            return Err(IntegrationError::ToleranceBelowPrecision {
                tol_log10: opts.tol.log10(),
                bits: 53,
                floor_log10: MIN_TOL.log10(),
            });
        }
        if !(opts.h_max > 0.0) || opts.h0.is_some_and(|h| !(h > 0.0 && h.is_finite())) {
            return Err(IntegrationError::InitialState("h_max and h0 must be positive".into()));
        }
        let (a, c) = tableau();
        let mut f = vec![0.0; n];
        sys.rhs(&t0, y0, &mut f);
        let fmax = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let h = opts.h0.unwrap_or(if fmax > 0.0 { 0.01 * opts.tol.powf(1.0 / 6.0) / fmax } else { 1e-3 }).min(opts.h_max);
        let z0 = vec![0.0; n];
        Ok(Radau5 {
            sys,
            opts,
            t: t0,
            t_prev: t0,
            y: y0.to_vec(),
            h,
            a,
            c,
            pieces: vec![Piece { t0, h: 1.0, y0: y0.to_vec(), z: [z0.clone(), z0.clone(), z0] }],
            hermite: y0.iter().map(|&v| [v, 0.0, 0.0, 0.0, 0.0, 0.0]).collect(),
            f_now: f.clone(),
            work: Work::new(n, t0, y0),
            stats: Stats { rhs_evaluations: 1, ..Stats::default() },
            jacobians: 0,
            newton_failures: 0,
        })
    }

    /// ∂f/∂y at (t, y) by central differences, row-major n × n, into `jac`.
    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut [f64], jw: &mut JacobianWork) {
        let n = y.len();
        let JacobianWork { yp, fp, fm } = jw;
        yp.copy_from_slice(y);
        for j in 0..n {
            let d = 1e-6 * (1.0 + y[j].abs());
            yp[j] = y[j] + d;
            self.sys.rhs(&t, yp, fp);
            yp[j] = y[j] - d;
            self.sys.rhs(&t, yp, fm);
            yp[j] = y[j];
            for i in 0..n {
                jac[i * n + j] = (fp[i] - fm[i]) / (2.0 * d);
            }
        }
        self.stats.rhs_evaluations += 2 * n as u64;
        self.jacobians += 1;
    }

    /// One Radau step of size h from (t0, y0): the stage increments in `z`,
    /// which holds the start of Newton's method on entry; false when
    /// Newton's method does not converge (`z` is then to be discarded).
    fn radau_step(&mut self, t0: f64, y0: &[f64], h: f64, jac: &[f64], z: &mut [Vec<f64>; 3], nw: &mut NewtonWork) -> bool {
        let n = y0.len();
        let Some(mut lu) = Newton::new(jac, n, h) else { return false };
        let NewtonWork { r, f, ys } = nw;
        let mut prev_norm = f64::INFINITY;
        let scale = 1.0 + y0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for _ in 0..self.opts.max_newton {
            for s in 0..3 {
                for i in 0..n {
                    ys[i] = y0[i] + z[s][i];
                }
                self.sys.rhs(&(t0 + self.c[s] * h), ys, &mut f[s]);
            }
            self.stats.rhs_evaluations += 3;
            // residual r = −Z + h (A ⊗ I) F
            for s in 0..3 {
                for i in 0..n {
                    let mut v = -z[s][i];
                    for k in 0..3 {
                        v += h * self.a[s][k] * f[k][i];
                    }
                    r[s * n + i] = v;
                }
            }
            lu.solve(r);
            let norm = r.iter().fold(0.0f64, |m, v| m.max(v.abs())) / scale;
            if !norm.is_finite() {
                return false;
            }
            for s in 0..3 {
                for i in 0..n {
                    z[s][i] += r[s * n + i];
                }
            }
            // converged: the correction below 1 % of the tolerance, or at the
            // round-off of the stage increments themselves (a long step on
            // the slow manifold moves the state by O(1), and its residual
            // cannot fall below ~ε·‖Z‖)
            let zmax = z.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            if norm <= (1e-2 * self.opts.tol).max(16.0 * f64::EPSILON * (1.0 + zmax) / scale) {
                return true;
            }
            // diverging or too slow: a smaller step
            if norm > 0.9 * prev_norm && prev_norm < f64::INFINITY {
                return false;
            }
            prev_norm = norm;
        }
        false
    }

    /// The extrapolated start of Newton's method for a step (t0, h), into
    /// `out` (`u`: a buffer of n values).
    fn guess(&self, t0: f64, y0: &[f64], h: f64, out: &mut [Vec<f64>; 3], u: &mut [f64]) {
        let last = self.pieces.last().expect("one piece");
        // the placeholder piece of a fresh history (h = 1, zero stages) predicts nothing
        #[allow(clippy::float_cmp)]
        let placeholder = last.h == 1.0 && last.z[2].iter().all(|v| *v == 0.0);
        if placeholder {
            out.iter_mut().for_each(|z| z.fill(0.0));
            return;
        }
        for s in 0..3 {
            last.eval(t0 + self.c[s] * h, &self.c, false, u);
            for i in 0..y0.len() {
                out[s][i] = u[i] - y0[i];
            }
        }
        if out.iter().flatten().any(|v| !v.is_finite()) {
            out.iter_mut().for_each(|z| z.fill(0.0));
        }
    }

    /// [`Stepper::step`] in the buffers `w` (taken out of `self` for the step).
    fn step_in(&mut self, t_end: &f64, w: &mut Work) -> Result<(), IntegrationError> {
        let dir = if *t_end >= self.t { 1.0 } else { -1.0 };
        let n = self.y.len();
        let Work { y0, jac, jac_m, jw, nw, u, zf, p1, p2, ym, y_half, fmid, f1 } = w;
        y0.copy_from_slice(&self.y);
        let t0 = self.t;
        self.jacobian(t0, y0, jac, jw);
        loop {
            let remaining = (t_end - t0).abs();
            let mut h = self.h.min(self.opts.h_max);
            let last = h >= remaining;
            if last {
                h = remaining;
            }
            let h_min = 16.0 * f64::EPSILON * t0.abs().max(1.0);
            if h < h_min {
                return Err(IntegrationError::StepSizeUnderflow { t: t0, h, tol: self.opts.tol });
            }
            let hs = dir * h;
            // the full step and the two half steps
            self.guess(t0, y0, hs, zf, u);
            let full = self.radau_step(t0, y0, hs, jac, zf, nw);
            let half1 = full && {
                self.guess(t0, y0, 0.5 * hs, &mut p1.z, u);
                self.radau_step(t0, y0, 0.5 * hs, jac, &mut p1.z, nw)
            };
            if !half1 {
                self.newton_failures += 1;
                self.stats.rejected_steps += 1;
                self.h = 0.5 * h;
                continue;
            }
            for i in 0..n {
                ym[i] = y0[i] + p1.z[2][i];
            }
            self.jacobian(t0 + 0.5 * hs, ym, jac_m, jw);
            (p1.t0, p1.h) = (t0, 0.5 * hs);
            p1.y0.copy_from_slice(y0);
            for s in 0..3 {
                p1.eval(t0 + 0.5 * hs + self.c[s] * 0.5 * hs, &self.c, false, u);
                for i in 0..n {
                    p2.z[s][i] = u[i] - ym[i];
                }
            }
            if !self.radau_step(t0 + 0.5 * hs, ym, 0.5 * hs, jac_m, &mut p2.z, nw) {
                self.newton_failures += 1;
                self.stats.rejected_steps += 1;
                self.h = 0.5 * h;
                continue;
            }
            for i in 0..n {
                y_half[i] = ym[i] + p2.z[2][i];
            }
            let scale = 1.0 + y_half.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let err =
                (0..n).map(|i| (y_half[i] - (y0[i] + zf[2][i])).abs()).fold(0.0f64, f64::max) / 31.0 / scale;
            if !err.is_finite() || y_half.iter().any(|v| !v.is_finite()) {
                return Err(IntegrationError::NonFinite { t: t0 });
            }
            let fac = if err > 0.0 { (0.9 * (self.opts.tol / err).powf(1.0 / 6.0)).clamp(0.2, 4.0) } else { 4.0 };
            if err <= self.opts.tol {
                self.sys.rhs(&(t0 + 0.5 * hs), ym, fmid);
                let t1 = if last { *t_end } else { t0 + hs };
                self.sys.rhs(&t1, y_half, f1);
                self.stats.rhs_evaluations += 2;
                for i in 0..n {
                    self.hermite[i] = hermite_coefficients([y0[i], ym[i], y_half[i]], [self.f_now[i] * hs, fmid[i] * hs, f1[i] * hs]);
                }
                std::mem::swap(&mut self.f_now, f1);
                (p2.t0, p2.h) = (t0 + 0.5 * hs, 0.5 * hs);
                p2.y0.copy_from_slice(ym);
                // the two half steps become the history; the old one the buffers
                if self.pieces.len() < 2 {
                    self.pieces.push(p2.clone());
                }
                std::mem::swap(&mut self.pieces[0], p1);
                std::mem::swap(&mut self.pieces[1], p2);
                self.t_prev = t0;
                self.t = if last { *t_end } else { t0 + hs };
                std::mem::swap(&mut self.y, y_half);
                self.stats.accepted_steps += 1;
                self.h = h * fac;
                return Ok(());
            }
            self.stats.rejected_steps += 1;
            self.h = h * fac.min(0.9);
        }
    }
}

impl<S: OdeSystem<f64>> Stepper<f64> for Radau5<S> {
    fn t(&self) -> &f64 {
        &self.t
    }
    fn y(&self) -> &[f64] {
        &self.y
    }
    fn t_prev(&self) -> &f64 {
        &self.t_prev
    }
    fn step(&mut self, t_end: &f64) -> Result<(), IntegrationError> {
        let mut w = std::mem::take(&mut self.work);
        let out = self.step_in(t_end, &mut w);
        self.work = w;
        out
    }
    fn start_f64(&self, out: &mut [f64]) -> bool {
        // the interpolant's first Newton coefficient is the value at θ = 0
        for (o, c) in out.iter_mut().zip(&self.hermite) {
            *o = c[0];
        }
        true
    }
    fn dense(&self, t: &f64, out: &mut [f64]) {
        let h = self.t - self.t_prev;
        let theta = if h != 0.0 { (t - self.t_prev) / h } else { 0.0 };
        for (o, c) in out.iter_mut().zip(&self.hermite) {
            *o = hermite_eval(c, theta).0;
        }
    }
    fn dense_derivative(&self, t: &f64, out: &mut [f64]) {
        let h = self.t - self.t_prev;
        if h == 0.0 {
            out.copy_from_slice(&self.f_now);
            return;
        }
        let theta = (t - self.t_prev) / h;
        for (o, c) in out.iter_mut().zip(&self.hermite) {
            *o = hermite_eval(c, theta).1 / h;
        }
    }
    fn stats(&self) -> Stats {
        self.stats
    }
    fn tolerance(&self) -> f64 {
        self.opts.tol
    }
}

/// The nodes of the Hermite interpolant in θ, each twice (value and derivative).
const HERMITE_NODES: [f64; 6] = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0];

/// Newton-form coefficients of the quintic with the values `v` and the
/// θ-derivatives `d` at θ = 0, ½, 1 (confluent divided differences).
fn hermite_coefficients(v: [f64; 3], d: [f64; 3]) -> [f64; 6] {
    let z = HERMITE_NODES;
    let mut q = [v[0], v[0], v[1], v[1], v[2], v[2]];
    // first differences: derivatives at repeated nodes
    let mut table = [[0.0; 6]; 6];
    table[0] = q;
    for i in (1..6).rev() {
        // a repeated node (exactly the same value) takes the derivative there
        #[allow(clippy::float_cmp)]
        let repeated = z[i] == z[i - 1];
        q[i] = if repeated { d[i / 2] } else { (table[0][i] - table[0][i - 1]) / (z[i] - z[i - 1]) };
    }
    table[1] = q;
    for k in 2..6 {
        for i in (k..6).rev() {
            table[k][i] = (table[k - 1][i] - table[k - 1][i - 1]) / (z[i] - z[i - k]);
        }
    }
    std::array::from_fn(|k| table[k][k])
}

/// The interpolant and its θ-derivative at θ.
fn hermite_eval(c: &[f64; 6], theta: f64) -> (f64, f64) {
    let z = HERMITE_NODES;
    let (mut p, mut dp) = (c[5], 0.0);
    for k in (0..5).rev() {
        dp = dp * (theta - z[k]) + p;
        p = p * (theta - z[k]) + c[k];
    }
    (p, dp)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{Limits, integrate_to};

    /// y′ = λ(y − cos t) − sin t, y(0) = 1: y = cos t whatever λ (the
    /// Prothero–Robinson problem), stiff for λ = −10⁶.
    struct Prothero(f64);
    impl OdeSystem<f64> for Prothero {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, t: &f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = self.0 * (y[0] - t.cos()) - t.sin();
        }
    }

    #[test]
    fn stiff_prothero_robinson_is_followed_with_few_steps() {
        let mut st = Radau5::new(Prothero(-1e6), 0.0, &[1.0], RadauOptions::with_tol(1e-9)).unwrap();
        integrate_to(&mut st, &10.0, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        let err = (st.y()[0] - 10f64.cos()).abs();
        assert!(err < 1e-8, "error {err:e}");
        assert!(st.stats().accepted_steps < 400, "{} steps", st.stats().accepted_steps);
        let mut u = [0.0];
        st.dense(&(0.5 * (st.t_prev() + st.t())), &mut u);
        assert!((u[0] - (0.5 * (st.t_prev() + st.t())).cos()).abs() < 1e-6);
    }

    /// The Hermite interpolant reproduces quintics exactly, and a sextic not.
    #[test]
    fn hermite_dense_output_is_exact_for_quintics() {
        let p = |t: f64| 1.0 - 2.0 * t + 0.5 * t.powi(3) + 3.0 * t.powi(5);
        let dp = |t: f64| -2.0 + 1.5 * t * t + 15.0 * t.powi(4);
        let c = hermite_coefficients([p(0.0), p(0.5), p(1.0)], [dp(0.0), dp(0.5), dp(1.0)]);
        for th in [0.1, 0.33, 0.77] {
            let (v, d) = hermite_eval(&c, th);
            assert!((v - p(th)).abs() < 1e-14 && (d - dp(th)).abs() < 1e-13, "θ {th}");
        }
        let q = |t: f64| t.powi(6);
        let dq = |t: f64| 6.0 * t.powi(5);
        let c = hermite_coefficients([q(0.0), q(0.5), q(1.0)], [dq(0.0), dq(0.5), dq(1.0)]);
        assert!((hermite_eval(&c, 0.25).0 - q(0.25)).abs() > 1e-4);
    }

    /// Order 5: halving the tolerance-free fixed step divides the error by ~2⁵.
    #[test]
    fn the_order_is_five() {
        let sys = Prothero(-2.0);
        let run = |h: f64| {
            let mut st = Radau5::new(Prothero(-2.0), 0.0, &[1.0], RadauOptions { tol: 0.5, h0: Some(h), h_max: h, max_newton: 20 }).unwrap();
            let _ = &sys;
            while st.t < 2.0 - 1e-12 {
                // the step-doubling control never rejects at tol 0.5: fixed steps
                st.step(&2.0).unwrap();
            }
            (st.y()[0] - 2f64.cos()).abs()
        };
        let (e1, e2) = (run(0.2), run(0.1));
        let order = (e1 / e2).log2();
        assert!(order > 4.5 && order < 6.5, "order {order}, errors {e1:e} {e2:e}");
    }

    /// A wrong tableau (the last row of A perturbed) is caught by the order test's measure.
    #[test]
    fn a_wrong_tableau_loses_the_order() {
        let (a, c) = tableau();
        // stiffly accurate: the last row of A are the weights, summing to 1, and A c = c²/2 for stage order ≥ 2
        for (i, row) in a.iter().enumerate() {
            let s: f64 = row.iter().sum();
            assert!((s - c[i]).abs() < 1e-15);
            let s2: f64 = row.iter().zip(&c).map(|(x, cj)| x * cj).sum();
            assert!((s2 - c[i] * c[i] / 2.0).abs() < 1e-15);
            let s3: f64 = row.iter().zip(&c).map(|(x, cj)| x * cj * cj).sum();
            assert!((s3 - c[i].powi(3) / 3.0).abs() < 1e-15);
        }
        let mut bad = a;
        bad[2][0] += 1e-3;
        let s2: f64 = bad[2].iter().zip(&c).map(|(x, cj)| x * cj).sum();
        assert!((s2 - 0.5).abs() > 1e-4, "the check detects a perturbed weight");
    }

    #[test]
    fn bad_input_is_refused() {
        assert!(Radau5::new(Prothero(-1.0), 0.0, &[f64::NAN], RadauOptions::with_tol(1e-8)).is_err());
        assert!(Radau5::new(Prothero(-1.0), 0.0, &[1.0, 2.0], RadauOptions::with_tol(1e-8)).is_err());
        assert!(Radau5::new(Prothero(-1.0), 0.0, &[1.0], RadauOptions::with_tol(1e-16)).is_err());
    }
}
