//! Inputs found by the `pose_solver` fuzz target (`fuzz/`), kept as regression tests.
//!
//! `Corner::new` accepts these corners (they assemble), but at their reference the
//! characteristics were not finite. Suspension files reject such geometries since the
//! fuzzing (spin axis over 60° from lateral, kingpin over 60° from vertical: see
//! `crates/kinematics/tests/fuzz_regressions.rs`); the fixes in the formulas are described on
//! each test. Each test states the outcome of every position it solves: a position whose
//! characteristics are all finite, or the error that names the undefined one.

use hardpoint_characteristics::{Analyser, Params};
use hardpoint_kinematics::{Axle, Corner, Hardpoints, Mode, PoseError, Side, TravelAt, Vehicle};

fn vehicle() -> Vehicle {
    Vehicle {
        wheelbase: 1530.0,
        cg_height: 300.0,
        drive_bias: 1.0,
        drive_inboard: true,
        brake_bias: 0.4,
        brake_inboard: false,
        sprung_mass: None,
        unsprung_mass: None,
    }
}

/// The position at `travel` (rack centred): its error, or, when it solves, a panic naming
/// every characteristic that is `Some` but not finite.
fn finite_or_error(a: &Analyser, travel: f64, mode: Mode, at: TravelAt) -> Result<(), PoseError> {
    let p = a.position(travel, 0.0, mode, at)?;
    let bad: Vec<String> = p
        .characteristics
        .iter()
        .filter_map(|(c, v)| {
            v.filter(|v| !v.is_finite())
                .map(|v| format!("{} = {v}", c.key()))
        })
        .collect();
    assert!(bad.is_empty(), "travel {travel}, {mode}, {at}: {bad:?}");
    Ok(())
}

/// A wheel lying flat: SPN 1.34 km below WCN (VulpesR with offsets), so the spin axis is
/// within 2e-5 of vertical. `camber = −asin(a·n)` with `a·n` a rounding above 1 is NaN.
/// Fixed: the sine is clamped into [−1, 1] before `asin`; and the
/// contact patch fix of `crates/kinematics/tests/fuzz_regressions.rs`.
#[test]
fn flat_wheel_has_finite_camber() {
    let base: [[f64; 3]; 10] = [
        [-2038.67, 411.71, 132.32],
        [-2241.15, 408.20, 126.21],
        [-2135.0, 600.0, 140.0],
        [-2040.56, 416.25, 275.20],
        [-2241.48, 417.31, 270.74],
        [-2153.0, 578.0, 315.0],
        [-2234.8, 411.45, 194.6],
        [-2225.0, 582.0, 220.0],
        [-2143.6, 620.5, 220.07],
        [-2143.6, 595.5, 219.34],
    ];
    let d: [[i16; 3]; 10] = [
        [-18277, -25701, -25701],
        [-25701, -25704, -25701],
        [-25701, -25701, -25701],
        [-17509, -25701, -25701],
        [-17509, 25700, -25756],
        [-25732, -25701, -25701],
        [-25701, -25701, -25701],
        [-4288, -3585, -25701],
        [16191, 16191, 16191],
        [16191, 16191, -25701],
    ];
    let mut p = base;
    for (pt, di) in p.iter_mut().zip(&d) {
        for (c, &o) in pt.iter_mut().zip(di) {
            *c += f64::from(o) * 32.0;
        }
    }
    let corner = Corner::new(
        &Hardpoints::from_arrays(p),
        Side::Right,
        0.0004767922794117723,
    )
    .expect("assembles");
    let a = Analyser::from_corner(
        corner,
        Params {
            axle: Axle::Front,
            vehicle: vehicle(),
        },
    );
    for t in [0.0, 0.6227112994474523, -0.6227112994474523] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            for mode in [Mode::Roll, Mode::Bump] {
                let r = finite_or_error(&a, t, mode, at);
                assert_eq!(r, Ok(()), "travel {t}, {mode}, {at}");
            }
        }
    }
}

/// A kingpin axis parallel to the ground (LCA3 and UCA3 both at height ~1e-307): the axis
/// never meets the ground, and `caster_trail`, `scrub_radius`, `kingpin_offset` divide by
/// `k·n = 0` (infinite). Fixed: a position whose characteristics are not all finite is the
/// error `PoseError::Undefined` naming the first such characteristic. (Considered: these
/// three becoming `None` (as the
/// roll centre is for parallel lines) when `|k·n| ≤ PARALLEL_EPS |k|`, which changes their type
/// to `Option<f64>` — or `Corner::new` rejecting a kingpin more than 60° from vertical, as
/// suspension files now do.)
#[test]
fn horizontal_kingpin_has_finite_or_undefined_trail() {
    let p: [[f64; 3]; 10] = [
        [32.501960707645786, -8192.000000029919, 32.50196084415211],
        [
            32.501960784313724,
            0.00030894559972547016,
            0.0004767922794117647,
        ],
        [
            33.48241433559314,
            -8576.501960784313,
            4.3459847853655064e-308,
        ],
        [32.501960784313724, 32.501960784313724, -8831.465686231968],
        [
            -1.0852903059956037e-175,
            -7.741985699969735e-176,
            0.0004767922797398961,
        ],
        [
            2.0087766792261757e-139,
            32.50195731368719,
            9.03851042324809e-308,
        ],
        [2.0, -8815.465686231968, -8.923258480560255e-175],
        [
            0.0004851584341007493,
            0.0004767922794117647,
            0.0004768250254771934,
        ],
        [
            0.0004767922794117647,
            0.0004770307022139049,
            -8577.517555147058,
        ],
        [
            0.00017736098556740164,
            0.0004767922794117647,
            0.0004767922794118202,
        ],
    ];
    let corner = Corner::new(
        &Hardpoints::from_arrays(p),
        Side::Right,
        0.0006070049698738491,
    )
    .expect("assembles");
    let a = Analyser::from_corner(
        corner,
        Params {
            axle: Axle::Rear,
            vehicle: vehicle(),
        },
    );
    assert_eq!(
        finite_or_error(&a, 0.0, Mode::Roll, TravelAt::Lca3),
        Err(PoseError::Undefined {
            characteristic: "caster_trail",
            travel: 0.0,
            steer: 0.0
        })
    );
}
