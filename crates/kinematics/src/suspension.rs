//! The suspension file (TOML): general parameters and the ten hardpoints of one corner.
//!
//! ```toml
//! name = "VulpesR rear"
//! frame = "sae"          # "sae" | "iso" | "lotus"
//! axle = "rear"          # "front" | "rear"
//!
//! [wheel]
//! radius = 210.0         # mm, loaded radius
//! width = 180.0          # optional, mm
//! rim_radius = 115.0     # optional, mm
//!
//! [vehicle]
//! wheelbase = 1530.0
//! cg_height = 300.0
//! drive_bias = 1.0       # share of drive torque on this axle, 0..1
//! drive_inboard = true
//! brake_bias = 0.4
//! brake_inboard = false
//!
//! [hardpoints]           # mm, in `frame`, one corner
//! LCA1 = [-2038.67, -411.71, -132.32]
//! # … LCA2, LCA3, UCA1, UCA2, UCA3, TR1, TR2, WCN, SPN
//!
//! [analysis]             # optional
//! travel = 30.0
//! travel_at = "lca3"     # "wheel_centre" (default) | "lca3"
//! mode = "roll"          # "roll" (default) | "bump"
//! ```
//!
//! Optional tables read by other crates are kept as written in
//! [`Suspension::load_tables`]: `[[load_case]]` and `[members]` (`hardpoint-loads`),
//! `[packaging]` (`hardpoint-packaging`).

use crate::actuation::{Actuation, AntiRollBar, LayoutError, Linkage};
use crate::frame::{AxisSigns, Frame, Side};
use crate::hardpoints::{Hardpoint, Hardpoints, Point};
use crate::solver::{Corner, GeometryError, TravelAt};
use serde::{Deserialize, Serialize};
use std::fmt::{self, Write as _};
use std::ops::Range;
use std::path::Path;
use std::sync::Arc;
use toml::Spanned;

mod raw_actuation;

/// Largest length or coordinate magnitude (mm) a suspension file may give: 1 km, far beyond
/// any vehicle, and small enough that no product in the solver or the characteristics can
/// overflow to infinity (a file with a wheel radius of 1e200 mm loaded, and its
/// characteristics were NaN). The solver's own bound, re-exported.
pub use crate::solver::MAX_LENGTH;

/// Smallest rate (N/mm, Nm/deg) or mass (kg) a suspension file may give.
pub const MIN_RATE: f64 = 1e-6;

/// Largest rate (N/mm, Nm/deg) or mass (kg) a suspension file may give.
pub const MAX_RATE: f64 = 1e6;

/// Smallest length (mm) a suspension file may give (wheel radius, wheelbase, CG height …): a
/// CG height of 1e-300 mm made the anti-features infinite.
pub const MIN_LENGTH: f64 = 1e-6;

/// Front or rear axle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axle {
    /// Front axle (anti-dive under braking, anti-rise under drive).
    Front,
    /// Rear axle (anti-lift under braking, anti-squat under drive).
    Rear,
}

impl Axle {
    /// `"front"` or `"rear"`.
    pub const fn name(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }
}

impl fmt::Display for Axle {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How the opposite wheel of the axle moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Chassis roll: the opposite wheel is the mirror image at the opposite travel (thesis
    /// §2.2.1); the ground plane contains the vehicle's x axis and both contact patches.
    #[default]
    Roll,
    /// Heave: both wheels at the same travel; the ground is the body-horizontal plane through
    /// the contact patch.
    Bump,
}

impl Mode {
    /// `"roll"` or `"bump"`.
    pub const fn name(self) -> &'static str {
        match self {
            Mode::Roll => "roll",
            Mode::Bump => "bump",
        }
    }
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The wheel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheel {
    /// Loaded radius (mm).
    pub radius: f64,
    /// Tyre width (mm), for drawing and packaging.
    pub width: Option<f64>,
    /// Inner radius of the rim (mm): the room for the joints.
    pub rim_radius: Option<f64>,
    /// Vertical rate of the tyre (N/mm), for the ride rate.
    pub vertical_rate: Option<f64>,
}

/// Vehicle parameters used by the anti-features.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    /// Wheelbase (mm).
    pub wheelbase: f64,
    /// Centre-of-gravity height above the ground (mm).
    pub cg_height: f64,
    /// Share of the drive torque on this axle, 0..1.
    pub drive_bias: f64,
    /// Drive torque reacted by the chassis (driveshafts) rather than the upright (hub motors).
    pub drive_inboard: bool,
    /// Share of the brake torque on this axle, 0..1.
    pub brake_bias: f64,
    /// Brakes mounted on the chassis rather than on the upright.
    pub brake_inboard: bool,
    /// Sprung mass carried by this corner (kg), for the ride frequency.
    pub sprung_mass: Option<f64>,
    /// Unsprung mass of this corner (kg), for the wheel-hop frequency.
    pub unsprung_mass: Option<f64>,
}

