//! Every backend on problems with known optima; bounds are never left; multi-start is
//! reproducible across thread counts.

use hardpoint_optim::{
    Budget, LocalProblem, MultiStart, Problem, Registry, SlsqpRs, SuspensionProblem, multistart,
    start_point,
};
use std::sync::Mutex;
use std::sync::atomic::AtomicBool;

mod common;
use common::Toy;

/// min (x+1)² + (y−0.25)² on [0, 1]²: optimum on the bound x = 0, y = 0.25.
struct OnBound;
impl LocalProblem for OnBound {
    fn dim(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        0
    }
    fn lower(&self) -> &[f64] {
        &[0.0, 0.0]
    }
    fn upper(&self) -> &[f64] {
        &[1.0, 1.0]
    }
    fn evaluate(&self, x: &[f64], _g: &mut [f64]) -> f64 {
        (x[0] + 1.0).powi(2) + (x[1] - 0.25).powi(2)
    }
}

/// Records every point a backend evaluates.
struct Recorder<'a, P: LocalProblem> {
    inner: &'a P,
    seen: Mutex<Vec<Vec<f64>>>,
}
impl<P: LocalProblem> LocalProblem for Recorder<'_, P> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn n_constraints(&self) -> usize {
        self.inner.n_constraints()
    }
    fn lower(&self) -> &[f64] {
        self.inner.lower()
    }
    fn upper(&self) -> &[f64] {
        self.inner.upper()
    }
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        self.seen.lock().unwrap().push(x.to_vec());
        self.inner.evaluate(x, g)
    }
    fn max_violation(&self, x: &[f64], g: &[f64]) -> f64 {
        self.inner.max_violation(x, g)
    }
}

fn backends() -> Vec<String> {
    Registry::builtin().available()
}

#[test]
fn builtin_backends_include_the_pure_rust_ones() {
    let names = backends();
    assert!(names.contains(&"cobyla".to_string()));
    assert!(names.contains(&"nelder-mead".to_string()));
    assert!(names.contains(&"slsqp-rs".to_string()));
    #[cfg(feature = "nlopt")]
    {
        assert!(names.contains(&"slsqp".to_string()));
        assert!(names.contains(&"isres".to_string()));
    }
    #[cfg(not(feature = "nlopt"))]
    {
        let e = Registry::builtin()
            .create("slsqp")
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("feature `nlopt`"), "{e}");
        let about = Registry::builtin().describe();
        let slsqp = about.iter().find(|b| b.name == "slsqp").unwrap();
        assert!(!slsqp.available);
        assert!(
            slsqp.about.contains("slsqp-rs"),
            "points to the build-free twin: {slsqp:?}"
        );
    }
}

#[test]
fn every_backend_finds_the_constrained_toy_optimum() {
    for name in backends() {
        let b = Registry::builtin().create(&name).unwrap();
        let evals = if name == "isres" { 20_000 } else { 4_000 };
        let r = b.minimise(&Toy, &[2.5, 0.1], &Budget::evals(evals));
        let tol = if name == "isres" { 5e-2 } else { 2e-3 };
        assert!(
            (r.x[0] - 0.5).abs() < tol && (r.x[1] - 1.5).abs() < tol,
            "{name}: {:?}",
            r.x
        );
        assert!((r.f - 0.5).abs() < 2.0 * tol, "{name}: f = {}", r.f);
        assert!(Toy.max_violation(&r.x, &r.g) <= 1e-6, "{name}: {:?}", r.g);
        assert!(
            r.evaluations <= evals + 1,
            "{name}: {} evaluations",
            r.evaluations
        );
    }
}

#[test]
fn every_backend_stops_at_the_bound_and_never_leaves_it() {
    for name in backends() {
        let b = Registry::builtin().create(&name).unwrap();
        let rec = Recorder {
            inner: &OnBound,
            seen: Mutex::new(Vec::new()),
        };
        let evals = if name == "isres" { 20_000 } else { 3_000 };
        let r = b.minimise(&rec, &[0.9, 0.9], &Budget::evals(evals));
        assert!(r.x[0] >= 0.0 && r.x[0] < 1e-3, "{name}: {:?}", r.x);
        assert!((r.x[1] - 0.25).abs() < 2e-2, "{name}: {:?}", r.x);
        for x in rec.seen.lock().unwrap().iter() {
            assert!(
                x.iter().all(|v| (0.0..=1.0).contains(v)),
                "{name} evaluated {x:?}"
            );
        }
    }
}

