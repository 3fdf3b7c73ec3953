//! The formulas.

use hardpoint_kinematics::{Axle, Corner, Hardpoint, Mode, Point, Pose, Vehicle};
use nalgebra::Vector3;

/// Relative size below which a homogeneous point is taken to be at infinity.
const PARALLEL_EPS: f64 = 1e-12;

/// The characteristics of one position of the corner.
///
/// Units: degrees, millimetres, percent. "Inboard" is towards the vehicle centreline.
/// `k = UCA3 − LCA3` is the kingpin axis, `a = (WCN − SPN)/|WCN − SPN|` the spin axis pointing
/// outboard, `CP` the contact patch, `G` the point where the kingpin axis meets the ground
/// plane. `x_g, y_g, z_g` is the ground frame of the crate docs (y_g outboard).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Characteristics {
    /// Camber (deg): angle between the spin axis and the ground plane, `−asin(a·z_g)`;
    /// negative when the top of the wheel leans inboard. The thesis uses the same sign.
    pub camber: f64,
    /// Toe (deg): top-view angle of the spin axis to the lateral axis in the ground plane,
    /// `atan2(a·x_g, a·y_g)`; positive toe-in (the front of the wheel points inboard).
    pub toe: f64,
    /// Caster (deg): side-view angle of the kingpin axis from the ground normal,
    /// `atan2(−k·x_g, k·z_g)`; positive when the top of the axis leans rearward.
    pub caster: f64,
    /// Kingpin inclination (deg): front-view angle of the kingpin axis from the ground normal,
    /// `atan2(−k·y_g, k·z_g)`; positive when the top of the axis leans inboard.
    pub kingpin: f64,
    /// Mechanical (caster) trail (mm): `(G − CP)·x_g`; positive when G is ahead of the CP.
    pub caster_trail: f64,
    /// Scrub radius (mm): lateral distance `−(G − CP)·y_g`; positive when G is inboard of the
    /// CP. **The thesis prints the opposite sign** (VulpesR: thesis −10.3, here +10.31).
    pub scrub_radius: f64,
    /// Roll-centre height (mm), thesis §2.2.4: in the body's front-view plane at the mean x of
    /// both contact patches, each side's instant centre is where its lower and upper arm planes
    /// cut that plane (parallel arms: the IC is at infinity, and the CP–IC line is parallel to
    /// the arms); the CP–IC lines of both sides meet at the roll centre. Signed distance from
    /// the ground line, positive above. `None` when the two CP–IC lines are parallel.
    pub roll_centre_height: Option<f64>,
    /// Lateral position of the roll centre (mm) from the vehicle centreline, positive towards
    /// the modelled corner. `None` as for the height.
    pub roll_centre_lateral: Option<f64>,
    /// Anti-squat (rear) / anti-rise (front) under drive (%). Side view of the body in the
    /// plane `y = CP.y`: the instant centre IC of the lower and upper arm planes, and the line
    /// from the CP (drive outboard, hub motors) or from the WCN (drive inboard, driveshafts) to
    /// the IC, at angle θ: `anti = s · tanθ · wheelbase / cg_height · drive_bias · 100`, with
    /// `tanθ = (IC_z − P_z)/(IC_x − P_x)` (x forward, z up) and `s = +1` rear, `−1` front, so
    /// that positive values resist squat/rise (Milliken). Zero when the bias is zero; `None`
    /// when the line is vertical. The thesis code pairs inboard/outboard the other way round.
    pub anti_drive: Option<f64>,
    /// Anti-lift (rear) / anti-dive (front) under braking (%), as
    /// [`Characteristics::anti_drive`] with the brake bias and the brakes' position.
    pub anti_brake: Option<f64>,
    /// Half-track change (mm): lateral (body y) displacement of the CP from the reference
    /// pose, positive outboard.
    pub half_track_change: f64,
    /// Wheelbase change (mm): change of this axle's contribution to the wheelbase — the CP's
    /// longitudinal displacement from the reference pose, positive forward on a front axle and
    /// rearward on a rear axle. **The thesis prints the raw forward displacement** (rear axle:
    /// the opposite sign).
    pub wheelbase_change: f64,
    /// Distance of LCA3 from the spin axis (mm).
    pub lca3_free_radius: f64,
    /// Distance of UCA3 from the spin axis (mm).
    pub uca3_free_radius: f64,
    /// Distance of TR2 from the spin axis (mm).
    pub tr2_free_radius: f64,
    /// Signed distance of LCA3 from the wheel-centre plane, `(LCA3 − WCN)·a` (mm), negative
    /// inboard.
    pub lca3_wcn_distance: f64,
    /// Signed distance of UCA3 from the wheel-centre plane (mm), negative inboard.
    pub uca3_wcn_distance: f64,
    /// Signed distance of TR2 from the wheel-centre plane (mm), negative inboard.
    pub tr2_wcn_distance: f64,
    /// Camber relative to the body (deg): `−asin(a·z)` with the body vertical `z`.
    pub camber_body: f64,
    /// Kingpin offset at the wheel centre (spindle length, mm): lateral distance `(WCN − K)·y_g`
    /// from the point K of the kingpin axis at the wheel centre's height above the ground to the
    /// WCN; positive when the axis is inboard of the wheel centre.
    pub kingpin_offset: f64,
    /// Front-view swing-arm length (mm): `CP.y − IC.y` in the front-view plane of the roll
    /// centre; positive when the instant centre is inboard of the CP. `None` for parallel arms.
    pub fvsa_length: Option<f64>,
    /// Front-view instant-centre height above the ground line (mm). `None` for parallel arms.
    pub fvsa_height: Option<f64>,
    /// Side-view swing-arm length (mm): `IC.x − CP.x` in the plane `y = CP.y`; positive when the
    /// side-view instant centre is ahead of the CP. `None` for parallel arms.
    pub svsa_length: Option<f64>,
    /// Side-view instant-centre height above the CP (mm, body vertical). `None` for parallel
    /// arms.
    pub svsa_height: Option<f64>,
    /// Vertical (body) displacement of the wheel centre from the reference pose (mm).
    pub wheel_centre_travel: f64,
    /// Vertical (body) displacement of LCA3 from the reference pose (mm).
    pub lca3_travel: f64,
}

