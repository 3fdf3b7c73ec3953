//! `exp`, `asin` and `atan` of every lane: a short polynomial for the arguments the
//! suspension model meets almost always, [`libm`]'s function for the others.
//!
//! A lane's result depends on that lane's argument alone — never on the other lane — so a
//! characteristic computed in a two-lane pair is bit for bit the one computed alone. Every
//! operation is the IEEE operation of each lane (no FMA), so the same bits on every platform.
//!
//! The coefficients are Chebyshev fits in 50-digit arithmetic, made (and checked) by
//! `tools/fit_lanes_math.py`. Accuracy against the exact function on 50,000 random
//! arguments of each fast range: `atan` ≤ 0.59 ulp, `asin` ≤ 0.53 ulp, `exp` ≤ 0.92 ulp;
//! `libm`'s functions, which the other arguments take, are within 1 ulp. The unit tests
//! check every function against `libm` to within 2 ulp (both are within 1 ulp of the exact
//! value) on random arguments of both ranges, lane against lane, and the special values
//! (zeros with their sign, infinities, NaN, the ends of the ranges).
//!
//! Why not `libm` alone: a call per lane, with the caller's vector registers spilled around
//! each (the ABI saves none), was a quarter of the instructions of an optimiser's evaluation
//! (21 `exp` and 6 `atan`/`asin` on `wide.toml`; 15 `atan`/`asin` for every characteristic
//! at three positions); the polynomial is a dozen packed multiply-adds for two lanes.
//!
//! ```
//! use hardpoint_simd::lanes::{math, F64x2, Lane};
//! let x = F64x2::new([0.1, 2.0]);
//! let a = math::atan(x);
//! assert!((a.get(0) - 0.1f64.atan()).abs() <= 2.0 * f64::EPSILON * 0.1);
//! assert!((a.get(1) - 2.0f64.atan()).abs() <= 2.0 * f64::EPSILON * 2.0);
//! assert_eq!(math::exp(0.0), 1.0);
//! ```

use super::{F64x2, Lane};

/// `Σ c[k] u^(n−1−k)` by Horner's rule (`c` highest degree first).
#[inline(always)]
fn horner<T: Lane, const N: usize>(u: T, c: &[f64; N]) -> T {
    let mut p = T::splat(c[0]);
    for &k in &c[1..] {
        p = p * u + T::splat(k);
    }
    p
}

/// Where `atan` and `asin` use their polynomials: `|x| < 0.3` (16.7° and 17.5°, beyond the
/// camber, caster, kingpin and toe angles of a suspension outside full steering lock; a
/// narrower range than 0.35 takes a polynomial of one degree less for the same accuracy).
const SMALL: f64 = 0.3;

/// `Q(u) ≈ (atan(√u)/√u − 1)/u` on `0 ≤ u ≤ 0.3²`, a Chebyshev fit of degree 8.
const ATAN: [f64; 9] = [
    -0.03690130131984506,
    0.056351278743875445,
    -0.06644941514360353,
    0.07691178390007075,
    -0.09090874345256149,
    0.11111110507883436,
    -0.14285714280452125,
    0.19999999999982285,
    -0.33333333333333326,
];

/// `Q(u) ≈ (asin(√u)/√u − 1)/u` on `0 ≤ u ≤ 0.3²`, a Chebyshev fit of degree 8.
const ASIN: [f64; 9] = [
    0.013988190707194629,
    0.010788734006526744,
    0.014036601427739468,
    0.017348885720865896,
    0.02237228137397283,
    0.030381942288087896,
    0.04464285716184974,
    0.07499999999993574,
    0.1666666666666667,
];

/// `E(r) ≈ (exp(r) − 1 − r)/r²` on `|r| ≤ ln 2 / 2`, a Chebyshev fit of degree 10.
const EXP: [f64; 11] = [
    2.0914679376583935e-09,
    2.510520637395701e-08,
    2.7557273661348637e-07,
    2.7557255425746435e-06,
    2.4801587325533363e-05,
    0.00019841269874800493,
    0.0013888888888883752,
    0.008333333333326141,
    0.04166666666666667,
    0.1666666666666667,
    0.5,
];

/// The lanes of `fast` where `lo < x < hi` (the polynomial's range; false for NaN),
/// `slow(x)` elsewhere: one test of both lanes on the usual path, lane by lane only when it
/// fails.
#[inline(always)]
fn within<T: Lane>(x: T, fast: T, lo: f64, hi: f64, slow: impl Fn(f64) -> f64) -> T {
    // A symmetric range as |x| < hi: one comparison (the same lanes pass).
    let all_in = if lo == -hi {
        x.abs().all_lt(T::splat(hi))
    } else {
        T::splat(lo).all_lt(x) && x.all_lt(T::splat(hi))
    };
    if all_in {
        return fast;
    }
    T::from_fn(|i| {
        let xi = x.get(i);
        if lo < xi && xi < hi {
            fast.get(i)
        } else {
            slow(xi)
        }
    })
}

