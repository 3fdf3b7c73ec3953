//! The roll-mode pose at a body roll angle (`Corner::solve_roll`): the angle of the ground
//! line through both contact patches, recomputed here from the poses' points with a formula
//! of the test's own, is the one asked for, and the poses are the solver's at the found travel.

use hardpoint_kinematics::{Corner, PoseError, Suspension, TravelAt};
use proptest::prelude::*;

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

fn corner() -> Corner {
    Suspension::load(EXAMPLE).unwrap().corner().unwrap()
}

/// The body roll (deg) from the two contact patches: the rise of this wheel's patch over the
/// other's, over the lateral distance between them (each patch in its own corner frame, so
/// the other's lateral coordinate is mirrored to the far side).
fn roll_of(this: &hardpoint_kinematics::Point, other: &hardpoint_kinematics::Point) -> f64 {
    let rise = this.z - other.z;
    let width = this.y - (-other.y);
    (rise / width).atan() * 180.0 / std::f64::consts::PI
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn the_found_pose_has_the_roll_asked_for(
        roll in -3.0f64..3.0,
        steer in -15.0f64..15.0,
        lca3 in any::<bool>(),
    ) {
        let c = corner();
        let at = if lca3 { TravelAt::Lca3 } else { TravelAt::WheelCentre };
        let p = c.solve_roll(roll, steer, at).unwrap();
        prop_assert!((roll_of(&p.pose.cp, &p.other.cp) - roll).abs() < 1e-9);
        // This wheel and the mirrored opposite one, solved at the found travel.
        let this = c.solve(p.travel, steer, at).unwrap();
        let other = c.solve_rack(-p.travel, -c.rack_outboard(steer), at).unwrap();
        prop_assert_eq!(p.pose, this);
        prop_assert_eq!(p.other, other);
        // Rolling towards this wheel puts it in bump.
        if roll.abs() > 0.2 {
            prop_assert_eq!(p.travel > 0.0, roll > 0.0);
        }
    }
}

#[test]
fn no_roll_without_a_rack_displacement_is_the_reference() {
    let c = corner();
    let p = c.solve_roll(0.0, 0.0, TravelAt::WheelCentre).unwrap();
    assert_eq!(p.travel, 0.0);
    assert_eq!(p.pose, c.reference_pose());
}

#[test]
fn a_roll_beyond_the_stroke_or_not_a_number_is_an_error() {
    let c = corner();
    // 40 degrees puts a wheel hundreds of millimetres out of its stroke.
    assert!(c.solve_roll(40.0, 0.0, TravelAt::WheelCentre).is_err());
    let e = c.solve_roll(f64::NAN, 2.0, TravelAt::Lca3).unwrap_err();
    assert!(matches!(e, PoseError::RollAngle { steer, .. } if steer == 2.0));
    assert!(e.to_string().contains("body roll of NaN deg"), "{e}");
}
