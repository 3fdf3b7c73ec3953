//! The point cache and central-difference derivatives shared by the SLSQP backends (NLopt's
//! and the pure-Rust port) and ISRES.

use super::widths;
use crate::optimiser::{Budget, Evaluator, LocalProblem, LocalStatus};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Objective, constraints and (for gradient methods) their central-difference derivatives at
/// the last point, so separate objective and constraint callbacks cost one evaluation (plus
/// `2n` for derivatives).
///
/// The methods count their calls, not the `2n` evaluations of a gradient, and the pure-Rust
/// port has no forced stop, so the cache keeps the budget itself: once another point (or a
/// whole gradient) would exceed `max_evals`, or the deadline has passed or the stop flag is
/// set when a new point comes, it evaluates nothing more and answers with the last values and
/// zero derivatives, on which the method stops within a few calls (its step is zero); the
/// result is the best point evaluated, as always.
pub(crate) struct Cache<'a> {
    pub(crate) ev: Evaluator<'a>,
    max_evals: usize,
    deadline: Option<Instant>,
    stop: Option<&'a AtomicBool>,
    /// The budget is spent: nothing more is evaluated.
    spent: bool,
    /// The deadline passed or the stop flag was set (then `spent` too).
    expired: bool,
    step: Vec<f64>,
    x: Vec<f64>,
    f: f64,
    pub(crate) g: Vec<f64>,
    /// Constraint Jacobian, row-major `m × n`, valid when `jac_valid`.
    jac: Vec<f64>,
    jac_valid: bool,
}

impl<'a> Cache<'a> {
    /// A cache for `problem` with finite-difference steps of `fd_step` times each bound width.
    pub(crate) fn new(problem: &'a dyn LocalProblem, fd_step: f64, budget: &Budget<'a>) -> Self {
        let n = problem.dim();
        let m = problem.n_constraints();
        let w = widths(problem.lower(), problem.upper());
        Cache {
            ev: Evaluator::new(problem),
            max_evals: budget.max_evals,
            deadline: budget.deadline,
            stop: budget.stop,
            spent: false,
            expired: false,
            step: w.iter().map(|wi| wi * fd_step).collect(),
            x: vec![f64::NAN; n],
            f: 0.0,
            g: vec![0.0; m],
            jac: vec![0.0; m * n],
            jac_valid: false,
        }
    }

    /// Whether the deadline has passed or the stop flag is set (checked once per new point:
    /// a clock read per evaluation would cost a few per cent of it).
    fn expired_now(&self) -> bool {
        self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
            || self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// Makes `x` the current point (evaluating it if it is new and the budget allows).
    pub(crate) fn at(&mut self, x: &[f64]) {
        if self.x.as_slice() != x {
            if !self.spent && self.expired_now() {
                self.expired = true;
                self.spent = true;
            }
            if self.spent || self.ev.evaluations >= self.max_evals {
                self.spent = true;
                self.jac_valid = false;
                return;
            }
            self.x.copy_from_slice(x);
            self.f = self.ev.eval(x);
            self.g.copy_from_slice(self.ev.constraints());
            self.jac_valid = false;
        }
    }

    /// Central differences of f (into `grad`) and of g (into the cache) at the current point;
    /// one-sided next to a bound, so no point outside the box is evaluated.
    pub(crate) fn differentiate(&mut self, grad: &mut [f64]) {
        let n = self.x.len();
        let m = self.g.len();
        if self.spent || self.ev.evaluations + 2 * n > self.max_evals {
            self.spent = true;
            grad.fill(0.0);
            self.jac.fill(0.0);
            self.jac_valid = true;
            return;
        }
        let problem = self.ev.problem();
        let (lo, hi) = (problem.lower(), problem.upper());
        let mut xp = self.x.clone();
        let mut gp = vec![0.0; m];
        for i in 0..n {
            let h = self.step[i];
            let (a, b) = ((self.x[i] - h).max(lo[i]), (self.x[i] + h).min(hi[i]));
            if b <= a {
                grad[i] = 0.0;
                for k in 0..m {
                    self.jac[k * n + i] = 0.0;
                }
                continue;
            }
            xp[i] = b;
            let fb = self.ev.eval(&xp);
            gp.copy_from_slice(self.ev.constraints());
            xp[i] = a;
            let fa = self.ev.eval(&xp);
            let ga = self.ev.constraints();
            xp[i] = self.x[i];
            let d = b - a;
            grad[i] = (fb - fa) / d;
            for k in 0..m {
                self.jac[k * n + i] = (gp[k] - ga[k]) / d;
            }
        }
        self.jac_valid = true;
    }

    /// The objective at `x` (evaluating it if it is new) and, when asked, its gradient (with
    /// the constraints' Jacobian): what the methods' objective callback answers.
    pub(crate) fn objective(&mut self, x: &[f64], grad: Option<&mut [f64]>) -> f64 {
        self.at(x);
        if let Some(grad) = grad {
            self.differentiate(grad);
        }
        self.f
    }

    /// The constraints' Jacobian at the current point, row-major `m × n` (differentiating
    /// first if it is not valid there).
    pub(crate) fn jacobian(&mut self) -> &[f64] {
        if !self.jac_valid {
            let mut gf = vec![0.0; self.x.len()];
            self.differentiate(&mut gf);
        }
        &self.jac
    }

    /// How the run ended if the cache ended it: `Stopped` at the deadline or the stop flag,
    /// `MaxEvals` when the budget is spent; `None` if the method stopped on its own.
    pub(crate) fn budget_status(&self) -> Option<LocalStatus> {
        if self.expired {
            Some(LocalStatus::Stopped)
        } else if self.spent || self.ev.evaluations >= self.max_evals {
            Some(LocalStatus::MaxEvals)
        } else {
            None
        }
    }
}
