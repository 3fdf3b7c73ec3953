//! How the bodies of a solved corner have moved, and how fast they move with the wheel.
//!
//! A point fixed to the lower arm, the upper arm or the upright (a pushrod's outer end, a
//! damper's eye) follows its body: [`BodyMotion::place`] carries it from the reference pose to
//! a solved pose, and [`BodyMotion::velocity`] gives its velocity per millimetre of
//! wheel-centre travel at fixed rack (the instantaneous kinematics of the corner, an exact
//! derivative rather than a difference of two poses).
//!
//! The velocities come from the constraint equations of the mechanism differentiated once
//! (each a linear equation in one unknown rate):
//! * the lower arm turns about LCA1–LCA2 at the rate that lifts LCA3 by one unit;
//! * the upper arm turns about UCA1–UCA2 so that the kingpin length |UCA3 − LCA3| is kept;
//! * the upright moves with LCA3 and turns with the angular velocity that carries UCA3 as the
//!   upper arm does, plus the spin about the kingpin axis that keeps the tie-rod length;
//! * all of it divided by the resulting vertical velocity of the wheel centre.
//!
//! All in the corner frame (x forward, y outboard, z up; mm).
// `!(x >= tol)` is true for NaN as well as for small x: every such test rejects both.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::hardpoints::{Hardpoint, Point};
use crate::solver::{Corner, Pose};
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A moving body of the corner that other parts can be mounted on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Body {
    /// The lower control arm (turns about LCA1–LCA2).
    Lca,
    /// The upper control arm (turns about UCA1–UCA2).
    Uca,
    /// The upright (moves with LCA3, UCA3 and TR2).
    Upright,
}

impl Body {
    /// The name used in files: `"lca"`, `"uca"` or `"upright"`.
    pub const fn name(self) -> &'static str {
        match self {
            Body::Lca => "lca",
            Body::Uca => "uca",
            Body::Upright => "upright",
        }
    }
}

impl fmt::Display for Body {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A rotation about a fixed axis: the displacement of an arm, the rocker or a bar lever
/// from the reference pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation {
    /// A point on the axis.
    pub pivot: Point,
    /// The unit axis (the rotation is right-handed about it).
    pub axis: Point,
    /// Cosine of the angle.
    pub cos: f64,
    /// Sine of the angle.
    pub sin: f64,
}

impl Rotation {
    /// Where the point at `p` goes: Rodrigues' formula about the axis through `pivot`.
    #[inline]
    pub fn apply(&self, p: &Point) -> Point {
        self.pivot + self.turn(&(p - self.pivot))
    }

    /// The direction (a free vector) `v` turned by the rotation: Rodrigues' formula.
    #[inline]
    pub fn turn(&self, v: &Point) -> Point {
        let u = &self.axis;
        v * self.cos + u.cross(v) * self.sin + u * (u.dot(v) * (1.0 - self.cos))
    }

    /// The angle (rad, −π to π): 0 for the identity (a crank at the reference) without the
    /// arc tangent.
    pub fn angle(&self) -> f64 {
        if self.sin == 0.0 && self.cos == 1.0 {
            0.0
        } else {
            self.sin.atan2(self.cos)
        }
    }
}

/// The velocity field of a rigid body: `v(p) = velocity + angular × (p − at)`, per millimetre
/// of wheel-centre travel (so velocities are dimensionless, angular rates in rad/mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist {
    /// A point of the body.
    pub at: Point,
    /// Its velocity.
    pub velocity: Point,
    /// The body's angular velocity (rad/mm).
    pub angular: Point,
}

impl Twist {
    /// The velocity of the body point now at `p`.
    #[inline]
    pub fn velocity_of(&self, p: &Point) -> Point {
        self.velocity + self.angular.cross(&(p - self.at))
    }

    fn scaled(&self, s: f64) -> Twist {
        Twist {
            at: self.at,
            velocity: self.velocity * s,
            angular: self.angular * s,
        }
    }
}

/// Why the motion of a pose is not defined: the mechanism is at a dead point there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeadPoint {
    /// LCA3 is at the top or bottom of its circle: it cannot move vertically.
    LowerArm,
    /// The kingpin is at right angles to the upper arm's motion at UCA3.
    UpperArm,
    /// The tie rod is at right angles to the steering arm's motion at TR2.
    TieRod,
    /// The wheel centre does not move vertically with the suspension.
    WheelCentre,
}

