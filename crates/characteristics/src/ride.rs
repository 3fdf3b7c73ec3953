//! Ride characteristics: what the spring-damper and the anti-roll bar see as the wheel moves.
//!
//! Computed from the [`Linkage`] of a corner with an `[actuation]` and/or an
//! `[anti_roll_bar]` (see [`hardpoint_kinematics::actuation`]): the damper length and motion
//! ratio, the wheel, ride and bar rates, the ride and wheel-hop frequencies and the angles of
//! the rod and the rocker. Every rate is an exact derivative at the pose (the instantaneous
//! kinematics of [`hardpoint_kinematics::motion`]), not a difference of two poses.
//!
//! The rates are those of the linkage at the pose, without the stiffening a preloaded spring
//! adds as the motion ratio changes (Milliken, *Race Car Vehicle Dynamics*, ch. 16: wheel rate
//! = spring rate × motion ratio²).

use hardpoint_kinematics::{Corner, Linkage, LinkagePose, Pose, PoseError, Suspension, TravelAt};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// Transmission angles below this (deg) are flagged: the rocker is near its toggle point.
pub const MIN_TRANSMISSION_ANGLE: f64 = 30.0;

/// The linkage of a corner and the rates and masses the ride characteristics need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideModel {
    /// The actuation and bar, prepared in the corner frame.
    pub linkage: Linkage,
    /// Spring rate at the damper (N/mm), with an actuation.
    pub spring_rate: Option<f64>,
    /// Fully compressed and fully extended damper length (mm), if given.
    pub damper_length: Option<(f64, f64)>,
    /// Torsional rate of the anti-roll bar (Nm/deg), with a bar.
    pub bar_rate: Option<f64>,
    /// Tyre vertical rate (N/mm), if given.
    pub tyre_rate: Option<f64>,
    /// Sprung mass on this corner (kg), if given.
    pub sprung_mass: Option<f64>,
    /// Unsprung mass of this corner (kg), if given.
    pub unsprung_mass: Option<f64>,
}

impl RideModel {
    /// The ride model of a suspension file's corner (`corner` is [`Suspension::corner`]);
    /// `None` when the file has neither an actuation nor an anti-roll bar.
    pub fn new(
        susp: &Suspension,
        corner: &Corner,
    ) -> Result<Option<RideModel>, hardpoint_kinematics::LayoutError> {
        Ok(susp.linkage(corner)?.map(|linkage| RideModel {
            linkage,
            spring_rate: susp.actuation.map(|a| a.spring_rate),
            damper_length: susp.actuation.and_then(|a| a.damper_length),
            bar_rate: susp.anti_roll_bar.map(|b| b.rate),
            tyre_rate: susp.wheel.vertical_rate,
            sprung_mass: susp.vehicle.sprung_mass,
            unsprung_mass: susp.vehicle.unsprung_mass,
        }))
    }

    /// The ride characteristics of `pose` with the opposite wheel at `other` (in its own,
    /// mirrored, corner frame, as [`crate::Position::other`]); errors name the position at
    /// `travel` and `steer`.
    pub fn ride(
        &self,
        corner: &Corner,
        pose: &Pose,
        other: &Pose,
        travel: f64,
        steer: f64,
    ) -> Result<RidePose, PoseError> {
        self.ride_against(corner, pose, Some((self, corner)), other, travel, steer)
    }

    /// [`RideModel::ride`] with the opposite wheel on another corner (an axle whose two
    /// corners are not mirror images): `opposite` is that corner's ride model and solver and
    /// `other` its pose in its own corner frame, so the bar's other lever follows the other
    /// corner's own linkage. Without a bar on both sides (`opposite` `None`, or its linkage
    /// without one) the bar's values are undefined. With `opposite` this model and `corner`
    /// it is [`RideModel::ride`].
    pub fn ride_against(
        &self,
        corner: &Corner,
        pose: &Pose,
        opposite: Option<(&RideModel, &Corner)>,
        other: &Pose,
        travel: f64,
        steer: f64,
    ) -> Result<RidePose, PoseError> {
        let this = self
            .linkage
            .solve(corner, pose)
            .map_err(|e| e.at(travel, steer))?;
        let opposite = match opposite {
            Some((model, other_corner)) if self.twists_against(model) => Some(
                model
                    .linkage
                    .solve(other_corner, other)
                    .map_err(|e| e.at(travel, steer))?,
            ),
            _ => None,
        };
        self.ride_of(this, opposite.as_ref(), travel, steer)
    }

