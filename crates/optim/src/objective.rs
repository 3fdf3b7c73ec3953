//! The objective and constraints of a [`Problem`] (thesis eq. 164–169).

use crate::optimiser::LocalProblem;
use crate::problem::{Problem, Term};
use hardpoint_characteristics::{Characteristics, Context, PoseData};
use hardpoint_kinematics::{AxisSigns, Corner, Hardpoints, Mode, Side, Suspension};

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
    /// The scaled constraint value for the term's value `v`.
    #[inline]
    fn g(&self, values: &[f64]) -> f64 {
        match *self {
            Limit::Band { term, mid, half } => 1.0 - (values[term] - mid).abs() / half,
            Limit::Lower { term, bound, scale } => (values[term] - bound) / scale,
            Limit::Upper { term, bound, scale } => (bound - values[term]) / scale,
        }
    }

    /// The violation in the characteristic's unit for a scaled constraint value.
    #[inline]
    fn violation(&self, g: f64) -> f64 {
        let unit = match *self {
            Limit::Band { half, .. } => half,
            Limit::Lower { scale, .. } | Limit::Upper { scale, .. } => scale,
        };
        (-g * unit).max(0.0)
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
    signs: AxisSigns,
    side: Side,
    weights: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Distinct travels needed, and for each term the index of its travel.
    travels: Vec<f64>,
    term_travel: Vec<usize>,
    /// Fast path: the travels are exactly {−T, 0, +T} in roll mode.
    roll3: bool,
    limits: Vec<Limit>,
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
        Ok(SuspensionProblem {
            base: s.hardpoints,
            signs,
            side,
            weights: problem.weights(),
            lower: problem.lower(),
            upper: problem.upper(),
            travels,
            term_travel,
            roll3,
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

    /// The characteristics at each distinct travel of the problem.
    fn characteristics(&self, x: &[f64]) -> Result<Vec<Characteristics>, DesignError> {
        let hp = self.hardpoints(x).map(|p| self.signs.apply(p));
        let s = &self.problem.suspension;
        let corner =
            Corner::new(&hp, self.side, s.wheel.radius).map_err(|e| DesignError(e.to_string()))?;
        let ctx = Context::new(&corner, s.axle, &s.vehicle);
        let at = self.problem.travel_at;
        let solve = |t: f64| -> Result<PoseData, DesignError> {
            corner
                .solve_rack(t, 0.0, at)
                .map(|p| ctx.prepare(&p))
                .map_err(|e| DesignError(e.to_string()))
        };
        if self.roll3 {
            let t = self.problem.travel;
            let up = solve(t)?;
            let down = solve(-t)?;
            let r = ctx.prepare(&corner.reference_pose());
            return Ok(vec![
                ctx.characteristics(Mode::Roll, &down, &up),
                ctx.characteristics(Mode::Roll, &r, &r),
                ctx.characteristics(Mode::Roll, &up, &down),
            ]);
        }
        let mode = self.problem.mode;
        self.travels
            .iter()
            .map(|&t| {
                let this = solve(t)?;
                let other = match mode {
                    Mode::Roll => solve(-t)?,
                    Mode::Bump => this,
                };
                Ok(ctx.characteristics(mode, &this, &other))
            })
            .collect()
    }

    /// The value of each term, or why the design cannot be evaluated.
    pub fn values(&self, x: &[f64]) -> Result<Vec<f64>, DesignError> {
        let ch = self.characteristics(x)?;
        self.problem
            .terms
            .iter()
            .zip(&self.term_travel)
            .map(|(t, &i)| match ch[i].get(t.characteristic) {
                Some(v) if v.is_finite() => Ok(v),
                // A NaN value would make its bell term NaN and the objective 0, the best.
                Some(v) => Err(DesignError(format!(
                    "{} is {v} for this design (a degenerate geometry)",
                    t.label()
                ))),
                None => Err(DesignError(format!(
                    "{} is undefined for this design",
                    t.label()
                ))),
            })
            .collect()
    }

    /// The objective for term values (thesis eq. 164).
    pub fn objective_of(&self, values: &[f64]) -> f64 {
        let mut sum = 0.0;
        for ((t, &w), &v) in self.problem.terms.iter().zip(&self.weights).zip(values) {
            if w > 0.0
                && let Some(target) = t.target
            {
                sum += w * bell(v, target, t.width, t.flatness);
            }
        }
        (1.0 - sum).max(0.0)
    }

    /// Evaluates a design fully (for reports).
    pub fn evaluate_design(&self, x: &[f64]) -> Evaluation {
        match self.values(x) {
            Ok(values) => {
                let max_violation = self
                    .limits
                    .iter()
                    .map(|l| l.violation(l.g(&values)))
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

/// One bell-shaped objective term `exp(−|x − t|^k / m)`; integer flatness uses `powi`.
#[inline]
pub fn bell(x: f64, target: f64, width: f64, flatness: f64) -> f64 {
    let d = (x - target).abs();
    let p = if flatness.fract() == 0.0 && flatness <= 16.0 {
        d.powi(flatness as i32)
    } else {
        d.powf(flatness)
    };
    (-p / width).exp()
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

    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        match self.values(x) {
            Ok(values) => {
                g[0] = 1.0;
                for (gi, l) in g[1..].iter_mut().zip(&self.limits) {
                    *gi = l.g(&values);
                }
                self.objective_of(&values)
            }
            Err(_) => {
                g[0] = -1.0;
                g[1..].fill(INFEASIBLE_CONSTRAINT);
                INFEASIBLE_OBJECTIVE
            }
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
