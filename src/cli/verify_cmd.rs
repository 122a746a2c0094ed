//! `magswim verify`: every claim's convergence study, the verification
//! report.

use anyhow::bail;
use serde_json::json;

use magswim::claims::engine::Verdict;
use magswim::claims::registry;
use magswim::report;

use super::args::{Budget, Format, SwimmerArg};

/// Arguments of `verify`.
#[derive(clap::Args, Debug)]
#[command(mut_arg("timeout", |a| a.default_value("3600").help(
    "Wall-clock budget in seconds for all integrations of the command; when it runs out, the remaining points are `inconclusive` (timeout)"
)))]
pub struct VerifyArgs {
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
    /// Short studies (fewer points).
    #[arg(long)]
    pub quick: bool,
    /// Exit with status 1 when a claim is refuted.
    #[arg(long)]
    pub strict: bool,
    /// Only the claims whose id starts with this.
    #[arg(long)]
    pub only: Option<String>,
    /// Also print the power of every study: the smallest relative change
    /// of each prediction, and the sign flips of its components, that the
    /// same measurements refute (JSON always carries it as `power`).
    #[arg(long)]
    pub power: bool,
    /// Certify the verdicts: the period claims proved at cheap deciding
    /// points (a validated integration, `prove-orbit`, in f64 balls on the
    /// model enclosed from the file's decimals; the bound of section 6
    /// `proved` / `refuted (proved)`), and each refuted claim with its exact
    /// counterexample or a validated certificate at a refuting point
    /// (`certificate.proved` in JSON).
    #[arg(long)]
    pub certify: bool,
    /// The integration budget.
    #[command(flatten)]
    pub budget: Budget,
}

/// Runs `verify`.
pub fn run(args: VerifyArgs) -> anyhow::Result<i32> {
    args.budget.install()?;
    let VerifyArgs { swimmer, format, quick, strict, only, power, certify, .. } = args;
    let sw = swimmer.load()?;
    let mut claims = registry::all();
    if let Some(prefix) = only {
        claims.retain(|c| c.info().id.starts_with(&prefix));
        if claims.is_empty() {
            bail!("no claim id starts with {prefix:?}; `magswim claims` lists them");
        }
    }
    // the bar names the claims being studied (up to one per thread)
    let pb = super::progress::bar(claims.len() as u64, "claims");
    let running = std::sync::Mutex::new(Vec::<String>::new());
    let mut rep = report::verify_claims(&sw, quick, &claims, &|event| {
        let Ok(mut run) = running.lock() else { return };
        match event {
            report::Progress::Started(id) => run.push(id.to_string()),
            report::Progress::Finished(id) => {
                run.retain(|r| r != id);
                pb.inc(1);
            }
        }
        pb.set_message(run.join(", "));
    })?;
    pb.finish_and_clear();
    let mut certify_seconds = None;
    if certify {
        let pb = super::progress::spinner("certificates".to_string());
        let t = std::time::Instant::now();
        let cpu = magswim::validated::certify::process_cpu_seconds();
        magswim::validated::certify_results(&sw, &mut rep.claims, 53);
        certify_seconds = Some((t.elapsed().as_secs_f64(), magswim::validated::certify::process_cpu_seconds() - cpu));
        pb.finish_and_clear();
    }
    match format {
        Format::Json => {
            let mut v = json!({ "swimmer": rep.swimmer, "quick": rep.quick, "claims": rep.claims, "seconds": rep.seconds });
            if let Some((wall, cpu)) = certify_seconds {
                v["certify_seconds"] = json!(wall);
                v["certify_cpu_seconds"] = json!(cpu);
            }
            println!("{}", serde_json::to_string_pretty(&v)?)
        }
        Format::Markdown => print!("{}", report::render_markdown(&rep)),
        Format::Table => print!("{}", report::render_table(&rep)),
    }
    if power && !matches!(format, Format::Json) {
        print!("{}", report::render_power(&rep));
    }
    Ok(if strict && rep.count(Verdict::Refuted) + rep.count(Verdict::Contradiction) > 0 { 1 } else { 0 })
}