/// A budget spent before or during a backend's first steps — fewer evaluations than
/// Nelder–Mead's initial simplex, a deadline already passed, the stop flag already set (what
/// `--max-evals`, `--time` and Ctrl-C do to the run under way) — ends the run with a result
/// inside the bounds, never a panic, and spends at most the budget (plus the one evaluation
/// of the box centre a run that evaluated nothing reports).
#[test]
fn every_backend_ends_cleanly_on_a_spent_budget() {
    let wide = wide();
    let stop = AtomicBool::new(true);
    let problems: [(&str, &dyn LocalProblem); 2] = [("toy", &Toy), ("wide", &wide)];
    for name in backends() {
        let b = Registry::builtin().create(&name).unwrap();
        for (what, problem) in problems {
            let x0 = start_point(1, 0, problem.lower(), problem.upper());
            let budgets = [
                ("1 evaluation", Budget::evals(1), 1),
                ("5 evaluations", Budget::evals(5), 5),
                (
                    "a passed deadline",
                    Budget {
                        max_evals: 1000,
                        deadline: Some(std::time::Instant::now()),
                        stop: None,
                    },
                    1000,
                ),
                (
                    "the stop flag",
                    Budget {
                        max_evals: 1000,
                        deadline: None,
                        stop: Some(&stop),
                    },
                    1000,
                ),
            ];
            for (how, budget, max) in budgets {
                // COBYLA builds its first linear models from n + 1 points and has no forced
                // stop: its budget is at least n + 2 evaluations (`Cobyla::minimise`).
                let max = if name == "cobyla" {
                    max.max(problem.dim() + 2)
                } else {
                    max
                };
                let r = b.minimise(problem, &x0, &budget);
                let inside =
                    r.x.iter()
                        .zip(problem.lower().iter().zip(problem.upper()))
                        .all(|(x, (l, u))| x >= l && x <= u);
                assert!(inside, "{name} on {what} with {how}: {:?}", r.x);
                assert_eq!(r.g.len(), problem.n_constraints(), "{name} on {what}");
                assert!(
                    r.evaluations <= max + 1,
                    "{name} on {what} with {how}: {} evaluations",
                    r.evaluations
                );
            }
        }
    }
}

fn wide() -> SuspensionProblem {
    let p = Problem::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/wide.toml"
    ))
    .unwrap();
    SuspensionProblem::new(&p).unwrap()
}

#[test]
fn suspension_bounds_are_never_left() {
    let sp = wide();
    for name in backends() {
        let b = Registry::builtin().create(&name).unwrap();
        let rec = Recorder {
            inner: &sp,
            seen: Mutex::new(Vec::new()),
        };
        let cfg = MultiStart {
            max_starts: Some(3),
            time_limit: None,
            threads: 1,
            seed: 3,
            max_evals: Some(600),
            ..Default::default()
        };
        let out = multistart(&rec, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {});
        assert_eq!(out.runs.len(), 3);
        let (lo, hi) = (sp.lower(), sp.upper());
        let seen = rec.seen.lock().unwrap();
        assert!(seen.len() > 100, "{name}: {} evaluations", seen.len());
        for x in seen.iter().chain(out.runs.iter().map(|r| &r.result.x)) {
            for i in 0..x.len() {
                assert!(
                    x[i] >= lo[i] && x[i] <= hi[i],
                    "{name}: variable {i} = {} outside [{}, {}]",
                    x[i],
                    lo[i],
                    hi[i]
                );
            }
        }
        // The design's hardpoints carry the run's value in each free coordinate and the
        // file's value in every other one (the WCN is never free in the wide problem).
        let x = &out.runs[0].result.x;
        let hp = sp.hardpoints(x);
        let file = sp.problem().suspension.hardpoints;
        let vars = &sp.problem().variables;
        for (h, p) in file.iter() {
            for axis in 0..3 {
                let free = vars.iter().position(|v| v.hardpoint == h && v.axis == axis);
                let want = free.map_or(p[axis], |i| x[i]);
                assert_eq!(hp[h][axis], want, "{name}: {h:?} axis {axis}");
            }
        }
        assert_eq!(hp.0[8], file.0[8]);
        assert!(
            x.iter().zip(sp.start_point()).any(|(a, b)| *a != b),
            "{name}: never moved"
        );
    }
}

#[test]
fn multistart_is_reproducible_across_thread_counts() {
    for name in ["cobyla", "slsqp-rs"] {
        reproducible_across_thread_counts(name);
    }
}

