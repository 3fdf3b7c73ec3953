//! Arithmetic on one or two `f64` lanes, so that one generic routine solves one pose or two
//! poses at once.
//!
//! [`F64x2`] is two `f64` side by side; its operations compile to packed SSE2 instructions
//! on any x86-64 (and to NEON on aarch64), so two poses cost little more than one. Every
//! operation is the IEEE operation of each lane — no FMA, no reassociation — so a lane gives
//! bit for bit what the same routine gives on a plain `f64`.
//!
//! ```
//! use hardpoint_kinematics::lanes::{F64x2, Lane, V3};
//! let a = V3::<F64x2>::from_lanes([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
//! let b = V3::<f64>::new(1.0, 2.0, 3.0);
//! assert_eq!(a.dot(&a).get(0), b.dot(&b));
//! ```

use crate::hardpoints::Point;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A lane type: `f64` (one lane) or [`F64x2`] (two).
pub trait Lane:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Number of lanes.
    const LANES: usize;
    /// Every lane `x`.
    fn splat(x: f64) -> Self;
    /// Lane-wise square root.
    fn sqrt(self) -> Self;
    /// Lane `i`.
    fn get(self, i: usize) -> f64;
    /// Lane `i` is `f(i)`.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// Lane-wise absolute value.
    fn abs(self) -> Self;
    /// Whether some lane is negative or NaN (a discriminant without a real root).
    fn any_negative_or_nan(self) -> bool;
    /// Whether some lane is zero.
    fn any_zero(self) -> bool;
    /// Whether every lane is zero (false where one is NaN).
    fn all_eq_zero(self) -> bool;
    /// The lanes in reverse order (`f64`: itself).
    fn swap(self) -> Self;
    /// `e^x` in every lane: [`exp_pair`] (within an ulp of `libm::exp`), the same bits for a
    /// lane of [`F64x2`] and for an `f64`.
    fn exp(self) -> Self;
    /// Arcsine in every lane: [`asin_pair`], the same bits for a lane of [`F64x2`] and for
    /// an `f64`.
    fn asin(self) -> Self;
    /// Arctangent in every lane: [`atan_pair`], as [`Lane::asin`].
    fn atan(self) -> Self;
    /// Whether `self < o` in every lane (false where either is NaN).
    fn all_lt(self, o: Self) -> bool;
    /// Whether `self >= o` in every lane (false where either is NaN).
    fn all_ge(self, o: Self) -> bool;
}

impl Lane for f64 {
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn get(self, _: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        f(0)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn any_negative_or_nan(self) -> bool {
        self.is_nan() || self < 0.0
    }
    #[inline(always)]
    fn any_zero(self) -> bool {
        self == 0.0
    }
    #[inline(always)]
    fn all_eq_zero(self) -> bool {
        self == 0.0
    }
    #[inline(always)]
    fn swap(self) -> Self {
        self
    }
    #[inline(always)]
    fn exp(self) -> Self {
        exp_pair([self, 0.0])[0]
    }
    #[inline(always)]
    fn asin(self) -> Self {
        asin_pair([self, 0.0])[0]
    }
    #[inline(always)]
    fn atan(self) -> Self {
        atan_pair([self, 0.0])[0]
    }
    #[inline(always)]
    fn all_lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn all_ge(self, o: Self) -> bool {
        self >= o
    }
}

/// Two `f64` lanes, in one SSE2 register on x86-64 (`wide::f64x2`, which nalgebra already
/// depends on; NEON on aarch64, plain arrays elsewhere).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct F64x2(wide::f64x2);

impl F64x2 {
    /// Lanes from an array.
    #[inline(always)]
    pub fn new(a: [f64; 2]) -> Self {
        F64x2(wide::f64x2::new(a))
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> [f64; 2] {
        self.0.to_array()
    }
}

macro_rules! binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for F64x2 {
            type Output = F64x2;
            #[inline(always)]
            fn $f(self, o: F64x2) -> F64x2 {
                F64x2(self.0 $op o.0)
            }
        }
    };
}
binop!(Add, add, +);
binop!(Sub, sub, -);
binop!(Mul, mul, *);
binop!(Div, div, /);

