//! Curves and grids of positions: characteristics against travel and steer, and the gradients
//! engineers read off them (camber gain, bump steer, roll camber, roll-centre migration, track
//! change rate, toe per mm of rack, steering ratio).
//!
//! ```
//! use hardpoint_characteristics::curves::{Quantity, SweepSpec};
//! use hardpoint_characteristics::{Analyser, Characteristic};
//! use hardpoint_kinematics::{Mode, Suspension, TravelAt};
//!
//! let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
//! let analyser = Analyser::new(&susp)?;
//! // Bump/droop ±30 mm in 1.5 mm steps at five rack positions, chassis roll.
//! let travels: Vec<f64> = (-20..=20).map(|i| 1.5 * f64::from(i)).collect();
//! let spec = SweepSpec::new(travels, vec![-10.0, -5.0, 0.0, 5.0, 10.0], Mode::Roll, TravelAt::Lca3);
//! let grid = spec.solve(&analyser);
//! assert_eq!(grid.curves.len(), 5); // one travel curve per steer value
//! let straight = &grid.curves[2];
//! let at_ref = straight.reference().unwrap();
//! assert_eq!(at_ref.position.travel, 0.0);
//! // Camber gain at the reference, deg per mm of (LCA3) travel.
//! let gain = at_ref.derived.get(Quantity::CamberGain).unwrap();
//! assert!(gain > 0.0);
//! // The outer wheel (the modelled wheel in bump) keeps negative camber on this car.
//! assert!(!grid.outer_wheel_camber().unwrap().is_positive());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Definitions and signs
//!
//! * **Body roll angle** `φ` (deg), [`Derived::roll_angle`]: the roll of the ground plane
//!   relative to the body, about the body's x axis, from the two contact patches. With
//!   `d = CP − CP'` in the modelled corner's frame (x forward, y outboard, z up; `CP'` the
//!   opposite wheel's contact patch mirrored into that frame), `φ = atan2(d_z, d_y)`.
//!   Positive when the modelled wheel's contact patch is higher relative to the body than the
//!   opposite one, i.e. when the modelled wheel is in bump and the body leans towards it —
//!   the modelled wheel is then the *outer* wheel of the corner. This is the same ground plane
//!   the characteristics are measured in. In [`Mode::Bump`] the ground is the body horizontal
//!   by definition and `φ = 0`.
//! * **Outer wheel** ([`Grid::outer_wheel_camber`]): in [`Mode::Roll`], with bump positive on
//!   the modelled wheel, the modelled wheel is the outer wheel of a corner when it is in bump
//!   (`travel ≥ 0`; travel 0, no roll, is included so that the check also covers the steered
//!   wheel at ride height) and steered *into* that corner: the outer wheel of a turn away from
//!   the modelled side turns its front towards the vehicle centreline, the toe-in direction.
//!   The rack direction that does so is the sign of `d toe / d steer` at the reference
//!   ([`Grid::into_turn_steer_sign`]); steer 0 always counts. Poses in bump steered the other
//!   way (countersteer) are reported separately ([`OuterWheelCamber::countersteer`]) and not
//!   flagged.
//! * **Road-wheel steer angle** `δ` (deg), [`Derived::steer_angle`]: the top-view rotation of
//!   the modelled wheel from its reference toe, positive when the front of the wheel turns
//!   towards the vehicle's right (SAE J670, the same sense as a positive rack displacement):
//!   `δ = toe − toe₀` on a left corner and `δ = −(toe − toe₀)` on a right corner.
//! * **Track change** (mm), [`Derived::track_change`]: the change of the lateral distance
//!   between the contact patches, the modelled wheel's half-track change plus the opposite
//!   wheel's (each positive outboard), positive when the track widens.
//!
//! ## Gradients
//! Every gradient is a derivative at the pose itself, computed from the exact (closed-form)
//! solver by a **central difference** `(f(x + h) − f(x − h)) / 2h` of step `h`
//! ([`DEFAULT_STEP`], 0.002 mm of travel or rack) — not from the neighbouring samples of the
//! curve, so it does not depend on the sweep's step. Its truncation error is `h²/6·f'''`
//! (below 1e-6 relative on VulpesR, where the roll centre's lateral position is the most
//! curved quantity) and its rounding error is of order 1e-11; in wheel-centre travel, whose
//! solve is to 1e-9 mm, the error is at most ~1e-9 mm / 2h ≈ 3e-7 relative. Travel gradients
//! are per mm of the requested travel (wheel centre or LCA3, as the sweep's [`TravelAt`]
//! says), with the opposite wheel following the mode exactly as in [`Analyser::position`];
//! steer gradients are per mm of rack.
//!
//! Where a pose at `x ± h` does not assemble (the end of the wheel's reach), the one-sided
//! second-order difference `(−3f(x) + 4f(x + s) − f(x + 2s)) / 2s` with `s = ±h` towards the
//! side that assembles is used; where neither side assembles the gradient is `None`. Near the
//! end of the reach a joint's circle and sphere become tangent and every gradient grows like
//! `1/√(distance to the end)`, so there the one-sided value is only an estimate.
//!
//! | quantity | definition | unit |
//! |---|---|---|
//! | camber gain | `d camber / d travel` | deg/mm |
//! | bump steer | `d toe / d travel` (toe-in positive) | deg/mm |
//! | roll camber | `d camber / d φ` (roll mode only) — positive: the outer wheel loses negative camber as the body rolls | deg/deg |
//! | roll-centre migration | `d RC height / d travel`, and `d RC lateral / d travel` | mm/mm |
//! | half-track / track change rate | `d half-track change / d travel`, `d track change / d travel` | mm/mm |
//! | toe per mm of rack | `d toe / d steer` | deg/mm |
//! | steer angle per mm of rack | `d δ / d steer` | deg/mm |
//! | steering ratio at the wheel | `d steer / d δ`: mm of rack per degree of road-wheel angle; times the steering-wheel degrees per mm of rack (360° / c-factor) it is the overall steering ratio | mm/deg |
//!
//! ## Curve ends
//! A curve starts at its value nearest the reference (0) and extends both ways. The first pose
//! on either side that cannot be assembled ends the curve on that side: it is recorded as a
//! [`CurveEnd`] (the joint, travel and steer are in its [`PoseError`]) and the values beyond
//! it are not solved into the curve. The other curves of a grid are unaffected.

