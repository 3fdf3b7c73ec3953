//! What a run does when its backend ends at an infeasible point: find the least violation
//! reachable from there.
//!
//! Local methods minimise the objective and treat infeasibility as something to get out of;
//! when no point meets every constraint (the narrow VulpesR problem), where they stop says
//! little about how close the problem can come. One more local run of the same backend makes
//! it say that: minimise `t + ε f(x)/max(1, |f₀|)` over `(x, t)` subject to `g_i(x) + t ≥ 0`
//! for every constraint, `0 ≤ t ≤ t₀`, from the run's point `x₀` and its violation `t₀`
//! (objective `f₀`). `t` is then the largest violation, in the units in which the
//! constraints are given (for the suspension problem, half-widths of each limit's band), and
//! `ε = 0.01` breaks ties between designs that violate as little: a design gives up at most
//! `ε` of violation per unit of objective.
//!
//! The result replaces the run's only if it violates less (or as little, within the
//! problem's tolerance, and scores better), judged on the problem itself, so a point the
//! problem cannot evaluate never wins.
//!
//! Measured on `narrow.toml` (100 starts, SLSQP): the least violation of the runs falls from
//! 1.27 to 0.820 band half-widths, and every run reaches 0.820 (the median was 8.9), for
//! 1.9× the evaluations. A second run minimising the objective with every constraint relaxed
//! by the `t` found gained as much objective as the tie-break for 2–5× more evaluations and
//! was not kept.

use crate::optimiser::{Budget, LocalProblem, LocalResult, Optimiser, scaled_violation};

/// Weight of the objective against the violation in the restoration run.
const TIE_BREAK: f64 = 0.01;

/// The run's result, or a less violating one found from it (see the module docs). The
/// restoration run gets `budget`, so a run may take up to twice its evaluations; the
/// evaluations of both are counted in the result.
pub(crate) fn restore(
    problem: &dyn LocalProblem,
    optimiser: &dyn Optimiser,
    result: LocalResult,
    budget: &Budget,
) -> LocalResult {
    let tol = problem.feasibility_tol();
    let mv = problem.max_violation(&result.x, &result.g);
    let t0 = scaled_violation(mv, &result.g);
    if mv <= tol || !t0.is_finite() || budget.expired() {
        return result;
    }
    let n = problem.dim();
    let least = LeastViolation::new(problem, t0, TIE_BREAK / result.f.abs().max(1.0));
    let mut z0 = result.x.clone();
    z0.push(t0);
    let r = optimiser.minimise(&least, &z0, budget);
    let evaluations = result.evaluations + r.evaluations + 1;
    // Judged on the problem itself: less violation by more than the tolerance, or as little
    // and a lower objective; a point it cannot evaluate (infinite violation) never wins.
    let x = r.x[..n].to_vec();
    let mut g = vec![0.0; problem.n_constraints()];
    let f = problem.evaluate(&x, &mut g);
    let t = scaled_violation(problem.max_violation(&x, &g), &g);
    let better = t.is_finite() && (t + tol < t0 || (t <= t0 + tol && f < result.f));
    let mut out = if better {
        LocalResult { x, f, g, ..result }
    } else {
        result
    };
    out.evaluations = evaluations;
    out
}

/// Variables `(x, t)`, objective `t + weight · f(x)`, constraints `g_i(x) + t ≥ 0`.
struct LeastViolation<'a> {
    inner: &'a dyn LocalProblem,
    weight: f64,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl<'a> LeastViolation<'a> {
    fn new(inner: &'a dyn LocalProblem, t0: f64, weight: f64) -> Self {
        let mut lower = inner.lower().to_vec();
        let mut upper = inner.upper().to_vec();
        lower.push(0.0);
        upper.push(t0);
        LeastViolation {
            inner,
            weight,
            lower,
            upper,
        }
    }
}

impl LocalProblem for LeastViolation<'_> {
    fn dim(&self) -> usize {
        self.lower.len()
    }
    fn n_constraints(&self) -> usize {
        self.inner.n_constraints()
    }
    fn lower(&self) -> &[f64] {
        &self.lower
    }
    fn upper(&self) -> &[f64] {
        &self.upper
    }
    fn evaluate(&self, z: &[f64], g: &mut [f64]) -> f64 {
        let (x, t) = z.split_at(z.len() - 1);
        let f = self.inner.evaluate(x, g);
        for gi in g.iter_mut() {
            *gi += t[0];
        }
        t[0] + self.weight * f
    }
    /// The inner problem's `evaluate_many` of the points' design parts, then as `evaluate`.
    fn evaluate_many(&self, zs: &[f64], fs: &mut [f64], gs: &mut [f64]) {
        let (d, m) = (self.lower.len(), self.inner.n_constraints());
        let n = d - 1;
        let xs: Vec<f64> = zs.chunks(d).flat_map(|z| z[..n].iter().copied()).collect();
        self.inner.evaluate_many(&xs, fs, gs);
        for (j, f) in fs.iter_mut().enumerate() {
            let t = zs[j * d + n];
            for gi in &mut gs[j * m..(j + 1) * m] {
                *gi += t;
            }
            *f = t + self.weight * *f;
        }
    }
    fn feasibility_tol(&self) -> f64 {
        self.inner.feasibility_tol()
    }
}
