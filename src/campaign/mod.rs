//! The long-time campaign of section 6.2 (subsec-numsol): for a grid of
//! (a, ψ) and, at each point, random initial orientations, the long-time
//! behaviour of (sysQ) is classified as a stable relative equilibrium, a
//! stable periodic orbit, or unresolved. The paper ran 100 initial
//! conditions per point and "only found" stable equilibria and periodic
//! orbits.
//!
//! # Method (the problem, the method and the result are kept apart)
//! * **Initial orientations**: Q(0) uniform (Haar) on SO(3), from a unit
//!   quaternion uniform on S³ ([`SplitMix64::quaternion`](crate::swimmer::random::SplitMix64::quaternion)); sample j of grid
//!   point i comes from the stream (seed, i, j), so the output is the same
//!   bit for bit whatever the number of threads.
//! * **Classification**: [`crate::classify::classify`], whose criteria are
//!   documented there, with the budget of [`Budget`]:
//!   t_settle = 20 (1/r + 1/a), r the relaxation rate of the inner layer
//!   (the smaller eigenvalue of A) and 1/a the slow time of section 3 (an
//!   equilibrium must be reached to |Q̇| < 10⁻⁶ a, ≈ 14 e-folds of the
//!   slowest of the two rates); t_search = 6·2π/a + 20/r (the SO(3) period
//!   is 2π/a times a factor that is ≥ 1 and O(1) away from the regime
//!   boundaries). An unresolved sample is re-run with both times ×4, twice
//!   (so up to ×16): near ψ = π/2 ± ι the period diverges and the approach
//!   to an equilibrium slows down, and the label stays `unresolved` only if
//!   16 times the budget does not decide. A sample that exceeds the step or
//!   wall-clock budget of one classification is unresolved with that reason.
//! * **Stability**: an equilibrium is reached from a random start, so it
//!   attracts; it is nonetheless polished by Newton's method and its
//!   linearisation's eigenvalues computed ([`crate::fixed_points`]): one with
//!   an eigenvalue of non-negative real part is counted as
//!   `unstable_equilibrium` (a slow passage near a saddle misread), which
//!   contradicts the claim. A periodic orbit closed twice on SO(3) from a
//!   random start attracts that start.
//! * **Distinct attractors**: periods within a relative 10⁻³ of each other,
//!   and equilibria within 10⁻³ rad (rotation distance), are counted once.
//!
//! The claim `numerics/long-time-behaviour` ([`crate::claims::numerics`])
//! runs a small version of this on every `verify`.
//!
//! # Files
//! [`grid`]: the problem (the grid, the budget, the regimes); [`runner`]: the
//! method (classifying samples, running a point or the whole campaign);
//! [`shard`]: the sharded campaign's rows and files; [`render`]: the report
//! as CSV and as a table.

pub mod grid;
pub mod render;
pub mod runner;
pub mod shard;

pub use grid::*;
pub use render::*;
pub use runner::*;
pub use shard::*;
