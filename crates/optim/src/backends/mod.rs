//! The built-in local backends.

mod cobyla;
mod fd;
mod nelder_mead;
#[cfg(feature = "nlopt")]
pub mod nlopt;
mod slsqp;

pub use self::cobyla::Cobyla;
pub use self::nelder_mead::NelderMead;
pub use self::slsqp::SlsqpRs;

use crate::optimiser::{LocalProblem, LocalResult};

/// How the gradient-based backends approximate derivatives.
///
/// ```
/// use hardpoint_optim::{SlsqpRs, backends::Differences};
/// // Central differences: twice the evaluations per gradient, error O(h²) instead of O(h).
/// let slsqp = SlsqpRs { differences: Differences::Central, ..SlsqpRs::default() };
/// assert_ne!(slsqp, SlsqpRs::default());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Differences {
    /// `(f(x + h) − f(x)) / h` (backward at the upper bound): `n` evaluations per gradient.
    Forward,
    /// `(f(x + h) − f(x − h)) / 2h` (one-sided at a bound): `2n` evaluations per gradient.
    Central,
}

/// Per-variable widths of the bounds (1 where a variable's bounds coincide).
pub(crate) fn widths(lower: &[f64], upper: &[f64]) -> Vec<f64> {
    lower
        .iter()
        .zip(upper)
        .map(|(l, u)| if u > l { u - l } else { 1.0 })
        .collect()
}

/// `x` clamped into `[lower, upper]`, coordinate by coordinate (a start point given outside the
/// box starts on its boundary).
pub(crate) fn clamped(x: &[f64], lower: &[f64], upper: &[f64]) -> Vec<f64> {
    x.iter()
        .zip(lower.iter().zip(upper))
        .map(|(v, (l, u))| v.clamp(*l, *u))
        .collect()
}

/// Runs a local method on `problem`, seen in coordinates scaled to the unit box
/// ([`UnitBox`]) when `unit_box`, and maps its result back: `run` gets the problem it is to
/// solve and its start point.
pub(crate) fn maybe_in_unit_box(
    unit_box: bool,
    problem: &dyn LocalProblem,
    x0: &[f64],
    run: impl FnOnce(&dyn LocalProblem, &[f64]) -> LocalResult,
) -> LocalResult {
    if !unit_box {
        return run(problem, x0);
    }
    let unit = UnitBox::new(problem);
    let mut r = run(
        &unit,
        &unit.to_u(&clamped(x0, problem.lower(), problem.upper())),
    );
    let u = std::mem::take(&mut r.x);
    r.x = unit.with_x(&u, <[f64]>::to_vec);
    r
}

/// A problem seen in coordinates scaled to the unit box: `u ∈ [0, 1]ⁿ` and `x = lower + u ·
/// width` (clamped into the bounds, so that rounding never leaves them). Same evaluations,
/// other units: what a method that assumes unit scales (SLSQP's first quasi-Newton model is
/// the identity) sees as well-scaled variables.
struct UnitBox<'a> {
    inner: &'a dyn LocalProblem,
    width: Vec<f64>,
    zeros: Vec<f64>,
    ones: Vec<f64>,
}

impl<'a> UnitBox<'a> {
    fn new(inner: &'a dyn LocalProblem) -> Self {
        let n = inner.dim();
        UnitBox {
            width: widths(inner.lower(), inner.upper()),
            inner,
            zeros: vec![0.0; n],
            ones: vec![1.0; n],
        }
    }

    /// `f` of the inner problem's point at `u` (on the stack for up to 32 variables).
    #[inline]
    fn with_x<R>(&self, u: &[f64], f: impl FnOnce(&[f64]) -> R) -> R {
        let (lo, hi) = (self.inner.lower(), self.inner.upper());
        let (mut stack, mut heap) = ([0.0; 32], Vec::new());
        let x = if u.len() <= stack.len() {
            &mut stack[..u.len()]
        } else {
            heap.resize(u.len(), 0.0);
            &mut heap[..]
        };
        for (i, xi) in x.iter_mut().enumerate() {
            *xi = (lo[i] + u[i] * self.width[i]).clamp(lo[i], hi[i]);
        }
        f(x)
    }

    /// The unit-box point of `x` (inside the bounds).
    fn to_u(&self, x: &[f64]) -> Vec<f64> {
        let lo = self.inner.lower();
        x.iter()
            .enumerate()
            .map(|(i, xi)| ((xi - lo[i]) / self.width[i]).clamp(0.0, 1.0))
            .collect()
    }
}

impl LocalProblem for UnitBox<'_> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn n_constraints(&self) -> usize {
        self.inner.n_constraints()
    }
    fn lower(&self) -> &[f64] {
        &self.zeros
    }
    fn upper(&self) -> &[f64] {
        &self.ones
    }
    fn evaluate(&self, u: &[f64], g: &mut [f64]) -> f64 {
        self.with_x(u, |x| self.inner.evaluate(x, g))
    }
    /// The inner problem's `evaluate_many` of the points, each mapped as in `evaluate`.
    fn evaluate_many(&self, us: &[f64], fs: &mut [f64], gs: &mut [f64]) {
        let (lo, hi) = (self.inner.lower(), self.inner.upper());
        let n = lo.len();
        let mut xs = vec![0.0; us.len()];
        for (x, u) in xs.chunks_exact_mut(n.max(1)).zip(us.chunks_exact(n.max(1))) {
            for i in 0..n {
                x[i] = (lo[i] + u[i] * self.width[i]).clamp(lo[i], hi[i]);
            }
        }
        self.inner.evaluate_many(&xs, fs, gs);
    }
    fn max_violation(&self, u: &[f64], g: &[f64]) -> f64 {
        self.with_x(u, |x| self.inner.max_violation(x, g))
    }
    fn feasibility_tol(&self) -> f64 {
        self.inner.feasibility_tol()
    }
}
