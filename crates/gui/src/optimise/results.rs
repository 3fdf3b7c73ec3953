//! The results panel: the best objective over time, the runs as a sortable table with each
//! term's value and each enforced packaging check's worst margin, the design check of the
//! selected run, what the least violating design misses when no run is feasible, Apply and
//! Export; the selected run's preview below.

use super::OptimiseState;
use super::SortBy;
use super::chart::best_over_time;
use super::fmt_opt;
use crate::chrome::Chrome;
use crate::packaging;
use crate::panels::packaging::item_table;
use crate::workspace::Workspace;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::display;
use hardpoint_optim::SuspensionProblem;

impl OptimiseState {
    /// The design check of the previewed run, if it was asked for.
    fn selected_check(&self) -> Option<&(usize, Result<hardpoint_packaging::Report, String>)> {
        let (i, _) = self.preview.as_ref()?;
        self.design_check.as_ref().filter(|(j, _)| j == i)
    }
}

/// "no design meets camber up [−1.0, −0.9]; closest: −1.12" for each limit the least
/// violating design misses.
pub fn infeasible_messages(sp: &SuspensionProblem, x: &[f64]) -> Vec<String> {
    sp.missed_limits(x)
        .into_iter()
        .map(|(t, v, _)| {
            format!(
                "no design meets {} [{}, {}]; closest: {}",
                t.label(),
                t.min.map_or("−∞".into(), |m| format!("{m}")),
                t.max.map_or("∞".into(), |m| format!("{m}")),
                display::fixed(v, 3),
            )
        })
        .collect()
}

