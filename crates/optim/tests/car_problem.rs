//! Car problems: each term's value is the car library's for the design (read from the right
//! wheel, motion and balance), the design changes only the named axle's coordinate, the
//! objective and limits are the thesis's formulas written out here, a short optimisation
//! improves the start and meets every limit, and bad files name the field.

mod common;

use common::{beside_examples, example};
use hardpoint_car::{Car, CarFile, CarMotion};
use hardpoint_kinematics::Hardpoint;
use hardpoint_optim::{CarProblem, LocalProblem, MultiStart, Registry, multistart};
use std::sync::atomic::AtomicBool;

fn problem() -> CarProblem {
    CarProblem::load(example("car-problem.toml")).unwrap()
}

#[test]
fn each_term_reads_the_car_librarys_value() {
    let p = problem();
    let x = p.start_point();
    let values = p.values(&x).unwrap();
    let car = Car::new(CarFile::load(example("car.toml")).unwrap()).unwrap();
    let at = |m: CarMotion| car.position(&m).unwrap();
    let turn = at(CarMotion::steering(90.0));
    let rolled = at(CarMotion {
        roll: 1.5,
        ..CarMotion::steering(90.0)
    });
    let heave = at(CarMotion {
        heave: 20.0,
        ..CarMotion::default()
    });
    let want = [
        turn.ackermann.unwrap(),
        rolled.wheels[1].characteristics.camber,
        heave.wheels[0].characteristics.toe,
        car.pitch_balance().unwrap().anti_dive_front.unwrap(),
        car.roll_balance().unwrap().lltd_front.unwrap(),
    ];
    assert_eq!(values, want);
}

#[test]
fn a_design_moves_only_its_axles_coordinate() {
    let p = problem();
    let mut x = p.start_point();
    let i = p
        .variables()
        .iter()
        .position(|v| v.label() == "front.TR2.x")
        .unwrap();
    x[i] = -700.0;
    let d = p.design(&x);
    assert_eq!(d.front.hardpoints[Hardpoint::Tr2].x, -700.0);
    assert_eq!(d.rear, p.car().rear);
    let mut start = p.car().front.clone();
    start.hardpoints[Hardpoint::Tr2].x = -700.0;
    assert_eq!(d.front, start);
}

/// exp(−|v − t|^k / m) (thesis eq. 164).
fn bell(v: f64, t: f64, m: f64, k: f64) -> f64 {
    (-(v - t).abs().powf(k) / m).exp()
}

#[test]
fn objective_and_constraints_are_the_thesis_formulas() {
    let p = problem();
    let x = p.start_point();
    let v = p.values(&x).unwrap();
    let terms = p.terms();
    let total: f64 = terms.iter().map(|t| t.significance).sum();
    let sum: f64 = terms
        .iter()
        .zip(&v)
        .filter(|(t, _)| t.significance > 0.0)
        .map(|(t, &v)| t.significance / total * bell(v, t.target.unwrap(), t.width, t.flatness))
        .sum();
    let mut g = vec![0.0; p.n_constraints()];
    let f = p.evaluate(&x, &mut g);
    assert!((f - (1.0 - sum)).abs() < 1e-12, "{f} vs {}", 1.0 - sum);
    assert_eq!(g[0], 1.0, "assembles");
    // Every term here has a two-sided limit but camber (none): one band each, in term order,
    // 1 − |v − mid| / half.
    let bands: Vec<f64> = terms
        .iter()
        .zip(&v)
        .filter_map(|(t, &v)| {
            let (lo, hi) = (t.min?, t.max?);
            Some(1.0 - (v - 0.5 * (lo + hi)).abs() / (0.5 * (hi - lo)))
        })
        .collect();
    assert_eq!(g.len(), 1 + bands.len());
    for (got, want) in g[1..].iter().zip(&bands) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
    // The example's front starts with anti-dive below 0: infeasible by that much.
    let e = p.evaluate_design(&x);
    assert!((e.max_violation - (0.0 - v[3])).abs() < 1e-12);
    assert!(!e.feasible());
}

