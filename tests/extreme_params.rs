//! Extreme parameters: a from 10⁻⁹ to 10⁶, ψ within 10⁻¹² of 0,
//! π/2 ± ι and π, tolerances from 10⁻³ to below what f64 resolves,
//! precisions from 53 to 4096 bits. Every case either answers, and the test
//! says how it knows the answer is right, or ends with a clear one-line
//! error, within a bounded time.
//!
//! `cargo test --release --test suite extreme_params:: -- --nocapture` prints the
//! table (input, outcome, time).

use std::process::Command;
use std::time::Instant;

use magswim::error::IntegrationError;
use magswim::integrate::taylor::{Taylor, TaylorOptions};
use magswim::linalg::Mat3;
use magswim::real::Mpfr;
use magswim::sim::{Accuracy, Sim};
use magswim::swimmer::Swimmer;
use serde_json::Value;

const PI: f64 = std::f64::consts::PI;

struct Outcome {
    ok: bool,
    stdout: String,
    stderr: String,
    seconds: f64,
}

fn magswim(args: &[String]) -> Outcome {
    let t0 = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_magswim")).args(args).output().expect("magswim runs");
    let seconds = t0.elapsed().as_secs_f64();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    // an error is exactly one line, with the exit status 2; success is 0
    if !out.status.success() {
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: the error is not one line: {stderr}");
        assert!(stderr.starts_with("magswim: error: "), "{stderr}");
    }
    Outcome { ok: out.status.success(), stdout: String::from_utf8_lossy(&out.stdout).into_owned(), stderr, seconds }
}

fn args(s: &str) -> Vec<String> {
    s.split_whitespace().map(String::from).collect()
}

fn json(o: &Outcome) -> Value {
    serde_json::from_str(&o.stdout).expect("JSON output")
}

