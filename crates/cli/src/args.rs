//! Argument types shared by the commands.

use hardpoint_kinematics::{Mode, TravelAt};

/// Parses `--travel-at`: `wheel-centre`, `wheel_centre` (or `center`) and `lca3`.
pub fn parse_travel_at(s: &str) -> Result<TravelAt, String> {
    match s.trim().to_ascii_lowercase().replace('-', "_").as_str() {
        "wheel_centre" | "wheel_center" | "wcn" => Ok(TravelAt::WheelCentre),
        "lca3" => Ok(TravelAt::Lca3),
        other => Err(format!(
            "unknown travel reference `{other}`: expected wheel-centre or lca3"
        )),
    }
}

/// Parses `--mode`: `roll` or `bump`.
pub fn parse_mode(s: &str) -> Result<Mode, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "roll" => Ok(Mode::Roll),
        "bump" => Ok(Mode::Bump),
        other => Err(format!("unknown mode `{other}`: expected roll or bump")),
    }
}

/// Parses a finite number, accepting the forms users type (`-30`, `+5`, `2.5`).
pub fn parse_number(s: &str) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("`{s}` is not a finite number"))
    }
}

/// A list of values from [`parse_values`] (a newtype so that clap takes it as one argument).
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f64>);

/// clap value parser for [`Values`].
pub fn parse_value_list(s: &str) -> Result<Values, String> {
    parse_values(s).map(Values)
}

/// The most points a range may expand to.
pub const MAX_RANGE_POINTS: usize = 1_000_000;

/// Parses a list `a,b,c` or a range `START:STOP:STEP` (inclusive of STOP when it falls on the
/// grid, to 1e-9 of a step).
///
/// ```text
/// -30:30:10   →  -30, -20, -10, 0, 10, 20, 30
/// -30,0,30    →  -30, 0, 30
/// ```
pub fn parse_values(s: &str) -> Result<Vec<f64>, String> {
    let s = s.trim();
    if s.is_empty() {
        return Err("empty list".into());
    }
    if s.contains(':') {
        let parts: Vec<&str> = s.split(':').collect();
        let [a, b, step] = parts[..] else {
            return Err(format!("`{s}`: a range is START:STOP:STEP"));
        };
        let (a, b, step) = (parse_number(a)?, parse_number(b)?, parse_number(step)?);
        if step <= 0.0 {
            return Err(format!("`{s}`: the step must be positive"));
        }
        let n = ((b - a).abs() / step + 1e-9).floor();
        if n + 1.0 > MAX_RANGE_POINTS as f64 {
            return Err(format!("`{s}`: more than {MAX_RANGE_POINTS} points"));
        }
        let dir = if b >= a { 1.0 } else { -1.0 };
        Ok((0..=n as usize)
            .map(|i| {
                let v = a + dir * step * i as f64;
                // Snap values within rounding of zero to zero.
                if v.abs() < 1e-9 * step { 0.0 } else { v }
            })
            .collect())
    } else {
        s.split(',').map(parse_number).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        assert_eq!(
            parse_values("-30:30:10").unwrap(),
            vec![-30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0]
        );
        assert_eq!(parse_values("30:-30:30").unwrap(), vec![30.0, 0.0, -30.0]);
        assert_eq!(parse_values("-30,0,30").unwrap(), vec![-30.0, 0.0, 30.0]);
        assert_eq!(parse_values("0:1:0.1").unwrap().len(), 11);
        assert!(parse_values("0:1:0").is_err());
        assert!(parse_values("0:1").is_err());
        assert!(parse_values("a,b").is_err());
        assert!(parse_values("nan").is_err());
        assert!(parse_values("0:1e9:1e-3").is_err());
    }

    #[test]
    fn travel_at_spellings() {
        for s in ["wheel-centre", "wheel_centre", "Wheel-Center"] {
            assert_eq!(parse_travel_at(s), Ok(TravelAt::WheelCentre));
        }
        assert_eq!(parse_travel_at("lca3"), Ok(TravelAt::Lca3));
        assert!(parse_travel_at("hub").is_err());
    }
}
