//! `hardpoint analyze CAR.toml`: the car in body motions (heave, roll, pitch, steering wheel
//! and their combinations), its roll and pitch balance.

use crate::args::{Values, parse_value_list};
use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt, point};
use crate::plot::{self, Chart, Line, Mark, PlotKey};
use hardpoint_car::{
    BalanceKey, Car, CarFile, CarKey, CarMotion, CarPosition, PitchBalance, RollBalance,
    WHEEL_SIDES, WHEELS, to_vehicle,
};
use hardpoint_characteristics::curves::Key;
use hardpoint_characteristics::{Characteristic, RideCharacteristic};
use hardpoint_kinematics::{Axle, Frame, Point};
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

/// A car sweep's plot (`sweep CAR.toml --plot-out FILE`).
pub struct CarPlot<'a> {
    /// The keys; `None`: [`default_keys`].
    pub keys: Option<&'a [PlotKey]>,
    /// The plot file (`.svg` or `.png`).
    pub path: &'a Path,
    /// Pixels; `None`: [`plot::default_size`].
    pub size: Option<(u32, u32)>,
}

/// The car analysis of `path` in the motions asked for (`default_angles` of the steering
/// wheel when none is), and its plot when one is asked for.
pub fn run(
    path: &Path,
    motions: &MotionArgs,
    default_angles: &[f64],
    format: Format,
    out: Option<&Path>,
    plot: Option<&CarPlot>,
) -> Result<(), CliError> {
    if let Some(p) = plot {
        plot::format_of(p.path)?;
        if let Some(keys) = p.keys {
            check_keys(keys)?;
        }
    }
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
    output::emit(out, &text)?;
    if let Some(p) = plot {
        let along = swept(&positions);
        let keys = p
            .keys
            .map_or_else(|| default_keys(along), <[PlotKey]>::to_vec);
        let charts = keys
            .iter()
            .map(|k| chart(&positions, &rides, along, *k))
            .collect::<Vec<_>>();
        plot::render_charts(&charts, p.size, p.path)?;
    }
    Ok(())
}

/// Refuses the keys a car cannot plot: the derived quantities (gradients of a corner sweep).
fn check_keys(keys: &[PlotKey]) -> Result<(), CliError> {
    for k in keys {
        if let PlotKey::Corner(Key::Derived(q)) = k {
            return Err(CliError::input(format!(
                "--plot {q}: the gradients are for corner sweeps; a car plots the characteristics, the ride characteristics, {} and the car keys ({})",
                plot::ROAD_WHEEL_ANGLES,
                CarKey::ALL.map(|k| k.key()).join(", ")
            )));
        }
    }
    Ok(())
}

/// The index in [`MOTION_ROWS`] of the motion a sweep's plot runs along: the one with the
/// most distinct values, of those with as many the fastest-varying (the steering wheel when
/// no motion varies); the others' combinations are the charts' lines.
pub fn swept(positions: &[CarPosition]) -> usize {
    let distinct = |i: usize| {
        let f = MOTION_ROWS[i].3;
        let mut v: Vec<f64> = positions.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v.len()
    };
    (0..MOTION_ROWS.len())
        .max_by_key(|&i| (distinct(i), i))
        .unwrap_or(3)
}

/// The keys plotted when none are given: along the steering wheel the Ackermann curve (
/// Ackermann, both road-wheel angles) and each wheel's camber and toe; along another motion
/// each wheel's camber and toe.
pub fn default_keys(along: usize) -> Vec<PlotKey> {
    let wheels = [
        PlotKey::Corner(Key::Characteristic(Characteristic::Camber)),
        PlotKey::Corner(Key::Characteristic(Characteristic::Toe)),
    ];
    if along == 3 {
        [PlotKey::Car(CarKey::Ackermann), PlotKey::RoadWheelAngles]
            .into_iter()
            .chain(wheels)
            .collect()
    } else {
        wheels.to_vec()
    }
}

/// The axis title of a motion of [`MOTION_ROWS`].
const MOTION_AXES: [&str; 4] = [
    "heave (mm, + body towards the ground)",
    "roll (deg, + right side down)",
    "pitch (deg, + nose down)",
    "steering-wheel angle (deg, + a left turn)",
];

