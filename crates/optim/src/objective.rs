//! The objective and constraints of a [`Problem`] (thesis eq. 164–169).

use crate::optimiser::LocalProblem;
use crate::problem::{Problem, Term, TermKey};
use hardpoint_characteristics::{
    Characteristic, Characteristics, Context, DesignBatch, DesignResult, Ride, RideModel,
    Roll3Position, Roll3Request,
};
use hardpoint_kinematics::{Corner, GeometryError, Hardpoints, Mode, Side, Suspension};
use hardpoint_simd::{self as simd, Isa};

/// Objective value returned for a design that cannot be evaluated (does not assemble at a
/// required position, or a characteristic is undefined): worse than any real design (≤ 1).
pub const INFEASIBLE_OBJECTIVE: f64 = 2.0;

/// Constraint value (scaled) of every constraint of a design that cannot be evaluated.
pub const INFEASIBLE_CONSTRAINT: f64 = -10.0;

/// The margin a packaging constraint takes when the design has no item of its check (nothing
/// to keep clear): comfortably met.
pub const NO_PACKAGING_ITEM: f64 = 1000.0;

/// The packaging of the start design on the problem's grid (`spec`'s steps where it gives
/// them): prepared once, each design reuses its settings ([`hardpoint_packaging::Packaging::with_design`]).
fn prepared_packaging(
    spec: &crate::problem::PackagingSpec,
    susp: &Suspension,
) -> Option<hardpoint_packaging::Packaging> {
    let mut p = hardpoint_packaging::Packaging::new(susp).ok()?;
    let g = p.spec().grid;
    p.set_grid(hardpoint_packaging::Grid {
        n_travel: spec.travel_steps.unwrap_or(g.n_travel),
        n_rack: spec.rack_steps.unwrap_or(g.n_rack),
        ..g
    })
    .ok()?;
    Some(p)
}

/// Tolerance (in each characteristic's unit) within which a limit counts as met.
pub const FEASIBILITY_TOL: f64 = 1e-6;

mod bells;
mod constraints;
mod coordinates;
mod scoring;

pub use bells::bell;
use coordinates::CoordBlock;
pub(crate) use scoring::{Score, Scoring};

/// Everything one evaluation of a design gives.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The objective (thesis eq. 164), in [0, 1] for a design that evaluates;
    /// [`INFEASIBLE_OBJECTIVE`] otherwise.
    pub objective: f64,
    /// Each term's characteristic value (`None`: the design does not evaluate there).
    pub values: Vec<Option<f64>>,
    /// Largest limit violation in the characteristic's unit (0 when every limit is met), and
    /// of the enforced packaging checks (how far the worst margin is below 0, deg or mm); a
    /// design that does not assemble has violation `f64::INFINITY`.
    pub max_violation: f64,
    /// Why the design could not be evaluated, if it could not.
    pub failure: Option<String>,
}

impl Evaluation {
    /// Meets every limit within [`FEASIBILITY_TOL`] (bounds are the caller's to check).
    pub fn feasible(&self) -> bool {
        self.max_violation <= FEASIBILITY_TOL
    }
}

/// A [`Problem`] prepared for fast evaluation: the objective and constraint vector as functions
/// of the free coordinates (mm, in the suspension's frame).
///
/// ```
/// use hardpoint_optim::{LocalProblem, Problem, SuspensionProblem};
/// let problem = Problem::load("../../examples/vulpes-r/wide.toml")?;
/// let sp = SuspensionProblem::new(&problem)?;
/// let x = sp.start_point();
/// let mut g = vec![0.0; sp.n_constraints()];
/// let f = sp.evaluate(&x, &mut g);
/// assert!((0.0..=1.0).contains(&f));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct SuspensionProblem {
    problem: Problem,
    base: Hardpoints,
    side: Side,
    /// The base hardpoints in the corner frame.
    base_corner: Hardpoints,
    /// For each free coordinate: its index in `Hardpoints::coordinates_mut` (`3 point +
    /// axis`) and the sign that maps it into the corner frame.
    var_slots: Vec<(usize, f64)>,
    /// The same mapping four coordinates at a time, for all 30 coordinates (see
    /// [`CoordBlock`]).
    coord_blocks: Vec<CoordBlock>,
    /// The terms' bells and limits on their values (see [`Scoring`]; the values are in its
    /// slot order).
    scoring: Scoring,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Distinct travels needed, and for each term the index of its travel.
    travels: Vec<f64>,
    term_travel: Vec<usize>,
    /// Fast path when the travels are exactly {−T, 0, +T} in roll mode: the terms'
    /// characteristics, computed by [`Context::roll3_values`] and nothing else.
    roll3: Option<Roll3Request>,
    /// The slots whose term is a ride characteristic (computed from the linkage after the
    /// corner's characteristics; their entries of `roll3` are placeholders).
    ride_slots: Vec<usize>,
    /// The packaging checks enforced, if any (their constraints follow the limits'), with the
    /// start design's packaging prepared on the problem's grid (`None` where it cannot be
    /// made: every design is then infeasible).
    packaging: Option<(
        crate::problem::PackagingSpec,
        Option<hardpoint_packaging::Packaging>,
    )>,
    /// The designs of this problem's car, for [`LocalProblem::evaluate_many`] four at a time.
    batch: DesignBatch,
}

