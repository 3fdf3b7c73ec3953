//! The Tolerance tab of the results panel: the settings (± mm, samples, seed, distribution,
//! box or ball), Run, and per term a histogram of its samples with its limits, mean, standard
//! deviation, 1st/99th percentiles, share outside the limits and the coordinates that
//! contribute most to its first-order variance.

use super::tolerance::{MAX_SAMPLES, TermScatter, ToleranceResult};
use super::{OptimiseState, term_name};
use eframe::egui::{self, Color32, RichText, Ui};
use egui_plot::{Bar, BarChart, Plot, VLine};
use hardpoint_characteristics::display;
use hardpoint_guidance::tolerance::{Distribution, Shape};

const RED: Color32 = Color32::from_rgb(255, 110, 100);
const AMBER: Color32 = Color32::from_rgb(255, 200, 90);

impl OptimiseState {
    /// Draws the Tolerance tab.
    pub(super) fn tolerance_panel(&mut self, ui: &mut Ui) {
        let busy = self.tolerance.is_busy();
        let mut run = false;
        ui.horizontal_wrapped(|ui| {
            let s = &mut self.tolerance.settings;
            ui.label("±");
            ui.add(
                egui::DragValue::new(&mut s.tolerance)
                    .speed(0.01)
                    .max_decimals(3)
                    .suffix(" mm"),
            )
            .accessible_name("tolerance");
            ui.label("samples");
            ui.add(egui::DragValue::new(&mut s.samples).speed(50.0))
                .accessible_name("samples");
            ui.label("seed");
            ui.add(egui::DragValue::new(&mut s.seed))
                .accessible_name("tolerance seed");
            egui::ComboBox::from_id_salt("tolerance-distribution")
                .selected_text(match s.distribution {
                    Distribution::Uniform => "uniform",
                    Distribution::Normal => "normal (± = 3 std)",
                })
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut s.distribution, Distribution::Uniform, "uniform");
                    ui.selectable_value(&mut s.distribution, Distribution::Normal, "normal (± = 3 std)");
                })
                .response
                .accessible_name("distribution");
            let mut ball = s.shape == Shape::Spherical;
            if ui
                .checkbox(&mut ball, "per point (ball)")
                .on_hover_text("the tolerance bounds each point's distance from nominal rather than each coordinate")
                .changed()
            {
                s.shape = if ball { Shape::Spherical } else { Shape::PerCoordinate };
            }
            ui.checkbox(&mut s.spin_axis_exact, "WCN, SPN exact").on_hover_text(
                "the spin axis is set by the machined upright: WCN and SPN do not scatter \
                 (with the tolerance, the two points tilt the axis and so scatter camber and \
                 toe)",
            );
            run = ui
                .add_enabled(!busy && self.problem.is_some(), egui::Button::new("▶ Run tolerance"))
                .on_hover_text(format!(
                    "every hardpoint coordinate of the start design scatters (at most {MAX_SAMPLES} samples)"
                ))
                .clicked();
            if busy {
                ui.spinner();
            }
        });
        if run && let Some(p) = self.problem.clone() {
            self.tolerance.start(ui.ctx(), p);
        }
        if let Some(f) = self.tolerance.failure() {
            ui.colored_label(RED, f);
        }
        match self.tolerance.result() {
            None => {
                ui.label(
                    RichText::new(
                        "Run a Monte Carlo of the start design under manufacturing tolerances.",
                    )
                    .weak(),
                );
            }
            Some(Err(e)) => {
                ui.colored_label(RED, format!("✖ {e}"));
            }
            Some(Ok(r)) => {
                if self.problem.as_ref() != Some(&r.problem) {
                    ui.colored_label(AMBER, "⚠ the problem has changed since this run");
                }
                histograms(ui, r);
            }
        }
    }
}

