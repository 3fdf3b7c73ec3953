//! The formulas.

use crate::Characteristic;
use hardpoint_kinematics::{
    Axle, Corner, Mode, Point, Pose, PoseError, PoseLanes, TravelAt, Vehicle,
};
use hardpoint_simd::lanes::{F64x2, FourLanes, Lane, Lane4, V3, math};
use hardpoint_simd::{self as simd, Isa};

mod batch;

pub use batch::{DesignBatch, DesignError, DesignResult};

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
    /// the ground line through both contact patches, positive above, in both modes (in bump
    /// mode too, where the other angles are body-referenced). `None` when the two CP–IC lines
    /// are parallel.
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

/// The poses at LCA3 travel `travel[k]` and corner-frame rack displacement `rack[k]` in lane
/// `k` of `T` (`N == T::LANES`), from one solve in the lanes; `None` where a lane is the
/// reference (travel and rack 0, where the single solve returns the input points exactly),
/// for inputs that are not finite, where a lane does not assemble or a point is not finite:
/// the callers then solve one by one for the errors.
#[inline(always)]
fn lanes_of<T: Lane, const N: usize>(
    corner: &Corner,
    travel: [f64; N],
    rack: [f64; N],
) -> Option<PoseLanes<T>> {
    debug_assert_eq!(N, T::LANES);
    let reference = (0..N).any(|k| travel[k] == 0.0 && rack[k] == 0.0);
    let finite = travel.iter().chain(&rack).all(|x| x.is_finite());
    if !finite || reference {
        return None;
    }
    // A `match`, not `Option::filter`: that generic function is called from so many places
    // that it is not always inlined into the copies of `simd::dispatch`.
    match corner.solve_lca3_lanes(T::from_fn(|k| travel[k]), T::from_fn(|k| rack[k])) {
        Ok(p) if p.all_finite() => Some(p),
        _ => None,
    }
}

/// The lanes of `v` into the first `T::LANES` entries of `row`.
#[inline(always)]
fn store<T: Lane>(v: T, row: &mut [f64]) {
    for (i, r) in row[..T::LANES].iter_mut().enumerate() {
        *r = v.get(i);
    }
}

/// `Ok` if every value of `out` is finite, else the error of the first that is not (down,
/// reference, up) for [`Context::roll3_values`].
#[inline(always)]
fn first_undefined(travel: f64, request: &Roll3Request, out: &[f64]) -> Result<(), PoseError> {
    // Four partial sums (vector additions): finite only if every value is (a NaN or an
    // infinity makes its sum NaN or infinite).
    let mut acc = [0.0f64; 4];
    let chunks = out.chunks_exact(4);
    for (a, v) in acc.iter_mut().zip(chunks.remainder()) {
        *a = *v;
    }
    for c in chunks {
        for k in 0..4 {
            acc[k] += c[k];
        }
    }
    if ((acc[0] + acc[1]) + (acc[2] + acc[3])).is_finite() {
        return Ok(());
    }
    // Some value is undefined or not finite (or a sum overflowed): the first of them.
    for p in Roll3Position::ALL {
        for (k, &(q, c)) in request.slots.iter().enumerate() {
            if q == p && !out[k].is_finite() {
                let travel = match p {
                    Roll3Position::Down => -travel,
                    Roll3Position::Reference => 0.0,
                    Roll3Position::Up => travel,
                };
                return Err(PoseError::Undefined {
                    characteristic: c.key(),
                    travel,
                    steer: 0.0,
                });
            }
        }
    }
    Ok(())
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

/// What the characteristics need of the axle and the vehicle: the same for every design of
/// one car.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Shared {
    axle: Axle,
    drive_inboard: bool,
    brake_inboard: bool,
    /// [`anti_factor`] of drive and brake.
    drive_factor: Option<f64>,
    brake_factor: Option<f64>,
    /// `+1` front, `−1` rear: the sign of the wheelbase change.
    wheelbase_sign: f64,
}

impl Shared {
    /// The axle and vehicle part of a [`Context`].
    #[inline(always)]
    fn new(axle: Axle, vehicle: &Vehicle) -> Self {
        Shared {
            axle,
            drive_inboard: vehicle.drive_inboard,
            brake_inboard: vehicle.brake_inboard,
            drive_factor: anti_factor(axle, vehicle, vehicle.drive_bias),
            brake_factor: anti_factor(axle, vehicle, vehicle.brake_bias),
            wheelbase_sign: match axle {
                Axle::Front => 1.0,
                Axle::Rear => -1.0,
            },
        }
    }
}

/// What the characteristics read of a corner's reference pose, in every lane (the
/// displacements are measured from it).
struct Refs<T> {
    cp_x: T,
    cp_y: T,
    wcn_z: T,
    lca3_z: T,
}

/// What [`Context`] keeps of a corner's reference, in every lane of `T`: [`Context::new`]
/// (one lane) and [`DesignBatch`] (a design per lane) both make it here.
struct ReferenceLanes<T> {
    /// LCA1, LCA2 − LCA1, UCA1, UCA2 − UCA1: each arm's first pivot and its pivot axis,
    /// which every pose's arm plane contains.
    pivots: [V3<T>; 4],
    refs: Refs<T>,
    /// `|d × a|` and `d · a` of `d` = LCA3, UCA3, TR2 − WCN and the spin axis `a`: the free
    /// radii and wheel-centre-plane distances, constants of the rigid upright.
    free: [T; 3],
    depth: [T; 3],
}

