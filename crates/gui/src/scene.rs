//! The 3D scene of a solved position: wishbones, tie rod, upright, wheel, kingpin axis, ground,
//! instant centres, the opposite corner — as display-frame primitives for [`crate::view3d`].
//!
//! The display frame is ISO 8855 (x forward, y left, z up, mm), whatever the file's frame, so
//! the camera presets mean the same for every file. Coordinates shown to the user are in the
//! file's frame.
//!
//! Points come from the library's pose; the only geometry here is for drawing (circles of the
//! wheel, where the kingpin axis meets the ground plane of the pose, the instant centres placed
//! from the library's swing-arm lengths and heights).

use crate::analysis::Current;
use crate::document::Model;
use eframe::egui::Color32;
use hardpoint_kinematics::{Hardpoint, Mode, Point, Pose, Side};

/// Colours of the members (chosen to be told apart on the dark background and by most
/// colour-blind users: blue / orange / violet / yellow / teal).
pub mod colors {
    use eframe::egui::Color32;
    /// Lower wishbone.
    pub const LOWER: Color32 = Color32::from_rgb(78, 155, 245);
    /// Upper wishbone.
    pub const UPPER: Color32 = Color32::from_rgb(245, 166, 35);
    /// Tie rod.
    pub const TIE_ROD: Color32 = Color32::from_rgb(199, 125, 255);
    /// Upright.
    pub const UPRIGHT: Color32 = Color32::from_rgb(242, 209, 75);
    /// Kingpin axis.
    pub const KINGPIN: Color32 = Color32::from_rgb(255, 90, 90);
    /// Tyre outline.
    pub const TYRE: Color32 = Color32::from_rgb(170, 176, 184);
    /// Rim (inner radius).
    pub const RIM: Color32 = Color32::from_rgb(95, 211, 198);
    /// Contact patch.
    pub const CONTACT: Color32 = Color32::from_rgb(255, 255, 255);
    /// Ground grid.
    pub const GROUND: Color32 = Color32::from_rgb(70, 80, 96);
    /// Instant centres.
    pub const IC: Color32 = Color32::from_rgb(139, 226, 139);
    /// Roll centre.
    pub const RC: Color32 = Color32::from_rgb(255, 102, 204);
    /// Selected point.
    pub const SELECTED: Color32 = Color32::from_rgb(255, 225, 77);
    /// Background of the view.
    pub const BACKGROUND: Color32 = Color32::from_rgb(30, 34, 42);
    /// Push- or pullrod.
    pub const ROD: Color32 = Color32::from_rgb(255, 150, 110);
    /// Rocker (bellcrank).
    pub const ROCKER: Color32 = Color32::from_rgb(205, 165, 115);
    /// Spring-damper.
    pub const DAMPER: Color32 = Color32::from_rgb(235, 235, 235);
    /// Anti-roll bar and its drop links.
    pub const BAR: Color32 = Color32::from_rgb(160, 200, 90);
}

pub(crate) mod linkage;

/// A 3D point in the display frame (mm).
pub type P3 = Point;

/// What can be drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum Prim {
    /// A straight line.
    Segment {
        /// Ends.
        a: P3,
        /// Ends.
        b: P3,
        /// Colour.
        color: Color32,
        /// Width (px).
        width: f32,
        /// Dashed.
        dashed: bool,
    },
    /// A filled convex polygon.
    Fill {
        /// Corners.
        pts: Vec<P3>,
        /// Colour (with alpha).
        color: Color32,
    },
    /// A tube of a real diameter: seen from any side its axis drawn as wide as the diameter
    /// at the camera's scale (an orthographic view of a cylinder).
    Tube {
        /// Ends of the axis.
        a: P3,
        /// Ends of the axis.
        b: P3,
        /// Outer radius (mm).
        radius: f64,
        /// Colour (with alpha).
        color: Color32,
    },
    /// A ball of a real radius (a joint's housing): a disc of that radius at the camera's
    /// scale.
    Ball {
        /// Centre.
        centre: P3,
        /// Radius (mm).
        radius: f64,
        /// Fill colour (with alpha).
        fill: Color32,
        /// Outline colour.
        stroke: Color32,
    },
}

