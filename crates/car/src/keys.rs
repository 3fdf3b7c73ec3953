//! The car-level quantities by name: the keys of files, tables, JSON and CSV.
//!
//! [`CarKey`] names a value of a [`CarPosition`] (it depends on the body motion);
//! [`BalanceKey`] a value of the roll or pitch balance (the car at rest). The definitions are
//! the fields' ([`CarPosition`], [`RollBalance`], [`PitchBalance`]).

use crate::{CarPosition, PitchBalance, RollBalance};
use std::fmt;

/// A car-level value of a position.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum CarKey {
    Rack,
    RoadWheelAngleFl,
    RoadWheelAngleFr,
    Ackermann,
    SteeringRatio,
    TurningRadius,
    FrontRollCentreHeight,
    RearRollCentreHeight,
    RollAxisHeightAtCg,
}

impl CarKey {
    /// Every key, in table order.
    pub const ALL: [CarKey; 9] = [
        CarKey::Rack,
        CarKey::RoadWheelAngleFl,
        CarKey::RoadWheelAngleFr,
        CarKey::Ackermann,
        CarKey::SteeringRatio,
        CarKey::TurningRadius,
        CarKey::FrontRollCentreHeight,
        CarKey::RearRollCentreHeight,
        CarKey::RollAxisHeightAtCg,
    ];

    /// The key as in files (`ackermann`, …).
    pub const fn key(self) -> &'static str {
        match self {
            CarKey::Rack => "rack",
            CarKey::RoadWheelAngleFl => "road_wheel_angle_fl",
            CarKey::RoadWheelAngleFr => "road_wheel_angle_fr",
            CarKey::Ackermann => "ackermann",
            CarKey::SteeringRatio => "steering_ratio",
            CarKey::TurningRadius => "turning_radius",
            CarKey::FrontRollCentreHeight => "front_roll_centre_height",
            CarKey::RearRollCentreHeight => "rear_roll_centre_height",
            CarKey::RollAxisHeightAtCg => "roll_axis_height_at_cg",
        }
    }

    /// A human label.
    pub const fn label(self) -> &'static str {
        match self {
            CarKey::Rack => "rack displacement",
            CarKey::RoadWheelAngleFl => "road-wheel angle FL",
            CarKey::RoadWheelAngleFr => "road-wheel angle FR",
            CarKey::Ackermann => "Ackermann",
            CarKey::SteeringRatio => "steering ratio",
            CarKey::TurningRadius => "turning radius (outer front)",
            CarKey::FrontRollCentreHeight => "front roll-centre height",
            CarKey::RearRollCentreHeight => "rear roll-centre height",
            CarKey::RollAxisHeightAtCg => "roll axis under the CG",
        }
    }

    /// The unit.
    pub const fn unit(self) -> &'static str {
        match self {
            CarKey::Rack
            | CarKey::FrontRollCentreHeight
            | CarKey::RearRollCentreHeight
            | CarKey::RollAxisHeightAtCg => "mm",
            CarKey::RoadWheelAngleFl | CarKey::RoadWheelAngleFr => "deg",
            CarKey::Ackermann => "%",
            CarKey::SteeringRatio => "deg/deg",
            CarKey::TurningRadius => "m",
        }
    }

    /// Decimals for tables.
    pub const fn decimals(self) -> usize {
        match self {
            CarKey::Ackermann => 1,
            CarKey::RoadWheelAngleFl
            | CarKey::RoadWheelAngleFr
            | CarKey::SteeringRatio
            | CarKey::TurningRadius => 3,
            _ => 2,
        }
    }

    /// The value in a position; `None` where it is undefined.
    pub fn get(self, p: &CarPosition) -> Option<f64> {
        match self {
            CarKey::Rack => Some(p.rack),
            CarKey::RoadWheelAngleFl => Some(p.road_wheel_angle[0]),
            CarKey::RoadWheelAngleFr => Some(p.road_wheel_angle[1]),
            CarKey::Ackermann => p.ackermann,
            CarKey::SteeringRatio => p.steering_ratio,
            CarKey::TurningRadius => p.turning_radius,
            CarKey::FrontRollCentreHeight => p.roll_centre_height[0],
            CarKey::RearRollCentreHeight => p.roll_centre_height[1],
            CarKey::RollAxisHeightAtCg => p.roll_axis_height_at_cg,
        }
    }
}

/// A value of the car's roll or pitch balance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum BalanceKey {
    FrontRollStiffness,
    RearRollStiffness,
    RollGradient,
    LltdFront,
    SprungMass,
    AntiDiveFront,
    AntiRiseFront,
    AntiSquatRear,
    AntiLiftRear,
    PitchGradientBraking,
    PitchGradientTraction,
}

