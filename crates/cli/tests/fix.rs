//! `hardpoint fix` end to end: the wide problem's start is fixed, the `--best` file meets
//! every limit when analysed on its own, the JSON's shape, and errors that name what is wrong.

mod support;

use hardpoint_characteristics::Analyser;
use hardpoint_kinematics::Suspension;
use hardpoint_optim::{Problem, TermKey};
use serde_json::Value;
use support::*;

#[test]
fn fixed_design_meets_every_limit_when_analysed_alone() {
    let dir = tempfile::tempdir().unwrap();
    let best = dir.path().join("fixed.toml");
    let file = example_file("wide.toml");
    let o = hardpoint(&[
        "fix",
        file.to_str().unwrap(),
        "--best",
        best.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["status"], "fixed");
    assert!(v["violation_before"].as_f64().unwrap() > 0.1);
    assert_eq!(v["terms"].as_array().unwrap().len(), 21);
    let problem = Problem::load(&file).unwrap();
    let susp = Suspension::load(&best).unwrap();
    assert!(susp.name.as_deref().unwrap().contains("fix"));
    let analyser = Analyser::new(&susp).unwrap();
    for t in &problem.terms {
        let TermKey::Characteristic(c) = t.characteristic else {
            continue;
        };
        let value = analyser
            .position(
                t.position.travel(problem.travel),
                0.0,
                problem.mode,
                problem.travel_at,
            )
            .unwrap()
            .characteristics
            .get(c)
            .unwrap();
        assert!(
            t.min.is_none_or(|lo| value >= lo - 1e-6),
            "{}: {value}",
            t.label()
        );
        assert!(
            t.max.is_none_or(|hi| value <= hi + 1e-6),
            "{}: {value}",
            t.label()
        );
    }
    // The move is the difference of the designs, in the file's frame.
    let lca3x = v["move"]["LCA3.x"].as_f64().unwrap();
    let moved = susp.hardpoints[hardpoint_kinematics::Hardpoint::Lca3].x
        - problem.suspension.hardpoints[hardpoint_kinematics::Hardpoint::Lca3].x;
    assert!((lca3x - moved).abs() < 1e-9, "{lca3x} {moved}");
}

#[test]
fn table_and_weights() {
    let file = example_file("wide.toml");
    let f = file.to_str().unwrap();
    let o = hardpoint(&["fix", f, "--weights", "LCA3=5,UCA3.x=0.5"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let t = text(&o.stdout);
    assert!(t.contains("every limit met") && t.contains("toe up"), "{t}");
}

#[test]
fn bad_arguments_name_what_is_wrong() {
    let file = example_file("wide.toml");
    let f = file.to_str().unwrap();
    for (args, needle) in [
        (vec!["fix", f, "--weights", "XYZ=1"], "XYZ"),
        (vec!["fix", f, "--weights", "LCA3.w=1"], "axis"),
        (
            vec!["fix", f, "--weights", "WCN=1"],
            "not a free coordinate",
        ),
        (vec!["fix", f, "--weights", "LCA3=0"], "positive"),
        (vec!["fix", f, "--weights", "LCA3"], "POINT=W"),
    ] {
        let o = hardpoint(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains(needle), "{}", text(&o.stderr));
    }
    let susp = example_file("suspension.toml");
    let o = hardpoint(&["fix", susp.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
}
