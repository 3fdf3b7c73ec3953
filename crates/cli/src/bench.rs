//! `hardpoint bench`: time the core from the command line.

use crate::error::CliError;
use hardpoint_characteristics::{Analyzer, Params};
use hardpoint_kinematics::{Corner, Suspension};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `hardpoint bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML).
    pub file: PathBuf,
    /// Number of evaluations.
    #[arg(long, default_value_t = 1_000_000)]
    pub evals: u64,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let susp = Suspension::load(&args.file)?;
    let file = args.file.display().to_string();
    let hp = susp
        .corner_hardpoints()
        .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let side = susp
        .side()
        .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let params = Params {
        axle: susp.axle,
        vehicle: susp.vehicle,
    };
    let travel = susp.analysis.travel;
    let at = susp.analysis.travel_at;
    // One evaluation = what an optimiser pays per candidate: prepare the corner from its
    // hardpoints, solve the down and up poses (roll), compute every characteristic at all three.
    let eval = |hp| -> Result<f64, CliError> {
        let corner = Corner::new(hp, side, susp.wheel.radius)
            .map_err(|e| CliError::input(format!("{file}: {e}")))?;
        let [d, r, u] = Analyzer::from_corner(corner, params)
            .roll3(travel, at)
            .map_err(|e| CliError::input(format!("{file}: {e}")))?;
        Ok(d.camber + r.caster + u.toe)
    };
    eval(&hp)?;
    let start = Instant::now();
    let mut acc = 0.0;
    for _ in 0..args.evals {
        acc += eval(black_box(&hp))?;
    }
    let elapsed = start.elapsed();
    black_box(acc);
    let ns = elapsed.as_secs_f64() * 1e9 / args.evals.max(1) as f64;
    println!(
        "{}: {} evaluations (prepare corner + 3 roll poses at ±{travel} mm ({}) + every characteristic) in {:.3} s: {ns:.1} ns per evaluation",
        file,
        args.evals,
        at,
        elapsed.as_secs_f64()
    );
    Ok(())
}