impl<T: Lane> ReferenceLanes<T> {
    /// Of the reference hardpoints `r` (corner frame, in the order of
    /// [`Hardpoint::ALL`](hardpoint_kinematics::Hardpoint::ALL)) with the reference contact
    /// patch `cp` and unit spin axis `axis`.
    #[inline(always)]
    fn new(r: &[V3<T>; 10], cp: &V3<T>, axis: &V3<T>) -> Self {
        let (lca1, lca2, lca3, uca1, uca2, uca3, tr2, wcn) =
            (r[0], r[1], r[2], r[3], r[4], r[5], r[7], r[8]);
        #[inline(always)]
        fn free_depth<T: Lane>(d: V3<T>, a: &V3<T>) -> (T, T) {
            (d.cross(a).norm_squared().sqrt(), d.dot(a))
        }
        let (free_l, depth_l) = free_depth(lca3 - wcn, axis);
        let (free_u, depth_u) = free_depth(uca3 - wcn, axis);
        let (free_t, depth_t) = free_depth(tr2 - wcn, axis);
        ReferenceLanes {
            pivots: [lca1, lca2 - lca1, uca1, uca2 - uca1],
            refs: Refs {
                cp_x: cp.x,
                cp_y: cp.y,
                wcn_z: wcn.z,
                lca3_z: lca3.z,
            },
            free: [free_l, free_u, free_t],
            depth: [depth_l, depth_u, depth_t],
        }
    }
}

/// What the characteristics of one corner need besides its poses, computed once per corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Context {
    shared: Shared,
    /// LCA1, LCA2 − LCA1, UCA1, UCA2 − UCA1 (corner frame): the arm planes' pivots and axes.
    pivots: [Point; 4],
    reference_cp: Point,
    reference_wcn_z: f64,
    reference_lca3_z: f64,
    /// Free radii and wheel-centre-plane distances of LCA3, UCA3, TR2: constants of the rigid
    /// upright, so they are computed once, at the reference. Always finite: the reference
    /// points are finite and within ±1 km ([`Corner::new`]) and the spin axis is a unit
    /// vector (WCN and SPN are apart), so neither the cross product nor the dot product can
    /// overflow.
    free: [f64; 3],
    depth: [f64; 3],
    /// The reference pose, prepared.
    reference: PoseData,
}

impl<Q: Lane4> WheelLanes<Q> {
    /// Lanes 0 and 1 from `pair`, lanes 2 and 3 both `single`.
    #[inline(always)]
    fn join(pair: &WheelLanes<F64x2>, single: &WheelLanes<f64>) -> Self {
        // Functions, not closures: a closure called more than once may be kept out of line,
        // and then not compiled for AVX.
        #[inline(always)]
        fn join<Q: Lane4>(pair: &V3<F64x2>, p: &V3<f64>) -> V3<Q> {
            V3::new(
                Q::join(pair.x, p.x),
                Q::join(pair.y, p.y),
                Q::join(pair.z, p.z),
            )
        }
        #[inline(always)]
        fn plane<Q: Lane4>(a: &(V3<F64x2>, F64x2), b: &(V3<f64>, f64)) -> (V3<Q>, Q) {
            (join(&a.0, &b.0), Q::join(a.1, b.1))
        }
        let v = join;
        WheelLanes {
            lca3: v(&pair.lca3, &single.lca3),
            uca3: v(&pair.uca3, &single.uca3),
            wcn: v(&pair.wcn, &single.wcn),
            cp: v(&pair.cp, &single.cp),
            axis: v(&pair.axis, &single.axis),
            planes: PlaneLanes {
                lower: plane(&pair.planes.lower, &single.planes.lower),
                upper: plane(&pair.planes.upper, &single.planes.upper),
            },
        }
    }
}

/// A pose with what its characteristics need of it alone (the planes of its arms), ready to
/// be used as either wheel of a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseData {
    /// The pose.
    pub pose: Pose,
    planes: PlaneLanes<f64>,
}

/// The opposite wheel of the positions in the lanes of [`Context::eval_lanes`].
#[derive(Clone, Copy)]
enum Opposite<'a, T> {
    /// The wheel itself with the lanes swapped (a roll stroke's ends).
    Swap,
    /// The wheel itself (a symmetric position).
    Same,
    /// Another wheel.
    Other(&'a WheelLanes<T>),
}

/// What the characteristics read of one wheel of a position, in every lane.
#[derive(Clone, Copy)]
struct WheelLanes<T> {
    lca3: V3<T>,
    uca3: V3<T>,
    wcn: V3<T>,
    cp: V3<T>,
    axis: V3<T>,
    planes: PlaneLanes<T>,
}

impl<T: Lane> WheelLanes<T> {
    /// Lane `i` is `w[i]`.
    #[inline(always)]
    fn gather(w: [&PoseData; 2]) -> Self {
        let v = |f: fn(&PoseData) -> Point| V3::<T>::from_fn(|i| f(w[i]));
        let s = |f: fn(&PoseData) -> f64| T::from_fn(|i| f(w[i]));
        WheelLanes {
            lca3: v(|w| w.pose.lca3),
            uca3: v(|w| w.pose.uca3),
            wcn: v(|w| w.pose.wcn),
            cp: v(|w| w.pose.cp),
            axis: v(|w| w.pose.axis),
            planes: PlaneLanes {
                lower: (v(|w| w.planes.lower.0.get(0)), s(|w| w.planes.lower.1)),
                upper: (v(|w| w.planes.upper.0.get(0)), s(|w| w.planes.upper.1)),
            },
        }
    }

