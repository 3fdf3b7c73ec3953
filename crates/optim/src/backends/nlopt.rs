//! NLopt's SLSQP and ISRES (cargo feature `nlopt`; NLopt's bundled build needs CMake).

use super::fd::Cache;
use super::{Differences, clamped, maybe_in_unit_box, widths};
use crate::optimiser::{Budget, LocalProblem, LocalResult, LocalStatus, Optimiser};
use nlopt::{Algorithm, FailState, Nlopt, SuccessState, Target};
use std::cell::RefCell;
use std::time::Instant;

fn status_of(r: &Result<(SuccessState, f64), (FailState, f64)>, c: &Cache) -> LocalStatus {
    if let Some(s) = c.budget_status() {
        return s;
    }
    match r {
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
    differences: Differences,
    tune: impl FnOnce(&mut dyn FnMut(Setting)),
) -> LocalResult {
    let n = problem.dim();
    let m = problem.n_constraints();
    let cache = RefCell::new(Cache::new(problem, fd_step, differences, budget));
    let objective = |x: &[f64], grad: Option<&mut [f64]>, c: &mut &RefCell<Cache>| -> f64 {
        c.borrow_mut().objective(x, grad)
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
                for (o, j) in grad.iter_mut().zip(c.jacobian()) {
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
    let mut x = clamped(x0, problem.lower(), problem.upper());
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

/// NLopt's SLSQP (sequential least squares programming), with the settings of
/// [`SlsqpRs`](crate::SlsqpRs) and the same runs: by default in coordinates scaled to the unit
/// box, gradients of the objective and the constraints by forward differences of `fd_step`
/// times each bound width (backward at the upper bound). Bounds are honoured strictly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slsqp {
    /// Finite-difference step as a fraction of each variable's bound width.
    pub fd_step: f64,
    /// Step size (fraction of each bound width) that ends the run.
    pub x_tol: f64,
    /// Absolute objective change that ends the run.
    pub f_tol: f64,
    /// Run in coordinates scaled to the unit box, as
    /// [`SlsqpRs::unit_box`](crate::SlsqpRs::unit_box).
    pub unit_box: bool,
    /// How derivatives are approximated, as
    /// [`SlsqpRs::differences`](crate::SlsqpRs::differences).
    pub differences: Differences,
}

impl Default for Slsqp {
    fn default() -> Self {
        Slsqp {
            fd_step: 1e-6,
            x_tol: 1e-4,
            f_tol: 1e-8,
            unit_box: true,
            differences: Differences::Forward,
        }
    }
}

impl Optimiser for Slsqp {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let run = |problem: &dyn LocalProblem, x0: &[f64]| {
            let w = widths(problem.lower(), problem.upper());
            let (x_tol, f_tol) = (self.x_tol, self.f_tol);
            run_nlopt(
                Algorithm::Slsqp,
                problem,
                x0,
                budget,
                self.fd_step,
                self.differences,
                |set| {
                    set(Setting::XtolAbs(w.iter().map(|wi| wi * x_tol).collect()));
                    set(Setting::FtolAbs(f_tol));
                },
            )
        };
        maybe_in_unit_box(self.unit_box, problem, x0, run)
    }

    /// 300 iterations' worth of evaluations with central differences (a point and its `2n`
    /// for the gradient), 600 with forward ones: on `wide.toml` no run from 300 random starts
    /// needed more (the longest took ~12,000 with central differences, unscaled).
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
        // No derivatives: the step and the differences are never used.
        run_nlopt(
            Algorithm::Isres,
            problem,
            x0,
            budget,
            1e-6,
            Differences::Forward,
            |set| {
                if pop > 0 {
                    set(Setting::Population(pop));
                }
            },
        )
    }

    fn default_max_evals(&self, dim: usize) -> usize {
        2000 * (dim + 1)
    }
}
