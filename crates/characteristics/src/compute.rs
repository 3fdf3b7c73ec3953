//! The formulas.

use hardpoint_kinematics::{
    Axle, Corner, Hardpoint, Mode, Point, Pose, PoseError, TravelAt, Vehicle,
};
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
#[inline(always)]
fn plane_line(na: f64, nb: f64, n_fixed: f64, d: f64, fixed: f64) -> Vector3<f64> {
    Vector3::new(na, nb, -(d - n_fixed * fixed))
}

/// The plane through three points: normal and offset.
#[inline(always)]
fn plane(a: &Point, b: &Point, c: &Point) -> (Vector3<f64>, f64) {
    let n = (b - a).cross(&(c - a));
    (n, n.dot(a))
}

/// A finite 2-D point from homogeneous coordinates, or `None` at infinity.
#[inline(always)]
fn dehomogenise(h: &Vector3<f64>) -> Option<(f64, f64)> {
    let scale = h.x.abs().max(h.y.abs());
    if h.z.abs() <= PARALLEL_EPS * scale || h.z == 0.0 {
        None
    } else {
        let inv = 1.0 / h.z;
        Some((h.x * inv, h.y * inv))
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
    #[inline(always)]
    fn front_ic(&self, x_m: f64) -> Vector3<f64> {
        let ((nl, dl), (nu, du)) = (self.lower, self.upper);
        plane_line(nl.y, nl.z, nl.x, dl, x_m).cross(&plane_line(nu.y, nu.z, nu.x, du, x_m))
    }

    /// Side-view (body x–z) homogeneous instant centre at the plane `y = y0`.
    #[inline(always)]
    fn side_ic(&self, y0: f64) -> Vector3<f64> {
        let ((nl, dl), (nu, du)) = (self.lower, self.upper);
        plane_line(nl.x, nl.z, nl.y, dl, y0).cross(&plane_line(nu.x, nu.z, nu.y, du, y0))
    }
}

/// `atan2(y, x)` in degrees. For the small angles of suspension geometry (|y| < x) it is
/// `atan(y / x)` (fdlibm's, as the pure-Rust `libm` computes it, within an ulp of `atan2`);
/// elsewhere it is `atan2` itself.
#[inline(always)]
fn angle_deg(y: f64, x: f64) -> f64 {
    if x > 0.0 && y.abs() < x {
        fdlibm::atan(y / x).to_degrees()
    } else {
        y.atan2(x).to_degrees()
    }
}

/// [`angle_deg`] with `inv_x = 1 / x` given (one division shared by angles over one `x`).
#[inline(always)]
fn angle_deg_inv(y: f64, x: f64, inv_x: f64) -> f64 {
    if x > 0.0 && y.abs() < x {
        fdlibm::atan(y * inv_x).to_degrees()
    } else {
        y.atan2(x).to_degrees()
    }
}

/// `−asin(s)` in degrees: a camber angle from the sine `s` of the spin axis' elevation.
#[inline(always)]
fn camber_deg(s: f64) -> f64 {
    -fdlibm::asin(s).to_degrees()
}

/// The small-argument branches of fdlibm's `asin` and `atan` — the arguments suspension angles
/// have — inlined, with the same coefficients and operation order as the `libm` crate (so the
/// results are bit-identical to `libm::asin` / `libm::atan`, within an ulp of the correctly
/// rounded value), and `libm` itself for every other argument. No FMA, no tables, no call
/// into the system library.
// The coefficients are kept with fdlibm's published digits.
#[allow(clippy::excessive_precision)]
mod fdlibm {
    // Coefficients of fdlibm's e_asin.c and s_atan.c (Sun Microsystems, freely
    // redistributable), as in the `libm` crate.
    const P_S0: f64 = 1.666_666_666_666_666_574_15e-01;
    const P_S1: f64 = -3.255_658_186_224_009_154_05e-01;
    const P_S2: f64 = 2.012_125_321_348_629_258_81e-01;
    const P_S3: f64 = -4.005_553_450_067_941_140_27e-02;
    const P_S4: f64 = 7.915_349_942_898_145_321_76e-04;
    const P_S5: f64 = 3.479_331_075_960_211_675_70e-05;
    const Q_S1: f64 = -2.403_394_911_734_414_218_78e+00;
    const Q_S2: f64 = 2.020_945_760_233_505_694_71e+00;
    const Q_S3: f64 = -6.882_839_716_054_532_930_30e-01;
    const Q_S4: f64 = 7.703_815_055_590_193_527_91e-02;

    const AT: [f64; 11] = [
        3.333_333_333_333_293_180_27e-01,
        -1.999_999_999_987_648_324_76e-01,
        1.428_571_427_250_346_637_11e-01,
        -1.111_111_040_546_235_578_80e-01,
        9.090_887_133_436_506_561_96e-02,
        -7.691_876_205_044_829_994_95e-02,
        6.661_073_137_387_531_206_69e-02,
        -5.833_570_133_790_573_486_45e-02,
        4.976_877_994_615_932_360_17e-02,
        -3.653_157_274_421_691_552_70e-02,
        1.628_582_011_536_578_236_23e-02,
    ];

    /// `asin(x)`.
    #[inline(always)]
    pub fn asin(x: f64) -> f64 {
        let ax = x.abs();
        // 2^-26 ≤ |x| < 0.5: x + x R(x²).
        if (1.490_116_119_384_765_6e-8..0.5).contains(&ax) {
            let z = x * x;
            let p = z * (P_S0 + z * (P_S1 + z * (P_S2 + z * (P_S3 + z * (P_S4 + z * P_S5)))));
            let q = 1.0 + z * (Q_S1 + z * (Q_S2 + z * (Q_S3 + z * Q_S4)));
            x + x * (p / q)
        } else {
            libm::asin(x)
        }
    }

    /// `atan(x)`.
    #[inline(always)]
    pub fn atan(x: f64) -> f64 {
        let ax = x.abs();
        // 2^-27 ≤ |x| < 7/16: x − x (s1 + s2).
        if (7.450_580_596_923_828e-9..0.4375).contains(&ax) {
            let z = x * x;
            let w = z * z;
            let s1 =
                z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
            let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
            x - x * (s1 + s2)
        } else {
            libm::atan(x)
        }
    }

    #[cfg(test)]
    mod tests {
        #[test]
        fn bit_identical_to_libm() {
            let mut x = -1.0f64;
            while x <= 1.0 {
                for y in [x, x * 1e-3, x * 1e-8, x * 0.4375, x * 0.5] {
                    assert_eq!(
                        super::asin(y).to_bits(),
                        libm::asin(y).to_bits(),
                        "asin {y}"
                    );
                    assert_eq!(
                        super::atan(y).to_bits(),
                        libm::atan(y).to_bits(),
                        "atan {y}"
                    );
                }
                x += 1.0 / 4096.0 + 1e-9;
            }
            for y in [
                0.0,
                -0.0,
                0.5,
                -0.5,
                0.4375,
                1.490_116_119_384_765_6e-8,
                3.0,
                f64::NAN,
            ] {
                assert_eq!(
                    super::asin(y).to_bits(),
                    libm::asin(y).to_bits(),
                    "asin {y}"
                );
                assert_eq!(
                    super::atan(y).to_bits(),
                    libm::atan(y).to_bits(),
                    "atan {y}"
                );
            }
        }
    }
}

/// The factor of one anti-feature, `s · wheelbase / cg_height · bias · 100` (`s = +1` rear,
/// `−1` front), or `None` when the bias is zero (the anti-feature is then zero).
fn anti_factor(axle: Axle, vehicle: &Vehicle, bias: f64) -> Option<f64> {
    if bias == 0.0 {
        return None;
    }
    let s = match axle {
        Axle::Rear => 1.0,
        Axle::Front => -1.0,
    };
    Some(s * vehicle.wheelbase / vehicle.cg_height * bias * 100.0)
}

/// One anti-feature from the side-view instant centre `ic` (homogeneous x, z, w).
#[inline(always)]
fn anti(ic: &Vector3<f64>, from: &Point, factor: Option<f64>) -> Option<f64> {
    let Some(factor) = factor else {
        return Some(0.0);
    };
    // Direction from `from` to the IC, scaled by w (its sign cancels in the ratio).
    let dx = ic.x - ic.z * from.x;
    let dz = ic.y - ic.z * from.z;
    if dx.abs() <= PARALLEL_EPS * dz.abs() || dx == 0.0 {
        return None;
    }
    Some(dz / dx * factor)
}

/// What the characteristics of one corner need besides its poses, computed once per corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Context {
    axle: Axle,
    drive_inboard: bool,
    brake_inboard: bool,
    /// [`anti_factor`] of drive and brake.
    drive_factor: Option<f64>,
    brake_factor: Option<f64>,
    /// `+1` front, `−1` rear: the sign of the wheelbase change.
    wheelbase_sign: f64,
    /// LCA1, LCA2, UCA1, UCA2 (corner frame).
    pivots: [Point; 4],
    reference_cp: Point,
    reference_wcn_z: f64,
    reference_lca3_z: f64,
    /// Free radii and wheel-centre-plane distances of LCA3, UCA3, TR2: constants of the rigid
    /// upright, so they are computed once, at the reference.
    free: [f64; 3],
    depth: [f64; 3],
    /// The reference pose, prepared.
    reference: PoseData,
}

