//! Criterion benchmarks of the optimisation problem (see BENCHMARKS.md, "Optimisation").
//!
//! `cargo bench -p hardpoint-benches --bench optim` runs them (COBYLA and the pure-Rust SLSQP
//! in every build); with `--features nlopt` (NLopt builds with CMake) NLopt's SLSQP too.

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint_optim::{
    Budget, Cobyla, LocalProblem, MultiStart, Optimiser, Problem, SlsqpRs, SuspensionProblem,
    multistart, start_point,
};
use std::hint::black_box;
use std::sync::atomic::AtomicBool;

fn example(name: &str) -> SuspensionProblem {
    let path = format!("{}/../examples/vulpes-r/{name}", env!("CARGO_MANIFEST_DIR"));
    let p = Problem::load(path).expect("the example problem loads");
    SuspensionProblem::new(&p).expect("the example problem prepares")
}

fn wide() -> SuspensionProblem {
    example("wide.toml")
}

fn benches(c: &mut Criterion) {
    let sp = wide();
    let x = sp.start_point();
    let mut g = vec![0.0; sp.n_constraints()];

    // One objective + constraints evaluation of the wide problem (20 free coordinates,
    // 21 terms, 22 constraints) at its start point: the corner prepared from the design's
    // hardpoints, two poses solved and the characteristics at down, reference and up.
    c.bench_function("objective/wide_start", |b| {
        b.iter(|| sp.evaluate(black_box(&x), black_box(&mut g)))
    });

    // One local COBYLA run from a fixed random start (seed 1, start 0), with the default
    // budget of 100 (n + 1) evaluations.
    let x0 = start_point(1, 0, sp.lower(), sp.upper());
    let cobyla = Cobyla::default();
    let budget = Budget::evals(cobyla.default_max_evals(sp.dim()));
    let mut group = c.benchmark_group("local");
    group.sample_size(20);
    group.bench_function("cobyla/wide_seed1_start0", |b| {
        b.iter(|| cobyla.minimise(&sp, black_box(&x0), &budget))
    });
    // The default backend (SLSQP, pure Rust) from the same start with its default budget.
    let slsqp_rs = SlsqpRs::default();
    let budget = Budget::evals(slsqp_rs.default_max_evals(sp.dim()));
    group.bench_function("slsqp-rs/wide_seed1_start0", |b| {
        b.iter(|| slsqp_rs.minimise(&sp, black_box(&x0), &budget))
    });
    #[cfg(feature = "nlopt")]
    {
        let slsqp = hardpoint_optim::Registry::builtin()
            .create("slsqp")
            .expect("built with the nlopt feature");
        let budget = Budget::evals(slsqp.default_max_evals(sp.dim()));
        group.bench_function("slsqp/wide_seed1_start0", |b| {
            b.iter(|| slsqp.minimise(&sp, black_box(&x0), &budget))
        });
    }
    group.finish();

    // Eight runs of the default backend on the narrow problem (nothing feasible), one thread,
    // with and without the least-violation restoration that follows every infeasible run.
    let narrow = example("narrow.toml");
    let mut group = c.benchmark_group("multistart");
    group.sample_size(10);
    for restore in [true, false] {
        let cfg = MultiStart {
            max_starts: Some(8),
            time_limit: None,
            threads: 1,
            seed: 1,
            restore,
            ..Default::default()
        };
        let name = if restore { "restored" } else { "no_restore" };
        group.bench_function(format!("slsqp-rs/narrow_8starts_{name}"), |b| {
            b.iter(|| {
                multistart(
                    &narrow,
                    &slsqp_rs,
                    &cfg,
                    &AtomicBool::new(false),
                    &|_, _| {},
                )
            })
        });
    }
    group.finish();
}

criterion_group!(optim, benches);
criterion_main!(optim);
