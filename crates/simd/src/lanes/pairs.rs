//! Four `f64` lanes as two [`F64x2`] pairs, lanes `(0, 1)` and `(2, 3)`: the type
//! [`Isa::four_lanes`] runs a [`FourLanes`] computation with where the processor has no AVX2,
//! so that every four-lane computation has one implementation, and gives the same bits on
//! every processor (each operation is the IEEE operation of each lane, as on [`F64x4`]).
//!
//! [`Isa::four_lanes`]: crate::Isa::four_lanes
//! [`FourLanes`]: super::FourLanes
//! [`F64x4`]: super::quad

use super::{F64x2, Lane, Lane4};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Four `f64` lanes in two pairs. [`Lane::swap`] exchanges the lanes of each pair, as on the
/// AVX type.
#[derive(Clone, Copy)]
pub(crate) struct F64x2x2 {
    lo: F64x2,
    hi: F64x2,
}

impl F64x2x2 {
    /// Both pairs through `f`.
    #[inline(always)]
    fn map(self, f: impl Fn(F64x2) -> F64x2) -> Self {
        F64x2x2 {
            lo: f(self.lo),
            hi: f(self.hi),
        }
    }

    /// Both pairs with `o`'s through `f`.
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(F64x2, F64x2) -> F64x2) -> Self {
        F64x2x2 {
            lo: f(self.lo, o.lo),
            hi: f(self.hi, o.hi),
        }
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident) => {
        impl $tr for F64x2x2 {
            type Output = F64x2x2;
            #[inline(always)]
            fn $f(self, o: F64x2x2) -> F64x2x2 {
                self.zip(o, F64x2::$f)
            }
        }
    };
}
binop!(Add, add);
binop!(Sub, sub);
binop!(Mul, mul);
binop!(Div, div);

impl Neg for F64x2x2 {
    type Output = F64x2x2;
    #[inline(always)]
    fn neg(self) -> F64x2x2 {
        self.map(F64x2::neg)
    }
}

impl Lane for F64x2x2 {
    const LANES: usize = 4;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        let p = F64x2::splat(x);
        F64x2x2 { lo: p, hi: p }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(Lane::sqrt)
    }
    #[inline(always)]
    fn get(self, i: usize) -> f64 {
        if i < 2 {
            self.lo.get(i)
        } else {
            self.hi.get(i - 2)
        }
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let (a, b, c) = (f(0), f(1), f(2));
        let d = f(3);
        Self::from_array([a, b, c, d])
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(Lane::abs)
    }
    #[inline(always)]
    fn any_negative_or_nan(self) -> bool {
        self.lo.any_negative_or_nan() | self.hi.any_negative_or_nan()
    }
    #[inline(always)]
    fn any_zero(self) -> bool {
        self.lo.any_zero() | self.hi.any_zero()
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        self.lo.all_finite() & self.hi.all_finite()
    }
    #[inline(always)]
    fn swap(self) -> Self {
        self.map(Lane::swap)
    }
    #[inline(always)]
    fn all_lt(self, o: Self) -> bool {
        self.lo.all_lt(o.lo) & self.hi.all_lt(o.hi)
    }
    #[inline(always)]
    fn all_ge(self, o: Self) -> bool {
        self.lo.all_ge(o.lo) & self.hi.all_ge(o.hi)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        self.zip(sign, Lane::copysign)
    }
    #[inline(always)]
    fn add_to_exponent(self, n_bits: Self) -> Self {
        self.zip(n_bits, Lane::add_to_exponent)
    }
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        self.zip(o, Lane::bitand)
    }
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        self.zip(o, Lane::bitor)
    }
}

impl Lane4 for F64x2x2 {
    #[inline(always)]
    fn join(pair: F64x2, x: f64) -> Self {
        F64x2x2 {
            lo: pair,
            hi: F64x2::splat(x),
        }
    }
    #[inline(always)]
    fn from_array(a: [f64; 4]) -> Self {
        F64x2x2 {
            lo: F64x2::new([a[0], a[1]]),
            hi: F64x2::new([a[2], a[3]]),
        }
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        let ([a, b], [c, d]) = (self.lo.to_array(), self.hi.to_array());
        [a, b, c, d]
    }
    #[inline(always)]
    fn gather(base: &[f64], idx: [u32; 4]) -> Self {
        Self::from_array(idx.map(|i| base[i as usize]))
    }
}

#[cfg(test)]
mod tests {
    /// Every lane operation, and `math`'s functions, bit for bit those of `f64`, lane by lane.
    #[test]
    fn every_operation_is_that_of_f64_lane_by_lane() {
        crate::lanes::checks::four_lanes_are_f64_lanes::<super::F64x2x2>();
    }
}
