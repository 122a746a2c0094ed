//! Typed errors, one enum per layer. Every message says what is wrong and
//! what to do about it.

use thiserror::Error;

/// Problems with a swimmer: its file, its matrices or its moment.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SwimmerError {
    /// The file could not be read.
    #[error("cannot read swimmer file {path}: {reason}")]
    Io {
        /// File path.
        path: String,
        /// OS error text.
        reason: String,
    },
    /// Not TOML: a syntax error (a missing comma, quote or bracket …).
    #[error("{file}: line {line}, column {column}: TOML syntax error: {message}; `{text}`")]
    Syntax {
        /// File name (or `<string>`).
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column (in characters).
        column: usize,
        /// The parser's message.
        message: String,
        /// The line's text (trimmed).
        text: String,
    },
    /// An unknown or missing key, or a value of the wrong type.
    #[error("{file}: line {line}: {message}")]
    Toml {
        /// File name (or `<string>`).
        file: String,
        /// 1-based line of the problem (0 if unknown).
        line: usize,
        /// The parser's message.
        message: String,
    },
    /// None, or more than one, of `[drag]`, `[mobility]`, `[rotational_mobility]`.
    #[error(
        "{file}: give exactly one of the tables [drag], [mobility] or [rotational_mobility] (found {found})"
    )]
    MatrixSource {
        /// File name.
        file: String,
        /// What was found.
        found: String,
    },
    /// Wrong number of rows or of entries in a row.
    #[error("{file}: line {line}: {what} must be {expected}×{expected}, but {detail}")]
    Shape {
        /// File name.
        file: String,
        /// Line of the matrix (or the offending row).
        line: usize,
        /// Which matrix.
        what: String,
        /// Expected size.
        expected: usize,
        /// What was found.
        detail: String,
    },
    /// A NaN, an infinity or an unparsable number.
    #[error("{file}: line {line}: {what} has a non-finite or unreadable entry `{text}`; write a finite decimal number")]
    NonFinite {
        /// File name.
        file: String,
        /// Line.
        line: usize,
        /// Which quantity.
        what: String,
        /// The text found.
        text: String,
    },
    /// A matrix that must be (nearly) symmetric is not.
    #[error(
        "{what} is not symmetric: ‖X − Xᵀ‖/‖X‖ = {asymmetry:.3e} exceeds the tolerance {tolerance:.1e}; check the matrix for transposed or mistyped entries"
    )]
    Asymmetric {
        /// Which matrix.
        what: String,
        /// Relative asymmetry.
        asymmetry: f64,
        /// Allowed.
        tolerance: f64,
    },
    /// A matrix that must be positive definite is not.
    #[error(
        "{what} is not positive definite (smallest eigenvalue of its symmetric part {min_eigenvalue:.3e}); a drag or mobility matrix of a rigid body must be — check signs and units"
    )]
    NotPositiveDefinite {
        /// Which matrix.
        what: String,
        /// Smallest eigenvalue of the symmetric part.
        min_eigenvalue: f64,
    },
    /// The drag matrix cannot be inverted.
    #[error("{what} is singular to working precision; a rigid body's drag matrix is invertible")]
    Singular {
        /// Which matrix.
        what: String,
    },
    /// The magnetic moment is zero, NaN or infinite.
    #[error("the magnetic moment {moment:?} is {problem}; give a finite non-zero vector in the body frame")]
    BadMoment {
        /// As given.
        moment: [f64; 3],
        /// `zero`, `not finite`, …
        problem: String,
    },
    /// σ₁ = σ₂: the singular frames and ζ are undefined.
    #[error(
        "the two non-zero singular values of P = M₂₂[m×] coincide (σ₁ = {sigma1:.6e}, σ₂ = {sigma2:.6e}, relative gap {gap:.1e} < {tolerance:.0e}): β₁, β₂, η₁, η₂ and ζ are undefined, and so are the claims that use them"
    )]
    DegenerateSingularValues {
        /// Larger singular value.
        sigma1: f64,
        /// Smaller singular value.
        sigma2: f64,
        /// (σ₁ − σ₂)/σ₁.
        gap: f64,
        /// Threshold.
        tolerance: f64,
    },
    /// σ₂ ≈ 0: P has rank below 2.
    #[error(
        "P = M₂₂[m×] has rank below 2 (σ₂/σ₁ = {ratio:.1e} < {tolerance:.0e}): the body does not turn about some axis ⊥ m; check M₂₂"
    )]
    RankDeficient {
        /// σ₂/σ₁.
        ratio: f64,
        /// Threshold.
        tolerance: f64,
    },
    /// A validation error of the matrix or the moment, with the file and the
    /// line of the table it comes from ([`SwimmerError::root`] gives the
    /// error itself).
    #[error("{file}: line {line}: {error}")]
    InFile {
        /// File.
        file: String,
        /// Line of the matrix or of the moment.
        line: usize,
        /// The error (not a `source`: the message already contains it).
        error: Box<SwimmerError>,
    },
    /// No shipped swimmer of that name and no such file.
    #[error("unknown swimmer `{name}`: not a shipped swimmer ({known}) and not a readable file")]
    Unknown {
        /// As given.
        name: String,
        /// Shipped names.
        known: String,
    },
    /// A bad plain-matrix file for `swimmer new`.
    #[error("{file}: line {line}: {message}")]
    MatrixFile {
        /// File.
        file: String,
        /// Line.
        line: usize,
        /// Problem.
        message: String,
    },
}

