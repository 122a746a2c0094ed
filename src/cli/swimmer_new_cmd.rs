//! `magswim swimmer new`: writes a validated swimmer file from a plain 6×6
//! matrix (`--from-drag FILE` or `--from-mobility FILE`), or from a shape
//! whose drag matrix the Stokes solver computes (`src/stokes/`), and a
//! moment.
//!
//! The plain matrix file has six rows of six numbers, separated by
//! whitespace and/or commas; blank lines and `#` comments are ignored.
//! Numbers keep their decimal text in the swimmer file (so the MPFR path
//! reads them exactly as written). Errors name the file, the line and the
//! problem.
//!
//! The matrix source is a clap argument group (`input`): exactly one of
//! its members is given. The shape flags (`--helix`, `--sphere`,
//! `--ellipsoid`, …) belong to the same group; each shape declares its own
//! ([`magswim::stokes::shape::flags`]), so that a new shape brings its flag.

use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use clap::{ArgMatches, Args, FromArgMatches};

use magswim::error::SwimmerError;
use magswim::stokes::{self, Shape, ShapeFlag};
use magswim::swimmer::{Decimal, MatrixKind, Swimmer, file};

/// Arguments of `swimmer new`.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("input").required(true).multiple(false)))]
pub struct NewArgs {
    /// Plain 6×6 drag matrix D (rows of six numbers, whitespace- or comma-separated).
    #[arg(long, value_name = "FILE", group = "input")]
    pub from_drag: Option<PathBuf>,
    /// Plain 6×6 mobility matrix M = D⁻¹.
    #[arg(long, value_name = "FILE", group = "input")]
    pub from_mobility: Option<PathBuf>,
    /// A shape, its drag matrix computed: `--helix …`, `--sphere R`, …
    #[command(flatten)]
    pub shape: ShapeArgs,
    /// With a shape: number of Stokeslets, at most (default: the shape's default).
    #[arg(long)]
    pub points: Option<usize>,
    /// With a shape: source depth λ ∈ (0, 1) (default: the shape's default).
    #[arg(long)]
    pub depth: Option<f64>,
    /// Magnetic moment in the body frame, X,Y,Z (normalised on load).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub moment: String,
    /// Swimmer name (default: the stem of --out, so that a file written to
    /// swimmers/ is named as its file must be; without --out, the matrix
    /// file's stem or a name made from the shape).
    #[arg(long)]
    pub name: Option<String>,
    /// Output path (default: NAME.toml in the current directory; `-` for stdout).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// One-paragraph description written in the file.
    #[arg(long)]
    pub description: Option<String>,
    /// Where the matrix comes from (written as `source`).
    #[arg(long)]
    pub source: Option<String>,
    /// Overwrite an existing output file.
    #[arg(long)]
    pub force: bool,
}

/// The shape flags of `swimmer new`: one `--LONG VALUE` per
/// [`ShapeFlag`] of the registered shapes, all in the `input` group.
#[derive(Clone, Debug, Default)]
pub struct ShapeArgs {
    /// The flag given (its long name) and its value.
    pub given: Option<(&'static str, String)>,
}

impl ShapeArgs {
    /// The shape of the flag given (`None` without one).
    pub fn shape(&self) -> anyhow::Result<Option<Shape>> {
        let Some((long, value)) = &self.given else { return Ok(None) };
        let flag = stokes::shape::flags().into_iter().find(|f| f.long == *long).with_context(|| format!("--{long} is not a shape flag"))?;
        Ok(Some((flag.parse)(value)?))
    }
}

impl FromArgMatches for ShapeArgs {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let mut s = ShapeArgs::default();
        s.update_from_arg_matches(matches)?;
        Ok(s)
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        for f in stokes::shape::flags() {
            if let Some(v) = matches.get_one::<String>(f.long) {
                self.given = Some((f.long, v.clone()));
            }
        }
        Ok(())
    }
}

impl Args for ShapeArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        stokes::shape::flags().iter().fold(cmd, |cmd, f: &ShapeFlag| {
            cmd.arg(
                clap::Arg::new(f.long).long(f.long).value_name(f.value_name).help(f.help).value_parser(clap::value_parser!(String)).group("input"),
            )
        })
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

/// A plain matrix as read: its decimals and the line of each row.
#[derive(Debug, Clone, PartialEq)]
pub struct PlainMatrix {
    /// Rows of decimals.
    pub rows: Vec<Vec<Decimal>>,
    /// 1-based line of each row.
    pub lines: Vec<usize>,
}

fn file_error(file: &str, line: usize, message: impl Into<String>) -> SwimmerError {
    SwimmerError::MatrixFile { file: file.into(), line, message: message.into() }
}

