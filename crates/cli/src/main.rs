//! `hardpoint`: analyse, sweep and optimise double-wishbone suspension corners.
//!
//! Exit codes: 0 success, 2 bad input or usage, 1 internal error (a bug: please report it),
//! 3 a check that `--strict` makes fail (`hardpoint check`).

mod analyze;
mod args;
mod bench;
mod car;
mod check;
mod error;
mod export;
mod fix;
mod import;
mod loads;
mod optimize;
mod optimize_car;
mod output;
mod plot;
mod report;
mod sens;
mod sweep;
mod tolerance;

use clap::{Parser, Subcommand};
use error::CliError;
use std::process::ExitCode;

/// hardpoint — find and check suspension hardpoints for double-wishbone corners.
#[derive(Parser, Debug)]
#[command(
    name = "hardpoint",
    version,
    about,
    long_about = None,
    after_help = "Exit codes: 0 success; 2 bad input or usage (the message names the file, key or argument); 1 internal error (a bug: please report it); 3 failing items of `check --strict`."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Characteristics of a suspension at a few positions (default −T, 0, +T), or of a car
    /// file (steering at steering-wheel angles and the roll balance).
    #[command(visible_alias = "analyse")]
    Analyze(analyze::Args),
    /// Time the core: N evaluations of the down/reference/up poses with every characteristic
    /// (a suspension file), or of a problem's objective and constraints (a problem file), in
    /// the processor's best instruction set (AVX2 where it has it; HARDPOINT_SIMD=baseline
    /// keeps SSE2), which the report names.
    Bench(bench::Args),
    /// Packaging over the travel × rack grid: joint misalignment, rim and link clearances,
    /// keep-out volumes, chassis-side planes (the file's `[packaging]` section, or defaults).
    Check(check::Args),
    /// Member forces (tension positive) and tube safety factors under the file's load cases
    /// (or the FS defaults).
    Loads(loads::Args),
    /// Optimise hardpoints: multi-start local search on a problem file.
    #[command(visible_alias = "optimise")]
    Optimize(optimize::Args),
    /// Run several backends on one problem with the same budget and seed.
    Compare(optimize::CompareArgs),
    /// Sensitivities: each characteristic's derivative per mm of each hardpoint coordinate
    /// (a suspension file) or of a problem's free coordinates, ranked, and for a problem the
    /// design directions and the term combinations no free move changes.
    Sens(sens::Args),
    /// Manufacturing tolerances: Monte Carlo of every characteristic (or a problem's terms)
    /// with every hardpoint off nominal; mean, spread, percentiles, share outside the limits
    /// and the coordinates that contribute most.
    Tolerance(tolerance::Args),
    /// Least-change fix: the smallest weighted move of a problem's free coordinates (bounds
    /// kept) that brings its violated limits into range, and the single or paired moves that
    /// would do it alone.
    Fix(fix::Args),
    /// Write a corner's named points and members, per pose, as CSV or STEP for CAD.
    Export(export::Args),
    /// Read a CAD or spreadsheet point table into a suspension file (what matched what on
    /// stderr).
    Import(import::Args),
    /// One self-contained HTML page for reviews: hardpoints, characteristics, curves, and a
    /// baseline beside them.
    Report(report::Args),
    /// Curves over travel, steer or the roll+steer grid, their gradients, and plots.
    Sweep(sweep::Args),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Analyze(a) => analyze::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Check(a) => check::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Report(a) => report::run(a),
        Command::Loads(a) => loads::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Compare(a) => optimize::compare(a),
        Command::Sens(a) => sens::run(a),
        Command::Tolerance(a) => tolerance::run(a),
        Command::Fix(a) => fix::run(a),
        Command::Export(a) => export::run(a),
        Command::Import(a) => import::run(a),
    }
}

fn main() -> ExitCode {
    error::install_panic_hook();
    let parsed = match std::panic::catch_unwind(Cli::try_parse) {
        Ok(p) => p,
        Err(_) => return ExitCode::from(1),
    };
    let cli = match parsed {
        Ok(c) => c,
        Err(e) => {
            // Help and version go to stdout with exit 0; usage errors exit 2.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match std::panic::catch_unwind(|| run(cli)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) => {
            eprintln!("hardpoint: {e}");
            ExitCode::from(e.exit_code())
        }
        Err(_) => ExitCode::from(1),
    }
}
