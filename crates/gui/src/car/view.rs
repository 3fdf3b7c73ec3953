//! The Car view's layout: the motion sliders below, the car table on the right, the Ackermann
//! curve under the 3D view; with no car open, how to open one.

use super::plot::STEERING_RANGE;
use super::{CarView, plot, table};
use crate::view3d::{self, Preset};
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_car::{CarMotion, WHEELS};
use hardpoint_kinematics::{AxisSigns, Frame, Side};
use std::path::PathBuf;

/// Body roll range of the slider: ± this (deg).
pub const ROLL_RANGE: f64 = 3.0;

/// Pitch range of the slider: ± this (deg).
pub const PITCH_RANGE: f64 = 2.0;

/// What the user asked the app for in the Car view.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum CarAction {
    /// Show the open dialog.
    Open,
    /// Edit this corner file in the corner views.
    Edit(PathBuf),
}

/// Draws the Car view into `ui`.
pub(crate) fn show(ui: &mut Ui, car: &mut CarView) -> Option<CarAction> {
    if car.loaded.is_none() {
        let mut action = None;
        egui::CentralPanel::default().show(ui, |ui| {
            ui.add_space(20.0);
            ui.heading("No car open");
            ui.label(
                "A car file names a front and a rear corner file and the car's mass, CG and \
                 steering (e.g. examples/vulpes-r/car.toml).",
            );
            if ui.button("Open a car file…").clicked() {
                action = Some(CarAction::Open);
            }
        });
        return action;
    }
    car.solve();
    let mut action = None;
    egui::Panel::bottom("car-motion").show(ui, |ui| sliders(ui, car));
    egui::Panel::right("car-table")
        .resizable(true)
        .default_size(430.0)
        .min_size(330.0)
        .show(ui, |ui| {
            action = side_panel(ui, car);
        });
    egui::CentralPanel::default().show(ui, |ui| {
        let loaded = car.loaded.as_ref().expect("a car is open");
        let now = car.motion.steering_wheel;
        egui::Panel::bottom("car-curve")
            .resizable(true)
            .default_size(230.0)
            .min_size(150.0)
            .show(ui, |ui| {
                ui.add_space(4.0);
                plot::show(ui, &loaded.curve, now);
            });
        egui::CentralPanel::default().show(ui, |ui| {
            if let Some(a) = scene_view(ui, car) {
                action = Some(a);
            }
        });
    });
    action
}

/// The car's name, the buttons that edit its corners and the table.
fn side_panel(ui: &mut Ui, car: &CarView) -> Option<CarAction> {
    let loaded = car.loaded.as_ref()?;
    let mut action = None;
    ui.heading(loaded.title());
    ui.horizontal(|ui| {
        // One button per corner file: a symmetric axle's one, an asymmetric axle's two.
        for (i, axle) in ["front", "rear"].into_iter().enumerate() {
            let [left, right] = [&loaded.corner_paths[2 * i], &loaded.corner_paths[2 * i + 1]];
            let buttons: Vec<(String, &PathBuf)> = if left == right {
                vec![(format!("Edit {axle} corner"), left)]
            } else {
                let w = &hardpoint_car::WHEELS[2 * i..2 * i + 2];
                vec![
                    (format!("Edit {} corner", w[0]), left),
                    (format!("Edit {} corner", w[1]), right),
                ]
            };
            for (label, path) in buttons {
                if ui
                    .button(label)
                    .on_hover_text(format!("open {} in the corner views", path.display()))
                    .clicked()
                {
                    action = Some(CarAction::Edit(path.clone()));
                }
            }
        }
    });
    ui.label(
        RichText::new(format!(
            "wheelbase {} mm · track front {} / rear {} mm",
            table::fmt(Some(loaded.car.wheelbase()), 1),
            table::fmt(Some(loaded.car.front.track()), 1),
            table::fmt(Some(loaded.car.rear.track()), 1),
        ))
        .small()
        .color(Color32::from_gray(170)),
    );
    egui::ScrollArea::vertical()
        .id_salt("car-table-scroll")
        .show(ui, |ui| match car.last_good() {
            Some(pos) => table::show(ui, loaded, pos),
            None => {
                ui.label("no position of the car assembles");
            }
        });
    action
}

