//! The argument groups several commands share, `#[command(flatten)]`-ed
//! into their `*Args` structs, and what they parse to: the swimmer
//! ([`SwimmerArg`]), the integration budget ([`Budget`], [`Timeout`]), the
//! point (a, ψ) ([`PointArgs`], whose numbers are [`ParamText`]s), and the
//! output formats. Nothing here depends on a command.

use std::ffi::OsStr;

use clap::ValueEnum;
use clap::builder::{TypedValueParser, ValueParserFactory};
use clap::error::ErrorKind;

use magswim::claims::registry;
use magswim::claims::Claim;
use magswim::error::SwimmerError;
use magswim::integrate::Limits;
use magswim::swimmer::{Swimmer, file};

/// Output format of the commands that print a table or JSON.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable table.
    Table,
    /// JSON.
    Json,
}

/// Output format of `verify`: also Markdown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum VerifyFormat {
    /// Human-readable table.
    Table,
    /// JSON.
    Json,
    /// Markdown.
    Markdown,
}

/// Figure file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FigureFormat {
    /// SVG.
    Svg,
    /// PNG.
    Png,
}

impl FigureFormat {
    /// The renderer's format.
    pub fn render_format(self) -> magswim::figures::Format {
        match self {
            FigureFormat::Svg => magswim::figures::Format::Svg,
            FigureFormat::Png => magswim::figures::Format::Png,
        }
    }
}

/// `--swimmer NAME|PATH`.
#[derive(clap::Args, Clone, Debug)]
pub struct SwimmerArg {
    /// Shipped swimmer name or path to a swimmer file.
    #[arg(id = "swimmer", long = "swimmer", value_name = "SWIMMER", default_value = "paper-helix")]
    pub name: String,
}

impl SwimmerArg {
    /// The swimmer: a shipped one by name, else the file at the path; for an
    /// unknown name, the nearest shipped one is suggested.
    pub fn load(&self) -> anyhow::Result<Swimmer> {
        file::resolve(&self.name).map_err(|e| match e {
            SwimmerError::Unknown { ref name, ref known } => {
                anyhow::anyhow!("unknown swimmer `{name}`{}: not a shipped swimmer ({known}) and not a readable file", did_you_mean(name, file::shipped_names()))
            }
            e => e.into(),
        })
    }
}

/// `" (did you mean `x`?)"` for the candidate nearest to `given` (Jaro–Winkler
/// similarity at least 0.8, as clap's own suggestions), else nothing.
pub fn did_you_mean<'a>(given: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    let best = candidates
        .into_iter()
        .map(|c| (strsim::jaro_winkler(given, c), c))
        .filter(|(score, _)| *score >= 0.8)
        .max_by(|x, y| x.0.total_cmp(&y.0));
    best.map_or_else(String::new, |(_, c)| format!(" (did you mean `{c}`?)"))
}

/// The claims `--only` selects: every claim whose id starts with one of the
/// comma-separated prefixes (every claim without `--only`). A prefix that
/// selects nothing is an error that suggests the nearest claim id or family.
pub fn select_claims(only: Option<&str>) -> anyhow::Result<Vec<Box<dyn Claim>>> {
    let Some(only) = only else { return Ok(registry::all()) };
    let all = registry::all();
    for prefix in only.split(',').map(str::trim) {
        if !all.iter().any(|c| c.info().id.starts_with(prefix)) {
            anyhow::bail!(
                "no claim id starts with {prefix:?}{}; `--only` takes comma-separated prefixes of the ids that `magswim claims` lists",
                did_you_mean(prefix, claim_names(&all))
            );
        }
    }
    Ok(magswim::survey::selected(only))
}

/// The claim ids and their families (the parts before a `/`), for suggestions.
pub fn claim_names(claims: &[Box<dyn Claim>]) -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for c in claims {
        let id: &'static str = c.info().id;
        for (k, _) in id.match_indices('/') {
            names.push(&id[..k]);
        }
        names.push(id);
    }
    names.sort_unstable();
    names.dedup();
    names
}

/// `--timeout SECONDS`: the wall-clock budget of all integrations of the
/// command, by default 600 s (a command with a longer default sets it with
/// `#[command(mut_arg("timeout", |a| a.default_value(…)))]`: a generic
/// default would be shared by every instance, as clap keeps it in a static).
#[derive(clap::Args, Clone, Debug)]
pub struct Timeout {
    /// Wall-clock budget in seconds for all integrations of the command.
    #[arg(id = "timeout", long = "timeout", value_name = "TIMEOUT", allow_hyphen_values = true, default_value_t = 600.0)]
    pub seconds: f64,
}

impl Timeout {
    /// Validates the budget and sets it process-wide (every integration loop
    /// of the command obeys it).
    pub fn install(&self) -> anyhow::Result<Limits> {
        install_budget(self.seconds, None)
    }
}

/// `--timeout SECONDS` (see [`Timeout`]) and `--max-steps N`.
#[derive(clap::Args, Clone, Debug)]
pub struct Budget {
    /// The wall-clock budget.
    #[command(flatten)]
    pub timeout: Timeout,
    /// Step budget of each integration (default: 5·10⁷).
    #[arg(long)]
    pub max_steps: Option<usize>,
}

impl Budget {
    /// Validates `--timeout` / `--max-steps`, sets the process-wide
    /// integration budget (which every integration loop of the command
    /// obeys) and returns the per-loop limits that go with it.
    pub fn install(&self) -> anyhow::Result<Limits> {
        install_budget(self.timeout.seconds, self.max_steps)
    }
}

