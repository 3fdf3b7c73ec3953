//! Test problems and example files shared by the integration tests.
// Each test file uses the part it needs.
#![allow(dead_code)]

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

/// The shipped file `name` of the VulpesR example.
pub fn example(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/vulpes-r")
        .join(name)
}

/// `text` written as `p.toml` into a new temporary folder beside copies of the example's
/// files `siblings` (which it names), and its path; the folder lives as long as the guard.
pub fn beside_examples(text: &str, siblings: &[&str]) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    for f in siblings {
        std::fs::copy(example(f), dir.path().join(f)).unwrap();
    }
    let path = dir.path().join("p.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}
