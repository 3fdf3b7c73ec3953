//! `hardpoint analyze`.

use crate::args::{Values, parse_mode, parse_number, parse_travel_at, parse_value_list};
use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt, point};
use hardpoint_characteristics::{Analyser, Characteristic, Position, RideCharacteristic, RidePose};
use hardpoint_kinematics::{Mode, Point, Suspension, TravelAt};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `hardpoint analyze`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML).
    pub file: PathBuf,
    /// Travel positions in mm, bump positive: a list `-30,0,30` or a range `-30:30:5`.
    /// Default: −T, 0, +T with T from the file's `[analysis]` travel.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub travel: Option<Values>,
    /// Steering-rack displacement in mm, positive towards the vehicle's right.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = parse_number)]
    pub steer: f64,
    /// roll (opposite wheel at the opposite travel) or bump (both wheels together).
    #[arg(long, value_parser = parse_mode)]
    pub mode: Option<Mode>,
    /// What travel measures: wheel-centre or lca3.
    #[arg(long, value_parser = parse_travel_at)]
    pub travel_at: Option<TravelAt>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the output to this file (atomically) instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Motions of a car file.
    #[command(flatten)]
    pub motion: crate::car::MotionArgs,
}

/// The resolved settings of an analysis.
pub struct Settings {
    pub travels: Vec<f64>,
    pub steer: f64,
    pub mode: Mode,
    pub travel_at: TravelAt,
}

