//! The Loads view's case editor driven headless with egui_kittest: each edit lands in the
//! document's draft as the library reads it, and the table shows the library's forces of the
//! edited case (computed here from a suspension built without the GUI).

use eframe::egui::Vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hardpoint_gui::document::{Document, EXAMPLE_TOML, RecentFiles};
use hardpoint_gui::loads::axial_text;
use hardpoint_gui::{HardpointApp, View};
use hardpoint_kinematics::{Point, Suspension};
use hardpoint_loads::case::static_load;
use hardpoint_loads::{LoadCase, Loads, Member};

fn loads_view(app: HardpointApp) -> Harness<'static, HardpointApp> {
    let mut app = app;
    app.view_state_mut().set_view(View::Loads);
    let mut h = Harness::builder()
        .with_size(Vec2::new(1600.0, 1200.0))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app);
    h.run();
    h
}

/// The rod's axial force of `force` (N, corner frame) at the example's reference, as the
/// table prints it: the library's solve of a case made here.
fn rod_text(susp: &Suspension, force: Point, travel: f64) -> String {
    let loads = Loads::new(susp).unwrap();
    let case = LoadCase {
        name: "check".into(),
        force,
        moment: Point::zeros(),
        travel,
        steer: 0.0,
        roll: None,
    };
    axial_text(
        loads
            .solve(&case)
            .unwrap()
            .forces
            .get(Member::Rod)
            .unwrap()
            .axial,
    )
}

fn draft_cases(h: &Harness<'_, HardpointApp>) -> Vec<LoadCase> {
    Loads::new(&h.state().workspace().doc().draft)
        .unwrap()
        .cases()
        .to_vec()
}

#[test]
fn copy_the_defaults_then_edit_add_and_remove_cases() {
    let example = hardpoint_gui::document::example();
    let defaults = Loads::new(&example).unwrap().cases().to_vec();
    let w = static_load(&example).unwrap();
    let mut h = loads_view(HardpointApp::example());
    assert!(example.load_tables.get("load_case").is_none());

    // The defaults become the file's entries: the same cases, and the document is edited.
    h.get_by_label("copy the defaults into the file").click();
    h.run();
    let doc = h.state().workspace().doc();
    assert!(doc.is_dirty());
    assert!(doc.draft.load_tables.contains_key("load_case"));
    assert_eq!(draft_cases(&h), defaults);

    // The bump case (selected) at 2 g instead of 3: the table shows the library's rod force of
    // 2 g up, and no longer that of 3 g.
    let two_g = rod_text(&example, Point::new(0.0, 0.0, 2.0 * w), 0.0);
    let three_g = rod_text(&example, Point::new(0.0, 0.0, 3.0 * w), 0.0);
    assert_ne!(two_g, three_g);
    assert!(h.query_all_by_label(&three_g).count() >= 1);
    h.get_by_label("case fz").set_value_accesskit(2.0);
    h.run();
    assert_eq!(draft_cases(&h)[0].force, Point::new(0.0, 0.0, 2.0 * w));
    assert!(h.query_all_by_label(&two_g).count() >= 1, "{two_g} shown");
    assert_eq!(h.query_all_by_label(&three_g).count(), 0);

    // fz in N instead: the same force, now in the file's frame (SAE, z down: −2·w N).
    h.get_by_label("case fz unit").click();
    h.run();
    let text = h.state().workspace().doc().draft.to_toml_string();
    let back = Suspension::from_toml_str(&text, "edited.toml").unwrap();
    let bump = &back.load_tables["load_case"].as_array().unwrap()[0];
    let fz = bump.get("fz").and_then(|v| v.as_float()).unwrap();
    assert!(
        (fz + 2.0 * w).abs() < 1e-9 * w,
        "fz = {fz} N, −2·w = {}",
        -2.0 * w
    );
    assert!(bump.get("fz_g").is_none());
    let f = draft_cases(&h)[0].force;
    assert!(
        (f - Point::new(0.0, 0.0, 2.0 * w)).norm() < 1e-9 * w,
        "{f:?}"
    );
    assert!(
        h.query_all_by_label(&two_g).count() >= 1,
        "{two_g} still shown"
    );

    // A new name and a pose: the list shows the name, the case is solved at its travel.
    let name = h.get_by_label("case name");
    name.focus();
    name.set_text_value_accesskit("bump 2 g at 10 mm");
    h.run();
    h.get_by_label("case travel").set_value_accesskit(10.0);
    h.run();
    let c = &draft_cases(&h)[0];
    assert_eq!((c.name.as_str(), c.travel), ("bump 2 g at 10 mm", 10.0));
    assert!(h.query_all_by_label("bump 2 g at 10 mm").count() >= 1);
    let at_10 = rod_text(&example, c.force, 10.0);
    assert!(h.query_all_by_label(&at_10).count() >= 1, "{at_10} shown");

    // Add a case (selected, 1 g up), then remove it: the list is as it was.
    let n = defaults.len();
    let before = draft_cases(&h);
    h.get_by_label("➕ add a load case").click();
    h.run();
    let cases = draft_cases(&h);
    assert_eq!(cases.len(), n + 1);
    assert_eq!(cases[n].name, format!("case {}", n + 1));
    assert_eq!(cases[n].force, Point::new(0.0, 0.0, w));
    assert_eq!(h.state().view_state().load_case(), n);
    h.get_by_label("🗑 remove this case").click();
    h.run();
    assert_eq!(draft_cases(&h), before);
    assert_eq!(h.state().view_state().load_case(), n - 1);
}

