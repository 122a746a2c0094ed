//! The high-precision path: results at 128, 192 and 256 bits agree
//! to the digits each claims; the invariants hold to the working precision
//! after long runs; the confirmed-digits rule is honest.

use magswim::integrate::Limits;
use magswim::linalg::Mat3;
use magswim::period::PeriodOptions;
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;

/// The period at 128, 192 and 256 bits with the digits each claims by the
/// rule of [`magswim::sim::correct_digits`] (recomputation at 64 more bits):
/// each agrees with the 320-bit value to those digits. The swimmer is a
/// random one with fast relaxation (rate ≈ 0.5), so that the transient that
/// reaches 10⁻⁹⁰ is short.
#[test]
fn periods_at_three_precisions_agree_to_their_digits() {
    let spec = magswim::swimmer::random::RandomSpec { frame: [0.4, -0.3, 0.9], alpha2: 0.5, ratio: 0.6, theta: 0.7, v: [0.1, -0.05], delta: 0.5 };
    let sw = spec.build().unwrap();
    let tr = magswim::measure::transient::inner_layer(&sw.d, 320);
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: 1e4 };
    let lim = Limits::default();
    let runs: Vec<(Mpfr, f64)> = [128u32, 192, 256, 320]
        .iter()
        .map(|&b| {
            let (v, e, _) = magswim::sim::period_mpfr(&sw, "0.1", "0.3", b, &opts, &lim).unwrap();
            (Mpfr(rug::Float::with_val(320, &v.0)), e)
        })
        .collect();
    let best = runs[3].0.clone();
    let mut last_digits = 0;
    for k in 0..3 {
        let (v, e) = &runs[k];
        let err = (v.clone() - &runs[k + 1].0).abs().to_f64() + e.max(runs[k + 1].1);
        let bits = [128, 192, 256][k];
        let digits = magswim::sim::correct_digits(err / v.to_f64().abs(), bits);
        let rel = ((v.clone() - &best) / &best).abs().to_f64();
        assert!(digits >= 30, "only {digits} digits at {bits} bits");
        assert!(rel <= 10f64.powi(-(digits as i32)), "{bits} bits: {digits} digits claimed, relative difference {rel:e}");
        assert!(digits > last_digits);
        last_digits = digits;
    }
}

/// QᵀQ = I to the working precision after a long run (a few thousand
/// Taylor steps at 192 bits).
#[test]
fn orthogonality_is_kept_to_working_precision() {
    let sw = Swimmer::paper_helix();
    let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 192 }).unwrap();
    let m = sim.model(0.01, 0.3).unwrap();
    let q = sim.run(&m, &Mat3::identity(192), &sim.num(0.0), &sim.num(3000.0), |_, _| {}).unwrap();
    let defect = q.orthogonality_defect().to_f64();
    assert!(defect < 1e-50, "‖QᵀQ − I‖ = {defect:e}");
    // and in f64 with DOP853 over the same span: to its tolerance
    let s64 = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-12 }).unwrap();
    let q64 = s64.run(&s64.model(0.01, 0.3).unwrap(), &Mat3::identity(53), &0.0, &3000.0, |_, _| {}).unwrap();
    assert!(q64.orthogonality_defect() < 1e-9);
    assert!(q64.sub(&Mat3(q.to_f64())).max_abs() < 1e-8);
}
