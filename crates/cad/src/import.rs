//! From a point table to a suspension file: match the names, convert unit and axes, take
//! everything that is not a point from a base file (or documented defaults), check, write.

use crate::axes::{AxisMap, CadFrame};
use crate::checks;
use crate::names::{PointId, match_name, suggest};
use crate::table::{self, Row, TableError};
use crate::units::{self, Unit};
use hardpoint_kinematics::{
    Actuator, Analysis, Axle, Frame, Hardpoint, Hardpoints, LinkPoint, Point, Suspension, Vehicle,
    Wheel,
};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// What the import is told beyond the table.
#[derive(Clone, Debug, Default)]
pub struct ImportOptions {
    /// Reorders and negates the table's columns first (`--map`); `None` keeps them.
    pub map: Option<AxisMap>,
    /// The frame the table's points are in after `map` (`--frame`); default: the frame the
    /// table states (the comment `hardpoint export` writes), else the base file's frame, else
    /// ISO 8855.
    pub frame: Option<CadFrame>,
    /// The table's unit (`--units`); default: the unit the table states, else a guess.
    pub units: Option<Unit>,
    /// Names matched by hand (`--name CAD_NAME=LCA1`): CAD name (any case) → point.
    pub names: Vec<(String, PointId)>,
    /// Mirror the points to the other side of the car (negate the lateral coordinate).
    pub mirror: bool,
    /// The axle, needed without a base file.
    pub axle: Option<Axle>,
    /// The `name` of the written file; default: the base's.
    pub name: Option<String>,
}

/// How a row was matched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum How {
    /// hardpoint's own name.
    Exact,
    /// By the alias words.
    Alias,
    /// By `--name`.
    ByHand,
}

/// One matched row.
#[derive(Clone, Debug, PartialEq)]
pub struct Match {
    /// The point.
    pub point: PointId,
    /// The row.
    pub row: Row,
    /// How it matched.
    pub how: How,
    /// Where it went: in the written file's frame, mm.
    pub at: Point,
}

/// The result of an import.
#[derive(Clone, Debug)]
pub struct Imported {
    /// The new corner, validated by the suspension-file loader.
    pub suspension: Suspension,
    /// Its file text (what `hardpoint import -o` writes).
    pub toml: String,
    /// Every matched row, in table order.
    pub matches: Vec<Match>,
    /// The unit used and why.
    pub unit: (Unit, String),
    /// The frame the table was read in and the file's frame.
    pub frames: (CadFrame, Frame),
    /// What the user should know (defaults taken, rows ignored).
    pub notes: Vec<String>,
    /// What looks wrong but does not stop the import (negative caster, travel not reached).
    pub warnings: Vec<String>,
}

/// Why a table cannot be imported.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ImportError {
    /// The table cannot be read.
    #[error(transparent)]
    Table(#[from] TableError),
    /// Hardpoints are missing; the rows that matched nothing are listed with the nearest
    /// aliases.
    #[error("{0}")]
    Missing(String),
    /// Two rows give the same point.
    #[error(
        "{point} is given twice: line {first_line} (`{first}`) and line {line} (`{name}`); remove one or rename it with --name"
    )]
    Duplicate {
        /// The point.
        point: PointId,
        /// The first row's line.
        first_line: usize,
        /// Its name.
        first: String,
        /// The second row's line.
        line: usize,
        /// Its name.
        name: String,
    },
    /// A `--name` names no row.
    #[error("--name `{0}`: no row of the table has that name")]
    NoSuchName(String),
    /// Something the table and the options cannot give.
    #[error("{0}")]
    Options(String),
    /// A check before writing failed (swapped joints, reversed axis, wrong side).
    #[error("{0}")]
    Check(String),
    /// The corner does not load or assemble.
    #[error("the imported corner is not valid: {0}")]
    Invalid(String),
}

/// The wheel, vehicle and analysis data of a corner imported without a base file: the
/// VulpesR values of the FS-BMK thesis and an 18-inch tyre; listed in the import's notes.
pub fn defaults(axle: Axle) -> (Wheel, Vehicle, Analysis) {
    let wheel = Wheel {
        radius: 228.6,
        width: None,
        rim_radius: None,
        vertical_rate: None,
    };
    let (drive_bias, brake_bias) = match axle {
        Axle::Front => (0.0, 0.6),
        Axle::Rear => (1.0, 0.4),
    };
    let vehicle = Vehicle {
        wheelbase: 1530.0,
        cg_height: 300.0,
        drive_bias,
        drive_inboard: true,
        brake_bias,
        brake_inboard: false,
        sprung_mass: None,
        unsprung_mass: None,
    };
    (wheel, vehicle, Analysis::default())
}

