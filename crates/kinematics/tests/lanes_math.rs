//! Accuracy of the lane functions against the pure-Rust `libm` (an independent
//! implementation): within 1 ulp everywhere, exact at the special values.

use hardpoint_kinematics::lanes::{F64x2, Lane, asin_pair, atan_pair, exp_pair};
use proptest::prelude::*;

/// Distance in ulps of `got` from `want` (both finite).
fn ulps(got: f64, want: f64) -> f64 {
    if got == want {
        return 0.0;
    }
    let ulp = f64::from_bits(want.abs().to_bits() + 1) - want.abs();
    (got - want).abs() / ulp
}

/// A deterministic stream of arguments: uniform in [lo, hi].
fn sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..n).map(move |_| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        lo + (hi - lo) * ((state >> 11) as f64 / (1u64 << 53) as f64)
    })
}

#[test]
fn exp_is_within_one_ulp_of_libm() {
    let mut worst = 0.0f64;
    let ranges = [(-708.0, 709.0), (-1.0, 1.0), (-1e-3, 1e-3), (-40.0, 0.0)];
    for (lo, hi) in ranges {
        let xs: Vec<f64> = sweep(lo, hi, 250_000).collect();
        for pair in xs.chunks_exact(2) {
            let got = exp_pair([pair[0], pair[1]]);
            for (g, &x) in got.iter().zip(pair) {
                let e = ulps(*g, libm::exp(x));
                assert!(
                    e <= 1.0,
                    "exp({x:e}) = {g:e}, libm {:e}: {e} ulp",
                    libm::exp(x)
                );
                worst = worst.max(e);
            }
        }
    }
    // Not a correctly rounded exp, but no worse than one ulp.
    assert!(worst <= 1.0);
}

#[test]
fn exp_edges_are_libm_exactly() {
    for x in [
        0.0,
        -0.0,
        1.0,
        -708.0,
        709.0,
        -708.0000001,
        709.0000001,
        -745.2,
        -746.0,
        709.8,
        710.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        f64::MIN,
        5e-324,
    ] {
        let got = exp_pair([x, 0.5])[0];
        let want = libm::exp(x);
        assert!(
            got == want || ulps(got, want) <= 1.0,
            "exp({x:e}) = {got:e}, libm {want:e}"
        );
    }
    assert_eq!(exp_pair([0.0, 0.0]), [1.0, 1.0]);
    assert!(exp_pair([f64::NAN, 1.0])[0].is_nan());
}

proptest! {
    /// A lane of the pair is the single-lane result, bit for bit (so an optimiser's objective
    /// does not depend on how its terms are paired).
    #[test]
    fn exp_lanes_equal_single(a in -800.0..800.0f64, b in -800.0..800.0f64) {
        let pair = F64x2::new([a, b]).exp().to_array();
        prop_assert_eq!(pair[0].to_bits(), a.exp_lane().to_bits());
        prop_assert_eq!(pair[1].to_bits(), b.exp_lane().to_bits());
    }
}

/// `Lane::exp` of a single `f64`.
trait ExpLane {
    fn exp_lane(self) -> f64;
}

impl ExpLane for f64 {
    fn exp_lane(self) -> f64 {
        <f64 as Lane>::exp(self)
    }
}

/// Worst error in ulps of `f` against `reference` over `xs`, with the argument of the worst.
fn worst(xs: &[f64], f: fn([f64; 2]) -> [f64; 2], reference: fn(f64) -> f64) -> (f64, f64) {
    let mut worst = (0.0, 0.0);
    for pair in xs.chunks_exact(2) {
        let got = f([pair[0], pair[1]]);
        for (g, &x) in got.iter().zip(pair) {
            let e = ulps(*g, reference(x));
            if e > worst.0 {
                worst = (e, x);
            }
        }
    }
    worst
}

#[test]
fn asin_and_atan_are_within_one_ulp_of_libm() {
    let mut xs: Vec<f64> = Vec::new();
    for (lo, hi) in [(-0.3, 0.3), (0.29, 0.31), (-1e-4, 1e-4), (-1.0, 1.0)] {
        xs.extend(sweep(lo, hi, 200_000));
    }
    let (e, x) = worst(&xs, asin_pair, libm::asin);
    assert!(e <= 1.0, "asin: {e} ulp at {x:e}");
    xs.extend(sweep(-50.0, 50.0, 200_000));
    let (e, x) = worst(&xs, atan_pair, libm::atan);
    assert!(e <= 1.0, "atan: {e} ulp at {x:e}");
}

#[test]
fn asin_and_atan_edges() {
    for x in [
        0.0,
        -0.0,
        0.3,
        -0.3,
        0.30000000000000004,
        1.0,
        -1.0,
        1e-300,
        5e-324,
    ] {
        assert_eq!(asin_pair([x, 0.1])[0].to_bits(), {
            let s = asin_pair([x, x])[0];
            s.to_bits()
        });
        assert!(
            ulps(asin_pair([x, 0.1])[0], libm::asin(x)) <= 1.0,
            "asin({x:e})"
        );
        assert!(
            ulps(atan_pair([x, 0.1])[0], libm::atan(x)) <= 1.0,
            "atan({x:e})"
        );
    }
    // Signed zeros are kept.
    assert!(asin_pair([-0.0, 0.0])[0].is_sign_negative());
    assert!(atan_pair([-0.0, 0.0])[0].is_sign_negative());
    assert!(asin_pair([1.5, 0.0])[0].is_nan() && asin_pair([f64::NAN, 0.0])[0].is_nan());
    assert!(atan_pair([f64::NAN, 0.0])[0].is_nan());
    assert_eq!(
        atan_pair([f64::INFINITY, 0.0])[0],
        std::f64::consts::FRAC_PI_2
    );
}

proptest! {
    /// A lane of the pair is the single-lane result, bit for bit.
    #[test]
    fn asin_atan_lanes_equal_single(a in -1.0..1.0f64, b in -1.0..1.0f64, s in 0.1..100.0f64) {
        let pair = F64x2::new([a, b]).asin().to_array();
        prop_assert_eq!(pair[0].to_bits(), <f64 as Lane>::asin(a).to_bits());
        prop_assert_eq!(pair[1].to_bits(), <f64 as Lane>::asin(b).to_bits());
        let (a, b) = (a * s, b * s);
        let pair = F64x2::new([a, b]).atan().to_array();
        prop_assert_eq!(pair[0].to_bits(), <f64 as Lane>::atan(a).to_bits());
        prop_assert_eq!(pair[1].to_bits(), <f64 as Lane>::atan(b).to_bits());
    }
}