fn reproducible_across_thread_counts(name: &str) {
    let sp = wide();
    let b = Registry::builtin().create(name).unwrap();
    let run = |threads| {
        let cfg = MultiStart {
            max_starts: Some(8),
            time_limit: None,
            threads,
            seed: 42,
            max_evals: Some(500),
            ..Default::default()
        };
        multistart(&sp, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {})
    };
    let one = run(1);
    let two = run(2);
    let three = run(3);
    assert_eq!(one.runs.len(), 8);
    for (a, b) in one
        .runs
        .iter()
        .zip(&two.runs)
        .chain(one.runs.iter().zip(&three.runs))
    {
        assert_eq!(a.start, b.start, "{name}");
        assert_eq!(a.x0, b.x0, "{name}");
        assert_eq!(a.result.x, b.result.x, "{name}");
        assert_eq!(a.result.f, b.result.f, "{name}");
        assert_eq!(a.result.evaluations, b.result.evaluations, "{name}");
        assert_eq!(a.feasible, b.feasible, "{name}");
    }
    // A different seed gives different starts.
    let cfg = MultiStart {
        max_starts: Some(2),
        time_limit: None,
        threads: 1,
        seed: 43,
        ..Default::default()
    };
    let other = multistart(&sp, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {});
    assert_ne!(
        other.runs[0].x0,
        one.runs
            .iter()
            .find(|r| r.start == other.runs[0].start)
            .unwrap()
            .x0
    );
}

#[test]
fn the_wide_problem_has_feasible_designs_and_results_are_sorted() {
    let sp = wide();
    let b = Registry::builtin().create("cobyla").unwrap();
    let cfg = MultiStart {
        max_starts: Some(16),
        time_limit: None,
        threads: 2,
        seed: 1,
        ..Default::default()
    };
    let out = multistart(&sp, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {});
    assert!(out.runs.iter().any(|r| r.feasible), "no feasible run in 16");
    for w in out.runs.windows(2) {
        assert!(w[0].feasible >= w[1].feasible);
        if w[0].feasible && w[1].feasible {
            assert!(w[0].result.f <= w[1].result.f);
        }
        if !w[0].feasible && !w[1].feasible {
            assert!(w[0].scaled_violation <= w[1].scaled_violation);
        }
    }
    // A run reported feasible meets every limit of the problem when re-evaluated.
    for r in out.runs.iter().filter(|r| r.feasible) {
        let e = sp.evaluate_design(&r.result.x);
        assert!(e.feasible(), "{e:?}");
        assert!((e.objective - r.result.f).abs() < 1e-12);
        for (t, v) in sp.problem().terms.iter().zip(&e.values) {
            let v = v.unwrap();
            if let Some(lo) = t.min {
                assert!(v >= lo - 1e-6, "{}: {v} < {lo}", t.label());
            }
            if let Some(hi) = t.max {
                assert!(v <= hi + 1e-6, "{}: {v} > {hi}", t.label());
            }
        }
    }
}

#[test]
fn the_target_and_the_stop_flag_end_the_search() {
    let sp = wide();
    let b = Registry::builtin().create("cobyla").unwrap();
    // Any feasible design meets a target of 1: the search ends at the first one.
    let cfg = MultiStart {
        max_starts: Some(64),
        time_limit: None,
        threads: 1,
        seed: 1,
        target: Some(1.0),
        ..Default::default()
    };
    let out = multistart(&sp, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {});
    assert_eq!(out.stop_reason, hardpoint_optim::StopReason::Target);
    assert!(out.runs.len() < 64);
    assert_eq!(out.runs.iter().filter(|r| r.feasible).count(), 1);
    // A stop raised by the observer (as Ctrl-C does) ends it after the run under way, and
    // the finished runs are kept.
    let stop = AtomicBool::new(false);
    let cfg = MultiStart {
        target: None,
        max_evals: Some(300),
        ..cfg
    };
    let out = multistart(&sp, b.as_ref(), &cfg, &stop, &|p, _| {
        if p.runs == 3 {
            stop.store(true, std::sync::atomic::Ordering::Relaxed);
        }
    });
    assert_eq!(out.stop_reason, hardpoint_optim::StopReason::User);
    assert_eq!(out.runs.len(), 3);
}

/// SLSQP in the unit box converges on the wide problem: from 8 random starts most runs end
/// within 0.001 of a perfect score, where the same method in millimetres stops short of it
/// (its first quasi-Newton model, the identity, is far too stiff in mm).
#[test]
fn slsqp_in_the_unit_box_converges_on_the_wide_problem() {
    let sp = wide();
    let near_optimal = |b: &SlsqpRs| {
        let cfg = MultiStart {
            max_starts: Some(8),
            time_limit: None,
            threads: 2,
            seed: 1,
            ..Default::default()
        };
        let out = multistart(&sp, b, &cfg, &AtomicBool::new(false), &|_, _| {});
        let good = out.runs.iter().filter(|r| r.feasible && r.result.f < 1e-3);
        good.count()
    };
    let scaled = near_optimal(&SlsqpRs::default());
    let in_mm = near_optimal(&SlsqpRs {
        unit_box: false,
        ..SlsqpRs::default()
    });
    assert!(scaled >= 4, "{scaled} of 8 runs below 0.001");
    assert!(in_mm < scaled, "in mm {in_mm}, in the unit box {scaled}");
}

