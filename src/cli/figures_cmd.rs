//! `magswim figures`: the paper's figures (and ours) as SVG or PNG files.

use anyhow::bail;

use magswim::figures as fg;
use magswim::report;

use super::args::{Budget, FigureFormat, SwimmerArg};

/// Arguments of `figures`.
#[derive(clap::Args, Debug)]
#[command(mut_arg("timeout", |a| a.default_value("3600").help(
    "Wall-clock budget in seconds for all integrations of the command; when it runs out, the figure being drawn fails with a timeout error"
)))]
pub struct FiguresArgs {
    /// Output directory.
    #[arg(long, default_value = "figures")]
    pub out: std::path::PathBuf,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// svg or png.
    #[arg(long, value_enum, default_value = "svg")]
    pub format: FigureFormat,
    /// Fewer points per curve (for tests).
    #[arg(long)]
    pub quick: bool,
    /// Draw only the figures whose name starts with one of these
    /// comma-separated prefixes. The names are those of the files:
    /// small-a-comp, small-a-comp-right-continuation, large-a-comp, a-2,
    /// small-psi-comp, psi-pi-4, param-regimes, orbit-families, speed,
    /// convergence-<family> (one per family of claims: convergence-low-a,
    /// convergence-high-a, …).
    #[arg(long, value_name = "PREFIXES")]
    pub only: Option<String>,
    /// The integration budget.
    #[command(flatten)]
    pub budget: Budget,
}

/// The figures, by file name (without extension); `convergence` stands for
/// its one figure per family of claims, `convergence-<family>`.
pub const FIGURES: &[&str] = &[
    "small-a-comp",
    "small-a-comp-right-continuation",
    "large-a-comp",
    "a-2",
    "small-psi-comp",
    "psi-pi-4",
    "param-regimes",
    "orbit-families",
    "speed",
    "convergence",
];

