//! The checks an imported corner passes before it is written: the mistakes a CAD table makes
//! most often (an axis the wrong way, names swapped, the wrong side), each with a message
//! saying what to change. All are made in the corner frame (x forward, y outboard, z up).

use crate::import::ImportError;
use hardpoint_characteristics::Analyser;
use hardpoint_characteristics::display::fixed;
use hardpoint_kinematics::{Hardpoint, Suspension};

/// Swapped ball joints or arms, a reversed forward axis, a wheel centre on the other side
/// of the car from the base's, or inboard of the arms' pivots. Each is an error.
pub fn before_writing(s: &Suspension, base: Option<&Suspension>) -> Result<(), ImportError> {
    use Hardpoint::*;
    let bad = |m: String| Err(ImportError::Check(m));
    let side = s
        .side()
        .map_err(|e| ImportError::Check(format!("WCN: {e}")))?;
    if let Some(b) = base
        && let Ok(bs) = b.side()
        && bs != side
    {
        return bad(format!(
            "the wheel centre WCN is on the {side} of the car (y = {} in {}), the base corner on the {bs}: give --mirror to mirror the table onto the base's side, or check the lateral axis (--map, --frame)",
            fixed(s.hardpoints[Wcn].y, 2),
            s.frame
        ));
    }
    let hp = s
        .corner_hardpoints()
        .map_err(|e| ImportError::Check(e.to_string()))?;
    let pivots = [Lca1, Lca2, Uca1, Uca2];
    let inner = pivots
        .iter()
        .map(|h| hp[*h].y)
        .fold(f64::NEG_INFINITY, f64::max);
    if hp[Wcn].y <= inner {
        return bad(format!(
            "the wheel centre WCN is {} mm inboard of the arms' inner pivots: the lateral axis or the origin looks wrong (the origin must be on the car's centreline; check --map, --frame)",
            fixed(inner - hp[Wcn].y, 1)
        ));
    }
    if hp[Uca3].z < hp[Lca3].z {
        return bad(format!(
            "UCA3 (upper ball joint) is {} mm below LCA3 (lower ball joint): upper and lower look swapped; check the names (--name) or the vertical axis (--map, --frame)",
            fixed(hp[Lca3].z - hp[Uca3].z, 1)
        ));
    }
    let mid = |a: Hardpoint, b: Hardpoint| (hp[a].z + hp[b].z) / 2.0;
    if mid(Uca1, Uca2) < mid(Lca1, Lca2) {
        return bad(format!(
            "the upper arm's pivots UCA1, UCA2 are {} mm below the lower arm's LCA1, LCA2: upper and lower look swapped; check the names (--name) or the vertical axis (--map, --frame)",
            fixed(mid(Lca1, Lca2) - mid(Uca1, Uca2), 1)
        ));
    }
    let lca = hp[Lca1].x < hp[Lca2].x;
    let uca = hp[Uca1].x < hp[Uca2].x;
    if lca && uca {
        return bad(format!(
            "the front pivots LCA1, UCA1 are behind the rear pivots LCA2, UCA2 (by {} and {} mm): the forward axis looks reversed (check --map, --frame) or front and rear are swapped in the names",
            fixed(hp[Lca2].x - hp[Lca1].x, 1),
            fixed(hp[Uca2].x - hp[Uca1].x, 1)
        ));
    }
    for (on, (a, b)) in [(lca, (Lca1, Lca2)), (uca, (Uca1, Uca2))] {
        if on {
            return bad(format!(
                "{a} (front pivot) is {} mm behind {b} (rear pivot): front and rear look swapped in the names (--name)",
                fixed(hp[b].x - hp[a].x, 1)
            ));
        }
    }
    Ok(())
}

/// Warnings on a corner that loaded: negative caster (a sign of a reversed forward axis) and
/// a corner that does not solve at ± its analysis travel.
pub fn after_loading(s: &Suspension) -> Vec<String> {
    let mut w = Vec::new();
    let a = match Analyser::new(s) {
        Ok(a) => a,
        Err(e) => return vec![format!("the corner cannot be analysed: {e}")],
    };
    let (travel, mode, at) = (s.analysis.travel, s.analysis.mode, s.analysis.travel_at);
    match a.position(0.0, 0.0, mode, at) {
        Ok(p) if p.characteristics.caster < 0.0 => w.push(format!(
            "the caster is {} deg: negative caster usually means a reversed forward axis (check --map, --frame)",
            fixed(p.characteristics.caster, 2)
        )),
        Ok(_) => {}
        Err(e) => w.push(format!("the reference position does not solve: {e}")),
    }
    for t in [-travel, travel] {
        if let Err(e) = a.position(t, 0.0, mode, at) {
            w.push(format!(
                "the corner does not reach {} mm of travel: {e}",
                fixed(t, 1)
            ));
        }
    }
    w
}
