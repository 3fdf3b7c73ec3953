//! Ride terms (motion ratio, ride frequency, stroke …) in a problem: the optimiser's values
//! are those `Analyser::ride` gives the same design (each design re-analysed from its own
//! suspension file text), on the roll3 fast path and on the general path of other travels;
//! the batched evaluation agrees with the single one; a ride term without an actuation is an
//! error naming the term.

use hardpoint_characteristics::{Analyser, RideCharacteristic};
use hardpoint_kinematics::Suspension;
use hardpoint_optim::{LocalProblem, Problem, ProblemSpec, SuspensionProblem, TermKey};
use std::path::Path;

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/vulpes-r");

fn ride_problem() -> Problem {
    Problem::load(Path::new(EXAMPLES).join("ride.toml")).unwrap()
}

/// Designs inside the bounds: the start point and points spread over the box (a fixed
/// low-discrepancy pattern, not random, so the test is the same on every run).
fn designs(sp: &SuspensionProblem) -> Vec<Vec<f64>> {
    let (lo, hi) = (sp.lower(), sp.upper());
    let mut out = vec![sp.start_point()];
    for k in 1..12 {
        out.push(
            (0..lo.len())
                .map(|i| {
                    let u = ((k * (i + 3)) as f64 * 0.618_033_988_75).fract();
                    lo[i] + (hi[i] - lo[i]) * (0.3 + 0.4 * u)
                })
                .collect(),
        );
    }
    out
}

/// The value of every term of `problem` at design `x`, from a fresh analyser of the design's
/// suspension (written out and read back, as a user would).
fn analysed(problem: &Problem, sp: &SuspensionProblem, x: &[f64]) -> Vec<f64> {
    let text = sp.suspension(x).to_toml_string();
    let susp = Suspension::from_toml_str(&text, "design.toml").unwrap();
    let a = Analyser::new(&susp).unwrap();
    problem
        .terms
        .iter()
        .map(|t| {
            let travel = t.position.travel(problem.travel);
            let p = a
                .position(travel, 0.0, problem.mode, problem.travel_at)
                .unwrap();
            match t.characteristic {
                TermKey::Characteristic(c) => p.characteristics.get(c).unwrap(),
                TermKey::Ride(r) => a.ride(&p).unwrap().unwrap().ride.get(r).unwrap(),
            }
        })
        .collect()
}

#[track_caller]
fn assert_close(a: &[f64], b: &[f64], tol: f64) {
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * (1.0 + y.abs()), "{a:?} vs {b:?}");
    }
}

#[test]
fn ride_terms_are_the_analysers_values() {
    let problem = ride_problem();
    assert!(
        problem
            .terms
            .iter()
            .any(|t| t.characteristic == TermKey::Ride(RideCharacteristic::MotionRatio))
    );
    let sp = SuspensionProblem::new(&problem).unwrap();
    for x in designs(&sp) {
        let values = sp.values(&x).unwrap();
        // The same design read from a file rounds nothing (shortest round-trip numbers), so
        // the two paths differ only in the order of their operations.
        assert_close(&values, &analysed(&problem, &sp, &x), 1e-12);
    }
}

#[test]
fn ride_terms_at_other_travels_take_the_general_path() {
    let text = std::fs::read_to_string(Path::new(EXAMPLES).join("ride.toml")).unwrap();
    // A term at 12.5 mm: the travels are no longer down / reference / up.
    let text = format!(
        "{text}\n[[term]]\ncharacteristic = \"wheel_rate\"\ntravel = 12.5\nmin = 10.0\nsignificance = 0\nwidth = 1.0\nflatness = 1\n"
    );
    let spec = ProblemSpec::parse(&text, "p.toml").unwrap();
    let path = Path::new(EXAMPLES).join(&spec.suspension);
    let problem = spec.resolve("p", path.clone(), Suspension::load(&path).unwrap());
    let sp = SuspensionProblem::new(&problem).unwrap();
    for x in designs(&sp) {
        assert_close(&sp.values(&x).unwrap(), &analysed(&problem, &sp, &x), 1e-12);
    }
}

#[test]
fn batched_evaluation_of_a_ride_problem_is_the_single_one() {
    let sp = SuspensionProblem::new(&ride_problem()).unwrap();
    let xs: Vec<f64> = designs(&sp).concat();
    let k = xs.len() / sp.dim();
    let m = sp.n_constraints();
    let (mut fs, mut gs) = (vec![0.0; k], vec![0.0; k * m]);
    sp.evaluate_many(&xs, &mut fs, &mut gs);
    for j in 0..k {
        let mut g = vec![0.0; m];
        let f = sp.evaluate(&xs[j * sp.dim()..(j + 1) * sp.dim()], &mut g);
        assert_eq!(f.to_bits(), fs[j].to_bits());
        assert_eq!(g, gs[j * m..(j + 1) * m]);
    }
}

#[test]
fn a_ride_term_needs_an_actuation() {
    let dir = tempfile::tempdir().unwrap();
    // The example corner without its actuation and bar.
    let mut susp = Suspension::load(Path::new(EXAMPLES).join("suspension.toml")).unwrap();
    susp.actuation = None;
    susp.anti_roll_bar = None;
    std::fs::write(dir.path().join("plain.toml"), susp.to_toml_string()).unwrap();
    let text = std::fs::read_to_string(Path::new(EXAMPLES).join("ride.toml"))
        .unwrap()
        .replace(
            "suspension = \"suspension.toml\"",
            "suspension = \"plain.toml\"",
        );
    let problem = dir.path().join("p.toml");
    std::fs::write(&problem, text).unwrap();
    let e = Problem::load(&problem).unwrap_err().to_string();
    assert!(e.contains("term[1].characteristic"), "{e}");
    assert!(
        e.contains("motion_ratio") && e.contains("[actuation]"),
        "{e}"
    );
}
