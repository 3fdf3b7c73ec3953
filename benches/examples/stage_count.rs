//! Runs N repetitions of one stage of an evaluation (VulpesR, roll, ±30 mm at LCA3) and nothing
//! else, so that callgrind can count the instructions of each stage (see BENCHMARKS.md):
//!
//! ```sh
//! cargo build --release -p hardpoint-benches --example stage_count
//! valgrind --tool=callgrind target/release/examples/stage_count corner 20000   # and 0
//! ```
//! Stages: `corner` (`Corner::new`), `context` (`Context::new`), `lanes` (the two-lane
//! down/up solve), `roll3` (`Context::roll3` on a prepared corner and context), `all` (the
//! three in a row, as `hardpoint bench` does), `criterion` (as the criterion bench
//! `evaluation/prepare+roll3`), `batch` (`DesignBatch::roll3` of four designs).
use hardpoint_characteristics::Context;
use hardpoint_characteristics::{Analyser, DesignBatch, Params};
use hardpoint_kinematics::{Corner, Hardpoint, Hardpoints, Suspension, TravelAt};
use hardpoint_simd as simd;
use hardpoint_simd::lanes::{F64x2, Lane};
use std::hint::black_box;

fn main() {
    let mut args = std::env::args().skip(1);
    let stage = args.next().unwrap_or_else(|| "all".into());
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(1000);
    let susp = Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/suspension.toml"
    ))
    .expect("the example loads");
    let hp = susp.corner_hardpoints().expect("frame");
    let side = susp.side().expect("side");
    let r = susp.wheel.radius;
    let corner = Corner::new(&hp, side, r).expect("the example assembles");
    let ctx = Context::new(&corner, susp.axle, &susp.vehicle);
    let params = Params {
        axle: susp.axle,
        vehicle: susp.vehicle,
    };
    let designs: Vec<Hardpoints> = (0..4)
        .map(|i| {
            let mut d = hp;
            d[Hardpoint::Uca3].z += f64::from(i);
            d
        })
        .collect();
    let batch = DesignBatch::new(side, r, susp.axle, &susp.vehicle);
    let mut out = batch.roll3_all(&designs, 30.0, TravelAt::Lca3);
    if stage == "batch" {
        // Four designs per repetition, dispatched inside.
        for _ in 0..n {
            batch.roll3(
                black_box(&designs),
                black_box(30.0),
                TravelAt::Lca3,
                &mut out,
            );
            black_box(&out);
        }
        return;
    }
    let mut acc = 0.0;
    for _ in 0..n {
        // In the processor's best instruction set, as the optimiser runs an evaluation.
        acc += simd::dispatch(
            #[inline(always)]
            |_| match stage.as_str() {
                "corner" => black_box(Corner::new(black_box(&hp), side, r))
                    .map_or(0.0, |c| c.wheel_radius()),
                "context" => {
                    let c = Context::new(black_box(&corner), susp.axle, &susp.vehicle);
                    black_box(&c);
                    1.0
                }
                "lanes" => black_box(
                    black_box(&corner)
                        .solve_lca3_lanes(F64x2::new([-30.0, 30.0]), F64x2::splat(0.0)),
                )
                .map_or(0.0, |p| p.cp.x.get(0)),
                "roll3" => match black_box(&ctx).roll3(black_box(&corner), 30.0, TravelAt::Lca3) {
                    Ok(c) => black_box(&c)[1].caster,
                    Err(_) => 0.0,
                },
                "criterion" => {
                    let c = Corner::new(black_box(&hp), side, r).unwrap();
                    let out = Analyser::from_corner(c, params)
                        .roll3(black_box(30.0), TravelAt::Lca3)
                        .unwrap();
                    black_box(out)[1].caster
                }
                _ => {
                    let c = Corner::new(black_box(&hp), side, r).expect("assembles");
                    let ctx = Context::new(&c, susp.axle, &susp.vehicle);
                    match ctx.roll3(&c, 30.0, TravelAt::Lca3) {
                        Ok(c) => black_box(&c)[1].caster,
                        Err(_) => 0.0,
                    }
                }
            },
        );
    }
    black_box(acc);
}
