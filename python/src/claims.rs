//! The claims: `check`, `verify`, `prove`, `prove_orbit`, `equilibria`.

use super::*;

/// The claims, as `magswim claims --format json` lists them (a JSON text).
#[pyfunction]
pub(crate) fn claims_json(py: Python<'_>) -> PyResult<String> {
    let all = registry::all();
    let v: Vec<_> = all.iter().map(|c| c.info()).collect();
    serde_json::to_string(&v).map_err(|e| Failure::from(e).into_py(py))
}

/// One claim at one point (`magswim check`); the JSON text of the CLI's
/// `--format json`.
#[pyfunction]
#[pyo3(signature = (claim, swimmer, a, psi, *, eps = None, precision = None, timeout = Some(600.0), max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn check<'py>(
    py: Python<'py>,
    claim: String,
    swimmer: &PySwimmer,
    a: f64,
    psi: f64,
    eps: Option<f64>,
    precision: Option<u32>,
    timeout: Option<f64>,
    max_steps: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<String> {
    let budget = Budget::new(timeout, max_steps).map_err(|f| f.into_py(py))?;
    let sw = swimmer.inner.clone();
    run(py, budget, progress, move |_| {
        Params::<f64>::new(a, psi)?;
        let c = registry::find(&claim).ok_or_else(|| Failure::from(ClaimError::Unknown(claim.clone())))?;
        let pt = Point { a, psi, eps };
        let r = match precision_of(precision)? {
            None => check_claim(c.as_ref(), &sw, &pt)?,
            Some(bits) => {
                let rung = Rung::of_bits(bits).ok_or_else(|| input(format!("check takes precision 53 … 256 bits (the accuracy ladder's MPFR rungs are 128, 192 and 256), got {bits}")))?;
                check_from(c.as_ref(), &sw, &pt, Some(rung))?
            }
        };
        let v = magswim::report::check_json(&r, &sw.name, &pt);
        Ok(serde_json::to_string(&v)?)
    })
}

/// Every claim's study (`magswim verify`): the JSON text of the CLI's
/// `--format json`, with the rendered table, Markdown and power table.
#[pyfunction]
#[pyo3(signature = (swimmer, *, quick = false, only = None, certify = false, rerun_power = false, timeout = Some(3600.0), max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn verify<'py>(
    py: Python<'py>,
    swimmer: &PySwimmer,
    quick: bool,
    only: Option<String>,
    certify: bool,
    rerun_power: bool,
    timeout: Option<f64>,
    max_steps: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<String> {
    let budget = Budget::new(timeout, max_steps).map_err(|f| f.into_py(py))?;
    let sw = swimmer.inner.clone();
    run(py, budget, progress, move |w| {
        let mut claims = registry::all();
        if let Some(prefix) = &only {
            claims.retain(|c| c.info().id.starts_with(prefix.as_str()));
            if claims.is_empty() {
                return Err(input(format!("no claim id starts with {prefix:?}; magswim.claims() lists them")));
            }
        }
        w.total.store(claims.len(), Ordering::Relaxed);
        let mut rep = magswim::report::verify_claims(&sw, quick, &claims, &|event| {
            let Ok(mut running) = w.running.lock() else { return };
            match event {
                magswim::report::Progress::Started(id) => running.push(id.to_string()),
                magswim::report::Progress::Finished(id) => {
                    running.retain(|r| r != id);
                    w.done.fetch_add(1, Ordering::Relaxed);
                }
            }
        })?;
        if rerun_power {
            magswim::claims::rerun::attach_rerun_power(&sw, &claims, &mut rep.claims, quick)?;
        }
        if certify {
            magswim::validated::certify_results(&sw, &mut rep.claims, 53);
        }
        let v = serde_json::json!({
            "swimmer": rep.swimmer,
            "quick": rep.quick,
            "claims": rep.claims,
            "seconds": rep.seconds,
            "table": magswim::report::render_table(&rep),
            "markdown": magswim::report::render_markdown(&rep),
            "power_table": magswim::report::render_power(&rep),
        });
        Ok(serde_json::to_string(&v)?)
    })
}

/// The exact proofs (`magswim prove [CLAIM]`): the JSON text of `--format json`.
#[pyfunction]
#[pyo3(signature = (claim = None, *, progress = None))]
pub(crate) fn prove<'py>(py: Python<'py>, claim: Option<String>, progress: Option<Bound<'py, PyAny>>) -> PyResult<String> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    run(py, budget, progress, move |_| {
        let prefix = claim.unwrap_or_default();
        let start = std::time::Instant::now();
        let results = magswim::proofs::prove(&prefix);
        if results.is_empty() {
            return Err(input(format!("no proof step for a claim id starting with {prefix:?}; magswim.prove() lists them all")));
        }
        Ok(serde_json::to_string(&serde_json::json!({ "steps": results, "seconds": start.elapsed().as_secs_f64() }))?)
    })
}

/// The computer-assisted proof of the periodic orbit at (a, ψ)
/// (`magswim prove-orbit`): the JSON text of `--format json`.
#[pyfunction]
#[pyo3(signature = (swimmer, a, psi, *, precision = 53, box_radius = None, largest_box = false, tight_multipliers = false, max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn prove_orbit<'py>(
    py: Python<'py>,
    swimmer: &PySwimmer,
    a: String,
    psi: String,
    precision: u32,
    box_radius: Option<f64>,
    largest_box: bool,
    tight_multipliers: bool,
    max_steps: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<String> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    let sw = swimmer.inner.clone();
    run(py, budget, progress, move |_| {
        let mut opts = magswim::validated::ProveOptions::at(precision);
        if let Some(r) = box_radius {
            opts.box_radius = r;
        }
        if let Some(m) = max_steps {
            opts.max_steps = m;
        }
        opts.largest_box |= largest_box;
        opts.tight_multipliers |= tight_multipliers;
        let start = std::time::Instant::now();
        let v = match magswim::validated::certify_period_str(&sw, &a, &psi, &opts) {
            Ok(c) => {
                let fc = magswim::validated::certificate::formula_certificate(&sw, &c).ok();
                let mut v = serde_json::to_value(&c)?;
                v["proved"] = serde_json::json!(true);
                v["seconds"] = serde_json::json!(start.elapsed().as_secs_f64());
                if let Some(f) = &fc {
                    v["formula"] = serde_json::to_value(f)?;
                }
                v
            }
            Err(magswim::validated::ProofError::Input(m)) => return Err(input(format!("invalid input: {m}"))),
            Err(e) => serde_json::json!({
                "a": a, "psi": psi, "swimmer": sw.name, "bits": precision,
                "proved": false, "reason": e.to_string(), "stable": null,
                "seconds": start.elapsed().as_secs_f64(),
            }),
        };
        Ok(serde_json::to_string(&v)?)
    })
}

/// All relative equilibria at (a, ψ) (`magswim equilibria`): JSON text.
#[pyfunction]
pub(crate) fn equilibria(py: Python<'_>, swimmer: &PySwimmer, a: f64, psi: f64) -> PyResult<String> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    let sw = swimmer.inner.clone();
    run(py, budget, None, move |_| {
        let model = Model::new(sw.d.p.clone(), Params::new(a, psi)?);
        let all = magswim::fixed_points::all_equilibria(&model, &sw.d);
        let lambdas: Vec<f64> = all.iter().map(|e| magswim::paper::low_a::lambda_of(&sw.d, &Mat3(e.q))).collect();
        Ok(serde_json::to_string(&serde_json::json!({ "a": a, "psi": psi, "swimmer": sw.name, "equilibria": all, "lambda": lambdas }))?)
    })
}
