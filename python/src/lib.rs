//! `magswim._core`: the extension module behind the Python package
//! `magswim`. Every function here calls the same library functions as the
//! command of the same name (`src/cli/*_cmd.rs`); none computes anything of
//! its own beyond converting arguments and results.
//!
//! Long calls run on a worker thread with the GIL released; the calling
//! thread polls for Ctrl-C ([`Python::check_signals`]) and for the progress
//! callback every [`POLL`]. An interrupt stops every integration at its next
//! budget check (the core's process-wide budget is set to zero, about every
//! 10 ms of integration) and raises `KeyboardInterrupt`. A panic of the core
//! is caught on the worker thread and raised as `magswim.MagswimError`, never
//! carried across the boundary.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use magswim::claims::engine::{check as check_claim, check_from};
use magswim::claims::{Point, registry};
use magswim::dynamics::{Form, Model, Params, QColumns};
use magswim::dynamics::taylor_q::QColumnsTaylor;
use magswim::error::{ClaimError, IntegrationError, ParamError, SwimmerError};
use magswim::integrate::dop853::{Dop853, Dop853Options};
use magswim::integrate::radau::{Radau5, RadauOptions};
use magswim::integrate::taylor::{Taylor, TaylorOptions};
use magswim::integrate::{Limits, Stats, Stepper, integrate_to};
use magswim::linalg::Mat3;
use magswim::period::PeriodOptions;
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Rung, Sim, SimReal};
use magswim::swimmer::random::InvariantSpec;
use magswim::swimmer::{Decimal, MatrixKind, Swimmer, file};

/// How often the calling thread looks for Ctrl-C and reports progress.
const POLL: Duration = Duration::from_millis(100);

// ---------------------------------------------------------------- errors

/// An error on the worker thread, by the Python class it becomes
/// (`magswim._errors`).
#[derive(Debug)]
enum Failure {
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
    fn class(&self) -> (&'static str, &str) {
        match self {
            Failure::Input(m) => ("InputError", m),
            Failure::Integration(m) => ("IntegrationError", m),
            Failure::Claim(m) => ("ClaimError", m),
            Failure::Survey(m) => ("SurveyError", m),
            Failure::Internal(m) => ("MagswimError", m),
        }
    }