/// The pure-Rust SLSQP is a translation of NLopt's: from the same starts, with the same
/// settings and the same derivative cache, both give the same runs, bit for bit.
#[cfg(feature = "nlopt")]
#[test]
fn slsqp_rs_gives_nlopts_slsqp_runs() {
    let sp = wide();
    let run = |name: &str| {
        let b = Registry::builtin().create(name).unwrap();
        let cfg = MultiStart {
            max_starts: Some(6),
            time_limit: None,
            threads: 2,
            seed: 7,
            ..Default::default()
        };
        multistart(&sp, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {})
    };
    let (nlopt, rs) = (run("slsqp"), run("slsqp-rs"));
    assert_eq!(nlopt.runs.len(), 6);
    assert!(nlopt.runs.iter().any(|r| r.feasible), "a feasible run in 6");
    for (a, b) in nlopt.runs.iter().zip(&rs.runs) {
        assert_eq!(a.start, b.start);
        assert_eq!(a.result, b.result, "start {}", a.start);
    }
}

/// Left of x = 1 the "design" cannot be evaluated (as a suspension that does not assemble:
/// the suspension problem's constant constraint values and an infinite violation); right of
/// it, it can, but misses its one limit by twice as much as those constant values say.
struct Cliff;
impl LocalProblem for Cliff {
    fn dim(&self) -> usize {
        1
    }
    fn n_constraints(&self) -> usize {
        1
    }
    fn lower(&self) -> &[f64] {
        &[0.0]
    }
    fn upper(&self) -> &[f64] {
        &[2.0]
    }
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        if x[0] < 1.0 {
            g[0] = hardpoint_optim::INFEASIBLE_CONSTRAINT;
            hardpoint_optim::INFEASIBLE_OBJECTIVE
        } else {
            g[0] = 2.0 * hardpoint_optim::INFEASIBLE_CONSTRAINT;
            0.5
        }
    }
    fn max_violation(&self, x: &[f64], g: &[f64]) -> f64 {
        if x[0] < 1.0 { f64::INFINITY } else { -g[0] }
    }
}

/// A point that cannot be evaluated is never a run's best while it has seen one that can,
/// however large that one's violations (a run of SLSQP from a start that did not assemble
/// once reported the start, and the summary called it the least-violating design).
#[test]
fn a_design_that_cannot_be_evaluated_ranks_after_every_one_that_can() {
    for order in [[0.5, 1.5], [1.5, 0.5]] {
        let mut ev = hardpoint_optim::Evaluator::new(&Cliff);
        for x in order {
            ev.eval(&[x]);
        }
        let r = ev.finish(hardpoint_optim::LocalStatus::Converged);
        assert_eq!(r.x, [1.5], "evaluated in the order {order:?}");
    }
    // Across runs: a backend that ends its first run where nothing can be evaluated and its
    // second where the design misses its limit by 20.
    struct Fixed(std::sync::atomic::AtomicUsize);
    impl hardpoint_optim::Optimiser for Fixed {
        fn minimise(
            &self,
            problem: &dyn LocalProblem,
            _x0: &[f64],
            _budget: &Budget,
        ) -> hardpoint_optim::LocalResult {
            let k = self.0.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let mut ev = hardpoint_optim::Evaluator::new(problem);
            ev.eval(&[[0.5, 1.5][k]]);
            ev.finish(hardpoint_optim::LocalStatus::Converged)
        }
    }
    // (Without restoration: this backend has two answers only.)
    let cfg = MultiStart {
        max_starts: Some(2),
        time_limit: None,
        threads: 1,
        seed: 1,
        restore: false,
        ..Default::default()
    };
    let b = Fixed(0.into());
    let out = multistart(&Cliff, &b, &cfg, &AtomicBool::new(false), &|_, _| {});
    assert_eq!(out.runs[0].result.x, [1.5]);
    assert_eq!(out.runs[0].scaled_violation, 20.0);
    assert_eq!(out.runs[1].result.x, [0.5]);
    assert_eq!(out.runs[1].scaled_violation, f64::INFINITY);
}
