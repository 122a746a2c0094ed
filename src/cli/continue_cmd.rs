//! `magswim continue`: a branch of periodic orbits in ψ (at fixed a) or in
//! a (at fixed ψ).

use std::fmt::Write as _;
use std::io::Write as _;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use serde_json::json;

use magswim::orbits::branch::{BranchSpec, Row, SpecialRow, StartFrom, continue_swimmer_observed};

use super::args::{ParamText, SwimmerArg, Timeout};

/// Output format of `continue`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum OrbitFormat {
    /// Human-readable table.
    Table,
    /// JSON: {"points": [...], "special_points": [...]}.
    Json,
    /// CSV, one branch point per line.
    Csv,
}

/// Where the first cycle comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StartArg {
    /// Direct integration from Q(0) = I (the period finder).
    Direct,
    /// Section 3's low-a formula (needs ψ outside [π/2 − ι, π/2 + ι]).
    Formula,
}

/// Arguments of `continue`: `--a A --psi-from X --psi-to Y`, or
/// `--psi P --a-from A0 --a-to A1`.
#[derive(Args, Debug)]
#[command(mut_arg("timeout", |a| a.default_value("3600").help("Wall-clock budget in seconds for all integrations of the branch")))]
pub struct ContinueArgs {
    /// The wall-clock budget of all integrations of the branch.
    #[command(flatten)]
    pub timeout: Timeout,
    /// Mason number of a ψ-branch.
    #[arg(long)]
    pub a: Option<ParamText>,
    /// First ψ of a ψ-branch (radians).
    #[arg(long)]
    pub psi_from: Option<ParamText>,
    /// Last ψ of a ψ-branch.
    #[arg(long)]
    pub psi_to: Option<ParamText>,
    /// Cone angle of an a-branch.
    #[arg(long)]
    pub psi: Option<ParamText>,
    /// First a of an a-branch.
    #[arg(long)]
    pub a_from: Option<ParamText>,
    /// Last a of an a-branch.
    #[arg(long)]
    pub a_to: Option<ParamText>,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// The first cycle.
    #[arg(long, value_enum, default_value = "direct")]
    pub start: StartArg,
    /// DOP853 tolerance of the flow and its variational equations.
    #[arg(long, default_value_t = 1e-12)]
    pub tol: f64,
    /// Most branch points.
    #[arg(long, default_value_t = 2000)]
    pub max_points: usize,
    /// Stop when the period passes this (approach of the regime boundary).
    #[arg(long)]
    pub max_period: Option<f64>,
    /// Largest continuation step (weighted arclength).
    #[arg(long)]
    pub h_max: Option<f64>,
    /// Do not locate special points by bisection.
    #[arg(long)]
    pub no_locate: bool,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: OrbitFormat,
}

