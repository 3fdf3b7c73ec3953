//! The closed-form pose solver (thesis §2.1, rewritten in vector form).
//!
//! All geometry is in the corner frame (see [`crate::frame`]): x forward, y outboard, z up.
//!
//! A pose is found in four closed-form steps, each one square root:
//!
//! 1. **Lower arm.** LCA3 moves on the circle about the pivot axis LCA1–LCA2. For a given
//!    vertical position of LCA3 the circle point is found from `a cos θ + b sin θ = s`
//!    without trigonometry.
//! 2. **Upper arm.** UCA3 lies on the circle about UCA1–UCA2 and on the sphere of radius
//!    |UCA3 − LCA3| about LCA3: a circle–circle intersection in the upper arm's plane.
//! 3. **Tie rod.** TR2 lies on the circle about the kingpin axis LCA3–UCA3 (fixed in the
//!    upright) and on the sphere of radius |TR2 − TR1| about the (steered) TR1.
//! 4. **Upright.** LCA3, UCA3 and TR2 fix the upright; WCN and SPN are carried in its
//!    orthonormal frame, and the contact patch is the lowest point of the wheel circle with
//!    respect to the body vertical (thesis eq. 87 with `v0` pointing down).
//!
//! Of the two intersections in steps 1–3, the solver keeps the one on the *same branch as the
//! reference position*: the branch sign is a constant of the geometry computed once, so a sweep
//! never flips branch. Where the circles no longer meet the pose is an error naming the joint.

use crate::hardpoints::{Hardpoint, Hardpoints, Point};
use hardpoint_simd::lanes::{F64x2, Lane, V3};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Shortest length (mm) that is not treated as zero when checking the geometry.
pub const LENGTH_EPS: f64 = 1e-6;

/// Largest coordinate magnitude or wheel radius (mm) a corner may have: 1 km, far beyond any
/// vehicle, small enough that nothing in the solver or the characteristics overflows.
pub const MAX_LENGTH: f64 = 1e6;

/// Tolerance (mm) of the wheel-centre travel solve.
pub const TRAVEL_TOL: f64 = 1e-9;

/// What the travel of a pose measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TravelAt {
    /// Vertical (body z) displacement of the wheel centre from the reference pose.
    #[default]
    #[serde(alias = "wheel-centre", alias = "wheel_center", alias = "wheel-center")]
    WheelCentre,
    /// Vertical (body z) displacement of the lower ball joint LCA3 (the thesis's definition).
    Lca3,
}

impl TravelAt {
    /// The name used in files (`"wheel_centre"`, `"lca3"`).
    pub const fn name(self) -> &'static str {
        match self {
            TravelAt::WheelCentre => "wheel_centre",
            TravelAt::Lca3 => "lca3",
        }
    }
}

impl fmt::Display for TravelAt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A joint whose position the solver computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Joint {
    /// The lower ball joint (lower arm circle at the requested height).
    Lca3,
    /// The upper ball joint (upper arm circle and kingpin sphere).
    Uca3,
    /// The tie-rod outer end (steering-arm circle and tie-rod sphere).
    Tr2,
}

impl Joint {
    /// The hardpoint this joint is.
    pub const fn hardpoint(self) -> Hardpoint {
        match self {
            Joint::Lca3 => Hardpoint::Lca3,
            Joint::Uca3 => Hardpoint::Uca3,
            Joint::Tr2 => Hardpoint::Tr2,
        }
    }

    const fn why(self) -> &'static str {
        match self {
            Joint::Lca3 => "the lower arm cannot lift the ball joint that far",
            Joint::Uca3 => {
                "the upper arm circle and the kingpin-length sphere about LCA3 do not meet"
            }
            Joint::Tr2 => {
                "the steering-arm circle and the tie-rod-length sphere about TR1 do not meet"
            }
        }
    }
}

/// A pose that cannot be assembled.
///
/// ```
/// # use hardpoint_kinematics::{Joint, PoseError};
/// let e = PoseError::Unreachable { joint: Joint::Uca3, travel: 120.0, steer: 0.0 };
/// assert!(e.to_string().starts_with("UCA3 cannot be assembled at travel 120 mm, steer 0 mm"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum PoseError {
    /// The named joint has no position: circle and sphere (or circle and plane) do not meet.
    #[error("{} cannot be assembled at travel {travel} mm, steer {steer} mm: {}", joint.hardpoint(), joint.why())]
    Unreachable {
        /// The joint that cannot close.
        joint: Joint,
        /// Requested travel (mm), as measured by the request's [`TravelAt`].
        travel: f64,
        /// Requested rack displacement (mm, positive towards the vehicle's right).
        steer: f64,
    },
    /// The travel or steer is not a finite number.
    #[error("travel ({travel}) and steer ({steer}) must be finite numbers")]
    NotFinite {
        /// Requested travel.
        travel: f64,
        /// Requested steer.
        steer: f64,
    },
    /// The opposite wheel of the axle cannot be assembled (its own travel and steer given).
    #[error("the opposite wheel cannot be assembled: {} at its travel {travel} mm, steer {steer} mm: {}", joint.hardpoint(), joint.why())]
    OppositeWheel {
        /// The joint that cannot close.
        joint: Joint,
        /// The opposite wheel's travel (mm).
        travel: f64,
        /// The rack displacement (mm, positive towards the vehicle's right).
        steer: f64,
    },
    /// The pose assembles but is degenerate: a quantity every pose must have is undefined.
    #[error("the pose at travel {travel} mm, steer {steer} mm is degenerate: {what}")]
    Degenerate {
        /// What is undefined.
        what: &'static str,
        /// Requested travel (mm).
        travel: f64,
        /// Requested steer (mm).
        steer: f64,
    },
    /// The pose solves, but one of its characteristics is not a finite number (e.g. a
    /// kingpin axis parallel to the ground never meets it, so the trail is undefined).
    #[error(
        "{characteristic} is undefined at travel {travel} mm, steer {steer} mm (the geometry is degenerate there)"
    )]
    Undefined {
        /// The characteristic's key.
        characteristic: &'static str,
        /// Requested travel (mm).
        travel: f64,
        /// Requested steer (mm).
        steer: f64,
    },
    /// A part of the actuation or the anti-roll bar cannot be placed in the pose.
    #[error("{point} cannot be placed at travel {travel} mm, steer {steer} mm: {failure}")]
    Linkage {
        /// The link end that cannot be placed.
        point: crate::actuation::LinkPoint,
        /// Why.
        failure: crate::actuation::LinkFailure,
        /// Requested travel (mm).
        travel: f64,
        /// Requested steer (mm).
        steer: f64,
    },
    /// The wheel-centre travel solve did not converge.
    #[error(
        "no pose has wheel-centre travel {travel} mm at steer {steer} mm: the wheel centre cannot move that far"
    )]
    WheelCentreTravel {
        /// Requested wheel-centre travel.
        travel: f64,
        /// Requested steer.
        steer: f64,
    },
    /// No roll-mode pose has the requested body roll angle ([`Corner::solve_roll`]).
    #[error(
        "no roll-mode pose has a body roll of {roll} deg at steer {steer} mm: the wheels cannot travel that far"
    )]
    RollAngle {
        /// Requested body roll angle (deg).
        roll: f64,
        /// Requested steer.
        steer: f64,
    },
}

impl PoseError {
    /// The same error with `steer` as its steer (e.g. the opposite wheel's error reported
    /// with the steer the user asked for).
    pub fn with_steer(self, steer: f64) -> PoseError {
        match self {
            PoseError::Unreachable { joint, travel, .. } => PoseError::Unreachable {
                joint,
                travel,
                steer,
            },
            PoseError::NotFinite { travel, .. } => PoseError::NotFinite { travel, steer },
            PoseError::WheelCentreTravel { travel, .. } => {
                PoseError::WheelCentreTravel { travel, steer }
            }
            PoseError::RollAngle { roll, .. } => PoseError::RollAngle { roll, steer },
            PoseError::OppositeWheel { joint, travel, .. } => PoseError::OppositeWheel {
                joint,
                travel,
                steer,
            },
            PoseError::Degenerate { what, travel, .. } => PoseError::Degenerate {
                what,
                travel,
                steer,
            },
            PoseError::Undefined {
                characteristic,
                travel,
                ..
            } => PoseError::Undefined {
                characteristic,
                travel,
                steer,
            },
            PoseError::Linkage {
                point,
                failure,
                travel,
                ..
            } => PoseError::Linkage {
                point,
                failure,
                travel,
                steer,
            },
        }
    }
}

