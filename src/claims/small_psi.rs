//! Claims of section 5: asymptotic dynamics at small ε = sin ψ.
//!
//! Near the stable family $e_3 = \varsigma\beta_0$ ($\varsigma = \operatorname{sign}\cos\psi$)
//! the lab frame is
//!
//! $$e_i = \exp(\[\eta\times\])\\, e_i^{(0)}(\tau), \qquad \eta = \varepsilon u^{(1)} + \varepsilon^2 u^{(2)} + \dots,$$
//!
//! $$e_1^{(0)} = \cos\tau\\, \beta_1 + \varsigma\sin\tau\\, \beta_2, \qquad e_2^{(0)} = -\sin\tau\\, \beta_1 + \varsigma\cos\tau\\, \beta_2, \qquad e_3^{(0)} = \varsigma\beta_0,$$
//!
//! and $\tau = \tau^{(0)} + \varepsilon\tau^{(1)} + \varepsilon^2\tau^{(2)}$. The first-order tilt
//! $u^{(1)} = u_1\beta_1 + u_2\beta_2$ solves
//!
//! $$\dot u = -A u - A\\, w(\varphi), \qquad \varphi = a t + \tau^{(0)} \qquad \text{(smallpsi-u1)},$$
//!
//! and the magnetic moment seen in the magnetic frame, $Q^{T} m$, runs on a
//! circle (smallpsi-m mag).
//!
//! Every printed formula of the section is encoded as printed; where the
//! numbers refute one, a `…/corrected` claim carries the corrected formula,
//! derived in `derivations/small-psi.md`. The second-order solution u⁽²⁾,
//! τ⁽²⁾, which the paper does not print, is derived there and encoded in
//! [`SecondOrder`].
//!
//! # How the numerical claims measure
//! [`orbit`] starts (sysQ) on the first-order solution, discards a transient
//! of (ln(1/ε) + [`SMALL_PSI_TRANSIENT_DECADES`]·ln 10)/r (r the slower
//! relaxation rate), and samples Q at [`SAMPLES`] equispaced times over one
//! fast period 2π/a, integrating to each sample time ([`sample_exact`]).
//! The grid is locked to the orbit's own phase (φ ≈ 0 at the first sample,
//! from the phase measured at the end of the transient): the phase is a
//! neutral direction, so integration errors shift it without decay, and
//! without the lock the engine's rung-to-rung difference would measure the
//! phase error instead of the error of the quantity. From each sample: the lab frame E = Q R₃(−at)
//! ([`lab_frame`]); the phase τ = atan2(ς e₁·β₂, e₁·β₁), which is
//! τ⁽⁰⁾ + ετ⁽¹⁾ + O(ε²) because u⁽¹⁾ × e₁⁽⁰⁾ ∥ β₀; τ⁽⁰⁾ as the constant and
//! linear part of a least-squares fit of τ by 1, t, cos kat, sin kat
//! (k = 1, 2, 3), the linear term absorbing the O(ε²) drift of the phase;
//! u⁽¹⁾ = (−ς e₃·β₂, ς e₃·β₁)/ε, from e₃ = ςβ₀ + ε u⁽¹⁾ × ςβ₀ + O(ε²);
//! and Qᵀm.
//!
//! # Points: one block or a sweep of a
//! A point with `eps = None` is one block: the Mason number `a` and cone
//! angle `psi` given. A point with `eps = Some(ε)` is a sweep: the claim
//! measures every a of its sweep up to the point's `a`, each at ψ = asin ε (ς = +1) and at
//! π − asin ε (ς = −1), and concatenates the blocks, each divided by its own
//! scale (the norm of its measurement for relative claims, the first-order
//! amplitude ‖u⁽¹⁾‖ₘₛ of the printed (smallpsi-u1) for absolute ones, both
//! independent of ε at leading order), so that every a weighs alike and the
//! log–log fit over ε is the fit of one power law. The per-block errors are
//! in the note of each point. Studies are sweeps (quick studies: fewer,
//! larger ε, and a only up to [`QUICK_A_MAX`]). Orbits are memoised per process ([`cached_orbit`]) and
//! shared by the claims.

use std::any::Any;
use std::collections::HashMap;
use std::f64::consts::{LN_10, PI, TAU};
use std::sync::{Arc, Mutex, OnceLock};

use rayon::prelude::*;

use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Raw};
use crate::dynamics::{Model, Params, lab_frame, moment_in_magnetic_frame};
use crate::error::ClaimError;
use crate::fit;
use crate::linalg::{Mat2, Mat3, Vec3};
use crate::real::Real;
use crate::sim::{Sim, SimReal};
use crate::swimmer::random::RandomSpec;
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::{REGIME_FACTOR, SMALL_PSI_TRANSIENT_DECADES};

/// All claims of section 5.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        Box::new(RhsExpansion { corrected: false }),
        Box::new(RhsExpansion { corrected: true }),
        Box::new(ZerothSol { corrected: false }),
        Box::new(ZerothSol { corrected: true }),
        Box::new(FirstOrderEq { corrected: false }),
        Box::new(FirstOrderEq { corrected: true }),
        Box::new(OrbitClaim { what: What::U1 }),
        Box::new(OrbitClaim { what: What::Tau1 { corrected: false } }),
        Box::new(OrbitClaim { what: What::Tau1 { corrected: true } }),
        Box::new(Limits { large_a: true }),
        Box::new(Limits { large_a: false }),
        Box::new(SecondOrderEq { corrected: false }),
        Box::new(SecondOrderEq { corrected: true }),
        Box::new(OrbitClaim { what: What::MagneticFrame }),
        Box::new(DetIdentity),
        Box::new(OrbitClaim { what: What::Centre { corrected: false } }),
        Box::new(OrbitClaim { what: What::Centre { corrected: true } }),
        Box::new(OrbitClaim { what: What::Radius { corrected: false } }),
        Box::new(OrbitClaim { what: What::Radius { corrected: true } }),
        Box::new(OrbitClaim { what: What::SecondOrder { corrected: false } }),
        Box::new(OrbitClaim { what: What::SecondOrder { corrected: true } }),
        Box::new(PhaseDrift),
        Box::new(FieldInMagneticFrame { corrected: false }),
        Box::new(FieldInMagneticFrame { corrected: true }),
    ]
}

/// Samples per fast period 2π/a (the circle of Qᵀm is run twice in it).
pub const SAMPLES: usize = 32;

/// The Mason numbers of the sweeps: 10⁻³ … 10².
pub const SWEEP_A: [f64; 6] = [1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0];
/// ε of the first-order studies: 10⁻¹ … 10⁻³ by half decades.
pub const STUDY_EPS: [f64; 5] = [1e-1, 0.031_622_776_601_683_79, 1e-2, 0.003_162_277_660_168_379, 1e-3];
/// ε of the quick first-order studies: 10⁻¹ … 10^(−9/4) by quarter decades.
/// They reach ε ≈ 0.006 so that the first-order error (O(ε) relative) falls
/// well below a wrong constant of 1 %: at ε = 0.018 it is still a few per
/// cent on some swimmers. The a of the sweep stop at [`QUICK_A_MAX`].
pub const STUDY_EPS_QUICK: [f64; 6] = [
    1e-1,
    0.056_234_132_519_034_91,
    0.031_622_776_601_683_79,
    0.017_782_794_100_389_23,
    1e-2,
    0.005_623_413_251_903_491,
];

// ------------------------------------------------------- small 2-vectors

type V2<R> = [R; 2];

fn v2_add<R: Real>(x: &V2<R>, y: &V2<R>) -> V2<R> {
    [x[0].clone() + &y[0], x[1].clone() + &y[1]]
}
fn v2_sub<R: Real>(x: &V2<R>, y: &V2<R>) -> V2<R> {
    [x[0].clone() - &y[0], x[1].clone() - &y[1]]
}
fn v2_scale<R: Real>(x: &V2<R>, s: &R) -> V2<R> {
    [x[0].clone() * s, x[1].clone() * s]
}
fn v2_dot<R: Real>(x: &V2<R>, y: &V2<R>) -> R {
    let mut s = x[0].clone() * &y[0];
    s.add_mul(&x[1], &y[1]);
    s
}
/// The planar cross product x₁y₂ − x₂y₁.
fn v2_cross<R: Real>(x: &V2<R>, y: &V2<R>) -> R {
    let mut s = x[0].zero_like();
    s.set_mul_sub_mul(&x[0], &y[1], &x[1], &y[0]);
    s
}
/// [x₂, −x₁]: the components on (β₁, β₂) of u × β₀ for u = x₁β₁ + x₂β₂.
fn v2_j<R: Real>(x: &V2<R>) -> V2<R> {
    [x[1].clone(), -x[0].clone()]
}
fn col<R: Real>(m: &Mat2<R>, j: usize) -> V2<R> {
    [m.0[0][j].clone(), m.0[1][j].clone()]
}

// ------------------------------------------------------------- formulas

