//! Excel workbooks: a sheet read as a point table (calamine), and the export workbook
//! (rust_xlsxwriter).
//!
//! A sheet is read by the rules of [`crate::table`], each row's "line" being its row number
//! in the sheet (1-based, as Excel numbers them). Numbers are taken as the sheet stores them
//! (IEEE doubles), text cells as text (`16.2 in` is read with its unit).
//!
//! The export workbook has these sheets: `points` (`name`, `x`, `y`, `z` in the export frame
//! and unit, every pose: what [`read`] and [`crate::import()`] read back), `characteristics`
//! (every characteristic at −T, 0 and +T of the file's analysis travel, with its unit), and
//! `sweep` (every characteristic from −T to +T in 21 steps) and, when `hardpoint-loads` can
//! solve the file's load cases (an actuation and a sprung mass), `loads`: each case's axial
//! member forces (N, tension positive). Undefined values are empty cells.

use crate::export::{ExportError, ExportOptions, PoseSet};
use crate::table::{self, Table, TableError};
use calamine::{Data, Reader};
use hardpoint_characteristics::{Analyser, Characteristic};
use hardpoint_kinematics::Suspension;
use rust_xlsxwriter::{Workbook, XlsxError};

/// Reads the sheet `sheet` (default: the first) of an `.xlsx`, `.xls`, `.xlsb` or `.ods`
/// workbook as a point table.
pub fn read(bytes: &[u8], sheet: Option<&str>) -> Result<Table, TableError> {
    let bad =
        |e: &dyn std::fmt::Display| TableError::Workbook(format!("cannot read the workbook: {e}"));
    let mut wb = calamine::open_workbook_auto_from_rs(std::io::Cursor::new(bytes.to_vec()))
        .map_err(|e| bad(&e))?;
    let range = match sheet {
        Some(name) => {
            let names = wb.sheet_names();
            if !names.iter().any(|n| n == name) {
                return Err(TableError::Workbook(format!(
                    "no sheet named `{name}` (the sheets: {})",
                    names.join(", ")
                )));
            }
            wb.worksheet_range(name).map_err(|e| bad(&e))?
        }
        None => wb
            .worksheet_range_at(0)
            .ok_or_else(|| TableError::Workbook("the workbook has no sheet".into()))?
            .map_err(|e| bad(&e))?,
    };
    let first_row = range.start().map_or(0, |(r, _)| r as usize);
    let rows = range
        .rows()
        .enumerate()
        .map(|(i, row)| {
            let cells = row
                .iter()
                .map(|c| match c {
                    Data::Float(x) => format!("{x:?}"),
                    Data::Int(i) => i.to_string(),
                    Data::String(s) | Data::DateTimeIso(s) | Data::DurationIso(s) => s.clone(),
                    Data::Bool(b) => b.to_string(),
                    Data::DateTime(d) => format!("date {d}"),
                    Data::Error(e) => format!("#{e:?}"),
                    Data::Empty => String::new(),
                })
                .collect();
            (first_row + i + 1, cells)
        })
        .collect();
    table::parse_cells(rows, true)
}

fn xlsx_error(e: XlsxError) -> ExportError {
    ExportError::Geometry(format!("cannot write the workbook: {e}"))
}