/// A point the user can hover and select.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Display-frame position.
    pub pos: P3,
    /// Short name (`"LCA3"`, `"CP"`, `"RC"`, …).
    pub name: String,
    /// What it is.
    pub description: String,
    /// Coordinates in the file's frame (mm).
    pub file: P3,
    /// The hardpoint, for the table link.
    pub hardpoint: Option<Hardpoint>,
    /// On the opposite, mirrored, corner.
    pub opposite: bool,
    /// Colour.
    pub color: Color32,
}

/// What to draw besides the corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneOptions {
    /// The mirrored opposite corner.
    pub opposite: bool,
    /// Instant centres and the roll centre.
    pub instant_centres: bool,
    /// The ground plane.
    pub ground: bool,
    /// The kingpin axis through to the ground.
    pub kingpin: bool,
    /// The wheel.
    pub wheel: bool,
    /// Names next to the hardpoints.
    pub labels: bool,
    /// The packaging check's parts: tubes at their diameters, joints' housings, keep-out
    /// volumes and chassis-side planes, failing items red (the Analysis view's Packaging tab).
    pub packaging: bool,
}

impl Default for SceneOptions {
    fn default() -> Self {
        SceneOptions {
            opposite: true,
            instant_centres: false,
            ground: true,
            kingpin: true,
            wheel: true,
            labels: true,
            packaging: false,
        }
    }
}

/// A built scene.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Lines and fills.
    pub prims: Vec<Prim>,
    /// Lines and fills drawn after, and so over, every one of `prims` (the Loads view's
    /// member forces).
    pub overlay: Vec<Prim>,
    /// Hoverable points.
    pub markers: Vec<Marker>,
    /// Points that frame the modelled corner (camera fit).
    pub focus: Vec<P3>,
    /// Points that frame the whole axle.
    pub all: Vec<P3>,
}

/// Maps corner-frame points of the modelled corner (x forward, y outboard, z up) to the
/// display frame.
#[derive(Clone, Copy, Debug)]
pub struct ToDisplay {
    lateral: f64,
}

impl ToDisplay {
    /// For a corner on `side`.
    pub fn new(side: Side) -> Self {
        ToDisplay {
            lateral: match side {
                Side::Left => 1.0,
                Side::Right => -1.0,
            },
        }
    }

    /// A point of the modelled corner.
    pub fn this(&self, c: &Point) -> P3 {
        P3::new(c.x, self.lateral * c.y, c.z)
    }

    /// A point of the opposite corner given in *its own* corner frame.
    pub fn other(&self, o: &Point) -> P3 {
        P3::new(o.x, -self.lateral * o.y, o.z)
    }
}

pub(crate) fn seg(prims: &mut Vec<Prim>, a: P3, b: P3, color: Color32, width: f32) {
    prims.push(Prim::Segment {
        a,
        b,
        color,
        width,
        dashed: false,
    });
}

pub(crate) fn dashed(prims: &mut Vec<Prim>, a: P3, b: P3, color: Color32, width: f32) {
    prims.push(Prim::Segment {
        a,
        b,
        color,
        width,
        dashed: true,
    });
}

pub(crate) fn fade(c: Color32, alpha: f32) -> Color32 {
    c.gamma_multiply(alpha)
}

impl Scene {
    /// Dims every primitive (not the markers) to `alpha` of its opacity, so that an overlay
    /// stands out.
    pub fn dim(&mut self, alpha: f32) {
        for p in &mut self.prims {
            match p {
                Prim::Segment { color, .. }
                | Prim::Fill { color, .. }
                | Prim::Tube { color, .. } => {
                    *color = fade(*color, alpha);
                }
                Prim::Ball { fill, stroke, .. } => {
                    *fill = fade(*fill, alpha);
                    *stroke = fade(*stroke, alpha);
                }
            }
        }
    }
}