/// A corner whose hardpoints do not form a working double wishbone.
///
/// It is `Copy` and carries no heap data, so that an optimiser can reject millions of
/// candidate geometries cheaply; every message still names the hardpoints concerned.
///
/// ```
/// # use hardpoint_kinematics::{GeometryError, Hardpoint};
/// let e = GeometryError::Inboard { point: Hardpoint::Wcn, lateral: -3.5 };
/// assert!(e.to_string().starts_with("WCN must be outboard of the vehicle centreline"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A hardpoint is not a finite number.
    #[error("{0} has a coordinate that is not a finite number")]
    NotFinite(Hardpoint),
    /// Two points that must be apart coincide.
    #[error("{a} and {b} coincide ({what})")]
    Coincident {
        /// First point.
        a: Hardpoint,
        /// Second point.
        b: Hardpoint,
        /// What this breaks.
        what: &'static str,
    },
    /// A point lies on an axis it must be off.
    #[error("{point} lies on the {a}–{b} axis ({what})")]
    OnAxis {
        /// The point.
        point: Hardpoint,
        /// First point of the axis.
        a: Hardpoint,
        /// Second point of the axis.
        b: Hardpoint,
        /// What this breaks.
        what: &'static str,
    },
    /// The corner's outboard points are not on one side of the centreline.
    #[error("{0}")]
    Side(&'static str),
    /// A point that must be outboard of the vehicle centreline (corner-frame `y > 0`) is not.
    #[error(
        "{point} must be outboard of the vehicle centreline, on the corner's side (lateral coordinate {lateral} mm in the corner frame)"
    )]
    Inboard {
        /// The point.
        point: Hardpoint,
        /// Its lateral (corner-frame y, outboard positive) coordinate (mm).
        lateral: f64,
    },
    /// The corner does not assemble, or assembles at a dead point, in the reference position.
    #[error("the corner does not assemble at the reference position: {0}")]
    Reference(&'static str),
    /// A coordinate of a hardpoint is beyond ±[`MAX_LENGTH`] (so the point lies further than
    /// that from the origin).
    #[error("{0} lies more than 1e6 mm (1 km) from the origin")]
    TooFar(Hardpoint),
    /// The wheel radius is not positive.
    #[error("wheel radius must be positive and at most 1e6 mm, got {0} mm")]
    WheelRadius(f64),
    /// The actuation or the anti-roll bar cannot work.
    #[error("{}.{}: {}", .0.point.table(), .0.point, .0.what)]
    Layout(crate::actuation::LayoutError),
}

impl From<crate::actuation::LayoutError> for GeometryError {
    fn from(e: crate::actuation::LayoutError) -> Self {
        GeometryError::Layout(e)
    }
}

/// A solved position of the corner, in the corner frame (x forward, y outboard, z up; mm).
///
/// The inner pivots LCA1, LCA2, UCA1, UCA2 are fixed to the body and are found in
/// [`Corner::reference`]; TR1 moves only with the steering rack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Lower ball joint.
    pub lca3: Point,
    /// Upper ball joint.
    pub uca3: Point,
    /// Tie-rod inner end, moved by the rack.
    pub tr1: Point,
    /// Tie-rod outer end.
    pub tr2: Point,
    /// Wheel centre.
    pub wcn: Point,
    /// Spin-axis point.
    pub spn: Point,
    /// Contact patch: lowest point of the wheel circle w.r.t. the body vertical.
    pub cp: Point,
    /// Unit spin axis, pointing outboard (from SPN towards WCN): at the reference
    /// `(WCN − SPN)/|WCN − SPN|`, in a solved pose carried by the upright frame rather than
    /// recomputed from `wcn − spn` (which would lose digits to the subtraction).
    pub axis: Point,
    /// Vertical displacement of LCA3 from the reference (mm, up positive).
    pub lca3_travel: f64,
    /// Rack displacement of this pose in the corner frame (mm, positive outboard).
    pub rack_outboard: f64,
}

impl Pose {
    /// The position of a hardpoint in this pose, with the body-fixed pivots taken from `corner`.
    pub fn point(&self, corner: &Corner, h: Hardpoint) -> Point {
        match h {
            Hardpoint::Lca3 => self.lca3,
            Hardpoint::Uca3 => self.uca3,
            Hardpoint::Tr1 => self.tr1,
            Hardpoint::Tr2 => self.tr2,
            Hardpoint::Wcn => self.wcn,
            Hardpoint::Spn => self.spn,
            fixed => corner.reference()[fixed],
        }
    }

    /// Unit spin axis, pointing outboard (from SPN towards WCN): [`Pose::axis`].
    #[inline]
    pub fn spin_axis(&self) -> Point {
        self.axis
    }
}

/// A circle in space in every lane: centre, and two orthogonal in-plane radius vectors
/// (length = radius).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Circle<T> {
    centre: V3<T>,
    e1: V3<T>,
    e2: V3<T>,
}

/// The constants of a corner's mechanism that the pose solve reads (thesis §2.1.1), of the
/// corner in each lane of `T`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Mechanism<T> {
    /// LCA3 circle about LCA1–LCA2, `e1` through the reference LCA3.
    lower: Circle<T>,
    /// `1 / (e1.z² + e2.z²)` of the lower circle.
    lower_inv_r2z: T,
    /// Branch sign of the lower arm.
    lower_sign: T,
    /// UCA3 circle about UCA1–UCA2, `e1` through the reference UCA3.
    upper: Circle<T>,
    /// `1 / r_u²` of the upper circle.
    upper_inv_r2: T,
    upper_sign: T,
    /// |UCA3 − LCA3|² and 1 / |UCA3 − LCA3|.
    kingpin_len2: T,
    kingpin_inv_len: T,
    /// Distance from LCA3 along the kingpin axis to TR2's projection on it.
    steer_arm_offset: T,
    /// Distance of TR2 from the kingpin axis, its square and its inverse.
    steer_arm_radius2: T,
    steer_arm_inv_radius: T,
    /// |TR2 − TR1|² at the reference.
    tie_rod_len2: T,
    tie_rod_sign: T,
    /// WCN in the upright frame (kingpin, steering arm, normal) relative to LCA3.
    wcn_local: V3<T>,
    /// The unit spin axis (SPN → WCN) in the upright frame.
    spin_local: V3<T>,
    /// |WCN − SPN|: SPN is WCN less this times the unit spin axis.
    spin_len: T,
    wheel_radius: T,
    /// The reference height of LCA3 and the reference TR1.
    lca3_z: T,
    tr1: V3<T>,
}

/// The quantities [`Corner::new`] tests, in every lane, for [`CornerLanes::new`]'s
/// [`Checks::pass`].
struct Checks<T> {
    /// Sum of all squared coordinates.
    sum: T,
    wheel_radius: T,
    /// Squared distances of the pairs of [`PAIRS`].
    pairs: [T; 5],
    /// WCN's lateral coordinate, and WCN's less SPN's.
    wcn_y: T,
    wcn_spn_y: T,
    /// Squared radii of the arm circles and the lower circle's `e2.z`.
    lower_r2: T,
    lower_b: T,
    upper_r2: T,
    /// LCA3's in-plane coordinate along the upper circle's `e2` (times r_u).
    qy: T,
    steer_arm_radius2: T,
    v_perp2: T,
    y_ref: T,
    reference_cp: V3<T>,
}

