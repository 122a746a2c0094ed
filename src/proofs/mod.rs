//! Exact proofs of the algebraic claims, for every swimmer.
//!
//! Each step ([`STEPS`]) takes one claim's formula — through the claim
//! module's own generic functions where it has them — evaluates it on the
//! generic swimmer of [`crate::exact::swimmer`] with exact rational
//! functions, and checks that what must vanish vanishes: identically (an
//! identity) or to the claimed order in ε (an expansion). A printed formula
//! that is false leaves a nonzero remainder, reported with its leading term
//! and a rational point where it does not vanish.
//!
//! [`apply`] folds the results into a verification report: an identity
//! claim with a proof becomes `proved` (its numeric residual kept in the
//! reason); an asymptotic claim gets `derivation: proved` when its predicted
//! formula follows exactly from the lower-order solution (`refuted` when the
//! algebra shows it does not). The numeric verdict of an asymptotic claim is
//! untouched: the algebra proves the formula, the numbers its order.

pub mod check;
pub mod errata;
pub mod steps;

use std::sync::OnceLock;
use std::time::Instant;

use rayon::prelude::*;

use crate::claims::ClaimKind;
use crate::claims::engine::{ClaimResult, Verdict};
use crate::exact::sym;

pub use check::Outcome;

/// One proof step: the claim it is about, what it proves, and the test of
/// `tests/proofs.rs` that runs it.
pub struct Step {
    /// The claim id.
    pub claim: &'static str,
    /// What is proved.
    pub statement: &'static str,
    /// The test in `tests/proofs.rs`.
    pub test: &'static str,
    /// The proof.
    pub run: fn() -> Outcome,
}

macro_rules! step {
    ($claim:expr, $test:expr, $stmt:expr, $run:expr) => {
        Step { claim: $claim, test: $test, statement: $stmt, run: $run }
    };
}

