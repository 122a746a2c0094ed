//! `magswim survey`: the claims over a population of random swimmers
//! (`magswim::survey` for the job list, the shards and the file format).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use clap::{Args, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use magswim::survey::store::{self, Output};
use magswim::survey::{Shard, SurveyError, SurveySpec, run_job, summary};

use super::args::FigureFormat;

/// Arguments of `survey`.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SurveyArgs {
    /// `merge` or `report`; without one, run the survey (or one shard of it).
    #[command(subcommand)]
    pub action: Option<SurveyAction>,
    /// The run.
    #[command(flatten)]
    pub run: RunArgs,
}

/// Arguments of a survey run.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// Number of random swimmers N (jobs 0 … N − 1).
    #[arg(long)]
    pub swimmers: Option<usize>,
    /// Seed of the swimmer family: swimmer j depends on (seed, j) only.
    #[arg(long, default_value_t = 2019)]
    pub seed: u64,
    /// Only the claims whose id starts with one of these comma-separated
    /// prefixes (e.g. `low-a/,small-psi/det`).
    #[arg(long, value_name = "PREFIXES")]
    pub only: Option<String>,
    /// Short studies (fewer points).
    #[arg(long)]
    pub quick: bool,
    /// Run shard I of K: the jobs j ≡ I (mod K).
    #[arg(long, default_value = "0/1")]
    pub shard: String,
    /// Output file (JSON Lines); an existing one of the same survey and shard is resumed.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `survey merge` / `survey report`.
#[derive(Subcommand, Debug)]
pub enum SurveyAction {
    /// Check that shard files make one complete survey without duplicates, sort and write it.
    Merge {
        /// Shard files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Output: JSON Lines, or Apache Parquet for a `.parquet` name (feature `parquet`).
        #[arg(long)]
        out: PathBuf,
        /// Keep each study's wall time (`seconds`); without it the merged file
        /// depends only on the survey, not on how it was split or run.
        #[arg(long)]
        keep_timings: bool,
    },
    /// Per claim: the verdict fractions, the worst error, the order distribution, and figures.
    Report {
        /// Survey files (merged, or shards of one survey).
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: ReportFormat,
        /// Draw one figure per claim into this directory.
        #[arg(long)]
        figures: Option<PathBuf>,
        /// Figure file format.
        #[arg(long, value_enum, default_value = "svg")]
        figure_format: FigureFormat,
        /// Only the claims whose id starts with one of these
        /// comma-separated prefixes (e.g. `low-a/,small-psi/det`).
        #[arg(long, value_name = "PREFIXES")]
        only: Option<String>,
    },
}

/// Report formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// Plain text.
    Table,
    /// JSON.
    Json,
    /// Markdown table.
    Markdown,
}

/// Runs `survey`.
pub fn run(args: SurveyArgs) -> anyhow::Result<i32> {
    match args.action {
        Some(SurveyAction::Merge { files, out, keep_timings }) => merge(&files, &out, keep_timings),
        Some(SurveyAction::Report { files, format, figures, figure_format, only }) => report(&files, format, figures, figure_format, only),
        None => survey(args.run),
    }
}

