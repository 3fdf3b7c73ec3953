//! `hardpoint sweep`: curves over travel, steer or the roll+steer grid, their gradients, and
//! plots.

use crate::analyze::{Row, csv_header, csv_row, decimals, position_json, ride_decimals};
use crate::args::{Values, parse_mode, parse_travel_at, parse_value_list};
use crate::error::CliError;
use crate::output::{self, Format, csv_num, fixed, fixed_opt, num, opt};
use crate::plot;
use hardpoint_characteristics::curves::{
    CamberPeak, CurveEnd, DEFAULT_STEP, Derived, Grid, Key, OuterWheelCamber, Quantity, SweepSpec,
    Variable,
};
use hardpoint_characteristics::{Analyser, Characteristic, Position, RideCharacteristic, RidePose};
use hardpoint_kinematics::{Mode, PoseError, Suspension, TravelAt};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Grids with at least this many poses show a progress bar (on a terminal).
pub const PROGRESS_MIN_POSES: usize = 20_000;

/// Grids with fewer poses are solved on one thread.
const PARALLEL_MIN_POSES: usize = 256;

/// Arguments of `hardpoint sweep`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML).
    pub file: PathBuf,
    /// Travel in mm, bump positive: a range `-30:30:1.5` or a list. Alone: one curve per
    /// characteristic. With --steer: the full grid. A single value with --steer: the steering
    /// sweep at that travel. Default: −T:T in 40 steps (T from the file's `[analysis]` travel),
    /// or 0 when only --steer is given.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub travel: Option<Values>,
    /// Steering-rack displacement in mm (positive towards the vehicle's right): a range
    /// `-20:20:1` or a list. Default: 0.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_value_list)]
    pub steer: Option<Values>,
    /// roll (opposite wheel at the opposite travel) or bump (both wheels together).
    #[arg(long, value_parser = parse_mode)]
    pub mode: Option<Mode>,
    /// What travel measures: wheel-centre or lca3.
    #[arg(long, value_parser = parse_travel_at)]
    pub travel_at: Option<TravelAt>,
    /// Output format: csv (one row per pose), json, or table (a summary).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Write the output to this file (atomically) instead of stdout; the table summary is
    /// then printed on stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Characteristics or derived quantities to plot, comma separated (e.g.
    /// `camber,toe,camber_gain`). Default with --plot-out: camber,toe. A car file plots each
    /// wheel's characteristics and ride characteristics, the car keys (`ackermann`, …) and
    /// `road_wheel_angle` (both front wheels) against the swept motion; its default: along
    /// the steering wheel ackermann,road_wheel_angle,camber,toe, else camber,toe.
    #[arg(long, value_delimiter = ',', value_parser = plot::parse_plot_key)]
    pub plot: Option<Vec<plot::PlotKey>>,
    /// The plot file: `.svg` or `.png`.
    #[arg(long)]
    pub plot_out: Option<PathBuf>,
    /// Plot size in pixels, `WIDTHxHEIGHT` (default: 1000 wide, 560 per chart).
    #[arg(long, value_parser = plot::parse_size)]
    pub plot_size: Option<(u32, u32)>,
    /// Other suspension files to overlay in the plot and compare in the table (old vs new
    /// car), swept with the same settings.
    #[arg(long, num_args = 1..)]
    pub compare: Vec<PathBuf>,
    /// Skip the gradients (travel and steer gradients each cost two extra positions per pose)
    /// for the fastest sweep.
    #[arg(long)]
    pub no_gradients: bool,
    /// Motions of a car file (default: the steering wheel over −150:150:5, the Ackermann
    /// curve).
    #[command(flatten)]
    pub motion: crate::car::MotionArgs,
}

