//! The objective and constraints of a [`Problem`] (thesis eq. 164–169).

use crate::optimiser::LocalProblem;
use crate::problem::{Problem, Term};
use hardpoint_characteristics::{
    Characteristics, Context, DesignBatch, DesignResult, PoseData, Roll3Position, Roll3Request,
};
use hardpoint_kinematics::{Corner, GeometryError, Hardpoints, Mode, Side, Suspension};
use hardpoint_simd::lanes::{FourLanes, Lane4, math};
use hardpoint_simd::{self as simd, Isa};

/// Objective value returned for a design that cannot be evaluated (does not assemble at a
/// required position, or a characteristic is undefined): worse than any real design (≤ 1).
pub const INFEASIBLE_OBJECTIVE: f64 = 2.0;

/// Constraint value (scaled) of every constraint of a design that cannot be evaluated.
pub const INFEASIBLE_CONSTRAINT: f64 = -10.0;

/// Tolerance (in each characteristic's unit) within which a limit counts as met.
pub const FEASIBILITY_TOL: f64 = 1e-6;

/// One hard constraint `g ≥ 0` from the limits of a term.
///
/// A two-sided limit `[lo, hi]` is the single constraint `1 − |v − mid| / half ≥ 0` (mid and
/// half-width of the band), which holds exactly when both limits do: half as many constraints
/// for the optimiser to model, and the kink at `mid` lies where the constraint is inactive.
/// A one-sided limit is `±(v − bound) / scale ≥ 0` with the term's width as scale.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Limit {
    Band { term: usize, mid: f64, half: f64 },
    Lower { term: usize, bound: f64, scale: f64 },
    Upper { term: usize, bound: f64, scale: f64 },
}

impl Limit {
    /// The violation in the characteristic's unit for a scaled constraint value.
    #[inline]
    fn violation(&self, g: f64) -> f64 {
        let unit = match *self {
            Limit::Band { half, .. } => half,
            Limit::Lower { scale, .. } | Limit::Upper { scale, .. } => scale,
        };
        (-g * unit).max(0.0)
    }

    /// Bands 0, lower limits 1, upper limits 2: the order of the constraints.
    fn kind(&self) -> u8 {
        match self {
            Limit::Band { .. } => 0,
            Limit::Lower { .. } => 1,
            Limit::Upper { .. } => 2,
        }
    }

    fn term(&self) -> usize {
        match *self {
            Limit::Band { term, .. } | Limit::Lower { term, .. } | Limit::Upper { term, .. } => {
                term
            }
        }
    }

    /// The bound a value violates, if it violates one.
    fn violated_bound(&self, v: f64) -> Option<f64> {
        match *self {
            Limit::Band { mid, half, .. } => {
                if v < mid - half - FEASIBILITY_TOL {
                    Some(mid - half)
                } else if v > mid + half + FEASIBILITY_TOL {
                    Some(mid + half)
                } else {
                    None
                }
            }
            Limit::Lower { bound, .. } => (v < bound - FEASIBILITY_TOL).then_some(bound),
            Limit::Upper { bound, .. } => (v > bound + FEASIBILITY_TOL).then_some(bound),
        }
    }
}

