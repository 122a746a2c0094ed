//! Errors of the worker thread and the Python exceptions they become.

use super::*;

/// An error on the worker thread, by the Python class it becomes
/// (`magswim._errors`).
#[derive(Debug)]
pub(crate) enum Failure {
    /// Bad input: `magswim.InputError` (a `ValueError`).
    Input(String),
    /// `magswim.IntegrationError`.
    Integration(String),
    /// `magswim.ClaimError`.
    Claim(String),
    /// `magswim.SurveyError`.
    Survey(String),
    /// `magswim.MagswimError` (an internal error: a panic of the core).
    Internal(String),
}

impl Failure {
    pub(crate) fn class(&self) -> (&'static str, &str) {
        match self {
            Failure::Input(m) => ("InputError", m),
            Failure::Integration(m) => ("IntegrationError", m),
            Failure::Claim(m) => ("ClaimError", m),
            Failure::Survey(m) => ("SurveyError", m),
            Failure::Internal(m) => ("MagswimError", m),
        }
    }

    pub(crate) fn into_py(self, py: Python<'_>) -> PyErr {
        let (name, msg) = self.class();
        let made = py.import("magswim._errors").and_then(|m| m.getattr(name)).and_then(|c| c.call1((msg.to_string(),)));
        match made {
            Ok(instance) => PyErr::from_value(instance),
            Err(e) => e,
        }
    }
}

impl From<SwimmerError> for Failure {
    fn from(e: SwimmerError) -> Self {
        Failure::Input(e.to_string())
    }
}

impl From<ParamError> for Failure {
    fn from(e: ParamError) -> Self {
        Failure::Input(e.to_string())
    }
}

impl From<magswim::parse::ParseError> for Failure {
    fn from(e: magswim::parse::ParseError) -> Self {
        // the core names the command line's flags; here they are arguments
        Failure::Input(e.to_string().replace("--q0", "q0").replace("--a ", "a ").replace("--psi ", "psi "))
    }
}

impl From<IntegrationError> for Failure {
    fn from(e: IntegrationError) -> Self {
        match e {
            // what the caller asked cannot start: bad input
            IntegrationError::InitialState(_) | IntegrationError::ToleranceBelowPrecision { .. } => Failure::Input(e.to_string()),
            _ => Failure::Integration(e.to_string()),
        }
    }
}

impl From<magswim::point_period::PointPeriodError> for Failure {
    fn from(e: magswim::point_period::PointPeriodError) -> Self {
        match e {
            magswim::point_period::PointPeriodError::Parse(p) => p.into(),
            magswim::point_period::PointPeriodError::Claim(c) => c.into(),
        }
    }
}

impl From<ClaimError> for Failure {
    fn from(e: ClaimError) -> Self {
        match e {
            ClaimError::Unknown(_) => Failure::Input(format!("{e}; magswim.claims() lists them")),
            ClaimError::Param(p) => p.into(),
            ClaimError::Swimmer(s) => s.into(),
            ClaimError::Integration(i) => i.into(),
            other => Failure::Claim(other.to_string()),
        }
    }
}

impl From<magswim::stokes::StokesError> for Failure {
    fn from(e: magswim::stokes::StokesError) -> Self {
        Failure::Input(e.to_string())
    }
}

impl From<magswim::survey::SurveyError> for Failure {
    fn from(e: magswim::survey::SurveyError) -> Self {
        use magswim::survey::SurveyError as S;
        match e {
            S::NoSwimmers | S::NoClaims(_) | S::Shard(_) => Failure::Input(e.to_string()),
            other => Failure::Survey(other.to_string()),
        }
    }
}

impl From<serde_json::Error> for Failure {
    fn from(e: serde_json::Error) -> Self {
        Failure::Internal(format!("cannot serialise the result: {e}"))
    }
}

pub(crate) type Res<T> = Result<T, Failure>;

pub(crate) fn input(msg: impl Into<String>) -> Failure {
    Failure::Input(msg.into())
}
