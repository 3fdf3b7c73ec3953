//! The plugin interface: a box-constrained problem with inequality constraints, the
//! [`Optimiser`] trait that local backends implement, and the [`Registry`] that names them.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// A problem for a local optimiser: minimise `f(x)` subject to `g(x) ≥ 0` and
/// `lower ≤ x ≤ upper`.
///
/// ```
/// use hardpoint_optim::LocalProblem;
/// /// min (x−1)² + (y−2)²  s.t.  x + y ≤ 2,  0 ≤ x, y ≤ 3
/// struct Toy;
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
/// let mut g = [0.0];
/// assert_eq!(Toy.evaluate(&[1.0, 1.0], &mut g), 1.0);
/// assert_eq!(Toy.max_violation(&[1.0, 1.0], &g), 0.0);
/// ```
pub trait LocalProblem: Sync {
    /// Number of variables.
    fn dim(&self) -> usize;
    /// Number of constraints.
    fn n_constraints(&self) -> usize;
    /// Lower bounds (length `dim`).
    fn lower(&self) -> &[f64];
    /// Upper bounds (length `dim`).
    fn upper(&self) -> &[f64];
    /// The objective at `x` (inside the bounds); writes the constraint values (`≥ 0` is
    /// feasible) into `g` (length `n_constraints`). Must return finite values.
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64;
    /// [`LocalProblem::evaluate`] of `k = fs.len()` points at once: point `j` is
    /// `xs[j·dim..(j+1)·dim]`, its objective goes to `fs[j]` and its constraints to
    /// `gs[j·m..(j+1)·m]` (`m = n_constraints`; the slices must be that long). Each point must
    /// get bit for bit what `evaluate` gives it: problems that evaluate several points for less
    /// than as many calls (a finite-difference gradient asks for `dim` points at once) override
    /// it; the default calls `evaluate` for each.
    fn evaluate_many(&self, xs: &[f64], fs: &mut [f64], gs: &mut [f64]) {
        let (n, m) = (self.dim(), self.n_constraints());
        for (j, f) in fs.iter_mut().enumerate() {
            *f = self.evaluate(&xs[j * n..(j + 1) * n], &mut gs[j * m..(j + 1) * m]);
        }
    }
    /// The largest constraint violation in the problem's own units (0 if feasible; ∞ for a
    /// point that cannot be evaluated at all, e.g. a design that does not assemble, which then
    /// ranks after every point that can).
    fn max_violation(&self, _x: &[f64], g: &[f64]) -> f64 {
        g.iter().map(|&v| (-v).max(0.0)).fold(0.0, f64::max)
    }
    /// Violation up to which a point counts as feasible.
    fn feasibility_tol(&self) -> f64 {
        1e-6
    }
}

/// Limits of one local run.
#[derive(Clone, Copy, Debug)]
pub struct Budget<'a> {
    /// Most evaluations of the problem.
    pub max_evals: usize,
    /// Wall-clock deadline, if any (backends that cannot check it stop at `max_evals`).
    pub deadline: Option<Instant>,
    /// Set when the user asks to stop; a backend should return what it has soon after.
    pub stop: Option<&'a AtomicBool>,
}

impl Budget<'_> {
    /// A budget of `max_evals` evaluations and nothing else.
    pub fn evals(max_evals: usize) -> Budget<'static> {
        Budget {
            max_evals,
            deadline: None,
            stop: None,
        }
    }

    /// Whether the run should stop now (user stop or deadline passed).
    pub fn expired(&self) -> bool {
        self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
            || self.deadline.is_some_and(|d| Instant::now() >= d)
    }
}

/// How a local run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum LocalStatus {
    /// The method's own convergence test passed.
    Converged,
    /// The evaluation budget ran out.
    MaxEvals,
    /// Stopped by the user or the deadline.
    Stopped,
    /// The method failed (e.g. round-off); the result is the best point it reached.
    Failed(String),
}

impl LocalStatus {
    /// A short name.
    pub fn name(&self) -> &str {
        match self {
            LocalStatus::Converged => "converged",
            LocalStatus::MaxEvals => "max_evals",
            LocalStatus::Stopped => "stopped",
            LocalStatus::Failed(_) => "failed",
        }
    }
}

