//! Solving positions of the axle and computing their characteristics.

use crate::compute::{Characteristics, Context, PoseData};
use crate::ride::{RideModel, RidePose};
use hardpoint_kinematics::{
    Axle, Corner, GeometryError, Mode, Pose, PoseError, Suspension, TravelAt, Vehicle,
};
use hardpoint_simd::lanes::{FourLanes, Lane4};
use hardpoint_simd::{self as simd, Isa};

/// The constant parameters of an analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Axle of the corner (names and signs of the anti-features and wheelbase change).
    pub axle: Axle,
    /// Vehicle parameters (anti-features).
    pub vehicle: Vehicle,
}

/// One solved position of the axle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Position {
    /// Requested travel (mm, bump positive).
    pub travel: f64,
    /// Requested rack displacement (mm, positive towards the vehicle's right).
    pub steer: f64,
    /// The modelled corner's pose (corner frame).
    pub pose: Pose,
    /// The opposite corner's pose, in its own corner frame (mirror it for vehicle coordinates).
    pub other: Pose,
    /// The characteristics of the modelled corner.
    pub characteristics: Characteristics,
}

impl Position {
    /// The position at `travel`, `steer` of a `(pose, opposite pose, characteristics)` that
    /// [`Context::mirror_pair_lca3`] solved.
    #[inline(always)]
    fn solved(
        travel: f64,
        steer: f64,
        (pose, other, characteristics): (Pose, Pose, Characteristics),
    ) -> Self {
        Position {
            travel,
            steer,
            pose,
            other,
            characteristics,
        }
    }
}

/// A corner ready for analysis: the solver plus the vehicle parameters.
///
/// ```
/// use hardpoint_characteristics::Analyser;
/// use hardpoint_kinematics::{Suspension, TravelAt};
/// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let [down, reference, up] = Analyser::new(&susp)?.roll3(30.0, TravelAt::Lca3)?;
/// assert!((reference.caster - 5.8726).abs() < 1e-4);
/// assert!(down.camber < reference.camber && reference.camber < up.camber);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analyser {
    corner: Corner,
    params: Params,
    context: Context,
    ride: Option<RideModel>,
}

impl Analyser {
    /// Prepares the analysis of a suspension file's corner.
    /// With an `[actuation]` or `[anti_roll_bar]` in the file, the analyser also gives the
    /// ride characteristics ([`Analyser::ride`]).
    pub fn new(susp: &Suspension) -> Result<Self, GeometryError> {
        let corner = susp.corner()?;
        let ride = RideModel::new(susp, &corner)?;
        Ok(Analyser {
            ride,
            ..Analyser::from_corner(
                corner,
                Params {
                    axle: susp.axle,
                    vehicle: susp.vehicle,
                },
            )
        })
    }

    /// Prepares the analysis of a corner that is already built.
    #[inline]
    pub fn from_corner(corner: Corner, params: Params) -> Self {
        let context = Context::new(&corner, params.axle, &params.vehicle);
        Analyser {
            corner,
            params,
            context,
            ride: None,
        }
    }

    /// The ride model (actuation and bar), if the suspension has one.
    pub fn ride_model(&self) -> Option<&RideModel> {
        self.ride.as_ref()
    }

