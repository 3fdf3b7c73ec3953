//! # hardpoint-loads
//!
//! Member forces of a double-wishbone corner with its actuation under tyre loads (the static
//! equilibrium of [`statics`]), the safety factors of its tubes ([`strength`]) and of its rod
//! ends' and bearings' rated loads ([`rating`]), and each member's worst case ([`worst()`]), for
//! the load cases of a suspension file ([`case`]).
//!
//! ```
//! use hardpoint_kinematics::Suspension;
//! use hardpoint_loads::{Loads, Member};
//! let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
//! let loads = Loads::new(&susp)?;
//! let bump = &loads.cases()[0]; // the default "bump 3 g"
//! let f = loads.solve(bump)?;
//! // Under a vertical load the pushrod is in compression.
//! assert!(f.forces.get(Member::Rod).unwrap().axial < 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! All forces are in N, positive in tension for members; points and vectors in the corner
//! frame (x forward, y outboard, z up) unless said otherwise; [`Loads::to_file_frame`] maps
//! points and forces back to the file's frame.
#![warn(missing_docs)]

mod arm;
pub mod case;
pub mod rating;
pub mod statics;
pub mod strength;
pub mod worst;

pub use case::{CaseError, LoadCase};
pub use statics::{Forces, Member, MemberForce, PivotReaction, StaticsError};
use strength::Section;
pub use strength::{Factor, Safety, TARGET_FACTOR, Tube};
pub use worst::{Worst, worst};

use hardpoint_kinematics::{
    Corner, GeometryError, Linkage, Mode, Point, PoseError, Suspension, TravelAt,
};

/// Why the loads of a file or case cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The corner does not build.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A load case or member entry is wrong.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The case's pose does not assemble.
    #[error(transparent)]
    Pose(#[from] PoseError),
    /// The equilibrium has no solution.
    #[error(transparent)]
    Statics(#[from] StaticsError),
}

/// A suspension ready for its load cases.
#[derive(Clone, Debug)]
pub struct Loads {
    susp: Suspension,
    corner: Corner,
    linkage: Option<Linkage>,
    cases: Vec<LoadCase>,
    tubes: Vec<(Member, Tube)>,
    /// Rated loads of the members' end bearings (N).
    ratings: Vec<(Member, f64)>,
    /// The members with a tube or a rating, in [`Member::ALL`] order, with both.
    strength: Vec<(Member, Option<Section>, Option<f64>)>,
    /// Torsional rate of the bar (N·mm/rad).
    bar_rate: f64,
}

/// One case's result.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseResult {
    /// The travel of the case's pose (mm, as the file's `travel_at` says): the case's own, or
    /// the one found from its roll angle.
    pub travel: f64,
    /// The forces.
    pub forces: Forces,
    /// The safety factors of each member with a tube or a rated load, in [`Member::ALL`]
    /// order.
    pub safety: Vec<(Member, Safety)>,
}

impl Loads {
    /// The corner, linkage, load cases and tubes of a suspension file.
    pub fn new(susp: &Suspension) -> Result<Loads, LoadError> {
        let corner = susp.corner()?;
        let linkage = susp.linkage(&corner).map_err(GeometryError::from)?;
        let tubes = strength::tubes(susp)?;
        let ratings = rating::ratings(susp)?;
        let strength = Member::ALL
            .into_iter()
            .filter_map(|m| {
                let tube = tubes
                    .iter()
                    .find(|(k, _)| *k == m)
                    .map(|(_, t)| Section::of(t));
                let rated = ratings.iter().find(|(k, _)| *k == m).map(|(_, r)| *r);
                (tube.is_some() || rated.is_some()).then_some((m, tube, rated))
            })
            .collect();
        Ok(Loads {
            cases: case::cases(susp)?,
            tubes,
            ratings,
            strength,
            bar_rate: susp
                .anti_roll_bar
                .map_or(0.0, |b| b.rate * 1000.0 * 180.0 / std::f64::consts::PI),
            susp: susp.clone(),
            corner,
            linkage,
        })
    }

    /// The actuation and anti-roll bar the forces act through, if the file has them (corner
    /// frame): e.g. [`Linkage::bar_axis`], the axis [`Forces::bar_torque`] is about.
    pub fn linkage(&self) -> Option<&Linkage> {
        self.linkage.as_ref()
    }

    /// The load cases (the file's, or the defaults).
    pub fn cases(&self) -> &[LoadCase] {
        &self.cases
    }

    /// The tubes of the members.
    pub fn tubes(&self) -> &[(Member, Tube)] {
        &self.tubes
    }

    /// The rated loads of the members' end bearings (N; only the members the file rates).
    pub fn ratings(&self) -> &[(Member, f64)] {
        &self.ratings
    }

