//! `hardpoint loads` end to end: the JSON's shape and frames, a case chosen by name, the
//! bump case's numbers against the library, and errors that name what is wrong.

mod support;

use hardpoint_kinematics::Suspension;
use hardpoint_loads::{Loads, Member};
use serde_json::Value;
use std::path::{Path, PathBuf};
use support::*;

#[test]
fn json_has_every_case_member_and_factor_in_the_file_frame() {
    let file = example();
    let o = hardpoint(&["loads", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["frame"], "sae");
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases[0]["name"], "bump 3 g");
    // The example is SAE (z down): the ground pushes the tyre up, a negative z.
    let fz = cases[0]["force"][2].as_f64().unwrap();
    assert!(fz < 0.0, "{fz}");
    // The library's figures for the same case, member by member, and the file-frame ends.
    let susp = Suspension::load(&file).unwrap();
    let loads = Loads::new(&susp).unwrap();
    let lib = loads.solve(&loads.cases()[0]).unwrap();
    for m in Member::ALL {
        let f = lib.forces.get(m).unwrap();
        let j = &cases[0]["members"][m.key()];
        assert_eq!(j["axial"].as_f64().unwrap(), f.axial, "{m}");
        let a = susp.to_file_frame(&f.a);
        assert_eq!(j["a"][1].as_f64().unwrap(), a.y, "{m}");
    }
    assert!(cases[0]["safety"]["rod"]["buckling"].as_f64().unwrap() > 0.0);
    // Tension is positive: the damper pushes back in bump.
    assert!(cases[0]["members"]["damper"]["axial"].as_f64().unwrap() < 0.0);
}

