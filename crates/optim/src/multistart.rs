//! The multi-start driver (thesis §4.2): uniform random starts inside the bounds, a local run
//! from each, in parallel.
//!
//! Start `i` is drawn from its own ChaCha8 stream `i` of the seed, and each local run depends
//! only on its start, so the same seed and number of starts give the same results whatever the
//! number of threads or the order in which runs finish.

use crate::optimiser::{Budget, LocalProblem, LocalResult, Optimiser};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Settings of a multi-start optimisation. At least one of `max_starts` and `time_limit`
/// should be set; with neither, 100 starts are run.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiStart {
    /// Seed of the random starts.
    pub seed: u64,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// Stop after this many local runs.
    pub max_starts: Option<usize>,
    /// Stop starting runs after this long (runs under way finish).
    pub time_limit: Option<Duration>,
    /// Stop once a feasible design with objective ≤ this is found.
    pub target: Option<f64>,
    /// Evaluations per local run (default: the backend's).
    pub max_evals: Option<usize>,
    /// When a run ends infeasible (but evaluable), one more run of the backend from its
    /// point, on the least-violation problem: minimise the largest violation `t` of the
    /// constraints (as given: for the suspension problem in half-widths of each limit's band)
    /// over `(x, t)` subject to `g_i(x) + t ≥ 0`, with the objective as a small tie-break. The
    /// run keeps whichever of the two points violates less; the restoration gets the run's
    /// budget and its evaluations are counted. Default `true`.
    pub restore: bool,
}

impl Default for MultiStart {
    fn default() -> Self {
        MultiStart {
            seed: 0,
            threads: 0,
            max_starts: None,
            time_limit: Some(Duration::from_secs(10)),
            target: None,
            max_evals: None,
            restore: true,
        }
    }
}

/// A multi-start setting out of its range: the setting by its command-line name and the rule
/// it breaks. Shown as `time must be a positive number of seconds, got 0`; the command line
/// puts `--` in front of it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SettingError {
    /// The setting: `time`, `starts`, `target` or `max-evals`.
    pub setting: &'static str,
    /// What it must be, with the value given.
    pub rule: String,
}

impl std::fmt::Display for SettingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.setting, self.rule)
    }
}

impl std::error::Error for SettingError {}

fn time_error(seconds: f64) -> SettingError {
    SettingError {
        setting: "time",
        rule: format!("must be a positive number of seconds, got {seconds}"),
    }
}

impl MultiStart {
    /// The time limit of `seconds`: a number of seconds that is finite, more than zero (at
    /// nanosecond resolution) and fits a [`Duration`]. The rule of the command line's
    /// `--time` and the GUI's time field.
    ///
    /// ```
    /// use hardpoint_optim::MultiStart;
    /// use std::time::Duration;
    /// assert_eq!(MultiStart::time_limit_secs(2.5), Ok(Duration::from_millis(2500)));
    /// for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-12, 1e30] {
    ///     let e = MultiStart::time_limit_secs(bad).unwrap_err();
    ///     assert!(e.to_string().starts_with("time must be a positive number of seconds"), "{e}");
    /// }
    /// ```
    pub fn time_limit_secs(seconds: f64) -> Result<Duration, SettingError> {
        match Duration::try_from_secs_f64(seconds) {
            Ok(d) if !d.is_zero() => Ok(d),
            _ => Err(time_error(seconds)),
        }
    }

    /// Checks the settings: a time limit, when given, more than zero; at least one start and
    /// one evaluation per run when they are given; a finite target. Any number of threads is
    /// accepted (0: one per core). The command line and the GUI refuse to run with settings
    /// this refuses, and show its message.
    ///
    /// ```
    /// use hardpoint_optim::MultiStart;
    /// assert!(MultiStart::default().check().is_ok());
    /// let none = MultiStart { max_starts: Some(0), ..Default::default() };
    /// assert_eq!(none.check().unwrap_err().to_string(), "starts must be at least 1");
    /// ```
    pub fn check(&self) -> Result<(), SettingError> {
        if self.time_limit.is_some_and(|d| d.is_zero()) {
            return Err(time_error(0.0));
        }
        if self.max_starts == Some(0) {
            return Err(SettingError {
                setting: "starts",
                rule: "must be at least 1".into(),
            });
        }
        if self.max_evals == Some(0) {
            return Err(SettingError {
                setting: "max-evals",
                rule: "must be at least 1".into(),
            });
        }
        if let Some(t) = self.target
            && !t.is_finite()
        {
            return Err(SettingError {
                setting: "target",
                rule: format!("must be a finite number, got {t}"),
            });
        }
        Ok(())
    }
}

