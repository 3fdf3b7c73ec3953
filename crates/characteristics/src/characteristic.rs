//! Names, keys and units of the characteristics.

use crate::compute::Characteristics;
use hardpoint_kinematics::Axle;
use std::fmt;
use std::str::FromStr;

/// One characteristic, addressable by its key (as used in files, JSON and CSV).
///
/// ```
/// use hardpoint_characteristics::Characteristic;
/// use hardpoint_kinematics::Axle;
/// let c: Characteristic = "anti_drive".parse()?;
/// assert_eq!(c.label(Axle::Rear), "anti-squat");
/// assert_eq!(c.label(Axle::Front), "anti-rise");
/// assert_eq!(Characteristic::Camber.unit(), "deg");
/// # Ok::<(), hardpoint_characteristics::UnknownCharacteristic>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[allow(missing_docs)]
pub enum Characteristic {
    Camber,
    Toe,
    Caster,
    Kingpin,
    CasterTrail,
    ScrubRadius,
    RollCentreHeight,
    AntiDrive,
    AntiBrake,
    HalfTrackChange,
    WheelbaseChange,
    Lca3FreeRadius,
    Uca3FreeRadius,
    Tr2FreeRadius,
    Lca3WcnDistance,
    Uca3WcnDistance,
    Tr2WcnDistance,
    CamberBody,
    KingpinOffset,
    RollCentreLateral,
    FvsaLength,
    FvsaHeight,
    SvsaLength,
    SvsaHeight,
    WheelCentreTravel,
    Lca3Travel,
}

/// Error of parsing a [`Characteristic`] key.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown characteristic `{0}`; known: {known}", known = Characteristic::ALL.map(|c| c.key()).join(", "))]
pub struct UnknownCharacteristic(pub String);

impl Characteristic {
    /// Every characteristic, in table order; the first 17 are the thesis's Table 2.
    pub const ALL: [Characteristic; 26] = [
        Characteristic::Camber,
        Characteristic::Toe,
        Characteristic::Caster,
        Characteristic::Kingpin,
        Characteristic::CasterTrail,
        Characteristic::ScrubRadius,
        Characteristic::RollCentreHeight,
        Characteristic::AntiDrive,
        Characteristic::AntiBrake,
        Characteristic::HalfTrackChange,
        Characteristic::WheelbaseChange,
        Characteristic::Lca3FreeRadius,
        Characteristic::Uca3FreeRadius,
        Characteristic::Tr2FreeRadius,
        Characteristic::Lca3WcnDistance,
        Characteristic::Uca3WcnDistance,
        Characteristic::Tr2WcnDistance,
        Characteristic::CamberBody,
        Characteristic::KingpinOffset,
        Characteristic::RollCentreLateral,
        Characteristic::FvsaLength,
        Characteristic::FvsaHeight,
        Characteristic::SvsaLength,
        Characteristic::SvsaHeight,
        Characteristic::WheelCentreTravel,
        Characteristic::Lca3Travel,
    ];

    /// The thesis's Table 2 characteristics.
    pub fn thesis() -> &'static [Characteristic] {
        &Characteristic::ALL[..17]
    }

    /// The stable key (`"camber"`, `"roll_centre_height"`, …).
    pub const fn key(self) -> &'static str {
        use Characteristic::*;
        match self {
            Camber => "camber",
            Toe => "toe",
            Caster => "caster",
            Kingpin => "kingpin",
            CasterTrail => "caster_trail",
            ScrubRadius => "scrub_radius",
            RollCentreHeight => "roll_centre_height",
            AntiDrive => "anti_drive",
            AntiBrake => "anti_brake",
            HalfTrackChange => "half_track_change",
            WheelbaseChange => "wheelbase_change",
            Lca3FreeRadius => "lca3_free_radius",
            Uca3FreeRadius => "uca3_free_radius",
            Tr2FreeRadius => "tr2_free_radius",
            Lca3WcnDistance => "lca3_wcn_distance",
            Uca3WcnDistance => "uca3_wcn_distance",
            Tr2WcnDistance => "tr2_wcn_distance",
            CamberBody => "camber_body",
            KingpinOffset => "kingpin_offset",
            RollCentreLateral => "roll_centre_lateral",
            FvsaLength => "fvsa_length",
            FvsaHeight => "fvsa_height",
            SvsaLength => "svsa_length",
            SvsaHeight => "svsa_height",
            WheelCentreTravel => "wheel_centre_travel",
            Lca3Travel => "lca3_travel",
        }
    }

    /// A human label for tables; the anti-features are named for the axle.
    pub const fn label(self, axle: Axle) -> &'static str {
        use Characteristic::*;
        match (self, axle) {
            (AntiDrive, Axle::Rear) => "anti-squat",
            (AntiDrive, Axle::Front) => "anti-rise",
            (AntiBrake, Axle::Rear) => "anti-lift",
            (AntiBrake, Axle::Front) => "anti-dive",
            (Camber, _) => "camber",
            (Toe, _) => "toe (+ in)",
            (Caster, _) => "caster",
            (Kingpin, _) => "kingpin inclination",
            (CasterTrail, _) => "mechanical trail",
            (ScrubRadius, _) => "scrub radius",
            (RollCentreHeight, _) => "roll centre height",
            (HalfTrackChange, _) => "half-track change",
            (WheelbaseChange, _) => "wheelbase change",
            (Lca3FreeRadius, _) => "LCA3 free radius",
            (Uca3FreeRadius, _) => "UCA3 free radius",
            (Tr2FreeRadius, _) => "TR2 free radius",
            (Lca3WcnDistance, _) => "LCA3 to wheel-centre plane",
            (Uca3WcnDistance, _) => "UCA3 to wheel-centre plane",
            (Tr2WcnDistance, _) => "TR2 to wheel-centre plane",
            (CamberBody, _) => "camber to body",
            (KingpinOffset, _) => "kingpin offset at WCN",
            (RollCentreLateral, _) => "roll centre lateral",
            (FvsaLength, _) => "front-view swing arm",
            (FvsaHeight, _) => "front-view IC height",
            (SvsaLength, _) => "side-view swing arm",
            (SvsaHeight, _) => "side-view IC height",
            (WheelCentreTravel, _) => "wheel-centre travel",
            (Lca3Travel, _) => "LCA3 travel",
        }
    }

    /// The unit: `"deg"`, `"mm"` or `"%"`.
    pub const fn unit(self) -> &'static str {
        use Characteristic::*;
        match self {
            Camber | Toe | Caster | Kingpin | CamberBody => "deg",
            AntiDrive | AntiBrake => "%",
            _ => "mm",
        }
    }
}