impl OptimiseState {
    /// Draws the results; Apply writes the selected design into `workspace`'s document.
    pub(super) fn results_panel(
        &mut self,
        ui: &mut Ui,
        workspace: &mut Workspace,
        chrome: &mut Chrome,
    ) {
        best_over_time(ui, &self.ticks);
        let Some(f) = &self.finished else {
            ui.label(RichText::new("Run the optimiser to see results here.").weak());
            return;
        };
        if let Some(e) = &f.error {
            ui.colored_label(Color32::from_rgb(255, 110, 100), format!("✖ {e}"));
            return;
        }
        let Ok(sp) = SuspensionProblem::new(&f.problem) else {
            return;
        };
        let runs = &f.outcome.runs;
        if runs.is_empty() {
            ui.label("no run finished");
            return;
        }
        if !runs.iter().any(|r| r.feasible) {
            ui.colored_label(
                Color32::from_rgb(255, 200, 90),
                "⚠ no run is feasible; the least violating design misses:",
            );
            let msgs = infeasible_messages(&sp, &runs[0].result.x);
            if msgs.is_empty()
                && let Some(e) = &f.evaluations[0].failure
            {
                ui.label(format!("  it cannot be evaluated: {e}"));
            }
            for m in msgs {
                ui.colored_label(Color32::from_rgb(255, 200, 90), format!("  {m}"));
            }
        }
        let order = self.order();
        let mut click = None;
        let mut sort = None;
        let terms = f.problem.terms.clone();
        let checks = f
            .problem
            .packaging
            .as_ref()
            .map(|p| p.checks.clone())
            .unwrap_or_default();
        egui::ScrollArea::both()
            .id_salt("results-scroll")
            .max_height(260.0)
            .show(ui, |ui| {
                egui::Grid::new("results-grid")
                    .striped(true)
                    .num_columns(4 + terms.len() + checks.len())
                    .show(ui, |ui| {
                        ui.label(RichText::new("start").strong());
                        for (s, name) in [
                            (SortBy::Objective, "objective"),
                            (SortBy::Feasible, "feasible"),
                            (SortBy::Violation, "violation"),
                        ] {
                            let arrow = if self.sort == s {
                                if self.descending { " ⏷" } else { " ⏶" }
                            } else {
                                ""
                            };
                            if ui.button(format!("{name}{arrow}")).clicked() {
                                sort = Some(s);
                            }
                        }
                        for c in &checks {
                            ui.label(
                                RichText::new(format!("{} margin", c.key()))
                                    .strong()
                                    .small(),
                            )
                            .on_hover_text(format!(
                                "the design's worst packaging margin of the {} items over \
                                     the grid ({}, ≥ 0 passes)",
                                c.key(),
                                c.unit()
                            ));
                        }
                        for t in &terms {
                            ui.label(RichText::new(t.label()).strong().small());
                        }
                        ui.end_row();
                        for &i in &order {
                            let r = &runs[i];
                            let sel = self.preview.as_ref().is_some_and(|(j, _)| *j == i);
                            if ui
                                .selectable_label(sel, format!("#{}", r.start))
                                .on_hover_text("show this design")
                                .clicked()
                            {
                                click = Some(i);
                            }
                            ui.label(RichText::new(format!("{:.5}", r.result.f)).monospace());
                            ui.label(if r.feasible { "✔" } else { "✖" });
                            ui.label(RichText::new(format!("{:.3e}", r.max_violation)).monospace());
                            let margins = f.packaging.get(i).and_then(|m| m.as_ref());
                            for c in &checks {
                                let m = margins
                                    .and_then(|ms| ms.iter().find(|(k, _)| k == c))
                                    .map(|(_, m)| *m);
                                let text = m.map_or("—".into(), packaging::margin_text);
                                let mut t = RichText::new(text).monospace().small();
                                if m.is_none_or(|m| m < 0.0) {
                                    t = t.color(packaging::FAIL);
                                }
                                ui.label(t);
                            }
                            for v in &f.evaluations[i].values {
                                ui.label(RichText::new(fmt_opt(*v)).monospace().small());
                            }
                            ui.end_row();
                        }
                    });
            });
        if let Some(s) = sort {
            if self.sort == s {
                self.descending = !self.descending;
            } else {
                self.sort = s;
                self.descending = false;
            }
        }
        ui.horizontal(|ui| {
            if ui
                .add_enabled(self.preview.is_some(), egui::Button::new("Apply"))
                .on_hover_text(
                    "write the selected design into the editor (the current design becomes the baseline)",
                )
                .clicked()
            {
                self.apply_selected(workspace, chrome);
            }
            ui.separator();
            ui.label("Export");
            ui.add(egui::TextEdit::singleline(&mut self.export_path).desired_width(180.0))
                .accessible_name("export path");
            for (what, label) in [("csv", "CSV"), ("json", "JSON"), ("toml", "best TOML")] {
                if ui.button(label).clicked() {
                    self.export(what, chrome);
                }
            }
        });
        ui.horizontal(|ui| {
            if ui
                .add_enabled(self.preview.is_some(), egui::Button::new("Design check"))
                .on_hover_text(
                    "check the selected design's packaging over its grid (every item of \
                     hardpoint check: misalignment, rim and link clearances, keep-out, chassis side)",
                )
                .clicked()
            {
                self.check_selected();
            }
            if let Some((_, Ok(r))) = self.selected_check() {
                let failed = r.items.iter().filter(|i| !i.pass).count();
                let color = if failed > 0 {
                    packaging::FAIL
                } else {
                    packaging::PASS
                };
                ui.label(
                    RichText::new(format!("{} items, {failed} failing", r.items.len()))
                        .strong()
                        .color(color),
                );
            }
        });
        match self.selected_check() {
            Some((_, Ok(r))) => {
                egui::ScrollArea::vertical()
                    .id_salt("design-check-scroll")
                    .max_height(120.0)
                    .show(ui, |ui| item_table(ui, "design-check-grid", r, None));
            }
            Some((_, Err(e))) => {
                ui.colored_label(packaging::FAIL, format!("✖ no design check: {e}"));
            }
            None => {}
        }
        if let Some(i) = click {
            self.select_run(i, chrome);
        }
        self.preview_panel(ui, workspace.doc());
    }
}
