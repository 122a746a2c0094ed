//! Claims of section 4: asymptotic dynamics at large Mason number a.
//!
//! With $T = a t$ and $\varepsilon = 1/a$, (govhigha) is averaged by the
//! near-identity transformation
//!
//! $$e_i = c_i + \varepsilon\\, u^{(1)}\times c_i + \dots \qquad \text{(nearidentity)},$$
//!
//! which turns it into the guiding system (guide) for the frame $c_i$:
//!
//! $$\frac{dc_i}{dt} = \big(g^{(1)} + \varepsilon\\, g^{(2)}\big)\times c_i, \qquad g^{(1)} = -\cos\psi\\, P c_3 \qquad \text{(g1)},$$
//!
//! $$g^{(2)} = \tfrac12 \sin^2\psi\\, \big(P(c_1\times P c_2) + P(P c_1\times c_2) - P c_1\times P c_2\big) \qquad \text{(g2)},$$
//!
//! with $u^{(1)} = \sin\psi\\, (-\sin T\\, P c_1 + \cos T\\, P c_2)$ (u1). The guiding
//! system relaxes to $c_3 = \varsigma \beta_0$ ($\varsigma = \operatorname{sign}\cos\psi$),
//! where the frame drifts slowly about the average field: $e_3 = \varsigma m + O(1/a)$,
//! the mismatch $x$ of (govguideo1), and
//!
//! $$\dot\tau = -\varsigma\\, \frac{\sigma_1\sigma_2\sin^2\psi}{2 a\cos\iota} \qquad \text{(tau eq)}.$$
//!
//! # The claims
//! | id | kind | what is measured |
//! |---|---|---|
//! | `high-a/g1` | identity | ⟨−P B⋆⟩_T by an exact quadrature vs (g1) |
//! | `high-a/u1` | identity | ∂_T u⁽¹⁾ + P B⋆ + g⁽¹⁾ (spectral derivative), ⟨u⁽¹⁾⟩, periodicity |
//! | `high-a/g2` | identity | ⟨right side of (highaexp2)⟩_T vs (g2), and vs g⁽²⁾(f) on (fasbetas) |
//! | `high-a/x-equilibrium` | identity | the printed x vs the equilibrium of the x equations of (govguideo1) |
//! | `high-a/tau1` | identity | h(f₁)·f₂ at the printed x vs the printed τ̇⁽¹⁾ |
//! | `high-a/guiding-system` | exponent | max distance between (guide) and (govhigha) on t ≤ a/(σ₁σ₂), ∝ 1/a |
//! | `high-a/alignment` | asymptotic | angle(e₃, ς m) after the transient, O(1/a) |
//! | `high-a/mismatch` | asymptotic | a f₃ × (ē₃ − f₃) vs the printed x, absolute O(1/a) |
//! | `high-a/drift-rate` | asymptotic | fitted slope of τ(t) vs (tau eq), relative O(1/a) |
//!
//! The identity claims are algebra and are checked at 256 bits (the last
//! rung) at fixed-seed random frames, angles ψ and swimmers (the given
//! swimmer and two random ones); `tests/high_a.rs` adds proptest cases. The
//! averages over T are of trigonometric polynomials of degree ≤ 2 in T, and
//! the uniform rule with [`QUAD_NODES`] nodes is exact for degree ≤ 7, so the
//! quadrature adds nothing but rounding.
//!
//! # The regime of the dynamic claims
//! 1/a ≤ [`REGIME_FACTOR`]·|cos ψ|/σ₁ (the expansion parameter is σ₁/a, and
//! the first-order mismatch x carries 1/cos ψ) and |cos ψ| ≥
//! [`HIGH_A_MIN_COS_PSI`]. The studies use a = a₀·2ᵏ with a₀ = 25σ₁ rounded
//! to one significant digit (5 for the paper's helix): the problem is
//! invariant under P → λP, a → λa, t → t/λ, so a/σ₁ is what matters, and
//! the studies cost the same on every swimmer of the same σ₁/σ₂.
//! Derivation and findings: `derivations/high-a.md`.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Raw};
use crate::dynamics::{Model, Params, lab_frame};
use crate::error::ClaimError;
use crate::fit::line;
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::events::EventFn;
use crate::integrate::{OdeSystem, Stepper, integrate_to};
use crate::linalg::{Mat3, Vec3};
use crate::period::rotation_distance;
use crate::real::Real;
use crate::sim::{Sim, SimReal};
use crate::swimmer::random::RandomSpec;
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::{
    DRIFT_WINDOW, GUIDE_HORIZON, GUIDE_SAMPLES_PER_TURN, HIGH_A_MIN_COS_PSI, HIGH_A_TRANSIENT_E_FOLDS, PERIOD_CLOSURE_ANGLE,
    REGIME_FACTOR,
};

/// All claims of section 4.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        Box::new(G1),
        Box::new(U1),
        Box::new(G2),
        Box::new(GuidingSystem),
        Box::new(Alignment),
        Box::new(XEquilibrium),
        Box::new(Mismatch),
        Box::new(Tau1),
        Box::new(DriftRate),
    ]
}

// ------------------------------------------------------------- the algebra

/// Nodes of the uniform quadrature rule over one period in T. The rule
/// (1/N)Σⱼ F(2πj/N) integrates e^{ikT} exactly unless k is a non-zero
/// multiple of N, so it is exact for trigonometric polynomials of degree
/// ≤ N − 1; the integrands of (g1) and (highaexp2) have degree 1 and 2
/// (products of two degree-1 factors), and the spectral derivative of u⁽¹⁾
/// ([`spectral_derivative`]) is exact for degree ≤ N/2 − 1 = 3. With N = 8
/// both hold with a margin; with N = 2 the degree-2 terms alias, which a
/// test shows.
pub const QUAD_NODES: usize = 8;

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

// ------------------------------------------------ fixed-seed random cases

/// SplitMix64: a deterministic generator for the registry's fixed cases.
#[derive(Clone, Debug)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in \[lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// A random rotation vector with |vᵢ| < 1.8.
    pub fn rotation_vector(&mut self) -> [f64; 3] {
        [self.uniform(-1.8, 1.8), self.uniform(-1.8, 1.8), self.uniform(-1.8, 1.8)]
    }
    /// A random swimmer inside the ranges of [`RandomSpec`].
    pub fn swimmer_spec(&mut self) -> RandomSpec {
        RandomSpec {
            frame: self.rotation_vector(),
            alpha2: self.uniform(0.05, 0.5),
            ratio: self.uniform(0.0, 3.0),
            theta: self.uniform(0.0, PI),
            v: [self.uniform(-0.21, 0.21), self.uniform(-0.21, 0.21)],
            delta: self.uniform(0.05, 2.0),
        }
    }
}

/// Seed of the registry's fixed cases.
const CASE_SEED: u64 = 0x4849_4748_2D41; // "HIGH-A"

/// One algebraic test case: a swimmer at the working precision, ψ, a random
/// right-handed frame c and a random τ for the frame f of (fasbetas).
#[derive(Clone, Debug)]
pub struct Case<R> {
    /// Swimmer data.
    pub d: Derived<R>,
    /// Parameters (a = 1; the algebra does not depend on a).
    pub params: Params<R>,
    /// A random frame.
    pub c: Frame<R>,
    /// A random τ.
    pub tau: R,
}

impl<R: Real> Case<R> {
    /// A case from f64 data (exact binary values carried to `prec`).
    pub fn new(d: Derived<R>, psi: f64, rotation_vector: [f64; 3], tau: f64) -> Result<Self, ClaimError> {
        let prec = d.sigma1.prec();
        let params = Params::from_f64(1.0, psi, prec)?;
        let c = frame_of(&Mat3::exp_so3(&Vec3::from_f64(rotation_vector, prec)));
        Ok(Case { d, params, c, tau: R::from_f64(tau, prec) })
    }
    /// The frame f of (fasbetas) at this case's τ and ς.
    pub fn f(&self) -> Frame<R> {
        f_frame(&self.d, &self.tau, &self.params.varsigma())
    }
}

/// The fixed cases: `n_given` on the given swimmer (the first at `psi`) and
/// `n_random` on each of two fixed random swimmers, ψ alternating between
/// (0, π/2) and (π/2, π) so that both signs ς occur.
pub fn cases<R: SimReal>(sim: &Sim<R>, psi: f64, n_given: usize, n_random: usize) -> Result<Vec<Case<R>>, ClaimError> {
    let mut rng = SplitMix(CASE_SEED);
    let mut out = Vec::new();
    let mut k = 0usize;
    let next_psi = |rng: &mut SplitMix, k: usize| {
        if k.is_multiple_of(2) { rng.uniform(0.05, FRAC_PI_2 - 0.05) } else { rng.uniform(FRAC_PI_2 + 0.05, PI - 0.05) }
    };
    for i in 0..n_given {
        let ps = if i == 0 { psi } else { next_psi(&mut rng, k) };
        k += 1;
        out.push(Case::new(sim.d.clone(), ps, rng.rotation_vector(), rng.uniform(0.0, TAU))?);
    }
    for _ in 0..2 {
        let sw = rng.swimmer_spec().build()?;
        let d = sw.derived_at::<R>(sim.prec())?;
        for _ in 0..n_random {
            let ps = next_psi(&mut rng, k);
            k += 1;
            out.push(Case::new(d.clone(), ps, rng.rotation_vector(), rng.uniform(0.0, TAU))?);
        }
    }
    Ok(out)
}

