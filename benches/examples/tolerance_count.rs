//! Runs one tolerance study of the VulpesR corner with N samples (every corner characteristic
//! at down, reference and up, every coordinate ±0.5 mm uniform, seed 1), so that callgrind can
//! count its instructions (see BENCHMARKS.md, "Design guidance"):
//!
//! ```sh
//! cargo build --release -p hardpoint-benches --example tolerance_count
//! valgrind --tool=callgrind target/release/examples/tolerance_count 100000   # and 2
//! ```
use hardpoint_guidance::Model;
use hardpoint_guidance::tolerance::{Distribution, Shape, Tolerances, spread};
use hardpoint_kinematics::Suspension;
use hardpoint_optim::TermKey;
use std::hint::black_box;

fn main() {
    let samples: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let susp = Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/suspension.toml"
    ))
    .expect("the example loads");
    let model = Model::of_suspension(&susp)
        .expect("the example prepares")
        .retain(|t| matches!(t.characteristic, TermKey::Characteristic(_)))
        .expect("it has corner characteristics");
    let tol = Tolerances {
        tolerance: 0.5,
        per_point: vec![],
        distribution: Distribution::Uniform,
        shape: Shape::PerCoordinate,
        samples,
        seed: 1,
    };
    black_box(spread(&model, &tol).expect("the samples evaluate"));
}
