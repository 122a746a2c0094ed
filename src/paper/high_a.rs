//! Section 4: large Mason number a.
//!
//! With $T = a t$ and $\varepsilon = 1/a$, (govhigha) is averaged by the
//! near-identity transformation $e_i = c_i + \varepsilon\\, u^{(1)}\times c_i + \dots$
//! (nearidentity) into the guiding system (guide),
//! $dc_i/dt = (g^{(1)} + \varepsilon g^{(2)})\times c_i$, with (g1), (u1), (g2) below; on the
//! stable family $c_3 = \varsigma\beta_0$ the frame drifts at the rate (tau eq).

use crate::dynamics::Params;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;
use crate::swimmer::Derived;

/// A frame (c₁, c₂, c₃) in body components.
pub type Frame<R> = [Vec3<R>; 3];

/// The columns of a rotation as a frame.
pub fn frame_of<R: Real>(m: &Mat3<R>) -> Frame<R> {
    [m.col(0), m.col(1), m.col(2)]
}

/// B⋆(x₁, x₂, x₃, T) = sin ψ (cos T x₁ + sin T x₂) + cos ψ x₃ (section 4.1).
pub fn b_star<R: Real>(p: &Params<R>, c: &Frame<R>, t: &R) -> Vec3<R> {
    let (s, co) = (t.sin(), t.cos());
    c[0].scale(&(p.sin_psi.clone() * &co)).axpy(&(p.sin_psi.clone() * &s), &c[1]).axpy(&p.cos_psi, &c[2])
}

/// (g1) as printed: g⁽¹⁾ = −cos ψ P c₃.
pub fn g1_printed<R: Real>(pm: &Mat3<R>, p: &Params<R>, c: &Frame<R>) -> Vec3<R> {
    pm.mul_vec(&c[2]).scale(&(-p.cos_psi.clone()))
}

/// (u1) as printed, with 𝒜 = 0: u⁽¹⁾ = sin ψ (−sin T Pc₁ + cos T Pc₂).
pub fn u1_printed<R: Real>(pm: &Mat3<R>, p: &Params<R>, c: &Frame<R>, t: &R) -> Vec3<R> {
    let (s, co) = (t.sin(), t.cos());
    pm.mul_vec(&c[0]).scale(&(-(p.sin_psi.clone() * &s))).axpy(&(p.sin_psi.clone() * &co), &pm.mul_vec(&c[1]))
}

/// (g2) as printed: ½ sin²ψ (P(c₁ × Pc₂) + P(Pc₁ × c₂) − Pc₁ × Pc₂).
pub fn g2_printed<R: Real>(pm: &Mat3<R>, p: &Params<R>, c: &Frame<R>) -> Vec3<R> {
    let pc1 = pm.mul_vec(&c[0]);
    let pc2 = pm.mul_vec(&c[1]);
    let v = pm.mul_vec(&c[0].cross(&pc2)).add(&pm.mul_vec(&pc1.cross(&c[1]))).sub(&pc1.cross(&pc2));
    v.scale(&(p.sin_psi.sqr() * &p.sin_psi.like(0.5)))
}

/// g⁽²⁾ on the stable family, as printed after (expandguide):
/// ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂ η₀).
pub fn g2_fasbetas_printed<R: Real>(d: &Derived<R>, p: &Params<R>) -> Vec3<R> {
    let b = &d.beta;
    let w = b[1].cross(&d.p.mul_vec(&b[2])).sub(&b[2].cross(&d.p.mul_vec(&b[1])));
    let v = d.p.mul_vec(&w).sub(&d.eta[0].scale(&(d.sigma1.clone() * &d.sigma2)));
    v.scale(&(p.varsigma() * &p.sin_psi.sqr() * &p.sin_psi.like(0.5)))
}

/// The frame fᵢ(τ) of (fasbetas): f₁ = cos τ β₁ + sin τ β₂,
/// f₂ = ς(−sin τ β₁ + cos τ β₂), f₃ = ς β₀.
pub fn f_frame<R: Real>(d: &Derived<R>, tau: &R, varsigma: &R) -> Frame<R> {
    let (s, c) = (tau.sin(), tau.cos());
    let f1 = d.beta[1].scale(&c).axpy(&s, &d.beta[2]);
    let f2 = d.beta[1].scale(&(-s)).axpy(&c, &d.beta[2]).scale(varsigma);
    let f3 = d.beta[0].scale(varsigma);
    [f1, f2, f3]
}

