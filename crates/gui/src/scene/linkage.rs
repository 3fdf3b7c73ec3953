//! The actuation and the anti-roll bar in the 3D scene: push- or pullrod, rocker (a plate
//! through its link ends and its axis), spring-damper, drop link, bar lever and the bar
//! across the car.

use super::{Marker, P3, Prim, colors, dashed, fade, seg};
use eframe::egui::Color32;
use hardpoint_kinematics::{Linkage, LinkagePose, Point};

/// The point of the line through `pivot` along the unit `axis` nearest to `p`.
fn foot(pivot: &Point, axis: &Point, p: &Point) -> Point {
    pivot + axis * (p - pivot).dot(axis)
}

/// Draws one side's linkage `parts` (corner frame, mapped by `map`) with opacity `alpha`.
pub fn draw(
    linkage: &Linkage,
    parts: &LinkagePose,
    map: &dyn Fn(&Point) -> P3,
    alpha: f32,
    prims: &mut Vec<Prim>,
) {
    if let Some(s) = &parts.spring {
        if let (Some(rod), Some((pivot, axis))) = (&s.rod, linkage.rocker_axis()) {
            seg(
                prims,
                map(&rod.pr1),
                map(&rod.pr2),
                fade(colors::ROD, alpha),
                3.0,
            );
            // The rocker: a plate from its axis to each link end on it.
            let mut ends = vec![rod.pr2, s.dm1];
            if let Some(b) = &parts.bar
                && linkage.bar_on_rocker()
            {
                ends.push(b.ar1);
            }
            let feet: Vec<Point> = ends.iter().map(|e| foot(&pivot, &axis, e)).collect();
            let hub = feet.iter().sum::<Point>() / feet.len() as f64;
            let mut plate = vec![map(&hub)];
            plate.extend(ends.iter().map(map));
            prims.push(Prim::Fill {
                pts: plate,
                color: fade(colors::ROCKER, 0.35 * alpha),
            });
            for e in &ends {
                seg(prims, map(&hub), map(e), fade(colors::ROCKER, alpha), 2.5);
            }
            let half = 25.0;
            dashed(
                prims,
                map(&(hub - axis * half)),
                map(&(hub + axis * half)),
                fade(colors::ROCKER, 0.8 * alpha),
                1.5,
            );
        }
        seg(
            prims,
            map(&s.dm1),
            map(&s.dm2),
            fade(colors::DAMPER, alpha),
            4.5,
        );
    }
    if let (Some(b), Some((pivot, axis))) = (&parts.bar, linkage.bar_axis()) {
        seg(
            prims,
            map(&b.ar1),
            map(&b.ar2),
            fade(colors::BAR, alpha),
            2.0,
        );
        let lever = foot(&pivot, &axis, &b.ar2);
        seg(
            prims,
            map(&lever),
            map(&b.ar2),
            fade(colors::BAR, alpha),
            3.0,
        );
    }
}

/// The bar's tube across the car: from this side's lever to the opposite side's (`map_this`
/// and `map_other` map each corner's own frame).
pub fn draw_bar_tube(
    linkage: &Linkage,
    this: &LinkagePose,
    map_this: &dyn Fn(&Point) -> P3,
    map_other: &dyn Fn(&Point) -> P3,
    prims: &mut Vec<Prim>,
) {
    if let (Some(b), Some((pivot, axis))) = (&this.bar, linkage.bar_axis()) {
        let lever = foot(&pivot, &axis, &b.ar2);
        seg(prims, map_this(&lever), map_other(&lever), colors::BAR, 3.5);
    }
}

/// Hoverable markers of the modelled side's linkage points (`file` maps to the file frame).
pub fn markers(
    parts: &LinkagePose,
    map: &dyn Fn(&Point) -> P3,
    file: &dyn Fn(&Point) -> P3,
) -> Vec<Marker> {
    let mut points: Vec<(&str, &str, Point, Color32)> = vec![];
    if let Some(s) = &parts.spring {
        if let Some(rod) = &s.rod {
            points.push(("PR1", "rod outer end", rod.pr1, colors::ROD));
            points.push(("PR2", "rod inner end, on the rocker", rod.pr2, colors::ROD));
        }
        points.push(("DM1", "spring-damper end (moving)", s.dm1, colors::DAMPER));
        points.push((
            "DM2",
            "spring-damper end on the chassis",
            s.dm2,
            colors::DAMPER,
        ));
    }
    if let Some(b) = &parts.bar {
        points.push(("AR1", "drop-link end on its body", b.ar1, colors::BAR));
        points.push((
            "AR2",
            "drop-link end on the bar's lever",
            b.ar2,
            colors::BAR,
        ));
    }
    points
        .into_iter()
        .map(|(name, description, p, color)| Marker {
            pos: map(&p),
            name: name.into(),
            description: description.into(),
            file: file(&p),
            hardpoint: None,
            opposite: false,
            color,
        })
        .collect()
}