/// One finished local run.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Index of the start (0-based): the run's identity.
    pub start: usize,
    /// The start point.
    pub x0: Vec<f64>,
    /// What the backend returned; for a run that ended infeasible with
    /// [`MultiStart::restore`], the less violating of its point and the restoration's, with
    /// the evaluations of both.
    pub result: LocalResult,
    /// Every constraint met (within the problem's tolerance) at `result.x`.
    pub feasible: bool,
    /// Largest violation at `result.x`, in the problem's units.
    pub max_violation: f64,
    /// Largest violation of the constraints as the optimiser sees them (`max(0, −g_i)`, for
    /// the suspension problem relative to each limit band): comparable across
    /// characteristics, so it ranks infeasible designs. Infinite for a design whose
    /// `max_violation` is (one that does not assemble), which ranks after all others.
    pub scaled_violation: f64,
    /// Seconds from the start of the optimisation to the end of this run.
    pub found_at_s: f64,
    /// Seconds this run took.
    pub seconds: f64,
}

/// Why the optimisation ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    /// All requested starts ran.
    Starts,
    /// The time limit passed.
    Time,
    /// A feasible design reached the target.
    Target,
    /// The user stopped it.
    User,
}

/// A snapshot of the optimisation, given to the observer after every run.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    /// Local runs finished.
    pub runs: usize,
    /// Of them, feasible.
    pub feasible: usize,
    /// Best objective among feasible runs.
    pub best_feasible: Option<f64>,
    /// Smallest violation among all runs.
    pub least_violation: f64,
    /// Evaluations so far.
    pub evaluations: u64,
    /// Seconds since the start.
    pub elapsed_s: f64,
}

/// The result of a multi-start optimisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Every finished run: feasible first, then by objective, then by start index.
    pub runs: Vec<Run>,
    /// Wall-clock seconds.
    pub elapsed_s: f64,
    /// Why it ended.
    pub stop_reason: StopReason,
    /// Total evaluations.
    pub evaluations: u64,
    /// Threads used.
    pub threads: usize,
}

impl Outcome {
    /// The best run (feasible if any), if any run finished.
    pub fn best(&self) -> Option<&Run> {
        self.runs.first()
    }
}

/// The start point of start `index` for `seed`: uniform inside the bounds.
///
/// ```
/// use hardpoint_optim::start_point;
/// let a = start_point(7, 3, &[0.0, -1.0], &[1.0, 1.0]);
/// assert_eq!(a, start_point(7, 3, &[0.0, -1.0], &[1.0, 1.0]));
/// assert!(a[0] >= 0.0 && a[0] <= 1.0 && a[1] >= -1.0 && a[1] <= 1.0);
/// ```
pub fn start_point(seed: u64, index: usize, lower: &[f64], upper: &[f64]) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index as u64);
    lower
        .iter()
        .zip(upper)
        .map(|(&l, &u)| if u > l { rng.random_range(l..=u) } else { l })
        .collect()
}

/// Scaled violations in the same step of this size rank as equal, so that the objective
/// decides between designs that violate as little as each other: the least-violation
/// restoration ends many runs at the same violation, a few 1e-6 apart, which its objective
/// tie-break trades for objective (1e-4 of a band's half-width is 5e-6° of the narrow
/// problem's camber bands, 5e-4 mm of its roll-centre band).
pub const VIOLATION_RESOLUTION: f64 = 1e-4;

