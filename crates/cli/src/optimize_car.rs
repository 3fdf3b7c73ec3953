//! `hardpoint optimize CAR-PROBLEM.toml`: a problem on a whole car (both axles' hardpoints).

use crate::error::CliError;
use crate::optimize::{Args, limits_text, run_lines, solve};
use crate::output::{self, fixed};
use hardpoint_optim::{CarProblem, Outcome};
use std::fmt::Write as _;
use std::path::Path;

/// Runs the car problem `args.problem`.
pub fn run(args: &Args) -> Result<(), CliError> {
    for (flag, given) in [
        ("--out", args.out.is_some()),
        ("--json", args.json.is_some()),
    ] {
        if given {
            return Err(CliError::input(format!(
                "{}: {flag} is not available for a car problem yet; the summary and --best DIR are",
                args.problem.display()
            )));
        }
    }
    let cp = CarProblem::load(&args.problem)?;
    let (outcome, _) = solve(&cp, args)?;
    if let (Some(dir), Some(best)) = (&args.best, outcome.best()) {
        write_design(&cp, &best.result.x, dir)?;
    }
    let file = args.problem.display().to_string();
    output::emit(None, &summary(&file, &cp, &outcome, &args.backend))
}

/// Writes the design `x` into the folder `dir`: `front.toml`, `rear.toml` and a `car.toml`
/// that names them (every file atomically; the folder is made if missing).
fn write_design(cp: &CarProblem, x: &[f64], dir: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::input(format!("{}: cannot make the folder: {e}", dir.display())))?;
    let design = cp.design(x);
    let car_text = std::fs::read_to_string(cp.car_path())
        .map_err(|e| CliError::input(format!("{}: {e}", cp.car_path().display())))?;
    let mut car: toml::Table = toml::from_str(&car_text)
        .map_err(|e| CliError::input(format!("{}: {e}", cp.car_path().display())))?;
    car.insert("front".into(), "front.toml".into());
    car.insert("rear".into(), "rear.toml".into());
    let car_out =
        toml::to_string(&car).map_err(|e| CliError::Internal(format!("car.toml: {e}")))?;
    output::write_file(
        &dir.join("front.toml"),
        design.front.to_toml_string().as_bytes(),
    )?;
    output::write_file(
        &dir.join("rear.toml"),
        design.rear.to_toml_string().as_bytes(),
    )?;
    output::write_file(&dir.join("car.toml"), car_out.as_bytes())
}

/// The summary printed at the end.
fn summary(file: &str, cp: &CarProblem, out: &Outcome, backend: &str) -> String {
    let mut s = run_lines(file, backend, out);
    let Some(best) = out.best() else {
        let _ = writeln!(s, "no run finished");
        return s;
    };
    let e = cp.evaluate_design(&best.result.x);
    if let Some(why) = &e.failure {
        let _ = writeln!(s, "the best design does not evaluate: {why}");
        return s;
    }
    let _ = writeln!(
        s,
        "best: run {}, objective {:.6}{}",
        best.start,
        best.result.f,
        if best.feasible {
            ""
        } else {
            " (misses a limit)"
        }
    );
    for (t, v, bound) in cp.missed_limits(&best.result.x) {
        let _ = writeln!(
            s,
            "  misses: {} = {} (limits {}; by {})",
            t.label(),
            fixed(v, 4),
            limits_text(t.min, t.max),
            fixed((v - bound).abs(), 4)
        );
    }
    let _ = writeln!(s, "\nbest design, term by term:");
    let _ = writeln!(
        s,
        "{:<48} {:>11} {:>11} {:>18}",
        "term", "value", "target", "limits"
    );
    for (t, v) in cp.terms().iter().zip(&e.values) {
        let _ = writeln!(
            s,
            "{:<48} {:>11} {:>11} {:>18}",
            t.label(),
            v.map_or("—".into(), |v| fixed(v, 4)),
            t.target.map_or("—".into(), |v| fixed(v, 4)),
            limits_text(t.min, t.max)
        );
    }
    let _ = writeln!(s, "\nfree coordinates (each corner file's frame, mm):");
    for (v, x) in cp.variables().iter().zip(&best.result.x) {
        let start = cp.start_point();
        let i = cp
            .variables()
            .iter()
            .position(|w| w == v)
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "  {:<16} {:>10}   (start {})",
            v.label(),
            fixed(*x, 3),
            fixed(start[i], 3)
        );
    }
    s
}
