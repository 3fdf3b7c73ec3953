//! The car in a body motion: heave, roll, pitch and steering together, each wheel solved
//! exactly on the ground.
//!
//! ## The motion
//! The body moves as a rigid body relative to the ground (vehicle ISO 8855 frame: x forward,
//! y left, z up; the body frame and the ground frame coincide at the reference):
//!
//! * **roll** `φ` (deg) about the body's x axis through the *pivot*, positive = right side
//!   down (the body of a left turn);
//! * then **pitch** `θ` (deg) about the body's y axis through the pivot, positive = nose down
//!   (as under braking);
//! * then **heave** `H` (mm) along the reference ground normal, positive = body towards the
//!   ground (every wheel in bump).
//!
//! The pivot is the point of the reference roll axis (the line through the two axles'
//! reference roll centres) under the sprung CG, at the CG's longitudinal position
//! `x_cg = x_front − (1 − weight_front)·L`; on the ground when a roll centre is at infinity.
//! The reference ground plane contains the four reference contact patches (a raked car has
//! it inclined in the body frame).
//!
//! ## The wheels
//! Each wheel's travel (in its corner file's travel measure, bump positive) is the one that
//! puts its *unsteered* contact patch (the corner solver's: the lowest point of the wheel
//! circle with respect to the body vertical) on the moved ground plane — found by a secant
//! iteration on the exact corner solver to 1e-9 mm. The steering then turns the front wheels
//! at those travels through the one rack, as on a rig that holds the body: the travels follow
//! from the body's motion alone, and the steering's own lift of the contact patches shows in
//! the wheels' characteristics instead. With no heave, roll or pitch every travel is 0, so the
//! wheels at a steering-wheel angle are the corner solver's at ±rack.
//!
//! Each wheel's characteristics are its corner's in roll mode ([`Mode::Roll`]): measured from
//! the ground line through the contact patches of the two wheels of its axle, which is the
//! other wheel's actual pose, not a mirror image — on an asymmetric axle the other wheel's
//! own corner (its instant centre through its own pivots).
//!
//! The reference ground plane runs through the midpoints of each axle's two reference contact
//! patches, level across the car: an asymmetric axle whose two patches differ in height (by
//! at most 0.5 mm, see [`Car::new`]) has its wheels at that travel from the plane at rest.

use crate::{AxleModel, Car, CarError, WheelModel};
use hardpoint_characteristics::Position;
use hardpoint_kinematics::{Mode, Point, Pose, PoseError, Side};
use nalgebra::{Rotation3, Vector3};

/// Largest distance (mm) of a solved contact patch from the ground plane.
pub const GROUND_TOL: f64 = 1e-9;

/// Largest number of corner solves of one wheel's travel.
const MAX_ITERATIONS: usize = 50;

/// Half the steering-wheel step of the steering ratio's central difference (deg).
const RATIO_STEP: f64 = 0.5;

/// The wheels' names in [`CarPosition::wheels`] order.
pub const WHEELS: [&str; 4] = ["FL", "FR", "RL", "RR"];

/// A motion of the car's body (see the [module docs](self) for the definitions and signs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CarMotion {
    /// Heave (mm, positive = body towards the ground).
    pub heave: f64,
    /// Roll (deg, positive = right side down).
    pub roll: f64,
    /// Pitch (deg, positive = nose down).
    pub pitch: f64,
    /// Steering-wheel angle (deg, positive counter-clockwise = a left turn).
    pub steering_wheel: f64,
}

impl CarMotion {
    /// The car at rest with the steering wheel at `steering_wheel` (deg).
    pub fn steering(steering_wheel: f64) -> CarMotion {
        CarMotion {
            steering_wheel,
            ..CarMotion::default()
        }
    }
}

/// The car in one motion: every wheel and the car-level steering and roll-axis values.
#[derive(Clone, Debug, PartialEq)]
pub struct CarPosition {
    /// The motion.
    pub motion: CarMotion,
    /// Rack displacement (mm, positive towards the vehicle's right).
    pub rack: f64,
    /// The wheels `[FL, FR, RL, RR]`, each in its own corner frame with every corner
    /// characteristic; `travel` is the wheel's travel and `steer` the rack displacement in its
    /// corner's frame (mm).
    pub wheels: [Position; 4],
    /// Road-wheel angles `[FL, FR]` (deg, positive = front of the wheel to the vehicle's left):
    /// the rotation of each front wheel's spin axis about the body vertical from the reference.
    pub road_wheel_angle: [f64; 2],
    /// Ackermann (%); `None` with the steering wheel at 0.
    pub ackermann: Option<f64>,
    /// Steering ratio (deg of steering wheel per deg of mean road-wheel angle), a central
    /// difference over ±0.5° of steering wheel at the same travels.
    pub steering_ratio: Option<f64>,
    /// Turning radius of the outer front contact patch (m); `None` with the steering wheel
    /// at 0.
    pub turning_radius: Option<f64>,
    /// Roll-centre heights `[front, rear]` in this position (mm above each axle's ground
    /// line); `None` at infinity.
    pub roll_centre_height: [Option<f64>; 2],
    /// Height of the roll axis under the CG in this position (mm).
    pub roll_axis_height_at_cg: Option<f64>,
}

