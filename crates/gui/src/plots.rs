//! The curves view: chosen characteristics against travel or steer, the current pose marked,
//! a pinned baseline overlaid, and the roll+steer check of the outer wheel's camber.

use crate::analysis::{self, CamberCheck, Ranges, XAxis};
use crate::chrome::Chrome;
use crate::computed::Computed;
use crate::document::Document;
use crate::files::{self, Dialog, Purpose};
use crate::scene::colors;
use crate::view_state::ViewState;
use crate::workspace::Workspace;
use eframe::egui::{self, Color32, RichText, Ui};
use egui_plot::{GridInput, GridMark, HLine, Legend, Line, LineStyle, Plot, Points, VLine};
use hardpoint_characteristics::curves::{Key, Quantity};
use hardpoint_characteristics::display::tick_label;
use hardpoint_characteristics::{Characteristic, RideCharacteristic};
use hardpoint_kinematics::Mode;

const CURRENT: Color32 = Color32::from_rgb(78, 155, 245);
const BASELINE: Color32 = Color32::from_rgb(190, 190, 190);
/// The damper's stroke limits on the damper-length curve.
const STROKE_LIMIT: Color32 = Color32::from_rgb(230, 120, 90);

/// Draws the curves view of `workspace`'s document (and its baseline) with the choices of
/// `view` and the outer-wheel camber check `camber` (once it has been computed).
pub(crate) fn show(
    ui: &mut Ui,
    workspace: &mut Workspace,
    view: &mut ViewState,
    computed: &mut Computed,
    camber: Option<&CamberCheck>,
    chrome: &mut Chrome,
) {
    egui::Panel::right("curve-choice")
        .resizable(false)
        .default_size(230.0)
        .show(ui, |ui| curve_choice(ui, workspace, view, chrome));
    egui::CentralPanel::default().show(ui, |ui| {
        let doc = workspace.doc();
        camber_banner(ui, doc, view.ranges(doc), camber);
        plots(ui, workspace, view, computed);
    });
}

/// The banner of the outer-wheel camber check over the roll+steer grid of `r`.
fn camber_banner(ui: &mut Ui, doc: &Document, r: Ranges, camber: Option<&CamberCheck>) {
    let (text, color) = if doc.model.susp.analysis.mode != Mode::Roll {
        (
            "Outer-wheel camber check: switch the analysis mode to roll to run it.".to_string(),
            Color32::from_gray(170),
        )
    } else {
        match camber {
            None => (
                "Checking the outer wheel's camber over the roll+steer grid…".to_string(),
                Color32::from_gray(170),
            ),
            Some(CamberCheck::Done {
                outer: Some(o),
                solved,
                requested,
                ..
            }) => {
                let grid = format!(
                    "travel 0…{:.0} mm × steer ±{:.0} mm, {} outer-wheel poses of {solved}/{requested} solved",
                    r.travel, r.steer, o.poses
                );
                if o.is_positive() {
                    (
                        format!(
                            "⚠ The outer wheel's camber turns positive: {:+.3}° at travel {:.1} mm, steer {:+.1} mm ({grid}).",
                            o.max.camber, o.max.travel, o.max.steer
                        ),
                        Color32::from_rgb(255, 200, 90),
                    )
                } else {
                    (
                        format!(
                            "✔ The outer wheel keeps negative camber: at most {:+.3}° at travel {:.1} mm, steer {:+.1} mm ({grid}).",
                            o.max.camber, o.max.travel, o.max.steer
                        ),
                        Color32::from_rgb(140, 220, 140),
                    )
                }
            }
            Some(CamberCheck::Done {
                outer: None,
                first_end,
                ..
            }) => (
                format!(
                    "No outer-wheel pose of the roll+steer grid assembles{}",
                    first_end.map(|e| format!(": {e}")).unwrap_or_default()
                ),
                Color32::from_rgb(255, 110, 100),
            ),
            Some(CamberCheck::NotRoll) => (String::new(), Color32::GRAY),
        }
    };
    ui.label(RichText::new(text).color(color));
    ui.add_space(4.0);
}

