//! Problems on a whole car: both axles' hardpoints free together, terms on any wheel, on the
//! car's steering and roll axis in any body motion, and on its roll and pitch balance.
//!
//! ```toml
//! car = "car.toml"                 # relative to this file
//!
//! [bounds.front]                   # the front corner file's coordinates, in its frame
//! TR1 = { x = [-40.0, -20.0] }
//! [bounds.rear]                    # the rear corner file's
//! UCA1 = { z = [-290.0, -250.0] }
//!
//! [[term]]
//! characteristic = "ackermann"     # a car key (hardpoint_car::CarKey) in a motion
//! steering_wheel = 90.0            # the motion: heave, roll, pitch, steering_wheel (default 0)
//! target = 50.0
//! limits = [20.0, 80.0]
//! significance = 50
//! width = 20
//! flatness = 1
//!
//! [[term]]
//! characteristic = "camber"        # a corner or ride characteristic needs a `wheel`
//! wheel = "FR"                     # FL, FR, RL or RR
//! roll = 2.0
//! steering_wheel = 90.0
//! target = -1.5
//! significance = 50
//! width = 0.5
//! flatness = 1
//!
//! [[term]]
//! characteristic = "camber"        # or on both wheels of an axle: "front" or "rear"
//! axle = "front"
//! heave = 20.0
//! max = -0.5
//! significance = 20
//! width = 0.5
//! flatness = 1
//!
//! [[term]]
//! characteristic = "lltd_front"    # a balance key (hardpoint_car::BalanceKey): no motion
//! min = 45.0
//! significance = 0
//! width = 1
//! flatness = 1
//! ```
//!
//! An `axle` term stands for two wheel terms, one per wheel of the axle (FL and FR, or RL and
//! RR), each with the term's target, limits, width and flatness and half its significance: the
//! limits hold on both wheels, and the axle weighs in the objective as one term of its
//! significance, shared by its wheels.
//!
//! The objective and the limits are the corner problem's (thesis eq. 164–169, computed by the
//! same code): each term's bell weighted by its significance, each limit a constraint. The
//! car is rebuilt from its two corner files for every design ([`Car::new`]), so every term —
//! the anti-features and rates too — sees the design.
//!
//! The car must be symmetric (each axle one corner file, `front` and `rear`, its other wheel
//! the mirror image): freeing `[bounds.front]` moves both front wheels together. A car file
//! naming `front_left`/`front_right` or `rear_left`/`rear_right` is an error naming the keys.

use crate::objective::{
    EvaluationError, FEASIBILITY_TOL, INFEASIBLE_CONSTRAINT, INFEASIBLE_OBJECTIVE, Score, Scoring,
};
use crate::optimiser::LocalProblem;
use crate::problem::{TermKey, Variable, weights_of};
use crate::{Evaluation, problem::rules};
use hardpoint_car::{BalanceKey, Car, CarFile, CarKey, CarMotion, CarPosition, WHEELS};
use hardpoint_kinematics::{FileError, Hardpoint};
use hardpoint_simd::Isa;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What a car term reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CarRead {
    /// A corner or ride characteristic of one wheel (0 = FL, 1 = FR, 2 = RL, 3 = RR), in its
    /// corner frame.
    Wheel {
        /// Index into [`WHEELS`].
        wheel: usize,
        /// The characteristic.
        key: TermKey,
    },
    /// A car-level value of a position.
    Car(CarKey),
    /// A value of the roll or pitch balance (at rest).
    Balance(BalanceKey),
}

impl CarRead {
    /// A label such as `camber FR` or `ackermann`.
    pub fn label(&self) -> String {
        match self {
            CarRead::Wheel { wheel, key } => format!("{key} {}", WHEELS[*wheel]),
            CarRead::Car(k) => k.key().to_string(),
            CarRead::Balance(k) => k.key().to_string(),
        }
    }
}

/// One term of a car problem: what it reads, in which motion, its bell and its limits (as a
/// corner problem's [`Term`](crate::Term)).
#[derive(Clone, Debug, PartialEq)]
pub struct CarTerm {
    /// What it reads.
    pub read: CarRead,
    /// The body motion it is read in (the car at rest for a balance key).
    pub motion: CarMotion,
    /// Target value (required when `significance > 0`).
    pub target: Option<f64>,
    /// Lower limit.
    pub min: Option<f64>,
    /// Upper limit.
    pub max: Option<f64>,
    /// Significance ≥ 0 (0: a pure constraint).
    pub significance: f64,
    /// Width of the bell (> 0).
    pub width: f64,
    /// Flatness of the bell (> 0).
    pub flatness: f64,
}