/// Everything one evaluation of a design gives.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The objective (thesis eq. 164), in [0, 1] for a design that evaluates;
    /// [`INFEASIBLE_OBJECTIVE`] otherwise.
    pub objective: f64,
    /// Each term's characteristic value (`None`: the design does not evaluate there).
    pub values: Vec<Option<f64>>,
    /// Largest limit violation in the characteristic's unit (0 when every limit is met); a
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
    /// The term whose value each slot of an evaluation holds: the terms with a band limit
    /// first, then the others, each in term order (the bands' constraints then read their
    /// values four at a time, in order).
    slot_term: Vec<usize>,
    /// The weighted bell of every slot (see [`Bells`]).
    bells: Bells,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Distinct travels needed, and for each term the index of its travel.
    travels: Vec<f64>,
    term_travel: Vec<usize>,
    /// Fast path when the travels are exactly {−T, 0, +T} in roll mode: the terms'
    /// characteristics, computed by [`Context::roll3_values`] and nothing else.
    roll3: Option<Roll3Request>,
    /// The constraints in the order of `g[1..]`: the bands, then the lower and the upper
    /// limits (each in term order).
    limits: Vec<Limit>,
    /// The same constraints prepared for [`LocalProblem::evaluate`] on slot values.
    constraints: Constraints,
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
        // Scales below this would overflow the scaled constraints of an ordinary value to
        // infinity (a file may give any width > 0 and limits any distance apart).
        const MIN_SCALE: f64 = 1e-9;
        let mut limits = Vec::new();
        for (term, t) in problem.terms.iter().enumerate() {
            let scale = t.width.clamp(MIN_SCALE, 1.0);
            match (t.min, t.max) {
                (Some(lo), Some(hi)) if 0.5 * (hi - lo) >= MIN_SCALE => limits.push(Limit::Band {
                    term,
                    // Halves first: no overflow for limits near ±f64::MAX.
                    mid: 0.5 * lo + 0.5 * hi,
                    half: 0.5 * (hi - lo),
                }),
                (lo, hi) => {
                    if let Some(bound) = lo {
                        limits.push(Limit::Lower { term, bound, scale });
                    }
                    if let Some(bound) = hi {
                        limits.push(Limit::Upper { term, bound, scale });
                    }
                }
            }
        }
        // Bands first, then lower, then upper limits: one loop of one kind each in `evaluate`.
        limits.sort_by_key(Limit::kind);
        // The slots: the terms of the bands in their order, then the others.
        let mut slot_term: Vec<usize> = limits
            .iter()
            .filter(|l| l.kind() == 0)
            .map(Limit::term)
            .collect();
        let banded = slot_term.clone();
        slot_term.extend((0..problem.terms.len()).filter(|k| !banded.contains(k)));
        let mut term_slot = vec![0; slot_term.len()];
        for (s, &k) in slot_term.iter().enumerate() {
            term_slot[k] = s;
        }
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
                (
                    Roll3Position::ALL[term_travel[k]],
                    problem.terms[k].characteristic,
                )
            })));
        }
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
            bells: Bells::new(
                slot_term.len(),
                problem
                    .weights()
                    .into_iter()
                    .zip(&problem.terms)
                    .enumerate()
                    .filter_map(|(k, (w, t))| {
                        t.target
                            .filter(|_| w > 0.0)
                            .map(|target| (term_slot[k], w, Bell::new(target, t.width, t.flatness)))
                    })
                    .collect(),
            ),
            lower: problem.lower(),
            upper: problem.upper(),
            travels,
            term_travel,
            roll3: request,
            constraints: Constraints::new(&limits, &term_slot),
            batch: DesignBatch::new(side, s.wheel.radius, s.axle, &s.vehicle),
            limits,
            slot_term,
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
            return ctx
                .roll3_values(corner, self.problem.travel, at, request, out)
                .map_err(Failure::Pose);
        }
        let solve = |t: f64| -> Result<PoseData, Failure> {
            corner
                .solve_rack(t, 0.0, at)
                .map(|p| ctx.prepare(&p))
                .map_err(Failure::Pose)
        };
        let mode = self.problem.mode;
        let ch = self
            .travels
            .iter()
            .map(|&t| {
                let this = solve(t)?;
                let other = match mode {
                    Mode::Roll => solve(-t)?,
                    Mode::Bump => this,
                };
                Ok(ctx.characteristics(mode, &this, &other))
            })
            .collect::<Result<Vec<_>, Failure>>()?;
        for (v, &k) in out.iter_mut().zip(&self.slot_term) {
            *v = self.term_value(&ch, k)?;
        }
        Ok(())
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

    /// The value of term `k` from the characteristics at the problem's travels.
    #[inline]
    fn term_value(&self, ch: &[Characteristics], k: usize) -> Result<f64, Failure> {
        match ch[self.term_travel[k]].get(self.problem.terms[k].characteristic) {
            Some(v) if v.is_finite() => Ok(v),
            // A NaN value would make its bell term NaN and the objective 0, the best.
            Some(_) => Err(Failure::NotFinite(k)),
            None => Err(Failure::Undefined(k)),
        }
    }

    /// The value of each term, or why the design cannot be evaluated.
    pub fn values(&self, x: &[f64]) -> Result<Vec<f64>, EvaluationError> {
        let mut slots = vec![0.0; self.slot_term.len()];
        self.term_values(Isa::Baseline, x, &mut slots)
            .map_err(|f| EvaluationError(self.describe(f)))?;
        let mut values = vec![0.0; slots.len()];
        for (&v, &k) in slots.iter().zip(&self.slot_term) {
            values[k] = v;
        }
        Ok(values)
    }

    /// Term values in slot order, padded with zeros to whole blocks of four.
    fn to_slots(&self, values: &[f64]) -> Vec<f64> {
        let mut slots = vec![0.0; padded(values.len())];
        for (s, &k) in slots.iter_mut().zip(&self.slot_term) {
            *s = values[k];
        }
        slots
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
        let n = self.slot_term.len();
        // The slot values, zero up to a whole block of four.
        let (mut stack, mut heap) = ([0.0; SCRATCH], Vec::new());
        let slots = scratch(&mut stack, &mut heap, padded(n));
        match self.term_values(isa, x, &mut slots[..n]) {
            Ok(()) => {
                g[0] = 1.0;
                self.constraints.write(slots, &mut g[1..], isa);
                (1.0 - self.bells.sum(slots, isa)).max(0.0)
            }
            _ => {
                g[0] = -1.0;
                g[1..].fill(INFEASIBLE_CONSTRAINT);
                INFEASIBLE_OBJECTIVE
            }
        }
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
        let n = self.slot_term.len();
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
                self.constraints.write(slots, &mut g[1..], isa);
                (1.0 - self.bells.sum(slots, isa)).max(0.0)
            },
        )
    }

    /// The objective for term values (thesis eq. 164), in the order of the problem's terms:
    /// the same bits as [`LocalProblem::evaluate`] gives for a design with these values.
    pub fn objective_of(&self, values: &[f64]) -> f64 {
        // Two lanes at a time: the same bits as four, outside the dispatch.
        (1.0 - self.bells.sum(&self.to_slots(values), Isa::Baseline)).max(0.0)
    }

    /// Evaluates a design fully (for reports).
    pub fn evaluate_design(&self, x: &[f64]) -> Evaluation {
        match self.values(x) {
            Ok(values) => {
                let mut g = vec![0.0; self.limits.len()];
                self.constraints
                    .write(&self.to_slots(&values), &mut g, Isa::Baseline);
                let max_violation = self
                    .limits
                    .iter()
                    .zip(&g)
                    .map(|(l, &gi)| l.violation(gi))
                    .fold(0.0, f64::max);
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
        self.limits
            .iter()
            .filter_map(|l| {
                let v = values[l.term()];
                l.violated_bound(v)
                    .map(|b| (self.problem.terms[l.term()].clone(), v, b))
            })
            .collect()
    }
}

/// One bell-shaped objective term `exp(−|x − t|^k / m)` (thesis eq. 164).
///
/// ```
/// use hardpoint_optim::bell;
/// assert_eq!(bell(2.0, 2.0, 0.5, 1.0), 1.0);
/// assert!((bell(3.0, 2.0, 0.5, 2.0) - (-2.0f64).exp()).abs() < 1e-15);
/// ```
#[inline]
pub fn bell(x: f64, target: f64, width: f64, flatness: f64) -> f64 {
    Bell::new(target, width, flatness).at(x)
}

/// A bell-shaped term with its constants prepared: the flatness as an integer power where it
/// is one (the usual case), and the reciprocal width.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Bell {
    target: f64,
    inv_width: f64,
    power: Power,
}

