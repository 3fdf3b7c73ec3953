//! Packaging checks as constraints: each one is the smallest margin of its items that
//! `hardpoint-packaging` gives for the design on the problem's grid, a design the optimiser
//! calls feasible passes those checks, and a bad `[packaging]` names its key.

mod common;

use common::beside_examples;
use hardpoint_optim::{LocalProblem, MultiStart, Problem, Registry, SuspensionProblem, multistart};
use hardpoint_packaging::{Check, Grid, Packaging};
use std::sync::atomic::AtomicBool;

/// A problem in a temporary folder next to a copy of the example suspension.
fn problem(text: &str) -> (tempfile::TempDir, Result<Problem, String>) {
    let (dir, path) = beside_examples(text, &["suspension.toml"]);
    let p = Problem::load(&path).map_err(|e| e.to_string());
    (dir, p)
}

const TINY: &str = r#"
suspension = "suspension.toml"
[bounds]
TR2 = { z = [-270.0, -170.0] }
UCA3 = { z = [-365.0, -265.0] }
[[term]]
characteristic = "toe"
position = "up"
target = 0.0
significance = 10
width = 0.1
flatness = 1
[packaging]
checks = ["rim_clearance", "misalignment"]
travel_steps = 3
rack_steps = 1
"#;

/// The smallest margin of each check's items for `susp` on a `n_travel` × `n_rack` grid.
fn margins_by_hand(
    susp: &hardpoint_kinematics::Suspension,
    n: [usize; 2],
    checks: &[Check],
) -> Vec<f64> {
    let mut p = Packaging::new(susp).unwrap();
    let g = p.spec().grid;
    p.set_grid(Grid {
        n_travel: n[0],
        n_rack: n[1],
        ..g
    })
    .unwrap();
    let report = p.check().unwrap();
    checks
        .iter()
        .map(|c| {
            report
                .items
                .iter()
                .filter(|i| i.check == *c)
                .map(|i| i.margin())
                .fold(f64::INFINITY, f64::min)
        })
        .collect()
}

#[test]
fn each_constraint_is_the_worst_margin_of_its_check() {
    let (_dir, p) = problem(TINY);
    let p = p.unwrap();
    let spec = p.packaging.clone().unwrap();
    // Listed out of order, kept in report order.
    assert_eq!(spec.checks, [Check::Misalignment, Check::RimClearance]);
    let sp = SuspensionProblem::new(&p).unwrap();
    assert_eq!(sp.n_constraints(), 3, "no limits: assembly and two checks");
    let x = sp.start_point();
    let mut g = vec![0.0; sp.n_constraints()];
    sp.evaluate(&x, &mut g);
    let want = margins_by_hand(&sp.suspension(&x), [3, 1], &spec.checks);
    assert_eq!(&g[1..], want.as_slice());
    // The example's lower legs reach into the rim at full bump: the design is infeasible by
    // exactly that much.
    assert!(want[1] < 0.0, "{want:?}");
    let e = sp.evaluate_design(&x);
    assert!((e.max_violation - (-want[1]).max(-want[0])).abs() < 1e-12);
    let named = sp.packaging_margins_of(&x).unwrap();
    assert_eq!(named[1], (Check::RimClearance, want[1]));
}

#[test]
fn a_feasible_result_passes_the_check() {
    let (_dir, p) = problem(&TINY.replace("\"rim_clearance\", ", ""));
    let sp = SuspensionProblem::new(&p.unwrap()).unwrap();
    let backend = Registry::builtin().create("slsqp-rs").unwrap();
    let cfg = MultiStart {
        max_starts: Some(4),
        time_limit: None,
        threads: 2,
        seed: 5,
        ..Default::default()
    };
    let out = multistart(
        &sp,
        backend.as_ref(),
        &cfg,
        &AtomicBool::new(false),
        &|_, _| {},
    );
    let best = out.best().unwrap();
    assert!(best.feasible);
    let m = margins_by_hand(
        &sp.suspension(&best.result.x),
        [3, 1],
        &[Check::Misalignment],
    );
    assert!(m[0] >= -1e-6, "{m:?}");
}

#[test]
fn a_bad_packaging_section_names_its_key() {
    let (_d, p) = problem(&TINY.replace("\"misalignment\"", "\"wobble\""));
    let e = p.unwrap_err();
    assert!(
        e.contains("packaging.checks") && e.contains("unknown check `wobble`"),
        "{e}"
    );
    let (_d, p) = problem(&TINY.replace("rack_steps = 1", "rack_steps = 0"));
    let e = p.unwrap_err();
    assert!(e.contains("packaging.rack_steps"), "{e}");
}
