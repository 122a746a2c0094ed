//! Exact proofs of the algebraic claims, for every swimmer.
//!
//! Each step ([`STEPS`]) evaluates one claim's formula — the `paper::`
//! function the claim's measurement compares with, handed to it in a
//! [`Formulas`] — on the generic swimmer of [`crate::exact::swimmer`] with
//! exact rational functions, and checks that what must vanish vanishes:
//! identically (an identity) or to the claimed order in ε (an expansion). A
//! printed formula that is false leaves a nonzero remainder, reported with
//! its leading term and a rational point where it does not vanish. Each
//! step states its hypotheses ([`Step::hypotheses`]): the reach of the
//! generic swimmer, the denominators that must not vanish, the regime.
//!
//! [`apply`] folds the results into a verification report: an identity
//! claim with a proof becomes `proved` (its numeric residual kept in the
//! reason); an asymptotic claim gets `derivation: proved` when its predicted
//! formula follows exactly from the lower-order solution (`refuted` when the
//! algebra shows it does not). A printed formula refuted exactly is
//! `refuted` on every swimmer, whatever the numbers say there; a proof that
//! the numbers refute is a `contradiction`. Otherwise the numeric verdict of
//! an asymptotic claim stands: the algebra proves the formula, the numbers
//! its order.

pub mod check;
pub mod errata;
pub mod formulas;
pub mod steps;

use std::sync::OnceLock;
use std::time::Instant;

use rayon::prelude::*;

use crate::claims::ClaimKind;
use crate::claims::engine::{ClaimResult, Verdict};
use crate::exact::sym;
use crate::paper::so3::Variant;

pub use check::Outcome;
pub use formulas::Formulas;

/// One proof step: the claim it is about, what it proves, the formulas it
/// evaluates, its hypotheses, and the test of `tests/proofs.rs` that runs it.
pub struct Step {
    /// The claim id.
    pub claim: &'static str,
    /// What is proved.
    pub statement: &'static str,
    /// The test in `tests/proofs.rs`.
    pub test: &'static str,
    /// The fields of [`Formulas`] the step evaluates (the `paper::`
    /// functions of the claim's measurement): a planted error in any of them
    /// refutes the step (`tests/proofs.rs`).
    pub uses: &'static [&'static str],
    /// Under what the statement holds.
    pub hypotheses: &'static [&'static str],
    /// The proof, on the given formulas.
    pub run: fn(&Formulas) -> Outcome,
}

macro_rules! step {
    ($claim:expr, $test:expr, $stmt:expr, $uses:expr, $hyp:expr, $run:expr) => {
        Step { claim: $claim, test: $test, statement: $stmt, uses: $uses, hypotheses: $hyp, run: $run }
    };
}

/// The generic swimmer's reach: what "every swimmer" means in a step on it.
pub const CHART: &str = "every swimmer, through the generic swimmer: H = [η₀ η₁ η₂] in the Cayley chart (every rotation but the half-turns) and σ₂ = −σ₁H₁₁/H₂₂ (H₂₂ ≠ 0), a dense set of swimmers; both sides are continuous in the swimmer, so the identity extends to the closure";
/// The ordering convention, which the algebra does not use.
pub const ORDERING: &str = "σ₁ ≥ σ₂ > 0 is the swimmer's convention; the identity does not use it (it holds for either order)";
/// A statement about any matrix and frame.
pub const ANY_P: &str = "any 3×3 matrix P and any three vectors (the identity is polynomial in their entries): no swimmer structure used";
/// The A-level data.
pub const A_LEVEL: &str = "every 2×2 A and β₀·Pβ₁, β₀·Pβ₂ (A-level data, which every swimmer's A and P have)";
/// The A-level data with symmetric A.
pub const A_SYMMETRIC: &str = "every symmetric 2×2 A, β₀·Pβ₁, β₀·Pβ₂ and σ₁ (σ₂ = √(tr A² + (β₀·Pβ₁)² + (β₀·Pβ₂)² − σ₁²), cos ι = det A/(σ₁σ₂)), reached by every swimmer by the lemmas on the generic swimmer; no scale is fixed";
/// The expansion regime of section 5.
pub const SMALL_PSI: &str = "regime: small ε = sin ψ, cos ψ = ς√(1 − ε²), ς = ±1; the statement is about the formal expansion (its convergence is the numbers' part)";
/// The regime of section 4.
pub const HIGH_A: &str = "regime: large a (ε = 1/a); the statement is about the averaged expansion, exact in T";
/// The regime of section 3.
pub const LOW_A: &str = "regime: small a; the statement is about the O(a) equation of the outer layer";