/// Largest flatness taken as an integer power (its binary digits: [`POWER_BITS`]).
const MAX_INT_POWER: u32 = 16;

/// Binary digits of the integer powers up to [`MAX_INT_POWER`].
const POWER_BITS: usize = 5;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Power {
    Int(u32),
    Real(f64),
}

impl Power {
    /// `d^k` (`d ≥ 0`). An integer power is the product of the squarings `d^(2^j)` of its
    /// binary digits, in increasing `j` (`d³ = d · d²`, `d⁴ = (d²)²`, `d⁵ = d · d⁴`): the
    /// definition [`Bells::sum`] computes four lanes at a time, bit for bit.
    #[inline]
    fn of(self, d: f64) -> f64 {
        match self {
            Power::Int(k) => {
                let mut p = if k & 1 == 1 { d } else { 1.0 };
                let (mut sq, mut rest) = (d, k >> 1);
                while rest != 0 {
                    sq = sq * sq;
                    if rest & 1 == 1 {
                        p *= sq;
                    }
                    rest >>= 1;
                }
                p
            }
            Power::Real(k) => d.powf(k),
        }
    }
}

impl Bell {
    fn new(target: f64, width: f64, flatness: f64) -> Self {
        let power = if flatness.fract() == 0.0 && (1.0..=MAX_INT_POWER as f64).contains(&flatness) {
            Power::Int(flatness as u32)
        } else {
            Power::Real(flatness)
        };
        Bell {
            target,
            inv_width: 1.0 / width,
            power,
        }
    }

