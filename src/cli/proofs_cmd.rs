//! `magswim prove` and `magswim errata`.

use anyhow::{Context, bail};

use magswim::claims::engine::Verdict;
use magswim::proofs::{self, errata};
use magswim::report;

use super::args::{Format, SwimmerArg};

/// Arguments of `prove`.
#[derive(clap::Args, Debug)]
pub struct ProveArgs {
    /// Only the steps whose claim id starts with this.
    pub claim: Option<String>,
    /// Output format (table or json).
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Errata format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ErrataFormat {
    /// Markdown (the text of docs/errata.md).
    Markdown,
    /// JSON.
    Json,
}

/// Arguments of `errata`.
#[derive(clap::Args, Debug)]
pub struct ErrataArgs {
    /// markdown or json.
    #[arg(long, value_enum, default_value = "markdown")]
    pub format: ErrataFormat,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Short studies (fewer points).
    #[arg(long)]
    pub quick: bool,
    /// Write to this file instead of stdout.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

/// Runs `prove`.
pub fn prove(args: ProveArgs) -> anyhow::Result<i32> {
    let (prefix, format) = (args.claim.as_deref().unwrap_or(""), args.format);
    let start = std::time::Instant::now();
    let results = proofs::prove(prefix);
    if results.is_empty() {
        let names = proofs::STEPS.iter().map(|s| s.claim);
        bail!("no proof step for a claim id starting with {prefix:?}{}; `magswim prove` lists them all", super::args::did_you_mean(prefix, names));
    }
    let seconds = start.elapsed().as_secs_f64();
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&serde_json::json!({ "steps": results, "seconds": seconds }))?),
        Format::Table => {
            let w = results.iter().map(|r| r.claim.chars().count()).max().unwrap_or(5).max(5);
            println!("{:<w$} {:<9} {:>7} {:>6} {:>7}  statement", "claim", "verdict", "terms", "degree", "time/s");
            println!("{}", "-".repeat(w + 42));
            for r in &results {
                println!("{:<w$} {:<9} {:>7} {:>6} {:>7.2}  {}", r.claim, r.verdict.name(), r.max_terms, r.max_degree, r.seconds, r.statement);
                if !r.evaluates.is_empty() {
                    println!("{:w$}   evaluates: {}", "", r.evaluates.join(", "));
                }
                println!("{:w$}   hypotheses: {}", "", r.hypotheses.join("; "));
                if let Some(x) = &r.remainder {
                    println!("{:w$}   remainder: {x}", "");
                }
                if let Some(x) = &r.counterexample {
                    println!("{:w$}   at {x}", "");
                }
                if let Some(x) = &r.failure {
                    println!("{:w$}   not completed: {x}", "");
                }
            }
            let n = |v: Verdict| results.iter().filter(|r| r.verdict == v).count();
            println!(
                "\n{} proved, {} refuted, {} inconclusive, in {seconds:.2} s (sum of the steps {:.2} s)",
                n(Verdict::Proved),
                n(Verdict::Refuted),
                n(Verdict::Inconclusive),
                results.iter().map(|r| r.seconds).sum::<f64>()
            );
        }
    }
    Ok(0)
}

/// Runs `errata`.
pub fn errata(args: ErrataArgs) -> anyhow::Result<i32> {
    let (format, quick, out) = (args.format, args.quick, args.out.as_deref());
    let sw = args.swimmer.load()?;
    let rep = report::verify(&sw, quick, &|_| {})?;
    let items = errata::errata(&rep);
    let text = match format {
        ErrataFormat::Markdown => errata::render_markdown(&rep, &items),
        ErrataFormat::Json => serde_json::to_string_pretty(&items)? + "\n",
    };
    match out {
        Some(p) => std::fs::write(p, text).with_context(|| format!("cannot write {}", p.display()))?,
        None => print!("{text}"),
    }
    Ok(0)
}
