//! Validation of the car's body motions against constructions written here: the body-to-ground
//! map with explicit rotation matrices (every unsteered contact patch must land on the ground),
//! pure heave by hand, the corner solver's own poses at rest, mirror symmetry, the signs of
//! each motion, and the anti-features and pitch gradient from the corner files edited to the
//! car's values.

mod support;

use hardpoint_car::{Car, CarError, CarFile, CarMotion, WHEEL_SIDES, to_vehicle};
use hardpoint_characteristics::{Analyser, Characteristic};
use hardpoint_kinematics::{Mode, Point, Side, Suspension};
use support::{edit, example_car, example_text, load, temp_car};

/// Standard gravity (m/s²).
const G: f64 = 9.806_65;

type Matrix = [[f64; 3]; 3];

fn mul(m: &Matrix, v: &Point) -> Point {
    Point::new(
        m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
        m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
        m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
    )
}

/// Rotation by `a` (rad) about x: y towards z.
fn about_x(a: f64) -> Matrix {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// Rotation by `a` (rad) about y: z towards x (x towards −z: nose down for a > 0).
fn about_y(a: f64) -> Matrix {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// A corner's reference contact patch (vehicle ISO frame) and roll-centre height, each from its
/// own analyser.
fn reference_axle(s: &Suspension) -> (Point, f64) {
    let a = Analyser::new(s).unwrap();
    let p = a
        .position(0.0, 0.0, Mode::Roll, s.analysis.travel_at)
        .unwrap();
    let side = s.side().unwrap();
    (
        to_vehicle(&p.pose.cp, side),
        p.characteristics.roll_centre_height.unwrap(),
    )
}

/// The world (ground-fixed) position of a body point in `motion`, written from the definition:
/// roll about x, then pitch about y, both through the pivot (the reference roll axis under the
/// CG), then heave along the reference ground normal. Returns it with that normal and the point
/// of the ground under the CG.
struct BodyMap {
    rotation: Matrix,
    pivot: Point,
    normal: Point,
    under_cg: Point,
    heave: f64,
}

impl BodyMap {
    fn new(car: &Car, motion: &CarMotion) -> BodyMap {
        let (f, zf) = reference_axle(&car.file.front);
        let (r, zr) = reference_axle(&car.file.rear);
        let l = f.x - r.x;
        let x_cg = f.x - (1.0 - car.file.vehicle.weight_front) * l;
        let ground_z = r.z + (f.z - r.z) * (x_cg - r.x) / l;
        let axis = zf + (zr - zf) * (f.x - x_cg) / l;
        let (ry, rx) = (
            about_y(motion.pitch.to_radians()),
            about_x(motion.roll.to_radians()),
        );
        let mut rotation = [[0.0; 3]; 3];
        for (i, row) in rotation.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3).map(|k| ry[i][k] * rx[k][j]).sum();
            }
        }
        let normal = Point::new(r.z - f.z, 0.0, l).normalize();
        BodyMap {
            rotation,
            pivot: Point::new(x_cg, 0.0, ground_z + axis),
            normal,
            under_cg: Point::new(x_cg, 0.0, ground_z),
            heave: motion.heave,
        }
    }

    /// Signed height (mm) above the ground of a body point in the moved body.
    fn height(&self, p: &Point) -> f64 {
        let world = mul(&self.rotation, &(p - self.pivot)) + self.pivot - self.normal * self.heave;
        self.normal.dot(&(world - self.under_cg))
    }
}

fn motions() -> Vec<CarMotion> {
    let mut out = Vec::new();
    for heave in [-20.0, 0.0, 15.0] {
        for roll in [-2.5, 0.0, 1.0, 3.0] {
            for pitch in [-1.5, 0.0, 2.0] {
                out.push(CarMotion {
                    heave,
                    roll,
                    pitch,
                    steering_wheel: 0.0,
                });
            }
        }
    }
    out
}

