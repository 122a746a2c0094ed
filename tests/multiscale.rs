//! Multi-scale integration: stroboscopic averaging against direct
//! integration at large a, Radau IIA against DOP853 at small a, the drift
//! rate by averaging + Newton against the direct section fit, the refusal of
//! out-of-reach requests, and the planted errors each comparison catches.

use magswim::measure::drift::{Sampling, drift_fit, drift_window, q_on_family};
use magswim::paper::high_a::tau1_printed;
use magswim::dynamics::{Model, Params};
use magswim::error::IntegrationError;
use magswim::integrate::stroboscopic::{StroboscopicOptions, advance};
use magswim::integrate::Limits;
use magswim::linalg::Mat3;
use magswim::multiscale::{check_reach, check_sim_reach, drift_rate_multiscale, stiff_period};
use magswim::period::PeriodOptions;
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;
use magswim::tolerances::{RADAU_PERIOD_TOL, STROBOSCOPIC_MACRO_TOL, STROBOSCOPIC_MICRO_TOL};

/// Q(NT) by direct Taylor f64 integration at 10⁻¹⁵.
fn direct(model: &Model<f64>, q0: &Mat3<f64>, t_end: f64) -> Mat3<f64> {
    let sim = Sim::<f64>::f64(&Swimmer::paper_helix(), Accuracy::TaylorF64 { tol: 1e-15 });
    sim.run(model, q0, &0.0, &t_end, |_, _| {}).unwrap()
}

fn max_diff(a: &Mat3<f64>, b: &Mat3<f64>) -> f64 {
    a.sub(b).max_abs()
}

/// At a = 20 and 50 the averaged state after ~30 time units (the transient
/// from the family frame) agrees with direct integration within its error
/// estimate, and the estimate is small.
#[test]
fn stroboscopic_averaging_agrees_with_direct_integration() {
    let sw = Swimmer::paper_helix();
    for a in [20.0, 50.0] {
        let model = Model::new(sw.d.p.clone(), Params::new(a, 0.5).unwrap());
        let q0 = q_on_family(&sw.d, &model.params);
        let period = std::f64::consts::TAU / a;
        let n = (30.0 / period).ceil() as u64;
        let r = advance(&model, &q0, n, &StroboscopicOptions::new(magswim::sim::Accuracy::TaylorF64 { tol: STROBOSCOPIC_MICRO_TOL }, STROBOSCOPIC_MACRO_TOL), &Limits::default())
            .unwrap();
        let d = direct(&model, &q0, r.t);
        let diff = max_diff(&r.q, &d);
        println!(
            "a = {a}: N = {n}, macro steps {} (+{} rejected), micro turns {}, |SAM − direct| = {diff:.2e}, estimate {:.2e} (stencil {:.1e})",
            r.macro_steps, r.rejected, r.micro_periods, r.error_estimate, r.stencil_error
        );
        assert!(diff <= r.error_estimate.max(1e-12), "a = {a}: difference {diff:e} above the estimate {:e}", r.error_estimate);
        assert!(diff < 1e-7, "a = {a}: {diff:e}");
        // the comparison has power: the direct run at a perturbed by 10⁻⁷ is
        // told apart (the phase error 10⁻⁷·a·t is far above the estimate)
        let wrong = Model::new(sw.d.p.clone(), Params::new(a * (1.0 + 1e-7), 0.5).unwrap());
        let dw = direct(&wrong, &q0, r.t);
        let diff_w = max_diff(&r.q, &dw);
        assert!(diff_w > 10.0 * r.error_estimate, "a = {a}: planted error {diff_w:e} not above {:e}", r.error_estimate);
    }
}

