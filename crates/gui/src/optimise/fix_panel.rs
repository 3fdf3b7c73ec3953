//! The Fix tab of the results panel: Fix, the move per coordinate, each violated limit before
//! and after, the single moves that would fix it alone, Apply and Save.

use super::fix::FixResult;
use super::what_moves::moves_text;
use super::{OptimiseState, term_name};
use crate::chrome::Chrome;
use crate::workspace::Workspace;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::display;
use hardpoint_guidance::fix::FixStatus;
use hardpoint_kinematics::Hardpoint;
use hardpoint_optim::Term;

const RED: Color32 = Color32::from_rgb(255, 110, 100);
const AMBER: Color32 = Color32::from_rgb(255, 200, 90);
const GREEN: Color32 = Color32::from_rgb(120, 210, 120);

impl OptimiseState {
    /// Draws the Fix tab; Apply writes the fixed design into `workspace`'s document.
    pub(super) fn fix_panel(
        &mut self,
        ui: &mut Ui,
        workspace: &mut Workspace,
        chrome: &mut Chrome,
    ) {
        ui.horizontal(|ui| {
            let busy = self.fix.is_busy();
            if ui
                .add_enabled(
                    !busy && self.problem.is_some(),
                    egui::Button::new(RichText::new("▶ Fix").strong()),
                )
                .on_hover_text(
                    "the smallest move of the free coordinates (within the bounds) that brings \
                     the violated limits of the start design into range and keeps the met ones met",
                )
                .clicked()
            {
                self.start_fix(ui.ctx());
            }
            if busy {
                ui.spinner();
                ui.label("fixing…");
            }
        });
        if let Some(f) = self.fix.failure() {
            ui.colored_label(RED, f);
        }
        let Some(result) = self.fix.result() else {
            ui.label(
                RichText::new(
                    "Fix finds the least change of the start design that meets every limit.",
                )
                .weak(),
            );
            return;
        };
        let r = match result {
            Ok(r) => r,
            Err(e) => {
                ui.colored_label(RED, format!("✖ cannot fix: {e}"));
                return;
            }
        };
        if self.problem.as_ref() != Some(&r.problem) {
            ui.colored_label(AMBER, "⚠ the problem has changed since this fix");
        }
        // A click on a violated limit's term shows what moves it under the terms table.
        if let Some(term) = summary(ui, r)
            && let Some(k) = self
                .problem
                .as_ref()
                .and_then(|p| p.terms.iter().position(|t| *t == term))
        {
            self.selected_term = k;
        }
        let mut apply = false;
        let mut save = false;
        ui.horizontal(|ui| {
            apply = ui
                .add_enabled(
                    r.fix.status != FixStatus::AlreadyFeasible,
                    egui::Button::new("Apply fix"),
                )
                .on_hover_text(
                    "write the fixed design into the editor and make it the problem's start \
                     (the current design becomes the baseline)",
                )
                .clicked();
            save = ui
                .button("Save fixed TOML")
                .on_hover_text(
                    "write the fixed design as a suspension file: EXPORT-PATH-fixed.toml",
                )
                .clicked();
            ui.add(egui::TextEdit::singleline(&mut self.export_path).desired_width(180.0))
                .accessible_name("fix export path");
        });
        if apply {
            self.apply_fix(workspace, chrome);
        }
        if save {
            self.save_fix(chrome);
        }
    }
}

