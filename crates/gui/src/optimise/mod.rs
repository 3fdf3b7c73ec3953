//! The Optimise view: the problem as editable tables (bounds, terms with their bell curves),
//! the multi-start optimiser of [`hardpoint_optim`] on a background [`Worker`] with live
//! progress and a Stop button, a sortable results table, a preview of the selected design,
//! "Apply" into the editor and export as CSV / JSON / best TOML.
//!
//! This module holds the view's state, its settings and the problem it edits; the other
//! parts are:
//! * `worker` — the optimisation on the background [`Worker`]: start, stop, collect;
//! * `export` — the result as CSV, JSON and the best design's TOML;
//! * `view` — the page and its run bar (backend, budget, Run / Stop, progress);
//! * `tables` — the problem's terms and bounds as editable tables;
//! * `results` — the results table (with the packaging margins of a problem that has a
//!   `[packaging]` section), what an infeasible result misses, Apply, Export and the design
//!   check of the selected run;
//! * `preview` — the selected design's characteristics, curves and 3D view;
//! * `chart` — the best objective over time and a term's bell;
//! * [`sensitivity`] and `what_moves` — "What moves this?" under the selected term's bell;
//! * [`fix`] and `fix_panel` — the Fix tab: the least-change fix of the start design;
//! * [`tolerance`] and `tolerance_panel` — the Tolerance tab: the Monte Carlo's histograms.
//!
//! The guidance ([`hardpoint_guidance`]) works on the problem's start design, its free
//! coordinates and bounds, on background workers like the optimiser.

mod chart;
mod export;
pub mod fix;
mod fix_panel;
mod preview;
mod results;
pub mod sensitivity;
mod tables;
pub mod tolerance;
pub mod tolerance_panel;
mod view;
pub mod what_moves;
mod worker;

pub use chart::best_steps;
pub use results::infeasible_messages;

use crate::chrome::{Chrome, Level};
use crate::document::{Document, Model};
use crate::jobs::Worker;
use crate::scene::Scene;
use crate::view3d::Camera;
use crate::workspace::Workspace;
use hardpoint_characteristics::curves::Curve;
use hardpoint_characteristics::display;
use hardpoint_kinematics::{Axle, Suspension};
use hardpoint_optim::{
    Evaluation, MultiStart, Outcome, Problem, ProblemSpec, Registry, SettingError,
    SuspensionProblem, Term,
};
use hardpoint_packaging::{Check, Report};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::sync::mpsc::Receiver;

/// The bundled VulpesR problem with wide bounds (thesis §5.1.1).
pub const WIDE_TOML: &str = include_str!("../../../../examples/vulpes-r/wide.toml");
/// The bundled VulpesR problem with narrow bounds.
pub const NARROW_TOML: &str = include_str!("../../../../examples/vulpes-r/narrow.toml");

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
    /// Each run's worst margin per enforced packaging check (deg or mm, ≥ 0 passes), as the
    /// optimiser's constraints see them ([`SuspensionProblem::packaging_margins_of`]; same
    /// order as `outcome.runs`): `None` for a problem without a `[packaging]` section or a
    /// design that cannot be checked.
    pub packaging: Vec<Option<Vec<(Check, f64)>>>,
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

