//! Sensitivities: the derivative of every term with respect to every coordinate.
//!
//! Computed by **Richardson-extrapolated central differences on the exact solver**: with
//! `D(h) = (f(x + h e) − f(x − h e)) / 2h`, the derivative is
//! `(4 D(h/2) − D(h)) / 3`, whose truncation error is `O(h⁴)` (the `h²` terms of the two
//! central differences cancel; Richardson 1911, see e.g. Press et al., *Numerical Recipes*,
//! §5.7). With [`STEP`] = 0.01 mm and the corner's lengths of tens of millimetres or more the
//! truncation error is below 1e-9 of the derivative, and the solver's rounding (each pose is a
//! closed form or a root find converged to rounding) contributes less than 1e-10.

use crate::{GuidanceError, Model};

/// The larger step `h` of the extrapolation (mm); the smaller is `h/2`.
pub const STEP: f64 = 0.01;

/// The derivatives of a model's terms at one design.
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    /// Each term's value at the design (its characteristic's unit).
    pub values: Vec<f64>,
    /// `d[i][j]`: derivative of term `i` with respect to coordinate `j`, in the term's unit
    /// per millimetre of the coordinate (suspension file's frame, positive when moving the
    /// coordinate in its positive direction increases the term).
    pub d: Vec<Vec<f64>>,
}

impl Jacobian {
    /// The derivatives of term `i` along a move of the coordinates by `direction` (mm per unit
    /// of the move): `Σ_j d[i][j] direction[j]`.
    pub fn along(&self, i: usize, direction: &[f64]) -> f64 {
        self.d[i].iter().zip(direction).map(|(a, b)| a * b).sum()
    }
}

/// The Jacobian of every term of `model` at design `x` with respect to each coordinate.
///
/// ```
/// use hardpoint_guidance::{Model, jacobian};
/// use hardpoint_optim::Problem;
/// let model = Model::of_problem(&Problem::load("../../examples/vulpes-r/wide.toml")?)?;
/// let j = jacobian(&model, &model.design())?;
/// assert_eq!((j.d.len(), j.d[0].len()), (21, 20));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn jacobian(model: &Model, x: &[f64]) -> Result<Jacobian, GuidanceError> {
    let values = model.values(x)?;
    let n = x.len();
    let mut d = vec![vec![0.0; n]; values.len()];
    let mut unit = vec![0.0; n];
    for j in 0..n {
        unit[j] = 1.0;
        let column = directional(model, x, &unit, &model.coordinates()[j].label())?;
        unit[j] = 0.0;
        for (row, v) in d.iter_mut().zip(column) {
            row[j] = v;
        }
    }
    Ok(Jacobian { values, d })
}

/// The derivative of every term of `model` at `x` along `direction` (per unit of the move
/// `x + t direction`, so per mm for a unit coordinate vector); `label` names the move in
/// errors.
pub fn directional(
    model: &Model,
    x: &[f64],
    direction: &[f64],
    label: &str,
) -> Result<Vec<f64>, GuidanceError> {
    let at = |t: f64| -> Result<Vec<f64>, GuidanceError> {
        let moved: Vec<f64> = x.iter().zip(direction).map(|(a, b)| a + t * b).collect();
        model.values(&moved).map_err(|e| GuidanceError::Moved {
            coordinate: label.to_string(),
            step: t,
            message: e.to_string(),
        })
    };
    let h = STEP;
    let (p, m) = (at(h)?, at(-h)?);
    let (p2, m2) = (at(0.5 * h)?, at(-0.5 * h)?);
    Ok((0..p.len())
        .map(|i| {
            let wide = (p[i] - m[i]) / (2.0 * h);
            let narrow = (p2[i] - m2[i]) / h;
            (4.0 * narrow - wide) / 3.0
        })
        .collect())
}
