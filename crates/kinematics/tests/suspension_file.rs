//! The suspension file: every class of bad input is rejected with a message that names the
//! file, the key or hardpoint, and (where the parser knows it) the line and column.

use hardpoint_kinematics::{Frame, Hardpoint, Suspension, TravelAt};

const EXAMPLE: &str = include_str!("../../../examples/vulpes-r/suspension.toml");

fn parse(text: &str) -> Result<Suspension, String> {
    Suspension::from_toml_str(text, "car.toml").map_err(|e| e.to_string())
}

/// The example with one line replaced (the first line starting with `key`).
fn edit(key: &str, new_line: &str) -> String {
    let mut done = false;
    let out: Vec<String> = EXAMPLE
        .lines()
        .map(|l| {
            if !done && l.trim_start().starts_with(key) {
                done = true;
                new_line.to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(done, "no line starts with {key}");
    out.join("\n")
}

#[track_caller]
fn rejects(text: &str, needles: &[&str]) {
    let e = parse(text).expect_err("should be rejected");
    assert!(
        e.starts_with("car.toml"),
        "error does not name the file: {e}"
    );
    for n in needles {
        assert!(e.contains(n), "`{e}` does not mention `{n}`");
    }
}

#[test]
fn the_example_parses_with_its_values() {
    let s = parse(EXAMPLE).unwrap();
    assert_eq!(s.frame, Frame::Sae);
    assert_eq!(s.analysis.travel_at, TravelAt::Lca3);
    assert_eq!(s.hardpoints[Hardpoint::Tr1].y, -411.45);
    assert_eq!(s.vehicle.brake_bias, 0.4);
    assert_eq!(s.wheel.rim_radius, Some(115.0));
}

#[test]
fn written_files_read_back_to_the_same_suspension() {
    let s = parse(EXAMPLE).unwrap();
    let again = parse(&s.to_toml_string()).unwrap();
    assert_eq!(s, again);
}

/// The tables other crates read are shared between clones: an edit of a clone's is its own
/// and is written with it, and the file it was cloned from keeps its own.
#[test]
fn an_edit_of_a_clones_tables_stays_with_the_clone() {
    let s = parse(EXAMPLE).unwrap();
    let mut edited = s.clone();
    edited.load_tables_mut().insert(
        "members".into(),
        toml::from_str::<toml::Table>("[rod]\nrated_load = 12000.0")
            .unwrap()
            .into(),
    );
    assert!(
        !s.load_tables.contains_key("members"),
        "the original is unchanged"
    );
    let again = parse(&edited.to_toml_string()).unwrap();
    assert_eq!(again.load_tables, edited.load_tables);
    assert_ne!(again.load_tables, s.load_tables);
}

#[test]
fn unknown_keys_are_typos() {
    rejects(&edit("cg_height", "cg_hieght = 300.0"), &["cg_hieght", ":"]);
    rejects(&edit("LCA1", "LCA4 = [1.0, 2.0, 3.0]"), &["LCA4"]);
    rejects(&format!("{EXAMPLE}\n[extra]\na = 1\n"), &["extra"]);
}

#[test]
fn missing_tables_keys_and_coordinates() {
    rejects(&edit("radius", "# no radius"), &["radius"]);
    rejects(&edit("SPN", "# no SPN"), &["SPN"]);
    rejects(&edit("frame", "# no frame"), &["frame"]);
    rejects(
        &edit("LCA3", "LCA3 = [-2135.0, -600.0]"),
        &[
            "car.toml:26:",
            "hardpoints.LCA3",
            "expected 3 coordinates",
            "found 2",
        ],
    );
    rejects(
        &edit("LCA3", "LCA3 = [-2135.0, -600.0, -140.0, 1.0]"),
        &["car.toml:26:", "hardpoints.LCA3", "found 4"],
    );
}

#[test]
fn non_numeric_and_non_finite_numbers() {
    rejects(
        &edit("LCA3", "LCA3 = [-2135.0, \"a\", -140.0]"),
        &["car.toml:26:", "hardpoints.LCA3", "string"],
    );
    rejects(
        &edit("LCA3", "LCA3 = [-2135.0, nan, -140.0]"),
        &["hardpoints.LCA3", "coordinate y", "NaN"],
    );
    rejects(
        &edit("TR2", "TR2 = [inf, -582.0, -220.0]"),
        &["hardpoints.TR2", "coordinate x", "car.toml:31:"],
    );
    rejects(
        &edit("wheelbase", "wheelbase = \"long\""),
        &["vehicle.wheelbase", "string"],
    );
    rejects(
        &edit("wheelbase", "wheelbase = inf"),
        &["vehicle.wheelbase", "finite"],
    );
}

#[test]
fn lengths_must_be_positive_and_biases_shares() {
    rejects(
        &edit("radius", "radius = 0.0"),
        &["wheel.radius", "> 0", "car.toml:"],
    );
    rejects(&edit("radius", "radius = -210.0"), &["wheel.radius"]);
    rejects(
        &edit("wheelbase", "wheelbase = -1.0"),
        &["vehicle.wheelbase"],
    );
    rejects(&edit("cg_height", "cg_height = 0"), &["vehicle.cg_height"]);
    rejects(
        &edit("drive_bias", "drive_bias = 1.5"),
        &["vehicle.drive_bias", "between 0 and 1"],
    );
    rejects(
        &edit("brake_bias", "brake_bias = -0.1"),
        &["vehicle.brake_bias"],
    );
    rejects(
        &edit("rim_radius", "rim_radius = 250.0"),
        &["wheel.rim_radius", "smaller"],
    );
    rejects(&edit("travel =", "travel = 0.0"), &["analysis.travel"]);
}

#[test]
fn unknown_names_of_frame_axle_mode_and_travel_reference() {
    rejects(&edit("frame", "frame = \"nasa\""), &["nasa", "sae"]);
    rejects(&edit("axle", "axle = \"middle\""), &["middle"]);
    rejects(&edit("mode", "mode = \"pitch\""), &["pitch"]);
    rejects(&edit("travel_at", "travel_at = \"hub\""), &["hub"]);
    // Both spellings of the wheel-centre reference are accepted.
    for v in ["wheel_centre", "wheel-centre"] {
        let s = parse(&edit("travel_at", &format!("travel_at = \"{v}\""))).unwrap();
        assert_eq!(s.analysis.travel_at, TravelAt::WheelCentre);
    }
}

#[test]
fn degenerate_geometry_names_the_hardpoints() {
    // Coincident pivots.
    rejects(
        &edit("LCA2", "LCA2 = [-2038.67, -411.71, -132.32]"),
        &["LCA1", "LCA2", "coincide", "car.toml:"],
    );
    rejects(
        &edit("UCA2", "UCA2 = [-2040.56, -416.25, -275.20]"),
        &["UCA1", "UCA2", "coincide"],
    );
    // Zero-length tie rod.
    rejects(
        &edit("TR1", "TR1 = [-2225.0, -582.0, -220.0]"),
        &["TR1", "TR2", "zero length"],
    );
    // WCN = SPN.
    rejects(
        &edit("SPN", "SPN = [-2143.6, -620.5, -220.07]"),
        &["WCN", "SPN", "spin axis"],
    );
    // Coincident ball joints.
    rejects(
        &edit("UCA3", "UCA3 = [-2135.0, -600.0, -140.0]"),
        &["LCA3", "UCA3", "coincide"],
    );
    // TR2 on the kingpin axis: the upright is not a rigid triangle.
    rejects(
        &edit("TR2", "TR2 = [-2144.0, -589.0, -227.5]"),
        &["TR2", "LCA3", "UCA3", "rigid triangle"],
    );
    // Ball joint on its arm's pivot axis.
    rejects(
        &edit("LCA3", "LCA3 = [-2139.91, -409.955, -129.265]"),
        &["LCA3", "LCA1", "LCA2", "axis"],
    );
    // SPN outboard of WCN.
    rejects(
        &edit("SPN", "SPN = [-2143.6, -645.5, -219.34]"),
        &["SPN", "inboard"],
    );
    // Corner on the centreline.
    rejects(
        &edit("WCN", "WCN = [-2143.6, 0.0, -220.07]"),
        &["WCN", "centreline"],
    );
}

#[test]
fn a_corner_that_does_not_assemble_at_the_reference_is_rejected() {
    // The upper arm at a dead point: UCA3's two solutions coincide (LCA3 projects onto the
    // radius of the upper arm through UCA3).
    let s = parse(EXAMPLE).unwrap();
    let signs = s.signs().unwrap();
    let hp = s.corner_hardpoints().unwrap();
    let axis = (hp[Hardpoint::Uca1] - hp[Hardpoint::Uca2]).normalize();
    let c = hp[Hardpoint::Uca1] + axis * (hp[Hardpoint::Uca3] - hp[Hardpoint::Uca1]).dot(&axis);
    let radial = (hp[Hardpoint::Uca3] - c).normalize();
    // Put LCA3 on the line from the arm's centre through UCA3, 180 mm below UCA3.
    let lca3 = hp[Hardpoint::Uca3] - radial * 180.0;
    let lca3_file = signs.apply(&lca3);
    let text = edit(
        "LCA3",
        &format!("LCA3 = [{}, {}, {}]", lca3_file.x, lca3_file.y, lca3_file.z),
    );
    let e = parse(&text).unwrap_err();
    assert!(
        e.contains("car.toml") && e.contains("does not assemble") || e.contains("dead point"),
        "{e}"
    );
}

#[test]
fn integers_are_numbers_and_lowercase_names_work() {
    let s = parse(&edit("LCA3", "lca3 = [-2135, -600, -140]")).unwrap();
    assert_eq!(s.hardpoints[Hardpoint::Lca3].x, -2135.0);
}
