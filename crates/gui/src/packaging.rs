//! The design check of the Analysis view's Packaging tab, computed by [`hardpoint_packaging`]:
//! every item of `hardpoint check` (joint misalignment, rim and link clearances, keep-out
//! volumes, chassis-side planes over the file's travel × rack grid), and what the 3D view
//! draws of it — each tube as wide as its outer diameter, each joint's housing, the keep-out
//! volumes and chassis-side planes translucent, the parts of failing items red.
//!
//! Nothing here measures a distance or an angle: the numbers are the library's [`Report`],
//! and the tubes, joints and volumes are the library's [`Layout`](hardpoint_packaging::layout::Layout)
//! placed by [`Packaging::place`] at the current position.

use crate::document::Model;
use crate::scene::{P3, Prim, ToDisplay, circle, colors, dashed, fade, seg};
use eframe::egui::Color32;
use hardpoint_characteristics::display::fixed;
use hardpoint_kinematics::{Point, Side};
use hardpoint_loads::Member;
use hardpoint_packaging::distance::Shape;
use hardpoint_packaging::layout::{Placed, slot_name};
use hardpoint_packaging::{Item, Packaging, Report};
use std::collections::BTreeSet;

/// Colour of a failing item's parts (table and 3D view).
pub const FAIL: Color32 = Color32::from_rgb(255, 60, 50);
/// Colour of a passing item in the table.
pub const PASS: Color32 = Color32::from_rgb(139, 226, 139);
/// Colour of the keep-out volumes.
pub const KEEP_OUT: Color32 = Color32::from_rgb(120, 170, 255);
/// Colour of the chassis-side planes.
pub const CHASSIS_SIDE: Color32 = Color32::from_rgb(230, 200, 120);
/// Colour of the joints' housings.
pub const HOUSING: Color32 = Color32::from_rgb(200, 200, 210);

/// Opacity of a passing tube drawn at its diameter.
const TUBE_ALPHA: f32 = 0.35;
/// Opacity of a volume's faces.
const FACE_ALPHA: f32 = 0.12;
/// Half the side of the square a plane is drawn as (mm).
const PLANE_HALF: f64 = 450.0;

/// `model`'s corner prepared for its check: its `[packaging]` section (or the library's
/// defaults) and its `[members]` tubes; the library's message when they cannot be used.
pub fn prepare(model: &Model) -> Result<Packaging, String> {
    Packaging::new(&model.susp).map_err(|e| e.to_string())
}

/// Every item of the check of `model` over its grid, or the library's message why there is
/// none (a wrong `[packaging]` entry, a pose of the grid that does not assemble).
pub fn check(model: &Model) -> Result<Report, String> {
    prepare(model)?.check().map_err(|e| e.to_string())
}

/// Whether `model`'s file has a `[packaging]` section (else the check uses the library's
/// defaults).
pub fn has_section(model: &Model) -> bool {
    model.susp.load_tables.contains_key("packaging")
}

/// The row label of an item: its check and parts, `misalignment LCA3`,
/// `link_clearance LCA_front / tie_rod`.
pub fn item_label(item: &Item) -> String {
    format!("{} {}", item.check.key(), item.parts.join(" / "))
}

/// A worst value as the table shows it (two decimals, as `hardpoint check`).
pub fn worst_text(item: &Item) -> String {
    fixed(item.worst, 2)
}

/// A limit as the table shows it (one decimal, as `hardpoint check`).
pub fn limit_text(item: &Item) -> String {
    fixed(item.limit, 1)
}

/// A margin as the Optimise view shows it (four decimals, as `hardpoint optimize`).
pub fn margin_text(margin: f64) -> String {
    fixed(margin, 4)
}

/// The order the table lists the items in: the failing ones first, each group in the
/// report's order.
pub fn table_order(report: &Report) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..report.items.len()).collect();
    idx.sort_by_key(|&i| report.items[i].pass);
    idx
}

/// The names of the parts of the failing items of `report` (joints, tubes by their member
/// key, volumes and planes by name, points).
pub fn failing_parts(report: &Report) -> BTreeSet<String> {
    report
        .items
        .iter()
        .filter(|i| !i.pass)
        .flat_map(|i| i.parts.iter().filter(|p| !p.is_empty()).cloned())
        .collect()
}

