//! The tolerance study against the first-order prediction of an independent Jacobian (central
//! differences of `Analyser::position` in `support`), percentile convergence, reproducibility
//! and bad input.

mod support;

use hardpoint_characteristics::Characteristic;
use hardpoint_guidance::Model;
use hardpoint_guidance::tolerance::{Distribution, Shape, Tolerances, spread};
use hardpoint_kinematics::{Hardpoint, Suspension};
use hardpoint_optim::{PositionSpec, Problem, TermKey};

const SUSPENSION: &str = "../../examples/vulpes-r/suspension.toml";

fn settings(
    t: f64,
    distribution: Distribution,
    shape: Shape,
    samples: usize,
    seed: u64,
) -> Tolerances {
    Tolerances {
        tolerance: t,
        per_point: vec![],
        distribution,
        shape,
        samples,
        seed,
    }
}

/// The suspension's model with only these terms.
fn model(susp: &Suspension, terms: &[(Characteristic, PositionSpec)]) -> Model {
    Model::of_suspension(susp)
        .unwrap()
        .retain(|t| {
            terms
                .iter()
                .any(|&(c, p)| t.characteristic == TermKey::Characteristic(c) && t.position == p)
        })
        .unwrap()
}

/// The first-order standard deviation of `c` at `position` for independent errors of
/// variance `var` on every coordinate, from the support's central differences.
fn predicted_std(susp: &Suspension, c: Characteristic, position: PositionSpec, var: f64) -> f64 {
    let a = susp.analysis;
    let at = support::At {
        travel: position.travel(a.travel),
        mode: a.mode,
        at: a.travel_at,
    };
    support::coordinates()
        .into_iter()
        .map(|(p, axis)| support::central(susp, p, axis, c, at, 1e-3).powi(2) * var)
        .sum::<f64>()
        .sqrt()
}

/// The index of the term `c` at `p` in the model.
fn index(model: &Model, c: Characteristic, p: PositionSpec) -> usize {
    model
        .terms()
        .iter()
        .position(|t| t.characteristic == TermKey::Characteristic(c) && t.position == p)
        .unwrap()
}

const TERMS: [(Characteristic, PositionSpec); 3] = [
    (Characteristic::Camber, PositionSpec::Up),
    (Characteristic::Toe, PositionSpec::Down),
    (Characteristic::RollCentreHeight, PositionSpec::Reference),
];

/// Small tolerances: the sample spread is the first-order one and the mean the nominal value
/// (normal errors, σ = t/3; and uniform in a ball, whose second moment per axis is t²/5 by
/// hand: E[r²] = ∫₀ᵗ r² · 3r²/t³ dr = 3t²/5 over three axes).
#[test]
fn small_tolerances_match_the_first_order_prediction() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = model(&susp, &TERMS);
    let t = 0.01;
    let n = 20_000;
    for (distribution, shape, var) in [
        (Distribution::Normal, Shape::PerCoordinate, t * t / 9.0),
        (Distribution::Uniform, Shape::Spherical, t * t / 5.0),
        (Distribution::Uniform, Shape::PerCoordinate, t * t / 3.0),
    ] {
        let s = spread(&model, &settings(t, distribution, shape, n, 7)).unwrap();
        assert_eq!(s.failed, 0);
        for &(c, p) in &TERMS {
            let i = index(&model, c, p);
            let r = &s.terms[i];
            let sigma = predicted_std(&susp, c, p, var);
            let nominal = support::characteristic_moved(
                &susp,
                Hardpoint::Lca1,
                0,
                0.0,
                c,
                support::At {
                    travel: p.travel(susp.analysis.travel),
                    mode: susp.analysis.mode,
                    at: susp.analysis.travel_at,
                },
            );
            // The standard error of a sample deviation is about σ/√(2n) (0.5 %).
            assert!(
                (r.std - sigma).abs() < 0.03 * sigma,
                "{c} {p} {distribution:?} {shape:?}: std {} against {sigma}",
                r.std
            );
            assert!(
                (r.predicted_std - sigma).abs() < 1e-6 * sigma,
                "{c} {p}: predicted {} against {sigma}",
                r.predicted_std
            );
            assert!(
                (r.mean - nominal).abs() < 4.0 * sigma / (n as f64).sqrt(),
                "{c} {p}: mean {} against {nominal}",
                r.mean
            );
            // The leading contributor's sampled slope agrees with its derivative.
            let top = &r.contributions[0];
            assert!(
                (top.sampled - top.derivative).abs() < 0.1 * top.derivative.abs(),
                "{top:?}"
            );
        }
    }
}

