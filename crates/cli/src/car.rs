//! `hardpoint analyze CAR.toml`: the car in body motions (heave, roll, pitch, steering wheel
//! and their combinations), its roll and pitch balance.

use crate::args::{Values, parse_value_list};
use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt, point};
use hardpoint_car::{
    BalanceKey, Car, CarFile, CarKey, CarMotion, CarPosition, PitchBalance, RollBalance,
    WHEEL_SIDES, WHEELS, to_vehicle,
};
use hardpoint_characteristics::{Characteristic, RideCharacteristic};
use hardpoint_kinematics::{Frame, Point};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::Path;

/// `analyze`'s steering-wheel angles when no motion is given (deg).
pub const ANALYZE_ANGLES: [f64; 5] = [-90.0, -45.0, 0.0, 45.0, 90.0];

/// `sweep`'s steering-wheel angles when no motion is given (deg): the Ackermann curve.
pub fn sweep_angles() -> Vec<f64> {
    (-30..=30).map(|i| 5.0 * f64::from(i)).collect()
}

/// The body motions of a car file (`analyze` and `sweep`).
#[derive(clap::Args, Debug, Default)]
pub struct MotionArgs {
    /// For a car file: steering-wheel angles in deg (positive = a left turn), a list or a
    /// range `-90:90:10`.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub steering_wheel: Option<Values>,
    /// For a car file: body roll angles in deg (positive = right side down), a list or a range.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub roll: Option<Values>,
    /// For a car file: heaves in mm (positive = body towards the ground), a list or a range.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub heave: Option<Values>,
    /// For a car file: pitch angles in deg (positive = nose down), a list or a range.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub pitch: Option<Values>,
}

impl MotionArgs {
    /// The first car flag given, for the message that refuses it on a corner file.
    pub fn first_given(&self) -> Option<&'static str> {
        [
            ("--steering-wheel", self.steering_wheel.is_some()),
            ("--roll", self.roll.is_some()),
            ("--heave", self.heave.is_some()),
            ("--pitch", self.pitch.is_some()),
        ]
        .into_iter()
        .find_map(|(flag, given)| given.then_some(flag))
    }

    /// Every combination of the given values (heave, then roll, then pitch, then steering
    /// wheel, the last varying fastest); a motion not given is 0, and with none given the
    /// steering wheel takes `default_angles`.
    fn combinations(&self, default_angles: &[f64]) -> Vec<CarMotion> {
        let list = |v: &Option<Values>| v.as_ref().map_or(vec![0.0], |v| v.0.clone());
        let angles = if self.first_given().is_none() {
            default_angles.to_vec()
        } else {
            list(&self.steering_wheel)
        };
        let mut out = Vec::new();
        for &heave in &list(&self.heave) {
            for &roll in &list(&self.roll) {
                for &pitch in &list(&self.pitch) {
                    for &steering_wheel in &angles {
                        out.push(CarMotion {
                            heave,
                            roll,
                            pitch,
                            steering_wheel,
                        });
                    }
                }
            }
        }
        out
    }
}

