//! Multi-scale integration against direct integration, side by side in one
//! run, on the paper's swimmer:
//!
//! * the drift rate of `high-a/drift-rate` at ψ = 0.5, a = 10, 10², 10³, 10⁴:
//!   stroboscopic averaging + Newton (f64 DOP853(10⁻¹²) and 128-bit MPFR
//!   rungs), τ fitted over the claim's `ORBIT_FIT_PERIODS` crossings,
//!   against the direct section fit (DOP853(10⁻¹²)), which runs
//!   where its estimated cost is below a minute; errors relative to the
//!   192-bit multiscale value, and the printed formula's relative error;
//! * the SO(3) period at ψ = 0.2, a = 10⁻³ … 10⁻⁹: Radau IIA at 10⁻¹²
//!   against DOP853(10⁻¹²) where that finishes (its cost estimated from a
//!   probe run otherwise); errors relative to Radau at 10⁻¹³, and the
//!   low-a formula's relative error.
//!
//! ```text
//! cargo bench --bench multiscale
//! ```

use std::time::Instant;

use magswim::claims::high_a::ORBIT_FIT_PERIODS;
use magswim::measure::drift::{Sampling, drift_fit, drift_window, q_on_family};
use magswim::measure::transient::high_a as transient_time;
use magswim::paper::high_a::tau1_printed;
use magswim::dynamics::{Form, QColumns};
use magswim::linalg::{Mat3, Vec3};
use magswim::multiscale::{drift_rate_multiscale, estimate_cost, stiff_period};
use magswim::period::{PeriodOptions, find_period};
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Sim, SimReal};
use magswim::swimmer::Swimmer;

/// Direct runs estimated to take longer than this are not run.
const DIRECT_BUDGET_SECONDS: f64 = 60.0;

fn secs(s: f64) -> String {
    if s < 1e-3 { format!("{:.1} µs", s * 1e6) } else if s < 1.0 { format!("{:.1} ms", s * 1e3) } else { format!("{s:.2} s") }
}

fn drift_table(sw: &Swimmer) {
    println!("## Drift rate dτ/dt, ψ = 0.5\n");
    println!("| a | method | time | dτ/dt | rel. error vs 192-bit | printed formula rel. error |");
    println!("|---|---|---|---|---|---|");
    let psi = 0.5;
    let mut times_f64 = Vec::new();
    for a in [10.0, 1e2, 1e3, 1e4] {
        let s192 = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: 192 }).expect("swimmer");
        let m192 = s192.model(a, psi).expect("params");
        let (reference, _) = drift_rate_multiscale(&s192, &m192, ORBIT_FIT_PERIODS).expect("192-bit reference");
        let reference = reference.slope.to_f64();
        let pred = tau1_printed(&s192.d, &m192.params).to_f64() / a;
        let formula = ((pred - reference) / reference).abs();
        let row = |method: &str, t: Option<f64>, v: Option<f64>, note: &str| {
            println!(
                "| {a:e} | {method} | {} | {} | {} | {formula:.2e} |",
                t.map_or(note.to_string(), secs),
                v.map_or("—".into(), |v| format!("{v:.12e}")),
                v.map_or("—".into(), |v| format!("{:.1e}", ((v - reference) / reference).abs()))
            );
        };
        // multiscale, f64
        let s64 = Sim::<f64>::new(sw, Accuracy::Dop853 { tol: 1e-12 }).expect("swimmer");
        let m64 = s64.model(a, psi).expect("params");
        let c = Instant::now();
        let (o, _) = drift_rate_multiscale(&s64, &m64, ORBIT_FIT_PERIODS).expect("multiscale f64");
        let t = c.elapsed().as_secs_f64();
        times_f64.push(t);
        row("averaging + Newton, f64 DOP853(1e-12)", Some(t), Some(o.slope), "");
        // multiscale, 128 bits
        let s128 = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: 128 }).expect("swimmer");
        let m128 = s128.model(a, psi).expect("params");
        let c = Instant::now();
        let (o, _) = drift_rate_multiscale(&s128, &m128, ORBIT_FIT_PERIODS).expect("multiscale 128");
        row("averaging + Newton, 128 bits", Some(c.elapsed().as_secs_f64()), Some(o.slope.to_f64()), "");
        // direct
        let q0 = q_on_family(&s64.d, &m64.params);
        let t_tr = transient_time(&s64.d, psi, &Vec3(q0.col(2).0));
        let window = drift_window(&s64.d, a, psi);
        let form = QColumns(m64.clone());
        let y0 = form.state(&0.0, &q0);
        let (est_steps, est_secs) =
            estimate_cost(|| f64::stepper(&form, 0.0, &y0, s64.acc), t_tr + window).expect("probe");
        if est_secs <= DIRECT_BUDGET_SECONDS {
            let c = Instant::now();
            let fit = drift_fit(&s64, &m64, window, Sampling::Section).expect("direct fit");
            row("direct section fit, DOP853(1e-12)", Some(c.elapsed().as_secs_f64()), Some(fit.slope), "");
        } else {
            row("direct section fit, DOP853(1e-12)", None, None, &format!("not run: ~{est_steps:.1e} steps, ~{}", secs(est_secs)));
        }
    }
    println!(
        "\naveraging + Newton in f64: time at a = 10⁴ / time at a = 10: {:.2}\n",
        times_f64[3] / times_f64[0]
    );
}

