//! Section 2 and appendix B: the swimmer's frames and angles.
//!
//! P = M₂₂[m×] has the singular frames β (Pβᵢ = σᵢηᵢ, β₀ = m) and η
//! (Pᵀηᵢ = σᵢβᵢ); the angles ι and ζ place η₀ in the β frame (sec-Pmat).

use crate::real::Real;
use crate::swimmer::Derived;

/// The right side cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂) in the β frame.
pub fn iota_zeta_components<R: Real>(d: &Derived<R>) -> [R; 3] {
    let (ci, si) = (d.iota.cos(), d.iota.sin());
    let (cz, sz) = (d.zeta.cos(), d.zeta.sin());
    [ci, si.clone() * &sz, (si * &cz).neg()]
}