    /// The wheel of a pose in every lane, with the arm planes through `pivots`.
    #[inline(always)]
    fn of_pose(pivots: &[Point; 4], p: &Pose) -> Self {
        let (lca3, uca3) = (V3::splat(&p.lca3), V3::splat(&p.uca3));
        WheelLanes {
            lca3,
            uca3,
            wcn: V3::splat(&p.wcn),
            cp: V3::splat(&p.cp),
            axis: V3::splat(&p.axis),
            planes: PlaneLanes::new(pivots, &lca3, &uca3),
        }
    }

    /// The wheel of solved pose lanes, with the arm planes through `pivots` (zero unless
    /// `planes`).
    #[inline(always)]
    fn of_poses(pivots: &[Point; 4], p: &PoseLanes<T>, planes: bool) -> Self {
        WheelLanes {
            lca3: p.lca3,
            uca3: p.uca3,
            wcn: p.wcn,
            cp: p.cp,
            axis: p.axis,
            planes: if planes {
                PlaneLanes::new(pivots, &p.lca3, &p.uca3)
            } else {
                let z = V3::splat(&Point::zeros());
                PlaneLanes {
                    lower: (z, T::splat(0.0)),
                    upper: (z, T::splat(0.0)),
                }
            },
        }
    }
}

impl Context {
    /// The context of `corner` on `axle` of `vehicle`.
    #[inline(always)]
    pub fn new(corner: &Corner, axle: Axle, vehicle: &Vehicle) -> Self {
        let r = corner.reference_pose();
        let points = corner.reference().0.map(|p| V3::splat(&p));
        let lanes = ReferenceLanes::<f64>::new(&points, &V3::splat(&r.cp), &V3::splat(&r.axis));
        let pivots = lanes.pivots.map(|p| p.get(0));
        Context {
            shared: Shared::new(axle, vehicle),
            pivots,
            reference_cp: r.cp,
            reference_wcn_z: lanes.refs.wcn_z,
            reference_lca3_z: lanes.refs.lca3_z,
            free: lanes.free,
            depth: lanes.depth,
            reference: PoseData {
                pose: r,
                planes: PlaneLanes::new(&pivots, &V3::splat(&r.lca3), &V3::splat(&r.uca3)),
            },
        }
    }

