//! Cycles of a vector field on ℝⁿ: the generic [`CycleProblem`] for any
//! parameterised field with its Jacobian, and a planar field with a known
//! fold of limit cycles to test the machinery on.

use nalgebra::{DMatrix, DVector};

use super::error::OrbitError;
use super::problem::{CycleProblem, Flow};
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::{Limits, OdeSystem, Stepper, integrate_to};

/// A parameterised vector field ẋ = f(x, p) with its derivatives.
pub trait VectorField: Clone + Sync + Send {
    /// n.
    fn dim(&self) -> usize;
    /// f(x, p).
    fn f(&self, x: &[f64], p: f64, out: &mut [f64]);
    /// ∂f/∂x, row-major n×n.
    fn jacobian(&self, x: &[f64], p: f64, out: &mut [f64]);
    /// ∂f/∂p.
    fn dfdp(&self, x: &[f64], p: f64, out: &mut [f64]);
    /// Name of p.
    fn param_name(&self) -> &'static str;
}

/// Cycles of a [`VectorField`] at parameter `p`.
#[derive(Clone, Debug)]
pub struct EuclideanCycles<F> {
    /// The field.
    pub field: F,
    /// The parameter.
    pub p: f64,
    /// DOP853 tolerance.
    pub tol: f64,
    /// Integration budget.
    pub limits: Limits,
}

impl<F: VectorField> EuclideanCycles<F> {
    /// The field at `p`, integrated at `tol`.
    pub fn new(field: F, p: f64, tol: f64) -> Self {
        EuclideanCycles { field, p, tol, limits: Limits::default() }
    }
}

/// x, Φ (row-major), s, ∫ tr ∂f/∂x.
struct EuclidVariational<'a, F> {
    field: &'a F,
    p: f64,
}

impl<F: VectorField> OdeSystem<f64> for EuclidVariational<'_, F> {
    fn dim(&self) -> usize {
        let n = self.field.dim();
        n + n * n + n + 1
    }
    fn rhs(&self, _t: &f64, y: &[f64], dy: &mut [f64]) {
        let n = self.field.dim();
        let x = &y[..n];
        self.field.f(x, self.p, &mut dy[..n]);
        let mut j = vec![0.0; n * n];
        self.field.jacobian(x, self.p, &mut j);
        let phi = &y[n..n + n * n];
        for i in 0..n {
            for k in 0..n {
                let mut acc = 0.0;
                for l in 0..n {
                    acc += j[i * n + l] * phi[l * n + k];
                }
                dy[n + i * n + k] = acc;
            }
        }
        let mut src = vec![0.0; n];
        self.field.dfdp(x, self.p, &mut src);
        let s = &y[n + n * n..2 * n + n * n];
        for i in 0..n {
            let mut acc = src[i];
            for l in 0..n {
                acc += j[i * n + l] * s[l];
            }
            dy[n + n * n + i] = acc;
        }
        dy[2 * n + n * n] = (0..n).map(|i| j[i * n + i]).sum();
    }
}