/// What the characteristics need of one pose alone: the planes of its arms and its spin axis.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Derived {
    planes: ArmPlanes,
    /// Unit spin axis, outboard.
    axis: Point,
}

/// A pose with what its characteristics need of it alone (the planes of its arms, its spin
/// axis), ready to be used as either wheel of a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseData {
    /// The pose.
    pub pose: Pose,
    derived: Derived,
}

#[inline(always)]
fn derive(pivots: &[Point; 4], pose: &Pose) -> Derived {
    let [l1, l2, u1, u2] = pivots;
    Derived {
        planes: ArmPlanes {
            lower: plane(l1, l2, &pose.lca3),
            upper: plane(u1, u2, &pose.uca3),
        },
        axis: pose.spin_axis(),
    }
}

impl Context {
    /// The context of `corner` on `axle` of `vehicle`.
    #[inline]
    pub fn new(corner: &Corner, axle: Axle, vehicle: &Vehicle) -> Self {
        let hp = corner.reference();
        let pivots = [
            hp[Hardpoint::Lca1],
            hp[Hardpoint::Lca2],
            hp[Hardpoint::Uca1],
            hp[Hardpoint::Uca2],
        ];
        let r = corner.reference_pose();
        let derived = derive(&pivots, &r);
        let a = derived.axis;
        let upright = [r.lca3, r.uca3, r.tr2];
        Context {
            axle,
            drive_inboard: vehicle.drive_inboard,
            brake_inboard: vehicle.brake_inboard,
            drive_factor: anti_factor(axle, vehicle, vehicle.drive_bias),
            brake_factor: anti_factor(axle, vehicle, vehicle.brake_bias),
            wheelbase_sign: match axle {
                Axle::Front => 1.0,
                Axle::Rear => -1.0,
            },
            pivots,
            reference_cp: r.cp,
            reference_wcn_z: r.wcn.z,
            reference_lca3_z: r.lca3.z,
            free: upright.map(|p| (p - r.wcn).cross(&a).norm()),
            depth: upright.map(|p| (p - r.wcn).dot(&a)),
            reference: PoseData { pose: r, derived },
        }
    }

