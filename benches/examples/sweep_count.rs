//! Runs N 61-position sweeps (roll, −30..30 mm step 1, travel at LCA3, VulpesR) and nothing
//! else, so that callgrind can count the instructions of one sweep (see BENCHMARKS.md):
//!
//! ```sh
//! cargo build --release -p hardpoint-benches --example sweep_count
//! valgrind --tool=callgrind target/release/examples/sweep_count 2000   # and 0; difference / 2000
//! ```
use hardpoint_characteristics::Analyser;
use hardpoint_kinematics::{Mode, Suspension, TravelAt};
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
    let a = Analyser::new(&susp).expect("the example assembles");
    let travels: Vec<f64> = (-30..=30).map(f64::from).collect();
    let mut positions = 0;
    for _ in 0..n {
        positions += black_box(a.sweep(black_box(&travels), 0.0, Mode::Roll, TravelAt::Lca3)).len();
    }
    black_box(positions);
}