fn survey(a: RunArgs) -> anyhow::Result<i32> {
    let swimmers = a.swimmers.ok_or_else(|| anyhow::anyhow!("survey needs --swimmers N and --out FILE (or a subcommand: merge, report)"))?;
    let out = a.out.ok_or_else(|| anyhow::anyhow!("survey needs --out FILE (JSON Lines; rerun with the same arguments to resume)"))?;
    if store::is_parquet(&out) {
        anyhow::bail!(
            "{}: a survey run writes JSON Lines (so that it can resume); write Parquet with `magswim survey merge … --out FILE.parquet`",
            out.display()
        );
    }
    super::args::select_claims(a.only.as_deref())?;
    let spec = SurveySpec::new(swimmers, a.seed, a.only.as_deref(), a.quick)?;
    let shard = Shard::parse(&a.shard)?;
    let claims = spec.claims();
    let (output, resumed) = Output::open(&out, &spec, shard)?;
    let pending: Vec<usize> = shard.jobs(spec.swimmers).filter(|j| !resumed.done.contains(j)).collect();
    let pb = if super::progress::quiet() || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let pb = ProgressBar::new(pending.len() as u64);
        if let Ok(style) = ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} jobs  {per_sec}  eta {eta}") {
            pb.set_style(style);
        }
        pb
    };
    let start = Instant::now();
    // without a terminal (a log file, a batch job): a line a minute at most,
    // after a job ends, with the jobs done and the time left at the rate so far
    let lines = !super::progress::quiet() && !std::io::stderr().is_terminal();
    let last_line = std::sync::Mutex::new(Instant::now());
    let done = std::sync::atomic::AtomicUsize::new(0);
    let result: Result<(), SurveyError> = pending.par_iter().try_for_each(|&j| {
        let rows = run_job(&spec, &claims, j)?;
        output.write_job(&rows)?;
        pb.inc(1);
        let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        if lines && let Ok(mut last) = last_line.lock() {
            if last.elapsed().as_secs_f64() >= PROGRESS_LINE_SECONDS && n < pending.len() {
                *last = Instant::now();
                let secs = start.elapsed().as_secs_f64();
                let left = secs / n as f64 * (pending.len() - n) as f64;
                eprintln!("survey shard {shard}: {n}/{} jobs done in {}, about {} left", pending.len(), minutes(secs), minutes(left));
            }
        }
        Ok(())
    });
    pb.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    let n = done.load(std::sync::atomic::Ordering::Relaxed);
    if let Err(e) = result {
        // one line still, saying what the file holds, for resuming
        anyhow::bail!("{e}; survey shard {shard} stopped after {n} of {} jobs in {} ({} holds them; rerun to resume)", pending.len(), minutes(secs), out.display());
    }
    // the one-line summary, also with --quiet
    let mut resumed_note = String::new();
    if !resumed.done.is_empty() {
        resumed_note = format!(", {} already in {} (skipped)", resumed.done.len(), out.display());
    }
    if resumed.dropped_rows > 0 || resumed.truncated_bytes > 0 {
        resumed_note.push_str(&format!(
            "; dropped {} rows of incomplete jobs and {} bytes of a partial row",
            resumed.dropped_rows, resumed.truncated_bytes
        ));
    }
    eprintln!(
        "survey shard {shard}: {} jobs × {} claims in {} ({:.3} jobs/s on {} threads) into {}{resumed_note}",
        pending.len(),
        claims.len(),
        minutes(secs),
        if secs > 0.0 { pending.len() as f64 / secs } else { 0.0 },
        rayon::current_num_threads(),
        out.display()
    );
    Ok(0)
}

/// Seconds between two progress lines of a survey without a terminal.
const PROGRESS_LINE_SECONDS: f64 = 60.0;

/// "12.3 s", "4 min 5 s", "2 h 3 min".
fn minutes(s: f64) -> String {
    if s < 60.0 {
        format!("{s:.1} s")
    } else if s < 3600.0 {
        format!("{} min {} s", (s / 60.0) as u64, (s % 60.0) as u64)
    } else {
        format!("{} h {} min", (s / 3600.0) as u64, ((s % 3600.0) / 60.0) as u64)
    }
}

fn merge(files: &[PathBuf], out: &std::path::Path, keep_timings: bool) -> anyhow::Result<i32> {
    let paths: Vec<&std::path::Path> = files.iter().map(PathBuf::as_path).collect();
    let (spec, rows) = store::merge(&paths, keep_timings)?;
    store::write(out, &rows)?;
    println!(
        "merged {} rows ({} swimmers × {} claims, seed {}) from {} files into {}",
        rows.len(),
        spec.swimmers,
        spec.claim_ids().len(),
        spec.seed,
        files.len(),
        out.display()
    );
    Ok(0)
}

fn report(files: &[PathBuf], format: ReportFormat, figures: Option<PathBuf>, figure_format: FigureFormat, only: Option<String>) -> anyhow::Result<i32> {
    let paths: Vec<&std::path::Path> = files.iter().map(PathBuf::as_path).collect();
    let (spec, mut rows) = store::load(&paths)?;
    if let Some(p) = &only {
        let prefixes: Vec<&str> = p.split(',').map(str::trim).collect();
        rows.retain(|r| prefixes.iter().any(|q| r.claim.starts_with(q)));
        if rows.is_empty() {
            return Err(SurveyError::NoClaims(p.clone()).into());
        }
    }
    let rep = summary::summarise(&spec, &rows);
    match format {
        ReportFormat::Table => print!("{}", summary::render_table(&rep, super::text::width())),
        ReportFormat::Markdown => print!("{}", summary::render_markdown(&rep)),
        ReportFormat::Json => println!("{}", serde_json::to_string_pretty(&rep)?),
    }
    if let Some(dir) = figures {
        let written = summary::figures(&rows, &rep, &dir, figure_format.render_format())?;
        eprintln!("{} figures in {}", written.len(), dir.display());
    }
    Ok(0)
}
