//! The Optimise view: the problem as editable tables (bounds, terms with their bell curves),
//! the multi-start optimiser of [`hardpoint_optim`] on a background [`Worker`] with live
//! progress and a Stop button, a sortable results table, a preview of the selected design,
//! "Apply" into the editor and export as CSV / JSON / best TOML.

use crate::analysis::{self, Motion};
use crate::app::{HardpointApp, Level};
use crate::document::Model;
use crate::jobs::Worker;
use crate::scene::{self, Scene, SceneOptions};
use crate::view3d::{self, Camera, Preset};
use eframe::egui::{self, Color32, RichText, Ui};
use egui_plot::{Line, Plot, PlotPoints};
use hardpoint_characteristics::Characteristic;
use hardpoint_characteristics::curves::{Curve, Key};
use hardpoint_kinematics::{Hardpoint, Suspension};
use hardpoint_optim::{
    Evaluation, MultiStart, Outcome, Problem, ProblemSpec, Registry, SettingError,
    SuspensionProblem, Term, Variable, bell, multistart, report,
};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, channel};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The bundled VulpesR problem with wide bounds (thesis §5.1.1).
pub const WIDE_TOML: &str = include_str!("../../../examples/vulpes-r/wide.toml");
/// The bundled VulpesR problem with narrow bounds.
pub const NARROW_TOML: &str = include_str!("../../../examples/vulpes-r/narrow.toml");

/// Live progress of a run, sent after every finished start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tick {
    /// Seconds since the start.
    pub elapsed_s: f64,
    /// Finished starts.
    pub runs: usize,
    /// Feasible ones.
    pub feasible: usize,
    /// Best feasible objective so far.
    pub best_feasible: Option<f64>,
    /// Least violation so far.
    pub least_violation: f64,
}

/// A finished optimisation.
#[derive(Clone, Debug)]
pub struct Finished {
    /// The problem it solved.
    pub problem: Problem,
    /// The backend's name.
    pub backend: String,
    /// The runs (sorted feasible first, by objective).
    pub outcome: Outcome,
    /// The full evaluation of each run's design (same order as `outcome.runs`).
    pub evaluations: Vec<Evaluation>,
    /// Why it could not run, if it could not.
    pub error: Option<String>,
}

/// Column the results table is sorted by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SortBy {
    /// Feasible first, by objective (the optimiser's order).
    Objective,
    /// Feasible first, then by objective.
    Feasible,
    /// By largest limit violation.
    Violation,
}

/// State of the Optimise view.
pub struct OptimiseState {
    /// The problem being edited (its suspension is the document's when loaded).
    pub problem: Option<Problem>,
    /// Where it came from (shown).
    pub source: String,
    /// Why loading failed.
    pub load_error: Option<String>,
    /// Backend name.
    pub backend: String,
    /// Time limit (s), unless `max_starts` is set.
    pub time_s: f64,
    /// Worker threads of the multi-start (0 = all cores).
    pub threads: usize,
    /// Seed of the start points.
    pub seed: u64,
    /// Fixed number of starts instead of a time limit (deterministic).
    pub max_starts: Option<usize>,
    /// Evaluations per local run (`None`: the backend's default).
    pub max_evals: Option<usize>,
    /// Least-violation restoration of runs that end infeasible (`MultiStart::restore`; off:
    /// the backend's own end points, `--no-restore` of the command line).
    pub restore: bool,
    /// The term whose bell curve is plotted.
    pub selected_term: usize,
    /// Progress of the running (or last) optimisation.
    pub ticks: Vec<Tick>,
    /// The last result.
    pub finished: Option<Finished>,
    /// Sort order of the results table.
    pub sort: SortBy,
    /// Descending order.
    pub descending: bool,
    /// Selected run (index into `finished.outcome.runs`) and its model.
    pub preview: Option<(usize, Model)>,
    /// Export folder/prefix.
    pub export_path: String,
    /// Start the optimiser as soon as a problem is loaded (`--optimise`).
    pub run_on_start: bool,
    pub(crate) worker: Worker<u64, Finished>,
    runs_started: u64,
    stop: Arc<AtomicBool>,
    progress: Option<Receiver<Tick>>,
    camera: Camera,
    scene: Scene,
    curves: Option<((usize, u64, u64), [Curve; 2])>,
}