/// Why a design cannot be evaluated (cheap to create: messages are made only when asked).
#[derive(Clone, Copy, Debug)]
enum Failure {
    Geometry(GeometryError),
    Pose(hardpoint_kinematics::PoseError),
    NotFinite(usize),
    Undefined(usize),
}

/// Why a design of the problem cannot be evaluated: it does not assemble at a position the
/// terms need, or a characteristic a term reads is undefined or not finite there. The message
/// names the term and the position.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct EvaluationError(pub String);

impl SuspensionProblem {
    /// Prepares a problem. Fails if the suspension's frame/side cannot be determined.
    pub fn new(problem: &Problem) -> Result<Self, GeometryError> {
        let s = &problem.suspension;
        let signs = s.signs()?;
        let side = s.side()?;
        let mut travels: Vec<f64> = Vec::new();
        let mut term_travel = Vec::new();
        for t in &problem.terms {
            let tr = t.position.travel(problem.travel);
            let i = match travels.iter().position(|&x| x == tr) {
                Some(i) => i,
                None => {
                    travels.push(tr);
                    travels.len() - 1
                }
            };
            term_travel.push(i);
        }
        let scores: Vec<Score> = problem.terms.iter().map(Term::score).collect();
        let scoring = Scoring::new(&scores, &problem.weights());
        let slot_term = &scoring.slot_term;
        let roll3 = problem.mode == Mode::Roll
            && travels
                .iter()
                .all(|&t| t == -problem.travel || t == 0.0 || t == problem.travel);
        let mut request = None;
        if roll3 {
            // Index the three positions as down, reference, up.
            let index = |t: f64| {
                if t < 0.0 {
                    0
                } else if t == 0.0 {
                    1
                } else {
                    2
                }
            };
            for (k, t) in term_travel.iter_mut().enumerate() {
                *t = index(problem.terms[k].position.travel(problem.travel));
            }
            travels = vec![-problem.travel, 0.0, problem.travel];
            // In slot order.
            request = Some(Roll3Request::new(slot_term.iter().map(|&k| {
                let c = match problem.terms[k].characteristic {
                    TermKey::Characteristic(c) => c,
                    // A placeholder (always defined): the slot gets the ride value after.
                    TermKey::Ride(_) => Characteristic::Camber,
                };
                (Roll3Position::ALL[term_travel[k]], c)
            })));
        }
        let ride_slots = (0..slot_term.len())
            .filter(|&i| matches!(problem.terms[slot_term[i]].characteristic, TermKey::Ride(_)))
            .collect();
        let base_corner = s.hardpoints.map(|p| signs.apply(p));
        let var_slots: Vec<(usize, f64)> = problem
            .variables
            .iter()
            .map(|v| (3 * v.hardpoint.index() + v.axis, signs.0[v.axis]))
            .collect();
        Ok(SuspensionProblem {
            base: s.hardpoints,
            coord_blocks: CoordBlock::blocks(&base_corner, &var_slots),
            base_corner,
            var_slots,
            side,
            lower: problem.lower(),
            upper: problem.upper(),
            travels,
            term_travel,
            roll3: request,
            ride_slots,
            batch: DesignBatch::new(side, s.wheel.radius, s.axle, &s.vehicle),
            packaging: problem
                .packaging
                .clone()
                .map(|spec| (spec.clone(), prepared_packaging(&spec, &problem.suspension))),
            scoring,
            problem: problem.clone(),
        })
    }

