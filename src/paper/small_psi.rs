//! Section 5: small ε = sin ψ.
//!
//! Near the stable family $e_3 = \varsigma\beta_0$ ($\varsigma = \operatorname{sign}\cos\psi$)
//! the lab frame is $e_i = \exp([\eta\times])\\, e_i^{(0)}(\tau)$,
//! $\eta = \varepsilon u^{(1)} + \varepsilon^2 u^{(2)} + \dots$, with
//! $e_1^{(0)} = \cos\tau\\, \beta_1 + \varsigma\sin\tau\\, \beta_2$,
//! $e_2^{(0)} = -\sin\tau\\, \beta_1 + \varsigma\cos\tau\\, \beta_2$, $e_3^{(0)} = \varsigma\beta_0$, and
//! $\tau = \tau^{(0)} + \varepsilon\tau^{(1)} + \varepsilon^2\tau^{(2)}$.
//! The first-order tilt $u^{(1)} = u_1\beta_1 + u_2\beta_2$ solves
//! $\dot u = -A u - A\\, w(\varphi)$, $\varphi = a t + \tau^{(0)}$ (smallpsi-u1); the moment
//! seen in the magnetic frame, $Q^{T} m$, runs on a circle (smallpsi-m mag).
//!
//! The second-order solution u⁽²⁾, τ⁽²⁾, which the paper does not print, is
//! derived in `derivations/small-psi.md` and encoded in [`SecondOrder`].

use crate::linalg::{Mat2, Mat3, Vec3};
use crate::real::Real;
use crate::swimmer::Derived;

/// A vector of the plane (β₁, β₂), by its two components.
pub type V2<R> = [R; 2];

/// x + y.
pub fn v2_add<R: Real>(x: &V2<R>, y: &V2<R>) -> V2<R> {
    [x[0].clone() + &y[0], x[1].clone() + &y[1]]
}

/// x − y.
pub fn v2_sub<R: Real>(x: &V2<R>, y: &V2<R>) -> V2<R> {
    [x[0].clone() - &y[0], x[1].clone() - &y[1]]
}

/// s x.
pub fn v2_scale<R: Real>(x: &V2<R>, s: &R) -> V2<R> {
    [x[0].clone() * s, x[1].clone() * s]
}

/// x·y.
pub fn v2_dot<R: Real>(x: &V2<R>, y: &V2<R>) -> R {
    let mut s = x[0].clone() * &y[0];
    s.add_mul(&x[1], &y[1]);
    s
}

/// The planar cross product x₁y₂ − x₂y₁.
pub fn v2_cross<R: Real>(x: &V2<R>, y: &V2<R>) -> R {
    let mut s = x[0].zero_like();
    s.set_mul_sub_mul(&x[0], &y[1], &x[1], &y[0]);
    s
}

/// [x₂, −x₁]: the components on (β₁, β₂) of u × β₀ for u = x₁β₁ + x₂β₂.
pub fn v2_j<R: Real>(x: &V2<R>) -> V2<R> {
    [x[1].clone(), -x[0].clone()]
}

/// Column j of a 2×2 matrix.
pub fn col<R: Real>(m: &Mat2<R>, j: usize) -> V2<R> {
    [m.0[0][j].clone(), m.0[1][j].clone()]
}

/// The first-order solution (smallpsi-u1) as printed:
/// [u₁, u₂] = −a(a²I + A²)⁻¹A v(φ) − (a²I + A²)⁻¹A² w(φ),
/// v = [ς cos φ, sin φ], w = [−ς sin φ, cos φ], so u = cos φ U_c + sin φ U_s.
#[derive(Clone, Debug)]
pub struct FirstOrder<R> {
    /// a.
    pub a: R,
    /// ς.
    pub varsigma: R,
    /// M₁ = −a(a²I + A²)⁻¹A.
    pub m1: Mat2<R>,
    /// M₂ = −(a²I + A²)⁻¹A².
    pub m2: Mat2<R>,
    /// U_c = ςM₁e₁ + M₂e₂.
    pub uc: V2<R>,
    /// U_s = M₁e₂ − ςM₂e₁.
    pub us: V2<R>,
    /// (a²I + A²)⁻¹.
    pub k: Mat2<R>,
}