    /// Solves one case: the pose at its travel and steer (the file's travel measure and mode:
    /// in roll mode the opposite wheel at the opposite travel twists the bar) or the roll-mode
    /// pose at its roll angle, then the equilibrium.
    pub fn solve(&self, case: &LoadCase) -> Result<CaseResult, LoadError> {
        self.solve_at(&[case]).map(|mut r| r.remove(0))
    }

    /// Solves every case; the cases at one pose share its solve and one factorisation of the
    /// equilibrium. The results in the order of `cases`; the first error stops.
    pub fn solve_all(&self, cases: &[LoadCase]) -> Result<Vec<CaseResult>, LoadError> {
        let Some(first) = cases.first() else {
            return Ok(vec![]);
        };
        let same_pose = |a: &LoadCase, b: &LoadCase| {
            a.steer == b.steer
                && match (a.roll, b.roll) {
                    (None, None) => a.travel == b.travel,
                    (Some(x), Some(y)) => x == y,
                    _ => false,
                }
        };
        if cases.iter().all(|c| same_pose(c, first)) {
            // One pose (the defaults' case): no regrouping of the results.
            return self.solve_at(&cases.iter().collect::<Vec<_>>());
        }
        let mut out: Vec<Option<CaseResult>> = vec![None; cases.len()];
        for i in 0..cases.len() {
            if out[i].is_some() {
                continue;
            }
            let same: Vec<usize> = (i..cases.len())
                .filter(|&j| same_pose(&cases[j], &cases[i]))
                .collect();
            let group: Vec<&LoadCase> = same.iter().map(|&j| &cases[j]).collect();
            for (j, r) in same.iter().zip(self.solve_at(&group)?) {
                out[*j] = Some(r);
            }
        }
        Ok(out.into_iter().flatten().collect())
    }

    /// The cases `cases`, all at the pose of the first.
    fn solve_at(&self, cases: &[&LoadCase]) -> Result<Vec<CaseResult>, LoadError> {
        let steer = cases[0].steer;
        let at: TravelAt = self.susp.analysis.travel_at;
        // A roll case brings its opposite wheel; otherwise it is solved when the bar needs it.
        let (travel, pose, rolled) = match cases[0].roll {
            Some(roll) => {
                let p = self.corner.solve_roll(roll, steer, at)?;
                (p.travel, p.pose, Some(p.other))
            }
            None => {
                let travel = cases[0].travel;
                (travel, self.corner.solve(travel, steer, at)?, None)
            }
        };
        let other_travel = match self.susp.analysis.mode {
            Mode::Roll => -travel,
            Mode::Bump => travel,
        };
        let rack = -self.corner.rack_outboard(steer);
        let linkage_error = |e: hardpoint_kinematics::LinkageError| e.at(travel, steer);
        let (parts, twist) = match &self.linkage {
            None => (None, 0.0),
            Some(l) => {
                let this = l.solve(&self.corner, &pose).map_err(linkage_error)?;
                let twist = match this.bar {
                    // At the reference both levers are where the file puts them.
                    None => 0.0,
                    Some(_) if travel == 0.0 && steer == 0.0 => 0.0,
                    Some(b) => {
                        let other = match rolled {
                            Some(o) => o,
                            None => self.corner.solve_rack(other_travel, rack, at)?,
                        };
                        let o = l.solve(&self.corner, &other).map_err(linkage_error)?;
                        o.bar.map_or(0.0, |ob| b.lever_angle - ob.lever_angle)
                    }
                };
                (Some(this), twist)
            }
        };
        Ok(statics::solve_each(
            &self.corner,
            &self.susp.vehicle,
            self.linkage.as_ref(),
            &pose,
            parts.as_ref(),
            (twist, self.bar_rate),
            cases,
            |forces| CaseResult {
                travel,
                safety: self.safety(&forces),
                forces,
            },
        )?)
    }

    /// The factors of each member of `forces` with a tube or a rating, in [`Member::ALL`]
    /// order.
    fn safety(&self, forces: &Forces) -> Vec<(Member, Safety)> {
        let mut out = Vec::with_capacity(self.strength.len());
        // Both lists are in `Member::ALL` order (the order of `Member`): one walk through the
        // forces.
        let mut members = forces.members.iter().peekable();
        for (m, section, rated) in &self.strength {
            while members.next_if(|f| f.member < *m).is_some() {}
            let Some(f) = members.next_if(|f| f.member == *m) else {
                continue;
            };
            let s = section.map_or_else(Safety::default, |t| t.safety(f));
            let s = match rated.and_then(|r| Some((r, rating::bearing_load(forces, *m)?))) {
                Some((r, load)) => s.with_rating(r, load),
                None => s,
            };
            out.push((*m, s));
        }
        out
    }

    /// A corner-frame point in the file's frame.
    pub fn to_file_frame(&self, p: &Point) -> Point {
        self.susp.to_file_frame(p)
    }
}

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
