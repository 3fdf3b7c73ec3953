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
