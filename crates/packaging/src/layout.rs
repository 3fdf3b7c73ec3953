//! The parts of a corner that package: its tubes (wishbone legs, tie rod, rod, spring-damper,
//! drop link), its joints, and what each is fixed to; and where they are in a solved pose.
//!
//! Default bolt directions (every one can be set in `[packaging.joints]`):
//! * the outboard ball joints LCA3 and UCA3 (spherical bearings): along their arm's pivot axis
//!   (LCA1 → LCA2, UCA1 → UCA2), the bolt fixed in the arm, the housing in the upright;
//! * the rod ends at the ends of the links (tie rod, rod, spring-damper, drop link): square to
//!   the link at the reference, in the plane of the link and the axis of the body the bolt is
//!   fixed in (an arm's pivot axis, the kingpin LCA3 → UCA3 for the upright, the rocker's or
//!   the bar's axis); a link end on the chassis or the rack takes the axis of the body at the
//!   link's other end, and the body vertical when that is the chassis too.

use crate::spec::{DEFAULT_ROD_END_HOUSING, DEFAULT_SPHERICAL_HOUSING, JointSpec, Spec, SpecError};
use hardpoint_kinematics::motion::{Rotation, body_rotation};
use hardpoint_kinematics::{
    Actuator, Body, Corner, Hardpoint, LinkOn, LinkPoint, Linkage, LinkageError, Point, Pose,
    Suspension,
};
use hardpoint_loads::Member;
use nalgebra::Matrix3;

/// What a part is fixed to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mount {
    /// The chassis (does not move).
    Chassis,
    /// The steering rack (translates: does not turn).
    Rack,
    /// An arm or the upright.
    Body(Body),
    /// The rocker.
    Rocker,
    /// This side's lever of the anti-roll bar.
    Lever,
}

/// The points of a corner a part can end at: the ten hardpoints, then the actuation's.
pub const LINK_POINTS: [LinkPoint; 10] = [
    LinkPoint::Pr1,
    LinkPoint::Pr2,
    LinkPoint::Rkp,
    LinkPoint::Rka,
    LinkPoint::Dm1,
    LinkPoint::Dm2,
    LinkPoint::Ar1,
    LinkPoint::Ar2,
    LinkPoint::Arp,
    LinkPoint::Ara,
];

/// Number of point slots: hardpoints then link points.
pub const SLOTS: usize = 20;

/// The slot of a hardpoint.
pub const fn hp(h: Hardpoint) -> usize {
    h.index()
}

/// The slot of a link point.
pub fn lp(p: LinkPoint) -> usize {
    10 + LINK_POINTS.iter().position(|&q| q == p).unwrap_or(0)
}

/// The name of a slot.
pub fn slot_name(i: usize) -> &'static str {
    if i < 10 {
        Hardpoint::ALL[i].name()
    } else {
        LINK_POINTS[i - 10].name()
    }
}

/// A tube between two point slots.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tube {
    /// The member it is.
    pub member: Member,
    /// Its end slots.
    pub ends: [usize; 2],
    /// What each end is fixed to.
    pub mounts: [Mount; 2],
    /// The arm it is a leg of, if any.
    pub owner: Option<Body>,
    /// Outer radius (mm).
    pub radius: f64,
}

/// What a joint's housing is fixed to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Housing {
    /// A rigid body (the upright, for LCA3 and UCA3).
    Mount(Mount),
    /// The link whose end it is, free to spin about its own axis: the housing takes the spin
    /// closest to the bolt, and the misalignment is the change of the bolt's angle to the link.
    Link {
        /// The slot of the link's other end.
        other: usize,
        /// The bolt's angle to the link at the reference.
        angle0: Tilt,
    },
}

/// A spherical joint or rod end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// Its slot (its centre).
    pub slot: usize,
    /// What the bolt is fixed to.
    pub bolt_mount: Mount,
    /// The bolt direction at the reference (unit, corner frame).
    pub bolt: Point,
    /// What the housing is fixed to.
    pub housing: Housing,
    /// Misalignment limit (deg).
    pub limit: f64,
    /// Housing radius (mm).
    pub housing_radius: f64,
}

