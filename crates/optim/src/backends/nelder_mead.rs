//! Nelder–Mead through argmin, with constraints as an exact penalty.

use crate::optimiser::{Budget, Evaluator, LocalProblem, LocalResult, LocalStatus, Optimiser};
use argmin::core::{CostFunction, Error, Executor};
use std::cell::{Cell, RefCell};

/// The Nelder–Mead simplex method (argmin's), for problems with constraints by the exact
/// penalty `f + penalty · Σ max(0, −g_i)`, with bounds by the transformation
/// `x = l + (u − l)(1 + sin z)/2`: the simplex moves freely in `z` and every point it
/// evaluates lies in the box (a clamped simplex would collapse onto the bound).
///
/// The first simplex spans `initial_step` radians in each transformed variable from the start
/// point.
///
/// ```
/// use hardpoint_optim::{Budget, LocalProblem, NelderMead, Optimiser};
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
/// let r = NelderMead::default().minimise(&Toy, &[0.0, 0.0], &Budget::evals(2000));
/// assert!((r.x[0] - 0.5).abs() < 1e-3 && (r.x[1] - 1.5).abs() < 1e-3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NelderMead {
    /// Size of the first simplex as a fraction of each variable's bound width.
    pub initial_step: f64,
    /// Penalty factor on the sum of constraint violations.
    pub penalty: f64,
    /// Standard deviation of the simplex's values that ends the run.
    pub sd_tolerance: f64,
}

impl Default for NelderMead {
    fn default() -> Self {
        NelderMead {
            initial_step: 0.1,
            penalty: 1000.0,
            sd_tolerance: 1e-10,
        }
    }
}

/// The box transformation: `z ↦ x`, and its inverse for the start point.
struct BoxMap<'a> {
    lo: &'a [f64],
    hi: &'a [f64],
}

impl BoxMap<'_> {
    fn to_x(&self, z: &[f64], x: &mut [f64]) {
        for i in 0..z.len() {
            x[i] = self.lo[i] + (self.hi[i] - self.lo[i]) * 0.5 * (1.0 + z[i].sin());
        }
    }

    fn to_z(&self, x: &[f64]) -> Vec<f64> {
        (0..x.len())
            .map(|i| {
                let w = self.hi[i] - self.lo[i];
                if w > 0.0 {
                    (2.0 * (x[i] - self.lo[i]) / w - 1.0)
                        .clamp(-1.0, 1.0)
                        .asin()
                } else {
                    0.0
                }
            })
            .collect()
    }
}

struct Penalised<'a, 'b> {
    ev: &'b RefCell<Evaluator<'a>>,
    map: BoxMap<'b>,
    x: RefCell<Vec<f64>>,
    penalty: f64,
    budget: &'b Budget<'b>,
    /// Calls of `cost` so far, and how many of the first ones are argmin's evaluation of the
    /// initial simplex.
    calls: Cell<usize>,
    simplex: usize,
}

#[derive(Debug, thiserror::Error)]
#[error("budget")]
struct OutOfBudget;

impl CostFunction for Penalised<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, z: &Vec<f64>) -> Result<f64, Error> {
        let mut ev = self.ev.borrow_mut();
        let call = self.calls.get();
        self.calls.set(call + 1);
        if ev.evaluations >= self.budget.max_evals || self.budget.expired() {
            // argmin's Nelder–Mead unwraps the costs of its initial simplex (it would panic on
            // the error): a vertex past the budget there gets an infinite cost without being
            // evaluated (so it is never a result), and the run ends at its first step.
            return if call < self.simplex {
                Ok(f64::INFINITY)
            } else {
                Err(OutOfBudget.into())
            };
        }
        let mut x = self.x.borrow_mut();
        self.map.to_x(z, &mut x);
        let f = ev.eval(&x);
        let violation: f64 = ev.constraints().iter().map(|g| (-g).max(0.0)).sum();
        Ok(f + self.penalty * violation)
    }
}

impl Optimiser for NelderMead {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let (lo, hi) = (problem.lower(), problem.upper());
        let map = BoxMap { lo, hi };
        let start = map.to_z(x0);
        let mut simplex = vec![start.clone()];
        for i in 0..start.len() {
            let mut p = start.clone();
            // Step towards the middle of the box, where the map is not flat.
            p[i] += if p[i] > 0.0 {
                -self.initial_step
            } else {
                self.initial_step
            };
            simplex.push(p);
        }
        let ev = RefCell::new(Evaluator::new(problem));
        let cost = Penalised {
            ev: &ev,
            map,
            x: RefCell::new(vec![0.0; x0.len()]),
            penalty: self.penalty,
            budget,
            calls: Cell::new(0),
            simplex: simplex.len(),
        };
        // Adaptive coefficients for the dimension (Gao & Han 2012): the classic ones stall in
        // 20 dimensions. argmin caps the contraction coefficient at 0.5.
        let nf = start.len().max(2) as f64;
        let solver = argmin::solver::neldermead::NelderMead::new(simplex)
            .with_alpha(1.0)
            .and_then(|s| s.with_gamma(1.0 + 2.0 / nf))
            .and_then(|s| s.with_rho((0.75 - 1.0 / (2.0 * nf)).min(0.5)))
            .and_then(|s| s.with_sigma(1.0 - 1.0 / nf))
            .and_then(|s| s.with_sd_tolerance(self.sd_tolerance));
        let solver = match solver {
            Ok(s) => s,
            Err(e) => return ev.into_inner().finish(LocalStatus::Failed(e.to_string())),
        };
        let max_iters = budget.max_evals as u64;
        let run = Executor::new(cost, solver)
            .configure(|state| state.max_iters(max_iters))
            .run();
        let status = match run {
            Ok(res) => {
                use argmin::core::TerminationStatus;
                match res.state().termination_status {
                    TerminationStatus::Terminated(
                        argmin::core::TerminationReason::MaxItersReached,
                    ) => LocalStatus::MaxEvals,
                    _ => LocalStatus::Converged,
                }
            }
            Err(e) if e.is::<OutOfBudget>() || e.downcast_ref::<OutOfBudget>().is_some() => {
                if budget.expired() {
                    LocalStatus::Stopped
                } else {
                    LocalStatus::MaxEvals
                }
            }
            Err(e) => LocalStatus::Failed(e.to_string()),
        };
        ev.into_inner().finish(status)
    }

    fn default_max_evals(&self, dim: usize) -> usize {
        200 * (dim + 1)
    }
}
