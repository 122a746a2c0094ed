//! Surveys: running one and reading its rows.

use super::*;

/// Reads survey files (JSON Lines; `magswim survey report`'s checks): the
/// rows as a JSON array.
#[pyfunction]
pub(crate) fn read_survey_json(py: Python<'_>, paths: Vec<std::path::PathBuf>) -> PyResult<String> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    run(py, budget, None, move |_| {
        let refs: Vec<&std::path::Path> = paths.iter().map(|p| p.as_path()).collect();
        let (_, rows) = magswim::survey::store::load(&refs)?;
        Ok(serde_json::to_string(&rows)?)
    })
}

/// Runs a survey, or one shard of it (`magswim survey --swimmers N --out
/// FILE`), resuming an existing file of the same survey and shard. Returns
/// the number of jobs run.
#[pyfunction]
#[pyo3(signature = (swimmers, out, *, seed = 2019, only = None, quick = true, shard = "0/1".to_string(), timeout = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn survey<'py>(
    py: Python<'py>,
    swimmers: usize,
    out: std::path::PathBuf,
    seed: u64,
    only: Option<String>,
    quick: bool,
    shard: String,
    timeout: Option<f64>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<usize> {
    use magswim::survey::store::{Output, is_parquet};
    use magswim::survey::{Shard, SurveySpec, run_job};
    let budget = Budget::new(timeout, None).map_err(|f| f.into_py(py))?;
    run(py, budget, progress, move |w| {
        if is_parquet(&out) {
            return Err(input(format!("{}: a survey run writes JSON Lines (so that it can resume)", out.display())));
        }
        let spec = SurveySpec::new(swimmers, seed, only.as_deref(), quick)?;
        let shard = Shard::parse(&shard)?;
        let claims = spec.claims();
        let (output, resumed) = Output::open(&out, &spec, shard)?;
        let pending: Vec<usize> = shard.jobs(spec.swimmers).filter(|j| !resumed.done.contains(j)).collect();
        w.total.store(pending.len(), Ordering::Relaxed);
        pending.par_iter().try_for_each(|&j| -> Res<()> {
            let rows = run_job(&spec, &claims, j)?;
            output.write_job(&rows)?;
            w.done.fetch_add(1, Ordering::Relaxed);
            Ok(())
        })?;
        Ok(pending.len())
    })
}