/// The x-axis, the baseline and the characteristics to plot.
fn curve_choice(ui: &mut Ui, workspace: &mut Workspace, view: &mut ViewState, chrome: &mut Chrome) {
    ui.heading("Curves");
    ui.horizontal(|ui| {
        ui.label("against");
        ui.selectable_value(&mut view.x_axis, XAxis::Travel, "travel");
        ui.selectable_value(&mut view.x_axis, XAxis::Steer, "steer");
    });
    ui.separator();
    ui.label(RichText::new("Baseline").strong());
    match workspace.baseline() {
        Some(b) => {
            ui.label(RichText::new(&b.name).color(BASELINE));
        }
        None => {
            ui.label(
                RichText::new("none: pin one to compare (e.g. last year's car)")
                    .small()
                    .color(Color32::from_gray(160)),
            );
        }
    }
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("📌 Pin current")
            .on_hover_text("keep the current design as the baseline")
            .clicked()
        {
            workspace.pin_current(chrome);
        }
        if ui
            .button("Load…")
            .on_hover_text("a suspension file as the baseline")
            .clicked()
        {
            let dir = files::start_dir(workspace.doc());
            chrome.open_dialog(Dialog::file(Purpose::Baseline, dir, None));
        }
        if workspace.baseline().is_some() && ui.button("Clear").clicked() {
            workspace.clear_baseline();
        }
    });
    ui.separator();
    ui.label(RichText::new("Characteristics").strong());
    let axle = workspace.doc().model.susp.axle;
    egui::ScrollArea::vertical()
        .id_salt("curve-choice-scroll")
        .show(ui, |ui| {
            // The ride characteristics only for a suspension with an actuation or bar.
            let ride = workspace.doc().model.analyser.ride_model().is_some();
            let keys = Characteristic::ALL
                .map(Key::Characteristic)
                .into_iter()
                .chain(Quantity::ALL.map(Key::Derived))
                .chain(
                    RideCharacteristic::ALL
                        .map(Key::Ride)
                        .into_iter()
                        .filter(|_| ride),
                );
            for k in keys {
                if k == Key::Derived(Quantity::RollAngle) {
                    ui.separator();
                    ui.label(RichText::new("Derived (gradients)").strong());
                }
                if k == Key::Ride(RideCharacteristic::ALL[0]) {
                    ui.separator();
                    ui.label(RichText::new("Ride (actuation and bar)").strong());
                }
                let mut on = view.plotted.contains(&k);
                if ui
                    .checkbox(&mut on, format!("{} ({})", k.label(axle), k.unit()))
                    .changed()
                {
                    if on {
                        view.plotted.push(k);
                    } else {
                        view.plotted.retain(|p| *p != k);
                    }
                }
            }
        });
}

/// One plot per chosen characteristic, the baseline's curve under the current design's.
fn plots(ui: &mut Ui, workspace: &Workspace, view: &ViewState, computed: &mut Computed) {
    let doc = workspace.doc();
    if view.plotted.is_empty() {
        ui.label("Choose characteristics on the right.");
        return;
    }
    let axis = view.x_axis;
    let x_now = match axis {
        XAxis::Travel => view.motion.travel,
        XAxis::Steer => view.motion.steer,
    };
    let now = computed.current_column();
    let plotted = view.plotted.clone();
    let axle = doc.model.susp.axle;
    let current_name = doc.title();
    let sweep = computed.sweep(doc, view).clone();
    let baseline = computed
        .baseline_sweep(workspace.baseline(), doc, view)
        .cloned();
    let baseline_name = workspace.baseline().map(|b| b.name.clone());
    for e in &sweep.ends {
        ui.label(
            RichText::new(format!("The curve is shorter than the range: {e}"))
                .color(Color32::from_rgb(255, 200, 90)),
        );
    }
    let n = plotted.len();
    let cols = if n > 3 { 2 } else { 1 };
    let rows = n.div_ceil(cols);
    let spacing = ui.spacing().item_spacing;
    let h = ((ui.available_height() - spacing.y * rows as f32) / rows as f32).max(150.0);
    let w = ((ui.available_width() - spacing.x * (cols as f32 - 1.0)) / cols as f32).max(200.0);
    let stroke = doc
        .model
        .analyser
        .ride_model()
        .and_then(|r| r.damper_length);
    let plot_one = |ui: &mut Ui, k: Key| {
        let title = format!("{} ({})", k.label(axle), k.unit());
        let mut plot = Plot::new(("curve", k.key()));
        if baseline.is_some() {
            plot = plot.legend(Legend::default().position(egui_plot::Corner::LeftTop));
        }
        plot.width(w)
            .height(h)
            // Labels every 1-2-5 step that leaves room for them: the default powers of
            // ten labelled only 0 on a ±30 mm travel axis, and camber only at whole degrees.
            .x_grid_spacer(grid_spacer(w, X_GAP))
            .y_grid_spacer(grid_spacer(h, Y_GAP))
            // Each label with the decimals of its own step: egui_plot's default rounds
            // the decimals of log10(step), so the 0.5 steps of a ±1 mm axis read
            // "1, 0, 0, -0, -1".
            .x_axis_formatter(|mark, _| tick_label(mark.value, mark.step_size))
            .y_axis_formatter(|mark, _| tick_label(mark.value, mark.step_size))
            .x_axis_label(axis.label())
            .y_axis_label(title)
            .allow_scroll(false)
            .show(ui, |p| {
                for (i, run) in analysis::runs(&sweep, k).into_iter().enumerate() {
                    p.line(
                        Line::new(current_name.clone(), run)
                            .color(CURRENT)
                            .width(2.0)
                            .id(("cur", k.key(), i)),
                    );
                }
                if let (Some(b), Some(name)) = (&baseline, &baseline_name) {
                    for (i, run) in analysis::runs(b, k).into_iter().enumerate() {
                        p.line(
                            Line::new(name.clone(), run)
                                .color(BASELINE)
                                .style(LineStyle::dashed_loose())
                                .width(1.5)
                                .id(("base", k.key(), i)),
                        );
                    }
                }
                p.vline(
                    VLine::new("current pose", x_now).color(colors::SELECTED.gamma_multiply(0.6)),
                );
                if k == Key::Ride(RideCharacteristic::DamperLength)
                    && let Some((compressed, extended)) = stroke
                {
                    for (name, y) in [
                        ("fully compressed", compressed),
                        ("fully extended", extended),
                    ] {
                        p.hline(
                            HLine::new(name, y)
                                .color(STROKE_LIMIT)
                                .style(LineStyle::dashed_dense()),
                        );
                    }
                }
                if let Some(y) = now
                    .as_ref()
                    .and_then(|c| analysis::column_value(c, k))
                    .filter(|y| y.is_finite())
                {
                    p.points(
                        Points::new("current pose", vec![[x_now, y]])
                            .color(colors::SELECTED)
                            .radius(5.0),
                    );
                }
            });
    };
    egui::ScrollArea::vertical()
        .id_salt("plots-scroll")
        .show(ui, |ui| {
            for row in plotted.chunks(cols) {
                ui.horizontal(|ui| {
                    for &k in row {
                        plot_one(ui, k);
                    }
                });
            }
        });
}