use Hardpoint::{Lca1, Lca2, Lca3, Spn, Tr1, Tr2, Uca1, Uca2, Uca3, Wcn};

/// The pairs of hardpoints that must be apart, and what breaks where they are not.
const PAIRS: [(Hardpoint, Hardpoint, &str); 5] = [
    (Lca1, Lca2, "the lower arm pivot axis is undefined"),
    (Uca1, Uca2, "the upper arm pivot axis is undefined"),
    (Lca3, Uca3, "the kingpin axis is undefined"),
    (Tr1, Tr2, "the tie rod has zero length"),
    (Wcn, Spn, "the spin axis is undefined"),
];

const EPS2: f64 = LENGTH_EPS * LENGTH_EPS;

impl<T: Lane> Checks<T> {
    /// Whether every lane passes every test, the range of the coordinates by the fast bound
    /// of [`Corner::new`] (at most too strict): a compare (and a branch) per test.
    #[inline(always)]
    fn pass(&self) -> bool {
        let c = T::splat;
        let eps2 = c(EPS2);
        let [p0, p1, p2, p3, p4] = self.pairs;
        let pairs = p0.all_ge(eps2) && p1.all_ge(eps2) && p2.all_ge(eps2);
        let pairs = pairs && p3.all_ge(eps2) && p4.all_ge(eps2);
        let cp = &self.reference_cp;
        c(MAX_LENGTH * MAX_LENGTH).all_ge(self.sum)
            && c(0.0).all_lt(self.wheel_radius)
            && c(MAX_LENGTH).all_ge(self.wheel_radius)
            && pairs
            && c(0.0).all_lt(self.wcn_y)
            && c(0.0).all_lt(self.wcn_spn_y)
            && self.lower_r2.all_ge(eps2)
            && self.lower_b.abs().all_ge(c(LENGTH_EPS))
            && self.upper_r2.all_ge(eps2)
            && (self.qy * self.qy).all_ge(eps2 * self.upper_r2)
            && self.steer_arm_radius2.all_ge(eps2)
            && self.v_perp2.all_ge(eps2)
            && (self.y_ref * self.y_ref).all_ge(eps2 * self.v_perp2)
            && cp.x.all_finite()
            && cp.y.all_finite()
            && cp.z.all_finite()
    }
}

impl Checks<f64> {
    /// The first test of [`Checks::pass`] that the corner with hardpoints `hp` fails, as the
    /// error [`Corner::new`] reports, in the order the tests build on one another; except
    /// that where the fast bound on the coordinates fails, they are checked one by one (the
    /// bound is at most too strict).
    #[allow(
        clippy::neg_cmp_op_on_partial_ord,
        reason = "`!(a >= b)` is true for NaN, as the test in `pass` fails for it"
    )]
    fn first_failure(&self, hp: &Hardpoints) -> Option<GeometryError> {
        if !(self.sum <= MAX_LENGTH * MAX_LENGTH) {
            let finite = |p: &Point| p.x.is_finite() && p.y.is_finite() && p.z.is_finite();
            if let Some((h, _)) = hp.iter().find(|(_, p)| !finite(p)) {
                return Some(GeometryError::NotFinite(h));
            }
            let within = |x: f64| x.abs() <= MAX_LENGTH;
            if let Some((h, _)) = hp
                .iter()
                .find(|(_, p)| !(within(p.x) && within(p.y) && within(p.z)))
            {
                return Some(GeometryError::TooFar(h));
            }
        }
        let r = self.wheel_radius;
        if !(r > 0.0 && r <= MAX_LENGTH) {
            return Some(GeometryError::WheelRadius(r));
        }
        for (&(a, b, what), d2) in PAIRS.iter().zip(self.pairs) {
            if !(d2 >= EPS2) {
                return Some(GeometryError::Coincident { a, b, what });
            }
        }
        if !(self.wcn_y > 0.0) {
            return Some(GeometryError::Inboard {
                point: Wcn,
                lateral: self.wcn_y,
            });
        }
        if !(self.wcn_spn_y > 0.0) {
            return Some(GeometryError::Side(
                "SPN must be inboard of WCN (it marks the inboard direction of the spin axis)",
            ));
        }
        let no_lever = |point, a, b| GeometryError::OnAxis {
            point,
            a,
            b,
            what: "the arm has no lever to move it",
        };
        if !(self.lower_r2 >= EPS2) {
            return Some(no_lever(Lca3, Lca1, Lca2));
        }
        if !(self.lower_b.abs() >= LENGTH_EPS) {
            return Some(GeometryError::Reference(
                "the lower arm is at the top or bottom of its arc (LCA3 cannot move both up and down)",
            ));
        }
        if !(self.upper_r2 >= EPS2) {
            return Some(no_lever(Uca3, Uca1, Uca2));
        }
        if !(self.qy * self.qy >= EPS2 * self.upper_r2) {
            return Some(GeometryError::Reference(
                "the upper arm and the kingpin are at a dead point (UCA3's two solutions coincide)",
            ));
        }
        if !(self.steer_arm_radius2 >= EPS2) {
            return Some(GeometryError::OnAxis {
                point: Tr2,
                a: Lca3,
                b: Uca3,
                what: "the upright is not a rigid triangle and cannot be steered",
            });
        }
        if !(self.v_perp2 >= EPS2) {
            return Some(GeometryError::Reference(
                "TR1 lies on the kingpin axis, so the tie rod cannot steer the upright",
            ));
        }
        if !(self.y_ref * self.y_ref >= EPS2 * self.v_perp2) {
            return Some(GeometryError::Reference(
                "the tie rod and the steering arm are in line (dead point of the steering)",
            ));
        }
        // Not finite only when a_x² + a_y² is 0: a spin axis vertical to within 1e-154 (a
        // fuzz finding: its reference contact patch was infinite).
        let cp = &self.reference_cp;
        if !(cp.x.is_finite() && cp.y.is_finite() && cp.z.is_finite()) {
            return Some(GeometryError::Reference(
                "the spin axis is vertical: the wheel lies flat and has no contact patch",
            ));
        }
        None
    }
}

