//! The formulas: every characteristic of the positions in the lanes of `T`, from the wheels'
//! solved points (thesis §2.2; the definitions and signs are on [`Characteristics`]).

use super::*;

impl Shared {
    /// The characteristics of the positions in the lanes of `T`: the wheel `w` with the
    /// opposite wheel `o` (in its own, mirrored, corner frame), of corners with the reference
    /// values `refs`.
    #[inline(always)]
    pub(super) fn eval<T: Lane>(
        &self,
        refs: &Refs<T>,
        mode: Mode,
        w: &WheelLanes<T>,
        o: Opposite<'_, T>,
        g: Groups,
    ) -> Raw<T> {
        let c = T::splat;
        // What a group that is not needed leaves in its fields.
        let zero = c(0.0);
        let (a, cp, lca3, uca3, wcn) = (w.axis, w.cp, w.lca3, w.uca3, w.wcn);
        let ocp = match o {
            Opposite::Swap => cp.swap(),
            Opposite::Same => cp,
            Opposite::Other(o) => o.cp,
        };
        let cpo = V3::new(ocp.x, -ocp.y, ocp.z);

        // The normal of the ground line through both contact patches in the front view:
        // n ∝ (0, −d_z, d_y), d = CP − CP_other. The roll centre's height is measured from
        // this line in every mode (thesis §2.2.4); under a rack displacement the two contact
        // patches are at different heights even in bump mode.
        #[inline(always)]
        fn ground_normal<T: Lane>(cp: &V3<T>, cpo: &V3<T>) -> (T, T) {
            let (dy, dz) = (cp.y - cpo.y, cp.z - cpo.z);
            let inv = T::splat(1.0) / (dz * dz + dy * dy).sqrt();
            (-dz * inv, dy * inv)
        }
        // Ground frame of the angles: x_g = x, z_g = n = (0, ny, nz), y_g = n × x = (0, nz, −ny):
        // the ground line in roll mode, the body horizontal in bump mode.
        let (ny, nz) = match mode {
            Mode::Roll => ground_normal(&cp, &cpo),
            Mode::Bump => (c(0.0), c(1.0)),
        };
        // v·n and v·y_g of a vector v (functions, not closures, here and below: a closure
        // called more than once may be kept out of line, and then not compiled for AVX).
        #[inline(always)]
        fn dot_n<T: Lane>(v: &V3<T>, (ny, nz): (T, T)) -> T {
            v.y * ny + v.z * nz
        }
        #[inline(always)]
        fn dot_yg<T: Lane>(v: &V3<T>, (ny, nz): (T, T)) -> T {
            v.y * nz - v.z * ny
        }
        let n = (ny, nz);
        let deg = c(DEGREES);

        // Camber and body camber are arcsines, caster and kingpin arctangents: each two in
        // one call where both are needed (on one lane, `T = f64`, the two then share the
        // lanes of one two-lane call; bit for bit two calls).
        let (asin_camber, asin_body) = both(
            (g.has(Groups::CAMBER), g.has(Groups::CAMBER_BODY)),
            || dot_n(&a, n),
            || a.z,
            #[inline(always)]
            |x| math::asin(x),
            #[inline(always)]
            |x, y| math::asin_both(x, y),
            zero,
        );
        let camber = if g.has(Groups::CAMBER) {
            -asin_camber * deg
        } else {
            zero
        };
        let camber_body = if g.has(Groups::CAMBER_BODY) {
            -asin_body * deg
        } else {
            zero
        };
        let toe = if g.has(Groups::TOE) {
            let a_yg = dot_yg(&a, n);
            angle_lanes(a.x, a_yg, math::atan(a.x / a_yg))
        } else {
            zero
        };
        let k = uca3 - lca3;
        let k_n = dot_n(&k, n);
        let inv_kn = c(1.0) / k_n;
        let k_y = dot_yg(&k, n);
        let (atan_caster, atan_kingpin) = both(
            (g.has(Groups::CASTER), g.has(Groups::KINGPIN)),
            || -k.x * inv_kn,
            || -k_y * inv_kn,
            #[inline(always)]
            |x| math::atan(x),
            #[inline(always)]
            |x, y| math::atan_both(x, y),
            zero,
        );
        let caster = if g.has(Groups::CASTER) {
            angle_lanes(-k.x, k_n, atan_caster)
        } else {
            zero
        };
        let kingpin = if g.has(Groups::KINGPIN) {
            angle_lanes(-k_y, k_n, atan_kingpin)
        } else {
            zero
        };
        // Kingpin axis ∩ ground plane (relative to the CP), and the axis at the wheel centre's
        // height.
        let (caster_trail, scrub) = if g.has(Groups::GROUND_POINT) {
            let lca3_cp = lca3 - cp;
            let gc = lca3_cp + k.scale(-dot_n(&lca3_cp, n) * inv_kn);
            (gc.x, -dot_yg(&gc, n))
        } else {
            (zero, zero)
        };
        let offset = if g.has(Groups::OFFSET) {
            let wcn_lca3 = wcn - lca3;
            let wcn_kp = wcn_lca3 - k.scale(dot_n(&wcn_lca3, n) * inv_kn);
            dot_yg(&wcn_kp, n)
        } else {
            zero
        };

        // Front view: roll centre and front-view swing arm.
        let planes_this = &w.planes;
        let (rc, fv) = if g.has(Groups::FRONT) {
            let x_m = c(0.5) * (cp.x + cpo.x);
            let ic = planes_this.front_ic(x_m);
            let line_this = V3::new(cp.y, cp.z, c(1.0)).cross(&ic);
            // The line through the opposite wheel's CP and IC (mirrored). When that wheel is
            // this one with the lanes swapped (or the same), so are its IC (x_m is the same in
            // both lanes: the sum commutes) and its line, mirrored: (l_x, −l_y, −l_z), since
            // negating both y coordinates negates the last two components of the cross
            // product exactly. Bit for bit the general computation.
            let line_other = match o {
                Opposite::Swap => V3::new(line_this.x, -line_this.y, -line_this.z).swap(),
                Opposite::Same => V3::new(line_this.x, -line_this.y, -line_this.z),
                Opposite::Other(o) => {
                    let h = o.planes.front_ic(x_m);
                    let ic_o = V3::new(-h.x, h.y, h.z);
                    V3::new(cpo.y, cpo.z, c(1.0)).cross(&ic_o)
                }
            };
            (
                Dehomogenised::new(&line_this.cross(&line_other)),
                Dehomogenised::new(&ic),
            )
        } else {
            (Dehomogenised::zero(), Dehomogenised::zero())
        };

        // Side view: anti-features and side-view swing arm.
        let (sv, drive, brake) = if g.has(Groups::SIDE) {
            let sic = planes_this.side_ic(cp.y);
            let from = |inboard: bool| if inboard { wcn } else { cp };
            (
                Dehomogenised::new(&sic),
                Anti::new(&sic, &from(self.drive_inboard), self.drive_factor),
                Anti::new(&sic, &from(self.brake_inboard), self.brake_factor),
            )
        } else {
            (Dehomogenised::zero(), Anti::none(), Anti::none())
        };
        // The lengths and heights of the instant centres, in the lanes (what `finish` takes
        // of a lane whose point is finite).
        #[inline(always)]
        fn height<T: Lane>(p: &Dehomogenised<T>, cp: &V3<T>, (ny, nz): (T, T)) -> T {
            (p.x - cp.y) * ny + (p.y - cp.z) * nz
        }
        let (rc_height, fv_length, fv_height) = if g.has(Groups::FRONT) {
            let n_rc = match mode {
                Mode::Roll => n,
                Mode::Bump => ground_normal(&cp, &cpo),
            };
            (height(&rc, &cp, n_rc), cp.y - fv.x, height(&fv, &cp, n))
        } else {
            (zero, zero, zero)
        };
        let (sv_length, sv_height) = if g.has(Groups::SIDE) {
            (sv.x - cp.x, sv.y - cp.z)
        } else {
            (zero, zero)
        };
        Raw {
            camber,
            toe,
            caster,
            kingpin,
            camber_body,
            caster_trail,
            scrub,
            offset,
            half_track: cp.y - refs.cp_y,
            wheelbase: c(self.wheelbase_sign) * (cp.x - refs.cp_x),
            wc_travel: wcn.z - refs.wcn_z,
            lca3_travel: lca3.z - refs.lca3_z,
            rc,
            fv,
            sv,
            rc_height,
            fv_length,
            fv_height,
            sv_length,
            sv_height,
            drive,
            brake,
        }
    }