use crate::ride::{Ride, RideCharacteristic};
use crate::{Analyser, Characteristic, Position};
use hardpoint_kinematics::{Mode, PoseError, Side, TravelAt};
use std::fmt;

/// The default difference step of the gradients (mm of travel or rack).
///
/// ```
/// assert_eq!(hardpoint_characteristics::curves::DEFAULT_STEP, 0.002);
/// ```
pub const DEFAULT_STEP: f64 = 0.002;

/// The variable a curve runs along.
///
/// ```
/// use hardpoint_characteristics::curves::Variable;
/// assert_eq!(Variable::Travel.key(), "travel");
/// assert_eq!(Variable::Steer.other(), Variable::Travel);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variable {
    /// Wheel travel (mm, bump positive).
    Travel,
    /// Rack displacement (mm, positive towards the vehicle's right).
    Steer,
}

impl Variable {
    /// `"travel"` or `"steer"`.
    pub const fn key(self) -> &'static str {
        match self {
            Variable::Travel => "travel",
            Variable::Steer => "steer",
        }
    }

    /// The other variable.
    pub const fn other(self) -> Variable {
        match self {
            Variable::Travel => Variable::Steer,
            Variable::Steer => Variable::Travel,
        }
    }

    /// The value of this variable at a position.
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, curves::Variable};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let p = a.position(10.0, -5.0, Mode::Roll, TravelAt::Lca3)?;
    /// assert_eq!(Variable::Steer.of(&p), -5.0);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn of(self, p: &Position) -> f64 {
        match self {
            Variable::Travel => p.travel,
            Variable::Steer => p.steer,
        }
    }
}

impl fmt::Display for Variable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// A derived quantity of a pose: the roll and steer angles, track change and the gradients.
/// See the [module docs](self) for the definitions and signs.
///
/// ```
/// use hardpoint_characteristics::curves::Quantity;
/// let q: Quantity = "camber-gain".parse()?;
/// assert_eq!(q, Quantity::CamberGain);
/// assert_eq!(q.unit(), "deg/mm");
/// assert_eq!(Quantity::RollCamber.label(), "roll camber");
/// # Ok::<(), hardpoint_characteristics::curves::UnknownQuantity>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// Body roll angle φ (deg).
    RollAngle,
    /// Road-wheel steer angle δ from the reference toe (deg).
    SteerAngle,
    /// Track change (mm).
    TrackChange,
    /// d camber / d travel (deg/mm).
    CamberGain,
    /// d toe / d travel (deg/mm).
    BumpSteer,
    /// d camber / d φ (deg/deg), roll mode only.
    RollCamber,
    /// d roll-centre height / d travel (mm/mm).
    RollCentreMigration,
    /// d roll-centre lateral position / d travel (mm/mm).
    RollCentreLateralMigration,
    /// d half-track change / d travel (mm/mm).
    HalfTrackRate,
    /// d track change / d travel (mm/mm).
    TrackRate,
    /// d toe / d steer (deg/mm).
    ToePerRack,
    /// d δ / d steer (deg/mm).
    SteerAnglePerRack,
    /// d steer / d δ (mm/deg).
    SteeringRatio,
}

/// Error of parsing a [`Quantity`] key.
///
/// ```
/// use hardpoint_characteristics::curves::Quantity;
/// let e = "wobble".parse::<Quantity>().unwrap_err();
/// assert!(e.to_string().starts_with("unknown derived quantity `wobble`; known: roll_angle,"));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown derived quantity `{0}`; known: {known}", known = Quantity::ALL.map(|q| q.key()).join(", "))]
pub struct UnknownQuantity(pub String);

impl Quantity {
    /// Every derived quantity, in output order.
    pub const ALL: [Quantity; 13] = [
        Quantity::RollAngle,
        Quantity::SteerAngle,
        Quantity::TrackChange,
        Quantity::CamberGain,
        Quantity::BumpSteer,
        Quantity::RollCamber,
        Quantity::RollCentreMigration,
        Quantity::RollCentreLateralMigration,
        Quantity::HalfTrackRate,
        Quantity::TrackRate,
        Quantity::ToePerRack,
        Quantity::SteerAnglePerRack,
        Quantity::SteeringRatio,
    ];

    /// The gradients with respect to travel.
    pub const TRAVEL_GRADIENTS: [Quantity; 7] = [
        Quantity::CamberGain,
        Quantity::BumpSteer,
        Quantity::RollCamber,
        Quantity::RollCentreMigration,
        Quantity::RollCentreLateralMigration,
        Quantity::HalfTrackRate,
        Quantity::TrackRate,
    ];

    /// The gradients with respect to the rack displacement.
    pub const STEER_GRADIENTS: [Quantity; 3] = [
        Quantity::ToePerRack,
        Quantity::SteerAnglePerRack,
        Quantity::SteeringRatio,
    ];

