//! The run-time choice of the instruction set: [`dispatch`], [`Isa`].

use crate::lanes::FourLanes;
use std::cell::Cell;
use std::sync::atomic::{AtomicU8, Ordering};

/// An instruction set [`dispatch`] can run a computation in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Isa {
    /// What the build targets: SSE2 on x86-64, whatever the target has elsewhere.
    Baseline,
    /// x86-64 with AVX2 and FMA.
    Avx2Fma,
}

impl Isa {
    /// A short name: `"baseline"` or `"avx2+fma"`.
    ///
    /// ```
    /// assert_eq!(hardpoint_simd::Isa::Avx2Fma.name(), "avx2+fma");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Isa::Baseline => "baseline",
            Isa::Avx2Fma => "avx2+fma",
        }
    }

    /// Whether this processor can run it.
    ///
    /// ```
    /// assert!(hardpoint_simd::Isa::Baseline.is_available());
    /// ```
    pub fn is_available(self) -> bool {
        match self {
            Isa::Baseline => true,
            Isa::Avx2Fma => avx2_fma_available(),
        }
    }

    /// Runs `f` in four `f64` lanes ([`FourLanes`]): in one AVX register if this is
    /// [`Isa::Avx2Fma`] and the processor has it, else in two SSE2 pairs. The same bits either
    /// way: every lane operation is the IEEE operation of that lane. Call it from code that
    /// [`dispatch`] compiled for this instruction set (`isa` its argument), where the
    /// four-lane operations are single instructions.
    ///
    /// ```
    /// use hardpoint_simd::lanes::{FourLanes, Lane4};
    /// use hardpoint_simd::Isa;
    /// struct Sum;
    /// impl FourLanes for Sum {
    ///     type Output = f64;
    ///     fn run<Q: Lane4>(self) -> f64 {
    ///         (Q::from_fn(|i| i as f64) + Q::from_fn(|_| 1.0)).to_array().iter().sum()
    ///     }
    /// }
    /// assert_eq!(Isa::Baseline.four_lanes(Sum), 10.0);
    /// if Isa::Avx2Fma.is_available() {
    ///     assert_eq!(Isa::Avx2Fma.four_lanes(Sum), 10.0);
    /// }
    /// ```
    #[inline(always)]
    pub fn four_lanes<F: FourLanes>(self, f: F) -> F::Output {
        #[cfg(target_arch = "x86_64")]
        if self == Isa::Avx2Fma && avx2_fma_available() {
            // The one place an `F64x4` comes to exist: on a processor with AVX2 and FMA.
            return f.run::<crate::lanes::quad::F64x4>();
        }
        f.run::<crate::lanes::pairs::F64x2x2>()
    }

    fn code(self) -> u8 {
        match self {
            Isa::Baseline => BASELINE,
            Isa::Avx2Fma => AVX2_FMA,
        }
    }
}

const UNKNOWN: u8 = 0;
const BASELINE: u8 = 1;
const AVX2_FMA: u8 = 2;

/// The process's choice, made at the first dispatch.
static CHOSEN: AtomicU8 = AtomicU8::new(UNKNOWN);

thread_local! {
    /// The choice of [`with_isa`] on this thread, or `UNKNOWN`.
    static FORCED: Cell<u8> = const { Cell::new(UNKNOWN) };
}

/// Whether the processor has AVX2 and FMA: `UNKNOWN` until first asked, then `BASELINE`
/// (no) or `AVX2_FMA` (yes). A load and a compare where [`Isa::four_lanes`] asks, instead of
/// the call that `is_x86_feature_detected!` makes.
#[cfg(target_arch = "x86_64")]
static DETECTED: AtomicU8 = AtomicU8::new(UNKNOWN);

#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn avx2_fma_available() -> bool {
    match DETECTED.load(Ordering::Relaxed) {
        AVX2_FMA => true,
        BASELINE => false,
        _ => detect(),
    }
}

#[cfg(target_arch = "x86_64")]
#[cold]
fn detect() -> bool {
    let yes =
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
    DETECTED.store(if yes { AVX2_FMA } else { BASELINE }, Ordering::Relaxed);
    yes
}

#[cfg(not(target_arch = "x86_64"))]
fn avx2_fma_available() -> bool {
    false
}

/// The instruction set [`dispatch`] uses on this thread: the one [`with_isa`] set, else the
/// best this processor has (`Baseline` if `HARDPOINT_SIMD=baseline` was set when the
/// process first asked).
///
/// ```
/// use hardpoint_simd::{self as simd, Isa};
/// assert!(simd::isa().is_available());
/// assert_eq!(simd::with_isa(Isa::Baseline, simd::isa), Isa::Baseline);
/// ```
#[inline]
pub fn isa() -> Isa {
    let code = match FORCED.with(Cell::get) {
        UNKNOWN => chosen(),
        forced => forced,
    };
    if code == AVX2_FMA {
        Isa::Avx2Fma
    } else {
        Isa::Baseline
    }
}