    /// Whether the bar twists between this side and `opposite`'s: both linkages have one.
    /// Otherwise the opposite side's linkage is not needed and the bar's values are undefined.
    pub fn twists_against(&self, opposite: &RideModel) -> bool {
        self.linkage.has_bar() && opposite.linkage.has_bar()
    }

    /// The ride of `linkage`, this model's linkage solved at a pose of `travel` and `steer`,
    /// with `opposite` the opposite side's for the bar (`None` unless
    /// [`RideModel::twists_against`]): its [`RideModel::characteristics`], checked as
    /// [`RideModel::ride`] checks them (errors name `travel` and `steer`). For callers that
    /// solve each side's linkage once and share it, as a car does for its two wheels.
    pub fn ride_of(
        &self,
        linkage: LinkagePose,
        opposite: Option<&LinkagePose>,
        travel: f64,
        steer: f64,
    ) -> Result<RidePose, PoseError> {
        let ride = self.characteristics(&linkage, opposite);
        ride.check(travel, steer)?;
        Ok(RidePose { ride, linkage })
    }

    /// The ride characteristics of the optimiser's three positions in roll (down at −travel,
    /// reference, up at +travel, rack centred; see [`crate::Context::roll3`]): each wheel's
    /// opposite is the other end of the stroke, so three linkage solves serve all three.
    pub fn roll3(
        &self,
        corner: &Corner,
        travel: f64,
        at: TravelAt,
    ) -> Result<[Ride; 3], PoseError> {
        let [down, up] = corner.solve_rack_pair([-travel, travel], [0.0, 0.0], at);
        let (down, up) = (down?, up?);
        let solve = |p: &Pose, t: f64| self.linkage.solve(corner, p).map_err(|e| e.at(t, 0.0));
        let d = solve(&down, -travel)?;
        let r = solve(&corner.reference_pose(), 0.0)?;
        let u = solve(&up, travel)?;
        let rides = [
            self.characteristics(&d, Some(&u)),
            self.characteristics(&r, Some(&r)),
            self.characteristics(&u, Some(&d)),
        ];
        for (ride, t) in rides.iter().zip([-travel, 0.0, travel]) {
            ride.check(t, 0.0)?;
        }
        Ok(rides)
    }

    /// The ride characteristics of a solved linkage and, for the bar, of the opposite side's.
    pub fn characteristics(&self, this: &LinkagePose, opposite: Option<&LinkagePose>) -> Ride {
        let spring = this.spring.as_ref();
        let rod = spring.and_then(|s| s.rod.as_ref());
        let motion_ratio = spring.map(|s| -s.damper_rate);
        let wheel_rate = motion_ratio
            .zip(self.spring_rate)
            .map(|(mr, k)| k * mr * mr);
        // w·t/(w + t), as w·(t/(w + t)): the product of two large rates overflowed.
        let ride_rate = wheel_rate
            .zip(self.tyre_rate)
            .map(|(w, t)| w * (t / (w + t)));
        // √(k / m) / 2π with k in N/m (N/mm × 1000) and m in kg.
        let frequency = |rate: f64, mass: f64| (rate * 1000.0 / mass).sqrt() / (2.0 * PI);
        let ride_frequency = ride_rate
            .zip(self.sprung_mass)
            .map(|(k, m)| frequency(k, m));
        let wheel_hop_frequency = wheel_rate
            .zip(self.tyre_rate)
            .zip(self.unsprung_mass)
            .map(|((w, t), m)| frequency(w + t, m));
        let damper_stroke_used =
            spring
                .zip(self.damper_length)
                .map(|(s, (compressed, extended))| {
                    (extended - s.damper_length) / (extended - compressed)
                });
        let bars = this.bar.as_ref().zip(opposite.and_then(|o| o.bar.as_ref()));
        let arb_twist = bars.map(|(a, b)| (a.lever_angle - b.lever_angle).to_degrees());
        // ½ k (dΔ/dz)² per wheel, the wheels moving in opposition (dΔ/dz = ψ'₁ + ψ'₂); k from
        // Nm/deg to N·mm/rad.
        let arb_wheel_rate = bars.zip(self.bar_rate).map(|((a, b), rate)| {
            let k = rate * 1000.0 * 180.0 / PI;
            let d = a.lever_rate + b.lever_rate;
            0.5 * k * d * d
        });
        Ride {
            damper_length: spring.map(|s| s.damper_length),
            motion_ratio,
            wheel_rate,
            ride_rate,
            ride_frequency,
            wheel_hop_frequency,
            rocker_angle: rod.map(|r| r.rocker_angle.to_degrees()),
            rod_angle: rod.map(|r| r.rod_angle.to_degrees()),
            transmission_angle: rod.map(|r| r.transmission_angle.to_degrees()),
            damper_stroke_used,
            arb_twist,
            arb_wheel_rate,
        }
    }
}