    /// The problem.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The suspension's own values of the free coordinates, clamped into the bounds.
    pub fn start_point(&self) -> Vec<f64> {
        self.problem
            .variables
            .iter()
            .map(|v| self.base[v.hardpoint][v.axis].clamp(v.lower, v.upper))
            .collect()
    }

    /// The hardpoints (suspension's frame) of a design.
    pub fn hardpoints(&self, x: &[f64]) -> Hardpoints {
        let mut hp = self.base;
        for (v, &xi) in self.problem.variables.iter().zip(x) {
            hp[v.hardpoint][v.axis] = xi;
        }
        hp
    }

    /// The suspension of a design (the problem's suspension with the design's hardpoints).
    pub fn suspension(&self, x: &[f64]) -> Suspension {
        self.problem.suspension.with_hardpoints(self.hardpoints(x))
    }

    /// Writes the value of each slot's term into `out` (`out.len()` = the number of terms; see
    /// `slot_term`), or says why the design cannot be evaluated, in the instruction set `isa`.
    /// No allocation for the usual down/reference/up in roll. `#[inline(always)]`: compiled
    /// into [`LocalProblem::evaluate`]'s [`simd::dispatch`] (and into `values`).
    #[inline(always)]
    fn term_values(&self, isa: Isa, x: &[f64], out: &mut [f64]) -> Result<(), Failure> {
        let hp = self.corner_hardpoints(isa, x);
        let s = &self.problem.suspension;
        // Results are borrowed where they were made: moving them out costs a copy each.
        let corner = Corner::new(&hp, self.side, s.wheel.radius);
        let corner = match &corner {
            Ok(c) => c,
            Err(e) => return Err(Failure::Geometry(*e)),
        };
        let ctx = Context::new(corner, s.axle, &s.vehicle);
        let at = self.problem.travel_at;
        if let Some(request) = &self.roll3 {
            ctx.roll3_values(corner, self.problem.travel, at, request, out)
                .map_err(Failure::Pose)?;
            if !self.ride_slots.is_empty() {
                let rides = self
                    .ride_model(corner)?
                    .roll3(corner, self.problem.travel, at)
                    .map_err(Failure::Pose)?;
                for &slot in &self.ride_slots {
                    out[slot] = self.term_value(&[], &rides, self.scoring.slot_term[slot])?;
                }
            }
            return Ok(());
        }
        let solve = |t: f64| corner.solve_rack(t, 0.0, at).map_err(Failure::Pose);
        let mode = self.problem.mode;
        let poses = self
            .travels
            .iter()
            .map(|&t| {
                let this = solve(t)?;
                let other = match mode {
                    Mode::Roll => solve(-t)?,
                    Mode::Bump => this,
                };
                Ok((this, other))
            })
            .collect::<Result<Vec<_>, Failure>>()?;
        let ch: Vec<Characteristics> = poses
            .iter()
            .map(|(this, other)| {
                let this = ctx.prepare(this);
                let other = match mode {
                    Mode::Roll => ctx.prepare(other),
                    Mode::Bump => this,
                };
                ctx.characteristics(mode, &this, &other)
            })
            .collect();
        let rides = if self.ride_slots.is_empty() {
            vec![]
        } else {
            let model = self.ride_model(corner)?;
            poses
                .iter()
                .zip(&self.travels)
                .map(|((this, other), &t)| {
                    model
                        .ride(corner, this, other, t, 0.0)
                        .map(|r| r.ride)
                        .map_err(Failure::Pose)
                })
                .collect::<Result<Vec<_>, Failure>>()?
        };
        for (v, &k) in out.iter_mut().zip(&self.scoring.slot_term) {
            *v = self.term_value(&ch, &rides, k)?;
        }
        Ok(())
    }

    /// The ride model of the problem's actuation and bar on the design's `corner`.
    fn ride_model(&self, corner: &Corner) -> Result<RideModel, Failure> {
        match RideModel::new(&self.problem.suspension, corner) {
            Ok(Some(m)) => Ok(m),
            // `Problem::load` refuses ride terms without an actuation or bar.
            Ok(None) => Err(Failure::Undefined(
                self.scoring.slot_term[self.ride_slots[0]],
            )),
            Err(e) => Err(Failure::Geometry(e.into())),
        }
    }

