//! Matching the names a CAD model or a spreadsheet gives its points to hardpoint's points.
//!
//! A name matches in one of two ways:
//! * **exactly**: hardpoint's own name, any case, separators ignored (`LCA1`, `lca_1`,
//!   `Lca-1`);
//! * **by words**: the name is cut into words (at spaces and punctuation, between a lower-
//!   and an upper-case letter, between letters and digits: `LowerWishboneFront` and
//!   `lower_wishbone_front` are both `lower wishbone front`), the words name a *member*
//!   (the first of: tie rod, anti-roll bar, push/pullrod, damper, rocker, wheel centre, spin
//!   axis, upper arm, lower arm) and then one *end* of it. A name whose words fit no member,
//!   or more than one end or none, does not match; [`suggest`] then gives the nearest aliases.
//!
//! Side words (`left`, `right`, `LH`, `RH`) and corner codes (`FL`, `FR`, `RL`, `RR`) are
//! ignored; when a name holds two front/rear words the first is taken as the axle
//! (`front UCA rear` is UCA2).
//!
//! The words of each member and end are in the README's alias table, which a test checks
//! against [`ALIASES`].

use hardpoint_kinematics::{Hardpoint, LinkPoint};
use std::fmt;

/// A point hardpoint reads from and writes to CAD: one of the ten corner hardpoints or a
/// point of the actuation or the anti-roll bar.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PointId {
    /// A corner hardpoint (`LCA1` … `SPN`).
    Hard(Hardpoint),
    /// An actuation or anti-roll bar point (`PR1` … `ARA`).
    Link(LinkPoint),
}

/// The actuation and bar points in file order.
pub const LINK_POINTS: [LinkPoint; 10] = [
    LinkPoint::Pr1,
    LinkPoint::Pr2,
    LinkPoint::Rkp,
    LinkPoint::Rka,
    LinkPoint::Dm1,
    LinkPoint::Dm2,
    LinkPoint::Ar1,
    LinkPoint::Ar2,
    LinkPoint::Arp,
    LinkPoint::Ara,
];

impl PointId {
    /// Every point: the ten hardpoints, then the ten actuation and bar points.
    pub fn all() -> impl Iterator<Item = PointId> {
        Hardpoint::ALL
            .into_iter()
            .map(PointId::Hard)
            .chain(LINK_POINTS.into_iter().map(PointId::Link))
    }

    /// The name in suspension files (`"LCA1"`, `"PR2"`).
    pub fn name(self) -> &'static str {
        match self {
            PointId::Hard(h) => h.name(),
            PointId::Link(l) => l.name(),
        }
    }

    /// The point whose file name is `s` (any case, separators ignored), if any.
    ///
    /// ```
    /// use hardpoint_cad::PointId;
    /// use hardpoint_kinematics::Hardpoint;
    /// assert_eq!(PointId::exact("lca_1"), Some(PointId::Hard(Hardpoint::Lca1)));
    /// assert_eq!(PointId::exact("lower wishbone front"), None);
    /// ```
    pub fn exact(s: &str) -> Option<PointId> {
        let squashed: String = s.chars().filter(|c| c.is_alphanumeric()).collect();
        PointId::all().find(|p| p.name().eq_ignore_ascii_case(&squashed))
    }
}

