//! The characteristics panel of the analysis view: the table at down, reference, up, now and
//! the baseline, the 3D view's options and colours, and the travel readout.

use crate::analysis::{self, Column};
use crate::computed::Computed;
use crate::scene;
use crate::view_state::ViewState;
use crate::workspace::Workspace;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::curves::{Key, Quantity};
use hardpoint_characteristics::{Characteristic, RideCharacteristic};
use hardpoint_kinematics::Mode;

/// Draws the characteristics table of `workspace`'s document (and its baseline) at down,
/// reference, up and the current position, and the 3D view's options.
pub(crate) fn show(
    ui: &mut Ui,
    workspace: &Workspace,
    view: &mut ViewState,
    computed: &mut Computed,
) {
    let doc = workspace.doc();
    let table = computed.table(doc);
    let axle = doc.model.susp.axle;
    let travel = doc.model.susp.analysis.travel;
    let current: Option<Column> = computed.current_column();
    let baseline_now: Option<Column> = workspace
        .baseline()
        .map(|b| analysis::current(&b.model, view.motion).and_then(|c| c.column()));
    ui.horizontal(|ui| {
        ui.heading("Characteristics");
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            ui.checkbox(&mut view.all_characteristics, "all")
                .on_hover_text(
                    "all 26 characteristics and the derived quantities (else the thesis's 17)",
                );
        });
    });
    let m = &doc.model.susp.analysis;
    ui.label(
        RichText::new(format!(
            "{} mode · travel at {} · down/up = −/+{} mm, rack centred",
            m.mode,
            analysis::travel_at_label(m.travel_at),
            travel
        ))
        .small()
        .color(Color32::from_gray(170)),
    );
    let mut keys: Vec<Key> = if view.all_characteristics {
        Characteristic::ALL.map(Key::Characteristic).to_vec()
    } else {
        Characteristic::thesis()
            .iter()
            .map(|c| Key::Characteristic(*c))
            .collect()
    };
    let derived_from = keys.len();
    if view.all_characteristics {
        keys.extend(Quantity::ALL.map(Key::Derived));
    } else {
        keys.extend(
            [
                Quantity::RollAngle,
                Quantity::CamberGain,
                Quantity::BumpSteer,
                Quantity::RollCamber,
            ]
            .map(Key::Derived),
        );
    }
    // The ride characteristics of a suspension with an actuation or bar: all of them, or the
    // ones a spring is chosen by.
    let ride_from = keys.len();
    if doc.model.analyser.ride_model().is_some() {
        use RideCharacteristic::*;
        let ride: &[RideCharacteristic] = if view.all_characteristics {
            &RideCharacteristic::ALL
        } else {
            &[
                MotionRatio,
                WheelRate,
                RideFrequency,
                DamperStrokeUsed,
                ArbWheelRate,
            ]
        };
        keys.extend(ride.iter().map(|&c| Key::Ride(c)));
    }
    let cell = |ui: &mut Ui, key: Key, col: &Column, color: Option<Color32>, strong: bool| {
        let mut t =
            RichText::new(analysis::fmt_value(key, analysis::column_value(col, key))).monospace();
        if let Some(c) = color {
            t = t.color(c);
        }
        if strong {
            t = t.strong();
        }
        ui.label(t);
    };
    // The room below the table: the 3D view's options, the colour legend (three rows with an
    // actuation and bar) and the travel readout. Too little and the layout settles only over
    // several frames.
    egui::ScrollArea::vertical()
        .id_salt("characteristics-scroll")
        .max_height((ui.available_height() - 215.0).max(120.0))
        .show(ui, |ui| {
            egui::Grid::new("characteristics-grid")
                .striped(true)
                .num_columns(7)
                .spacing([10.0, 3.0])
                .show(ui, |ui| {
                    ui.label(RichText::new("characteristic").strong());
                    ui.label(RichText::new("unit").strong());
                    ui.label(RichText::new("down").strong());
                    ui.label(RichText::new("ref").strong());
                    ui.label(RichText::new("up").strong());
                    ui.label(RichText::new("now").strong().color(scene::colors::SELECTED))
                        .on_hover_text(format!(
                            "travel {:.1} mm, steer {:.1} mm",
                            view.motion.travel, view.motion.steer
                        ));
                    if baseline_now.is_some() {
                        ui.label(RichText::new("baseline").strong());
                    }
                    ui.end_row();
                    for (i, &k) in keys.iter().enumerate() {
                        if i == derived_from {
                            ui.label(RichText::new("derived (curves)").strong().small());
                            ui.end_row();
                        }
                        if i == ride_from {
                            ui.label(RichText::new("ride (actuation, bar)").strong().small());
                            ui.end_row();
                        }
                        ui.label(k.label(axle)).on_hover_text(k.key());
                        ui.label(RichText::new(k.unit()).color(Color32::from_gray(160)));
                        for t in &table {
                            cell(ui, k, t, None, false);
                        }
                        match &current {
                            Some(c) => cell(ui, k, c, Some(scene::colors::SELECTED), true),
                            None => {
                                ui.label("—");
                            }
                        }
                        if let Some(b) = &baseline_now {
                            cell(ui, k, b, Some(Color32::from_gray(170)), false);
                        }
                        ui.end_row();
                    }
                });
            for (name, t) in ["down", "ref", "up"].iter().zip(&table) {
                if let Err(e) = t {
                    ui.label(
                        RichText::new(format!("✖ {name}: {e}"))
                            .color(Color32::from_rgb(255, 110, 100)),
                    );
                }
            }
            // The linkage at the current position: why it cannot be placed, or what is out of
            // its working range (a damper past a stop, a rocker near toggle).
            let ride = match computed.current() {
                Some(Ok(c)) => c.ride,
                _ => None,
            };
            match ride {
                Some(Err(e)) => {
                    ui.label(
                        RichText::new(format!("✖ now: {e}"))
                            .color(Color32::from_rgb(255, 110, 100)),
                    );
                }
                Some(Ok(r)) => {
                    for w in r.ride.warnings() {
                        ui.label(
                            RichText::new(format!("⚠ now: {w}"))
                                .color(Color32::from_rgb(255, 200, 90)),
                        );
                    }
                }
                None => {}
            }
        });
    ui.separator();
    ui.label(RichText::new("3D view").strong());
    let o = &mut view.scene_options;
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut o.opposite, "opposite corner");
        ui.checkbox(&mut o.instant_centres, "instant & roll centres");
        ui.checkbox(&mut o.kingpin, "kingpin axis");
        ui.checkbox(&mut o.ground, "ground");
        ui.checkbox(&mut o.wheel, "wheel");
        ui.checkbox(&mut o.labels, "labels");
        ui.checkbox(&mut o.packaging, "packaging").on_hover_text(
            "the tubes at their outer diameters, the joints' housings, the keep-out volumes and \
             chassis-side planes; the parts of the design check's failing items red",
        );
    });
    ui.horizontal_wrapped(|ui| {
        legend(ui, scene::colors::LOWER, "lower arm");
        legend(ui, scene::colors::UPPER, "upper arm");
        legend(ui, scene::colors::TIE_ROD, "tie rod");
        legend(ui, scene::colors::UPRIGHT, "upright");
        legend(ui, scene::colors::KINGPIN, "kingpin axis");
        legend(ui, scene::colors::TYRE, "tyre");
        legend(ui, scene::colors::RIM, "rim inner radius");
        if let Some(r) = doc.model.analyser.ride_model() {
            if r.linkage.has_rocker() {
                legend(ui, scene::colors::ROD, "push/pullrod");
                legend(ui, scene::colors::ROCKER, "rocker");
            }
            if r.linkage.has_spring() {
                legend(ui, scene::colors::DAMPER, "spring-damper");
            }
            if r.linkage.has_bar() {
                legend(ui, scene::colors::BAR, "anti-roll bar");
            }
        }
        if view.scene_options.instant_centres {
            legend(ui, scene::colors::IC, "instant centres");
            legend(ui, scene::colors::RC, "roll centre");
        }
    });
    if let Some(Ok(c)) = computed.current() {
        let ch = &c.position.characteristics;
        let mut readout = format!(
            "wheel-centre travel {:.2} mm · LCA3 travel {:.2} mm",
            ch.wheel_centre_travel, ch.lca3_travel
        );
        if doc.model.susp.analysis.mode == Mode::Roll {
            readout.push_str(&format!(" · roll {:.2}°", c.derived.roll_angle));
        }
        ui.label(RichText::new(readout).small());
    }
}

fn legend(ui: &mut Ui, color: Color32, text: &str) {
    ui.label(RichText::new("■").color(color));
    ui.label(RichText::new(text).small());
}