#[test]
fn a_short_optimisation_meets_every_limit_and_improves_the_start() {
    let p = problem();
    let mut g = vec![0.0; p.n_constraints()];
    let start = p.evaluate(&p.start_point(), &mut g);
    let backend = Registry::builtin().create("slsqp-rs").unwrap();
    let cfg = MultiStart {
        max_starts: Some(6),
        time_limit: None,
        threads: 2,
        seed: 3,
        ..Default::default()
    };
    let out = multistart(
        &p,
        backend.as_ref(),
        &cfg,
        &AtomicBool::new(false),
        &|_, _| {},
    );
    let best = out.best().unwrap();
    assert!(best.feasible);
    assert!(best.result.f < start, "{} vs start {start}", best.result.f);
    let e = p.evaluate_design(&best.result.x);
    assert!(e.feasible() && e.values[3].unwrap() >= 0.0);
    for (x, v) in best.result.x.iter().zip(p.variables()) {
        assert!(*x >= v.variable.lower && *x <= v.variable.upper);
    }
}

/// The example with `edit` applied, in a folder with the car's files.
fn edited(edit: impl Fn(&str) -> String) -> (tempfile::TempDir, Result<CarProblem, String>) {
    let text = edit(&std::fs::read_to_string(example("car-problem.toml")).unwrap());
    let (dir, path) = beside_examples(&text, &["car.toml", "front.toml", "suspension.toml"]);
    let p = CarProblem::load(&path).map_err(|e| e.to_string());
    (dir, p)
}

#[test]
fn an_axle_term_is_a_term_on_each_of_its_wheels_with_half_the_significance() {
    let (_dir, p) = edited(|t| t.replacen("wheel = \"FL\"", "axle = \"front\"", 1));
    let p = p.unwrap();
    let labels: Vec<String> = p.terms().iter().map(|t| t.label()).collect();
    assert_eq!(
        labels[2..4],
        ["toe FL at heave 20 mm", "toe FR at heave 20 mm"],
        "{labels:?}"
    );
    let original = problem();
    assert_eq!(p.terms().len(), original.terms().len() + 1);
    let one = &original.terms()[2];
    for t in &p.terms()[2..4] {
        assert_eq!(t.significance, one.significance / 2.0);
        assert_eq!((t.target, t.min, t.max), (one.target, one.min, one.max));
        assert_eq!(
            (t.width, t.flatness, t.motion),
            (one.width, one.flatness, one.motion)
        );
    }
    let car = Car::new(CarFile::load(example("car.toml")).unwrap()).unwrap();
    let heave = car
        .position(&CarMotion {
            heave: 20.0,
            ..CarMotion::default()
        })
        .unwrap();
    let values = p.values(&p.start_point()).unwrap();
    assert_eq!(
        values[2..4],
        [
            heave.wheels[0].characteristics.toe,
            heave.wheels[1].characteristics.toe
        ]
    );
    // The axle shares one term's weight: the other terms weigh as in the original problem.
    let weights = |p: &CarProblem| {
        let sum: f64 = p.terms().iter().map(|t| t.significance).sum();
        p.terms()
            .iter()
            .map(|t| t.significance / sum)
            .collect::<Vec<_>>()
    };
    let (w, w0) = (weights(&p), weights(&original));
    assert_eq!(w[2] + w[3], w0[2]);
    assert_eq!([w[0], w[1], w[4], w[5]], [w0[0], w0[1], w0[3], w0[4]]);

    let (_d, rear) = edited(|t| t.replacen("wheel = \"FL\"", "axle = \"REAR\"", 1));
    let rear: Vec<String> = rear.unwrap().terms().iter().map(|t| t.label()).collect();
    assert_eq!(
        rear[2..4],
        ["toe RL at heave 20 mm", "toe RR at heave 20 mm"]
    );
}

