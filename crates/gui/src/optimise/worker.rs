//! The optimisation on the view's background [`Worker`](crate::jobs::Worker): started with
//! the run bar's settings, stopped by Stop, its progress and result collected once a frame.

use super::{Finished, OptimiseState, Tick};
use crate::chrome::{Chrome, Level};
use eframe::egui;
use hardpoint_optim::{Outcome, Registry, SuspensionProblem, multistart};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::channel;
use std::sync::{Arc, Mutex};
use std::time::Duration;

impl OptimiseState {
    /// Starts the optimisation of the current problem in the background; with a problem
    /// that has issues or settings out of range, says why it cannot instead.
    pub(crate) fn start(&mut self, ctx: &egui::Context, chrome: &mut Chrome) {
        let Some(problem) = self.problem.clone() else {
            return;
        };
        let errors = problem.issues();
        if let Some(e) = errors.first() {
            chrome.message(Level::Error, format!("cannot optimise: {e}"));
            return;
        }
        let cfg = match self.settings() {
            Ok(cfg) => cfg,
            Err(e) => {
                chrome.message(Level::Error, format!("cannot optimise: {e}"));
                return;
            }
        };
        let o = &mut *self;
        o.runs_started += 1;
        o.ticks.clear();
        o.preview = None;
        o.design_check = None;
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
                packaging: vec![],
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
            let packaging = outcome
                .runs
                .iter()
                .map(|r| sp.packaging_margins_of(&r.result.x))
                .collect();
            Finished {
                problem: problem.clone(),
                backend: backend.clone(),
                outcome,
                evaluations,
                packaging,
                error: None,
            }
        });
    }

    /// Asks the running optimisation to stop (it keeps the runs finished so far).
    pub fn stop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }

    /// Collects progress and results of the background optimisation and the guidance. Call
    /// once a frame.
    pub(crate) fn poll(&mut self, ctx: &egui::Context, chrome: &mut Chrome) {
        if let Some(rx) = &self.progress {
            self.ticks.extend(rx.try_iter());
        }
        let was = self.worker.is_busy();
        self.worker.poll(ctx);
        if was
            && !self.worker.is_busy()
            && let Some((_, f)) = self.worker.result()
        {
            let f = f.clone();
            if let Some(e) = &f.error {
                chrome.message(Level::Error, format!("optimisation failed: {e}"));
            } else {
                let feasible = f.outcome.runs.iter().filter(|r| r.feasible).count();
                chrome.message(
                    Level::Info,
                    format!(
                        "optimisation done: {} runs, {feasible} feasible, {:.1} s",
                        f.outcome.runs.len(),
                        f.outcome.elapsed_s
                    ),
                );
            }
            self.finished = Some(f);
            self.progress = None;
            if self
                .finished
                .as_ref()
                .is_some_and(|f| !f.outcome.runs.is_empty())
            {
                self.select_run(0, chrome);
            }
        }
        if self.worker.is_busy() {
            ctx.request_repaint_after(Duration::from_millis(100));
        }
        self.sensitivity.poll(ctx);
        self.fix.poll(ctx);
        self.tolerance.poll(ctx);
    }
}
