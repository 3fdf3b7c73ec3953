//! Every file the tool writes goes to a temporary file in the same folder and is renamed into
//! place: the results parse, and a run that fails leaves the previous file byte for byte and
//! no temporary file behind.
//!
//! The failures are made with paths that fail for root too (CI runs as root, so read-only
//! permissions would not stop it): a destination that is an existing non-empty directory, a
//! path through a regular file, and a trailing slash after an existing file (the rename fails
//! after the data was written to the temporary file).

mod support;

use hardpoint_kinematics::Suspension;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;
use support::*;

/// The example's file `name` as an argument.
fn example_arg(name: &str) -> String {
    example_file(name).to_str().unwrap().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The names in a folder, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// No temporary file of `write_atomic` is left in `dir`.
fn no_temp_files(dir: &Path) {
    let left: Vec<String> = listing(dir)
        .into_iter()
        .filter(|n| n.starts_with(".hardpoint-") || n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporary files left in {dir:?}: {left:?}");
}

/// A failed run: exit code 2 and a message naming the path.
fn fails_naming(o: &Output, path: &str) {
    assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
    let e = stderr(o);
    assert!(e.contains(path), "message does not name {path}: {e}");
    assert!(e.contains("cannot write"), "{e}");
    assert!(!e.contains("panicked"), "{e}");
}

struct Outputs {
    csv: PathBuf,
    json: PathBuf,
    best: PathBuf,
}

fn optimize(dir: &Path) -> Outputs {
    let out = Outputs {
        csv: dir.join("X.csv"),
        json: dir.join("X.json"),
        best: dir.join("X.toml"),
    };
    let o = hardpoint(&[
        "optimize",
        &example_arg("wide.toml"),
        "--starts",
        "4",
        "--threads",
        "1",
        "--max-evals",
        "300",
        "--out",
        s(&out.csv),
        "--json",
        s(&out.json),
        "--best",
        s(&out.best),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    out
}

#[test]
fn optimize_writes_files_that_parse_and_a_failed_write_keeps_the_previous_file() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let out = optimize(dir);
    assert_eq!(listing(dir), ["X.csv", "X.json", "X.toml"]);

    // The CSV: a header and one row per start, every row as wide as the header.
    let mut r = csv::Reader::from_path(&out.csv).unwrap();
    let header = r.headers().unwrap().clone();
    assert_eq!(&header[0], "start");
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 4);
    assert!(rows.iter().all(|row| row.len() == header.len()));
    // The JSON: the four runs.
    let json: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(&out.json).unwrap()).unwrap();
    assert_eq!(json["results"].as_array().unwrap().len(), 4);
    // The best design loads and analyses.
    Suspension::load(&out.best).unwrap();
    let a = hardpoint(&["analyze", s(&out.best)]);
    assert!(a.status.success(), "{}", stderr(&a));

    let before: Vec<Vec<u8>> = [&out.csv, &out.json, &out.best]
        .iter()
        .map(|p| fs::read(p).unwrap())
        .collect();
    let unchanged = || {
        for (p, b) in [&out.csv, &out.json, &out.best].iter().zip(&before) {
            assert_eq!(&fs::read(p).unwrap(), b, "{p:?} changed");
        }
        no_temp_files(dir);
    };

    // 1. The rename fails after the data is written: `X.toml/` names the existing file as a
    //    folder. The previous best design stays as it was.
    let slash = format!("{}/", s(&out.best));
    let o = hardpoint(&[
        "optimize",
        &example_arg("wide.toml"),
        "--starts",
        "1",
        "--threads",
        "1",
        "--max-evals",
        "50",
        "--best",
        &slash,
    ]);
    fails_naming(&o, &slash);
    unchanged();

    // 2. The destination is an existing, non-empty directory: it cannot be renamed over.
    let taken = dir.join("taken.csv");
    fs::create_dir(&taken).unwrap();
    fs::write(taken.join("keep.txt"), b"keep").unwrap();
    let o = hardpoint(&[
        "optimize",
        &example_arg("wide.toml"),
        "--starts",
        "1",
        "--max-evals",
        "50",
        "--out",
        s(&taken),
    ]);
    fails_naming(&o, s(&taken));
    assert_eq!(listing(&taken), ["keep.txt"]);
    assert_eq!(fs::read(taken.join("keep.txt")).unwrap(), b"keep");
    unchanged();

    // 3. A folder that is a regular file: the temporary file cannot even be created.
    let through = out.csv.join("X.json");
    let o = hardpoint(&[
        "optimize",
        &example_arg("wide.toml"),
        "--starts",
        "1",
        "--max-evals",
        "50",
        "--json",
        s(&through),
    ]);
    fails_naming(&o, s(&through));
    unchanged();

    // 4. A run that fails on its input writes nothing.
    let broken = dir.join("broken.toml");
    fs::write(&broken, "suspension = \"missing.toml\"\n").unwrap();
    let o = hardpoint(&[
        "optimize",
        s(&broken),
        "--starts",
        "1",
        "--out",
        s(&out.csv),
        "--json",
        s(&out.json),
        "--best",
        s(&out.best),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    fs::remove_file(&broken).unwrap();
    unchanged();

    // 5. A good run replaces the files whole (same seed and starts: the same designs).
    let again = optimize(dir);
    let best_again = fs::read(&again.best).unwrap();
    assert_eq!(best_again, before[2], "same seed, same best design");
    let rows = csv::Reader::from_path(&again.csv)
        .unwrap()
        .records()
        .count();
    assert_eq!(rows, 4);
    no_temp_files(dir);
}

#[test]
fn sweep_outputs_and_plots_are_written_atomically() {
    let help = hardpoint(&["sweep", "--help"]);
    assert!(help.status.success());
    let help = String::from_utf8_lossy(&help.stdout).into_owned();
    assert!(
        help.contains("--plot-out") && help.contains("--out"),
        "{help}"
    );

    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let csv_path = dir.join("curves.csv");
    let svg = dir.join("curves.svg");
    let png = dir.join("curves.png");
    let susp = example_arg("suspension.toml");
    for plot in [&svg, &png] {
        let o = hardpoint(&[
            "sweep",
            &susp,
            "--travel",
            "-30:30:10",
            "--no-gradients",
            "--out",
            s(&csv_path),
            "--plot-out",
            s(plot),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let svg_text = fs::read_to_string(&svg).unwrap();
    assert!(svg_text.trim_end().ends_with("</svg>"), "incomplete SVG");
    assert!(fs::read(&png).unwrap().starts_with(b"\x89PNG\r\n\x1a\n"));
    let rows = csv::Reader::from_path(&csv_path).unwrap().records().count();
    assert_eq!(rows, 7);
    let before: Vec<(PathBuf, Vec<u8>)> = [&csv_path, &svg, &png]
        .iter()
        .map(|p| (p.to_path_buf(), fs::read(p).unwrap()))
        .collect();
    let unchanged = || {
        for (p, b) in &before {
            assert_eq!(&fs::read(p).unwrap(), b, "{p:?} changed");
        }
        no_temp_files(dir);
    };

    // The plot's rename fails (trailing slash after the existing file): the old plot stays.
    for plot in [&svg, &png] {
        let slash = format!("{}/", s(plot));
        let o = hardpoint(&[
            "sweep",
            &susp,
            "--travel",
            "-20:20:10",
            "--no-gradients",
            "--plot-out",
            &slash,
        ]);
        fails_naming(&o, &slash);
        unchanged();
    }
    // The CSV's destination is a non-empty directory.
    let taken = dir.join("taken.csv");
    fs::create_dir(&taken).unwrap();
    fs::write(taken.join("keep.txt"), b"keep").unwrap();
    let o = hardpoint(&["sweep", &susp, "--no-gradients", "--out", s(&taken)]);
    fails_naming(&o, s(&taken));
    assert_eq!(listing(&taken), ["keep.txt"]);
    unchanged();
    // A sweep of a file that does not load writes neither output nor plot.
    let broken = dir.join("broken.toml");
    fs::write(&broken, "frame = \"sae\"\n").unwrap();
    let o = hardpoint(&[
        "sweep",
        s(&broken),
        "--out",
        s(&csv_path),
        "--plot-out",
        s(&svg),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    fs::remove_file(&broken).unwrap();
    unchanged();
}

#[test]
fn analyze_out_keeps_the_previous_file_when_the_write_fails() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let out = dir.join("a.json");
    let susp = example_arg("suspension.toml");
    let o = hardpoint(&["analyze", &susp, "--format", "json", "--out", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = fs::read(&out).unwrap();
    serde_json::from_slice::<serde_json::Value>(&before).unwrap();
    let slash = format!("{}/", s(&out));
    let o = hardpoint(&["analyze", &susp, "--format", "csv", "--out", &slash]);
    fails_naming(&o, &slash);
    assert_eq!(fs::read(&out).unwrap(), before);
    no_temp_files(dir);
}