/// The fix's headline, move, terms and single moves; the term whose name was clicked.
fn summary(ui: &mut Ui, r: &FixResult) -> Option<Term> {
    let f = &r.fix;
    let mut clicked = None;
    let (headline, color) = match f.status {
        FixStatus::AlreadyFeasible => (
            "✔ the start design meets every limit: nothing to fix".to_string(),
            GREEN,
        ),
        FixStatus::Fixed => (
            format!(
                "✔ fixed in {} steps: every limit met with a move of {} mm (its length)",
                f.steps,
                display::fixed(f.norm, 4)
            ),
            GREEN,
        ),
        FixStatus::LeastViolating => (
            format!(
                "✖ no move within the bounds meets every limit: the least-violating change, {} mm, {} steps",
                display::fixed(f.norm, 4),
                f.steps
            ),
            AMBER,
        ),
    };
    ui.colored_label(color, headline);
    ui.label(format!(
        "largest violation {} before, {} after",
        display::fixed(f.violation_before, 6),
        display::fixed(f.violation, 6)
    ));
    egui::ScrollArea::vertical()
        .id_salt("fix-scroll")
        .max_height(ui.available_height() - 40.0)
        .show(ui, |ui| {
            if !r.moves.is_empty() {
                ui.label(
                    RichText::new(format!(
                        "Move (mm, the {} frame)",
                        r.problem.suspension.frame.name()
                    ))
                    .strong(),
                );
                moves_grid(ui, &r.moves);
            }
            let violated = r
                .limits
                .iter()
                .filter(|l| l.missed_before || l.missed_after)
                .count();
            ui.label(RichText::new("Violated limits before and after").strong());
            egui::Grid::new("fix-terms")
                .striped(true)
                .num_columns(6)
                .show(ui, |ui| {
                    for h in ["term", "before", "after", "min", "max", ""] {
                        ui.label(RichText::new(h).strong().small());
                    }
                    ui.end_row();
                    let limit = |v: Option<f64>| v.map_or("—".into(), |x| display::fixed(x, 4));
                    let cell = |v: f64, missed: bool| {
                        let text = RichText::new(display::fixed(v, 4)).monospace();
                        if missed { text.color(RED) } else { text }
                    };
                    for row in r
                        .limits
                        .iter()
                        .filter(|l| l.missed_before || l.missed_after)
                    {
                        if ui
                            .selectable_label(
                                false,
                                term_name(&row.term, r.problem.suspension.axle),
                            )
                            .on_hover_text("show what moves it, under the terms table")
                            .clicked()
                        {
                            clicked = Some(row.term.clone());
                        }
                        ui.label(cell(row.before, row.missed_before));
                        ui.label(cell(row.after, row.missed_after));
                        ui.label(RichText::new(limit(row.term.min)).monospace());
                        ui.label(RichText::new(limit(row.term.max)).monospace());
                        match (row.missed_before, row.missed_after) {
                            (true, false) => ui.colored_label(GREEN, "✔ fixed"),
                            (_, true) => ui.colored_label(RED, "✖ missed"),
                            _ => ui.label(""),
                        };
                        ui.end_row();
                    }
                });
            ui.label(
                RichText::new(format!(
                    "the other {} limits are met before and after",
                    r.limits.len() - violated
                ))
                .small()
                .weak(),
            );
            if f.status == FixStatus::AlreadyFeasible {
                return;
            }
            if r.single.is_empty() {
                ui.label("No single coordinate or pair fixes it alone.");
                return;
            }
            ui.label(RichText::new("Moves that fix it alone (smallest first)").strong());
            egui::Grid::new("fix-single").striped(true).show(ui, |ui| {
                for s in &r.single {
                    ui.label(RichText::new(moves_text(&s.moves)).monospace());
                    ui.end_row();
                }
            });
        });
    clicked
}

/// The moves per point, x, y and z in columns (a coordinate the fix does not move is blank).
fn moves_grid(ui: &mut Ui, moves: &[(String, f64)]) {
    egui::Grid::new("fix-moves")
        .striped(true)
        .num_columns(4)
        .spacing([14.0, 2.0])
        .show(ui, |ui| {
            for h in ["point", "x", "y", "z"] {
                ui.label(RichText::new(h).strong().small());
            }
            ui.end_row();
            for hp in Hardpoint::ALL {
                let of = |axis: usize| {
                    let label = format!("{hp}.{}", ["x", "y", "z"][axis]);
                    moves.iter().find(|(l, _)| *l == label).map(|(_, d)| *d)
                };
                if (0..3).all(|axis| of(axis).is_none()) {
                    continue;
                }
                ui.label(hp.name());
                for axis in 0..3 {
                    let text = of(axis).map_or(String::new(), |d| format!("{d:+.4}"));
                    ui.label(RichText::new(text).monospace());
                }
                ui.end_row();
            }
        });
}