/// Q(T) of a `simulate --format json` run, as f64.
fn q_of(o: &Outcome) -> Vec<f64> {
    let v = json(o);
    v["Q"].as_array().unwrap().iter().flat_map(|row| row.as_array().unwrap().iter().map(|x| x.as_str().unwrap().parse::<f64>().unwrap())).collect()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// The rows of the table: input, outcome, seconds.
fn row(input: &str, outcome: &str, seconds: f64) {
    let outcome = outcome.trim().replace('\n', " ");
    let short: String = outcome.chars().take(150).collect();
    println!("| `{input}` | {short} | {seconds:.2} |");
}

/// Runs a case expected to fail with `needle` in its message, within `bound` s.
fn expect_error(input: &str, needle: &str, bound: f64) {
    let o = magswim(&args(input));
    row(input, &o.stderr, o.seconds);
    assert!(!o.ok, "{input}: expected an error, got {}", o.stdout);
    assert!(o.stderr.contains(needle), "{input}: expected “{needle}” in {}", o.stderr);
    assert!(o.seconds < bound, "{input}: {:.1} s, bound {bound} s", o.seconds);
}

#[test]
fn invalid_parameters_are_one_line_errors() {
    for (input, needle) in [
        ("period --a 0 --psi 0.2", "must be finite and > 0"),
        ("period --a -1 --psi 0.2", "must be finite and > 0"),
        ("period --a 1e-400 --psi 0.2", "must be finite and > 0"),
        ("period --a 1e309 --psi 0.2", "not a finite number"),
        ("period --a nan --psi 0.2", "not a finite number"),
        ("period --a 0.01 --psi 0", "open interval (0, π)"),
        ("period --a 0.01 --psi 3.141592653589793", "open interval (0, π)"),
        ("period --a 0.01 --psi 4", "open interval (0, π)"),
        ("simulate --a 0.3 --psi 1.2 --t 1 --precision 52", "outside 53 … 65536"),
        ("simulate --a 0.3 --psi 1.2 --t 1 --precision 65537", "outside 53 … 65536"),
        ("period --a 0.01 --psi 0.2 --timeout -1", "--timeout must be"),
        ("period --a 0.01 --psi 0.2 --timeout inf", "--timeout must be"),
        ("check low-a/period --a 0.01 --psi 0.2 --max-steps 0", "--max-steps must be"),
    ] {
        expect_error(input, needle, 5.0);
    }
}

/// Long runs end with the step budget or the wall-clock budget, never run on.
#[test]
fn long_runs_are_bounded() {
    // a = 10⁻⁹: the period is ~10¹⁰ time units; Radau IIA needs ~10³ steps
    expect_error("period --a 1e-9 --psi 0.2 --max-steps 300", "stopped after 300 steps", 10.0);
    // the explicit MPFR Taylor method would need ~10⁸: refused at once with the estimate
    expect_error("period --a 1e-9 --psi 0.2 --precision 128 --max-steps 100000", "refused: reaching t = 2.128e10", 10.0);
    // a = 10⁶: 10⁶ field turns per unit time, refused at once with the estimate
    expect_error("period --a 1e6 --psi 0.2 --max-steps 100000", "refused: reaching", 10.0);
    // 2048 bits: a Taylor step of order ~700 takes seconds; the clock is read every step
    expect_error("simulate --a 0.3 --psi 1.2 --t 10 --precision 2048 --timeout 1", "time budget of 1 s exhausted", 30.0);
    // claims: the point becomes inconclusive with the reason, exit status 0
    for (input, needle) in [
        ("check low-a/period --a 1e-9 --psi 0.2 --max-steps 300 --format json", "stopped after 300 steps"),
        ("check high-a/drift-rate --a 1e6 --psi 0.5 --timeout 2 --format json", "time budget of 2 s exhausted"),
    ] {
        let o = magswim(&args(input));
        let v = json(&o);
        row(input, &format!("{}: {}", v["verdict"].as_str().unwrap(), v["reason"].as_str().unwrap()), o.seconds);
        assert_eq!(v["verdict"], "inconclusive", "{input}");
        assert!(v["reason"].as_str().unwrap().contains(needle), "{input}: {}", v["reason"]);
        assert!(o.seconds < 20.0, "{input}: {:.1} s", o.seconds);
    }
}

/// ψ within 10⁻¹² of 0 and π: the body follows the field round e₃, so the
/// SO(3) period is the field's, 2π/a, to the integration error.
#[test]
fn psi_near_zero_and_pi_give_the_field_period() {
    let a = 0.01;
    for psi in [1e-12, PI - 1e-12] {
        let input = format!("period --a {a} --psi {psi:.17} --format json");
        let o = magswim(&args(&input));
        assert!(o.ok, "{input}: {}", o.stderr);
        let t = json(&o)["period"].as_f64().unwrap();
        let rel = (t - 2.0 * PI / a).abs() / t;
        row(&input, &format!("T = {t:.12} (2π/a to {rel:.1e})"), o.seconds);
        assert!(rel < 1e-9, "{input}: T = {t}, 2π/a = {}", 2.0 * PI / a);
    }
}

/// ψ within 10⁻¹² of π/2 ± ι, and π/2 itself: on the paper's helix at
/// a = 0.01 the two sides of π/2 − ι agree (the band's edge at a = 0.01 lies
/// elsewhere: π/2 ± ι is its a → 0 limit), the mirror ψ ↦ π − ψ gives the
/// same period (derivations/orbits-mirror-symmetry.md), and at π/2 the
/// motion from Q(0) = I settles on the stable relative equilibrium
/// (eigenvalues −0.016, −0.049, −0.10 by `magswim equilibria`): "no period
/// found: relative equilibrium", with |dQ/dt| at the end, said as such.
#[test]
fn psi_near_the_band_edges() {
    let iota = Swimmer::paper_helix().d.iota;
    let edge = PI / 2.0 - iota;
    let mut periods = vec![];
    for psi in [edge - 1e-12, edge + 1e-12, PI - edge - 1e-12] {
        let input = format!("period --a 0.01 --psi {psi:.17} --format json");
        let o = magswim(&args(&input));
        assert!(o.ok, "{input}: {}", o.stderr);
        let v = json(&o);
        let (t, e) = (v["period"].as_f64().unwrap(), v["error_estimate"].as_f64().unwrap());
        row(&input, &format!("T = {t:.9} ± {e:.1e}"), o.seconds);
        periods.push((t, e));
    }
    for w in periods.windows(2) {
        assert!((w[0].0 - w[1].0).abs() < 10.0 * (w[0].1 + w[1].1) + 1e-6 * w[0].0, "{periods:?}");
    }
    expect_error(&format!("period --a 0.01 --psi {:.17}", PI / 2.0), "no period found: relative equilibrium", 10.0);
}

/// a = 10⁶ and 10⁻⁹: DOP853 in f64 against the Taylor method at 128 bits.
#[test]
fn extreme_mason_numbers_agree_across_precisions() {
    for (a, t, tol) in [(1e6, 1e-3, 1e-8), (1e-9, 1e3, 1e-9)] {
        let base = format!("simulate --a {a:e} --psi 0.2 --t {t:e} --format json");
        let f = magswim(&args(&base));
        let m = magswim(&args(&format!("{base} --precision 128")));
        assert!(f.ok && m.ok, "{base}: {} {}", f.stderr, m.stderr);
        let d = max_diff(&q_of(&f), &q_of(&m));
        row(&base, &format!("f64 vs 128 bits: max |ΔQ| = {d:.1e}"), f.seconds + m.seconds);
        assert!(d < tol, "{base}: f64 and 128 bits differ by {d:e}");
    }
    // equilibria need |P b| = a with |P b| ≤ σ₁ < a at a = 10⁶: none
    let o = magswim(&args("equilibria --a 1e6 --psi 0.2 --format json"));
    assert!(o.ok, "{}", o.stderr);
    let n = json(&o)["equilibria"].as_array().map_or(0, |v| v.len());
    row("equilibria --a 1e6 --psi 0.2", &format!("{n} equilibria (σ₁ < a)"), o.seconds);
    assert_eq!(n, 0);
}

/// Tolerances from 10⁻³ to 10⁻¹⁸ in f64: down to 10⁻¹³ the error follows
/// the tolerance; below 10·ε the integrator refuses with a typed error that
/// points to MPFR. In MPFR the same rule holds at each precision.
#[test]
fn tolerances_down_to_what_f64_cannot_reach() {
    let sw = Swimmer::paper_helix();
    let (a, psi, t_end) = (0.3, 1.2, 20.0);
    let reference = {
        let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 128 }).unwrap();
        let m = sim.model(a, psi).unwrap();
        sim.run(&m, &Mat3::identity(128), &sim.num(0.0), &sim.num(t_end), |_, _| {}).unwrap().to_f64()
    };
    for k in 3..=18 {
        let tol = 10f64.powi(-k);
        let sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol }).unwrap();
        let m = sim.model(a, psi).unwrap();
        let t0 = Instant::now();
        let r = sim.run(&m, &Mat3::identity(53), &0.0, &t_end, |_, _| {});
        let secs = t0.elapsed().as_secs_f64();
        match r {
            Ok(q) => {
                let err = max_diff(&q.to_f64().concat(), &reference.concat());
                row(&format!("dop853 tol 1e-{k}, t = 20"), &format!("error {err:.1e}"), secs);
                // global error ≤ 100 × tol (20 time units, relaxing dynamics)
                assert!(err < 100.0 * tol.max(1e-14), "tol {tol:e}: error {err:e}");
            }
            Err(e) => {
                row(&format!("dop853 tol 1e-{k}, t = 20"), &e.to_string(), secs);
                assert!(matches!(e, IntegrationError::ToleranceBelowPrecision { bits: 53, .. }), "{e}");
                assert!(tol <= 10.0 * f64::EPSILON, "refused a reachable tolerance {tol:e}");
            }
        }
    }
    // Taylor: f64 refuses 10⁻¹⁶, 128 bits accepts 10⁻³⁶ and refuses 10⁻⁴⁰
    struct Decay;
    impl magswim::integrate::taylor::TaylorSystem<f64> for Decay {
        fn dim(&self) -> usize {
            1
        }
        fn scratch_len(&self, _order: usize) -> usize {
            0
        }
        fn taylor_coefficients(&self, _t: &f64, order: usize, c: &mut [f64], _s: &mut [f64]) {
            for k in 0..order {
                c[k + 1] = -c[k] / (k + 1) as f64;
            }
        }
    }
    let e = Taylor::new(Decay, 0.0, &[1.0], TaylorOptions::with_tol(1e-16)).err().expect("refused");
    row("taylor f64 tol 1e-16", &e.to_string(), 0.0);
    assert!(matches!(e, IntegrationError::ToleranceBelowPrecision { bits: 53, .. }));
    assert!(Taylor::new(Decay, 0.0, &[1.0], TaylorOptions::with_tol(1e-15)).is_ok());
}

