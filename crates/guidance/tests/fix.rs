//! The least-change fix on planted cases: a design meeting every limit, moved by a known
//! vector; the fix must restore every limit with a move no longer than that vector, verified
//! by evaluating the fixed design independently (`Analyser::position` in `support`).

mod support;

use hardpoint_guidance::Model;
use hardpoint_guidance::fix::{FixSettings, FixStatus, alone, fix};
use hardpoint_kinematics::{Hardpoint, Suspension};
use hardpoint_optim::{Problem, TermKey};

const WIDE: &str = "../../examples/vulpes-r/wide.toml";

/// The planted move: (point, axis, mm).
const PLANT: [(Hardpoint, usize, f64); 3] = [
    (Hardpoint::Uca3, 2, 0.6),
    (Hardpoint::Tr1, 2, -0.4),
    (Hardpoint::Lca3, 1, 0.5),
];

/// The wide problem re-centred on the suspension's own design `x₀`: each term's limits are a
/// band around its value at `x₀`, half as wide as the planted move changes it for the first
/// `tight` terms (so the planted design misses them) and twice as wide for the others (so it
/// meets them, not by far). Bounds ±20 mm around `x₀`. Returns the problem and the planted
/// design `x₀ + p` and `‖p‖`.
fn planted(tight: usize) -> (Problem, Vec<f64>, f64) {
    let mut problem = Problem::load(WIDE).unwrap();
    for v in &mut problem.variables {
        let x = problem.suspension.hardpoints[v.hardpoint][v.axis];
        (v.lower, v.upper) = (x - 20.0, x + 20.0);
    }
    let model = Model::of_problem(&problem).unwrap();
    let x0 = model.design();
    let mut x = x0.clone();
    for (p, axis, d) in PLANT {
        x[model.coordinate_index(p, axis).unwrap()] += d;
    }
    let norm = PLANT.iter().map(|p| p.2 * p.2).sum::<f64>().sqrt();
    let (v0, v1) = (model.values(&x0).unwrap(), model.values(&x).unwrap());
    for (i, t) in problem.terms.iter_mut().enumerate() {
        let change = (v1[i] - v0[i]).abs();
        let half = if i < tight {
            0.5 * change
        } else {
            2.0 * change + 1e-4
        };
        (t.min, t.max) = (Some(v0[i] - half), Some(v0[i] + half));
    }
    (problem, x, norm)
}

/// Each characteristic term of `problem` at design `x` (its free coordinates), evaluated by
/// `Analyser::position` on the suspension with those coordinates set: the largest violation.
fn independent_violation(problem: &Problem, x: &[f64]) -> f64 {
    let mut hp = problem.suspension.hardpoints;
    for (v, &xi) in problem.variables.iter().zip(x) {
        hp[v.hardpoint][v.axis] = xi;
    }
    let susp: Suspension = problem.suspension.with_hardpoints(hp);
    let mut worst = 0.0f64;
    for t in &problem.terms {
        let TermKey::Characteristic(c) = t.characteristic else {
            panic!("the wide problem has only corner characteristics");
        };
        let at = support::At {
            travel: t.position.travel(problem.travel),
            mode: problem.mode,
            at: problem.travel_at,
        };
        let value = support::characteristic_moved(&susp, Hardpoint::Lca1, 0, 0.0, c, at);
        worst = worst
            .max(t.min.map_or(0.0, |lo| lo - value))
            .max(t.max.map_or(0.0, |hi| value - hi));
    }
    worst
}

#[test]
fn planted_case_is_fixed_with_no_larger_move() {
    for tight in [1, 4, 21] {
        let (problem, planted_x, planted_norm) = planted(tight);
        assert!(
            independent_violation(&problem, &planted_x) > 1e-4,
            "{tight}"
        );
        let model = Model::of_problem(&problem).unwrap();
        let f = fix(&model, &planted_x, &FixSettings::default()).unwrap();
        assert_eq!(f.status, FixStatus::Fixed, "{tight}: {f:?}");
        assert!(
            f.norm <= planted_norm + 1e-9,
            "{tight}: {} > {planted_norm}",
            f.norm
        );
        let v = independent_violation(&problem, &f.x);
        assert!(v <= 1e-6, "{tight}: violation {v}");
        for (var, x) in problem.variables.iter().zip(&f.x) {
            assert!(var.lower <= *x && *x <= var.upper);
        }
        // The norm is that of the move.
        let norm = f.moved.iter().map(|d| d * d).sum::<f64>().sqrt();
        assert!((norm - f.norm).abs() < 1e-12);
    }
}