/// Up to `MULTISCALE_DIRECT_TURNS` field turns `stroboscopic_state`
/// integrates directly (no macro step), beyond it it averages; at a = 120
/// (2 865 turns to t = 150, the paper helix, from Q(0) = I as
/// `high-a/alignment` starts) the direct state agrees with the averaged one
/// within the averaging's error estimate, and the averaging integrated more
/// turns than the interval spans (which is why the short transients are
/// integrated directly). Planted: the state one field turn later is told
/// apart.
#[test]
fn short_transients_are_integrated_directly() {
    use magswim::multiscale::stroboscopic_state;
    use magswim::tolerances::MULTISCALE_DIRECT_TURNS;
    let sw = Swimmer::paper_helix();
    let a = 120.0;
    let model = Model::new(sw.d.p.clone(), Params::new(a, 0.5).unwrap());
    let q0 = Mat3::<f64>::identity(53);
    let t = 150.0;
    let n = (t * a / std::f64::consts::TAU).ceil() as u64;
    assert!(n <= MULTISCALE_DIRECT_TURNS);
    let s = stroboscopic_state(&model, &q0, t, STROBOSCOPIC_MACRO_TOL, &Limits::default()).unwrap();
    assert_eq!((s.macro_steps, s.periods, s.micro_periods), (0, n, n));
    let avg = advance(&model, &q0, n, &StroboscopicOptions::new(Accuracy::TaylorF64 { tol: STROBOSCOPIC_MICRO_TOL }, STROBOSCOPIC_MACRO_TOL), &Limits::default()).unwrap();
    let diff = max_diff(&s.q, &avg.q);
    println!("a = {a}: N = {n}, averaging {} macro steps, {} micro turns; |direct − averaged| = {diff:.2e}, estimate {:.2e}", avg.macro_steps, avg.micro_periods, avg.error_estimate);
    assert!(diff <= avg.error_estimate.max(1e-12), "{diff:e} above {:e}", avg.error_estimate);
    assert!(avg.micro_periods > n, "averaging {} turns for {n}", avg.micro_periods);
    let later = stroboscopic_state(&model, &q0, (n + 1) as f64 * std::f64::consts::TAU / a, STROBOSCOPIC_MACRO_TOL, &Limits::default()).unwrap();
    assert_eq!(later.periods, n + 1);
    assert!(max_diff(&later.q, &s.q) > 10.0 * avg.error_estimate.max(1e-12), "{:e}", max_diff(&later.q, &s.q));
    // beyond the threshold it averages
    let far = stroboscopic_state(&model, &q0, (MULTISCALE_DIRECT_TURNS + 1) as f64 * std::f64::consts::TAU / a, STROBOSCOPIC_MACRO_TOL, &Limits::default()).unwrap();
    assert!(far.macro_steps > 0);
}

/// The cost of averaging does not grow with a: the micro turns integrated at
/// a = 10⁴ are within a factor 3 of those at a = 100 (for 100× more field
/// turns).
#[test]
fn stroboscopic_cost_is_independent_of_a() {
    let sw = Swimmer::paper_helix();
    let mut turns = Vec::new();
    for a in [100.0, 1e4] {
        let model = Model::new(sw.d.p.clone(), Params::new(a, 0.5).unwrap());
        let q0 = q_on_family(&sw.d, &model.params);
        let n = (30.0 * a / std::f64::consts::TAU).ceil() as u64;
        let r = advance(&model, &q0, n, &StroboscopicOptions::new(magswim::sim::Accuracy::TaylorF64 { tol: STROBOSCOPIC_MICRO_TOL }, STROBOSCOPIC_MACRO_TOL), &Limits::default())
            .unwrap();
        println!("a = {a}: {} macro steps, {} micro turns for {n} field turns, estimate {:.1e}", r.macro_steps, r.micro_periods, r.error_estimate);
        turns.push(r.micro_periods as f64);
    }
    assert!(turns[1] < 3.0 * turns[0], "{turns:?}");
}