/// Every step, in registry order of the claims.
pub static STEPS: &[Step] = &[
    step!("swimmer/svd-frames", "svd_frames", "Pm = 0, Pᵀadj(M₂₂)m = 0, (Pβ₁)×(Pβ₂) = adj(M₂₂)m for every symmetric M₂₂ and right-handed orthonormal β; the generic swimmer is consistent (Pβᵢ = σᵢηᵢ, Pᵀηᵢ = σᵢβᵢ, M₂₂ symmetric, M₂₂[m×] = P)",
        &[], &["every symmetric M₂₂ and every rotation β (Cayley chart, closed by continuity)", CHART, ORDERING], |_| steps::svd_frames()),
    step!("swimmer/iota-zeta", "iota_zeta", "cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂) = η₀ with cos ι = β₀·η₀, sin ι sin ζ = β₁·η₀, −sin ι cos ζ = β₂·η₀ (swimmer::derived::iota_zeta_parts), sin²ι = 1 − cos²ι, and the claim's iota_zeta_components equals (β₀·η₀, β₁·η₀, β₂·η₀)",
        &["iota_zeta_components"], &[CHART, "sin ι ≠ 0 (η₀ ≠ β₀: ζ is defined)", ORDERING], steps::iota_zeta),
    step!("low-a/pb1", "pb1", "the claim's pb1_formula is ⊥ η₀ and solves P B⁽¹⁾ × β₀ = e₃⁽⁰⁾ × β₀ (lowafourthagain), which fixes it",
        &["pb1_formula"], &[CHART, "cos ι ≠ 0 (tan ι), sin ι ≠ 0 (ζ)", "the periodic side (on the cone)", LOW_A, ORDERING], steps::pb1),
    step!("low-a/lambda-ode", "lambda_ode", "on the cone (deflambdalowa), de₃⁽⁰⁾/dT = −(P B⁽¹⁾) × e₃⁽⁰⁾ with the claim's pb1_formula and dλ/dT = lambda_rate(c_k) = cos ψ − sin ψ tan ι sin(λ − ζ)",
        &["pb1_formula", "c_k", "lambda_rate"], &[CHART, "cos ι ≠ 0 (tan ι), sin ι ≠ 0 (ζ)", "the periodic side (on the cone)", LOW_A, ORDERING], steps::lambda_ode),
    step!("low-a/equilibrium", "low_a_equilibrium", "the claim's λ± = ζ + π/2 ± arccos(cos ψ cos ι/(sin ψ sin ι)) are zeros of dλ/dT = cos ψ − sin ψ tan ι sin(λ − ζ), with slope ∓k sin α (λ₋ stable, λ₊ unstable for k, sin α ≥ 0)",
        &["equilibrium_lambdas", "c_k", "lambda_rate"], &[CHART, "cos ι ≠ 0, sin ι ≠ 0, sin ψ ≠ 0", "the equilibrium side |cos ψ cos ι| ≤ sin ψ sin ι (arccos real); arccos on its principal branch, sin α ≥ 0", LOW_A, ORDERING], steps::low_a_equilibrium),
    step!("low-a/period", "low_a_period", "the claim's T_Q = 2π cos ι/(a√(cos(ι+ψ) cos(ι−ψ))) equals 2π/(a√(c² − k²)) with (c, k) of c_k, and (2/s) atan((c tan(μ/2) − k)/s) is an antiderivative of 1/(c − k sin μ)",
        &["period_formula", "c_k"], &[CHART, "cos ι ≠ 0, a ≠ 0, c² − k² ≠ 0", "the periodic side |cos ψ| cos ι > sin ψ sin ι (c² > k²); the increase 2π/s of the antiderivative over a period is analysis, not algebra", LOW_A, ORDERING], steps::low_a_period),
    step!("high-a/g1", "g1", "−⟨P B⋆⟩_T = −cos ψ P c₃ (exact average over T)",
        &["b_star", "g1_printed"], &[CHART, "any frame c (Cayley chart)", HIGH_A], steps::g1),
    step!("high-a/u1", "u1", "∂_T u⁽¹⁾ = −P B⋆ − g⁽¹⁾ and ⟨u⁽¹⁾⟩_T = 0 for the printed u⁽¹⁾",
        &["u1_printed", "g1_printed", "b_star"], &[CHART, "any frame c (Cayley chart)", HIGH_A], steps::u1),
    step!("high-a/g2", "g2", "⟨right side of (highaexp2)⟩_T = (g2), and (g2) on (fasbetas) = ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂η₀)",
        &["g2_printed", "g2_fasbetas_printed"], &[ANY_P, "for (fasbetas): the generic swimmer", CHART, HIGH_A], steps::g2),
    step!("high-a/x-equilibrium", "x_equilibrium", "the printed x solves ẋ₁ = ẋ₂ = 0 of (govguideo1), equals Cramer's and the pseudo-inverse solution, with the printed components",
        &["x_printed", "x_components_printed"], &[CHART, "cos ψ ≠ 0, σ₁σ₂ cos ι ≠ 0, f₃·η₀ ≠ 0 (the denominators of x and of the pseudo-inverse)", HIGH_A, ORDERING], steps::x_equilibrium),
    step!("high-a/tau1", "tau1_high_a", "ς h(f₁)·f₂ at the printed x is −ς σ₁σ₂ sin²ψ/(2 cos ι), independent of τ",
        &["tau1_printed", "x_printed", "g2_printed"], &[CHART, "cos ψ ≠ 0, cos ι ≠ 0, a ≠ 0", HIGH_A, ORDERING], steps::tau1_high_a),
    step!("small-psi/rhs-expansion", "rhs_expansion_printed", "exact − printed right side = −(cos ψ − ς(1 + ε²/2))(Pe₃)×eᵢ, which is O(ε²) only",
        &["rhs_expansion"], &[ANY_P, SMALL_PSI], |f| steps::rhs_expansion(f, true)),
    step!("small-psi/rhs-expansion/corrected", "rhs_expansion_corrected", "exact − corrected right side = −(cos ψ − ς(1 − ε²/2))(Pe₃)×eᵢ = O(ε⁴)",
        &["rhs_expansion"], &[ANY_P, SMALL_PSI], |f| steps::rhs_expansion(f, false)),
    step!("small-psi/zeroth-sol", "zeroth_sol_printed", "the printed ε terms of (smallpsi-zeroth-sol) against the Taylor expansion of e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾)",
        &["zeroth_sol"], &[CHART, "any τ⁽⁰⁾, τ⁽¹⁾", SMALL_PSI], |f| steps::zeroth_sol(f, false)),
    step!("small-psi/zeroth-sol/corrected", "zeroth_sol_corrected", "e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾) = e⁽⁰⁾(τ⁽⁰⁾) + ετ⁽¹⁾∂_τe⁽⁰⁾(τ⁽⁰⁾) + O(ε²) on β₁, β₂",
        &["zeroth_sol"], &[CHART, "any τ⁽⁰⁾, τ⁽¹⁾", SMALL_PSI], |f| steps::zeroth_sol(f, true)),
    step!("small-psi/first-order-eq", "first_order_eq_printed", "the O(ε) part of −P B on the expanded frame against the printed right side −ςP(u⁽¹⁾ × β₀) − P n(φ)",
        &["first_order_rhs"], &[CHART, "any u⁽¹⁾ ⊥ β₀ and τ⁽¹⁾ (a jet)", SMALL_PSI], |f| steps::first_order_eq(f, false)),
    step!("small-psi/first-order-eq/corrected", "first_order_eq_corrected", "the O(ε) part of −P B on the expanded frame is −P(u⁽¹⁾ × β₀) − P n(φ), and the frame's O(ε) angular velocity is u̇⁽¹⁾ + ςτ̇⁽¹⁾β₀",
        &["first_order_rhs"], &[CHART, "any u⁽¹⁾ ⊥ β₀ and τ⁽¹⁾ (a jet)", SMALL_PSI], |f| steps::first_order_eq(f, true)),
    step!("small-psi/u1", "u1_small_psi", "the printed u⁽¹⁾ solves the β₁, β₂ components of the corrected first-order equation, for every 2×2 A",
        &["first_order"], &[A_LEVEL, "det(a²I + A²) ≠ 0", SMALL_PSI], steps::u1_small_psi),
    step!("small-psi/tau1", "tau1_small_psi_printed", "the printed τ̃₁, τ̃₂ against the β₀ component of the first-order equation (they are the negatives of the solution)",
        &["tau_tilde"], &[A_LEVEL, "det(a²I + A²) ≠ 0, a ≠ 0", SMALL_PSI], |f| steps::tau1_small_psi(f, false)),
    step!("small-psi/tau1/corrected", "tau1_small_psi_corrected", "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with the corrected τ̃ solves the β₀ component of the first-order equation",
        &["tau_tilde"], &[A_LEVEL, "det(a²I + A²) ≠ 0, a ≠ 0", "u⁽¹⁾ any first-order tilt of the FirstOrder form (its equation is small-psi/u1's)", SMALL_PSI], |f| steps::tau1_small_psi(f, true)),
    step!("small-psi/second-order-eq", "second_order_eq_printed", "the O(ε²) part of −P B on the expanded frame against what the printed second-order equation predicts for it",
        &["second_order_predicted_printed", "second_order_angular_velocity"], &["any P with Pβ₀ = 0", "any u⁽¹⁾, u⁽²⁾ ⊥ β₀, τ⁽¹⁾, τ̇⁽¹⁾, τ⁽²⁾ (a jet)", SMALL_PSI], |f| steps::second_order_eq(f, false)),
    step!("small-psi/second-order-eq/corrected", "second_order_eq_corrected", "the O(ε²) angular velocity of E = exp([η×])E₀(τ) is u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ and the O(ε²) part of −P B is −τ⁽¹⁾P n′(φ) − P(u⁽²⁾×β₀); the derived u⁽²⁾ solves the equation and d₂ = ⟨τ̇⁽²⁾⟩",
        &["second_order_rhs_corrected", "second_order_angular_velocity", "second_order"], &["any P with Pβ₀ = 0", "any u⁽¹⁾, u⁽²⁾ ⊥ β₀, τ⁽¹⁾, τ⁽²⁾ and their rates (a jet)", "for the solution: every symmetric A, det A ≠ 0, det(A² + 4a²I) ≠ 0, det(a²I + A²) ≠ 0, a ≠ 0", SMALL_PSI], |f| steps::second_order_eq(f, true)),
    step!("small-psi/det-identity", "det_identity", "det(a²I + A²) = (σ₁σ₂ cos ι)² + a² tr A² + a⁴ and det A = σ₁σ₂ cos ι",
        &["det_identity_sides"], &[CHART, ORDERING], steps::det_identity),
    step!("small-psi/magnetic-frame", "magnetic_frame_first_order", "Qᵀm = R₃ᵀ(at + τ⁽⁰⁾)([0, 0, ς] + ε[−u₂, ςu₁, 0]) + O(ε²) on the expanded frame, for any u⁽¹⁾ ⊥ β₀ and τ⁽¹⁾",
        &["m_inner", "m_phase"], &[CHART, "any u⁽¹⁾ ⊥ β₀ and τ⁽¹⁾", SMALL_PSI], |f| steps::magnetic_frame(f, 2, false)),
    step!("small-psi/second-order", "magnetic_frame_second_order_printed", "(smallpsi-m mag) with R₃ᵀ(at + τ⁽⁰⁾) against Qᵀm on the expanded frame to O(ε³)",
        &["m_inner", "m_phase"], &[CHART, "any u⁽¹⁾, u⁽²⁾ ⊥ β₀, τ⁽¹⁾, τ⁽²⁾", SMALL_PSI], |f| steps::magnetic_frame(f, 3, false)),
    step!("small-psi/second-order/corrected", "magnetic_frame_second_order_corrected", "Qᵀm = R₃ᵀ(at + τ⁽⁰⁾ + ετ⁽¹⁾)(…) + O(ε³) on the expanded frame, for any u⁽¹⁾, u⁽²⁾ ⊥ β₀, τ⁽¹⁾, τ⁽²⁾",
        &["m_inner", "m_phase"], &[CHART, "any u⁽¹⁾, u⁽²⁾ ⊥ β₀, τ⁽¹⁾, τ⁽²⁾", SMALL_PSI], |f| steps::magnetic_frame(f, 3, true)),
    step!("small-psi/circle-centre", "circle_centre_printed", "the printed centre against the exact φ-average of the first-order Qᵀm⊥",
        &["centre", "first_order", "m_first"], &[A_SYMMETRIC, "det(a²I + A²) ≠ 0", SMALL_PSI], |f| steps::circle(f, true, false)),
    step!("small-psi/circle-centre/corrected", "circle_centre_corrected", "the corrected centre is the exact φ-average of the first-order Qᵀm⊥",
        &["centre", "first_order", "m_first"], &[A_SYMMETRIC, "det(a²I + A²) ≠ 0", SMALL_PSI], |f| steps::circle(f, true, true)),
    step!("small-psi/circle-radius", "circle_radius_printed", "the printed radius² against the first-order curve's",
        &["radius", "first_order", "m_first"], &[A_SYMMETRIC, "det(a²I + A²) ≠ 0", SMALL_PSI], |f| steps::circle(f, false, false)),
    step!("small-psi/circle-radius/corrected", "circle_radius_corrected", "|Qᵀm⊥(φ) − centre|² = r² for every φ: the first-order curve is exactly the circle of the corrected radius",
        &["radius", "first_order", "m_first"], &[A_SYMMETRIC, "det(a²I + A²) ≠ 0", SMALL_PSI], |f| steps::circle(f, false, true)),
    step!("small-psi/field-magnetic-frame", "field_printed", "b = (ε, 0, ς√(1 − ε²)) against [ε, 0, ς(1 + ε²/2)] to O(ε³)",
        &["field_in_magnetic_frame"], &[SMALL_PSI], |f| steps::field_magnetic_frame(f, true)),
    step!("small-psi/field-magnetic-frame/corrected", "field_corrected", "b = (ε, 0, ς√(1 − ε²)) = [ε, 0, ς(1 − ε²/2)] + O(ε⁴)",
        &["field_in_magnetic_frame"], &[SMALL_PSI], |f| steps::field_magnetic_frame(f, false)),
    step!("so3/expansion", "so3_frame_form", "the frame form eᵢ = eᵢ⁽⁰⁾ + εu⁽¹⁾×eᵢ⁽⁰⁾ + ε²(u⁽²⁾×eᵢ⁽⁰⁾ + ½u⁽¹⁾×(u⁽¹⁾×eᵢ⁽⁰⁾)) is the Taylor expansion of R′ = [u×]R, orthogonal to O(ε³)",
        &["so3_expansion"], &["any R⁽⁰⁾ ∈ SO(3) (Cayley chart, closed by continuity), any u⁽¹⁾, u⁽²⁾", "regime: small ε (formal expansion)"], |f| steps::so3_expansion(f, Variant::FrameForm)),
    step!("so3/expansion-matrix-form", "so3_matrix_printed", "the printed matrix form R⁽⁰⁾ + ε[u⁽¹⁾×]R⁽⁰⁾ + ε²[u⁽²⁾×]R⁽⁰⁾ against the Taylor expansion",
        &["so3_expansion"], &["any R⁽⁰⁾ ∈ SO(3) (Cayley chart, closed by continuity), any u⁽¹⁾, u⁽²⁾", "regime: small ε (formal expansion)"], |f| steps::so3_expansion(f, Variant::MatrixFormPrinted)),
    step!("so3/expansion-matrix-form/corrected", "so3_matrix_corrected", "R⁽²⁾ = ([u⁽²⁾×] + ½[u⁽¹⁾×]²)R⁽⁰⁾",
        &["so3_expansion"], &["any R⁽⁰⁾ ∈ SO(3) (Cayley chart, closed by continuity), any u⁽¹⁾, u⁽²⁾", "regime: small ε (formal expansion)"], |f| steps::so3_expansion(f, Variant::MatrixFormCorrected)),
];

