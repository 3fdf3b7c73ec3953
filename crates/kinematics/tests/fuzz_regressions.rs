//! Inputs found by the fuzz targets in `fuzz/` (cargo-fuzz), kept as regression tests.
//!
//! Each test names the target and what went wrong, and states the outcome the fix gives.

use hardpoint_kinematics::{Corner, Hardpoints, Side, Suspension, TravelAt};

const VULPES: &str = include_str!("../../../examples/vulpes-r/suspension.toml");

/// VulpesR rear left in the corner frame.
const VULPES_CORNER: [[f64; 3]; 10] = [
    [-2038.67, 411.71, 132.32],
    [-2241.15, 408.20, 126.21],
    [-2135.0, 600.0, 140.0],
    [-2040.56, 416.25, 275.20],
    [-2241.48, 417.31, 270.74],
    [-2153.0, 578.0, 315.0],
    [-2234.8, 411.45, 194.6],
    [-2225.0, 582.0, 220.0],
    [-2143.6, 620.5, 220.07],
    [-2143.6, 595.5, 219.34],
];

fn load(text: &str) -> Result<Suspension, String> {
    Suspension::from_toml_str(text, "fuzz.toml").map_err(|e| e.to_string())
}

/// `pose_solver`, first run: a wheel radius of 5.17e199 mm was accepted, and every
/// characteristic computed from its contact patch overflowed (caster trail NaN). Suspension
/// files now keep lengths and coordinates within 1e-6 ..= 1e6 mm.
#[test]
fn absurd_lengths_and_coordinates_are_rejected_by_the_file_parser() {
    let cases = [
        (
            "radius = 210.0",
            "radius = 5.16866709591796e199",
            "wheel.radius",
        ),
        ("radius = 210.0", "radius = 1e-300", "wheel.radius"),
        (
            "wheelbase = 1530.0",
            "wheelbase = 1e300",
            "vehicle.wheelbase",
        ),
        (
            "cg_height = 300.0",
            "cg_height = 4.9e-324",
            "vehicle.cg_height",
        ),
        ("width = 180.0", "width = 1.5e6", "wheel.width"),
        ("travel = 30.0", "travel = 1e7", "analysis.travel"),
        (
            "LCA1 = [-2038.67, -411.71, -132.32]",
            "LCA1 = [-2038.67, -411.71, -1.3e300]",
            "hardpoints.LCA1",
        ),
        (
            "WCN  = [-2143.6, -620.5, -220.07]",
            "WCN  = [-2143.6, -620.5e4, -220.07]",
            "hardpoints.WCN",
        ),
    ];
    for (from, to, key) in cases {
        assert!(VULPES.contains(from), "{from}");
        let e = load(&VULPES.replacen(from, to, 1)).expect_err(to);
        assert!(e.contains(key), "{to}: {e}");
        assert!(e.contains("1e6 mm"), "{to}: {e}");
    }
    // The limits themselves are fine.
    let edge = VULPES.replacen("wheelbase = 1530.0", "wheelbase = 1e6", 1);
    load(&edge).unwrap();
    // Non-positive lengths keep their message.
    let e = load(&VULPES.replacen("radius = 210.0", "radius = -5.0", 1)).unwrap_err();
    assert!(e.contains("must be > 0 mm, got -5"), "{e}");
}

/// `pose_solver`, first run: `Corner::new` itself accepted the 5e199 mm wheel (the file
/// parser no longer let it through). Fixed: `Corner::new` rejects coordinates and wheel radii
/// beyond `MAX_LENGTH`.
#[test]
fn corner_rejects_a_wheel_radius_of_5e199_mm() {
    let hp = Hardpoints::from_arrays(VULPES_CORNER);
    assert!(Corner::new(&hp, Side::Left, 5.16866709591796e199).is_err());
}

