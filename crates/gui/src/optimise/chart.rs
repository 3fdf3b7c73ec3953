//! The view's charts: the best feasible objective over time and a term's bell.

use super::Tick;
use eframe::egui::{self, Color32, RichText, Ui};
use egui_plot::{Line, Plot, PlotPoints};
use hardpoint_optim::{Term, bell};

/// The best feasible objective of `ticks` over time, from zero.
pub(super) fn best_over_time(ui: &mut Ui, ticks: &[Tick]) {
    ui.label(RichText::new("Best feasible objective over time").strong());
    let pts = best_steps(ticks);
    let ymax = pts.iter().map(|p| p[1]).fold(0.0, f64::max);
    let xmax = pts.iter().map(|p| p[0]).fold(1.0, f64::max);
    Plot::new("best-over-time")
        .height(120.0)
        .include_x(0.0)
        .include_x(xmax)
        .include_y(0.0)
        .include_y(ymax * 1.05)
        .auto_bounds(egui::Vec2b::TRUE)
        .x_axis_label("s")
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .show(ui, |pu| {
            if !pts.is_empty() {
                pu.line(Line::new("best", PlotPoints::from(pts)).allow_band(false));
            }
        });
}

/// The best feasible objective over time as a staircase, without repeated points (a
/// zero-length segment upsets the line tessellation).
pub fn best_steps(ticks: &[Tick]) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = vec![];
    for t in ticks {
        let Some(b) = t.best_feasible else { continue };
        match pts.last().copied() {
            None => pts.push([t.elapsed_s, b]),
            Some([_, prev]) if b < prev => {
                pts.push([t.elapsed_s, prev]);
                pts.push([t.elapsed_s, b]);
            }
            Some(_) => {}
        }
    }
    if let (Some(&[x, y]), Some(t)) = (pts.last(), ticks.last())
        && t.elapsed_s > x
    {
        pts.push([t.elapsed_s, y]);
    }
    pts.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-12);
    pts
}

/// The bell of a term (thesis Fig. 25) with its limits.
pub(super) fn bell_plot(ui: &mut Ui, t: &Term) {
    let Some(target) = t.target else {
        ui.label(RichText::new(format!("{}: no target (constraint only)", t.label())).weak());
        return;
    };
    let span = (t.width.max(1e-6)).powf(1.0 / t.flatness.max(1e-3)) * 3.0;
    let lo = t.min.map_or(target - span, |m| m.min(target - span));
    let hi = t.max.map_or(target + span, |m| m.max(target + span));
    let pts: Vec<[f64; 2]> = (0..=200)
        .map(|i| {
            let x = lo + (hi - lo) * f64::from(i) / 200.0;
            [x, bell(x, target, t.width, t.flatness)]
        })
        .collect();
    // |x − t| written with the sign of t folded in: |x + 2.65|, not |x − -2.65|.
    let shift = if target < 0.0 {
        format!("+ {}", -target)
    } else {
        format!("− {target}")
    };
    ui.label(
        RichText::new(format!(
            "{}: exp(−|x {shift}|^{} / {})",
            t.label(),
            t.flatness,
            t.width
        ))
        .small(),
    );
    // As wide as the visible part of the panel from here (the terms table above may make the
    // scrolled content wider than the panel).
    let visible = (ui.clip_rect().right() - ui.cursor().left() - 8.0).max(160.0);
    Plot::new("bell-plot")
        .width(visible.min(ui.available_width()))
        .height(140.0)
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .include_y(0.0)
        .include_y(1.05)
        .show(ui, |pu| {
            pu.line(Line::new("bell", PlotPoints::from(pts)));
            for (m, name) in [(t.min, "min"), (t.max, "max")] {
                if let Some(m) = m {
                    pu.vline(
                        egui_plot::VLine::new(name, m).color(Color32::from_rgb(255, 110, 100)),
                    );
                }
            }
        });
}
