//! `hardpoint optimize` and `hardpoint compare` end to end.

mod support;

use std::path::Path;
use support::*;

/// Settings out of range are refused, before any work, with the library's message for them
/// (`MultiStart::check`, the GUI's rule too) after `--`.
#[test]
fn bad_settings_exit_2_with_the_library_rule() {
    use hardpoint_optim::MultiStart;
    let wide = example_file("wide.toml");
    let w = wide.to_str().unwrap();
    let checked = |cfg: MultiStart| cfg.check().unwrap_err().to_string();
    for (args, rule) in [
        (
            &["--time=-1"][..],
            MultiStart::time_limit_secs(-1.0).unwrap_err().to_string(),
        ),
        (
            &["--time", "NaN"],
            MultiStart::time_limit_secs(f64::NAN)
                .unwrap_err()
                .to_string(),
        ),
        (
            &["--starts", "0"],
            checked(MultiStart {
                max_starts: Some(0),
                ..Default::default()
            }),
        ),
        (
            &["--starts", "1", "--max-evals", "0"],
            checked(MultiStart {
                max_evals: Some(0),
                ..Default::default()
            }),
        ),
        (
            &["--starts", "1", "--target", "inf"],
            checked(MultiStart {
                target: Some(f64::INFINITY),
                ..Default::default()
            }),
        ),
    ] {
        for command in ["optimize", "compare"] {
            if command == "compare" && args.contains(&"--target") {
                continue;
            }
            let o = hardpoint(&[&[command, w][..], args].concat());
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{command} {args:?}: {err}");
            assert!(
                err.contains(&format!("--{rule}")),
                "{command} {args:?}: {err}"
            );
        }
    }
    // The messages the command line has always given.
    let o = hardpoint(&["optimize", w, "--time", "0"]);
    assert!(
        text(&o.stderr).contains("--time must be a positive number of seconds, got 0"),
        "{}",
        text(&o.stderr)
    );
}