/// The car analysis of `path` in the motions asked for (`default_angles` of the steering
/// wheel when none is).
pub fn run(
    path: &Path,
    motions: &MotionArgs,
    default_angles: &[f64],
    format: Format,
    out: Option<&Path>,
) -> Result<(), CliError> {
    let file = path.display().to_string();
    let car =
        Car::new(CarFile::load(path)?).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let positions = motions
        .combinations(default_angles)
        .iter()
        .map(|m| {
            car.position(m)
                .map_err(|e| CliError::input(format!("{file}: {}: {e}", describe(m))))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let rides = positions
        .iter()
        .map(|p| rides(&car, p).map_err(|e| CliError::input(format!("{file}: {e}"))))
        .collect::<Result<Vec<_>, _>>()?;
    let err = |e| CliError::input(format!("{file}: {e}"));
    let roll = car.roll_balance().map_err(err)?;
    let pitch = car.pitch_balance().map_err(err)?;
    let text = match format {
        Format::Table => table(&car, &positions, &roll, &pitch),
        Format::Json => {
            let value = to_json(&car, &positions, &rides, &roll, &pitch);
            let mut s = serde_json::to_string_pretty(&value)
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        Format::Csv => csv(&positions, &rides)?,
    };
    output::emit(out, &text)
}

/// A motion as the user typed it, for error messages.
fn describe(m: &CarMotion) -> String {
    format!(
        "heave {} mm, roll {}°, pitch {}°, steering wheel {}°",
        m.heave, m.roll, m.pitch, m.steering_wheel
    )
}

/// The ride characteristics of each wheel `[FL, FR, RL, RR]` (empty for an axle without an
/// actuation or bar).
type WheelRides = [Vec<(RideCharacteristic, Option<f64>)>; 4];

fn rides(car: &Car, p: &CarPosition) -> Result<WheelRides, String> {
    let mut out: WheelRides = Default::default();
    for (i, wheel) in p.wheels.iter().enumerate() {
        if let Some(ride) = car.wheel(i).analyser.ride(wheel) {
            let ride = ride.map_err(|e| format!("the {} wheel: {e}", WHEELS[i]))?;
            out[i] = ride.ride.iter().collect();
        }
    }
    Ok(out)
}

/// The motion rows of a position: key, label, unit, value, decimals.
type MotionRow = (
    &'static str,
    &'static str,
    &'static str,
    fn(&CarPosition) -> f64,
    usize,
);

const MOTION_ROWS: [MotionRow; 4] = [
    ("heave", "heave", "mm", |p| p.motion.heave, 2),
    ("roll", "roll", "deg", |p| p.motion.roll, 2),
    ("pitch", "pitch", "deg", |p| p.motion.pitch, 2),
    (
        "steering_wheel",
        "steering wheel",
        "deg",
        |p| p.motion.steering_wheel,
        1,
    ),
];

/// The wheels' characteristics shown in the table (JSON and CSV have all).
const FRONT_ROWS: [Characteristic; 5] = [
    Characteristic::Camber,
    Characteristic::Toe,
    Characteristic::Caster,
    Characteristic::Kingpin,
    Characteristic::ScrubRadius,
];
const REAR_ROWS: [Characteristic; 2] = [Characteristic::Camber, Characteristic::Toe];

fn table(car: &Car, positions: &[CarPosition], roll: &RollBalance, pitch: &PitchBalance) -> String {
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
    let row = |out: &mut String, label: &str, unit: &str, values: Vec<String>| {
        let _ = write!(out, "{label:<w$} {unit:<8}");
        for v in values {
            let _ = write!(out, "{v:>c$}");
        }
        out.push('\n');
    };
    for (_, label, unit, f, d) in MOTION_ROWS {
        let values = positions.iter().map(|p| fixed(f(p), d)).collect();
        row(&mut out, label, unit, values);
    }
    for k in CarKey::ALL {
        let values = positions
            .iter()
            .map(|p| fixed_opt(k.get(p), k.decimals(), "—"))
            .collect();
        row(&mut out, k.label(), k.unit(), values);
    }
    for (i, wheel) in WHEELS.iter().enumerate() {
        let axle = car.wheel(i);
        let rows: &[Characteristic] = if i < 2 { &FRONT_ROWS } else { &REAR_ROWS };
        let at = axle.suspension.analysis.travel_at;
        let label = format!("travel ({at}) {wheel}");
        let values = positions
            .iter()
            .map(|p| fixed(p.wheels[i].travel, 3))
            .collect();
        row(&mut out, &label, "mm", values);
        for ch in rows {
            let label = format!("{} {wheel}", ch.label(axle.suspension.axle));
            let values = positions
                .iter()
                .map(|p| fixed_opt(p.wheels[i].characteristics.get(*ch), 3, "—"))
                .collect();
            row(&mut out, &label, ch.unit(), values);
        }
    }
    for (title, keys) in [
        (
            "roll balance (at rest, the car's mass and CG; Milliken ch. 18):",
            &BalanceKey::ROLL[..],
        ),
        (
            "pitch balance (at rest, the car's biases; Milliken ch. 17):",
            &BalanceKey::PITCH[..],
        ),
    ] {
        let _ = writeln!(out, "\n{title}");
        for k in keys {
            let v = fixed_opt(k.get(roll, pitch), k.decimals(), "—");
            let _ = writeln!(out, "  {:<28} {:<7}{v:>12}", k.key(), k.unit());
        }
    }
    out
}

/// A wheel's moved points in the vehicle frame, axes as `frame` says (the corner files'
/// origin).
fn wheel_points(p: &CarPosition, i: usize, frame: Frame) -> Map<String, Value> {
    let pose = &p.wheels[i].pose;
    let [sx, sy, sz] = frame.iso_signs();
    let v = |q| {
        let iso = to_vehicle(q, WHEEL_SIDES[i]);
        point(&Point::new(sx * iso.x, sy * iso.y, sz * iso.z))
    };
    [
        ("LCA3", &pose.lca3),
        ("UCA3", &pose.uca3),
        ("TR2", &pose.tr2),
        ("WCN", &pose.wcn),
        ("SPN", &pose.spn),
        ("CP", &pose.cp),
    ]
    .into_iter()
    .map(|(name, q)| (name.to_string(), v(q)))
    .collect()
}

fn to_json(
    car: &Car,
    positions: &[CarPosition],
    rides: &[WheelRides],
    roll: &RollBalance,
    pitch: &PitchBalance,
) -> Value {
    let ps: Vec<Value> = positions
        .iter()
        .zip(rides)
        .map(|(p, ride)| {
            let mut wheels = Map::new();
            for (i, name) in WHEELS.iter().enumerate() {
                let mut ch: Map<String, Value> = p.wheels[i]
                    .characteristics
                    .iter()
                    .map(|(c, v)| (c.key().to_string(), opt(v)))
                    .collect();
                ch.extend(ride[i].iter().map(|(c, v)| (c.key().to_string(), opt(*v))));
                wheels.insert(
                    (*name).into(),
                    json!({
                        "travel": num(p.wheels[i].travel),
                        "characteristics": ch,
                        "hardpoints": wheel_points(p, i, car.file.frame),
                    }),
                );
            }
            let car_keys: Map<String, Value> = CarKey::ALL
                .iter()
                .map(|k| (k.key().to_string(), opt(k.get(p))))
                .collect();
            json!({
                "heave": num(p.motion.heave),
                "roll": num(p.motion.roll),
                "pitch": num(p.motion.pitch),
                "steering_wheel": num(p.motion.steering_wheel),
                "wheels": wheels,
                "car": car_keys,
            })
        })
        .collect();
    let balance = |keys: &[BalanceKey]| -> Map<String, Value> {
        keys.iter()
            .map(|k| (k.key().to_string(), opt(k.get(roll, pitch))))
            .collect()
    };
    json!({
        "name": car.file.name,
        "frame": car.file.frame.name(),
        "wheelbase": num(car.wheelbase()),
        "tracks": [num(car.front.track()), num(car.rear.track())],
        "positions": ps,
        "roll_balance": balance(&BalanceKey::ROLL),
        "pitch_balance": balance(&BalanceKey::PITCH),
    })
}

/// One row per position: the motion, the car keys, then every characteristic of each wheel
/// (`camber_FL`, …) and its ride characteristics where it has them.
fn csv(positions: &[CarPosition], rides: &[WheelRides]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let internal = |e: csv::Error| CliError::Internal(e.to_string());
    let mut header: Vec<String> = MOTION_ROWS.iter().map(|r| r.0.to_string()).collect();
    header.extend(CarKey::ALL.iter().map(|k| k.key().to_string()));
    for (i, wheel) in WHEELS.iter().enumerate() {
        header.extend(
            Characteristic::ALL
                .iter()
                .map(|c| format!("{}_{wheel}", c.key())),
        );
        if let Some(ride) = rides.first() {
            header.extend(ride[i].iter().map(|(c, _)| format!("{}_{wheel}", c.key())));
        }
    }
    w.write_record(&header).map_err(internal)?;
    for (p, ride) in positions.iter().zip(rides) {
        let mut row: Vec<String> = MOTION_ROWS
            .iter()
            .map(|r| csv_num(Some((r.3)(p))))
            .collect();
        row.extend(CarKey::ALL.iter().map(|k| csv_num(k.get(p))));
        for (i, wheel) in p.wheels.iter().enumerate() {
            row.extend(wheel.characteristics.iter().map(|(_, v)| csv_num(v)));
            row.extend(ride[i].iter().map(|(_, v)| csv_num(*v)));
        }
        w.write_record(&row).map_err(internal)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Internal(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| CliError::Internal(e.to_string()))
}
