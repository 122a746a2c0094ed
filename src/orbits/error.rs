//! Errors of the periodic-orbit layer. Every message says what failed and
//! what to try.

use thiserror::Error;

use crate::error::{IntegrationError, ParamError, SwimmerError};

/// Problems while computing or continuing periodic orbits.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum OrbitError {
    /// An integration of the flow or of its variational equations failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    /// A parameter left its domain.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The swimmer could not be loaded.
    #[error(transparent)]
    Swimmer(#[from] SwimmerError),
    /// Newton's method for the cycle did not converge.
    #[error(
        "Newton's method for the cycle did not converge at {param_name} = {param:.8} after {iterations} iterations (residual {residual:.3e}, tolerance {tolerance:.1e}): {reason}; start closer to a cycle (a direct integration), shorten the continuation step, or use more shooting segments"
    )]
    NewtonFailed {
        /// Name of the continuation parameter.
        param_name: &'static str,
        /// Its value at the last iterate.
        param: f64,
        /// Iterations done.
        iterations: usize,
        /// Largest residual at the last iterate.
        residual: f64,
        /// Tolerance asked.
        tolerance: f64,
        /// What went wrong (diverged, too many iterations, step too large).
        reason: String,
    },
    /// The Newton matrix is singular.
    #[error(
        "the Newton matrix of the cycle is singular at {param_name} = {param:.8}: the cycle is not isolated (a non-trivial multiplier at 1 without a fold) or the phase condition is degenerate (the flow is tangent to the section); move the starting point"
    )]
    Singular {
        /// Name of the continuation parameter.
        param_name: &'static str,
        /// Its value.
        param: f64,
    },
    /// The trivial multiplier is too far from 1: the monodromy is not accurate.
    #[error(
        "the trivial Floquet multiplier is {deviation:.3e} away from 1 (gate {gate:.0e}) at {param_name} = {param:.8}: the monodromy matrix is not accurate enough to judge stability; tighten the integration tolerance or use more shooting segments"
    )]
    MultiplierGate {
        /// Name of the continuation parameter.
        param_name: &'static str,
        /// Its value.
        param: f64,
        /// |μ₁ − 1|.
        deviation: f64,
        /// The gate.
        gate: f64,
    },
    /// No usable starting cycle.
    #[error("no starting cycle: {0}")]
    Start(String),
    /// A figure could not be drawn or written.
    #[error("figure {path}: {reason}")]
    Figure {
        /// The output path.
        path: String,
        /// What failed.
        reason: String,
    },
    /// Options out of range.
    #[error("invalid continuation options: {0}")]
    Options(String),
}
