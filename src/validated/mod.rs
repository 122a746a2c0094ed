//! Computer-assisted proofs of periodic orbits of (sysQ): existence,
//! uniqueness in a stated box of a section, an enclosure of the period and
//! of the non-trivial Floquet multipliers.
//!
//! The pieces, each documented with its equations:
//!
//! * [`interval`]: ball arithmetic with outward rounding over `f64` and MPFR;
//! * [`taylor`]: a validated Taylor integrator of (sysQ) on (Q e₁, Q e₃)
//!   (a-priori enclosure, Lagrange remainder, Lohner's QR representation,
//!   first variational equation);
//! * [`poincare`]: the Cayley chart of SO(3), the section and the return
//!   map with its return time and derivative;
//! * [`krawczyk`]: the Krawczyk operator on the section, multipliers;
//! * [`model`]: P, cos ι, ι and (periodlowa) enclosed from the swimmer
//!   file's decimals (verified inverse, symmetrisation, normalisation);
//! * [`certificate`]: [`certify_period`], the whole proof at a point (a, ψ);
//! * [`equilibrium`]: a relative equilibrium proved by the Krawczyk operator
//!   on its equations, with its stability (Routh–Hurwitz);
//! * [`certify`]: the certificates of `magswim verify --certify`.
//!
//! The method, step by step, is in `derivations/validated-periods.md`.

pub mod certificate;
pub mod certify;
pub mod circle;
pub mod dual;
pub mod equilibrium;
pub mod fixed_ball;
pub mod interval;
pub mod krawczyk;
pub mod model;
pub mod poincare;
pub mod recurrence;
pub mod taylor;

pub use certificate::{PeriodCertificate, ProveOptions, certify_period, certify_period_str};
pub use certify::certify_results;

/// Why a proof failed. A failed proof is never reported as a proof.
#[derive(Debug, thiserror::Error)]
pub enum ProofError {
    /// Bad input.
    #[error("invalid input: {0}")]
    Input(String),
    /// The non-rigorous search for a periodic orbit failed.
    #[error("no candidate orbit: {0} (check a and ψ: at small a the band π/2 ± ι holds relative equilibria)")]
    NoCandidate(String),
    /// A validated step failed.
    #[error("validated step failed: {0}")]
    StepFailed(String),
    /// The section was not crossed as required.
    #[error("no validated return to the section: {0}")]
    NoReturn(String),
    /// The flow is not transversal to the section where it crosses.
    #[error("section not transversal: {0}")]
    NotTransversal(String),
    /// The Krawczyk operator did not map the box into its interior.
    #[error("the box did not contract: {0} (try a smaller --box-radius or a higher --precision)")]
    NotContracting(String),
    /// The swimmer's data could not be computed.
    #[error("swimmer: {0}")]
    Swimmer(String),
    /// The swimmer's model (P, ι) could not be enclosed from its decimals:
    /// nothing is proved on it.
    #[error("the swimmer's model cannot be validated: {0}; nothing is proved on it (check the matrix: it must be well-conditioned for the precision, or raise --precision)")]
    Unvalidated(String),
    /// More bits than the enclosures resolve.
    #[error("{0}")]
    Precision(String),
    /// (periodlowa) is singular within the enclosures (ψ at the band edge
    /// π/2 ± ι or inside the band).
    #[error("(periodlowa) cannot be enclosed: {0}")]
    FormulaSingular(String),
}
