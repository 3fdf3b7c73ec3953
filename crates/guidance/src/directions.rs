//! The singular value decomposition of the scaled Jacobian: which design moves change the
//! terms most, and which combinations of terms no move of the coordinates can change.

use crate::{GuidanceError, Jacobian};
use faer::Mat;

/// Singular values below this fraction of the largest count as zero: their term combinations
/// are [`Directions::unreachable`]. The Jacobian is accurate to about 1e-9 relative.
pub const RANK_TOLERANCE: f64 = 1e-7;

/// One singular triple of the scaled Jacobian `S = R⁻¹ J C`, where `R` holds each term's
/// scale (its unit per row) and `C` each coordinate's (mm per column).
#[derive(Clone, Debug, PartialEq)]
pub struct Direction {
    /// The singular value `σ`: a unit move along [`Direction::design`] (in scaled
    /// coordinates) changes the scaled terms by `σ` along [`Direction::terms`].
    pub singular_value: f64,
    /// The design move, a unit vector over the scaled coordinates (multiply entry `j` by the
    /// coordinate's scale for mm).
    pub design: Vec<f64>,
    /// The combination of the scaled terms it changes, a unit vector over the terms.
    pub terms: Vec<f64>,
}

/// The decomposition of a scaled Jacobian.
#[derive(Clone, Debug, PartialEq)]
pub struct Directions {
    /// The singular triples with `σ > RANK_TOLERANCE σ_max`, largest first.
    pub directions: Vec<Direction>,
    /// Unit vectors over the scaled terms that no move of the coordinates changes (to first
    /// order): the left singular vectors of the zero singular values and of the terms beyond
    /// the number of coordinates. Two terms whose targets conflict share such a combination.
    pub unreachable: Vec<Vec<f64>>,
}

/// The decomposition of `R⁻¹ J C` with `term_scale` the diagonal of `R` (one positive number
/// per term, the term's unit; a problem's bell widths are the natural choice) and
/// `coordinate_scale` that of `C` (mm per coordinate).
pub fn directions(
    jac: &Jacobian,
    term_scale: &[f64],
    coordinate_scale: &[f64],
) -> Result<Directions, GuidanceError> {
    let m = jac.d.len();
    let n = jac.d.first().map_or(0, Vec::len);
    let positive = |s: &[f64]| s.iter().all(|v| v.is_finite() && *v > 0.0);
    if term_scale.len() != m || !positive(term_scale) {
        return Err(GuidanceError::setting(
            "term scale",
            format!("{m} positive finite numbers expected"),
        ));
    }
    if coordinate_scale.len() != n || !positive(coordinate_scale) {
        return Err(GuidanceError::setting(
            "coordinate scale",
            format!("{n} positive finite numbers expected"),
        ));
    }
    if m == 0 || n == 0 {
        return Ok(Directions {
            directions: vec![],
            unreachable: (0..m).map(|i| unit(m, i)).collect(),
        });
    }
    let s = Mat::from_fn(m, n, |i, j| {
        jac.d[i][j] * coordinate_scale[j] / term_scale[i]
    });
    if !(0..m).all(|i| (0..n).all(|j| s[(i, j)].is_finite())) {
        return Err(GuidanceError::Design(
            "the Jacobian has a value that is not finite".into(),
        ));
    }
    let svd = s.svd().map_err(|e| GuidanceError::Solver {
        step: 0,
        message: format!("singular value decomposition: {e:?}"),
    })?;
    let (u, v) = (svd.U(), svd.V());
    let sigma = svd.S().column_vector();
    let k = m.min(n);
    let largest = (0..k).map(|i| sigma[i]).fold(0.0, f64::max);
    let mut out = Directions {
        directions: vec![],
        unreachable: vec![],
    };
    for i in 0..m {
        let terms: Vec<f64> = (0..m).map(|r| u[(r, i)]).collect();
        if i < k && sigma[i] > RANK_TOLERANCE * largest {
            out.directions.push(Direction {
                singular_value: sigma[i],
                design: (0..n).map(|c| v[(c, i)]).collect(),
                terms,
            });
        } else {
            out.unreachable.push(terms);
        }
    }
    out.directions
        .sort_by(|a, b| b.singular_value.total_cmp(&a.singular_value));
    Ok(out)
}

fn unit(m: usize, i: usize) -> Vec<f64> {
    let mut e = vec![0.0; m];
    e[i] = 1.0;
    e
}