/// The first-order solution (smallpsi-u1) as printed:
/// [u₁, u₂] = −a(a²I + A²)⁻¹A v(φ) − (a²I + A²)⁻¹A² w(φ),
/// v = [ς cos φ, sin φ], w = [−ς sin φ, cos φ], so u = cos φ U_c + sin φ U_s.
#[derive(Clone, Debug)]
pub struct FirstOrder<R> {
    /// a.
    pub a: R,
    /// ς.
    pub vs: R,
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
    pub fn new(d: &Derived<R>, a: &R, vs: &R) -> Option<Self> {
        let am = &d.a_matrix;
        let a2 = am.mul_mat(am);
        let k = a2.add_identity(&(a.clone() * a)).inverse()?;
        let m1 = k.mul_mat(am).scale(&(-a.clone()));
        let m2 = k.mul_mat(&a2).scale(&a.like(-1.0));
        let uc = v2_add(&v2_scale(&col(&m1, 0), vs), &col(&m2, 1));
        let us = v2_sub(&col(&m1, 1), &v2_scale(&col(&m2, 0), vs));
        Some(FirstOrder { a: a.clone(), vs: vs.clone(), m1, m2, uc, us, k })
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
    let (a, vs) = (&fo.a, &fo.vs);
    let p01 = d.beta_p_beta(0, 1);
    let p02 = d.beta_p_beta(0, 2);
    let g = [p02.clone(), -p01.clone()];
    if corrected {
        let t1 = (p02 - &(vs.clone() * &v2_dot(&g, &fo.us))) / a;
        let t2 = vs.clone() * &(v2_dot(&g, &fo.uc) - &p01) / a;
        return (t1, t2);
    }
    let am = &d.a_matrix;
    let ka = fo.k.mul_mat(am);
    let ka2 = fo.k.mul_mat(&am.mul_mat(am));
    let inner1 = v2_add(&v2_scale(&col(&ka, 1), &(-a.clone())), &v2_scale(&col(&ka2, 0), vs));
    let inner2 = v2_add(&v2_scale(&col(&ka, 0), &(vs.clone() * a)), &col(&ka2, 1));
    let t1 = vs.clone() / a * &v2_dot(&g, &inner1) - &(p02 / a);
    let t2 = vs.clone() / a * &v2_dot(&g, &inner2) + &(vs.clone() / a * &p01);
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
    pub fn new(d: &Derived<R>, a: &R, vs: &R) -> Option<Self> {
        let first = FirstOrder::new(d, a, vs)?;
        let (t1, t2) = tau_tilde(d, &first, true);
        let am = &d.a_matrix;
        let half = a.like(0.5);
        let e1 = [a.like(1.0), a.zero_like()];
        let e2 = [a.zero_like(), a.like(1.0)];
        let vsa2 = vs.clone() * a * &half;
        let (juc, jus) = (v2_j(&first.uc), v2_j(&first.us));
        let vt1 = vs.clone() * &t1;
        let vt2 = vs.clone() * &t2;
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
        let drift = vs.clone()
            * &(-(a.clone() * &half * &cr) + &((p01 * &t2 - &(vs.clone() * &p02 * &t1)) * &half) + &v2_dot(&u0, &g));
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
        let v = [fo.vs.clone() * &phi.cos(), phi.sin()];
        let t1 = self.tau1_at(phi);
        let t1dot = fo.a.clone() * &(self.tau1.1.clone() * &phi.cos() - &(self.tau1.0.clone() * &phi.sin()));
        let u = fo.u(phi);
        v2_sub(&v2_scale(&d.a_matrix.mul_vec(&v), &t1), &v2_scale(&v2_j(&u), &(fo.vs.clone() * &t1dot)))
    }
}

/// R₃ᵀ(θ) x.
fn rot3_t<R: Real>(theta: &R, x: &Vec3<R>) -> Vec3<R> {
    let (s, c) = (theta.sin(), theta.cos());
    let [x0, x1, x2] = &x.0;
    let mut y0 = c.clone() * x0;
    y0.add_mul(&s, x1);
    let mut y1 = c * x1;
    y1.sub_mul(&s, x0);
    Vec3([y0, y1, x2.clone()])
}

/// Qᵀm of (smallpsi-m mag) to first order: R₃ᵀ(φ)([0, 0, ς] + ε[−u₂, ςu₁, 0]).
pub fn m_first<R: Real>(fo: &FirstOrder<R>, phi: &R, eps: &R) -> Vec3<R> {
    let u = fo.u(phi);
    let v = Vec3([-(eps.clone() * &u[1]), eps.clone() * &fo.vs * &u[0], fo.vs.clone()]);
    rot3_t(phi, &v)
}

/// Qᵀm to second order. `full_phase = false`: (smallpsi-m mag) as printed,
/// R₃ᵀ(a t + τ⁽⁰⁾)(…); `true`: R₃ᵀ(a t + τ⁽⁰⁾ + ετ⁽¹⁾)(…), the rotation at
/// the full phase τ = τ⁽⁰⁾ + ετ⁽¹⁾ (derivations/small-psi.md). Inside:
/// [0, 0, ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] + ε²[−u₂⁽²⁾, ςu₁⁽²⁾, −ς|u⁽¹⁾|²/2].
pub fn m_second<R: Real>(so: &SecondOrder<R>, phi: &R, eps: &R, full_phase: bool) -> Vec3<R> {
    let fo = &so.first;
    let vs = &fo.vs;
    let u1 = fo.u(phi);
    let u2 = so.u2(phi);
    let e2 = eps.clone() * eps;
    let half = eps.like(0.5);
    let v = Vec3([
        -(eps.clone() * &u1[1]) - &(e2.clone() * &u2[1]),
        vs.clone() * &(eps.clone() * &u1[0] + &(e2.clone() * &u2[0])),
        vs.clone() - &(vs.clone() * &e2 * &v2_dot(&u1, &u1) * &half),
    ]);
    let theta = if full_phase { phi.clone() + &(eps.clone() * &so.tau1_at(phi)) } else { phi.clone() };
    rot3_t(&theta, &v)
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
fn ppt_sum<R: Real>(d: &Derived<R>) -> R {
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
pub fn radius_coefficients<R: Real>(d: &Derived<R>, vs: &R) -> [R; 5] {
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
    let c1 = two.clone() * &s * &(-(vs.clone() * &d1 * &sq) - &(four.clone() * &d2 * &b));
    let c2 = -(two.clone() * &s * &c4) + &sq.sqr() + &(four.clone() * &b.sqr());
    let c3 = two * vs * &sq * &d1 + &(four * &b * &d2);
    [c0, c1, c2, c3, c4]
}

/// The circle's radius. Printed: ε a √(c₀ + c₁a + c₂a² + c₃a³ + c₄a⁴) / (2 det(a²I+A²));
/// corrected: ε a √c₄ / (2 √det(a²I+A²)), i.e. c₁ = c₃ = 0 and
/// c₂ = c₄ (β₁·PPᵀβ₁ + β₂·PPᵀβ₂) (c₀ and c₄ as printed).
pub fn radius<R: Real>(d: &Derived<R>, a: &R, vs: &R, eps: &R, corrected: bool) -> R {
    let am = &d.a_matrix;
    let det = am.mul_mat(am).add_identity(&(a.clone() * a)).det();
    let c = radius_coefficients(d, vs);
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

// ---------------------------------------------------------- the orbit

/// A sampled orbit after its transient (module docs).
#[derive(Clone, Debug)]
pub struct Orbit<R> {
    /// a.
    pub a: R,
    /// ε = sin ψ.
    pub eps: R,
    /// ς.
    pub vs: R,
    /// Sample times.
    pub times: Vec<R>,
    /// Q at the samples.
    pub q: Vec<Mat3<R>>,
    /// Measured phase τ (unwrapped).
    pub tau: Vec<R>,
    /// τ⁽⁰⁾ at the samples (constant + linear part of the fit).
    pub tau0: Vec<R>,
    /// Fitted drift dτ⁽⁰⁾/dt.
    pub drift: f64,
}

impl<R: Real> Orbit<R> {
    /// φ = a t + τ⁽⁰⁾ at sample k.
    pub fn phi(&self, k: usize) -> R {
        self.a.clone() * &self.times[k] + &self.tau0[k]
    }
    /// u⁽¹⁾ measured at sample k: (−ς e₃·β₂, ς e₃·β₁)/ε.
    pub fn u(&self, d: &Derived<R>, k: usize) -> V2<R> {
        let e3 = self.q[k].col(2);
        let f = self.vs.clone() / &self.eps;
        [-(e3.dot(&d.beta[2]) * &f), e3.dot(&d.beta[1]) * &f]
    }
    /// Qᵀm at sample k.
    pub fn m(&self, d: &Derived<R>, k: usize) -> Vec3<R> {
        moment_in_magnetic_frame(&self.q[k], &d.beta[0])
    }
}

/// The transient discarded before sampling (module docs).
pub fn transient<R: Real>(d: &Derived<R>, eps: f64) -> f64 {
    ((1.0 / eps).ln() + SMALL_PSI_TRANSIENT_DECADES * LN_10) / d.relaxation_rate().to_f64()
}

/// The state on the first-order solution at t = 0, τ⁽⁰⁾ = 0:
/// E = exp(ε[u⁽¹⁾(0)×]) E⁽⁰⁾(0), Q(0) = E(0).
fn first_order_start<R: Real>(d: &Derived<R>, fo: &FirstOrder<R>, eps: &R) -> Mat3<R> {
    let vs = &fo.vs;
    let e0 = Mat3::from_cols(&d.beta[1], &d.beta[2].scale(vs), &d.beta[0].scale(vs));
    let u = fo.u(&eps.zero_like());
    let uv = d.beta[1].scale(&(eps.clone() * &u[0])).axpy(&(eps.clone() * &u[1]), &d.beta[2]);
    Mat3::exp_so3(&uv).mul_mat(&e0)
}

fn nearest<R: Real>(x: R, y: &R) -> R {
    let k = ((x.clone() - y).to_f64() / TAU).round();
    x - &(R::pi(y.prec()) * &y.like(2.0 * k))
}

/// Q at each of the increasing `times`, integrating to each in turn (the
/// steps land on the sample times: no dense-output interpolation, whose
/// error exceeds DOP853's tolerance when the steps are long, at small a).
pub fn sample_exact<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q0: &Mat3<R>, t0: &R, times: &[R]) -> Result<Vec<Mat3<R>>, ClaimError> {
    let mut out = Vec::with_capacity(times.len());
    let (mut q, mut t) = (q0.clone(), t0.clone());
    for tk in times {
        if *tk > t {
            q = sim.run(model, &q, &t, tk, |_, _| {})?;
            t = tk.clone();
        }
        out.push(q.clone());
    }
    Ok(out)
}

/// Integrates and samples the orbit at (a, ψ) (module docs).
pub fn orbit<R: SimReal>(sim: &Sim<R>, a: f64, psi: f64, n: usize) -> Result<Orbit<R>, ClaimError> {
    let model: Model<R> = sim.model(a, psi)?;
    let d = &sim.d;
    let pr: &Params<R> = &model.params;
    let (av, eps, vs) = (pr.a.clone(), pr.sin_psi.clone(), pr.varsigma());
    let fo = FirstOrder::new(d, &av, &vs).ok_or_else(|| ClaimError::NotApplicable {
        claim: "small-psi".into(),
        reason: "a²I + A² is singular".into(),
    })?;
    let q0 = first_order_start(d, &fo, &eps);
    let t_tr = sim.num(transient(d, eps.to_f64()));
    let q_tr = sim.run(&model, &q0, &sim.num(0.0), &t_tr, |_, _| {})?;
    let phase = |qk: &Mat3<R>, t: &R| {
        let e1 = lab_frame(qk, &av, t).col(0);
        (vs.clone() * &e1.dot(&d.beta[2])).atan2(&e1.dot(&d.beta[1]))
    };
    // lock the samples to the orbit's own phase (module docs): φ ≈ 0 at the
    // first sample, with τ⁽⁰⁾ ≈ τ − ετ⁽¹⁾ at the end of the transient
    let tau_tr = phase(&q_tr, &t_tr);
    let (t1, t2) = tau_tilde(d, &fo, true);
    let phi_tr = av.clone() * &t_tr + &tau_tr;
    let tau0_tr = tau_tr - &(eps.clone() * &(t1 * &phi_tr.cos() + &(t2 * &phi_tr.sin())));
    let two_pi = R::pi(sim.prec()) * &av.like(2.0);
    let phi0 = av.clone() * &t_tr + &tau0_tr;
    let turns = (phi0.to_f64() / TAU).ceil();
    let delay = (two_pi.clone() * &av.like(turns) - &phi0) / &av;
    let t_start = t_tr.clone() + &delay;
    let period = two_pi / &av;
    let times: Vec<R> = (0..n).map(|k| t_start.clone() + &(period.clone() * &av.like(k as f64 / n as f64))).collect();
    let q = sample_exact(sim, &model, &q_tr, &t_tr, &times)?;
    let mut tau: Vec<R> = Vec::with_capacity(n);
    for (k, qk) in q.iter().enumerate() {
        let t = phase(qk, &times[k]);
        let t = match tau.last() {
            Some(prev) => nearest(t, prev),
            None => t,
        };
        tau.push(t);
    }
    // τ ≈ c₀ + c₁ s + Σ_{k≤3} (α_k cos kas + β_k sin kas), s = t − t₀
    let s: Vec<f64> = times.iter().map(|t| (t.clone() - &times[0]).to_f64()).collect();
    let cols = 8;
    let x = nalgebra::DMatrix::from_fn(n, cols, |i, j| match j {
        0 => 1.0,
        1 => s[i],
        _ => {
            let k = ((j - 2) / 2 + 1) as f64;
            if j % 2 == 0 { (k * a * s[i]).cos() } else { (k * a * s[i]).sin() }
        }
    });
    let y = nalgebra::DVector::from_fn(n, |i, _| (tau[i].clone() - &tau[0]).to_f64());
    let c = x.svd(true, true).solve(&y, 1e-14).map_err(|e| ClaimError::NotApplicable {
        claim: "small-psi".into(),
        reason: format!("the fit of τ failed: {e}"),
    })?;
    let tau0: Vec<R> = (0..n).map(|i| tau[0].clone() + &sim.num(c[0] + c[1] * s[i])).collect();
    Ok(Orbit { a: av, eps, vs, times, q, tau, tau0, drift: c[1] })
}

/// One memoised orbit: computed once; `None` when its computation failed
/// (the caller then recomputes it, uncached, to report the error).
type Cell = Arc<OnceLock<Option<Arc<dyn Any + Send + Sync>>>>;
type Cache = Mutex<HashMap<String, Cell>>;

fn cache() -> &'static Cache {
    static C: OnceLock<Cache> = OnceLock::new();
    C.get_or_init(|| Mutex::new(HashMap::new()))
}

/// [`orbit`], memoised per process: the numerical claims of the section
/// share their orbits (key: P, accuracy, a, ψ, samples). Claims running in
/// parallel that ask for the same orbit wait for the one computation.
pub fn cached_orbit<R: SimReal>(sim: &Sim<R>, a: f64, psi: f64, n: usize) -> Result<Arc<Orbit<R>>, ClaimError> {
    let key = format!("{:?}|{}|{a:?}|{psi:?}|{n}", sim.d.p.to_f64(), sim.acc.label());
    let cell: Option<Cell> = cache().lock().ok().map(|mut c| c.entry(key).or_default().clone());
    let Some(cell) = cell else {
        return Ok(Arc::new(orbit(sim, a, psi, n)?));
    };
    let v = cell.get_or_init(|| orbit(sim, a, psi, n).ok().map(|o| Arc::new(o) as Arc<dyn Any + Send + Sync>));
    match v.clone().map(|v| v.downcast::<Orbit<R>>()) {
        Some(Ok(o)) => Ok(o),
        _ => Ok(Arc::new(orbit(sim, a, psi, n)?)),
    }
}

// -------------------------------------------------------- regime, points

/// ε of a point: `eps` for a sweep, sin ψ for a block.
fn eps_of(pt: &Point) -> f64 {
    pt.eps.unwrap_or_else(|| pt.psi.sin())
}

fn small_eps(pt: &Point) -> Result<(), String> {
    let e = eps_of(pt);
    if e > 0.0 && e <= REGIME_FACTOR {
        Ok(())
    } else {
        Err(format!("ε = sin ψ = {e} is not ≪ 1; the small-sin ψ regime is taken as ε ≤ {REGIME_FACTOR}"))
    }
}

/// The blocks (a, ψ) of a point (module docs): for a sweep, the a of the
/// sweep up to the point's own a.
fn blocks(pt: &Point, sweep: &[f64]) -> Vec<(f64, f64)> {
    match pt.eps {
        Some(e) => {
            let s = e.asin();
            sweep.iter().filter(|&&a| a <= pt.a * (1.0 + 1e-9)).flat_map(|&a| [(a, s), (a, PI - s)]).collect()
        }
        None => vec![(pt.a, pt.psi)],
    }
}

/// Local study of a sweep point: ε, ε/2, … ε/16 (five points, as every
/// `check`).
fn sweep_local(pt: &Point) -> Vec<Point> {
    match pt.eps {
        Some(e) => LOCAL_EPS_FACTORS.iter().map(|f| Point { eps: Some(e * f), ..*pt }).collect(),
        None => vec![*pt],
    }
}

/// The factors of ε of a local study (`check`).
const LOCAL_EPS_FACTORS: [f64; 5] = [1.0, 0.5, 0.25, 0.125, 0.0625];

/// Sweep points at each ε, sweeping the a up to `a_max`.
fn sweep_points(eps: &[f64], a_max: f64) -> Vec<Point> {
    eps.iter().map(|&e| Point::with_eps(a_max, e.asin(), e)).collect()
}

/// Largest a of the quick first-order sweeps (a = 10² alone costs more than
/// the rest of a quick sweep; the full studies reach it).
pub const QUICK_A_MAX: f64 = 10.0;

// ------------------------------------------------------ the orbit claims

/// Which quantity an [`OrbitClaim`] compares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum What {
    /// `small-psi/u1`.
    U1,
    /// `small-psi/tau1` (and `/corrected`).
    Tau1 {
        /// Corrected τ̃.
        corrected: bool,
    },
    /// `small-psi/magnetic-frame`.
    MagneticFrame,
    /// `small-psi/circle-centre` (and `/corrected`).
    Centre {
        /// Corrected centre.
        corrected: bool,
    },
    /// `small-psi/circle-radius` (and `/corrected`).
    Radius {
        /// Corrected radius.
        corrected: bool,
    },
    /// `small-psi/second-order` (and `/corrected`).
    SecondOrder {
        /// Full phase.
        corrected: bool,
    },
}

/// A claim measured on sampled orbits (module docs).
pub struct OrbitClaim {
    /// What it compares.
    pub what: What,
}

static U1_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/u1",
    label: "smallpsi-u1",
    section: "5.1",
    statement: "[u₁, u₂] = −a(a²I + A²)⁻¹A[ς cos φ, sin φ] − (a²I + A²)⁻¹A²[−ς sin φ, cos φ], φ = a t + τ⁽⁰⁾; relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static TAU1_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/tau1",
    label: "sec-smallpsi exp",
    section: "5.1",
    statement: "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with the printed τ̃₁, τ̃₂; relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static TAU1C_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/tau1/corrected",
    label: "sec-smallpsi exp",
    section: "5.1",
    statement: "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with τ̃₁ = (Pβ₂·β₀ − ς g·U_s)/a, τ̃₂ = ς(g·U_c − Pβ₁·β₀)/a, g = [Pβ₂·β₀, −Pβ₁·β₀] (the negatives of the printed ones); relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/tau1"),
};
static MAG_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/magnetic-frame",
    label: "smallpsi-m mag",
    section: "5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾)([0, 0, ς] + ε[−u₂, ςu₁, 0]) + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static CENTRE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-centre",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "Qᵀm ⊥ e₃ runs on a circle of centre m₀ = ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² − a²(β₁·PPᵀβ₁ + β₂·PPᵀβ₂), a(a² + σ₁σ₂cos ι)(β₂·Pβ₁ − β₁·Pβ₂)] + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static CENTREC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-centre/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "centre m₀ = ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² + a² tr A², −a(a² + σ₁σ₂cos ι) tr A] + O(ε²) (two signs changed)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/circle-centre"),
};
static RADIUS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-radius",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "radius r = ε a √(c₀ + c₁a + c₂a² + c₃a³ + c₄a⁴) / (2 det(a²I+A²)) with the printed c₀ … c₄, + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static RADIUSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-radius/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "radius r = ε a √c₄ / (2 √det(a²I+A²)) = ε a |λ₁ − λ₂| / (2√((a²+λ₁²)(a²+λ₂²))), λᵢ the eigenvalues of A, + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/circle-radius"),
};
static SECOND_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order",
    label: "smallpsi-m mag, sec-smallpsi",
    section: "5.1–5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾)([0,0,ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] + ε²[−u⁽²⁾·β₂, ςu⁽²⁾·β₁, −ς|u⁽¹⁾|²/2]) + O(ε³), as printed, with the derived u⁽²⁾ (affine in cos 2φ, sin 2φ)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static SECONDC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order/corrected",
    label: "smallpsi-m mag, sec-smallpsi",
    section: "5.1–5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾ + ετ⁽¹⁾)(same vector) + O(ε³): the rotation at the full phase, with the corrected τ⁽¹⁾ and the derived u⁽²⁾",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/second-order"),
};