/// Runs `continue`.
pub fn run(args: ContinueArgs) -> anyhow::Result<i32> {
    let number = |p: &Option<ParamText>| p.as_ref().map(ParamText::to_f64).transpose();
    let given = (number(&args.a)?, number(&args.psi_from)?, number(&args.psi_to)?, number(&args.psi)?, number(&args.a_from)?, number(&args.a_to)?);
    args.timeout.install()?;
    let sw = args.swimmer.load()?;
    let mut spec = match given {
        (Some(a), Some(p0), Some(p1), None, None, None) => BranchSpec::psi(a, p0, p1),
        (None, None, None, Some(psi), Some(a0), Some(a1)) => BranchSpec::a(psi, a0, a1),
        _ => bail!("give either --a A --psi-from X --psi-to Y (a ψ-branch) or --psi P --a-from A0 --a-to A1 (an a-branch)"),
    };
    spec.start = match args.start {
        StartArg::Direct => StartFrom::Direct,
        StartArg::Formula => StartFrom::LowAFormula,
    };
    spec.tol = args.tol;
    spec.options.max_points = args.max_points.max(1);
    if let Some(t) = args.max_period {
        spec.options.max_period = t;
    }
    if let Some(h) = args.h_max {
        if h.is_nan() || h <= 0.0 {
            bail!("--h-max {h} must be positive");
        }
        spec.options.h_max = h;
        spec.options.h_init = spec.options.h_init.min(h);
    }
    spec.options.locate = !args.no_locate;
    // progress: the share of the parameter range covered (in ln a for an
    // a-branch), the current point and its period
    let is_psi = spec.param == magswim::orbits::SwimmerParam::Psi;
    let (p_from, p_to) = if is_psi { (spec.psi, spec.end) } else { (spec.a.ln(), spec.end.ln()) };
    let pb = super::progress::fraction(if is_psi { "the ψ range" } else { "the a range (log scale)" });
    let count = std::sync::atomic::AtomicUsize::new(0);
    let b = continue_swimmer_observed(&sw, &spec, &|pt| {
        let n = count.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        let p = pt.cycle.param;
        let share = if p_to != p_from { ((p - p_from) / (p_to - p_from)).clamp(0.0, 1.0) } else { 1.0 };
        pb.set_position((1000.0 * share) as u64);
        let at = if is_psi { format!("ψ = {p:.6}") } else { format!("a = {:.6}", p.exp()) };
        pb.set_message(format!("point {n}: {at}, T = {:.4}", pt.cycle.period));
    })
    .context("continuation failed")?;
    pb.finish_and_clear();
    let rows = b.rows();
    let special = b.special_rows();
    let param = if spec.param == magswim::orbits::SwimmerParam::Psi { "psi" } else { "a" };
    let mut out = String::new();
    match args.format {
        OrbitFormat::Json => {
            let v = json!({
                "swimmer": sw.name,
                "parameter": param,
                "points": rows,
                "special_points": special,
                "termination": b.branch.termination,
                "termination_text": b.termination_text(),
                "max_closure_residual": b.branch.max_closure(),
                "max_trivial_deviation": b.branch.max_trivial_deviation(),
                "seconds": b.seconds,
            });
            writeln!(out, "{}", serde_json::to_string_pretty(&v)?)?;
        }
        OrbitFormat::Csv => {
            writeln!(
                out,
                "psi,a,period,mu1_re,mu1_im,mu2_re,mu2_im,mu3_re,mu3_im,ln_abs_mu2,ln_abs_mu3,stable,resolved,closure,trivial_deviation,lift,segments,labels"
            )?;
            for r in &rows {
                let m = |k: usize| r.multipliers.get(k).copied().unwrap_or([f64::NAN; 2]);
                let l = |k: usize| r.ln_moduli.get(k).copied().unwrap_or(f64::NAN);
                writeln!(
                    out,
                    "{:.17e},{:.17e},{:.17e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{},{:e},{:e},{},{},{}",
                    r.psi,
                    r.a,
                    r.period,
                    m(0)[0],
                    m(0)[1],
                    m(1)[0],
                    m(1)[1],
                    m(2)[0],
                    m(2)[1],
                    l(1),
                    l(2),
                    r.stable,
                    r.resolved,
                    r.closure,
                    r.trivial_deviation,
                    r.lift,
                    r.segments,
                    r.labels.join(" ")
                )?;
            }
        }
        OrbitFormat::Table => table(&mut out, &sw.name, param, &rows, &special, &b.termination_text(), b.seconds)?,
    }
    // a closed pipe (`| head`) ends the output quietly
    match std::io::stdout().lock().write_all(out.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(0),
    }
}

fn mult(m: [f64; 2], ln: f64, resolved: bool) -> String {
    let approx = if resolved { "" } else { "~" };
    if m[1].abs() > 0.0 {
        format!("{approx}{:.4e}∠{:+.4}", (m[0] * m[0] + m[1] * m[1]).sqrt(), m[1].atan2(m[0]))
    } else if m[0] == 0.0 && ln.is_finite() {
        format!("{approx}e^{ln:.2}")
    } else {
        format!("{approx}{:+.4e}", m[0])
    }
}

fn table(out: &mut String, name: &str, param: &str, rows: &[Row], special: &[SpecialRow], term: &str, secs: f64) -> std::fmt::Result {
    writeln!(out, "branch of cycles of {name}, continued in {param}: {} points, {term} ({secs:.2} s)", rows.len())?;
    writeln!(
        out,
        "{:>12} {:>10} {:>16} {:>14} {:>14} {:>9} {:>9} {:>4} {:>4} {:>6}  special",
        "psi", "a", "period", "mu2", "mu3", "closure", "|mu1-1|", "lift", "segs", "stable"
    )?;
    for r in rows {
        let mu = |k: usize| {
            r.multipliers.get(k).map(|m| mult(*m, r.ln_moduli.get(k).copied().unwrap_or(f64::NAN), r.resolved)).unwrap_or_default()
        };
        writeln!(
            out,
            "{:>12.8} {:>10.6} {:>16.8} {:>14} {:>14} {:>9.1e} {:>9.1e} {:>4} {:>4} {:>6}  {}",
            r.psi,
            r.a,
            r.period,
            mu(1),
            mu(2),
            r.closure,
            r.trivial_deviation,
            r.lift,
            r.segments,
            if r.stable { "yes" } else { "no" },
            r.labels.join(" ")
        )?;
    }
    if special.is_empty() {
        writeln!(out, "no special points")?;
    }
    for s in special {
        writeln!(
            out,
            "{:<4} psi = {:.10}  a = {:.8}  period = {:.8}{}  multipliers {}",
            s.label,
            s.psi,
            s.a,
            s.period,
            if s.located { "" } else { "  (not located: bracket only)" },
            s.multipliers.iter().map(|m| format!("({:.6}{:+.6}i)", m[0], m[1])).collect::<Vec<_>>().join(" ")
        )?;
    }
    Ok(())
}
