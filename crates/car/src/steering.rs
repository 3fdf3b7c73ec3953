//! Steering geometry of the front axle at a steering-wheel angle, the car at rest (no roll,
//! heave or pitch).
//!
//! * **Road-wheel angle** δ of each front wheel: its rotation about the body vertical from its
//!   straight-ahead position (steering wheel at 0), deg, positive when the front of the wheel
//!   turns to the vehicle's left — from the spin axis of the solved pose, so it is exact.
//! * **Ackermann** (%): `100 (δi − δo) / (δi,ideal − δo)` with the inner and outer wheels'
//!   absolute angles and `δi,ideal = atan(L / (L / tan δo − T))` (wheelbase L, front track T at
//!   the reference, contact patch to contact patch): 100 % is ideal Ackermann, 0 % parallel
//!   steer, negative anti-Ackermann (Milliken, *Race Car Vehicle Dynamics*, §19.2).
//! * **Steering ratio**: `d(steering wheel) / d(mean road-wheel angle)`, a central difference
//!   over ±0.5° of steering wheel (the solver is exact; the difference's error is of order
//!   1e-6 relative).
//! * **Turning radius** (m): the distance from the outer front contact patch to the turn
//!   centre, where the outer front wheel's axis (on the ground, through its contact patch)
//!   meets the rear axle line (the lateral line through the rear contact patches).

use crate::Car;
use hardpoint_characteristics::Position;
use hardpoint_kinematics::{Mode, Pose, PoseError, Side};

/// Half the steering-wheel step of the steering ratio's central difference (deg).
const RATIO_STEP: f64 = 0.5;

/// The front axle at one steering-wheel angle.
#[derive(Clone, Debug, PartialEq)]
pub struct Steering {
    /// Steering-wheel angle (deg, positive counter-clockwise = a left turn).
    pub steering_wheel: f64,
    /// Rack displacement (mm, positive towards the vehicle's right).
    pub rack: f64,
    /// Road-wheel angles `[FL, FR]` (deg, positive = front of the wheel to the left).
    pub road_wheel_angle: [f64; 2],
    /// Ackermann (%); `None` at the straight-ahead.
    pub ackermann: Option<f64>,
    /// Steering ratio (deg of steering wheel per deg of mean road-wheel angle).
    pub steering_ratio: Option<f64>,
    /// Turning radius of the outer front contact patch (m); `None` at the straight-ahead (and
    /// wherever the outer wheel's axis is parallel to the rear axle line).
    pub turning_radius: Option<f64>,
    /// The positions of the front wheels `[FL, FR]`, each in its own corner frame with every
    /// corner characteristic (its opposite wheel is the other front wheel).
    pub wheels: [Position; 2],
}

impl Car {
    /// The front wheels at steering-wheel angle `steering_wheel` (deg).
    pub fn steering(&self, steering_wheel: f64) -> Result<Steering, PoseError> {
        let wheels = self.front_wheels(steering_wheel)?;
        let angles = |w: &[Position; 2]| self.road_wheel_angles(w);
        let road_wheel_angle = angles(&wheels);
        let mean = |a: [f64; 2]| 0.5 * (a[0] + a[1]);
        let steering_ratio = match (
            self.front_wheels(steering_wheel + RATIO_STEP),
            self.front_wheels(steering_wheel - RATIO_STEP),
        ) {
            (Ok(up), Ok(down)) => {
                let d = mean(angles(&up)) - mean(angles(&down));
                (d != 0.0).then(|| 2.0 * RATIO_STEP / d)
            }
            _ => None,
        };
        let (ackermann, turning_radius) = self.ackermann(&wheels, road_wheel_angle);
        Ok(Steering {
            steering_wheel,
            rack: self.rack(steering_wheel),
            road_wheel_angle,
            ackermann,
            steering_ratio,
            turning_radius,
            wheels,
        })
    }

    /// `[FL, FR]` at a steering-wheel angle: the file's corner at the rack displacement and
    /// the other wheel as its mirror image (the same corner at the opposite displacement).
    fn front_wheels(&self, steering_wheel: f64) -> Result<[Position; 2], PoseError> {
        let a = &self.front.analyser;
        let s = self.front.suspension.analysis;
        let rack = self.rack(steering_wheel);
        let this = a.position(0.0, rack, Mode::Roll, s.travel_at)?;
        let mirror = a.position(0.0, -rack, Mode::Roll, s.travel_at)?;
        Ok(match self.front.side {
            Side::Left => [this, mirror],
            Side::Right => [mirror, this],
        })
    }

    /// The road-wheel angles of `[FL, FR]` (deg), from the spin axes.
    fn road_wheel_angles(&self, wheels: &[Position; 2]) -> [f64; 2] {
        let reference = self.front.corner().reference_pose();
        // About the body vertical, positive to the left: for a left wheel (corner y = vehicle
        // left) the heading's angle is atan2(−a_x, a_y), for a right one atan2(a_x, a_y).
        let heading = |p: &Pose, side: Side| {
            let a = p.axis;
            match side {
                Side::Left => (-a.x).atan2(a.y),
                Side::Right => a.x.atan2(a.y),
            }
        };
        [Side::Left, Side::Right].map(|side| {
            let i = match side {
                Side::Left => 0,
                Side::Right => 1,
            };
            (heading(&wheels[i].pose, side) - heading(&reference, side)).to_degrees()
        })
    }

    /// Ackermann and turning radius for the angles `delta` of `[FL, FR]`.
    fn ackermann(&self, wheels: &[Position; 2], delta: [f64; 2]) -> (Option<f64>, Option<f64>) {
        let mean = 0.5 * (delta[0] + delta[1]);
        if mean == 0.0 || !mean.is_finite() {
            return (None, None);
        }
        // A left turn (δ > 0): FL inner, FR outer.
        let (inner, outer) = if mean > 0.0 { (0, 1) } else { (1, 0) };
        let (di, d_o) = (
            delta[inner].abs().to_radians(),
            delta[outer].abs().to_radians(),
        );
        let l = self.wheelbase();
        let t = self.front.track();
        let ideal = (l / (l / d_o.tan() - t)).atan();
        let ackermann = (ideal != d_o).then(|| 100.0 * (di - d_o) / (ideal - d_o));
        // The turn centre: where the outer wheel's spin axis, on the ground through its
        // contact patch, meets the rear axle line (x = the rear contact patches'). The corner
        // frame's x is the vehicle's; the distance along the axis's horizontal projection.
        let p = &wheels[outer].pose;
        let (ax, ay) = (p.axis.x, p.axis.y);
        let radius = (ax != 0.0)
            .then(|| ((self.rear.contact_patch.x - p.cp.x) / ax).abs() * ax.hypot(ay) / 1000.0);
        (
            ackermann.filter(|a| a.is_finite()),
            radius.filter(|r| r.is_finite()),
        )
    }
}