/// ε of the second-order studies (the error ε³ must stay resolvable in f64).
pub const SECOND_EPS: [f64; 4] = [0.08, 0.04, 0.02, 0.01];
/// The second-order sweep of a.
pub const SECOND_A: [f64; 4] = [1e-2, 1e-1, 1.0, 10.0];
/// The quick second-order sweep of ε (the full one: the O(ε²) term the
/// printed formula drops is small for some swimmers, e.g. ι ≈ 0.01, and
/// shows only below ε ≈ 0.02).
pub const SECOND_EPS_QUICK: [f64; 4] = SECOND_EPS;

impl OrbitClaim {
    fn second(&self) -> bool {
        matches!(self.what, What::SecondOrder { .. })
    }
    fn sweep(&self) -> &'static [f64] {
        if self.second() { &SECOND_A } else { &SWEEP_A }
    }
    fn relative(&self) -> bool {
        matches!(self.what, What::U1 | What::Tau1 { .. })
    }

    /// One block: (predicted, measured, note).
    fn block<R: SimReal>(&self, sim: &Sim<R>, o: &Orbit<R>) -> Result<(Vec<R>, Vec<R>, String), ClaimError> {
        let d = &sim.d;
        let n = o.q.len();
        let fo = FirstOrder::new(d, &o.a, &o.vs).ok_or_else(|| ClaimError::NotApplicable {
            claim: self.info().id.into(),
            reason: "a²I + A² is singular".into(),
        })?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut note = String::new();
        match self.what {
            What::U1 => {
                for k in 0..n {
                    pred.extend(fo.u(&o.phi(k)));
                    meas.extend(o.u(d, k));
                }
            }
            What::Tau1 { corrected } => {
                let (t1, t2) = tau_tilde(d, &fo, corrected);
                for k in 0..n {
                    let phi = o.phi(k);
                    pred.push(t1.clone() * &phi.cos() + &(t2.clone() * &phi.sin()));
                    meas.push((o.tau[k].clone() - &o.tau0[k]) / &o.eps);
                }
            }
            What::MagneticFrame => {
                for k in 0..n {
                    pred.extend(m_first(&fo, &o.phi(k), &o.eps).0);
                    meas.extend(o.m(d, k).0);
                }
            }
            What::Centre { .. } | What::Radius { .. } => {
                let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
                    .map(|k| {
                        let m = o.m(d, k);
                        (m.0[0].to_f64(), m.0[1].to_f64())
                    })
                    .unzip();
                let c = fit::circle(&x, &y).ok_or_else(|| ClaimError::NotApplicable {
                    claim: self.info().id.into(),
                    reason: "the circle fit failed".into(),
                })?;
                note = format!("Kåsa fit: centre ({:.6e}, {:.6e}), r {:.6e}, geometric RMS residual {:.2e}", c.cx, c.cy, c.r, c.residual);
                if let What::Centre { corrected } = self.what {
                    pred.extend(centre(d, &o.a, &o.eps, corrected));
                    meas.push(sim.num(c.cx));
                    meas.push(sim.num(c.cy));
                }
                if let What::Radius { corrected } = self.what {
                    pred.push(radius(d, &o.a, &o.vs, &o.eps, corrected));
                    meas.push(sim.num(c.r));
                }
            }
            What::SecondOrder { corrected } => {
                let so = SecondOrder::new(d, &o.a, &o.vs).ok_or_else(|| ClaimError::NotApplicable {
                    claim: self.info().id.into(),
                    reason: "A or A² + 4a²I is singular".into(),
                })?;
                for k in 0..n {
                    pred.extend(m_second(&so, &o.phi(k), &o.eps, corrected).0);
                    meas.extend(o.m(d, k).0);
                }
            }
        }
        Ok((pred, meas, note))
    }
}