macro_rules! identity_boilerplate {
    ($info:expr) => {
        fn info(&self) -> &ClaimInfo {
            &$info
        }
        identity_claim_boilerplate!();
    };
}

// ---------------------------------------------------------------------- g1

/// `high-a/g1` (g1): g⁽¹⁾ = −cos ψ P c₃, the T-average of −P B⋆ (the
/// average of ∂_T u⁽¹⁾ vanishes for a periodic u⁽¹⁾). Measured: −⟨P B⋆⟩_T by
/// the uniform rule with [`QUAD_NODES`] nodes (exact: B⋆ has degree 1 in T),
/// at 8 fixed random frames and ψ (4 on the given swimmer, the first at the
/// point's ψ, and 2 on each of two random swimmers), 256 bits.
pub struct G1;

static G1_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/g1",
    label: "g1",
    section: "4.1",
    statement: "g⁽¹⁾ = −⟨P B⋆⟩_T = −cos ψ P c₃",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for G1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let (mut pred, mut meas) = (Vec::new(), Vec::new());
        for cs in cases(sim, pt.psi, 4, 2)? {
            pred.extend(g1_printed(&cs.d.p, &cs.params, &cs.c).0);
            meas.extend(g1_quadrature(&cs.d.p, &cs.params, &cs.c, QUAD_NODES).0);
        }
        Ok(Raw::vector(pred, meas).with_note(format!(
            "8 frames × 3 components; quadrature with {QUAD_NODES} uniform nodes (exact for degree ≤ {})",
            QUAD_NODES - 1
        )))
    }
}

impl Claim for G1 {
    identity_boilerplate!(G1_INFO);
}

// ---------------------------------------------------------------------- u1

/// `high-a/u1` (u1, highaexp): u⁽¹⁾ = sin ψ (−sin T Pc₁ + cos T Pc₂) is
/// 2π-periodic, has zero mean and solves ∂_T u⁽¹⁾ = −P B⋆ − g⁽¹⁾. Measured,
/// per case: the largest residual of (highaexp) over the [`QUAD_NODES`]
/// nodes with ∂_T u⁽¹⁾ the spectral derivative of the samples (exact for
/// degree ≤ 3), |⟨u⁽¹⁾⟩_T| (uniform rule, exact), and
/// |u⁽¹⁾(T₀ + 2π) − u⁽¹⁾(T₀)| at a random T₀; all predicted 0.
pub struct U1;

static U1_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/u1",
    label: "u1, highaexp",
    section: "4.1",
    statement: "u⁽¹⁾ = sin ψ (−sin T Pc₁ + cos T Pc₂) is periodic with zero mean and solves ∂_T u⁽¹⁾ = −P B⋆ − g⁽¹⁾",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// The residuals of `high-a/u1` at one case: (highaexp), mean, periodicity.
pub fn u1_residuals<R: Real>(cs: &Case<R>, n: usize) -> [R; 3] {
    let (pm, p, c) = (&cs.d.p, &cs.params, &cs.c);
    let t = nodes::<R>(n, p.prec());
    let u: Vec<Vec3<R>> = t.iter().map(|tj| u1_printed(pm, p, c, tj)).collect();
    let du = spectral_derivative(&u);
    let g1 = g1_printed(pm, p, c);
    let mut worst = p.a.zero_like();
    for (tj, duj) in t.iter().zip(&du) {
        let rhs = pm.mul_vec(&b_star(p, c, tj)).neg().sub(&g1);
        worst = worst.max_of(duj.sub(&rhs).max_abs());
    }
    let t0 = cs.tau.clone();
    let two_pi = R::pi(p.prec()) * &p.a.like(2.0);
    let per = u1_printed(pm, p, c, &(t0.clone() + &two_pi)).sub(&u1_printed(pm, p, c, &t0)).max_abs();
    [worst, mean(&u).max_abs(), per]
}

impl Measure for U1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let mut meas = Vec::new();
        for cs in cases(sim, pt.psi, 4, 2)? {
            meas.extend(u1_residuals(&cs, QUAD_NODES));
        }
        let zero = sim.num(0.0);
        Ok(Raw::vector(vec![zero; meas.len()], meas)
            .with_note("per frame: max residual of (highaexp) at the nodes, |⟨u⁽¹⁾⟩|, |u⁽¹⁾(T₀+2π) − u⁽¹⁾(T₀)|"))
    }
}

impl Claim for U1 {
    identity_boilerplate!(U1_INFO);
}

// ---------------------------------------------------------------------- g2

/// `high-a/g2` (g2, highaexp2, and the value after expandguide): g⁽²⁾ =
/// ½ sin²ψ (P(c₁ × Pc₂) + P(Pc₁ × c₂) − Pc₁ × Pc₂) is the T-average of the
/// right side of (highaexp2) with the printed u⁽¹⁾, g⁽¹⁾
/// ([`highaexp2_integrand`]); on (fasbetas) it equals
/// ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂ η₀), independent of τ. Measured:
/// the quadrature at 8 random frames (against the closed form) and at the
/// frames f(τ) of the same 8 cases (against the printed value on the family).
pub struct G2;

static G2_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/g2",
    label: "g2, highaexp2",
    section: "4.1, 4.2",
    statement: "g⁽²⁾ = ⟨right side of (highaexp2)⟩_T = ½ sin²ψ (P(c₁ × Pc₂) + P(Pc₁ × c₂) − Pc₁ × Pc₂); on (fasbetas) g⁽²⁾ = ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂ η₀)",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for G2 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let (mut pred, mut meas) = (Vec::new(), Vec::new());
        let cs = cases(sim, pt.psi, 4, 2)?;
        for c in &cs {
            pred.extend(g2_printed(&c.d.p, &c.params, &c.c).0);
            meas.extend(g2_quadrature(&c.d.p, &c.params, &c.c, QUAD_NODES).0);
        }
        for c in &cs {
            pred.extend(g2_fasbetas_printed(&c.d, &c.params).0);
            meas.extend(g2_quadrature(&c.d.p, &c.params, &c.f(), QUAD_NODES).0);
        }
        Ok(Raw::vector(pred, meas).with_note(format!(
            "first 24: 8 random frames (closed form vs quadrature); last 24: the frames f(τ) of (fasbetas) (printed value vs quadrature); {QUAD_NODES} nodes"
        )))
    }
}

impl Claim for G2 {
    identity_boilerplate!(G2_INFO);
}

// ------------------------------------------------------------ x equilibrium

/// `high-a/x-equilibrium` (govguideo1): the printed
/// x = (I − f₃f₃ᵀ)Pᵀ(f₃ × g⁽²⁾)/(σ₁σ₂ cos ψ cos ι) is the equilibrium of the
/// x equations of (govguideo1). Measured per case (f(τ) at a random τ, g⁽²⁾
/// as printed): x solved directly from ẋ₁ = ẋ₂ = 0 ([`x_solved`]), the
/// lead's form f₃ × P⁺(g⁽²⁾ − μf₃)/cos ψ ([`x_pseudo_inverse`]) — both
/// against the printed vector —, ẋ₁, ẋ₂ at the printed x (predicted 0), and
/// the printed components \[x₁, x₂\] against the printed vector's x·f₁, x·f₂.
pub struct XEquilibrium;

static XEQ_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/x-equilibrium",
    label: "govguideo1",
    section: "4.2",
    statement: "x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾) / (σ₁σ₂ cos ψ cos ι) is the equilibrium of ẋ₁ = h(f₂)·f₃, ẋ₂ = h(f₃)·f₁, with the printed components [x₁, x₂]",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for XEquilibrium {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let (mut pred, mut meas) = (Vec::new(), Vec::new());
        for c in cases(sim, pt.psi, 2, 1)? {
            let f = c.f();
            let g2 = g2_printed(&c.d.p, &c.params, &f);
            let x = x_printed(&c.d, &c.params, &f, &g2);
            pred.extend(x.0.clone());
            meas.extend(x_solved(&c.d, &c.params, &f, &g2).0);
            pred.extend(x.0.clone());
            meas.extend(x_pseudo_inverse(&c.d, &c.params, &f, &g2).0);
            let v = v_of(&c.d, &c.params, &f, &g2, &x);
            let zero = x.0[0].zero_like();
            pred.extend([zero.clone(), zero]);
            meas.extend([v.cross(&f[1]).dot(&f[2]), v.cross(&f[2]).dot(&f[0])]);
            pred.extend([x.dot(&f[0]), x.dot(&f[1])]);
            meas.extend(x_components_printed(&c.d, &c.params, &f, &g2));
        }
        Ok(Raw::vector(pred, meas).with_note(
            "per case: x solved (3), x by P⁺ (3) vs printed x; ẋ₁, ẋ₂ at printed x vs 0; printed [x₁, x₂] vs printed x·f₁, x·f₂",
        ))
    }
}

