//! The rules a problem must meet: one set, applied by the file parser (which reports the first
//! broken rule at its place in the file) and by programs that build or edit a problem
//! themselves (the GUI lists every broken rule).

use super::{PositionSpec, Term, Variable};
use hardpoint_kinematics::suspension::MAX_LENGTH;
use std::fmt;

/// Largest magnitude of a target, limit, significance, width or flatness: far beyond any
/// characteristic (degrees, millimetres, percent), and small enough that the scaled
/// constraints and the weights stay finite.
pub(super) const MAX_VALUE: f64 = 1e12;

/// A rule of the problem that is not met.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Issue {
    /// The key concerned, as in a problem file: `bounds.LCA3.z`, `term[2].width` (terms
    /// counted from 1), `bounds` or `term` for the problem as a whole.
    pub key: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for Issue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.message)
    }
}

/// A field of a term that a rule concerns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TermField {
    Travel,
    Target,
    Min,
    Max,
    Significance,
    Width,
    Flatness,
}

impl TermField {
    pub(crate) fn key(self) -> &'static str {
        match self {
            TermField::Travel => "travel",
            TermField::Target => "target",
            TermField::Min => "min",
            TermField::Max => "max",
            TermField::Significance => "significance",
            TermField::Width => "width",
            TermField::Flatness => "flatness",
        }
    }
}

impl Variable {
    /// The first rule this bound breaks: both ends finite, within ±1e6 mm (as hardpoints
    /// are), lower ≤ upper.
    pub(crate) fn check(&self) -> Result<(), String> {
        let (lo, hi) = (self.lower, self.upper);
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(format!("bounds must be finite numbers, got [{lo}, {hi}]"));
        }
        if lo.abs() > MAX_LENGTH || hi.abs() > MAX_LENGTH {
            return Err(format!(
                "bounds must lie within ±1e6 mm (1 km), as hardpoints do, got [{lo}, {hi}]"
            ));
        }
        if lo > hi {
            return Err(format!("lower bound {lo} is greater than upper bound {hi}"));
        }
        Ok(())
    }
}

/// A finite value within ±[`MAX_VALUE`].
fn bounded(x: f64) -> Result<(), String> {
    if !x.is_finite() {
        Err(format!("must be a finite number, got {x}"))
    } else if x.abs() > MAX_VALUE {
        Err(format!("must lie within ±1e12, got {x}"))
    } else {
        Ok(())
    }
}

impl Term {
    /// The first rule this term breaks, with the field it concerns: a finite travel; finite
    /// target and limits within ±1e12 with min ≤ max; significance ≥ 0, width > 0 and
    /// flatness > 0, each finite and within ±1e12; a target wherever the significance is
    /// positive.
    pub(super) fn first_broken_rule(&self) -> Result<(), (TermField, String)> {
        if let PositionSpec::Travel(v) = self.position
            && !v.is_finite()
        {
            return Err((
                TermField::Travel,
                format!("must be a finite number, got {v}"),
            ));
        }
        score_rules(&self.score(), self.significance)
    }
}

/// The first broken rule of a term's bell and limits (both kinds of problem): finite target
/// and limits within ±1e12 with min ≤ max; significance ≥ 0, width > 0 and flatness > 0, each
/// finite and within ±1e12; a target wherever the significance is positive.
pub(crate) fn score_rules(
    score: &crate::objective::Score,
    significance: f64,
) -> Result<(), (TermField, String)> {
    use TermField::*;
    let at = |field: TermField| move |m: String| (field, m);
    if let Some(v) = score.min {
        bounded(v).map_err(at(Min))?;
    }
    if let Some(v) = score.max {
        bounded(v).map_err(at(Max))?;
    }
    if let (Some(lo), Some(hi)) = (score.min, score.max)
        && lo > hi
    {
        return Err((
            Max,
            format!("lower limit {lo} is greater than upper limit {hi}"),
        ));
    }
    bounded(significance).map_err(at(Significance))?;
    if significance < 0.0 {
        return Err((Significance, format!("must be ≥ 0, got {}", significance)));
    }
    for (field, v) in [(Width, score.width), (Flatness, score.flatness)] {
        bounded(v).map_err(at(field))?;
        if v <= 0.0 {
            return Err((field, format!("must be > 0, got {v}")));
        }
    }
    if let Some(v) = score.target {
        bounded(v).map_err(at(Target))?;
    }
    if significance > 0.0 && score.target.is_none() {
        return Err((
            Target,
            "a term with significance > 0 needs a `target`".into(),
        ));
    }
    Ok(())
}

/// Every broken rule of a problem with these free coordinates and terms, in file order: each
/// bound's and each term's first, then those of the problem as a whole (at least one term,
/// one with a significance > 0, at least one free coordinate).
pub(super) fn issues(variables: &[Variable], terms: &[Term]) -> Vec<Issue> {
    let mut out: Vec<Issue> = variables
        .iter()
        .filter_map(|v| {
            v.check().err().map(|message| Issue {
                key: format!("bounds.{}", v.label()),
                message,
            })
        })
        .collect();
    for (i, t) in terms.iter().enumerate() {
        if let Err((field, message)) = t.first_broken_rule() {
            out.push(Issue {
                key: format!("term[{}].{}", i + 1, field.key()),
                message,
            });
        }
    }
    let whole = |key: &str, message: &str| Issue {
        key: key.into(),
        message: message.into(),
    };
    let significances: Vec<f64> = terms.iter().map(|t| t.significance).collect();
    if let Err((key, message)) = problem_rules(&significances) {
        out.push(whole(&key, &message));
    }
    if variables.is_empty() {
        out.push(whole(
            "bounds",
            "no free coordinates: list at least one in [bounds]",
        ));
    }
    out
}

/// The rules of a problem's terms taken together: at least one term, and one with
/// significance > 0 (the objective).
pub(crate) fn problem_rules(significances: &[f64]) -> Result<(), (String, String)> {
    if significances.is_empty() {
        Err(("term".into(), "the problem has no [[term]]".into()))
    } else if significances.iter().all(|&s| s == 0.0) {
        Err((
            "term".into(),
            "every term has significance 0, so there is no objective: give at least one term a significance > 0".into(),
        ))
    } else {
        Ok(())
    }
}
