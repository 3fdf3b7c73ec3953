//! `hardpoint analyze`.

use crate::args::{Values, parse_mode, parse_number, parse_travel_at, parse_value_list};
use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt, point};
use hardpoint_characteristics::{Analyser, Characteristic, Position};
use hardpoint_kinematics::{Mode, Suspension, TravelAt};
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
}

/// The resolved settings of an analysis.
pub struct Settings {
    pub travels: Vec<f64>,
    pub steer: f64,
    pub mode: Mode,
    pub travel_at: TravelAt,
}

pub fn run(args: Args) -> Result<(), CliError> {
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
    let text = match args.format {
        Format::Table => table(&susp, &settings, &positions),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&susp, &settings, &positions))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        Format::Csv => csv(&susp, &positions)?,
    };
    output::emit(args.out.as_deref(), &text)
}

/// Decimal places for a unit in tables.
pub fn decimals(c: Characteristic) -> usize {
    match c.unit() {
        "deg" => 4,
        _ => 3,
    }
}

fn table(susp: &Suspension, s: &Settings, positions: &[Position]) -> String {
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
        .max()
        .unwrap_or(10);
    let col_w = 11;
    let _ = write!(out, "{:<label_w$}  {:<4}", "travel (mm)", "");
    for p in positions {
        let _ = write!(out, "{:>col_w$}", fixed(p.travel, 2));
    }
    out.push('\n');
    for c in Characteristic::ALL {
        let _ = write!(out, "{:<label_w$}  {:<4}", c.label(susp.axle), c.unit());
        for p in positions {
            let v = p.characteristics.get(c);
            let _ = write!(out, "{:>col_w$}", fixed_opt(v, decimals(c), "—"));
        }
        out.push('\n');
        if c == Characteristic::Tr2WcnDistance {
            let _ = writeln!(
                out,
                "{:-<width$}",
                "",
                width = label_w + 6 + col_w * positions.len()
            );
        }
    }
    out
}

/// The moved points of a position, in the file frame.
pub fn moved_points(
    susp: &Suspension,
    p: &Position,
) -> [(&'static str, hardpoint_kinematics::Point); 6] {
    let f = |q| susp.to_file_frame(q);
    [
        ("LCA3", f(&p.pose.lca3)),
        ("UCA3", f(&p.pose.uca3)),
        ("TR2", f(&p.pose.tr2)),
        ("WCN", f(&p.pose.wcn)),
        ("SPN", f(&p.pose.spn)),
        ("CP", f(&p.pose.cp)),
    ]
}

/// The JSON of one position.
pub fn position_json(susp: &Suspension, p: &Position) -> Value {
    let mut pts = Map::new();
    for (name, q) in moved_points(susp, p) {
        pts.insert(name.into(), point(&q));
    }
    let mut ch = Map::new();
    for (c, v) in p.characteristics.iter() {
        ch.insert(c.key().into(), opt(v));
    }
    json!({
        "travel": num(p.travel),
        "steer": num(p.steer),
        "hardpoints": pts,
        "characteristics": ch,
    })
}

fn to_json(susp: &Suspension, s: &Settings, positions: &[Position]) -> Value {
    json!({
        "name": susp.name,
        "frame": susp.frame.name(),
        "axle": susp.axle.name(),
        "side": susp.side().map(|s| s.to_string()).ok(),
        "mode": s.mode.name(),
        "travel_at": s.travel_at.name(),
        "positions": positions.iter().map(|p| position_json(susp, p)).collect::<Vec<_>>(),
    })
}

/// CSV header of a position row.
pub fn csv_header() -> Vec<String> {
    let mut h = vec!["travel".to_string(), "steer".to_string()];
    h.extend(Characteristic::ALL.iter().map(|c| c.key().to_string()));
    for name in ["LCA3", "UCA3", "TR2", "WCN", "SPN", "CP"] {
        for axis in ["x", "y", "z"] {
            h.push(format!("{name}_{axis}"));
        }
    }
    h
}

/// CSV fields of a position row.
pub fn csv_row(susp: &Suspension, p: &Position) -> Vec<String> {
    let mut r = vec![csv_num(Some(p.travel)), csv_num(Some(p.steer))];
    r.extend(p.characteristics.iter().map(|(_, v)| csv_num(v)));
    for (_, q) in moved_points(susp, p) {
        r.extend([q.x, q.y, q.z].map(|v| csv_num(Some(v))));
    }
    r
}

fn csv(susp: &Suspension, positions: &[Position]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let internal = |e: csv::Error| CliError::Internal(e.to_string());
    w.write_record(csv_header()).map_err(internal)?;
    for p in positions {
        w.write_record(csv_row(susp, p)).map_err(internal)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Internal(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| CliError::Internal(e.to_string()))
}
