//! STL of a corner's tubes for clearance checks: every member that has a tube in
//! `hardpoint-loads` (wishbone legs, tie rod, push- or pullrod, drop link: the defaults or
//! the file's `[members]` sizes) as a closed 24-sided prism of the tube's outer diameter
//! between its end points, and the tyre as a closed 48-sided cylinder of the wheel's radius
//! and width about the spin axis, centred on the wheel centre (when the file gives a width),
//! for each pose. Binary STL, in the export frame and unit (STL has no unit of its own).
//!
//! Each solid is closed on its own (every edge shared by two triangles, normals outward), so
//! a CAD tool can intersect it with the chassis; solids touch at the joints but are not
//! merged.

use crate::export::{ExportError, PoseSet};
use hardpoint_kinematics::{Point, Suspension};
use std::f64::consts::PI;

/// Sides of a tube's prism.
pub const TUBE_SIDES: usize = 24;
/// Sides of the tyre's prism.
pub const TYRE_SIDES: usize = 48;

/// A triangle, counter-clockwise seen from outside.
pub type Triangle = [Point; 3];

/// A closed prism of `sides` sides inscribed in the cylinder of radius `r` from `a` to `b`.
pub fn prism(a: &Point, b: &Point, r: f64, sides: usize) -> Vec<Triangle> {
    let u = (b - a).normalize();
    // A direction not along u, then two unit vectors square to u with e1 × e2 = u.
    let k = if u.x.abs() < 0.9 {
        Point::x()
    } else {
        Point::y()
    };
    let e1 = u.cross(&k).normalize();
    let e2 = u.cross(&e1);
    let ring = |c: &Point| -> Vec<Point> {
        (0..sides)
            .map(|i| {
                let t = 2.0 * PI * i as f64 / sides as f64;
                c + (e1 * t.cos() + e2 * t.sin()) * r
            })
            .collect()
    };
    let (ra, rb) = (ring(a), ring(b));
    let mut out = Vec::with_capacity(4 * sides);
    for i in 0..sides {
        let j = (i + 1) % sides;
        out.push([ra[i], ra[j], rb[j]]);
        out.push([ra[i], rb[j], rb[i]]);
        out.push([*b, rb[i], rb[j]]);
        out.push([*a, ra[j], ra[i]]);
    }
    out
}

/// The tubes and tyres of `sets` (points in the export unit; `mm_per_unit` converts the
/// tube sizes, which are in mm).
pub fn solids(
    s: &Suspension,
    sets: &[PoseSet],
    mm_per_unit: f64,
) -> Result<Vec<Triangle>, ExportError> {
    let tubes =
        hardpoint_loads::strength::tubes(s).map_err(|e| ExportError::Geometry(e.to_string()))?;
    let mut out = Vec::new();
    for set in sets {
        let (pre, sfx) = (&set.prefix, set.pose.suffix());
        let at = |n: &str| {
            let full = format!("{pre}{n}{sfx}");
            set.points.iter().find(|p| p.name == full).map(|p| p.at)
        };
        for m in &set.members {
            let Some((_, tube)) = tubes
                .iter()
                .find(|(k, _)| format!("{pre}{}{sfx}", k.key()) == m.name)
            else {
                continue;
            };
            let r = tube.outer_diameter / 2.0 / mm_per_unit;
            for w in m.points.windows(2) {
                out.extend(prism(
                    &set.points[w[0]].at,
                    &set.points[w[1]].at,
                    r,
                    TUBE_SIDES,
                ));
            }
        }
        if let (Some(width), Some(wcn), Some(spn)) = (s.wheel.width, at("WCN"), at("SPN")) {
            let axis = (wcn - spn).normalize() * (width / 2.0 / mm_per_unit);
            out.extend(prism(
                &(wcn - axis),
                &(wcn + axis),
                s.wheel.radius / mm_per_unit,
                TYRE_SIDES,
            ));
        }
    }
    Ok(out)
}

/// Binary STL of `triangles` (80-byte header naming `name`, the count, then each
/// triangle's normal and corners as 32-bit floats).
pub fn binary(triangles: &[Triangle], name: &str) -> Vec<u8> {
    let mut out = Vec::with_capacity(84 + 50 * triangles.len());
    let mut header = format!("hardpoint-cad STL: {name}").into_bytes();
    header.resize(80, b' ');
    out.extend_from_slice(&header);
    out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
    for t in triangles {
        let n = (t[1] - t[0]).cross(&(t[2] - t[0])).normalize();
        for p in std::iter::once(&n).chain(t.iter()) {
            for k in 0..3 {
                out.extend_from_slice(&(p[k] as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}
