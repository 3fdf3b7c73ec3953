//! The distance functions against brute-force sampling (`support`): each exact value is at
//! most the sampled one (the samples are points of the parts) and within the sampling's
//! resolution of it (every distance is 1-Lipschitz in the position along a segment).

mod support;

use hardpoint_kinematics::Point;
use hardpoint_packaging::distance::{RimCylinder, Shape, point_segment, segment_segment};
use proptest::prelude::*;
use support::*;

const N: usize = 400;

fn point() -> impl Strategy<Value = Point> {
    (-100.0..100.0f64, -100.0..100.0f64, -100.0..100.0f64).prop_map(|(x, y, z)| Point::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn segment_segment_matches_sampling(a0 in point(), a1 in point(), b0 in point(), b1 in point()) {
        let exact = segment_segment(&a0, &a1, &b0, &b1);
        let sampled = sampled_segment_distance(a0, a1, b0, b1, N);
        let resolution = ((a1 - a0).norm() + (b1 - b0).norm()) / (2 * N) as f64;
        prop_assert!(exact <= sampled + 1e-9, "{exact} > {sampled}");
        prop_assert!(sampled - exact <= resolution + 1e-9, "{exact} vs {sampled}");
        // Symmetric in the two segments and in each segment's direction.
        prop_assert!((segment_segment(&b1, &b0, &a0, &a1) - exact).abs() < 1e-9);
    }

    #[test]
    fn parallel_and_degenerate_segments_match_sampling(a0 in point(), d in point(), off in point(), k in -2.0..2.0f64) {
        // b is parallel to a (or a point when k = 0 is drawn near).
        let (a1, b0) = (a0 + d, a0 + off);
        let b1 = b0 + d * k;
        let exact = segment_segment(&a0, &a1, &b0, &b1);
        let sampled = sampled_segment_distance(a0, a1, b0, b1, N);
        let resolution = ((a1 - a0).norm() + (b1 - b0).norm()) / (2 * N) as f64;
        prop_assert!(exact <= sampled + 1e-9 && sampled - exact <= resolution + 1e-9, "{exact} vs {sampled}");
        let p = point_segment(&b0, &a0, &a1);
        prop_assert!((segment_segment(&b0, &b0, &a0, &a1) - p).abs() < 1e-12);
    }

    #[test]
    fn rim_room_matches_sampling(a in point(), b in point(), ax in point(), lo in -60.0..0.0f64, w in 1.0..120.0f64) {
        prop_assume!(ax.norm() > 1e-3);
        let axis = ax.normalize();
        let rim = RimCylinder { centre: Point::new(5.0, -3.0, 2.0), axis, radius: 90.0, lo, hi: lo + w };
        let exact = rim.room(&a, &b);
        let sampled = sampled_rim_room(rim.centre, axis, rim.radius, (rim.lo, rim.hi), a, b, 20 * N);
        match (exact, sampled) {
            (Some(e), Some(s)) => {
                prop_assert!(e <= s + 1e-9, "{e} > {s}");
                prop_assert!(s - e <= (b - a).norm() / (20 * N) as f64 + 1e-9, "{e} vs {s}");
            }
            (None, Some(s)) => prop_assert!(false, "no room found, sampled {s}"),
            // A segment that enters the rim's width for less than one sample spacing.
            (Some(_), None) => {}
            (None, None) => {}
        }
    }

    #[test]
    fn box_distance_matches_sampling(a in point(), b in point(), c in point(), h in point()) {
        let half = h.abs() / 2.0 + Point::repeat(1.0);
        let (min, max) = (c - half, c + half);
        let shape = Shape::Box { min, max };
        for p in [a, b, (a + b) / 2.0] {
            prop_assert!((shape.signed_distance(&p) - box_signed_distance(min, max, p)).abs() < 1e-9);
        }
        let exact = shape.segment_distance(&a, &b);
        let sampled = sampled_min(a, b, 20 * N, |p| box_signed_distance(min, max, p));
        prop_assert!(exact <= sampled + 1e-7, "{exact} > {sampled}");
        prop_assert!(sampled - exact <= (b - a).norm() / (40 * N) as f64 + 1e-7, "{exact} vs {sampled}");
    }

    #[test]
    fn cylinder_distance_matches_sampling(a in point(), b in point(), c0 in point(), c1 in point(), r in 1.0..50.0f64) {
        prop_assume!((c1 - c0).norm() > 1.0);
        let shape = Shape::Cylinder { a: c0, b: c1, radius: r };
        for p in [a, b, (a + b) / 2.0] {
            prop_assert!((shape.signed_distance(&p) - cylinder_signed_distance(c0, c1, r, p)).abs() < 1e-9);
        }
        let exact = shape.segment_distance(&a, &b);
        let sampled = sampled_min(a, b, 20 * N, |p| cylinder_signed_distance(c0, c1, r, p));
        prop_assert!(exact <= sampled + 1e-7, "{exact} > {sampled}");
        prop_assert!(sampled - exact <= (b - a).norm() / (40 * N) as f64 + 1e-7, "{exact} vs {sampled}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn segment_segment_matches_the_distance_by_cases(a0 in point(), a1 in point(), b0 in point(), b1 in point(), k in 0usize..4) {
        // Also nearly parallel and degenerate pairs.
        let b1 = match k {
            0 => b1,
            1 => b0 + (a1 - a0) * 0.7,
            2 => b0 + (a1 - a0) * -1.3 + Point::new(1e-9, 0.0, 0.0),
            _ => b0,
        };
        let exact = segment_segment(&a0, &a1, &b0, &b1);
        let cases = segment_distance_by_cases(a0, a1, b0, b1);
        prop_assert!((exact - cases).abs() <= 1e-9 * (1.0 + cases), "{exact} vs {cases}");
    }
}

#[test]
fn hand_worked_distances() {
    let p = |x, y, z| Point::new(x, y, z);
    // Crossing skew lines 10 apart.
    let d = segment_segment(
        &p(-1.0, 0.0, 0.0),
        &p(1.0, 0.0, 0.0),
        &p(0.0, -1.0, 10.0),
        &p(0.0, 1.0, 10.0),
    );
    assert!((d - 10.0).abs() < 1e-12);
    // End to end: (1,0,0) to (4,4,0) is 5.
    let d = segment_segment(
        &p(0.0, 0.0, 0.0),
        &p(1.0, 0.0, 0.0),
        &p(4.0, 4.0, 0.0),
        &p(9.0, 4.0, 0.0),
    );
    assert!((d - 5.0).abs() < 1e-12);
    // A plane: the half-space z > 2 (normal into it); the segment reaches z = 3, 1 mm in.
    let plane = Shape::Plane {
        point: p(0.0, 0.0, 2.0),
        normal: p(0.0, 0.0, 1.0),
    };
    assert!((plane.segment_distance(&p(0.0, 0.0, -5.0), &p(0.0, 0.0, 3.0)) + 1.0).abs() < 1e-12);
    // Rim of radius 100 about y through the origin, −50..50: a segment from (0, 0, 60) to
    // (0, 100, 90) is inside the width up to y = 50, z = 75: room 25.
    let rim = RimCylinder {
        centre: p(0.0, 0.0, 0.0),
        axis: p(0.0, 1.0, 0.0),
        radius: 100.0,
        lo: -50.0,
        hi: 50.0,
    };
    assert!((rim.room(&p(0.0, 0.0, 60.0), &p(0.0, 100.0, 90.0)).unwrap() - 25.0).abs() < 1e-12);
    assert_eq!(rim.room(&p(0.0, 60.0, 60.0), &p(0.0, 100.0, 90.0)), None);
}