/// Parses the text of a plain n×n matrix file (`file` names it in errors).
pub fn parse_plain_matrix(text: &str, file: &str, n: usize) -> Result<PlainMatrix, SwimmerError> {
    let mut rows = Vec::new();
    let mut lines = Vec::new();
    let mut last_line = 0;
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        last_line = line;
        let content = raw.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        if rows.len() == n {
            return Err(file_error(file, line, format!("a row beyond the {n} of a {n}×{n} matrix: `{content}`")));
        }
        let mut row = Vec::new();
        for (j, tok) in content.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()).enumerate() {
            let d = Decimal::parse(tok).ok_or_else(|| {
                file_error(file, line, format!("entry {} `{tok}` of row {} is not a finite number", j + 1, rows.len() + 1))
            })?;
            row.push(d);
        }
        if row.len() != n {
            return Err(file_error(
                file,
                line,
                format!("row {} has {} entries; a {n}×{n} matrix needs {n} per row", rows.len() + 1, row.len()),
            ));
        }
        rows.push(row);
        lines.push(line);
    }
    if rows.len() != n {
        return Err(file_error(
            file,
            last_line.max(1),
            if rows.is_empty() {
                format!("no matrix rows found; expected {n} rows of {n} numbers")
            } else {
                format!("the file ends after {} rows; a {n}×{n} matrix needs {n}", rows.len())
            },
        ));
    }
    Ok(PlainMatrix { rows, lines })
}

/// Parses `X,Y,Z`.
pub fn parse_moment(text: &str) -> anyhow::Result<[Decimal; 3]> {
    let parts: Vec<&str> = text.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()).collect();
    if parts.len() != 3 {
        bail!("--moment {text:?}: give three numbers X,Y,Z (found {})", parts.len());
    }
    let mut out = Vec::with_capacity(3);
    for p in parts {
        out.push(Decimal::parse(p).with_context(|| format!("--moment: `{p}` is not a finite number"))?);
    }
    let [x, y, z]: [Decimal; 3] = out.try_into().map_err(|_| anyhow::anyhow!("--moment: three numbers expected"))?;
    Ok([x, y, z])
}

/// Builds and validates the swimmer; matrix-wide problems are reported
/// against the file and the matrix's first line.
pub fn build(
    m: PlainMatrix,
    kind: MatrixKind,
    moment: [Decimal; 3],
    name: &str,
    description: &str,
    source: Option<String>,
    file: &str,
) -> Result<Swimmer, SwimmerError> {
    let first = m.lines.first().copied().unwrap_or(1);
    Swimmer::new(name, description, source, None, kind, m.rows, moment).map_err(|e| match e {
        SwimmerError::BadMoment { .. } => e,
        other => file_error(file, first, format!("{other}")),
    })
}

/// The name to give: `--name`, else the stem of `--out` (a swimmer file's
/// name must match its file name), else `fallback`.
fn chosen_name(args: &NewArgs, fallback: impl FnOnce() -> String) -> String {
    if let Some(n) = &args.name {
        return n.clone();
    }
    match &args.out {
        Some(out) if out.as_os_str() != "-" => default_name(out),
        _ => fallback(),
    }
}

fn default_name(path: &Path) -> String {
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("swimmer");
    let s: String = stem.chars().map(|c| if c.is_alphanumeric() || c == '-' || c == '_' { c } else { '-' }).collect();
    if s.is_empty() { "swimmer".into() } else { s }
}

/// Runs `swimmer new`.
pub fn run(args: NewArgs) -> anyhow::Result<i32> {
    let sw = match from_shape(&args)? {
        Some(sw) => sw,
        None => from_matrix(&args)?,
    };
    let name = sw.name.clone();
    write(&args, &sw, &name)
}

/// `magswim swimmer new` with a shape: the swimmer whose drag matrix is
/// computed from it (`None` when no shape was given).
fn from_shape(args: &NewArgs) -> anyhow::Result<Option<Swimmer>> {
    let Some(shape) = args.shape.shape()? else { return Ok(None) };
    let moment = parse_moment(&args.moment)?;
    let depth = args.depth.unwrap_or_else(|| shape.default_depth());
    let pb = super::progress::spinner(format!("drag matrix of the {} by the method of fundamental solutions", shape.name()));
    let r = stokes::resistance(&shape, args.points, Some(depth))?;
    pb.finish_and_clear();
    let name = chosen_name(args, || shape.default_swimmer_name());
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

fn from_matrix(args: &NewArgs) -> anyhow::Result<Swimmer> {
    let (path, kind, flag) = match (&args.from_drag, &args.from_mobility) {
        (Some(p), None) => (p.clone(), MatrixKind::Drag, "--from-drag"),
        (None, Some(p)) => (p.clone(), MatrixKind::Mobility, "--from-mobility"),
        _ => bail!("give exactly one of --from-drag FILE or --from-mobility FILE"),
    };
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|e| SwimmerError::Io { path: shown.clone(), reason: e.to_string() })?;
    let m = parse_plain_matrix(&text, &shown, 6)?;
    let moment = parse_moment(&args.moment)?;
    let name = chosen_name(args, || default_name(&path));
    let description = args
        .description
        .clone()
        .unwrap_or_else(|| format!("Created by `magswim swimmer new {flag} {shown} --moment {}`.", args.moment));
    let source = args.source.clone().or_else(|| Some(format!("{} matrix read from {shown}", kind.table())));
    Ok(build(m, kind, moment, &name, &description, source, &shown)?)
}