/// The result of one step.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ProofResult {
    /// Claim id.
    pub claim: String,
    /// `proved`, `refuted`, or `inconclusive` (a computation without exact form).
    pub verdict: Verdict,
    /// What the step proves.
    pub statement: String,
    /// The test of `tests/proofs.rs`.
    pub test: String,
    /// The `paper::` functions the step evaluates (fields of [`Formulas`]).
    pub evaluates: Vec<String>,
    /// Under what the statement holds.
    pub hypotheses: Vec<String>,
    /// What was checked.
    pub checked: Vec<String>,
    /// The remainder that does not vanish (refuted).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub remainder: Option<String>,
    /// A rational point where it does not vanish.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub counterexample: Option<String>,
    /// Why the step could not be completed (inconclusive).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    /// Terms of the largest polynomial the step produced.
    pub max_terms: usize,
    /// Its total degree (the largest degree of any product).
    pub max_degree: u32,
    /// Wall time.
    pub seconds: f64,
}

/// Runs one step on this thread, on the `paper::` functions.
pub fn run_step(s: &Step) -> ProofResult {
    run_step_with(s, &Formulas::paper())
}

/// Runs one step on the given formulas (the tests plant errors in them). A
/// computation that cannot go on (an exponent beyond the monomials' range, an
/// ordering of symbols) ends the step as not completed, with its message.
pub fn run_step_with(s: &Step, f: &Formulas) -> ProofResult {
    let t = Instant::now();
    sym::reset();
    let o = match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| (s.run)(f))) {
        Ok(o) => o,
        Err(e) => {
            let why = e.downcast_ref::<String>().cloned().or_else(|| e.downcast_ref::<&str>().map(|x| x.to_string()));
            Outcome { failure: Some(why.unwrap_or_else(|| "the computation stopped".into())), ..Default::default() }
        }
    };
    let sizes = sym::sizes();
    let verdict = if o.holds {
        Verdict::Proved
    } else if o.failure.is_some() {
        Verdict::Inconclusive
    } else {
        Verdict::Refuted
    };
    ProofResult {
        claim: s.claim.into(),
        verdict,
        statement: s.statement.into(),
        test: s.test.into(),
        evaluates: s.uses.iter().map(|u| format!("paper::{}", formulas::path_of(u))).collect(),
        hypotheses: s.hypotheses.iter().map(|h| h.to_string()).collect(),
        checked: o.checked,
        remainder: o.remainder,
        counterexample: o.counterexample,
        failure: o.failure,
        max_terms: sizes.max_terms,
        max_degree: sizes.max_degree,
        seconds: t.elapsed().as_secs_f64(),
    }
}