/// Averaging + Newton gives the drift rate of the direct section fit at
/// a = 20 and 50 (f64, DOP853 10⁻¹²) to within the fit's own errors.
#[test]
fn multiscale_drift_rate_agrees_with_the_direct_fit() {
    let sw = Swimmer::paper_helix();
    for a in [20.0, 50.0] {
        let sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-12 }).unwrap();
        let model = sim.model(a, 0.5).unwrap();
        let (o, sam) = drift_rate_multiscale(&sim, &model, 4).unwrap();
        let window = drift_window(&sim.d, a, 0.5);
        let fit = drift_fit(&sim, &model, window, Sampling::Section).unwrap();
        let pred = tau1_printed(&sim.d, &model.params) / a;
        let rel = (o.slope - fit.slope).abs() / fit.slope.abs();
        println!(
            "a = {a}: multiscale {:.12e} (Newton {} steps, SAM {} macro steps), direct fit {:.12e} ± {:.1e}; rel. difference {rel:.2e}; printed {pred:.12e}",
            o.slope, o.iterations, sam.macro_steps, fit.slope, fit.slope_stderr
        );
        assert!(rel < 1e-6, "a = {a}: {rel:e}");
        // and both are far from a drift rate off by 10⁻⁴ (the claims'
        // smallest relative error at these a is ~10⁻⁵)
        assert!((o.slope - fit.slope * (1.0 + 1e-4)).abs() > 10.0 * (o.slope - fit.slope).abs());
    }
}

/// Radau IIA gives the period of DOP853 at a = 10⁻³ and 10⁻⁴ (relative
/// 10⁻⁷), and at a = 10⁻⁹ in about a thousand steps (DOP853 would need ~3·10⁸).
#[test]
fn stiff_period_agrees_with_dop853_and_its_cost_does_not_grow() {
    let sw = Swimmer::paper_helix();
    let psi = 0.2;
    let mut steps = Vec::new();
    for a in [1e-3, 1e-4, 1e-9] {
        let sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-12 }).unwrap();
        let model = sim.model(a, psi).unwrap();
        let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params);
        let tr = magswim::measure::transient::inner_layer(&sim.d, 53);
        let opts = PeriodOptions { transient: tr, periods: 2, max_time: 4.0 * guess + 100.0 };
        let clock = std::time::Instant::now();
        let r = stiff_period(&sim, &model, &Mat3::identity(53), &opts, RADAU_PERIOD_TOL).unwrap();
        let secs = clock.elapsed().as_secs_f64();
        steps.push(r.stats.accepted_steps);
        if a >= 1e-4 {
            let d = sim.period(&model, &Mat3::identity(53), &opts).unwrap();
            let rel = (r.period - d.period).abs() / d.period;
            println!(
                "a = {a:e}: Radau T = {:.12e} ({} steps, {secs:.3} s), DOP853 T = {:.12e} ({} steps); rel {rel:.1e}",
                r.period, r.stats.accepted_steps, d.period, d.stats.accepted_steps
            );
            assert!(rel < 1e-7, "a = {a}: {rel:e}");
        } else {
            let rel = (r.period - guess).abs() / guess;
            println!("a = {a:e}: Radau T = {:.12e} ({} steps, {secs:.3} s); low-a formula {guess:.12e}, rel {rel:.1e}", r.period, r.stats.accepted_steps);
            assert!(rel < 1e-6, "the O(a) law at a = 10⁻⁹: {rel:e}");
        }
    }
    assert!(steps[2] < 3_000, "{steps:?}");
}

