//! DOP853: the explicit Runge–Kutta method of Dormand and Prince of order 8
//! with embedded orders 5 and 3, Hairer's error estimate and step-size
//! controller, and its 7th-order dense output.
//!
//! This follows the algorithm of Hairer, Nørsett & Wanner, *Solving ODEs I*
//! (2nd ed., 1993), section II.10, as implemented in Hairer's `dop853.f`:
//!
//! * error estimate: with sᵢ = atol + rtol·max(|yᵢ|, |ŷᵢ|),
//!   e₅ = Σⱼ erⱼ kⱼ and e₃ = Σⱼ (bⱼ − b̂ⱼ) kⱼ, the scaled error is
//!   `err = |h| · ‖e₅/s‖² / sqrt(n (‖e₅/s‖² + 0.01 ‖e₃/s‖²))`;
//! * controller: h_new = h / clamp(err^{1/8} / safe, 1/fac_max, 1/fac_min)
//!   with safe = 0.9, fac_min = 0.333, fac_max = 6 (β = 0, no Lund
//!   stabilisation, as Hairer's default), no increase right after a rejection;
//! * dense output: the continuous extension of degree 7 with three extra
//!   stages, evaluated by Hairer's `CONTD8` nesting. The extra stages are
//!   computed lazily, only for steps where the dense output is used.
//!
//! The tableau is data in [`super::dop853_tableau`].

use std::cell::{Cell, RefCell};

use super::dop853_tableau::{A, BHH, C, D, ER};
use super::{OdeSystem, Stats, Stepper};
use crate::error::IntegrationError;

/// The nonzero entries (j, aₛⱼ) of each row s of [`A`] (rows 0–15; row 12
/// holds the weights b), and how many there are: the stage loops skip the
/// zeros of the tableau without testing them.
const A_NONZERO: ([[(usize, f64); 16]; 16], [usize; 16]) = {
    let mut table = [[(0usize, 0.0f64); 16]; 16];
    let mut count = [0usize; 16];
    let mut s = 0;
    while s < 16 {
        let mut j = 0;
        while j < 16 {
            if A[s][j] != 0.0 {
                table[s][count[s]] = (j, A[s][j]);
                count[s] += 1;
            }
            j += 1;
        }
        s += 1;
    }
    (table, count)
};

/// The nonzero entries of row `s` of [`A`].
#[inline]
fn a_row(s: usize) -> &'static [(usize, f64)] {
    &A_NONZERO.0[s][..A_NONZERO.1[s]]
}

/// Dimensions up to this keep their stage sums in local arrays.
const SMALL: usize = 16;

/// Stage `j` of the stage storage `k` (n values each); with N > 0 (then
/// n = N) through a view of fixed-size rows, so that the loops over its
/// components have a constant length.
#[inline(always)]
fn lane<const N: usize>(k: &[f64], n: usize, j: usize) -> &[f64] {
    if N > 0 { &k.as_chunks::<N>().0[j] } else { &k[j * n..(j + 1) * n] }
}

/// Options of [`Dop853`].
#[derive(Clone, Debug, PartialEq)]
pub struct Dop853Options {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step (default: unlimited).
    pub h_max: f64,
    /// First step (default: Hairer's `HINIT` estimate).
    pub h_init: Option<f64>,
    /// Safety factor.
    pub safety: f64,
    /// Smallest step ratio h_new/h.
    pub fac_min: f64,
    /// Largest step ratio h_new/h.
    pub fac_max: f64,
}

impl Dop853Options {
    /// rtol = atol = `tol`, Hairer's defaults otherwise.
    pub fn with_tol(tol: f64) -> Self {
        Dop853Options {
            rtol: tol,
            atol: tol,
            h_max: f64::INFINITY,
            h_init: None,
            safety: 0.9,
            fac_min: 0.333,
            fac_max: 6.0,
        }
    }
}

