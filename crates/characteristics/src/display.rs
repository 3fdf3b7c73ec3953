//! How numbers are written for people and spreadsheets: the one set of rules the CLI, the GUI
//! and the optimiser's reports share. A value that rounds to zero never shows a sign
//! (`-0.000` reads as a sign that is not there). [`shortest`] writes nothing for a value that
//! is not finite; the callers of [`fixed`] show undefined values their own way (`—`).

/// `x` with `decimals` places; `-0.000` shows as `0.000`.
///
/// ```
/// use hardpoint_characteristics::display::fixed;
/// assert_eq!(fixed(-1.23456, 3), "-1.235");
/// assert_eq!(fixed(-0.0001, 3), "0.000");
/// ```
pub fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| matches!(b, b'0' | b'.')) => rest.to_string(),
        _ => s,
    }
}

/// The shortest text that reads back to `x` (for CSV), `-0` as `0`; empty when `x` is
/// undefined or not finite.
///
/// ```
/// use hardpoint_characteristics::display::shortest;
/// assert_eq!(shortest(Some(0.1)), "0.1");
/// assert_eq!(shortest(Some(-0.0)), "0");
/// assert_eq!(shortest(Some(f64::NAN)), "");
/// assert_eq!(shortest(None), "");
/// ```
pub fn shortest(x: Option<f64>) -> String {
    match x {
        Some(v) if v.is_finite() => format!("{}", v + 0.0),
        _ => String::new(),
    }
}

/// Decimal places that write every multiple of `step` exactly (at most 12): 20 → 0,
/// 0.5 → 1, 0.02 → 2, 0.25 → 2.
///
/// ```
/// use hardpoint_characteristics::display::step_decimals;
/// assert_eq!([20.0, 0.5, 0.02, 0.25].map(step_decimals), [0, 1, 2, 2]);
/// ```
pub fn step_decimals(step: f64) -> usize {
    let step = step.abs();
    if !step.is_normal() {
        return 0;
    }
    (0..12)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() <= 1e-6 * scaled
        })
        .unwrap_or(12)
}

/// The label of a tick at `value` on an axis whose ticks are `step` apart: the decimals the
/// step needs ([`step_decimals`]), and `0` (never `-0` or `0.00`) for a value that rounds to
/// zero, so that the labels of one axis are distinct.
///
/// ```
/// use hardpoint_characteristics::display::tick_label;
/// let labels: Vec<_> = [-0.5, -0.25, 0.0, 0.25].iter().map(|&v| tick_label(v, 0.25)).collect();
/// assert_eq!(labels, ["-0.50", "-0.25", "0", "0.25"]);
/// assert_eq!(tick_label(-1e-17, 0.1), "0");
/// ```
pub fn tick_label(value: f64, step: f64) -> String {
    let text = fixed(value, step_decimals(step));
    if text.bytes().all(|b| matches!(b, b'0' | b'.')) {
        "0".into()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ticks of small ranges: every label distinct, none a signed zero.
    #[test]
    fn no_minus_zero_and_no_repeated_labels_on_small_ranges() {
        for (lo, step, n) in [
            (-1.5, 0.5, 7),
            (0.0, 0.1, 5),
            (-0.02, 0.005, 9),
            (-3.0, 1.0, 7),
        ] {
            let labels: Vec<String> = (0..n)
                .map(|k| tick_label(lo + step * k as f64, step))
                .collect();
            for w in labels.windows(2) {
                assert_ne!(w[0], w[1], "{labels:?}");
            }
            let signed_zero =
                |l: &String| l.starts_with('-') && l[1..].bytes().all(|b| matches!(b, b'0' | b'.'));
            assert!(!labels.iter().any(signed_zero), "{labels:?}");
            assert!(labels.contains(&"0".to_string()), "{labels:?}");
        }
        assert_eq!(fixed(-0.0, 2), "0.00");
        assert_eq!(fixed(-0.004, 2), "0.00");
        assert_eq!(fixed(-0.005001, 2), "-0.01");
    }
}
