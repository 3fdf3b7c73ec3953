//! `hardpoint sens` end to end: the JSON's shape, a derivative against an independent central
//! difference of `Analyser::position`, the problem's decomposition, and errors.

mod support;

use hardpoint_characteristics::{Analyser, Characteristic};
use hardpoint_kinematics::{Hardpoint, Suspension};
use serde_json::Value;
use support::*;

/// Camber at +travel with UCA3.z moved by `dz` (file frame), by `Analyser::position`.
fn camber_up(susp: &Suspension, dz: f64) -> f64 {
    let mut hp = susp.hardpoints;
    hp[Hardpoint::Uca3].z += dz;
    let a = susp.analysis;
    Analyser::new(&susp.with_hardpoints(hp))
        .unwrap()
        .position(a.travel, 0.0, a.mode, a.travel_at)
        .unwrap()
        .characteristics
        .get(Characteristic::Camber)
        .unwrap()
}

#[test]
fn suspension_json_shape_and_a_derivative() {
    let file = example_file("suspension.toml");
    let o = hardpoint(&["sens", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let positions = v["positions"].as_array().unwrap();
    let names: Vec<&str> = positions
        .iter()
        .map(|p| p["position"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["down", "reference", "up"]);
    assert_eq!(positions[2]["travel"], 30.0);
    assert_eq!(v["coordinates"].as_array().unwrap().len(), 30);
    let d = positions[2]["d"]["camber"]["UCA3.z"].as_f64().unwrap();
    let susp = Suspension::load(&file).unwrap();
    let h = 1e-3;
    let reference = (camber_up(&susp, h) - camber_up(&susp, -h)) / (2.0 * h);
    assert!(
        (d - reference).abs() < 1e-6 * reference.abs(),
        "{d} against {reference}"
    );
    assert!(v.get("directions").is_none());
}

#[test]
fn problem_has_its_terms_and_directions() {
    let file = example_file("wide.toml");
    let o = hardpoint(&["sens", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["coordinates"].as_array().unwrap().len(), 20);
    let dirs = &v["directions"];
    let kept = dirs["directions"].as_array().unwrap().len();
    let unreachable = dirs["unreachable"].as_array().unwrap().len();
    assert_eq!(kept + unreachable, 21);
    // The table lists the grouped moves and the decomposition.
    let o = hardpoint(&[
        "sens",
        file.to_str().unwrap(),
        "--position",
        "up",
        "--top",
        "2",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let t = text(&o.stdout);
    assert!(
        t.contains("moved together") && t.contains("design directions"),
        "{t}"
    );
    assert!(!t.contains("\ndown"), "{t}");
}

#[test]
fn bad_arguments_name_what_is_wrong() {
    let file = example_file("suspension.toml");
    let f = file.to_str().unwrap();
    for (args, needle) in [
        (vec!["sens", f, "--characteristic", "wobble"], "wobble"),
        (vec!["sens", f, "--position", "sideways"], "sideways"),
        (vec!["sens", "/nonexistent.toml"], "nonexistent"),
    ] {
        let o = hardpoint(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains(needle), "{}", text(&o.stderr));
    }
}
