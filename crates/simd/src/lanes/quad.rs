//! Four `f64` lanes in one 256-bit AVX register: the type [`Isa::four_lanes`] runs a
//! [`FourLanes`] computation with where the processor has AVX2.
//!
//! # Safety
//! Every operation is an AVX or AVX2 intrinsic, so a value of [`F64x4`] must only exist on a
//! processor that has them. The type is private to this crate, and no code of this crate makes
//! one outside [`Isa::four_lanes`] (which checks the processor first) and this module's
//! tests (which check it too). Code elsewhere reaches the type only as the type parameter of
//! [`FourLanes::run`], so its values, and any function of them, exist only where the
//! processor has AVX2: the type system, not a convention, keeps them there.
//!
//! Each operation is the IEEE operation of each lane, as on [`f64`] and [`F64x2`] (no FMA,
//! no reassociation): a lane gives bit for bit what the same routine gives on one lane.
//!
//! [`Isa::four_lanes`]: crate::Isa::four_lanes
//! [`FourLanes`]: super::FourLanes
//! [`FourLanes::run`]: super::FourLanes::run

use super::{F64x2, Lane, Lane4};
use std::arch::x86_64::*;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Four `f64` lanes. They pair up as `(0, 1)` and `(2, 3)`: [`Lane::swap`] exchanges the lanes
/// of each pair, so that lanes `[down, up, reference, reference]` of a roll stroke each find
/// their opposite wheel in the swapped lanes.
#[derive(Clone, Copy)]
pub(crate) struct F64x4(__m256d);

impl Lane4 for F64x4 {
    #[inline(always)]
    fn join(pair: F64x2, x: f64) -> Self {
        let [a, b] = pair.to_array();
        unsafe { F64x4(_mm256_setr_pd(a, b, x, x)) }
    }
    #[inline(always)]
    fn from_array(a: [f64; 4]) -> Self {
        unsafe { F64x4(_mm256_loadu_pd(a.as_ptr())) }
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        // SAFETY: both are 32 bytes of plain `f64`s, any bit pattern valid.
        unsafe { std::mem::transmute::<__m256d, [f64; 4]>(self.0) }
    }
    #[inline(always)]
    fn gather(base: &[f64], idx: [u32; 4]) -> Self {
        // Every index ≤ len − 1 and ≤ i32::MAX (the instruction's indices are signed):
        // max(idx, last) is `last` in every lane, unsigned.
        let last = base.len().wrapping_sub(1).min(i32::MAX as usize) as u32;
        unsafe {
            let i = _mm_loadu_si128(idx.as_ptr().cast());
            let l = _mm_set1_epi32(last as i32);
            let ok = _mm_movemask_epi8(_mm_cmpeq_epi32(_mm_max_epu32(i, l), l)) == 0xffff;
            assert!(ok && !base.is_empty(), "gather index out of bounds");
            // SAFETY: every `base[idx[k]]` is in bounds (just checked).
            F64x4(_mm256_i32gather_pd::<8>(base.as_ptr(), i))
        }
    }
}

// SAFETY (every `unsafe` block below): see the module's documentation; the intrinsics need
// AVX (the integer ones AVX2), which the processor has wherever an `F64x4` exists.

impl F64x4 {
    /// The sign bit of every lane.
    #[inline(always)]
    fn sign() -> __m256d {
        unsafe { _mm256_set1_pd(-0.0) }
    }

    /// Whether the lanes where `mask` is set are all four (`all`) or any (`!all`).
    #[inline(always)]
    fn mask(mask: __m256d, all: bool) -> bool {
        let m = unsafe { _mm256_movemask_pd(mask) };
        if all { m == 0b1111 } else { m != 0 }
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident, $intrinsic:ident) => {
        impl $tr for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $f(self, o: F64x4) -> F64x4 {
                unsafe { F64x4($intrinsic(self.0, o.0)) }
            }
        }
    };
}
binop!(Add, add, _mm256_add_pd);
binop!(Sub, sub, _mm256_sub_pd);
binop!(Mul, mul, _mm256_mul_pd);
binop!(Div, div, _mm256_div_pd);

