//! Periodic orbits as objects: shooting, continuation in ψ and in a,
//! Floquet multipliers, special points, and the paper's formulas checked
//! along whole branches.
//!
//! The paper continued cycles with MatCont on the quaternion form; here
//! they are computed natively on SO(3).
//!
//! * The problem ([`problem`]): a [`problem::CycleProblem`] is a
//!   one-parameter family of flows on a manifold with charts, whose flow
//!   comes with its variational data. [`swimmer_cycles::SwimmerCycles`] is (sysQ)
//!   (its variational equation is derived in [`swimmer_cycles`]);
//!   [`euclid::EuclideanCycles`] is any vector field on ℝⁿ, with
//!   [`euclid::FoldOfCycles`], a planar field with a known fold of cycles.
//! * The methods: multiple shooting with Newton ([`shooting`]),
//!   pseudo-arclength continuation with special points ([`continuation`]),
//!   multipliers and test functions ([`floquet`]), starting cycles and the
//!   time-reversal partner ([`start`]).
//! * The results: branches, and the checks made along them ([`checks`]);
//!   figures ([`branch_figures`]).

pub mod branch;
pub mod checks;
pub mod claim_checks;
pub mod continuation;
pub mod error;
pub mod euclid;
pub mod branch_figures;
pub mod floquet;
pub mod problem;
pub mod shooting;
pub mod swimmer_cycles;
pub mod start;

pub use continuation::{Branch, BranchPoint, ContinuationOptions, SpecialKind, SpecialPoint, Termination, continue_branch, continue_branch_observed, correct_cycle};
pub use error::OrbitError;
pub use problem::{CycleProblem, Flow};
pub use shooting::{Cycle, NewtonOptions};
pub use swimmer_cycles::{SwimmerCycles, SwimmerParam};
