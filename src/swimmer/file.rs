//! The swimmer file: TOML, one file a swimmer, in `swimmers/`.
//!
//! ```toml
//! name = "paper-helix"                       # required: short name
//! description = "Helical rod of appendix B"  # optional
//! source = "Rüegg-Reymond & Lessinnes, appendix B"   # optional: provenance
//!
//! # exactly one of [drag], [mobility], [rotational_mobility]
//! [drag]                 # 6×6 drag matrix D, body frame, (force; torque) from
//! matrix = [             # (linear; angular velocity), at the reference point
//!   [12.4654, 0.0, ...], # six rows of six numbers
//!   ...
//! ]
//! # [mobility]            matrix = 6×6 mobility M = D⁻¹
//! # [rotational_mobility] matrix = 3×3 block M₂₂ (enough for the orientation)
//!
//! [moment]
//! m = [0.0, 0.1736, 0.9848]   # magnetic moment, body frame; normalised on load
//!
//! [geometry]             # optional: the shape, for information
//! kind = "helix"
//! radius = 0.1330
//! pitch = 1.1076
//! length = 4.1628
//! rod_radius = 0.0936
//! notes = "..."
//! ```
//!
//! Unknown keys are errors (a misspelt `[dragg]` must not be silently
//! ignored). Numbers keep the decimal text as written: the MPFR path parses
//! that text at its working precision, so "0.1736" is 0.1736 to every digit,
//! not the nearest double.

use serde::Deserialize;
use toml::Spanned;

use super::{Decimal, Geometry, MatrixKind, Swimmer};
use crate::error::SwimmerError;

