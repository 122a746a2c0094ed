//! `magswim swimmer`: `show`, `list`, `compare` (the drag matrix computed
//! from a swimmer's `[geometry]` against the one it gives), and `new`
//! (in `swimmer_new_cmd`).

use anyhow::{Context, bail};
use clap::Subcommand;
use serde_json::json;

use magswim::stokes::{self, Shape};
use magswim::swimmer::{MatrixKind, file};

use super::args::{Format, SwimmerArg};
use super::swimmer_new_cmd;

/// Arguments of `swimmer`.
#[derive(clap::Args, Debug)]
pub struct SwimmerArgs {
    #[command(subcommand)]
    pub action: SwimmerCmd,
}

#[derive(Subcommand, Debug)]
pub enum SwimmerCmd {
    /// σ₁, σ₂, ι, ζ, the β and η frames, A and det A.
    Show(ShowArgs),
    /// The shipped swimmers.
    List,
    /// Write a validated swimmer file from a plain 6×6 matrix, or from a shape
    /// (drag matrix computed by the Stokes solver), and a moment.
    New(swimmer_new_cmd::NewArgs),
    /// Compare the drag matrix computed from a swimmer's [geometry] with the one it gives.
    Compare(CompareArgs),
    /// The swimmer of job J of a survey of seed S, as a swimmer file: the
    /// exact swimmer the survey studied (its matrix in the body frame of the
    /// survey, so the same start and the same numbers).
    Random(RandomArgs),
}

