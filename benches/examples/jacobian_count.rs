//! Runs N full Jacobians of the wide problem (21 terms × 20 free coordinates at the
//! suspension's design) and nothing else, so that callgrind can count the instructions of one
//! (see BENCHMARKS.md, "Design guidance"):
//!
//! ```sh
//! cargo build --release -p hardpoint-benches --example jacobian_count
//! valgrind --tool=callgrind target/release/examples/jacobian_count 200   # and 0; difference / 200
//! ```
use hardpoint_guidance::{Model, jacobian};
use hardpoint_optim::Problem;
use std::hint::black_box;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let problem = Problem::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/wide.toml"
    ))
    .expect("the example problem loads");
    let model = Model::of_problem(&problem).expect("the problem prepares");
    let x = model.design();
    let mut sum = 0.0;
    for _ in 0..n {
        sum += black_box(jacobian(black_box(&model), black_box(&x)))
            .expect("the design evaluates")
            .d[0][0];
    }
    black_box(sum);
}