#[test]
fn bad_axle_terms_name_the_field() {
    let err = |edit: &dyn Fn(&str) -> String| edited(edit).1.unwrap_err();
    let e = err(&|t| t.replacen("wheel = \"FL\"", "axle = \"middle\"", 1));
    assert!(
        e.contains("term[3].axle") && e.contains("unknown axle `middle`"),
        "{e}"
    );
    let e = err(&|t| t.replacen("wheel = \"FL\"", "wheel = \"FL\"\naxle = \"front\"", 1));
    assert!(e.contains("term[3].axle") && e.contains("not both"), "{e}");
    let e = err(&|t| {
        t.replacen(
            "characteristic = \"ackermann\"",
            "characteristic = \"ackermann\"\naxle = \"front\"",
            1,
        )
    });
    assert!(
        e.contains("term[1].axle") && e.contains("not of a wheel"),
        "{e}"
    );
}

fn load_error(edit: impl Fn(&str) -> String) -> String {
    edited(edit).1.unwrap_err()
}

#[test]
fn bad_files_name_the_field() {
    let e = load_error(|t| t.replacen("wheel = \"FR\"\n", "", 1));
    assert!(
        e.contains("term[2].wheel") && e.contains("give wheel"),
        "{e}"
    );
    let e = load_error(|t| t.replacen("wheel = \"FR\"", "wheel = \"XX\"", 1));
    assert!(e.contains("unknown wheel `XX`"), "{e}");
    let e = load_error(|t| {
        t.replacen(
            "characteristic = \"lltd_front\"",
            "characteristic = \"lltd_front\"\nroll = 1.0",
            1,
        )
    });
    assert!(
        e.contains("term[5].characteristic") && e.contains("at rest"),
        "{e}"
    );
    let e = load_error(|t| t.replacen("\"ackermann\"", "\"wobble\"", 1));
    assert!(
        e.contains("unknown characteristic `wobble`") && e.contains("roll_gradient"),
        "{e}"
    );
    let e = load_error(|t| t.replacen("TR1 = {", "XYZ = {", 1));
    assert!(e.contains("bounds.front.XYZ"), "{e}");
    let e = load_error(|t| t.replacen("limits = [10.0, 100.0]", "limits = [100.0, 10.0]", 1));
    assert!(e.contains("term[1].max") && e.contains("greater"), "{e}");
    let e = load_error(|t| t.replacen("car = \"car.toml\"", "car = \"none.toml\"", 1));
    assert!(e.contains("the car named in"), "{e}");
}

#[test]
fn an_asymmetric_car_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    for f in ["front.toml", "suspension.toml", "car-problem.toml"] {
        std::fs::copy(example(f), dir.path().join(f)).unwrap();
    }
    // The rear axle named side by side (the same left file twice would be refused as a left
    // corner on the right, so the right one is the left one with its lateral coordinates
    // negated: SAE points are `[x, y, z]` with y the lateral one).
    let rear = std::fs::read_to_string(example("suspension.toml")).unwrap();
    let mut table: toml::Table = toml::from_str(&rear).unwrap();
    table.remove("packaging");
    for section in ["hardpoints", "actuation", "anti_roll_bar"] {
        if let Some(toml::Value::Table(t)) = table.get_mut(section) {
            for (_, v) in t.iter_mut() {
                if let toml::Value::Array(a) = v
                    && a.len() == 3
                {
                    let y = a[1].as_float().unwrap();
                    a[1] = (-y).into();
                }
            }
        }
    }
    std::fs::write(
        dir.path().join("rear-right.toml"),
        toml::to_string(&table).unwrap(),
    )
    .unwrap();
    let car = std::fs::read_to_string(example("car.toml"))
        .unwrap()
        .replacen(
            "rear = \"suspension.toml\"",
            "rear_left = \"suspension.toml\"\nrear_right = \"rear-right.toml\"",
            1,
        );
    std::fs::write(dir.path().join("car.toml"), car).unwrap();
    // The car itself builds.
    hardpoint_car::Car::new(hardpoint_car::CarFile::load(dir.path().join("car.toml")).unwrap())
        .unwrap();
    let e = CarProblem::load(dir.path().join("car-problem.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("car-problem.toml")
            && e.contains("rear_left/rear_right")
            && e.contains("symmetric"),
        "{e}"
    );
}
