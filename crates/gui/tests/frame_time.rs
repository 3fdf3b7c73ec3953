//! Frame time with the travel slider moving: the whole UI pass (pose, characteristics, curves
//! of the current range, 3D scene) plus tessellation, headless at 1600×1000; and in the Car
//! view with the roll and steering-wheel sliders moving (the car solved every frame); and the
//! Analysis view's Packaging tab (its table, and the packaging parts placed every frame).
//!
//! `cargo test --release -p hardpoint-gui --test frame_time -- --nocapture` prints the numbers
//! for this machine; the assertion only guards against gross regressions (debug builds are
//! several times slower than release).

use eframe::egui::Vec2;
use egui_kittest::Harness;
use hardpoint_gui::analysis::{Motion, XAxis};
use hardpoint_gui::{HardpointApp, View};
use std::time::Instant;

struct Stats {
    ui_avg: f64,
    ui_max: f64,
    frame_avg: f64,
    frame_max: f64,
}

fn measure(view: View, x_axis: XAxis, frames: usize) -> Stats {
    let mut app = HardpointApp::example();
    app.view_state_mut().set_view(view);
    app.view_state_mut().set_x_axis(x_axis);
    app.view_state_mut().scene_options_mut().instant_centres = true;
    let travel = app.ranges().travel;
    measure_app(app, frames, |app, phase| {
        let motion = Motion {
            travel: phase * travel,
            ..app.view_state().motion()
        };
        app.view_state_mut().set_motion(motion);
    })
}

/// The Analysis view on its Packaging tab (the design check's table, the tubes, housings and
/// planes drawn at every pose) with the travel slider sweeping.
fn measure_packaging(frames: usize) -> Stats {
    let mut app = HardpointApp::example();
    app.view_state_mut()
        .set_analysis_tab(hardpoint_gui::view_state::AnalysisTab::Packaging);
    let travel = app.ranges().travel;
    measure_app(app, frames, |app, phase| {
        let motion = Motion {
            travel: phase * travel,
            ..app.view_state().motion()
        };
        app.view_state_mut().set_motion(motion);
    })
}

/// The Car view of the example car with the roll and steering-wheel sliders sweeping.
fn measure_car(frames: usize) -> Stats {
    let mut app = HardpointApp::example();
    let car =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r/car.toml");
    app.open_car(&car).expect("the example car opens");
    measure_app(app, frames, |app, phase| {
        app.car_mut().set_motion(hardpoint_car::CarMotion {
            roll: 3.0 * phase,
            steering_wheel: 120.0 * phase,
            ..Default::default()
        });
    })
}

/// Steps `app` for `frames` frames, moving it by `set(app, phase)` with the phase sweeping
/// back and forth through −1..1 twice.
fn measure_app(app: HardpointApp, frames: usize, set: impl Fn(&mut HardpointApp, f64)) -> Stats {
    let mut h = Harness::builder()
        .with_size(Vec2::new(1600.0, 1000.0))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app);
    h.run_steps(5);
    let (mut ui_sum, mut ui_max, mut f_sum, mut f_max) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..frames {
        // The slider sweeps back and forth through the whole range.
        let phase = (i as f64 / frames as f64 * std::f64::consts::TAU * 2.0).sin();
        set(h.state_mut(), phase);
        let t = Instant::now();
        h.step();
        let ui_ms = h.state().chrome().stats().last_ms;
        let shapes = h.output().shapes.clone();
        let _ = h.ctx.tessellate(shapes, 1.0);
        let frame_ms = t.elapsed().as_secs_f64() * 1e3;
        ui_sum += ui_ms;
        ui_max = ui_max.max(ui_ms);
        f_sum += frame_ms;
        f_max = f_max.max(frame_ms);
    }
    let n = frames as f64;
    Stats {
        ui_avg: ui_sum / n,
        ui_max,
        frame_avg: f_sum / n,
        frame_max: f_max,
    }
}

#[test]
fn frame_time_with_the_travel_slider_moving() {
    let frames = 120;
    let limit = if cfg!(debug_assertions) { 400.0 } else { 16.0 };
    for (name, view, axis) in [
        ("analysis (3D + table)", View::Analysis, XAxis::Travel),
        ("curves vs travel", View::Curves, XAxis::Travel),
        (
            "curves vs steer (recomputed every frame)",
            View::Curves,
            XAxis::Steer,
        ),
    ] {
        let s = measure(view, axis, frames);
        report(name, &s, limit);
    }
    report("car (roll and steering wheel)", &measure_car(frames), limit);
    report(
        "analysis, packaging tab (parts drawn at every pose)",
        &measure_packaging(frames),
        limit,
    );
}

/// Prints the numbers of `name` and checks its average against `limit` (ms).
fn report(name: &str, s: &Stats, limit: f64) {
    println!(
        "{name}: app ui {:.2} ms avg / {:.2} max; whole pass + tessellation {:.2} ms avg / {:.2} max",
        s.ui_avg, s.ui_max, s.frame_avg, s.frame_max
    );
    assert!(
        s.frame_avg < limit,
        "{name}: {:.1} ms per frame on average (limit {limit} ms)",
        s.frame_avg
    );
}
