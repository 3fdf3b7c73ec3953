//! SLSQP through the pure-Rust `slsqp` crate (a translation of NLopt's), in every build.

use super::fd::Cache;
use super::{Differences, clamped, maybe_in_unit_box, widths};
use crate::optimiser::{Budget, LocalProblem, LocalResult, LocalStatus, Optimiser};
use slsqp::{FailStatus, StopTols, SuccessStatus, minimize};
use std::cell::RefCell;

/// SLSQP (Kraft's sequential least squares programming) from the pure-Rust `slsqp` crate: the
/// method of the `slsqp` backend without NLopt, so without CMake. By default it works in
/// coordinates scaled to the unit box (see `unit_box`), with gradients of the objective and
/// the constraints by forward differences of `fd_step` times each bound width (backward at
/// the upper bound; see `differences`); the run stops when a step is below `x_tol` times each width, when the
/// objective changes by less than `f_tol`, at the evaluation budget, the deadline or the stop
/// flag. Bounds are honoured strictly.
///
/// ```
/// use hardpoint_optim::{Budget, LocalProblem, Optimiser, SlsqpRs};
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
/// let r = SlsqpRs::default().minimise(&Toy, &[2.5, 0.1], &Budget::evals(1000));
/// assert!((r.x[0] - 0.5).abs() < 1e-5 && (r.x[1] - 1.5).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlsqpRs {
    /// Finite-difference step as a fraction of each variable's bound width.
    pub fd_step: f64,
    /// Step size (fraction of each bound width) that ends the run.
    pub x_tol: f64,
    /// Absolute objective change that ends the run.
    pub f_tol: f64,
    /// Run in coordinates scaled to the unit box (each free coordinate over its bound width)
    /// instead of the problem's own (mm). SLSQP's first quasi-Newton model is the identity
    /// Hessian: in millimetres that is a curvature of 1 per mm² against the objective's ~1e-4,
    /// so its first steps are tiny and runs stop on the objective tolerance far from a
    /// minimum. On `wide.toml` (200 starts) the median feasible run ends at 0.00026 scaled
    /// against 0.034 unscaled, for the same evaluations per run.
    pub unit_box: bool,
    /// How derivatives are approximated. Forward differences: with the unit box, the same
    /// designs as central ones (200 starts on `wide.toml`: best 0.000167 against 0.000170,
    /// median feasible run 0.00027 against 0.00023) from half the evaluations per gradient.
    pub differences: Differences,
}

impl Default for SlsqpRs {
    /// The settings of the NLopt `slsqp` backend.
    fn default() -> Self {
        SlsqpRs {
            fd_step: 1e-6,
            x_tol: 1e-4,
            f_tol: 1e-8,
            unit_box: true,
            differences: Differences::Forward,
        }
    }
}

impl Optimiser for SlsqpRs {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        maybe_in_unit_box(self.unit_box, problem, x0, |p, x0| self.run(p, x0, budget))
    }

    /// As the NLopt backend: 300 iterations' worth of evaluations with central differences
    /// (a point and its `2n`), 600 with forward ones.
    fn default_max_evals(&self, dim: usize) -> usize {
        300 * (2 * dim + 1)
    }
}

impl SlsqpRs {
    /// One run in the problem's own coordinates.
    fn run(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let m = problem.n_constraints();
        let w = widths(problem.lower(), problem.upper());
        let (lo, hi) = (problem.lower(), problem.upper());
        let cache = RefCell::new(Cache::new(problem, self.fd_step, self.differences, budget));
        let objective = |x: &[f64], grad: Option<&mut [f64]>, c: &mut &RefCell<Cache>| -> f64 {
            c.borrow_mut().objective(x, grad)
        };
        // One callback per constraint (the crate's interface); all read the cache. The crate
        // wants c(x) ≤ 0, the problem gives g(x) ≥ 0.
        let constraint = |k: usize| {
            move |x: &[f64], grad: Option<&mut [f64]>, c: &mut &RefCell<Cache>| -> f64 {
                let mut c = c.borrow_mut();
                c.at(x);
                if let Some(grad) = grad {
                    let n = grad.len();
                    for (o, j) in grad.iter_mut().zip(&c.jacobian()[k * n..(k + 1) * n]) {
                        *o = -j;
                    }
                }
                -c.g[k]
            }
        };
        let cons: Vec<_> = (0..m).map(constraint).collect();
        let bounds: Vec<(f64, f64)> = lo.iter().copied().zip(hi.iter().copied()).collect();
        let x0 = clamped(x0, lo, hi);
        let stop = StopTols {
            ftol_abs: self.f_tol,
            xtol_abs: w.iter().map(|wi| wi * self.x_tol).collect(),
            ..StopTols::default()
        };
        // The crate's own count is of its calls; the cache enforces the budget in
        // evaluations, so the crate's limit only has to be no tighter.
        let calls = budget.max_evals.clamp(1, i32::MAX as usize);
        let out = minimize(objective, &x0, &bounds, &cons, &cache, calls, Some(stop));
        let c = cache.into_inner();
        let status = c.budget_status().unwrap_or(match out {
            Ok((SuccessStatus::MaxEvalReached, _, _)) => LocalStatus::MaxEvals,
            Ok(_) => LocalStatus::Converged,
            Err((FailStatus::RoundoffLimited, _, _)) => LocalStatus::Converged,
            Err((FailStatus::ForcedStop, _, _)) => LocalStatus::Stopped,
            Err((e, _, _)) => LocalStatus::Failed(format!("{e:?}")),
        });
        c.ev.finish(status)
    }
}
