//! Why one point of a study has its status: a typed reason with the numbers
//! that decided it, shown in the report as text ([`std::fmt::Display`]) and
//! serialised as that text.

use std::fmt;

use super::Observed;
use super::engine::Verdict;
use super::regime::OutOfRegime;
use crate::tolerances::{IDENTITY_ULPS, INTEGRATION_MARGIN};

/// Why a point of a study has its status.
#[derive(Clone, Debug, PartialEq)]
pub enum PointReason {
    /// Nothing to say: not judged yet, or a single measurement whose
    /// verdict comes from the study.
    None,
    /// The point is outside the claim's regime.
    OutOfRegime(OutOfRegime),
    /// The integration failed at this point.
    IntegrationFailed(String),
    /// The measurement did not complete (a singular matrix, a failed fit,
    /// a Newton iteration that did not converge).
    MeasurementFailed(String),
    /// The statement says nothing at this point (its measurement found no
    /// object to check, e.g. no relative equilibrium): not counted.
    NothingToCheck(String),
    /// The integration error is not [`INTEGRATION_MARGIN`] times below the
    /// error, even at the last rung of the ladder.
    Unresolved {
        /// The integration error, in the claim's norm.
        integration_error: f64,
        /// The error it is compared with.
        error: f64,
        /// The last rung tried.
        rung: String,
    },
    /// An asymptotic or exponent point whose error is resolved above the
    /// integration error (the study's fit judges it).
    Resolved,
    /// An identity's residual against its tolerance, [`IDENTITY_ULPS`] ulps
    /// at the working precision.
    Residual {
        /// ‖lhs − rhs‖.
        residual: f64,
        /// The tolerance.
        tolerance: f64,
        /// The working precision.
        bits: u32,
    },
    /// A bound against the measured quantity and its integration error.
    Bound {
        /// The measured quantity.
        measured: f64,
        /// The bound.
        bound: f64,
        /// The integration error of the measured quantity.
        integration_error: f64,
        /// The decision: `Confirmed` (measured + error ≤ bound), `Refuted`
        /// (measured − error > bound) or `Inconclusive`.
        verdict: Verdict,
    },
    /// A classification's predicted and observed labels.
    Labels {
        /// The predicted label.
        predicted: String,
        /// What the dynamics did.
        observed: Observed,
    },
    /// A classification whose measurement gave no labels.
    NoLabels,
    /// The prediction is not a real number at a point of the claim's regime
    /// (a negative radicand, a division by zero) while the measurement is:
    /// the formula predicts nothing there, which refutes it.
    UndefinedPrediction {
        /// Components of the prediction that are NaN or infinite.
        undefined: usize,
        /// Components of the prediction.
        components: usize,
    },
}

impl PointReason {
    /// Whether there is nothing to say.
    pub fn is_empty(&self) -> bool {
        matches!(self, PointReason::None)
    }
    /// Whether the point was not measured (outside the regime, nothing to
    /// check there, or the integration or the measurement failed).
    pub fn is_failure(&self) -> bool {
        matches!(
            self,
            PointReason::OutOfRegime(_) | PointReason::NothingToCheck(_) | PointReason::IntegrationFailed(_) | PointReason::MeasurementFailed(_)
        )
    }
}

impl fmt::Display for PointReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PointReason::None => Ok(()),
            PointReason::OutOfRegime(why) => write!(f, "outside the claim's regime: {why}"),
            PointReason::IntegrationFailed(e) => write!(f, "integration failed: {e}"),
            PointReason::MeasurementFailed(e) => write!(f, "the measurement did not complete: {e}"),
            PointReason::NothingToCheck(why) => f.write_str(why),
            PointReason::Unresolved { integration_error, error, rung } => write!(
                f,
                "integration error {integration_error:.2e} is not {INTEGRATION_MARGIN:.0e}× below the error {error:.2e}, even at {rung}"
            ),
            PointReason::Resolved => f.write_str("error resolved"),
            PointReason::Residual { residual, tolerance, bits } => {
                if residual <= tolerance {
                    write!(f, "residual {residual:.2e} ≤ {tolerance:.1e} ({IDENTITY_ULPS:.0e} ulps at {bits} bits)")
                } else {
                    write!(f, "residual {residual:.3e} exceeds {tolerance:.1e} ({IDENTITY_ULPS:.0e} ulps at {bits} bits)")
                }
            }
            PointReason::Bound { measured, bound, integration_error, verdict } => match verdict {
                Verdict::Confirmed => write!(f, "{measured:.4e} ≤ bound {bound:.4e}"),
                Verdict::Refuted => write!(f, "{measured:.4e} exceeds the bound {bound:.4e}"),
                _ => write!(f, "{measured:.4e} is within the integration error {integration_error:.1e} of the bound {bound:.4e}"),
            },
            PointReason::Labels { predicted, observed: Observed::Unresolved } => {
                write!(f, "predicted {predicted}, the long-time behaviour is unresolved")
            }
            PointReason::Labels { predicted, observed: Observed::Label(l) } if predicted == l => write!(f, "{l}, as predicted"),
            PointReason::Labels { predicted, observed: Observed::Label(l) } => write!(f, "predicted {predicted}, measured {l}"),
            PointReason::NoLabels => f.write_str("no labels"),
            PointReason::UndefinedPrediction { undefined, components } => write!(
                f,
                "the prediction is not a real number here ({undefined} of {components} components NaN or infinite) while the measurement is"
            ),
        }
    }
}

impl serde::Serialize for PointReason {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texts() {
        assert_eq!(PointReason::None.to_string(), "");
        assert_eq!(PointReason::Resolved.to_string(), "error resolved");
        let r = PointReason::Residual { residual: 1e-20, tolerance: 1e-14, bits: 53 };
        assert!(r.to_string().starts_with("residual 1.00e-20 ≤"), "{r}");
        let r = PointReason::Residual { residual: 1e-10, tolerance: 1e-14, bits: 53 };
        assert!(r.to_string().contains("exceeds"), "{r}");
        let l = PointReason::Labels { predicted: "periodic".into(), observed: Observed::Label("periodic".into()) };
        assert_eq!(l.to_string(), "periodic, as predicted");
        let l = PointReason::Labels { predicted: "periodic".into(), observed: Observed::Unresolved };
        assert!(l.to_string().contains("unresolved"));
        assert!(PointReason::MeasurementFailed("x".into()).is_failure());
        assert!(!PointReason::Resolved.is_failure());
    }
}
