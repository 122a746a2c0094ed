//! `magswim.simulate`: trajectories as NumPy arrays.

use super::*;

/// The integrator of `simulate`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Method {
    Taylor,
    Dop853,
    Radau,
}

impl Method {
    pub(crate) fn parse(s: &str) -> Res<Self> {
        match s {
            "taylor" => Ok(Method::Taylor),
            "dop853" => Ok(Method::Dop853),
            "radau" => Ok(Method::Radau),
            other => Err(input(format!("method must be \"taylor\", \"dop853\" or \"radau\", got {other:?}"))),
        }
    }
}

/// Samples of a trajectory: times, rotations, statistics, the method's label.
pub(crate) struct Samples<R> {
    pub(crate) t: Vec<R>,
    pub(crate) q: Vec<Mat3<R>>,
    pub(crate) stats: Stats,
    pub(crate) method: String,
}

/// Integrates (sysQ) on the columns Q e₁, Q e₃ by `st` to `t_end`, recording
/// Q after every accepted step, or at the times `t_eval` (dense output).
pub(crate) fn record<R: Real, S: Stepper<R> + ?Sized>(st: &mut S, form: &QColumns<R>, q0: &Mat3<R>, t0: &R, t_end: &R, t_eval: Option<&[R]>, lim: &Limits) -> Res<(Vec<R>, Vec<Mat3<R>>)> {
    let mut ts = Vec::new();
    let mut qs = Vec::new();
    match t_eval {
        None => {
            ts.push(t0.clone());
            qs.push(q0.clone());
            integrate_to(st, t_end, lim, |s| {
                ts.push(s.t().clone());
                qs.push(form.rotation(s.t(), s.y()));
                std::ops::ControlFlow::Continue(())
            })?;
        }
        Some(times) => {
            let mut next = 0;
            while next < times.len() && times[next] <= *t0 {
                ts.push(times[next].clone());
                qs.push(q0.clone());
                next += 1;
            }
            let mut y = vec![t0.zero_like(); 6];
            integrate_to(st, t_end, lim, |s| {
                while next < times.len() && times[next] <= *s.t() {
                    s.dense(&times[next], &mut y);
                    ts.push(times[next].clone());
                    qs.push(form.rotation(&times[next], &y));
                    next += 1;
                }
                std::ops::ControlFlow::Continue(())
            })?;
        }
    }
    Ok((ts, qs))
}

pub(crate) fn check_times(t_end: f64, t_eval: Option<&[f64]>) -> Res<()> {
    if !(t_end >= 0.0 && t_end.is_finite()) {
        return Err(input(format!("t_end must be a finite number ≥ 0, got {t_end}")));
    }
    if let Some(te) = t_eval {
        if let Some(bad) = te.iter().find(|t| !(**t >= 0.0 && **t <= t_end)) {
            return Err(input(format!("t_eval must lie in [0, t_end] = [0, {t_end}], got {bad}")));
        }
        if te.windows(2).any(|w| !(w[0] < w[1])) {
            return Err(input("t_eval must be strictly increasing"));
        }
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn simulate_f64(sw: &Swimmer, a: &str, psi: &str, t_end: f64, t_eval: Option<&[f64]>, method: Method, tol: f64, q0: Option<&str>, lim: &Limits) -> Res<Samples<f64>> {
    if !(tol > 0.0 && tol < 1.0) {
        return Err(ParamError::Tolerance(tol).into());
    }
    let params = magswim::parse::params::<f64>(a, psi, 53)?;
    let q0 = match q0 {
        Some(text) => magswim::parse::rotation::<f64>(text, 53)?,
        None => Mat3::identity(53),
    };
    let model = Model::new(sw.d.p.clone(), params);
    let form = QColumns(model);
    let y0 = form.state(&0.0, &q0);
    let (label, mut st): (String, Box<dyn Stepper<f64> + '_>) = match method {
        Method::Dop853 => (format!("dop853({tol:.0e})"), Box::new(Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(tol))?)),
        Method::Taylor => (format!("taylor-f64({tol:.0e})"), Box::new(Taylor::new(QColumnsTaylor::new(&form.0), 0.0, &y0, TaylorOptions::with_tol(tol))?)),
        Method::Radau => (format!("radau5({tol:.0e})"), Box::new(Radau5::new(&form, 0.0, &y0, RadauOptions::with_tol(tol))?)),
    };
    let (t, q) = record(&mut *st, &form, &q0, &0.0, &t_end, t_eval, lim)?;
    Ok(Samples { t, q, stats: st.stats(), method: label })
}

pub(crate) fn simulate_mpfr(sw: &Swimmer, a: &str, psi: &str, t_end: &str, t_eval: Option<&[String]>, bits: u32, q0: Option<&str>, lim: &Limits) -> Res<Samples<Mpfr>> {
    let acc = Accuracy::Mpfr { bits };
    let sim = Sim::<Mpfr>::new(sw, acc)?;
    let params = magswim::parse::params::<Mpfr>(a, psi, bits)?;
    let q0 = match q0 {
        Some(text) => magswim::parse::rotation::<Mpfr>(text, bits)?,
        None => Mat3::identity(bits),
    };
    let te = magswim::parse::number::<Mpfr>("t_end", t_end, bits)?;
    let times: Option<Vec<Mpfr>> = match t_eval {
        Some(v) => Some(v.iter().map(|s| magswim::parse::number::<Mpfr>("t_eval", s, bits)).collect::<Result<_, _>>()?),
        None => None,
    };
    let model = Model::new(sim.d.p.clone(), params);
    let form = QColumns(model);
    let zero = Mpfr::from_f64(0.0, bits);
    let y0 = form.state(&zero, &q0);
    let mut st = <Mpfr as SimReal>::stepper(&form, zero.clone(), &y0, acc)?;
    let (t, q) = record(&mut *st, &form, &q0, &zero, &te, times.as_deref(), lim)?;
    Ok(Samples { t, q, stats: st.stats(), method: acc.label() })
}

pub(crate) fn array_t<'py, R: Real>(py: Python<'py>, t: &[R]) -> Bound<'py, numpy::PyArray1<f64>> {
    Array1::from(t.iter().map(Real::to_f64).collect::<Vec<_>>()).into_pyarray(py)
}

