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

/// Front-view (body y–z) homogeneous instant centre of a pose at the plane `x = x_m`.
#[inline]
fn front_ic(corner: &Corner, pose: &Pose, x_m: f64) -> Vector3<f64> {
    let hp = corner.reference();
    let (nl, dl) = plane(&hp[Hardpoint::Lca1], &hp[Hardpoint::Lca2], &pose.lca3);
    let (nu, du) = plane(&hp[Hardpoint::Uca1], &hp[Hardpoint::Uca2], &pose.uca3);
    let ll = plane_line(nl.y, nl.z, nl.x, dl, x_m);
    let lu = plane_line(nu.y, nu.z, nu.x, du, x_m);
    ll.cross(&lu)
}

/// Side-view (body x–z) homogeneous instant centre of a pose at the plane `y = y0`.
#[inline]
fn side_ic(corner: &Corner, pose: &Pose, y0: f64) -> Vector3<f64> {
    let hp = corner.reference();
    let (nl, dl) = plane(&hp[Hardpoint::Lca1], &hp[Hardpoint::Lca2], &pose.lca3);
    let (nu, du) = plane(&hp[Hardpoint::Uca1], &hp[Hardpoint::Uca2], &pose.uca3);
    let ll = plane_line(nl.x, nl.z, nl.y, dl, y0);
    let lu = plane_line(nu.x, nu.z, nu.y, du, y0);
    ll.cross(&lu)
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

/// Computes the characteristics of `pose` of `corner`.
///
/// `other` is the pose of the opposite wheel of the axle, given in *its own* corner frame
/// (i.e. solved on the same corner and mirrored here); `reference` is this corner's reference
/// pose (for the track and wheelbase changes). `mode` selects the ground plane.
pub fn compute(
    corner: &Corner,
    axle: Axle,
    vehicle: &Vehicle,
    mode: Mode,
    pose: &Pose,
    other: &Pose,
    reference: &Pose,
) -> Characteristics {
    let mirror = |p: &Point| Point::new(p.x, -p.y, p.z);
    let a = pose.spin_axis();
    let cp = pose.cp;
    let cpo = mirror(&other.cp);

    // Ground frame: x_g = x, z_g = n, y_g = n × x = (0, n_z, −n_y).
    let n = match mode {
        Mode::Roll => {
            let d = cp - cpo;
            Vector3::new(0.0, -d.z, d.y).normalize()
        }
        Mode::Bump => Vector3::new(0.0, 0.0, 1.0),
    };
    let yg = Vector3::new(0.0, n.z, -n.y);

    let a_n = a.dot(&n);
    let camber = -a_n.asin().to_degrees();
    let toe = a.x.atan2(a.dot(&yg)).to_degrees();
    let k = pose.uca3 - pose.lca3;
    let k_n = k.dot(&n);
    let k_y = k.dot(&yg);
    let caster = (-k.x).atan2(k_n).to_degrees();
    let kingpin = (-k_y).atan2(k_n).to_degrees();
    // Kingpin axis ∩ ground plane.
    let g = pose.lca3 + k * ((cp - pose.lca3).dot(&n) / k_n);
    let gc = g - cp;
    let caster_trail = gc.x;
    let scrub_radius = -gc.dot(&yg);
    let kp_at_wcn = pose.lca3 + k * ((pose.wcn - pose.lca3).dot(&n) / k_n);
    let kingpin_offset = (pose.wcn - kp_at_wcn).dot(&yg);

    // Front view: roll centre and front-view swing arm.
    let x_m = 0.5 * (cp.x + cpo.x);
    let ic = front_ic(corner, pose, x_m);
    let ic_o = {
        let h = front_ic(corner, other, x_m);
        Vector3::new(-h.x, h.y, h.z)
    };
    let line_this = Vector3::new(cp.y, cp.z, 1.0).cross(&ic);
    let line_other = Vector3::new(cpo.y, cpo.z, 1.0).cross(&ic_o);
    let rc = dehomogenise(&line_this.cross(&line_other));
    let height = |(y, z): (f64, f64)| (y - cp.y) * n.y + (z - cp.z) * n.z;
    let fv = dehomogenise(&ic);

    // Side view: anti-features and side-view swing arm.
    let sic = side_ic(corner, pose, cp.y);
    let drive_from = if vehicle.drive_inboard { pose.wcn } else { cp };
    let brake_from = if vehicle.brake_inboard { pose.wcn } else { cp };
    let sv = dehomogenise(&sic);

    // Packaging.
    let free = |p: &Point| (p - pose.wcn).cross(&a).norm();
    let depth = |p: &Point| (p - pose.wcn).dot(&a);

    let wb_sign = match axle {
        Axle::Front => 1.0,
        Axle::Rear => -1.0,
    };
    Characteristics {
        camber,
        toe,
        caster,
        kingpin,
        caster_trail,
        scrub_radius,
        roll_centre_height: rc.map(height),
        roll_centre_lateral: rc.map(|(y, _)| y),
        anti_drive: anti(&sic, &drive_from, axle, vehicle, vehicle.drive_bias),
        anti_brake: anti(&sic, &brake_from, axle, vehicle, vehicle.brake_bias),
        half_track_change: cp.y - reference.cp.y,
        wheelbase_change: wb_sign * (cp.x - reference.cp.x),
        lca3_free_radius: free(&pose.lca3),
        uca3_free_radius: free(&pose.uca3),
        tr2_free_radius: free(&pose.tr2),
        lca3_wcn_distance: depth(&pose.lca3),
        uca3_wcn_distance: depth(&pose.uca3),
        tr2_wcn_distance: depth(&pose.tr2),
        camber_body: -a.z.asin().to_degrees(),
        kingpin_offset,
        fvsa_length: fv.map(|(y, _)| cp.y - y),
        fvsa_height: fv.map(height),
        svsa_length: sv.map(|(x, _)| x - cp.x),
        svsa_height: sv.map(|(_, z)| z - cp.z),
        wheel_centre_travel: pose.wcn.z - reference.wcn.z,
        lca3_travel: pose.lca3.z - reference.lca3.z,
    }
}