/// The moved ground plane in the body frame: the points `p` with `normal·(p − pivot) = offset`.
#[derive(Clone, Copy, Debug)]
struct Ground {
    normal: Vector3<f64>,
    pivot: Point,
    offset: f64,
}

impl Car {
    /// The car in the body motion `motion` (see the [module docs](self)).
    pub fn position(&self, motion: &CarMotion) -> Result<CarPosition, CarError> {
        let ground = self.ground(motion);
        let (front, front_poses) = on_ground(&self.front, &ground, ["FL", "FR"])?;
        let (rear, rear_poses) = on_ground(&self.rear, &ground, ["RL", "RR"])?;
        let rack = self.rack(motion.steering_wheel);
        // The wheels were placed on the ground with the rack centred: those are the poses
        // unless the front steers.
        let front_poses = if rack == 0.0 {
            front_poses
        } else {
            axle_poses(&self.front, front, rack, ["FL", "FR"])?
        };
        let [fl, fr] = axle_wheels(&self.front, front, front_poses, rack, ["FL", "FR"])?;
        let [rl, rr] = axle_wheels(&self.rear, rear, rear_poses, 0.0, ["RL", "RR"])?;
        let road_wheel_angle = self.road_wheel_angles(&[fl.pose, fr.pose]);
        // At the straight-ahead steering wheel the wheels' angles are bump and roll steer only:
        // neither Ackermann nor a turning circle is defined.
        let (ackermann, turning_radius) = if motion.steering_wheel == 0.0 {
            (None, None)
        } else {
            self.ackermann(&[&fl.pose, &fr.pose], road_wheel_angle)
        };
        let mean = |a: [f64; 2]| 0.5 * (a[0] + a[1]);
        let mean_at = |steering_wheel: f64| {
            axle_poses(&self.front, front, self.rack(steering_wheel), ["FL", "FR"])
                .map(|poses| mean(self.road_wheel_angles(&poses)))
        };
        let steering_ratio = match (
            mean_at(motion.steering_wheel + RATIO_STEP),
            mean_at(motion.steering_wheel - RATIO_STEP),
        ) {
            (Ok(up), Ok(down)) => (up != down).then(|| 2.0 * RATIO_STEP / (up - down)),
            _ => None,
        };
        let roll_centre_height = [
            fl.characteristics.roll_centre_height,
            rl.characteristics.roll_centre_height,
        ];
        Ok(CarPosition {
            motion: *motion,
            rack,
            road_wheel_angle,
            ackermann,
            steering_ratio: steering_ratio.filter(|r| r.is_finite()),
            turning_radius,
            roll_axis_height_at_cg: self.axis_at_cg(roll_centre_height),
            roll_centre_height,
            wheels: [fl, fr, rl, rr],
        })
    }

    /// The front wheels at steering-wheel angle `steering_wheel` with the car at rest.
    pub fn steering(&self, steering_wheel: f64) -> Result<CarPosition, CarError> {
        self.position(&CarMotion::steering(steering_wheel))
    }

    /// The longitudinal position of the sprung CG (mm, vehicle x).
    pub fn x_cg(&self) -> f64 {
        self.front.centre().x - (1.0 - self.file.vehicle.weight_front) * self.wheelbase()
    }

    /// The height under the CG of the line through the two roll centres (mm).
    pub(crate) fn axis_at_cg(&self, z: [Option<f64>; 2]) -> Option<f64> {
        let l = self.wheelbase();
        let behind_front = self.front.centre().x - self.x_cg();
        match z {
            [Some(f), Some(r)] => Some(f + (r - f) * behind_front / l),
            _ => None,
        }
    }

    /// The ground plane of `motion` in the body frame.
    fn ground(&self, motion: &CarMotion) -> Ground {
        let (f, r) = (self.front.centre(), self.rear.centre());
        let l = self.wheelbase();
        let normal0 = Vector3::new(r.z - f.z, 0.0, l).normalize();
        let x_cg = self.x_cg();
        let under_cg = Point::new(x_cg, 0.0, r.z + (f.z - r.z) * (x_cg - r.x) / l);
        let height = self.reference_axis_height().unwrap_or(0.0);
        let pivot = under_cg + Vector3::z() * height;
        let rotation = Rotation3::from_axis_angle(&Vector3::y_axis(), motion.pitch.to_radians())
            * Rotation3::from_axis_angle(&Vector3::x_axis(), motion.roll.to_radians());
        // Body to ground: p ↦ R(p − pivot) + pivot − H n₀. The ground plane n₀·(q − under_cg)
        // = 0 in body coordinates: (Rᵀn₀)·(p − pivot) = H − n₀·(pivot − under_cg).
        Ground {
            normal: rotation.inverse() * normal0,
            pivot,
            offset: motion.heave - normal0.dot(&(pivot - under_cg)),
        }
    }
}