impl Claim for XEquilibrium {
    identity_boilerplate!(XEQ_INFO);
}

// -------------------------------------------------------------------- τ̇⁽¹⁾

/// `high-a/tau1` (govguideo1, tau eq): substituting the printed x in
/// ς τ̇⁽¹⁾ = h(f₁)·f₂ gives τ̇⁽¹⁾ = −ς σ₁σ₂ sin²ψ/(2 cos ι). Measured per case:
/// ς (v × f₁)·f₂ with v = −cos ψ P(x × f₃) + g⁽²⁾ at the printed x and g⁽²⁾.
pub struct Tau1;

static TAU1_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/tau1",
    label: "govguideo1, tau eq",
    section: "4.2",
    statement: "with the printed x, ς τ̇⁽¹⁾ = h(f₁)·f₂ gives τ̇⁽¹⁾ = −ς σ₁σ₂ sin²ψ / (2 cos ι), independent of τ",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for Tau1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let (mut pred, mut meas) = (Vec::new(), Vec::new());
        for c in cases(sim, pt.psi, 4, 2)? {
            let f = c.f();
            let g2 = g2_printed(&c.d.p, &c.params, &f);
            let x = x_printed(&c.d, &c.params, &f, &g2);
            let v = v_of(&c.d, &c.params, &f, &g2, &x);
            pred.push(tau1_printed(&c.d, &c.params));
            meas.push(c.params.varsigma() * &v.cross(&f[0]).dot(&f[1]));
        }
        Ok(Raw::vector(pred, meas).with_note("8 cases (random τ, both signs of cos ψ)"))
    }
}

impl Claim for Tau1 {
    identity_boilerplate!(TAU1_INFO);
}

// ------------------------------------------------------- the dynamic claims

/// The large-a regime of the dynamic claims: |cos ψ| ≥ [`HIGH_A_MIN_COS_PSI`]
/// and 1/a ≤ [`REGIME_FACTOR`]·|cos ψ|/σ₁.
pub fn high_a_regime(sw: &Swimmer, pt: &Point) -> Result<(), String> {
    let c = pt.psi.cos().abs();
    if c.is_nan() || c < HIGH_A_MIN_COS_PSI {
        return Err(format!(
            "|cos ψ| = {c:.3} < {HIGH_A_MIN_COS_PSI}: near ψ = π/2 the relaxation rate |cos ψ|·λ_min(A) and the first-order dynamics vanish"
        ));
    }
    let lim = sw.d.sigma1 / (REGIME_FACTOR * c);
    if pt.a >= lim {
        Ok(())
    } else {
        Err(format!("a = {} is not ≫ σ₁/|cos ψ|; the large-a regime is taken as a ≥ σ₁/({REGIME_FACTOR}·|cos ψ|) = {lim:.4}", pt.a))
    }
}

/// a₀ = 25σ₁ rounded to one significant digit: the first a of the studies
/// (5 for the paper's helix, whose σ₁ = 0.199).
pub fn study_a0(sw: &Swimmer) -> f64 {
    let x = 25.0 * sw.d.sigma1;
    let e = 10f64.powf(x.log10().floor());
    (x / e).round() * e
}

/// The points of a large-a study at ψ (and π − ψ in the full study, the
/// other sign of cos ψ): the quick study a₀/2 … 4a₀, the full one a₀ … 8a₀,
/// four values each (the cost of a point of the drift rate grows like
/// a^1.7).
pub fn study_grid(sw: &Swimmer, quick: bool, psi: f64) -> Vec<Point> {
    study_grid_n(sw, quick, psi, 4)
}

/// As [`study_grid`] with `n` values of a per ψ, for the claims whose cost
/// grows only like a (one field period after an a-independent transient):
/// their O(1/a) error must fall below a wrong constant of 1 %, which takes
/// a up to 16a₀ (quick) and 64a₀ (full).
pub fn study_grid_n(sw: &Swimmer, quick: bool, psi: f64, n: usize) -> Vec<Point> {
    let a0 = study_a0(sw);
    let (first, psis) = if quick { (0.5 * a0, vec![psi]) } else { (a0, vec![psi, PI - psi]) };
    psis.into_iter().flat_map(|psi| (0..n).map(move |k| Point::new(first * 2f64.powi(k as i32), psi))).collect()
}

/// a₀·2ᵏ, k = 0 … n−1.
pub fn study_as(sw: &Swimmer, n: usize) -> Vec<f64> {
    let a0 = study_a0(sw);
    (0..n).map(|k| a0 * 2f64.powi(k as i32)).collect()
}

/// The slowest relaxation rate of (guide0) at the stable family c₃ = ςβ₀:
/// the linearisation of ċ₃ = −cos ψ (P c₃) × c₃ there is |cos ψ| \[β₀×\]P on
/// the plane ⊥ β₀, whose eigenvalues are −|cos ψ| times those of the
/// compression A of M₂₂ (the stability matrix |cos ψ| P\[β₀×\] of section
/// 4.2 has the same), so the rate is |cos ψ| λ_min(A).
pub fn guide_relaxation_rate<R: Real>(d: &Derived<R>, psi: f64) -> f64 {
    psi.cos().abs() * d.relaxation_rate().to_f64()
}

/// Time after which the transient from e₃(0) has decayed by
/// e^−[`HIGH_A_TRANSIENT_E_FOLDS`]: (folds + ln(π/θ))/r, with θ the angle
/// from e₃(0) to the repelling family c₃ = −ςβ₀ (escaping from near it takes
/// ln(π/θ)/r longer) and r the rate of [`guide_relaxation_rate`].
pub fn transient_time<R: Real>(d: &Derived<R>, psi: f64, e3_0: &Vec3<f64>) -> f64 {
    let vs = if psi.cos() < 0.0 { -1.0 } else { 1.0 };
    let b0 = Vec3(d.beta[0].to_f64());
    let rep = b0.scale(&(-vs));
    let theta = e3_0.cross(&rep).norm().atan2(e3_0.dot(&rep)).max(1e-300);
    (HIGH_A_TRANSIENT_E_FOLDS + (PI / theta).ln().max(0.0)) / guide_relaxation_rate(d, psi)
}

/// Q(0) = E(0) = \[f₁ f₂ f₃\] at τ = 0: a start on the stable family of
/// (fasbetas), which leaves only an O(1/a) transient.
pub fn q_on_family<R: Real>(d: &Derived<R>, p: &Params<R>) -> Mat3<R> {
    let f = f_frame(d, &p.a.zero_like(), &p.varsigma());
    Mat3::from_cols(&f[0], &f[1], &f[2])
}

/// Q at t₀ + k·(2π/a)/n, k = 0 … n−1 (one field period), from Q(0) = q0.
fn one_field_period<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q0: &Mat3<R>, t0: f64, n: usize) -> Result<Vec<(R, Mat3<R>)>, ClaimError> {
    let a = model.params.a.clone();
    let two_pi = R::pi(sim.prec()) * &a.like(2.0);
    let times: Vec<R> =
        (0..n).map(|k| sim.num(t0) + &(two_pi.clone() * &a.like(k as f64) / &(a.clone() * &a.like(n as f64)))).collect();
    let qs = sim.sample(model, q0, &sim.num(0.0), &times)?;
    Ok(times.into_iter().zip(qs).collect())
}

/// Samples per field period for the period averages and maxima: the motion
/// is smooth and periodic on the field's period up to an O(1/a³) slip, so the
/// uniform rule converges geometrically; 32 nodes put its error far below
/// the O(1/a²) terms the averages are compared with.
const PERIOD_SAMPLES: usize = 32;

/// The angle between two vectors, atan2(|u × v|, u·v).
fn angle<R: Real>(u: &Vec3<R>, v: &Vec3<R>) -> R {
    u.cross(v).norm().atan2(&u.dot(v))
}

macro_rules! dynamic_boilerplate {
    ($info:expr) => {
        fn info(&self) -> &ClaimInfo {
            &$info
        }
        fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), String> {
            high_a_regime(sw, pt)
        }
        fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
            1.0 / pt.a
        }
    };
}

// ---------------------------------------------------------- guiding system

/// The guiding system (guide) in the time t: dcᵢ/dt = (g⁽¹⁾ + g⁽²⁾/a) × cᵢ
/// with the printed g⁽¹⁾, g⁽²⁾; state (c₁, c₂, c₃), 9 components. Without
/// `second_order` it is (guide0).
#[derive(Clone, Debug)]
pub struct Guide<R> {
    /// P.
    pub p: Mat3<R>,
    /// (a, ψ).
    pub params: Params<R>,
    /// Keep the ε g⁽²⁾ term.
    pub second_order: bool,
}

