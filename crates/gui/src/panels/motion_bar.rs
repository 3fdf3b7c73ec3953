//! The motion bar under the views: play/pause and what it animates, back to the reference
//! position, the travel, roll (roll mode) and steer sliders and the steer range.

use crate::analysis::{self, Motion, XAxis};
use crate::computed::Computed;
use crate::document::Document;
use crate::view_state::{Play, ViewState};
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_kinematics::Mode;

/// Draws the motion bar of `view` for `doc`: play, reference, travel, roll and steer.
pub(crate) fn show(ui: &mut Ui, view: &mut ViewState, doc: &Document, computed: &mut Computed) {
    let ranges = view.ranges(doc);
    let mode = doc.model.susp.analysis.mode;
    let at = doc.model.susp.analysis.travel_at;
    ui.add_space(4.0);
    // Wrapped, with sliders that shrink first: at 1280 px the steer slider and its range
    // ran off the right edge.
    ui.horizontal_wrapped(|ui| {
        let slider = ((ui.available_width() - 760.0) / 3.0).clamp(60.0, 160.0);
        let playing = view.play.is_some();
        let label = if playing { "⏸ Pause" } else { "▶ Play" };
        if ui
            .button(RichText::new(label).strong())
            .on_hover_text("animate through the range")
            .clicked()
        {
            view.play = if playing {
                None
            } else {
                Some(Play {
                    start: ui.input(|i| i.time),
                    axis: view.play_axis,
                })
            };
        }
        egui::ComboBox::from_id_salt("play-axis")
            .selected_text(match view.play_axis {
                XAxis::Travel => "travel",
                XAxis::Steer => "steer",
            })
            .width(70.0)
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut view.play_axis, XAxis::Travel, "travel");
                ui.selectable_value(&mut view.play_axis, XAxis::Steer, "steer");
            })
            .response
            .accessible_name("animate");
        if ui
            .button("⟲ Reference")
            .on_hover_text("travel 0, steer 0")
            .clicked()
        {
            view.play = None;
            view.motion = Motion::default();
        }
        ui.separator();
        let r = ranges.travel;
        ui.spacing_mut().slider_width = slider;
        ui.label(RichText::new("Travel").strong());
        let travel = ui
            .add(
                egui::Slider::new(&mut view.motion.travel, -r..=r)
                    .clamping(egui::SliderClamping::Edits)
                    .suffix(" mm")
                    .fixed_decimals(1),
            )
            .accessible_name("travel")
            .on_hover_text(format!(
                "bump positive, measured at the {} (analysis.travel_at); ±analysis.travel",
                analysis::travel_at_label(at)
            ));
        if (travel.dragged() || travel.changed())
            && view.play.is_some_and(|p| p.axis == XAxis::Travel)
        {
            view.play = None;
        }
        if mode == Mode::Roll {
            let (lo, hi) = computed.roll_range(doc);
            let mut roll = match computed.current() {
                Some(Ok(c)) => c.derived.roll_angle,
                _ => 0.0,
            };
            ui.separator();
            ui.label(RichText::new("Roll").strong());
            let resp = ui
                .add(
                    egui::Slider::new(&mut roll, lo..=hi)
                        .clamping(egui::SliderClamping::Never)
                        .suffix("°")
                        .fixed_decimals(2),
                )
                .accessible_name("roll")
                .on_hover_text(
                    "body roll: the angle of the ground line through both contact patches; \
                     sets the travel that gives it",
                );
            if resp.changed()
                && let Some(t) =
                    analysis::travel_for_roll(&doc.model, roll, view.motion.steer, ranges.travel)
            {
                view.motion.travel = t;
                view.play = None;
            }
        }
        let s = ranges.steer;
        ui.separator();
        ui.label(RichText::new("Steer").strong());
        let steer = ui
            .add(
                egui::Slider::new(&mut view.motion.steer, -s..=s)
                    .clamping(egui::SliderClamping::Edits)
                    .suffix(" mm")
                    .fixed_decimals(1),
            )
            .accessible_name("steer")
            .on_hover_text("rack displacement, positive towards the vehicle's right");
        if steer.changed() && view.play.is_some_and(|p| p.axis == XAxis::Steer) {
            view.play = None;
        }
        // One widget, so that the label wraps with its value.
        ui.add(
            egui::DragValue::new(&mut view.steer_range)
                .range(0.5..=200.0)
                .speed(0.5)
                .prefix("range ±")
                .suffix(" mm"),
        )
        .accessible_name("steer range")
        .on_hover_text("steer range of the slider and the curves");
    });
    if let Some(Err(e)) = computed.current() {
        ui.label(
            RichText::new(format!("✖ this position does not assemble: {e}"))
                .color(Color32::from_rgb(255, 110, 100)),
        );
    }
    ui.add_space(2.0);
}
