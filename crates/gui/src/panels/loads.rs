//! The Loads view: the document's load cases with the selected case's member forces and
//! safety factors and the worst case of each member (as `hardpoint loads` prints them), and
//! the 3D view at the case's pose with each member drawn by its force.

use super::{load_case_editor, scene_view};
use crate::computed::Computed;
use crate::document::Document;
use crate::loads::{self, COMPRESSION, LoadTable, TENSION};
use crate::view_state::ViewState;
use eframe::egui::{self, Align, Align2, Color32, FontId, Layout, RichText, Stroke, Ui, vec2};
use hardpoint_characteristics::display::fixed;
use hardpoint_loads::{Factor, TARGET_FACTOR};

const FAIL: Color32 = Color32::from_rgb(255, 110, 100);
const PASS: Color32 = Color32::from_rgb(139, 226, 139);
const MUTED: Color32 = Color32::from_gray(160);

/// Draws the list of `doc`'s load cases (one selected), the case editor, the selected case's
/// table and the worst case per member; or the library's message why there are no loads
/// (with the editor, to fix a case).
pub(crate) fn show_cases(
    ui: &mut Ui,
    doc: &mut Document,
    view: &mut ViewState,
    computed: &mut Computed,
) {
    ui.heading("Load cases");
    ui.label(
        RichText::new(format!(
            "member forces (N, + tension) · safety factors yield / buckling / rated load, target {}",
            fixed(TARGET_FACTOR, 1)
        ))
        .small()
        .color(Color32::from_gray(170)),
    );
    egui::ScrollArea::vertical()
        .id_salt("loads-scroll")
        .show(ui, |ui| {
            ui.add_space(4.0);
            let table = match computed.loads(doc) {
                Ok(t) => t,
                Err(e) => {
                    ui.label(RichText::new(format!("✖ no member forces: {e}")).color(FAIL));
                    ui.separator();
                    load_case_editor::show(ui, doc, &mut view.load_case);
                    return;
                }
            };
            if table.cases.is_empty() {
                ui.label("the file has no load cases");
                return;
            }
            view.load_case = view.load_case.min(table.cases.len() - 1);
            case_list(ui, table, &mut view.load_case);
            egui::CollapsingHeader::new(RichText::new("Edit the cases").strong())
                .id_salt("load-case-editor")
                .default_open(true)
                .show(ui, |ui| {
                    load_case_editor::show(ui, doc, &mut view.load_case);
                });
            ui.separator();
            // The editor may have selected a case the table gets only next frame.
            case_table(ui, table, view.load_case.min(table.cases.len() - 1));
            ui.separator();
            worst_table(ui, table);
        });
}

/// The cases, the selected one highlighted; a ✖ after a case with a member below the target
/// or without a result.
fn case_list(ui: &mut Ui, table: &LoadTable, selected: &mut usize) {
    for (i, (c, r)) in table.cases.iter().zip(&table.results).enumerate() {
        ui.horizontal(|ui| {
            if ui.selectable_label(*selected == i, &c.name).clicked() {
                *selected = i;
            }
            let fails = match r {
                Ok(r) => r
                    .forces
                    .members
                    .iter()
                    .any(|f| loads::below_target(loads::safety(r, f.member))),
                Err(_) => true,
            };
            if fails {
                ui.label(RichText::new("✖").color(FAIL))
                    .on_hover_text("a member below the target factor, or no solution");
            }
        });
    }
}

/// A right-aligned monospace cell `width` wide.
fn number(ui: &mut Ui, width: f32, text: RichText) -> egui::Response {
    let h = ui.spacing().interact_size.y;
    ui.allocate_ui_with_layout(vec2(width, h), Layout::right_to_left(Align::Center), |ui| {
        // The whole width, not only the text's, so the grid's next column starts after it.
        ui.set_min_width(width);
        ui.label(text.monospace())
    })
    .inner
}

/// The selected case: its force, pose and each member's force and factors.
fn case_table(ui: &mut Ui, table: &LoadTable, i: usize) {
    let c = &table.cases[i];
    ui.label(RichText::new(&c.name).strong());
    // A case by its roll angle has the travel its solve found.
    let travel = table.results[i].as_ref().map_or(c.travel, |r| r.travel);
    let roll = c
        .roll
        .map_or(String::new(), |r| format!(" · roll {} deg", fixed(r, 2)));
    ui.label(
        RichText::new(format!(
            "force at the contact patch [{}, {}, {}] N (x forward, y outboard, z up) · travel {} mm · steer {} mm{roll}",
            fixed(c.force.x, 0),
            fixed(c.force.y, 0),
            fixed(c.force.z, 0),
            fixed(travel, 1),
            fixed(c.steer, 1)
        ))
        .small()
        .color(Color32::from_gray(170)),
    );
    let r = match &table.results[i] {
        Ok(r) => r,
        Err(e) => {
            ui.label(RichText::new(format!("✖ no solution: {e}")).color(FAIL));
            return;
        }
    };
    egui::Grid::new("loads-grid")
        .striped(true)
        .num_columns(6)
        .spacing([12.0, 3.0])
        .show(ui, |ui| {
            ui.label(RichText::new("member").strong());
            number(ui, 64.0, RichText::new("axial N").strong());
            number(ui, 44.0, RichText::new("yield").strong());
            number(ui, 64.0, RichText::new("buckling").strong());
            number(ui, 44.0, RichText::new("rated").strong()).on_hover_text(
                "the end bearing's rated_load over the load it carries: |axial| on a link, \
                 the pivot reaction on a wishbone leg",
            );
            ui.label("");
            ui.end_row();
            for f in &r.forces.members {
                let s = loads::safety(r, f.member);
                ui.label(f.member.key());
                number(
                    ui,
                    64.0,
                    RichText::new(loads::axial_text(f.axial)).color(loads::force_color(f.axial)),
                );
                number(
                    ui,
                    44.0,
                    RichText::new(loads::factor_text(s.and_then(|s| s.yield_factor))),
                );
                number(
                    ui,
                    64.0,
                    RichText::new(loads::factor_text(s.and_then(|s| s.buckling_factor))),
                );
                number(
                    ui,
                    44.0,
                    RichText::new(loads::factor_text(s.and_then(|s| s.rated_factor))),
                );
                ui.horizontal(|ui| {
                    if loads::below_target(s) {
                        ui.label(RichText::new("✖ below target").color(FAIL));
                    }
                    if let Some(m) = f.bending {
                        ui.label(
                            RichText::new(format!("also bends: {} N·m", fixed(m, 1)))
                                .small()
                                .color(MUTED),
                        )
                        .on_hover_text(
                            "leg of an arm with a mount: it also bends (the largest moment along \
                             it), and the axial force is the pivot reaction's component along it",
                        );
                    }
                });
                ui.end_row();
            }
        });
}

