//! A STEP AP214 (ISO 10303-214, `AUTOMOTIVE_DESIGN`) wireframe of a corner's poses, in the
//! ISO 10303-21 clear-text encoding.
//!
//! One product whose shape is a `GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION`
//! holding one `GEOMETRIC_CURVE_SET` per pose (named after the pose, with a car's corner
//! prefix: `FL_ride`); each set holds a
//! `CARTESIAN_POINT` per point, named as the point (`LCA1`, `LCA1_bump`), and a `POLYLINE`
//! per member through those same point instances, named as the member (`tie_rod`). The length
//! unit is the millimetre or the inch (a `CONVERSION_BASED_UNIT` of 25.4 mm).
//!
//! The Rust STEP crates found write B-rep solids from their own models, not named points
//! and polylines, so this writer is kept small; OpenCascade reads its files back in the
//! tests.

use crate::export::PoseSet;
use crate::units::Unit;
use std::fmt::Write as _;

/// A STEP string literal: quotes doubled, backslashes doubled, characters beyond ASCII
/// written as `\X2\hhhh\X0\` (ISO 10303-21 §6.4.3.3).
fn string(s: &str) -> String {
    let mut out = String::from("'");
    for c in s.chars() {
        match c {
            '\'' => out.push_str("''"),
            '\\' => out.push_str("\\\\"),
            ' '..='~' => out.push(c),
            c => {
                let mut buf = [0u16; 2];
                out.push_str("\\X2\\");
                for u in c.encode_utf16(&mut buf) {
                    let _ = write!(out, "{u:04X}");
                }
                out.push_str("\\X0\\");
            }
        }
    }
    out.push('\'');
    out
}

/// A STEP real: the shortest digits that read back to `x`, always with a decimal point and
/// an upper-case exponent (`-2038.67`, `1.`, `1.5E-7`).
pub fn real(x: f64) -> String {
    let s = format!("{:?}", x + 0.0);
    let (mantissa, exp) = match s.split_once('e') {
        Some((m, e)) => (m.to_string(), format!("E{e}")),
        None => (s, String::new()),
    };
    let mantissa = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').to_string()
    } else {
        format!("{mantissa}.")
    };
    format!("{mantissa}{exp}")
}

/// Entity instances numbered from #1 as they are added.
struct Data(Vec<String>);

impl Data {
    fn add(&mut self, entity: String) -> usize {
        self.0.push(entity);
        self.0.len()
    }
}

fn refs(ids: &[usize]) -> String {
    let r: Vec<String> = ids.iter().map(|i| format!("#{i}")).collect();
    format!("({})", r.join(","))
}