impl BalanceKey {
    /// The roll balance's keys, in table order.
    pub const ROLL: [BalanceKey; 5] = [
        BalanceKey::FrontRollStiffness,
        BalanceKey::RearRollStiffness,
        BalanceKey::RollGradient,
        BalanceKey::LltdFront,
        BalanceKey::SprungMass,
    ];

    /// The pitch balance's keys, in table order.
    pub const PITCH: [BalanceKey; 6] = [
        BalanceKey::AntiDiveFront,
        BalanceKey::AntiRiseFront,
        BalanceKey::AntiSquatRear,
        BalanceKey::AntiLiftRear,
        BalanceKey::PitchGradientBraking,
        BalanceKey::PitchGradientTraction,
    ];

    /// The key as in files (`roll_gradient`, …).
    pub const fn key(self) -> &'static str {
        match self {
            BalanceKey::FrontRollStiffness => "front_roll_stiffness",
            BalanceKey::RearRollStiffness => "rear_roll_stiffness",
            BalanceKey::RollGradient => "roll_gradient",
            BalanceKey::LltdFront => "lltd_front",
            BalanceKey::SprungMass => "sprung_mass",
            BalanceKey::AntiDiveFront => "anti_dive_front",
            BalanceKey::AntiRiseFront => "anti_rise_front",
            BalanceKey::AntiSquatRear => "anti_squat_rear",
            BalanceKey::AntiLiftRear => "anti_lift_rear",
            BalanceKey::PitchGradientBraking => "pitch_gradient_braking",
            BalanceKey::PitchGradientTraction => "pitch_gradient_traction",
        }
    }

    /// The unit.
    pub const fn unit(self) -> &'static str {
        match self {
            BalanceKey::FrontRollStiffness | BalanceKey::RearRollStiffness => "Nm/deg",
            BalanceKey::RollGradient
            | BalanceKey::PitchGradientBraking
            | BalanceKey::PitchGradientTraction => "deg/g",
            BalanceKey::LltdFront
            | BalanceKey::AntiDiveFront
            | BalanceKey::AntiRiseFront
            | BalanceKey::AntiSquatRear
            | BalanceKey::AntiLiftRear => "%",
            BalanceKey::SprungMass => "kg",
        }
    }

    /// Decimals for tables.
    pub const fn decimals(self) -> usize {
        match self {
            BalanceKey::FrontRollStiffness
            | BalanceKey::RearRollStiffness
            | BalanceKey::LltdFront
            | BalanceKey::SprungMass => 1,
            BalanceKey::RollGradient
            | BalanceKey::PitchGradientBraking
            | BalanceKey::PitchGradientTraction => 3,
            _ => 2,
        }
    }

    /// The value; `None` where it is undefined.
    pub fn get(self, roll: &RollBalance, pitch: &PitchBalance) -> Option<f64> {
        match self {
            BalanceKey::FrontRollStiffness => roll.roll_stiffness[0],
            BalanceKey::RearRollStiffness => roll.roll_stiffness[1],
            BalanceKey::RollGradient => roll.roll_gradient,
            BalanceKey::LltdFront => roll.lltd_front,
            BalanceKey::SprungMass => Some(roll.sprung_mass),
            BalanceKey::AntiDiveFront => pitch.anti_dive_front,
            BalanceKey::AntiRiseFront => pitch.anti_rise_front,
            BalanceKey::AntiSquatRear => pitch.anti_squat_rear,
            BalanceKey::AntiLiftRear => pitch.anti_lift_rear,
            BalanceKey::PitchGradientBraking => pitch.pitch_gradient_braking,
            BalanceKey::PitchGradientTraction => pitch.pitch_gradient_traction,
        }
    }
}

/// A key that names no car-level value.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown car key `{0}`")]
pub struct UnknownCarKey(pub String);

impl std::str::FromStr for CarKey {
    type Err = UnknownCarKey;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase().replace("center", "centre");
        CarKey::ALL
            .into_iter()
            .find(|k| k.key() == norm)
            .ok_or_else(|| UnknownCarKey(s.to_string()))
    }
}

impl std::str::FromStr for BalanceKey {
    type Err = UnknownCarKey;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase();
        BalanceKey::ROLL
            .into_iter()
            .chain(BalanceKey::PITCH)
            .find(|k| k.key() == norm)
            .ok_or_else(|| UnknownCarKey(s.to_string()))
    }
}

impl fmt::Display for CarKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl fmt::Display for BalanceKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}
