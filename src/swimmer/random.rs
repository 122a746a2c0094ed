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
//! * δ ∈ \[0.05, 2\]: M₂₂ = F Cᵀ diag(δ, A′) C Fᵀ with C = \[\[1, 0\], \[A′⁻¹v, I\]\]
//!   and ‖A′⁻¹v‖ ≤ 0.3, so its eigenvalues lie in
//!   \[0.7²·min(δ, α₂), 1.3²·max(δ, α₁)\] ⊂ \[0.0245, 3.55\] and its condition
//!   number is below [`MAX_CONDITION`] = (1.3/0.7)²·2.1/0.05 ≈ 145.
//!
//! The module also holds the crate's small deterministic random source
//! ([`SplitMix64`]) and uniform random rotations ([`SplitMix64::rotation`]),
//! used by the SO(3) claims and the long-time campaign so that their output
//! does not depend on a thread count or a library version. With the
//! `quickcheck` feature (on by default), [`quick`] implements
//! `quickcheck::Arbitrary` for random swimmers and for (swimmer, a, ψ) in
//! each regime.

#[cfg(feature = "quickcheck")]
pub mod quick;

use super::{Decimal, MatrixKind, Swimmer};
use crate::error::SwimmerError;
use crate::linalg::{Mat3, Vec3};

/// Bound on the condition number of M₂₂ over the ranges of [`RandomSpec`]
/// (module docs).
pub const MAX_CONDITION: f64 = 145.0;
/// Lower bound on σ₂ over the ranges of [`RandomSpec`].
pub const MIN_SIGMA2: f64 = 0.05;
/// Lower bound on σ₁/σ₂: 1.2/√1.09.
pub const MIN_SIGMA_RATIO: f64 = 1.149;
/// Upper bound on σ₁: √(2.1² + (0.3·0.5)²) (α₁ ≤ 0.5·4.2, ‖v‖ ≤ 0.15).
pub const MAX_SIGMA1: f64 = 2.106;