/// One violated limit (and the others met by far in the direction it takes): the least move is
/// the violation over the length of the term's gradient (first order, the gradient from the
/// support's central differences), to the second order of the move.
#[test]
fn one_violated_limit_moves_along_its_gradient() {
    let (problem, x, _) = planted(1);
    let model = Model::of_problem(&problem).unwrap();
    let f = fix(&model, &x, &FixSettings::default()).unwrap();
    let t = &problem.terms[0];
    let TermKey::Characteristic(c) = t.characteristic else {
        unreachable!()
    };
    let mut hp = problem.suspension.hardpoints;
    for (v, &xi) in problem.variables.iter().zip(&x) {
        hp[v.hardpoint][v.axis] = xi;
    }
    let susp = problem.suspension.with_hardpoints(hp);
    let at = support::At {
        travel: t.position.travel(problem.travel),
        mode: problem.mode,
        at: problem.travel_at,
    };
    let grad = problem
        .variables
        .iter()
        .map(|v| support::central(&susp, v.hardpoint, v.axis, c, at, 1e-3).powi(2))
        .sum::<f64>()
        .sqrt();
    let expected = f.violation_before / grad;
    assert!(
        (f.norm - expected).abs() < 0.02 * expected,
        "{} against {expected}",
        f.norm
    );
}

/// One violated limit: some single coordinate fixes it alone, with a move at least as long as
/// the full fix's.
#[test]
fn single_moves_that_fix_it_alone() {
    let (problem, x, _) = planted(1);
    let model = Model::of_problem(&problem).unwrap();
    let full = fix(&model, &x, &FixSettings::default()).unwrap();
    let singles = alone(&model, &x, &FixSettings::default()).unwrap();
    assert!(!singles.is_empty());
    for s in &singles {
        assert_eq!(s.fix.status, FixStatus::Fixed);
        assert!(
            s.fix.norm >= full.norm - 1e-6,
            "{}: {}",
            s.label,
            s.fix.norm
        );
        assert!(
            independent_violation(&problem, &s.fix.x) <= 1e-6,
            "{}",
            s.label
        );
        let moved = s.fix.moved.iter().filter(|d| **d != 0.0).count();
        assert!(moved <= 2, "{}", s.label);
    }
    assert!(singles.windows(2).all(|w| w[0].fix.norm <= w[1].fix.norm));
}

/// A heavier weight on a coordinate makes the fix move it less.
#[test]
fn weights_steer_the_move() {
    let (problem, x, _) = planted(4);
    let model = Model::of_problem(&problem).unwrap();
    let plain = fix(&model, &x, &FixSettings::default()).unwrap();
    let j = plain
        .moved
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .unwrap()
        .0;
    let mut weights = vec![1.0; x.len()];
    weights[j] = 10.0;
    let heavy = fix(
        &model,
        &x,
        &FixSettings {
            weights,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(heavy.status, FixStatus::Fixed);
    assert!(heavy.moved[j].abs() < plain.moved[j].abs());
}

/// Limits no move can meet (an empty band's two halves: camber down at most a and at least
/// a + 1 through two copies of the term): the fix says so and returns a change that violates
/// less than the start.
#[test]
fn infeasible_problem_gives_the_least_violating_change() {
    let (mut problem, x, _) = planted(1);
    let mut copy = problem.terms[0].clone();
    let v = Model::of_problem(&problem).unwrap().values(&x).unwrap()[0];
    problem.terms[0].max = Some(v - 0.5);
    problem.terms[0].min = None;
    copy.min = Some(v + 0.5);
    copy.max = None;
    problem.terms.push(copy);
    let model = Model::of_problem(&problem).unwrap();
    let f = fix(&model, &x, &FixSettings::default()).unwrap();
    assert_eq!(f.status, FixStatus::LeastViolating);
    assert!(f.violation <= f.violation_before);
    assert!(f.violation > 0.4);
}

#[test]
fn feasible_start_and_bad_input() {
    let (problem, x, _) = planted(1);
    let model = Model::of_problem(&problem).unwrap();
    let centre = model.design();
    let f = fix(&model, &centre, &FixSettings::default()).unwrap();
    assert_eq!(f.status, FixStatus::AlreadyFeasible);
    assert_eq!(f.norm, 0.0);
    let bad = |weights: Vec<f64>| FixSettings {
        weights,
        ..Default::default()
    };
    assert!(fix(&model, &x, &bad(vec![1.0; 3])).is_err());
    assert!(fix(&model, &x, &bad(vec![0.0; x.len()])).is_err());
    assert!(fix(&model, &x, &bad(vec![f64::NAN; x.len()])).is_err());
    assert!(fix(&model, &x[..3], &FixSettings::default()).is_err());
}