impl DeadPoint {
    /// What is wrong, as a sentence fragment.
    pub const fn what(self) -> &'static str {
        match self {
            DeadPoint::LowerArm => {
                "LCA3 is at the top or bottom of its circle about LCA1–LCA2 and cannot move vertically"
            }
            DeadPoint::UpperArm => {
                "the upper arm cannot follow: the kingpin is at right angles to UCA3's path"
            }
            DeadPoint::TieRod => {
                "the tie rod cannot steer the upright: it is at right angles to TR2's path"
            }
            DeadPoint::WheelCentre => {
                "the wheel centre does not move vertically as the suspension moves"
            }
        }
    }
}

impl fmt::Display for DeadPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.what())
    }
}

impl std::error::Error for DeadPoint {}

/// How the bodies of a solved pose have moved and how they move (see the [module docs](self)).
///
/// The velocity fields are computed when it is made; a body's displacement only when a point
/// is placed on it.
#[derive(Clone, Copy, Debug)]
pub struct BodyMotion<'a> {
    corner: &'a Corner,
    pose: &'a Pose,
    lca: Twist,
    uca: Twist,
    upright: Twist,
}

impl<'a> BodyMotion<'a> {
    /// The motion of every body of `corner` in `pose`.
    pub fn new(corner: &'a Corner, pose: &'a Pose) -> Result<BodyMotion<'a>, DeadPoint> {
        use Hardpoint::*;
        let r = corner.reference();
        // Per unit LCA3 travel. Lower arm: ω = α u with (ω × (LCA3 − LCA1))_z = 1.
        let lca_axis = (r[Lca1] - r[Lca2]).normalize();
        let arm_l = pose.lca3 - r[Lca1];
        let lift = lca_axis.cross(&arm_l).z;
        if !(lift.abs() > 1e-12 * arm_l.norm()) {
            return Err(DeadPoint::LowerArm);
        }
        let lca = Twist {
            at: r[Lca1],
            velocity: Point::zeros(),
            angular: lca_axis / lift,
        };
        let v_lca3 = lca.velocity_of(&pose.lca3);
        // Upper arm: k·(v(UCA3) − v(LCA3)) = 0 with v(UCA3) = β u × (UCA3 − UCA1).
        let uca_axis = (r[Uca1] - r[Uca2]).normalize();
        let k = pose.uca3 - pose.lca3;
        let path_u = uca_axis.cross(&(pose.uca3 - r[Uca1]));
        let den = k.dot(&path_u);
        if !(den.abs() > 1e-12 * k.norm() * path_u.norm()) {
            return Err(DeadPoint::UpperArm);
        }
        let uca = Twist {
            at: r[Uca1],
            velocity: Point::zeros(),
            angular: uca_axis * (k.dot(&v_lca3) / den),
        };
        let v_uca3 = uca.velocity_of(&pose.uca3);
        // Upright: ω = k × d / |k|² + λ k carries UCA3 (d = v(UCA3) − v(LCA3) ⟂ k); λ keeps the
        // tie-rod length, g·v(TR2) = 0 with g = TR2 − TR1 (TR1 does not move with travel).
        let d = v_uca3 - v_lca3;
        let omega0 = k.cross(&d) / k.norm_squared();
        let arm_t = pose.tr2 - pose.lca3;
        let g = pose.tr2 - pose.tr1;
        let spin = g.dot(&k.cross(&arm_t));
        if !(spin.abs() > 1e-12 * g.norm() * k.norm() * arm_t.norm()) {
            return Err(DeadPoint::TieRod);
        }
        let lambda = -g.dot(&(v_lca3 + omega0.cross(&arm_t))) / spin;
        let upright = Twist {
            at: pose.lca3,
            velocity: v_lca3,
            angular: omega0 + k * lambda,
        };
        // Per unit wheel-centre travel.
        let v_wcn = upright.velocity_of(&pose.wcn).z;
        if !(v_wcn.abs() > 1e-9) || !v_wcn.is_finite() {
            return Err(DeadPoint::WheelCentre);
        }
        let s = 1.0 / v_wcn;
        Ok(BodyMotion {
            corner,
            pose,
            lca: lca.scaled(s),
            uca: uca.scaled(s),
            upright: upright.scaled(s),
        })
    }

    /// Where the point of `body` that was at `p` in the reference pose is now.
    pub fn place(&self, body: Body, p: &Point) -> Point {
        use Hardpoint::*;
        let (r, pose) = (self.corner.reference(), self.pose);
        match body {
            Body::Lca => arm_rotation(&r[Lca1], &r[Lca2], &r[Lca3], &pose.lca3).apply(p),
            Body::Uca => arm_rotation(&r[Uca1], &r[Uca2], &r[Uca3], &pose.uca3).apply(p),
            Body::Upright => {
                let before = upright_frame(&r[Lca3], &r[Uca3], &r[Tr2]);
                let now = upright_frame(&pose.lca3, &pose.uca3, &pose.tr2);
                pose.lca3 + now * (before.transpose() * (p - r[Lca3]))
            }
        }
    }

    /// Where a direction (a free vector) fixed in `body`, `d` in the reference pose, points now:
    /// the rotation part of [`BodyMotion::place`].
    ///
    /// ```
    /// use hardpoint_kinematics::{Body, BodyMotion, Point, Suspension, TravelAt};
    /// let corner = Suspension::load("../../examples/vulpes-r/suspension.toml")?.corner()?;
    /// let pose = corner.solve(25.0, 10.0, TravelAt::Lca3)?;
    /// let motion = BodyMotion::new(&corner, &pose)?;
    /// let (p, d) = (Point::new(-2140.0, 600.0, 200.0), Point::new(0.0, 0.6, 0.8));
    /// for body in [Body::Lca, Body::Uca, Body::Upright] {
    ///     let moved = motion.place(body, &(p + d)) - motion.place(body, &p);
    ///     assert!((motion.turn(body, &d) - moved).norm() < 1e-9);
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn turn(&self, body: Body, d: &Point) -> Point {
        body_rotation(self.corner, self.pose, body) * d
    }

    /// The velocity per millimetre of wheel-centre travel of the point of `body` that is now
    /// at `p`.
    #[inline]
    pub fn velocity(&self, body: Body, p: &Point) -> Point {
        self.twist(body).velocity_of(p)
    }

    /// The velocity field of `body`.
    pub fn twist(&self, body: Body) -> &Twist {
        match body {
            Body::Lca => &self.lca,
            Body::Uca => &self.uca,
            Body::Upright => &self.upright,
        }
    }
}