/// The DOP853 integrator on a system `S`.
pub struct Dop853<S: OdeSystem<f64>> {
    sys: S,
    n: usize,
    opts: Dop853Options,
    t: f64,
    t_prev: f64,
    h: f64,
    y: Vec<f64>,
    y_prev: Vec<f64>,
    y_new: Vec<f64>,
    y_stage: Vec<f64>,
    /// Σⱼ aₛⱼ kⱼ of a stage, then Σⱼ bⱼ kⱼ of the step.
    incr: Vec<f64>,
    /// Σⱼ erⱼ kⱼ, the 5th-order error estimate.
    err5: Vec<f64>,
    /// Stages, `k[s·n + i]`; stage 0 holds f(t, y) (first same as last).
    k: Vec<f64>,
    facold: f64,
    reject: bool,
    stats: Cell<Stats>,
    dense: RefCell<DenseCache>,
}

struct DenseCache {
    /// Dense coefficients for the step that ends at `valid_for` (8·n).
    cont: Vec<f64>,
    /// Step counter the coefficients belong to (u64::MAX: none).
    valid_for: u64,
    /// Scratch for the extra stages (3·n) and a state.
    extra: Vec<f64>,
    scratch: Vec<f64>,
}

impl<S: OdeSystem<f64>> Dop853<S> {
    /// Starts at (t0, y0).
    pub fn new(sys: S, t0: f64, y0: &[f64], opts: Dop853Options) -> Result<Self, IntegrationError> {
        let n = sys.dim();
        if y0.len() != n {
            return Err(IntegrationError::InitialState(format!(
                "state has {} components, the system {}",
                y0.len(),
                n
            )));
        }
        if !y0.iter().all(|x| x.is_finite()) || !t0.is_finite() {
            return Err(IntegrationError::InitialState("non-finite initial state".into()));
        }
        if !(opts.rtol > 0.0 && opts.atol > 0.0 && opts.rtol < 1.0) {
            return Err(IntegrationError::InitialState(format!(
                "tolerances rtol = {}, atol = {} must be positive and below 1",
                opts.rtol, opts.atol
            )));
        }
        // Hairer's DOP853 refuses rtol ≤ 10·uround (uround ≈ 2.3·10⁻¹⁶):
        // below it the local error test compares roundoff with roundoff.
        let floor = 10.0 * f64::EPSILON;
        if opts.rtol <= floor {
            return Err(IntegrationError::ToleranceBelowPrecision {
                tol_log10: opts.rtol.log10(),
                bits: 53,
                floor_log10: floor.log10(),
            });
        }
        let mut s = Dop853 {
            sys,
            n,
            t: t0,
            t_prev: t0,
            h: 0.0,
            y: y0.to_vec(),
            y_prev: y0.to_vec(),
            y_new: vec![0.0; n],
            y_stage: vec![0.0; n],
            incr: vec![0.0; n],
            err5: vec![0.0; n],
            k: vec![0.0; 13 * n],
            facold: 1e-4,
            reject: false,
            stats: Cell::new(Stats::default()),
            dense: RefCell::new(DenseCache {
                cont: vec![0.0; 8 * n],
                valid_for: u64::MAX,
                extra: vec![0.0; 3 * n],
                scratch: vec![0.0; n],
            }),
            opts,
        };
        let (k0, _) = s.k.split_at_mut(n);
        s.sys.rhs(&t0, &s.y, k0);
        s.count_rhs(1);
        Ok(s)
    }

    fn count_rhs(&self, k: u64) {
        let mut st = self.stats.get();
        st.rhs_evaluations += k;
        self.stats.set(st);
    }