/// The packaging parts of one corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Which slots the corner has.
    pub present: [bool; SLOTS],
    /// The tubes.
    pub tubes: Vec<Tube>,
    /// The joints.
    pub joints: Vec<Joint>,
    /// The pairs of tubes whose distance is checked: those that share no end and of which
    /// neither ends on an arm the other is a leg of.
    pub pairs: Vec<(usize, usize)>,
    /// The reference positions of the slots (corner frame; zero where absent).
    pub reference: [Point; SLOTS],
    /// The slots of each of the spec's chassis-side planes.
    pub chassis_side: Vec<Vec<usize>>,
}

impl Layout {
    /// The parts of `susp`'s corner (`corner` and `linkage` prepared from it), with the tube
    /// diameters of `hardpoint-loads` (`[members]`) and the joints' settings of `spec`.
    pub fn new(
        susp: &Suspension,
        corner: &Corner,
        linkage: Option<&Linkage>,
        spec: &Spec,
    ) -> Result<Layout, SpecError> {
        use Hardpoint::*;
        let signs = susp.signs().map_err(|e| err("hardpoints", e.to_string()))?;
        let mut reference = [Point::zeros(); SLOTS];
        let mut present = [false; SLOTS];
        for h in Hardpoint::ALL {
            reference[hp(h)] = corner.reference()[h];
            present[hp(h)] = true;
        }
        let mut put = |p: LinkPoint, q: &Point| {
            reference[lp(p)] = signs.apply(q);
            present[lp(p)] = true;
        };
        // At most one tube per member, one joint per slot, one pair per two tubes: sized once
        // (an optimiser lays out every design).
        let mut tubes = Vec::with_capacity(Member::ALL.len());
        // The tubes of `hardpoint-loads` (the spring-damper is not one of them).
        let members = hardpoint_loads::strength::tubes(susp).map_err(|e| err(e.key, e.message))?;
        let radius = |m: Member| {
            members
                .iter()
                .find(|(k, _)| *k == m)
                .map_or(spec.damper_diameter, |(_, t)| t.outer_diameter)
                / 2.0
        };
        let mut tube = |member, a, b, mounts, owner| -> Result<(), SpecError> {
            tubes.push(Tube {
                member,
                ends: [a, b],
                mounts,
                owner,
                radius: radius(member),
            });
            Ok(())
        };
        let (lca, uca, up) = (
            Mount::Body(Body::Lca),
            Mount::Body(Body::Uca),
            Mount::Body(Body::Upright),
        );
        let leg = [Mount::Chassis, Mount::Chassis];
        tube(Member::LcaFront, hp(Lca1), hp(Lca3), leg, Some(Body::Lca))?;
        tube(Member::LcaRear, hp(Lca2), hp(Lca3), leg, Some(Body::Lca))?;
        tube(Member::UcaFront, hp(Uca1), hp(Uca3), leg, Some(Body::Uca))?;
        tube(Member::UcaRear, hp(Uca2), hp(Uca3), leg, Some(Body::Uca))?;
        tube(Member::TieRod, hp(Tr1), hp(Tr2), [Mount::Rack, up], None)?;
        if let Some(a) = &susp.actuation {
            match a.layout {
                Actuator::Rocker {
                    rod_on,
                    pr1,
                    pr2,
                    rkp,
                    rka,
                    dm1,
                    dm2,
                } => {
                    for (p, q) in [
                        (LinkPoint::Pr1, pr1),
                        (LinkPoint::Pr2, pr2),
                        (LinkPoint::Rkp, rkp),
                        (LinkPoint::Rka, rka),
                        (LinkPoint::Dm1, dm1),
                        (LinkPoint::Dm2, dm2),
                    ] {
                        put(p, &q);
                    }
                    let rod = [Mount::Body(rod_on), Mount::Rocker];
                    tube(
                        Member::Rod,
                        lp(LinkPoint::Pr1),
                        lp(LinkPoint::Pr2),
                        rod,
                        None,
                    )?;
                    let damper = [Mount::Rocker, Mount::Chassis];
                    tube(
                        Member::Damper,
                        lp(LinkPoint::Dm1),
                        lp(LinkPoint::Dm2),
                        damper,
                        None,
                    )?;
                }
                Actuator::Direct {
                    damper_on,
                    dm1,
                    dm2,
                } => {
                    put(LinkPoint::Dm1, &dm1);
                    put(LinkPoint::Dm2, &dm2);
                    let damper = [Mount::Body(damper_on), Mount::Chassis];
                    tube(
                        Member::Damper,
                        lp(LinkPoint::Dm1),
                        lp(LinkPoint::Dm2),
                        damper,
                        None,
                    )?;
                }
            }
        }
        if let Some(b) = &susp.anti_roll_bar {
            put(LinkPoint::Ar1, &b.ar1);
            put(LinkPoint::Ar2, &b.ar2);
            put(LinkPoint::Arp, &b.arp);
            if let Some(ara) = &b.ara {
                put(LinkPoint::Ara, ara);
            }
            let on = match b.link_on {
                LinkOn::Rocker => Mount::Rocker,
                LinkOn::Lca => lca,
                LinkOn::Uca => uca,
            };
            let link = [on, Mount::Lever];
            tube(
                Member::DropLink,
                lp(LinkPoint::Ar1),
                lp(LinkPoint::Ar2),
                link,
                None,
            )?;
        }
        // The axis a mount's bolts default to.
        let axis_of = |m: Mount| -> Option<Point> {
            let r = &reference;
            let unit = |a: usize, b: usize| (r[b] - r[a]).normalize();
            match m {
                Mount::Body(Body::Lca) => Some(unit(hp(Lca1), hp(Lca2))),
                Mount::Body(Body::Uca) => Some(unit(hp(Uca1), hp(Uca2))),
                Mount::Body(Body::Upright) => Some(unit(hp(Lca3), hp(Uca3))),
                Mount::Rocker => linkage.and_then(|l| l.rocker_axis()).map(|a| a.1),
                Mount::Lever => linkage.and_then(|l| l.bar_axis()).map(|a| a.1),
                Mount::Chassis | Mount::Rack => None,
            }
        };
        let mut joints = Vec::with_capacity(SLOTS);
        for (h, arm) in [(Lca3, Body::Lca), (Uca3, Body::Uca)] {
            let name = h.name();
            let js = spec.joints.get(name).copied().unwrap_or_default();
            joints.push(Joint {
                slot: hp(h),
                bolt_mount: Mount::Body(arm),
                bolt: js.bolt.or(axis_of(Mount::Body(arm))).unwrap_or(Point::z()),
                housing: Housing::Mount(up),
                limit: js.limit.unwrap_or(spec.spherical_limit),
                housing_radius: js.housing_radius.unwrap_or(DEFAULT_SPHERICAL_HOUSING),
            });
        }
        for t in &tubes {
            if t.owner.is_some() {
                continue;
            }
            for end in 0..2 {
                let (slot, other) = (t.ends[end], t.ends[1 - end]);
                let name = slot_name(slot);
                let js: JointSpec = spec.joints.get(name).copied().unwrap_or_default();
                let along = reference[other] - reference[slot];
                if along.norm().is_nan() || along.norm() < 1e-6 {
                    return Err(err(
                        format!("packaging.joints.{name}"),
                        format!(
                            "coincides with {}: the link has no length",
                            slot_name(other)
                        ),
                    ));
                }
                let link = along.normalize();
                let bolt = match js.bolt {
                    Some(b) => b,
                    None => {
                        let m = axis_of(t.mounts[end])
                            .or(axis_of(t.mounts[1 - end]))
                            .unwrap_or(Point::z());
                        let square = m - link * m.dot(&link);
                        if square.norm() < 1e-6 {
                            return Err(err(
                                format!("packaging.joints.{name}.bolt"),
                                "the link lies along the axis its default bolt is square to: give the bolt direction",
                            ));
                        }
                        square.normalize()
                    }
                };
                joints.push(Joint {
                    slot,
                    bolt_mount: t.mounts[end],
                    bolt,
                    housing: Housing::Link {
                        other,
                        angle0: Tilt::between(&bolt, &link),
                    },
                    limit: js.limit.unwrap_or(spec.rod_end_limit),
                    housing_radius: js.housing_radius.unwrap_or(DEFAULT_ROD_END_HOUSING),
                });
            }
        }
        for name in spec.joints.keys() {
            if !joints.iter().any(|j| slot_name(j.slot) == name) {
                return Err(err(
                    format!("packaging.joints.{name}"),
                    "this corner has no such joint",
                ));
            }
        }
        let mut pairs = Vec::with_capacity(tubes.len() * tubes.len().saturating_sub(1) / 2);
        for i in 0..tubes.len() {
            for j in i + 1..tubes.len() {
                let (a, b) = (&tubes[i], &tubes[j]);
                let shares = a.ends.iter().any(|e| b.ends.contains(e));
                let on = |x: &Tube, y: &Tube| {
                    y.owner.is_some_and(|o| x.mounts.contains(&Mount::Body(o)))
                };
                if !shares && !on(a, b) && !on(b, a) {
                    pairs.push((i, j));
                }
            }
        }
        let mut chassis_side = Vec::with_capacity(spec.chassis_side.len());
        for c in &spec.chassis_side {
            let mut slots = Vec::with_capacity(c.points.len());
            for p in &c.points {
                match (0..SLOTS).find(|&i| present[i] && slot_name(i) == p) {
                    Some(i) => slots.push(i),
                    None => {
                        return Err(err(
                            format!("packaging.chassis_side.{}", c.name),
                            format!("this corner has no point {p}"),
                        ));
                    }
                }
            }
            chassis_side.push(slots);
        }
        Ok(Layout {
            present,
            tubes,
            joints,
            pairs,
            reference,
            chassis_side,
        })
    }
}