/// `sweep CAR.toml`: the car's positions (as `analyze` gives them) over the motions, CSV by
/// default, and their plot with `--plot-out`. The corner's options are refused by name.
fn run_car(args: &Args) -> Result<(), CliError> {
    let corner_only = [
        ("--travel", args.travel.is_some()),
        ("--steer", args.steer.is_some()),
        ("--mode", args.mode.is_some()),
        ("--travel-at", args.travel_at.is_some()),
        ("--compare", !args.compare.is_empty()),
    ];
    if let Some((flag, _)) = corner_only.iter().find(|(_, given)| *given) {
        return Err(CliError::input(format!(
            "{}: {flag} is for a corner file; a car sweeps --heave, --roll, --pitch and --steering-wheel",
            args.file.display()
        )));
    }
    let plot = match (&args.plot, &args.plot_out) {
        (Some(_), None) => {
            return Err(CliError::input(
                "--plot needs --plot-out FILE.svg or FILE.png",
            ));
        }
        (keys, Some(path)) => Some(crate::car::CarPlot {
            keys: keys.as_deref(),
            path,
            size: args.plot_size,
        }),
        (None, None) => None,
    };
    crate::car::run(
        &args.file,
        &args.motion,
        &crate::car::sweep_angles(),
        args.format,
        args.out.as_deref(),
        plot.as_ref(),
    )
}

/// The corner keys of `--plot`; a car key is refused by name.
fn corner_keys(file: &std::path::Path, keys: &[plot::PlotKey]) -> Result<Vec<Key>, CliError> {
    keys.iter()
        .map(|k| match k {
            plot::PlotKey::Corner(k) => Ok(*k),
            other => Err(CliError::input(format!(
                "{}: --plot {other} is for a car file; a corner plots its characteristics, derived quantities and ride characteristics",
                file.display()
            ))),
        })
        .collect()
}

/// One suspension of the sweep (the main one or a compared one).
pub struct Swept {
    /// The file as given.
    pub file: String,
    /// Its contents.
    pub susp: Suspension,
    /// The solved sweep.
    pub grid: Grid,
    /// Its analyser (for the ride characteristics of each pose).
    pub analyser: Analyser,
    /// Wall time of the solve (s).
    pub seconds: f64,
}

impl Swept {
    /// The linkage and ride characteristics of a pose of the sweep; `None` without a ride
    /// model or where the linkage cannot be placed ([`ride_notes`] says where).
    pub fn ride(&self, p: &Position) -> Option<RidePose> {
        self.analyser.ride(p).and_then(Result::ok)
    }

    /// The name for legends and tables: the file's name, else its file name.
    pub fn name(&self) -> String {
        self.susp.name.clone().unwrap_or_else(|| {
            std::path::Path::new(&self.file)
                .file_name()
                .map_or(self.file.clone(), |f| f.to_string_lossy().into_owned())
        })
    }
}

pub fn run(args: Args) -> Result<(), CliError> {
    // A car file names its corner files: its positions, one row each.
    if std::fs::read_to_string(&args.file).is_ok_and(|t| hardpoint_car::is_car_file(&t)) {
        return run_car(&args);
    }
    if let Some(flag) = args.motion.first_given() {
        return Err(CliError::input(format!(
            "{}: {flag} is for a car file (one with front = … and rear = …); a corner sweeps --travel and --steer (mm of rack)",
            args.file.display()
        )));
    }
    let susp = Suspension::load(&args.file)?;
    let file = args.file.display().to_string();
    let t = susp.analysis.travel;
    let travels = match (&args.travel, &args.steer) {
        (Some(v), _) => v.0.clone(),
        (None, Some(_)) => vec![0.0],
        (None, None) => (0..=40).map(|i| -t + t / 20.0 * f64::from(i)).collect(),
    };
    let steers = args.steer.clone().map_or_else(|| vec![0.0], |v| v.0);
    let mode = args.mode.unwrap_or(susp.analysis.mode);
    let at = args.travel_at.unwrap_or(susp.analysis.travel_at);
    let mut spec = SweepSpec::new(travels, steers, mode, at);
    if args.no_gradients {
        spec.options.travel_gradients = false;
        spec.options.steer_gradients = false;
    }

    let keys = match (&args.plot, &args.plot_out) {
        (Some(_), None) => {
            return Err(CliError::input(
                "--plot needs --plot-out FILE.svg or FILE.png",
            ));
        }
        (Some(k), Some(_)) => corner_keys(&args.file, k)?,
        (None, Some(_)) => vec![
            Key::Characteristic(Characteristic::Camber),
            Key::Characteristic(Characteristic::Toe),
        ],
        (None, None) => Vec::new(),
    };
    if let Some(p) = &args.plot_out {
        plot::format_of(p)?;
    }

    let main = sweep_file(&file, susp, &spec)?;
    let mut compared = Vec::new();
    for f in &args.compare {
        let shown = f.display().to_string();
        let s = Suspension::load(f)?;
        compared.push(sweep_file(&shown, s, &spec)?);
    }

    // Notes on curves that end early go to stderr, so stdout stays valid CSV/JSON.
    for s in std::iter::once(&main).chain(&compared) {
        for (curve, end) in s
            .grid
            .curves
            .iter()
            .flat_map(|c| c.ends.iter().map(move |e| (c, e)))
        {
            eprintln!(
                "hardpoint: note: {}: {}",
                s.file,
                note(curve.along, curve.fixed, end)
            );
        }
    }

    for s in std::iter::once(&main).chain(&compared) {
        for n in ride_notes(s) {
            eprintln!("hardpoint: note: {}: {n}", s.file);
        }
    }

    let text = match args.format {
        Format::Csv => csv(&main)?,
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&main, &compared))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        Format::Table => table(&main, &compared),
    };
    output::emit(args.out.as_deref(), &text)?;
    if args.out.is_some() && args.format != Format::Table {
        output::emit(None, &table(&main, &compared))?;
    }

    if let Some(path) = &args.plot_out {
        let inputs: Vec<plot::Input> = std::iter::once(&main)
            .chain(&compared)
            .map(|s| plot::Input {
                name: s.name(),
                grid: &s.grid,
            })
            .collect();
        plot::render(
            &plot::Plot {
                keys: &keys,
                axle: main.susp.axle,
                travel_at: at,
                size: args.plot_size,
                inputs: &inputs,
            },
            path,
        )?;
    }
    Ok(())
}