fn assert_on_ground(car: &Car, what: &str) {
    for m in motions() {
        let p = car.position(&m).unwrap();
        let map = BodyMap::new(car, &m);
        for (i, w) in p.wheels.iter().enumerate() {
            let h = map.height(&to_vehicle(&w.pose.cp, WHEEL_SIDES[i]));
            assert!(
                h.abs() < 1e-8,
                "{what}: wheel {i} at {m:?}: contact patch {h:e} mm off the ground"
            );
        }
    }
}

#[test]
fn every_unsteered_contact_patch_is_on_the_ground() {
    assert_on_ground(&example_car(), "the example");
}

#[test]
fn a_raked_car_puts_its_contact_patches_on_its_inclined_ground() {
    // The front corner 25 mm higher in the body frame: the reference ground is inclined.
    let front = Suspension::from_toml_str(&example_text("front.toml"), "front.toml").unwrap();
    let raised = front.with_hardpoints(front.hardpoints.map(|p| {
        let up = front.frame.iso_signs()[2] * 25.0;
        Point::new(p.x, p.y, p.z + up)
    }));
    let t = temp_car(
        &example_text("car.toml"),
        &raised.to_toml_string(),
        &example_text("suspension.toml"),
    );
    let car = load(&t);
    let (f, _) = reference_axle(&car.file.front);
    let (r, _) = reference_axle(&car.file.rear);
    assert!((f.z - r.z - 25.0).abs() < 1e-9, "raked by 25 mm");
    assert_on_ground(&car, "the raked car");
}

#[test]
fn a_steered_wheel_keeps_the_travel_of_the_body_motion() {
    let car = example_car();
    for m in motions().into_iter().step_by(5) {
        let straight = car.position(&m).unwrap();
        for steering_wheel in [-120.0, 45.0] {
            let steered = car
                .position(&CarMotion {
                    steering_wheel,
                    ..m
                })
                .unwrap();
            for i in 0..4 {
                assert_eq!(steered.wheels[i].travel, straight.wheels[i].travel);
            }
            // The rear does not steer.
            assert_eq!(steered.wheels[2], straight.wheels[2]);
            assert_eq!(steered.wheels[3], straight.wheels[3]);
        }
    }
}

#[test]
fn pure_heave_raises_every_patch_by_the_heave() {
    let car = example_car();
    let rest = car.position(&CarMotion::default()).unwrap();
    for heave in [-25.0, -3.0, 0.5, 20.0] {
        let p = car
            .position(&CarMotion {
                heave,
                ..CarMotion::default()
            })
            .unwrap();
        for i in 0..4 {
            let dz = p.wheels[i].pose.cp.z - rest.wheels[i].pose.cp.z;
            assert!((dz - heave).abs() < 1e-8, "wheel {i}: {dz} for {heave}");
            assert!(
                p.wheels[i].travel * heave > 0.0,
                "bump for a positive heave"
            );
        }
    }
}

#[test]
fn at_rest_the_wheels_are_the_corner_solvers_at_plus_and_minus_rack() {
    let car = example_car();
    let corner = car.front.left().corner();
    let at = car.front.left().suspension.analysis.travel_at;
    for steering_wheel in [-150.0, -30.0, 0.0, 60.0] {
        let p = car.steering(steering_wheel).unwrap();
        let rack = steering_wheel / 360.0 * car.file.rack_ratio;
        assert_eq!(p.rack, rack);
        // The example's file corner is the left one: FL takes the rack, FR its opposite.
        assert_eq!(car.front.left().side, Side::Left);
        assert_eq!(p.wheels[0].pose, corner.solve(0.0, rack, at).unwrap());
        assert_eq!(p.wheels[1].pose, corner.solve(0.0, -rack, at).unwrap());
        for w in &p.wheels {
            assert_eq!(w.travel, 0.0);
        }
    }
}