    /// The axle the corner is on.
    pub fn axle(&self) -> Axle {
        self.axle
    }

    /// The reference pose (travel 0, steer 0), prepared.
    #[inline]
    pub fn reference(&self) -> &PoseData {
        &self.reference
    }

    /// Attaches the arm planes (and the spin axis) to a pose of this corner.
    #[inline]
    pub fn prepare(&self, pose: &Pose) -> PoseData {
        PoseData {
            pose: *pose,
            derived: derive(&self.pivots, pose),
        }
    }

    /// The optimiser's three positions in roll: down (−travel), reference and up (+travel),
    /// rack centred, of `corner` (the corner this context was made for). Each wheel's opposite
    /// is the other end of the stroke, so only two poses are solved.
    ///
    /// ```
    /// use hardpoint_characteristics::Context;
    /// use hardpoint_kinematics::{Suspension, TravelAt};
    /// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
    /// let corner = susp.corner()?;
    /// let ctx = Context::new(&corner, susp.axle, &susp.vehicle);
    /// let [down, reference, up] = ctx.roll3(&corner, 30.0, TravelAt::Lca3)?;
    /// assert!(down.camber < reference.camber && reference.camber < up.camber);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[inline]
    pub fn roll3(
        &self,
        corner: &Corner,
        travel: f64,
        at: TravelAt,
    ) -> Result<[Characteristics; 3], PoseError> {
        // Borrowed from the results rather than moved out of them: no copies of the poses.
        let [up, down] = corner.solve_rack_pair([travel, -travel], [0.0, 0.0], at);
        let (up, down) = match (&up, &down) {
            (Ok(u), Ok(d)) => (u, d),
            (Err(e), _) | (_, Err(e)) => return Err(*e),
        };
        let (du, dd) = (derive(&self.pivots, up), derive(&self.pivots, down));
        let r = &self.reference;
        Ok([
            self.eval(Mode::Roll, down, &dd, up, &du),
            self.eval(Mode::Roll, &r.pose, &r.derived, &r.pose, &r.derived),
            self.eval(Mode::Roll, up, &du, down, &dd),
        ])
    }

