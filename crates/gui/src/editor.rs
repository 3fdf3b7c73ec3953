//! The editor panel: hardpoints, general parameters, frame and analysis settings.
//!
//! Every field edits the document's draft; after each change the draft is checked by the
//! library and an error is shown next to the field it names (the views keep the last valid
//! geometry meanwhile).

use crate::chrome::{Chrome, Level};
use crate::document::Document;
use crate::scene;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_kinematics::{AxisSigns, Axle, Frame, Hardpoint, Mode, TravelAt};

const ERROR: Color32 = Color32::from_rgb(255, 110, 100);

fn error_line(ui: &mut Ui, msg: Option<&str>) {
    if let Some(m) = msg {
        ui.label(RichText::new(format!("✖ {m}")).color(ERROR));
    }
}

/// egui's number parsing (whitespace ignored, `−` read as `-`), finite numbers only.
fn parse_finite(text: &str) -> Option<f64> {
    let t: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '\u{2212}' { '-' } else { c })
        .collect();
    t.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// A number field: drag or type; `changed` is set when it was edited.
fn number(ui: &mut Ui, v: &mut f64, speed: f64, name: &str, changed: &mut bool) {
    let r = ui
        .add(
            egui::DragValue::new(v)
                // Only finite numbers: a typed "nan" or "inf" is refused and the field keeps
                // its value.
                .custom_parser(parse_finite)
                .speed(speed)
                .max_decimals(4)
                .min_decimals(2),
        )
        .accessible_name(name);
    if r.changed() {
        *changed = true;
    }
}

/// Draws the editor of `doc`'s draft; a click on a hardpoint's name selects it (`selected`),
/// and a frame conversion says so in `chrome`.
pub(crate) fn show(
    ui: &mut Ui,
    doc: &mut Document,
    selected: &mut Option<Hardpoint>,
    chrome: &mut Chrome,
) {
    let mut changed = false;
    ui.add_space(4.0);
    ui.heading("Suspension");
    if let Some(e) = &doc.error {
        let key = e
            .key
            .as_deref()
            .map(|k| format!("{k}: "))
            .unwrap_or_default();
        egui::Frame::new()
            .fill(Color32::from_rgb(70, 30, 30))
            .inner_margin(6.0)
            .corner_radius(4.0)
            .show(ui, |ui| {
                ui.label(
                    RichText::new(format!("✖ {key}{}", e.message))
                        .color(Color32::from_rgb(255, 190, 180)),
                );
                ui.label(
                    RichText::new("The views show the last valid geometry until this is fixed.")
                        .small(),
                );
            });
    }
    egui::ScrollArea::vertical()
        .id_salt("editor-scroll")
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.label("Name");
                let mut name = doc.draft.name.clone().unwrap_or_default();
                if ui
                    .add(egui::TextEdit::singleline(&mut name).desired_width(260.0))
                    .accessible_name("name")
                    .changed()
                {
                    doc.draft.name = (!name.trim().is_empty()).then_some(name);
                    changed = true;
                }
            });
            ui.add_space(4.0);
            egui::CollapsingHeader::new(RichText::new("Hardpoints").strong())
                .default_open(true)
                .show(ui, |ui| hardpoints(ui, doc, selected, &mut changed));
            egui::CollapsingHeader::new(RichText::new("Wheel and vehicle").strong())
                .default_open(true)
                .show(ui, |ui| general(ui, doc, &mut changed));
            egui::CollapsingHeader::new(RichText::new("Frame").strong())
                .default_open(false)
                .show(ui, |ui| frame(ui, doc, chrome, &mut changed));
            egui::CollapsingHeader::new(RichText::new("Analysis").strong())
                .default_open(true)
                .show(ui, |ui| analysis_settings(ui, doc, &mut changed));
        });
    if changed {
        doc.draft_changed();
    }
}

