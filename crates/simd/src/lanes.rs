//! Arithmetic on one or two `f64` lanes, so that one generic routine solves one pose or two
//! poses at once.
//!
//! [`F64x2`] is two `f64` side by side; its operations compile to packed SSE2 instructions
//! on any x86-64 (and to NEON on aarch64), so two poses cost little more than one. Every
//! operation is the IEEE operation of each lane — no FMA, no reassociation — so a lane gives
//! bit for bit what the same routine gives on a plain `f64`.
//!
//! ```
//! use hardpoint_simd::lanes::{F64x2, Lane, V3};
//! let a = V3::<F64x2>::from_lanes([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
//! let b = V3::<f64>::new(1.0, 2.0, 3.0);
//! assert_eq!(a.dot(&a).get(0), b.dot(&b));
//! ```

use nalgebra::Vector3;

/// A point or vector (mm), as the hardpoint crates hold them.
type Point = Vector3<f64>;
use std::ops::{Add, Div, Mul, Neg, Sub};

pub mod math;
pub(crate) mod pairs;
#[cfg(target_arch = "x86_64")]
pub(crate) mod quad;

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
    /// Whether every lane is a finite number.
    fn all_finite(self) -> bool;
    /// The lanes in reverse order (`f64`: itself).
    fn swap(self) -> Self;
    /// Whether `self < o` in every lane (false where either is NaN).
    fn all_lt(self, o: Self) -> bool;
    /// Whether `self >= o` in every lane (false where either is NaN).
    fn all_ge(self, o: Self) -> bool;
    /// The magnitude of `self` with the sign of `sign`, lane by lane.
    fn copysign(self, sign: Self) -> Self;
    /// `self · 2ⁿ` lane by lane, where the low 12 bits of the bit pattern of `n_bits` hold `n`
    /// in two's complement (as `x + 1.5 · 2⁵²` leaves them for an integer `x`): `n` added to
    /// the exponent field, exact as long as the result is a normal number (the caller's
    /// duty; see [`math::exp`]).
    fn add_to_exponent(self, n_bits: Self) -> Self;
    /// Bitwise and of the lanes' bit patterns (with a mask of all ones or all zeros per
    /// lane, a lane kept or zeroed).
    fn bitand(self, o: Self) -> Self;
    /// Bitwise or of the lanes' bit patterns.
    fn bitor(self, o: Self) -> Self;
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
    fn all_finite(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn swap(self) -> Self {
        self
    }
    #[inline(always)]
    fn all_lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn all_ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn add_to_exponent(self, n_bits: Self) -> Self {
        f64::from_bits(self.to_bits().wrapping_add(n_bits.to_bits() << 52))
    }
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        f64::from_bits(self.to_bits() & o.to_bits())
    }
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        f64::from_bits(self.to_bits() | o.to_bits())
    }
}

/// Four lanes, beyond [`Lane`]: what code that [`FourLanes::run`] runs can do with its type.
pub trait Lane4: Lane {
    /// Lanes 0 and 1 from `pair`, lanes 2 and 3 both `x`.
    fn join(pair: F64x2, x: f64) -> Self;
    /// The lanes from an array.
    fn from_array(a: [f64; 4]) -> Self;
    /// The lanes as an array.
    fn to_array(self) -> [f64; 4];
    /// Lane `i` is `base[idx[i]]` (one gather instruction).
    ///
    /// # Panics
    /// If an index is not less than `base.len()`.
    fn gather(base: &[f64], idx: [u32; 4]) -> Self;
}

/// A computation in four `f64` lanes, run by
/// [`Isa::four_lanes`](crate::Isa::four_lanes): with a type that holds them in one
/// 256-bit AVX register where the processor has AVX2, else with two SSE2 pairs. Both types
/// are private to this crate: they exist only as `Q` here, so that nothing can make the AVX
/// one's values where the processor cannot run them (see the crate's `lanes::quad` module).
///
/// ```
/// use hardpoint_simd::lanes::{math, FourLanes, Lane, Lane4};
/// use hardpoint_simd as simd;
/// struct Exp([f64; 4]);
/// impl FourLanes for Exp {
///     type Output = [f64; 4];
///     fn run<Q: Lane4>(self) -> [f64; 4] {
///         math::exp(Q::from_fn(|i| self.0[i])).to_array()
///     }
/// }
/// let x = [0.0, 1.0, -2.0, 0.5];
/// let e = simd::dispatch(|isa| isa.four_lanes(Exp(x)));
/// assert_eq!(e, x.map(math::exp));
/// ```
pub trait FourLanes {
    /// What the computation gives.
    type Output;
    /// The computation, generic over the four-lane type.
    fn run<Q: Lane4>(self) -> Self::Output;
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
        self.0.as_array()[i]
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
    fn all_finite(self) -> bool {
        self.0.is_finite().all()
    }
    #[inline(always)]
    fn swap(self) -> Self {
        let [a, b] = self.to_array();
        F64x2::new([b, a])
    }
    #[inline(always)]
    fn all_lt(self, o: Self) -> bool {
        self.0.simd_lt(o.0).all()
    }
    #[inline(always)]
    fn all_ge(self, o: Self) -> bool {
        self.0.simd_ge(o.0).all()
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        let s = wide::f64x2::splat(-0.0);
        F64x2(self.0.abs() | (sign.0 & s))
    }
    #[inline(always)]
    fn add_to_exponent(self, n_bits: Self) -> Self {
        let [a, b] = self.to_array();
        let [na, nb] = n_bits.to_array();
        F64x2::new([a.add_to_exponent(na), b.add_to_exponent(nb)])
    }
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        F64x2(self.0 & o.0)
    }
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        F64x2(self.0 | o.0)
    }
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

