//! The application: its parts and the orchestration that draws them each frame and carries
//! out what the user asks for.
//!
//! * [`Workspace`] — the open document, the pinned baseline, the recent files;
//! * [`ViewState`] — what the user looks at and how (view, position, camera, choices);
//! * [`Computed`] — what the views show, solved and cached from the two above;
//! * [`Jobs`] — the background camber check and the optimisation;
//! * [`Chrome`] — messages, dialogs, closing, the title and the frame-time counter;
//! * [`CarView`] — the open car file, its motion and its solved position.

mod actions;
mod menu_bar;

use crate::analysis::{CamberCheck, Ranges};
use crate::car::CarView;
use crate::car::view::CarAction;
use crate::chrome::Chrome;
use crate::computed::Computed;
use crate::document::{Document, RecentFiles};
use crate::files::PendingAction;
use crate::jobs::Jobs;
use crate::panels::{characteristics, loads, motion_bar, packaging, scene_view, status_bar};
use crate::view_state::{AnalysisTab, View, ViewState};
use crate::workspace::Workspace;
use crate::{editor, plots};
use eframe::egui::{self, Ui};
use std::time::Instant;

/// The app. [`HardpointApp::show`] draws it into any [`egui::Ui`] (eframe's window, or
/// egui_kittest's headless harness in tests and `--screenshot`).
pub struct HardpointApp {
    workspace: Workspace,
    view_state: ViewState,
    computed: Computed,
    jobs: Jobs,
    chrome: Chrome,
    car: CarView,
}

impl HardpointApp {
    /// An app showing `doc`, with the recent-files list `recent`.
    pub fn new(doc: Document, recent: RecentFiles) -> Self {
        HardpointApp {
            view_state: ViewState::new(doc.model.side),
            workspace: Workspace::new(doc, recent),
            computed: Computed::default(),
            jobs: Jobs::default(),
            chrome: Chrome::default(),
            car: CarView::default(),
        }
    }

    /// The example, with an in-memory recent list (tests, screenshots).
    pub fn example() -> Self {
        HardpointApp::new(Document::example(), RecentFiles::default())
    }

    /// The open document, the baseline and the recent files.
    pub fn workspace(&self) -> &Workspace {
        &self.workspace
    }

    /// The workspace, to remember a recent file.
    pub fn workspace_mut(&mut self) -> &mut Workspace {
        &mut self.workspace
    }

    /// What the user looks at and how.
    pub fn view_state(&self) -> &ViewState {
        &self.view_state
    }

    /// The view state, to choose the view, the position or what is drawn.
    pub fn view_state_mut(&mut self) -> &mut ViewState {
        &mut self.view_state
    }

    /// What the views showed last frame: the current pose, the 3D scene, the hovered point.
    pub fn computed(&self) -> &Computed {
        &self.computed
    }

    /// The background jobs.
    pub fn jobs(&self) -> &Jobs {
        &self.jobs
    }

    /// The background jobs, to change the optimisation's problem or settings.
    pub fn jobs_mut(&mut self) -> &mut Jobs {
        &mut self.jobs
    }

    /// Messages, dialogs, closing and the frame-time counter.
    pub fn chrome(&self) -> &Chrome {
        &self.chrome
    }

    /// The chrome, to show a message or change the frame-time counter.
    pub fn chrome_mut(&mut self) -> &mut Chrome {
        &mut self.chrome
    }

    /// The Car view: the open car, its motion and its solved position.
    pub fn car(&self) -> &CarView {
        &self.car
    }

    /// The Car view, to move the car.
    pub fn car_mut(&mut self) -> &mut CarView {
        &mut self.car
    }

    /// The ranges of the sliders and the curves.
    pub fn ranges(&self) -> Ranges {
        self.view_state.ranges(self.workspace.doc())
    }

    /// The roll+steer camber check for the current design, once it has been computed.
    pub fn camber_check(&self) -> Option<&CamberCheck> {
        self.jobs.camber_check(self.workspace.doc(), self.ranges())
    }

    /// Starts the optimisation of the Optimise view's problem in the background; with a
    /// problem that has issues or settings out of range, says why it cannot instead.
    pub fn start_optimisation(&mut self, ctx: &egui::Context) {
        self.jobs.optimise_mut().start(ctx, &mut self.chrome);
    }

