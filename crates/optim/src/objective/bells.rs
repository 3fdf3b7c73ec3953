//! The bell-shaped objective terms (thesis eq. 164), one by one and four slots at a time.

use hardpoint_simd::Isa;
use hardpoint_simd::lanes::{FourLanes, Lane4, math};

/// One bell-shaped objective term `exp(−|x − t|^k / m)` (thesis eq. 164).
///
/// ```
/// use hardpoint_optim::bell;
/// assert_eq!(bell(2.0, 2.0, 0.5, 1.0), 1.0);
/// assert!((bell(3.0, 2.0, 0.5, 2.0) - (-2.0f64).exp()).abs() < 1e-15);
/// ```
#[inline]
pub fn bell(x: f64, target: f64, width: f64, flatness: f64) -> f64 {
    Bell::new(target, width, flatness).at(x)
}

/// A bell-shaped term with its constants prepared: the flatness as an integer power where it
/// is one (the usual case), and the reciprocal width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Bell {
    target: f64,
    inv_width: f64,
    power: Power,
}

/// Largest flatness taken as an integer power (its binary digits: [`POWER_BITS`]).
pub(super) const MAX_INT_POWER: u32 = 16;

/// Binary digits of the integer powers up to [`MAX_INT_POWER`].
pub(super) const POWER_BITS: usize = 5;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Power {
    Int(u32),
    Real(f64),
}

impl Power {
    /// `d^k` (`d ≥ 0`). An integer power is the product of the squarings `d^(2^j)` of its
    /// binary digits, in increasing `j` (`d³ = d · d²`, `d⁴ = (d²)²`, `d⁵ = d · d⁴`): the
    /// definition [`Bells::sum`] computes four lanes at a time, bit for bit.
    #[inline]
    fn of(self, d: f64) -> f64 {
        match self {
            Power::Int(k) => {
                let mut p = if k & 1 == 1 { d } else { 1.0 };
                let (mut sq, mut rest) = (d, k >> 1);
                while rest != 0 {
                    sq = sq * sq;
                    if rest & 1 == 1 {
                        p *= sq;
                    }
                    rest >>= 1;
                }
                p
            }
            Power::Real(k) => d.powf(k),
        }
    }
}

impl Bell {
    pub(super) fn new(target: f64, width: f64, flatness: f64) -> Self {
        let power = if flatness.fract() == 0.0 && (1.0..=MAX_INT_POWER as f64).contains(&flatness) {
            Power::Int(flatness as u32)
        } else {
            Power::Real(flatness)
        };
        Bell {
            target,
            inv_width: 1.0 / width,
            power,
        }
    }

    /// The bell's value at `x`, `exp(self.exponent(x))`.
    #[inline]
    pub(super) fn at(&self, x: f64) -> f64 {
        math::exp(self.exponent(x))
    }

    /// `−|x − t|^k / m`, as `|x − t|^k · (−1/m)`.
    #[inline]
    fn exponent(&self, x: f64) -> f64 {
        self.power.of((x - self.target).abs()) * -self.inv_width
    }
}

/// Four slots' bells: targets, `−1/width`, weights and, for each binary digit `j` of the
/// integer powers, the mask of the lanes whose power has it and 1 in the others (the factor
/// `d^(2^j)` of a lane is `(d^(2^j) & mask) | fill`: itself or 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct BellBlock {
    target: [f64; 4],
    neg_inv_width: [f64; 4],
    weight: [f64; 4],
    digit: [([f64; 4], [f64; 4]); POWER_BITS],
}

/// The weighted bells of every slot, four slots at a time: in the four lanes of one AVX
/// register where the processor has them ([`Isa::four_lanes`]), else as two pairs with one
/// accumulator each, so that both add the same numbers in the same order.
///
/// A slot whose bell has an integer power is a lane of `blocks`; the others (no bell: no
/// target or no weight; or a power that is not an integer of 1 to 16) are lanes of weight 0
/// there (and power 1, target 0, width ∞: an exponent of −0, a bell of 1, times 0), and the
/// non-integer powers are summed one by one from `other`.
#[derive(Clone, Debug)]
pub(super) struct Bells {
    blocks: Vec<BellBlock>,
    /// Binary digits of the largest integer power among the lanes.
    digits: usize,
    /// `(slot, weight, bell)` of the bells of a power that is not an integer of 1 to 16.
    other: Vec<(usize, f64, Bell)>,
}

