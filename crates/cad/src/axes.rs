//! CAD coordinate frames and the exact maps between them (axis swaps and sign flips only).
//!
//! | frame | x | y | z | |
//! |---|---|---|---|---|
//! | `sae` | forward | right | down | SAE J670, hardpoint's frames |
//! | `iso` | forward | left | up | ISO 8855 |
//! | `lotus` | rearward | right | up | Lotus Suspension Analysis |
//! | `solidworks` | forward | up | right | a car modelled on SolidWorks' default planes (y up) |
//!
//! Every frame shares the origin of the table or file: hardpoint neither moves nor rotates
//! points beyond these axis maps, so the CAD model's origin (often the front axle centre on
//! the ground, or the car's datum) stays the origin. The lateral origin must be the car's
//! centreline (y = 0 in sae/iso/lotus) for the corner to know its side.

use hardpoint_kinematics::{Frame, Point};
use std::fmt;

/// A frame points may be given in or written to (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CadFrame {
    /// SAE J670: x forward, y right, z down.
    Sae,
    /// ISO 8855: x forward, y left, z up.
    Iso,
    /// Lotus: x rearward, y right, z up.
    Lotus,
    /// x forward, y up, z right.
    Solidworks,
}

impl CadFrame {
    /// Every frame.
    pub const ALL: [CadFrame; 4] = [
        CadFrame::Sae,
        CadFrame::Iso,
        CadFrame::Lotus,
        CadFrame::Solidworks,
    ];

    /// The lowercase name (`"solidworks"`).
    pub const fn name(self) -> &'static str {
        match self {
            CadFrame::Sae => "sae",
            CadFrame::Iso => "iso",
            CadFrame::Lotus => "lotus",
            CadFrame::Solidworks => "solidworks",
        }
    }

    /// Parses a frame name (any case).
    pub fn parse(s: &str) -> Result<CadFrame, String> {
        CadFrame::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                format!("unknown frame `{s}`: expected one of sae, iso, lotus, solidworks")
            })
    }

    /// The suspension-file frame of the same name; `None` for `solidworks`.
    pub const fn file_frame(self) -> Option<Frame> {
        match self {
            CadFrame::Sae => Some(Frame::Sae),
            CadFrame::Iso => Some(Frame::Iso),
            CadFrame::Lotus => Some(Frame::Lotus),
            CadFrame::Solidworks => None,
        }
    }

    /// The map from this frame to ISO 8855.
    pub fn to_iso(self) -> AxisMap {
        match self.file_frame() {
            Some(f) => AxisMap {
                src: [0, 1, 2],
                sign: f.iso_signs(),
            },
            // ISO x = x, ISO y (left) = −z (right), ISO z (up) = y (up).
            None => AxisMap {
                src: [0, 2, 1],
                sign: [1.0, -1.0, 1.0],
            },
        }
    }

    /// The map from this frame to `to`.
    ///
    /// ```
    /// use hardpoint_cad::CadFrame;
    /// use hardpoint_kinematics::Point;
    /// let m = CadFrame::Sae.map_to(CadFrame::Solidworks);
    /// // 600 mm to the right, 140 mm below the origin.
    /// assert_eq!(m.apply(&Point::new(10.0, 600.0, 140.0)), Point::new(10.0, -140.0, 600.0));
    /// ```
    pub fn map_to(self, to: CadFrame) -> AxisMap {
        self.to_iso().then(&to.to_iso().inverse())
    }
}

impl From<Frame> for CadFrame {
    fn from(f: Frame) -> CadFrame {
        match f {
            Frame::Sae => CadFrame::Sae,
            Frame::Iso => CadFrame::Iso,
            Frame::Lotus => CadFrame::Lotus,
        }
    }
}

impl fmt::Display for CadFrame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A signed permutation of axes: output axis `i` is `sign[i]` × input axis `src[i]`. Exact in
/// floating point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisMap {
    src: [usize; 3],
    sign: [f64; 3],
}

impl AxisMap {
    /// The identity.
    pub const IDENTITY: AxisMap = AxisMap {
        src: [0, 1, 2],
        sign: [1.0; 3],
    };

    /// Parses `a,b,c`: for each output axis x, y, z, the input axis that holds it, optionally
    /// negated (`z,x,y`; `x,-z,y`). Each input axis must be used once.
    ///
    /// ```
    /// use hardpoint_cad::AxisMap;
    /// use hardpoint_kinematics::Point;
    /// let m = AxisMap::parse("z,-x,y")?;
    /// assert_eq!(m.apply(&Point::new(1.0, 2.0, 3.0)), Point::new(3.0, -1.0, 2.0));
    /// assert_eq!(m.to_string(), "z,-x,y");
    /// # Ok::<(), String>(())
    /// ```
    pub fn parse(s: &str) -> Result<AxisMap, String> {
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        let bad = || {
            format!("`{s}`: a map is three axes such as `z,x,y` or `x,-z,y`, each of x, y, z once")
        };
        if parts.len() != 3 {
            return Err(bad());
        }
        let mut m = AxisMap::IDENTITY;
        for (i, p) in parts.iter().enumerate() {
            let (sign, axis) = match p.strip_prefix('-') {
                Some(a) => (-1.0, a),
                None => (1.0, p.strip_prefix('+').unwrap_or(p)),
            };
            m.sign[i] = sign;
            m.src[i] = match axis.to_ascii_lowercase().as_str() {
                "x" => 0,
                "y" => 1,
                "z" => 2,
                _ => return Err(bad()),
            };
        }
        let mut used = m.src;
        used.sort_unstable();
        if used != [0, 1, 2] {
            return Err(bad());
        }
        Ok(m)
    }

    /// Maps a point.
    pub fn apply(&self, p: &Point) -> Point {
        Point::new(
            self.sign[0] * p[self.src[0]],
            self.sign[1] * p[self.src[1]],
            self.sign[2] * p[self.src[2]],
        )
    }

    /// This map followed by `next`.
    pub fn then(&self, next: &AxisMap) -> AxisMap {
        let mut m = AxisMap::IDENTITY;
        for i in 0..3 {
            m.src[i] = self.src[next.src[i]];
            m.sign[i] = next.sign[i] * self.sign[next.src[i]];
        }
        m
    }

    /// The inverse map.
    pub fn inverse(&self) -> AxisMap {
        let mut m = AxisMap::IDENTITY;
        for i in 0..3 {
            m.src[self.src[i]] = i;
            m.sign[self.src[i]] = self.sign[i];
        }
        m
    }
}

impl fmt::Display for AxisMap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for i in 0..3 {
            if i > 0 {
                f.write_str(",")?;
            }
            if self.sign[i] < 0.0 {
                f.write_str("-")?;
            }
            f.write_str(["x", "y", "z"][self.src[i]])?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_compose_and_invert_exactly() {
        let p = Point::new(1.5, -2.25, 3.125);
        for a in CadFrame::ALL {
            for b in CadFrame::ALL {
                let m = a.map_to(b);
                assert_eq!(m.inverse().apply(&m.apply(&p)), p);
                assert_eq!(b.map_to(a).apply(&m.apply(&p)), p);
            }
        }
        // SolidWorks' up axis is SAE's −z, its right axis SAE's y (worked by hand).
        let sw = CadFrame::Solidworks.map_to(CadFrame::Sae);
        assert_eq!(
            sw.apply(&Point::new(1.0, 2.0, 3.0)),
            Point::new(1.0, 3.0, -2.0)
        );
        assert!(AxisMap::parse("x,x,y").is_err());
        assert!(AxisMap::parse("x,y").is_err());
    }
}
