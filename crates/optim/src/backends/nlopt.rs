//! NLopt's SLSQP and ISRES (cargo feature `nlopt`; NLopt's bundled build needs CMake).

use super::widths;
use crate::optimiser::{Budget, Evaluator, LocalProblem, LocalResult, LocalStatus, Optimiser};
use nlopt::{Algorithm, FailState, Nlopt, SuccessState, Target};
use std::cell::RefCell;
use std::time::Instant;

/// Objective, constraints and (for gradient methods) their central-difference derivatives at
/// the last point, so NLopt's separate objective and constraint callbacks cost one
/// evaluation (plus `2n` for derivatives).
///
/// NLopt's own evaluation limit counts its calls, not the `2n` evaluations of a gradient, so
/// the cache keeps the budget itself: once another point (or a whole gradient) would exceed
/// `max_evals`, it evaluates nothing more and answers with the last values and zero
/// derivatives, on which the method stops within a few calls (its step is zero); the result
/// is the best point evaluated, as always.
struct Cache<'a> {
    ev: Evaluator<'a>,
    max_evals: usize,
    /// The budget is spent: nothing more is evaluated.
    spent: bool,
    step: Vec<f64>,
    x: Vec<f64>,
    f: f64,
    g: Vec<f64>,
    /// Constraint Jacobian, row-major `m × n`, valid when `jac_at == x`.
    jac: Vec<f64>,
    jac_valid: bool,
}

impl<'a> Cache<'a> {
    fn new(problem: &'a dyn LocalProblem, fd_step: f64, max_evals: usize) -> Self {
        let n = problem.dim();
        let m = problem.n_constraints();
        let w = widths(problem.lower(), problem.upper());
        Cache {
            ev: Evaluator::new(problem),
            max_evals,
            spent: false,
            step: w.iter().map(|wi| wi * fd_step).collect(),
            x: vec![f64::NAN; n],
            f: 0.0,
            g: vec![0.0; m],
            jac: vec![0.0; m * n],
            jac_valid: false,
        }
    }

