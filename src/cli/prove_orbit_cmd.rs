//! `magswim prove-orbit`: a computer-assisted proof of the periodic orbit at
//! (a, ψ): existence, uniqueness in a box of a section, an enclosure of the
//! minimal period and of the Floquet multipliers.

use clap::{Args, ValueEnum};
use serde_json::json;

use magswim::validated::certificate::formula_certificate;
use magswim::validated::{ProveOptions, certify_period_str};

use super::args::{PointArgs, SwimmerArg};

/// Output format of `prove-orbit`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ProveFormat {
    /// Human-readable.
    Table,
    /// JSON.
    Json,
}

/// Arguments of `prove-orbit`.
#[derive(Args, Debug)]
pub struct ProveOrbitArgs {
    /// The point (a, ψ), decimals: the proof is for these exact numbers.
    #[command(flatten)]
    pub point: PointArgs,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Working precision in bits of the tight enclosure (53: f64 balls only;
    /// at most 1000: the radii are doubles).
    #[arg(long, default_value_t = 53)]
    pub precision: u32,
    /// Radius of the box of section coordinates in which uniqueness is proved.
    #[arg(long, allow_hyphen_values = true)]
    pub box_radius: Option<f64>,
    /// Then prove uniqueness in boxes 10, 100, … times larger (up to 10⁻²),
    /// one validated return each, and report the largest proved (the period
    /// and multipliers stay those of the first box; always on above 53 bits).
    #[arg(long)]
    pub largest_box: bool,
    /// Enclose the Floquet multipliers over the small box about the fixed
    /// point (one more validated return) instead of over the uniqueness box:
    /// discs of 3.7·10⁻⁷ instead of 2.7·10⁻⁴ at a = 10⁻³, ψ = 0.2 (always on
    /// above 53 bits).
    #[arg(long)]
    pub tight_multipliers: bool,
    /// Step budget of each validated integration.
    #[arg(long)]
    pub max_steps: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: ProveFormat,
}

/// Runs the command; exit status 0 for a proof, 1 for a failed proof.
pub fn run(args: ProveOrbitArgs) -> anyhow::Result<i32> {
    // more bits than the radii resolve: bad input, refused before any work
    magswim::validated::interval::check_precision(args.precision)?;
    let sw = args.swimmer.load()?;
    let (a, psi) = (args.point.a.text(), args.point.psi.text());
    let mut opts = ProveOptions::at(args.precision);
    if let Some(r) = args.box_radius {
        opts.box_radius = r;
    }
    if let Some(m) = args.max_steps {
        opts.max_steps = m;
    }
    opts.largest_box |= args.largest_box;
    opts.tight_multipliers |= args.tight_multipliers;
    let start = std::time::Instant::now();
    match certify_period_str(&sw, a, psi, &opts) {
        Ok(c) => {
            let fc = formula_certificate(&sw, &c);
            match args.format {
                ProveFormat::Json => {
                    let mut v = serde_json::to_value(&c)?;
                    v["seconds"] = json!(start.elapsed().as_secs_f64());
                    match &fc {
                        Ok(f) => v["formula"] = serde_json::to_value(f)?,
                        Err(e) => v["formula"] = json!({ "proved": false, "reason": e.to_string() }),
                    }
                    println!("{}", serde_json::to_string_pretty(&v)?)
                }
                ProveFormat::Table => {
                    println!("periodic orbit at a = {}, ψ = {} ({}): proved", c.a, c.psi, c.swimmer);
                    println!("  minimal period T ∈ [{}, {}]", c.period_lo, c.period_hi);
                    println!("  width ≤ {:.3e} (relative {:.3e}), {} bits", c.width, c.relative_width, c.bits);
                    println!("  unique in a box of radius {:.1e} of the section", c.uniqueness_radius);
                    if let Some((r, why)) = &c.uniqueness_not_proved {
                        println!("    (not proved in the box of radius {r:.1e}: {why})");
                    }
                    match c.model_inverse_residual {
                        Some(b) => println!(
                            "  model: P enclosed from the file's decimals (verified inverse, ‖I − R·D‖∞ ≤ {b:.1e}; radius ≤ {:.1e})",
                            c.model_p_radius
                        ),
                        None => println!("  model: P enclosed from the file's decimals (radius ≤ {:.1e})", c.model_p_radius),
                    }
                    println!("  non-trivial multipliers: {}", serde_json::to_string(&c.multipliers)?);
                    println!(
                        "  stable: {}",
                        match c.stable {
                            Some(true) => "proved",
                            Some(false) => "unstable (proved)",
                            None => "not proved",
                        }
                    );
                    println!("  candidate period (DOP853, f64): {:.15}", c.candidate_period);
                    match &fc {
                        Ok(f) => {
                            println!(
                                "  low-a/period: (periodlowa) ∈ [{}, {}], relative error (T_formula − T)/T ∈ [{:.6e}, {:.6e}] (proved)",
                                f.formula_period_lo, f.formula_period_hi, f.relative_error_lo, f.relative_error_hi
                            );
                            if let (Some(b), Some(v)) = (f.paper_bound, f.paper_bound_verdict) {
                                println!("  low-a/paper-error-bounds: |error| < {b} at a = {}: {}", c.a, v.label());
                            }
                        }
                        Err(e) => println!("  low-a/period: not enclosed: {e}"),
                    }
                    println!("  {} validated steps, {:.2} s", c.steps, c.seconds);
                }
            }
            Ok(0)
        }
        Err(e) => {
            match args.format {
                ProveFormat::Json => println!(
                    "{}",
                    serde_json::to_string_pretty(&json!({
                        "a": a, "psi": psi, "swimmer": args.swimmer.name, "bits": args.precision,
                        "proved": false, "reason": e.to_string(), "stable": null,
                        "seconds": start.elapsed().as_secs_f64(),
                    }))?
                ),
                ProveFormat::Table => println!("periodic orbit at a = {a}, ψ = {psi}: NOT proved: {e}"),
            }
            Ok(1)
        }
    }
}