impl Neg for F64x2 {
    type Output = F64x2;
    /// The sign bit flipped, exactly as scalar negation (also for zeros and NaN).
    #[inline(always)]
    fn neg(self) -> F64x2 {
        F64x2(self.0 ^ wide::f64x2::splat(-0.0))
    }
}

impl Lane for F64x2 {
    const LANES: usize = 2;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F64x2(wide::f64x2::splat(x))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F64x2(self.0.sqrt())
    }
    #[inline(always)]
    fn get(self, i: usize) -> f64 {
        self.0.to_array()[i]
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let a = f(0);
        F64x2::new([a, f(1)])
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64x2(self.0.abs())
    }
    #[inline(always)]
    fn any_negative_or_nan(self) -> bool {
        let [a, b] = self.to_array();
        a.any_negative_or_nan() | b.any_negative_or_nan()
    }
    #[inline(always)]
    fn any_zero(self) -> bool {
        let [a, b] = self.to_array();
        (a == 0.0) | (b == 0.0)
    }
    #[inline(always)]
    fn all_eq_zero(self) -> bool {
        self.0.simd_eq(wide::f64x2::ZERO).all()
    }
    #[inline(always)]
    fn swap(self) -> Self {
        let [a, b] = self.to_array();
        F64x2::new([b, a])
    }
    #[inline(always)]
    fn exp(self) -> Self {
        F64x2::new(exp_pair(self.to_array()))
    }
    #[inline(always)]
    fn asin(self) -> Self {
        F64x2::new(asin_pair(self.to_array()))
    }
    #[inline(always)]
    fn atan(self) -> Self {
        F64x2::new(atan_pair(self.to_array()))
    }
    #[inline(always)]
    fn all_lt(self, o: Self) -> bool {
        self.0.simd_lt(o.0).all()
    }
    #[inline(always)]
    fn all_ge(self, o: Self) -> bool {
        self.0.simd_ge(o.0).all()
    }
}

/// `e^x` of two numbers at once, in the two lanes of one SSE2 register.
///
/// `libm::exp` costs about 65 instructions a call; an optimiser evaluates one per objective
/// term and design, and no crate offers a two-lane `exp` that is cheaper on baseline x86-64
/// (`wide::f64x2::exp` costs more than two `libm` calls there). So: Cody–Waite reduction
/// `x = n ln2 + r`, `|r| ≤ ln2/2`, with `ln 2` split in a 32-bit head (so that `n · head`
/// is exact) and a tail; `e^r` from its Taylor series to degree 13 (truncation below
/// 5e-18 relative) by Horner's rule; `2^n` built in the exponent bits. Where a lane is
/// outside [−708, 709] (a subnormal, zero or infinite result, or NaN) it is `libm::exp`;
/// each lane's result depends on that lane alone. Within 1 ulp of `libm::exp` (tested on 10⁶ random arguments and the edges).
///
/// ```
/// use hardpoint_kinematics::lanes::exp_pair;
/// let [a, b] = exp_pair([1.0, -0.5]);
/// assert!((a - std::f64::consts::E).abs() < 1e-15 && (b - (-0.5f64).exp()).abs() < 1e-16);
/// ```
#[inline]
pub fn exp_pair(x: [f64; 2]) -> [f64; 2] {
    use wide::f64x2 as W;
    const LOG2_E: f64 = std::f64::consts::LOG2_E;
    /// 1.5 · 2⁵²: adding it rounds to an integer (round to nearest even).
    const ROUND: f64 = 6755399441055744.0;
    /// ln 2 = LN2_HI + LN2_LO, LN2_HI with its low 21 bits zero.
    const LN2_HI: f64 = 6.931_471_803_691_238_164_9e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
    /// 1/k!, k = 13 down to 2.
    const INV_FACT: [f64; 12] = [
        1.0 / 6_227_020_800.0,
        1.0 / 479_001_600.0,
        1.0 / 39_916_800.0,
        1.0 / 3_628_800.0,
        1.0 / 362_880.0,
        1.0 / 40_320.0,
        1.0 / 5_040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
    ];
    let in_range = |x: f64| (-708.0..=709.0).contains(&x);
    // A lane out of range is computed at 0 here and replaced below.
    let v = W::new(x.map(|x| if in_range(x) { x } else { 0.0 }));
    let n = (v * W::splat(LOG2_E) + W::splat(ROUND)) - W::splat(ROUND);
    let r = (v - n * W::splat(LN2_HI)) - n * W::splat(LN2_LO);
    let mut p = W::splat(INV_FACT[0]);
    for c in &INV_FACT[1..] {
        p = p * r + W::splat(*c);
    }
    let p = p * r + W::splat(1.0);
    let p = p * r + W::splat(1.0);
    // 2ⁿ: n + 1023 + 2⁵² has n + 1023 in its low mantissa bits; shifted into the exponent.
    let biased: wide::i64x2 = wide::bytemuck::cast(n + W::splat(1023.0 + 4_503_599_627_370_496.0));
    let scale: W = wide::bytemuck::cast(biased << 52);
    let mut y = (p * scale).to_array();
    for (y, x) in y.iter_mut().zip(x) {
        if !in_range(x) {
            *y = libm::exp(x);
        }
    }
    y
}