include!(concat!(env!("OUT_DIR"), "/shipped_swimmers.rs"));

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: String,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    source: Option<String>,
    #[serde(default)]
    drag: Option<RawMatrix>,
    #[serde(default)]
    mobility: Option<RawMatrix>,
    #[serde(default)]
    rotational_mobility: Option<RawMatrix>,
    moment: RawMoment,
    #[serde(default)]
    geometry: Option<Geometry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMatrix {
    matrix: Spanned<Vec<Spanned<Vec<Spanned<toml::Value>>>>>,
    #[serde(default)]
    #[allow(dead_code)]
    notes: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMoment {
    m: Spanned<Vec<Spanned<toml::Value>>>,
}

fn line_of(src: &str, offset: usize) -> usize {
    src[..offset.min(src.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

fn number(src: &str, file: &str, what: &str, v: &Spanned<toml::Value>) -> Result<Decimal, SwimmerError> {
    let span = v.span();
    let text = src.get(span.clone()).unwrap_or("").trim().to_string();
    let bad = || SwimmerError::NonFinite { file: file.into(), line: line_of(src, span.start), what: what.into(), text: text.clone() };
    match v.get_ref() {
        toml::Value::Integer(i) => Ok(Decimal { text: i.to_string(), value: *i as f64 }),
        toml::Value::Float(x) => {
            if !x.is_finite() {
                return Err(bad());
            }
            match Decimal::parse(&text) {
                // the text and TOML's value must agree (they do for decimals)
                Some(d) if d.value.to_bits() == x.to_bits() => Ok(d),
                _ => Ok(Decimal::from_f64(*x)),
            }
        }
        _ => Err(bad()),
    }
}

/// The parser's message, with what it usually means in a swimmer file: the
/// TOML parser reads two numbers without a comma between them as one
/// unquoted string.
fn syntax_hint(message: &str) -> String {
    if message.contains("string values must be quoted") {
        format!("{message} (in a list of numbers: a comma is missing between two of them)")
    } else {
        message.to_string()
    }
}

/// Parses a swimmer file's text. `file` names it in error messages.
pub fn parse(src: &str, file: &str) -> Result<Swimmer, SwimmerError> {
    // syntax first, so that a missing comma is reported as what it is and
    // not as the deserialiser's view of the broken value
    if let Err(e) = toml::de::DeTable::parse(src) {
        let mut at = e.span().map_or(0, |s| s.start.min(src.len()));
        // a byte offset; on a character boundary for the slices below
        while !src.is_char_boundary(at) {
            at -= 1;
        }
        let line_start = src[..at].rfind('\n').map_or(0, |k| k + 1);
        let text = src[line_start..].lines().next().unwrap_or("").trim().to_string();
        return Err(SwimmerError::Syntax {
            file: file.into(),
            line: line_of(src, at),
            column: src[line_start..at].chars().count() + 1,
            message: syntax_hint(e.message().trim()),
            text,
        });
    }
    let raw: RawFile = toml::from_str(src).map_err(|e| SwimmerError::Toml {
        file: file.into(),
        line: e.span().map(|s| line_of(src, s.start)).unwrap_or(0),
        message: e.message().trim().to_string(),
    })?;
    let given: Vec<(MatrixKind, &RawMatrix)> = [
        (MatrixKind::Drag, raw.drag.as_ref()),
        (MatrixKind::Mobility, raw.mobility.as_ref()),
        (MatrixKind::RotationalMobility, raw.rotational_mobility.as_ref()),
    ]
    .into_iter()
    .filter_map(|(k, m)| m.map(|m| (k, m)))
    .collect();
    if given.len() != 1 {
        let found = if given.is_empty() {
            "none".to_string()
        } else {
            given.iter().map(|(k, _)| format!("[{}]", k.table())).collect::<Vec<_>>().join(", ")
        };
        return Err(SwimmerError::MatrixSource { file: file.into(), found });
    }
    let (kind, m) = given[0];
    let n = kind.size();
    let what = format!("[{}] matrix", kind.table());
    let rows = m.matrix.get_ref();
    if rows.len() != n {
        return Err(SwimmerError::Shape {
            file: file.into(),
            line: line_of(src, m.matrix.span().start),
            what,
            expected: n,
            detail: format!("it has {} rows", rows.len()),
        });
    }
    let mut matrix = Vec::with_capacity(n);
    for (i, row) in rows.iter().enumerate() {
        if row.get_ref().len() != n {
            return Err(SwimmerError::Shape {
                file: file.into(),
                line: line_of(src, row.span().start),
                what: what.clone(),
                expected: n,
                detail: format!("row {} has {} entries", i + 1, row.get_ref().len()),
            });
        }
        let r: Result<Vec<Decimal>, _> = row.get_ref().iter().map(|v| number(src, file, &what, v)).collect();
        matrix.push(r?);
    }
    let mv = raw.moment.m.get_ref();
    if mv.len() != 3 {
        return Err(SwimmerError::Shape {
            file: file.into(),
            line: line_of(src, raw.moment.m.span().start),
            what: "[moment] m".into(),
            expected: 3,
            detail: format!("it has {} components (a vector of 3 is expected, shown as 3×3 by mistake)", mv.len()),
        });
    }
    let moment = [
        number(src, file, "[moment] m", &mv[0])?,
        number(src, file, "[moment] m", &mv[1])?,
        number(src, file, "[moment] m", &mv[2])?,
    ];
    let line = line_of(src, m.matrix.span().start);
    let moment_line = line_of(src, raw.moment.m.span().start);
    Swimmer::new(
        &raw.name,
        raw.description.as_deref().unwrap_or(""),
        raw.source,
        raw.geometry,
        kind,
        matrix,
        moment,
    )
    .map_err(|e| locate(e, file, line, moment_line))
}

/// Adds file and line to the errors [`Swimmer::new`] raises without them:
/// the matrix's line, or the moment's for a bad moment.
fn locate(e: SwimmerError, file: &str, line: usize, moment_line: usize) -> SwimmerError {
    match e {
        SwimmerError::Shape { what, expected, detail, .. } => {
            SwimmerError::Shape { file: file.into(), line, what, expected, detail }
        }
        SwimmerError::NonFinite { what, text, .. } => SwimmerError::NonFinite { file: file.into(), line, what, text },
        e @ SwimmerError::BadMoment { .. } => SwimmerError::InFile { file: file.into(), line: moment_line, error: Box::new(e) },
        e @ (SwimmerError::Asymmetric { .. }
        | SwimmerError::NotPositiveDefinite { .. }
        | SwimmerError::Singular { .. }
        | SwimmerError::DegenerateSingularValues { .. }
        | SwimmerError::RankDeficient { .. }) => SwimmerError::InFile { file: file.into(), line, error: Box::new(e) },
        other => other,
    }
}

/// Reads and parses a swimmer file.
pub fn load(path: &std::path::Path) -> Result<Swimmer, SwimmerError> {
    let src = std::fs::read_to_string(path)
        .map_err(|e| SwimmerError::Io { path: path.display().to_string(), reason: e.to_string() })?;
    parse(&src, &path.display().to_string())
}

/// The names of the swimmers shipped in `swimmers/` (embedded at build time).
pub fn shipped_names() -> Vec<&'static str> {
    SHIPPED.iter().map(|(n, _)| *n).collect()
}

/// The text of a shipped swimmer file.
pub fn shipped_text(name: &str) -> Option<&'static str> {
    SHIPPED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// A shipped swimmer by name.
pub fn shipped(name: &str) -> Result<Swimmer, SwimmerError> {
    let text = shipped_text(name).ok_or_else(|| SwimmerError::Unknown {
        name: name.into(),
        known: shipped_names().join(", "),
    })?;
    parse(text, &format!("swimmers/{name}.toml"))
}

/// A swimmer by shipped name or by path (a name is tried first; anything
/// with a `/` or ending in `.toml` is a path).
pub fn resolve(name_or_path: &str) -> Result<Swimmer, SwimmerError> {
    let looks_like_path = name_or_path.contains('/') || name_or_path.ends_with(".toml");
    if !looks_like_path {
        if shipped_text(name_or_path).is_some() {
            return shipped(name_or_path);
        }
    }
    let p = std::path::Path::new(name_or_path);
    if p.exists() {
        return load(p);
    }
    Err(SwimmerError::Unknown { name: name_or_path.into(), known: shipped_names().join(", ") })
}

/// Writes a swimmer file's text (the decimals as they are held).
pub fn to_toml(s: &Swimmer) -> String {
    let mut out = String::new();
    let q = |t: &str| toml::Value::String(t.to_string()).to_string();
    out.push_str(&format!("name = {}\n", q(&s.name)));
    if !s.description.is_empty() {
        out.push_str(&format!("description = {}\n", q(&s.description)));
    }
    if let Some(src) = &s.source {
        out.push_str(&format!("source = {}\n", q(src)));
    }
    out.push_str(&format!("\n[{}]\nmatrix = [\n", s.kind.table()));
    for row in &s.matrix {
        let cells: Vec<&str> = row.iter().map(|d| d.text.as_str()).collect();
        out.push_str(&format!("  [{}],\n", cells.join(", ")));
    }
    out.push_str("]\n\n[moment]\n");
    let m: Vec<&str> = s.moment_input.iter().map(|d| d.text.as_str()).collect();
    out.push_str(&format!("m = [{}]\n", m.join(", ")));
    if let Some(g) = &s.geometry {
        out.push_str("\n[geometry]\n");
        let t = toml::to_string(g).unwrap_or_default();
        out.push_str(&t);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "t"
[rotational_mobility]
matrix = [[0.05, 0.0, 0.0], [0.0, 0.05, -0.019], [0.0, -0.019, 1.0]]
[moment]
m = [0.0, 0.1736, 0.9848]
"#;

    #[test]
    fn paper_helix_parses_and_matches_the_paper() {
        let s = Swimmer::paper_helix();
        assert_eq!(s.kind, MatrixKind::Drag);
        // section 6: "the minimal singular value is σ₂ = 0.0497"
        assert!((s.d.sigma2 - 0.0497).abs() < 5e-5, "σ₂ = {}", s.d.sigma2);
        assert!((s.moment_norm - 1.0).abs() < 3e-5);
    }

    #[test]
    fn decimals_keep_their_text() {
        let s = parse(GOOD, "t.toml").unwrap();
        assert_eq!(s.moment_input[1].text, "0.1736");
        assert_eq!(s.matrix[1][2].text, "-0.019");
    }

    #[test]
    fn unknown_key_is_an_error_with_its_line() {
        let bad = GOOD.replace("[moment]", "[moment]\nmm = 3");
        let e = parse(&bad, "t.toml").unwrap_err();
        match e {
            SwimmerError::Toml { line, message, .. } => {
                assert_eq!(line, 6, "{message}");
                assert!(message.contains("mm"), "{message}");
            }
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn malformed_toml_reports_the_line() {
        let bad = GOOD.replace("m = [0.0, 0.1736, 0.9848]", "m = [0.0, 0.1736 0.9848]");
        let e = parse(&bad, "t.toml").unwrap_err();
        assert!(matches!(e, SwimmerError::Syntax { line: 6, .. }), "{e}");
        assert!(e.to_string().contains("TOML syntax error"), "{e}");
        // a missing comma between rows of a matrix
        let bad = GOOD.replace("[0.05, 0.0, 0.0], [0.0", "[0.05, 0.0, 0.0] [0.0");
        let e = parse(&bad, "t.toml").unwrap_err();
        assert!(matches!(e, SwimmerError::Syntax { line: 4, column: 28, .. }), "{e}");
        assert!(e.to_string().contains("missing comma"), "{e}");
        // two numbers without a comma read as an unquoted string
        let bad = GOOD.replace("m = [0.0, 0.1736", "m = [0.0 0.1736");
        let e = parse(&bad, "t.toml").unwrap_err();
        assert!(matches!(e, SwimmerError::Syntax { line: 6, column: 6, .. }), "{e}");
        assert!(e.to_string().contains("a comma is missing"), "{e}");
    }

    #[test]
    fn shape_errors_name_the_row() {
        let bad = GOOD.replace("[0.0, 0.05, -0.019]", "[0.0, 0.05]");
        let e = parse(&bad, "t.toml").unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, SwimmerError::Shape { line: 4, .. }), "{msg}");
        assert!(msg.contains("row 2 has 2 entries"), "{msg}");
    }

    #[test]
    fn non_finite_entries_are_rejected() {
        let bad = GOOD.replace("1.0]]", "nan]]");
        let e = parse(&bad, "t.toml").unwrap_err();
        assert!(matches!(e, SwimmerError::NonFinite { .. }), "{e}");
        let bad = GOOD.replace("0.9848", "inf");
        assert!(matches!(parse(&bad, "t.toml").unwrap_err(), SwimmerError::NonFinite { .. }));
    }

    #[test]
    fn exactly_one_matrix_table() {
        let bad = GOOD.replace("[rotational_mobility]", "[mobility]\nmatrix = []\n[rotational_mobility]");
        assert!(matches!(parse(&bad, "t.toml").unwrap_err(), SwimmerError::MatrixSource { .. }));
        let none = "name = \"x\"\n[moment]\nm = [0, 0, 1]\n";
        assert!(matches!(parse(none, "t.toml").unwrap_err(), SwimmerError::MatrixSource { .. }));
    }

    #[test]
    fn bad_matrices_and_moments_get_typed_errors() {
        let indefinite = GOOD.replace("[0.05, 0.0, 0.0]", "[-0.05, 0.0, 0.0]");
        let e = parse(&indefinite, "t").unwrap_err();
        assert!(matches!(e.root(), SwimmerError::NotPositiveDefinite { .. }));
        // the file and the line of the matrix are named
        assert!(e.to_string().starts_with("t: line "), "{e}");
        let asym = GOOD.replace("[0.0, -0.019, 1.0]", "[0.0, 0.019, 1.0]");
        assert!(matches!(parse(&asym, "t").unwrap_err().root(), SwimmerError::Asymmetric { .. }));
        let zero = GOOD.replace("m = [0.0, 0.1736, 0.9848]", "m = [0.0, 0.0, 0.0]");
        let e = parse(&zero, "t").unwrap_err();
        assert!(matches!(e.root(), SwimmerError::BadMoment { .. }));
        let moment_line = GOOD.lines().position(|l| l.starts_with("m = ")).unwrap() + 1;
        assert!(e.to_string().starts_with(&format!("t: line {moment_line}: ")), "{e}");
        // an isotropic M₂₂ has σ₁ = σ₂
        let iso = GOOD
            .replace("[0.0, 0.05, -0.019]", "[0.0, 0.05, 0.0]")
            .replace("[0.0, -0.019, 1.0]", "[0.0, 0.0, 0.05]");
        let e = parse(&iso, "t").unwrap_err();
        assert!(matches!(e.root(), SwimmerError::DegenerateSingularValues { .. }), "{e}");
        assert!(e.to_string().contains("undefined"));
    }

    #[test]
    fn round_trip_through_toml() {
        let s = Swimmer::paper_helix();
        let text = to_toml(&s);
        let t = parse(&text, "rt.toml").unwrap();
        assert_eq!(s.matrix, t.matrix);
        assert_eq!(s.moment_input, t.moment_input);
        assert_eq!(s.d, t.d);
    }
}
