//! The packaging check against cases worked independently: the outboard joints'
//! misalignment against the upright's rotation relative to the arm (computed in `support`),
//! a parallelogram corner whose upright only translates (worked by hand), a rim touched at a
//! known pose, a keep-out plane, errors and the file round trip.

mod support;

use hardpoint_kinematics::{Hardpoint, Suspension, TravelAt};
use hardpoint_packaging::{Check, Item, Packaging, PackagingError, Report};
use support::*;

fn vulpes() -> Suspension {
    Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    ))
    .unwrap()
}

fn item<'a>(r: &'a Report, check: Check, parts: &[&str]) -> &'a Item {
    r.items
        .iter()
        .find(|i| i.check == check && i.parts == parts)
        .unwrap_or_else(|| panic!("no {check} item {parts:?} in {:#?}", r.items))
}

/// A corner (ISO frame, left) whose arms and tie rod are parallel and of equal length, all
/// three pivot axes along x: in travel at zero rack the upright translates without turning
/// while the arms turn about x by asin(lca3 travel / 350).
fn parallelogram(packaging: &str) -> Suspension {
    let text = format!(
        r#"
frame = "iso"
axle = "rear"
[wheel]
radius = 250.0
[vehicle]
wheelbase = 1530.0
cg_height = 300.0
drive_bias = 1.0
drive_inboard = true
brake_bias = 0.4
brake_inboard = false
[hardpoints]
LCA1 = [100.0, 200.0, 100.0]
LCA2 = [-100.0, 200.0, 100.0]
LCA3 = [0.0, 550.0, 100.0]
UCA1 = [100.0, 200.0, 300.0]
UCA2 = [-100.0, 200.0, 300.0]
UCA3 = [0.0, 550.0, 300.0]
TR1 = [-80.0, 200.0, 150.0]
TR2 = [-80.0, 550.0, 150.0]
WCN = [0.0, 600.0, 200.0]
SPN = [0.0, 575.0, 200.0]
[analysis]
travel = 40.0
travel_at = "lca3"
[packaging]
grid = [9, 1]
{packaging}
"#
    );
    Suspension::from_toml_str(&text, "parallelogram.toml").unwrap()
}

#[test]
fn outboard_joints_misalign_by_the_upright_rotation_relative_to_the_arm() {
    let susp = vulpes();
    let p = Packaging::new(&susp).unwrap();
    let corner = susp.corner().unwrap();
    let r0 = *corner.reference();
    use Hardpoint::*;
    for t in [-30.0, -12.5, 10.0, 30.0] {
        for s in [-20.0, 0.0, 15.0] {
            let report = p.check_poses(&[(t, s)]).unwrap();
            let pose = corner.solve(t, s, TravelAt::Lca3).unwrap();
            let upright = rotation_from_points(
                [r0[Lca3], r0[Uca3], r0[Tr2]],
                [pose.lca3, pose.uca3, pose.tr2],
            );
            for (joint, p1, p2, ball) in [
                ("LCA3", Lca1, Lca2, pose.lca3),
                ("UCA3", Uca1, Uca2, pose.uca3),
            ] {
                let u = (r0[p2] - r0[p1]).normalize();
                let arm = rotation_about(u, r0[p1], r0[joint.parse::<Hardpoint>().unwrap()], ball);
                // The upright's rotation relative to the arm, applied to the arm's pivot axis.
                let relative = arm.transpose() * upright;
                let expected = angle_deg(u, relative * u);
                let got = item(&report, Check::Misalignment, &[joint]).worst;
                assert!(
                    (got - expected).abs() < 1e-7,
                    "{joint} at travel {t}, steer {s}: {got} deg, expected {expected}"
                );
                if t.abs() >= 10.0 || s != 0.0 {
                    assert!(
                        expected > 0.01,
                        "{joint}: a case that cannot fail ({expected})"
                    );
                }
            }
        }
    }
    // At the reference every joint is aligned, to rounding.
    let at_ref = p.check_poses(&[(0.0, 0.0)]).unwrap();
    for i in at_ref
        .items
        .iter()
        .filter(|i| i.check == Check::Misalignment)
    {
        assert!(i.worst.abs() < 1e-12, "{:?}: {}", i.parts, i.worst);
    }
}

