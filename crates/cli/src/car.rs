//! `hardpoint analyze CAR.toml`: the car's steering at steering-wheel angles and its roll
//! balance.

use crate::args::Values;
use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt};
use hardpoint_car::{Car, CarFile, RollBalance, Steering};
use hardpoint_characteristics::Characteristic;
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::Path;

/// Steering-wheel angles when none are given (deg).
const DEFAULT_ANGLES: [f64; 5] = [-90.0, -45.0, 0.0, 45.0, 90.0];

/// Runs the car analysis of `path` at the steering-wheel angles `angles`.
pub fn run(
    path: &Path,
    angles: Option<&Values>,
    format: Format,
    out: Option<&Path>,
) -> Result<(), CliError> {
    let file = path.display().to_string();
    let car =
        Car::new(CarFile::load(path)?).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let angles = angles.map_or(DEFAULT_ANGLES.to_vec(), |v| v.0.clone());
    let positions = angles
        .iter()
        .map(|&a| {
            car.steering(a)
                .map_err(|e| CliError::input(format!("{file}: steering wheel {a}°: {e}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let roll = car
        .roll_balance()
        .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let text = match format {
        Format::Table => table(&car, &positions, &roll),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&car, &positions, &roll))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        Format::Csv => csv(&positions)?,
    };
    output::emit(out, &text)
}

/// The steering rows: key, label, unit, value of a position, decimals.
type SteeringRow = (
    &'static str,
    &'static str,
    &'static str,
    fn(&Steering) -> Option<f64>,
    usize,
);

const STEERING_ROWS: [SteeringRow; 6] = [
    ("rack", "rack displacement", "mm", |s| Some(s.rack), 2),
    (
        "road_wheel_angle_fl",
        "road-wheel angle FL",
        "deg",
        |s| Some(s.road_wheel_angle[0]),
        3,
    ),
    (
        "road_wheel_angle_fr",
        "road-wheel angle FR",
        "deg",
        |s| Some(s.road_wheel_angle[1]),
        3,
    ),
    ("ackermann", "Ackermann", "%", |s| s.ackermann, 1),
    (
        "steering_ratio",
        "steering ratio",
        "deg/deg",
        |s| s.steering_ratio,
        3,
    ),
    (
        "turning_radius",
        "turning radius (outer front)",
        "m",
        |s| s.turning_radius,
        3,
    ),
];

/// The front wheels' characteristics shown in the table (JSON has all).
const WHEEL_ROWS: [Characteristic; 5] = [
    Characteristic::Camber,
    Characteristic::Toe,
    Characteristic::Caster,
    Characteristic::Kingpin,
    Characteristic::ScrubRadius,
];

fn table(car: &Car, positions: &[Steering], roll: &RollBalance) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} — wheelbase {} mm, tracks {} / {} mm; rack {} mm per steering-wheel turn",
        car.file.name.as_deref().unwrap_or("car"),
        fixed(car.wheelbase(), 1),
        fixed(car.front.track(), 1),
        fixed(car.rear.track(), 1),
        fixed(car.file.rack_ratio, 1)
    );
    let (w, c) = (30, 11);
    let _ = write!(out, "{:<w$} {:<8}", "steering wheel (deg)", "");
    for p in positions {
        let _ = write!(out, "{:>c$}", fixed(p.steering_wheel, 1));
    }
    out.push('\n');
    for (_, label, unit, f, d) in STEERING_ROWS {
        let _ = write!(out, "{label:<w$} {unit:<8}");
        for p in positions {
            let _ = write!(out, "{:>c$}", fixed_opt(f(p), d, "—"));
        }
        out.push('\n');
    }
    for (i, wheel) in ["FL", "FR"].iter().enumerate() {
        for ch in WHEEL_ROWS {
            let label = format!("{} {wheel}", ch.label(car.front.suspension.axle));
            let _ = write!(out, "{label:<w$} {:<8}", ch.unit());
            for p in positions {
                let v = p.wheels[i].characteristics.get(ch);
                let _ = write!(out, "{:>c$}", fixed_opt(v, 3, "—"));
            }
            out.push('\n');
        }
    }
    let _ = writeln!(
        out,
        "\nroll balance (at rest, the car's mass and CG; Milliken ch. 18):"
    );
    for (key, unit, v, d) in roll_rows(roll) {
        let _ = writeln!(out, "  {key:<28} {unit:<7}{:>12}", fixed_opt(v, d, "—"));
    }
    out
}

/// The roll balance as (key, unit, value, decimals).
fn roll_rows(r: &RollBalance) -> [(&'static str, &'static str, Option<f64>, usize); 8] {
    [
        ("front_roll_centre_height", "mm", r.roll_centre_height[0], 2),
        ("rear_roll_centre_height", "mm", r.roll_centre_height[1], 2),
        ("roll_axis_height_at_cg", "mm", r.roll_axis_height_at_cg, 2),
        ("front_roll_stiffness", "Nm/deg", r.roll_stiffness[0], 1),
        ("rear_roll_stiffness", "Nm/deg", r.roll_stiffness[1], 1),
        ("roll_gradient", "deg/g", r.roll_gradient, 3),
        ("lltd_front", "%", r.lltd_front, 1),
        ("sprung_mass", "kg", Some(r.sprung_mass), 1),
    ]
}

fn to_json(car: &Car, positions: &[Steering], roll: &RollBalance) -> Value {
    let ps: Vec<Value> = positions
        .iter()
        .map(|p| {
            let mut wheels = Map::new();
            for (i, name) in ["FL", "FR"].iter().enumerate() {
                let ch: Map<String, Value> = p.wheels[i]
                    .characteristics
                    .iter()
                    .map(|(c, v)| (c.key().to_string(), opt(v)))
                    .collect();
                wheels.insert(
                    (*name).into(),
                    json!({ "characteristics": ch, "road_wheel_angle": num(p.road_wheel_angle[i]) }),
                );
            }
            let car_keys: Map<String, Value> = STEERING_ROWS
                .iter()
                .map(|(k, _, _, f, _)| ((*k).to_string(), opt(f(p))))
                .collect();
            json!({
                "heave": 0.0, "roll": 0.0, "pitch": 0.0,
                "steering_wheel": num(p.steering_wheel),
                "wheels": wheels,
                "car": car_keys,
            })
        })
        .collect();
    let roll: Map<String, Value> = roll_rows(roll)
        .iter()
        .map(|(k, _, v, _)| ((*k).to_string(), opt(*v)))
        .collect();
    json!({
        "name": car.file.name,
        "wheelbase": num(car.wheelbase()),
        "tracks": [num(car.front.track()), num(car.rear.track())],
        "positions": ps,
        "roll_balance": roll,
    })
}

fn csv(positions: &[Steering]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let internal = |e: csv::Error| CliError::Internal(e.to_string());
    let mut header = vec!["steering_wheel".to_string()];
    header.extend(STEERING_ROWS.iter().map(|r| r.0.to_string()));
    for wheel in ["FL", "FR"] {
        header.extend(
            Characteristic::ALL
                .iter()
                .map(|c| format!("{}_{wheel}", c.key())),
        );
    }
    w.write_record(&header).map_err(internal)?;
    for p in positions {
        let mut row = vec![csv_num(Some(p.steering_wheel))];
        row.extend(STEERING_ROWS.iter().map(|r| csv_num((r.3)(p))));
        for wheel in &p.wheels {
            row.extend(wheel.characteristics.iter().map(|(_, v)| csv_num(v)));
        }
        w.write_record(&row).map_err(internal)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Internal(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| CliError::Internal(e.to_string()))
}