#[test]
fn mirrored_motions_give_mirrored_wheels() {
    let car = example_car();
    for m in motions().into_iter().step_by(3) {
        for steering_wheel in [0.0, 75.0] {
            let m = CarMotion {
                steering_wheel,
                ..m
            };
            let mirror = CarMotion {
                roll: -m.roll,
                steering_wheel: -m.steering_wheel,
                ..m
            };
            let (a, b) = (car.position(&m).unwrap(), car.position(&mirror).unwrap());
            for (l, r) in [(0, 1), (2, 3)] {
                for c in Characteristic::ALL {
                    let (x, y) = (
                        a.wheels[l].characteristics.get(c),
                        b.wheels[r].characteristics.get(c),
                    );
                    match (x, y) {
                        (Some(x), Some(y)) => assert!(
                            (x - y).abs() <= 1e-7 * (1.0 + x.abs()),
                            "{c:?} at {m:?}: {x} vs {y}"
                        ),
                        (x, y) => assert_eq!(x, y, "{c:?} at {m:?}"),
                    }
                }
            }
            let (ra, rb) = (a.road_wheel_angle, b.road_wheel_angle);
            assert!((ra[0] + rb[1]).abs() < 1e-9 && (ra[1] + rb[0]).abs() < 1e-9);
        }
    }
}

#[test]
fn each_motion_moves_the_wheels_its_way() {
    let car = example_car();
    let travel = |m: CarMotion| car.position(&m).unwrap().wheels.map(|w| w.travel);
    let z = CarMotion::default();
    // Right side down: the right wheels in bump, the left in droop.
    let t = travel(CarMotion { roll: 2.0, ..z });
    assert!(
        t[0] < 0.0 && t[1] > 0.0 && t[2] < 0.0 && t[3] > 0.0,
        "{t:?}"
    );
    // Nose down: the front wheels in bump, the rear in droop.
    let t = travel(CarMotion { pitch: 1.0, ..z });
    assert!(
        t[0] > 0.0 && t[1] > 0.0 && t[2] < 0.0 && t[3] < 0.0,
        "{t:?}"
    );
    // Body down: every wheel in bump.
    let t = travel(CarMotion { heave: 10.0, ..z });
    assert!(t.iter().all(|&x| x > 0.0), "{t:?}");
}

#[test]
fn ackermann_and_turning_circle_need_a_steering_wheel_angle() {
    let car = example_car();
    let p = car
        .position(&CarMotion {
            roll: 2.0,
            ..CarMotion::default()
        })
        .unwrap();
    assert_ne!(
        p.road_wheel_angle,
        [0.0, 0.0],
        "roll steer turns the wheels"
    );
    assert_eq!((p.ackermann, p.turning_radius), (None, None));
}

#[test]
fn a_motion_beyond_the_stroke_names_the_wheel() {
    let car = example_car();
    let e = car
        .position(&CarMotion {
            roll: 40.0,
            ..CarMotion::default()
        })
        .unwrap_err();
    let wheel = match &e {
        CarError::Wheel { wheel, .. } | CarError::Ground { wheel, .. } => *wheel,
        other => panic!("not a wheel error: {other}"),
    };
    assert!(["FL", "FR", "RL", "RR"].contains(&wheel));
    assert!(e.to_string().contains(wheel), "{e}");
}

/// The example's corner files edited to the car's values (CG height, biases, wheelbase as the
/// corner files already give it), each analysed on its own.
fn corners_with_car_values(car: &Car) -> [Analyser; 2] {
    let v = car.file.vehicle;
    let edited = |name: &str, drive: f64, brake: f64| {
        let s = Suspension::from_toml_str(&example_text(name), name).unwrap();
        let s = Suspension {
            vehicle: hardpoint_kinematics::Vehicle {
                cg_height: v.cg_height,
                drive_bias: drive,
                brake_bias: brake,
                wheelbase: car.wheelbase(),
                ..s.vehicle
            },
            ..s
        };
        Analyser::new(&s).unwrap()
    };
    [
        edited("front.toml", v.drive_bias, v.brake_bias),
        edited("suspension.toml", 1.0 - v.drive_bias, 1.0 - v.brake_bias),
    ]
}