    /// The characteristics of `this` pose with the opposite wheel at `other` (a pose of the
    /// same corner, i.e. the opposite wheel in its own, mirrored, corner frame).
    #[inline]
    pub fn characteristics(
        &self,
        mode: Mode,
        this: &PoseData,
        other: &PoseData,
    ) -> Characteristics {
        self.eval(mode, &this.pose, &this.derived, &other.pose, &other.derived)
    }

    /// [`Context::characteristics`] of a pose and the opposite one, each with its [`Derived`].
    #[inline]
    fn eval(
        &self,
        mode: Mode,
        pose: &Pose,
        this: &Derived,
        other_pose: &Pose,
        other: &Derived,
    ) -> Characteristics {
        let a = this.axis;
        let cp = pose.cp;
        let cpo = Point::new(other_pose.cp.x, -other_pose.cp.y, other_pose.cp.z);

        // Ground frame: x_g = x, z_g = n = (0, ny, nz), y_g = n × x = (0, nz, −ny).
        let (ny, nz) = match mode {
            Mode::Roll => {
                // n ∝ (0, −d_z, d_y), d = CP − CP_other.
                let (dy, dz) = (cp.y - cpo.y, cp.z - cpo.z);
                let inv = 1.0 / (dz * dz + dy * dy).sqrt();
                (-dz * inv, dy * inv)
            }
            Mode::Bump => (0.0, 1.0),
        };
        // v·n and v·y_g of a vector v.
        let dot_n = |v: &Point| v.y * ny + v.z * nz;
        let dot_yg = |v: &Point| v.y * nz - v.z * ny;

        let a_n = dot_n(&a);
        let camber = camber_deg(a_n);
        // With a level ground (always in bump, at the reference in roll) the two cambers agree.
        let camber_body = if a_n == a.z { camber } else { camber_deg(a.z) };
        let toe = angle_deg(a.x, dot_yg(&a));
        let k = pose.uca3 - pose.lca3;
        let k_n = dot_n(&k);
        let k_y = dot_yg(&k);
        let inv_kn = 1.0 / k_n;
        let caster = angle_deg_inv(-k.x, k_n, inv_kn);
        let kingpin = angle_deg_inv(-k_y, k_n, inv_kn);
        // Kingpin axis ∩ ground plane (relative to the CP), and the axis at the wheel centre's
        // height.
        let lca3_cp = pose.lca3 - cp;
        let gc = lca3_cp + k * (-dot_n(&lca3_cp) * inv_kn);
        let wcn_lca3 = pose.wcn - pose.lca3;
        let wcn_kp = wcn_lca3 - k * (dot_n(&wcn_lca3) * inv_kn);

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
        let height = |(y, z): (f64, f64)| (y - cp.y) * ny + (z - cp.z) * nz;
        let fv = dehomogenise(&ic);

        // Side view: anti-features and side-view swing arm.
        let sic = this.planes.side_ic(cp.y);
        let drive_from = if self.drive_inboard { &pose.wcn } else { &cp };
        let brake_from = if self.brake_inboard { &pose.wcn } else { &cp };
        let sv = dehomogenise(&sic);

        Characteristics {
            camber,
            toe,
            caster,
            kingpin,
            caster_trail: gc.x,
            scrub_radius: -dot_yg(&gc),
            roll_centre_height: rc.map(height),
            roll_centre_lateral: rc.map(|(y, _)| y),
            anti_drive: anti(&sic, drive_from, self.drive_factor),
            anti_brake: anti(&sic, brake_from, self.brake_factor),
            half_track_change: cp.y - self.reference_cp.y,
            wheelbase_change: self.wheelbase_sign * (cp.x - self.reference_cp.x),
            lca3_free_radius: self.free[0],
            uca3_free_radius: self.free[1],
            tr2_free_radius: self.free[2],
            lca3_wcn_distance: self.depth[0],
            uca3_wcn_distance: self.depth[1],
            tr2_wcn_distance: self.depth[2],
            camber_body,
            kingpin_offset: dot_yg(&wcn_kp),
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
