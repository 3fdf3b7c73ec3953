//! The Loads view's case editor: add a load case, edit the selected one's name, force, moment
//! and pose, remove it, or copy the FS defaults into the file when it has none.
//!
//! Every edit rewrites the draft's `[[load_case]]` entries ([`crate::load_cases`]) and is
//! checked like any edit of the draft; the tables recompute from the new model, and saving
//! writes the file atomically.

use crate::document::Document;
use crate::load_cases::{self, Component, Entry, FORCE_KEYS, MOMENT_KEYS};
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_loads::case::static_load;

const MUTED: Color32 = Color32::from_gray(160);
const ERROR: Color32 = Color32::from_rgb(255, 110, 100);

/// Draws the editor of `doc`'s load cases; `selected` is the case the view shows (a new case
/// is selected, a removed one's neighbour takes its place).
pub(crate) fn show(ui: &mut Ui, doc: &mut Document, selected: &mut usize) {
    let list = match load_cases::entries(&doc.draft) {
        Ok(list) => list,
        Err(e) => {
            ui.label(
                RichText::new(format!(
                    "✖ the case editor cannot show the file's load cases ({e}): fix the file"
                ))
                .color(ERROR),
            );
            return;
        }
    };
    let old = list.clone();
    let mut list = list;
    ui.horizontal(|ui| {
        if ui.button("➕ add a load case").clicked() {
            let cases = list.get_or_insert_with(Vec::new);
            let name = format!("case {}", cases.len() + 1);
            cases.push(load_cases::new_entry(&doc.draft, name));
            *selected = cases.len() - 1;
        }
        if list.is_none()
            && ui
                .button("copy the defaults into the file")
                .on_hover_text("the FS default cases become the file's [[load_case]] entries")
                .clicked()
        {
            list = Some(load_cases::defaults(&doc.draft));
        }
    });
    match &mut list {
        None => {
            ui.label(
                RichText::new(
                    "the file has no [[load_case]]: these are the FS defaults (a case added \
                     replaces them)",
                )
                .small()
                .color(MUTED),
            );
        }
        Some(cases) => {
            if let Some(e) = cases.get_mut(*selected) {
                let signs = doc.draft.signs().map(|s| s.0).ok();
                let weight = static_load(&doc.draft);
                let remove = edit(ui, e, &doc.draft.frame.to_string(), signs, weight);
                if remove {
                    cases.remove(*selected);
                    *selected = selected
                        .saturating_sub(1)
                        .min(cases.len().saturating_sub(1));
                }
            }
        }
    }
    if list != old {
        load_cases::set_entries(&mut doc.draft, list.as_deref().unwrap_or(&[]));
        doc.draft_changed();
        ui.ctx().request_repaint();
    }
}

/// The fields of one entry (`frame`: the file's frame's name; `signs`: its axis signs against
/// the corner frame, and `weight` the corner's static load in N, to convert a component when
/// its unit changes). Returns whether "remove" was clicked.
fn edit(
    ui: &mut Ui,
    e: &mut Entry,
    frame: &str,
    signs: Option<[f64; 3]>,
    weight: Option<f64>,
) -> bool {
    let mut remove = false;
    ui.label(
        RichText::new(format!(
            "force in N: file frame ({frame}); in g: of the corner's static load, corner frame \
             (x forward, y outboard, z up) · moment N·m, file frame · travel mm, or roll deg (roll-mode pose, + towards this wheel) · steer mm of rack"
        ))
        .small()
        .color(MUTED),
    );
    ui.horizontal(|ui| {
        ui.label("name");
        ui.add(egui::TextEdit::singleline(&mut e.name).desired_width(240.0))
            .accessible_name("case name");
    });
    egui::Grid::new("load-case-editor")
        .num_columns(4)
        .spacing([6.0, 3.0])
        .show(ui, |ui| {
            for (j, k) in FORCE_KEYS.iter().enumerate() {
                ui.label(*k);
                value(
                    ui,
                    &mut e.force[j].value,
                    if e.force[j].in_g { 0.05 } else { 10.0 },
                    &format!("case {k}"),
                );
                unit(ui, &mut e.force[j], k, signs.map(|s| s[j]), weight);
                ui.label(RichText::new(MOMENT_KEYS[j]).color(MUTED));
                value(
                    ui,
                    &mut e.moment[j],
                    1.0,
                    &format!("case {}", MOMENT_KEYS[j]),
                );
                ui.end_row();
            }
            // The pose by its travel, or (in roll mode) by the body's roll angle.
            let mut by_roll = e.roll.is_some();
            ui.horizontal(|ui| {
                ui.selectable_value(&mut by_roll, false, "travel");
                ui.selectable_value(&mut by_roll, true, "roll");
            });
            if by_roll != e.roll.is_some() {
                e.roll = by_roll.then_some(0.0);
                e.travel = 0.0;
            }
            match &mut e.roll {
                Some(roll) => value(ui, roll, 0.05, "case roll"),
                None => value(ui, &mut e.travel, 0.5, "case travel"),
            }
            ui.end_row();
            ui.label("steer");
            value(ui, &mut e.steer, 0.5, "case steer");
            ui.end_row();
        });
    if ui.button("🗑 remove this case").clicked() {
        remove = true;
    }
    remove
}

/// A number field named `name` (finite numbers only).
fn value(ui: &mut Ui, v: &mut f64, speed: f64, name: &str) {
    ui.add(
        egui::DragValue::new(v)
            .custom_parser(|t| t.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .speed(speed)
            .max_decimals(4),
    )
    .accessible_name(name);
}

/// A component's unit, N or g, as a button that switches it. The force stays the same when the
/// file frame's sign of the axis (`sign`) and the static load (`weight`, N) are known;
/// otherwise only the unit changes.
fn unit(ui: &mut Ui, c: &mut Component, key: &str, sign: Option<f64>, weight: Option<f64>) {
    let r = ui
        .button(if c.in_g { "g" } else { "N" })
        .on_hover_text("switch between N (file frame) and g (corner frame)")
        .accessible_name(format!("case {key} unit"));
    if r.clicked() {
        if let (Some(s), Some(w)) = (sign, weight) {
            c.value = if c.in_g {
                c.value * w * s
            } else {
                c.value * s / w
            };
        }
        c.in_g = !c.in_g;
    }
}
