//! The car table: the car-level values of the position drawn, each wheel's camber, toe and
//! travel, and the roll and pitch balance at the reference — the library's numbers, rounded.

use super::LoadedCar;
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_car::{CarPosition, PitchBalance, RollBalance, WHEELS};
use hardpoint_characteristics::display;

/// A value with `decimals` decimals, `—` where it is undefined (as the corner table shows).
pub fn fmt(v: Option<f64>, decimals: usize) -> String {
    match v.filter(|v| v.is_finite()) {
        Some(v) => display::fixed(v, decimals),
        None => "—".to_string(),
    }
}

/// One row: name, value, unit and what it is.
type Row = (&'static str, String, &'static str, &'static str);

/// The car-level rows of `pos`.
pub fn position_rows(pos: &CarPosition) -> Vec<Row> {
    let [rc_f, rc_r] = pos.roll_centre_height;
    vec![
        (
            "road-wheel angle FL",
            fmt(Some(pos.road_wheel_angle[0]), 3),
            "deg",
            "steer angle about the body vertical, + front of the wheel to the left",
        ),
        (
            "road-wheel angle FR",
            fmt(Some(pos.road_wheel_angle[1]), 3),
            "deg",
            "steer angle about the body vertical, + front of the wheel to the left",
        ),
        (
            "Ackermann",
            fmt(pos.ackermann, 1),
            "%",
            "100 (δi − δo) / (δi,ideal − δo): 100 ideal, 0 parallel, < 0 anti",
        ),
        (
            "steering ratio",
            fmt(pos.steering_ratio, 2),
            ":1",
            "d(steering wheel) / d(mean road-wheel angle)",
        ),
        (
            "turning radius",
            fmt(pos.turning_radius, 3),
            "m",
            "of the outer front contact patch about the turn centre on the rear axle line",
        ),
        ("rack", fmt(Some(pos.rack), 2), "mm", "+ towards the right"),
        (
            "roll centre height front",
            fmt(rc_f, 1),
            "mm",
            "above the front axle's ground line",
        ),
        (
            "roll centre height rear",
            fmt(rc_r, 1),
            "mm",
            "above the rear axle's ground line",
        ),
        (
            "roll axis under CG",
            fmt(pos.roll_axis_height_at_cg, 1),
            "mm",
            "height of the line through both roll centres at the CG",
        ),
    ]
}

/// The roll-balance rows.
pub fn roll_rows(r: &RollBalance) -> Vec<Row> {
    vec![
        (
            "roll stiffness front",
            fmt(r.roll_stiffness[0], 1),
            "Nm/deg",
            "springs and bar, tyres in series",
        ),
        (
            "roll stiffness rear",
            fmt(r.roll_stiffness[1], 1),
            "Nm/deg",
            "springs and bar, tyres in series",
        ),
        (
            "roll gradient",
            fmt(r.roll_gradient, 3),
            "deg/g",
            "steady-state body roll per g of lateral acceleration",
        ),
        (
            "LLTD front",
            fmt(r.lltd_front, 1),
            "%",
            "front share of the lateral load transfer",
        ),
        (
            "sprung mass",
            fmt(Some(r.sprung_mass), 1),
            "kg",
            "the car less its unsprung masses",
        ),
    ]
}

/// The pitch-balance rows.
pub fn pitch_rows(p: &PitchBalance) -> Vec<Row> {
    vec![
        (
            "anti-dive front",
            fmt(p.anti_dive_front, 1),
            "%",
            "in braking",
        ),
        (
            "anti-rise front",
            fmt(p.anti_rise_front, 1),
            "%",
            "in traction",
        ),
        (
            "anti-squat rear",
            fmt(p.anti_squat_rear, 1),
            "%",
            "in traction",
        ),
        (
            "anti-lift rear",
            fmt(p.anti_lift_rear, 1),
            "%",
            "in braking",
        ),
        (
            "pitch gradient braking",
            fmt(p.pitch_gradient_braking, 3),
            "deg/g",
            "nose down per g of braking",
        ),
        (
            "pitch gradient traction",
            fmt(p.pitch_gradient_traction, 3),
            "deg/g",
            "nose up per g of traction",
        ),
    ]
}

/// Each wheel's rows `[camber, toe, travel]`, with the values of `[FL, FR, RL, RR]`.
pub fn wheel_rows(pos: &CarPosition) -> Vec<(&'static str, [String; 4], &'static str)> {
    let of = |f: &dyn Fn(usize) -> f64, d| std::array::from_fn(|i| fmt(Some(f(i)), d));
    let c = |i: usize| pos.wheels[i].characteristics;
    vec![
        ("camber", of(&|i| c(i).camber, 3), "deg"),
        ("toe", of(&|i| c(i).toe, 3), "deg"),
        ("travel", of(&|i| pos.wheels[i].travel, 2), "mm"),
    ]
}

/// The widths of the name and value columns, the same in every section so they line up.
const NAME_WIDTH: f32 = 180.0;
const VALUE_WIDTH: f32 = 80.0;
/// A row as tall as its text (no widgets to click in it), so the table fits at 1280×800.
const ROW_HEIGHT: f32 = 16.0;

fn rows(ui: &mut Ui, id: &str, rows: &[Row]) {
    egui::Grid::new(id)
        .num_columns(3)
        .striped(true)
        .min_row_height(ROW_HEIGHT)
        .spacing([14.0, 2.0])
        .show(ui, |ui| {
            for (name, value, unit, help) in rows {
                let size = egui::vec2(NAME_WIDTH, ROW_HEIGHT);
                ui.allocate_ui_with_layout(
                    size,
                    egui::Layout::left_to_right(egui::Align::Center),
                    |ui| {
                        ui.set_min_width(NAME_WIDTH);
                        ui.label(*name).on_hover_text(*help);
                    },
                );
                let size = egui::vec2(VALUE_WIDTH, size.y);
                ui.allocate_ui_with_layout(
                    size,
                    egui::Layout::right_to_left(egui::Align::Center),
                    |ui| {
                        ui.set_min_width(VALUE_WIDTH);
                        ui.label(RichText::new(value).monospace());
                    },
                );
                ui.label(RichText::new(*unit).color(Color32::from_gray(160)));
                ui.end_row();
            }
        });
}

fn heading(ui: &mut Ui, text: &str) {
    ui.add_space(6.0);
    ui.label(RichText::new(text).strong());
}

/// Draws the table of `loaded` at `pos` (the position drawn).
pub(crate) fn show(ui: &mut Ui, loaded: &LoadedCar, pos: &CarPosition) {
    heading(ui, "Position");
    rows(ui, "car-position", &position_rows(pos));
    heading(ui, "Wheels (each in its corner's terms)");
    egui::Grid::new("car-wheels")
        .num_columns(6)
        .striped(true)
        .min_row_height(ROW_HEIGHT)
        .spacing([14.0, 2.0])
        .show(ui, |ui| {
            ui.label("");
            for w in WHEELS {
                ui.label(RichText::new(w).strong());
            }
            ui.label("");
            ui.end_row();
            for (name, values, unit) in wheel_rows(pos) {
                ui.label(name);
                for v in values {
                    ui.label(RichText::new(v).monospace());
                }
                ui.label(RichText::new(unit).color(Color32::from_gray(160)));
                ui.end_row();
            }
        });
    heading(ui, "Roll balance (reference)");
    match &loaded.roll {
        Ok(r) => rows(ui, "car-roll", &roll_rows(r)),
        Err(e) => error(ui, e),
    }
    heading(ui, "Pitch balance (reference)");
    match &loaded.pitch {
        Ok(p) => rows(ui, "car-pitch", &pitch_rows(p)),
        Err(e) => error(ui, e),
    }
}

fn error(ui: &mut Ui, e: &str) {
    ui.label(RichText::new(format!("✖ {e}")).color(Color32::from_rgb(255, 110, 100)));
}