fn err(key: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError {
        key: key.into(),
        message: message.into(),
    }
}

/// The parts of a corner in one solved pose.
pub struct Placed {
    /// Where every slot is (corner frame).
    pub at: [Point; SLOTS],
    /// The rotations of the lower arm, the upper arm and the upright from the reference.
    bodies: [Matrix3<f64>; 3],
    rocker: Option<Rotation>,
    lever: Option<Rotation>,
}

impl Placed {
    /// The parts of `layout` in `pose`, with the parts of `linkage` placed by
    /// [`Linkage::place`] (positions only: no velocities, so a dead point of the corner is
    /// placed too). A crank of the linkage that cannot close is an error.
    pub fn new(
        layout: &Layout,
        corner: &Corner,
        pose: &Pose,
        linkage: Option<&Linkage>,
    ) -> Result<Placed, LinkageError> {
        use Hardpoint::*;
        let mut at = layout.reference;
        for h in Hardpoint::ALL {
            at[hp(h)] = pose.point(corner, h);
        }
        let bodies = [Body::Lca, Body::Uca, Body::Upright].map(|b| body_rotation(corner, pose, b));
        // A point fixed in a body: turned about the arm's inner front pivot, or carried with
        // the upright's LCA3.
        let r = corner.reference();
        let place = |body: Body, p: &Point| {
            let (from, to) = match body {
                Body::Lca => (r[Lca1], r[Lca1]),
                Body::Uca => (r[Uca1], r[Uca1]),
                Body::Upright => (r[Lca3], pose.lca3),
            };
            to + bodies[body_index(body)] * (p - from)
        };
        let parts = linkage.map(|l| l.place(corner, pose, place)).transpose()?;
        let (mut rocker, mut lever) = (None, None);
        if let Some(parts) = &parts {
            if let Some(dm1) = parts.dm1 {
                at[lp(LinkPoint::Dm1)] = dm1;
            }
            if let Some(([pr1, pr2], turn)) = parts.rod {
                at[lp(LinkPoint::Pr1)] = pr1;
                at[lp(LinkPoint::Pr2)] = pr2;
                rocker = Some(turn);
            }
            if let Some(([ar1, ar2], turn)) = parts.bar {
                at[lp(LinkPoint::Ar1)] = ar1;
                at[lp(LinkPoint::Ar2)] = ar2;
                lever = Some(turn);
            }
        }
        Ok(Placed {
            at,
            bodies,
            rocker,
            lever,
        })
    }