impl Bells {
    /// The bells `(slot, weight, bell)` of `n` slots (at most one per slot).
    pub(super) fn new(n: usize, bells: Vec<(usize, f64, Bell)>) -> Self {
        let lanes = 4 * n.div_ceil(4);
        let (mut target, mut neg_inv_width, mut weight) =
            (vec![0.0; lanes], vec![-0.0; lanes], vec![0.0; lanes]);
        let mut powers = vec![1; lanes];
        let (mut digits, mut other) = (1, Vec::new());
        for (s, w, b) in bells {
            let Power::Int(k) = b.power else {
                other.push((s, w, b));
                continue;
            };
            (target[s], neg_inv_width[s], weight[s], powers[s]) = (b.target, -b.inv_width, w, k);
            digits = digits.max(32 - k.leading_zeros() as usize);
        }
        let four = |v: &[f64], i: usize| std::array::from_fn(|l| v[4 * i + l]);
        Bells {
            blocks: (0..lanes / 4)
                .map(|i| BellBlock {
                    target: four(&target, i),
                    neg_inv_width: four(&neg_inv_width, i),
                    weight: four(&weight, i),
                    digit: std::array::from_fn(|j| {
                        let has: [bool; 4] =
                            std::array::from_fn(|l| powers[4 * i + l] >> j & 1 == 1);
                        let mask = has.map(|h| f64::from_bits(if h { u64::MAX } else { 0 }));
                        (mask, has.map(|h| if h { 0.0 } else { 1.0 }))
                    }),
                })
                .collect(),
            digits,
            other,
        }
    }

    /// `Σ w · bell(slots[s])` over the slots' bells, each bell as [`Bell::at`] computes it,
    /// in the instruction set `isa` (the same bits in every one): four slots at a time
    /// (`slots.len()` a multiple of four, at least the slots; beyond the last slot any
    /// finite values), lane `l`'s terms added in lane `l`, the lanes' sums added as
    /// `(l0 + l1) + (l2 + l3)`, then the bells of non-integer power one by one.
    #[inline(always)]
    pub(super) fn sum(&self, slots: &[f64], isa: Isa) -> f64 {
        // The number of digits known to the loop: no loop over them.
        let lanes = match self.digits {
            1 => self.sum_digits::<1>(slots, isa),
            2 => self.sum_digits::<2>(slots, isa),
            3 => self.sum_digits::<3>(slots, isa),
            4 => self.sum_digits::<4>(slots, isa),
            _ => self.sum_digits::<POWER_BITS>(slots, isa),
        };
        let mut total = lanes;
        for &(s, w, b) in &self.other {
            total += w * b.at(slots[s]);
        }
        total
    }

    /// The lanes' part of [`Bells::sum`] with `D == self.digits`.
    #[inline(always)]
    fn sum_digits<const D: usize>(&self, slots: &[f64], isa: Isa) -> f64 {
        let slots = &slots[..4 * self.blocks.len()];
        /// The blocks in four lanes.
        struct Four<'a, const D: usize>(&'a [BellBlock], &'a [f64]);
        impl<const D: usize> FourLanes for Four<'_, D> {
            type Output = f64;
            #[inline(always)]
            fn run<Q: Lane4>(self) -> f64 {
                let Four(blocks, slots) = self;
                let mut acc = Q::splat(0.0);
                for (i, b) in blocks.iter().enumerate() {
                    let v = [
                        slots[4 * i],
                        slots[4 * i + 1],
                        slots[4 * i + 2],
                        slots[4 * i + 3],
                    ];
                    let d = (Q::from_array(v) - Q::from_array(b.target)).abs();
                    // d^k as `Power::of`: the squarings of the digits the lane's power has.
                    let (mask, fill) = b.digit[0];
                    let mut p = d.bitand(Q::from_array(mask)).bitor(Q::from_array(fill));
                    let mut sq = d;
                    for &(mask, fill) in &b.digit[1..D] {
                        sq = sq * sq;
                        p = p * sq.bitand(Q::from_array(mask)).bitor(Q::from_array(fill));
                    }
                    let z = p * Q::from_array(b.neg_inv_width);
                    acc = acc + Q::from_array(b.weight) * math::exp(z);
                }
                let a = acc.to_array();
                (a[0] + a[1]) + (a[2] + a[3])
            }
        }
        isa.four_lanes(Four::<D>(&self.blocks, slots))
    }
}

