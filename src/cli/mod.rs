//! Command-line parsing and the commands.

mod campaign_cmd;
mod commands;
mod geometry;
mod orbits;
mod survey_cmd;
mod progress;
mod proofs_cmd;
mod prove_orbit_cmd;
mod swimmers_new;

use clap::{Parser, Subcommand, ValueEnum};

/// Executable proof checks for "Asymptotic Dynamics of Magnetic Micro-Swimmers".
#[derive(Parser, Debug)]
#[command(name = "magswim", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// No progress bar or spinner on the terminal (they are never drawn when
    /// stderr is not a terminal).
    #[arg(long, global = true)]
    pub quiet: bool,
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable table.
    Table,
    /// JSON.
    Json,
    /// Markdown (verify only).
    Markdown,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Show or create swimmers.
    Swimmer {
        #[command(subcommand)]
        action: SwimmerCmd,
    },
    /// Measure the SO(3) period of the motion at (a, ψ).
    Period {
        /// Mason number a > 0.
        #[arg(long, allow_hyphen_values = true)]
        a: String,
        /// Cone angle ψ ∈ (0, π), radians.
        #[arg(long, allow_hyphen_values = true)]
        psi: String,
        /// Shipped swimmer name or path to a swimmer file.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Working precision in bits: above 53 the Taylor integrator runs in MPFR.
        #[arg(long)]
        precision: Option<u32>,
        /// Transient skipped before measuring (default: the relaxation time
        /// to the working precision).
        #[arg(long, allow_hyphen_values = true)]
        transient: Option<f64>,
        /// Give up after this much time (after the transient).
        #[arg(long, allow_hyphen_values = true)]
        max_time: Option<f64>,
        /// Step budget.
        #[arg(long)]
        max_steps: Option<usize>,
        /// Wall-clock budget in seconds.
        #[arg(long, allow_hyphen_values = true, default_value_t = 600.0)]
        timeout: f64,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
    /// Integrate from Q(0) = I (or --q0) to t = T and print Q(T).
    Simulate {
        /// Mason number a > 0.
        #[arg(long, allow_hyphen_values = true)]
        a: String,
        /// Cone angle ψ ∈ (0, π).
        #[arg(long, allow_hyphen_values = true)]
        psi: String,
        /// Final time.
        #[arg(long, allow_hyphen_values = true)]
        t: String,
        /// Initial rotation: 9 numbers (row-major) or a quaternion (q₁,q₂,q₃,q₄), comma-separated.
        #[arg(long, allow_hyphen_values = true)]
        q0: Option<String>,
        /// Working precision in bits.
        #[arg(long)]
        precision: Option<u32>,
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Step budget.
        #[arg(long)]
        max_steps: Option<usize>,
        /// Wall-clock budget in seconds.
        #[arg(long, allow_hyphen_values = true, default_value_t = 600.0)]
        timeout: f64,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
    /// Run every claim's convergence study: the verification report.
    Verify {
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
        /// Short studies (fewer points).
        #[arg(long)]
        quick: bool,
        /// Exit with status 1 when a claim is refuted.
        #[arg(long)]
        strict: bool,
        /// Only the claims whose id starts with this.
        #[arg(long)]
        only: Option<String>,
        /// Also print the power of every study: the smallest relative change
        /// of each prediction, and the sign flips of its components, that the
        /// same measurements refute (JSON always carries it as `power`).
        #[arg(long)]
        power: bool,
        /// Prove the period claims at the points that decide them: the
        /// period enclosed by a validated integration (`prove-orbit`) in f64
        /// balls, hence the printed formula's relative error, shown as
        /// `proved` / `refuted (proved)` against the bound of section 6.
        #[arg(long)]
        certify: bool,
        /// Wall-clock budget in seconds for all integrations of the command;
        /// when it runs out, the remaining points are `inconclusive` (timeout).
        #[arg(long, allow_hyphen_values = true, default_value_t = 3600.0)]
        timeout: f64,
        /// Step budget of each integration (default: 5·10⁷).
        #[arg(long)]
        max_steps: Option<usize>,
    },
    /// Check one claim at one point.
    Check {
        /// Claim id (see `magswim claims`).
        claim: String,
        /// Mason number a.
        #[arg(long, allow_hyphen_values = true)]
        a: f64,
        /// Cone angle ψ.
        #[arg(long, allow_hyphen_values = true)]
        psi: f64,
        /// Expansion parameter ε (claims that have one).
        #[arg(long, allow_hyphen_values = true)]
        eps: Option<f64>,
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Start the accuracy ladder at this precision (bits; > 53 means MPFR).
        #[arg(long)]
        precision: Option<u32>,
        /// Wall-clock budget in seconds for all integrations of the command;
        /// when it runs out, the remaining points are `inconclusive` (timeout).
        #[arg(long, allow_hyphen_values = true, default_value_t = 600.0)]
        timeout: f64,
        /// Step budget of each integration (default: 5·10⁷).
        #[arg(long)]
        max_steps: Option<usize>,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
    /// Continue a branch of periodic orbits in ψ (--a A --psi-from X --psi-to Y) or in a (--psi P --a-from A0 --a-to A1).
    Continue(orbits::ContinueArgs),
    /// Draw the paper's figures (and ours) as SVG or PNG files.
    Figures {
        /// Output directory.
        #[arg(long, default_value = "figures")]
        out: std::path::PathBuf,
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// svg or png.
        #[arg(long, value_enum, default_value = "svg")]
        format: FigureFormat,
        /// Fewer points per curve (for tests).
        #[arg(long)]
        quick: bool,
        /// Draw only the figures whose name starts with this.
        #[arg(long)]
        only: Option<String>,
        /// Wall-clock budget in seconds for all integrations of the command;
        /// when it runs out, the figure being drawn fails with a timeout error.
        #[arg(long, allow_hyphen_values = true, default_value_t = 3600.0)]
        timeout: f64,
        /// Step budget of each integration (default: 5·10⁷).
        #[arg(long)]
        max_steps: Option<usize>,
    },
    /// All relative equilibria at (a, ψ), with their stability.
    Equilibria {
        /// Mason number a.
        #[arg(long, allow_hyphen_values = true)]
        a: f64,
        /// Cone angle ψ.
        #[arg(long, allow_hyphen_values = true)]
        psi: f64,
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
    /// The long-time campaign: classify random initial orientations on an (a, ψ) grid.
    Campaign(campaign_cmd::CampaignArgs),
    /// Prove the periodic orbit at (a, ψ): existence, uniqueness in a box of a section, enclosures of its period and Floquet multipliers.
    ProveOrbit(prove_orbit_cmd::ProveOrbitArgs),
    /// The claims over a population of random swimmers, sharded; `survey merge`, `survey report`.
    Survey(survey_cmd::SurveyArgs),
    /// Mean swimming velocity at (a, ψ), or the step-out curves (--figure).
    Speed(geometry::SpeedArgs),
    /// The exact proofs: what is proved for every swimmer, with the sizes of
    /// the polynomials and the time of each proof.
    Prove {
        /// Only the steps whose claim id starts with this.
        claim: Option<String>,
        /// Output format (table or json).
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
    /// The paper's misprints established by the verdicts and the proofs.
    Errata {
        /// markdown or json.
        #[arg(long, value_enum, default_value = "markdown")]
        format: ErrataFormat,
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Short studies (fewer points).
        #[arg(long)]
        quick: bool,
        /// Write to this file instead of stdout.
        #[arg(long)]
        out: Option<std::path::PathBuf>,
    },
    /// List the claims.
    Claims {
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
}

/// Errata format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ErrataFormat {
    /// Markdown (the text of docs/errata.md).
    Markdown,
    /// JSON.
    Json,
}

/// Figure file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FigureFormat {
    /// SVG.
    Svg,
    /// PNG.
    Png,
}

#[derive(Subcommand, Debug)]
pub enum SwimmerCmd {
    /// σ₁, σ₂, ι, ζ, the β and η frames, A and det A.
    Show {
        /// Shipped swimmer name or path.
        #[arg(long, default_value = "paper-helix")]
        swimmer: String,
        /// Output format.
        #[arg(long, value_enum, default_value = "table")]
        format: Format,
    },
    /// The shipped swimmers.
    List,
    /// Write a validated swimmer file from a plain 6×6 matrix, or from a shape
    /// (drag matrix computed by the Stokes solver), and a moment.
    New(swimmers_new::NewArgs),
    /// Compare the drag matrix computed from a swimmer's [geometry] with the one it gives.
    Compare(geometry::CompareArgs),
}

/// Parses the arguments and runs the command; returns the exit status.
pub fn run() -> anyhow::Result<i32> {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand) {
                let _ = e.print();
                return Ok(if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand { 2 } else { 0 });
            }
            // one line: clap's first line without its "error: " prefix
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("bad arguments").trim_start_matches("error: ");
            anyhow::bail!("{first} (see magswim --help)");
        }
    };
    progress::set_quiet(cli.quiet);
    commands::dispatch(cli.command)
}
