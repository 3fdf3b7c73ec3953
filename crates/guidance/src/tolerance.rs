//! Manufacturing tolerances: how much the characteristics scatter when the hardpoints are
//! built off their nominal positions (Monte Carlo, reproducible by seed).
//!
//! Each sample moves every coordinate of the [`Model`] by a random error drawn independently
//! per point, with the point's tolerance `t` (mm):
//!
//! | distribution, shape | error | variance per coordinate |
//! |---|---|---|
//! | [`Distribution::Uniform`], [`Shape::PerCoordinate`] | each coordinate uniform in `[−t, t]` | `t²/3` |
//! | [`Distribution::Uniform`], [`Shape::Spherical`] | the point uniform in the ball of radius `t` | `t²/5` |
//! | [`Distribution::Normal`], either shape | each coordinate normal, `σ = t/3` (`t` is 3σ; an isotropic normal is the same per coordinate and per point) | `t²/9` |
//!
//! The first-order prediction of a term's standard deviation is `sqrt(Σ_j J_j² var_j)` with `J`
//! the [`jacobian`](crate::jacobian()) at the nominal design; a coordinate's contribution is its share
//! `J_j² var_j / Σ_k J_k² var_k` of that variance, and the samples' own slope
//! `cov(term, error_j) / var(error_j)` checks it (the errors are independent).

use crate::{GuidanceError, Model, jacobian};
use hardpoint_kinematics::Hardpoint;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// How a point's error is distributed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Distribution {
    /// Uniform within the tolerance.
    Uniform,
    /// Normal with the tolerance as three standard deviations.
    Normal,
}

/// Whether the tolerance bounds each coordinate or the distance of the point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// Each coordinate on its own (a box of half-width `t`).
    PerCoordinate,
    /// The point's distance from nominal (a ball of radius `t`).
    Spherical,
}

/// The tolerances of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct Tolerances {
    /// Tolerance of every point without an override (mm, ≥ 0).
    pub tolerance: f64,
    /// Per-point tolerances (mm, ≥ 0) replacing `tolerance`.
    pub per_point: Vec<(Hardpoint, f64)>,
    /// The distribution.
    pub distribution: Distribution,
    /// The shape.
    pub shape: Shape,
    /// Number of samples (≥ 2).
    pub samples: usize,
    /// Seed: the same seed gives the same samples on any number of threads.
    pub seed: u64,
}

impl Tolerances {
    /// The tolerance of `point` (mm).
    pub fn of(&self, point: Hardpoint) -> f64 {
        self.per_point
            .iter()
            .rev()
            .find(|(p, _)| *p == point)
            .map_or(self.tolerance, |(_, t)| *t)
    }

    /// The variance of one coordinate's error of `point` (mm²).
    pub fn variance(&self, point: Hardpoint) -> f64 {
        let t = self.of(point);
        match (self.distribution, self.shape) {
            (Distribution::Uniform, Shape::PerCoordinate) => t * t / 3.0,
            (Distribution::Uniform, Shape::Spherical) => t * t / 5.0,
            (Distribution::Normal, _) => t * t / 9.0,
        }
    }
}

/// The scatter of one term.
#[derive(Clone, Debug, PartialEq)]
pub struct TermSpread {
    /// The term's value at the nominal design.
    pub nominal: f64,
    /// Mean of the samples that evaluate.
    pub mean: f64,
    /// Their standard deviation (`n − 1` denominator).
    pub std: f64,
    /// 1st percentile (linear interpolation between order statistics, Hyndman–Fan type 7).
    pub p01: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Share of the samples that evaluate with the value outside the term's limits (`None`
    /// when it has none).
    pub outside: Option<f64>,
    /// First-order standard deviation from the Jacobian.
    pub predicted_std: f64,
    /// The coordinates contributing most to the predicted variance, largest first: `(index
    /// into the model's coordinates, share of the variance, the samples' slope of the term
    /// against that coordinate's error, the Jacobian's derivative)`.
    pub contributions: Vec<Contribution>,
    /// The term's value in each sample that evaluates, in sample order (what the statistics
    /// are of; [`histogram`] counts them).
    pub values: Vec<f64>,
}

