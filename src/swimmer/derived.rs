//! The swimmer's derived data at any precision: M₂₂, P = M₂₂\[m×\], the
//! singular values and frames of P, ι, ζ and the 2×2 matrix A.
//!
//! # Conventions (the claims depend on them)
//!
//! * Components are in the body frame D. \[v×\] is the paper's (defcross).
//! * M = ½D⁻¹ + ½D⁻ᵀ when a drag matrix D is given (appendix B); a given
//!   mobility (6×6 or the 3×3 block M₂₂) is symmetrised the same way,
//!   M ↦ ½(M + Mᵀ). M₂₂ is the lower-right 3×3 block.
//! * m is normalised: β₀ = m/‖m‖.
//! * σ₁ ≥ σ₂ > 0 = σ₀ are the singular values of P; the paper's σ₂ is the
//!   smaller one.
//! * β₁ is the right singular vector of σ₁, with the sign that makes its
//!   component of largest magnitude positive (ties: the first such
//!   component); β₂ = β₀ × β₁, so (β₀, β₁, β₂) is right-handed.
//! * ηᵢ = Pβᵢ/σᵢ (i = 1, 2) and η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖. Then (η₀, η₁, η₂) is
//!   right-handed automatically: Pβ₁ × Pβ₂ = det(M₂₂) M₂₂⁻¹ (β₁ × β₂)·… ∝ η₀
//!   with a positive factor (checked by `swimmer/svd-frames`).
//! * ι ∈ \[0, π/2) and ζ ∈ \[0, 2π) from η₀ = cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂)
//!   (section 2.2): cos ι = β₀·η₀, sin ι sin ζ = β₁·η₀, −sin ι cos ζ = β₂·η₀.
//!   Flipping the sign convention of β₁ (and so of β₂) would shift ζ by π.
//! * A = \[\[−β₁·Pβ₂, β₁·Pβ₁\], \[−β₂·Pβ₂, β₂·Pβ₁\]\] exactly as printed in
//!   section 5.1. (It equals the compression of M₂₂ to the plane ⊥ m in the
//!   basis β₁, β₂, which is symmetric positive definite.)
//!
//! At MPFR precision the frames are computed exactly in the plane ⊥ m by one
//! Jacobi rotation of the 2×2 block of PᵀP, seeded by the f64 SVD of
//! nalgebra, which fixes the ordering and the signs.

use crate::linalg::{DenseMat, Mat2, Mat3, Vec3};
use crate::real::Real;

use super::{Decimal, MatrixKind};

/// Derived data of a swimmer at one precision.
#[derive(Clone, Debug, PartialEq)]
pub struct Derived<R> {
    /// Which matrix was given.
    pub kind: MatrixKind,
    /// The matrix as given in the file (D, M or M₂₂), at this precision.
    pub input: Option<DenseMat<R>>,
    /// The full symmetrised 6×6 mobility, when a 6×6 matrix was given.
    pub mobility: Option<DenseMat<R>>,
    /// Rotational mobility block M₂₂ (symmetrised).
    pub m22: Mat3<R>,
    /// Unit magnetic moment m = β₀.
    pub moment: Vec3<R>,
    /// P = M₂₂\[m×\].
    pub p: Mat3<R>,
    /// Larger non-zero singular value σ₁.
    pub sigma1: R,
    /// Smaller non-zero singular value σ₂.
    pub sigma2: R,
    /// Right singular vectors β₀ = m, β₁, β₂.
    pub beta: [Vec3<R>; 3],
    /// Left singular vectors η₀, η₁, η₂.
    pub eta: [Vec3<R>; 3],
    /// cos ι = β₀·η₀.
    pub cos_iota: R,
    /// sin ι ≥ 0.
    pub sin_iota: R,
    /// ι ∈ \[0, π/2).
    pub iota: R,
    /// ζ ∈ \[0, 2π).
    pub zeta: R,
    /// The 2×2 matrix A of section 5.1, as printed.
    pub a_matrix: Mat2<R>,
}