impl<R: Real> Guide<R> {
    /// The angular velocity g⁽¹⁾ + ε g⁽²⁾ at c.
    pub fn omega(&self, c: &Frame<R>) -> Vec3<R> {
        let g1 = g1_printed(&self.p, &self.params, c);
        if self.second_order {
            let eps = self.params.a.like(1.0) / &self.params.a;
            g1.axpy(&eps, &g2_printed(&self.p, &self.params, c))
        } else {
            g1
        }
    }
}

fn frame_from_slice<R: Real>(y: &[R]) -> Frame<R> {
    let v = |k: usize| Vec3([y[3 * k].clone(), y[3 * k + 1].clone(), y[3 * k + 2].clone()]);
    [v(0), v(1), v(2)]
}

impl<R: Real> OdeSystem<R> for Guide<R> {
    fn dim(&self) -> usize {
        9
    }
    fn rhs(&self, _t: &R, y: &[R], dy: &mut [R]) {
        let c = frame_from_slice(y);
        let w = self.omega(&c);
        for (k, ck) in c.iter().enumerate() {
            let [x, yy, z] = w.cross(ck).0;
            dy[3 * k] = x;
            dy[3 * k + 1] = yy;
            dy[3 * k + 2] = z;
        }
    }
}

/// The guiding system sampled at `times` (increasing, ≥ 0) from c(0) = c0,
/// by DOP853 at `tol` with dense output.
pub fn guide_samples(g: &Guide<f64>, c0: &Frame<f64>, times: &[f64], tol: f64) -> Result<Vec<Frame<f64>>, ClaimError> {
    let y0: Vec<f64> = c0.iter().flat_map(|v| v.0).collect();
    let mut st = Dop853::new(g, 0.0, &y0, Dop853Options::with_tol(tol))?;
    let mut out = Vec::with_capacity(times.len());
    let mut next = 0usize;
    while next < times.len() && times[next] <= 0.0 {
        out.push(c0.clone());
        next += 1;
    }
    let Some(&t_end) = times.last() else { return Ok(out) };
    let mut y = vec![0.0; 9];
    integrate_to(&mut st, &t_end, &Default::default(), |s| {
        while next < times.len() && times[next] <= *s.t() {
            s.dense(&times[next], &mut y);
            out.push(frame_from_slice(&y));
            next += 1;
        }
        std::ops::ControlFlow::Continue(())
    })?;
    Ok(out)
}

/// Tolerances of the two guiding-system runs of `high-a/guiding-system`:
/// the distance is taken with the first, and the change between the two is
/// that run's own error (the guiding system is slow: both are cheap).
const GUIDE_TOLS: [f64; 2] = [1e-13, 1e-11];

/// `high-a/guiding-system` (guide, guideT): solutions of the guiding system
/// stay O(1/a) close to the full system on t = O(a). The full system (sysQ)
/// starts at E(0) = Q(0) = I; the guiding system at the matched
/// c(0) = exp(−ε\[u⁽¹⁾(E(0), 0)×\]) E(0), the inverse of (nearidentity) to
/// first order. Measured: D(a) = max over t ∈ \[0, [`GUIDE_HORIZON`]·a/(σ₁σ₂)\]
/// (the time over which the drift of (tau eq) turns the frame by O(1), so that
/// an error in g⁽²⁾ would show as an O(1) distance) of maxᵢ ‖eᵢ − cᵢ‖,
/// sampled [`GUIDE_SAMPLES_PER_TURN`] times per field turn. The claim is
/// D ∝ (1/a)¹: the fitted exponent of D against 1/a. The prediction shown is
/// the leading term ε maxₜ maxᵢ ‖u⁽¹⁾(c(t), at) × cᵢ‖ over the same samples.
pub struct GuidingSystem;

static GUIDE_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/guiding-system",
    label: "guide, guideT",
    section: "4.1",
    statement: "solutions of the guiding system stay O(1/a) close to the full system for t = O(a): max distance ∝ 1/a on t ≤ a/(σ₁σ₂)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent: 1.0 },
    corrects: None,
};

impl Measure for GuidingSystem {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let (s1, s2) = (d.sigma1.to_f64(), d.sigma2.to_f64());
        let t_end = GUIDE_HORIZON * pt.a / (s1 * s2);
        let dt = TAU / pt.a / GUIDE_SAMPLES_PER_TURN as f64;
        let n = (t_end / dt).ceil() as usize + 1;
        let times: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let p64 = Mat3(d.p.to_f64());
        let par64 = Params::new(pt.a, pt.psi)?;
        let e0 = frame_of(&Mat3::<f64>::identity(53));
        let u0 = u1_printed(&p64, &par64, &e0, &0.0);
        let back = Mat3::exp_so3(&u0.scale(&(-1.0 / pt.a)));
        let c0: Frame<f64> = [back.mul_vec(&e0[0]), back.mul_vec(&e0[1]), back.mul_vec(&e0[2])];
        let guide = Guide { p: p64.clone(), params: par64.clone(), second_order: true };
        let cs = guide_samples(&guide, &c0, &times, GUIDE_TOLS[0])?;
        let cs_coarse = guide_samples(&guide, &c0, &times, GUIDE_TOLS[1])?;
        let rt: Vec<R> = times.iter().map(|&t| sim.num(t)).collect();
        let qs = sim.sample(&model, &Mat3::identity(sim.prec()), &sim.num(0.0), &rt)?;
        let (mut dist, mut dist_coarse, mut lead) = (0.0f64, 0.0f64, 0.0f64);
        let mut dist_r = sim.num(0.0);
        let mut t_worst = 0.0;
        for (((t, q), c), cc) in rt.iter().zip(&qs).zip(&cs).zip(&cs_coarse) {
            let e = lab_frame(q, &model.params.a, t);
            let tf = t.to_f64();
            let u = u1_printed(&p64, &par64, c, &(pt.a * tf));
            for i in 0..3 {
                let ci = Vec3::<R>::from_f64(c[i].0, sim.prec());
                let di = e.col(i).sub(&ci).norm();
                let df = di.to_f64();
                if df > dist {
                    dist = df;
                    dist_r = di;
                    t_worst = tf;
                }
                let ec = Vec3(e.col(i).to_f64());
                dist_coarse = dist_coarse.max(ec.sub(&cc[i]).norm());
                lead = lead.max(u.cross(&c[i]).norm() / pt.a);
            }
        }
        Ok(Raw::scalar(sim.num(lead), dist_r).with_own_error((dist - dist_coarse).abs()).with_note(format!(
            "t ≤ {t_end:.1} ({n} samples), largest distance at t = {t_worst:.2}; a·D = {:.4}",
            dist * pt.a
        )))
    }
}

impl Claim for GuidingSystem {
    dynamic_boilerplate!(GUIDE_INFO);
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        study_grid(sw, quick, GUIDE_PSI)
    }
    fn last_rung(&self) -> usize {
        1
    }
}

/// ψ of the guiding-system study: sin²ψ = 0.71 makes the drift (∝ sin²ψ)
/// turn the frame by ~0.8 rad over the horizon on the paper's helix.
const GUIDE_PSI: f64 = 1.0;

// ---------------------------------------------------------------- alignment

/// `high-a/alignment` (sec-higha): e₃ = ς m + O(1/a). From Q(0) = I, after
/// the transient of [`transient_time`], the largest angle between e₃ and ς m
/// over one field period ([`PERIOD_SAMPLES`] samples) is measured; predicted
/// 0, absolute error O(1/a). The study's ψ = π − 0.5 has ς = −1 and starts
/// 0.17 rad from the repelling family (e₃(0) = d₃ is near +m on the paper's
/// helix), so the transient includes the escape.
pub struct Alignment;

static ALIGN_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/alignment",
    label: "sec-higha",
    section: "4.2",
    statement: "after the transient e₃ = ς m + O(1/a), ς = sign cos ψ: ∠(e₃, ς m)·a → constant",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::InvA, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

/// ψ of the alignment study (ς = −1).
const ALIGN_PSI: f64 = PI - 0.5;

impl Measure for Alignment {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let q0 = Mat3::identity(sim.prec());
        let t_tr = transient_time(d, pt.psi, &Vec3([0.0, 0.0, 1.0]));
        let target = d.beta[0].scale(&model.params.varsigma());
        let mut worst = sim.num(0.0);
        for (_, q) in one_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES)? {
            worst = worst.max_of(angle(&q.col(2), &target));
        }
        let w = worst.to_f64();
        Ok(Raw::scalar(sim.num(0.0), worst).with_note(format!("after t = {t_tr:.1}; a·angle = {:.5}", w * pt.a)))
    }
}

impl Claim for Alignment {
    dynamic_boilerplate!(ALIGN_INFO);
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        study_grid_n(sw, quick, ALIGN_PSI, if quick { 6 } else { 7 })
    }
    /// Up to Taylor in f64: DOP853 at 10⁻¹² does not resolve the O(1/a)
    /// error against its own 10⁻⁹ run beyond a ≈ 8a₀ (the transient spans
    /// 10⁴–10⁵ field turns there); the Taylor rung does, at a cost ∝ a.
    fn last_rung(&self) -> usize {
        2
    }
}

