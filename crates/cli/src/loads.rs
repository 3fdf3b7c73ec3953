//! `hardpoint loads`: member forces and safety factors under the file's load cases.

use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt, point};
use hardpoint_kinematics::{AxisSigns, Point, Suspension};
use hardpoint_loads::{CaseResult, LoadCase, Loads, Member, TARGET_FACTOR, worst};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `hardpoint loads`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML) with an `[actuation]`; its `[[load_case]]` entries, or the FS
    /// defaults (which need `[vehicle] sprung_mass`).
    pub file: PathBuf,
    /// Only the case of this name.
    #[arg(long)]
    pub case: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the output to this file (atomically) instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let susp = Suspension::load(&args.file)?;
    let file = args.file.display().to_string();
    let input = |e: &dyn std::fmt::Display| CliError::input(format!("{file}: {e}"));
    let loads = Loads::new(&susp).map_err(|e| input(&e))?;
    let cases: Vec<&LoadCase> = match &args.case {
        None => loads.cases().iter().collect(),
        Some(name) => {
            let found: Vec<&LoadCase> = loads.cases().iter().filter(|c| &c.name == name).collect();
            if found.is_empty() {
                return Err(input(&format!(
                    "no load case named {name:?}; the cases: {}",
                    loads
                        .cases()
                        .iter()
                        .map(|c| format!("{:?}", c.name))
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
            found
        }
    };
    let owned: Vec<LoadCase> = cases.iter().map(|c| (*c).clone()).collect();
    let results = loads.solve_all(&owned).map_err(|e| input(&e))?;
    let text = match args.format {
        Format::Table => table(&susp, &cases, &results),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&susp, &loads, &cases, &results))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        Format::Csv => csv(&cases, &results)?,
    };
    output::emit(args.out.as_deref(), &text)
}

fn table(susp: &Suspension, cases: &[&LoadCase], results: &[CaseResult]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} — member forces (N, + tension) and safety factors (yield / buckling / rated load, target {})",
        susp.name.as_deref().unwrap_or("suspension"),
        fixed(TARGET_FACTOR, 1)
    );
    for (c, r) in cases.iter().zip(results) {
        let roll = match c.roll {
            Some(roll) => format!(", roll {} deg", fixed(roll, 2)),
            None => String::new(),
        };
        let _ = writeln!(
            out,
            "\n{} — force at the contact patch [{}, {}, {}] N (x forward, y outboard, z up), travel {} mm, steer {} mm{roll}",
            c.name,
            fixed(c.force.x, 0),
            fixed(c.force.y, 0),
            fixed(c.force.z, 0),
            fixed(r.travel, 1),
            fixed(c.steer, 1)
        );
        let _ = writeln!(
            out,
            "  {:<11}{:>10}{:>9}{:>10}{:>8}",
            "member", "axial", "yield", "buckling", "rated"
        );
        for f in &r.forces.members {
            let s = r
                .safety
                .iter()
                .find(|(m, _)| *m == f.member)
                .map(|(_, s)| s);
            let flag = if s.and_then(|s| s.min()).is_some_and(|m| m < TARGET_FACTOR) {
                "  ✖ below target"
            } else {
                ""
            };
            let bends = match f.bending {
                Some(m) => format!("  (also bends: up to {} N·m)", fixed(m, 1)),
                None => String::new(),
            };
            let _ = writeln!(
                out,
                "  {:<11}{:>10}{:>9}{:>10}{:>8}{flag}{bends}",
                f.member.key(),
                fixed(f.axial, 0),
                fixed_opt(s.and_then(|s| s.yield_factor), 1, "—"),
                fixed_opt(s.and_then(|s| s.buckling_factor), 1, "—"),
                fixed_opt(s.and_then(|s| s.rated_factor), 1, "—"),
            );
        }
        if let Some(p) = &r.forces.rocker {
            let _ = writeln!(
                out,
                "  rocker pivot: force [{}, {}, {}] N, bearing moment {} N·m",
                fixed(p.force.x, 0),
                fixed(p.force.y, 0),
                fixed(p.force.z, 0),
                fixed(p.moment.norm() / 1000.0, 1)
            );
        }
        if r.forces
            .members
            .iter()
            .any(|f| f.member == Member::DropLink)
        {
            let _ = writeln!(
                out,
                "  anti-roll bar: torque {} N·m on this side's lever (right-handed about ARP → ARA)",
                fixed(r.forces.bar_torque / 1000.0, 1)
            );
        }
    }
    // The worst case per member.
    let _ = writeln!(out, "\nworst case per member (smallest safety factor):");
    for w in worst(results.iter().map(Some)) {
        let pass = if w.passes() { "pass" } else { "FAIL" };
        let _ = writeln!(
            out,
            "  {:<11}{:>8}  {pass}  {:<8}  ({})",
            w.member.key(),
            fixed(w.factor, 2),
            w.kind.key(),
            cases[w.case].name
        );
    }
    out
}

