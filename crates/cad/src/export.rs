//! The named points and members of a corner in its poses, in a CAD frame and unit, and as a
//! CSV table.
//!
//! Points: the ten hardpoints, the contact patch `CP`, and the actuation and bar points the
//! file has (`PR1` … `ARA`). Members (each a polyline through named points):
//!
//! | member | points |
//! |---|---|
//! | `LCA_front`, `LCA_rear` | LCA1–LCA3, LCA2–LCA3 |
//! | `UCA_front`, `UCA_rear` | UCA1–UCA3, UCA2–UCA3 |
//! | `tie_rod` | TR1–TR2 |
//! | `upright_axis` | LCA3–UCA3 (the kingpin axis) |
//! | `spin_axis` | SPN–WCN |
//! | `rod` | PR1–PR2 (push- or pullrod) |
//! | `rocker`, `rocker_axis` | PR2–RKP–DM1 (and RKP–AR1 with the bar on the rocker), RKP–RKA |
//! | `damper` | DM1–DM2 |
//! | `drop_link`, `arb_lever`, `arb_axis` | AR1–AR2, AR2–ARP, ARP–ARA (ARA when given) |
//!
//! Poses ([`PoseKind`]): `ride` (the file's reference), `bump` and `droop` (± the file's
//! analysis travel, measured as the file says), `rack_left` and `rack_right` (the rack
//! moved by the steer given, towards the car's left or right). The ride set's names are the
//! plain names (`LCA1`, `tie_rod`); every other set's carry the pose (`LCA1_bump`).

use crate::axes::CadFrame;
use crate::units::Unit;
use hardpoint_characteristics::display::shortest;
use hardpoint_kinematics::{
    Actuator, Corner, Hardpoint, LinkOn, Point, Pose, PoseError, Suspension,
};
use std::fmt::Write as _;

/// A pose of the corner to export.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PoseKind {
    /// The reference position.
    Ride,
    /// + the analysis travel.
    Bump,
    /// − the analysis travel.
    Droop,
    /// The rack moved by the steer towards the car's left.
    RackLeft,
    /// The rack moved by the steer towards the car's right.
    RackRight,
}

impl PoseKind {
    /// Every pose, in export order.
    pub const ALL: [PoseKind; 5] = [
        PoseKind::Ride,
        PoseKind::Bump,
        PoseKind::Droop,
        PoseKind::RackLeft,
        PoseKind::RackRight,
    ];

    /// `"ride"`, `"bump"`, `"droop"`, `"rack_left"`, `"rack_right"`.
    pub const fn name(self) -> &'static str {
        match self {
            PoseKind::Ride => "ride",
            PoseKind::Bump => "bump",
            PoseKind::Droop => "droop",
            PoseKind::RackLeft => "rack_left",
            PoseKind::RackRight => "rack_right",
        }
    }

    /// The suffix of this pose's names: empty for ride, else `_` and the pose.
    pub fn suffix(self) -> String {
        match self {
            PoseKind::Ride => String::new(),
            p => format!("_{}", p.name()),
        }
    }
}

/// A named point of one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedPoint {
    /// The name, with the pose's suffix.
    pub name: String,
    /// Where it is, in the export frame and unit.
    pub at: Point,
}

/// A member: a polyline through points of the same set.
#[derive(Clone, Debug, PartialEq)]
pub struct Member {
    /// The member's name, with the pose's suffix.
    pub name: String,
    /// Indices into the set's points, in order along the member.
    pub points: Vec<usize>,
}

/// The points and members of one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseSet {
    /// The corner's prefix of every name (`FL_` for a car's front left corner; empty for
    /// one corner).
    pub prefix: String,
    /// The pose.
    pub pose: PoseKind,
    /// The points.
    pub points: Vec<NamedPoint>,
    /// The members.
    pub members: Vec<Member>,
}

/// How to export.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExportOptions {
    /// The frame to write in.
    pub frame: CadFrame,
    /// The unit to write in.
    pub unit: Unit,
    /// Rack travel of the steered poses (mm).
    pub steer: f64,
}

/// Why a corner cannot be exported.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ExportError {
    /// The corner cannot be built.
    #[error("{0}")]
    Geometry(String),
    /// A pose does not solve.
    #[error("the {pose} pose ({what}) does not solve: {error}")]
    Pose {
        /// The pose.
        pose: &'static str,
        /// Its travel and steer.
        what: String,
        /// Why.
        error: String,
    },
}

