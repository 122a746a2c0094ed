//! # magswim
//!
//! Executable proof checks for *Asymptotic Dynamics of Magnetic
//! Micro-Swimmers* (P. Rüegg-Reymond and T. Lessinnes).
//!
//! A rigid permanent magnet in Stokes flow, driven by a field rotating at
//! Mason number $a$ on a cone of angle $\psi$, turns with angular velocity
//! $\omega = P B$, $P = M_{22}\[m\times\]$; its orientation $Q \in SO(3)$ obeys
//!
//! $$\dot Q = \[(a\\, Q e_3 - P Q b)\times\]\\, Q, \qquad b = (\sin\psi, 0, \cos\psi) \qquad \text{(sysQ)}.$$
//!
//! (`cargo doc-tex` renders the formulas with KaTeX; see the README's
//! "Documentation" section.) The paper derives closed forms in
//! three limits. magswim encodes every claim as a function, measures it
//! against high-precision integration and gives a verdict with its numbers.
//!
//! Layout: the problem ([`swimmer`], [`dynamics`]), the methods
//! ([`integrate`], [`period`]), and the results ([`claims`]).

#![deny(clippy::float_cmp)]
// `!(x > 0.0)` is how this crate rejects NaN along with the bad values;
// index loops are the clearest form of the numerical kernels.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]
#![warn(missing_docs)]

pub mod campaign;
pub mod claims;
pub mod classify;
pub mod dynamics;
pub mod fixed_points;
pub mod exact;
pub mod error;
pub mod fit;
pub mod figures;
pub mod integrate;
pub mod jsonl;
pub mod linalg;
pub mod measure;
pub mod memo;
pub mod multiscale;
pub mod orbits;
pub mod paper;
pub mod parse;
pub mod period;
pub mod point_period;
pub mod proofs;
pub mod real;
pub mod report;
pub mod sim;
pub mod stokes;
pub mod survey;
pub mod swimmer;
pub mod tolerances;
pub mod validated;
