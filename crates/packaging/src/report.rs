//! The result of a packaging check: one item per joint, link, pair of links, volume and
//! plane, with its worst value over the grid and the pose where it occurs.

use hardpoint_kinematics::Mode;
use std::fmt;

/// What an item checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Check {
    /// Misalignment of a spherical joint or rod end (deg): the angle between its bolt and its
    /// housing's axis, 0 at the reference. Worst = largest; passes at or below the limit.
    Misalignment,
    /// Radial room between the rim's inner cylinder and a tube's surface or a joint's housing
    /// (mm; negative when they overlap). Worst = smallest; passes at or above the limit.
    RimClearance,
    /// Distance between the surfaces of two tubes (mm; negative when they overlap). Worst =
    /// smallest; passes at or above the limit.
    LinkClearance,
    /// Intrusion into a keep-out volume (mm): how deep the deepest tube, joint housing or point
    /// goes in, negative (minus the gap) when all stay out. Worst = largest; passes at or below
    /// the limit.
    KeepOut,
    /// How far the farthest of a plane's points is beyond it, away from the chassis (mm,
    /// negative while all are on the chassis side). Worst = largest; passes at or below the
    /// limit.
    ChassisSide,
}

impl Check {
    /// Every check, in report order.
    pub const ALL: [Check; 5] = [
        Check::Misalignment,
        Check::RimClearance,
        Check::LinkClearance,
        Check::KeepOut,
        Check::ChassisSide,
    ];

    /// The key in JSON and tables.
    pub const fn key(self) -> &'static str {
        match self {
            Check::Misalignment => "misalignment",
            Check::RimClearance => "rim_clearance",
            Check::LinkClearance => "link_clearance",
            Check::KeepOut => "keep_out",
            Check::ChassisSide => "chassis_side",
        }
    }

    /// The unit of its values.
    pub const fn unit(self) -> &'static str {
        match self {
            Check::Misalignment => "deg",
            _ => "mm",
        }
    }

    /// Whether the limit is a least value (clearances) rather than a largest one.
    pub const fn is_minimum(self) -> bool {
        matches!(self, Check::RimClearance | Check::LinkClearance)
    }
}

impl fmt::Display for Check {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// A pose of the grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct At {
    /// Travel (mm, bump positive, measured as the file's `travel_at` says).
    pub travel: f64,
    /// Rack displacement (mm, positive towards the vehicle's right).
    pub steer: f64,
    /// The file's analysis mode. The parts of one corner are placed by its own pose alone,
    /// so roll and bump give the same packaging.
    pub mode: Mode,
}

/// One checked item.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// What is checked.
    pub check: Check,
    /// The parts concerned: the joint; the link or joint; the two links; the volume or plane
    /// and the part of the worst value.
    pub parts: Vec<String>,
    /// The worst value over the grid (unit of [`Check::unit`]).
    pub worst: f64,
    /// The limit.
    pub limit: f64,
    /// Whether the worst value is within the limit.
    pub pass: bool,
    /// The pose of the worst value.
    pub at: At,
}

impl Item {
    /// The room left to the limit (positive while passing, in the check's unit).
    pub fn margin(&self) -> f64 {
        if self.check.is_minimum() {
            self.worst - self.limit
        } else {
            self.limit - self.worst
        }
    }
}

/// Every item of a check.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The items, in [`Check::ALL`] order.
    pub items: Vec<Item>,
}

impl Report {
    /// Whether every item passes.
    pub fn pass(&self) -> bool {
        self.items.iter().all(|i| i.pass)
    }

    /// The item with the smallest margin (in its own unit), if there is any item.
    pub fn worst(&self) -> Option<&Item> {
        self.items
            .iter()
            .min_by(|a, b| a.margin().total_cmp(&b.margin()))
    }
}
