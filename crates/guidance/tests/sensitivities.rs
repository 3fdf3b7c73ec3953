//! The Jacobian against independent central differences of `Analyser::position`, and against
//! derivatives worked by hand.

mod support;

use hardpoint_guidance::{Model, directions, jacobian, rank};
use hardpoint_kinematics::{Hardpoint, Suspension};
use hardpoint_optim::{PositionSpec, Problem, TermKey};

const SUSPENSION: &str = "../../examples/vulpes-r/suspension.toml";
const WIDE: &str = "../../examples/vulpes-r/wide.toml";

/// Every characteristic at down, reference and up with respect to all 30 coordinates agrees
/// with a plain central difference (h = 1e-3 mm) to 1e-6 of the derivative (or of the row's
/// largest derivative times 1e-3, for derivatives that are zero), plus the central
/// difference's own truncation estimate (which matters only for the side-view swing arm,
/// whose arms are nearly parallel: its length changes by a tenth of itself per mm).
#[test]
fn suspension_jacobian_matches_central_differences() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = Model::of_suspension(&susp).unwrap();
    let j = jacobian(&model, &model.design()).unwrap();
    let a = susp.analysis;
    let coords = support::coordinates();
    assert_eq!(model.coordinates().len(), coords.len());
    let mut checked = 0;
    for (i, term) in model.terms().iter().enumerate() {
        let TermKey::Characteristic(c) = term.characteristic else {
            continue;
        };
        let travel = term.position.travel(a.travel);
        let reference: Vec<(f64, f64)> = coords
            .iter()
            .map(|&(p, axis)| {
                let at = support::At {
                    travel,
                    mode: a.mode,
                    at: a.travel_at,
                };
                support::central_with_error(&susp, p, axis, c, at, 1e-3)
            })
            .collect();
        let row_max = reference.iter().fold(0.0f64, |m, v| m.max(v.0.abs()));
        for (k, &(r, err)) in reference.iter().enumerate() {
            let got = j.d[i][k];
            let tol = (1e-6 * r.abs().max(1e-3 * row_max)).max(1e-10) + err;
            assert!(
                (got - r).abs() <= tol,
                "{} w.r.t. {}: {got} against {r}",
                term.label(),
                model.coordinates()[k].label()
            );
            checked += 1;
        }
    }
    assert!(checked >= 17 * 3 * 30, "{checked}");
}

/// The ride characteristics of the example's pushrod, rocker, damper and bar with respect to
/// all 30 coordinates agree with central differences of `Analyser::ride` in the same way.
#[test]
fn ride_jacobian_matches_central_differences() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = Model::of_suspension(&susp).unwrap();
    let j = jacobian(&model, &model.design()).unwrap();
    let a = susp.analysis;
    let mut checked = 0;
    for (i, term) in model.terms().iter().enumerate() {
        let TermKey::Ride(r) = term.characteristic else {
            continue;
        };
        let at = support::At {
            travel: term.position.travel(a.travel),
            mode: a.mode,
            at: a.travel_at,
        };
        let reference: Vec<(f64, f64)> = support::coordinates()
            .into_iter()
            .map(|(p, axis)| support::central_ride_with_error(&susp, p, axis, r, at, 1e-3))
            .collect();
        let row_max = reference.iter().fold(0.0f64, |m, v| m.max(v.0.abs()));
        for (k, &(d, err)) in reference.iter().enumerate() {
            let tol = (1e-6 * d.abs().max(1e-3 * row_max)).max(1e-10) + err;
            assert!(
                (j.d[i][k] - d).abs() <= tol,
                "{} w.r.t. {}: {} against {d}",
                term.label(),
                model.coordinates()[k].label(),
                j.d[i][k]
            );
            checked += 1;
        }
    }
    assert!(checked >= 30 * 30, "{checked}");
}