// ----------------------------------------------------------------- mismatch

/// `high-a/mismatch` (govguideo1): the equilibrium
/// x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾)/(σ₁σ₂ cos ψ cos ι) is the mismatch of
/// (expandc), cᵢ = fᵢ + ε x × fᵢ. Averaged over one field period, e₃ = c₃ +
/// O(ε²) (u⁽¹⁾ has zero mean), so x_meas = a f₃ × (ē₃ − f₃) = x + O(1/a).
/// From the family frame at τ = 0, after the transient; ē₃ by the uniform
/// rule with [`PERIOD_SAMPLES`] nodes; f at the τ of ē₁. Absolute error
/// O(1/a), as (expandc) states it (cᵢ = fᵢ + ε x × fᵢ + O(ε²)). A relative
/// norm was tried first and is wrong for this claim: on a nearly
/// axisymmetric body x nearly vanishes (|x| = 1.7·10⁻⁵ on the
/// near-degenerate ellipsoid), the O(1/a) term then dominates the measured
/// |x_meas| that a relative error divides by, and the relative error
/// flattens (0.83, 0.65, 0.44, 0.24 at a = 0.5…4) although the absolute error
/// falls as 1/a (3.5·10⁻⁵ … 4.2·10⁻⁶) — see `derivations/high-a.md`.
pub struct Mismatch;

static MISMATCH_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/mismatch",
    label: "govguideo1",
    section: "4.2",
    statement: "the mismatch of cᵢ = fᵢ + ε x × fᵢ is x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾) / (σ₁σ₂ cos ψ cos ι): a f₃ × (ē₃ − f₃) = x + O(1/a)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::InvA, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

/// ψ of the mismatch study: |x| ∝ sin²ψ/|cos ψ| is 9·10⁻³ at ψ = 0.5 and
/// 4·10⁻² at ψ = 1 on the paper's helix, against an O(1/a) correction of
/// the same structure; ψ = 1 keeps the relaxation rate at 0.54 λ_min(A).
const MISMATCH_PSI: f64 = 1.0;

impl Measure for Mismatch {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let p = &model.params;
        let q0 = q_on_family(d, p);
        let t_tr = transient_time(d, pt.psi, &Vec3(q0.col(2).to_f64()));
        let s = one_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES)?;
        let es: Vec<Mat3<R>> = s.iter().map(|(t, q)| lab_frame(q, &p.a, t)).collect();
        let e1 = mean(&es.iter().map(|e| e.col(0)).collect::<Vec<_>>());
        let e3 = mean(&es.iter().map(|e| e.col(2)).collect::<Vec<_>>());
        let tau = e1.dot(&d.beta[2]).atan2(&e1.dot(&d.beta[1]));
        let f = f_frame(d, &tau, &p.varsigma());
        let x_meas = f[2].cross(&e3.sub(&f[2])).scale(&p.a);
        let g2 = g2_printed(&d.p, p, &f);
        let x = x_printed(d, p, &f, &g2);
        Ok(Raw::vector(x.0.to_vec(), x_meas.0.to_vec()).with_note(format!("after t = {t_tr:.1}, τ = {:.4}", tau.to_f64())))
    }
}

impl Claim for Mismatch {
    dynamic_boilerplate!(MISMATCH_INFO);
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        study_grid_n(sw, quick, MISMATCH_PSI, if quick { 6 } else { 7 })
    }
    /// Up to Taylor in f64: DOP853 at 10⁻¹² does not resolve the O(1/a)
    /// error against its own 10⁻⁹ run beyond a ≈ 8a₀ (the transient spans
    /// 10⁴–10⁵ field turns there); the Taylor rung does, at a cost ∝ a.
    fn last_rung(&self) -> usize {
        2
    }
}

// --------------------------------------------------------------- drift rate

/// The section g(Q) = ⟨Q − Q_ref, Q̇_ref⟩_F of the motion relative to the
/// field (the state of (sysQ)), on the columns form.
struct QSection<R: Real> {
    form: crate::dynamics::QColumns<R>,
    q_ref: Mat3<R>,
    normal: Mat3<R>,
}

fn frob<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> R {
    let mut s = a.0[0][0].zero_like();
    for i in 0..3 {
        for j in 0..3 {
            s.add_mul(&a.0[i][j], &b.0[i][j]);
        }
    }
    s
}

impl<R: Real> EventFn<R> for QSection<R> {
    fn value(&self, t: &R, y: &[R]) -> R {
        use crate::dynamics::Form;
        frob(&self.form.rotation(t, y).sub(&self.q_ref), &self.normal)
    }
    fn derivative(&self, t: &R, y: &[R], _dy: &[R]) -> R {
        use crate::dynamics::Form;
        frob(&self.form.0.q_dot(&self.form.rotation(t, y)), &self.normal)
    }
}

/// Sub-intervals per step in which the section function is sampled: a
/// high-order Taylor step at 128–256 bits can span more than half a field
/// turn, and a rising and a falling zero inside one step would cancel in the
/// signs at its ends; 8 samples per step leave at most 1/8 of a step between
/// samples, far less than the half turn between the zeros.
const SECTION_SUBSTEPS: usize = 8;

/// The rising zeros of the section function inside the last accepted step,
/// located on the dense output by the Illinois (modified regula falsi)
/// method to a few units of the working precision in time.
fn rising_crossings<R: Real>(st: &dyn Stepper<R>, ev: &QSection<R>) -> Vec<(R, Vec<R>)> {
    let (t0, t1) = (st.t_prev().clone(), st.t().clone());
    let n = st.y().len();
    let zero = t0.zero_like();
    let mut y = vec![zero.clone(); n];
    let g_at = |t: &R, y: &mut Vec<R>| {
        st.dense(t, y);
        ev.value(t, y)
    };
    let width = t1.clone() - &t0;
    let tol_t = t1.abs().max_of(width.abs()) * &R::epsilon(zero.prec()) * &zero.like(4.0);
    let mut out = Vec::new();
    let mut ta = t0.clone();
    let mut ga = g_at(&ta, &mut y);
    for k in 1..=SECTION_SUBSTEPS {
        let tb = if k == SECTION_SUBSTEPS {
            t1.clone()
        } else {
            t0.clone() + &(width.clone() * &zero.like(k as f64) / &zero.like(SECTION_SUBSTEPS as f64))
        };
        let gb = g_at(&tb, &mut y);
        if ga < zero && gb >= zero {
            let (mut lo, mut hi, mut glo, mut ghi) = (ta.clone(), tb.clone(), ga.clone(), gb.clone());
            let mut side = 0i8;
            for _ in 0..200 {
                if (hi.clone() - &lo).abs() <= tol_t || ghi == zero {
                    break;
                }
                let mut t = (lo.clone() * &ghi - hi.clone() * &glo) / &(ghi.clone() - &glo);
                if !(t > lo && t < hi) {
                    t = (lo.clone() + &hi) / &zero.like(2.0);
                }
                let g = g_at(&t, &mut y);
                if g < zero {
                    lo = t.clone();
                    glo = g;
                    if side == -1 {
                        ghi /= &zero.like(2.0);
                    }
                    side = -1;
                } else {
                    hi = t.clone();
                    ghi = g;
                    if side == 1 {
                        glo /= &zero.like(2.0);
                    }
                    side = 1;
                }
            }
            st.dense(&hi, &mut y);
            out.push((hi, y.clone()));
        }
        ta = tb;
        ga = gb;
    }
    out
}

/// τ as the rotation of the body about the lab axis e₃ seen from the lab:
/// τ = −ς atan2(e₂·β₁, e₁·β₁), the azimuth of the body vector β₁ in the lab
/// (e₁, e₂) plane up to the sign ς. On (fasbetas) e₁·β₁ = cos τ and
/// e₂·β₁ = −ς sin τ, so this is the paper's τ up to O(1/a); unlike
/// atan2(e₁·β₂, e₁·β₁) it advances by exactly α when the body turns by α
/// about e₃ (E ↦ E R₃(−α)), whatever the tilt of e₃.
pub fn tau_lab<R: Real>(d: &Derived<R>, e: &Mat3<R>, varsigma: &R) -> R {
    let (x, y) = (e.col(0).dot(&d.beta[1]), e.col(1).dot(&d.beta[1]));
    -(varsigma.clone() * &y.atan2(&x))
}

/// What a drift-rate measurement found.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftFit {
    /// Fitted slope dτ/dt.
    pub slope: f64,
    /// Its standard error.
    pub slope_stderr: f64,
    /// RMS residual of the line (rad).
    pub residual: f64,
    /// Samples (section crossings) fitted.
    pub samples: usize,
    /// Start of the fit window (end of the transient).
    pub t_start: f64,
    /// Length of the window.
    pub window: f64,
}

/// How the fast oscillation is removed from the τ samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// At the crossings of a Poincaré section of (sysQ): once per period of
    /// the motion relative to the field, at the same point of that period.
    Section,
    /// Stroboscopically at t₀ + k·2π/a (the field's period).
    Stroboscopic,
    /// Averages of e₁, e₂ over each field period ([`PERIOD_SAMPLES`] nodes).
    PeriodAverage,
}

