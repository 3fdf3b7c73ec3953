//! What the guidance differentiates and samples: characteristics at positions as functions of
//! hardpoint coordinates.

use crate::GuidanceError;
use hardpoint_characteristics::{Analyser, Characteristic, DesignBatch, RideCharacteristic};
use hardpoint_kinematics::{AxisSigns, Hardpoint, Hardpoints, Mode, Suspension};
use hardpoint_optim::{PositionSpec, Problem, SuspensionProblem, Term, TermKey, Variable};
use std::path::PathBuf;

/// Characteristics at positions (the terms of a [`Problem`]) as a function of some hardpoint
/// coordinates (its [`Variable`]s), evaluated exactly by [`SuspensionProblem::values`].
///
/// Coordinates are in millimetres in the suspension file's frame; each term's value is in its
/// characteristic's unit ([`TermKey::unit`]). A design is the vector of the coordinates'
/// values, in the order of [`Model::coordinates`]; every other coordinate keeps the
/// suspension's value.
///
/// ```
/// use hardpoint_guidance::Model;
/// use hardpoint_kinematics::Suspension;
/// let susp = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let model = Model::of_suspension(&susp)?;
/// assert_eq!(model.coordinates().len(), 30);
/// let values = model.values(&model.design())?;
/// assert_eq!(values.len(), model.terms().len());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Model {
    evaluator: SuspensionProblem,
    /// Where every term is a corner characteristic at down, reference or up in roll: the
    /// batched evaluation of [`Model::values_many`].
    batch: Option<Batch>,
}

/// The batched evaluation of a model: [`DesignBatch::roll3`] on corner-frame hardpoints.
#[derive(Clone, Debug)]
struct Batch {
    designs: DesignBatch,
    signs: AxisSigns,
    /// For each term, its position (0 down, 1 reference, 2 up) and characteristic.
    slots: Vec<(usize, Characteristic)>,
}

impl Batch {
    fn new(problem: &Problem) -> Result<Option<Self>, GuidanceError> {
        if problem.mode != Mode::Roll {
            return Ok(None);
        }
        let mut slots = Vec::new();
        for t in &problem.terms {
            let (TermKey::Characteristic(c), Some(i)) = (
                t.characteristic,
                match t.position {
                    PositionSpec::Down => Some(0),
                    PositionSpec::Reference => Some(1),
                    PositionSpec::Up => Some(2),
                    PositionSpec::Travel(_) => None,
                },
            ) else {
                return Ok(None);
            };
            slots.push((i, c));
        }
        let s = &problem.suspension;
        Ok(Some(Batch {
            designs: DesignBatch::new(s.side()?, s.wheel.radius, s.axle, &s.vehicle),
            signs: s.signs()?,
            slots,
        }))
    }
}

impl Model {
    /// The problem's terms as functions of its free coordinates.
    pub fn of_problem(problem: &Problem) -> Result<Self, GuidanceError> {
        Ok(Model {
            evaluator: SuspensionProblem::new(problem)?,
            batch: Batch::new(problem)?,
        })
    }

    /// The problem's terms as functions of all 30 hardpoint coordinates (what manufacturing
    /// moves), with the problem's bounds on its free coordinates and none on the others.
    pub fn of_problem_all_coordinates(problem: &Problem) -> Result<Self, GuidanceError> {
        let variables = all_coordinates()
            .into_iter()
            .map(|v| {
                problem
                    .variables
                    .iter()
                    .find(|p| p.hardpoint == v.hardpoint && p.axis == v.axis)
                    .copied()
                    .unwrap_or(v)
            })
            .collect();
        Model::of_problem(&Problem {
            variables,
            ..problem.clone()
        })
    }

    /// Every characteristic of the suspension's corner (and its ride characteristics, with an
    /// `[actuation]` or `[anti_roll_bar]`) that is defined at its down, reference and up
    /// positions (its `[analysis]` travel, mode and travel measure), as functions of all 30
    /// hardpoint coordinates, unbounded. The terms have no limits, no target and width 1.
    pub fn of_suspension(susp: &Suspension) -> Result<Self, GuidanceError> {
        let analyser = Analyser::new(susp)?;
        let a = &susp.analysis;
        let mut terms = Vec::new();
        for position in [
            PositionSpec::Down,
            PositionSpec::Reference,
            PositionSpec::Up,
        ] {
            let p = analyser
                .position(position.travel(a.travel), 0.0, a.mode, a.travel_at)
                .map_err(|e| GuidanceError::Design(e.to_string()))?;
            let mut keys: Vec<TermKey> = Characteristic::ALL
                .into_iter()
                .filter(|&c| p.characteristics.get(c).is_some_and(f64::is_finite))
                .map(TermKey::Characteristic)
                .collect();
            if let Some(Ok(ride)) = analyser.ride(&p) {
                keys.extend(
                    RideCharacteristic::ALL
                        .into_iter()
                        .filter(|&r| ride.ride.get(r).is_some_and(f64::is_finite))
                        .map(TermKey::Ride),
                );
            }
            terms.extend(keys.into_iter().map(|characteristic| Term {
                characteristic,
                position,
                target: None,
                min: None,
                max: None,
                significance: 0.0,
                width: 1.0,
                flatness: 1.0,
            }));
        }
        let problem = Problem {
            name: susp.name.clone().unwrap_or_else(|| "suspension".into()),
            suspension_path: PathBuf::new(),
            suspension: susp.clone(),
            travel: a.travel,
            mode: a.mode,
            travel_at: a.travel_at,
            variables: all_coordinates(),
            terms,
            packaging: None,
            warnings: Vec::new(),
        };
        Model::of_problem(&problem)
    }