    /// The stable key (`"camber_gain"`, …) used in CSV and JSON.
    pub const fn key(self) -> &'static str {
        use Quantity::*;
        match self {
            RollAngle => "roll_angle",
            SteerAngle => "steer_angle",
            TrackChange => "track_change",
            CamberGain => "camber_gain",
            BumpSteer => "bump_steer",
            RollCamber => "roll_camber",
            RollCentreMigration => "roll_centre_migration",
            RollCentreLateralMigration => "roll_centre_lateral_migration",
            HalfTrackRate => "half_track_rate",
            TrackRate => "track_rate",
            ToePerRack => "toe_per_rack",
            SteerAnglePerRack => "steer_angle_per_rack",
            SteeringRatio => "steering_ratio",
        }
    }

    /// A human label.
    pub const fn label(self) -> &'static str {
        use Quantity::*;
        match self {
            RollAngle => "body roll angle",
            SteerAngle => "road-wheel steer angle",
            TrackChange => "track change",
            CamberGain => "camber gain",
            BumpSteer => "bump steer (toe)",
            RollCamber => "roll camber",
            RollCentreMigration => "roll-centre height migration",
            RollCentreLateralMigration => "roll-centre lateral migration",
            HalfTrackRate => "half-track change rate",
            TrackRate => "track change rate",
            ToePerRack => "toe per mm of rack",
            SteerAnglePerRack => "steer angle per mm of rack",
            SteeringRatio => "steering ratio at the wheel",
        }
    }

    /// The unit.
    pub const fn unit(self) -> &'static str {
        use Quantity::*;
        match self {
            RollAngle | SteerAngle => "deg",
            TrackChange => "mm",
            CamberGain | BumpSteer | ToePerRack | SteerAnglePerRack => "deg/mm",
            RollCamber => "deg/deg",
            RollCentreMigration | RollCentreLateralMigration | HalfTrackRate | TrackRate => "mm/mm",
            SteeringRatio => "mm/deg",
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl std::str::FromStr for Quantity {
    type Err = UnknownQuantity;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase().replace('-', "_");
        let norm = norm.replace("center", "centre");
        Quantity::ALL
            .into_iter()
            .find(|q| q.key() == norm)
            .ok_or_else(|| UnknownQuantity(s.to_string()))
    }
}

/// The derived quantities of one pose (see the [module docs](self)). A gradient is `None`
/// where it is undefined (roll camber in bump mode, a roll centre at infinity), where it was
/// not asked for, or where the poses around this one do not assemble.
///
/// ```
/// use hardpoint_characteristics::curves::{Derived, Quantity, derive, Options};
/// use hardpoint_characteristics::Analyser;
/// use hardpoint_kinematics::{Mode, Suspension, TravelAt};
/// let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
/// let d: Derived = derive(&a, 20.0, 0.0, &Options::new(Mode::Roll, TravelAt::Lca3))?.1;
/// assert!(d.roll_angle > 0.0); // modelled wheel in bump: it is the outer wheel
/// assert_eq!(d.get(Quantity::CamberGain), d.camber_gain);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Derived {
    /// Body roll angle φ (deg): the ground plane's roll relative to the body.
    pub roll_angle: f64,
    /// Road-wheel steer angle δ from the reference toe (deg), positive turning right.
    pub steer_angle: f64,
    /// Track change (mm), positive wider.
    pub track_change: f64,
    /// Camber gain (deg/mm).
    pub camber_gain: Option<f64>,
    /// Bump steer (deg toe per mm).
    pub bump_steer: Option<f64>,
    /// Roll camber (deg camber per deg of body roll); `None` in bump mode.
    pub roll_camber: Option<f64>,
    /// Roll-centre height migration (mm/mm).
    pub roll_centre_migration: Option<f64>,
    /// Roll-centre lateral migration (mm/mm), positive towards the modelled wheel.
    pub roll_centre_lateral_migration: Option<f64>,
    /// Half-track change rate of the modelled wheel (mm/mm).
    pub half_track_rate: Option<f64>,
    /// Track change rate (mm/mm).
    pub track_rate: Option<f64>,
    /// Toe per mm of rack (deg/mm).
    pub toe_per_rack: Option<f64>,
    /// Road-wheel steer angle per mm of rack (deg/mm).
    pub steer_angle_per_rack: Option<f64>,
    /// Steering ratio at the wheel: mm of rack per degree of road-wheel angle.
    pub steering_ratio: Option<f64>,
}

impl Derived {
    /// The value of a quantity.
    #[inline]
    pub fn get(&self, q: Quantity) -> Option<f64> {
        use Quantity::*;
        match q {
            RollAngle => Some(self.roll_angle),
            SteerAngle => Some(self.steer_angle),
            TrackChange => Some(self.track_change),
            CamberGain => self.camber_gain,
            BumpSteer => self.bump_steer,
            RollCamber => self.roll_camber,
            RollCentreMigration => self.roll_centre_migration,
            RollCentreLateralMigration => self.roll_centre_lateral_migration,
            HalfTrackRate => self.half_track_rate,
            TrackRate => self.track_rate,
            ToePerRack => self.toe_per_rack,
            SteerAnglePerRack => self.steer_angle_per_rack,
            SteeringRatio => self.steering_ratio,
        }
    }

    /// `(quantity, value)` for every quantity, in [`Quantity::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = (Quantity, Option<f64>)> + '_ {
        Quantity::ALL.into_iter().map(|q| (q, self.get(q)))
    }
}

/// Anything a curve can plot or summarise: a characteristic or a derived quantity.
///
/// ```
/// use hardpoint_characteristics::curves::{Key, Quantity};
/// use hardpoint_characteristics::Characteristic;
/// assert_eq!("camber".parse::<Key>()?, Key::Characteristic(Characteristic::Camber));
/// assert_eq!("bump_steer".parse::<Key>()?, Key::Derived(Quantity::BumpSteer));
/// assert!("wobble".parse::<Key>().is_err());
/// # Ok::<(), String>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Key {
    /// One of the characteristics.
    Characteristic(Characteristic),
    /// One of the derived quantities.
    Derived(Quantity),
    /// One of the ride characteristics.
    Ride(RideCharacteristic),
}

