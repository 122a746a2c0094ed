//! The commands.

use anyhow::{Context, bail};
use serde_json::json;

use magswim::claims::engine::{Verdict, check, check_from};
use magswim::sim::Rung;
use magswim::claims::{Point, registry};
use magswim::dynamics::{Model, Params, rotation_to_quat};
use magswim::integrate::Limits;
use magswim::linalg::Mat3;
use magswim::period::PeriodOptions;
use magswim::real::{Mpfr, Real};
use magswim::report;
use magswim::sim::{Accuracy, Sim, SimReal};
use magswim::swimmer::{Swimmer, file};

use super::{Command, FigureFormat, Format, SwimmerCmd};

pub fn dispatch(cmd: Command) -> anyhow::Result<i32> {
    match cmd {
        Command::Swimmer { action } => swimmer(action),
        Command::Period { a, psi, swimmer, precision, transient, max_time, max_steps, timeout, format } => {
            let lim = global_budget(timeout, max_steps)?;
            period(&a, &psi, &swimmer, precision, transient, max_time, lim, format)
        }
        Command::Simulate { a, psi, t, q0, precision, swimmer, max_steps, timeout, format } => {
            let lim = global_budget(timeout, max_steps)?;
            simulate(&a, &psi, &t, q0.as_deref(), precision, &swimmer, lim, format)
        }
        Command::Verify { swimmer, format, quick, strict, only, power, certify, timeout, max_steps } => {
            global_budget(timeout, max_steps)?;
            verify(&swimmer, format, quick, strict, only, power, certify)
        }
        Command::Check { claim, a, psi, eps, swimmer, precision, timeout, max_steps, format } => {
            global_budget(timeout, max_steps)?;
            check_cmd(&claim, a, psi, eps, &swimmer, precision, format)
        }
        Command::Claims { format } => claims(format),
        Command::Speed(args) => super::geometry::speed(args),
        Command::Continue(args) => super::orbits::run(args),
        Command::Figures { out, swimmer, format, quick, only, timeout, max_steps } => {
            global_budget(timeout, max_steps)?;
            figures(&out, &swimmer, format, quick, only.as_deref())
        }
        Command::Equilibria { a, psi, swimmer, format } => equilibria(a, psi, &swimmer, format),
        Command::Campaign(args) => super::campaign_cmd::run(args),
        Command::ProveOrbit(args) => super::prove_orbit_cmd::run(args),
        Command::Survey(args) => super::survey_cmd::run(args),
        Command::Prove { claim, format } => super::proofs_cmd::prove(claim.as_deref().unwrap_or(""), format),
        Command::Errata { format, swimmer, quick, out } => super::proofs_cmd::errata(format, &swimmer, quick, out.as_deref()),
    }
}

/// Validates `--timeout` / `--max-steps`, sets the process-wide integration
/// budget (which every integration loop of the command obeys) and returns
/// the per-loop limits that go with it.
pub(super) fn global_budget(timeout: f64, max_steps: Option<usize>) -> anyhow::Result<Limits> {
    if !(timeout > 0.0 && timeout.is_finite()) {
        bail!("--timeout must be a finite number of seconds > 0, got {timeout}");
    }
    let mut l = Limits::default();
    if let Some(m) = max_steps {
        if m == 0 {
            bail!("--max-steps must be at least 1");
        }
        l.max_steps = m;
    }
    magswim::integrate::set_global_budget(Some(timeout), max_steps);
    Ok(l)
}

fn load(name: &str) -> anyhow::Result<Swimmer> {
    Ok(file::resolve(name)?)
}

fn check_precision(p: Option<u32>) -> anyhow::Result<Option<u32>> {
    match p {
        Some(b) if !(53..=65536).contains(&b) => Err(magswim::error::ParamError::Precision(b).into()),
        Some(53) => Ok(None),
        other => Ok(other),
    }
}

fn parse_params<R: Real>(a: &str, psi: &str, bits: u32) -> anyhow::Result<Params<R>> {
    Ok(magswim::parse::params::<R>(a, psi, bits)?)
}