    fn into_py(self, py: Python<'_>) -> PyErr {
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

type Res<T> = Result<T, Failure>;

fn input(msg: impl Into<String>) -> Failure {
    Failure::Input(msg.into())
}

// ---------------------------------------------------------------- running

/// What a running call shows: items done of a total (0: unknown), and the
/// items under way.
#[derive(Default)]
struct Watch {
    done: AtomicUsize,
    total: AtomicUsize,
    running: Mutex<Vec<String>>,
}

impl Watch {
    fn message(&self) -> String {
        self.running.lock().map(|r| r.join(", ")).unwrap_or_default()
    }
}

/// The integration budget of one call: `timeout` seconds of wall clock for
/// all its integrations (`None`: none) and at most `max_steps` steps per
/// integration loop.
#[derive(Clone, Copy, Debug)]
struct Budget {
    timeout: Option<f64>,
    max_steps: Option<usize>,
}

impl Budget {
    fn new(timeout: Option<f64>, max_steps: Option<usize>) -> Res<Self> {
        if let Some(t) = timeout
            && !(t > 0.0 && t.is_finite())
        {
            return Err(input(format!("timeout must be a finite number of seconds > 0 (or None), got {t}")));
        }
        if max_steps == Some(0) {
            return Err(input("max_steps must be at least 1 (or None)"));
        }
        Ok(Budget { timeout, max_steps })
    }

    fn limits(&self) -> Limits {
        let mut l = Limits::default();
        if let Some(m) = self.max_steps {
            l.max_steps = m;
        }
        l
    }
}

/// Runs `work` on a worker thread with the GIL released. The calling thread
/// polls for Ctrl-C and calls `progress(done, total, message)` every
/// [`POLL`] (and once at the end).
fn run<T: Send>(py: Python<'_>, budget: Budget, progress: Option<Bound<'_, PyAny>>, work: impl FnOnce(&Watch) -> Res<T> + Send) -> PyResult<T> {
    run_with(py, budget, progress, true, work)
}

/// [`run`], or, with `interruptible` false, `work` on the calling thread
/// with the GIL released: no worker thread to start (its cost dominates a
/// short call), but neither Ctrl-C nor progress until it returns.
fn run_with<T: Send>(py: Python<'_>, budget: Budget, progress: Option<Bound<'_, PyAny>>, interruptible: bool, work: impl FnOnce(&Watch) -> Res<T> + Send) -> PyResult<T> {
    if !interruptible {
        let watch = Watch::default();
        magswim::integrate::set_global_budget(budget.timeout, budget.max_steps);
        let outcome = py.detach(|| catch_unwind(AssertUnwindSafe(|| work(&watch))));
        magswim::integrate::set_global_budget(None, None);
        return match outcome {
            Ok(r) => r.map_err(|f| f.into_py(py)),
            Err(panic) => Err(panicked(panic).into_py(py)),
        };
    }
    let watch = Watch::default();
    let progress: Option<Py<PyAny>> = progress.filter(|p| !p.is_none()).map(Bound::unbind);
    magswim::integrate::set_global_budget(budget.timeout, budget.max_steps);
    let (outcome, stop) = py.detach(|| {
        std::thread::scope(|s| {
            let (tx, rx) = mpsc::channel::<()>();
            let w = &watch;
            let handle = s.spawn(move || {
                let r = catch_unwind(AssertUnwindSafe(|| work(w)));
                let _ = tx.send(());
                r
            });
            let mut stop: Option<PyErr> = None;
            loop {
                match rx.recv_timeout(POLL) {
                    Ok(()) | Err(mpsc::RecvTimeoutError::Disconnected) => break,
                    Err(mpsc::RecvTimeoutError::Timeout) => {}
                }
                if stop.is_some() {
                    continue;
                }
                let e = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    if let Some(cb) = &progress {
                        cb.call1(py, (w.done.load(Ordering::Relaxed), w.total.load(Ordering::Relaxed), w.message()))?;
                    }
                    Ok(())
                });
                if let Err(e) = e {
                    // every integration stops at its next budget check
                    magswim::integrate::set_global_budget(Some(f64::MIN_POSITIVE), Some(1));
                    stop = Some(e);
                }
            }
            (handle.join(), stop)
        })
    });
    magswim::integrate::set_global_budget(None, None);
    if let Some(e) = stop {
        return Err(e);
    }
    let value = match outcome {
        Ok(Ok(r)) => r,
        Ok(Err(panic)) | Err(panic) => Err(panicked(panic)),
    };
    if let Some(cb) = &progress {
        let total = watch.total.load(Ordering::Relaxed);
        cb.call1(py, (total.max(watch.done.load(Ordering::Relaxed)), total, String::new()))?;
    }
    value.map_err(|f| f.into_py(py))
}

/// A panic of the core, as an error.
fn panicked(panic: Box<dyn std::any::Any + Send>) -> Failure {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    Failure::Internal(format!("internal error in magswim (please report): {what}"))
}

// ---------------------------------------------------------------- swimmer

/// A validated swimmer: a rigid permanent magnet given by its drag or
/// mobility matrix and its magnetic moment m (section 2 of the paper).
///
/// Its rotational mobility block M₂₂ and unit moment m give the matrix
/// P = M₂₂[m×], whose non-zero singular values σ₁ ≥ σ₂ > 0 and the angles
/// ι ∈ [0, π/2), ζ ∈ [0, 2π) of η₀ = cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂)
/// are the swimmer's invariants.
///
/// Make one with `Swimmer.load(name)` (a shipped swimmer),
/// `Swimmer.from_file(path)`, `Swimmer.from_mobility(M, moment)`,
/// `Swimmer.from_drag(D, moment)`, `Swimmer.from_helix(...)`,
/// `Swimmer.from_ellipsoid(...)` (the drag matrix by the Stokes solver) or
/// `Swimmer.random(seed, index)`.
#[pyclass(name = "Swimmer", module = "magswim", frozen, skip_from_py_object)]
#[derive(Clone)]
struct PySwimmer {
    inner: Swimmer,
}