/// `atan(x)` in every lane (radians).
///
/// ```
/// use hardpoint_simd::lanes::math;
/// assert_eq!(math::atan(1.0), std::f64::consts::FRAC_PI_4);
/// assert!(math::atan(-0.0f64).is_sign_negative());
/// ```
#[inline(always)]
pub fn atan<T: Lane>(x: T) -> T {
    let u = x * x;
    // x + x³ Q(x²); the sign copied from x keeps atan(−0) = −0 (the sum gives +0).
    let fast = (x + x * (u * horner(u, &ATAN))).copysign(x);
    within(x, fast, -SMALL, SMALL, libm::atan)
}

/// `asin(x)` in every lane (radians), of `x` clamped into [−1, 1]: a sine computed as the dot
/// product of unit vectors can exceed 1 by a rounding, and its arcsine would be NaN. NaN
/// stays NaN.
///
/// ```
/// use hardpoint_simd::lanes::math;
/// assert_eq!(math::asin(1.0 + 1e-16), std::f64::consts::FRAC_PI_2);
/// assert!(math::asin(f64::NAN).is_nan());
/// ```
#[inline(always)]
pub fn asin<T: Lane>(x: T) -> T {
    let u = x * x;
    let fast = x + x * (u * horner(u, &ASIN));
    within(x, fast, -SMALL, SMALL, |x| libm::asin(x.clamp(-1.0, 1.0)))
}

/// `(f(a), f(b))` for one of this module's functions, given as its one-lane form `one` and its
/// two-lane form `two`: on one lane (`T = f64`) the two arguments share the lanes of one
/// `F64x2` call, on two lanes they are two calls. Either way each result is bit for bit
/// `one(a)`, `one(b)`: a lane's result depends on that lane's argument alone. The callers
/// give `#[inline(always)]` closures: a function item called twice goes through a shim the
/// compiler may keep out of line, and then not compiled for AVX (`simd::dispatch`).
#[inline(always)]
fn both<T: Lane>(a: T, b: T, one: impl Fn(T) -> T, two: impl Fn(F64x2) -> F64x2) -> (T, T) {
    if T::LANES == 1 {
        let r = two(F64x2::new([a.get(0), b.get(0)]));
        (T::splat(r.get(0)), T::splat(r.get(1)))
    } else {
        (one(a), one(b))
    }
}

/// `(atan(a), atan(b))` ([`atan`]): for one lane, both in the two lanes of one call.
///
/// ```
/// use hardpoint_simd::lanes::math;
/// assert_eq!(math::atan_both(0.1, 2.0), (math::atan(0.1), math::atan(2.0)));
/// ```
#[inline(always)]
#[allow(
    clippy::redundant_closure,
    reason = "an `#[inline(always)]` closure, see `both`"
)]
pub fn atan_both<T: Lane>(a: T, b: T) -> (T, T) {
    both(
        a,
        b,
        #[inline(always)]
        |x| atan(x),
        #[inline(always)]
        |x| atan(x),
    )
}

/// `(asin(a), asin(b))` ([`asin`]): for one lane, both in the two lanes of one call.
///
/// ```
/// use hardpoint_simd::lanes::math;
/// assert_eq!(math::asin_both(0.1, -0.9), (math::asin(0.1), math::asin(-0.9)));
/// ```
#[inline(always)]
#[allow(
    clippy::redundant_closure,
    reason = "an `#[inline(always)]` closure, see `both`"
)]
pub fn asin_both<T: Lane>(a: T, b: T) -> (T, T) {
    both(
        a,
        b,
        #[inline(always)]
        |x| asin(x),
        #[inline(always)]
        |x| asin(x),
    )
}

