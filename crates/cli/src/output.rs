//! Writing results: number formatting, JSON values, atomic files.

use crate::error::CliError;
use hardpoint_kinematics::Point;
use serde_json::{Value, json};
use std::io::Write;
use std::path::Path;

/// Output format of a command.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned text for people.
    Table,
    /// JSON for programs.
    Json,
    /// CSV for spreadsheets.
    Csv,
}

/// Output format of a command that has no CSV form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Report {
    /// Aligned text for people.
    Table,
    /// JSON for programs.
    Json,
}

/// An optional number as JSON.
pub fn opt(x: Option<f64>) -> Value {
    x.map_or(Value::Null, num)
}

/// A point as `[x, y, z]`.
pub fn point(p: &Point) -> Value {
    json!([num(p.x), num(p.y), num(p.z)])
}

pub use hardpoint_characteristics::display::{fixed, shortest as csv_num};
pub use hardpoint_optim::report::num;

/// An optional number for tables (`—` when undefined).
pub fn fixed_opt(x: Option<f64>, decimals: usize, missing: &str) -> String {
    x.map_or_else(|| missing.to_string(), |v| fixed(v, decimals))
}

/// Writes `text` to `path` atomically, or to stdout when `path` is `None`.
pub fn emit(path: Option<&Path>, text: &str) -> Result<(), CliError> {
    match path {
        Some(p) => write_file(p, text.as_bytes()),
        None => {
            let mut out = std::io::stdout().lock();
            match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
                Ok(()) => Ok(()),
                // A closed pipe (`| head`) is not an error of ours.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
                Err(e) => Err(CliError::Internal(format!("cannot write to stdout: {e}"))),
            }
        }
    }
}

/// Writes a file atomically (temporary file in the same folder, then rename).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    hardpoint_kinematics::write_atomic(path, bytes)
        .map_err(|e| CliError::input(format!("{}: cannot write the file: {e}", path.display())))
}