impl<R: Real> FirstOrder<R> {
    /// From the swimmer's A at Mason number a and sign ς.
    pub fn new(d: &Derived<R>, a: &R, varsigma: &R) -> Option<Self> {
        let am = &d.a_matrix;
        let a2 = am.mul_mat(am);
        let k = a2.add_identity(&(a.clone() * a)).inverse()?;
        let m1 = k.mul_mat(am).scale(&(-a.clone()));
        let m2 = k.mul_mat(&a2).scale(&a.like(-1.0));
        let uc = v2_add(&v2_scale(&col(&m1, 0), varsigma), &col(&m2, 1));
        let us = v2_sub(&col(&m1, 1), &v2_scale(&col(&m2, 0), varsigma));
        Some(FirstOrder { a: a.clone(), varsigma: varsigma.clone(), m1, m2, uc, us, k })
    }
    /// [u₁, u₂] at φ.
    pub fn u(&self, phi: &R) -> V2<R> {
        v2_add(&v2_scale(&self.uc, &phi.cos()), &v2_scale(&self.us, &phi.sin()))
    }
    /// du/dt at φ (φ̇ = a).
    pub fn u_dot(&self, phi: &R) -> V2<R> {
        let v = v2_sub(&v2_scale(&self.us, &phi.cos()), &v2_scale(&self.uc, &phi.sin()));
        v2_scale(&v, &self.a)
    }
    /// RMS of ‖u⁽¹⁾‖ over a period: √((|U_c|² + |U_s|²)/2).
    pub fn rms(&self) -> R {
        let s = v2_dot(&self.uc, &self.uc) + &v2_dot(&self.us, &self.us);
        (s * &self.a.like(0.5)).sqrt()
    }
}

/// (τ̃₁, τ̃₂) of τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ. `corrected = false`: as printed,
/// τ̃₁ = (ς/a)[Pβ₂·β₀, −Pβ₁·β₀]·(−a(a²I+A²)⁻¹A e₂ + ς(a²I+A²)⁻¹A² e₁) − Pβ₂·β₀/a,
/// τ̃₂ = (ς/a)[Pβ₂·β₀, −Pβ₁·β₀]·(ςa(a²I+A²)⁻¹A e₁ + (a²I+A²)⁻¹A² e₂) + ς Pβ₁·β₀/a.
/// `corrected = true`: the integral of the β₀ projection of the first-order
/// equation, ςτ̇⁽¹⁾ = u₁ Pβ₂·β₀ − u₂ Pβ₁·β₀ − Pβ₁·β₀ cos φ − ς Pβ₂·β₀ sin φ:
/// τ̃₁ = (Pβ₂·β₀ − ς g·U_s)/a, τ̃₂ = ς(g·U_c − Pβ₁·β₀)/a, g = [Pβ₂·β₀, −Pβ₁·β₀]
/// (the negatives of the printed ones).
pub fn tau_tilde<R: Real>(d: &Derived<R>, fo: &FirstOrder<R>, corrected: bool) -> (R, R) {
    let (a, varsigma) = (&fo.a, &fo.varsigma);
    let p01 = d.beta_p_beta(0, 1);
    let p02 = d.beta_p_beta(0, 2);
    let g = [p02.clone(), -p01.clone()];
    if corrected {
        let t1 = (p02 - &(varsigma.clone() * &v2_dot(&g, &fo.us))) / a;
        let t2 = varsigma.clone() * &(v2_dot(&g, &fo.uc) - &p01) / a;
        return (t1, t2);
    }
    let am = &d.a_matrix;
    let ka = fo.k.mul_mat(am);
    let ka2 = fo.k.mul_mat(&am.mul_mat(am));
    let inner1 = v2_add(&v2_scale(&col(&ka, 1), &(-a.clone())), &v2_scale(&col(&ka2, 0), varsigma));
    let inner2 = v2_add(&v2_scale(&col(&ka, 0), &(varsigma.clone() * a)), &col(&ka2, 1));
    let t1 = varsigma.clone() / a * &v2_dot(&g, &inner1) - &(p02 / a);
    let t2 = varsigma.clone() / a * &v2_dot(&g, &inner2) + &(varsigma.clone() / a * &p01);
    (t1, t2)
}

