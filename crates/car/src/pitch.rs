//! Pitch balance: the anti-features of both axles with the car's own biases and the steady
//! pitch per g of braking and of traction (Milliken, *Race Car Vehicle Dynamics*, ch. 17).
//!
//! * **Anti-features** (%): the corners' [`Characteristic::AntiBrake`] and
//!   [`Characteristic::AntiDrive`] at the reference (an axle's: the mean of its two wheels'),
//!   computed with the car's CG height,
//!   wheelbase and drive and brake shares (see [`Car::new`]): anti-dive and anti-rise on the
//!   front axle, anti-squat and anti-lift on the rear.
//! * **Pitch gradient** (deg/g): at a longitudinal acceleration of 1 g the load transfer
//!   `ΔW = m g h / L` (car mass m, CG height h, wheelbase L) moves from one axle to the other,
//!   `ΔW/2` per wheel. The links carry the anti-feature's share of it; the springs the rest,
//!   so a wheel's suspension deflects by `(ΔW/2)(1 − anti/100) / k` (k: the spring's wheel rate
//!   at the reference; the bar adds nothing in pitch) and its tyre by `(ΔW/2) / k_t` (where
//!   the corner file gives the tyre's vertical rate; otherwise the tyre is rigid), each wheel
//!   with its own corner's anti-feature and rates. The body pitches by
//!   `atan((δ_front + δ_rear) / L)`, δ an axle's mean of its two wheels' deflections. In braking it pitches nose down (the front
//!   compresses against anti-dive, the rear extends against anti-lift); in traction nose up
//!   (the rear compresses against anti-squat, the front extends against anti-rise). Both
//!   gradients are positive in their usual sense.
//!
//! Assumptions: small deflections; the anti-features and wheel rates of the reference; the
//! load transfer through the car's CG, sprung and unsprung alike (as the anti-features are
//! defined).

use crate::{Car, WheelModel, roll::G};
use hardpoint_characteristics::{Characteristic, RidePose};
use hardpoint_kinematics::PoseError;

/// The pitch balance of the car (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchBalance {
    /// Anti-dive of the front axle in braking (%).
    pub anti_dive_front: Option<f64>,
    /// Anti-rise of the front axle in traction (%; 0 without front drive).
    pub anti_rise_front: Option<f64>,
    /// Anti-squat of the rear axle in traction (%; 0 without rear drive).
    pub anti_squat_rear: Option<f64>,
    /// Anti-lift of the rear axle in braking (%).
    pub anti_lift_rear: Option<f64>,
    /// Nose-down pitch per g of braking (deg/g); `None` without both axles' spring rates.
    pub pitch_gradient_braking: Option<f64>,
    /// Nose-up pitch per g of traction (deg/g); `None` without both axles' spring rates.
    pub pitch_gradient_traction: Option<f64>,
}

/// A wheel's spring wheel rate (N/mm) and tyre rate (N/mm; `None` = rigid) at the reference,
/// from its `ride` there ([`Car::rides`]).
fn rates(
    wheel: &WheelModel,
    ride: &Option<Result<RidePose, PoseError>>,
) -> Result<Option<(f64, Option<f64>)>, PoseError> {
    let ride = match ride {
        None => return Ok(None),
        Some(ride) => (*ride)?,
    };
    Ok(ride
        .ride
        .wheel_rate
        .filter(|k| *k > 0.0)
        .map(|k| (k, wheel.suspension.wheel.vertical_rate)))
}

impl Car {
    /// The pitch balance at the reference.
    pub fn pitch_balance(&self) -> Result<PitchBalance, PoseError> {
        let refs = self.reference();
        let rides = self.reference_rides();
        // An axle's anti-feature: the mean of its two wheels' (each carries half the force).
        let anti = |axle: usize, c| -> Option<f64> {
            let [l, r] = [2 * axle, 2 * axle + 1].map(|i| refs[i].characteristics.get(c));
            Some(0.5 * (l? + r?))
        };
        let anti_dive_front = anti(0, Characteristic::AntiBrake);
        let anti_rise_front = anti(0, Characteristic::AntiDrive);
        let anti_squat_rear = anti(1, Characteristic::AntiDrive);
        let anti_lift_rear = anti(1, Characteristic::AntiBrake);
        let v = &self.file.vehicle;
        let l = self.wheelbase();
        // Per wheel (N): half the load transfer of 1 g.
        let half = 0.5 * v.mass * G * v.cg_height / l;
        // The deflection (mm) of one wheel against `anti` (%).
        let deflection = |(k, tyre): (f64, Option<f64>), anti: f64| {
            half * (1.0 - anti / 100.0) / k + tyre.map_or(0.0, |t| half / t)
        };
        // An axle's deflection: the mean of its wheels', each against its own anti-feature.
        let axle_deflection = |axle: usize, c| -> Result<Option<f64>, PoseError> {
            let mut sum = 0.0;
            for i in [2 * axle, 2 * axle + 1] {
                let (Some(k), Some(a)) = (
                    rates(self.wheel(i), &rides[i])?,
                    refs[i].characteristics.get(c),
                ) else {
                    return Ok(None);
                };
                sum += deflection(k, a);
            }
            Ok(Some(0.5 * sum))
        };
        let gradient =
            |front: Characteristic, rear: Characteristic| -> Result<Option<f64>, PoseError> {
                let (Some(df), Some(dr)) = (axle_deflection(0, front)?, axle_deflection(1, rear)?)
                else {
                    return Ok(None);
                };
                Ok(Some(((df + dr) / l).atan().to_degrees()).filter(|g| g.is_finite()))
            };
        Ok(PitchBalance {
            pitch_gradient_braking: gradient(Characteristic::AntiBrake, Characteristic::AntiBrake)?,
            pitch_gradient_traction: gradient(
                Characteristic::AntiDrive,
                Characteristic::AntiDrive,
            )?,
            anti_dive_front,
            anti_rise_front,
            anti_squat_rear,
            anti_lift_rear,
        })
    }
}