/// Each member's smallest safety factor over the cases and the case it occurs in.
fn worst_table(ui: &mut Ui, table: &LoadTable) {
    ui.label(RichText::new("worst case per member (smallest safety factor)").strong());
    egui::Grid::new("loads-worst-grid")
        .striped(true)
        .num_columns(5)
        .spacing([12.0, 3.0])
        .show(ui, |ui| {
            for w in table.worst() {
                ui.label(w.member.key());
                number(ui, 52.0, RichText::new(fixed(w.factor, 2)));
                let kind = RichText::new(w.kind.key());
                // A buckling factor is the one to watch on a compressed member.
                ui.label(if w.kind == Factor::Buckling {
                    kind.strong()
                } else {
                    kind.color(MUTED)
                });
                if w.passes() {
                    ui.label(RichText::new("pass").color(PASS));
                } else {
                    ui.label(RichText::new("FAIL").color(FAIL).strong());
                }
                ui.label(RichText::new(format!("({})", w.case)).color(MUTED));
                ui.end_row();
            }
        });
    for (c, r) in table.cases.iter().zip(&table.results) {
        if let Err(e) = r {
            ui.label(RichText::new(format!("✖ {}: {e}", c.name)).color(FAIL));
        }
    }
}

/// Draws the 3D view at the selected case's pose with its members coloured by tension and
/// compression, their widths by |force|, and a legend.
pub(crate) fn show_scene(
    ui: &mut Ui,
    doc: &Document,
    view: &mut ViewState,
    computed: &mut Computed,
) {
    scene_view::toolbar(ui, doc, view);
    let problem = computed.build_loads_scene(doc, view.load_case, &view.scene_options);
    let overlay = problem.or_else(|| {
        doc.error
            .as_ref()
            .map(|_| "the editor's geometry is invalid — showing the last valid one".into())
    });
    let largest = match computed.loads(doc) {
        Ok(t) => t
            .results
            .get(view.load_case)
            .and_then(|r| r.as_ref().ok())
            .map(loads::largest),
        Err(_) => None,
    };
    let rect = scene_view::draw(ui, doc, view, computed, overlay.as_deref());
    if let Some(m) = largest.filter(|m| *m > 0.0) {
        legend(ui, rect, m);
    }
}

/// The colours and the width scale (`largest` |force|, N), in the bottom-right corner of the
/// view at `rect`.
fn legend(ui: &Ui, rect: egui::Rect, largest: f64) {
    let painter = ui.painter().with_clip_rect(rect);
    let font = FontId::proportional(12.0);
    let text = Color32::from_gray(220);
    let scale = format!("width by |force|: widest {} N", fixed(largest, 0));
    let scale_galley = painter.layout_no_wrap(scale, font.clone(), text);
    let rows = [(TENSION, "tension"), (COMPRESSION, "compression")];
    let line_h = 18.0;
    let w = scale_galley.size().x.max(120.0) + 16.0;
    let h = line_h * 2.0 + scale_galley.size().y + 16.0;
    // Above the scale bar: clear of the mouse hints and the messages at the top.
    let top_left = rect.right_bottom() + vec2(-w - 8.0, -h - 44.0);
    let bg = egui::Rect::from_min_size(top_left, vec2(w, h));
    painter.rect_filled(bg, 4.0, Color32::from_black_alpha(170));
    let mut y = bg.top() + 8.0 + line_h / 2.0;
    for (color, name) in rows {
        let x = bg.left() + 8.0;
        painter.line_segment(
            [egui::pos2(x, y), egui::pos2(x + 28.0, y)],
            Stroke::new(5.0, color),
        );
        painter.text(
            egui::pos2(x + 36.0, y),
            Align2::LEFT_CENTER,
            name,
            font.clone(),
            text,
        );
        y += line_h;
    }
    painter.galley(
        egui::pos2(bg.left() + 8.0, y - line_h / 2.0 + 2.0),
        scale_galley,
        text,
    );
}