/// The second-order solution (derivations/small-psi.md, "Second order"):
/// u⁽²⁾ = u₀ + C cos 2φ + S sin 2φ with u₀ = A⁻¹f̄,
/// C = (A² + 4a²I)⁻¹(A f_c − 2a f_s), S = (A² + 4a²I)⁻¹(2a f_c + A f_s), where
/// f̄, f_c, f_s are the harmonics of the forcing
/// f = τ⁽¹⁾ A v(φ) − ς τ̇⁽¹⁾ [u₂⁽¹⁾, −u₁⁽¹⁾] of u̇⁽²⁾ = −A u⁽²⁾ + f, and the
/// drift d₂ = ⟨τ̇⁽²⁾⟩ of the phase.
#[derive(Clone, Debug)]
pub struct SecondOrder<R> {
    /// The first-order data.
    pub first: FirstOrder<R>,
    /// (τ̃₁, τ̃₂), corrected.
    pub tau1: (R, R),
    /// u₀ = ⟨u⁽²⁾⟩.
    pub u0: V2<R>,
    /// Coefficient of cos 2φ.
    pub c: V2<R>,
    /// Coefficient of sin 2φ.
    pub s: V2<R>,
    /// The harmonics (f̄, f_c, f_s) of the forcing.
    pub forcing: [V2<R>; 3],
    /// d₂ = ⟨τ̇⁽²⁾⟩ = ς(−(a/2) U_c×U_s + (Pβ₁·β₀ τ̃₂ − ς Pβ₂·β₀ τ̃₁)/2 + u₀·[Pβ₂·β₀, −Pβ₁·β₀]).
    pub drift: R,
}