    /// The linkage and ride characteristics of a position this analyser solved; `None` without
    /// a ride model, an error where a part of the linkage cannot be placed.
    ///
    /// ```
    /// # use hardpoint_characteristics::Analyser;
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let p = a.position(0.0, 0.0, Mode::Roll, TravelAt::WheelCentre)?;
    /// let ride = a.ride(&p).expect("the example has an actuation")?.ride;
    /// assert!(ride.motion_ratio.unwrap() > 0.0);
    /// assert_eq!(ride.arb_twist, Some(0.0));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn ride(&self, position: &Position) -> Option<Result<RidePose, PoseError>> {
        self.ride.as_ref().map(|r| {
            r.ride(
                &self.corner,
                &position.pose,
                &position.other,
                position.travel,
                position.steer,
            )
        })
    }

    /// [`Analyser::ride`] with the opposite wheel (`position.other`) on `other`'s corner, in
    /// its own corner frame (an axle whose two corners are not mirror images): the bar's
    /// other lever through `other`'s own linkage ([`RideModel::ride_against`]).
    pub fn ride_against(
        &self,
        position: &Position,
        other: &Analyser,
    ) -> Option<Result<RidePose, PoseError>> {
        self.ride.as_ref().map(|r| {
            r.ride_against(
                &self.corner,
                &position.pose,
                other.ride.as_ref().map(|o| (o, &other.corner)),
                &position.other,
                position.travel,
                position.steer,
            )
        })
    }

    /// The pose solver.
    pub fn corner(&self) -> &Corner {
        &self.corner
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The characteristics context of the corner.
    pub fn context(&self) -> &Context {
        &self.context
    }

    /// Solves both wheels of the axle at `travel` and `steer` and computes the
    /// characteristics of the modelled one.
    ///
    /// In [`Mode::Roll`] the opposite wheel is at `−travel`, in [`Mode::Bump`] at `travel`;
    /// both tie rods move with the one rack.
    pub fn position(
        &self,
        travel: f64,
        steer: f64,
        mode: Mode,
        at: TravelAt,
    ) -> Result<Position, PoseError> {
        let other_travel = match mode {
            Mode::Roll => -travel,
            Mode::Bump => travel,
        };
        if at == TravelAt::Lca3 {
            // Both wheels in one two-lane solve (each is the other's opposite); the general
            // path below only for the reference and for errors.
            let rack = self.corner.rack_outboard(steer);
            let mut this = None;
            self.context.mirror_pair_lca3(
                &self.corner,
                mode,
                [travel, other_travel],
                [rack, -rack],
                |k, p| {
                    if k == 0 {
                        this = Some(Position::solved(travel, steer, p));
                    }
                },
            );
            if let Some(this) = this {
                return Ok(this);
            }
        }
        // Results borrowed where they were made: each `?` on a pose would copy it.
        let pose = self.corner.solve(travel, steer, at);
        let pose = match &pose {
            Ok(p) => p,
            Err(e) => return Err(*e),
        };
        let solved_other;
        let other = if other_travel == travel && steer == 0.0 {
            pose
        } else {
            // The same rack displacement is the opposite one in the mirrored corner's frame.
            let rack = -self.corner.rack_outboard(steer);
            solved_other = self.corner.solve_rack(other_travel, rack, at);
            match &solved_other {
                Ok(p) => p,
                Err(e) => return Err(opposite_error(*e, other_travel, steer)),
            }
        };
        let characteristics = self.characteristics(mode, pose, other);
        characteristics.check(travel, steer)?;
        Ok(Position {
            travel,
            steer,
            pose: *pose,
            other: *other,
            characteristics,
        })
    }

    /// Solves a sweep over `travels` at one `steer`. With travel at LCA3 every position takes
    /// one two-lane solve of both its wheels; in roll with the rack centred and travels
    /// symmetric about 0, the opposite wheel of travel `t` is the position at `−t`, so one
    /// solve gives both. At the wheel centre (an iteration per pose) every distinct pose is
    /// solved once: a symmetric roll sweep already has each opposite wheel.
    ///
    /// Each entry is the position or the error of that travel; the caller decides whether a
    /// curve ends at the first error.
    ///
    /// ```
    /// # use hardpoint_characteristics::Analyser;
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let travels: Vec<f64> = (-30..=30).map(f64::from).collect();
    /// let sweep = a.sweep(&travels, 0.0, Mode::Roll, TravelAt::Lca3);
    /// let single = a.position(12.0, 0.0, Mode::Roll, TravelAt::Lca3)?;
    /// assert_eq!(sweep[42].as_ref().unwrap().characteristics, single.characteristics);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn sweep(
        &self,
        travels: &[f64],
        steer: f64,
        mode: Mode,
        at: TravelAt,
    ) -> Vec<Result<Position, PoseError>> {
        if let Some(out) = self.symmetric_roll_sweep(travels, steer, mode, at) {
            return out;
        }
        if at == TravelAt::Lca3 {
            // One two-lane solve per position (its opposite wheel in the other lane) is
            // faster than solving the distinct poses and pairing them (61 positions at 5 mm
            // of steer: 13 µs against 18 µs).
            return travels
                .iter()
                .map(|&t| self.position(t, steer, mode, at))
                .collect();
        }
        let points: Vec<(f64, f64)> = travels.iter().map(|&t| (t, steer)).collect();
        let solved = self.solve_all(&points, at);
        let index = ValueIndex::new(travels);
        let reuse = |i: usize| {
            let other_travel = match mode {
                Mode::Roll => -travels[i],
                Mode::Bump => travels[i],
            };
            if steer == 0.0 {
                index.find(travels, i, other_travel)
            } else {
                None
            }
        };
        self.positions(&points, &solved, reuse, mode, at)
    }

    /// The usual sweep, fast: in roll with the rack centred and travel at LCA3, over travels
    /// symmetric about 0 (`travels[n − 1 − i] == −travels[i]`), positions `i` and `n − 1 − i`
    /// are each other's opposite wheels and come from one two-lane solve
    /// ([`Context::mirror_pair_lca3`]). `None` for any other sweep.
    ///
    /// In the processor's best instruction set (`simd::dispatch`), two pairs at a time in
    /// four lanes ([`Context::mirror_lanes_lca3`]).
    #[inline(never)]
    fn symmetric_roll_sweep(
        &self,
        travels: &[f64],
        steer: f64,
        mode: Mode,
        at: TravelAt,
    ) -> Option<Vec<Result<Position, PoseError>>> {
        simd::dispatch(
            #[inline(always)]
            |isa| self.symmetric_roll_sweep_in(isa, travels, steer, mode, at),
        )
    }

    #[inline(always)]
    fn symmetric_roll_sweep_in(
        &self,
        isa: Isa,
        travels: &[f64],
        steer: f64,
        mode: Mode,
        at: TravelAt,
    ) -> Option<Vec<Result<Position, PoseError>>> {
        let n = travels.len();
        let symmetric = (0..n / 2).all(|i| travels[n - 1 - i] == -travels[i]);
        if !(mode == Mode::Roll && steer == 0.0 && at == TravelAt::Lca3 && symmetric) {
            return None;
        }
        let rack = self.corner.rack_outboard(steer);
        // Every entry is written below, in place (a placeholder costs a few stores; a
        // position pushed would be built and then copied).
        let mut out = Vec::with_capacity(n);
        out.resize_with(n, || placeholder(steer));
        /// The sweep with two pairs at a time in four lanes where both are solved there.
        struct Four<'a> {
            a: &'a Analyser,
            travels: &'a [f64],
            steer: f64,
            rack: f64,
            out: &'a mut [Result<Position, PoseError>],
        }
        impl FourLanes for Four<'_> {
            type Output = ();
            #[inline(always)]
            fn run<Q: Lane4>(self) {
                let Four {
                    a,
                    travels,
                    steer,
                    rack,
                    out,
                } = self;
                // `inline(always)`: a closure left out of line is not compiled for AVX.
                a.sweep_pairs(
                    travels,
                    steer,
                    rack,
                    out,
                    #[inline(always)]
                    |i, out| {
                        let n = travels.len();
                        let (t0, t1) = (travels[i], travels[i + 1]);
                        let travel = [t0, -t0, t1, -t1];
                        let index = [i, n - 1 - i, i + 1, n - 2 - i];
                        a.context.mirror_lanes_lca3::<Q, 4>(
                            &a.corner,
                            Mode::Roll,
                            travel,
                            [rack; 4],
                            |k, p| out[index[k]] = Ok(Position::solved(travel[k], steer, p)),
                        )
                    },
                );
            }
        }
        let four = Four {
            a: self,
            travels,
            steer,
            rack,
            out: &mut out,
        };
        isa.four_lanes(four);
        Some(out)
    }

    /// The body of [`Analyser::symmetric_roll_sweep`] into `out`: positions `i` and
    /// `n − 1 − i` from one two-lane solve, or, where `quad(i, out)` solves and writes two
    /// pairs (`i`, `i + 1`) at once, from that; single positions where a pair does not solve.
    #[inline(always)]
    fn sweep_pairs(
        &self,
        travels: &[f64],
        steer: f64,
        rack: f64,
        out: &mut [Result<Position, PoseError>],
        mut quad: impl FnMut(usize, &mut [Result<Position, PoseError>]) -> bool,
    ) {
        let (mode, at) = (Mode::Roll, TravelAt::Lca3);
        let n = travels.len();
        let mut i = 0;
        while i < n / 2 {
            if i + 1 < n / 2 && quad(i, out) {
                i += 2;
                continue;
            }
            let t = travels[i];
            let (travel, index) = ([t, -t], [i, n - 1 - i]);
            let solved =
                self.context
                    .mirror_pair_lca3(&self.corner, mode, travel, [rack, rack], |k, p| {
                        out[index[k]] = Ok(Position::solved(travel[k], steer, p))
                    });
            if !solved {
                out[i] = self.position(t, steer, mode, at);
                out[n - 1 - i] = self.position(-t, steer, mode, at);
            }
            i += 1;
        }
        if n % 2 == 1 {
            out[n / 2] = self.position(travels[n / 2], steer, mode, at);
        }
    }

    /// Solves a grid of positions: every travel of `travels` at every steer of `steers`.
    /// Entry `[j][i]` is the position (or the error) at `travels[i]`, `steers[j]`, exactly as
    /// [`Analyser::position`] gives it.
    ///
    /// Every distinct pose is solved once: the opposite wheel of `(t, s)` is the pose at
    /// `(−t, −s)` in roll and `(t, −s)` in bump (the one rack moves it the other way in its
    /// own, mirrored, frame), which a grid symmetric in travel and steer already has.
    ///
    /// ```
    /// # use hardpoint_characteristics::Analyser;
    /// # use hardpoint_kinematics::{Mode, Suspension, TravelAt};
    /// # let a = Analyser::new(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
    /// let travels: Vec<f64> = (-30..=30).step_by(3).map(f64::from).collect();
    /// let steers: Vec<f64> = (-20..=20).step_by(2).map(f64::from).collect();
    /// let grid = a.grid(&travels, &steers, Mode::Roll, TravelAt::Lca3);
    /// let single = a.position(9.0, -4.0, Mode::Roll, TravelAt::Lca3)?;
    /// assert_eq!(grid[8][13].as_ref().unwrap().characteristics, single.characteristics);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn grid(
        &self,
        travels: &[f64],
        steers: &[f64],
        mode: Mode,
        at: TravelAt,
    ) -> Vec<Vec<Result<Position, PoseError>>> {
        if at == TravelAt::Lca3 {
            return self.mirror_grid(travels, steers, mode);
        }
        let n = travels.len();
        let points: Vec<(f64, f64)> = steers
            .iter()
            .flat_map(|&s| travels.iter().map(move |&t| (t, s)))
            .collect();
        let solved = self.solve_all(&points, at);
        let travel_index = ValueIndex::new(travels);
        let steer_index = ValueIndex::new(steers);
        // The row of the opposite wheel: the opposite steer (the same row at 0).
        let other_rows: Vec<Option<usize>> = steers
            .iter()
            .enumerate()
            .map(|(j, &s)| {
                if s == 0.0 {
                    Some(j)
                } else {
                    steer_index.find(steers, j, -s)
                }
            })
            .collect();
        let reuse = |k: usize| {
            let (j, i) = (k / n, k % n);
            let other_travel = match mode {
                Mode::Roll => -travels[i],
                Mode::Bump => travels[i],
            };
            other_rows[j]
                .zip(travel_index.find(travels, i, other_travel))
                .map(|(jj, ii)| jj * n + ii)
        };
        let mut all = self
            .positions(&points, &solved, reuse, mode, at)
            .into_iter();
        steers
            .iter()
            .map(|_| all.by_ref().take(n).collect())
            .collect()
    }

    /// [`Analyser::grid`] with travel at LCA3: each position and its mirror image (the
    /// position whose opposite wheel it is: `(−t, −s)` in roll, `(t, −s)` in bump), where the
    /// grid has it, from one two-lane solve and evaluation
    /// ([`Context::mirror_pair_lca3`]); the others (and any that fail) one by one.
    fn mirror_grid(
        &self,
        travels: &[f64],
        steers: &[f64],
        mode: Mode,
    ) -> Vec<Vec<Result<Position, PoseError>>> {
        let n = travels.len();
        let travel_index = ValueIndex::new(travels);
        let steer_index = ValueIndex::new(steers);
        // Every entry is written below, in place.
        let mut out: Vec<Vec<Result<Position, PoseError>>> = steers
            .iter()
            .map(|&s| {
                let mut row = Vec::with_capacity(n);
                row.resize_with(n, || placeholder(s));
                row
            })
            .collect();
        let mut done = vec![false; n * steers.len()];
        let at = TravelAt::Lca3;
        for (j, &s) in steers.iter().enumerate() {
            let mirror_row = steer_index.find(steers, j, -s);
            for (i, &t) in travels.iter().enumerate() {
                if done[j * n + i] {
                    continue;
                }
                done[j * n + i] = true;
                let other_travel = match mode {
                    Mode::Roll => -t,
                    Mode::Bump => t,
                };
                let mirror = mirror_row
                    .zip(travel_index.find(travels, i, other_travel))
                    .filter(|&(jj, ii)| !done[jj * n + ii]);
                let Some((jj, ii)) = mirror else {
                    out[j][i] = self.position(t, s, mode, at);
                    continue;
                };
                done[jj * n + ii] = true;
                let (t1, s1) = (travels[ii], steers[jj]);
                let rack = [self.corner.rack_outboard(s), self.corner.rack_outboard(s1)];
                let solved =
                    self.context
                        .mirror_pair_lca3(&self.corner, mode, [t, t1], rack, |k, p| {
                            let (row, col, t, s) = if k == 0 {
                                (j, i, t, s)
                            } else {
                                (jj, ii, t1, s1)
                            };
                            out[row][col] = Ok(Position::solved(t, s, p));
                        });
                if !solved {
                    out[j][i] = self.position(t, s, mode, at);
                    out[jj][ii] = self.position(t1, s1, mode, at);
                }
            }
        }
        out
    }

    /// Solves and prepares the poses at `(travel, steer)`, two at a time
    /// ([`Corner::solve_rack_pair`]; the same poses as one [`Corner::solve`] each).
    fn solve_all(&self, points: &[(f64, f64)], at: TravelAt) -> Vec<Result<PoseData, PoseError>> {
        let c = &self.context;
        let corner = &self.corner;
        let mut out = Vec::with_capacity(points.len());
        for chunk in points.chunks(2) {
            let prepared = |r: Result<Pose, PoseError>| r.map(|p| c.prepare(&p));
            match *chunk {
                [(t0, s0), (t1, s1)] => {
                    let rack = [corner.rack_outboard(s0), corner.rack_outboard(s1)];
                    let [p0, p1] = corner.solve_rack_pair([t0, t1], rack, at);
                    out.push(prepared(p0));
                    out.push(prepared(p1));
                }
                [(t0, s0)] => out.push(prepared(corner.solve(t0, s0, at))),
                _ => unreachable!("chunks of one or two"),
            }
        }
        out
    }

    /// The positions at `points` (travel, steer) from their solved poses `solved`; the
    /// opposite wheel of point `i` is `solved[reuse(i)]` where that is given and assembles,
    /// else it is solved here, as [`Analyser::position`] does. Characteristics are computed
    /// two positions at a time ([`Context::characteristics_pair`]).
    fn positions(
        &self,
        points: &[(f64, f64)],
        solved: &[Result<PoseData, PoseError>],
        reuse: impl Fn(usize) -> Option<usize>,
        mode: Mode,
        at: TravelAt,
    ) -> Vec<Result<Position, PoseError>> {
        let c = &self.context;
        let other_travel = |t: f64| match mode {
            Mode::Roll => -t,
            Mode::Bump => t,
        };
        // The opposite wheels: reused, or to be solved (two at a time) into `extra`.
        let reused: Vec<Option<usize>> = (0..points.len())
            .map(|i| reuse(i).filter(|&k| solved[i].is_ok() && solved[k].is_ok()))
            .collect();
        let missing: Vec<usize> = (0..points.len())
            .filter(|&i| solved[i].is_ok() && reused[i].is_none())
            .collect();
        let mut extra: Vec<Result<PoseData, PoseError>> = Vec::with_capacity(missing.len());
        for chunk in missing.chunks(2) {
            let want = |i: usize| {
                let (t, s) = points[i];
                (other_travel(t), -self.corner.rack_outboard(s), s)
            };
            let solved_other = |r: Result<Pose, PoseError>, (t, _, s): (f64, f64, f64)| {
                r.map(|p| c.prepare(&p))
                    .map_err(|e| opposite_error(e, t, s))
            };
            match *chunk {
                [i0, i1] => {
                    let (w0, w1) = (want(i0), want(i1));
                    let [p0, p1] = self.corner.solve_rack_pair([w0.0, w1.0], [w0.1, w1.1], at);
                    extra.push(solved_other(p0, w0));
                    extra.push(solved_other(p1, w1));
                }
                [i0] => {
                    let w0 = want(i0);
                    extra.push(solved_other(self.corner.solve_rack(w0.0, w0.1, at), w0));
                }
                _ => unreachable!("chunks of one or two"),
            }
        }
        let mut next_extra = 0;
        let wheels: Vec<Result<(&PoseData, &PoseData), PoseError>> = (0..points.len())
            .map(|i| {
                let this = solved[i].as_ref().map_err(|e| *e)?;
                let other = match reused[i] {
                    Some(k) => solved[k].as_ref().map_err(|e| *e)?,
                    None => {
                        next_extra += 1;
                        extra[next_extra - 1].as_ref().map_err(|e| *e)?
                    }
                };
                Ok((this, other))
            })
            .collect();
        let position =
            |i: usize, (this, other): (&PoseData, &PoseData), characteristics: Characteristics| {
                characteristics.check(points[i].0, points[i].1)?;
                Ok(Position {
                    travel: points[i].0,
                    steer: points[i].1,
                    pose: this.pose,
                    other: other.pose,
                    characteristics,
                })
            };
        let mut out = Vec::with_capacity(points.len());
        let mut i = 0;
        while i < points.len() {
            match (&wheels[i], wheels.get(i + 1)) {
                (Ok(a), Some(Ok(b))) => {
                    let [ca, cb] = c.characteristics_pair(mode, [*a, *b]);
                    out.push(position(i, *a, ca));
                    out.push(position(i + 1, *b, cb));
                    i += 2;
                }
                (Ok(a), _) => {
                    out.push(position(i, *a, c.characteristics(mode, a.0, a.1)));
                    i += 1;
                }
                (Err(e), _) => {
                    out.push(Err(*e));
                    i += 1;
                }
            }
        }
        out
    }

    /// The characteristics of `pose` in `mode` with the opposite wheel at `other` (in its
    /// own, mirrored, corner frame): the argument order of [`Context::characteristics`].
    pub fn characteristics(&self, mode: Mode, pose: &Pose, other: &Pose) -> Characteristics {
        self.context.characteristics_of_poses(mode, pose, other)
    }

    /// The characteristics of `pose` in `mode` with the opposite wheel at `other_pose`, a pose
    /// of another corner (`other`'s, in its own corner frame: x forward, y outboard, z up), as
    /// on an axle whose two corners are not mirror images: the opposite wheel's instant centre
    /// through its own pivots. With `other` this analyser's corner it is
    /// [`Analyser::characteristics`], bit for bit.
    pub fn characteristics_against(
        &self,
        mode: Mode,
        pose: &Pose,
        other: &Analyser,
        other_pose: &Pose,
    ) -> Characteristics {
        self.context
            .characteristics_of_poses_against(mode, pose, &other.context, other_pose)
    }

    /// The optimiser's three positions in roll: down (−travel), reference and up (+travel),
    /// rack centred. Each wheel's opposite is the other end of the stroke, so only two poses
    /// are solved.
    #[inline]
    pub fn roll3(&self, travel: f64, at: TravelAt) -> Result<[Characteristics; 3], PoseError> {
        self.context.roll3(&self.corner, travel, at)
    }
}

