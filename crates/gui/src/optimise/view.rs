//! The Optimise page: problem choice, the run bar (backend, time or starts, restore, threads,
//! seed, Run / Stop and live progress), the results, the fix or the tolerance study on the
//! right and the problem's tables in the middle.

use super::{OptimiseState, Tab, fmt_opt};
use crate::chrome::Chrome;
use crate::files::{Dialog, Purpose};
use crate::workspace::Workspace;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_optim::Registry;

impl OptimiseState {
    /// Draws the Optimise page: its problem starts from `workspace`'s document, Apply writes
    /// into it.
    pub(crate) fn show(&mut self, ui: &mut Ui, workspace: &mut Workspace, chrome: &mut Chrome) {
        if self.problem.is_none() && self.load_error.is_none() {
            self.load_bundled_problem("wide", workspace.doc(), chrome);
        }
        ui.horizontal(|ui| {
            ui.heading("Optimise");
            ui.separator();
            if ui.button("Open problem…").clicked() {
                chrome.open_dialog(Dialog::file(Purpose::Problem, self.source.clone(), None));
            }
            if ui
                .button("VulpesR wide")
                .on_hover_text("the bundled wide problem, with the current suspension")
                .clicked()
            {
                self.load_bundled_problem("wide", workspace.doc(), chrome);
            }
            if ui
                .button("VulpesR narrow")
                .on_hover_text("the bundled narrow problem, with the current suspension")
                .clicked()
            {
                self.load_bundled_problem("narrow", workspace.doc(), chrome);
            }
            ui.label(RichText::new(&self.source).small().weak());
        });
        if let Some(e) = &self.load_error {
            ui.colored_label(Color32::from_rgb(255, 110, 100), format!("✖ {e}"));
        }
        if self.problem.is_none() {
            return;
        }
        let stale = self
            .problem
            .as_ref()
            .is_some_and(|p| p.suspension != workspace.doc().model.susp);
        if stale {
            ui.horizontal(|ui| {
                ui.colored_label(
                    Color32::from_rgb(255, 200, 90),
                    "⚠ the problem starts from a suspension that differs from the editor's",
                );
                if ui.button("Use the editor's suspension").clicked()
                    && let Some(p) = &mut self.problem
                {
                    p.suspension = workspace.doc().model.susp.clone();
                }
            });
        }
        let ctx = ui.ctx().clone();
        if self.run_on_start {
            self.run_on_start = false;
            self.start(&ctx, chrome);
        }
        self.run_bar(ui, &ctx, chrome);
        egui::Panel::right("optimise-right")
            .resizable(true)
            .default_size(480.0)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    for (tab, name) in [
                        (Tab::Results, "Results"),
                        (Tab::Fix, "Fix"),
                        (Tab::Tolerance, "Tolerance"),
                    ] {
                        ui.selectable_value(&mut self.tab, tab, RichText::new(name).strong());
                    }
                });
                ui.separator();
                match self.tab {
                    Tab::Results => self.results_panel(ui, workspace, chrome),
                    Tab::Fix => self.fix_panel(ui, workspace, chrome),
                    Tab::Tolerance => self.tolerance_panel(ui),
                }
            });
        egui::CentralPanel::default().show(ui, |ui| {
            // Both ways: the terms table (nine columns) is wider than the panel on a laptop
            // screen, and its limits, weights and bell shapes must stay reachable.
            egui::ScrollArea::both()
                .id_salt("optimise-setup")
                .show(ui, |ui| self.problem_tables(ui));
        });
    }

    fn run_bar(&mut self, ui: &mut Ui, ctx: &egui::Context, chrome: &mut Chrome) {
        let running = self.is_running();
        // The fields before this frame's edits: Run is off while they are out of range.
        let settings = self.settings();
        ui.horizontal_wrapped(|ui| {
            let o = &mut *self;
            ui.label("Backend");
            egui::ComboBox::from_id_salt("backend")
                .selected_text(o.backend.clone())
                .show_ui(ui, |ui| {
                    for b in Registry::builtin().available() {
                        ui.selectable_value(&mut o.backend, b.clone(), b);
                    }
                })
                .response
                .accessible_name("backend");
            let mut fixed = o.max_starts.is_some();
            if ui
                .checkbox(&mut fixed, "fixed starts")
                .on_hover_text("a fixed number of starts (reproducible) instead of a time limit")
                .changed()
            {
                o.max_starts = if fixed { Some(8) } else { None };
            }
            // No ranges on these fields: a value out of range is shown with the rule it
            // breaks (below), as the command line would refuse it.
            if let Some(n) = &mut o.max_starts {
                ui.add(egui::DragValue::new(n)).accessible_name("starts");
            } else {
                ui.label("Time");
                ui.add(egui::DragValue::new(&mut o.time_s).speed(0.2).suffix(" s"))
                    .accessible_name("time");
            }
            ui.checkbox(&mut o.restore, "restore").on_hover_text(
                "runs that end infeasible get one more run that minimises their largest \
                 limit violation (off: the backend's own end points)",
            );
            ui.label("Threads");
            ui.add(egui::DragValue::new(&mut o.threads))
                .accessible_name("threads")
                .on_hover_text("0 = all cores");
            ui.label("Seed");
            ui.add(egui::DragValue::new(&mut o.seed))
                .accessible_name("seed");
            ui.separator();
            if running {
                if ui.button(RichText::new("■ Stop").strong()).clicked() {
                    self.stop();
                }
                ui.spinner();
            } else if ui
                .add_enabled(
                    settings.is_ok(),
                    egui::Button::new(RichText::new("▶ Run").strong()),
                )
                .clicked()
            {
                self.start(ctx, chrome);
            }
            if let Some(t) = self.ticks.last() {
                ui.label(format!(
                    "{} runs · {} feasible · best {} · least violation {:.3} · {:.1} s",
                    t.runs,
                    t.feasible,
                    fmt_opt(t.best_feasible),
                    t.least_violation,
                    t.elapsed_s
                ));
            } else if running {
                ui.label("starting…");
            }
        });
        if let Err(e) = self.settings() {
            ui.colored_label(Color32::from_rgb(255, 110, 100), format!("✖ {e}"));
        }
        if let Some(f) = self.worker.failure() {
            ui.colored_label(Color32::from_rgb(255, 110, 100), f);
        }
    }
}