/// `pose_solver`, second run: a near-vertical spin axis (WCN 25 mm outboard of SPN and
/// 1011 m above it) solved at a tiny rack displacement gave a contact patch of NaN.
///
/// The carried unit spin axis has `|a.z|` within rounding of 1, and `1 − a.z²` (in
/// `contact_patch_axis`) came out ≤ 0, so its square root was NaN. Fixed: `1 − a.z²` is
/// computed as `a.x² + a.y²` (never negative, no cancellation), and a pose whose contact
/// patch is still not finite is reported as `PoseError::Degenerate`.
#[test]
fn near_vertical_spin_axis_gives_a_finite_contact_patch() {
    let d: [[i16; 3]; 10] = [
        [16191, 16191, 16191],
        [16191, 16191, 16191],
        [16191, 16191, -25793],
        [-25701, -20479, 0],
        [-25856, -25701, 16191],
        [16191, 16191, -25793],
        [0, 31232, 16191],
        [16191, 16191, 16191],
        [16191, 16191, 16191],
        [16191, 16191, -15423],
    ];
    let mut p = VULPES_CORNER;
    for (pt, di) in p.iter_mut().zip(&d) {
        for (c, &o) in pt.iter_mut().zip(di) {
            *c += f64::from(o) * 32.0;
        }
    }
    let corner = Corner::new(
        &Hardpoints::from_arrays(p),
        Side::Right,
        0.0004767922794117647,
    )
    .expect("the corner assembles");
    for steer in [-2.6922502071341245e-199, 1e-3] {
        let cp = corner
            .solve(0.0, steer, TravelAt::Lca3)
            .expect("the pose assembles")
            .cp;
        assert!(
            cp.x.is_finite() && cp.y.is_finite() && cp.z.is_finite(),
            "steer {steer}: {cp:?}"
        );
    }
}

/// `pose_solver` (and the same geometries in files): corners that assemble at the reference
/// but whose characteristics are undefined there. A spin axis far from lateral (a flat wheel:
/// infinite contact patch; a wheel facing forward with its contact patch on the centreline:
/// NaN camber), a kingpin axis far from vertical (parallel to the ground: infinite trail), a
/// contact patch beyond the centreline. Suspension files reject them, naming the hardpoint.
#[test]
fn files_with_undefined_reference_characteristics_are_rejected() {
    let cases = [
        // SPN below WCN: the spin axis is vertical, the wheel lies flat.
        (
            "SPN  = [-2143.6, -595.5, -219.34]",
            "SPN  = [-2143.6, -620.49, -20.0]",
            "hardpoints.SPN",
            "spin axis",
        ),
        // SPN ahead of WCN: the wheel faces forward.
        (
            "SPN  = [-2143.6, -595.5, -219.34]",
            "SPN  = [-2043.6, -620.0, -220.07]",
            "hardpoints.SPN",
            "spin axis",
        ),
        // UCA3 below LCA3 (SAE: z down): the kingpin points down.
        (
            "UCA3 = [-2153.0, -578.0, -315.0]",
            "UCA3 = [-2153.0, -578.0, 35.0]",
            "hardpoints.UCA3",
            "kingpin axis",
        ),
    ];
    for (from, to, key, what) in cases {
        assert!(VULPES.contains(from), "{from}");
        let text = VULPES
            .replacen(from, to, 1)
            .replacen("rim_radius = 115.0", "", 1);
        let e = load(&text).expect_err(to);
        assert!(e.contains(key) && e.contains(what), "{to}: {e}");
    }
    // A wheel so large, with 22° of positive camber, that its contact patch is beyond the
    // centreline.
    let text = VULPES
        .replacen(
            "SPN  = [-2143.6, -595.5, -219.34]",
            "SPN  = [-2143.6, -595.5, -230.0]",
            1,
        )
        .replacen("radius = 210.0", "radius = 5000.0", 1)
        .replacen("rim_radius = 115.0", "", 1);
    let e = load(&text).unwrap_err();
    assert!(
        e.contains("hardpoints.WCN") && e.contains("contact patch"),
        "{e}"
    );
}

/// `pose_solver`, after the fixes of the poses: a spin axis vertical to within 1e-171 (WCN and
/// SPN 8e-5 mm apart, almost straight above each other) made `a_x² + a_y²` underflow to 0, and
/// the reference contact patch `Corner::new` stores was infinite. It is now a geometry error.
#[test]
fn spin_axis_vertical_to_rounding_is_a_geometry_error() {
    let p: [[f64; 3]; 10] = [
        [
            -1.067707530207584e-175,
            -4.360286346222955e-175,
            -2.8239374824612602e-176,
        ],
        [
            -1.0900713805232566e-175,
            0.026960784313725488,
            32.50193014705882,
        ],
        [32.501960759168014, 32.501960784313724, 32.501960784313724],
        [
            32.501960784313724,
            32.501960784313724,
            -1.9277544393068848e-177,
        ],
        [
            0.00047679227926383246,
            -1.9277544392924642e-177,
            -1.0900712217729467e-175,
        ],
        [
            0.00047427918944439325,
            0.0004767922794117647,
            -1.090071586552422e-175,
        ],
        [
            -1.0900715857099722e-175,
            -1.0900713691904305e-175,
            -1.3330731627135048e-177,
        ],
        [
            0.00047679227926197284,
            -1.9277544392924642e-177,
            0.026960784313725488,
        ],
        [
            -5.450357932778694e-176,
            2.5404606860233813e-259,
            -1.0900715856692855e-175,
        ],
        [
            -1.0900715865557387e-175,
            -1.0900715865511422e-175,
            8.043060020243092e-5,
        ],
    ];
    let e = Corner::new(
        &Hardpoints::from_arrays(p),
        Side::Right,
        0.00047679227941141775,
    )
    .expect_err("a geometry error");
    assert!(e.to_string().contains("spin axis is vertical"), "{e}");
}

