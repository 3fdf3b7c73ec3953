//! Arbitrary bytes as a problem file next to a valid copy of the VulpesR suspension:
//! `Problem::from_toml_str` must return a value or an error, never panic. For a problem that
//! loads, a few designs are evaluated: the objective is in [0, 1] (or exactly
//! `INFEASIBLE_OBJECTIVE`), every constraint is finite and the weights sum to 1.
#![no_main]

use hardpoint_optim::{
    INFEASIBLE_OBJECTIVE, LocalProblem, Problem, SuspensionProblem, start_point,
};
use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

const SUSPENSION: &str = include_str!("../../examples/vulpes-r/suspension.toml");

/// A folder with `suspension.toml` (and `vulpes.toml`), made once per process.
fn dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("hardpoint-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&d).expect("temp folder");
        for name in ["suspension.toml", "vulpes.toml"] {
            std::fs::write(d.join(name), SUSPENSION).expect("suspension copy");
        }
        d
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // The suspension path is read from disk: keep it inside the folder (no absolute or
    // parent paths, no escapes that could spell one), so the fuzzer cannot open /dev/zero.
    if text.contains(['/', '\\']) {
        return;
    }
    let problem = match Problem::from_toml_str(text, "fuzz.toml", dir(), "fuzz") {
        Ok(p) => p,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    let w = problem.weights();
    let sum: f64 = w.iter().sum();
    assert!(
        w.iter().all(|x| x.is_finite() && *x >= 0.0) && (sum - 1.0).abs() <= 1e-9,
        "weights {w:?} sum to {sum}"
    );
    let Ok(sp) = SuspensionProblem::new(&problem) else {
        return;
    };
    let (lo, hi) = (sp.lower().to_vec(), sp.upper().to_vec());
    let mid: Vec<f64> = lo.iter().zip(&hi).map(|(l, u)| 0.5 * l + 0.5 * u).collect();
    let mut designs = vec![sp.start_point(), lo.clone(), hi.clone(), mid];
    designs.extend((0..2).map(|i| start_point(7, i, &lo, &hi)));
    let mut g = vec![0.0; sp.n_constraints()];
    for x in &designs {
        let f = sp.evaluate(x, &mut g);
        assert!(
            (0.0..=1.0).contains(&f) || f == INFEASIBLE_OBJECTIVE,
            "objective {f} at {x:?}"
        );
        assert!(
            g.iter().all(|v| v.is_finite()),
            "constraints {g:?} at {x:?}"
        );
        let v = sp.max_violation(x, &g);
        assert!(v >= 0.0, "violation {v}");
        let e = sp.evaluate_design(x);
        assert_eq!(
            e.objective, f,
            "evaluate_design and evaluate disagree at {x:?}"
        );
        assert!(
            e.values.iter().flatten().all(|v| v.is_finite()),
            "values {:?}",
            e.values
        );
        assert!(!e.max_violation.is_nan(), "max violation NaN at {x:?}");
    }
});
