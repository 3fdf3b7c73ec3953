//! The documented exit codes: 0 success (and `--help`, `--version`), 2 bad input or usage,
//! 1 internal error. No panic message ever reaches the user for bad input.

mod support;

use std::path::Path;
use std::process::Command;
use support::*;

#[test]
fn help_and_version_exit_0_and_help_documents_the_exit_codes() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["--version"],
        &["help"],
        &["analyze", "--help"],
        &["bench", "--help"],
        &["optimize", "--help"],
        &["sweep", "--help"],
    ] {
        let o = hardpoint(args);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", text(&o.stderr));
        assert!(!o.stdout.is_empty(), "{args:?} printed nothing");
    }
    let help = text(&hardpoint(&["--help"]).stdout);
    assert!(
        help.contains("Exit codes: 0 success; 2 bad input or usage")
            && help.contains("1 internal error"),
        "{help}"
    );
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        &[][..],
        &["frobnicate"],
        &["analyze"],
        &["analyze", "a.toml", "--no-such-flag"],
        &["optimize", "p.toml", "--starts", "many"],
        &["sweep", "s.toml", "--format", "xml"],
        &["bench", "s.toml", "--evals", "-1"],
    ] {
        let o = hardpoint(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o.stderr));
        let e = text(&o.stderr);
        assert!(!e.is_empty() && !e.contains("panicked"), "{args:?}: {e}");
    }
}

#[test]
fn bad_input_exits_2_naming_the_file_without_a_panic() {
    let tmp = tempfile::tempdir().unwrap();
    let cases: [(&str, &str); 5] = [
        ("empty.toml", ""),
        ("binary.toml", "\u{0}\u{1}\u{2}garbage = = ="),
        ("huge.toml", &huge_radius()),
        ("problem.toml", "suspension = \"nowhere.toml\"\n"),
        ("not-utf8.toml", ""),
    ];
    for (name, content) in cases {
        let p = tmp.path().join(name);
        if name == "not-utf8.toml" {
            std::fs::write(&p, [0xff, 0xfe, 0x00, 0x41]).unwrap();
        } else {
            std::fs::write(&p, content).unwrap();
        }
        let ps = p.to_str().unwrap();
        for cmd in ["analyze", "sweep", "bench", "optimize"] {
            let mut args = vec![cmd, ps];
            if cmd == "bench" {
                args.extend(["--evals", "1"]);
            }
            if cmd == "optimize" {
                args.extend(["--starts", "1"]);
            }
            let o = hardpoint(&args);
            let e = text(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{cmd} {name}: {e}");
            assert!(
                e.contains(name),
                "{cmd} {name}: the message does not name the file: {e}"
            );
            assert!(
                !e.contains("panicked") && !e.contains("internal error"),
                "{e}"
            );
        }
    }
    // A missing file.
    let o = hardpoint(&["analyze", "/nonexistent/hardpoint.toml"]);
    assert_eq!(o.status.code(), Some(2));
}

/// The VulpesR file with a wheel radius of 5e199 mm (a fuzzing find: it loaded, and its
/// characteristics were NaN).
fn huge_radius() -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r/suspension.toml");
    std::fs::read_to_string(p)
        .unwrap()
        .replace("radius = 210.0", "radius = 5.16866709591796e199")
}

#[test]
fn bench_times_a_problem_file_and_a_suspension_file() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r");
    let o = hardpoint(&[
        "bench",
        root.join("wide.toml").to_str().unwrap(),
        "--evals",
        "20",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.contains("20 evaluations of the objective") && out.contains("22 constraints"),
        "{out}"
    );
    let o = hardpoint(&[
        "bench",
        root.join("suspension.toml").to_str().unwrap(),
        "--evals",
        "20",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("20 evaluations (prepare corner"));
    // Four designs per call: whole calls, so 22 designs become 24.
    let o = hardpoint(&[
        "bench",
        root.join("suspension.toml").to_str().unwrap(),
        "--evals",
        "22",
        "--batch",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("24 evaluations (4 designs per call: prepare corner"),
        "{}",
        text(&o.stdout)
    );
}

/// `HARDPOINT_SIMD=baseline` keeps the process on SSE2, and `bench` says which instruction
/// set it ran in; the optimisation's results are the same bits in either.
#[test]
fn hardpoint_simd_baseline_is_honoured_and_changes_no_result() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r");
    let run = |simd: Option<&str>, args: &[&str]| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_hardpoint"));
        c.args(args);
        match simd {
            Some(v) => c.env("HARDPOINT_SIMD", v),
            None => c.env_remove("HARDPOINT_SIMD"),
        };
        let o = c.output().expect("run hardpoint");
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        text(&o.stdout)
    };
    let susp = root.join("suspension.toml");
    let bench = ["bench", susp.to_str().unwrap(), "--evals", "5"];
    assert!(
        run(Some("baseline"), &bench)
            .trim_end()
            .ends_with("(baseline)")
    );
    let default = run(None, &bench);
    assert!(
        default.trim_end().ends_with("(baseline)") || default.trim_end().ends_with("(avx2+fma)"),
        "{default}"
    );
    let dir = tempfile::tempdir().unwrap();
    let wide = root.join("wide.toml");
    let json = |name: &str, simd: Option<&str>| {
        let path = dir.path().join(name);
        let args = [
            "optimize",
            wide.to_str().unwrap(),
            "--starts",
            "6",
            "--threads",
            "1",
            "--seed",
            "3",
            "--json",
            path.to_str().unwrap(),
        ];
        run(simd, &args);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        // Everything but the timings.
        v["results"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                (
                    r["objective"].clone(),
                    r["hardpoints"].clone(),
                    r["terms"].clone(),
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(json("a.json", Some("baseline")), json("b.json", None));
}