/// DOP853 at a = 10⁻⁹ is refused at once, with its estimated cost; the
/// simulation's own stepper there (Radau IIA) is within reach.
#[test]
fn out_of_reach_requests_are_refused_at_once() {
    use magswim::dynamics::{Form, QColumns};
    use magswim::sim::SimReal;
    let sw = Swimmer::paper_helix();
    let mut sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-12 }).unwrap();
    sim.limits = Limits { max_steps: 50_000_000, timeout_seconds: Some(60.0) };
    let model = sim.model(1e-9, 0.2).unwrap();
    let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params);
    let form = QColumns(model.clone());
    let y0 = form.state(&0.0, &Mat3::identity(53));
    let clock = std::time::Instant::now();
    let e = check_reach(|| f64::stepper(&form, 0.0, &y0, sim.acc), 3.0 * guess, &sim.limits, "use the stiff integrator").unwrap_err();
    let secs = clock.elapsed().as_secs_f64();
    println!("{e} (after {secs:.2} s)");
    assert!(matches!(e, IntegrationError::OutOfReach { estimated_steps, .. } if estimated_steps > 1e8));
    assert!(secs < 2.0, "{secs}");
    check_sim_reach(&sim, &model, &Mat3::identity(53), 3.0 * guess, "").unwrap();
    // a request within reach passes
    let model = sim.model(1e-2, 0.2).unwrap();
    let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params);
    check_sim_reach(&sim, &model, &Mat3::identity(53), 3.0 * guess, "").unwrap();
}

/// The transient of the drift-rate measurement (from the family frame, the
/// state nearly at rest at first) takes a few dozen macro steps at every a:
/// the first step is chosen from F and its variation, and a stage far off
/// SO(3) is rejected before it is integrated (a first step of the whole
/// span once made the micro-integrations of such stages run for minutes).
#[test]
fn drift_transient_takes_few_macro_steps() {
    let sw = Swimmer::paper_helix();
    for a in [160.0, 1e3, 1e4] {
        let model = Model::new(sw.d.p.clone(), Params::new(a, 0.5).unwrap());
        let q0 = q_on_family(&sw.d, &model.params);
        let t_tr = magswim::measure::transient::high_a(&sw.d, 0.5, &magswim::linalg::Vec3(q0.col(2).0));
        let r = magswim::multiscale::stroboscopic_state(&model, &q0, t_tr, magswim::tolerances::STROBOSCOPIC_START_TOL, &Limits::default()).unwrap();
        println!("a = {a}: t = {:.1}, {} macro steps (+{}), {} micro turns of {}, estimate {:.1e}", r.t, r.macro_steps, r.rejected, r.micro_periods, r.periods, r.error_estimate);
        // at a = 10⁴ the micro-integration error, amplified by ~0.3a in the
        // averaged field (3·10⁻¹¹), comes near the macro tolerance and the
        // step count rises (≈ 260 steps, 9·10³ of 6.6·10⁵ field turns)
        let bound = if a > 5e3 { 400 } else { 150 };
        assert!(r.macro_steps + r.rejected < bound, "a = {a}: {} + {}", r.macro_steps, r.rejected);
    }
}

/// Below `STIFF_A_MAX` the claims' f64 rungs run Radau IIA (`Sim::stepper`):
/// the period at a = 10⁻⁶ from `Sim::period` on the DOP853(10⁻¹²) rung
/// takes a few hundred steps (DOP853 itself would take 188 780), agrees
/// with `stiff_period` at the same tolerance, and the rung is labelled by
/// the method that ran. Above `STIFF_A_MAX` the rung is DOP853 again.
#[test]
fn f64_rungs_are_radau_in_the_stiff_regime() {
    let sw = Swimmer::paper_helix();
    let sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-12 }).unwrap();
    let psi = 0.2;
    let model = sim.model(1e-6, psi).unwrap();
    let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params);
    let tr = magswim::measure::transient::inner_layer(&sim.d, 53);
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: 4.0 * guess + 100.0 };
    let r = sim.period(&model, &Mat3::identity(53), &opts).unwrap();
    let s = stiff_period(&sim, &model, &Mat3::identity(53), &opts, 1e-12).unwrap();
    println!("a = 1e-6: Sim::period {:.12e} ({} steps), stiff_period {:.12e} ({} steps)", r.period, r.stats.accepted_steps, s.period, s.stats.accepted_steps);
    assert!(r.stats.accepted_steps < 2_000, "{} steps: not the stiff integrator", r.stats.accepted_steps);
    assert!((r.period - s.period).abs() < 1e-13 * s.period);
    assert_eq!(sim.method_label(1e-6), "radau5(1e-12)");
    assert_eq!(sim.method_label(1e-4), "dop853(1e-12)");
    let above = sim.model(1e-4, psi).unwrap();
    let guess = magswim::paper::low_a::period_formula(&sim.d, &above.params);
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: 4.0 * guess + 100.0 };
    let d = sim.period(&above, &Mat3::identity(53), &opts).unwrap();
    assert!(d.stats.accepted_steps > 1_000, "a = 10⁻⁴ runs DOP853: {} steps", d.stats.accepted_steps);
}

