//! `hardpoint analyze` end to end: formats, arguments as users type them, exit codes.

mod support;

use std::process::Output;
use support::*;

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn table_has_axle_names_units_and_known_values() {
    let o = hardpoint(&["analyze", example().to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("anti-squat") && out.contains("anti-lift"),
        "{out}"
    );
    let camber = out.lines().find(|l| l.starts_with("camber ")).unwrap();
    let fields: Vec<&str> = camber.split_whitespace().collect();
    assert_eq!(fields[1], "deg");
    assert_eq!(&fields[2..], ["-2.6529", "-1.6726", "-0.9786"]);
}

#[test]
fn json_has_the_documented_shape() {
    let o = hardpoint(&["analyze", example().to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["frame"], "sae");
    assert_eq!(v["mode"], "roll");
    assert_eq!(v["travel_at"], "lca3");
    let pos = v["positions"].as_array().unwrap();
    assert_eq!(pos.len(), 3);
    let up = &pos[2];
    assert_eq!(up["travel"], 30.0);
    let lca3: Vec<f64> = up["hardpoints"]["LCA3"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for (g, w) in lca3.iter().zip([-2135.8344, -595.9133, -170.0]) {
        assert!((g - w).abs() < 1e-4, "{lca3:?}");
    }
    for key in ["LCA3", "UCA3", "TR2", "WCN", "SPN", "CP"] {
        assert!(up["hardpoints"][key].is_array(), "{key}");
    }
    let ch = &pos[1]["characteristics"];
    assert!((ch["roll_centre_height"].as_f64().unwrap() - 55.9934).abs() < 1e-4);
    assert!((ch["scrub_radius"].as_f64().unwrap() - 10.3066).abs() < 1e-4);
}

#[test]
fn negative_ranges_and_lists_as_users_type_them() {
    let f = example();
    let f = f.to_str().unwrap();
    let o = hardpoint(&["analyze", f, "--travel", "-30:30:5", "--format", "csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert_eq!(out.lines().count(), 1 + 13);
    assert!(out.lines().nth(1).unwrap().starts_with("-30,0,"));
    let o = hardpoint(&[
        "analyze",
        f,
        "--travel=-30,0,30",
        "--travel-at",
        "wheel-centre",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = hardpoint(&[
        "analyze",
        f,
        "--travel=-10",
        "--steer",
        "-5",
        "--mode",
        "bump",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn wheel_centre_travel_is_exact() {
    let o = hardpoint(&[
        "analyze",
        example().to_str().unwrap(),
        "--travel=-25,25",
        "--travel-at",
        "wheel_centre",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for (p, want) in v["positions"].as_array().unwrap().iter().zip([-25.0, 25.0]) {
        let got = p["characteristics"]["wheel_centre_travel"]
            .as_f64()
            .unwrap();
        assert!((got - want).abs() < 1e-9, "{got}");
    }
}

#[test]
fn bad_input_exits_2_with_a_message_naming_the_file() {
    let o = hardpoint(&["analyze", "no/such/file.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such/file.toml"), "{}", stderr(&o));

    let f = example();
    let f = f.to_str().unwrap();
    let o = hardpoint(&["analyze", f, "--travel", "200"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("cannot be assembled") && e.contains("200"),
        "{e}"
    );

    let o = hardpoint(&["analyze", f, "--travel", "a:b:c"]);
    assert_eq!(o.status.code(), Some(2));
    let o = hardpoint(&["analyze", f, "--mode", "pitch"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("pitch"));
    let o = hardpoint(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn out_file_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a.json");
    let o = hardpoint(&[
        "analyze",
        example().to_str().unwrap(),
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["positions"].as_array().unwrap().len(), 3);
    // Only the result is left in the folder: no temporary files.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// The British spellings the library uses are accepted as the commands' aliases.
#[test]
fn analyse_and_optimise_are_aliases() {
    let file = example();
    let file = file.to_str().unwrap();
    let us = hardpoint(&["analyze", file, "--format", "json"]);
    let uk = hardpoint(&["analyse", file, "--format", "json"]);
    assert!(uk.status.success(), "{}", stderr(&uk));
    assert_eq!(stdout(&us), stdout(&uk));
    let help = hardpoint(&["optimise", "--help"]);
    assert!(help.status.success(), "{}", stderr(&help));
    assert!(stdout(&help).contains("problem"), "{}", stdout(&help));
}