/// The matched rows: point, row, how.
type Found = Vec<(PointId, Row, How)>;

/// Matches the table's rows; notes on rows skipped or ignored.
fn matched(
    table: table::Table,
    opts: &ImportOptions,
) -> Result<(table::Table, Found, Vec<String>), ImportError> {
    let by_hand: BTreeMap<String, PointId> = opts
        .names
        .iter()
        .map(|(n, p)| (n.trim().to_lowercase(), *p))
        .collect();
    for n in by_hand.keys() {
        if !table.rows.iter().any(|r| r.name.to_lowercase() == *n) {
            let given = opts
                .names
                .iter()
                .find(|(m, _)| m.trim().to_lowercase() == *n);
            return Err(ImportError::NoSuchName(
                given.map_or(n.clone(), |(m, p)| format!("{m}={p}")),
            ));
        }
    }
    let mut found: Vec<(PointId, Row, How)> = Vec::new();
    let mut unknown: Vec<&Row> = Vec::new();
    let mut notes = Vec::new();
    for row in &table.rows {
        let hit = match by_hand.get(&row.name.to_lowercase()) {
            Some(p) => Some((*p, How::ByHand)),
            None if crate::names::words(&row.name)
                .first()
                .is_some_and(|w| w == "cp") =>
            {
                notes.push(format!(
                    "line {}: `{}` (the contact patch) is computed from the wheel, not read",
                    row.line, row.name
                ));
                continue;
            }
            None => match_name(&row.name).map(|p| {
                let how = if PointId::exact(&row.name) == Some(p) {
                    How::Exact
                } else {
                    How::Alias
                };
                (p, how)
            }),
        };
        let Some((point, how)) = hit else {
            unknown.push(row);
            continue;
        };
        if let Some((_, first, _)) = found.iter().find(|(p, _, _)| *p == point) {
            return Err(ImportError::Duplicate {
                point,
                first_line: first.line,
                first: first.name.clone(),
                line: row.line,
                name: row.name.clone(),
            });
        }
        found.push((point, row.clone(), how));
    }
    let describe = |r: &Row| {
        let s: Vec<String> = suggest(&r.name)
            .into_iter()
            .map(|(p, alias)| format!("{p} (`{alias}`)"))
            .collect();
        format!("line {} `{}` (closest: {})", r.line, r.name, s.join(", "))
    };
    let missing: Vec<&str> = Hardpoint::ALL
        .into_iter()
        .filter(|h| !found.iter().any(|(p, _, _)| *p == PointId::Hard(*h)))
        .map(Hardpoint::name)
        .collect();
    if !missing.is_empty() {
        let mut msg = format!(
            "missing {}: every one of LCA1, LCA2, LCA3, UCA1, UCA2, UCA3, TR1, TR2, WCN, SPN is needed",
            missing.join(", ")
        );
        if !unknown.is_empty() {
            let list: Vec<String> = unknown.iter().map(|r| describe(r)).collect();
            let _ = write!(msg, "; rows that match no point: {}", list.join("; "));
        }
        msg.push_str("; --name 'CAD NAME=LCA1' matches a name by hand");
        return Err(ImportError::Missing(msg));
    }
    for r in unknown {
        notes.push(format!("ignored {}", describe(r)));
    }
    Ok((table, found, notes))
}

/// The lengths of the links whose two ends the table has, in the table's numbers.
fn link_lengths(found: &[(PointId, Row, How)]) -> Vec<f64> {
    use Hardpoint::*;
    let at = |h: Hardpoint| {
        found
            .iter()
            .find(|(p, _, _)| *p == PointId::Hard(h))
            .map(|(_, r, _)| Point::from(r.coords))
    };
    [
        (Lca1, Lca3),
        (Lca2, Lca3),
        (Uca1, Uca3),
        (Uca2, Uca3),
        (Tr1, Tr2),
    ]
    .into_iter()
    .filter_map(|(a, b)| Some((at(a)? - at(b)?).norm()))
    .collect()
}

