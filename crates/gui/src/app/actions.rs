//! What the user asks for that spans the app's parts: opening, saving, starting again from
//! the example and quitting (each behind the unsaved-changes prompt where it drops the
//! document), and carrying out the choices made in the dialogs.

use super::HardpointApp;
use crate::chrome::Level;
use crate::document::Document;
use crate::files::{self, Dialog, FileChoice, PendingAction, Purpose, UnsavedChoice};
use crate::view_state::View;
use eframe::egui;
use std::path::{Path, PathBuf};

impl HardpointApp {
    /// Asks for `action`, prompting first if it would drop unsaved changes.
    pub fn request(&mut self, action: PendingAction) {
        if action.discards_document() && self.workspace.doc().is_dirty() {
            self.chrome.open_dialog(Dialog::Unsaved {
                action,
                error: None,
            });
        } else {
            self.perform(action);
        }
    }

    /// Does `action` now, without asking.
    pub(crate) fn perform(&mut self, action: PendingAction) {
        match action {
            PendingAction::OpenDialog | PendingAction::OpenBaselineDialog => {
                let purpose = if action == PendingAction::OpenDialog {
                    Purpose::Open
                } else {
                    Purpose::Baseline
                };
                let dir = files::start_dir(self.workspace.doc());
                self.chrome.open_dialog(Dialog::file(purpose, dir, None));
            }
            PendingAction::OpenPath(p) => {
                if let Err(e) = self.open_path(&p) {
                    self.chrome.message(Level::Error, e);
                }
            }
            PendingAction::Example => {
                self.set_document(Document::example());
                self.chrome
                    .message(Level::Info, "started from the bundled VulpesR example");
            }
            PendingAction::Quit => self.chrome.quit(),
        }
    }

    /// Opens a suspension file (in the Analysis view when the Car view is showing) or a car
    /// file (in the Car view); the error names the file, line and key.
    pub(crate) fn open_path(&mut self, path: &Path) -> Result<(), String> {
        if crate::car::is_car_path(path) {
            self.open_car(path)?;
            if let Err(e) = self.workspace.remember(path) {
                self.chrome.message(Level::Warning, e);
            }
            return Ok(());
        }
        match Document::open(path) {
            Ok(doc) => {
                self.set_document(doc);
                if self.view_state.view == View::Car {
                    self.view_state.view = View::Analysis;
                }
                if let Err(e) = self.workspace.remember(path) {
                    self.chrome.message(Level::Warning, e);
                }
                self.chrome
                    .message(Level::Info, format!("opened {}", path.display()));
                Ok(())
            }
            Err(e) => {
                if !path.exists() {
                    let _ = self.workspace.forget(path);
                }
                Err(e.to_string())
            }
        }
    }

    /// Opens the car file at `path` in the Car view (the corner views keep their document);
    /// the error is the library's, naming the file and key.
    pub fn open_car(&mut self, path: &Path) -> Result<(), String> {
        self.car.open(path)?;
        self.view_state.view = View::Car;
        self.chrome
            .message(Level::Info, format!("opened the car {}", path.display()));
        Ok(())
    }