impl fmt::Display for PointId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Example names each point is matched from, one per line of the README's alias table
/// (tested). Also the candidates [`suggest`] ranks.
pub const ALIASES: &[(&str, &str)] = &[
    (
        "LCA1",
        "lower wishbone front, LCA front, lower A-arm fore, bottom arm front inner, LCA_F",
    ),
    (
        "LCA2",
        "lower wishbone rear, LCA rear, lower control arm aft, LWB rear inner",
    ),
    (
        "LCA3",
        "lower ball joint, LCA outer, lower wishbone outboard, LBJ, lower upright",
    ),
    (
        "UCA1",
        "upper wishbone front, UCA front, upper A-arm fore, top arm front inner",
    ),
    (
        "UCA2",
        "upper wishbone rear, UCA rear, upper control arm aft, UWB rear inner",
    ),
    (
        "UCA3",
        "upper ball joint, UCA outer, upper wishbone outboard, UBJ, upper upright",
    ),
    (
        "TR1",
        "tie rod inner, toe link inboard, track rod rack end, steering link chassis",
    ),
    (
        "TR2",
        "tie rod outer, toe link outboard, track rod upright end, steering link outer",
    ),
    ("WCN", "wheel centre, wheel center, hub centre, WC"),
    ("SPN", "spin axis, spindle, axle point, hub axis"),
    (
        "PR1",
        "pushrod outer, pullrod outboard, pushrod arm end, push rod wishbone",
    ),
    ("PR2", "pushrod inner, pullrod inboard, pushrod rocker end"),
    (
        "RKP",
        "rocker pivot, bellcrank pivot, rocker centre, rocker bearing",
    ),
    ("RKA", "rocker axis, bellcrank axis, rocker axis 2"),
    (
        "DM1",
        "damper rocker end, shock outer, spring damper outboard, coilover rocker",
    ),
    (
        "DM2",
        "damper chassis end, shock inner, spring damper inboard, coilover chassis",
    ),
    (
        "AR1",
        "drop link rocker end, ARB link lower, anti roll bar link body",
    ),
    ("AR2", "drop link lever end, ARB lever, anti roll bar blade"),
    ("ARP", "ARB pivot, anti roll bar bearing, sway bar pivot"),
    ("ARA", "ARB axis, anti roll bar axis, sway bar axis"),
];

