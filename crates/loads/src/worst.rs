//! The worst case of each member: its smallest safety factor over a set of cases, and the
//! pass or fail of that factor against [`TARGET_FACTOR`].

use crate::strength::{Factor, TARGET_FACTOR};
use crate::{CaseResult, Member};

/// One member's smallest safety factor over the cases.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Worst {
    /// The member.
    pub member: Member,
    /// Its smallest factor (dimensionless: yield, buckling or rated, whichever is least).
    pub factor: f64,
    /// Which factor it is.
    pub kind: Factor,
    /// The index of the case it occurs in (the first such case on a tie).
    pub case: usize,
}

impl Worst {
    /// Whether the factor reaches [`TARGET_FACTOR`].
    pub fn passes(&self) -> bool {
        self.factor >= TARGET_FACTOR
    }
}

/// Each member's smallest factor over `results` (`None` for a case without a result, which
/// is skipped but keeps its index), in [`Member::ALL`] order; members without a factor in any
/// case are left out.
pub fn worst<'a>(results: impl IntoIterator<Item = Option<&'a CaseResult>>) -> Vec<Worst> {
    let mut out: Vec<Worst> = vec![];
    for (i, r) in results.into_iter().enumerate() {
        let Some(r) = r else { continue };
        for (m, s) in &r.safety {
            let Some((kind, factor)) = s.governing() else {
                continue;
            };
            let w = Worst {
                member: *m,
                factor,
                kind,
                case: i,
            };
            match out.iter_mut().find(|w| w.member == *m) {
                Some(old) if factor < old.factor => *old = w,
                Some(_) => {}
                None => out.push(w),
            }
        }
    }
    out.sort_by_key(|w| Member::ALL.iter().position(|m| *m == w.member));
    out
}
