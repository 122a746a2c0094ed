//! `magswim verify`: every claim's convergence study, the verification
//! report.

use serde_json::json;

use magswim::claims::engine::Verdict;
use magswim::report;

use super::args::{Budget, SwimmerArg, VerifyFormat as Format};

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
    /// Only the claims whose id starts with one of these comma-separated
    /// prefixes (e.g. `low-a/,small-psi/det`).
    #[arg(long, value_name = "PREFIXES")]
    pub only: Option<String>,
    /// Also print the power of every study: the smallest relative change
    /// of each prediction, and the sign flips of its components, that the
    /// same measurements refute (JSON always carries it as `power`).
    #[arg(long)]
    pub power: bool,
    /// Prove the period claims at the points that decide them: the
    /// period enclosed by a validated integration (`prove-orbit`) in f64
    /// balls, hence the printed formula's relative error, shown as
    /// `proved` / `refuted (proved)` against the bound of section 6.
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
    let claims = super::args::select_claims(only.as_deref())?;
    // the bar weighs each claim by its expected cost and names the claims
    // being studied (up to one per thread)
    let items: Vec<(String, f64)> = claims.iter().map(|c| (c.info().id.to_string(), super::costs::expected_seconds(c.info().id, quick))).collect();
    let pb = super::progress::CostBar::new(&items, "claims", Some("the exact proofs of the identities".into()));
    let mut rep = report::verify_claims(&sw, quick, &claims, &|event| match event {
        report::Progress::Started(id) => pb.start(id),
        report::Progress::Finished(id) => pb.finish(id),
    })?;
    pb.finish_and_clear();
    if certify {
        let pb = super::progress::spinner("validated period enclosures".to_string());
        magswim::validated::certify_results(&sw, &mut rep.claims, 53);
        pb.finish_and_clear();
    }
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "swimmer": rep.swimmer, "quick": rep.quick, "claims": rep.claims, "seconds": rep.seconds }))?),
        Format::Markdown => print!("{}", report::render_markdown(&rep)),
        Format::Table => print!("{}", report::render_table(&rep)),
    }
    if power && !matches!(format, Format::Json) {
        print!("{}", report::render_power(&rep));
    }
    Ok(if strict && rep.count(Verdict::Refuted) > 0 { 1 } else { 0 })
}
