//! `small-psi/det-identity`: det(a²I + A²) = (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴.

use super::*;

/// `small-psi/det-identity` (sec-smallpsi): det(a²I + A²) =
/// (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴, by identity testing at the working
/// precision (256 bits) on the swimmer and on [`IDENTITY_SWIMMERS`] fixed
/// random swimmers, at a = 10⁻³, 1, 10². Also compared, as the steps behind
/// it: A − Aᵀ = 0 and det A − σ₁σ₂ cos ι = 0 (A is the compression of M₂₂ to
/// span(β₁, β₂), so symmetric, with det A = det M₂₂ (β₀·M₂₂⁻¹β₀)).
pub struct DetIdentity;

/// Number of random swimmers of the identity claims.
pub const IDENTITY_SWIMMERS: usize = 4;

pub(super) static DET_INFO: ClaimInfo = ClaimInfo {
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
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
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
        Ok(Comparison::vector(pred, meas).with_note(format!(
            "per swimmer (this one and {IDENTITY_SWIMMERS} random): det(a²I+A²) vs (σ₁σ₂cos ι)² + a² tr A² + a⁴; A₁₂ − A₂₁ vs 0; det A vs σ₁σ₂ cos ι"
        )))
    }
}

/// a > 0, finite.
fn a_positive(_sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    if pt.a > 0.0 && pt.a.is_finite() { Ok(()) } else { Err(OutOfRegime::ANotPositive) }
}

impl DetIdentity {
    /// The claim's row: at a = 10⁻³, 1, 10², at 256 bits.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|_, _| [1e-3, 1.0, 1e2].iter().map(|&a| Point::new(a, 0.1)).collect());
        Row::new(&DET_INFO, Regime::Custom(a_positive), Param::A, design, Rungs::new(Rung::Mpfr256, Rung::Mpfr256), self).boxed()
    }
}