    /// Hairer's HINIT: a first step from the size of f and of f'.
    fn initial_step(&mut self, dir: f64, h_max: f64) -> f64 {
        let n = self.n;
        let (rtol, atol) = (self.opts.rtol, self.opts.atol);
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..n {
            let sk = atol + rtol * self.y[i].abs();
            dnf += (self.k[i] / sk).powi(2);
            dny += (self.y[i] / sk).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 { 1e-6 } else { (dny / dnf).sqrt() * 0.01 };
        h = h.min(h_max) * dir;
        for i in 0..n {
            self.y_stage[i] = self.y[i] + h * self.k[i];
        }
        let t1 = self.t + h;
        self.sys.rhs(&t1, &self.y_stage, &mut self.y_new);
        self.count_rhs(1);
        let mut der2 = 0.0;
        for i in 0..n {
            let sk = atol + rtol * self.y[i].abs();
            der2 += ((self.y_new[i] - self.k[i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h.abs();
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 { (h.abs() * 1e-3).max(1e-6) } else { (0.01 / der12).powf(1.0 / 8.0) };
        (100.0 * h.abs()).min(h1).min(h_max) * dir
    }

    /// y_stage = y + h Σⱼ aₛⱼ kⱼ, the increment summed first (as Hairer's code
    /// does: one rounding at the scale of y). With the stage a constant the
    /// row's nonzeros and their count are constants too, so the sum is
    /// unrolled with the coefficients as immediates (no table loads).
    #[inline(always)]
    fn stage_state<const N: usize, const STAGE: usize>(&mut self, h: f64) {
        let s = STAGE;
        let n = if N == 0 { self.n } else { N };
        // with n a small constant the sums live in registers
        let mut local = [0.0f64; SMALL];
        let incr = if N > 0 && N <= SMALL { &mut local[..n] } else { &mut self.incr[..n] };
        let row = a_row(s);
        // every row starts with a nonzero aₛ₀
        let (j0, a0) = row[0];
        for (v, &kv) in incr.iter_mut().zip(lane::<N>(&self.k, n, j0)) {
            *v = a0 * kv;
        }
        for &(j, a) in &row[1..] {
            for (v, &kv) in incr.iter_mut().zip(lane::<N>(&self.k, n, j)) {
                *v += a * kv;
            }
        }
        for ((ys, &y), &d) in self.y_stage[..n].iter_mut().zip(&self.y[..n]).zip(incr.iter()) {
            *ys = y + h * d;
        }
    }

    /// [`Stepper::step`] with n = N (N = 0: n = self.n).
    fn step_n<const N: usize>(&mut self, t_end: f64) -> Result<(), IntegrationError> {
        let n = if N == 0 { self.n } else { N };
        let span = t_end - self.t;
        if span == 0.0 {
            return Ok(());
        }
        let dir = span.signum();
        let h_max = self.opts.h_max.min(span.abs().max(f64::MIN_POSITIVE));
        if self.h == 0.0 {
            self.h = match self.opts.h_init {
                Some(h) => h.abs().min(h_max) * dir,
                None => self.initial_step(dir, h_max),
            };
        }
        let (rtol, atol) = (self.opts.rtol, self.opts.atol);
        loop {
            let mut h = self.h.abs().min(h_max) * dir;
            if 0.1 * h.abs() <= self.t.abs() * f64::EPSILON || h == 0.0 {
                return Err(IntegrationError::StepSizeUnderflow { t: self.t, h, tol: rtol });
            }
            // land exactly on t_end when close (Hairer: x + 1.01 h beyond xend)
            let last = (self.t + 1.01 * h - t_end) * dir > 0.0;
            if last {
                h = t_end - self.t;
            }
            macro_rules! stages {
                ($($s:literal)*) => {$(
                    self.stage_state::<N, $s>(h);
                    let ts = self.t + C[$s] * h;
                    let (_, rest) = self.k.split_at_mut($s * n);
                    self.sys.rhs(&ts, &self.y_stage, &mut rest[..n]);
                )*};
            }
            stages!(1 2 3 4 5 6 7 8 9 10 11);
            self.count_rhs(11);
            // new solution y + h Σ bⱼ kⱼ (b = A[12][0..12]) and the 5th-order
            // error Σ erⱼ kⱼ, in one pass over the stages
            let (mut local_b, mut local_e) = ([0.0f64; SMALL], [0.0f64; SMALL]);
            let (incr, e5s) = if N > 0 && N <= SMALL {
                (&mut local_b[..n], &mut local_e[..n])
            } else {
                (&mut self.incr[..n], &mut self.err5[..n])
            };
            // stage 0 has b₀ ≠ 0 and er₀ ≠ 0; stages 1–4 have both zero
            for ((v, e), &kv) in incr.iter_mut().zip(e5s.iter_mut()).zip(lane::<N>(&self.k, n, 0)) {
                *v = A[12][0] * kv;
                *e = ER[0] * kv;
            }
            for j in 5..12 {
                let (b, er) = (A[12][j], ER[j]);
                for ((v, e), &kv) in incr.iter_mut().zip(e5s.iter_mut()).zip(lane::<N>(&self.k, n, j)) {
                    *v += b * kv;
                    *e += er * kv;
                }
            }
            let mut err5 = 0.0;
            let mut err3 = 0.0;
            let mut finite = true;
            for i in 0..n {
                let yn = self.y[i] + h * incr[i];
                self.y_new[i] = yn;
                let sk = atol + rtol * self.y[i].abs().max(yn.abs());
                // b − b̂₃ = b − bhh at stages 0, 8, 11
                let mut e3 = incr[i];
                for &(j, bh) in &BHH {
                    e3 -= bh * lane::<N>(&self.k, n, j)[i];
                }
                err5 += (e5s[i] / sk).powi(2);
                err3 += (e3 / sk).powi(2);
                finite &= yn.is_finite();
            }
            let mut deno = err5 + 0.01 * err3;
            if deno <= 0.0 {
                deno = 1.0;
            }
            let err = h.abs() * err5 * (1.0 / (n as f64 * deno)).sqrt();
            if !err.is_finite() || !finite {
                // treat as a failed step with the smallest allowed ratio
                let mut st = self.stats.get();
                st.rejected_steps += 1;
                self.stats.set(st);
                self.h = h * self.opts.fac_min;
                self.reject = true;
                if self.h.abs() < f64::MIN_POSITIVE * 1e10 {
                    return Err(IntegrationError::NonFinite { t: self.t });
                }
                continue;
            }
            // err^(1/8)
            let fac11 = err.sqrt().sqrt().sqrt();
            let fac = (fac11 / self.opts.safety).clamp(1.0 / self.opts.fac_max, 1.0 / self.opts.fac_min);
            let mut h_new = h / fac;
            if err <= 1.0 {
                self.facold = err.max(1e-4);
                // accept: keep the old f(t, y) at index 12 for the dense output
                // and put f(t + h, y_new) at index 0 (first same as last)
                self.k.copy_within(0..n, 12 * n);
                let t_new = self.t + h;
                {
                    let (k0, _) = self.k.split_at_mut(n);
                    self.sys.rhs(&t_new, &self.y_new, k0);
                }
                self.count_rhs(1);
                // y_prev ← y ← y_new, by swaps
                std::mem::swap(&mut self.y_prev, &mut self.y);
                std::mem::swap(&mut self.y, &mut self.y_new);
                self.t_prev = self.t;
                self.t = if last { t_end } else { t_new };
                if h_new.abs() > h_max {
                    h_new = h_max * dir;
                }
                if self.reject {
                    h_new = h_new.abs().min(h.abs()) * dir;
                }
                self.reject = false;
                // a shortened last step should not shrink the next proposal
                self.h = if last { h_new.abs().max(self.h.abs()) * dir } else { h_new };
                let mut st = self.stats.get();
                st.accepted_steps += 1;
                self.stats.set(st);
                return Ok(());
            }
            h_new = h / (1.0 / self.opts.fac_min).min(fac11 / self.opts.safety);
            self.reject = true;
            let mut st = self.stats.get();
            st.rejected_steps += 1;
            self.stats.set(st);
            self.h = h_new;
        }
    }

    /// The statistics and the system, for callers that want them back.
    pub fn into_system(self) -> S {
        self.sys
    }

    fn ensure_dense(&self) {
        let step_id = self.stats.get().accepted_steps;
        let mut dc = self.dense.borrow_mut();
        if dc.valid_for == step_id {
            return;
        }
        let n = self.n;
        let h = self.t - self.t_prev;
        let k = &self.k;
        let y0 = &self.y_prev;
        // stages 13, 14, 15 (Hairer's 14, 15, 16) from the stages of the step,
        // where stage 12 is f(t + h, y_new), now stored at index 0 (FSAL) —
        // the old stage 0 was kept at index 12.
        let stage = |j: usize| -> &[f64] {
            match j {
                0 => &k[12 * n..13 * n],
                12 => &k[0..n],
                _ => &k[j * n..(j + 1) * n],
            }
        };
        let DenseCache { cont, extra, scratch, .. } = &mut *dc;
        for e in 0..3 {
            let s = 13 + e;
            let (done, rest) = extra.split_at_mut(e * n);
            // the increment Σⱼ aₛⱼ kⱼ first, as in stage_state
            let incr = &mut rest[..n];
            incr.fill(0.0);
            for (j, &a) in A[s][..s].iter().enumerate() {
                if a == 0.0 {
                    continue;
                }
                let kj: &[f64] = if j >= 13 { &done[(j - 13) * n..(j - 12) * n] } else { stage(j) };
                for (v, &kv) in incr.iter_mut().zip(kj) {
                    *v += a * kv;
                }
            }
            for ((sc, &y), &d) in scratch.iter_mut().zip(y0).zip(incr.iter()) {
                *sc = y + h * d;
            }
            let ts = self.t_prev + C[s] * h;
            self.sys.rhs(&ts, scratch, incr);
        }
        self.count_rhs(3);
        for i in 0..n {
            let ydiff = self.y[i] - y0[i];
            let bspl = h * stage(0)[i] - ydiff;
            cont[i] = y0[i];
            cont[n + i] = ydiff;
            cont[2 * n + i] = bspl;
            cont[3 * n + i] = ydiff - h * stage(12)[i] - bspl;
        }
        // h Σⱼ dᵣⱼ kⱼ, stage by stage over the components (the same sums in
        // the same order as component by component)
        for r in 0..4 {
            let acc = &mut cont[(4 + r) * n..(5 + r) * n];
            acc.fill(0.0);
            for (j, &d) in D[r].iter().enumerate() {
                if d == 0.0 {
                    continue;
                }
                let kj: &[f64] = if j >= 13 { &extra[(j - 13) * n..(j - 12) * n] } else { stage(j) };
                for (v, &kv) in acc.iter_mut().zip(kj) {
                    *v += d * kv;
                }
            }
            for v in acc.iter_mut() {
                *v *= h;
            }
        }
        dc.valid_for = step_id;
    }
}

impl<S: OdeSystem<f64>> Stepper<f64> for Dop853<S> {
    fn t(&self) -> &f64 {
        &self.t
    }
    fn y(&self) -> &[f64] {
        &self.y
    }
    fn t_prev(&self) -> &f64 {
        &self.t_prev
    }
    fn tolerance(&self) -> f64 {
        self.opts.rtol
    }
    fn stats(&self) -> Stats {
        self.stats.get()
    }

    fn step(&mut self, t_end: &f64) -> Result<(), IntegrationError> {
        // the dimensions of the crate's forms get code with n a constant (the
        // loops over components unrolled); others the same code with n read
        match self.n {
            4 => self.step_n::<4>(*t_end),
            6 => self.step_n::<6>(*t_end),
            9 => self.step_n::<9>(*t_end),
            _ => self.step_n::<0>(*t_end),
        }
    }

    fn start_f64(&self, out: &mut [f64]) -> bool {
        out.copy_from_slice(&self.y_prev);
        true
    }
    fn dense(&self, t: &f64, out: &mut [f64]) {
        self.ensure_dense();
        let dc = self.dense.borrow();
        let n = self.n;
        let h = self.t - self.t_prev;
        let s = if h == 0.0 { 1.0 } else { (t - self.t_prev) / h };
        let s1 = 1.0 - s;
        let c = &dc.cont;
        for i in 0..n {
            let conv = c[4 * n + i] + s * (c[5 * n + i] + s1 * (c[6 * n + i] + s * c[7 * n + i]));
            out[i] = c[i] + s * (c[n + i] + s1 * (c[2 * n + i] + s * (c[3 * n + i] + s1 * conv)));
        }
    }

    fn dense_derivative(&self, t: &f64, out: &mut [f64]) {
        self.ensure_dense();
        let dc = self.dense.borrow();
        let n = self.n;
        let h = self.t - self.t_prev;
        if h == 0.0 {
            out.copy_from_slice(&self.k[..n]);
            return;
        }
        let s = (t - self.t_prev) / h;
        let s1 = 1.0 - s;
        let c = &dc.cont;
        // d/ds of the CONTD8 nesting y = y₀ + s·L₁, L₁ = r₁ + (1−s)·L₂,
        // L₂ = r₂ + s·L₃, L₃ = r₃ + (1−s)·conv
        for i in 0..n {
            let (r1, r2, r3) = (c[n + i], c[2 * n + i], c[3 * n + i]);
            let (d4, d5, d6, d7) = (c[4 * n + i], c[5 * n + i], c[6 * n + i], c[7 * n + i]);
            let conv = d4 + s * (d5 + s1 * (d6 + s * d7));
            let dconv = d5 + s1 * (d6 + s * d7) + s * (-(d6 + s * d7) + s1 * d7);
            let l3 = r3 + s1 * conv;
            let dl3 = -conv + s1 * dconv;
            let l2 = r2 + s * l3;
            let dl2 = l3 + s * dl3;
            let l1 = r1 + s1 * l2;
            let dl1 = -l2 + s1 * dl2;
            out[i] = (l1 + s * dl1) / h;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{Limits, integrate_to};

    /// y' = A y for a fixed 2×2 rotation-plus-decay generator; exact solution
    /// by the matrix exponential.
    struct Linear;
    impl OdeSystem<f64> for Linear {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: &f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = -0.1 * y[0] + 2.0 * y[1];
            dy[1] = -2.0 * y[0] - 0.1 * y[1];
        }
    }
    fn linear_exact(t: f64) -> [f64; 2] {
        let d = (-0.1 * t).exp();
        [d * (2.0 * t).cos(), -d * (2.0 * t).sin()]
    }

    /// Non-autonomous: y' = cos t · y, y = exp(sin t). Exercises c₁₂ = c₁₃ = 1.
    struct NonAutonomous;
    impl OdeSystem<f64> for NonAutonomous {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, t: &f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = t.cos() * y[0];
        }
    }

    #[test]
    fn nonzero_rows_rebuild_the_tableau_and_start_at_stage_zero() {
        for (s, a_s) in A.iter().enumerate().skip(1) {
            let row = a_row(s);
            assert_eq!(row[0].0, 0, "row {s} must start with a nonzero a_s0");
            let mut rebuilt = [0.0f64; 16];
            for &(j, a) in row {
                rebuilt[j] = a;
            }
            assert_eq!(rebuilt.map(f64::to_bits), a_s.map(f64::to_bits), "row {s}");
        }
    }

    #[test]
    fn weights_vanish_at_stages_one_to_four() {
        // the step's b-sum and 5th-order error skip stages 1–4
        assert!(A[12][0].abs() > 0.0 && ER[0].abs() > 0.0);
        for j in 1..5 {
            assert!(A[12][j].abs() == 0.0 && ER[j].abs() == 0.0, "stage {j}");
        }
    }

    #[test]
    fn tableau_satisfies_order_conditions() {
        // row sums equal the nodes
        for s in 1..16 {
            let sum: f64 = A[s].iter().take(s).sum();
            assert!((sum - C[s]).abs() < 1e-13, "stage {s}: {sum} vs {}", C[s]);
        }
        // quadrature conditions Σ b c^q = 1/(q+1) up to q = 7 (order 8)
        for q in 0..8 {
            let s: f64 = (0..12).map(|j| A[12][j] * C[j].powi(q)).sum();
            assert!((s - 1.0 / f64::from(q + 1)).abs() < 1e-13, "q = {q}: {s}");
        }
        // b c^q with the matrix: Σ b_i a_ij c_j^q = 1/((q+1)(q+2)) up to q = 6
        for q in 0..7 {
            let mut s = 0.0;
            for i in 0..12 {
                for j in 0..i {
                    s += A[12][i] * A[i][j] * C[j].powi(q);
                }
            }
            let target = 1.0 / f64::from((q + 1) * (q + 2));
            assert!((s - target).abs() < 1e-12, "q = {q}: {s} vs {target}");
        }
        // exact data: the nodes c₁₂ = c₁₃ = 1 that a known peer gets wrong
        assert_eq!(C[11].to_bits(), 1f64.to_bits());
        assert_eq!(C[12].to_bits(), 1f64.to_bits());
    }

    #[test]
    fn global_error_shrinks_with_tolerance() {
        let mut last = f64::INFINITY;
        for tol in [1e-6, 1e-9, 1e-12] {
            let mut s = Dop853::new(Linear, 0.0, &[1.0, 0.0], Dop853Options::with_tol(tol)).unwrap();
            integrate_to(&mut s, &20.0, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
            let ex = linear_exact(20.0);
            let err = (s.y()[0] - ex[0]).abs().max((s.y()[1] - ex[1]).abs());
            assert!(err < 100.0 * tol, "tol {tol}: err {err}");
            assert!(err < last);
            last = err;
        }
    }

    #[test]
    fn non_autonomous_problem_is_solved_to_tolerance() {
        let mut s = Dop853::new(NonAutonomous, 0.0, &[1.0], Dop853Options::with_tol(1e-12)).unwrap();
        integrate_to(&mut s, &30.0, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        let err = (s.y()[0] - 30f64.sin().exp()).abs();
        assert!(err < 1e-10, "err {err}");
    }

    #[test]
    fn dense_output_matches_exact_solution_inside_steps() {
        let mut s = Dop853::new(Linear, 0.0, &[1.0, 0.0], Dop853Options::with_tol(1e-12)).unwrap();
        let mut worst: f64 = 0.0;
        let mut worst_d: f64 = 0.0;
        integrate_to(&mut s, &10.0, &Limits::default(), |st| {
            let (t0, t1) = (*st.t_prev(), *st.t());
            let mut out = [0.0; 2];
            let mut dout = [0.0; 2];
            for k in 0..=10 {
                let t = t0 + (t1 - t0) * f64::from(k) / 10.0;
                st.dense(&t, &mut out);
                st.dense_derivative(&t, &mut dout);
                let ex = linear_exact(t);
                worst = worst.max((out[0] - ex[0]).abs()).max((out[1] - ex[1]).abs());
                let mut f = [0.0; 2];
                Linear.rhs(&t, &ex, &mut f);
                worst_d = worst_d.max((dout[0] - f[0]).abs()).max((dout[1] - f[1]).abs());
            }
            std::ops::ControlFlow::Continue(())
        })
        .unwrap();
        assert!(worst < 1e-10, "dense error {worst}");
        assert!(worst_d < 1e-8, "dense derivative error {worst_d}");
        // at the step ends the dense output is the step itself
        let mut out = [0.0; 2];
        s.dense(&10.0, &mut out);
        assert_eq!(out[0].to_bits(), s.y()[0].to_bits());
    }

    #[test]
    fn max_steps_is_an_error_not_a_loop() {
        let mut s = Dop853::new(Linear, 0.0, &[1.0, 0.0], Dop853Options::with_tol(1e-12)).unwrap();
        let lim = Limits { max_steps: 5, timeout_seconds: None };
        let e = integrate_to(&mut s, &1e6, &lim, |_| std::ops::ControlFlow::Continue(())).unwrap_err();
        assert!(matches!(e, IntegrationError::MaxSteps { max_steps: 5, .. }), "{e}");
    }

    #[test]
    fn blow_up_gives_an_error() {
        struct Blow;
        impl OdeSystem<f64> for Blow {
            fn dim(&self) -> usize {
                1
            }
            fn rhs(&self, _t: &f64, y: &[f64], dy: &mut [f64]) {
                dy[0] = y[0] * y[0];
            }
        }
        let mut s = Dop853::new(Blow, 0.0, &[1.0], Dop853Options::with_tol(1e-10)).unwrap();
        let e = integrate_to(&mut s, &2.0, &Limits::default(), |_| std::ops::ControlFlow::Continue(()));
        assert!(e.is_err());
    }
}
