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
//! [`hardpoint_kinematics::Linkage::place`].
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
    Corner, GeometryError, LayoutError, Linkage, Mode, Pose, PoseError, Suspension, TravelAt,
};
use layout::{Layout, Moved, Placed, SLOTS, slot_name};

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

/// The worst value of every measure so far.
struct Scan {
    worst: Vec<Option<Worst>>,
    /// Whether the worst of each measure is its largest value (else its smallest).
    maximum: Vec<bool>,
    /// Whether every value seen was finite.
    finite: bool,
}

impl Scan {
    /// Measure `k` has `value` at the pose `at`.
    #[inline]
    fn see(
        &mut self,
        k: usize,
        value: f64,
        at: (f64, f64),
        part: Option<Part>,
        tilt: Option<layout::Tilt>,
    ) {
        self.finite &= value.is_finite();
        let maximum = self.maximum[k];
        let w = &mut self.worst[k];
        let worse = match w {
            None => true,
            Some(w) if maximum => value > w.value,
            Some(w) => value < w.value,
        };
        if worse {
            *w = Some(Worst {
                value,
                tilt,
                at,
                part,
            });
        }
    }
}

/// The worst value of one measure so far.
#[derive(Clone, Copy, Debug)]
struct Worst {
    /// The value, or for a misalignment [`layout::Tilt::key`] of `tilt`.
    value: f64,
    tilt: Option<layout::Tilt>,
    at: (f64, f64),
    part: Option<Part>,
}

