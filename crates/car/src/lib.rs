//! # hardpoint-car
//!
//! A car from two corner files: the front axle steered through one rack, the rear following.
//! [`Car::position`] puts the car in a body motion — heave, roll, pitch and steering wheel
//! together ([`motion`]) — and gives all four wheels with every corner characteristic, the
//! road-wheel angles, Ackermann, steering ratio and turning radius ([`steering`]) and both
//! roll centres; [`Car::roll_balance`] gives the roll stiffnesses, roll gradient and lateral
//! load transfer ([`roll`]) and [`Car::pitch_balance`] the anti-features with the car's biases
//! and the pitch gradients ([`pitch`]).
//!
//! ```
//! use hardpoint_car::{Car, CarFile, CarMotion};
//! let car = Car::new(CarFile::load("../../examples/vulpes-r/car.toml")?)?;
//! let left_turn = car.steering(90.0)?;
//! // Both front wheels turn left; the inner (left) one more with positive Ackermann.
//! assert!(left_turn.road_wheel_angle[0] > 0.0 && left_turn.road_wheel_angle[1] > 0.0);
//! assert!(left_turn.ackermann.unwrap() > 0.0);
//! // The same turn with the body rolled 2° to the right: the outer (right) wheels in bump.
//! let rolled = car.position(&CarMotion { roll: 2.0, ..CarMotion::steering(90.0) })?;
//! assert!(rolled.wheels[1].travel > 0.0 && rolled.wheels[3].travel > 0.0);
//! let roll = car.roll_balance()?;
//! assert!(roll.roll_gradient.unwrap() > 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Frames: vehicle ISO 8855 (x forward, y left, z up) for the car-level quantities; each
//! wheel's characteristics are its corner's, in its corner frame, as the corner crates define
//! them. Wheels are indexed `[FL, FR, RL, RR]` ([`WHEELS`]).
//!
//! An axle is symmetric (one corner file, the other wheel its mirror image) or asymmetric (a
//! left and a right corner file, `front_left`/`front_right` in the car file, see [`mod@file`]).
//! Either way every wheel is its own [`WheelModel`]: solved, steered, put on the ground and
//! rated through its own corner, and its characteristics taken against the other wheel of its
//! axle as that wheel's own corner places it.
#![warn(missing_docs)]

pub mod file;
pub mod keys;
pub mod motion;
pub mod pitch;
pub mod roll;
pub mod steering;

pub use file::{CarFile, CarVehicle, WHEELBASE_TOL, is_car_file};
pub use keys::{BalanceKey, CarKey, UnknownCarKey};
pub use motion::{CarMotion, CarPosition, GROUND_TOL, WHEEL_SIDES, WHEELS, to_vehicle};
pub use pitch::PitchBalance;
pub use roll::RollBalance;

use hardpoint_characteristics::{Analyser, Position, RideModel, RidePose};
use hardpoint_kinematics::{
    Corner, GeometryError, LinkageError, Point, PoseError, Side, Suspension, Vehicle,
};
use std::sync::OnceLock;

/// Why a car cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CarError {
    /// A corner does not build.
    #[error("the {axle} corner: {error}")]
    Geometry {
        /// The car file's key of the corner: `"front"` or `"rear"` for a symmetric axle,
        /// `"front_left"`, `"front_right"`, `"rear_left"` or `"rear_right"` for an asymmetric
        /// one.
        axle: &'static str,
        /// Why.
        error: GeometryError,
    },
    /// The corners and the car disagree.
    #[error("{0}")]
    Inconsistent(String),
    /// A position of the car does not assemble.
    #[error(transparent)]
    Pose(#[from] PoseError),
    /// A wheel does not assemble in a position of the car.
    #[error("the {wheel} wheel: {error}")]
    Wheel {
        /// `"FL"`, `"FR"`, `"RL"` or `"RR"`.
        wheel: &'static str,
        /// Why.
        error: PoseError,
    },
    /// No travel of a wheel puts its contact patch on the ground.
    #[error(
        "the {wheel} wheel's contact patch does not reach the ground (still {distance:.3e} mm off at travel {travel:.3} mm)"
    )]
    Ground {
        /// `"FL"`, `"FR"`, `"RL"` or `"RR"`.
        wheel: &'static str,
        /// The last travel tried (mm).
        travel: f64,
        /// Its contact patch's distance from the ground (mm).
        distance: f64,
    },
}

