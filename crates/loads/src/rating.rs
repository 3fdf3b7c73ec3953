//! Rated loads of the rod ends and bearings: an optional `rated_load` per member, and the load
//! its bearing carries in a case.
//!
//! ```toml
//! [members.UCA_front]
//! rated_load = 12000.0     # N: the rod end's (or bearing's) rated radial load
//! ```
//!
//! The rating is of the member's end joint (a rod end or spherical bearing, loaded radially):
//! * on a **two-force link** (tie rod, rod, spring-damper, drop link) both ends carry the link's
//!   axial force, so the bearing load is `|axial|`;
//! * on a **wishbone leg** it is the bearing at the leg's chassis pivot (LCA1, LCA2, UCA1,
//!   UCA2), and the bearing load is the magnitude of that pivot's reaction, `|R|`. For a leg of
//!   an arm that carries nothing but its ball joint the reaction lies along the leg, so this
//!   is `|axial|`; for a leg of an arm with a mount (`bends`) the reaction also has a component
//!   across the leg, which the bearing carries too, so `|R| ≥ |axial|`.
//!
//! The outboard ball joints (LCA3, UCA3) are shared by two legs and are not rated here.
//!
//! The factor is `rated_load / bearing load` ([`crate::Safety::rated_factor`]); it counts in
//! the member's smallest factor ([`crate::Safety::min`]) like the tube's yield and buckling.

use crate::case::CaseError;
use crate::statics::{Forces, Member};
use hardpoint_kinematics::Suspension;

/// The key of the rated load in a `[members.NAME]` table.
pub const KEY: &str = "rated_load";

/// The members with a `rated_load` in the file's `[members]` tables (N), in [`Member::ALL`]
/// order. A value that is not a positive finite number is an error naming the member and key.
pub fn ratings(susp: &Suspension) -> Result<Vec<(Member, f64)>, CaseError> {
    let Some(table) = susp.load_tables.get("members").and_then(|v| v.as_table()) else {
        return Ok(vec![]);
    };
    let mut out = vec![];
    for m in Member::ALL {
        let Some(v) = table
            .get(m.key())
            .and_then(|t| t.as_table())
            .and_then(|t| t.get(KEY))
        else {
            continue;
        };
        let key = format!("members.{m}.{KEY}");
        let x = match v {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(i) => *i as f64,
            other => {
                return Err(CaseError {
                    key,
                    message: format!("must be a number (N), got a {}: {other}", other.type_str()),
                });
            }
        };
        if !(x.is_finite() && x > 0.0) {
            return Err(CaseError {
                key,
                message: format!("must be a positive number (N), got {x}"),
            });
        }
        out.push((m, x));
    }
    Ok(out)
}

/// The load (N, ≥ 0) the rated bearing of `member` carries in `forces` (see the module docs):
/// the pivot reaction's magnitude for a wishbone leg, `|axial|` for a link; `None` when the
/// corner has no such member.
pub fn bearing_load(forces: &Forces, member: Member) -> Option<f64> {
    let f = forces.get(member)?;
    Some(match member {
        Member::LcaFront => forces.lca_pivots[0].norm(),
        Member::LcaRear => forces.lca_pivots[1].norm(),
        Member::UcaFront => forces.uca_pivots[0].norm(),
        Member::UcaRear => forces.uca_pivots[1].norm(),
        Member::TieRod | Member::Rod | Member::Damper | Member::DropLink => f.axial.abs(),
    })
}
