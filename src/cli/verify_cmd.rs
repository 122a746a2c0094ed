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
    /// For the claims whose measurement uses the formula (integrates,
    /// subtracts, starts from or weights by it): re-run the quick study with
    /// each such use changed by ±1 % and, for a formula, its sign flipped; a
    /// changed formula must be refuted and a changed weight must leave the
    /// verdict (JSON `power.rerun`; printed with `--power`). Minutes on the
    /// guiding system.
    #[arg(long)]
    pub rerun_power: bool,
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
    let VerifyArgs { swimmer, format, quick, strict, only, power, rerun_power, certify, .. } = args;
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
    if rerun_power {
        let pb = super::progress::spinner("re-running the studies whose measurement uses the formula".to_string());
        magswim::claims::rerun::attach_rerun_power(&sw, &claims, &mut rep.claims, quick)?;
        pb.finish_and_clear();
    }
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