fn mat3<'py>(py: Python<'py>, m: &Mat3<f64>) -> Bound<'py, numpy::PyArray2<f64>> {
    Array2::from_shape_fn((3, 3), |(i, j)| m.0[i][j]).into_pyarray(py)
}

/// A square matrix of `n` rows (3 or 6, the sizes allowed), as decimals.
fn decimals_of(m: &[Vec<f64>], sizes: &[usize], what: &str) -> Res<Vec<Vec<Decimal>>> {
    let n = m.len();
    if !sizes.contains(&n) || m.iter().any(|r| r.len() != n) {
        let shape = format!("{n} rows of {:?} entries", m.iter().map(Vec::len).collect::<Vec<_>>());
        let allowed = sizes.iter().map(|k| format!("{k}×{k}")).collect::<Vec<_>>().join(" or ");
        return Err(input(format!("{what} must be {allowed}, got {shape}")));
    }
    Ok(m.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect())
}

fn moment_of(m: &[f64]) -> Res<[Decimal; 3]> {
    if m.len() != 3 {
        return Err(input(format!("the moment must have 3 components, got {}", m.len())));
    }
    Ok([Decimal::from_f64(m[0]), Decimal::from_f64(m[1]), Decimal::from_f64(m[2])])
}

fn from_shape(py: Python<'_>, shape: magswim::stokes::Shape, moment: [Decimal; 3], points: Option<usize>, depth: Option<f64>, name: Option<String>) -> PyResult<PySwimmer> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    run(py, budget, None, move |_| {
        let depth = depth.unwrap_or_else(|| shape.default_depth());
        let r = magswim::stokes::resistance(&shape, points, Some(depth))?;
        let name = name.unwrap_or_else(|| shape.default_swimmer_name());
        let sw = magswim::stokes::swimmer_from(&shape, &r, depth, moment, &name)?;
        Ok(PySwimmer { inner: sw })
    })
}

#[pymethods]
impl PySwimmer {
    /// The shipped swimmer `name` (`Swimmer.shipped()` lists them), e.g.
    /// "paper-helix", the helix of the paper's appendix B.
    #[staticmethod]
    fn load(py: Python<'_>, name: &str) -> PyResult<Self> {
        file::shipped(name).map(|inner| PySwimmer { inner }).map_err(|e| Failure::from(e).into_py(py))
    }

