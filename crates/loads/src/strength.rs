//! Tube strength of the members: yield and Euler buckling safety factors.
//!
//! Each member is a round tube, pin-ended (the joints carry no moment): its yield factor is
//! `σ_y · A / |F|`, and in compression its buckling factor is `π² E I / (L² |F|)` (Euler,
//! pinned–pinned, the effective length the distance between the joints). The defaults are
//! the tubes FS teams weld wishbones from: 4130 steel (E = 205 GPa, yield 460 MPa normalised),
//! 15.875 × 0.889 mm (5/8" × 0.035") for the wishbone legs, 12.7 × 0.889 mm (1/2" × 0.035")
//! for the tie rod, the rod and the drop link. The spring-damper is not a tube and gets none.
//!
//! ```toml
//! [members.tie_rod]        # any member key; every field optional
//! outer_diameter = 12.7    # mm
//! wall = 1.25              # mm
//! youngs_modulus = 205000  # MPa (N/mm²)
//! yield_strength = 460     # MPa
//! ```

use crate::case::CaseError;
use crate::statics::{Member, MemberForce};
use hardpoint_kinematics::Suspension;
use serde::Deserialize;
use std::f64::consts::PI;

/// The safety factor a member should reach in every case.
pub const TARGET_FACTOR: f64 = 2.0;

/// A round tube of one material (mm, MPa).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tube {
    /// Outer diameter (mm).
    pub outer_diameter: f64,
    /// Wall thickness (mm).
    pub wall: f64,
    /// Young's modulus (MPa).
    pub youngs_modulus: f64,
    /// Yield strength (MPa).
    pub yield_strength: f64,
}

impl Tube {
    /// 4130 steel, 15.875 × 0.889 mm.
    pub const WISHBONE: Tube = Tube {
        outer_diameter: 15.875,
        wall: 0.889,
        youngs_modulus: 205_000.0,
        yield_strength: 460.0,
    };
    /// 4130 steel, 12.7 × 0.889 mm.
    pub const LINK: Tube = Tube {
        outer_diameter: 12.7,
        wall: 0.889,
        ..Tube::WISHBONE
    };

    /// Cross-section area (mm²).
    pub fn area(&self) -> f64 {
        let (ro, ri) = self.radii();
        PI * (ro * ro - ri * ri)
    }

    /// Second moment of area (mm⁴).
    pub fn second_moment(&self) -> f64 {
        let (ro, ri) = self.radii();
        PI / 4.0 * (ro.powi(4) - ri.powi(4))
    }

    fn radii(&self) -> (f64, f64) {
        let ro = self.outer_diameter / 2.0;
        (ro, (ro - self.wall).max(0.0))
    }

    /// The default tube of a member (`None` for the spring-damper).
    pub fn default_for(m: Member) -> Option<Tube> {
        match m {
            Member::LcaFront | Member::LcaRear | Member::UcaFront | Member::UcaRear => {
                Some(Tube::WISHBONE)
            }
            Member::TieRod | Member::Rod | Member::DropLink => Some(Tube::LINK),
            Member::Damper => None,
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTube {
    outer_diameter: Option<f64>,
    wall: Option<f64>,
    youngs_modulus: Option<f64>,
    yield_strength: Option<f64>,
}

/// The tube of every member: the defaults with the file's `[members]` overrides.
pub fn tubes(susp: &Suspension) -> Result<Vec<(Member, Tube)>, CaseError> {
    let table = susp.load_tables.get("members").and_then(|v| v.as_table());
    if let Some(t) = table
        && let Some(k) = t
            .keys()
            .find(|k| !Member::ALL.iter().any(|m| m.key() == k.as_str()))
    {
        return Err(CaseError {
            key: format!("members.{k}"),
            message: format!(
                "unknown member; known: {}",
                Member::ALL.map(|m| m.key()).join(", ")
            ),
        });
    }
    let mut out = vec![];
    for m in Member::ALL {
        let Some(mut tube) = Tube::default_for(m) else {
            continue;
        };
        if let Some(v) = table.and_then(|t| t.get(m.key())) {
            let raw: RawTube = v
                .clone()
                .try_into()
                .map_err(|e: toml::de::Error| CaseError {
                    key: format!("members.{m}"),
                    message: e.message().trim().to_string(),
                })?;
            let set = |x: Option<f64>, into: &mut f64, name: &str| -> Result<(), CaseError> {
                if let Some(x) = x {
                    if !(x.is_finite() && x > 0.0) {
                        return Err(CaseError {
                            key: format!("members.{m}.{name}"),
                            message: format!("must be a positive number, got {x}"),
                        });
                    }
                    *into = x;
                }
                Ok(())
            };
            set(
                raw.outer_diameter,
                &mut tube.outer_diameter,
                "outer_diameter",
            )?;
            set(raw.wall, &mut tube.wall, "wall")?;
            set(
                raw.youngs_modulus,
                &mut tube.youngs_modulus,
                "youngs_modulus",
            )?;
            set(
                raw.yield_strength,
                &mut tube.yield_strength,
                "yield_strength",
            )?;
            if tube.wall * 2.0 > tube.outer_diameter {
                return Err(CaseError {
                    key: format!("members.{m}.wall"),
                    message: format!(
                        "a wall of {} mm is more than the radius of a {} mm tube",
                        tube.wall, tube.outer_diameter
                    ),
                });
            }
        }
        out.push((m, tube));
    }
    Ok(out)
}

/// A member's safety factors in one case: `None` where the load does not threaten it (no
/// force; no buckling in tension).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Safety {
    /// Yield: σ_y A / |F|.
    pub yield_factor: Option<f64>,
    /// Euler buckling (compression only): π² E I / (L² |F|).
    pub buckling_factor: Option<f64>,
}

impl Safety {
    /// The factors of `tube` under `force`.
    pub fn of(tube: &Tube, force: &MemberForce) -> Safety {
        let f = force.axial.abs();
        let length = (force.b - force.a).norm();
        let positive = |x: f64| (x.is_finite() && f > 0.0).then_some(x);
        Safety {
            yield_factor: positive(tube.yield_strength * tube.area() / f),
            buckling_factor: (force.axial < 0.0)
                .then(|| {
                    PI * PI * tube.youngs_modulus * tube.second_moment() / (length * length * f)
                })
                .and_then(positive),
        }
    }

    /// The smaller factor.
    pub fn min(&self) -> Option<f64> {
        match (self.yield_factor, self.buckling_factor) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}
