//! The least-change fix: the smallest move of the free coordinates that brings every limit of
//! a problem into range.
//!
//! The fix solves `min ‖W d‖₂ subject to lower ≤ x₀ + d ≤ upper and min_i ≤ f_i(x₀ + d) ≤ max_i`
//! (`W` the diagonal of the weights, `f_i` the terms, `x₀` the start) by sequential quadratic
//! programming: at the current move `d_k` the terms are linearised with their [`jacobian`](crate::jacobian())
//! (`f(x₀ + d) ≈ f(x₀ + d_k) + J (d − d_k)`), and the quadratic program
//!
//! `min ½‖W d‖² + ρ Σ_i s_i / m_i` subject to the bounds, `s ≥ 0` and
//! `min_i − s_i ≤ f_i + J_i (d − d_k) ≤ max_i + s_i`
//!
//! is solved with Clarabel (an interior-point solver; Goulart & Chen 2024). The elastic
//! slacks `s` (scaled by each term's width `m_i`, weighted by [`PENALTY`], an exact penalty) keep the
//! program feasible where the linearised limits cannot all be met: then the step reduces the
//! total scaled violation as far as a move can. Each step is checked by the exact evaluation
//! and halved (up to [`HALVINGS`] times) while it does not reduce the largest violation — or,
//! once every limit is met, while it breaks a limit or lengthens the move.
//! A single-coordinate or paired fix is the same program with the move restricted to one
//! direction ([`fix_along`]).

use crate::jacobian::derivatives;
use crate::rank::PAIRS;
use crate::{GuidanceError, Model};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};
use hardpoint_optim::FEASIBILITY_TOL;

/// Weight of the scaled violations against the squared move (mm²) in each program.
pub const PENALTY: f64 = 1e6;

/// How many times a step may be halved before the fix stops.
pub const HALVINGS: usize = 10;

/// Settings of a fix.
#[derive(Clone, Debug, PartialEq)]
pub struct FixSettings {
    /// Weight `w_j > 0` of each coordinate of the model in the norm `‖W d‖` (empty: all 1).
    pub weights: Vec<f64>,
    /// Most quadratic programs solved.
    pub max_steps: usize,
}

impl Default for FixSettings {
    fn default() -> Self {
        FixSettings {
            weights: Vec::new(),
            max_steps: 30,
        }
    }
}

/// How a fix ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FixStatus {
    /// The start meets every limit: no move.
    AlreadyFeasible,
    /// The design meets every limit (within [`FEASIBILITY_TOL`]).
    Fixed,
    /// No move found meets every limit: the design is the least-violating one the steps
    /// reached.
    LeastViolating,
}

/// The result of a fix.
#[derive(Clone, Debug, PartialEq)]
pub struct Fix {
    /// The fixed design (the model's coordinates, mm, file frame).
    pub x: Vec<f64>,
    /// The move `x − start` (mm).
    pub moved: Vec<f64>,
    /// Its weighted norm `‖W (x − start)‖₂` (mm).
    pub norm: f64,
    /// Largest limit violation of the start (each term's unit).
    pub violation_before: f64,
    /// Largest limit violation of the fixed design.
    pub violation: f64,
    /// How it ended.
    pub status: FixStatus,
    /// Quadratic programs solved.
    pub steps: usize,
}

/// The least-change fix of `start` (a design of `model`, whose problem gives the limits and
/// bounds) over all of the model's coordinates. A start that meets every limit is returned
/// as it is ([`FixStatus::AlreadyFeasible`]) even outside the bounds; otherwise each step
/// keeps the bounds (and moves a start outside them inside).
pub fn fix(model: &Model, start: &[f64], settings: &FixSettings) -> Result<Fix, GuidanceError> {
    let n = model.coordinates().len();
    let basis: Vec<Vec<f64>> = (0..n)
        .map(|j| {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            e
        })
        .collect();
    let labels: Vec<String> = model.coordinates().iter().map(|v| v.label()).collect();
    fix_along(model, start, &basis, &labels, settings)
}

