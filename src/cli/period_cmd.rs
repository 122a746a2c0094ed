//! `magswim period`: the SO(3) period of the motion at (a, ψ), in f64
//! (DOP853, or Radau IIA in the stiff regime) or in MPFR with its digits
//! confirmed at 64 more bits ([`magswim::point_period`]).

use serde_json::json;

use magswim::point_period::{Caller, PeriodRequest, period_at_point};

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
    let req = PeriodRequest { a, psi, precision: super::args::precision(precision)?, transient, max_time };
    let out = period_at_point(&sw, &req, &lim, Caller::Cli)?;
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
