//! "What moves this?" for the selected term: the free coordinates and the grouped moves that
//! change it most per mm at the problem's start design ([`hardpoint_guidance::jacobian()`]
//! ranked by [`rank`]), and the single coordinates or pairs that bring it alone into its limits
//! — or, when it meets them, to its target — within the bounds ([`fix::alone`] on a problem of
//! that term only). Computed on a background [`Worker`] whenever the term or the design
//! changes.

use super::term_name;
use crate::jobs::Worker;
use eframe::egui;
use hardpoint_guidance::fix::{self, FixSettings};
use hardpoint_guidance::{Model, jacobian, rank};
use hardpoint_optim::{FEASIBILITY_TOL, Problem};
use std::time::Duration;

/// What a single move aims at.
#[derive(Clone, Debug, PartialEq)]
pub enum Goal {
    /// The term misses its limits: into `[min, max]`.
    IntoLimits {
        /// Lower limit, if any.
        min: Option<f64>,
        /// Upper limit, if any.
        max: Option<f64>,
    },
    /// The term meets its limits (or has none): to its target.
    ToTarget(f64),
    /// The term meets its limits and has no target: nothing to bring it to.
    Met,
}

/// A single coordinate or a pair that brings the term to its goal alone.
#[derive(Clone, Debug, PartialEq)]
pub struct SingleMove {
    /// What moves (`UCA3.z`, `TR1+TR2.z`).
    pub label: String,
    /// The move of each coordinate it changes (label, mm).
    pub moves: Vec<(String, f64)>,
    /// The term's value after the move (what moves one term), or `None` (a fix of every
    /// limit).
    pub value_after: Option<f64>,
}

/// What moves one term, at one design.
#[derive(Clone, Debug, PartialEq)]
pub struct TermSensitivity {
    /// The term's name (`mechanical trail reference`, [`term_name`]).
    pub label: String,
    /// Its unit (`deg`).
    pub unit: &'static str,
    /// Its value at the design.
    pub value: f64,
    /// Every free coordinate, largest effect first ([`rank::coordinates`]).
    pub coordinates: Vec<rank::Move>,
    /// The grouped moves, largest effect first ([`rank::groups`]).
    pub groups: Vec<rank::Move>,
    /// What the single moves aim at.
    pub goal: Goal,
    /// The single moves that reach the goal alone, the smallest first ([`fix::alone`]).
    pub single: Vec<SingleMove>,
}

/// The problem of term `k` of `p` alone (no packaging limits), with `p`'s design, free
/// coordinates and bounds: the key of the computation.
pub fn term_problem(p: &Problem, k: usize) -> Option<Problem> {
    let term = p.terms.get(k)?.clone();
    Some(Problem {
        terms: vec![term],
        packaging: None,
        warnings: Vec::new(),
        ..p.clone()
    })
}

/// The sensitivity of the only term of `problem` (see [`term_problem`]) at its start design.
pub fn term_sensitivity(problem: &Problem) -> Result<TermSensitivity, String> {
    let term = problem.terms.first().ok_or("the problem has no term")?;
    let model = Model::of_problem(problem).map_err(|e| e.to_string())?;
    let x = model.design();
    let j = jacobian(&model, &x).map_err(|e| e.to_string())?;
    let violated = model.evaluator().evaluate_design(&x).max_violation > FEASIBILITY_TOL;
    let (goal, aim) = match term.target {
        _ if violated => (
            Goal::IntoLimits {
                min: term.min,
                max: term.max,
            },
            model.clone(),
        ),
        Some(target) => {
            // The term's target as both of its limits: the fix brings it there.
            let mut at_target = problem.clone();
            at_target.terms[0].min = Some(target);
            at_target.terms[0].max = Some(target);
            let m = Model::of_problem(&at_target).map_err(|e| e.to_string())?;
            (Goal::ToTarget(target), m)
        }
        None => (Goal::Met, model.clone()),
    };
    let single = if goal == Goal::Met {
        Vec::new()
    } else {
        fix::alone(&aim, &x, &FixSettings::default())
            .map_err(|e| e.to_string())?
            .into_iter()
            .map(|a| {
                let value_after = model.values(&a.fix.x).map_err(|e| e.to_string())?[0];
                Ok(SingleMove {
                    label: a.label,
                    moves: nonzero_moves(&model, &a.fix.moved),
                    value_after: Some(value_after),
                })
            })
            .collect::<Result<_, String>>()?
    };
    Ok(TermSensitivity {
        label: term_name(term, problem.suspension.axle),
        unit: term.characteristic.unit(),
        value: j.values[0],
        coordinates: rank::coordinates(&model, &j, 0),
        groups: rank::groups(&model, &j, 0),
        goal,
        single,
    })
}

/// The coordinates a move changes, with their moves (mm).
pub fn nonzero_moves(model: &Model, moved: &[f64]) -> Vec<(String, f64)> {
    model
        .coordinates()
        .iter()
        .zip(moved)
        .filter(|(_, d)| d.abs() > 1e-9)
        .map(|(v, &d)| (v.label(), d))
        .collect()
}

/// The background computation of [`term_sensitivity`], newest request first.
#[derive(Default)]
pub struct Sensitivity {
    worker: Worker<Problem, Result<TermSensitivity, String>>,
}

impl Sensitivity {
    /// Asks for the sensitivity of term `k` of `p` (nothing if it is there or on its way).
    pub(crate) fn request(&mut self, ctx: &egui::Context, p: &Problem, k: usize) {
        if let Some(key) = term_problem(p, k) {
            let problem = key.clone();
            self.worker
                .request(key, ctx, move |_| term_sensitivity(&problem));
        }
    }

    /// The result for term `k` of `p`, once computed.
    pub fn result(&self, p: &Problem, k: usize) -> Option<&Result<TermSensitivity, String>> {
        self.worker.result_for(&term_problem(p, k)?)
    }

    /// Whether a computation is running or waiting.
    pub fn is_busy(&self) -> bool {
        self.worker.is_busy()
    }

    /// Collects a finished computation. Call once a frame.
    pub(crate) fn poll(&mut self, ctx: &egui::Context) {
        self.worker.poll(ctx);
        if self.worker.is_busy() {
            ctx.request_repaint_after(Duration::from_millis(100));
        }
    }
}