/// SplitMix64 (Steele, Lea & Flood 2014; the seeding generator of
/// xoshiro): a tiny, fast, well-mixed 64-bit generator. Deterministic and
/// dependency-free, so campaign output is reproducible bit for bit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// From a seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    /// A generator for stream (i, j) of `seed`: independent of the order in
    /// which streams are drawn (so of the thread count).
    pub fn stream(seed: u64, i: u64, j: u64) -> Self {
        let mut g = SplitMix64(seed ^ 0x6a09_e667_f3bc_c909);
        let a = g.next_u64() ^ i.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        let mut g = SplitMix64(a);
        let b = g.next_u64() ^ j.wrapping_mul(0xbf58_476d_1ce4_e5b9);
        SplitMix64(b)
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in \[0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in \[lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    /// A unit quaternion (q₁, q₂, q₃, q₄), q₄ scalar, uniform on S³
    /// (Shoemake, Graphics Gems III, 1992): with u₁, u₂, u₃ uniform in
    /// \[0, 1), (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃).
    pub fn quaternion(&mut self) -> [f64; 4] {
        let (u1, u2, u3) = (self.next_f64(), self.next_f64(), self.next_f64());
        let tau = std::f64::consts::TAU;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        [a * (tau * u2).sin(), a * (tau * u2).cos(), b * (tau * u3).sin(), b * (tau * u3).cos()]
    }
    /// A rotation uniform (Haar) on SO(3): the image of [`Self::quaternion`].
    pub fn rotation(&mut self) -> [[f64; 3]; 3] {
        crate::dynamics::quat_to_rotation(&self.quaternion()).0
    }
}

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

/// Parameters of a random swimmer given by its invariants: σ₂, σ₁/σ₂, ι and
/// ζ are exactly those of the built swimmer (up to ζ ↦ ζ + π, see below),
/// so the family covers the whole range of ι up to [`MAX_IOTA`] (the paper's
/// helix has ι = 1.128), where [`RandomSpec`] has ι ≤ atan 0.3 = 0.29.
///
/// # Construction
/// In the frame F = \[β₀ β₁ β₂\] (β₀ = m), write M₂₂ = \[\[m₀₀, vᵀ\], \[v, A\]\].
/// Then P β₁ = M₂₂β₂ and P β₂ = −M₂₂β₁, so the right singular vectors of P
/// are β₁, β₂ with singular values σ₁, σ₂ iff A² + vvᵀ = diag(σ₂², σ₁²); and
/// M₂₂⁻¹β₀ ∝ (1, −A⁻¹v), so ι and ζ fix w = A⁻¹v = tan ι (−sin ζ, cos ζ).
/// With S = diag(σ₂, σ₁) and K = (I + wwᵀ)^½ the condition is
/// A K² A = S², whose symmetric positive definite solution is unique:
/// A = K⁻¹R(φ)S with tan φ = g₀₁(σ₁ − σ₂)/(σ₁g₀₀ + σ₂g₁₁), G = K⁻¹ (the
/// sign fixed by tr A > 0). Finally m₀₀ = vᵀA⁻¹v + δ.
///
/// # Margins (exact)
/// σ₂ ∈ \[0.05, 0.5\]; σ₁/σ₂ ∈ \[1.2, 4.2\] (relative gap ≥ 1/6); ι ∈ \[0, 1.2\];
/// δ ∈ \[0.05, 2\]. M₂₂ = Cᵀ diag(δ, A) C with C = \[\[1, 0\], \[w, I\]\]; the
/// eigenvalues of A lie in \[σ₂ cos ι, σ₁\] and those of CᵀC in
/// \[1/λ, λ\], λ = (2 + t² + t√(4 + t²))/2, t = tan ι, so
/// κ(M₂₂) ≤ max(δ, σ₁)/min(δ, σ₂ cos ι) · λ² ≤ 116·72.6 < [`MAX_CONDITION_WIDE`].
///
/// The derived data fix the sign of β₁ by their own convention (largest
/// component positive): when that flips F e₂, β₂ flips too and ζ becomes
/// ζ + π (mod 2π); σ₁, σ₂ and ι are unaffected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InvariantSpec {
    /// Rotation vector of the frame F = \[β₀ β₁ β₂\] (m = F e₁).
    pub frame: [f64; 3],
    /// σ₂ ∈ \[0.05, 0.5\].
    pub sigma2: f64,
    /// r ∈ \[0, 3\]: σ₁ = σ₂(1.2 + r).
    pub ratio: f64,
    /// ι ∈ \[0, 1.2\].
    pub iota: f64,
    /// ζ ∈ \[0, 2π).
    pub zeta: f64,
    /// δ ∈ \[0.05, 2\] (the Schur complement of the moment's direction).
    pub delta: f64,
}

/// The stream index of [`InvariantSpec::nth`] (distinct from the campaign's
/// grid-point streams, which count from 0).
pub const SURVEY_STREAM: u64 = 0x5356_5259;

/// Largest ι of [`InvariantSpec`].
pub const MAX_IOTA: f64 = 1.2;
/// Bound on κ(M₂₂) over the ranges of [`InvariantSpec`].
pub const MAX_CONDITION_WIDE: f64 = 8.5e3;

impl InvariantSpec {
    /// σ₁, σ₂ after clamping to the ranges.
    pub fn sigmas(&self) -> (f64, f64) {
        let s2 = self.sigma2.clamp(0.05, 0.5);
        (s2 * (1.2 + self.ratio.clamp(0.0, 3.0)), s2)
    }

    /// The rotational mobility block and the unit moment.
    pub fn matrices(&self) -> ([[f64; 3]; 3], [f64; 3]) {
        let (s1, s2) = self.sigmas();
        let iota = self.iota.clamp(0.0, MAX_IOTA);
        let zeta = self.zeta;
        let delta = self.delta.clamp(0.05, 2.0);
        let t = iota.tan();
        let w = [-t * zeta.sin(), t * zeta.cos()];
        // G = K⁻¹ = I + (cos ι − 1) ŵŵᵀ (K = I + (√(1+t²) − 1) ŵŵᵀ)
        let (wh, c) = if t > 0.0 { ([w[0] / t, w[1] / t], iota.cos()) } else { ([1.0, 0.0], 1.0) };
        let g = [
            [1.0 + (c - 1.0) * wh[0] * wh[0], (c - 1.0) * wh[0] * wh[1]],
            [(c - 1.0) * wh[0] * wh[1], 1.0 + (c - 1.0) * wh[1] * wh[1]],
        ];
        let phi = (g[0][1] * (s1 - s2)).atan2(s1 * g[0][0] + s2 * g[1][1]);
        let (sp, cp) = phi.sin_cos();
        let rot = [[cp, -sp], [sp, cp]];
        let sd = [s2, s1];
        let mut a = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                a[i][j] = (g[i][0] * rot[0][j] + g[i][1] * rot[1][j]) * sd[j];
            }
        }
        if a[0][0] + a[1][1] < 0.0 {
            a = a.map(|r| r.map(|x| -x));
        }
        let sym = 0.5 * (a[0][1] + a[1][0]);
        a[0][1] = sym;
        a[1][0] = sym;
        let v = [a[0][0] * w[0] + a[0][1] * w[1], a[1][0] * w[0] + a[1][1] * w[1]];
        let m00 = v[0] * w[0] + v[1] * w[1] + delta;
        let local = Mat3([[m00, v[0], v[1]], [v[0], a[0][0], a[0][1]], [v[1], a[1][0], a[1][1]]]);
        let f = Mat3::exp_so3(&Vec3(self.frame));
        let m = f.mul_mat(&local).mul_mat(&f.transpose());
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

    /// A draw uniform over the ranges of the fields (the ranges of the
    /// quickcheck generator): frame components in \[−1.8, 1.8\], σ₂, r, ι, ζ
    /// and δ uniform in their ranges, in that order from `g`.
    pub fn draw(g: &mut SplitMix64) -> Self {
        let frame = [g.uniform(-1.8, 1.8), g.uniform(-1.8, 1.8), g.uniform(-1.8, 1.8)];
        let sigma2 = g.uniform(0.05, 0.5);
        let ratio = g.uniform(0.0, 3.0);
        let iota = g.uniform(0.0, MAX_IOTA);
        let zeta = g.uniform(0.0, std::f64::consts::TAU);
        let delta = g.uniform(0.05, 2.0);
        InvariantSpec { frame, sigma2, ratio, iota, zeta, delta }
    }

    /// Swimmer `j` of the family seeded by `seed`: a draw from the stream
    /// (seed, [`SURVEY_STREAM`], j), so it depends on (seed, j) only, not on
    /// which other swimmers are drawn or in which order.
    pub fn nth(seed: u64, j: u64) -> Self {
        Self::draw(&mut SplitMix64::stream(seed, SURVEY_STREAM, j))
    }

    /// The swimmer (given by its rotational mobility block).
    pub fn build(&self) -> Result<Swimmer, SwimmerError> {
        let (m, moment) = self.matrices();
        Swimmer::new(
            "random",
            &format!("random swimmer {self:?}"),
            Some("magswim::swimmer::random::InvariantSpec".into()),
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
                        assert!(s.d.sigma1 / s.d.sigma2 > MIN_SIGMA_RATIO, "{spec:?}");
                        assert!(s.d.sigma1 <= MAX_SIGMA1, "{spec:?}");
                        let eig = nalgebra::SymmetricEigen::new(crate::linalg::na::mat3(&s.d.m22)).eigenvalues;
                        let cond = eig.max() / eig.min();
                        assert!(cond <= MAX_CONDITION, "{spec:?}: condition {cond}");
                    }
                }
            }
        }
    }

    #[test]
    fn invariant_spec_has_the_invariants_it_asks_for() {
        for sigma2 in [0.05, 0.5] {
            for ratio in [0.0, 3.0] {
                for iota in [0.0, 0.3, MAX_IOTA] {
                    for zeta in [0.0, 1.0, 4.0] {
                        for delta in [0.05, 2.0] {
                            let spec = InvariantSpec { frame: [0.3, -2.0, 1.0], sigma2, ratio, iota, zeta, delta };
                            let s = spec.build().unwrap();
                            let (s1, s2) = spec.sigmas();
                            assert!((s.d.sigma1 - s1).abs() < 1e-12 * s1 / s2 && (s.d.sigma2 - s2).abs() < 1e-12, "{spec:?}");
                            assert!((s.d.iota - iota).abs() < 1e-11, "{spec:?}: ι = {}", s.d.iota);
                            if iota > 0.0 {
                                let dz = (s.d.zeta - zeta).rem_euclid(std::f64::consts::PI);
                                assert!(dz.min(std::f64::consts::PI - dz) < 1e-10, "{spec:?}: ζ = {}", s.d.zeta);
                            }
                            let eig = nalgebra::SymmetricEigen::new(crate::linalg::na::mat3(&s.d.m22)).eigenvalues;
                            assert!(eig.max() / eig.min() <= MAX_CONDITION_WIDE, "{spec:?}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn splitmix_is_reproducible_and_streams_differ() {
        let mut a = SplitMix64::new(7);
        let mut b = SplitMix64::new(7);
        assert_eq!(a.next_u64(), b.next_u64());
        let x = SplitMix64::stream(1, 2, 3).next_u64();
        assert_eq!(x, SplitMix64::stream(1, 2, 3).next_u64());
        assert_ne!(x, SplitMix64::stream(1, 3, 2).next_u64());
        // the first output of SplitMix64 seeded with 0 (reference value)
        assert_eq!(SplitMix64::new(0).next_u64(), 0xe220_a839_7b1d_cdaf);
    }

    #[test]
    fn random_rotations_are_rotations_and_look_uniform() {
        let mut g = SplitMix64::new(42);
        let n = 20_000;
        // for Haar measure, E[tr R] = 0 and E[R₃₃] = 0, E[R₃₃²] = 1/3
        let (mut tr, mut r33, mut r33sq) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let r = Mat3(g.rotation());
            assert!(r.orthogonality_defect() < 1e-14 && (r.det() - 1.0).abs() < 1e-14);
            tr += r.0[0][0] + r.0[1][1] + r.0[2][2];
            r33 += r.0[2][2];
            r33sq += r.0[2][2] * r.0[2][2];
        }
        let nf = n as f64;
        // standard errors: tr has variance 1, R₃₃ variance 1/3, R₃₃² variance 4/45
        assert!((tr / nf).abs() < 5.0 / nf.sqrt(), "mean trace {}", tr / nf);
        assert!((r33 / nf).abs() < 5.0 * (1.0f64 / 3.0).sqrt() / nf.sqrt());
        assert!((r33sq / nf - 1.0 / 3.0).abs() < 5.0 * (4.0f64 / 45.0).sqrt() / nf.sqrt());
    }
}