impl Default for OptimiseState {
    fn default() -> Self {
        let available = Registry::builtin().available();
        let backend = if available.iter().any(|b| b == "slsqp-rs") {
            "slsqp-rs".to_string()
        } else {
            available.first().cloned().unwrap_or_default()
        };
        OptimiseState {
            problem: None,
            source: String::new(),
            load_error: None,
            backend,
            time_s: 5.0,
            threads: 0,
            seed: 1,
            max_starts: None,
            max_evals: None,
            restore: true,
            selected_term: 0,
            ticks: vec![],
            finished: None,
            sort: SortBy::Objective,
            descending: false,
            preview: None,
            export_path: std::env::temp_dir()
                .join("hardpoint-optimise")
                .display()
                .to_string(),
            run_on_start: false,
            worker: Worker::default(),
            runs_started: 0,
            stop: Arc::new(AtomicBool::new(false)),
            progress: None,
            camera: Camera::default(),
            scene: Scene::default(),
            curves: None,
        }
    }
}

impl OptimiseState {
    /// Whether an optimisation is running.
    pub fn is_running(&self) -> bool {
        self.worker.is_busy()
    }

    /// The multi-start settings of the run bar, by the rule of the command line
    /// ([`MultiStart::time_limit_secs`], [`MultiStart::check`]): a fixed number of starts runs
    /// without a time limit.
    pub fn settings(&self) -> Result<MultiStart, SettingError> {
        let time_limit = match self.max_starts {
            Some(_) => None,
            None => Some(MultiStart::time_limit_secs(self.time_s)?),
        };
        let cfg = MultiStart {
            seed: self.seed,
            threads: self.threads,
            max_starts: self.max_starts,
            time_limit,
            target: None,
            max_evals: self.max_evals,
            restore: self.restore,
        };
        cfg.check()?;
        Ok(cfg)
    }

    /// Row order of the results table (indices into the runs).
    pub fn order(&self) -> Vec<usize> {
        let Some(f) = &self.finished else {
            return vec![];
        };
        let runs = &f.outcome.runs;
        let mut idx: Vec<usize> = (0..runs.len()).collect();
        match self.sort {
            SortBy::Objective => {}
            SortBy::Feasible => idx.sort_by(|&a, &b| {
                runs[b]
                    .feasible
                    .cmp(&runs[a].feasible)
                    .then(runs[a].result.f.total_cmp(&runs[b].result.f))
            }),
            SortBy::Violation => idx.sort_by(|&a, &b| {
                runs[a]
                    .max_violation
                    .total_cmp(&runs[b].max_violation)
                    .then(runs[a].result.f.total_cmp(&runs[b].result.f))
            }),
        }
        if self.descending {
            idx.reverse();
        }
        idx
    }
}

/// Parses a problem text with `susp` (the current document) as its suspension, whatever
/// suspension file the text names.
pub fn problem_with_suspension(
    text: &str,
    file: &str,
    name: &str,
    susp: &Suspension,
) -> Result<Problem, String> {
    let spec = ProblemSpec::parse(text, file).map_err(|e| e.to_string())?;
    let path = spec.suspension.clone();
    Ok(spec.resolve(name, path, susp.clone()))
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map_or("—".into(), |v| format!("{v:.4}"))
}

/// "no design meets camber up [−1.0, −0.9]; closest: −1.12" for each limit the least
/// violating design misses.
pub fn infeasible_messages(sp: &SuspensionProblem, x: &[f64]) -> Vec<String> {
    sp.missed_limits(x)
        .into_iter()
        .map(|(t, v, _)| {
            format!(
                "no design meets {} [{}, {}]; closest: {v:.3}",
                t.label(),
                t.min.map_or("−∞".into(), |m| format!("{m}")),
                t.max.map_or("∞".into(), |m| format!("{m}")),
            )
        })
        .collect()
}

impl HardpointApp {
    /// Loads a bundled problem (`wide` or `narrow`) with the current document as its suspension.
    pub fn load_bundled_problem(&mut self, which: &str) {
        let text = if which == "narrow" {
            NARROW_TOML
        } else {
            WIDE_TOML
        };
        let file = format!("{which}.toml (bundled)");
        match problem_with_suspension(text, &file, which, &self.doc.model.susp) {
            Ok(p) => self.set_problem(p, file),
            Err(e) => self.optim.load_error = Some(e),
        }
    }

