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
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Rung, Sim, SimReal};
use magswim::swimmer::random::InvariantSpec;
use magswim::swimmer::{Decimal, MatrixKind, Swimmer, file};

/// How often the calling thread looks for Ctrl-C and reports progress.
const POLL: Duration = Duration::from_millis(100);

mod errors;
mod running;
mod swimmer;
mod period;
mod simulate;
mod claims;
mod surveys;
mod formulas;

use errors::*;
use running::*;
use swimmer::*;
use period::*;

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySwimmer>()?;
    m.add_function(wrap_pyfunction!(period::period, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(claims::claims_json, m)?)?;
    m.add_function(wrap_pyfunction!(claims::check, m)?)?;
    m.add_function(wrap_pyfunction!(claims::verify, m)?)?;
    m.add_function(wrap_pyfunction!(claims::prove, m)?)?;
    m.add_function(wrap_pyfunction!(claims::prove_orbit, m)?)?;
    m.add_function(wrap_pyfunction!(claims::equilibria, m)?)?;
    m.add_function(wrap_pyfunction!(surveys::read_survey_json, m)?)?;
    m.add_function(wrap_pyfunction!(surveys::survey, m)?)?;
    m.add_function(wrap_pyfunction!(formulas::period_formula, m)?)?;
    m.add_function(wrap_pyfunction!(formulas::small_psi_circle, m)?)?;
    m.add("STIFF_A_MAX", magswim::tolerances::STIFF_A_MAX)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
