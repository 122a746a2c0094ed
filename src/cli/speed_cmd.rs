//! `magswim speed`: the mean swimming velocity at (a, ψ), or the step-out
//! curves.

use std::path::PathBuf;

use anyhow::{Context, bail};
use serde_json::json;

use magswim::stokes::speed::{self, Speed};

use super::args::{Format, ParamText, SwimmerArg, Timeout};

/// Arguments of `speed`: the mean swimming velocity at (a, ψ), or the
/// step-out figure.
#[derive(clap::Args, Debug)]
#[command(mut_arg("swimmer", |a| a.help("Shipped swimmer name or path (needs a 6×6 drag or mobility matrix)")))]
pub struct SpeedArgs {
    /// The wall-clock budget.
    #[command(flatten)]
    pub timeout: Timeout,
    /// Mason number a > 0 (required without --figure).
    #[arg(long)]
    pub a: Option<ParamText>,
    /// Cone angle ψ ∈ (0, π) (required without --figure).
    #[arg(long)]
    pub psi: Option<ParamText>,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Draw the step-out curves (mean speed along e₃ against a for several ψ)
    /// to this file (SVG; PNG when it ends in .png).
    #[arg(long)]
    pub figure: Option<PathBuf>,
    /// Largest a of the figure.
    #[arg(long, default_value_t = 0.5)]
    pub a_max: f64,
    /// Number of values of a in the figure.
    #[arg(long, default_value_t = 40)]
    pub a_points: usize,
    /// Values of ψ of the figure, comma-separated (radians).
    #[arg(long, default_value = "0.3927,0.7854,1.1781")]
    pub psis: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

fn numbers(text: &str, what: &str) -> anyhow::Result<Vec<f64>> {
    text.split(',')
        .map(|t| {
            let t = t.trim();
            t.parse::<f64>().ok().filter(|v| v.is_finite()).with_context(|| format!("{what}: `{t}` is not a finite number"))
        })
        .collect()
}

fn speed_line(s: &Speed) -> String {
    format!(
        "a = {:<8} ψ = {:<8} {:<11} ⟨V·e₃⟩ = {:+.6e}   ⟨V⊥⟩ (field frame) = ({:+.3e}, {:+.3e})   circle radius {:.3e}{}",
        s.a,
        s.psi,
        s.motion,
        s.axial,
        s.transverse[0],
        s.transverse[1],
        s.circle_radius,
        s.period.map(|t| format!("   period {t:.6}, axial speed range {:.2e}", s.axial_range)).unwrap_or_default()
    )
}

/// Runs `speed`.
pub fn run(args: SpeedArgs) -> anyhow::Result<i32> {
    args.timeout.install()?;
    let point = (args.a.as_ref().map(ParamText::to_f64).transpose()?, args.psi.as_ref().map(ParamText::to_f64).transpose()?);
    let sw = args.swimmer.load()?;
    speed::m12(&sw)?;
    if let Some(path) = &args.figure {
        let psis = numbers(&args.psis, "--psis")?;
        if !(args.a_max.is_finite() && args.a_max > 0.0) || args.a_points < 2 {
            bail!("--a-max must be > 0 and --a-points ≥ 2");
        }
        let a_values: Vec<f64> = (1..=args.a_points).map(|k| args.a_max * k as f64 / args.a_points as f64).collect();
        let pb = super::progress::spinner(format!("step-out curves: {} values of a for each of {} ψ", a_values.len(), psis.len()));
        let (fig, curves) = speed::step_out_figure(&sw, &a_values, &psis);
        pb.finish_and_clear();
        let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).map(PathBuf::from).unwrap_or_else(|| PathBuf::from("."));
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("speed").to_string();
        let fig = magswim::figures::Figure { name: stem, ..fig };
        let format = if path.extension().and_then(|e| e.to_str()) == Some("png") { magswim::figures::Format::Png } else { magswim::figures::Format::Svg };
        let written = magswim::figures::render(&fig, &dir, format).map_err(|e| anyhow::anyhow!(e))?;
        let flat: Vec<serde_json::Value> = curves
            .iter()
            .flatten()
            .map(|r| match r {
                Ok(s) => serde_json::to_value(s).unwrap_or_default(),
                Err(e) => json!({ "error": e.to_string() }),
            })
            .collect();
        match args.format {
            Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "swimmer": sw.name, "figure": written, "points": flat }))?),
            _ => {
                for r in curves.iter().flatten() {
                    match r {
                        Ok(s) => println!("{}", speed_line(s)),
                        Err(e) => println!("{e}"),
                    }
                }
                println!("wrote {}", written.display());
            }
        }
        return Ok(0);
    }
    let (Some(a), Some(psi)) = point else { bail!("give --a and --psi (or --figure PATH for the step-out curves)") };
    let pb = super::progress::spinner(format!("mean swimming velocity at a = {a}, ψ = {psi}"));
    let s = speed::speed(&sw, a, psi)?;
    pb.finish_and_clear();
    match args.format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "swimmer": sw.name, "speed": s }))?),
        _ => println!("{}", speed_line(&s)),
    }
    Ok(0)
}
