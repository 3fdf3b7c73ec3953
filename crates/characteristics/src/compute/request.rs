//! What [`Context::roll3_values`] computes: the slots of a [`Roll3Request`], the groups of
//! characteristics they need, and where each value stands in the table of the three positions.

use super::*;

/// Groups of characteristics that are computed together: what [`Context::eval_lanes`] skips
/// when a caller does not need them (their fields are then zero).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub(super) struct Groups(pub(super) u16);

impl Groups {
    pub(super) const CAMBER: u16 = 1;
    pub(super) const CAMBER_BODY: u16 = 1 << 1;
    pub(super) const TOE: u16 = 1 << 2;
    pub(super) const CASTER: u16 = 1 << 3;
    pub(super) const KINGPIN: u16 = 1 << 4;
    /// Kingpin axis ∩ ground: caster trail, scrub radius.
    pub(super) const GROUND_POINT: u16 = 1 << 5;
    pub(super) const OFFSET: u16 = 1 << 6;
    /// Front view: roll centre, front-view swing arm (the arm planes of both wheels).
    pub(super) const FRONT: u16 = 1 << 7;
    /// Side view: anti-features, side-view swing arm (the arm planes of this wheel).
    pub(super) const SIDE: u16 = 1 << 8;
    pub(super) const ALL: Groups = Groups((1 << 9) - 1);

    #[inline(always)]
    pub(super) fn has(self, group: u16) -> bool {
        self.0 & group != 0
    }

    /// Whether the arm planes are needed.
    pub(super) fn planes(self) -> bool {
        self.has(Groups::FRONT | Groups::SIDE)
    }

    /// The group a characteristic is computed in (none: it is always computed).
    pub(super) fn of(c: Characteristic) -> Groups {
        use Characteristic::*;
        Groups(match c {
            Camber => Groups::CAMBER,
            CamberBody => Groups::CAMBER_BODY,
            Toe => Groups::TOE,
            Caster => Groups::CASTER,
            Kingpin => Groups::KINGPIN,
            CasterTrail | ScrubRadius => Groups::GROUND_POINT,
            KingpinOffset => Groups::OFFSET,
            RollCentreHeight | RollCentreLateral | FvsaLength | FvsaHeight => Groups::FRONT,
            AntiDrive | AntiBrake | SvsaLength | SvsaHeight => Groups::SIDE,
            HalfTrackChange | WheelbaseChange | Lca3FreeRadius | Uca3FreeRadius | Tr2FreeRadius
            | Lca3WcnDistance | Uca3WcnDistance | Tr2WcnDistance | WheelCentreTravel
            | Lca3Travel => 0,
        })
    }
}

/// One of the three positions of [`Context::roll3`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Roll3Position {
    /// −travel.
    Down,
    /// The reference (travel 0).
    Reference,
    /// +travel.
    Up,
}

impl Roll3Position {
    /// The three positions in the order of [`Context::roll3`].
    pub const ALL: [Roll3Position; 3] = [
        Roll3Position::Down,
        Roll3Position::Reference,
        Roll3Position::Up,
    ];

    pub(super) fn index(self) -> usize {
        self as usize
    }
}

/// Which characteristics [`Context::roll3_values`] computes: one output slot per
/// `(position, characteristic)`, in the order given. Everything else is skipped.
///
/// ```
/// use hardpoint_characteristics::{Characteristic, Roll3Position, Roll3Request};
/// let r = Roll3Request::new([
///     (Roll3Position::Down, Characteristic::Camber),
///     (Roll3Position::Reference, Characteristic::Caster),
/// ]);
/// assert_eq!(r.len(), 2);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Roll3Request {
    pub(super) slots: Vec<(Roll3Position, Characteristic)>,
    /// The entry of the table of every slot, in slot order (see [`Context::roll3_values`]),
    /// four at a time (the last block padded with entry 0), for lanes that need no per-lane
    /// decision.
    pub(super) all4: Vec<[u32; 4]>,
    /// `(slot, entry of the table)` of the slots with a plain value or a constant, and the
    /// other slots: for lanes that do need per-lane decisions.
    pub(super) flat: Vec<(usize, usize)>,
    pub(super) other: Vec<(usize, Roll3Position, Characteristic)>,
    /// The groups needed at down, reference, up.
    pub(super) groups: [Groups; 3],
}

