//! The claims of the paper as functions, and the engine that checks them.
//!
//! A claim ([`Claim`]) knows its id (as in `CLAIMS.md`), the paper's label
//! and section, its statement, and its kind ([`ClaimKind`]): an asymptotic
//! statement with its parameter and order, an identity that must hold to the
//! working precision, a bound, a growth law, or a classification. It computes
//! the paper's prediction exactly as printed and measures the same quantity
//! from the dynamics ([`Measure`], generic over the precision).
//!
//! The engine ([`engine`]) turns measurements into verdicts: at one point
//! ([`engine::check`]) and over a convergence study ([`engine::study`]). The
//! thresholds are in [`crate::tolerances`] and derive from the claimed order
//! and the error estimates only.
//!
//! Claims live one module per section of the paper: [`model`] (section 2 and
//! appendix B), [`low_a`] (section 3), [`high_a`] (section 4), [`small_psi`]
//! (section 5), [`so3`] (appendix A) and [`numerics`] (section 6). The
//! registry ([`registry`]) lists them all.

/// A generic point for the algebraic claims (they do not depend on a or ψ).
pub(crate) const ANY: Point = Point { a: 1.0, psi: 1.0, eps: None };


pub mod engine;
pub mod equilibria;
pub mod high_a;
pub mod low_a;
pub mod model;
pub mod numerics;
pub mod point_reason;
pub mod power;
pub mod results;
pub mod rerun;
pub mod verdict;
pub mod regime;
pub mod table;
pub mod registry;
pub mod small_psi;
pub mod so3;

use crate::error::ClaimError;
pub use point_reason::PointReason;
pub use regime::OutOfRegime;
use crate::real::{Mpfr, Real};
use crate::sim::{Accuracy, Rungs, Sim, SimReal};
use crate::swimmer::Swimmer;

/// The small (or large) parameter of an asymptotic claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum AsymptoticParam {
    /// The Mason number a → 0.
    #[serde(rename = "a")]
    A,
    /// 1/a → 0 (large Mason number).
    #[serde(rename = "1/a")]
    InvA,
    /// ε = sin ψ → 0.
    #[serde(rename = "sin psi")]
    SinPsi,
    /// An expansion parameter ε of its own (appendix A).
    #[serde(rename = "eps")]
    Eps,
    /// Distance δ of ψ to the regime boundary π/2 ± ι.
    #[serde(rename = "delta psi")]
    DeltaPsi,
}

impl AsymptoticParam {
    /// Printable name.
    pub fn name(self) -> &'static str {
        match self {
            AsymptoticParam::A => "a",
            AsymptoticParam::InvA => "1/a",
            AsymptoticParam::SinPsi => "sin ψ",
            AsymptoticParam::Eps => "ε",
            AsymptoticParam::DeltaPsi => "δψ",
        }
    }
}

/// How the error between prediction and measurement is normed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorNorm {
    /// ‖pred − meas‖ / ‖meas‖.
    Relative,
    /// ‖pred − meas‖.
    Absolute,
}

/// What a claim asserts, and so how it is judged.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ClaimKind {
    /// prediction − measurement = O(paramᵒʳᵈᵉʳ).
    Asymptotic {
        /// The small parameter.
        param: AsymptoticParam,
        /// Claimed order.
        order: f64,
        /// Error norm.
        norm: ErrorNorm,
    },
    /// An algebraic identity: holds to the working precision or fails.
    Identity,
    /// The measurement stays below the predicted bound.
    Bound,
    /// The measured quantity grows like paramᵉˣᵖᵒⁿᵉⁿᵗ.
    Exponent {
        /// The parameter.
        param: AsymptoticParam,
        /// Claimed exponent.
        exponent: f64,
        /// `Some(k)` when the prediction is the measured quantity's leading
        /// term, with a relative error O(paramᵏ) that the theory behind the
        /// claim gives: a quantity that approaches its leading term (the
        /// relative error confirmed at order k) whose own exponent is the
        /// claimed one (fitted like the quantity's) has the claimed exponent
        /// in the limit, however long its pre-asymptotic range
        /// (`crate::claims::engine`, exponent claims).
        #[serde(skip_serializing_if = "Option::is_none")]
        leading_term: Option<f64>,
    },
    /// The measured label (e.g. "equilibrium" / "periodic") equals the predicted one.
    Classification,
}

impl ClaimKind {
    /// The claimed order or exponent, if any.
    pub fn claimed_order(&self) -> Option<f64> {
        match self {
            ClaimKind::Asymptotic { order, .. } => Some(*order),
            ClaimKind::Exponent { exponent, .. } => Some(*exponent),
            _ => None,
        }
    }
}

