//! `hardpoint tolerance`: Monte Carlo of the characteristics under manufacturing tolerances.

use crate::error::CliError;
use crate::output::{self, Report, fixed, num};
use crate::sens::{load_model, mode, position_key, positions, select};
use hardpoint_guidance::Model;
use hardpoint_guidance::tolerance::{Distribution, Shape, Spread, Tolerances, spread};
use hardpoint_kinematics::Hardpoint;
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `hardpoint tolerance`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (every characteristic at its down / reference / up positions), or a
    /// problem file (its terms, and the share of samples outside its limits). Every hardpoint
    /// coordinate scatters.
    pub file: PathBuf,
    /// Tolerance of every point (mm): the half-width of a uniform error, or three standard
    /// deviations of a normal one.
    #[arg(long, default_value_t = 0.5)]
    pub tolerance: f64,
    /// Per-point tolerances (mm) replacing --tolerance, e.g. `LCA1=0.2,UCA3=0.1`.
    #[arg(long)]
    pub per_point: Option<String>,
    /// Number of samples.
    #[arg(long, default_value_t = 10_000)]
    pub samples: usize,
    /// Seed of the samples (the same seed gives the same result).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Distribution of the errors.
    #[arg(long, value_enum, default_value_t = Dist::Uniform)]
    pub distribution: Dist,
    /// The tolerance bounds each point's distance from nominal (a ball) rather than each
    /// coordinate (a box).
    #[arg(long)]
    pub spherical: bool,
    /// Only this characteristic (key as in files).
    #[arg(long)]
    pub characteristic: Option<String>,
    /// Only this position: down, reference or up.
    #[arg(long)]
    pub position: Option<String>,
    /// How many contributing coordinates the table lists per characteristic.
    #[arg(long, default_value_t = 3)]
    pub top: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Report::Table)]
    pub format: Report,
    /// Write the output to this file (atomically) instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The distribution of `--distribution`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Dist {
    /// Uniform within the tolerance.
    Uniform,
    /// Normal, the tolerance being three standard deviations.
    Normal,
}

/// Parses `LCA1=0.2,UCA3=0.1`.
fn per_point(s: &str) -> Result<Vec<(Hardpoint, f64)>, CliError> {
    let bad = |m: String| CliError::input(format!("--per-point: {m}"));
    s.split(',')
        .map(|item| {
            let (p, t) = item
                .split_once('=')
                .ok_or_else(|| bad(format!("`{item}`: expected POINT=MM, e.g. LCA1=0.2")))?;
            let p: Hardpoint = p.trim().parse().map_err(|e| bad(format!("{e}")))?;
            let t = crate::args::parse_number(t).map_err(|e| bad(format!("{p}: {e}")))?;
            Ok((p, t))
        })
        .collect()
}

pub fn run(args: Args) -> Result<(), CliError> {
    let file = args.file.display().to_string();
    let (model, _) = load_model(&args.file, true)?;
    let model = select(
        &model,
        args.characteristic.as_deref(),
        args.position.as_deref(),
    )?;
    let tol = Tolerances {
        tolerance: args.tolerance,
        per_point: args
            .per_point
            .as_deref()
            .map(per_point)
            .transpose()?
            .unwrap_or_default(),
        distribution: match args.distribution {
            Dist::Uniform => Distribution::Uniform,
            Dist::Normal => Distribution::Normal,
        },
        shape: if args.spherical {
            Shape::Spherical
        } else {
            Shape::PerCoordinate
        },
        samples: args.samples,
        seed: args.seed,
    };
    let s = spread(&model, &tol).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let text = match args.format {
        Report::Table => table(&model, &tol, &s, args.top),
        Report::Json => {
            let mut t = serde_json::to_string_pretty(&to_json(&model, &tol, &s))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            t.push('\n');
            t
        }
    };
    output::emit(args.out.as_deref(), &text)
}

fn describe(tol: &Tolerances) -> String {
    let dist = match (tol.distribution, tol.shape) {
        (Distribution::Uniform, Shape::PerCoordinate) => "uniform per coordinate",
        (Distribution::Uniform, Shape::Spherical) => "uniform in a ball per point",
        (Distribution::Normal, _) => "normal (tolerance = 3σ)",
    };
    let overrides: String = tol
        .per_point
        .iter()
        .map(|(p, t)| format!(", {p} {t} mm"))
        .collect();
    format!(
        "±{} mm{overrides}, {dist}, {} samples, seed {}",
        tol.tolerance, tol.samples, tol.seed
    )
}