/// The small-ψ orbit at an MPFR precision starts by Newton's method on the
/// return map after an f64 transient (`small_psi_orbit::orbit`); the f64
/// orbit waits the transient out. On the triaxial ellipsoid at a = 100,
/// ε = 10⁻², the 128-bit orbit agrees with the directly integrated f64 one
/// to the f64 error (u⁽¹⁾ at every sample to 10⁻⁹) and with the 192-bit one
/// to 10⁻³⁰: the Newton start lands on the orbit the direct transient
/// approaches, at every precision.
#[test]
fn mpfr_small_psi_orbit_by_newton_agrees_with_direct_integration() {
    use magswim::measure::small_psi_orbit::orbit;
    use magswim::real::{Mpfr, Real};
    let sw = magswim::swimmer::file::shipped("triaxial-ellipsoid").unwrap();
    let (a, eps, n) = (100.0, 1e-2f64, 16);
    let psi = eps.asin();
    let s64 = Sim::<f64>::new(&sw, Accuracy::TaylorF64 { tol: 1e-15 }).unwrap();
    let o64 = orbit(&s64, a, psi, n).unwrap();
    let u_of = |bits: u32| {
        let s = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits }).unwrap();
        let o = orbit(&s, a, psi, n).unwrap();
        (0..n).map(|k| o.u(&s.d, k)).collect::<Vec<_>>()
    };
    let clock = std::time::Instant::now();
    let (u128, u192) = (u_of(128), u_of(192));
    println!("128- and 192-bit orbits in {:.2} s", clock.elapsed().as_secs_f64());
    let (mut d64, mut dmp) = (0f64, 0f64);
    for k in 0..n {
        let u = o64.u(&s64.d, k);
        for i in 0..2 {
            d64 = d64.max((u[i] - u128[k][i].to_f64()).abs());
            dmp = dmp.max((u128[k][i].clone() - &Mpfr(rug::Float::with_val(128, &u192[k][i].0))).abs().to_f64());
        }
    }
    println!("u⁽¹⁾: f64 direct vs 128-bit Newton {d64:.1e}; 128 vs 192 bits {dmp:.1e}");
    assert!(d64 < 1e-9, "{d64:e}");
    assert!(dmp < 1e-30, "{dmp:e}");
}

