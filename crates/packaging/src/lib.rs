//! # hardpoint-packaging
//!
//! Whether a double-wishbone corner and its actuation package through the whole motion: over
//! a grid of travel × rack positions, the misalignment of every spherical joint and rod end,
//! the room between every link and joint and the rim, the distance between the links, the
//! intrusion into keep-out volumes fixed to the body and the side of a plane the inboard
//! points are on. Settings come from the suspension file's `[packaging]` section ([`spec`]),
//! the tube diameters from its `[members]` (as `hardpoint-loads` reads them).
//!
//! ```
//! use hardpoint_kinematics::Suspension;
//! use hardpoint_packaging::{Check, Packaging};
//! let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
//! let report = Packaging::new(&susp)?.check()?;
//! let tr2 = report
//!     .items
//!     .iter()
//!     .find(|i| i.check == Check::Misalignment && i.parts == ["TR2"])
//!     .unwrap();
//! // The tie rod's outer rod end stays within its 12° over ±30 mm and ±20 mm of rack.
//! assert!(tr2.pass && tr2.worst > 1.0 && tr2.worst < 12.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Definitions
//! All in the corner frame (x forward, y outboard, z up), millimetres and degrees; the grid's
//! poses are the solver's ([`hardpoint_kinematics::Corner::solve`]) at the file's
//! `travel_at`, and the actuation's parts are placed by
//! [`hardpoint_kinematics::Linkage::solve`].
//! * **Misalignment** of a joint: the bolt's direction is fixed in one body and the housing's
//!   axis in another; they coincide at the reference, and the misalignment is the angle between
//!   them in a pose ([`layout`] gives the default bolts). A rod end's housing is in its link,
//!   which is free to spin about its own axis; the housing takes the spin that brings it
//!   closest to the bolt, so the misalignment is the change of the bolt's angle to the link,
//!   `|∠(bolt, link) − ∠(bolt₀, link₀)|`.
//! * **Rim clearance**: the rim's inner cylinder is the surface at `rim_radius` about the spin
//!   axis, over `rim_width` about the plane `rim_offset` outboard of the wheel centre; the
//!   room of a tube is `rim_radius` less the largest distance from the spin axis of the part
//!   of the tube's axis within the rim's width, less the tube's radius (a joint: its centre and
//!   housing radius). A link or joint that is never within the rim's width in the grid is not
//!   listed.
//! * **Link clearance**: the distance between the axes of two tubes less both radii, for the
//!   pairs that share no joint and of which neither ends on an arm the other is a leg of.
//! * **Keep-out**: the largest of a tube's radius less its axis's smallest signed distance to
//!   the volume, a joint's housing radius less its centre's, and minus a point's.
//! * **Chassis side**: the largest signed distance of the named points beyond the plane.
//!
//! The model is the rigid-body kinematics of the thesis's corner (Schmid, FS-BMK, §2.1) and
//! the usual rod-end rating: a rod end or spherical bearing is rated for the angle its ball
//! may turn out of its housing's plane (catalogue misalignment angles, e.g. 12° for a rod end,
//! 10° for a spherical bearing in an upright).
#![warn(missing_docs)]

pub mod distance;
pub mod layout;
pub mod report;
pub mod spec;

pub use report::{At, Check, Item, Report};
pub use spec::{Grid, Spec, SpecError};

use distance::RimCylinder;
use hardpoint_kinematics::{
    Corner, GeometryError, LayoutError, Linkage, LinkageError, Mode, PoseError, Suspension,
    TravelAt,
};
use layout::{Layout, Placed, SLOTS, slot_name};

/// Why a packaging check cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PackagingError {
    /// The corner does not build.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// The actuation does not build.
    #[error(transparent)]
    Layout(#[from] LayoutError),
    /// A `[packaging]` or `[members]` entry is wrong.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// A pose of the grid does not assemble.
    #[error("the packaging grid reaches a pose that does not assemble: {0}")]
    Pose(#[from] PoseError),
    /// A value of a pose is not a finite number (degenerate geometry).
    #[error(
        "a packaging value at travel {travel} mm, steer {steer} mm is not a finite number: the geometry is degenerate there"
    )]
    NotFinite {
        /// Travel of the pose (mm).
        travel: f64,
        /// Rack displacement of the pose (mm).
        steer: f64,
    },
}

/// A corner prepared for its packaging check.
#[derive(Clone, Debug)]
pub struct Packaging {
    corner: Corner,
    linkage: Option<Linkage>,
    layout: Layout,
    spec: Spec,
    travel_at: TravelAt,
    mode: Mode,
}

