//! `magswim.period`: the SO(3) period, as `magswim period` computes it.

use magswim::point_period::{Caller, PeriodRequest, period_at_point};

use super::*;

/// The SO(3) period at (a, ψ) (`magswim period`). Returns a dict.
#[pyfunction]
#[pyo3(signature = (swimmer, a, psi, *, precision = None, transient = None, max_time = None, timeout = Some(600.0), max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn period<'py>(
    py: Python<'py>,
    swimmer: &PySwimmer,
    a: String,
    psi: String,
    precision: Option<u32>,
    transient: Option<f64>,
    max_time: Option<f64>,
    timeout: Option<f64>,
    max_steps: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let budget = Budget::new(timeout, max_steps).map_err(|f| f.into_py(py))?;
    let sw = swimmer.inner.clone();
    let bits = precision_of(precision).map_err(|f| f.into_py(py))?;
    let out = run(py, budget, progress, move |_| -> Res<_> {
        let req = PeriodRequest { a: &a, psi: &psi, precision: bits, transient, max_time };
        Ok(period_at_point(&sw, &req, &budget.limits(), Caller::Python)?)
    })?;
    let d = PyDict::new(py);
    d.set_item("period", out.period)?;
    d.set_item("decimal", out.decimal)?;
    d.set_item("error_estimate", out.error)?;
    d.set_item("correct_digits", out.digits)?;
    d.set_item("method", out.method)?;
    d.set_item("rhs_evaluations", out.stats.rhs_evaluations)?;
    d.set_item("accepted_steps", out.stats.accepted_steps)?;
    d.set_item("rejected_steps", out.stats.rejected_steps)?;
    d.set_item("swimmer", swimmer.inner.name.clone())?;
    Ok(d)
}

/// `precision` as the CLI reads it: None or 53 for f64, else 54 … 65536 bits.
pub(crate) fn precision_of(bits: Option<u32>) -> Res<Option<u32>> {
    match bits {
        Some(b) if !(53..=65536).contains(&b) => Err(ParamError::Precision(b).into()),
        Some(53) | None => Ok(None),
        other => Ok(other),
    }
}
