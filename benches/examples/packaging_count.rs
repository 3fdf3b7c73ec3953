//! Runs N whole packaging checks of the example over its default 9 × 5 grid and nothing else,
//! so that callgrind can count the instructions of one check (see BENCHMARKS.md):
//!
//! ```sh
//! cargo build --release -p hardpoint-benches --example packaging_count
//! valgrind --tool=callgrind target/release/examples/packaging_count 200   # and 0; difference / 200
//! ```
use hardpoint_kinematics::Suspension;
use hardpoint_packaging::Packaging;
use std::hint::black_box;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let susp = Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/vulpes-r/suspension.toml"
    ))
    .expect("the example loads");
    let p = Packaging::new(&susp).expect("the example packages");
    let mut items = 0;
    for _ in 0..n {
        items += black_box(&p)
            .check()
            .expect("every pose assembles")
            .items
            .len();
    }
    black_box(items);
}