fn norm<R: Real>(v: &[R]) -> R {
    let mut s = v[0].zero_like();
    for x in v {
        s.add_mul(x, x);
    }
    s.sqrt()
}

impl Measure for OrbitClaim {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let bl = blocks(pt, self.sweep());
        let orbits: Vec<Arc<Orbit<R>>> =
            bl.par_iter().map(|&(a, psi)| cached_orbit(sim, a, psi, SAMPLES)).collect::<Result<_, _>>()?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut notes = Vec::new();
        let mut phys_pred = Vec::new();
        let mut phys_meas = Vec::new();
        let mut weights = Vec::new();
        for o in &orbits {
            let (p, m, note) = self.block(sim, o)?;
            phys_pred.extend(p.iter().map(Real::to_f64));
            phys_meas.extend(m.iter().map(Real::to_f64));
            let scale = if self.relative() {
                norm(&m)
            } else {
                FirstOrder::new(&sim.d, &o.a, &o.vs).map(|f| f.rms()).unwrap_or_else(|| o.a.like(1.0))
            };
            let err = {
                let dv: Vec<R> = p.iter().zip(&m).map(|(x, y)| x.clone() - y).collect();
                (norm(&dv) / &(if self.relative() { norm(&m) } else { o.a.like(1.0) })).to_f64()
            };
            notes.push(format!(
                "a={:.0e} ς={:+}: {} {:.3e}{}",
                o.a.to_f64(),
                o.vs.to_f64(),
                if self.relative() { "rel" } else { "abs" },
                err,
                if note.is_empty() { String::new() } else { format!(" ({note})") }
            ));
            let inv = o.a.like(1.0) / &scale;
            weights.push(format!("{:.6e} (a = {:.0e})", inv.to_f64(), o.a.to_f64()));
            pred.extend(p.into_iter().map(|x| x * &inv));
            meas.extend(m.into_iter().map(|x| x * &inv));
        }
        let head = if pt.eps.is_some() {
            "blocks weighted by 1/scale (relative: ‖meas‖; absolute: ‖u⁽¹⁾‖ rms); per block".to_string()
        } else {
            "one block".to_string()
        };
        let stride = match self.what {
            What::U1 | What::Centre { .. } => 2,
            What::Tau1 { .. } | What::Radius { .. } => 1,
            What::MagneticFrame | What::SecondOrder { .. } => 3,
        };
        let mut raw = Raw::vector(pred, meas).with_stride(stride).with_note(format!("{head}: {}", notes.join("; ")));
        raw.physical = Some(crate::claims::Physical {
            predicted: phys_pred,
            measured: phys_meas,
            normalisation: format!(
                "each block multiplied by {} ({}) before pooling: {}",
                if self.relative() { "1/‖meas‖" } else { "1/(rms ‖u⁽¹⁾‖)" },
                if self.relative() { "relative" } else { "absolute" },
                weights.join(", ")
            ),
        });
        Ok(raw)
    }
}