/// One line of a car chart: its name and its points `(motion, value)`, `None` where the value
/// is undefined (the line has a gap there).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// `FL`, …, a car key's label, with the other motions' values where they vary.
    pub name: String,
    /// The wheel's index `[FL, FR, RL, RR]` (a car key: 0), for its colour.
    pub wheel: usize,
    /// How many wheels the key has lines for (1, 2 or 4).
    pub wheels: usize,
    /// The group of positions with the same other motions, in order of appearance.
    pub group: usize,
    /// The points, one per position of the group.
    pub points: Vec<(f64, Option<f64>)>,
    /// The point of the car at rest (every motion 0), if the line has it.
    pub rest: Option<(f64, f64)>,
}

/// The lines of `key` along motion `along` (an index of [`MOTION_ROWS`]): per group of
/// positions with the same other motions, one line per wheel (a corner key), per front wheel
/// (`road_wheel_angle`) or one (a car key), each value as the CSV has it.
pub fn series(
    positions: &[CarPosition],
    rides: &[WheelRides],
    along: usize,
    key: PlotKey,
) -> Vec<Series> {
    let x = MOTION_ROWS[along].3;
    let others: Vec<usize> = (0..MOTION_ROWS.len()).filter(|&i| i != along).collect();
    let fixed = |p: &CarPosition| {
        others
            .iter()
            .map(|&i| MOTION_ROWS[i].3(p))
            .collect::<Vec<_>>()
    };
    // The other motions that vary name the groups.
    let varying: Vec<usize> = others
        .iter()
        .copied()
        .filter(|&i| {
            let f = MOTION_ROWS[i].3;
            positions.iter().any(|p| f(p) != f(&positions[0]))
        })
        .collect();
    let mut groups: Vec<(Vec<f64>, Vec<usize>)> = vec![];
    for (n, p) in positions.iter().enumerate() {
        let f = fixed(p);
        match groups.iter_mut().find(|(g, _)| *g == f) {
            Some((_, members)) => members.push(n),
            None => groups.push((f, vec![n])),
        }
    }
    // The lines' names and the value of line `w` at position `n`.
    type ValueOf<'a> = Box<dyn Fn(usize, usize) -> Option<f64> + 'a>;
    let (names, value): (Vec<String>, ValueOf) = match key {
        PlotKey::Corner(Key::Characteristic(c)) => (
            WHEELS.map(String::from).to_vec(),
            Box::new(move |n, w| positions[n].wheels[w].characteristics.get(c)),
        ),
        PlotKey::Corner(Key::Ride(r)) => (
            WHEELS.map(String::from).to_vec(),
            Box::new(move |n, w| {
                rides[n][w]
                    .iter()
                    .find(|(k, _)| *k == r)
                    .and_then(|(_, v)| *v)
            }),
        ),
        PlotKey::Corner(Key::Derived(_)) => (vec![], Box::new(|_, _| None)),
        PlotKey::Car(k) => (
            vec![k.label().to_string()],
            Box::new(move |n, _| k.get(&positions[n])),
        ),
        PlotKey::RoadWheelAngles => (
            WHEELS[..2].iter().map(|w| w.to_string()).collect(),
            Box::new(move |n, w| Some(positions[n].road_wheel_angle[w])),
        ),
    };
    let at_rest = |n: usize| positions[n].motion == CarMotion::default();
    let mut out = vec![];
    for (g, (_, members)) in groups.iter().enumerate() {
        let p0 = &positions[members[0]];
        let suffix: Vec<String> = varying
            .iter()
            .map(|&i| {
                let (_, label, unit, f, _) = MOTION_ROWS[i];
                format!("{label} {} {unit}", crate::output::csv_num(Some(f(p0))))
            })
            .collect();
        for (w, name) in names.iter().enumerate() {
            let name = if suffix.is_empty() {
                name.clone()
            } else {
                format!("{name}, {}", suffix.join(", "))
            };
            out.push(Series {
                name,
                wheel: w,
                wheels: names.len(),
                group: g,
                points: members
                    .iter()
                    .map(|&n| (x(&positions[n]), value(n, w)))
                    .collect(),
                rest: members
                    .iter()
                    .find(|&&n| at_rest(n))
                    .and_then(|&n| value(n, w).map(|v| (x(&positions[n]), v))),
            });
        }
    }
    out
}