pub(crate) fn array_q<'py, R: Real>(py: Python<'py>, q: &[Mat3<R>]) -> PyResult<Bound<'py, numpy::PyArray3<f64>>> {
    let mut flat = Vec::with_capacity(q.len() * 9);
    for m in q {
        for row in &m.0 {
            flat.extend(row.iter().map(Real::to_f64));
        }
    }
    let a = Array3::from_shape_vec((q.len(), 3, 3), flat).map_err(|e| Failure::Internal(e.to_string()).into_py(py))?;
    Ok(a.into_pyarray(py))
}

/// Q(t) from Q(0) = q0 (`magswim simulate`, every step or at `t_eval`).
/// Returns a dict with `t` (n,) and `Q` (n, 3, 3) float64 arrays, and at
/// MPFR precision `t_decimal` and `Q_decimal` (lists of decimal strings).
#[pyfunction]
#[pyo3(signature = (swimmer, a, psi, t_end, *, t_eval = None, method = "taylor".to_string(), tol = 1e-12, precision = None, q0 = None, timeout = Some(600.0), max_steps = None, progress = None, interruptible = true))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn simulate<'py>(
    py: Python<'py>,
    swimmer: &PySwimmer,
    a: String,
    psi: String,
    t_end: String,
    t_eval: Option<Vec<String>>,
    method: String,
    tol: f64,
    precision: Option<u32>,
    q0: Option<String>,
    timeout: Option<f64>,
    max_steps: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
    interruptible: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let fail = |f: Failure| f.into_py(py);
    let budget = Budget::new(timeout, max_steps).map_err(fail)?;
    let m = Method::parse(&method).map_err(fail)?;
    let bits = precision_of(precision).map_err(fail)?;
    let t_end_f: f64 = t_end.trim().parse().map_err(|_| fail(input(format!("t_end {t_end:?} is not a finite number"))))?;
    let te_f: Option<Vec<f64>> = match &t_eval {
        Some(v) => Some(v.iter().map(|s| s.trim().parse::<f64>().map_err(|_| fail(input(format!("t_eval entry {s:?} is not a finite number"))))).collect::<PyResult<_>>()?),
        None => None,
    };
    check_times(t_end_f, te_f.as_deref()).map_err(fail)?;
    if bits.is_some() && m != Method::Taylor {
        return Err(fail(input(format!("precision={} runs the Taylor method in MPFR; method={method:?} is f64 only", precision.unwrap_or(0)))));
    }
    let sw = swimmer.inner.clone();
    let d = PyDict::new(py);
    match bits {
        None => {
            let s = run_with(py, budget, progress, interruptible, move |_| simulate_f64(&sw, &a, &psi, t_end_f, te_f.as_deref(), m, tol, q0.as_deref(), &budget.limits()))?;
            d.set_item("t", array_t(py, &s.t))?;
            d.set_item("Q", array_q(py, &s.q)?)?;
            fill_stats(&d, &s.stats, &s.method)?;
        }
        Some(bits) => {
            let s = run_with(py, budget, progress, interruptible, move |_| simulate_mpfr(&sw, &a, &psi, &t_end, t_eval.as_deref(), bits, q0.as_deref(), &budget.limits()))?;
            let digits = (f64::from(bits) * std::f64::consts::LOG10_2).floor() as usize;
            d.set_item("t", array_t(py, &s.t))?;
            d.set_item("Q", array_q(py, &s.q)?)?;
            d.set_item("t_decimal", s.t.iter().map(|x| x.to_decimal(digits)).collect::<Vec<_>>())?;
            let qd: Vec<Vec<Vec<String>>> = s.q.iter().map(|m| m.0.iter().map(|r| r.iter().map(|x| x.to_decimal(digits)).collect()).collect()).collect();
            d.set_item("Q_decimal", qd)?;
            d.set_item("digits", digits)?;
            fill_stats(&d, &s.stats, &s.method)?;
        }
    }
    Ok(d)
}

pub(crate) fn fill_stats(d: &Bound<'_, PyDict>, stats: &Stats, method: &str) -> PyResult<()> {
    d.set_item("method", method)?;
    d.set_item("rhs_evaluations", stats.rhs_evaluations)?;
    d.set_item("accepted_steps", stats.accepted_steps)?;
    d.set_item("rejected_steps", stats.rejected_steps)?;
    Ok(())
}