impl Worst {
    /// The value in the check's unit (a misalignment in degrees).
    fn reported(&self) -> f64 {
        match self.tilt {
            Some(t) => t.radians().to_degrees(),
            None => self.value,
        }
    }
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
        self.check_poses(&self.grid_poses())
    }

    /// Checks every item over the poses `(travel, steer)` (mm: travel measured as the file's
    /// `travel_at` says, rack displacement positive towards the vehicle's right).
    pub fn check_poses(&self, poses: &[(f64, f64)]) -> Result<Report, PackagingError> {
        let (measures, worst) = self.scan(poses, &Check::ALL)?;
        let items = measures
            .iter()
            .zip(worst)
            .filter_map(|(m, w)| w.map(|w| self.item(*m, w)))
            .collect();
        Ok(Report { items })
    }

    /// The smallest margin ([`Item::margin`]: the room left to the limit, ≥ 0 where it passes)
    /// of each of `checks` over the grid: what [`Packaging::check`] would report as the worst
    /// item of each, without naming the items. `None` for a check with no item.
    pub fn margins(&self, checks: &[Check]) -> Result<Vec<Option<f64>>, PackagingError> {
        let (measures, worst) = self.scan(&self.grid_poses(), checks)?;
        let mut out = vec![None; checks.len()];
        for (m, w) in measures.iter().zip(worst) {
            let (Some(w), (check, limit)) = (w, self.check_and_limit(*m)) else {
                continue;
            };
            let value = w.reported();
            let margin = if check.is_minimum() {
                value - limit
            } else {
                limit - value
            };
            for (o, c) in out.iter_mut().zip(checks) {
                if *c == check {
                    *o = Some(o.map_or(margin, |x: f64| x.min(margin)));
                }
            }
        }
        Ok(out)
    }

    /// The same settings (the `[packaging]` and `[members]` sections as already read, and the
    /// grid in use) for `susp`: the same file with other hardpoints, e.g. an optimiser's
    /// design. Reading the settings again is what [`Packaging::new`] spends most of its time on.
    pub fn with_design(&self, susp: &Suspension) -> Result<Packaging, PackagingError> {
        let corner = susp.corner()?;
        let linkage = susp.linkage(&corner)?;
        let layout = Layout::new(susp, &corner, linkage.as_ref(), &self.spec)?;
        Ok(Packaging {
            corner,
            linkage,
            layout,
            spec: self.spec.clone(),
            travel_at: self.travel_at,
            mode: self.mode,
        })
    }

    /// The poses of the grid in use, travel-major.
    fn grid_poses(&self) -> Vec<(f64, f64)> {
        let grid = self.spec.grid;
        grid.travels()
            .flat_map(|t| grid.racks().map(move |s| (t, s)))
            .collect()
    }

    /// The measures of the corner and the worst value over `poses` of each that belongs to one
    /// of `checks` (`None` for the others, and for one that never applied, e.g. a tube never
    /// within the rim's width).
    fn scan(
        &self,
        poses: &[(f64, f64)],
        checks: &[Check],
    ) -> Result<(Vec<Measure>, Vec<Option<Worst>>), PackagingError> {
        let wanted = Check::ALL.map(|c| checks.contains(&c));
        let measures = self.measures();
        let mut scan = Scan {
            worst: vec![None; measures.len()],
            maximum: measures
                .iter()
                .map(|m| {
                    !matches!(
                        m,
                        Measure::RimTube(_) | Measure::RimJoint(_) | Measure::Pair(..)
                    )
                })
                .collect(),
            finite: true,
        };
        let mut previous: Option<Placed> = None;
        for &(travel, steer) in poses {
            let (pose, placed) = self.solve_at(travel, steer)?;
            let moved = previous.as_ref().map(|q| placed.moved_since(q));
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
            self.scan_pose(
                &placed,
                moved.as_ref(),
                rim.as_ref(),
                (travel, steer),
                wanted,
                &mut scan,
            );
            if !scan.finite {
                return Err(PackagingError::NotFinite { travel, steer });
            }
            previous = Some(placed);
        }
        Ok((measures, scan.worst))
    }

    /// The parts of the corner: its tubes with their radii, its joints, the pairs of tubes
    /// whose distance is checked, the reference positions of the points.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Where every part is in the pose `(travel, steer)` (mm, as [`Packaging::check_poses`]
    /// takes them): the points the check measures, e.g. to draw the tubes of
    /// [`Packaging::layout`] at an item's worst pose ([`At`]).
    ///
    /// A pose that does not assemble (or puts the actuation past a toggle point) is an error
    /// naming it.
    pub fn place(&self, travel: f64, steer: f64) -> Result<Placed, PackagingError> {
        self.solve_at(travel, steer).map(|(_, placed)| placed)
    }

    /// The solved pose `(travel, steer)` and the parts placed in it.
    fn solve_at(&self, travel: f64, steer: f64) -> Result<(Pose, Placed), PackagingError> {
        let pose = self.corner.solve(travel, steer, self.travel_at)?;
        let placed = Placed::new(&self.layout, &self.corner, &pose, self.linkage.as_ref())
            .map_err(|e| PackagingError::Pose(e.at(travel, steer)))?;
        Ok((pose, placed))
    }

    /// Every measure of one pose into `scan`, in the order of [`Packaging::measures`].
    ///
    /// `moved` is what moved since the previous pose scanned: a misalignment or a pair
    /// distance of parts none of which moved is the value that pose had, not a new worst
    /// (the worst is the first pose of the extreme value), and is not computed again.
    /// `wanted` says which of [`Check::ALL`] to measure (an optimiser enforces a few).
    fn scan_pose(
        &self,
        placed: &Placed,
        moved: Option<&Moved>,
        rim: Option<&RimCylinder>,
        at: (f64, f64),
        wanted: [bool; Check::ALL.len()],
        scan: &mut Scan,
    ) {
        let l = &self.layout;
        let p = &placed.at;
        let ends = |t: &layout::Tube| (&p[t.ends[0]], &p[t.ends[1]]);
        // `Check::ALL` lists the checks in their declaration order.
        let want = |c: Check| wanted[c as usize];
        let mut k = 0;
        for joint in &l.joints {
            if want(Check::Misalignment) && moved.is_none_or(|m| m.joint(joint)) {
                let tilt = placed.misalignment(joint);
                scan.see(k, tilt.key(), at, None, Some(tilt));
            }
            k += 1;
        }
        if let Some(rim) = rim {
            if want(Check::RimClearance) {
                for (i, tube) in l.tubes.iter().enumerate() {
                    let (a, b) = ends(tube);
                    if let Some(room) = rim.room(a, b) {
                        scan.see(k + i, room - tube.radius, at, None, None);
                    }
                }
                for (i, joint) in l.joints.iter().enumerate() {
                    if let Some(room) = rim.point_room(&p[joint.slot]) {
                        let k = k + l.tubes.len() + i;
                        scan.see(k, room - joint.housing_radius, at, None, None);
                    }
                }
            }
            k += l.tubes.len() + l.joints.len();
        }
        for &(i, j) in &l.pairs {
            let (ti, tj) = (&l.tubes[i], &l.tubes[j]);
            if want(Check::LinkClearance) && moved.is_none_or(|m| m.tube(ti) || m.tube(tj)) {
                let ((a0, a1), (b0, b1)) = (ends(ti), ends(tj));
                let d = distance::segment_segment(a0, a1, b0, b1);
                scan.see(k, d - ti.radius - tj.radius, at, None, None);
            }
            k += 1;
        }
        if want(Check::KeepOut) {
            for keep in &self.spec.keep_out {
                let shape = &keep.shape;
                let mut deepest = (f64::NEG_INFINITY, None);
                let mut deeper = |x: f64, part: Part| {
                    if x > deepest.0 {
                        deepest = (x, Some(part));
                    }
                };
                // Each point's signed distance once: the points, the joints' centres and, for a
                // plane (linear along a segment), the tubes' ends.
                let mut sd = [0.0; SLOTS];
                for s in (0..SLOTS).filter(|&s| l.present[s]) {
                    sd[s] = shape.signed_distance(&p[s]);
                    deeper(-sd[s], Part::Slot(s));
                }
                for j in &l.joints {
                    deeper(j.housing_radius - sd[j.slot], Part::Slot(j.slot));
                }
                let plane = matches!(shape, distance::Shape::Plane { .. });
                for (t, tube) in l.tubes.iter().enumerate() {
                    let d = if plane {
                        sd[tube.ends[0]].min(sd[tube.ends[1]])
                    } else {
                        let (a, b) = ends(tube);
                        shape.segment_distance(a, b)
                    };
                    deeper(tube.radius - d, Part::Tube(t));
                }
                scan.see(k, deepest.0, at, deepest.1, None);
                k += 1;
            }
        } else {
            k += self.spec.keep_out.len();
        }
        if want(Check::ChassisSide) {
            for (plane, slots) in self.spec.chassis_side.iter().zip(&l.chassis_side) {
                let mut farthest = (f64::NEG_INFINITY, None);
                for &s in slots {
                    let x = plane.normal.dot(&(p[s] - plane.point));
                    if x > farthest.0 {
                        farthest = (x, Some(Part::Slot(s)));
                    }
                }
                scan.see(k, farthest.0, at, farthest.1, None);
                k += 1;
            }
        } else {
            k += l.chassis_side.len();
        }
        debug_assert_eq!(k, scan.worst.len());
    }

    /// The check a measure belongs to and its limit.
    fn check_and_limit(&self, m: Measure) -> (Check, f64) {
        let l = &self.layout;
        match m {
            Measure::Misalignment(j) => (Check::Misalignment, l.joints[j].limit),
            Measure::RimTube(_) | Measure::RimJoint(_) => {
                (Check::RimClearance, self.spec.rim_clearance)
            }
            Measure::Pair(..) => (Check::LinkClearance, self.spec.link_clearance),
            Measure::KeepOut(k) => (Check::KeepOut, self.spec.keep_out[k].limit),
            Measure::ChassisSide(_) => (Check::ChassisSide, 0.0),
        }
    }

    fn item(&self, m: Measure, w: Worst) -> Item {
        let value = w.reported();
        let (check, limit) = self.check_and_limit(m);
        let l = &self.layout;
        let tube = |t: usize| l.tubes[t].member.key().to_string();
        let joint = |j: usize| slot_name(l.joints[j].slot).to_string();
        let part = |p: Option<Part>| match p {
            Some(Part::Slot(s)) => slot_name(s).to_string(),
            Some(Part::Tube(t)) => tube(t),
            None => String::new(),
        };
        let parts = match m {
            Measure::Misalignment(j) | Measure::RimJoint(j) => vec![joint(j)],
            Measure::RimTube(t) => vec![tube(t)],
            Measure::Pair(i, j) => vec![tube(i), tube(j)],
            Measure::KeepOut(k) => vec![self.spec.keep_out[k].name.clone(), part(w.part)],
            Measure::ChassisSide(c) => {
                vec![self.spec.chassis_side[c].name.clone(), part(w.part)]
            }
        };
        let pass = if check.is_minimum() {
            value >= limit
        } else {
            value <= limit
        };
        Item {
            check,
            parts,
            worst: value,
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

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;

#[cfg(test)]
mod tests {
    use super::*;
    use hardpoint_kinematics::Hardpoint;
    use layout::hp;

    fn example() -> Packaging {
        let susp = Suspension::load("../../examples/vulpes-r/suspension.toml").unwrap();
        Packaging::new(&susp).unwrap()
    }

    #[test]
    fn place_puts_the_parts_where_the_solver_puts_the_pose() {
        let p = example();
        let at_ref = p.place(0.0, 0.0).unwrap();
        for s in (0..SLOTS).filter(|&s| p.layout().present[s]) {
            let d = (at_ref.at[s] - p.layout().reference[s]).norm();
            assert!(d < 1e-6, "{} moved {d} mm at the reference", slot_name(s));
        }
        let pose = p.corner.solve(25.0, -12.0, p.travel_at).unwrap();
        let placed = p.place(25.0, -12.0).unwrap();
        assert_eq!(placed.at[hp(Hardpoint::Lca3)], pose.lca3);
        assert_eq!(placed.at[hp(Hardpoint::Tr1)], pose.tr1);
        // The example's tubes: four legs, tie rod, rod, spring-damper, drop link, each with
        // its radius.
        assert_eq!(p.layout().tubes.len(), 8);
        assert!(p.layout().tubes.iter().all(|t| t.radius > 0.0));
    }

    #[test]
    fn place_names_a_pose_that_does_not_assemble() {
        let p = example();
        assert!(matches!(p.place(1e4, 0.0), Err(PackagingError::Pose(_))));
    }
}