/// The result of one local run: always a point inside the bounds, evaluated.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalResult {
    /// The point (inside the bounds).
    pub x: Vec<f64>,
    /// Objective at `x`.
    pub f: f64,
    /// Constraints at `x`.
    pub g: Vec<f64>,
    /// Evaluations used.
    pub evaluations: usize,
    /// How the run ended.
    pub status: LocalStatus,
}

/// A local optimisation method: one required method.
///
/// Implementations must evaluate the problem only inside its bounds and return a point
/// inside them ([`Evaluator`] helps with both).
///
/// ```
/// use hardpoint_optim::{Budget, Evaluator, LocalProblem, LocalResult, LocalStatus, Optimiser};
/// /// The simplest backend: evaluate the start point and stop.
/// struct StayPut;
/// impl Optimiser for StayPut {
///     fn minimise(&self, p: &dyn LocalProblem, x0: &[f64], _b: &Budget) -> LocalResult {
///         let mut ev = Evaluator::new(p);
///         ev.eval(x0);
///         ev.finish(LocalStatus::Converged)
///     }
/// }
/// ```
pub trait Optimiser: Send + Sync {
    /// Minimises `problem` from `x0` (inside the bounds) within `budget`.
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult;

    /// Evaluations per local run when the user gives no budget.
    fn default_max_evals(&self, dim: usize) -> usize {
        200 * (dim + 1)
    }
}

/// Counts evaluations, keeps points inside the bounds and remembers the best point seen
/// (feasible first, then lowest objective), so every backend can return a sound result.
pub struct Evaluator<'a> {
    problem: &'a dyn LocalProblem,
    /// Evaluations so far.
    pub evaluations: usize,
    g: Vec<f64>,
    best: Option<(Vec<f64>, f64, Vec<f64>, f64)>,
    scratch: Vec<f64>,
}

/// `v` clamped into `[lo, hi]`, NaN replaced by the interval's middle.
#[inline]
fn clamped(v: f64, lo: f64, hi: f64) -> f64 {
    if v.is_nan() {
        0.5 * (lo + hi)
    } else {
        v.clamp(lo, hi)
    }
}

/// `x` clamped into `[lo, hi]` into `out` ([`clamped`] per coordinate).
fn clamp_into(x: &[f64], lo: &[f64], hi: &[f64], out: &mut [f64]) {
    for (i, s) in out.iter_mut().enumerate() {
        *s = clamped(x[i], lo[i], hi[i]);
    }
}

/// What ranks infeasible points, within a run ([`Evaluator`]) and across runs: the largest
/// violation of the constraints as given, `max(0, −g_i)` (comparable across constraints), or
/// infinity when the problem's own `max_violation` is infinite (a design that does not
/// assemble), so that such a point ranks after every point that can be evaluated, however
/// large their violations.
pub(crate) fn scaled_violation(max_violation: f64, g: &[f64]) -> f64 {
    if max_violation == f64::INFINITY {
        f64::INFINITY
    } else {
        g.iter().map(|g| (-g).max(0.0)).fold(0.0, f64::max)
    }
}

impl<'a> Evaluator<'a> {
    /// A fresh evaluator.
    pub fn new(problem: &'a dyn LocalProblem) -> Self {
        Evaluator {
            problem,
            evaluations: 0,
            g: vec![0.0; problem.n_constraints()],
            best: None,
            scratch: vec![0.0; problem.dim()],
        }
    }

