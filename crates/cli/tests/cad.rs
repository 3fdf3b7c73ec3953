//! `hardpoint import` and `hardpoint export` end to end: files, the report, exit codes.

mod support;

use std::path::Path;
use std::process::Command;
use support::*;

#[test]
fn export_then_import_reproduces_the_file_and_reports_the_matches() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("points.csv");
    let toml = dir.path().join("corner.toml");
    let (csv_s, toml_s, ex) = (csv.to_str().unwrap(), toml.to_str().unwrap(), example());
    let ex = ex.to_str().unwrap();
    let o = hardpoint(&[
        "export",
        ex,
        "--format",
        "csv",
        "--frame",
        "solidworks",
        "--units",
        "in",
        "-o",
        csv_s,
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let written = std::fs::read_to_string(&csv).unwrap();
    assert!(written.starts_with("# hardpoint export: VulpesR rear; frame solidworks; unit in; poses ride\nname,x (in),y (in),z (in)\nLCA1,"), "{written}");
    let o = hardpoint(&[
        "import",
        csv_s,
        "-o",
        toml_s,
        "--frame",
        "solidworks",
        "--base",
        ex,
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let report = text(&o.stderr);
    assert!(report.starts_with(&format!("import: {csv_s} -> {toml_s}: 19 points; unit in (stated on line 2); table frame solidworks, file frame sae\n")), "{report}");
    assert!(
        report
            .contains("\n  LCA1      3  LCA1           name     -2038.670   -411.710   -132.320\n"),
        "{report}"
    );
    assert!(
        report.ends_with(&format!(
            "checks passed: the corner assembles; wrote {toml_s}\n"
        )),
        "{report}"
    );
    // The written file analyses like the original.
    let a = hardpoint(&["analyze", ex, "--format", "csv"]);
    let b = hardpoint(&["analyze", toml_s, "--format", "csv"]);
    assert!(b.status.success(), "{}", text(&b.stderr));
    // Inches round the coordinates at 1e-16: every value agrees to 1e-9.
    let (a, b) = (text(&a.stdout), text(&b.stdout));
    assert_eq!(a.lines().next(), b.lines().next());
    for (ra, rb) in a.lines().zip(b.lines()).skip(1) {
        for (x, y) in ra.split(',').zip(rb.split(',')) {
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{x} vs {y}");
        }
    }
}

#[test]
fn bad_tables_exit_2_naming_the_file_and_row() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bad.csv");
    std::fs::write(&csv, "LCA1, 1, 2, 3\nLCA2, 1, two, 3\n").unwrap();
    let out = dir.path().join("x.toml");
    let o = hardpoint(&[
        "import",
        csv.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--axle",
        "rear",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        text(&o.stderr),
        format!(
            "hardpoint: {}: line 2: y of `LCA2` is `two`, not a number\n",
            csv.display()
        )
    );
    assert!(!out.exists(), "nothing is written on an error");
    let o = hardpoint(&[
        "import",
        csv.to_str().unwrap(),
        "-o",
        "x.toml",
        "--name",
        "LCA2=LCA9",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("`LCA9` is not a point"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn export_poses_go_to_stdout_with_their_suffixes() {
    let o = hardpoint(&[
        "export",
        example().to_str().unwrap(),
        "--format",
        "csv",
        "--pose",
        "all",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    // 20 points per pose: 10 hardpoints, CP, 9 actuation and bar points (no ARA).
    let rows = out
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("name"))
        .count();
    assert_eq!(rows, 5 * 20);
    for name in [
        "LCA3,",
        "LCA3_bump,",
        "LCA3_droop,",
        "TR1_rack_left,",
        "TR1_rack_right,",
    ] {
        assert!(out.lines().any(|l| l.starts_with(name)), "{name}");
    }
}

#[test]
fn step_export_is_written_atomically_and_reproducibly() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("corner.step");
    let run = || {
        let o = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
            .args([
                "export",
                example().to_str().unwrap(),
                "--format",
                "step",
                "--pose",
                "all",
            ])
            .args(["--units", "in", "-o", f.to_str().unwrap()])
            .env("SOURCE_DATE_EPOCH", "1798434000")
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", text(&o.stderr));
        std::fs::read_to_string(&f).unwrap()
    };
    let (a, b) = (run(), run());
    assert_eq!(a, b);
    assert!(
        a.contains("FILE_NAME('VulpesR rear','2026-12-28T05:00:00',"),
        "{a}"
    );
    assert!(a.contains("GEOMETRIC_CURVE_SET('rack_right',("));
    let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "no temporary files left");
}

#[test]
fn an_exported_workbook_imports_back() {
    let dir = tempfile::tempdir().unwrap();
    let x = dir.path().join("corner.xlsx");
    let t = dir.path().join("corner.toml");
    let ex = example();
    let ex = ex.to_str().unwrap();
    let o = hardpoint(&["export", ex, "--format", "xlsx", "-o", x.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = hardpoint(&[
        "import",
        x.to_str().unwrap(),
        "--sheet",
        "points",
        "--base",
        ex,
        "-o",
        t.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let a = hardpoint(&["analyze", ex, "--format", "csv"]);
    let b = hardpoint(&["analyze", t.to_str().unwrap(), "--format", "csv"]);
    assert_eq!(text(&a.stdout), text(&b.stdout), "mm in the sheet: exact");
    for f in ["xlsx", "stl"] {
        let o = hardpoint(&["export", ex, "--format", f]);
        assert_eq!(o.status.code(), Some(2));
        assert_eq!(
            text(&o.stderr),
            format!("hardpoint: --format {f} writes a file: give -o FILE.{f}\n")
        );
    }
    let stl = dir.path().join("corner.stl");
    let o = hardpoint(&[
        "export",
        ex,
        "--format",
        "stl",
        "--pose",
        "all",
        "-o",
        stl.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // 5 poses × (7 tubes × 96 + the tyre's 192 triangles), 50 bytes each after 84.
    assert_eq!(
        std::fs::metadata(&stl).unwrap().len(),
        84 + 50 * 5 * (7 * 96 + 192)
    );
}

#[test]
fn a_car_file_exports_its_four_corners() {
    let car = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r/car.toml");
    let o = hardpoint(&["export", car.to_str().unwrap(), "--format", "csv"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.starts_with("# hardpoint export: VulpesR; frame sae; unit mm; poses ride\n"));
    for p in [
        "FL_LCA1,-508.67,-411.71,-132.32",
        "FR_LCA1,-508.67,411.71,-132.32",
        "RL_WCN,",
        "RR_WCN,",
    ] {
        assert!(out.lines().any(|l| l.starts_with(p)), "{p}");
    }
    let o = hardpoint(&[
        "export",
        car.to_str().unwrap(),
        "--format",
        "stl",
        "-o",
        "x.stl",
    ]);
    assert_eq!(o.status.code(), Some(2));
}
