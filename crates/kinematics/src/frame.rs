//! Coordinate frames and the corner frame the solver works in.
//!
//! Files give points in one of three vehicle frames ([`Frame`]). Internally every corner is
//! expressed in its **corner frame**: x forward, y *outboard* (from the vehicle centreline
//! towards the modelled wheel), z up, with the file's origin. For every supported frame and
//! either side, the map from the file frame to the corner frame only flips signs of axes, so
//! it is exact in floating point: the same corner given in `sae`, `iso` or `lotus`, or the
//! mirror-image corner on the other side, produces bit-identical corner-frame coordinates.

use crate::hardpoints::Point;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The vehicle coordinate frame a file is written in.
///
/// | frame | x | y | z |
/// |---|---|---|---|
/// | `sae` (SAE J670, the thesis's frame) | forward | right | down |
/// | `iso` (ISO 8855) | forward | left | up |
/// | `lotus` (Lotus Suspension Analysis) | rearward | right | up |
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// x forward, y right, z down.
    Sae,
    /// x forward, y left, z up.
    Iso,
    /// x rearward, y right, z up.
    Lotus,
}

impl Frame {
    /// The file-frame axis signs relative to ISO 8855 (x forward, y left, z up).
    ///
    /// ```
    /// use hardpoint_kinematics::Frame;
    /// assert_eq!(Frame::Sae.iso_signs(), [1.0, -1.0, -1.0]);
    /// ```
    pub const fn iso_signs(self) -> [f64; 3] {
        match self {
            Frame::Sae => [1.0, -1.0, -1.0],
            Frame::Iso => [1.0, 1.0, 1.0],
            Frame::Lotus => [-1.0, -1.0, 1.0],
        }
    }

    /// The lowercase name used in files.
    pub const fn name(self) -> &'static str {
        match self {
            Frame::Sae => "sae",
            Frame::Iso => "iso",
            Frame::Lotus => "lotus",
        }
    }
}

impl fmt::Display for Frame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Which side of the vehicle the modelled corner is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The vehicle's left (ISO +y).
    Left,
    /// The vehicle's right (ISO −y).
    Right,
}

impl Side {
    /// The side opposite to this one.
    pub const fn opposite(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Side::Left => "left",
            Side::Right => "right",
        })
    }
}

/// The exact map between a file frame and a corner frame: a sign per axis.
///
/// It is its own inverse.
///
/// ```
/// use hardpoint_kinematics::{AxisSigns, Frame, Point, Side};
/// let s = AxisSigns::file_to_corner(Frame::Sae, Side::Left);
/// let p = Point::new(-2135.0, -600.0, -140.0); // SAE, left corner
/// let c = s.apply(&p);
/// assert_eq!(c, Point::new(-2135.0, 600.0, 140.0)); // forward, outboard, up
/// assert_eq!(s.apply(&c), p);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisSigns(pub [f64; 3]);

impl AxisSigns {
    /// The map from `frame` to the corner frame of a corner on `side`.
    pub fn file_to_corner(frame: Frame, side: Side) -> Self {
        let [sx, sy, sz] = frame.iso_signs();
        let mirror = match side {
            Side::Left => 1.0,
            Side::Right => -1.0,
        };
        AxisSigns([sx, sy * mirror, sz])
    }

    /// Maps a point (or vector) through the signs.
    #[inline]
    pub fn apply(&self, p: &Point) -> Point {
        Point::new(self.0[0] * p.x, self.0[1] * p.y, self.0[2] * p.z)
    }

    /// The product of the three signs: −1 where the map mirrors (a right-handed frame to a
    /// left-handed one), +1 where it keeps the handedness.
    #[inline]
    pub fn determinant(&self) -> f64 {
        self.0[0] * self.0[1] * self.0[2]
    }

    /// Maps an axial vector (a moment or an angular velocity) through the signs: each
    /// component takes the product of the other two axes' signs, which is
    /// [`AxisSigns::apply`] times the [`AxisSigns::determinant`], so that a moment stays
    /// right-handed about its axis in both frames.
    ///
    /// ```
    /// # use hardpoint_kinematics::{AxisSigns, Point};
    /// let mirror_y = AxisSigns([1.0, -1.0, 1.0]);
    /// // A moment about z (counter-clockwise seen from above) turns clockwise in the mirror.
    /// assert_eq!(mirror_y.apply_axial(&Point::new(0.0, 0.0, 1.0)), Point::new(0.0, 0.0, -1.0));
    /// ```
    #[inline]
    pub fn apply_axial(&self, m: &Point) -> Point {
        self.apply(m) * self.determinant()
    }
}