    /// Loads a problem file (with the suspension it names).
    pub fn load_problem_file(&mut self, path: &Path) -> Result<(), String> {
        let p = Problem::load(path).map_err(|e| e.to_string())?;
        self.set_problem(p, path.display().to_string());
        Ok(())
    }

    fn set_problem(&mut self, p: Problem, source: String) {
        self.message(
            Level::Info,
            format!(
                "problem {}: {} free coordinates, {} terms",
                p.name,
                p.variables.len(),
                p.terms.len()
            ),
        );
        for w in &p.warnings {
            self.message(Level::Warning, w.clone());
        }
        let o = &mut self.optim;
        o.problem = Some(p);
        o.source = source;
        o.load_error = None;
        o.selected_term = 0;
    }

    /// Starts the optimisation of the current problem in the background; with a problem
    /// that has issues or settings out of range, says why it cannot instead.
    pub fn start_optimisation(&mut self, ctx: &egui::Context) {
        let Some(problem) = self.optim.problem.clone() else {
            return;
        };
        let errors = problem.issues();
        if let Some(e) = errors.first() {
            self.message(Level::Error, format!("cannot optimise: {e}"));
            return;
        }
        let cfg = match self.optim.settings() {
            Ok(cfg) => cfg,
            Err(e) => {
                self.message(Level::Error, format!("cannot optimise: {e}"));
                return;
            }
        };
        let o = &mut self.optim;
        o.runs_started += 1;
        o.ticks.clear();
        o.preview = None;
        o.stop = Arc::new(AtomicBool::new(false));
        let stop = o.stop.clone();
        let (tx, rx) = channel();
        o.progress = Some(rx);
        let backend = o.backend.clone();
        let repaint = ctx.clone();
        o.worker.request(o.runs_started, ctx, move |_cancel| {
            let fail = |e: String| Finished {
                problem: problem.clone(),
                backend: backend.clone(),
                outcome: Outcome {
                    runs: vec![],
                    elapsed_s: 0.0,
                    stop_reason: hardpoint_optim::StopReason::User,
                    evaluations: 0,
                    threads: 0,
                },
                evaluations: vec![],
                error: Some(e),
            };
            let sp = match SuspensionProblem::new(&problem) {
                Ok(sp) => sp,
                Err(e) => return fail(e.to_string()),
            };
            let opt = match Registry::builtin().create(&backend) {
                Ok(o) => o,
                Err(e) => return fail(e.to_string()),
            };
            let tx = Mutex::new(tx);
            let outcome = multistart(&sp, opt.as_ref(), &cfg, &stop, &|p, _run| {
                if let Ok(tx) = tx.lock() {
                    let _ = tx.send(Tick {
                        elapsed_s: p.elapsed_s,
                        runs: p.runs,
                        feasible: p.feasible,
                        best_feasible: p.best_feasible,
                        least_violation: p.least_violation,
                    });
                }
                repaint.request_repaint();
            });
            let evaluations = outcome
                .runs
                .iter()
                .map(|r| sp.evaluate_design(&r.result.x))
                .collect();
            Finished {
                problem: problem.clone(),
                backend: backend.clone(),
                outcome,
                evaluations,
                error: None,
            }
        });
    }

    /// Asks the running optimisation to stop (it keeps the runs finished so far).
    pub fn stop_optimisation(&mut self) {
        self.optim.stop.store(true, Ordering::Relaxed);
    }

    /// Selects run `i` of the result (index into the runs) and previews its design.
    pub fn select_run(&mut self, i: usize) {
        let Some(f) = &self.optim.finished else {
            return;
        };
        let Some(run) = f.outcome.runs.get(i) else {
            return;
        };
        let Ok(sp) = SuspensionProblem::new(&f.problem) else {
            return;
        };
        let susp = sp.suspension(&run.result.x);
        match Model::new(susp) {
            Ok(m) => {
                self.optim.preview = Some((i, m));
                self.optim.camera.needs_fit = true;
            }
            Err(e) => self.message(Level::Error, format!("the design does not assemble: {e}")),
        }
    }

