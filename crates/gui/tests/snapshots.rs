//! Rendered snapshots of the five views (wgpu; a software adapter such as Mesa's llvmpipe or
//! lavapipe is enough). On a machine with no adapter at all they are skipped with a message,
//! unless the environment variable `CI` is set (to anything but `0` or `false`): CI installs
//! Mesa, so there a missing adapter fails them.
//! Create or update the references with `UPDATE_SNAPSHOTS=1 cargo test -p hardpoint-gui
//! --test snapshots`.

use eframe::egui::Vec2;
use egui_kittest::SnapshotOptions;
use egui_kittest::kittest::Queryable;
use hardpoint_gui::{HardpointApp, View, screenshot};
use std::process::Command;

/// Whether `CI` asks for a missing adapter to fail the snapshots.
fn on_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !matches!(v.trim(), "" | "0" | "false"))
}

fn snapshot(view: View) {
    snapshot_of(view, view.key(), |_| {}, |_| {});
}

/// A snapshot named `name` of the example in `view`, set up by `setup` before the first frame
/// and by `act` (clicks) once it has settled.
fn snapshot_of(
    view: View,
    name: &str,
    setup: impl FnOnce(&mut HardpointApp),
    act: impl FnOnce(&mut egui_kittest::Harness<'_, HardpointApp>),
) {
    let rs = match screenshot::render_state() {
        Ok(rs) => rs,
        Err(e) if on_ci() => panic!("CI is set, and the {name} snapshot has {e}"),
        Err(e) => {
            eprintln!("skipping the {name} snapshot: {e}");
            return;
        }
    };
    let mut app = HardpointApp::example();
    app.view_state_mut().set_view(view);
    app.chrome_mut().set_show_frame_time(false);
    setup(&mut app);
    let mut h = screenshot::harness(app, Vec2::new(1280.0, 800.0), rs);
    screenshot::settle(&mut h, 8);
    act(&mut h);
    screenshot::settle(&mut h, 4);
    // Measured against these references: Mesa's llvmpipe (OpenGL through EGL, as on CI)
    // renders them pixel for pixel; lavapipe (Vulkan) differs in at most 28 pixels of a view,
    // none by more than a per-pixel threshold of 0.6. One changed digit of a number in the
    // editor changes 15 to 31 pixels above any threshold up to 10, so no pixel may fail.
    let options = SnapshotOptions::new().threshold(0.6).max_failed_pixels(0);
    h.snapshot_options(name, &options);
}

#[test]
fn analysis_view() {
    snapshot(View::Analysis);
}

#[test]
fn curves_view() {
    snapshot(View::Curves);
}

#[test]
fn optimise_view() {
    snapshot(View::Optimise);
}

/// The least-change fix of the wide problem's start: the move, the limits before and after.
#[test]
fn optimise_fix() {
    snapshot_of(
        View::Optimise,
        "optimise_fix",
        |_| {},
        |h| {
            h.get_by_label("Fix").click();
            h.run_steps(4);
            h.get_by_label("▶ Fix").click();
            h.step();
            h.remove_cursor();
        },
    );
}

/// The tolerance histograms of the wide problem's start (±0.5 mm, 2000 samples, seed 1).
#[test]
fn optimise_tolerance() {
    snapshot_of(
        View::Optimise,
        "optimise_tolerance",
        |_| {},
        |h| {
            h.get_by_label("Tolerance").click();
            h.run_steps(4);
            h.get_by_label("▶ Run tolerance").click();
            h.step();
            h.remove_cursor();
        },
    );
}

/// The bump case's member forces over the 3D view, its table and the worst case per member.
#[test]
fn loads() {
    snapshot_of(View::Loads, "loads", |_| {}, |_| {});
}

/// The example's pushrod, rocker, damper and anti-roll bar, with the whole axle in view.
#[test]
fn analysis_linkage() {
    snapshot_of(
        View::Analysis,
        "analysis_linkage",
        |_| {},
        |h| {
            h.get_by_label("Fit axle").click();
        },
    );
}

/// The design check of the example on the Packaging tab, at the worst pose of the lower
/// ball joint's misalignment (clicked in the table): the tubes at their diameters, the
/// joints' housings, the keep-out and chassis-side planes, the failing parts red.
#[test]
fn analysis_packaging() {
    snapshot_of(
        View::Analysis,
        "analysis_packaging",
        |app| {
            app.view_state_mut()
                .set_analysis_tab(hardpoint_gui::view_state::AnalysisTab::Packaging);
        },
        |h| {
            h.get_by_label("go to misalignment LCA3").click();
            h.step();
            h.remove_cursor();
        },
    );
}

/// Motion ratio, wheel rate and the damper length with its stroke limits.
#[test]
fn curves_ride() {
    use hardpoint_characteristics::RideCharacteristic::*;
    use hardpoint_characteristics::curves::Key;
    snapshot_of(
        View::Curves,
        "curves_ride",
        |app| {
            let keys = [MotionRatio, WheelRate, DamperLength, ArbWheelRate].map(Key::Ride);
            app.view_state_mut().set_plotted(keys.to_vec());
        },
        |_| {},
    );
}

/// The example car turning left with the body rolled right: its four corners, rack, roll axis
/// and CG, the car table and the Ackermann curve.
#[test]
fn car_view() {
    snapshot_of(
        View::Car,
        "car",
        |app| {
            // Relative to the crate (the tests' working directory), so the status bar's
            // message is the same on every machine.
            app.open_car(std::path::Path::new("../../examples/vulpes-r/car.toml"))
                .expect("the example car opens");
            app.car_mut().set_motion(hardpoint_car::CarMotion {
                steering_wheel: 60.0,
                roll: 1.5,
                ..Default::default()
            });
        },
        |_| {},
    );
}

/// Runs this test binary's `curves_view` with no graphics backend to choose from (wgpu's
/// browser backend only, which the harness leaves out), `CI` set to `ci` or unset.
fn curves_view_without_an_adapter(ci: Option<&str>) -> std::process::Output {
    let mut cmd = Command::new(std::env::current_exe().expect("the test binary"));
    cmd.args(["--exact", "curves_view", "--nocapture", "--test-threads=1"])
        .env("WGPU_BACKEND", "webgpu")
        .env_remove("CI")
        .env_remove("UPDATE_SNAPSHOTS");
    if let Some(v) = ci {
        cmd.env("CI", v);
    }
    cmd.output().expect("run the snapshot test binary")
}

#[test]
fn a_missing_adapter_fails_on_ci_and_skips_elsewhere() {
    let text = |o: &std::process::Output| {
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    };
    for ci in ["true", "1"] {
        let o = curves_view_without_an_adapter(Some(ci));
        assert!(!o.status.success(), "CI={ci} passed:\n{}", text(&o));
        assert!(text(&o).contains("no graphics adapter"), "{}", text(&o));
    }
    for ci in [None, Some("false")] {
        let o = curves_view_without_an_adapter(ci);
        assert!(o.status.success(), "CI={ci:?} failed:\n{}", text(&o));
        assert!(
            text(&o).contains("skipping the curves snapshot"),
            "{}",
            text(&o)
        );
    }
}