    /// A direction fixed in `mount`, `d` at the reference, in this pose.
    pub fn turn(&self, mount: Mount, d: &Point) -> Point {
        match mount {
            Mount::Chassis | Mount::Rack => *d,
            Mount::Body(b) => self.bodies[body_index(b)] * d,
            Mount::Rocker => self.rocker.map_or(*d, |r| r.turn(d)),
            Mount::Lever => self.lever.map_or(*d, |r| r.turn(d)),
        }
    }

    /// What has moved from `before` to this pose: the slots whose position changed, the mounts
    /// whose rotation changed.
    pub fn moved_since(&self, before: &Placed) -> Moved {
        Moved {
            slots: std::array::from_fn(|s| self.at[s] != before.at[s]),
            bodies: std::array::from_fn(|b| self.bodies[b] != before.bodies[b]),
            rocker: self.rocker != before.rocker,
            lever: self.lever != before.lever,
        }
    }

    /// The misalignment of `joint` in this pose: the angle between its bolt and its housing's
    /// axis (see [`Housing`]).
    pub fn misalignment(&self, joint: &Joint) -> Tilt {
        let bolt = self.turn(joint.bolt_mount, &joint.bolt);
        match joint.housing {
            Housing::Mount(m) => Tilt::between(&bolt, &self.turn(m, &joint.bolt)),
            Housing::Link { other, angle0 } => {
                let link = self.at[other] - self.at[joint.slot];
                Tilt::between(&bolt, &link).less(&angle0)
            }
        }
    }
}

