//! `hardpoint tolerance` end to end: the JSON's shape, reproducibility by seed, a problem's
//! share outside its limits, and errors that name what is wrong.

mod support;

use serde_json::Value;
use support::*;

fn json(args: &[&str]) -> Value {
    let o = hardpoint(args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn json_shape_and_reproducible_by_seed() {
    let file = example_file("suspension.toml");
    let f = file.to_str().unwrap();
    let args = [
        "tolerance",
        f,
        "--tolerance",
        "0.2",
        "--samples",
        "500",
        "--seed",
        "4",
        "--format",
        "json",
        "--position",
        "up",
    ];
    let a = json(&args);
    assert_eq!(a, json(&args));
    assert_eq!(a["samples"], 500);
    let positions = a["positions"].as_array().unwrap();
    assert_eq!(positions.len(), 1);
    assert_eq!(positions[0]["position"], "up");
    let camber = &positions[0]["characteristics"]["camber"];
    let (p01, mean, p99) = (
        camber["p01"].as_f64().unwrap(),
        camber["mean"].as_f64().unwrap(),
        camber["p99"].as_f64().unwrap(),
    );
    assert!(p01 < mean && mean < p99);
    assert!(camber["outside"].is_null());
    assert!(!camber["contributors"].as_array().unwrap().is_empty());
    let mut other = args;
    other[7] = "5";
    assert_ne!(a, json(&other));
}

#[test]
fn problem_reports_the_share_outside_its_limits() {
    let file = example_file("wide.toml");
    let v = json(&[
        "tolerance",
        file.to_str().unwrap(),
        "--samples",
        "300",
        "--per-point",
        "WCN=0,SPN=0",
        "--distribution",
        "normal",
        "--spherical",
        "--format",
        "json",
    ]);
    let share = v["positions"][0]["characteristics"]["camber"]["outside"]
        .as_f64()
        .unwrap();
    assert!((0.0..=1.0).contains(&share));
    assert_eq!(v["per_point"]["WCN"], 0.0);
}

#[test]
fn bad_arguments_name_what_is_wrong() {
    let file = example_file("suspension.toml");
    let f = file.to_str().unwrap();
    for (args, needle) in [
        (vec!["tolerance", f, "--per-point", "XYZ=1"], "XYZ"),
        (vec!["tolerance", f, "--per-point", "LCA1"], "LCA1"),
        (
            vec!["tolerance", f, "--tolerance=-1"],
            "not a finite number",
        ),
        (vec!["tolerance", f, "--samples", "1"], "samples"),
    ] {
        let o = hardpoint(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains(needle), "{}", text(&o.stderr));
    }
}
