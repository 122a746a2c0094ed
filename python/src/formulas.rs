//! The paper's formulas evaluated directly.

use super::*;

/// The low-a period formula (periodlowa) at (a, ψ), as the claim
/// `low-a/period` encodes it (NaN where the formula has no real value).
#[pyfunction]
pub(crate) fn period_formula(py: Python<'_>, swimmer: &PySwimmer, a: f64, psi: f64) -> PyResult<f64> {
    let p = Params::<f64>::new(a, psi).map_err(|e| Failure::from(e).into_py(py))?;
    Ok(magswim::paper::low_a::period_formula(&swimmer.inner.d, &p))
}

/// The first-order circle of Qᵀm at small ε = sin ψ (smallpsi-m mag): its
/// centre (x, y) and radius r, printed or corrected, as the claims
/// `small-psi/circle-centre` and `small-psi/circle-radius` encode them.
#[pyfunction]
#[pyo3(signature = (swimmer, a, psi, *, corrected = true))]
pub(crate) fn small_psi_circle(py: Python<'_>, swimmer: &PySwimmer, a: f64, psi: f64, corrected: bool) -> PyResult<(f64, f64, f64)> {
    Params::<f64>::new(a, psi).map_err(|e| Failure::from(e).into_py(py))?;
    let d = &swimmer.inner.d;
    let eps = psi.sin();
    let varsigma = if psi.cos() >= 0.0 { 1.0 } else { -1.0 };
    let c = magswim::paper::small_psi::centre(d, &a, &eps, corrected);
    let r = magswim::paper::small_psi::radius(d, &a, &varsigma, &eps, corrected);
    Ok((c[0], c[1], r))
}