#[cfg(test)]
mod tests {
    use super::super::{SCRATCH, padded};
    use super::*;

    /// The grouped bells sum to the term-by-term sum of `bell`, whatever the powers.
    #[test]
    fn grouped_bells_sum_the_terms() {
        let flatness = [1.0, 5.0, 2.0, 3.0, 2.5, 4.0, 1.0, 16.0, 2.0, 0.5];
        let bells: Vec<_> = flatness
            .iter()
            .enumerate()
            .map(|(k, &f)| (k, 0.1 * (k + 1) as f64, Bell::new(0.3 * k as f64, 0.7, f)))
            .collect();
        let mut values: Vec<f64> = (0..flatness.len()).map(|k| 0.25 * k as f64 + 0.1).collect();
        let direct: f64 = bells
            .iter()
            .map(|(k, w, b)| w * bell(values[*k], b.target, 1.0 / b.inv_width, flatness[*k]))
            .sum();
        values.resize(12, 0.0);
        let b = Bells::new(flatness.len(), bells);
        let grouped = b.sum(&values, Isa::Baseline);
        assert!((grouped - direct).abs() < 1e-15, "{grouped} vs {direct}");
        assert!(grouped > 0.1, "the bells are not all zero: {grouped}");
        assert_eq!(
            b.sum(&values, Isa::Avx2Fma),
            grouped,
            "four lanes, the same bits"
        );
    }

    /// A bell alone in any lane of a block, with the other lanes' powers anything: exactly
    /// `w · bell(x)` in four lanes of either instruction set (their powers are `Power::of`
    /// bit for bit), for every integer power, and `Power::of` is `d^k` to within rounding.
    #[test]
    fn one_bell_in_four_lanes_is_the_bell() {
        let xs = [0.0, 0.37, 1.0, 1.9, 3.25, 12.5, 250.0];
        for k in 1..=MAX_INT_POWER {
            for (i, &x) in xs.iter().enumerate() {
                let d = (x - 0.3f64).abs();
                let p = Power::Int(k).of(d);
                assert!(
                    (p - d.powi(k as i32)).abs() <= 1e-15 * k as f64 * p,
                    "{d}^{k}"
                );
                let lane = i % 4;
                // Neighbours of other powers and no weight.
                let mut bells: Vec<_> = (0..4)
                    .filter(|&l| l != lane)
                    .map(|l| (l, 0.0, Bell::new(1.0, 2.0, (l + 2) as f64)))
                    .collect();
                bells.push((lane, 0.7, Bell::new(0.3, 2.5, k as f64)));
                let mut slots = [0.5; 4];
                slots[lane] = x;
                let b = Bells::new(4, bells);
                for isa in [Isa::Baseline, Isa::Avx2Fma] {
                    let sum = b.sum(&slots, isa);
                    assert_eq!(sum, 0.7 * bell(x, 0.3, 2.5, k as f64), "power {k}, x {x}");
                }
            }
        }
        assert_eq!(Power::Int(3).of(1.1), 1.1 * (1.1 * 1.1));
        assert_eq!(Power::Int(4).of(1.1), (1.1 * 1.1) * (1.1 * 1.1));
    }

    /// More bells than the stack buffer holds (the heap path), a number that leaves the last
    /// block of four part empty, and exponents beyond `exp`'s fast range: still the sum of
    /// `bell` term by term, in both instruction sets.
    #[test]
    fn many_bells_sum_the_terms() {
        let n = SCRATCH + 9;
        let bells: Vec<_> = (0..n)
            .map(|k| {
                (
                    k,
                    1.0 + k as f64,
                    Bell::new(0.0, 0.5, [1.0, 2.0, 3.5][k % 3]),
                )
            })
            .collect();
        // Values from 0 to 40: exponents down to −40^3.5 / 0.5, far below −708.
        let mut values: Vec<f64> = (0..n).map(|k| k as f64).collect();
        let direct: f64 = bells.iter().map(|(k, w, b)| w * b.at(values[*k])).sum();
        values.resize(padded(n), 0.0);
        let b = Bells::new(n, bells);
        let grouped = b.sum(&values, Isa::Baseline);
        assert_eq!(
            b.sum(&values, Isa::Avx2Fma),
            grouped,
            "four lanes, the same bits"
        );
        assert!(
            (grouped - direct).abs() <= 1e-15 * direct,
            "{grouped} vs {direct}"
        );
        assert!(direct > 1.0, "{direct}");
    }
}