/// Number of [`Raw::plain`] values.
pub(super) const PLAIN: usize = 12;

/// Number of [`Raw::table`] values: the plain ones, then eight that need a per-lane decision
/// in general.
pub(super) const TABLE: usize = PLAIN + 8;

/// Entries of the table of [`Context::roll3_values`]: [`TABLE`] rows of four lanes (down,
/// up, reference, unused), then the six constants `free` and `depth`.
pub(super) const TABLE_LEN: usize = 4 * TABLE + 6;

/// The index of `c` among [`Raw::table`] (from [`PLAIN`] on where it needs a per-lane
/// decision in general).
pub(super) fn table_index(c: Characteristic) -> Option<usize> {
    use Characteristic::*;
    Some(match c {
        RollCentreHeight => PLAIN,
        RollCentreLateral => PLAIN + 1,
        AntiDrive => PLAIN + 2,
        AntiBrake => PLAIN + 3,
        FvsaLength => PLAIN + 4,
        FvsaHeight => PLAIN + 5,
        SvsaLength => PLAIN + 6,
        SvsaHeight => PLAIN + 7,
        _ => return plain_index(c).filter(|&k| k < PLAIN),
    })
}

/// The entry of `(p, c)` in the table of [`Context::roll3_values`], and whether it is a
/// plain value or a constant.
pub(super) fn table_entry(p: Roll3Position, c: Characteristic) -> (usize, bool) {
    if let Some(j) = plain_index(c).filter(|&j| j >= PLAIN) {
        return (4 * TABLE + (j - PLAIN), true);
    }
    let k = table_index(c).expect("every characteristic is in the table");
    let lane = match p {
        Roll3Position::Down => 0,
        Roll3Position::Up => 1,
        Roll3Position::Reference => 2,
    };
    (4 * k + lane, k < PLAIN)
}

/// The index of `c` among [`Raw::plain`], or among the six constants `free` and `depth`
/// (from [`PLAIN`] on), if it is one of them.
pub(super) fn plain_index(c: Characteristic) -> Option<usize> {
    use Characteristic::*;
    Some(match c {
        Camber => 0,
        Toe => 1,
        Caster => 2,
        Kingpin => 3,
        CamberBody => 4,
        CasterTrail => 5,
        ScrubRadius => 6,
        KingpinOffset => 7,
        HalfTrackChange => 8,
        WheelbaseChange => 9,
        WheelCentreTravel => 10,
        Lca3Travel => 11,
        Lca3FreeRadius => PLAIN,
        Uca3FreeRadius => PLAIN + 1,
        Tr2FreeRadius => PLAIN + 2,
        Lca3WcnDistance => PLAIN + 3,
        Uca3WcnDistance => PLAIN + 4,
        Tr2WcnDistance => PLAIN + 5,
        _ => return None,
    })
}

impl Roll3Request {
    /// A request for these `(position, characteristic)` slots.
    pub fn new(slots: impl IntoIterator<Item = (Roll3Position, Characteristic)>) -> Self {
        let slots: Vec<_> = slots.into_iter().collect();
        let mut groups = [Groups::default(); 3];
        for &(p, c) in &slots {
            groups[p.index()].0 |= Groups::of(c).0;
        }
        let (mut all, mut flat, mut other) = (Vec::new(), Vec::new(), Vec::new());
        for (slot, &(p, c)) in slots.iter().enumerate() {
            let (entry, plain) = table_entry(p, c);
            all.push(entry);
            if plain {
                flat.push((slot, entry));
            } else {
                other.push((slot, p, c));
            }
        }
        let all4: Vec<[u32; 4]> = all
            .chunks(4)
            .map(|c| std::array::from_fn(|k| c.get(k).map_or(0, |&e| e as u32)))
            .collect();
        Roll3Request {
            slots,
            all4,
            flat,
            other,
            groups,
        }
    }

    /// The slots, in output order.
    pub fn slots(&self) -> &[(Roll3Position, Characteristic)] {
        &self.slots
    }

    /// The number of slots.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Whether there are no slots.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }
}
