//! Reading a named point table: `name, x, y, z` rows as CAD tools and spreadsheets export
//! them.
//!
//! * **Delimiter**: tab, `;`, `|` or `,` (the first that appears at least three times outside
//!   quotes on most lines), else runs of white space; with white space the last three fields
//!   are the coordinates and the rest of the line is the name.
//! * **Header**: a first row whose coordinate cells are not numbers and that names `x`, `y`
//!   and `z` columns (`X`, `x (mm)`, `Y [in]`, `Point Z`); the name column is the one called
//!   name, point, label, description, hardpoint, feature or id, else the first other column.
//!   Extra columns are ignored. Without a header the name is a row's first cell that is not
//!   a number and the coordinates the three cells after it.
//! * **Numbers**: decimal point, or a decimal comma when the delimiter is not `,`; a cell may
//!   carry a unit (`-411.7 mm`, `16.2in`, `0.41 m`, `16.2"`); so may the header (`x (mm)`).
//!   All units given must agree.
//! * A comment `# hardpoint export: …; frame NAME; …` (as `hardpoint export` writes) states
//!   the table's frame.
//! * Blank lines and lines starting with `#` or `//` are skipped; a UTF-8 byte-order mark is
//!   removed; double quotes around a cell are removed (`""` inside is a quote).

use crate::axes::CadFrame;
use crate::names::words;
use crate::units::Unit;

/// One point of a table.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// 1-based line in the text.
    pub line: usize,
    /// The name as written (trimmed).
    pub name: String,
    /// The three coordinates as written, in the table's unit and axes.
    pub coords: [f64; 3],
}

/// Where a table states its unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StatedUnit {
    /// The unit.
    pub unit: Unit,
    /// The first line that states it.
    pub line: usize,
}

/// A parsed point table.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The rows in order.
    pub rows: Vec<Row>,
    /// The unit the header or the cells state, if any.
    pub unit: Option<StatedUnit>,
    /// The line of the header row, if there is one.
    pub header: Option<usize>,
    /// The frame a `# hardpoint export: …; frame NAME; …` comment states (what
    /// [`crate::export::csv`] writes), with its line.
    pub frame: Option<(CadFrame, usize)>,
}

/// A table that cannot be read; every variant names the line.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TableError {
    /// No row holds a point.
    #[error("no points: expected rows of a name and three coordinates (`name, x, y, z`)")]
    Empty,
    /// A row has too few cells.
    #[error("line {line}: expected a name and three coordinates, found {found} cell(s)")]
    Cells {
        /// 1-based line.
        line: usize,
        /// Non-empty cells found.
        found: usize,
    },
    /// A coordinate cell is not a finite number.
    #[error("line {line}: {axis} of `{name}` is `{text}`, not a number")]
    NotANumber {
        /// 1-based line.
        line: usize,
        /// The row's name.
        name: String,
        /// `x`, `y` or `z` (the table's column).
        axis: &'static str,
        /// The cell.
        text: String,
    },
    /// A row has no name.
    #[error("line {line}: the point has no name")]
    NoName {
        /// 1-based line.
        line: usize,
    },
    /// Two units in one table.
    #[error(
        "line {line}: the unit is {unit}, but line {first_line} gives {first_unit}: a table must use one unit"
    )]
    MixedUnits {
        /// The line with the second unit.
        line: usize,
        /// Its unit.
        unit: Unit,
        /// The line that gave the first unit.
        first_line: usize,
        /// The first unit.
        first_unit: Unit,
    },
    /// A workbook that cannot be read, or has no such sheet.
    #[error("{0}")]
    Workbook(String),
    /// A header without x, y and z columns.
    #[error("line {line}: the header names no `{axis}` column (expected x, y and z columns)")]
    Header {
        /// 1-based line.
        line: usize,
        /// The missing axis.
        axis: &'static str,
    },
}

const AXES: [&str; 3] = ["x", "y", "z"];
const NAME_WORDS: &[&str] = &[
    "name",
    "point",
    "label",
    "description",
    "hardpoint",
    "feature",
    "id",
];

#[derive(Clone, Copy, PartialEq)]
enum Delimiter {
    Char(char),
    Space,
}

/// Splits a line at `d` outside double quotes, removing the quotes (`""` is a quote).
fn split_quoted(line: &str, d: char) -> Vec<String> {
    let mut cells = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        let cell = cells.last_mut().expect("never empty");
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            '"' if quoted || cell.trim().is_empty() => quoted = !quoted,
            c if c == d && !quoted => cells.push(String::new()),
            c => cell.push(c),
        }
    }
    cells.into_iter().map(|c| c.trim().to_string()).collect()
}

fn split(line: &str, d: Delimiter) -> Vec<String> {
    match d {
        Delimiter::Char(c) => split_quoted(line, c),
        Delimiter::Space => {
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() <= 4 {
                return f
                    .into_iter()
                    .map(|s| s.trim_matches('"').to_string())
                    .collect();
            }
            // The name may hold spaces: the last three fields are the coordinates.
            let (name, xyz) = f.split_at(f.len() - 3);
            std::iter::once(name.join(" ").trim_matches('"').to_string())
                .chain(xyz.iter().map(|s| s.to_string()))
                .collect()
        }
    }
}

