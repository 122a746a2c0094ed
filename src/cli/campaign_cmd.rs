//! `magswim campaign`: the long-time campaign of section 6.2 (see
//! `magswim::campaign` for the method and the criteria).

use anyhow::bail;
use clap::{Args, Subcommand, ValueEnum};

use magswim::campaign::{self, CampaignSpec};
use magswim::sim::Accuracy;

use super::args::SwimmerArg;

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
#[command(args_conflicts_with_subcommands = true)]
pub struct CampaignArgs {
    /// `merge`: combine the sample files of the shards into the report.
    #[command(subcommand)]
    pub action: Option<CampaignAction>,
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
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: CampaignFormat,
    /// Run shard I of K: the samples k ≡ I (mod K), k = (grid point)·samples + sample;
    /// needs --out. `magswim campaign merge` makes the report of the shards.
    #[arg(long)]
    pub shard: Option<String>,
    /// Write the classified samples as JSON Lines to this file (one per
    /// line, resumed when rerun with the same arguments) instead of a report.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

/// `campaign merge`.
#[derive(Subcommand, Debug)]
pub enum CampaignAction {
    /// The report of the shards' sample files (checked complete, without duplicates, of one campaign).
    Merge {
        /// Sample files of the shards.
        #[arg(required = true)]
        files: Vec<std::path::PathBuf>,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: CampaignFormat,
    },
}

/// Runs `campaign`.
pub fn run(args: CampaignArgs) -> anyhow::Result<i32> {
    if let Some(CampaignAction::Merge { files, format }) = &args.action {
        let paths: Vec<&std::path::Path> = files.iter().map(|p| p.as_path()).collect();
        let (key, rows) = campaign::merge_shards(&paths)?;
        let seconds = rows.iter().map(|r| r.seconds).sum::<f64>();
        let report = campaign::assemble(&key, &rows, seconds);
        print_report(&report, *format)?;
        return Ok(0);
    }
    let sw = args.swimmer.load()?;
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
    if args.shard.is_some() || args.out.is_some() {
        let Some(out) = &args.out else { bail!("--shard needs --out FILE (the shard's samples, JSON Lines)") };
        let shard = magswim::survey::Shard::parse(args.shard.as_deref().unwrap_or("0/1"))?;
        let key = campaign::ShardSpec::of(&sw, &spec).ok_or_else(|| anyhow::anyhow!("a sharded campaign runs DOP853"))?;
        let (file, done) = campaign::open_shard_output(out, &key, (shard.index, shard.count))?;
        let file = std::sync::Mutex::new(file);
        pb.set_length((shard.index..key.jobs()).step_by(shard.count).filter(|k| !done.contains(k)).count() as u64);
        let start = std::time::Instant::now();
        let n = campaign::run_shard::<anyhow::Error>(&sw, &spec, (shard.index, shard.count), &done, &|row| {
            use std::io::Write;
            let line = serde_json::to_string(&row)? + "\n";
            let mut f = file.lock().unwrap_or_else(|e| e.into_inner());
            f.write_all(line.as_bytes())?;
            f.flush()?;
            pb.inc(1);
            Ok(())
        })?;
        pb.finish_and_clear();
        if !super::progress::quiet() {
            eprintln!(
                "campaign shard {shard}: {n} samples in {:.1} s ({} already in {}, skipped)",
                start.elapsed().as_secs_f64(),
                done.len(),
                out.display()
            );
        }
        return Ok(0);
    }
    let report = campaign::run(&sw, &spec, &|| pb.inc(1))?;
    pb.finish_and_clear();
    print_report(&report, args.format)?;
    Ok(0)
}

fn print_report(report: &campaign::CampaignReport, format: CampaignFormat) -> anyhow::Result<()> {
    match format {
        CampaignFormat::Json => println!("{}", serde_json::to_string_pretty(report)?),
        CampaignFormat::Csv => print!("{}", campaign::render_csv(report)),
        CampaignFormat::Table => print!("{}", campaign::render_table(report)),
    }
    Ok(())
}
