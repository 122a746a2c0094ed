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

/// A relative equilibrium with its stability.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct EquilibriumInfo {
    /// Q* (row-major).
    #[serde(rename = "Q")]
    pub q: [[f64; 3]; 3],
    /// Eigenvalues (re, im) of the linearised flow v̇ = Q*ᵀJ v, sorted by real part, largest first.
    pub eigenvalues: Vec<(f64, f64)>,
    /// All eigenvalues have negative real part.
    pub stable: bool,
    /// |w(Q*)| after Newton's polish.
    pub residual: f64,
}

/// Samples of the reduced root function along the curve |PB| = a.
const ROOT_SAMPLES: usize = 4096;

/// Every relative equilibrium of (sysQ) at the model's (a, ψ).
///
/// # Reduction to one dimension
/// w = 0 ⇔ a e₃ = P B with e₃ = Q e₃, B = Q b. Then e₃ = PB/a, and the
/// constraints |e₃| = 1, e₃·B = cos ψ become, for B ∈ S²,
///
/// F₁(B) = |PB|² − a² = 0,   F₂(B) = B·PB − a cos ψ = 0,
///
/// and Q follows from (e₃, B) (`q_from_e3_b`). Writing
/// B = cos χ β₀ + sin χ (cos ω β₁ + sin ω β₂), |PB|² = sin²χ (σ₁² cos²ω + σ₂² sin²ω) because
/// Pβ₀ = 0 and Pβ₁ ⊥ Pβ₂, so F₁ = 0 fixes sin χ = a/√(σ₁² cos²ω + σ₂² sin²ω) (where ≤ 1),
/// with two branches cos χ = ±√(1 − sin²χ). On each branch F₂ is a function of ω alone:
/// it is sampled at [`ROOT_SAMPLES`] points, every sign change is bracketed and bisected to
/// f64 resolution, and each root is polished by Newton's method on (sysQ) ([`newton`]). Roots
/// closer than 10⁻⁷ rad in Q are merged. Double roots (at a fold, where two equilibria merge)
/// are found only where the sampling sees the sign change.
pub fn all_equilibria(model: &Model<f64>, d: &crate::swimmer::Derived<f64>) -> Vec<EquilibriumInfo> {
    let pr = &model.params;
    let a = pr.a;
    let (s1, s2) = (d.sigma1, d.sigma2);
    let b_of = |omega: f64, branch: f64| -> Option<Vec3<f64>> {
        let rad = (s1 * omega.cos()).powi(2) + (s2 * omega.sin()).powi(2);
        let sc = a / rad.sqrt();
        if !(sc <= 1.0) {
            return None;
        }
        let cc = branch * (1.0 - sc * sc).max(0.0).sqrt();
        Some(d.beta[0].scale(&cc).add(&d.beta[1].scale(&(sc * omega.cos()))).add(&d.beta[2].scale(&(sc * omega.sin()))))
    };
    let f2 = |b: &Vec3<f64>| b.dot(&d.p.mul_vec(b)) - a * pr.cos_psi;
    let mut found: Vec<EquilibriumInfo> = Vec::new();
    for branch in [1.0, -1.0] {
        let n = ROOT_SAMPLES;
        let om = |k: usize| std::f64::consts::TAU * k as f64 / n as f64;
        let mut prev: Option<(f64, f64)> = None;
        for k in 0..=n {
            let w = om(k);
            let cur = b_of(w, branch).map(|b| (w, f2(&b)));
            if let (Some((w0, g0)), Some((w1, g1))) = (prev, cur) {
                if g0 == 0.0 || (g0 < 0.0) != (g1 < 0.0) {
                    // bisect
                    let (mut lo, mut hi, mut glo) = (w0, w1, g0);
                    for _ in 0..100 {
                        let mid = 0.5 * (lo + hi);
                        let Some(bm) = b_of(mid, branch) else { break };
                        let gm = f2(&bm);
                        if (gm < 0.0) == (glo < 0.0) {
                            lo = mid;
                            glo = gm;
                        } else {
                            hi = mid;
                        }
                        if hi - lo < 1e-15 {
                            break;
                        }
                    }
                    if let Some(b) = b_of(0.5 * (lo + hi), branch) {
                        let e3 = d.p.mul_vec(&b).scale(&(1.0 / a));
                        let guess = crate::dynamics::q_from_e3_b(&e3.normalize(), &b, pr);
                        if let Some(eq) = newton(model, &guess, 50) {
                            let dup = found.iter().any(|f| {
                                let q = Mat3(f.q);
                                crate::period::rotation_distance(&q, &eq.q) < 1e-7
                            });
                            if !dup {
                                let ev = eigenvalues(&linearisation(model, &eq.q));
                                let stable = ev.iter().all(|e| e.0 < 0.0);
                                found.push(EquilibriumInfo { q: eq.q.to_f64(), eigenvalues: ev, stable, residual: eq.residual });
                            }
                        }
                    }
                }
            }
            prev = cur;
        }
    }
    found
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

    #[test]
    fn small_a_inside_the_regime_has_one_stable_and_one_unstable_equilibrium() {
        let sw = Swimmer::paper_helix();
        let m = Model::new(sw.d.p.clone(), Params::new(0.005, 1.3).unwrap());
        let all = all_equilibria(&m, &sw.d);
        assert!(all.iter().all(|e| e.residual < 1e-13));
        assert_eq!(all.iter().filter(|e| e.stable).count(), 1, "{all:?}");
        // outside the regime at small a: none
        let m = Model::new(sw.d.p.clone(), Params::new(0.005, 0.2).unwrap());
        assert!(all_equilibria(&m, &sw.d).is_empty());
        // above σ₁ there can be none: |PB| ≤ σ₁ < a
        let m = Model::new(sw.d.p.clone(), Params::new(0.3, 1.3).unwrap());
        assert!(all_equilibria(&m, &sw.d).is_empty());
    }
}
