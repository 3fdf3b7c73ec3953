//! Criterion benchmark of the member forces: every default load case of the example at the
//! reference pose, and one case (see BENCHMARKS.md).
//!
//! `cargo bench -p hardpoint-benches --bench loads -- --measurement-time 3`.

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint_kinematics::Suspension;
use hardpoint_loads::Loads;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let susp = Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/suspension.toml"
    ))
    .expect("the example loads");
    let loads = Loads::new(&susp).expect("the example has an actuation and masses");
    let cases = loads.cases().to_vec();
    c.bench_function("loads/default_cases", |b| {
        b.iter(|| loads.solve_all(black_box(&cases)).expect("solves"))
    });
    c.bench_function("loads/one_case", |b| {
        b.iter(|| loads.solve(black_box(&cases[0])).expect("solves"))
    });
}

criterion_group!(group, benches);
criterion_main!(group);
