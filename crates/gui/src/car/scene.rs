//! The 3D scene of a car position, in the vehicle's ISO frame (x forward, y left, z up, mm) of
//! the body: the four corners (each wheel's pose mapped by [`to_vehicle`]) with their
//! actuation and bar, the rack, the ground through the contact patches, the roll axis through
//! both roll centres and the CG.
//!
//! The body stays still: a roll, pitch or heave moves the wheels and the ground. The only
//! geometry here is for drawing: where the library's roll-centre heights lie above each
//! axle's ground line, the roll axis's point under the CG, the ground's outline.

use crate::scene::{self, Marker, P3, Prim, Scene, colors, dashed, fade, linkage, seg};
use hardpoint_car::{Car, CarPosition, WHEEL_SIDES, WHEELS, to_vehicle};
use hardpoint_characteristics::Position;
use hardpoint_kinematics::{Hardpoint, Point, Side};

/// The wheels' long names, in [`WHEELS`] order.
const WHEEL_NAMES: [&str; 4] = ["front left", "front right", "rear left", "rear right"];

/// The CG's colour.
const CG: eframe::egui::Color32 = eframe::egui::Color32::from_rgb(255, 255, 255);

/// How far the drawn roll axis runs past each axle (mm).
const AXIS_OVERHANG: f64 = 300.0;

/// Builds the scene of `car` at `pos`.
pub fn build(car: &Car, pos: &CarPosition) -> Scene {
    let mut s = Scene::default();
    let cp: [P3; 4] = std::array::from_fn(|i| to_vehicle(&pos.wheels[i].pose.cp, WHEEL_SIDES[i]));
    ground(&mut s, &cp);
    for (i, wheel) in pos.wheels.iter().enumerate() {
        corner(&mut s, car, i, wheel);
    }
    // The rack: between the two front tie rods' inner ends.
    let [tr_l, tr_r] = [0, 1].map(|i| to_vehicle(&pos.wheels[i].pose.tr1, WHEEL_SIDES[i]));
    seg(&mut s.prims, tr_l, tr_r, colors::TIE_ROD, 4.0);
    s.markers.push(Marker {
        pos: 0.5 * (tr_l + tr_r),
        name: "rack".into(),
        description: format!("the rack, {:+.2} mm towards the right", pos.rack),
        file: 0.5 * (tr_l + tr_r),
        hardpoint: None,
        opposite: false,
        color: colors::TIE_ROD,
    });
    roll_axis_and_cg(&mut s, car, pos, &cp);
    s.all = s.focus.clone();
    s
}

/// Wheel `i`'s members, its centre as a marker (clicking it edits its corner file) and the
/// points that frame it.
fn corner(s: &mut Scene, car: &Car, i: usize, wheel: &Position) {
    let axle = car.wheel(i);
    let side = WHEEL_SIDES[i];
    let map = |p: &Point| to_vehicle(p, side);
    let hp = axle.corner().reference();
    let pivots = [
        Hardpoint::Lca1,
        Hardpoint::Lca2,
        Hardpoint::Uca1,
        Hardpoint::Uca2,
    ]
    .map(|h| hp[h]);
    let w = &axle.suspension.wheel;
    let pose = &wheel.pose;
    scene::draw_corner(
        pose,
        pivots,
        (w.radius, w.width, w.rim_radius),
        1.0,
        &map,
        &mut s.prims,
    );
    // The actuation and the bar where the corner file has them and they can be placed.
    if let Some(ride) = axle.ride()
        && let Ok(parts) = ride.linkage.solve(axle.corner(), pose)
    {
        linkage::draw(&ride.linkage, &parts, &map, 1.0, &mut s.prims);
        // The bar's tube across the car, drawn once per axle from its left wheel.
        if side == Side::Left {
            let other = |p: &Point| to_vehicle(p, Side::Right);
            linkage::draw_bar_tube(&ride.linkage, &parts, &map, &other, &mut s.prims);
        }
    }
    let wcn = map(&pose.wcn);
    s.markers.push(Marker {
        pos: wcn,
        name: WHEELS[i].into(),
        description: format!(
            "{} wheel centre (vehicle frame) — click to edit the {} corner",
            WHEEL_NAMES[i],
            if i < 2 { "front" } else { "rear" }
        ),
        file: wcn,
        hardpoint: None,
        opposite: false,
        color: colors::UPRIGHT,
    });
    let r = w.radius;
    for p in pivots.iter().chain([&pose.cp, &pose.lca3, &pose.uca3]) {
        s.focus.push(map(p));
    }
    for d in [
        Point::new(r, 0.0, 0.0),
        Point::new(-r, 0.0, 0.0),
        Point::new(0.0, 0.0, r),
    ] {
        s.focus.push(map(&(pose.wcn + d)));
    }
}

