//! The `[[load_case]]` entries of a draft as the Loads view's case editor edits them.
//!
//! The entries live in the draft's [`Suspension::load_tables`], so an edit is an edit of the
//! draft like any other: [`crate::document::Document::draft_changed`] checks it, the views
//! recompute from the new model, and saving writes the whole file atomically. The meaning of
//! every key is the library's ([`hardpoint_loads::case`]): `fx`, `fy`, `fz` in N in the file's
//! frame, or `fx_g`, `fy_g`, `fz_g` in g of the corner's static load in the corner frame
//! (x forward, y outboard, z up); `mx`, `my`, `mz` in N·m in the file's frame; `travel` (mm)
//! or `roll` (deg, a roll-mode pose of that body roll) and `steer` (mm of rack).

use hardpoint_kinematics::Suspension;
use hardpoint_loads::case;

/// The key of the entries in the file.
pub const KEY: &str = "load_case";

/// The force components' keys in N (the `_g` keys add that suffix).
pub const FORCE_KEYS: [&str; 3] = ["fx", "fy", "fz"];

/// The moment components' keys (N·m).
pub const MOMENT_KEYS: [&str; 3] = ["mx", "my", "mz"];

/// One force component of an entry.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Component {
    /// The value: N (file frame) or g (corner frame), as `in_g` says.
    pub value: f64,
    /// Whether the value is in g (written as `f?_g`) rather than N (`f?`).
    pub in_g: bool,
}

/// One `[[load_case]]` entry.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Entry {
    /// The case's name.
    pub name: String,
    /// Force at the contact patch, x, y, z.
    pub force: [Component; 3],
    /// Moment about the contact patch (N·m, file frame), x, y, z.
    pub moment: [f64; 3],
    /// Travel of the pose (mm, as the file's `travel_at` says).
    pub travel: f64,
    /// Rack displacement of the pose (mm).
    pub steer: f64,
    /// Body roll angle of a roll-mode pose (deg), given instead of the travel.
    pub roll: Option<f64>,
}