/// The STEP file of `sets` (coordinates in `unit`); `name` names the product and the file,
/// `timestamp` is the header's ISO 8601 time stamp.
///
/// ```
/// use hardpoint_cad::export::{geometry, ExportOptions, PoseKind};
/// use hardpoint_cad::{step, CadFrame, Unit};
/// use hardpoint_kinematics::Suspension;
/// let s = Suspension::load("../../examples/vulpes-r/suspension.toml")?;
/// let opts = ExportOptions { frame: CadFrame::Sae, unit: Unit::Mm, steer: 20.0 };
/// let text = step::write(&geometry(&s, &[PoseKind::Ride], &opts)?, Unit::Mm, "VulpesR rear", "2026-01-01T00:00:00");
/// assert!(text.contains("CARTESIAN_POINT('LCA1',(-2038.67,-411.71,-132.32))"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write(sets: &[PoseSet], unit: Unit, name: &str, timestamp: &str) -> String {
    let mut d = Data(Vec::new());
    let app = d.add("APPLICATION_CONTEXT('automotive design')".into());
    d.add(format!(
        "APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000,#{app})"
    ));
    let pctx = d.add(format!("PRODUCT_CONTEXT('',#{app},'mechanical')"));
    let product = d.add(format!(
        "PRODUCT({},{},'',(#{pctx}))",
        string(name),
        string(name)
    ));
    d.add(format!(
        "PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(#{product}))"
    ));
    let formation = d.add(format!("PRODUCT_DEFINITION_FORMATION('','',#{product})"));
    let dctx = d.add(format!(
        "PRODUCT_DEFINITION_CONTEXT('part definition',#{app},'design')"
    ));
    let definition = d.add(format!(
        "PRODUCT_DEFINITION('design','',#{formation},#{dctx})"
    ));
    let shape = d.add(format!("PRODUCT_DEFINITION_SHAPE('','',#{definition})"));
    let mm = d.add("(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.))".into());
    let length = match unit {
        Unit::Mm => mm,
        Unit::In | Unit::M => {
            let (label, factor) = match unit {
                Unit::In => ("INCH", 25.4),
                _ => ("METRE", 1000.0),
            };
            let m = d.add(format!(
                "LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE({}),#{mm})",
                real(factor)
            ));
            let dim = d.add("DIMENSIONAL_EXPONENTS(1.,0.,0.,0.,0.,0.,0.)".into());
            d.add(format!(
                "(CONVERSION_BASED_UNIT('{label}',#{m})LENGTH_UNIT()NAMED_UNIT(#{dim}))"
            ))
        }
    };
    let angle = d.add("(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.))".into());
    let solid = d.add("(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT())".into());
    let tolerance = 1e-6 / unit.mm();
    let uncertainty = d.add(format!(
        "UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE({}),#{length},'distance_accuracy_value','confusion accuracy')",
        real(tolerance)
    ));
    let ctx = d.add(format!(
        "(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#{uncertainty}))GLOBAL_UNIT_ASSIGNED_CONTEXT((#{length},#{angle},#{solid}))REPRESENTATION_CONTEXT('',''))"
    ));
    let mut curve_sets = Vec::new();
    for set in sets {
        let points: Vec<usize> = set
            .points
            .iter()
            .map(|p| {
                d.add(format!(
                    "CARTESIAN_POINT({},({},{},{}))",
                    string(&p.name),
                    real(p.at.x),
                    real(p.at.y),
                    real(p.at.z)
                ))
            })
            .collect();
        let lines: Vec<usize> = set
            .members
            .iter()
            .map(|m| {
                let ids: Vec<usize> = m.points.iter().map(|&i| points[i]).collect();
                d.add(format!("POLYLINE({},{})", string(&m.name), refs(&ids)))
            })
            .collect();
        let elements: Vec<usize> = points.iter().chain(&lines).copied().collect();
        curve_sets.push(d.add(format!(
            "GEOMETRIC_CURVE_SET({},{})",
            string(&format!("{}{}", set.prefix, set.pose.name())),
            refs(&elements)
        )));
    }
    let rep = d.add(format!(
        "GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION({},{},#{ctx})",
        string(name),
        refs(&curve_sets)
    ));
    d.add(format!("SHAPE_DEFINITION_REPRESENTATION(#{shape},#{rep})"));

    let mut out = String::new();
    out.push_str("ISO-10303-21;\nHEADER;\n");
    let _ = writeln!(
        out,
        "FILE_DESCRIPTION(('hardpoint suspension geometry: named hardpoints and members per pose'),'2;1');"
    );
    let _ = writeln!(
        out,
        "FILE_NAME({},{},(''),(''),'hardpoint-cad {}','hardpoint','');",
        string(name),
        string(timestamp),
        env!("CARGO_PKG_VERSION")
    );
    out.push_str("FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n");
    for (i, e) in d.0.iter().enumerate() {
        let _ = writeln!(out, "#{}={e};", i + 1);
    }
    out.push_str("ENDSEC;\nEND-ISO-10303-21;\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_and_strings_follow_part_21() {
        assert_eq!(real(1.0), "1.");
        assert_eq!(real(-2038.67), "-2038.67");
        assert_eq!(real(1e-7), "1.E-7");
        assert_eq!(real(-0.0), "0.");
        assert_eq!(real(1.5e300), "1.5E300");
        assert_eq!(
            string("O'Brien \\ Zoë"),
            "'O''Brien \\\\ Zo\\X2\\00EB\\X0\\'"
        );
    }
}
