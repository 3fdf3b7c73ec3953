//! Rendered snapshots of the three views (wgpu; a software adapter such as Mesa's lavapipe or
//! llvmpipe is enough). Skipped, with a message, when the machine has no adapter at all.
//! Create or update the references with `UPDATE_SNAPSHOTS=1 cargo test -p hardpoint-gui
//! --test snapshots`.

use eframe::egui::Vec2;
use egui_kittest::SnapshotOptions;
use hardpoint_gui::{HardpointApp, View, screenshot};

fn snapshot(view: View) {
    let rs = match screenshot::render_state() {
        Ok(rs) => rs,
        Err(e) => {
            eprintln!("skipping the {} snapshot: {e}", view.key());
            return;
        }
    };
    let mut app = HardpointApp::example();
    app.view = view;
    app.show_frame_time = false;
    let mut h = screenshot::harness(app, Vec2::new(1280.0, 800.0), rs);
    screenshot::settle(&mut h, 8);
    // Software rasterisers differ slightly in anti-aliasing.
    let options = SnapshotOptions::new()
        .threshold(2.0)
        .max_failed_pixels(2000);
    h.snapshot_options(view.key(), &options);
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
