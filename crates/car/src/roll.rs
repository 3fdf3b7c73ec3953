//! Roll balance of the two axles in steady-state cornering (Milliken, *Race Car Vehicle
//! Dynamics*, ch. 18).
//!
//! Assumptions: a rigid chassis; small roll angles; the roll axis is the straight line
//! through the two axles' roll centres at the reference; the sprung mass's CG lies on the
//! car's centreline at `cg_height`, at the longitudinal position the static front weight share
//! gives (`x_cg = x_front − (1 − weight_front)·L`), and the sprung mass is shared between the
//! axles as the total weight is; each wheel's unsprung mass (its corner file's
//! `unsprung_mass`, 0 when not given) has its CG at `unsprung_cg_height` (default: its wheel
//! radius).
//!
//! * **Roll stiffness** of an axle: `K = Σ k·y²` per radian over its two wheels, with y the
//!   lateral distance of the wheel's reference contact patch from the centreline and k its
//!   wheel rate in roll — the spring's wheel rate plus the bar's (both from the wheel's own
//!   corner's ride model at the reference, the bar's other lever through the other wheel's
//!   own corner, [`Car::ride`]) in series with the tyre's vertical rate where given — in Nm/deg; a
//!   symmetric axle's is `T²/2 · k` with T the track. `None` unless both wheels have a rate.
//! * **Roll gradient**: `m_s g h / (K_f + K_r − m_s g h)`, deg/g, with h the sprung CG's height
//!   above the roll axis.
//! * **Lateral load transfer** of an axle per g:
//!   `ΔW = (1/T) [W_s s z_rc + W_s h K/(K_f + K_r − W_s h) + Σ W_u z_u]` — geometric through the
//!   roll centre at height `z_rc`, elastic through the roll stiffness, unsprung — with the
//!   axle's share `s` of the sprung weight; **LLTD front** is the front's share of the total,
//!   %.

use crate::{AxleModel, Car, WheelModel};
use hardpoint_characteristics::RidePose;
use hardpoint_kinematics::PoseError;

/// Standard gravity (m/s²).
pub(crate) const G: f64 = 9.806_65;

/// The roll balance of the car (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollBalance {
    /// Roll-centre heights `[front, rear]` at the reference (mm); `None` at infinity.
    pub roll_centre_height: [Option<f64>; 2],
    /// Height of the roll axis under the CG (mm).
    pub roll_axis_height_at_cg: Option<f64>,
    /// Roll stiffness `[front, rear]` (Nm/deg); `None` without an actuation or bar.
    pub roll_stiffness: [Option<f64>; 2],
    /// Roll gradient (deg/g).
    pub roll_gradient: Option<f64>,
    /// Front share of the total lateral load transfer (%).
    pub lltd_front: Option<f64>,
    /// Sprung mass: the car's mass less the four unsprung masses (kg).
    pub sprung_mass: f64,
}

/// A wheel's rate in roll (N/mm) at the reference from its `ride` there ([`Car::rides`]):
/// spring and bar, with the tyre in series where its rate is given; `None` without a ride
/// model.
fn roll_wheel_rate(
    wheel: &WheelModel,
    ride: &Option<Result<RidePose, PoseError>>,
) -> Result<Option<f64>, PoseError> {
    let r = match ride {
        None => return Ok(None),
        Some(ride) => (*ride)?.ride,
    };
    let k = r.wheel_rate.unwrap_or(0.0) + r.arb_wheel_rate.unwrap_or(0.0);
    if k == 0.0 {
        return Ok(None);
    }
    Ok(Some(match wheel.suspension.wheel.vertical_rate {
        Some(t) => k * (t / (k + t)),
        None => k,
    }))
}

impl Car {
    /// The roll balance at the reference.
    pub fn roll_balance(&self) -> Result<RollBalance, PoseError> {
        let v = &self.file.vehicle;
        let z = self.reference_roll_centre_heights();
        let axis_at_cg = self.axis_at_cg(z);
        let tracks = [self.front.track(), self.rear.track()];
        let rides = self.reference_rides();
        // K = Σ k·y² (N·mm/rad) in Nm/deg, y the wheel's lateral distance from the centreline.
        let stiffness = |axle: usize| -> Result<Option<f64>, PoseError> {
            let mut k = 0.0;
            for i in [2 * axle, 2 * axle + 1] {
                let Some(rate) = roll_wheel_rate(self.wheel(i), &rides[i])? else {
                    return Ok(None);
                };
                let y = self.wheel(i).contact_patch.y;
                k += rate * y * y;
            }
            Ok(Some(k / 1000.0 * std::f64::consts::PI / 180.0))
        };
        let k = [stiffness(0)?, stiffness(1)?];
        let unsprung = |w: &WheelModel| w.suspension.vehicle.unsprung_mass.unwrap_or(0.0);
        let m_u = [&self.front, &self.rear].map(|a| unsprung(a.left()) + unsprung(a.right()));
        let m_s = v.mass - m_u[0] - m_u[1];
        // Sprung weight (N) times the CG's height above the roll axis (m), and the roll
        // stiffnesses in N·m/rad.
        let (gradient, lltd) = match (axis_at_cg, k, z) {
            (Some(axis), [Some(kf), Some(kr)], [Some(zf), Some(zr)]) if m_s > 0.0 => {
                let per_rad = 180.0 / std::f64::consts::PI;
                let (kf, kr) = (kf * per_rad, kr * per_rad);
                let w_s = m_s * G;
                let h = (v.cg_height - axis) / 1000.0;
                let net = kf + kr - w_s * h;
                let gradient = (net > 0.0).then(|| (w_s * h / net).to_degrees());
                // The unsprung weights' moment about the ground (N·m per g).
                let unsprung_moment = |axle: &AxleModel| {
                    axle.wheels
                        .iter()
                        .map(|w| {
                            let z_u = v.unsprung_cg_height.unwrap_or(w.suspension.wheel.radius);
                            unsprung(w) * G * z_u / 1000.0
                        })
                        .sum::<f64>()
                };
                let transfer = |t: f64, share: f64, z_rc: f64, k: f64, axle| {
                    (w_s * share * z_rc / 1000.0 + w_s * h * k / net + unsprung_moment(axle))
                        / (t / 1000.0)
                };
                let front = transfer(tracks[0], v.weight_front, zf, kf, &self.front);
                let rear = transfer(tracks[1], 1.0 - v.weight_front, zr, kr, &self.rear);
                let lltd = (net > 0.0).then(|| 100.0 * front / (front + rear));
                (gradient, lltd)
            }
            _ => (None, None),
        };
        Ok(RollBalance {
            roll_centre_height: z,
            roll_axis_height_at_cg: axis_at_cg,
            roll_stiffness: k,
            roll_gradient: gradient,
            lltd_front: lltd,
            sprung_mass: m_s,
        })
    }
}
