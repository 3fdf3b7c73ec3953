//! Problem text → [`ProblemSpec`]: the TOML parse, with errors at their line and column. No
//! file is read here; the suspension the problem names is read by [`Problem::load`](crate::Problem::load) (or
//! supplied by the caller to [`ProblemSpec::resolve`]).

use super::rules::{self, TermField};
use super::{PackagingSpec, PositionSpec, ProblemSpec, Term, TermKey, Variable, coordinate_label};
use hardpoint_kinematics::{FileError, Hardpoint, Mode, TravelAt};
use serde::Deserialize;
use std::collections::{BTreeMap, HashMap};
use std::ops::Range;
use std::path::PathBuf;
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawProblem {
    suspension: Spanned<String>,
    travel: Option<Spanned<f64>>,
    mode: Option<Mode>,
    travel_at: Option<TravelAt>,
    #[serde(default)]
    bounds: BTreeMap<Spanned<String>, Spanned<RawBounds>>,
    #[serde(default, rename = "term")]
    terms: Vec<Spanned<RawTerm>>,
    packaging: Option<RawPackaging>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPackaging {
    checks: Option<Vec<Spanned<String>>>,
    travel_steps: Option<Spanned<usize>>,
    rack_steps: Option<Spanned<usize>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    x: Option<Spanned<Vec<f64>>>,
    y: Option<Spanned<Vec<f64>>>,
    z: Option<Spanned<Vec<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTerm {
    characteristic: Spanned<String>,
    position: Option<Spanned<String>>,
    travel: Option<Spanned<f64>>,
    target: Option<Spanned<f64>>,
    limits: Option<Spanned<Vec<f64>>>,
    min: Option<Spanned<f64>>,
    max: Option<Spanned<f64>>,
    significance: Spanned<f64>,
    width: Spanned<f64>,
    flatness: Spanned<f64>,
}

/// Where each key's value stands in the text, for the errors of the rules.
#[derive(Default)]
struct Spans(HashMap<String, (String, Range<usize>)>);

impl Spans {
    /// `key`'s value is at `span`; an error about it names `shown`.
    fn put(&mut self, key: String, shown: String, span: Range<usize>) {
        self.0.insert(key, (shown, span));
    }
}

impl ProblemSpec {
    /// Parses and checks a problem file's text; `file` names it in errors. Every rule of
    /// [`Problem::issues`](crate::Problem::issues) is checked here too: the first one broken is the error, at its
    /// line and column.
    pub fn parse(text: &str, file: &str) -> Result<Self, FileError> {
        let raw: RawProblem =
            toml::from_str(text).map_err(|e| FileError::from_toml(file, text, &e))?;
        let err = |span: Option<Range<usize>>, key: String, msg: String| {
            FileError::at(file, text, span, Some(key), msg)
        };
        let mut spans = Spans::default();

        let travel = match &raw.travel {
            Some(t) => {
                let v = *t.get_ref();
                if !(v.is_finite() && v > 0.0) {
                    return Err(err(
                        Some(t.span()),
                        "travel".into(),
                        format!("must be a finite number > 0 mm, got {v}"),
                    ));
                }
                Some(v)
            }
            None => None,
        };

        let mut variables = Vec::new();
        for (key, b) in &raw.bounds {
            let hp: Hardpoint =
                key.get_ref()
                    .parse()
                    .map_err(|e: hardpoint_kinematics::UnknownHardpoint| {
                        err(
                            Some(key.span()),
                            format!("bounds.{}", key.get_ref()),
                            e.to_string(),
                        )
                    })?;
            let b = b.get_ref();
            for (axis, range) in [&b.x, &b.y, &b.z].into_iter().enumerate() {
                let Some(range) = range else { continue };
                let label = format!("bounds.{}", coordinate_label(hp, axis));
                let &[lower, upper] = range.get_ref().as_slice() else {
                    return Err(err(
                        Some(range.span()),
                        label,
                        format!(
                            "expected [lower, upper], found {} numbers",
                            range.get_ref().len()
                        ),
                    ));
                };
                spans.put(label.clone(), label, range.span());
                variables.push(Variable {
                    hardpoint: hp,
                    axis,
                    lower,
                    upper,
                });
            }
        }
        variables.sort_by_key(|v| (v.hardpoint, v.axis));

        let mut terms = Vec::new();
        for (i, t) in raw.terms.iter().enumerate() {
            terms.push(term(i, t.get_ref(), &mut spans, &err)?);
        }

        let issues = rules::issues(&variables, &terms);
        if let Some(issue) = issues.into_iter().next() {
            let (key, span) = match spans.0.remove(&issue.key) {
                Some((shown, span)) => (shown, Some(span)),
                None => (issue.key, None),
            };
            return Err(err(span, key, issue.message));
        }
        let packaging = match &raw.packaging {
            None => None,
            Some(p) => Some(packaging(p, &err)?),
        };
        Ok(ProblemSpec {
            packaging,
            suspension: PathBuf::from(raw.suspension.into_inner()),
            travel,
            mode: raw.mode,
            travel_at: raw.travel_at,
            variables,
            terms,
        })
    }
}

/// The `[packaging]` section.
fn packaging(
    p: &RawPackaging,
    err: &impl Fn(Option<Range<usize>>, String, String) -> FileError,
) -> Result<PackagingSpec, FileError> {
    use hardpoint_packaging::Check;
    let checks = match &p.checks {
        None => Check::ALL.to_vec(),
        Some(names) => {
            let mut checks = Vec::new();
            for n in names {
                let c = Check::ALL
                    .into_iter()
                    .find(|c| c.key() == n.get_ref().as_str())
                    .ok_or_else(|| {
                        err(
                            Some(n.span()),
                            "packaging.checks".into(),
                            format!(
                                "unknown check `{}`; known: {}",
                                n.get_ref(),
                                Check::ALL.map(|c| c.key()).join(", ")
                            ),
                        )
                    })?;
                if !checks.contains(&c) {
                    checks.push(c);
                }
            }
            checks.sort_by_key(|c| Check::ALL.iter().position(|a| a == c));
            checks
        }
    };
    if checks.is_empty() {
        return Err(err(
            None,
            "packaging.checks".into(),
            "name at least one check, or leave `checks` out for all".into(),
        ));
    }
    let steps = |v: &Option<Spanned<usize>>, key: &str| match v {
        None => Ok(None),
        Some(n) if (1..=hardpoint_packaging::spec::MAX_GRID).contains(n.get_ref()) => {
            Ok(Some(*n.get_ref()))
        }
        Some(n) => Err(err(
            Some(n.span()),
            format!("packaging.{key}"),
            format!(
                "must be between 1 and {}, got {}",
                hardpoint_packaging::spec::MAX_GRID,
                n.get_ref()
            ),
        )),
    };
    Ok(PackagingSpec {
        checks,
        travel_steps: steps(&p.travel_steps, "travel_steps")?,
        rack_steps: steps(&p.rack_steps, "rack_steps")?,
    })
}

/// Term `i` (from 0) of the file, with the spans of its values in `spans`. The checks here are
/// those of the file's form (names, one of two ways to give a value); the values' rules are
/// [`Problem::issues`](crate::Problem::issues)'s.
fn term(
    i: usize,
    t: &RawTerm,
    spans: &mut Spans,
    err: &impl Fn(Option<Range<usize>>, String, String) -> FileError,
) -> Result<Term, FileError> {
    let key = |k: &str| format!("term[{}].{k}", i + 1);
    let characteristic: TermKey = t.characteristic.get_ref().parse().map_err(
        |e: hardpoint_characteristics::UnknownCharacteristic| {
            err(
                Some(t.characteristic.span()),
                key("characteristic"),
                e.to_string(),
            )
        },
    )?;
    let position = match (&t.position, &t.travel) {
        (Some(_), Some(tr)) => {
            return Err(err(
                Some(tr.span()),
                key("travel"),
                "give either `position` or `travel`, not both".into(),
            ));
        }
        (None, None) => PositionSpec::Reference,
        (Some(p), None) => match p.get_ref().to_ascii_lowercase().as_str() {
            "down" => PositionSpec::Down,
            "reference" | "ref" => PositionSpec::Reference,
            "up" => PositionSpec::Up,
            other => {
                return Err(err(
                    Some(p.span()),
                    key("position"),
                    format!(
                        "unknown position `{other}`: expected down, reference or up (or give `travel = mm`)"
                    ),
                ));
            }
        },
        (None, Some(tr)) => PositionSpec::Travel(*tr.get_ref()),
    };
    let mut put = |field: TermField, shown: &str, span: Range<usize>| {
        spans.put(key(field.key()), key(shown), span);
    };
    let (min, max) = match &t.limits {
        Some(l) => {
            if t.min.is_some() || t.max.is_some() {
                return Err(err(
                    Some(l.span()),
                    key("limits"),
                    "give either `limits` or `min`/`max`, not both".into(),
                ));
            }
            let &[lo, hi] = l.get_ref().as_slice() else {
                return Err(err(
                    Some(l.span()),
                    key("limits"),
                    format!(
                        "expected [lower, upper], found {} numbers",
                        l.get_ref().len()
                    ),
                ));
            };
            put(TermField::Min, "limits", l.span());
            put(TermField::Max, "limits", l.span());
            (Some(lo), Some(hi))
        }
        None => (
            t.min.as_ref().map(|v| *v.get_ref()),
            t.max.as_ref().map(|v| *v.get_ref()),
        ),
    };
    let fields = [
        (TermField::Travel, &t.travel),
        (TermField::Target, &t.target),
        (TermField::Min, &t.min),
        (TermField::Max, &t.max),
    ];
    for (field, v) in fields {
        if let Some(v) = v {
            put(field, field.key(), v.span());
        }
    }
    put(
        TermField::Significance,
        "significance",
        t.significance.span(),
    );
    put(TermField::Width, "width", t.width.span());
    put(TermField::Flatness, "flatness", t.flatness.span());
    // A missing target is reported where the significance that needs it stands.
    if t.target.is_none() {
        put(TermField::Target, "target", t.significance.span());
    }
    Ok(Term {
        characteristic,
        position,
        target: t.target.as_ref().map(|v| *v.get_ref()),
        min,
        max,
        significance: *t.significance.get_ref(),
        width: *t.width.get_ref(),
        flatness: *t.flatness.get_ref(),
    })
}