/// Arguments of `swimmer random`.
#[derive(clap::Args, Debug)]
pub struct RandomArgs {
    /// Seed of the survey (`survey --seed`).
    #[arg(long, default_value_t = 2019)]
    pub seed: u64,
    /// The job J (0 … N − 1) of the survey.
    #[arg(long)]
    pub index: usize,
    /// Write to this file (else stdout).
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

/// Arguments of `swimmer show`.
#[derive(clap::Args, Debug)]
pub struct ShowArgs {
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// The swimmer as a positional argument (a shipped name or a file path,
    /// as `--swimmer` takes it): `magswim swimmer show my-swimmer.toml`.
    #[arg(value_name = "SWIMMER_OR_FILE", conflicts_with = "swimmer")]
    pub positional: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// `swimmer compare`: the drag matrix computed from the `[geometry]` of a
/// swimmer file against the one the file gives.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// Number of Stokeslets (default: the shape's default).
    #[arg(long)]
    pub points: Option<usize>,
    /// Source depth λ.
    #[arg(long)]
    pub depth: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

/// Runs `swimmer …`.
pub fn run(args: SwimmerArgs) -> anyhow::Result<i32> {
    match args.action {
        SwimmerCmd::New(args) => swimmer_new_cmd::run(args),
        SwimmerCmd::Compare(args) => compare(args),
        SwimmerCmd::List => list(),
        SwimmerCmd::Show(args) => show(args),
        SwimmerCmd::Random(args) => random(args),
    }
}

fn random(args: RandomArgs) -> anyhow::Result<i32> {
    let sw = magswim::survey::swimmer(args.seed, args.index)?;
    let text = file::to_toml(&sw);
    match &args.out {
        Some(path) => {
            std::fs::write(path, &text).with_context(|| format!("cannot write {}", path.display()))?;
            eprintln!("swimmer {} of the survey of seed {} written to {}", args.index, args.seed, path.display());
        }
        None => print!("{text}"),
    }
    Ok(0)
}

fn list() -> anyhow::Result<i32> {
    let mut rows = Vec::new();
    for n in file::shipped_names() {
        let s = file::shipped(n)?;
        rows.push((n.to_string(), s.description.clone()));
    }
    print!("{}", super::text::two_columns(&rows, super::text::width()));
    Ok(0)
}

fn vec3_json(v: &magswim::linalg::Vec3<f64>) -> serde_json::Value {
    json!(v.0)
}

fn show(args: ShowArgs) -> anyhow::Result<i32> {
    let s = match &args.positional {
        Some(name) => SwimmerArg { name: name.clone() }.load()?,
        None => args.swimmer.load()?,
    };
    let d = &s.d;
    let a = d.a_matrix.to_f64();
    let det_a = d.a_matrix.det();
    match args.format {
        Format::Json => {
            let v = json!({
                "name": s.name,
                "sigma1": d.sigma1,
                "sigma2": d.sigma2,
                "iota": d.iota,
                "zeta": d.zeta,
                "beta": [vec3_json(&d.beta[0]), vec3_json(&d.beta[1]), vec3_json(&d.beta[2])],
                "eta": [vec3_json(&d.eta[0]), vec3_json(&d.eta[1]), vec3_json(&d.eta[2])],
                "A": a,
                "det_A": det_a,
                "M22": d.m22.to_f64(),
                "P": d.p.to_f64(),
                "moment": d.moment.0,
                "moment_norm_as_given": s.moment_norm,
                "asymmetry_of_given_matrix": s.asymmetry,
            });
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("swimmer {}", s.name);
            if !s.description.is_empty() {
                println!("  {}", s.description);
            }
            // ten decimals, or ten significant digits for numbers below 10⁻³
            let g = |x: f64| if x != 0.0 && x.abs() < 1e-3 { format!("{x:.9e}") } else { format!("{x:.10}") };
            println!("  σ₁ = {}   σ₂ = {}", g(d.sigma1), g(d.sigma2));
            println!("  ι  = {:.10}   ζ  = {:.10}   (π/2 − ι = {:.6}, π/2 + ι = {:.6})", d.iota, d.zeta, std::f64::consts::FRAC_PI_2 - d.iota, std::f64::consts::FRAC_PI_2 + d.iota);
            for (n, v) in [("β₀", &d.beta[0]), ("β₁", &d.beta[1]), ("β₂", &d.beta[2]), ("η₀", &d.eta[0]), ("η₁", &d.eta[1]), ("η₂", &d.eta[2])] {
                println!("  {n} = [{:+.10}, {:+.10}, {:+.10}]", v.0[0], v.0[1], v.0[2]);
            }
            println!("  A  = [[{}, {}], [{}, {}]]   det A = {}", g(a[0][0]), g(a[0][1]), g(a[1][0]), g(a[1][1]), g(det_a));
            println!("  ‖m‖ as given = {}, asymmetry of the given matrix = {:.2e}", g(s.moment_norm), s.asymmetry);
        }
    }
    Ok(0)
}

/// One entry of a comparison.
#[derive(serde::Serialize)]
struct Entry {
    row: usize,
    col: usize,
    given: f64,
    computed: f64,
    relative_error: Option<f64>,
}

/// `magswim swimmer compare`.
fn compare(args: CompareArgs) -> anyhow::Result<i32> {
    let sw = args.swimmer.load()?;
    let g = sw.geometry.as_ref().with_context(|| format!("swimmer `{}` has no [geometry] table to compute from", sw.name))?;
    if sw.kind != MatrixKind::Drag {
        bail!("swimmer `{}` gives a [{}] matrix; compare needs a [drag] matrix", sw.name, sw.kind.table());
    }
    let shape = Shape::from_geometry(g)?;
    let pb = super::progress::spinner(format!("drag matrix of the {} of `{}` by the method of fundamental solutions", shape.name(), sw.name));
    let r = stokes::resistance(&shape, args.points, args.depth)?;
    pb.finish_and_clear();
    let threshold = magswim::tolerances::DRAG_COMPARE_THRESHOLD;
    let mut entries = Vec::new();
    let mut worst: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            let given = sw.matrix[i][j].value;
            let computed = r.d[i][j];
            let rel = (given.abs() > threshold).then(|| (computed - given).abs() / given.abs());
            if let Some(e) = rel {
                worst = worst.max(e);
            }
            entries.push(Entry { row: i + 1, col: j + 1, given, computed, relative_error: rel });
        }
    }
    match args.format {
        Format::Json => {
            let v = json!({
                "swimmer": sw.name,
                "points": r.points,
                "collocation_points": r.collocation_points,
                "discretisation": r.discretisation,
                "reference_point": r.reference_point,
                "computed": r.d,
                "entries": entries,
                "threshold": threshold,
                "max_relative_error": worst,
                "error_estimate_max_entry_asymmetry": r.max_entry_asymmetry,
                "relative_asymmetry": r.asymmetry,
                "seconds": r.seconds,
            });
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("swimmer {}: drag matrix computed from [geometry] vs given", sw.name);
            println!("  {}", r.discretisation);
            println!("  reference point ({:.6}, {:.6}, {:.6})", r.reference_point[0], r.reference_point[1], r.reference_point[2]);
            println!("  entry     given      computed    rel. error");
            for e in &entries {
                let rel = e.relative_error.map(|x| format!("{:9.2e}", x)).unwrap_or_else(|| "        –".into());
                println!("  D{}{}  {:>10.4}  {:>12.6}  {rel}", e.row, e.col, e.given, e.computed);
            }
            println!("  largest relative error over the entries with |D_ij| > {threshold}: {worst:.3e}");
            println!(
                "  error estimate of the computation: max |D_ij − D_ji| = {:.2e} (‖D − Dᵀ‖/‖D‖ = {:.2e})",
                r.max_entry_asymmetry, r.asymmetry
            );
            println!(
                "  {:.1} s (assembly {:.1}, factorisation {:.1}, solve {:.1}), {} Stokeslets, {} collocation points",
                r.seconds.total(),
                r.seconds.assemble,
                r.seconds.factor,
                r.seconds.solve,
                r.points,
                r.collocation_points
            );
        }
    }
    Ok(0)
}