fn install_budget(timeout: f64, max_steps: Option<usize>) -> anyhow::Result<Limits> {
    if !(timeout > 0.0 && timeout.is_finite()) {
        anyhow::bail!("--timeout must be a finite number of seconds > 0, got {timeout}");
    }
    let mut l = Limits::default();
    if let Some(m) = max_steps {
        if m == 0 {
            anyhow::bail!("--max-steps must be at least 1");
        }
        l.max_steps = m;
    }
    magswim::integrate::set_global_budget(Some(timeout), max_steps);
    Ok(l)
}

/// `--precision BITS`: `None` for f64 (no flag, or 53), else the bits;
/// outside 53 … 65536 a typed error.
pub fn precision(bits: Option<u32>) -> anyhow::Result<Option<u32>> {
    match bits {
        Some(b) if !(53..=65536).contains(&b) => Err(magswim::error::ParamError::Precision(b).into()),
        Some(53) => Ok(None),
        other => Ok(other),
    }
}

/// The point (a, ψ): `--a A --psi PSI`.
#[derive(clap::Args, Clone, Debug)]
pub struct PointArgs {
    /// Mason number a > 0 (a decimal, read exactly as typed).
    #[arg(long, allow_hyphen_values = true)]
    pub a: ParamText,
    /// Cone angle ψ ∈ (0, π), radians (a decimal, read exactly as typed).
    #[arg(long, allow_hyphen_values = true)]
    pub psi: ParamText,
}

impl PointArgs {
    /// (a, ψ) as f64 (the range is checked where the parameters are made).
    pub fn to_f64(&self) -> Result<(f64, f64), ParamTextError> {
        Ok((self.a.to_f64()?, self.psi.to_f64()?))
    }
}

/// A number of the command line (a, ψ, …) exactly as typed, with the flag
/// that gave it: the MPFR paths read every digit of the text
/// ([`text`](ParamText::text)), the f64 ones its nearest double
/// ([`to_f64`](ParamText::to_f64), a typed error for a text that is not a
/// finite number).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamText {
    text: String,
    flag: String,
}

/// A command-line number that is not one.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ParamTextError {
    /// Not a finite decimal number.
    #[error("{0}; write it as a decimal number, e.g. 0.05 or 2.5e-3")]
    NotANumber(magswim::parse::ParseError),
}

impl ParamText {
    /// The text as typed.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The nearest f64 of the text.
    pub fn to_f64(&self) -> Result<f64, ParamTextError> {
        magswim::parse::number::<f64>(&self.flag, &self.text, 53).map_err(ParamTextError::NotANumber)
    }
}

/// Reads a [`ParamText`]: any UTF-8 text, kept with the flag's name (the
/// number is read where the command needs it, at its precision).
#[derive(Clone, Copy, Debug)]
pub struct ParamTextParser;

impl TypedValueParser for ParamTextParser {
    type Value = ParamText;

    fn parse_ref(&self, cmd: &clap::Command, arg: Option<&clap::Arg>, value: &OsStr) -> Result<ParamText, clap::Error> {
        let text = value.to_str().ok_or_else(|| clap::Error::new(ErrorKind::InvalidUtf8).with_cmd(cmd))?;
        let flag = arg.and_then(|a| a.get_long()).map_or_else(|| "the number".to_string(), |l| format!("--{l}"));
        Ok(ParamText { text: text.to_string(), flag })
    }
}

impl ValueParserFactory for ParamText {
    type Parser = ParamTextParser;

    fn value_parser() -> ParamTextParser {
        ParamTextParser
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser, Debug)]
    #[command(mut_arg("timeout", |a| a.default_value("3600")))]
    struct Probe {
        #[command(flatten)]
        point: PointArgs,
        #[command(flatten)]
        budget: Budget,
        #[command(flatten)]
        swimmer: SwimmerArg,
    }

    #[test]
    fn a_and_psi_keep_their_text_and_read_as_f64() {
        let p = Probe::try_parse_from(["p", "--a", "0.10000000000000000000001", "--psi", "-1e-3"]).unwrap();
        assert_eq!(p.point.a.text(), "0.10000000000000000000001");
        assert_eq!(p.point.to_f64().unwrap(), (0.1, -1e-3));
        assert_eq!(p.budget.timeout.seconds, 3600.0);
        assert_eq!(p.budget.max_steps, None);
        assert_eq!(p.swimmer.name, "paper-helix");
        let p = Probe::try_parse_from(["p", "--a", "zz", "--psi", "nan", "--timeout", "5", "--max-steps", "7", "--swimmer", "x.toml"]).unwrap();
        let e = p.point.a.to_f64().unwrap_err().to_string();
        assert_eq!(e, "--a \"zz\" is not a finite number; write it as a decimal number, e.g. 0.05 or 2.5e-3");
        assert!(p.point.psi.to_f64().unwrap_err().to_string().starts_with("--psi \"nan\""));
        assert_eq!((p.budget.timeout.seconds, p.budget.max_steps), (5.0, Some(7)));
        assert_eq!(p.swimmer.name, "x.toml");
    }

    #[test]
    fn precisions() {
        assert_eq!(precision(None).unwrap(), None);
        assert_eq!(precision(Some(53)).unwrap(), None);
        assert_eq!(precision(Some(128)).unwrap(), Some(128));
        assert!(precision(Some(20)).is_err());
    }
}
