//! The problem: a one-parameter family of autonomous flows on an
//! n-dimensional manifold with charts, and what shooting needs from it.
//!
//! A [`CycleProblem`] supplies, for a point x and a time t, the end point of
//! the flow φ_t(x), the monodromy of the variational equation in the charts
//! at x and at φ_t(x), the derivative of the end point in the parameter, the
//! velocity at the end, and ∫ tr(∂f/∂x) dt (Liouville). Everything is
//! integrated alongside the flow, never by finite differences.
//!
//! Charts: `retract(x, v)` is the point with coordinates v in the chart at x
//! and `chart(x, y)` the coordinates of y in the chart at x, so that
//! `chart(x, retract(x, v)) = v`. On SO(3) the chart at Q is Q exp(\[v×\]),
//! with `chart(Q, Y) = Log(Qᵀ Y)`; in ℝⁿ it is x + v.

use nalgebra::{DMatrix, DVector};

use super::error::OrbitError;

/// The flow of a problem from one point for one time, with its
/// variational data.
#[derive(Clone, Debug)]
pub struct Flow<S> {
    /// φ_t(x).
    pub end: S,
    /// The monodromy Φ(t): chart coordinates at x ↦ chart coordinates at φ_t(x).
    pub monodromy: DMatrix<f64>,
    /// ∂φ_t(x)/∂p in the chart at φ_t(x).
    pub dparam: DVector<f64>,
    /// The velocity at x, in its chart.
    pub velocity_start: DVector<f64>,
    /// The velocity at φ_t(x), in its chart.
    pub velocity_end: DVector<f64>,
    /// ln det Φ(t) = ∫₀ᵗ tr A(s) ds (Liouville), integrated as its own
    /// component so that it keeps its relative accuracy when det Φ is tiny.
    pub log_det: f64,
    /// For a state space with a double cover (SO(3) and its unit
    /// quaternions): the lift of the end point continued from the
    /// canonical lift of x. Empty otherwise.
    pub cover_end: Vec<f64>,
    /// Accepted integration steps.
    pub steps: u64,
}

/// A one-parameter family of flows whose periodic orbits are sought.
pub trait CycleProblem: Sync + Send + Sized {
    /// A point of the state space.
    type State: Clone + std::fmt::Debug + Send + Sync;
    /// Dimension n of the state space (the size of the monodromy).
    fn dim(&self) -> usize;
    /// The continuation parameter's current value.
    fn param(&self) -> f64;
    /// The same problem at parameter `p`.
    fn with_param(&self, p: f64) -> Result<Self, OrbitError>;
    /// Whether `p` is inside the parameter's domain.
    fn param_valid(&self, p: f64) -> bool;
    /// Name of the continuation parameter (`psi`, `ln a`, `mu`).
    fn param_name(&self) -> &'static str;
    /// The flow from `x` for time `t` with its variational data.
    fn flow(&self, x: &Self::State, t: f64) -> Result<Flow<Self::State>, OrbitError>;
    /// The point with chart coordinates `v` at `x`.
    fn retract(&self, x: &Self::State, v: &[f64]) -> Self::State;
    /// The chart coordinates of `y` at `x`.
    fn chart(&self, x: &Self::State, y: &Self::State) -> Vec<f64>;
    /// The velocity at `x`, in its chart.
    fn velocity(&self, x: &Self::State) -> Vec<f64>;
    /// +1 when the lift `flow.cover_end` ends on the canonical lift of
    /// `next` (≈ the same point), −1 when on its antipode. Spaces without a
    /// double cover return +1.
    fn cover_sign(&self, flow: &Flow<Self::State>, next: &Self::State) -> i8 {
        let _ = (flow, next);
        1
    }
}