/// What the paper says, and where.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ClaimInfo {
    /// Stable id, as in `CLAIMS.md` (`low-a/period`).
    pub id: &'static str,
    /// The paper's `\label{}`(s).
    pub label: &'static str,
    /// Section of the paper.
    pub section: &'static str,
    /// One-line statement.
    pub statement: &'static str,
    /// How it is judged.
    pub kind: ClaimKind,
    /// For a `…/corrected` claim, the id of the printed claim it corrects.
    pub corrects: Option<&'static str>,
}

/// A point of parameter space.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Point {
    /// Mason number a.
    pub a: f64,
    /// Cone angle ψ.
    pub psi: f64,
    /// An extra expansion parameter, for claims that have one (appendix A).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
}

impl Point {
    /// (a, ψ).
    pub fn new(a: f64, psi: f64) -> Self {
        Point { a, psi, eps: None }
    }
    /// (a, ψ, ε).
    pub fn with_eps(a: f64, psi: f64, eps: f64) -> Self {
        Point { a, psi, eps: Some(eps) }
    }
}

/// A measurement at the working precision: the prediction as printed, the
/// same quantity measured, and error estimates the claim computes itself
/// (the spread of a period, the standard error of a fitted slope).
#[derive(Clone, Debug)]
pub struct Comparison<R> {
    /// Prediction.
    pub predicted: Vec<R>,
    /// Measurement.
    pub measured: Vec<R>,
    /// The measurement's own error estimate (absolute, in the units of the
    /// measured quantity), beyond the integration error the engine estimates
    /// by climbing the accuracy ladder.
    pub own_error: f64,
    /// For classifications: the predicted and the observed label.
    pub labels: Option<Labels>,
    /// Free remark shown in the report.
    pub note: Option<String>,
    /// The quantity itself, when the study judges a normalised version of
    /// it (blocks pooled with weights).
    pub physical: Option<Physical>,
    /// The number of components of one sample when the vectors are samples
    /// of one quantity (along a period, over blocks): component k of every
    /// sample is the same component of the quantity. 0: the components are
    /// unrelated. The power of a study flips a component of every sample.
    pub stride: usize,
    /// The prediction's terms (and the factors a misprint would touch), for
    /// the power of a study ([`Term`]); empty: the prediction is one term.
    pub terms: Vec<Term<R>>,
    /// What measured the point when it is not the rung's integrator (a
    /// classification read from the set of relative equilibria, where no
    /// integration runs); `None`: the rung's integrator, named by its
    /// accuracy label.
    pub method: Option<String>,
}

/// One term of a prediction, or one of its factors: the change of every
/// predicted component per unit relative change of it. For an additive term
/// that is the term itself; for a factor, the part of the prediction it
/// multiplies; for a phase, the derivative of the prediction along it times
/// the phase. The power of a study perturbs the prediction by δ times this
/// (a relative error δ in the term, to first order) and flips the term's
/// sign (the prediction minus twice this).
#[derive(Clone, Debug)]
pub struct Term<R> {
    /// Name, with the paper's notation (`ε τ⁽¹⁾ (phase)`).
    pub name: &'static str,
    /// Its contribution to each component of the prediction.
    pub values: Vec<R>,
}

/// A [`Term`] brought to f64, at one point of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct TermValues {
    /// Name.
    pub name: &'static str,
    /// Contribution to each component of the prediction.
    pub values: Vec<f64>,
}

/// What a classification observed: a label, or nothing decided within the
/// integration budget.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Observed {
    /// The observed label (`equilibrium`, `periodic`, …).
    Label(String),
    /// The long-time behaviour was not resolved.
    Unresolved,
}

impl Observed {
    /// From a label, `unresolved` being the undecided outcome of
    /// [`crate::classify::Behaviour::label`] and the campaign's summaries.
    pub fn from_label(label: &str) -> Self {
        if label == "unresolved" { Observed::Unresolved } else { Observed::Label(label.to_string()) }
    }
    /// The label as text (`unresolved` when undecided).
    pub fn as_str(&self) -> &str {
        match self {
            Observed::Label(l) => l,
            Observed::Unresolved => "unresolved",
        }
    }
}

/// The labels of a classification claim: what the paper predicts and what
/// the dynamics did. Serialised as the pair `[predicted, observed]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Labels {
    /// The predicted label.
    pub predicted: String,
    /// The observed one.
    pub observed: Observed,
}