impl CarTerm {
    /// A label such as `camber FR at roll 2°, steering wheel 90°`.
    pub fn label(&self) -> String {
        let m = &self.motion;
        let parts: Vec<String> = [
            ("heave", m.heave, " mm"),
            ("roll", m.roll, "°"),
            ("pitch", m.pitch, "°"),
            ("steering wheel", m.steering_wheel, "°"),
        ]
        .into_iter()
        .filter(|(_, v, _)| *v != 0.0)
        .map(|(name, v, unit)| format!("{name} {v}{unit}"))
        .collect();
        if parts.is_empty() {
            self.read.label()
        } else {
            format!("{} at {}", self.read.label(), parts.join(", "))
        }
    }

    fn score(&self) -> Score {
        Score {
            target: self.target,
            min: self.min,
            max: self.max,
            width: self.width,
            flatness: self.flatness,
        }
    }
}

/// One free coordinate of a car problem: a hardpoint coordinate of one axle's corner file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarVariable {
    /// 0 = the front corner file, 1 = the rear.
    pub axle: usize,
    /// The coordinate and its bounds (in that corner file's frame).
    pub variable: Variable,
}

impl CarVariable {
    /// A label such as `front.TR1.x`.
    pub fn label(&self) -> String {
        format!("{}.{}", ["front", "rear"][self.axle], self.variable.label())
    }
}

