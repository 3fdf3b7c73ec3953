//! The 3D view: an orthographic camera (nalgebra) and egui's painter.
//!
//! Orbit with the left mouse button, pan with the right (or middle, or shift + left), zoom
//! with the wheel (about the pointer), double-click to fit; preset views front, side, top and
//! iso. Hovering a point shows its name and file-frame coordinates; clicking a hardpoint
//! selects it (and its row in the table).

use crate::scene::{Marker, P3, Prim, Scene, colors};
use eframe::egui::{
    self, Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Ui, Vec2, pos2, vec2,
};
use hardpoint_kinematics::{AxisSigns, Frame, Hardpoint, Point, Side};

/// A preset view direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// From the front (x forward), looking rearward.
    Front,
    /// From the modelled corner's side.
    Side,
    /// From above, front up.
    Top,
    /// From the front, above and inboard of the modelled corner (the arms in front of the
    /// wheel).
    Iso,
}

impl Preset {
    /// All presets, in toolbar order.
    pub const ALL: [Preset; 4] = [Preset::Front, Preset::Side, Preset::Top, Preset::Iso];

    /// Button label.
    pub fn label(self) -> &'static str {
        match self {
            Preset::Front => "Front",
            Preset::Side => "Side",
            Preset::Top => "Top",
            Preset::Iso => "Iso",
        }
    }
}

/// An orthographic camera looking at `target` from the direction (azimuth, elevation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Angle of the eye about the vertical, from +x (forward) towards +y (left), radians.
    pub azimuth: f64,
    /// Angle of the eye above the horizontal, radians.
    pub elevation: f64,
    /// The point at the centre of the view (display frame, mm).
    pub target: P3,
    /// Pixels per millimetre.
    pub scale: f64,
    /// Fit the scene on the next frame.
    pub needs_fit: bool,
    /// Fit the whole axle rather than the modelled corner.
    pub fit_all: bool,
}

impl Default for Camera {
    fn default() -> Self {
        let mut c = Camera {
            azimuth: 0.0,
            elevation: 0.0,
            target: P3::zeros(),
            scale: 1.0,
            needs_fit: true,
            fit_all: false,
        };
        c.preset(Preset::Iso, Side::Left);
        c
    }
}

const MAX_ELEVATION: f64 = 89.9 * std::f64::consts::PI / 180.0;

impl Camera {
    /// Turns the camera to a preset (the side views look at the modelled corner's side).
    pub fn preset(&mut self, p: Preset, side: Side) {
        let s = match side {
            Side::Left => 1.0,
            Side::Right => -1.0,
        };
        let deg = |d: f64| d.to_radians();
        let (az, el) = match p {
            Preset::Front => (0.0, 0.0),
            Preset::Side => (s * deg(90.0), 0.0),
            Preset::Top => (deg(180.0), MAX_ELEVATION),
            Preset::Iso => (-s * deg(35.0), deg(22.0)),
        };
        self.azimuth = az;
        self.elevation = el;
        self.needs_fit = true;
    }

    /// Eye direction, screen right and screen up (unit vectors, display frame).
    pub fn basis(&self) -> (P3, P3, P3) {
        let (sa, ca) = self.azimuth.sin_cos();
        let (se, ce) = self.elevation.sin_cos();
        let eye = P3::new(ce * ca, ce * sa, se);
        let right = P3::new(-sa, ca, 0.0);
        let up = eye.cross(&right);
        (eye, right, up)
    }

    /// Screen position and depth (larger is nearer the eye) of a point.
    pub fn project(&self, p: &P3, rect: &Rect) -> (Pos2, f64) {
        let (eye, right, up) = self.basis();
        let d = p - self.target;
        let c = rect.center();
        (
            pos2(
                c.x + (d.dot(&right) * self.scale) as f32,
                c.y - (d.dot(&up) * self.scale) as f32,
            ),
            d.dot(&eye),
        )
    }

