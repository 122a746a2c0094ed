//! The generic swimmer as symbols.
//!
//! Every swimmer is, in its β frame (β₀ = m, β₁, β₂ as the coordinate axes),
//! a rotation H = [η₀ η₁ η₂] and two singular values: P = H diag(0, σ₁, σ₂).
//! P = M₂₂[m×] with M₂₂ symmetric forces one relation: the columns
//! M₂₂e₂ = Pe₁ = σ₁η₁ and M₂₂e₁ = −Pe₂ = −σ₂η₂ must satisfy
//! e₁·M₂₂e₂ = e₂·M₂₂e₁, i.e. σ₁H₁₁ = −σ₂H₂₂. H is the Cayley rotation of
//! (x, y, z) (the unit quaternion (1, x, y, z)/√(1 + x² + y² + z²)), which
//! covers every rotation but the half-turns, so the relation is solved for
//! σ₂ = −σ₁H₁₁/H₂₂: a rational function of σ₁, x, y, z. M₂₂e₀ =
//! (μ, −σ₂H₀₂, σ₁H₀₁) with μ free (P does not depend on it; positive
//! definiteness asks μ large enough). An identity in σ₁, x, y, z (and a, ψ)
//! is then an identity for every swimmer: the parametrisation reaches every
//! swimmer whose H is not a half-turn, and both sides are continuous.
//!
//! cos ι = β₀·η₀ = H₀₀, sin ι sin ζ = H₁₀, −sin ι cos ζ = H₂₀ (section 2.2,
//! by `swimmer::derived::iota_zeta_parts`, the function the numeric swimmer
//! uses); sin ι = √(H₁₀² + H₂₀²) is a registered square root, and ι, ζ are
//! registered angles (`sym::register_angle`) with cos ι, sin ι and
//! cos ζ = −H₂₀/sin ι, sin ζ = H₁₀/sin ι, so that every formula written
//! with sin, cos of ι, ζ and of integer combinations with φ, ψ runs exactly.
//! ζ needs sin ι ≠ 0 (η₀ ≠ β₀), a hypothesis of every step that uses it.

use rug::Rational;

use super::poly::Var;
use super::sym::{Sym, register_angle};
use crate::dynamics::Params;
use crate::linalg::{Mat2, Mat3, Vec3};
use crate::swimmer::derived::iota_zeta_parts;
use crate::swimmer::{Derived, MatrixKind};

fn v(x: Var) -> Sym {
    Sym::var(x)
}

/// The Cayley rotation of (x, y, z): the rotation of the quaternion
/// (1, x, y, z), entries quadratic over 1 + x² + y² + z² (the paper's
/// Q(q) of the quaternion form with q₄ = 1).
pub fn cayley(x: &Sym, y: &Sym, z: &Sym) -> Mat3<Sym> {
    let one = Sym::int(1);
    let two = Sym::int(2);
    let (xx, yy, zz) = (x.clone() * x, y.clone() * y, z.clone() * z);
    let n = one.clone() + &xx + &yy + &zz;
    let q = [
        [one.clone() + &xx - &yy - &zz, two.clone() * &(x.clone() * y - z), two.clone() * &(x.clone() * z + y)],
        [two.clone() * &(x.clone() * y + z), one.clone() - &xx + &yy - &zz, two.clone() * &(y.clone() * z - x)],
        [two.clone() * &(x.clone() * z - y), two.clone() * &(y.clone() * z + x), one - &xx - &yy + &zz],
    ];
    let inv = Sym::int(1) / &n;
    Mat3(q.map(|row| row.map(|e| e * &inv)))
}

/// The η frame of the generic swimmer: the Cayley rotation of (x, y, z).
pub fn eta_frame() -> Mat3<Sym> {
    cayley(&v(Var::X), &v(Var::Y), &v(Var::Z))
}

/// A generic rotation in the variables (p, q, r) (for frames c, f and β of
/// statements about any frame).
pub fn generic_frame() -> Mat3<Sym> {
    cayley(&v(Var::P), &v(Var::Q), &v(Var::R))
}

/// σ₂ = −σ₁H₁₁/H₂₂ (the symmetry of M₂₂).
pub fn sigma2() -> Sym {
    let h = eta_frame();
    -(v(Var::SIGMA1) * &h.0[1][1] / &h.0[2][2])
}

