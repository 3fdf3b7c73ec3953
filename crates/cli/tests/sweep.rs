//! `hardpoint sweep` end to end: CSV/JSON/table, values against `hardpoint analyze`, gradients
//! against finite differences of `analyze`, curve ends, the outer-wheel camber check, plots.

mod support;

use serde_json::Value;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Output;
use support::*;

fn example_str() -> String {
    example().to_str().unwrap().to_string()
}

fn ok(args: &[&str]) -> Output {
    let o = hardpoint(args);
    assert!(
        o.status.success(),
        "hardpoint {args:?} failed: {}",
        stderr(&o)
    );
    o
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// CSV text as a header and rows of name → value (empty fields are `None`).
fn parse_csv(text: &str) -> (Vec<String>, Vec<HashMap<String, Option<f64>>>) {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| {
            let rec = rec.unwrap();
            header
                .iter()
                .zip(rec.iter())
                .map(|(h, v)| (h.clone(), (!v.is_empty()).then(|| v.parse().unwrap())))
                .collect()
        })
        .collect();
    (header, rows)
}

fn value(row: &HashMap<String, Option<f64>>, key: &str) -> f64 {
    row[key].unwrap_or_else(|| panic!("{key} is empty"))
}

/// The VulpesR file with changed points, written to a temporary folder.
fn modified(dir: &Path, name: &str, replace: &[(&str, &str)]) -> PathBuf {
    let mut text = std::fs::read_to_string(example()).unwrap();
    for (from, to) in replace {
        assert!(text.contains(from), "{from}");
        text = text.replace(from, to);
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn default_sweep_is_one_curve_over_the_files_travel_as_csv() {
    let o = ok(&["sweep", &example_str()]);
    let (header, rows) = parse_csv(&stdout(&o));
    assert_eq!(&header[..3], ["travel", "steer", "camber"]);
    for col in [
        "toe",
        "roll_centre_height",
        "LCA3_x",
        "CP_z",
        "roll_angle",
        "camber_gain",
        "bump_steer",
        "roll_camber",
        "roll_centre_migration",
        "track_rate",
        "toe_per_rack",
        "steering_ratio",
    ] {
        assert!(header.iter().any(|h| h == col), "{col} in {header:?}");
    }
    // −T:T in 40 steps, T = 30 mm from the file.
    assert_eq!(rows.len(), 41);
    assert_eq!(value(&rows[0], "travel"), -30.0);
    assert_eq!(value(&rows[40], "travel"), 30.0);
    assert_eq!(value(&rows[20], "travel"), 0.0);
    assert!((value(&rows[40], "camber") - -0.9786).abs() < 1e-4);
    assert!(rows.iter().all(|r| value(r, "steer") == 0.0));
}

#[test]
fn grid_values_equal_analyze_at_the_same_poses() {
    let f = example_str();
    let o = ok(&["sweep", &f, "--travel", "-30:30:1.5", "--steer", "-20:20:1"]);
    let (header, rows) = parse_csv(&stdout(&o));
    assert_eq!(rows.len(), 41 * 41);
    // One travel curve per steer value, in order.
    assert_eq!(value(&rows[0], "steer"), -20.0);
    assert_eq!(value(&rows[41], "steer"), -19.0);
    for steer in ["-20", "-7", "0", "13"] {
        let a = ok(&[
            "analyze",
            &f,
            "--travel",
            "-30:30:1.5",
            "--steer",
            steer,
            "--format",
            "csv",
        ]);
        let (ah, arows) = parse_csv(&stdout(&a));
        // analyze's columns are the first columns of the sweep's.
        assert_eq!(ah[..], header[..ah.len()]);
        let s: f64 = steer.parse().unwrap();
        let mine: Vec<_> = rows.iter().filter(|r| value(r, "steer") == s).collect();
        assert_eq!(mine.len(), arows.len());
        for (m, a) in mine.iter().zip(&arows) {
            for col in &ah {
                match (m[col], a[col]) {
                    (Some(x), Some(y)) => assert!(
                        (x - y).abs() <= 1e-9 * (1.0 + y.abs()),
                        "{col} at steer {steer}: {x} vs {y}"
                    ),
                    (x, y) => assert_eq!(x, y, "{col}"),
                }
            }
        }
    }
}

/// A characteristic from `analyze --format json` at one pose.
fn analyze_value(f: &str, extra: &[&str], travel: f64, steer: f64, key: &str) -> f64 {
    let t = format!("--travel={travel}");
    let s = format!("--steer={steer}");
    let mut args = vec!["analyze", f, &t, &s, "--format", "json"];
    args.extend_from_slice(extra);
    let o = ok(&args);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    v["positions"][0]["characteristics"][key].as_f64().unwrap()
}

#[test]
fn gradients_match_a_fine_finite_difference_of_analyze() {
    let f = example_str();
    for extra in [
        &["--mode", "roll", "--travel-at", "lca3"][..],
        &["--mode", "bump", "--travel-at", "wheel-centre"][..],
    ] {
        let mut args = vec![
            "sweep",
            f.as_str(),
            "--travel",
            "-24,6,18",
            "--steer",
            "-8,5",
        ];
        args.extend_from_slice(extra);
        let (_, rows) = parse_csv(&stdout(&ok(&args)));
        assert_eq!(rows.len(), 6);
        let d = 1e-3;
        for r in &rows {
            let (t, s) = (value(r, "travel"), value(r, "steer"));
            let at = |t: f64, s: f64, key: &str| analyze_value(&f, extra, t, s, key);
            let fd_t = |key: &str| (at(t + d, s, key) - at(t - d, s, key)) / (2.0 * d);
            let fd_s = |key: &str| (at(t, s + d, key) - at(t, s - d, key)) / (2.0 * d);
            for (col, want) in [
                ("camber_gain", fd_t("camber")),
                ("bump_steer", fd_t("toe")),
                ("roll_centre_migration", fd_t("roll_centre_height")),
                ("half_track_rate", fd_t("half_track_change")),
                ("toe_per_rack", fd_s("toe")),
            ] {
                let got = value(r, col);
                assert!(
                    (got - want).abs() <= 1e-5 * (1.0 + want.abs()),
                    "{col} at {t}/{s} {extra:?}: {got} vs finite difference {want}"
                );
            }
            let ratio = value(r, "steering_ratio");
            assert!((ratio * value(r, "steer_angle_per_rack") - 1.0).abs() < 1e-12);
            if extra[1] == "bump" {
                assert!(r["roll_camber"].is_none());
                assert_eq!(value(r, "roll_angle"), 0.0);
            } else {
                assert!(r["roll_camber"].is_some());
            }
        }
    }
}

#[test]
fn a_steer_sweep_runs_along_the_rack_at_a_fixed_travel() {
    let f = example_str();
    let o = ok(&["sweep", &f, "--steer", "-20:20:1", "--format", "json"]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["along"], "steer");
    let curves = v["curves"].as_array().unwrap();
    assert_eq!(curves.len(), 1);
    assert_eq!(curves[0]["travel"], 0.0);
    let pos = curves[0]["positions"].as_array().unwrap();
    assert_eq!(pos.len(), 41);
    let mid = &pos[20];
    assert_eq!(mid["steer"], 0.0);
    let ratio = mid["derived"]["steering_ratio"].as_f64().unwrap();
    let per_rack = mid["derived"]["toe_per_rack"].as_f64().unwrap();
    assert!((ratio * per_rack - 1.0).abs() < 1e-9, "{ratio} {per_rack}");
    assert!(mid["hardpoints"]["TR2"].is_array());

    let o = ok(&["sweep", &f, "--travel", "10", "--steer", "-5:5:1"]);
    let (_, rows) = parse_csv(&stdout(&o));
    assert_eq!(rows.len(), 11);
    assert!(rows.iter().all(|r| value(r, "travel") == 10.0));
}

#[test]
fn the_table_summarises_gradients_ranges_and_the_outer_wheel() {
    let o = ok(&[
        "sweep",
        &example_str(),
        "--travel",
        "-30:30:1.5",
        "--steer",
        "-20:20:1",
        "--format",
        "table",
    ]);
    let out = stdout(&o);
    for needle in [
        "VulpesR rear",
        "1681 poses requested, 1681 solved",
        "camber gain",
        "deg/mm",
        "roll camber",
        "deg/deg",
        "roll-centre height migration",
        "track change rate",
        "steering ratio at the wheel",
        "mm/deg",
        "per curve",
        "range over the sweep",
    ] {
        assert!(out.contains(needle), "{needle} in\n{out}");
    }
    let outer = out
        .lines()
        .find(|l| l.trim_start().starts_with("VulpesR rear: max camber"))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(outer.contains("stays negative"), "{outer}");
    assert!(
        outer.contains("-0.9786 deg at travel 30.00 mm, steer 0.00 mm"),
        "{outer}"
    );
}

#[test]
fn vulpes_keeps_negative_outer_camber_and_a_modified_car_is_flagged() {
    let dir = tempfile::tempdir().unwrap();
    // Less static camber (SPN level with WCN: 0° instead of −1.67°) and more roll (±40 mm).
    let m = modified(
        dir.path(),
        "less-camber.toml",
        &[
            (
                "SPN  = [-2143.6, -595.5, -219.34]",
                "SPN  = [-2143.6, -595.5, -220.07]",
            ),
            ("name = \"VulpesR rear\"", "name = \"VulpesR less camber\""),
        ],
    );
    let grid = [
        "--travel", "-40:40:2", "--steer", "-20:20:1", "--format", "json",
    ];
    let mut args = vec!["sweep".to_string(), example_str()];
    args.extend(grid.iter().map(|s| s.to_string()));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let v: Value = serde_json::from_str(&stdout(&ok(&a))).unwrap();
    let ow = &v["outer_wheel"];
    assert_eq!(ow["positive"], false, "{ow}");
    assert!(ow["max_camber"].as_f64().unwrap() < 0.0);
    assert_eq!(ow["into_turn_steer_sign"], -1.0);

    let mut args = vec!["sweep".to_string(), m.to_str().unwrap().to_string()];
    args.extend(grid.iter().map(|s| s.to_string()));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let v: Value = serde_json::from_str(&stdout(&ok(&a))).unwrap();
    let ow = &v["outer_wheel"];
    assert_eq!(ow["positive"], true, "{ow}");
    assert!(ow["max_camber"].as_f64().unwrap() > 0.5, "{ow}");
    assert_eq!(ow["travel"], 40.0);

    // Both in one table with --compare: the old car passes, the new one is flagged.
    let o = ok(&[
        "sweep",
        &example_str(),
        "--travel",
        "-40:40:2",
        "--steer",
        "-20:20:1",
        "--format",
        "table",
        "--compare",
        m.to_str().unwrap(),
    ]);
    let out = stdout(&o);
    let line = |name: &str| {
        out.lines()
            .find(|l| l.trim_start().starts_with(&format!("{name}: max camber")))
            .unwrap_or_else(|| panic!("{name} in\n{out}"))
            .to_string()
    };
    assert!(line("VulpesR rear").contains("stays negative"));
    assert!(line("VulpesR less camber").contains("POSITIVE"));
}

#[test]
fn a_pose_that_does_not_assemble_ends_the_curve_with_a_note() {
    let f = example_str();
    let o = ok(&[
        "sweep",
        &f,
        "--travel",
        "-40:400:20",
        "--mode",
        "bump",
        "--travel-at",
        "lca3",
    ]);
    let e = stderr(&o);
    assert!(
        e.contains("note") && e.contains("curve at steer 0 mm: the curve ends at travel"),
        "{e}"
    );
    assert!(e.contains("LCA3 cannot be assembled at travel"), "{e}");
    // The rows before the end are valid and in order.
    let (_, rows) = parse_csv(&stdout(&o));
    assert!(rows.len() >= 5 && rows.len() < 23, "{}", rows.len());
    let travels: Vec<f64> = rows.iter().map(|r| value(r, "travel")).collect();
    assert_eq!(travels[0], -40.0);
    assert!(travels.windows(2).all(|w| w[1] - w[0] == 20.0));
    assert!(rows.iter().all(|r| r["camber"].is_some()));

    // A grid whose far steer values do not assemble: those curves are empty, noted, and
    // named in JSON; the others are complete.
    let o = ok(&[
        "sweep",
        &f,
        "--travel",
        "-10:10:10",
        "--steer",
        "-200:200:50",
        "--format",
        "json",
    ]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let curves = v["curves"].as_array().unwrap();
    assert_eq!(curves.len(), 9);
    let far = &curves[8];
    assert_eq!(far["steer"], 200.0);
    assert!(far["positions"].as_array().unwrap().is_empty());
    let end = &far["ends"][0];
    assert_eq!(end["joint"], "TR2");
    assert!(end["message"].as_str().unwrap().contains("TR2"), "{end}");
    assert_eq!(curves[4]["positions"].as_array().unwrap().len(), 3);
    assert!(stderr(&o).contains("curve at steer 200 mm"));
}

#[test]
fn out_file_is_written_and_the_summary_printed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("curves.csv");
    let o = ok(&["sweep", &example_str(), "--out", out.to_str().unwrap()]);
    assert!(stdout(&o).contains("gradients at the reference"));
    let (_, rows) = parse_csv(&std::fs::read_to_string(&out).unwrap());
    assert_eq!(rows.len(), 41);
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn bad_arguments_exit_2_naming_them() {
    let f = example_str();
    let cases: &[(&[&str], &str)] = &[
        (&["sweep", "no/such/file.toml"], "no/such/file.toml"),
        (&["sweep", &f, "--steer", "1:2"], "START:STOP:STEP"),
        (
            &["sweep", &f, "--plot", "wobble", "--plot-out", "x.svg"],
            "wobble",
        ),
        (&["sweep", &f, "--plot", "camber"], "--plot-out"),
        (&["sweep", &f, "--plot-out", "x.gif"], "x.gif"),
        (&["sweep", &f, "--compare", "missing.toml"], "missing.toml"),
        (&["sweep", &f, "--mode", "pitch"], "pitch"),
        (
            &["sweep", &f, "--plot-size", "10x10", "--plot-out", "x.svg"],
            "10x10",
        ),
    ];
    for (args, needle) in cases {
        let o = hardpoint(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
    // Nothing was written for the bad plot names.
    assert!(!Path::new("x.gif").exists());
}

#[test]
fn svg_plot_has_a_line_per_curve_axes_with_units_legend_and_reference() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("grid.svg");
    ok(&[
        "sweep",
        &example_str(),
        "--travel",
        "-30:30:1.5",
        "--steer",
        "-20:20:10",
        "--plot",
        "camber,toe,camber_gain",
        "--plot-out",
        svg.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"), "{}", &text[..100]);
    assert!(text.trim_end().ends_with("</svg>"));
    // 5 steer values × 3 charts, plus one short line per legend entry.
    let polylines = text.matches("<polyline").count();
    assert!(polylines >= 15, "{polylines} polylines");
    for needle in [
        "camber vs travel (roll mode)",
        "camber (deg)",
        "toe (+ in, deg)",
        "camber gain (deg/mm)",
        "travel at LCA3 (mm, bump +)",
        "steer -20 mm",
        "steer 20 mm",
        "reference (travel 0 mm, steer 0 mm)",
    ] {
        assert!(text.contains(needle), "{needle}");
    }
    // Default size: two columns of 1000 × 560 px charts for three charts.
    assert!(
        text.contains(r#"width="2000" height="1120""#),
        "{}",
        &text[..120]
    );
}

/// The numeric labels of an SVG plot's axes, `(anchor, text)` in drawing order: the y axis's
/// are anchored at their end, the x axis's in their middle.
fn numeric_labels(svg: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for chunk in svg.split("<text ").skip(1) {
        let Some((attrs, rest)) = chunk.split_once('>') else {
            continue;
        };
        let text = rest.split("</text>").next().unwrap_or("").trim();
        let anchor = attrs
            .split("text-anchor=\"")
            .nth(1)
            .and_then(|a| a.split('"').next())
            .unwrap_or("");
        if text.parse::<f64>().is_ok() {
            out.push((anchor.to_string(), text.to_string()));
        }
    }
    out
}

#[test]
fn svg_plot_tick_labels_of_small_ranges_are_distinct_and_never_minus_zero() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("small.svg");
    // A travel range of hundredths of a millimetre: camber and half-track change vary in the
    // fourth decimal.
    ok(&[
        "sweep",
        &example_str(),
        "--travel",
        "-0.02:0.02:0.002",
        "--plot",
        "camber,half_track_change",
        "--plot-out",
        svg.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&svg).unwrap();
    let labels = numeric_labels(&text);
    for axis in ["end", "middle"] {
        let l: Vec<&str> = labels
            .iter()
            .filter(|(a, _)| a == axis)
            .map(|(_, t)| t.as_str())
            .collect();
        assert!(l.len() >= 10, "{axis}: {l:?}");
        for t in &l {
            let minus_zero = t
                .strip_prefix('-')
                .is_some_and(|rest| rest.trim_matches(['0', '.']).is_empty());
            assert!(!minus_zero, "{axis}: `{t}` in {l:?}");
        }
        for pair in l.windows(2) {
            assert_ne!(pair[0], pair[1], "{axis}: repeated label in {l:?}");
        }
    }
    // The x ticks every 0.005 mm, with the three decimals that step needs.
    let x: Vec<&str> = labels
        .iter()
        .filter(|(a, _)| a == "middle")
        .map(|(_, t)| t.as_str())
        .take(9)
        .collect();
    assert_eq!(
        x,
        [
            "-0.020", "-0.015", "-0.010", "-0.005", "0", "0.005", "0.010", "0.015", "0.020"
        ]
    );
}

#[test]
fn png_plot_decodes_and_compare_overlays_a_second_suspension() {
    let dir = tempfile::tempdir().unwrap();
    let other = modified(
        dir.path(),
        "other.toml",
        &[
            (
                "SPN  = [-2143.6, -595.5, -219.34]",
                "SPN  = [-2143.6, -595.5, -220.07]",
            ),
            ("name = \"VulpesR rear\"", "name = \"new car\""),
        ],
    );
    let png_path = dir.path().join("compare.png");
    let svg_path = dir.path().join("compare.svg");
    for p in [&png_path, &svg_path] {
        ok(&[
            "sweep",
            &example_str(),
            "--plot",
            "camber",
            "--plot-out",
            p.to_str().unwrap(),
            "--compare",
            other.to_str().unwrap(),
        ]);
    }
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.contains("VulpesR rear") && svg.contains("new car"));
    assert!(svg.matches("<polyline").count() >= 2);

    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&png_path).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (1000, 560));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let px: Vec<&[u8]> = buf[..info.buffer_size()].chunks(3).collect();
    let near = |c: [u8; 3]| {
        px.iter()
            .filter(|p| (0..3).all(|i| (i32::from(p[i]) - i32::from(c[i])).abs() < 12))
            .count()
    };
    // Both suspensions' lines are drawn in their colours, and there is text.
    assert!(near([31, 100, 180]) > 500, "blue {}", near([31, 100, 180]));
    assert!(near([214, 60, 30]) > 500, "red {}", near([214, 60, 30]));
    assert!(near([0, 0, 0]) > 500, "black {}", near([0, 0, 0]));
    assert!(near([255, 255, 255]) > px.len() / 2);
}
