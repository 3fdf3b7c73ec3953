//! Length units of point tables, and the guess of a table's unit from its sizes.

use hardpoint_characteristics::display::fixed;
use std::fmt;

/// A length unit a point table may be written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Unit {
    /// Millimetres (hardpoint's own unit).
    Mm,
    /// Metres.
    M,
    /// Inches (25.4 mm exactly).
    In,
}

impl Unit {
    /// Millimetres per unit.
    pub const fn mm(self) -> f64 {
        match self {
            Unit::Mm => 1.0,
            Unit::M => 1000.0,
            Unit::In => 25.4,
        }
    }

    /// `"mm"`, `"m"` or `"in"`.
    pub const fn name(self) -> &'static str {
        match self {
            Unit::Mm => "mm",
            Unit::M => "m",
            Unit::In => "in",
        }
    }

    /// The unit a word names (`mm`, `millimetres`, `m`, `meters`, `in`, `inch`, `"`, …), if
    /// any; any case.
    ///
    /// ```
    /// use hardpoint_cad::Unit;
    /// assert_eq!(Unit::from_word("Inches"), Some(Unit::In));
    /// assert_eq!(Unit::from_word("mm"), Some(Unit::Mm));
    /// assert_eq!(Unit::from_word("ft"), None);
    /// ```
    pub fn from_word(w: &str) -> Option<Unit> {
        match w.trim().to_ascii_lowercase().as_str() {
            "mm" | "millimetre" | "millimetres" | "millimeter" | "millimeters" => Some(Unit::Mm),
            "m" | "metre" | "metres" | "meter" | "meters" => Some(Unit::M),
            "in" | "inch" | "inches" | "\"" => Some(Unit::In),
            _ => None,
        }
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a table's unit is what it is, for the import report.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitGuess {
    /// The guessed unit.
    pub unit: Unit,
    /// The median link length in the table's own numbers.
    pub median_link: f64,
}

impl fmt::Display for UnitGuess {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let l = self.median_link;
        write!(
            f,
            "guessed {}: the links' median length is {} in the table's numbers ({:.0} mm if mm, \
             {:.0} mm if in, {:.0} mm if m; FS links are 100-600 mm); --units chooses",
            self.unit,
            fixed(l, 3),
            l,
            l * Unit::In.mm(),
            l * Unit::M.mm()
        )
    }
}

/// Guesses the unit of a table from the median length of its links (each wishbone leg
/// LCA1–LCA3, LCA2–LCA3, UCA1–UCA3, UCA2–UCA3 and the tie rod TR1–TR2), in the table's own
/// numbers: FS links are 100–600 mm long, i.e. 4–24 in or 0.1–0.6 m, so the ranges do not
/// overlap: a median under 3 is metres, under 60 inches, else millimetres. `None` when no
/// link has a length (fewer than two of its points, or all of zero length).
///
/// ```
/// use hardpoint_cad::units::guess;
/// use hardpoint_cad::Unit;
/// assert_eq!(guess(&[250.0, 190.0, 300.0]).unwrap().unit, Unit::Mm);
/// assert_eq!(guess(&[9.8, 7.5, 11.8]).unwrap().unit, Unit::In);
/// assert_eq!(guess(&[0.25, 0.19, 0.3]).unwrap().unit, Unit::M);
/// ```
pub fn guess(link_lengths: &[f64]) -> Option<UnitGuess> {
    let mut l: Vec<f64> = link_lengths
        .iter()
        .copied()
        .filter(|x| x.is_finite() && *x > 0.0)
        .collect();
    if l.is_empty() {
        return None;
    }
    l.sort_by(f64::total_cmp);
    let median = l[l.len() / 2];
    let unit = if median < 3.0 {
        Unit::M
    } else if median < 60.0 {
        Unit::In
    } else {
        Unit::Mm
    };
    Some(UnitGuess {
        unit,
        median_link: median,
    })
}