impl Labels {
    /// Predicted and observed labels.
    pub fn new(predicted: impl Into<String>, observed: Observed) -> Self {
        Labels { predicted: predicted.into(), observed }
    }
}

impl serde::Serialize for Labels {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        (&self.predicted, self.observed.as_str()).serialize(s)
    }
}

/// A prediction and a measurement in the paper's units, beside the
/// normalised ones a study judges, and the normalisation.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Physical {
    /// Prediction, as the quantity itself.
    pub predicted: Vec<f64>,
    /// Measurement, as the quantity itself.
    pub measured: Vec<f64>,
    /// How the study's values are made from these.
    pub normalisation: String,
}

impl<R: Real> Comparison<R> {
    /// Scalar prediction and measurement.
    pub fn scalar(predicted: R, measured: R) -> Self {
        Comparison { predicted: vec![predicted], measured: vec![measured], own_error: 0.0, labels: None, note: None, physical: None, stride: 0, terms: Vec::new(), method: None }
    }
    /// Vector prediction and measurement.
    pub fn vector(predicted: Vec<R>, measured: Vec<R>) -> Self {
        Comparison { predicted, measured, own_error: 0.0, labels: None, note: None, physical: None, stride: 0, terms: Vec::new(), method: None }
    }
    /// With the measurement's own error estimate.
    pub fn with_own_error(mut self, e: f64) -> Self {
        self.own_error = e;
        self
    }
    /// With the number of components of one sample (see [`Comparison::stride`]).
    pub fn with_stride(mut self, n: usize) -> Self {
        self.stride = n;
        self
    }
    /// With the prediction's terms (see [`Term`]); each has one value per
    /// predicted component.
    pub fn with_terms(mut self, terms: Vec<Term<R>>) -> Self {
        debug_assert!(terms.iter().all(|t| t.values.len() == self.predicted.len()));
        self.terms = terms;
        self
    }
    /// With a note.
    pub fn with_note(mut self, n: impl Into<String>) -> Self {
        self.note = Some(n.into());
        self
    }
}

/// A measurement brought to f64 for the report, with the errors computed at
/// the working precision (an error of 10⁻⁴⁰ survives).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Compared {
    /// Prediction.
    pub predicted: Vec<f64>,
    /// Measurement.
    pub measured: Vec<f64>,
    /// Measurement as decimals with every digit the precision carries.
    pub measured_decimal: Vec<String>,
    /// pred − meas, component by component, computed at the working
    /// precision and then rounded (so an error of 10⁻⁴⁰ survives).
    pub difference: Vec<f64>,
    /// ‖pred − meas‖₂.
    pub abs_error: f64,
    /// abs_error / ‖meas‖₂ (abs_error when the measurement is 0).
    pub rel_error: f64,
    /// ‖meas‖₂.
    pub measured_norm: f64,
    /// Own error estimate.
    pub own_error: f64,
    /// Labels, for classifications.
    pub labels: Option<Labels>,
    /// Note.
    pub note: Option<String>,
    /// The quantity itself, when the study judges a normalised version.
    pub physical: Option<Physical>,
    /// Components per sample ([`Comparison::stride`]).
    pub stride: usize,
    /// The prediction's terms ([`Term`]).
    #[serde(skip)]
    pub terms: Vec<TermValues>,
    /// Working precision.
    pub bits: u32,
    /// What measured the point when it is not the rung's integrator
    /// ([`Comparison::method`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub method: Option<String>,
}

impl<R: Real> From<Comparison<R>> for Compared {
    fn from(r: Comparison<R>) -> Self {
        let zero = r.measured.first().or(r.predicted.first()).map(|x| x.zero_like()).unwrap_or_else(|| R::from_f64(0.0, 53));
        let mut d2 = zero.clone();
        let mut m2 = zero.clone();
        let mut difference = Vec::with_capacity(r.predicted.len());
        for (p, m) in r.predicted.iter().zip(&r.measured) {
            let d = p.clone() - m;
            d2.add_mul(&d, &d);
            m2.add_mul(m, m);
            difference.push(d.to_f64());
        }
        let abs = d2.sqrt();
        let mn = m2.sqrt();
        let rel = if mn > zero { abs.clone() / &mn } else { abs.clone() };
        let digits = zero.decimal_digits() + 2;
        Compared {
            predicted: r.predicted.iter().map(Real::to_f64).collect(),
            measured: r.measured.iter().map(Real::to_f64).collect(),
            measured_decimal: r.measured.iter().map(|x| x.to_decimal(digits)).collect(),
            difference,
            abs_error: abs.to_f64(),
            rel_error: rel.to_f64(),
            measured_norm: mn.to_f64(),
            own_error: r.own_error,
            labels: r.labels,
            note: r.note,
            physical: r.physical,
            stride: r.stride,
            terms: r.terms.iter().map(|t| TermValues { name: t.name, values: t.values.iter().map(Real::to_f64).collect() }).collect(),
            bits: zero.prec(),
            method: r.method,
        }
    }
}