fn vec3_json(v: &magswim::linalg::Vec3<f64>) -> serde_json::Value {
    json!(v.0)
}

fn swimmer(action: SwimmerCmd) -> anyhow::Result<i32> {
    match action {
        SwimmerCmd::New(args) => super::swimmers_new::run(args),
        SwimmerCmd::Compare(args) => super::geometry::compare(args),
        SwimmerCmd::List => {
            for n in file::shipped_names() {
                let s = file::shipped(n)?;
                println!("{n:<24} {}", s.description.chars().take(90).collect::<String>());
            }
            Ok(0)
        }
        SwimmerCmd::Show { swimmer, format } => {
            let s = load(&swimmer)?;
            let d = &s.d;
            let a = d.a_matrix.to_f64();
            let det_a = d.a_matrix.det();
            match format {
                Format::Json => {
                    let v = json!({
                        "name": s.name,
                        "sigma1": d.sigma1,
                        "sigma2": d.sigma2,
                        "iota": d.iota,
                        "zeta": d.zeta,
                        "beta": [vec3_json(&d.beta[0]), vec3_json(&d.beta[1]), vec3_json(&d.beta[2])],
                        "eta": [vec3_json(&d.eta[0]), vec3_json(&d.eta[1]), vec3_json(&d.eta[2])],
                        "A": a,
                        "det_A": det_a,
                        "M22": d.m22.to_f64(),
                        "P": d.p.to_f64(),
                        "moment": d.moment.0,
                        "moment_norm_as_given": s.moment_norm,
                        "asymmetry_of_given_matrix": s.asymmetry,
                    });
                    println!("{}", serde_json::to_string_pretty(&v)?);
                }
                _ => {
                    println!("swimmer {}", s.name);
                    if !s.description.is_empty() {
                        println!("  {}", s.description);
                    }
                    // ten decimals, or ten significant digits for numbers below 10⁻³
                    let g = |x: f64| if x != 0.0 && x.abs() < 1e-3 { format!("{x:.9e}") } else { format!("{x:.10}") };
                    println!("  σ₁ = {}   σ₂ = {}", g(d.sigma1), g(d.sigma2));
                    println!("  ι  = {:.10}   ζ  = {:.10}   (π/2 − ι = {:.6}, π/2 + ι = {:.6})", d.iota, d.zeta, std::f64::consts::FRAC_PI_2 - d.iota, std::f64::consts::FRAC_PI_2 + d.iota);
                    for (n, v) in [("β₀", &d.beta[0]), ("β₁", &d.beta[1]), ("β₂", &d.beta[2]), ("η₀", &d.eta[0]), ("η₁", &d.eta[1]), ("η₂", &d.eta[2])] {
                        println!("  {n} = [{:+.10}, {:+.10}, {:+.10}]", v.0[0], v.0[1], v.0[2]);
                    }
                    println!("  A  = [[{}, {}], [{}, {}]]   det A = {}", g(a[0][0]), g(a[0][1]), g(a[1][0]), g(a[1][1]), g(det_a));
                    println!("  ‖m‖ as given = {}, asymmetry of the given matrix = {:.2e}", g(s.moment_norm), s.asymmetry);
                }
            }
            Ok(0)
        }
    }
}

struct PeriodOut {
    period: f64,
    decimal: String,
    error: f64,
    digits: Option<usize>,
    stats: magswim::integrate::Stats,
    method: String,
}

