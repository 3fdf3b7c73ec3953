//! `hardpoint sens`: the sensitivities of the characteristics to the hardpoint coordinates.

use crate::error::CliError;
use crate::output::{self, Report, num};
use hardpoint_guidance::{Directions, Jacobian, Model, directions, jacobian, rank};
use hardpoint_kinematics::Suspension;
use hardpoint_optim::{PositionSpec, Problem, TermKey};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `hardpoint sens`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (every characteristic at its down / reference / up positions w.r.t. all
    /// 30 hardpoint coordinates), or a problem file (its terms w.r.t. its free coordinates,
    /// and the singular value decomposition of their scaled Jacobian).
    pub file: PathBuf,
    /// Only this characteristic (key as in files, e.g. `camber`).
    #[arg(long)]
    pub characteristic: Option<String>,
    /// Only this position: down, reference or up.
    #[arg(long)]
    pub position: Option<String>,
    /// How many coordinates and grouped moves the table lists per characteristic.
    #[arg(long, default_value_t = 5)]
    pub top: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Report::Table)]
    pub format: Report,
    /// Write the output to this file (atomically) instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The model of a suspension or problem file (problem files have a `suspension = …` key) and
/// whether it is a problem's; a problem's terms are functions of its free coordinates, or of
/// all 30 with `all_coordinates`.
pub fn load_model(path: &Path, all_coordinates: bool) -> Result<(Model, bool), CliError> {
    let file = path.display().to_string();
    let input = |e: &dyn std::fmt::Display| CliError::input(format!("{file}: {e}"));
    if crate::bench::is_problem_file(path) {
        let problem = Problem::load(path)?;
        for w in &problem.warnings {
            eprintln!("hardpoint: warning: {file}: {w}");
        }
        let model = if all_coordinates {
            Model::of_problem_all_coordinates(&problem)
        } else {
            Model::of_problem(&problem)
        };
        Ok((model.map_err(|e| input(&e))?, true))
    } else {
        let susp = Suspension::load(path)?;
        Ok((Model::of_suspension(&susp).map_err(|e| input(&e))?, false))
    }
}

/// The model with only the terms of `characteristic` at `position` (each if given).
pub fn select(
    model: &Model,
    characteristic: Option<&str>,
    position: Option<&str>,
) -> Result<Model, CliError> {
    let key = characteristic
        .map(|k| {
            k.parse::<TermKey>()
                .map_err(|e| CliError::input(format!("--characteristic: {e}")))
        })
        .transpose()?;
    let position = position
        .map(|p| match p.trim().to_ascii_lowercase().as_str() {
            "down" => Ok(PositionSpec::Down),
            "reference" | "ref" => Ok(PositionSpec::Reference),
            "up" => Ok(PositionSpec::Up),
            other => Err(CliError::input(format!(
                "--position: `{other}`: expected down, reference or up"
            ))),
        })
        .transpose()?;
    if key.is_none() && position.is_none() {
        return Ok(model.clone());
    }
    model
        .retain(|t| {
            key.is_none_or(|k| t.characteristic == k) && position.is_none_or(|p| t.position == p)
        })
        .map_err(|_| {
            CliError::input(format!(
                "no term {}{} in this file",
                characteristic.unwrap_or("(any characteristic)"),
                position.map_or(String::new(), |p| format!(" at {p}"))
            ))
        })
}

pub fn run(args: Args) -> Result<(), CliError> {
    let file = args.file.display().to_string();
    let (model, is_problem) = load_model(&args.file, false)?;
    let model = select(
        &model,
        args.characteristic.as_deref(),
        args.position.as_deref(),
    )?;
    let j =
        jacobian(&model, &model.design()).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let dec = if is_problem {
        Some(decompose(&model, &j).map_err(|e| CliError::input(format!("{file}: {e}")))?)
    } else {
        None
    };
    let text = match args.format {
        Report::Table => table(&model, &j, dec.as_ref(), args.top),
        Report::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&model, &j, dec.as_ref()))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
    };
    output::emit(args.out.as_deref(), &text)
}

/// The decomposition of the Jacobian scaled by each term's bell width (rows) and 1 mm
/// (columns).
fn decompose(model: &Model, j: &Jacobian) -> Result<Directions, hardpoint_guidance::GuidanceError> {
    let widths: Vec<f64> = model.terms().iter().map(|t| t.width).collect();
    directions(j, &widths, &vec![1.0; model.coordinates().len()])
}

/// The positions of the terms, in the order they first appear.
pub fn positions(model: &Model) -> Vec<PositionSpec> {
    let mut out: Vec<PositionSpec> = Vec::new();
    for t in model.terms() {
        if !out.contains(&t.position) {
            out.push(t.position);
        }
    }
    out
}

pub fn mode(m: hardpoint_kinematics::Mode) -> &'static str {
    match m {
        hardpoint_kinematics::Mode::Roll => "roll",
        hardpoint_kinematics::Mode::Bump => "bump",
    }
}

pub fn position_key(p: PositionSpec) -> String {
    match p {
        PositionSpec::Travel(_) => "travel".into(),
        other => other.to_string(),
    }
}

