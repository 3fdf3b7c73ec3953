//! Load cases: a force (and moment) from the ground on the tyre at the contact patch, at a
//! pose of the corner.
//!
//! ```toml
//! [[load_case]]
//! name = "bump 3 g"
//! fz_g = 3.0        # or fx, fy, fz in N (file frame); fx_g, fy_g, fz_g in g of the corner's
//!                   # static load (corner frame: x forward, y outboard, z up)
//! travel = 25.0     # optional pose (default: the reference); steer likewise (mm of rack)
//! # roll = 2.0      # or, instead of travel, the body roll angle (deg) of a roll-mode pose
//! # mx, my, mz: optional moment at the contact patch (N·m, file frame)
//! ```
//!
//! A case with `roll` is at the roll-mode pose of that body roll angle (the opposite wheel at
//! the opposite travel, [`hardpoint_kinematics::Corner::solve_roll`]) whatever the file's
//! `[analysis] mode`: positive rolls the body towards this wheel, which is then in bump (the
//! outer wheel of a turn). Its travel is found from the angle, so `travel` and `roll` are not
//! given together.
//!
//! Components in g are in the corner frame so that a case means the same on either side of
//! the car and in every file frame: `fz_g = 3` pushes the tyre up, `fy_g = -1.5` pushes it
//! towards the vehicle centreline (the outer wheel in a turn), `fx_g = -1.5` rearward
//! (braking). Components in N are in the file's frame, as its points are.

use hardpoint_kinematics::{Point, Suspension};
use serde::Deserialize;
use std::fmt;

/// Standard gravity (m/s²), for loads in g.
pub const G: f64 = 9.806_65;

/// A force at the contact patch at one pose, in the corner frame (x forward, y outboard, z up;
/// N and N·mm).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadCase {
    /// The case's name.
    pub name: String,
    /// Force from the ground on the tyre (N, corner frame).
    pub force: Point,
    /// Moment about the contact patch (N·mm, corner frame).
    pub moment: Point,
    /// Wheel-centre or LCA3 travel of the pose (mm, as the file's `travel_at` says); with
    /// [`LoadCase::roll`] set it is not read (the travel follows from the roll angle).
    pub travel: f64,
    /// Rack displacement of the pose (mm, positive towards the vehicle's right).
    pub steer: f64,
    /// Body roll angle of a roll-mode pose (deg, positive = body rolled towards this wheel),
    /// or `None` for the pose at [`LoadCase::travel`] in the file's mode.
    pub roll: Option<f64>,
}

/// A load case or `[members]` entry that cannot be used: the key and what is wrong.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct CaseError {
    /// The key (`load_case[2].fz_g`, `members.tie_rod.wall` …).
    pub key: String,
    /// What is wrong.
    pub message: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    name: String,
    fx: Option<f64>,
    fy: Option<f64>,
    fz: Option<f64>,
    fx_g: Option<f64>,
    fy_g: Option<f64>,
    fz_g: Option<f64>,
    mx: Option<f64>,
    my: Option<f64>,
    mz: Option<f64>,
    travel: Option<f64>,
    steer: Option<f64>,
    roll: Option<f64>,
}

/// The corner's static vertical load (N): sprung plus unsprung mass times g, or `None` when
/// the file gives no `[vehicle] sprung_mass`.
pub fn static_load(susp: &Suspension) -> Option<f64> {
    let v = &susp.vehicle;
    v.sprung_mass
        .map(|m| (m + v.unsprung_mass.unwrap_or(0.0)) * G)
}

impl fmt::Display for LoadCase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.name)
    }
}

