//! `hardpoint export`: a corner's named points and members, per pose, as CSV or STEP.

use crate::error::CliError;
use crate::import::parse_unit;
use crate::output;
use hardpoint_cad::export::{ExportOptions, PoseKind, car_geometry_sides, csv, geometry};
use hardpoint_cad::{CadFrame, Unit, step};
use hardpoint_kinematics::Suspension;
use std::path::PathBuf;

/// Export formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ExportFormat {
    /// `name,x,y,z` rows (what `hardpoint import` reads back).
    Csv,
    /// STEP AP214: named points and member polylines, one curve set per pose.
    Step,
    /// An Excel workbook: the points, the characteristics at −T, 0, +T and a travel sweep
    /// (needs -o).
    Xlsx,
    /// Binary STL of the tubes (hardpoint-loads' sizes) and the tyre, for clearance checks
    /// (needs -o).
    Stl,
}

/// Which poses to export.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PoseArg {
    /// The reference position.
    Ride,
    /// + the file's analysis travel.
    Bump,
    /// − the file's analysis travel.
    Droop,
    /// The rack moved by --steer each way.
    Steer,
    /// All of the above.
    All,
}

/// Arguments of `hardpoint export`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML), or a car file: its four corners, names prefixed FL_, FR_, RL_,
    /// RR_ (csv and step).
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum)]
    pub format: ExportFormat,
    /// Poses to export: ride, bump, droop (± the file's analysis travel), steer (the rack
    /// ± --steer) or all.
    #[arg(long, value_enum, default_value_t = PoseArg::Ride)]
    pub pose: PoseArg,
    /// The frame to write in: sae, iso, lotus or solidworks (x forward, y up, z right).
    /// Default: the file's.
    #[arg(long, value_parser = CadFrame::parse)]
    pub frame: Option<CadFrame>,
    /// The unit to write in: mm, in or m.
    #[arg(long, value_parser = parse_unit, default_value = "mm")]
    pub units: Unit,
    /// Rack travel of the steered poses (mm).
    #[arg(long, default_value_t = 20.0, value_parser = crate::args::parse_number)]
    pub steer: f64,
    /// The file to write (atomically); stdout without it.
    #[arg(short, long, visible_alias = "out")]
    pub output: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let file = args.file.display().to_string();
    let car = std::fs::read_to_string(&args.file)
        .is_ok_and(|t| hardpoint_car::is_car_file(&t))
        .then(|| hardpoint_car::CarFile::load(&args.file))
        .transpose()?;
    let susp = match &car {
        Some(c) => c.front.clone(),
        None => Suspension::load(&args.file)?,
    };
    let poses: &[PoseKind] = match args.pose {
        PoseArg::Ride => &[PoseKind::Ride],
        PoseArg::Bump => &[PoseKind::Bump],
        PoseArg::Droop => &[PoseKind::Droop],
        PoseArg::Steer => &[PoseKind::RackLeft, PoseKind::RackRight],
        PoseArg::All => &PoseKind::ALL,
    };
    let opts = ExportOptions {
        frame: args.frame.unwrap_or(susp.frame.into()),
        unit: args.units,
        steer: args.steer,
    };
    let input = |e: &dyn std::fmt::Display| CliError::input(format!("{file}: {e}"));
    let sets = match &car {
        Some(c) => car_geometry_sides(
            (&c.front, c.front_right.as_ref()),
            (&c.rear, c.rear_right.as_ref()),
            poses,
            &opts,
        ),
        None => geometry(&susp, poses, &opts),
    }
    .map_err(|e| input(&e))?;
    let title = car
        .as_ref()
        .map_or(susp.name.clone(), |c| c.name.clone())
        .unwrap_or_else(|| "corner".into());
    if car.is_some() && matches!(args.format, ExportFormat::Xlsx | ExportFormat::Stl) {
        return Err(input(
            &"xlsx and stl take a corner file; a car exports as csv or step",
        ));
    }
    let text = match args.format {
        ExportFormat::Csv => csv(&title, &sets, &opts),
        ExportFormat::Step => step::write(&sets, opts.unit, &title, &timestamp()),
        ExportFormat::Xlsx | ExportFormat::Stl => {
            let ext = if args.format == ExportFormat::Xlsx {
                "xlsx"
            } else {
                "stl"
            };
            let Some(out) = &args.output else {
                return Err(CliError::input(format!(
                    "--format {ext} writes a file: give -o FILE.{ext}"
                )));
            };
            let bytes = match args.format {
                ExportFormat::Xlsx => hardpoint_cad::xlsx::write(&susp, &sets, &opts),
                _ => hardpoint_cad::stl::solids(&susp, &sets, opts.unit.mm()).map(|t| {
                    hardpoint_cad::stl::binary(&t, susp.name.as_deref().unwrap_or("corner"))
                }),
            }
            .map_err(|e| CliError::input(format!("{file}: {e}")))?;
            return output::write_file(out, &bytes);
        }
    };
    output::emit(args.output.as_deref(), &text)
}

/// The current UTC time as ISO 8601, or `SOURCE_DATE_EPOCH`'s when set (reproducible files).
fn timestamp() -> String {
    let secs = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs() as i64)
        });
    iso8601(secs)
}

/// Seconds since 1970-01-01T00:00:00 UTC as ISO 8601 (`2026-12-22T08:30:00`): the civil
/// date from the day count by H. Hinnant's `civil_from_days` ("chrono-Compatible Low-Level
/// Date Algorithms").
fn iso8601(secs: i64) -> String {
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn dates_of_known_instants() {
        // Checked with Python's datetime.utcfromtimestamp.
        for (secs, want) in [
            (0, "1970-01-01T00:00:00"),
            (951_782_400, "2000-02-29T00:00:00"),
            (1_798_434_000, "2026-12-28T05:00:00"),
            (-1, "1969-12-31T23:59:59"),
        ] {
            assert_eq!(super::iso8601(secs), want);
        }
    }
}
