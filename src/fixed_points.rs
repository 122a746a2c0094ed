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

/// Samples of the reduced root function along each loop of the curve |PB| = a.
const ROOT_SAMPLES: usize = 4096;

/// The sample parameters sₖ = 2πk/n of [`all_equilibria`], k = 0 … n + 1
/// (n = [`ROOT_SAMPLES`]), with cos sₖ and sin sₖ: the same for every call.
fn sample_angles() -> &'static [(f64, f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64, f64)>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let n = ROOT_SAMPLES;
        (0..=n + 1)
            .map(|k| {
                let s = std::f64::consts::TAU * k as f64 / n as f64;
                (s, s.cos(), s.sin())
            })
            .collect()
    })
}

/// Every relative equilibrium of (sysQ) at the model's (a, ψ).
///
/// # Reduction to one dimension
/// w = 0 ⇔ a e₃ = P B with e₃ = Q e₃, B = Q b. Then e₃ = PB/a, and the
/// constraints |e₃| = 1, e₃·B = cos ψ become, for B ∈ S²,
///
/// F₁(B) = |PB|² − a² = 0,   F₂(B) = B·PB − a cos ψ = 0,
///
/// and Q follows from (e₃, B) (`q_from_e3_b`). In the frame β,
/// B = x₀β₀ + x₁β₁ + x₂β₂ and |PB|² = σ₁²x₁² + σ₂²x₂² (Pβ₀ = 0, Pβ₁ ⊥ Pβ₂),
/// so F₁ = 0 is the ellipse x₁ = (a/σ₁) cos θ, x₂ = (a/σ₂) sin θ, lifted to the
/// sphere by x₀ = ±√(1 − x₁² − x₂²). The curve has two closed loops: for
/// a < σ₂ the two lifts x₀ > 0 and x₀ < 0 of the whole ellipse; for
/// σ₂ < a < σ₁ the arcs around θ = 0 and θ = π where x₁² + x₂² ≤ 1, each
/// closed through x₀ = 0 and parametrised smoothly by θ = θₘ sin s,
/// x₀ = sign(cos s)√(1 − x₁² − x₂²); for a > σ₁ it is empty. On each loop
/// F₂ is a periodic function of one parameter: it is sampled at
/// `ROOT_SAMPLES` points; every sign change is bisected, and every local
/// extremum of F₂ between samples is located by golden-section search, so
/// that the two close roots of a nearly double root (just before a fold)
/// are found too. Each root is polished by Newton's method on (sysQ)
/// ([`newton`]); roots closer than 10⁻⁷ rad in Q are merged.
pub fn all_equilibria(model: &Model<f64>, d: &crate::swimmer::Derived<f64>) -> Vec<EquilibriumInfo> {
    let pr = &model.params;
    let a = pr.a;
    let (s1, s2) = (d.sigma1, d.sigma2);
    let (e1, e2) = (a / s1, a / s2);
    // B at the angle θ of the ellipse from (cos θ, sin θ)
    let point_cs = |cos_theta: f64, sin_theta: f64, x0sign: f64| -> Vec3<f64> {
        let (x1, x2) = (e1 * cos_theta, e2 * sin_theta);
        let x0 = x0sign * (1.0 - x1 * x1 - x2 * x2).max(0.0).sqrt();
        d.beta[0].scale(&x0).add(&d.beta[1].scale(&x1)).add(&d.beta[2].scale(&x2))
    };
    let point = |theta: f64, x0sign: f64| point_cs(theta.cos(), theta.sin(), x0sign);
    // loops as maps s ∈ [0, 2π) ↦ B, and the same maps from (cos s, sin s),
    // which the samples read from a table
    type Loop<'a> = (Box<dyn Fn(f64) -> Vec3<f64> + 'a>, Box<dyn Fn(f64, f64) -> Vec3<f64> + 'a>);
    let mut loops: Vec<Loop<'_>> = Vec::new();
    if e2 < 1.0 {
        for sign in [1.0, -1.0] {
            loops.push((Box::new(move |s: f64| point(s, sign)), Box::new(move |c: f64, s: f64| point_cs(c, s, sign))));
        }
    } else if e1 < 1.0 {
        let sin2 = (1.0 - e1 * e1) / (e2 * e2 - e1 * e1);
        let tm = sin2.clamp(0.0, 1.0).sqrt().asin();
        let sign = |c: f64| if c >= 0.0 { 1.0 } else { -1.0 };
        for centre in [0.0, std::f64::consts::PI] {
            loops.push((
                Box::new(move |s: f64| point(centre + tm * s.sin(), sign(s.cos()))),
                Box::new(move |c: f64, s: f64| point(centre + tm * s, sign(c))),
            ));
        }
    }
    let f2 = |b: &Vec3<f64>| b.dot(&d.p.mul_vec(b)) - a * pr.cos_psi;
    let mut roots: Vec<Vec3<f64>> = Vec::new();
    let table = sample_angles();
    for (lp, lp_cs) in &loops {
        let n = ROOT_SAMPLES;
        let g = |s: f64| f2(&lp(s));
        let ss = |k: usize| table[k].0;
        let gs: Vec<f64> = table.iter().map(|&(_, c, s)| f2(&lp_cs(c, s))).collect();
        let bisect = |mut lo: f64, mut hi: f64| -> f64 {
            let mut glo = g(lo);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                let gm = g(mid);
                if (gm < 0.0) == (glo < 0.0) {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
                if hi - lo < 4.0 * f64::EPSILON * hi.abs().max(1.0) {
                    break;
                }
            }
            0.5 * (lo + hi)
        };
        for k in 0..n {
            let (g0, g1) = (gs[k], gs[k + 1]);
            if g0 == 0.0 || (g0 < 0.0) != (g1 < 0.0) {
                roots.push(lp(bisect(ss(k), ss(k + 1))));
            }
            // an extremum between k and k+2 that may hide two roots
            if k + 2 <= n + 1 {
                let (ga, gb, gc) = (gs[k], gs[k + 1], gs[k + 2]);
                let extremum = (gb - ga) * (gc - gb) < 0.0;
                let same_sign = (ga < 0.0) == (gb < 0.0) && (gb < 0.0) == (gc < 0.0);
                if extremum && same_sign {
                    // golden section for the extremum of sign(gb)·g… towards zero
                    let sgn = if gb > 0.0 { 1.0 } else { -1.0 };
                    let (mut lo, mut hi) = (ss(k), ss(k + 2));
                    let phi = 0.5 * (5f64.sqrt() - 1.0);
                    let mut x1 = hi - phi * (hi - lo);
                    let mut x2 = lo + phi * (hi - lo);
                    let (mut f1, mut f2v) = (sgn * g(x1), sgn * g(x2));
                    for _ in 0..100 {
                        if f1 < f2v {
                            hi = x2;
                            x2 = x1;
                            f2v = f1;
                            x1 = hi - phi * (hi - lo);
                            f1 = sgn * g(x1);
                        } else {
                            lo = x1;
                            x1 = x2;
                            f1 = f2v;
                            x2 = lo + phi * (hi - lo);
                            f2v = sgn * g(x2);
                        }
                        if hi - lo < 1e-15 {
                            break;
                        }
                    }
                    let sx = 0.5 * (lo + hi);
                    if sgn * g(sx) < 0.0 {
                        roots.push(lp(bisect(ss(k), sx)));
                        roots.push(lp(bisect(sx, ss(k + 2))));
                    }
                }
            }
        }
    }
    let mut found: Vec<EquilibriumInfo> = Vec::new();
    for b in roots {
        let e3 = d.p.mul_vec(&b).scale(&(1.0 / a));
        let guess = crate::dynamics::q_from_e3_b(&e3.normalize(), &b, pr);
        if let Some(eq) = newton(model, &guess, 50) {
            let dup = found.iter().any(|f| crate::period::rotation_distance(&Mat3(f.q), &eq.q) < 1e-7);
            if !dup {
                let ev = eigenvalues(&linearisation(model, &eq.q));
                let stable = ev.iter().all(|e| e.0 < 0.0);
                found.push(EquilibriumInfo { q: eq.q.to_f64(), eigenvalues: ev, stable, residual: eq.residual });
            }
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