    /// The bell's value at `x`, `exp(self.exponent(x))`.
    #[inline]
    fn at(&self, x: f64) -> f64 {
        math::exp(self.exponent(x))
    }

    /// `−|x − t|^k / m`, as `|x − t|^k · (−1/m)`.
    #[inline]
    fn exponent(&self, x: f64) -> f64 {
        self.power.of((x - self.target).abs()) * -self.inv_width
    }
}

/// Four of the 30 corner-frame coordinates of a design: each either its base value or
/// `x[idx] · sign` for the free coordinate `idx` of the design vector `x`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct CoordBlock {
    /// The design-vector index of each free lane (0 in the others, read and discarded).
    idx: [u32; 4],
    /// Every bit set in the free lanes, none in the others.
    free: [f64; 4],
    /// The sign into the corner frame of each free lane.
    sign: [f64; 4],
    /// The base value of each fixed lane, zero bits in the free ones.
    base: [f64; 4],
}

impl CoordBlock {
    /// The blocks of the coordinates `base` with the free ones `var_slots` (`(coordinate,
    /// sign)` of each design variable in order; a later one wins, as in the plain loop).
    fn blocks(base: &Hardpoints, var_slots: &[(usize, f64)]) -> Vec<CoordBlock> {
        let mut base = *base;
        let coordinates = *base.coordinates_mut();
        let mut blocks = vec![
            CoordBlock {
                idx: [0; 4],
                free: [0.0; 4],
                sign: [1.0; 4],
                base: [0.0; 4],
            };
            coordinates.len().div_ceil(4)
        ];
        for (c, &v) in coordinates.iter().enumerate() {
            blocks[c / 4].base[c % 4] = v;
        }
        for (k, &(c, sign)) in var_slots.iter().enumerate() {
            let b = &mut blocks[c / 4];
            b.idx[c % 4] = k as u32;
            b.free[c % 4] = f64::from_bits(u64::MAX);
            b.sign[c % 4] = sign;
            b.base[c % 4] = 0.0;
        }
        blocks
    }

    /// The design `x`'s coordinates into `out`, in four lanes ([`Isa::four_lanes`]); the
    /// caller makes sure `x` holds every design variable (the gathers check it, too).
    fn place<'a>(
        blocks: &'a [CoordBlock],
        x: &'a [f64],
        out: &'a mut [f64; 30],
    ) -> impl FourLanes<Output = ()> + 'a {
        struct Place<'a>(&'a [CoordBlock], &'a [f64], &'a mut [f64; 30]);
        impl FourLanes for Place<'_> {
            type Output = ();
            #[inline(always)]
            fn run<Q: Lane4>(self) {
                let Place(blocks, x, out) = self;
                for (b, o) in blocks.iter().zip(out.chunks_mut(4)) {
                    let v = Q::gather(x, b.idx) * Q::from_array(b.sign);
                    let v = v.bitand(Q::from_array(b.free)).bitor(Q::from_array(b.base));
                    o.copy_from_slice(&v.to_array()[..o.len()]);
                }
            }
        }
        Place(blocks, x, out)
    }
}

/// `n` rounded up to a multiple of four: the slot values of an evaluation, padded to whole
/// blocks of four (the bells') and so of two (the bands').
#[inline(always)]
fn padded(n: usize) -> usize {
    4 * n.div_ceil(4)
}

/// Four slots' bells: targets, `−1/width`, weights and, for each binary digit `j` of the
/// integer powers, the mask of the lanes whose power has it and 1 in the others (the factor
/// `d^(2^j)` of a lane is `(d^(2^j) & mask) | fill`: itself or 1).
#[derive(Clone, Copy, Debug, PartialEq)]
struct BellBlock {
    target: [f64; 4],
    neg_inv_width: [f64; 4],
    weight: [f64; 4],
    digit: [([f64; 4], [f64; 4]); POWER_BITS],
}

/// The weighted bells of every slot, four slots at a time: in the four lanes of one AVX
/// register where the processor has them ([`Isa::four_lanes`]), else as two pairs with one
/// accumulator each, so that both add the same numbers in the same order.
///
/// A slot whose bell has an integer power is a lane of `blocks`; the others (no bell: no
/// target or no weight; or a power that is not an integer of 1 to 16) are lanes of weight 0
/// there (and power 1, target 0, width ∞: an exponent of −0, a bell of 1, times 0), and the
/// non-integer powers are summed one by one from `other`.
#[derive(Clone, Debug)]
struct Bells {
    blocks: Vec<BellBlock>,
    /// Binary digits of the largest integer power among the lanes.
    digits: usize,
    /// `(slot, weight, bell)` of the bells of a power that is not an integer of 1 to 16.
    other: Vec<(usize, f64, Bell)>,
}