/// `exp(x)` in every lane.
///
/// For −708 < x < 709: `x = n ln 2 + r` with `|r| ≤ ln 2 / 2` (Cody and Waite's two-part
/// `ln 2`, so that `n ln 2` is exact), `exp(r) = 1 + r + r² E(r)`, and `2ⁿ` added to the
/// exponent. Elsewhere (results beyond the normal numbers, infinities, NaN) `libm::exp`.
///
/// ```
/// use hardpoint_simd::lanes::math;
/// let e = std::f64::consts::E;
/// assert!((math::exp(1.0) - e).abs() <= e * f64::EPSILON); // within an ulp
/// assert_eq!(math::exp(-1000.0), 0.0);
/// ```
#[inline(always)]
pub fn exp<T: Lane>(x: T) -> T {
    const LOG2_E: f64 = std::f64::consts::LOG2_E;
    // fdlibm's split of ln 2: the high part has 32 significant bits, so n · LN2_HI is exact.
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    // 1.5 · 2⁵²: adding it rounds to an integer, which the low bits then hold.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let c = T::splat;
    let t = x * c(LOG2_E) + c(ROUND);
    let n = t - c(ROUND);
    let r = (x - n * c(LN2_HI)) - n * c(LN2_LO);
    let p = c(1.0) + (r + r * r * horner(r, &EXP));
    // p ∈ [0.70, 1.42] times 2ⁿ, n ∈ [−1021, 1023]: n added to the exponent field (the low
    // bits of t's pattern are n in two's complement; shifted by 52, the rest falls out).
    let fast = p.add_to_exponent(t);
    within(x, fast, -708.0, 709.0, libm::exp)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place (both finite, same sign or zero).
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let key = |x: f64| {
            let b = x.to_bits() as i64;
            if b < 0 { i64::MIN - b } else { b }
        };
        key(a).abs_diff(key(b))
    }

    /// A reproducible stream of uniform numbers in [0, 1).
    fn uniform(seed: u64) -> impl Iterator<Item = f64> {
        let mut s = seed;
        std::iter::repeat_with(move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
    }

    /// `f` in one lane, in two lanes (both orders) and against `reference` within 2 ulp, on
    /// `n` arguments drawn from `lo..hi`.
    fn check(
        f1: impl Fn(f64) -> f64,
        f2: impl Fn(F64x2) -> F64x2,
        reference: impl Fn(f64) -> f64,
        lo: f64,
        hi: f64,
        seed: u64,
    ) -> u64 {
        let mut worst = 0;
        let xs: Vec<f64> = uniform(seed)
            .take(20_000)
            .map(|u| lo + (hi - lo) * u)
            .collect();
        for w in xs.windows(2) {
            let (a, b) = (w[0], w[1]);
            let one = f1(a);
            let two = f2(F64x2::new([a, b])).to_array();
            assert_eq!(one.to_bits(), two[0].to_bits(), "lane 0 of ({a}, {b})");
            assert_eq!(f1(b).to_bits(), two[1].to_bits(), "lane 1 of ({a}, {b})");
            let d = ulps(one, reference(a));
            assert!(d <= 2, "{a}: {one} against {} ({d} ulp)", reference(a));
            worst = worst.max(d);
        }
        worst
    }

    #[test]
    fn atan_within_two_ulp_of_libm_in_both_ranges_and_lane_independent() {
        for (lo, hi) in [(-0.3, 0.3), (-1e-3, 1e-3), (-40.0, 40.0), (0.25, 0.35)] {
            check(atan, atan, libm::atan, lo, hi, 1);
        }
        // Mostly within one ulp of fdlibm: the polynomial is not a different function.
        let worst = check(atan, atan, libm::atan, -0.3, 0.3, 2);
        assert!(worst <= 1, "{worst}");
    }

    #[test]
    fn asin_within_two_ulp_of_libm_in_both_ranges_and_lane_independent() {
        for (lo, hi) in [(-0.3, 0.3), (-1e-3, 1e-3), (-1.0, 1.0), (0.25, 0.35)] {
            check(asin, asin, libm::asin, lo, hi, 3);
        }
        let worst = check(asin, asin, libm::asin, -0.3, 0.3, 4);
        assert!(worst <= 1, "{worst}");
    }

    #[test]
    fn exp_within_two_ulp_of_libm_over_the_normal_range_and_lane_independent() {
        for (lo, hi) in [
            (-2.0, 2.0),
            (-708.0, 0.0),
            (0.0, 709.0),
            (-750.0, -700.0),
            (-1e-9, 1e-9),
        ] {
            check(exp, exp, libm::exp, lo, hi, 5);
        }
    }

    #[test]
    fn the_both_forms_are_two_calls_bit_for_bit() {
        // Arguments of both ranges (the polynomial's and libm's) and the special values, in
        // every combination of the two lanes.
        let xs = [
            0.0,
            -0.0,
            0.1,
            -0.29,
            0.3,
            0.35,
            0.9,
            -1.0,
            1.5,
            -40.0,
            f64::NAN,
            f64::INFINITY,
        ];
        let bits = |(a, b): (f64, f64)| (a.to_bits(), b.to_bits());
        for a in xs {
            for b in xs {
                assert_eq!(
                    bits(atan_both(a, b)),
                    bits((atan(a), atan(b))),
                    "atan {a} {b}"
                );
                assert_eq!(
                    bits(asin_both(a, b)),
                    bits((asin(a), asin(b))),
                    "asin {a} {b}"
                );
                let (pa, pb) = (F64x2::new([a, b]), F64x2::new([b, a]));
                let (ra, rb) = atan_both(pa, pb);
                assert_eq!(bits((ra.get(1), rb.get(0))), bits((atan(b), atan(b))));
                let (ra, rb) = asin_both(pa, pb);
                assert_eq!(bits((ra.get(0), rb.get(1))), bits((asin(a), asin(a))));
            }
        }
    }

    #[test]
    fn special_values_are_those_of_libm() {
        let xs = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            1e-300,
            SMALL,
            -SMALL,
            1.0,
            -1.0,
            1.0 + f64::EPSILON,
            -708.0,
            709.0,
            709.8,
            -745.2,
            -1000.0,
        ];
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for x in xs {
            assert!(same(atan(x), libm::atan(x)), "atan({x})");
            assert!(same(asin(x), libm::asin(x.clamp(-1.0, 1.0))), "asin({x})");
            // exp: the same at the special values, within an ulp at the ends of the range.
            let (e, r) = (exp(x), libm::exp(x));
            assert!(same(e, r) || ulps(e, r) <= 1, "exp({x}): {e} against {r}");
        }
        assert!(atan(-0.0f64).is_sign_negative() && asin(-0.0f64).is_sign_negative());
    }
}
