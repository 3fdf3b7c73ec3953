//! The Car view driven headless with egui_kittest: it opens the example car, its sliders move
//! the car, and every number it shows is the library's ([`hardpoint_car`]).

use eframe::egui::{self, Vec2, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hardpoint_car::{Car, CarFile, CarMotion, CarPosition, WHEEL_SIDES, to_vehicle};
use hardpoint_gui::car::table::fmt;
use hardpoint_gui::document::{Document, RecentFiles};
use hardpoint_gui::files::PendingAction;
use hardpoint_gui::{HardpointApp, View};
use std::path::{Path, PathBuf};

fn example_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r")
}

fn car_path() -> PathBuf {
    example_dir().join("car.toml")
}

fn library_car() -> Car {
    Car::new(CarFile::load(car_path()).unwrap()).unwrap()
}

fn harness(app: HardpointApp) -> Harness<'static, HardpointApp> {
    Harness::builder()
        .with_size(Vec2::new(1600.0, 1000.0))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app)
}

/// The app with the example car open in the Car view.
fn car_view() -> Harness<'static, HardpointApp> {
    let mut app = HardpointApp::example();
    app.open_car(&car_path()).unwrap();
    let mut h = harness(app);
    h.run();
    h
}

fn drawn(h: &Harness<'_, HardpointApp>) -> CarPosition {
    h.state()
        .car()
        .last_good()
        .expect("a position is drawn")
        .clone()
}

fn same_file(a: &Path, b: &Path) -> bool {
    std::fs::canonicalize(a).unwrap() == std::fs::canonicalize(b).unwrap()
}

#[test]
fn the_car_view_opens_the_example_car_at_rest() {
    let h = car_view();
    let app = h.state();
    assert_eq!(app.view_state().view(), View::Car);
    let car = library_car();
    let rest = car.position(&CarMotion::default()).unwrap();
    assert_eq!(drawn(&h), rest);
    // In the menu bar and over the table.
    assert_eq!(h.query_all_by_label("VulpesR (car.toml)").count(), 2);
    // Each wheel centre is drawn where the library's pose puts it, in the vehicle frame.
    for (i, name) in ["FL", "FR", "RL", "RR"].into_iter().enumerate() {
        let m = app
            .car()
            .scene()
            .markers
            .iter()
            .find(|m| m.name == name)
            .unwrap();
        assert_eq!(
            m.pos,
            to_vehicle(&rest.wheels[i].pose.wcn, WHEEL_SIDES[i]),
            "{name}"
        );
    }
    // Right wheels are on the right (ISO y < 0).
    let y = |name: &str| {
        app.car()
            .scene()
            .markers
            .iter()
            .find(|m| m.name == name)
            .unwrap()
            .pos
            .y
    };
    assert!(y("FL") > 0.0 && y("FR") < 0.0 && y("RL") > 0.0 && y("RR") < 0.0);
    // The corner views keep their document.
    assert_eq!(app.workspace().doc().title(), "VulpesR rear");
}

#[test]
fn the_roll_slider_rolls_the_car_and_the_table_shows_the_travels() {
    let mut h = car_view();
    h.get_by_role_and_label(Role::Slider, "roll")
        .set_value_accesskit(2.0);
    h.run();
    assert_eq!(h.state().car().motion().roll, 2.0);
    let want = library_car()
        .position(&CarMotion {
            roll: 2.0,
            ..CarMotion::default()
        })
        .unwrap();
    let pos = drawn(&h);
    assert_eq!(pos, want);
    // Right side down: the right wheels in bump, the left ones in rebound.
    assert!(pos.wheels[1].travel > 0.5 && pos.wheels[3].travel > 0.5);
    assert!(pos.wheels[0].travel < -0.5 && pos.wheels[2].travel < -0.5);
    for w in &want.wheels {
        let text = fmt(Some(w.travel), 2);
        assert!(h.query_all_by_label(&text).count() >= 1, "{text} shown");
    }
    // The FR wheel is drawn at its rolled pose.
    let fr = h
        .state()
        .car()
        .scene()
        .markers
        .iter()
        .find(|m| m.name == "FR")
        .unwrap();
    assert_eq!(fr.pos, to_vehicle(&want.wheels[1].pose.wcn, WHEEL_SIDES[1]));
}