/// One wheel of the car: its corner and what the car needs of it.
#[derive(Clone, Debug)]
pub struct WheelModel {
    /// The wheel's corner file, with the car's vehicle values in its `[vehicle]` (see
    /// [`Car::new`]): of a symmetric axle the axle's one file for both wheels.
    pub suspension: Suspension,
    /// Its analyser (with the ride model when the file has an actuation or bar).
    pub analyser: Analyser,
    /// The side of the file's corner.
    pub side: Side,
    /// The side of the car the wheel is on; the mirror image of the file's corner when it is
    /// not [`WheelModel::side`].
    pub wheel_side: Side,
    /// The wheel's reference contact patch in the vehicle's ISO frame (mm).
    pub contact_patch: Point,
}

impl WheelModel {
    fn new(susp: Suspension, wheel_side: Side, axle: &'static str) -> Result<Self, CarError> {
        let geometry = |error| CarError::Geometry { axle, error };
        let analyser = Analyser::new(&susp).map_err(geometry)?;
        let side = susp.side().map_err(geometry)?;
        let contact_patch = to_vehicle(&analyser.corner().reference_pose().cp, wheel_side);
        Ok(WheelModel {
            suspension: susp,
            side,
            wheel_side,
            contact_patch,
            analyser,
        })
    }

    /// The corner solver (in the corner frame: x forward, y outboard, z up).
    pub fn corner(&self) -> &Corner {
        self.analyser.corner()
    }

    /// The ride model, if the corner file has an actuation or bar.
    pub fn ride(&self) -> Option<&RideModel> {
        self.analyser.ride_model()
    }

    /// The rack displacement in this wheel's corner frame (mm) for the car's rack at `rack`
    /// (mm, positive towards the vehicle's right): the file's corner takes the rack as it is,
    /// its mirror image the opposite displacement.
    pub fn steer(&self, rack: f64) -> f64 {
        if self.side == self.wheel_side {
            rack
        } else {
            -rack
        }
    }
}

/// One axle: its two wheels.
#[derive(Clone, Debug)]
pub struct AxleModel {
    /// The wheels `[left, right]`.
    pub wheels: [WheelModel; 2],
}

impl AxleModel {
    /// The left wheel.
    pub fn left(&self) -> &WheelModel {
        &self.wheels[0]
    }

    /// The right wheel.
    pub fn right(&self) -> &WheelModel {
        &self.wheels[1]
    }

    /// Track: the lateral distance between the two reference contact patches (mm).
    pub fn track(&self) -> f64 {
        self.wheels[0].contact_patch.y - self.wheels[1].contact_patch.y
    }

    /// The midpoint of the two reference contact patches in the vehicle's ISO frame (mm): on
    /// the centreline for a symmetric axle.
    pub fn centre(&self) -> Point {
        let [l, r] = self.wheels.each_ref().map(|w| w.contact_patch);
        Point::new(0.5 * (l.x + r.x), 0.5 * (l.y + r.y), 0.5 * (l.z + r.z))
    }
}

/// A corner file's reference contact patch in the vehicle's ISO frame (mm).
fn reference_contact_patch(susp: &Suspension, axle: &'static str) -> Result<Point, CarError> {
    let geometry = |error| CarError::Geometry { axle, error };
    let side = susp.side().map_err(geometry)?;
    let corner = susp.corner().map_err(geometry)?;
    Ok(to_vehicle(&corner.reference_pose().cp, side))
}

/// The corner files of an axle's wheels `[left, right]` with their keys in the car file
/// (`keys`: the axle's one key, then its side keys).
fn axle_files<'a>(
    one: &'a Suspension,
    right: Option<&'a Suspension>,
    [axle, left_key, right_key]: [&'static str; 3],
) -> [(&'a Suspension, &'static str); 2] {
    match right {
        None => [(one, axle), (one, axle)],
        Some(r) => [(one, left_key), (r, right_key)],
    }
}

/// A car ready for analysis.
#[derive(Clone, Debug)]
pub struct Car {
    /// The car file.
    pub file: CarFile,
    /// The front axle.
    pub front: Box<AxleModel>,
    /// The rear axle.
    pub rear: Box<AxleModel>,
    /// The wheels at the reference `[FL, FR, RL, RR]`.
    reference: [Position; 4],
    /// Their rides ([`Car::reference_rides`]), solved when first asked for.
    reference_rides: OnceLock<[Option<Result<RidePose, PoseError>>; 4]>,
}