fn period_at<R: SimReal>(
    sw: &Swimmer,
    a: &str,
    psi: &str,
    acc: Accuracy,
    transient: Option<f64>,
    max_time: Option<f64>,
    lim: &Limits,
) -> anyhow::Result<(R, R, magswim::integrate::Stats)> {
    let mut sim = Sim::<R>::new(sw, acc)?;
    sim.limits = lim.clone();
    let params = parse_params::<R>(a, psi, acc.bits())?;
    let af = params.a.to_f64();
    let model = Model::new(sim.d.p.clone(), params);
    let tr = transient.unwrap_or_else(|| magswim::measure::transient::inner_layer(&sim.d, acc.bits()));
    let mt = max_time.unwrap_or(200.0 * std::f64::consts::PI / af.min(1.0) + 1e4);
    if af >= magswim::tolerances::STIFF_A_MAX || acc.bits() > 53 {
        // refuse at once what the budget cannot reach: the transient and three periods
        let guess = magswim::paper::low_a::period_formula(&sim.d, &model.params).to_f64();
        let need = tr + 3.0 * if guess.is_finite() { guess } else { std::f64::consts::TAU / af };
        magswim::multiscale::check_sim_reach(&sim, &model, &Mat3::identity(acc.bits()), need.min(tr + mt), if af >= 1.0 {
            "raise --max-steps / --timeout: at large a every field turn 2π/a is resolved, so the steps grow like a"
        } else {
            "raise --max-steps / --timeout, or use f64 (no --precision), which is stiff-aware below a = 2e-5"
        })?;
    }
    let r = sim.period(&model, &Mat3::identity(acc.bits()), &PeriodOptions { transient: tr, periods: 2, max_time: mt })?;
    Ok((r.period, r.error_estimate, r.stats))
}

/// The period in f64 by Radau IIA (the stiff regime, below
/// [`magswim::tolerances::STIFF_A_MAX`]).
fn period_stiff(
    sw: &Swimmer,
    a: &str,
    psi: &str,
    transient: Option<f64>,
    max_time: Option<f64>,
    lim: &Limits,
) -> anyhow::Result<(f64, f64, magswim::integrate::Stats)> {
    let acc = Accuracy::Dop853 { tol: 1e-12 };
    let mut sim = Sim::<f64>::new(sw, acc)?;
    sim.limits = lim.clone();
    let params = parse_params::<f64>(a, psi, 53)?;
    let af = params.a;
    let model = Model::new(sim.d.p.clone(), params);
    let tr = transient.unwrap_or_else(|| magswim::measure::transient::inner_layer(&sim.d, 53));
    let mt = max_time.unwrap_or(200.0 * std::f64::consts::PI / af.min(1.0) + 1e4);
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
    let r = magswim::multiscale::stiff_period(&sim, &model, &Mat3::identity(53), &opts, 1e-12)?;
    Ok((r.period, r.error_estimate, r.stats))
}

