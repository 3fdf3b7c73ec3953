//! # hardpoint-characteristics
//!
//! Every suspension characteristic of the FS-BMK thesis (Table 2) and the ones engineers read
//! next, computed from solved poses of [`hardpoint_kinematics`], and the [`ride`]
//! characteristics of a corner's actuation and anti-roll bar (motion ratio, wheel and ride
//! rate, frequencies, damper stroke, bar twist and rate).
//!
//! ```
//! use hardpoint_characteristics::{Analyser, Characteristic};
//! use hardpoint_kinematics::{Mode, Suspension, TravelAt};
//!
//! let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
//! let analyser = Analyser::new(&susp)?;
//! let up = analyser.position(30.0, 0.0, Mode::Roll, TravelAt::Lca3)?;
//! let camber = up.characteristics.camber;
//! assert!((camber - -0.9786).abs() < 1e-4);
//! assert_eq!(up.characteristics.get(Characteristic::Camber), Some(camber));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Frames and signs
//! All characteristics are computed in the corner frame of the modelled wheel (x forward,
//! y outboard, z up; see [`hardpoint_kinematics::frame`]), so they do not depend on the
//! file's frame or on the side of the vehicle.
//!
//! Angles are measured in the pose's **ground frame**: `x_g` is the vehicle's longitudinal
//! axis, `z_g` the ground normal (up) and `y_g = z_g × x_g` lateral, outboard. In
//! [`Mode::Roll`](hardpoint_kinematics::Mode::Roll) the ground plane contains the vehicle's x axis and both contact patches
//! (the opposite wheel being the mirror image at the opposite travel); in [`Mode::Bump`](hardpoint_kinematics::Mode::Bump) it is
//! the body-horizontal plane through the contact patch.
//!
//! In bump mode the characteristics are therefore body-referenced by definition — camber,
//! toe, caster, kingpin, trail, scrub radius, kingpin offset and the front-view swing arm's
//! height — also under a rack displacement, when the two contact patches are no longer at the
//! same height. The roll centre is not: its height is always measured from the ground line
//! through both contact patches (thesis §2.2.4; Milliken), so at travel 0 both modes give the
//! same roll centre with any rack displacement.
//!
//! ## Which entry point
//! Every path gives bit for bit what [`Analyser::position`] gives for the same position; they
//! differ in what they solve at once and what they return.
//!
//! | call | positions | returns |
//! |---|---|---|
//! | [`Analyser::position`] | one travel and rack position, either mode | [`Position`]: both poses and every characteristic |
//! | [`Analyser::sweep`], [`Analyser::grid`] | travels at one rack position; travel × rack | a [`Position`] or error per point |
//! | [`Analyser::roll3`], [`Context::roll3`] | **roll3**: the optimiser's three positions, down (−T), reference and up (+T) in roll, rack centred | `[Characteristics; 3]` |
//! | [`Context::roll3_values`] | the same three, only the (position, characteristic) slots of a [`Roll3Request`] | the values, into a slice |
//! | [`Context::characteristics`], [`Context::characteristics_pair`] | poses you solved yourself, prepared with [`Context::prepare`] | [`Characteristics`] |
//! | [`DesignBatch::roll3`], [`DesignBatch::roll3_all`], [`DesignBatch::roll3_one`] | roll3 of many designs of one corner (four at a time), or of one | a [`DesignResult`] per design |
//! | [`Analyser::ride`], [`RideModel::roll3`] | a position an analyser solved; roll3 | [`RidePose`] (the linkage's points and the [`Ride`] characteristics); `[Ride; 3]` |
//! | [`Analyser::characteristics_against`], [`Analyser::ride_against`] | poses of an axle whose two corners differ, the opposite wheel solved by its own analyser | [`Characteristics`]; [`RidePose`] |
//!
//! An optimiser's inner loop builds the corner and its [`Context`] per design and calls
//! [`Context::roll3_values`]; finite differences and studies of many designs call
//! [`DesignBatch::roll3`].
//!
//! Signs follow SAE J670 / Milliken. Where the FS-BMK thesis prints another sign, the
//! characteristic's documentation says so. See [`Characteristics`] for each definition.

#![warn(missing_docs)]

mod analyser;
mod characteristic;
mod compute;
pub mod curves;
pub mod display;
pub mod ride;

pub use analyser::{Analyser, Params, Position};
pub use characteristic::{Characteristic, UnknownCharacteristic};
pub use compute::{
    Characteristics, Context, DesignBatch, DesignError, DesignResult, PoseData, Roll3Position,
    Roll3Request, compute,
};
pub use curves::{Curve, Derived, Grid, Quantity, SweepSpec};
pub use ride::{Ride, RideCharacteristic, RideModel, RidePose};

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