/// Tests of the four-lane types against `f64`, lane by lane (each type's module runs them).
#[cfg(test)]
pub(crate) mod checks {
    use super::{F64x2, Lane, Lane4, math};

    /// Values that exercise every branch of the lane operations: signs, zeros, the
    /// polynomial ranges of `math` and beyond, huge, tiny, infinite and NaN.
    const VALUES: [f64; 16] = [
        0.0,
        -0.0,
        0.1,
        -0.29,
        0.31,
        -0.9,
        1.0,
        -1.5,
        3.0e-320,
        -1.0e300,
        700.0,
        -745.5,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        12.5,
    ];

    fn bits(x: f64) -> u64 {
        x.to_bits()
    }

    /// Every lane operation of `Q`, and `math`'s functions, bit for bit those of `f64`, lane
    /// by lane; the gathers check their indices.
    pub(crate) fn four_lanes_are_f64_lanes<Q: Lane4>() {
        for w in VALUES.windows(4) {
            for v in VALUES.windows(4).rev() {
                let (a, b) = (Q::from_fn(|i| w[i]), Q::from_fn(|i| v[i]));
                let lanes = |x: Q| x.to_array().map(bits);
                let each = |f: &dyn Fn(f64, f64) -> f64| [0, 1, 2, 3].map(|i| bits(f(w[i], v[i])));
                assert_eq!(lanes(a + b), each(&|x, y| x + y));
                assert_eq!(lanes(a - b), each(&|x, y| x - y));
                assert_eq!(lanes(a * b), each(&|x, y| x * y));
                assert_eq!(lanes(a / b), each(&|x, y| x / y));
                assert_eq!(lanes(-a), each(&|x, _| -x));
                assert_eq!(lanes(a.sqrt()), each(&|x, _| x.sqrt()));
                assert_eq!(lanes(a.abs()), each(&|x, _| x.abs()));
                assert_eq!(lanes(a.copysign(b)), each(&|x, y| x.copysign(y)));
                assert_eq!(lanes(math::atan(a)), each(&|x, _| math::atan(x)));
                assert_eq!(lanes(math::asin(a)), each(&|x, _| math::asin(x)));
                assert_eq!(lanes(math::exp(a)), each(&|x, _| math::exp(x)));
                let n = Q::from_fn(|i| f64::from_bits((i as u64).wrapping_sub(2)));
                assert_eq!(
                    lanes(a.add_to_exponent(n)),
                    [0, 1, 2, 3].map(|i| bits(w[i].add_to_exponent(n.get(i))))
                );
                assert_eq!(
                    lanes(a.swap()),
                    [w[1], w[0], w[3], w[2]].map(bits),
                    "pairs exchanged"
                );
                let all = |f: &dyn Fn(f64, f64) -> bool| (0..4).all(|i| f(w[i], v[i]));
                assert_eq!(a.all_lt(b), all(&|x, y| x.all_lt(y)));
                assert_eq!(a.all_ge(b), all(&|x, y| x.all_ge(y)));
                assert_eq!(a.all_finite(), all(&|x, _| x.all_finite()));
                assert_eq!(
                    a.any_negative_or_nan(),
                    !all(&|x, _| !x.any_negative_or_nan())
                );
                assert_eq!(a.any_zero(), !all(&|x, _| !x.any_zero()));
                assert_eq!(bits(a.get(2)), bits(w[2]));
            }
        }
        let (x, y) = ([1.5, -0.0, 3.0, f64::NAN], [-2.0, 7.0, 0.25, 1.0]);
        let (a, b) = (Q::from_array(x), Q::from_array(y));
        assert_eq!(a.to_array().map(bits), x.map(bits));
        let and = [0, 1, 2, 3].map(|i| bits(x[i]) & bits(y[i]));
        let or = [0, 1, 2, 3].map(|i| bits(x[i]) | bits(y[i]));
        assert_eq!(a.bitand(b).to_array().map(bits), and);
        assert_eq!(a.bitor(b).to_array().map(bits), or);
        let base = [10.0, 11.0, 12.0, 13.0, 14.0];
        let g = Q::gather(&base, [4, 0, 0, 2]).to_array();
        assert_eq!(g, [14.0, 10.0, 10.0, 12.0]);
        for bad in [[5, 0, 0, 0], [0, 0, 0, u32::MAX], [0, 1 << 31, 0, 0]] {
            let r = std::panic::catch_unwind(|| Q::gather(&base, bad));
            assert!(r.is_err(), "{bad:?} is out of bounds");
        }
        assert!(std::panic::catch_unwind(|| Q::gather(&[], [0; 4])).is_err());
        let j = Q::join(F64x2::new([1.0, -2.0]), 0.5);
        assert_eq!(j.to_array(), [1.0, -2.0, 0.5, 0.5]);
        assert_eq!(Q::splat(-0.0).to_array().map(bits), [bits(-0.0); 4]);
    }
}