/// The hardpoints' coordinates, each name selecting its hardpoint.
fn hardpoints(
    ui: &mut Ui,
    doc: &mut Document,
    selected: &mut Option<Hardpoint>,
    changed: &mut bool,
) {
    let frame = doc.draft.frame;
    ui.label(
        RichText::new(format!(
            "mm, in the file's frame ({frame}); drag a number or click it to type"
        ))
        .small()
        .color(Color32::from_gray(170)),
    );
    egui::Grid::new("hardpoints-grid")
        .num_columns(4)
        .spacing([6.0, 3.0])
        .striped(true)
        .show(ui, |ui| {
            ui.label("");
            for a in ["x", "y", "z"] {
                ui.label(RichText::new(a).strong());
            }
            ui.end_row();
            for h in Hardpoint::ALL {
                let is_selected = *selected == Some(h);
                let text = RichText::new(h.name())
                    .strong()
                    .color(scene::member_color(h));
                let r = ui
                    .selectable_label(is_selected, text)
                    .on_hover_text(format!(
                        "{} — click to highlight it in the 3D view",
                        h.description()
                    ));
                if r.clicked() {
                    *selected = if is_selected { None } else { Some(h) };
                }
                let p = &mut doc.draft.hardpoints[h];
                for (i, axis) in ["x", "y", "z"].into_iter().enumerate() {
                    number(ui, &mut p[i], 0.5, &format!("{} {axis}", h.name()), changed);
                }
                ui.end_row();
                if let Some(m) = doc.error_for(&format!("hardpoints.{h}")) {
                    ui.label("");
                    ui.label(RichText::new(format!("✖ {m}")).color(ERROR));
                    ui.end_row();
                }
            }
        });
    if let Some(m) = doc.error_for("hardpoints") {
        error_line(ui, Some(m));
    }
}

/// The wheel and the vehicle.
fn general(ui: &mut Ui, doc: &mut Document, changed: &mut bool) {
    let error = doc.error.clone();
    let err = |key: &str| {
        error
            .as_ref()
            .filter(|e| e.key.as_deref() == Some(key))
            .map(|e| e.message.clone())
    };
    let d = &mut doc.draft;
    egui::Grid::new("general-grid")
        .num_columns(2)
        .spacing([8.0, 3.0])
        .show(ui, |ui| {
            ui.label("axle");
            let before = d.axle;
            egui::ComboBox::from_id_salt("axle")
                .selected_text(d.axle.name())
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut d.axle, Axle::Front, "front");
                    ui.selectable_value(&mut d.axle, Axle::Rear, "rear");
                })
                .response
                .accessible_name("axle");
            *changed |= d.axle != before;
            ui.end_row();

            ui.label("wheel radius (mm)");
            number(ui, &mut d.wheel.radius, 0.5, "wheel radius", changed);
            ui.end_row();
            row_error(ui, err("wheel.radius"));
            optional(ui, "tyre width (mm)", &mut d.wheel.width, 180.0, changed);
            row_error(ui, err("wheel.width"));
            optional(
                ui,
                "rim inner radius (mm)",
                &mut d.wheel.rim_radius,
                115.0,
                changed,
            );
            row_error(ui, err("wheel.rim_radius"));

            ui.label("wheelbase (mm)");
            number(ui, &mut d.vehicle.wheelbase, 1.0, "wheelbase", changed);
            ui.end_row();
            row_error(ui, err("vehicle.wheelbase"));
            ui.label("CG height (mm)");
            number(ui, &mut d.vehicle.cg_height, 1.0, "CG height", changed);
            ui.end_row();
            row_error(ui, err("vehicle.cg_height"));
            ui.label("drive bias (0..1)");
            ui.horizontal(|ui| {
                number(ui, &mut d.vehicle.drive_bias, 0.01, "drive bias", changed);
                *changed |= ui
                    .checkbox(&mut d.vehicle.drive_inboard, "inboard")
                    .on_hover_text("driveshafts (torque reacted by the chassis); off: hub motors")
                    .changed();
            });
            ui.end_row();
            row_error(ui, err("vehicle.drive_bias"));
            ui.label("brake bias (0..1)");
            ui.horizontal(|ui| {
                number(ui, &mut d.vehicle.brake_bias, 0.01, "brake bias", changed);
                *changed |= ui
                    .checkbox(&mut d.vehicle.brake_inboard, "inboard")
                    .on_hover_text("brakes on the chassis; off: on the upright")
                    .changed();
            });
            ui.end_row();
            row_error(ui, err("vehicle.brake_bias"));
        });
}