/// Fits τ(t) by a line over `window` after the transient, from the family
/// frame at τ = 0 (see [`DriftRate`] for why the section sampling is used).
pub fn drift_fit<R: SimReal>(sim: &Sim<R>, model: &Model<R>, window: f64, sampling: Sampling) -> Result<DriftFit, ClaimError> {
    let d = &sim.d;
    let p = &model.params;
    let vs = p.varsigma();
    let psi = p.psi.to_f64();
    let q0 = q_on_family(d, p);
    let t_tr = transient_time(d, psi, &Vec3(q0.col(2).to_f64()));
    let a = p.a.to_f64();
    let (mut ts, mut taus) = (Vec::new(), Vec::new());
    match sampling {
        Sampling::Section => {
            let q_ref = sim.run(model, &q0, &sim.num(0.0), &sim.num(t_tr), |_, _| {})?;
            let form = crate::dynamics::QColumns(model.clone());
            let normal = model.q_dot(&q_ref);
            let sec = QSection { form, q_ref: q_ref.clone(), normal };
            let closure = sim.num(PERIOD_CLOSURE_ANGLE);
            let t0 = sim.num(t_tr);
            let t1 = sim.num(t_tr + window);
            sim.run(model, &q_ref, &t0, &t1, |st, form| {
                use crate::dynamics::Form;
                for (t, y) in rising_crossings(st, &sec) {
                    let q = form.rotation(&t, &y);
                    if rotation_distance(&q, &q_ref) < closure {
                        let e = lab_frame(&q, &p.a, &t);
                        ts.push(t.to_f64() - t_tr);
                        taus.push(tau_lab(d, &e, &vs).to_f64());
                    }
                }
            })?;
        }
        Sampling::Stroboscopic | Sampling::PeriodAverage => {
            let per = TAU / a;
            let k_max = (window / per).floor() as usize;
            let n = if sampling == Sampling::Stroboscopic { 1 } else { PERIOD_SAMPLES };
            let times: Vec<R> = (0..k_max * n)
                .map(|j| sim.num(t_tr) + &(R::pi(sim.prec()) * &p.a.like(2.0) * &p.a.like(j as f64 / n as f64) / &p.a))
                .collect();
            let qs = sim.sample(model, &q0, &sim.num(0.0), &times)?;
            for k in 0..k_max {
                let es: Vec<Mat3<R>> = (0..n).map(|j| lab_frame(&qs[k * n + j], &p.a, &times[k * n + j])).collect();
                let e1 = mean(&es.iter().map(|e| e.col(0)).collect::<Vec<_>>());
                let e2 = mean(&es.iter().map(|e| e.col(1)).collect::<Vec<_>>());
                let e = Mat3::from_cols(&e1, &e2, &e1.cross(&e2));
                ts.push(times[k * n].to_f64() - t_tr + per * (n as f64 - 1.0) / (2.0 * n as f64));
                taus.push(tau_lab(d, &e, &vs).to_f64());
            }
        }
    }
    // unwrap
    for k in 1..taus.len() {
        let dlt = taus[k] - taus[k - 1];
        taus[k] -= TAU * (dlt / TAU).round();
    }
    let fit = line(&ts, &taus).ok_or_else(|| ClaimError::NotApplicable {
        claim: DRIFT_INFO.id.into(),
        reason: format!("only {} samples of τ in the window of length {window:.1}", ts.len()),
    })?;
    Ok(DriftFit {
        slope: fit.slope,
        slope_stderr: fit.slope_stderr,
        residual: fit.residual,
        samples: ts.len(),
        t_start: t_tr,
        window,
    })
}

/// The periodic orbit of (sysQ) after the transient, found by Newton's
/// method on the return map of the section through `q_star` (a state near
/// the orbit), and the line fitted to τ at `periods` further crossings, all at
/// the working precision. The section is the hyperplane
/// ⟨Q − Q*, Q̇(Q*)⟩_F = 0; its points are charted by v ⊥ w* (w* the angular
/// velocity of the flow at Q*): Q(v) = exp(\[(v + s ŵ*)×\]) Q* with s solving
/// the section equation, and log(Q Q*ᵀ) projected on the plane ⊥ w* inverts
/// the chart. The Jacobian of the return map is taken by forward
/// differences with step 2^(−bits/2). Each Newton step costs three
/// integrations over one period, whatever a is: this is what makes the MPFR
/// rungs cheap at large a, where waiting out the transient would cost
/// ~10⁴–10⁵ field turns.
pub fn orbit_drift<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q_star: &Mat3<R>, periods: usize) -> Result<OrbitDrift<R>, ClaimError> {
    let d = &sim.d;
    let p = &model.params;
    let prec = sim.prec();
    let zero = sim.num(0.0);
    let normal = model.q_dot(q_star);
    let w = model.w(&q_star.col(0), &q_star.col(2));
    let what = w.normalize();
    // an orthonormal basis of the plane ⊥ w*
    let trial = if what.0[0].abs() < zero.like(0.6) { Vec3::basis(0, prec) } else { Vec3::basis(1, prec) };
    let n1 = trial.axpy(&(-trial.dot(&what)), &what).normalize();
    let n2 = what.cross(&n1);
    let eps = R::epsilon(prec);
    let g = |q: &Mat3<R>| frob(&q.sub(q_star), &normal);
    let sec = QSection { form: crate::dynamics::QColumns(model.clone()), q_ref: q_star.clone(), normal: normal.clone() };
    let on_section = |v: &[R; 2]| -> Mat3<R> {
        let u = n1.scale(&v[0]).axpy(&v[1], &n2);
        let mut s = zero.clone();
        for _ in 0..60 {
            let q = Mat3::exp_so3(&u.axpy(&s, &what)).mul_mat(q_star);
            let gv = g(&q);
            let dg = frob(&what.cross_matrix().mul_mat(&q), &normal);
            let ds = gv / &dg;
            s -= &ds;
            if ds.abs() <= eps.clone() * &zero.like(16.0) {
                break;
            }
        }
        Mat3::exp_so3(&u.axpy(&s, &what)).mul_mat(q_star)
    };
    let chart = |q: &Mat3<R>| -> [R; 2] {
        let u = q.mul_mat(&q_star.transpose()).log_so3();
        [u.dot(&n1), u.dot(&n2)]
    };
    let t_guess = TAU / p.a.to_f64();
    // first rising crossing after half a turn
    let ret = |q0: &Mat3<R>| -> Result<(R, Mat3<R>), ClaimError> {
        let half = sim.num(0.5 * t_guess);
        let mut found: Option<(R, Mat3<R>)> = None;
        sim.run(model, q0, &zero, &sim.num(1.5 * t_guess), |st, form| {
            use crate::dynamics::Form;
            for (t, y) in rising_crossings(st, &sec) {
                if found.is_none() && t > half {
                    let q = form.rotation(&t, &y);
                    found = Some((t, q));
                }
            }
        })?;
        found.ok_or_else(|| ClaimError::NotApplicable {
            claim: DRIFT_INFO.id.into(),
            reason: "the motion did not return to its section within 1.5 field turns".into(),
        })
    };
    let residual = |v: &[R; 2]| -> Result<([R; 2], R, Mat3<R>), ClaimError> {
        let q0 = on_section(v);
        let (t, q1) = ret(&q0)?;
        let u = chart(&q1);
        Ok(([u[0].clone() - &v[0], u[1].clone() - &v[1]], t, q0))
    };
    let mut v = [zero.clone(), zero.clone()];
    let h = R::from_f64(2f64.powf(-(f64::from(prec)) / 2.0), prec);
    let tol = eps.clone() * &zero.like(1024.0);
    let mut iterations = 0usize;
    let (mut r, _, _) = residual(&v)?;
    let r_start = r[0].abs().max_of(r[1].abs()).to_f64();
    while r[0].abs().max_of(r[1].abs()) > tol && iterations < 12 {
        iterations += 1;
        let mut jac = [[zero.clone(), zero.clone()], [zero.clone(), zero.clone()]];
        for k in 0..2 {
            let mut vk = v.clone();
            vk[k] += &h;
            let (rk, _, _) = residual(&vk)?;
            for i in 0..2 {
                jac[i][k] = (rk[i].clone() - &r[i]) / &h;
            }
        }
        let mut det = zero.clone();
        det.set_mul_sub_mul(&jac[0][0], &jac[1][1], &jac[0][1], &jac[1][0]);
        let mut d0 = zero.clone();
        d0.set_mul_sub_mul(&r[0], &jac[1][1], &jac[0][1], &r[1]);
        let mut d1 = zero.clone();
        d1.set_mul_sub_mul(&jac[0][0], &r[1], &r[0], &jac[1][0]);
        v[0] -= &(d0 / &det);
        v[1] -= &(d1 / &det);
        r = residual(&v)?.0;
    }
    let r_end = r[0].abs().max_of(r[1].abs()).to_f64();
    if r_end.is_nan() || r_end > tol.to_f64() * 1e6 {
        return Err(ClaimError::NotApplicable {
            claim: DRIFT_INFO.id.into(),
            reason: format!("Newton's method on the return map did not converge: residual {r_start:.1e} → {r_end:.1e} after {iterations} steps"),
        });
    }
    // τ at the next crossings of the converged orbit
    let q0 = on_section(&v);
    let vs = p.varsigma();
    let half = sim.num(0.5 * t_guess);
    let mut ts = vec![zero.clone()];
    let mut taus = vec![tau_lab(d, &q0, &vs)];
    sim.run(model, &q0, &zero, &sim.num((periods as f64 + 0.5) * t_guess), |st, form| {
        use crate::dynamics::Form;
        for (t, y) in rising_crossings(st, &sec) {
            if t > ts.last().cloned().unwrap_or_else(|| zero.clone()) + &half {
                let q = form.rotation(&t, &y);
                taus.push(tau_lab(d, &lab_frame(&q, &p.a, &t), &vs));
                ts.push(t);
            }
        }
    })?;
    let two_pi = R::pi(prec) * &zero.like(2.0);
    for k in 1..taus.len() {
        let dl = (taus[k].clone() - &taus[k - 1]) / &two_pi;
        let n = dl.to_f64().round();
        taus[k] -= &(two_pi.clone() * &zero.like(n));
    }
    let (slope, stderr) = line_r(&ts, &taus);
    let period = ts.get(1).cloned().unwrap_or_else(|| zero.clone());
    Ok(OrbitDrift { slope, slope_stderr: stderr, period, iterations, residual: r_end, crossings: ts.len() })
}

