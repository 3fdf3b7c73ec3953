//! Criterion benchmark of the packaging check: the whole check of the example over its
//! default 9 × 5 travel × rack grid (see BENCHMARKS.md).
//!
//! `cargo bench -p hardpoint-benches --bench packaging -- --measurement-time 3`.

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint_kinematics::Suspension;
use hardpoint_packaging::Packaging;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let susp = Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/suspension.toml"
    ))
    .expect("the example loads");
    let packaging = Packaging::new(&susp).expect("the example packages");
    assert_eq!(
        packaging.spec().grid.n_travel * packaging.spec().grid.n_rack,
        45
    );
    c.bench_function("packaging/check_9x5", |b| {
        b.iter(|| black_box(&packaging).check().expect("every pose assembles"))
    });
    c.bench_function("packaging/prepare_and_check_9x5", |b| {
        b.iter(|| {
            Packaging::new(black_box(&susp))
                .and_then(|p| p.check())
                .expect("checks")
        })
    });
}

criterion_group!(group, benches);
criterion_main!(group);