#[test]
fn an_upright_turning_about_the_arm_axis_does_not_misalign_its_ball_joints() {
    let susp = parallelogram("");
    let p = Packaging::new(&susp).unwrap();
    let corner = susp.corner().unwrap();
    for t in [-40.0, -20.0, 25.0, 40.0] {
        let report = p.check_poses(&[(t, 0.0)]).unwrap();
        // Relative to the arm the upright turns about x, the arm's pivot axis, by θ.
        let theta = (t / 350.0f64).asin().to_degrees();
        let pose = corner.solve(t, 0.0, TravelAt::Lca3).unwrap();
        let r0 = corner.reference();
        let arm = rotation_about(V::x(), r0[Hardpoint::Lca1], r0[Hardpoint::Lca3], pose.lca3);
        assert!((angle_deg(V::y(), arm * V::y()) - theta.abs()).abs() < 1e-9);
        for j in ["LCA3", "UCA3"] {
            let m = item(&report, Check::Misalignment, &[j]).worst;
            assert!(m.abs() < 1e-9, "{j} at {t}: {m} deg");
        }
        // The tie rod's rod ends: bolts vertical (square to the tie rod, along the kingpin),
        // the tie rod turned by θ about x: misaligned by θ at both ends.
        for j in ["TR1", "TR2"] {
            let m = item(&report, Check::Misalignment, &[j]).worst;
            assert!(
                (m - theta.abs()).abs() < 1e-9,
                "{j} at {t}: {m} deg vs {theta}"
            );
        }
    }
    // Steering turns the upright about the kingpin: now the ball joints do misalign.
    let steered = p.check_poses(&[(20.0, 15.0)]).unwrap();
    assert!(item(&steered, Check::Misalignment, &["LCA3"]).worst > 0.1);
}

#[test]
fn a_tie_rod_built_to_touch_the_rim_at_full_bump_is_found_there() {
    // In the upright's frame the tie rod turns by θ about TR2 (y 550, z 150); the rim's
    // inboard edge is 90 mm inboard of WCN (y 510), where the tie rod's axis is at
    // z = 150 − 40 tan θ, 80 mm behind the spin axis (z 200): its largest distance from the
    // spin axis within the rim is √(80² + (50 + 40 tan θ)²), largest in full bump.
    let theta = (40.0f64 / 350.0).asin();
    let reach = (80.0f64.powi(2) + (50.0 + 40.0 * theta.tan()).powi(2)).sqrt();
    let tube = 12.7 / 2.0;
    for margin in [0.0, 3.0] {
        let radius = reach + tube + margin;
        let susp = parallelogram(&format!(
            "rim_radius = {radius}\nrim_width = 180.0\nrim_clearance = 0.0"
        ));
        let report = Packaging::new(&susp).unwrap().check().unwrap();
        let tie = item(&report, Check::RimClearance, &["tie_rod"]);
        assert!(
            (tie.worst - margin).abs() < 1e-9,
            "{} vs {margin}",
            tie.worst
        );
        assert_eq!((tie.at.travel, tie.at.steer), (40.0, 0.0));
    }
}

#[test]
fn keep_out_and_chassis_side_planes() {
    // The half-space below z = 90 (normal into it). In full droop LCA3 is at z = 60: its
    // spherical bearing's housing (15 mm) is 45 mm in, deeper than anything else.
    let susp = parallelogram(
        r#"
[[packaging.keep_out]]
name = "floor"
plane = { point = [0.0, 0.0, 90.0], normal = [0.0, 0.0, -1.0] }
[[packaging.chassis_side]]
name = "inboard pickups"
point = [0.0, 300.0, 0.0]
normal = [0.0, 1.0, 0.0]
points = ["LCA1", "LCA2", "TR1"]
"#,
    );
    let report = Packaging::new(&susp).unwrap().check().unwrap();
    let floor = item(&report, Check::KeepOut, &["floor", "LCA3"]);
    assert!((floor.worst - 45.0).abs() < 1e-9, "{}", floor.worst);
    assert_eq!(floor.at.travel, -40.0);
    assert!(!floor.pass);
    let side = report
        .items
        .iter()
        .find(|i| i.check == Check::ChassisSide)
        .unwrap();
    assert!((side.worst + 100.0).abs() < 1e-12 && side.pass, "{side:?}");
    assert!(!report.pass());
    assert_eq!(report.worst().unwrap().parts, ["floor", "LCA3"]);
}