#[test]
fn the_steering_slider_gives_the_library_steering_values() {
    let mut h = car_view();
    h.get_by_role_and_label(Role::Slider, "steering wheel")
        .set_value_accesskit(90.0);
    h.run();
    let want = library_car().steering(90.0).unwrap();
    assert_eq!(drawn(&h), want);
    let ackermann = want.ackermann.unwrap();
    assert!(ackermann.abs() > 1.0, "{ackermann}");
    for text in [
        fmt(Some(want.road_wheel_angle[0]), 3),
        fmt(Some(want.road_wheel_angle[1]), 3),
        fmt(want.ackermann, 1),
        fmt(want.steering_ratio, 2),
        fmt(want.turning_radius, 3),
        fmt(Some(want.rack), 2),
    ] {
        assert!(h.query_all_by_label(&text).count() >= 1, "{text} shown");
    }
    // Both front wheels turn left, the inner (left) one more with positive Ackermann.
    assert!(want.road_wheel_angle[0] > want.road_wheel_angle[1]);
    assert!(want.road_wheel_angle[1] > 0.0);
}

#[test]
fn heave_and_pitch_sliders_move_the_car() {
    let mut h = car_view();
    h.get_by_role_and_label(Role::Slider, "heave")
        .set_value_accesskit(10.0);
    h.get_by_role_and_label(Role::Slider, "pitch")
        .set_value_accesskit(1.0);
    h.run();
    let want = library_car()
        .position(&CarMotion {
            heave: 10.0,
            pitch: 1.0,
            ..CarMotion::default()
        })
        .unwrap();
    let pos = drawn(&h);
    assert_eq!(pos, want);
    // Nose down: the fronts compress more than the rears.
    assert!(pos.wheels[0].travel > pos.wheels[2].travel + 1.0);
}

#[test]
fn the_table_shows_the_roll_and_pitch_balance() {
    let h = car_view();
    let car = library_car();
    let roll = car.roll_balance().unwrap();
    let pitch = car.pitch_balance().unwrap();
    for text in [
        fmt(roll.roll_stiffness[0], 1),
        fmt(roll.roll_stiffness[1], 1),
        fmt(roll.roll_gradient, 3),
        fmt(roll.lltd_front, 1),
        fmt(pitch.anti_dive_front, 1),
        fmt(pitch.anti_lift_rear, 1),
        fmt(pitch.pitch_gradient_braking, 3),
    ] {
        assert!(text != "—", "the example has every balance value");
        assert!(h.query_all_by_label(&text).count() >= 1, "{text} shown");
    }
    let rest = car.position(&CarMotion::default()).unwrap();
    let text = fmt(rest.roll_axis_height_at_cg, 1);
    assert!(h.query_all_by_label(&text).count() >= 1, "{text} shown");
}

#[test]
fn the_scene_puts_the_roll_centres_and_the_cg_where_the_library_says() {
    let h = car_view();
    let car = library_car();
    let rest = car.position(&CarMotion::default()).unwrap();
    let scene = h.state().car().scene();
    let rc: Vec<_> = scene.markers.iter().filter(|m| m.name == "RC").collect();
    assert_eq!(rc.len(), 2);
    // At rest the ground is level under each axle: a roll centre's height is its z above the
    // contact patches'.
    for (m, i) in rc.iter().zip([0, 2]) {
        let cp = to_vehicle(&rest.wheels[i].pose.cp, WHEEL_SIDES[i]);
        let want = rest.wheels[i].characteristics.roll_centre_height.unwrap();
        assert!(
            (m.pos.z - cp.z - want).abs() < 1e-9,
            "{} vs {want}",
            m.pos.z - cp.z
        );
        assert!(
            m.pos.y.abs() < 1e-6,
            "a symmetric car's roll centre is on the centreline"
        );
    }
    let cg = scene.markers.iter().find(|m| m.name == "CG").unwrap();
    let cp_z = to_vehicle(&rest.wheels[0].pose.cp, WHEEL_SIDES[0]).z;
    assert_eq!(cg.pos.x, car.x_cg());
    assert!((cg.pos.z - cp_z - car.file.vehicle.cg_height).abs() < 1e-6);
}

#[test]
fn a_position_that_does_not_assemble_keeps_the_last_one_drawn() {
    let mut h = car_view();
    h.get_by_role_and_label(Role::Slider, "roll")
        .set_value_accesskit(1.0);
    h.run();
    let good = drawn(&h);
    h.state_mut().car_mut().set_motion(CarMotion {
        heave: 400.0,
        ..CarMotion::default()
    });
    h.run();
    let err = match h.state().car().current() {
        Some(Err(e)) => e.to_string(),
        other => panic!("400 mm of heave assembles: {other:?}"),
    };
    assert_eq!(drawn(&h), good);
    h.get_by_label_contains(&format!("this position does not assemble: {err}"));
    // Back in range, the car moves again.
    h.get_by_label("⟲ Reference").click();
    h.run();
    assert!(
        matches!(h.state().car().current(), Some(Ok(_))),
        "{:?} {:?}",
        h.state().car().motion(),
        h.state().car().current()
    );
    assert_eq!(drawn(&h).motion, CarMotion::default());
}