    /// Draws the whole app into `ui`.
    pub fn show(&mut self, ui: &mut Ui) {
        let t0 = Instant::now();
        let ctx = ui.ctx().clone();
        self.jobs.poll(&ctx, &mut self.chrome);
        self.handle_close(&ctx);
        self.shortcuts(&ctx);
        self.view_state.animate(&ctx, self.ranges());
        self.chrome.update_title(&ctx, self.workspace.doc());

        // Solve the current position once per frame; everything below reads it.
        self.computed
            .solve_current(self.workspace.doc(), self.view_state.motion);

        egui::Panel::top("menu").show(ui, |ui| self.menu_bar(ui));
        let car = self
            .car
            .loaded()
            .filter(|_| self.view_state.view == View::Car);
        egui::Panel::bottom("status").show(ui, |ui| {
            status_bar::show(ui, &self.chrome, self.workspace.doc(), car)
        });
        // The Car view edits no corner: its corners open in the corner views.
        if self.view_state.view != View::Car {
            egui::Panel::left("editor")
                .resizable(true)
                .default_size(440.0)
                .min_size(300.0)
                .show(ui, |ui| {
                    editor::show(
                        ui,
                        self.workspace.doc_mut(),
                        &mut self.view_state.selected,
                        &mut self.chrome,
                    )
                });
        }
        // The Loads view draws each case at its own pose; the Car view has its own sliders.
        if !matches!(
            self.view_state.view,
            View::Optimise | View::Loads | View::Car
        ) {
            egui::Panel::bottom("motion").show(ui, |ui| {
                motion_bar::show(
                    ui,
                    &mut self.view_state,
                    self.workspace.doc(),
                    &mut self.computed,
                )
            });
        }
        match self.view_state.view {
            View::Analysis => {
                let tab = self.view_state.analysis_tab;
                if tab == AnalysisTab::Packaging || self.view_state.scene_options.packaging {
                    self.jobs.request_packaging(&ctx, self.workspace.doc());
                }
                let check = self.jobs.packaging_check(self.workspace.doc());
                egui::Panel::right("characteristics")
                    .resizable(true)
                    .default_size(470.0)
                    .min_size(330.0)
                    .show(ui, |ui| {
                        ui.horizontal(|ui| {
                            for (t, name) in [
                                (AnalysisTab::Characteristics, "Characteristics"),
                                (AnalysisTab::Packaging, "Packaging"),
                            ] {
                                if ui.selectable_label(tab == t, name).clicked() {
                                    self.view_state.set_analysis_tab(t);
                                }
                            }
                        });
                        match tab {
                            AnalysisTab::Characteristics => characteristics::show(
                                ui,
                                &self.workspace,
                                &mut self.view_state,
                                &mut self.computed,
                            ),
                            AnalysisTab::Packaging => packaging::show(
                                ui,
                                self.workspace.doc(),
                                &mut self.view_state,
                                &mut self.computed,
                                check,
                                self.jobs.packaging_failure(),
                            ),
                        }
                    });
                let report = check.and_then(|(r, _)| r.as_ref().ok());
                egui::CentralPanel::default().show(ui, |ui| {
                    scene_view::show(
                        ui,
                        self.workspace.doc(),
                        &mut self.view_state,
                        &mut self.computed,
                        report,
                    )
                });
            }
            View::Curves => {
                let ranges = self.ranges();
                self.jobs
                    .request_camber_check(&ctx, self.workspace.doc(), ranges);
                let camber = self.jobs.camber_check(self.workspace.doc(), ranges);
                egui::CentralPanel::default().show(ui, |ui| {
                    plots::show(
                        ui,
                        &mut self.workspace,
                        &mut self.view_state,
                        &mut self.computed,
                        camber,
                        &mut self.chrome,
                    )
                });
            }
            View::Optimise => {
                egui::CentralPanel::default().show(ui, |ui| {
                    self.jobs
                        .optimise_mut()
                        .show(ui, &mut self.workspace, &mut self.chrome)
                });
            }
            View::Loads => {
                egui::Panel::right("load-cases")
                    .resizable(true)
                    .default_size(470.0)
                    .min_size(330.0)
                    .show(ui, |ui| {
                        loads::show_cases(
                            ui,
                            self.workspace.doc_mut(),
                            &mut self.view_state,
                            &mut self.computed,
                        )
                    });
                egui::CentralPanel::default().show(ui, |ui| {
                    loads::show_scene(
                        ui,
                        self.workspace.doc(),
                        &mut self.view_state,
                        &mut self.computed,
                    )
                });
            }
            View::Car => match crate::car::view::show(ui, &mut self.car) {
                Some(CarAction::Open) => self.request(PendingAction::OpenDialog),
                Some(CarAction::Edit(path)) => self.edit_corner(path),
                None => {}
            },
        }
        self.dialogs(&ctx);
        if self.chrome.take_quit_request() {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        self.chrome
            .stats_mut()
            .record(t0.elapsed().as_secs_f64() * 1e3);
    }

    fn handle_close(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.viewport().close_requested())
            && !self.chrome.is_closing()
            && self.workspace.doc().is_dirty()
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.request(PendingAction::Quit);
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        use egui::{Key, KeyboardShortcut, Modifiers};
        let open = KeyboardShortcut::new(Modifiers::COMMAND, Key::O);
        let save = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
        let save_as = KeyboardShortcut::new(Modifiers::COMMAND | Modifiers::SHIFT, Key::S);
        if ctx.input_mut(|i| i.consume_shortcut(&save_as)) {
            self.save_as_dialog(None);
        } else if ctx.input_mut(|i| i.consume_shortcut(&save)) {
            self.save(None);
        } else if ctx.input_mut(|i| i.consume_shortcut(&open)) {
            self.request(PendingAction::OpenDialog);
        }
    }
}

impl eframe::App for HardpointApp {
    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        self.chrome.stats_mut().cpu_ms = frame.info().cpu_usage.map(|s| f64::from(s) * 1e3);
        self.show(ui);
    }
}