#[test]
fn one_case_by_name_and_an_unknown_name_lists_the_cases() {
    let file = example();
    let f = file.to_str().unwrap();
    let o = hardpoint(&["loads", f, "--case", "braking 1.5 g", "--format", "csv"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.lines().skip(1).all(|l| l.starts_with("braking 1.5 g,")),
        "{out}"
    );
    let o = hardpoint(&["loads", f, "--case", "wobble"]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(
        e.contains("no load case named \"wobble\"") && e.contains("bump 3 g"),
        "{e}"
    );
}

#[test]
fn a_corner_without_masses_or_actuation_is_an_error_naming_why() {
    let dir = tempfile::tempdir().unwrap();
    let mut susp = Suspension::load(example()).unwrap();
    susp.vehicle.sprung_mass = None;
    let no_mass = dir.path().join("no_mass.toml");
    std::fs::write(&no_mass, susp.to_toml_string()).unwrap();
    let o = hardpoint(&["loads", no_mass.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("vehicle.sprung_mass"),
        "{}",
        text(&o.stderr)
    );

    let mut susp = Suspension::load(example()).unwrap();
    susp.actuation = None;
    susp.anti_roll_bar = None;
    let bare = dir.path().join("bare.toml");
    std::fs::write(&bare, susp.to_toml_string()).unwrap();
    let o = hardpoint(&["loads", bare.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("no [actuation]"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn file_load_cases_are_read_and_written_back() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(example()).unwrap();
    let with = format!(
        "{base}\n[[load_case]]\nname = \"pothole\"\nfz = -5000.0\ntravel = 10.0\n\n[members.rod]\nwall = 1.25\n"
    );
    let path = dir.path().join("cases.toml");
    std::fs::write(&path, &with).unwrap();
    let o = hardpoint(&["loads", path.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 1);
    assert_eq!(cases[0]["name"], "pothole");
    assert_eq!(cases[0]["travel"], 10.0);
    // fz in N in the file's (SAE) frame: −5000 is upward.
    assert_eq!(cases[0]["force"][2].as_f64().unwrap(), -5000.0);
    // The suspension keeps the tables through a write and a read.
    let susp = Suspension::load(&path).unwrap();
    let again = Suspension::from_toml_str(&susp.to_toml_string(), "again.toml").unwrap();
    assert_eq!(again, susp);
    assert!(again.load_tables.contains_key("load_case"));
}

#[test]
fn a_rated_load_is_in_the_table_json_and_csv_and_can_govern() {
    // The example's rod is a two-force link: its rated factor is the rating over |axial|,
    // computed here from the reported axial force. 2000 N is below the bump case's rod force
    // times the target (the rod carries several kN in bump), so it fails and governs there.
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(example()).unwrap();
    let path = dir.path().join("rated.toml");
    std::fs::write(&path, format!("{base}\n[members.rod]\nrated_load = 2000\n")).unwrap();
    let f = path.to_str().unwrap();
    let o = hardpoint(&["loads", f, "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let bump = &v["cases"][0];
    let axial = bump["members"]["rod"]["axial"].as_f64().unwrap();
    let rated = bump["safety"]["rod"]["rated"].as_f64().unwrap();
    assert!(
        ((rated - 2000.0 / axial.abs()) / rated).abs() < 1e-12,
        "{rated}"
    );
    assert!(rated < 2.0, "{rated}: the rod carries {axial} N");
    // Members without a rating have a null one.
    assert!(bump["safety"]["tie_rod"]["rated"].is_null());

    let o = hardpoint(&["loads", f, "--format", "csv"]);
    let out = text(&o.stdout);
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "rated_factor").unwrap();
    let row = out
        .lines()
        .find(|l| l.starts_with("bump 3 g,rod,"))
        .unwrap();
    let x: f64 = row.split(',').nth(col).unwrap().parse().unwrap();
    assert!(((x - rated) / rated).abs() < 1e-9, "{row}");

    let o = hardpoint(&["loads", f]);
    let out = text(&o.stdout);
    let rod = out
        .lines()
        .skip_while(|l| !l.starts_with("worst case per member"))
        .find(|l| l.trim_start().starts_with("rod "))
        .unwrap();
    assert!(rod.contains("FAIL") && rod.contains("rated"), "{rod}");
}

#[test]
fn joint_forces_are_in_the_json_in_the_file_frame_and_balance_the_upper_arm() {
    // The example's upper arm carries nothing but its ball joint (its legs do not bend), so
    // its pivots' reactions balance the upright's push on it: UCA1 + UCA2 = UCA3 (the arm's
    // force on the upright), in any frame.
    let file = example();
    let o = hardpoint(&["loads", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let susp = Suspension::load(&file).unwrap();
    let signs = susp.signs().unwrap().0;
    let loads = Loads::new(&susp).unwrap();
    for (c, case) in v["cases"].as_array().unwrap().iter().zip(loads.cases()) {
        assert_eq!(c["members"]["UCA_front"]["bends"], false);
        let j = |k: &str, i: usize| c["joints"][k][i].as_f64().unwrap();
        let scale = case.force.norm();
        for i in 0..3 {
            let sum = j("UCA1", i) + j("UCA2", i);
            assert!(
                (sum - j("UCA3", i)).abs() < 1e-9 * scale,
                "{}: {i}",
                case.name
            );
        }
        // The library's corner-frame values, flipped into the (SAE) file frame.
        let lib = loads.solve(case).unwrap().forces;
        for (i, s) in signs.iter().enumerate() {
            assert_eq!(j("LCA3", i), lib.lca3[i] * s);
            assert_eq!(j("LCA2", i), lib.lca_pivots[1][i] * s);
        }
    }
}

/// The front example (a rocker and an anti-roll bar on it) with a rolled case, and its mirror
/// image (a right corner: every point's y negated, so its corner frame is mirrored from the
/// file's; the case mirrored too), written into `dir`.
fn rolled_front_files(dir: &Path) -> Vec<PathBuf> {
    let front = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r/front.toml");
    let case = "\n[[load_case]]\nname = \"rolled\"\nfx = -400.0\nfy = 1300.0\nfz = -1700.0\nroll = 1.5\nsteer = 6.0\n";
    let text = std::fs::read_to_string(front).unwrap() + case;
    let mut mirrored: toml::Table = toml::from_str(&text).unwrap();
    for table in ["hardpoints", "actuation", "anti_roll_bar"] {
        for (_, v) in mirrored[table].as_table_mut().unwrap().iter_mut() {
            if let Some(a) = v.as_array_mut()
                && a.len() == 3
            {
                a[1] = toml::Value::Float(-a[1].as_float().unwrap());
            }
        }
    }
    // The mirrored case: the lateral force and the rack's travel to the right change sign.
    let case = &mut mirrored["load_case"].as_array_mut().unwrap()[0];
    for key in ["fy", "steer"] {
        let x = case[key].as_float().unwrap();
        case[key] = toml::Value::Float(-x);
    }
    let files = [dir.join("left.toml"), dir.join("right.toml")];
    std::fs::write(&files[0], &text).unwrap();
    std::fs::write(&files[1], toml::to_string(&mirrored).unwrap()).unwrap();
    files.to_vec()
}

fn vec3(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|i| v[i].as_f64().unwrap())
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A two-force member's force on the body at its end `end` ("a" or "b"), and that end.
fn member_on(m: &Value, end: &str) -> ([f64; 3], [f64; 3]) {
    let (here, there) = if end == "a" { ("a", "b") } else { ("b", "a") };
    let (p, q) = (vec3(&m[here]), vec3(&m[there]));
    let d = sub(q, p);
    let n = dot(d, d).sqrt();
    let t = m["axial"].as_f64().unwrap();
    (d.map(|x| x / n * t), p)
}

#[test]
fn the_rocker_and_the_bar_balance_in_the_file_frame_from_the_json_alone() {
    // Everything below is read from the JSON (file frame): the rocker's loads (the rod at its
    // inner end, the damper and the drop link at their rocker ends) with the chassis's
    // reaction sum to zero, and the drop link's moment about the bar's axis balances the bar's
    // torque — for a left corner and its mirror image, whose corner frame is mirrored.
    let dir = tempfile::tempdir().unwrap();
    let mut torques = vec![];
    for file in rolled_front_files(dir.path()) {
        let o = hardpoint(&["loads", file.to_str().unwrap(), "--format", "json"]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        let c = &v["cases"][0];
        assert_eq!(c["roll"], 1.5);
        assert!(
            c["travel"].as_f64().unwrap() > 5.0,
            "rolled towards this wheel: bump"
        );
        let m = &c["members"];
        let rocker = &c["rocker"];
        let at = vec3(&rocker["at"]);
        let mut f = vec3(&rocker["force"]);
        let mut mo = vec3(&rocker["moment"]).map(|x| x * 1000.0);
        for (load, p) in [
            member_on(&m["rod"], "a"),
            member_on(&m["damper"], "b"),
            member_on(&m["drop_link"], "b"),
        ] {
            let r = cross(sub(p, at), load);
            for i in 0..3 {
                f[i] += load[i];
                mo[i] += r[i];
            }
        }
        let scale = 2000.0;
        assert!(
            dot(f, f).sqrt() < 1e-9 * scale,
            "{}: rocker force {f:?}",
            file.display()
        );
        assert!(
            dot(mo, mo).sqrt() < 1e-9 * scale * 300.0,
            "{}: rocker moment {mo:?}",
            file.display()
        );
        // The bar's lever: the drop link at its lower end and the bar's torque.
        let bar = &c["bar"];
        let (load, p) = member_on(&m["drop_link"], "a");
        let about = dot(cross(sub(p, vec3(&bar["at"])), load), vec3(&bar["axis"]));
        let torque = bar["torque"].as_f64().unwrap() * 1000.0;
        assert!(torque.abs() > 1000.0, "the bar is twisted");
        assert!(
            (about + torque).abs() < 1e-9 * scale * 300.0,
            "{}: bar {about} + {torque}",
            file.display()
        );
        torques.push(torque);
    }
    // The mirror image twists its bar the same amount the other way about the mirrored axis.
    assert!(
        (torques[0] + torques[1]).abs() < 1e-6 * torques[0].abs(),
        "{torques:?}"
    );
}