    /// Centres and scales the view on `pts`.
    pub fn fit(&mut self, pts: &[P3], rect: &Rect) {
        if pts.is_empty() || rect.width() < 10.0 || rect.height() < 10.0 {
            return;
        }
        let (_, right, up) = self.basis();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for p in pts {
            let (x, y) = (p.dot(&right), p.dot(&up));
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let centre_screen = (right * (0.5 * (x0 + x1))) + (up * (0.5 * (y0 + y1)));
        // Keep the depth of the mean point so orbiting turns about the scene.
        let mean = pts.iter().fold(P3::zeros(), |a, p| a + p) / pts.len() as f64;
        let (eye, _, _) = self.basis();
        self.target = centre_screen + eye * mean.dot(&eye);
        let w = (x1 - x0).max(1.0);
        let h = (y1 - y0).max(1.0);
        let scale = (0.8 * rect.width() as f64 / w).min(0.8 * rect.height() as f64 / h);
        if scale.is_finite() && scale > 0.0 {
            self.scale = scale;
        }
        self.needs_fit = false;
    }

    fn orbit(&mut self, delta: Vec2) {
        self.azimuth -= f64::from(delta.x) * 0.008;
        self.elevation =
            (self.elevation + f64::from(delta.y) * 0.008).clamp(-MAX_ELEVATION, MAX_ELEVATION);
    }

    fn pan(&mut self, delta: Vec2) {
        let (_, right, up) = self.basis();
        self.target -= right * (f64::from(delta.x) / self.scale);
        self.target += up * (f64::from(delta.y) / self.scale);
    }

    fn zoom(&mut self, factor: f64, about: Pos2, rect: &Rect) {
        let factor = factor.clamp(0.2, 5.0);
        let new_scale = (self.scale * factor).clamp(0.01, 100.0);
        // Keep the point under the pointer where it is.
        let (_, right, up) = self.basis();
        let off = about - rect.center();
        let world_before =
            right * (f64::from(off.x) / self.scale) - up * (f64::from(off.y) / self.scale);
        let world_after =
            right * (f64::from(off.x) / new_scale) - up * (f64::from(off.y) / new_scale);
        self.target += world_before - world_after;
        self.scale = new_scale;
    }
}

/// The markers other than hardpoints that are named in the view: the roll centre, the contact
/// patch, the car's CG and its wheels.
const LABELLED: [&str; 7] = ["RC", "CP", "CG", "FL", "FR", "RL", "RR"];

/// What happened in the view this frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewResponse {
    /// A hardpoint was clicked.
    pub clicked: Option<Hardpoint>,
    /// The marker that was clicked (a hardpoint or any other point).
    pub clicked_marker: Option<Marker>,
    /// The marker under the pointer.
    pub hovered: Option<Marker>,
    /// Where the view is on screen.
    pub rect: Rect,
}

/// Draws the scene and handles the camera.
pub fn show(
    ui: &mut Ui,
    camera: &mut Camera,
    scene: &Scene,
    selected: Option<Hardpoint>,
    frame: (Frame, AxisSigns, Side),
    overlay: Option<&str>,
    labels: bool,
) -> ViewResponse {
    let size = ui.available_size().max(vec2(100.0, 100.0));
    let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
    let rect = response.rect;
    painter.rect_filled(rect, 4.0, colors::BACKGROUND);

    if camera.needs_fit {
        let pts = if camera.fit_all {
            &scene.all
        } else {
            &scene.focus
        };
        camera.fit(pts, &rect);
    }

    // Camera input.
    let shift = ui.input(|i| i.modifiers.shift);
    if response.dragged_by(egui::PointerButton::Primary) && !shift {
        camera.orbit(response.drag_delta());
    } else if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || (response.dragged_by(egui::PointerButton::Primary) && shift)
    {
        camera.pan(response.drag_delta());
    }
    if response.hovered() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = f64::from(zoom) * (f64::from(scroll) * 0.0025).exp();
        if factor != 1.0
            && let Some(p) = response.hover_pos()
        {
            camera.zoom(factor, p, &rect);
        }
    }
    if response.double_clicked() {
        camera.needs_fit = true;
    }

    // Painter's algorithm: far primitives first; the overlay after them, again far first.
    let painter = painter.with_clip_rect(rect);
    painter.extend(depth_sorted(&scene.prims, camera, &rect));
    if !scene.overlay.is_empty() {
        painter.extend(depth_sorted(&scene.overlay, camera, &rect));
    }

    // Markers on top, nearest last; the hovered one is the nearest within 10 px.
    let pointer = response.hover_pos();
    let mut hovered: Option<(f32, &Marker, Pos2)> = None;
    let mut projected: Vec<(f64, &Marker, Pos2)> = scene
        .markers
        .iter()
        .map(|m| {
            let (p, d) = camera.project(&m.pos, &rect);
            (d, m, p)
        })
        .collect();
    projected.sort_by(|a, b| a.0.total_cmp(&b.0));
    let label_font = FontId::proportional(12.0);
    for (_, m, p) in &projected {
        if !rect.contains(*p) {
            continue;
        }
        let r = if m.opposite { 2.5 } else { 4.0 };
        painter.circle(*p, r, m.color, Stroke::new(1.0, Color32::BLACK));
        if selected.is_some() && m.hardpoint == selected {
            painter.circle_stroke(*p, 9.0, Stroke::new(2.5, colors::SELECTED));
        }
        if let Some(ptr) = pointer {
            let d = ptr.distance(*p);
            if d < 10.0 && hovered.is_none_or(|(hd, _, _)| d < hd) {
                hovered = Some((d, m, *p));
            }
        }
    }
    if labels {
        for (_, m, p) in &projected {
            if m.opposite || !rect.contains(*p) {
                continue;
            }
            if m.hardpoint.is_some() || LABELLED.contains(&m.name.as_str()) {
                painter.text(
                    *p + vec2(6.0, -6.0),
                    Align2::LEFT_BOTTOM,
                    &m.name,
                    label_font.clone(),
                    Color32::from_gray(230),
                );
            }
        }
    }

    triad(&painter, camera, &rect, frame);
    scale_bar(&painter, camera, &rect);
    painter.text(
        rect.left_top() + vec2(8.0, 6.0),
        Align2::LEFT_TOP,
        "drag: orbit · right-drag: pan · wheel: zoom · double-click: fit",
        FontId::proportional(11.0),
        Color32::from_gray(150),
    );
    if let Some(text) = overlay {
        painter.text(
            rect.center_top() + vec2(0.0, 26.0),
            Align2::CENTER_TOP,
            text,
            FontId::proportional(14.0),
            Color32::from_rgb(255, 140, 120),
        );
    }

    let mut out = ViewResponse {
        clicked: None,
        clicked_marker: None,
        hovered: None,
        rect,
    };
    if let Some((_, m, p)) = hovered {
        painter.circle_stroke(p, 7.0, Stroke::new(1.5, Color32::WHITE));
        let text = format!(
            "{} — {}\nx {:.2}  y {:.2}  z {:.2} mm",
            m.name, m.description, m.file.x, m.file.y, m.file.z
        );
        let galley = painter.layout_no_wrap(text, FontId::proportional(13.0), Color32::WHITE);
        let mut at = p + vec2(12.0, 12.0);
        if at.x + galley.size().x > rect.right() {
            at.x = p.x - 12.0 - galley.size().x;
        }
        if at.y + galley.size().y > rect.bottom() {
            at.y = p.y - 12.0 - galley.size().y;
        }
        let bg = Rect::from_min_size(at, galley.size()).expand(4.0);
        painter.rect_filled(bg, 3.0, Color32::from_black_alpha(220));
        painter.galley(at, galley, Color32::WHITE);
        if response.clicked() {
            out.clicked = m.hardpoint;
            out.clicked_marker = Some(m.clone());
        }
        out.hovered = Some(m.clone());
    }
    out
}

