//! The expansion identities of section 5 in ε, checked along the exact motion at fixed states: (sys-smallpsi), (smallpsi-zeroth-sol), (smallpsi-first), the second-order equation and the field in the magnetic frame, each printed claim beside its correction.

use super::*;

/// Fixed test frames (rotation vectors) and times of the algebraic claims.
pub(super) const FRAMES: [[f64; 3]; 3] = [[0.3, -1.1, 0.6], [1.9, 0.4, -0.7], [-0.5, 0.2, 2.4]];

pub(super) const TIMES: [f64; 3] = [0.37, 2.1, 5.3];

/// Both signs ς at ε: ψ = asin ε and π − asin ε.
pub(super) fn both_psi(eps: f64) -> [f64; 2] {
    let s = eps.asin();
    [s, PI - s]
}

/// The Mason numbers of the expansion identities: a ≪ 1, a = 1 and a ≫ 1,
/// so that an error in how a enters a formula (through R₃(at), (a²I + A²)⁻¹,
/// τ⁽¹⁾ ∝ 1/a) shows in some block. Each a is a block of the study, judged on
/// its own.
pub const EXPANSION_A: [f64; 3] = [1.0, 1e-2, 1e2];

/// An expansion identity in ε, checked along the exact motion at fixed
/// states: ε = 0.1 halved 7 times (quick: 6), at each a of [`EXPANSION_A`],
/// both signs ς, at the top rung (256 bits). These are evaluations of
/// formulas, cheap: the quick study is the full one less its last halving.
/// `corrected` picks the row of the correction.
pub(super) fn eps_row<M: Measure + 'static>(corrected: bool, infos: (&'static ClaimInfo, &'static ClaimInfo), measure: M) -> Box<dyn Claim> {
    eps_row_of(corrected, infos, measure).boxed()
}

/// [`eps_row`], unboxed.
pub(super) fn eps_row_of<M: Measure + 'static>(corrected: bool, infos: (&'static ClaimInfo, &'static ClaimInfo), measure: M) -> Row<M> {
    let info = if corrected { infos.0 } else { infos.1 };
    let design = Design::with_local(
        |_, quick| {
            let n = if quick { 7 } else { 8 };
            EXPANSION_A
                .iter()
                .flat_map(|&a| (0..n).map(|k| 0.1 / 2f64.powi(k)).map(move |e| Point::with_eps(a, e.asin(), e)))
                .collect()
        },
        |_, pt| {
            let e = eps_of(pt);
            LOCAL_EPS_FACTORS.iter().map(|f| Point::with_eps(pt.a, (e * f).asin(), e * f)).collect()
        },
    );
    Row::new(info, Regime::SmallEps, Param::Eps, design, Rungs::new(Rung::TOP, Rung::TOP), measure)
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

pub(super) static RHS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/rhs-expansion",
    label: "sys-smallpsi",
    section: "5",
    statement: "ėᵢ = −ς(Pe₃)×eᵢ − ε(P R₃(at)e₁)×eᵢ − ς(ε²/2)(Pe₃)×eᵢ + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static RHSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/rhs-expansion/corrected",
    label: "sys-smallpsi",
    section: "5",
    statement: "ėᵢ = −ς(Pe₃)×eᵢ − ε(P R₃(at)e₁)×eᵢ + ς(ε²/2)(Pe₃)×eᵢ + O(ε³) (cos ψ = ς(1 − ε²/2 + O(ε⁴)))",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/rhs-expansion"),
};

impl Measure for RhsExpansion {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let eps = eps_of(pt);
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, varsigma) = (pr.sin_psi.clone(), pr.varsigma());
            for (v, t) in FRAMES.iter().zip(TIMES) {
                let ef = Mat3::exp_so3(&Vec3::from_f64(*v, sim.prec()));
                let es = [ef.col(0), ef.col(1), ef.col(2)];
                let t = sim.num(t);
                let omega = d.p.mul_vec(&model.field_lab(&t, &es));
                let at = pr.a.clone() * &t;
                let expanded = rhs_expansion(&d.p, &es, &e, &varsigma, &at.cos(), &at.sin(), self.corrected);
                for (ei, x) in es.iter().zip(expanded) {
                    meas.extend(ei.cross(&omega).0);
                    pred.extend(x.0);
                }
            }
        }
        Ok(Comparison::vector(pred, meas))
    }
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