/// The steering-wheel, roll, heave and pitch sliders, and why the position does not assemble.
fn sliders(ui: &mut Ui, car: &mut CarView) {
    let Some(loaded) = &car.loaded else { return };
    let heave_range = loaded
        .car
        .front
        .left()
        .suspension
        .analysis
        .travel
        .min(loaded.car.rear.left().suspension.analysis.travel);
    let m = &mut car.motion;
    ui.add_space(4.0);
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().slider_width = ((ui.available_width() - 640.0) / 4.0).clamp(60.0, 200.0);
        if ui
            .button("⟲ Reference")
            .on_hover_text("the car at rest, steering wheel straight")
            .clicked()
        {
            *m = CarMotion::default();
        }
        let slider = |ui: &mut Ui, label: &str, value: &mut f64, range: f64, unit, help| {
            ui.separator();
            ui.label(RichText::new(label).strong());
            ui.add(
                egui::Slider::new(value, -range..=range)
                    .clamping(egui::SliderClamping::Edits)
                    .suffix(unit)
                    .fixed_decimals(1),
            )
            .accessible_name(label.to_lowercase())
            .on_hover_text(help);
        };
        slider(
            ui,
            "Steering wheel",
            &mut m.steering_wheel,
            STEERING_RANGE,
            "°",
            "steering-wheel angle, + counter-clockwise (a left turn)",
        );
        slider(
            ui,
            "Roll",
            &mut m.roll,
            ROLL_RANGE,
            "°",
            "body roll about the roll axis under the CG, + right side down",
        );
        slider(
            ui,
            "Heave",
            &mut m.heave,
            heave_range,
            " mm",
            "body towards the ground, + every wheel in bump",
        );
        slider(
            ui,
            "Pitch",
            &mut m.pitch,
            PITCH_RANGE,
            "°",
            "body pitch about the same point, + nose down",
        );
    });
    // Solved before anything below reads it, so the table and the 3D view show this frame's
    // motion.
    car.solve();
    let error = match car.current() {
        Some(Err(e)) => Some(format!(
            "✖ this position does not assemble: {e} — showing the last one that does"
        )),
        _ => None,
    };
    // The message changes the panel's height, which moves its widgets only on the next
    // frame: draw that frame now.
    if error.is_some() != car.error_shown {
        car.error_shown = error.is_some();
        ui.ctx().request_repaint();
    }
    if let Some(text) = error {
        ui.add(
            egui::Label::new(RichText::new(&text).color(Color32::from_rgb(255, 110, 100)))
                .truncate(),
        )
        .on_hover_text(text);
    }
    ui.add_space(2.0);
}

/// The 3D view with its preset buttons; a click on a wheel asks to edit its corner.
fn scene_view(ui: &mut Ui, car: &mut CarView) -> Option<CarAction> {
    ui.horizontal(|ui| {
        ui.label("View:");
        for p in Preset::ALL {
            if ui.button(p.label()).clicked() {
                car.camera.preset(p, Side::Left);
            }
        }
        ui.separator();
        if ui
            .button("Fit")
            .on_hover_text("fit the car (double-click the view)")
            .clicked()
        {
            car.camera.needs_fit = true;
        }
        ui.label(
            RichText::new("click a wheel to edit its corner")
                .small()
                .color(Color32::from_gray(160)),
        );
    });
    let overlay = match car.current() {
        Some(Err(e)) => Some(format!(
            "does not assemble here — showing the last position\n{e}"
        )),
        _ => None,
    };
    let frame = (Frame::Iso, AxisSigns([1.0; 3]), Side::Left);
    let r = view3d::show(
        ui,
        &mut car.camera,
        &car.scene,
        None,
        frame,
        overlay.as_deref(),
        true,
    );
    car.hovered = r.hovered;
    car.view_rect = Some(r.rect);
    let wheel = r
        .clicked_marker
        .and_then(|m| WHEELS.iter().position(|w| *w == m.name))?;
    let loaded = car.loaded.as_ref()?;
    Some(CarAction::Edit(loaded.corner_paths[wheel].clone()))
}