/// What one accumulator of [`Packaging::check`] measures.
#[derive(Clone, Copy, Debug)]
enum Measure {
    Misalignment(usize),
    RimTube(usize),
    RimJoint(usize),
    Pair(usize, usize),
    KeepOut(usize),
    ChassisSide(usize),
}

/// A part named in an item: a point slot or a tube.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Part {
    Slot(usize),
    Tube(usize),
}

/// The worst value of one measure so far.
#[derive(Clone, Copy, Debug)]
struct Worst {
    value: f64,
    at: (f64, f64),
    part: Option<Part>,
}

impl Packaging {
    /// The corner, actuation, parts and `[packaging]` settings of a suspension file.
    pub fn new(susp: &Suspension) -> Result<Packaging, PackagingError> {
        let corner = susp.corner()?;
        let linkage = susp.linkage(&corner)?;
        let spec = Spec::of(susp, &susp.signs()?)?;
        let layout = Layout::new(susp, &corner, linkage.as_ref(), &spec)?;
        Ok(Packaging {
            corner,
            linkage,
            layout,
            spec,
            travel_at: susp.analysis.travel_at,
            mode: susp.analysis.mode,
        })
    }

    /// The settings in use.
    pub fn spec(&self) -> &Spec {
        &self.spec
    }

    /// Checks over another grid.
    pub fn set_grid(&mut self, grid: Grid) -> Result<(), PackagingError> {
        grid.check()?;
        self.spec.grid = grid;
        Ok(())
    }

    fn measures(&self) -> Vec<Measure> {
        let l = &self.layout;
        let mut m: Vec<Measure> = (0..l.joints.len()).map(Measure::Misalignment).collect();
        if self.spec.rim_radius.is_some() {
            m.extend((0..l.tubes.len()).map(Measure::RimTube));
            m.extend((0..l.joints.len()).map(Measure::RimJoint));
        }
        m.extend(l.pairs.iter().map(|&(i, j)| Measure::Pair(i, j)));
        m.extend((0..self.spec.keep_out.len()).map(Measure::KeepOut));
        m.extend((0..self.spec.chassis_side.len()).map(Measure::ChassisSide));
        m
    }

    /// Checks every item over the grid ([`Spec::grid`]).
    ///
    /// A pose of the grid that does not assemble (or puts the actuation past a toggle point) is
    /// an error naming it.
    pub fn check(&self) -> Result<Report, PackagingError> {
        let grid = self.spec.grid;
        let poses: Vec<(f64, f64)> = grid
            .travels()
            .flat_map(|t| grid.racks().map(move |s| (t, s)))
            .collect();
        self.check_poses(&poses)
    }

    /// Checks every item over the poses `(travel, steer)` (mm: travel measured as the file's
    /// `travel_at` says, rack displacement positive towards the vehicle's right).
    pub fn check_poses(&self, poses: &[(f64, f64)]) -> Result<Report, PackagingError> {
        let measures = self.measures();
        let mut worst: Vec<Option<Worst>> = vec![None; measures.len()];
        for &(travel, steer) in poses {
            let pose = self.corner.solve(travel, steer, self.travel_at)?;
            let at_pose = |e: LinkageError| PackagingError::Pose(e.at(travel, steer));
            let parts = match &self.linkage {
                Some(l) => Some(l.solve(&self.corner, &pose).map_err(at_pose)?),
                None => None,
            };
            let placed = Placed::new(
                &self.layout,
                &self.corner,
                &pose,
                self.linkage.as_ref(),
                parts.as_ref(),
            );
            let rim = self.spec.rim_radius.map(|radius| {
                let mid = self.spec.rim_offset;
                let half = self.spec.rim_width / 2.0;
                RimCylinder {
                    centre: pose.wcn,
                    axis: pose.axis,
                    radius,
                    lo: mid - half,
                    hi: mid + half,
                }
            });
            for (m, w) in measures.iter().zip(worst.iter_mut()) {
                let Some((value, part)) = self.measure(*m, &placed, rim.as_ref()) else {
                    continue;
                };
                if !value.is_finite() {
                    return Err(PackagingError::NotFinite { travel, steer });
                }
                let maximum = !matches!(
                    m,
                    Measure::RimTube(_) | Measure::RimJoint(_) | Measure::Pair(..)
                );
                let worse = w.is_none_or(|w| {
                    if maximum {
                        value > w.value
                    } else {
                        value < w.value
                    }
                });
                if worse {
                    *w = Some(Worst {
                        value,
                        at: (travel, steer),
                        part,
                    });
                }
            }
        }
        let items = measures
            .iter()
            .zip(worst)
            .filter_map(|(m, w)| w.map(|w| self.item(*m, w)))
            .collect();
        Ok(Report { items })
    }

