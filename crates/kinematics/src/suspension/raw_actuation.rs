//! The `[actuation]` and `[anti_roll_bar]` tables of a suspension file.
//!
//! ```toml
//! [actuation]
//! rod_on = "lca"          # body carrying the rod's outer end: "lca", "uca" or "upright"
//! PR1 = [x, y, z]         # rod outer end (on that body)
//! PR2 = [x, y, z]         # rod inner end (on the rocker)
//! RKP = [x, y, z]         # rocker pivot, a point on the rocker's axis
//! RKA = [x, y, z]         # a second point on the rocker's axis
//! DM1 = [x, y, z]         # spring-damper end on the rocker
//! DM2 = [x, y, z]         # spring-damper end on the chassis
//! spring_rate = 35.0      # N/mm, of the spring at the damper
//! damper_length = [170.0, 215.0]   # optional: fully compressed / extended, mm
//!
//! [anti_roll_bar]
//! link_on = "rocker"      # body carrying the drop link's lower end: "rocker", "lca", "uca"
//! AR1 = [x, y, z]         # drop-link end on that body
//! AR2 = [x, y, z]         # drop-link end on the bar's lever
//! ARP = [x, y, z]         # a point on the bar's axis
//! ARA = [x, y, z]         # optional: a second point on it (default: the axis is lateral)
//! rate = 2.0              # Nm/deg, twist of one lever relative to the other
//! ```
//! A direct-acting damper gives `damper_on = "lca" | "uca" | "upright"` with `DM1` (on that
//! body) and `DM2` only.

use super::{FileError, check_number, fnum, parse_point};
use crate::actuation::{Actuation, Actuator, AntiRollBar, LinkOn, LinkPoint};
use crate::hardpoints::Point;
use crate::motion::Body;
use serde::Deserialize;
use std::fmt::Write as _;
use std::ops::Range;
use toml::Spanned;

