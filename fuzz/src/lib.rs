//! Checks shared by the fuzz targets: every number the library returns must be finite.

use hardpoint_characteristics::{Characteristics, Position};
use hardpoint_kinematics::{Point, Pose};

/// Panics (a fuzz finding) if a point has a coordinate that is not finite.
pub fn check_point(what: &str, p: &Point) {
    assert!(
        p.x.is_finite() && p.y.is_finite() && p.z.is_finite(),
        "{what} is not finite: {p:?}"
    );
}

/// Panics if any point or number of a pose is not finite.
pub fn check_pose(what: &str, p: &Pose) {
    for (name, q) in [
        ("lca3", &p.lca3),
        ("uca3", &p.uca3),
        ("tr1", &p.tr1),
        ("tr2", &p.tr2),
        ("wcn", &p.wcn),
        ("spn", &p.spn),
        ("cp", &p.cp),
    ] {
        check_point(&format!("{what}: {name}"), q);
    }
    assert!(
        p.lca3_travel.is_finite(),
        "{what}: lca3_travel {}",
        p.lca3_travel
    );
    assert!(
        p.rack_outboard.is_finite(),
        "{what}: rack_outboard {}",
        p.rack_outboard
    );
}

/// Panics if a characteristic is `Some` but not finite (`None`, undefined, is allowed).
pub fn check_characteristics(what: &str, c: &Characteristics) {
    for (ch, v) in c.iter() {
        if let Some(v) = v {
            assert!(v.is_finite(), "{what}: {} = {v}", ch.key());
        }
    }
}

/// Panics if anything in a solved position is not finite.
pub fn check_position(what: &str, p: &Position) {
    check_pose(&format!("{what}: pose"), &p.pose);
    check_pose(&format!("{what}: opposite pose"), &p.other);
    check_characteristics(what, &p.characteristics);
}

/// Panics if a ride value is `Some` but not finite, or a point or rate of the linkage is not
/// finite.
pub fn check_ride(what: &str, r: &hardpoint_characteristics::RidePose) {
    check_ride_values(what, &r.ride);
    if let Some(s) = &r.linkage.spring {
        check_point(&format!("{what}: DM1"), &s.dm1);
        check_point(&format!("{what}: DM2"), &s.dm2);
        assert!(
            s.damper_length.is_finite() && s.damper_rate.is_finite(),
            "{what}: damper length {} rate {}",
            s.damper_length,
            s.damper_rate
        );
        if let Some(rod) = &s.rod {
            check_point(&format!("{what}: PR1"), &rod.pr1);
            check_point(&format!("{what}: PR2"), &rod.pr2);
            for (name, v) in [
                ("rocker_angle", rod.rocker_angle),
                ("rocker_rate", rod.rocker_rate),
                ("rod_angle", rod.rod_angle),
                ("transmission_angle", rod.transmission_angle),
            ] {
                assert!(v.is_finite(), "{what}: {name} = {v}");
            }
        }
    }
    if let Some(b) = &r.linkage.bar {
        check_point(&format!("{what}: AR1"), &b.ar1);
        check_point(&format!("{what}: AR2"), &b.ar2);
        assert!(
            b.lever_angle.is_finite() && b.lever_rate.is_finite(),
            "{what}: lever angle {} rate {}",
            b.lever_angle,
            b.lever_rate
        );
    }
}

/// Panics if a ride characteristic is `Some` but not finite.
pub fn check_ride_values(what: &str, r: &hardpoint_characteristics::Ride) {
    for (c, v) in r.iter() {
        if let Some(v) = v {
            assert!(v.is_finite(), "{what}: {} = {v}", c.key());
        }
    }
}

/// Checks `Analyser::ride` at a solved position: `None` only without a ride model, an `Ok`
/// wholly finite, an error a `PoseError::Linkage` or `PoseError::Degenerate` naming the
/// position's (finite) travel and steer, whose message builds.
pub fn check_analyser_ride(
    what: &str,
    analyser: &hardpoint_characteristics::Analyser,
    p: &Position,
) {
    use hardpoint_kinematics::PoseError;
    let ride = analyser.ride(p);
    assert_eq!(
        ride.is_some(),
        analyser.ride_model().is_some(),
        "{what}: a ride without a ride model or none with one"
    );
    match ride {
        None => {}
        Some(Ok(r)) => check_ride(what, &r),
        Some(Err(e)) => {
            let _ = e.to_string();
            match e {
                PoseError::Linkage { travel, steer, .. }
                | PoseError::Degenerate { travel, steer, .. } => assert!(
                    travel.to_bits() == p.travel.to_bits() && steer.to_bits() == p.steer.to_bits(),
                    "{what}: the error names travel {travel}, steer {steer}: {e:?}"
                ),
                other => panic!("{what}: the ride fails with an error it cannot give: {other:?}"),
            }
        }
    }
}