/// Default analysis settings for commands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analysis {
    /// The down/up positions are −travel / +travel (mm).
    pub travel: f64,
    /// What travel measures.
    pub travel_at: TravelAt,
    /// Roll or bump.
    pub mode: Mode,
}

impl Default for Analysis {
    fn default() -> Self {
        Analysis {
            travel: 30.0,
            travel_at: TravelAt::WheelCentre,
            mode: Mode::Roll,
        }
    }
}

/// A suspension corner as read from a file.
///
/// ```
/// use hardpoint_kinematics::{Suspension, TravelAt};
/// let s = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let corner = s.corner()?;
/// let pose = corner.solve(30.0, 0.0, TravelAt::Lca3)?;
/// let lca3 = s.to_file_frame(&pose.lca3);
/// assert!((lca3.z - -170.0).abs() < 1e-9); // SAE: z down, so bump lowers z
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Suspension {
    /// Optional display name.
    pub name: Option<String>,
    /// Frame of the hardpoints.
    pub frame: Frame,
    /// Axle of the corner.
    pub axle: Axle,
    /// Wheel.
    pub wheel: Wheel,
    /// Vehicle parameters.
    pub vehicle: Vehicle,
    /// The ten hardpoints, in `frame`.
    pub hardpoints: Hardpoints,
    /// Default analysis settings.
    pub analysis: Analysis,
    /// The spring-damper and what drives it (points in `frame`), if modelled.
    pub actuation: Option<Actuation>,
    /// The anti-roll bar (points in `frame`), if modelled.
    pub anti_roll_bar: Option<AntiRollBar>,
    /// The file's tables that other crates read, as written: `[[load_case]]` and `[members]`
    /// (keys `load_case` and `members`, for `hardpoint-loads`) and `[packaging]` (key
    /// `packaging`, for `hardpoint-packaging`); written back unchanged. Shared between
    /// clones (a car or an optimiser clones a file per design); edit it through
    /// [`Suspension::load_tables_mut`].
    pub load_tables: Arc<toml::Table>,
}

/// A problem with a suspension (or other input) file: where it is and what is wrong.
///
/// Displays as `file:line:column: key: message` with the parts that are known.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct FileError {
    /// The file (or `<input>`).
    pub file: String,
    /// 1-based line and column, where known.
    pub location: Option<(usize, usize)>,
    /// The key, table or hardpoint concerned, where known (e.g. `hardpoints.LCA3`).
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some((l, c)) = self.location {
            write!(f, ":{l}:{c}")?;
        }
        write!(f, ": ")?;
        if let Some(k) = &self.key {
            write!(f, "{k}: ")?;
        }
        write!(f, "{}", self.message)
    }
}

impl FileError {
    /// An error located by a byte span in `text`.
    pub fn at(
        file: &str,
        text: &str,
        span: Option<Range<usize>>,
        key: Option<String>,
        message: impl Into<String>,
    ) -> Self {
        FileError {
            file: file.to_string(),
            location: span.map(|s| line_col(text, s.start)),
            key,
            message: message.into(),
        }
    }