    /// The axle the corner is on.
    pub fn axle(&self) -> Axle {
        self.shared.axle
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
            planes: PlaneLanes::new(&self.pivots, &V3::splat(&pose.lca3), &V3::splat(&pose.uca3)),
        }
    }

    /// The optimiser's three positions in roll: down (−travel), reference and up (+travel),
    /// rack centred, of `corner` (the corner this context was made for). Each wheel's opposite
    /// is the other end of the stroke, so only two poses are solved, in the two lanes of one
    /// [`F64x2`] solve, and evaluated in them with the lanes swapped for the opposite wheel.
    ///
    /// The values are bit for bit those of three `Analyser::position` calls. Errors: a pose
    /// that does not assemble, down first, as its own error (`position(−travel)` would call
    /// the up pose its opposite wheel); else the first position (down, reference, up) with a
    /// characteristic that is not finite.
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
        simd::dispatch(
            #[inline(always)]
            |isa| self.roll3_in(isa, corner, travel, at),
        )
    }

    /// [`Context::roll3`] compiled for `isa`: the three positions in four lanes (down, up,
    /// reference, reference) of one evaluation ([`Isa::four_lanes`]).
    #[inline(always)]
    fn roll3_in(
        &self,
        isa: Isa,
        corner: &Corner,
        travel: f64,
        at: TravelAt,
    ) -> Result<[Characteristics; 3], PoseError> {
        let wheels = self.roll_wheels(corner, travel, at, true)?;
        /// The three positions in four lanes.
        struct Four<'a> {
            ctx: &'a Context,
            wheels: &'a WheelLanes<F64x2>,
            travel: f64,
        }
        impl FourLanes for Four<'_> {
            type Output = Result<[Characteristics; 3], PoseError>;
            #[inline(always)]
            fn run<Q: Lane4>(self) -> Self::Output {
                let Four {
                    ctx,
                    wheels,
                    travel,
                } = self;
                let q = ctx.eval_roll_four::<Q>(wheels, Groups::ALL);
                if !q.all_finite() {
                    ctx.finish(&q, 0).check(-travel, 0.0)?;
                    ctx.finish(&q, 2).check(0.0, 0.0)?;
                    ctx.finish(&q, 1).check(travel, 0.0)?;
                }
                Ok([ctx.finish(&q, 0), ctx.finish(&q, 2), ctx.finish(&q, 1)])
            }
        }
        let four = Four {
            ctx: self,
            wheels: &wheels,
            travel,
        };
        isa.four_lanes(four)
    }

    /// The characteristics `request` asks for at the three positions of [`Context::roll3`],
    /// into `out` (one value per slot, `out.len() == request.len()`), and nothing else: what
    /// an optimiser needs of a design, for a fraction of the price of every characteristic.
    /// Each value is bit for bit the one [`Context::roll3`] gives.
    ///
    /// Errors: a pose that does not assemble (down first, then up), else the first requested
    /// value (down, reference, up) that is undefined or not finite, as
    /// [`PoseError::Undefined`]. Characteristics that were not requested are not checked.
    ///
    /// ```
    /// use hardpoint_characteristics::{Characteristic, Context, Roll3Position, Roll3Request};
    /// use hardpoint_kinematics::{Suspension, TravelAt};
    /// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
    /// let corner = susp.corner()?;
    /// let ctx = Context::new(&corner, susp.axle, &susp.vehicle);
    /// let request = Roll3Request::new([
    ///     (Roll3Position::Up, Characteristic::Camber),
    ///     (Roll3Position::Reference, Characteristic::RollCentreHeight),
    /// ]);
    /// let mut out = [0.0; 2];
    /// ctx.roll3_values(&corner, 30.0, TravelAt::Lca3, &request, &mut out)?;
    /// let [_, reference, up] = ctx.roll3(&corner, 30.0, TravelAt::Lca3)?;
    /// assert_eq!(out, [up.camber, reference.roll_centre_height.unwrap()]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[inline]
    pub fn roll3_values(
        &self,
        corner: &Corner,
        travel: f64,
        at: TravelAt,
        request: &Roll3Request,
        out: &mut [f64],
    ) -> Result<(), PoseError> {
        simd::dispatch(
            #[inline(always)]
            |isa| self.roll3_values_in(isa, corner, travel, at, request, out),
        )
    }

    /// [`Context::roll3_values`] compiled for `isa`, as [`Context::roll3_in`]. With AVX, where
    /// the four lanes are taken, they compute every group any position asks for; a group
    /// changes no value of another, so the values asked for are the same bits.
    #[inline(always)]
    fn roll3_values_in(
        &self,
        isa: Isa,
        corner: &Corner,
        travel: f64,
        at: TravelAt,
        request: &Roll3Request,
        out: &mut [f64],
    ) -> Result<(), PoseError> {
        assert_eq!(out.len(), request.len(), "one output value per slot");
        let [gd, gr, gu] = request.groups;
        let gp = Groups(gd.0 | gu.0);
        // The values of the three positions and the constants in one table (`TABLE_LEN`).
        let mut table = [0.0; TABLE_LEN];
        // Four lanes pay where the reference and the ends ask for nested sets of groups (every
        // characteristic, say); where they ask for different ones (the ends' camber and toe,
        // the reference's roll centre and anti-features, say) computing the union in every
        // lane costs more than the ends in two lanes and the reference in one.
        let g = Groups(gp.0 | gr.0);
        /// The three positions in four lanes, every group of `g` in each.
        struct Four<'a> {
            isa: Isa,
            ctx: &'a Context,
            wheels: &'a WheelLanes<F64x2>,
            g: Groups,
            table: &'a mut [f64; TABLE_LEN],
            request: &'a Roll3Request,
            out: &'a mut [f64],
        }
        impl FourLanes for Four<'_> {
            type Output = ();
            #[inline(always)]
            fn run<Q: Lane4>(self) {
                let Four {
                    isa,
                    ctx,
                    wheels,
                    g,
                    table,
                    request,
                    out,
                } = self;
                let q = ctx.eval_roll_four::<Q>(wheels, g);
                let rows = q.table(ctx.shared.drive_factor, ctx.shared.brake_factor);
                for (row, v) in table.chunks_exact_mut(4).zip(rows) {
                    row.copy_from_slice(&v.to_array());
                }
                ctx.fill_values(isa, table, q.decided(), request, out, |p, c| {
                    let lane = match p {
                        Roll3Position::Down => 0,
                        Roll3Position::Reference => 2,
                        Roll3Position::Up => 1,
                    };
                    ctx.value(&q, lane, c)
                });
            }
        }
        if g.0 == gp.0 || g.0 == gr.0 {
            let wheels = self.roll_wheels(corner, travel, at, g.planes())?;
            let four = Four {
                isa,
                ctx: self,
                wheels: &wheels,
                g,
                table: &mut table,
                request,
                out,
            };
            isa.four_lanes(four);
            return first_undefined(travel, request, out);
        }
        let wheels = self.roll_wheels(corner, travel, at, gp.planes())?;
        let pair = self.eval_lanes(Mode::Roll, &wheels, Opposite::Swap, gp);
        let r = WheelLanes::<f64>::gather([&self.reference, &self.reference]);
        let single = self.eval_lanes(Mode::Roll, &r, Opposite::Same, gr);
        let (ends, reference) = (
            pair.table(self.shared.drive_factor, self.shared.brake_factor),
            single.table(self.shared.drive_factor, self.shared.brake_factor),
        );
        for ((row, v), r) in table.chunks_exact_mut(4).zip(ends).zip(reference) {
            store(v, row);
            row[2] = r;
        }
        let decided = pair.decided() && single.decided();
        self.fill_values(isa, &mut table, decided, request, out, |p, c| match p {
            Roll3Position::Down => self.value(&pair, 0, c),
            Roll3Position::Reference => self.value(&single, 0, c),
            Roll3Position::Up => self.value(&pair, 1, c),
        });
        first_undefined(travel, request, out)
    }

    /// The groups `g` of the roll positions in four lanes: the ends `wheels` (down, up) in
    /// lanes 0 and 1, the reference in lanes 2 and 3 (for [`FourLanes::run`]).
    #[inline(always)]
    fn eval_roll_four<Q: Lane4>(&self, wheels: &WheelLanes<F64x2>, g: Groups) -> Raw<Q> {
        let r = WheelLanes::<f64>::gather([&self.reference, &self.reference]);
        let quad = WheelLanes::<Q>::join(wheels, &r);
        self.eval_lanes(Mode::Roll, &quad, Opposite::Swap, g)
    }

    /// The requested values into `out` from `table` (the three positions' [`Raw::table`]
    /// rows, lanes down, up, reference; see [`TABLE_LEN`]) and the corner's constants, which
    /// this completes: every value from the table where the lanes are `decided` (no per-lane
    /// decision needed), else the plain ones and constants from it and the others from
    /// `value(position, characteristic)` (NaN where undefined).
    #[inline(always)]
    fn fill_values(
        &self,
        isa: Isa,
        table: &mut [f64; TABLE_LEN],
        decided: bool,
        request: &Roll3Request,
        out: &mut [f64],
        value: impl Fn(Roll3Position, Characteristic) -> Option<f64>,
    ) {
        let rest = &mut table[4 * TABLE..];
        rest[..3].copy_from_slice(&self.free);
        rest[3..].copy_from_slice(&self.depth);
        if decided {
            /// Four values per gather instruction.
            struct Gather<'a>(&'a [f64; TABLE_LEN], &'a [[u32; 4]], &'a mut [f64]);
            impl FourLanes for Gather<'_> {
                type Output = ();
                #[inline(always)]
                fn run<Q: Lane4>(self) {
                    let Gather(table, blocks, out) = self;
                    let mut whole = out.chunks_exact_mut(4);
                    for (o, &idx) in (&mut whole).zip(blocks) {
                        o.copy_from_slice(&Q::gather(table, idx).to_array());
                    }
                    // The last, partial block (if any) one by one.
                    let rest = whole.into_remainder();
                    if let (false, Some(last)) = (rest.is_empty(), blocks.last()) {
                        for (o, &i) in rest.iter_mut().zip(last) {
                            *o = table[i as usize];
                        }
                    }
                }
            }
            isa.four_lanes(Gather(table, &request.all4, out));
            return;
        }
        for &(slot, i) in &request.flat {
            out[slot] = table[i];
        }
        for &(slot, p, c) in &request.other {
            out[slot] = value(p, c).unwrap_or(f64::NAN);
        }
    }

    /// Two positions that are each other's opposite wheel, travel at LCA3, from one two-lane
    /// solve: lane `k` is the wheel at LCA3 travel `travel[k]` and corner-frame rack
    /// `rack[k]`, and its opposite is the other lane (the caller guarantees it: in roll
    /// `travel[1] == −travel[0]`, in bump `travel[1] == travel[0]`, and `rack[1] == −rack[0]`
    /// up to the sign of zero). `write(k, (pose, opposite pose, characteristics))` of both
    /// lanes `k`, bit for bit what the general path gives — each wheel and its opposite
    /// solved alone, [`Context::characteristics`] of the two (tests/roll3.rs) — with the
    /// opposite pose of lane `k` labelled with rack `−rack[k]`, as that solves it; handed to
    /// the caller to write where it keeps them (no copy of a result returned). `false`, and
    /// nothing written, where a lane would be the reference (solved exactly, not in the
    /// lanes), a pose does not assemble or something may not be finite: the caller then
    /// takes the general path for the error.
    #[inline(always)]
    pub(crate) fn mirror_pair_lca3(
        &self,
        corner: &Corner,
        mode: Mode,
        travel: [f64; 2],
        rack: [f64; 2],
        write: impl FnMut(usize, (Pose, Pose, Characteristics)),
    ) -> bool {
        self.mirror_lanes_lca3::<F64x2, 2>(corner, mode, travel, rack, write)
    }

    /// The pairs of mirror positions in the lanes of `T` (lanes `2m` and `2m + 1` each
    /// other's opposite wheels), as [`Context::mirror_pair_lca3`] describes for one pair:
    /// two pairs at once in four lanes (in [`FourLanes::run`]).
    #[inline(always)]
    pub(crate) fn mirror_lanes_lca3<T: Lane, const N: usize>(
        &self,
        corner: &Corner,
        mode: Mode,
        travel: [f64; N],
        rack: [f64; N],
        mut write: impl FnMut(usize, (Pose, Pose, Characteristics)),
    ) -> bool {
        let Some(lanes) = lanes_of::<T, N>(corner, travel, rack) else {
            return false;
        };
        let wheels = WheelLanes::of_poses(&self.pivots, &lanes, true);
        let raw = self.eval_lanes(mode, &wheels, Opposite::Swap, Groups::ALL);
        if !raw.all_finite() {
            return false;
        }
        // Written out lane by lane: in a loop (which the compiler does not unroll) each
        // lane's values were fetched with a variable index, through memory.
        macro_rules! lane {
            ($k:literal, $o:literal) => {
                write(
                    $k,
                    (
                        lanes.get($k, travel[$k], rack[$k]),
                        lanes.get($o, travel[$o], -rack[$k]),
                        self.finish(&raw, $k),
                    ),
                )
            };
        }
        lane!(0, 1);
        lane!(1, 0);
        if N == 4 {
            lane!(2, 3);
            lane!(3, 2);
        }
        true
    }

    /// The down and up wheels of a roll stroke in the two lanes, straight from the solver;
    /// each is the other's opposite wheel, its lanes swapped. Where that fast path does not
    /// apply (travel 0, wheel-centre travel) or some lane fails, the poses come from
    /// `solve_rack_pair`, which gives them, or the error, exactly as single solves do.
    /// The arm planes are zero unless `planes`.
    #[inline(always)]
    fn roll_wheels(
        &self,
        corner: &Corner,
        travel: f64,
        at: TravelAt,
        planes: bool,
    ) -> Result<WheelLanes<F64x2>, PoseError> {
        let fast = match at {
            TravelAt::Lca3 => lanes_of::<F64x2, 2>(corner, [-travel, travel], [0.0, 0.0]),
            _ => None,
        };
        Ok(match fast {
            Some(p) => WheelLanes::of_poses(&self.pivots, &p, planes),
            None => {
                let [down, up] = corner.solve_rack_pair([-travel, travel], [0.0, 0.0], at);
                let (down, up) = match (&down, &up) {
                    (Ok(d), Ok(u)) => (self.prepare(d), self.prepare(u)),
                    (Err(e), _) | (_, Err(e)) => return Err(*e),
                };
                WheelLanes::gather([&down, &up])
            }
        })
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
        self.eval(
            mode,
            &WheelLanes::gather([this, this]),
            &WheelLanes::gather([other, other]),
        )
    }

    /// [`Context::characteristics`] of poses that are not prepared (the arm planes are made
    /// here, as [`Context::prepare`] makes them).
    #[inline]
    pub(crate) fn characteristics_of_poses(
        &self,
        mode: Mode,
        this: &Pose,
        other: &Pose,
    ) -> Characteristics {
        self.eval(
            mode,
            &WheelLanes::of_pose(&self.pivots, this),
            &WheelLanes::of_pose(&self.pivots, other),
        )
    }

    /// [`Context::characteristics`] of two positions at once (`[(this, other); 2]`), bit for
    /// bit what two calls give, for a little more than the price of one: the two are
    /// computed in the two lanes of [`F64x2`].
    ///
    /// ```
    /// use hardpoint_characteristics::Context;
    /// use hardpoint_kinematics::{Mode, Suspension};
    /// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
    /// let corner = susp.corner()?;
    /// let ctx = Context::new(&corner, susp.axle, &susp.vehicle);
    /// let up = ctx.prepare(&corner.solve_lca3(30.0, 0.0)?);
    /// let down = ctx.prepare(&corner.solve_lca3(-30.0, 0.0)?);
    /// let [u, d] = ctx.characteristics_pair(Mode::Roll, [(&up, &down), (&down, &up)]);
    /// assert_eq!(u, ctx.characteristics(Mode::Roll, &up, &down));
    /// assert_eq!(d, ctx.characteristics(Mode::Roll, &down, &up));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[inline]
    pub fn characteristics_pair(
        &self,
        mode: Mode,
        positions: [(&PoseData, &PoseData); 2],
    ) -> [Characteristics; 2] {
        let [(a, oa), (b, ob)] = positions;
        self.eval2(
            mode,
            &WheelLanes::gather([a, b]),
            &WheelLanes::gather([oa, ob]),
        )
    }

    /// The characteristics of one position: the wheel `w` with the opposite wheel `o`.
    #[inline]
    fn eval(&self, mode: Mode, w: &WheelLanes<f64>, o: &WheelLanes<f64>) -> Characteristics {
        self.finish(
            &self.eval_lanes(mode, w, Opposite::Other(o), Groups::ALL),
            0,
        )
    }

    /// Two positions at once, in the two lanes of [`F64x2`]: bit for bit two [`Context::eval`].
    #[inline]
    fn eval2(
        &self,
        mode: Mode,
        w: &WheelLanes<F64x2>,
        o: &WheelLanes<F64x2>,
    ) -> [Characteristics; 2] {
        let r = self.eval_lanes(mode, w, Opposite::Other(o), Groups::ALL);
        [self.finish(&r, 0), self.finish(&r, 1)]
    }

    /// The characteristics of the positions in the lanes of `T`: the wheel `w` with the
    /// opposite wheel `o` (in its own, mirrored, corner frame).
    #[inline(always)]
    fn eval_lanes<T: Lane>(
        &self,
        mode: Mode,
        w: &WheelLanes<T>,
        o: Opposite<'_, T>,
        g: Groups,
    ) -> Raw<T> {
        let c = T::splat;
        let refs = Refs {
            cp_x: c(self.reference_cp.x),
            cp_y: c(self.reference_cp.y),
            wcn_z: c(self.reference_wcn_z),
            lca3_z: c(self.reference_lca3_z),
        };
        self.shared.eval(&refs, mode, w, o, g)
    }

    /// Characteristic `c` of lane `i` of `r`, as [`Context::finish`] gives it.
    #[inline(always)]
    fn value<T: Lane>(&self, r: &Raw<T>, i: usize, c: Characteristic) -> Option<f64> {
        self.shared.value(r, i, c, &self.free, &self.depth)
    }

    /// The characteristics of lane `i` of `r`: the per-lane decisions (points at infinity,
    /// vertical side-view lines).
    #[inline(always)]
    fn finish<T: Lane>(&self, r: &Raw<T>, i: usize) -> Characteristics {
        self.shared.finish(r, i, &self.free, &self.depth)
    }
}