/// A circle of radius `r` about `centre` in the plane normal to the unit vector `axis`.
pub(crate) fn circle(centre: P3, axis: P3, r: f64, n: usize) -> Vec<P3> {
    let helper = if axis.z.abs() < 0.9 {
        P3::new(0.0, 0.0, 1.0)
    } else {
        P3::new(1.0, 0.0, 0.0)
    };
    let u = axis.cross(&helper).normalize();
    let v = axis.cross(&u);
    (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            centre + (u * t.cos() + v * t.sin()) * r
        })
        .collect()
}

fn polyline(prims: &mut Vec<Prim>, pts: &[P3], closed: bool, color: Color32, width: f32) {
    for w in pts.windows(2) {
        seg(prims, w[0], w[1], color, width);
    }
    if closed && pts.len() > 2 {
        seg(prims, pts[pts.len() - 1], pts[0], color, width);
    }
}

/// The ground plane of a position in the modelled corner's frame: a point on it (the contact
/// patch) and its unit normal (up), as the library defines it for the mode.
fn ground(pose: &Pose, other: &Pose, mode: Mode) -> (Point, Point) {
    match mode {
        Mode::Roll => {
            let cpo = Point::new(other.cp.x, -other.cp.y, other.cp.z);
            let d = pose.cp - cpo;
            let n = Point::new(0.0, -d.z, d.y);
            let n = if n.norm() > 0.0 {
                n.normalize()
            } else {
                Point::new(0.0, 0.0, 1.0)
            };
            (pose.cp, n)
        }
        Mode::Bump => (pose.cp, Point::new(0.0, 0.0, 1.0)),
    }
}

/// Draws one corner's members — wishbones, tie rod, upright and wheel — at `pose` (its own
/// corner frame, mapped to the display frame by `map`) with opacity `alpha`: the chassis
/// pivots `[LCA1, LCA2, UCA1, UCA2]` and the wheel's radius, width and rim radius. The Car
/// view draws its four wheels with it.
pub(crate) fn draw_corner(
    pose: &Pose,
    pivots: [Point; 4],
    wheel: (f64, Option<f64>, Option<f64>),
    alpha: f32,
    map: &dyn Fn(&Point) -> P3,
    prims: &mut Vec<Prim>,
) {
    CornerDraw {
        pose,
        pivots,
        wheel,
        alpha,
    }
    .draw(map, prims);
}

/// One corner's members, in the corner frame of that corner, mapped by `map`.
struct CornerDraw<'a> {
    pose: &'a Pose,
    pivots: [Point; 4],
    wheel: (f64, Option<f64>, Option<f64>),
    alpha: f32,
}

