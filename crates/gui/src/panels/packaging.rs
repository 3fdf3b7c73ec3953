//! The Analysis view's Packaging tab: the design check of the open file (its `[packaging]`
//! section or the library's defaults) as `hardpoint check` gives it — every item with its
//! worst value, limit, pass or FAIL and the pose where it occurs, the failing ones first; a
//! click on an item moves the view to that pose.

use crate::analysis;
use crate::computed::Computed;
use crate::document::Document;
use crate::packaging::{self, CHASSIS_SIDE, FAIL, HOUSING, KEEP_OUT, PASS};
use crate::view_state::ViewState;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::display::fixed;
use hardpoint_packaging::Report;

const MUTED: Color32 = Color32::from_gray(160);

/// Draws the design check of `doc`: `check` is the latest result and whether it is of the
/// current revision (`None` while the first is computed).
pub(crate) fn show(
    ui: &mut Ui,
    doc: &Document,
    view: &mut ViewState,
    computed: &mut Computed,
    check: Option<(&Result<Report, String>, bool)>,
    failure: Option<&str>,
) {
    ui.heading("Design check");
    let source = if packaging::has_section(&doc.model) {
        "the file's [packaging] section"
    } else {
        "the library's defaults (the file has no [packaging] section)"
    };
    match computed.packaging(doc) {
        Ok(p) => {
            let g = p.spec().grid;
            ui.label(
                RichText::new(format!(
                    "packaging over travel ±{} mm (at {}) × rack ±{} mm, {} × {} poses · {source}",
                    fixed(g.travel, 1),
                    analysis::travel_at_label(doc.model.susp.analysis.travel_at),
                    fixed(g.rack, 1),
                    g.n_travel,
                    g.n_rack
                ))
                .small()
                .color(MUTED),
            );
        }
        Err(e) => {
            ui.label(RichText::new(format!("✖ no design check: {e}")).color(FAIL));
            return;
        }
    }
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut view.scene_options.packaging, "draw in 3D")
            .on_hover_text(
                "the tubes at their outer diameters, the joints' housings, the keep-out volumes \
                 and chassis-side planes; the parts of failing items red",
            );
        legend(ui, HOUSING, "housing");
        legend(ui, KEEP_OUT, "keep-out");
        legend(ui, CHASSIS_SIDE, "chassis side");
        legend(ui, FAIL, "failing");
    });
    if let Some(f) = failure {
        ui.label(RichText::new(format!("✖ {f}")).color(FAIL));
    }
    let Some((result, current)) = check else {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.label("checking every pose of the grid…");
        });
        return;
    };
    let report = match result {
        Ok(r) => r,
        Err(e) => {
            ui.label(RichText::new(format!("✖ {e}")).color(FAIL));
            return;
        }
    };
    let failed = report.items.iter().filter(|i| !i.pass).count();
    ui.horizontal(|ui| {
        let summary = format!("{} items, {failed} failing", report.items.len());
        ui.label(
            RichText::new(summary)
                .strong()
                .color(if failed > 0 { FAIL } else { PASS }),
        );
        if !current {
            ui.spinner();
            ui.label(
                RichText::new("checking the edited design…")
                    .small()
                    .color(MUTED),
            );
        }
    });
    ui.label(
        RichText::new(
            "deg for misalignment, mm otherwise; clearances pass at or above their limit, the \
             rest at or below · click an item to move to its worst pose",
        )
        .small()
        .color(MUTED),
    );
    let selected = view.packaging_item.filter(|_| current);
    // Vertical only: the panel widens to the table's columns.
    let go = egui::ScrollArea::vertical()
        .id_salt("packaging-scroll")
        .show(ui, |ui| item_table(ui, "packaging-grid", report, selected))
        .inner;
    if let Some(i) = go {
        let at = report.items[i].at;
        view.packaging_item = Some(i);
        view.go_to(at.travel, at.steer);
    }
}

fn legend(ui: &mut Ui, color: Color32, text: &str) {
    ui.label(RichText::new("■").color(color));
    ui.label(RichText::new(text).small());
}

/// The items of `report` as a table (the failing ones first, red), `selected` highlighted;
/// returns the item (index into the report) whose check was clicked.
pub(crate) fn item_table(
    ui: &mut Ui,
    id: &str,
    report: &Report,
    selected: Option<usize>,
) -> Option<usize> {
    let mut go = None;
    egui::Grid::new(id)
        .striped(true)
        .num_columns(8)
        .spacing([8.0, 2.0])
        .show(ui, |ui| {
            for h in [
                "check", "parts", "worst", "limit", "", "travel", "steer", "mode",
            ] {
                ui.label(RichText::new(h).small().strong());
            }
            ui.end_row();
            for i in packaging::table_order(report) {
                let item = &report.items[i];
                let color = if item.pass { None } else { Some(FAIL) };
                let paint = |r: RichText| match color {
                    Some(c) => r.color(c),
                    None => r,
                };
                let text = |t: String| paint(RichText::new(t).monospace().small());
                let name = |t: String| paint(RichText::new(t).small());
                if ui
                    .selectable_label(selected == Some(i), name(item.check.key().to_string()))
                    .accessible_name(format!("go to {}", packaging::item_label(item)))
                    .on_hover_text(format!(
                        "the worst value is at travel {} mm, steer {} mm",
                        fixed(item.at.travel, 1),
                        fixed(item.at.steer, 1)
                    ))
                    .clicked()
                {
                    go = Some(i);
                }
                ui.label(name(item.parts.join(" / ")));
                ui.label(text(packaging::worst_text(item)));
                ui.label(text(packaging::limit_text(item)));
                if item.pass {
                    ui.label(RichText::new("pass").small().color(PASS));
                } else {
                    ui.label(RichText::new("FAIL").small().color(FAIL).strong());
                }
                ui.label(text(fixed(item.at.travel, 1)));
                ui.label(text(fixed(item.at.steer, 1)));
                ui.label(RichText::new(item.at.mode.name()).small().color(MUTED));
                ui.end_row();
            }
        });
    go
}
