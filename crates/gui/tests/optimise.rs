//! The Optimise view driven headless: a short optimisation of the bundled wide problem.

use eframe::egui::Vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use hardpoint_gui::optimise::OptimiseState;
use hardpoint_gui::{HardpointApp, View};
use hardpoint_optim::{MultiStart, SuspensionProblem};
use std::time::{Duration, Instant};

fn harness() -> Harness<'static, HardpointApp> {
    let mut app = HardpointApp::example();
    app.view_state_mut().set_view(View::Optimise);
    // The view's guidance ("what moves this?") arrives from a background worker and its
    // grids take a few frames to lay out again, so `run` may need more than 4 steps to settle.
    Harness::builder()
        .with_size(Vec2::new(1800.0, 1100.0))
        .with_max_steps(16)
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app)
}

/// The Optimise view's problem, settings and results.
fn optimise<'a>(h: &'a Harness<'static, HardpointApp>) -> &'a OptimiseState {
    h.state().jobs().optimise()
}

/// The Optimise view's state, to change its problem or settings.
fn optimise_mut<'a>(h: &'a mut Harness<'static, HardpointApp>) -> &'a mut OptimiseState {
    h.state_mut().jobs_mut().optimise_mut()
}

/// Clicks Run and steps the app until the optimisation has finished (at most two minutes).
fn run_to_end(h: &mut Harness<'static, HardpointApp>) {
    h.get_by_label("▶ Run").click();
    h.step();
    let t = Instant::now();
    while (optimise(h).is_running() || optimise(h).finished.is_none())
        && t.elapsed() < Duration::from_secs(120)
    {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    h.run();
}

#[test]
fn optimise_view_loads_the_bundled_wide_problem_with_its_tables() {
    let mut h = harness();
    h.run();
    let p = optimise(&h)
        .problem
        .clone()
        .expect("the wide problem loads");
    assert_eq!(p.name, "wide");
    assert_eq!(p.suspension, h.state().workspace().doc().model.susp);
    assert!(!p.variables.is_empty() && !p.terms.is_empty());
    // Bounds and terms are tables with their editable fields.
    h.get_by_label("LCA3.y free");
    h.get_by_label("LCA3.y lower");
    h.get_by_label(&format!("{} significance", p.terms[0].label()));
    // Weights are the library's.
    let w = p.weights();
    assert!(h.query_all_by_label(&format!("{:.3}", w[0])).count() >= 1);
}

#[test]
fn a_short_optimisation_fills_the_results_and_selecting_a_row_loads_it() {
    let mut h = harness();
    h.run();
    {
        let o = optimise_mut(&mut h);
        o.max_starts = Some(4);
        o.max_evals = Some(300);
        o.threads = 2;
    }
    // The run bar's layout changed (a starts field instead of the time): draw it first.
    h.run();
    run_to_end(&mut h);
    let f = optimise(&h).finished.clone().expect("finished");
    assert!(f.error.is_none(), "{:?}", f.error);
    assert_eq!(f.outcome.runs.len(), 4);
    assert!(!optimise(&h).ticks.is_empty(), "progress streamed");
    // One row per run, labelled by its start index.
    for r in &f.outcome.runs {
        h.get_by_label(&format!("#{}", r.start));
    }
    // The best run is previewed first; clicking another row shows that one.
    assert_eq!(optimise(&h).preview.as_ref().map(|p| p.0), Some(0));
    let other = &f.outcome.runs[1];
    h.get_by_label(&format!("#{}", other.start)).click();
    h.run();
    let sp = SuspensionProblem::new(&f.problem).unwrap();
    let (i, model) = optimise(&h).preview.clone().expect("a preview");
    assert_eq!(i, 1);
    assert_eq!(model.susp.hardpoints, sp.hardpoints(&other.result.x));
    assert_ne!(
        model.susp.hardpoints,
        h.state().workspace().doc().model.susp.hardpoints
    );

    // Apply: the editor gets the design, the document is modified, the old design is the
    // baseline.
    let before = h.state().workspace().doc().model.susp.hardpoints;
    h.get_by_label("Apply").click();
    h.run();
    let app = h.state();
    assert_eq!(
        app.workspace().doc().draft.hardpoints,
        sp.hardpoints(&other.result.x)
    );
    assert!(app.workspace().doc().is_dirty());
    assert_eq!(
        app.workspace().baseline().unwrap().model.susp.hardpoints,
        before
    );
}

#[test]
fn exports_write_csv_json_and_the_best_toml() {
    let mut h = harness();
    h.run();
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-export-{}", std::process::id()));
    {
        let o = optimise_mut(&mut h);
        o.max_starts = Some(2);
        o.max_evals = Some(200);
        o.threads = 1;
        o.export_path = dir.join("result").display().to_string();
    }
    // The run bar's layout changed (a starts field instead of the time): draw it first.
    h.run();
    run_to_end(&mut h);
    for b in ["CSV", "JSON", "best TOML"] {
        h.get_by_label(b).click();
        h.run();
    }
    let csv = std::fs::read_to_string(dir.join("result.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
    // The same format as `hardpoint optimize --json`.
    assert_eq!(json["results"].as_array().unwrap().len(), 2);
    assert_eq!(json["starts"], 2);
    let best = hardpoint_kinematics::Suspension::load(dir.join("result-best.toml")).unwrap();
    let f = optimise(&h).finished.clone().unwrap();
    let sp = SuspensionProblem::new(&f.problem).unwrap();
    assert_eq!(best.hardpoints, sp.hardpoints(&f.outcome.runs[0].result.x));
    // Named as `hardpoint optimize --best` names it.
    let want = hardpoint_optim::report::design_suspension(&sp, &f.outcome.runs[0]).name;
    assert_eq!(best.name, want);
    assert!(
        best.name
            .as_deref()
            .is_some_and(|n| n.contains("optimum (objective")),
        "{:?}",
        best.name
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_infeasible_problem_says_which_limits_the_closest_design_misses() {
    let mut h = harness();
    h.run();
    {
        let o = optimise_mut(&mut h);
        let p = o.problem.as_mut().unwrap();
        // Camber up of +50..+60°: no design gets there.
        let k = p
            .terms
            .iter()
            .position(|t| t.label() == "camber up")
            .unwrap();
        p.terms[k].min = Some(50.0);
        p.terms[k].max = Some(60.0);
        o.max_starts = Some(2);
        o.max_evals = Some(150);
        o.threads = 1;
    }
    h.run();
    run_to_end(&mut h);
    let f = optimise(&h).finished.clone().unwrap();
    assert!(f.outcome.runs.iter().all(|r| !r.feasible));
    h.get_by_label_contains("no run is feasible");
    h.get_by_label_contains("no design meets camber up [50, 60]; closest: ");
}

fn run_is_off(h: &Harness<'static, HardpointApp>) -> bool {
    h.get_by_label("▶ Run").accesskit_node().is_disabled()
}

/// Settings out of range are not clamped: the view shows the library's rule (the message of
/// `hardpoint optimize`, after its `--`) and Run is off until they are in range.
#[test]
fn settings_out_of_range_show_the_library_rule_and_block_run() {
    let mut h = harness();
    h.run();
    let rule = MultiStart::time_limit_secs(0.0).unwrap_err().to_string();
    optimise_mut(&mut h).time_s = 0.0;
    h.run();
    assert_eq!(optimise(&h).time_s, 0.0, "the time is not clamped");
    h.get_by_label(&format!("✖ {rule}"));
    assert!(run_is_off(&h));
    h.get_by_label("▶ Run").click();
    h.run();
    assert!(!optimise(&h).is_running() && optimise(&h).finished.is_none());
    // Asked directly (as `--optimise` does on start-up), it says why it cannot run.
    let ctx = h.ctx.clone();
    h.state_mut().start_optimisation(&ctx);
    assert!(!optimise(&h).is_running());
    let said = h.state().chrome().last_message().map(|m| m.text.clone());
    assert_eq!(
        said.as_deref(),
        Some(format!("cannot optimise: {rule}").as_str())
    );

    // A fixed number of starts runs without a time limit; none is out of range.
    {
        let o = optimise_mut(&mut h);
        o.max_starts = Some(0);
    }
    h.run();
    let rule = MultiStart {
        max_starts: Some(0),
        ..Default::default()
    }
    .check()
    .unwrap_err()
    .to_string();
    assert_eq!(rule, "starts must be at least 1");
    h.get_by_label(&format!("✖ {rule}"));
    assert!(run_is_off(&h));
    optimise_mut(&mut h).max_starts = Some(1);
    h.run();
    assert!(h.query_by_label(&format!("✖ {rule}")).is_none());
    assert!(!run_is_off(&h));
}

#[test]
fn stop_ends_a_long_run_early_and_keeps_its_finished_runs() {
    let mut h = harness();
    h.run();
    {
        let o = optimise_mut(&mut h);
        o.time_s = 600.0;
        o.threads = 1;
        o.max_evals = Some(100);
    }
    h.run();
    h.get_by_label("▶ Run").click();
    h.step();
    // Wait for a few finished starts, then stop.
    let t = Instant::now();
    while optimise(&h).ticks.len() < 2 && t.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    assert!(optimise(&h).is_running());
    h.get_by_label("■ Stop").click();
    h.step();
    let t = Instant::now();
    while optimise(&h).is_running() && t.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    assert!(t.elapsed() < Duration::from_secs(30), "Stop ends the run");
    let f = optimise(&h)
        .finished
        .clone()
        .expect("the finished runs are kept");
    assert_eq!(f.outcome.stop_reason, hardpoint_optim::StopReason::User);
    assert!(f.outcome.runs.len() >= 2);
}

#[test]
fn open_problem_loads_a_problem_file_through_the_file_dialog() {
    let mut h = harness();
    h.run();
    h.get_by_label("Open problem…").click();
    h.run();
    h.get_by_label("Open an optimisation problem");
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/vulpes-r/narrow.toml")
        .canonicalize()
        .unwrap();
    h.get_by_label("path")
        .set_text_value_accesskit(&file.display().to_string());
    h.run();
    // Pressed through AccessKit: a simulated pointer click on Open is lost in this view at
    // times (after the path changed the file list; more often on a loaded machine), which
    // would make the test flaky; the dialog's mouse path is tested in tests/car.rs.
    h.get_by_label("Open").click_accesskit();
    h.run();
    let app = h.state();
    assert!(app.chrome().dialog().is_none());
    let p = app.jobs().optimise().problem.as_ref().unwrap();
    assert_eq!(p.name, "narrow");
    assert_eq!(p, &hardpoint_optim::Problem::load(&file).unwrap());
}

/// The run bar's "restore" checkbox reaches the multi-start driver: on the narrow problem
/// (every run ends infeasible) COBYLA's plain runs stay within their evaluation budget, and
/// with the restoration (the default) each takes more, as `--no-restore` does on the command
/// line.
#[test]
fn the_restore_checkbox_switches_the_least_violation_restoration() {
    let narrow = hardpoint_optim::Problem::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/narrow.toml"
    ))
    .expect("the narrow problem loads");
    let mut h = harness();
    h.run();
    {
        let o = optimise_mut(&mut h);
        assert!(o.restore, "on by default");
        o.problem = Some(narrow);
        o.backend = "cobyla".into();
        o.max_starts = Some(2);
        o.max_evals = Some(300);
        o.threads = 1;
    }
    h.run();
    let run = |h: &mut Harness<'static, HardpointApp>| {
        run_to_end(h);
        let f = optimise_mut(h).finished.take().expect("finished");
        assert!(f.error.is_none(), "{:?}", f.error);
        let mut r: Vec<(usize, usize)> = f
            .outcome
            .runs
            .iter()
            .map(|r| (r.start, r.result.evaluations))
            .collect();
        r.sort();
        r
    };
    let restored = run(&mut h);
    h.get_by_label("restore").click();
    h.run();
    assert!(!optimise(&h).restore, "the click switched it off");
    let plain = run(&mut h);
    assert_eq!(restored.len(), 2);
    for (r, p) in restored.iter().zip(&plain) {
        assert_eq!(r.0, p.0, "the same starts");
        assert!(p.1 <= 300, "a plain run stays in its budget: {p:?}");
        assert!(r.1 > p.1, "restored {r:?}, plain {p:?}");
    }
}