/// Sorts runs: feasible ones first, by objective; then the infeasible ones, least violating
/// (by [`Run::scaled_violation`], in steps of [`VIOLATION_RESOLUTION`]) first; ties by
/// objective, then start index.
///
/// ```
/// use hardpoint_optim::{LocalResult, LocalStatus, Run, sort_runs};
/// let run = |start, f, v: f64| Run {
///     start,
///     x0: vec![],
///     result: LocalResult { x: vec![], f, g: vec![], evaluations: 1, status: LocalStatus::Converged },
///     feasible: v == 0.0,
///     max_violation: v,
///     scaled_violation: v,
///     found_at_s: 0.0,
///     seconds: 0.0,
/// };
/// let mut runs = vec![run(0, 0.1, 0.8200004), run(1, 0.3, 0.8200001), run(2, 0.9, 0.5), run(3, 0.5, 0.0)];
/// sort_runs(&mut runs);
/// // Feasible first; then the least violation; as little (within 1e-4): the better objective.
/// assert_eq!(runs.iter().map(|r| r.start).collect::<Vec<_>>(), [3, 2, 0, 1]);
/// ```
pub fn sort_runs(runs: &mut [Run]) {
    let step = |v: f64| (v / VIOLATION_RESOLUTION).ceil();
    runs.sort_by(|a, b| {
        b.feasible
            .cmp(&a.feasible)
            .then_with(|| {
                if a.feasible {
                    std::cmp::Ordering::Equal
                } else {
                    step(a.scaled_violation).total_cmp(&step(b.scaled_violation))
                }
            })
            .then(a.result.f.total_cmp(&b.result.f))
            .then(a.start.cmp(&b.start))
    });
}

struct Shared {
    runs: Vec<Run>,
    progress: Progress,
}

