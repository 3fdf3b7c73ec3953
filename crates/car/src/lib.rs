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

use hardpoint_characteristics::{Analyser, Position, RideModel};
use hardpoint_kinematics::{
    Corner, GeometryError, Mode, Point, PoseError, Side, Suspension, Vehicle,
};

/// Why a car cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CarError {
    /// A corner does not build.
    #[error("the {axle} corner: {error}")]
    Geometry {
        /// `"front"` or `"rear"`.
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

/// One axle: its corner and what the car needs of it.
#[derive(Clone, Debug)]
pub struct AxleModel {
    /// The corner file, with the car's vehicle values in its `[vehicle]` (see [`Car::new`]).
    pub suspension: Suspension,
    /// Its analyser (with the ride model when the file has an actuation or bar).
    pub analyser: Analyser,
    /// The side of the file's corner.
    pub side: Side,
    /// The reference contact patch of the file's corner, in the vehicle's ISO frame (mm).
    pub contact_patch: Point,
}

impl AxleModel {
    fn new(susp: &Suspension, axle: &'static str) -> Result<AxleModel, CarError> {
        let geometry = |error| CarError::Geometry { axle, error };
        let analyser = Analyser::new(susp).map_err(geometry)?;
        let side = susp.side().map_err(geometry)?;
        let contact_patch = to_vehicle(&analyser.corner().reference_pose().cp, side);
        Ok(AxleModel {
            suspension: susp.clone(),
            side,
            contact_patch,
            analyser,
        })
    }

    /// The corner solver.
    pub fn corner(&self) -> &Corner {
        self.analyser.corner()
    }

    /// The ride model, if the corner file has an actuation or bar.
    pub fn ride(&self) -> Option<&RideModel> {
        self.analyser.ride_model()
    }

    /// Track: the distance between the two reference contact patches (mm).
    pub fn track(&self) -> f64 {
        2.0 * self.contact_patch.y.abs()
    }
}

/// A corner file's reference contact patch in the vehicle's ISO frame (mm).
fn reference_contact_patch(susp: &Suspension, axle: &'static str) -> Result<Point, CarError> {
    let geometry = |error| CarError::Geometry { axle, error };
    let side = susp.side().map_err(geometry)?;
    let corner = susp.corner().map_err(geometry)?;
    Ok(to_vehicle(&corner.reference_pose().cp, side))
}

/// A car ready for analysis.
#[derive(Clone, Debug)]
pub struct Car {
    /// The car file.
    pub file: CarFile,
    /// The front axle.
    pub front: AxleModel,
    /// The rear axle.
    pub rear: AxleModel,
    /// Each axle's file corner at the reference `[front, rear]`.
    reference: [Position; 2],
}

impl Car {
    /// Builds both axles and checks that the corners fit the car: the front corner on the
    /// front axle and the rear on the rear, and each corner file's wheelbase within
    /// [`WHEELBASE_TOL`] of the one their contact patches give.
    ///
    /// The car's vehicle values then replace the corners' (for their anti-features and ride
    /// frequencies): the wheelbase from the contact patches, the car's CG height, each axle's
    /// share of the drive and the braking (`drive_bias`, `brake_bias` on the front, one minus
    /// them on the rear) and each corner's sprung mass (the axle's share of the sprung mass, as
    /// in [`Car::roll_balance`], halved).
    pub fn new(file: CarFile) -> Result<Car, CarError> {
        let front_cp = reference_contact_patch(&file.front, "front")?;
        let rear_cp = reference_contact_patch(&file.rear, "rear")?;
        use hardpoint_kinematics::Axle;
        if file.front.axle != Axle::Front || file.rear.axle != Axle::Rear {
            return Err(CarError::Inconsistent(format!(
                "the front corner file says axle = \"{}\" and the rear one axle = \"{}\"",
                file.front.axle, file.rear.axle
            )));
        }
        let l = front_cp.x - rear_cp.x;
        if l.is_nan() || l <= 0.0 {
            return Err(CarError::Inconsistent(format!(
                "the front contact patch is {:.1} mm behind the rear one: front and rear corners swapped?",
                -l
            )));
        }
        for (axle, s) in [("front", &file.front), ("rear", &file.rear)] {
            if (s.vehicle.wheelbase - l).abs() > WHEELBASE_TOL {
                return Err(CarError::Inconsistent(format!(
                    "the {axle} corner file's vehicle.wheelbase is {} mm, but the contact patches are {l:.3} mm apart",
                    s.vehicle.wheelbase
                )));
            }
        }
        let v = &file.vehicle;
        let unsprung = |s: &Suspension| 2.0 * s.vehicle.unsprung_mass.unwrap_or(0.0);
        let sprung = v.mass - unsprung(&file.front) - unsprung(&file.rear);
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
        let front = AxleModel::new(&with_car(&file.front, |x| x), "front")?;
        let rear = AxleModel::new(&with_car(&file.rear, |x| 1.0 - x), "rear")?;
        let at_rest = |axle: &AxleModel, [left, right]: [&'static str; 2]| {
            let s = axle.suspension.analysis;
            let name = if axle.side == Side::Left { left } else { right };
            axle.analyser
                .position(0.0, 0.0, Mode::Roll, s.travel_at)
                .map_err(|error| CarError::Wheel { wheel: name, error })
        };
        let reference = [
            at_rest(&front, ["FL", "FR"])?,
            at_rest(&rear, ["RL", "RR"])?,
        ];
        Ok(Car {
            file,
            front,
            rear,
            reference,
        })
    }

    /// Each axle's file corner at the reference, `[front, rear]`.
    pub fn reference(&self) -> &[Position; 2] {
        &self.reference
    }

    /// The height of the reference roll axis under the CG (mm); `None` with a roll centre
    /// at infinity.
    pub fn reference_axis_height(&self) -> Option<f64> {
        self.axis_at_cg(
            self.reference
                .each_ref()
                .map(|p| p.characteristics.roll_centre_height),
        )
    }

    /// Wheelbase: the longitudinal distance between the front and rear reference contact
    /// patches (mm).
    pub fn wheelbase(&self) -> f64 {
        self.front.contact_patch.x - self.rear.contact_patch.x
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