/// Where a sweep's linkage cannot be placed (its ride values are left empty there) and
/// where a ride value is outside its working range: the first pose of each curve.
fn ride_notes(s: &Swept) -> Vec<String> {
    let mut out = vec![];
    for c in &s.grid.curves {
        let mut failed = false;
        let mut warned = false;
        for smp in &c.samples {
            match s.analyser.ride(&smp.position) {
                Some(Err(e)) if !failed => {
                    failed = true;
                    out.push(format!("ride values left empty from here: {e}"));
                }
                Some(Ok(r)) if !warned => {
                    if let Some(w) = r.ride.warnings().first() {
                        warned = true;
                        out.push(format!(
                            "at travel {} mm, steer {} mm: {w}",
                            fixed(smp.position.travel, 2),
                            fixed(smp.position.steer, 2)
                        ));
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// Loads the analyser of a file and solves the sweep on it.
fn sweep_file(file: &str, susp: Suspension, spec: &SweepSpec) -> Result<Swept, CliError> {
    let analyser = Analyser::new(&susp).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let start = std::time::Instant::now();
    let grid = solve(&analyser, spec);
    Ok(Swept {
        file: file.to_string(),
        susp,
        grid,
        analyser,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Solves the sweep: curves split over the machine's cores, with a progress bar for large
/// grids (drawn only on a terminal).
pub fn solve(analyser: &Analyser, spec: &SweepSpec) -> Grid {
    let n = spec.curve_count();
    let per_curve = spec.pose_count() / n.max(1);
    let bar = (spec.pose_count() >= PROGRESS_MIN_POSES).then(|| {
        let b = indicatif::ProgressBar::with_draw_target(
            Some(spec.pose_count() as u64),
            indicatif::ProgressDrawTarget::stderr(),
        );
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{spinner} sweep {bar:40} {pos}/{len} poses, {eta} left",
        ) {
            b.set_style(style);
        }
        b
    });
    let threads = if spec.pose_count() < PARALLEL_MIN_POSES {
        1
    } else {
        std::thread::available_parallelism()
            .map_or(1, |p| p.get())
            .min(n)
            .max(1)
    };
    let chunk = n.div_ceil(threads);
    let curves = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|k| {
                let bar = bar.clone();
                s.spawn(move || {
                    (k * chunk..((k + 1) * chunk).min(n))
                        .map(|i| {
                            let c = spec.curve(analyser, i);
                            if let Some(b) = &bar {
                                b.inc(per_curve as u64);
                            }
                            c
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect()
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Grid::from_curves(analyser, spec.clone(), curves)
}

/// A note on a curve end, naming the curve.
fn note(along: Variable, fixed: f64, end: &CurveEnd) -> String {
    format!("curve at {} {} mm: {end}", along.other(), fixed + 0.0)
}

/// The joint a pose error names, and whether it is on the opposite wheel.
fn joint_of(e: &PoseError) -> (Option<String>, bool) {
    match e {
        PoseError::Unreachable { joint, .. } => (Some(joint.hardpoint().to_string()), false),
        PoseError::OppositeWheel { joint, .. } => (Some(joint.hardpoint().to_string()), true),
        _ => (None, false),
    }
}

/// CSV: one row per pose — travel, steer, every characteristic, the moved points (file
/// frame), then the derived quantities.
fn csv(s: &Swept) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let internal = |e: csv::Error| CliError::Internal(e.to_string());
    let ride = s.analyser.ride_model().is_some();
    let mut header = csv_header(ride);
    header.extend(Quantity::ALL.iter().map(|q| q.key().to_string()));
    w.write_record(header).map_err(internal)?;
    for sample in s.grid.samples() {
        let r = s.ride(&sample.position);
        let row = Row {
            position: &sample.position,
            ride: r.as_ref(),
        };
        let mut row = csv_row(&s.susp, ride, &row);
        row.extend(sample.derived.iter().map(|(_, v)| csv_num(v)));
        w.write_record(row).map_err(internal)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Internal(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| CliError::Internal(e.to_string()))
}

fn derived_json(d: &Derived) -> Value {
    let mut m = Map::new();
    for (q, v) in d.iter() {
        m.insert(q.key().into(), opt(v));
    }
    Value::Object(m)
}

fn peak_json(p: &CamberPeak) -> Value {
    json!({ "camber": num(p.camber), "travel": num(p.travel), "steer": num(p.steer) })
}

fn outer_json(o: Option<OuterWheelCamber>, into_turn: f64) -> Value {
    match o {
        None => Value::Null,
        Some(o) => json!({
            "max_camber": num(o.max.camber),
            "travel": num(o.max.travel),
            "steer": num(o.max.steer),
            "poses": o.poses,
            "positive": o.is_positive(),
            "into_turn_steer_sign": num(into_turn),
            "countersteer": o.countersteer.as_ref().map_or(Value::Null, peak_json),
        }),
    }
}

fn grid_json(s: &Swept) -> Value {
    let g = &s.grid;
    let spec = &g.spec;
    let along = spec.along();
    let curves: Vec<Value> = g
        .curves
        .iter()
        .map(|c| {
            let ends: Vec<Value> = c
                .ends
                .iter()
                .map(|e| {
                    let (joint, opposite) = joint_of(&e.error);
                    json!({
                        "at": num(e.at),
                        "last": e.last.map_or(Value::Null, num),
                        "joint": joint,
                        "opposite_wheel": opposite,
                        "message": note(c.along, c.fixed, e),
                    })
                })
                .collect();
            let positions: Vec<Value> = c
                .samples
                .iter()
                .map(|smp| {
                    let r = s.ride(&smp.position);
                    let row = Row {
                        position: &smp.position,
                        ride: r.as_ref(),
                    };
                    let mut p = position_json(&s.susp, &row);
                    if let Value::Object(m) = &mut p {
                        m.insert("derived".into(), derived_json(&smp.derived));
                    }
                    p
                })
                .collect();
            json!({
                along.other().key(): num(c.fixed),
                "ends": ends,
                "positions": positions,
            })
        })
        .collect();
    json!({
        "name": s.susp.name,
        "file": s.file,
        "frame": s.susp.frame.name(),
        "axle": s.susp.axle.name(),
        "side": s.susp.side().map(|s| s.to_string()).ok(),
        "mode": spec.options.mode.name(),
        "travel_at": spec.options.at.name(),
        "along": along.key(),
        "travels": spec.travels.iter().map(|&v| num(v)).collect::<Vec<_>>(),
        "steers": spec.steers.iter().map(|&v| num(v)).collect::<Vec<_>>(),
        "gradient_step": num(spec.options.step),
        "poses": spec.pose_count(),
        "solved": g.solved(),
        "reference": g.reference().map_or(Value::Null, |r| json!({
            "travel": num(r.position.travel),
            "steer": num(r.position.steer),
            "derived": derived_json(&r.derived),
        })),
        "outer_wheel": outer_json(g.outer_wheel_camber(), g.into_turn_steer_sign),
        "curves": curves,
    })
}

fn to_json(main: &Swept, compared: &[Swept]) -> Value {
    let mut v = grid_json(main);
    if !compared.is_empty()
        && let Value::Object(m) = &mut v
    {
        m.insert(
            "compare".into(),
            Value::Array(compared.iter().map(grid_json).collect()),
        );
    }
    v
}

/// Decimal places of a derived quantity in tables.
fn derived_decimals(q: Quantity) -> usize {
    match q.unit() {
        "deg/mm" => 5,
        "mm" | "mm/deg" => 3,
        _ => 4,
    }
}

fn key_decimals(k: Key) -> usize {
    match k {
        Key::Characteristic(c) => decimals(c),
        Key::Derived(q) => derived_decimals(q),
        Key::Ride(r) => ride_decimals(r),
    }
}

fn range_text(values: &[f64]) -> String {
    match (values.first(), values.last()) {
        (Some(a), Some(b)) if values.len() > 1 => format!(
            "{} … {} mm ({} values)",
            fixed(*a, 2),
            fixed(*b, 2),
            values.len()
        ),
        (Some(a), _) => format!("{} mm", fixed(*a, 2)),
        _ => "none".into(),
    }
}

fn outer_text(g: &Grid) -> String {
    let Some(o) = g.outer_wheel_camber() else {
        return "— (bump mode: no outer wheel)".into();
    };
    let mut t = format!(
        "max camber {} deg at travel {} mm, steer {} mm ({} poses): {}",
        fixed(o.max.camber, 4),
        fixed(o.max.travel, 2),
        fixed(o.max.steer, 2),
        o.poses,
        if o.is_positive() {
            "POSITIVE — the outer wheel gains positive camber"
        } else {
            "stays negative"
        }
    );
    if let Some(c) = o.countersteer {
        let _ = write!(
            t,
            "; steered out of the turn (countersteer): max {} deg at travel {} mm, steer {} mm",
            fixed(c.camber, 4),
            fixed(c.travel, 2),
            fixed(c.steer, 2)
        );
    }
    t
}

/// The human summary: gradients at the reference (per suspension and per curve), the range
/// of every quantity, the outer-wheel camber check and the curve ends.
fn table(main: &Swept, compared: &[Swept]) -> String {
    let mut out = String::new();
    let g = &main.grid;
    let spec = &g.spec;
    let axle = main.susp.axle;
    let side = main.susp.side().map(|s| s.to_string()).unwrap_or_default();
    let _ = writeln!(
        out,
        "{} — {} axle, {side} corner; mode {}, travel at {}",
        main.name(),
        axle,
        spec.options.mode,
        spec.options.at.name().replace('_', " "),
    );
    let _ = writeln!(
        out,
        "sweep: travel {} × steer {}: {} poses requested, {} solved in {:.2} ms",
        range_text(&spec.travels),
        range_text(&spec.steers),
        spec.pose_count(),
        g.solved(),
        main.seconds * 1e3
    );
    let all: Vec<&Swept> = std::iter::once(main).chain(compared).collect();
    let label_w = Characteristic::ALL
        .iter()
        .map(|c| c.label(axle).chars().count())
        .chain(Quantity::ALL.iter().map(|q| q.label().chars().count()))
        .chain(
            RideCharacteristic::ALL
                .iter()
                .map(|c| c.label().chars().count()),
        )
        .max()
        .unwrap_or(10);
    let col_w = 14;

    // Gradients at the reference, one column per suspension.
    let _ = writeln!(
        out,
        "\ngradients at the reference (central differences on the solver, h = {} mm):",
        DEFAULT_STEP
    );
    let _ = write!(out, "{:<label_w$}  {:<7}", "", "");
    for s in &all {
        let name: String = s.name().chars().take(col_w - 1).collect();
        let _ = write!(out, "{name:>col_w$}");
    }
    out.push('\n');
    let _ = write!(out, "{:<label_w$}  {:<7}", "at travel, steer (mm)", "");
    for s in &all {
        let at = s.grid.reference().map_or("—".into(), |r| {
            format!(
                "{}, {}",
                fixed(r.position.travel, 1),
                fixed(r.position.steer, 1)
            )
        });
        let _ = write!(out, "{at:>col_w$}");
    }
    out.push('\n');
    for q in Quantity::ALL {
        let _ = write!(out, "{:<label_w$}  {:<7}", q.label(), q.unit());
        for s in &all {
            let v = s.grid.reference().and_then(|r| r.derived.get(q));
            let _ = write!(out, "{:>col_w$}", fixed_opt(v, derived_decimals(q), "—"));
        }
        out.push('\n');
    }

    // Per curve, for grids.
    if g.curves.len() > 1 {
        let along = spec.along();
        let cols: &[Quantity] = match along {
            Variable::Travel => &[
                Quantity::CamberGain,
                Quantity::BumpSteer,
                Quantity::RollCamber,
                Quantity::RollCentreMigration,
                Quantity::TrackRate,
                Quantity::ToePerRack,
                Quantity::SteeringRatio,
            ],
            Variable::Steer => &Quantity::STEER_GRADIENTS,
        };
        let _ = writeln!(
            out,
            "\ngradients of the main suspension at {} nearest 0, per curve:",
            along.key()
        );
        let w = 12;
        let _ = write!(out, "{:>10}", format!("{} mm", along.other()));
        for q in cols {
            let _ = write!(out, "{:>w$}", short(*q));
        }
        out.push('\n');
        let _ = write!(out, "{:>10}", "");
        for q in cols {
            let _ = write!(out, "{:>w$}", q.unit());
        }
        out.push('\n');
        for c in &g.curves {
            let _ = write!(out, "{:>10}", fixed(c.fixed, 2));
            for q in cols {
                let v = c.reference().and_then(|r| r.derived.get(*q));
                let _ = write!(out, "{:>w$}", fixed_opt(v, derived_decimals(*q), "—"));
            }
            out.push('\n');
        }
    }

    // Ranges over the sweep.
    let _ = writeln!(out, "\nrange over the sweep (main suspension):");
    let _ = writeln!(
        out,
        "{:<label_w$}  {:<7}{:>12} {:<20}{:>12} at (travel, steer)",
        "", "", "min", "at (travel, steer)", "max"
    );
    // The ride characteristics of a suspension with an actuation or bar.
    let ride = main.analyser.ride_model().is_some();
    let keys = Characteristic::ALL
        .into_iter()
        .map(Key::Characteristic)
        .chain(Quantity::ALL.into_iter().map(Key::Derived))
        .chain(
            RideCharacteristic::ALL
                .into_iter()
                .map(Key::Ride)
                .filter(|_| ride),
        );
    for k in keys {
        let _ = write!(out, "{:<label_w$}  {:<7}", k.label(axle), k.unit());
        match g.extremes(k) {
            Some(((lo, ls), (hi, hs))) => {
                let at = |s: &hardpoint_characteristics::curves::Sample| {
                    format!(
                        "({}, {})",
                        fixed(s.position.travel, 2),
                        fixed(s.position.steer, 2)
                    )
                };
                let d = key_decimals(k);
                let _ = writeln!(
                    out,
                    "{:>12} {:<20}{:>12} {}",
                    fixed(lo, d),
                    at(ls),
                    fixed(hi, d),
                    at(hs)
                );
            }
            None => {
                let _ = writeln!(out, "{:>12}", "—");
            }
        }
    }

    let into = if g.into_turn_steer_sign < 0.0 {
        "≤"
    } else {
        "≥"
    };
    let _ = writeln!(
        out,
        "\nouter wheel (roll mode: the modelled wheel in bump, travel ≥ 0, steered into the turn, steer {into} 0):"
    );
    for s in &all {
        let _ = writeln!(out, "  {}: {}", s.name(), outer_text(&s.grid));
    }
    let notes: Vec<String> = all
        .iter()
        .flat_map(|s| {
            s.grid.curves.iter().flat_map(move |c| {
                c.ends
                    .iter()
                    .map(move |e| format!("  {}: {}", s.file, note(c.along, c.fixed, e)))
            })
        })
        .collect();
    if !notes.is_empty() {
        let _ = writeln!(out, "\nnotes:");
        for n in notes {
            let _ = writeln!(out, "{n}");
        }
    }
    out
}

/// A short column heading.
fn short(q: Quantity) -> &'static str {
    match q {
        Quantity::CamberGain => "camber gain",
        Quantity::BumpSteer => "bump steer",
        Quantity::RollCamber => "roll camber",
        Quantity::RollCentreMigration => "RC migr.",
        Quantity::TrackRate => "track rate",
        Quantity::ToePerRack => "toe/rack",
        Quantity::SteerAnglePerRack => "steer/rack",
        Quantity::SteeringRatio => "ratio",
        other => other.key(),
    }
}
