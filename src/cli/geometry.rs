//! Commands that compute from a body's shape: `swimmer new
//! --helix/--sphere/--ellipsoid` (the shape half of `swimmers_new`), `swimmer compare`
//! (computed vs given drag matrix) and `speed` (the swimming speed).

use std::path::PathBuf;

use anyhow::{Context, bail};
use serde_json::json;

use magswim::stokes::speed::{self, Speed};
use magswim::stokes::{self, Ellipsoid, Helix, Shape};
use magswim::swimmer::{MatrixKind, Swimmer, file};

use super::swimmers_new::NewArgs;

use super::Format;

/// `swimmer compare`: the drag matrix computed from the `[geometry]` of a
/// swimmer file against the one the file gives.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// Shipped swimmer name or path.
    #[arg(long, default_value = "paper-helix")]
    pub swimmer: String,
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

/// `speed`: the mean swimming velocity at (a, ψ), or the step-out figure.
#[derive(clap::Args, Debug)]
pub struct SpeedArgs {
    /// Wall-clock budget in seconds for all integrations of the command.
    #[arg(long, allow_hyphen_values = true, default_value_t = 600.0)]
    pub timeout: f64,
    /// Mason number a > 0 (required without --figure).
    #[arg(long)]
    pub a: Option<f64>,
    /// Cone angle ψ ∈ (0, π) (required without --figure).
    #[arg(long)]
    pub psi: Option<f64>,
    /// Shipped swimmer name or path (needs a 6×6 drag or mobility matrix).
    #[arg(long, default_value = "paper-helix")]
    pub swimmer: String,
    /// Draw the step-out curves (mean speed along e₃ against a for several ψ)
    /// to this file (SVG; PNG when it ends in .png).
    #[arg(long)]
    pub figure: Option<PathBuf>,
    /// Largest a of the figure.
    #[arg(long, default_value_t = 0.5)]
    pub a_max: f64,
    /// Number of values of a in the figure.
    #[arg(long, default_value_t = 40)]
    pub a_points: usize,
    /// Values of ψ of the figure, comma-separated (radians).
    #[arg(long, default_value = "0.3927,0.7854,1.1781")]
    pub psis: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

fn numbers(text: &str, what: &str) -> anyhow::Result<Vec<f64>> {
    text.split(',')
        .map(|t| {
            let t = t.trim();
            t.parse::<f64>().ok().filter(|v| v.is_finite()).with_context(|| format!("{what}: `{t}` is not a finite number"))
        })
        .collect()
}

/// `r=…,pitch=…,length=…,rod-radius=…` (also `radius`, `p`, `L`, `rho`, `rod_radius`).
pub fn parse_helix(text: &str) -> anyhow::Result<Helix> {
    let (mut r, mut p, mut l, mut rho) = (None, None, None, None);
    for part in text.split(',') {
        let (k, v) = part.split_once('=').with_context(|| format!("--helix: `{part}` is not key=value (keys r, pitch, length, rod-radius)"))?;
        let v: f64 = v.trim().parse().ok().filter(|x: &f64| x.is_finite()).with_context(|| format!("--helix: `{}` is not a finite number", v.trim()))?;
        let slot = match k.trim() {
            "r" | "radius" => &mut r,
            "pitch" | "p" => &mut p,
            "length" | "L" => &mut l,
            "rod-radius" | "rod_radius" | "rho" => &mut rho,
            other => bail!("--helix: unknown key `{other}` (keys: r, pitch, length, rod-radius)"),
        };
        if slot.replace(v).is_some() {
            bail!("--helix: `{}` given twice", k.trim());
        }
    }
    let need = |v: Option<f64>, k: &str| v.with_context(|| format!("--helix: `{k}=` is missing (give r, pitch, length, rod-radius)"));
    Ok(Helix::new(need(r, "r")?, need(p, "pitch")?, need(l, "length")?, need(rho, "rod-radius")?)?)
}

fn shape_of(args: &NewArgs) -> anyhow::Result<Option<Shape>> {
    match (&args.helix, &args.sphere, &args.ellipsoid) {
        (None, None, None) => Ok(None),
        (Some(h), None, None) => Ok(Some(Shape::Helix(parse_helix(h)?))),
        (None, Some(s), None) => {
            let r = numbers(s, "--sphere")?;
            if r.len() != 1 {
                bail!("--sphere takes one radius");
            }
            Ok(Some(Shape::Ellipsoid(Ellipsoid::new([r[0]; 3])?)))
        }
        (None, None, Some(e)) => {
            let a = numbers(e, "--ellipsoid")?;
            if a.len() != 3 {
                bail!("--ellipsoid takes three semi-axes A1,A2,A3");
            }
            Ok(Some(Shape::Ellipsoid(Ellipsoid::new([a[0], a[1], a[2]])?)))
        }
        _ => bail!("give exactly one shape: --helix r=…,pitch=…,length=…,rod-radius=…, --sphere R or --ellipsoid A1,A2,A3"),
    }
}

fn default_name(shape: &Shape) -> String {
    match shape {
        Shape::Helix(h) => format!("helix-r{}-p{}-L{}-rho{}", h.radius, h.pitch, h.length, h.rod_radius),
        Shape::Ellipsoid(e) => format!("ellipsoid-{}-{}-{}", e.semi_axes[0], e.semi_axes[1], e.semi_axes[2]),
    }
}

/// `magswim swimmer new` with a shape: the swimmer whose drag matrix is
/// computed from it (`None` when no shape was given).
pub fn from_shape(args: &NewArgs) -> anyhow::Result<Option<Swimmer>> {
    let Some(shape) = shape_of(args)? else { return Ok(None) };
    let moment = super::swimmers_new::parse_moment(&args.moment)?;
    let depth = args.depth.unwrap_or_else(|| shape.default_depth());
    let pb = super::progress::spinner(format!("drag matrix of the {} by the method of fundamental solutions", shape.name()));
    let r = stokes::resistance(&shape, args.points, Some(depth))?;
    pb.finish_and_clear();
    let name = super::swimmers_new::chosen_name(args, || default_name(&shape));
    let sw = stokes::swimmer_from(&shape, &r, depth, moment, &name)?;
    eprintln!(
        "{} Stokeslets, {} collocation points; {:.1} s (assembly {:.1}, factorisation {:.1}, solve {:.1}); error estimate max |D_ij − D_ji| = {:.2e}",
        r.points,
        r.collocation_points,
        r.seconds.total(),
        r.seconds.assemble,
        r.seconds.factor,
        r.seconds.solve,
        r.max_entry_asymmetry
    );
    Ok(Some(sw))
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
pub fn compare(args: CompareArgs) -> anyhow::Result<i32> {
    let sw = file::resolve(&args.swimmer)?;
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

fn speed_line(s: &Speed) -> String {
    format!(
        "a = {:<8} ψ = {:<8} {:<11} ⟨V·e₃⟩ = {:+.6e}   ⟨V⊥⟩ (field frame) = ({:+.3e}, {:+.3e})   circle radius {:.3e}{}",
        s.a,
        s.psi,
        s.motion,
        s.axial,
        s.transverse[0],
        s.transverse[1],
        s.circle_radius,
        s.period.map(|t| format!("   period {t:.6}, axial speed range {:.2e}", s.axial_range)).unwrap_or_default()
    )
}

/// `magswim speed`.
pub fn speed(args: SpeedArgs) -> anyhow::Result<i32> {
    super::commands::global_budget(args.timeout, None)?;
    let sw = file::resolve(&args.swimmer)?;
    speed::m12(&sw)?;
    if let Some(path) = &args.figure {
        let psis = numbers(&args.psis, "--psis")?;
        if !(args.a_max.is_finite() && args.a_max > 0.0) || args.a_points < 2 {
            bail!("--a-max must be > 0 and --a-points ≥ 2");
        }
        let a_values: Vec<f64> = (1..=args.a_points).map(|k| args.a_max * k as f64 / args.a_points as f64).collect();
        let pb = super::progress::spinner(format!("step-out curves: {} values of a for each of {} ψ", a_values.len(), psis.len()));
        let (fig, curves) = speed::step_out_figure(&sw, &a_values, &psis);
        pb.finish_and_clear();
        let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).map(PathBuf::from).unwrap_or_else(|| PathBuf::from("."));
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("speed").to_string();
        let fig = magswim::figures::Figure { name: stem, ..fig };
        let format = if path.extension().and_then(|e| e.to_str()) == Some("png") { magswim::figures::Format::Png } else { magswim::figures::Format::Svg };
        let written = magswim::figures::render(&fig, &dir, format).map_err(|e| anyhow::anyhow!(e))?;
        let flat: Vec<serde_json::Value> = curves
            .iter()
            .flatten()
            .map(|r| match r {
                Ok(s) => serde_json::to_value(s).unwrap_or_default(),
                Err(e) => json!({ "error": e.to_string() }),
            })
            .collect();
        match args.format {
            Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "swimmer": sw.name, "figure": written, "points": flat }))?),
            _ => {
                for r in curves.iter().flatten() {
                    match r {
                        Ok(s) => println!("{}", speed_line(s)),
                        Err(e) => println!("{e}"),
                    }
                }
                println!("wrote {}", written.display());
            }
        }
        return Ok(0);
    }
    let (Some(a), Some(psi)) = (args.a, args.psi) else { bail!("give --a and --psi (or --figure PATH for the step-out curves)") };
    let pb = super::progress::spinner(format!("mean swimming velocity at a = {a}, ψ = {psi}"));
    let s = speed::speed(&sw, a, psi)?;
    pb.finish_and_clear();
    match args.format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&json!({ "swimmer": sw.name, "speed": s }))?),
        _ => println!("{}", speed_line(&s)),
    }
    Ok(0)
}