/// By hand: `lca3_wcn_distance = (LCA3 − WCN)·a` with `a` the unit spin axis (WCN − SPN)
/// outboard, on the rigid upright, so at every position its derivative with respect to LCA3
/// is `a` in the file's frame, and it does not depend on the inner pivots.
#[test]
fn rigid_upright_distance_by_hand() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = Model::of_suspension(&susp).unwrap();
    let j = jacobian(&model, &model.design()).unwrap();
    let hp = susp.hardpoints;
    let axis = (hp[Hardpoint::Wcn] - hp[Hardpoint::Spn]).normalize();
    for (i, term) in model.terms().iter().enumerate() {
        if term.characteristic.key() != "lca3_wcn_distance" {
            continue;
        }
        for k in 0..3 {
            let col = model.coordinate_index(Hardpoint::Lca3, k).unwrap();
            assert!(
                (j.d[i][col] - axis[k]).abs() < 1e-9,
                "{} / LCA3[{k}]: {} against {}",
                term.label(),
                j.d[i][col],
                axis[k]
            );
            let pivot = model.coordinate_index(Hardpoint::Lca1, k).unwrap();
            assert!(j.d[i][pivot].abs() < 1e-9);
        }
    }
}

/// The wide problem's 21 terms with respect to its 20 free coordinates match central
/// differences of `Analyser::position`; the pairs are the sums of their coordinates; the
/// decomposition reproduces the scaled Jacobian.
#[test]
fn wide_problem_jacobian_ranking_and_decomposition() {
    let problem = Problem::load(WIDE).unwrap();
    let model = Model::of_problem(&problem).unwrap();
    let j = jacobian(&model, &model.design()).unwrap();
    assert_eq!((j.d.len(), j.d[0].len()), (21, 20));
    let susp = &problem.suspension;
    for (i, term) in model.terms().iter().enumerate() {
        let TermKey::Characteristic(c) = term.characteristic else {
            continue;
        };
        let travel = term.position.travel(problem.travel);
        for (k, v) in model.coordinates().iter().enumerate() {
            let (r, err) = support::central_with_error(
                susp,
                v.hardpoint,
                v.axis,
                c,
                support::At {
                    travel,
                    mode: problem.mode,
                    at: problem.travel_at,
                },
                1e-3,
            );
            let tol = 1e-6 * r.abs().max(1e-9) + err;
            assert!(
                (j.d[i][k] - r).abs() <= tol.max(1e-9),
                "{} / {}: {} against {r}",
                term.label(),
                v.label(),
                j.d[i][k]
            );
        }
    }
    // Pairs: both tie-rod ends along z together is the sum of the two.
    let tz = |p| model.coordinate_index(p, 2).unwrap();
    let groups = rank::groups(&model, &j, 0);
    let pair = groups.iter().find(|m| m.label == "TR1+TR2.z").unwrap();
    assert_eq!(
        pair.per_mm,
        j.d[0][tz(Hardpoint::Tr1)] + j.d[0][tz(Hardpoint::Tr2)]
    );
    let coords = rank::coordinates(&model, &j, 0);
    assert!(
        coords
            .windows(2)
            .all(|w| w[0].per_mm.abs() >= w[1].per_mm.abs())
    );
    // The outer joint as a whole moves the term at least as much as any of its coordinates.
    let whole = groups.iter().find(|m| m.label == "LCA3").unwrap();
    for k in 0..3 {
        let col = model.coordinate_index(Hardpoint::Lca3, k).unwrap();
        assert!(whole.per_mm >= j.d[0][col].abs());
    }
    // S = Σ σ u vᵀ over the kept triples, to rounding.
    let widths: Vec<f64> = model.terms().iter().map(|t| t.width).collect();
    let ones = vec![1.0; 20];
    let dec = directions(&j, &widths, &ones).unwrap();
    assert_eq!(dec.directions.len() + dec.unreachable.len(), 21);
    for (i, w) in widths.iter().enumerate() {
        for k in 0..20 {
            let s: f64 = dec
                .directions
                .iter()
                .map(|d| d.singular_value * d.terms[i] * d.design[k])
                .sum();
            assert!(
                (s - j.d[i][k] / w).abs() < 1e-9 * (1.0 + s.abs()),
                "{i} {k}"
            );
        }
    }
    // 21 terms and 20 coordinates: at least one combination no move changes, and it is
    // orthogonal to every column of S.
    let u = &dec.unreachable[0];
    for k in 0..20 {
        let dot: f64 = (0..21).map(|i| u[i] * j.d[i][k] / widths[i]).sum();
        assert!(dot.abs() < 1e-9, "{dot}");
    }
}

