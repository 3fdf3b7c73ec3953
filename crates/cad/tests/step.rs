//! The STEP export read back by a minimal Part 21 parser of the tests' own, and by
//! OpenCascade (`tests/cad/check_step.py`, the PyPI package `cadquery-ocp`) where it is
//! installed. The expected points come from the solver's poses converted by the tests'
//! frame reference; the expected members from the documented member table.

mod support;

use hardpoint_cad::export::{ExportOptions, PoseKind, geometry};
use hardpoint_cad::{CadFrame, Unit, step};
use hardpoint_kinematics::{Actuator, Hardpoint, Point, Suspension};
use std::collections::BTreeMap;
use support::step_parser::{self, Param};
use support::{convert, example, mm_per};

/// The members of the documented table that the example has (no ARA), by point names.
const MEMBERS: [(&str, &[&str]); 14] = [
    ("LCA_front", &["LCA1", "LCA3"]),
    ("LCA_rear", &["LCA2", "LCA3"]),
    ("UCA_front", &["UCA1", "UCA3"]),
    ("UCA_rear", &["UCA2", "UCA3"]),
    ("tie_rod", &["TR1", "TR2"]),
    ("upright_axis", &["LCA3", "UCA3"]),
    ("spin_axis", &["SPN", "WCN"]),
    ("rod", &["PR1", "PR2"]),
    ("rocker", &["PR2", "RKP", "DM1"]),
    ("rocker_axis", &["RKP", "RKA"]),
    ("damper", &["DM1", "DM2"]),
    ("drop_link", &["AR1", "AR2"]),
    ("arb_lever", &["AR2", "ARP"]),
    ("rocker_arb_arm", &["RKP", "AR1"]),
];

struct Expected {
    /// Name → point in mm, in the export frame.
    points: BTreeMap<String, [f64; 3]>,
    /// Member name → point names.
    lines: BTreeMap<String, Vec<String>>,
}

/// The points of every pose from the solver itself, moved to `frame` by the reference.
fn expected(s: &Suspension, frame: &str, steer: f64) -> Expected {
    let corner = s.corner().unwrap();
    let linkage = s.linkage(&corner).unwrap().unwrap();
    let t = s.analysis.travel;
    let mut points = BTreeMap::new();
    let mut lines = BTreeMap::new();
    for (pose, sfx, travel, rack) in [
        ("ride", "", 0.0, 0.0),
        ("bump", "_bump", t, 0.0),
        ("droop", "_droop", -t, 0.0),
        ("rack_left", "_rack_left", 0.0, -steer),
        ("rack_right", "_rack_right", 0.0, steer),
    ] {
        let p = corner.solve(travel, rack, s.analysis.travel_at).unwrap();
        let moved = linkage.solve(&corner, &p).unwrap();
        let mut put = |name: &str, corner_frame: Point| {
            let f = s.to_file_frame(&corner_frame);
            points.insert(
                format!("{name}{sfx}"),
                convert([f.x, f.y, f.z], s.frame.name(), frame),
            );
        };
        for h in Hardpoint::ALL {
            put(h.name(), p.point(&corner, h));
        }
        put("CP", p.cp);
        let spring = moved.spring.unwrap();
        let rod = spring.rod.unwrap();
        let bar = moved.bar.unwrap();
        let Actuator::Rocker { rkp, rka, .. } = s.actuation.unwrap().layout else {
            panic!()
        };
        let arp = s.anti_roll_bar.unwrap().arp;
        // Body-fixed points are in the file frame already: through the corner frame and back.
        for (n, q) in [
            ("PR1", rod.pr1),
            ("PR2", rod.pr2),
            ("DM1", spring.dm1),
            ("DM2", spring.dm2),
            ("AR1", bar.ar1),
            ("AR2", bar.ar2),
            ("RKP", s.to_file_frame(&rkp)),
            ("RKA", s.to_file_frame(&rka)),
            ("ARP", s.to_file_frame(&arp)),
        ] {
            put(n, q);
        }
        let _ = pose;
        for (m, ends) in MEMBERS {
            lines.insert(
                format!("{m}{sfx}"),
                ends.iter().map(|e| format!("{e}{sfx}")).collect(),
            );
        }
    }
    Expected { points, lines }
}

fn export(s: &Suspension, frame: CadFrame, unit: Unit) -> String {
    let opts = ExportOptions {
        frame,
        unit,
        steer: 20.0,
    };
    step::write(
        &geometry(s, &PoseKind::ALL, &opts).unwrap(),
        unit,
        "VulpesR rear",
        "2026-01-01T00:00:00",
    )
}

