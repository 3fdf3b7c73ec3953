//! "Fix" on the current design: [`hardpoint_guidance::fix::fix`] — the least-change move of
//! the problem's free coordinates (every coordinate weighing 1, so the least change is the
//! shortest move) that brings its violated limits into range — and the single
//! coordinates and pairs that would do it alone ([`fix::alone`]), as `hardpoint fix` reports
//! them, on a background [`Worker`]; Apply writes the fixed design into the editor, Save writes
//! it as a suspension file.

use super::OptimiseState;
use super::sensitivity::{SingleMove, nonzero_moves};
use crate::chrome::{Chrome, Level};
use crate::jobs::Worker;
use crate::workspace::Workspace;
use eframe::egui;
use hardpoint_characteristics::display;
use hardpoint_guidance::Model;
use hardpoint_guidance::fix::{self, Fix, FixSettings, FixStatus};
use hardpoint_kinematics::Suspension;
use hardpoint_optim::{Problem, Term};
use std::path::PathBuf;

/// A finished fix of a problem's start design.
#[derive(Clone, Debug, PartialEq)]
pub struct FixResult {
    /// The problem it fixed.
    pub problem: Problem,
    /// The fix.
    pub fix: Fix,
    /// The move of each coordinate it changes (label, mm).
    pub moves: Vec<(String, f64)>,
    /// The problem's terms with limits, before and after.
    pub limits: Vec<LimitRow>,
    /// The single coordinates and pairs that fix it alone, the smallest move first (none when
    /// the start meets every limit).
    pub single: Vec<SingleMove>,
    /// The fixed design as a suspension, named as `hardpoint fix --best` names it.
    pub suspension: Suspension,
}

/// A term with limits before and after the fix.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitRow {
    /// The term.
    pub term: Term,
    /// Its value at the start design.
    pub before: f64,
    /// Its value at the fixed design.
    pub after: f64,
    /// Whether the start misses its limits (beyond the library's feasibility tolerance).
    pub missed_before: bool,
    /// Whether the fixed design misses them.
    pub missed_after: bool,
}

/// The least-change fix of `problem`'s start design.
pub fn fix_problem(problem: &Problem) -> Result<FixResult, String> {
    let err = |e: hardpoint_guidance::GuidanceError| e.to_string();
    let model = Model::of_problem(problem).map_err(err)?;
    let settings = FixSettings::default();
    let start = model.design();
    let f = fix::fix(&model, &start, &settings).map_err(err)?;
    let single = if f.status == FixStatus::AlreadyFeasible {
        Vec::new()
    } else {
        fix::alone(&model, &start, &settings)
            .map_err(err)?
            .into_iter()
            .map(|a| SingleMove {
                label: a.label,
                moves: nonzero_moves(&model, &a.fix.moved),
                value_after: None,
            })
            .collect()
    };
    let before = model.values(&start).map_err(err)?;
    let after = model.values(&f.x).map_err(err)?;
    let missed = |x: &[f64]| -> Vec<Term> {
        let sp = model.evaluator();
        sp.missed_limits(x).into_iter().map(|(t, _, _)| t).collect()
    };
    let (missed_before, missed_after) = (missed(&start), missed(&f.x));
    let limits = model
        .terms()
        .iter()
        .zip(before.into_iter().zip(after))
        .filter(|(t, _)| t.min.is_some() || t.max.is_some())
        .map(|(t, (before, after))| LimitRow {
            term: t.clone(),
            before,
            after,
            missed_before: missed_before.contains(t),
            missed_after: missed_after.contains(t),
        })
        .collect();
    let mut suspension = model.evaluator().suspension(&f.x);
    suspension.name = Some(format!(
        "{} — {} fix (move {} mm{})",
        problem.suspension.name.as_deref().unwrap_or("suspension"),
        problem.name,
        display::fixed(f.norm, 4),
        if f.status == FixStatus::LeastViolating {
            ", infeasible"
        } else {
            ""
        }
    ));
    Ok(FixResult {
        problem: problem.clone(),
        moves: nonzero_moves(&model, &f.moved),
        fix: f,
        limits,
        single,
        suspension,
    })
}

/// The fix's background worker and its last result.
#[derive(Default)]
pub struct FixJob {
    worker: Worker<u64, Result<FixResult, String>>,
    runs: u64,
}

impl FixJob {
    /// Starts the fix of `problem`.
    pub(crate) fn start(&mut self, ctx: &egui::Context, problem: Problem) {
        self.runs += 1;
        self.worker
            .request(self.runs, ctx, move |_| fix_problem(&problem));
    }

    /// Whether a fix is running.
    pub fn is_busy(&self) -> bool {
        self.worker.is_busy()
    }

    /// The last fix (or why it could not be done).
    pub fn result(&self) -> Option<&Result<FixResult, String>> {
        self.worker
            .result()
            .filter(|(k, _)| *k == self.runs)
            .map(|(_, r)| r)
    }

    /// Why the worker could not run, if it could not.
    pub fn failure(&self) -> Option<&str> {
        self.worker.failure()
    }

    /// Collects a finished fix. Call once a frame.
    pub(crate) fn poll(&mut self, ctx: &egui::Context) {
        self.worker.poll(ctx);
        if self.worker.is_busy() {
            ctx.request_repaint_after(std::time::Duration::from_millis(100));
        }
    }
}

impl OptimiseState {
    /// Starts the fix of the current problem's start design.
    pub(crate) fn start_fix(&mut self, ctx: &egui::Context) {
        if let Some(p) = self.problem.clone() {
            self.fix.start(ctx, p);
        }
    }

    /// Writes the fixed design's hardpoints into the editor (the document becomes modified),
    /// pins the design it replaces as the baseline and makes the fixed design the problem's
    /// start, so that the guidance and the next run start from it.
    pub(crate) fn apply_fix(&mut self, workspace: &mut Workspace, chrome: &mut Chrome) {
        let Some(Ok(r)) = self.fix.result() else {
            return;
        };
        let susp = r.suspension.clone();
        workspace.pin_current(chrome);
        let doc = workspace.doc_mut();
        if susp.frame == doc.draft.frame {
            doc.draft.hardpoints = susp.hardpoints;
        } else {
            doc.draft = susp.clone();
        }
        doc.draft_changed();
        if let Some(p) = &mut self.problem {
            p.suspension.hardpoints = susp.hardpoints;
        }
        chrome.message(
            Level::Info,
            "applied the fix to the editor and the problem's start; the previous design is the baseline",
        );
    }

    /// Writes the fixed design as a suspension file next to the export path
    /// (`PATH-fixed.toml`).
    pub(crate) fn save_fix(&self, chrome: &mut Chrome) {
        let Some(Ok(r)) = self.fix.result() else {
            return;
        };
        let path = PathBuf::from(format!("{}-fixed.toml", self.export_path.trim()));
        if let Some(d) = path.parent()
            && !d.as_os_str().is_empty()
        {
            let _ = std::fs::create_dir_all(d);
        }
        let bytes = r.suspension.to_toml_string().into_bytes();
        match hardpoint_kinematics::write_atomic(&path, &bytes) {
            Ok(()) => chrome.message(Level::Info, format!("wrote {}", path.display())),
            Err(e) => chrome.message(
                Level::Error,
                format!("cannot write {}: {e}", path.display()),
            ),
        }
    }
}