impl CornerDraw<'_> {
    fn draw(&self, map: &dyn Fn(&Point) -> P3, prims: &mut Vec<Prim>) {
        let a = self.alpha;
        let p = self.pose;
        let [l1, l2, u1, u2] = self.pivots.map(|q| map(&q));
        let (lca3, uca3, tr1, tr2, wcn, spn) = (
            map(&p.lca3),
            map(&p.uca3),
            map(&p.tr1),
            map(&p.tr2),
            map(&p.wcn),
            map(&p.spn),
        );
        // Wishbones: translucent triangles with solid legs.
        prims.push(Prim::Fill {
            pts: vec![l1, l2, lca3],
            color: fade(colors::LOWER, 0.22 * a),
        });
        prims.push(Prim::Fill {
            pts: vec![u1, u2, uca3],
            color: fade(colors::UPPER, 0.22 * a),
        });
        for (inner, c) in [
            (l1, colors::LOWER),
            (l2, colors::LOWER),
            (u1, colors::UPPER),
            (u2, colors::UPPER),
        ] {
            let outer = if c == colors::LOWER { lca3 } else { uca3 };
            seg(prims, inner, outer, fade(c, a), 3.0);
        }
        dashed(prims, l1, l2, fade(colors::LOWER, 0.6 * a), 1.0);
        dashed(prims, u1, u2, fade(colors::UPPER, 0.6 * a), 1.0);
        seg(prims, tr1, tr2, fade(colors::TIE_ROD, a), 3.0);
        // Upright: kingpin, steering arm and the spindle to the wheel centre.
        prims.push(Prim::Fill {
            pts: vec![lca3, uca3, tr2],
            color: fade(colors::UPRIGHT, 0.25 * a),
        });
        for (s, e) in [
            (lca3, uca3),
            (uca3, tr2),
            (tr2, lca3),
            (lca3, spn),
            (uca3, spn),
        ] {
            seg(prims, s, e, fade(colors::UPRIGHT, a), 2.0);
        }
        seg(prims, spn, wcn, fade(colors::UPRIGHT, a), 2.5);
        let (radius, width, rim) = self.wheel;
        let axis = (wcn - spn).normalize();
        let half = width.unwrap_or(0.85 * radius) / 2.0;
        let n = 48;
        let outer = circle(wcn + axis * half, axis, radius, n);
        let inner = circle(wcn - axis * half, axis, radius, n);
        let tyre = fade(colors::TYRE, a);
        polyline(prims, &outer, true, tyre, 1.5);
        polyline(prims, &inner, true, tyre, 1.5);
        for i in (0..n).step_by(n / 12) {
            seg(prims, outer[i], inner[i], fade(colors::TYRE, 0.5 * a), 1.0);
        }
        if let Some(rim) = rim {
            let rim_color = fade(colors::RIM, a);
            let ro = circle(wcn + axis * half, axis, rim, n);
            let ri = circle(wcn - axis * half, axis, rim, n);
            polyline(prims, &ro, true, rim_color, 1.5);
            polyline(prims, &ri, true, rim_color, 1.5);
            for i in (0..n).step_by(n / 8) {
                seg(prims, ro[i], ri[i], fade(colors::RIM, 0.5 * a), 1.0);
            }
        }
        // Spin axis through the hub.
        dashed(
            prims,
            wcn + axis * (half + 40.0),
            spn - axis * 40.0,
            fade(colors::TYRE, 0.7 * a),
            1.0,
        );
    }
}

