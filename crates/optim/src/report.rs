//! The results of a multi-start optimisation as CSV and JSON: the formats `hardpoint optimize`
//! writes with `--out` and `--json`, shared by every front end so a file means the same
//! wherever it came from.

use crate::multistart::{Outcome, Run};
use crate::objective::SuspensionProblem;
use hardpoint_characteristics::display::shortest;
use hardpoint_kinematics::{Hardpoint, Suspension};
use serde_json::{Map, Value, json};

/// A number as JSON, `-0` as `0`; a non-finite one is `null` (never printed as NaN): how
/// every JSON file of the hardpoint tools writes a number.
pub fn num(x: f64) -> Value {
    if x.is_finite() {
        json!(x + 0.0)
    } else {
        Value::Null
    }
}

/// Every run as CSV, one row each in the outcome's order: start, objective, feasible,
/// max_violation, found_at_s, seconds, evaluations, backend, status, the ten hardpoints
/// (`LCA1_x` … `SPN_z`, the suspension's frame) and each term's value (`camber_down` …).
///
/// ```no_run
/// # use hardpoint_optim::{report, MultiStart, Problem, Registry, SuspensionProblem, multistart};
/// # use std::sync::atomic::AtomicBool;
/// let sp = SuspensionProblem::new(&Problem::load("examples/vulpes-r/wide.toml")?)?;
/// let cfg = MultiStart { max_starts: Some(4), time_limit: None, ..Default::default() };
/// let out = multistart(&sp, Registry::builtin().create("cobyla")?.as_ref(), &cfg,
///     &AtomicBool::new(false), &|_, _| {});
/// let text = report::csv(&sp, &out, "cobyla");
/// assert_eq!(text.lines().count(), 1 + out.runs.len());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn csv(sp: &SuspensionProblem, out: &Outcome, backend: &str) -> String {
    let mut w = ::csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = [
        "start",
        "objective",
        "feasible",
        "max_violation",
        "found_at_s",
        "seconds",
        "evaluations",
        "backend",
        "status",
    ]
    .map(String::from)
    .to_vec();
    header.extend(
        Hardpoint::ALL
            .iter()
            .flat_map(|h| ["x", "y", "z"].map(move |a| format!("{}_{a}", h.name()))),
    );
    header.extend(
        sp.problem()
            .terms
            .iter()
            .map(|t| t.label().replace(' ', "_")),
    );
    // Writing to a Vec cannot fail.
    let _ = w.write_record(&header);
    for r in &out.runs {
        let e = sp.evaluate_design(&r.result.x);
        let mut row = vec![
            r.start.to_string(),
            shortest(Some(r.result.f)),
            r.feasible.to_string(),
            shortest(Some(r.max_violation)),
            shortest(Some(r.found_at_s)),
            shortest(Some(r.seconds)),
            r.result.evaluations.to_string(),
            backend.to_string(),
            r.result.status.name().to_string(),
        ];
        for (_, p) in sp.hardpoints(&r.result.x).iter() {
            row.extend([p.x, p.y, p.z].map(|v| shortest(Some(v))));
        }
        row.extend(e.values.iter().map(|v| shortest(*v)));
        let _ = w.write_record(&row);
    }
    let bytes = w.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

/// Every run as JSON: `{"problem", "backend", "seed", "threads", "elapsed_s", "starts",
/// "results": [{"start", "objective", "feasible", "max_violation", "found_at_s", "seconds",
/// "evaluations", "backend", "status", "hardpoints": {"LCA1": [x, y, z], …},
/// "terms": [{"characteristic", "position", "value"}]}]}`; non-finite numbers are `null`.
pub fn json(
    problem: &str,
    sp: &SuspensionProblem,
    out: &Outcome,
    backend: &str,
    seed: u64,
) -> Value {
    let results: Vec<Value> = out
        .runs
        .iter()
        .map(|r| {
            let e = sp.evaluate_design(&r.result.x);
            let mut hp = Map::new();
            for (h, p) in sp.hardpoints(&r.result.x).iter() {
                hp.insert(h.name().into(), json!([num(p.x), num(p.y), num(p.z)]));
            }
            let terms: Vec<Value> = sp
                .problem()
                .terms
                .iter()
                .zip(&e.values)
                .map(|(t, v)| {
                    json!({
                        "characteristic": t.characteristic.key(),
                        "position": t.position.to_string(),
                        "value": v.map_or(Value::Null, num),
                    })
                })
                .collect();
            json!({
                "start": r.start,
                "objective": num(r.result.f),
                "feasible": r.feasible,
                "max_violation": num(r.max_violation),
                "found_at_s": num(r.found_at_s),
                "seconds": num(r.seconds),
                "evaluations": r.result.evaluations,
                "backend": backend,
                "status": r.result.status.name(),
                "hardpoints": hp,
                "terms": terms,
            })
        })
        .collect();
    json!({
        "problem": problem,
        "backend": backend,
        "seed": seed,
        "threads": out.threads,
        "elapsed_s": num(out.elapsed_s),
        "starts": out.runs.len(),
        "results": results,
    })
}

/// The suspension of a run's design, named after the problem's suspension, the problem and the
/// run's objective (`VulpesR rear — wide optimum (objective 0.000164)`, `…, infeasible)` for a
/// run that misses a limit): what `hardpoint optimize --best` and the GUI's export write.
pub fn design_suspension(sp: &SuspensionProblem, run: &Run) -> Suspension {
    let problem = sp.problem();
    let mut s = sp.suspension(&run.result.x);
    s.name = Some(format!(
        "{} — {} optimum (objective {:.6}{})",
        problem.suspension.name.as_deref().unwrap_or("suspension"),
        problem.name,
        run.result.f,
        if run.feasible { "" } else { ", infeasible" }
    ));
    s
}