fn solve(s: &Suspension, corner: &Corner, kind: PoseKind, steer: f64) -> Result<Pose, ExportError> {
    let t = s.analysis.travel;
    let (travel, rack) = match kind {
        PoseKind::Ride => (0.0, 0.0),
        PoseKind::Bump => (t, 0.0),
        PoseKind::Droop => (-t, 0.0),
        PoseKind::RackLeft => (0.0, -steer),
        PoseKind::RackRight => (0.0, steer),
    };
    corner
        .solve(travel, rack, s.analysis.travel_at)
        .map_err(|e: PoseError| ExportError::Pose {
            pose: kind.name(),
            what: format!(
                "travel {} mm, rack {} mm",
                shortest(Some(travel)),
                shortest(Some(rack))
            ),
            error: e.to_string(),
        })
}

/// The points and members of `s` in each of `poses` (see the module docs), in `opts.frame`
/// and `opts.unit`.
///
/// ```
/// use hardpoint_cad::export::{geometry, ExportOptions, PoseKind};
/// use hardpoint_cad::{CadFrame, Unit};
/// use hardpoint_kinematics::Suspension;
/// let s = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let opts = ExportOptions { frame: CadFrame::Sae, unit: Unit::Mm, steer: 20.0 };
/// let sets = geometry(&s, &[PoseKind::Ride, PoseKind::Bump], &opts)?;
/// assert_eq!(sets[0].points[0].name, "LCA1");
/// assert_eq!(sets[0].points[0].at.x, -2038.67);
/// assert_eq!(sets[1].points[2].name, "LCA3_bump");
/// assert!((sets[1].points[2].at.z - -170.0).abs() < 1e-9); // 30 mm up (SAE z is down)
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn geometry(
    s: &Suspension,
    poses: &[PoseKind],
    opts: &ExportOptions,
) -> Result<Vec<PoseSet>, ExportError> {
    geometry_named(s, "", poses, opts)
}

/// [`geometry`] with every name prefixed by `prefix` (a car's `FL_`, `RR_`).
pub fn geometry_named(
    s: &Suspension,
    prefix: &str,
    poses: &[PoseKind],
    opts: &ExportOptions,
) -> Result<Vec<PoseSet>, ExportError> {
    let corner = s
        .corner()
        .map_err(|e| ExportError::Geometry(e.to_string()))?;
    let linkage = s
        .linkage(&corner)
        .map_err(|e| ExportError::Geometry(e.to_string()))?;
    let out = CadFrame::from(s.frame).map_to(opts.frame);
    let to_cad = |p: &Point| out.apply(p) / opts.unit.mm();
    poses
        .iter()
        .map(|&kind| {
            let pose = solve(s, &corner, kind, opts.steer)?;
            let sfx = kind.suffix();
            let mut points: Vec<NamedPoint> = Vec::new();
            let mut add = |name: &str, file_frame: Point| {
                points.push(NamedPoint {
                    name: format!("{prefix}{name}{sfx}"),
                    at: to_cad(&file_frame),
                });
            };
            for h in Hardpoint::ALL {
                add(h.name(), s.to_file_frame(&pose.point(&corner, h)));
            }
            add("CP", s.to_file_frame(&pose.cp));
            if let Some(l) = &linkage {
                let moved = l.solve(&corner, &pose).map_err(|e| ExportError::Pose {
                    pose: kind.name(),
                    what: "actuation".into(),
                    error: e.to_string(),
                })?;
                if let (Some(sp), Some(a)) = (moved.spring, s.actuation) {
                    if let (Some(rod), Actuator::Rocker { rkp, rka, .. }) = (sp.rod, a.layout) {
                        add("PR1", s.to_file_frame(&rod.pr1));
                        add("PR2", s.to_file_frame(&rod.pr2));
                        add("RKP", rkp);
                        add("RKA", rka);
                    }
                    add("DM1", s.to_file_frame(&sp.dm1));
                    add("DM2", s.to_file_frame(&sp.dm2));
                }
                if let (Some(bp), Some(b)) = (moved.bar, s.anti_roll_bar) {
                    add("AR1", s.to_file_frame(&bp.ar1));
                    add("AR2", s.to_file_frame(&bp.ar2));
                    add("ARP", b.arp);
                    if let Some(ara) = b.ara {
                        add("ARA", ara);
                    }
                }
            }
            let bar_on_rocker = s.anti_roll_bar.is_some_and(|b| b.link_on == LinkOn::Rocker);
            let members = members(&points, prefix, &sfx, bar_on_rocker);
            Ok(PoseSet {
                prefix: prefix.to_string(),
                pose: kind,
                points,
                members,
            })
        })
        .collect()
}

