//! The dialogs of opening and saving: an in-app file dialog (a path field and the folder's
//! listing — it works the same on every platform and headless, where a native dialog cannot)
//! and the prompt that keeps unsaved changes from being lost on open, new and quit.
//!
//! The dialogs only draw and report what the user chose; the app carries it out.

use crate::document::Document;
use eframe::egui::{self, Color32, RichText};
use std::path::{Path, PathBuf};

/// Something the user asked for that may first need the unsaved-changes prompt.
#[derive(Clone, Debug, PartialEq)]
pub enum PendingAction {
    /// Show the open dialog.
    OpenDialog,
    /// Open this file.
    OpenPath(PathBuf),
    /// Start again from the bundled example.
    Example,
    /// Quit the app.
    Quit,
    /// Show the open dialog for a baseline (never needs the prompt).
    OpenBaselineDialog,
}

impl PendingAction {
    /// Whether doing it drops the open document (so unsaved changes need the prompt): a car
    /// file opens in the Car view and keeps it.
    pub(crate) fn discards_document(&self) -> bool {
        match self {
            PendingAction::OpenDialog | PendingAction::OpenBaselineDialog => false,
            PendingAction::OpenPath(p) => !crate::car::is_car_path(p),
            PendingAction::Example | PendingAction::Quit => true,
        }
    }
}

/// What the file dialog is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Purpose {
    /// Open a suspension or a car.
    Open,
    /// Load a baseline.
    Baseline,
    /// Save under a new name.
    SaveAs,
    /// Load an optimisation problem.
    Problem,
}

/// A modal dialog.
#[derive(Clone, Debug, PartialEq)]
pub enum Dialog {
    /// The file dialog.
    File {
        /// What for.
        purpose: Purpose,
        /// The path being typed.
        path: String,
        /// Why the last attempt failed.
        error: Option<String>,
        /// After saving, do this.
        then: Option<PendingAction>,
        /// Asked to confirm overwriting this existing file.
        confirm_overwrite: bool,
    },
    /// "Save the changes to …?"
    Unsaved {
        /// What to do afterwards.
        action: PendingAction,
        /// Why saving failed.
        error: Option<String>,
    },
}

impl Dialog {
    /// The file dialog for `purpose`, its path field showing `path`; after saving it does
    /// `then`.
    pub(crate) fn file(purpose: Purpose, path: String, then: Option<PendingAction>) -> Dialog {
        Dialog::File {
            purpose,
            path,
            error: None,
            then,
            confirm_overwrite: false,
        }
    }
}

/// The folder a file dialog starts in: the document's, else the working directory.
pub(crate) fn start_dir(doc: &Document) -> String {
    let dir = doc
        .path
        .as_ref()
        .and_then(|p| p.parent().map(Path::to_path_buf))
        .filter(|d| !d.as_os_str().is_empty())
        .or_else(|| std::env::current_dir().ok())
        .unwrap_or_else(|| PathBuf::from("."));
    let mut s = dir.display().to_string();
    if !s.ends_with(std::path::MAIN_SEPARATOR) {
        s.push(std::path::MAIN_SEPARATOR);
    }
    s
}

/// What the user chose in the unsaved-changes prompt this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum UnsavedChoice {
    /// Nothing yet: the prompt stays.
    Undecided,
    /// Save, then go on.
    Save,
    /// Go on without saving.
    Discard,
    /// Neither: close the prompt.
    Cancel,
}

/// Draws the prompt "save the changes to `title` before `action`?" with the reason the last
/// save failed.
pub(crate) fn unsaved_dialog(
    ctx: &egui::Context,
    title: &str,
    action: &PendingAction,
    error: Option<&str>,
) -> UnsavedChoice {
    let mut choice = UnsavedChoice::Undecided;
    let modal = egui::Modal::new(egui::Id::unique("unsaved-dialog")).show(ctx, |ui| {
        ui.set_width(420.0);
        ui.heading("Unsaved changes");
        ui.label(format!(
            "{title} has changes that are not saved. Save them before {}?",
            match action {
                PendingAction::Quit => "quitting",
                PendingAction::Example => "starting from the example",
                _ => "opening another file",
            }
        ));
        if let Some(e) = error {
            ui.label(RichText::new(format!("✖ {e}")).color(Color32::from_rgb(255, 110, 100)));
        }
        ui.add_space(8.0);
        ui.horizontal(|ui| {
            if ui.button(RichText::new("Save").strong()).clicked() {
                choice = UnsavedChoice::Save;
            }
            if ui.button("Discard changes").clicked() {
                choice = UnsavedChoice::Discard;
            }
            if ui.button("Cancel").clicked() {
                choice = UnsavedChoice::Cancel;
            }
        });
    });
    if modal.should_close() && choice == UnsavedChoice::Undecided {
        choice = UnsavedChoice::Cancel;
    }
    choice
}