/// The printed equilibrium of (govguideo1):
/// x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾) / (σ₁σ₂ cos ψ cos ι).
pub fn x_printed<R: Real>(d: &Derived<R>, p: &Params<R>, f: &Frame<R>, g2: &Vec3<R>) -> Vec3<R> {
    let w = d.p.transpose().mul_vec(&f[2].cross(g2));
    let w = w.axpy(&(-(f[2].dot(&w))), &f[2]);
    w.scale(&(p.a.like(1.0) / &(d.sigma1.clone() * &d.sigma2 * &p.cos_psi * &d.cos_iota)))
}

/// The printed components \[x₁, x₂\] = \[Pf₁, Pf₂\]·(f₃ × g⁽²⁾)/(σ₁σ₂ cos ψ cos ι).
pub fn x_components_printed<R: Real>(d: &Derived<R>, p: &Params<R>, f: &Frame<R>, g2: &Vec3<R>) -> [R; 2] {
    let w = f[2].cross(g2);
    let den = d.sigma1.clone() * &d.sigma2 * &p.cos_psi * &d.cos_iota;
    [d.p.mul_vec(&f[0]).dot(&w) / &den, d.p.mul_vec(&f[1]).dot(&w) / &den]
}

/// v = −cos ψ P(x × f₃) + g⁽²⁾, so that h(fᵢ) = v × fᵢ (after govguideo1).
pub fn v_of<R: Real>(d: &Derived<R>, p: &Params<R>, f: &Frame<R>, g2: &Vec3<R>, x: &Vec3<R>) -> Vec3<R> {
    d.p.mul_vec(&x.cross(&f[2])).scale(&(-p.cos_psi.clone())).add(g2)
}

/// The equilibrium of ẋ₁ = h(f₂)·f₃ = v·f₁, ẋ₂ = h(f₃)·f₁ = v·f₂ solved
/// directly: x = x₁f₁ + x₂f₂ with M\[x₁, x₂\] = r, M_kl = −cos ψ f_k·P(f_l × f₃),
/// r_k = −f_k·g⁽²⁾, by Cramer's rule.
pub fn x_solved<R: Real>(d: &Derived<R>, p: &Params<R>, f: &Frame<R>, g2: &Vec3<R>) -> Vec3<R> {
    let m = |k: usize, l: usize| -(p.cos_psi.clone() * &f[k].dot(&d.p.mul_vec(&f[l].cross(&f[2]))));
    let (m11, m12, m21, m22) = (m(0, 0), m(0, 1), m(1, 0), m(1, 1));
    let (r1, r2) = (-(f[0].dot(g2)), -(f[1].dot(g2)));
    let mut det = m11.zero_like();
    det.set_mul_sub_mul(&m11, &m22, &m12, &m21);
    let mut x1 = m11.zero_like();
    x1.set_mul_sub_mul(&r1, &m22, &m12, &r2);
    let mut x2 = m11.zero_like();
    x2.set_mul_sub_mul(&m11, &r2, &r1, &m21);
    f[0].scale(&(x1 / &det)).axpy(&(x2 / &det), &f[1])
}

/// The equilibrium through the pseudo-inverse of P (`derivations/high-a.md`):
/// x = f₃ × P⁺(g⁽²⁾ − μ f₃)/cos ψ, μ = (g⁽²⁾·η₀)/(f₃·η₀), P⁺ = Σᵢ₌₁,₂ βᵢηᵢᵀ/σᵢ.
pub fn x_pseudo_inverse<R: Real>(d: &Derived<R>, p: &Params<R>, f: &Frame<R>, g2: &Vec3<R>) -> Vec3<R> {
    let mu = g2.dot(&d.eta[0]) / &f[2].dot(&d.eta[0]);
    let w = g2.axpy(&(-mu), &f[2]);
    let pw = d.beta[1].scale(&(d.eta[1].dot(&w) / &d.sigma1)).add(&d.beta[2].scale(&(d.eta[2].dot(&w) / &d.sigma2)));
    f[2].cross(&pw).scale(&(p.a.like(1.0) / &p.cos_psi))
}

/// The printed drift rate of (tau eq) after the substitution of x:
/// τ̇⁽¹⁾ = −ς σ₁σ₂ sin²ψ/(2 cos ι) (per unit ε = 1/a).
pub fn tau1_printed<R: Real>(d: &Derived<R>, p: &Params<R>) -> R {
    -(p.varsigma() * &d.sigma1 * &d.sigma2 * &p.sin_psi.sqr() / &(d.cos_iota.clone() * &p.a.like(2.0)))
}