/// Runs the multi-start optimisation.
///
/// `stop` ends it early (e.g. from Ctrl-C); `observe` is called after every run (one call at a
/// time) with the progress and the run.
///
/// ```
/// use hardpoint_optim::{Cobyla, LocalProblem, MultiStart, multistart};
/// use std::sync::atomic::AtomicBool;
/// struct Toy; // min (x−1)² + (y−2)²  s.t.  x + y ≤ 2
/// impl LocalProblem for Toy {
///     fn dim(&self) -> usize { 2 }
///     fn n_constraints(&self) -> usize { 1 }
///     fn lower(&self) -> &[f64] { &[0.0, 0.0] }
///     fn upper(&self) -> &[f64] { &[3.0, 3.0] }
///     fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
///         g[0] = 2.0 - x[0] - x[1];
///         (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2)
///     }
/// }
/// let cfg = MultiStart { max_starts: Some(8), time_limit: None, threads: 2, ..Default::default() };
/// let out = multistart(&Toy, &Cobyla::default(), &cfg, &AtomicBool::new(false), &|_, _| {});
/// assert_eq!(out.runs.len(), 8);
/// assert!(out.best().unwrap().feasible && (out.best().unwrap().result.f - 0.5).abs() < 1e-6);
/// ```
pub fn multistart(
    problem: &dyn LocalProblem,
    optimiser: &dyn Optimiser,
    cfg: &MultiStart,
    stop: &AtomicBool,
    observe: &(dyn Fn(&Progress, &Run) + Sync),
) -> Outcome {
    let started = Instant::now();
    let max_starts = match (cfg.max_starts, cfg.time_limit) {
        (Some(n), _) => n,
        (None, Some(_)) => usize::MAX,
        (None, None) => 100,
    };
    // A limit too far away for an `Instant` is no limit.
    let deadline = cfg.time_limit.and_then(|d| started.checked_add(d));
    let max_evals = cfg
        .max_evals
        .unwrap_or_else(|| optimiser.default_max_evals(problem.dim()));
    let threads = if cfg.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        cfg.threads
    };
    let next = AtomicUsize::new(0);
    let target_hit = AtomicBool::new(false);
    let shared = Mutex::new(Shared {
        runs: Vec::new(),
        progress: Progress {
            runs: 0,
            feasible: 0,
            best_feasible: None,
            least_violation: f64::INFINITY,
            evaluations: 0,
            elapsed_s: 0.0,
        },
    });
    let tol = problem.feasibility_tol();
    let worker = || {
        loop {
            if stop.load(Ordering::Relaxed)
                || target_hit.load(Ordering::Relaxed)
                || deadline.is_some_and(|d| Instant::now() >= d)
            {
                break;
            }
            let i = next.fetch_add(1, Ordering::Relaxed);
            if i >= max_starts {
                break;
            }
            let x0 = start_point(cfg.seed, i, problem.lower(), problem.upper());
            let t0 = Instant::now();
            let budget = Budget {
                max_evals,
                deadline,
                stop: Some(stop),
            };
            let mut result = optimiser.minimise(problem, &x0, &budget);
            if cfg.restore {
                result = crate::restore::restore(problem, optimiser, result, &budget);
            }
            let max_violation = problem.max_violation(&result.x, &result.g);
            let scaled_violation = crate::optimiser::scaled_violation(max_violation, &result.g);
            let feasible = max_violation <= tol
                && result
                    .x
                    .iter()
                    .zip(problem.lower().iter().zip(problem.upper()))
                    .all(|(x, (l, u))| x >= l && x <= u);
            let run = Run {
                start: i,
                x0,
                feasible,
                max_violation,
                scaled_violation,
                found_at_s: started.elapsed().as_secs_f64(),
                seconds: t0.elapsed().as_secs_f64(),
                result,
            };
            if feasible && cfg.target.is_some_and(|t| run.result.f <= t) {
                target_hit.store(true, Ordering::Relaxed);
            }
            let mut sh = shared.lock().unwrap_or_else(|e| e.into_inner());
            let p = &mut sh.progress;
            p.runs += 1;
            p.evaluations += run.result.evaluations as u64;
            p.least_violation = p.least_violation.min(run.max_violation);
            if feasible {
                p.feasible += 1;
                p.best_feasible = Some(
                    p.best_feasible
                        .map_or(run.result.f, |b| b.min(run.result.f)),
                );
            }
            p.elapsed_s = started.elapsed().as_secs_f64();
            let snapshot = p.clone();
            observe(&snapshot, &run);
            sh.runs.push(run);
        }
    };
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.scope(|s| {
            for _ in 0..threads {
                s.spawn(|_| worker());
            }
        }),
        // No pool (e.g. thread creation refused): run on this thread.
        Err(_) => worker(),
    }
    let sh = shared.into_inner().unwrap_or_else(|e| e.into_inner());
    let mut runs = sh.runs;
    sort_runs(&mut runs);
    let stop_reason = if stop.load(Ordering::Relaxed) {
        StopReason::User
    } else if target_hit.load(Ordering::Relaxed) {
        StopReason::Target
    } else if next.load(Ordering::Relaxed) >= max_starts {
        StopReason::Starts
    } else {
        StopReason::Time
    };
    Outcome {
        runs,
        elapsed_s: started.elapsed().as_secs_f64(),
        stop_reason,
        evaluations: sh.progress.evaluations,
        threads,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Cobyla;

    /// min x²  on [−1, 1].
    struct Square;
    impl LocalProblem for Square {
        fn dim(&self) -> usize {
            1
        }
        fn n_constraints(&self) -> usize {
            0
        }
        fn lower(&self) -> &[f64] {
            &[-1.0]
        }
        fn upper(&self) -> &[f64] {
            &[1.0]
        }
        fn evaluate(&self, x: &[f64], _g: &mut [f64]) -> f64 {
            x[0] * x[0]
        }
    }

    #[test]
    fn settings_out_of_range_are_refused_with_their_rule() {
        let bad = |cfg: MultiStart| cfg.check().unwrap_err().to_string();
        assert_eq!(
            bad(MultiStart {
                time_limit: Some(Duration::ZERO),
                ..Default::default()
            }),
            "time must be a positive number of seconds, got 0"
        );
        assert_eq!(
            bad(MultiStart {
                max_evals: Some(0),
                ..Default::default()
            }),
            "max-evals must be at least 1"
        );
        assert_eq!(
            bad(MultiStart {
                target: Some(f64::NAN),
                ..Default::default()
            }),
            "target must be a finite number, got NaN"
        );
        let fine = MultiStart {
            threads: 1000,
            max_starts: Some(1),
            time_limit: None,
            target: Some(-1.0),
            max_evals: Some(1),
            ..Default::default()
        };
        assert_eq!(fine.check(), Ok(()));
        assert_eq!(
            MultiStart::time_limit_secs(-3.0).unwrap_err().to_string(),
            "time must be a positive number of seconds, got -3"
        );
    }

    /// A time limit past what an `Instant` can hold runs as no limit.
    #[test]
    fn the_longest_time_limit_is_no_limit() {
        let cfg = MultiStart {
            max_starts: Some(2),
            time_limit: Some(Duration::MAX),
            threads: 1,
            ..Default::default()
        };
        assert_eq!(cfg.check(), Ok(()));
        let out = multistart(
            &Square,
            &Cobyla::default(),
            &cfg,
            &AtomicBool::new(false),
            &|_, _| {},
        );
        assert_eq!((out.runs.len(), out.stop_reason), (2, StopReason::Starts));
    }
}