impl Shared {
    /// The characteristics of the positions in the lanes of `T`: the wheel `w` with the
    /// opposite wheel `o` (in its own, mirrored, corner frame), of corners with the reference
    /// values `refs`.
    #[inline(always)]
    fn eval<T: Lane>(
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
    fn value<T: Lane>(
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
    fn finish<T: Lane>(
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

/// Groups of characteristics that are computed together: what [`Context::eval_lanes`] skips
/// when a caller does not need them (their fields are then zero).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
struct Groups(u16);

impl Groups {
    const CAMBER: u16 = 1;
    const CAMBER_BODY: u16 = 1 << 1;
    const TOE: u16 = 1 << 2;
    const CASTER: u16 = 1 << 3;
    const KINGPIN: u16 = 1 << 4;
    /// Kingpin axis ∩ ground: caster trail, scrub radius.
    const GROUND_POINT: u16 = 1 << 5;
    const OFFSET: u16 = 1 << 6;
    /// Front view: roll centre, front-view swing arm (the arm planes of both wheels).
    const FRONT: u16 = 1 << 7;
    /// Side view: anti-features, side-view swing arm (the arm planes of this wheel).
    const SIDE: u16 = 1 << 8;
    const ALL: Groups = Groups((1 << 9) - 1);

    #[inline(always)]
    fn has(self, group: u16) -> bool {
        self.0 & group != 0
    }

    /// Whether the arm planes are needed.
    fn planes(self) -> bool {
        self.has(Groups::FRONT | Groups::SIDE)
    }

    /// The group a characteristic is computed in (none: it is always computed).
    fn of(c: Characteristic) -> Groups {
        use Characteristic::*;
        Groups(match c {
            Camber => Groups::CAMBER,
            CamberBody => Groups::CAMBER_BODY,
            Toe => Groups::TOE,
            Caster => Groups::CASTER,
            Kingpin => Groups::KINGPIN,
            CasterTrail | ScrubRadius => Groups::GROUND_POINT,
            KingpinOffset => Groups::OFFSET,
            RollCentreHeight | RollCentreLateral | FvsaLength | FvsaHeight => Groups::FRONT,
            AntiDrive | AntiBrake | SvsaLength | SvsaHeight => Groups::SIDE,
            HalfTrackChange | WheelbaseChange | Lca3FreeRadius | Uca3FreeRadius | Tr2FreeRadius
            | Lca3WcnDistance | Uca3WcnDistance | Tr2WcnDistance | WheelCentreTravel
            | Lca3Travel => 0,
        })
    }
}

/// One of the three positions of [`Context::roll3`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Roll3Position {
    /// −travel.
    Down,
    /// The reference (travel 0).
    Reference,
    /// +travel.
    Up,
}

impl Roll3Position {
    /// The three positions in the order of [`Context::roll3`].
    pub const ALL: [Roll3Position; 3] = [
        Roll3Position::Down,
        Roll3Position::Reference,
        Roll3Position::Up,
    ];

    fn index(self) -> usize {
        self as usize
    }
}

/// Which characteristics [`Context::roll3_values`] computes: one output slot per
/// `(position, characteristic)`, in the order given. Everything else is skipped.
///
/// ```
/// use hardpoint_characteristics::{Characteristic, Roll3Position, Roll3Request};
/// let r = Roll3Request::new([
///     (Roll3Position::Down, Characteristic::Camber),
///     (Roll3Position::Reference, Characteristic::Caster),
/// ]);
/// assert_eq!(r.len(), 2);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Roll3Request {
    slots: Vec<(Roll3Position, Characteristic)>,
    /// The entry of the table of every slot, in slot order (see [`Context::roll3_values`]),
    /// four at a time (the last block padded with entry 0), for lanes that need no per-lane
    /// decision.
    all4: Vec<[u32; 4]>,
    /// `(slot, entry of the table)` of the slots with a plain value or a constant, and the
    /// other slots: for lanes that do need per-lane decisions.
    flat: Vec<(usize, usize)>,
    other: Vec<(usize, Roll3Position, Characteristic)>,
    /// The groups needed at down, reference, up.
    groups: [Groups; 3],
}

/// Number of [`Raw::plain`] values.
const PLAIN: usize = 12;

/// Number of [`Raw::table`] values: the plain ones, then eight that need a per-lane decision
/// in general.
const TABLE: usize = PLAIN + 8;

/// Entries of the table of [`Context::roll3_values`]: [`TABLE`] rows of four lanes (down,
/// up, reference, unused), then the six constants `free` and `depth`.
const TABLE_LEN: usize = 4 * TABLE + 6;

/// The index of `c` among [`Raw::table`] (from [`PLAIN`] on where it needs a per-lane
/// decision in general).
fn table_index(c: Characteristic) -> Option<usize> {
    use Characteristic::*;
    Some(match c {
        RollCentreHeight => PLAIN,
        RollCentreLateral => PLAIN + 1,
        AntiDrive => PLAIN + 2,
        AntiBrake => PLAIN + 3,
        FvsaLength => PLAIN + 4,
        FvsaHeight => PLAIN + 5,
        SvsaLength => PLAIN + 6,
        SvsaHeight => PLAIN + 7,
        _ => return plain_index(c).filter(|&k| k < PLAIN),
    })
}

/// The entry of `(p, c)` in the table of [`Context::roll3_values`], and whether it is a
/// plain value or a constant.
fn table_entry(p: Roll3Position, c: Characteristic) -> (usize, bool) {
    if let Some(j) = plain_index(c).filter(|&j| j >= PLAIN) {
        return (4 * TABLE + (j - PLAIN), true);
    }
    let k = table_index(c).expect("every characteristic is in the table");
    let lane = match p {
        Roll3Position::Down => 0,
        Roll3Position::Up => 1,
        Roll3Position::Reference => 2,
    };
    (4 * k + lane, k < PLAIN)
}

/// The index of `c` among [`Raw::plain`], or among the six constants `free` and `depth`
/// (from [`PLAIN`] on), if it is one of them.
fn plain_index(c: Characteristic) -> Option<usize> {
    use Characteristic::*;
    Some(match c {
        Camber => 0,
        Toe => 1,
        Caster => 2,
        Kingpin => 3,
        CamberBody => 4,
        CasterTrail => 5,
        ScrubRadius => 6,
        KingpinOffset => 7,
        HalfTrackChange => 8,
        WheelbaseChange => 9,
        WheelCentreTravel => 10,
        Lca3Travel => 11,
        Lca3FreeRadius => PLAIN,
        Uca3FreeRadius => PLAIN + 1,
        Tr2FreeRadius => PLAIN + 2,
        Lca3WcnDistance => PLAIN + 3,
        Uca3WcnDistance => PLAIN + 4,
        Tr2WcnDistance => PLAIN + 5,
        _ => return None,
    })
}

impl Roll3Request {
    /// A request for these `(position, characteristic)` slots.
    pub fn new(slots: impl IntoIterator<Item = (Roll3Position, Characteristic)>) -> Self {
        let slots: Vec<_> = slots.into_iter().collect();
        let mut groups = [Groups::default(); 3];
        for &(p, c) in &slots {
            groups[p.index()].0 |= Groups::of(c).0;
        }
        let (mut all, mut flat, mut other) = (Vec::new(), Vec::new(), Vec::new());
        for (slot, &(p, c)) in slots.iter().enumerate() {
            let (entry, plain) = table_entry(p, c);
            all.push(entry);
            if plain {
                flat.push((slot, entry));
            } else {
                other.push((slot, p, c));
            }
        }
        let all4: Vec<[u32; 4]> = all
            .chunks(4)
            .map(|c| std::array::from_fn(|k| c.get(k).map_or(0, |&e| e as u32)))
            .collect();
        Roll3Request {
            slots,
            all4,
            flat,
            other,
            groups,
        }
    }

    /// The slots, in output order.
    pub fn slots(&self) -> &[(Roll3Position, Characteristic)] {
        &self.slots
    }

    /// The number of slots.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Whether there are no slots.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }
}

/// The characteristics of every lane before the per-lane decisions of [`Context::finish`].
struct Raw<T> {
    camber: T,
    toe: T,
    caster: T,
    kingpin: T,
    camber_body: T,
    caster_trail: T,
    scrub: T,
    offset: T,
    half_track: T,
    wheelbase: T,
    wc_travel: T,
    lca3_travel: T,
    rc: Dehomogenised<T>,
    fv: Dehomogenised<T>,
    sv: Dehomogenised<T>,
    /// Height of the roll centre above the ground, front-view swing-arm length and height,
    /// side-view swing-arm length and height (meaningful in a lane whose point is finite).
    rc_height: T,
    fv_length: T,
    fv_height: T,
    sv_length: T,
    sv_height: T,
    drive: Anti<T>,
    brake: Anti<T>,
}

impl<T: Lane> Raw<T> {
    /// The values without a per-lane decision, in the order of [`plain_index`].
    #[inline(always)]
    fn plain(&self) -> [T; PLAIN] {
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
    fn table(&self, drive_factor: Option<f64>, brake_factor: Option<f64>) -> [T; TABLE] {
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
    fn decided(&self) -> bool {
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
    fn all_finite(&self) -> bool {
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
    fn get(&self, i: usize, factor: Option<f64>) -> Option<f64> {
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
struct Anti<T> {
    dx: T,
    dz: T,
    /// `dz/dx · factor`.
    value: T,
    /// No lane is (near) vertical.
    all_ok: bool,
}

impl<T: Lane> Anti<T> {
    /// The anti-feature of the side-view line from `from` (CP or WCN) to the instant centre
    /// `sic` (homogeneous), `factor` ([`anti_factor`]) times its slope.
    #[inline(always)]
    fn new(sic: &V3<T>, from: &V3<T>, factor: Option<f64>) -> Self {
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
    fn none() -> Self {
        Anti {
            dx: T::splat(1.0),
            dz: T::splat(0.0),
            value: T::splat(0.0),
            all_ok: true,
        }
    }
}

/// `180/π`, as `f64::to_degrees` multiplies by it.
const DEGREES: f64 = 57.295_779_513_082_32;

/// `atan2(y, x)` in degrees in every lane, given `atan_ratio = atan(y / x)` (or of
/// `y · (1/x)`, by [`math::atan`]): for the small angles of suspension geometry (0 < |y| < x)
/// `atan_ratio` (within an ulp of `atan2`), elsewhere `atan2` itself.
#[inline(always)]
fn angle_lanes<T: Lane>(y: T, x: T, atan_ratio: T) -> T {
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
fn both<T: Lane>(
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
struct PlaneLanes<T> {
    lower: (V3<T>, T),
    upper: (V3<T>, T),
}

impl<T: Lane> PlaneLanes<T> {
    /// The arm planes of a pose with ball joints `lca3`, `uca3`, given the inner pivots as
    /// `[LCA1, LCA2 − LCA1, UCA1, UCA2 − UCA1]` (the pivot axes are the same in every pose,
    /// so they are subtracted once per corner; the same bits as per pose).
    #[inline(always)]
    fn new(pivots: &[Point; 4], lca3: &V3<T>, uca3: &V3<T>) -> Self {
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
    fn of_lanes(pivots: &[V3<T>; 4], lca3: &V3<T>, uca3: &V3<T>) -> Self {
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
    fn front_ic(&self, x_m: T) -> V3<T> {
        let ((nl, dl), (nu, du)) = (&self.lower, &self.upper);
        let l = V3::new(nl.y, nl.z, -(*dl - nl.x * x_m));
        let u = V3::new(nu.y, nu.z, -(*du - nu.x * x_m));
        l.cross(&u)
    }

    /// Side-view (body x–z) homogeneous instant centre at the plane `y = y0`.
    #[inline(always)]
    fn side_ic(&self, y0: T) -> V3<T> {
        let ((nl, dl), (nu, du)) = (&self.lower, &self.upper);
        let l = V3::new(nl.x, nl.z, -(*dl - nl.y * y0));
        let u = V3::new(nu.x, nu.z, -(*du - nu.y * y0));
        l.cross(&u)
    }
}

/// Homogeneous 2-D points of every lane with their finite coordinates (computed in all
/// lanes; a lane at infinity gives `None`).
struct Dehomogenised<T> {
    h: V3<T>,
    x: T,
    y: T,
    /// Every lane is finite (decided with vector compares; else lane by lane).
    all_finite: bool,
}

impl<T: Lane> Dehomogenised<T> {
    #[inline(always)]
    fn new(h: &V3<T>) -> Self {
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
    fn zero() -> Self {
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
    fn get(&self, i: usize) -> Option<(f64, f64)> {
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
