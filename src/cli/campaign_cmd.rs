//! `magswim campaign`: the long-time campaign of section 6.2 (see
//! `magswim::campaign` for the method and the criteria).


use anyhow::bail;
use clap::{Args, ValueEnum};

use magswim::campaign::{self, CampaignSpec};
use magswim::sim::Accuracy;
use magswim::swimmer::file;

/// Output format of the campaign.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CampaignFormat {
    /// Human-readable table.
    Table,
    /// JSON (the whole report).
    Json,
    /// CSV, one row per grid point.
    Csv,
}

/// Arguments of `campaign`.
#[derive(Args, Debug)]
pub struct CampaignArgs {
    /// The grid: `a=A1,A2,…;psi=P1,P2,…`, or a preset: `paper` (7 × 12
    /// points from a = 0.002 to 20 and ψ = 0.1 to 3.04) or `small` (3 × 3).
    #[arg(long, default_value = "paper")]
    pub grid: String,
    /// Random initial orientations per grid point (the paper used 100).
    #[arg(long, default_value_t = 100)]
    pub samples: usize,
    /// Seed of the random orientations (the output depends only on it).
    #[arg(long, default_value_t = 2019)]
    pub seed: u64,
    /// DOP853 tolerance.
    #[arg(long, default_value_t = 1e-10)]
    pub tol: f64,
    /// Wall-clock budget of one classification, seconds.
    #[arg(long, default_value_t = 120.0)]
    pub timeout: f64,
    /// Shipped swimmer name or path to a swimmer file.
    #[arg(long, default_value = "paper-helix")]
    pub swimmer: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: CampaignFormat,
}

/// Runs `campaign`.
pub fn run(args: CampaignArgs) -> anyhow::Result<i32> {
    let sw = file::resolve(&args.swimmer)?;
    if !(args.tol > 0.0 && args.tol < 1.0) {
        return Err(magswim::error::ParamError::Tolerance(args.tol).into());
    }
    if args.samples == 0 {
        bail!("--samples must be at least 1");
    }
    if !(args.timeout > 0.0) {
        bail!("--timeout must be > 0 seconds");
    }
    let mut spec = CampaignSpec::paper().with_grid(&args.grid).map_err(anyhow::Error::msg)?;
    spec.samples = args.samples;
    spec.seed = args.seed;
    spec.accuracy = Accuracy::Dop853 { tol: args.tol };
    spec.budget.timeout_seconds = Some(args.timeout);
    let n = spec.points().len() * spec.samples;
    let pb = super::progress::bar(n as u64, "samples");
    let report = campaign::run(&sw, &spec, &|| pb.inc(1))?;
    pb.finish_and_clear();
    match args.format {
        CampaignFormat::Json => println!("{}", serde_json::to_string_pretty(&report)?),
        CampaignFormat::Csv => print!("{}", campaign::render_csv(&report)),
        CampaignFormat::Table => print!("{}", campaign::render_table(&report)),
    }
    Ok(0)
}