/// Within one point's accuracy ladder (`on_one_ladder`, what the claims
/// engine runs every point in) Newton's method at a rung starts from the
/// orbit found at the rung below, with its Jacobian. On the paper's helix
/// at a = 10³, ψ = 0.5, from the averaged start: cold, the 192-bit orbit
/// takes two or more steps; after the 128-bit orbit, at most three returns
/// to the section (the start's residual and two chord steps with the
/// 128-bit Jacobian; the orbit alone, without it, takes one Newton step,
/// four returns); the
/// two 192-bit orbits agree to 10⁻⁵⁰ (each converged to a residual of
/// ~10⁻⁵⁸). Outside a ladder, and in a new one, nothing carries over.
#[test]
fn newton_at_a_rung_starts_from_the_orbit_of_the_rung_below() {
    use magswim::measure::drift::orthonormalised;
    use magswim::measure::return_map::{on_one_ladder, orbit_point};
    use magswim::real::{Mpfr, Real};
    let sw = Swimmer::paper_helix();
    let (a, psi) = (1e3, 0.5);
    let m64 = Model::new(sw.d.p.clone(), Params::new(a, psi).unwrap());
    let q0 = q_on_family(&sw.d, &m64.params);
    let t_tr = magswim::measure::transient::high_a(&sw.d, psi, &magswim::linalg::Vec3(q0.col(2).0));
    let start = magswim::multiscale::stroboscopic_state(&m64, &q0, t_tr, magswim::tolerances::STROBOSCOPIC_START_TOL, &Limits::default()).unwrap().q;
    let at = |bits: u32| {
        let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits }).unwrap();
        let model = sim.model(a, psi).unwrap();
        let q_star = orthonormalised(&Mat3::from_f64(start.0, bits));
        move || orbit_point(&sim, &model, &q_star, "test").unwrap()
    };
    let cold = at(192)();
    let warm = on_one_ladder(|| {
        let low = at(128)();
        (low, at(192)())
    });
    let again = on_one_ladder(at(192));
    println!(
        "cold {} steps, {} returns (residual {:.1e}); after 128 bits ({} steps, {} returns) {} steps, {} returns (residual {:.1e}); new ladder {} steps",
        cold.iterations, cold.returns, cold.residual, warm.0.iterations, warm.0.returns, warm.1.iterations, warm.1.returns, warm.1.residual, again.iterations
    );
    assert!(cold.iterations >= 2, "{}", cold.iterations);
    assert!(warm.1.returns <= 3, "{} returns", warm.1.returns);
    assert_eq!(again.iterations, cold.iterations);
    let d = cold.q.sub(&warm.1.q).max_abs().to_f64();
    assert!(d < 1e-50, "{d:.1e}");
    // outside a ladder the 192-bit orbit starts from Q* again
    assert_eq!(at(192)().iterations, cold.iterations);
}

/// The averaging that starts Newton's method runs at
/// `STROBOSCOPIC_START_TOL` (10⁻⁸): what the claims read of the orbit does
/// not depend on where on it the start falls, so the start need only lie
/// inside Newton's basin. Either tolerance is kept above the error the
/// averaged field carries from the strobes (0.3 a · 10⁻¹⁵,
/// `multiscale::macro_tol`). At a = 10⁵ on the paper's helix, from the drift
/// rate's start, 10⁻⁸ takes fewer macro steps than 10⁻¹⁰ raised to
/// 9·10⁻¹⁰ by the floor, which takes fewer than 10⁻¹⁰ without the floor
/// (the step control then chases the strobes' rounding); Newton's method
/// from each start finds the same orbit: the 128-bit drift rates agree to
/// 10⁻²⁵ of themselves (measured ~10⁻²⁷, the size of the 128-bit rung's
/// integration error at this a; the printed rate's error is 10⁻⁸ there).
#[test]
fn the_averaged_start_need_only_lie_inside_newtons_basin() {
    use magswim::measure::drift::{orbit_drift, orthonormalised};
    use magswim::multiscale::macro_tol;
    use magswim::real::{Mpfr, Real};
    use magswim::tolerances::STROBOSCOPIC_START_TOL;
    assert_eq!(macro_tol(1.1e4, STROBOSCOPIC_MACRO_TOL).to_bits(), STROBOSCOPIC_MACRO_TOL.to_bits());
    assert!(macro_tol(1.2e4, STROBOSCOPIC_MACRO_TOL) > STROBOSCOPIC_MACRO_TOL);
    assert!((macro_tol(1e6, STROBOSCOPIC_MACRO_TOL) - 9e-9).abs() < 1e-20);
    assert_eq!(macro_tol(1e6, STROBOSCOPIC_START_TOL).to_bits(), STROBOSCOPIC_START_TOL.to_bits());
    let sw = Swimmer::paper_helix();
    let (a, psi) = (1e5, 0.5);
    let m64 = Model::new(sw.d.p.clone(), Params::new(a, psi).unwrap());
    let q0 = q_on_family(&sw.d, &m64.params);
    let t_tr = magswim::measure::transient::high_a(&sw.d, psi, &magswim::linalg::Vec3(q0.col(2).0));
    let n = (t_tr / (std::f64::consts::TAU / a)).ceil() as u64;
    let micro = Accuracy::TaylorF64 { tol: STROBOSCOPIC_MICRO_TOL };
    let run = |tol: f64| advance(&m64, &q0, n, &StroboscopicOptions::new(micro, tol), &Limits::default()).unwrap();
    let start = run(macro_tol(a, STROBOSCOPIC_START_TOL));
    let floored = run(macro_tol(a, STROBOSCOPIC_MACRO_TOL));
    let fine = run(STROBOSCOPIC_MACRO_TOL);
    for (what, r) in [("1e-8", &start), ("1e-10 floored", &floored), ("1e-10", &fine)] {
        println!("a = 1e5, {what}: {} macro steps, error ≤ {:.1e}", r.macro_steps, r.error_estimate);
    }
    assert!(start.macro_steps < floored.macro_steps && floored.macro_steps < fine.macro_steps);
    let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 128 }).unwrap();
    let model = sim.model(a, psi).unwrap();
    let rate = |q: &Mat3<f64>| orbit_drift(&sim, &model, &orthonormalised(&Mat3::from_f64(q.0, 128)), 4).unwrap().slope;
    let y = rate(&fine.q);
    for q in [&start.q, &floored.q] {
        let x = rate(q);
        let rel = ((x.clone() - &y) / &y).abs().to_f64();
        println!("rates {} and {}: relative difference {rel:.1e}", x.to_decimal(30), y.to_decimal(30));
        assert!(rel < 1e-25, "{rel:.1e}");
    }
}

