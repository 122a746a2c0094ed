//! `magswim.period`: the SO(3) period, as `magswim period` computes it.

use super::*;

/// The CLI's default give-up time of a period search.
pub(crate) fn default_max_time(a: f64) -> f64 {
    200.0 * std::f64::consts::PI / a.min(1.0) + 1e4
}

/// `magswim period` in f64: DOP853 at 10⁻¹², or Radau IIA below
/// `STIFF_A_MAX` (as `period_cmd::period_at` / `period_stiff`).
pub(crate) fn period_f64(sw: &Swimmer, a: &str, psi: &str, transient: Option<f64>, max_time: Option<f64>, lim: &Limits) -> Res<(f64, f64, Stats, String)> {
    let acc = Accuracy::Dop853 { tol: 1e-12 };
    let mut sim = Sim::<f64>::new(sw, acc)?;
    sim.limits = lim.clone();
    let params = magswim::parse::params::<f64>(a, psi, 53)?;
    let af = params.a;
    let model = Model::new(sim.d.p.clone(), params);
    let tr = transient.unwrap_or_else(|| magswim::measure::transient::inner_layer(&sim.d, 53));
    let mt = max_time.unwrap_or_else(|| default_max_time(af));
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
    if af < magswim::tolerances::STIFF_A_MAX {
        let r = magswim::multiscale::stiff_period(&sim, &model, &Mat3::identity(53), &opts, 1e-12)?;
        return Ok((r.period, r.error_estimate, r.stats, "radau5(1e-12)".into()));
    }
    if af >= 1.0 {
        let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params);
        let need = tr + 3.0 * if guess.is_finite() { guess } else { std::f64::consts::TAU / af };
        magswim::multiscale::check_sim_reach(&sim, &model, &Mat3::identity(53), need.min(tr + mt), "raise max_steps / timeout: at large a every field turn 2π/a is resolved, so the steps grow like a")?;
    }
    let r = sim.period(&model, &Mat3::identity(53), &opts)?;
    Ok((r.period, r.error_estimate, r.stats, acc.label()))
}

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
        let lim = budget.limits();
        match bits {
            None => {
                let (t, e, stats, method) = period_f64(&sw, &a, &psi, transient, max_time, &lim)?;
                Ok((t, format!("{t:?}"), e, None, stats, method))
            }
            Some(bits) => {
                let probe = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits })?;
                let tr = transient.unwrap_or_else(|| magswim::measure::transient::inner_layer(&probe.d, bits));
                let af: f64 = a.trim().parse().unwrap_or(1.0);
                let mt = max_time.unwrap_or_else(|| default_max_time(af));
                let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
                {
                    let mut probe = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: bits + 64 })?;
                    probe.limits = lim.clone();
                    let params = magswim::parse::params::<Mpfr>(&a, &psi, bits + 64)?;
                    let model = Model::new(probe.d.p.clone(), params);
                    let guess = magswim::paper::low_a::period_formula(&probe.d, &model.params).to_f64();
                    let need = tr + 3.0 * if guess.is_finite() { guess } else { std::f64::consts::TAU / af };
                    magswim::multiscale::check_sim_reach(&probe, &model, &Mat3::identity(bits + 64), need.min(tr + mt), "the MPFR Taylor method is explicit: its steps stay O(1) at small a; use precision=None, whose Radau IIA integrator is stiff-aware below a = 2e-5")?;
                }
                let c = magswim::sim::confirmed_period(&sw, &a, &psi, bits, &opts, &lim)?;
                Ok((c.value.to_f64(), c.value.to_decimal(c.digits.max(1)), c.error, Some(c.digits), c.stats, Accuracy::Mpfr { bits }.label()))
            }
        }
    })?;
    let (t, decimal, err, digits, stats, method) = out;
    let d = PyDict::new(py);
    d.set_item("period", t)?;
    d.set_item("decimal", decimal)?;
    d.set_item("error_estimate", err)?;
    d.set_item("correct_digits", digits)?;
    d.set_item("method", method)?;
    d.set_item("rhs_evaluations", stats.rhs_evaluations)?;
    d.set_item("accepted_steps", stats.accepted_steps)?;
    d.set_item("rejected_steps", stats.rejected_steps)?;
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
