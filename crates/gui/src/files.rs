//! Opening and saving: an in-app file dialog (a path field and the folder's listing — it works
//! the same on every platform and headless, where a native dialog cannot), recent files, and
//! the prompt that keeps unsaved changes from being lost on open, new and quit.

use crate::app::{Baseline, HardpointApp, Level};
use crate::document::{Document, Model};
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
    fn discards_document(&self) -> bool {
        !matches!(
            self,
            PendingAction::OpenDialog | PendingAction::OpenBaselineDialog
        )
    }
}

/// What the file dialog is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Purpose {
    /// Open a suspension.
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

fn start_dir(doc: &Document) -> String {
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

impl HardpointApp {
    /// Asks for `action`, prompting first if it would drop unsaved changes.
    pub fn request(&mut self, action: PendingAction) {
        if action.discards_document() && self.doc.is_dirty() {
            self.dialog = Some(Dialog::Unsaved {
                action,
                error: None,
            });
        } else {
            self.perform(action);
        }
    }

    /// Does `action` now, without asking.
    pub fn perform(&mut self, action: PendingAction) {
        match action {
            PendingAction::OpenDialog | PendingAction::OpenBaselineDialog => {
                self.dialog = Some(Dialog::File {
                    purpose: if action == PendingAction::OpenDialog {
                        Purpose::Open
                    } else {
                        Purpose::Baseline
                    },
                    path: start_dir(&self.doc),
                    error: None,
                    then: None,
                    confirm_overwrite: false,
                });
            }
            PendingAction::OpenPath(p) => {
                if let Err(e) = self.open_path(&p) {
                    self.message(Level::Error, e);
                }
            }
            PendingAction::Example => {
                self.set_document(Document::example());
                self.message(Level::Info, "started from the bundled VulpesR example");
            }
            PendingAction::Quit => {
                self.allow_close = true;
                self.dialog = None;
                self.quit_requested = true;
            }
        }
    }

    /// Opens a suspension file; the error names the file, line and key.
    pub fn open_path(&mut self, path: &Path) -> Result<(), String> {
        match Document::open(path) {
            Ok(doc) => {
                self.set_document(doc);
                if let Err(e) = self.recent.add(path) {
                    self.message(Level::Warning, e);
                }
                self.message(Level::Info, format!("opened {}", path.display()));
                Ok(())
            }
            Err(e) => {
                if !path.exists() {
                    let _ = self.recent.remove(path);
                }
                Err(e.to_string())
            }
        }
    }

    /// Loads a suspension file as the baseline.
    pub fn load_baseline(&mut self, path: &Path) -> Result<(), String> {
        let doc = Document::open(path).map_err(|e| e.to_string())?;
        let name = format!(
            "baseline: {}",
            doc.draft
                .name
                .clone()
                .unwrap_or_else(|| path.display().to_string())
        );
        self.set_baseline_model(name, doc.model);
        self.message(
            Level::Info,
            format!("loaded the baseline {}", path.display()),
        );
        Ok(())
    }

    fn set_baseline_model(&mut self, name: String, model: Model) {
        self.baseline_counter += 1;
        self.baseline = Some(Baseline {
            name,
            model,
            id: self.baseline_counter,
        });
    }

    /// Saves to the document's file (or asks for one), then does `then`.
    pub fn save(&mut self, then: Option<PendingAction>) -> bool {
        let Some(path) = self.doc.path.clone() else {
            self.save_as_dialog(then);
            return false;
        };
        match self.doc.save_as(&path) {
            Ok(()) => {
                self.message(Level::Info, format!("saved {}", path.display()));
                if let Err(e) = self.recent.add(&path) {
                    self.message(Level::Warning, e);
                }
                if let Some(a) = then {
                    self.perform(a);
                }
                true
            }
            Err(e) => {
                self.message(Level::Error, e.clone());
                if let Some(a) = then {
                    self.dialog = Some(Dialog::Unsaved {
                        action: a,
                        error: Some(e),
                    });
                }
                false
            }
        }
    }

    /// Shows the save-as dialog.
    pub fn save_as_dialog(&mut self, then: Option<PendingAction>) {
        let path = match &self.doc.path {
            Some(p) => p.display().to_string(),
            None => format!("{}suspension.toml", start_dir(&self.doc)),
        };
        self.dialog = Some(Dialog::File {
            purpose: Purpose::SaveAs,
            path,
            error: None,
            then,
            confirm_overwrite: false,
        });
    }

    pub(crate) fn dialogs(&mut self, ctx: &egui::Context) {
        let Some(dialog) = self.dialog.take() else {
            return;
        };
        let next = match dialog {
            Dialog::Unsaved { action, error } => self.unsaved_dialog(ctx, action, error),
            Dialog::File {
                purpose,
                path,
                error,
                then,
                confirm_overwrite,
            } => self.file_dialog(ctx, purpose, path, error, then, confirm_overwrite),
        };
        // An action performed above may have opened another dialog.
        if self.dialog.is_none() {
            self.dialog = next;
        }
    }

    fn unsaved_dialog(
        &mut self,
        ctx: &egui::Context,
        action: PendingAction,
        error: Option<String>,
    ) -> Option<Dialog> {
        let mut choice = None;
        let title = self.doc.title();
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
            if let Some(e) = &error {
                ui.label(RichText::new(format!("✖ {e}")).color(Color32::from_rgb(255, 110, 100)));
            }
            ui.add_space(8.0);
            ui.horizontal(|ui| {
                if ui.button(RichText::new("Save").strong()).clicked() {
                    choice = Some(0);
                }
                if ui.button("Discard changes").clicked() {
                    choice = Some(1);
                }
                if ui.button("Cancel").clicked() {
                    choice = Some(2);
                }
            });
        });
        if modal.should_close() && choice.is_none() {
            choice = Some(2);
        }
        match choice {
            Some(0) => {
                self.save(Some(action));
                None
            }
            Some(1) => {
                self.perform(action);
                None
            }
            Some(_) => None,
            None => Some(Dialog::Unsaved { action, error }),
        }
    }

    fn file_dialog(
        &mut self,
        ctx: &egui::Context,
        purpose: Purpose,
        mut path: String,
        mut error: Option<String>,
        then: Option<PendingAction>,
        mut confirm_overwrite: bool,
    ) -> Option<Dialog> {
        let (title, verb) = match purpose {
            Purpose::Open => ("Open a suspension file", "Open"),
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
                    .add(egui::TextEdit::singleline(&mut path).desired_width(520.0))
                    .accessible_name("path");
                if r.changed() {
                    error = None;
                    confirm_overwrite = false;
                }
                if r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                    go = true;
                }
            });
            // The folder of the path, with its subfolders and TOML files.
            let p = PathBuf::from(&path);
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
                            path = dir_string(up);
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
                                path = if is_dir {
                                    dir_string(&entry)
                                } else {
                                    entry.display().to_string()
                                };
                                error = None;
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
            if let Some(e) = &error {
                ui.label(RichText::new(format!("✖ {e}")).color(Color32::from_rgb(255, 110, 100)));
            }
            if confirm_overwrite {
                ui.label(
                    RichText::new(format!("{path} exists. Press Replace to overwrite it."))
                        .color(Color32::from_rgb(255, 200, 90)),
                );
            }
            ui.add_space(6.0);
            ui.horizontal(|ui| {
                let verb = if confirm_overwrite { "Replace" } else { verb };
                if ui.button(RichText::new(verb).strong()).clicked() {
                    go = true;
                }
                if ui.button("Cancel").clicked() {
                    cancel = true;
                }
            });
        });
        if cancel || (modal.should_close() && !go) {
            return None;
        }
        if go {
            let target = PathBuf::from(path.trim());
            if path.trim().is_empty() || target.is_dir() {
                error = Some("choose a file".into());
            } else {
                match purpose {
                    Purpose::Open => match self.open_path(&target) {
                        Ok(()) => return None,
                        Err(e) => error = Some(e),
                    },
                    Purpose::Baseline => match self.load_baseline(&target) {
                        Ok(()) => return None,
                        Err(e) => error = Some(e),
                    },
                    Purpose::Problem => match self.load_problem_file(&target) {
                        Ok(()) => return None,
                        Err(e) => error = Some(e),
                    },
                    Purpose::SaveAs => {
                        if target.exists()
                            && !confirm_overwrite
                            && self.doc.path.as_deref() != Some(&target)
                        {
                            confirm_overwrite = true;
                        } else {
                            match self.doc.save_as(&target) {
                                Ok(()) => {
                                    self.message(
                                        Level::Info,
                                        format!("saved {}", target.display()),
                                    );
                                    if let Err(e) = self.recent.add(&target) {
                                        self.message(Level::Warning, e);
                                    }
                                    if let Some(a) = then {
                                        self.perform(a);
                                    }
                                    return None;
                                }
                                Err(e) => error = Some(e),
                            }
                        }
                    }
                }
            }
        }
        Some(Dialog::File {
            purpose,
            path,
            error,
            then,
            confirm_overwrite,
        })
    }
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
