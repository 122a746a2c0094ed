//! `magswim equilibria`: all relative equilibria at (a, ψ), with their
//! stability.

use serde_json::json;

use magswim::dynamics::{Model, Params};

use super::args::{Format, PointArgs, SwimmerArg};

/// Arguments of `equilibria`.
#[derive(clap::Args, Debug)]
pub struct EquilibriaArgs {
    /// The point (a, ψ).
    #[command(flatten)]
    pub point: PointArgs,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Runs `equilibria`.
pub fn run(args: EquilibriaArgs) -> anyhow::Result<i32> {
    let (a, psi) = args.point.to_f64()?;
    let format = args.format;
    let sw = args.swimmer.load()?;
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
