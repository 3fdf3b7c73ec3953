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
//! rated_load = 12000       # N, optional: the end bearing's rated load (see `rating`)
//! ```
//!
//! The spring-damper's table takes only `rated_load`.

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
    /// Read and checked by [`crate::rating::ratings`].
    #[serde(rename = "rated_load")]
    _rated_load: Option<toml::Value>,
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
            // Not a tube: a key other than the rated load would be silently ignored.
            if let Some(v) = table.and_then(|t| t.get(m.key()))
                && !v.is_table()
            {
                return Err(CaseError {
                    key: format!("members.{m}"),
                    message: format!("expected a table, got a {}", v.type_str()),
                });
            }
            if let Some(k) = table
                .and_then(|t| t.get(m.key()))
                .and_then(|v| v.as_table())
                .and_then(|t| t.keys().find(|k| k.as_str() != crate::rating::KEY))
            {
                return Err(CaseError {
                    key: format!("members.{m}.{k}"),
                    message: format!(
                        "the {m} is not a tube: its table takes only {}",
                        crate::rating::KEY
                    ),
                });
            }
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

/// What a tube's factors need of it, computed once per tube: its yield force `σ_y · A` (N)
/// and its bending stiffness times π², `π² E I` (N·mm²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Section {
    yield_force: f64,
    euler: f64,
}

impl Section {
    pub(crate) fn of(tube: &Tube) -> Section {
        Section {
            yield_force: tube.yield_strength * tube.area(),
            euler: PI * PI * tube.youngs_modulus * tube.second_moment(),
        }
    }

    /// The yield and (in compression) buckling factors under `force` (see the module docs).
    pub(crate) fn safety(&self, force: &MemberForce) -> Safety {
        let f = force.axial.abs();
        let positive = |x: f64| (x.is_finite() && f > 0.0).then_some(x);
        Safety {
            yield_factor: positive(self.yield_force / f),
            buckling_factor: (force.axial < 0.0)
                .then(|| self.euler / ((force.b - force.a).norm_squared() * f))
                .and_then(positive),
            rated_factor: None,
        }
    }
}

/// Which of a member's safety factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Factor {
    /// [`Safety::yield_factor`].
    Yield,
    /// [`Safety::buckling_factor`].
    Buckling,
    /// [`Safety::rated_factor`].
    Rated,
}

impl Factor {
    /// Its name in tables and JSON: `yield`, `buckling`, `rated`.
    pub const fn key(self) -> &'static str {
        match self {
            Factor::Yield => "yield",
            Factor::Buckling => "buckling",
            Factor::Rated => "rated",
        }
    }
}

/// A member's safety factors in one case (dimensionless): `None` where the load does not
/// threaten it (no force; no buckling in tension; no tube; no rated load given).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Safety {
    /// Yield of the tube: σ_y A / |F|.
    pub yield_factor: Option<f64>,
    /// Euler buckling of the tube (compression only): π² E I / (L² |F|).
    pub buckling_factor: Option<f64>,
    /// The end bearing's rated load over the load it carries (the `[members.NAME]
    /// rated_load`; the bearing load is defined in [`crate::rating`]).
    pub rated_factor: Option<f64>,
}

impl Safety {
    /// The factors of `tube` under `force`.
    pub fn of(tube: &Tube, force: &MemberForce) -> Safety {
        Section::of(tube).safety(force)
    }

    /// These factors with the rated one: `rated_load` (N) over `bearing_load` (N; `None`
    /// when it is zero).
    pub fn with_rating(self, rated_load: f64, bearing_load: f64) -> Safety {
        let x = rated_load / bearing_load;
        Safety {
            rated_factor: (x.is_finite() && bearing_load > 0.0).then_some(x),
            ..self
        }
    }

    /// The smallest factor (yield, buckling or rated) and which it is; on a tie the first of
    /// yield, buckling, rated.
    pub fn governing(&self) -> Option<(Factor, f64)> {
        [
            (Factor::Yield, self.yield_factor),
            (Factor::Buckling, self.buckling_factor),
            (Factor::Rated, self.rated_factor),
        ]
        .into_iter()
        .filter_map(|(k, x)| Some((k, x?)))
        .reduce(|a, b| if b.1 < a.1 { b } else { a })
    }

    /// The smallest factor (yield, buckling or rated).
    pub fn min(&self) -> Option<f64> {
        self.governing().map(|(_, x)| x)
    }
}
