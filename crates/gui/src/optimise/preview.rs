//! The preview of the selected run's design: its characteristics next to the current
//! design's, camber and toe against travel over the current design's curves, and a 3D view.

use super::OptimiseState;
use crate::analysis::{self, Motion};
use crate::document::{Document, Model};
use crate::scene::{self, SceneOptions};
use crate::view3d::{self, Preset};
use eframe::egui::{Color32, RichText, Ui};
use egui_plot::{Line, Plot, PlotPoints};
use hardpoint_characteristics::Characteristic;
use hardpoint_characteristics::curves::{Curve, Key};

impl OptimiseState {
    /// Draws the selected design next to `doc`'s.
    pub(super) fn preview_panel(&mut self, ui: &mut Ui, doc: &Document) {
        let Some((i, model)) = &self.preview else {
            return;
        };
        let start_no = self
            .finished
            .as_ref()
            .and_then(|f| f.outcome.runs.get(*i))
            .map_or(*i, |r| r.start);
        let travel = model.susp.analysis.travel;
        let design = analysis::table(model, travel);
        let start = analysis::table(&doc.model, travel);
        ui.label(
            RichText::new(format!(
                "Design of start #{start_no} against the current design (grey)"
            ))
            .strong(),
        );
        egui::ScrollArea::vertical()
            .id_salt("preview-table")
            .max_height(150.0)
            .show(ui, |ui| {
                egui::Grid::new("preview-grid")
                    .striped(true)
                    .num_columns(7)
                    .show(ui, |ui| {
                        for h in ["", "down", "ref", "up", "now down", "now ref", "now up"] {
                            ui.label(RichText::new(h).strong().small());
                        }
                        ui.end_row();
                        for c in hardpoint_characteristics::Characteristic::thesis() {
                            let k = Key::Characteristic(*c);
                            ui.label(RichText::new(k.label(model.susp.axle)).small());
                            for col in &design {
                                ui.label(
                                    RichText::new(analysis::fmt_value(
                                        k,
                                        analysis::column_value(col, k),
                                    ))
                                    .monospace()
                                    .small()
                                    .color(scene::colors::SELECTED),
                                );
                            }
                            for col in &start {
                                ui.label(
                                    RichText::new(analysis::fmt_value(
                                        k,
                                        analysis::column_value(col, k),
                                    ))
                                    .monospace()
                                    .small()
                                    .weak(),
                                );
                            }
                            ui.end_row();
                        }
                    });
            });
        // Camber and toe against travel: the design and the editor's design.
        let key = (*i, doc.revision, self.runs_started);
        if self.curves.as_ref().is_none_or(|(k, _)| *k != key) {
            let ranges = analysis::Ranges {
                travel: model.susp.analysis.travel,
                steer: 20.0,
            };
            let sweep = |m: &Model| {
                analysis::sweep(
                    m,
                    analysis::XAxis::Travel,
                    Motion::default(),
                    ranges,
                    (false, false),
                )
            };
            self.curves = Some((key, [sweep(model), sweep(&doc.model)]));
        }
        if let Some((_, [design, now])) = &self.curves {
            let axle = model.susp.axle;
            ui.columns(2, |cols| {
                for (ui, c) in cols
                    .iter_mut()
                    .zip([Characteristic::Camber, Characteristic::Toe])
                {
                    let k = Key::Characteristic(c);
                    ui.label(
                        RichText::new(format!("{} ({}) against travel", k.label(axle), k.unit()))
                            .small(),
                    );
                    let pts = |cv: &Curve| -> Vec<[f64; 2]> {
                        cv.series(k).into_iter().map(|(x, y)| [x, y]).collect()
                    };
                    Plot::new(("preview-curve", k.key()))
                        .height(110.0)
                        .allow_scroll(false)
                        .allow_zoom(false)
                        .allow_drag(false)
                        .show(ui, |pu| {
                            pu.line(
                                Line::new("current", PlotPoints::from(pts(now)))
                                    .color(Color32::from_gray(150)),
                            );
                            pu.line(
                                Line::new("design", PlotPoints::from(pts(design)))
                                    .color(scene::colors::SELECTED),
                            );
                        });
                }
            });
        }
        if let Ok(cur) = analysis::current(model, Motion::default()) {
            let opts = SceneOptions {
                labels: false,
                ..SceneOptions::default()
            };
            self.scene = scene::build(model, &cur, &opts);
        }
        if self.camera.needs_fit {
            self.camera.preset(Preset::Iso, model.side);
            self.camera.needs_fit = true;
        }
        let frame = (model.susp.frame, model.signs, model.side);
        let o = &mut *self;
        view3d::show(ui, &mut o.camera, &o.scene, None, frame, None, false);
    }
}