    /// Characteristic `c` of lane `i` of `r`, as [`Shared::finish`] gives it.
    #[inline(always)]
    pub(super) fn value<T: Lane>(
        &self,
        r: &Raw<T>,
        i: usize,
        c: Characteristic,
        free: &[f64; 3],
        depth: &[f64; 3],
    ) -> Option<f64> {
        use Characteristic::*;
        Some(match c {
            Camber => r.camber.get(i),
            Toe => r.toe.get(i),
            Caster => r.caster.get(i),
            Kingpin => r.kingpin.get(i),
            CasterTrail => r.caster_trail.get(i),
            ScrubRadius => r.scrub.get(i),
            RollCentreHeight => return r.rc.get(i).map(|_| r.rc_height.get(i)),
            RollCentreLateral => return r.rc.get(i).map(|(y, _)| y),
            AntiDrive => return r.drive.get(i, self.drive_factor),
            AntiBrake => return r.brake.get(i, self.brake_factor),
            HalfTrackChange => r.half_track.get(i),
            WheelbaseChange => r.wheelbase.get(i),
            Lca3FreeRadius => free[0],
            Uca3FreeRadius => free[1],
            Tr2FreeRadius => free[2],
            Lca3WcnDistance => depth[0],
            Uca3WcnDistance => depth[1],
            Tr2WcnDistance => depth[2],
            CamberBody => r.camber_body.get(i),
            KingpinOffset => r.offset.get(i),
            FvsaLength => return r.fv.get(i).map(|_| r.fv_length.get(i)),
            FvsaHeight => return r.fv.get(i).map(|_| r.fv_height.get(i)),
            SvsaLength => return r.sv.get(i).map(|_| r.sv_length.get(i)),
            SvsaHeight => return r.sv.get(i).map(|_| r.sv_height.get(i)),
            WheelCentreTravel => r.wc_travel.get(i),
            Lca3Travel => r.lca3_travel.get(i),
        })
    }