impl<R: Real> SecondOrder<R> {
    /// From the swimmer at Mason number a and sign ς.
    pub fn new(d: &Derived<R>, a: &R, varsigma: &R) -> Option<Self> {
        let first = FirstOrder::new(d, a, varsigma)?;
        let (t1, t2) = tau_tilde(d, &first, true);
        let am = &d.a_matrix;
        let half = a.like(0.5);
        let e1 = [a.like(1.0), a.zero_like()];
        let e2 = [a.zero_like(), a.like(1.0)];
        let vsa2 = varsigma.clone() * a * &half;
        let (juc, jus) = (v2_j(&first.uc), v2_j(&first.us));
        let vt1 = varsigma.clone() * &t1;
        let vt2 = varsigma.clone() * &t2;
        // ½A(ςT₁e₁ + T₂e₂) − (ςa/2)(T₂ J U_c − T₁ J U_s)
        let fbar = v2_sub(
            &v2_scale(&am.mul_vec(&v2_add(&v2_scale(&e1, &vt1), &v2_scale(&e2, &t2))), &half),
            &v2_scale(&v2_sub(&v2_scale(&juc, &t2), &v2_scale(&jus, &t1)), &vsa2),
        );
        // ½A(ςT₁e₁ − T₂e₂) − (ςa/2)(T₂ J U_c + T₁ J U_s)
        let fc = v2_sub(
            &v2_scale(&am.mul_vec(&v2_sub(&v2_scale(&e1, &vt1), &v2_scale(&e2, &t2))), &half),
            &v2_scale(&v2_add(&v2_scale(&juc, &t2), &v2_scale(&jus, &t1)), &vsa2),
        );
        // ½A(ςT₂e₁ + T₁e₂) − (ςa/2)(T₂ J U_s − T₁ J U_c)
        let fs = v2_sub(
            &v2_scale(&am.mul_vec(&v2_add(&v2_scale(&e1, &vt2), &v2_scale(&e2, &t1))), &half),
            &v2_scale(&v2_sub(&v2_scale(&jus, &t2), &v2_scale(&juc, &t1)), &vsa2),
        );
        let u0 = am.inverse()?.mul_vec(&fbar);
        let two_a = a.like(2.0) * a;
        let l = am.mul_mat(am).add_identity(&(two_a.clone() * &two_a)).inverse()?;
        let c = l.mul_vec(&v2_sub(&am.mul_vec(&fc), &v2_scale(&fs, &two_a)));
        let s = l.mul_vec(&v2_add(&v2_scale(&fc, &two_a), &am.mul_vec(&fs)));
        let p01 = d.beta_p_beta(0, 1);
        let p02 = d.beta_p_beta(0, 2);
        let g = [p02.clone(), -p01.clone()];
        let cr = v2_cross(&first.uc, &first.us);
        let drift = varsigma.clone()
            * &(-(a.clone() * &half * &cr) + &((p01 * &t2 - &(varsigma.clone() * &p02 * &t1)) * &half) + &v2_dot(&u0, &g));
        Some(SecondOrder { first, tau1: (t1, t2), u0, c, s, forcing: [fbar, fc, fs], drift })
    }
    /// τ⁽¹⁾(φ), corrected.
    pub fn tau1_at(&self, phi: &R) -> R {
        self.tau1.0.clone() * &phi.cos() + &(self.tau1.1.clone() * &phi.sin())
    }
    /// u⁽²⁾(φ).
    pub fn u2(&self, phi: &R) -> V2<R> {
        let two = phi.like(2.0) * phi;
        v2_add(&self.u0, &v2_add(&v2_scale(&self.c, &two.cos()), &v2_scale(&self.s, &two.sin())))
    }
    /// The forcing f(φ) = τ⁽¹⁾ A v(φ) − ς τ̇⁽¹⁾ [u₂⁽¹⁾, −u₁⁽¹⁾] (for tests).
    pub fn forcing_at(&self, d: &Derived<R>, phi: &R) -> V2<R> {
        let fo = &self.first;
        let v = [fo.varsigma.clone() * &phi.cos(), phi.sin()];
        let t1 = self.tau1_at(phi);
        let t1dot = fo.a.clone() * &(self.tau1.1.clone() * &phi.cos() - &(self.tau1.0.clone() * &phi.sin()));
        let u = fo.u(phi);
        v2_sub(&v2_scale(&d.a_matrix.mul_vec(&v), &t1), &v2_scale(&v2_j(&u), &(fo.varsigma.clone() * &t1dot)))
    }
}

/// R₃ᵀ(θ) x.
pub fn rot3_t<R: Real>(theta: &R, x: &Vec3<R>) -> Vec3<R> {
    rot3_t_cs(&theta.cos(), &theta.sin(), x)
}

/// R₃ᵀ(θ) x from c = cos θ, s = sin θ.
pub fn rot3_t_cs<R: Real>(c: &R, s: &R, x: &Vec3<R>) -> Vec3<R> {
    let [x0, x1, x2] = &x.0;
    let mut y0 = c.clone() * x0;
    y0.add_mul(s, x1);
    let mut y1 = c.clone() * x1;
    y1.sub_mul(s, x0);
    Vec3([y0, y1, x2.clone()])
}

/// The vector that R₃ᵀ turns in (smallpsi-m mag), from the tilts
/// u⁽¹⁾ = [u₁, u₂] and (second order) u⁽²⁾:
/// [0, 0, ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] (+ ε²[−u₂⁽²⁾, ςu₁⁽²⁾, −ς|u⁽¹⁾|²/2]).
pub fn m_inner<R: Real>(u1: &V2<R>, u2: Option<&V2<R>>, varsigma: &R, eps: &R) -> Vec3<R> {
    let Some(u2) = u2 else {
        return Vec3([-(eps.clone() * &u1[1]), eps.clone() * varsigma * &u1[0], varsigma.clone()]);
    };
    let e2 = eps.clone() * eps;
    let half = eps.like(0.5);
    Vec3([
        -(eps.clone() * &u1[1]) - &(e2.clone() * &u2[1]),
        varsigma.clone() * &(eps.clone() * &u1[0] + &(e2.clone() * &u2[0])),
        varsigma.clone() - &(varsigma.clone() * &e2 * &v2_dot(u1, u1) * &half),
    ])
}