fn period_table(sw: &Swimmer) {
    println!("## SO(3) period, ψ = 0.2\n");
    println!("| a | method | time | steps | T | rel. error vs Radau(1e-13) | low-a formula rel. error |");
    println!("|---|---|---|---|---|---|---|");
    let psi = 0.2;
    for k in 3..=9 {
        let a = 10f64.powi(-k);
        let sim = Sim::<f64>::new(sw, Accuracy::Dop853 { tol: 1e-12 }).expect("swimmer");
        let model = sim.model(a, psi).expect("params");
        let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params);
        let tr = magswim::measure::transient::inner_layer(&sim.d, 53);
        let opts = PeriodOptions { transient: tr, periods: 2, max_time: 4.0 * guess + 100.0 };
        let q0 = Mat3::identity(53);
        let reference = stiff_period(&sim, &model, &q0, &opts, 1e-13).expect("Radau 1e-13").period;
        let formula = ((guess - reference) / reference).abs();
        let row = |method: &str, t: Option<f64>, steps: String, v: Option<f64>, note: &str| {
            println!(
                "| {a:.0e} | {method} | {} | {steps} | {} | {} | {formula:.2e} |",
                t.map_or(note.to_string(), secs),
                v.map_or("—".into(), |v| format!("{v:.12e}")),
                v.map_or("—".into(), |v| format!("{:.1e}", ((v - reference) / reference).abs()))
            );
        };
        let c = Instant::now();
        let r = stiff_period(&sim, &model, &q0, &opts, 1e-12).expect("Radau");
        row("Radau IIA (1e-12)", Some(c.elapsed().as_secs_f64()), r.stats.accepted_steps.to_string(), Some(r.period), "");
        let form = QColumns(model.clone());
        let y0 = form.state(&0.0, &q0);
        let (est_steps, est_secs) = estimate_cost(|| f64::stepper(&form, 0.0, &y0, sim.acc), tr + 3.0 * guess).expect("probe");
        if est_secs <= DIRECT_BUDGET_SECONDS {
            let c = Instant::now();
            let mut st = f64::stepper(&form, 0.0, &y0, sim.acc).expect("stepper");
            let d = find_period(&mut *st, &form, &opts, &sim.limits).expect("DOP853 period");
            row("DOP853 (1e-12)", Some(c.elapsed().as_secs_f64()), st.stats().accepted_steps.to_string(), Some(d.period), "");
        } else {
            row("DOP853 (1e-12)", None, format!("~{est_steps:.1e}"), None, &format!("not run: ~{}", secs(est_secs)));
        }
    }
    println!();
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let filter: Vec<&String> = args.iter().filter(|a| !a.starts_with('-')).collect();
    if !filter.is_empty() && !filter.iter().any(|f| "multiscale".contains(f.as_str())) {
        return;
    }
    let sw = Swimmer::paper_helix();
    println!("# Multi-scale integration vs direct integration (paper swimmer)\n");
    drift_table(&sw);
    period_table(&sw);
}
