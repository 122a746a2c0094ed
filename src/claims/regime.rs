//! Where a claim applies: each regime of the paper as a [`Regime`] value
//! whose [`Regime::check`] returns a typed reason ([`OutOfRegime`]) when a
//! point lies outside it. The thresholds are in [`crate::tolerances`].

use std::f64::consts::FRAC_PI_2;
use std::fmt;

use super::Point;
use crate::swimmer::Swimmer;
use crate::tolerances::{BOUNDARY_MARGIN, BOUNDARY_SHIFT_FACTOR, FOLD_NEAR, HIGH_A_MIN_COS_PSI, REGIME_FACTOR};

/// Why a point lies outside a claim's regime. The text of each (its
/// `Display`) says what the regime is.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "reason", rename_all = "kebab-case")]
pub enum OutOfRegime {
    /// a is not ≪ min(σ₁, σ₂).
    ANotSmall {
        /// The Mason number.
        a: f64,
        /// min(σ₁, σ₂).
        sigma_min: f64,
        /// The largest a taken as small.
        limit: f64,
    },
    /// a is not ≫ σ₁/|cos ψ|.
    ANotLarge {
        /// The Mason number.
        a: f64,
        /// The smallest a taken as large.
        limit: f64,
    },
    /// a is not ≫ σ₁ (the large-a end of a small-ψ limit).
    ANotLargeSigma1 {
        /// The Mason number.
        a: f64,
        /// σ₁.
        sigma1: f64,
    },
    /// a is not ≪ σ₂ (the small-a end of a small-ψ limit).
    ANotSmallSigma2 {
        /// The Mason number.
        a: f64,
        /// σ₂.
        sigma2: f64,
    },
    /// a ≤ 0 or not finite.
    ANotPositive,
    /// |cos ψ| is too small for the large-a dynamics.
    NearEquator {
        /// |cos ψ|.
        cos_psi: f64,
    },
    /// ψ is within the margin of, or inside, [π/2 − ι, π/2 + ι].
    NotPeriodicSide {
        /// The cone angle.
        psi: f64,
        /// π/2 − ι.
        lo: f64,
        /// π/2 + ι.
        hi: f64,
    },
    /// ψ is not on the periodic side at all.
    NotPeriodic,
    /// ψ is not the margin inside (π/2 − ι, π/2 + ι).
    NotEquilibriumSide {
        /// The cone angle.
        psi: f64,
        /// π/2 − ι.
        lo: f64,
        /// π/2 + ι.
        hi: f64,
    },
    /// ψ is within the margin of a boundary of either statement of section 3.
    NearBoundary {
        /// The cone angle.
        psi: f64,
        /// The distance required at this a.
        margin: f64,
    },
    /// ψ is inside the interval a bound of section 6 excludes.
    InsideExcluded {
        /// Left end.
        lo: f64,
        /// Right end.
        hi: f64,
    },
    /// Inside [π/2 − ι, π/2 + ι] the period integral has real poles.
    PolesOnAxis,
    /// ι too small for the δψ^(−1/2) law to be reachable.
    NarrowBand {
        /// The swimmer's ι.
        iota: f64,
    },
    /// ε = sin ψ is not ≪ 1.
    EpsNotSmall {
        /// ε.
        eps: f64,
    },
    /// The claim is about the paper's helix.
    NotPaperHelix {
        /// What is the helix's.
        what: &'static str,
    },
    /// The parameter is not one the claim lists.
    NotListed {
        /// What the claim lists.
        what: &'static str,
    },
    /// The claim's own parameter is missing or out of its range.
    ParameterRange {
        /// How to give it.
        hint: String,
    },
}

