//! The results of a claim's study: the verdict, each point's numbers, the
//! claim's result with its fit, its certificate and its power. Types only:
//! the rules that make them are in [`super::verdict`], the study runner in
//! [`super::engine`], the power in [`super::power`].

use super::{ClaimKind, PointReason};
use crate::fit::PowerFit;



/// A verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The numbers agree with the claim at its order.
    Confirmed,
    /// The numbers disagree beyond what the order allows.
    Refuted,
    /// The claim applies, but the numbers cannot decide (integration error,
    /// too few resolved points, a fit too noisy to judge).
    Inconclusive,
    /// The claim does not apply here: the point is outside its regime, or
    /// the statement is about another swimmer.
    #[serde(rename = "not-applicable")]
    NotApplicable,
    /// Proved exactly, for every swimmer in the claim's domain (exact
    /// rational-function algebra, not a sample).
    Proved,
    /// The exact proof and the measurement disagree (proved for every
    /// swimmer, refuted by the numbers here): one of them is defective.
    Contradiction,
}

impl Verdict {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Confirmed => "confirmed",
            Verdict::Refuted => "refuted",
            Verdict::Inconclusive => "inconclusive",
            Verdict::NotApplicable => "not-applicable",
            Verdict::Proved => "proved",
            Verdict::Contradiction => "contradiction",
        }
    }
}

/// One evaluated point.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PointResult {
    /// a.
    pub a: f64,
    /// ψ.
    pub psi: f64,
    /// ε, for claims that have one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
    /// Value of the asymptotic parameter.
    pub param: f64,
    /// Prediction.
    pub predicted: Vec<f64>,
    /// Measurement.
    pub measured: Vec<f64>,
    /// Measurement with every digit of its precision.
    pub measured_decimal: Vec<String>,
    /// pred − meas by component, computed at the working precision.
    #[serde(skip)]
    pub difference: Vec<f64>,
    /// Components per sample of the vectors (0: unrelated components).
    #[serde(skip)]
    pub stride: usize,
    /// The prediction's terms, for the power of the study (empty: the
    /// prediction is one term).
    #[serde(skip)]
    pub terms: Vec<super::TermValues>,
    /// ‖pred − meas‖.
    pub abs_error: f64,
    /// ‖pred − meas‖/‖meas‖.
    pub rel_error: f64,
    /// Integration error estimate, in the claim's norm (absolute or relative).
    pub integration_error: f64,
    /// The rung that produced the reported value.
    pub accuracy: String,
    /// Whether the error is resolved above the integration error.
    pub resolved: bool,
    /// This point's verdict (for point-wise kinds) or its status.
    pub verdict: Verdict,
    /// Why, with the numbers that decided it.
    pub reason: PointReason,
    /// Labels, for classifications.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub labels: Option<super::Labels>,
    /// Remark.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// The quantity itself, when `predicted` and `measured` are normalised.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub physical: Option<super::Physical>,
}

/// A claim's result: a study or a local check.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ClaimResult {
    /// Claim id.
    pub claim: String,
    /// Paper label.
    pub label: String,
    /// Section.
    pub section: String,
    /// Statement.
    pub statement: String,
    /// How it is judged.
    pub kind: ClaimKind,
    /// Verdict.
    pub verdict: Verdict,
    /// Why, in words.
    pub reason: String,
    /// Claimed order or exponent.
    pub claimed_order: Option<f64>,
    /// Fitted order or exponent.
    pub measured_order: Option<f64>,
    /// The fit.
    pub fit: Option<PowerFit>,
    /// Largest relative error over the points.
    pub max_rel_error: Option<f64>,
    /// The headline error: the largest relative error (relative claims),
    /// absolute error or residual (absolute and identity claims), or
    /// measured/bound (bounds); none for classifications.
    pub max_error: Option<f64>,
    /// What `max_error` is: `rel`, `abs`, `residual`, `of bound`.
    pub max_error_kind: String,
    /// Points.
    pub points: Vec<PointResult>,
    /// The printed claim this one corrects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub corrects: Option<String>,
    /// What the study's measurements would refute ([`super::power`]).
    pub power: Option<Power>,
    /// A certificate of the verdict, when asked for (`magswim verify
    /// --certify`; [`crate::validated::certify`]): a rigorous enclosure at
    /// one of the study's points, or an exact counterexample.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certificate: Option<Certificate>,
    /// Wall time in seconds.
    pub seconds: f64,
    /// For an asymptotic claim: `proved` when its predicted formula follows
    /// exactly from the lower-order solution, `refuted` when the exact
    /// algebra shows it does not (set by `crate::proofs::apply`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub derivation: Option<String>,
}