    /// The value of one measure in a pose, and the part it was found at; `None` when the part
    /// is not within the rim's width.
    fn measure(
        &self,
        m: Measure,
        placed: &Placed,
        rim: Option<&RimCylinder>,
    ) -> Option<(f64, Option<Part>)> {
        let l = &self.layout;
        let at = &placed.at;
        let ends = |t: usize| {
            let [a, b] = l.tubes[t].ends;
            (&at[a], &at[b])
        };
        Some(match m {
            Measure::Misalignment(j) => (placed.misalignment(&l.joints[j]).to_degrees(), None),
            Measure::RimTube(t) => {
                let (a, b) = ends(t);
                (rim?.room(a, b)? - l.tubes[t].radius, None)
            }
            Measure::RimJoint(j) => {
                let c = &at[l.joints[j].slot];
                (rim?.room(c, c)? - l.joints[j].housing_radius, None)
            }
            Measure::Pair(i, j) => {
                let ((a0, a1), (b0, b1)) = (ends(i), ends(j));
                let d = distance::segment_segment(a0, a1, b0, b1);
                (d - l.tubes[i].radius - l.tubes[j].radius, None)
            }
            Measure::KeepOut(k) => {
                let shape = &self.spec.keep_out[k].shape;
                let mut deepest = (f64::NEG_INFINITY, None);
                let mut deeper = |x: f64, part: Part| {
                    if x > deepest.0 {
                        deepest = (x, Some(part));
                    }
                };
                for (t, tube) in l.tubes.iter().enumerate() {
                    let (a, b) = ends(t);
                    deeper(tube.radius - shape.segment_distance(a, b), Part::Tube(t));
                }
                for j in &l.joints {
                    let c = &at[j.slot];
                    deeper(
                        j.housing_radius - shape.signed_distance(c),
                        Part::Slot(j.slot),
                    );
                }
                for s in (0..SLOTS).filter(|&s| l.present[s]) {
                    deeper(-shape.signed_distance(&at[s]), Part::Slot(s));
                }
                deepest
            }
            Measure::ChassisSide(c) => {
                let plane = &self.spec.chassis_side[c];
                let mut farthest = (f64::NEG_INFINITY, None);
                for s in (0..SLOTS).filter(|&s| l.present[s]) {
                    if plane.points.iter().any(|p| p == slot_name(s)) {
                        let x = plane.normal.dot(&(at[s] - plane.point));
                        if x > farthest.0 {
                            farthest = (x, Some(Part::Slot(s)));
                        }
                    }
                }
                farthest
            }
        })
    }

    fn item(&self, m: Measure, w: Worst) -> Item {
        let l = &self.layout;
        let tube = |t: usize| l.tubes[t].member.key().to_string();
        let joint = |j: usize| slot_name(l.joints[j].slot).to_string();
        let part = |p: Option<Part>| match p {
            Some(Part::Slot(s)) => slot_name(s).to_string(),
            Some(Part::Tube(t)) => tube(t),
            None => String::new(),
        };
        let (check, parts, limit) = match m {
            Measure::Misalignment(j) => (Check::Misalignment, vec![joint(j)], l.joints[j].limit),
            Measure::RimTube(t) => (Check::RimClearance, vec![tube(t)], self.spec.rim_clearance),
            Measure::RimJoint(j) => (Check::RimClearance, vec![joint(j)], self.spec.rim_clearance),
            Measure::Pair(i, j) => (
                Check::LinkClearance,
                vec![tube(i), tube(j)],
                self.spec.link_clearance,
            ),
            Measure::KeepOut(k) => {
                let k = &self.spec.keep_out[k];
                (Check::KeepOut, vec![k.name.clone(), part(w.part)], k.limit)
            }
            Measure::ChassisSide(c) => (
                Check::ChassisSide,
                vec![self.spec.chassis_side[c].name.clone(), part(w.part)],
                0.0,
            ),
        };
        let pass = if check.is_minimum() {
            w.value >= limit
        } else {
            w.value <= limit
        };
        Item {
            check,
            parts,
            worst: w.value,
            limit,
            pass,
            at: At {
                travel: w.at.0,
                steer: w.at.1,
                mode: self.mode,
            },
        }
    }
}