    /// The problem.
    pub fn problem(&self) -> &'a dyn LocalProblem {
        self.problem
    }

    /// Evaluates at `x` clamped into the bounds; returns the objective. The constraints are
    /// in [`Evaluator::constraints`] until the next call.
    pub fn eval(&mut self, x: &[f64]) -> f64 {
        let (lo, hi) = (self.problem.lower(), self.problem.upper());
        clamp_into(x, lo, hi, &mut self.scratch);
        let f = self.problem.evaluate(&self.scratch, &mut self.g);
        let (scratch, g) = (
            std::mem::take(&mut self.scratch),
            std::mem::take(&mut self.g),
        );
        self.record(&scratch, f, &g);
        (self.scratch, self.g) = (scratch, g);
        f
    }

    /// [`Evaluator::eval`] of `fs.len()` points at once ([`LocalProblem::evaluate_many`]):
    /// point `j` is `xs[j·dim..]`, clamped into the bounds in place; its objective goes to
    /// `fs[j]`, its constraints to `gs[j·m..]`. The same counts and best point as that many
    /// calls of `eval` in order.
    pub fn eval_many(&mut self, xs: &mut [f64], fs: &mut [f64], gs: &mut [f64]) {
        let (n, m) = (self.problem.dim(), self.problem.n_constraints());
        let (lo, hi) = (self.problem.lower(), self.problem.upper());
        let k = fs.len();
        for j in 0..k {
            for (i, v) in xs[j * n..(j + 1) * n].iter_mut().enumerate() {
                *v = clamped(*v, lo[i], hi[i]);
            }
        }
        self.problem
            .evaluate_many(&xs[..k * n], fs, &mut gs[..k * m]);
        for j in 0..k {
            self.record(&xs[j * n..(j + 1) * n], fs[j], &gs[j * m..(j + 1) * m]);
        }
    }

    /// Counts an evaluation at `x` (inside the bounds) and keeps it if it is the best so far.
    fn record(&mut self, x: &[f64], f: f64, g: &[f64]) {
        self.evaluations += 1;
        // Feasibility in the problem's units; infeasible points ranked by `scaled_violation`.
        let max_violation = self.problem.max_violation(x, g);
        let feasible = max_violation <= self.problem.feasibility_tol();
        let viol = if feasible {
            0.0
        } else {
            scaled_violation(max_violation, g).max(f64::MIN_POSITIVE)
        };
        let better = match &self.best {
            None => true,
            Some((_, bf, _, bv)) => match (viol == 0.0, *bv == 0.0) {
                (true, false) => true,
                (false, true) => false,
                (true, true) => f < *bf,
                (false, false) => viol < *bv || (viol == *bv && f < *bf),
            },
        };
        if better {
            match &mut self.best {
                Some((bx, bf, bg, bv)) => {
                    bx.copy_from_slice(x);
                    bg.copy_from_slice(g);
                    *bf = f;
                    *bv = viol;
                }
                None => self.best = Some((x.to_vec(), f, g.to_vec(), viol)),
            }
        }
    }

    /// The constraints of the last evaluation.
    pub fn constraints(&self) -> &[f64] {
        &self.g
    }

    /// The best point seen, as a result with `status`.
    pub fn finish(self, status: LocalStatus) -> LocalResult {
        let evaluations = self.evaluations;
        match self.best {
            Some((x, f, g, _)) => LocalResult {
                x,
                f,
                g,
                evaluations,
                status,
            },
            None => {
                // Nothing was evaluated: evaluate the centre of the box.
                let mut ev = Evaluator::new(self.problem);
                let c: Vec<f64> = self
                    .problem
                    .lower()
                    .iter()
                    .zip(self.problem.upper())
                    .map(|(l, u)| 0.5 * (l + u))
                    .collect();
                ev.eval(&c);
                let mut r = ev.finish(status);
                r.evaluations += evaluations;
                r
            }
        }
    }
}

/// Creates a configured backend.
pub type Factory = Arc<dyn Fn() -> Box<dyn Optimiser> + Send + Sync>;

#[cfg_attr(feature = "nlopt", allow(dead_code))]
enum Entry {
    Available {
        factory: Factory,
        about: String,
    },
    NeedsFeature {
        feature: &'static str,
        about: String,
    },
}

/// Backends by name. [`Registry::builtin`] has the ones this build includes; other crates add
/// their own with [`Registry::register`].
///
/// ```
/// use hardpoint_optim::Registry;
/// let r = Registry::builtin();
/// assert!(r.create("cobyla").is_ok());
/// assert!(r.create("nelder-mead").is_ok());
/// let e = r.create("simplex").err().unwrap();
/// assert!(e.to_string().contains("cobyla"));
/// ```
pub struct Registry {
    entries: BTreeMap<String, Entry>,
}

/// Asking for a backend that does not exist or was not built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum BackendError {
    /// No backend has this name.
    #[error("unknown backend `{name}`; available: {available}")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The names that exist, comma separated.
        available: String,
    },
    /// The backend exists but this build does not include it.
    #[error(
        "backend `{name}` is not in this build: rebuild with the cargo feature `{feature}` (e.g. `cargo build --release -p hardpoint-cli --features {feature}`; NLopt's build needs CMake)"
    )]
    NotBuilt {
        /// The name asked for.
        name: String,
        /// The cargo feature that brings it.
        feature: &'static str,
    },
}

