//! The objective and constraints of a [`Problem`] (thesis eq. 164–169).

use crate::optimiser::LocalProblem;
use crate::problem::{Problem, Term};
use hardpoint_characteristics::{Characteristics, Context, PoseData, Roll3Position, Roll3Request};
use hardpoint_kinematics::lanes::{F64x2, Lane, math};
use hardpoint_kinematics::{Corner, Hardpoints, Mode, Side, Suspension, simd};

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
    /// `(term, weight, bell)` of the terms that have a weight and a target, sorted by the
    /// bell's power, and where each power's run ends in it (see [`Bells`]).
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
    /// The same constraints prepared for [`LocalProblem::evaluate`]: `(term, centre,
    /// reciprocal scale)` of the bands, the lower and the upper limits.
    fast_limits: [Vec<(usize, f64, f64)>; 3],
}

/// Why a design cannot be evaluated (cheap to create: messages are made only when asked).
#[derive(Clone, Copy, Debug)]
enum Failure {
    Geometry(hardpoint_kinematics::GeometryError),
    Pose(hardpoint_kinematics::PoseError),
    NotFinite(usize),
    Undefined(usize),
}

/// A design that does not assemble or whose characteristics are undefined.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct DesignError(pub String);

impl SuspensionProblem {
    /// Prepares a problem. Fails if the suspension's frame/side cannot be determined.
    pub fn new(problem: &Problem) -> Result<Self, DesignError> {
        let s = &problem.suspension;
        let signs = s.signs().map_err(|e| DesignError(e.to_string()))?;
        let side = s.side().map_err(|e| DesignError(e.to_string()))?;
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
            request = Some(Roll3Request::new(
                problem
                    .terms
                    .iter()
                    .zip(&term_travel)
                    .map(|(t, &i)| (Roll3Position::ALL[i], t.characteristic)),
            ));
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
        Ok(SuspensionProblem {
            base: s.hardpoints,
            base_corner: s.hardpoints.map(|p| signs.apply(p)),
            var_slots: problem
                .variables
                .iter()
                .map(|v| (3 * v.hardpoint.index() + v.axis, signs.0[v.axis]))
                .collect(),
            side,
            bells: Bells::new(
                problem
                    .weights()
                    .into_iter()
                    .zip(&problem.terms)
                    .enumerate()
                    .filter_map(|(k, (w, t))| {
                        t.target
                            .filter(|_| w > 0.0)
                            .map(|target| (k, w, Bell::new(target, t.width, t.flatness)))
                    })
                    .collect(),
            ),
            lower: problem.lower(),
            upper: problem.upper(),
            travels,
            term_travel,
            roll3: request,
            fast_limits: fast_limits(&limits),
            limits,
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

    /// Writes the value of each term into `out`, or says why the design cannot be evaluated.
    /// No allocation for the usual down/reference/up in roll. `#[inline(always)]`: compiled
    /// into [`LocalProblem::evaluate`]'s [`simd::dispatch`] (and into `values`).
    #[inline(always)]
    fn term_values(&self, x: &[f64], out: &mut [f64]) -> Result<(), Failure> {
        // In the corner frame directly: each free coordinate times its axis sign (exact, as
        // `AxisSigns::apply`).
        let mut hp = self.base_corner;
        let coordinates = hp.coordinates_mut();
        for (&(i, sign), &xi) in self.var_slots.iter().zip(x) {
            coordinates[i] = xi * sign;
        }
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
        for (k, v) in out.iter_mut().enumerate() {
            *v = self.term_value(&ch, k)?;
        }
        Ok(())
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
    pub fn values(&self, x: &[f64]) -> Result<Vec<f64>, DesignError> {
        let mut values = vec![0.0; self.problem.terms.len()];
        self.term_values(x, &mut values)
            .map_err(|f| DesignError(self.describe(f)))?;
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
    fn evaluate_here(&self, x: &[f64], g: &mut [f64]) -> f64 {
        let n = self.problem.terms.len();
        let (mut stack, mut heap) = ([0.0; SCRATCH], Vec::new());
        let values = scratch(&mut stack, &mut heap, n);
        match self.term_values(x, values) {
            Ok(()) => {
                g[0] = 1.0;
                scaled_constraints(&self.fast_limits, values, &mut g[1..]);
                self.objective_of(values)
            }
            _ => {
                g[0] = -1.0;
                g[1..].fill(INFEASIBLE_CONSTRAINT);
                INFEASIBLE_OBJECTIVE
            }
        }
    }

    /// The objective for term values (thesis eq. 164).
    #[inline(always)]
    pub fn objective_of(&self, values: &[f64]) -> f64 {
        (1.0 - self.bells.sum(values)).max(0.0)
    }

    /// Evaluates a design fully (for reports).
    pub fn evaluate_design(&self, x: &[f64]) -> Evaluation {
        match self.values(x) {
            Ok(values) => {
                let mut g = vec![0.0; self.limits.len()];
                scaled_constraints(&self.fast_limits, &values, &mut g);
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

/// A bell-shaped term with its constants prepared: the flatness as a small integer power
/// where it is one (the usual case), and the reciprocal width.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Bell {
    target: f64,
    inv_width: f64,
    power: Power,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Power {
    Int(u32),
    Real(f64),
}

impl Power {
    /// `d^k` (`d ≥ 0`).
    #[inline]
    fn of(self, d: f64) -> f64 {
        match self {
            Power::Int(1) => d,
            Power::Int(2) => d * d,
            Power::Int(3) => d * d * d,
            Power::Int(4) => {
                let d2 = d * d;
                d2 * d2
            }
            Power::Int(k) => d.powi(k as i32),
            Power::Real(k) => d.powf(k),
        }
    }
}

impl Bell {
    fn new(target: f64, width: f64, flatness: f64) -> Self {
        let power = if flatness.fract() == 0.0 && (1.0..=16.0).contains(&flatness) {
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

    /// `−|x − t|^k / m`.
    #[inline]
    fn exponent(&self, x: f64) -> f64 {
        -self.power.of((x - self.target).abs()) * self.inv_width
    }
}

/// The weighted terms, sorted by the bell's power: one loop per power with the power known,
/// instead of a dispatch per term.
#[derive(Clone, Debug)]
struct Bells {
    /// `(term, target, 1 / width)` of the bells of integer power 1, 2, 3, 4.
    int: [Vec<(usize, f64, f64)>; 4],
    /// `(term, bell)` of the others.
    other: Vec<(usize, Bell)>,
    /// The weights, in the order of `int[0]`, …, `int[3]`, `other`.
    weights: Vec<f64>,
}

impl Bells {
    /// The bells `(term, weight, bell)`.
    fn new(bells: Vec<(usize, f64, Bell)>) -> Self {
        let mut int: [Vec<(usize, f64, f64, f64)>; 4] = Default::default();
        let mut other = Vec::new();
        for (k, w, b) in bells {
            match b.power {
                Power::Int(p @ 1..=4) => int[p as usize - 1].push((k, w, b.target, b.inv_width)),
                _ => other.push((k, w, b)),
            }
        }
        let weights = int
            .iter()
            .flat_map(|g| g.iter().map(|b| b.1))
            .chain(other.iter().map(|b| b.1))
            .collect();
        Bells {
            int: int.map(|g| g.into_iter().map(|(k, _, t, iw)| (k, t, iw)).collect()),
            other: other.into_iter().map(|(k, _, b)| (k, b)).collect(),
            weights,
        }
    }

    /// `Σ w · bell(values[term])`, each bell as [`Bell::at`] computes it: the exponents of
    /// every bell first, one loop per power, then their `exp` two at a time.
    #[inline(always)]
    fn sum(&self, values: &[f64]) -> f64 {
        // The exponent of every bell, in the order of `weights`; on the stack for the usual
        // problem sizes.
        let (mut stack, mut heap) = ([0.0; SCRATCH], Vec::new());
        let z = scratch(&mut stack, &mut heap, self.weights.len());
        #[inline(always)]
        fn run<'a>(
            b: &[(usize, f64, f64)],
            values: &[f64],
            z: &'a mut [f64],
            power: impl Fn(f64) -> f64,
        ) -> &'a mut [f64] {
            let (head, rest) = z.split_at_mut(b.len());
            for (z, &(k, t, iw)) in head.iter_mut().zip(b) {
                *z = -power((values[k] - t).abs()) * iw;
            }
            rest
        }
        let [p1, p2, p3, p4] = &self.int;
        let rest = run(p1, values, z, |d| Power::Int(1).of(d));
        let rest = run(p2, values, rest, |d| Power::Int(2).of(d));
        let rest = run(p3, values, rest, |d| Power::Int(3).of(d));
        let rest = run(p4, values, rest, |d| Power::Int(4).of(d));
        for (z, (k, b)) in rest.iter_mut().zip(&self.other) {
            *z = b.exponent(values[*k]);
        }
        let (zs, ws) = (z.chunks_exact(2), self.weights.chunks_exact(2));
        let (zr, wr) = (zs.remainder(), ws.remainder());
        let mut acc = F64x2::splat(0.0);
        for (z, w) in zs.zip(ws) {
            acc = acc + F64x2::new([w[0], w[1]]) * math::exp(F64x2::new([z[0], z[1]]));
        }
        let [a, b] = acc.to_array();
        let last: f64 = zr.iter().zip(wr).map(|(&z, &w)| w * math::exp(z)).sum();
        (a + b) + last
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

/// The scaled constraint value of each limit (in the order of the limits `fast` was prepared
/// from, [`fast_limits`]) for the term values `values`: `1 − |v − mid| / half` for a band,
/// `±(v − bound) / scale` for a one-sided limit, the divisions as products with the prepared
/// reciprocals. The one definition of the constraints, for the optimiser and the reports.
#[inline(always)]
fn scaled_constraints(fast: &[Vec<(usize, f64, f64)>; 3], values: &[f64], g: &mut [f64]) {
    let [bands, lower, upper] = fast;
    let (gb, rest) = g.split_at_mut(bands.len());
    let (gl, gu) = rest.split_at_mut(lower.len());
    for (gi, &(k, mid, inv)) in gb.iter_mut().zip(bands) {
        *gi = 1.0 - (values[k] - mid).abs() * inv;
    }
    for (gi, &(k, bound, inv)) in gl.iter_mut().zip(lower) {
        *gi = (values[k] - bound) * inv;
    }
    for (gi, &(k, bound, inv)) in gu.iter_mut().zip(upper) {
        *gi = (bound - values[k]) * inv;
    }
}

/// `(term, centre, 1 / scale)` of the bands, lower and upper limits among `limits`.
fn fast_limits(limits: &[Limit]) -> [Vec<(usize, f64, f64)>; 3] {
    let mut out: [Vec<(usize, f64, f64)>; 3] = Default::default();
    for l in limits {
        match *l {
            Limit::Band { term, mid, half } => out[0].push((term, mid, 1.0 / half)),
            Limit::Lower { term, bound, scale } => out[1].push((term, bound, 1.0 / scale)),
            Limit::Upper { term, bound, scale } => out[2].push((term, bound, 1.0 / scale)),
        }
    }
    out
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
            |_| self.evaluate_here(x, g),
        )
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
        let values: Vec<f64> = (0..flatness.len()).map(|k| 0.25 * k as f64 + 0.1).collect();
        let direct: f64 = bells
            .iter()
            .map(|(k, w, b)| w * bell(values[*k], b.target, 1.0 / b.inv_width, flatness[*k]))
            .sum();
        let grouped = Bells::new(bells).sum(&values);
        assert!((grouped - direct).abs() < 1e-15, "{grouped} vs {direct}");
        assert!(grouped > 0.1, "the bells are not all zero: {grouped}");
    }

    /// More bells than the stack buffer holds (the heap path), an odd number of them (one
    /// `exp` outside the pairs), and exponents beyond `exp`'s fast range: still the sum of
    /// `bell` term by term.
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
        let values: Vec<f64> = (0..n).map(|k| k as f64).collect();
        let direct: f64 = bells.iter().map(|(k, w, b)| w * b.at(values[*k])).sum();
        let grouped = Bells::new(bells).sum(&values);
        assert!(
            (grouped - direct).abs() <= 1e-15 * direct,
            "{grouped} vs {direct}"
        );
        assert!(direct > 1.0, "{direct}");
    }

    /// The prepared constraints, in the order of `limits`: bands first, then lower, then
    /// upper limits, each the scaled distance from its bound(s).
    #[test]
    fn fast_limits_are_the_limits() {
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
        limits.sort_by_key(Limit::kind);
        let values = [1.1, -2.5, 3.7];
        let fast = fast_limits(&limits);
        assert_eq!(fast.iter().map(Vec::len).sum::<usize>(), limits.len());
        let mut g = vec![0.0; limits.len()];
        scaled_constraints(&fast, &values, &mut g);
        // By hand: bands at terms 0 and 2, the lower limit of term 1, the upper of term 2.
        let want = [
            1.0 - (1.1f64 - 1.0).abs() / 0.25,
            1.0 - (3.7f64 - 2.0).abs() / 4.0,
            (-2.5 - -2.0) / 0.3,
            (3.0 - 3.7) / 0.5,
        ];
        for (gi, w) in g.iter().zip(want) {
            assert!((gi - w).abs() < 1e-14, "{gi} vs {w}");
        }
    }
}
