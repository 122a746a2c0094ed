//! The paper's formulas, one file per section: every printed formula exactly
//! as printed, and each correction the verdicts call for beside it.
//!
//! These are pure functions of the swimmer's derived data
//! ([`crate::swimmer::Derived`]) and the parameters
//! ([`crate::dynamics::Params`]), generic over the precision; nothing here
//! integrates. Each function names the paper's label and states its equation;
//! the claims ([`crate::claims`]) compare them with measurements
//! ([`crate::measure`]), and the figures, orbits and Stokes modules import
//! them from here. A `corrected` argument or a `…_corrected` function is the
//! correction derived in `derivations/`.
//!
//! | file | section of the paper |
//! |---|---|
//! | [`model`] | 2 and appendix B: the swimmer's frames and angles |
//! | [`low_a`] | 3: small Mason number |
//! | [`high_a`] | 4: large Mason number |
//! | [`small_psi`] | 5: small ε = sin ψ |
//! | [`so3`] | appendix A: expansions on SO(3) |
//! | [`numerics`] | 6: the numerical bounds |

pub mod high_a;
pub mod low_a;
pub mod model;
pub mod numerics;
pub mod small_psi;
pub mod so3;
