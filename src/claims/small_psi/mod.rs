//! Claims of section 5: asymptotic dynamics at small ε = sin ψ.
//!
//! Near the stable family $e_3 = \varsigma\beta_0$ ($\varsigma = \operatorname{sign}\cos\psi$)
//! the lab frame is
//!
//! $$e_i = \exp(\[\eta\times\])\\, e_i^{(0)}(\tau), \qquad \eta = \varepsilon u^{(1)} + \varepsilon^2 u^{(2)} + \dots,$$
//!
//! $$e_1^{(0)} = \cos\tau\\, \beta_1 + \varsigma\sin\tau\\, \beta_2, \qquad e_2^{(0)} = -\sin\tau\\, \beta_1 + \varsigma\cos\tau\\, \beta_2, \qquad e_3^{(0)} = \varsigma\beta_0,$$
//!
//! and $\tau = \tau^{(0)} + \varepsilon\tau^{(1)} + \varepsilon^2\tau^{(2)}$. The first-order tilt
//! $u^{(1)} = u_1\beta_1 + u_2\beta_2$ solves
//!
//! $$\dot u = -A u - A\\, w(\varphi), \qquad \varphi = a t + \tau^{(0)} \qquad \text{(smallpsi-u1)},$$
//!
//! and the magnetic moment seen in the magnetic frame, $Q^{T} m$, runs on a
//! circle (smallpsi-m mag).
//!
//! Every printed formula of the section is encoded as printed; where the
//! numbers refute one, a `…/corrected` claim carries the corrected formula,
//! derived in `derivations/small-psi.md`. The second-order solution u⁽²⁾,
//! τ⁽²⁾, which the paper does not print, is derived there and encoded in
//! [`SecondOrder`].
//!
//! # How the numerical claims measure
//! [`crate::measure::small_psi_orbit::orbit`] starts (sysQ) on the first-order solution, discards a transient
//! of (ln(1/ε) + [`SMALL_PSI_TRANSIENT_DECADES`](crate::tolerances::SMALL_PSI_TRANSIENT_DECADES)·ln 10)/r (r the slower
//! relaxation rate), and samples Q at [`SAMPLES`] equispaced times over one
//! fast period 2π/a, integrating to each sample time ([`crate::measure::small_psi_orbit::sample_exact`]).
//! The grid is locked to the orbit's own phase (φ ≈ 0 at the first sample,
//! from the phase measured at the end of the transient): the phase is a
//! neutral direction, so integration errors shift it without decay, and
//! without the lock the engine's rung-to-rung difference would measure the
//! phase error instead of the error of the quantity. From each sample: the lab frame E = Q R₃(−at)
//! ([`lab_frame`](crate::dynamics::lab_frame)); the phase τ = atan2(ς e₁·β₂, e₁·β₁), which is
//! τ⁽⁰⁾ + ετ⁽¹⁾ + O(ε²) because u⁽¹⁾ × e₁⁽⁰⁾ ∥ β₀; τ⁽⁰⁾ as the constant and
//! linear part of a least-squares fit of τ by 1, t, cos kat, sin kat
//! (k = 1, 2, 3), the linear term absorbing the O(ε²) drift of the phase;
//! u⁽¹⁾ = (−ς e₃·β₂, ς e₃·β₁)/ε, from e₃ = ςβ₀ + ε u⁽¹⁾ × ςβ₀ + O(ε²);
//! and Qᵀm.
//!
//! # Points: one block or a sweep of a
//! A point with `eps = None` is one block: the Mason number `a` and cone
//! angle `psi` given. A point with `eps = Some(ε)` is a sweep: the claim
//! measures every a of its sweep up to the point's `a`, each at ψ = asin ε (ς = +1) and at
//! π − asin ε (ς = −1), and concatenates the blocks, each divided by its own
//! scale (the norm of its measurement for relative claims, the first-order
//! amplitude ‖u⁽¹⁾‖ₘₛ of the printed (smallpsi-u1) for absolute ones, both
//! independent of ε at leading order), so that every a weighs alike and the
//! log–log fit over ε is the fit of one power law. The per-block errors are
//! in the note of each point. Studies are sweeps (quick studies: fewer,
//! larger ε, and a only up to [`QUICK_A_MAX`]). Orbits are memoised per process ([`crate::measure::small_psi_orbit::cached_orbit`]) and
//! shared by the claims.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use rayon::prelude::*;

use super::regime::{OutOfRegime, eps_of, small_eps};
use super::regime::Regime;
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, Comparison, ErrorNorm, FormulaUse, Measure, Point, Term};
use super::power::UseRole;
use crate::dynamics::{Model, Params};
use crate::error::ClaimError;
use crate::fit;
use crate::linalg::{Mat3, Vec3};
use crate::measure::small_psi_orbit::*;
use crate::measure::transient;
use crate::paper::small_psi::*;
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::random::RandomSpec;
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::REGIME_FACTOR;