/// The linkage of one position and its ride characteristics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RidePose {
    /// Where every part of the linkage is (corner frame).
    pub linkage: LinkagePose,
    /// The ride characteristics.
    pub ride: Ride,
}

/// The ride characteristics of one position; `None` where the file does not give what a value
/// needs (no rocker: no rocker angle; no tyre rate: no ride rate …).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Ride {
    /// Eye-to-eye length |DM1 − DM2| of the spring-damper (mm).
    pub damper_length: Option<f64>,
    /// Motion ratio: −d(damper_length)/d(wheel-centre travel), damper mm per wheel mm,
    /// positive when the damper shortens in bump (an exact derivative). It is also the damper
    /// velocity ratio (damper speed per wheel speed).
    pub motion_ratio: Option<f64>,
    /// Wheel rate from the spring: spring rate × motion ratio² (N/mm). The bar adds nothing in
    /// heave.
    pub wheel_rate: Option<f64>,
    /// Ride rate: the wheel rate and the tyre's vertical rate in series (N/mm).
    pub ride_rate: Option<f64>,
    /// Ride frequency: √(ride rate / sprung mass) / 2π (Hz).
    pub ride_frequency: Option<f64>,
    /// Wheel-hop frequency: √((wheel rate + tyre rate) / unsprung mass) / 2π (Hz).
    pub wheel_hop_frequency: Option<f64>,
    /// Rotation of the rocker from the reference (deg), right-handed about RKP → RKA in the
    /// corner frame (x forward, y outboard, z up), so mirrored corners agree.
    pub rocker_angle: Option<f64>,
    /// Angle between the rod and the direction in which PR1 moves (deg, 0 to 90): 0 when the
    /// rod takes the motion fully.
    pub rod_angle: Option<f64>,
    /// Transmission angle at the rocker (deg, 0 to 90): the rod's angle from the plane square
    /// to PR2's path; 90 is best, 0 the toggle point. Under [`MIN_TRANSMISSION_ANGLE`] it is
    /// flagged.
    pub transmission_angle: Option<f64>,
    /// Share of the damper's stroke in use: (extended − length) / (extended − compressed), 0
    /// fully extended, 1 fully compressed; outside 0..1 it is flagged (past a stop).
    pub damper_stroke_used: Option<f64>,
    /// Twist of the bar (deg): this side's lever angle less the opposite side's, both
    /// right-handed about the bar's axis in their own corner frames (outboard for a lateral
    /// axis), so heave twists it by 0. Roll mode twists it; bump mode does not.
    pub arb_twist: Option<f64>,
    /// The bar's contribution to the wheel rate in roll (N/mm): ½ k (dΔ/dz)² with the
    /// torsional rate k and the twist Δ as this wheel rises and the opposite one falls by the
    /// same wheel-centre travel z. Per wheel, so that the axle's roll stiffness gains
    /// track² / 2 × arb_wheel_rate, as it does from the springs' wheel rate.
    pub arb_wheel_rate: Option<f64>,
}

impl Ride {
    /// The value of one ride characteristic.
    pub fn get(&self, c: RideCharacteristic) -> Option<f64> {
        use RideCharacteristic::*;
        match c {
            DamperLength => self.damper_length,
            MotionRatio => self.motion_ratio,
            WheelRate => self.wheel_rate,
            RideRate => self.ride_rate,
            RideFrequency => self.ride_frequency,
            WheelHopFrequency => self.wheel_hop_frequency,
            RockerAngle => self.rocker_angle,
            RodAngle => self.rod_angle,
            TransmissionAngle => self.transmission_angle,
            DamperStrokeUsed => self.damper_stroke_used,
            ArbTwist => self.arb_twist,
            ArbWheelRate => self.arb_wheel_rate,
        }
    }