impl Claim for OrbitClaim {
    fn info(&self) -> &ClaimInfo {
        match self.what {
            What::U1 => &U1_INFO,
            What::Tau1 { corrected: false } => &TAU1_INFO,
            What::Tau1 { corrected: true } => &TAU1C_INFO,
            What::MagneticFrame => &MAG_INFO,
            What::Centre { corrected: false } => &CENTRE_INFO,
            What::Centre { corrected: true } => &CENTREC_INFO,
            What::Radius { corrected: false } => &RADIUS_INFO,
            What::Radius { corrected: true } => &RADIUSC_INFO,
            What::SecondOrder { corrected: false } => &SECOND_INFO,
            What::SecondOrder { corrected: true } => &SECONDC_INFO,
        }
    }
    fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), String> {
        small_eps(pt)
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        eps_of(pt)
    }
    fn study_points(&self, _sw: &Swimmer, quick: bool) -> Vec<Point> {
        match (self.second(), quick) {
            (true, true) => sweep_points(&SECOND_EPS_QUICK, SECOND_A[SECOND_A.len() - 1]),
            (true, false) => sweep_points(&SECOND_EPS, SECOND_A[SECOND_A.len() - 1]),
            (false, true) => sweep_points(&STUDY_EPS_QUICK, QUICK_A_MAX),
            (false, false) => sweep_points(&STUDY_EPS, SWEEP_A[SWEEP_A.len() - 1]),
        }
    }
    fn local_points(&self, _sw: &Swimmer, pt: &Point) -> Vec<Point> {
        sweep_local(pt)
    }
    fn first_rung(&self) -> usize {
        1
    }
    fn last_rung(&self) -> usize {
        2
    }
}

// ---------------------------------------------------------------- limits

/// `small-psi/limits` (smallpsi-a small): ‖u⁽¹⁾‖ ~ 1/a as a → ∞, and
/// `small-psi/limits-low-a` (smallpsi-a large): ‖u⁽¹⁾‖ ~ 1 as a → 0 (the
/// paper's two labels are attached to the opposite limits). Measured: the
/// RMS over a fast period of the measured u⁽¹⁾ at ε = 10⁻², ψ = asin ε; its
/// growth law in 1/a (resp. a) is fitted.
pub struct Limits {
    /// a → ∞ (else a → 0).
    pub large_a: bool,
}

static LIM_HI_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/limits",
    label: "smallpsi-a small",
    section: "5.1",
    statement: "‖u⁽¹⁾‖ ~ 1/a as a → ∞ (fitted exponent in 1/a: 1)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent: 1.0 },
    corrects: None,
};
static LIM_LO_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/limits-low-a",
    label: "smallpsi-a large",
    section: "5.1",
    statement: "‖u⁽¹⁾‖ ~ 1 as a → 0 (fitted exponent in a: 0)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::A, exponent: 0.0 },
    corrects: None,
};

/// ε of the limits studies.
pub const LIMITS_EPS: f64 = 1e-2;

impl Measure for Limits {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let o = cached_orbit(sim, pt.a, pt.psi, SAMPLES)?;
        let d = &sim.d;
        let n = o.q.len();
        let mut s = o.a.zero_like();
        for k in 0..n {
            let u = o.u(d, k);
            s += &v2_dot(&u, &u);
        }
        let rms = (s / &o.a.like(n as f64)).sqrt();
        let pred = FirstOrder::new(d, &o.a, &o.vs).map(|f| f.rms()).unwrap_or_else(|| o.a.zero_like());
        Ok(Raw::scalar(pred, rms).with_note("predicted: RMS of the printed u⁽¹⁾; measured: RMS of (−ς e₃·β₂, ς e₃·β₁)/ε"))
    }
}

impl Claim for Limits {
    fn info(&self) -> &ClaimInfo {
        if self.large_a { &LIM_HI_INFO } else { &LIM_LO_INFO }
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), String> {
        small_eps(pt)?;
        let (s1, s2) = (sw.d.sigma1, sw.d.sigma2);
        if self.large_a {
            if 1.0 / pt.a <= REGIME_FACTOR / s1 { Ok(()) } else { Err(format!("a = {} is not ≫ σ₁ = {s1:.4}", pt.a)) }
        } else if pt.a <= REGIME_FACTOR * s2 {
            Ok(())
        } else {
            Err(format!("a = {} is not ≪ σ₂ = {s2:.4}", pt.a))
        }
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        if self.large_a { 1.0 / pt.a } else { pt.a }
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        // a → 0 is cheap (the motion slows): seven halvings, a factor 128,
        // so that an exponent 0.3 off (a factor 4 over the range) shows;
        // a → ∞ costs like a: five doublings in the full study
        let n = match (self.large_a, quick) {
            (true, true) => 4,
            (true, false) => 5,
            (false, true) => 7,
            (false, false) => 8,
        };
        let psi = LIMITS_EPS.asin();
        (0..n)
            .map(|k| {
                let f = 2f64.powi(k);
                let a = if self.large_a { 10.0 * sw.d.sigma1.max(1.0) * f } else { 0.1 * sw.d.sigma2 / f };
                Point::new(a, psi)
            })
            .collect()
    }
    fn first_rung(&self) -> usize {
        1
    }
    fn last_rung(&self) -> usize {
        2
    }
}

// ------------------------------------------------------------ drift

/// `small-psi/phase-drift` (derived, not printed; derivations/small-psi.md):
/// the mean of τ̇⁽²⁾ makes the phase drift, τ⁽⁰⁾ ↦ τ⁽⁰⁾ + ε²d₂t, with
/// d₂ = ς(−(a/2) U_c×U_s + (Pβ₁·β₀ τ̃₂ − ς Pβ₂·β₀ τ̃₁)/2 + u₀·[Pβ₂·β₀, −Pβ₁·β₀])
/// ([`SecondOrder::drift`]). Since τ(t + T) = τ(t) − aT + 2π over one
/// period T of the motion in the magnetic frame, the drift is 2π/T − a:
/// measured from the SO(3) period T of (sysQ) ([`crate::period`]) as
/// (2π/T − a)/ε², against d₂; relative error O(ε²) (the drift is even in ε:
/// ε ↦ −ε is the half-period time shift of the field). Blocks over a as in
/// the other sweeps.
pub struct PhaseDrift;

static DRIFT_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/phase-drift",
    label: "sec-smallpsi (derived)",
    section: "5.1",
    statement: "derived, not in the paper: the magnetic-frame period is T = 2π/(a + ε²d₂) + …, d₂ = ⟨τ̇⁽²⁾⟩; relative error of (2π/T − a)/ε² O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Relative },
    corrects: None,
};

/// The a of the drift sweep (at a ≥ 10 the drift, ~ε²/a, is below what the
/// period resolves in f64 once divided by ε²; there d₂ tends to the
/// large-a drift rate of section 4, see derivations/small-psi.md).
pub const DRIFT_A: [f64; 3] = [1e-2, 1e-1, 1.0];
/// ε of the drift studies.
pub const DRIFT_EPS: [f64; 5] = [0.16, 0.08, 0.04, 0.02, 0.01];
/// ε of the quick drift studies (half octaves; the drift divided by ε² loses
/// resolution fast as ε decreases).
pub const DRIFT_EPS_QUICK: [f64; 6] = [0.16, 0.113_137_084_989_847_6, 0.08, 0.056_568_542_494_923_8, 0.04, 0.028_284_271_247_461_9];

impl Measure for PhaseDrift {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let bl = blocks(pt, &DRIFT_A);
        let d = &sim.d;
        let res: Vec<(R, R, f64, String)> = bl
            .par_iter()
            .map(|&(a, psi)| -> Result<(R, R, f64, String), ClaimError> {
                let model = sim.model(a, psi)?;
                let pr = &model.params;
                let (av, eps, vs) = (pr.a.clone(), pr.sin_psi.clone(), pr.varsigma());
                let so = SecondOrder::new(d, &av, &vs).ok_or_else(|| ClaimError::NotApplicable {
                    claim: DRIFT_INFO.id.into(),
                    reason: "A or A² + 4a²I is singular".into(),
                })?;
                let q0 = first_order_start(d, &so.first, &eps);
                let t_tr = transient(d, eps.to_f64());
                let opts = crate::period::PeriodOptions { transient: t_tr, periods: 2, max_time: 3.0 * TAU / a + 100.0 };
                let r = sim.period(&model, &q0, &opts)?;
                let e2 = eps.clone() * &eps;
                let two_pi = R::pi(sim.prec()) * &av.like(2.0);
                let meas = (two_pi.clone() / &r.period - &av) / &e2;
                // δ(2π/T)/ε² = 2π δT/(T² ε²)
                let own = (two_pi / &(r.period.clone() * &r.period * &e2)).to_f64() * r.error_estimate.to_f64();
                let rel = ((so.drift.clone() - &meas) / &meas).abs().to_f64();
                let note = format!("a={a:.0e} ς={:+}: d₂ {:.6e} measured {:.6e} rel {rel:.2e}", vs.to_f64(), so.drift.to_f64(), meas.to_f64());
                Ok((so.drift, meas, own, note))
            })
            .collect::<Result<_, _>>()?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut own: f64 = 0.0;
        let mut notes = Vec::new();
        for (p, m, o, note) in res {
            let inv = m.like(1.0) / &m.abs();
            own = own.hypot(o * inv.to_f64());
            pred.push(p * &inv);
            meas.push(m * &inv);
            notes.push(note);
        }
        Ok(Raw::vector(pred, meas).with_stride(1).with_own_error(own).with_note(format!("blocks weighted by 1/|measured|: {}", notes.join("; "))))
    }
}

