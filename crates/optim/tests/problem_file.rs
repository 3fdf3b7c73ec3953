//! The problem file: validation errors name the term or bound; the objective of a
//! hand-computed design.

use hardpoint_kinematics::Suspension;
use hardpoint_optim::{LocalProblem, Problem, ProblemSpec, SuspensionProblem};
use std::path::Path;

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/vulpes-r");

/// The problem of `text` (named `p.toml` in errors) with the suspension it names in the
/// examples folder.
fn parse(text: &str) -> Result<Problem, String> {
    let spec = ProblemSpec::parse(text, "p.toml").map_err(|e| e.to_string())?;
    let path = Path::new(EXAMPLES).join(&spec.suspension);
    let susp = Suspension::load(&path).map_err(|e| e.to_string())?;
    Ok(spec.resolve("p", path, susp))
}

const HEAD: &str = "suspension = \"suspension.toml\"\n[bounds]\nLCA3 = { z = [-190.0, -90.0] }\n";

fn with_term(term: &str) -> String {
    format!("{HEAD}\n[[term]]\n{term}\n")
}

const GOOD: &str = "characteristic = \"camber\"\nposition = \"up\"\ntarget = -1.0\nlimits = [-1.5, -0.5]\nsignificance = 1\nwidth = 0.5\nflatness = 1";

#[track_caller]
fn rejects(text: &str, needles: &[&str]) {
    let e = parse(text).expect_err("should be rejected");
    assert!(e.starts_with("p.toml"), "error does not name the file: {e}");
    for n in needles {
        assert!(e.contains(n), "`{e}` does not mention `{n}`");
    }
}

#[test]
fn a_good_problem_parses() {
    let p = parse(&with_term(GOOD)).unwrap();
    assert_eq!(p.variables.len(), 1);
    assert_eq!(p.variables[0].label(), "LCA3.z");
    assert_eq!(p.terms.len(), 1);
    assert_eq!(p.travel, 30.0); // from the suspension's [analysis]
    assert!(p.warnings.is_empty());
}

#[test]
fn every_validation_error_names_what_is_wrong() {
    rejects(
        &with_term(&GOOD.replace("\"camber\"", "\"cambr\"")),
        &["term[1].characteristic", "cambr", "camber"],
    );
    rejects(
        &with_term(&GOOD.replace("\"up\"", "\"top\"")),
        &["term[1].position", "top"],
    );
    rejects(
        &with_term(&GOOD.replace("[-1.5, -0.5]", "[-0.5, -1.5]")),
        &["term[1].limits", "greater"],
    );
    rejects(
        &with_term(&GOOD.replace("width = 0.5", "width = 0")),
        &["term[1].width", "> 0"],
    );
    rejects(
        &with_term(&GOOD.replace("width = 0.5", "width = -2")),
        &["term[1].width"],
    );
    rejects(
        &with_term(&GOOD.replace("flatness = 1", "flatness = 0")),
        &["term[1].flatness"],
    );
    rejects(
        &with_term(&GOOD.replace("significance = 1", "significance = -1")),
        &["term[1].significance", "≥ 0"],
    );
    rejects(
        &with_term(&GOOD.replace("significance = 1", "significance = 0")),
        &["significance 0", "no objective"],
    );
    rejects(
        &with_term(&GOOD.replace("target = -1.0\n", "")),
        &["term[1].target"],
    );
    rejects(
        &with_term(&GOOD.replace("width = 0.5", "width = nan")),
        &["term[1].width", "finite"],
    );
    rejects(
        &with_term(&format!("{GOOD}\nmin = 3")),
        &["term[1].limits", "not both"],
    );
    rejects(
        &with_term(&format!("{GOOD}\ntravel = 3")),
        &["term[1].travel", "not both"],
    );
    rejects(&with_term(&format!("{GOOD}\nweight = 3")), &["weight"]);
    // Bounds.
    rejects(
        &format!("{HEAD}LCA9 = {{ z = [0.0, 1.0] }}\n[[term]]\n{GOOD}\n"),
        &["bounds.LCA9", "unknown hardpoint"],
    );
    rejects(
        &format!("{HEAD}UCA3 = {{ w = [0.0, 1.0] }}\n[[term]]\n{GOOD}\n"),
        &["w"],
    );
    rejects(
        &format!("{HEAD}UCA3 = {{ z = [1.0, 0.0] }}\n[[term]]\n{GOOD}\n"),
        &["bounds.UCA3.z", "greater"],
    );
    rejects(
        &format!("suspension = \"suspension.toml\"\n[[term]]\n{GOOD}\n"),
        &["bounds", "no free coordinates"],
    );
    rejects(HEAD, &["term"]);
    rejects(
        &format!("{HEAD}UCA3 = {{ z = [1.0, 2.0, 3.0] }}\n[[term]]\n{GOOD}\n"),
        &["bounds.UCA3.z", "found 3"],
    );
    rejects(
        &with_term(&GOOD.replace("[-1.5, -0.5]", "[-1.5]")),
        &["term[1].limits", "found 1"],
    );
    // Location: line and column of the offending value.
    let e = parse(&with_term(&GOOD.replace("width = 0.5", "width = 0"))).unwrap_err();
    assert!(e.starts_with("p.toml:11:"), "{e}");
}

