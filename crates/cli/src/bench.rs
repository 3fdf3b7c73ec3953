//! `hardpoint bench`: time the core from the command line.

use crate::error::CliError;
use hardpoint_characteristics::{Context, DesignBatch, RideModel};
use hardpoint_kinematics::{Corner, Hardpoint, Hardpoints, Suspension};
use hardpoint_optim::{LocalProblem, Problem, SuspensionProblem};
use hardpoint_simd as simd;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `hardpoint bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML), or a problem file (one with a `suspension = …` key): then each
    /// evaluation is one objective-and-constraints evaluation of the problem at its start
    /// point, what an optimiser pays per candidate design.
    pub file: PathBuf,
    /// Number of evaluations.
    #[arg(long, default_value_t = 1_000_000)]
    pub evals: u64,
    /// For a suspension file: evaluate four designs per call (`DesignBatch`: the file's
    /// corner with its upper ball joint 0, 1, 2 and 3 mm higher), as an optimiser's finite
    /// differences do, and print the time per design.
    #[arg(long)]
    pub batch: bool,
    /// For a suspension file with an `[actuation]` or `[anti_roll_bar]`: add to each
    /// evaluation the linkage (prepared from the corner) and every ride characteristic at the
    /// same three positions, to compare with the evaluation without them.
    #[arg(long)]
    pub ride: bool,
}

/// Whether the file is a problem file: a top-level `suspension = …` key.
pub fn is_problem_file(path: &Path) -> bool {
    std::fs::read_to_string(path).is_ok_and(|text| {
        text.lines().any(|l| {
            l.trim_start()
                .strip_prefix("suspension")
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
    })
}

pub fn run(args: Args) -> Result<(), CliError> {
    if is_problem_file(&args.file) {
        return run_problem(&args);
    }
    if std::fs::read_to_string(&args.file).is_ok_and(|t| hardpoint_car::is_car_file(&t)) {
        return run_car(&args);
    }
    let susp = Suspension::load(&args.file)?;
    let file = args.file.display().to_string();
    let hp = susp
        .corner_hardpoints()
        .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let side = susp
        .side()
        .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let travel = susp.analysis.travel;
    let at = susp.analysis.travel_at;
    if args.batch {
        return run_batch(&args, &susp, &hp, side);
    }
    // One evaluation = what an optimiser pays per candidate: prepare the corner from its
    // hardpoints, solve the down and up poses (roll), compute every characteristic at all three.
    // As the optimiser does it (`SuspensionProblem::evaluate`): in the processor's best
    // instruction set (`simd::dispatch`), the results borrowed where they were made, not moved.
    let eval = |hp| -> Result<f64, CliError> {
        simd::dispatch(
            #[inline(always)]
            |_| {
                let corner = Corner::new(hp, side, susp.wheel.radius);
                let corner = match &corner {
                    Ok(c) => c,
                    Err(e) => return Err(CliError::input(format!("{file}: {e}"))),
                };
                let ctx = Context::new(corner, susp.axle, &susp.vehicle);
                let all = ctx.roll3(corner, travel, at);
                // Every characteristic is used (an optimiser reads any of them): without this the
                // compiler, which sees the whole evaluation inlined, would drop the unused ones.
                let sum = match black_box(&all) {
                    Ok([d, r, u]) => d.camber + r.caster + u.toe,
                    Err(e) => return Err(CliError::input(format!("{file}: {e}"))),
                };
                if !args.ride {
                    return Ok(sum);
                }
                let model = match RideModel::new(&susp, corner) {
                    Ok(Some(m)) => m,
                    Ok(None) => {
                        return Err(CliError::input(format!(
                            "{file}: --ride needs an [actuation] or [anti_roll_bar] in the file"
                        )));
                    }
                    Err(e) => return Err(CliError::input(format!("{file}: {e}"))),
                };
                match black_box(model.roll3(corner, travel, at)) {
                    Ok([d, r, u]) => Ok(sum
                        + d.motion_ratio.unwrap_or(0.0)
                        + r.wheel_rate.unwrap_or(0.0)
                        + u.arb_wheel_rate.unwrap_or(0.0)),
                    Err(e) => Err(CliError::input(format!("{file}: {e}"))),
                }
            },
        )
    };
    eval(&hp)?;
    let (elapsed, ns) = time(args.evals, || eval(black_box(&hp)))?;
    crate::output::emit(
        None,
        &format!(
            "{}: {} evaluations (prepare corner + 3 roll poses at ±{travel} mm ({}) + every characteristic{}) in {:.3} s: {ns:.1} ns per evaluation ({})\n",
            file,
            args.evals,
            at,
            if args.ride {
                " + linkage + every ride characteristic"
            } else {
                ""
            },
            elapsed.as_secs_f64(),
            simd::isa().name()
        ),
    )
}

/// `hardpoint bench SUSPENSION.toml --batch`: N designs' evaluations, four per
/// [`DesignBatch::roll3`] call.
fn run_batch(
    args: &Args,
    susp: &Suspension,
    hp: &Hardpoints,
    side: hardpoint_kinematics::Side,
) -> Result<(), CliError> {
    let file = args.file.display().to_string();
    let (travel, at) = (susp.analysis.travel, susp.analysis.travel_at);
    let designs: Vec<Hardpoints> = (0..4)
        .map(|i| {
            let mut d = *hp;
            d[Hardpoint::Uca3].z += f64::from(i);
            d
        })
        .collect();
    let batch = DesignBatch::new(side, susp.wheel.radius, susp.axle, &susp.vehicle);
    let mut out = batch.roll3_all(&designs, travel, at);
    if let Some(Err(e)) = out.iter().find(|r| r.is_err()) {
        return Err(CliError::input(format!("{file}: {e}")));
    }
    let calls = args.evals.div_ceil(4);
    let (elapsed, ns) = time(calls, || {
        batch.roll3(black_box(&designs), black_box(travel), at, &mut out);
        Ok(match black_box(&out)[0] {
            Ok([d, _, _]) => d.camber,
            Err(_) => 0.0,
        })
    })?;
    crate::output::emit(
        None,
        &format!(
            "{file}: {} evaluations (4 designs per call: prepare corner + 3 roll poses at ±{travel} mm ({at}) + every characteristic) in {:.3} s: {:.1} ns per evaluation ({})\n",
            4 * calls,
            elapsed.as_secs_f64(),
            ns / 4.0,
            simd::isa().name()
        ),
    )
}

/// `hardpoint bench PROBLEM.toml`: N evaluations of the objective and every constraint
/// ([`SuspensionProblem::evaluate`]) at the problem's start point.
fn run_problem(args: &Args) -> Result<(), CliError> {
    let file = args.file.display().to_string();
    let problem = Problem::load(&args.file)?;
    let sp =
        SuspensionProblem::new(&problem).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let x = sp.start_point();
    let mut g = vec![0.0; sp.n_constraints()];
    let f = sp.evaluate(&x, &mut g);
    if g[0] < 0.0 {
        let why = sp.evaluate_design(&x).failure.unwrap_or_default();
        return Err(CliError::input(format!(
            "{file}: the start point cannot be evaluated: {why}"
        )));
    }
    let (elapsed, ns) = time(args.evals, || {
        Ok(sp.evaluate(black_box(&x), black_box(&mut g)))
    })?;
    crate::output::emit(
        None,
        &format!(
            "{file}: {} evaluations of the objective ({f:.6} at the start point) and {} constraints ({} terms, {} free coordinates) in {:.3} s: {ns:.1} ns per evaluation ({})\n",
            args.evals,
            sp.n_constraints(),
            problem.terms.len(),
            sp.dim(),
            elapsed.as_secs_f64(),
            simd::isa().name()
        ),
    )
}

/// Runs `eval` `n` times, summing its results into `black_box` so nothing is optimised away;
/// returns the elapsed time and the nanoseconds per call.
/// Body roll of the car evaluation's rolled positions (deg).
const CAR_ROLL: f64 = 2.0;

/// `hardpoint bench CAR.toml`: one evaluation = what a car optimiser pays per candidate:
/// prepare the car from its two corners, put it in three positions (rolled −2°, at rest,
/// rolled +2°: all four wheels on the ground, every characteristic, the car keys) and take
/// the ride characteristics of every wheel, the roll balance and the pitch balance.
fn run_car(args: &Args) -> Result<(), CliError> {
    let file = args.file.display().to_string();
    let err = |e: &dyn std::fmt::Display| CliError::input(format!("{file}: {e}"));
    let car_file = hardpoint_car::CarFile::load(&args.file)?;
    let eval = |f: &hardpoint_car::CarFile| -> Result<f64, CliError> {
        let car = hardpoint_car::Car::new(f.clone()).map_err(|e| err(&e))?;
        let mut sum = 0.0;
        for roll in [-CAR_ROLL, 0.0, CAR_ROLL] {
            let m = hardpoint_car::CarMotion {
                roll,
                ..Default::default()
            };
            let p = car.position(&m).map_err(|e| err(&e))?;
            sum += p.wheels[1].characteristics.camber + p.steering_ratio.unwrap_or(0.0);
            for r in car.rides(&p.wheels).into_iter().flatten() {
                sum += r.map_err(|e| err(&e))?.ride.wheel_rate.unwrap_or(0.0);
            }
        }
        let roll = car.roll_balance().map_err(|e| err(&e))?;
        let pitch = car.pitch_balance().map_err(|e| err(&e))?;
        Ok(sum + roll.lltd_front.unwrap_or(0.0) + pitch.pitch_gradient_braking.unwrap_or(0.0))
    };
    eval(&car_file)?;
    let (elapsed, ns) = time(args.evals, || eval(black_box(&car_file)))?;
    crate::output::emit(
        None,
        &format!(
            "{file}: {} car evaluations (prepare the car + 3 positions (roll ±{CAR_ROLL}°) with every wheel and ride characteristic + roll and pitch balance) in {:.3} s: {ns:.1} ns per evaluation ({})\n",
            args.evals,
            elapsed.as_secs_f64(),
            simd::isa().name()
        ),
    )
}

fn time(
    n: u64,
    mut eval: impl FnMut() -> Result<f64, CliError>,
) -> Result<(std::time::Duration, f64), CliError> {
    let start = Instant::now();
    let mut acc = 0.0;
    for _ in 0..n {
        acc += eval()?;
    }
    let elapsed = start.elapsed();
    black_box(acc);
    Ok((elapsed, elapsed.as_secs_f64() * 1e9 / n.max(1) as f64))
}
