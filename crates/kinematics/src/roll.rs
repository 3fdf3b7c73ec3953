//! Body roll of an axle in roll mode: the angle of the ground line through both contact
//! patches, and the roll-mode pose at a given roll angle.
//!
//! In roll mode ([`crate::Mode::Roll`]) the opposite wheel of the axle is this corner's mirror
//! image at the opposite travel with the rack mirrored. The body roll angle is the angle of the
//! line through the two contact patches to the body's lateral axis (thesis §2.2.4; Milliken,
//! *Race Car Vehicle Dynamics*, ch. 17: the ground line the roll centre is measured from).

use crate::Point;
use crate::solver::{Corner, Pose, PoseError, TravelAt};

/// How close (deg) [`Corner::solve_roll`] brings the body roll angle to the one asked for.
pub const ROLL_TOL: f64 = 1e-10;

/// Secant steps [`Corner::solve_roll`] takes at most.
const MAX_STEPS: usize = 50;

/// The body roll angle (deg) of the ground line through this wheel's contact patch `cp` and
/// the opposite wheel's `other_cp`, each in its own corner frame (x forward, y outboard,
/// z up): `atan2(cp.z − other.z, cp.y + other.y)`. Positive when this wheel is higher
/// relative to the body than the opposite one, i.e. the body rolls towards this wheel (it is
/// the outer wheel of the turn).
///
/// ```
/// # use hardpoint_kinematics::{Point, roll::roll_angle};
/// let this = Point::new(0.0, 600.0, 10.0);
/// let other = Point::new(0.0, 600.0, -10.0);
/// assert!((roll_angle(&this, &other) - (20.0f64 / 1200.0).atan().to_degrees()).abs() < 1e-12);
/// ```
pub fn roll_angle(cp: &Point, other_cp: &Point) -> f64 {
    (cp.z - other_cp.z).atan2(cp.y + other_cp.y).to_degrees()
}

/// A roll-mode pose of an axle: this wheel and the opposite one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollPose {
    /// This wheel's travel (mm, measured as the request's [`TravelAt`]); the opposite wheel
    /// is at the negated travel.
    pub travel: f64,
    /// This wheel.
    pub pose: Pose,
    /// The opposite wheel, in its own (mirrored) corner frame.
    pub other: Pose,
}

impl Corner {
    /// The roll-mode pose at travel `travel` with the rack at `steer` (mm, positive towards
    /// the vehicle's right): this wheel at `travel`, the opposite wheel (this corner's mirror
    /// image) at `−travel` with the mirrored rack.
    pub fn solve_roll_pair(
        &self,
        travel: f64,
        steer: f64,
        at: TravelAt,
    ) -> Result<RollPose, PoseError> {
        let rack = self.rack_outboard(steer);
        let pose = self.solve_rack(travel, rack, at)?;
        let other = self.solve_rack(-travel, -rack, at).map_err(|e| match e {
            PoseError::Unreachable { joint, travel, .. } => PoseError::OppositeWheel {
                joint,
                travel,
                steer,
            },
            e => e.with_steer(steer),
        })?;
        Ok(RollPose {
            travel,
            pose,
            other,
        })
    }

    /// The roll-mode pose (see [`Corner::solve_roll_pair`]) whose body roll angle
    /// ([`roll_angle`]) is `roll` (deg, positive = body rolled towards this wheel) with the rack
    /// at `steer`: a secant iteration on this wheel's travel over the exact solver, to
    /// [`ROLL_TOL`]. Under a rack displacement the roll angle at travel 0 is not exactly 0
    /// (the two contact patches move differently), so `roll = 0` may need a small travel.
    ///
    /// An error names the wheel that cannot be assembled on the way, or
    /// [`PoseError::RollAngle`] when no travel gives the angle.
    pub fn solve_roll(&self, roll: f64, steer: f64, at: TravelAt) -> Result<RollPose, PoseError> {
        let failed = PoseError::RollAngle { roll, steer };
        if !(roll.is_finite() && steer.is_finite()) {
            return Err(failed);
        }
        let miss = |t: f64| -> Result<(f64, RollPose), PoseError> {
            let p = self.solve_roll_pair(t, steer, at)?;
            Ok((roll_angle(&p.pose.cp, &p.other.cp) - roll, p))
        };
        let (mut t0, (mut m0, p0)) = (0.0, miss(0.0)?);
        if m0.abs() <= ROLL_TOL {
            return Ok(p0);
        }
        // About one millimetre of travel per millimetre of contact-patch height.
        let half_track = self.reference_pose().cp.y;
        let mut t1 = -half_track * m0.to_radians().tan();
        let (mut m1, mut p1) = miss(t1)?;
        for _ in 0..MAX_STEPS {
            if m1.abs() <= ROLL_TOL {
                return Ok(p1);
            }
            if m1 == m0 {
                break;
            }
            let t2 = t1 - m1 * (t1 - t0) / (m1 - m0);
            (t0, m0) = (t1, m1);
            t1 = t2;
            (m1, p1) = miss(t1)?;
        }
        Err(failed)
    }
}