#[test]
fn every_named_point_and_member_reads_back_with_a_minimal_parser() {
    let s = Suspension::load(example("suspension.toml")).unwrap();
    for (fname, frame) in [("sae", CadFrame::Sae), ("solidworks", CadFrame::Solidworks)] {
        for (uname, unit) in [("mm", Unit::Mm), ("in", Unit::In)] {
            let want = expected(&s, fname, 20.0);
            let text = export(&s, frame, unit);
            let f = step_parser::parse(&text);
            f.check_references();
            assert!(
                f.header
                    .contains("FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'))")
            );
            if unit == Unit::In {
                assert!(text.contains("LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),#"));
                assert!(text.contains("(CONVERSION_BASED_UNIT('INCH',#"));
            }
            let mut names = BTreeMap::new();
            for (id, inst) in f.of("CARTESIAN_POINT") {
                let [Param::Str(name), Param::List(c)] = &inst.params[..] else {
                    panic!("{inst:?}")
                };
                let xyz: Vec<f64> = c
                    .iter()
                    .map(|p| match p {
                        Param::Num(x) => *x * mm_per(uname),
                        _ => panic!(),
                    })
                    .collect();
                let w = want
                    .points
                    .get(name)
                    .unwrap_or_else(|| panic!("unexpected {name}"));
                for k in 0..3 {
                    assert!(
                        (xyz[k] - w[k]).abs() < 1e-6,
                        "{name} in {fname} {uname}: {xyz:?} vs {w:?}"
                    );
                }
                assert!(names.insert(id, name.clone()).is_none());
            }
            assert_eq!(names.len(), want.points.len(), "every point once");
            let mut lines = 0;
            for (_, inst) in f.of("POLYLINE") {
                let [Param::Str(name), Param::List(refs)] = &inst.params[..] else {
                    panic!()
                };
                let through: Vec<String> = refs
                    .iter()
                    .map(|r| match r {
                        Param::Ref(i) => names[i].clone(),
                        _ => panic!(),
                    })
                    .collect();
                assert_eq!(Some(&through), want.lines.get(name), "{name}");
                lines += 1;
            }
            assert_eq!(lines, want.lines.len());
            // One curve set per pose, named after it, holding its points and lines.
            let sets: Vec<String> = f
                .of("GEOMETRIC_CURVE_SET")
                .map(|(_, i)| match &i.params[0] {
                    Param::Str(n) => n.clone(),
                    _ => panic!(),
                })
                .collect();
            assert_eq!(sets, ["ride", "bump", "droop", "rack_left", "rack_right"]);
            assert_eq!(
                f.of("GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION")
                    .count(),
                1
            );
            assert_eq!(f.of("SHAPE_DEFINITION_REPRESENTATION").count(), 1);
        }
    }
}

fn json(want: &Expected, unit_mm: f64) -> String {
    let pts: Vec<String> = want
        .points
        .iter()
        .map(|(n, p)| format!("\"{n}\": [{:?}, {:?}, {:?}]", p[0], p[1], p[2]))
        .collect();
    let lines: Vec<String> = want
        .lines
        .iter()
        .map(|(n, ps)| {
            format!(
                "\"{n}\": [{}]",
                ps.iter()
                    .map(|p| format!("\"{p}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
        .collect();
    format!(
        "{{\"unit_mm\": {unit_mm:?}, \"points\": {{{}}}, \"lines\": {{{}}}}}\n",
        pts.join(", "),
        lines.join(", ")
    )
}

#[test]
fn opencascade_reads_every_named_point_and_member() {
    let script = format!(
        "{}/../../tests/cad/check_step.py",
        env!("CARGO_MANIFEST_DIR")
    );
    let probe = std::process::Command::new("python3")
        .args(["-c", "import OCP"])
        .output();
    if !probe.is_ok_and(|o| o.status.success()) {
        println!(
            "note: OpenCascade (python3 -m pip install cadquery-ocp) is not importable: STEP read-back by OpenCascade skipped"
        );
        return;
    }
    let s = Suspension::load(example("suspension.toml")).unwrap();
    let dir = std::env::temp_dir().join(format!("hardpoint-cad-step-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (fname, frame, uname, unit) in [
        ("sae", CadFrame::Sae, "mm", Unit::Mm),
        ("solidworks", CadFrame::Solidworks, "in", Unit::In),
    ] {
        let step_file = dir.join(format!("{fname}-{uname}.step"));
        let json_file = dir.join(format!("{fname}-{uname}.json"));
        std::fs::write(&step_file, export(&s, frame, unit)).unwrap();
        std::fs::write(&json_file, json(&expected(&s, fname, 20.0), mm_per(uname))).unwrap();
        let out = std::process::Command::new("python3")
            .arg(&script)
            .arg(&step_file)
            .arg(&json_file)
            .output()
            .unwrap();
        let said = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{fname} {uname}: {said}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        println!("{fname} {uname}: {said}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