    /// The names of the shipped swimmers.
    #[staticmethod]
    fn shipped() -> Vec<&'static str> {
        file::shipped_names()
    }

    /// The swimmer of a swimmer file (TOML; the format of `magswim swimmer new`).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        file::load(&path).map(|inner| PySwimmer { inner }).map_err(|e| Failure::from(e).into_py(py))
    }

    /// The swimmer of a mobility matrix: the 6×6 mobility M or its 3×3
    /// rotational block M₂₂ (symmetrised, M ↦ ½(M + Mᵀ)), and the magnetic
    /// moment m in the body frame (normalised).
    #[staticmethod]
    #[pyo3(signature = (mobility, moment, *, name = "swimmer".to_string(), description = String::new()))]
    fn from_mobility(py: Python<'_>, mobility: Vec<Vec<f64>>, moment: Vec<f64>, name: String, description: String) -> PyResult<Self> {
        let m = decimals_of(&mobility, &[6, 3], "the mobility (M, or its rotational block M₂₂)").map_err(|f| f.into_py(py))?;
        let kind = if m.len() == 6 { MatrixKind::Mobility } else { MatrixKind::RotationalMobility };
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        Swimmer::new(&name, &description, Some("given from Python".into()), None, kind, m, mo)
            .map(|inner| PySwimmer { inner })
            .map_err(|e| Failure::from(e).into_py(py))
    }

    /// The swimmer of a 6×6 drag (resistance) matrix D, M = ½D⁻¹ + ½D⁻ᵀ
    /// (appendix B), and the magnetic moment m in the body frame.
    #[staticmethod]
    #[pyo3(signature = (drag, moment, *, name = "swimmer".to_string(), description = String::new()))]
    fn from_drag(py: Python<'_>, drag: Vec<Vec<f64>>, moment: Vec<f64>, name: String, description: String) -> PyResult<Self> {
        let m = decimals_of(&drag, &[6], "the drag matrix").map_err(|f| f.into_py(py))?;
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        Swimmer::new(&name, &description, Some("given from Python".into()), None, MatrixKind::Drag, m, mo)
            .map(|inner| PySwimmer { inner })
            .map_err(|e| Failure::from(e).into_py(py))
    }

    /// A helical rod capped by half spheres (centreline radius r, pitch p,
    /// arc length L, rod radius ρ), its drag matrix computed by the method
    /// of fundamental solutions, with the moment m in the body frame.
    #[staticmethod]
    #[pyo3(signature = (radius, pitch, length, rod_radius, *, moment, points = None, depth = None, name = None))]
    #[allow(clippy::too_many_arguments)]
    fn from_helix(
        py: Python<'_>,
        radius: f64,
        pitch: f64,
        length: f64,
        rod_radius: f64,
        moment: Vec<f64>,
        points: Option<usize>,
        depth: Option<f64>,
        name: Option<String>,
    ) -> PyResult<Self> {
        let shape = magswim::stokes::Helix::new(radius, pitch, length, rod_radius).map_err(|e| Failure::from(e).into_py(py))?;
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        from_shape(py, shape.into(), mo, points, depth, name)
    }

    /// An ellipsoid of semi-axes (a₁, a₂, a₃) (a sphere or a spheroid when
    /// some are equal), its drag matrix computed by the method of
    /// fundamental solutions, with the moment m in the body frame.
    #[staticmethod]
    #[pyo3(signature = (semi_axes, *, moment, points = None, depth = None, name = None))]
    fn from_ellipsoid(py: Python<'_>, semi_axes: [f64; 3], moment: Vec<f64>, points: Option<usize>, depth: Option<f64>, name: Option<String>) -> PyResult<Self> {
        let shape = magswim::stokes::Ellipsoid::new(semi_axes).map_err(|e| Failure::from(e).into_py(py))?;
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        from_shape(py, shape.into(), mo, points, depth, name)
    }

    /// Swimmer `index` of the random family seeded by `seed`: the swimmer of
    /// job `index` of `magswim survey --seed SEED` (σ₂, σ₁/σ₂, ι, ζ drawn
    /// uniformly over their ranges; it depends on (seed, index) only).
    #[staticmethod]
    #[pyo3(signature = (seed, index = 0))]
    fn random(py: Python<'_>, seed: u64, index: u64) -> PyResult<Self> {
        let sw = InvariantSpec::nth(seed, index).build().map_err(|e| Failure::from(e).into_py(py))?;
        Ok(PySwimmer { inner: Swimmer { name: format!("survey-{seed}-{index}"), ..sw } })
    }

    /// The swimmer file's text (TOML), loadable by `Swimmer.from_file`.
    fn to_toml(&self) -> String {
        file::to_toml(&self.inner)
    }

    /// Short name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }
    /// One-paragraph description.
    #[getter]
    fn description(&self) -> String {
        self.inner.description.clone()
    }
    /// σ₁, the larger non-zero singular value of P = M₂₂[m×].
    #[getter]
    fn sigma1(&self) -> f64 {
        self.inner.d.sigma1
    }
    /// σ₂, the smaller non-zero singular value of P = M₂₂[m×].
    #[getter]
    fn sigma2(&self) -> f64 {
        self.inner.d.sigma2
    }
    /// ι ∈ [0, π/2): cos ι = β₀·η₀ (section 2.2).
    #[getter]
    fn iota(&self) -> f64 {
        self.inner.d.iota
    }
    /// ζ ∈ [0, 2π): sin ι sin ζ = β₁·η₀, −sin ι cos ζ = β₂·η₀.
    #[getter]
    fn zeta(&self) -> f64 {
        self.inner.d.zeta
    }
    /// P = M₂₂[m×], a (3, 3) float64 array (body frame).
    #[getter(P)]
    fn p<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        mat3(py, &self.inner.d.p)
    }
    /// The rotational mobility block M₂₂ (symmetrised), a (3, 3) array.
    #[getter]
    fn m22<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        mat3(py, &self.inner.d.m22)
    }
    /// The symmetrised 6×6 mobility M, a (6, 6) array; None when the swimmer
    /// was given by its rotational block M₂₂ only.
    #[getter]
    fn mobility<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray2<f64>>> {
        self.inner.d.mobility.as_ref().map(|m| {
            let n = m.n;
            Array2::from_shape_fn((n, n), |(i, j)| *m.get(i, j)).into_pyarray(py)
        })
    }
    /// The unit magnetic moment m = β₀, a (3,) array.
    #[getter]
    fn moment<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        Array1::from(self.inner.d.moment.0.to_vec()).into_pyarray(py)
    }
    /// The right singular vectors β₀ = m, β₁, β₂ of P, as the rows of a (3, 3) array.
    #[getter]
    fn beta<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let b = &self.inner.d.beta;
        Array2::from_shape_fn((3, 3), |(i, j)| b[i].0[j]).into_pyarray(py)
    }
    /// The left singular vectors η₀, η₁, η₂ of P, as the rows of a (3, 3) array.
    #[getter]
    fn eta<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let b = &self.inner.d.eta;
        Array2::from_shape_fn((3, 3), |(i, j)| b[i].0[j]).into_pyarray(py)
    }
    /// The 2×2 matrix A of section 5.1, as printed, a (2, 2) array.
    #[getter(A)]
    fn a_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let a = self.inner.d.a_matrix.to_f64();
        Array2::from_shape_fn((2, 2), |(i, j)| a[i][j]).into_pyarray(py)
    }

    fn __repr__(&self) -> String {
        let d = &self.inner.d;
        format!("Swimmer({:?}: σ₁ = {:.6}, σ₂ = {:.6}, ι = {:.6}, ζ = {:.6})", self.inner.name, d.sigma1, d.sigma2, d.iota, d.zeta)
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}

