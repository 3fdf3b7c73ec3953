//! The Optimise view's design guidance driven headless on the bundled wide problem: "What
//! moves this?" against the library's ranking, Fix and Apply against the library's fix, and the
//! tolerance histograms against the library's Monte Carlo.

use eframe::egui::Vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hardpoint_gui::optimise::OptimiseState;
use hardpoint_gui::optimise::sensitivity::Goal;
use hardpoint_gui::optimise::what_moves::{LISTED, moves_text};
use hardpoint_gui::{HardpointApp, View};
use hardpoint_guidance::fix::{FixSettings, FixStatus, fix};
use hardpoint_guidance::tolerance::spread;
use hardpoint_guidance::{Model, jacobian, rank};
use hardpoint_optim::{FEASIBILITY_TOL, Problem, SuspensionProblem};
use std::time::{Duration, Instant};

fn harness() -> Harness<'static, HardpointApp> {
    let mut app = HardpointApp::example();
    app.view_state_mut().set_view(View::Optimise);
    let mut h = Harness::builder()
        .with_size(Vec2::new(1800.0, 1100.0))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app);
    h.run_steps(8);
    h
}

fn optimise<'a>(h: &'a Harness<'static, HardpointApp>) -> &'a OptimiseState {
    h.state().jobs().optimise()
}

fn problem(h: &Harness<'static, HardpointApp>) -> Problem {
    optimise(h).problem.clone().expect("the wide problem loads")
}