    /// The characteristics of lane `i` of `r` of a corner with the free radii `free` and
    /// wheel-centre-plane distances `depth`: the per-lane decisions (points at infinity,
    /// vertical side-view lines).
    #[inline(always)]
    pub(super) fn finish<T: Lane>(
        &self,
        r: &Raw<T>,
        i: usize,
        free: &[f64; 3],
        depth: &[f64; 3],
    ) -> Characteristics {
        let anti = |a: &Anti<T>, factor| a.get(i, factor);
        let (rc, fv, sv) = (r.rc.get(i), r.fv.get(i), r.sv.get(i));
        Characteristics {
            camber: r.camber.get(i),
            toe: r.toe.get(i),
            caster: r.caster.get(i),
            kingpin: r.kingpin.get(i),
            caster_trail: r.caster_trail.get(i),
            scrub_radius: r.scrub.get(i),
            roll_centre_height: rc.map(|_| r.rc_height.get(i)),
            roll_centre_lateral: rc.map(|(y, _)| y),
            anti_drive: anti(&r.drive, self.drive_factor),
            anti_brake: anti(&r.brake, self.brake_factor),
            half_track_change: r.half_track.get(i),
            wheelbase_change: r.wheelbase.get(i),
            lca3_free_radius: free[0],
            uca3_free_radius: free[1],
            tr2_free_radius: free[2],
            lca3_wcn_distance: depth[0],
            uca3_wcn_distance: depth[1],
            tr2_wcn_distance: depth[2],
            camber_body: r.camber_body.get(i),
            kingpin_offset: r.offset.get(i),
            fvsa_length: fv.map(|_| r.fv_length.get(i)),
            fvsa_height: fv.map(|_| r.fv_height.get(i)),
            svsa_length: sv.map(|_| r.sv_length.get(i)),
            svsa_height: sv.map(|_| r.sv_height.get(i)),
            wheel_centre_travel: r.wc_travel.get(i),
            lca3_travel: r.lca3_travel.get(i),
        }
    }
}