/// One coordinate's contribution to a term's scatter.
#[derive(Clone, Debug, PartialEq)]
pub struct Contribution {
    /// The coordinate (index into [`Model::coordinates`]).
    pub coordinate: usize,
    /// Its share of the first-order variance (0..1).
    pub share: f64,
    /// The derivative from the Jacobian (term's unit per mm).
    pub derivative: f64,
    /// The samples' slope `cov(term, error) / var(error)`: the derivative as the samples see
    /// it.
    pub sampled: f64,
}

/// The result of a study.
#[derive(Clone, Debug, PartialEq)]
pub struct Spread {
    /// Per term, in the model's order.
    pub terms: Vec<TermSpread>,
    /// Samples drawn.
    pub samples: usize,
    /// Samples that did not evaluate (do not assemble at a position, or a term undefined):
    /// left out of every statistic.
    pub failed: usize,
}

/// How many contributions each term keeps.
pub const CONTRIBUTIONS: usize = 5;

/// Samples per batched evaluation call.
const BLOCK: usize = 64;

/// Samples per random stream: chunk `k` of the samples draws from stream `k` of the seed.
const CHUNK: usize = 1024;

/// The Monte Carlo study of `tol` on `model` (its coordinates are the ones that scatter; the
/// other coordinates stay nominal), in parallel.
///
/// ```
/// use hardpoint_guidance::{Model, tolerance::{Distribution, Shape, Tolerances, spread}};
/// use hardpoint_kinematics::Suspension;
/// let model = Model::of_suspension(&Suspension::load("../../examples/vulpes-r/suspension.toml")?)?;
/// let tol = Tolerances {
///     tolerance: 0.5,
///     per_point: vec![],
///     distribution: Distribution::Uniform,
///     shape: Shape::PerCoordinate,
///     samples: 1000,
///     seed: 1,
/// };
/// let s = spread(&model, &tol)?;
/// let i = model.terms().iter().position(|t| t.label() == "camber up").unwrap();
/// let camber = &s.terms[i];
/// assert!(camber.p01 < camber.mean && camber.mean < camber.p99);
/// assert!((camber.std / camber.predicted_std - 1.0).abs() < 0.1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn spread(model: &Model, tol: &Tolerances) -> Result<Spread, GuidanceError> {
    let ok = |t: f64| t.is_finite() && t >= 0.0;
    if !ok(tol.tolerance) {
        return Err(GuidanceError::setting(
            "tolerance",
            format!("{} is not a finite number ≥ 0 (mm)", tol.tolerance),
        ));
    }
    if let Some((p, t)) = tol.per_point.iter().find(|(_, t)| !ok(*t)) {
        return Err(GuidanceError::setting(
            &format!("tolerance of {p}"),
            format!("{t} is not a finite number ≥ 0 (mm)"),
        ));
    }
    if tol.samples < 2 {
        return Err(GuidanceError::setting(
            "samples",
            format!("{} (at least 2)", tol.samples),
        ));
    }
    let nominal = model.design();
    let jac = jacobian(model, &nominal)?;
    let n = nominal.len();
    let m = jac.values.len();
    // The errors of every sample, one after the other.
    let errors: Vec<f64> = (0..tol.samples.div_ceil(CHUNK))
        .into_par_iter()
        .flat_map_iter(|k| {
            let mut rng = ChaCha8Rng::seed_from_u64(tol.seed);
            rng.set_stream(k as u64);
            let count = CHUNK.min(tol.samples - k * CHUNK);
            let mut e = vec![0.0; count * n];
            for s in e.chunks_exact_mut(n) {
                draw(model, tol, &mut rng, s);
            }
            e
        })
        .collect();
    // The terms of every sample, one sample after the other (NaN: it does not evaluate).
    let mut values = vec![0.0; tol.samples * m];
    values
        .par_chunks_mut(BLOCK * m)
        .zip(errors.par_chunks(BLOCK * n))
        .for_each(|(out, e)| {
            let xs: Vec<f64> = e
                .chunks_exact(n)
                .flat_map(|e| e.iter().zip(&nominal).map(|(a, b)| a + b))
                .collect();
            model.values_many(&xs, out);
        });
    let kept: Vec<usize> = (0..tol.samples)
        .filter(|&k| !values[k * m].is_nan())
        .collect();
    if kept.len() < 2 {
        return Err(GuidanceError::Design(format!(
            "{} of {} samples do not evaluate",
            tol.samples - kept.len(),
            tol.samples
        )));
    }
    let error_columns = columns(&errors, n, &kept);
    let value_columns = columns(&values, m, &kept);
    let variance: Vec<f64> = model
        .coordinates()
        .iter()
        .map(|v| tol.variance(v.hardpoint))
        .collect();
    let terms = value_columns
        .into_par_iter()
        .enumerate()
        .map(|(i, values)| {
            let v = &values;
            let count = v.len() as f64;
            let mean = v.iter().sum::<f64>() / count;
            let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (count - 1.0);
            let term = &model.terms()[i];
            let outside = (term.min.is_some() || term.max.is_some()).then(|| {
                v.iter()
                    .filter(|&&x| {
                        term.min.is_some_and(|lo| x < lo) || term.max.is_some_and(|hi| x > hi)
                    })
                    .count() as f64
                    / count
            });
            let parts: Vec<f64> = (0..n).map(|j| jac.d[i][j].powi(2) * variance[j]).collect();
            let total: f64 = parts.iter().sum();
            let mut order: Vec<usize> = (0..n).filter(|&j| parts[j] > 0.0).collect();
            order.sort_by(|&a, &b| parts[b].total_cmp(&parts[a]));
            let contributions = order
                .into_iter()
                .take(CONTRIBUTIONS)
                .map(|j| {
                    let (mut cov, mut ee) = (0.0, 0.0);
                    for (&e, &x) in error_columns[j].iter().zip(v) {
                        cov += (x - mean) * e;
                        ee += e * e;
                    }
                    Contribution {
                        coordinate: j,
                        share: parts[j] / total,
                        derivative: jac.d[i][j],
                        sampled: if ee > 0.0 { cov / ee } else { 0.0 },
                    }
                })
                .collect();
            let mut sorted = values.clone();
            let (p01, p99) = (percentile(&mut sorted, 0.01), percentile(&mut sorted, 0.99));
            TermSpread {
                nominal: jac.values[i],
                mean,
                std: var.sqrt(),
                p01,
                p99,
                outside,
                predicted_std: total.sqrt(),
                contributions,
                values,
            }
        })
        .collect();
    Ok(Spread {
        terms,
        samples: tol.samples,
        failed: tol.samples - kept.len(),
    })
}