impl Claim for PhaseDrift {
    fn info(&self) -> &ClaimInfo {
        &DRIFT_INFO
    }
    fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), String> {
        small_eps(pt)
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        eps_of(pt)
    }
    fn study_points(&self, _sw: &Swimmer, quick: bool) -> Vec<Point> {
        sweep_points(if quick { &DRIFT_EPS_QUICK } else { &DRIFT_EPS }, DRIFT_A[DRIFT_A.len() - 1])
    }
    fn local_points(&self, _sw: &Swimmer, pt: &Point) -> Vec<Point> {
        sweep_local(pt)
    }
    fn first_rung(&self) -> usize {
        1
    }
    fn last_rung(&self) -> usize {
        2
    }
}

// -------------------------------------------------------- det identity

/// `small-psi/det-identity` (sec-smallpsi): det(a²I + A²) =
/// (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴, by identity testing at the working
/// precision (256 bits) on the swimmer and on [`IDENTITY_SWIMMERS`] fixed
/// random swimmers, at a = 10⁻³, 1, 10². Also compared, as the steps behind
/// it: A − Aᵀ = 0 and det A − σ₁σ₂ cos ι = 0 (A is the compression of M₂₂ to
/// span(β₁, β₂), so symmetric, with det A = det M₂₂ (β₀·M₂₂⁻¹β₀)).
pub struct DetIdentity;

/// Number of random swimmers of the identity claims.
pub const IDENTITY_SWIMMERS: usize = 4;

static DET_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/det-identity",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "det(a²I + A²) = (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// A swimmer whose A is far from diagonal (A₁₂/A₁₁ ≈ 0.17) and whose
/// β₀·Pβ₁, β₀·Pβ₂ are both non-zero: M₂₂ a generic symmetric positive
/// definite matrix, the moment generic. The random swimmers of
/// [`RandomSpec`] couple m weakly to the plane ⊥ m (‖v‖ ≤ 0.3 α₂), so their
/// A is nearly diagonal in (β₁, β₂), as the helix's is exactly: this one
/// exercises the off-diagonal terms of the section's formulas.
pub fn skew_swimmer() -> Result<Swimmer, crate::error::SwimmerError> {
    use crate::swimmer::{Decimal, MatrixKind};
    let m = [[1.1372, -0.0092, -0.3892], [-0.0092, 0.1074, 0.1438], [-0.3892, 0.1438, 0.5383]];
    Swimmer::new(
        "skew",
        "generic rotational mobility with a strongly non-diagonal A (magswim small-psi tests)",
        Some("magswim::claims::small_psi::skew_swimmer".into()),
        None,
        MatrixKind::RotationalMobility,
        m.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect(),
        [0.9922, 0.0674, -0.1053].map(Decimal::from_f64),
    )
}

/// Fixed random swimmers (a deterministic spread of [`RandomSpec`]) and
/// [`skew_swimmer`].
pub fn identity_swimmers() -> Vec<Swimmer> {
    skew_swimmer().into_iter().chain((0..IDENTITY_SWIMMERS)
        .filter_map(|k| {
            let x = k as f64;
            RandomSpec {
                frame: [0.9 * x - 1.3, 1.7 - 0.6 * x, 0.4 + 0.5 * x],
                alpha2: 0.05 + 0.11 * x,
                ratio: 0.3 + 0.8 * x,
                theta: 0.35 + 0.7 * x,
                v: [0.2 - 0.13 * x, -0.15 + 0.1 * x],
                delta: 0.1 + 0.6 * x,
            }
            .build()
            .ok()
        }))
        .collect()
}

impl Measure for DetIdentity {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let prec = sim.prec();
        let mut ds = vec![sim.d.clone()];
        for sw in identity_swimmers() {
            ds.push(sw.derived_at::<R>(prec)?);
        }
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let a = sim.num(pt.a);
        for d in &ds {
            let (lhs, rhs) = det_identity_sides(d, &a);
            pred.push(rhs);
            meas.push(lhs);
            let am = &d.a_matrix;
            pred.push(am.0[0][1].zero_like());
            meas.push(am.0[0][1].clone() - &am.0[1][0]);
            pred.push(d.sigma1.clone() * &d.sigma2 * &d.cos_iota);
            meas.push(am.det());
        }
        Ok(Raw::vector(pred, meas).with_note(format!(
            "per swimmer (this one and {IDENTITY_SWIMMERS} random): det(a²I+A²) vs (σ₁σ₂cos ι)² + a² tr A² + a⁴; A₁₂ − A₂₁ vs 0; det A vs σ₁σ₂ cos ι"
        )))
    }
}

impl Claim for DetIdentity {
    fn info(&self) -> &ClaimInfo {
        &DET_INFO
    }
    fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), String> {
        if pt.a > 0.0 && pt.a.is_finite() { Ok(()) } else { Err("a must be positive".into()) }
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.a
    }
    fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
        [1e-3, 1.0, 1e2].iter().map(|&a| Point::new(a, 0.1)).collect()
    }
    fn first_rung(&self) -> usize {
        crate::sim::LADDER.len() - 1
    }
}

// ------------------------------------------------- algebraic expansions

/// Fixed test frames (rotation vectors) and times of the algebraic claims.
const FRAMES: [[f64; 3]; 3] = [[0.3, -1.1, 0.6], [1.9, 0.4, -0.7], [-0.5, 0.2, 2.4]];
const TIMES: [f64; 3] = [0.37, 2.1, 5.3];

/// Both signs ς at ε: ψ = asin ε and π − asin ε.
fn both_psi(eps: f64) -> [f64; 2] {
    let s = eps.asin();
    [s, PI - s]
}

macro_rules! eps_boilerplate {
    ($corrected:expr, $printed:expr) => {
        fn info(&self) -> &ClaimInfo {
            if self.corrected { $corrected } else { $printed }
        }
        fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), String> {
            small_eps(pt)
        }
        fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
            eps_of(pt)
        }
        fn study_points(&self, _sw: &Swimmer, quick: bool) -> Vec<Point> {
            // evaluations of formulas along the exact motion, cheap: the quick
            // study is the full one less its last halving
            let n = if quick { 7 } else { 8 };
            (0..n).map(|k| 0.1 / 2f64.powi(k)).map(|e| Point::with_eps(1.0, e.asin(), e)).collect()
        }
        fn local_points(&self, _sw: &Swimmer, pt: &Point) -> Vec<Point> {
            let e = eps_of(pt);
            LOCAL_EPS_FACTORS.iter().map(|f| Point::with_eps(pt.a, (e * f).asin(), e * f)).collect()
        }
        fn first_rung(&self) -> usize {
            crate::sim::LADDER.len() - 1
        }
    };
}

/// `small-psi/rhs-expansion` (sys-smallpsi): the lab-frame equation
/// ėᵢ = −(P B) × eᵢ at ε = sin ψ,
/// ėᵢ = −ς(P e₃) × eᵢ − ε(P R₃(at)e₁) × eᵢ − ς(ε²/2)(P e₃) × eᵢ + O(ε³),
/// "R₃(at)e₁" being cos(at) e₁ + sin(at) e₂. Compared with the exact right
/// side at three fixed frames and times, at ψ = asin ε and π − asin ε, at
/// 256 bits. `corrected`: + ς(ε²/2)(P e₃) × eᵢ, from cos ψ = ς(1 − ε²/2 + O(ε⁴)).
pub struct RhsExpansion {
    /// Corrected sign of the ε² term.
    pub corrected: bool,
}

static RHS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/rhs-expansion",
    label: "sys-smallpsi",
    section: "5",
    statement: "ėᵢ = −ς(Pe₃)×eᵢ − ε(P R₃(at)e₁)×eᵢ − ς(ε²/2)(Pe₃)×eᵢ + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static RHSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/rhs-expansion/corrected",
    label: "sys-smallpsi",
    section: "5",
    statement: "ėᵢ = −ς(Pe₃)×eᵢ − ε(P R₃(at)e₁)×eᵢ + ς(ε²/2)(Pe₃)×eᵢ + O(ε³) (cos ψ = ς(1 − ε²/2 + O(ε⁴)))",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/rhs-expansion"),
};