impl<T: Lane> Mechanism<T> {
    /// The closed-form pose at LCA3 travel `t` and corner-frame rack displacement `rack` of
    /// the corner in each lane (see [`Corner::solve_lca3_lanes`]).
    #[inline(always)]
    fn solve(&self, t: T, rack: T) -> Result<PoseLanes<T>, Joint> {
        let c = T::splat;
        // 1. Lower arm: z(θ) = c_z + a cosθ + b sinθ with (a, b) = (e1.z, e2.z).
        let lo = &self.lower;
        let (a, b) = (lo.e1.z, lo.e2.z);
        let s = (self.lca3_z + t) - lo.centre.z;
        let disc = (a * a + b * b) - s * s;
        if disc.any_negative_or_nan() {
            return Err(Joint::Lca3);
        }
        let root = self.lower_sign * disc.sqrt();
        let inv = self.lower_inv_r2z;
        let cos = (s * a - root * b) * inv;
        let sin = (s * b + root * a) * inv;
        let lca3 = lo.centre + lo.e1.scale(cos) + lo.e2.scale(sin);

        // 2. Upper arm: circle (radius r_u about its centre) ∩ sphere(LCA3, kingpin length).
        // In-plane coordinates in units of r_u (e1, e2 have length r_u): the unit circle meets
        // the circle about (qx, qy) where |p − q|² = (L² − distance of LCA3 from the plane)/r_u².
        let up = &self.upper;
        let q = lca3 - up.centre;
        let inv_r2u = self.upper_inv_r2;
        let qx = q.dot(&up.e1) * inv_r2u;
        let qy = q.dot(&up.e2) * inv_r2u;
        let q2 = qx * qx + qy * qy;
        // k = (1 − ρ² + |q|²)/2 with ρ² = (L² − |q_3d|²)/r_u² + |q|²: the |q|² cancel.
        let k = c(0.5) * (c(1.0) - (self.kingpin_len2 - q.norm_squared()) * inv_r2u);
        let disc = q2 - k * k;
        if disc.any_negative_or_nan() || q2.any_zero() {
            return Err(Joint::Uca3);
        }
        let root = self.upper_sign * disc.sqrt();
        let inv = c(1.0) / q2;
        let u = (k * qx - root * qy) * inv;
        let w = (k * qy + root * qx) * inv;
        let uca3 = up.centre + up.e1.scale(u) + up.e2.scale(w);

        // 3. Tie rod: steering-arm circle about the kingpin axis ∩ sphere(TR1, tie-rod length).
        let kp = (uca3 - lca3).scale(self.kingpin_inv_len);
        let centre = lca3 + kp.scale(self.steer_arm_offset);
        let tr1 = V3::new(self.tr1.x, self.tr1.y + rack, self.tr1.z);
        let w = tr1 - centre;
        let h = w.dot(&kp);
        let w_perp = w - kp.scale(h);
        let p2 = w_perp.norm_squared();
        let rs2 = self.steer_arm_radius2;
        // In the plane ⟂ kp through the centre, with b1 = w⊥/|w⊥| and b2 = kp × b1,
        // TR2 − centre = x b1 + y b2 with x = k/|w⊥|, y = ±√(rs² |w⊥|² − k²)/|w⊥|.
        let k = c(0.5) * (rs2 - (self.tie_rod_len2 - h * h) + p2);
        let disc = rs2 * p2 - k * k;
        if disc.any_negative_or_nan() || p2.any_zero() {
            return Err(Joint::Tr2);
        }
        let root = self.tie_rod_sign * disc.sqrt();
        // TR2 − centre = (k w⊥ + root (kp × w⊥)) / |w⊥|², of length rs.
        let arm = (w_perp.scale(k) + kp.cross(&w_perp).scale(root)).scale(c(1.0) / p2);
        let tr2 = centre + arm;
        let m = arm.scale(self.steer_arm_inv_radius);

        // 4. Upright frame carries WCN, SPN and the spin axis.
        let n = kp.cross(&m);
        let wcn = lca3 + carry(&kp, &m, &n, &self.wcn_local);
        let axis = carry(&kp, &m, &n, &self.spin_local);
        let spn = wcn - axis.scale(self.spin_len);
        // Contact patch: d = −ẑ + (ẑ·a) a, |d| = sqrt(a_x² + a_y²) (see `contact_patch_axis`).
        let h2 = axis.x * axis.x + axis.y * axis.y;
        let d = V3::new(axis.z * axis.x, axis.z * axis.y, -h2);
        let cp = wcn + d.scale(self.wheel_radius / h2.sqrt());
        Ok(PoseLanes {
            lca3,
            uca3,
            tr1,
            tr2,
            wcn,
            spn,
            axis,
            cp,
        })
    }
}

/// The circle that `outer` describes about the axis `inner1`–`inner2`, in every lane; `e1`
/// points to `outer`. Returns the circle and its radius squared.
#[inline(always)]
fn arm_circle<T: Lane>(inner1: &V3<T>, inner2: &V3<T>, outer: &V3<T>) -> (Circle<T>, T) {
    let d = *inner1 - *inner2;
    let axis = d.scale(T::splat(1.0) / d.norm_squared().sqrt());
    let rel = *outer - *inner1;
    let centre = *inner1 + axis.scale(rel.dot(&axis));
    let e1 = *outer - centre;
    let r2 = e1.norm_squared();
    let e2 = axis.cross(&e1);
    (Circle { centre, e1, e2 }, r2)
}

/// `v` in every lane.
#[inline(always)]
fn splat3<T: Lane>(v: &V3<f64>) -> V3<T> {
    V3::new(T::splat(v.x), T::splat(v.y), T::splat(v.z))
}

impl Mechanism<f64> {
    /// The same corner in every lane of `T`.
    #[inline(always)]
    fn splat<T: Lane>(&self) -> Mechanism<T> {
        let c = T::splat;
        let circle = |k: &Circle<f64>| Circle {
            centre: splat3(&k.centre),
            e1: splat3(&k.e1),
            e2: splat3(&k.e2),
        };
        Mechanism {
            lower: circle(&self.lower),
            lower_inv_r2z: c(self.lower_inv_r2z),
            lower_sign: c(self.lower_sign),
            upper: circle(&self.upper),
            upper_inv_r2: c(self.upper_inv_r2),
            upper_sign: c(self.upper_sign),
            kingpin_len2: c(self.kingpin_len2),
            kingpin_inv_len: c(self.kingpin_inv_len),
            steer_arm_offset: c(self.steer_arm_offset),
            steer_arm_radius2: c(self.steer_arm_radius2),
            steer_arm_inv_radius: c(self.steer_arm_inv_radius),
            tie_rod_len2: c(self.tie_rod_len2),
            tie_rod_sign: c(self.tie_rod_sign),
            wcn_local: splat3(&self.wcn_local),
            spin_local: splat3(&self.spin_local),
            spin_len: c(self.spin_len),
            wheel_radius: c(self.wheel_radius),
            lca3_z: c(self.lca3_z),
            tr1: splat3(&self.tr1),
        }
    }
}

/// The mechanism of the corner with hardpoints `p` (corner frame, [`Hardpoint::ALL`] order)
/// in every lane, its reference contact patch and spin axis, and what [`Corner::new`] tests
/// of it: [`Corner::new`] (`T = f64`) and [`CornerLanes::new`], so each lane has the bits
/// of its corner alone (`corner_lanes_equal_single_corners`).
#[inline(always)]
fn prepare<T: Lane>(p: [V3<T>; 10], wheel_radius: T) -> (Mechanism<T>, V3<T>, V3<T>, Checks<T>) {
    let c = T::splat;
    let [lca1, lca2, lca3, uca1, uca2, uca3, tr1, tr2, wcn, spn] = p;
    // Summed as a tree (the test does not depend on the order): a row of 30 dependent
    // additions was a long wait at the start of every evaluation.
    let s = [
        lca1.norm_squared(),
        lca2.norm_squared(),
        lca3.norm_squared(),
        uca1.norm_squared(),
        uca2.norm_squared(),
        uca3.norm_squared(),
        tr1.norm_squared(),
        tr2.norm_squared(),
        wcn.norm_squared(),
        spn.norm_squared(),
    ];
    let sum = (((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]))) + (s[8] + s[9]);
    let kingpin_len2 = (lca3 - uca3).norm_squared();
    let tie_rod_len2 = (tr1 - tr2).norm_squared();
    let spin = wcn - spn;
    let spin_len2 = spin.norm_squared();
    let pairs = [
        (lca1 - lca2).norm_squared(),
        (uca1 - uca2).norm_squared(),
        kingpin_len2,
        tie_rod_len2,
        spin_len2,
    ];

    // 1. Lower arm circle; the branch continuous with θ = 0 (see `solve_lca3`).
    let (lower, lower_r2) = arm_circle(&lca1, &lca2, &lca3);
    let b = lower.e2.z;
    // `±1` with the sign of `x`, a bit operation (`x` is never zero or NaN where the corner
    // passes the tests).
    let sign = |x: T| c(1.0).copysign(x);
    let lower_sign = -sign(b);

    // 2. Upper arm circle and kingpin sphere.
    let (upper, upper_r2) = arm_circle(&uca1, &uca2, &uca3);
    let kingpin = uca3 - lca3;
    let kingpin_inv_len = c(1.0) / kingpin_len2.sqrt();
    // The in-plane coordinate of LCA3 along e2 (times r_u): zero at a dead point.
    let qy = (lca3 - upper.centre).dot(&upper.e2);
    let upper_sign = sign(-qy);

    // 3. Upright frame and steering arm.
    let kp = kingpin.scale(kingpin_inv_len);
    let rel = tr2 - lca3;
    let steer_arm_offset = rel.dot(&kp);
    let arm = rel - kp.scale(steer_arm_offset);
    let steer_arm_radius2 = arm.norm_squared();
    let steer_arm_inv_radius = c(1.0) / steer_arm_radius2.sqrt();
    let m = arm.scale(steer_arm_inv_radius);
    let n = kp.cross(&m);
    // Branch of TR2: the sign of its component along kp × (TR1 − c)⊥.
    let centre = lca3 + kp.scale(steer_arm_offset);
    let v = tr1 - centre;
    let v_perp = v - kp.scale(v.dot(&kp));
    let v_perp2 = v_perp.norm_squared();
    // y_ref · |v⊥|: its sign is the branch, its size (over |v⊥|) the distance from the dead
    // point.
    let y_ref = (tr2 - centre).dot(&kp.cross(&v_perp));

    let spin_len = spin_len2.sqrt();
    let spin_inv_len = c(1.0) / spin_len;
    // As `contact_patch` computes it, so that the reference pose is reproducible.
    let axis = V3::new(spin.x / spin_len, spin.y / spin_len, spin.z / spin_len);
    let h2 = axis.x * axis.x + axis.y * axis.y;
    let d = V3::new(axis.z * axis.x, axis.z * axis.y, -h2);
    let reference_cp = wcn + d.scale(wheel_radius / h2.sqrt());
    let local = |d: &V3<T>| V3::new(d.dot(&kp), d.dot(&m), d.dot(&n));
    let mech = Mechanism {
        lower,
        lower_inv_r2z: c(1.0) / (lower.e1.z * lower.e1.z + b * b),
        lower_sign,
        upper,
        upper_inv_r2: c(1.0) / upper_r2,
        upper_sign,
        kingpin_len2,
        kingpin_inv_len,
        steer_arm_offset,
        steer_arm_radius2,
        steer_arm_inv_radius,
        tie_rod_len2,
        tie_rod_sign: sign(y_ref),
        wcn_local: local(&(wcn - lca3)),
        spin_local: local(&spin).scale(spin_inv_len),
        spin_len,
        wheel_radius,
        lca3_z: lca3.z,
        tr1,
    };
    let checks = Checks {
        sum,
        wheel_radius,
        pairs,
        wcn_y: wcn.y,
        wcn_spn_y: wcn.y - spn.y,
        lower_r2,
        lower_b: b,
        upper_r2,
        qy,
        steer_arm_radius2,
        v_perp2,
        y_ref,
        reference_cp,
    };
    (mech, reference_cp, axis, checks)
}