/// What [`orbit_drift`] found.
#[derive(Clone, Debug)]
pub struct OrbitDrift<R> {
    /// Fitted slope dτ/dt.
    pub slope: R,
    /// Its standard error.
    pub slope_stderr: f64,
    /// The orbit's period T_Q.
    pub period: R,
    /// Newton steps.
    pub iterations: usize,
    /// Final residual of the return map.
    pub residual: f64,
    /// Crossings fitted.
    pub crossings: usize,
}

/// Least-squares line y ≈ c + s x at the working precision: (s, standard error of s).
fn line_r<R: Real>(x: &[R], y: &[R]) -> (R, f64) {
    let n = x.len().min(y.len());
    let zero = x.first().map(|v| v.zero_like()).unwrap_or_else(|| R::from_f64(0.0, 53));
    if n < 2 {
        return (zero, f64::INFINITY);
    }
    let nf = zero.like(n as f64);
    let mx = x[..n].iter().fold(zero.clone(), |s, v| s + v) / &nf;
    let my = y[..n].iter().fold(zero.clone(), |s, v| s + v) / &nf;
    let (mut sxx, mut sxy) = (zero.clone(), zero.clone());
    for (a, b) in x[..n].iter().zip(&y[..n]) {
        let dx = a.clone() - &mx;
        sxx.add_mul(&dx, &dx);
        sxy.add_mul(&dx, &(b.clone() - &my));
    }
    let s = sxy / &sxx;
    let c = my - &(s.clone() * &mx);
    let mut ss = zero.clone();
    for (a, b) in x[..n].iter().zip(&y[..n]) {
        let r = b.clone() - &c - &(s.clone() * a);
        ss.add_mul(&r, &r);
    }
    let se = if n > 2 { (ss / &zero.like((n - 2) as f64) / &sxx).sqrt().to_f64() } else { 0.0 };
    (s, se)
}

/// The fit window: the time over which the predicted drift turns τ by
/// [`DRIFT_WINDOW`] rad, |τ̇|⁻¹·DRIFT_WINDOW = DRIFT_WINDOW·2a cos ι/(σ₁σ₂ sin²ψ).
pub fn drift_window<R: Real>(d: &Derived<R>, a: f64, psi: f64) -> f64 {
    DRIFT_WINDOW * 2.0 * a * d.cos_iota.to_f64() / (d.sigma1.to_f64() * d.sigma2.to_f64() * psi.sin().powi(2))
}

/// `high-a/drift-rate` (tau eq): τ(t) = τ₀ − ε ς σ₁σ₂ sin²ψ t/(2 cos ι) +
/// O(ε²): the drift rate is −ς σ₁σ₂ sin²ψ/(2 a cos ι), relative error O(1/a).
///
/// Measured: from the family frame at τ = 0, after the transient of
/// [`transient_time`], τ ([`tau_lab`]) is sampled once per period of the
/// motion relative to the field — at the crossings of a Poincaré section of
/// (sysQ) through the state at the end of the transient — over the window of
/// [`drift_window`] (τ turns by [`DRIFT_WINDOW`] rad), and fitted by a line
/// ([`crate::fit::line`]); the slope's standard error is the measurement's
/// own error.
///
/// Removing the fast oscillation: at the section crossings the attitude of
/// the body relative to the field repeats (after the transient (sysQ) is on a
/// periodic orbit), so every sample sees the same phase of the fast
/// oscillation and consecutive samples differ by exactly the same rotation
/// about e₃; the line is then exact up to the transient's tail and the
/// integration error. Stroboscopic sampling at the field period 2π/a is
/// not: the orbit's period differs from 2π/a, the sampled phase slips slowly
/// and the O(1/a) fast oscillation u⁽¹⁾ leaks into the fit as a slow
/// modulation (relative slope errors of 3·10⁻⁴–1.3·10⁻² at a = 5…40 on the
/// paper's helix, erratic in a and far above the error being measured);
/// averaging e₁, e₂ over each field period removes u⁽¹⁾ (zero mean) but
/// leaves a bias of up to 1.5·10⁻⁶ (3 % of the error at a = 5) that the fit's
/// standard error (10⁻⁹) does not show. `derivations/high-a.md` has the
/// table ([`Sampling`] keeps all three for the tests).
///
/// At the MPFR rungs the transient (10³–10⁴ field turns) is not integrated:
/// the state at its end is taken from an f64 run and the periodic orbit is
/// found by Newton's method at the working precision ([`orbit_drift`]); τ is
/// then sampled and fitted the same way over [`ORBIT_FIT_PERIODS`] periods.
/// That costs a few one-period integrations whatever a is, and resolves the
/// error where the f64 rungs cannot: the printed rate turns out right to
/// O(1/a²), and at a = 20 its relative error 2.7·10⁻⁶ is within 1000× of the
/// DOP853(10⁻¹²) error (4·10⁻⁸).
pub struct DriftRate;

static DRIFT_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/drift-rate",
    label: "tau eq",
    section: "4.2",
    statement: "τ(t) = τ₀ − ς σ₁σ₂ sin²ψ t / (2 a cos ι) + …: the slow rotation of the body about the average field",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::InvA, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

/// ψ of the drift-rate study, on both sides of π/2.
const DRIFT_PSIS: [f64; 2] = [0.5, PI - 0.5];

/// Periods fitted on the converged orbit at the MPFR rungs (the samples lie
/// on a line to the working precision there; more only repeat it).
const ORBIT_FIT_PERIODS: usize = 4;

/// Q with its columns re-orthonormalised (Gram–Schmidt on columns 1 and 3).
fn orthonormalised<R: Real>(q: &Mat3<R>) -> Mat3<R> {
    let c1 = q.col(0).normalize();
    let c3 = q.col(2);
    let c3 = c3.axpy(&(-c3.dot(&c1)), &c1).normalize();
    Mat3::from_cols(&c1, &c3.cross(&c1), &c3)
}