    /// Writes the selected design's hardpoints into the editor (the document becomes
    /// modified) and pins the design it replaces as the baseline.
    pub fn apply_selected(&mut self) {
        let Some((i, m)) = &self.optim.preview else {
            return;
        };
        let (i, susp) = (*i, m.susp.clone());
        self.pin_baseline();
        if susp.frame == self.doc.draft.frame {
            self.doc.draft.hardpoints = susp.hardpoints;
        } else {
            // Coordinates of another frame: take the problem's whole suspension.
            self.doc.draft = susp;
        }
        self.doc.draft_changed();
        self.message(
            Level::Info,
            format!("applied design #{i} to the editor; the previous design is the baseline"),
        );
    }

    fn export(&mut self, what: &str) {
        let Some(f) = &self.optim.finished else {
            return;
        };
        let Ok(sp) = SuspensionProblem::new(&f.problem) else {
            return;
        };
        let base = PathBuf::from(self.optim.export_path.trim());
        let (path, bytes) = match what {
            "csv" => (
                base.with_extension("csv"),
                report::csv(&sp, &f.outcome, &f.backend).into_bytes(),
            ),
            "json" => (
                base.with_extension("json"),
                serde_json::to_string_pretty(&report::json(
                    &f.problem.name,
                    &sp,
                    &f.outcome,
                    &f.backend,
                    self.optim.seed,
                ))
                .unwrap_or_default()
                .into_bytes(),
            ),
            _ => {
                let Some(best) = f.outcome.best() else {
                    return;
                };
                let mut s = sp.suspension(&best.result.x);
                s.name = Some(format!(
                    "{} (optimised, {})",
                    s.name.clone().unwrap_or_default(),
                    f.problem.name
                ));
                (
                    PathBuf::from(format!("{}-best.toml", base.display())),
                    s.to_toml_string().into_bytes(),
                )
            }
        };
        if let Some(d) = path.parent()
            && !d.as_os_str().is_empty()
        {
            let _ = std::fs::create_dir_all(d);
        }
        match hardpoint_kinematics::write_atomic(&path, &bytes) {
            Ok(()) => self.message(Level::Info, format!("wrote {}", path.display())),
            Err(e) => self.message(
                Level::Error,
                format!("cannot write {}: {e}", path.display()),
            ),
        }
    }

    /// Collects progress and results of the background optimisation. Call once a frame.
    pub(crate) fn poll_optimisation(&mut self, ctx: &egui::Context) {
        if let Some(rx) = &self.optim.progress {
            self.optim.ticks.extend(rx.try_iter());
        }
        let was = self.optim.worker.is_busy();
        self.optim.worker.poll(ctx);
        if was
            && !self.optim.worker.is_busy()
            && let Some((_, f)) = self.optim.worker.result()
        {
            let f = f.clone();
            if let Some(e) = &f.error {
                self.message(Level::Error, format!("optimisation failed: {e}"));
            } else {
                let feasible = f.outcome.runs.iter().filter(|r| r.feasible).count();
                self.message(
                    Level::Info,
                    format!(
                        "optimisation done: {} runs, {feasible} feasible, {:.1} s",
                        f.outcome.runs.len(),
                        f.outcome.elapsed_s
                    ),
                );
            }
            self.optim.finished = Some(f);
            self.optim.progress = None;
            if self
                .optim
                .finished
                .as_ref()
                .is_some_and(|f| !f.outcome.runs.is_empty())
            {
                self.select_run(0);
            }
        }
        if self.optim.worker.is_busy() {
            ctx.request_repaint_after(Duration::from_millis(100));
        }
    }

