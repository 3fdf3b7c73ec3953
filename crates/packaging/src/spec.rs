//! The `[packaging]` section of a suspension file: the grid, the rim, the joints' limits and
//! bolt directions, the keep-out volumes and the chassis-side planes. Every entry is optional.
//!
//! ```toml
//! [packaging]
//! travel = 30.0            # grid travel −30 … +30 mm, measured as [analysis] travel_at says
//!                          # (default: [analysis] travel)
//! rack = 20.0              # grid rack −20 … +20 mm (default 20)
//! grid = [9, 5]            # points in travel × rack (default 9 × 5)
//! rim_radius = 115.0       # inner radius of the rim, mm (default: [wheel] rim_radius;
//!                          # neither: no rim check)
//! rim_width = 180.0        # mm (default: [wheel] width, else 180)
//! rim_offset = 0.0         # the rim's mid-plane from the wheel centre, mm outboard
//! rim_clearance = 5.0      # least room to the rim, mm (default 5)
//! link_clearance = 5.0     # least distance between tubes, mm (default 5)
//! damper_diameter = 50.0   # the spring-damper's outer diameter, mm (default 50)
//! rod_end_limit = 12.0     # misalignment limit of rod ends, deg (default 12)
//! spherical_limit = 10.0   # misalignment limit of spherical bearings, deg (default 10)
//!
//! [packaging.joints.TR1]   # any joint: LCA3 UCA3 TR1 TR2 PR1 PR2 DM1 DM2 AR1 AR2
//! bolt = [0.0, 0.0, 1.0]   # bolt direction at the reference, in the file's frame
//! limit = 15.0             # deg
//! housing_radius = 12.0    # mm, for the rim and keep-out checks
//!
//! [[packaging.keep_out]]   # a volume fixed to the body (points in the file's frame)
//! name = "foot well"
//! box = { min = [-2300.0, -200.0, -400.0], max = [-2200.0, 200.0, -300.0] }
//! # or plane = { point = [...], normal = [...] }   (the normal points into the volume)
//! # or cylinder = { a = [...], b = [...], radius = 20.0 }
//! limit = 0.0              # largest intrusion, mm (default 0)
//!
//! [[packaging.chassis_side]]   # points that must stay on the chassis side of a plane
//! name = "inboard pickups"
//! point = [0.0, -440.0, 0.0]
//! normal = [0.0, -1.0, 0.0]    # points away from the chassis (file's frame)
//! points = ["LCA1", "LCA2", "UCA1", "UCA2", "TR1"]
//! ```

use crate::distance::Shape;
use hardpoint_kinematics::{AxisSigns, Point, Suspension};
use serde::Deserialize;
use std::collections::BTreeMap;

/// Default grid rack range (± mm): the thesis's roll+steer grid and the GUI's steer range.
pub const DEFAULT_RACK: f64 = 20.0;
/// Default grid size, travel × rack.
pub const DEFAULT_GRID: [usize; 2] = [9, 5];
/// Most grid points along one axis.
pub const MAX_GRID: usize = 1001;
/// Default rim width (mm) when neither `[packaging]` nor `[wheel]` gives one: a 7" FS rim.
pub const DEFAULT_RIM_WIDTH: f64 = 180.0;
/// Default least room to the rim (mm).
pub const DEFAULT_RIM_CLEARANCE: f64 = 5.0;
/// Default least distance between two tubes (mm).
pub const DEFAULT_LINK_CLEARANCE: f64 = 5.0;
/// Default outer diameter of the spring-damper (mm): a coil-over's spring.
pub const DEFAULT_DAMPER_DIAMETER: f64 = 50.0;
/// Default misalignment limit of a rod end (deg).
pub const DEFAULT_ROD_END_LIMIT: f64 = 12.0;
/// Default misalignment limit of a spherical bearing (deg).
pub const DEFAULT_SPHERICAL_LIMIT: f64 = 10.0;
/// Default housing radius of a spherical bearing in the upright (mm).
pub const DEFAULT_SPHERICAL_HOUSING: f64 = 15.0;
/// Default housing (head) radius of a rod end (mm).
pub const DEFAULT_ROD_END_HOUSING: f64 = 12.0;

