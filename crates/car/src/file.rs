//! The car file: two corner files and the car's own parameters.
//!
//! ```toml
//! name = "VulpesR"
//! frame = "sae"             # optional: the frame of the car's reported points (default iso)
//! front = "front.toml"      # a corner file (either side: the other is its mirror image)
//! rear = "suspension.toml"
//!
//! [vehicle]
//! mass = 280.0              # kg, with driver
//! cg_height = 300.0         # mm above the ground
//! weight_front = 0.47       # static share on the front axle
//! drive_bias = 0.0          # share of drive torque on the front axle
//! brake_bias = 0.6          # share of braking on the front axle
//! unsprung_cg_height = 210.0  # optional, mm (default: each axle's wheel radius)
//!
//! [steering]
//! rack_ratio = 90.0         # rack travel towards the vehicle's right per steering-wheel
//!                           # turn, mm/rev (negative where a left turn moves the rack left)
//! ```
//! The wheelbase and the tracks follow from the corners' contact patches; a corner file whose
//! own `[vehicle] wheelbase` disagrees by more than 0.5 mm is an error naming both values.
//! The car's `cg_height` and biases override the corners' for their anti-features.
//! Each corner file gives its points in its own frame; the car's `frame` is the frame the car's
//! moved points are reported in (the vehicle frame: the corner files' origin, axes as the
//! frame says).

use hardpoint_kinematics::{FileError, Frame, Suspension};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Largest disagreement (mm) between a corner file's wheelbase and the car's.
pub const WHEELBASE_TOL: f64 = 0.5;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCar {
    name: Option<String>,
    frame: Option<Frame>,
    front: PathBuf,
    rear: PathBuf,
    vehicle: RawVehicle,
    steering: RawSteering,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVehicle {
    mass: f64,
    cg_height: f64,
    weight_front: f64,
    drive_bias: f64,
    brake_bias: f64,
    unsprung_cg_height: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSteering {
    rack_ratio: f64,
}

/// The car's own parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarVehicle {
    /// Total mass with driver (kg).
    pub mass: f64,
    /// Centre-of-gravity height above the ground (mm).
    pub cg_height: f64,
    /// Static share of the weight on the front axle, 0..1.
    pub weight_front: f64,
    /// Share of the drive torque on the front axle, 0..1.
    pub drive_bias: f64,
    /// Share of the braking on the front axle, 0..1.
    pub brake_bias: f64,
    /// Height of the unsprung masses' CG (mm); `None`: each axle's wheel radius.
    pub unsprung_cg_height: Option<f64>,
}

/// A car read from a car file: its front and rear corners (each the file's corner; the other
/// side is its mirror image) and its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct CarFile {
    /// Display name.
    pub name: Option<String>,
    /// The frame the car's moved points are reported in (`frame`, default ISO 8855).
    pub frame: Frame,
    /// The front corner.
    pub front: Suspension,
    /// The rear corner.
    pub rear: Suspension,
    /// The car's parameters.
    pub vehicle: CarVehicle,
    /// Rack travel towards the vehicle's right per steering-wheel turn (mm/rev).
    pub rack_ratio: f64,
}

/// Whether a TOML text is a car file (it names a `front` corner file).
pub fn is_car_file(text: &str) -> bool {
    text.lines().any(|l| {
        l.trim_start()
            .strip_prefix("front")
            .is_some_and(|rest| rest.trim_start().starts_with('='))
    })
}

impl CarFile {
    /// Reads a car file and the two corner files it names (relative to its folder).
    pub fn load(path: impl AsRef<Path>) -> Result<CarFile, FileError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = FileError::read(path)?;
        let raw: RawCar =
            toml::from_str(&text).map_err(|e| FileError::from_toml(&shown, &text, &e))?;
        let err = |key: &str, message: String| FileError {
            file: shown.clone(),
            location: None,
            key: Some(key.into()),
            message,
        };
        let v = &raw.vehicle;
        let positive = |key: &str, x: f64| {
            if x.is_finite() && x > 0.0 {
                Ok(x)
            } else {
                Err(err(key, format!("must be a positive number, got {x}")))
            }
        };
        let share = |key: &str, x: f64| {
            if (0.0..=1.0).contains(&x) {
                Ok(x)
            } else {
                Err(err(key, format!("must be between 0 and 1, got {x}")))
            }
        };
        let vehicle = CarVehicle {
            mass: positive("vehicle.mass", v.mass)?,
            cg_height: positive("vehicle.cg_height", v.cg_height)?,
            weight_front: share("vehicle.weight_front", v.weight_front)?,
            drive_bias: share("vehicle.drive_bias", v.drive_bias)?,
            brake_bias: share("vehicle.brake_bias", v.brake_bias)?,
            unsprung_cg_height: v
                .unsprung_cg_height
                .map(|h| positive("vehicle.unsprung_cg_height", h))
                .transpose()?,
        };
        if !(raw.steering.rack_ratio.is_finite() && raw.steering.rack_ratio != 0.0) {
            return Err(err(
                "steering.rack_ratio",
                format!("must be a non-zero number, got {}", raw.steering.rack_ratio),
            ));
        }
        let dir = path.parent().unwrap_or(Path::new("."));
        let corner = |p: &Path, which: &str| {
            Suspension::load(dir.join(p)).map_err(|e| FileError {
                message: format!("{} (the {which} corner named in {shown})", e.message),
                ..e
            })
        };
        Ok(CarFile {
            name: raw.name,
            frame: raw.frame.unwrap_or(Frame::Iso),
            front: corner(&raw.front, "front")?,
            rear: corner(&raw.rear, "rear")?,
            vehicle,
            rack_ratio: raw.steering.rack_ratio,
        })
    }
}
