//! The menu bar: the File menu, the view tabs, the document's name and unsaved state, and
//! the frame-time counter.

use super::HardpointApp;
use crate::files::PendingAction;
use crate::view_state::View;
use eframe::egui::{self, Color32, RichText, Ui};

impl HardpointApp {
    /// Draws the menu bar; its File menu asks for the app's actions.
    pub(super) fn menu_bar(&mut self, ui: &mut Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Open…  (Ctrl+O)").clicked() {
                    self.request(PendingAction::OpenDialog);
                }
                ui.menu_button("Open recent", |ui| {
                    if self.workspace.recent().files.is_empty() {
                        ui.label("no recent files yet");
                    }
                    for p in self.workspace.recent().files.clone() {
                        if ui.button(p.display().to_string()).clicked() {
                            self.request(PendingAction::OpenPath(p));
                        }
                    }
                });
                if ui.button("New from the VulpesR example").clicked() {
                    self.request(PendingAction::Example);
                }
                ui.separator();
                if ui.button("Save  (Ctrl+S)").clicked() {
                    self.save(None);
                }
                if ui.button("Save as…  (Ctrl+Shift+S)").clicked() {
                    self.save_as_dialog(None);
                }
                ui.separator();
                if ui.button("Quit").clicked() {
                    self.request(PendingAction::Quit);
                }
            });
            ui.separator();
            for v in View::ALL {
                ui.selectable_value(
                    &mut self.view_state.view,
                    v,
                    RichText::new(v.label()).strong(),
                );
            }
            ui.separator();
            let doc = self.workspace.doc();
            let car = self
                .car
                .loaded()
                .filter(|_| self.view_state.view == View::Car);
            match car {
                Some(c) => ui.label(RichText::new(c.title()).strong()),
                None => ui.label(RichText::new(doc.title()).strong()),
            };
            if doc.is_dirty() && car.is_none() {
                ui.label(RichText::new("• unsaved changes").color(Color32::from_rgb(255, 200, 90)))
                    .on_hover_text("the editor differs from the file; Ctrl+S saves");
            }
            if !self.chrome.shows_frame_time() {
                return;
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                let s = self.chrome.stats();
                let text = match s.cpu_ms {
                    Some(cpu) => format!(
                        "frame {cpu:.1} ms · ui {:.1} ms (peak {:.1})",
                        s.avg_ms, s.peak_ms
                    ),
                    None => format!("ui {:.1} ms (peak {:.1})", s.avg_ms, s.peak_ms),
                };
                ui.label(RichText::new(text).monospace().small())
                    .on_hover_text(
                        "time to build this frame's UI (pose, characteristics, curves, 3D); \
                         'frame' adds tessellation and GPU submission (eframe's CPU time)",
                    );
            });
        });
    }
}