/// Counts of values in equal-width bins: bin `k` is `[start + k·width, start + (k+1)·width)`,
/// the last one closed at the largest value.
#[derive(Clone, Debug, PartialEq)]
pub struct Histogram {
    /// Lower edge of the first bin (the smallest value).
    pub start: f64,
    /// Width of each bin (0 when every value is the same: then one bin holds them all).
    pub width: f64,
    /// How many values fall in each bin.
    pub counts: Vec<usize>,
}

impl Histogram {
    /// Each bin as `(lower edge, upper edge, count)`.
    pub fn bins(&self) -> impl Iterator<Item = (f64, f64, usize)> + '_ {
        self.counts.iter().enumerate().map(|(k, &c)| {
            let lo = self.start + k as f64 * self.width;
            (lo, lo + self.width, c)
        })
    }
}

/// The histogram of the finite `values` in `bins` (≥ 1) equal bins from the smallest to the
/// largest value; values that are not finite are not counted.
///
/// ```
/// use hardpoint_guidance::tolerance::histogram;
/// let h = histogram(&[0.0, 0.5, 1.0, 2.0], 2);
/// assert_eq!((h.start, h.width, h.counts), (0.0, 1.0, vec![2, 2]));
/// ```
pub fn histogram(values: &[f64], bins: usize) -> Histogram {
    let finite = || values.iter().copied().filter(|v| v.is_finite());
    let lo = finite().fold(f64::INFINITY, f64::min);
    let hi = finite().fold(f64::NEG_INFINITY, f64::max);
    if lo > hi {
        return Histogram {
            start: 0.0,
            width: 0.0,
            counts: Vec::new(),
        };
    }
    if lo == hi {
        return Histogram {
            start: lo,
            width: 0.0,
            counts: vec![finite().count()],
        };
    }
    let bins = bins.max(1);
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0; bins];
    for v in finite() {
        let k = (((v - lo) / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    Histogram {
        start: lo,
        width,
        counts,
    }
}

/// The columns of a row-major matrix `data` with `width` columns, of the rows `rows` only:
/// eight columns (a cache line of each row) at a time, in parallel.
fn columns(data: &[f64], width: usize, rows: &[usize]) -> Vec<Vec<f64>> {
    let groups: Vec<Vec<Vec<f64>>> = (0..width.div_ceil(8))
        .into_par_iter()
        .map(|g| {
            let cols = g * 8..(g * 8 + 8).min(width);
            let mut out: Vec<Vec<f64>> = cols
                .clone()
                .map(|_| Vec::with_capacity(rows.len()))
                .collect();
            for &r in rows {
                let row = &data[r * width..(r + 1) * width];
                for (o, c) in out.iter_mut().zip(cols.clone()) {
                    o.push(row[c]);
                }
            }
            out
        })
        .collect();
    groups.into_iter().flatten().collect()
}

/// One sample's errors of the model's coordinates into `e`.
fn draw(model: &Model, tol: &Tolerances, rng: &mut ChaCha8Rng, e: &mut [f64]) {
    let coords = model.coordinates();
    let mut j = 0;
    while j < coords.len() {
        let point = coords[j].hardpoint;
        let t = tol.of(point);
        // The run of this point's coordinates (the model lists a point's axes together).
        let end = (j..coords.len())
            .find(|&k| coords[k].hardpoint != point)
            .unwrap_or(coords.len());
        match (tol.distribution, tol.shape) {
            (Distribution::Uniform, Shape::PerCoordinate) => {
                for x in &mut e[j..end] {
                    *x = t * (2.0 * rng.random::<f64>() - 1.0);
                }
            }
            (Distribution::Normal, _) => {
                for x in &mut e[j..end] {
                    *x = t / 3.0 * normal(rng);
                }
            }
            (Distribution::Uniform, Shape::Spherical) => {
                // A uniform direction (a normalised normal vector) at radius t·u^(1/3).
                let d = [normal(rng), normal(rng), normal(rng)];
                let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                let r = t * rng.random::<f64>().cbrt();
                for (k, x) in e[j..end].iter_mut().enumerate() {
                    let axis = coords[j + k].axis;
                    *x = if len > 0.0 { r * d[axis] / len } else { 0.0 };
                }
            }
        }
        j = end;
    }
}

/// A standard normal number (Box–Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u = 1.0 - rng.random::<f64>(); // (0, 1]
    let v = rng.random::<f64>();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The `p` quantile of `v` (linear interpolation between order statistics, Hyndman–Fan type 7;
/// `v` is reordered).
fn percentile(v: &mut [f64], p: f64) -> f64 {
    let h = (v.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let (_, &mut a, rest) = v.select_nth_unstable_by(lo, f64::total_cmp);
    let b = if rest.is_empty() {
        a
    } else {
        rest.iter().copied().fold(f64::INFINITY, f64::min)
    };
    a + (h - lo as f64) * (b - a)
}
