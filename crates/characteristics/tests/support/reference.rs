//! A plain, scalar reference for every characteristic of `hardpoint_characteristics`,
//! written from the documented definitions (README "Conventions", the `Characteristics`
//! rustdoc) and shared with nothing in `crates/characteristics/src`.
//!
//! It takes from the solver only the four joints that move (LCA3, UCA3, TR2 and the
//! rack-displaced TR1) of a pose and of the opposite wheel's pose, and derives the rest
//! itself:
//!
//! * **Upright.** WCN, SPN and the spin axis are carried from the reference by the rigid
//!   motion that best maps the reference joint triangle LCA3–UCA3–TR2 onto the posed one,
//!   found with the Kabsch method (SVD of the cross-covariance of the triangle plus a fourth,
//!   virtual point on its normal, so that the fit is never rank deficient).
//! * **Contact patch.** The wheel circle is parametrised by an angle in an arbitrary
//!   orthonormal basis of the wheel plane, and its lowest point with respect to the body
//!   vertical is found by minimising its height over that angle in closed form (thesis
//!   eq. 87).
//! * **Ground.** Roll mode: the plane that contains the body's x direction and both contact
//!   patches (the opposite one mirrored into this corner's frame), normal up. Bump mode: the
//!   body horizontal through the contact patch. The roll centre's height is measured from
//!   the front-view line through both contact patches in both modes.
//! * **Instant centres.** Each arm plane through its two body pivots and its ball joint; in
//!   a view (front view at the mean x of both contact patches, side view at the contact
//!   patch's y) each plane is a line, and the instant centre is the solution of the 2×2
//!   linear system of two such lines (nalgebra LU), or a point at infinity in their common
//!   direction when they are parallel. Lines through two such points meet by another 2×2
//!   solve.
//!
//! Everything is in the corner frame (x forward, y outboard, z up); the opposite wheel is
//! given in its own corner frame and mirrored (`y → −y`) here.
#![allow(dead_code)]

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

/// A point or vector (mm) in the corner frame.
pub type V3 = Vector3<f64>;
/// A point or vector (mm) in a 2-D view.
pub type V2 = Vector2<f64>;

/// Sine of the angle below which two lines count as parallel.
pub const PARALLEL: f64 = 1e-12;

/// Indices of the hardpoints in file order.
pub const LCA1: usize = 0;
pub const LCA2: usize = 1;
pub const LCA3: usize = 2;
pub const UCA1: usize = 3;
pub const UCA2: usize = 4;
pub const UCA3: usize = 5;
pub const TR1: usize = 6;
pub const TR2: usize = 7;
pub const WCN: usize = 8;
pub const SPN: usize = 9;

/// What the anti-features and the wheelbase change read of the vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Car {
    pub front_axle: bool,
    pub wheelbase: f64,
    pub cg_height: f64,
    pub drive_bias: f64,
    pub drive_inboard: bool,
    pub brake_bias: f64,
    pub brake_inboard: bool,
}

/// A corner: its ten reference hardpoints in the corner frame (file order), the loaded
/// wheel radius, the side it is on and the vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefCorner {
    pub hp: [V3; 10],
    pub radius: f64,
    /// The vehicle's left side (corner y = vehicle left), else the right.
    pub left: bool,
    pub car: Car,
}

/// The four joints of a pose that move: what the reference takes from a solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joints {
    pub lca3: V3,
    pub uca3: V3,
    pub tr1: V3,
    pub tr2: V3,
}

/// A wheel of a pose with everything the reference derives from its joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheel {
    pub lca3: V3,
    pub uca3: V3,
    pub tr1: V3,
    pub tr2: V3,
    pub wcn: V3,
    pub spn: V3,
    /// Unit spin axis, outboard.
    pub axis: V3,
    /// Contact patch.
    pub cp: V3,
}

/// Every characteristic, as the reference computes it (units and signs of
/// `hardpoint_characteristics::Characteristics`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Values {
    pub camber: f64,
    pub toe: f64,
    pub caster: f64,
    pub kingpin: f64,
    pub caster_trail: f64,
    pub scrub_radius: f64,
    pub roll_centre_height: Option<f64>,
    pub roll_centre_lateral: Option<f64>,
    pub anti_drive: Option<f64>,
    pub anti_brake: Option<f64>,
    pub half_track_change: f64,
    pub wheelbase_change: f64,
    pub lca3_free_radius: f64,
    pub uca3_free_radius: f64,
    pub tr2_free_radius: f64,
    pub lca3_wcn_distance: f64,
    pub uca3_wcn_distance: f64,
    pub tr2_wcn_distance: f64,
    pub camber_body: f64,
    pub kingpin_offset: f64,
    pub fvsa_length: Option<f64>,
    pub fvsa_height: Option<f64>,
    pub svsa_length: Option<f64>,
    pub svsa_height: Option<f64>,
    pub wheel_centre_travel: f64,
    pub lca3_travel: f64,
}