/// The colour of a tube of `member` (that of its member in the scene).
pub fn tube_color(member: Member) -> Color32 {
    match member {
        Member::LcaFront | Member::LcaRear => colors::LOWER,
        Member::UcaFront | Member::UcaRear => colors::UPPER,
        Member::TieRod => colors::TIE_ROD,
        Member::Rod => colors::ROD,
        Member::Damper => colors::DAMPER,
        Member::DropLink => colors::BAR,
    }
}

/// What the 3D view draws of `packaging` with its parts at `placed` (a corner on `side`):
/// each tube at its outer diameter, each joint's housing, each keep-out volume and
/// chassis-side plane translucent about `centre` (corner frame: where a plane's square is
/// drawn), and the parts of the failing items of `report` red.
pub fn prims(
    packaging: &Packaging,
    placed: &Placed,
    report: Option<&Report>,
    side: Side,
    centre: &Point,
) -> Vec<Prim> {
    let to = ToDisplay::new(side);
    let failing = report.map(failing_parts).unwrap_or_default();
    let fails = |name: &str| failing.contains(name);
    let layout = packaging.layout();
    let at = &placed.at;
    let mut out = vec![];
    for t in &layout.tubes {
        let bad = fails(t.member.key());
        let color = if bad {
            fade(FAIL, 0.75)
        } else {
            fade(tube_color(t.member), TUBE_ALPHA)
        };
        out.push(Prim::Tube {
            a: to.this(&at[t.ends[0]]),
            b: to.this(&at[t.ends[1]]),
            radius: t.radius,
            color,
        });
    }
    for j in &layout.joints {
        let bad = fails(slot_name(j.slot));
        let (fill, stroke) = if bad {
            (fade(FAIL, 0.5), FAIL)
        } else {
            (fade(HOUSING, 0.15), fade(HOUSING, 0.5))
        };
        out.push(Prim::Ball {
            centre: to.this(&at[j.slot]),
            radius: j.housing_radius,
            fill,
            stroke,
        });
    }
    // A failing point (a chassis-side or keep-out item's worst part) that is no joint.
    for (s, p) in at.iter().enumerate() {
        let name = slot_name(s);
        if layout.present[s] && fails(name) && !layout.joints.iter().any(|j| j.slot == s) {
            out.push(Prim::Ball {
                centre: to.this(p),
                radius: 6.0,
                fill: fade(FAIL, 0.6),
                stroke: FAIL,
            });
        }
    }
    let spec = packaging.spec();
    for k in &spec.keep_out {
        let color = if fails(&k.name) { FAIL } else { KEEP_OUT };
        volume(&mut out, &k.shape, color, centre, &to);
    }
    for c in &spec.chassis_side {
        let color = if fails(&c.name) { FAIL } else { CHASSIS_SIDE };
        plane(&mut out, &c.point, &c.normal, color, centre, &to, true);
    }
    out
}

