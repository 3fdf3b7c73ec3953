//! A problem's terms scored from their values: the weighted bells of the objective (thesis
//! eq. 164–165) and the constraints of the limits (eq. 166–169), for the corner's problems
//! ([`SuspensionProblem`](crate::SuspensionProblem)) and the car's
//! ([`CarProblem`](crate::CarProblem)) alike.
//!
//! Values are kept in *slot* order: the terms with a two-sided limit (a band) first, then the
//! others, each in term order, padded with zeros to whole blocks of four; the bands'
//! constraints then read their values four at a time.

use super::bells::{Bell, Bells};
use super::constraints::{Constraints, Limit};
use super::padded;
use hardpoint_simd::Isa;

/// What scores a term: its bell (target, width, flatness; a term without a target or with
/// weight 0 has none) and its limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Score {
    pub target: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub width: f64,
    pub flatness: f64,
}

/// The terms' bells and limits prepared for evaluation.
#[derive(Clone, Debug)]
pub(crate) struct Scoring {
    /// The constraints in the order of the constraint vector: the bands, then the lower and
    /// the upper limits (each in term order).
    pub(super) limits: Vec<Limit>,
    /// The term whose value each slot holds.
    pub(super) slot_term: Vec<usize>,
    /// The weighted bell of every slot.
    bells: Bells,
    /// `limits` prepared for slot values.
    constraints: Constraints,
}

/// Scales below this would overflow the scaled constraints of an ordinary value to infinity
/// (a file may give any width > 0 and limits any distance apart).
const MIN_SCALE: f64 = 1e-9;

impl Scoring {
    /// The scoring of terms `scores` with weights `weights` (same length).
    pub(crate) fn new(scores: &[Score], weights: &[f64]) -> Scoring {
        let mut limits = Vec::new();
        for (term, t) in scores.iter().enumerate() {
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
        // Bands first, then lower, then upper limits: one loop of one kind each.
        limits.sort_by_key(Limit::kind);
        let mut slot_term: Vec<usize> = limits
            .iter()
            .filter(|l| l.kind() == 0)
            .map(Limit::term)
            .collect();
        let banded = slot_term.clone();
        slot_term.extend((0..scores.len()).filter(|k| !banded.contains(k)));
        let mut term_slot = vec![0; slot_term.len()];
        for (s, &k) in slot_term.iter().enumerate() {
            term_slot[k] = s;
        }
        let bells = Bells::new(
            slot_term.len(),
            weights
                .iter()
                .zip(scores)
                .enumerate()
                .filter_map(|(k, (&w, t))| {
                    t.target
                        .filter(|_| w > 0.0)
                        .map(|target| (term_slot[k], w, Bell::new(target, t.width, t.flatness)))
                })
                .collect(),
        );
        Scoring {
            constraints: Constraints::new(&limits, &term_slot),
            bells,
            limits,
            slot_term,
        }
    }

    /// Number of constraints (one per band, lower and upper limit).
    pub(crate) fn n_limits(&self) -> usize {
        self.limits.len()
    }

    /// Term values (in term order) in slot order, padded with zeros to whole blocks of four.
    pub(crate) fn to_slots(&self, values: &[f64]) -> Vec<f64> {
        let mut slots = vec![0.0; padded(values.len())];
        for (s, &k) in slots.iter_mut().zip(&self.slot_term) {
            *s = values[k];
        }
        slots
    }

    /// The objective `1 − Σ wᵢ bellᵢ` (clamped at 0) and the constraints (into `g`, one per
    /// limit) of the padded slot values `slots`, in the instruction set `isa`.
    #[inline(always)]
    pub(crate) fn score(&self, slots: &[f64], g: &mut [f64], isa: Isa) -> f64 {
        self.constraints.write(slots, g, isa);
        self.objective(slots, isa)
    }

    /// The objective of the padded slot values `slots`.
    #[inline(always)]
    pub(crate) fn objective(&self, slots: &[f64], isa: Isa) -> f64 {
        (1.0 - self.bells.sum(slots, isa)).max(0.0)
    }

    /// The largest limit violation in the characteristics' units of the constraint values `g`.
    pub(crate) fn max_violation(&self, g: &[f64]) -> f64 {
        g.iter()
            .zip(&self.limits)
            .map(|(gi, l)| l.violation(*gi))
            .fold(0.0, f64::max)
    }

    /// The limits the term values `values` (term order) miss: `(term, value, violated bound)`.
    pub(crate) fn missed(&self, values: &[f64]) -> Vec<(usize, f64, f64)> {
        self.limits
            .iter()
            .filter_map(|l| {
                let v = values[l.term()];
                l.violated_bound(v).map(|b| (l.term(), v, b))
            })
            .collect()
    }
}
