//! Periodic orbits of (sysQ) on SO(3): the swimmer's [`CycleProblem`].
//!
//! # The variational equation of (sysQ)
//!
//! (sysQ) is Q̇ = \[w(Q)×\] Q with w(Q) = a Q e₃ − P Q b, b = (sin ψ, 0, cos ψ).
//! Perturb a solution in the right chart, Q(t) exp(\[v(t)×\]), v small. To
//! first order w(Q(I + \[v×\])) = w + a Q \[v×\] e₃ − P Q \[v×\] b = w + J v with
//! J = −a Q \[e₃×\] + P Q \[b×\] (the Jacobian of [`crate::fixed_points`]).
//! Differentiating, Q̇(I + \[v×\]) + Q \[v̇×\] = \[(w + Jv)×\] Q (I + \[v×\]);
//! the zeroth order cancels, \[w×\]Q\[v×\] appears on both sides, and
//! what remains is Q \[v̇×\] = \[(Jv)×\] Q, i.e. \[v̇×\] = Qᵀ\[(Jv)×\]Q = \[(QᵀJv)×\]:
//!
//! v̇ = A(t) v,  A(t) = Qᵀ J = −a \[e₃×\] + (Qᵀ P Q) \[b×\].
//!
//! The monodromy Φ(T) (Φ̇ = AΦ, Φ(0) = I) maps a perturbation of Q(0) in
//! the chart at Q(0) to the perturbation of Q(T) in the chart at Q(T); on a
//! cycle both charts are at the same point and Φ(T) is the 3×3 monodromy
//! on so(3). Its trivial eigenvalue 1 belongs to the velocity in the chart,
//! f(Q) = Qᵀ w(Q) = a e₃ − (QᵀPQ) b, since Φ(T) f(Q(0)) = f(Q(T)).
//!
//! The derivative in the parameter p, Q(t) exp(\[δp s(t)×\]), obeys the same
//! equation with a source: ṡ = A s + Qᵀ ∂w/∂p, s(0) = 0, where
//! Qᵀ∂w/∂a = e₃, and Qᵀ∂w/∂ψ = −(QᵀPQ) b′, b′ = (cos ψ, 0, −sin ψ). In ln a,
//! the source is a e₃.
//!
//! Liouville: tr A = tr((QᵀPQ)\[b×\]) = tr(P \[B×\]) with B = Q b (the trace
//! of \[e₃×\] is 0), so det Φ(T) = exp ∮ tr(P\[B×\]) dt; this integral is a
//! component of its own, and it fixes the product of the non-trivial
//! multipliers to full relative accuracy even when it is 10⁻¹⁵⁰
//! ([`super::floquet`]).
//!
//! The unit quaternion q with Q(q) = Q is integrated alongside by
//! (quaternion form), q̇ = ½ Fᵀ(q) w, from the canonical lift of Q(0): its
//! end value tells whether the cycle closes in the double cover
//! (q(T) = q(0)) or is symmetric (q(T) = −q(0), the case of every small-a
//! cycle of the paper's helix, section 6.3).
//!
//! State (23 components): Q e₁, Q e₃ (as [`crate::dynamics::QColumns`]),
//! Φ row-major, s, q, ∫ tr A.

use nalgebra::{DMatrix, DVector};

use super::error::OrbitError;
use super::problem::{CycleProblem, Flow};
use crate::dynamics::{Params, rotation_to_quat};
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::{Limits, OdeSystem, Stepper, integrate_to};
use crate::linalg::{Mat3, Vec3};
use crate::swimmer::Swimmer;

/// Which parameter a swimmer branch is continued in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SwimmerParam {
    /// The cone angle ψ (radians).
    Psi,
    /// ln a: steps are uniform across decades of the Mason number.
    LnA,
}

/// The swimmer's cycles at (a, ψ), continued in one of them.
#[derive(Clone, Debug)]
pub struct SwimmerCycles {
    /// P = M₂₂\[m×\].
    pub p: Mat3<f64>,
    /// Mason number a.
    pub a: f64,
    /// Cone angle ψ.
    pub psi: f64,
    /// The continuation parameter.
    pub param: SwimmerParam,
    /// DOP853 tolerance (rtol = atol) of the flow and its variational equations.
    pub tol: f64,
    /// Step and time budget of each integration.
    pub limits: Limits,
}

impl SwimmerCycles {
    /// The swimmer `sw` at (a, ψ), continued in `param`, integrated at `tol`.
    pub fn new(sw: &Swimmer, a: f64, psi: f64, param: SwimmerParam, tol: f64) -> Result<Self, OrbitError> {
        Params::<f64>::new(a, psi)?;
        if !(tol > 0.0 && tol < 1e-3) {
            return Err(OrbitError::Options(format!("integration tolerance {tol} must lie in (0, 1e-3)")));
        }
        Ok(SwimmerCycles { p: sw.d.p.clone(), a, psi, param, tol, limits: Limits::default() })
    }
    /// The model's w(Q) = a Q e₃ − P Q b.
    pub fn w(&self, q: &Mat3<f64>) -> Vec3<f64> {
        let (s, c) = self.psi.sin_cos();
        let b = q.col(0).scale(&s).axpy(&c, &q.col(2));
        q.col(2).scale(&self.a).sub(&self.p.mul_vec(&b))
    }
    fn system(&self) -> Variational {
        let (s, c) = self.psi.sin_cos();
        Variational { p: self.p.0, a: self.a, sin_psi: s, cos_psi: c, param: self.param }
    }
}

