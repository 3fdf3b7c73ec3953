//! What the views show, computed by the library: the current position, the down / reference /
//! up table, curves over the travel or steer range and the roll+steer camber check.
//!
//! Nothing here solves geometry itself; every number is a call into
//! [`hardpoint_characteristics::Analyser`].

use crate::document::Model;
use hardpoint_characteristics::curves::{
    self, Curve, CurveEnd, Derived, Grid, Key, Options, OuterWheelCamber, Quantity, SweepSpec,
};
use hardpoint_characteristics::{Characteristics, Position, Ride, RidePose, display};
use hardpoint_kinematics::{Mode, PoseError, TravelAt};

/// The position the user has dialled in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// Travel (mm, bump positive).
    pub travel: f64,
    /// Rack displacement (mm, positive towards the vehicle's right).
    pub steer: f64,
}

impl Default for Motion {
    fn default() -> Self {
        Motion {
            travel: 0.0,
            steer: 0.0,
        }
    }
}

/// The variable curves are plotted against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum XAxis {
    /// Travel over ±travel range, at the current steer.
    #[default]
    Travel,
    /// Steer over ±steer range, at the current travel.
    Steer,
}

impl XAxis {
    /// Axis title.
    pub fn label(self) -> &'static str {
        match self {
            XAxis::Travel => "travel (mm, bump +)",
            XAxis::Steer => "steer (rack mm, + to the right)",
        }
    }
}

/// The ranges of the sliders and curves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ranges {
    /// ±travel (mm): the file's `analysis.travel`.
    pub travel: f64,
    /// ±steer (mm, rack).
    pub steer: f64,
}

/// The current position with the opposite wheel's characteristics (for drawing its instant
/// centre) and the derived quantities of [`curves`] (roll angle, gradients).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    /// The solved position of the axle.
    pub position: Position,
    /// The opposite wheel's characteristics (in its own frame).
    pub other: Characteristics,
    /// Roll and steer angle, track change and the gradients at this position.
    pub derived: Derived,
    /// The linkage and ride characteristics, with an actuation or bar (an error where the
    /// linkage cannot be placed).
    pub ride: Option<Result<RidePose, PoseError>>,
}

/// The library's curve options for the model, with the gradients asked for.
pub fn options(model: &Model, travel_gradients: bool, steer_gradients: bool) -> Options {
    let a = &model.susp.analysis;
    Options {
        travel_gradients,
        steer_gradients,
        ..Options::new(a.mode, a.travel_at)
    }
}

/// Solves the current position (with every gradient).
pub fn current(model: &Model, motion: Motion) -> Result<Current, PoseError> {
    let (position, derived) = curves::derive(
        &model.analyser,
        motion.travel,
        motion.steer,
        &options(model, true, true),
    )?;
    let mode = model.susp.analysis.mode;
    let other = model
        .analyser
        .characteristics(mode, &position.other, &position.pose);
    let ride = model.analyser.ride(&position);
    Ok(Current {
        position,
        other,
        derived,
        ride,
    })
}

/// What one column of the table shows of a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColumnValues {
    /// The characteristics.
    pub characteristics: Characteristics,
    /// The derived quantities.
    pub derived: Derived,
    /// The ride characteristics, with an actuation or bar that can be placed there.
    pub ride: Option<Ride>,
}

impl Current {
    /// The position as a table column.
    pub fn column(&self) -> Column {
        Ok(ColumnValues {
            characteristics: self.position.characteristics,
            derived: self.derived,
            ride: self.ride.and_then(Result::ok).map(|r| r.ride),
        })
    }
}

/// One column of the table, or why its position does not assemble.
pub type Column = Result<ColumnValues, PoseError>;

/// The down / reference / up columns at ±`travel`, rack centred — the CLI's table.
pub fn table(model: &Model, travel: f64) -> [Column; 3] {
    let o = options(model, true, true);
    [-travel, 0.0, travel].map(|t| {
        curves::derive(&model.analyser, t, 0.0, &o).map(|(p, derived)| ColumnValues {
            characteristics: p.characteristics,
            derived,
            ride: model.analyser.ride(&p).and_then(Result::ok).map(|r| r.ride),
        })
    })
}

/// Number of samples of a curve.
pub const CURVE_SAMPLES: usize = 61;

/// The value of a characteristic or derived quantity in a table column.
pub fn column_value(col: &Column, key: Key) -> Option<f64> {
    let v = col.as_ref().ok()?;
    match key {
        Key::Characteristic(ch) => v.characteristics.get(ch),
        Key::Derived(q) => v.derived.get(q),
        Key::Ride(r) => v.ride.and_then(|ride| ride.get(r)),
    }
}

