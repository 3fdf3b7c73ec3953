//! `hardpoint check` end to end: the JSON's shape against the library, the table, `--strict`
//! and `--out`, and errors that name the file and key.

mod support;

use hardpoint_kinematics::Suspension;
use hardpoint_packaging::Packaging;
use serde_json::Value;
use std::path::PathBuf;
use support::*;

/// The example with the keys of `extra` added to its `[packaging]` section, in a temporary
/// folder (unknown keys as well: the file is written as TOML, not checked here).
fn with_packaging(extra: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("corner.toml");
    let mut susp = Suspension::load(example()).unwrap();
    let section = susp
        .load_tables_mut()
        .entry("packaging")
        .or_insert_with(|| toml::Value::Table(Default::default()));
    let extra: toml::Table = toml::from_str(extra).unwrap();
    section.as_table_mut().unwrap().extend(extra);
    std::fs::write(&path, susp.to_toml_string()).unwrap();
    (dir, path)
}

#[test]
fn json_has_one_item_per_check_with_its_pose_as_the_library_gives() {
    let file = example();
    let o = hardpoint(&["check", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["name"], "VulpesR rear");
    assert_eq!(v["travel_at"], "lca3");
    let items = v["items"].as_array().unwrap();
    let lib = Packaging::new(&Suspension::load(&file).unwrap())
        .unwrap()
        .check()
        .unwrap();
    assert_eq!(items.len(), lib.items.len());
    // serde_json parses floats to within an ulp, not always exactly.
    let close = |j: &Value, x: f64| (j.as_f64().unwrap() - x).abs() <= 1e-12 * x.abs().max(1.0);
    for (j, i) in items.iter().zip(&lib.items) {
        assert_eq!(j["check"], i.check.key());
        let parts: Vec<&str> = j["parts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p.as_str().unwrap())
            .collect();
        assert_eq!(parts, i.parts);
        assert!(close(&j["worst"], i.worst), "{j} vs {i:?}");
        assert!(close(&j["limit"], i.limit));
        assert_eq!(j["pass"].as_bool().unwrap(), i.pass);
        assert_eq!(j["at"]["travel"].as_f64().unwrap(), i.at.travel);
        assert_eq!(j["at"]["steer"].as_f64().unwrap(), i.at.steer);
        assert_eq!(j["at"]["mode"], "roll");
    }
    for key in [
        "misalignment",
        "rim_clearance",
        "link_clearance",
        "keep_out",
        "chassis_side",
    ] {
        assert!(items.iter().any(|i| i["check"] == key), "no {key}");
    }
    assert_eq!(v["pass"].as_bool().unwrap(), lib.pass());
}

#[test]
fn table_lists_the_items_and_strict_makes_a_failure_exit_3() {
    let (_dir, path) = with_packaging("rim_clearance = 500.0");
    let f = path.to_str().unwrap();
    let o = hardpoint(&["check", f]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.contains("rim_clearance") && out.contains("FAIL"),
        "{out}"
    );
    assert!(out.contains("9 × 5 poses"), "{out}");
    let o = hardpoint(&["check", f, "--strict"]);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("packaging items fail"));
    // A passing design exits 0 with --strict too.
    let (_d, lenient) = with_packaging(
        "rim_clearance = -1000.0\nlink_clearance = -1000.0\nrod_end_limit = 90.0\nspherical_limit = 90.0",
    );
    let o = hardpoint(&["check", lenient.to_str().unwrap(), "--strict"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
}

#[test]
fn out_writes_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("check.json");
    let o = hardpoint(&[
        "check",
        example().to_str().unwrap(),
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(o.stdout.is_empty());
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(v["items"].as_array().unwrap().len() > 10);
}

#[test]
fn bad_packaging_entries_exit_2_naming_the_file_and_key() {
    for (extra, key) in [
        ("grid = [9, 0]", "packaging.grid"),
        ("[joints.LCA9]\nlimit = 3.0", "packaging.joints.LCA9"),
        ("rim_widht = 3.0", "rim_widht"),
    ] {
        let (_dir, path) = with_packaging(extra);
        let o = hardpoint(&["check", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{extra}");
        let err = text(&o.stderr);
        assert!(
            err.contains("corner.toml") && err.contains(key),
            "{extra}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
    let o = hardpoint(&["check", "/no/such/file.toml"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn help_documents_the_exit_status() {
    let o = hardpoint(&["check", "--help"]);
    assert_eq!(o.status.code(), Some(0));
    let help = text(&o.stdout);
    assert!(
        help.contains("with --strict, 3 when any item fails"),
        "{help}"
    );
}