#[test]
fn an_edit_the_library_refuses_shows_its_message_and_stays_editable() {
    // Loads in g without the static load: the library's message, and the editor still there
    // to switch the unit back to N.
    let text = format!("{EXAMPLE_TOML}\n[[load_case]]\nname = \"push\"\nfz = -1000.0\n");
    let mut susp = Suspension::from_toml_str(&text, "push.toml").unwrap();
    susp.vehicle.sprung_mass = None;
    let doc = Document::new(susp.clone(), None).unwrap();
    let mut h = loads_view(HardpointApp::new(doc, RecentFiles::default()));
    let ok = rod_text(&susp, Point::new(0.0, 0.0, 1000.0), 0.0);
    assert!(h.query_all_by_label(&ok).count() >= 1);
    h.get_by_label("case fz unit").click();
    h.run();
    let mut g = susp.clone();
    let entry = g
        .load_tables_mut()
        .get_mut("load_case")
        .unwrap()
        .as_array_mut()
        .unwrap();
    let t = entry[0].as_table_mut().unwrap();
    t.remove("fz");
    t.insert("fz_g".into(), (-1000.0).into());
    let want = Loads::new(&g).unwrap_err().to_string();
    h.get_by_label(&format!("✖ no member forces: {want}"));
    h.get_by_label("case fz unit").click();
    h.run();
    assert!(h.query_all_by_label(&ok).count() >= 1, "back to {ok}");
}

#[test]
fn saved_cases_are_in_the_file() {
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-cases-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("cases.toml");
    let _ = std::fs::remove_file(&file);
    let mut h = loads_view(HardpointApp::example());
    h.get_by_label("copy the defaults into the file").click();
    h.run();
    h.state_mut().save_as_dialog(None);
    h.run();
    let path = h.get_by_label("path");
    path.focus();
    path.set_text_value_accesskit(&file.display().to_string());
    h.run();
    h.get_by_label("Save").click();
    h.run();
    let saved = Suspension::load(&file).unwrap();
    let defaults = Loads::new(&hardpoint_gui::document::example())
        .unwrap()
        .cases()
        .to_vec();
    assert_eq!(Loads::new(&saved).unwrap().cases(), defaults);
    assert!(!h.state().workspace().doc().is_dirty());
    std::fs::remove_dir_all(&dir).ok();
}