/// Largest |x| for which [`asin_pair`] and [`atan_pair`] use their series (asin 0.3 =
/// 17.5°, atan 0.3 = 16.7°: camber, toe, caster and kingpin of any usual suspension).
pub const SERIES_LIMIT: f64 = 0.3;

/// `f(x) = x + x·z·(c₁ + z(c₂ + …))`, `z = x²`, of both lanes where every |x| ≤
/// [`SERIES_LIMIT`]; elsewhere `fallback` for the lanes beyond it.
#[inline(always)]
fn odd_series(x: [f64; 2], c: &[f64; 15], fallback: fn(f64) -> f64) -> [f64; 2] {
    use wide::f64x2 as W;
    let fast = |x: f64| x.abs() <= SERIES_LIMIT;
    // A lane beyond the limit is computed at 0 here and replaced below.
    let v = W::new(x.map(|x| if fast(x) { x } else { 0.0 }));
    let z = v * v;
    let mut p = W::splat(c[14]);
    for &ck in c[..14].iter().rev() {
        p = p * z + W::splat(ck);
    }
    // Odd functions: the sign of the result is the sign of x, also for ±0 (where the sum
    // alone would give +0 for atan's negative first coefficient).
    let sign = W::splat(-0.0);
    let mut y = ((v + v * (z * p)).abs() | (v & sign)).to_array();
    for (y, x) in y.iter_mut().zip(x) {
        if !fast(x) {
            *y = fallback(x);
        }
    }
    y
}

/// Arcsine (radians) of two numbers at once.
///
/// The characteristics take two arcsines per position (camber to the ground and to the
/// body) and `libm::asin` costs about 60 instructions; for the angles of a suspension
/// (|x| ≤ [`SERIES_LIMIT`]) the Maclaurin series `x + x³/6 + 3x⁵/40 + …` to x³¹ (truncation
/// below 2e-18 relative, exact rational coefficients) by Horner's rule in both lanes costs
/// about 35 for the pair. Beyond the limit (or NaN) that lane is `libm::asin`. Within 1 ulp
/// of `libm::asin` (tested); each lane depends on that lane alone.
///
/// ```
/// use hardpoint_kinematics::lanes::asin_pair;
/// let [a, b] = asin_pair([0.1, 0.9]);
/// assert!((a - 0.1f64.asin()).abs() < 1e-17 && (b - 0.9f64.asin()).abs() < 1e-15);
/// ```
#[inline]
pub fn asin_pair(x: [f64; 2]) -> [f64; 2] {
    /// (2k)! / (4ᵏ (k!)² (2k + 1)), k = 1 … 15.
    const C: [f64; 15] = [
        1.0 / 6.0,
        3.0 / 40.0,
        5.0 / 112.0,
        35.0 / 1152.0,
        63.0 / 2816.0,
        231.0 / 13312.0,
        143.0 / 10240.0,
        6435.0 / 557056.0,
        12155.0 / 1245184.0,
        46189.0 / 5505024.0,
        88179.0 / 12058624.0,
        676039.0 / 104857600.0,
        1300075.0 / 226492416.0,
        5014575.0 / 973078528.0,
        9694845.0 / 2080374784.0,
    ];
    odd_series(x, &C, libm::asin)
}