impl Bells {
    /// The bells `(slot, weight, bell)` of `n` slots (at most one per slot).
    fn new(n: usize, bells: Vec<(usize, f64, Bell)>) -> Self {
        let lanes = 4 * n.div_ceil(4);
        let (mut target, mut neg_inv_width, mut weight) =
            (vec![0.0; lanes], vec![-0.0; lanes], vec![0.0; lanes]);
        let mut powers = vec![1; lanes];
        let (mut digits, mut other) = (1, Vec::new());
        for (s, w, b) in bells {
            let Power::Int(k) = b.power else {
                other.push((s, w, b));
                continue;
            };
            (target[s], neg_inv_width[s], weight[s], powers[s]) = (b.target, -b.inv_width, w, k);
            digits = digits.max(32 - k.leading_zeros() as usize);
        }
        let four = |v: &[f64], i: usize| std::array::from_fn(|l| v[4 * i + l]);
        Bells {
            blocks: (0..lanes / 4)
                .map(|i| BellBlock {
                    target: four(&target, i),
                    neg_inv_width: four(&neg_inv_width, i),
                    weight: four(&weight, i),
                    digit: std::array::from_fn(|j| {
                        let has: [bool; 4] =
                            std::array::from_fn(|l| powers[4 * i + l] >> j & 1 == 1);
                        let mask = has.map(|h| f64::from_bits(if h { u64::MAX } else { 0 }));
                        (mask, has.map(|h| if h { 0.0 } else { 1.0 }))
                    }),
                })
                .collect(),
            digits,
            other,
        }
    }

    /// `Σ w · bell(slots[s])` over the slots' bells, each bell as [`Bell::at`] computes it,
    /// in the instruction set `isa` (the same bits in every one): four slots at a time
    /// (`slots.len()` a multiple of four, at least the slots; beyond the last slot any
    /// finite values), lane `l`'s terms added in lane `l`, the lanes' sums added as
    /// `(l0 + l1) + (l2 + l3)`, then the bells of non-integer power one by one.
    #[inline(always)]
    fn sum(&self, slots: &[f64], isa: Isa) -> f64 {
        // The number of digits known to the loop: no loop over them.
        let lanes = match self.digits {
            1 => self.sum_digits::<1>(slots, isa),
            2 => self.sum_digits::<2>(slots, isa),
            3 => self.sum_digits::<3>(slots, isa),
            4 => self.sum_digits::<4>(slots, isa),
            _ => self.sum_digits::<POWER_BITS>(slots, isa),
        };
        let mut total = lanes;
        for &(s, w, b) in &self.other {
            total += w * b.at(slots[s]);
        }
        total
    }

    /// The lanes' part of [`Bells::sum`] with `D == self.digits`.
    #[inline(always)]
    fn sum_digits<const D: usize>(&self, slots: &[f64], isa: Isa) -> f64 {
        let slots = &slots[..4 * self.blocks.len()];
        /// The blocks in four lanes.
        struct Four<'a, const D: usize>(&'a [BellBlock], &'a [f64]);
        impl<const D: usize> FourLanes for Four<'_, D> {
            type Output = f64;
            #[inline(always)]
            fn run<Q: Lane4>(self) -> f64 {
                let Four(blocks, slots) = self;
                let mut acc = Q::splat(0.0);
                for (i, b) in blocks.iter().enumerate() {
                    let v = [
                        slots[4 * i],
                        slots[4 * i + 1],
                        slots[4 * i + 2],
                        slots[4 * i + 3],
                    ];
                    let d = (Q::from_array(v) - Q::from_array(b.target)).abs();
                    // d^k as `Power::of`: the squarings of the digits the lane's power has.
                    let (mask, fill) = b.digit[0];
                    let mut p = d.bitand(Q::from_array(mask)).bitor(Q::from_array(fill));
                    let mut sq = d;
                    for &(mask, fill) in &b.digit[1..D] {
                        sq = sq * sq;
                        p = p * sq.bitand(Q::from_array(mask)).bitor(Q::from_array(fill));
                    }
                    let z = p * Q::from_array(b.neg_inv_width);
                    acc = acc + Q::from_array(b.weight) * math::exp(z);
                }
                let a = acc.to_array();
                (a[0] + a[1]) + (a[2] + a[3])
            }
        }
        isa.four_lanes(Four::<D>(&self.blocks, slots))
    }
}