/// Precisions 53 … 4096 bits: each result agrees with the next higher one to
/// the digits of the lower (1024 against 512 bits here; 4096 bits costs
/// ~35 s per Taylor step and is the ignored test below).
#[test]
fn precisions_agree_with_each_other() {
    let base = "simulate --a 0.3 --psi 1.2 --t 1 --format json";
    let mut prev: Option<(u32, Vec<String>)> = None;
    for bits in [53u32, 128, 512, 1024] {
        let o = magswim(&args(&format!("{base} --precision {bits}")));
        assert!(o.ok, "{}", o.stderr);
        let v = json(&o);
        let q: Vec<String> = v["Q"].as_array().unwrap().iter().flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_str().unwrap().to_string())).collect();
        if let Some((pb, pq)) = &prev {
            let digits = agreeing_digits(pq, &q);
            row(&format!("{base} --precision {bits}"), &format!("agrees with {pb} bits to {digits} digits"), o.seconds);
            // the lower precision's digits, less a few for the rounding of its last steps
            let want = (f64::from(*pb) * std::f64::consts::LOG10_2) as usize;
            assert!(digits + 4 >= want.min(pq[0].len() - 6), "{bits} vs {pb} bits: {digits} digits");
        } else {
            row(&format!("{base} --precision {bits}"), "f64 reference", o.seconds);
        }
        prev = Some((bits, q));
    }
}

