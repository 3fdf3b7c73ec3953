//! Distances between the straight parts of a corner and the shapes they must clear.
//!
//! Every part is a segment (a tube's axis, or a point as a segment of zero length); its
//! surface is the segment's surface at the tube's radius, which the callers subtract. All
//! in millimetres, in any one Cartesian frame.
//!
//! The functions are written here rather than taken from parry3d: parry3d-f64 0.25 is built on
//! nalgebra 0.34 (a second nalgebra beside the workspace's 0.35) and later versions on glam,
//! so neither shares the workspace's point type.

use hardpoint_kinematics::Point;

/// The shortest distance from `p` to the segment `a`–`b` (a point when `a == b`).
pub fn point_segment(p: &Point, a: &Point, b: &Point) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).norm()
}

/// The shortest distance between the segments `a0`–`a1` and `b0`–`b1`.
///
/// The squared distance `f(s, t) = |a0 + s u − b0 − t v|²` (`u = a1 − a0`, `v = b1 − b0`) is a
/// convex quadratic on the square `0 ≤ s, t ≤ 1`. Its minimum is found in three steps, each
/// the exact minimiser of `f` along one line clamped to the square: `s` from the two lines'
/// common perpendicular (0 for parallel segments), `t` best for that `s`, and, when `t` had to
/// be clamped, `s` best for the clamped `t` (the minimum then lies on that edge).
pub fn segment_segment(a0: &Point, a1: &Point, b0: &Point, b1: &Point) -> f64 {
    let (u, v, w) = (a1 - a0, b1 - b0, a0 - b0);
    let (uu, uv, vv) = (u.dot(&u), u.dot(&v), v.dot(&v));
    let (uw, vw) = (u.dot(&w), v.dot(&w));
    let unit = |x: f64| x.clamp(0.0, 1.0);
    // ∂f/∂s = 0: uu s − uv t = −uw;  ∂f/∂t = 0: uv s − vv t = −vw.
    let (s, t) = if uu == 0.0 && vv == 0.0 {
        (0.0, 0.0)
    } else if uu == 0.0 {
        (0.0, unit(vw / vv))
    } else if vv == 0.0 {
        (unit(-uw / uu), 0.0)
    } else {
        let det = uu * vv - uv * uv;
        let s = if det > 1e-12 * uu * vv {
            unit((uv * vw - vv * uw) / det)
        } else {
            0.0
        };
        let t = (uv * s + vw) / vv;
        if t < 0.0 {
            (unit(-uw / uu), 0.0)
        } else if t > 1.0 {
            (unit((uv - uw) / uu), 1.0)
        } else {
            (s, t)
        }
    };
    (w + u * s - v * t).norm()
}

/// A wheel rim's inner cylinder: the surface at `radius` about the spin axis through the
/// wheel centre, between the axial positions `lo` and `hi` (mm along the outboard spin axis
/// from the wheel centre).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RimCylinder {
    /// Wheel centre.
    pub centre: Point,
    /// Unit spin axis, outboard.
    pub axis: Point,
    /// Inner radius of the rim (mm).
    pub radius: f64,
    /// Inboard edge of the rim (mm along `axis` from `centre`).
    pub lo: f64,
    /// Outboard edge of the rim (mm along `axis` from `centre`).
    pub hi: f64,
}

impl RimCylinder {
    /// The radial room between the rim and the point `p`: [`RimCylinder::room`] of the segment
    /// from `p` to `p`.
    pub fn point_room(&self, p: &Point) -> Option<f64> {
        let r = p - self.centre;
        let s = r.dot(&self.axis);
        (self.lo..=self.hi)
            .contains(&s)
            .then(|| self.radius - (r - self.axis * s).norm())
    }