/// The first of tab, `;`, `|`, `,` that splits most lines into at least four cells, else
/// the first that splits most lines at all (a table with too few columns is then reported
/// with its cells counted), else white space.
fn delimiter(lines: &[(usize, &str)]) -> Delimiter {
    for cells in [4, 2] {
        for c in ['\t', ';', '|', ','] {
            let many = lines
                .iter()
                .filter(|(_, l)| split_quoted(l, c).len() >= cells)
                .count();
            if 2 * many > lines.len() {
                return Delimiter::Char(c);
            }
        }
    }
    Delimiter::Space
}

/// A number cell: its value and the unit written after it, if any.
fn number(cell: &str, decimal_comma: bool) -> Option<(f64, Option<Unit>)> {
    let cell = cell.trim();
    let split = cell
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_ascii_alphabetic() || *c == '"')
        .last()
        .map_or(cell.len(), |(i, _)| i);
    let (value, suffix) = cell.split_at(split);
    let unit = match suffix {
        "" => None,
        s => Some(Unit::from_word(s)?),
    };
    let value = value.trim();
    let x = match value.parse::<f64>() {
        Ok(x) => x,
        Err(_) if decimal_comma && value.matches(',').count() == 1 && !value.contains('.') => {
            value.replace(',', ".").parse().ok()?
        }
        Err(_) => return None,
    };
    x.is_finite().then_some((x, unit))
}

/// The unit a header cell states (`x (mm)`, `Y [in]`), if any.
fn header_unit(cell: &str) -> Option<Unit> {
    let w = words(cell);
    // "in" as a unit only when nothing else is; "X in mm" is millimetres.
    [Unit::Mm, Unit::M, Unit::In]
        .into_iter()
        .find(|u| w.iter().any(|x| Unit::from_word(x) == Some(*u)))
}

struct Columns {
    name: usize,
    xyz: [usize; 3],
}

fn header_columns(cells: &[String], line: usize) -> Result<Columns, TableError> {
    let w: Vec<Vec<String>> = cells.iter().map(|c| words(c)).collect();
    let mut xyz = [usize::MAX; 3];
    for (a, axis) in AXES.iter().enumerate() {
        let col = w.iter().position(|cw| {
            cw.iter().any(|x| x == axis)
                && AXES
                    .iter()
                    .all(|o| o == axis || !cw.contains(&o.to_string()))
        });
        xyz[a] = col.ok_or(TableError::Header { line, axis })?;
    }
    let name = (0..cells.len())
        .find(|i| !xyz.contains(i) && w[*i].iter().any(|x| NAME_WORDS.contains(&x.as_str())))
        .or_else(|| (0..cells.len()).find(|i| !xyz.contains(i)))
        .ok_or(TableError::Header { line, axis: "name" })?;
    Ok(Columns { name, xyz })
}

/// Parses a point table (see the module docs).
///
/// ```
/// use hardpoint_cad::table::parse;
/// let t = parse("Point;X (mm);Y (mm);Z (mm)\nLCA1;-2038,67;-411,71;-132,32\n")?;
/// assert_eq!(t.rows[0].name, "LCA1");
/// assert_eq!(t.rows[0].coords, [-2038.67, -411.71, -132.32]);
/// assert_eq!(t.unit.unwrap().unit, hardpoint_cad::Unit::Mm);
/// # Ok::<(), hardpoint_cad::table::TableError>(())
/// ```
pub fn parse(text: &str) -> Result<Table, TableError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l))
        .filter(|(_, l)| {
            let t = l.trim();
            !(t.is_empty() || t.starts_with('#') || t.starts_with("//"))
        })
        .collect();
    let d = delimiter(&lines);
    let rows = lines.iter().map(|&(line, l)| (line, split(l, d))).collect();
    let mut table = parse_cells(rows, d != Delimiter::Char(','))?;
    table.frame = text.lines().enumerate().find_map(|(i, l)| {
        let rest = l.trim().strip_prefix("# hardpoint export:")?;
        let name = rest
            .split(';')
            .find_map(|f| f.trim().strip_prefix("frame "))?;
        Some((CadFrame::parse(name).ok()?, i + 1))
    });
    Ok(table)
}