mod orbit_claims;
pub use orbit_claims::*;
mod limits;
pub use limits::*;
mod phase_drift;
pub use phase_drift::*;
mod det_identity;
pub use det_identity::*;
mod expansions;
pub use expansions::*;

/// All claims of section 5.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        eps_row(false, (&RHSC_INFO, &RHS_INFO), RhsExpansion { corrected: false }),
        eps_row(true, (&RHSC_INFO, &RHS_INFO), RhsExpansion { corrected: true }),
        eps_row(false, (&ZSC_INFO, &ZS_INFO), ZerothSol { corrected: false }),
        eps_row(true, (&ZSC_INFO, &ZS_INFO), ZerothSol { corrected: true }),
        eps_row(false, (&FOEC_INFO, &FOE_INFO), FirstOrderEq { corrected: false }),
        eps_row(true, (&FOEC_INFO, &FOE_INFO), FirstOrderEq { corrected: true }),
        orbit_row(OrbitQuantity::U1),
        orbit_row(OrbitQuantity::Tau1 { corrected: false }),
        orbit_row(OrbitQuantity::Tau1 { corrected: true }),
        Limits { large_a: true }.row(),
        Limits { large_a: false }.row(),
        // the measurement subtracts the first-order formula
        eps_row_of(false, (&SOEC_INFO, &SOE_INFO), SecondOrderEq { corrected: false, first_order_factor: 1.0 }).formula_dependent().boxed(),
        // the measurement subtracts the first-order formula
        eps_row_of(true, (&SOEC_INFO, &SOE_INFO), SecondOrderEq { corrected: true, first_order_factor: 1.0 }).formula_dependent().boxed(),
        orbit_row(OrbitQuantity::MagneticFrame),
        DetIdentity.row(),
        orbit_row(OrbitQuantity::Centre { corrected: false }),
        orbit_row(OrbitQuantity::Centre { corrected: true }),
        orbit_row(OrbitQuantity::Radius { corrected: false }),
        orbit_row(OrbitQuantity::Radius { corrected: true }),
        orbit_row(OrbitQuantity::SecondOrder { corrected: false }),
        orbit_row(OrbitQuantity::SecondOrder { corrected: true }),
        PhaseDrift.row(),
        eps_row(false, (&FIELDC_INFO, &FIELD_INFO), FieldInMagneticFrame { corrected: false }),
        eps_row(true, (&FIELDC_INFO, &FIELD_INFO), FieldInMagneticFrame { corrected: true }),
    ]
}

/// Samples per fast period 2π/a (the circle of Qᵀm is run twice in it).
pub const SAMPLES: usize = 32;

/// The Mason numbers of the sweeps: 10⁻³ … 10².
pub const SWEEP_A: [f64; 6] = [1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0];
/// ε of the first-order studies: 10⁻¹ … 10⁻³ by half decades.
pub const STUDY_EPS: [f64; 5] = [1e-1, 0.031_622_776_601_683_79, 1e-2, 0.003_162_277_660_168_379, 1e-3];
/// ε of the quick first-order studies: 10⁻¹ … 10^(−9/4) by quarter decades.
/// They reach ε ≈ 0.006 so that the first-order error (O(ε) relative) falls
/// well below a wrong constant of 1 %: at ε = 0.018 it is still a few per
/// cent on some swimmers. The a of the sweep stop at [`QUICK_A_MAX`].
pub const STUDY_EPS_QUICK: [f64; 6] = [
    1e-1,
    0.056_234_132_519_034_91,
    0.031_622_776_601_683_79,
    0.017_782_794_100_389_23,
    1e-2,
    0.005_623_413_251_903_491,
];

// -------------------------------------------------------- regime, points

/// The blocks (a, ψ) of a point (module docs): for a sweep, the a of the
/// sweep up to the point's own a.
fn blocks(pt: &Point, sweep: &[f64]) -> Vec<(f64, f64)> {
    match pt.eps {
        Some(e) => {
            let s = e.asin();
            sweep.iter().filter(|&&a| a <= pt.a * (1.0 + 1e-9)).flat_map(|&a| [(a, s), (a, PI - s)]).collect()
        }
        None => vec![(pt.a, pt.psi)],
    }
}

/// Local study of a sweep point: ε, ε/2, … ε/16 (five points, as every
/// `check`).
fn sweep_local(pt: &Point) -> Vec<Point> {
    match pt.eps {
        Some(e) => LOCAL_EPS_FACTORS.iter().map(|f| Point { eps: Some(e * f), ..*pt }).collect(),
        None => vec![*pt],
    }
}

/// The factors of ε of a local study (`check`).
const LOCAL_EPS_FACTORS: [f64; 5] = [1.0, 0.5, 0.25, 0.125, 0.0625];

/// Sweep points at each ε, sweeping the a up to `a_max`.
fn sweep_points(eps: &[f64], a_max: f64) -> Vec<Point> {
    eps.iter().map(|&e| Point::with_eps(a_max, e.asin(), e)).collect()
}

