//! # hardpoint-kinematics
//!
//! Exact kinematics of a double-wishbone suspension corner: the ten-hardpoint model, the
//! vehicle frames files are written in, the suspension file format and the pose solver for
//! bump/droop travel and steering-rack displacement; the [`motion`] of its bodies (where a
//! point on an arm or the upright goes, and its velocity per mm of wheel travel) and the
//! [`actuation`] that carries the load to the spring (push- or pullrod, rocker, spring-damper,
//! anti-roll bar).
//!
//! A pose at a given LCA3 travel is solved in closed form (circle–sphere intersections, no
//! iteration). A pose at a given wheel-centre travel ([`TravelAt::WheelCentre`], the default)
//! is a one-dimensional root find of that closed form over LCA3 travel, to
//! [`solver::TRAVEL_TOL`] (1e-9 mm) of wheel-centre height.
//!
//! ```
//! use hardpoint_kinematics::{Suspension, TravelAt};
//!
//! let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
//! let corner = susp.corner()?;
//! // 30 mm bump measured at the lower ball joint, rack centred.
//! let pose = corner.solve(30.0, 0.0, TravelAt::Lca3)?;
//! // Points are in the corner frame (x forward, y outboard, z up) ...
//! assert!((pose.lca3.z - 170.0).abs() < 1e-9);
//! // ... and map back exactly to the file's frame (here SAE: z down).
//! assert!((susp.to_file_frame(&pose.lca3).z + 170.0).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Conventions
//! * Lengths in millimetres. `travel` is bump positive (the wheel moves up relative to the
//!   body), measured at the wheel centre ([`TravelAt::WheelCentre`], default) or at LCA3
//!   ([`TravelAt::Lca3`], the thesis's definition).
//! * `steer` is the rack displacement in millimetres, positive when the rack moves towards
//!   the vehicle's right. It is added to TR1 along the body's lateral axis.
//! * Geometry is solved in the corner frame of [`frame`]: x forward, y outboard, z up.
#![warn(missing_docs)]

pub mod actuation;
pub mod frame;
pub mod hardpoints;
mod io;
pub mod motion;
pub mod roll;
pub mod solver;
pub mod suspension;

pub use actuation::{
    Actuation, Actuator, AntiRollBar, LayoutError, LinkOn, LinkPoint, Linkage, LinkageError,
    LinkagePlacement, LinkagePose,
};
pub use frame::{AxisSigns, Frame, Side};
pub use hardpoints::{Hardpoint, Hardpoints, Point, UnknownHardpoint};
pub use io::write_atomic;
pub use motion::{Body, BodyMotion, DeadPoint};
pub use roll::{RollPose, roll_angle};
pub use solver::{Corner, GeometryError, Joint, Pose, PoseError, TravelAt};
// Several corners or poses in the lanes of one register: internal to the hardpoint crates
// (`hardpoint-characteristics`' `DesignBatch` and fast paths are the public way to them).
#[doc(hidden)]
pub use solver::{CornerLanes, PoseLanes};
pub use suspension::{Analysis, Axle, FileError, Mode, Suspension, Vehicle, Wheel};

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