#[inline]
fn chosen() -> u8 {
    match CHOSEN.load(Ordering::Relaxed) {
        UNKNOWN => choose(),
        code => code,
    }
}

#[cold]
fn choose() -> u8 {
    let baseline = std::env::var_os("HARDPOINT_SIMD").is_some_and(|v| v == "baseline");
    let code = if !baseline && avx2_fma_available() {
        AVX2_FMA
    } else {
        BASELINE
    };
    CHOSEN.store(code, Ordering::Relaxed);
    code
}

/// Runs `f` with [`dispatch`] on this thread using `isa` (or `Baseline` where this processor
/// does not have it), then restores the previous choice — also when `f` panics. For tests and
/// benchmarks that compare the instruction sets.
///
/// ```
/// use hardpoint_simd::{self as simd, Isa};
/// let x = simd::with_isa(Isa::Baseline, || simd::dispatch(|isa| (isa, 0.1_f64 + 0.2)));
/// assert_eq!(x, (Isa::Baseline, 0.1 + 0.2));
/// ```
pub fn with_isa<R>(isa: Isa, f: impl FnOnce() -> R) -> R {
    struct Restore(u8);
    impl Drop for Restore {
        fn drop(&mut self) {
            FORCED.with(|c| c.set(self.0));
        }
    }
    let code = if isa.is_available() {
        isa.code()
    } else {
        BASELINE
    };
    let _restore = Restore(FORCED.with(|c| c.replace(code)));
    f()
}

/// Runs `f` compiled for the best instruction set of this processor ([`isa`]), which it is
/// given: a constant in each compiled copy, so that `f` can choose a different algorithm per
/// instruction set at no cost (the characteristics take four lanes at once with AVX).
///
/// Only what is inlined into `f` is compiled for it: give it the whole hot loop (or
/// evaluation), whose functions are `#[inline]` or generic, and mark a large `f`
/// `#[inline(always)]` (it is called from two places, one per instruction set). `Corner::new`
/// and `Context::new` are `#[inline(always)]` for this reason; `Context::roll3` and
/// `Context::roll3_values` dispatch themselves (inlined into an AVX2 caller, at the cost of
/// one more test).
///
/// ```
/// use hardpoint_simd as simd;
/// let x: Vec<f64> = (0..64).map(|i| 0.01 * f64::from(i)).collect();
/// // The whole loop compiled for the instruction set chosen: the same sum in every one.
/// let sum = |isa| simd::with_isa(isa, || simd::dispatch(|_| x.iter().map(|v| v * v).sum::<f64>()));
/// assert_eq!(sum(simd::Isa::Baseline), sum(simd::isa()));
/// ```
#[inline(always)]
pub fn dispatch<R>(f: impl FnOnce(Isa) -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    if isa() == Isa::Avx2Fma {
        // SAFETY: `isa()` is `Avx2Fma` only where the processor has AVX2 and FMA
        // (`with_isa` checks `is_available`, `choose` detects them).
        return unsafe { avx2_fma(f) };
    }
    baseline(f)
}

/// `f(Baseline)` in a function of its own, as `avx2_fma` (compiled into the caller beside
/// the call of `avx2_fma`, the code of `f` took more instructions).
#[inline(never)]
fn baseline<R>(f: impl FnOnce(Isa) -> R) -> R {
    f(Isa::Baseline)
}

/// `f(Avx2Fma)`, compiled with AVX2 and FMA enabled.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
fn avx2_fma<R>(f: impl FnOnce(Isa) -> R) -> R {
    f(Isa::Avx2Fma)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_isa_sets_and_restores_the_choice_also_on_panic() {
        let before = isa();
        assert_eq!(with_isa(Isa::Baseline, isa), Isa::Baseline);
        assert_eq!(isa(), before);
        let nested = with_isa(Isa::Baseline, || with_isa(Isa::Avx2Fma, isa));
        assert_eq!(
            nested,
            if Isa::Avx2Fma.is_available() {
                Isa::Avx2Fma
            } else {
                Isa::Baseline
            }
        );
        let caught = std::panic::catch_unwind(|| with_isa(Isa::Baseline, || panic!("inside")));
        assert!(caught.is_err());
        assert_eq!(isa(), before);
    }

    #[test]
    fn the_choice_is_available_and_names_are_distinct() {
        assert!(isa().is_available());
        assert_ne!(Isa::Baseline.name(), Isa::Avx2Fma.name());
        #[cfg(not(target_arch = "x86_64"))]
        assert_eq!(isa(), Isa::Baseline);
    }
}