fn describe(r: &ToleranceResult) -> String {
    let s = &r.settings;
    let dist = match (s.distribution, s.shape) {
        (Distribution::Uniform, Shape::PerCoordinate) => "uniform per coordinate",
        (Distribution::Uniform, Shape::Spherical) => "uniform in a ball per point",
        (Distribution::Normal, _) => "normal (± = 3 std)",
    };
    let spin = if s.spin_axis_exact {
        ", WCN and SPN exact"
    } else {
        ""
    };
    format!(
        "±{} mm {dist}{spin}, seed {}: {} samples, {} did not evaluate",
        s.tolerance, s.seed, r.samples, r.failed
    )
}

/// Every term's histogram, two to a row.
fn histograms(ui: &mut Ui, r: &ToleranceResult) {
    ui.label(RichText::new(describe(r)).small());
    let width = ((ui.available_width() - 24.0) / 2.0).max(120.0);
    egui::ScrollArea::vertical()
        .id_salt("tolerance-scroll")
        .show(ui, |ui| {
            egui::Grid::new("tolerance-grid")
                .num_columns(2)
                .spacing([12.0, 8.0])
                .show(ui, |ui| {
                    for (i, t) in r.terms.iter().enumerate() {
                        ui.vertical(|ui| {
                            ui.set_width(width);
                            term_histogram(ui, i, t, r, width);
                        });
                        if i % 2 == 1 {
                            ui.end_row();
                        }
                    }
                });
        });
}

/// One term's histogram with its limits (red) and its statistics.
fn term_histogram(ui: &mut Ui, i: usize, t: &TermScatter, r: &ToleranceResult, width: f32) {
    let s = &t.spread;
    let axle = r.problem.suspension.axle;
    let unit = t.term.characteristic.unit();
    ui.label(
        RichText::new(format!("{} ({unit})", term_name(&t.term, axle)))
            .strong()
            .small(),
    );
    let h = &t.histogram;
    // A run with no scatter (± 0 mm) has one bin of width 0: drawn as a thin bar.
    let bar_width = if h.width > 0.0 {
        h.width
    } else {
        1e-6 * h.start.abs().max(1.0)
    };
    let bars: Vec<Bar> = h
        .bins()
        .map(|(lo, hi, count)| {
            Bar::new(0.5 * (lo + hi), count as f64)
                .width(bar_width)
                .name(format!(
                    "{}…{}",
                    display::fixed(lo, 4),
                    display::fixed(hi, 4)
                ))
        })
        .collect();
    Plot::new(("tolerance-histogram", i))
        .width(width)
        .height(80.0)
        .show_y(false)
        .y_axis_min_width(0.0)
        .show_axes([true, false])
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .include_y(0.0)
        .show(ui, |pu| {
            pu.bar_chart(BarChart::new("samples", bars).color(Color32::from_rgb(110, 170, 255)));
            for (m, name) in [(t.term.min, "min"), (t.term.max, "max")] {
                if let Some(m) = m {
                    pu.vline(VLine::new(name, m).color(RED));
                }
            }
        });
    let outside = s.outside.map_or("no limits".into(), |o| {
        format!("{}% outside", display::fixed(100.0 * o, 1))
    });
    ui.label(
        RichText::new(format!(
            "mean {} · std {} · p1 {} · p99 {} · {outside}",
            display::fixed(s.mean, 4),
            display::fixed(s.std, 4),
            display::fixed(s.p01, 4),
            display::fixed(s.p99, 4),
        ))
        .monospace()
        .small(),
    );
    ui.label(RichText::new(contributors(t, r)).small().weak());
}

/// `most from UCA3.z 41%, LCA3.z 22%, TR1.z 9%`: the coordinates with the largest shares of
/// the term's first-order variance.
pub fn contributors(t: &TermScatter, r: &ToleranceResult) -> String {
    let parts: Vec<String> = t
        .spread
        .contributions
        .iter()
        .take(3)
        .map(|c| {
            format!(
                "{} {}%",
                r.coordinates[c.coordinate],
                display::fixed(100.0 * c.share, 0)
            )
        })
        .collect();
    if parts.is_empty() {
        "no coordinate moves it (to first order)".into()
    } else {
        format!("most from {}", parts.join(", "))
    }
}