/// Every step, in registry order of the claims.
pub static STEPS: &[Step] = &[
    step!("swimmer/svd-frames", "svd_frames", "Pm = 0, Pᵀadj(M₂₂)m = 0, (Pβ₁)×(Pβ₂) = adj(M₂₂)m for every symmetric M₂₂ and right-handed orthonormal β; the generic swimmer is consistent (Pβᵢ = σᵢηᵢ, Pᵀηᵢ = σᵢβᵢ, M₂₂ symmetric, M₂₂[m×] = P)", steps::svd_frames),
    step!("swimmer/iota-zeta", "iota_zeta", "cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂) = η₀ with cos ι = β₀·η₀, sin ι sin ζ = β₁·η₀, −sin ι cos ζ = β₂·η₀, and sin²ι = 1 − cos²ι", steps::iota_zeta),
    step!("low-a/pb1", "pb1", "the printed P B⁽¹⁾ is ⊥ η₀ and solves P B⁽¹⁾ × β₀ = e₃⁽⁰⁾ × β₀ (lowafourthagain), which fixes it", steps::pb1),
    step!("low-a/lambda-ode", "lambda_ode", "on the cone (deflambdalowa), de₃⁽⁰⁾/dT = −(P B⁽¹⁾) × e₃⁽⁰⁾ with dλ/dT = cos ψ − sin ψ tan ι sin(λ − ζ)", steps::lambda_ode),
    step!("high-a/g1", "g1", "−⟨P B⋆⟩_T = −cos ψ P c₃ (exact average over T)", steps::g1),
    step!("high-a/u1", "u1", "∂_T u⁽¹⁾ = −P B⋆ − g⁽¹⁾ and ⟨u⁽¹⁾⟩_T = 0 for the printed u⁽¹⁾", steps::u1),
    step!("high-a/g2", "g2", "⟨right side of (highaexp2)⟩_T = (g2), and (g2) on (fasbetas) = ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂η₀)", steps::g2),
    step!("high-a/x-equilibrium", "x_equilibrium", "the printed x solves ẋ₁ = ẋ₂ = 0 of (govguideo1), equals Cramer's and the pseudo-inverse solution, with the printed components", steps::x_equilibrium),
    step!("high-a/tau1", "tau1_high_a", "ς h(f₁)·f₂ at the printed x is −ς σ₁σ₂ sin²ψ/(2 cos ι), independent of τ", steps::tau1_high_a),
    step!("small-psi/rhs-expansion", "rhs_expansion_printed", "exact − printed right side = −(cos ψ − ς(1 + ε²/2))(Pe₃)×eᵢ, which is O(ε²) only", || steps::rhs_expansion(true)),
    step!("small-psi/rhs-expansion/corrected", "rhs_expansion_corrected", "exact − corrected right side = −(cos ψ − ς(1 − ε²/2))(Pe₃)×eᵢ = O(ε⁴)", || steps::rhs_expansion(false)),
    step!("small-psi/zeroth-sol", "zeroth_sol_printed", "the printed ε terms of (smallpsi-zeroth-sol) against the Taylor expansion of e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾)", || steps::zeroth_sol(false)),
    step!("small-psi/zeroth-sol/corrected", "zeroth_sol_corrected", "e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾) = e⁽⁰⁾(τ⁽⁰⁾) + ετ⁽¹⁾∂_τe⁽⁰⁾(τ⁽⁰⁾) + O(ε²) on β₁, β₂", || steps::zeroth_sol(true)),
    step!("small-psi/first-order-eq", "first_order_eq_printed", "the O(ε) part of −P B on the expanded frame against the printed right side −ςP(u⁽¹⁾ × β₀) − P n(φ)", || steps::first_order_eq(false)),
    step!("small-psi/first-order-eq/corrected", "first_order_eq_corrected", "the O(ε) part of −P B on the expanded frame is −P(u⁽¹⁾ × β₀) − P n(φ), and the frame's O(ε) angular velocity is u̇⁽¹⁾ + ςτ̇⁽¹⁾β₀", || steps::first_order_eq(true)),
    step!("small-psi/u1", "u1_small_psi", "the printed u⁽¹⁾ solves the β₁, β₂ components of the corrected first-order equation, for every 2×2 A", steps::u1_small_psi),
    step!("small-psi/tau1", "tau1_small_psi_printed", "the printed τ̃₁, τ̃₂ against the β₀ component of the first-order equation (they are the negatives of the solution)", || steps::tau1_small_psi(false)),
    step!("small-psi/tau1/corrected", "tau1_small_psi_corrected", "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with the corrected τ̃ solves the β₀ component of the first-order equation", || steps::tau1_small_psi(true)),
    step!("small-psi/second-order-eq", "second_order_eq_printed", "the printed second-order equation against the O(ε²) angular velocity of the expanded frame and the O(ε²) part of −P B", || steps::second_order_eq(false)),
    step!("small-psi/second-order-eq/corrected", "second_order_eq_corrected", "the O(ε²) angular velocity of E = exp([η×])E₀(τ) is u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ and the O(ε²) part of −P B is −τ⁽¹⁾P n′(φ) − P(u⁽²⁾×β₀); the derived u⁽²⁾ solves the equation and d₂ = ⟨τ̇⁽²⁾⟩", || steps::second_order_eq(true)),
    step!("small-psi/det-identity", "det_identity", "det(a²I + A²) = (σ₁σ₂ cos ι)² + a² tr A² + a⁴ and det A = σ₁σ₂ cos ι", steps::det_identity),
    step!("small-psi/magnetic-frame", "magnetic_frame_first_order", "Qᵀm = R₃ᵀ(at + τ⁽⁰⁾)([0, 0, ς] + ε[−u₂, ςu₁, 0]) + O(ε²) on the expanded frame, for any u⁽¹⁾ ⊥ β₀ and τ⁽¹⁾", || steps::magnetic_frame(2, false)),
    step!("small-psi/second-order", "magnetic_frame_second_order_printed", "(smallpsi-m mag) with R₃ᵀ(at + τ⁽⁰⁾) against Qᵀm on the expanded frame to O(ε³)", || steps::magnetic_frame(3, false)),
    step!("small-psi/second-order/corrected", "magnetic_frame_second_order_corrected", "Qᵀm = R₃ᵀ(at + τ⁽⁰⁾ + ετ⁽¹⁾)(…) + O(ε³) on the expanded frame, for any u⁽¹⁾, u⁽²⁾ ⊥ β₀, τ⁽¹⁾, τ⁽²⁾", || steps::magnetic_frame(3, true)),
    step!("small-psi/circle-centre", "circle_centre_printed", "the printed centre against the exact φ-average of the first-order Qᵀm⊥", || steps::circle(true, false)),
    step!("small-psi/circle-centre/corrected", "circle_centre_corrected", "the corrected centre is the exact φ-average of the first-order Qᵀm⊥", || steps::circle(true, true)),
    step!("small-psi/circle-radius", "circle_radius_printed", "the printed radius² against the first-order curve's", || steps::circle(false, false)),
    step!("small-psi/circle-radius/corrected", "circle_radius_corrected", "|Qᵀm⊥(φ) − centre|² = r² for every φ: the first-order curve is exactly the circle of the corrected radius", || steps::circle(false, true)),
    step!("small-psi/field-magnetic-frame", "field_printed", "b = (ε, 0, ς√(1 − ε²)) against [ε, 0, ς(1 + ε²/2)]", || steps::field_magnetic_frame(true)),
    step!("small-psi/field-magnetic-frame/corrected", "field_corrected", "b = (ε, 0, ς√(1 − ε²)) = [ε, 0, ς(1 − ε²/2)] + O(ε⁴)", || steps::field_magnetic_frame(false)),
    step!("so3/expansion", "so3_frame_form", "the frame form eᵢ = eᵢ⁽⁰⁾ + εu⁽¹⁾×eᵢ⁽⁰⁾ + ε²(u⁽²⁾×eᵢ⁽⁰⁾ + ½u⁽¹⁾×(u⁽¹⁾×eᵢ⁽⁰⁾)) is the Taylor expansion of R′ = [u×]R, orthogonal to O(ε³)", || steps::so3_expansion(true)),
    step!("so3/expansion-matrix-form", "so3_matrix_printed", "the printed matrix form R⁽⁰⁾ + ε[u⁽¹⁾×]R⁽⁰⁾ + ε²[u⁽²⁾×]R⁽⁰⁾ against the Taylor expansion", || steps::so3_expansion(false)),
    step!("so3/expansion-matrix-form/corrected", "so3_matrix_corrected", "R⁽²⁾ = ([u⁽²⁾×] + ½[u⁽¹⁾×]²)R⁽⁰⁾", || steps::so3_expansion(true)),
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

/// Runs one step on this thread.
pub fn run_step(s: &Step) -> ProofResult {
    let t = Instant::now();
    sym::reset();
    let o = (s.run)();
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
pub fn apply(results: &mut [ClaimResult]) {
    for r in results.iter_mut() {
        let Some(p) = for_claim(&r.claim) else { continue };
        match (r.kind, p.verdict) {
            (ClaimKind::Identity, Verdict::Proved) => {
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
            (ClaimKind::Identity, Verdict::Refuted) => {
                r.reason = format!(
                    "refuted exactly: {}{}",
                    p.remainder.clone().unwrap_or_default(),
                    p.counterexample.as_ref().map(|c| format!("; at {c}")).unwrap_or_default()
                );
                r.verdict = Verdict::Refuted;
            }
            (ClaimKind::Identity, _) => {}
            (_, Verdict::Proved | Verdict::Refuted) => r.derivation = Some(p.verdict.name().into()),
            _ => {}
        }
    }
}