fn table(model: &Model, j: &Jacobian, dec: Option<&Directions>, top: usize) -> String {
    let problem = model.problem();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} — sensitivities per mm of each coordinate ({} frame); Richardson-extrapolated central differences on the exact solver",
        problem.name,
        problem.suspension.frame.name()
    );
    let show = |m: &rank::Move| format!("{} {:+.4e}", m.label, m.per_mm);
    for p in positions(model) {
        let _ = writeln!(
            out,
            "\n{p} (travel {} mm, {})",
            output::fixed(p.travel(problem.travel), 1),
            mode(problem.mode)
        );
        for (i, t) in model.terms().iter().enumerate() {
            if t.position != p {
                continue;
            }
            let coords = rank::coordinates(model, j, i);
            let groups = rank::groups(model, j, i);
            let _ = writeln!(
                out,
                "  {:<22} {:>12} {}   most: {}",
                t.characteristic.key(),
                output::fixed(j.values[i], 4),
                t.characteristic.unit(),
                coords
                    .iter()
                    .take(top)
                    .map(show)
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            if !groups.is_empty() {
                let _ = writeln!(
                    out,
                    "  {:<22} {:>12} {}   moved together: {}",
                    "",
                    "",
                    " ".repeat(t.characteristic.unit().chars().count()),
                    groups
                        .iter()
                        .take(top)
                        .map(show)
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
        }
    }
    if let Some(dec) = dec {
        let labels: Vec<String> = model.terms().iter().map(|t| t.label()).collect();
        let coords: Vec<String> = model.coordinates().iter().map(|v| v.label()).collect();
        let largest = |v: &[f64], names: &[String]| {
            let mut idx: Vec<usize> = (0..v.len()).collect();
            idx.sort_by(|&a, &b| v[b].abs().total_cmp(&v[a].abs()));
            idx.iter()
                .take(top.min(4))
                .map(|&k| format!("{:+.2} {}", v[k], names[k]))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(
            out,
            "\ndesign directions (singular values of the Jacobian scaled by each term's width, per mm):"
        );
        for d in &dec.directions {
            let _ = writeln!(
                out,
                "  σ {:>10.4e}  move {}\n               changes {}",
                d.singular_value,
                largest(&d.design, &coords),
                largest(&d.terms, &labels)
            );
        }
        if dec.unreachable.is_empty() {
            let _ = writeln!(out, "\nevery combination of the terms can be changed");
        } else {
            let _ = writeln!(
                out,
                "\ncombinations of the terms no move of the free coordinates changes (to first order):"
            );
            for u in &dec.unreachable {
                let _ = writeln!(out, "  {}", largest(u, &labels));
            }
        }
    }
    out
}

fn to_json(model: &Model, j: &Jacobian, dec: Option<&Directions>) -> Value {
    let problem = model.problem();
    let coords: Vec<String> = model.coordinates().iter().map(|v| v.label()).collect();
    let over = |v: &[f64], names: &[String]| -> Value {
        Value::Object(
            names
                .iter()
                .zip(v)
                .map(|(n, &x)| (n.clone(), num(x)))
                .collect::<Map<_, _>>(),
        )
    };
    let moves = |ms: Vec<rank::Move>| -> Value {
        ms.into_iter()
            .map(|m| json!({"move": m.label, "per_mm": num(m.per_mm)}))
            .collect()
    };
    let positions: Vec<Value> = positions(model)
        .into_iter()
        .map(|p| {
            let mut d = Map::new();
            let mut values = Map::new();
            let mut ranked = Map::new();
            for (i, t) in model.terms().iter().enumerate() {
                if t.position != p {
                    continue;
                }
                let key = t.characteristic.key().to_string();
                d.insert(key.clone(), over(&j.d[i], &coords));
                values.insert(key.clone(), num(j.values[i]));
                ranked.insert(
                    key,
                    json!({
                        "coordinates": moves(rank::coordinates(model, j, i)),
                        "groups": moves(rank::groups(model, j, i)),
                    }),
                );
            }
            json!({
                "position": position_key(p),
                "travel": num(p.travel(problem.travel)),
                "values": values,
                "d": d,
                "ranked": ranked,
            })
        })
        .collect();
    let mut v = json!({
        "name": problem.name,
        "frame": problem.suspension.frame.name(),
        "mode": mode(problem.mode),
        "method": "richardson-central-differences",
        "coordinates": coords,
        "positions": positions,
    });
    if let Some(dec) = dec {
        let labels: Vec<String> = model.terms().iter().map(|t| t.label()).collect();
        v["directions"] = json!({
            "term_scale": "width",
            "coordinate_scale_mm": 1.0,
            "directions": dec.directions.iter().map(|d| json!({
                "singular_value": num(d.singular_value),
                "design": over(&d.design, &coords),
                "terms": over(&d.terms, &labels),
            })).collect::<Vec<_>>(),
            "unreachable": dec.unreachable.iter().map(|u| over(u, &labels)).collect::<Vec<_>>(),
        });
    }
    v
}
