//! `hardpoint fix`: the least-change move of a problem's free coordinates that brings its
//! violated limits into range.

use crate::error::CliError;
use crate::output::{self, Report, fixed, num};
use hardpoint_guidance::Model;
use hardpoint_guidance::fix::{Alone, Fix, FixSettings, FixStatus, alone, fix};
use hardpoint_kinematics::Hardpoint;
use hardpoint_optim::Problem;
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `hardpoint fix`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Problem file: its suspension's design is fixed within its bounds.
    pub problem: PathBuf,
    /// Weights of the move's norm, e.g. `LCA3=2,UCA3.z=0.5` (a point's weight applies to its
    /// free coordinates; 1 for the others). A heavier coordinate moves less.
    #[arg(long)]
    pub weights: Option<String>,
    /// Write the fixed design as a suspension file that `hardpoint analyze` reads.
    #[arg(long)]
    pub best: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Report::Table)]
    pub format: Report,
    /// Write the output to this file (atomically) instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The weight of each of the model's coordinates from `LCA3=2,UCA3.z=0.5`.
fn weights(model: &Model, s: &str) -> Result<Vec<f64>, CliError> {
    let bad = |m: String| CliError::input(format!("--weights: {m}"));
    let mut w = vec![1.0; model.coordinates().len()];
    for item in s.split(',') {
        let (name, value) = item
            .split_once('=')
            .ok_or_else(|| bad(format!("`{item}`: expected POINT=W or POINT.AXIS=W")))?;
        let value = crate::args::parse_number(value).map_err(|e| bad(format!("{name}: {e}")))?;
        if value <= 0.0 {
            return Err(bad(format!("{name}: the weight must be positive")));
        }
        let (point, axes) = match name.trim().split_once('.') {
            None => (name.trim(), vec![0, 1, 2]),
            Some((p, a)) => {
                let axis = ["x", "y", "z"]
                    .iter()
                    .position(|x| x.eq_ignore_ascii_case(a))
                    .ok_or_else(|| bad(format!("{name}: the axis is x, y or z")))?;
                (p, vec![axis])
            }
        };
        let point: Hardpoint = point.parse().map_err(|e| bad(format!("{e}")))?;
        let slots: Vec<usize> = axes
            .into_iter()
            .filter_map(|a| model.coordinate_index(point, a))
            .collect();
        if slots.is_empty() {
            return Err(bad(format!(
                "{name} is not a free coordinate of the problem"
            )));
        }
        for j in slots {
            w[j] = value;
        }
    }
    Ok(w)
}

pub fn run(args: Args) -> Result<(), CliError> {
    let file = args.problem.display().to_string();
    let input = |e: &dyn std::fmt::Display| CliError::input(format!("{file}: {e}"));
    let problem = Problem::load(&args.problem)?;
    for w in &problem.warnings {
        eprintln!("hardpoint: warning: {file}: {w}");
    }
    let model = Model::of_problem(&problem).map_err(|e| input(&e))?;
    let settings = FixSettings {
        weights: args
            .weights
            .as_deref()
            .map(|s| weights(&model, s))
            .transpose()?
            .unwrap_or_default(),
        ..FixSettings::default()
    };
    let start = model.design();
    let f = fix(&model, &start, &settings).map_err(|e| input(&e))?;
    let singles = if f.status == FixStatus::AlreadyFeasible {
        Vec::new()
    } else {
        alone(&model, &start, &settings).map_err(|e| input(&e))?
    };
    let before = model.values(&start).map_err(|e| input(&e))?;
    let after = model.values(&f.x).map_err(|e| input(&e))?;
    if let Some(p) = &args.best {
        let mut s = model.evaluator().suspension(&f.x);
        s.name = Some(format!(
            "{} — {} fix (move {} mm{})",
            problem.suspension.name.as_deref().unwrap_or("suspension"),
            problem.name,
            fixed(f.norm, 4),
            if f.status == FixStatus::LeastViolating {
                ", infeasible"
            } else {
                ""
            }
        ));
        output::write_file(p, s.to_toml_string().as_bytes())?;
    }
    let text = match args.format {
        Report::Table => table(&model, &f, &singles, &before, &after),
        Report::Json => {
            let mut t =
                serde_json::to_string_pretty(&to_json(&model, &f, &singles, &before, &after))
                    .map_err(|e| CliError::Internal(e.to_string()))?;
            t.push('\n');
            t
        }
    };
    output::emit(args.out.as_deref(), &text)
}

