//! Exact averages over the fast time T of section 4, by the uniform
//! quadrature rule, and the spectral derivative in T: the measured side of
//! the algebraic claims (g1), (u1), (g2).

use crate::dynamics::Params;
use crate::linalg::{Mat3, Vec3};
use crate::paper::high_a::{Frame, b_star, g1_printed, u1_printed};
use crate::real::Real;

/// Nodes of the uniform quadrature rule over one period in T. The rule
/// (1/N)Σⱼ F(2πj/N) integrates e^{ikT} exactly unless k is a non-zero
/// multiple of N, so it is exact for trigonometric polynomials of degree
/// ≤ N − 1; the integrands of (g1) and (highaexp2) have degree 1 and 2
/// (products of two degree-1 factors), and the spectral derivative of u⁽¹⁾
/// ([`spectral_derivative`]) is exact for degree ≤ N/2 − 1 = 3. With N = 8
/// both hold with a margin; with N = 2 the degree-2 terms alias, which a
/// test shows.
pub const QUAD_NODES: usize = 8;

/// The nodes Tⱼ = 2πj/n at the working precision.
pub fn nodes<R: Real>(n: usize, prec: u32) -> Vec<R> {
    let two_pi = R::pi(prec) * &R::from_f64(2.0, prec);
    (0..n).map(|j| two_pi.clone() * &R::from_i64(j as i64, prec) / &R::from_i64(n as i64, prec)).collect()
}

/// The mean (1/n)Σⱼ vⱼ (n ≥ 1).
pub fn mean<R: Real>(v: &[Vec3<R>]) -> Vec3<R> {
    let prec = v.first().map(Vec3::prec).unwrap_or(53);
    let mut s = Vec3::zeros(prec);
    for x in v {
        s = s.add(x);
    }
    s.scale(&(R::from_i64(1, prec) / &R::from_i64(v.len().max(1) as i64, prec)))
}

/// The derivative at the nodes Tⱼ = 2πj/n of the trigonometric interpolant
/// of the samples `v` (n even): with aₖ = (2/n)Σⱼ vⱼ cos kTⱼ and
/// bₖ = (2/n)Σⱼ vⱼ sin kTⱼ, v′(Tⱼ) = Σₖ k(−aₖ sin kTⱼ + bₖ cos kTⱼ),
/// k = 1 … n/2 − 1. Exact (to rounding) for trigonometric polynomials of
/// degree ≤ n/2 − 1: a derivative with no truncation error.
pub fn spectral_derivative<R: Real>(v: &[Vec3<R>]) -> Vec<Vec3<R>> {
    let n = v.len();
    let prec = v.first().map(Vec3::prec).unwrap_or(53);
    let t = nodes::<R>(n, prec);
    let two_over_n = R::from_i64(2, prec) / &R::from_i64(n.max(1) as i64, prec);
    let mut out = vec![Vec3::zeros(prec); n];
    for k in 1..(n / 2) {
        let kk = R::from_i64(k as i64, prec);
        let mut a = Vec3::zeros(prec);
        let mut b = Vec3::zeros(prec);
        for (tj, vj) in t.iter().zip(v) {
            let kt = kk.clone() * tj;
            a = a.axpy(&kt.cos(), vj);
            b = b.axpy(&kt.sin(), vj);
        }
        let (a, b) = (a.scale(&two_over_n), b.scale(&two_over_n));
        for (o, tj) in out.iter_mut().zip(&t) {
            let kt = kk.clone() * tj;
            let term = a.scale(&(-(kt.sin()))).axpy(&kt.cos(), &b).scale(&kk);
            *o = o.add(&term);
        }
    }
    out
}

/// g⁽¹⁾ measured: −⟨P B⋆⟩_T by the uniform rule with `n` nodes.
pub fn g1_quadrature<R: Real>(pm: &Mat3<R>, p: &Params<R>, c: &Frame<R>, n: usize) -> Vec3<R> {
    let v: Vec<Vec3<R>> = nodes::<R>(n, p.prec()).iter().map(|t| pm.mul_vec(&b_star(p, c, t)).neg()).collect();
    mean(&v)
}

/// The right side of (highaexp2) without its −g⁽²⁾, at the nodes Tⱼ:
/// F(T) = −P(u⁽¹⁾ × B⋆) − ∂u⁽¹⁾/∂cⱼ·(g⁽¹⁾ × cⱼ) − ½ u⁽¹⁾ × ∂_T u⁽¹⁾ + g⁽¹⁾ × u⁽¹⁾,
/// with the printed u⁽¹⁾ and g⁽¹⁾. ∂_T u⁽¹⁾ is the spectral derivative of the
/// samples; the directional derivative Σⱼ ∂u⁽¹⁾/∂cⱼ·vⱼ (vⱼ = g⁽¹⁾ × cⱼ) is the
/// central difference (u⁽¹⁾(c + v) − u⁽¹⁾(c − v))/2, exact for functions of
/// degree ≤ 2 in the cⱼ (the printed u⁽¹⁾ is linear in them).
pub fn highaexp2_integrand<R: Real>(pm: &Mat3<R>, p: &Params<R>, c: &Frame<R>, n: usize) -> Vec<Vec3<R>> {
    let t = nodes::<R>(n, p.prec());
    let g1 = g1_printed(pm, p, c);
    let u: Vec<Vec3<R>> = t.iter().map(|tj| u1_printed(pm, p, c, tj)).collect();
    let du = spectral_derivative(&u);
    let v: Frame<R> = [g1.cross(&c[0]), g1.cross(&c[1]), g1.cross(&c[2])];
    let plus: Frame<R> = [c[0].add(&v[0]), c[1].add(&v[1]), c[2].add(&v[2])];
    let minus: Frame<R> = [c[0].sub(&v[0]), c[1].sub(&v[1]), c[2].sub(&v[2])];
    let half = p.a.like(0.5);
    t.iter()
        .zip(u.iter().zip(&du))
        .map(|(tj, (uj, duj))| {
            let dir = u1_printed(pm, p, &plus, tj).sub(&u1_printed(pm, p, &minus, tj)).scale(&half);
            pm.mul_vec(&uj.cross(&b_star(p, c, tj)))
                .neg()
                .sub(&dir)
                .sub(&uj.cross(duj).scale(&half))
                .add(&g1.cross(uj))
        })
        .collect()
}

/// g⁽²⁾ measured: the T-average of the right side of (highaexp2) without
/// −g⁽²⁾ (the average of ∂_T u⁽²⁾ vanishes for a periodic u⁽²⁾).
pub fn g2_quadrature<R: Real>(pm: &Mat3<R>, p: &Params<R>, c: &Frame<R>, n: usize) -> Vec3<R> {
    mean(&highaexp2_integrand(pm, p, c, n))
}