#[allow(clippy::too_many_arguments)]
fn period(
    a: &str,
    psi: &str,
    sw: &str,
    precision: Option<u32>,
    transient: Option<f64>,
    max_time: Option<f64>,
    lim: Limits,
    format: Format,
) -> anyhow::Result<i32> {
    let sw = load(sw)?;
    let pb = super::progress::spinner(format!(
        "period at a = {a}, ψ = {psi}{}",
        precision.map(|b| format!(", {b} bits and {} to confirm the digits", b + 64)).unwrap_or_default()
    ));
    let out = match check_precision(precision)? {
        None => {
            let acc = Accuracy::Dop853 { tol: 1e-12 };
            let stiff = a.parse::<f64>().is_ok_and(|x| x < magswim::tolerances::STIFF_A_MAX);
            let (t, e, stats) = if stiff {
                period_stiff(&sw, a, psi, transient, max_time, &lim)?
            } else {
                period_at::<f64>(&sw, a, psi, acc, transient, max_time, &lim)?
            };
            let method = if stiff { "radau5(1e-12)".to_string() } else { acc.label() };
            PeriodOut { period: t, decimal: format!("{t:?}"), error: e, digits: None, stats, method }
        }
        Some(bits) => {
            let acc = Accuracy::Mpfr { bits };
            let probe = Sim::<Mpfr>::new(&sw, acc)?;
            let tr = transient.unwrap_or_else(|| magswim::measure::transient::inner_layer(&probe.d, bits));
            let af: f64 = a.parse().unwrap_or(1.0);
            let mt = max_time.unwrap_or(200.0 * std::f64::consts::PI / af.min(1.0) + 1e4);
            let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
            {
                // refuse at once what the budget cannot reach (measured on a probe run at `bits`)
                let mut probe = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: bits + 64 })?;
                probe.limits = lim.clone();
                let params = parse_params::<Mpfr>(a, psi, bits + 64)?;
                let model = Model::new(probe.d.p.clone(), params);
                let guess = magswim::paper::low_a::period_formula(&probe.d, &model.params).to_f64();
                let need = tr + 3.0 * if guess.is_finite() { guess } else { std::f64::consts::TAU / af };
                magswim::multiscale::check_sim_reach(&probe, &model, &Mat3::identity(bits + 64), need.min(tr + mt), "the MPFR Taylor method is explicit: its steps stay O(1) at small a; use f64 (no --precision), whose Radau IIA integrator is stiff-aware below a = 2e-5")?;
            }
            let c = magswim::sim::confirmed_period(&sw, a, psi, bits, &opts, &lim)?;
            PeriodOut {
                period: c.value.to_f64(),
                decimal: c.value.to_decimal(c.digits.max(1)),
                error: c.error,
                digits: Some(c.digits),
                stats: c.stats,
                method: acc.label(),
            }
        }
    };
    pb.finish_and_clear();
    match format {
        Format::Json => {
            let mut v = json!({
                "period": out.period,
                "error_estimate": out.error,
                "rhs_evaluations": out.stats.rhs_evaluations,
                "accepted_steps": out.stats.accepted_steps,
                "rejected_steps": out.stats.rejected_steps,
                "method": out.method,
                "swimmer": sw.name,
            });
            if let Some(d) = out.digits {
                v["period_decimal"] = json!(out.decimal);
                v["correct_digits"] = json!(d);
            }
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("SO(3) period T = {}  (± {:.2e}, {})", out.decimal, out.error, out.method);
            if let Some(d) = out.digits {
                println!("correct digits: {d} (confirmed at 64 more bits)");
            }
            println!(
                "rhs evaluations {}, accepted steps {}, rejected steps {}",
                out.stats.rhs_evaluations, out.stats.accepted_steps, out.stats.rejected_steps
            );
        }
    }
    Ok(0)
}

fn parse_q0<R: Real>(text: &str, bits: u32) -> anyhow::Result<Mat3<R>> {
    Ok(magswim::parse::rotation::<R>(text, bits)?)
}

fn simulate_at<R: SimReal>(
    sw: &Swimmer,
    a: &str,
    psi: &str,
    t: &str,
    q0: Option<&str>,
    acc: Accuracy,
    lim: &Limits,
) -> anyhow::Result<(Mat3<R>, magswim::integrate::Stats)> {
    let bits = acc.bits();
    let mut sim = Sim::<R>::new(sw, acc)?;
    sim.limits = lim.clone();
    let params = parse_params::<R>(a, psi, bits)?;
    let t_end = R::parse_decimal(t, bits).with_context(|| format!("--t {t:?} is not a finite number"))?;
    if t_end < R::from_f64(0.0, bits) {
        bail!("--t must be ≥ 0");
    }
    let q0 = match q0 {
        Some(s) => parse_q0::<R>(s, bits)?,
        None => Mat3::identity(bits),
    };
    let model = Model::new(sim.d.p.clone(), params);
    let mut stats = magswim::integrate::Stats::default();
    let q = sim.run(&model, &q0, &R::from_f64(0.0, bits), &t_end, |s, _| stats = s.stats())?;
    Ok((q, stats))
}