/// Length of the stack buffers of [`scratch`]: more than the usual problem's terms.
const SCRATCH: usize = 32;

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

/// The constraints prepared for slot values: the bands are the first slots (see
/// `SuspensionProblem::slot_term`), four at a time; the one-sided limits one by one.
#[derive(Clone, Debug)]
struct Constraints {
    /// Number of bands.
    bands: usize,
    /// Centre and reciprocal half-width of the bands, four slots per block (zeros beyond).
    band_blocks: Vec<([f64; 4], [f64; 4])>,
    /// `(slot, bound, 1 / scale)` of the lower and of the upper limits.
    lower: Vec<(usize, f64, f64)>,
    upper: Vec<(usize, f64, f64)>,
}

impl Constraints {
    /// The constraints of `limits` (sorted by [`Limit::kind`], the bands' terms in the
    /// first slots in their order), with `term_slot` the slot of each term.
    fn new(limits: &[Limit], term_slot: &[usize]) -> Self {
        let (mut mid, mut inv) = (Vec::new(), Vec::new());
        let (mut lower, mut upper) = (Vec::new(), Vec::new());
        for l in limits {
            match *l {
                Limit::Band { term, mid: m, half } => {
                    debug_assert_eq!(term_slot[term], mid.len(), "the bands are the first slots");
                    mid.push(m);
                    inv.push(1.0 / half);
                }
                Limit::Lower { term, bound, scale } => {
                    lower.push((term_slot[term], bound, 1.0 / scale))
                }
                Limit::Upper { term, bound, scale } => {
                    upper.push((term_slot[term], bound, 1.0 / scale))
                }
            }
        }
        let bands = mid.len();
        mid.resize(padded(bands), 0.0);
        inv.resize(mid.len(), 0.0);
        let four = |v: &[f64]| [v[0], v[1], v[2], v[3]];
        Constraints {
            bands,
            band_blocks: mid
                .chunks_exact(4)
                .zip(inv.chunks_exact(4))
                .map(|(m, i)| (four(m), four(i)))
                .collect(),
            lower,
            upper,
        }
    }

    /// The scaled constraint value of each limit, in the order of the limits, for the slot
    /// values `slots` (padded to whole blocks of four), in the instruction set `isa` (the
    /// same bits in every one): `1 − |v − mid| / half` for a band, `±(v − bound) / scale`
    /// for a one-sided limit, the divisions as products with the prepared reciprocals. The
    /// one definition of the constraints, for the optimiser and the reports.
    #[inline(always)]
    fn write(&self, slots: &[f64], g: &mut [f64], isa: Isa) {
        let (gb, rest) = g.split_at_mut(self.bands);
        let (gl, gu) = rest.split_at_mut(self.lower.len());
        let v = &slots[..4 * self.band_blocks.len()];
        /// The bands of whole blocks in four lanes, and the block of the rest.
        struct Four<'a>(&'a [([f64; 4], [f64; 4])], &'a [f64], &'a mut [f64]);
        impl FourLanes for Four<'_> {
            type Output = ();
            #[inline(always)]
            fn run<Q: Lane4>(self) {
                let Four(blocks, v, gb) = self;
                let i = gb.len() / 4;
                let mut out = gb.chunks_exact_mut(4);
                for (i, ((mid, inv), o)) in blocks.iter().zip(&mut out).enumerate() {
                    let x = Q::from_array([v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]]);
                    let d = (x - Q::from_array(*mid)).abs();
                    o.copy_from_slice(&(Q::splat(1.0) - d * Q::from_array(*inv)).to_array());
                }
                let tail = out.into_remainder();
                if !tail.is_empty() {
                    let (mid, inv) = &blocks[i];
                    let x = Q::from_array([v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]]);
                    let d = (x - Q::from_array(*mid)).abs();
                    let r = (Q::splat(1.0) - d * Q::from_array(*inv)).to_array();
                    tail.copy_from_slice(&r[..tail.len()]);
                }
            }
        }
        isa.four_lanes(Four(&self.band_blocks, v, gb));
        for (gi, &(s, bound, inv)) in gl.iter_mut().zip(&self.lower) {
            *gi = (slots[s] - bound) * inv;
        }
        for (gi, &(s, bound, inv)) in gu.iter_mut().zip(&self.upper) {
            *gi = (bound - slots[s]) * inv;
        }
    }
}