/// An error of the opposite wheel, reported as such, with its travel and the user's steer.
fn opposite_error(e: PoseError, travel: f64, steer: f64) -> PoseError {
    match e {
        PoseError::Unreachable { joint, .. } => PoseError::OppositeWheel {
            joint,
            travel,
            steer,
        },
        // Report the user's steer, not the mirrored corner's rack displacement.
        PoseError::WheelCentreTravel { .. } => PoseError::WheelCentreTravel { travel, steer },
        PoseError::NotFinite { .. } => PoseError::NotFinite { travel, steer },
        other => other,
    }
}

/// What an entry of a sweep or grid holds before it is written in place (never returned).
fn placeholder(steer: f64) -> Result<Position, PoseError> {
    Err(PoseError::NotFinite {
        travel: f64::NAN,
        steer,
    })
}

/// Finds the index of a value in a list of travels or steers: the mirror-image entry of a
/// symmetric list first (one comparison), else a binary search of the sorted values, so a
/// sweep or grid costs O(n log n) lookups instead of O(n²).
struct ValueIndex {
    /// `(value, index)` sorted by value (−0 as +0; NaN left out, as it equals nothing).
    sorted: Vec<(f64, usize)>,
}

impl ValueIndex {
    fn new(values: &[f64]) -> Self {
        let mut sorted = Vec::with_capacity(values.len());
        sorted.extend(
            values
                .iter()
                .enumerate()
                .filter(|(_, v)| !v.is_nan())
                .map(|(i, &v)| (v + 0.0, i)),
        );
        sorted.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        ValueIndex { sorted }
    }

