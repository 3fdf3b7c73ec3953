//! The hard constraints `g ≥ 0` of a problem's limits, and their values for a design.

use super::{FEASIBILITY_TOL, padded};
use hardpoint_simd::Isa;
use hardpoint_simd::lanes::{FourLanes, Lane4};

/// One hard constraint `g ≥ 0` from the limits of a term.
///
/// A two-sided limit `[lo, hi]` is the single constraint `1 − |v − mid| / half ≥ 0` (mid and
/// half-width of the band), which holds exactly when both limits do: half as many constraints
/// for the optimiser to model, and the kink at `mid` lies where the constraint is inactive.
/// A one-sided limit is `±(v − bound) / scale ≥ 0` with the term's width as scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Limit {
    Band { term: usize, mid: f64, half: f64 },
    Lower { term: usize, bound: f64, scale: f64 },
    Upper { term: usize, bound: f64, scale: f64 },
}

impl Limit {
    /// The violation in the characteristic's unit for a scaled constraint value.
    #[inline]
    pub(super) fn violation(&self, g: f64) -> f64 {
        let unit = match *self {
            Limit::Band { half, .. } => half,
            Limit::Lower { scale, .. } | Limit::Upper { scale, .. } => scale,
        };
        (-g * unit).max(0.0)
    }

    /// Bands 0, lower limits 1, upper limits 2: the order of the constraints.
    pub(super) fn kind(&self) -> u8 {
        match self {
            Limit::Band { .. } => 0,
            Limit::Lower { .. } => 1,
            Limit::Upper { .. } => 2,
        }
    }

    pub(super) fn term(&self) -> usize {
        match *self {
            Limit::Band { term, .. } | Limit::Lower { term, .. } | Limit::Upper { term, .. } => {
                term
            }
        }
    }

    /// The bound a value violates, if it violates one.
    pub(super) fn violated_bound(&self, v: f64) -> Option<f64> {
        match *self {
            Limit::Band { mid, half, .. } => {
                if v < mid - half - FEASIBILITY_TOL {
                    Some(mid - half)
                } else if v > mid + half + FEASIBILITY_TOL {
                    Some(mid + half)
                } else {
                    None
                }
            }
            Limit::Lower { bound, .. } => (v < bound - FEASIBILITY_TOL).then_some(bound),
            Limit::Upper { bound, .. } => (v > bound + FEASIBILITY_TOL).then_some(bound),
        }
    }
}

/// The constraints prepared for slot values: the bands are the first slots (see
/// `SuspensionProblem::slot_term`), four at a time; the one-sided limits one by one.
#[derive(Clone, Debug)]
pub(super) struct Constraints {
    /// Number of bands.
    bands: usize,
    /// Centre and reciprocal half-width of the bands, four slots per block (zeros beyond).
    band_blocks: Vec<([f64; 4], [f64; 4])>,
    /// `(slot, bound, 1 / scale)` of the lower and of the upper limits.
    lower: Vec<(usize, f64, f64)>,
    upper: Vec<(usize, f64, f64)>,
}

impl Constraints {
    /// The constraints of `limits` (sorted by [`Limit::kind`], the bands' terms in the
    /// first slots in their order), with `term_slot` the slot of each term.
    pub(super) fn new(limits: &[Limit], term_slot: &[usize]) -> Self {
        let (mut mid, mut inv) = (Vec::new(), Vec::new());
        let (mut lower, mut upper) = (Vec::new(), Vec::new());
        for l in limits {
            match *l {
                Limit::Band { term, mid: m, half } => {
                    debug_assert_eq!(term_slot[term], mid.len(), "the bands are the first slots");
                    mid.push(m);
                    inv.push(1.0 / half);
                }
                Limit::Lower { term, bound, scale } => {
                    lower.push((term_slot[term], bound, 1.0 / scale))
                }
                Limit::Upper { term, bound, scale } => {
                    upper.push((term_slot[term], bound, 1.0 / scale))
                }
            }
        }
        let bands = mid.len();
        mid.resize(padded(bands), 0.0);
        inv.resize(mid.len(), 0.0);
        let four = |v: &[f64]| [v[0], v[1], v[2], v[3]];
        Constraints {
            bands,
            band_blocks: mid
                .chunks_exact(4)
                .zip(inv.chunks_exact(4))
                .map(|(m, i)| (four(m), four(i)))
                .collect(),
            lower,
            upper,
        }
    }

