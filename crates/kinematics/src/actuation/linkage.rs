//! The actuation and the anti-roll bar prepared in the corner frame, and solved in a pose.
// `!(x >= tol)` is true for NaN as well as for small x: every such test rejects both.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::crank::Crank;
use super::{Actuation, Actuator, AntiRollBar, LayoutError, LinkFailure, LinkOn, LinkPoint};
use crate::hardpoints::{Hardpoint, Point};
use crate::motion::{Body, BodyMotion, DeadPoint, Rotation};
use crate::solver::{Corner, LENGTH_EPS, Pose, PoseError};

/// The spring-damper side of a [`Linkage`].
#[derive(Clone, Copy, Debug, PartialEq)]
enum Spring {
    Rocker {
        rod_on: Body,
        pr1: Point,
        pr2: Point,
        rocker: Crank,
        dm1: Point,
        dm2: Point,
    },
    Direct {
        damper_on: Body,
        dm1: Point,
        dm2: Point,
    },
}

/// The anti-roll bar's side of a [`Linkage`].
#[derive(Clone, Copy, Debug, PartialEq)]
struct Bar {
    link_on: LinkOn,
    ar1: Point,
    ar2: Point,
    lever: Crank,
}

/// The actuation and anti-roll bar of one corner, prepared in the corner frame (x forward,
/// y outboard, z up) against the corner's reference pose.
///
/// ```
/// use hardpoint_kinematics::Suspension;
/// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let corner = susp.corner()?;
/// let linkage = susp.linkage(&corner)?.expect("the example has an actuation");
/// let up = corner.solve(20.0, 0.0, Default::default())?;
/// let moved = linkage.solve(&corner, &up)?;
/// let spring = moved.spring.expect("a spring-damper");
/// // The damper shortens in bump: a positive motion ratio.
/// assert!(spring.damper_rate < 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linkage {
    spring: Option<Spring>,
    bar: Option<Bar>,
}

/// The push- or pullrod and the rocker in a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RodPose {
    /// Rod outer end.
    pub pr1: Point,
    /// Rod inner end (on the rocker).
    pub pr2: Point,
    /// Rotation of the rocker from the reference (rad), right-handed about RKP → RKA in the
    /// corner frame (so a corner and its mirror image report the same angle).
    pub rocker_angle: f64,
    /// d(rocker_angle)/d(wheel-centre travel) (rad/mm).
    pub rocker_rate: f64,
    /// Angle between the rod and the direction in which PR1 moves (rad, 0 to π/2): 0 when the
    /// rod takes the motion fully.
    pub rod_angle: f64,
    /// The rocker's transmission angle at PR2 (rad, 0 to π/2): the angle of the rod from the
    /// plane square to PR2's path (π/2 best, 0 at the toggle point).
    pub transmission_angle: f64,
}

/// The spring-damper in a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringPose {
    /// Spring-damper end on the rocker or the body.
    pub dm1: Point,
    /// Spring-damper end on the chassis (fixed).
    pub dm2: Point,
    /// Eye-to-eye length |DM1 − DM2| (mm).
    pub damper_length: f64,
    /// d(damper_length)/d(wheel-centre travel): negative when the damper shortens in bump.
    pub damper_rate: f64,
    /// The rod and rocker, in the rocker layout.
    pub rod: Option<RodPose>,
}

/// The anti-roll bar's drop link and lever in a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarPose {
    /// Drop-link end on its body.
    pub ar1: Point,
    /// Drop-link end on the lever.
    pub ar2: Point,
    /// Rotation of this side's lever from the reference (rad), right-handed about the bar's
    /// axis ARP → ARA (outboard when the axis is lateral) in the corner frame.
    pub lever_angle: f64,
    /// d(lever_angle)/d(wheel-centre travel) (rad/mm).
    pub lever_rate: f64,
}

/// Where the parts of a [`Linkage`] are in one pose of the corner ([`Linkage::place`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkagePlacement {
    /// The spring-damper's end on the rocker or the body (DM1), if the corner has an actuation.
    pub dm1: Option<Point>,
    /// The rod's ends (PR1, PR2) and the rocker's rotation from the reference, in the rocker
    /// layout.
    pub rod: Option<([Point; 2], Rotation)>,
    /// The drop link's ends (AR1, AR2) and the lever's rotation from the reference, if the
    /// corner has an anti-roll bar.
    pub bar: Option<([Point; 2], Rotation)>,
}

/// Every part of a [`Linkage`] in one pose of the corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkagePose {
    /// The spring-damper, if the corner has an actuation.
    pub spring: Option<SpringPose>,
    /// The anti-roll bar's side, if the corner has one.
    pub bar: Option<BarPose>,
}