    /// Shows the car's corner file `path` in the Analysis view: the open document if it is
    /// that file (keeping its edits), else the file opened in its place.
    pub(crate) fn edit_corner(&mut self, path: PathBuf) {
        let same = |a: &Path, b: &Path| {
            a == b || matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y)
        };
        if self
            .workspace
            .doc()
            .path
            .as_deref()
            .is_some_and(|p| same(p, &path))
        {
            self.view_state.view = View::Analysis;
        } else {
            self.request(PendingAction::OpenPath(path));
        }
    }

    /// A new document replaces the current one (after any unsaved-changes prompt): the view
    /// starts again at the reference position.
    fn set_document(&mut self, doc: Document) {
        let side_changed = self.workspace.replace_document(doc);
        self.view_state
            .document_replaced(self.workspace.doc().model.side, side_changed);
        self.computed.forget_last_good();
    }

    /// Saves to the document's file (or asks for one), then does `then`.
    pub(crate) fn save(&mut self, then: Option<PendingAction>) -> bool {
        let Some(path) = self.workspace.doc().path.clone() else {
            self.save_as_dialog(then);
            return false;
        };
        match self.workspace.doc_mut().save_as(&path) {
            Ok(()) => {
                self.saved(&path, then);
                true
            }
            Err(e) => {
                self.chrome.message(Level::Error, e.clone());
                if let Some(a) = then {
                    self.chrome.open_dialog(Dialog::Unsaved {
                        action: a,
                        error: Some(e),
                    });
                }
                false
            }
        }
    }

    /// Shows the save-as dialog; after saving it does `then`.
    pub fn save_as_dialog(&mut self, then: Option<PendingAction>) {
        let doc = self.workspace.doc();
        let path = match &doc.path {
            Some(p) => p.display().to_string(),
            None => format!("{}suspension.toml", files::start_dir(doc)),
        };
        self.chrome
            .open_dialog(Dialog::file(Purpose::SaveAs, path, then));
    }

    /// Says the document was saved to `path`, remembers the file, then does `then`.
    /// A saved corner of the open car is read into the car again.
    fn saved(&mut self, path: &Path, then: Option<PendingAction>) {
        self.chrome
            .message(Level::Info, format!("saved {}", path.display()));
        if self.car.loaded().is_some_and(|c| c.uses(path)) {
            match self.car.reload() {
                Ok(()) => self.chrome.message(
                    Level::Info,
                    format!("saved {}; the Car view shows it", path.display()),
                ),
                Err(e) => self.chrome.message(
                    Level::Warning,
                    format!("saved, but the car does not build with it: {e}"),
                ),
            }
        }
        if let Err(e) = self.workspace.remember(path) {
            self.chrome.message(Level::Warning, e);
        }
        if let Some(a) = then {
            self.perform(a);
        }
    }

    /// Draws the open dialog and carries out what the user chose in it.
    pub(super) fn dialogs(&mut self, ctx: &egui::Context) {
        let Some(dialog) = self.chrome.take_dialog() else {
            return;
        };
        let next = match dialog {
            Dialog::Unsaved { action, error } => {
                let title = self.workspace.doc().title();
                match files::unsaved_dialog(ctx, &title, &action, error.as_deref()) {
                    UnsavedChoice::Save => {
                        self.save(Some(action));
                        None
                    }
                    UnsavedChoice::Discard => {
                        self.perform(action);
                        None
                    }
                    UnsavedChoice::Cancel => None,
                    UnsavedChoice::Undecided => Some(Dialog::Unsaved { action, error }),
                }
            }
            Dialog::File {
                purpose,
                mut path,
                mut error,
                then,
                mut confirm_overwrite,
            } => match files::file_dialog(
                ctx,
                purpose,
                &mut path,
                &mut error,
                &mut confirm_overwrite,
            ) {
                FileChoice::Cancel => None,
                FileChoice::Undecided => Some(Dialog::File {
                    purpose,
                    path,
                    error,
                    then,
                    confirm_overwrite,
                }),
                FileChoice::Go(target) => {
                    let mut then = then;
                    match self.file_chosen(purpose, &target, &mut then, &mut confirm_overwrite) {
                        Ok(true) => None,
                        Ok(false) => Some(Dialog::File {
                            purpose,
                            path,
                            error,
                            then,
                            confirm_overwrite,
                        }),
                        Err(e) => Some(Dialog::File {
                            purpose,
                            path,
                            error: Some(e),
                            then,
                            confirm_overwrite,
                        }),
                    }
                }
            },
        };
        // An action performed above may have opened another dialog.
        self.chrome.keep_dialog(next);
    }

    /// Opens, loads or saves `target` as the file dialog's `purpose` says, and after saving
    /// does `then`. Saving over another existing file first asks to confirm
    /// (`confirm_overwrite`). Returns whether it is done (else the dialog stays to confirm),
    /// or why it failed.
    fn file_chosen(
        &mut self,
        purpose: Purpose,
        target: &Path,
        then: &mut Option<PendingAction>,
        confirm_overwrite: &mut bool,
    ) -> Result<bool, String> {
        match purpose {
            Purpose::Open => self.open_path(target)?,
            Purpose::Baseline => self.workspace.load_baseline(target, &mut self.chrome)?,
            Purpose::Problem => self
                .jobs
                .optimise_mut()
                .load_problem_file(target, &mut self.chrome)?,
            Purpose::SaveAs => {
                if target.exists()
                    && !*confirm_overwrite
                    && self.workspace.doc().path.as_deref() != Some(target)
                {
                    *confirm_overwrite = true;
                    return Ok(false);
                }
                self.workspace.doc_mut().save_as(target)?;
                self.saved(target, then.take());
            }
        }
        Ok(true)
    }
}