/// Puts an actuation or bar point into `s`; false when `s` has no such point (no
/// `[actuation]`, another layout, no `[anti_roll_bar]`).
fn set_link(s: &mut Suspension, l: LinkPoint, p: Point) -> bool {
    use LinkPoint::*;
    if let Some(a) = s.actuation.as_mut() {
        let slot = match (&mut a.layout, l) {
            (Actuator::Rocker { pr1, .. }, Pr1) => Some(pr1),
            (Actuator::Rocker { pr2, .. }, Pr2) => Some(pr2),
            (Actuator::Rocker { rkp, .. }, Rkp) => Some(rkp),
            (Actuator::Rocker { rka, .. }, Rka) => Some(rka),
            (Actuator::Rocker { dm1, .. } | Actuator::Direct { dm1, .. }, Dm1) => Some(dm1),
            (Actuator::Rocker { dm2, .. } | Actuator::Direct { dm2, .. }, Dm2) => Some(dm2),
            _ => None,
        };
        if let Some(slot) = slot {
            *slot = p;
            return true;
        }
    }
    if let Some(b) = s.anti_roll_bar.as_mut() {
        let slot = match l {
            Ar1 => Some(&mut b.ar1),
            Ar2 => Some(&mut b.ar2),
            Arp => Some(&mut b.arp),
            Ara => b.ara.as_mut(),
            _ => None,
        };
        if let Some(slot) = slot {
            *slot = p;
            return true;
        }
    }
    false
}

/// Imports a point table (`text`, see [`crate::table`]) into a suspension corner.
///
/// The table's coordinates are mapped by `opts.map`, read in `opts.frame` and `opts.units`,
/// mirrored when asked, and written in the base file's frame (without a base: the table's
/// frame, or ISO 8855 for `solidworks`), in mm. The wheel, vehicle, analysis, actuation and
/// load data come from `base`; the table's actuation and bar points replace the base's.
/// Without a base, [`defaults`] are taken and named in the notes, and actuation points are
/// not written (the layout and spring rate are not in a table).
///
/// Before the file is made, [`crate::checks`] look for swapped ball joints or arms, a
/// reversed forward axis, a wheel centre on the wrong side; then the file is loaded back
/// with [`Suspension::from_toml_str`] (the corner must assemble) and solved at ± the
/// analysis travel.
///
/// ```
/// use hardpoint_cad::{import, ImportOptions};
/// use hardpoint_kinematics::Suspension;
/// let base = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let table = "\
/// name, x, y, z
/// lower wishbone front, -2038.67, -411.71, -132.32
/// lower wishbone rear,  -2241.15, -408.20, -126.21
/// lower ball joint,     -2135.0,  -600.0,  -140.0
/// upper wishbone front, -2040.56, -416.25, -275.20
/// upper wishbone rear,  -2241.48, -417.31, -270.74
/// upper ball joint,     -2153.0,  -578.0,  -315.0
/// tie rod inner,        -2234.8,  -411.45, -194.6
/// tie rod outer,        -2225.0,  -582.0,  -220.0
/// wheel centre,         -2143.6,  -620.5,  -220.07
/// spin axis,            -2143.6,  -595.5,  -219.34
/// ";
/// let out = import(table, Some(&base), &ImportOptions::default())?;
/// assert_eq!(out.suspension.hardpoints, base.hardpoints);
/// assert_eq!(out.unit.0, hardpoint_cad::Unit::Mm); // guessed, and said so
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn import(
    text: &str,
    base: Option<&Suspension>,
    opts: &ImportOptions,
) -> Result<Imported, ImportError> {
    import_table(table::parse(text)?, base, opts)
}