impl Measure for RhsExpansion {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let eps = eps_of(pt);
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            let half_e2 = e.clone() * &e * &e.like(0.5);
            let c2 = if self.corrected { vs.clone() * &half_e2 } else { -(vs.clone() * &half_e2) };
            for (v, t) in FRAMES.iter().zip(TIMES) {
                let ef = Mat3::exp_so3(&Vec3::from_f64(*v, sim.prec()));
                let es = [ef.col(0), ef.col(1), ef.col(2)];
                let t = sim.num(t);
                let omega = d.p.mul_vec(&model.field_lab(&t, &es));
                let at = pr.a.clone() * &t;
                let r = es[0].scale(&at.cos()).axpy(&at.sin(), &es[1]);
                let pe3 = d.p.mul_vec(&es[2]);
                let pr1 = d.p.mul_vec(&r);
                for ei in &es {
                    meas.extend(ei.cross(&omega).0);
                    let x = pe3.cross(ei).scale(&(-vs.clone())).axpy(&(-e.clone()), &pr1.cross(ei)).axpy(&c2, &pe3.cross(ei));
                    pred.extend(x.0);
                }
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}

impl Claim for RhsExpansion {
    eps_boilerplate!(&RHSC_INFO, &RHS_INFO);
}

/// The stable-family element e⁽⁰⁾(τ) = E₀(τ): columns
/// cos τ β₁ + ς sin τ β₂, −sin τ β₁ + ς cos τ β₂, ςβ₀.
pub fn e0_frame<R: Real>(d: &Derived<R>, tau: &R, vs: &R) -> Mat3<R> {
    let (s, c) = (tau.sin(), tau.cos());
    let e1 = d.beta[1].scale(&c).axpy(&(vs.clone() * &s), &d.beta[2]);
    let e2 = d.beta[1].scale(&(-s)).axpy(&(vs.clone() * &c), &d.beta[2]);
    Mat3::from_cols(&e1, &e2, &d.beta[0].scale(vs))
}

/// `small-psi/zeroth-sol` (smallpsi-zeroth-sol): with τ = τ⁽⁰⁾ + ετ⁽¹⁾, the
/// components of e₁, e₂ on β₁, β₂ (where u⁽¹⁾ × eᵢ⁽⁰⁾ ∥ β₀ contributes
/// nothing) are, as printed,
/// e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ε(−sin τ⁽¹⁾β₁ + ς cos τ⁽¹⁾β₂) + O(ε²),
/// e₂ = −sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂ − ε(cos τ⁽¹⁾β₁ + ς sin τ⁽¹⁾β₂) + O(ε²).
/// Compared with the exact e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾) at fixed (τ⁽⁰⁾, τ⁽¹⁾) pairs.
/// `corrected`: the ε terms read τ⁽¹⁾(−sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂) and
/// −τ⁽¹⁾(cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂) (the τ-derivative of e⁽⁰⁾ times τ⁽¹⁾).
pub struct ZerothSol {
    /// Corrected ε terms.
    pub corrected: bool,
}

static ZS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/zeroth-sol",
    label: "smallpsi-zeroth-sol",
    section: "5.1",
    statement: "e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ε(−sin τ⁽¹⁾β₁ + ς cos τ⁽¹⁾β₂) + O(ε²), e₂ likewise (components on β₁, β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static ZSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/zeroth-sol/corrected",
    label: "smallpsi-zeroth-sol",
    section: "5.1",
    statement: "e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ετ⁽¹⁾(−sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂) + O(ε²), e₂ = … − ετ⁽¹⁾(cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂) + O(ε²) (components on β₁, β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/zeroth-sol"),
};

/// (τ⁽⁰⁾, τ⁽¹⁾) pairs of the zeroth-order claim.
const TAU_PAIRS: [(f64, f64); 3] = [(0.7, 1.3), (2.9, -0.4), (-1.2, 2.2)];

impl Measure for ZerothSol {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let d = &sim.d;
        let e = sim.num(eps_of(pt));
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for vs in [1.0, -1.0] {
            let vs = sim.num(vs);
            for (t0, t1) in TAU_PAIRS {
                let (t0, t1) = (sim.num(t0), sim.num(t1));
                let exact = e0_frame(d, &(t0.clone() + &(e.clone() * &t1)), &vs);
                let base = e0_frame(d, &t0, &vs);
                let (s1, c1) = if self.corrected {
                    (t1.clone() * &t0.sin(), t1.clone() * &t0.cos())
                } else {
                    (t1.sin(), t1.cos())
                };
                let d1 = d.beta[1].scale(&(-s1.clone())).axpy(&(vs.clone() * &c1), &d.beta[2]);
                let d2 = d.beta[1].scale(&(-c1)).axpy(&(-(vs.clone() * &s1)), &d.beta[2]);
                for (j, dj) in [(0usize, d1), (1, d2)] {
                    let p = base.col(j).axpy(&e, &dj);
                    let x = exact.col(j);
                    for b in [1usize, 2] {
                        pred.push(p.dot(&d.beta[b]));
                        meas.push(x.dot(&d.beta[b]));
                    }
                }
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}

impl Claim for ZerothSol {
    eps_boilerplate!(&ZSC_INFO, &ZS_INFO);
}

/// Fixed states (u⁽¹⁾ components, τ⁽¹⁾, t) of the equation claims.
const STATES: [([f64; 2], f64, f64); 3] = [([0.8, -0.3], 0.6, 0.37), ([-0.2, 1.1], -1.4, 2.1), ([0.5, 0.9], 0.2, 5.3)];
/// Second-order parts (u⁽²⁾ components, τ⁽²⁾) of the same states.
const STATES2: [([f64; 2], f64); 3] = [([0.4, 0.7], -0.3), ([-1.0, 0.2], 0.8), ([0.3, -0.6], 1.5)];

/// The exact angular velocity ξ = −P B of the frame E = exp([η×]) E₀(τ),
/// η = εu⁽¹⁾ + ε²u⁽²⁾, τ = τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾ at time t (Ė = [ξ×]E).
#[allow(clippy::too_many_arguments)]
fn xi_exact<R: Real>(d: &Derived<R>, model: &Model<R>, t: &R, u1: &Vec3<R>, u2: &Vec3<R>, tau: &R, eps: &R) -> Vec3<R> {
    let vs = model.params.varsigma();
    let eta = u1.scale(eps).axpy(&(eps.clone() * eps), u2);
    let e = Mat3::exp_so3(&eta).mul_mat(&e0_frame(d, tau, &vs));
    let es = [e.col(0), e.col(1), e.col(2)];
    d.p.mul_vec(&model.field_lab(t, &es)).neg()
}

fn in_plane<R: Real>(d: &Derived<R>, x: &[R; 2]) -> Vec3<R> {
    d.beta[1].scale(&x[0]).axpy(&x[1], &d.beta[2])
}

/// `small-psi/first-order-eq` (smallpsi-first): the O(ε) part of the
/// lab-frame equation on the expansion is, as printed,
/// ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −ςP(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂).
/// Its left side is the O(ε) angular velocity of the expanded frame, so it
/// must equal ξ/ε + O(ε), ξ = −P B the exact angular velocity at
/// E = exp(ε[u⁽¹⁾×])E₀(τ⁽⁰⁾ + ετ⁽¹⁾), for any u⁽¹⁾ ⊥ β₀, τ⁽¹⁾ and t.
/// Checked at fixed states, at ψ = asin ε and π − asin ε, at 256 bits;
/// relative error O(ε). `corrected`: −P(u⁽¹⁾ × β₀), without the ς.
pub struct FirstOrderEq {
    /// Without the ς.
    pub corrected: bool,
}

static FOE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/first-order-eq",
    label: "smallpsi-first",
    section: "5.1",
    statement: "ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −ςP(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static FOEC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/first-order-eq/corrected",
    label: "smallpsi-first",
    section: "5.1",
    statement: "ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂) (no ς on the first term: ς² = 1)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/first-order-eq"),
};

/// τ⁽⁰⁾ of the equation claims.
const TAU0: f64 = 0.45;

impl Measure for FirstOrderEq {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            for (u, t1, t) in STATES {
                let u1 = in_plane(d, &[sim.num(u[0]), sim.num(u[1])]);
                let t = sim.num(t);
                let tau0 = sim.num(TAU0);
                let tau = tau0.clone() + &(e.clone() * &sim.num(t1));
                let xi = xi_exact(d, &model, &t, &u1, &Vec3::zeros(sim.prec()), &tau, &e);
                meas.extend(xi.scale(&(e.like(1.0) / &e)).0);
                let phi = pr.a.clone() * &t + &tau0;
                let n = d.beta[1].scale(&phi.cos()).axpy(&(vs.clone() * &phi.sin()), &d.beta[2]);
                let f = if self.corrected { e.like(-1.0) } else { -vs.clone() };
                let rhs = d.p.mul_vec(&u1.cross(&d.beta[0])).scale(&f).sub(&d.p.mul_vec(&n));
                pred.extend(rhs.0);
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}

impl Claim for FirstOrderEq {
    eps_boilerplate!(&FOEC_INFO, &FOE_INFO);
}

/// `small-psi/second-order-eq` (sec-smallpsi, second order): as printed,
/// ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ⁽¹⁾ u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ =
/// −ςP(u⁽²⁾×β₀ + ½u⁽¹⁾×(u⁽¹⁾×β₀)) − P(cos φ u⁽¹⁾×β₁ + ς sin φ u⁽¹⁾×β₂).
/// The O(ε²) angular velocity of the expanded frame is
/// u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀, with u̇⁽¹⁾, τ̇⁽¹⁾ from the
/// (corrected) first-order equation; with the printed equation it is the
/// printed right side plus ςτ̇⁽¹⁾u⁽¹⁾×β₀ − ςτ⁽¹⁾u⁽¹⁾×β₀. Compared with
/// (ξ − ε ξ₁)/ε², ξ the exact angular velocity at
/// E = exp([εu⁽¹⁾ + ε²u⁽²⁾]×)E₀(τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾), at fixed states;
/// relative error O(ε). `corrected`: ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ +
/// ½u⁽¹⁾×u̇⁽¹⁾ = −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀)
/// (derivations/small-psi.md).
pub struct SecondOrderEq {
    /// The derived equation.
    pub corrected: bool,
}

static SOE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order-eq",
    label: "sec-smallpsi (second order)",
    section: "5.1",
    statement: "ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = −ςP(u⁽²⁾×β₀ + ½u⁽¹⁾×(u⁽¹⁾×β₀)) − P(cos φ u⁽¹⁾×β₁ + ς sin φ u⁽¹⁾×β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static SOEC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order-eq/corrected",
    label: "sec-smallpsi (second order)",
    section: "5.1",
    statement: "ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/second-order-eq"),
};