// ---------------------------------------------------------------- period

/// The CLI's default give-up time of a period search.
fn default_max_time(a: f64) -> f64 {
    200.0 * std::f64::consts::PI / a.min(1.0) + 1e4
}

/// `magswim period` in f64: DOP853 at 10⁻¹², or Radau IIA below
/// `STIFF_A_MAX` (as `period_cmd::period_at` / `period_stiff`).
fn period_f64(sw: &Swimmer, a: &str, psi: &str, transient: Option<f64>, max_time: Option<f64>, lim: &Limits) -> Res<(f64, f64, Stats, String)> {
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
fn period<'py>(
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
fn precision_of(bits: Option<u32>) -> Res<Option<u32>> {
    match bits {
        Some(b) if !(53..=65536).contains(&b) => Err(ParamError::Precision(b).into()),
        Some(53) | None => Ok(None),
        other => Ok(other),
    }
}

// ---------------------------------------------------------------- simulate

/// The integrator of `simulate`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Method {
    Taylor,
    Dop853,
    Radau,
}

impl Method {
    fn parse(s: &str) -> Res<Self> {
        match s {
            "taylor" => Ok(Method::Taylor),
            "dop853" => Ok(Method::Dop853),
            "radau" => Ok(Method::Radau),
            other => Err(input(format!("method must be \"taylor\", \"dop853\" or \"radau\", got {other:?}"))),
        }
    }
}

/// Samples of a trajectory: times, rotations, statistics, the method's label.
struct Samples<R> {
    t: Vec<R>,
    q: Vec<Mat3<R>>,
    stats: Stats,
    method: String,
}