#[test]
fn the_example_checks_every_part_and_pair() {
    let report = Packaging::new(&vulpes()).unwrap().check().unwrap();
    let count = |c: Check| report.items.iter().filter(|i| i.check == c).count();
    // LCA3, UCA3 and both ends of the tie rod, rod, damper and drop link.
    assert_eq!(count(Check::Misalignment), 10);
    assert!(count(Check::RimClearance) >= 3);
    // The rod is not checked against the lower arm's legs it is mounted on.
    assert!(!report.items.iter().any(|i| i.check == Check::LinkClearance
        && i.parts.contains(&"rod".to_string())
        && i.parts[0].starts_with("LCA")));
    for i in &report.items {
        assert!(i.worst.is_finite(), "{i:?}");
        assert!(i.at.travel.abs() <= 30.0 && i.at.steer.abs() <= 20.0);
    }
}

#[test]
fn bad_packaging_entries_are_errors_naming_the_key() {
    let spec_key = |extra: &str| match Packaging::new(&parallelogram(extra)) {
        Err(PackagingError::Spec(e)) => e.key,
        other => panic!("{extra}: {other:?}"),
    };
    assert_eq!(spec_key("travle = 3.0"), "packaging");
    assert_eq!(
        spec_key("[packaging.joints.XYZ]\nlimit = 3.0"),
        "packaging.joints.XYZ"
    );
    assert_eq!(
        spec_key("[packaging.joints.PR1]\nlimit = 3.0"),
        "packaging.joints.PR1"
    );
    assert_eq!(
        spec_key("[packaging.joints.TR1]\nbolt = [0.0, 0.0, 0.0]"),
        "packaging.joints.TR1.bolt"
    );
    assert_eq!(
        spec_key(
            "[[packaging.keep_out]]\nname = \"b\"\nbox = { min = [0.0, 0.0, 0.0], max = [1.0, -1.0, 1.0] }"
        ),
        "packaging.keep_out[0].box"
    );
    assert_eq!(
        spec_key("[[packaging.keep_out]]\nname = \"b\""),
        "packaging.keep_out[0]"
    );
    assert_eq!(spec_key("rim_radius = -3.0"), "packaging.rim_radius");
    let mut grid = vulpes();
    let section = grid
        .load_tables_mut()
        .entry("packaging")
        .or_insert_with(|| toml::Value::Table(Default::default()));
    section
        .as_table_mut()
        .unwrap()
        .insert("grid".into(), toml::Value::try_from([0, 5]).unwrap());
    assert!(
        matches!(Packaging::new(&grid), Err(PackagingError::Spec(e)) if e.key == "packaging.grid")
    );
    // A grid beyond what the lower arm reaches is an error naming the pose.
    let mut far = Packaging::new(&vulpes()).unwrap();
    far.set_grid(hardpoint_packaging::Grid {
        travel: 5000.0,
        rack: 0.0,
        n_travel: 3,
        n_rack: 1,
    })
    .unwrap();
    let e = far.check().unwrap_err();
    assert!(
        matches!(e, PackagingError::Pose(_)) && e.to_string().contains("5000"),
        "{e}"
    );
}

#[test]
fn the_packaging_section_is_written_back_unchanged() {
    let susp = parallelogram("rim_radius = 99.5\n[packaging.joints.TR1]\nbolt = [0.0, 0.3, 1.0]");
    let again = Suspension::from_toml_str(&susp.to_toml_string(), "again.toml").unwrap();
    assert_eq!(again.load_tables, susp.load_tables);
    let (a, b) = (
        Packaging::new(&susp).unwrap().check().unwrap(),
        Packaging::new(&again).unwrap().check().unwrap(),
    );
    assert_eq!(a, b);
}

#[test]
fn parallel_legs_of_the_parallelogram_keep_their_hand_worked_distance() {
    // The upper front leg is the lower one moved up 200 mm, in every pose at zero rack (both
    // arms turn by θ about parallel axes 200 mm apart). Two equal parallel segments offset by
    // (0, 0, 200) are as far apart as the offset's part square to them: with the leg along
    // (−100, 350 cos θ, 350 sin θ), 200 √(1 − (350 sin θ)² / (100² + 350²)), least at full
    // travel (350 sin θ = 40), less both tubes' radii.
    let report = Packaging::new(&parallelogram("")).unwrap().check().unwrap();
    let pair = item(&report, Check::LinkClearance, &["LCA_front", "UCA_front"]);
    let expected =
        200.0 * (1.0 - 40.0f64.powi(2) / (100.0f64.powi(2) + 350.0f64.powi(2))).sqrt() - 15.875;
    assert!(
        (pair.worst - expected).abs() < 1e-9,
        "{} vs {expected}",
        pair.worst
    );
    assert_eq!(pair.at.travel.abs(), 40.0);
    // The front and rear legs of one arm share LCA3: not a pair.
    assert!(
        !report
            .items
            .iter()
            .any(|i| i.parts == ["LCA_front", "LCA_rear"])
    );
}

