//! COBYLA through the pure-Rust `cobyla` crate (a translation of NLopt's).

use super::{clamped, widths};
use crate::optimiser::{Budget, Evaluator, LocalProblem, LocalResult, LocalStatus, Optimiser};
use cobyla::{FailStatus, RhoBeg, StopTols, SuccessStatus, minimize};
use std::cell::RefCell;

/// COBYLA (Powell), the thesis's method.
///
/// The first step is `rho_begin` times each variable's bound width; the run stops when the
/// steps fall below `x_tol` times the width, when the objective changes by less than
/// `f_tol`, or at the evaluation budget. Bounds are honoured by the method (NLopt clamps
/// every trial point) and again by [`Evaluator`].
///
/// ```
/// use hardpoint_optim::{Budget, Cobyla, LocalProblem, Optimiser};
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
/// // A finer final step than the default 1e-3 of the bound width.
/// let cobyla = Cobyla { x_tol: 1e-6, ..Cobyla::default() };
/// let r = cobyla.minimise(&Toy, &[0.0, 0.0], &Budget::evals(500));
/// assert!((r.x[0] - 0.5).abs() < 1e-4 && (r.x[1] - 1.5).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cobyla {
    /// Initial step as a fraction of each variable's bound width.
    pub rho_begin: f64,
    /// Final step as a fraction of each variable's bound width.
    pub x_tol: f64,
    /// Absolute objective change that ends the run.
    pub f_tol: f64,
}

impl Default for Cobyla {
    fn default() -> Self {
        Cobyla {
            rho_begin: 0.1,
            // 0.1 mm on a 100 mm bound: finer than hardpoints are built, and it halves the
            // evaluations of a run compared with 1e-4 (measured on the wide problem).
            x_tol: 1e-3,
            f_tol: 1e-9,
        }
    }
}

struct State<'a> {
    ev: Evaluator<'a>,
    /// Largest excursion of the last point outside the box, relative to the bound width.
    excursion: f64,
}

impl Optimiser for Cobyla {
    fn minimise(&self, problem: &dyn LocalProblem, x0: &[f64], budget: &Budget) -> LocalResult {
        let n = problem.dim();
        let m = problem.n_constraints();
        let w = widths(problem.lower(), problem.upper());
        let (lo, hi) = (problem.lower(), problem.upper());
        // NLopt's COBYLA models each finite bound as a constraint of its own (2n of them, each
        // adding O(n²) work per iteration). Instead the box is one extra constraint, the
        // largest relative excursion, and every point is clamped into the box before it is
        // evaluated, so the problem is never evaluated outside its bounds.
        let bounds = vec![(f64::NEG_INFINITY, f64::INFINITY); n];
        let state = RefCell::new(State {
            ev: Evaluator::new(problem),
            excursion: 0.0,
        });
        // The objective evaluates the problem; the constraints (called right after, at the
        // same point) read the cached values. The port has no forced stop, so a run always
        // finishes (within its evaluation budget, a few milliseconds); the multi-start driver
        // checks the deadline between runs.
        let objective = |x: &[f64], s: &mut &RefCell<State>| -> f64 {
            let mut st = s.borrow_mut();
            st.excursion = x
                .iter()
                .enumerate()
                .map(|(i, &v)| (lo[i] - v).max(v - hi[i]).max(0.0) / w[i])
                .fold(0.0, f64::max);
            st.ev.eval(x)
        };
        let constraint = |i: usize| {
            move |_x: &[f64], s: &mut &RefCell<State>| -> f64 {
                let st = s.borrow();
                if i < m {
                    st.ev.constraints()[i]
                } else {
                    -st.excursion
                }
            }
        };
        let cons: Vec<_> = (0..=m).map(constraint).collect();
        let stop = StopTols {
            ftol_abs: self.f_tol,
            xtol_abs: w.iter().map(|wi| wi * self.x_tol).collect(),
            ..StopTols::default()
        };
        let max_evals = budget.max_evals.max(n + 2);
        let x0 = clamped(x0, lo, hi);
        let out = minimize(
            objective,
            &x0,
            &bounds,
            &cons,
            &state,
            max_evals,
            RhoBeg::Set(w.iter().map(|wi| wi * self.rho_begin).collect()),
            Some(stop),
        );
        let st = state.into_inner();
        let status = match out {
            _ if st.ev.evaluations >= max_evals => LocalStatus::MaxEvals,
            Ok((SuccessStatus::MaxEvalReached, _, _)) => LocalStatus::MaxEvals,
            Ok(_) => LocalStatus::Converged,
            // Round-off at a tiny step is how this port reports convergence more often than not.
            Err((FailStatus::RoundoffLimited, _, _)) => LocalStatus::Converged,
            Err((e, _, _)) => LocalStatus::Failed(format!("{e:?}")),
        };
        st.ev.finish(status)
    }

    fn default_max_evals(&self, dim: usize) -> usize {
        100 * (dim + 1)
    }
}