/// A corner prepared for solving: the constants of its mechanism (thesis §2.1.1).
///
/// Preparing it costs a few hundred floating-point operations and no heap allocation, so an
/// optimiser can build one for every candidate geometry; solving a pose then takes four
/// square roots and three divisions, and no trigonometry.
///
/// ```
/// use hardpoint_kinematics::{Corner, Hardpoints, Point, Side, TravelAt};
/// // VulpesR rear left, converted to the corner frame (x forward, y outboard, z up).
/// let hp = Hardpoints::from_arrays([
///     [-2038.67, 411.71, 132.32], [-2241.15, 408.20, 126.21], [-2135.0, 600.0, 140.0],
///     [-2040.56, 416.25, 275.20], [-2241.48, 417.31, 270.74], [-2153.0, 578.0, 315.0],
///     [-2234.8, 411.45, 194.6], [-2225.0, 582.0, 220.0], [-2143.6, 620.5, 220.07],
///     [-2143.6, 595.5, 219.34],
/// ]);
/// let corner = Corner::new(&hp, Side::Left, 210.0)?;
/// let up = corner.solve(30.0, 0.0, TravelAt::Lca3)?;
/// assert!((up.lca3.z - 170.0).abs() < 1e-12);
/// // Link lengths are kept.
/// let l = |a: Point, b: Point| (a - b).norm();
/// assert!((l(up.uca3, up.lca3) - l(hp.0[5], hp.0[2])).abs() < 1e-9);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    reference: Hardpoints,
    /// Contact patch of the reference pose.
    reference_cp: Point,
    /// The unit spin axis of the reference pose.
    reference_axis: Point,
    side: Side,
    mech: Mechanism<f64>,
}

use crate::frame::Side;

/// The contact patch of a wheel of radius `radius` with centre `wcn` and unit spin axis `a`.
#[inline(always)]
fn contact_patch_axis(wcn: &Point, a: &Point, radius: f64) -> Point {
    // d = −ẑ + (ẑ·a) a, |d| = sqrt(1 − a_z²) = sqrt(a_x² + a_y²) for a unit a (the second
    // form never cancels to a negative number; it is 0 only for a vertical spin axis, whose
    // wheel has no lowest point, and the pose is then reported degenerate).
    let h2 = a.x * a.x + a.y * a.y;
    let d = Point::new(a.z * a.x, a.z * a.y, -h2);
    wcn + d * (radius / h2.sqrt())
}

/// The moving points of one pose in each lane of `T` (corner frame, mm): what
/// [`Corner::solve_lca3_lanes`] gives, before it is split into [`Pose`]s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseLanes<T> {
    /// Lower ball joint.
    pub lca3: V3<T>,
    /// Upper ball joint.
    pub uca3: V3<T>,
    /// Tie-rod inner end.
    pub tr1: V3<T>,
    /// Tie-rod outer end.
    pub tr2: V3<T>,
    /// Wheel centre.
    pub wcn: V3<T>,
    /// Spin-axis point.
    pub spn: V3<T>,
    /// Unit spin axis, outboard.
    pub axis: V3<T>,
    /// Contact patch.
    pub cp: V3<T>,
}

impl<T: Lane> PoseLanes<T> {
    /// Lane `i` as a pose solved at LCA3 travel `t` and rack displacement `rack`.
    #[inline(always)]
    pub fn get(&self, i: usize, t: f64, rack: f64) -> Pose {
        Pose {
            lca3: self.lca3.get(i),
            uca3: self.uca3.get(i),
            tr1: self.tr1.get(i),
            tr2: self.tr2.get(i),
            wcn: self.wcn.get(i),
            spn: self.spn.get(i),
            cp: self.cp.get(i),
            axis: self.axis.get(i),
            lca3_travel: t,
            rack_outboard: rack,
        }
    }

    /// Whether every coordinate of every lane is finite (see [`Corner::solve_rack`]: a pose
    /// that is not is degenerate).
    ///
    /// TR2 and SPN need no test of their own. The upright frame `(kp, m, n)` that carries WCN
    /// also gives `m = (TR2 − centre)/r`, and a coordinate of the frame that is not finite
    /// makes a coordinate of WCN not finite (its multiplier in `wcn_local` is finite, and
    /// `0 · ∞` is NaN); SPN is WCN less the (tested) unit axis times a finite length. So
    /// callers that need neither point let the compiler drop SPN's computation.
    #[inline(always)]
    pub fn all_finite(&self) -> bool {
        let s = |p: &V3<T>| p.x + p.y + p.z;
        let sum = s(&self.lca3) + s(&self.uca3) + s(&self.wcn) + s(&self.cp) + s(&self.axis);
        sum.all_finite()
    }
}

/// The vector with coordinates `l` in the basis `(e1, e2, e3)` of every lane.
#[inline(always)]
fn carry<T: Lane>(e1: &V3<T>, e2: &V3<T>, e3: &V3<T>, l: &V3<T>) -> V3<T> {
    e1.scale(l.x) + e2.scale(l.y) + e3.scale(l.z)
}

impl Corner {
    /// Prepares a corner from its ten hardpoints **in the corner frame**, the side it is on
    /// and the loaded wheel radius (mm). Checks that the mechanism is not degenerate and that it
    /// assembles robustly (not at a dead point) in the reference position.
    ///
    /// `#[inline(always)]`, as the other entry points of the optimiser's evaluation, so that
    /// it is compiled into each caller's `hardpoint_simd::dispatch`.
    #[inline(always)]
    pub fn new(hp: &Hardpoints, side: Side, wheel_radius: f64) -> Result<Corner, GeometryError> {
        let (mech, reference_cp, reference_axis, checks) =
            prepare::<f64>(hp.0.map(|p| V3::new(p.x, p.y, p.z)), wheel_radius);
        if let Some(e) = checks.first_failure(hp) {
            return Err(e);
        }
        Ok(Corner {
            reference: *hp,
            reference_cp: reference_cp.get(0),
            reference_axis: reference_axis.get(0),
            side,
            mech,
        })
    }