impl Key {
    /// The key as typed and as in CSV/JSON.
    pub const fn key(self) -> &'static str {
        match self {
            Key::Characteristic(c) => c.key(),
            Key::Derived(q) => q.key(),
            Key::Ride(c) => c.key(),
        }
    }

    /// The unit.
    pub const fn unit(self) -> &'static str {
        match self {
            Key::Characteristic(c) => c.unit(),
            Key::Derived(q) => q.unit(),
            Key::Ride(c) => c.unit(),
        }
    }

    /// The human label (the anti-features are named for `axle`).
    pub const fn label(self, axle: hardpoint_kinematics::Axle) -> &'static str {
        match self {
            Key::Characteristic(c) => c.label(axle),
            Key::Derived(q) => q.label(),
            Key::Ride(c) => c.label(),
        }
    }

    /// The value at a sample.
    pub fn of(self, s: &Sample) -> Option<f64> {
        match self {
            Key::Characteristic(c) => s.position.characteristics.get(c),
            Key::Derived(q) => s.derived.get(q),
            Key::Ride(c) => s.ride.and_then(|r| r.get(c)),
        }
    }
}

impl std::str::FromStr for Key {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if let Ok(c) = s.parse::<Characteristic>() {
            return Ok(Key::Characteristic(c));
        }
        if let Ok(c) = s.parse::<RideCharacteristic>() {
            return Ok(Key::Ride(c));
        }
        s.parse::<Quantity>().map(Key::Derived).map_err(|_| {
            format!(
                "unknown characteristic or derived quantity `{s}`; known: {}, {}, {}",
                Characteristic::ALL.map(|c| c.key()).join(", "),
                Quantity::ALL.map(|q| q.key()).join(", "),
                RideCharacteristic::ALL.map(|c| c.key()).join(", ")
            )
        })
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// How the positions of a sweep are solved and which gradients are computed.
///
/// ```
/// use hardpoint_characteristics::curves::{Options, DEFAULT_STEP};
/// use hardpoint_kinematics::{Mode, TravelAt};
/// let o = Options::new(Mode::Roll, TravelAt::WheelCentre);
/// assert!(o.travel_gradients && o.steer_gradients);
/// assert_eq!(o.step, DEFAULT_STEP);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Roll or bump (see [`Analyser::position`]).
    pub mode: Mode,
    /// What travel measures.
    pub at: TravelAt,
    /// Compute the travel gradients (two extra positions per pose).
    pub travel_gradients: bool,
    /// Compute the steer gradients (two extra positions per pose).
    pub steer_gradients: bool,
    /// Difference step of the gradients (mm).
    pub step: f64,
}

impl Options {
    /// Every gradient with the default step.
    pub fn new(mode: Mode, at: TravelAt) -> Self {
        Options {
            mode,
            at,
            travel_gradients: true,
            steer_gradients: true,
            step: DEFAULT_STEP,
        }
    }
}

/// One pose of a curve: the position and its derived quantities.
///
/// ```
/// # use hardpoint_characteristics::{Analyser, curves::{Curve, Options}};
/// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
/// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
/// let c = Curve::travel(&a, &[-30.0, 0.0, 30.0], 0.0, &Options::new(Mode::Roll, TravelAt::Lca3));
/// let up = &c.samples[2];
/// assert_eq!(up.position.travel, 30.0);
/// assert!(up.derived.roll_angle > 0.0 && up.derived.camber_gain.unwrap() > 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The solved position with every characteristic.
    pub position: Position,
    /// Roll and steer angle, track change and the gradients.
    pub derived: Derived,
    /// The ride characteristics, with a ride model (`None` also where the linkage cannot be
    /// placed: [`crate::Analyser::ride`] says why).
    pub ride: Option<Ride>,
}

/// Where a curve stops: the first pose on one side of the curve that cannot be assembled.
///
/// ```
/// use hardpoint_characteristics::curves::{CurveEnd, Variable};
/// use hardpoint_kinematics::{Joint, PoseError};
/// let e = CurveEnd {
///     along: Variable::Travel,
///     at: 60.0,
///     last: Some(57.0),
///     error: PoseError::Unreachable { joint: Joint::Uca3, travel: 60.0, steer: 0.0 },
/// };
/// let s = e.to_string();
/// assert!(s.starts_with("the curve ends at travel 57 mm: UCA3 cannot be assembled at travel 60 mm"), "{s}");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveEnd {
    /// The variable of the curve.
    pub along: Variable,
    /// The value of the curve's variable that failed.
    pub at: f64,
    /// The last value solved on that side; `None` when the curve has no pose at all.
    pub last: Option<f64>,
    /// Why (names the joint, the travel and the steer).
    pub error: PoseError,
}

impl fmt::Display for CurveEnd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.last {
            Some(l) => write!(
                f,
                "the curve ends at {} {} mm: {}",
                self.along,
                l + 0.0,
                self.error
            ),
            None => write!(f, "no pose of the curve assembles: {}", self.error),
        }
    }
}

/// Characteristics and derived quantities along one variable at a fixed value of the other.
///
/// ```
/// # use hardpoint_characteristics::{Analyser, curves::{Curve, Options, Variable}};
/// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
/// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
/// let c = Curve::travel(&a, &[-10.0, 0.0, 10.0], 5.0, &Options::new(Mode::Roll, TravelAt::Lca3));
/// assert_eq!((c.along, c.fixed), (Variable::Travel, 5.0));
/// assert_eq!(c.xs().collect::<Vec<_>>(), [-10.0, 0.0, 10.0]);
/// assert_eq!(c.reference().unwrap().position.travel, 0.0);
/// assert!(c.ends.is_empty());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// The variable the curve runs along.
    pub along: Variable,
    /// The value of the other variable (the steer of a travel curve, the travel of a steer
    /// curve).
    pub fixed: f64,
    /// The solved poses, contiguous, in the order of the requested values.
    pub samples: Vec<Sample>,
    /// Where the curve stopped short of the requested range (at most one per side).
    pub ends: Vec<CurveEnd>,
}