impl Neg for F64x4 {
    type Output = F64x4;
    /// The sign bit flipped, exactly as scalar negation (also for zeros and NaN).
    #[inline(always)]
    fn neg(self) -> F64x4 {
        unsafe { F64x4(_mm256_xor_pd(self.0, F64x4::sign())) }
    }
}

impl Lane for F64x4 {
    const LANES: usize = 4;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        unsafe { F64x4(_mm256_set1_pd(x)) }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        unsafe { F64x4(_mm256_sqrt_pd(self.0)) }
    }
    #[inline(always)]
    fn get(self, i: usize) -> f64 {
        self.to_array()[i]
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let (a, b, c) = (f(0), f(1), f(2));
        let d = f(3);
        unsafe { F64x4(_mm256_setr_pd(a, b, c, d)) }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        unsafe { F64x4(_mm256_andnot_pd(F64x4::sign(), self.0)) }
    }
    #[inline(always)]
    fn any_negative_or_nan(self) -> bool {
        // Not `x ≥ 0` (unordered: true for NaN); −0 is not negative, as `−0.0 < 0.0` is false.
        let m = unsafe { _mm256_cmp_pd::<_CMP_NGE_UQ>(self.0, _mm256_setzero_pd()) };
        F64x4::mask(m, false)
    }
    #[inline(always)]
    fn any_zero(self) -> bool {
        let m = unsafe { _mm256_cmp_pd::<_CMP_EQ_OQ>(self.0, _mm256_setzero_pd()) };
        F64x4::mask(m, false)
    }
    #[inline(always)]
    fn all_finite(self) -> bool {
        // |x| < ∞ (ordered: false for NaN).
        let inf = F64x4::splat(f64::INFINITY);
        let m = unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(self.abs().0, inf.0) };
        F64x4::mask(m, true)
    }
    #[inline(always)]
    fn swap(self) -> Self {
        unsafe { F64x4(_mm256_permute_pd::<0b0101>(self.0)) }
    }
    #[inline(always)]
    fn all_lt(self, o: Self) -> bool {
        let m = unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, o.0) };
        F64x4::mask(m, true)
    }
    #[inline(always)]
    fn all_ge(self, o: Self) -> bool {
        let m = unsafe { _mm256_cmp_pd::<_CMP_GE_OQ>(self.0, o.0) };
        F64x4::mask(m, true)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        let s = F64x4::sign();
        unsafe {
            F64x4(_mm256_or_pd(
                _mm256_andnot_pd(s, self.0),
                _mm256_and_pd(s, sign.0),
            ))
        }
    }
    #[inline(always)]
    fn add_to_exponent(self, n_bits: Self) -> Self {
        // As on `f64`: the bits plus `n_bits << 52`, wrapping, lane by lane.
        unsafe {
            let n = _mm256_slli_epi64::<52>(_mm256_castpd_si256(n_bits.0));
            F64x4(_mm256_castsi256_pd(_mm256_add_epi64(
                _mm256_castpd_si256(self.0),
                n,
            )))
        }
    }
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        unsafe { F64x4(_mm256_and_pd(self.0, o.0)) }
    }
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        unsafe { F64x4(_mm256_or_pd(self.0, o.0)) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{self as simd, Isa};

    /// Every lane operation, and `math`'s functions, bit for bit those of `f64`, lane by lane.
    #[test]
    fn every_operation_is_that_of_f64_lane_by_lane() {
        if !Isa::Avx2Fma.is_available() {
            return; // Nothing to compare on this processor: no `F64x4` is ever made here.
        }
        simd::with_isa(Isa::Avx2Fma, || {
            simd::dispatch(|isa| {
                assert_eq!(isa, Isa::Avx2Fma);
                crate::lanes::checks::four_lanes_are_f64_lanes::<F64x4>();
            })
        });
    }
}
