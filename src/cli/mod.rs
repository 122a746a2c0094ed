//! Command-line parsing and the commands.
//!
//! This file holds the command tree ([`Cli`], [`Command`]) and the
//! dispatch; each command's arguments (`PeriodArgs`, …) and its `run` live
//! in its own `*_cmd.rs` file; the argument groups several commands share
//! (`--swimmer`, `--timeout`/`--max-steps`, `--a`/`--psi`, the formats) in
//! [`args`], and the progress display in [`progress`]. Dependencies go one
//! way: this file → the command files → `args` and `progress`.

mod args;
mod campaign_cmd;
mod check_cmd;
mod continue_cmd;
mod costs;
mod equilibria_cmd;
mod figures_cmd;
mod period_cmd;
mod progress;
mod proofs_cmd;
mod prove_orbit_cmd;
mod simulate_cmd;
mod speed_cmd;
mod survey_cmd;
mod swimmer_cmd;
mod swimmer_new_cmd;
mod text;
mod verify_cmd;

use clap::{Parser, Subcommand};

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

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Show or create swimmers.
    Swimmer(swimmer_cmd::SwimmerArgs),
    /// Measure the SO(3) period of the motion at (a, ψ).
    Period(period_cmd::PeriodArgs),
    /// Integrate from Q(0) = I (or --q0) to t = T and print Q(T).
    Simulate(simulate_cmd::SimulateArgs),
    /// Run every claim's convergence study: the verification report.
    Verify(verify_cmd::VerifyArgs),
    /// Check one claim at one point.
    Check(check_cmd::CheckArgs),
    /// Continue a branch of periodic orbits in ψ (--a A --psi-from X --psi-to Y) or in a (--psi P --a-from A0 --a-to A1).
    Continue(continue_cmd::ContinueArgs),
    /// Draw the paper's figures (and ours) as SVG or PNG files.
    Figures(figures_cmd::FiguresArgs),
    /// All relative equilibria at (a, ψ), with their stability.
    Equilibria(equilibria_cmd::EquilibriaArgs),
    /// The long-time campaign: classify random initial orientations on an (a, ψ) grid.
    Campaign(campaign_cmd::CampaignArgs),
    /// Prove the periodic orbit at (a, ψ): existence, uniqueness in a box of a section, enclosures of its period and Floquet multipliers.
    ProveOrbit(prove_orbit_cmd::ProveOrbitArgs),
    /// The claims over a population of random swimmers, sharded; `survey merge`, `survey report`.
    Survey(survey_cmd::SurveyArgs),
    /// Mean swimming velocity at (a, ψ), or the step-out curves (--figure).
    Speed(speed_cmd::SpeedArgs),
    /// The exact proofs: what is proved for every swimmer, with the sizes of
    /// the polynomials and the time of each proof.
    Prove(proofs_cmd::ProveArgs),
    /// The paper's misprints established by the verdicts and the proofs.
    Errata(proofs_cmd::ErrataArgs),
    /// List the claims.
    Claims(check_cmd::ClaimsArgs),
}

/// Runs one command; returns the exit status.
fn dispatch(command: Command) -> anyhow::Result<i32> {
    match command {
        Command::Swimmer(args) => swimmer_cmd::run(args),
        Command::Period(args) => period_cmd::run(args),
        Command::Simulate(args) => simulate_cmd::run(args),
        Command::Verify(args) => verify_cmd::run(args),
        Command::Check(args) => check_cmd::run(args),
        Command::Continue(args) => continue_cmd::run(args),
        Command::Figures(args) => figures_cmd::run(args),
        Command::Equilibria(args) => equilibria_cmd::run(args),
        Command::Campaign(args) => campaign_cmd::run(args),
        Command::ProveOrbit(args) => prove_orbit_cmd::run(args),
        Command::Survey(args) => survey_cmd::run(args),
        Command::Speed(args) => speed_cmd::run(args),
        Command::Prove(args) => proofs_cmd::prove(args),
        Command::Errata(args) => proofs_cmd::errata(args),
        Command::Claims(args) => check_cmd::claims(args),
    }
}

/// Parses the arguments and runs the command; returns the exit status.
pub fn run() -> anyhow::Result<i32> {
    // clap's own rendering of a bad command line: what is wrong (the
    // missing argument by name, "did you mean", the allowed values) and the
    // usage of the subcommand; help and version go to stdout with status 0,
    // errors to stderr with status 2
    let cli = Cli::try_parse().unwrap_or_else(|e| e.exit());
    progress::set_quiet(cli.quiet);
    dispatch(cli.command)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_tree_is_consistent() {
        Cli::command().debug_assert();
    }
}