    /// The scaled constraint value of each limit, in the order of the limits, for the slot
    /// values `slots` (padded to whole blocks of four), in the instruction set `isa` (the
    /// same bits in every one): `1 − |v − mid| / half` for a band, `±(v − bound) / scale`
    /// for a one-sided limit, the divisions as products with the prepared reciprocals. The
    /// one definition of the constraints, for the optimiser and the reports.
    #[inline(always)]
    pub(super) fn write(&self, slots: &[f64], g: &mut [f64], isa: Isa) {
        let (gb, rest) = g.split_at_mut(self.bands);
        let (gl, gu) = rest.split_at_mut(self.lower.len());
        let v = &slots[..4 * self.band_blocks.len()];
        /// The bands of whole blocks in four lanes, and the block of the rest.
        struct Four<'a>(&'a [([f64; 4], [f64; 4])], &'a [f64], &'a mut [f64]);
        impl FourLanes for Four<'_> {
            type Output = ();
            #[inline(always)]
            fn run<Q: Lane4>(self) {
                let Four(blocks, v, gb) = self;
                let i = gb.len() / 4;
                let mut out = gb.chunks_exact_mut(4);
                for (i, ((mid, inv), o)) in blocks.iter().zip(&mut out).enumerate() {
                    let x = Q::from_array([v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]]);
                    let d = (x - Q::from_array(*mid)).abs();
                    o.copy_from_slice(&(Q::splat(1.0) - d * Q::from_array(*inv)).to_array());
                }
                let tail = out.into_remainder();
                if !tail.is_empty() {
                    let (mid, inv) = &blocks[i];
                    let x = Q::from_array([v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]]);
                    let d = (x - Q::from_array(*mid)).abs();
                    let r = (Q::splat(1.0) - d * Q::from_array(*inv)).to_array();
                    tail.copy_from_slice(&r[..tail.len()]);
                }
            }
        }
        isa.four_lanes(Four(&self.band_blocks, v, gb));
        for (gi, &(s, bound, inv)) in gl.iter_mut().zip(&self.lower) {
            *gi = (slots[s] - bound) * inv;
        }
        for (gi, &(s, bound, inv)) in gu.iter_mut().zip(&self.upper) {
            *gi = (bound - slots[s]) * inv;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The prepared constraints, in the order of `limits`: bands first (five: a block and a
    /// part of one), then lower, then upper limits, each the scaled distance from its
    /// bound(s).
    #[test]
    fn constraints_are_the_limits() {
        let mut limits = vec![
            Limit::Upper {
                term: 2,
                bound: 3.0,
                scale: 0.5,
            },
            Limit::Band {
                term: 0,
                mid: 1.0,
                half: 0.25,
            },
            Limit::Lower {
                term: 1,
                bound: -2.0,
                scale: 0.3,
            },
            Limit::Band {
                term: 2,
                mid: 2.0,
                half: 4.0,
            },
        ];
        // Bands at terms 3 to 5 too.
        for term in 3..6 {
            limits.push(Limit::Band {
                term,
                mid: term as f64,
                half: 0.5,
            });
        }
        limits.sort_by_key(Limit::kind);
        // Slots: the bands' terms 0, 2, 3, 4, 5, then term 1.
        let term_slot = [0, 5, 1, 2, 3, 4];
        let c = Constraints::new(&limits, &term_slot);
        let slots = [1.1, 3.7, 3.2, 4.0, 4.6, -2.5, 0.0, 0.0];
        let mut g = vec![0.0; limits.len()];
        c.write(&slots, &mut g, Isa::Baseline);
        let mut g4 = vec![0.0; limits.len()];
        c.write(&slots, &mut g4, Isa::Avx2Fma);
        assert_eq!(g, g4, "four lanes, the same bits");
        // By hand: bands at terms 0, 2, 3, 4, 5, the lower limit of term 1, the upper of
        // term 2.
        let want = [
            1.0 - (1.1f64 - 1.0).abs() / 0.25,
            1.0 - (3.7f64 - 2.0).abs() / 4.0,
            1.0 - (3.2f64 - 3.0).abs() / 0.5,
            1.0,
            1.0 - (4.6f64 - 5.0).abs() / 0.5,
            (-2.5 - -2.0) / 0.3,
            (3.0 - 3.7) / 0.5,
        ];
        assert_eq!(g.len(), want.len());
        for (gi, w) in g.iter().zip(want) {
            assert!((gi - w).abs() < 1e-14, "{gi} vs {w}");
        }
    }
}