type RawPoint = Option<Spanned<Vec<f64>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawActuation {
    rod_on: Option<Spanned<Body>>,
    damper_on: Option<Spanned<Body>>,
    #[serde(rename = "PR1", alias = "pr1")]
    pr1: RawPoint,
    #[serde(rename = "PR2", alias = "pr2")]
    pr2: RawPoint,
    #[serde(rename = "RKP", alias = "rkp")]
    rkp: RawPoint,
    #[serde(rename = "RKA", alias = "rka")]
    rka: RawPoint,
    #[serde(rename = "DM1", alias = "dm1")]
    dm1: RawPoint,
    #[serde(rename = "DM2", alias = "dm2")]
    dm2: RawPoint,
    spring_rate: Spanned<f64>,
    damper_length: Option<Spanned<Vec<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawBar {
    link_on: LinkOn,
    #[serde(rename = "AR1", alias = "ar1")]
    ar1: RawPoint,
    #[serde(rename = "AR2", alias = "ar2")]
    ar2: RawPoint,
    #[serde(rename = "ARP", alias = "arp")]
    arp: RawPoint,
    #[serde(rename = "ARA", alias = "ara")]
    ara: RawPoint,
    rate: Spanned<f64>,
}

/// A table-level error (no span of its own): the whole table is named.
fn table_error(file: &str, key: String, message: impl Into<String>) -> FileError {
    FileError {
        file: file.to_string(),
        location: None,
        key: Some(key),
        message: message.into(),
    }
}

/// A required point of a table.
fn point(file: &str, text: &str, p: LinkPoint, raw: &RawPoint) -> Result<Point, FileError> {
    let key = format!("{}.{}", p.table(), p);
    match raw {
        Some(sp) => parse_point(file, text, &key, sp),
        None => Err(table_error(file, key, "missing: expected [x, y, z] (mm)")),
    }
}

impl RawActuation {
    pub(super) fn parse(&self, file: &str, text: &str) -> Result<Actuation, FileError> {
        use LinkPoint::*;
        let spring_rate = check_number(
            file,
            text,
            "actuation.spring_rate",
            &self.spring_rate,
            |x| (super::MIN_RATE..=super::MAX_RATE).contains(&x),
            "between 1e-6 and 1e6 N/mm",
        )?;
        let damper_length = match &self.damper_length {
            None => None,
            Some(sp) => {
                let v = sp.get_ref();
                let ok = v.len() == 2
                    && v.iter()
                        .all(|x| (super::MIN_LENGTH..=super::MAX_LENGTH).contains(x))
                    && v[0] < v[1];
                if !ok {
                    return Err(FileError::at(
                        file,
                        text,
                        Some(sp.span()),
                        Some("actuation.damper_length".into()),
                        format!(
                            "expected [fully compressed, fully extended] eye-to-eye lengths (mm), between 1e-6 and 1e6 and increasing, got {v:?}"
                        ),
                    ));
                }
                Some((v[0], v[1]))
            }
        };
        let dm1 = point(file, text, Dm1, &self.dm1)?;
        let dm2 = point(file, text, Dm2, &self.dm2)?;
        let rocker_points = [
            (Pr1, &self.pr1),
            (Pr2, &self.pr2),
            (Rkp, &self.rkp),
            (Rka, &self.rka),
        ];
        let layout = match (&self.rod_on, &self.damper_on) {
            (Some(rod_on), None) => Actuator::Rocker {
                rod_on: *rod_on.get_ref(),
                pr1: point(file, text, Pr1, &self.pr1)?,
                pr2: point(file, text, Pr2, &self.pr2)?,
                rkp: point(file, text, Rkp, &self.rkp)?,
                rka: point(file, text, Rka, &self.rka)?,
                dm1,
                dm2,
            },
            (None, Some(damper_on)) => {
                if let Some((p, Some(sp))) = rocker_points.iter().find(|(_, r)| r.is_some()) {
                    return Err(FileError::at(
                        file,
                        text,
                        Some(sp.span()),
                        Some(format!("actuation.{p}")),
                        "a direct-acting damper (damper_on) has no rod or rocker: remove this point or give rod_on instead",
                    ));
                }
                Actuator::Direct {
                    damper_on: *damper_on.get_ref(),
                    dm1,
                    dm2,
                }
            }
            (Some(_), Some(d)) => {
                return Err(FileError::at(
                    file,
                    text,
                    Some(d.span()),
                    Some("actuation.damper_on".into()),
                    "give either rod_on (a push- or pullrod and rocker) or damper_on (a direct-acting damper), not both",
                ));
            }
            (None, None) => {
                return Err(table_error(
                    file,
                    "actuation".into(),
                    "missing rod_on (a push- or pullrod and rocker) or damper_on (a direct-acting damper)",
                ));
            }
        };
        Ok(Actuation {
            layout,
            spring_rate,
            damper_length,
        })
    }

    fn span(&self, p: LinkPoint) -> Option<Range<usize>> {
        use LinkPoint::*;
        let raw = match p {
            Pr1 => &self.pr1,
            Pr2 => &self.pr2,
            Rkp => &self.rkp,
            Rka => &self.rka,
            Dm1 => &self.dm1,
            Dm2 => &self.dm2,
            _ => &None,
        };
        raw.as_ref().map(|s| s.span())
    }
}

impl RawBar {
    pub(super) fn parse(&self, file: &str, text: &str) -> Result<AntiRollBar, FileError> {
        use LinkPoint::*;
        let rate = check_number(
            file,
            text,
            "anti_roll_bar.rate",
            &self.rate,
            |x| (super::MIN_RATE..=super::MAX_RATE).contains(&x),
            "between 1e-6 and 1e6 Nm/deg",
        )?;
        let ara = match &self.ara {
            None => None,
            Some(_) => Some(point(file, text, Ara, &self.ara)?),
        };
        Ok(AntiRollBar {
            link_on: self.link_on,
            ar1: point(file, text, Ar1, &self.ar1)?,
            ar2: point(file, text, Ar2, &self.ar2)?,
            arp: point(file, text, Arp, &self.arp)?,
            ara,
            rate,
        })
    }

    fn span(&self, p: LinkPoint) -> Option<Range<usize>> {
        use LinkPoint::*;
        let raw = match p {
            Ar1 => &self.ar1,
            Ar2 => &self.ar2,
            Arp => &self.arp,
            Ara => &self.ara,
            _ => &None,
        };
        raw.as_ref().map(|s| s.span())
    }
}

/// The span of point `p` in the file, for an error about it.
pub(super) fn span(
    actuation: Option<&RawActuation>,
    bar: Option<&RawBar>,
    p: LinkPoint,
) -> Option<Range<usize>> {
    actuation
        .and_then(|a| a.span(p))
        .or_else(|| bar.and_then(|b| b.span(p)))
}

/// Appends the two tables to a suspension file's text.
pub(super) fn write(out: &mut String, actuation: Option<&Actuation>, bar: Option<&AntiRollBar>) {
    let pt = |p: &Point| format!("[{}, {}, {}]", fnum(p.x), fnum(p.y), fnum(p.z));
    if let Some(a) = actuation {
        let _ = writeln!(out, "\n[actuation]");
        match &a.layout {
            Actuator::Rocker {
                rod_on,
                pr1,
                pr2,
                rkp,
                rka,
                dm1,
                dm2,
            } => {
                let _ = writeln!(out, "rod_on = \"{rod_on}\"");
                for (name, p) in [
                    ("PR1", pr1),
                    ("PR2", pr2),
                    ("RKP", rkp),
                    ("RKA", rka),
                    ("DM1", dm1),
                    ("DM2", dm2),
                ] {
                    let _ = writeln!(out, "{name} = {}", pt(p));
                }
            }
            Actuator::Direct {
                damper_on,
                dm1,
                dm2,
            } => {
                let _ = writeln!(out, "damper_on = \"{damper_on}\"");
                let _ = writeln!(out, "DM1 = {}\nDM2 = {}", pt(dm1), pt(dm2));
            }
        }
        let _ = writeln!(out, "spring_rate = {}", fnum(a.spring_rate));
        if let Some((c, e)) = a.damper_length {
            let _ = writeln!(out, "damper_length = [{}, {}]", fnum(c), fnum(e));
        }
    }
    if let Some(b) = bar {
        let _ = writeln!(out, "\n[anti_roll_bar]\nlink_on = \"{}\"", b.link_on);
        for (name, p) in [("AR1", &b.ar1), ("AR2", &b.ar2), ("ARP", &b.arp)] {
            let _ = writeln!(out, "{name} = {}", pt(p));
        }
        if let Some(a) = &b.ara {
            let _ = writeln!(out, "ARA = {}", pt(a));
        }
        let _ = writeln!(out, "rate = {}", fnum(b.rate));
    }
}
