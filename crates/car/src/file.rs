//! The car file: two corner files and the car's own parameters.
//!
//! ```toml
//! name = "VulpesR"
//! frame = "sae"             # optional: the frame of the car's reported points (default iso)
//! front = "front.toml"      # a corner file (either side: the other is its mirror image),
//!                           # or front_left and front_right (see below)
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
//!
//! ## An asymmetric car
//! An axle whose two corners are not mirror images names both instead of the one file:
//! ```toml
//! front_left = "front-left.toml"    # a left corner file (its WCN on the vehicle's left)
//! front_right = "front-right.toml"  # a right corner file (its WCN on the vehicle's right)
//! rear = "rear.toml"                # the rear axle symmetric
//! ```
//! Each side's file gives its corner on its own side, in its own frame (any of sae, iso,
//! lotus, as every corner file): the file named by `front_right` must be a right corner and
//! the one named by `front_left` a left corner. An axle takes either its one key (`front`,
//! `rear`) or both side keys, never a mix; a side key alone is an error naming the missing
//! one. The two contact patches of an axle must lie within 0.5 mm of each other
//! longitudinally and vertically (an error names both values); their lateral positions may
//! differ (each side's half track is its own).
//! The car's `cg_height` and biases override the corners' for their anti-features.
//! Each corner file gives its points in its own frame; the car's `frame` is the frame the car's
//! moved points are reported in (the vehicle frame: the corner files' origin, axes as the
//! frame says).