/// The 23-component system: (sysQ) on two columns, its variational
/// equation, the parameter derivative, the quaternion lift and ∫ tr A.
#[derive(Clone, Copy, Debug)]
pub struct Variational {
    p: [[f64; 3]; 3],
    a: f64,
    sin_psi: f64,
    cos_psi: f64,
    param: SwimmerParam,
}

fn cross(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
}
fn mv(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

impl OdeSystem<f64> for Variational {
    fn dim(&self) -> usize {
        23
    }
    fn rhs(&self, _t: &f64, y: &[f64], dy: &mut [f64]) {
        let c1 = [y[0], y[1], y[2]];
        let c3 = [y[3], y[4], y[5]];
        let c2 = cross(c3, c1);
        let (s, c, a) = (self.sin_psi, self.cos_psi, self.a);
        let bb = [0, 1, 2].map(|i| s * c1[i] + c * c3[i]);
        let pb = mv(&self.p, bb);
        let w = [0, 1, 2].map(|i| a * c3[i] - pb[i]);
        let d1 = cross(w, c1);
        let d3 = cross(w, c3);
        dy[0..3].copy_from_slice(&d1);
        dy[3..6].copy_from_slice(&d3);
        // K = Qᵀ P Q, Q = [c1 c2 c3]
        let cols = [c1, c2, c3];
        let pc = cols.map(|col| mv(&self.p, col));
        let mut k = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                k[i][j] = cols[i][0] * pc[j][0] + cols[i][1] * pc[j][1] + cols[i][2] * pc[j][2];
            }
        }
        // A = K [b×] − a [e₃×], [b×] = [[0, −c, 0], [c, 0, −s], [0, s, 0]]
        let bx = [[0.0, -c, 0.0], [c, 0.0, -s], [0.0, s, 0.0]];
        let mut am = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                am[i][j] = k[i][0] * bx[0][j] + k[i][1] * bx[1][j] + k[i][2] * bx[2][j];
            }
        }
        am[0][1] += a;
        am[1][0] -= a;
        // Φ̇ = A Φ
        for i in 0..3 {
            for j in 0..3 {
                dy[6 + 3 * i + j] = am[i][0] * y[6 + j] + am[i][1] * y[9 + j] + am[i][2] * y[12 + j];
            }
        }
        // ṡ = A s + source
        let sv = [y[15], y[16], y[17]];
        let src = match self.param {
            SwimmerParam::LnA => [0.0, 0.0, a],
            SwimmerParam::Psi => {
                let bp = [c, 0.0, -s];
                let kb = mv(&k, bp);
                [-kb[0], -kb[1], -kb[2]]
            }
        };
        let asv = mv(&am, sv);
        for i in 0..3 {
            dy[15 + i] = asv[i] + src[i];
        }
        // q̇ = ½ Fᵀ(q) w, as in QuatForm
        let (q1, q2, q3, q4) = (y[18], y[19], y[20], y[21]);
        let (u1, u2, u3) = (w[0], w[1], w[2]);
        dy[18] = 0.5 * (q4 * u1 + q3 * u2 - q2 * u3);
        dy[19] = 0.5 * (-q3 * u1 + q4 * u2 + q1 * u3);
        dy[20] = 0.5 * (q2 * u1 - q1 * u2 + q4 * u3);
        dy[21] = 0.5 * (-q1 * u1 - q2 * u2 - q3 * u3);
        dy[22] = am[0][0] + am[1][1] + am[2][2];
    }
}

/// The rotation nearest the columns (Gram–Schmidt on Q e₃, then Q e₁):
/// removes the O(tol) drift of the integrated columns from SO(3).
pub fn rotation_from_columns(c1: [f64; 3], c3: [f64; 3]) -> Mat3<f64> {
    let e3 = Vec3(c3).normalize();
    let e1 = Vec3(c1).axpy(&-Vec3(c1).dot(&e3), &e3).normalize();
    Mat3::from_cols(&e1, &e3.cross(&e1), &e3)
}