    /// Reads a text file; a failure is an error naming the file.
    pub fn read(path: &Path) -> Result<String, FileError> {
        std::fs::read_to_string(path).map_err(|e| FileError {
            file: path.display().to_string(),
            location: None,
            key: None,
            message: format!("cannot read the file: {e}"),
        })
    }

    /// Converts a TOML parse or type error, keeping its location and naming the key found
    /// there (serde's messages, e.g. "invalid length 2", do not).
    pub fn from_toml(file: &str, text: &str, e: &toml::de::Error) -> Self {
        let message = e.message().trim().to_string();
        let key = e.span().and_then(|s| key_at(text, s.start));
        // serde's "unknown field `x`, expected one of …" already names the key.
        let key =
            key.filter(|k| !message.contains(&format!("`{}`", k.rsplit('.').next().unwrap_or(k))));
        FileError::at(file, text, e.span(), key, message)
    }
}

/// The dotted key (`table.key`) whose value is at byte `offset` of a TOML text, found from the
/// `key =` on that line and the nearest `[table]` header above it.
pub fn key_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = &text[start..];
    let line = &line[..line.find('\n').unwrap_or(line.len())];
    let eq = line.find('=')?;
    if start + eq > offset {
        return None;
    }
    let key = line[..eq].trim().trim_matches('"');
    if key.is_empty() || key.starts_with('[') || key.starts_with('#') {
        return None;
    }
    let table = text[..start].lines().rev().find_map(|l| {
        let l = l.trim();
        (l.starts_with('[') && !l.starts_with("[["))
            .then(|| l.trim_matches(['[', ']']).trim().to_string())
    });
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key.to_string(),
    })
}