    /// The reference hardpoints (corner frame).
    pub fn reference(&self) -> &Hardpoints {
        &self.reference
    }

    /// The side of the vehicle this corner is on.
    pub fn side(&self) -> Side {
        self.side
    }

    /// The loaded wheel radius (mm).
    pub fn wheel_radius(&self) -> f64 {
        self.mech.wheel_radius
    }

    /// The rack displacement in this corner's frame (positive outboard) for a steer input
    /// (positive when the rack moves towards the vehicle's right).
    #[inline]
    pub fn rack_outboard(&self, steer: f64) -> f64 {
        match self.side {
            Side::Left => -steer,
            Side::Right => steer,
        }
    }

    /// The steer (the vehicle's rack displacement, positive towards its right) of a
    /// corner-frame rack displacement, as errors report it: the inverse of
    /// [`Corner::rack_outboard`], with a zero rack reported as 0 (not −0).
    fn steer_of_rack(&self, rack_outboard: f64) -> f64 {
        let steer = self.rack_outboard(rack_outboard);
        if steer == 0.0 { 0.0 } else { steer }
    }

    /// The reference pose (travel 0, steer 0): the input points themselves.
    #[inline]
    pub fn reference_pose(&self) -> Pose {
        let hp = &self.reference;
        Pose {
            lca3: hp[Hardpoint::Lca3],
            uca3: hp[Hardpoint::Uca3],
            tr1: hp[Hardpoint::Tr1],
            tr2: hp[Hardpoint::Tr2],
            wcn: hp[Hardpoint::Wcn],
            spn: hp[Hardpoint::Spn],
            cp: self.reference_cp,
            axis: self.reference_axis,
            lca3_travel: 0.0,
            rack_outboard: 0.0,
        }
    }

    /// The range of LCA3 travel (mm) the lower arm allows: the lowest and highest point of its
    /// circle relative to the reference.
    pub fn lca3_travel_range(&self) -> (f64, f64) {
        let lower = &self.mech.lower;
        let r = lower.e1.z.hypot(lower.e2.z);
        let z0 = self.reference[Hardpoint::Lca3].z - lower.centre.z;
        (-r - z0, r - z0)
    }

    /// Solves the pose at `travel` (mm, bump positive, measured as `at` says) and `steer`
    /// (rack displacement in mm, positive towards the vehicle's right).
    #[inline]
    pub fn solve(&self, travel: f64, steer: f64, at: TravelAt) -> Result<Pose, PoseError> {
        self.solve_rack(travel, self.rack_outboard(steer), at)
    }

    /// Like [`Corner::solve`], but with the rack displacement given in this corner's frame
    /// (positive outboard). The mirrored opposite corner of an axle is solved with the negated
    /// rack displacement of this one. An error's `steer` is the vehicle's rack displacement
    /// of this corner, as every [`PoseError`] reports it.
    #[inline]
    pub fn solve_rack(
        &self,
        travel: f64,
        rack_outboard: f64,
        at: TravelAt,
    ) -> Result<Pose, PoseError> {
        if !(travel.is_finite() && rack_outboard.is_finite()) {
            return Err(PoseError::NotFinite {
                travel,
                steer: self.steer_of_rack(rack_outboard),
            });
        }
        let pose = match at {
            TravelAt::Lca3 => self.solve_lca3(travel, rack_outboard),
            TravelAt::WheelCentre => self.solve_wheel_centre(travel, rack_outboard),
        };
        // Checked where it is, returned as it is (no copies of the pose).
        match &pose {
            Ok(p) if !all_finite(p) => Err(degenerate(travel, self.steer_of_rack(rack_outboard))),
            _ => pose,
        }
    }

    /// Closed-form pose at LCA3 travel `t` (mm, up positive) and corner-frame rack
    /// displacement `rack` (mm, positive outboard).
    ///
    /// Four square roots, three divisions, no trigonometry, no allocation.
    pub fn solve_lca3(&self, t: f64, rack: f64) -> Result<Pose, PoseError> {
        if t == 0.0 && rack == 0.0 {
            // Exactly the input, not merely to rounding.
            return Ok(self.reference_pose());
        }
        match self.solve_lca3_lanes(t, rack) {
            Ok(p) => Ok(p.get(0, t, rack)),
            Err(joint) => Err(PoseError::Unreachable {
                joint,
                travel: t,
                steer: self.steer_of_rack(rack),
            }),
        }
    }