/// Why [`Linkage::solve`] has no answer for a pose.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum LinkageError {
    /// The corner is at a dead point: its motion (and so every rate) is not defined.
    #[error(transparent)]
    DeadPoint(#[from] DeadPoint),
    /// A crank cannot close or is at its toggle point.
    #[error("{point}: {failure}")]
    Link {
        /// The link end that cannot be placed.
        point: LinkPoint,
        /// Why.
        failure: LinkFailure,
    },
}

fn link(point: LinkPoint) -> impl Fn(LinkFailure) -> LinkageError {
    move |failure| LinkageError::Link { point, failure }
}

/// An error if `p` lies on the pivot axis of `body` (it would not move with the wheel).
fn check_moves(
    corner: &Corner,
    body: Body,
    p: &Point,
    point: LinkPoint,
) -> Result<(), LayoutError> {
    use Hardpoint::*;
    let r = corner.reference();
    let (a, b, what) = match body {
        Body::Lca => (
            r[Lca1],
            r[Lca2],
            "lies on the lower arm's pivot axis LCA1–LCA2: it cannot move",
        ),
        Body::Uca => (
            r[Uca1],
            r[Uca2],
            "lies on the upper arm's pivot axis UCA1–UCA2: it cannot move",
        ),
        Body::Upright => return Ok(()),
    };
    let u = (a - b).normalize();
    let rel = p - a;
    if !((rel - u * rel.dot(&u)).norm() >= LENGTH_EPS) {
        return Err(LayoutError { point, what });
    }
    Ok(())
}

fn arm_body(on: LinkOn) -> Option<Body> {
    match on {
        LinkOn::Rocker => None,
        LinkOn::Lca => Some(Body::Lca),
        LinkOn::Uca => Some(Body::Uca),
    }
}

impl Linkage {
    /// Prepares the actuation and the bar of `corner`, given **in the corner frame**
    /// ([`crate::Suspension::linkage`] maps a file's), checking that every part can move.
    pub fn new(
        corner: &Corner,
        actuation: Option<&Actuation>,
        bar: Option<&AntiRollBar>,
    ) -> Result<Linkage, LayoutError> {
        use LinkPoint::*;
        let spring = match actuation.map(|a| a.layout) {
            None => None,
            Some(Actuator::Rocker {
                rod_on,
                pr1,
                pr2,
                rkp,
                rka,
                dm1,
                dm2,
            }) => {
                check_moves(corner, rod_on, &pr1, Pr1)?;
                let rocker = Crank::new(rkp, rka, pr2, pr1, [Rkp, Rka, Pr2])?;
                check_damper(&dm1, &dm2)?;
                let off_axis = dm1 - rkp;
                if !(off_axis.cross(&rocker.axis).norm() >= LENGTH_EPS) {
                    return Err(LayoutError {
                        point: Dm1,
                        what: "lies on the rocker's axis: the rocker cannot move the damper",
                    });
                }
                Some(Spring::Rocker {
                    rod_on,
                    pr1,
                    pr2,
                    rocker,
                    dm1,
                    dm2,
                })
            }
            Some(Actuator::Direct {
                damper_on,
                dm1,
                dm2,
            }) => {
                check_moves(corner, damper_on, &dm1, Dm1)?;
                check_damper(&dm1, &dm2)?;
                Some(Spring::Direct {
                    damper_on,
                    dm1,
                    dm2,
                })
            }
        };
        let bar = match bar {
            None => None,
            Some(b) => {
                match (b.link_on, &spring) {
                    (LinkOn::Rocker, Some(Spring::Rocker { rocker, .. })) => {
                        let rel = b.ar1 - rocker.pivot;
                        if !(rel.cross(&rocker.axis).norm() >= LENGTH_EPS) {
                            return Err(LayoutError {
                                point: Ar1,
                                what: "lies on the rocker's axis: the rocker cannot move the drop link",
                            });
                        }
                    }
                    (LinkOn::Rocker, _) => {
                        return Err(LayoutError {
                            point: Ar1,
                            what: "link_on = \"rocker\" needs an [actuation] with a rocker (rod_on, PR1, PR2, RKP, RKA)",
                        });
                    }
                    (on, _) => {
                        let body = arm_body(on).expect("an arm");
                        check_moves(corner, body, &b.ar1, Ar1)?;
                    }
                }
                // A lateral axis (corner-frame y, outboard) unless ARA is given.
                let ara = b.ara.unwrap_or(b.arp + Point::new(0.0, 100.0, 0.0));
                let lever = Crank::new(b.arp, ara, b.ar2, b.ar1, [Arp, Ara, Ar2])?;
                Some(Bar {
                    link_on: b.link_on,
                    ar1: b.ar1,
                    ar2: b.ar2,
                    lever,
                })
            }
        };
        Ok(Linkage { spring, bar })
    }

