//! Every `PoseError` reports the steer as the user gives it: the vehicle's rack displacement,
//! positive towards the vehicle's right, also from the functions that take the rack in the
//! corner's own frame (`solve_rack`, `solve_lca3`, `solve_rack_pair`), on either side.

use hardpoint_kinematics::{Corner, Hardpoints, PoseError, Side, Suspension, TravelAt};

fn corners() -> [Corner; 2] {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    );
    let susp = Suspension::load(path).expect("the example loads");
    let hp: Hardpoints = susp.corner_hardpoints().expect("frame");
    [Side::Left, Side::Right].map(|side| Corner::new(&hp, side, 210.0).expect("assembles"))
}

fn steer_of(e: PoseError) -> f64 {
    match e {
        PoseError::Unreachable { steer, .. }
        | PoseError::NotFinite { steer, .. }
        | PoseError::OppositeWheel { steer, .. }
        | PoseError::Degenerate { steer, .. }
        | PoseError::Undefined { steer, .. }
        | PoseError::Linkage { steer, .. }
        | PoseError::WheelCentreTravel { steer, .. }
        | PoseError::RollAngle { steer, .. } => steer,
    }
}

#[test]
fn errors_of_corner_frame_solves_report_the_vehicle_steer() {
    for corner in corners() {
        let steer = 5.0;
        let rack = corner.rack_outboard(steer);
        assert_eq!(rack.abs(), steer);
        // 400 mm of bump is beyond the lower arm's reach.
        let errors = [
            corner.solve(400.0, steer, TravelAt::Lca3).unwrap_err(),
            corner.solve_rack(400.0, rack, TravelAt::Lca3).unwrap_err(),
            corner
                .solve_rack(400.0, rack, TravelAt::WheelCentre)
                .unwrap_err(),
            corner.solve_lca3(400.0, rack).unwrap_err(),
            corner.solve_rack_pair([400.0, 0.0], [rack, 0.0], TravelAt::Lca3)[0].unwrap_err(),
            corner
                .solve_rack(f64::NAN, rack, TravelAt::Lca3)
                .unwrap_err(),
        ];
        for e in errors {
            assert_eq!(steer_of(e), steer, "{e}");
            assert!(
                e.to_string().contains("steer 5 mm") || e.to_string().contains("(5)"),
                "{e}"
            );
        }
    }
}
