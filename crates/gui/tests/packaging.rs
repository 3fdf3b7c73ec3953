//! The Analysis view's Packaging tab driven headless: the design check's table, a click on
//! an item, and the packaging parts in the 3D scene — every expectation from
//! `hardpoint_packaging` itself.

use eframe::egui::{Vec2, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{Queryable, by};
use hardpoint_gui::HardpointApp;
use hardpoint_gui::analysis::Motion;
use hardpoint_gui::document::{self, Document, RecentFiles};
use hardpoint_gui::packaging::{FAIL, item_label, limit_text, worst_text};
use hardpoint_gui::scene::Prim;
use hardpoint_gui::view_state::AnalysisTab;
use hardpoint_kinematics::Suspension;
use hardpoint_packaging::distance::Shape;
use hardpoint_packaging::layout::slot_name;
use hardpoint_packaging::{Check, Packaging, Report};
use std::path::{Path, PathBuf};

fn harness(app: HardpointApp) -> Harness<'static, HardpointApp> {
    // Tall, so that every row of the table is laid out.
    Harness::builder()
        .with_size(Vec2::new(1600.0, 2400.0))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app)
}

/// The app on the Packaging tab with `doc`, once its design check has finished.
fn on_packaging_tab(doc: Document) -> Harness<'static, HardpointApp> {
    let mut app = HardpointApp::new(doc, RecentFiles::default());
    app.view_state_mut()
        .set_analysis_tab(AnalysisTab::Packaging);
    let mut h = harness(app);
    h.run();
    let t = std::time::Instant::now();
    while !h.state().jobs().packaging_done(h.state().workspace().doc())
        && t.elapsed().as_secs() < 120
    {
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
    h.run();
    assert!(h.state().jobs().packaging_done(h.state().workspace().doc()));
    h
}

fn library_report(susp: &Suspension) -> Report {
    Packaging::new(susp).unwrap().check().unwrap()
}

/// The texts of the labels right of the button labelled `label`, on its row, left to right.
fn row_texts(h: &Harness<'_, HardpointApp>, label: &str) -> Vec<String> {
    let go = h.get_by_label(label);
    let (y, x) = (go.rect().center().y, go.rect().left());
    let mut cells: Vec<(f32, String)> = h
        .query_all(by().role(Role::Label))
        .filter(|n| (n.rect().center().y - y).abs() < 2.0 && n.rect().left() > x)
        .filter_map(|n| n.value().map(|l| (n.rect().left(), l)))
        .collect();
    cells.sort_by(|a, b| a.0.total_cmp(&b.0));
    cells.into_iter().map(|(_, t)| t).collect()
}

#[test]
fn the_table_is_the_library_report_of_the_example() {
    let mut h = on_packaging_tab(Document::example());
    let want = library_report(&document::example());
    let (got, current) = h
        .state()
        .jobs()
        .packaging_check(h.state().workspace().doc())
        .unwrap();
    assert!(current);
    assert_eq!(got.as_ref().unwrap(), &want);
    // The example fails items (README: the ball joints' misalignment, the legs at the rim).
    assert!(!want.pass());
    let failing = want.items.iter().filter(|i| !i.pass).count();
    h.get_by_label(&format!("{} items, {failing} failing", want.items.len()));
    for item in &want.items {
        let row = row_texts(&h, &format!("go to {}", item_label(item)));
        let parts = item.parts.join(" / ");
        let pass = if item.pass { "pass" } else { "FAIL" };
        let travel = hardpoint_characteristics::display::fixed(item.at.travel, 1);
        let steer = hardpoint_characteristics::display::fixed(item.at.steer, 1);
        assert_eq!(
            row,
            [
                parts,
                worst_text(item),
                limit_text(item),
                pass.to_string(),
                travel,
                steer,
                item.at.mode.name().to_string(),
            ],
            "{}",
            item_label(item)
        );
    }
    h.run();
}