/// The members whose points are all in `points`.
fn members(points: &[NamedPoint], prefix: &str, sfx: &str, bar_on_rocker: bool) -> Vec<Member> {
    let mut list: Vec<(&str, Vec<&str>)> = vec![
        ("LCA_front", vec!["LCA1", "LCA3"]),
        ("LCA_rear", vec!["LCA2", "LCA3"]),
        ("UCA_front", vec!["UCA1", "UCA3"]),
        ("UCA_rear", vec!["UCA2", "UCA3"]),
        ("tie_rod", vec!["TR1", "TR2"]),
        ("upright_axis", vec!["LCA3", "UCA3"]),
        ("spin_axis", vec!["SPN", "WCN"]),
        ("rod", vec!["PR1", "PR2"]),
        ("rocker", vec!["PR2", "RKP", "DM1"]),
        ("rocker_axis", vec!["RKP", "RKA"]),
        ("damper", vec!["DM1", "DM2"]),
        ("drop_link", vec!["AR1", "AR2"]),
        ("arb_lever", vec!["AR2", "ARP"]),
        ("arb_axis", vec!["ARP", "ARA"]),
    ];
    if bar_on_rocker {
        list.push(("rocker_arb_arm", vec!["RKP", "AR1"]));
    }
    let index = |n: &str| {
        let full = format!("{prefix}{n}{sfx}");
        points.iter().position(|p| p.name == full)
    };
    list.into_iter()
        .filter_map(|(name, ends)| {
            let idx: Option<Vec<usize>> = ends.iter().map(|n| index(n)).collect();
            idx.map(|points| Member {
                name: format!("{prefix}{name}{sfx}"),
                points,
            })
        })
        .collect()
}

/// The same corner on the other side of the car: the lateral coordinate of every point
/// (hardpoints, actuation, bar) negated in the file's frame.
pub fn mirrored(s: &Suspension) -> Suspension {
    let flip = |p: &Point| Point::new(p.x, -p.y, p.z);
    Suspension {
        actuation: s.actuation.map(|a| a.map(flip)),
        anti_roll_bar: s.anti_roll_bar.map(|b| b.map(flip)),
        ..s.with_hardpoints(s.hardpoints.map(flip))
    }
}

/// The four corners of a car (`front` and `rear` corner files, each with its mirror image),
/// named `FL_`, `FR_`, `RL_`, `RR_` by their side; the rear corners are not steered (their
/// `rack_left`/`rack_right` poses are left out).
pub fn car_geometry(
    front: &Suspension,
    rear: &Suspension,
    poses: &[PoseKind],
    opts: &ExportOptions,
) -> Result<Vec<PoseSet>, ExportError> {
    car_geometry_sides((front, None), (rear, None), poses, opts)
}

/// [`car_geometry`] of a car whose axles may be asymmetric: each axle's corner file and, for
/// an asymmetric axle, its other side's own corner file (`None`: the first one's mirror
/// image), as `hardpoint_car::CarFile` holds them.
pub fn car_geometry_sides(
    front: (&Suspension, Option<&Suspension>),
    rear: (&Suspension, Option<&Suspension>),
    poses: &[PoseKind],
    opts: &ExportOptions,
) -> Result<Vec<PoseSet>, ExportError> {
    let mut out = Vec::new();
    let unsteered: Vec<PoseKind> = poses
        .iter()
        .copied()
        .filter(|p| !matches!(p, PoseKind::RackLeft | PoseKind::RackRight))
        .collect();
    for (axle, (s, other), poses) in [("F", front, poses), ("R", rear, &unsteered[..])] {
        let other = other.map_or_else(|| mirrored(s), Suspension::clone);
        for c in [s.clone(), other] {
            let side = c.side().map_err(|e| ExportError::Geometry(e.to_string()))?;
            let prefix = match side {
                hardpoint_kinematics::Side::Left => format!("{axle}L_"),
                hardpoint_kinematics::Side::Right => format!("{axle}R_"),
            };
            out.extend(geometry_named(&c, &prefix, poses, opts)?);
        }
    }
    Ok(out)
}

/// The points of `sets` as CSV: a comment line naming the design (`title`), frame and unit, a header
/// `name,x (UNIT),y (UNIT),z (UNIT)` and one row per point, numbers in the shortest form that
/// reads back exactly. [`crate::import()`] reads it back.
pub fn csv(title: &str, sets: &[PoseSet], opts: &ExportOptions) -> String {
    let mut out = String::new();
    let mut poses: Vec<&str> = sets.iter().map(|p| p.pose.name()).collect();
    poses.dedup();
    let _ = writeln!(
        out,
        "# hardpoint export: {title}; frame {}; unit {}; poses {}",
        opts.frame,
        opts.unit,
        poses.join(", ")
    );
    let u = opts.unit;
    let _ = writeln!(out, "name,x ({u}),y ({u}),z ({u})");
    for p in sets.iter().flat_map(|s| &s.points) {
        let _ = writeln!(
            out,
            "{},{},{},{}",
            p.name,
            shortest(Some(p.at.x)),
            shortest(Some(p.at.y)),
            shortest(Some(p.at.z))
        );
    }
    out
}
