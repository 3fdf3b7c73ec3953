//! Bad tables and the exact messages they give; the checks before writing.

mod support;

use hardpoint_cad::{CadFrame, ImportOptions, PointId, Unit, import};
use hardpoint_kinematics::{Axle, Hardpoint, Suspension};
use support::{convert, example};

/// The VulpesR rear corner's hardpoints (SAE, mm) under CAD-style names.
const TABLE: &str = "\
Point, X (mm), Y (mm), Z (mm)
Lower wishbone front, -2038.67, -411.71, -132.32
Lower wishbone rear, -2241.15, -408.20, -126.21
Lower ball joint, -2135.0, -600.0, -140.0
Upper wishbone front, -2040.56, -416.25, -275.20
Upper wishbone rear, -2241.48, -417.31, -270.74
Upper ball joint, -2153.0, -578.0, -315.0
Tie rod inner, -2234.8, -411.45, -194.6
Tie rod outer, -2225.0, -582.0, -220.0
Wheel centre, -2143.6, -620.5, -220.07
Spin axis, -2143.6, -595.5, -219.34
";

fn base() -> Suspension {
    Suspension::load(example("suspension.toml")).unwrap()
}

fn err(table: &str, opts: &ImportOptions) -> String {
    import(table, Some(&base()), opts).unwrap_err().to_string()
}

fn sae() -> ImportOptions {
    ImportOptions {
        frame: Some(CadFrame::Sae),
        ..Default::default()
    }
}

#[test]
fn the_table_imports_onto_the_base_exactly() {
    let out = import(TABLE, Some(&base()), &sae()).unwrap();
    assert_eq!(out.suspension.hardpoints, base().hardpoints);
    assert_eq!(out.unit, (Unit::Mm, "stated on line 1".to_string()));
    // The base's actuation is kept (the table has none of its points).
    assert_eq!(out.suspension.actuation, base().actuation);
}

#[test]
fn unknown_and_missing_names_are_listed_with_the_closest_aliases() {
    let t = TABLE.replace("Lower wishbone front", "Lowr wishbon frnt");
    assert_eq!(
        err(&t, &sae()),
        "missing LCA1: every one of LCA1, LCA2, LCA3, UCA1, UCA2, UCA3, TR1, TR2, WCN, SPN is needed; \
         rows that match no point: line 2 `Lowr wishbon frnt` (closest: LCA1 (`lower wishbone front`), \
         UCA1 (`upper wishbone front`), LCA2 (`lower wishbone rear`)); --name 'CAD NAME=LCA1' matches a name by hand"
    );
    // The name matched by hand.
    let mut o = sae();
    o.names
        .push(("lowr wishbon FRNT".into(), PointId::Hard(Hardpoint::Lca1)));
    assert_eq!(
        import(&t, Some(&base()), &o).unwrap().suspension.hardpoints,
        base().hardpoints
    );
    o.names
        .push(("nothing".into(), PointId::Hard(Hardpoint::Lca1)));
    assert_eq!(
        err(&t, &o),
        "--name `nothing=LCA1`: no row of the table has that name"
    );
}

#[test]
fn extra_rows_are_ignored_and_said_so() {
    let t = format!("{TABLE}Chassis datum, 0, 0, 0\n");
    let out = import(&t, Some(&base()), &sae()).unwrap();
    assert_eq!(out.notes.len(), 1, "{:?}", out.notes);
    assert!(
        out.notes[0].starts_with("ignored line 12 `Chassis datum` (closest: "),
        "{}",
        out.notes[0]
    );
}

#[test]
fn duplicates_non_numbers_and_mixed_units_name_the_rows() {
    let t = format!("{TABLE}LCA1, 1, 2, 3\n");
    assert_eq!(
        err(&t, &sae()),
        "LCA1 is given twice: line 2 (`Lower wishbone front`) and line 12 (`LCA1`); remove one or rename it with --name"
    );
    let t = TABLE.replace("-411.45", "-411.45.1");
    assert_eq!(
        err(&t, &sae()),
        "line 8: y of `Tie rod inner` is `-411.45.1`, not a number"
    );
    let t = TABLE.replace("-411.45", "");
    assert_eq!(
        err(&t, &sae()),
        "line 8: y of `Tie rod inner` is ``, not a number"
    );
    let t = TABLE.replace("-620.5", "-24.43 in");
    assert_eq!(
        err(&t, &sae()),
        "line 10: the unit is in, but line 1 gives mm: a table must use one unit"
    );
}

#[test]
fn without_a_base_the_axle_is_needed_and_defaults_are_named() {
    let o = sae();
    assert_eq!(
        import(TABLE, None, &o).unwrap_err().to_string(),
        "without --base, give --axle front or rear"
    );
    let o = ImportOptions {
        axle: Some(Axle::Rear),
        ..sae()
    };
    let out = import(TABLE, None, &o).unwrap();
    assert_eq!(out.suspension.wheel.radius, 228.6);
    assert!(
        out.notes
            .iter()
            .any(|n| n.starts_with("no --base: defaults wheel.radius = 228.6 mm"))
    );
}