/// The homogeneous 2-D line `(n_a, n_b, −(d − n_fixed·fixed))` in which the plane `n·p = d`
/// cuts the plane where the third coordinate equals `fixed`.
#[inline]
fn plane_line(na: f64, nb: f64, n_fixed: f64, d: f64, fixed: f64) -> Vector3<f64> {
    Vector3::new(na, nb, -(d - n_fixed * fixed))
}

/// The plane through three points: normal and offset.
#[inline]
fn plane(a: &Point, b: &Point, c: &Point) -> (Vector3<f64>, f64) {
    let n = (b - a).cross(&(c - a));
    (n, n.dot(a))
}

/// A finite 2-D point from homogeneous coordinates, or `None` at infinity.
#[inline]
fn dehomogenise(h: &Vector3<f64>) -> Option<(f64, f64)> {
    let scale = h.x.abs().max(h.y.abs());
    if h.z.abs() <= PARALLEL_EPS * scale || h.z == 0.0 {
        None
    } else {
        Some((h.x / h.z, h.y / h.z))
    }
}

/// The planes of the lower (LCA1, LCA2, LCA3) and upper (UCA1, UCA2, UCA3) arms of a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ArmPlanes {
    lower: (Vector3<f64>, f64),
    upper: (Vector3<f64>, f64),
}

impl ArmPlanes {
    /// Front-view (body y–z) homogeneous instant centre at the plane `x = x_m`.
    #[inline]
    fn front_ic(&self, x_m: f64) -> Vector3<f64> {
        let ((nl, dl), (nu, du)) = (self.lower, self.upper);
        plane_line(nl.y, nl.z, nl.x, dl, x_m).cross(&plane_line(nu.y, nu.z, nu.x, du, x_m))
    }

    /// Side-view (body x–z) homogeneous instant centre at the plane `y = y0`.
    #[inline]
    fn side_ic(&self, y0: f64) -> Vector3<f64> {
        let ((nl, dl), (nu, du)) = (self.lower, self.upper);
        plane_line(nl.x, nl.z, nl.y, dl, y0).cross(&plane_line(nu.x, nu.z, nu.y, du, y0))
    }
}

