//! The problem file: which hardpoint coordinates are free, the terms of the objective and the
//! limits (thesis chapter 3).
//!
//! ```toml
//! suspension = "suspension.toml"   # relative to this file: parameters and start/fixed points
//! travel = 30.0                    # down / up positions are -travel / +travel
//! mode = "roll"
//! travel_at = "lca3"
//!
//! [bounds]                         # free coordinates [lower, upper], suspension's frame
//! LCA3 = { x = [-2185.0, -2085.0], y = [-650.0, -550.0], z = [-190.0, -90.0] }
//!
//! [[term]]
//! characteristic = "camber"
//! position = "down"                # "down" | "reference" | "up"  (or: travel = -12.5)
//! target = -2.65
//! limits = [-2.7, -2.6]            # or one side: min = ... / max = ...
//! significance = 90                # 0: a pure constraint
//! width = 0.5
//! flatness = 1
//! ```

use hardpoint_characteristics::Characteristic;
use hardpoint_kinematics::suspension::MAX_LENGTH;
use hardpoint_kinematics::{FileError, Hardpoint, Mode, Suspension, TravelAt};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// Largest magnitude of a target, limit, significance, width or flatness: far beyond any
/// characteristic (degrees, millimetres, percent), and small enough that the scaled
/// constraints and the weights stay finite.
const MAX_VALUE: f64 = 1e12;

/// Where along the stroke a term is evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PositionSpec {
    /// At `−travel`.
    Down,
    /// At the reference (travel 0).
    Reference,
    /// At `+travel`.
    Up,
    /// At this travel (mm, bump positive).
    Travel(f64),
}

impl PositionSpec {
    /// The travel of this position for a problem stroke of `travel`.
    pub fn travel(self, travel: f64) -> f64 {
        match self {
            PositionSpec::Down => -travel,
            PositionSpec::Reference => 0.0,
            PositionSpec::Up => travel,
            PositionSpec::Travel(t) => t,
        }
    }
}

impl fmt::Display for PositionSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PositionSpec::Down => f.write_str("down"),
            PositionSpec::Reference => f.write_str("reference"),
            PositionSpec::Up => f.write_str("up"),
            PositionSpec::Travel(t) => write!(f, "travel {t}"),
        }
    }
}

/// One term: a characteristic at a position, its bell-shaped objective term and its limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The characteristic.
    pub characteristic: Characteristic,
    /// Where it is evaluated.
    pub position: PositionSpec,
    /// Target value (required when `significance > 0`).
    pub target: Option<f64>,
    /// Lower limit (hard constraint).
    pub min: Option<f64>,
    /// Upper limit (hard constraint).
    pub max: Option<f64>,
    /// Significance `s_i ≥ 0`; the weight is `s_i / Σ s_j`. Zero: a pure constraint.
    pub significance: f64,
    /// Width `m_i > 0` of the bell (thesis eq. 164).
    pub width: f64,
    /// Flatness `k_i > 0` of the bell.
    pub flatness: f64,
}

impl Term {
    /// A label such as `camber down`.
    pub fn label(&self) -> String {
        format!("{} {}", self.characteristic.key(), self.position)
    }
}

/// One free coordinate of a hardpoint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// The hardpoint.
    pub hardpoint: Hardpoint,
    /// 0 = x, 1 = y, 2 = z (suspension's frame).
    pub axis: usize,
    /// Lower bound (mm).
    pub lower: f64,
    /// Upper bound (mm).
    pub upper: f64,
}

impl Variable {
    /// A label such as `LCA3.y`.
    pub fn label(&self) -> String {
        format!("{}.{}", self.hardpoint, ["x", "y", "z"][self.axis])
    }
}