/// Builds the scene of `current` for `model`.
pub fn build(model: &Model, current: &Current, opts: &SceneOptions) -> Scene {
    let mut s = Scene::default();
    let to = ToDisplay::new(model.side);
    let corner = model.analyser.corner();
    let hp = corner.reference();
    let pose = &current.position.pose;
    let other = &current.position.other;
    let mode = model.susp.analysis.mode;
    let wheel = (
        model.susp.wheel.radius,
        model.susp.wheel.width,
        model.susp.wheel.rim_radius,
    );
    let pivots = [
        hp[Hardpoint::Lca1],
        hp[Hardpoint::Lca2],
        hp[Hardpoint::Uca1],
        hp[Hardpoint::Uca2],
    ];
    let this_map = |p: &Point| to.this(p);
    let other_map = |p: &Point| to.other(p);
    // File-frame coordinates of a modelled-corner point, and of an opposite-corner point.
    let file_this = |p: &Point| model.signs.apply(p);
    let file_other = |p: &Point| model.signs.apply(&Point::new(p.x, -p.y, p.z));

    let (g0, n) = ground(pose, other, mode);
    let yg = Point::new(0.0, n.z, -n.y);

    if opts.ground {
        // A grid under the axle in the pose's ground plane, 100 mm squares.
        let half_track = pose.cp.y.abs().max(200.0);
        let (x0, x1) = (-600.0, 600.0);
        let (y0, y1) = (-(half_track + 300.0), half_track + 300.0);
        let at = |u: f64, v: f64| g0 + Point::new(u, 0.0, 0.0) + yg * (v - g0.y / yg.y.max(1e-9));
        let g = colors::GROUND;
        let mut u = x0;
        while u <= x1 + 1e-9 {
            seg(
                &mut s.prims,
                to.this(&at(u, y0)),
                to.this(&at(u, y1)),
                g,
                1.0,
            );
            u += 100.0;
        }
        let mut v = (y0 / 100.0).ceil() * 100.0;
        while v <= y1 + 1e-9 {
            seg(
                &mut s.prims,
                to.this(&at(x0, v)),
                to.this(&at(x1, v)),
                g,
                1.0,
            );
            v += 100.0;
        }
        // The vehicle centreline on the ground.
        dashed(
            &mut s.prims,
            to.this(&at(x0, 0.0)),
            to.this(&at(x1, 0.0)),
            Color32::from_rgb(110, 122, 140),
            1.5,
        );
    }

    let this_draw = CornerDraw {
        pose,
        pivots,
        wheel,
        alpha: 1.0,
    };
    this_draw.draw(&this_map, &mut s.prims);
    if opts.opposite {
        CornerDraw {
            pose: other,
            pivots,
            wheel,
            alpha: 0.45,
        }
        .draw(&other_map, &mut s.prims);
    }
    // What "fit axle" frames besides the corners: the linkage's points.
    let mut linkage_extent = vec![];
    // The actuation and the bar, where they can be placed (the characteristics panel says why not).
    if let (Some(model_ride), Some(Ok(parts))) = (model.analyser.ride_model(), &current.ride) {
        let l = &model_ride.linkage;
        linkage::draw(l, &parts.linkage, &this_map, 1.0, &mut s.prims);
        let markers = linkage::markers(&parts.linkage, &this_map, &file_this);
        linkage_extent.extend(markers.iter().map(|m| m.pos));
        s.markers.extend(markers);
        let opposite = l.solve(corner, other).ok();
        if let Some(o) = opposite.as_ref() {
            if opts.opposite {
                linkage::draw(l, o, &other_map, 0.45, &mut s.prims);
            }
            linkage::draw_bar_tube(l, &parts.linkage, &this_map, &other_map, &mut s.prims);
        }
    }

    // Contact patches: a footprint on the ground plane.
    let tyre_w = model.susp.wheel.width.unwrap_or(0.85 * wheel.0);
    let patch = |cp: &Point| {
        let (dx, dy) = (Point::new(60.0, 0.0, 0.0), yg * (tyre_w / 2.0));
        [cp - dx - dy, cp + dx - dy, cp + dx + dy, cp - dx + dy]
    };
    s.prims.push(Prim::Fill {
        pts: patch(&pose.cp).iter().map(|p| to.this(p)).collect(),
        color: fade(colors::CONTACT, 0.35),
    });
    if opts.opposite {
        let cpo = Point::new(other.cp.x, -other.cp.y, other.cp.z);
        s.prims.push(Prim::Fill {
            pts: patch(&cpo).iter().map(|p| to.this(p)).collect(),
            color: fade(colors::CONTACT, 0.15),
        });
    }

    if opts.kingpin {
        let k = pose.uca3 - pose.lca3;
        let kn = k.dot(&n);
        if kn.abs() > 1e-9 {
            let g = pose.lca3 + k * ((pose.cp - pose.lca3).dot(&n) / kn);
            let top = pose.uca3 + k.normalize() * 60.0;
            dashed(
                &mut s.prims,
                to.this(&g),
                to.this(&top),
                colors::KINGPIN,
                2.0,
            );
            s.markers.push(Marker {
                pos: to.this(&g),
                name: "KP@ground".into(),
                description: "kingpin axis meets the ground".into(),
                file: file_this(&g),
                hardpoint: None,
                opposite: false,
                color: colors::KINGPIN,
            });
        }
    }

    if opts.instant_centres {
        instant_centres(&mut s, model, current, n, &to);
    }

    // Hardpoint markers.
    let moving = |h: Hardpoint, p: &Pose| -> Point {
        match h {
            Hardpoint::Lca3 => p.lca3,
            Hardpoint::Uca3 => p.uca3,
            Hardpoint::Tr1 => p.tr1,
            Hardpoint::Tr2 => p.tr2,
            Hardpoint::Wcn => p.wcn,
            Hardpoint::Spn => p.spn,
            fixed => hp[fixed],
        }
    };
    for h in Hardpoint::ALL {
        let c = moving(h, pose);
        s.markers.push(Marker {
            pos: to.this(&c),
            name: h.name().into(),
            description: h.description().into(),
            file: file_this(&c),
            hardpoint: Some(h),
            opposite: false,
            color: member_color(h),
        });
        if opts.opposite {
            let o = moving(h, other);
            s.markers.push(Marker {
                pos: to.other(&o),
                name: format!("{} (opposite)", h.name()),
                description: format!("{}, opposite corner (mirrored)", h.description()),
                file: file_other(&o),
                hardpoint: None,
                opposite: true,
                color: fade(member_color(h), 0.5),
            });
        }
    }
    s.markers.push(Marker {
        pos: to.this(&pose.cp),
        name: "CP".into(),
        description: "contact patch".into(),
        file: file_this(&pose.cp),
        hardpoint: None,
        opposite: false,
        color: colors::CONTACT,
    });

    // Camera framing.
    let r = wheel.0;
    for p in [pose.lca3, pose.uca3, pose.tr1, pose.tr2, pose.wcn, pose.cp]
        .into_iter()
        .chain(pivots)
    {
        s.focus.push(to.this(&p));
    }
    s.focus.push(to.this(&(pose.wcn + Point::new(0.0, 0.0, r))));
    s.focus.push(to.this(&(pose.wcn + Point::new(r, 0.0, 0.0))));
    s.focus.push(to.this(&(pose.wcn - Point::new(r, 0.0, 0.0))));
    s.all = s.focus.clone();
    s.all.extend(linkage_extent);
    for p in [pose.wcn, pose.cp, pose.lca3, pose.uca3] {
        s.all.push(to.this(&Point::new(p.x, -p.y, p.z)));
    }
    s
}