/// The 1st and 99th percentiles approach those of the normal prediction, nominal ∓ 2.3263 σ,
/// within four standard errors of a sample quantile (`sqrt(p(1−p)/n) / φ(z)` σ = 3.73 σ/√n).
#[test]
fn percentiles_converge() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let terms = [TERMS[0]];
    let model = model(&susp, &terms);
    let t = 0.01;
    let sigma = predicted_std(&susp, terms[0].0, terms[0].1, t * t / 9.0);
    let nominal = model.values(&model.design()).unwrap()[0];
    let mut errors = Vec::new();
    for n in [1_000, 4_000, 16_000, 64_000] {
        let s = spread(
            &model,
            &settings(t, Distribution::Normal, Shape::PerCoordinate, n, 3),
        )
        .unwrap();
        let r = &s.terms[0];
        let se = 3.73 * sigma / (n as f64).sqrt();
        let e99 = (r.p99 - (nominal + 2.3263 * sigma)).abs();
        let e01 = (r.p01 - (nominal - 2.3263 * sigma)).abs();
        assert!(
            e99 < 4.0 * se && e01 < 4.0 * se,
            "n {n}: {e01} {e99} against {se}"
        );
        errors.push(e99.max(e01));
    }
    assert!(errors[3] < errors[0], "{errors:?}");
}

#[test]
fn reproducible_by_seed_on_any_number_of_threads() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = model(&susp, &TERMS);
    let tol = settings(0.5, Distribution::Uniform, Shape::Spherical, 3000, 11);
    let a = spread(&model, &tol).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let b = one.install(|| spread(&model, &tol)).unwrap();
    assert_eq!(a, b);
    let c = spread(&model, &Tolerances { seed: 12, ..tol }).unwrap();
    assert_ne!(a.terms[0].mean, c.terms[0].mean);
}

/// The batched evaluation gives what one design at a time gives, bit for bit.
#[test]
fn batched_values_are_the_single_values() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = Model::of_suspension(&susp).unwrap();
    let x0 = model.design();
    let n = x0.len();
    let xs: Vec<f64> = (0..9)
        .flat_map(|k| {
            x0.iter()
                .enumerate()
                .map(move |(j, v)| v + 0.1 * ((k * 7 + j) % 5) as f64 - 0.2)
                .collect::<Vec<_>>()
        })
        .collect();
    let m = model.terms().len();
    let mut many = vec![0.0; 10 * m];
    // The tenth design has a lower arm without an axis: it does not evaluate.
    let mut xs = xs;
    let mut broken = x0.clone();
    let (lca1, lca2) = (3 * Hardpoint::Lca1.index(), 3 * Hardpoint::Lca2.index());
    for k in 0..3 {
        broken[lca2 + k] = broken[lca1 + k];
    }
    xs.extend(&broken);
    model.values_many(&xs, &mut many);
    for k in 0..9 {
        let one = model.values(&xs[k * n..(k + 1) * n]).unwrap();
        assert_eq!(&many[k * m..(k + 1) * m], &one[..]);
    }
    assert!(many[9 * m..].iter().all(|v| v.is_nan()));
    assert!(model.values(&broken).is_err());
}

