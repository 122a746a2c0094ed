//! The transients discarded before a measurement, one per regime. Each is a
//! time after which the distance to the attracting set has decayed below
//! what the measurement resolves, from the relaxation rates of the swimmer.

use std::f64::consts::{LN_2, LN_10, PI};

use crate::linalg::Vec3;
use crate::real::Real;
use crate::swimmer::Derived;
use crate::tolerances::{HIGH_A_TRANSIENT_E_FOLDS, INNER_LAYER_SAMPLING_BITS, SMALL_PSI_TRANSIENT_DECADES};

/// Small a: time for the inner layer to decay below the working precision,
/// (bits·ln 2 + 10)/r, r the fast relaxation rate (the smaller eigenvalue of A).
pub fn inner_layer<R: Real>(d: &Derived<R>, bits: u32) -> f64 {
    (f64::from(bits) * LN_2 + 10.0) / d.relaxation_rate().to_f64()
}

/// Small a, for a measurement that samples the motion at given times: the
/// transient of [`inner_layer`] at [`INNER_LAYER_SAMPLING_BITS`], whatever the
/// working precision. Every rung of the accuracy ladder then samples the
/// same times, so the difference of two rungs is the integration error and
/// not the motion along the orbit between two sets of times (which, with the
/// transient of the working precision, is O(a) times the difference of the
/// transients: 2·10⁻² of P B⁽¹⁾ at a = 10⁻⁴ between f64 and 128 bits).
pub fn inner_layer_sampled<R: Real>(d: &Derived<R>) -> f64 {
    inner_layer(d, INNER_LAYER_SAMPLING_BITS)
}

/// Small ε = sin ψ: the transient discarded before sampling the orbit,
/// (ln(1/ε) + [`SMALL_PSI_TRANSIENT_DECADES`]·ln 10)/r, r the slower
/// relaxation rate (the start on the first-order solution is O(ε²) off).
pub fn small_psi<R: Real>(d: &Derived<R>, eps: f64) -> f64 {
    ((1.0 / eps).ln() + SMALL_PSI_TRANSIENT_DECADES * LN_10) / d.relaxation_rate().to_f64()
}

/// The slowest relaxation rate of (guide0) at the stable family c₃ = ςβ₀:
/// the linearisation of ċ₃ = −cos ψ (P c₃) × c₃ there is |cos ψ| \[β₀×\]P on
/// the plane ⊥ β₀, whose eigenvalues are −|cos ψ| times those of the
/// compression A of M₂₂ (the stability matrix |cos ψ| P\[β₀×\] of section
/// 4.2 has the same), so the rate is |cos ψ| λ_min(A).
pub fn guide_relaxation_rate<R: Real>(d: &Derived<R>, psi: f64) -> f64 {
    psi.cos().abs() * d.relaxation_rate().to_f64()
}

/// Large a: time after which the transient from e₃(0) has decayed by
/// e^−[`HIGH_A_TRANSIENT_E_FOLDS`]: (folds + ln(π/θ))/r, with θ the angle
/// from e₃(0) to the repelling family c₃ = −ςβ₀ (escaping from near it takes
/// ln(π/θ)/r longer) and r the rate of [`guide_relaxation_rate`].
pub fn high_a<R: Real>(d: &Derived<R>, psi: f64, e3_0: &Vec3<f64>) -> f64 {
    let vs = if psi.cos() < 0.0 { -1.0 } else { 1.0 };
    let b0 = Vec3(d.beta[0].to_f64());
    let rep = b0.scale(&(-vs));
    let theta = e3_0.cross(&rep).norm().atan2(e3_0.dot(&rep)).max(1e-300);
    (HIGH_A_TRANSIENT_E_FOLDS + (PI / theta).ln().max(0.0)) / guide_relaxation_rate(d, psi)
}