/// The export workbook of `s` (see the module docs) with the points of `sets`.
pub fn write(
    s: &Suspension,
    sets: &[PoseSet],
    opts: &ExportOptions,
) -> Result<Vec<u8>, ExportError> {
    let analyser = Analyser::new(s).map_err(|e| ExportError::Geometry(e.to_string()))?;
    let (t, mode, at) = (s.analysis.travel, s.analysis.mode, s.analysis.travel_at);
    let mut wb = Workbook::new();

    let ws = wb.add_worksheet().set_name("points").map_err(xlsx_error)?;
    let u = opts.unit;
    for (c, h) in [
        "name",
        &format!("x ({u})"),
        &format!("y ({u})"),
        &format!("z ({u})"),
    ]
    .iter()
    .enumerate()
    {
        ws.write_string(0, c as u16, *h).map_err(xlsx_error)?;
    }
    for (r, p) in sets.iter().flat_map(|s| &s.points).enumerate() {
        let r = r as u32 + 1;
        ws.write_string(r, 0, &p.name).map_err(xlsx_error)?;
        for k in 0..3 {
            ws.write_number(r, k as u16 + 1, p.at[k])
                .map_err(xlsx_error)?;
        }
    }

    let positions: Vec<_> = [-t, 0.0, t]
        .iter()
        .map(|&x| analyser.position(x, 0.0, mode, at))
        .collect::<Result<_, _>>()
        .map_err(|e| ExportError::Pose {
            pose: "analysis",
            what: format!("travel ±{t} mm"),
            error: e.to_string(),
        })?;
    let ws = wb
        .add_worksheet()
        .set_name("characteristics")
        .map_err(xlsx_error)?;
    let head = [
        "characteristic",
        "unit",
        &format!("down ({} mm)", -t),
        "reference",
        &format!("up ({t} mm)"),
    ];
    for (c, h) in head.iter().enumerate() {
        ws.write_string(0, c as u16, *h).map_err(xlsx_error)?;
    }
    for (r, c) in Characteristic::ALL.iter().enumerate() {
        let r = r as u32 + 1;
        ws.write_string(r, 0, c.key()).map_err(xlsx_error)?;
        ws.write_string(r, 1, c.unit()).map_err(xlsx_error)?;
        for (k, p) in positions.iter().enumerate() {
            if let Some(v) = p.characteristics.get(*c).filter(|v| v.is_finite()) {
                ws.write_number(r, k as u16 + 2, v).map_err(xlsx_error)?;
            }
        }
    }

    let travels: Vec<f64> = (0..=20).map(|i| -t + t * f64::from(i) / 10.0).collect();
    let ws = wb.add_worksheet().set_name("sweep").map_err(xlsx_error)?;
    ws.write_string(0, 0, "travel (mm)").map_err(xlsx_error)?;
    for (c, ch) in Characteristic::ALL.iter().enumerate() {
        ws.write_string(0, c as u16 + 1, format!("{} ({})", ch.key(), ch.unit()))
            .map_err(xlsx_error)?;
    }
    for (r, (x, p)) in travels
        .iter()
        .zip(analyser.sweep(&travels, 0.0, mode, at))
        .enumerate()
    {
        let r = r as u32 + 1;
        ws.write_number(r, 0, *x).map_err(xlsx_error)?;
        let Ok(p) = p else { continue };
        for (c, ch) in Characteristic::ALL.iter().enumerate() {
            if let Some(v) = p.characteristics.get(*ch).filter(|v| v.is_finite()) {
                ws.write_number(r, c as u16 + 1, v).map_err(xlsx_error)?;
            }
        }
    }
    if let Ok(loads) = hardpoint_loads::Loads::new(s)
        && let Ok(results) = loads.solve_all(loads.cases())
    {
        let ws = wb.add_worksheet().set_name("loads").map_err(xlsx_error)?;
        ws.write_string(0, 0, "case").map_err(xlsx_error)?;
        let members = hardpoint_loads::Member::ALL;
        for (c, m) in members.iter().enumerate() {
            ws.write_string(0, c as u16 + 1, format!("{} (N)", m.key()))
                .map_err(xlsx_error)?;
        }
        for (r, (case, res)) in loads.cases().iter().zip(&results).enumerate() {
            let r = r as u32 + 1;
            ws.write_string(r, 0, &case.name).map_err(xlsx_error)?;
            for (c, m) in members.iter().enumerate() {
                if let Some(f) = res.forces.get(*m) {
                    ws.write_number(r, c as u16 + 1, f.axial)
                        .map_err(xlsx_error)?;
                }
            }
        }
    }
    wb.save_to_buffer().map_err(xlsx_error)
}