/// The shapes of `prims` as `camera` sees them in `rect`, far ones first.
fn depth_sorted(prims: &[Prim], camera: &Camera, rect: &Rect) -> Vec<Shape> {
    let mut shapes: Vec<(f64, Shape)> = Vec::with_capacity(prims.len() + 16);
    for prim in prims {
        match prim {
            Prim::Segment {
                a,
                b,
                color,
                width,
                dashed,
            } => {
                let (pa, da) = camera.project(a, rect);
                let (pb, db) = camera.project(b, rect);
                let stroke = Stroke::new(*width, *color);
                let depth = 0.5 * (da + db);
                if *dashed {
                    for s in Shape::dashed_line(&[pa, pb], stroke, 6.0, 4.0) {
                        shapes.push((depth, s));
                    }
                } else {
                    shapes.push((depth, Shape::line_segment([pa, pb], stroke)));
                }
            }
            Prim::Fill { pts, color } => {
                let mut depth = 0.0;
                let screen: Vec<Pos2> = pts
                    .iter()
                    .map(|p| {
                        let (s, d) = camera.project(p, rect);
                        depth += d;
                        s
                    })
                    .collect();
                depth /= pts.len().max(1) as f64;
                shapes.push((depth, Shape::convex_polygon(screen, *color, Stroke::NONE)));
            }
            Prim::Tube {
                a,
                b,
                radius,
                color,
            } => {
                let (pa, da) = camera.project(a, rect);
                let (pb, db) = camera.project(b, rect);
                let width = (2.0 * radius * camera.scale).max(1.0) as f32;
                shapes.push((
                    0.5 * (da + db),
                    Shape::line_segment([pa, pb], Stroke::new(width, *color)),
                ));
            }
            Prim::Ball {
                centre,
                radius,
                fill,
                stroke,
            } => {
                let (p, d) = camera.project(centre, rect);
                let r = (radius * camera.scale).max(1.0) as f32;
                let disc = egui::epaint::CircleShape {
                    center: p,
                    radius: r,
                    fill: *fill,
                    stroke: Stroke::new(1.5, *stroke),
                };
                shapes.push((d, Shape::Circle(disc)));
            }
        }
    }
    shapes.sort_by(|a, b| a.0.total_cmp(&b.0));
    shapes.into_iter().map(|(_, s)| s).collect()
}