/// The angle of the rotation R₃ᵀ in (smallpsi-m mag): φ = a t + τ⁽⁰⁾ as
/// printed (`tau1 = None`); φ + ετ⁽¹⁾, the full phase, with `Some(τ⁽¹⁾)`.
pub fn m_phase<R: Real>(phi: &R, eps: &R, tau1: Option<&R>) -> R {
    match tau1 {
        Some(t) => phi.clone() + &(eps.clone() * t),
        None => phi.clone(),
    }
}

/// Qᵀm of (smallpsi-m mag) to first order: R₃ᵀ(φ)([0, 0, ς] + ε[−u₂, ςu₁, 0]).
pub fn m_first<R: Real>(fo: &FirstOrder<R>, phi: &R, eps: &R) -> Vec3<R> {
    rot3_t(&m_phase(phi, eps, None), &m_inner(&fo.u(phi), None, &fo.varsigma, eps))
}

/// Qᵀm to second order. `full_phase = false`: (smallpsi-m mag) as printed,
/// R₃ᵀ(a t + τ⁽⁰⁾)(…); `true`: R₃ᵀ(a t + τ⁽⁰⁾ + ετ⁽¹⁾)(…), the rotation at
/// the full phase τ = τ⁽⁰⁾ + ετ⁽¹⁾ (derivations/small-psi.md). Inside:
/// [0, 0, ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] + ε²[−u₂⁽²⁾, ςu₁⁽²⁾, −ς|u⁽¹⁾|²/2].
pub fn m_second<R: Real>(so: &SecondOrder<R>, phi: &R, eps: &R, full_phase: bool) -> Vec3<R> {
    let fo = &so.first;
    let v = m_inner(&fo.u(phi), Some(&so.u2(phi)), &fo.varsigma, eps);
    let t1 = so.tau1_at(phi);
    rot3_t(&m_phase(phi, eps, full_phase.then_some(&t1)), &v)
}

/// det(a²I + A²), computed directly, and the printed right side
/// (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴.
pub fn det_identity_sides<R: Real>(d: &Derived<R>, a: &R) -> (R, R) {
    let am = &d.a_matrix;
    let a2 = am.mul_mat(am);
    let lhs = a2.add_identity(&(a.clone() * a)).det();
    let s = d.sigma1.clone() * &d.sigma2 * &d.cos_iota;
    let aa = a.clone() * a;
    let rhs = s.sqr() + &(aa.clone() * &a2.trace()) + &aa.sqr();
    (lhs, rhs)
}

/// β₁·PPᵀβ₁ + β₂·PPᵀβ₂ (= tr A²).
pub fn ppt_sum<R: Real>(d: &Derived<R>) -> R {
    let pt = d.p.transpose();
    let q1 = pt.mul_vec(&d.beta[1]);
    let q2 = pt.mul_vec(&d.beta[2]);
    q1.dot(&q1) + &q2.dot(&q2)
}

/// The (x, y) of the circle's centre m₀. Printed:
/// ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² − a²(β₁·PPᵀβ₁ + β₂·PPᵀβ₂),
///                   a(a² + σ₁σ₂cos ι)(β₂·Pβ₁ − β₁·Pβ₂)];
/// corrected: the same with +a² in x and −a(…) in y
/// (= ½ tr((a²+A²)⁻¹A²), −½ a tr((a²+A²)⁻¹A), times ε).
pub fn centre<R: Real>(d: &Derived<R>, a: &R, eps: &R, corrected: bool) -> V2<R> {
    let am = &d.a_matrix;
    let det = am.mul_mat(am).add_identity(&(a.clone() * a)).det();
    let s = d.sigma1.clone() * &d.sigma2 * &d.cos_iota;
    let aa = a.clone() * a;
    let sign = a.like(if corrected { 1.0 } else { -1.0 });
    let x = a.like(2.0) * &s.sqr() + &(sign.clone() * &aa * &ppt_sum(d));
    let y = a.clone() * &(aa + &s) * &(d.beta_p_beta(2, 1) - &d.beta_p_beta(1, 2));
    let y = if corrected { -y } else { y };
    let f = eps.clone() / &(a.like(2.0) * &det);
    [x * &f, y * &f]
}

