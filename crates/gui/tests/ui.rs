//! The real UI driven headless with egui_kittest: every expectation is the library's value.

use eframe::egui::{self, Vec2, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hardpoint_characteristics::curves::Key;
use hardpoint_characteristics::{Analyser, Characteristic};
use hardpoint_gui::analysis::fmt_value;
use hardpoint_gui::document::{Document, RecentFiles};
use hardpoint_gui::files::{Dialog, PendingAction};
use hardpoint_gui::{HardpointApp, View};
use hardpoint_kinematics::{Hardpoint, Suspension};

fn harness(app: HardpointApp) -> Harness<'static, HardpointApp> {
    Harness::builder()
        .with_size(Vec2::new(1600.0, 1000.0))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app)
}

fn example() -> Harness<'static, HardpointApp> {
    harness(HardpointApp::example())
}

fn library_kingpin(susp: &Suspension, travel: f64) -> f64 {
    let a = &susp.analysis;
    Analyser::new(susp)
        .unwrap()
        .position(travel, 0.0, a.mode, a.travel_at)
        .unwrap()
        .characteristics
        .kingpin
}

const CAMBER: Key = Key::Characteristic(Characteristic::Camber);
const KINGPIN: Key = Key::Characteristic(Characteristic::Kingpin);

#[test]
fn editing_a_hardpoint_updates_the_table_with_the_library_value() {
    let mut h = example();
    h.run();
    let before = library_kingpin(&hardpoint_gui::document::example(), 0.0);
    assert!(
        h.query_all_by_label(&fmt_value(KINGPIN, Some(before)))
            .count()
            >= 1
    );

    // Lower the upper ball joint by 10 mm (SAE: z down, so +10).
    let z = hardpoint_gui::document::example().hardpoints[Hardpoint::Uca3].z + 10.0;
    h.get_by_label("UCA3 z").set_value_accesskit(z);
    h.run();

    let app = h.state();
    assert_eq!(app.workspace().doc().draft.hardpoints[Hardpoint::Uca3].z, z);
    assert!(
        app.workspace().doc().error.is_none(),
        "{:?}",
        app.workspace().doc().error
    );
    assert!(app.workspace().doc().is_dirty());
    let mut want_susp = hardpoint_gui::document::example();
    want_susp.hardpoints[Hardpoint::Uca3].z = z;
    let want = library_kingpin(&want_susp, 0.0);
    assert!(
        (want - before).abs() > 0.1,
        "the edit changes the kingpin inclination"
    );
    let shown = app
        .computed()
        .current()
        .unwrap()
        .as_ref()
        .unwrap()
        .position
        .characteristics
        .kingpin;
    assert_eq!(shown, want);
    // The table shows it (reference and now columns) and no longer the old value.
    assert!(
        h.query_all_by_label(&fmt_value(KINGPIN, Some(want)))
            .count()
            >= 2
    );
    assert!(
        h.query_by_label(&fmt_value(KINGPIN, Some(before)))
            .is_none()
    );
}

#[test]
fn moving_the_travel_slider_moves_the_3d_pose_and_the_table() {
    let mut h = example();
    h.run();
    h.get_by_role_and_label(Role::Slider, "travel")
        .set_value_accesskit(17.5);
    h.run();
    let app = h.state();
    assert_eq!(app.view_state().motion().travel, 17.5);
    let susp = hardpoint_gui::document::example();
    let a = &susp.analysis;
    let lib = Analyser::new(&susp)
        .unwrap()
        .position(17.5, 0.0, a.mode, a.travel_at)
        .unwrap();
    // The 3D view's LCA3 and WCN are the library's pose (file frame).
    for (hp, p) in [
        (Hardpoint::Lca3, lib.pose.lca3),
        (Hardpoint::Wcn, lib.pose.wcn),
    ] {
        let m = app
            .computed()
            .scene()
            .markers
            .iter()
            .find(|m| m.hardpoint == Some(hp))
            .unwrap();
        assert_eq!(m.file, susp.to_file_frame(&p), "{hp}");
    }
    // The opposite corner is drawn at the opposite travel (roll mode).
    let other = app
        .computed()
        .scene()
        .markers
        .iter()
        .find(|m| m.name == "LCA3 (opposite)")
        .unwrap();
    let mirrored =
        hardpoint_kinematics::Point::new(lib.other.lca3.x, -lib.other.lca3.y, lib.other.lca3.z);
    assert_eq!(other.file, susp.to_file_frame(&mirrored));
    // The "now" column shows the library's camber at 17.5 mm.
    h.get_by_label(&fmt_value(CAMBER, Some(lib.characteristics.camber)));
}

