//! # hardpoint-gui
//!
//! A desktop app (eframe/egui + egui_plot) to edit, see, move and optimise a
//! double-wishbone suspension corner. Every number comes from
//! [`hardpoint_kinematics`], [`hardpoint_characteristics`], [`hardpoint_loads`],
//! [`hardpoint_packaging`] and [`hardpoint_guidance`]; the GUI has no kinematics, statics,
//! packaging or guidance maths of its own.
//!
//! * [`document`] — the edited suspension, the library's validation, saving, recent files.
//! * [`analysis`] — current position, table, curves and the camber check (library calls).
//! * [`packaging`] — the design check of [`hardpoint_packaging`] and the parts it draws in 3D.
//! * [`loads`] — the load cases' member forces and safety factors ([`hardpoint_loads`]).
//! * [`load_cases`] — the file's `[[load_case]]` entries as the Loads view's case editor edits them.
//! * [`scene`] and [`view3d`] — the 3D picture (nalgebra projection, egui painter).
//! * [`app`] — the application: its parts, drawn and orchestrated each frame;
//!   [`screenshot`] renders it headless. The parts:
//!   * [`workspace`] — the open document, the pinned baseline, the recent files;
//!   * [`view_state`] — the view, the current position, the camera and the user's choices;
//!   * [`computed`] — the current pose, the cached table and sweeps, the 3D scene;
//!   * [`jobs`] — background work off the UI thread (the camber grid, the optimiser, the
//!     design guidance);
//!   * [`chrome`] — status messages, dialogs, closing, the title, [`frame_stats`].
//! * [`car`] — the Car view: a car file's four corners, its motion, table and Ackermann
//!   curve ([`hardpoint_car`]).
//! * [`optimise`] — the Optimise view: problem tables, background multi-start, results, and
//!   the design guidance of [`hardpoint_guidance`] (what moves a term, the least-change fix,
//!   tolerance histograms).
//! * [`files`] — the open and save dialogs and the unsaved-changes prompt.
//! * [`args`] — the command line of `hardpoint-gui`.
//!
//! The UI is drawn by [`HardpointApp::show`] into any [`eframe::egui::Ui`], so the same
//! code runs in the window and in egui_kittest's harness (tests, `--screenshot`).
#![warn(missing_docs)]

pub mod analysis;
pub mod app;
pub mod args;
pub mod car;
pub mod chrome;
pub mod computed;
pub mod document;
mod editor;
pub mod files;
pub mod frame_stats;
pub mod jobs;
pub mod load_cases;
pub mod loads;
pub mod optimise;
pub mod packaging;
mod panels;
mod plots;
pub mod scene;
pub mod screenshot;
pub mod view3d;
pub mod view_state;
pub mod workspace;

pub use app::HardpointApp;
pub use view_state::View;