#[test]
fn the_ackermann_curve_is_the_library_steering() {
    let h = car_view();
    let car = library_car();
    let curve = &h.state().car().loaded().unwrap().curve;
    assert!(curve.missing.is_none(), "{:?}", curve.missing);
    assert_eq!(curve.points.len(), 121);
    for p in [&curve.points[0], &curve.points[60], &curve.points[96]] {
        let want = car.steering(p.steering_wheel).unwrap();
        assert_eq!(p.road_wheel_angle, want.road_wheel_angle);
        assert_eq!(p.ackermann, want.ackermann);
    }
    assert_eq!(curve.points[0].steering_wheel, -150.0);
    assert_eq!(curve.points[60].steering_wheel, 0.0);
    assert_eq!(curve.points[60].ackermann, None);
}

#[test]
fn the_open_dialog_opens_a_car_file_without_dropping_the_corner() {
    let mut h = harness(HardpointApp::example());
    h.run();
    // An unsaved edit in the corner editor: opening a car keeps it, so no prompt.
    h.get_by_label("wheel radius").set_value_accesskit(215.0);
    h.run();
    assert!(h.state().workspace().doc().is_dirty());
    h.state_mut().request(PendingAction::OpenDialog);
    h.run();
    let path = h.get_by_label("path");
    path.focus();
    path.set_text_value_accesskit(&car_path().display().to_string());
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert!(
        h.state().chrome().dialog().is_none(),
        "{:?}",
        h.state().chrome().dialog()
    );
    assert_eq!(h.state().view_state().view(), View::Car);
    assert!(h.state().car().loaded().is_some());
    assert!(h.state().workspace().doc().is_dirty());
    assert_eq!(h.state().workspace().doc().draft.wheel.radius, 215.0);
}

#[test]
fn a_broken_car_file_shows_the_library_error() {
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-car-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["front.toml", "suspension.toml"] {
        std::fs::copy(example_dir().join(f), dir.join(f)).unwrap();
    }
    let bad = dir.join("car.toml");
    let text = std::fs::read_to_string(car_path())
        .unwrap()
        .replace("weight_front = 0.461", "weight_front = 1.5");
    std::fs::write(&bad, text).unwrap();
    let want = CarFile::load(&bad).unwrap_err().to_string();
    assert!(want.contains("vehicle.weight_front"), "{want}");
    let mut h = harness(HardpointApp::example());
    h.run();
    h.state_mut().request(PendingAction::OpenDialog);
    h.run();
    let path = h.get_by_label("path");
    path.focus();
    path.set_text_value_accesskit(&bad.display().to_string());
    h.run();
    h.get_by_label("Open").click();
    h.run();
    h.get_by_label(&format!("✖ {want}"));
    assert!(h.state().car().loaded().is_none());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn edit_front_corner_opens_it_in_the_analysis_view() {
    let mut h = car_view();
    h.get_by_label("Edit front corner").click();
    h.run();
    let app = h.state();
    assert_eq!(app.view_state().view(), View::Analysis);
    let doc = app.workspace().doc();
    assert!(same_file(
        doc.path.as_deref().unwrap(),
        &example_dir().join("front.toml")
    ));
    // The car stays open.
    assert!(app.car().loaded().is_some());
}

#[test]
fn clicking_a_rear_wheel_opens_the_rear_corner() {
    let mut h = car_view();
    let app = h.state();
    let rect = app.car().view_rect().expect("the 3D view was drawn");
    let rl = app
        .car()
        .scene()
        .markers
        .iter()
        .find(|m| m.name == "RL")
        .unwrap()
        .clone();
    let (at, _) = app.car().camera().project(&rl.pos, &rect);
    assert!(rect.contains(at), "RL is in view");
    h.hover_at(at);
    h.run();
    assert_eq!(
        h.state().car().hovered().map(|m| m.name.as_str()),
        Some("RL")
    );
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.step();
    }
    h.run();
    let doc = h.state().workspace().doc();
    assert_eq!(h.state().view_state().view(), View::Analysis);
    assert!(same_file(
        doc.path.as_deref().unwrap(),
        &example_dir().join("suspension.toml")
    ));
}