impl fmt::Display for OutOfRegime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OutOfRegime::ANotSmall { a, sigma_min, limit } => {
                write!(f, "a = {a} is not ≪ min(σ₁, σ₂) = {sigma_min:.4}; the small-a regime is taken as a ≤ {limit:.4}")
            }
            OutOfRegime::ANotLarge { a, limit } => write!(
                f,
                "a = {a} is not ≫ σ₁/|cos ψ|; the large-a regime is taken as a ≥ σ₁/({REGIME_FACTOR}·|cos ψ|) = {limit:.4}"
            ),
            OutOfRegime::ANotLargeSigma1 { a, sigma1 } => write!(f, "a = {a} is not ≫ σ₁ = {sigma1:.4}"),
            OutOfRegime::ANotSmallSigma2 { a, sigma2 } => write!(f, "a = {a} is not ≪ σ₂ = {sigma2:.4}"),
            OutOfRegime::ANotPositive => write!(f, "a must be positive"),
            OutOfRegime::NearEquator { cos_psi } => write!(
                f,
                "|cos ψ| = {cos_psi:.3} < {HIGH_A_MIN_COS_PSI}: near ψ = π/2 the relaxation rate |cos ψ|·λ_min(A) and the first-order dynamics vanish"
            ),
            OutOfRegime::NotPeriodicSide { psi, lo, hi } => write!(
                f,
                "ψ = {psi} is within {BOUNDARY_MARGIN} of, or inside, [π/2 − ι, π/2 + ι] = [{lo:.4}, {hi:.4}] where the motion is not periodic"
            ),
            OutOfRegime::NotPeriodic => write!(f, "ψ must be on the periodic side"),
            OutOfRegime::NotEquilibriumSide { psi, lo, hi } => write!(
                f,
                "ψ = {psi} is not {BOUNDARY_MARGIN} inside (π/2 − ι, π/2 + ι) = ({lo:.4}, {hi:.4}) where the relative equilibria are"
            ),
            OutOfRegime::NearBoundary { psi, margin } => write!(
                f,
                "ψ = {psi} is within {margin:.2e} of a boundary (π/2 ± ι or ι, π − ι): at least {FOLD_NEAR:e} and {BOUNDARY_SHIFT_FACTOR}·a/σ₂, the boundary moving by O(a) at finite a; take a smaller a or a ψ farther away"
            ),
            OutOfRegime::InsideExcluded { lo, hi } => write!(f, "ψ must lie outside [{lo:.4}, {hi:.4}]"),
            OutOfRegime::PolesOnAxis => write!(f, "inside [π/2 − ι, π/2 + ι] the integrand has poles on the real axis"),
            OutOfRegime::NarrowBand { iota } => write!(
                f,
                "ι = {iota:.4} < {}: the δψ^(−1/2) law needs δψ ≪ ι (for δψ ≫ 2ι even (periodlowa) gives δψ^(−1)), out of reach at affordable a for so narrow a band",
                crate::tolerances::MIN_IOTA_INFINITE_PERIOD
            ),
            OutOfRegime::EpsNotSmall { eps } => {
                write!(f, "ε = sin ψ = {eps} is not ≪ 1; the small-sin ψ regime is taken as ε ≤ {REGIME_FACTOR}")
            }
            OutOfRegime::NotPaperHelix { what } => write!(f, "{what}"),
            OutOfRegime::NotListed { what } => write!(f, "{what}"),
            OutOfRegime::ParameterRange { hint } => write!(f, "{hint}"),
        }
    }
}

impl std::error::Error for OutOfRegime {}

/// Which side of the band [π/2 − ι, π/2 + ι] of section 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Outside the band (by [`BOUNDARY_MARGIN`]): periodic orbits.
    Periodic,
    /// Inside the band (by [`BOUNDARY_MARGIN`]): relative equilibria.
    Equilibrium,
}