    /// Two closed-form poses at once, `[solve_lca3(t[0], rack[0]), solve_lca3(t[1], rack[1])]`
    /// bit for bit, for about the price of one: the two are solved in the two lanes of
    /// [`F64x2`].
    ///
    /// ```
    /// # use hardpoint_kinematics::Suspension;
    /// # let corner = Suspension::load("../../examples/vulpes-r/suspension.toml")?.corner()?;
    /// let [up, down] = corner.solve_lca3_pair([30.0, -30.0], [0.0, 0.0]);
    /// assert_eq!(up?, corner.solve_lca3(30.0, 0.0)?);
    /// assert_eq!(down?, corner.solve_lca3(-30.0, 0.0)?);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn solve_lca3_pair(&self, t: [f64; 2], rack: [f64; 2]) -> [Result<Pose, PoseError>; 2] {
        let single = || [0, 1].map(|i| self.solve_lca3(t[i], rack[i]));
        if (t[0] == 0.0 && rack[0] == 0.0) || (t[1] == 0.0 && rack[1] == 0.0) {
            return single();
        }
        match self.solve_lca3_lanes(F64x2::new(t), F64x2::new(rack)) {
            Ok(p) => [Ok(p.get(0, t[0], rack[0])), Ok(p.get(1, t[1], rack[1]))],
            // One lane does not assemble: let the single solve say which joint, for each.
            Err(_) => single(),
        }
    }

    /// [`Corner::solve_rack`] of two positions, as [`Corner::solve_lca3_pair`] (travel at
    /// LCA3) or one after the other (at the wheel centre).
    pub fn solve_rack_pair(
        &self,
        travel: [f64; 2],
        rack_outboard: [f64; 2],
        at: TravelAt,
    ) -> [Result<Pose, PoseError>; 2] {
        let finite = travel.iter().chain(&rack_outboard).all(|x| x.is_finite());
        match at {
            TravelAt::Lca3 if finite => {
                let [a, b] = self.solve_lca3_pair(travel, rack_outboard);
                [
                    a.and_then(|p| {
                        check_finite(p, travel[0], self.steer_of_rack(rack_outboard[0]))
                    }),
                    b.and_then(|p| {
                        check_finite(p, travel[1], self.steer_of_rack(rack_outboard[1]))
                    }),
                ]
            }
            _ => [0, 1].map(|i| self.solve_rack(travel[i], rack_outboard[i], at)),
        }
    }

    /// The closed-form pose at LCA3 travel `t` and corner-frame rack displacement `rack` in
    /// every lane of `T`, or the first joint that does not assemble in some lane: the routine
    /// behind [`Corner::solve_lca3`] (`T = f64`) and [`Corner::solve_lca3_pair`]
    /// ([`F64x2`]), for callers that work on lanes themselves.
    ///
    /// Unlike [`Corner::solve_lca3`] it does not return the reference points exactly at
    /// `t = rack = 0` (only to rounding), and it does not check that the points are finite
    /// ([`PoseLanes::all_finite`]).
    ///
    /// ```
    /// # use hardpoint_kinematics::Suspension;
    /// use hardpoint_simd::lanes::{F64x2, Lane};
    /// # let corner = Suspension::load("../../examples/vulpes-r/suspension.toml")?.corner()?;
    /// let lanes = corner.solve_lca3_lanes(F64x2::new([-30.0, 30.0]), F64x2::splat(0.0)).unwrap();
    /// assert_eq!(lanes.get(1, 30.0, 0.0), corner.solve_lca3(30.0, 0.0)?);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[doc(hidden)]
    #[inline(always)]
    pub fn solve_lca3_lanes<T: Lane>(&self, t: T, rack: T) -> Result<PoseLanes<T>, Joint> {
        self.mech.splat::<T>().solve(t, rack)
    }

    /// The contact patch of a wheel with centre `wcn` and spin-axis point `spn`: the lowest
    /// point (body vertical) of the circle of the wheel radius about the spin axis.
    #[inline]
    pub fn contact_patch(&self, wcn: &Point, spn: &Point) -> Point {
        contact_patch_axis(wcn, &(wcn - spn).normalize(), self.mech.wheel_radius)
    }

    /// Finds the LCA3 travel that puts the wheel centre at `travel` above its reference height,
    /// to [`TRAVEL_TOL`], on the branch continuous with the reference: the first such LCA3
    /// travel met when moving away from the reference.
    ///
    /// The wheel-centre height is usually monotonic in LCA3 travel, and a secant iteration from
    /// the reference finds the root in a few steps. Near the top of the lower arm's arc it can
    /// peak and fall again; a root is then only accepted if the height still rises through it
    /// in the reference's sense, and otherwise the first crossing is bracketed by marching
    /// from the reference and refined by the Illinois method.
    fn solve_wheel_centre(&self, travel: f64, rack: f64) -> Result<Pose, PoseError> {
        let z_ref = self.reference[Hardpoint::Wcn].z;
        let fail = PoseError::WheelCentreTravel {
            travel,
            steer: self.steer_of_rack(rack),
        };
        let g = |t: f64| -> Result<(Pose, f64), PoseError> {
            let p = self.solve_lca3(t, rack).map_err(|e| retravel(e, travel))?;
            let r = p.wcn.z - z_ref - travel;
            Ok((p, r))
        };
        let (p0, r0) = g(0.0)?;
        if r0.abs() <= TRAVEL_TOL {
            return Ok(p0);
        }
        let slope0 = {
            // Both probes in one two-lane solve (bit for bit the two single solves).
            let d = 1e-3;
            let [pp, pm] = self.solve_lca3_pair([d, -d], [rack, rack]);
            let height = |p: Result<Pose, PoseError>| -> Result<f64, PoseError> {
                Ok(p.map_err(|e| retravel(e, travel))?.wcn.z - z_ref - travel)
            };
            let rp = height(pp)?;
            let rm = height(pm)?;
            (rp - rm) / (2.0 * d)
        };
        if slope0.is_nan() || slope0.abs() <= 1e-9 {
            return Err(fail);
        }
        if let Some(pose) = self.wheel_centre_secant(&g, r0, slope0) {
            return Ok(pose);
        }
        self.wheel_centre_bracketed(&g, r0, slope0)
            .map_err(|e| match e {
                PoseError::WheelCentreTravel { .. } => fail,
                other => other,
            })
    }

    /// The fast path: secant steps from the reference. `None` if it does not converge cleanly
    /// to a root where the height rises in the reference's sense.
    fn wheel_centre_secant(
        &self,
        g: &dyn Fn(f64) -> Result<(Pose, f64), PoseError>,
        r0: f64,
        slope0: f64,
    ) -> Option<Pose> {
        let (lo, hi) = self.lca3_travel_range();
        let (mut t0, mut r0, mut slope) = (0.0, r0, slope0);
        let mut t1 = (t0 - r0 / slope).clamp(lo, hi);
        for _ in 0..30 {
            let (pose, r1) = g(t1).ok()?;
            let dt = t1 - t0;
            let s = if dt != 0.0 { (r1 - r0) / dt } else { slope };
            if s.is_nan() || s.signum() != slope0.signum() || s.abs() <= 1e-9 {
                return None;
            }
            if r1.abs() <= TRAVEL_TOL {
                return Some(pose);
            }
            slope = s;
            t0 = t1;
            r0 = r1;
            let next = (t1 - r1 / slope).clamp(lo, hi);
            if next == t1 {
                return None;
            }
            t1 = next;
        }
        None
    }

    /// The robust path: march from the reference towards the root in 64 steps up to the end
    /// of the lower arm's range (or the first pose that does not assemble), take the first
    /// sign change and refine it by the Illinois method.
    ///
    /// A target just below a peak of the height is met twice, perhaps less than a step apart,
    /// with no sign change between the samples. So the march also reads the height's slope at
    /// each sample: where the height stops moving towards the target within a step, the
    /// extremum is found by bisection on the slope's sign and, if it reaches the target, the
    /// first crossing is bracketed before it.
    fn wheel_centre_bracketed(
        &self,
        g: &dyn Fn(f64) -> Result<(Pose, f64), PoseError>,
        r0: f64,
        slope0: f64,
    ) -> Result<Pose, PoseError> {
        const STEPS: usize = 64;
        let (lo, hi) = self.lca3_travel_range();
        let end = if -r0 / slope0 > 0.0 { hi } else { lo };
        // March in steps of `h`; where a pose does not assemble, go back to the last one that
        // did and march on in steps eight times smaller, so a crossing just before the
        // assembly limit is not missed.
        let mut h = end / STEPS as f64;
        // Whether the height moves towards the target when the travel goes on towards `end`
        // from `t`: probed ahead, or behind where the corner does not assemble ahead (at the
        // end of the arm's range); `None` where neither probe assembles.
        let probe = 1e-4 * end.signum();
        let approaching = |t: f64, r: f64| match g(t + probe) {
            Ok((_, ahead)) => Some(ahead.abs() < r.abs()),
            Err(_) => g(t - probe).ok().map(|(_, behind)| behind.abs() > r.abs()),
        };
        let (mut a, mut fa) = (0.0, r0);
        let mut a_approaching = approaching(a, fa);
        let mut bracket = None;
        let mut blocked = None;
        while bracket.is_none() && blocked.is_none() {
            let t = if (a + h - end) * end.signum() >= 0.0 {
                end
            } else {
                a + h
            };
            match g(t) {
                Ok((pose, r)) => {
                    if r.abs() <= TRAVEL_TOL {
                        return Ok(pose);
                    }
                    if r.signum() != fa.signum() {
                        bracket = Some((a, fa, t, r));
                        continue;
                    }
                    let t_approaching = approaching(t, r);
                    if a_approaching == Some(true) && t_approaching == Some(false) {
                        // An extremum of the height in (a, t): bisect on the slope's sign.
                        let (mut lo, mut flo, mut hi) = (a, fa, t);
                        for _ in 0..200 {
                            let m = 0.5 * (lo + hi);
                            if m == lo || m == hi {
                                break;
                            }
                            let Ok((pose, rm)) = g(m) else { break };
                            if rm.abs() <= TRAVEL_TOL {
                                return Ok(pose);
                            }
                            if rm.signum() != fa.signum() {
                                // The height approached the target all the way to `lo`.
                                bracket = Some((lo, flo, m, rm));
                                break;
                            }
                            match approaching(m, rm) {
                                Some(true) => (lo, flo) = (m, rm),
                                Some(false) => hi = m,
                                None => break,
                            }
                        }
                        if bracket.is_some() {
                            continue;
                        }
                    }
                    if t == end {
                        blocked = Some(PoseError::WheelCentreTravel {
                            travel: 0.0,
                            steer: 0.0,
                        });
                    } else {
                        (a, fa, a_approaching) = (t, r, t_approaching);
                    }
                }
                Err(e) => {
                    if h.abs() > 1e-9 * (1.0 + end.abs()) {
                        h /= 8.0;
                    } else {
                        blocked = Some(e);
                    }
                }
            }
        }
        let Some((mut a, mut fa, mut b, mut fb)) = bracket else {
            return Err(blocked.unwrap_or(PoseError::WheelCentreTravel {
                travel: 0.0,
                steer: 0.0,
            }));
        };
        let mut side = 0;
        for _ in 0..200 {
            let c = (a * fb - b * fa) / (fb - fa);
            let (pose, fc) = g(c)?;
            if fc.abs() <= TRAVEL_TOL || (b - a).abs() <= 1e-13 {
                return Ok(pose);
            }
            if fc.signum() == fb.signum() {
                (b, fb) = (c, fc);
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            } else {
                (a, fa) = (c, fc);
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            }
        }
        g(0.5 * (a + b)).map(|(p, _)| p)
    }
}