    /// `(characteristic, value)` for every ride characteristic, in table order.
    pub fn iter(&self) -> impl Iterator<Item = (RideCharacteristic, Option<f64>)> + '_ {
        RideCharacteristic::ALL
            .into_iter()
            .map(|c| (c, self.get(c)))
    }

    /// `Ok(())` if every defined value is finite, else the first that is not, as
    /// [`PoseError::Undefined`] at `travel` and `steer` (never an infinity passed on silently).
    pub fn check(&self, travel: f64, steer: f64) -> Result<(), PoseError> {
        match self.iter().find(|(_, v)| v.is_some_and(|v| !v.is_finite())) {
            None => Ok(()),
            Some((c, _)) => Err(PoseError::Undefined {
                characteristic: c.key(),
                travel,
                steer,
            }),
        }
    }

    /// The values outside their working range, as messages: a damper past a stop, a rocker
    /// near its toggle point.
    pub fn warnings(&self) -> Vec<String> {
        let mut out = vec![];
        if let Some(s) = self.damper_stroke_used
            && !(0.0..=1.0).contains(&s)
        {
            let side = if s > 1.0 {
                "compressed past its bump stop"
            } else {
                "extended past its full length"
            };
            out.push(format!(
                "the damper is {side} (stroke used {:.1} %)",
                s * 100.0
            ));
        }
        if let Some(t) = self.transmission_angle
            && t < MIN_TRANSMISSION_ANGLE
        {
            out.push(format!(
                "the rocker's transmission angle is {t:.1}°, under {MIN_TRANSMISSION_ANGLE}°: near its toggle point"
            ));
        }
        out
    }
}

/// One ride characteristic, addressable by its key.
///
/// ```
/// use hardpoint_characteristics::RideCharacteristic;
/// let c: RideCharacteristic = "motion_ratio".parse()?;
/// assert_eq!(c.unit(), "mm/mm");
/// # Ok::<(), hardpoint_characteristics::UnknownCharacteristic>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[allow(missing_docs)]
pub enum RideCharacteristic {
    DamperLength,
    MotionRatio,
    WheelRate,
    RideRate,
    RideFrequency,
    WheelHopFrequency,
    RockerAngle,
    RodAngle,
    TransmissionAngle,
    DamperStrokeUsed,
    ArbTwist,
    ArbWheelRate,
}

impl RideCharacteristic {
    /// Every ride characteristic, in table order.
    pub const ALL: [RideCharacteristic; 12] = {
        use RideCharacteristic::*;
        [
            DamperLength,
            MotionRatio,
            WheelRate,
            RideRate,
            RideFrequency,
            WheelHopFrequency,
            RockerAngle,
            RodAngle,
            TransmissionAngle,
            DamperStrokeUsed,
            ArbTwist,
            ArbWheelRate,
        ]
    };

    /// The stable key (`"motion_ratio"`, …).
    pub const fn key(self) -> &'static str {
        use RideCharacteristic::*;
        match self {
            DamperLength => "damper_length",
            MotionRatio => "motion_ratio",
            WheelRate => "wheel_rate",
            RideRate => "ride_rate",
            RideFrequency => "ride_frequency",
            WheelHopFrequency => "wheel_hop_frequency",
            RockerAngle => "rocker_angle",
            RodAngle => "rod_angle",
            TransmissionAngle => "transmission_angle",
            DamperStrokeUsed => "damper_stroke_used",
            ArbTwist => "arb_twist",
            ArbWheelRate => "arb_wheel_rate",
        }
    }

    /// A human label for tables.
    pub const fn label(self) -> &'static str {
        use RideCharacteristic::*;
        match self {
            DamperLength => "damper length",
            MotionRatio => "motion ratio",
            WheelRate => "wheel rate",
            RideRate => "ride rate",
            RideFrequency => "ride frequency",
            WheelHopFrequency => "wheel-hop frequency",
            RockerAngle => "rocker angle",
            RodAngle => "rod angle to PR1 path",
            TransmissionAngle => "rocker transmission angle",
            DamperStrokeUsed => "damper stroke used",
            ArbTwist => "anti-roll bar twist",
            ArbWheelRate => "anti-roll bar wheel rate",
        }
    }

    /// The unit.
    pub const fn unit(self) -> &'static str {
        use RideCharacteristic::*;
        match self {
            DamperLength => "mm",
            MotionRatio => "mm/mm",
            WheelRate | RideRate | ArbWheelRate => "N/mm",
            RideFrequency | WheelHopFrequency => "Hz",
            RockerAngle | RodAngle | TransmissionAngle | ArbTwist => "deg",
            DamperStrokeUsed => "1",
        }
    }
}

impl fmt::Display for RideCharacteristic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl FromStr for RideCharacteristic {
    type Err = crate::UnknownCharacteristic;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase().replace('-', "_");
        RideCharacteristic::ALL
            .into_iter()
            .find(|c| c.key() == norm)
            .ok_or_else(|| crate::UnknownCharacteristic(s.to_string()))
    }
}