    /// The same model with only the terms `keep` accepts (in their order); an error if none is
    /// left.
    pub fn retain(&self, keep: impl Fn(&Term) -> bool) -> Result<Self, GuidanceError> {
        let problem = self.problem();
        let terms: Vec<Term> = problem.terms.iter().filter(|t| keep(t)).cloned().collect();
        if terms.is_empty() {
            return Err(GuidanceError::setting(
                "characteristic",
                "no characteristic at the requested positions",
            ));
        }
        Model::of_problem(&Problem {
            terms,
            ..problem.clone()
        })
    }

    /// The problem this model evaluates.
    pub fn problem(&self) -> &Problem {
        self.evaluator.problem()
    }

    /// The exact evaluator.
    pub fn evaluator(&self) -> &SuspensionProblem {
        &self.evaluator
    }

    /// The coordinates a design sets, in order.
    pub fn coordinates(&self) -> &[Variable] {
        &self.problem().variables
    }

    /// The terms: characteristics at positions, in order.
    pub fn terms(&self) -> &[Term] {
        &self.problem().terms
    }

    /// The suspension's own design: its values of the coordinates (not clamped into bounds).
    pub fn design(&self) -> Vec<f64> {
        let hp = &self.problem().suspension.hardpoints;
        self.coordinates()
            .iter()
            .map(|v| hp[v.hardpoint][v.axis])
            .collect()
    }

    /// Each term's value at design `x`, in its characteristic's unit.
    pub fn values(&self, x: &[f64]) -> Result<Vec<f64>, GuidanceError> {
        if x.len() != self.coordinates().len() || x.iter().any(|v| !v.is_finite()) {
            return Err(GuidanceError::setting(
                "design",
                format!(
                    "{} finite coordinates expected, got {:?}",
                    self.coordinates().len(),
                    x
                ),
            ));
        }
        self.evaluator
            .values(x)
            .map_err(|e| GuidanceError::Design(e.0))
    }

    /// [`Model::values`] of many designs (`xs`: one design after the other) into `out` (the
    /// terms of one design after the other), NaN for every term of a design that does not
    /// evaluate. Where every term is a corner characteristic at the down, reference or up
    /// position in roll, four designs at a time by [`DesignBatch::roll3`] (the same values,
    /// bit for bit, as one at a time).
    pub fn values_many(&self, xs: &[f64], out: &mut [f64]) {
        let (n, m) = (self.coordinates().len(), self.terms().len());
        if n == 0 || m == 0 {
            return;
        }
        let designs = xs.chunks_exact(n).zip(out.chunks_exact_mut(m));
        let Some(batch) = &self.batch else {
            for (x, o) in designs {
                match self.values(x) {
                    Ok(v) => o.copy_from_slice(&v),
                    Err(_) => o.fill(f64::NAN),
                }
            }
            return;
        };
        let p = self.problem();
        let hp: Vec<Hardpoints> = xs
            .chunks_exact(n)
            .map(|x| self.evaluator.hardpoints(x).map(|q| batch.signs.apply(q)))
            .collect();
        let results = batch.designs.roll3_all(&hp, p.travel, p.travel_at);
        for (r, (_, o)) in results.into_iter().zip(designs) {
            match r {
                Ok(ch) => {
                    for (v, &(i, c)) in o.iter_mut().zip(&batch.slots) {
                        *v = ch[i].get(c).filter(|v| v.is_finite()).unwrap_or(f64::NAN);
                    }
                    // A term undefined in one design is undefined for the design.
                    if o.iter().any(|v| v.is_nan()) {
                        o.fill(f64::NAN);
                    }
                }
                Err(_) => o.fill(f64::NAN),
            }
        }
    }

    /// The index of coordinate `axis` (0 = x, 1 = y, 2 = z) of `hardpoint`, if it is one of
    /// the model's.
    pub fn coordinate_index(&self, hardpoint: Hardpoint, axis: usize) -> Option<usize> {
        self.coordinates()
            .iter()
            .position(|v| v.hardpoint == hardpoint && v.axis == axis)
    }
}

/// The 30 coordinates of the ten hardpoints (point, then x, y, z), unbounded.
fn all_coordinates() -> Vec<Variable> {
    Hardpoint::ALL
        .into_iter()
        .flat_map(|hardpoint| {
            (0..3).map(move |axis| Variable {
                hardpoint,
                axis,
                lower: f64::NEG_INFINITY,
                upper: f64::INFINITY,
            })
        })
        .collect()
}
