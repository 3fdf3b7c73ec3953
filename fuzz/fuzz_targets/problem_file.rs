//! Arbitrary bytes as a problem file, resolved against the VulpesR suspension held in memory:
//! `ProblemSpec::parse` must return a value or an error, never panic, and reads no file (so
//! any suspension path is fine). A spec that parses breaks none of the rules of
//! `Problem::issues` once resolved (the parser enforces the same ones); its weights are
//! finite and sum to 1; and at a few designs the objective is in [0, 1] (or exactly
//! `INFEASIBLE_OBJECTIVE`), every constraint is finite and `evaluate_design` agrees.
#![no_main]

use hardpoint_kinematics::Suspension;
use hardpoint_optim::{
    INFEASIBLE_OBJECTIVE, LocalProblem, ProblemSpec, SuspensionProblem, start_point,
};
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

/// The VulpesR suspension, parsed once per process.
fn suspension() -> &'static Suspension {
    static SUSPENSION: OnceLock<Suspension> = OnceLock::new();
    SUSPENSION.get_or_init(|| {
        Suspension::from_toml_str(
            include_str!("../../examples/vulpes-r/suspension.toml"),
            "suspension.toml",
        )
        .expect("the VulpesR suspension loads")
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let spec = match ProblemSpec::parse(text, "fuzz.toml") {
        Ok(s) => s,
        Err(e) => {
            // The message is built (and so its location computed) without panicking.
            let _ = e.to_string();
            return;
        }
    };
    let path = spec.suspension.clone();
    let problem = spec.resolve("fuzz", path, suspension().clone());
    let issues = problem.issues();
    assert!(
        issues.is_empty(),
        "a problem that parsed breaks rules: {issues:?}"
    );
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