/// Integrates (sysQ) on the columns Q e₁, Q e₃ by `st` to `t_end`, recording
/// Q after every accepted step, or at the times `t_eval` (dense output).
fn record<R: Real, S: Stepper<R> + ?Sized>(st: &mut S, form: &QColumns<R>, q0: &Mat3<R>, t0: &R, t_end: &R, t_eval: Option<&[R]>, lim: &Limits) -> Res<(Vec<R>, Vec<Mat3<R>>)> {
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

fn check_times(t_end: f64, t_eval: Option<&[f64]>) -> Res<()> {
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
fn simulate_f64(sw: &Swimmer, a: &str, psi: &str, t_end: f64, t_eval: Option<&[f64]>, method: Method, tol: f64, q0: Option<&str>, lim: &Limits) -> Res<Samples<f64>> {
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

fn simulate_mpfr(sw: &Swimmer, a: &str, psi: &str, t_end: &str, t_eval: Option<&[String]>, bits: u32, q0: Option<&str>, lim: &Limits) -> Res<Samples<Mpfr>> {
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

fn array_t<'py, R: Real>(py: Python<'py>, t: &[R]) -> Bound<'py, numpy::PyArray1<f64>> {
    Array1::from(t.iter().map(Real::to_f64).collect::<Vec<_>>()).into_pyarray(py)
}

fn array_q<'py, R: Real>(py: Python<'py>, q: &[Mat3<R>]) -> PyResult<Bound<'py, numpy::PyArray3<f64>>> {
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
fn simulate<'py>(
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

fn fill_stats(d: &Bound<'_, PyDict>, stats: &Stats, method: &str) -> PyResult<()> {
    d.set_item("method", method)?;
    d.set_item("rhs_evaluations", stats.rhs_evaluations)?;
    d.set_item("accepted_steps", stats.accepted_steps)?;
    d.set_item("rejected_steps", stats.rejected_steps)?;
    Ok(())
}

// ---------------------------------------------------------------- claims

/// The claims, as `magswim claims --format json` lists them (a JSON text).
#[pyfunction]
fn claims_json(py: Python<'_>) -> PyResult<String> {
    let all = registry::all();
    let v: Vec<_> = all.iter().map(|c| c.info()).collect();
    serde_json::to_string(&v).map_err(|e| Failure::from(e).into_py(py))
}

/// One claim at one point (`magswim check`); the JSON text of the CLI's
/// `--format json`.
#[pyfunction]
#[pyo3(signature = (claim, swimmer, a, psi, *, eps = None, precision = None, timeout = Some(600.0), max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
fn check<'py>(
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
        let p0 = r.points.first();
        let v = serde_json::json!({
            "claim": r.claim,
            "label": r.label,
            "statement": r.statement,
            "swimmer": sw.name,
            "a": a,
            "psi": psi,
            "eps": eps,
            "predicted": p0.map(|p| p.physical.as_ref().map_or_else(|| p.predicted.clone(), |q| q.predicted.clone())),
            "measured": p0.map(|p| p.physical.as_ref().map_or_else(|| p.measured.clone(), |q| q.measured.clone())),
            "study_predicted": p0.and_then(|p| p.physical.as_ref().map(|_| p.predicted.clone())),
            "study_measured": p0.and_then(|p| p.physical.as_ref().map(|_| p.measured.clone())),
            "normalisation": p0.and_then(|p| p.physical.as_ref().map(|q| q.normalisation.clone())),
            "abs_error": p0.map(|p| p.abs_error),
            "rel_error": p0.map(|p| p.rel_error),
            "integration_error": p0.map(|p| p.integration_error),
            "accuracy": p0.map(|p| p.accuracy.clone()),
            "verdict": r.verdict,
            "reason": r.reason,
            "claimed_order": r.claimed_order,
            "measured_order": r.measured_order,
            "local_study": r.points,
            "seconds": r.seconds,
        });
        Ok(serde_json::to_string(&v)?)
    })
}