/// The coefficients c₀ … c₄ of the printed radius, with "Pβᵢ·β₀²" read as
/// (Pβᵢ·β₀)².
pub fn radius_coefficients<R: Real>(d: &Derived<R>, varsigma: &R) -> [R; 5] {
    let p = |i: usize, j: usize| d.beta[j].dot(&d.p.mul_vec(&d.beta[i])); // Pβᵢ·βⱼ
    let s = d.sigma1.clone() * &d.sigma2 * &d.cos_iota;
    let d1 = p(1, 1) - &p(2, 2);
    let d2 = p(1, 2) + &p(2, 1);
    let sq = d.sigma1.sqr() + &d.sigma2.sqr() - &p(1, 0).sqr() - &p(2, 0).sqr();
    let b = p(1, 0) * &p(2, 0);
    let two = s.like(2.0);
    let four = s.like(4.0);
    let c4 = d1.sqr() + &d2.sqr();
    let c0 = s.sqr() * &c4;
    let c1 = two.clone() * &s * &(-(varsigma.clone() * &d1 * &sq) - &(four.clone() * &d2 * &b));
    let c2 = -(two.clone() * &s * &c4) + &sq.sqr() + &(four.clone() * &b.sqr());
    let c3 = two * varsigma * &sq * &d1 + &(four * &b * &d2);
    [c0, c1, c2, c3, c4]
}

/// The circle's radius. Printed: ε a √(c₀ + c₁a + c₂a² + c₃a³ + c₄a⁴) / (2 det(a²I+A²));
/// corrected: ε a √c₄ / (2 √det(a²I+A²)), i.e. c₁ = c₃ = 0 and
/// c₂ = c₄ (β₁·PPᵀβ₁ + β₂·PPᵀβ₂) (c₀ and c₄ as printed).
pub fn radius<R: Real>(d: &Derived<R>, a: &R, varsigma: &R, eps: &R, corrected: bool) -> R {
    let am = &d.a_matrix;
    let det = am.mul_mat(am).add_identity(&(a.clone() * a)).det();
    let c = radius_coefficients(d, varsigma);
    let two = a.like(2.0);
    if corrected {
        return eps.clone() * a * &c[4].sqrt() / &(two * &det.sqrt());
    }
    let mut poly = c[4].clone();
    for k in (0..4).rev() {
        poly = poly * a + &c[k];
    }
    eps.clone() * a * &poly.sqrt() / &(two * &det)
}

/// The stable-family element e⁽⁰⁾(τ) = E₀(τ): columns
/// cos τ β₁ + ς sin τ β₂, −sin τ β₁ + ς cos τ β₂, ςβ₀.
pub fn e0_frame<R: Real>(d: &Derived<R>, tau: &R, varsigma: &R) -> Mat3<R> {
    let (s, c) = (tau.sin(), tau.cos());
    let e1 = d.beta[1].scale(&c).axpy(&(varsigma.clone() * &s), &d.beta[2]);
    let e2 = d.beta[1].scale(&(-s)).axpy(&(varsigma.clone() * &c), &d.beta[2]);
    Mat3::from_cols(&e1, &e2, &d.beta[0].scale(varsigma))
}

/// The components of a field-direction rotation: R₃(at)e₁ = cos(at) e₁ +
/// sin(at) e₂ for a frame (e₁, e₂, e₃).
fn rotating_direction<R: Real>(es: &[Vec3<R>; 3], cos_at: &R, sin_at: &R) -> Vec3<R> {
    es[0].scale(cos_at).axpy(sin_at, &es[1])
}

