//! Runs N repetitions of the member forces of the example and nothing else, so that callgrind
//! can count their instructions (see BENCHMARKS.md):
//!
//! ```sh
//! cargo build --release -p hardpoint-benches --example loads_count
//! valgrind --tool=callgrind target/release/examples/loads_count all 2000   # and 0
//! ```
//! Stages: `all` (`Loads::solve_all` of the 7 default cases at the reference, as the criterion
//! bench `loads/default_cases`), `one` (`Loads::solve` of the bump case, `loads/one_case`).
use hardpoint_kinematics::Suspension;
use hardpoint_loads::Loads;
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
    let loads = Loads::new(&susp).expect("the example has an actuation and masses");
    let cases = loads.cases().to_vec();
    let mut members = 0;
    for _ in 0..n {
        match stage.as_str() {
            "one" => {
                let r = loads.solve(black_box(&cases[0])).expect("solves");
                members += r.forces.members.len();
            }
            _ => {
                let r = loads.solve_all(black_box(&cases)).expect("solves");
                members += r.len();
            }
        }
    }
    black_box(members);
}