/// The regimes of the paper's limits.
#[derive(Clone, Copy, Debug)]
pub enum Regime {
    /// Everywhere (algebraic identities).
    Everywhere,
    /// Small a: a ≤ [`REGIME_FACTOR`]·min(σ₁, σ₂), on one side of the band.
    SmallA(Side),
    /// Large a: |cos ψ| ≥ [`HIGH_A_MIN_COS_PSI`] and a ≥ σ₁/([`REGIME_FACTOR`]·|cos ψ|).
    LargeA,
    /// Small ε = sin ψ: 0 < ε ≤ [`REGIME_FACTOR`].
    SmallEps,
    /// A regime of the claim's own, by a named function.
    Custom(fn(&Swimmer, &Point) -> Result<(), OutOfRegime>),
}

impl Regime {
    /// `Ok` when `pt` lies in the regime, else why not.
    pub fn check(self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        match self {
            Regime::Everywhere => Ok(()),
            Regime::SmallA(side) => {
                small_a(sw, pt)?;
                match side {
                    Side::Periodic => periodic_side(sw, pt.psi),
                    Side::Equilibrium => equilibrium_side(sw, pt.psi),
                }
            }
            Regime::LargeA => large_a(sw, pt),
            Regime::SmallEps => small_eps(pt),
            Regime::Custom(f) => f(sw, pt),
        }
    }
}

/// The small-a regime: a ≤ [`REGIME_FACTOR`]·min(σ₁, σ₂) (the paper: "a ≪ min{σ₁, σ₂}").
pub fn small_a(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    let sigma_min = sw.d.sigma2.min(sw.d.sigma1);
    let limit = REGIME_FACTOR * sigma_min;
    if pt.a <= limit { Ok(()) } else { Err(OutOfRegime::ANotSmall { a: pt.a, sigma_min, limit }) }
}

/// ψ at least [`BOUNDARY_MARGIN`] outside \[π/2 − ι, π/2 + ι\] (periodic side).
pub fn periodic_side(sw: &Swimmer, psi: f64) -> Result<(), OutOfRegime> {
    let dist = (psi - FRAC_PI_2).abs() - sw.d.iota;
    if dist >= BOUNDARY_MARGIN {
        Ok(())
    } else {
        Err(OutOfRegime::NotPeriodicSide { psi, lo: FRAC_PI_2 - sw.d.iota, hi: FRAC_PI_2 + sw.d.iota })
    }
}

/// ψ at least [`BOUNDARY_MARGIN`] inside (π/2 − ι, π/2 + ι) (equilibrium side).
pub fn equilibrium_side(sw: &Swimmer, psi: f64) -> Result<(), OutOfRegime> {
    let dist = sw.d.iota - (psi - FRAC_PI_2).abs();
    if dist >= BOUNDARY_MARGIN {
        Ok(())
    } else {
        Err(OutOfRegime::NotEquilibriumSide { psi, lo: FRAC_PI_2 - sw.d.iota, hi: FRAC_PI_2 + sw.d.iota })
    }
}

/// The large-a regime of the dynamic claims: |cos ψ| ≥ [`HIGH_A_MIN_COS_PSI`]
/// and 1/a ≤ [`REGIME_FACTOR`]·|cos ψ|/σ₁.
pub fn large_a(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    let c = pt.psi.cos().abs();
    if c.is_nan() || c < HIGH_A_MIN_COS_PSI {
        return Err(OutOfRegime::NearEquator { cos_psi: c });
    }
    let lim = sw.d.sigma1 / (REGIME_FACTOR * c);
    if pt.a >= lim { Ok(()) } else { Err(OutOfRegime::ANotLarge { a: pt.a, limit: lim }) }
}

/// ε of a point: `eps` for a sweep, sin ψ for a block.
pub fn eps_of(pt: &Point) -> f64 {
    pt.eps.unwrap_or_else(|| pt.psi.sin())
}

/// The small-ε regime: 0 < ε ≤ [`REGIME_FACTOR`].
pub fn small_eps(pt: &Point) -> Result<(), OutOfRegime> {
    let e = eps_of(pt);
    if e > 0.0 && e <= REGIME_FACTOR { Ok(()) } else { Err(OutOfRegime::EpsNotSmall { eps: e }) }
}