/// The rotation of `body` of `corner` from its reference pose to `pose`, as a matrix: what
/// turns a direction fixed in the body (the rotation part of [`BodyMotion::place`]). It needs
/// no velocities, so it is defined at dead points too.
pub fn body_rotation(corner: &Corner, pose: &Pose, body: Body) -> Matrix3<f64> {
    use Hardpoint::*;
    let r = corner.reference();
    let arm = |turn: Rotation| {
        Matrix3::from_columns(&[Point::x(), Point::y(), Point::z()].map(|e| turn.turn(&e)))
    };
    match body {
        Body::Lca => arm(arm_rotation(&r[Lca1], &r[Lca2], &r[Lca3], &pose.lca3)),
        Body::Uca => arm(arm_rotation(&r[Uca1], &r[Uca2], &r[Uca3], &pose.uca3)),
        Body::Upright => {
            let before = upright_frame(&r[Lca3], &r[Uca3], &r[Tr2]);
            let now = upright_frame(&pose.lca3, &pose.uca3, &pose.tr2);
            now * before.transpose()
        }
    }
}

/// The rotation of an arm about its pivot axis `p1`–`p2` that carries its ball joint from
/// `reference` to `now`.
fn arm_rotation(p1: &Point, p2: &Point, reference: &Point, now: &Point) -> Rotation {
    let u = (p1 - p2).normalize();
    let perp = |q: &Point| {
        let r = q - p1;
        r - u * r.dot(&u)
    };
    let (r0, r1) = (perp(reference), perp(now));
    let n = r0.norm() * r1.norm();
    Rotation {
        pivot: *p1,
        axis: u,
        cos: r0.dot(&r1) / n,
        sin: u.dot(&r0.cross(&r1)) / n,
    }
}

/// The orthonormal frame of the upright at a pose: along the kingpin LCA3 → UCA3, towards
/// TR2 square to it, and their cross product (as columns).
fn upright_frame(lca3: &Point, uca3: &Point, tr2: &Point) -> Matrix3<f64> {
    let e1 = (uca3 - lca3).normalize();
    let r = tr2 - lca3;
    let e2 = (r - e1 * r.dot(&e1)).normalize();
    Matrix3::from_columns(&[e1, e2, e1.cross(&e2)])
}