impl Curve {
    /// The curve over `travels` at the rack displacement `steer`, solved with
    /// [`Analyser::sweep`].
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, curves::{Curve, Options}};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let o = Options::new(Mode::Roll, TravelAt::Lca3);
    /// // The lower arm of VulpesR cannot lift its ball joint 400 mm: the curve ends.
    /// let c = Curve::travel(&a, &[-30.0, 0.0, 30.0, 400.0, 450.0], 0.0, &o);
    /// assert_eq!(c.samples.len(), 3);
    /// assert_eq!(c.ends.len(), 1);
    /// assert_eq!(c.ends[0].at, 400.0);
    /// assert!(c.ends[0].to_string().contains("LCA3 cannot be assembled at travel 400 mm"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn travel(analyser: &Analyser, travels: &[f64], steer: f64, opts: &Options) -> Curve {
        let results = analyser.sweep(travels, steer, opts.mode, opts.at);
        Curve::from_results(analyser, Variable::Travel, steer, travels, results, opts)
    }

    /// The curve over `steers` (rack displacements) at the fixed `travel`, solved with
    /// [`Analyser::position`].
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, curves::{Curve, Options}};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let o = Options::new(Mode::Roll, TravelAt::Lca3);
    /// let c = Curve::steer(&a, &[-10.0, 0.0, 10.0], 0.0, &o);
    /// let ratio = c.reference().unwrap().derived.steering_ratio.unwrap();
    /// assert!(ratio.abs() > 1.0); // mm of rack per degree of wheel angle
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn steer(analyser: &Analyser, steers: &[f64], travel: f64, opts: &Options) -> Curve {
        let results = steers
            .iter()
            .map(|&s| analyser.position(travel, s, opts.mode, opts.at))
            .collect();
        Curve::from_results(analyser, Variable::Steer, travel, steers, results, opts)
    }

    fn from_results(
        analyser: &Analyser,
        along: Variable,
        fixed: f64,
        values: &[f64],
        results: Vec<Result<Position, PoseError>>,
        opts: &Options,
    ) -> Curve {
        let mut ends = Vec::new();
        let (lo, hi) = contiguous(values, &results, along, &mut ends);
        let basis = Basis::new(analyser);
        let positions: Vec<Position> = results
            .into_iter()
            .enumerate()
            .filter(|(i, _)| (lo..hi).contains(i))
            .filter_map(|(_, r)| r.ok())
            .collect();
        // Along travel, the positions the differences need are whole sweeps: one over
        // every travel ± h, and one each at steer ± h.
        let n = positions.len();
        let (mut by_travel, mut by_steer): (Vec<Option<Pm>>, Vec<Option<Pm>>) =
            (vec![None; n], vec![None; n]);
        if along == Variable::Travel && n > 0 {
            let (h, mode, at) = (opts.step, opts.mode, opts.at);
            let xs: Vec<f64> = positions.iter().map(|p| p.travel).collect();
            if opts.travel_gradients {
                let around: Vec<f64> = xs.iter().flat_map(|&t| [t - h, t + h]).collect();
                let r = analyser.sweep(&around, fixed, mode, at);
                by_travel = r.chunks(2).map(|c| Some((c[0], c[1]))).collect();
            }
            if opts.steer_gradients {
                let minus = analyser.sweep(&xs, fixed - h, mode, at);
                let plus = analyser.sweep(&xs, fixed + h, mode, at);
                by_steer = minus.into_iter().zip(plus).map(Some).collect();
            }
        }
        let samples = positions
            .into_iter()
            .zip(by_travel.into_iter().zip(by_steer))
            .map(|(position, (t, s))| Sample {
                derived: basis.derive_with(analyser, &position, opts, t, s),
                ride: analyser
                    .ride(&position)
                    .and_then(Result::ok)
                    .map(|r| r.ride),
                position,
            })
            .collect();
        Curve {
            along,
            fixed,
            samples,
            ends,
        }
    }

    /// The value of the curve's variable at each sample.
    pub fn xs(&self) -> impl Iterator<Item = f64> + '_ {
        self.samples.iter().map(|s| self.along.of(&s.position))
    }

    /// `(x, value)` of a characteristic or derived quantity along the curve; samples where it
    /// is undefined are left out.
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, Characteristic, curves::{Curve, Key, Options}};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let c = Curve::travel(&a, &[-30.0, 0.0, 30.0], 0.0, &Options::new(Mode::Roll, TravelAt::Lca3));
    /// let camber = c.series(Key::Characteristic(Characteristic::Camber));
    /// assert_eq!(camber[2].0, 30.0);
    /// assert!((camber[2].1 - -0.9786).abs() < 1e-4);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn series(&self, key: Key) -> Vec<(f64, f64)> {
        self.samples
            .iter()
            .filter_map(|s| key.of(s).map(|v| (self.along.of(&s.position), v)))
            .collect()
    }

    /// The sample nearest the reference (the curve's variable nearest 0).
    pub fn reference(&self) -> Option<&Sample> {
        self.samples.iter().min_by(|a, b| {
            let (x, y) = (self.along.of(&a.position), self.along.of(&b.position));
            x.abs().total_cmp(&y.abs())
        })
    }
}

/// The index range `lo..hi` of the contiguous run of solved poses that contains the value
/// nearest 0, recording the failures that bound it.
fn contiguous(
    values: &[f64],
    results: &[Result<Position, PoseError>],
    along: Variable,
    ends: &mut Vec<CurveEnd>,
) -> (usize, usize) {
    let Some(anchor) =
        (0..values.len()).min_by(|&a, &b| values[a].abs().total_cmp(&values[b].abs()))
    else {
        return (0, 0);
    };
    if let Err(e) = &results[anchor] {
        ends.push(CurveEnd {
            along,
            at: values[anchor],
            last: None,
            error: *e,
        });
        return (anchor, anchor);
    }
    let mut lo = anchor;
    while lo > 0 {
        match &results[lo - 1] {
            Ok(_) => lo -= 1,
            Err(e) => {
                ends.push(CurveEnd {
                    along,
                    at: values[lo - 1],
                    last: Some(values[lo]),
                    error: *e,
                });
                break;
            }
        }
    }
    let mut hi = anchor + 1;
    while hi < values.len() {
        match &results[hi] {
            Ok(_) => hi += 1,
            Err(e) => {
                ends.push(CurveEnd {
                    along,
                    at: values[hi],
                    last: Some(values[hi - 1]),
                    error: *e,
                });
                break;
            }
        }
    }
    (lo, hi)
}

