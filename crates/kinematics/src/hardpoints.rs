//! The ten hardpoints of a double-wishbone corner.

use nalgebra::Vector3;
use std::fmt;
use std::ops::{Index, IndexMut};
use std::str::FromStr;

/// A point in millimetres.
pub type Point = Vector3<f64>;

/// One of the ten hardpoints of a double-wishbone corner (thesis §2, Fig. 2).
///
/// ```
/// use hardpoint_kinematics::Hardpoint;
/// assert_eq!(Hardpoint::Lca3.name(), "LCA3");
/// assert_eq!("uca1".parse::<Hardpoint>(), Ok(Hardpoint::Uca1));
/// assert_eq!(Hardpoint::ALL.len(), 10);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Hardpoint {
    /// Lower control arm, front inner pivot.
    Lca1,
    /// Lower control arm, rear inner pivot.
    Lca2,
    /// Lower ball joint (on the upright).
    Lca3,
    /// Upper control arm, front inner pivot.
    Uca1,
    /// Upper control arm, rear inner pivot.
    Uca2,
    /// Upper ball joint (on the upright).
    Uca3,
    /// Tie rod inner end (on the steering rack).
    Tr1,
    /// Tie rod outer end (on the upright).
    Tr2,
    /// Wheel centre.
    Wcn,
    /// A point on the spin axis, inboard of the wheel centre.
    Spn,
}

impl Hardpoint {
    /// All ten hardpoints in file order.
    pub const ALL: [Hardpoint; 10] = [
        Hardpoint::Lca1,
        Hardpoint::Lca2,
        Hardpoint::Lca3,
        Hardpoint::Uca1,
        Hardpoint::Uca2,
        Hardpoint::Uca3,
        Hardpoint::Tr1,
        Hardpoint::Tr2,
        Hardpoint::Wcn,
        Hardpoint::Spn,
    ];

    /// The name used in files and output (`"LCA1"`, …, `"SPN"`).
    pub const fn name(self) -> &'static str {
        match self {
            Hardpoint::Lca1 => "LCA1",
            Hardpoint::Lca2 => "LCA2",
            Hardpoint::Lca3 => "LCA3",
            Hardpoint::Uca1 => "UCA1",
            Hardpoint::Uca2 => "UCA2",
            Hardpoint::Uca3 => "UCA3",
            Hardpoint::Tr1 => "TR1",
            Hardpoint::Tr2 => "TR2",
            Hardpoint::Wcn => "WCN",
            Hardpoint::Spn => "SPN",
        }
    }

    /// A short human description, e.g. `"lower ball joint"`.
    pub const fn description(self) -> &'static str {
        match self {
            Hardpoint::Lca1 => "lower control arm, front inner pivot",
            Hardpoint::Lca2 => "lower control arm, rear inner pivot",
            Hardpoint::Lca3 => "lower ball joint",
            Hardpoint::Uca1 => "upper control arm, front inner pivot",
            Hardpoint::Uca2 => "upper control arm, rear inner pivot",
            Hardpoint::Uca3 => "upper ball joint",
            Hardpoint::Tr1 => "tie rod inner end",
            Hardpoint::Tr2 => "tie rod outer end",
            Hardpoint::Wcn => "wheel centre",
            Hardpoint::Spn => "spin axis point",
        }
    }

    /// Position in [`Hardpoint::ALL`] (0..10).
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Hardpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Error of [`Hardpoint::from_str`]: the name is not one of the ten hardpoints.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown hardpoint `{0}` (expected one of LCA1, LCA2, LCA3, UCA1, UCA2, UCA3, TR1, TR2, WCN, SPN)"
)]
pub struct UnknownHardpoint(pub String);

impl FromStr for Hardpoint {
    type Err = UnknownHardpoint;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Hardpoint::ALL
            .into_iter()
            .find(|h| h.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| UnknownHardpoint(s.to_string()))
    }
}

/// The ten hardpoints of one corner, indexable by [`Hardpoint`].
///
/// ```
/// use hardpoint_kinematics::{Hardpoint, Hardpoints, Point};
/// let mut hp = Hardpoints::default();
/// hp[Hardpoint::Wcn] = Point::new(0.0, 600.0, 210.0);
/// assert_eq!(hp[Hardpoint::Wcn].y, 600.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Hardpoints(pub [Point; 10]);

impl Hardpoints {
    /// Builds the set from ten `[x, y, z]` arrays in [`Hardpoint::ALL`] order.
    pub fn from_arrays(points: [[f64; 3]; 10]) -> Self {
        Hardpoints(points.map(Point::from))
    }

    /// The points as `[x, y, z]` arrays in [`Hardpoint::ALL`] order.
    pub fn to_arrays(&self) -> [[f64; 3]; 10] {
        self.0.map(|p| [p.x, p.y, p.z])
    }

    /// The 30 coordinates, `x, y, z` of each point in [`Hardpoint::ALL`] order, to write:
    /// a view of the same memory (a nalgebra point is three contiguous `f64`), so coordinate
    /// `a` of point `p` is entry `3 p + a`.
    ///
    /// ```
    /// use hardpoint_kinematics::{Hardpoint, Hardpoints};
    /// let mut hp = Hardpoints::default();
    /// hp.coordinates_mut()[3 * Hardpoint::Lca2.index() + 2] = 5.0;
    /// assert_eq!(hp[Hardpoint::Lca2].z, 5.0);
    /// ```
    #[inline(always)]
    pub fn coordinates_mut(&mut self) -> &mut [f64; 30] {
        bytemuck::cast_mut(&mut self.0)
    }

    /// Iterates over `(hardpoint, point)` pairs in file order.
    pub fn iter(&self) -> impl Iterator<Item = (Hardpoint, &Point)> {
        Hardpoint::ALL.into_iter().zip(self.0.iter())
    }

    /// Applies `f` to every point.
    pub fn map(&self, f: impl Fn(&Point) -> Point) -> Self {
        Hardpoints(std::array::from_fn(|i| f(&self.0[i])))
    }
}

impl Index<Hardpoint> for Hardpoints {
    type Output = Point;
    fn index(&self, h: Hardpoint) -> &Point {
        &self.0[h.index()]
    }
}

impl IndexMut<Hardpoint> for Hardpoints {
    fn index_mut(&mut self, h: Hardpoint) -> &mut Point {
        &mut self.0[h.index()]
    }
}