/// A validated optimisation problem.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Display name (the file's stem).
    pub name: String,
    /// The suspension file the problem refers to.
    pub suspension_path: PathBuf,
    /// The suspension: general parameters, start and fixed hardpoints.
    pub suspension: Suspension,
    /// Down/up positions are `−travel`/`+travel` (mm).
    pub travel: f64,
    /// Roll or bump.
    pub mode: Mode,
    /// What travel measures.
    pub travel_at: TravelAt,
    /// The free coordinates, in file order (hardpoint, then x, y, z).
    pub variables: Vec<Variable>,
    /// The terms.
    pub terms: Vec<Term>,
    /// Non-fatal remarks (e.g. the suspension's start point lies outside its bounds).
    pub warnings: Vec<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawProblem {
    suspension: Spanned<String>,
    travel: Option<Spanned<f64>>,
    mode: Option<Mode>,
    travel_at: Option<TravelAt>,
    #[serde(default)]
    bounds: BTreeMap<Spanned<String>, Spanned<RawBounds>>,
    #[serde(default, rename = "term")]
    terms: Vec<Spanned<RawTerm>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    x: Option<Spanned<Vec<f64>>>,
    y: Option<Spanned<Vec<f64>>>,
    z: Option<Spanned<Vec<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTerm {
    characteristic: Spanned<String>,
    position: Option<Spanned<String>>,
    travel: Option<Spanned<f64>>,
    target: Option<Spanned<f64>>,
    limits: Option<Spanned<Vec<f64>>>,
    min: Option<Spanned<f64>>,
    max: Option<Spanned<f64>>,
    significance: Spanned<f64>,
    width: Spanned<f64>,
    flatness: Spanned<f64>,
}

impl Problem {
    /// Reads and validates a problem file and the suspension file it names.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, FileError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = FileError::read(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let name = path
            .file_stem()
            .map_or_else(|| shown.clone(), |s| s.to_string_lossy().into_owned());
        Problem::from_toml_str(&text, &shown, dir, &name)
    }

    /// Parses and validates a problem from text; `file` names it in errors and `dir` is the
    /// folder the suspension path is relative to.
    pub fn from_toml_str(
        text: &str,
        file: &str,
        dir: &Path,
        name: &str,
    ) -> Result<Self, FileError> {
        let raw: RawProblem =
            toml::from_str(text).map_err(|e| FileError::from_toml(file, text, &e))?;
        let err = |span: std::ops::Range<usize>, key: String, msg: String| {
            FileError::at(file, text, Some(span), Some(key), msg)
        };
        let suspension_path = dir.join(raw.suspension.get_ref());
        let suspension = Suspension::load(&suspension_path).map_err(|e| FileError {
            message: format!("{} (the suspension named in {file})", e.message),
            ..e
        })?;
        let travel = match &raw.travel {
            Some(t) => {
                let v = *t.get_ref();
                if !(v.is_finite() && v > 0.0) {
                    return Err(err(
                        t.span(),
                        "travel".into(),
                        format!("must be a finite number > 0 mm, got {v}"),
                    ));
                }
                v
            }
            None => suspension.analysis.travel,
        };

        // Bounds.
        let mut variables = Vec::new();
        let mut warnings = Vec::new();
        for (key, b) in &raw.bounds {
            let hp: Hardpoint =
                key.get_ref()
                    .parse()
                    .map_err(|e: hardpoint_kinematics::UnknownHardpoint| {
                        err(
                            key.span(),
                            format!("bounds.{}", key.get_ref()),
                            e.to_string(),
                        )
                    })?;
            let b = b.get_ref();
            for (axis, range) in [&b.x, &b.y, &b.z].into_iter().enumerate() {
                let Some(range) = range else { continue };
                let label = format!("bounds.{hp}.{}", ["x", "y", "z"][axis]);
                let &[lo, hi] = range.get_ref().as_slice() else {
                    return Err(err(
                        range.span(),
                        label,
                        format!(
                            "expected [lower, upper], found {} numbers",
                            range.get_ref().len()
                        ),
                    ));
                };
                if !(lo.is_finite() && hi.is_finite()) {
                    return Err(err(
                        range.span(),
                        label,
                        format!("bounds must be finite numbers, got [{lo}, {hi}]"),
                    ));
                }
                if lo.abs() > MAX_LENGTH || hi.abs() > MAX_LENGTH {
                    return Err(err(
                        range.span(),
                        label,
                        format!(
                            "bounds must lie within ±1e6 mm (1 km), as hardpoints do, got [{lo}, {hi}]"
                        ),
                    ));
                }
                if lo > hi {
                    return Err(err(
                        range.span(),
                        label,
                        format!("lower bound {lo} is greater than upper bound {hi}"),
                    ));
                }
                let start = suspension.hardpoints[hp][axis];
                if start < lo || start > hi {
                    warnings.push(format!(
                        "{label}: the suspension's {hp}.{} = {start} lies outside [{lo}, {hi}]; random starts are drawn inside the bounds",
                        ["x", "y", "z"][axis]
                    ));
                }
                variables.push(Variable {
                    hardpoint: hp,
                    axis,
                    lower: lo,
                    upper: hi,
                });
            }
        }
        variables.sort_by_key(|v| (v.hardpoint, v.axis));

        // Terms.
        let mut terms = Vec::new();
        for (i, t) in raw.terms.iter().enumerate() {
            let key = |k: &str| format!("term[{}].{k}", i + 1);
            let t = t.get_ref();
            let characteristic: Characteristic = t.characteristic.get_ref().parse().map_err(
                |e: hardpoint_characteristics::UnknownCharacteristic| {
                    err(
                        t.characteristic.span(),
                        key("characteristic"),
                        e.to_string(),
                    )
                },
            )?;
            let position = match (&t.position, &t.travel) {
                (Some(_), Some(tr)) => {
                    return Err(err(
                        tr.span(),
                        key("travel"),
                        "give either `position` or `travel`, not both".into(),
                    ));
                }
                (None, None) => PositionSpec::Reference,
                (Some(p), None) => match p.get_ref().to_ascii_lowercase().as_str() {
                    "down" => PositionSpec::Down,
                    "reference" | "ref" => PositionSpec::Reference,
                    "up" => PositionSpec::Up,
                    other => {
                        return Err(err(
                            p.span(),
                            key("position"),
                            format!(
                                "unknown position `{other}`: expected down, reference or up (or give `travel = mm`)"
                            ),
                        ));
                    }
                },
                (None, Some(tr)) => {
                    let v = *tr.get_ref();
                    if !v.is_finite() {
                        return Err(err(
                            tr.span(),
                            key("travel"),
                            format!("must be a finite number, got {v}"),
                        ));
                    }
                    PositionSpec::Travel(v)
                }
            };
            let finite = |v: &Spanned<f64>, k: &str| -> Result<f64, FileError> {
                let x = *v.get_ref();
                if !x.is_finite() {
                    Err(err(
                        v.span(),
                        key(k),
                        format!("must be a finite number, got {x}"),
                    ))
                } else if x.abs() > MAX_VALUE {
                    Err(err(
                        v.span(),
                        key(k),
                        format!("must lie within ±1e12, got {x}"),
                    ))
                } else {
                    Ok(x)
                }
            };
            let (mut min, mut max) = (None, None);
            if let Some(l) = &t.limits {
                if t.min.is_some() || t.max.is_some() {
                    return Err(err(
                        l.span(),
                        key("limits"),
                        "give either `limits` or `min`/`max`, not both".into(),
                    ));
                }
                let &[lo, hi] = l.get_ref().as_slice() else {
                    return Err(err(
                        l.span(),
                        key("limits"),
                        format!(
                            "expected [lower, upper], found {} numbers",
                            l.get_ref().len()
                        ),
                    ));
                };
                if !(lo.is_finite() && hi.is_finite()) {
                    return Err(err(
                        l.span(),
                        key("limits"),
                        format!("limits must be finite numbers, got [{lo}, {hi}]"),
                    ));
                }
                if lo.abs() > MAX_VALUE || hi.abs() > MAX_VALUE {
                    return Err(err(
                        l.span(),
                        key("limits"),
                        format!("limits must lie within ±1e12, got [{lo}, {hi}]"),
                    ));
                }
                if lo > hi {
                    return Err(err(
                        l.span(),
                        key("limits"),
                        format!("lower limit {lo} is greater than upper limit {hi}"),
                    ));
                }
                (min, max) = (Some(lo), Some(hi));
            }
            if let Some(v) = &t.min {
                min = Some(finite(v, "min")?);
            }
            if let Some(v) = &t.max {
                max = Some(finite(v, "max")?);
            }
            if let (Some(lo), Some(hi), Some(v)) = (min, max, &t.max)
                && lo > hi
            {
                return Err(err(
                    v.span(),
                    key("max"),
                    format!("min {lo} is greater than max {hi}"),
                ));
            }
            let significance = finite(&t.significance, "significance")?;
            if significance < 0.0 {
                return Err(err(
                    t.significance.span(),
                    key("significance"),
                    format!("must be ≥ 0, got {significance}"),
                ));
            }
            let width = finite(&t.width, "width")?;
            if width <= 0.0 {
                return Err(err(
                    t.width.span(),
                    key("width"),
                    format!("must be > 0, got {width}"),
                ));
            }
            let flatness = finite(&t.flatness, "flatness")?;
            if flatness <= 0.0 {
                return Err(err(
                    t.flatness.span(),
                    key("flatness"),
                    format!("must be > 0, got {flatness}"),
                ));
            }
            let target = t.target.as_ref().map(|v| finite(v, "target")).transpose()?;
            if significance > 0.0 && target.is_none() {
                return Err(err(
                    t.significance.span(),
                    key("target"),
                    "a term with significance > 0 needs a `target`".into(),
                ));
            }
            terms.push(Term {
                characteristic,
                position,
                target,
                min,
                max,
                significance,
                width,
                flatness,
            });
        }
        if terms.is_empty() {
            return Err(FileError::at(
                file,
                text,
                None,
                Some("term".into()),
                "the problem has no [[term]]",
            ));
        }
        if terms.iter().all(|t| t.significance == 0.0) {
            return Err(FileError::at(
                file,
                text,
                None,
                Some("term".into()),
                "every term has significance 0, so there is no objective: give at least one term a significance > 0",
            ));
        }
        if variables.is_empty() {
            return Err(FileError::at(
                file,
                text,
                None,
                Some("bounds".into()),
                "no free coordinates: list at least one in [bounds]",
            ));
        }
        Ok(Problem {
            name: name.to_string(),
            suspension_path,
            travel,
            mode: raw.mode.unwrap_or(suspension.analysis.mode),
            travel_at: raw.travel_at.unwrap_or(suspension.analysis.travel_at),
            suspension,
            variables,
            terms,
            warnings,
        })
    }

    /// Weights `w_i = s_i / Σ s_j` of the terms (thesis eq. 165): they sum to 1 when some
    /// significance is positive (as in every problem that loads), and are all 0 otherwise.
    pub fn weights(&self) -> Vec<f64> {
        let sum: f64 = self.terms.iter().map(|t| t.significance).sum();
        if sum.is_finite() && sum > 0.0 {
            return self.terms.iter().map(|t| t.significance / sum).collect();
        }
        // Significances near f64::MAX overflow the sum (and made every weight 0): scale by
        // the largest first.
        let max = self
            .terms
            .iter()
            .map(|t| t.significance)
            .fold(0.0, f64::max);
        if !(max > 0.0 && max.is_finite()) {
            return vec![0.0; self.terms.len()];
        }
        let sum: f64 = self.terms.iter().map(|t| t.significance / max).sum();
        self.terms
            .iter()
            .map(|t| t.significance / max / sum)
            .collect()
    }

    /// Lower bounds of the free coordinates.
    pub fn lower(&self) -> Vec<f64> {
        self.variables.iter().map(|v| v.lower).collect()
    }

    /// Upper bounds of the free coordinates.
    pub fn upper(&self) -> Vec<f64> {
        self.variables.iter().map(|v| v.upper).collect()
    }
}