/// What the derived quantities need of the reference: computed once per curve.
#[derive(Clone, Copy, Debug)]
struct Basis {
    toe0: f64,
    cp0_y: f64,
    /// +1 on a left corner, −1 on a right one (δ from toe).
    steer_sign: f64,
}

impl Basis {
    fn new(analyser: &Analyser) -> Self {
        let r = analyser.corner().reference_pose();
        let toe0 = analyser.characteristics(Mode::Bump, &r, &r).toe;
        Basis {
            toe0,
            cp0_y: r.cp.y,
            steer_sign: match analyser.corner().side() {
                Side::Left => 1.0,
                Side::Right => -1.0,
            },
        }
    }

    fn roll_angle(&self, p: &Position, mode: Mode) -> f64 {
        match mode {
            Mode::Bump => 0.0,
            Mode::Roll => hardpoint_kinematics::roll_angle(&p.pose.cp, &p.other.cp),
        }
    }

    fn steer_angle(&self, p: &Position) -> f64 {
        self.steer_sign * (p.characteristics.toe - self.toe0)
    }

    fn track_change(&self, p: &Position) -> f64 {
        (p.pose.cp.y - self.cp0_y) + (p.other.cp.y - self.cp0_y)
    }

    fn derive(&self, analyser: &Analyser, p: &Position, opts: &Options) -> Derived {
        self.derive_with(analyser, p, opts, None, None)
    }

    /// The derived quantities of `p`, with the positions at travel ± h and steer ± h where
    /// they are already solved.
    fn derive_with(
        &self,
        analyser: &Analyser,
        p: &Position,
        opts: &Options,
        by_travel: Option<Pm>,
        by_steer: Option<Pm>,
    ) -> Derived {
        let mut d = Derived {
            roll_angle: self.roll_angle(p, opts.mode),
            steer_angle: self.steer_angle(p),
            track_change: self.track_change(p),
            ..Derived::default()
        };
        let h = opts.step;
        if opts.travel_gradients {
            let st = Stencil::new(
                p,
                h,
                |t| analyser.position(t, p.steer, opts.mode, opts.at),
                p.travel,
                by_travel,
            );
            let ch =
                |f: fn(&crate::Characteristics) -> Option<f64>| st.d(|q| f(&q.characteristics));
            d.camber_gain = ch(|c| Some(c.camber));
            d.bump_steer = ch(|c| Some(c.toe));
            d.roll_centre_migration = ch(|c| c.roll_centre_height);
            d.roll_centre_lateral_migration = ch(|c| c.roll_centre_lateral);
            d.half_track_rate = ch(|c| Some(c.half_track_change));
            d.track_rate = st.d(|q| Some(self.track_change(q)));
            if opts.mode == Mode::Roll {
                let roll_rate = st.d(|q| Some(self.roll_angle(q, Mode::Roll)));
                d.roll_camber = match (d.camber_gain, roll_rate) {
                    (Some(g), Some(r)) if r.abs() > 1e-12 => Some(g / r),
                    _ => None,
                };
            }
        }
        if opts.steer_gradients {
            let st = Stencil::new(
                p,
                h,
                |s| analyser.position(p.travel, s, opts.mode, opts.at),
                p.steer,
                by_steer,
            );
            d.toe_per_rack = st.d(|q| Some(q.characteristics.toe));
            d.steer_angle_per_rack = st.d(|q| Some(self.steer_angle(q)));
            d.steering_ratio = match d.steer_angle_per_rack {
                Some(r) if r.abs() > 1e-12 => Some(1.0 / r),
                _ => None,
            };
        }
        d
    }
}

/// The positions at `x − h` and `x + h`.
type Pm = (Result<Position, PoseError>, Result<Position, PoseError>);

/// The positions around a pose that a difference needs.
enum Stencil<'a> {
    /// f(x − h), f(x + h).
    Central(Position, Position, f64),
    /// f(x), f(x + sh), f(x + 2sh) with `sh = ±h` (one side does not assemble).
    OneSided(&'a Position, Position, Position, f64),
    /// Neither side assembles.
    None,
}

impl<'a> Stencil<'a> {
    fn new(
        centre: &'a Position,
        h: f64,
        solve: impl Fn(f64) -> Result<Position, PoseError>,
        x: f64,
        solved: Option<Pm>,
    ) -> Self {
        let (minus, plus) = solved.unwrap_or_else(|| (solve(x - h), solve(x + h)));
        match (minus, plus) {
            (Ok(m), Ok(p)) => Stencil::Central(m, p, h),
            (Ok(m), Err(_)) => match solve(x - 2.0 * h) {
                Ok(m2) => Stencil::OneSided(centre, m, m2, -h),
                Err(_) => Stencil::None,
            },
            (Err(_), Ok(p)) => match solve(x + 2.0 * h) {
                Ok(p2) => Stencil::OneSided(centre, p, p2, h),
                Err(_) => Stencil::None,
            },
            (Err(_), Err(_)) => Stencil::None,
        }
    }

    /// The derivative of `f` at the centre.
    fn d(&self, f: impl Fn(&Position) -> Option<f64>) -> Option<f64> {
        match self {
            Stencil::Central(m, p, h) => Some((f(p)? - f(m)?) / (2.0 * h)),
            Stencil::OneSided(c, p1, p2, sh) => {
                Some((-3.0 * f(c)? + 4.0 * f(p1)? - f(p2)?) / (2.0 * sh))
            }
            Stencil::None => None,
        }
    }
}

