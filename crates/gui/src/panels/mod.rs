//! The panels of the analysis and loads views and the app's bars, each drawn from the parts
//! it reads and changes.
//!
//! * `motion_bar` — play, reference, travel, roll and steer;
//! * `characteristics` — the table, the 3D view's options and colours;
//! * `packaging` — the Analysis view's Packaging tab: the design check's items;
//! * `scene_view` — the 3D view and its toolbar;
//! * `status_bar` — the last message and the document's file;
//! * `loads` — the Loads view: the load cases, their member forces and the 3D view of them;
//! * `load_case_editor` — the Loads view's editor of the file's load cases.

pub(crate) mod characteristics;
pub(crate) mod load_case_editor;
pub(crate) mod loads;
pub(crate) mod motion_bar;
pub(crate) mod packaging;
pub(crate) mod scene_view;
pub(crate) mod status_bar;