#[test]
fn saving_a_corner_of_the_car_rebuilds_the_car() {
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-car-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["car.toml", "front.toml", "suspension.toml"] {
        std::fs::copy(example_dir().join(f), dir.join(f)).unwrap();
    }
    let mut app = HardpointApp::new(Document::example(), RecentFiles::default());
    app.open_car(&dir.join("car.toml")).unwrap();
    let mut h = harness(app);
    h.run();
    h.get_by_label("Edit front corner").click();
    h.run();
    h.get_by_label("wheel radius").set_value_accesskit(212.0);
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    h.run();
    assert!(!h.state().workspace().doc().is_dirty());
    let loaded = h.state().car().loaded().unwrap();
    assert_eq!(loaded.car.front.left().suspension.wheel.radius, 212.0);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_car_tab_without_a_car_says_how_to_open_one() {
    let mut h = harness(HardpointApp::example());
    h.run();
    h.get_by_label("Car").click();
    h.run();
    assert_eq!(h.state().view_state().view(), View::Car);
    h.get_by_label("No car open");
    h.get_by_label("Open a car file…").click();
    h.run();
    h.get_by_label("Open a suspension or car file");
}

#[test]
fn each_wheel_draws_its_actuation_and_bar() {
    use hardpoint_gui::scene::{Prim, colors};
    let h = car_view();
    let scene = h.state().car().scene();
    let count = |c| {
        scene
            .prims
            .iter()
            .filter(|p| matches!(p, Prim::Segment { color, .. } if *color == c))
            .count()
    };
    // A spring-damper per wheel, a rod per wheel; the bar: a drop link and lever per wheel
    // and one tube per axle.
    assert_eq!(count(colors::DAMPER), 4);
    assert_eq!(count(colors::ROD), 4);
    assert_eq!(count(colors::BAR), 4 * 2 + 2);
}

#[test]
fn editing_the_corner_already_open_keeps_its_edits() {
    let mut h = car_view();
    h.get_by_label("Edit front corner").click();
    h.run();
    h.get_by_label("wheel radius").set_value_accesskit(213.0);
    h.run();
    assert!(h.state().workspace().doc().is_dirty());
    h.get_by_label("Car").click();
    h.run();
    h.get_by_label("Edit front corner").click();
    h.run();
    // No unsaved-changes prompt: the same file is already open.
    assert!(
        h.state().chrome().dialog().is_none(),
        "{:?}",
        h.state().chrome().dialog()
    );
    assert_eq!(h.state().view_state().view(), View::Analysis);
    assert_eq!(h.state().workspace().doc().draft.wheel.radius, 213.0);
}

/// A folder with the example car's front axle named side by side: `fr.toml` is `front.toml`
/// with every point's lateral coordinate negated and TR1 2 mm higher (SAE z down).
fn asymmetric_car(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["front.toml", "suspension.toml"] {
        std::fs::copy(example_dir().join(f), dir.join(f)).unwrap();
    }
    let front = std::fs::read_to_string(example_dir().join("front.toml")).unwrap();
    let mut table: toml::Table = toml::from_str(&front).unwrap();
    for section in ["hardpoints", "actuation", "anti_roll_bar"] {
        let Some(toml::Value::Table(t)) = table.get_mut(section) else {
            continue;
        };
        for (key, v) in t.iter_mut() {
            if let toml::Value::Array(a) = v
                && a.len() == 3
                && a.iter().all(toml::Value::is_float)
            {
                a[1] = (-a[1].as_float().unwrap()).into();
                if key == "TR1" {
                    a[2] = (a[2].as_float().unwrap() - 2.0).into();
                }
            }
        }
    }
    std::fs::write(dir.join("fr.toml"), toml::to_string(&table).unwrap()).unwrap();
    let car = std::fs::read_to_string(car_path()).unwrap().replacen(
        "front = \"front.toml\"",
        "front_left = \"front.toml\"\nfront_right = \"fr.toml\"",
        1,
    );
    std::fs::write(dir.join("car.toml"), car).unwrap();
    dir
}

#[test]
fn an_asymmetric_car_opens_with_a_button_per_front_corner() {
    let dir = asymmetric_car("asymmetric");
    let path = dir.join("car.toml");
    let mut app = HardpointApp::example();
    app.open_car(&path).unwrap();
    let mut h = harness(app);
    h.run();
    let lib = Car::new(CarFile::load(&path).unwrap()).unwrap();
    assert_eq!(drawn(&h), lib.position(&CarMotion::default()).unwrap());
    let loaded = h.state().car().loaded().unwrap();
    let names: Vec<String> = loaded
        .corner_paths
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "front.toml",
            "fr.toml",
            "suspension.toml",
            "suspension.toml"
        ]
    );
    // The rear axle keeps its one button; the front has one per side.
    assert!(h.query_by_label("Edit front corner").is_none());
    h.get_by_label("Edit rear corner");
    h.get_by_label("Edit FR corner").click();
    h.run();
    let app = h.state();
    assert_eq!(app.view_state().view(), View::Analysis);
    assert!(same_file(
        app.workspace().doc().path.as_deref().unwrap(),
        &dir.join("fr.toml")
    ));
    std::fs::remove_dir_all(&dir).ok();
}
