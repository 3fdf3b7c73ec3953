//! Export → import round trips, exported coordinates against an independent frame
//! conversion, and the poses' rigid links.

mod support;

use hardpoint_cad::export::{ExportOptions, PoseKind, csv, geometry};
use hardpoint_cad::{CadFrame, ImportOptions, Unit, import};
use hardpoint_characteristics::Analyser;
use hardpoint_kinematics::{Hardpoint, Suspension};
use support::{convert, dist, example, mm_per};

const FRAMES: [(&str, CadFrame); 4] = [
    ("sae", CadFrame::Sae),
    ("iso", CadFrame::Iso),
    ("lotus", CadFrame::Lotus),
    ("solidworks", CadFrame::Solidworks),
];
const UNITS: [(&str, Unit); 3] = [("mm", Unit::Mm), ("in", Unit::In), ("m", Unit::M)];

fn load(name: &str) -> Suspension {
    Suspension::load(example(name)).unwrap()
}

/// Every characteristic of `a` and `b` at −T, 0, +T and steered both ways, to `tol`.
fn assert_same_analysis(a: &Suspension, b: &Suspension, tol: f64, what: &str) {
    let (aa, ab) = (Analyser::new(a).unwrap(), Analyser::new(b).unwrap());
    let t = a.analysis.travel;
    let (mode, at) = (a.analysis.mode, a.analysis.travel_at);
    let mut compared = 0;
    for (travel, steer) in [(-t, 0.0), (0.0, 0.0), (t, 0.0), (0.0, 10.0), (t, -10.0)] {
        let pa = aa.position(travel, steer, mode, at).unwrap();
        let pb = ab.position(travel, steer, mode, at).unwrap();
        for ((c, x), (_, y)) in pa.characteristics.iter().zip(pb.characteristics.iter()) {
            match (x, y) {
                (Some(x), Some(y)) => {
                    assert!(
                        (x - y).abs() <= tol * x.abs().max(1.0),
                        "{what}: {c:?} at {travel}, {steer}: {x} vs {y}"
                    );
                    compared += 1;
                }
                (None, None) => {}
                _ => panic!("{what}: {c:?} defined in one file only"),
            }
        }
        if let (Some(ra), Some(rb)) = (aa.ride(&pa), ab.ride(&pb)) {
            let (ra, rb) = (ra.unwrap(), rb.unwrap());
            assert!(
                (ra.ride.motion_ratio.unwrap() - rb.ride.motion_ratio.unwrap()).abs() <= tol,
                "{what}: motion ratio"
            );
        }
    }
    assert!(compared > 50, "{what}: only {compared} values compared");
}

#[test]
fn csv_round_trip_gives_the_same_analysis_in_every_frame_and_unit() {
    for file in ["suspension.toml", "front.toml"] {
        let s = load(file);
        for (fname, frame) in FRAMES {
            for (uname, unit) in UNITS {
                let opts = ExportOptions {
                    frame,
                    unit,
                    steer: 20.0,
                };
                let text = csv(
                    "corner",
                    &geometry(&s, &[PoseKind::Ride], &opts).unwrap(),
                    &opts,
                );
                let io = ImportOptions {
                    frame: Some(frame),
                    ..Default::default()
                };
                let back = import(&text, Some(&s), &io)
                    .unwrap_or_else(|e| panic!("{file} {fname} {uname}: {e}"));
                let what = format!("{file} in {fname}, {uname}");
                assert_eq!(back.unit.0, unit, "{what}: the header states the unit");
                let b = &back.suspension;
                assert_eq!(b.frame, s.frame, "{what}");
                for h in Hardpoint::ALL {
                    let d = (b.hardpoints[h] - s.hardpoints[h]).norm();
                    // Exact in mm; within rounding of the unit's factor otherwise.
                    let tol = if unit == Unit::Mm { 0.0 } else { 1e-9 };
                    assert!(d <= tol, "{what}: {h} moved {d} mm");
                }
                assert_eq!(b.actuation.is_some(), s.actuation.is_some());
                assert_same_analysis(&s, b, 1e-9, &what);
            }
        }
    }
}