/// The least-change fix of `start` with the move restricted to combinations `d = Σ_k u_k b_k`
/// of the `basis` vectors (each over the model's coordinates, mm per unit; `labels` name them
/// in errors).
pub fn fix_along(
    model: &Model,
    start: &[f64],
    basis: &[Vec<f64>],
    labels: &[String],
    settings: &FixSettings,
) -> Result<Fix, GuidanceError> {
    let n = model.coordinates().len();
    let weights = if settings.weights.is_empty() {
        vec![1.0; n]
    } else {
        settings.weights.clone()
    };
    if weights.len() != n || weights.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
        return Err(GuidanceError::setting(
            "weights",
            format!("{n} positive finite weights expected"),
        ));
    }
    if start.len() != n || start.iter().any(|v| !v.is_finite()) {
        return Err(GuidanceError::setting(
            "design",
            format!("{n} finite coordinates expected"),
        ));
    }
    if basis.iter().any(|b| b.len() != n) || labels.len() != basis.len() {
        return Err(GuidanceError::setting(
            "directions",
            format!("each direction needs {n} entries and a label"),
        ));
    }
    let violation = |x: &[f64]| model.evaluator().evaluate_design(x).max_violation;
    let before = violation(start);
    if !before.is_finite() {
        return Err(GuidanceError::Design(
            model
                .evaluator()
                .evaluate_design(start)
                .failure
                .unwrap_or_else(|| "the start does not evaluate".into()),
        ));
    }
    let norm = |d: &[f64]| {
        d.iter()
            .zip(&weights)
            .map(|(a, w)| (a * w).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let place = |u: &[f64]| -> Vec<f64> {
        let mut x = start.to_vec();
        for (b, &uk) in basis.iter().zip(u) {
            for (xj, bj) in x.iter_mut().zip(b) {
                *xj += uk * bj;
            }
        }
        x
    };
    let done = |x: Vec<f64>, v: f64, steps: usize, status: FixStatus| {
        let moved: Vec<f64> = x.iter().zip(start).map(|(a, b)| a - b).collect();
        Fix {
            norm: norm(&moved),
            moved,
            x,
            violation_before: before,
            violation: v,
            status,
            steps,
        }
    };
    if before <= FEASIBILITY_TOL {
        return Ok(done(start.to_vec(), before, 0, FixStatus::AlreadyFeasible));
    }
    let program = Program::new(model, start, basis, &weights);
    let mut u = vec![0.0; basis.len()];
    let mut x = start.to_vec();
    let mut v = before;
    let mut steps = 0;
    while steps < settings.max_steps {
        steps += 1;
        let values = model.values(&x)?;
        let columns = derivatives(model, &x, basis, &|k| labels[k].clone())?;
        let target = program.solve(&values, &columns, &u, steps)?;
        let delta: Vec<f64> = target.iter().zip(&u).map(|(a, b)| a - b).collect();
        let mut alpha = 1.0;
        let mut accepted = None;
        for _ in 0..=HALVINGS {
            let trial: Vec<f64> = u.iter().zip(&delta).map(|(a, d)| a + alpha * d).collect();
            let xt = place(&trial);
            let vt = violation(&xt);
            let moved =
                |y: &[f64]| -> Vec<f64> { y.iter().zip(start).map(|(a, b)| a - b).collect() };
            let better = if v > FEASIBILITY_TOL {
                vt < v
            } else {
                vt <= FEASIBILITY_TOL && norm(&moved(&xt)) <= norm(&moved(&x))
            };
            if better {
                accepted = Some((trial, xt, vt));
                break;
            }
            alpha *= 0.5;
        }
        let Some((trial, xt, vt)) = accepted else {
            break;
        };
        let change = trial
            .iter()
            .zip(&u)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        (u, x, v) = (trial, xt, vt);
        if change < 1e-9 {
            break;
        }
    }
    let status = if v <= FEASIBILITY_TOL {
        FixStatus::Fixed
    } else {
        FixStatus::LeastViolating
    };
    Ok(done(x, v, steps, status))
}

/// A single coordinate or a pair moved together that fixes the design on its own.
#[derive(Clone, Debug, PartialEq)]
pub struct Alone {
    /// What moves (`LCA3.z`, `TR1+TR2.z`).
    pub label: String,
    /// The fix along that move alone.
    pub fix: Fix,
}

/// Every single coordinate, and every pair of [`PAIRS`] moved together along one axis, that
/// brings every limit into range on its own, the smallest weighted move first.
pub fn alone(
    model: &Model,
    start: &[f64],
    settings: &FixSettings,
) -> Result<Vec<Alone>, GuidanceError> {
    let n = model.coordinates().len();
    let mut moves: Vec<(String, Vec<f64>)> = model
        .coordinates()
        .iter()
        .enumerate()
        .map(|(j, c)| {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            (c.label(), e)
        })
        .collect();
    for (a, b) in PAIRS {
        for axis in 0..3 {
            if let (Some(i), Some(k)) = (
                model.coordinate_index(a, axis),
                model.coordinate_index(b, axis),
            ) {
                let mut e = vec![0.0; n];
                e[i] = 1.0;
                e[k] = 1.0;
                moves.push((format!("{a}+{b}.{}", ["x", "y", "z"][axis]), e));
            }
        }
    }
    let mut out = Vec::new();
    for (label, e) in moves {
        // A move whose designs do not evaluate simply does not fix the design.
        if let Ok(f) = fix_along(model, start, &[e], std::slice::from_ref(&label), settings)
            && f.status == FixStatus::Fixed
        {
            out.push(Alone { label, fix: f });
        }
    }
    out.sort_by(|a, b| a.fix.norm.total_cmp(&b.fix.norm));
    Ok(out)
}

/// The parts of the quadratic program that do not change from step to step.
struct Program {
    /// `P = Bᵀ W² B` (upper triangle), the bound rows `A u ≤ b` and the limits.
    p: CscMatrix<f64>,
    bound_rows: Vec<(Vec<f64>, f64)>,
    /// `(term, min, max, scale)` of each term with a limit.
    limits: Vec<(usize, Option<f64>, Option<f64>, f64)>,
    dim: usize,
}

impl Program {
    fn new(model: &Model, start: &[f64], basis: &[Vec<f64>], weights: &[f64]) -> Self {
        let k = basis.len();
        let mut limits = Vec::new();
        for (i, t) in model.terms().iter().enumerate() {
            if t.min.is_some() || t.max.is_some() {
                limits.push((i, t.min, t.max, t.width.clamp(1e-9, 1.0)));
            }
        }
        let dim = k + limits.len();
        let mut p = vec![vec![0.0; dim]; dim];
        for a in 0..k {
            for b in a..k {
                p[a][b] = (0..start.len())
                    .map(|j| basis[a][j] * weights[j].powi(2) * basis[b][j])
                    .sum();
            }
        }
        let mut bound_rows = Vec::new();
        for (j, var) in model.coordinates().iter().enumerate() {
            let row: Vec<f64> = basis.iter().map(|b| b[j]).collect();
            if row.iter().all(|&r| r == 0.0) {
                continue;
            }
            if var.upper.is_finite() {
                bound_rows.push((row.clone(), var.upper - start[j]));
            }
            if var.lower.is_finite() {
                bound_rows.push((row.iter().map(|r| -r).collect(), start[j] - var.lower));
            }
        }
        Program {
            p: CscMatrix::from(&p),
            bound_rows,
            limits,
            dim,
        }
    }

    /// The program's move `u` at the current move `u_k` with the terms' `values` and their
    /// derivatives along each basis vector (`columns[k][i]`).
    fn solve(
        &self,
        values: &[f64],
        columns: &[Vec<f64>],
        uk: &[f64],
        step: usize,
    ) -> Result<Vec<f64>, GuidanceError> {
        let k = columns.len();
        let mut q = vec![0.0; self.dim];
        let mut a: Vec<Vec<f64>> = Vec::new();
        let mut b = Vec::new();
        for (row, rhs) in &self.bound_rows {
            let mut r = row.clone();
            r.resize(self.dim, 0.0);
            a.push(r);
            b.push(*rhs);
        }
        for (s, &(i, lo, hi, scale)) in self.limits.iter().enumerate() {
            q[k + s] = PENALTY / scale;
            let grad: Vec<f64> = columns.iter().map(|c| c[i]).collect();
            let at_uk: f64 = grad.iter().zip(uk).map(|(g, u)| g * u).sum();
            // f + g·(u − u_k) ≥ lo − s  ⇔  −g·u − s ≤ f − g·u_k − lo
            if let Some(lo) = lo {
                let mut r: Vec<f64> = grad.iter().map(|g| -g).collect();
                r.resize(self.dim, 0.0);
                r[k + s] = -1.0;
                a.push(r);
                b.push(values[i] - at_uk - lo);
            }
            // f + g·(u − u_k) ≤ hi + s  ⇔  g·u − s ≤ hi − f + g·u_k
            if let Some(hi) = hi {
                let mut r = grad.clone();
                r.resize(self.dim, 0.0);
                r[k + s] = -1.0;
                a.push(r);
                b.push(hi - values[i] + at_uk);
            }
            let mut r = vec![0.0; self.dim];
            r[k + s] = -1.0;
            a.push(r);
            b.push(0.0);
        }
        let rows = a.len();
        let a = CscMatrix::from(&a);
        let settings = DefaultSettings {
            verbose: false,
            ..DefaultSettings::default()
        };
        let fail = |message: String| GuidanceError::Solver { step, message };
        let mut solver =
            DefaultSolver::new(&self.p, &q, &a, &b, &[NonnegativeConeT(rows)], settings)
                .map_err(|e| fail(format!("{e:?}")))?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                Ok(solver.solution.x[..k].to_vec())
            }
            other => Err(fail(format!("{other:?}"))),
        }
    }
}