/// The travels `[left, right]` of an axle's wheels that put their unsteered contact patches
/// on `ground`, and their poses there with the rack centred.
fn on_ground(
    axle: &AxleModel,
    ground: &Ground,
    names: [&'static str; 2],
) -> Result<([f64; 2], [Pose; 2]), CarError> {
    let (left, left_pose) = wheel_travel(axle.left(), ground, names[0])?;
    let (right, right_pose) = wheel_travel(axle.right(), ground, names[1])?;
    Ok(([left, right], [left_pose, right_pose]))
}

/// The sides of the wheels in [`CarPosition::wheels`] order.
pub const WHEEL_SIDES: [Side; 4] = [Side::Left, Side::Right, Side::Left, Side::Right];

/// A point of a pose (corner frame: x forward, y outboard, z up) of the wheel on `side`, in
/// the vehicle's ISO frame (x forward, y left, z up).
pub fn to_vehicle(p: &Point, side: Side) -> Point {
    match side {
        Side::Left => *p,
        Side::Right => Point::new(p.x, -p.y, p.z),
    }
}

/// The travel of `wheel` whose unsteered contact patch lies on `ground`, and its pose there
/// (with the rack centred, as [`axle_poses`] solves it).
fn wheel_travel(
    wheel: &WheelModel,
    ground: &Ground,
    name: &'static str,
) -> Result<(f64, Pose), CarError> {
    let at = wheel.suspension.analysis.travel_at;
    let centred = wheel.steer(0.0);
    let distance = |t: f64| -> Result<(f64, Pose), CarError> {
        let pose = wheel
            .corner()
            .solve(t, centred, at)
            .map_err(|error| CarError::Wheel { wheel: name, error })?;
        let cp = to_vehicle(&pose.cp, wheel.wheel_side);
        Ok((
            ground.normal.dot(&(cp - ground.pivot)) - ground.offset,
            pose,
        ))
    };
    // The ground rises in the body frame by `−d`; travel moves the patch about 1:1.
    let (mut t0, (mut d0, pose)) = (0.0, distance(0.0)?);
    if d0.abs() <= GROUND_TOL {
        return Ok((0.0, pose));
    }
    let (mut t1, (mut d1, mut pose)) = (-d0, distance(-d0)?);
    for _ in 0..MAX_ITERATIONS {
        if d1.abs() <= GROUND_TOL {
            return Ok((t1, pose));
        }
        if d1 == d0 {
            break;
        }
        let t2 = t1 - d1 * (t1 - t0) / (d1 - d0);
        (t0, d0) = (t1, d1);
        t1 = t2;
        (d1, pose) = distance(t2)?;
    }
    Err(CarError::Ground {
        wheel: name,
        travel: t1,
        distance: d1,
    })
}

/// The rack displacements `[left, right]` of an axle's wheels in their corners' frames.
fn steers(axle: &AxleModel, rack: f64) -> [f64; 2] {
    axle.wheels.each_ref().map(|w| w.steer(rack))
}

/// The poses `[left, right]` of an axle's wheels at their travels with the rack at `rack`.
pub(crate) fn axle_poses(
    axle: &AxleModel,
    travels: [f64; 2],
    rack: f64,
    names: [&'static str; 2],
) -> Result<[Pose; 2], CarError> {
    let steer = steers(axle, rack);
    let solve = |i: usize| -> Result<Pose, CarError> {
        let w = &axle.wheels[i];
        w.corner()
            .solve(travels[i], steer[i], w.suspension.analysis.travel_at)
            .map_err(|error| CarError::Wheel {
                wheel: names[i],
                error,
            })
    };
    Ok([solve(0)?, solve(1)?])
}

/// An axle's wheels `[left, right]` at their travels with the rack at `rack` (`poses`, as
/// [`axle_poses`] solves them), each with its characteristics against the other (its actual
/// pose, through its own corner).
pub(crate) fn axle_wheels(
    axle: &AxleModel,
    travels: [f64; 2],
    poses: [Pose; 2],
    rack: f64,
    names: [&'static str; 2],
) -> Result<[Position; 2], CarError> {
    let steer = steers(axle, rack);
    let position = |i: usize| -> Result<Position, CarError> {
        let (this, other) = (&axle.wheels[i], &axle.wheels[1 - i]);
        let characteristics = this.analyser.characteristics_against(
            Mode::Roll,
            &poses[i],
            &other.analyser,
            &poses[1 - i],
        );
        characteristics
            .check(travels[i], steer[i])
            .map_err(|error: PoseError| CarError::Wheel {
                wheel: names[i],
                error,
            })?;
        Ok(Position {
            travel: travels[i],
            steer: steer[i],
            pose: poses[i],
            other: poses[1 - i],
            characteristics,
        })
    };
    Ok([position(0)?, position(1)?])
}
