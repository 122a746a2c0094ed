//! Long calls on a worker thread: the GIL released, Ctrl-C and the progress callback polled, panics caught.

use super::*;

/// What a running call shows: items done of a total (0: unknown), and the
/// items under way.
#[derive(Default)]
pub(crate) struct Watch {
    pub(crate) done: AtomicUsize,
    pub(crate) total: AtomicUsize,
    pub(crate) running: Mutex<Vec<String>>,
}

impl Watch {
    pub(crate) fn message(&self) -> String {
        self.running.lock().map(|r| r.join(", ")).unwrap_or_default()
    }
}

/// The integration budget of one call: `timeout` seconds of wall clock for
/// all its integrations (`None`: none) and at most `max_steps` steps per
/// integration loop.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Budget {
    pub(crate) timeout: Option<f64>,
    pub(crate) max_steps: Option<usize>,
}

impl Budget {
    pub(crate) fn new(timeout: Option<f64>, max_steps: Option<usize>) -> Res<Self> {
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

    pub(crate) fn limits(&self) -> Limits {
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
pub(crate) fn run<T: Send>(py: Python<'_>, budget: Budget, progress: Option<Bound<'_, PyAny>>, work: impl FnOnce(&Watch) -> Res<T> + Send) -> PyResult<T> {
    run_with(py, budget, progress, true, work)
}

/// [`run`], or, with `interruptible` false, `work` on the calling thread
/// with the GIL released: no worker thread to start (its cost dominates a
/// short call), but neither Ctrl-C nor progress until it returns.
pub(crate) fn run_with<T: Send>(py: Python<'_>, budget: Budget, progress: Option<Bound<'_, PyAny>>, interruptible: bool, work: impl FnOnce(&Watch) -> Res<T> + Send) -> PyResult<T> {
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
pub(crate) fn panicked(panic: Box<dyn std::any::Any + Send>) -> Failure {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    Failure::Internal(format!("internal error in magswim (please report): {what}"))
}