/// 1-based (line, column) of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.bytes().filter(|&b| b == b'\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: Option<String>,
    frame: Frame,
    axle: Axle,
    wheel: RawWheel,
    vehicle: RawVehicle,
    hardpoints: RawHardpoints,
    analysis: Option<RawAnalysis>,
    actuation: Option<raw_actuation::RawActuation>,
    anti_roll_bar: Option<raw_actuation::RawBar>,
    load_case: Option<toml::Value>,
    members: Option<toml::Value>,
    packaging: Option<toml::Value>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWheel {
    radius: Spanned<f64>,
    width: Option<Spanned<f64>>,
    rim_radius: Option<Spanned<f64>>,
    vertical_rate: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVehicle {
    wheelbase: Spanned<f64>,
    cg_height: Spanned<f64>,
    drive_bias: Spanned<f64>,
    drive_inboard: bool,
    brake_bias: Spanned<f64>,
    brake_inboard: bool,
    sprung_mass: Option<Spanned<f64>>,
    unsprung_mass: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAnalysis {
    travel: Option<Spanned<f64>>,
    travel_at: Option<TravelAt>,
    mode: Option<Mode>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHardpoints {
    #[serde(rename = "LCA1", alias = "lca1")]
    lca1: Spanned<Vec<f64>>,
    #[serde(rename = "LCA2", alias = "lca2")]
    lca2: Spanned<Vec<f64>>,
    #[serde(rename = "LCA3", alias = "lca3")]
    lca3: Spanned<Vec<f64>>,
    #[serde(rename = "UCA1", alias = "uca1")]
    uca1: Spanned<Vec<f64>>,
    #[serde(rename = "UCA2", alias = "uca2")]
    uca2: Spanned<Vec<f64>>,
    #[serde(rename = "UCA3", alias = "uca3")]
    uca3: Spanned<Vec<f64>>,
    #[serde(rename = "TR1", alias = "tr1")]
    tr1: Spanned<Vec<f64>>,
    #[serde(rename = "TR2", alias = "tr2")]
    tr2: Spanned<Vec<f64>>,
    #[serde(rename = "WCN", alias = "wcn")]
    wcn: Spanned<Vec<f64>>,
    #[serde(rename = "SPN", alias = "spn")]
    spn: Spanned<Vec<f64>>,
}

impl RawHardpoints {
    fn all(&self) -> [&Spanned<Vec<f64>>; 10] {
        [
            &self.lca1, &self.lca2, &self.lca3, &self.uca1, &self.uca2, &self.uca3, &self.tr1,
            &self.tr2, &self.wcn, &self.spn,
        ]
    }
}

/// Checks a number read from a file: finite and within `ok`.
fn check_number(
    file: &str,
    text: &str,
    key: &str,
    v: &Spanned<f64>,
    ok: impl Fn(f64) -> bool,
    expected: &str,
) -> Result<f64, FileError> {
    let x = *v.get_ref();
    if !x.is_finite() {
        return Err(FileError::at(
            file,
            text,
            Some(v.span()),
            Some(key.into()),
            format!("must be a finite number, got {x}"),
        ));
    }
    if !ok(x) {
        return Err(FileError::at(
            file,
            text,
            Some(v.span()),
            Some(key.into()),
            format!("must be {expected}, got {x}"),
        ));
    }
    Ok(x)
}

/// Checks a point read from a file: three finite coordinates within ±[`MAX_LENGTH`].
fn parse_point(
    file: &str,
    text: &str,
    key: &str,
    sp: &Spanned<Vec<f64>>,
) -> Result<Point, FileError> {
    let p = sp.get_ref();
    let bad = |message: String| {
        Err(FileError::at(
            file,
            text,
            Some(sp.span()),
            Some(key.into()),
            message,
        ))
    };
    if p.len() != 3 {
        return bad(format!(
            "expected 3 coordinates [x, y, z] (mm), found {}",
            p.len()
        ));
    }
    let axis = |i: usize| ["x", "y", "z"][i];
    if let Some(i) = p.iter().position(|c| !c.is_finite()) {
        return bad(format!(
            "coordinate {} is {}, expected a finite number (mm)",
            axis(i),
            p[i]
        ));
    }
    if let Some(i) = p.iter().position(|c| c.abs() > MAX_LENGTH) {
        return bad(format!(
            "coordinate {} is {} mm, beyond the ±1e6 mm (1 km) a suspension may span",
            axis(i),
            p[i]
        ));
    }
    Ok(Point::new(p[0], p[1], p[2]))
}

impl Suspension {
    /// Parses and validates a suspension file's text; `file` names it in errors.
    ///
    /// Every number is checked (finite, positive lengths, biases in 0..1) and so is the
    /// geometry (it must assemble at the reference position).
    pub fn from_toml_str(text: &str, file: &str) -> Result<Self, FileError> {
        let raw: RawFile =
            toml::from_str(text).map_err(|e| FileError::from_toml(file, text, &e))?;
        let num = |key: &str, v: &Spanned<f64>, ok: fn(f64) -> bool, exp: &str| {
            check_number(file, text, key, v, ok, exp)
        };
        let positive: fn(f64) -> bool = |x| x > 0.0;
        let length = |key: &str, v: &Spanned<f64>| {
            num(key, v, positive, "> 0 mm")?;
            num(
                key,
                v,
                |x| (MIN_LENGTH..=MAX_LENGTH).contains(&x),
                "between 1e-6 mm and 1e6 mm (1 km)",
            )
        };
        let unit: fn(f64) -> bool = |x| (0.0..=1.0).contains(&x);
        let wheel = Wheel {
            radius: length("wheel.radius", &raw.wheel.radius)?,
            width: raw
                .wheel
                .width
                .as_ref()
                .map(|w| length("wheel.width", w))
                .transpose()?,
            rim_radius: raw
                .wheel
                .rim_radius
                .as_ref()
                .map(|w| length("wheel.rim_radius", w))
                .transpose()?,
            vertical_rate: None,
        };
        // Rates (N/mm) and masses (kg): between 1e-6 and 1e6, so that no frequency or series
        // rate computed from them overflows (a sprung mass of 1e-316 kg made the ride
        // frequency infinite).
        let rate = |key: &str, v: &Spanned<f64>| {
            num(
                key,
                v,
                |x| (MIN_RATE..=MAX_RATE).contains(&x),
                "between 1e-6 and 1e6",
            )
        };
        let wheel = Wheel {
            vertical_rate: raw
                .wheel
                .vertical_rate
                .as_ref()
                .map(|w| rate("wheel.vertical_rate", w))
                .transpose()?,
            ..wheel
        };
        if let (Some(rim), Some(spanned)) = (wheel.rim_radius, raw.wheel.rim_radius.as_ref())
            && rim >= wheel.radius
        {
            return Err(FileError::at(
                file,
                text,
                Some(spanned.span()),
                Some("wheel.rim_radius".into()),
                format!(
                    "must be smaller than the wheel radius {} mm, got {rim}",
                    wheel.radius
                ),
            ));
        }
        let v = &raw.vehicle;
        let vehicle = Vehicle {
            wheelbase: length("vehicle.wheelbase", &v.wheelbase)?,
            cg_height: length("vehicle.cg_height", &v.cg_height)?,
            drive_bias: num("vehicle.drive_bias", &v.drive_bias, unit, "between 0 and 1")?,
            drive_inboard: v.drive_inboard,
            brake_bias: num("vehicle.brake_bias", &v.brake_bias, unit, "between 0 and 1")?,
            brake_inboard: v.brake_inboard,
            sprung_mass: v
                .sprung_mass
                .as_ref()
                .map(|m| rate("vehicle.sprung_mass", m))
                .transpose()?,
            unsprung_mass: v
                .unsprung_mass
                .as_ref()
                .map(|m| rate("vehicle.unsprung_mass", m))
                .transpose()?,
        };
        let mut analysis = Analysis::default();
        if let Some(a) = &raw.analysis {
            if let Some(t) = &a.travel {
                analysis.travel = length("analysis.travel", t)?;
            }
            if let Some(t) = a.travel_at {
                analysis.travel_at = t;
            }
            if let Some(m) = a.mode {
                analysis.mode = m;
            }
        }
        let mut hardpoints = Hardpoints::default();
        for (h, sp) in Hardpoint::ALL.into_iter().zip(raw.hardpoints.all()) {
            hardpoints[h] = parse_point(file, text, &format!("hardpoints.{h}"), sp)?;
        }
        let actuation = raw
            .actuation
            .as_ref()
            .map(|a| a.parse(file, text))
            .transpose()?;
        let anti_roll_bar = raw
            .anti_roll_bar
            .as_ref()
            .map(|b| b.parse(file, text))
            .transpose()?;
        let s = Suspension {
            name: raw.name,
            frame: raw.frame,
            axle: raw.axle,
            wheel,
            vehicle,
            hardpoints,
            analysis,
            actuation,
            anti_roll_bar,
            load_tables: Arc::new(
                [
                    ("load_case", raw.load_case),
                    ("members", raw.members),
                    ("packaging", raw.packaging),
                ]
                .into_iter()
                .filter_map(|(k, v)| v.map(|v| (k.to_string(), v)))
                .collect(),
            ),
        };
        let corner = s.corner().map_err(|e| {
            let hp = geometry_hardpoint(&e);
            FileError::at(
                file,
                text,
                hp.map(|h| raw.hardpoints.all()[h.index()].span()),
                Some(hp.map_or("hardpoints".to_string(), |h| format!("hardpoints.{h}"))),
                e.to_string(),
            )
        })?;
        if let Some((h, msg)) = implausible(&corner) {
            return Err(FileError::at(
                file,
                text,
                Some(raw.hardpoints.all()[h.index()].span()),
                Some(format!("hardpoints.{h}")),
                msg,
            ));
        }
        if let Err(e) = s.linkage(&corner) {
            let span =
                raw_actuation::span(raw.actuation.as_ref(), raw.anti_roll_bar.as_ref(), e.point);
            return Err(FileError::at(
                file,
                text,
                span,
                Some(format!("{}.{}", e.point.table(), e.point)),
                e.what,
            ));
        }
        Ok(s)
    }

    /// Reads and validates a suspension file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, FileError> {
        let path = path.as_ref();
        let text = FileError::read(path)?;
        Suspension::from_toml_str(&text, &path.display().to_string())
    }

    /// The side of the vehicle the corner is on, from the lateral coordinate of the wheel
    /// centre.
    pub fn side(&self) -> Result<Side, GeometryError> {
        let y_iso = self.frame.iso_signs()[1] * self.hardpoints[Hardpoint::Wcn].y;
        if y_iso > 0.0 {
            Ok(Side::Left)
        } else if y_iso < 0.0 {
            Ok(Side::Right)
        } else {
            Err(GeometryError::Side(
                "WCN lies on the vehicle centreline (lateral coordinate 0); the centreline must be y = 0 and the corner off it",
            ))
        }
    }

    /// The exact map from the file frame to the corner frame (and back).
    pub fn signs(&self) -> Result<AxisSigns, GeometryError> {
        Ok(AxisSigns::file_to_corner(self.frame, self.side()?))
    }

    /// The hardpoints in the corner frame (x forward, y outboard, z up).
    pub fn corner_hardpoints(&self) -> Result<Hardpoints, GeometryError> {
        let s = self.signs()?;
        Ok(self.hardpoints.map(|p| s.apply(p)))
    }

    /// Prepares the pose solver for this corner.
    pub fn corner(&self) -> Result<Corner, GeometryError> {
        Corner::new(&self.corner_hardpoints()?, self.side()?, self.wheel.radius)
    }

    /// Prepares the actuation and the anti-roll bar of `corner` (this suspension's
    /// [`Suspension::corner`]) in the corner frame; `None` when the file has neither.
    pub fn linkage(&self, corner: &Corner) -> Result<Option<Linkage>, LayoutError> {
        if self.actuation.is_none() && self.anti_roll_bar.is_none() {
            return Ok(None);
        }
        // A suspension whose corner was built has a side.
        let s = self.signs().unwrap_or(AxisSigns([1.0; 3]));
        let f = |p: &Point| s.apply(p);
        let actuation = self.actuation.map(|a| a.map(f));
        let bar = self.anti_roll_bar.map(|b| b.map(f));
        Linkage::new(corner, actuation.as_ref(), bar.as_ref()).map(Some)
    }

    /// Maps a corner-frame point back to the file frame.
    ///
    /// # Panics
    /// Never for a suspension that loaded; for one built by hand whose WCN is on the
    /// centreline the identity is used.
    pub fn to_file_frame(&self, p: &Point) -> Point {
        match self.signs() {
            Ok(s) => s.apply(p),
            Err(_) => *p,
        }
    }

    /// The same suspension with other hardpoints (in the file frame).
    pub fn with_hardpoints(&self, hardpoints: Hardpoints) -> Suspension {
        Suspension {
            hardpoints,
            ..self.clone()
        }
    }

    /// [`Suspension::load_tables`] to edit: this file's own copy of them (a clone's edits do not
    /// reach the file it was cloned from).
    pub fn load_tables_mut(&mut self) -> &mut toml::Table {
        Arc::make_mut(&mut self.load_tables)
    }

    /// Writes the suspension as a file `from_toml_str` reads back to the same values.
    pub fn to_toml_string(&self) -> String {
        let mut s = String::new();
        let q = |x: &str| toml_quote(x);
        if let Some(n) = &self.name {
            let _ = writeln!(s, "name = {}", q(n));
        }
        let _ = writeln!(s, "frame = \"{}\"", self.frame);
        let _ = writeln!(s, "axle = \"{}\"", self.axle);
        let _ = writeln!(s, "\n[wheel]\nradius = {}", fnum(self.wheel.radius));
        if let Some(w) = self.wheel.width {
            let _ = writeln!(s, "width = {}", fnum(w));
        }
        if let Some(r) = self.wheel.rim_radius {
            let _ = writeln!(s, "rim_radius = {}", fnum(r));
        }
        if let Some(r) = self.wheel.vertical_rate {
            let _ = writeln!(s, "vertical_rate = {}", fnum(r));
        }
        let v = &self.vehicle;
        let _ = writeln!(
            s,
            "\n[vehicle]\nwheelbase = {}\ncg_height = {}\ndrive_bias = {}\ndrive_inboard = {}\nbrake_bias = {}\nbrake_inboard = {}",
            fnum(v.wheelbase),
            fnum(v.cg_height),
            fnum(v.drive_bias),
            v.drive_inboard,
            fnum(v.brake_bias),
            v.brake_inboard
        );
        if let Some(m) = v.sprung_mass {
            let _ = writeln!(s, "sprung_mass = {}", fnum(m));
        }
        if let Some(m) = v.unsprung_mass {
            let _ = writeln!(s, "unsprung_mass = {}", fnum(m));
        }
        let _ = writeln!(s, "\n[hardpoints]");
        for (h, p) in self.hardpoints.iter() {
            let _ = writeln!(
                s,
                "{:<4} = [{}, {}, {}]   # {}",
                h.name(),
                fnum(p.x),
                fnum(p.y),
                fnum(p.z),
                h.description()
            );
        }
        let a = &self.analysis;
        let _ = writeln!(
            s,
            "\n[analysis]\ntravel = {}\ntravel_at = \"{}\"\nmode = \"{}\"",
            fnum(a.travel),
            a.travel_at,
            a.mode
        );
        raw_actuation::write(&mut s, self.actuation.as_ref(), self.anti_roll_bar.as_ref());
        if !self.load_tables.is_empty()
            && let Ok(t) = toml::to_string(&*self.load_tables)
        {
            s.push('\n');
            s.push_str(&t);
        }
        s
    }
}

/// A float as TOML: shortest round-trip form, always with a decimal point.
fn fnum(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'n', 'i']) {
        s
    } else {
        format!("{s}.0")
    }
}