#[allow(clippy::too_many_arguments)]
fn simulate(
    a: &str,
    psi: &str,
    t: &str,
    q0: Option<&str>,
    precision: Option<u32>,
    sw: &str,
    lim: Limits,
    format: Format,
) -> anyhow::Result<i32> {
    let sw = load(sw)?;
    let pb = super::progress::spinner(format!("Q({t}) at a = {a}, ψ = {psi}, and again more accurately to confirm the digits"));
    let (entries, err, stats, method, q_f64) = match check_precision(precision)? {
        None => {
            let acc = Accuracy::Dop853 { tol: 1e-13 };
            let (q, stats) = simulate_at::<f64>(&sw, a, psi, t, q0, acc, &lim)?;
            let (qr, _) = simulate_at::<f64>(&sw, a, psi, t, q0, Accuracy::TaylorF64 { tol: 1e-15 }, &lim)?;
            let err = q.sub(&qr).max_abs();
            let digits = magswim::sim::correct_digits(err, 53);
            (fixed(&q, digits), err, stats, acc.label(), q.to_f64())
        }
        Some(bits) => {
            let acc = Accuracy::Mpfr { bits };
            let (q, stats) = simulate_at::<Mpfr>(&sw, a, psi, t, q0, acc, &lim)?;
            let (qr, _) = simulate_at::<Mpfr>(&sw, a, psi, t, q0, Accuracy::Mpfr { bits: bits + 64 }, &lim)?;
            let qr = Mat3(qr.0.map(|r| r.map(|x| Mpfr(rug::Float::with_val(bits + 64, &x.0)))));
            let mut err = 0.0f64;
            for i in 0..3 {
                for j in 0..3 {
                    let d = Mpfr(rug::Float::with_val(bits + 64, &q.0[i][j].0)) - &qr.0[i][j];
                    err = err.max(d.abs().to_f64());
                }
            }
            let digits = magswim::sim::correct_digits(err, bits);
            (fixed(&q, digits), err, stats, acc.label(), q.to_f64())
        }
    };
    pb.finish_and_clear();
    match format {
        Format::Json => {
            let v = json!({
                "Q": entries,
                "error_estimate": err,
                "quaternion": rotation_to_quat(&Mat3(q_f64)),
                "rhs_evaluations": stats.rhs_evaluations,
                "accepted_steps": stats.accepted_steps,
                "rejected_steps": stats.rejected_steps,
                "method": method,
                "swimmer": sw.name,
            });
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("Q(t = {t}) ({method}; every digit shown survives recomputation, error ≤ {err:.1e}):");
            for row in &entries {
                println!("  [{}]", row.join(", "));
            }
            println!("rhs evaluations {}, accepted steps {}, rejected steps {}", stats.rhs_evaluations, stats.accepted_steps, stats.rejected_steps);
        }
    }
    Ok(0)
}

/// Entries written with `places` decimal places (all believed correct).
fn fixed<R: Real>(q: &Mat3<R>, places: usize) -> Vec<Vec<String>> {
    q.0.iter()
        .map(|row| {
            row.iter()
                .map(|x| {
                    let v = x.to_f64();
                    let lead = if v == 0.0 { 1 } else { (v.abs().log10().floor() as i64 + 1).max(-(places as i64)) };
                    let sig = (places as i64 + lead).max(1) as usize;
                    x.to_decimal(sig)
                })
                .collect()
        })
        .collect()
}

fn verify(sw: &str, format: Format, quick: bool, strict: bool, only: Option<String>, power: bool, certify: bool) -> anyhow::Result<i32> {
    let sw = load(sw)?;
    let mut claims = registry::all();
    if let Some(prefix) = only {
        claims.retain(|c| c.info().id.starts_with(&prefix));
        if claims.is_empty() {
            bail!("no claim id starts with {prefix:?}; `magswim claims` lists them");
        }
    }
    // the bar names the claims being studied (up to one per thread)
    let pb = super::progress::bar(claims.len() as u64, "claims");
    let running = std::sync::Mutex::new(Vec::<String>::new());
    let mut rep = report::verify_claims(&sw, quick, &claims, &|event| {
        let Ok(mut run) = running.lock() else { return };
        match event {
            report::Progress::Started(id) => run.push(id.to_string()),
            report::Progress::Finished(id) => {
                run.retain(|r| r != id);
                pb.inc(1);
            }
        }
        pb.set_message(run.join(", "));
    })?;
    pb.finish_and_clear();
    if certify {
        let pb = super::progress::spinner("validated period enclosures".to_string());
        magswim::validated::certify_results(&sw, &mut rep.claims, 53);
        pb.finish_and_clear();
    }
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "swimmer": rep.swimmer, "quick": rep.quick, "claims": rep.claims, "seconds": rep.seconds }))?),
        Format::Markdown => print!("{}", report::render_markdown(&rep)),
        Format::Table => print!("{}", report::render_table(&rep)),
    }
    if power && !matches!(format, Format::Json) {
        print!("{}", report::render_power(&rep));
    }
    Ok(if strict && rep.count(Verdict::Refuted) > 0 { 1 } else { 0 })
}