/// Reads rows of cells, each with its 1-based line (or sheet row), by the rules of the
/// module docs; `decimal_comma` accepts `1,5` for 1.5. [`parse`] splits a text into such
/// rows; a spreadsheet reader gives them directly.
pub fn parse_cells(
    lines: Vec<(usize, Vec<String>)>,
    decimal_comma: bool,
) -> Result<Table, TableError> {
    let mut unit: Option<StatedUnit> = None;
    let mut state = |u: Option<Unit>, line: usize| -> Result<(), TableError> {
        match (u, unit) {
            (Some(u), None) => unit = Some(StatedUnit { unit: u, line }),
            (Some(u), Some(first)) if u != first.unit => {
                return Err(TableError::MixedUnits {
                    line,
                    unit: u,
                    first_line: first.line,
                    first_unit: first.unit,
                });
            }
            _ => {}
        }
        Ok(())
    };
    let mut rows = Vec::new();
    let mut header = None;
    let mut columns: Option<Columns> = None;
    for (line, cells) in lines {
        let cells: Vec<String> = cells.into_iter().map(|c| c.trim().to_string()).collect();
        if cells.iter().all(|c| c.is_empty()) {
            continue;
        }
        let is_num = |c: &String| number(c, decimal_comma).is_some();
        let first = rows.is_empty() && header.is_none();
        if first && cells.iter().filter(|c| is_num(c)).count() < 3 {
            let w: Vec<String> = cells.iter().flat_map(|c| words(c)).collect();
            if AXES.iter().any(|a| w.iter().any(|x| x == a)) {
                let cols = header_columns(&cells, line)?;
                for &c in &cols.xyz {
                    state(header_unit(&cells[c]), line)?;
                }
                columns = Some(cols);
                header = Some(line);
                continue;
            }
        }
        let (name_col, xyz) = match &columns {
            Some(c) => (c.name, c.xyz),
            None => {
                let found = cells.iter().filter(|c| !c.is_empty()).count();
                let Some(n) = cells.iter().position(|c| !c.is_empty() && !is_num(c)) else {
                    return Err(TableError::NoName { line });
                };
                if n + 3 < cells.len() {
                    (n, [n + 1, n + 2, n + 3])
                } else if n >= 3 {
                    (n, [n - 3, n - 2, n - 1])
                } else {
                    return Err(TableError::Cells { line, found });
                }
            }
        };
        let get = |i: usize| cells.get(i).map_or("", String::as_str);
        let name = get(name_col).to_string();
        if name.is_empty() {
            return Err(TableError::NoName { line });
        }
        if xyz.iter().all(|&i| get(i).is_empty()) && cells.len() < 4 {
            return Err(TableError::Cells {
                line,
                found: cells.iter().filter(|c| !c.is_empty()).count(),
            });
        }
        let mut coords = [0.0; 3];
        for (a, &i) in xyz.iter().enumerate() {
            let text = get(i);
            let (x, u) = number(text, decimal_comma).ok_or_else(|| TableError::NotANumber {
                line,
                name: name.clone(),
                axis: AXES[a],
                text: text.to_string(),
            })?;
            state(u, line)?;
            coords[a] = x;
        }
        rows.push(Row { line, name, coords });
    }
    if rows.is_empty() {
        return Err(TableError::Empty);
    }
    Ok(Table {
        rows,
        unit,
        header,
        frame: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delimiters_headers_and_units() {
        let t = parse("name,x,y,z\nLCA1,1,2,3\n\"lower, front\",4,5,6\n").unwrap();
        assert_eq!(t.rows[1].name, "lower, front");
        assert_eq!(t.rows[1].coords, [4.0, 5.0, 6.0]);
        assert_eq!(t.header, Some(1));
        let t = parse("# a comment\nLower wishbone front   1.5  2  3\n").unwrap();
        assert_eq!(t.rows[0].name, "Lower wishbone front");
        assert_eq!(t.rows[0].line, 2);
        let t = parse("1\tLCA1\t1 in\t2in\t3\"\n").unwrap();
        assert_eq!(t.rows[0].coords, [1.0, 2.0, 3.0]);
        assert_eq!(t.unit.unwrap().unit, Unit::In);
        let t = parse("X [m] | Y [m] | Z [m] | Label\n0.1|0.2|0.3|WCN\n").unwrap();
        assert_eq!(t.rows[0].name, "WCN");
        assert_eq!(t.rows[0].coords, [0.1, 0.2, 0.3]);
        assert_eq!(t.unit.unwrap().unit, Unit::M);
    }

    #[test]
    fn bad_cells_name_the_line() {
        assert_eq!(
            parse("LCA1,1,2,3\nLCA2,1,2x,3\n").unwrap_err().to_string(),
            "line 2: y of `LCA2` is `2x`, not a number"
        );
        assert_eq!(
            parse("LCA1,1,2,3\nLCA2,1,nan,3\n").unwrap_err().to_string(),
            "line 2: y of `LCA2` is `nan`, not a number"
        );
        assert_eq!(
            parse("LCA1 1mm 2mm 3mm\nLCA2 1in 2in 3in\n")
                .unwrap_err()
                .to_string(),
            "line 2: the unit is in, but line 1 gives mm: a table must use one unit"
        );
        assert_eq!(
            parse("LCA1,1,2\n").unwrap_err().to_string(),
            "line 1: expected a name and three coordinates, found 3 cell(s)"
        );
        assert_eq!(parse("\n# nothing\n").unwrap_err(), TableError::Empty);
    }
}
