//! Computer-assisted proofs of periodic orbits, side by side: the width of
//! the period enclosure and the wall-clock and CPU time of
//! `certify_period_str` at several precisions, next to magswim's
//! non-rigorous periods in the same run (DOP853 in f64 at 10⁻¹³, the
//! integrator of the proof's candidate, and Taylor in MPFR at 256 bits) and
//! CAPD's published example.
//!
//! `cargo bench --bench prove_orbit` (all rows) or
//! `cargo bench --bench prove_orbit -- quick` (f64 and 128 bits at
//! a = 0.0159 only). A bench binary, not criterion: one proof takes seconds
//! to a minute, and the width is the result as much as the time.

use std::time::Instant;

use magswim::period::PeriodOptions;
use magswim::real::Mpfr;
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;
use magswim::validated::{ProveOptions, certify_period_str};

/// CPU seconds of this process (user + system, all threads).
fn cpu() -> f64 {
    magswim::validated::certify::process_cpu_seconds()
}

/// The non-rigorous f64 period (DOP853 at 10⁻¹³ through the transient and
/// two periods), its wall and CPU seconds.
fn period_f64(sw: &Swimmer, a: f64, psi: f64) -> (f64, f64, f64) {
    let sim = Sim::<f64>::new(sw, Accuracy::Dop853 { tol: 1e-13 }).expect("swimmer");
    let m = sim.model(a, psi).expect("parameters");
    let tr = magswim::measure::transient::inner_layer(&sim.d, 53);
    let (t, c) = (Instant::now(), cpu());
    let r = sim
        .period(&m, &magswim::linalg::Mat3::identity(53), &PeriodOptions { transient: tr, periods: 2, max_time: 200.0 * std::f64::consts::PI / a.min(1.0) + 1e4 })
        .expect("period");
    (r.period, t.elapsed().as_secs_f64(), cpu() - c)
}

fn period_256(sw: &Swimmer, a: f64, psi: f64) -> (String, f64) {
    let sim = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: 256 }).expect("swimmer");
    let m = sim.model(a, psi).expect("parameters");
    let tr = magswim::measure::transient::inner_layer(&sim.d, 256);
    let t = Instant::now();
    let r = sim
        .period(&m, &magswim::linalg::Mat3::identity(256), &PeriodOptions { transient: tr, periods: 2, max_time: 1e5 })
        .expect("period");
    (r.period.0.to_string_radix(10, Some(40)), t.elapsed().as_secs_f64())
}

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let sw = Swimmer::paper_helix();
    let rows: Vec<(&str, &str, Vec<u32>)> = if quick {
        vec![("0.0159", "2.80", vec![53, 128])]
    } else {
        vec![("1e-3", "0.2", vec![53, 128, 256]), ("0.0159", "2.80", vec![53, 128, 256]), ("0.0208", "2.80", vec![53])]
    };
    println!("| a | ψ | bits | proved | period enclosure | width | relative width | stable | steps | s | CPU s |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut refs = Vec::new();
    for (a, psi, bits) in &rows {
        for &b in bits {
            let (t, c0) = (Instant::now(), cpu());
            match certify_period_str(&sw, a, psi, &ProveOptions::at(b)) {
                Ok(c) => println!(
                    "| {a} | {psi} | {b} | yes | [{}, {}] | {:.2e} | {:.2e} | {:?} | {} | {:.2} | {:.2} |",
                    c.period_lo,
                    c.period_hi,
                    c.width,
                    c.relative_width,
                    c.stable,
                    c.steps,
                    t.elapsed().as_secs_f64(),
                    cpu() - c0
                ),
                Err(e) => println!("| {a} | {psi} | {b} | no: {e} | | | | | | {:.2} | {:.2} |", t.elapsed().as_secs_f64(), cpu() - c0),
            }
        }
        let (af, pf) = (a.parse().unwrap(), psi.parse().unwrap());
        refs.push((a.to_string(), psi.to_string(), period_f64(&sw, af, pf), period_256(&sw, af, pf)));
    }
    println!();
    println!("| a | ψ | non-rigorous f64 period (DOP853 10⁻¹³) | s | CPU s | non-rigorous period (`magswim period --precision 256`) | s |");
    println!("|---|---|---|---|---|---|---|");
    for (a, psi, (p64, s64, c64), (p, s)) in refs {
        println!("| {a} | {psi} | {p64:.15} | {s64:.3} | {c64:.3} | {p} | {s:.2} |");
    }
    println!();
    println!("CAPD (C++, C¹-Lohner, double intervals), published examples: the Rössler periodic orbit's");
    println!("period enclosed in an interval 3.6·10⁻¹³ wide; 116 Lorenz periodic orbits proved in under 6 s.");
}