thread_local! {
    static PLANTED_P_ERROR: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

/// Runs `f` with every P computed by [`Derived::from_m22`] on this thread
/// multiplied by 1 + `rel`: a planted error in the non-rigorous derived data,
/// with which the tests show what depends on them (the integrators, the
/// candidate orbit of a proof) and what does not (the validated model of
/// `crate::validated::model`, computed from the decimals alone).
#[doc(hidden)]
pub fn with_planted_p_error<T>(rel: f64, f: impl FnOnce() -> T) -> T {
    let old = PLANTED_P_ERROR.with(|c| c.replace(rel));
    let out = f();
    PLANTED_P_ERROR.with(|c| c.set(old));
    out
}

/// Parses a decimal at precision `prec` (the text was validated on load).
fn dec<R: Real>(d: &Decimal, prec: u32) -> R {
    R::parse_decimal(&d.text, prec).unwrap_or_else(|| R::from_f64(d.value, prec))
}

impl<R: Real> Derived<R> {
    /// Computes everything at `prec` bits from the decimals as written in the
    /// swimmer file. `seed_beta1` (from the f64 SVD) fixes ordering and signs.
    pub fn compute(
        kind: MatrixKind,
        matrix: &[Vec<Decimal>],
        moment: &[Decimal; 3],
        seed_beta1: [f64; 3],
        prec: u32,
    ) -> Option<Self> {
        let half = R::from_f64(0.5, prec);
        let n = matrix.len();
        let raw = DenseMat::<R> {
            n,
            a: matrix.iter().flat_map(|row| row.iter().map(|d| dec::<R>(d, prec))).collect(),
        };
        let sym = |m: &DenseMat<R>| {
            let mut s = m.clone();
            for i in 0..m.n {
                for j in 0..m.n {
                    s.a[i * m.n + j] = (m.get(i, j).clone() + m.get(j, i)) * &half;
                }
            }
            s
        };
        let mobility = match kind {
            MatrixKind::Drag => Some(sym(&raw.inverse()?)),
            MatrixKind::Mobility => Some(sym(&raw)),
            MatrixKind::RotationalMobility => None,
        };
        let m22 = match &mobility {
            Some(m) => {
                let mut b = Mat3::<R>::zeros(prec);
                for i in 0..3 {
                    for j in 0..3 {
                        b.0[i][j] = m.get(3 + i, 3 + j).clone();
                    }
                }
                b
            }
            None => {
                let s = sym(&raw);
                let mut b = Mat3::<R>::zeros(prec);
                for i in 0..3 {
                    for j in 0..3 {
                        b.0[i][j] = s.get(i, j).clone();
                    }
                }
                b
            }
        };
        let m_raw = Vec3([dec::<R>(&moment[0], prec), dec::<R>(&moment[1], prec), dec::<R>(&moment[2], prec)]);
        let moment = robust_normalize(&m_raw)?;
        let mut d = Self::from_m22(mobility, m22, moment, seed_beta1)?;
        d.input = Some(raw);
        d.kind = kind;
        Some(d)
    }

    /// Derived data from M₂₂ and a unit moment.
    pub fn from_m22(mobility: Option<DenseMat<R>>, m22: Mat3<R>, moment: Vec3<R>, seed_beta1: [f64; 3]) -> Option<Self> {
        let prec = moment.prec();
        let zero = R::from_f64(0.0, prec);
        let mut p = m22.mul_mat(&moment.cross_matrix());
        let planted = PLANTED_P_ERROR.with(std::cell::Cell::get);
        if planted != 0.0 {
            let f = zero.like(1.0 + planted);
            for row in p.0.iter_mut() {
                for x in row.iter_mut() {
                    *x = x.clone() * &f;
                }
            }
        }
        let b0 = moment.clone();
        // plane ⊥ m, seeded by the f64 β₁
        let seed = Vec3::<R>::from_f64(seed_beta1, prec);
        let s1 = seed.axpy(&(-seed.dot(&b0)), &b0).normalize();
        let s2 = b0.cross(&s1);
        let g = p.transpose().mul_mat(&p);
        let g11 = s1.dot(&g.mul_vec(&s1));
        let g12 = s1.dot(&g.mul_vec(&s2));
        let g22 = s2.dot(&g.mul_vec(&s2));
        // one Jacobi rotation diagonalises the 2×2 block exactly
        let two = zero.like(2.0);
        let theta = (two.clone() * &g12).atan2(&(g11.clone() - &g22)) / &two;
        let (st, ct) = (theta.sin(), theta.cos());
        let b1 = s1.scale(&ct).axpy(&st, &s2);
        let b2 = b0.cross(&b1);
        let pb1 = p.mul_vec(&b1);
        let pb2 = p.mul_vec(&b2);
        let sigma1 = pb1.norm();
        let sigma2 = pb2.norm();
        if !(sigma1 > zero && sigma2 > zero) {
            return None;
        }
        let e1 = pb1.scale(&(zero.like(1.0) / &sigma1));
        let e2 = pb2.scale(&(zero.like(1.0) / &sigma2));
        // η₀ ∝ M₂₂⁻¹m is invariant under scaling M₂₂: invert M₂₂ / max|M₂₂ᵢⱼ|,
        // so that a block with entries of 10⁻¹⁰⁰ (determinant 10⁻³⁰⁰, below
        // f64's normal range) is inverted as accurately as one of order 1
        let scale = m22.max_abs();
        if !(scale > zero) {
            return None;
        }
        let m22inv = m22.scale(&(zero.like(1.0) / &scale)).inverse()?;
        let e0 = m22inv.mul_vec(&b0).normalize();
        let IotaZetaParts { cos_iota, sin_iota, sin_iota_sin_zeta, sin_iota_cos_zeta } =
            iota_zeta_parts(&[b0.clone(), b1.clone(), b2.clone()], &e0);
        let iota = sin_iota.atan2(&cos_iota);
        let mut zeta = sin_iota_sin_zeta.atan2(&sin_iota_cos_zeta);
        if zeta < zero {
            zeta += &(R::pi(prec) * &two);
        }
        let bp = |i: &Vec3<R>, j: &Vec3<R>| i.dot(&p.mul_vec(j));
        let a_matrix = Mat2([[-bp(&b1, &b2), bp(&b1, &b1)], [-bp(&b2, &b2), bp(&b2, &b1)]]);
        // nothing non-finite leaves here (the caller turns None into a typed error)
        let finite = [&b1, &b2, &e0, &e1, &e2].iter().all(|v| v.0.iter().all(Real::is_finite))
            && [&sigma1, &sigma2, &cos_iota, &sin_iota, &iota, &zeta].iter().all(|x| x.is_finite())
            && a_matrix.0.iter().flatten().all(Real::is_finite)
            && p.is_finite();
        if !finite {
            return None;
        }
        Some(Derived {
            kind: MatrixKind::RotationalMobility,
            input: None,
            mobility,
            m22,
            moment,
            p,
            sigma1,
            sigma2,
            beta: [b0, b1, b2],
            eta: [e0, e1, e2],
            cos_iota,
            sin_iota,
            iota,
            zeta,
            a_matrix,
        })
    }

    /// βᵢ·Pβⱼ.
    pub fn beta_p_beta(&self, i: usize, j: usize) -> R {
        self.beta[i].dot(&self.p.mul_vec(&self.beta[j]))
    }

    /// Slowest rate of the fast relaxation of B towards β₀ (section 3, inner
    /// layer): the linearisation of Ḃ = −(P B) × B at β₀ is −A on the plane
    /// ⊥ β₀, so the rate is the smaller eigenvalue of A.
    pub fn relaxation_rate(&self) -> R {
        let tr = self.a_matrix.trace();
        let det = self.a_matrix.det();
        let disc = (tr.sqr() - &(det * &tr.like(4.0))).max_of(tr.zero_like());
        (tr - &disc.sqrt()) / &self.sigma1.like(2.0)
    }

    /// The matrix B = \[β₀ β₁ β₂\] whose columns are the right singular frame.
    pub fn beta_matrix(&self) -> Mat3<R> {
        Mat3::from_cols(&self.beta[0], &self.beta[1], &self.beta[2])
    }
}

/// Where η₀ lies in the β frame (section 2.2), from η₀ = cos ι β₀ +
/// sin ι (sin ζ β₁ − cos ζ β₂): cos ι = β₀·η₀, sin ι sin ζ = β₁·η₀,
/// sin ι cos ζ = −β₂·η₀ and sin ι = √((β₁·η₀)² + (β₂·η₀)²) ≥ 0; then
/// ι = atan2(sin ι, cos ι) and ζ = atan2(sin ι sin ζ, sin ι cos ζ). The exact
/// proofs take ι and ζ of the generic swimmer from this function too.
pub struct IotaZetaParts<R> {
    /// cos ι = β₀·η₀.
    pub cos_iota: R,
    /// sin ι ≥ 0.
    pub sin_iota: R,
    /// sin ι sin ζ = β₁·η₀.
    pub sin_iota_sin_zeta: R,
    /// sin ι cos ζ = −β₂·η₀.
    pub sin_iota_cos_zeta: R,
}

/// The parts of ι and ζ from the β frame and η₀ (see [`IotaZetaParts`]).
pub fn iota_zeta_parts<R: Real>(beta: &[Vec3<R>; 3], eta0: &Vec3<R>) -> IotaZetaParts<R> {
    let cos_iota = beta[0].dot(eta0);
    let sz = beta[1].dot(eta0);
    let mcz = beta[2].dot(eta0);
    let sin_iota = (sz.sqr() + mcz.sqr()).sqrt();
    IotaZetaParts { cos_iota, sin_iota, sin_iota_sin_zeta: sz, sin_iota_cos_zeta: -mcz }
}

/// v/‖v‖, scaling by the largest component first so that 10⁻³⁰⁰ and 10³⁰⁰
/// survive; `None` for a zero or non-finite vector.
pub fn robust_normalize<R: Real>(v: &Vec3<R>) -> Option<Vec3<R>> {
    if !v.is_finite() {
        return None;
    }
    let m = v.max_abs();
    if m == m.zero_like() {
        return None;
    }
    let w = v.scale(&(m.like(1.0) / &m));
    let n = w.norm();
    if !n.is_finite() || n == n.zero_like() {
        return None;
    }
    Some(w.scale(&(n.like(1.0) / &n)))
}