/// The characteristics of every lane before the per-lane decisions of [`Context::finish`].
pub(super) struct Raw<T> {
    pub(super) camber: T,
    pub(super) toe: T,
    pub(super) caster: T,
    pub(super) kingpin: T,
    pub(super) camber_body: T,
    pub(super) caster_trail: T,
    pub(super) scrub: T,
    pub(super) offset: T,
    pub(super) half_track: T,
    pub(super) wheelbase: T,
    pub(super) wc_travel: T,
    pub(super) lca3_travel: T,
    pub(super) rc: Dehomogenised<T>,
    pub(super) fv: Dehomogenised<T>,
    pub(super) sv: Dehomogenised<T>,
    /// Height of the roll centre above the ground, front-view swing-arm length and height,
    /// side-view swing-arm length and height (meaningful in a lane whose point is finite).
    pub(super) rc_height: T,
    pub(super) fv_length: T,
    pub(super) fv_height: T,
    pub(super) sv_length: T,
    pub(super) sv_height: T,
    pub(super) drive: Anti<T>,
    pub(super) brake: Anti<T>,
}

impl<T: Lane> Raw<T> {
    /// The values without a per-lane decision, in the order of [`plain_index`].
    #[inline(always)]
    pub(super) fn plain(&self) -> [T; PLAIN] {
        [
            self.camber,
            self.toe,
            self.caster,
            self.kingpin,
            self.camber_body,
            self.caster_trail,
            self.scrub,
            self.offset,
            self.half_track,
            self.wheelbase,
            self.wc_travel,
            self.lca3_travel,
        ]
    }

    /// The values of [`Raw::plain`], then those of [`table_index`] from [`PLAIN`] on as they
    /// are where [`Raw::decided`] (no lane at infinity, no vertical side-view line).
    #[inline(always)]
    pub(super) fn table(&self, drive_factor: Option<f64>, brake_factor: Option<f64>) -> [T; TABLE] {
        let p = self.plain();
        let anti = |a: &Anti<T>, factor: Option<f64>| match factor {
            Some(_) => a.value,
            None => T::splat(0.0),
        };
        [
            p[0],
            p[1],
            p[2],
            p[3],
            p[4],
            p[5],
            p[6],
            p[7],
            p[8],
            p[9],
            p[10],
            p[11],
            self.rc_height,
            self.rc.x,
            anti(&self.drive, drive_factor),
            anti(&self.brake, brake_factor),
            self.fv_length,
            self.fv_height,
            self.sv_length,
            self.sv_height,
        ]
    }

    /// No lane needs a per-lane decision: no point at infinity, no vertical side-view line.
    #[inline(always)]
    pub(super) fn decided(&self) -> bool {
        self.rc.all_finite
            && self.fv.all_finite
            && self.sv.all_finite
            && self.drive.all_ok
            && self.brake.all_ok
    }

    /// Whether every characteristic of every lane is certainly finite, so that
    /// [`Characteristics::check`] would pass for each (a cheap test in the lanes; `false`
    /// means "check each field", not "some field is not finite").
    #[inline(always)]
    pub(super) fn all_finite(&self) -> bool {
        // Every value `finish` reads is in the sum but the corner's constants, which are
        // always finite (`Context::free`), so the sum is finite only if they all are (a NaN
        // or infinity makes it NaN or infinite). Points at infinity or near-vertical
        // side-view lines: the full check decides.
        let flags =
            self.rc.all_finite && self.fv.all_finite && self.sv.all_finite && self.drive.all_ok;
        // Added as a tree, not in a row: a chain of 19 dependent additions kept the
        // evaluation's last instructions waiting (the order does not matter for the test).
        let sum = (((self.camber + self.toe) + (self.caster + self.kingpin))
            + ((self.camber_body + self.caster_trail) + (self.scrub + self.offset)))
            + (((self.half_track + self.wheelbase) + (self.wc_travel + self.lca3_travel))
                + ((self.rc.x + self.rc_height) + (self.fv_length + self.fv_height)))
            + ((self.sv_length + self.sv_height) + (self.drive.value + self.brake.value));
        flags && self.brake.all_ok && sum.all_finite()
    }
}

impl<T: Lane> Anti<T> {
    /// The anti-feature of lane `i` with the factor `factor` ([`anti_factor`]): zero without
    /// a factor, `None` for a vertical line.
    #[inline(always)]
    pub(super) fn get(&self, i: usize, factor: Option<f64>) -> Option<f64> {
        if factor.is_none() {
            return Some(0.0);
        }
        if self.all_ok {
            return Some(self.value.get(i));
        }
        let (dx, dz) = (self.dx.get(i), self.dz.get(i));
        if dx.abs() <= PARALLEL_EPS * dz.abs() || dx == 0.0 {
            None
        } else {
            Some(self.value.get(i))
        }
    }
}