/// The front-view instant centres of both wheels, the CP–IC lines to the roll centre and the
/// side-view instant centre, placed from the library's swing-arm lengths and heights.
fn instant_centres(s: &mut Scene, model: &Model, current: &Current, n: Point, to: &ToDisplay) {
    let pose = &current.position.pose;
    let other = &current.position.other;
    let ch = &current.position.characteristics;
    let file_this = |p: &Point| model.signs.apply(p);
    let cpo_this = Point::new(other.cp.x, -other.cp.y, other.cp.z);
    let x_m = 0.5 * (pose.cp.x + cpo_this.x);
    // A point at lateral y with signed height h above the ground line through `cp` (normal n).
    let at_height = |cp: &Point, n: &Point, y: f64, h: f64| -> Option<Point> {
        if n.z.abs() < 1e-9 {
            return None;
        }
        let z = cp.z + (h - (y - cp.y) * n.y) / n.z;
        Some(Point::new(x_m, y, z))
    };
    let push = |s: &mut Scene, p: Point, name: &str, desc: &str, color| {
        s.markers.push(Marker {
            pos: to.this(&p),
            name: name.into(),
            description: desc.into(),
            file: file_this(&p),
            hardpoint: None,
            opposite: false,
            color,
        });
    };
    let rc = match (ch.roll_centre_lateral, ch.roll_centre_height) {
        (Some(y), Some(h)) => at_height(&pose.cp, &n, y, h),
        _ => None,
    };
    let fv = match (ch.fvsa_length, ch.fvsa_height) {
        (Some(l), Some(h)) => at_height(&pose.cp, &n, pose.cp.y - l, h),
        _ => None,
    };
    // The opposite wheel's IC in its own frame (its ground normal mirrored), then mirrored.
    let n_o = Point::new(0.0, -n.y, n.z);
    let fv_o = match (current.other.fvsa_length, current.other.fvsa_height) {
        (Some(l), Some(h)) => {
            at_height(&other.cp, &n_o, other.cp.y - l, h).map(|p| Point::new(p.x, -p.y, p.z))
        }
        _ => None,
    };
    for (cp, ic, name) in [
        (pose.cp, fv, "IC (front view)"),
        (cpo_this, fv_o, "IC opposite (front view)"),
    ] {
        let Some(ic) = ic else { continue };
        let far = (ic - cp).norm() > 20_000.0;
        if !far {
            dashed(&mut s.prims, to.this(&cp), to.this(&ic), colors::IC, 1.5);
            push(s, ic, name, "front-view instant centre", colors::IC);
        }
        if let Some(rc) = rc {
            dashed(
                &mut s.prims,
                to.this(&cp),
                to.this(&rc),
                fade(colors::RC, 0.8),
                1.5,
            );
        }
    }
    if let Some(rc) = rc {
        push(s, rc, "RC", "roll centre", colors::RC);
    }
    if let (Some(l), Some(h)) = (ch.svsa_length, ch.svsa_height) {
        let ic = Point::new(pose.cp.x + l, pose.cp.y, pose.cp.z + h);
        if (ic - pose.cp).norm() < 20_000.0 {
            dashed(
                &mut s.prims,
                to.this(&pose.cp),
                to.this(&ic),
                colors::IC,
                1.0,
            );
            push(
                s,
                ic,
                "IC (side view)",
                "side-view instant centre",
                colors::IC,
            );
        }
    }
}