    /// The radial room between the rim and the segment `p0`–`p1`: the rim's radius less the
    /// largest distance from the spin axis of the part of the segment that lies within the
    /// rim's width (negative when the segment passes through the rim); `None` when no part
    /// of it does.
    ///
    /// The squared distance from the axis is a convex quadratic along the segment, so its
    /// largest value on the clipped part is at one of the clipped part's ends.
    pub fn room(&self, p0: &Point, p1: &Point) -> Option<f64> {
        let (r0, r1) = (p0 - self.centre, p1 - self.centre);
        let (s0, s1) = (r0.dot(&self.axis), r1.dot(&self.axis));
        // The parameters t in 0..1 where lo ≤ s0 + t (s1 − s0) ≤ hi.
        let (mut t_lo, mut t_hi) = (0.0_f64, 1.0_f64);
        let ds = s1 - s0;
        if ds == 0.0 {
            if !(self.lo..=self.hi).contains(&s0) {
                return None;
            }
        } else {
            let (ta, tb) = ((self.lo - s0) / ds, (self.hi - s0) / ds);
            t_lo = t_lo.max(ta.min(tb));
            t_hi = t_hi.min(ta.max(tb));
            if t_lo > t_hi {
                return None;
            }
        }
        let radial = |t: f64| {
            let r = r0 + (r1 - r0) * t;
            (r - self.axis * r.dot(&self.axis)).norm()
        };
        Some(self.radius - radial(t_lo).max(radial(t_hi)))
    }
}

/// A convex volume fixed to the body that the parts must not enter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// The box between the corners `min` and `max`, its edges along the axes.
    Box {
        /// The corner with the smallest coordinates.
        min: Point,
        /// The corner with the largest coordinates.
        max: Point,
    },
    /// The half-space on the side of the plane through `point` that the unit `normal`
    /// points to.
    Plane {
        /// A point of the plane.
        point: Point,
        /// Unit normal, pointing into the volume.
        normal: Point,
    },
    /// The solid cylinder of `radius` about the axis from `a` to `b`, with flat ends.
    Cylinder {
        /// Centre of one end.
        a: Point,
        /// Centre of the other end.
        b: Point,
        /// Radius (mm).
        radius: f64,
    },
}

/// Golden-section steps of [`Shape::segment_distance`]: the bracket shrinks to 0.618⁶⁰ ≈ 3e-13
/// of the segment's length.
const GOLDEN_STEPS: usize = 60;

impl Shape {
    /// The signed distance from `p` to the volume's surface (mm): positive outside, negative
    /// inside (minus the depth to the nearest face).
    pub fn signed_distance(&self, p: &Point) -> f64 {
        match self {
            Shape::Plane { point, normal } => -normal.dot(&(p - point)),
            Shape::Box { min, max } => {
                let centre = (min + max) / 2.0;
                let half = (max - min) / 2.0;
                let q = (p - centre).abs() - half;
                outside_inside(&[q.x, q.y, q.z])
            }
            Shape::Cylinder { a, b, radius } => {
                let axis = b - a;
                let len = axis.norm();
                let u = axis / len;
                let r = p - (a + b) / 2.0;
                let s = r.dot(&u);
                let radial = (r - u * s).norm();
                outside_inside(&[radial - radius, s.abs() - len / 2.0])
            }
        }
    }

    /// The smallest signed distance from a point of the segment `p0`–`p1` to the volume's
    /// surface (mm; negative when the segment enters the volume).
    ///
    /// The signed distance to a convex volume is a convex function of the position along the
    /// segment: exact at the ends for a plane (it is linear), found by golden-section search
    /// for the box and the cylinder.
    pub fn segment_distance(&self, p0: &Point, p1: &Point) -> f64 {
        let at = |t: f64| self.signed_distance(&(p0 + (p1 - p0) * t));
        if let Shape::Plane { .. } = self {
            return at(0.0).min(at(1.0));
        }
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let (mut a, mut b) = (0.0, 1.0);
        let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
        let (mut fc, mut fd) = (at(c), at(d));
        for _ in 0..GOLDEN_STEPS {
            if fc < fd {
                b = d;
                (d, fd) = (c, fc);
                c = b - g * (b - a);
                fc = at(c);
            } else {
                a = c;
                (c, fc) = (d, fd);
                d = a + g * (b - a);
                fd = at(d);
            }
        }
        fc.min(fd).min(at(0.0)).min(at(1.0))
    }
}

/// The signed distance from the excesses `q` of a point over the half-widths of a convex
/// product shape (a box's three axes, a cylinder's radius and half-length): the length of the
/// positive excesses outside, the largest (least negative) excess inside.
fn outside_inside(q: &[f64]) -> f64 {
    let outside = q.iter().map(|x| x.max(0.0).powi(2)).sum::<f64>().sqrt();
    let inside = q.iter().copied().fold(f64::NEG_INFINITY, f64::max).min(0.0);
    outside + inside
}