/// The generic swimmer's derived data, with the same fields and conventions
/// as [`Derived`] (`iota` and `zeta` are the registered angles ι, ζ).
pub fn generic() -> Derived<Sym> {
    let h = eta_frame();
    let s1 = v(Var::SIGMA1);
    let s2 = sigma2();
    let zero = Sym::int(0);
    let eta = [h.col(0), h.col(1), h.col(2)];
    let beta = [Vec3::basis(0, 0), Vec3::basis(1, 0), Vec3::basis(2, 0)];
    let p = Mat3::from_cols(&Vec3([zero.clone(), zero.clone(), zero.clone()]), &eta[1].scale(&s1), &eta[2].scale(&s2));
    let m22 = {
        let c2 = eta[1].scale(&s1);
        let c1 = eta[2].scale(&(-s2.clone()));
        let c0 = Vec3([v(Var::MU), c1.0[0].clone(), c2.0[0].clone()]);
        Mat3::from_cols(&c0, &c1, &c2)
    };
    let parts = iota_zeta_parts(&beta, &eta[0]);
    let (cos_iota, sin_iota) = (parts.cos_iota.clone(), parts.sin_iota.clone());
    register_angle(Var::IOTA, cos_iota.clone(), sin_iota.clone());
    let inv = Sym::int(1) / &sin_iota;
    register_angle(Var::ZETA, parts.sin_iota_cos_zeta * &inv, parts.sin_iota_sin_zeta * &inv);
    let bp = |i: usize, j: usize| beta[i].dot(&p.mul_vec(&beta[j]));
    let a_matrix = Mat2([[-bp(1, 2), bp(1, 1)], [-bp(2, 2), bp(2, 1)]]);
    Derived {
        kind: MatrixKind::RotationalMobility,
        input: None,
        mobility: None,
        m22,
        moment: beta[0].clone(),
        p,
        sigma1: s1,
        sigma2: s2,
        beta,
        eta,
        cos_iota,
        sin_iota,
        iota: v(Var::IOTA),
        zeta: v(Var::ZETA),
        a_matrix,
    }
}

/// (a, ψ) as symbols: a, ψ, sin ψ = sψ, cos ψ = cψ (sψ² = 1 − cψ²).
pub fn params() -> Params<Sym> {
    Params { a: v(Var::A), psi: v(Var::PSI), sin_psi: v(Var::S_PSI), cos_psi: v(Var::C_PSI) }
}

/// σ₂ of the generic swimmer at a rational point (`None` where undefined).
pub fn sigma2_at(pt: &[Rational; super::poly::NV]) -> Option<Rational> {
    sigma2().eval(pt)
}

/// A rational swimmer from a rational point (σ₁, x, y, z, μ): its M₂₂ (m = e₁
/// in the β frame), for counterexamples. `None` if σ₂ or M₂₂ is not defined,
/// σ₂ ≤ 0, σ₁ < σ₂, cos ι ≤ 0 or M₂₂ is not positive definite.
pub fn rational_swimmer(s1: &Rational, x: &Rational, y: &Rational, z: &Rational, mu: &Rational) -> Option<[[Rational; 3]; 3]> {
    let pt = super::sym::rational_point(
        &[(Var::SIGMA1, s1.clone()), (Var::X, x.clone()), (Var::Y, y.clone()), (Var::Z, z.clone()), (Var::MU, mu.clone())],
        1,
        [Rational::new(), Rational::new(), Rational::new()],
    );
    let d = generic();
    let s2 = d.sigma2.eval(&pt)?;
    if s2 <= 0 || *s1 < s2 || d.cos_iota.eval(&pt)? <= 0 {
        return None;
    }
    let mut m: [[Rational; 3]; 3] = Default::default();
    for (i, row) in m.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = d.m22.0[i][j].eval(&pt)?;
        }
    }
    let m2 = Rational::from(&m[0][0] * &m[1][1]) - Rational::from(&m[0][1] * &m[1][0]);
    let det = (&m[0][0] * (Rational::from(&m[1][1] * &m[2][2]) - Rational::from(&m[1][2] * &m[2][1])))
        - (&m[0][1] * (Rational::from(&m[1][0] * &m[2][2]) - Rational::from(&m[1][2] * &m[2][0])))
        + (&m[0][2] * (Rational::from(&m[1][0] * &m[2][1]) - Rational::from(&m[1][1] * &m[2][0])));
    (m[0][0] > 0 && m2 > 0 && det > 0).then_some(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::sym::reset;

    #[test]
    fn cayley_is_a_rotation() {
        reset();
        let h = eta_frame();
        let i = h.transpose().mul_mat(&h);
        for r in 0..3 {
            for c in 0..3 {
                assert_eq!(i.0[r][c], Sym::int(i64::from(r == c)));
            }
        }
        assert_eq!(h.det(), Sym::int(1));
    }

    #[test]
    fn generic_swimmer_is_consistent() {
        reset();
        let d = generic();
        // M₂₂ symmetric and M₂₂[m×] = P
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(d.m22.0[i][j], d.m22.0[j][i], "M22 symmetric at {i}{j}");
            }
        }
        let p = d.m22.mul_mat(&d.moment.cross_matrix());
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(p.0[i][j], d.p.0[i][j]);
            }
        }
        // A is symmetric (the compression of M₂₂)
        assert_eq!(d.a_matrix.0[0][1], d.a_matrix.0[1][0]);
        // a rational swimmer exists
        let q = |n: i64, dd: i64| Rational::from((n, dd));
        assert!(rational_swimmer(&q(1, 1), &q(1, 2), &q(1, 10), &q(1, 1), &q(10, 1)).is_some());
    }
}