    pub(crate) fn optimise(&mut self, ui: &mut Ui) {
        if self.optim.problem.is_none() && self.optim.load_error.is_none() {
            self.load_bundled_problem("wide");
        }
        ui.horizontal(|ui| {
            ui.heading("Optimise");
            ui.separator();
            if ui.button("Open problem…").clicked() {
                self.dialog = Some(crate::files::Dialog::File {
                    purpose: crate::files::Purpose::Problem,
                    path: self.optim.source.clone(),
                    error: None,
                    then: None,
                    confirm_overwrite: false,
                });
            }
            if ui
                .button("VulpesR wide")
                .on_hover_text("the bundled wide problem, with the current suspension")
                .clicked()
            {
                self.load_bundled_problem("wide");
            }
            if ui
                .button("VulpesR narrow")
                .on_hover_text("the bundled narrow problem, with the current suspension")
                .clicked()
            {
                self.load_bundled_problem("narrow");
            }
            ui.label(RichText::new(&self.optim.source).small().weak());
        });
        if let Some(e) = &self.optim.load_error {
            ui.colored_label(Color32::from_rgb(255, 110, 100), format!("✖ {e}"));
        }
        if self.optim.problem.is_none() {
            return;
        }
        let stale = self
            .optim
            .problem
            .as_ref()
            .is_some_and(|p| p.suspension != self.doc.model.susp);
        if stale {
            ui.horizontal(|ui| {
                ui.colored_label(
                    Color32::from_rgb(255, 200, 90),
                    "⚠ the problem starts from a suspension that differs from the editor's",
                );
                if ui.button("Use the editor's suspension").clicked()
                    && let Some(p) = &mut self.optim.problem
                {
                    p.suspension = self.doc.model.susp.clone();
                }
            });
        }
        let ctx = ui.ctx().clone();
        if self.optim.run_on_start {
            self.optim.run_on_start = false;
            self.start_optimisation(&ctx);
        }
        self.run_bar(ui, &ctx);
        egui::Panel::right("optimise-right")
            .resizable(true)
            .default_size(480.0)
            .show(ui, |ui| self.results_panel(ui));
        egui::CentralPanel::default().show(ui, |ui| {
            // Both ways: the terms table (nine columns) is wider than the panel on a laptop
            // screen, and its limits, weights and bell shapes must stay reachable.
            egui::ScrollArea::both()
                .id_salt("optimise-setup")
                .show(ui, |ui| self.problem_tables(ui));
        });
    }

