//! Headless rendering: the real UI in egui_kittest's harness, drawn by wgpu (a software
//! rasteriser such as Mesa's lavapipe or llvmpipe is enough), written as PNG. No window and
//! no display server are needed.

use crate::app::HardpointApp;
use eframe::egui::{self, Vec2};
use eframe::egui_wgpu;
use egui_kittest::Harness;
use std::path::Path;

/// Creates a wgpu render state for offscreen rendering, preferring a software adapter.
///
/// Fails (rather than panicking) when the machine has no adapter at all.
pub fn render_state() -> Result<egui_wgpu::RenderState, String> {
    let setup = egui_kittest::wgpu::default_wgpu_setup();
    let instance = pollster::block_on(setup.new_instance());
    pollster::block_on(egui_wgpu::RenderState::create(
        &egui_wgpu::WgpuConfiguration {
            wgpu_setup: setup,
            ..Default::default()
        },
        &instance,
        None,
        egui_wgpu::RendererOptions::PREDICTABLE,
    ))
    .map_err(|e| {
        format!(
            "no graphics adapter for offscreen rendering ({e}); on Debian/Ubuntu install \
             mesa-vulkan-drivers (lavapipe) or libegl-mesa0 (llvmpipe)"
        )
    })
}

/// A harness running the app at `size` (logical pixels, 1 px per point) with a renderer.
pub fn harness<'a>(
    app: HardpointApp,
    size: Vec2,
    render_state: egui_wgpu::RenderState,
) -> Harness<'a, HardpointApp> {
    Harness::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .with_theme(egui::Theme::Dark)
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(
            render_state,
        ))
        .build_ui_state(|ui, app: &mut HardpointApp| app.show(ui), app)
}

/// Lets the UI settle (layout passes, background checks) for up to `frames` frames.
pub fn settle(harness: &mut Harness<'_, HardpointApp>, frames: usize) {
    for _ in 0..frames {
        harness.step();
    }
    // Wait (bounded) for background work such as the camber grid, then draw it.
    let t = std::time::Instant::now();
    while harness.state().jobs().is_busy() && t.elapsed() < std::time::Duration::from_secs(600) {
        std::thread::sleep(std::time::Duration::from_millis(10));
        harness.step();
    }
    for _ in 0..3 {
        harness.step();
    }
}

/// Renders `app` at `size` and writes the picture to `out` (PNG).
pub fn write(app: HardpointApp, size: Vec2, out: &Path) -> Result<(), String> {
    let mut h = harness(app, size, render_state()?);
    settle(&mut h, 8);
    // The frame-time counter in the picture should show steady frames, not the first ones
    // that lay out every font.
    h.state_mut().chrome_mut().stats_mut().reset();
    for _ in 0..20 {
        h.step();
    }
    let image = h.render()?;
    image
        .save(out)
        .map_err(|e| format!("cannot write {}: {e}", out.display()))
}