use hardpoint_kinematics::{FileError, Frame, Side, Suspension};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Largest disagreement (mm) between a corner file's wheelbase and the car's.
pub const WHEELBASE_TOL: f64 = 0.5;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCar {
    name: Option<String>,
    frame: Option<Frame>,
    front: Option<PathBuf>,
    front_left: Option<PathBuf>,
    front_right: Option<PathBuf>,
    rear: Option<PathBuf>,
    rear_left: Option<PathBuf>,
    rear_right: Option<PathBuf>,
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

/// A car read from a car file: its front and rear corners and its parameters.
///
/// An axle is symmetric (one corner file of either side, the other wheel its mirror image:
/// `front_right`/`rear_right` is `None`) or asymmetric (a left and a right corner file, each
/// on its own side in its own frame).
#[derive(Clone, Debug, PartialEq)]
pub struct CarFile {
    /// Display name.
    pub name: Option<String>,
    /// The frame the car's moved points are reported in (`frame`, default ISO 8855).
    pub frame: Frame,
    /// The front corner: a symmetric axle's one corner file (`front`, either side), an
    /// asymmetric axle's left one (`front_left`).
    pub front: Suspension,
    /// An asymmetric front axle's right corner file (`front_right`); `None`: the front wheels
    /// are mirror images of [`CarFile::front`].
    pub front_right: Option<Suspension>,
    /// The rear corner: a symmetric axle's one corner file (`rear`, either side), an
    /// asymmetric axle's left one (`rear_left`).
    pub rear: Suspension,
    /// An asymmetric rear axle's right corner file (`rear_right`); `None`: the rear wheels are
    /// mirror images of [`CarFile::rear`].
    pub rear_right: Option<Suspension>,
    /// The car's parameters.
    pub vehicle: CarVehicle,
    /// Rack travel towards the vehicle's right per steering-wheel turn (mm/rev).
    pub rack_ratio: f64,
}

/// Whether a TOML text is a car file (it names a front corner file: `front`, `front_left` or
/// `front_right`).
pub fn is_car_file(text: &str) -> bool {
    text.lines().any(|l| {
        l.trim_start().strip_prefix("front").is_some_and(|rest| {
            let rest = rest
                .strip_prefix("_left")
                .or_else(|| rest.strip_prefix("_right"))
                .unwrap_or(rest);
            rest.trim_start().starts_with('=')
        })
    })
}

impl CarFile {
    /// Whether both axles are symmetric (each one corner file, the other wheel its mirror
    /// image).
    pub fn is_symmetric(&self) -> bool {
        self.front_right.is_none() && self.rear_right.is_none()
    }

    /// The corner file of wheel `i` (`[FL, FR, RL, RR]`, as [`WHEELS`](crate::WHEELS)): the
    /// axle's one file for both wheels of a symmetric axle.
    ///
    /// # Panics
    /// If `i` is 4 or more.
    pub fn wheel_file(&self, i: usize) -> &Suspension {
        match i {
            0 => &self.front,
            1 => self.front_right.as_ref().unwrap_or(&self.front),
            2 => &self.rear,
            3 => self.rear_right.as_ref().unwrap_or(&self.rear),
            _ => panic!("wheel index {i} out of 0..4"),
        }
    }
}

/// The corner files one axle names: the one key or both side keys.
enum AxleKeys {
    Symmetric(PathBuf),
    Sides(PathBuf, PathBuf),
}

/// An axle's keys (`axle` is `front` or `rear`), or the error naming them.
fn axle_keys(
    axle: &str,
    one: Option<PathBuf>,
    left: Option<PathBuf>,
    right: Option<PathBuf>,
) -> Result<AxleKeys, (String, String)> {
    let (l, r) = (format!("{axle}_left"), format!("{axle}_right"));
    match (one, left, right) {
        (Some(p), None, None) => Ok(AxleKeys::Symmetric(p)),
        (None, Some(a), Some(b)) => Ok(AxleKeys::Sides(a, b)),
        (Some(_), left, _) => {
            let given = if left.is_some() { &l } else { &r };
            Err((
                axle.to_string(),
                format!(
                    "`{axle}` and `{given}` together: name either `{axle}` (one corner file, the other side its mirror image) or both `{l}` and `{r}`, not a mix"
                ),
            ))
        }
        (None, Some(_), None) => Err((
            r.clone(),
            format!(
                "`{r}` is missing: an axle that names `{l}` names `{r}` too (or `{axle}` alone for a symmetric axle)"
            ),
        )),
        (None, None, Some(_)) => Err((
            l.clone(),
            format!(
                "`{l}` is missing: an axle that names `{r}` names `{l}` too (or `{axle}` alone for a symmetric axle)"
            ),
        )),
        (None, None, None) => Err((
            axle.to_string(),
            format!("missing: name the {axle} corner file with `{axle}` (or both `{l}` and `{r}`)"),
        )),
    }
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
        // A side key's file must be a corner on that side.
        let sided = |p: &Path, key: &str, side: Side| -> Result<Suspension, FileError> {
            let s = corner(p, key)?;
            match s.side() {
                Ok(got) if got == side => Ok(s),
                Ok(got) => Err(err(
                    key,
                    format!(
                        "{} is a {got} corner (its WCN on the vehicle's {got}); `{key}` names a {side} corner file",
                        dir.join(p).display()
                    ),
                )),
                Err(e) => Err(err(key, format!("{}: {e}", dir.join(p).display()))),
            }
        };
        let axle = |name: &str, one, left, right| -> Result<_, FileError> {
            match axle_keys(name, one, left, right).map_err(|(k, m)| err(&k, m))? {
                AxleKeys::Symmetric(p) => Ok((corner(&p, name)?, None)),
                AxleKeys::Sides(l, r) => Ok((
                    sided(&l, &format!("{name}_left"), Side::Left)?,
                    Some(sided(&r, &format!("{name}_right"), Side::Right)?),
                )),
            }
        };
        let (front, front_right) = axle("front", raw.front, raw.front_left, raw.front_right)?;
        let (rear, rear_right) = axle("rear", raw.rear, raw.rear_left, raw.rear_right)?;
        Ok(CarFile {
            name: raw.name,
            frame: raw.frame.unwrap_or(Frame::Iso),
            front,
            front_right,
            rear,
            rear_right,
            vehicle,
            rack_ratio: raw.steering.rack_ratio,
        })
    }
}