/// The small-ψ orbits are shared by the claims through a cache; an orbit a
/// ladder takes from it still starts the next rung's Newton method
/// (`record_found`), and the parallel blocks of one measurement share their
/// point's ladder (`in_ladder`). On the triaxial ellipsoid at a = 100,
/// ε = 10⁻²: the 192-bit orbit computed after the 128-bit one was taken
/// from the cache equals, to the last bit, the one computed right after
/// the 128-bit one itself, on another thread too; the orbit computed cold
/// differs from both (by ~10⁻⁵⁵, below the 192-bit rung's integration error).
#[test]
fn a_cached_small_psi_orbit_still_starts_the_next_rung() {
    use magswim::measure::return_map::{current_ladder, in_ladder, on_one_ladder};
    use magswim::measure::small_psi_orbit::{cached_orbit, orbit};
    use magswim::real::{Mpfr, Real};
    let sw = magswim::swimmer::file::shipped("triaxial-ellipsoid").unwrap();
    let (a, psi, n) = (100.0, 1e-2f64.asin(), 8);
    let s128 = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 128 }).unwrap();
    let s192 = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 192 }).unwrap();
    // computed: the 128-bit orbit, then the 192-bit one, in one ladder
    let fresh = on_one_ladder(|| {
        cached_orbit(&s128, a, psi, n).unwrap();
        orbit(&s192, a, psi, n).unwrap()
    });
    // the 128-bit orbit from the cache, the 192-bit one on another thread
    let cached = on_one_ladder(|| {
        cached_orbit(&s128, a, psi, n).unwrap();
        let ladder = current_ladder();
        std::thread::scope(|s| s.spawn(|| in_ladder(ladder, || orbit(&s192, a, psi, n).unwrap())).join().unwrap())
    });
    let cold = orbit(&s192, a, psi, n).unwrap();
    let diff = |x: &magswim::measure::small_psi_orbit::Orbit<Mpfr>, y: &magswim::measure::small_psi_orbit::Orbit<Mpfr>| {
        x.q.iter().zip(&y.q).map(|(p, q)| p.sub(q).max_abs().to_f64()).fold(0.0, f64::max)
    };
    println!("cached vs fresh {:.1e}, cold vs fresh {:.1e}", diff(&cached, &fresh), diff(&cold, &fresh));
    assert_eq!(diff(&cached, &fresh).to_bits(), 0f64.to_bits());
    let d = diff(&cold, &fresh);
    assert!(d > 0.0 && d < 1e-45, "{d:.1e}");
}