/// Two copies of one term: the combination "first minus second" cannot be changed.
#[test]
fn duplicate_terms_conflict() {
    let problem = Problem::load(WIDE).unwrap();
    let model = Model::of_problem(&problem)
        .unwrap()
        .retain(|t| t.label() == "camber down" || t.label() == "toe up")
        .unwrap();
    let mut p = model.problem().clone();
    p.terms.push(p.terms[0].clone());
    let model = Model::of_problem(&p).unwrap();
    let j = jacobian(&model, &model.design()).unwrap();
    let dec = directions(&j, &[1.0; 3], &[1.0; 20]).unwrap();
    assert_eq!(dec.directions.len(), 2);
    assert_eq!(dec.unreachable.len(), 1);
    let u = &dec.unreachable[0];
    let s = std::f64::consts::FRAC_1_SQRT_2;
    assert!((u[0].abs() - s).abs() < 1e-9 && (u[0] + u[2]).abs() < 1e-9 && u[1].abs() < 1e-9);
}

#[test]
fn bad_input_is_an_error() {
    let problem = Problem::load(WIDE).unwrap();
    let model = Model::of_problem(&problem).unwrap();
    assert!(jacobian(&model, &[0.0; 3]).is_err());
    let mut x = model.design();
    x[0] = f64::NAN;
    assert!(jacobian(&model, &x).is_err());
    // A design that does not assemble names the coordinate moved or says it does not evaluate.
    let susp = Suspension::load(SUSPENSION).unwrap();
    let all = Model::of_suspension(&susp).unwrap();
    let mut degenerate = all.design();
    let (lca1, lca2) = (Hardpoint::Lca1.index() * 3, Hardpoint::Lca2.index() * 3);
    for k in 0..3 {
        degenerate[lca2 + k] = degenerate[lca1 + k];
    }
    assert!(jacobian(&all, &degenerate).is_err());
    assert!(
        model
            .retain(|t| t.position == PositionSpec::Travel(1.0))
            .is_err()
    );
    let j = jacobian(&model, &model.design()).unwrap();
    assert!(directions(&j, &[0.0; 21], &[1.0; 20]).is_err());
    assert!(directions(&j, &[1.0; 21], &[1.0; 19]).is_err());
}

/// A problem with no free coordinate: the Jacobian has a row per term and no column, nothing
/// ranks, and the fix cannot move (it says the start is the least-violating design).
#[test]
fn no_free_coordinate_is_an_empty_jacobian_not_a_panic() {
    let mut problem = Problem::load("../../examples/vulpes-r/wide.toml").unwrap();
    problem.variables.clear();
    let model = Model::of_problem(&problem).unwrap();
    let j = jacobian(&model, &[]).unwrap();
    assert_eq!(j.values.len(), problem.terms.len());
    assert!(j.d.iter().all(|row| row.is_empty()));
    assert!(rank::coordinates(&model, &j, 0).is_empty());
    let settings = hardpoint_guidance::fix::FixSettings::default();
    let f = hardpoint_guidance::fix::fix(&model, &[], &settings).unwrap();
    assert_eq!(f.status, hardpoint_guidance::fix::FixStatus::LeastViolating);
    assert!(f.moved.is_empty() && f.violation == f.violation_before);
    assert!(
        hardpoint_guidance::fix::alone(&model, &[], &settings)
            .unwrap()
            .is_empty()
    );
}