/// A `[packaging]` entry that cannot be used: the key and what is wrong.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct SpecError {
    /// The key (`packaging.keep_out[0].box`, `packaging.joints.TR1.bolt` …).
    pub key: String,
    /// What is wrong.
    pub message: String,
}

fn err(key: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError {
        key: key.into(),
        message: message.into(),
    }
}

/// The grid of poses: `n_travel` travels evenly from −`travel` to +`travel` and `n_rack`
/// rack displacements evenly from −`rack` to +`rack` (a single point is 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Travel range (± mm, measured as the file's `travel_at` says).
    pub travel: f64,
    /// Rack range (± mm, positive towards the vehicle's right).
    pub rack: f64,
    /// Points along the travel.
    pub n_travel: usize,
    /// Points along the rack.
    pub n_rack: usize,
}

impl Grid {
    /// The travels of the grid (mm).
    pub fn travels(&self) -> impl Iterator<Item = f64> + '_ {
        spread(self.travel, self.n_travel)
    }

    /// The rack displacements of the grid (mm).
    pub fn racks(&self) -> impl Iterator<Item = f64> + '_ {
        spread(self.rack, self.n_rack)
    }

    /// An error when a range is negative or not finite or a count is 0 or above [`MAX_GRID`].
    pub fn check(&self) -> Result<(), SpecError> {
        for (key, x) in [("travel", self.travel), ("rack", self.rack)] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(err(
                    format!("packaging.{key}"),
                    format!("must be a finite number ≥ 0 mm, got {x}"),
                ));
            }
        }
        for n in [self.n_travel, self.n_rack] {
            if !(1..=MAX_GRID).contains(&n) {
                return Err(err(
                    "packaging.grid",
                    format!("each count must be between 1 and {MAX_GRID}, got {n}"),
                ));
            }
        }
        Ok(())
    }
}

fn spread(half: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| {
        if n == 1 {
            0.0
        } else {
            -half + 2.0 * half * i as f64 / (n - 1) as f64
        }
    })
}

/// A joint's settings (all optional; the defaults are in [`crate::layout`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct JointSpec {
    /// Bolt direction at the reference (corner frame, unit).
    pub bolt: Option<Point>,
    /// Misalignment limit (deg).
    pub limit: Option<f64>,
    /// Housing radius (mm).
    pub housing_radius: Option<f64>,
}

/// A keep-out volume.
#[derive(Clone, Debug, PartialEq)]
pub struct KeepOut {
    /// Its name.
    pub name: String,
    /// The volume (corner frame).
    pub shape: Shape,
    /// Largest intrusion allowed (mm).
    pub limit: f64,
}

/// Points that must stay on the chassis side of a plane.
#[derive(Clone, Debug, PartialEq)]
pub struct ChassisSide {
    /// Its name.
    pub name: String,
    /// A point of the plane (corner frame).
    pub point: Point,
    /// Unit normal pointing away from the chassis (corner frame).
    pub normal: Point,
    /// The names of the points (hardpoints and actuation points).
    pub points: Vec<String>,
}