/// A keep-out volume: its faces translucent, its edges solid.
fn volume(out: &mut Vec<Prim>, shape: &Shape, color: Color32, centre: &Point, to: &ToDisplay) {
    match shape {
        Shape::Box { min, max } => {
            let c = |i: usize| {
                to.this(&Point::new(
                    if i & 1 == 0 { min.x } else { max.x },
                    if i & 2 == 0 { min.y } else { max.y },
                    if i & 4 == 0 { min.z } else { max.z },
                ))
            };
            let faces = [
                [0, 1, 3, 2],
                [4, 5, 7, 6],
                [0, 1, 5, 4],
                [2, 3, 7, 6],
                [0, 2, 6, 4],
                [1, 3, 7, 5],
            ];
            for f in faces {
                out.push(Prim::Fill {
                    pts: f.iter().map(|&i| c(i)).collect(),
                    color: fade(color, FACE_ALPHA),
                });
            }
            for (i, j) in [
                (0, 1),
                (2, 3),
                (4, 5),
                (6, 7),
                (0, 2),
                (1, 3),
                (4, 6),
                (5, 7),
                (0, 4),
                (1, 5),
                (2, 6),
                (3, 7),
            ] {
                seg(out, c(i), c(j), fade(color, 0.8), 1.5);
            }
        }
        Shape::Cylinder { a, b, radius } => {
            let axis = (b - a).normalize();
            let n = 24;
            let ends = [circle(*a, axis, *radius, n), circle(*b, axis, *radius, n)];
            for k in 0..n {
                let l = (k + 1) % n;
                out.push(Prim::Fill {
                    pts: vec![
                        to.this(&ends[0][k]),
                        to.this(&ends[0][l]),
                        to.this(&ends[1][l]),
                        to.this(&ends[1][k]),
                    ],
                    color: fade(color, FACE_ALPHA),
                });
                for e in &ends {
                    seg(out, to.this(&e[k]), to.this(&e[l]), fade(color, 0.8), 1.5);
                }
            }
            for e in &ends {
                out.push(Prim::Fill {
                    pts: e.iter().map(|p| to.this(p)).collect(),
                    color: fade(color, FACE_ALPHA),
                });
            }
            for k in (0..n).step_by(n / 4) {
                seg(
                    out,
                    to.this(&ends[0][k]),
                    to.this(&ends[1][k]),
                    fade(color, 0.8),
                    1.5,
                );
            }
        }
        Shape::Plane { point, normal } => plane(out, point, normal, color, centre, to, false),
    }
}

/// A plane through `point` with the unit `normal` (into a keep-out volume, or away from the
/// chassis): a translucent square about the foot of `centre` on it, its outline (dashed for a
/// chassis-side plane) and a short line along the normal.
fn plane(
    out: &mut Vec<Prim>,
    point: &Point,
    normal: &Point,
    color: Color32,
    centre: &Point,
    to: &ToDisplay,
    dashes: bool,
) {
    let foot = centre - normal * (centre - point).dot(normal);
    let helper = if normal.z.abs() < 0.9 {
        Point::z()
    } else {
        Point::x()
    };
    let u = normal.cross(&helper).normalize();
    let v = normal.cross(&u);
    let h = PLANE_HALF;
    let corners: Vec<P3> = [(-h, -h), (h, -h), (h, h), (-h, h)]
        .iter()
        .map(|&(s, t)| to.this(&(foot + u * s + v * t)))
        .collect();
    out.push(Prim::Fill {
        pts: corners.clone(),
        color: fade(color, FACE_ALPHA),
    });
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        if dashes {
            dashed(out, a, b, fade(color, 0.8), 1.5);
        } else {
            seg(out, a, b, fade(color, 0.8), 1.5);
        }
    }
    seg(
        out,
        to.this(&foot),
        to.this(&(foot + normal * 60.0)),
        fade(color, 0.9),
        2.0,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::Document;

    #[test]
    fn the_tubes_are_drawn_at_the_layout_radii_and_the_volumes_are_in_the_scene() {
        let doc = Document::example();
        let p = prepare(&doc.model).unwrap();
        let report = check(&doc.model).unwrap();
        let placed = p.place(0.0, 0.0).unwrap();
        let prims = prims(&p, &placed, Some(&report), doc.model.side, &Point::zeros());
        let tubes: Vec<f64> = prims
            .iter()
            .filter_map(|q| match q {
                Prim::Tube { radius, .. } => Some(*radius),
                _ => None,
            })
            .collect();
        let want: Vec<f64> = p.layout().tubes.iter().map(|t| t.radius).collect();
        assert_eq!(tubes, want);
        // The ground-clearance plane and the chassis-side plane: a square each.
        let squares = prims
            .iter()
            .filter(|q| matches!(q, Prim::Fill { pts, .. } if pts.len() == 4))
            .count();
        assert_eq!(squares, 2);
        // The example fails items (README): some of its parts are red.
        assert!(!report.pass());
        let red = prims.iter().any(|q| match q {
            Prim::Tube { color, .. } => *color == fade(FAIL, 0.75),
            Prim::Ball { stroke, .. } => *stroke == FAIL,
            _ => false,
        });
        assert!(red);
    }
}