/// Cuts a name into lower-case words: at anything not a letter or digit, between a lower-
/// and an upper-case letter, and between letters and digits.
///
/// ```
/// assert_eq!(hardpoint_cad::names::words("LowerWishbone_Front2"), ["lower", "wishbone", "front", "2"]);
/// ```
pub fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut prev: Option<char> = None;
    for c in name.chars() {
        if !c.is_alphanumeric() {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            prev = None;
            continue;
        }
        if let Some(p) = prev {
            let case_step = p.is_lowercase() && c.is_uppercase();
            let digit_step = p.is_ascii_digit() != c.is_ascii_digit();
            if (case_step || digit_step) && !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
        }
        cur.extend(c.to_lowercase());
        prev = Some(c);
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// True when `words` hold `phrase` (space-separated words) as consecutive words, or as one
/// word written together (`tierod` for `tie rod`).
fn has(words: &[String], phrase: &str) -> bool {
    let p: Vec<&str> = phrase.split(' ').collect();
    let joined = p.concat();
    words.contains(&joined)
        || words
            .windows(p.len())
            .any(|win| win.iter().zip(&p).all(|(a, b)| a == b))
}

fn has_any(words: &[String], phrases: &[&str]) -> bool {
    phrases.iter().any(|p| has(words, p))
}

const FRONT: &[&str] = &["front", "fore", "forward", "fwd", "f", "leading"];
const REAR: &[&str] = &["rear", "aft", "back", "trailing"];
const SIDE: &[&str] = &[
    "left", "right", "lh", "rh", "fl", "fr", "rl", "rr", "lf", "rf", "lr",
];

/// A member and the words of each of its ends, in the order members are tried.
struct Member {
    words: &'static [&'static str],
    ends: &'static [(PointId, &'static [&'static str])],
}

use Hardpoint as H;
use LinkPoint as L;
use PointId::{Hard, Link};

const OUTER: &[&str] = &[
    "outer",
    "outboard",
    "ball joint",
    "balljoint",
    "bj",
    "upright",
    "ball",
    "lbj",
    "ubj",
    "3",
];

const MEMBERS: &[Member] = &[
    Member {
        words: &[
            "tie rod",
            "toe link",
            "toe rod",
            "track rod",
            "steering link",
            "steering rod",
            "tr",
        ],
        ends: &[
            (Hard(H::Tr1), &["inner", "inboard", "rack", "chassis", "1"]),
            (Hard(H::Tr2), &["outer", "outboard", "upright", "2"]),
        ],
    },
    Member {
        words: &[
            "arb",
            "anti roll",
            "antiroll",
            "sway",
            "roll bar",
            "stabiliser",
            "stabilizer",
            "drop link",
            "ar",
            "arp",
            "ara",
        ],
        ends: &[
            (
                Link(L::Ar1),
                &["1", "rocker", "body", "lower", "lca", "uca", "bellcrank"],
            ),
            (Link(L::Ar2), &["2", "lever", "blade", "upper"]),
            (
                Link(L::Arp),
                &["arp", "pivot", "bearing", "centre", "center"],
            ),
            (Link(L::Ara), &["ara", "axis"]),
        ],
    },
    Member {
        words: &["push rod", "pull rod", "rod", "pr", "push", "pull"],
        ends: &[
            (
                Link(L::Pr1),
                &["outer", "outboard", "arm", "wishbone", "upright", "1"],
            ),
            (
                Link(L::Pr2),
                &["inner", "inboard", "rocker", "bellcrank", "2"],
            ),
        ],
    },
    Member {
        words: &[
            "damper",
            "shock",
            "spring",
            "coilover",
            "coil over",
            "strut",
            "dm",
        ],
        ends: &[
            (
                Link(L::Dm1),
                &["rocker", "bellcrank", "outer", "outboard", "arm", "1"],
            ),
            (
                Link(L::Dm2),
                &["chassis", "frame", "body", "inner", "inboard", "2"],
            ),
        ],
    },
    Member {
        words: &["rocker", "bellcrank", "bell crank", "rkp", "rka", "rk"],
        ends: &[
            (
                Link(L::Rkp),
                &["rkp", "pivot", "centre", "center", "bearing", "1"],
            ),
            (Link(L::Rka), &["rka", "axis", "2"]),
        ],
    },
    Member {
        words: &[
            "wheel centre",
            "wheel center",
            "hub centre",
            "hub center",
            "wc",
            "wcn",
        ],
        ends: &[(Hard(H::Wcn), &[])],
    },
    Member {
        words: &["spin", "spn", "spindle", "axle point", "hub axis"],
        ends: &[(Hard(H::Spn), &[])],
    },
    Member {
        words: &["uca", "uwb", "ubj", "upper", "top"],
        ends: &[
            (
                Hard(H::Uca1),
                &["1", "front", "fore", "forward", "fwd", "f", "leading"],
            ),
            (Hard(H::Uca2), &["2", "rear", "aft", "back", "trailing"]),
            (Hard(H::Uca3), OUTER),
        ],
    },
    Member {
        words: &["lca", "lwb", "lbj", "lower", "bottom"],
        ends: &[
            (
                Hard(H::Lca1),
                &["1", "front", "fore", "forward", "fwd", "f", "leading"],
            ),
            (Hard(H::Lca2), &["2", "rear", "aft", "back", "trailing"]),
            (Hard(H::Lca3), OUTER),
        ],
    },
];

/// The point a CAD or spreadsheet name stands for, if it matches one (see the module docs).
///
/// ```
/// use hardpoint_cad::names::match_name;
/// use hardpoint_kinematics::{Hardpoint, LinkPoint};
/// use hardpoint_cad::PointId::{Hard, Link};
/// assert_eq!(match_name("Lower Wishbone Front"), Some(Hard(Hardpoint::Lca1)));
/// assert_eq!(match_name("FL_UBJ"), Some(Hard(Hardpoint::Uca3)));
/// assert_eq!(match_name("toeLinkOuter"), Some(Hard(Hardpoint::Tr2)));
/// assert_eq!(match_name("pushrod rocker end"), Some(Link(LinkPoint::Pr2)));
/// assert_eq!(match_name("lower wishbone inner"), None); // front or rear?
/// ```
pub fn match_name(name: &str) -> Option<PointId> {
    if let Some(p) = PointId::exact(name) {
        return Some(p);
    }
    let mut w: Vec<String> = words(name)
        .into_iter()
        .filter(|w| !SIDE.contains(&w.as_str()))
        .collect();
    // Two front/rear words: the first names the axle.
    let fore_aft = |w: &String| FRONT.contains(&w.as_str()) || REAR.contains(&w.as_str());
    if w.iter().filter(|x| fore_aft(x)).count() >= 2
        && let Some(i) = w.iter().position(fore_aft)
    {
        w.remove(i);
    }
    let member = MEMBERS.iter().find(|m| has_any(&w, m.words))?;
    if let [(only, [])] = member.ends {
        return Some(*only);
    }
    let mut found = member.ends.iter().filter(|(_, e)| has_any(&w, e));
    // Codes that carry their digit (`LCA1`, `tr2`) are split into code and digit; the code
    // itself may also be an end word (`RKP`). Exactly one end must fit.
    match (found.next(), found.next()) {
        (Some((p, _)), None) => Some(*p),
        _ => None,
    }
}

/// Up to three points whose aliases are nearest to `name` (by normalised Levenshtein
/// distance between word lists), best first, each with the alias that came nearest.
///
/// ```
/// use hardpoint_cad::names::suggest;
/// let s = suggest("lowr wishbon frnt");
/// assert_eq!(s[0].0.name(), "LCA1");
/// ```
pub fn suggest(name: &str) -> Vec<(PointId, &'static str)> {
    let key = words(name).join(" ");
    let mut best: Vec<(f64, PointId, &'static str)> = Vec::new();
    for (point, list) in ALIASES {
        let Some(id) = PointId::exact(point) else {
            continue;
        };
        let candidates = std::iter::once(*point).chain(list.split(", "));
        let scored = candidates
            .map(|alias| {
                let a = words(alias).join(" ");
                (strsim::normalized_levenshtein(&key, &a), alias)
            })
            .max_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((score, alias)) = scored {
            best.push((score, id, alias));
        }
    }
    best.sort_by(|a, b| b.0.total_cmp(&a.0));
    best.into_iter().take(3).map(|(_, p, a)| (p, a)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_alias_matches_its_point() {
        for (point, list) in ALIASES {
            for alias in std::iter::once(*point).chain(list.split(", ")) {
                assert_eq!(
                    match_name(alias).map(PointId::name),
                    Some(*point),
                    "alias `{alias}`"
                );
            }
        }
    }

    /// The alias tables of the crate docs and the README are [`ALIASES`].
    #[test]
    fn the_documented_alias_tables_are_the_aliases() {
        let want: Vec<String> = ALIASES
            .iter()
            .map(|(p, list)| format!("| {p} | {list} |"))
            .collect();
        for (doc, prefix) in [
            (include_str!("lib.rs"), "//! | "),
            (include_str!("../README.md"), "| "),
        ] {
            let rows: Vec<String> = doc
                .lines()
                .filter_map(|l| l.strip_prefix(prefix))
                .filter(|l| {
                    ALIASES
                        .iter()
                        .any(|(p, _)| l.starts_with(&format!("{p} |")))
                })
                .map(|l| format!("| {l}"))
                .collect();
            assert_eq!(rows, want);
        }
    }

    #[test]
    fn every_point_has_aliases_and_exact_names() {
        for p in PointId::all() {
            assert!(ALIASES.iter().any(|(n, _)| *n == p.name()), "{p}");
            assert_eq!(match_name(&p.name().to_lowercase()), Some(p));
        }
    }

    #[test]
    fn side_and_axle_words_are_ignored() {
        let lca1 = Some(Hard(H::Lca1));
        assert_eq!(match_name("Left lower wishbone front"), lca1);
        assert_eq!(match_name("RR_LCA_F"), lca1);
        assert_eq!(match_name("rear LCA front"), lca1);
        assert_eq!(match_name("front LCA rear"), Some(Hard(H::Lca2)));
    }

    #[test]
    fn ambiguous_and_unknown_names_do_not_match() {
        for n in [
            "wishbone front",
            "lower inner",
            "rocker",
            "origin",
            "tie rod",
            "",
        ] {
            assert_eq!(match_name(n), None, "`{n}`");
        }
    }
}