/// Several corners at once, one in each lane of `T` (e.g. candidate designs of one
/// optimisation): each lane is bit for bit what [`Corner::new`] and
/// [`Corner::solve_lca3_lanes`] give for its corner alone, for about the price of one corner
/// where the lanes are those of one register.
///
/// It has no error of its own: [`CornerLanes::new`] declines (`None`) when some lane is not
/// a corner that [`Corner::new`] would accept straight away, and [`Corner::new`] of that
/// lane's points then says what is wrong (or, for coordinates near the 1 km limit, which
/// the fast test here does not decide, accepts them).
///
/// ```
/// use hardpoint_simd::lanes::{F64x2, Lane};
/// use hardpoint_kinematics::{Corner, CornerLanes, Hardpoint, Suspension};
/// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let (a, side, radius) = (susp.corner_hardpoints()?, susp.side()?, susp.wheel.radius);
/// let mut b = a;
/// b[Hardpoint::Uca3].z += 5.0;
/// let both = CornerLanes::<F64x2>::new(&[a, b], radius).unwrap();
/// let up = both.solve_lca3(F64x2::splat(30.0), F64x2::splat(0.0)).unwrap();
/// let alone = Corner::new(&b, side, radius)?.solve_lca3(30.0, 0.0)?;
/// assert_eq!(up.get(1, 30.0, 0.0), alone);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornerLanes<T> {
    mech: Mechanism<T>,
    reference: [V3<T>; 10],
    reference_cp: V3<T>,
    reference_axis: V3<T>,
}

impl<T: Lane> CornerLanes<T> {
    /// The corners with hardpoints `designs[i]` (corner frame) in lane `i`, all with wheel
    /// radius `wheel_radius`; `None` unless `designs` has (at least) [`Lane::LANES`] entries
    /// and every lane passes the tests of [`Corner::new`] (see [`CornerLanes`]).
    #[inline(always)]
    pub fn new(designs: &[Hardpoints], wheel_radius: f64) -> Option<Self> {
        let designs = designs.get(..T::LANES)?;
        #[inline(always)]
        fn point<T: Lane>(designs: &[Hardpoints], h: usize) -> V3<T> {
            V3::new(
                T::from_fn(|i| designs[i].0[h].x),
                T::from_fn(|i| designs[i].0[h].y),
                T::from_fn(|i| designs[i].0[h].z),
            )
        }
        let d = designs;
        let reference = [
            point(d, 0),
            point(d, 1),
            point(d, 2),
            point(d, 3),
            point(d, 4),
            point(d, 5),
            point(d, 6),
            point(d, 7),
            point(d, 8),
            point(d, 9),
        ];
        let (mech, reference_cp, reference_axis, checks) =
            prepare(reference, T::splat(wheel_radius));
        checks.pass().then_some(CornerLanes {
            mech,
            reference,
            reference_cp,
            reference_axis,
        })
    }

    /// The reference hardpoints of every lane, in [`Hardpoint::ALL`] order.
    #[inline(always)]
    pub fn reference(&self) -> &[V3<T>; 10] {
        &self.reference
    }

    /// The contact patch of every lane's reference pose ([`Pose::cp`]).
    #[inline(always)]
    pub fn reference_cp(&self) -> &V3<T> {
        &self.reference_cp
    }

    /// The unit spin axis of every lane's reference pose ([`Pose::axis`]).
    #[inline(always)]
    pub fn reference_axis(&self) -> &V3<T> {
        &self.reference_axis
    }

    /// The closed-form pose of every lane's corner at LCA3 travel `t` and corner-frame rack
    /// displacement `rack`, or the first joint that does not assemble in some lane: as
    /// [`Corner::solve_lca3_lanes`] (which see for what it does not check).
    #[inline(always)]
    pub fn solve_lca3(&self, t: T, rack: T) -> Result<PoseLanes<T>, Joint> {
        self.mech.solve(t, rack)
    }
}

/// A pose whose points are not all finite is degenerate (in practice: a spin axis so close
/// to vertical that the wheel has no lowest point, and the contact patch is at infinity).
#[inline]
fn check_finite(pose: Pose, travel: f64, steer: f64) -> Result<Pose, PoseError> {
    if all_finite(&pose) {
        Ok(pose)
    } else {
        Err(degenerate(travel, steer))
    }
}

/// Whether every point of `pose` is finite (one sum: NaN or infinite if one is not).
#[inline]
fn all_finite(pose: &Pose) -> bool {
    let s = |p: &Point| p.x + p.y + p.z;
    (s(&pose.lca3)
        + s(&pose.uca3)
        + s(&pose.tr2)
        + s(&pose.wcn)
        + s(&pose.spn)
        + s(&pose.cp)
        + s(&pose.axis))
    .is_finite()
}

/// The error of a pose that is not finite.
fn degenerate(travel: f64, steer: f64) -> PoseError {
    PoseError::Degenerate {
        what: "the spin axis is vertical, so the wheel has no lowest point (contact patch)",
        travel,
        steer,
    }
}

/// Reports the user's travel (not the internal LCA3 travel) in errors of a wheel-centre solve.
fn retravel(e: PoseError, travel: f64) -> PoseError {
    match e {
        PoseError::Unreachable { joint, steer, .. } => PoseError::Unreachable {
            joint,
            travel,
            steer,
        },
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use crate::{Suspension, TravelAt};

    /// Two poses solved in the lanes of one pair are bit for bit the single solves, also when
    /// one of them is the reference or does not assemble.
    #[test]
    fn pair_solves_equal_single_solves() {
        let corner = Suspension::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/vulpes-r/suspension.toml"
        ))
        .unwrap()
        .corner()
        .unwrap();
        let travels = [
            -250.0,
            -60.0,
            -30.0,
            -0.5,
            0.0,
            1e-9,
            12.25,
            30.0,
            185.0,
            f64::NAN,
        ];
        let racks = [-80.0, -10.0, 0.0, 3.5, 45.0, 70.0];
        let points: Vec<(f64, f64)> = travels
            .iter()
            .flat_map(|&t| racks.iter().map(move |&r| (t, r)))
            .collect();
        for &(t0, r0) in &points {
            for &(t1, r1) in &points {
                let pair = corner.solve_lca3_pair([t0, t1], [r0, r1]);
                // Debug text: exact for numbers (shortest round trip) and equal for NaN.
                let same = |a: &Result<crate::Pose, crate::PoseError>, b| {
                    format!("{a:?}") == format!("{b:?}")
                };
                assert!(same(&pair[0], corner.solve_lca3(t0, r0)), "{t0} {r0}");
                assert!(same(&pair[1], corner.solve_lca3(t1, r1)), "{t1} {r1}");
                for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
                    let pair = corner.solve_rack_pair([t0, t1], [r0, r1], at);
                    assert!(same(&pair[0], corner.solve_rack(t0, r0, at)));
                    assert!(same(&pair[1], corner.solve_rack(t1, r1, at)));
                }
                if let (Ok(a), Ok(b)) = (&pair[0], &corner.solve_lca3(t0, r0)) {
                    let bits = |p: &crate::Pose| {
                        [p.lca3, p.uca3, p.tr2, p.wcn, p.spn, p.cp]
                            .map(|q| [q.x.to_bits(), q.y.to_bits(), q.z.to_bits()])
                    };
                    assert_eq!(bits(a), bits(b));
                }
            }
        }
    }
}
