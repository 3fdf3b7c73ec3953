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

use hardpoint_characteristics::{Characteristic, RideCharacteristic, UnknownCharacteristic};
use hardpoint_kinematics::{FileError, Hardpoint, Mode, Suspension, TravelAt};
use std::fmt;
use std::path::{Path, PathBuf};

mod parse;
pub(crate) mod rules;

pub use rules::Issue;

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

/// What a term reads: a characteristic of the corner, or a ride characteristic of its
/// actuation and anti-roll bar (the suspension file's `[actuation]`, `[anti_roll_bar]`).
///
/// ```
/// use hardpoint_optim::TermKey;
/// use hardpoint_characteristics::{Characteristic, RideCharacteristic};
/// assert_eq!("camber".parse(), Ok(TermKey::Characteristic(Characteristic::Camber)));
/// assert_eq!("motion_ratio".parse(), Ok(TermKey::Ride(RideCharacteristic::MotionRatio)));
/// assert!("wobble".parse::<TermKey>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TermKey {
    /// A characteristic of the corner.
    Characteristic(Characteristic),
    /// A ride characteristic.
    Ride(RideCharacteristic),
}

impl TermKey {
    /// The key as in files.
    pub const fn key(self) -> &'static str {
        match self {
            TermKey::Characteristic(c) => c.key(),
            TermKey::Ride(r) => r.key(),
        }
    }

    /// The unit.
    pub const fn unit(self) -> &'static str {
        match self {
            TermKey::Characteristic(c) => c.unit(),
            TermKey::Ride(r) => r.unit(),
        }
    }

    /// A human label (the anti-features named for `axle`).
    pub const fn label(self, axle: hardpoint_kinematics::Axle) -> &'static str {
        match self {
            TermKey::Characteristic(c) => c.label(axle),
            TermKey::Ride(r) => r.label(),
        }
    }
}

impl fmt::Display for TermKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl std::str::FromStr for TermKey {
    type Err = UnknownCharacteristic;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.parse::<Characteristic>() {
            Ok(c) => Ok(TermKey::Characteristic(c)),
            Err(e) => s
                .parse::<RideCharacteristic>()
                .map(TermKey::Ride)
                .map_err(|_| {
                    UnknownCharacteristic(format!(
                        "{}; or a ride characteristic (with an [actuation] or [anti_roll_bar]): {}",
                        e.0,
                        RideCharacteristic::ALL.map(|r| r.key()).join(", ")
                    ))
                }),
        }
    }
}

/// One term: a characteristic at a position, its bell-shaped objective term and its limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The characteristic.
    pub characteristic: TermKey,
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
    /// What scores the term: its bell and limits.
    pub(crate) fn score(&self) -> crate::objective::Score {
        crate::objective::Score {
            target: self.target,
            min: self.min,
            max: self.max,
            width: self.width,
            flatness: self.flatness,
        }
    }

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
        coordinate_label(self.hardpoint, self.axis)
    }
}

/// The label of coordinate `axis` (0 = x, 1 = y, 2 = z) of `hardpoint`, such as `LCA3.y`.
fn coordinate_label(hardpoint: Hardpoint, axis: usize) -> String {
    format!("{hardpoint}.{}", ["x", "y", "z"][axis])
}

/// The suspension's packaging checks enforced as constraints (a problem file's `[packaging]`):
/// for each named check, the smallest margin of its items over the grid (`hardpoint check`'s
/// margin: room left to the item's limit, in deg or mm) must be ≥ 0. The limits and the parts
/// are the suspension file's own `[packaging]` settings.
///
/// ```toml
/// [packaging]
/// checks = ["misalignment", "rim_clearance"]   # default: every check
/// travel_steps = 5                              # the grid (default: the suspension's)
/// rack_steps = 3
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PackagingSpec {
    /// The checks enforced, each once, in [`Check::ALL`](hardpoint_packaging::Check::ALL)
    /// order.
    pub checks: Vec<hardpoint_packaging::Check>,
    /// Points of the grid along the travel, if the problem sets them (else the suspension's).
    pub travel_steps: Option<usize>,
    /// Points of the grid along the rack, if the problem sets them (else the suspension's).
    pub rack_steps: Option<usize>,
}

/// Weights `w_i = s_i / Σ s_j` of terms with significances `s` (see [`Problem::weights`]).
pub(crate) fn weights_of(significances: &[f64]) -> Vec<f64> {
    let sum: f64 = significances.iter().sum();
    if sum.is_finite() && sum > 0.0 {
        return significances.iter().map(|s| s / sum).collect();
    }
    // Significances near f64::MAX overflow the sum (and made every weight 0): scale by the
    // largest first.
    let max = significances.iter().copied().fold(0.0, f64::max);
    if !(max > 0.0 && max.is_finite()) {
        return vec![0.0; significances.len()];
    }
    let sum: f64 = significances.iter().map(|s| s / max).sum();
    significances.iter().map(|s| s / max / sum).collect()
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
    /// Packaging checks enforced as constraints, if any.
    pub packaging: Option<PackagingSpec>,
    /// Non-fatal remarks (e.g. the suspension's start point lies outside its bounds).
    pub warnings: Vec<String>,
}

