//! The 3D view of the analysis view: preset directions, fitting, the selected hardpoint's
//! name, and the scene with an overlay when the pose or the editor's geometry is invalid.

use crate::computed::Computed;
use crate::document::Document;
use crate::scene;
use crate::view_state::ViewState;
use crate::view3d::{self, Preset};
use eframe::egui::{self, RichText, Ui};
use hardpoint_packaging::Report;

/// Draws the 3D view of `doc` at the current pose (or the last one that assembled), with its
/// toolbar; a click selects a hardpoint. With the packaging parts on, they are drawn at the
/// current pose, the parts of `packaging`'s failing items red.
pub(crate) fn show(
    ui: &mut Ui,
    doc: &Document,
    view: &mut ViewState,
    computed: &mut Computed,
    packaging: Option<&Report>,
) {
    toolbar(ui, doc, view);
    let mut overlay = match computed.current() {
        Some(Err(e)) => Some(format!(
            "does not assemble here — showing the last pose\n{e}"
        )),
        _ => doc
            .error
            .as_ref()
            .map(|_| "the editor's geometry is invalid — showing the last valid one".into()),
    };
    computed.build_scene(&doc.model, &view.scene_options);
    if view.scene_options.packaging && overlay.is_none() {
        overlay = computed.add_packaging(doc, view.motion, packaging);
    }
    draw(ui, doc, view, computed, overlay.as_deref());
}

/// The 3D view's toolbar: the preset directions, fitting and the selected hardpoint's name.
pub(crate) fn toolbar(ui: &mut Ui, doc: &Document, view: &mut ViewState) {
    let side = doc.model.side;
    ui.horizontal(|ui| {
        ui.label("View:");
        for p in Preset::ALL {
            if ui.button(p.label()).clicked() {
                view.camera.preset(p, side);
            }
        }
        ui.separator();
        if ui
            .button("Fit")
            .on_hover_text("fit the modelled corner (double-click the view)")
            .clicked()
        {
            view.camera.fit_all = false;
            view.camera.needs_fit = true;
        }
        if ui
            .button("Fit axle")
            .on_hover_text("fit both corners")
            .clicked()
        {
            view.camera.fit_all = true;
            view.camera.needs_fit = true;
        }
        if let Some(h) = view.selected {
            ui.separator();
            ui.label(
                RichText::new(format!("selected: {} ({})", h.name(), h.description()))
                    .color(scene::colors::SELECTED),
            );
        }
    });
}

/// Draws `computed`'s scene of `doc` with `overlay` text over it; a click selects a
/// hardpoint. Returns where the view is on screen.
pub(crate) fn draw(
    ui: &mut Ui,
    doc: &Document,
    view: &mut ViewState,
    computed: &mut Computed,
    overlay: Option<&str>,
) -> egui::Rect {
    let frame = (doc.model.susp.frame, doc.model.signs, doc.model.side);
    let r = view3d::show(
        ui,
        &mut view.camera,
        computed.scene(),
        view.selected,
        frame,
        overlay,
        view.scene_options.labels,
    );
    computed.set_drawn(r.hovered, r.rect);
    if let Some(h) = r.clicked {
        view.toggle_selected(h);
    }
    r.rect
}