#[test]
fn anti_features_use_the_cars_biases() {
    // A car with front drive share 0.3, so that every anti-feature is non-zero.
    let text = edit(
        &example_text("car.toml"),
        "drive_bias = 0.0 ",
        "drive_bias = 0.3 ",
    );
    let t = temp_car(
        &text,
        &example_text("front.toml"),
        &example_text("suspension.toml"),
    );
    let car = load(&t);
    let by_hand = corners_with_car_values(&car);
    let value = |a: &Analyser, s: &Suspension, c| {
        a.position(0.0, 0.0, Mode::Roll, s.analysis.travel_at)
            .unwrap()
            .characteristics
            .get(c)
            .unwrap()
    };
    let pb = car.pitch_balance().unwrap();
    let (f, r) = (&car.file.front, &car.file.rear);
    let pairs = [
        (
            pb.anti_dive_front,
            value(&by_hand[0], f, Characteristic::AntiBrake),
        ),
        (
            pb.anti_rise_front,
            value(&by_hand[0], f, Characteristic::AntiDrive),
        ),
        (
            pb.anti_squat_rear,
            value(&by_hand[1], r, Characteristic::AntiDrive),
        ),
        (
            pb.anti_lift_rear,
            value(&by_hand[1], r, Characteristic::AntiBrake),
        ),
    ];
    for (got, want) in pairs {
        let got = got.unwrap();
        assert!(want != 0.0);
        assert!(
            (got - want).abs() < 1e-9 * (1.0 + want.abs()),
            "{got} vs {want}"
        );
    }
}

#[test]
fn pitch_gradients_by_hand() {
    let car = example_car();
    let v = car.file.vehicle;
    let by_hand = corners_with_car_values(&car);
    let files = [&car.file.front, &car.file.rear];
    // Per wheel: spring wheel rate, tyre rate, and the anti-features at the reference.
    let axle = |i: usize| {
        let s = files[i];
        let p = by_hand[i]
            .position(0.0, 0.0, Mode::Roll, s.analysis.travel_at)
            .unwrap();
        let k = by_hand[i]
            .ride(&p)
            .unwrap()
            .unwrap()
            .ride
            .wheel_rate
            .unwrap();
        let c = |c| p.characteristics.get(c).unwrap();
        (
            k,
            s.wheel.vertical_rate,
            c(Characteristic::AntiBrake),
            c(Characteristic::AntiDrive),
        )
    };
    let ((kf, tf, brake_f, drive_f), (kr, tr, brake_r, drive_r)) = (axle(0), axle(1));
    let l = car.wheelbase();
    let half = 0.5 * v.mass * G * v.cg_height / l;
    let tyre = |t: Option<f64>| t.map_or(0.0, |t| half / t);
    let braking = half * (1.0 - brake_f / 100.0) / kf
        + tyre(tf)
        + half * (1.0 - brake_r / 100.0) / kr
        + tyre(tr);
    let traction = half * (1.0 - drive_f / 100.0) / kf
        + tyre(tf)
        + half * (1.0 - drive_r / 100.0) / kr
        + tyre(tr);
    let pb = car.pitch_balance().unwrap();
    let deg = |d: f64| (d / l).atan().to_degrees();
    let (b, t) = (
        pb.pitch_gradient_braking.unwrap(),
        pb.pitch_gradient_traction.unwrap(),
    );
    assert!((b - deg(braking)).abs() < 1e-9, "{b} vs {}", deg(braking));
    assert!((t - deg(traction)).abs() < 1e-9, "{t} vs {}", deg(traction));
    // A plausible FS car: well under 2 deg/g either way.
    assert!(b > 0.1 && b < 2.0 && t > 0.1 && t < 2.0, "{b} {t}");
}

#[test]
fn car_file_loads_with_its_own_values_in_the_corners() {
    let car = Car::new(CarFile::load(support::example_dir().join("car.toml")).unwrap()).unwrap();
    let v = car.file.vehicle;
    assert_eq!(car.front.left().suspension.vehicle.cg_height, v.cg_height);
    assert_eq!(
        car.rear.left().suspension.vehicle.brake_bias,
        1.0 - v.brake_bias
    );
    assert_eq!(
        car.front.left().suspension.vehicle.wheelbase,
        car.wheelbase()
    );
}
