//! What the Loads view shows, computed by [`hardpoint_loads`]: the document's load cases (its
//! `[[load_case]]` entries or the defaults), each case's member forces and safety factors, the
//! worst case of each member, and the members drawn over the 3D view.
//!
//! Nothing here solves statics itself; every number is a call into [`Loads`], formatted as
//! `hardpoint loads` formats its table.

use crate::document::Model;
use crate::scene::{Prim, ToDisplay};
use eframe::egui::Color32;
use hardpoint_characteristics::display::fixed;
use hardpoint_loads::{CaseResult, Factor, LoadCase, Loads, Member, Safety, TARGET_FACTOR};

/// Colour of a member in tension (table and 3D view).
pub const TENSION: Color32 = Color32::from_rgb(70, 185, 255);

/// Colour of a member in compression (table and 3D view).
pub const COMPRESSION: Color32 = Color32::from_rgb(255, 135, 40);

/// The load cases of a model, each solved.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadTable {
    /// The cases, in the file's order (or the defaults').
    pub cases: Vec<LoadCase>,
    /// Each case's forces and factors, or the library's message why it has none, in the order
    /// of `cases`.
    pub results: Vec<Result<CaseResult, String>>,
}

/// The smallest safety factor of one member over all cases.
#[derive(Clone, Debug, PartialEq)]
pub struct Worst {
    /// The member.
    pub member: Member,
    /// Its smallest factor (yield, buckling or rated load).
    pub factor: f64,
    /// Which factor it is.
    pub kind: Factor,
    /// The case it occurs in.
    pub case: String,
}

impl Worst {
    /// Whether the factor reaches [`TARGET_FACTOR`].
    pub fn passes(&self) -> bool {
        self.factor >= TARGET_FACTOR
    }
}

/// Solves every load case of `model`; the library's message when its loads cannot be
/// computed at all (no `[actuation]`, no `sprung_mass` for the default cases, a wrong
/// `[[load_case]]` entry).
pub fn solve(model: &Model) -> Result<LoadTable, String> {
    let loads = Loads::new(&model.susp).map_err(|e| e.to_string())?;
    let cases = loads.cases().to_vec();
    let results = match loads.solve_all(&cases) {
        Ok(all) => all.into_iter().map(Ok).collect(),
        // One case stops `solve_all`: solve each alone so the others still show.
        Err(_) => cases
            .iter()
            .map(|c| loads.solve(c).map_err(|e| e.to_string()))
            .collect(),
    };
    Ok(LoadTable { cases, results })
}

impl LoadTable {
    /// Each member's smallest safety factor over the cases that solve, in [`Member::ALL`]
    /// order (members without a factor in any case are left out).
    pub fn worst(&self) -> Vec<Worst> {
        hardpoint_loads::worst(self.results.iter().map(|r| r.as_ref().ok()))
            .into_iter()
            .map(|w| Worst {
                member: w.member,
                factor: w.factor,
                kind: w.kind,
                case: self.cases[w.case].name.clone(),
            })
            .collect()
    }
}

/// The safety factors of `member` in `result`, if it has a tube or a rated load.
pub fn safety(result: &CaseResult, member: Member) -> Option<Safety> {
    result
        .safety
        .iter()
        .find(|(m, _)| *m == member)
        .map(|(_, s)| *s)
}

/// Whether a member's smaller factor is below [`TARGET_FACTOR`].
pub fn below_target(s: Option<Safety>) -> bool {
    s.and_then(|s| s.min()).is_some_and(|m| m < TARGET_FACTOR)
}

/// An axial force as the table shows it (N, no decimals).
pub fn axial_text(axial: f64) -> String {
    fixed(axial, 0)
}

/// A safety factor as the table shows it (one decimal; `—` where the load does not threaten
/// the member).
pub fn factor_text(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |v| fixed(v, 1))
}

/// The colour of an axial force: [`TENSION`] or [`COMPRESSION`] (grey when zero).
pub fn force_color(axial: f64) -> Color32 {
    if axial > 0.0 {
        TENSION
    } else if axial < 0.0 {
        COMPRESSION
    } else {
        Color32::from_gray(170)
    }
}

/// The largest |axial force| of `result` (N).
pub fn largest(result: &CaseResult) -> f64 {
    result
        .forces
        .members
        .iter()
        .map(|f| f.axial.abs())
        .fold(0.0, f64::max)
}

/// The members of `result` as display-frame segments for a corner of `model`: coloured by
/// tension or compression, from 2 px wide to 10 px for the largest |force|; members that
/// carry no force are left out.
pub fn force_prims(model: &Model, result: &CaseResult) -> Vec<Prim> {
    let to = ToDisplay::new(model.side);
    let max = largest(result);
    if max <= 0.0 || !max.is_finite() {
        return vec![];
    }
    result
        .forces
        .members
        .iter()
        .filter(|f| f.axial.abs() >= 1e-6 * max)
        .map(|f| Prim::Segment {
            a: to.this(&f.a),
            b: to.this(&f.b),
            color: force_color(f.axial),
            width: (2.0 + 8.0 * f.axial.abs() / max) as f32,
            dashed: false,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::Document;

    #[test]
    fn the_example_solves_every_default_case_with_the_library_numbers() {
        let doc = Document::example();
        let t = solve(&doc.model).unwrap();
        let loads = Loads::new(&doc.model.susp).unwrap();
        assert_eq!(t.cases, loads.cases());
        for (c, r) in t.cases.iter().zip(&t.results) {
            assert_eq!(r.as_ref().unwrap(), &loads.solve(c).unwrap());
        }
        let prims = force_prims(&doc.model, t.results[0].as_ref().unwrap());
        assert!(!prims.is_empty());
        // The rod in the bump case is the most loaded member: the widest segment.
        let widest = prims
            .iter()
            .map(|p| match p {
                Prim::Segment { width, .. } => *width,
                _ => 0.0,
            })
            .fold(0.0, f32::max);
        assert_eq!(widest, 10.0);
        assert_eq!(t.worst().len(), 6, "the example's six tubes");
    }

    #[test]
    fn no_sprung_mass_is_the_library_message() {
        let mut susp = crate::document::example();
        susp.vehicle.sprung_mass = None;
        let model = Model::new(susp.clone()).unwrap();
        let want = Loads::new(&susp).unwrap_err().to_string();
        assert_eq!(solve(&model).unwrap_err(), want);
        assert!(want.contains("sprung_mass"), "{want}");
    }
}