impl Measure for DriftRate {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let pred = tau1_printed(&sim.d, &model.params) / &model.params.a;
        if pt.a >= crate::tolerances::DRIFT_MULTISCALE_A_MIN {
            // a-independent cost: the transient by stroboscopic averaging, the orbit by Newton
            let (o, sam) = crate::multiscale::drift_rate_multiscale(sim, &model, ORBIT_FIT_PERIODS)?;
            return Ok(Raw::scalar(pred, o.slope.clone()).with_own_error(o.slope_stderr).with_note(format!(
                "transient to t = {:.1} by stroboscopic averaging ({} macro steps, {} field turns integrated of {}, state error ≤ {:.1e}); periodic orbit by Newton on the return map ({} steps, residual {:.1e}); {} section crossings; slope ± {:.1e} (fit)",
                sam.t, sam.macro_steps, sam.micro_periods, sam.periods, sam.error_estimate, o.iterations, o.residual, o.crossings, o.slope_stderr
            )));
        }
        if let crate::sim::Accuracy::Mpfr { .. } = sim.acc {
            // the transient in f64, then the orbit by Newton at the working precision
            let m64 = Model::new(Mat3(sim.d.p.to_f64()), Params::new(pt.a, pt.psi)?);
            let q0 = Mat3(q_on_family(&sim.d, &model.params).to_f64());
            let t_tr = transient_time(&sim.d, pt.psi, &Vec3(q0.col(2).0));
            let form = crate::dynamics::QColumns(m64);
            let y0 = crate::dynamics::Form::state(&form, &0.0, &q0);
            let mut st = Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(1e-12))?;
            integrate_to(&mut st, &t_tr, &Default::default(), |_| std::ops::ControlFlow::Continue(()))?;
            let q_tr = crate::dynamics::Form::rotation(&form, &t_tr, st.y());
            let q_star = orthonormalised(&Mat3::from_f64(q_tr.0, sim.prec()));
            let o = orbit_drift(sim, &model, &q_star, ORBIT_FIT_PERIODS)?;
            return Ok(Raw::scalar(pred, o.slope.clone()).with_own_error(o.slope_stderr).with_note(format!(
                "periodic orbit by Newton on the return map ({} steps, residual {:.1e}) from the f64 state at t = {t_tr:.1}; {} section crossings; T_Q = {}; slope ± {:.1e} (fit)",
                o.iterations,
                o.residual,
                o.crossings,
                o.period.to_decimal(25),
                o.slope_stderr
            )));
        }
        let window = drift_window(&sim.d, pt.a, pt.psi);
        let fit = drift_fit(sim, &model, window, Sampling::Section)?;
        Ok(Raw::scalar(pred, sim.num(0.0) + &R::from_f64(fit.slope, sim.prec()))
            .with_own_error(fit.slope_stderr)
            .with_note(format!(
                "{} section samples on t ∈ [{:.1}, {:.1}]; slope {:.6e} ± {:.1e} (fit), rms residual {:.1e} rad",
                fit.samples,
                fit.t_start,
                fit.t_start + fit.window,
                fit.slope,
                fit.slope_stderr,
                fit.residual
            )))
    }
}

impl Claim for DriftRate {
    dynamic_boilerplate!(DRIFT_INFO);
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        // both signs of cos ψ in the quick study too: ς enters the drift rate
        DRIFT_PSIS
            .iter()
            .flat_map(|&psi| study_grid(sw, quick, psi).into_iter().filter(move |p| (p.psi - psi).abs() < 1e-15))
            .collect()
    }
    fn first_rung(&self) -> usize {
        1
    }
    fn last_rung(&self) -> usize {
        4
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::Mpfr;

    #[test]
    fn spectral_derivative_is_exact_up_to_degree_n_over_2_minus_1() {
        let n = 8;
        let t = nodes::<f64>(n, 53);
        let f = |t: f64, k: f64| Vec3([(k * t).sin(), (k * t).cos(), 0.3]);
        for k in [1.0, 2.0, 3.0] {
            let v: Vec<Vec3<f64>> = t.iter().map(|&tj| f(tj, k)).collect();
            for (tj, d) in t.iter().zip(spectral_derivative(&v)) {
                let exact = Vec3([k * (k * tj).cos(), -k * (k * tj).sin(), 0.0]);
                assert!(d.sub(&exact).max_abs() < 1e-13, "degree {k}");
            }
        }
        // degree 5 aliases to degree 3 on 8 nodes: the derivative is wrong
        let v: Vec<Vec3<f64>> = t.iter().map(|&tj| f(tj, 5.0)).collect();
        let worst = t.iter().zip(spectral_derivative(&v)).map(|(tj, d)| (d.0[0] - 5.0 * (5.0 * tj).cos()).abs()).fold(0.0, f64::max);
        assert!(worst > 1.0, "{worst}");
    }

    /// The central difference with step 1 in [`highaexp2_integrand`] equals
    /// the derivative because the printed u⁽¹⁾ is linear in the cⱼ: compare
    /// with a step of 10⁻²⁰ at 256 bits.
    #[test]
    fn the_directional_derivative_of_u1_is_exact() {
        let sw = Swimmer::paper_helix();
        let c = Case::new(sw.derived_at::<Mpfr>(256).unwrap(), 0.8, [0.2, 1.1, -0.4], 0.0).unwrap();
        let (pm, p) = (&c.d.p, &c.params);
        let g1 = g1_printed(pm, p, &c.c);
        let v: Frame<Mpfr> = [g1.cross(&c.c[0]), g1.cross(&c.c[1]), g1.cross(&c.c[2])];
        let t = Mpfr::from_f64(0.7, 256);
        let dir = |h: f64| {
            let h = Mpfr::from_f64(h, 256);
            let plus: Frame<Mpfr> = [c.c[0].axpy(&h, &v[0]), c.c[1].axpy(&h, &v[1]), c.c[2].axpy(&h, &v[2])];
            let minus: Frame<Mpfr> = [c.c[0].axpy(&-h.clone(), &v[0]), c.c[1].axpy(&-h.clone(), &v[1]), c.c[2].axpy(&-h.clone(), &v[2])];
            u1_printed(pm, p, &plus, &t).sub(&u1_printed(pm, p, &minus, &t)).scale(&(Mpfr::from_f64(0.5, 256) / &h))
        };
        // rounding in the small step costs ε|u|/h ≈ 10⁻⁷⁷/10⁻²⁰
        let d = dir(1.0).sub(&dir(1e-20)).max_abs().to_f64();
        assert!(d < 1e-50, "{d:e}");
    }

    /// The relaxation rate of the guiding system at c₃ = ςβ₀: the Jacobian of
    /// ċ₃ = −cos ψ (Pc₃) × c₃ on the plane ⊥ β₀, by central differences, has
    /// eigenvalues −|cos ψ| eig(A), on both sides of π/2.
    #[test]
    fn guide_relaxation_rate_is_cos_psi_times_the_eigenvalues_of_a() {
        let sw = Swimmer::paper_helix();
        let d = &sw.d;
        for psi in [0.5, 2.6] {
            let cp: f64 = psi.cos();
            let vs = cp.signum();
            let f = |c3: &Vec3<f64>| d.p.mul_vec(c3).cross(c3).scale(&(-cp));
            let base = d.beta[0].scale(&vs);
            let h = 1e-6;
            let mut j = [[0.0; 2]; 2];
            for (l, dir) in d.beta[1..].iter().enumerate() {
                let fp = f(&base.axpy(&h, dir));
                let fm = f(&base.axpy(&-h, dir));
                let df = fp.sub(&fm).scale(&(0.5 / h));
                for (k, bk) in d.beta[1..].iter().enumerate() {
                    j[k][l] = df.dot(bk);
                }
            }
            let tr = j[0][0] + j[1][1];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let disc = (tr * tr - 4.0 * det).max(0.0).sqrt();
            let slowest = -(tr + disc) / 2.0; // the eigenvalue closest to 0, negated
            let rate = guide_relaxation_rate(d, psi);
            assert!((slowest - rate).abs() < 1e-8, "ψ {psi}: {slowest} vs {rate}");
            assert!(tr < 0.0 && det > 0.0, "stable at c₃ = ςβ₀");
        }
    }

    /// τ of [`tau_lab`] advances by exactly α when the body turns by α about
    /// the lab axis, even with e₃ tilted away from β₀.
    #[test]
    fn tau_lab_is_exactly_the_rotation_about_the_lab_axis() {
        let sw = Swimmer::paper_helix();
        let e = Mat3::exp_so3(&Vec3([0.05, -0.03, 0.9]));
        let vs = 1.0;
        let t0 = tau_lab(&sw.d, &e, &vs);
        for alpha in [0.1, 1.0, -0.7] {
            let t1 = tau_lab(&sw.d, &e.mul_mat(&Mat3::rot3(&-alpha)), &vs);
            let dt = (t1 - t0 + PI).rem_euclid(TAU) - PI;
            assert!((dt + alpha).abs() < 1e-14, "α {alpha}: Δτ = {dt}");
        }
    }

    #[test]
    fn studies_start_at_a_5_for_the_paper_helix_and_respect_the_regime() {
        let sw = Swimmer::paper_helix();
        assert!((study_a0(&sw) - 5.0).abs() < 1e-12);
        assert!(high_a_regime(&sw, &Point::new(5.0, 0.5)).is_ok());
        assert!(high_a_regime(&sw, &Point::new(0.5, 0.5)).is_err());
        assert!(high_a_regime(&sw, &Point::new(50.0, FRAC_PI_2 + 0.05)).is_err());
        assert!(high_a_regime(&sw, &Point::new(50.0, f64::NAN)).is_err());
    }

    /// The fixed cases are deterministic and cover both signs of cos ψ.
    #[test]
    fn fixed_cases_are_deterministic_and_two_sided() {
        let sw = Swimmer::paper_helix();
        let sim = Sim::<f64>::new(&sw, crate::sim::Accuracy::Dop853 { tol: 1e-9 }).unwrap();
        let a = cases(&sim, 0.7, 4, 2).unwrap();
        let b = cases(&sim, 0.7, 4, 2).unwrap();
        assert_eq!(a.len(), 8);
        for (x, y) in a.iter().zip(&b) {
            assert!(x.c[0].sub(&y.c[0]).max_abs() < 1e-300 && (x.tau - y.tau).abs() < 1e-300);
        }
        assert!(a.iter().any(|c| c.params.cos_psi > 0.0) && a.iter().any(|c| c.params.cos_psi < 0.0));
    }
}