/// What the user did in the file dialog this frame.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum FileChoice {
    /// Nothing yet: the dialog stays.
    Undecided,
    /// Closed without a file.
    Cancel,
    /// Open, load or save this file.
    Go(PathBuf),
}

/// Draws the file dialog for `purpose` with its path field, the reason the last attempt
/// failed and whether an existing file is about to be replaced, all edited in place.
pub(crate) fn file_dialog(
    ctx: &egui::Context,
    purpose: Purpose,
    path: &mut String,
    error: &mut Option<String>,
    confirm_overwrite: &mut bool,
) -> FileChoice {
    let (title, verb) = match purpose {
        Purpose::Open => ("Open a suspension or car file", "Open"),
        Purpose::Baseline => ("Load a baseline suspension file", "Load"),
        Purpose::SaveAs => ("Save the suspension as", "Save"),
        Purpose::Problem => ("Open an optimisation problem", "Open"),
    };
    let mut go = false;
    let mut cancel = false;
    let modal = egui::Modal::new(egui::Id::unique("file-dialog")).show(ctx, |ui| {
        ui.set_width(620.0);
        ui.heading(title);
        ui.horizontal(|ui| {
            ui.label("Path");
            let r = ui
                .add(egui::TextEdit::singleline(path).desired_width(520.0))
                .accessible_name("path");
            if r.changed() {
                *error = None;
                *confirm_overwrite = false;
            }
            if r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                go = true;
            }
        });
        // The folder of the path, with its subfolders and TOML files.
        let p = PathBuf::from(&*path);
        let dir = if path.ends_with(std::path::MAIN_SEPARATOR) || p.is_dir() {
            p.clone()
        } else {
            p.parent().map(Path::to_path_buf).unwrap_or_default()
        };
        egui::ScrollArea::vertical()
            .id_salt("file-list")
            .max_height(300.0)
            .show(ui, |ui| match list_dir(&dir) {
                Ok(entries) => {
                    if let Some(up) = dir.parent()
                        && ui.selectable_label(false, "📁 ..").clicked()
                    {
                        *path = dir_string(up);
                    }
                    for (entry, is_dir) in entries {
                        let name = entry
                            .file_name()
                            .map(|n| n.to_string_lossy().into_owned())
                            .unwrap_or_default();
                        let label = if is_dir {
                            format!("📁 {name}")
                        } else {
                            format!("📄 {name}")
                        };
                        let selected = !is_dir && p == entry;
                        let r = ui.selectable_label(selected, label);
                        if r.clicked() {
                            *path = if is_dir {
                                dir_string(&entry)
                            } else {
                                entry.display().to_string()
                            };
                            *error = None;
                        }
                        if r.double_clicked() && !is_dir {
                            go = true;
                        }
                    }
                }
                Err(e) => {
                    ui.label(
                        RichText::new(format!("cannot list {}: {e}", dir.display()))
                            .color(Color32::from_gray(160)),
                    );
                }
            });
        if let Some(e) = &*error {
            ui.label(RichText::new(format!("✖ {e}")).color(Color32::from_rgb(255, 110, 100)));
        }
        if *confirm_overwrite {
            ui.label(
                RichText::new(format!("{path} exists. Press Replace to overwrite it."))
                    .color(Color32::from_rgb(255, 200, 90)),
            );
        }
        ui.add_space(6.0);
        ui.horizontal(|ui| {
            let verb = if *confirm_overwrite { "Replace" } else { verb };
            if ui.button(RichText::new(verb).strong()).clicked() {
                go = true;
            }
            if ui.button("Cancel").clicked() {
                cancel = true;
            }
        });
    });
    if cancel || (modal.should_close() && !go) {
        return FileChoice::Cancel;
    }
    if !go {
        return FileChoice::Undecided;
    }
    let target = PathBuf::from(path.trim());
    if path.trim().is_empty() || target.is_dir() {
        *error = Some("choose a file".into());
        return FileChoice::Undecided;
    }
    FileChoice::Go(target)
}

fn dir_string(p: &Path) -> String {
    let mut s = p.display().to_string();
    if !s.ends_with(std::path::MAIN_SEPARATOR) {
        s.push(std::path::MAIN_SEPARATOR);
    }
    s
}

/// Subfolders and `.toml` files of `dir`, folders first, by name; hidden entries skipped.
fn list_dir(dir: &Path) -> std::io::Result<Vec<(PathBuf, bool)>> {
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let mut out: Vec<(PathBuf, bool)> = std::fs::read_dir(dir)?
        .filter_map(Result::ok)
        .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
        .filter_map(|e| {
            let p = e.path();
            let is_dir = p.is_dir();
            let toml = p
                .extension()
                .is_some_and(|x| x.eq_ignore_ascii_case("toml"));
            (is_dir || toml).then_some((p, is_dir))
        })
        .collect();
    out.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
    Ok(out)
}
