//! `hardpoint check`: packaging through the whole motion (joint misalignment, rim and link
//! clearances, keep-out volumes, chassis-side planes) over the file's `[packaging]` grid.
//!
//! Exit status: 0 when the check ran, whatever its items say; with `--strict`, 3 when an item
//! fails; 2 for bad input, as every command.

use crate::error::CliError;
use crate::output::{self, fixed, num};
use hardpoint_kinematics::Suspension;
use hardpoint_packaging::{Item, Packaging, Report};
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Output format of `hardpoint check`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned text for people.
    Table,
    /// JSON for programs.
    Json,
}

/// Arguments of `hardpoint check`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Exit status: 0 when the check ran (failing items are reported, not an error); with --strict, 3 when any item fails; 2 for bad input."
)]
pub struct Args {
    /// Suspension file (TOML); its optional `[packaging]` section sets the grid, the rim,
    /// the joints' limits and bolts, keep-out volumes and chassis-side planes.
    pub file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Exit with status 3 when any item fails (for scripts).
    #[arg(long)]
    pub strict: bool,
    /// Write the output to this file (atomically) instead of stdout.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<(), CliError> {
    let susp = Suspension::load(&args.file)?;
    let file = args.file.display().to_string();
    let input = |e: &dyn std::fmt::Display| CliError::input(format!("{file}: {e}"));
    let packaging = Packaging::new(&susp).map_err(|e| input(&e))?;
    let report = packaging.check().map_err(|e| input(&e))?;
    let text = match args.format {
        Format::Table => table(&susp, &packaging, &report),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&susp, &report))
                .map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
    };
    output::emit(args.out.as_deref(), &text)?;
    let failed = report.items.iter().filter(|i| !i.pass).count();
    if args.strict && failed > 0 {
        return Err(CliError::Failed(format!(
            "{file}: {failed} of {} packaging items fail",
            report.items.len()
        )));
    }
    Ok(())
}

fn table(susp: &Suspension, packaging: &Packaging, report: &Report) -> String {
    let g = packaging.spec().grid;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} — packaging over travel ±{} mm (at {}) × rack ±{} mm, {} × {} poses",
        susp.name.as_deref().unwrap_or("suspension"),
        fixed(g.travel, 1),
        susp.analysis.travel_at,
        fixed(g.rack, 1),
        g.n_travel,
        g.n_rack
    );
    let _ = writeln!(
        out,
        "{:<15}{:<28}{:>9}{:>8}  {:<5}{:>8}{:>8}",
        "check", "parts", "worst", "limit", "", "travel", "steer"
    );
    for i in &report.items {
        let _ = writeln!(
            out,
            "{:<15}{:<28}{:>9}{:>8}  {:<5}{:>8}{:>8}",
            i.check.key(),
            i.parts.join(" / "),
            fixed(i.worst, 2),
            fixed(i.limit, 1),
            if i.pass { "pass" } else { "FAIL" },
            fixed(i.at.travel, 1),
            fixed(i.at.steer, 1),
        );
    }
    let failed = report.items.iter().filter(|i| !i.pass).count();
    let _ = writeln!(
        out,
        "{} items, {failed} failing (deg for misalignment, mm otherwise; clearances pass at or above their limit, the rest at or below)",
        report.items.len()
    );
    out
}

fn item_json(i: &Item) -> Value {
    json!({
        "check": i.check.key(),
        "parts": i.parts,
        "worst": num(i.worst),
        "limit": num(i.limit),
        "pass": i.pass,
        "at": {
            "travel": num(i.at.travel),
            "steer": num(i.at.steer),
            "mode": i.at.mode.name(),
        },
    })
}

fn to_json(susp: &Suspension, report: &Report) -> Value {
    json!({
        "name": susp.name,
        "travel_at": susp.analysis.travel_at.name(),
        "pass": report.pass(),
        "items": report.items.iter().map(item_json).collect::<Vec<_>>(),
    })
}