fn check_cmd(claim: &str, a: f64, psi: f64, eps: Option<f64>, sw: &str, precision: Option<u32>, format: Format) -> anyhow::Result<i32> {
    let sw = load(sw)?;
    Params::<f64>::new(a, psi)?;
    let c = registry::find(claim).ok_or_else(|| magswim::error::ClaimError::Unknown(claim.into()))?;
    let pt = Point { a, psi, eps };
    let pb = super::progress::spinner(format!("{claim}: local study at a = {a}, ψ = {psi}{}", eps.map(|e| format!(", ε = {e}")).unwrap_or_default()));
    let r = match check_precision(precision)? {
        None => check(c.as_ref(), &sw, &pt)?,
        Some(bits) => {
            let rung = Rung::of_bits(bits).ok_or_else(|| {
                anyhow::anyhow!("check --precision takes 53 … 256 bits (the accuracy ladder's MPFR rungs are 128, 192 and 256), got {bits}")
            })?;
            check_from(c.as_ref(), &sw, &pt, Some(rung))?
        }
    };
    pb.finish_and_clear();
    let p0 = r.points.first();
    match format {
        Format::Json => {
            let v = json!({
                "claim": r.claim,
                "label": r.label,
                "swimmer": sw.name,
                "a": a,
                "psi": psi,
                "eps": eps,
                // the quantity itself; a study's normalised values beside it
                "predicted": p0.map(|p| p.physical.as_ref().map_or_else(|| p.predicted.clone(), |q| q.predicted.clone())),
                "measured": p0.map(|p| p.physical.as_ref().map_or_else(|| p.measured.clone(), |q| q.measured.clone())),
                "study_predicted": p0.and_then(|p| p.physical.as_ref().map(|_| p.predicted.clone())),
                "study_measured": p0.and_then(|p| p.physical.as_ref().map(|_| p.measured.clone())),
                "normalisation": p0.and_then(|p| p.physical.as_ref().map(|q| q.normalisation.clone())),
                "abs_error": p0.map(|p| p.abs_error),
                "rel_error": p0.map(|p| p.rel_error),
                "integration_error": p0.map(|p| p.integration_error),
                "accuracy": p0.map(|p| p.accuracy.clone()),
                "verdict": r.verdict,
                "reason": r.reason,
                "claimed_order": r.claimed_order,
                "measured_order": r.measured_order,
                "local_study": r.points,
                "seconds": r.seconds,
            });
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("{} ({}): {}", r.claim, r.label, r.statement);
            println!("swimmer {}, a = {a}, ψ = {psi}{}", sw.name, eps.map(|e| format!(", ε = {e}")).unwrap_or_default());
            // a point that could not be measured has no error: "—", not NaN
            let num = |x: f64, digits: usize| if x.is_finite() { format!("{x:.digits$e}") } else { "—".to_string() };
            for p in &r.points {
                println!(
                    "  param {:.4e}: predicted {:?}\n                 measured  {:?}\n                 abs error {}, rel error {}, integration error {} [{}] {}",
                    p.param,
                    p.predicted.iter().map(|x| format!("{x:.10e}")).collect::<Vec<_>>(),
                    p.measured.iter().map(|x| format!("{x:.10e}")).collect::<Vec<_>>(),
                    num(p.abs_error, 3),
                    num(p.rel_error, 3),
                    num(p.integration_error, 2),
                    p.accuracy,
                    if p.reason.is_empty() { String::new() } else { format!("— {}", p.reason) }
                );
                if let Some(q) = &p.physical {
                    println!(
                        "                 the quantity itself: predicted {:?}\n                                      measured  {:?}\n                 {}",
                        q.predicted.iter().map(|x| format!("{x:.10e}")).collect::<Vec<_>>(),
                        q.measured.iter().map(|x| format!("{x:.10e}")).collect::<Vec<_>>(),
                        q.normalisation
                    );
                }
                if let Some(n) = &p.note {
                    println!("                 note: {n}");
                }
            }
            println!("verdict: {} — {}  ({:.2} s)", r.verdict.name(), r.reason, r.seconds);
        }
    }
    Ok(0)
}