/// A certificate of a claim's verdict (`verify --certify`): an enclosure of
/// the true period by a validated integration (interval arithmetic,
/// Krawczyk) and hence of the printed formula's relative error (`kind`
/// "period"), or another validated or exact statement (`statement`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Certificate {
    /// "period", "exact" (a counterexample of exact algebra),
    /// "equilibrium" (a validated relative equilibrium), "integral-sign".
    pub kind: String,
    /// Whether `statement` is a theorem (false: the proof failed or was not
    /// attempted, and `statement` says why).
    pub proved: bool,
    /// What is proved, with its numbers.
    pub statement: String,
    /// Mason number of the point (null where the statement has none).
    pub a: f64,
    /// Cone angle of the point.
    pub psi: f64,
    /// Working precision of the enclosure.
    pub bits: u32,
    /// Lower end of the enclosure of the period (decimal).
    pub period_lo: String,
    /// Upper end of the enclosure of the period (decimal).
    pub period_hi: String,
    /// Lower bound of the formula's relative error (T_formula − T)/T.
    pub relative_error_lo: f64,
    /// Upper bound of the formula's relative error.
    pub relative_error_hi: f64,
    /// The bound the claim states at this point, if any.
    pub bound: Option<f64>,
    /// `proved`, `refuted (proved)`, `undecided` (against the bound), or
    /// `enclosed` (no bound: the error itself is enclosed); `failed: …` when
    /// the proof did not succeed, with its reason.
    pub decision: String,
}

/// How the power was measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum PowerKind {
    /// The measurements do not depend on the formula: re-judging them
    /// against perturbed predictions is the study's power.
    #[serde(rename = "re-judged")]
    Rejudged,
    /// The measurement uses the formula under test (subtracts it, is
    /// normalised by it, starts a Newton iteration from it): the power
    /// shown is that of re-judging the fixed measurements, which a wrong
    /// formula would also have moved.
    #[serde(rename = "formula-dependent")]
    FormulaDependent,
}

/// What a study refutes of one term of its prediction.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TermPower {
    /// The term.
    pub name: String,
    /// The smallest relative change of the term (both signs) refuted.
    pub smallest_relative_detected: Option<f64>,
    /// Whether negating the term is refuted.
    pub sign_flip_detected: bool,
    /// Whether a change of [`super::power::TERM_POWER_REQUIRED`] (both signs) is refuted:
    /// when not, the study cannot decide about this term (it extends towards
    /// the limit first, [`super::engine::extend_study`]).
    pub one_percent_detected: bool,
    /// The term is 0 at every point of the study (a symmetry): nothing to
    /// detect, not counted in the row's power.
    pub vanishes: bool,
}

/// What a study's measurements refute.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Power {
    /// The smallest relative change refuted (both signs) of the weakest term
    /// of the prediction (of the whole prediction when it has no terms), from
    /// [`RELATIVE_CHANGES`](super::power::RELATIVE_CHANGES); `None` when some term has no change refuted, or
    /// when the prediction is 0 everywhere.
    pub smallest_relative_detected: Option<f64>,
    /// The smallest relative change of the whole prediction refuted.
    pub whole_prediction_detected: Option<f64>,
    /// Sign flips of a prediction component that the study refutes.
    pub sign_flips_detected: usize,
    /// Sign flips tried (components not 0 everywhere).
    pub sign_flips: usize,
    /// Per term of the prediction.
    pub terms: Vec<TermPower>,
    /// For an exponent claim: the smallest shift of the claimed exponent
    /// (both signs) refuted, from [`EXPONENT_SHIFTS`](super::power::EXPONENT_SHIFTS).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smallest_exponent_shift_detected: Option<f64>,
    /// How the power was measured.
    pub kind: PowerKind,
    /// The verdict of the unperturbed re-judgement (must equal the study's).
    pub unperturbed: Verdict,
    /// For a claim whose measurement uses the formula: the studies re-run
    /// with each such use changed (`verify --rerun-power`; empty otherwise).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub rerun: Vec<RerunPower>,
}

/// How a measurement uses a formula ([`super::FormulaUse`]), and so what a
/// re-run with that use changed must give.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum UseRole {
    /// The measurement integrates, subtracts or starts from a formula the
    /// claim states: the claim changed there is a wrong claim, and its
    /// re-run study must refute it.
    #[serde(rename = "formula")]
    Formula,
    /// The measurement weights its blocks by a printed quantity: the
    /// verdict must not depend on the weight.
    #[serde(rename = "weight")]
    Weight,
}

/// One re-run of a study with a use of the formula changed
/// ([`super::Claim::planted`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RerunPower {
    /// The use of the formula changed.
    pub term: String,
    /// What the change must give.
    pub role: UseRole,
    /// The factor the term was multiplied by (−1: its sign flipped).
    pub factor: f64,
    /// The verdict of the re-run study (quick grid).
    pub verdict: Verdict,
    /// `Formula`: the re-run is refuted; `Weight`: its verdict is the
    /// unchanged study's.
    pub as_required: bool,
    /// Wall time of the re-run, seconds.
    pub seconds: f64,
}

impl Power {
    /// Short text for the report's "detects" column: `1e-3 ±4/4`, with the
    /// number of terms when there are several (`1e-3 ±4/4 5 terms`), and
    /// `exponent ±0.01` for exponent claims.
    pub fn short(&self) -> String {
        if let Some(d) = self.smallest_exponent_shift_detected {
            return format!("exponent ±{d}");
        }
        let rel = self.smallest_relative_detected.map(|d| format!("{d:.0e}")).unwrap_or_else(|| "—".into());
        let counted = self.terms.iter().filter(|t| !t.vanishes).count();
        let terms = if counted > 1 { format!(" {counted} terms") } else { String::new() };
        format!("{rel} ±{}/{}{terms}", self.sign_flips_detected, self.sign_flips)
    }
}
