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

use std::f64::consts::{PI, TAU};

use super::regime::{self, OutOfRegime};
use super::regime::Regime;
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Raw};
use crate::dynamics::{Model, Params, lab_frame};
use crate::error::ClaimError;
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::{Stepper, integrate_to};
use crate::linalg::{Mat3, Vec3};
use crate::measure::averaging::*;
use crate::measure::cases::*;
use crate::measure::drift::*;
use crate::measure::guide::*;
use crate::measure::transient;
use crate::paper::high_a::*;
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::Swimmer;
use crate::tolerances::{
    GUIDE_HORIZON, GUIDE_SAMPLES_PER_TURN,
};

/// All claims of section 4.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        Row::identity(&G1_INFO, G1).boxed(),
        Row::identity(&U1_INFO, U1).boxed(),
        Row::identity(&G2_INFO, G2).boxed(),
        Row::new(
            &GUIDE_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| study_grid(sw, quick, GUIDE_PSI)),
            Rungs::new(Rung::Dop853Coarse, Rung::Dop853Fine),
            GuidingSystem,
        )
        .boxed(),
        // up to Taylor in f64: DOP853 at 10⁻¹² does not resolve the O(1/a)
        // error against its own 10⁻⁹ run beyond a ≈ 8a₀ (the transient spans
        // 10⁴–10⁵ field turns there); the Taylor rung does, at a cost ∝ a
        Row::new(
            &ALIGN_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| study_grid_n(sw, quick, ALIGN_PSI, if quick { 6 } else { 7 })),
            Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64),
            Alignment,
        )
        .boxed(),
        Row::identity(&XEQ_INFO, XEquilibrium).boxed(),
        Row::new(
            &MISMATCH_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| study_grid_n(sw, quick, MISMATCH_PSI, if quick { 6 } else { 7 })),
            Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64),
            Mismatch,
        )
        .boxed(),
        Row::identity(&TAU1_INFO, Tau1).boxed(),
        // both signs of cos ψ in the quick study too: ς enters the drift rate
        Row::new(
            &DRIFT_INFO,
            Regime::LargeA,
            Param::InvA,
            Design::study(|sw, quick| {
                DRIFT_PSIS
                    .iter()
                    .flat_map(|&psi| study_grid(sw, quick, psi).into_iter().filter(move |p| (p.psi - psi).abs() < 1e-15))
                    .collect()
            }),
            Rungs::new(Rung::Dop853Fine, Rung::Mpfr192),
            DriftRate,
        )
        .boxed(),
    ]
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


// ------------------------------------------------------- the dynamic claims

/// The large-a regime of the dynamic claims ([`regime::large_a`]).
pub fn high_a_regime(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    regime::large_a(sw, pt)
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

/// Q at t₀ + k·(2π/a)/n, k = 0 … n−1 (one field period), from Q(0) = q0.
fn one_field_period<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q0: &Mat3<R>, t0: f64, n: usize) -> Result<Vec<(R, Mat3<R>)>, ClaimError> {
    let a = model.params.a.clone();
    let two_pi = R::pi(sim.prec()) * &a.like(2.0);
    let times: Vec<R> =
        (0..n).map(|k| sim.num(t0) + &(two_pi.clone() * &a.like(k as f64) / &(a.clone() * &a.like(n as f64)))).collect();
    let qs = sim.sample(model, q0, &sim.num(0.0), &times)?;
    Ok(times.into_iter().zip(qs).collect())
}

/// The angle between two vectors, atan2(|u × v|, u·v).
fn angle<R: Real>(u: &Vec3<R>, v: &Vec3<R>) -> R {
    u.cross(v).norm().atan2(&u.dot(v))
}


// ---------------------------------------------------------- guiding system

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


/// ψ of the guiding-system study: sin²ψ = 0.71 makes the drift (∝ sin²ψ)
/// turn the frame by ~0.8 rad over the horizon on the paper's helix.
const GUIDE_PSI: f64 = 1.0;

// ---------------------------------------------------------------- alignment

/// `high-a/alignment` (sec-higha): e₃ = ς m + O(1/a). From Q(0) = I, after
/// the transient of [`transient::high_a`], the largest angle between e₃ and ς m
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
        let t_tr = transient::high_a(d, pt.psi, &Vec3([0.0, 0.0, 1.0]));
        let target = d.beta[0].scale(&model.params.varsigma());
        let mut worst = sim.num(0.0);
        for (_, q) in one_field_period(sim, &model, &q0, t_tr, PERIOD_SAMPLES)? {
            worst = worst.max_of(angle(&q.col(2), &target));
        }
        let w = worst.to_f64();
        Ok(Raw::scalar(sim.num(0.0), worst).with_note(format!("after t = {t_tr:.1}; a·angle = {:.5}", w * pt.a)))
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
        let t_tr = transient::high_a(d, pt.psi, &Vec3(q0.col(2).to_f64()));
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


// --------------------------------------------------------------- drift rate

/// `high-a/drift-rate` (tau eq): τ(t) = τ₀ − ε ς σ₁σ₂ sin²ψ t/(2 cos ι) +
/// O(ε²): the drift rate is −ς σ₁σ₂ sin²ψ/(2 a cos ι), relative error O(1/a).
///
/// Measured: from the family frame at τ = 0, after the transient of
/// [`transient::high_a`], τ ([`tau_lab`]) is sampled once per period of the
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
        if let crate::sim::Accuracy::Mpfr { .. } = sim.acc {
            // the transient in f64, then the orbit by Newton at the working precision
            let m64 = Model::new(Mat3(sim.d.p.to_f64()), Params::new(pt.a, pt.psi)?);
            let q0 = Mat3(q_on_family(&sim.d, &model.params).to_f64());
            let t_tr = transient::high_a(&sim.d, pt.psi, &Vec3(q0.col(2).0));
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


#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use crate::measure::transient::guide_relaxation_rate;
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
