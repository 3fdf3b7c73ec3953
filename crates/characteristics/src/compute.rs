//! The characteristics of solved poses: [`Characteristics`], [`Context`] and its fast paths,
//! [`DesignBatch`].

use crate::Characteristic;
use hardpoint_kinematics::{
    Axle, Corner, Mode, Point, Pose, PoseError, PoseLanes, TravelAt, Vehicle,
};
use hardpoint_simd::lanes::{F64x2, FourLanes, Lane, Lane4, V3, math};
use hardpoint_simd::{self as simd, Isa};

mod batch;
mod formulas;
mod request;

use formulas::{PlaneLanes, Raw};
use request::{Groups, PLAIN, TABLE, TABLE_LEN};
pub use request::{Roll3Position, Roll3Request};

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

    /// [`Context::characteristics_of_poses`] with the opposite wheel a pose of another corner
    /// (`other_context`'s, in its own corner frame): its arm planes through its own pivots.
    #[inline]
    pub(crate) fn characteristics_of_poses_against(
        &self,
        mode: Mode,
        this: &Pose,
        other_context: &Context,
        other: &Pose,
    ) -> Characteristics {
        self.eval(
            mode,
            &WheelLanes::of_pose(&self.pivots, this),
            &WheelLanes::of_pose(&other_context.pivots, other),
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