#[test]
fn swapped_ball_joints_a_reversed_forward_axis_and_the_wrong_side_are_caught() {
    let swapped = TABLE
        .replace("Lower ball joint", "X")
        .replace("Upper ball joint", "Lower ball joint")
        .replace("X,", "Upper ball joint,");
    assert_eq!(
        err(&swapped, &sae()),
        "UCA3 (upper ball joint) is 175.0 mm below LCA3 (lower ball joint): upper and lower look swapped; \
         check the names (--name) or the vertical axis (--map, --frame)"
    );
    // x reversed: the table's x points rearward.
    let mut o = sae();
    o.map = Some(hardpoint_cad::AxisMap::parse("-x,y,z").unwrap());
    let b = base();
    let flipped = import(
        TABLE,
        None,
        &ImportOptions {
            axle: Some(Axle::Rear),
            ..o.clone()
        },
    );
    assert_eq!(
        flipped.unwrap_err().to_string(),
        "the front pivots LCA1, UCA1 are behind the rear pivots LCA2, UCA2 (by 202.5 and 200.9 mm): \
         the forward axis looks reversed (check --map, --frame) or front and rear are swapped in the names"
    );
    // The table is the right-hand corner: the base is the left one.
    let right: String = TABLE
        .lines()
        .map(|l| {
            let mut f: Vec<String> = l.split(", ").map(String::from).collect();
            if let Some(y) = f[2].strip_prefix('-') {
                f[2] = y.to_string();
            }
            f.join(", ") + "\n"
        })
        .collect();
    assert_eq!(
        import(&right, Some(&b), &sae()).unwrap_err().to_string(),
        "the wheel centre WCN is on the right of the car (y = 620.50 in sae), the base corner on the left: \
         give --mirror to mirror the table onto the base's side, or check the lateral axis (--map, --frame)"
    );
    let mirrored = import(
        &right,
        Some(&b),
        &ImportOptions {
            mirror: true,
            ..sae()
        },
    )
    .unwrap();
    assert_eq!(mirrored.suspension.hardpoints, b.hardpoints);
}

#[test]
fn a_corner_that_does_not_assemble_is_refused() {
    // The tie rod's inner end on the outer one.
    let t = TABLE.replace("-2234.8, -411.45, -194.6", "-2225.0, -582.0, -220.0");
    let e = err(&t, &sae());
    assert!(
        e.starts_with("the imported corner is not valid: hardpoints."),
        "{e}"
    );
}

#[test]
fn a_solidworks_inch_table_without_header_units_is_guessed_and_converted() {
    // The same corner in SolidWorks axes (x forward, y up, z right), inches, tab-separated,
    // converted by the independent reference.
    let b = base();
    let mut t = String::from("name\tx\ty\tz\n");
    for (h, p) in b.hardpoints.iter() {
        let q = convert([p.x, p.y, p.z], "sae", "solidworks").map(|c| c / 25.4);
        t.push_str(&format!(
            "{}\t{}\t{}\t{}\n",
            h.description(),
            q[0],
            q[1],
            q[2]
        ));
    }
    let o = ImportOptions {
        frame: Some(CadFrame::Solidworks),
        ..Default::default()
    };
    let out = import(&t, Some(&b), &o).unwrap();
    assert_eq!(out.unit.0, Unit::In);
    assert!(
        out.unit
            .1
            .starts_with("guessed in: the links' median length is 7."),
        "{}",
        out.unit.1
    );
    for h in Hardpoint::ALL {
        assert!(
            (out.suspension.hardpoints[h] - b.hardpoints[h]).norm() < 1e-9,
            "{h}"
        );
    }
}

#[test]
fn negative_caster_is_a_warning() {
    // Lean the kingpin forward at the top: UCA3 40 mm ahead of LCA3.
    let t = TABLE.replace("-2153.0, -578.0, -315.0", "-2095.0, -578.0, -315.0");
    let out = import(&t, Some(&base()), &sae()).unwrap();
    assert_eq!(out.warnings.len(), 1, "{:?}", out.warnings);
    assert!(
        out.warnings[0].starts_with("the caster is -")
            && out.warnings[0].ends_with(
                " deg: negative caster usually means a reversed forward axis (check --map, --frame)"
            ),
        "{}",
        out.warnings[0]
    );
}

#[test]
fn an_exported_table_states_its_frame() {
    use hardpoint_cad::export::{ExportOptions, PoseKind, csv, geometry};
    let b = base();
    let opts = ExportOptions {
        frame: CadFrame::Solidworks,
        unit: Unit::In,
        steer: 20.0,
    };
    let text = csv("x", &geometry(&b, &[PoseKind::Ride], &opts).unwrap(), &opts);
    // No --frame: the comment's frame, not the base's.
    let out = import(&text, Some(&b), &ImportOptions::default()).unwrap();
    assert_eq!(out.frames.0, CadFrame::Solidworks);
    assert!(
        out.notes
            .contains(&"frame: solidworks, stated on line 1".to_string()),
        "{:?}",
        out.notes
    );
    for h in Hardpoint::ALL {
        assert!((out.suspension.hardpoints[h] - b.hardpoints[h]).norm() < 1e-9);
    }
}