/// One anti-feature in every lane: the side-view line from the CP or WCN to the IC.
pub(super) struct Anti<T> {
    pub(super) dx: T,
    pub(super) dz: T,
    /// `dz/dx · factor`.
    pub(super) value: T,
    /// No lane is (near) vertical.
    pub(super) all_ok: bool,
}

impl<T: Lane> Anti<T> {
    /// The anti-feature of the side-view line from `from` (CP or WCN) to the instant centre
    /// `sic` (homogeneous), `factor` ([`anti_factor`]) times its slope.
    #[inline(always)]
    pub(super) fn new(sic: &V3<T>, from: &V3<T>, factor: Option<f64>) -> Self {
        // Direction from `from` to the IC, scaled by w (its sign cancels in the ratio).
        let dx = sic.x - sic.z * from.x;
        let dz = sic.y - sic.z * from.z;
        // A vertical line (no anti-feature) where |dx| ≤ ε |dz|, decided lane by lane unless
        // no lane comes near it.
        let all_ok = (T::splat(PARALLEL_EPS) * dz.abs()).all_lt(dx.abs());
        Anti {
            dx,
            dz,
            value: dz / dx * T::splat(factor.unwrap_or(0.0)),
            all_ok,
        }
    }

    /// No anti-feature computed (the group is not needed).
    #[inline(always)]
    pub(super) fn none() -> Self {
        Anti {
            dx: T::splat(1.0),
            dz: T::splat(0.0),
            value: T::splat(0.0),
            all_ok: true,
        }
    }
}

/// `180/π`, as `f64::to_degrees` multiplies by it.
pub(super) const DEGREES: f64 = 57.295_779_513_082_32;

/// `atan2(y, x)` in degrees in every lane, given `atan_ratio = atan(y / x)` (or of
/// `y · (1/x)`, by [`math::atan`]): for the small angles of suspension geometry (0 < |y| < x)
/// `atan_ratio` (within an ulp of `atan2`), elsewhere `atan2` itself.
#[inline(always)]
pub(super) fn angle_lanes<T: Lane>(y: T, x: T, atan_ratio: T) -> T {
    let fast = atan_ratio * T::splat(DEGREES);
    // |y| < x implies 0 ≤ |y| < x (and is false for NaN): one comparison.
    if y.abs().all_lt(x) {
        return fast;
    }
    T::from_fn(|i| {
        let (y, x) = (y.get(i), x.get(i));
        if y.abs() < x {
            fast.get(i)
        } else {
            y.atan2(x) * DEGREES
        }
    })
}

/// `(f(a()), f(b()))` of the arguments that are `needed` (`zero` for the others), computed
/// with `f_both` when both are.
#[inline(always)]
pub(super) fn both<T: Lane>(
    needed: (bool, bool),
    a: impl FnOnce() -> T,
    b: impl FnOnce() -> T,
    f: impl Fn(T) -> T,
    f_both: impl FnOnce(T, T) -> (T, T),
    zero: T,
) -> (T, T) {
    match needed {
        (true, true) => f_both(a(), b()),
        (true, false) => (f(a()), zero),
        (false, true) => (zero, f(b())),
        (false, false) => (zero, zero),
    }
}

/// The planes of the lower (LCA1, LCA2, LCA3) and upper (UCA1, UCA2, UCA3) arms in every
/// lane: normal `n = (P2 − P1) × (P3 − P1)` and offset `n · P1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct PlaneLanes<T> {
    pub(super) lower: (V3<T>, T),
    pub(super) upper: (V3<T>, T),
}

impl<T: Lane> PlaneLanes<T> {
    /// The arm planes of a pose with ball joints `lca3`, `uca3`, given the inner pivots as
    /// `[LCA1, LCA2 − LCA1, UCA1, UCA2 − UCA1]` (the pivot axes are the same in every pose,
    /// so they are subtracted once per corner; the same bits as per pose).
    #[inline(always)]
    pub(super) fn new(pivots: &[Point; 4], lca3: &V3<T>, uca3: &V3<T>) -> Self {
        let p = pivots;
        let lanes = [
            V3::splat(&p[0]),
            V3::splat(&p[1]),
            V3::splat(&p[2]),
            V3::splat(&p[3]),
        ];
        PlaneLanes::of_lanes(&lanes, lca3, uca3)
    }