/// What has moved between two poses ([`Placed::moved_since`]). A value computed from parts
/// none of which moved is the value of the earlier pose, exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Moved {
    /// Whether each slot's position changed.
    pub slots: [bool; SLOTS],
    bodies: [bool; 3],
    rocker: bool,
    lever: bool,
}

impl Moved {
    /// Whether the rotation of `mount` changed (what [`Placed::turn`] does to a direction).
    pub fn turned(&self, mount: Mount) -> bool {
        match mount {
            Mount::Chassis | Mount::Rack => false,
            Mount::Body(b) => self.bodies[body_index(b)],
            Mount::Rocker => self.rocker,
            Mount::Lever => self.lever,
        }
    }

    /// Whether anything [`Placed::misalignment`] of `joint` reads changed.
    pub fn joint(&self, joint: &Joint) -> bool {
        self.slots[joint.slot]
            || self.turned(joint.bolt_mount)
            || match joint.housing {
                Housing::Mount(m) => self.turned(m),
                Housing::Link { other, .. } => self.slots[other],
            }
    }

    /// Whether an end of `tube` moved.
    pub fn tube(&self, tube: &Tube) -> bool {
        tube.ends.iter().any(|&s| self.slots[s])
    }
}

/// The index of a body in [`Placed`]'s rotations.
fn body_index(b: Body) -> usize {
    match b {
        Body::Lca => 0,
        Body::Uca => 1,
        Body::Upright => 2,
    }
}

/// An angle from 0 to π as its sine and cosine (any common positive scale): compared by
/// [`Tilt::key`] without an arc tangent in the loop over the grid, converted once at the end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tilt {
    /// Sine (≥ 0).
    pub sin: f64,
    /// Cosine.
    pub cos: f64,
}

impl Tilt {
    /// The angle between two vectors.
    pub fn between(a: &Point, b: &Point) -> Tilt {
        let scale = 1.0 / (a.norm() * b.norm());
        Tilt {
            sin: a.cross(b).norm() * scale,
            cos: a.dot(b) * scale,
        }
    }

    /// The magnitude of the difference `self − other` of two angles.
    pub fn less(&self, other: &Tilt) -> Tilt {
        Tilt {
            sin: (self.sin * other.cos - self.cos * other.sin).abs(),
            cos: self.cos * other.cos + self.sin * other.sin,
        }
    }

    /// A number that grows with the angle over 0 to π (the sine up to π/2, then 2 less it).
    pub fn key(&self) -> f64 {
        if self.cos >= 0.0 {
            self.sin
        } else {
            2.0 - self.sin
        }
    }

    /// The angle (rad).
    pub fn radians(&self) -> f64 {
        self.sin.atan2(self.cos)
    }
}
