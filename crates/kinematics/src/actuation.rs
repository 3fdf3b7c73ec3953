//! What carries the wheel's load to the spring: a push- or pullrod to a rocker (bellcrank)
//! that drives a spring-damper unit, or a damper acting directly on an arm or the upright,
//! and an anti-roll bar.
//!
//! The layouts are given in the file's frame ([`Actuation`], [`AntiRollBar`]) and prepared in
//! the corner frame as a [`Linkage`]; [`Linkage::solve`] places every part in a solved pose
//! of the corner and gives its rates per millimetre of wheel-centre travel
//! ([`LinkagePose`]).
//!
//! The rocker and the bar's lever are *cranks*: bodies turning about a fixed axis, driven
//! through a link of fixed length from a point that moves with the suspension. A crank's
//! angle is the closed-form intersection of the circle its link end describes with the
//! sphere of the link's length about the driving point, on the branch continuous with the
//! reference (the same construction as the solver's arms, thesis §2.1); its rate is the
//! derivative of the link-length constraint. A crank that cannot close, or would pass its
//! toggle point (the link in line with the crank arm), is an error naming the link's end.

mod crank;
mod linkage;

pub use linkage::{
    BarPose, Linkage, LinkageError, LinkagePlacement, LinkagePose, RodPose, SpringPose,
};

use crate::hardpoints::Point;
use crate::motion::Body;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The spring-damper layout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Actuator {
    /// A push- or pullrod from `pr1` (on `rod_on`) to `pr2` on a rocker that turns about the
    /// chassis axis through `rkp` and `rka`; the spring-damper runs from `dm1` (on the
    /// rocker) to `dm2` (on the chassis).
    Rocker {
        /// The body that carries the rod's outer end.
        rod_on: Body,
        /// Rod outer end.
        pr1: Point,
        /// Rod inner end, on the rocker.
        pr2: Point,
        /// A point on the rocker's axis (its pivot).
        rkp: Point,
        /// A second point on the rocker's axis.
        rka: Point,
        /// Spring-damper end on the rocker.
        dm1: Point,
        /// Spring-damper end on the chassis.
        dm2: Point,
    },
    /// A spring-damper from `dm1` (on `damper_on`) straight to `dm2` on the chassis.
    Direct {
        /// The body that carries the damper's outer end.
        damper_on: Body,
        /// Spring-damper end on that body.
        dm1: Point,
        /// Spring-damper end on the chassis.
        dm2: Point,
    },
}

/// The spring-damper and what drives it (points in the file's frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuation {
    /// The layout.
    pub layout: Actuator,
    /// Rate of the spring at the damper (N/mm).
    pub spring_rate: f64,
    /// Eye-to-eye length fully compressed and fully extended (mm), if given.
    pub damper_length: Option<(f64, f64)>,
}

/// The body that carries the lower end of the anti-roll bar's drop link.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LinkOn {
    /// The rocker of the [`Actuator::Rocker`] layout.
    Rocker,
    /// The lower control arm.
    Lca,
    /// The upper control arm.
    Uca,
}

impl LinkOn {
    /// The name used in files.
    pub const fn name(self) -> &'static str {
        match self {
            LinkOn::Rocker => "rocker",
            LinkOn::Lca => "lca",
            LinkOn::Uca => "uca",
        }
    }
}

impl fmt::Display for LinkOn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A U-shaped anti-roll bar; the other side is the mirror image (points in the file's frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AntiRollBar {
    /// The body that carries the drop link's lower end.
    pub link_on: LinkOn,
    /// Drop-link end on that body.
    pub ar1: Point,
    /// Drop-link end on the bar's lever arm.
    pub ar2: Point,
    /// A point on the bar's axis.
    pub arp: Point,
    /// A second point on the bar's axis; `None`: the axis is lateral.
    pub ara: Option<Point>,
    /// Torsional rate of the bar: torque per twist of one lever relative to the other (Nm/deg).
    pub rate: f64,
}

impl Actuation {
    /// The same actuation with every point mapped by `f` (e.g. from the file's frame to the
    /// corner frame).
    pub fn map(&self, f: impl Fn(&Point) -> Point) -> Actuation {
        let layout = match &self.layout {
            Actuator::Rocker {
                rod_on,
                pr1,
                pr2,
                rkp,
                rka,
                dm1,
                dm2,
            } => Actuator::Rocker {
                rod_on: *rod_on,
                pr1: f(pr1),
                pr2: f(pr2),
                rkp: f(rkp),
                rka: f(rka),
                dm1: f(dm1),
                dm2: f(dm2),
            },
            Actuator::Direct {
                damper_on,
                dm1,
                dm2,
            } => Actuator::Direct {
                damper_on: *damper_on,
                dm1: f(dm1),
                dm2: f(dm2),
            },
        };
        Actuation { layout, ..*self }
    }
}

impl AntiRollBar {
    /// The same bar with every point mapped by `f`.
    pub fn map(&self, f: impl Fn(&Point) -> Point) -> AntiRollBar {
        AntiRollBar {
            ar1: f(&self.ar1),
            ar2: f(&self.ar2),
            arp: f(&self.arp),
            ara: self.ara.as_ref().map(&f),
            ..*self
        }
    }
}

/// A point of the actuation or the anti-roll bar, as files and errors name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum LinkPoint {
    Pr1,
    Pr2,
    Rkp,
    Rka,
    Dm1,
    Dm2,
    Ar1,
    Ar2,
    Arp,
    Ara,
}

impl LinkPoint {
    /// The key in the file (`"PR1"`, …).
    pub const fn name(self) -> &'static str {
        use LinkPoint::*;
        match self {
            Pr1 => "PR1",
            Pr2 => "PR2",
            Rkp => "RKP",
            Rka => "RKA",
            Dm1 => "DM1",
            Dm2 => "DM2",
            Ar1 => "AR1",
            Ar2 => "AR2",
            Arp => "ARP",
            Ara => "ARA",
        }
    }

    /// The file table the point is in: `"actuation"` or `"anti_roll_bar"`.
    pub const fn table(self) -> &'static str {
        use LinkPoint::*;
        match self {
            Ar1 | Ar2 | Arp | Ara => "anti_roll_bar",
            _ => "actuation",
        }
    }
}

impl fmt::Display for LinkPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A layout whose parts cannot work (found when it is prepared, at the reference pose).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("{point}: {what}")]
pub struct LayoutError {
    /// The point to move.
    pub point: LinkPoint,
    /// What is wrong.
    pub what: &'static str,
}

/// Why a part of the linkage has no position or rate in a pose.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LinkFailure {
    /// The link cannot reach: its sphere and the crank's circle do not meet (the crank would
    /// have to pass its toggle point).
    #[error("the link cannot reach it: the crank would pass its toggle point")]
    Unreachable,
    /// The link is in line with the crank arm (toggle point): the crank does not move with it.
    #[error("the link is at the toggle point of the crank")]
    Toggle,
}