/// Steps the app until `done` holds (at most three minutes), then lets it settle (a fixed
/// number of frames: a new grid takes more frames to size than `Harness::run` allows).
fn step_until(
    h: &mut Harness<'static, HardpointApp>,
    done: impl Fn(&Harness<'static, HardpointApp>) -> bool,
) {
    let t = Instant::now();
    while !done(h) && t.elapsed() < Duration::from_secs(180) {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    assert!(done(h), "timed out");
    h.run_steps(8);
}

fn term_index(p: &Problem, label: &str) -> usize {
    p.terms.iter().position(|t| t.label() == label).unwrap()
}

/// Selecting a term lists the coordinates that move it most in the library's order, with the
/// library's derivatives, and single moves that do bring it to its goal alone.
#[test]
fn what_moves_a_term_is_the_library_ranking_and_its_single_moves_work() {
    let mut h = harness();
    let p = problem(&h);
    let k = term_index(&p, "camber up");
    h.get_by_label("camber up").click();
    h.run_steps(8);
    assert_eq!(optimise(&h).selected_term, k);
    h.get_by_label("What moves camber up?");
    step_until(&mut h, |h| {
        let o = optimise(h);
        o.sensitivity
            .result(o.problem.as_ref().unwrap(), k)
            .is_some()
    });
    let s = optimise(&h)
        .sensitivity
        .result(&p, k)
        .unwrap()
        .clone()
        .expect("the sensitivities of camber up");

    // The library's ranking of this term in the whole problem's model.
    let model = Model::of_problem(&p).unwrap();
    let j = jacobian(&model, &model.design()).unwrap();
    let want = rank::coordinates(&model, &j, k);
    assert_eq!(s.coordinates.len(), want.len());
    for (got, want) in s.coordinates.iter().zip(&want) {
        assert_eq!(got.label, want.label);
        assert!((got.per_mm - want.per_mm).abs() <= 1e-9 * want.per_mm.abs().max(1e-12));
    }
    let groups = rank::groups(&model, &j, k);
    assert_eq!(
        s.groups.iter().map(|m| &m.label).collect::<Vec<_>>(),
        groups.iter().map(|m| &m.label).collect::<Vec<_>>()
    );
    // The listed rows show those coordinates with their derivatives, and the unit.
    // (A coordinate's name is also in the bounds table.)
    for m in want.iter().take(LISTED) {
        assert!(h.query_all_by_label(&m.label).count() >= 2, "{}", m.label);
        assert!(h.query_all_by_label(&format!("{:+.4e}", m.per_mm)).count() >= 1);
    }
    assert!(h.query_all_by_label("deg/mm").count() >= 2);

    // Each single move, applied to the design on its own, brings camber up to its goal
    // (evaluated by the optimiser's exact evaluation, not the guidance).
    assert!(
        !s.single.is_empty(),
        "some coordinate moves camber up alone"
    );
    let sp = SuspensionProblem::new(&p).unwrap();
    let start = model.design();
    for m in &s.single {
        let mut x = start.clone();
        for (label, d) in &m.moves {
            let c = model
                .coordinates()
                .iter()
                .position(|v| &v.label() == label)
                .unwrap();
            x[c] += d;
        }
        let v = sp.values(&x).unwrap()[k];
        assert!((v - m.value_after.unwrap()).abs() < 1e-9, "{}", m.label);
        let t = &p.terms[k];
        match s.goal {
            Goal::ToTarget(target) => assert!((v - target).abs() <= 2.0 * FEASIBILITY_TOL),
            Goal::IntoLimits { min, max } => {
                assert!(min.is_none_or(|lo| v >= lo - FEASIBILITY_TOL));
                assert!(max.is_none_or(|hi| v <= hi + FEASIBILITY_TOL));
            }
            Goal::Met => unreachable!("{t:?} has a target"),
        }
        for v in &p.variables {
            let i = model.coordinate_index(v.hardpoint, v.axis).unwrap();
            assert!(
                x[i] >= v.lower - 1e-9 && x[i] <= v.upper + 1e-9,
                "within the bounds"
            );
        }
    }
    h.get_by_label(&moves_text(&s.single[0].moves));
}

/// Fix runs the library's least-change fix; Apply writes its design into the document (the
/// old one becomes the baseline) and the problem's start, which then meets every limit; Save
/// writes it as a suspension file.
#[test]
fn fix_applies_the_library_move_to_the_document() {
    let mut h = harness();
    let p = problem(&h);
    h.get_by_label("Fix").click();
    h.run_steps(8);
    h.get_by_label("▶ Fix").click();
    step_until(&mut h, |h| optimise(h).fix.result().is_some());
    let r = optimise(&h).fix.result().unwrap().clone().expect("a fix");

    let model = Model::of_problem(&p).unwrap();
    let want = fix(&model, &model.design(), &FixSettings::default()).unwrap();
    assert_eq!(want.status, FixStatus::Fixed);
    assert_eq!(r.fix, want);
    h.get_by_label_contains("✔ fixed in");
    // The move of every coordinate it changes is listed, and a limit it fixes is marked.
    assert_eq!(
        r.moves.len(),
        want.moved.iter().filter(|d| d.abs() > 1e-9).count()
    );
    for (label, d) in &r.moves {
        let c = model
            .coordinates()
            .iter()
            .position(|v| &v.label() == label)
            .unwrap();
        assert_eq!(*d, want.moved[c]);
        assert!(
            h.query_all_by_label(&format!("{d:+.4}")).count() >= 1,
            "{label}"
        );
    }
    assert!(r.limits.iter().any(|l| l.missed_before && !l.missed_after));
    assert!(r.limits.iter().all(|l| !l.missed_after));
    assert!(h.query_all_by_label("✔ fixed").count() >= 1);

    // A violated limit's term, clicked, shows what moves it.
    let violated = r.limits.iter().find(|l| l.missed_before).unwrap();
    let name = hardpoint_gui::optimise::term_name(&violated.term, p.suspension.axle);
    // (The terms table has the name too: click the one in the Fix tab, on the right.)
    let in_fix_tab = h
        .query_all_by_label(&name)
        .max_by(|a, b| a.rect().left().total_cmp(&b.rect().left()))
        .unwrap();
    assert!(in_fix_tab.rect().left() > 1000.0, "{:?}", in_fix_tab.rect());
    in_fix_tab.click();
    h.run_steps(8);
    let k = p.terms.iter().position(|t| *t == violated.term).unwrap();
    assert_eq!(optimise(&h).selected_term, k);
    h.get_by_label(&format!("What moves {name}?"));

    let sp = SuspensionProblem::new(&p).unwrap();
    let fixed = sp.hardpoints(&want.x);
    let before = h.state().workspace().doc().model.susp.hardpoints;
    assert_ne!(before, fixed);
    h.get_by_label("Apply fix").click();
    h.run_steps(8);
    let app = h.state();
    assert_eq!(app.workspace().doc().draft.hardpoints, fixed);
    assert_eq!(app.workspace().doc().model.susp.hardpoints, fixed);
    assert!(app.workspace().doc().is_dirty());
    assert_eq!(
        app.workspace().baseline().unwrap().model.susp.hardpoints,
        before
    );
    let now = problem(&h);
    assert_eq!(now.suspension, h.state().workspace().doc().model.susp);
    h.get_by_label_contains("the problem has changed since this fix");

    // Fixing again: the start now meets every limit.
    h.get_by_label("▶ Fix").click();
    step_until(&mut h, |h| {
        optimise(h)
            .fix
            .result()
            .is_some_and(|r| r.as_ref().is_ok_and(|r| r.problem == now))
    });
    let again = optimise(&h).fix.result().unwrap().clone().unwrap();
    assert_eq!(again.fix.status, FixStatus::AlreadyFeasible);
    h.get_by_label_contains("nothing to fix");

    // Save writes the fixed design (here the start itself) as a suspension file.
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-fix-{}", std::process::id()));
    h.state_mut().jobs_mut().optimise_mut().export_path = dir.join("r").display().to_string();
    h.get_by_label("Save fixed TOML").click();
    h.run_steps(8);
    let saved = hardpoint_kinematics::Suspension::load(dir.join("r-fixed.toml")).unwrap();
    assert_eq!(saved.hardpoints, fixed);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The Tolerance tab runs the library's Monte Carlo: each term's histogram counts every sample
/// that evaluates, its statistics are the library's, and bad settings give the library's
/// message instead of a result.
#[test]
fn tolerance_histograms_count_every_sample_with_the_library_statistics() {
    let mut h = harness();
    let p = problem(&h);
    h.get_by_label("Tolerance").click();
    h.run_steps(8);
    h.state_mut()
        .jobs_mut()
        .optimise_mut()
        .tolerance
        .settings
        .samples = 500;
    h.run_steps(8);
    h.get_by_label("▶ Run tolerance").click();
    step_until(&mut h, |h| optimise(h).tolerance.result().is_some());
    let r = optimise(&h)
        .tolerance
        .result()
        .unwrap()
        .clone()
        .expect("a study");
    assert_eq!(r.samples, 500);
    assert_eq!(r.terms.len(), p.terms.len());

    let model = Model::of_problem_all_coordinates(&p).unwrap();
    let want = spread(&model, &r.settings.tolerances()).unwrap();
    assert_eq!(r.failed, want.failed);
    for (t, w) in r.terms.iter().zip(&want.terms) {
        assert_eq!(
            t.histogram.counts.iter().sum::<usize>(),
            r.samples - r.failed
        );
        assert_eq!((t.spread.mean, t.spread.std), (w.mean, w.std));
        assert_eq!(
            (t.spread.p01, t.spread.p99, t.spread.outside),
            (w.p01, w.p99, w.outside)
        );
    }
    let first = &r.terms[0];
    h.get_by_label(&format!(
        "{} ({})",
        hardpoint_gui::optimise::term_name(&first.term, p.suspension.axle),
        first.term.characteristic.unit()
    ));
    h.get_by_label_contains(&format!(
        "mean {} · std {}",
        hardpoint_characteristics::display::fixed(first.spread.mean, 4),
        hardpoint_characteristics::display::fixed(first.spread.std, 4)
    ));
    h.get_by_label_contains("500 samples");
    // The coordinates that contribute most, as the library ranks them.
    let c = &first.spread.contributions[0];
    assert_eq!(c.coordinate, want.terms[0].contributions[0].coordinate);
    let line = hardpoint_gui::optimise::tolerance_panel::contributors(first, &r);
    assert!(line.starts_with(&format!("most from {} ", r.coordinates[c.coordinate])));
    h.get_by_label(&line);

    // A negative tolerance: the library's rule, no result, no panic.
    h.state_mut()
        .jobs_mut()
        .optimise_mut()
        .tolerance
        .settings
        .tolerance = -1.0;
    h.run_steps(8);
    h.get_by_label("▶ Run tolerance").click();
    step_until(&mut h, |h| {
        optimise(h).tolerance.result().is_some_and(|r| r.is_err())
    });
    h.get_by_label_contains("✖ tolerance: -1 is not a finite number ≥ 0 (mm)");
    // Too many samples for the view.
    {
        let s = &mut h.state_mut().jobs_mut().optimise_mut().tolerance.settings;
        s.tolerance = 0.5;
        s.samples = 5_000_000;
    }
    h.run_steps(8);
    h.get_by_label("▶ Run tolerance").click();
    step_until(&mut h, |h| {
        optimise(h)
            .tolerance
            .result()
            .is_some_and(|r| r.as_ref().is_err_and(|e| e.contains("at most")))
    });
    h.get_by_label_contains("✖ samples: 5000000 (at most 1000000)");
}

/// A problem the guidance cannot work on says why in the view: no free coordinate (nothing
/// moves the term, no move fixes it) and bounds the start cannot meet (lower above upper).
#[test]
fn bad_problems_give_messages_not_panics() {
    let mut h = harness();
    let mut p = problem(&h);
    p.variables.clear();
    h.state_mut().jobs_mut().optimise_mut().problem = Some(p.clone());
    step_until(&mut h, |h| {
        let o = optimise(h);
        o.sensitivity
            .result(o.problem.as_ref().unwrap(), 0)
            .is_some()
    });
    let s = optimise(&h)
        .sensitivity
        .result(&p, 0)
        .unwrap()
        .clone()
        .unwrap();
    assert!(s.coordinates.is_empty() && s.single.is_empty());
    h.get_by_label_contains("No single free coordinate or pair brings it");
    h.get_by_label("Fix").click();
    h.run_steps(8);
    h.get_by_label("▶ Fix").click();
    step_until(&mut h, |h| optimise(h).fix.result().is_some());
    match optimise(&h).fix.result().unwrap() {
        Ok(r) => assert_eq!(r.fix.status, FixStatus::LeastViolating),
        Err(e) => {
            h.get_by_label(&format!("✖ cannot fix: {e}"));
        }
    }

    let mut p = problem(&h);
    p.variables = Model::of_problem(
        &hardpoint_optim::Problem::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/vulpes-r/wide.toml"
        ))
        .unwrap(),
    )
    .unwrap()
    .coordinates()
    .to_vec();
    for v in &mut p.variables {
        (v.lower, v.upper) = (v.upper, v.lower - 1.0);
    }
    h.state_mut().jobs_mut().optimise_mut().problem = Some(p);
    h.run_steps(4);
    h.get_by_label("▶ Fix").click();
    step_until(&mut h, |h| optimise(h).fix.result().is_some());
    match optimise(&h).fix.result().unwrap() {
        Ok(r) => assert_ne!(
            r.fix.status,
            FixStatus::Fixed,
            "no design meets these bounds"
        ),
        Err(e) => {
            h.get_by_label(&format!("✖ cannot fix: {e}"));
        }
    }
}