/// A point of a 2-D view, possibly at infinity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ViewPoint {
    At(V2),
    /// At infinity in this direction (either sense).
    Towards(V2),
}

/// The mirror image of a point across the vehicle centreline (the other corner's frame).
pub fn mirror(p: &V3) -> V3 {
    V3::new(p.x, -p.y, p.z)
}

/// The 2-D cross product (z of the 3-D one).
fn cross2(a: &V2, b: &V2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The line `{p : n·p = c}` of a view, as (n, c).
type ViewLine = (V2, f64);

/// Where two lines of a view meet, or their common direction when they are parallel.
fn meet(l1: &ViewLine, l2: &ViewLine) -> ViewPoint {
    let (n1, c1) = l1;
    let (n2, c2) = l2;
    let sin = cross2(n1, n2) / (n1.norm() * n2.norm());
    if sin.is_nan() || sin.abs() <= PARALLEL {
        // Both lines run along the perpendicular of their normal.
        return ViewPoint::Towards(V2::new(-n1.y, n1.x));
    }
    let m = Matrix2::new(n1.x, n1.y, n2.x, n2.y);
    let p = m
        .lu()
        .solve(&V2::new(*c1, *c2))
        .expect("non-parallel lines meet");
    ViewPoint::At(p)
}

/// The line through a finite point `p` and a view point `q` (finite or at infinity), as a
/// point and a direction.
fn line_to(p: &V2, q: &ViewPoint) -> (V2, V2) {
    match q {
        ViewPoint::At(q) => (*p, q - p),
        ViewPoint::Towards(d) => (*p, *d),
    }
}

/// Where two lines given as point and direction meet: `None` when they are parallel (or
/// the same line).
fn meet_point_direction(a: &(V2, V2), b: &(V2, V2)) -> Option<V2> {
    let ((p, d), (q, e)) = (a, b);
    let sin = cross2(d, e) / (d.norm() * e.norm());
    if sin.is_nan() || sin.abs() <= PARALLEL {
        return None;
    }
    // p + s d = q + t e.
    let m = Matrix2::new(d.x, -e.x, d.y, -e.y);
    let st = m.lu().solve(&(q - p))?;
    Some(p + d * st.x)
}

/// The plane through three points, as (unit normal, offset): `{x : n·x = c}`.
fn plane(a: &V3, b: &V3, c: &V3) -> (V3, f64) {
    let n = (b - a).cross(&(c - a)).normalize();
    (n, n.dot(a))
}

/// Where the line `p + t d` meets the plane through `q` with normal `n`.
fn line_meets_plane(p: &V3, d: &V3, q: &V3, n: &V3) -> V3 {
    p + d * ((q - p).dot(n) / d.dot(n))
}

/// The rotation `R` and translation `t` with `R·x + t` the best rigid fit of `from` onto
/// `to` (Kabsch; the triangle's normal adds a fourth point, so the fit is full rank).
fn rigid_fit(from: [V3; 3], to: [V3; 3]) -> (Matrix3<f64>, V3) {
    let with_normal = |p: [V3; 3]| {
        let c = (p[0] + p[1] + p[2]) / 3.0;
        let n = (p[1] - p[0]).cross(&(p[2] - p[0]));
        // A length of the triangle's size along its normal.
        let size = (p[1] - p[0]).norm();
        [p[0], p[1], p[2], c + n.normalize() * size]
    };
    let (p, q) = (with_normal(from), with_normal(to));
    let cp = p.iter().sum::<V3>() / 4.0;
    let cq = q.iter().sum::<V3>() / 4.0;
    let mut h = Matrix3::zeros();
    for k in 0..4 {
        h += (p[k] - cp) * (q[k] - cq).transpose();
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u.expect("u"), svd.v_t.expect("v_t"));
    let mut r = vt.transpose() * u.transpose();
    if r.determinant() < 0.0 {
        let mut v = vt.transpose();
        v.column_mut(2).neg_mut();
        r = v * u.transpose();
    }
    (r, cq - r * cp)
}

/// Degrees of radians.
fn deg(x: f64) -> f64 {
    x.to_degrees()
}

impl RefCorner {
    /// The reference joints (travel 0, rack centred).
    pub fn reference_joints(&self) -> Joints {
        Joints {
            lca3: self.hp[LCA3],
            uca3: self.hp[UCA3],
            tr1: self.hp[TR1],
            tr2: self.hp[TR2],
        }
    }

    /// The rack displacement (mm along this corner's y, outboard positive) of a steer input
    /// (positive when the rack moves towards the vehicle's right), for this corner
    /// (`opposite == false`) or the mirrored opposite one in its own frame.
    pub fn rack_along_y(&self, steer: f64, opposite: bool) -> f64 {
        // The vehicle's right is −y of a left corner's frame and +y of a right corner's.
        let this_left = self.left != opposite;
        if this_left { -steer } else { steer }
    }

    /// The wheel of a pose with joints `j`.
    pub fn wheel(&self, j: &Joints) -> Wheel {
        let h = &self.hp;
        let (r, t) = rigid_fit([h[LCA3], h[UCA3], h[TR2]], [j.lca3, j.uca3, j.tr2]);
        let wcn = r * h[WCN] + t;
        let spn = r * h[SPN] + t;
        let axis = r * (h[WCN] - h[SPN]).normalize();
        Wheel {
            lca3: j.lca3,
            uca3: j.uca3,
            tr1: j.tr1,
            tr2: j.tr2,
            wcn,
            spn,
            axis,
            cp: self.lowest_point(&wcn, &axis),
        }
    }

    /// The lowest point (body z) of the wheel circle about `wcn`, normal `axis`.
    pub fn lowest_point(&self, wcn: &V3, axis: &V3) -> V3 {
        // An orthonormal basis (u, v) of the wheel plane, from whichever body axis is
        // least aligned with the spin axis.
        let seed = if axis.x.abs() < 0.5 { V3::x() } else { V3::y() };
        let u = axis.cross(&seed).normalize();
        let v = axis.cross(&u);
        // z(θ) = wcn.z + r (u.z cos θ + v.z sin θ) is lowest at (cos θ, sin θ) ∝ −(u.z, v.z).
        let theta = (-v.z).atan2(-u.z);
        wcn + (u * theta.cos() + v * theta.sin()) * self.radius
    }

    /// Largest error (mm) of the pose `j` (with rack displacement `rack` along y) as a
    /// position of this mechanism: arm, tie-rod and upright lengths and TR1 on the rack.
    pub fn closure_error(&self, j: &Joints, rack: f64) -> f64 {
        let h = &self.hp;
        let d = |a: &V3, b: &V3| (a - b).norm();
        let links = [
            (d(&j.lca3, &h[LCA1]), d(&h[LCA3], &h[LCA1])),
            (d(&j.lca3, &h[LCA2]), d(&h[LCA3], &h[LCA2])),
            (d(&j.uca3, &h[UCA1]), d(&h[UCA3], &h[UCA1])),
            (d(&j.uca3, &h[UCA2]), d(&h[UCA3], &h[UCA2])),
            (d(&j.tr2, &j.tr1), d(&h[TR2], &h[TR1])),
            (d(&j.uca3, &j.lca3), d(&h[UCA3], &h[LCA3])),
            (d(&j.tr2, &j.lca3), d(&h[TR2], &h[LCA3])),
            (d(&j.tr2, &j.uca3), d(&h[TR2], &h[UCA3])),
        ];
        let rack_err = (j.tr1 - (h[TR1] + V3::y() * rack)).norm();
        links
            .iter()
            .map(|(a, b)| (a - b).abs())
            .fold(rack_err, f64::max)
    }

    /// The characteristics of the wheel `w` with the opposite wheel `o` (in its own corner
    /// frame), in roll mode (`roll`) or bump mode.
    pub fn values(&self, w: &Wheel, o: &Wheel, roll: bool) -> Values {
        let h = &self.hp;
        let reference = self.wheel(&self.reference_joints());
        let cp = w.cp;
        let cpo = mirror(&o.cp);

        // Ground frame.
        let x_g = V3::x();
        let up = |n: V3| if n.z < 0.0 { -n } else { n };
        let across = cp - cpo;
        let ground_line_normal = up(x_g.cross(&across).normalize());
        let z_g = if roll { ground_line_normal } else { V3::z() };
        let y_g = z_g.cross(&x_g);

        // Wheel angles.
        let a = w.axis;
        let camber = -deg(a.dot(&z_g).asin());
        let camber_body = -deg(a.z.asin());
        let toe = deg(a.dot(&x_g).atan2(a.dot(&y_g)));

        // Kingpin axis.
        let k = w.uca3 - w.lca3;
        let caster = deg((-k.dot(&x_g)).atan2(k.dot(&z_g)));
        let kingpin = deg((-k.dot(&y_g)).atan2(k.dot(&z_g)));
        let g = line_meets_plane(&w.lca3, &k, &cp, &z_g);
        let caster_trail = (g - cp).dot(&x_g);
        let scrub_radius = -(g - cp).dot(&y_g);
        let at_wcn = line_meets_plane(&w.lca3, &k, &w.wcn, &z_g);
        let kingpin_offset = (w.wcn - at_wcn).dot(&y_g);

        // The arm planes of this wheel and of the opposite one (mirrored).
        let lower = plane(&h[LCA1], &h[LCA2], &w.lca3);
        let upper = plane(&h[UCA1], &h[UCA2], &w.uca3);
        let lower_o = plane(&mirror(&h[LCA1]), &mirror(&h[LCA2]), &mirror(&o.lca3));
        let upper_o = plane(&mirror(&h[UCA1]), &mirror(&h[UCA2]), &mirror(&o.uca3));

        // Front view (y, z) at x = x_m: n·p = c becomes (n_y, n_z)·(y, z) = c − n_x x_m.
        let x_m = 0.5 * (cp.x + cpo.x);
        let front = |(n, c): (V3, f64)| (V2::new(n.y, n.z), c - n.x * x_m);
        let ic = meet(&front(lower), &front(upper));
        let ic_o = meet(&front(lower_o), &front(upper_o));
        let (cp_f, cpo_f) = (V2::new(cp.y, cp.z), V2::new(cpo.y, cpo.z));
        let rc = meet_point_direction(&line_to(&cp_f, &ic), &line_to(&cpo_f, &ic_o));
        let n_line = V2::new(ground_line_normal.y, ground_line_normal.z);
        let n_ground = V2::new(z_g.y, z_g.z);
        let (fvsa_length, fvsa_height) = match ic {
            ViewPoint::At(p) => (Some(cp.y - p.x), Some((p - cp_f).dot(&n_ground))),
            ViewPoint::Towards(_) => (None, None),
        };

        // Side view (x, z) at y = CP.y.
        let side = |(n, c): (V3, f64)| (V2::new(n.x, n.z), c - n.y * cp.y);
        let sic = meet(&side(lower), &side(upper));
        let (svsa_length, svsa_height) = match sic {
            ViewPoint::At(p) => (Some(p.x - cp.x), Some(p.y - cp.z)),
            ViewPoint::Towards(_) => (None, None),
        };
        let anti = |bias: f64, inboard: bool| -> Option<f64> {
            if bias == 0.0 {
                return Some(0.0);
            }
            let from = if inboard { w.wcn } else { cp };
            let d = match sic {
                ViewPoint::At(p) => p - V2::new(from.x, from.z),
                ViewPoint::Towards(d) => d,
            };
            if d.x.is_nan() || d.x.abs() <= PARALLEL * d.y.abs() {
                return None;
            }
            let sign = if self.car.front_axle { -1.0 } else { 1.0 };
            Some(sign * d.y / d.x * self.car.wheelbase / self.car.cg_height * bias * 100.0)
        };

        let free = |p: &V3| (p - w.wcn).cross(&a).norm();
        let depth = |p: &V3| (p - w.wcn).dot(&a);
        let wheelbase_sign = if self.car.front_axle { 1.0 } else { -1.0 };
        Values {
            camber,
            toe,
            caster,
            kingpin,
            caster_trail,
            scrub_radius,
            roll_centre_height: rc.map(|p| (p - cp_f).dot(&n_line)),
            roll_centre_lateral: rc.map(|p| p.x),
            anti_drive: anti(self.car.drive_bias, self.car.drive_inboard),
            anti_brake: anti(self.car.brake_bias, self.car.brake_inboard),
            half_track_change: cp.y - reference.cp.y,
            wheelbase_change: wheelbase_sign * (cp.x - reference.cp.x),
            lca3_free_radius: free(&w.lca3),
            uca3_free_radius: free(&w.uca3),
            tr2_free_radius: free(&w.tr2),
            lca3_wcn_distance: depth(&w.lca3),
            uca3_wcn_distance: depth(&w.uca3),
            tr2_wcn_distance: depth(&w.tr2),
            camber_body,
            kingpin_offset,
            fvsa_length,
            fvsa_height,
            svsa_length,
            svsa_height,
            wheel_centre_travel: w.wcn.z - h[WCN].z,
            lca3_travel: w.lca3.z - h[LCA3].z,
        }
    }
}