/// The derived quantities of the pose at `travel` and `steer`, with the position itself.
///
/// ```
/// use hardpoint_characteristics::curves::{derive, Options};
/// use hardpoint_characteristics::Analyser;
/// use hardpoint_kinematics::{Mode, Suspension, TravelAt};
/// let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
/// let (p, d) = derive(&a, 0.0, 0.0, &Options::new(Mode::Roll, TravelAt::Lca3))?;
/// assert_eq!(d.roll_angle, 0.0);
/// let gain = d.camber_gain.unwrap();
/// let h = hardpoint_characteristics::curves::DEFAULT_STEP;
/// let up = a.position(h, 0.0, Mode::Roll, TravelAt::Lca3)?.characteristics.camber;
/// let down = a.position(-h, 0.0, Mode::Roll, TravelAt::Lca3)?.characteristics.camber;
/// assert_eq!(gain, (up - down) / (2.0 * h));
/// # let _ = p;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn derive(
    analyser: &Analyser,
    travel: f64,
    steer: f64,
    opts: &Options,
) -> Result<(Position, Derived), PoseError> {
    let p = analyser.position(travel, steer, opts.mode, opts.at)?;
    let d = Basis::new(analyser).derive(analyser, &p, opts);
    Ok((p, d))
}

/// What to sweep: the travel and steer values and how to solve them.
///
/// With more than one travel value the sweep is one travel curve per steer value (a single
/// curve for one steer value, the full grid for several); with one travel value and several
/// steer values it is a steering sweep at that travel.
///
/// ```
/// use hardpoint_characteristics::curves::{SweepSpec, Variable};
/// use hardpoint_kinematics::{Mode, TravelAt};
/// let s = SweepSpec::new(vec![10.0], vec![-5.0, 0.0, 5.0], Mode::Roll, TravelAt::Lca3);
/// assert_eq!(s.along(), Variable::Steer);
/// assert_eq!(s.curve_count(), 1);
/// assert_eq!(s.pose_count(), 3);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSpec {
    /// Travel values (mm).
    pub travels: Vec<f64>,
    /// Rack displacements (mm).
    pub steers: Vec<f64>,
    /// Mode, travel reference and gradients.
    pub options: Options,
}

impl SweepSpec {
    /// A sweep with every gradient (see [`Options::new`]).
    pub fn new(travels: Vec<f64>, steers: Vec<f64>, mode: Mode, at: TravelAt) -> Self {
        SweepSpec {
            travels,
            steers,
            options: Options::new(mode, at),
        }
    }

    /// The variable the curves run along.
    pub fn along(&self) -> Variable {
        if self.travels.len() == 1 && self.steers.len() > 1 {
            Variable::Steer
        } else {
            Variable::Travel
        }
    }

    /// The number of curves.
    pub fn curve_count(&self) -> usize {
        match self.along() {
            Variable::Travel => self.steers.len(),
            Variable::Steer => self.travels.len(),
        }
    }

    /// The number of requested poses.
    pub fn pose_count(&self) -> usize {
        self.travels.len() * self.steers.len()
    }

    /// Solves curve `i` (`0..curve_count()`); curves are independent, so they can be solved
    /// on several threads and put together with [`Grid::from_curves`].
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn curve(&self, analyser: &Analyser, i: usize) -> Curve {
        match self.along() {
            Variable::Travel => {
                Curve::travel(analyser, &self.travels, self.steers[i], &self.options)
            }
            Variable::Steer => Curve::steer(analyser, &self.steers, self.travels[i], &self.options),
        }
    }

    /// Solves every curve.
    pub fn solve(&self, analyser: &Analyser) -> Grid {
        self.solve_with_progress(analyser, |_, _| {})
    }

    /// Solves every curve, calling `progress(poses done, poses requested)` after each.
    pub fn solve_with_progress(
        &self,
        analyser: &Analyser,
        mut progress: impl FnMut(usize, usize),
    ) -> Grid {
        let per_curve = match self.along() {
            Variable::Travel => self.travels.len(),
            Variable::Steer => self.steers.len(),
        };
        let total = self.pose_count();
        let curves = (0..self.curve_count())
            .map(|i| {
                let c = self.curve(analyser, i);
                progress((i + 1) * per_curve, total);
                c
            })
            .collect();
        Grid::from_curves(analyser, self.clone(), curves)
    }
}

/// The solved sweep: its curves (one per steer value for travel curves).
///
/// ```
/// # use hardpoint_characteristics::{Analyser, curves::SweepSpec};
/// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
/// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
/// let grid = SweepSpec::new(vec![-15.0, 0.0, 15.0], vec![-5.0, 0.0, 5.0], Mode::Roll, TravelAt::Lca3)
///     .solve(&a);
/// assert_eq!((grid.curves.len(), grid.solved()), (3, 9));
/// assert_eq!(grid.ends().count(), 0);
/// let r = grid.reference().unwrap();
/// assert_eq!((r.position.travel, r.position.steer), (0.0, 0.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// What was swept.
    pub spec: SweepSpec,
    /// The curves, in the order of [`SweepSpec::curve`].
    pub curves: Vec<Curve>,
    /// `+1` when a positive rack displacement turns the modelled wheel toe-in (into a turn
    /// away from its side, as the outer wheel steers), `−1` when a negative one does: the
    /// sign of `d toe / d steer` at the reference.
    pub into_turn_steer_sign: f64,
}

/// A value of a grid and the sample it is at ([`Grid::extremes`]).
pub type Extreme<'a> = (f64, &'a Sample);

/// The largest camber of the modelled wheel at one pose of a grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CamberPeak {
    /// Camber (deg, ground frame).
    pub camber: f64,
    /// The travel of that pose (mm).
    pub travel: f64,
    /// The rack displacement of that pose (mm).
    pub steer: f64,
}