    /// The corner-frame hardpoints of design `x`: each free coordinate times its axis sign
    /// (exact, as `AxisSigns::apply`), four coordinates at a time, the others the base's.
    #[inline(always)]
    fn corner_hardpoints(&self, isa: Isa, x: &[f64]) -> Hardpoints {
        let mut hp = self.base_corner;
        if !self.var_slots.is_empty() {
            isa.four_lanes(CoordBlock::place(
                &self.coord_blocks,
                x,
                hp.coordinates_mut(),
            ));
        }
        hp
    }

    /// The value of term `k` from the characteristics (or, for a ride term, the ride
    /// characteristics) at the problem's travels.
    #[inline]
    fn term_value(&self, ch: &[Characteristics], rides: &[Ride], k: usize) -> Result<f64, Failure> {
        let i = self.term_travel[k];
        let value = match self.problem.terms[k].characteristic {
            TermKey::Characteristic(c) => ch[i].get(c),
            TermKey::Ride(r) => rides[i].get(r),
        };
        match value {
            Some(v) if v.is_finite() => Ok(v),
            // A NaN value would make its bell term NaN and the objective 0, the best.
            Some(_) => Err(Failure::NotFinite(k)),
            None => Err(Failure::Undefined(k)),
        }
    }

    /// The value of each term, or why the design cannot be evaluated.
    pub fn values(&self, x: &[f64]) -> Result<Vec<f64>, EvaluationError> {
        let mut slots = vec![0.0; self.scoring.slot_term.len()];
        self.term_values(Isa::Baseline, x, &mut slots)
            .map_err(|f| EvaluationError(self.describe(f)))?;
        let mut values = vec![0.0; slots.len()];
        for (&v, &k) in slots.iter().zip(&self.scoring.slot_term) {
            values[k] = v;
        }
        Ok(values)
    }

    fn describe(&self, f: Failure) -> String {
        match f {
            Failure::Geometry(e) => e.to_string(),
            Failure::Pose(e) => e.to_string(),
            Failure::NotFinite(k) => format!(
                "{} is not a finite number for this design (a degenerate geometry)",
                self.problem.terms[k].label()
            ),
            Failure::Undefined(k) => {
                format!(
                    "{} is undefined for this design",
                    self.problem.terms[k].label()
                )
            }
        }
    }

    /// [`LocalProblem::evaluate`] in whatever instruction set its caller is compiled for.
    #[inline(always)]
    fn evaluate_here(&self, isa: Isa, x: &[f64], g: &mut [f64]) -> f64 {
        let n = self.scoring.slot_term.len();
        // The slot values, zero up to a whole block of four.
        let (mut stack, mut heap) = ([0.0; SCRATCH], Vec::new());
        let slots = scratch(&mut stack, &mut heap, padded(n));
        let packed = match &self.packaging {
            None => Ok(()),
            Some(_) => {
                let m = self.scoring.n_limits();
                self.packaging_margins(x, &mut g[1 + m..])
            }
        };
        match (self.term_values(isa, x, &mut slots[..n]), packed) {
            (Ok(()), Ok(())) => {
                g[0] = 1.0;
                let m = self.scoring.n_limits();
                self.scoring.score(slots, &mut g[1..1 + m], isa)
            }
            _ => {
                g[0] = -1.0;
                g[1..].fill(INFEASIBLE_CONSTRAINT);
                INFEASIBLE_OBJECTIVE
            }
        }
    }