/// The steps whose claim id starts with `prefix` (all for ""), run in
/// parallel.
pub fn prove(prefix: &str) -> Vec<ProofResult> {
    STEPS.par_iter().filter(|s| s.claim.starts_with(prefix)).map(run_step).collect()
}

/// Every step's result, computed once per process (the proofs do not depend
/// on the swimmer).
pub fn all() -> &'static [ProofResult] {
    static ALL: OnceLock<Vec<ProofResult>> = OnceLock::new();
    ALL.get_or_init(|| prove(""))
}

/// The result for a claim, if it has a proof step.
pub fn for_claim(id: &str) -> Option<&'static ProofResult> {
    all().iter().find(|p| p.claim == id)
}

/// Folds the proofs into a report's results (see the module docs).
///
/// - A step proved and the numbers refute the claim here: `contradiction`
///   (one of the two is defective), never `proved`.
/// - An identity proved (and the numbers do not refute it): `proved`.
/// - A printed formula refuted exactly for generic swimmers: `refuted` on
///   every swimmer, with the remainder and the counterexample; when the
///   numbers do not refute it here, the reason says that the formula happens
///   to hold on this swimmer to the accuracy measured (a swimmer on which
///   the remainder vanishes, such as the helix with ζ = π for a wrong sign of
///   ζ).
/// - An asymptotic claim gets `derivation: proved` or `refuted` as well.
pub fn apply(results: &mut [ClaimResult]) {
    for r in results.iter_mut() {
        let Some(p) = for_claim(&r.claim) else { continue };
        apply_one(r, p);
    }
}