/// The `[packaging]` section with its defaults filled in, in the corner frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// The grid of poses.
    pub grid: Grid,
    /// Inner radius of the rim (mm), if known.
    pub rim_radius: Option<f64>,
    /// Width of the rim (mm).
    pub rim_width: f64,
    /// The rim's mid-plane from the wheel centre (mm, outboard).
    pub rim_offset: f64,
    /// Least room to the rim (mm).
    pub rim_clearance: f64,
    /// Least distance between tubes (mm).
    pub link_clearance: f64,
    /// The spring-damper's outer diameter (mm).
    pub damper_diameter: f64,
    /// Misalignment limit of rod ends (deg).
    pub rod_end_limit: f64,
    /// Misalignment limit of spherical bearings (deg).
    pub spherical_limit: f64,
    /// Per-joint settings by joint name.
    pub joints: BTreeMap<String, JointSpec>,
    /// The keep-out volumes.
    pub keep_out: Vec<KeepOut>,
    /// The chassis-side planes.
    pub chassis_side: Vec<ChassisSide>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawSpec {
    travel: Option<f64>,
    rack: Option<f64>,
    grid: Option<[usize; 2]>,
    rim_radius: Option<f64>,
    rim_width: Option<f64>,
    rim_offset: Option<f64>,
    rim_clearance: Option<f64>,
    link_clearance: Option<f64>,
    damper_diameter: Option<f64>,
    rod_end_limit: Option<f64>,
    spherical_limit: Option<f64>,
    #[serde(default)]
    joints: BTreeMap<String, RawJoint>,
    #[serde(default)]
    keep_out: Vec<RawKeepOut>,
    #[serde(default)]
    chassis_side: Vec<RawChassisSide>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawJoint {
    bolt: Option<[f64; 3]>,
    limit: Option<f64>,
    housing_radius: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawKeepOut {
    name: String,
    #[serde(rename = "box")]
    cuboid: Option<RawBox>,
    plane: Option<RawPlane>,
    cylinder: Option<RawCylinder>,
    limit: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBox {
    min: [f64; 3],
    max: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPlane {
    point: [f64; 3],
    normal: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCylinder {
    a: [f64; 3],
    b: [f64; 3],
    radius: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawChassisSide {
    name: String,
    point: [f64; 3],
    normal: [f64; 3],
    points: Vec<String>,
}

/// The joints a `[packaging.joints]` entry may name.
pub const JOINT_NAMES: [&str; 10] = [
    "LCA3", "UCA3", "TR1", "TR2", "PR1", "PR2", "DM1", "DM2", "AR1", "AR2",
];

impl Spec {
    /// The `[packaging]` section of `susp` (kept in [`Suspension::load_tables`]) with the
    /// defaults filled in and every point and direction mapped to the corner frame.
    pub fn of(susp: &Suspension, signs: &AxisSigns) -> Result<Spec, SpecError> {
        let raw: RawSpec = match susp.load_tables.get("packaging") {
            None => RawSpec::default(),
            Some(v) => v
                .clone()
                .try_into()
                .map_err(|e: toml::de::Error| err("packaging", e.message().trim()))?,
        };
        let number = |key: &str, x: Option<f64>, default: f64, positive: bool| {
            let x = x.unwrap_or(default);
            let ok = x.is_finite() && if positive { x > 0.0 } else { x.abs() < 1e6 };
            if ok {
                Ok(x)
            } else {
                let want = if positive { "> 0" } else { "finite" };
                Err(err(
                    format!("packaging.{key}"),
                    format!("must be a number {want}, got {x}"),
                ))
            }
        };
        let [n_travel, n_rack] = raw.grid.unwrap_or(DEFAULT_GRID);
        let grid = Grid {
            travel: raw.travel.unwrap_or(susp.analysis.travel),
            rack: raw.rack.unwrap_or(DEFAULT_RACK),
            n_travel,
            n_rack,
        };
        grid.check()?;
        let rim_radius = match raw.rim_radius.or(susp.wheel.rim_radius) {
            Some(r) => Some(number("rim_radius", Some(r), 0.0, true)?),
            None => None,
        };
        let point = |key: &str, p: [f64; 3]| -> Result<Point, SpecError> {
            if p.iter().all(|c| c.is_finite() && c.abs() <= 1e6) {
                Ok(signs.apply(&Point::from(p)))
            } else {
                Err(err(key, "coordinates must be finite and within ±1e6 mm"))
            }
        };
        let direction = |key: &str, d: [f64; 3]| -> Result<Point, SpecError> {
            let d = point(key, d)?;
            let n = d.norm();
            if n > 1e-9 {
                Ok(d / n)
            } else {
                Err(err(key, "must be a direction: not all zero"))
            }
        };
        let mut joints = BTreeMap::new();
        for (name, j) in raw.joints {
            let key = format!("packaging.joints.{name}");
            let name = name.to_ascii_uppercase();
            if !JOINT_NAMES.contains(&name.as_str()) {
                return Err(err(
                    key,
                    format!("unknown joint; known: {}", JOINT_NAMES.join(", ")),
                ));
            }
            let spec = JointSpec {
                bolt: j
                    .bolt
                    .map(|b| direction(&format!("{key}.bolt"), b))
                    .transpose()?,
                limit: j
                    .limit
                    .map(|x| number(&format!("joints.{name}.limit"), Some(x), 0.0, true))
                    .transpose()?,
                housing_radius: j
                    .housing_radius
                    .map(|x| number(&format!("joints.{name}.housing_radius"), Some(x), 0.0, true))
                    .transpose()?,
            };
            joints.insert(name, spec);
        }
        let mut keep_out = vec![];
        for (i, k) in raw.keep_out.into_iter().enumerate() {
            let key = format!("packaging.keep_out[{i}]");
            let shape = match (k.cuboid, k.plane, k.cylinder) {
                (Some(b), None, None) => {
                    if (0..3).any(|i| b.min[i] >= b.max[i]) {
                        return Err(err(
                            format!("{key}.box"),
                            "max must exceed min in every coordinate",
                        ));
                    }
                    let (a, c) = (point(&key, b.min)?, point(&key, b.max)?);
                    // The sign flips of the frame map may swap min and max.
                    Shape::Box {
                        min: a.inf(&c),
                        max: a.sup(&c),
                    }
                }
                (None, Some(p), None) => Shape::Plane {
                    point: point(&format!("{key}.plane.point"), p.point)?,
                    normal: direction(&format!("{key}.plane.normal"), p.normal)?,
                },
                (None, None, Some(c)) => {
                    let (a, b) = (point(&key, c.a)?, point(&key, c.b)?);
                    if (b - a).norm() < 1e-6 {
                        return Err(err(
                            format!("{key}.cylinder"),
                            "a and b must be distinct: the axis has no direction",
                        ));
                    }
                    let radius = number(
                        &format!("keep_out[{i}].cylinder.radius"),
                        Some(c.radius),
                        0.0,
                        true,
                    )?;
                    Shape::Cylinder { a, b, radius }
                }
                _ => {
                    return Err(err(key, "give exactly one of box, plane and cylinder"));
                }
            };
            keep_out.push(KeepOut {
                name: k.name,
                shape,
                limit: number(&format!("keep_out[{i}].limit"), k.limit, 0.0, false)?,
            });
        }
        let mut chassis_side = vec![];
        for (i, c) in raw.chassis_side.into_iter().enumerate() {
            let key = format!("packaging.chassis_side[{i}]");
            if c.points.is_empty() {
                return Err(err(format!("{key}.points"), "name at least one point"));
            }
            chassis_side.push(ChassisSide {
                name: c.name,
                point: point(&format!("{key}.point"), c.point)?,
                normal: direction(&format!("{key}.normal"), c.normal)?,
                points: c.points.iter().map(|p| p.to_ascii_uppercase()).collect(),
            });
        }
        Ok(Spec {
            grid,
            rim_radius,
            rim_width: number(
                "rim_width",
                raw.rim_width.or(susp.wheel.width),
                DEFAULT_RIM_WIDTH,
                true,
            )?,
            rim_offset: number("rim_offset", raw.rim_offset, 0.0, false)?,
            rim_clearance: number(
                "rim_clearance",
                raw.rim_clearance,
                DEFAULT_RIM_CLEARANCE,
                false,
            )?,
            link_clearance: number(
                "link_clearance",
                raw.link_clearance,
                DEFAULT_LINK_CLEARANCE,
                false,
            )?,
            damper_diameter: number(
                "damper_diameter",
                raw.damper_diameter,
                DEFAULT_DAMPER_DIAMETER,
                true,
            )?,
            rod_end_limit: number(
                "rod_end_limit",
                raw.rod_end_limit,
                DEFAULT_ROD_END_LIMIT,
                true,
            )?,
            spherical_limit: number(
                "spherical_limit",
                raw.spherical_limit,
                DEFAULT_SPHERICAL_LIMIT,
                true,
            )?,
            joints,
            keep_out,
            chassis_side,
        })
    }
}