    /// The smallest margin of each enforced packaging check for design `x` (into `out`, one
    /// per check; a check with no item for the design has nothing to keep, and gets
    /// [`NO_PACKAGING_ITEM`]), or `Err` where the check cannot be made.
    fn packaging_margins(&self, x: &[f64], out: &mut [f64]) -> Result<(), ()> {
        let Some((spec, Some(start))) = &self.packaging else {
            return Err(());
        };
        let design = start.with_design(&self.suspension(x)).map_err(|_| ())?;
        let margins = design.margins(&spec.checks).map_err(|_| ())?;
        for (o, m) in out.iter_mut().zip(margins) {
            *o = m.map_or(NO_PACKAGING_ITEM, |m| m.min(NO_PACKAGING_ITEM));
        }
        if out.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(())
        }
    }

    /// The smallest margin of each enforced packaging check for design `x` (deg or mm, ≥ 0
    /// where it passes), as the optimiser's constraints see them; `None` without packaging
    /// checks or where the design cannot be checked.
    pub fn packaging_margins_of(
        &self,
        x: &[f64],
    ) -> Option<Vec<(hardpoint_packaging::Check, f64)>> {
        let (spec, _) = self.packaging.as_ref()?;
        let mut out = vec![0.0; spec.checks.len()];
        self.packaging_margins(x, &mut out).ok()?;
        Some(spec.checks.iter().copied().zip(out).collect())
    }

    /// The objective and constraints (into `g`) of a design with the characteristics `ch` at
    /// down, reference and up, whose every value is defined and finite (what
    /// [`DesignBatch::roll3_four`] gives): the slots of `request` read from them, then as
    /// [`SuspensionProblem::evaluate_here`].
    fn evaluate_characteristics(
        &self,
        request: &Roll3Request,
        ch: &[Characteristics; 3],
        g: &mut [f64],
    ) -> f64 {
        let n = self.scoring.slot_term.len();
        let (mut stack, mut heap) = ([0.0; SCRATCH], Vec::new());
        let slots = scratch(&mut stack, &mut heap, padded(n));
        for (v, &(position, c)) in slots.iter_mut().zip(request.slots()) {
            let i = match position {
                Roll3Position::Down => 0,
                Roll3Position::Reference => 1,
                Roll3Position::Up => 2,
            };
            // Defined: `roll3_four` checked every value.
            *v = ch[i].get(c).unwrap_or(f64::NAN);
        }
        simd::dispatch(
            #[inline(always)]
            |isa| {
                g[0] = 1.0;
                self.scoring.score(slots, &mut g[1..], isa)
            },
        )
    }

    /// The objective for term values (thesis eq. 164), in the order of the problem's terms:
    /// the same bits as [`LocalProblem::evaluate`] gives for a design with these values.
    pub fn objective_of(&self, values: &[f64]) -> f64 {
        // Two lanes at a time: the same bits as four, outside the dispatch.
        self.scoring
            .objective(&self.scoring.to_slots(values), Isa::Baseline)
    }

    /// Evaluates a design fully (for reports).
    pub fn evaluate_design(&self, x: &[f64]) -> Evaluation {
        match self.values(x) {
            Ok(values) => {
                let mut g = vec![0.0; self.scoring.n_limits()];
                self.scoring
                    .score(&self.scoring.to_slots(&values), &mut g, Isa::Baseline);
                let mut max_violation = self.scoring.max_violation(&g);
                if self.packaging.is_some() {
                    match self.packaging_margins_of(x) {
                        Some(margins) => {
                            for (_, m) in margins {
                                max_violation = max_violation.max(-m);
                            }
                        }
                        None => {
                            return Evaluation {
                                objective: INFEASIBLE_OBJECTIVE,
                                values: values.into_iter().map(Some).collect(),
                                max_violation: f64::INFINITY,
                                failure: Some("the packaging check cannot be made".into()),
                            };
                        }
                    }
                }
                Evaluation {
                    objective: self.objective_of(&values),
                    values: values.into_iter().map(Some).collect(),
                    max_violation,
                    failure: None,
                }
            }
            Err(e) => Evaluation {
                objective: INFEASIBLE_OBJECTIVE,
                values: vec![None; self.problem.terms.len()],
                max_violation: f64::INFINITY,
                failure: Some(e.0),
            },
        }
    }

    /// The limits a design misses: `(term, value, violated bound)`.
    pub fn missed_limits(&self, x: &[f64]) -> Vec<(Term, f64, f64)> {
        let Ok(values) = self.values(x) else {
            return Vec::new();
        };
        self.scoring
            .missed(&values)
            .into_iter()
            .map(|(k, v, b)| (self.problem.terms[k].clone(), v, b))
            .collect()
    }
}

/// `n` rounded up to a multiple of four: the slot values of an evaluation, padded to whole
/// blocks of four (the bells') and so of two (the bands').
#[inline(always)]
pub(super) fn padded(n: usize) -> usize {
    4 * n.div_ceil(4)
}