impl CycleProblem for SwimmerCycles {
    type State = Mat3<f64>;
    fn dim(&self) -> usize {
        3
    }
    fn param(&self) -> f64 {
        match self.param {
            SwimmerParam::Psi => self.psi,
            SwimmerParam::LnA => self.a.ln(),
        }
    }
    fn with_param(&self, p: f64) -> Result<Self, OrbitError> {
        let mut s = self.clone();
        match self.param {
            SwimmerParam::Psi => s.psi = p,
            SwimmerParam::LnA => s.a = p.exp(),
        }
        Params::<f64>::new(s.a, s.psi)?;
        Ok(s)
    }
    fn param_valid(&self, p: f64) -> bool {
        match self.param {
            SwimmerParam::Psi => p > 0.0 && p < std::f64::consts::PI,
            SwimmerParam::LnA => p.is_finite() && p.exp() > 0.0 && p.exp().is_finite(),
        }
    }
    fn param_name(&self) -> &'static str {
        match self.param {
            SwimmerParam::Psi => "psi",
            SwimmerParam::LnA => "ln a",
        }
    }
    fn flow(&self, x: &Mat3<f64>, t: f64) -> Result<Flow<Mat3<f64>>, OrbitError> {
        let sys = self.system();
        let mut y0 = vec![0.0; 23];
        y0[0..3].copy_from_slice(&x.col(0).0);
        y0[3..6].copy_from_slice(&x.col(2).0);
        for i in 0..3 {
            y0[6 + 4 * i] = 1.0;
        }
        y0[18..22].copy_from_slice(&rotation_to_quat(x));
        let mut st = Dop853::new(sys, 0.0, &y0, Dop853Options::with_tol(self.tol))?;
        integrate_to(&mut st, &t, &self.limits, |_| std::ops::ControlFlow::Continue(()))?;
        let y = st.y();
        if !y.iter().all(|v| v.is_finite()) {
            return Err(crate::error::IntegrationError::NonFinite { t: *st.t() }.into());
        }
        let end = rotation_from_columns([y[0], y[1], y[2]], [y[3], y[4], y[5]]);
        let monodromy = DMatrix::from_row_slice(3, 3, &y[6..15]);
        let dparam = DVector::from_row_slice(&y[15..18]);
        let velocity_end = DVector::from_vec(self.velocity(&end));
        Ok(Flow {
            velocity_start: DVector::from_vec(self.velocity(x)),
            end,
            monodromy,
            dparam,
            velocity_end,
            log_det: y[22],
            cover_end: y[18..22].to_vec(),
            steps: st.stats().accepted_steps,
        })
    }
    fn retract(&self, x: &Mat3<f64>, v: &[f64]) -> Mat3<f64> {
        x.mul_mat(&Mat3::exp_so3(&Vec3([v[0], v[1], v[2]])))
    }
    fn chart(&self, x: &Mat3<f64>, y: &Mat3<f64>) -> Vec<f64> {
        x.transpose().mul_mat(y).log_so3().0.to_vec()
    }
    fn velocity(&self, x: &Mat3<f64>) -> Vec<f64> {
        x.tr_mul_vec(&self.w(x)).0.to_vec()
    }
    fn cover_sign(&self, flow: &Flow<Mat3<f64>>, next: &Mat3<f64>) -> i8 {
        let q = rotation_to_quat(next);
        let dot: f64 = q.iter().zip(&flow.cover_end).map(|(a, b)| a * b).sum();
        if dot >= 0.0 { 1 } else { -1 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The monodromy and the parameter derivative agree with central finite
    /// differences of the flow (a test of the derivation above).
    #[test]
    fn variational_data_match_finite_differences() {
        let sw = Swimmer::paper_helix();
        for param in [SwimmerParam::Psi, SwimmerParam::LnA] {
            let pr = SwimmerCycles::new(&sw, 0.3, 0.8, param, 1e-13).unwrap();
            let x = Mat3::exp_so3(&Vec3([0.3, -1.1, 0.6]));
            let t = 7.0;
            let f = pr.flow(&x, t).unwrap();
            let h = 1e-6;
            for j in 0..3 {
                let mut v = [0.0; 3];
                v[j] = h;
                let yp = pr.flow(&pr.retract(&x, &v), t).unwrap().end;
                v[j] = -h;
                let ym = pr.flow(&pr.retract(&x, &v), t).unwrap().end;
                let dp = pr.chart(&f.end, &yp);
                let dm = pr.chart(&f.end, &ym);
                for i in 0..3 {
                    let fd = (dp[i] - dm[i]) / (2.0 * h);
                    assert!((fd - f.monodromy[(i, j)]).abs() < 1e-6, "Φ[{i}{j}] {fd} vs {}", f.monodromy[(i, j)]);
                }
            }
            let p0 = pr.param();
            let yp = pr.with_param(p0 + h).unwrap().flow(&x, t).unwrap().end;
            let ym = pr.with_param(p0 - h).unwrap().flow(&x, t).unwrap().end;
            let (dp, dm) = (pr.chart(&f.end, &yp), pr.chart(&f.end, &ym));
            for i in 0..3 {
                let fd = (dp[i] - dm[i]) / (2.0 * h);
                assert!((fd - f.dparam[i]).abs() < 1e-6, "{param:?} s[{i}] {fd} vs {}", f.dparam[i]);
            }
            // Liouville
            let det = f.monodromy.determinant();
            assert!((det.ln() - f.log_det).abs() < 1e-9, "{} vs {}", det.ln(), f.log_det);
            // the quaternion lift ends on ±quat(end)
            let q = rotation_to_quat(&f.end);
            let dot: f64 = q.iter().zip(&f.cover_end).map(|(a, b)| a * b).sum();
            assert!((dot.abs() - 1.0).abs() < 1e-9);
        }
    }
}