pub(super) static ZS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/zeroth-sol",
    label: "smallpsi-zeroth-sol",
    section: "5.1",
    statement: "e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ε(−sin τ⁽¹⁾β₁ + ς cos τ⁽¹⁾β₂) + O(ε²), e₂ likewise (components on β₁, β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static ZSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/zeroth-sol/corrected",
    label: "smallpsi-zeroth-sol",
    section: "5.1",
    statement: "e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ετ⁽¹⁾(−sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂) + O(ε²), e₂ = … − ετ⁽¹⁾(cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂) + O(ε²) (components on β₁, β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/zeroth-sol"),
};

/// (τ⁽⁰⁾, τ⁽¹⁾) pairs of the zeroth-order claim.
pub(super) const TAU_PAIRS: [(f64, f64); 3] = [(0.7, 1.3), (2.9, -0.4), (-1.2, 2.2)];

impl Measure for ZerothSol {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let d = &sim.d;
        let e = sim.num(eps_of(pt));
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for varsigma in [1.0, -1.0] {
            let varsigma = sim.num(varsigma);
            for (t0, t1) in TAU_PAIRS {
                let (t0, t1) = (sim.num(t0), sim.num(t1));
                let exact = e0_frame(d, &(t0.clone() + &(e.clone() * &t1)), &varsigma);
                for (j, p) in zeroth_sol(d, &t0, &t1, &e, &varsigma, self.corrected).into_iter().enumerate() {
                    let x = exact.col(j);
                    for b in [1usize, 2] {
                        pred.push(p.dot(&d.beta[b]));
                        meas.push(x.dot(&d.beta[b]));
                    }
                }
            }
        }
        Ok(Comparison::vector(pred, meas))
    }
}

/// Fixed states (u⁽¹⁾ components, τ⁽¹⁾, t) of the equation claims.
pub(super) const STATES: [([f64; 2], f64, f64); 3] = [([0.8, -0.3], 0.6, 0.37), ([-0.2, 1.1], -1.4, 2.1), ([0.5, 0.9], 0.2, 5.3)];

/// Second-order parts (u⁽²⁾ components, τ⁽²⁾) of the same states.
pub(super) const STATES2: [([f64; 2], f64); 3] = [([0.4, 0.7], -0.3), ([-1.0, 0.2], 0.8), ([0.3, -0.6], 1.5)];

/// The exact angular velocity ξ = −P B of the frame E = exp([η×]) E₀(τ),
/// η = εu⁽¹⁾ + ε²u⁽²⁾, τ = τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾ at time t (Ė = [ξ×]E).
#[allow(clippy::too_many_arguments)]
pub(super) fn xi_exact<R: Real>(d: &Derived<R>, model: &Model<R>, t: &R, u1: &Vec3<R>, u2: &Vec3<R>, tau: &R, eps: &R) -> Vec3<R> {
    let varsigma = model.params.varsigma();
    let eta = u1.scale(eps).axpy(&(eps.clone() * eps), u2);
    let e = Mat3::exp_so3(&eta).mul_mat(&e0_frame(d, tau, &varsigma));
    let es = [e.col(0), e.col(1), e.col(2)];
    d.p.mul_vec(&model.field_lab(t, &es)).neg()
}

pub(super) fn in_plane<R: Real>(d: &Derived<R>, x: &[R; 2]) -> Vec3<R> {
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

pub(super) static FOE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/first-order-eq",
    label: "smallpsi-first",
    section: "5.1",
    statement: "ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −ςP(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

pub(super) static FOEC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/first-order-eq/corrected",
    label: "smallpsi-first",
    section: "5.1",
    statement: "ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂) (no ς on the first term: ς² = 1)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/first-order-eq"),
};

/// τ⁽⁰⁾ of the equation claims.
pub(super) const TAU0: f64 = 0.45;

impl Measure for FirstOrderEq {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, varsigma) = (pr.sin_psi.clone(), pr.varsigma());
            for (u, t1, t) in STATES {
                let u1 = in_plane(d, &[sim.num(u[0]), sim.num(u[1])]);
                let t = sim.num(t);
                let tau0 = sim.num(TAU0);
                let tau = tau0.clone() + &(e.clone() * &sim.num(t1));
                let xi = xi_exact(d, &model, &t, &u1, &Vec3::zeros(sim.prec()), &tau, &e);
                meas.extend(xi.scale(&(e.like(1.0) / &e)).0);
                let phi = pr.a.clone() * &t + &tau0;
                pred.extend(first_order_rhs(d, &u1, &phi.cos(), &phi.sin(), &varsigma, self.corrected).0);
            }
        }
        Ok(Comparison::vector(pred, meas))
    }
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
    /// The factor of the first-order right side the measurement subtracts
    /// (and the printed prediction's τ̇⁽¹⁾ is read from): 1 as derived;
    /// another value plants an error there ([`Measure::planted`]).
    pub first_order_factor: f64,
}