/// Every claim's study (`magswim verify`): the JSON text of the CLI's
/// `--format json`, with the rendered table, Markdown and power table.
#[pyfunction]
#[pyo3(signature = (swimmer, *, quick = false, only = None, certify = false, timeout = Some(3600.0), max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
fn verify<'py>(
    py: Python<'py>,
    swimmer: &PySwimmer,
    quick: bool,
    only: Option<String>,
    certify: bool,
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
fn prove<'py>(py: Python<'py>, claim: Option<String>, progress: Option<Bound<'py, PyAny>>) -> PyResult<String> {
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
#[pyo3(signature = (swimmer, a, psi, *, precision = 53, box_radius = None, max_steps = None, progress = None))]
#[allow(clippy::too_many_arguments)]
fn prove_orbit<'py>(
    py: Python<'py>,
    swimmer: &PySwimmer,
    a: String,
    psi: String,
    precision: u32,
    box_radius: Option<f64>,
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
fn equilibria(py: Python<'_>, swimmer: &PySwimmer, a: f64, psi: f64) -> PyResult<String> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    let sw = swimmer.inner.clone();
    run(py, budget, None, move |_| {
        let model = Model::new(sw.d.p.clone(), Params::new(a, psi)?);
        let all = magswim::fixed_points::all_equilibria(&model, &sw.d);
        let lambdas: Vec<f64> = all.iter().map(|e| magswim::paper::low_a::lambda_of(&sw.d, &Mat3(e.q))).collect();
        Ok(serde_json::to_string(&serde_json::json!({ "a": a, "psi": psi, "swimmer": sw.name, "equilibria": all, "lambda": lambdas }))?)
    })
}

// ---------------------------------------------------------------- surveys

/// Reads survey files (JSON Lines; `magswim survey report`'s checks): the
/// rows as a JSON array.
#[pyfunction]
fn read_survey_json(py: Python<'_>, paths: Vec<std::path::PathBuf>) -> PyResult<String> {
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
fn survey<'py>(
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


// ---------------------------------------------------------------- formulas

/// The low-a period formula (periodlowa) at (a, ψ), as the claim
/// `low-a/period` encodes it (NaN where the formula has no real value).
#[pyfunction]
fn period_formula(py: Python<'_>, swimmer: &PySwimmer, a: f64, psi: f64) -> PyResult<f64> {
    let p = Params::<f64>::new(a, psi).map_err(|e| Failure::from(e).into_py(py))?;
    Ok(magswim::paper::low_a::period_formula(&swimmer.inner.d, &p))
}

/// The first-order circle of Qᵀm at small ε = sin ψ (smallpsi-m mag): its
/// centre (x, y) and radius r, printed or corrected, as the claims
/// `small-psi/circle-centre` and `small-psi/circle-radius` encode them.
#[pyfunction]
#[pyo3(signature = (swimmer, a, psi, *, corrected = true))]
fn small_psi_circle(py: Python<'_>, swimmer: &PySwimmer, a: f64, psi: f64, corrected: bool) -> PyResult<(f64, f64, f64)> {
    Params::<f64>::new(a, psi).map_err(|e| Failure::from(e).into_py(py))?;
    let d = &swimmer.inner.d;
    let eps = psi.sin();
    let varsigma = if psi.cos() >= 0.0 { 1.0 } else { -1.0 };
    let c = magswim::paper::small_psi::centre(d, &a, &eps, corrected);
    let r = magswim::paper::small_psi::radius(d, &a, &varsigma, &eps, corrected);
    Ok((c[0], c[1], r))
}

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySwimmer>()?;
    m.add_function(wrap_pyfunction!(period, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(claims_json, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(prove, m)?)?;
    m.add_function(wrap_pyfunction!(prove_orbit, m)?)?;
    m.add_function(wrap_pyfunction!(equilibria, m)?)?;
    m.add_function(wrap_pyfunction!(read_survey_json, m)?)?;
    m.add_function(wrap_pyfunction!(survey, m)?)?;
    m.add_function(wrap_pyfunction!(period_formula, m)?)?;
    m.add_function(wrap_pyfunction!(small_psi_circle, m)?)?;
    m.add("STIFF_A_MAX", magswim::tolerances::STIFF_A_MAX)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