/// The file's `[[load_case]]` entries, or the FS defaults ([`default_cases`]) when it has none.
pub fn cases(susp: &Suspension) -> Result<Vec<LoadCase>, CaseError> {
    let Some(list) = susp.load_tables.get("load_case") else {
        return default_cases(susp);
    };
    let Some(list) = list.as_array() else {
        return Err(CaseError {
            key: "load_case".into(),
            message: "expected [[load_case]] tables".into(),
        });
    };
    let signs = susp.signs().map_err(|e| CaseError {
        key: "hardpoints".into(),
        message: e.to_string(),
    })?;
    list.iter()
        .enumerate()
        .map(|(i, v)| {
            let key = |k: &str| format!("load_case[{}]{k}", i + 1);
            let raw: RawCase = v.clone().try_into().map_err(|e: toml::de::Error| CaseError {
                key: key(""),
                message: e.message().trim().to_string(),
            })?;
            let pick = |n: Option<f64>, g: Option<f64>, name: &str| -> Result<Option<f64>, CaseError> {
                match (n, g) {
                    (Some(_), Some(_)) => Err(CaseError {
                        key: key(&format!(".{name}_g")),
                        message: format!("give {name} (N) or {name}_g (g), not both"),
                    }),
                    (n, g) => Ok(n.or(g)),
                }
            };
            for (name, x) in [
                ("fx", raw.fx),
                ("fy", raw.fy),
                ("fz", raw.fz),
                ("fx_g", raw.fx_g),
                ("fy_g", raw.fy_g),
                ("fz_g", raw.fz_g),
                ("mx", raw.mx),
                ("my", raw.my),
                ("mz", raw.mz),
                ("travel", raw.travel),
                ("steer", raw.steer),
                ("roll", raw.roll),
            ] {
                if let Some(x) = x
                    && !x.is_finite()
                {
                    return Err(CaseError {
                        key: key(&format!(".{name}")),
                        message: format!("must be a finite number, got {x}"),
                    });
                }
            }
            pick(raw.fx, raw.fx_g, "fx")?;
            pick(raw.fy, raw.fy_g, "fy")?;
            pick(raw.fz, raw.fz_g, "fz")?;
            if raw.travel.is_some() && raw.roll.is_some() {
                return Err(CaseError {
                    key: key(".roll"),
                    message: "give travel or roll, not both: a roll-mode pose's travel follows from its roll angle".into(),
                });
            }
            let n = Point::new(
                raw.fx.unwrap_or(0.0),
                raw.fy.unwrap_or(0.0),
                raw.fz.unwrap_or(0.0),
            );
            let in_g = Point::new(
                raw.fx_g.unwrap_or(0.0),
                raw.fy_g.unwrap_or(0.0),
                raw.fz_g.unwrap_or(0.0),
            );
            let w = if in_g == Point::zeros() {
                0.0
            } else {
                static_load(susp).ok_or_else(|| CaseError {
                    key: key(""),
                    message: "loads in g need the corner's static load: give [vehicle] sprung_mass (and unsprung_mass)".into(),
                })?
            };
            // N·m to N·mm; N components and moments from the file frame to the corner frame.
            let m = Point::new(
                raw.mx.unwrap_or(0.0),
                raw.my.unwrap_or(0.0),
                raw.mz.unwrap_or(0.0),
            ) * 1000.0;
            Ok(LoadCase {
                name: raw.name,
                force: signs.apply(&n) + in_g * w,
                moment: signs.apply_axial(&m),
                travel: raw.travel.unwrap_or(0.0),
                steer: raw.steer.unwrap_or(0.0),
                roll: raw.roll,
            })
        })
        .collect()
}

/// The FS load cases used when a file gives none, in g of the corner's static load (corner
/// frame), at the reference pose: bump 3 g; cornering 1.5 g lateral with 1 g vertical, towards
/// and away from the centreline; braking 1.5 g rearward with 1 g; acceleration 1 g forward
/// with 1 g (only on a driven axle); braking in a turn 1 g rearward, 1 g inboard, 1 g
/// vertical; a kerb strike 2 g inboard with 2 g vertical.
pub fn default_cases(susp: &Suspension) -> Result<Vec<LoadCase>, CaseError> {
    let w = static_load(susp).ok_or_else(|| CaseError {
        key: "vehicle.sprung_mass".into(),
        message: "the default load cases are in g of the corner's static load: give [vehicle] sprung_mass (and unsprung_mass), or [[load_case]] entries in N".into(),
    })?;
    Ok(default_cases_g(susp)
        .into_iter()
        .map(|(name, g)| LoadCase {
            name: name.into(),
            force: Point::from(g) * w,
            moment: Point::zeros(),
            travel: 0.0,
            steer: 0.0,
            roll: None,
        })
        .collect())
}

/// The names and forces of [`default_cases`], in g of the corner's static load (corner
/// frame, as `fx_g`, `fy_g`, `fz_g` of a `[[load_case]]`), all at the reference pose.
pub fn default_cases_g(susp: &Suspension) -> Vec<(&'static str, [f64; 3])> {
    let mut list = vec![
        ("bump 3 g", [0.0, 0.0, 3.0]),
        ("cornering 1.5 g, outer wheel", [0.0, -1.5, 1.0]),
        ("cornering 1.5 g, inner wheel", [0.0, 1.5, 1.0]),
        ("braking 1.5 g", [-1.5, 0.0, 1.0]),
    ];
    if susp.vehicle.drive_bias > 0.0 {
        list.push(("acceleration 1 g", [1.0, 0.0, 1.0]));
    }
    list.push(("braking 1 g in a 1 g turn, outer wheel", [-1.0, -1.0, 1.0]));
    list.push(("kerb strike", [0.0, -2.0, 2.0]));
    list
}