/// The example with `line` added to its `[packaging]` section, written to a temporary
/// folder (named `name`) and opened.
fn edited_example(name: &str, line: &str) -> (PathBuf, Document) {
    let dir = std::env::temp_dir().join(format!(
        "hardpoint-gui-packaging-{name}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let example =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r/suspension.toml");
    let text = std::fs::read_to_string(example).unwrap();
    assert!(text.contains("[packaging]\n"));
    let text = text.replace("[packaging]\n", &format!("[packaging]\n{line}\n"));
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    let doc = Document::open(&path).unwrap();
    (dir, doc)
}

/// The example with a tighter rod-end limit (3°).
fn tight_example() -> (PathBuf, Document) {
    edited_example("tight", "rod_end_limit = 3.0")
}

#[test]
fn a_wrong_packaging_entry_shows_the_library_message() {
    let (dir, doc) = edited_example("wrong", "damper_diameter = -5.0");
    let want = Packaging::new(&doc.model.susp).unwrap_err().to_string();
    assert!(want.contains("damper_diameter"), "{want}");
    let mut h = on_packaging_tab(doc);
    h.get_by_label(&format!("✖ no design check: {want}"));
    // The 3D view draws the corner without the packaging parts.
    assert!(
        !h.state()
            .computed()
            .scene()
            .prims
            .iter()
            .any(|q| matches!(q, Prim::Tube { .. }))
    );
    h.run();
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn clicking_a_failing_item_moves_to_its_worst_pose_and_draws_it_red() {
    let (dir, doc) = tight_example();
    let susp = doc.model.susp.clone();
    let mut h = on_packaging_tab(doc);
    let report = library_report(&susp);
    let item = report
        .items
        .iter()
        .find(|i| i.check == Check::Misalignment && i.parts == ["TR2"])
        .unwrap()
        .clone();
    assert!(!item.pass, "TR2 fails at 3°: {}", item.worst);
    assert!(item.at.travel != 0.0 || item.at.steer != 0.0);
    assert_eq!(h.state().view_state().motion(), Motion::default());
    h.get_by_label(&format!("go to {}", item_label(&item)))
        .click();
    h.run();
    let want = Motion {
        travel: item.at.travel,
        steer: item.at.steer,
    };
    assert_eq!(h.state().view_state().motion(), want);
    // The joint's housing is drawn red where the library places it at that pose.
    let p = Packaging::new(&susp).unwrap();
    let placed = p.place(item.at.travel, item.at.steer).unwrap();
    let tr2 = (0..placed.at.len())
        .find(|&s| slot_name(s) == "TR2")
        .unwrap();
    let at = placed.at[tr2];
    // The example is a left corner: the display frame is the corner frame.
    let red = h.state().computed().scene().prims.iter().any(|q| match q {
        Prim::Ball { centre, stroke, .. } => *stroke == FAIL && (centre - at).norm() < 1e-9,
        _ => false,
    });
    assert!(red, "TR2 drawn red at its worst pose");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_scene_draws_the_layout_tubes_and_the_keep_out_volumes() {
    let mut h = on_packaging_tab(Document::example());
    let motion = Motion {
        travel: 12.0,
        steer: -7.0,
    };
    h.state_mut().view_state_mut().set_motion(motion);
    h.run();
    let p = Packaging::new(&document::example()).unwrap();
    let placed = p.place(motion.travel, motion.steer).unwrap();
    let prims = &h.state().computed().scene().prims;
    let tubes: Vec<_> = prims
        .iter()
        .filter_map(|q| match q {
            Prim::Tube { a, b, radius, .. } => Some((*a, *b, *radius)),
            _ => None,
        })
        .collect();
    assert_eq!(tubes.len(), p.layout().tubes.len());
    for ((a, b, r), t) in tubes.iter().zip(&p.layout().tubes) {
        assert_eq!(*r, t.radius, "{}", t.member.key());
        assert_eq!(*a, placed.at[t.ends[0]]);
        assert_eq!(*b, placed.at[t.ends[1]]);
    }
    // The ground-clearance keep-out plane: a square of points on the library's plane.
    let (point, normal) = match &p.spec().keep_out[0].shape {
        Shape::Plane { point, normal } => (*point, *normal),
        other => panic!("the example's keep-out is a plane, not {other:?}"),
    };
    let on_plane = prims.iter().any(|q| match q {
        Prim::Fill { pts, .. } => {
            pts.len() == 4 && pts.iter().all(|x| (x - point).dot(&normal).abs() < 1e-9)
        }
        _ => false,
    });
    assert!(on_plane, "the keep-out plane is drawn");
    // Off: none of it.
    h.state_mut().view_state_mut().scene_options_mut().packaging = false;
    h.state_mut()
        .view_state_mut()
        .set_analysis_tab(AnalysisTab::Characteristics);
    h.run();
    assert!(
        !h.state()
            .computed()
            .scene()
            .prims
            .iter()
            .any(|q| matches!(q, Prim::Tube { .. }))
    );
}

/// The bundled wide problem with packaging constraints on a 3 × 3 grid.
fn packaged_problem(susp: &Suspension) -> hardpoint_optim::Problem {
    let text = format!(
        "{}\n[packaging]\nchecks = [\"misalignment\", \"rim_clearance\"]\ntravel_steps = 3\nrack_steps = 3\n",
        hardpoint_gui::optimise::WIDE_TOML
    );
    hardpoint_gui::optimise::problem_with_suspension(&text, "wide-pk.toml", "wide-pk", susp)
        .unwrap()
}

#[test]
fn the_optimise_view_shows_the_library_packaging_margins_and_checks_a_result() {
    use hardpoint_gui::View;
    use hardpoint_gui::optimise::OptimiseState;
    use hardpoint_gui::packaging::margin_text;
    use hardpoint_optim::SuspensionProblem;
    use std::time::{Duration, Instant};
    fn optimise<'a>(h: &'a Harness<'static, HardpointApp>) -> &'a OptimiseState {
        h.state().jobs().optimise()
    }
    let mut app = HardpointApp::example();
    app.view_state_mut().set_view(View::Optimise);
    let problem = packaged_problem(&app.workspace().doc().model.susp);
    {
        let o = app.jobs_mut().optimise_mut();
        o.problem = Some(problem.clone());
        o.max_starts = Some(2);
        o.max_evals = Some(60);
        o.threads = 2;
    }
    let mut h = Harness::builder()
        .with_size(Vec2::new(1800.0, 1100.0))
        .with_max_steps(16)
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app);
    h.run();
    h.get_by_label("▶ Run").click();
    h.step();
    let t = Instant::now();
    while (optimise(&h).is_running() || optimise(&h).finished.is_none())
        && t.elapsed() < Duration::from_secs(300)
    {
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    h.run();
    let f = optimise(&h).finished.clone().expect("finished");
    assert!(f.error.is_none(), "{:?}", f.error);
    assert_eq!(f.outcome.runs.len(), 2);
    let sp = SuspensionProblem::new(&problem).unwrap();
    h.get_by_label("misalignment margin");
    h.get_by_label("rim_clearance margin");
    let mut checked = 0;
    for r in &f.outcome.runs {
        // A design the check cannot be made for (a pose of the grid that does not assemble)
        // shows a dash.
        let want: Vec<String> = match sp.packaging_margins_of(&r.result.x) {
            Some(m) => {
                checked += 1;
                m.iter().map(|(_, m)| margin_text(*m)).collect()
            }
            None => vec!["—".into(); 2],
        };
        let row = row_texts(&h, &format!("#{}", r.start));
        // After the objective, feasibility and violation: the margins, in the problem's
        // order of checks.
        let shown = &row[3..5];
        assert_eq!(shown, want.as_slice(), "start #{}: {row:?}", r.start);
    }
    assert!(checked > 0, "a run's design is checked");
    // The design check of the selected (best) run: the library's report of its design.
    h.get_by_label("Design check").click();
    h.run();
    let best = sp.suspension(&f.outcome.runs[0].result.x);
    let want = library_report(&best);
    let (i, got) = optimise(&h).design_check.clone().expect("checked");
    assert_eq!(i, 0);
    assert_eq!(got.unwrap(), want);
    let failing = want.items.iter().filter(|i| !i.pass).count();
    h.get_by_label(&format!("{} items, {failing} failing", want.items.len()));
}
