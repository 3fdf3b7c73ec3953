//! The status bar: the last message (or a hint) and where the document (or, in the Car view,
//! the car) lives.

use crate::car::LoadedCar;
use crate::chrome::{Chrome, Level};
use crate::document::Document;
use eframe::egui::{self, Color32, RichText, Ui};

/// Draws the last message of `chrome` and `doc`'s file, or `car`'s when the Car view shows it.
pub(crate) fn show(ui: &mut Ui, chrome: &Chrome, doc: &Document, car: Option<&LoadedCar>) {
    ui.horizontal(|ui| {
        match chrome.last_message() {
            Some(m) => {
                let (icon, color) = match m.level {
                    Level::Info => ("ℹ", Color32::from_gray(200)),
                    Level::Warning => ("⚠", Color32::from_rgb(255, 200, 90)),
                    Level::Error => ("✖", Color32::from_rgb(255, 110, 100)),
                };
                ui.label(RichText::new(format!("{icon} {}", m.text)).color(color));
            }
            None => {
                ui.label(
                    RichText::new(
                        "Edit hardpoints on the left; move the suspension with the sliders below.",
                    )
                    .color(Color32::from_gray(170)),
                );
            }
        }
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            let file = match (car, &doc.path) {
                (Some(c), _) => c.path.display().to_string(),
                (None, Some(p)) => p.display().to_string(),
                (None, None) => "bundled example (not saved)".into(),
            };
            ui.label(RichText::new(file).small().color(Color32::from_gray(160)));
        });
    });
}