fn to_json(susp: &Suspension, loads: &Loads, cases: &[&LoadCase], results: &[CaseResult]) -> Value {
    let file = |p: &Point| point(&loads.to_file_frame(p));
    let signs = susp.signs().unwrap_or(AxisSigns([1.0; 3]));
    let force_in_file = |v: &Point| point(&signs.apply(v));
    // N·mm in the corner frame to N·m in the file's frame.
    let moment_in_file = |m: &Point| point(&(signs.apply_axial(m) / 1000.0));
    let cases: Vec<Value> = cases
        .iter()
        .zip(results)
        .map(|(c, r)| {
            let mut members = Map::new();
            let mut safety = Map::new();
            for f in &r.forces.members {
                members.insert(
                    f.member.key().into(),
                    json!({
                        "axial": num(f.axial),
                        "a": file(&f.a),
                        "b": file(&f.b),
                        "bends": f.bends,
                        "bending": opt(f.bending),
                    }),
                );
            }
            for (m, s) in &r.safety {
                safety.insert(
                    m.key().into(),
                    json!({
                        "yield": opt(s.yield_factor),
                        "buckling": opt(s.buckling_factor),
                        "rated": opt(s.rated_factor),
                    }),
                );
            }
            // Joint forces (N, file frame): the arms' forces on the upright at the ball joints,
            // the chassis's reactions on the arms at their pivots.
            let f = &r.forces;
            let joints = json!({
                "LCA3": force_in_file(&f.lca3),
                "UCA3": force_in_file(&f.uca3),
                "LCA1": force_in_file(&f.lca_pivots[0]),
                "LCA2": force_in_file(&f.lca_pivots[1]),
                "UCA1": force_in_file(&f.uca_pivots[0]),
                "UCA2": force_in_file(&f.uca_pivots[1]),
            });
            let rocker = r.forces.rocker.map(|p| {
                json!({
                    "at": file(&p.at),
                    "force": force_in_file(&p.force),
                    "moment": moment_in_file(&p.moment),
                })
            });
            // The bar's torque on this side's lever (N·m), right-handed about `axis` in the
            // file's frame (a mirrored frame turns the sense of a rotation).
            let bar = loads
                .linkage()
                .and_then(|l| l.bar_axis())
                .map(|(at, axis)| {
                    json!({
                        "torque": num(r.forces.bar_torque * signs.determinant() / 1000.0),
                        "at": file(&at),
                        "axis": point(&signs.apply(&axis)),
                    })
                });
            json!({
                "name": c.name,
                "travel": num(r.travel),
                "steer": num(c.steer),
                "roll": c.roll.map(num),
                "force": force_in_file(&c.force),
                "point": file(&r.forces.point),
                "members": members,
                "joints": joints,
                "rocker": rocker,
                "bar": bar,
                "safety": safety,
            })
        })
        .collect();
    json!({
        "name": susp.name,
        "frame": susp.frame.name(),
        "target_factor": num(TARGET_FACTOR),
        "cases": cases,
    })
}

fn csv(cases: &[&LoadCase], results: &[CaseResult]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let internal = |e: csv::Error| CliError::Internal(e.to_string());
    w.write_record([
        "case",
        "member",
        "axial",
        "yield_factor",
        "buckling_factor",
        "bends",
        "rated_factor",
        "bending",
    ])
    .map_err(internal)?;
    for (c, r) in cases.iter().zip(results) {
        for f in &r.forces.members {
            let s = r
                .safety
                .iter()
                .find(|(m, _)| *m == f.member)
                .map(|(_, s)| *s);
            w.write_record([
                c.name.clone(),
                f.member.key().to_string(),
                csv_num(Some(f.axial)),
                csv_num(s.and_then(|s| s.yield_factor)),
                csv_num(s.and_then(|s| s.buckling_factor)),
                f.bends.to_string(),
                csv_num(s.and_then(|s| s.rated_factor)),
                csv_num(f.bending),
            ])
            .map_err(internal)?;
        }
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Internal(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| CliError::Internal(e.to_string()))
}
