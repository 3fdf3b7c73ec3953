//! Steering geometry of the front axle: the car-level steering values of a
//! [`CarPosition`](crate::CarPosition).
//!
//! * **Road-wheel angle** δ of each front wheel: its rotation about the body vertical from its
//!   straight-ahead position (steering wheel at 0), deg, positive when the front of the wheel
//!   turns to the vehicle's left — from the spin axis of the solved pose, so it is exact.
//! * **Ackermann** (%): `100 (δi − δo) / (δi,ideal − δo)` with the inner and outer wheels'
//!   absolute angles and `δi,ideal = atan(L / (L / tan δo − T))` (wheelbase L, front track T at
//!   the reference, contact patch to contact patch; [`AxleModel::track`](crate::AxleModel::track)): 100 % is ideal Ackermann, 0 % parallel
//!   steer, negative anti-Ackermann (Milliken, *Race Car Vehicle Dynamics*, §19.2).
//! * **Steering ratio**: `d(steering wheel) / d(mean road-wheel angle)`, a central difference
//!   over ±0.5° of steering wheel at the position's travels (the solver is exact; the
//!   difference's error is of order 1e-6 relative).
//! * **Turning radius** (m): the distance from the outer front contact patch to the turn
//!   centre, where the outer front wheel's axis (on the ground, through its contact patch)
//!   meets the rear axle line (the lateral line through the midpoint of the rear contact
//!   patches).

use crate::Car;
use hardpoint_kinematics::{Pose, Side};

impl Car {
    /// The road-wheel angles of `[FL, FR]` (deg), from the spin axes.
    pub(crate) fn road_wheel_angles(&self, wheels: &[Pose; 2]) -> [f64; 2] {
        // About the body vertical, positive to the left: for a left wheel (corner y = vehicle
        // left) the heading's angle is atan2(−a_x, a_y), for a right one atan2(a_x, a_y).
        let heading = |p: &Pose, side: Side| {
            let a = p.axis;
            match side {
                Side::Left => (-a.x).atan2(a.y),
                Side::Right => a.x.atan2(a.y),
            }
        };
        // Each wheel from its own corner's straight-ahead reference.
        [0, 1].map(|i| {
            let w = &self.front.wheels[i];
            let reference = w.corner().reference_pose();
            (heading(&wheels[i], w.wheel_side) - heading(&reference, w.wheel_side)).to_degrees()
        })
    }

    /// Ackermann and turning radius for the angles `delta` of `[FL, FR]`.
    pub(crate) fn ackermann(
        &self,
        wheels: &[&Pose; 2],
        delta: [f64; 2],
    ) -> (Option<f64>, Option<f64>) {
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
        let p = wheels[outer];
        let (ax, ay) = (p.axis.x, p.axis.y);
        let radius = (ax != 0.0)
            .then(|| ((self.rear.centre().x - p.cp.x) / ax).abs() * ax.hypot(ay) / 1000.0);
        (
            ackermann.filter(|a| a.is_finite()),
            radius.filter(|r| r.is_finite()),
        )
    }
}
