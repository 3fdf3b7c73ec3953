//! The roll centre is the height above the ground line through both contact patches (thesis
//! §2.2.4; Milliken), in every mode. At travel 0 roll and bump mode place both wheels
//! identically, so their roll centres must agree, with the rack centred or not: under a rack
//! displacement the two contact patches are at different heights, and a height measured from
//! the body horizontal through one of them would differ.

use hardpoint_characteristics::{Analyser, Params};
use hardpoint_kinematics::{Axle, Corner, Hardpoints, Mode, Side, Suspension, TravelAt, Vehicle};
use proptest::prelude::*;

fn example() -> Suspension {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    );
    Suspension::load(path).expect("the example loads")
}

/// VulpesR with `offsets` (mm, 30 coordinates) added, or `None` when it does not assemble.
fn perturbed(offsets: &[f64]) -> Option<Analyser> {
    let mut p = example().corner_hardpoints().expect("frame").to_arrays();
    for (k, d) in offsets.iter().enumerate() {
        p[k / 3][k % 3] += d;
    }
    let corner = Corner::new(&Hardpoints::from_arrays(p), Side::Left, 210.0).ok()?;
    let params = Params {
        axle: Axle::Rear,
        vehicle: Vehicle {
            wheelbase: 1530.0,
            cg_height: 300.0,
            drive_bias: 1.0,
            drive_inboard: true,
            brake_bias: 0.4,
            brake_inboard: false,
            sprung_mass: None,
            unsprung_mass: None,
        },
    };
    Some(Analyser::from_corner(corner, params))
}

/// The roll-centre heights of both modes at travel 0 and rack `steer`, when that assembles.
fn both_modes(a: &Analyser, steer: f64, at: TravelAt) -> Option<(Option<f64>, Option<f64>)> {
    let roll = a.position(0.0, steer, Mode::Roll, at).ok()?;
    let bump = a
        .position(0.0, steer, Mode::Bump, at)
        .expect("bump mode assembles where roll mode does at travel 0");
    Some((
        roll.characteristics.roll_centre_height,
        bump.characteristics.roll_centre_height,
    ))
}

/// The case that showed the bug: VulpesR at 8 mm of rack to the left.
#[test]
fn vulpes_roll_and_bump_roll_centres_agree_under_steer() {
    let a = Analyser::new(&example()).expect("the example assembles");
    for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
        let (roll, bump) = both_modes(&a, -8.0, at).expect("VulpesR assembles at -8 mm");
        let (roll, bump) = (roll.unwrap(), bump.unwrap());
        if at == TravelAt::Lca3 {
            // `hardpoint analyze examples/vulpes-r/suspension.toml --travel=0 --steer=-8`
            assert!((roll - 55.9995).abs() < 1e-4, "roll mode: {roll}");
        }
        assert!((roll - bump).abs() < 1e-9, "roll {roll} != bump {bump}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn roll_and_bump_roll_centres_agree_at_travel_zero(
        offsets in prop::collection::vec(-15.0..15.0f64, 30),
        steer in -15.0..15.0f64,
        wheel_centre in any::<bool>(),
    ) {
        // prop_assume! counts the rejected cases: proptest fails if most of them are.
        let a = perturbed(&offsets);
        prop_assume!(a.is_some());
        let a = a.unwrap();
        let at = if wheel_centre { TravelAt::WheelCentre } else { TravelAt::Lca3 };
        let modes = both_modes(&a, steer, at);
        prop_assume!(modes.is_some());
        let (roll, bump) = modes.unwrap();
        match (roll, bump) {
            (Some(r), Some(b)) => prop_assert!(
                (r - b).abs() <= 1e-9 * r.abs().max(1.0),
                "roll mode {r}, bump mode {b}"
            ),
            (r, b) => prop_assert_eq!(r, b),
        }
    }
}
