//! # hardpoint-gui
//!
//! A desktop app (eframe/egui + egui_plot) to edit, see, move and optimise a
//! double-wishbone suspension corner. Every number comes from
//! [`hardpoint_kinematics`] and [`hardpoint_characteristics`]; the GUI has no kinematics of
//! its own.
//!
//! * [`document`] — the edited suspension, the library's validation, saving, recent files.
//! * [`analysis`] — current position, table, curves and the camber check (library calls).
//! * [`scene`] and [`view3d`] — the 3D picture (nalgebra projection, egui painter).
//! * [`jobs`] — background work off the UI thread (the camber grid, the optimiser).
//! * [`optimise`] — the Optimise view: problem tables, background multi-start, results.
//! * [`app`] — the application and its layout; [`screenshot`] renders it headless.
//! * [`args`] — the command line of `hardpoint-gui`.
//!
//! The UI is drawn by [`HardpointApp::show`] into any [`eframe::egui::Ui`], so the same
//! code runs in the window and in egui_kittest's harness (tests, `--screenshot`).
#![warn(missing_docs)]

pub mod analysis;
pub mod app;
pub mod args;
pub mod document;
mod editor;
pub mod files;
pub mod jobs;
pub mod optimise;
mod plots;
pub mod scene;
pub mod screenshot;
pub mod view3d;

pub use app::{HardpointApp, View};