/// `Corner::new` tests every coordinate against ±`MAX_LENGTH` with one test of the sum of the
/// squares first; that sum can exceed 1 km² while every coordinate is within, and such a
/// corner must still be accepted, while one coordinate just beyond is rejected, naming its
/// point (the exact test behind the fast one).
#[test]
fn the_range_check_is_per_coordinate_behind_its_fast_sum() {
    use hardpoint_kinematics::solver::MAX_LENGTH;
    use hardpoint_kinematics::{GeometryError, Hardpoint};
    // VulpesR moved 9e5 mm forward and outboard: every |coordinate| ≤ 9.03e5 mm, the sum of
    // the squares ~1.6e13 mm² > 1e12 mm².
    let mut far = VULPES_CORNER;
    for p in &mut far {
        p[0] -= 9e5;
        p[1] += 9e5 - 2e3;
    }
    let sum: f64 = far.iter().flatten().map(|c| c * c).sum();
    assert!(sum > MAX_LENGTH * MAX_LENGTH);
    let corner = Corner::new(&Hardpoints::from_arrays(far), Side::Left, 210.0)
        .expect("every coordinate is within 1 km");
    let pose = corner.solve(20.0, 0.0, TravelAt::Lca3).expect("it moves");
    assert!((pose.lca3.z - (VULPES_CORNER[2][2] + 20.0)).abs() < 1e-9);
    // One coordinate beyond: TooFar, naming the point.
    let mut beyond = far;
    beyond[7][0] = -(MAX_LENGTH * (1.0 + 1e-12));
    assert_eq!(
        Corner::new(&Hardpoints::from_arrays(beyond), Side::Left, 210.0),
        Err(GeometryError::TooFar(Hardpoint::Tr2))
    );
    // Not finite comes first, also where the sum alone would be NaN or infinite.
    let mut nan = VULPES_CORNER;
    nan[4][1] = f64::NAN;
    nan[2][2] = f64::INFINITY;
    assert_eq!(
        Corner::new(&Hardpoints::from_arrays(nan), Side::Left, 210.0),
        Err(GeometryError::NotFinite(Hardpoint::Lca3))
    );
    // The wheel radius: NaN, infinite, zero and beyond 1 km rejected, 1 km accepted.
    let hp = Hardpoints::from_arrays(VULPES_CORNER);
    for r in [
        f64::NAN,
        f64::INFINITY,
        0.0,
        -1.0,
        MAX_LENGTH * (1.0 + 1e-12),
    ] {
        assert!(
            matches!(
                Corner::new(&hp, Side::Left, r),
                Err(GeometryError::WheelRadius(_))
            ),
            "{r}"
        );
    }
    assert!(Corner::new(&hp, Side::Left, 210.0).is_ok());
}

/// Ride inputs the `linkage` fuzz target found (`fuzz/README.md`): rates, masses and damper
/// lengths that loaded and made a ride value infinite (a subnormal sprung mass, a spring rate
/// of 1e308, …). Each is refused now, naming its key.
#[test]
fn extreme_ride_inputs_are_refused() {
    let example = include_str!("../../../examples/vulpes-r/suspension.toml");
    for (line_start, replacement, key) in [
        (
            "damper_length =",
            "damper_length = [5e-324, 1e-323]",
            "actuation.damper_length",
        ),
        (
            "sprung_mass =",
            "sprung_mass = 1e-316",
            "vehicle.sprung_mass",
        ),
        (
            "unsprung_mass =",
            "unsprung_mass = 1e-316",
            "vehicle.unsprung_mass",
        ),
        (
            "spring_rate =",
            "spring_rate = 1e308",
            "actuation.spring_rate",
        ),
        ("rate = 3.0", "rate = 1e306", "anti_roll_bar.rate"),
        (
            "vertical_rate =",
            "vertical_rate = 1e300",
            "wheel.vertical_rate",
        ),
    ] {
        let text: String = example
            .lines()
            .map(|l| {
                if l.starts_with(line_start) {
                    replacement
                } else {
                    l
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        assert_ne!(text, example, "{line_start} not found in the example");
        let e = hardpoint_kinematics::Suspension::from_toml_str(&text, "fuzz.toml")
            .expect_err(replacement)
            .to_string();
        assert!(e.contains(key), "{replacement}: {e}");
    }
}