#[test]
fn travel_at_the_wheel_centre_is_the_grid_the_file_measures() {
    let text = vulpes()
        .to_toml_string()
        .replace("travel_at = \"lca3\"", "travel_at = \"wheel_centre\"");
    let susp = Suspension::from_toml_str(&text, "wcn.toml").unwrap();
    let p = Packaging::new(&susp).unwrap();
    let corner = susp.corner().unwrap();
    // Each pose is the solver's at that wheel-centre travel: the same misalignment as the LCA3
    // pose with the same points.
    let wcn = corner.solve(30.0, 20.0, TravelAt::WheelCentre).unwrap();
    let lca3_grid = Packaging::new(&vulpes()).unwrap();
    let a = item(
        &p.check_poses(&[(30.0, 20.0)]).unwrap(),
        Check::Misalignment,
        &["TR1"],
    )
    .worst;
    let b = item(
        &lca3_grid.check_poses(&[(wcn.lca3_travel, 20.0)]).unwrap(),
        Check::Misalignment,
        &["TR1"],
    )
    .worst;
    assert!((a - b).abs() < 1e-6, "{a} vs {b}");
    assert!(
        (wcn.lca3_travel - 30.0).abs() > 0.1,
        "the two measures differ here"
    );
}

#[test]
fn the_example_damper_swings_in_the_rocker_plane_without_misaligning() {
    // Both damper eyes are at x = −2140 and the rocker turns about a longitudinal axis: the
    // damper stays in the plane x = −2140, square to both bolts (along the rocker's axis), in
    // every pose of the grid.
    let report = Packaging::new(&vulpes()).unwrap().check().unwrap();
    for j in ["DM1", "DM2"] {
        let m = item(&report, Check::Misalignment, &[j]).worst;
        assert!(m.abs() < 1e-9, "{j}: {m} deg");
    }
    // The pushrod's lower end rides on the lower arm, whose axis is not longitudinal: PR1
    // leaves that plane and the rod ends misalign, a little.
    assert!(item(&report, Check::Misalignment, &["PR1"]).worst > 1e-3);
}

/// The example with its inboard pickups and tie rod moved (an optimiser's design).
fn moved_design() -> Suspension {
    let mut susp = vulpes();
    for (h, d) in [
        (Hardpoint::Tr1, [0.0, 3.0, -2.0]),
        (Hardpoint::Uca3, [1.5, -2.0, 1.0]),
        (Hardpoint::Lca1, [-2.0, 0.0, 1.5]),
    ] {
        let p = susp.hardpoints[h];
        susp.hardpoints[h] = p + hardpoint_kinematics::Point::from(d);
    }
    susp
}

#[test]
fn margins_are_the_worst_items_and_a_design_keeps_the_settings() {
    let base = Packaging::new(&vulpes()).unwrap();
    let design = moved_design();
    let fresh = Packaging::new(&design).unwrap();
    let reused = base.with_design(&design).unwrap();
    let report = fresh.check().unwrap();
    assert_eq!(reused.check().unwrap(), report);
    let margins = reused.margins(&Check::ALL).unwrap();
    for (check, m) in Check::ALL.iter().zip(margins) {
        let want = report
            .items
            .iter()
            .filter(|i| i.check == *check)
            .map(|i| i.margin())
            .reduce(f64::min);
        assert_eq!(m, want, "{check}");
        // Asked alone (the scan then measures that check only), the same margin.
        assert_eq!(
            reused.margins(&[*check]).unwrap(),
            vec![want],
            "{check} alone"
        );
    }
    // A few checks, in the order asked.
    let some = [Check::KeepOut, Check::RimClearance, Check::Misalignment];
    let all = reused.margins(&Check::ALL).unwrap();
    let at = |c: Check| all[Check::ALL.iter().position(|k| *k == c).unwrap()];
    assert_eq!(
        reused.margins(&some).unwrap(),
        some.map(at).to_vec(),
        "{some:?}"
    );
    // A design that does not build is an error, not a panic.
    let mut broken = vulpes();
    broken.hardpoints[Hardpoint::Uca3] = broken.hardpoints[Hardpoint::Uca1];
    assert!(base.with_design(&broken).is_err());
}