/// A problem file as written, parsed and checked on its own ([`ProblemSpec::parse`]): the
/// suspension it names is not read yet. [`ProblemSpec::resolve`] makes it a [`Problem`].
#[derive(Clone, Debug, PartialEq)]
pub struct ProblemSpec {
    /// The suspension file as the problem names it, relative to the problem file's folder.
    pub suspension: PathBuf,
    /// The stroke (mm), if the file gives one; else the suspension's.
    pub travel: Option<f64>,
    /// Roll or bump, if the file says; else the suspension's.
    pub mode: Option<Mode>,
    /// What travel measures, if the file says; else the suspension's.
    pub travel_at: Option<TravelAt>,
    /// The free coordinates, sorted by hardpoint, then x, y, z.
    pub variables: Vec<Variable>,
    /// The terms, in file order.
    pub terms: Vec<Term>,
    /// Packaging checks enforced as constraints, if any.
    pub packaging: Option<PackagingSpec>,
}

impl ProblemSpec {
    /// The problem of this specification with `suspension` (read from `suspension_path`, or
    /// the caller's own: the GUI's current document) as its start and fixed points; `name`
    /// is its display name. The stroke, mode and travel measure default to the suspension's
    /// `[analysis]`; a start coordinate outside its bounds is a warning.
    pub fn resolve(self, name: &str, suspension_path: PathBuf, suspension: Suspension) -> Problem {
        let warnings = self
            .variables
            .iter()
            .filter_map(|v| {
                let start = suspension.hardpoints[v.hardpoint][v.axis];
                (start < v.lower || start > v.upper).then(|| {
                    format!(
                        "bounds.{0}: the suspension's {0} = {start} lies outside [{1}, {2}]; random starts are drawn inside the bounds",
                        v.label(),
                        v.lower,
                        v.upper
                    )
                })
            })
            .collect();
        Problem {
            name: name.to_string(),
            suspension_path,
            travel: self.travel.unwrap_or(suspension.analysis.travel),
            mode: self.mode.unwrap_or(suspension.analysis.mode),
            travel_at: self.travel_at.unwrap_or(suspension.analysis.travel_at),
            suspension,
            variables: self.variables,
            terms: self.terms,
            packaging: self.packaging,
            warnings,
        }
    }
}

impl Problem {
    /// Reads a problem file and the suspension file it names (relative to the problem's
    /// folder), and makes the problem (named after the file's stem).
    pub fn load(path: impl AsRef<Path>) -> Result<Self, FileError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = FileError::read(path)?;
        let spec = ProblemSpec::parse(&text, &shown)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let suspension_path = dir.join(&spec.suspension);
        let suspension = Suspension::load(&suspension_path).map_err(|e| FileError {
            message: format!("{} (the suspension named in {shown})", e.message),
            ..e
        })?;
        let name = path
            .file_stem()
            .map_or_else(|| shown.clone(), |s| s.to_string_lossy().into_owned());
        let has_ride = suspension.actuation.is_some() || suspension.anti_roll_bar.is_some();
        if let Some(i) = spec
            .terms
            .iter()
            .position(|t| matches!(t.characteristic, TermKey::Ride(_)) && !has_ride)
        {
            return Err(FileError {
                file: shown,
                location: None,
                key: Some(format!("term[{}].characteristic", i + 1)),
                message: format!(
                    "{} is a ride characteristic: the suspension {} has no [actuation] or [anti_roll_bar]",
                    spec.terms[i].characteristic,
                    suspension_path.display()
                ),
            });
        }
        if spec.packaging.is_some()
            && let Err(e) = hardpoint_packaging::Packaging::new(&suspension)
        {
            return Err(FileError {
                file: shown,
                location: None,
                key: Some("packaging".into()),
                message: format!(
                    "the suspension {} cannot be checked: {e}",
                    suspension_path.display()
                ),
            });
        }
        Ok(spec.resolve(&name, suspension_path, suspension))
    }

    /// Every rule the problem breaks, in file order (each bound's and each term's first,
    /// then the problem's own): the rules [`ProblemSpec::parse`] enforces on a file, for a
    /// problem built or edited in code. Empty when the problem can run.
    pub fn issues(&self) -> Vec<Issue> {
        rules::issues(&self.variables, &self.terms)
    }

    /// Weights `w_i = s_i / Σ s_j` of the terms (thesis eq. 165): they sum to 1 when some
    /// significance is positive (as in every problem that loads), and are all 0 otherwise.
    pub fn weights(&self) -> Vec<f64> {
        let significances: Vec<f64> = self.terms.iter().map(|t| t.significance).collect();
        weights_of(&significances)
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
