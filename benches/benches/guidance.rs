//! Criterion benchmarks of the design guidance (see BENCHMARKS.md, "Design guidance").
//!
//! `cargo bench -p hardpoint-benches --bench guidance` runs them.

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint_guidance::fix::{FixSettings, fix};
use hardpoint_guidance::tolerance::{Distribution, Shape, Tolerances, spread};
use hardpoint_guidance::{Model, jacobian};
use hardpoint_kinematics::{Hardpoint, Suspension};
use hardpoint_optim::{Problem, TermKey};
use std::hint::black_box;

fn path(name: &str) -> String {
    format!("{}/../examples/vulpes-r/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The planted case of the fix tests: the wide problem's limits re-centred on the suspension's
/// design `x₀` (the first four terms' bands half as wide as the planted move changes them, the
/// others twice as wide), bounds ±20 mm; returns the model and the planted design.
fn planted() -> (Model, Vec<f64>) {
    let mut problem = Problem::load(path("wide.toml")).expect("the wide problem loads");
    for v in &mut problem.variables {
        let x = problem.suspension.hardpoints[v.hardpoint][v.axis];
        (v.lower, v.upper) = (x - 20.0, x + 20.0);
    }
    let model = Model::of_problem(&problem).expect("the problem prepares");
    let x0 = model.design();
    let mut x = x0.clone();
    for (p, axis, d) in [
        (Hardpoint::Uca3, 2, 0.6),
        (Hardpoint::Tr1, 2, -0.4),
        (Hardpoint::Lca3, 1, 0.5),
    ] {
        x[model.coordinate_index(p, axis).expect("a free coordinate")] += d;
    }
    let (v0, v1) = (
        model.values(&x0).expect("x₀ evaluates"),
        model.values(&x).expect("the planted design evaluates"),
    );
    for (i, t) in problem.terms.iter_mut().enumerate() {
        let change = (v1[i] - v0[i]).abs();
        let half = if i < 4 {
            0.5 * change
        } else {
            2.0 * change + 1e-4
        };
        (t.min, t.max) = (Some(v0[i] - half), Some(v0[i] + half));
    }
    (
        Model::of_problem(&problem).expect("the planted problem prepares"),
        x,
    )
}

fn benches(c: &mut Criterion) {
    // The full Jacobian of the wide problem: 21 terms × 20 free coordinates, four exact
    // evaluations per coordinate (Richardson), at the suspension's design.
    let wide =
        Model::of_problem(&Problem::load(path("wide.toml")).expect("loads")).expect("prepares");
    let x = wide.design();
    c.bench_function("guidance/jacobian_wide", |b| {
        b.iter(|| jacobian(black_box(&wide), black_box(&x)).expect("evaluates"))
    });

    // The least-change fix of the planted case (four violated limits).
    let (model, start) = planted();
    c.bench_function("guidance/fix_planted", |b| {
        b.iter(|| {
            fix(
                black_box(&model),
                black_box(&start),
                &FixSettings::default(),
            )
            .expect("fixes")
        })
    });

    // 100,000 tolerance samples of the VulpesR corner: every corner characteristic at down,
    // reference and up (78 terms, four designs per batched call), every coordinate ±0.5 mm
    // uniform, in parallel; and the same with the ride characteristics of its actuation
    // (36 more terms, one design at a time: the linkage has no batched path).
    let susp = Suspension::load(path("suspension.toml")).expect("loads");
    let with_ride = Model::of_suspension(&susp).expect("prepares");
    let corner = with_ride
        .retain(|t| matches!(t.characteristic, TermKey::Characteristic(_)))
        .expect("has corner characteristics");
    let tol = Tolerances {
        tolerance: 0.5,
        per_point: vec![],
        distribution: Distribution::Uniform,
        shape: Shape::PerCoordinate,
        samples: 100_000,
        seed: 1,
    };
    let mut group = c.benchmark_group("guidance");
    group.sample_size(10);
    group.bench_function("tolerance_100k", |b| {
        b.iter(|| spread(black_box(&corner), black_box(&tol)).expect("samples"))
    });
    group.bench_function("tolerance_100k_ride", |b| {
        b.iter(|| spread(black_box(&with_ride), black_box(&tol)).expect("samples"))
    });
    group.finish();
}

criterion_group!(guidance, benches);
criterion_main!(guidance);
