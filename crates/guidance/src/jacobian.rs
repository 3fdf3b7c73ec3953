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
    let n = x.len();
    let directions: Vec<Vec<f64>> = (0..n)
        .map(|j| {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            e
        })
        .collect();
    let values = model.values(x)?;
    let columns = derivatives(model, x, &directions, &|j| model.coordinates()[j].label())?;
    let d = (0..values.len())
        .map(|i| columns.iter().map(|c| c[i]).collect())
        .collect();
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
    model.values(x)?;
    let mut columns = derivatives(model, x, std::slice::from_ref(&direction.to_vec()), &|_| {
        label.to_string()
    })?;
    Ok(columns.remove(0))
}

/// The derivatives along each of `directions` (direction `k` named `label(k)` in errors): the
/// four moved designs of every direction evaluated together by [`Model::values_many`].
pub(crate) fn derivatives(
    model: &Model,
    x: &[f64],
    directions: &[Vec<f64>],
    label: &dyn Fn(usize) -> String,
) -> Result<Vec<Vec<f64>>, GuidanceError> {
    let h = STEP;
    let steps = [h, -h, 0.5 * h, -0.5 * h];
    let n = x.len();
    if directions.is_empty() {
        return Ok(Vec::new());
    }
    if directions.iter().any(|d| d.len() != n) {
        return Err(GuidanceError::setting(
            "direction",
            format!("{n} entries expected"),
        ));
    }
    let mut xs = Vec::with_capacity(4 * n * directions.len());
    for d in directions {
        for t in steps {
            xs.extend(x.iter().zip(d).map(|(a, b)| a + t * b));
        }
    }
    let m = model.terms().len();
    let mut v = vec![0.0; xs.len() / n * m];
    model.values_many(&xs, &mut v);
    directions
        .iter()
        .enumerate()
        .map(|(k, _)| {
            let at = |s: usize| &v[(4 * k + s) * m..(4 * k + s + 1) * m];
            if let Some(s) = (0..4).find(|&s| at(s).iter().any(|y| y.is_nan())) {
                let design = &xs[(4 * k + s) * n..(4 * k + s + 1) * n];
                let message = match model.values(design) {
                    Err(e) => e.to_string(),
                    Ok(_) => "a term is not finite".to_string(),
                };
                return Err(GuidanceError::Moved {
                    coordinate: label(k),
                    step: steps[s],
                    message,
                });
            }
            let (p, mi, p2, m2) = (at(0), at(1), at(2), at(3));
            Ok((0..m)
                .map(|i| {
                    let wide = (p[i] - mi[i]) / (2.0 * h);
                    let narrow = (p2[i] - m2[i]) / h;
                    (4.0 * narrow - wide) / 3.0
                })
                .collect())
        })
        .collect()
}