    fn run_bar(&mut self, ui: &mut Ui, ctx: &egui::Context) {
        let running = self.optim.is_running();
        // The fields before this frame's edits: Run is off while they are out of range.
        let settings = self.optim.settings();
        ui.horizontal_wrapped(|ui| {
            let o = &mut self.optim;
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
                    self.stop_optimisation();
                }
                ui.spinner();
            } else if ui
                .add_enabled(
                    settings.is_ok(),
                    egui::Button::new(RichText::new("▶ Run").strong()),
                )
                .clicked()
            {
                self.start_optimisation(ctx);
            }
            if let Some(t) = self.optim.ticks.last() {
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
        if let Err(e) = self.optim.settings() {
            ui.colored_label(Color32::from_rgb(255, 110, 100), format!("✖ {e}"));
        }
        if let Some(f) = self.optim.worker.failure() {
            ui.colored_label(Color32::from_rgb(255, 110, 100), f);
        }
    }

    fn problem_tables(&mut self, ui: &mut Ui) {
        let Some(p) = &mut self.optim.problem else {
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
                    let label = format!(
                        "{} {}",
                        Key::Characteristic(t.characteristic).label(axle),
                        t.position
                    );
                    if ui
                        .selectable_label(self.optim.selected_term == k, &label)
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
            self.optim.selected_term = k;
        }
        if let Some(t) = p.terms.get(self.optim.selected_term) {
            ui.add_space(6.0);
            bell_plot(ui, t);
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
                        ui.label(RichText::new(format!("{s:.2}")).monospace());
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

    fn results_panel(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Best feasible objective over time").strong());
        let pts = best_steps(&self.optim.ticks);
        let ymax = pts.iter().map(|p| p[1]).fold(0.0, f64::max);
        let xmax = pts.iter().map(|p| p[0]).fold(1.0, f64::max);
        Plot::new("best-over-time")
            .height(120.0)
            .include_x(0.0)
            .include_x(xmax)
            .include_y(0.0)
            .include_y(ymax * 1.05)
            .auto_bounds(egui::Vec2b::TRUE)
            .x_axis_label("s")
            .allow_scroll(false)
            .allow_zoom(false)
            .allow_drag(false)
            .show(ui, |pu| {
                if !pts.is_empty() {
                    pu.line(Line::new("best", PlotPoints::from(pts)).allow_band(false));
                }
            });
        let Some(f) = &self.optim.finished else {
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
        let order = self.optim.order();
        let mut click = None;
        let mut sort = None;
        let terms = f.problem.terms.clone();
        egui::ScrollArea::both()
            .id_salt("results-scroll")
            .max_height(260.0)
            .show(ui, |ui| {
                egui::Grid::new("results-grid")
                    .striped(true)
                    .num_columns(5 + terms.len())
                    .show(ui, |ui| {
                        ui.label(RichText::new("start").strong());
                        for (s, name) in [
                            (SortBy::Objective, "objective"),
                            (SortBy::Feasible, "feasible"),
                            (SortBy::Violation, "violation"),
                        ] {
                            let arrow = if self.optim.sort == s {
                                if self.optim.descending {
                                    " ⏷"
                                } else {
                                    " ⏶"
                                }
                            } else {
                                ""
                            };
                            if ui.button(format!("{name}{arrow}")).clicked() {
                                sort = Some(s);
                            }
                        }
                        for t in &terms {
                            ui.label(RichText::new(t.label()).strong().small());
                        }
                        ui.end_row();
                        for &i in &order {
                            let r = &runs[i];
                            let sel = self.optim.preview.as_ref().is_some_and(|(j, _)| *j == i);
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
                            for v in &f.evaluations[i].values {
                                ui.label(RichText::new(fmt_opt(*v)).monospace().small());
                            }
                            ui.end_row();
                        }
                    });
            });
        if let Some(s) = sort {
            if self.optim.sort == s {
                self.optim.descending = !self.optim.descending;
            } else {
                self.optim.sort = s;
                self.optim.descending = false;
            }
        }
        ui.horizontal(|ui| {
            if ui
                .add_enabled(self.optim.preview.is_some(), egui::Button::new("Apply"))
                .on_hover_text(
                    "write the selected design into the editor (the current design becomes the baseline)",
                )
                .clicked()
            {
                self.apply_selected();
            }
            ui.separator();
            ui.label("Export");
            ui.add(egui::TextEdit::singleline(&mut self.optim.export_path).desired_width(180.0))
                .accessible_name("export path");
            for (what, label) in [("csv", "CSV"), ("json", "JSON"), ("toml", "best TOML")] {
                if ui.button(label).clicked() {
                    self.export(what);
                }
            }
        });
        if let Some(i) = click {
            self.select_run(i);
        }
        self.preview(ui);
    }

    fn preview(&mut self, ui: &mut Ui) {
        let Some((i, model)) = &self.optim.preview else {
            return;
        };
        let start_no = self
            .optim
            .finished
            .as_ref()
            .and_then(|f| f.outcome.runs.get(*i))
            .map_or(*i, |r| r.start);
        let travel = model.susp.analysis.travel;
        let design = analysis::table(model, travel);
        let start = analysis::table(&self.doc.model, travel);
        ui.label(
            RichText::new(format!(
                "Design of start #{start_no} against the current design (grey)"
            ))
            .strong(),
        );
        egui::ScrollArea::vertical()
            .id_salt("preview-table")
            .max_height(150.0)
            .show(ui, |ui| {
                egui::Grid::new("preview-grid")
                    .striped(true)
                    .num_columns(7)
                    .show(ui, |ui| {
                        for h in ["", "down", "ref", "up", "now down", "now ref", "now up"] {
                            ui.label(RichText::new(h).strong().small());
                        }
                        ui.end_row();
                        for c in hardpoint_characteristics::Characteristic::thesis() {
                            let k = Key::Characteristic(*c);
                            ui.label(RichText::new(k.label(model.susp.axle)).small());
                            for col in &design {
                                ui.label(
                                    RichText::new(analysis::fmt_value(
                                        k,
                                        analysis::column_value(col, k),
                                    ))
                                    .monospace()
                                    .small()
                                    .color(scene::colors::SELECTED),
                                );
                            }
                            for col in &start {
                                ui.label(
                                    RichText::new(analysis::fmt_value(
                                        k,
                                        analysis::column_value(col, k),
                                    ))
                                    .monospace()
                                    .small()
                                    .weak(),
                                );
                            }
                            ui.end_row();
                        }
                    });
            });
        // Camber and toe against travel: the design and the editor's design.
        let key = (*i, self.doc.revision, self.optim.runs_started);
        if self.optim.curves.as_ref().is_none_or(|(k, _)| *k != key) {
            let ranges = analysis::Ranges {
                travel: model.susp.analysis.travel,
                steer: 20.0,
            };
            let sweep = |m: &Model| {
                analysis::sweep(
                    m,
                    analysis::XAxis::Travel,
                    Motion::default(),
                    ranges,
                    (false, false),
                )
            };
            self.optim.curves = Some((key, [sweep(model), sweep(&self.doc.model)]));
        }
        if let Some((_, [design, now])) = &self.optim.curves {
            let axle = model.susp.axle;
            ui.columns(2, |cols| {
                for (ui, c) in cols
                    .iter_mut()
                    .zip([Characteristic::Camber, Characteristic::Toe])
                {
                    let k = Key::Characteristic(c);
                    ui.label(
                        RichText::new(format!("{} ({}) against travel", k.label(axle), k.unit()))
                            .small(),
                    );
                    let pts = |cv: &Curve| -> Vec<[f64; 2]> {
                        cv.series(k).into_iter().map(|(x, y)| [x, y]).collect()
                    };
                    Plot::new(("preview-curve", k.key()))
                        .height(110.0)
                        .allow_scroll(false)
                        .allow_zoom(false)
                        .allow_drag(false)
                        .show(ui, |pu| {
                            pu.line(
                                Line::new("current", PlotPoints::from(pts(now)))
                                    .color(Color32::from_gray(150)),
                            );
                            pu.line(
                                Line::new("design", PlotPoints::from(pts(design)))
                                    .color(scene::colors::SELECTED),
                            );
                        });
                }
            });
        }
        if let Ok(cur) = analysis::current(model, Motion::default()) {
            let opts = SceneOptions {
                labels: false,
                ..SceneOptions::default()
            };
            self.optim.scene = scene::build(model, &cur, &opts);
        }
        if self.optim.camera.needs_fit {
            self.optim.camera.preset(Preset::Iso, model.side);
            self.optim.camera.needs_fit = true;
        }
        let frame = (model.susp.frame, model.signs, model.side);
        let o = &mut self.optim;
        view3d::show(ui, &mut o.camera, &o.scene, None, frame, None, false);
    }
}

/// The best feasible objective over time as a staircase, without repeated points (a
/// zero-length segment upsets the line tessellation).
pub fn best_steps(ticks: &[Tick]) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = vec![];
    for t in ticks {
        let Some(b) = t.best_feasible else { continue };
        match pts.last().copied() {
            None => pts.push([t.elapsed_s, b]),
            Some([_, prev]) if b < prev => {
                pts.push([t.elapsed_s, prev]);
                pts.push([t.elapsed_s, b]);
            }
            Some(_) => {}
        }
    }
    if let (Some(&[x, y]), Some(t)) = (pts.last(), ticks.last())
        && t.elapsed_s > x
    {
        pts.push([t.elapsed_s, y]);
    }
    pts.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-12);
    pts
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

/// The bell of a term (thesis Fig. 25) with its limits.
fn bell_plot(ui: &mut Ui, t: &Term) {
    let Some(target) = t.target else {
        ui.label(RichText::new(format!("{}: no target (constraint only)", t.label())).weak());
        return;
    };
    let span = (t.width.max(1e-6)).powf(1.0 / t.flatness.max(1e-3)) * 3.0;
    let lo = t.min.map_or(target - span, |m| m.min(target - span));
    let hi = t.max.map_or(target + span, |m| m.max(target + span));
    let pts: Vec<[f64; 2]> = (0..=200)
        .map(|i| {
            let x = lo + (hi - lo) * f64::from(i) / 200.0;
            [x, bell(x, target, t.width, t.flatness)]
        })
        .collect();
    // |x − t| written with the sign of t folded in: |x + 2.65|, not |x − -2.65|.
    let shift = if target < 0.0 {
        format!("+ {}", -target)
    } else {
        format!("− {target}")
    };
    ui.label(
        RichText::new(format!(
            "{}: exp(−|x {shift}|^{} / {})",
            t.label(),
            t.flatness,
            t.width
        ))
        .small(),
    );
    // As wide as the visible part of the panel from here (the terms table above may make the
    // scrolled content wider than the panel).
    let visible = (ui.clip_rect().right() - ui.cursor().left() - 8.0).max(160.0);
    Plot::new("bell-plot")
        .width(visible.min(ui.available_width()))
        .height(140.0)
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .include_y(0.0)
        .include_y(1.05)
        .show(ui, |pu| {
            pu.line(Line::new("bell", PlotPoints::from(pts)));
            for (m, name) in [(t.min, "min"), (t.max, "max")] {
                if let Some(m) = m {
                    pu.vline(
                        egui_plot::VLine::new(name, m).color(Color32::from_rgb(255, 110, 100)),
                    );
                }
            }
        });
}