impl Measure for SecondOrderEq {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let half = sim.num(0.5);
        for psi in both_psi(eps_of(pt)) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            for ((u, t1, t), (w, t2)) in STATES.iter().zip(STATES2) {
                let u1 = in_plane(d, &[sim.num(u[0]), sim.num(u[1])]);
                let u2 = in_plane(d, &[sim.num(w[0]), sim.num(w[1])]);
                let (t1, t2) = (sim.num(*t1), sim.num(t2));
                let t = sim.num(*t);
                let tau0 = sim.num(TAU0);
                let tau = tau0.clone() + &(e.clone() * &t1) + &(e.clone() * &e * &t2);
                let phi = pr.a.clone() * &t + &tau0;
                let n = d.beta[1].scale(&phi.cos()).axpy(&(vs.clone() * &phi.sin()), &d.beta[2]);
                let np = d.beta[1].scale(&(-phi.sin())).axpy(&(vs.clone() * &phi.cos()), &d.beta[2]);
                // first order (corrected): ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾×β₀) − P n
                let xi1 = d.p.mul_vec(&u1.cross(&d.beta[0])).add(&d.p.mul_vec(&n)).neg();
                let t1dot = vs.clone() * &xi1.dot(&d.beta[0]);
                let u1xb0 = u1.cross(&d.beta[0]);
                let xi2 = if self.corrected {
                    d.p.mul_vec(&np).scale(&(-t1.clone())).sub(&d.p.mul_vec(&u2.cross(&d.beta[0])))
                } else {
                    // printed right side, minus the printed ςτ⁽¹⁾u×β₀ and ½u×u̇ moved over,
                    // plus the ½u×u̇ and ςτ̇⁽¹⁾u×β₀ of the frame's angular velocity
                    let inner = u2.cross(&d.beta[0]).axpy(&half, &u1.cross(&u1xb0));
                    let b1 = u1.cross(&d.beta[1]).scale(&phi.cos());
                    let b2 = u1.cross(&d.beta[2]).scale(&(vs.clone() * &phi.sin()));
                    let rhs = d.p.mul_vec(&inner).scale(&(-vs.clone())).sub(&d.p.mul_vec(&b1.add(&b2)));
                    rhs.axpy(&(-(vs.clone() * &t1)), &u1xb0).axpy(&(vs.clone() * &t1dot), &u1xb0)
                };
                // corrected: ξ₂ = u̇⁽²⁾ + ½u×u̇ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u×β₀ is the right side itself
                pred.extend(xi2.0);
                let xi = xi_exact(d, &model, &t, &u1, &u2, &tau, &e);
                let m = xi.sub(&xi1.scale(&e)).scale(&(e.like(1.0) / &(e.clone() * &e)));
                meas.extend(m.0);
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}

impl Claim for SecondOrderEq {
    eps_boilerplate!(&SOEC_INFO, &SOE_INFO);
}

/// `small-psi/field-magnetic-frame` (sec-smallpsi, after smallpsi-m mag):
/// "in the magnetic frame, the magnetic field is [ε, 0, ς(1 + ε²/2)] + O(ε³)".
/// Compared with b = (sin ψ, 0, cos ψ) at ψ = asin ε and π − asin ε.
/// `corrected`: [ε, 0, ς(1 − ε²/2)] + O(ε³) (in fact O(ε⁴)).
pub struct FieldInMagneticFrame {
    /// Corrected sign.
    pub corrected: bool,
}

static FIELD_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/field-magnetic-frame",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "in the magnetic frame, the field is [ε, 0, ς(1 + ε²/2)] + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static FIELDC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/field-magnetic-frame/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "in the magnetic frame, the field is [ε, 0, ς(1 − ε²/2)] + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/field-magnetic-frame"),
};

impl Measure for FieldInMagneticFrame {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let pr = Params::<R>::from_f64(pt.a, psi, sim.prec())?;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            let h = e.clone() * &e * &e.like(0.5);
            let z = if self.corrected { vs.clone() - &(vs.clone() * &h) } else { vs.clone() + &(vs.clone() * &h) };
            pred.extend([e.clone(), e.zero_like(), z]);
            meas.extend(pr.b().0);
        }
        Ok(Raw::vector(pred, meas))
    }
}

impl Claim for FieldInMagneticFrame {
    eps_boilerplate!(&FIELDC_INFO, &FIELD_INFO);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_order_harmonics_match_a_discrete_fourier_transform_of_the_forcing() {
        for sw in std::iter::once(Swimmer::paper_helix()).chain(identity_swimmers()) {
            for (a, vs) in [(0.03, 1.0), (0.7, -1.0), (12.0, 1.0)] {
                let so = SecondOrder::new(&sw.d, &a, &vs).unwrap();
                let n = 8;
                let mut f = [[0.0; 2]; 3];
                for j in 0..n {
                    let phi = TAU * j as f64 / n as f64;
                    let v = so.forcing_at(&sw.d, &phi);
                    for i in 0..2 {
                        f[0][i] += v[i] / n as f64;
                        f[1][i] += 2.0 * v[i] * (2.0 * phi).cos() / n as f64;
                        f[2][i] += 2.0 * v[i] * (2.0 * phi).sin() / n as f64;
                    }
                }
                for (h, (fh, sh)) in f.iter().zip(&so.forcing).enumerate() {
                    for (i, (x, y)) in fh.iter().zip(sh).enumerate() {
                        assert!((x - y).abs() < 1e-12, "harmonic {h} comp {i}: {x} vs {y}");
                    }
                }
                // u⁽²⁾ solves u̇ = −A u + f: check by central differences
                let h = 1e-5;
                for phi in [0.3, 1.7, 4.0] {
                    let up = so.u2(&(phi + h));
                    let um = so.u2(&(phi - h));
                    let du = [(up[0] - um[0]) / (2.0 * h) * a, (up[1] - um[1]) / (2.0 * h) * a];
                    let au = sw.d.a_matrix.mul_vec(&so.u2(&phi));
                    let f = so.forcing_at(&sw.d, &phi);
                    for i in 0..2 {
                        assert!((du[i] + au[i] - f[i]).abs() < 1e-7 * (1.0 + f[i].abs()), "φ {phi}");
                    }
                }
            }
        }
    }

    #[test]
    fn first_order_solves_its_equation() {
        let sw = Swimmer::paper_helix();
        for (a, vs) in [(0.01, 1.0), (3.0, -1.0)] {
            let fo = FirstOrder::new(&sw.d, &a, &vs).unwrap();
            let h = 1e-5;
            for phi in [0.2, 2.5] {
                let up = fo.u(&(phi + h));
                let um = fo.u(&(phi - h));
                let du = fo.u_dot(&phi);
                let w = [-vs * f64::sin(phi), phi.cos()];
                let r = sw.d.a_matrix.mul_vec(&v2_add(&fo.u(&phi), &w));
                for i in 0..2 {
                    assert!(((up[i] - um[i]) / (2.0 * h) * a - du[i]).abs() < 1e-7);
                    assert!((du[i] + r[i]).abs() < 1e-12, "u̇ = −A(u + w)");
                }
            }
        }
    }

    /// The drift d₂ joins the other two regimes: as a → 0 the period of
    /// section 3, 2π cos ι/(a√(cos²ι − ε²)), gives 2π/T − a → −ε²a/(2cos²ι);
    /// as a → ∞ the drift rate of section 4, −ς σ₁σ₂ ε²/(2a cos ι), with
    /// section 4's τ, which for ς = +1 is this τ.
    #[test]
    fn drift_joins_the_small_and_large_a_limits() {
        for sw in std::iter::once(Swimmer::paper_helix()).chain(identity_swimmers()) {
            let d = &sw.d;
            let c = d.cos_iota;
            for vs in [1.0, -1.0] {
                let a = 1e-4 * d.sigma2;
                let so = SecondOrder::new(d, &a, &vs).unwrap();
                let low = -a / (2.0 * c * c);
                assert!((so.drift - low).abs() < 1e-3 * low.abs(), "a → 0: {} vs {low}", so.drift);
                let a = 1e4 * d.sigma1;
                let so = SecondOrder::new(d, &a, &vs).unwrap();
                let high = -d.sigma1 * d.sigma2 / (2.0 * a * c);
                assert!((so.drift - high).abs() < 1e-3 * high.abs(), "a → ∞: {} vs {high}", so.drift);
            }
        }
    }

    #[test]
    fn corrected_tau_tilde_is_minus_the_printed_one() {
        for sw in identity_swimmers() {
            let fo = FirstOrder::new(&sw.d, &0.4, &-1.0).unwrap();
            let (p1, p2) = tau_tilde(&sw.d, &fo, false);
            let (c1, c2) = tau_tilde(&sw.d, &fo, true);
            assert!((p1 + c1).abs() < 1e-12 && (p2 + c2).abs() < 1e-12);
            assert!(c1.abs() + c2.abs() > 1e-3, "a non-trivial check");
        }
    }
}