/// The chart of `key` along motion `along`: [`series`] drawn as the corner's charts are, the
/// wheels in the palette's colours (lighter for later groups), a dot at rest.
fn chart(positions: &[CarPosition], rides: &[WheelRides], along: usize, key: PlotKey) -> Chart {
    let (label, unit) = match key {
        PlotKey::Corner(k) => {
            let (f, r) = (k.label(Axle::Front), k.label(Axle::Rear));
            let label = if f == r {
                f.to_string()
            } else {
                format!("{f} / {r}")
            };
            (label, k.unit())
        }
        PlotKey::Car(k) => (k.label().to_string(), k.unit()),
        PlotKey::RoadWheelAngles => ("road-wheel angle".to_string(), "deg"),
    };
    let lines = series(positions, rides, along, key);
    let groups = lines.iter().map(|l| l.group + 1).max().unwrap_or(1);
    let labelled = |l: &Series| lines.len() <= 12 || l.group == 0 || l.group + 1 == groups;
    let mut marks = vec![];
    let mut out = vec![];
    for l in &lines {
        let c = plot::colour(l.wheel, l.wheels, l.group, groups);
        if let Some(at) = l.rest {
            marks.push(Mark {
                at,
                colour: c,
                labelled: marks.is_empty(),
            });
        }
        // One line per run of defined values, the first one in the legend.
        let mut label = labelled(l).then(|| l.name.clone());
        for run in l.points.split(|(_, v)| v.is_none()) {
            if run.is_empty() {
                continue;
            }
            out.push(Line {
                points: run.iter().filter_map(|&(x, v)| v.map(|v| (x, v))).collect(),
                colour: c,
                width: 2,
                label: label.take(),
            });
        }
    }
    Chart {
        title: format!("{label} vs {}", MOTION_ROWS[along].1),
        x_label: MOTION_AXES[along].to_string(),
        y_label: plot::value_label(&label, unit),
        lines: out,
        ends: vec![],
        mark_label: (!marks.is_empty()).then(|| "at rest".to_string()),
        marks,
    }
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
pub type WheelRides = [Vec<(RideCharacteristic, Option<f64>)>; 4];

fn rides(car: &Car, p: &CarPosition) -> Result<WheelRides, String> {
    let mut out: WheelRides = Default::default();
    for (i, ride) in car.rides(&p.wheels).into_iter().enumerate() {
        if let Some(ride) = ride {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn example_car() -> Car {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r/car.toml");
        Car::new(CarFile::load(path).unwrap()).unwrap()
    }

    /// Positions, their ride values, and their CSV parsed: a header and rows of cells (`None`
    /// for an empty one).
    type Solved = (
        Vec<CarPosition>,
        Vec<WheelRides>,
        Vec<String>,
        Vec<Vec<Option<f64>>>,
    );

    /// The positions and ride values of `motions`, and their CSV parsed.
    fn solved(car: &Car, motions: &[CarMotion]) -> Solved {
        let positions: Vec<CarPosition> =
            motions.iter().map(|m| car.position(m).unwrap()).collect();
        let r: Vec<WheelRides> = positions.iter().map(|p| rides(car, p).unwrap()).collect();
        let text = csv(&positions, &r).unwrap();
        let mut lines = text.lines();
        let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines
            .map(|l| {
                l.split(',')
                    .map(|c| (!c.is_empty()).then(|| c.parse::<f64>().unwrap()))
                    .collect()
            })
            .collect();
        (positions, r, header, rows)
    }

    /// Every line of `key` is the CSV's columns: per group of rows with the same other motions
    /// (in row order), the swept motion's column against the key's column of the line's wheel.
    fn check(motions: &[CarMotion], key: PlotKey, columns: &[&str], lines_per_group: usize) {
        let car = example_car();
        let (positions, r, header, rows) = solved(&car, motions);
        let col = |name: &str| header.iter().position(|h| h == name).unwrap();
        let along = swept(&positions);
        let x = col(MOTION_ROWS[along].0);
        let others: Vec<usize> = (0..4)
            .filter(|&i| i != along)
            .map(|i| col(MOTION_ROWS[i].0))
            .collect();
        // The groups of rows, built here from the CSV alone.
        let mut groups: Vec<(Vec<Option<f64>>, Vec<usize>)> = vec![];
        for (n, row) in rows.iter().enumerate() {
            let key: Vec<Option<f64>> = others.iter().map(|&c| row[c]).collect();
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, m)) => m.push(n),
                None => groups.push((key, vec![n])),
            }
        }
        let lines = series(&positions, &r, along, key);
        assert_eq!(lines.len(), groups.len() * lines_per_group, "{key}");
        assert_eq!(columns.len(), lines_per_group);
        for (g, (_, members)) in groups.iter().enumerate() {
            for (w, column) in columns.iter().enumerate() {
                let line = &lines[g * lines_per_group + w];
                assert_eq!(line.group, g);
                let want: Vec<(f64, Option<f64>)> = members
                    .iter()
                    .map(|&n| (rows[n][x].unwrap(), rows[n][col(column)]))
                    .collect();
                assert_eq!(line.points, want, "{key} {column} group {g}");
            }
        }
        // The chart draws those points, split where a value is undefined.
        let chart = chart(&positions, &r, along, key);
        let drawn: Vec<(f64, f64)> = chart.lines.iter().flat_map(|l| l.points.clone()).collect();
        let defined: Vec<(f64, f64)> = lines
            .iter()
            .flat_map(|l| l.points.iter().filter_map(|&(x, v)| v.map(|v| (x, v))))
            .collect();
        assert_eq!(drawn, defined, "{key}");
    }

    fn steering_sweep() -> Vec<CarMotion> {
        sweep_angles()
            .into_iter()
            .map(CarMotion::steering)
            .collect()
    }

    fn roll_by_steering() -> Vec<CarMotion> {
        let mut out = vec![];
        for steering_wheel in [0.0, 90.0] {
            for roll in [-2.0, -1.0, 0.0, 1.0, 2.0] {
                out.push(CarMotion {
                    roll,
                    steering_wheel,
                    ..CarMotion::default()
                });
            }
        }
        out
    }

    #[test]
    fn the_plotted_lines_are_the_csv_rows() {
        let wheels = |c: &str| WHEELS.map(|w| format!("{c}_{w}"));
        let camber = wheels("camber");
        let ratio = wheels("motion_ratio");
        let camber: Vec<&str> = camber.iter().map(String::as_str).collect();
        let ratio: Vec<&str> = ratio.iter().map(String::as_str).collect();
        for motions in [steering_sweep(), roll_by_steering()] {
            check(&motions, PlotKey::Car(CarKey::Ackermann), &["ackermann"], 1);
            check(
                &motions,
                PlotKey::RoadWheelAngles,
                &["road_wheel_angle_fl", "road_wheel_angle_fr"],
                2,
            );
            check(
                &motions,
                PlotKey::Corner(Key::Characteristic(Characteristic::Camber)),
                &camber,
                4,
            );
            check(
                &motions,
                PlotKey::Corner(Key::Ride(RideCharacteristic::MotionRatio)),
                &ratio,
                4,
            );
        }
    }

    #[test]
    fn the_swept_motion_is_the_one_with_the_most_values() {
        let car = example_car();
        let at = |m: &[CarMotion]| {
            let p: Vec<CarPosition> = m.iter().map(|m| car.position(m).unwrap()).collect();
            MOTION_ROWS[swept(&p)].0
        };
        assert_eq!(at(&steering_sweep()), "steering_wheel");
        assert_eq!(at(&roll_by_steering()), "roll");
        assert_eq!(at(&[CarMotion::default()]), "steering_wheel");
        // The Ackermann curve's straight-ahead row has no Ackermann: a gap in the line.
        let p: Vec<CarPosition> = steering_sweep()
            .iter()
            .map(|m| car.position(m).unwrap())
            .collect();
        let r: Vec<WheelRides> = p.iter().map(|p| rides(&car, p).unwrap()).collect();
        let c = chart(&p, &r, 3, PlotKey::Car(CarKey::Ackermann));
        assert_eq!(c.lines.len(), 2);
        assert!(c.lines[0].points.iter().all(|(x, _)| *x < 0.0));
        assert!(c.lines[1].points.iter().all(|(x, _)| *x > 0.0));
        assert_eq!(c.lines[0].label.as_deref(), Some("Ackermann"));
        assert_eq!(c.lines[1].label, None);
    }
}
