//! Solving positions of the axle and computing their characteristics.

use crate::compute::{Characteristics, Context};
use hardpoint_kinematics::{
    Axle, Corner, GeometryError, Mode, Pose, PoseError, Suspension, TravelAt, Vehicle,
};

/// The constant parameters of an analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Axle of the corner (names and signs of the anti-features and wheelbase change).
    pub axle: Axle,
    /// Vehicle parameters (anti-features).
    pub vehicle: Vehicle,
}

/// One solved position of the axle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Position {
    /// Requested travel (mm, bump positive).
    pub travel: f64,
    /// Requested rack displacement (mm, positive towards the vehicle's right).
    pub steer: f64,
    /// The modelled corner's pose (corner frame).
    pub pose: Pose,
    /// The opposite corner's pose, in its own corner frame (mirror it for vehicle coordinates).
    pub other: Pose,
    /// The characteristics of the modelled corner.
    pub characteristics: Characteristics,
}

/// A corner ready for analysis: the solver plus the vehicle parameters.
///
/// ```
/// use hardpoint_characteristics::Analyzer;
/// use hardpoint_kinematics::{Suspension, TravelAt};
/// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let [down, reference, up] = Analyzer::new(&susp)?.roll3(30.0, TravelAt::Lca3)?;
/// assert!((reference.caster - 5.8726).abs() < 1e-4);
/// assert!(down.camber < reference.camber && reference.camber < up.camber);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analyzer {
    corner: Corner,
    params: Params,
    context: Context,
}

impl Analyzer {
    /// Prepares the analysis of a suspension file's corner.
    pub fn new(susp: &Suspension) -> Result<Self, GeometryError> {
        Ok(Analyzer::from_corner(
            susp.corner()?,
            Params {
                axle: susp.axle,
                vehicle: susp.vehicle,
            },
        ))
    }

    /// Prepares the analysis of a corner that is already built.
    #[inline]
    pub fn from_corner(corner: Corner, params: Params) -> Self {
        let context = Context::new(&corner, params.axle, &params.vehicle);
        Analyzer {
            corner,
            params,
            context,
        }
    }

    /// The pose solver.
    pub fn corner(&self) -> &Corner {
        &self.corner
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The characteristics context of the corner.
    pub fn context(&self) -> &Context {
        &self.context
    }

    /// Solves both wheels of the axle at `travel` and `steer` and computes the
    /// characteristics of the modelled one.
    ///
    /// In [`Mode::Roll`] the opposite wheel is at `−travel`, in [`Mode::Bump`] at `travel`;
    /// both tie rods move with the one rack.
    pub fn position(
        &self,
        travel: f64,
        steer: f64,
        mode: Mode,
        at: TravelAt,
    ) -> Result<Position, PoseError> {
        let pose = self.corner.solve(travel, steer, at)?;
        let other_travel = match mode {
            Mode::Roll => -travel,
            Mode::Bump => travel,
        };
        let other = if other_travel == travel && steer == 0.0 {
            pose
        } else {
            // The same rack displacement is the opposite one in the mirrored corner's frame.
            let rack = -self.corner.rack_outboard(steer);
            self.corner
                .solve_rack(other_travel, rack, at)
                .map_err(|e| opposite_error(e, other_travel, steer))?
        };
        Ok(Position {
            travel,
            steer,
            pose,
            other,
            characteristics: self.characteristics(&pose, &other, mode),
        })
    }

    /// Solves a sweep over `travels` at one `steer`, solving every distinct pose once: in
    /// roll with the rack centred, the opposite wheel of travel `t` is the pose at `−t`, which
    /// a symmetric sweep already has.
    ///
    /// Each entry is the position or the error of that travel; the caller decides whether a
    /// curve ends at the first error.
    ///
    /// ```
    /// # use hardpoint_characteristics::Analyzer;
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyzer::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let travels: Vec<f64> = (-30..=30).map(f64::from).collect();
    /// let sweep = a.sweep(&travels, 0.0, Mode::Roll, TravelAt::Lca3);
    /// let single = a.position(12.0, 0.0, Mode::Roll, TravelAt::Lca3)?;
    /// assert_eq!(sweep[42].as_ref().unwrap().characteristics, single.characteristics);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn sweep(
        &self,
        travels: &[f64],
        steer: f64,
        mode: Mode,
        at: TravelAt,
    ) -> Vec<Result<Position, PoseError>> {
        let c = &self.context;
        let solved: Vec<Result<crate::PoseData, PoseError>> = travels
            .iter()
            .map(|&t| self.corner.solve(t, steer, at).map(|p| c.prepare(&p)))
            .collect();
        let rack_other = -self.corner.rack_outboard(steer);
        travels
            .iter()
            .zip(&solved)
            .map(|(&travel, this)| {
                let this = this.as_ref().map_err(|e| *e)?;
                let other_travel = match mode {
                    Mode::Roll => -travel,
                    Mode::Bump => travel,
                };
                let reuse = if steer == 0.0 {
                    travels
                        .iter()
                        .position(|&t| t == other_travel)
                        .and_then(|j| solved[j].as_ref().ok())
                        .copied()
                } else {
                    None
                };
                let other = match reuse {
                    Some(o) => o,
                    None => c.prepare(
                        &self
                            .corner
                            .solve_rack(other_travel, rack_other, at)
                            .map_err(|e| opposite_error(e, other_travel, steer))?,
                    ),
                };
                Ok(Position {
                    travel,
                    steer,
                    pose: this.pose,
                    other: other.pose,
                    characteristics: c.characteristics(mode, this, &other),
                })
            })
            .collect()
    }

    /// The characteristics of `pose` with the opposite wheel at `other` (its own frame).
    pub fn characteristics(&self, pose: &Pose, other: &Pose, mode: Mode) -> Characteristics {
        let c = &self.context;
        c.characteristics(mode, &c.prepare(pose), &c.prepare(other))
    }

    /// The optimiser's three positions in roll: down (−travel), reference and up (+travel),
    /// rack centred. Each wheel's opposite is the other end of the stroke, so only two poses
    /// are solved.
    #[inline]
    pub fn roll3(&self, travel: f64, at: TravelAt) -> Result<[Characteristics; 3], PoseError> {
        self.context.roll3(&self.corner, travel, at)
    }
}

/// An error of the opposite wheel, reported as such, with its travel and the user's steer.
fn opposite_error(e: PoseError, travel: f64, steer: f64) -> PoseError {
    match e {
        PoseError::Unreachable { joint, .. } => PoseError::OppositeWheel {
            joint,
            travel,
            steer,
        },
        other => other,
    }
}
