//! `hardpoint analyze CAR.toml` end to end: the JSON's shape, the combinations of motions,
//! negative values as typed, the library's numbers, CSV, and the flags of the other kind of
//! file refused with a message naming them.

mod support;

use hardpoint_car::{Car, CarFile, CarMotion};
use serde_json::Value;
use std::path::{Path, PathBuf};
use support::*;

#[test]
fn json_positions_are_every_combination_with_four_wheels() {
    let car = example_file("car.toml");
    let o = hardpoint(&[
        "analyze",
        car.to_str().unwrap(),
        "--roll=-2,0,2",
        "--steering-wheel",
        "-90:90:90",
        "--heave",
        "5",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["name"], "VulpesR");
    assert_eq!(v["frame"], "iso");
    let ps = v["positions"].as_array().unwrap();
    assert_eq!(ps.len(), 9, "3 rolls × 3 steering-wheel angles");
    // The steering wheel varies fastest.
    assert_eq!(ps[0]["roll"], -2.0);
    assert_eq!(ps[0]["steering_wheel"], -90.0);
    assert_eq!(ps[1]["steering_wheel"], 0.0);
    assert_eq!(ps[3]["roll"], 0.0);
    for p in ps {
        assert_eq!(p["heave"], 5.0);
        assert_eq!(p["pitch"], 0.0);
        for w in ["FL", "FR", "RL", "RR"] {
            let wheel = &p["wheels"][w];
            assert!(wheel["characteristics"]["camber"].is_f64(), "{w}");
            // The example's corners have a spring-damper: the ride keys are there too.
            assert!(wheel["characteristics"]["motion_ratio"].is_f64(), "{w}");
            assert_eq!(wheel["hardpoints"]["CP"].as_array().unwrap().len(), 3);
        }
        assert!(p["car"]["front_roll_centre_height"].is_f64());
    }
    // The library's numbers for one of them.
    let lib = Car::new(CarFile::load(&car).unwrap()).unwrap();
    let m = CarMotion {
        heave: 5.0,
        roll: 2.0,
        pitch: 0.0,
        steering_wheel: 90.0,
    };
    let want = lib.position(&m).unwrap();
    let got = &ps[8];
    assert_eq!(got["roll"], 2.0);
    assert_eq!(
        got["car"]["ackermann"].as_f64().unwrap(),
        want.ackermann.unwrap()
    );
    assert_eq!(
        got["wheels"]["FR"]["travel"].as_f64().unwrap(),
        want.wheels[1].travel
    );
    assert_eq!(
        got["wheels"]["FR"]["characteristics"]["camber"]
            .as_f64()
            .unwrap(),
        want.wheels[1].characteristics.camber
    );
    // ISO frame: the right wheels' contact patches at negative y.
    let cp = &got["wheels"]["RR"]["hardpoints"]["CP"];
    assert!(cp[1].as_f64().unwrap() < 0.0);
    let pb = &v["pitch_balance"];
    assert!(pb["pitch_gradient_braking"].as_f64().unwrap() > 0.0);
    assert!(v["roll_balance"]["roll_gradient"].as_f64().unwrap() > 0.0);
}

/// A car file's `frame` sets the axes of the reported points: SAE is ISO with y and z negated.
#[test]
fn the_car_files_frame_sets_the_axes_of_its_points() {
    let dir = tempfile::tempdir().unwrap();
    for f in ["car.toml", "front.toml", "suspension.toml"] {
        std::fs::copy(example_file(f), dir.path().join(f)).unwrap();
    }
    let car_text = std::fs::read_to_string(example_file("car.toml")).unwrap();
    let sae = dir.path().join("car-sae.toml");
    std::fs::write(
        &sae,
        car_text.replacen("name = ", "frame = \"sae\"\nname = ", 1),
    )
    .unwrap();
    let json = |path: &Path| -> Value {
        let o = hardpoint(&[
            "analyze",
            path.to_str().unwrap(),
            "--roll=1.5",
            "--format=json",
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let (iso, sae) = (json(&dir.path().join("car.toml")), json(&sae));
    assert_eq!(
        (iso["frame"].as_str(), sae["frame"].as_str()),
        (Some("iso"), Some("sae"))
    );
    let mut compared = 0;
    for w in ["FL", "FR", "RL", "RR"] {
        let (a, b) = (
            iso["positions"][0]["wheels"][w]["hardpoints"]
                .as_object()
                .unwrap(),
            sae["positions"][0]["wheels"][w]["hardpoints"]
                .as_object()
                .unwrap(),
        );
        for (name, p) in a {
            let (p, q) = (p.as_array().unwrap(), b[name].as_array().unwrap());
            let c = |v: &Value| v.as_f64().unwrap();
            assert_eq!(
                [c(&q[0]), c(&q[1]), c(&q[2])],
                [c(&p[0]), -c(&p[1]), -c(&p[2])],
                "{w} {name}"
            );
            compared += 1;
        }
    }
    assert_eq!(compared, 24);
    let bad = dir.path().join("car-bad.toml");
    std::fs::write(
        &bad,
        car_text.replacen("name = ", "frame = \"nasa\"\nname = ", 1),
    )
    .unwrap();
    let o = hardpoint(&["analyze", bad.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(text(&o.stderr).contains("frame"), "{}", text(&o.stderr));
}

#[test]
fn table_and_csv() {
    let car = example_file("car.toml");
    let c = car.to_str().unwrap();
    let o = hardpoint(&["analyze", c, "--pitch", "-1,1"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let t = text(&o.stdout);
    for row in [
        "pitch",
        "travel (lca3) RR",
        "camber RL",
        "pitch_gradient_braking",
    ] {
        assert!(t.contains(row), "{row} missing:\n{t}");
    }
    let o = hardpoint(&["analyze", c, "--heave=-10,10", "--format", "csv"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let csv = text(&o.stdout);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3, "a header and two positions");
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(&header[..4], ["heave", "roll", "pitch", "steering_wheel"]);
    assert!(header.contains(&"camber_RR") && header.contains(&"motion_ratio_FL"));
    assert_eq!(lines[1].split(',').count(), header.len());
    assert!(lines[1].starts_with("-10,"));
}

#[test]
fn corner_flags_on_a_car_and_car_flags_on_a_corner_are_refused() {
    let car = example_file("car.toml");
    let o = hardpoint(&["analyze", car.to_str().unwrap(), "--travel", "10"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("--travel is for a corner file"));
    let corner = example_file("suspension.toml");
    let o = hardpoint(&["analyze", corner.to_str().unwrap(), "--roll", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--roll is for a car file"));
}

#[test]
fn a_motion_the_car_cannot_reach_names_the_motion_and_the_wheel() {
    let car = example_file("car.toml");
    let o = hardpoint(&["analyze", car.to_str().unwrap(), "--heave", "400"]);
    assert!(!o.status.success());
    let e = text(&o.stderr);
    assert!(e.contains("heave 400 mm"), "{e}");
    assert!(e.contains("wheel"), "{e}");
}

#[test]
fn sweep_of_a_car_is_the_ackermann_curve_by_default() {
    let car = example_file("car.toml");
    let c = car.to_str().unwrap();
    let o = hardpoint(&["sweep", c]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let csv = text(&o.stdout);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 62, "a header and −150:150:5");
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let value =
        |line: &str, name: &str| -> String { line.split(',').nth(col(name)).unwrap().into() };
    assert_eq!(value(lines[1], "steering_wheel"), "-150");
    assert_eq!(value(lines[61], "steering_wheel"), "150");
    // The straight-ahead row has no Ackermann; a 90° turn has the library's.
    assert_eq!(value(lines[31], "ackermann"), "");
    let lib = Car::new(CarFile::load(&car).unwrap()).unwrap();
    let want = lib.steering(90.0).unwrap().ackermann.unwrap();
    let got: f64 = value(lines[49], "ackermann").parse().unwrap();
    assert_eq!(got, want);
    // Roll sweeps as typed, and a corner's option is refused by name.
    let o = hardpoint(&["sweep", c, "--roll=-2:2:1", "--steering-wheel", "0"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(text(&o.stdout).lines().count(), 6);
    let o = hardpoint(&["sweep", c, "--travel", "10"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--travel is for a corner file"));
}

#[test]
fn sweep_of_a_car_plots_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let car = example_file("car.toml");
    let c = car.to_str().unwrap();
    // The Ackermann curve's default charts: Ackermann, both road-wheel angles, camber, toe.
    let png_path = dir.path().join("ackermann.png");
    let o = hardpoint(&["sweep", c, "--plot-out", png_path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(
        text(&o.stdout).lines().count(),
        62,
        "the CSV as without a plot"
    );
    let bytes = std::fs::read(&png_path).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    // Four charts: two columns of 1000 px, two rows of 560 px.
    assert_eq!((info.width, info.height), (2000, 1120));
    // Not a blank page: some pixels are neither white nor grey (the lines' colours).
    let coloured = buf[..info.buffer_size()]
        .chunks(3)
        .filter(|p| p[0].abs_diff(p[1]) > 40 || p[1].abs_diff(p[2]) > 40)
        .count();
    assert!(coloured > 1000, "{coloured} coloured pixels");
    // SVG, chosen keys, along roll with a line per wheel and steering-wheel angle.
    let svg_path = dir.path().join("roll.svg");
    let o = hardpoint(&[
        "sweep",
        c,
        "--roll=-2:2:0.5",
        "--steering-wheel",
        "0,90",
        "--plot",
        "camber,ackermann",
        "--plot-out",
        svg_path.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for t in [
        "camber vs roll",
        "Ackermann vs roll",
        "roll (deg, + right side down)",
        "FL, steering wheel 0 deg",
        "RR, steering wheel 90 deg",
        "Ackermann, steering wheel 90 deg",
    ] {
        assert!(svg.contains(t), "{t} missing");
    }
    // 8 camber lines (4 wheels × 2 angles) and Ackermann's one (undefined straight ahead),
    // each with its legend sample, and the dashed line at 0.
    let polylines = svg.matches("<polyline").count();
    assert!(polylines >= 9, "{polylines} polylines");
    // What a car cannot plot, and a car key on a corner, are refused by name.
    let x = dir.path().join("x.svg");
    let o = hardpoint(&[
        "sweep",
        c,
        "--plot",
        "camber_gain",
        "--plot-out",
        x.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("camber_gain"),
        "{}",
        text(&o.stderr)
    );
    let o = hardpoint(&["sweep", c, "--plot", "ackermann"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("--plot-out"),
        "{}",
        text(&o.stderr)
    );
    let corner = example_file("suspension.toml");
    let o = hardpoint(&[
        "sweep",
        corner.to_str().unwrap(),
        "--plot",
        "ackermann",
        "--plot-out",
        x.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("--plot ackermann is for a car file"),
        "{}",
        text(&o.stderr)
    );
    assert!(!x.exists());
}

#[test]
fn optimize_a_car_problem_writes_a_car_that_analyses() {
    let problem = example_file("car-problem.toml");
    let dir = tempfile::tempdir().unwrap();
    let best = dir.path().join("best");
    let o = hardpoint(&[
        "optimize",
        problem.to_str().unwrap(),
        "--starts",
        "4",
        "--threads",
        "2",
        "--best",
        best.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("best design, term by term"), "{out}");
    assert!(out.contains("front.TR2.x"), "{out}");
    // The run's first lines are the corner problem's, with why the multi-start stopped.
    assert!(
        out.contains("4 local runs in") && out.contains("; all starts done)"),
        "{out}"
    );
    // The written car loads, and its front corner carries the design.
    let lib = Car::new(CarFile::load(best.join("car.toml")).unwrap()).unwrap();
    let start = Car::new(CarFile::load(example_file("car.toml")).unwrap()).unwrap();
    assert_eq!(lib.file.rear.hardpoints, start.file.rear.hardpoints);
    assert_ne!(lib.file.front.hardpoints, start.file.front.hardpoints);
    let o = hardpoint(&["analyze", best.join("car.toml").to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // A report format that is not there for a car yet is refused by name.
    let o = hardpoint(&["optimize", problem.to_str().unwrap(), "--json", "x.json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--json is not available for a car problem"));
}

/// A corner file's text on the other side of the car: every point's lateral coordinate
/// negated (a three-number array in `[hardpoints]`, `[actuation]`, `[anti_roll_bar]`), its
/// `[packaging]` (not read by the car) left out; `tr1_z` is added to TR1's third coordinate.
fn mirrored(text: &str, tr1_z: f64) -> String {
    let mut table: toml::Table = toml::from_str(text).unwrap();
    table.remove("packaging");
    for section in ["hardpoints", "actuation", "anti_roll_bar"] {
        let Some(toml::Value::Table(t)) = table.get_mut(section) else {
            continue;
        };
        for (key, v) in t.iter_mut() {
            if let toml::Value::Array(a) = v
                && a.len() == 3
                && a.iter().all(toml::Value::is_float)
            {
                let y = a[1].as_float().unwrap();
                a[1] = (-y).into();
                if key == "TR1" {
                    a[2] = (a[2].as_float().unwrap() + tr1_z).into();
                }
            }
        }
    }
    toml::to_string(&table).unwrap()
}

/// The example car in a temporary folder with its front axle named side by side, the right
/// file the mirror image of the left with TR1 moved by `tr1_z` (mm, file frame).
fn asymmetric_car(tr1_z: f64) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    for f in ["front.toml", "suspension.toml"] {
        std::fs::copy(example_file(f), dir.path().join(f)).unwrap();
    }
    let front = std::fs::read_to_string(example_file("front.toml")).unwrap();
    std::fs::write(dir.path().join("fr.toml"), mirrored(&front, tr1_z)).unwrap();
    let car = std::fs::read_to_string(example_file("car.toml"))
        .unwrap()
        .replacen(
            "front = \"front.toml\"",
            "front_left = \"front.toml\"\nfront_right = \"fr.toml\"",
            1,
        );
    let path = dir.path().join("car.toml");
    std::fs::write(&path, car).unwrap();
    (dir, path)
}

#[test]
fn an_asymmetric_car_analyses_and_sweeps() {
    let (_dir, path) = asymmetric_car(-2.0);
    let c = path.to_str().unwrap();
    let o = hardpoint(&["analyze", c, "--heave", "15", "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let toe = |w: &str| {
        v["positions"][0]["wheels"][w]["characteristics"]["toe"]
            .as_f64()
            .unwrap()
    };
    let lib = Car::new(CarFile::load(&path).unwrap()).unwrap();
    let p = lib
        .position(&CarMotion {
            heave: 15.0,
            ..CarMotion::default()
        })
        .unwrap();
    for (i, w) in ["FL", "FR", "RL", "RR"].into_iter().enumerate() {
        assert_eq!(toe(w), p.wheels[i].characteristics.toe, "{w}");
    }
    assert!((toe("FL") - toe("FR")).abs() > 1e-3, "the moved tie rod");
    // The mirror image with nothing moved: the symmetric car's numbers.
    let (_dir2, same) = asymmetric_car(0.0);
    let o2 = hardpoint(&[
        "analyze",
        same.to_str().unwrap(),
        "--heave",
        "15",
        "--format",
        "json",
    ]);
    let o3 = hardpoint(&[
        "analyze",
        example_file("car.toml").to_str().unwrap(),
        "--heave",
        "15",
        "--format",
        "json",
    ]);
    let (a, b): (Value, Value) = (
        serde_json::from_slice(&o2.stdout).unwrap(),
        serde_json::from_slice(&o3.stdout).unwrap(),
    );
    for w in ["FL", "FR", "RL", "RR"] {
        let t = |v: &Value| {
            v["positions"][0]["wheels"][w]["characteristics"]["toe"]
                .as_f64()
                .unwrap()
        };
        assert!((t(&a) - t(&b)).abs() < 1e-9, "{w}");
    }
    let o = hardpoint(&["sweep", c, "--roll=-2:2:1", "--steering-wheel", "30"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(text(&o.stdout).lines().count(), 6);
    // And the table.
    let o = hardpoint(&["analyze", c]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // The export writes FR from its own file (TR1 2 mm off the mirror image), not FL mirrored.
    let o = hardpoint(&["export", c, "--format", "csv", "--pose", "ride"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let csv = text(&o.stdout);
    assert!(
        csv.lines().any(|l| l == "FL_TR1,-704.8,-411.45,-194.6"),
        "{csv}"
    );
    assert!(
        csv.lines().any(|l| l == "FR_TR1,-704.8,411.45,-196.6"),
        "{csv}"
    );
}