/// The colour of a hardpoint's member.
pub fn member_color(h: Hardpoint) -> Color32 {
    match h {
        Hardpoint::Lca1 | Hardpoint::Lca2 | Hardpoint::Lca3 => colors::LOWER,
        Hardpoint::Uca1 | Hardpoint::Uca2 | Hardpoint::Uca3 => colors::UPPER,
        Hardpoint::Tr1 | Hardpoint::Tr2 => colors::TIE_ROD,
        Hardpoint::Wcn | Hardpoint::Spn => colors::UPRIGHT,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{Motion, current};
    use crate::document::Document;

    #[test]
    fn markers_are_the_library_pose_in_file_frame() {
        let d = Document::example();
        let cur = current(
            &d.model,
            Motion {
                travel: 25.0,
                steer: 3.0,
            },
        )
        .unwrap();
        let opts = SceneOptions {
            instant_centres: true,
            ..SceneOptions::default()
        };
        let s = build(&d.model, &cur, &opts);
        let lca3 = s
            .markers
            .iter()
            .find(|m| m.hardpoint == Some(Hardpoint::Lca3))
            .unwrap();
        assert_eq!(
            lca3.file,
            d.model.susp.to_file_frame(&cur.position.pose.lca3)
        );
        // The fixed pivot of the file is where the file says.
        let lca1 = s
            .markers
            .iter()
            .find(|m| m.hardpoint == Some(Hardpoint::Lca1))
            .unwrap();
        assert_eq!(lca1.file, d.model.susp.hardpoints[Hardpoint::Lca1]);
        // VulpesR is a left corner: display y = ISO y = −SAE y.
        assert_eq!(lca1.pos.y, -lca1.file.y);
        assert!(s.markers.iter().any(|m| m.name == "RC"));
        for p in &s.prims {
            if let Prim::Segment { a, b, .. } = p {
                assert!(a.iter().chain(b.iter()).all(|v| v.is_finite()));
            }
        }
    }

    #[test]
    fn roll_centre_marker_has_the_library_height() {
        let d = Document::example();
        let cur = current(&d.model, Motion::default()).unwrap();
        let opts = SceneOptions {
            instant_centres: true,
            ..SceneOptions::default()
        };
        let s = build(&d.model, &cur, &opts);
        let rc = s.markers.iter().find(|m| m.name == "RC").unwrap();
        // At the reference the ground is the body horizontal through the CP.
        let h = rc.pos.z - cur.position.pose.cp.z;
        let want = cur.position.characteristics.roll_centre_height.unwrap();
        assert!((h - want).abs() < 1e-6, "{h} vs {want}");
    }
}