/// The least distance in points between labelled ticks of the x and y axes; a little more than
/// egui_plot's own minimum (60 and 20 points), at which it starts fading labels in.
pub(crate) const X_GAP: f64 = 70.0;
pub(crate) const Y_GAP: f64 = 30.0;

/// The grid of an axis `length` points long: [`nice_steps`] of the visible span.
pub(crate) fn grid_spacer(length: f32, gap: f64) -> impl Fn(GridInput) -> Vec<GridMark> {
    egui_plot::uniform_grid_spacer(move |input| {
        nice_steps(input.bounds.1 - input.bounds.0, length, gap)
    })
}

/// Grid steps `[fine, medium, labelled]` for an axis spanning `span` over `length` points: the
/// labelled step is the smallest of 1, 2, 5 × 10ⁿ that puts its ticks at least `gap` points
/// apart (egui_plot labels x ticks 60 points or more apart, y ticks 20).
fn nice_steps(span: f64, length: f32, gap: f64) -> [f64; 3] {
    let min_step = (span.abs() * gap / f64::from(length.max(1.0))).max(f64::MIN_POSITIVE);
    let p = 10f64.powf(min_step.log10().floor());
    let large = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= min_step)
        .unwrap_or(10.0 * p);
    [large / 10.0, large / 2.0, large]
}

#[cfg(test)]
mod tests {
    use super::{GridInput, X_GAP, Y_GAP, grid_spacer, nice_steps, tick_label};
    use hardpoint_characteristics::display::step_decimals;

    /// The labels egui_plot draws on an axis showing `bounds` over `length` points: the marks
    /// of the plot's grid whose step is more than `min_spacing` points (egui_plot's
    /// `label_spacing.min`) apart, formatted as the plot formats them;
    /// each must read back as its tick's value.
    fn axis_labels(bounds: (f64, f64), length: f32, gap: f64, min_spacing: f64) -> Vec<String> {
        let per_point = (bounds.1 - bounds.0) / f64::from(length);
        grid_spacer(length, gap)(GridInput {
            bounds,
            base_step_size: per_point,
        })
        .into_iter()
        .filter(|m| m.step_size / per_point > min_spacing)
        .map(|m| {
            let label = tick_label(m.value, m.step_size);
            let read = label.parse::<f64>().unwrap_or(f64::NAN);
            assert!(
                (read - m.value).abs() < 1e-9 * m.step_size.max(1.0),
                "`{label}` for a tick at {} (step {})",
                m.value,
                m.step_size
            );
            label
        })
        .collect()
    }