impl LocalProblem for SuspensionProblem {
    fn dim(&self) -> usize {
        self.lower.len()
    }

    /// One assembly constraint (`+1` assembled, `−1` not) and one per limit.
    fn n_constraints(&self) -> usize {
        1 + self.limits.len()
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
        if let Some(request) = &self.roll3 {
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
        g[1..]
            .iter()
            .zip(&self.limits)
            .map(|(gi, l)| l.violation(*gi))
            .fold(0.0, f64::max)
    }

    fn feasibility_tol(&self) -> f64 {
        FEASIBILITY_TOL
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The grouped bells sum to the term-by-term sum of `bell`, whatever the powers.
    #[test]
    fn grouped_bells_sum_the_terms() {
        let flatness = [1.0, 5.0, 2.0, 3.0, 2.5, 4.0, 1.0, 16.0, 2.0, 0.5];
        let bells: Vec<_> = flatness
            .iter()
            .enumerate()
            .map(|(k, &f)| (k, 0.1 * (k + 1) as f64, Bell::new(0.3 * k as f64, 0.7, f)))
            .collect();
        let mut values: Vec<f64> = (0..flatness.len()).map(|k| 0.25 * k as f64 + 0.1).collect();
        let direct: f64 = bells
            .iter()
            .map(|(k, w, b)| w * bell(values[*k], b.target, 1.0 / b.inv_width, flatness[*k]))
            .sum();
        values.resize(12, 0.0);
        let b = Bells::new(flatness.len(), bells);
        let grouped = b.sum(&values, Isa::Baseline);
        assert!((grouped - direct).abs() < 1e-15, "{grouped} vs {direct}");
        assert!(grouped > 0.1, "the bells are not all zero: {grouped}");
        assert_eq!(
            b.sum(&values, Isa::Avx2Fma),
            grouped,
            "four lanes, the same bits"
        );
    }

    /// A bell alone in any lane of a block, with the other lanes' powers anything: exactly
    /// `w · bell(x)` in four lanes of either instruction set (their powers are `Power::of`
    /// bit for bit), for every integer power, and `Power::of` is `d^k` to within rounding.
    #[test]
    fn one_bell_in_four_lanes_is_the_bell() {
        let xs = [0.0, 0.37, 1.0, 1.9, 3.25, 12.5, 250.0];
        for k in 1..=MAX_INT_POWER {
            for (i, &x) in xs.iter().enumerate() {
                let d = (x - 0.3f64).abs();
                let p = Power::Int(k).of(d);
                assert!(
                    (p - d.powi(k as i32)).abs() <= 1e-15 * k as f64 * p,
                    "{d}^{k}"
                );
                let lane = i % 4;
                // Neighbours of other powers and no weight.
                let mut bells: Vec<_> = (0..4)
                    .filter(|&l| l != lane)
                    .map(|l| (l, 0.0, Bell::new(1.0, 2.0, (l + 2) as f64)))
                    .collect();
                bells.push((lane, 0.7, Bell::new(0.3, 2.5, k as f64)));
                let mut slots = [0.5; 4];
                slots[lane] = x;
                let b = Bells::new(4, bells);
                for isa in [Isa::Baseline, Isa::Avx2Fma] {
                    let sum = b.sum(&slots, isa);
                    assert_eq!(sum, 0.7 * bell(x, 0.3, 2.5, k as f64), "power {k}, x {x}");
                }
            }
        }
        assert_eq!(Power::Int(3).of(1.1), 1.1 * (1.1 * 1.1));
        assert_eq!(Power::Int(4).of(1.1), (1.1 * 1.1) * (1.1 * 1.1));
    }

    /// The four-lane placement of a design's coordinates is the plain loop's, bit for bit,
    /// whatever the free coordinates, their order and their signs (every sign is +1 in the
    /// example problems' SAE frame, so this is where −1 is checked).
    #[test]
    fn coordinates_in_four_lanes_are_the_plain_loop() {
        let base = Hardpoints::from_arrays(std::array::from_fn(|i| {
            std::array::from_fn(|a| (10 * i + a) as f64 + 0.25)
        }));
        let mut state = 7u64;
        let mut next = move |n: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % n
        };
        for _ in 0..200 {
            // A random subset of the 30 coordinates in a random order, random signs.
            let mut coords: Vec<usize> = (0..30).collect();
            for i in (1..30).rev() {
                coords.swap(i, next(i as u64 + 1) as usize);
            }
            coords.truncate(1 + next(30) as usize);
            let slots: Vec<(usize, f64)> = coords
                .iter()
                .map(|&c| (c, if next(2) == 0 { 1.0 } else { -1.0 }))
                .collect();
            let x: Vec<f64> = (0..slots.len())
                .map(|k| next(1000) as f64 * 0.37 - k as f64)
                .collect();
            let blocks = CoordBlock::blocks(&base, &slots);
            let mut plain = base;
            for (&(c, sign), &xi) in slots.iter().zip(&x) {
                plain.coordinates_mut()[c] = xi * sign;
            }
            for isa in [Isa::Baseline, Isa::Avx2Fma] {
                let mut four = base;
                isa.four_lanes(CoordBlock::place(&blocks, &x, four.coordinates_mut()));
                let bits = |h: &mut Hardpoints| h.coordinates_mut().map(f64::to_bits);
                assert_eq!(bits(&mut four), bits(&mut plain), "{isa:?}, {slots:?}");
            }
        }
    }

    /// More bells than the stack buffer holds (the heap path), a number that leaves the last
    /// block of four part empty, and exponents beyond `exp`'s fast range: still the sum of
    /// `bell` term by term, in both instruction sets.
    #[test]
    fn many_bells_sum_the_terms() {
        let n = SCRATCH + 9;
        let bells: Vec<_> = (0..n)
            .map(|k| {
                (
                    k,
                    1.0 + k as f64,
                    Bell::new(0.0, 0.5, [1.0, 2.0, 3.5][k % 3]),
                )
            })
            .collect();
        // Values from 0 to 40: exponents down to −40^3.5 / 0.5, far below −708.
        let mut values: Vec<f64> = (0..n).map(|k| k as f64).collect();
        let direct: f64 = bells.iter().map(|(k, w, b)| w * b.at(values[*k])).sum();
        values.resize(padded(n), 0.0);
        let b = Bells::new(n, bells);
        let grouped = b.sum(&values, Isa::Baseline);
        assert_eq!(
            b.sum(&values, Isa::Avx2Fma),
            grouped,
            "four lanes, the same bits"
        );
        assert!(
            (grouped - direct).abs() <= 1e-15 * direct,
            "{grouped} vs {direct}"
        );
        assert!(direct > 1.0, "{direct}");
    }

    /// The prepared constraints, in the order of `limits`: bands first (five: a block and a
    /// part of one), then lower, then upper limits, each the scaled distance from its
    /// bound(s).
    #[test]
    fn constraints_are_the_limits() {
        let mut limits = vec![
            Limit::Upper {
                term: 2,
                bound: 3.0,
                scale: 0.5,
            },
            Limit::Band {
                term: 0,
                mid: 1.0,
                half: 0.25,
            },
            Limit::Lower {
                term: 1,
                bound: -2.0,
                scale: 0.3,
            },
            Limit::Band {
                term: 2,
                mid: 2.0,
                half: 4.0,
            },
        ];
        // Bands at terms 3 to 5 too.
        for term in 3..6 {
            limits.push(Limit::Band {
                term,
                mid: term as f64,
                half: 0.5,
            });
        }
        limits.sort_by_key(Limit::kind);
        // Slots: the bands' terms 0, 2, 3, 4, 5, then term 1.
        let term_slot = [0, 5, 1, 2, 3, 4];
        let c = Constraints::new(&limits, &term_slot);
        let slots = [1.1, 3.7, 3.2, 4.0, 4.6, -2.5, 0.0, 0.0];
        let mut g = vec![0.0; limits.len()];
        c.write(&slots, &mut g, Isa::Baseline);
        let mut g4 = vec![0.0; limits.len()];
        c.write(&slots, &mut g4, Isa::Avx2Fma);
        assert_eq!(g, g4, "four lanes, the same bits");
        // By hand: bands at terms 0, 2, 3, 4, 5, the lower limit of term 1, the upper of
        // term 2.
        let want = [
            1.0 - (1.1f64 - 1.0).abs() / 0.25,
            1.0 - (3.7f64 - 2.0).abs() / 4.0,
            1.0 - (3.2f64 - 3.0).abs() / 0.5,
            1.0,
            1.0 - (4.6f64 - 5.0).abs() / 0.5,
            (-2.5 - -2.0) / 0.3,
            (3.0 - 3.7) / 0.5,
        ];
        assert_eq!(g.len(), want.len());
        for (gi, w) in g.iter().zip(want) {
            assert!((gi - w).abs() < 1e-14, "{gi} vs {w}");
        }
    }
}