/// What the results panel on the right shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tab {
    /// The optimiser's results.
    Results,
    /// The least-change fix of the start design.
    Fix,
    /// The tolerance study of the start design.
    Tolerance,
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
    /// What the results panel shows.
    pub tab: Tab,
    /// "What moves this?" of the selected term.
    pub sensitivity: sensitivity::Sensitivity,
    /// The least-change fix.
    pub fix: fix::FixJob,
    /// The tolerance study and its settings.
    pub tolerance: tolerance::ToleranceJob,
    /// The design check of the previewed run (index into the runs), once asked for: every
    /// packaging item of `hardpoint check`, or the library's message why there is none.
    pub design_check: Option<(usize, Result<Report, String>)>,
    worker: Worker<u64, Finished>,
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
            tab: Tab::Results,
            sensitivity: sensitivity::Sensitivity::default(),
            fix: fix::FixJob::default(),
            tolerance: tolerance::ToleranceJob::default(),
            design_check: None,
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

    /// Whether a guidance computation (what moves a term, a fix, a tolerance study) is
    /// running.
    pub fn is_guiding(&self) -> bool {
        self.sensitivity.is_busy() || self.fix.is_busy() || self.tolerance.is_busy()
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

/// A term as the terms table names it, `mechanical trail reference` (the anti-features
/// named for `axle`).
pub fn term_name(t: &Term, axle: Axle) -> String {
    format!("{} {}", t.characteristic.label(axle), t.position)
}

/// A value of the run bar or the results table: four decimals by [`display::fixed`], `—`
/// when undefined or not finite.
fn fmt_opt(v: Option<f64>) -> String {
    v.filter(|v| v.is_finite())
        .map_or("—".into(), |v| display::fixed(v, 4))
}

impl OptimiseState {
    /// Loads a bundled problem (`wide` or `narrow`) with `doc`'s suspension as its own.
    pub(crate) fn load_bundled_problem(
        &mut self,
        which: &str,
        doc: &Document,
        chrome: &mut Chrome,
    ) {
        let text = if which == "narrow" {
            NARROW_TOML
        } else {
            WIDE_TOML
        };
        let file = format!("{which}.toml (bundled)");
        match problem_with_suspension(text, &file, which, &doc.model.susp) {
            Ok(p) => self.set_problem(p, file, chrome),
            Err(e) => self.load_error = Some(e),
        }
    }

    /// Loads a problem file (with the suspension it names).
    pub(crate) fn load_problem_file(
        &mut self,
        path: &Path,
        chrome: &mut Chrome,
    ) -> Result<(), String> {
        let p = Problem::load(path).map_err(|e| e.to_string())?;
        self.set_problem(p, path.display().to_string(), chrome);
        Ok(())
    }

    fn set_problem(&mut self, p: Problem, source: String, chrome: &mut Chrome) {
        chrome.message(
            Level::Info,
            format!(
                "problem {}: {} free coordinates, {} terms",
                p.name,
                p.variables.len(),
                p.terms.len()
            ),
        );
        for w in &p.warnings {
            chrome.message(Level::Warning, w.clone());
        }
        self.problem = Some(p);
        self.source = source;
        self.load_error = None;
        self.selected_term = 0;
    }

    /// Selects run `i` of the result (index into the runs) and previews its design.
    pub(crate) fn select_run(&mut self, i: usize, chrome: &mut Chrome) {
        let Some(f) = &self.finished else {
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
                if self.design_check.as_ref().is_some_and(|(j, _)| *j != i) {
                    self.design_check = None;
                }
                self.preview = Some((i, m));
                self.camera.needs_fit = true;
            }
            Err(e) => chrome.message(Level::Error, format!("the design does not assemble: {e}")),
        }
    }

    /// Runs the design check of the previewed design ([`crate::packaging::check`]: its
    /// suspension's `[packaging]` section or the library's defaults, over its grid).
    pub(crate) fn check_selected(&mut self) {
        if let Some((i, m)) = &self.preview {
            self.design_check = Some((*i, crate::packaging::check(m)));
        }
    }

    /// Writes the selected design's hardpoints into the workspace's editor (the document
    /// becomes modified) and pins the design it replaces as the baseline.
    pub(crate) fn apply_selected(&self, workspace: &mut Workspace, chrome: &mut Chrome) {
        let Some((i, m)) = &self.preview else {
            return;
        };
        let (i, susp) = (*i, m.susp.clone());
        workspace.pin_current(chrome);
        let doc = workspace.doc_mut();
        if susp.frame == doc.draft.frame {
            doc.draft.hardpoints = susp.hardpoints;
        } else {
            // Coordinates of another frame: take the problem's whole suspension.
            doc.draft = susp;
        }
        doc.draft_changed();
        chrome.message(
            Level::Info,
            format!("applied design #{i} to the editor; the previous design is the baseline"),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::fmt_opt;

    #[test]
    fn values_never_show_nan_or_a_signed_zero() {
        assert_eq!(fmt_opt(Some(-0.00001)), "0.0000");
        assert_eq!(fmt_opt(Some(-0.12345)), "-0.1235");
        assert_eq!(fmt_opt(Some(f64::NAN)), "—");
        assert_eq!(fmt_opt(None), "—");
    }
}
