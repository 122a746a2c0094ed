//! Measurement procedures shared by the claims, the figures and the CLI:
//! each one is here once, and the claims ([`crate::claims`]) call it.
//!
//! | file | what it measures |
//! |---|---|
//! | [`transient`] | the transient discarded before a measurement, per regime |
//! | [`small_psi_orbit`] | the sampled orbit near the stable family at small sin ψ, memoised |
//! | [`section`] | Poincaré sections of (sysQ) and their crossings within a step |
//! | [`return_map`] | the periodic orbit at large a by Newton's method on a return map; the accuracy ladder that hands it on |
//! | [`drift`] | the slow phase drift at large a: τ in the lab, its fits |
//! | [`period`] | the SO(3) period at small a, after the inner layer |
//! | [`guide`] | the guiding system (guide) of section 4 |
//! | [`averaging`] | exact averages over the fast time of section 4 |
//! | [`cases`] | fixed-seed random swimmers, frames and angles of the algebraic claims |

pub mod averaging;
pub mod cases;
pub mod drift;
pub mod guide;
pub mod period;
pub mod return_map;
pub mod section;
pub mod small_psi_orbit;
pub mod transient;
