//! Independent reference implementations for the packaging tests. Nothing here is shared with
//! the crate: rotations from point correspondences and nalgebra's axis–angle rotations,
//! distances by brute-force sampling, signed distances by clamping.
#![allow(dead_code)]

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

pub type V = Vector3<f64>;

/// The rotation of a rigid body that carries the reference points `a0, b0, c0` to `a, b, c`:
/// `R = N M⁻¹` with `M = [b0 − a0, c0 − a0, (b0 − a0) × (c0 − a0)]` and `N` the same now
/// (a rigid motion keeps the cross product).
pub fn rotation_from_points(before: [V; 3], now: [V; 3]) -> Matrix3<f64> {
    let cols = |p: [V; 3]| {
        let (u, v) = (p[1] - p[0], p[2] - p[0]);
        Matrix3::from_columns(&[u, v, u.cross(&v)])
    };
    cols(now)
        * cols(before)
            .try_inverse()
            .expect("three points not in line")
}

/// The rotation about the unit `axis` through `pivot` that carries `p0` to `p` (both at the
/// same distance from the axis), as nalgebra's axis–angle rotation.
pub fn rotation_about(axis: V, pivot: V, p0: V, p: V) -> Matrix3<f64> {
    let perp = |q: V| {
        let r = q - pivot;
        r - axis * r.dot(&axis)
    };
    let (r0, r1) = (perp(p0), perp(p));
    let angle = axis.dot(&r0.cross(&r1)).atan2(r0.dot(&r1));
    *Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle).matrix()
}

/// The angle between two vectors in degrees, by the arc cosine of the normalised dot product.
pub fn angle_deg(a: V, b: V) -> f64 {
    (a.dot(&b) / (a.norm() * b.norm()))
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

/// `n + 1` evenly spaced points of the segment `a`–`b`.
pub fn samples(a: V, b: V, n: usize) -> impl Iterator<Item = V> {
    (0..=n).map(move |i| a + (b - a) * (i as f64 / n as f64))
}

/// The smallest distance between samples of two segments.
pub fn sampled_segment_distance(a0: V, a1: V, b0: V, b1: V, n: usize) -> f64 {
    let bs: Vec<V> = samples(b0, b1, n).collect();
    samples(a0, a1, n)
        .flat_map(|p| bs.iter().map(move |q| (p - q).norm()))
        .fold(f64::INFINITY, f64::min)
}

/// Rim room by sampling: radius less the largest distance from the axis of the samples whose
/// axial position lies within `lo..=hi` (`span`); `None` when no sample does.
pub fn sampled_rim_room(
    centre: V,
    axis: V,
    radius: f64,
    (lo, hi): (f64, f64),
    a: V,
    b: V,
    n: usize,
) -> Option<f64> {
    samples(a, b, n)
        .filter_map(|p| {
            let r = p - centre;
            let s = r.dot(&axis);
            (lo..=hi).contains(&s).then(|| (r - axis * s).norm())
        })
        .reduce(f64::max)
        .map(|m| radius - m)
}

/// Signed distance to an axis-aligned box: outside, the distance to the nearest point of the
/// box (the point clamped into it); inside, minus the distance to the nearest face.
pub fn box_signed_distance(min: V, max: V, p: V) -> f64 {
    let clamped = V::new(
        p.x.clamp(min.x, max.x),
        p.y.clamp(min.y, max.y),
        p.z.clamp(min.z, max.z),
    );
    if clamped != p {
        return (p - clamped).norm();
    }
    let faces = [
        p.x - min.x,
        max.x - p.x,
        p.y - min.y,
        max.y - p.y,
        p.z - min.z,
        max.z - p.z,
    ];
    -faces.into_iter().fold(f64::INFINITY, f64::min)
}

/// Signed distance to a solid flat-ended cylinder: outside, the distance to the nearest point
/// of it (radial and axial coordinates clamped); inside, minus the distance to the nearest of
/// its mantle and ends.
pub fn cylinder_signed_distance(a: V, b: V, radius: f64, p: V) -> f64 {
    let len = (b - a).norm();
    let u = (b - a) / len;
    let s = (p - a).dot(&u);
    let radial = (p - a - u * s).norm();
    let (sc, rc) = (s.clamp(0.0, len), radial.min(radius));
    if sc != s || rc != radial {
        return (s - sc).hypot(radial - rc);
    }
    -(radius - radial).min(s).min(len - s)
}

/// The smallest value of `f` over samples of the segment.
pub fn sampled_min(a: V, b: V, n: usize, f: impl Fn(V) -> f64) -> f64 {
    samples(a, b, n).map(f).fold(f64::INFINITY, f64::min)
}

/// The distance from `p` to the segment `a`–`b`, by projecting and clamping.
pub fn point_segment_distance(p: V, a: V, b: V) -> f64 {
    let d = b - a;
    let t = if d.norm_squared() > 0.0 {
        ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - a - d * t).norm()
}

/// The distance between two segments by cases: the common perpendicular when its feet lie on
/// both segments, else the least of the four end-to-segment distances (the minimum of a
/// convex function on a square not at an interior stationary point is on an edge).
pub fn segment_distance_by_cases(a0: V, a1: V, b0: V, b1: V) -> f64 {
    let (u, v, w) = (a1 - a0, b1 - b0, a0 - b0);
    let m = nalgebra::Matrix2::new(u.dot(&u), -u.dot(&v), u.dot(&v), -v.dot(&v));
    let rhs = nalgebra::Vector2::new(-u.dot(&w), -v.dot(&w));
    let edges = point_segment_distance(a0, b0, b1)
        .min(point_segment_distance(a1, b0, b1))
        .min(point_segment_distance(b0, a0, a1))
        .min(point_segment_distance(b1, a0, a1));
    match m.lu().solve(&rhs) {
        Some(st) if (0.0..=1.0).contains(&st.x) && (0.0..=1.0).contains(&st.y) => {
            edges.min((w + u * st.x - v * st.y).norm())
        }
        _ => edges,
    }
}