/// The file frame's axes (X red, Y green, Z blue) in the bottom-left corner.
fn triad(painter: &egui::Painter, camera: &Camera, rect: &Rect, frame: (Frame, AxisSigns, Side)) {
    let (file_frame, signs, side) = frame;
    let origin = pos2(rect.left() + 56.0, rect.bottom() - 56.0);
    let (_, right, up) = camera.basis();
    let lateral = match side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    };
    let axes = [
        (
            Point::new(1.0, 0.0, 0.0),
            Color32::from_rgb(235, 70, 70),
            "X",
        ),
        (
            Point::new(0.0, 1.0, 0.0),
            Color32::from_rgb(80, 210, 80),
            "Y",
        ),
        (
            Point::new(0.0, 0.0, 1.0),
            Color32::from_rgb(90, 140, 255),
            "Z",
        ),
    ];
    painter.circle_filled(origin, 44.0, Color32::from_black_alpha(90));
    for (e, color, name) in axes {
        // File axis → corner frame → display frame.
        let c = signs.apply(&e);
        let d = P3::new(c.x, lateral * c.y, c.z);
        let v = vec2((d.dot(&right) * 34.0) as f32, -(d.dot(&up) * 34.0) as f32);
        painter.arrow(origin, v, Stroke::new(2.5, color));
        painter.text(
            origin + v * 1.22,
            Align2::CENTER_CENTER,
            name,
            FontId::proportional(13.0),
            color,
        );
    }
    painter.text(
        origin + vec2(0.0, 40.0),
        Align2::CENTER_CENTER,
        file_frame.name(),
        FontId::proportional(11.0),
        Color32::from_gray(200),
    );
}

/// A scale bar of a round length in the bottom-right corner.
fn scale_bar(painter: &egui::Painter, camera: &Camera, rect: &Rect) {
    let target_px = 120.0;
    let mm = target_px / camera.scale;
    let nice = [1.0, 2.0, 5.0]
        .iter()
        .flat_map(|m| (0..6).map(move |e| m * 10f64.powi(e)))
        .filter(|v| *v <= mm)
        .fold(1.0, f64::max);
    let px = (nice * camera.scale) as f32;
    let y = rect.bottom() - 16.0;
    let x1 = rect.right() - 16.0;
    let x0 = x1 - px;
    let stroke = Stroke::new(2.0, Color32::from_gray(210));
    painter.line_segment([pos2(x0, y), pos2(x1, y)], stroke);
    painter.line_segment([pos2(x0, y - 5.0), pos2(x0, y + 1.0)], stroke);
    painter.line_segment([pos2(x1, y - 5.0), pos2(x1, y + 1.0)], stroke);
    painter.text(
        pos2(0.5 * (x0 + x1), y - 6.0),
        Align2::CENTER_BOTTOM,
        format!("{nice} mm"),
        FontId::proportional(12.0),
        Color32::from_gray(210),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_look_where_they_say() {
        let mut c = Camera::default();
        let rect = Rect::from_min_size(Pos2::ZERO, vec2(200.0, 200.0));
        c.preset(Preset::Front, Side::Left);
        // Front view: the car's left (+y) is on the viewer's right.
        let (p, _) = c.project(&P3::new(0.0, 100.0, 0.0), &rect);
        assert!(p.x > 100.0);
        c.preset(Preset::Side, Side::Left);
        // Left side view: the front (+x) is on the viewer's left.
        let (p, _) = c.project(&P3::new(100.0, 0.0, 0.0), &rect);
        assert!(p.x < 100.0);
        c.preset(Preset::Top, Side::Left);
        // Top view: front up, left on the left.
        let (p, _) = c.project(&P3::new(100.0, 0.0, 0.0), &rect);
        assert!(p.y < 100.0);
        let (p, _) = c.project(&P3::new(0.0, 100.0, 0.0), &rect);
        assert!(p.x < 100.0);
        // Up is up in every non-top view.
        c.preset(Preset::Iso, Side::Left);
        let (p, _) = c.project(&P3::new(0.0, 0.0, 100.0), &rect);
        assert!(p.y < 100.0);
    }

    #[test]
    fn fit_and_zoom_keep_points_in_view() {
        let mut c = Camera::default();
        let rect = Rect::from_min_size(Pos2::ZERO, vec2(400.0, 300.0));
        let pts = [
            P3::new(-2300.0, 400.0, 100.0),
            P3::new(-2000.0, 650.0, 450.0),
        ];
        c.fit(&pts, &rect);
        for p in &pts {
            assert!(rect.contains(c.project(p, &rect).0));
        }
        let about = pos2(250.0, 100.0);
        let before = c.target;
        c.zoom(1.0, about, &rect);
        assert!((c.target - before).norm() < 1e-9);
    }
}