fn status(s: FixStatus) -> &'static str {
    match s {
        FixStatus::AlreadyFeasible => "already_feasible",
        FixStatus::Fixed => "fixed",
        FixStatus::LeastViolating => "infeasible",
    }
}

/// The nonzero entries of a move.
fn moves(model: &Model, moved: &[f64]) -> Vec<(String, f64)> {
    model
        .coordinates()
        .iter()
        .zip(moved)
        .filter(|(_, d)| d.abs() > 1e-9)
        .map(|(v, &d)| (v.label(), d))
        .collect()
}

fn table(model: &Model, f: &Fix, singles: &[Alone], before: &[f64], after: &[f64]) -> String {
    let problem = model.problem();
    let mut out = String::new();
    let headline = match f.status {
        FixStatus::AlreadyFeasible => "the design meets every limit: nothing to fix".to_string(),
        FixStatus::Fixed => format!(
            "fixed in {} steps: every limit met with a move of {} mm (weighted norm)",
            f.steps,
            fixed(f.norm, 4)
        ),
        FixStatus::LeastViolating => format!(
            "no move within the bounds meets every limit (infeasible): the least-violating change found, {} mm (weighted norm), {} steps",
            fixed(f.norm, 4),
            f.steps
        ),
    };
    let _ = writeln!(
        out,
        "{} — least-change fix of the suspension's design\n{headline}\nlargest violation {} → {}",
        problem.name,
        fixed(f.violation_before, 6),
        fixed(f.violation, 6)
    );
    let m = moves(model, &f.moved);
    if !m.is_empty() {
        let _ = writeln!(
            out,
            "\nmove ({} frame, mm):",
            problem.suspension.frame.name()
        );
        for (label, d) in m {
            let _ = writeln!(out, "  {label:<8} {:>+10.4}", d);
        }
    }
    let _ = writeln!(
        out,
        "\n  {:<30} {:>11} {:>11} {:>11} {:>11}",
        "term", "before", "after", "min", "max"
    );
    for (i, t) in model.terms().iter().enumerate() {
        let show = |v: Option<f64>| v.map_or_else(|| "—".into(), |x| fixed(x, 4));
        let missed = |v: f64| t.min.is_some_and(|lo| v < lo) || t.max.is_some_and(|hi| v > hi);
        let flag = match (missed(before[i]), missed(after[i])) {
            (true, false) => "  fixed",
            (_, true) => "  ✖ missed",
            _ => "",
        };
        let _ = writeln!(
            out,
            "  {:<30} {:>11} {:>11} {:>11} {:>11}{flag}",
            t.label(),
            fixed(before[i], 4),
            fixed(after[i], 4),
            show(t.min),
            show(t.max)
        );
    }
    if f.status != FixStatus::AlreadyFeasible {
        if singles.is_empty() {
            let _ = writeln!(out, "\nno single coordinate or pair fixes it alone");
        } else {
            let _ = writeln!(out, "\nmoves that fix it alone (smallest first):");
            for s in singles {
                let d = moves(model, &s.fix.moved)
                    .into_iter()
                    .map(|(l, d)| format!("{l} {d:+.4}"))
                    .collect::<Vec<_>>()
                    .join(", ");
                let _ = writeln!(out, "  {:<14} {}", s.label, d);
            }
        }
    }
    out
}

fn to_json(model: &Model, f: &Fix, singles: &[Alone], before: &[f64], after: &[f64]) -> Value {
    let problem = model.problem();
    let obj = |m: Vec<(String, f64)>| -> Value {
        Value::Object(
            m.into_iter()
                .map(|(k, v)| (k, num(v)))
                .collect::<Map<_, _>>(),
        )
    };
    json!({
        "name": problem.name,
        "frame": problem.suspension.frame.name(),
        "status": status(f.status),
        "steps": f.steps,
        "norm": num(f.norm),
        "violation_before": num(f.violation_before),
        "violation": num(f.violation),
        "move": obj(moves(model, &f.moved)),
        "design": obj(model.coordinates().iter().zip(&f.x).map(|(v, &x)| (v.label(), x)).collect()),
        "terms": model.terms().iter().enumerate().map(|(i, t)| json!({
            "term": t.label(),
            "before": num(before[i]),
            "after": num(after[i]),
            "min": t.min.map_or(Value::Null, num),
            "max": t.max.map_or(Value::Null, num),
        })).collect::<Vec<_>>(),
        "alone": singles.iter().map(|s| json!({
            "move": s.label,
            "norm": num(s.fix.norm),
            "moves": obj(moves(model, &s.fix.moved)),
        })).collect::<Vec<_>>(),
    })
}