/// The ground through the four contact patches `cp` ([FL, FR, RL, RR], vehicle frame): its
/// outline a little beyond them, the contact patches and the centreline.
fn ground(s: &mut Scene, cp: &[P3; 4]) {
    let centre = cp.iter().sum::<P3>() / 4.0;
    let out = |p: &P3| centre + (p - centre) * 1.3;
    let outline = [out(&cp[0]), out(&cp[1]), out(&cp[3]), out(&cp[2])];
    s.prims.push(Prim::Fill {
        pts: outline.to_vec(),
        color: fade(colors::GROUND, 0.35),
    });
    for k in 0..4 {
        seg(
            &mut s.prims,
            outline[k],
            outline[(k + 1) % 4],
            colors::GROUND,
            1.0,
        );
    }
    let front = 0.5 * (cp[0] + cp[1]);
    let rear = 0.5 * (cp[2] + cp[3]);
    dashed(
        &mut s.prims,
        out(&front),
        out(&rear),
        eframe::egui::Color32::from_rgb(110, 122, 140),
        1.5,
    );
    for (i, p) in cp.iter().enumerate() {
        s.markers.push(Marker {
            pos: *p,
            name: format!("CP {}", WHEELS[i]),
            description: format!("{} contact patch (vehicle frame)", WHEEL_NAMES[i]),
            file: *p,
            hardpoint: None,
            opposite: false,
            color: colors::CONTACT,
        });
    }
}

/// The roll centre of an axle: the library's height above the ground line through the
/// axle's two contact patches `left`, `right` and its lateral position (positive to the left),
/// in the front-view plane at their mean x.
fn roll_centre(left: &P3, right: &P3, lateral: Option<f64>, height: Option<f64>) -> Option<P3> {
    let (y, h) = (lateral?, height?);
    // The ground line's unit normal in the y–z plane, pointing up.
    let d = left - right;
    let n = Point::new(0.0, -d.z, d.y).try_normalize(1e-12)?;
    // n·(p − left) = h on the line x = mean, lateral y.
    let z = left.z + (h - (y - left.y) * n.y) / n.z;
    Some(P3::new(0.5 * (left.x + right.x), y, z))
}

/// Both roll centres, the roll axis through them, the CG and the axis's lever arm under it.
fn roll_axis_and_cg(s: &mut Scene, car: &Car, pos: &CarPosition, cp: &[P3; 4]) {
    let rc = [0, 2].map(|i| {
        let c = &pos.wheels[i].characteristics;
        roll_centre(
            &cp[i],
            &cp[i + 1],
            c.roll_centre_lateral,
            c.roll_centre_height,
        )
    });
    for (p, axle) in rc.iter().zip(["front", "rear"]) {
        if let Some(p) = p {
            s.markers.push(Marker {
                pos: *p,
                name: "RC".into(),
                description: format!("{axle} roll centre (vehicle frame)"),
                file: *p,
                hardpoint: None,
                opposite: false,
                color: colors::RC,
            });
        }
    }
    // The CG is fixed in the body: at the reference it is cg_height above the ground.
    let (f, r) = (car.front.centre(), car.rear.centre());
    let x_cg = car.x_cg();
    let ground_z = r.z + (f.z - r.z) * (x_cg - r.x) / (f.x - r.x);
    let cg = P3::new(x_cg, 0.0, ground_z + car.file.vehicle.cg_height);
    s.markers.push(Marker {
        pos: cg,
        name: "CG".into(),
        description: "sprung centre of gravity (vehicle frame)".into(),
        file: cg,
        hardpoint: None,
        opposite: false,
        color: CG,
    });
    for d in [P3::x(), P3::y(), P3::z()] {
        seg(&mut s.prims, cg - d * 40.0, cg + d * 40.0, CG, 1.5);
    }
    s.focus.push(cg);
    if let [Some(front), Some(rear)] = rc {
        let along = front - rear;
        if along.x.abs() > 1e-9 {
            let at = |x: f64| rear + along * ((x - rear.x) / along.x);
            dashed(
                &mut s.prims,
                at(front.x + AXIS_OVERHANG),
                at(rear.x - AXIS_OVERHANG),
                colors::RC,
                2.0,
            );
            dashed(&mut s.prims, at(x_cg), cg, fade(CG, 0.7), 1.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The roll centre lies at the library's lateral position and, measured another way (the
    /// 2D cross product with the ground line), at its height above that line.
    #[test]
    fn a_roll_centre_is_its_height_above_a_tilted_ground_line() {
        let (left, right) = (P3::new(10.0, 600.0, 12.0), P3::new(-10.0, -640.0, -9.0));
        for (lateral, height) in [(0.0, 50.0), (35.0, -20.0), (-300.0, 120.0)] {
            let rc = roll_centre(&left, &right, Some(lateral), Some(height)).unwrap();
            assert_eq!(rc.y, lateral);
            assert_eq!(rc.x, 0.0);
            // Signed distance in the y–z plane: (b − a) × (p − a) / |b − a|, positive above
            // the line from the right contact patch to the left one.
            let (ay, az, by, bz) = (right.y, right.z, left.y, left.z);
            let cross = (by - ay) * (rc.z - az) - (bz - az) * (rc.y - ay);
            let distance = cross / (by - ay).hypot(bz - az);
            assert!((distance - height).abs() < 1e-9, "{distance} vs {height}");
        }
        assert_eq!(roll_centre(&left, &right, None, Some(50.0)), None);
        assert_eq!(roll_centre(&left, &right, Some(0.0), None), None);
    }
}