impl Registry {
    /// A registry without backends (see [`Registry::builtin`] for the built-in ones).
    pub fn empty() -> Self {
        Registry {
            entries: BTreeMap::new(),
        }
    }

    /// The built-in backends: `cobyla`, `slsqp-rs`, `nelder-mead`, and `slsqp`, `isres` (feature
    /// `nlopt`).
    pub fn builtin() -> Self {
        let mut r = Registry::empty();
        r.register("cobyla", "COBYLA (pure-Rust port of NLopt's), linear approximations of objective and constraints", || {
            Box::new(crate::backends::Cobyla::default())
        });
        r.register(
            "slsqp-rs",
            "SLSQP (pure-Rust port of NLopt's, in every build), unit-box scaling, forward-difference gradients",
            || Box::new(crate::backends::SlsqpRs::default()),
        );
        r.register(
            "nelder-mead",
            "Nelder–Mead simplex (argmin); constraints by an exact penalty, bounds by clamping",
            || Box::new(crate::backends::NelderMead::default()),
        );
        #[cfg(feature = "nlopt")]
        {
            r.register(
                "slsqp",
                "NLopt SLSQP, unit-box scaling, forward-difference gradients",
                || Box::new(crate::backends::nlopt::Slsqp::default()),
            );
            r.register("isres", "NLopt ISRES, a global evolutionary method", || {
                Box::new(crate::backends::nlopt::Isres::default())
            });
        }
        #[cfg(not(feature = "nlopt"))]
        {
            for (name, about) in [
                (
                    "slsqp",
                    "NLopt SLSQP (needs the `nlopt` feature; `slsqp-rs` is the same method in every build)",
                ),
                ("isres", "NLopt ISRES (needs the `nlopt` feature)"),
            ] {
                r.entries.insert(
                    name.into(),
                    Entry::NeedsFeature {
                        feature: "nlopt",
                        about: about.into(),
                    },
                );
            }
        }
        r
    }

    /// Adds (or replaces) a backend.
    pub fn register(
        &mut self,
        name: &str,
        about: &str,
        factory: impl Fn() -> Box<dyn Optimiser> + Send + Sync + 'static,
    ) {
        self.entries.insert(
            name.to_string(),
            Entry::Available {
                factory: Arc::new(factory),
                about: about.to_string(),
            },
        );
    }

    /// Creates the backend called `name`.
    pub fn create(&self, name: &str) -> Result<Box<dyn Optimiser>, BackendError> {
        match self.entries.get(name) {
            Some(Entry::Available { factory, .. }) => Ok(factory()),
            Some(Entry::NeedsFeature { feature, .. }) => Err(BackendError::NotBuilt {
                name: name.to_string(),
                feature,
            }),
            None => Err(BackendError::Unknown {
                name: name.to_string(),
                available: self.available().join(", "),
            }),
        }
    }

    /// Names of the backends this build can create.
    pub fn available(&self) -> Vec<String> {
        self.entries
            .iter()
            .filter(|(_, e)| matches!(e, Entry::Available { .. }))
            .map(|(n, _)| n.clone())
            .collect()
    }

    /// Every backend with its one-line description, including those this build lacks.
    pub fn describe(&self) -> Vec<BackendInfo> {
        self.entries
            .iter()
            .map(|(name, e)| {
                let (about, available) = match e {
                    Entry::Available { about, .. } => (about, true),
                    Entry::NeedsFeature { about, .. } => (about, false),
                };
                BackendInfo {
                    name: name.clone(),
                    about: about.clone(),
                    available,
                }
            })
            .collect()
    }
}

/// A backend a [`Registry`] knows, as [`Registry::describe`] lists it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BackendInfo {
    /// The name `create` takes.
    pub name: String,
    /// A one-line description.
    pub about: String,
    /// Whether this build can create it (otherwise a cargo feature brings it).
    pub available: bool,
}

/// The built-in backends, as [`Registry::builtin`].
impl Default for Registry {
    fn default() -> Self {
        Registry::builtin()
    }
}