    /// Consecutive labels differ and none is `-0`.
    fn check_labels(labels: &[String], what: &str) {
        assert!(!labels.is_empty(), "{what}: no labels");
        for l in labels {
            let minus_zero = l
                .strip_prefix(['-', '\u{2212}'])
                .is_some_and(|rest| rest.trim_matches(['0', '.']).is_empty());
            assert!(!minus_zero, "{what}: `{l}` in {labels:?}");
        }
        for pair in labels.windows(2) {
            assert_ne!(pair[0], pair[1], "{what}: repeated label in {labels:?}");
        }
    }

    #[test]
    fn tick_labels_carry_the_decimals_of_their_step() {
        let labels = |from: f64, to: f64, step: f64| -> Vec<String> {
            let n = ((to - from) / step).round() as i32;
            (0..=n)
                .map(|i| tick_label(from + f64::from(i) * step, step))
                .collect()
        };
        assert_eq!(labels(0.0, 0.4, 0.1), ["0", "0.1", "0.2", "0.3", "0.4"]);
        assert_eq!(
            labels(-1.5, 1.5, 0.5),
            ["-1.5", "-1.0", "-0.5", "0", "0.5", "1.0", "1.5"]
        );
        assert_eq!(
            labels(-0.04, 0.04, 0.02),
            ["-0.04", "-0.02", "0", "0.02", "0.04"]
        );
        assert_eq!(labels(-40.0, 40.0, 20.0), ["-40", "-20", "0", "20", "40"]);
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(-1e-17, 0.1), "0");
        assert_eq!(tick_label(0.30000000000000004, 0.1), "0.3");
        assert_eq!(tick_label(0.75, 0.25), "0.75");
        for (step, d) in [
            (20.0, 0),
            (1.0, 0),
            (0.5, 1),
            (0.2, 1),
            (0.02, 2),
            (0.25, 2),
            (5e-4, 4),
        ] {
            assert_eq!(step_decimals(step), d, "step {step}");
        }
    }

    #[test]
    fn axis_labels_of_small_ranges_are_distinct_and_never_minus_zero() {
        // The half-track change of VulpesR (−5 … +1 mm) on a plot 340 points high: the 0.5 mm
        // ticks between the labelled whole millimetres are far enough apart to be labelled.
        let half_track = axis_labels((-5.3, 1.3), 340.0, Y_GAP, 20.0);
        check_labels(&half_track, "half-track");
        assert!(half_track.contains(&"-0.5".to_string()), "{half_track:?}");
        for bounds in [
            (0.0, 0.4),
            (-1.5, 1.5),
            (-5.3, 1.3),
            (-0.083, 0.052),
            (-2.7, -0.9),
            (8.0, 57.0),
            (-0.0004, 0.0003),
        ] {
            for length in (150..=700).step_by(10) {
                let length = length as f32;
                check_labels(
                    &axis_labels(bounds, length, Y_GAP, 20.0),
                    &format!("y {bounds:?} over {length}"),
                );
                check_labels(
                    &axis_labels(bounds, 2.0 * length, X_GAP, 60.0),
                    &format!("x {bounds:?} over {}", 2.0 * length),
                );
            }
        }
    }

    #[test]
    fn nice_steps_label_a_travel_axis_every_20_mm() {
        // ±30 mm (plus margins) over 290 points: 70 points are 15.6 mm, so 20 mm.
        assert_eq!(nice_steps(66.0, 290.0, X_GAP), [2.0, 10.0, 20.0]);
        // Wider plot: 10 mm; the steer axis of ±20 mm: 10 mm on 400 points, 20 on 300.
        assert_eq!(nice_steps(66.0, 600.0, 70.0), [1.0, 5.0, 10.0]);
        assert_eq!(nice_steps(44.0, 400.0, 70.0), [1.0, 5.0, 10.0]);
        assert_eq!(nice_steps(44.0, 300.0, 70.0), [2.0, 10.0, 20.0]);
        // Camber from −2.7° to −0.9° over 270 points, 30 apart: every 0.2°.
        assert_eq!(nice_steps(1.8, 270.0, 30.0)[2], 0.2);
        // Degenerate inputs give positive, finite steps.
        for s in nice_steps(0.0, 0.0, 70.0) {
            assert!(s > 0.0 && s.is_finite());
        }
    }
}