/// A claim's measurement, generic over the precision. Implement this; the
/// blanket impl of [`Measured`] dispatches it to f64 or MPFR by accuracy.
pub trait Measure: Sync + Send {
    /// Prediction and measurement at `pt`, with `sim` at the accuracy chosen
    /// by the engine.
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError>;
    /// The formulas (or terms of one) the measurement itself uses: it
    /// integrates, subtracts, starts from or weights by them. Empty by
    /// default: the measurement does not depend on the formula under test.
    fn formula_uses(&self) -> &'static [FormulaUse] {
        &[]
    }
    /// The same measurement with the use `name` multiplied by `factor`
    /// everywhere the claim uses it (prediction and measurement); `None`
    /// for a use it does not have.
    fn planted(&self, name: &str, factor: f64) -> Option<Self>
    where
        Self: Sized,
    {
        let _ = (name, factor);
        None
    }
}

/// A formula, or a term of one, that a measurement uses
/// ([`Measure::formula_uses`]): re-judging fixed measurements cannot see an
/// error there, so the power of the study against it is measured by
/// re-running the study with the use changed ([`rerun::rerun_power`]).
#[derive(Clone, Copy, Debug)]
pub struct FormulaUse {
    /// Its name, as [`Measure::planted`] takes it.
    pub name: &'static str,
    /// What a re-run with it changed must give.
    pub role: power::UseRole,
}

/// Object-safe measurement at an accuracy.
pub trait Measured: Sync + Send {
    /// Runs the measurement at `acc`.
    fn measure_at(&self, sw: &Swimmer, pt: &Point, acc: Accuracy) -> Result<Compared, ClaimError>;
}

impl<M: Measure> Measured for M {
    fn measure_at(&self, sw: &Swimmer, pt: &Point, acc: Accuracy) -> Result<Compared, ClaimError> {
        match acc {
            Accuracy::Mpfr { .. } => {
                let sim = Sim::<Mpfr>::new(sw, acc)?;
                Ok(self.measure(&sim, pt)?.into())
            }
            _ => {
                let sim = Sim::<f64>::new(sw, acc)?;
                Ok(self.measure(&sim, pt)?.into())
            }
        }
    }
}

/// A claim of the paper.
pub trait Claim: Measured {
    /// What it says.
    fn info(&self) -> &ClaimInfo;
    /// `Ok` when `pt` lies in the claim's regime, else why not.
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime>;
    /// The value of the asymptotic parameter at `pt` (the x of the study).
    fn param_value(&self, sw: &Swimmer, pt: &Point) -> f64;
    /// The points of the convergence study (or of the sweep).
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point>;
    /// The points of a local study around `pt` used by `check`: by default
    /// the point itself and the asymptotic parameter doubled and quadrupled
    /// (see [`engine::check`]).
    fn local_points(&self, sw: &Swimmer, pt: &Point) -> Vec<Point> {
        let _ = sw;
        vec![*pt]
    }
    /// The rungs of the accuracy ladder its measurements may use: by
    /// default all of them, from DOP853 at 10⁻⁹ up.
    fn rungs(&self) -> Rungs {
        Rungs::ALL
    }
    /// The rungs a measurement at `pt` may use, given the rungs of its study
    /// (or of `check --precision`): by default those.
    fn rungs_at(&self, pt: &Point, rungs: Rungs) -> Rungs {
        let _ = pt;
        rungs
    }
    /// Whether re-judging the study's measurements against perturbed
    /// predictions is its power ([`power::PowerKind`]): by default yes; a
    /// claim whose measurement uses the formula under test says otherwise.
    fn power_kind(&self) -> power::PowerKind {
        power::PowerKind::Rejudged
    }
    /// The formulas its measurement uses ([`Measure::formula_uses`]).
    fn formula_uses(&self) -> &'static [FormulaUse] {
        &[]
    }
    /// The claim with the use `name` of its formula multiplied by `factor`
    /// ([`Measure::planted`]): a wrong claim, for the re-run power.
    fn planted(&self, name: &str, factor: f64) -> Option<Box<dyn Claim>> {
        let _ = (name, factor);
        None
    }
}