impl<F: VectorField> CycleProblem for EuclideanCycles<F> {
    type State = Vec<f64>;
    fn dim(&self) -> usize {
        self.field.dim()
    }
    fn param(&self) -> f64 {
        self.p
    }
    fn with_param(&self, p: f64) -> Result<Self, OrbitError> {
        if !p.is_finite() {
            return Err(OrbitError::Options(format!("parameter {p} is not finite")));
        }
        let mut s = self.clone();
        s.p = p;
        Ok(s)
    }
    fn param_valid(&self, p: f64) -> bool {
        p.is_finite()
    }
    fn param_name(&self) -> &'static str {
        self.field.param_name()
    }
    fn flow(&self, x: &Vec<f64>, t: f64) -> Result<Flow<Vec<f64>>, OrbitError> {
        let n = self.field.dim();
        let sys = EuclidVariational { field: &self.field, p: self.p };
        let mut y0 = vec![0.0; sys.dim()];
        y0[..n].copy_from_slice(x);
        for i in 0..n {
            y0[n + i * n + i] = 1.0;
        }
        let mut st = Dop853::new(&sys, 0.0, &y0, Dop853Options::with_tol(self.tol))?;
        integrate_to(&mut st, &t, &self.limits, |_| std::ops::ControlFlow::Continue(()))?;
        let y = st.y();
        let end = y[..n].to_vec();
        let velocity_end = DVector::from_vec(self.velocity(&end));
        Ok(Flow {
            velocity_start: DVector::from_vec(self.velocity(x)),
            monodromy: DMatrix::from_row_slice(n, n, &y[n..n + n * n]),
            dparam: DVector::from_row_slice(&y[n + n * n..2 * n + n * n]),
            log_det: y[2 * n + n * n],
            velocity_end,
            end,
            cover_end: Vec::new(),
            steps: st.stats().accepted_steps,
        })
    }
    fn retract(&self, x: &Vec<f64>, v: &[f64]) -> Vec<f64> {
        x.iter().zip(v).map(|(a, b)| a + b).collect()
    }
    fn chart(&self, x: &Vec<f64>, y: &Vec<f64>) -> Vec<f64> {
        y.iter().zip(x).map(|(a, b)| a - b).collect()
    }
    fn velocity(&self, x: &Vec<f64>) -> Vec<f64> {
        let mut out = vec![0.0; self.field.dim()];
        self.field.f(x, self.p, &mut out);
        out
    }
}

/// The planar field ṙ = r g(r), θ̇ = 1 + b r², g = μ + r² − r⁴, in
/// Cartesian coordinates: ẋ = x g − (1 + b r²) y, ẏ = y g + (1 + b r²) x.
///
/// Its cycles are the circles r = R with μ = R⁴ − R² (R² ≥ 0), of period
/// T = 2π/(1 + bR²) and non-trivial multiplier exp(T (2R² − 4R⁴)) (the
/// divergence 2g + r g′ integrated over the cycle): for μ ∈ (−¼, 0) an
/// unstable inner and a stable outer cycle, which meet in a fold of cycles
/// at μ = −¼, R² = ½, where the multiplier is exactly 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoldOfCycles {
    /// The twist b of θ̇ = 1 + b r² (b > −1/R² keeps the rotation going).
    pub twist: f64,
}

impl FoldOfCycles {
    /// μ(R) on the cycle of radius R.
    pub fn mu_of_radius(r: f64) -> f64 {
        r.powi(4) - r * r
    }
    /// The period of the cycle of radius R.
    pub fn period_of_radius(&self, r: f64) -> f64 {
        2.0 * std::f64::consts::PI / (1.0 + self.twist * r * r)
    }
    /// The non-trivial multiplier of the cycle of radius R.
    pub fn multiplier_of_radius(&self, r: f64) -> f64 {
        (self.period_of_radius(r) * (2.0 * r * r - 4.0 * r.powi(4))).exp()
    }
}

impl VectorField for FoldOfCycles {
    fn dim(&self) -> usize {
        2
    }
    fn f(&self, x: &[f64], mu: f64, out: &mut [f64]) {
        let r2 = x[0] * x[0] + x[1] * x[1];
        let g = mu + r2 - r2 * r2;
        let om = 1.0 + self.twist * r2;
        out[0] = x[0] * g - om * x[1];
        out[1] = x[1] * g + om * x[0];
    }
    fn jacobian(&self, x: &[f64], mu: f64, out: &mut [f64]) {
        let (px, py) = (x[0], x[1]);
        let r2 = px * px + py * py;
        let g = mu + r2 - r2 * r2;
        let om = 1.0 + self.twist * r2;
        let dg = 2.0 * (1.0 - 2.0 * r2); // ∂g/∂x = dg·x, ∂g/∂y = dg·y
        let dom = 2.0 * self.twist;
        out[0] = g + px * dg * px - py * dom * px;
        out[1] = px * dg * py - om - py * dom * py;
        out[2] = py * dg * px + om + px * dom * px;
        out[3] = g + py * dg * py + px * dom * py;
    }
    fn dfdp(&self, x: &[f64], _mu: f64, out: &mut [f64]) {
        out[0] = x[0];
        out[1] = x[1];
    }
    fn param_name(&self) -> &'static str {
        "mu"
    }
}
