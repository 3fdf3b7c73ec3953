//! A design's free coordinates placed into the corner-frame hardpoints, four at a time.

use hardpoint_kinematics::Hardpoints;
use hardpoint_simd::lanes::{FourLanes, Lane4};

/// Four of the 30 corner-frame coordinates of a design: each either its base value or
/// `x[idx] · sign` for the free coordinate `idx` of the design vector `x`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct CoordBlock {
    /// The design-vector index of each free lane (0 in the others, read and discarded).
    idx: [u32; 4],
    /// Every bit set in the free lanes, none in the others.
    free: [f64; 4],
    /// The sign into the corner frame of each free lane.
    sign: [f64; 4],
    /// The base value of each fixed lane, zero bits in the free ones.
    base: [f64; 4],
}

impl CoordBlock {
    /// The blocks of the coordinates `base` with the free ones `var_slots` (`(coordinate,
    /// sign)` of each design variable in order; a later one wins, as in the plain loop).
    pub(super) fn blocks(base: &Hardpoints, var_slots: &[(usize, f64)]) -> Vec<CoordBlock> {
        let mut base = *base;
        let coordinates = *base.coordinates_mut();
        let mut blocks = vec![
            CoordBlock {
                idx: [0; 4],
                free: [0.0; 4],
                sign: [1.0; 4],
                base: [0.0; 4],
            };
            coordinates.len().div_ceil(4)
        ];
        for (c, &v) in coordinates.iter().enumerate() {
            blocks[c / 4].base[c % 4] = v;
        }
        for (k, &(c, sign)) in var_slots.iter().enumerate() {
            let b = &mut blocks[c / 4];
            b.idx[c % 4] = k as u32;
            b.free[c % 4] = f64::from_bits(u64::MAX);
            b.sign[c % 4] = sign;
            b.base[c % 4] = 0.0;
        }
        blocks
    }

    /// The design `x`'s coordinates into `out`, in four lanes ([`Isa::four_lanes`]); the
    /// caller makes sure `x` holds every design variable (the gathers check it, too).
    pub(super) fn place<'a>(
        blocks: &'a [CoordBlock],
        x: &'a [f64],
        out: &'a mut [f64; 30],
    ) -> impl FourLanes<Output = ()> + 'a {
        struct Place<'a>(&'a [CoordBlock], &'a [f64], &'a mut [f64; 30]);
        impl FourLanes for Place<'_> {
            type Output = ();
            #[inline(always)]
            fn run<Q: Lane4>(self) {
                let Place(blocks, x, out) = self;
                for (b, o) in blocks.iter().zip(out.chunks_mut(4)) {
                    let v = Q::gather(x, b.idx) * Q::from_array(b.sign);
                    let v = v.bitand(Q::from_array(b.free)).bitor(Q::from_array(b.base));
                    o.copy_from_slice(&v.to_array()[..o.len()]);
                }
            }
        }
        Place(blocks, x, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hardpoint_simd::Isa;

    /// The four-lane placement of a design's coordinates is the plain loop's, bit for bit,
    /// whatever the free coordinates, their order and their signs (every sign is +1 in the
    /// example problems' SAE frame, so this is where −1 is checked).
    #[test]
    fn coordinates_in_four_lanes_are_the_plain_loop() {
        let base = Hardpoints::from_arrays(std::array::from_fn(|i| {
            std::array::from_fn(|a| (10 * i + a) as f64 + 0.25)
        }));
        let mut state = 7u64;
        let mut next = move |n: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % n
        };
        for _ in 0..200 {
            // A random subset of the 30 coordinates in a random order, random signs.
            let mut coords: Vec<usize> = (0..30).collect();
            for i in (1..30).rev() {
                coords.swap(i, next(i as u64 + 1) as usize);
            }
            coords.truncate(1 + next(30) as usize);
            let slots: Vec<(usize, f64)> = coords
                .iter()
                .map(|&c| (c, if next(2) == 0 { 1.0 } else { -1.0 }))
                .collect();
            let x: Vec<f64> = (0..slots.len())
                .map(|k| next(1000) as f64 * 0.37 - k as f64)
                .collect();
            let blocks = CoordBlock::blocks(&base, &slots);
            let mut plain = base;
            for (&(c, sign), &xi) in slots.iter().zip(&x) {
                plain.coordinates_mut()[c] = xi * sign;
            }
            for isa in [Isa::Baseline, Isa::Avx2Fma] {
                let mut four = base;
                isa.four_lanes(CoordBlock::place(&blocks, &x, four.coordinates_mut()));
                let bits = |h: &mut Hardpoints| h.coordinates_mut().map(f64::to_bits);
                assert_eq!(bits(&mut four), bits(&mut plain), "{isa:?}, {slots:?}");
            }
        }
    }
}