/// The largest camber of the outer wheel over a roll grid ([`Grid::outer_wheel_camber`]).
///
/// ```
/// use hardpoint_characteristics::curves::{CamberPeak, OuterWheelCamber};
/// let o = OuterWheelCamber {
///     max: CamberPeak { camber: 0.3, travel: 30.0, steer: 0.0 },
///     poses: 12,
///     countersteer: None,
/// };
/// assert!(o.is_positive()); // flagged: the outer wheel leans out at full bump
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OuterWheelCamber {
    /// The largest camber of the outer wheel: travel ≥ 0, steered into the turn (or steer 0).
    pub max: CamberPeak,
    /// How many poses were checked.
    pub poses: usize,
    /// The largest camber in bump with the wheel steered out of the turn (countersteer), for
    /// information; `None` when the grid has no such pose.
    pub countersteer: Option<CamberPeak>,
}

impl OuterWheelCamber {
    /// Whether the outer wheel gains positive camber somewhere (`max.camber > 0`).
    pub fn is_positive(&self) -> bool {
        self.max.camber > 0.0
    }
}

impl Grid {
    /// Puts solved curves together (see [`SweepSpec::curve`]).
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, curves::{Grid, SweepSpec}};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let spec = SweepSpec::new(vec![-10.0, 0.0, 10.0], vec![-5.0, 5.0], Mode::Roll, TravelAt::Lca3);
    /// let curves = std::thread::scope(|s| {
    ///     let h: Vec<_> = (0..spec.curve_count())
    ///         .map(|i| { let (spec, a) = (&spec, &a); s.spawn(move || spec.curve(a, i)) })
    ///         .collect();
    ///     h.into_iter().map(|h| h.join().unwrap()).collect()
    /// });
    /// let grid = Grid::from_curves(&a, spec.clone(), curves);
    /// assert_eq!(grid, spec.solve(&a));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_curves(analyser: &Analyser, spec: SweepSpec, curves: Vec<Curve>) -> Grid {
        let o = Options {
            travel_gradients: false,
            ..spec.options
        };
        let sign = derive(analyser, 0.0, 0.0, &o)
            .ok()
            .and_then(|(_, d)| d.toe_per_rack)
            .map_or(1.0, |r| if r < 0.0 { -1.0 } else { 1.0 });
        Grid {
            spec,
            curves,
            into_turn_steer_sign: sign,
        }
    }

    /// Every solved sample, curve by curve.
    pub fn samples(&self) -> impl Iterator<Item = &Sample> + '_ {
        self.curves.iter().flat_map(|c| c.samples.iter())
    }

    /// The number of solved poses.
    pub fn solved(&self) -> usize {
        self.curves.iter().map(|c| c.samples.len()).sum()
    }

    /// Every place a curve stopped short.
    pub fn ends(&self) -> impl Iterator<Item = &CurveEnd> + '_ {
        self.curves.iter().flat_map(|c| c.ends.iter())
    }

    /// The sample nearest the reference (travel and steer nearest 0).
    pub fn reference(&self) -> Option<&Sample> {
        self.samples().min_by(|a, b| {
            let r = |s: &Sample| s.position.travel.hypot(s.position.steer);
            r(a).total_cmp(&r(b))
        })
    }

    /// The smallest and largest value of `key` over the grid, with their samples.
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, Characteristic, curves::{Key, SweepSpec}};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let grid = SweepSpec::new(vec![-30.0, 0.0, 30.0], vec![0.0], Mode::Roll, TravelAt::Lca3).solve(&a);
    /// let ((lo, at_lo), (hi, _)) = grid.extremes(Key::Characteristic(Characteristic::Camber)).unwrap();
    /// assert!(lo < hi);
    /// assert_eq!(at_lo.position.travel, -30.0);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn extremes(&self, key: Key) -> Option<(Extreme<'_>, Extreme<'_>)> {
        let mut it = self.samples().filter_map(|s| key.of(s).map(|v| (v, s)));
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), x| {
            (
                if x.0 < lo.0 { x } else { lo },
                if x.0 > hi.0 { x } else { hi },
            )
        }))
    }

    /// In [`Mode::Roll`], the largest camber of the **outer wheel** (see the
    /// [module docs](self)): the modelled wheel at every solved pose with `travel ≥ 0` whose
    /// steer is 0 or turns the wheel into the turn (`steer · into_turn_steer_sign ≥ 0`).
    /// `None` in bump mode or when no such pose was solved.
    ///
    /// ```
    /// # use hardpoint_characteristics::{Analyser, curves::SweepSpec};
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let spec = SweepSpec::new(vec![-30.0, 0.0, 30.0], vec![-20.0, 0.0, 20.0], Mode::Roll, TravelAt::Lca3);
    /// let grid = spec.solve(&a);
    /// // On VulpesR a negative rack displacement turns the left wheel toe-in.
    /// assert_eq!(grid.into_turn_steer_sign, -1.0);
    /// let outer = grid.outer_wheel_camber().unwrap();
    /// assert_eq!(outer.poses, 4); // travel 0 and 30 at steer −20 and 0
    /// assert!(outer.max.camber < 0.0 && !outer.is_positive());
    /// assert_eq!((outer.max.travel, outer.max.steer), (30.0, 0.0));
    /// // Steered out of the turn by 20 mm of rack the wheel would lean out.
    /// assert!(outer.countersteer.unwrap().camber > 0.0);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn outer_wheel_camber(&self) -> Option<OuterWheelCamber> {
        if self.spec.options.mode != Mode::Roll {
            return None;
        }
        let peak = |s: &Sample| CamberPeak {
            camber: s.position.characteristics.camber,
            travel: s.position.travel,
            steer: s.position.steer,
        };
        let higher = |best: Option<CamberPeak>, p: CamberPeak| match best {
            Some(b) if b.camber >= p.camber => Some(b),
            _ => Some(p),
        };
        let (mut max, mut counter, mut poses) = (None, None, 0);
        for s in self.samples().filter(|s| s.position.travel >= 0.0) {
            if s.position.steer * self.into_turn_steer_sign >= 0.0 {
                poses += 1;
                max = higher(max, peak(s));
            } else {
                counter = higher(counter, peak(s));
            }
        }
        max.map(|max| OuterWheelCamber {
            max,
            poses,
            countersteer: counter,
        })
    }
}
