//! Nelder–Mead through argmin, with constraints as an exact penalty.

use super::widths;
use crate::optimiser::{Budget, Evaluator, LocalProblem, LocalResult, LocalStatus, Optimiser};
use argmin::core::{CostFunction, Error, Executor};
use std::cell::RefCell;

/// The Nelder–Mead simplex method (argmin's), for problems with constraints by the exact
/// penalty `f + penalty · Σ max(0, −g_i)`, with bounds by clamping every point into the box.
///
/// The first simplex spans `initial_step` times each variable's bound width from the start
/// point (reflected back into the box where it would leave it).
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
        NelderMead { initial_step: 0.1, penalty: 100.0, sd_tolerance: 1e-10 }
    }
}

struct Penalised<'a, 'b> {
    ev: &'b RefCell<Evaluator<'a>>,
    penalty: f64,
    budget: &'b Budget<'b>,
}

#[derive(Debug, thiserror::Error)]
#[error("budget")]
struct OutOfBudget;

impl CostFunction for Penalised<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, Error> {
        let mut ev = self.ev.borrow_mut();
        if ev.evaluations >= self.budget.max_evals || self.budget.expired() {
            return Err(OutOfBudget.into());
        }
        let f = ev.eval(x);
        let violation: f64 = ev.constraints().iter().map(|g| (-g).max(0.0)).sum();
        Ok(f + self.penalty * violation)
    }
}

impl Optimiser for NelderMead {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let (lo, hi) = (problem.lower(), problem.upper());
        let w = widths(lo, hi);
        let start: Vec<f64> = x0.iter().enumerate().map(|(i, x)| x.clamp(lo[i], hi[i])).collect();
        let mut simplex = vec![start.clone()];
        for i in 0..start.len() {
            let mut p = start.clone();
            let step = self.initial_step * w[i];
            p[i] = if p[i] + step <= hi[i] { p[i] + step } else { p[i] - step };
            simplex.push(p);
        }
        let ev = RefCell::new(Evaluator::new(problem));
        let cost = Penalised { ev: &ev, penalty: self.penalty, budget };
        let solver = argmin::solver::neldermead::NelderMead::new(simplex);
        let solver = match solver.with_sd_tolerance(self.sd_tolerance) {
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
                    TerminationStatus::Terminated(argmin::core::TerminationReason::MaxItersReached) => {
                        LocalStatus::MaxEvals
                    }
                    _ => LocalStatus::Converged,
                }
            }
            Err(e) if e.is::<OutOfBudget>() || e.downcast_ref::<OutOfBudget>().is_some() => {
                if budget.expired() { LocalStatus::Stopped } else { LocalStatus::MaxEvals }
            }
            Err(e) => LocalStatus::Failed(e.to_string()),
        };
        ev.into_inner().finish(status)
    }

    fn default_max_evals(&self, dim: usize) -> usize {
        200 * (dim + 1)
    }
}