/// The frame of the coordinates; changing it converts them.
fn frame(ui: &mut Ui, doc: &mut Document, chrome: &mut Chrome, changed: &mut bool) {
    ui.label(
        RichText::new(
            "The frame the hardpoints are written in. Changing it converts the coordinates, \
             so the geometry stays the same.",
        )
        .small(),
    );
    let current = doc.draft.frame;
    let mut chosen = current;
    egui::ComboBox::from_id_salt("frame")
        .selected_text(frame_label(current))
        .show_ui(ui, |ui| {
            for f in [Frame::Sae, Frame::Iso, Frame::Lotus] {
                ui.selectable_value(&mut chosen, f, frame_label(f));
            }
        })
        .response
        .accessible_name("frame");
    if chosen != current {
        match doc.draft.side() {
            Ok(side) => {
                let from = AxisSigns::file_to_corner(current, side);
                let to = AxisSigns::file_to_corner(chosen, side);
                doc.draft.hardpoints = doc.draft.hardpoints.map(|p| to.apply(&from.apply(p)));
                doc.draft.frame = chosen;
                *changed = true;
                chrome.message(
                    Level::Info,
                    format!("converted the hardpoints from {current} to {chosen}"),
                );
            }
            Err(e) => chrome.message(Level::Error, format!("cannot convert the frame: {e}")),
        }
    }
}

/// The travel range, where travel is measured and the mode.
fn analysis_settings(ui: &mut Ui, doc: &mut Document, changed: &mut bool) {
    let travel_error = doc.error_for("analysis.travel").map(str::to_string);
    let a = &mut doc.draft.analysis;
    egui::Grid::new("analysis-grid")
        .num_columns(2)
        .spacing([8.0, 3.0])
        .show(ui, |ui| {
            ui.label("travel ± (mm)");
            number(ui, &mut a.travel, 0.5, "analysis travel", changed);
            ui.end_row();
            row_error(ui, travel_error.clone());
            ui.label("travel measured at");
            let before = a.travel_at;
            egui::ComboBox::from_id_salt("travel-at")
                .selected_text(crate::analysis::travel_at_label(a.travel_at))
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut a.travel_at, TravelAt::WheelCentre, "wheel centre");
                    ui.selectable_value(&mut a.travel_at, TravelAt::Lca3, "LCA3 (thesis)");
                })
                .response
                .accessible_name("travel measured at");
            *changed |= a.travel_at != before;
            ui.end_row();
            ui.label("mode");
            let before = a.mode;
            egui::ComboBox::from_id_salt("mode")
                .selected_text(a.mode.name())
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut a.mode, Mode::Roll, "roll")
                        .on_hover_text("opposite wheel at the opposite travel");
                    ui.selectable_value(&mut a.mode, Mode::Bump, "bump")
                        .on_hover_text("both wheels at the same travel");
                })
                .response
                .accessible_name("mode");
            *changed |= a.mode != before;
            ui.end_row();
        });
}

/// The library's error for the row above, in the value column.
fn row_error(ui: &mut Ui, msg: Option<String>) {
    if let Some(m) = msg {
        ui.label("");
        ui.label(RichText::new(format!("✖ {m}")).color(ERROR));
        ui.end_row();
    }
}

fn frame_label(f: Frame) -> &'static str {
    match f {
        Frame::Sae => "sae — x forward, y right, z down",
        Frame::Iso => "iso — x forward, y left, z up",
        Frame::Lotus => "lotus — x rearward, y right, z up",
    }
}

/// An optional number: a checkbox and the value.
fn optional(ui: &mut Ui, label: &str, v: &mut Option<f64>, default: f64, changed: &mut bool) {
    ui.label(label);
    ui.horizontal(|ui| {
        let mut on = v.is_some();
        if ui
            .checkbox(&mut on, "")
            .accessible_name(format!("{label} set"))
            .changed()
        {
            *v = on.then_some(v.unwrap_or(default));
            *changed = true;
        }
        if let Some(x) = v {
            number(ui, x, 0.5, label, changed);
        } else {
            ui.label(RichText::new("not set").color(Color32::from_gray(150)));
        }
    });
    ui.end_row();
}

#[cfg(test)]
mod tests {
    #[test]
    fn typed_numbers_must_be_finite() {
        assert_eq!(super::parse_finite(" \u{2212}1 234.5 "), Some(-1234.5));
        assert_eq!(super::parse_finite("nan"), None);
        assert_eq!(super::parse_finite("inf"), None);
        assert_eq!(super::parse_finite("abc"), None);
    }
}
