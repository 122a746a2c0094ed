//! `magswim period`: the SO(3) period of the motion at (a, ψ), in f64
//! (DOP853, or Radau IIA in the stiff regime) or in MPFR with its digits
//! confirmed at 64 more bits.

use serde_json::json;

use magswim::dynamics::Model;
use magswim::integrate::Limits;
use magswim::linalg::Mat3;
use magswim::period::PeriodOptions;
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Sim, SimReal};
use magswim::swimmer::Swimmer;

use super::args::{Budget, Format, PointArgs, SwimmerArg};

/// Arguments of `period`.
#[derive(clap::Args, Debug)]
pub struct PeriodArgs {
    /// The point (a, ψ).
    #[command(flatten)]
    pub point: PointArgs,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Working precision in bits: above 53 the Taylor integrator runs in MPFR.
    #[arg(long)]
    pub precision: Option<u32>,
    /// Transient skipped before measuring (default: the relaxation time
    /// to the working precision).
    #[arg(long, allow_hyphen_values = true)]
    pub transient: Option<f64>,
    /// Give up after this much time (after the transient).
    #[arg(long, allow_hyphen_values = true)]
    pub max_time: Option<f64>,
    /// The integration budget.
    #[command(flatten)]
    pub budget: Budget,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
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
    let params = magswim::parse::params::<R>(a, psi, acc.bits())?;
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
    let params = magswim::parse::params::<f64>(a, psi, 53)?;
    let af = params.a;
    let model = Model::new(sim.d.p.clone(), params);
    let tr = transient.unwrap_or_else(|| magswim::measure::transient::inner_layer(&sim.d, 53));
    let mt = max_time.unwrap_or(200.0 * std::f64::consts::PI / af.min(1.0) + 1e4);
    let opts = PeriodOptions { transient: tr, periods: 2, max_time: mt };
    let r = magswim::multiscale::stiff_period(&sim, &model, &Mat3::identity(53), &opts, 1e-12)?;
    Ok((r.period, r.error_estimate, r.stats))
}

/// Runs `period`.
pub fn run(args: PeriodArgs) -> anyhow::Result<i32> {
    let lim = args.budget.install()?;
    let (a, psi) = (args.point.a.text(), args.point.psi.text());
    let (precision, transient, max_time, format) = (args.precision, args.transient, args.max_time, args.format);
    let sw = args.swimmer.load()?;
    let pb = super::progress::spinner(format!(
        "period at a = {a}, ψ = {psi}{}",
        precision.map(|b| format!(", {b} bits and {} to confirm the digits", b + 64)).unwrap_or_default()
    ));
    let out = match super::args::precision(precision)? {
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
                let params = magswim::parse::params::<Mpfr>(a, psi, bits + 64)?;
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