fn optimize_json(threads: &str, dir: &Path) -> serde_json::Value {
    let out = dir.join(format!("r{threads}.json"));
    let wide = example_file("wide.toml");
    let o = hardpoint(&[
        "optimize",
        wide.to_str().unwrap(),
        "--starts",
        "6",
        "--threads",
        threads,
        "--seed",
        "5",
        "--max-evals",
        "400",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

#[test]
fn json_results_have_the_documented_shape_and_do_not_depend_on_threads() {
    let dir = tempfile::tempdir().unwrap();
    let one = optimize_json("1", dir.path());
    let two = optimize_json("2", dir.path());
    for key in [
        "problem",
        "backend",
        "seed",
        "threads",
        "elapsed_s",
        "starts",
        "results",
    ] {
        assert!(one.get(key).is_some(), "missing {key}");
    }
    assert_eq!(one["backend"], "slsqp-rs", "the default backend");
    assert_eq!(one["seed"], 5);
    let r1 = one["results"].as_array().unwrap();
    let r2 = two["results"].as_array().unwrap();
    assert_eq!(r1.len(), 6);
    for (a, b) in r1.iter().zip(r2) {
        for key in [
            "objective",
            "feasible",
            "max_violation",
            "evaluations",
            "hardpoints",
            "terms",
        ] {
            assert_eq!(a[key], b[key], "{key} differs between 1 and 2 threads");
        }
    }
    let first = &r1[0];
    for key in [
        "objective",
        "feasible",
        "max_violation",
        "found_at_s",
        "seconds",
        "evaluations",
        "backend",
    ] {
        assert!(first.get(key).is_some(), "missing results[0].{key}");
    }
    let hp = first["hardpoints"].as_object().unwrap();
    assert_eq!(hp.len(), 10);
    assert_eq!(hp["WCN"], serde_json::json!([-2143.6, -620.5, -220.07]));
    let terms = first["terms"].as_array().unwrap();
    assert_eq!(terms.len(), 21);
    assert_eq!(terms[0]["characteristic"], "camber");
    assert_eq!(terms[0]["position"], "down");
}

#[test]
fn best_design_is_a_suspension_file_that_analyze_reads_and_matches() {
    let dir = tempfile::tempdir().unwrap();
    let best = dir.path().join("best.toml");
    let csv = dir.path().join("runs.csv");
    let wide = example_file("wide.toml");
    let o = hardpoint(&[
        "optimize",
        wide.to_str().unwrap(),
        "--starts",
        "4",
        "--seed",
        "2",
        "--best",
        best.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let summary = text(&o.stdout);
    assert!(summary.contains("best design, term by term"), "{summary}");
    // The CSV: a header and one row per run, hardpoints and term values as columns.
    let c = std::fs::read_to_string(&csv).unwrap();
    let mut lines = c.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert!(
        header.contains(&"objective")
            && header.contains(&"LCA3_x")
            && header.contains(&"camber_down")
    );
    assert_eq!(lines.count(), 4);
    // Named after the suspension, the problem and the objective.
    let name = hardpoint_kinematics::Suspension::load(&best)
        .unwrap()
        .name
        .unwrap();
    assert!(
        name.starts_with("VulpesR") && name.contains("wide optimum (objective 0."),
        "{name}"
    );
    // The best design analyses, and its camber at +30 mm is the value the optimiser reported.
    let o = hardpoint(&["analyze", best.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let camber_up = v["positions"][2]["characteristics"]["camber"]
        .as_f64()
        .unwrap();
    let row: Vec<&str> = c.lines().nth(1).unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "camber_up").unwrap();
    let reported: f64 = row[col].parse().unwrap();
    assert!(
        (camber_up - reported).abs() < 1e-9,
        "{camber_up} vs {reported}"
    );
}

#[test]
fn narrow_problem_says_honestly_that_nothing_is_feasible() {
    let narrow = example_file("narrow.toml");
    let o = hardpoint(&[
        "optimize",
        narrow.to_str().unwrap(),
        "--starts",
        "4",
        "--seed",
        "1",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(s.contains("0 of 4 runs meet every limit"), "{s}");
    assert!(s.contains("No design meets every limit"), "{s}");
    assert!(s.contains("misses"), "{s}");
}

#[test]
fn bad_requests_exit_2_with_a_message() {
    let wide = example_file("wide.toml");
    let w = wide.to_str().unwrap();
    let o = hardpoint(&["optimize", w, "--backend", "simplex"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("unknown backend `simplex`"),
        "{}",
        text(&o.stderr)
    );
    if !cfg!(feature = "nlopt") {
        let o = hardpoint(&["optimize", w, "--backend", "slsqp", "--starts", "1"]);
        assert_eq!(o.status.code(), Some(2));
        assert!(text(&o.stderr).contains("nlopt"), "{}", text(&o.stderr));
    }
    let o = hardpoint(&["optimize", "nope.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("nope.toml"));
}

#[test]
fn compare_gives_one_row_per_backend() {
    let wide = example_file("wide.toml");
    let o = hardpoint(&[
        "compare",
        wide.to_str().unwrap(),
        "--backends",
        "cobyla,nelder-mead",
        "--starts",
        "2",
        "--max-evals",
        "300",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["backend"], "cobyla");
    for key in [
        "local_runs",
        "evaluations_per_s",
        "feasible_runs",
        "best_feasible_objective",
        "first_feasible_s",
        "least_scaled_violation",
    ] {
        assert!(rows[0].get(key).is_some(), "missing {key}");
    }
    assert_eq!(rows[1]["local_runs"], 2);
}

/// On the narrow problem nothing is feasible: compare says how close each backend got, the
/// least violation of its runs (relative to the limit bands), as the runs' own report does.
#[test]
fn compare_reports_the_least_violation_when_nothing_is_feasible() {
    let narrow = example_file("narrow.toml");
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("runs.json");
    let args = [
        "--backends",
        "cobyla",
        "--starts",
        "3",
        "--max-evals",
        "300",
    ];
    let o = hardpoint(
        &[
            &["compare", narrow.to_str().unwrap()],
            &args[..],
            &["--format", "json"],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let row = &v.as_array().unwrap()[0];
    assert_eq!(row["feasible_runs"], 0);
    assert!(row["best_feasible_objective"].is_null());
    let least = row["least_scaled_violation"].as_f64().unwrap();
    assert!(least > 0.0, "{least}");
    // The same runs through optimize: their smallest violation relative to the bands is the
    // one compare reports.
    let o = hardpoint(
        &[
            &["optimize", narrow.to_str().unwrap()],
            &args[2..],
            &["--backend", "cobyla", "--json", json.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let runs: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let problem = hardpoint_optim::Problem::load(&narrow).unwrap();
    let expected = runs["results"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|r| {
            let terms = r["terms"].as_array().unwrap();
            // Each band's violation in its half-widths (narrow.toml has only bands).
            problem
                .terms
                .iter()
                .zip(terms)
                .try_fold(0.0f64, |worst, (t, v)| {
                    let (lo, hi) = (t.min.unwrap(), t.max.unwrap());
                    let v = v["value"].as_f64()?;
                    Some(worst.max((lo - v).max(v - hi).max(0.0) / (0.5 * (hi - lo))))
                })
        })
        .fold(f64::INFINITY, f64::min);
    assert!(
        (least - expected).abs() <= 1e-9 * expected,
        "{least} vs {expected}"
    );
}

/// Without `--backends`, `compare` runs every backend of the build (a build without the
/// `nlopt` feature no longer fails on the NLopt names of a fixed default list).
#[test]
fn compare_defaults_to_every_backend_of_the_build() {
    let wide = example_file("wide.toml");
    let o = hardpoint(&[
        "compare",
        wide.to_str().unwrap(),
        "--starts",
        "1",
        "--max-evals",
        "50",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).unwrap();
    let names: Vec<&str> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["backend"].as_str().unwrap())
        .collect();
    let mut expected = vec!["cobyla", "nelder-mead", "slsqp-rs"];
    if cfg!(feature = "nlopt") {
        expected.extend(["isres", "slsqp"]);
    }
    expected.sort();
    assert_eq!(names, expected);
}

/// `--no-restore` keeps the backend's own end points: on the narrow problem (every run ends
/// infeasible) each plain run stays within its budget, each restored one takes more.
#[test]
fn no_restore_keeps_the_backends_end_points() {
    let narrow = example_file("narrow.toml");
    let dir = tempfile::tempdir().unwrap();
    let runs = |extra: &[&str]| {
        let json = dir.path().join(format!("runs{}.json", extra.len()));
        let o = hardpoint(
            &[
                &["optimize", narrow.to_str().unwrap()],
                &["--starts", "2", "--max-evals", "300", "--backend", "cobyla"][..],
                &["--json", json.to_str().unwrap()],
                extra,
            ]
            .concat(),
        );
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let mut r: Vec<(u64, u64, f64)> = v["results"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                let evals = r["evaluations"].as_u64().unwrap();
                (
                    r["start"].as_u64().unwrap(),
                    evals,
                    r["max_violation"].as_f64().unwrap(),
                )
            })
            .collect();
        r.sort_by_key(|r| r.0);
        r
    };
    let (restored, plain) = (runs(&[]), runs(&["--no-restore"]));
    for (r, p) in restored.iter().zip(&plain) {
        assert_eq!(r.0, p.0);
        assert!(p.1 <= 300, "a plain run stays in its budget: {p:?}");
        assert!(r.1 > p.1, "restored {r:?}, plain {p:?}");
    }
}
