//! A run that ends infeasible is followed by a least-violation run (`MultiStart::restore`).

use hardpoint_optim::{LocalProblem, MultiStart, Outcome, Problem, Registry, SuspensionProblem};
use hardpoint_optim::{Optimiser, multistart};
use std::sync::atomic::AtomicBool;

mod common;
use common::Toy;

/// x₀ ≥ 2 and x₀ ≤ 1 cannot both hold; min (x₁ − 1)² on [0, 3]². The least largest violation
/// is 0.5, at x₀ = 1.5, and among those points x₁ = 1 scores best.
struct Impossible;
impl LocalProblem for Impossible {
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
        &[3.0, 3.0]
    }
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        g[0] = x[0] - 2.0;
        g[1] = 1.0 - x[0];
        (x[1] - 1.0).powi(2)
    }
}

fn run(
    problem: &dyn LocalProblem,
    backend: &dyn Optimiser,
    starts: usize,
    restore: bool,
) -> Outcome {
    let cfg = MultiStart {
        max_starts: Some(starts),
        time_limit: None,
        threads: 2,
        seed: 5,
        restore,
        ..Default::default()
    };
    multistart(problem, backend, &cfg, &AtomicBool::new(false), &|_, _| {})
}

/// Whatever the backend, every run ends at the least violation, with the tie-break's best
/// objective among the least-violating points, and its evaluations include the restoration.
#[test]
fn every_run_of_an_impossible_problem_ends_at_the_least_violation() {
    for name in ["slsqp-rs", "cobyla"] {
        let b = Registry::builtin().create(name).unwrap();
        let restored = run(&Impossible, b.as_ref(), 4, true);
        let plain = run(&Impossible, b.as_ref(), 4, false);
        for r in &restored.runs {
            let p = plain.runs.iter().find(|p| p.start == r.start).unwrap();
            assert!(!r.feasible);
            let x = &r.result.x;
            assert!((r.max_violation - 0.5).abs() < 1e-4, "{name}: {r:?}");
            assert!((x[0] - 1.5).abs() < 1e-4, "{name}: {x:?}");
            assert!((x[1] - 1.0).abs() < 1e-2, "{name}: {x:?}");
            assert!(r.result.evaluations > p.result.evaluations, "{name}");
            assert!(r.max_violation <= p.max_violation + 1e-12, "{name}");
        }
    }
}

/// A feasible run is left as the backend returned it.
#[test]
fn feasible_runs_are_untouched() {
    let b = Registry::builtin().create("slsqp-rs").unwrap();
    let restored = run(&Toy, b.as_ref(), 3, true);
    let plain = run(&Toy, b.as_ref(), 3, false);
    assert!(restored.runs.iter().all(|r| r.feasible));
    for r in &restored.runs {
        let p = plain.runs.iter().find(|p| p.start == r.start).unwrap();
        assert_eq!(r.result, p.result);
    }
}

/// On the narrow VulpesR problem (its camber bands cannot be met) the default backend's
/// runs end far from the least violation; restored, each of them comes within a few per cent
/// of the least violation any method has found (0.820 band half-widths), none worse than
/// before.
#[test]
fn narrow_runs_reach_the_least_violation() {
    let p = Problem::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/narrow.toml"
    ))
    .unwrap();
    let sp = SuspensionProblem::new(&p).unwrap();
    let b = Registry::builtin().create("slsqp-rs").unwrap();
    let restored = run(&sp, b.as_ref(), 3, true);
    let plain = run(&sp, b.as_ref(), 3, false);
    for r in &restored.runs {
        let p = plain.runs.iter().find(|p| p.start == r.start).unwrap();
        assert!(r.scaled_violation <= p.scaled_violation + 1e-9);
        if r.scaled_violation.is_finite() {
            assert!(r.scaled_violation < 0.85, "{}", r.scaled_violation);
        }
    }
    let best = |o: &Outcome| o.runs[0].scaled_violation;
    assert!(best(&plain) > 1.0, "without restoration: {}", best(&plain));
}
