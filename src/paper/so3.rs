//! Appendix A: second-order expansions of a curve R(ε) on SO(3).
//!
//! With $[u\times] = R' R^{T}$ and $u = u^{(1)} + 2\varepsilon u^{(2)} + O(\varepsilon^2)$, the appendix
//! expands $R(\varepsilon)$ about $R^{(0)} = R(0)$ in a frame form (app-exp SO3) and a
//! matrix form (R ex 1st order, ex 2nd order); [`Variant`] names them and
//! [`expansion`] evaluates each.

use crate::linalg::{Mat3, Vec3};
use crate::real::Real;

/// Which form of the expansion is compared with R(ε).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// The frame form as printed (app-exp SO3):
    /// eᵢ⁽⁰⁾ + ε u⁽¹⁾×eᵢ⁽⁰⁾ + ε²(u⁽²⁾×eᵢ⁽⁰⁾ + ½u⁽¹⁾×(u⁽¹⁾×eᵢ⁽⁰⁾)).
    FrameForm,
    /// The matrix form as printed: R⁽⁰⁾ + ε\[u⁽¹⁾×\]R⁽⁰⁾ + ε²\[u⁽²⁾×\]R⁽⁰⁾.
    MatrixFormPrinted,
    /// The matrix form with the dropped term:
    /// R⁽⁰⁾ + ε\[u⁽¹⁾×\]R⁽⁰⁾ + ε²(\[u⁽²⁾×\] + ½\[u⁽¹⁾×\]²)R⁽⁰⁾.
    MatrixFormCorrected,
}

/// The expansion of `variant` at ε, from R⁽⁰⁾ and u⁽¹⁾, u⁽²⁾:
/// - frame form (app-exp SO3), printed:
///   eᵢ = eᵢ⁽⁰⁾ + ε u⁽¹⁾×eᵢ⁽⁰⁾ + ε²(u⁽²⁾×eᵢ⁽⁰⁾ + ½u⁽¹⁾×(u⁽¹⁾×eᵢ⁽⁰⁾)), eᵢ⁽⁰⁾ the columns of R⁽⁰⁾;
/// - matrix form, printed: R⁽⁰⁾ + ε[u⁽¹⁾×]R⁽⁰⁾ + ε²[u⁽²⁾×]R⁽⁰⁾;
/// - matrix form, corrected: R⁽⁰⁾ + ε[u⁽¹⁾×]R⁽⁰⁾ + ε²([u⁽²⁾×] + ½[u⁽¹⁾×]²)R⁽⁰⁾.
pub fn expansion<R: Real>(variant: Variant, r0: &Mat3<R>, u1: &Vec3<R>, u2: &Vec3<R>, eps: &R) -> Mat3<R> {
    let e2 = eps.sqr();
    let half = eps.like(0.5);
    match variant {
        Variant::FrameForm => {
            let col = |i: usize| {
                let e = r0.col(i);
                let first = u1.cross(&e);
                let second = u2.cross(&e).add(&u1.cross(&first).scale(&half));
                e.add(&first.scale(eps)).add(&second.scale(&e2))
            };
            Mat3::from_cols(&col(0), &col(1), &col(2))
        }
        Variant::MatrixFormPrinted | Variant::MatrixFormCorrected => {
            let k1 = u1.cross_matrix();
            let mut k2 = u2.cross_matrix();
            if variant == Variant::MatrixFormCorrected {
                k2 = k2.add(&k1.mul_mat(&k1).scale(&half));
            }
            r0.add(&k1.mul_mat(r0).scale(eps)).add(&k2.mul_mat(r0).scale(&e2))
        }
    }
}
