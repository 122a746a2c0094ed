//! Random swimmers built valid by construction (no rejection), for property
//! tests: the proptest strategies and the quickcheck `Arbitrary` impl wrap
//! [`RandomSpec::build`].
//!
//! In the frame (β₀ = m, b₁, b₂) of a random rotation F, the rotational
//! mobility is
//!
//! M₂₂ = F \[\[m₀₀, vᵀ\], \[v, A′\]\] Fᵀ, A′ = R(θ) diag(α₁, α₂) R(θ)ᵀ,
//!
//! with m₀₀ = vᵀA′⁻¹v + δ (so M₂₂ is positive definite by the Schur
//! complement). The non-zero singular values of P = M₂₂\[m×\] are the square
//! roots of the eigenvalues of A′² + v vᵀ, which lie in \[αᵢ², αᵢ² + ‖v‖²\].
//!
//! # Margins (guaranteed by the ranges below)
//! * α₂ ∈ \[0.05, 0.5\], α₁ = α₂(1.2 + r), r ∈ \[0, 3\], ‖v‖ ≤ 0.3 α₂, so
//!   σ₂ ≥ 0.05 and σ₁/σ₂ ≥ √(1.44/1.09) > 1.149: the relative gap
//!   (σ₁ − σ₂)/σ₁ exceeds 0.12, far above [`crate::tolerances::MIN_SINGULAR_GAP`];
//! * δ ∈ \[0.05, 2\]: the condition number of M₂₂ is below ~10³.

use super::{Decimal, MatrixKind, Swimmer};
use crate::error::SwimmerError;
use crate::linalg::{Mat3, Vec3};

/// Parameters of a random swimmer; every field's range is documented and
/// enforced by clamping in [`RandomSpec::build`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomSpec {
    /// Rotation vector of the frame F (any; |·| ≤ π is enough).
    pub frame: [f64; 3],
    /// α₂ ∈ \[0.05, 0.5\].
    pub alpha2: f64,
    /// r ∈ \[0, 3\]: α₁ = α₂(1.2 + r).
    pub ratio: f64,
    /// θ ∈ \[0, π): orientation of A′'s eigenvectors in the plane ⊥ m.
    pub theta: f64,
    /// v/α₂, components in \[−0.21, 0.21\] (so ‖v‖ ≤ 0.3 α₂).
    pub v: [f64; 2],
    /// δ ∈ \[0.05, 2\].
    pub delta: f64,
}

impl RandomSpec {
    /// The rotational mobility block and the unit moment.
    pub fn matrices(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        let a2 = self.alpha2.clamp(0.05, 0.5);
        let a1 = a2 * (1.2 + self.ratio.clamp(0.0, 3.0));
        let (s, c) = self.theta.sin_cos();
        // A′ = R diag(a1, a2) Rᵀ
        let ap = [[a1 * c * c + a2 * s * s, (a1 - a2) * c * s], [(a1 - a2) * c * s, a1 * s * s + a2 * c * c]];
        let v = [self.v[0].clamp(-0.21, 0.21) * a2, self.v[1].clamp(-0.21, 0.21) * a2];
        let det = ap[0][0] * ap[1][1] - ap[0][1] * ap[1][0];
        let inv = [[ap[1][1] / det, -ap[0][1] / det], [-ap[1][0] / det, ap[0][0] / det]];
        let q = v[0] * (inv[0][0] * v[0] + inv[0][1] * v[1]) + v[1] * (inv[1][0] * v[0] + inv[1][1] * v[1]);
        let m00 = q + self.delta.clamp(0.05, 2.0);
        let local = Mat3([[m00, v[0], v[1]], [v[0], ap[0][0], ap[0][1]], [v[1], ap[1][0], ap[1][1]]]);
        let f = Mat3::exp_so3(&Vec3(self.frame));
        let m = f.mul_mat(&local).mul_mat(&f.transpose());
        // exact symmetry
        let mut out = m.0;
        for i in 0..3 {
            for j in 0..i {
                let avg = 0.5 * (out[i][j] + out[j][i]);
                out[i][j] = avg;
                out[j][i] = avg;
            }
        }
        (out, f.col(0).0)
    }

    /// The swimmer (given by its rotational mobility block).
    pub fn build(&self) -> Result<Swimmer, SwimmerError> {
        let (m, moment) = self.matrices();
        Swimmer::new(
            "random",
            &format!("random swimmer {self:?}"),
            Some("magswim::swimmer::random".into()),
            None,
            MatrixKind::RotationalMobility,
            m.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect(),
            moment.map(Decimal::from_f64),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_corners_of_the_ranges_are_valid_with_the_stated_margins() {
        for alpha2 in [0.05, 0.5] {
            for ratio in [0.0, 3.0] {
                for v in [[0.21, 0.21], [-0.21, 0.0], [0.0, 0.0]] {
                    for delta in [0.05, 2.0] {
                        let spec = RandomSpec { frame: [0.3, -2.0, 1.0], alpha2, ratio, theta: 1.0, v, delta };
                        let s = spec.build().unwrap();
                        assert!(s.d.sigma2 >= 0.05 * (1.0 - 1e-12), "{spec:?}: σ₂ = {}", s.d.sigma2);
                        assert!(s.d.sigma1 / s.d.sigma2 > 1.149, "{spec:?}");
                    }
                }
            }
        }
    }
}