/// The curve of one key as runs of defined, finite points (an undefined value breaks the
/// line; the library already ends a curve at the first pose that does not assemble).
pub fn runs(curve: &Curve, key: Key) -> Vec<Vec<[f64; 2]>> {
    let mut runs = vec![];
    let mut run = vec![];
    for s in &curve.samples {
        let x = curve.along.of(&s.position);
        match key.of(s).filter(|y| y.is_finite()) {
            Some(y) => run.push([x, y]),
            None => {
                if !run.is_empty() {
                    runs.push(std::mem::take(&mut run));
                }
            }
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// Evenly spaced samples over `[-range, range]`.
pub fn samples(range: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n)
        .map(|i| -range + 2.0 * range * i as f64 / (n - 1) as f64)
        .collect()
}

/// Whether plotting `keys` needs the travel and the steer gradients.
pub fn gradients_needed(keys: &[Key]) -> (bool, bool) {
    let has = |list: &[Quantity]| {
        keys.iter()
            .any(|k| matches!(k, Key::Derived(q) if list.contains(q)))
    };
    (
        has(&Quantity::TRAVEL_GRADIENTS),
        has(&Quantity::STEER_GRADIENTS),
    )
}

/// The curve of `model` along `axis` over its range, the other coordinate held at the current
/// motion (the library's [`Curve`]).
pub fn sweep(
    model: &Model,
    axis: XAxis,
    motion: Motion,
    ranges: Ranges,
    gradients: (bool, bool),
) -> Curve {
    let o = options(model, gradients.0, gradients.1);
    match axis {
        XAxis::Travel => Curve::travel(
            &model.analyser,
            &samples(ranges.travel, CURVE_SAMPLES),
            motion.steer,
            &o,
        ),
        XAxis::Steer => Curve::steer(
            &model.analyser,
            &samples(ranges.steer, CURVE_SAMPLES),
            motion.travel,
            &o,
        ),
    }
}

/// The body roll angle (deg) at `travel` and `steer` in roll mode (the library's
/// [`Derived::roll_angle`]).
fn roll_at(model: &Model, travel: f64, steer: f64) -> Option<f64> {
    let o = Options {
        mode: Mode::Roll,
        ..options(model, false, false)
    };
    curves::derive(&model.analyser, travel, steer, &o)
        .ok()
        .map(|(_, d)| d.roll_angle)
}

/// The roll angles at the ends of `±range` of travel (roll mode), smaller first.
pub fn roll_range(model: &Model, range: f64) -> (f64, f64) {
    let a = roll_at(model, -range, 0.0).unwrap_or(0.0);
    let b = roll_at(model, range, 0.0).unwrap_or(0.0);
    (a.min(b), a.max(b))
}

/// The travel that gives `roll` degrees of body roll (roll mode), found by bisection over
/// library positions in `[-range, range]`; `None` when the range does not reach that roll.
pub fn travel_for_roll(model: &Model, roll: f64, steer: f64, range: f64) -> Option<f64> {
    let f = |t: f64| roll_at(model, t, steer).map(|r| r - roll);
    let (mut lo, mut hi) = (-range, range);
    let (flo, fhi) = (f(lo)?, f(hi)?);
    if flo == 0.0 {
        return Some(lo);
    }
    if fhi == 0.0 {
        return Some(hi);
    }
    if flo.signum() == fhi.signum() {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid)?;
        if fm.signum() == flo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-6 {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The outcome of the roll+steer camber check.
#[derive(Clone, Debug, PartialEq)]
pub enum CamberCheck {
    /// Not applicable (bump mode).
    NotRoll,
    /// The library's outer-wheel camber over the grid.
    Done {
        /// The largest outer-wheel camber; `None` when no outer-wheel pose assembled.
        outer: Option<OuterWheelCamber>,
        /// Poses solved.
        solved: usize,
        /// Poses requested.
        requested: usize,
        /// The first place a curve of the grid ended short, if any.
        first_end: Option<CurveEnd>,
    },
}

impl CamberCheck {
    /// Whether the outer wheel's camber turns positive.
    pub fn is_positive(&self) -> bool {
        matches!(self, CamberCheck::Done { outer: Some(o), .. } if o.is_positive())
    }
}

/// Grid points per axis of the camber check.
pub const GRID_N: usize = 21;

/// The roll+steer grid check of the outer wheel's camber ([`Grid::outer_wheel_camber`]):
/// travel in `[0, range]` (the outer wheel is in bump) × steer in `±steer range`.
pub fn camber_check(model: &Model, ranges: Ranges) -> CamberCheck {
    let a = &model.susp.analysis;
    if a.mode != Mode::Roll {
        return CamberCheck::NotRoll;
    }
    let travels: Vec<f64> = (0..GRID_N)
        .map(|i| ranges.travel * i as f64 / (GRID_N - 1) as f64)
        .collect();
    let mut spec = SweepSpec::new(
        travels,
        samples(ranges.steer, GRID_N),
        Mode::Roll,
        a.travel_at,
    );
    // The steer gradients stay on: the library takes the into-turn rack direction from
    // d toe / d steer, which `Grid::from_curves` only computes when they are asked for.
    spec.options.travel_gradients = false;
    let requested = spec.pose_count();
    let grid: Grid = spec.solve(&model.analyser);
    CamberCheck::Done {
        outer: grid.outer_wheel_camber(),
        solved: grid.solved(),
        requested,
        first_end: grid.ends().next().copied(),
    }
}

/// Formats a value for a table: fixed decimals by unit, `—` when undefined or not finite
/// (never `NaN`).
pub fn fmt_value(key: Key, v: Option<f64>) -> String {
    match v.filter(|v| v.is_finite()) {
        None => "—".to_string(),
        Some(v) => {
            let d = match key.unit() {
                "deg" => 3,
                "%" => 1,
                "deg/mm" => 4,
                "deg/deg" | "mm/mm" => 3,
                _ => 2,
            };
            display::fixed(v, d)
        }
    }
}

/// A travel measurement's short name.
pub fn travel_at_label(at: TravelAt) -> &'static str {
    match at {
        TravelAt::WheelCentre => "wheel centre",
        TravelAt::Lca3 => "LCA3",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::Document;
    use hardpoint_characteristics::{Characteristic, RideCharacteristic};

    fn model() -> Model {
        Document::example().model
    }

    const CAMBER: Key = Key::Characteristic(Characteristic::Camber);

    #[test]
    fn table_matches_library() {
        let m = model();
        let [down, r, up] = m.analyser.roll3(30.0, TravelAt::Lca3).unwrap();
        let t = table(&m, 30.0);
        assert_eq!(column_value(&t[0], CAMBER), Some(down.camber));
        assert_eq!(
            column_value(&t[1], Key::Characteristic(Characteristic::Caster)),
            Some(r.caster)
        );
        assert_eq!(t[2].as_ref().unwrap().characteristics.toe, up.toe);
        assert!(column_value(&t[1], Key::Derived(Quantity::CamberGain)).is_some());
        // The example's actuation: the ride columns are the analyser's.
        let ride = |t: f64| {
            let p = m
                .analyser
                .position(t, 0.0, m.susp.analysis.mode, m.susp.analysis.travel_at);
            m.analyser.ride(&p.unwrap()).unwrap().unwrap().ride
        };
        let mr = Key::Ride(RideCharacteristic::MotionRatio);
        assert_eq!(column_value(&t[2], mr), ride(30.0).motion_ratio);
        assert!(column_value(&t[0], mr) < column_value(&t[2], mr));
    }

    #[test]
    fn roll_round_trip() {
        let m = model();
        let p = current(
            &m,
            Motion {
                travel: 20.0,
                steer: 0.0,
            },
        )
        .unwrap();
        let roll = p.derived.roll_angle;
        assert!(
            roll > 0.0,
            "bump on the modelled side rolls towards it: {roll}"
        );
        let t = travel_for_roll(&m, roll, 0.0, 30.0).unwrap();
        assert!((t - 20.0).abs() < 1e-4, "{t}");
        assert_eq!(travel_for_roll(&m, 90.0, 0.0, 30.0), None);
        let (lo, hi) = roll_range(&m, 30.0);
        assert!(lo < 0.0 && hi > 0.0);
    }

    #[test]
    fn sweep_is_the_library_curve() {
        let m = model();
        let r = Ranges {
            travel: 30.0,
            steer: 10.0,
        };
        let c = sweep(&m, XAxis::Travel, Motion::default(), r, (false, false));
        assert_eq!(c.samples.len(), CURVE_SAMPLES);
        let runs = runs(&c, CAMBER);
        assert_eq!(runs.len(), 1);
        assert_eq!(runs[0].len(), CURVE_SAMPLES);
        let last = runs[0][CURVE_SAMPLES - 1];
        assert_eq!(last[0], 30.0);
        assert!((last[1] - -0.9786).abs() < 1e-4);
        let far = sweep(
            &m,
            XAxis::Travel,
            Motion::default(),
            Ranges {
                travel: 400.0,
                steer: 10.0,
            },
            (false, false),
        );
        assert!(!far.ends.is_empty());
        assert_eq!(
            gradients_needed(&[CAMBER, Key::Derived(Quantity::BumpSteer)]),
            (true, false)
        );
    }

    #[test]
    fn formatting_never_shows_nan() {
        assert_eq!(fmt_value(CAMBER, Some(f64::NAN)), "—");
        assert_eq!(fmt_value(CAMBER, None), "—");
        assert_eq!(fmt_value(CAMBER, Some(-0.00001)), "0.000");
        assert_eq!(
            fmt_value(
                Key::Characteristic(Characteristic::ScrubRadius),
                Some(10.314)
            ),
            "10.31"
        );
    }

    #[test]
    fn camber_check_uses_the_library_grid() {
        let m = model();
        let r = camber_check(
            &m,
            Ranges {
                travel: 30.0,
                steer: 20.0,
            },
        );
        match r {
            CamberCheck::Done {
                outer: Some(o),
                requested,
                ..
            } => {
                assert_eq!(requested, GRID_N * GRID_N);
                assert!(!o.is_positive(), "{o:?}");
            }
            other => panic!("{other:?}"),
        }
    }
}
