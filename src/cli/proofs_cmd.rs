//! `magswim prove` and `magswim errata`.

use anyhow::{Context, bail};

use magswim::claims::engine::Verdict;
use magswim::proofs::{self, errata};
use magswim::report;
use magswim::swimmer::{Swimmer, file};

use super::{ErrataFormat, Format};

pub fn prove(prefix: &str, format: Format) -> anyhow::Result<i32> {
    let start = std::time::Instant::now();
    let results = proofs::prove(prefix);
    if results.is_empty() {
        bail!("no proof step for a claim id starting with {prefix:?}; `magswim prove` lists them all");
    }
    let seconds = start.elapsed().as_secs_f64();
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&serde_json::json!({ "steps": results, "seconds": seconds }))?),
        Format::Table | Format::Markdown => {
            let w = results.iter().map(|r| r.claim.chars().count()).max().unwrap_or(5).max(5);
            println!("{:<w$} {:<9} {:>7} {:>6} {:>7}  statement", "claim", "verdict", "terms", "degree", "time/s");
            println!("{}", "-".repeat(w + 42));
            for r in &results {
                println!("{:<w$} {:<9} {:>7} {:>6} {:>7.2}  {}", r.claim, r.verdict.name(), r.max_terms, r.max_degree, r.seconds, r.statement);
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

fn load(name: &str) -> anyhow::Result<Swimmer> {
    Ok(file::resolve(name)?)
}

pub fn errata(format: ErrataFormat, swimmer: &str, quick: bool, out: Option<&std::path::Path>) -> anyhow::Result<i32> {
    let sw = load(swimmer)?;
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
