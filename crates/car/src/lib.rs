//! # hardpoint-car
//!
//! A car from two corner files: the front axle steered through one rack, the rear following;
//! steering geometry at any steering-wheel angle ([`Car::steering`]: road-wheel angles,
//! Ackermann, steering ratio, turning radius, every corner characteristic of both front wheels)
//! and the roll balance of the two axles ([`Car::roll_balance`]: roll centres and roll axis,
//! roll stiffness from the springs and bars, roll gradient, lateral load transfer).
//!
//! ```
//! use hardpoint_car::{Car, CarFile};
//! let car = Car::new(CarFile::load("../../examples/vulpes-r/car.toml")?)?;
//! let left_turn = car.steering(90.0)?;
//! // Both front wheels turn left; the inner (left) one more with positive Ackermann.
//! assert!(left_turn.road_wheel_angle[0] > 0.0 && left_turn.road_wheel_angle[1] > 0.0);
//! let roll = car.roll_balance()?;
//! assert!(roll.roll_gradient.unwrap() > 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Frames: vehicle ISO 8855 (x forward, y left, z up) for the car-level quantities; each
//! wheel's characteristics are its corner's, in its corner frame, as the corner crates define
//! them. Wheels are indexed `[FL, FR]` (front) and `[RL, RR]` (rear).
#![warn(missing_docs)]

pub mod file;
pub mod roll;
pub mod steering;

pub use file::{CarFile, CarVehicle, WHEELBASE_TOL, is_car_file};
pub use roll::RollBalance;
pub use steering::Steering;

use hardpoint_characteristics::{Analyser, RideModel};
use hardpoint_kinematics::{Corner, GeometryError, Point, PoseError, Side, Suspension};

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
}

/// One axle: its corner (as in its file) and what the car needs of it.
#[derive(Clone, Debug)]
pub struct AxleModel {
    /// The corner file.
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
        let cp = susp.to_file_frame(&analyser.corner().reference_pose().cp);
        let s = susp.frame.iso_signs();
        Ok(AxleModel {
            suspension: susp.clone(),
            side,
            contact_patch: Point::new(cp.x * s[0], cp.y * s[1], cp.z * s[2]),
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

/// A car ready for analysis.
#[derive(Clone, Debug)]
pub struct Car {
    /// The car file.
    pub file: CarFile,
    /// The front axle.
    pub front: AxleModel,
    /// The rear axle.
    pub rear: AxleModel,
}

impl Car {
    /// Builds both axles and checks that the corners fit the car: the front corner on the
    /// front axle and the rear on the rear, and each corner file's wheelbase within
    /// [`WHEELBASE_TOL`] of the one their contact patches give.
    pub fn new(file: CarFile) -> Result<Car, CarError> {
        let front = AxleModel::new(&file.front, "front")?;
        let rear = AxleModel::new(&file.rear, "rear")?;
        use hardpoint_kinematics::Axle;
        if file.front.axle != Axle::Front || file.rear.axle != Axle::Rear {
            return Err(CarError::Inconsistent(format!(
                "the front corner file says axle = \"{}\" and the rear one axle = \"{}\"",
                file.front.axle, file.rear.axle
            )));
        }
        let car = Car { file, front, rear };
        let l = car.wheelbase();
        if l.is_nan() || l <= 0.0 {
            return Err(CarError::Inconsistent(format!(
                "the front contact patch is {:.1} mm behind the rear one: front and rear corners swapped?",
                -l
            )));
        }
        for (axle, s) in [("front", &car.file.front), ("rear", &car.file.rear)] {
            if (s.vehicle.wheelbase - l).abs() > WHEELBASE_TOL {
                return Err(CarError::Inconsistent(format!(
                    "the {axle} corner file's vehicle.wheelbase is {} mm, but the contact patches are {l:.3} mm apart",
                    s.vehicle.wheelbase
                )));
            }
        }
        Ok(car)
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
