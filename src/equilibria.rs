//! Relative equilibria of (sysQ): rotations Q with w(Q) = a Q e₃ − P Q b = 0,
//! for which Q is constant and the body turns with the field.
//!
//! Newton's method works in the chart Q exp(\[v×\]): w(Q exp\[v×\]) =
//! w(Q) + J v + O(v²) with J = −a Q \[e₃×\] + P Q \[b×\]. The linearised flow
//! about an equilibrium Q* is v̇ = Q*ᵀ J v, whose eigenvalues decide
//! stability.

use crate::dynamics::Model;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;

/// A relative equilibrium found by Newton's method.
#[derive(Clone, Debug)]
pub struct Equilibrium<R> {
    /// The rotation Q*.
    pub q: Mat3<R>,
    /// |w(Q*)| at convergence.
    pub residual: R,
    /// Newton iterations.
    pub iterations: u32,
}

/// w(Q) and its Jacobian J in the chart Q exp(\[v×\]).
pub fn w_and_jacobian<R: Real>(model: &Model<R>, q: &Mat3<R>) -> (Vec3<R>, Mat3<R>) {
    let pr = &model.params;
    let w = model.w(&q.col(0), &q.col(2));
    let prec = q.prec();
    let e3x = Vec3::<R>::basis(2, prec).cross_matrix();
    let bx = pr.b().cross_matrix();
    let j = q.mul_mat(&e3x).scale(&(-pr.a.clone())).add(&model.p.mul_mat(&q.mul_mat(&bx)));
    (w, j)
}

/// Newton's method from `guess`; `None` when it does not converge to the
/// working precision in `max_iter` iterations.
pub fn newton<R: Real>(model: &Model<R>, guess: &Mat3<R>, max_iter: u32) -> Option<Equilibrium<R>> {
    let prec = guess.prec();
    let tol = R::epsilon(prec) * &R::from_f64(64.0, prec) * &(model.params.a.abs().max_of(model.p.max_abs()));
    let mut q = guess.clone();
    let mut last = R::from_f64(f64::INFINITY, prec);
    for it in 0..max_iter {
        let (w, j) = w_and_jacobian(model, &q);
        let r = w.norm();
        if r <= tol {
            return Some(Equilibrium { q, residual: r, iterations: it });
        }
        // stalled at the round-off floor after quadratic convergence
        if it > 3 && r >= last && r < tol.clone() * &R::from_f64(1e6, prec) {
            return Some(Equilibrium { q, residual: r, iterations: it });
        }
        last = r;
        let v = j.inverse()?.mul_vec(&w).neg();
        if !v.is_finite() {
            return None;
        }
        q = q.mul_mat(&Mat3::exp_so3(&v));
    }
    None
}

/// The matrix of the linearised flow v̇ = Q*ᵀ J v about an equilibrium.
pub fn linearisation<R: Real>(model: &Model<R>, q: &Mat3<R>) -> Mat3<R> {
    let (_, j) = w_and_jacobian(model, q);
    q.transpose().mul_mat(&j)
}

/// Eigenvalues (re, im) of a 3×3 matrix, in f64 (nalgebra).
pub fn eigenvalues<R: Real>(m: &Mat3<R>) -> Vec<(f64, f64)> {
    let mm = crate::linalg::na::mat3(&Mat3(m.to_f64()));
    let mut ev: Vec<(f64, f64)> = mm.complex_eigenvalues().iter().map(|c| (c.re, c.im)).collect();
    ev.sort_by(|a, b| b.0.total_cmp(&a.0).then(b.1.total_cmp(&a.1)));
    ev
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Params;
    use crate::swimmer::Swimmer;

    #[test]
    fn newton_finds_a_zero_of_the_vector_field() {
        let sw = Swimmer::paper_helix();
        let m = Model::new(sw.d.p.clone(), Params::new(0.01, 1.5).unwrap());
        // guess: B = β₀, e₃ on the cone around it
        let d = &sw.d;
        let (s, c) = (1.5f64.sin(), 1.5f64.cos());
        let lam = d.zeta + std::f64::consts::FRAC_PI_2;
        let e3 = d.beta[0].scale(&c).add(&d.beta[1].scale(&(s * lam.cos())).add(&d.beta[2].scale(&(s * lam.sin()))));
        let guess = crate::dynamics::q_from_e3_b(&e3, &d.beta[0], &m.params);
        let eq = newton(&m, &guess, 50).unwrap();
        assert!(eq.residual < 1e-14);
        assert!(m.q_dot(&eq.q).max_abs() < 1e-13);
    }
}