/// (sys-smallpsi): the expanded right side of ėᵢ = −(P B) × eᵢ at ε = sin ψ
/// for the frame `es`, as printed,
/// ėᵢ = −ς(P e₃) × eᵢ − ε(P R₃(at)e₁) × eᵢ − ς(ε²/2)(P e₃) × eᵢ + O(ε³);
/// `corrected`: + ς(ε²/2)(P e₃) × eᵢ, from cos ψ = ς(1 − ε²/2 + O(ε⁴)).
/// Returns the three ėᵢ.
pub fn rhs_expansion<R: Real>(p: &Mat3<R>, es: &[Vec3<R>; 3], eps: &R, varsigma: &R, cos_at: &R, sin_at: &R, corrected: bool) -> [Vec3<R>; 3] {
    let half_e2 = eps.clone() * eps * &eps.like(0.5);
    let c2 = if corrected { varsigma.clone() * &half_e2 } else { -(varsigma.clone() * &half_e2) };
    let pe3 = p.mul_vec(&es[2]);
    let pr1 = p.mul_vec(&rotating_direction(es, cos_at, sin_at));
    std::array::from_fn(|i| {
        let ei = &es[i];
        pe3.cross(ei).scale(&(-varsigma.clone())).axpy(&(-eps.clone()), &pr1.cross(ei)).axpy(&c2, &pe3.cross(ei))
    })
}

/// (smallpsi-zeroth-sol): e₁, e₂ to first order in ε with τ = τ⁽⁰⁾ + ετ⁽¹⁾,
/// as printed,
/// e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ε(−sin τ⁽¹⁾β₁ + ς cos τ⁽¹⁾β₂) + O(ε²),
/// e₂ = −sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂ − ε(cos τ⁽¹⁾β₁ + ς sin τ⁽¹⁾β₂) + O(ε²)
/// (their components on β₁, β₂; u⁽¹⁾ × eᵢ⁽⁰⁾ ∥ β₀ adds nothing there).
/// `corrected`: the ε terms are τ⁽¹⁾(−sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂) and
/// −τ⁽¹⁾(cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂), τ⁽¹⁾ times the τ-derivative of e⁽⁰⁾.
pub fn zeroth_sol<R: Real>(d: &Derived<R>, tau0: &R, tau1: &R, eps: &R, varsigma: &R, corrected: bool) -> [Vec3<R>; 2] {
    let base = e0_frame(d, tau0, varsigma);
    let (s1, c1) = if corrected { (tau1.clone() * &tau0.sin(), tau1.clone() * &tau0.cos()) } else { (tau1.sin(), tau1.cos()) };
    let d1 = d.beta[1].scale(&(-s1.clone())).axpy(&(varsigma.clone() * &c1), &d.beta[2]);
    let d2 = d.beta[1].scale(&(-c1)).axpy(&(-(varsigma.clone() * &s1)), &d.beta[2]);
    [base.col(0).axpy(eps, &d1), base.col(1).axpy(eps, &d2)]
}

/// n(φ) = cos φ β₁ + ς sin φ β₂, the in-plane direction of the forcing at
/// phase φ = at + τ⁽⁰⁾.
pub fn forcing_direction<R: Real>(d: &Derived<R>, cos_phi: &R, sin_phi: &R, varsigma: &R) -> Vec3<R> {
    d.beta[1].scale(cos_phi).axpy(&(varsigma.clone() * sin_phi), &d.beta[2])
}

/// (smallpsi-first): the right side of the O(ε) equation
/// ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −ςP(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂), as printed;
/// `corrected`: −P(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂), without the ς.
pub fn first_order_rhs<R: Real>(d: &Derived<R>, u1: &Vec3<R>, cos_phi: &R, sin_phi: &R, varsigma: &R, corrected: bool) -> Vec3<R> {
    let f = if corrected { varsigma.like(-1.0) } else { -varsigma.clone() };
    d.p.mul_vec(&u1.cross(&d.beta[0])).scale(&f).sub(&d.p.mul_vec(&forcing_direction(d, cos_phi, sin_phi, varsigma)))
}

