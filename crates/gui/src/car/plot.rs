//! The Ackermann curve: Ackermann and both front road-wheel angles against the steering-wheel
//! angle, each point [`Car::steering`] (the car at rest), drawn as the Curves view draws.

use crate::plots::{X_GAP, Y_GAP, grid_spacer};
use crate::scene::colors;
use eframe::egui::{Color32, RichText, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};
use hardpoint_car::Car;
use hardpoint_characteristics::display::tick_label;

/// The steering-wheel range of the curve and of the slider: ± this (deg).
pub const STEERING_RANGE: f64 = 150.0;

/// The curve's step of steering-wheel angle (deg).
pub const STEERING_STEP: f64 = 2.5;

/// One steering-wheel angle of the curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// Steering-wheel angle (deg, positive = a left turn).
    pub steering_wheel: f64,
    /// Road-wheel angles `[FL, FR]` (deg, positive = front of the wheel to the left).
    pub road_wheel_angle: [f64; 2],
    /// Ackermann (%); `None` with the steering wheel at 0.
    pub ackermann: Option<f64>,
}

/// The curve over ±[`STEERING_RANGE`] in steps of [`STEERING_STEP`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AckermannCurve {
    /// The angles that assemble, in order.
    pub points: Vec<CurvePoint>,
    /// Why the angles that do not assemble do not (the first one, and how many).
    pub missing: Option<(String, usize)>,
}

impl AckermannCurve {
    /// The curve of `car`.
    pub fn of(car: &Car) -> AckermannCurve {
        let n = (2.0 * STEERING_RANGE / STEERING_STEP).round() as i64;
        let mut curve = AckermannCurve::default();
        for i in 0..=n {
            let sw = -STEERING_RANGE + i as f64 * STEERING_STEP;
            match car.steering(sw) {
                Ok(p) => curve.points.push(CurvePoint {
                    steering_wheel: sw,
                    road_wheel_angle: p.road_wheel_angle,
                    ackermann: p.ackermann,
                }),
                Err(e) => match &mut curve.missing {
                    Some((_, count)) => *count += 1,
                    None => curve.missing = Some((format!("{sw}°: {e}"), 1)),
                },
            }
        }
        curve
    }

    /// The runs of Ackermann between the angles where it is undefined (straight ahead).
    fn ackermann_runs(&self) -> Vec<Vec<[f64; 2]>> {
        let mut runs = vec![vec![]];
        for p in &self.points {
            match p.ackermann.filter(|a| a.is_finite()) {
                Some(a) => runs
                    .last_mut()
                    .expect("one run")
                    .push([p.steering_wheel, a]),
                None => runs.push(vec![]),
            }
        }
        runs.retain(|r| !r.is_empty());
        runs
    }
}

const FL: Color32 = Color32::from_rgb(78, 155, 245);
const FR: Color32 = Color32::from_rgb(245, 166, 35);
const X_LABEL: &str = "steering wheel (deg, + left turn)";

/// Draws the curve's two plots side by side, the steering wheel at `now` marked.
pub(crate) fn show(ui: &mut Ui, curve: &AckermannCurve, now: f64) {
    ui.label(
        RichText::new(format!(
            "Ackermann curve: the car at rest (no heave, roll or pitch), every {STEERING_STEP}° of steering wheel"
        ))
        .small()
        .color(Color32::from_gray(170)),
    );
    if let Some((first, count)) = &curve.missing {
        ui.label(
            RichText::new(format!(
                "{count} steering-wheel angles do not assemble, first at {first}"
            ))
            .color(Color32::from_rgb(255, 200, 90)),
        );
    }
    let spacing = ui.spacing().item_spacing;
    let w = ((ui.available_width() - spacing.x) / 2.0).max(200.0);
    let h = ui.available_height().max(120.0);
    let plot = |id: &'static str, y_label: &'static str| {
        Plot::new(id)
            .width(w)
            .height(h)
            .x_grid_spacer(grid_spacer(w, X_GAP))
            .y_grid_spacer(grid_spacer(h, Y_GAP))
            .x_axis_formatter(|mark, _| tick_label(mark.value, mark.step_size))
            .y_axis_formatter(|mark, _| tick_label(mark.value, mark.step_size))
            .x_axis_label(X_LABEL)
            .y_axis_label(y_label)
            .allow_scroll(false)
    };
    let marker =
        || VLine::new("steering wheel now", now).color(colors::SELECTED.gamma_multiply(0.6));
    ui.horizontal(|ui| {
        plot("car-ackermann", "Ackermann (%)").show(ui, |p| {
            for (i, run) in curve.ackermann_runs().into_iter().enumerate() {
                p.line(
                    Line::new("Ackermann", PlotPoints::from(run))
                        .color(colors::RC)
                        .width(2.0)
                        .id(("ackermann", i)),
                );
            }
            p.vline(marker());
        });
        plot("car-road-wheel", "road-wheel angle (deg, + left)")
            .legend(Legend::default().position(egui_plot::Corner::LeftTop))
            .show(ui, |p| {
                for (i, (name, color)) in [("FL", FL), ("FR", FR)].into_iter().enumerate() {
                    let pts: Vec<[f64; 2]> = curve
                        .points
                        .iter()
                        .map(|c| [c.steering_wheel, c.road_wheel_angle[i]])
                        .collect();
                    p.line(
                        Line::new(name, PlotPoints::from(pts))
                            .color(color)
                            .width(2.0)
                            .id(("road-wheel", i)),
                    );
                }
                p.vline(marker());
            });
    });
}
