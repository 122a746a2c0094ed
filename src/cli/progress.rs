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

/// A bar over items of known expected cost (claims, in expected seconds):
/// the bar fills with the expected work done, counting an item being
/// worked on by its elapsed time up to 90 % of its cost, and the time left
/// is the expected work left at the rate of work measured so far. The
/// message names the items being worked on, in full.
pub struct CostBar {
    pb: ProgressBar,
    state: std::sync::Arc<std::sync::Mutex<CostState>>,
    stop: std::sync::Arc<AtomicBool>,
    ticker: Option<std::thread::JoinHandle<()>>,
}

struct CostState {
    unit: String,
    costs: std::collections::HashMap<String, f64>,
    total: f64,
    done: f64,
    n_done: usize,
    n: usize,
    running: Vec<(String, std::time::Instant)>,
    start: std::time::Instant,
    after: Option<String>,
}

impl CostState {
    fn draw(&self, pb: &ProgressBar) {
        let now = std::time::Instant::now();
        let partial: f64 = self
            .running
            .iter()
            .map(|(id, t)| (now - *t).as_secs_f64().min(0.9 * self.costs.get(id).copied().unwrap_or(0.0)))
            .sum();
        let work = (self.done + partial).min(self.total);
        let fraction = if self.total > 0.0 { work / self.total } else { 1.0 };
        pb.set_position((1000.0 * fraction) as u64);
        let elapsed = (now - self.start).as_secs_f64();
        let eta = if self.n_done == self.n {
            String::new()
        } else if work > 0.0 && elapsed > 1.0 {
            format!(", about {} left", seconds_text((self.total - work) * elapsed / work))
        } else {
            String::new()
        };
        pb.set_prefix(format!("{}/{} {}{eta}", self.n_done, self.n, self.unit));
        let names: Vec<&str> = self.running.iter().map(|(id, _)| id.as_str()).collect();
        match &self.after {
            Some(m) if self.n_done == self.n => pb.set_message(m.clone()),
            _ => pb.set_message(names.join(", ")),
        }
    }
}

/// "42 s", "3 min 5 s".
fn seconds_text(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    if s < 60 { format!("{s} s") } else { format!("{} min {} s", s / 60, s % 60) }
}

impl CostBar {
    /// A bar over `items` (id, expected cost > 0) of `unit`; `after` is shown
    /// once every item is done (the work that follows them).
    pub fn new(items: &[(String, f64)], unit: &str, after: Option<String>) -> CostBar {
        let state = CostState {
            unit: unit.to_string(),
            costs: items.iter().cloned().collect(),
            total: items.iter().map(|(_, c)| c.max(0.0)).sum(),
            done: 0.0,
            n_done: 0,
            n: items.len(),
            running: Vec::new(),
            start: std::time::Instant::now(),
            after,
        };
        let state = std::sync::Arc::new(std::sync::Mutex::new(state));
        let stop = std::sync::Arc::new(AtomicBool::new(false));
        if !shown() {
            return CostBar { pb: ProgressBar::hidden(), state, stop, ticker: None };
        }
        let pb = ProgressBar::new(1000).with_finish(ProgressFinish::AndClear);
        if let Ok(style) = ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:25} {prefix}  {wide_msg}") {
            pb.set_style(style);
        }
        pb.enable_steady_tick(Duration::from_millis(200));
        let ticker = {
            let (pb, state, stop) = (pb.clone(), state.clone(), stop.clone());
            std::thread::spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    if let Ok(s) = state.lock() {
                        s.draw(&pb);
                    }
                    std::thread::sleep(Duration::from_millis(250));
                }
            })
        };
        CostBar { pb, state, stop, ticker: Some(ticker) }
    }

    /// The item `id` starts.
    pub fn start(&self, id: &str) {
        if let Ok(mut s) = self.state.lock() {
            s.running.push((id.to_string(), std::time::Instant::now()));
            s.draw(&self.pb);
        }
    }

    /// The item `id` is done.
    pub fn finish(&self, id: &str) {
        if let Ok(mut s) = self.state.lock() {
            s.running.retain(|(r, _)| r != id);
            s.done += s.costs.get(id).copied().unwrap_or(0.0);
            s.n_done += 1;
            s.draw(&self.pb);
        }
    }

    /// Clears the bar.
    pub fn finish_and_clear(mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.ticker.take() {
            let _ = t.join();
        }
        self.pb.finish_and_clear();
    }
}

impl Drop for CostBar {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}