#[test]
fn an_invalid_entry_shows_the_library_error_and_the_app_keeps_running() {
    let mut h = example();
    h.run();
    h.get_by_label("wheel radius").set_value_accesskit(-5.0);
    h.run();
    {
        let app = h.state();
        let e = app
            .workspace()
            .doc()
            .error
            .as_ref()
            .expect("negative radius is an error");
        assert_eq!(e.key.as_deref(), Some("wheel.radius"));
    }
    // In the banner (with the key) and next to the field.
    h.get_by_label_contains("✖ wheel.radius: must be > 0 mm, got -5");
    h.get_by_label("✖ must be > 0 mm, got -5");

    // A geometry error: SPN outboard of WCN. The library names WCN; its row shows it.
    h.get_by_label("wheel radius").set_value_accesskit(210.0);
    h.run();
    assert!(h.state().workspace().doc().error.is_none());
    h.get_by_label("SPN y").set_value_accesskit(-650.0);
    h.run();
    let msg = h
        .state()
        .workspace()
        .doc()
        .error
        .as_ref()
        .unwrap()
        .message
        .clone();
    assert!(msg.contains("SPN must be inboard of WCN"), "{msg}");
    assert_eq!(h.query_all_by_label_contains(&msg).count(), 2);
    assert_eq!(h.query_all_by_label(&format!("✖ {msg}")).count(), 1);
    // The views keep the last valid geometry and the sliders keep working.
    h.get_by_role_and_label(Role::Slider, "travel")
        .set_value_accesskit(10.0);
    h.run();
    assert!(matches!(h.state().computed().current(), Some(Ok(_))));
    // Fixing the entry clears the error.
    h.get_by_label("SPN y").set_value_accesskit(-595.5);
    h.run();
    assert!(h.state().workspace().doc().error.is_none());
    assert!(!h.state().workspace().doc().is_dirty());
}

#[test]
fn unsaved_changes_are_not_lost_silently() {
    let mut h = example();
    h.run();
    h.get_by_label("LCA3 x").set_value_accesskit(-2130.0);
    h.run();
    assert!(h.state().workspace().doc().is_dirty());
    h.state_mut().request(PendingAction::Example);
    h.run();
    h.get_by_label("Unsaved changes");
    h.get_by_label("Cancel").click();
    h.run();
    assert!(h.state().chrome().dialog().is_none());
    assert_eq!(
        h.state().workspace().doc().draft.hardpoints[Hardpoint::Lca3].x,
        -2130.0
    );

    // Closing the window asks too.
    h.input_mut()
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .events
        .push(egui::ViewportEvent::Close);
    h.run();
    assert!(matches!(
        h.state().chrome().dialog(),
        Some(Dialog::Unsaved {
            action: PendingAction::Quit,
            ..
        })
    ));
    assert!(!h.state().chrome().is_closing());
    h.get_by_label("Discard changes").click();
    h.run();
    assert!(h.state().chrome().is_closing());
}

#[test]
fn save_as_and_open_through_the_dialogs() {
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-ui-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("edited.toml");
    let _ = std::fs::remove_file(&file);
    let mut app = HardpointApp::new(
        Document::example(),
        RecentFiles {
            store: Some(dir.join("recent.txt")),
            files: vec![],
        },
    );
    app.view_state_mut().set_view(View::Analysis);
    let mut h = harness(app);
    h.run();
    h.get_by_label("wheelbase").set_value_accesskit(1600.0);
    h.run();
    h.state_mut().save_as_dialog(None);
    h.run();
    let path = h.get_by_label("path");
    path.focus();
    path.set_text_value_accesskit(&file.display().to_string());
    h.run();
    h.get_by_label("Save").click();
    h.run();
    assert!(
        h.state().chrome().dialog().is_none(),
        "{:?}",
        h.state().chrome().dialog()
    );
    assert!(!h.state().workspace().doc().is_dirty());
    let back = Suspension::load(&file).unwrap();
    assert_eq!(back.vehicle.wheelbase, 1600.0);
    assert_eq!(h.state().workspace().recent().files.len(), 1);

    // Opening a broken file shows the library's message with line and key, and keeps the
    // document.
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(&file)
        .unwrap()
        .replace("radius = 210.0", "radius = -1.0");
    std::fs::write(&bad, text).unwrap();
    h.state_mut().request(PendingAction::OpenDialog);
    h.run();
    let path = h.get_by_label("path");
    path.focus();
    path.set_text_value_accesskit(&bad.display().to_string());
    h.run();
    h.get_by_label("Open").click();
    h.run();
    h.get_by_label_contains("wheel.radius: must be > 0 mm");
    assert_eq!(
        h.state().workspace().doc().path.as_deref(),
        Some(file.as_path())
    );
    h.get_by_label("Cancel").click();
    h.run();
    assert!(h.state().chrome().dialog().is_none());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn curves_view_plots_and_checks_the_outer_wheel() {
    let mut app = HardpointApp::example();
    app.view_state_mut().set_view(View::Curves);
    let mut h = harness(app);
    h.run();
    // The camber grid runs in the background; wait for it (bounded).
    let t = std::time::Instant::now();
    while h.state().camber_check().is_none() && t.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
        h.step();
    }
    h.run();
    let check = h
        .state()
        .camber_check()
        .expect("the check finishes")
        .clone();
    assert!(!check.is_positive());
    h.get_by_label_contains("The outer wheel keeps negative camber");
    // Pin a baseline, edit, and the baseline column appears in the analysis view.
    h.get_by_label("📌 Pin current").click();
    h.run();
    assert!(h.state().workspace().baseline().is_some());
    h.state_mut().view_state_mut().set_view(View::Analysis);
    h.run();
    h.get_by_label("baseline");
}