/// Problems with the control parameters (a, ψ).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParamError {
    /// a ≤ 0 or not finite.
    #[error("the Mason number a = {0} must be finite and > 0")]
    Mason(f64),
    /// ψ outside (0, π).
    #[error("the cone angle ψ = {0} must lie in the open interval (0, π) (radians)")]
    Psi(f64),
    /// A precision outside the supported range.
    #[error("precision {0} bits is outside 53 … 65536")]
    Precision(u32),
    /// A tolerance that is not in (0, 1).
    #[error("tolerance {0} must lie in (0, 1)")]
    Tolerance(f64),
}

impl SwimmerError {
    /// The error without the file and line of [`SwimmerError::InFile`].
    pub fn root(&self) -> &SwimmerError {
        match self {
            SwimmerError::InFile { error, .. } => error.root(),
            other => other,
        }
    }
}

/// Problems during integration.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum IntegrationError {
    /// The step budget ran out.
    #[error(
        "integration stopped after {max_steps} steps at t = {t_reached:.6e} (target {t_end:.6e}); raise --max-steps or loosen the tolerance"
    )]
    MaxSteps {
        /// Budget.
        max_steps: usize,
        /// Time reached.
        t_reached: f64,
        /// Target time.
        t_end: f64,
    },
    /// A tolerance finer than the arithmetic can resolve: the integrator
    /// would either underflow its step or silently return an error above
    /// the tolerance, so it refuses to start.
    #[error(
        "tolerance 10^{tol_log10:.2} is below what {bits}-bit arithmetic resolves (smallest accepted: 10^{floor_log10:.2}); loosen it, or integrate with the MPFR Taylor method at a higher --precision"
    )]
    ToleranceBelowPrecision {
        /// log₁₀ of the tolerance asked (a logarithm: MPFR tolerances
        /// underflow f64).
        tol_log10: f64,
        /// Working precision in bits.
        bits: u32,
        /// log₁₀ of the smallest tolerance accepted at this precision.
        floor_log10: f64,
    },
    /// The step size fell below the resolution of t.
    #[error(
        "step size underflow at t = {t:.6e} (h = {h:.3e}): the tolerance {tol:.1e} cannot be met at this precision; loosen it or raise --precision"
    )]
    StepSizeUnderflow {
        /// Time.
        t: f64,
        /// Step.
        h: f64,
        /// Tolerance asked.
        tol: f64,
    },
    /// The state became NaN or infinite.
    #[error("the solution became non-finite at t = {t:.6e}")]
    NonFinite {
        /// Time.
        t: f64,
    },
    /// The wall-clock budget ran out.
    #[error("time budget of {seconds} s exhausted at t = {t_reached:.6e}; raise --timeout")]
    Timeout {
        /// Budget.
        seconds: f64,
        /// Time reached.
        t_reached: f64,
    },
    /// An initial condition of the wrong size or not on the manifold.
    #[error("bad initial state: {0}")]
    InitialState(String),
    /// No period could be found.
    #[error("no period found: {0}")]
    NoPeriod(String),
    /// A request whose estimated cost exceeds the budget, refused before
    /// the integration (the estimate is from the step rate measured on a
    /// short probe run).
    #[error(
        "refused: reaching t = {t_end:.3e} would take about {estimated_steps:.2e} steps ({estimated_seconds:.1e} s), beyond the budget ({max_steps} steps, {timeout}); {hint}"
    )]
    OutOfReach {
        /// Time the request needs.
        t_end: f64,
        /// Estimated steps.
        estimated_steps: f64,
        /// Estimated wall-clock seconds.
        estimated_seconds: f64,
        /// The step budget.
        max_steps: usize,
        /// The time budget, in words.
        timeout: String,
        /// What to do instead.
        hint: String,
    },
}

/// Problems running a claim.
#[derive(Debug, Error)]
pub enum ClaimError {
    /// Unknown claim id.
    #[error("unknown claim `{0}`; `magswim claims` lists them")]
    Unknown(String),
    /// The claim does not apply at this point (outside its regime).
    #[error("claim {claim} does not apply here: {reason}")]
    NotApplicable {
        /// Claim id.
        claim: String,
        /// Why.
        reason: String,
    },
    /// The measurement ran but did not complete (a fit or a Newton
    /// iteration failed, a matrix was singular, too few samples).
    #[error("the measurement of {claim} did not complete: {reason}")]
    Measurement {
        /// Claim id.
        claim: String,
        /// What failed.
        reason: String,
    },
    /// Bad parameters.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// Integration failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    /// Swimmer problem.
    #[error(transparent)]
    Swimmer(#[from] SwimmerError),
}
