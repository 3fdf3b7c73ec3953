//! The point cache and finite-difference derivatives shared by the SLSQP backends (NLopt's
//! and the pure-Rust port) and ISRES.

use super::{Differences, widths};
use crate::optimiser::{Budget, Evaluator, LocalProblem, LocalStatus};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Objective, constraints and (for gradient methods) their finite-difference derivatives at
/// the last point, so separate objective and constraint callbacks cost one evaluation (plus
/// `n` or `2n` for derivatives).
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
    differences: Differences,
    x: Vec<f64>,
    f: f64,
    pub(crate) g: Vec<f64>,
    /// Constraint Jacobian, row-major `m × n`, valid when `jac_valid`.
    jac: Vec<f64>,
    jac_valid: bool,
    /// The points of a gradient (each `n` long, one after the other), their objectives and
    /// constraints (each `m` long): kept between gradients (no allocation per gradient).
    points: Vec<f64>,
    fs: Vec<f64>,
    gs: Vec<f64>,
}

impl<'a> Cache<'a> {
    /// A cache for `problem` with finite-difference steps of `fd_step` times each bound width.
    pub(crate) fn new(
        problem: &'a dyn LocalProblem,
        fd_step: f64,
        differences: Differences,
        budget: &Budget<'a>,
    ) -> Self {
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
            differences,
            x: vec![f64::NAN; n],
            f: 0.0,
            g: vec![0.0; m],
            jac: vec![0.0; m * n],
            jac_valid: false,
            points: Vec::new(),
            fs: Vec::new(),
            gs: Vec::new(),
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

    /// Finite differences of f (into `grad`) and of g (into the cache) at the current point,
    /// never from a point outside the box: forward, or backward where the forward step would
    /// leave it; central, or one-sided next to a bound.
    pub(crate) fn differentiate(&mut self, grad: &mut [f64]) {
        let n = self.x.len();
        let m = self.g.len();
        let cost = match self.differences {
            Differences::Forward => n,
            Differences::Central => 2 * n,
        };
        if self.spent || self.ev.evaluations + cost > self.max_evals {
            self.spent = true;
            grad.fill(0.0);
            self.jac.fill(0.0);
            self.jac_valid = true;
            return;
        }
        let problem = self.ev.problem();
        let (lo, hi) = (problem.lower(), problem.upper());
        // The ends of each difference, one of which may be x itself; then every point that is
        // not x evaluated in one call (in the order one call per point took: b, then a, per
        // coordinate), so that the problem can share work between them.
        let ends: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let (x, h) = (self.x[i], self.step[i]);
                match self.differences {
                    Differences::Forward if x + h <= hi[i] => (x, x + h),
                    Differences::Forward => ((x - h).max(lo[i]), x),
                    Differences::Central => ((x - h).max(lo[i]), (x + h).min(hi[i])),
                }
            })
            .collect();
        self.points.clear();
        for (i, &(a, b)) in ends.iter().enumerate() {
            let x = self.x[i];
            if b <= a {
                continue;
            }
            for end in [b, a] {
                if end != x {
                    self.points.extend_from_slice(&self.x);
                    let k = self.points.len() - n;
                    self.points[k + i] = end;
                }
            }
        }
        let k = self.points.len() / n.max(1);
        self.fs.resize(k, 0.0);
        self.gs.resize(k * m, 0.0);
        self.ev
            .eval_many(&mut self.points, &mut self.fs, &mut self.gs);
        let mut next = 0;
        for (i, &(a, b)) in ends.iter().enumerate() {
            let x = self.x[i];
            if b <= a {
                grad[i] = 0.0;
                for k in 0..m {
                    self.jac[k * n + i] = 0.0;
                }
                continue;
            }
            let mut take = |end: f64| -> (f64, usize) {
                if end == x {
                    (self.f, usize::MAX)
                } else {
                    next += 1;
                    (self.fs[next - 1], next - 1)
                }
            };
            let ((fb, jb), (fa, ja)) = (take(b), take(a));
            let g_of = |j: usize, k: usize| {
                if j == usize::MAX {
                    self.g[k]
                } else {
                    self.gs[j * m + k]
                }
            };
            let d = b - a;
            grad[i] = (fb - fa) / d;
            for k in 0..m {
                self.jac[k * n + i] = (g_of(jb, k) - g_of(ja, k)) / d;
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// f = x₀² + 3 x₀ x₁ + 2 x₁³, g = (x₀ − 2 x₁, x₀ x₁) on [0, 1]²; records every point.
    struct Poly(Mutex<Vec<Vec<f64>>>);
    impl LocalProblem for Poly {
        fn dim(&self) -> usize {
            2
        }
        fn n_constraints(&self) -> usize {
            2
        }
        fn lower(&self) -> &[f64] {
            &[0.0, 0.0]
        }
        fn upper(&self) -> &[f64] {
            &[1.0, 1.0]
        }
        fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
            self.0.lock().unwrap().push(x.to_vec());
            g[0] = x[0] - 2.0 * x[1];
            g[1] = x[0] * x[1];
            x[0] * x[0] + 3.0 * x[0] * x[1] + 2.0 * x[1].powi(3)
        }
    }

    /// Derivatives at `x` with `differences`: (∇f, the Jacobian, evaluations).
    fn derivatives(x: &[f64], differences: Differences) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
        let p = Poly(Mutex::new(Vec::new()));
        let mut c = Cache::new(&p, 1e-6, differences, &Budget::evals(100));
        let mut grad = vec![0.0; 2];
        c.objective(x, Some(&mut grad));
        let jac = c.jacobian().to_vec();
        drop(c);
        (grad, jac, p.0.into_inner().unwrap())
    }

    /// Both kinds match the exact derivatives, inside the box and at its upper bound (where
    /// the forward step turns backward and the central one one-sided), with n or 2n
    /// evaluations (less where the point itself is one end), none outside the box.
    #[test]
    fn differences_match_the_exact_derivatives_and_stay_in_the_box() {
        // (point, forward evaluations, central evaluations, central's tolerance: one-sided
        // at the bound, so first order there)
        let cases = [
            ([0.3, 0.6], 1 + 2, 1 + 4, 1e-8),
            ([0.3, 1.0], 1 + 2, 1 + 3, 1e-5),
        ];
        for (x, forward_evals, central_evals, central_tol) in cases {
            let exact_f = [2.0 * x[0] + 3.0 * x[1], 3.0 * x[0] + 6.0 * x[1] * x[1]];
            // Row-major m × n: ∂g₀/∂x = (1, −2), ∂g₁/∂x = (x₁, x₀).
            let exact_g = [1.0, -2.0, x[1], x[0]];
            for (d, evals, tol) in [
                (Differences::Forward, forward_evals, 1e-5),
                (Differences::Central, central_evals, central_tol),
            ] {
                let (grad, jac, seen) = derivatives(&x, d);
                assert_eq!(seen.len(), evals, "{d:?} at {x:?}");
                for p in &seen {
                    assert!(p.iter().all(|v| (0.0..=1.0).contains(v)), "{p:?} outside");
                }
                for (a, e) in grad.iter().zip(&exact_f).chain(jac.iter().zip(&exact_g)) {
                    assert!((a - e).abs() < tol, "{d:?} at {x:?}: {a} vs {e}");
                }
            }
        }
    }
}
