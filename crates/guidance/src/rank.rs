//! Which coordinates, and which groups of them moved together, change a term most per mm.

use crate::{Jacobian, Model};
use hardpoint_kinematics::Hardpoint;

/// A move of the design: one coordinate, or several moved together.
#[derive(Clone, Debug, PartialEq)]
pub struct Move {
    /// What moves: `LCA3.z` (one coordinate), `LCA1+LCA2.z` (both points by the same amount
    /// along z), `UCA3` (the whole point, along [`Move::direction`]).
    pub label: String,
    /// The move of each of the model's coordinates per mm of the move (a unit vector for one
    /// coordinate or a point; ones on both coordinates of a pair).
    pub direction: Vec<f64>,
    /// The term's change per mm of the move (the term's unit per mm).
    pub per_mm: f64,
}

/// The pairs of points that are moved together: both pivots of each arm, both tie-rod ends.
pub const PAIRS: [(Hardpoint, Hardpoint); 3] = [
    (Hardpoint::Lca1, Hardpoint::Lca2),
    (Hardpoint::Uca1, Hardpoint::Uca2),
    (Hardpoint::Tr1, Hardpoint::Tr2),
];

/// The arms' outer joints, moved as a whole point.
pub const OUTER_JOINTS: [Hardpoint; 3] = [Hardpoint::Lca3, Hardpoint::Uca3, Hardpoint::Tr2];

/// Every single coordinate of the model as a move of term `term`, largest `|per_mm|` first.
pub fn coordinates(model: &Model, jac: &Jacobian, term: usize) -> Vec<Move> {
    let n = model.coordinates().len();
    let mut moves: Vec<Move> = model
        .coordinates()
        .iter()
        .enumerate()
        .map(|(j, v)| {
            let mut direction = vec![0.0; n];
            direction[j] = 1.0;
            Move {
                label: v.label(),
                direction,
                per_mm: jac.d[term][j],
            }
        })
        .collect();
    sort(&mut moves);
    moves
}

/// The grouped moves of term `term`, largest `|per_mm|` first:
/// * each pair of [`PAIRS`] moved by the same amount along x, y or z, where the model has both
///   coordinates: `per_mm` is the sum of the two derivatives;
/// * each outer joint of [`OUTER_JOINTS`] moved along the direction of the term's steepest
///   increase within its coordinates the model has: `per_mm` is the length of the term's
///   gradient with respect to that point (at least `|per_mm|` of each of its coordinates).
pub fn groups(model: &Model, jac: &Jacobian, term: usize) -> Vec<Move> {
    let n = model.coordinates().len();
    let mut moves = Vec::new();
    for (a, b) in PAIRS {
        for axis in 0..3 {
            let (Some(i), Some(k)) = (
                model.coordinate_index(a, axis),
                model.coordinate_index(b, axis),
            ) else {
                continue;
            };
            let mut direction = vec![0.0; n];
            direction[i] = 1.0;
            direction[k] = 1.0;
            moves.push(Move {
                label: format!("{a}+{b}.{}", ["x", "y", "z"][axis]),
                direction,
                per_mm: jac.d[term][i] + jac.d[term][k],
            });
        }
    }
    for p in OUTER_JOINTS {
        let slots: Vec<usize> = (0..3)
            .filter_map(|axis| model.coordinate_index(p, axis))
            .collect();
        if slots.len() < 2 {
            continue;
        }
        let norm = slots
            .iter()
            .map(|&j| jac.d[term][j].powi(2))
            .sum::<f64>()
            .sqrt();
        let mut direction = vec![0.0; n];
        if norm > 0.0 {
            for &j in &slots {
                direction[j] = jac.d[term][j] / norm;
            }
        }
        moves.push(Move {
            label: p.to_string(),
            direction,
            per_mm: norm,
        });
    }
    sort(&mut moves);
    moves
}

fn sort(moves: &mut [Move]) {
    moves.sort_by(|a, b| b.per_mm.abs().total_cmp(&a.per_mm.abs()));
}
