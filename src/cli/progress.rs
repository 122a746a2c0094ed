//! Progress on a terminal: a bar with the current item and an estimate of
//! the time left, or a spinner with the elapsed time when the amount of work
//! is not known in advance. Drawn on stderr, and only when stderr is a
//! terminal and `--quiet` is not given, so that pipes, files and tests see
//! the output of the command alone. A bar or spinner dropped early (an
//! error) clears its line, so the one-line error stands alone.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use indicatif::{ProgressBar, ProgressFinish, ProgressStyle};

static QUIET: AtomicBool = AtomicBool::new(false);

/// `--quiet`: no progress for the rest of the process.
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Whether `--quiet` was given.
pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

fn shown() -> bool {
    !QUIET.load(Ordering::Relaxed) && std::io::stderr().is_terminal()
}

/// A bar over `len` items of `unit` (claims, figures, samples …); the
/// message is the current item.
pub fn bar(len: u64, unit: &str) -> ProgressBar {
    if !shown() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len).with_finish(ProgressFinish::AndClear);
    let template = format!("{{spinner}} [{{elapsed_precise}}] {{bar:30}} {{pos}}/{{len}} {unit}, eta {{eta}}  {{wide_msg}}");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        pb.set_style(style);
    }
    pb.enable_steady_tick(Duration::from_millis(200));
    pb
}

/// A bar over a fraction of a range, in thousandths (continuation from one
/// parameter value to another); the message is the current point.
pub fn fraction(what: &str) -> ProgressBar {
    if !shown() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(1000).with_finish(ProgressFinish::AndClear);
    let template = format!("{{spinner}} [{{elapsed_precise}}] {{bar:30}} {{percent}} % of {what}, eta {{eta}}  {{wide_msg}}");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        pb.set_style(style);
    }
    pb.enable_steady_tick(Duration::from_millis(200));
    pb
}

/// A spinner for one computation of unknown length: what it does, and the
/// elapsed time.
pub fn spinner(msg: impl Into<String>) -> ProgressBar {
    if !shown() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new_spinner().with_finish(ProgressFinish::AndClear);
    if let Ok(style) = ProgressStyle::with_template("{spinner} [{elapsed_precise}] {wide_msg}") {
        pb.set_style(style);
    }
    pb.set_message(msg.into());
    pb.enable_steady_tick(Duration::from_millis(200));
    pb
}