/// Largest a of the quick first-order sweeps (a = 10² alone costs more than
/// the rest of a quick sweep; the full studies reach it).
pub const QUICK_A_MAX: f64 = 10.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_order_harmonics_match_a_discrete_fourier_transform_of_the_forcing() {
        for sw in std::iter::once(Swimmer::paper_helix()).chain(identity_swimmers()) {
            for (a, varsigma) in [(0.03, 1.0), (0.7, -1.0), (12.0, 1.0)] {
                let so = SecondOrder::new(&sw.d, &a, &varsigma).unwrap();
                let n = 8;
                let mut f = [[0.0; 2]; 3];
                for j in 0..n {
                    let phi = TAU * j as f64 / n as f64;
                    let v = so.forcing_at(&sw.d, &phi);
                    for i in 0..2 {
                        f[0][i] += v[i] / n as f64;
                        f[1][i] += 2.0 * v[i] * (2.0 * phi).cos() / n as f64;
                        f[2][i] += 2.0 * v[i] * (2.0 * phi).sin() / n as f64;
                    }
                }
                for (h, (fh, sh)) in f.iter().zip(&so.forcing).enumerate() {
                    for (i, (x, y)) in fh.iter().zip(sh).enumerate() {
                        assert!((x - y).abs() < 1e-12, "harmonic {h} comp {i}: {x} vs {y}");
                    }
                }
                // u⁽²⁾ solves u̇ = −A u + f: check by central differences
                let h = 1e-5;
                for phi in [0.3, 1.7, 4.0] {
                    let up = so.u2(&(phi + h));
                    let um = so.u2(&(phi - h));
                    let du = [(up[0] - um[0]) / (2.0 * h) * a, (up[1] - um[1]) / (2.0 * h) * a];
                    let au = sw.d.a_matrix.mul_vec(&so.u2(&phi));
                    let f = so.forcing_at(&sw.d, &phi);
                    for i in 0..2 {
                        assert!((du[i] + au[i] - f[i]).abs() < 1e-7 * (1.0 + f[i].abs()), "φ {phi}");
                    }
                }
            }
        }
    }

    #[test]
    fn first_order_solves_its_equation() {
        let sw = Swimmer::paper_helix();
        for (a, varsigma) in [(0.01, 1.0), (3.0, -1.0)] {
            let fo = FirstOrder::new(&sw.d, &a, &varsigma).unwrap();
            let h = 1e-5;
            for phi in [0.2, 2.5] {
                let up = fo.u(&(phi + h));
                let um = fo.u(&(phi - h));
                let du = fo.u_dot(&phi);
                let w = [-varsigma * f64::sin(phi), phi.cos()];
                let r = sw.d.a_matrix.mul_vec(&v2_add(&fo.u(&phi), &w));
                for i in 0..2 {
                    assert!(((up[i] - um[i]) / (2.0 * h) * a - du[i]).abs() < 1e-7);
                    assert!((du[i] + r[i]).abs() < 1e-12, "u̇ = −A(u + w)");
                }
            }
        }
    }

    /// The drift d₂ joins the other two regimes: as a → 0 the period of
    /// section 3, 2π cos ι/(a√(cos²ι − ε²)), gives 2π/T − a → −ε²a/(2cos²ι);
    /// as a → ∞ the drift rate of section 4, −ς σ₁σ₂ ε²/(2a cos ι), with
    /// section 4's τ, which for ς = +1 is this τ.
    #[test]
    fn drift_joins_the_small_and_large_a_limits() {
        for sw in std::iter::once(Swimmer::paper_helix()).chain(identity_swimmers()) {
            let d = &sw.d;
            let c = d.cos_iota;
            for varsigma in [1.0, -1.0] {
                let a = 1e-4 * d.sigma2;
                let so = SecondOrder::new(d, &a, &varsigma).unwrap();
                let low = -a / (2.0 * c * c);
                assert!((so.drift - low).abs() < 1e-3 * low.abs(), "a → 0: {} vs {low}", so.drift);
                let a = 1e4 * d.sigma1;
                let so = SecondOrder::new(d, &a, &varsigma).unwrap();
                let high = -d.sigma1 * d.sigma2 / (2.0 * a * c);
                assert!((so.drift - high).abs() < 1e-3 * high.abs(), "a → ∞: {} vs {high}", so.drift);
            }
        }
    }

    #[test]
    fn corrected_tau_tilde_is_minus_the_printed_one() {
        for sw in identity_swimmers() {
            let fo = FirstOrder::new(&sw.d, &0.4, &-1.0).unwrap();
            let (p1, p2) = tau_tilde(&sw.d, &fo, false);
            let (c1, c2) = tau_tilde(&sw.d, &fo, true);
            assert!((p1 + c1).abs() < 1e-12 && (p2 + c2).abs() < 1e-12);
            assert!(c1.abs() + c2.abs() > 1e-3, "a non-trivial check");
        }
    }
}