    /// [`PlaneLanes::new`] with pivots of their own in every lane (one corner per lane).
    #[inline(always)]
    pub(super) fn of_lanes(pivots: &[V3<T>; 4], lca3: &V3<T>, uca3: &V3<T>) -> Self {
        // A function and plain indexing, not a closure and `array::map`: called twice, or
        // through `map`'s own functions, they were kept out of line (and not compiled for
        // AVX).
        #[inline(always)]
        fn plane<T: Lane>(a: &V3<T>, axis: &V3<T>, c: &V3<T>) -> (V3<T>, T) {
            let n = axis.cross(&(*c - *a));
            (n, n.dot(a))
        }
        PlaneLanes {
            lower: plane(&pivots[0], &pivots[1], lca3),
            upper: plane(&pivots[2], &pivots[3], uca3),
        }
    }

    /// Front-view (body y–z) homogeneous instant centre at the plane `x = x_m`: the lines
    /// `(n_y, n_z, −(d − n_x x_m))` of the two planes, crossed.
    #[inline(always)]
    pub(super) fn front_ic(&self, x_m: T) -> V3<T> {
        let ((nl, dl), (nu, du)) = (&self.lower, &self.upper);
        let l = V3::new(nl.y, nl.z, -(*dl - nl.x * x_m));
        let u = V3::new(nu.y, nu.z, -(*du - nu.x * x_m));
        l.cross(&u)
    }

    /// Side-view (body x–z) homogeneous instant centre at the plane `y = y0`.
    #[inline(always)]
    pub(super) fn side_ic(&self, y0: T) -> V3<T> {
        let ((nl, dl), (nu, du)) = (&self.lower, &self.upper);
        let l = V3::new(nl.x, nl.z, -(*dl - nl.y * y0));
        let u = V3::new(nu.x, nu.z, -(*du - nu.y * y0));
        l.cross(&u)
    }
}

/// Homogeneous 2-D points of every lane with their finite coordinates (computed in all
/// lanes; a lane at infinity gives `None`).
pub(super) struct Dehomogenised<T> {
    pub(super) h: V3<T>,
    pub(super) x: T,
    pub(super) y: T,
    /// Every lane is finite (decided with vector compares; else lane by lane).
    pub(super) all_finite: bool,
}

impl<T: Lane> Dehomogenised<T> {
    #[inline(always)]
    pub(super) fn new(h: &V3<T>) -> Self {
        let inv = T::splat(1.0) / h.z;
        // |h_z| > ε (|h_x| + |h_y|) in every lane: one comparison, sufficient for the test of
        // `get`, |h_z| > ε max(|h_x|, |h_y|) (false for NaN, zeros: then `get` decides lane by
        // lane).
        let (az, eps) = (h.z.abs(), T::splat(PARALLEL_EPS));
        let all_finite = (eps * (h.x.abs() + h.y.abs())).all_lt(az);
        Dehomogenised {
            h: *h,
            x: h.x * inv,
            y: h.y * inv,
            all_finite,
        }
    }

    /// The origin in every lane (what a group that is not needed leaves).
    #[inline(always)]
    pub(super) fn zero() -> Self {
        let zero = T::splat(0.0);
        Dehomogenised {
            h: V3::new(zero, zero, T::splat(1.0)),
            x: zero,
            y: zero,
            all_finite: true,
        }
    }

    /// Lane `i`, or `None` when it is at infinity.
    #[inline(always)]
    pub(super) fn get(&self, i: usize) -> Option<(f64, f64)> {
        if self.all_finite {
            return Some((self.x.get(i), self.y.get(i)));
        }
        let (hx, hy, hz) = (self.h.x.get(i), self.h.y.get(i), self.h.z.get(i));
        let scale = hx.abs().max(hy.abs());
        if hz.abs() <= PARALLEL_EPS * scale || hz == 0.0 {
            None
        } else {
            Some((self.x.get(i), self.y.get(i)))
        }
    }
}