/// The file's entries, `None` when it has none (the library then uses its defaults), or why
/// the editor cannot show them (naming the entry and key; the file must be fixed by hand).
pub fn entries(susp: &Suspension) -> Result<Option<Vec<Entry>>, String> {
    let Some(v) = susp.load_tables.get(KEY) else {
        return Ok(None);
    };
    let list = v
        .as_array()
        .ok_or_else(|| format!("{KEY}: expected [[{KEY}]] tables"))?;
    list.iter()
        .enumerate()
        .map(|(i, v)| entry(i, v))
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

fn entry(i: usize, v: &toml::Value) -> Result<Entry, String> {
    let at = |k: &str| format!("{KEY}[{}].{k}", i + 1);
    let t = v
        .as_table()
        .ok_or_else(|| format!("{KEY}[{}]: expected a table", i + 1))?;
    let mut e = Entry::default();
    let mut seen = [false; 3];
    for (k, v) in t {
        if k == "name" {
            e.name = v
                .as_str()
                .ok_or_else(|| format!("{}: expected a string", at(k)))?
                .to_string();
            continue;
        }
        let x = match v {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(n) => *n as f64,
            _ => return Err(format!("{}: expected a number", at(k))),
        };
        let force = FORCE_KEYS
            .iter()
            .position(|f| f == k || k.strip_suffix("_g") == Some(f));
        if let Some(j) = force {
            if seen[j] {
                return Err(format!(
                    "{}: give {} or {}_g, not both",
                    at(k),
                    FORCE_KEYS[j],
                    FORCE_KEYS[j]
                ));
            }
            seen[j] = true;
            e.force[j] = Component {
                value: x,
                in_g: k.ends_with("_g"),
            };
        } else if let Some(j) = MOMENT_KEYS.iter().position(|m| m == k) {
            e.moment[j] = x;
        } else if k == "travel" {
            e.travel = x;
        } else if k == "steer" {
            e.steer = x;
        } else if k == "roll" {
            e.roll = Some(x);
        } else {
            return Err(format!("{}: not a load case key", at(k)));
        }
    }
    Ok(e)
}

/// Writes `list` as the file's entries; an empty list removes them (the library's defaults
/// apply again). Components in g are written even when zero (so the unit stays chosen);
/// zero components in N, zero moments and a zero pose are left out.
pub fn set_entries(susp: &mut Suspension, list: &[Entry]) {
    if list.is_empty() {
        susp.load_tables_mut().remove(KEY);
        return;
    }
    let tables = list
        .iter()
        .map(|e| {
            let mut t = toml::Table::new();
            t.insert("name".into(), e.name.clone().into());
            for (k, c) in FORCE_KEYS.iter().zip(&e.force) {
                if c.in_g {
                    t.insert(format!("{k}_g"), c.value.into());
                } else if c.value != 0.0 {
                    t.insert((*k).into(), c.value.into());
                }
            }
            for (k, m) in MOMENT_KEYS.iter().zip(&e.moment) {
                if *m != 0.0 {
                    t.insert((*k).into(), (*m).into());
                }
            }
            match e.roll {
                // A roll case's travel follows from its angle: the two are not written together.
                Some(roll) => {
                    t.insert("roll".into(), roll.into());
                }
                None if e.travel != 0.0 => {
                    t.insert("travel".into(), e.travel.into());
                }
                None => {}
            }
            if e.steer != 0.0 {
                t.insert("steer".into(), e.steer.into());
            }
            toml::Value::Table(t)
        })
        .collect();
    susp.load_tables_mut()
        .insert(KEY.into(), toml::Value::Array(tables));
}

/// The library's default cases as entries (in g, at the reference pose).
pub fn defaults(susp: &Suspension) -> Vec<Entry> {
    case::default_cases_g(susp)
        .into_iter()
        .map(|(name, g)| Entry {
            name: name.into(),
            force: g.map(|value| Component { value, in_g: true }),
            ..Entry::default()
        })
        .collect()
}

/// A new entry named `name`: 1 g up when the file has the static load for loads in g, else
/// no force (in N) to be filled in.
pub fn new_entry(susp: &Suspension, name: String) -> Entry {
    let mut e = Entry {
        name,
        ..Entry::default()
    };
    if case::static_load(susp).is_some() {
        e.force = [0.0, 0.0, 1.0].map(|value| Component { value, in_g: true });
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::example;
    use hardpoint_loads::Loads;

    #[test]
    fn the_defaults_written_into_the_file_are_the_library_defaults() {
        let mut susp = example();
        let want = Loads::new(&susp).unwrap().cases().to_vec();
        assert_eq!(entries(&susp), Ok(None));
        let defaults = defaults(&susp);
        set_entries(&mut susp, &defaults);
        let again = Suspension::from_toml_str(&susp.to_toml_string(), "copied.toml").unwrap();
        assert_eq!(entries(&again), Ok(Some(defaults)));
        assert_eq!(Loads::new(&again).unwrap().cases(), want);
        // Removing every entry brings the defaults back.
        let mut susp = again;
        set_entries(&mut susp, &[]);
        assert_eq!(entries(&susp), Ok(None));
    }

    #[test]
    fn an_entry_round_trips_through_the_file_as_the_library_reads_it() {
        let mut susp = example();
        let e = Entry {
            name: "pothole".into(),
            force: [
                Component {
                    value: -1.0,
                    in_g: true,
                },
                Component::default(),
                Component {
                    value: -5000.0,
                    in_g: false,
                },
            ],
            moment: [0.0, 2.0, 0.0],
            travel: 12.5,
            steer: -3.0,
            roll: None,
        };
        set_entries(&mut susp, std::slice::from_ref(&e));
        let text = susp.to_toml_string();
        let back = Suspension::from_toml_str(&text, "e.toml").unwrap();
        assert_eq!(entries(&back), Ok(Some(vec![e])));
        // The library's reading: the SAE file frame has z down, so fz = −5000 N is 5000 N up
        // in the corner frame; fx_g = −1 is one static load rearward.
        let loads = Loads::new(&back).unwrap();
        let c = &loads.cases()[0];
        let w = case::static_load(&back).unwrap();
        assert_eq!(c.force.z, 5000.0);
        assert_eq!(c.force.x, -w);
        assert_eq!((c.travel, c.steer), (12.5, -3.0));
        assert!(
            text.contains("fx_g = -1.0") && text.contains("fz = -5000.0"),
            "{text}"
        );
    }

    #[test]
    fn a_case_by_its_roll_angle_round_trips_without_a_travel() {
        let mut susp = example();
        let e = Entry {
            name: "rolled".into(),
            force: [Component::default(); 3],
            moment: [0.0; 3],
            travel: 0.0,
            steer: 4.0,
            roll: Some(1.5),
        };
        set_entries(&mut susp, std::slice::from_ref(&e));
        let text = susp.to_toml_string();
        assert!(
            text.contains("roll = 1.5") && !text.contains("travel = 0"),
            "{text}"
        );
        let back = Suspension::from_toml_str(&text, "e.toml").unwrap();
        assert_eq!(entries(&back), Ok(Some(vec![e])));
        let loads = Loads::new(&back).unwrap();
        assert_eq!(loads.cases()[0].roll, Some(1.5));
    }

    #[test]
    fn entries_the_editor_cannot_show_name_the_key() {
        let mut susp = example();
        let bad = |t: &str| -> toml::Value { toml::from_str::<toml::Table>(t).unwrap().into() };
        susp.load_tables_mut().insert(
            KEY.into(),
            toml::Value::Array(vec![bad("name = \"a\"\nfx = 1.0\nfx_g = 1.0")]),
        );
        let e = entries(&susp).unwrap_err();
        assert!(e.starts_with("load_case[1].fx"), "{e}");
        susp.load_tables_mut().insert(
            KEY.into(),
            toml::Value::Array(vec![bad("name = \"a\"\nwobble = 1.0")]),
        );
        assert_eq!(
            entries(&susp).unwrap_err(),
            "load_case[1].wobble: not a load case key"
        );
    }
}
