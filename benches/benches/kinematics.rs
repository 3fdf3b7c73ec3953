//! Criterion benchmarks of the pose solver and the characteristics (see BENCHMARKS.md).
//!
//! `cargo bench -p hardpoint-benches -- --measurement-time 3` runs them all.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use hardpoint_characteristics::{Analyser, DesignBatch, Params};
use hardpoint_kinematics::{Corner, Hardpoint, Hardpoints, Mode, Suspension, TravelAt};
use hardpoint_simd::{self as simd, Isa};
use std::hint::black_box;

fn vulpes() -> Suspension {
    Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/suspension.toml"
    ))
    .expect("the example loads")
}

fn benches(c: &mut Criterion) {
    let susp = vulpes();
    let hp = susp.corner_hardpoints().unwrap();
    let side = susp.side().unwrap();
    let radius = susp.wheel.radius;
    let params = Params {
        axle: susp.axle,
        vehicle: susp.vehicle,
    };
    let corner = Corner::new(&hp, side, radius).unwrap();
    let analyser = Analyser::from_corner(corner, params);

    // One closed-form pose: 30 mm of LCA3 travel, 5 mm of rack.
    c.bench_function("pose/solve_lca3", |b| {
        b.iter(|| corner.solve_lca3(black_box(30.0), black_box(5.0)))
    });

    // One pose at a wheel-centre travel (secant iteration over closed-form poses).
    c.bench_function("pose/wheel_centre", |b| {
        b.iter(|| corner.solve(black_box(30.0), black_box(5.0), TravelAt::WheelCentre))
    });

    // One optimiser evaluation, as `hardpoint bench`: prepare the corner from its hardpoints,
    // solve down and up in roll and compute every characteristic at down, reference and up,
    // in the processor's best instruction set (`simd::dispatch`, as the optimiser runs it),
    // and, for comparison, in the baseline one (SSE2).
    let evaluation = || {
        simd::dispatch(
            #[inline(always)]
            |_| {
                let corner = Corner::new(black_box(&hp), side, radius).unwrap();
                Analyser::from_corner(corner, params)
                    .roll3(black_box(30.0), TravelAt::Lca3)
                    .unwrap()
            },
        )
    };
    c.bench_function("evaluation/prepare+roll3", |b| b.iter(evaluation));
    c.bench_function("evaluation/prepare+roll3_baseline", |b| {
        simd::with_isa(Isa::Baseline, || b.iter(evaluation))
    });

    // Four designs per call (`DesignBatch`, four lanes of one AVX2 register per design where
    // the processor has AVX2): VulpesR with the upper ball joint 0, 1, 2 and 3 mm higher, as
    // an optimiser's finite differences or a design study ask for them; reported per design.
    let designs: Vec<Hardpoints> = (0..4)
        .map(|i| {
            let mut d = hp;
            d[Hardpoint::Uca3].z += f64::from(i);
            d
        })
        .collect();
    let batch = DesignBatch::new(side, radius, susp.axle, &susp.vehicle);
    let mut out = batch.roll3_all(&designs, 30.0, TravelAt::Lca3);
    assert!(out.iter().all(Result::is_ok));
    let mut group = c.benchmark_group("evaluation_batch");
    group.throughput(Throughput::Elements(4));
    let mut roll3_x4 = || {
        batch.roll3(
            black_box(&designs),
            black_box(30.0),
            TravelAt::Lca3,
            &mut out,
        )
    };
    group.bench_function("prepare+roll3_x4", |b| b.iter(&mut roll3_x4));
    group.bench_function("prepare+roll3_x4_baseline", |b| {
        simd::with_isa(Isa::Baseline, || b.iter(&mut roll3_x4))
    });
    group.finish();

    // A 61-position travel sweep in roll, −30..30 mm step 1, on a prepared corner (and in the
    // baseline instruction set).
    let travels: Vec<f64> = (-30..=30).map(f64::from).collect();
    let sweep = || analyser.sweep(black_box(&travels), 0.0, Mode::Roll, TravelAt::Lca3);
    c.bench_function("sweep/61_roll", |b| b.iter(sweep));
    c.bench_function("sweep/61_roll_baseline", |b| {
        simd::with_isa(Isa::Baseline, || b.iter(sweep))
    });

    // A 41×41 grid, travel −30..30 mm × steer −20..20 mm (every characteristic at 1681
    // positions), with Analyser::grid and, for comparison, one Analyser::position per point.
    let grid_travels: Vec<f64> = (0..41).map(|i| -30.0 + 1.5 * f64::from(i)).collect();
    let steers: Vec<f64> = (-20..=20).map(f64::from).collect();
    c.bench_function("grid/41x41_roll", |b| {
        b.iter(|| {
            analyser.grid(
                black_box(&grid_travels),
                black_box(&steers),
                Mode::Roll,
                TravelAt::Lca3,
            )
        })
    });
    c.bench_function("grid/41x41_roll_positions", |b| {
        b.iter(|| {
            let mut n = 0usize;
            for &s in &steers {
                for &t in &grid_travels {
                    n += analyser
                        .position(black_box(t), black_box(s), Mode::Roll, TravelAt::Lca3)
                        .is_ok() as usize;
                }
            }
            n
        })
    });
}

criterion_group!(kinematics, benches);
criterion_main!(kinematics);