    /// Places every part in `pose` of `corner` (the corner the linkage was prepared with) and
    /// gives its rates per millimetre of wheel-centre travel at fixed rack.
    pub fn solve(&self, corner: &Corner, pose: &Pose) -> Result<LinkagePose, LinkageError> {
        let motion = BodyMotion::new(corner, pose)?;
        let placed = self.place(corner, pose, |body, p| motion.place(body, p))?;
        // The rocker's angular velocity, when there is one.
        let mut omega = None;
        let spring = match (&self.spring, placed.dm1) {
            (
                Some(Spring::Rocker {
                    rod_on,
                    rocker,
                    dm2,
                    ..
                }),
                Some(d1),
            ) => {
                let ([p1, p2], turn) = placed.rod.expect("a rocker layout places its rod");
                let v1 = motion.velocity(*rod_on, &p1);
                let rate = rocker.rate(&p2, &p1, &v1).map_err(link(LinkPoint::Pr2))?;
                let w = rocker.axis * rate;
                omega = Some(w);
                let v_d1 = w.cross(&(d1 - rocker.pivot));
                let rod_dir = p2 - p1;
                let rod_angle = rod_dir.cross(&v1).norm().atan2(rod_dir.dot(&v1).abs());
                Some(spring_pose(
                    d1,
                    dm2,
                    &v_d1,
                    Some(RodPose {
                        pr1: p1,
                        pr2: p2,
                        rocker_angle: turn.angle(),
                        rocker_rate: rate,
                        rod_angle,
                        transmission_angle: rocker.transmission_angle(&p2, &p1),
                    }),
                ))
            }
            (Some(Spring::Direct { damper_on, dm2, .. }), Some(d1)) => {
                let v = motion.velocity(*damper_on, &d1);
                Some(spring_pose(d1, dm2, &v, None))
            }
            _ => None,
        };
        let bar = match (&self.bar, placed.bar) {
            (Some(b), Some(([a1, a2], turn))) => {
                let v1 = match (arm_body(b.link_on), omega, self.rocker_axis()) {
                    (Some(body), _, _) => motion.velocity(body, &a1),
                    (None, Some(w), Some((pivot, _))) => w.cross(&(a1 - pivot)),
                    // Not reached: `Linkage::place` places a drop link on the rocker only
                    // with a rocker.
                    _ => {
                        return Err(LinkageError::Link {
                            point: LinkPoint::Ar1,
                            failure: LinkFailure::Unreachable,
                        });
                    }
                };
                let rate = b.lever.rate(&a2, &a1, &v1).map_err(link(LinkPoint::Ar2))?;
                Some(BarPose {
                    ar1: a1,
                    ar2: a2,
                    lever_angle: turn.angle(),
                    lever_rate: rate,
                })
            }
            _ => None,
        };
        Ok(LinkagePose { spring, bar })
    }