/// With a lower limit at the nominal value, about half of the samples fall outside (the
/// spread of a small tolerance is symmetric); per-point overrides change the spread.
#[test]
fn share_outside_and_per_point_overrides() {
    let mut problem = Problem::load("../../examples/vulpes-r/wide.toml").unwrap();
    let model = Model::of_problem_all_coordinates(&problem).unwrap();
    assert_eq!(model.coordinates().len(), 30);
    let nominal = model.values(&model.design()).unwrap();
    for (t, v) in problem.terms.iter_mut().zip(&nominal) {
        t.min = Some(*v);
        t.max = None;
    }
    let model = Model::of_problem_all_coordinates(&problem).unwrap();
    let n = 10_000;
    let s = spread(
        &model,
        &settings(0.01, Distribution::Normal, Shape::PerCoordinate, n, 5),
    )
    .unwrap();
    let camber = &s.terms[0];
    let share = camber.outside.unwrap();
    assert!(
        (share - 0.5).abs() < 4.0 * (0.25 / n as f64).sqrt(),
        "{share}"
    );
    // Only UCA3 off: only its coordinates contribute.
    let tol = Tolerances {
        per_point: vec![(Hardpoint::Uca3, 0.2)],
        ..settings(0.0, Distribution::Uniform, Shape::PerCoordinate, 2000, 5)
    };
    let s = spread(&model, &tol).unwrap();
    for c in &s.terms[0].contributions {
        assert_eq!(model.coordinates()[c.coordinate].hardpoint, Hardpoint::Uca3);
    }
}

#[test]
fn bad_settings_are_errors() {
    let susp = Suspension::load(SUSPENSION).unwrap();
    let model = model(&susp, &TERMS);
    let ok = settings(0.5, Distribution::Normal, Shape::PerCoordinate, 100, 1);
    for bad in [
        Tolerances {
            tolerance: -1.0,
            ..ok.clone()
        },
        Tolerances {
            tolerance: f64::NAN,
            ..ok.clone()
        },
        Tolerances {
            samples: 1,
            ..ok.clone()
        },
        Tolerances {
            per_point: vec![(Hardpoint::Lca1, f64::INFINITY)],
            ..ok.clone()
        },
    ] {
        assert!(spread(&model, &bad).is_err(), "{bad:?}");
    }
}

/// Each term keeps the values its statistics are of: one per sample that evaluates, with the
/// mean and percentiles of the spread; their histogram counts every one of them.
#[test]
fn the_sample_values_are_kept_and_their_histogram_counts_them_all() {
    use hardpoint_guidance::tolerance::histogram;
    let susp = Suspension::load(SUSPENSION).unwrap();
    let m = model(&susp, &TERMS);
    let s = spread(
        &m,
        &settings(0.5, Distribution::Uniform, Shape::PerCoordinate, 3000, 7),
    )
    .unwrap();
    for t in &s.terms {
        assert_eq!(t.values.len(), s.samples - s.failed);
        let mean = t.values.iter().sum::<f64>() / t.values.len() as f64;
        assert!((mean - t.mean).abs() <= 1e-12 * t.mean.abs().max(1.0));
        let h = histogram(&t.values, 40);
        assert_eq!(h.counts.len(), 40);
        assert_eq!(h.counts.iter().sum::<usize>(), t.values.len());
        let (lo, hi) = t
            .values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        assert_eq!(h.start, lo);
        let last = h.bins().last().unwrap();
        assert!((last.1 - hi).abs() <= 1e-12 * hi.abs().max(1.0));
        assert!(h.start <= t.p01 && t.p99 <= last.1);
    }
    // Degenerate inputs: nothing finite, and every value equal.
    assert!(histogram(&[f64::NAN], 10).counts.is_empty());
    let one = histogram(&[2.0, 2.0, f64::INFINITY], 10);
    assert_eq!((one.start, one.width, one.counts), (2.0, 0.0, vec![2]));
}