/// Within a ladder `orbit_point_from_afar`'s first MPFR rung starts from
/// the orbit found in f64 and takes chord steps with its Jacobian. On the
/// paper's helix at a = 10³, ψ = π − 0.5, from the alignment's averaged
/// start (Q(0) = I, `StartAveraging::ALIGNMENT`): the point is that of
/// Newton's method at 128 bits from the same start (outside a ladder,
/// without the f64 start) to 10⁻³⁵, in fewer returns, and the residual is
/// under 64 ε, not just under the tolerance (1024 ε); measured: 13 returns
/// against 5, the points 5·10⁻³⁷ apart. The f64 orbit itself, read as the
/// point, is ~10⁻¹⁰ off (at large a the return map contracts weakly, and
/// an f64 residual of 10⁻¹⁵ leaves the point that far) and fails.
#[test]
fn the_f64_start_leads_to_newtons_orbit_in_fewer_returns() {
    use magswim::measure::drift::orthonormalised;
    use magswim::measure::return_map::{on_one_ladder, orbit_point, orbit_point_from_afar};
    use magswim::multiscale::{StartAveraging, stroboscopic_state_with};
    use magswim::real::{Mpfr, Real};
    let sw = Swimmer::paper_helix();
    let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 128 }).unwrap();
    let (a, psi) = (1e3, std::f64::consts::PI - 0.5);
    let model = sim.model(a, psi).unwrap();
    let m64 = Model::new(sw.d.p.clone(), Params::new(a, psi).unwrap());
    let t_tr = magswim::measure::transient::high_a(&sw.d, psi, &magswim::linalg::Vec3([0.0, 0.0, 1.0]));
    let sam = stroboscopic_state_with(&m64, &Mat3::identity(53), t_tr, StartAveraging::ALIGNMENT, &Limits::default()).unwrap();
    let q_star = orthonormalised(&Mat3::from_f64(sam.q.0, 128));
    let newton = orbit_point(&sim, &model, &q_star, "test").unwrap();
    let chord = on_one_ladder(|| orbit_point_from_afar(&sim, &model, &q_star, "test")).unwrap();
    let gap = |x: &Mat3<Mpfr>| x.sub(&newton.q).max_abs().to_f64();
    // the same method in f64 (Taylor at 10⁻¹⁵, outside a ladder)
    let sim64 = Sim::<f64>::new(&sw, Accuracy::TaylorF64 { tol: 1e-15 }).unwrap();
    let in_f64 = orbit_point(&sim64, &m64, &orthonormalised(&sam.q), "test").unwrap();
    let eps = Mpfr::epsilon(128).to_f64();
    println!(
        "Newton: {} returns, residual {:.1e}; from the f64 start: {} returns, residual {:.1e}, {:.1e} from Newton's point; the f64 orbit {:.1e} off",
        newton.returns,
        newton.residual,
        chord.returns,
        chord.residual,
        gap(&chord.q),
        gap(&Mat3::from_f64(in_f64.q.0, 128))
    );
    assert!(gap(&chord.q) < 1e-35, "{:.1e}", gap(&chord.q));
    assert!(chord.returns < newton.returns, "{} / {} returns", chord.returns, newton.returns);
    assert!(chord.residual <= 64.0 * eps, "{:.1e}", chord.residual);
    assert!(gap(&Mat3::from_f64(in_f64.q.0, 128)) > 1e-35);
}
