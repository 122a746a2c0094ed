//! `magswim check`: one claim at one point; `magswim claims`: the list of
//! the claims.

use magswim::claims::engine::{check, check_from};
use magswim::claims::{Point, registry};
use magswim::dynamics::Params;
use magswim::sim::Rung;

use super::args::{Budget, Format, PointArgs, SwimmerArg};

/// Arguments of `check`.
#[derive(clap::Args, Debug)]
#[command(mut_arg("timeout", |a| a.help(
    "Wall-clock budget in seconds for all integrations of the command; when it runs out, the remaining points are `inconclusive` (timeout)"
)))]
pub struct CheckArgs {
    /// Claim id (see `magswim claims`).
    pub claim: String,
    /// The point (a, ψ).
    #[command(flatten)]
    pub point: PointArgs,
    /// Expansion parameter ε (claims that have one).
    #[arg(long, allow_hyphen_values = true)]
    pub eps: Option<f64>,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Start the accuracy ladder at this precision (bits; > 53 means MPFR).
    #[arg(long)]
    pub precision: Option<u32>,
    /// The integration budget.
    #[command(flatten)]
    pub budget: Budget,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Runs `check`.
pub fn run(args: CheckArgs) -> anyhow::Result<i32> {
    let (a, psi) = args.point.to_f64()?;
    args.budget.install()?;
    let CheckArgs { claim, eps, swimmer, precision, format, .. } = args;
    let claim = claim.as_str();
    let sw = swimmer.load()?;
    Params::<f64>::new(a, psi)?;
    let c = registry::find(claim).ok_or_else(|| {
        let hint = super::args::did_you_mean(claim, registry::all().iter().map(|c| c.info().id));
        anyhow::anyhow!("unknown claim `{claim}`{hint}; `magswim claims` lists them")
    })?;
    let pt = Point { a, psi, eps };
    let pb = super::progress::spinner(format!("{claim}: local study at a = {a}, ψ = {psi}{}", eps.map(|e| format!(", ε = {e}")).unwrap_or_default()));
    let r = match super::args::precision(precision)? {
        None => check(c.as_ref(), &sw, &pt)?,
        Some(bits) => {
            let rung = Rung::of_bits(bits).ok_or_else(|| {
                anyhow::anyhow!("check --precision takes 53 … 256 bits (the accuracy ladder's MPFR rungs are 128, 192 and 256), got {bits}")
            })?;
            check_from(c.as_ref(), &sw, &pt, Some(rung))?
        }
    };
    pb.finish_and_clear();
    match format {
        Format::Json => {
            let v = magswim::report::check_json(&r, &sw.name, &pt);
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("{} ({}): {}", r.claim, r.label, r.statement);
            println!("swimmer {}, a = {a}, ψ = {psi}{}", sw.name, eps.map(|e| format!(", ε = {e}")).unwrap_or_default());
            // a point that could not be measured has no error: "—", not NaN
            let num = |x: f64, digits: usize| if x.is_finite() { format!("{x:.digits$e}") } else { "—".to_string() };
            for p in &r.points {
                let reason = if p.reason.is_empty() { String::new() } else { format!(" — {}", p.reason) };
                if let Some(l) = &p.labels {
                    // a classification: the labels are the result
                    println!("  ψ = {}: predicted {}, observed {} [{}]{reason}", p.psi, l.predicted, l.observed.as_str(), p.accuracy);
                    if let Some(n) = &p.note {
                        println!("                 note: {n}");
                    }
                    continue;
                }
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

/// Arguments of `claims`.
#[derive(clap::Args, Debug)]
pub struct ClaimsArgs {
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Runs `claims`.
pub fn claims(args: ClaimsArgs) -> anyhow::Result<i32> {
    let format = args.format;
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