#[test]
fn a_start_point_outside_its_bounds_is_a_warning_that_names_it() {
    let text = "suspension = \"suspension.toml\"\n[bounds]\nLCA3 = { z = [-100.0, -90.0] }\n";
    let p = parse(&format!("{text}[[term]]\n{GOOD}\n")).unwrap();
    assert_eq!(p.warnings.len(), 1);
    assert!(
        p.warnings[0].contains("LCA3.z") && p.warnings[0].contains("-140"),
        "{:?}",
        p.warnings
    );
}

/// Thesis eq. 164–166 computed here from the VulpesR reference values (reproduced by an
/// independent numerical solver), against the library's evaluation of the same design.
#[test]
fn objective_of_the_vulpes_design_by_hand() {
    let p = Problem::load(format!("{EXAMPLES}/wide.toml")).unwrap();
    let sp = SuspensionProblem::new(&p).unwrap();
    // (value of VulpesR, target, significance, width, flatness) for the 21 terms of wide.toml.
    let rows: [(f64, f64, f64, f64, f64); 21] = [
        (-2.6529, -2.65, 90.0, 0.5, 1.0),
        (-0.9786, -0.98, 100.0, 0.8, 1.0),
        (-0.0758, -0.07, 5.0, 0.1, 2.0),
        (0.0469, 0.04, 5.0, 0.1, 2.0),
        (5.8726, 5.87, 30.0, 2.0, 5.0),
        (55.9934, 55.99, 2.0, 100.0, 3.0),
        (21.955, 21.96, 30.0, 10000.0, 4.0),
        (10.3066, 10.31, 2.0, 10.0, 2.0),
        (7.1653, 7.17, 2.0, 10.0, 2.0),
        (13.685, 13.69, 2.0, 100.0, 2.0),
        (6.7645, 6.76, 2.0, 100.0, 2.0),
        (-4.9331, -4.93, 2.0, 100.0, 2.0),
        (0.7567, 0.76, 2.0, 100.0, 2.0),
        (-0.7701, -0.77, 2.0, 100.0, 2.0),
        (0.7378, 0.74, 2.0, 100.0, 2.0),
        (79.902, 79.9, 2.0, 10.0, 2.0),
        (96.589, 96.59, 2.0, 10.0, 2.0),
        (81.407, 81.41, 2.0, 10.0, 2.0),
        (-22.828, -22.83, 2.0, 10.0, 2.0),
        (-39.711, -39.71, 2.0, 10.0, 2.0),
        (-38.486, -38.49, 2.0, 10.0, 2.0),
    ];
    let total: f64 = rows.iter().map(|r| r.2).sum();
    let by_hand = 1.0
        - rows
            .iter()
            .map(|&(x, t, s, m, k)| s / total * (-(x - t).abs().powf(k) / m).exp())
            .sum::<f64>();
    let x = sp.start_point();
    let mut g = vec![0.0; sp.n_constraints()];
    let f = sp.evaluate(&x, &mut g);
    // The reference values carry 4–5 digits; the objective is smooth in them.
    assert!((f - by_hand).abs() < 2e-4, "library {f}, by hand {by_hand}");
    // VulpesR misses four wide-problem limits: toe down (−0.0758 < −0.07), toe up
    // (0.0469 > 0.04), caster trail (21.96 > 20) and LCA3 free radius (79.90 < 80).
    let e = sp.evaluate_design(&x);
    assert!(!e.feasible());
    let missed: Vec<String> = sp
        .missed_limits(&x)
        .iter()
        .map(|(t, _, _)| t.label())
        .collect();
    assert_eq!(
        missed,
        [
            "toe down",
            "toe up",
            "caster_trail reference",
            "lca3_free_radius reference"
        ],
        "{missed:?}"
    );
    assert!(
        (e.max_violation - 1.955).abs() < 1e-2,
        "{}",
        e.max_violation
    );
}