fn numeric_text(r: &ClaimResult) -> String {
    match r.max_error {
        Some(e) => format!("numerically {} on this swimmer (max {} {e:.2e}): {}", r.verdict.name(), r.max_error_kind, r.reason),
        None => format!("numerically {} on this swimmer: {}", r.verdict.name(), r.reason),
    }
}

/// Folds one proof into one result (see [`apply`]).
pub fn apply_one(r: &mut ClaimResult, p: &ProofResult) {
    let asymptotic = !matches!(r.kind, ClaimKind::Identity);
    if asymptotic && matches!(p.verdict, Verdict::Proved | Verdict::Refuted) {
        r.derivation = Some(p.verdict.name().into());
    }
    match p.verdict {
        Verdict::Proved if r.verdict == Verdict::Refuted => {
            r.reason = format!(
                "contradiction: proved exactly for every swimmer ({}) but {}",
                p.hypotheses.join("; "),
                numeric_text(r)
            );
            r.verdict = Verdict::Contradiction;
        }
        Verdict::Proved if !asymptotic => {
            let numeric = match r.max_error {
                Some(e) => format!("numerically {} at the sample swimmers (residual {e:.2e})", r.verdict.name()),
                None => format!("numerically {}", r.verdict.name()),
            };
            r.reason = format!(
                "proved exactly for every swimmer (largest polynomial {} terms, degree {}); {numeric}",
                p.max_terms, p.max_degree
            );
            r.verdict = Verdict::Proved;
        }
        Verdict::Refuted => {
            let exact = format!(
                "refuted exactly for generic swimmers: {}{}",
                p.remainder.clone().unwrap_or_default(),
                p.counterexample.as_ref().map(|c| format!("; at {c}")).unwrap_or_default()
            );
            let here = match r.verdict {
                Verdict::Refuted => String::new(),
                Verdict::Confirmed | Verdict::Proved => {
                    "; the formula happens to hold on this swimmer to the accuracy measured (its remainder vanishes or is below the study's power here)".into()
                }
                _ => String::new(),
            };
            r.reason = format!("{exact}{here}; {}", numeric_text(r));
            r.verdict = Verdict::Refuted;
        }
        _ => {}
    }
}