impl fmt::Display for Characteristic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl FromStr for Characteristic {
    type Err = UnknownCharacteristic;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase().replace('-', "_");
        let norm = norm.replace("center", "centre");
        Characteristic::ALL
            .into_iter()
            .find(|c| c.key() == norm)
            .ok_or_else(|| UnknownCharacteristic(s.to_string()))
    }
}

impl Characteristics {
    /// The value of one characteristic; `None` where it is undefined (see the field docs).
    #[inline]
    pub fn get(&self, c: Characteristic) -> Option<f64> {
        use Characteristic::*;
        match c {
            Camber => Some(self.camber),
            Toe => Some(self.toe),
            Caster => Some(self.caster),
            Kingpin => Some(self.kingpin),
            CasterTrail => Some(self.caster_trail),
            ScrubRadius => Some(self.scrub_radius),
            RollCentreHeight => self.roll_centre_height,
            AntiDrive => self.anti_drive,
            AntiBrake => self.anti_brake,
            HalfTrackChange => Some(self.half_track_change),
            WheelbaseChange => Some(self.wheelbase_change),
            Lca3FreeRadius => Some(self.lca3_free_radius),
            Uca3FreeRadius => Some(self.uca3_free_radius),
            Tr2FreeRadius => Some(self.tr2_free_radius),
            Lca3WcnDistance => Some(self.lca3_wcn_distance),
            Uca3WcnDistance => Some(self.uca3_wcn_distance),
            Tr2WcnDistance => Some(self.tr2_wcn_distance),
            CamberBody => Some(self.camber_body),
            KingpinOffset => Some(self.kingpin_offset),
            RollCentreLateral => self.roll_centre_lateral,
            FvsaLength => self.fvsa_length,
            FvsaHeight => self.fvsa_height,
            SvsaLength => self.svsa_length,
            SvsaHeight => self.svsa_height,
            WheelCentreTravel => Some(self.wheel_centre_travel),
            Lca3Travel => Some(self.lca3_travel),
        }
    }

    /// `Ok(())` if every defined value is a finite number, else the first that is not, as
    /// [`PoseError::Undefined`] at `travel` and `steer` (never a NaN or an infinity
    /// passed on silently).
    ///
    /// [`PoseError::Undefined`]: hardpoint_kinematics::PoseError::Undefined
    #[inline]
    pub fn check(&self, travel: f64, steer: f64) -> Result<(), hardpoint_kinematics::PoseError> {
        // One sum of the fields on the fast path (a NaN or infinity makes it non-finite); the
        // search only when it is not finite.
        let o = |v: Option<f64>| v.unwrap_or(0.0);
        let sum = self.camber
            + self.toe
            + self.caster
            + self.kingpin
            + self.caster_trail
            + self.scrub_radius
            + o(self.roll_centre_height)
            + o(self.roll_centre_lateral)
            + o(self.anti_drive)
            + o(self.anti_brake)
            + self.half_track_change
            + self.wheelbase_change
            + self.lca3_free_radius
            + self.uca3_free_radius
            + self.tr2_free_radius
            + self.lca3_wcn_distance
            + self.uca3_wcn_distance
            + self.tr2_wcn_distance
            + self.camber_body
            + self.kingpin_offset
            + o(self.fvsa_length)
            + o(self.fvsa_height)
            + o(self.svsa_length)
            + o(self.svsa_height)
            + self.wheel_centre_travel
            + self.lca3_travel;
        if sum.is_finite() {
            return Ok(());
        }
        let bad = self
            .iter()
            .find(|(_, v)| v.is_some_and(|v| !v.is_finite()))
            .map_or("a characteristic", |(c, _)| c.key());
        Err(hardpoint_kinematics::PoseError::Undefined {
            characteristic: bad,
            travel,
            steer,
        })
    }

    /// `(characteristic, value)` for every characteristic, in table order.
    pub fn iter(&self) -> impl Iterator<Item = (Characteristic, Option<f64>)> + '_ {
        Characteristic::ALL.into_iter().map(|c| (c, self.get(c)))
    }
}
