//! The algebraic claims of section 4: (g1), (u1), (g2), the x equilibrium of (govguideo1) and the drift rate (tau eq) as identities, checked at fixed-seed random cases at 256 bits.

use super::*;

/// `high-a/g1` (g1): g⁽¹⁾ = −cos ψ P c₃, the T-average of −P B⋆ (the
/// average of ∂_T u⁽¹⁾ vanishes for a periodic u⁽¹⁾). Measured: −⟨P B⋆⟩_T by
/// the uniform rule with [`QUAD_NODES`] nodes (exact: B⋆ has degree 1 in T),
/// at 8 fixed random frames and ψ (4 on the given swimmer, the first at the
/// point's ψ, and 2 on each of two random swimmers), 256 bits.
pub struct G1;

pub(super) static G1_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/g1",
    label: "g1",
    section: "4.1",
    statement: "g⁽¹⁾ = −⟨P B⋆⟩_T = −cos ψ P c₃",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for G1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let (mut pred, mut meas) = (Vec::new(), Vec::new());
        for cs in cases(sim, pt.psi, 4, 2)? {
            pred.extend(g1_printed(&cs.d.p, &cs.params, &cs.c).0);
            meas.extend(g1_quadrature(&cs.d.p, &cs.params, &cs.c, QUAD_NODES).0);
        }
        Ok(Comparison::vector(pred, meas).with_note(format!(
            "8 frames × 3 components; quadrature with {QUAD_NODES} uniform nodes (exact for degree ≤ {})",
            QUAD_NODES - 1
        )))
    }
}

/// `high-a/u1` (u1, highaexp): u⁽¹⁾ = sin ψ (−sin T Pc₁ + cos T Pc₂) is
/// 2π-periodic, has zero mean and solves ∂_T u⁽¹⁾ = −P B⋆ − g⁽¹⁾. Measured,
/// per case: the largest residual of (highaexp) over the [`QUAD_NODES`]
/// nodes with ∂_T u⁽¹⁾ the spectral derivative of the samples (exact for
/// degree ≤ 3), |⟨u⁽¹⁾⟩_T| (uniform rule, exact), and
/// |u⁽¹⁾(T₀ + 2π) − u⁽¹⁾(T₀)| at a random T₀; all predicted 0.
pub struct U1;

pub(super) static U1_INFO: ClaimInfo = ClaimInfo {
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
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let mut meas = Vec::new();
        for cs in cases(sim, pt.psi, 4, 2)? {
            meas.extend(u1_residuals(&cs, QUAD_NODES));
        }
        let zero = sim.num(0.0);
        Ok(Comparison::vector(vec![zero; meas.len()], meas)
            .with_note("per frame: max residual of (highaexp) at the nodes, |⟨u⁽¹⁾⟩|, |u⁽¹⁾(T₀+2π) − u⁽¹⁾(T₀)|"))
    }
}

/// `high-a/g2` (g2, highaexp2, and the value after expandguide): g⁽²⁾ =
/// ½ sin²ψ (P(c₁ × Pc₂) + P(Pc₁ × c₂) − Pc₁ × Pc₂) is the T-average of the
/// right side of (highaexp2) with the printed u⁽¹⁾, g⁽¹⁾
/// ([`highaexp2_integrand`]); on (fasbetas) it equals
/// ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂ η₀), independent of τ. Measured:
/// the quadrature at 8 random frames (against the closed form) and at the
/// frames f(τ) of the same 8 cases (against the printed value on the family).
pub struct G2;

pub(super) static G2_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/g2",
    label: "g2, highaexp2",
    section: "4.1, 4.2",
    statement: "g⁽²⁾ = ⟨right side of (highaexp2)⟩_T = ½ sin²ψ (P(c₁ × Pc₂) + P(Pc₁ × c₂) − Pc₁ × Pc₂); on (fasbetas) g⁽²⁾ = ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂ η₀)",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for G2 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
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
        Ok(Comparison::vector(pred, meas).with_note(format!(
            "first 24: 8 random frames (closed form vs quadrature); last 24: the frames f(τ) of (fasbetas) (printed value vs quadrature); {QUAD_NODES} nodes"
        )))
    }
}

/// `high-a/x-equilibrium` (govguideo1): the printed
/// x = (I − f₃f₃ᵀ)Pᵀ(f₃ × g⁽²⁾)/(σ₁σ₂ cos ψ cos ι) is the equilibrium of the
/// x equations of (govguideo1). Measured per case (f(τ) at a random τ, g⁽²⁾
/// as printed): x solved directly from ẋ₁ = ẋ₂ = 0 ([`x_solved`]), the
/// lead's form f₃ × P⁺(g⁽²⁾ − μf₃)/cos ψ ([`x_pseudo_inverse`]) — both
/// against the printed vector —, ẋ₁, ẋ₂ at the printed x (predicted 0), and
/// the printed components \[x₁, x₂\] against the printed vector's x·f₁, x·f₂.
pub struct XEquilibrium;

pub(super) static XEQ_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/x-equilibrium",
    label: "govguideo1",
    section: "4.2",
    statement: "x = (I − f₃f₃ᵀ) Pᵀ (f₃ × g⁽²⁾) / (σ₁σ₂ cos ψ cos ι) is the equilibrium of ẋ₁ = h(f₂)·f₃, ẋ₂ = h(f₃)·f₁, with the printed components [x₁, x₂]",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for XEquilibrium {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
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
        Ok(Comparison::vector(pred, meas).with_note(
            "per case: x solved (3), x by P⁺ (3) vs printed x; ẋ₁, ẋ₂ at printed x vs 0; printed [x₁, x₂] vs printed x·f₁, x·f₂",
        ))
    }
}

/// `high-a/tau1` (govguideo1, tau eq): substituting the printed x in
/// ς τ̇⁽¹⁾ = h(f₁)·f₂ gives τ̇⁽¹⁾ = −ς σ₁σ₂ sin²ψ/(2 cos ι). Measured per case:
/// ς (v × f₁)·f₂ with v = −cos ψ P(x × f₃) + g⁽²⁾ at the printed x and g⁽²⁾.
pub struct Tau1;

pub(super) static TAU1_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/tau1",
    label: "govguideo1, tau eq",
    section: "4.2",
    statement: "with the printed x, ς τ̇⁽¹⁾ = h(f₁)·f₂ gives τ̇⁽¹⁾ = −ς σ₁σ₂ sin²ψ / (2 cos ι), independent of τ",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for Tau1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let (mut pred, mut meas) = (Vec::new(), Vec::new());
        for c in cases(sim, pt.psi, 4, 2)? {
            let f = c.f();
            let g2 = g2_printed(&c.d.p, &c.params, &f);
            let x = x_printed(&c.d, &c.params, &f, &g2);
            let v = v_of(&c.d, &c.params, &f, &g2, &x);
            pred.push(tau1_printed(&c.d, &c.params));
            meas.push(c.params.varsigma() * &v.cross(&f[0]).dot(&f[1]));
        }
        Ok(Comparison::vector(pred, meas).with_note("8 cases (random τ, both signs of cos ψ)"))
    }
}