fn write(args: &NewArgs, sw: &Swimmer, name: &str) -> anyhow::Result<i32> {
    let toml_text = file::to_toml(sw);
    // the file written must load back to the same swimmer
    let back = file::parse(&toml_text, "<generated>")?;
    if back.matrix != sw.matrix || back.moment_input != sw.moment_input {
        bail!("internal error: the generated file does not round-trip; please report");
    }
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from(format!("{name}.toml")));
    if out.as_os_str() == "-" {
        use std::io::Write;
        match std::io::stdout().write_all(toml_text.as_bytes()) {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return Err(e.into()),
            _ => return Ok(0),
        }
    }
    if out.exists() && !args.force {
        bail!("{} exists; pass --force to overwrite it or choose another --out", out.display());
    }
    std::fs::write(&out, &toml_text).with_context(|| format!("cannot write {}", out.display()))?;
    let d = &sw.d;
    println!(
        "wrote {} (swimmer `{}`: σ₁ = {:.6}, σ₂ = {:.6}, ι = {:.6}, ζ = {:.6}); use it with --swimmer {}",
        out.display(),
        sw.name,
        d.sigma1,
        d.sigma2,
        d.iota,
        d.zeta,
        out.display()
    );
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HELIX: &str = "# the paper's drag matrix, appendix B
12.4654,  0.0000,  0.0000,  0.1433,  0.0000, -0.0000
-0.0000 12.4815 0.0582 0.0000 0.0122 0.1178
-0.0000,  0.0577,  9.2808,  0.0000, -0.5607, -0.2158   # row 3

 0.1427, -0.0000, -0.0000, 20.1070, -0.0000,  0.0000
-0.0000,  0.0116, -0.5610, -0.0000, 20.1725,  0.4032
 0.0000,  0.1179, -0.2158,  0.0000,  0.4031,  1.0196
";

    #[test]
    fn the_paper_matrix_in_plain_form_gives_the_paper_helix() {
        let m = parse_plain_matrix(HELIX, "h.txt", 6).unwrap();
        assert_eq!(m.lines, vec![2, 3, 4, 6, 7, 8]);
        assert_eq!(m.rows[2][4].text, "-0.5607");
        let moment = parse_moment("0.0,0.1736,0.9848").unwrap();
        let s = build(m, MatrixKind::Drag, moment, "h", "", None, "h.txt").unwrap();
        let p = Swimmer::paper_helix();
        assert_eq!(s.d, p.d);
    }

    #[test]
    fn errors_name_the_file_the_line_and_the_problem() {
        let e = parse_plain_matrix(&HELIX.replace("9.2808", "9.28o8"), "h.txt", 6).unwrap_err().to_string();
        assert!(e.starts_with("h.txt: line 4: entry 3 `9.28o8` of row 3 is not a finite number"), "{e}");
        let e = parse_plain_matrix(&HELIX.replace(" 0.4032", ""), "h.txt", 6).unwrap_err().to_string();
        assert!(e.starts_with("h.txt: line 7: row 5 has 5 entries"), "{e}");
        let e = parse_plain_matrix(&format!("{HELIX}1 2 3 4 5 6\n"), "h.txt", 6).unwrap_err().to_string();
        assert!(e.starts_with("h.txt: line 9: a row beyond the 6"), "{e}");
        let short: String = HELIX.lines().take(5).collect::<Vec<_>>().join("\n");
        let e = parse_plain_matrix(&short, "h.txt", 6).unwrap_err().to_string();
        assert!(e.contains("line 4: the file ends after 3 rows"), "{e}");
        let e = parse_plain_matrix("# nothing\n", "h.txt", 6).unwrap_err().to_string();
        assert!(e.contains("no matrix rows"), "{e}");
        let e = parse_plain_matrix(&HELIX.replace("1.0196", "inf"), "h.txt", 6).unwrap_err().to_string();
        assert!(e.contains("line 8") && e.contains("`inf`"), "{e}");
        // matrix-wide problems: against the matrix's first line
        let m = parse_plain_matrix(&HELIX.replace("0.1427", "5.1427"), "h.txt", 6).unwrap();
        let e = build(m, MatrixKind::Drag, parse_moment("0,0,1").unwrap(), "h", "", None, "h.txt").unwrap_err().to_string();
        assert!(e.starts_with("h.txt: line 2: ") && e.contains("not symmetric"), "{e}");
        let m = parse_plain_matrix(&HELIX.replace("12.4654", "-12.4654"), "h.txt", 6).unwrap();
        let e = build(m, MatrixKind::Drag, parse_moment("0,0,1").unwrap(), "h", "", None, "h.txt").unwrap_err().to_string();
        assert!(e.contains("not positive definite"), "{e}");
    }

    #[test]
    fn moments() {
        assert!(parse_moment("1,2").unwrap_err().to_string().contains("three numbers"));
        assert!(parse_moment("1,x,2").unwrap_err().to_string().contains("`x`"));
        assert_eq!(parse_moment("-1, 0 ,2").unwrap()[0].text, "-1");
    }
}