/// A car problem ready to evaluate (see the [module docs](self)).
#[derive(Clone, Debug)]
pub struct CarProblem {
    name: String,
    car_path: PathBuf,
    car: CarFile,
    variables: Vec<CarVariable>,
    terms: Vec<CarTerm>,
    /// The distinct motions of the terms that read a position, and each term's index into it.
    motions: Vec<CarMotion>,
    term_motion: Vec<Option<usize>>,
    needs_balance: bool,
    scoring: Scoring,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// Whether a TOML text is a car problem (it names a `car`).
pub fn is_car_problem(text: &str) -> bool {
    text.lines().any(|l| {
        l.trim_start()
            .strip_prefix("car")
            .is_some_and(|rest| rest.trim_start().starts_with('='))
    })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCarProblem {
    car: PathBuf,
    #[serde(default)]
    bounds: RawAxleBounds,
    #[serde(default, rename = "term")]
    terms: Vec<RawCarTerm>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawAxleBounds {
    #[serde(default)]
    front: BTreeMap<String, RawBounds>,
    #[serde(default)]
    rear: BTreeMap<String, RawBounds>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    x: Option<Vec<f64>>,
    y: Option<Vec<f64>>,
    z: Option<Vec<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCarTerm {
    characteristic: String,
    wheel: Option<String>,
    axle: Option<String>,
    heave: Option<f64>,
    roll: Option<f64>,
    pitch: Option<f64>,
    steering_wheel: Option<f64>,
    target: Option<f64>,
    limits: Option<Vec<f64>>,
    min: Option<f64>,
    max: Option<f64>,
    significance: f64,
    width: f64,
    flatness: f64,
}

impl CarProblem {
    /// Reads a car problem and the car file it names (relative to the problem's folder).
    pub fn load(path: impl AsRef<Path>) -> Result<CarProblem, FileError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = FileError::read(path)?;
        let raw: RawCarProblem =
            toml::from_str(&text).map_err(|e| FileError::from_toml(&shown, &text, &e))?;
        let err = |key: String, message: String| FileError {
            file: shown.clone(),
            location: None,
            key: Some(key),
            message,
        };
        let car_path = path.parent().unwrap_or(Path::new(".")).join(&raw.car);
        let car = CarFile::load(&car_path).map_err(|e| FileError {
            message: format!("{} (the car named in {shown})", e.message),
            ..e
        })?;
        if !car.is_symmetric() {
            let axles: Vec<&str> = [
                (car.front_right.is_some(), "front_left/front_right"),
                (car.rear_right.is_some(), "rear_left/rear_right"),
            ]
            .into_iter()
            .filter_map(|(asymmetric, keys)| asymmetric.then_some(keys))
            .collect();
            return Err(err(
                "car".into(),
                format!(
                    "{} names {}: a car problem frees the corner files of a symmetric car only (each axle one file, `front` and `rear`, both wheels moving together)",
                    car_path.display(),
                    axles.join(" and ")
                ),
            ));
        }
        let mut variables = Vec::new();
        for (axle, bounds) in [&raw.bounds.front, &raw.bounds.rear]
            .into_iter()
            .enumerate()
        {
            let name = ["front", "rear"][axle];
            for (point, b) in bounds {
                let hardpoint: Hardpoint =
                    point
                        .parse()
                        .map_err(|e: hardpoint_kinematics::UnknownHardpoint| {
                            err(format!("bounds.{name}.{point}"), e.to_string())
                        })?;
                for (axis, range) in [&b.x, &b.y, &b.z].into_iter().enumerate() {
                    let Some(range) = range else { continue };
                    let v = CarVariable {
                        axle,
                        variable: Variable {
                            hardpoint,
                            axis,
                            lower: f64::NAN,
                            upper: f64::NAN,
                        },
                    };
                    let &[lower, upper] = range.as_slice() else {
                        return Err(err(
                            format!("bounds.{}", v.label()),
                            format!("expected [lower, upper], found {} numbers", range.len()),
                        ));
                    };
                    let v = CarVariable {
                        variable: Variable {
                            lower,
                            upper,
                            ..v.variable
                        },
                        ..v
                    };
                    if let Err(message) = v.variable.check() {
                        return Err(err(format!("bounds.{}", v.label()), message));
                    }
                    variables.push(v);
                }
            }
        }
        let mut terms = Vec::new();
        for (i, t) in raw.terms.iter().enumerate() {
            terms.extend(
                car_terms(t).map_err(|(field, m)| err(format!("term[{}].{field}", i + 1), m))?,
            );
        }
        let significances: Vec<f64> = terms.iter().map(|t| t.significance).collect();
        if let Err((key, message)) = rules::problem_rules(&significances) {
            return Err(err(key, message));
        }
        if variables.is_empty() {
            return Err(err(
                "bounds".into(),
                "no free coordinates: list at least one in [bounds.front] or [bounds.rear]".into(),
            ));
        }
        let name = path
            .file_stem()
            .map_or_else(|| shown.clone(), |s| s.to_string_lossy().into_owned());
        Ok(CarProblem::new(name, car_path, car, variables, terms))
    }

    /// A car problem from its parts (terms and bounds as [`CarProblem::load`] checks them, the
    /// car symmetric: [`CarProblem::design`] sets the free coordinates in
    /// [`CarFile::front`] and [`CarFile::rear`]).
    pub fn new(
        name: String,
        car_path: PathBuf,
        car: CarFile,
        variables: Vec<CarVariable>,
        terms: Vec<CarTerm>,
    ) -> CarProblem {
        let mut motions: Vec<CarMotion> = Vec::new();
        let term_motion = terms
            .iter()
            .map(|t| {
                if matches!(t.read, CarRead::Balance(_)) {
                    return None;
                }
                Some(match motions.iter().position(|m| *m == t.motion) {
                    Some(i) => i,
                    None => {
                        motions.push(t.motion);
                        motions.len() - 1
                    }
                })
            })
            .collect();
        let scores: Vec<Score> = terms.iter().map(CarTerm::score).collect();
        let significances: Vec<f64> = terms.iter().map(|t| t.significance).collect();
        CarProblem {
            name,
            car_path,
            needs_balance: terms.iter().any(|t| matches!(t.read, CarRead::Balance(_))),
            scoring: Scoring::new(&scores, &weights_of(&significances)),
            lower: variables.iter().map(|v| v.variable.lower).collect(),
            upper: variables.iter().map(|v| v.variable.upper).collect(),
            car,
            variables,
            terms,
            motions,
            term_motion,
        }
    }

    /// Display name (the file's stem).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The car file the problem names.
    pub fn car_path(&self) -> &Path {
        &self.car_path
    }

    /// The car as in its files: the start and fixed points.
    pub fn car(&self) -> &CarFile {
        &self.car
    }

    /// The free coordinates.
    pub fn variables(&self) -> &[CarVariable] {
        &self.variables
    }

    /// The terms.
    pub fn terms(&self) -> &[CarTerm] {
        &self.terms
    }

    /// The corner files' own values of the free coordinates, clamped into the bounds.
    pub fn start_point(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| {
                let s = self.axle_file(v.axle);
                let b = &v.variable;
                s.hardpoints[b.hardpoint][b.axis].clamp(b.lower, b.upper)
            })
            .collect()
    }

    fn axle_file(&self, axle: usize) -> &hardpoint_kinematics::Suspension {
        if axle == 0 {
            &self.car.front
        } else {
            &self.car.rear
        }
    }

    /// The car of design `x`: the car file with the free coordinates of its corner files set.
    pub fn design(&self, x: &[f64]) -> CarFile {
        let mut car = self.car.clone();
        for (v, &xi) in self.variables.iter().zip(x) {
            let s = if v.axle == 0 {
                &mut car.front
            } else {
                &mut car.rear
            };
            s.hardpoints[v.variable.hardpoint][v.variable.axis] = xi;
        }
        car
    }

    /// The value of each term for design `x`, or why the design cannot be evaluated.
    pub fn values(&self, x: &[f64]) -> Result<Vec<f64>, EvaluationError> {
        let fail = |m: String| EvaluationError(m);
        let car = Car::new(self.design(x)).map_err(|e| fail(e.to_string()))?;
        let positions: Vec<CarPosition> = self
            .motions
            .iter()
            .map(|m| car.position(m).map_err(|e| fail(e.to_string())))
            .collect::<Result<_, _>>()?;
        let balance = if self.needs_balance {
            let roll = car.roll_balance().map_err(|e| fail(e.to_string()))?;
            let pitch = car.pitch_balance().map_err(|e| fail(e.to_string()))?;
            Some((roll, pitch))
        } else {
            None
        };
        // Each motion's ride characteristics, solved when a term first needs them.
        let mut rides = vec![None; positions.len()];
        self.terms
            .iter()
            .zip(&self.term_motion)
            .map(|(t, &m)| {
                let value = match (t.read, m) {
                    (CarRead::Balance(k), _) => balance.as_ref().and_then(|(r, p)| k.get(r, p)),
                    (CarRead::Car(k), Some(m)) => k.get(&positions[m]),
                    (CarRead::Wheel { wheel, key }, Some(m)) => {
                        let w = &positions[m].wheels[wheel];
                        match key {
                            TermKey::Characteristic(c) => w.characteristics.get(c),
                            TermKey::Ride(r) => match &rides[m]
                                .get_or_insert_with(|| car.rides(&positions[m].wheels))[wheel]
                            {
                                Some(Ok(ride)) => ride.ride.get(r),
                                Some(Err(e)) => return Err(fail(e.to_string())),
                                None => None,
                            },
                        }
                    }
                    (_, None) => None,
                };
                match value {
                    Some(v) if v.is_finite() => Ok(v),
                    _ => Err(fail(format!("{} is undefined for this design", t.label()))),
                }
            })
            .collect()
    }

    /// Evaluates a design fully (for reports).
    pub fn evaluate_design(&self, x: &[f64]) -> Evaluation {
        match self.values(x) {
            Ok(values) => {
                let slots = self.scoring.to_slots(&values);
                let mut g = vec![0.0; self.scoring.n_limits()];
                let objective = self.scoring.score(&slots, &mut g, Isa::Baseline);
                Evaluation {
                    objective,
                    max_violation: self.scoring.max_violation(&g),
                    values: values.into_iter().map(Some).collect(),
                    failure: None,
                }
            }
            Err(e) => Evaluation {
                objective: INFEASIBLE_OBJECTIVE,
                values: vec![None; self.terms.len()],
                max_violation: f64::INFINITY,
                failure: Some(e.0),
            },
        }
    }
}

impl CarProblem {
    /// The limits a design misses: `(term, value, violated bound)`.
    pub fn missed_limits(&self, x: &[f64]) -> Vec<(CarTerm, f64, f64)> {
        let Ok(values) = self.values(x) else {
            return Vec::new();
        };
        self.scoring
            .missed(&values)
            .into_iter()
            .map(|(k, v, b)| (self.terms[k].clone(), v, b))
            .collect()
    }
}

/// The terms a term of the file stands for (two for an `axle` term: see the module docs), or
/// the field that is wrong and why.
fn car_terms(t: &RawCarTerm) -> Result<Vec<CarTerm>, (&'static str, String)> {
    let Some(axle) = t.axle.as_deref() else {
        return car_term(t, t.wheel.as_deref()).map(|term| vec![term]);
    };
    if t.wheel.is_some() {
        return Err(("axle", "give either `wheel` or `axle`, not both".into()));
    }
    let wheels = match axle.to_ascii_lowercase().as_str() {
        "front" => [WHEELS[0], WHEELS[1]],
        "rear" => [WHEELS[2], WHEELS[3]],
        _ => {
            return Err((
                "axle",
                format!("unknown axle `{axle}`: \"front\" or \"rear\""),
            ));
        }
    };
    wheels
        .into_iter()
        .map(|w| {
            let term = car_term(t, Some(w))?;
            Ok(CarTerm {
                significance: term.significance / 2.0,
                ..term
            })
        })
        .collect()
}

/// A term of the file read on `wheel` (the file's `wheel`, or one wheel of its `axle`), or the
/// field that is wrong and why.
fn car_term(t: &RawCarTerm, wheel: Option<&str>) -> Result<CarTerm, (&'static str, String)> {
    let motion = CarMotion {
        heave: t.heave.unwrap_or(0.0),
        roll: t.roll.unwrap_or(0.0),
        pitch: t.pitch.unwrap_or(0.0),
        steering_wheel: t.steering_wheel.unwrap_or(0.0),
    };
    let has_motion =
        t.heave.is_some() || t.roll.is_some() || t.pitch.is_some() || t.steering_wheel.is_some();
    for (field, v) in [
        ("heave", motion.heave),
        ("roll", motion.roll),
        ("pitch", motion.pitch),
        ("steering_wheel", motion.steering_wheel),
    ] {
        if !v.is_finite() {
            return Err((field, format!("must be a finite number, got {v}")));
        }
    }
    let name = t.characteristic.as_str();
    let read = if let Ok(k) = name.parse::<BalanceKey>() {
        if has_motion {
            return Err((
                "characteristic",
                format!(
                    "{k} is a value of the car at rest: give it no heave, roll, pitch or steering_wheel"
                ),
            ));
        }
        CarRead::Balance(k)
    } else if let Ok(k) = name.parse::<CarKey>() {
        CarRead::Car(k)
    } else {
        let key: TermKey = name.parse().map_err(|_| {
            (
                "characteristic",
                format!(
                    "unknown characteristic `{name}`: a corner or ride characteristic with a `wheel`, a car key ({}) or a balance key ({})",
                    CarKey::ALL.map(|k| k.key()).join(", "),
                    BalanceKey::ROLL
                        .iter()
                        .chain(&BalanceKey::PITCH)
                        .map(|k| k.key())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        })?;
        let wheel = wheel.ok_or((
            "wheel",
            format!("{name} is a characteristic of a wheel: give wheel = \"FL\", \"FR\", \"RL\" or \"RR\", or axle = \"front\" or \"rear\""),
        ))?;
        let wheel = WHEELS
            .iter()
            .position(|w| w.eq_ignore_ascii_case(wheel))
            .ok_or((
                "wheel",
                format!("unknown wheel `{wheel}`: FL, FR, RL or RR"),
            ))?;
        CarRead::Wheel { wheel, key }
    };
    if wheel.is_some() && !matches!(read, CarRead::Wheel { .. }) {
        return Err((
            if t.axle.is_some() { "axle" } else { "wheel" },
            format!("{name} is a value of the car, not of a wheel"),
        ));
    }
    let (min, max) = match &t.limits {
        Some(l) => {
            if t.min.is_some() || t.max.is_some() {
                return Err((
                    "limits",
                    "give either `limits` or `min`/`max`, not both".into(),
                ));
            }
            let &[lo, hi] = l.as_slice() else {
                return Err((
                    "limits",
                    format!("expected [lower, upper], found {} numbers", l.len()),
                ));
            };
            (Some(lo), Some(hi))
        }
        None => (t.min, t.max),
    };
    let term = CarTerm {
        read,
        motion,
        target: t.target,
        min,
        max,
        significance: t.significance,
        width: t.width,
        flatness: t.flatness,
    };
    rules::score_rules(&term.score(), term.significance).map_err(|(f, m)| (f.key(), m))?;
    Ok(term)
}

impl LocalProblem for CarProblem {
    fn dim(&self) -> usize {
        self.variables.len()
    }

    /// One assembly constraint (`+1` assembled, `−1` not) and one per limit.
    fn n_constraints(&self) -> usize {
        1 + self.scoring.n_limits()
    }

    fn lower(&self) -> &[f64] {
        &self.lower
    }

    fn upper(&self) -> &[f64] {
        &self.upper
    }

    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        match self.values(x) {
            Ok(values) => {
                g[0] = 1.0;
                let slots = self.scoring.to_slots(&values);
                self.scoring.score(&slots, &mut g[1..], Isa::Baseline)
            }
            Err(_) => {
                g[0] = -1.0;
                g[1..].fill(INFEASIBLE_CONSTRAINT);
                INFEASIBLE_OBJECTIVE
            }
        }
    }

    fn max_violation(&self, _x: &[f64], g: &[f64]) -> f64 {
        if g[0] < 0.0 {
            return f64::INFINITY;
        }
        self.scoring.max_violation(&g[1..])
    }

    fn feasibility_tol(&self) -> f64 {
        FEASIBILITY_TOL
    }
}
