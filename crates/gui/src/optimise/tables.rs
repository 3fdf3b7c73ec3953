//! The problem as editable tables: the terms (target, limits, significance, the weight the
//! library computes, width, flatness) with the selected term's bell and what moves it, and the
//! bounds of every coordinate with its free/fixed toggle.

use super::chart::bell_plot;
use super::what_moves::what_moves;
use super::{OptimiseState, term_name};
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::display;
use hardpoint_kinematics::Hardpoint;
use hardpoint_optim::Variable;

impl OptimiseState {
    /// Draws the problem's terms and bounds as editable tables.
    pub(super) fn problem_tables(&mut self, ui: &mut Ui) {
        let Some(p) = &mut self.problem else {
            return;
        };
        let errors = p.issues();
        for e in &errors {
            ui.colored_label(Color32::from_rgb(255, 200, 90), format!("⚠ {e}"));
        }
        ui.label(RichText::new("Terms (click one to plot its bell)").strong());
        let weights = p.weights();
        let axle = p.suspension.axle;
        let mut select = None;
        egui::Grid::new("terms-grid")
            .striped(true)
            .num_columns(9)
            .spacing([6.0, 2.0])
            .show(ui, |ui| {
                for h in [
                    "term",
                    "target",
                    "min",
                    "max",
                    "significance",
                    "weight",
                    "width",
                    "flatness",
                    "",
                ] {
                    ui.label(RichText::new(h).strong());
                }
                ui.end_row();
                for (k, t) in p.terms.iter_mut().enumerate() {
                    let label = term_name(t, axle);
                    if ui
                        .selectable_label(self.selected_term == k, &label)
                        .on_hover_text(t.label())
                        .clicked()
                    {
                        select = Some(k);
                    }
                    let name = t.label();
                    opt_value(ui, &mut t.target, &format!("{name} target"));
                    opt_value(ui, &mut t.min, &format!("{name} min"));
                    opt_value(ui, &mut t.max, &format!("{name} max"));
                    ui.add(
                        egui::DragValue::new(&mut t.significance)
                            .range(0.0..=1e6)
                            .speed(1.0),
                    )
                    .accessible_name(format!("{name} significance"));
                    ui.label(RichText::new(format!("{:.3}", weights[k])).monospace());
                    ui.add(
                        egui::DragValue::new(&mut t.width)
                            .range(1e-6..=1e6)
                            .speed(0.01),
                    )
                    .accessible_name(format!("{name} width"));
                    ui.add(
                        egui::DragValue::new(&mut t.flatness)
                            .range(1e-3..=100.0)
                            .speed(0.05),
                    )
                    .accessible_name(format!("{name} flatness"));
                    if t.significance == 0.0 {
                        ui.label(RichText::new("constraint only").small().weak());
                    } else {
                        ui.label("");
                    }
                    ui.end_row();
                }
            });
        if let Some(k) = select {
            self.selected_term = k;
        }
        if let Some(t) = p.terms.get(self.selected_term) {
            ui.add_space(6.0);
            bell_plot(ui, t);
            ui.add_space(6.0);
            what_moves(ui, &mut self.sensitivity, p, self.selected_term);
        }
        ui.add_space(8.0);
        ui.label(RichText::new("Bounds (mm, the suspension's frame)").strong());
        let start = p.suspension.hardpoints;
        let mut changed: Option<(Hardpoint, usize, bool)> = None;
        egui::Grid::new("bounds-grid")
            .striped(true)
            .num_columns(6)
            .spacing([8.0, 2.0])
            .show(ui, |ui| {
                for h in ["coordinate", "start", "free", "lower", "upper", ""] {
                    ui.label(RichText::new(h).strong());
                }
                ui.end_row();
                for hp in Hardpoint::ALL {
                    for axis in 0..3 {
                        let name = format!("{}.{}", hp.name(), ["x", "y", "z"][axis]);
                        ui.label(&name);
                        let s = start[hp][axis];
                        ui.label(RichText::new(display::fixed(s, 2)).monospace());
                        let k = p
                            .variables
                            .iter()
                            .position(|v| v.hardpoint == hp && v.axis == axis);
                        let mut free = k.is_some();
                        if ui
                            .checkbox(&mut free, "")
                            .accessible_name(format!("{name} free"))
                            .changed()
                        {
                            changed = Some((hp, axis, free));
                        }
                        if let Some(k) = k {
                            let v = &mut p.variables[k];
                            ui.add(egui::DragValue::new(&mut v.lower).speed(0.5))
                                .accessible_name(format!("{name} lower"));
                            ui.add(egui::DragValue::new(&mut v.upper).speed(0.5))
                                .accessible_name(format!("{name} upper"));
                            if s < v.lower || s > v.upper {
                                ui.label(
                                    RichText::new("start outside")
                                        .small()
                                        .color(Color32::from_rgb(255, 200, 90)),
                                );
                            } else {
                                ui.label("");
                            }
                        } else {
                            ui.label(RichText::new("fixed").weak());
                            ui.label("");
                            ui.label("");
                        }
                        ui.end_row();
                    }
                }
            });
        if let Some((hp, axis, free)) = changed {
            if free {
                let s = start[hp][axis];
                p.variables.push(Variable {
                    hardpoint: hp,
                    axis,
                    lower: s - 50.0,
                    upper: s + 50.0,
                });
                let order = |v: &Variable| {
                    (
                        Hardpoint::ALL.iter().position(|h| *h == v.hardpoint),
                        v.axis,
                    )
                };
                p.variables.sort_by_key(order);
            } else {
                p.variables
                    .retain(|v| !(v.hardpoint == hp && v.axis == axis));
            }
        }
    }
}

fn opt_value(ui: &mut Ui, v: &mut Option<f64>, name: &str) {
    ui.horizontal(|ui| {
        let mut on = v.is_some();
        if ui
            .checkbox(&mut on, "")
            .accessible_name(format!("{name} set"))
            .changed()
        {
            *v = if on { Some(0.0) } else { None };
        }
        if let Some(x) = v {
            ui.add(egui::DragValue::new(x).speed(0.01).max_decimals(4))
                .accessible_name(name.to_string());
        }
    });
}
