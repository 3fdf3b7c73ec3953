//! A crank: a body turning about a fixed axis, driven through a link of fixed length.
// `!(x >= tol)` is true for NaN as well as for small x: every such test rejects both.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::{LayoutError, LinkFailure, LinkPoint};
use crate::hardpoints::Point;
use crate::motion::Rotation;
use crate::solver::LENGTH_EPS;

/// Smallest sine of the transmission angle (link to the crank's tangent at the link end)
/// accepted at the reference: below it the layout is at its toggle point.
const TOGGLE_SIN: f64 = 1e-6;

/// A crank turning about the axis through `pivot` with unit direction `axis`; the link end
/// `tip` on it is joined by a link of fixed length to a driving point.
///
/// The tip describes the circle `centre + cos φ e1 + sin φ e2` (`e1 = tip − centre` at the
/// reference, `e2 = axis × e1`, both of the circle's radius).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Crank {
    pub pivot: Point,
    pub axis: Point,
    centre: Point,
    e1: Point,
    e2: Point,
    link_len2: f64,
    /// The branch continuous with the reference (φ = 0).
    sign: f64,
}

impl Crank {
    /// The crank about `pivot`–`axis_point` whose link end is at `tip`, driven from `driver`
    /// (all at the reference). `names` are the file's names of (pivot, axis point, tip) for
    /// the errors.
    pub fn new(
        pivot: Point,
        axis_point: Point,
        tip: Point,
        driver: Point,
        names: [LinkPoint; 3],
    ) -> Result<Crank, LayoutError> {
        let [_, axis_name, tip_name] = names;
        let d = axis_point - pivot;
        if !(d.norm() >= LENGTH_EPS) {
            return Err(LayoutError {
                point: axis_name,
                what: "coincides with the pivot: the axis has no direction",
            });
        }
        let axis = d / d.norm();
        let rel = tip - pivot;
        let centre = pivot + axis * rel.dot(&axis);
        let e1 = tip - centre;
        if !(e1.norm() >= LENGTH_EPS) {
            return Err(LayoutError {
                point: tip_name,
                what: "lies on the axis it turns about: the link cannot turn it",
            });
        }
        let link = tip - driver;
        if !(link.norm() >= LENGTH_EPS) {
            return Err(LayoutError {
                point: tip_name,
                what: "coincides with the other end of its link: the link has zero length",
            });
        }
        let e2 = axis.cross(&e1);
        // b = e2·(driver − centre) = −e2·link: |b|/(r |link|) is the sine of the angle of the
        // link to the crank arm's radius (its transmission angle).
        let b = e2.dot(&(driver - centre));
        if !(b.abs() > TOGGLE_SIN * e1.norm() * link.norm()) {
            return Err(LayoutError {
                point: tip_name,
                what: "the link is in line with the crank arm at the reference (toggle point): it cannot turn it",
            });
        }
        Ok(Crank {
            pivot,
            axis,
            centre,
            e1,
            e2,
            link_len2: link.norm_squared(),
            sign: -b.signum(),
        })
    }

    /// Cosine and sine of the crank's rotation from the reference (right-handed about `axis`)
    /// when the link's other end is at `driver`.
    fn angle(&self, driver: &Point) -> Result<(f64, f64), LinkFailure> {
        let w = driver - self.centre;
        let (a, b) = (self.e1.dot(&w), self.e2.dot(&w));
        let s = 0.5 * (self.e1.norm_squared() + w.norm_squared() - self.link_len2);
        let a2 = a * a + b * b;
        let disc = a2 - s * s;
        if !(disc >= 0.0) || !(a2 > 0.0) {
            return Err(LinkFailure::Unreachable);
        }
        let root = self.sign * disc.sqrt();
        Ok(((s * a - root * b) / a2, (s * b + root * a) / a2))
    }

    /// The crank's rotation from the reference when the link's other end is at `driver`
    /// (the identity when `driver` is where it was at the reference, `at_reference`).
    pub fn rotation(&self, driver: &Point, at_reference: bool) -> Result<Rotation, LinkFailure> {
        let (cos, sin) = if at_reference {
            (1.0, 0.0)
        } else {
            self.angle(driver)?
        };
        Ok(Rotation {
            pivot: self.pivot,
            axis: self.axis,
            cos,
            sin,
        })
    }

    /// The crank's angular rate (rad per unit of the driver's motion) when its link end is at
    /// `tip` and the driving point at `driver` moves with `velocity`: from the link-length
    /// constraint `(tip − driver)·(v_tip − velocity) = 0` with `v_tip = ω axis × (tip − pivot)`.
    pub fn rate(&self, tip: &Point, driver: &Point, velocity: &Point) -> Result<f64, LinkFailure> {
        let link = tip - driver;
        let path = self.axis.cross(&(tip - self.pivot));
        let den = link.dot(&path);
        if !(den.abs() > TOGGLE_SIN * link.norm() * path.norm()) {
            return Err(LinkFailure::Toggle);
        }
        Ok(link.dot(velocity) / den)
    }

    /// The transmission angle (rad, 0 to π/2) with the link end at `tip` and the driver at
    /// `driver`: the angle of the link from the plane square to the crank's path at the tip
    /// (the plane of the axis and the crank radius), π/2 when the link pulls along the path
    /// and 0 at the toggle point.
    pub fn transmission_angle(&self, tip: &Point, driver: &Point) -> f64 {
        // atan2(|l·p|, |l × p|) rather than asin(|l·p|): as accurate at π/2 as anywhere.
        let link = tip - driver;
        let path = self.axis.cross(&(tip - self.centre));
        link.dot(&path).abs().atan2(link.cross(&path).norm())
    }
}