    /// Where every part is in `pose` of `corner` (the corner the linkage was prepared with):
    /// the positions of [`Linkage::solve`] and the cranks' rotations, without the velocity
    /// fields, rates and angles. `place` carries a point fixed in a body from the reference to
    /// `pose` (as [`BodyMotion::place`] does); it needs no velocities, so this is defined at
    /// the corner's dead points too, and fails only where a crank cannot close.
    ///
    /// ```
    /// use hardpoint_kinematics::{BodyMotion, Suspension};
    /// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
    /// let corner = susp.corner()?;
    /// let linkage = susp.linkage(&corner)?.expect("the example has an actuation");
    /// let up = corner.solve(20.0, 0.0, Default::default())?;
    /// let motion = BodyMotion::new(&corner, &up)?;
    /// let placed = linkage.place(&corner, &up, |body, p| motion.place(body, p))?;
    /// let solved = linkage.solve(&corner, &up)?.spring.expect("a spring-damper");
    /// assert_eq!(placed.dm1, Some(solved.dm1));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn place(
        &self,
        corner: &Corner,
        pose: &Pose,
        place: impl Fn(Body, &Point) -> Point,
    ) -> Result<LinkagePlacement, LinkageError> {
        // At the reference every part is where the file puts it, exactly.
        let at_reference = pose == &corner.reference_pose();
        let place = |body: Body, p: &Point| if at_reference { *p } else { place(body, p) };
        let mut placed = LinkagePlacement {
            dm1: None,
            rod: None,
            bar: None,
        };
        match &self.spring {
            None => {}
            Some(Spring::Rocker {
                rod_on,
                pr1,
                pr2,
                rocker,
                dm1,
                ..
            }) => {
                let p1 = place(*rod_on, pr1);
                let turn = rocker
                    .rotation(&p1, at_reference)
                    .map_err(link(LinkPoint::Pr2))?;
                placed.rod = Some(([p1, turn.apply(pr2)], turn));
                placed.dm1 = Some(turn.apply(dm1));
            }
            Some(Spring::Direct { damper_on, dm1, .. }) => {
                placed.dm1 = Some(place(*damper_on, dm1));
            }
        }
        if let Some(b) = &self.bar {
            let a1 = match (arm_body(b.link_on), &placed.rod) {
                (Some(body), _) => place(body, &b.ar1),
                (None, Some((_, turn))) => turn.apply(&b.ar1),
                // Not reached: `Linkage::new` accepts link_on = rocker only with a rocker.
                (None, None) => {
                    return Err(LinkageError::Link {
                        point: LinkPoint::Ar1,
                        failure: LinkFailure::Unreachable,
                    });
                }
            };
            let turn = b
                .lever
                .rotation(&a1, at_reference)
                .map_err(link(LinkPoint::Ar2))?;
            placed.bar = Some(([a1, turn.apply(&b.ar2)], turn));
        }
        Ok(placed)
    }

    /// Whether the linkage has a spring-damper.
    pub fn has_spring(&self) -> bool {
        self.spring.is_some()
    }

    /// Whether the linkage has a rocker.
    pub fn has_rocker(&self) -> bool {
        matches!(self.spring, Some(Spring::Rocker { .. }))
    }

    /// Whether the linkage has an anti-roll bar.
    pub fn has_bar(&self) -> bool {
        self.bar.is_some()
    }

    /// The rocker's axis (a point on it and its unit direction), in the rocker layout.
    pub fn rocker_axis(&self) -> Option<(Point, Point)> {
        match &self.spring {
            Some(Spring::Rocker { rocker, .. }) => Some((rocker.pivot, rocker.axis)),
            _ => None,
        }
    }

    /// The body that carries the rod's outer end, in the rocker layout.
    pub fn rod_body(&self) -> Option<Body> {
        match &self.spring {
            Some(Spring::Rocker { rod_on, .. }) => Some(*rod_on),
            _ => None,
        }
    }

    /// The body that carries a direct-acting damper's outer end.
    pub fn damper_body(&self) -> Option<Body> {
        match &self.spring {
            Some(Spring::Direct { damper_on, .. }) => Some(*damper_on),
            _ => None,
        }
    }

    /// The body that carries the bar's drop link.
    pub fn bar_link_on(&self) -> Option<LinkOn> {
        self.bar.as_ref().map(|b| b.link_on)
    }

    /// Whether the bar's drop link hangs from the rocker.
    pub fn bar_on_rocker(&self) -> bool {
        self.bar
            .as_ref()
            .is_some_and(|b| b.link_on == LinkOn::Rocker)
    }

    /// The bar's axis (a point on it and its unit direction).
    pub fn bar_axis(&self) -> Option<(Point, Point)> {
        self.bar.as_ref().map(|b| (b.lever.pivot, b.lever.axis))
    }
}

fn check_damper(dm1: &Point, dm2: &Point) -> Result<(), LayoutError> {
    if !((dm1 - dm2).norm() >= LENGTH_EPS) {
        return Err(LayoutError {
            point: LinkPoint::Dm1,
            what: "coincides with DM2: the spring-damper has zero length",
        });
    }
    Ok(())
}

fn spring_pose(dm1: Point, dm2: &Point, v_dm1: &Point, rod: Option<RodPose>) -> SpringPose {
    let d = dm1 - dm2;
    let length = d.norm();
    SpringPose {
        dm1,
        dm2: *dm2,
        damper_length: length,
        damper_rate: d.dot(v_dm1) / length,
        rod,
    }
}

impl LinkageError {
    /// The same error as a [`PoseError`] of the position at `travel` and `steer`.
    pub fn at(self, travel: f64, steer: f64) -> PoseError {
        match self {
            LinkageError::DeadPoint(d) => PoseError::Degenerate {
                what: d.what(),
                travel,
                steer,
            },
            LinkageError::Link { point, failure } => PoseError::Linkage {
                point,
                failure,
                travel,
                steer,
            },
        }
    }
}