fn claims(format: Format) -> anyhow::Result<i32> {
    let all = registry::all();
    match format {
        Format::Json => {
            let v: Vec<_> = all.iter().map(|c| c.info()).collect();
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            for c in &all {
                let i = c.info();
                println!("{:<40} {:<30} {}", i.id, i.label, i.statement);
            }
        }
    }
    Ok(0)
}

fn figures(out: &std::path::Path, sw: &str, format: FigureFormat, quick: bool, only: Option<&str>) -> anyhow::Result<i32> {
    use magswim::figures as fg;
    let sw = load(sw)?;
    let fmt = match format {
        FigureFormat::Svg => fg::Format::Svg,
        FigureFormat::Png => fg::Format::Png,
    };
    let wanted = |name: &str| only.is_none_or(|p| name.starts_with(p));
    let n = if quick { 6 } else { 40 };
    let samples = if quick { 60 } else { 400 };
    let mut marks = fg::a2_points();
    marks.extend(fg::psi_pi4_points());
    marks.extend(fg::small_psi_points());
    let start = std::time::Instant::now();
    type Job<'a> = (&'static str, Box<dyn Fn() -> anyhow::Result<fg::Figure> + 'a>);
    let sw = &sw;
    let marks = &marks;
    let jobs: Vec<Job> = vec![
        ("small-a-comp", Box::new(move || Ok(fg::small_a_comp(sw, n)?))),
        ("small-a-comp-right", Box::new(move || Ok(magswim::orbits::branch_figures::small_a_comp_right_figure(sw).map_err(|e| anyhow::anyhow!("{e}"))?))),
        ("large-a-comp", Box::new(move || Ok(fg::large_a_comp(sw, 100.0, &[0.3, 0.8, 2.3, 2.9], samples)?))),
        ("a-2", Box::new(move || Ok(fg::magnetic_frame(sw, "a-2", "Moment in the magnetic frame, a = 2 (fig. a=2)", &fg::a2_points(), samples)?))),
        ("small-psi-comp", Box::new(move || Ok(fg::small_psi_comp(sw, 0.1, &[0.01, 0.05, 0.2, 1.0], samples)?))),
        ("psi-pi-4", Box::new(move || Ok(fg::magnetic_frame(sw, "psi-pi-4", "Moment in the magnetic frame, ψ = π/4 (fig. psi=pi/4)", &fg::psi_pi4_points(), samples)?))),
        ("param-regimes", Box::new(move || {
            let (na, np) = if quick { (24, 24) } else { (120, 120) };
            // where the long-time campaign finds stable periodic orbits
            let periodic: Vec<(f64, f64)> = if quick {
                Vec::new()
            } else {
                let spec = magswim::campaign::CampaignSpec { a: vec![0.002, 0.01, 0.05, 0.2, 1.0, 5.0], samples: 6, ..magswim::campaign::CampaignSpec::paper() };
                let rep = magswim::campaign::run(sw, &spec, &|| {})?;
                rep.points.iter().filter(|p| p.periodic > 0).map(|p| (p.a, p.psi)).collect()
            };
            Ok(fg::param_regimes(sw, na, np, marks, &periodic)?)
        })),
        ("families", Box::new(move || {
            let mut opts = magswim::orbits::branch_figures::FamiliesOptions::default();
            if quick {
                opts.a_levels = vec![0.0159, 0.2, 2.0];
            }
            let tmp = std::env::temp_dir().join(format!("magswim-families-{}.svg", std::process::id()));
            let data = magswim::orbits::branch_figures::families(sw, &tmp, &opts).map_err(|e| anyhow::anyhow!("{e}"))?;
            let _ = std::fs::remove_file(&tmp);
            Ok(magswim::orbits::branch_figures::families_figure(&data))
        })),
        ("step-out", Box::new(move || {
            let a_values: Vec<f64> = (0..if quick { 6 } else { 24 }).map(|k| 0.01 * 10f64.powf(k as f64 * if quick { 0.5 } else { 0.125 })).collect();
            Ok(magswim::stokes::speed::step_out_figure(sw, &a_values, &[0.3, std::f64::consts::FRAC_PI_4, 1.2]).0)
        })),
        ("convergence", Box::new(move || {
            let rep = report::verify(sw, true, &|_| {})?;
            Ok(fg::convergence(&rep.claims))
        })),
    ];
    let chosen: Vec<&Job> = jobs.iter().filter(|(name, _)| wanted(name)).collect();
    // the bar counts figures weighted by their usual share of the time, so
    // that its estimate of the time left holds across cheap and costly ones
    let weight = |name: &str| -> u64 {
        match name {
            "param-regimes" | "families" => 8,
            "small-a-comp" | "small-a-comp-right" | "convergence" | "step-out" => 3,
            _ => 1,
        }
    };
    let total: u64 = chosen.iter().map(|(name, _)| weight(name)).sum();
    let count = chosen.len();
    let pb = super::progress::fraction("the figures");
    let mut done = 0;
    let mut made = Vec::new();
    for (name, job) in chosen {
        pb.set_message(format!("drawing {name} ({} of {count} done)", made.len()));
        let t = std::time::Instant::now();
        let fig = job()?;
        let path = fg::render(&fig, out, fmt).map_err(|e| anyhow::anyhow!(e))?;
        pb.suspend(|| eprintln!("{name}: {:.1} s", t.elapsed().as_secs_f64()));
        done += weight(name);
        pb.set_position(1000 * done / total.max(1));
        made.push(path);
    }
    pb.finish_and_clear();
    if made.is_empty() {
        bail!("no figure name starts with {:?}", only.unwrap_or(""));
    }
    for p in &made {
        println!("{}", p.display());
    }
    eprintln!("{} figures in {:.1} s", made.len(), start.elapsed().as_secs_f64());
    Ok(0)
}

fn equilibria(a: f64, psi: f64, sw: &str, format: Format) -> anyhow::Result<i32> {
    let sw = load(sw)?;
    let model = Model::new(sw.d.p.clone(), Params::new(a, psi)?);
    let all = magswim::fixed_points::all_equilibria(&model, &sw.d);
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "a": a, "psi": psi, "swimmer": sw.name, "equilibria": all }))?),
        _ => {
            println!("{} relative equilibria at a = {a}, ψ = {psi} ({} stable)", all.len(), all.iter().filter(|e| e.stable).count());
            for (k, e) in all.iter().enumerate() {
                let q = magswim::linalg::Mat3(e.q);
                let lam = magswim::paper::low_a::lambda_of(&sw.d, &q);
                println!(
                    "  #{k}: {} |w| = {:.1e}, λ = {lam:.6}, eigenvalues {}",
                    if e.stable { "stable  " } else { "unstable" },
                    e.residual,
                    e.eigenvalues.iter().map(|(r, i)| if *i == 0.0 { format!("{r:.4e}") } else { format!("{r:.4e}{i:+.4e}i") }).collect::<Vec<_>>().join(", ")
                );
            }
        }
    }
    Ok(0)
}