pub fn run(args: Args) -> Result<(), CliError> {
    // A car file names its corner files.
    if std::fs::read_to_string(&args.file).is_ok_and(|t| hardpoint_car::is_car_file(&t)) {
        let corner_only = [
            ("--travel", args.travel.is_some()),
            ("--steer", args.steer != 0.0),
            ("--mode", args.mode.is_some()),
            ("--travel-at", args.travel_at.is_some()),
        ];
        if let Some((flag, _)) = corner_only.iter().find(|(_, given)| *given) {
            return Err(CliError::input(format!(
                "{}: {flag} is for a corner file; a car moves with --heave, --roll, --pitch and --steering-wheel",
                args.file.display()
            )));
        }
        return crate::car::run(
            &args.file,
            &args.motion,
            &crate::car::ANALYZE_ANGLES,
            args.format,
            args.out.as_deref(),
            None,
        );
    }
    if let Some(flag) = args.motion.first_given() {
        return Err(CliError::input(format!(
            "{}: {flag} is for a car file (one with front = … and rear = …); a corner moves with --travel and --steer (mm of rack)",
            args.file.display()
        )));
    }
    let susp = Suspension::load(&args.file)?;
    let file = args.file.display().to_string();
    let t = susp.analysis.travel;
    let settings = Settings {
        travels: args
            .travel
            .clone()
            .map_or_else(|| vec![-t, 0.0, t], |v| v.0),
        steer: args.steer,
        mode: args.mode.unwrap_or(susp.analysis.mode),
        travel_at: args.travel_at.unwrap_or(susp.analysis.travel_at),
    };
    let analyser = Analyser::new(&susp).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let positions = settings
        .travels
        .iter()
        .map(|&tr| {
            analyser
                .position(tr, settings.steer, settings.mode, settings.travel_at)
                .map_err(|e| CliError::input(format!("{file}: {e}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let rides = positions
        .iter()
        .map(|p| {
            analyser
                .ride(p)
                .transpose()
                .map_err(|e| CliError::input(format!("{file}: {e}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let rows: Vec<Row> = positions
        .iter()
        .zip(&rides)
        .map(|(position, ride)| Row {
            position,
            ride: ride.as_ref(),
        })
        .collect();
    let has_ride = analyser.ride_model().is_some();
    let text = match args.format {
        Format::Table => table(&susp, &settings, &rows),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&susp, &settings, &rows))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        Format::Csv => csv(&susp, has_ride, &rows)?,
    };
    for r in &rows {
        for w in r.ride.map(|r| r.ride.warnings()).unwrap_or_default() {
            eprintln!(
                "hardpoint: warning: {file}: at travel {} mm: {w}",
                fixed(r.position.travel, 2)
            );
        }
    }
    output::emit(args.out.as_deref(), &text)
}

/// Decimal places for a unit in tables.
pub fn decimals(c: Characteristic) -> usize {
    match c.unit() {
        "deg" => 4,
        _ => 3,
    }
}

/// One analysed position and, with a ride model, its linkage and ride characteristics.
#[derive(Clone, Copy)]
pub struct Row<'a> {
    /// The position.
    pub position: &'a Position,
    /// Its linkage and ride characteristics.
    pub ride: Option<&'a RidePose>,
}

fn table(susp: &Suspension, s: &Settings, rows: &[Row]) -> String {
    let mut out = String::new();
    let side = susp.side().map(|s| s.to_string()).unwrap_or_default();
    let _ = writeln!(
        out,
        "{} — {} axle, {side} corner; mode {}, travel at {}, steer {} mm",
        susp.name.as_deref().unwrap_or("suspension"),
        susp.axle,
        s.mode,
        s.travel_at.name().replace('_', " "),
        fixed(s.steer, 2),
    );
    let label_w = Characteristic::ALL
        .iter()
        .map(|c| c.label(susp.axle).chars().count())
        .chain(
            RideCharacteristic::ALL
                .iter()
                .map(|c| c.label().chars().count()),
        )
        .max()
        .unwrap_or(10);
    let col_w = 11;
    let unit_w = 5;
    let rule = format!(
        "{:-<width$}\n",
        "",
        width = label_w + 2 + unit_w + col_w * rows.len()
    );
    let _ = write!(out, "{:<label_w$}  {:<unit_w$}", "travel (mm)", "");
    for r in rows {
        let _ = write!(out, "{:>col_w$}", fixed(r.position.travel, 2));
    }
    out.push('\n');
    for c in Characteristic::ALL {
        let _ = write!(
            out,
            "{:<label_w$}  {:<unit_w$}",
            c.label(susp.axle),
            c.unit()
        );
        for r in rows {
            let v = r.position.characteristics.get(c);
            let _ = write!(out, "{:>col_w$}", fixed_opt(v, decimals(c), "—"));
        }
        out.push('\n');
        if c == Characteristic::Tr2WcnDistance {
            out.push_str(&rule);
        }
    }
    if rows.iter().any(|r| r.ride.is_some()) {
        out.push_str(&rule);
        for c in RideCharacteristic::ALL {
            let values: Vec<Option<f64>> = rows
                .iter()
                .map(|r| r.ride.and_then(|p| p.ride.get(c)))
                .collect();
            if values.iter().all(Option::is_none) {
                continue;
            }
            let _ = write!(out, "{:<label_w$}  {:<unit_w$}", c.label(), c.unit());
            for v in values {
                let _ = write!(out, "{:>col_w$}", fixed_opt(v, ride_decimals(c), "—"));
            }
            out.push('\n');
        }
    }
    out
}

/// Decimal places of a ride characteristic in tables.
pub fn ride_decimals(c: RideCharacteristic) -> usize {
    match c.unit() {
        "mm/mm" | "1" => 4,
        "Hz" => 3,
        "deg" => 3,
        _ => 2,
    }
}

/// The moved points of a position, in the file frame: the corner's, then the linkage's.
pub fn moved_points(susp: &Suspension, row: &Row) -> Vec<(&'static str, Point)> {
    let f = |q| susp.to_file_frame(q);
    let p = row.position;
    let mut out = vec![
        ("LCA3", f(&p.pose.lca3)),
        ("UCA3", f(&p.pose.uca3)),
        ("TR2", f(&p.pose.tr2)),
        ("WCN", f(&p.pose.wcn)),
        ("SPN", f(&p.pose.spn)),
        ("CP", f(&p.pose.cp)),
    ];
    if let Some(linkage) = row.ride.map(|r| &r.linkage) {
        if let Some(s) = &linkage.spring {
            if let Some(rod) = &s.rod {
                out.push(("PR1", f(&rod.pr1)));
                out.push(("PR2", f(&rod.pr2)));
            }
            out.push(("DM1", f(&s.dm1)));
        }
        if let Some(b) = &linkage.bar {
            out.push(("AR1", f(&b.ar1)));
            out.push(("AR2", f(&b.ar2)));
        }
    }
    out
}

/// The JSON of one position.
pub fn position_json(susp: &Suspension, row: &Row) -> Value {
    let mut pts = Map::new();
    for (name, q) in moved_points(susp, row) {
        pts.insert(name.into(), point(&q));
    }
    let mut ch = Map::new();
    for (c, v) in row.position.characteristics.iter() {
        ch.insert(c.key().into(), opt(v));
    }
    let mut v = json!({
        "travel": num(row.position.travel),
        "steer": num(row.position.steer),
        "hardpoints": pts,
        "characteristics": ch,
    });
    if let (Some(r), Value::Object(m)) = (row.ride, &mut v) {
        let ride: Map<String, Value> = r
            .ride
            .iter()
            .map(|(c, v)| (c.key().into(), opt(v)))
            .collect();
        m.insert("ride".into(), Value::Object(ride));
        let warnings: Vec<Value> = r.ride.warnings().into_iter().map(Value::String).collect();
        m.insert("warnings".into(), Value::Array(warnings));
    }
    v
}

fn to_json(susp: &Suspension, s: &Settings, rows: &[Row]) -> Value {
    json!({
        "name": susp.name,
        "frame": susp.frame.name(),
        "axle": susp.axle.name(),
        "side": susp.side().map(|s| s.to_string()).ok(),
        "mode": s.mode.name(),
        "travel_at": s.travel_at.name(),
        "positions": rows.iter().map(|r| position_json(susp, r)).collect::<Vec<_>>(),
    })
}

/// The linkage points of the CSV columns, in order.
const LINKAGE_POINTS: [&str; 5] = ["PR1", "PR2", "DM1", "AR1", "AR2"];

/// CSV header of a position row; `ride`: the file has a ride model (ride and linkage columns).
pub fn csv_header(ride: bool) -> Vec<String> {
    let mut h = vec!["travel".to_string(), "steer".to_string()];
    h.extend(Characteristic::ALL.iter().map(|c| c.key().to_string()));
    let mut names = vec!["LCA3", "UCA3", "TR2", "WCN", "SPN", "CP"];
    if ride {
        h.extend(RideCharacteristic::ALL.iter().map(|c| c.key().to_string()));
        names.extend(LINKAGE_POINTS);
    }
    for name in names {
        for axis in ["x", "y", "z"] {
            h.push(format!("{name}_{axis}"));
        }
    }
    h
}

/// CSV fields of a position row, matching [`csv_header`]`(ride)` (empty where a value is
/// undefined or the linkage has no such part).
pub fn csv_row(susp: &Suspension, ride: bool, row: &Row) -> Vec<String> {
    let p = row.position;
    let mut r = vec![csv_num(Some(p.travel)), csv_num(Some(p.steer))];
    r.extend(p.characteristics.iter().map(|(_, v)| csv_num(v)));
    if ride {
        r.extend(
            RideCharacteristic::ALL
                .iter()
                .map(|&c| csv_num(row.ride.and_then(|x| x.ride.get(c)))),
        );
    }
    let points = moved_points(susp, row);
    let coords = |q: &Point| [q.x, q.y, q.z].map(|v| csv_num(Some(v)));
    for (_, q) in &points[..6] {
        r.extend(coords(q));
    }
    if ride {
        for name in LINKAGE_POINTS {
            match points.iter().find(|(n, _)| *n == name) {
                Some((_, q)) => r.extend(coords(q)),
                None => r.extend(std::iter::repeat_n(String::new(), 3)),
            }
        }
    }
    r
}

fn csv(susp: &Suspension, ride: bool, rows: &[Row]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let internal = |e: csv::Error| CliError::Internal(e.to_string());
    w.write_record(csv_header(ride)).map_err(internal)?;
    for r in rows {
        w.write_record(csv_row(susp, ride, r)).map_err(internal)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Internal(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| CliError::Internal(e.to_string()))
}
