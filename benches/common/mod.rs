//! Shared by the benchmark harnesses: the problem they all integrate (the
//! paper swimmer at a = 10⁻³, ψ = 0.2 over t ∈ [0, 2·10⁴] from Q(0) = I), the
//! tight reference, wall-clock timing, and table output.

#![allow(dead_code)]

use std::time::Instant;

use magswim::dynamics::taylor_q::QColumnsTaylor;
use magswim::dynamics::{Form, Model, Params, QColumns};
use magswim::integrate::taylor::{Taylor, TaylorOptions};
use magswim::integrate::{Limits, Stepper, integrate_to};
use magswim::linalg::Mat3;
use magswim::real::{Mpfr, Real};
use magswim::swimmer::Swimmer;

/// Mason number.
pub const A: f64 = 1e-3;
/// Cone angle.
pub const PSI: f64 = 0.2;
/// End of the integration.
pub const T_END: f64 = 2e4;
/// Precision of the reference run.
pub const REF_BITS: u32 = 320;
/// Precision of the run that checks the reference.
pub const CHECK_BITS: u32 = 256;

/// The paper swimmer's model at `bits` (P recomputed there from the
/// decimals of the swimmer file).
pub fn model<R: Real>(bits: u32) -> Model<R> {
    let sw = Swimmer::paper_helix();
    let d = sw.derived_at::<R>(bits).expect("the paper swimmer is valid at any precision");
    Model::new(d.p, Params::from_f64(A, PSI, bits).expect("valid parameters"))
}

/// Q(t_end) from Q(0) = I by magswim's Taylor method at `bits`
/// (tolerance 64·2^(−bits)), with the run's statistics.
pub fn taylor_mpfr(bits: u32, t_end: f64) -> (Mat3<Mpfr>, magswim::integrate::Stats) {
    let m = model::<Mpfr>(bits);
    let form = QColumns(m.clone());
    let zero = Mpfr::from_f64(0.0, bits);
    let y0 = form.state(&zero, &Mat3::identity(bits));
    let te = Mpfr::parse_decimal(&format!("{t_end:?}"), bits).expect("a finite end time");
    let mut st = Taylor::new(QColumnsTaylor::new(&m), zero, &y0, TaylorOptions::for_precision(bits)).expect("valid start");
    integrate_to(&mut st, &te, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).expect("the run completes");
    (form.rotation(&te, st.y()), st.stats())
}

/// The reference Q(t_end) at [`REF_BITS`] and its own error estimate, the
/// largest difference from the run at [`CHECK_BITS`].
pub fn reference(t_end: f64) -> (Mat3<Mpfr>, f64) {
    let (q_ref, _) = taylor_mpfr(REF_BITS, t_end);
    let (q_chk, _) = taylor_mpfr(CHECK_BITS, t_end);
    let diff = max_abs_diff(&q_chk, &q_ref);
    (q_ref, diff)
}

/// max |a − b| over the nine entries, at the precision of `b`.
pub fn max_abs_diff(a: &Mat3<Mpfr>, b: &Mat3<Mpfr>) -> f64 {
    let prec = b.0[0][0].prec();
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let x = Mpfr(rug::Float::with_val(prec, &a.0[i][j].0));
            worst = worst.max((x - &b.0[i][j]).abs().to_f64());
        }
    }
    worst
}

/// max |a − b| with `a` in f64.
pub fn max_abs_diff_f64(a: &Mat3<f64>, b: &Mat3<Mpfr>) -> f64 {
    let prec = b.0[0][0].prec();
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            worst = worst.max((Mpfr::from_f64(a.0[i][j], prec) - &b.0[i][j]).abs().to_f64());
        }
    }
    worst
}

/// Wall-clock times of repeated runs.
#[derive(Clone, Copy, Debug)]
pub struct Timing {
    /// Fastest run (s).
    pub best: f64,
    /// Median run (s).
    pub median: f64,
    /// Runs.
    pub runs: usize,
}

/// Runs `f` until `runs` runs or `budget` seconds have passed (at least
/// once), and reports the best and the median wall time.
pub fn time_runs(runs: usize, budget: f64, mut f: impl FnMut()) -> Timing {
    let start = Instant::now();
    let mut times = Vec::with_capacity(runs);
    while times.len() < runs.max(1) {
        let t0 = Instant::now();
        f();
        times.push(t0.elapsed().as_secs_f64());
        if start.elapsed().as_secs_f64() > budget {
            break;
        }
    }
    times.sort_by(f64::total_cmp);
    Timing { best: times[0], median: times[times.len() / 2], runs: times.len() }
}

/// Times `a` and `b` in alternation (a, b, a, b, …) so that a change of the
/// machine's load hits both alike; `runs` pairs or `budget` seconds.
pub fn time_pair(runs: usize, budget: f64, mut a: impl FnMut(), mut b: impl FnMut()) -> (Timing, Timing) {
    let start = Instant::now();
    let (mut ta, mut tb) = (Vec::with_capacity(runs), Vec::with_capacity(runs));
    while ta.len() < runs.max(1) {
        let t0 = Instant::now();
        a();
        ta.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        b();
        tb.push(t0.elapsed().as_secs_f64());
        if start.elapsed().as_secs_f64() > budget {
            break;
        }
    }
    let summary = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        Timing { best: v[0], median: v[v.len() / 2], runs: v.len() }
    };
    (summary(ta), summary(tb))
}

/// A duration with a unit that keeps three significant digits.
pub fn fmt_secs(s: f64) -> String {
    if s < 1e-3 {
        format!("{:.1} µs", s * 1e6)
    } else if s < 1.0 {
        format!("{:.2} ms", s * 1e3)
    } else {
        format!("{s:.2} s")
    }
}

/// A Markdown table: header and rows of cells, padded.
pub fn markdown_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let n = header.len();
    let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate().take(n) {
            width[i] = width[i].max(c.chars().count());
        }
    }
    let line = |cells: Vec<String>| -> String {
        let padded: Vec<String> = cells.iter().enumerate().map(|(i, c)| format!("{c:<w$}", w = width[i])).collect();
        format!("| {} |\n", padded.join(" | "))
    };
    let mut out = line(header.iter().map(|s| s.to_string()).collect());
    out.push_str(&line(width.iter().map(|w| "-".repeat(*w)).collect()));
    for r in rows {
        out.push_str(&line(r.clone()));
    }
    out
}