#[test]
fn weights_are_the_normalised_significances() {
    let p = Problem::load(format!("{EXAMPLES}/wide.toml")).unwrap();
    let w = p.weights();
    assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    // Thesis Table 9: camber down 0.31, camber up 0.345, caster 0.103.
    assert!(
        (w[0] - 0.31).abs() < 5e-3 && (w[1] - 0.345).abs() < 5e-3 && (w[4] - 0.103).abs() < 5e-3
    );
}

/// Parsing reads no file: a problem naming a suspension that does not exist parses, and
/// `Problem::load` says which suspension it could not read, and for which problem.
#[test]
fn parsing_reads_no_file_and_loading_names_the_missing_suspension() {
    let text = with_term(GOOD).replace("suspension.toml", "missing.toml");
    let spec = ProblemSpec::parse(&text, "p.toml").unwrap();
    assert_eq!(spec.suspension, Path::new("missing.toml"));
    assert_eq!(spec.travel, None);
    let dir = std::env::temp_dir().join(format!("hardpoint-problem-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("p.toml");
    std::fs::write(&path, &text).unwrap();
    let e = Problem::load(&path).unwrap_err().to_string();
    std::fs::remove_dir_all(&dir).ok();
    assert!(e.contains("missing.toml") && e.contains("p.toml"), "{e}");
}

/// `Problem::issues` applies the parser's rules to a problem edited in code, and lists every
/// broken one with its key.
#[test]
fn issues_lists_every_broken_rule_of_an_edited_problem() {
    let mut p = parse(&with_term(GOOD)).unwrap();
    assert_eq!(p.issues(), vec![]);
    p.variables[0].lower = 10.0;
    p.variables[0].upper = -10.0;
    p.terms[0].width = 0.0;
    p.terms.push(p.terms[0].clone());
    p.terms[1].width = 1.0;
    p.terms[1].target = None;
    let keys: Vec<String> = p.issues().into_iter().map(|i| i.to_string()).collect();
    assert_eq!(keys.len(), 3, "{keys:?}");
    assert!(
        keys[0].starts_with("bounds.LCA3.z: lower bound 10"),
        "{keys:?}"
    );
    assert!(
        keys[1].starts_with("term[1].width: must be > 0"),
        "{keys:?}"
    );
    assert!(
        keys[2].starts_with("term[2].target: a term with significance > 0"),
        "{keys:?}"
    );
    p.terms.clear();
    p.variables.clear();
    let keys: Vec<String> = p.issues().into_iter().map(|i| i.key).collect();
    assert_eq!(keys, ["term", "bounds"]);
}