impl Car {
    /// Builds both axles and checks that the corners fit the car: the front corners on the
    /// front axle and the rear ones on the rear, each corner file's wheelbase within
    /// [`WHEELBASE_TOL`] of the one the axles' contact patches give (the midpoints of each
    /// axle's two), and on an asymmetric axle the two contact patches within [`WHEELBASE_TOL`]
    /// of each other longitudinally and vertically.
    ///
    /// The car's vehicle values then replace the corners' (for their anti-features and ride
    /// frequencies): the wheelbase from the contact patches, the car's CG height, each axle's
    /// share of the drive and the braking (`drive_bias`, `brake_bias` on the front, one minus
    /// them on the rear) and each corner's sprung mass (the axle's share of the sprung mass, as
    /// in [`Car::roll_balance`], halved).
    pub fn new(file: CarFile) -> Result<Car, CarError> {
        use hardpoint_kinematics::Axle;
        let files = [
            axle_files(
                &file.front,
                file.front_right.as_ref(),
                ["front", "front_left", "front_right"],
            ),
            axle_files(
                &file.rear,
                file.rear_right.as_ref(),
                ["rear", "rear_left", "rear_right"],
            ),
        ];
        let mut centres = [Point::zeros(); 2];
        for (i, (axle, want, sides)) in [
            ("front", Axle::Front, &files[0]),
            ("rear", Axle::Rear, &files[1]),
        ]
        .into_iter()
        .enumerate()
        {
            for (s, key) in sides {
                if s.axle != want {
                    return Err(CarError::Inconsistent(format!(
                        "the {axle} corner file (`{key}`) says axle = \"{}\"",
                        s.axle
                    )));
                }
            }
            let [(l, lk), (r, rk)] = sides;
            let (a, b) = (
                reference_contact_patch(l, lk)?,
                reference_contact_patch(r, rk)?,
            );
            // Two files (an asymmetric axle; a symmetric one names the same file twice).
            if !std::ptr::eq(*l, *r) {
                for (what, u, v) in [("x", a.x, b.x), ("z", a.z, b.z)] {
                    if (u - v).abs() > WHEELBASE_TOL || u.is_nan() || v.is_nan() {
                        return Err(CarError::Inconsistent(format!(
                            "the {axle} contact patches do not line up: `{lk}`'s is at {what} = {u:.3} mm, `{rk}`'s at {what} = {v:.3} mm (vehicle ISO frame; they may differ by {WHEELBASE_TOL} mm)"
                        )));
                    }
                }
            }
            centres[i] = Point::new(0.5 * (a.x + b.x), 0.0, 0.5 * (a.z + b.z));
        }
        let l = centres[0].x - centres[1].x;
        if l.is_nan() || l <= 0.0 {
            return Err(CarError::Inconsistent(format!(
                "the front contact patch is {:.1} mm behind the rear one: front and rear corners swapped?",
                -l
            )));
        }
        for (axle, sides) in [("front", &files[0]), ("rear", &files[1])] {
            for (s, key) in sides {
                if (s.vehicle.wheelbase - l).abs() > WHEELBASE_TOL {
                    return Err(CarError::Inconsistent(format!(
                        "the {axle} corner file's (`{key}`) vehicle.wheelbase is {} mm, but the contact patches are {l:.3} mm apart",
                        s.vehicle.wheelbase
                    )));
                }
            }
        }
        let v = &file.vehicle;
        let unsprung = |s: &Suspension| s.vehicle.unsprung_mass.unwrap_or(0.0);
        let axle_unsprung =
            |[(l, _), (r, _)]: &[(&Suspension, &'static str); 2]| unsprung(l) + unsprung(r);
        let sprung = v.mass - axle_unsprung(&files[0]) - axle_unsprung(&files[1]);
        let car_vehicle = |s: &Suspension, share: fn(f64) -> f64| Vehicle {
            wheelbase: l,
            cg_height: v.cg_height,
            drive_bias: share(v.drive_bias),
            brake_bias: share(v.brake_bias),
            sprung_mass: (sprung > 0.0).then(|| 0.5 * sprung * share(v.weight_front)),
            ..s.vehicle
        };
        let with_car = |s: &Suspension, share: fn(f64) -> f64| Suspension {
            vehicle: car_vehicle(s, share),
            ..s.clone()
        };
        let axle = |sides: &[(&Suspension, &'static str); 2],
                    share: fn(f64) -> f64|
         -> Result<Box<AxleModel>, CarError> {
            let left = WheelModel::new(with_car(sides[0].0, share), Side::Left, sides[0].1)?;
            let right = if std::ptr::eq(sides[0].0, sides[1].0) {
                WheelModel {
                    wheel_side: Side::Right,
                    contact_patch: to_vehicle(&left.corner().reference_pose().cp, Side::Right),
                    ..left.clone()
                }
            } else {
                WheelModel::new(with_car(sides[1].0, share), Side::Right, sides[1].1)?
            };
            Ok(Box::new(AxleModel {
                wheels: [left, right],
            }))
        };
        let front = axle(&files[0], |x| x)?;
        let rear = axle(&files[1], |x| 1.0 - x)?;
        let at_rest = |axle: &AxleModel, names| {
            let poses = motion::axle_poses(axle, [0.0; 2], 0.0, names)?;
            motion::axle_wheels(axle, [0.0; 2], poses, 0.0, names)
        };
        let [fl, fr] = at_rest(&front, ["FL", "FR"])?;
        let [rl, rr] = at_rest(&rear, ["RL", "RR"])?;
        Ok(Car {
            file,
            front,
            rear,
            reference: [fl, fr, rl, rr],
            reference_rides: OnceLock::new(),
        })
    }

    /// The wheel `i` (`[FL, FR, RL, RR]`, as [`WHEELS`]).
    ///
    /// # Panics
    /// If `i` is 4 or more.
    pub fn wheel(&self, i: usize) -> &WheelModel {
        let axle = if i < 2 { &self.front } else { &self.rear };
        &axle.wheels[i % 2]
    }

    /// The linkage and ride characteristics of wheel `i` (`[FL, FR, RL, RR]`) at `position`
    /// (one of [`CarPosition::wheels`]): its own corner's, the bar's other lever through the
    /// other wheel of its axle's own corner ([`Analyser::ride_against`]); `None` without an
    /// actuation or bar.
    ///
    /// # Panics
    /// If `i` is 4 or more.
    pub fn ride(
        &self,
        i: usize,
        position: &Position,
    ) -> Option<Result<hardpoint_characteristics::RidePose, PoseError>> {
        let axle = if i < 2 { &self.front } else { &self.rear };
        let (this, other) = (&axle.wheels[i % 2], &axle.wheels[1 - i % 2]);
        this.analyser.ride_against(position, &other.analyser)
    }

    /// [`Car::ride`] of every wheel `[FL, FR, RL, RR]` of one car position (its
    /// [`CarPosition::wheels`], where each wheel's [`Position::other`] is the other wheel of
    /// its axle's pose): each wheel's linkage is solved once and is also the other wheel's
    /// bar lever, instead of twice as four calls of [`Car::ride`] solve it.
    pub fn rides(&self, wheels: &[Position; 4]) -> [Option<Result<RidePose, PoseError>>; 4] {
        // Each wheel's ride model and its linkage at the position.
        let linkages: [_; 4] = std::array::from_fn(|i| {
            let w = self.wheel(i);
            w.ride()
                .map(|m| (m, m.linkage.solve(w.corner(), &wheels[i].pose)))
        });
        std::array::from_fn(|i| {
            let (model, this) = linkages[i].as_ref()?;
            let p = &wheels[i];
            let at = |e: &LinkageError| e.at(p.travel, p.steer);
            // The other wheel of the axle: FL and FR, RL and RR.
            let ride = || {
                let this = this.as_ref().map_err(at)?;
                let opposite = match &linkages[i ^ 1] {
                    Some((o, other)) if model.twists_against(o) => {
                        Some(other.as_ref().map_err(at)?)
                    }
                    _ => None,
                };
                model.ride_of(*this, opposite, p.travel, p.steer)
            };
            Some(ride())
        })
    }

    /// Whether both axles are symmetric (see [`CarFile::is_symmetric`]).
    pub fn is_symmetric(&self) -> bool {
        self.file.is_symmetric()
    }

    /// The wheels at the reference `[FL, FR, RL, RR]`: at travel 0 with the rack centred,
    /// each with its characteristics against the other wheel of its axle (as
    /// [`Car::position`] gives them).
    pub fn reference(&self) -> &[Position; 4] {
        &self.reference
    }

    /// [`Car::rides`] at the reference, solved once for the car (the roll and the pitch
    /// balance both read them).
    pub fn reference_rides(&self) -> &[Option<Result<RidePose, PoseError>>; 4] {
        self.reference_rides
            .get_or_init(|| self.rides(&self.reference))
    }

    /// The reference roll-centre heights `[front, rear]` (mm; `None` at infinity): each
    /// axle's left wheel's, against its right one.
    pub fn reference_roll_centre_heights(&self) -> [Option<f64>; 2] {
        [0, 2].map(|i| self.reference[i].characteristics.roll_centre_height)
    }

    /// The height of the reference roll axis under the CG (mm); `None` with a roll centre
    /// at infinity.
    pub fn reference_axis_height(&self) -> Option<f64> {
        self.axis_at_cg(self.reference_roll_centre_heights())
    }

    /// Wheelbase: the longitudinal distance between the front and rear axles' reference
    /// contact patches (the midpoints of each axle's two; mm).
    pub fn wheelbase(&self) -> f64 {
        self.front.centre().x - self.rear.centre().x
    }

    /// The rack displacement (mm, positive towards the vehicle's right) of a steering-wheel
    /// angle (deg, positive counter-clockwise = a left turn).
    pub fn rack(&self, steering_wheel: f64) -> f64 {
        steering_wheel / 360.0 * self.file.rack_ratio
    }
}

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