/// Length of the stack buffers of [`scratch`]: more than the usual problem's terms.
pub(super) const SCRATCH: usize = 32;

/// `n` zeros for scratch values of an evaluation: in `stack` when they fit (no allocation for
/// the usual problem sizes), else in `heap`.
#[inline(always)]
fn scratch<'a>(stack: &'a mut [f64; SCRATCH], heap: &'a mut Vec<f64>, n: usize) -> &'a mut [f64] {
    if n <= SCRATCH {
        &mut stack[..n]
    } else {
        heap.resize(n, 0.0);
        heap
    }
}

impl LocalProblem for SuspensionProblem {
    fn dim(&self) -> usize {
        self.lower.len()
    }

    /// One assembly constraint (`+1` assembled, `−1` not), one per limit, then one per
    /// enforced packaging check.
    fn n_constraints(&self) -> usize {
        1 + self.scoring.n_limits() + self.packaging.as_ref().map_or(0, |(p, _)| p.checks.len())
    }

    fn lower(&self) -> &[f64] {
        &self.lower
    }

    fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// In the processor's best instruction set ([`simd::dispatch`]; the same results bit for
    /// bit in every one).
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        simd::dispatch(
            #[inline(always)]
            |isa| self.evaluate_here(isa, x, g),
        )
    }

    /// Four designs at a time where the problem is the optimiser's usual one (down, reference
    /// and up in roll, [`SuspensionProblem`]'s `roll3_values` path): their characteristics in
    /// the lanes of one [`DesignBatch`] call, then each design's objective and constraints from
    /// its values as [`LocalProblem::evaluate`] computes them. `roll3_values` gives each value
    /// bit for bit as [`Context::roll3`] does, so each point gets what `evaluate` gives it; a
    /// group of four with a design that fails is evaluated one by one.
    fn evaluate_many(&self, xs: &[f64], fs: &mut [f64], gs: &mut [f64]) {
        let (n, m) = (self.dim(), self.n_constraints());
        let k = fs.len();
        let mut done = 0;
        // Ride terms and packaging checks are computed one design at a time.
        let one_by_one = !self.ride_slots.is_empty() || self.packaging.is_some();
        if let Some(request) = self.roll3.as_ref().filter(|_| !one_by_one) {
            let travel = self.problem.travel;
            let fast = self.problem.travel_at == hardpoint_kinematics::TravelAt::Lca3
                && travel != 0.0
                && travel.is_finite();
            while fast && done + 4 <= k {
                let x = &xs[done * n..(done + 4) * n];
                let hp: [Hardpoints; 4] = std::array::from_fn(|d| {
                    self.corner_hardpoints(Isa::Baseline, &x[d * n..(d + 1) * n])
                });
                let mut out: [DesignResult; 4] = std::array::from_fn(|_| {
                    Err(hardpoint_characteristics::DesignError::Pose(
                        hardpoint_kinematics::PoseError::NotFinite { travel, steer: 0.0 },
                    ))
                });
                let lanes = self
                    .batch
                    .roll3_four(&hp, travel, self.problem.travel_at, &mut out);
                for (d, r) in out.iter().enumerate() {
                    let j = done + d;
                    let g = &mut gs[j * m..(j + 1) * m];
                    fs[j] = match r {
                        Ok(ch) if lanes => self.evaluate_characteristics(request, ch, g),
                        _ => self.evaluate(&xs[j * n..(j + 1) * n], g),
                    };
                }
                done += 4;
            }
        }
        for j in done..k {
            fs[j] = self.evaluate(&xs[j * n..(j + 1) * n], &mut gs[j * m..(j + 1) * m]);
        }
    }

    fn max_violation(&self, _x: &[f64], g: &[f64]) -> f64 {
        if g[0] < 0.0 {
            return f64::INFINITY;
        }
        let m = self.scoring.n_limits();
        let packaging = g[1 + m..]
            .iter()
            .map(|&v| (-v).max(0.0))
            .fold(0.0, f64::max);
        self.scoring.max_violation(&g[1..1 + m]).max(packaging)
    }

    fn feasibility_tol(&self) -> f64 {
        FEASIBILITY_TOL
    }
}