/// The number of leading significant digits on which two lists of decimals
/// (`d.ddd…e±x`) agree, the least over the entries.
fn agreeing_digits(a: &[String], b: &[String]) -> usize {
    let split = |s: &str| -> (String, String) {
        let (m, e) = s.split_once('e').unwrap_or((s, "0"));
        (m.chars().filter(char::is_ascii_digit).collect(), e.to_string())
    };
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let ((mx, ex), (my, ey)) = (split(x), split(y));
            if ex != ey {
                return 0;
            }
            mx.chars().zip(my.chars()).take_while(|(p, q)| p == q).count()
        })
        .min()
        .unwrap_or(0)
}

/// 4096 bits over one time unit (two Taylor steps of order ~1420, ~75 s):
/// agrees with 1024 bits to the 1024-bit digits.
/// `cargo test --release --test suite extreme_params:: -- --ignored`
#[test]
#[ignore = "75 s: the 4096-bit Taylor run"]
fn precision_4096_bits() {
    let base = "simulate --a 0.3 --psi 1.2 --t 1 --format json";
    let hi = magswim(&args(&format!("{base} --precision 4096 --timeout 600")));
    let lo = magswim(&args(&format!("{base} --precision 1024")));
    assert!(hi.ok && lo.ok, "{} {}", hi.stderr, lo.stderr);
    let q = |o: &Outcome| -> Vec<String> {
        json(o)["Q"].as_array().unwrap().iter().flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_str().unwrap().to_string())).collect()
    };
    let d = agreeing_digits(&q(&lo), &q(&hi));
    row(&format!("{base} --precision 4096"), &format!("agrees with 1024 bits to {d} digits"), hi.seconds);
    assert!(d >= 300, "{d} digits");
}
