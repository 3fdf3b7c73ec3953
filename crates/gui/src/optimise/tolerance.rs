//! Manufacturing tolerances of the problem's start design: the Monte Carlo of
//! [`hardpoint_guidance::tolerance::spread`] (every hardpoint coordinate scatters, as in
//! `hardpoint tolerance PROBLEM`) on a background [`Worker`], with each term's statistics and
//! the histogram of its samples ([`histogram`]).

use crate::jobs::Worker;
use eframe::egui;
use hardpoint_guidance::Model;
use hardpoint_guidance::tolerance::{
    Distribution, Histogram, Shape, TermSpread, Tolerances, histogram, spread,
};
use hardpoint_kinematics::Hardpoint;
use hardpoint_optim::{Problem, Term};

/// Bins of each histogram.
pub const BINS: usize = 30;

/// Most samples a run may draw (each keeps every term's value until its histogram is made).
pub const MAX_SAMPLES: usize = 1_000_000;

/// The tolerance settings of the Tolerance tab.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToleranceSettings {
    /// Tolerance of every point (mm): the half-width of a uniform error, or 3σ of a normal one.
    pub tolerance: f64,
    /// Samples drawn.
    pub samples: usize,
    /// Seed of the samples.
    pub seed: u64,
    /// The distribution of the errors.
    pub distribution: Distribution,
    /// Whether the tolerance bounds each coordinate or each point's distance.
    pub shape: Shape,
    /// WCN and SPN (the points that define the spin axis) stay exact: the axis is set by the
    /// machined upright, not by two measured points (with a tolerance of their own, they
    /// tilt it and so scatter camber and toe).
    pub spin_axis_exact: bool,
}

impl Default for ToleranceSettings {
    fn default() -> Self {
        ToleranceSettings {
            tolerance: 0.5,
            samples: 2000,
            seed: 1,
            distribution: Distribution::Uniform,
            shape: Shape::PerCoordinate,
            spin_axis_exact: true,
        }
    }
}

impl ToleranceSettings {
    /// The library's tolerances of these settings (its own checks run in [`spread`]).
    pub fn tolerances(&self) -> Tolerances {
        Tolerances {
            tolerance: self.tolerance,
            per_point: if self.spin_axis_exact {
                vec![(Hardpoint::Wcn, 0.0), (Hardpoint::Spn, 0.0)]
            } else {
                Vec::new()
            },
            distribution: self.distribution,
            shape: self.shape,
            samples: self.samples,
            seed: self.seed,
        }
    }
}

/// One term's scatter and the histogram of its samples.
#[derive(Clone, Debug, PartialEq)]
pub struct TermScatter {
    /// The term (its limits are the problem's).
    pub term: Term,
    /// Its statistics ([`TermSpread::values`] left empty: the histogram counts them).
    pub spread: TermSpread,
    /// The histogram of its samples, [`BINS`] bins.
    pub histogram: Histogram,
}

/// A finished tolerance study.
#[derive(Clone, Debug, PartialEq)]
pub struct ToleranceResult {
    /// The problem whose start design scattered.
    pub problem: Problem,
    /// The settings it ran with.
    pub settings: ToleranceSettings,
    /// Samples drawn.
    pub samples: usize,
    /// Samples that did not evaluate (left out of every statistic and histogram).
    pub failed: usize,
    /// The labels of the coordinates that scatter (`LCA1.x`, …), which
    /// [`TermSpread::contributions`] index.
    pub coordinates: Vec<String>,
    /// Per term, in the problem's order.
    pub terms: Vec<TermScatter>,
}

/// The tolerance study of `problem`'s start design with `settings`.
pub fn run_tolerance(
    problem: &Problem,
    settings: ToleranceSettings,
) -> Result<ToleranceResult, String> {
    if settings.samples > MAX_SAMPLES {
        return Err(format!(
            "samples: {} (at most {MAX_SAMPLES})",
            settings.samples
        ));
    }
    let model = Model::of_problem_all_coordinates(problem).map_err(|e| e.to_string())?;
    let s = spread(&model, &settings.tolerances()).map_err(|e| e.to_string())?;
    let terms = model
        .terms()
        .iter()
        .zip(s.terms)
        .map(|(t, mut spread)| {
            let values = std::mem::take(&mut spread.values);
            TermScatter {
                term: t.clone(),
                histogram: histogram(&values, BINS),
                spread,
            }
        })
        .collect();
    Ok(ToleranceResult {
        problem: problem.clone(),
        settings,
        samples: s.samples,
        failed: s.failed,
        coordinates: model.coordinates().iter().map(|v| v.label()).collect(),
        terms,
    })
}

/// The tolerance study's settings, background worker and last result.
#[derive(Default)]
pub struct ToleranceJob {
    /// The settings of the next run.
    pub settings: ToleranceSettings,
    worker: Worker<u64, Result<ToleranceResult, String>>,
    runs: u64,
}

impl ToleranceJob {
    /// Starts the study of `problem` with the current settings.
    pub(crate) fn start(&mut self, ctx: &egui::Context, problem: Problem) {
        self.runs += 1;
        let settings = self.settings;
        self.worker
            .request(self.runs, ctx, move |_| run_tolerance(&problem, settings));
    }

    /// Whether a study is running.
    pub fn is_busy(&self) -> bool {
        self.worker.is_busy()
    }

    /// The last study (or why it could not run).
    pub fn result(&self) -> Option<&Result<ToleranceResult, String>> {
        self.worker
            .result()
            .filter(|(k, _)| *k == self.runs)
            .map(|(_, r)| r)
    }

    /// Why the worker could not run, if it could not.
    pub fn failure(&self) -> Option<&str> {
        self.worker.failure()
    }

    /// Collects a finished study. Call once a frame.
    pub(crate) fn poll(&mut self, ctx: &egui::Context) {
        self.worker.poll(ctx);
        if self.worker.is_busy() {
            ctx.request_repaint_after(std::time::Duration::from_millis(100));
        }
    }
}