/// `atan2(y, x)` in degrees. For the small angles of suspension geometry (|y| < x) it uses
/// `asin(y / √(x² + y²))`, which libm evaluates several times faster than `atan2`, with an
/// error amplification of at most √2 (a few ulp); elsewhere it is `atan2` itself.
#[inline]
fn angle_deg(y: f64, x: f64) -> f64 {
    if x > 0.0 && y.abs() < x {
        (y / (x * x + y * y).sqrt()).asin().to_degrees()
    } else {
        y.atan2(x).to_degrees()
    }
}

/// One anti-feature from the side-view instant centre `ic` (homogeneous x, z, w).
#[inline]
fn anti(ic: &Vector3<f64>, from: &Point, axle: Axle, vehicle: &Vehicle, bias: f64) -> Option<f64> {
    if bias == 0.0 {
        return Some(0.0);
    }
    // Direction from `from` to the IC, scaled by w (its sign cancels in the ratio).
    let dx = ic.x - ic.z * from.x;
    let dz = ic.y - ic.z * from.z;
    if dx.abs() <= PARALLEL_EPS * dz.abs() || dx == 0.0 {
        return None;
    }
    let s = match axle {
        Axle::Rear => 1.0,
        Axle::Front => -1.0,
    };
    Some(s * dz / dx * vehicle.wheelbase / vehicle.cg_height * bias * 100.0)
}

/// What the characteristics of one corner need besides its poses, computed once per corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Context {
    axle: Axle,
    vehicle: Vehicle,
    /// LCA1, LCA2, UCA1, UCA2 (corner frame).
    pivots: [Point; 4],
    reference_cp: Point,
    reference_wcn_z: f64,
    reference_lca3_z: f64,
    /// Free radii and wheel-centre-plane distances of LCA3, UCA3, TR2: constants of the rigid
    /// upright, so they are computed once, at the reference.
    free: [f64; 3],
    depth: [f64; 3],
}

/// A pose with the planes of its arms, ready to be used as either wheel of a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseData {
    /// The pose.
    pub pose: Pose,
    planes: ArmPlanes,
}

impl Context {
    /// The context of `corner` on `axle` of `vehicle`.
    pub fn new(corner: &Corner, axle: Axle, vehicle: &Vehicle) -> Self {
        let hp = corner.reference();
        let r = corner.reference_pose();
        let a = r.spin_axis();
        let upright = [r.lca3, r.uca3, r.tr2];
        Context {
            axle,
            vehicle: *vehicle,
            pivots: [
                hp[Hardpoint::Lca1],
                hp[Hardpoint::Lca2],
                hp[Hardpoint::Uca1],
                hp[Hardpoint::Uca2],
            ],
            reference_cp: r.cp,
            reference_wcn_z: r.wcn.z,
            reference_lca3_z: r.lca3.z,
            free: upright.map(|p| (p - r.wcn).cross(&a).norm()),
            depth: upright.map(|p| (p - r.wcn).dot(&a)),
        }
    }

    /// Attaches the arm planes to a pose of this corner.
    #[inline]
    pub fn prepare(&self, pose: &Pose) -> PoseData {
        let [l1, l2, u1, u2] = &self.pivots;
        PoseData {
            pose: *pose,
            planes: ArmPlanes {
                lower: plane(l1, l2, &pose.lca3),
                upper: plane(u1, u2, &pose.uca3),
            },
        }
    }