fn table(model: &Model, tol: &Tolerances, s: &Spread, top: usize) -> String {
    let problem = model.problem();
    let coords: Vec<String> = model.coordinates().iter().map(|v| v.label()).collect();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} — manufacturing tolerances {}; {} samples did not assemble",
        problem.name,
        describe(tol),
        s.failed
    );
    let _ = writeln!(
        out,
        "(std: the samples'; first-order: from the sensitivities; contributors: share of the first-order variance)"
    );
    for p in positions(model) {
        let _ = writeln!(
            out,
            "\n{p} (travel {} mm, {})",
            fixed(p.travel(problem.travel), 1),
            mode(problem.mode)
        );
        let _ = writeln!(
            out,
            "  {:<22} {:<5} {:>11} {:>11} {:>10} {:>11} {:>11} {:>8} {:>10}  contributors",
            "characteristic",
            "unit",
            "nominal",
            "mean",
            "std",
            "p01",
            "p99",
            "outside",
            "1st order"
        );
        for (i, t) in model.terms().iter().enumerate() {
            if t.position != p {
                continue;
            }
            let r = &s.terms[i];
            let outside = r
                .outside
                .map_or_else(|| "—".to_string(), |o| format!("{}%", fixed(100.0 * o, 1)));
            let contributors = r
                .contributions
                .iter()
                .take(top)
                .map(|c| format!("{} {}%", coords[c.coordinate], fixed(100.0 * c.share, 0)))
                .collect::<Vec<_>>()
                .join(", ");
            let _ = writeln!(
                out,
                "  {:<22} {:<5} {:>11} {:>11} {:>10} {:>11} {:>11} {:>8} {:>10}  {contributors}",
                t.characteristic.key(),
                t.characteristic.unit(),
                fixed(r.nominal, 4),
                fixed(r.mean, 4),
                fixed(r.std, 4),
                fixed(r.p01, 4),
                fixed(r.p99, 4),
                outside,
                fixed(r.predicted_std, 4),
            );
        }
    }
    out
}

fn to_json(model: &Model, tol: &Tolerances, s: &Spread) -> Value {
    let problem = model.problem();
    let coords: Vec<String> = model.coordinates().iter().map(|v| v.label()).collect();
    let positions: Vec<Value> = positions(model)
        .into_iter()
        .map(|p| {
            let mut ch = Map::new();
            for (i, t) in model.terms().iter().enumerate() {
                if t.position != p {
                    continue;
                }
                let r = &s.terms[i];
                ch.insert(
                    t.characteristic.key().to_string(),
                    json!({
                        "nominal": num(r.nominal),
                        "mean": num(r.mean),
                        "std": num(r.std),
                        "p01": num(r.p01),
                        "p99": num(r.p99),
                        "outside": r.outside.map_or(Value::Null, num),
                        "first_order_std": num(r.predicted_std),
                        "contributors": r.contributions.iter().map(|c| json!({
                            "coordinate": coords[c.coordinate],
                            "share": num(c.share),
                            "derivative": num(c.derivative),
                            "sampled_slope": num(c.sampled),
                        })).collect::<Vec<_>>(),
                    }),
                );
            }
            json!({
                "position": position_key(p),
                "travel": num(p.travel(problem.travel)),
                "characteristics": ch,
            })
        })
        .collect();
    json!({
        "name": problem.name,
        "frame": problem.suspension.frame.name(),
        "mode": mode(problem.mode),
        "tolerance": num(tol.tolerance),
        "per_point": tol.per_point.iter().map(|(p, t)| (p.to_string(), num(*t))).collect::<Map<_, _>>(),
        "distribution": match tol.distribution { Distribution::Uniform => "uniform", Distribution::Normal => "normal" },
        "shape": match tol.shape { Shape::PerCoordinate => "per_coordinate", Shape::Spherical => "spherical" },
        "samples": tol.samples,
        "seed": tol.seed,
        "failed": s.failed,
        "positions": positions,
    })
}