/// [`import()`] of a table already read (from a spreadsheet: [`crate::xlsx::read`]).
pub fn import_table(
    table: table::Table,
    base: Option<&Suspension>,
    opts: &ImportOptions,
) -> Result<Imported, ImportError> {
    let (table, found, mut notes) = matched(table, opts)?;
    let mut warnings = Vec::new();
    let unit = match (opts.units, table.unit) {
        (Some(u), stated) => {
            if let Some(s) = stated.filter(|s| s.unit != u) {
                warnings.push(format!(
                    "--units {u} overrides the {} that line {} states",
                    s.unit, s.line
                ));
            }
            (u, "from --units".to_string())
        }
        (None, Some(s)) => (s.unit, format!("stated on line {}", s.line)),
        (None, None) => {
            let g = units::guess(&link_lengths(&found)).ok_or_else(|| {
                ImportError::Options(
                    "the unit cannot be guessed (the links have no length): give --units".into(),
                )
            })?;
            (g.unit, g.to_string())
        }
    };
    let stated = table.frame.filter(|_| opts.map.is_none());
    if let (Some(f), Some((s, line))) = (opts.frame, stated)
        && f != s
    {
        warnings.push(format!(
            "--frame {f} overrides the {s} that line {line} states"
        ));
    }
    let table_frame = opts
        .frame
        .or(stated.map(|(f, _)| f))
        .or(base.map(|b| b.frame.into()))
        .unwrap_or(CadFrame::Iso);
    match (opts.frame, stated) {
        (None, Some((f, line))) => notes.push(format!("frame: {f}, stated on line {line}")),
        (None, None) if base.is_none() => notes.push(
            "frame: the table is read as iso (x forward, y left, z up); --frame chooses".into(),
        ),
        _ => {}
    }
    let frame = base
        .map(|b| b.frame)
        .or(table_frame.file_frame())
        .unwrap_or(Frame::Iso);
    let axes = opts
        .map
        .unwrap_or(AxisMap::IDENTITY)
        .then(&table_frame.map_to(frame.into()));
    let scale = unit.0.mm();
    let place = |r: &Row| {
        let p = axes.apply(&(Point::from(r.coords) * scale));
        if opts.mirror {
            Point::new(p.x, -p.y, p.z)
        } else {
            p
        }
    };
    let mut hardpoints = Hardpoints::default();
    let mut matches = Vec::new();
    for (point, row, how) in &found {
        let at = place(row);
        if let PointId::Hard(h) = point {
            hardpoints[*h] = at;
        }
        matches.push(Match {
            point: *point,
            row: row.clone(),
            how: *how,
            at,
        });
    }
    let mut susp = match base {
        Some(b) => Suspension {
            name: opts.name.clone().or(b.name.clone()),
            ..b.with_hardpoints(hardpoints)
        },
        None => {
            let axle = opts.axle.ok_or_else(|| {
                ImportError::Options("without --base, give --axle front or rear".into())
            })?;
            let (wheel, vehicle, analysis) = defaults(axle);
            notes.push(format!(
                "no --base: defaults wheel.radius = {} mm; vehicle.wheelbase = {} mm, cg_height = {} mm, drive_bias = {}, brake_bias = {}, drive_inboard = {}, brake_inboard = {}; analysis travel {} mm at the wheel centre, roll",
                wheel.radius, vehicle.wheelbase, vehicle.cg_height, vehicle.drive_bias, vehicle.brake_bias, vehicle.drive_inboard, vehicle.brake_inboard, analysis.travel
            ));
            Suspension {
                name: opts.name.clone(),
                frame,
                axle,
                wheel,
                vehicle,
                hardpoints,
                analysis,
                actuation: None,
                anti_roll_bar: None,
                load_tables: Default::default(),
            }
        }
    };
    let mut unplaced = Vec::new();
    for m in &matches {
        if let PointId::Link(l) = m.point
            && !set_link(&mut susp, l, m.at)
        {
            unplaced.push(l.name());
        }
    }
    if !unplaced.is_empty() {
        warnings.push(format!(
            "{} not written: the {} has no [actuation] or [anti_roll_bar] point of that name (the layout, rod_on and rates are not in a table: give a --base that has them)",
            unplaced.join(", "),
            if base.is_some() { "base file" } else { "corner (no --base)" }
        ));
    }
    checks::before_writing(&susp, base)?;
    let toml = susp.to_toml_string();
    let suspension = Suspension::from_toml_str(&toml, "imported corner").map_err(|e| {
        let key = e.key.map(|k| format!("{k}: ")).unwrap_or_default();
        ImportError::Invalid(format!("{key}{}", e.message))
    })?;
    warnings.extend(checks::after_loading(&suspension));
    Ok(Imported {
        suspension,
        toml,
        matches,
        unit,
        frames: (table_frame, frame),
        notes,
        warnings,
    })
}
