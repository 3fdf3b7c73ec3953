//! `hardpoint import`: a CAD or spreadsheet point table to a suspension file.

use crate::error::CliError;
use crate::output::{self, fixed};
use hardpoint_cad::{AxisMap, CadFrame, How, ImportOptions, PointId, Unit};
use hardpoint_kinematics::{Axle, FileError, Suspension};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `hardpoint import`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The point table: CSV or text (`name, x, y, z` rows, any delimiter, a header or none),
    /// or a spreadsheet (.xlsx, .xls, .xlsb, .ods) laid out the same way.
    pub points: PathBuf,
    /// The spreadsheet's sheet to read (default: the first).
    #[arg(long)]
    pub sheet: Option<String>,
    /// The suspension file to write (atomically).
    #[arg(short, long, visible_alias = "out")]
    pub output: PathBuf,
    /// Reorder or negate the table's columns first: for the x, y, z of --frame, the table's
    /// column holding it (`z,x,y`, `x,-z,y`).
    #[arg(long, value_parser = AxisMap::parse)]
    pub map: Option<AxisMap>,
    /// The frame of the table's points (after --map): sae, iso, lotus or solidworks (x
    /// forward, y up, z right). Default: the frame the table states (a `hardpoint export`
    /// CSV), else the --base file's frame, else iso.
    #[arg(long, value_parser = CadFrame::parse)]
    pub frame: Option<CadFrame>,
    /// The table's unit: mm, m or in. Default: the unit the table states, else guessed from
    /// the link lengths (and said so).
    #[arg(long, value_parser = parse_unit)]
    pub units: Option<Unit>,
    /// Match a name by hand: `--name 'LWB F=LCA1'` (repeatable).
    #[arg(long = "name", value_parser = parse_name, value_name = "CAD_NAME=POINT")]
    pub names: Vec<(String, PointId)>,
    /// Take everything that is not a point (wheel, vehicle, analysis, actuation layout and
    /// rates, load cases) from this suspension file; the file is written in its frame.
    #[arg(long)]
    pub base: Option<PathBuf>,
    /// Mirror the table's points onto the other side of the car (negate the lateral axis).
    #[arg(long)]
    pub mirror: bool,
    /// The corner's axle (front or rear), needed without --base.
    #[arg(long, value_parser = parse_axle)]
    pub axle: Option<Axle>,
}

/// Parses `--units`.
pub fn parse_unit(s: &str) -> Result<Unit, String> {
    Unit::from_word(s).ok_or_else(|| format!("unknown unit `{s}`: expected mm, m or in"))
}

fn parse_axle(s: &str) -> Result<Axle, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "front" => Ok(Axle::Front),
        "rear" => Ok(Axle::Rear),
        _ => Err(format!("unknown axle `{s}`: expected front or rear")),
    }
}

fn parse_name(s: &str) -> Result<(String, PointId), String> {
    let (cad, point) = s
        .rsplit_once('=')
        .ok_or_else(|| format!("`{s}`: expected CAD_NAME=POINT, e.g. 'LWB F=LCA1'"))?;
    let id = PointId::exact(point.trim()).ok_or_else(|| {
        let all: Vec<&str> = PointId::all().map(PointId::name).collect();
        format!(
            "`{s}`: `{point}` is not a point (one of {})",
            all.join(", ")
        )
    })?;
    if cad.trim().is_empty() {
        return Err(format!("`{s}`: the CAD name is empty"));
    }
    Ok((cad.trim().to_string(), id))
}

pub fn run(args: Args) -> Result<(), CliError> {
    let file = args.points.display().to_string();
    let spreadsheet = args.points.extension().is_some_and(|e| {
        ["xlsx", "xls", "xlsb", "ods"]
            .iter()
            .any(|x| e.eq_ignore_ascii_case(x))
    });
    let table = if spreadsheet {
        let bytes = std::fs::read(&args.points)
            .map_err(|e| CliError::input(format!("{file}: cannot read the file: {e}")))?;
        hardpoint_cad::xlsx::read(&bytes, args.sheet.as_deref())
    } else {
        hardpoint_cad::table::parse(&FileError::read(&args.points)?)
    }
    .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let base = args.base.as_ref().map(Suspension::load).transpose()?;
    let opts = ImportOptions {
        map: args.map,
        frame: args.frame,
        units: args.units,
        names: args.names,
        mirror: args.mirror,
        axle: args.axle,
        name: None,
    };
    let out = hardpoint_cad::import_table(table, base.as_ref(), &opts)
        .map_err(|e| CliError::input(format!("{file}: {e}")))?;
    eprint!(
        "{}",
        report(&file, &args.output.display().to_string(), &out)
    );
    output::write_file(&args.output, out.toml.as_bytes())
}

/// What matched what, the unit and frames, notes and warnings: the import's report (stderr).
fn report(file: &str, to: &str, out: &hardpoint_cad::Imported) -> String {
    let mut r = String::new();
    let (table_frame, frame) = out.frames;
    let _ = writeln!(
        r,
        "import: {file} -> {to}: {} points; unit {} ({}); table frame {table_frame}, file frame {frame}",
        out.matches.len(),
        out.unit.0,
        out.unit.1
    );
    let w = out
        .matches
        .iter()
        .map(|m| m.row.name.chars().count())
        .max()
        .unwrap_or(4)
        .max(13);
    let _ = writeln!(
        r,
        "  {:<5} {:>5}  {:<w$}  {:<6}  {:>10} {:>10} {:>10}  (mm, {frame})",
        "point", "line", "name in table", "by", "x", "y", "z"
    );
    for m in &out.matches {
        let how = match m.how {
            How::Exact => "name",
            How::Alias => "alias",
            How::ByHand => "--name",
        };
        let _ = writeln!(
            r,
            "  {:<5} {:>5}  {:<w$}  {:<6}  {:>10} {:>10} {:>10}",
            m.point.name(),
            m.row.line,
            m.row.name,
            how,
            fixed(m.at.x, 3),
            fixed(m.at.y, 3),
            fixed(m.at.z, 3)
        );
    }
    for n in &out.notes {
        let _ = writeln!(r, "note: {n}");
    }
    for n in &out.warnings {
        let _ = writeln!(r, "warning: {n}");
    }
    let _ = writeln!(r, "checks passed: the corner assembles; wrote {to}");
    r
}
