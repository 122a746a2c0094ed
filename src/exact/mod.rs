//! Exact algebra for the proofs: polynomials in several variables with
//! rational coefficients ([`poly`]), rational functions over factored
//! denominators modulo the trigonometric, sign and square-root relations
//! ([`sym`], which implements [`crate::real::Real`] so that the encoded
//! formulas of the claims run on symbols), and the generic swimmer
//! ([`swimmer`]). Trigonometric polynomials in a phase φ are polynomials in
//! cφ, sφ with sφ² = 1 − cφ²; their exact averages and derivatives are
//! [`sym::Sym::average`] and [`sym::Sym::derive`].
//!
//! The coefficients are GMP rationals (rug's `rational` feature); nothing
//! here rounds.

pub mod poly;
pub mod stats;
pub mod swimmer;
pub mod sym;

pub use poly::{Poly, Var};
pub use sym::Sym;

use crate::linalg::{Mat3, Vec3};

/// A vector of symbols from variables.
pub fn vec_of(v: [Var; 3]) -> Vec3<Sym> {
    Vec3(v.map(Sym::var))
}

/// The derivation d/dφ on (cφ, sφ) scaled by `rate` (d/dt for φ = rate·t + φ₀).
pub fn d_phi(rate: &Sym) -> [(Var, Sym); 2] {
    [(Var::C_PHI, -(Sym::var(Var::S_PHI) * rate)), (Var::S_PHI, Sym::var(Var::C_PHI) * rate)]
}

/// Componentwise derivative of a vector.
pub fn derive_vec(x: &Vec3<Sym>, rules: &[(Var, Sym)]) -> Vec3<Sym> {
    Vec3([x.0[0].derive(rules), x.0[1].derive(rules), x.0[2].derive(rules)])
}

/// Componentwise average over φ (`None` if a denominator depends on φ).
pub fn average_vec(x: &Vec3<Sym>) -> Option<Vec3<Sym>> {
    Some(Vec3([
        x.0[0].average(Var::C_PHI, Var::S_PHI)?,
        x.0[1].average(Var::C_PHI, Var::S_PHI)?,
        x.0[2].average(Var::C_PHI, Var::S_PHI)?,
    ]))
}

/// The largest numerator among the components: (terms, degree).
pub fn size_of(xs: &[Sym]) -> (usize, u32) {
    xs.iter().map(Sym::size).max_by_key(|s| s.0).unwrap_or((0, 0))
}

/// The entries of a matrix as a flat list.
pub fn entries(m: &Mat3<Sym>) -> Vec<Sym> {
    m.0.iter().flatten().cloned().collect()
}