/// Runs `figures`.
pub fn run(args: FiguresArgs) -> anyhow::Result<i32> {
    args.budget.install()?;
    let (out, quick, only) = (args.out.as_path(), args.quick, args.only.as_deref());
    let sw = args.swimmer.load()?;
    let fmt = args.format.render_format();
    let prefixes: Vec<&str> = only.map(|o| o.split(',').map(str::trim).collect()).unwrap_or_default();
    let wanted = |name: &str| prefixes.is_empty() || prefixes.iter().any(|p| name.starts_with(p) || p.starts_with(name));
    for p in &prefixes {
        if !FIGURES.iter().any(|f| f.starts_with(p) || p.starts_with(f)) {
            bail!("no figure name starts with {p:?}{}; the figures are {}", super::args::did_you_mean(p, FIGURES.iter().copied()), FIGURES.join(", "));
        }
    }
    let n = if quick { 6 } else { 40 };
    let samples = if quick { 60 } else { 400 };
    let mut marks = fg::a2_points();
    marks.extend(fg::psi_pi4_points());
    marks.extend(fg::small_psi_points());
    let start = std::time::Instant::now();
    type Job<'a> = (&'static str, Box<dyn Fn() -> anyhow::Result<Vec<fg::Figure>> + 'a>);
    let sw = &sw;
    let marks = &marks;
    let jobs: Vec<Job> = vec![
        ("small-a-comp", Box::new(move || Ok(vec![fg::small_a_comp(sw, n)?]))),
        ("small-a-comp-right-continuation", Box::new(move || Ok(vec![magswim::orbits::branch_figures::small_a_comp_right_figure(sw).map_err(|e| anyhow::anyhow!("{e}"))?]))),
        ("large-a-comp", Box::new(move || Ok(vec![fg::large_a_comp(sw, 100.0, &[0.3, 0.8, 2.3, 2.9], samples)?]))),
        ("a-2", Box::new(move || Ok(vec![fg::magnetic_frame(sw, "a-2", "Moment in the magnetic frame, a = 2 (fig. a=2)", &fg::a2_points(), samples)?]))),
        ("small-psi-comp", Box::new(move || Ok(vec![fg::small_psi_comp(sw, 0.1, &[0.01, 0.05, 0.2, 1.0], samples)?]))),
        ("psi-pi-4", Box::new(move || Ok(vec![fg::magnetic_frame(sw, "psi-pi-4", "Moment in the magnetic frame, ψ = π/4 (fig. psi=pi/4)", &fg::psi_pi4_points(), samples)?]))),
        ("param-regimes", Box::new(move || {
            let (na, np) = if quick { (24, 24) } else { (120, 120) };
            // where the long-time campaign finds stable periodic orbits
            let periodic: Vec<(f64, f64)> = if quick {
                Vec::new()
            } else {
                let spec = magswim::campaign::CampaignSpec { a: vec![0.002, 0.01, 0.05, 0.2, 1.0, 5.0], samples: 6, ..magswim::campaign::CampaignSpec::paper() };
                let rep = magswim::campaign::run(sw, &spec, &|| {})?;
                rep.points.iter().filter(|p| p.periodic > 0).map(|p| (p.a, p.psi)).collect()
            };
            Ok(vec![fg::param_regimes(sw, na, np, marks, &periodic)?])
        })),
        ("orbit-families", Box::new(move || {
            let mut opts = magswim::orbits::branch_figures::FamiliesOptions::default();
            if quick {
                opts.a_levels = vec![0.0159, 0.2, 2.0];
            }
            let tmp = std::env::temp_dir().join(format!("magswim-families-{}.svg", std::process::id()));
            let data = magswim::orbits::branch_figures::families(sw, &tmp, &opts).map_err(|e| anyhow::anyhow!("{e}"))?;
            let _ = std::fs::remove_file(&tmp);
            Ok(vec![magswim::orbits::branch_figures::families_figure(&data)])
        })),
        ("speed", Box::new(move || {
            let a_values: Vec<f64> = (0..if quick { 6 } else { 24 }).map(|k| 0.01 * 10f64.powf(k as f64 * if quick { 0.5 } else { 0.125 })).collect();
            Ok(vec![magswim::stokes::speed::step_out_figure(sw, &a_values, &[0.3, std::f64::consts::FRAC_PI_4, 1.2]).0])
        })),
        ("convergence", Box::new(move || {
            let rep = report::verify(sw, true, &|_| {})?;
            Ok(fg::convergence(&rep.claims))
        })),
    ];
    debug_assert!(jobs.iter().map(|(n, _)| *n).eq(FIGURES.iter().copied()));
    let chosen: Vec<&Job> = jobs.iter().filter(|(name, _)| wanted(name)).collect();
    // the bar counts figures weighted by their usual share of the time, so
    // that its estimate of the time left holds across cheap and costly ones
    let weight = |name: &str| -> u64 {
        match name {
            "param-regimes" | "orbit-families" => 8,
            "small-a-comp" | "small-a-comp-right-continuation" | "convergence" | "speed" => 3,
            _ => 1,
        }
    };
    let total: u64 = chosen.iter().map(|(name, _)| weight(name)).sum();
    let count = chosen.len();
    let pb = super::progress::fraction("the figures");
    let mut done = 0;
    let mut made = Vec::new();
    for (k, (name, job)) in chosen.into_iter().enumerate() {
        pb.set_message(format!("drawing {name} ({k} of {count} done)"));
        let t = std::time::Instant::now();
        for fig in job()? {
            if !wanted(&fig.name) {
                continue;
            }
            made.push(fg::render(&fig, out, fmt).map_err(|e| anyhow::anyhow!(e))?);
        }
        pb.suspend(|| eprintln!("{name}: {:.1} s", t.elapsed().as_secs_f64()));
        done += weight(name);
        pb.set_position(1000 * done / total.max(1));
    }
    pb.finish_and_clear();
    if made.is_empty() {
        bail!("no figure name starts with {:?}; the figures are {}", only.unwrap_or(""), FIGURES.join(", "));
    }
    for p in &made {
        println!("{}", p.display());
    }
    eprintln!("{} figures in {:.1} s", made.len(), start.elapsed().as_secs_f64());
    Ok(0)
}