    /// The characteristics of `this` pose with the opposite wheel at `other` (a pose of the
    /// same corner, i.e. the opposite wheel in its own, mirrored, corner frame).
    pub fn characteristics(
        &self,
        mode: Mode,
        this: &PoseData,
        other: &PoseData,
    ) -> Characteristics {
        let pose = &this.pose;
        let vehicle = &self.vehicle;
        let a = pose.spin_axis();
        let cp = pose.cp;
        let cpo = Point::new(other.pose.cp.x, -other.pose.cp.y, other.pose.cp.z);

        // Ground frame: x_g = x, z_g = n, y_g = n × x = (0, n_z, −n_y).
        let n = match mode {
            Mode::Roll => {
                let d = cp - cpo;
                Vector3::new(0.0, -d.z, d.y).normalize()
            }
            Mode::Bump => Vector3::new(0.0, 0.0, 1.0),
        };
        let yg = Vector3::new(0.0, n.z, -n.y);

        let camber = -a.dot(&n).asin().to_degrees();
        let toe = angle_deg(a.x, a.dot(&yg));
        let k = pose.uca3 - pose.lca3;
        let k_n = k.dot(&n);
        let k_y = k.dot(&yg);
        let caster = angle_deg(-k.x, k_n);
        let kingpin = angle_deg(-k_y, k_n);
        // Kingpin axis ∩ ground plane, and the axis at the wheel centre's height.
        let gc = pose.lca3 + k * ((cp - pose.lca3).dot(&n) / k_n) - cp;
        let kp_at_wcn = pose.lca3 + k * ((pose.wcn - pose.lca3).dot(&n) / k_n);

        // Front view: roll centre and front-view swing arm.
        let x_m = 0.5 * (cp.x + cpo.x);
        let ic = this.planes.front_ic(x_m);
        let ic_o = {
            let h = other.planes.front_ic(x_m);
            Vector3::new(-h.x, h.y, h.z)
        };
        let line_this = Vector3::new(cp.y, cp.z, 1.0).cross(&ic);
        let line_other = Vector3::new(cpo.y, cpo.z, 1.0).cross(&ic_o);
        let rc = dehomogenise(&line_this.cross(&line_other));
        let height = |(y, z): (f64, f64)| (y - cp.y) * n.y + (z - cp.z) * n.z;
        let fv = dehomogenise(&ic);

        // Side view: anti-features and side-view swing arm.
        let sic = this.planes.side_ic(cp.y);
        let drive_from = if vehicle.drive_inboard { pose.wcn } else { cp };
        let brake_from = if vehicle.brake_inboard { pose.wcn } else { cp };
        let sv = dehomogenise(&sic);

        let wb_sign = match self.axle {
            Axle::Front => 1.0,
            Axle::Rear => -1.0,
        };
        Characteristics {
            camber,
            toe,
            caster,
            kingpin,
            caster_trail: gc.x,
            scrub_radius: -gc.dot(&yg),
            roll_centre_height: rc.map(height),
            roll_centre_lateral: rc.map(|(y, _)| y),
            anti_drive: anti(&sic, &drive_from, self.axle, vehicle, vehicle.drive_bias),
            anti_brake: anti(&sic, &brake_from, self.axle, vehicle, vehicle.brake_bias),
            half_track_change: cp.y - self.reference_cp.y,
            wheelbase_change: wb_sign * (cp.x - self.reference_cp.x),
            lca3_free_radius: self.free[0],
            uca3_free_radius: self.free[1],
            tr2_free_radius: self.free[2],
            lca3_wcn_distance: self.depth[0],
            uca3_wcn_distance: self.depth[1],
            tr2_wcn_distance: self.depth[2],
            camber_body: -a.z.asin().to_degrees(),
            kingpin_offset: (pose.wcn - kp_at_wcn).dot(&yg),
            fvsa_length: fv.map(|(y, _)| cp.y - y),
            fvsa_height: fv.map(height),
            svsa_length: sv.map(|(x, _)| x - cp.x),
            svsa_height: sv.map(|(_, z)| z - cp.z),
            wheel_centre_travel: pose.wcn.z - self.reference_wcn_z,
            lca3_travel: pose.lca3.z - self.reference_lca3_z,
        }
    }
}

/// Computes the characteristics of `pose` of `corner` on `axle` of `vehicle`.
///
/// `other` is the pose of the opposite wheel of the axle, given in *its own* corner frame
/// (i.e. solved on the same corner; it is mirrored here). `mode` selects the ground plane.
/// For many positions of one corner, build a [`Context`] once instead.
pub fn compute(
    corner: &Corner,
    axle: Axle,
    vehicle: &Vehicle,
    mode: Mode,
    pose: &Pose,
    other: &Pose,
) -> Characteristics {
    let ctx = Context::new(corner, axle, vehicle);
    ctx.characteristics(mode, &ctx.prepare(pose), &ctx.prepare(other))
}