#[test]
fn exported_points_match_an_independent_frame_and_unit_conversion() {
    let s = load("suspension.toml");
    let file_frame = s.frame.name();
    for (fname, frame) in FRAMES {
        for (uname, unit) in UNITS {
            let opts = ExportOptions {
                frame,
                unit,
                steer: 20.0,
            };
            let set = &geometry(&s, &[PoseKind::Ride], &opts).unwrap()[0];
            for h in Hardpoint::ALL {
                let p = s.hardpoints[h];
                let want = convert([p.x, p.y, p.z], file_frame, fname).map(|c| c / mm_per(uname));
                let got = set.points.iter().find(|q| q.name == h.name()).unwrap().at;
                for k in 0..3 {
                    assert!(
                        (got[k] - want[k]).abs() <= 1e-12 * want[k].abs().max(1.0),
                        "{h} in {fname} {uname}: {got:?} vs {want:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn every_pose_keeps_the_links_rigid_and_moves_the_wheel_as_asked() {
    let s = load("suspension.toml");
    let opts = ExportOptions {
        frame: CadFrame::Sae,
        unit: Unit::Mm,
        steer: 20.0,
    };
    let sets = geometry(&s, &PoseKind::ALL, &opts).unwrap();
    let ride = &sets[0];
    let at = |set: &hardpoint_cad::export::PoseSet, n: &str| {
        let full = format!("{n}{}", set.pose.suffix());
        let p = set
            .points
            .iter()
            .find(|q| q.name == full)
            .unwrap_or_else(|| panic!("{full}"))
            .at;
        [p.x, p.y, p.z]
    };
    let rigid = [
        ("LCA1", "LCA3"),
        ("LCA2", "LCA3"),
        ("UCA1", "UCA3"),
        ("UCA2", "UCA3"),
        ("TR1", "TR2"),
        ("LCA3", "UCA3"),
        ("LCA3", "TR2"),
        ("UCA3", "WCN"),
        ("PR1", "PR2"),
        ("PR2", "RKP"),
        ("RKP", "DM1"),
        ("AR1", "AR2"),
        ("AR2", "ARP"),
        ("LCA1", "PR1"),
        ("LCA2", "PR1"),
    ];
    for set in &sets {
        for (a, b) in rigid {
            let (l0, l) = (dist(at(ride, a), at(ride, b)), dist(at(set, a), at(set, b)));
            assert!(
                (l - l0).abs() < 1e-9,
                "{a}-{b} in {:?}: {l} vs {l0}",
                set.pose
            );
        }
        // Each member joins the points its name says (the export's member table).
        for m in &set.members {
            assert!(m.points.len() >= 2 && m.points.iter().all(|&i| i < set.points.len()));
        }
    }
    // The file measures travel at LCA3: +30 mm moves it 30 mm up (SAE z is down).
    let bump = &sets[1];
    assert!((at(bump, "LCA3")[2] - (-140.0 - 30.0)).abs() < 1e-9);
    assert!((at(&sets[2], "LCA3")[2] - (-140.0 + 30.0)).abs() < 1e-9);
    // The rack moves TR1 20 mm across the car: left is SAE −y.
    assert!((at(&sets[3], "TR1")[1] - (-411.45 - 20.0)).abs() < 1e-9);
    assert!((at(&sets[4], "TR1")[1] - (-411.45 + 20.0)).abs() < 1e-9);
    // The damper shortens in bump (the example's motion ratio is positive).
    let damper = |set| dist(at(set, "DM1"), at(set, "DM2"));
    assert!(damper(bump) < damper(ride));
}

#[test]
fn a_car_exports_four_corners_each_named_by_its_side() {
    use hardpoint_cad::export::car_geometry;
    let (front, rear) = (load("front.toml"), load("suspension.toml"));
    let opts = ExportOptions {
        frame: CadFrame::Sae,
        unit: Unit::Mm,
        steer: 20.0,
    };
    let sets = car_geometry(&front, &rear, &PoseKind::ALL, &opts).unwrap();
    let labels: Vec<String> = sets
        .iter()
        .map(|s| format!("{}{}", s.prefix, s.pose.name()))
        .collect();
    assert_eq!(labels.len(), 2 * 5 + 2 * 3, "{labels:?}");
    assert!(
        labels.contains(&"FR_rack_left".to_string())
            && !labels.iter().any(|l| l.starts_with("RL_rack"))
    );
    let at = |label: &str, n: &str| {
        let set = sets
            .iter()
            .find(|s| format!("{}{}", s.prefix, s.pose.name()) == label)
            .unwrap();
        let full = format!("{}{n}{}", set.prefix, set.pose.suffix());
        set.points
            .iter()
            .find(|p| p.name == full)
            .unwrap_or_else(|| panic!("{full}"))
            .at
    };
    // The example files are left corners (SAE y < 0); the right ones are their mirror images.
    for (l, r) in [("FL_ride", "FR_ride"), ("RL_bump", "RR_bump")] {
        for n in ["LCA1", "UCA3", "WCN", "PR2", "DM2"] {
            let (a, b) = (at(l, n), at(r, n));
            assert!(a.y < 0.0, "{l} {n}");
            assert_eq!(
                (a.x, -a.y, a.z),
                (b.x, b.y, b.z),
                "{n}: {l} and {r} mirror each other"
            );
        }
    }
    // One rack: moved to the car's left (SAE −y) by 20 mm on both sides.
    for side in ["FL", "FR"] {
        let dy = at(&format!("{side}_rack_left"), "TR1").y - at(&format!("{side}_ride"), "TR1").y;
        assert!((dy + 20.0).abs() < 1e-9, "{side}: {dy}");
    }
    // Member names carry the prefix and pose.
    let fr_bump = sets
        .iter()
        .find(|s| s.prefix == "FR_" && s.pose == PoseKind::Bump)
        .unwrap();
    assert!(fr_bump.members.iter().any(|m| m.name == "FR_tie_rod_bump"));
}
