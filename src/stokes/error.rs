//! Typed errors of the Stokes-flow solver.

use thiserror::Error;

/// Problems with a shape description or with the solve.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StokesError {
    /// A `[geometry]` table that does not describe a supported shape.
    #[error("[geometry] kind = {kind:?}: {problem}")]
    Geometry {
        /// The kind as written.
        kind: String,
        /// What is missing or wrong, and what to write instead.
        problem: String,
    },
    /// A shape flag of `magswim swimmer new` (`--helix …`) that does not
    /// describe a shape.
    #[error("{message}")]
    Flag {
        /// The flag, with its dashes (`--helix`).
        flag: String,
        /// What is wrong and what to give, naming the flag.
        message: String,
    },
    /// A dimension that is not finite and positive, or a body that would
    /// intersect itself.
    #[error("{what} = {value} is invalid: {reason}")]
    BadDimension {
        /// Which dimension.
        what: String,
        /// As given.
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// A resolution that cannot give a usable discretisation.
    #[error("{points} points cannot discretise this {shape}: give at least {minimum} (or leave the default)")]
    TooFewPoints {
        /// Asked for.
        points: usize,
        /// Smallest usable.
        minimum: usize,
        /// The shape.
        shape: String,
    },
    /// More points than the dense solve can hold.
    #[error("{points} collocation points need {unknowns} rows of a dense matrix ({gib:.1} GiB), above the limit of {maximum} collocation points; lower --points")]
    TooManyPoints {
        /// Asked for.
        points: usize,
        /// 3 × collocation points.
        unknowns: usize,
        /// Memory of the matrix.
        gib: f64,
        /// Largest accepted.
        maximum: usize,
    },
    /// The source depth is outside (0, 1).
    #[error("source depth λ = {0} must lie in the open interval (0, 1): the Stokeslets sit at λ × the local radius")]
    SourceDepth(f64),
    /// The dense solve produced a non-finite or singular result.
    #[error("the collocation system is singular or produced non-finite values ({0}); change --points or the source depth")]
    Singular(String),
}