    /// Makes `x` the current point (evaluating it if it is new and the budget allows).
    fn at(&mut self, x: &[f64]) {
        if self.x.as_slice() != x {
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
    fn differentiate(&mut self, grad: &mut [f64]) {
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
}

fn status_of(r: &Result<(SuccessState, f64), (FailState, f64)>, c: &Cache) -> LocalStatus {
    match r {
        _ if c.spent || c.ev.evaluations >= c.max_evals => LocalStatus::MaxEvals,
        Ok((SuccessState::MaxEvalReached, _)) => LocalStatus::MaxEvals,
        Ok((SuccessState::MaxTimeReached, _)) => LocalStatus::Stopped,
        Ok(_) => LocalStatus::Converged,
        Err((FailState::RoundoffLimited, _)) => LocalStatus::Converged,
        Err((FailState::ForcedStop, _)) => LocalStatus::Stopped,
        Err((e, _)) => LocalStatus::Failed(format!("{e:?}")),
    }
}

/// Runs one NLopt algorithm on `problem` with the shared cache.
fn run_nlopt(
    algorithm: Algorithm,
    problem: &dyn LocalProblem,
    x0: &[f64],
    budget: &Budget,
    fd_step: f64,
    tune: impl FnOnce(&mut dyn FnMut(Setting)),
) -> LocalResult {
    let n = problem.dim();
    let m = problem.n_constraints();
    let cache = RefCell::new(Cache::new(problem, fd_step, budget.max_evals));
    let objective = |x: &[f64], grad: Option<&mut [f64]>, c: &mut &RefCell<Cache>| -> f64 {
        let mut c = c.borrow_mut();
        c.at(x);
        let f = c.f;
        if let Some(grad) = grad {
            c.differentiate(grad);
        }
        f
    };
    let mut opt = Nlopt::new(algorithm, n, objective, Target::Minimize, &cache);
    let _ = opt.set_lower_bounds(problem.lower());
    let _ = opt.set_upper_bounds(problem.upper());
    let constraints =
        |out: &mut [f64], x: &[f64], grad: Option<&mut [f64]>, c: &mut &RefCell<Cache>| {
            let mut c = c.borrow_mut();
            c.at(x);
            // NLopt wants fc(x) ≤ 0.
            for (o, g) in out.iter_mut().zip(&c.g) {
                *o = -g;
            }
            if let Some(grad) = grad {
                if !c.jac_valid {
                    let mut gf = vec![0.0; x.len()];
                    c.differentiate(&mut gf);
                }
                for (o, j) in grad.iter_mut().zip(&c.jac) {
                    *o = -j;
                }
            }
        };
    if m > 0 {
        let tol = vec![0.0; m];
        let _ = opt.add_inequality_mconstraint(m, constraints, &cache, &tol);
    }
    let _ = opt.set_maxeval(budget.max_evals.min(u32::MAX as usize) as u32);
    if let Some(d) = budget.deadline {
        let left = d.saturating_duration_since(Instant::now()).as_secs_f64();
        let _ = opt.set_maxtime(left.max(1e-3));
    }
    tune(&mut |s| match s {
        Setting::XtolAbs(v) => {
            let _ = opt.set_xtol_abs(&v);
        }
        Setting::FtolAbs(v) => {
            let _ = opt.set_ftol_abs(v);
        }
        Setting::Population(p) => {
            let _ = opt.set_population(p);
        }
    });
    let mut x: Vec<f64> = x0
        .iter()
        .enumerate()
        .map(|(i, v)| v.clamp(problem.lower()[i], problem.upper()[i]))
        .collect();
    let r = opt.optimize(&mut x);
    drop(opt);
    let c = cache.into_inner();
    let status = status_of(&r, &c);
    c.ev.finish(status)
}

enum Setting {
    XtolAbs(Vec<f64>),
    FtolAbs(f64),
    Population(usize),
}

/// NLopt's SLSQP (sequential least squares programming), with gradients of the objective and
/// the constraints by central differences of `fd_step` times each bound width (one-sided at
/// a bound). Bounds are honoured strictly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slsqp {
    /// Finite-difference step as a fraction of each variable's bound width.
    pub fd_step: f64,
    /// Step size (fraction of each bound width) that ends the run.
    pub x_tol: f64,
    /// Absolute objective change that ends the run.
    pub f_tol: f64,
}

impl Default for Slsqp {
    fn default() -> Self {
        Slsqp {
            fd_step: 1e-6,
            x_tol: 1e-4,
            f_tol: 1e-8,
        }
    }
}

impl Optimiser for Slsqp {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let w = widths(problem.lower(), problem.upper());
        let (x_tol, f_tol) = (self.x_tol, self.f_tol);
        run_nlopt(Algorithm::Slsqp, problem, x0, budget, self.fd_step, |set| {
            set(Setting::XtolAbs(w.iter().map(|wi| wi * x_tol).collect()));
            set(Setting::FtolAbs(f_tol));
        })
    }

    /// 300 iterations' worth of evaluations (a point and its `2n` for the gradient): on
    /// `wide.toml` no run from 300 random starts needs more (the longest took ~12,000).
    fn default_max_evals(&self, dim: usize) -> usize {
        300 * (2 * dim + 1)
    }
}

/// NLopt's ISRES (improved stochastic ranking evolution strategy), a global method; each
/// "local run" of the multi-start driver is one ISRES population run from the start point.
/// NLopt seeds it from its own generator (fixed by the driver's seed only when run on one
/// thread), so its results are not bit-reproducible across thread counts.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Isres {
    /// Population size (0: NLopt's default, 20 (n + 1)).
    pub population: usize,
}

impl Optimiser for Isres {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let pop = self.population;
        run_nlopt(Algorithm::Isres, problem, x0, budget, 1e-6, |set| {
            if pop > 0 {
                set(Setting::Population(pop));
            }
        })
    }

    fn default_max_evals(&self, dim: usize) -> usize {
        2000 * (dim + 1)
    }
}