/// Arctangent (radians) of two numbers at once: the series `x − x³/3 + x⁵/5 − …` to x³¹
/// for |x| ≤ [`SERIES_LIMIT`] (truncation below 1e-17 relative), `libm::atan` beyond, as
/// [`asin_pair`].
///
/// ```
/// use hardpoint_kinematics::lanes::atan_pair;
/// let [a, b] = atan_pair([0.1, 3.0]);
/// assert!((a - 0.1f64.atan()).abs() < 1e-17 && (b - 3.0f64.atan()).abs() < 1e-15);
/// ```
#[inline]
pub fn atan_pair(x: [f64; 2]) -> [f64; 2] {
    /// (−1)ᵏ / (2k + 1), k = 1 … 15.
    const C: [f64; 15] = [
        -1.0 / 3.0,
        1.0 / 5.0,
        -1.0 / 7.0,
        1.0 / 9.0,
        -1.0 / 11.0,
        1.0 / 13.0,
        -1.0 / 15.0,
        1.0 / 17.0,
        -1.0 / 19.0,
        1.0 / 21.0,
        -1.0 / 23.0,
        1.0 / 25.0,
        -1.0 / 27.0,
        1.0 / 29.0,
        -1.0 / 31.0,
    ];
    odd_series(x, &C, libm::atan)
}

/// A 3-vector of lanes (structure of arrays: `x` holds the x of every lane).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3<T> {
    /// x.
    pub x: T,
    /// y.
    pub y: T,
    /// z.
    pub z: T,
}

impl<T: Lane> V3<T> {
    /// A vector from its components.
    #[inline(always)]
    pub fn new(x: T, y: T, z: T) -> Self {
        V3 { x, y, z }
    }

    /// `p` in every lane.
    #[inline(always)]
    pub fn splat(p: &Point) -> Self {
        V3::new(T::splat(p.x), T::splat(p.y), T::splat(p.z))
    }

    /// Lane `i` is `f(i)` (`f` is called once per lane and component).
    #[inline(always)]
    pub fn from_fn(f: impl Fn(usize) -> Point) -> Self {
        V3::new(
            T::from_fn(|i| f(i).x),
            T::from_fn(|i| f(i).y),
            T::from_fn(|i| f(i).z),
        )
    }

    /// Lane `i` as a point.
    #[inline(always)]
    pub fn get(&self, i: usize) -> Point {
        Point::new(self.x.get(i), self.y.get(i), self.z.get(i))
    }

    /// Dot product, `x x' + y y' + z z'` in that order.
    #[inline(always)]
    pub fn dot(&self, o: &Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Squared length.
    #[inline(always)]
    pub fn norm_squared(&self) -> T {
        self.dot(self)
    }

    /// Cross product.
    #[inline(always)]
    pub fn cross(&self, o: &Self) -> Self {
        V3::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// Every component times `s`.
    #[inline(always)]
    pub fn scale(&self, s: T) -> Self {
        V3::new(self.x * s, self.y * s, self.z * s)
    }

    /// Every component with its lanes in reverse order.
    #[inline(always)]
    pub fn swap(&self) -> Self {
        V3::new(self.x.swap(), self.y.swap(), self.z.swap())
    }
}

impl V3<F64x2> {
    /// Two points as lanes.
    #[inline(always)]
    pub fn from_lanes(p: [[f64; 3]; 2]) -> Self {
        V3::new(
            F64x2::new([p[0][0], p[1][0]]),
            F64x2::new([p[0][1], p[1][1]]),
            F64x2::new([p[0][2], p[1][2]]),
        )
    }
}

impl<T: Lane> Add for V3<T> {
    type Output = V3<T>;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        V3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Lane> Sub for V3<T> {
    type Output = V3<T>;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        V3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
