//! The Rust side of `python/benches/overhead.py`: the same work as the
//! Python calls, through the library directly, in the profile of the wheel
//! (`cargo run -p magswim-python --example rust_api`). Prints JSON.
//!
//! 1. the SO(3) period at (a, ψ) = (10⁻³, 0.2) on the paper's helix, as
//!    `magswim period` and `magswim.period` compute it (DOP853 at 10⁻¹²);
//! 2. 10⁴ short simulations (t = 0.5 at (0.3, 0.8), Taylor f64 at 10⁻¹²,
//!    Q recorded after every step), as `magswim.simulate` runs them.

use std::time::Instant;

use magswim::dynamics::taylor_q::QColumnsTaylor;
use magswim::dynamics::{Form, Model, QColumns};
use magswim::integrate::taylor::{Taylor, TaylorOptions};
use magswim::integrate::{Limits, Stepper, integrate_to};
use magswim::linalg::Mat3;
use magswim::period::PeriodOptions;
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;

fn period(sw: &Swimmer) -> f64 {
    let sim = Sim::<f64>::new(sw, Accuracy::Dop853 { tol: 1e-12 }).expect("the helix");
    let params = magswim::parse::params::<f64>("1e-3", "0.2", 53).expect("a and ψ");
    let model = Model::new(sim.d.p.clone(), params);
    let tr = magswim::measure::transient::inner_layer(&sim.d, 53);
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: 200.0 * std::f64::consts::PI / 1e-3 + 1e4 };
    sim.period(&model, &Mat3::identity(53), &opts).expect("a period").period
}

fn short_simulation(sw: &Swimmer) -> usize {
    let params = magswim::parse::params::<f64>("0.3", "0.8", 53).expect("a and ψ");
    let form = QColumns(Model::new(sw.d.p.clone(), params));
    let q0 = Mat3::identity(53);
    let y0 = form.state(&0.0, &q0);
    let mut st = Taylor::new(QColumnsTaylor::new(&form.0), 0.0, &y0, TaylorOptions::with_tol(1e-12)).expect("a stepper");
    let mut qs = vec![q0];
    integrate_to(&mut st, &0.5, &Limits::default(), |s| {
        qs.push(form.rotation(s.t(), s.y()));
        std::ops::ControlFlow::Continue(())
    })
    .expect("t = 0.5");
    qs.len()
}

fn main() {
    let sw = Swimmer::paper_helix();
    let mut best = f64::INFINITY;
    let mut t = 0.0;
    for _ in 0..3 {
        let start = Instant::now();
        t = period(&sw);
        best = best.min(start.elapsed().as_secs_f64());
    }
    let n = 10_000;
    let start = Instant::now();
    let mut samples = 0;
    for _ in 0..n {
        samples += short_simulation(&sw);
    }
    let sims = start.elapsed().as_secs_f64();
    println!(
        "{{\"period\": {t:?}, \"period_seconds\": {best:.6}, \"simulations\": {n}, \"simulations_seconds\": {sims:.6}, \"samples_per_simulation\": {}}}",
        samples / n
    );
}