/// (sec-smallpsi, second order), the right side as printed:
/// −ςP(u⁽²⁾×β₀ + ½u⁽¹⁾×(u⁽¹⁾×β₀)) − P(cos φ u⁽¹⁾×β₁ + ς sin φ u⁽¹⁾×β₂), of the
/// printed equation ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = ….
pub fn second_order_rhs_printed<R: Real>(d: &Derived<R>, u1: &Vec3<R>, u2: &Vec3<R>, cos_phi: &R, sin_phi: &R, varsigma: &R) -> Vec3<R> {
    let half = varsigma.like(0.5);
    let b0 = &d.beta[0];
    let inner = u2.cross(b0).axpy(&half, &u1.cross(&u1.cross(b0)));
    let b1 = u1.cross(&d.beta[1]).scale(cos_phi);
    let b2 = u1.cross(&d.beta[2]).scale(&(varsigma.clone() * sin_phi));
    d.p.mul_vec(&inner).scale(&(-varsigma.clone())).sub(&d.p.mul_vec(&b1.add(&b2)))
}

/// What the printed second-order equation predicts for the O(ε²) part of
/// the angular velocity −P B of the expanded frame, given the first order:
/// the printed right side with the printed ςτ⁽¹⁾u⁽¹⁾×β₀ moved over and the
/// frame's own ςτ̇⁽¹⁾u⁽¹⁾×β₀ added (the u̇⁽²⁾, ςτ̇⁽²⁾β₀ and ½u⁽¹⁾×u̇⁽¹⁾ of the
/// left side are those of the frame's angular velocity):
/// (printed right side) + ς(τ̇⁽¹⁾ − τ⁽¹⁾) u⁽¹⁾×β₀.
#[allow(clippy::too_many_arguments)]
pub fn second_order_predicted_printed<R: Real>(
    d: &Derived<R>,
    u1: &Vec3<R>,
    u2: &Vec3<R>,
    tau1: &R,
    tau1_dot: &R,
    cos_phi: &R,
    sin_phi: &R,
    varsigma: &R,
) -> Vec3<R> {
    let u1xb0 = u1.cross(&d.beta[0]);
    second_order_rhs_printed(d, u1, u2, cos_phi, sin_phi, varsigma)
        .axpy(&(-(varsigma.clone() * tau1)), &u1xb0)
        .axpy(&(varsigma.clone() * tau1_dot), &u1xb0)
}

/// The O(ε²) angular velocity of E = exp([η×])E₀(τ), η = εu⁽¹⁾ + ε²u⁽²⁾,
/// τ = τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾ (derivations/small-psi.md): the left side
/// u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ of the derived equation.
pub fn second_order_angular_velocity<R: Real>(
    beta0: &Vec3<R>,
    u1: &Vec3<R>,
    u1_dot: &Vec3<R>,
    u2_dot: &Vec3<R>,
    tau1_dot: &R,
    tau2_dot: &R,
    varsigma: &R,
) -> Vec3<R> {
    let half = varsigma.like(0.5);
    u2_dot
        .add(&u1.cross(u1_dot).scale(&half))
        .add(&beta0.scale(&(varsigma.clone() * tau2_dot)))
        .add(&u1.cross(beta0).scale(&(varsigma.clone() * tau1_dot)))
}

/// (sec-smallpsi, second order), the right side as derived
/// (derivations/small-psi.md): −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀), of
/// ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = ….
pub fn second_order_rhs_corrected<R: Real>(d: &Derived<R>, u2: &Vec3<R>, tau1: &R, cos_phi: &R, sin_phi: &R, varsigma: &R) -> Vec3<R> {
    let nprime = d.beta[1].scale(&(-sin_phi.clone())).axpy(&(varsigma.clone() * cos_phi), &d.beta[2]);
    d.p.mul_vec(&nprime).scale(&(-tau1.clone())).sub(&d.p.mul_vec(&u2.cross(&d.beta[0])))
}

/// (sec-smallpsi, after smallpsi-m mag): the field in the magnetic frame,
/// as printed [ε, 0, ς(1 + ε²/2)] + O(ε³); `corrected`: [ε, 0, ς(1 − ε²/2)]
/// (in fact + O(ε⁴)).
pub fn field_in_magnetic_frame<R: Real>(eps: &R, varsigma: &R, corrected: bool) -> [R; 3] {
    let h = eps.clone() * eps * &eps.like(0.5);
    let z = if corrected { varsigma.clone() - &(varsigma.clone() * &h) } else { varsigma.clone() + &(varsigma.clone() * &h) };
    [eps.clone(), eps.zero_like(), z]
}