/// The first-order right side, which the measurement subtracts from ξ.
const SOE_USES: [FormulaUse; 1] = [FormulaUse { name: "first-order right side", role: UseRole::Formula }];

pub(super) static SOE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order-eq",
    label: "sec-smallpsi (second order)",
    section: "5.1",
    statement: "ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = −ςP(u⁽²⁾×β₀ + ½u⁽¹⁾×(u⁽¹⁾×β₀)) − P(cos φ u⁽¹⁾×β₁ + ς sin φ u⁽¹⁾×β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

pub(super) static SOEC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order-eq/corrected",
    label: "sec-smallpsi (second order)",
    section: "5.1",
    statement: "ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/second-order-eq"),
};

impl Measure for SecondOrderEq {
    fn formula_uses(&self) -> &'static [FormulaUse] {
        &SOE_USES
    }
    fn planted(&self, name: &str, factor: f64) -> Option<Self> {
        (name == SOE_USES[0].name).then_some(SecondOrderEq { corrected: self.corrected, first_order_factor: self.first_order_factor * factor })
    }
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, varsigma) = (pr.sin_psi.clone(), pr.varsigma());
            for ((u, t1, t), (w, t2)) in STATES.iter().zip(STATES2) {
                let u1 = in_plane(d, &[sim.num(u[0]), sim.num(u[1])]);
                let u2 = in_plane(d, &[sim.num(w[0]), sim.num(w[1])]);
                let (t1, t2) = (sim.num(*t1), sim.num(t2));
                let t = sim.num(*t);
                let tau0 = sim.num(TAU0);
                let tau = tau0.clone() + &(e.clone() * &t1) + &(e.clone() * &e * &t2);
                let phi = pr.a.clone() * &t + &tau0;
                let (cos_phi, sin_phi) = (phi.cos(), phi.sin());
                // first order (corrected): ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾×β₀) − P n
                let xi1 = first_order_rhs(d, &u1, &cos_phi, &sin_phi, &varsigma, true).scale(&e.like(self.first_order_factor));
                let t1dot = varsigma.clone() * &xi1.dot(&d.beta[0]);
                let xi2 = if self.corrected {
                    second_order_rhs_corrected(d, &u2, &t1, &cos_phi, &sin_phi, &varsigma)
                } else {
                    // printed right side, minus the printed ςτ⁽¹⁾u×β₀ moved over,
                    // plus the ςτ̇⁽¹⁾u×β₀ of the frame's angular velocity (the
                    // ½u×u̇ is on both sides)
                    second_order_predicted_printed(d, &u1, &u2, &t1, &t1dot, &cos_phi, &sin_phi, &varsigma)
                };
                // corrected: ξ₂ = u̇⁽²⁾ + ½u×u̇ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u×β₀ is the right side itself
                pred.extend(xi2.0);
                let xi = xi_exact(d, &model, &t, &u1, &u2, &tau, &e);
                let m = xi.sub(&xi1.scale(&e)).scale(&(e.like(1.0) / &(e.clone() * &e)));
                meas.extend(m.0);
            }
        }
        Ok(Comparison::vector(pred, meas))
    }
}

/// `small-psi/field-magnetic-frame` (sec-smallpsi, after smallpsi-m mag):
/// "in the magnetic frame, the magnetic field is [ε, 0, ς(1 + ε²/2)] + O(ε³)".
/// Compared with b = (sin ψ, 0, cos ψ) at ψ = asin ε and π − asin ε.
/// `corrected`: [ε, 0, ς(1 − ε²/2)] + O(ε³) (in fact O(ε⁴)).
pub struct FieldInMagneticFrame {
    /// Corrected sign.
    pub corrected: bool,
}

pub(super) static FIELD_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/field-magnetic-frame",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "in the magnetic frame, the field is [ε, 0, ς(1 + ε²/2)] + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static FIELDC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/field-magnetic-frame/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "in the magnetic frame, the field is [ε, 0, ς(1 − ε²/2)] + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/field-magnetic-frame"),
};

impl Measure for FieldInMagneticFrame {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let pr = Params::<R>::from_f64(pt.a, psi, sim.prec())?;
            let (e, varsigma) = (pr.sin_psi.clone(), pr.varsigma());
            pred.extend(field_in_magnetic_frame(&e, &varsigma, self.corrected));
            meas.extend(pr.b().0);
        }
        Ok(Comparison::vector(pred, meas))
    }
}