#[test]
fn hovering_a_point_names_it_and_clicking_selects_it() {
    let mut h = example();
    h.run();
    let app = h.state();
    let rect = app.computed().view_rect().expect("the 3D view was drawn");
    let lca3 = app
        .computed()
        .scene()
        .markers
        .iter()
        .find(|m| m.hardpoint == Some(Hardpoint::Lca3))
        .unwrap()
        .clone();
    let (at, _) = app.view_state().camera().project(&lca3.pos, &rect);
    h.hover_at(at);
    h.run();
    let hovered = h
        .state()
        .computed()
        .hovered()
        .expect("a point under the pointer")
        .clone();
    assert_eq!(hovered.name, "LCA3");
    assert_eq!(
        hovered.file,
        hardpoint_gui::document::example().hardpoints[Hardpoint::Lca3]
    );
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.step();
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    assert_eq!(h.state().view_state().selected(), Some(Hardpoint::Lca3));
    // The table row is selected too: clicking it again clears the selection.
    h.get_by_label("LCA3").click();
    h.run();
    assert_eq!(h.state().view_state().selected(), None);
}

#[test]
fn the_loads_view_shows_the_library_forces_of_the_selected_case() {
    use hardpoint_gui::loads::axial_text;
    use hardpoint_loads::{Loads, Member};
    let susp = hardpoint_gui::document::example();
    let loads = Loads::new(&susp).unwrap();
    let rod = |name: &str| {
        let case = loads.cases().iter().find(|c| c.name == name).unwrap();
        let f = loads.solve(case).unwrap();
        axial_text(f.forces.get(Member::Rod).unwrap().axial)
    };
    let (bump, kerb) = (rod("bump 3 g"), rod("kerb strike"));
    assert_ne!(bump, kerb);

    let mut h = example();
    h.run();
    h.get_by_label("Loads").click();
    h.run();
    assert_eq!(h.state().view_state().view(), View::Loads);
    // The bump case is selected first.
    assert_eq!(h.state().view_state().load_case(), 0);
    assert!(h.query_all_by_label(&bump).count() >= 1, "{bump} shown");
    assert_eq!(h.query_all_by_label(&kerb).count(), 0);
    h.get_by_label("worst case per member (smallest safety factor)");

    h.get_by_label("kerb strike").click();
    h.run();
    assert!(h.query_all_by_label(&kerb).count() >= 1, "{kerb} shown");
    assert_eq!(h.query_all_by_label(&bump).count(), 0);
    // The 3D view draws the case's members over the scene.
    let overlay = &h.state().computed().scene().overlay;
    assert!(!overlay.is_empty());
}

#[test]
fn the_loads_view_says_why_a_file_has_no_loads() {
    let mut susp = hardpoint_gui::document::example();
    susp.vehicle.sprung_mass = None;
    let want = hardpoint_loads::Loads::new(&susp).unwrap_err().to_string();
    let doc = Document::new(susp, None).unwrap();
    let mut app = HardpointApp::new(doc, RecentFiles::default());
    app.view_state_mut().set_view(View::Loads);
    let mut h = harness(app);
    h.run();
    h.get_by_label(&format!("✖ no member forces: {want}"));
    assert!(h.state().computed().scene().overlay.is_empty());
}

#[test]
fn the_loads_view_draws_a_case_at_its_own_pose() {
    use hardpoint_gui::scene::{Prim, ToDisplay};
    use hardpoint_loads::{Loads, Member};
    let text = format!(
        "{}\n[[load_case]]\nname = \"bump at 20 mm\"\nfz_g = 3.0\ntravel = 20.0\n",
        hardpoint_gui::document::EXAMPLE_TOML
    );
    let susp = Suspension::from_toml_str(&text, "bump-at-20.toml").unwrap();
    let loads = Loads::new(&susp).unwrap();
    let forces = loads.solve(&loads.cases()[0]).unwrap().forces;
    let lca_front = *forces.get(Member::LcaFront).unwrap();
    let doc = Document::new(susp, None).unwrap();
    let to = ToDisplay::new(doc.model.side);
    let mut app = HardpointApp::new(doc, RecentFiles::default());
    app.view_state_mut().set_view(View::Loads);
    let mut h = harness(app);
    h.run();
    assert!(h.query_all_by_label("bump at 20 mm").count() >= 1);
    let scene = h.state().computed().scene();
    // The corner is drawn at the case's pose: its LCA3 is the ball joint the forces act at.
    let lca3 = scene
        .markers
        .iter()
        .find(|m| m.hardpoint == Some(Hardpoint::Lca3))
        .unwrap();
    assert!((lca3.pos - to.this(&lca_front.b)).norm() < 1e-6);
    assert!(scene.overlay.iter().any(|p| matches!(p,
        Prim::Segment { a, b, .. } if *a == to.this(&lca_front.a) && *b == to.this(&lca_front.b))));
    // Not the reference pose.
    let reference = hardpoint_gui::document::example().hardpoints[Hardpoint::Lca3];
    assert!((lca3.file - reference).norm() > 5.0);
}