fn toml_quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Reference geometries the solver assembles but whose characteristics are not defined (found
/// by fuzzing suspension files): a spin axis far from lateral (a wheel lying flat gave an
/// infinite contact patch, one facing forward a contact patch on the centreline and NaN
/// camber), a kingpin axis far from vertical (one parallel to the ground gave an infinite
/// trail), a contact patch on or beyond the centreline (no roll ground plane). Real corners are
/// nowhere near these limits (VulpesR: spin axis 1.7° from lateral, kingpin 11° from vertical).
fn implausible(corner: &Corner) -> Option<(Hardpoint, String)> {
    use Hardpoint::*;
    let hp = corner.reference();
    let spin = (hp[Wcn] - hp[Spn]).normalize();
    // Within 60° of the lateral axis, outboard.
    if spin.y.is_nan() || spin.y < 0.5 {
        return Some((
            Spn,
            format!(
                "the spin axis SPN → WCN is {:.1}° from the lateral axis (at most 60°): the wheel must stand roughly upright and face sideways",
                spin.y.clamp(-1.0, 1.0).acos().to_degrees()
            ),
        ));
    }
    let k = (hp[Uca3] - hp[Lca3]).normalize();
    if k.z.is_nan() || k.z < 0.5 {
        return Some((
            Uca3,
            format!(
                "the kingpin axis LCA3 → UCA3 is {:.1}° from the vertical (at most 60°): UCA3 must lie above LCA3",
                k.z.clamp(-1.0, 1.0).acos().to_degrees()
            ),
        ));
    }
    let cp = corner.reference_pose().cp;
    if !(cp.y >= MIN_LENGTH && cp.x.is_finite() && cp.z.is_finite()) {
        return Some((
            Wcn,
            format!(
                "the contact patch is {} mm from the vehicle centreline, on or beyond it: the wheel must be outboard of the centreline",
                cp.y
            ),
        ));
    }
    None
}

/// The first hardpoint a geometry error names, to point the user at its line.
fn geometry_hardpoint(e: &GeometryError) -> Option<Hardpoint> {
    match e {
        GeometryError::NotFinite(h) | GeometryError::TooFar(h) => Some(*h),
        GeometryError::Coincident { a, .. } => Some(*a),
        GeometryError::OnAxis { point, .. } => Some(*point),
        GeometryError::Side(_) => Some(Hardpoint::Wcn),
        GeometryError::Inboard { point, .. } => Some(*point),
        GeometryError::Reference(_) | GeometryError::WheelRadius(_) | GeometryError::Layout(_) => {
            None
        }
    }
}
