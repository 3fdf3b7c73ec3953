//! Test problems shared by the integration tests.

use hardpoint_optim::LocalProblem;

/// min (x−1)² + (y−2)²  s.t.  x + y ≤ 2, 0 ≤ x, y ≤ 3: optimum (0.5, 1.5), f = 0.5.
pub struct Toy;
impl LocalProblem for Toy {
    fn dim(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        1
    }
    fn lower(&self) -> &[f64] {
        &[0.0, 0.0]
    }
    fn upper(&self) -> &[f64] {
        &[3.0, 3.0]
    }
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        g[0] = 2.0 - x[0] - x[1];
        (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2)
    }
}
