//! # hardpoint-guidance
//!
//! Design guidance on hardpoint's exact kinematics: which hardpoint moves change which
//! characteristic, by how much per millimetre ([`jacobian()`], [`rank`], [`directions()`]),
//! how much the characteristics scatter under manufacturing tolerances ([`tolerance`]), and
//! the smallest move that brings a problem's violated limits into range ([`fix`]).
//!
//! ```
//! use hardpoint_guidance::{Model, jacobian, rank};
//! use hardpoint_kinematics::Suspension;
//! let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
//! let model = Model::of_suspension(&susp)?;
//! let j = jacobian(&model, &model.design())?;
//! // What moves the camber at full bump most?
//! let camber_up = model
//!     .terms()
//!     .iter()
//!     .position(|t| t.label() == "camber up")
//!     .unwrap();
//! let best = &rank::coordinates(&model, &j, camber_up)[0];
//! println!("{}: {:.4} deg/mm", best.label, best.per_mm);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Definitions
//! A **design** is the vector of a [`Model`]'s coordinates: hardpoint coordinates in
//! millimetres in the suspension file's frame. A **term** is a characteristic at a position
//! (a [`hardpoint_optim::Term`]), evaluated exactly by [`hardpoint_optim::SuspensionProblem`]
//! in the characteristic's unit and sign convention (see [`hardpoint_characteristics`]).
//! Derivatives are in the term's unit per millimetre.
#![warn(missing_docs)]

pub mod directions;
mod error;
pub mod fix;
mod jacobian;
mod model;
pub mod rank;
pub mod tolerance;

pub use directions::{Direction, Directions, directions};
pub use error::GuidanceError;
pub use jacobian::{Jacobian, STEP, directional, jacobian};
pub use model::Model;

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