    /// An index `k` with `values[k] == v`, trying the mirror image of index `i` first.
    #[inline]
    fn find(&self, values: &[f64], i: usize, v: f64) -> Option<usize> {
        let mirror = values.len() - 1 - i;
        if values[mirror] == v {
            return Some(mirror);
        }
        let key = v + 0.0;
        let k = self
            .sorted
            .partition_point(|&(x, _)| x.total_cmp(&key).is_lt());
        match self.sorted.get(k) {
            Some(&(x, idx)) if x == key => Some(idx),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vulpes() -> Analyser {
        let s = Suspension::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/vulpes-r/suspension.toml"
        ))
        .unwrap();
        Analyser::new(&s).unwrap()
    }

    /// Sweeps and grids give exactly what single positions give, reused poses or not.
    #[test]
    fn sweep_and_grid_equal_single_positions() {
        let a = vulpes();
        // Symmetric, asymmetric and duplicated values, and travels beyond the reach.
        let travel_sets: [Vec<f64>; 3] = [
            (-6..=6).map(|i| 5.0 * f64::from(i)).collect(),
            vec![-40.0, -12.5, 0.0, 3.0, 12.5, 12.5, 250.0],
            vec![-0.0, 0.0, 7.0],
        ];
        let steer_sets: [Vec<f64>; 2] = [vec![-20.0, -7.5, 0.0, 7.5, 20.0], vec![-3.0, 0.0, 65.0]];
        for travels in &travel_sets {
            for steers in &steer_sets {
                for mode in [Mode::Roll, Mode::Bump] {
                    for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
                        let grid = a.grid(travels, steers, mode, at);
                        for (j, &s) in steers.iter().enumerate() {
                            let sweep = a.sweep(travels, s, mode, at);
                            for (i, &t) in travels.iter().enumerate() {
                                let single = a.position(t, s, mode, at);
                                let what = format!("t {t} s {s} {mode} {at}");
                                assert_eq!(grid[j][i], single, "grid {what}");
                                assert_eq!(sweep[i], single, "sweep {what}");
                            }
                        }
                    }
                }
            }
        }
    }
}
