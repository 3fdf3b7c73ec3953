//! The built-in local backends.

mod cobyla;
mod fd;
mod nelder_mead;
#[cfg(feature = "nlopt")]
pub mod nlopt;
mod slsqp;

pub use self::cobyla::Cobyla;
pub use self::nelder_mead::NelderMead;
pub use self::slsqp::SlsqpRs;

/// Per-variable widths of the bounds (1 where a variable's bounds coincide).
pub(crate) fn widths(lower: &[f64], upper: &[f64]) -> Vec<f64> {
    lower
        .iter()
        .zip(upper)
        .map(|(l, u)| if u > l { u - l } else { 1.0 })
        .collect()
}

/// `x` clamped into `[lower, upper]`, coordinate by coordinate (a start point given outside the
/// box starts on its boundary).
pub(crate) fn clamped(x: &[f64], lower: &[f64], upper: &[f64]) -> Vec<f64> {
    x.iter()
        .zip(lower.iter().zip(upper))
        .map(|(v, (l, u))| v.clamp(*l, *u))
        .collect()
}
