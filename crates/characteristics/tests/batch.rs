//! `DesignBatch::roll3` gives every design bit for bit (values and errors) what it gets alone
//! — `Corner::new`, `Context::new`, `Context::roll3` — for random designs, some of which do
//! not prepare or assemble, in every instruction set; and four valid designs take the
//! four-lane path in every instruction set (so the comparison tests it, not only the
//! one-by-one fallback).

use hardpoint_characteristics::{Context, DesignBatch, DesignError, DesignResult};
use hardpoint_kinematics::{Axle, Corner, Hardpoint, Hardpoints, Side, TravelAt, Vehicle};
use hardpoint_simd::{self as simd, Isa};
use proptest::prelude::*;

fn vulpes() -> Hardpoints {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    );
    let susp = hardpoint_kinematics::Suspension::load(path).expect("the example loads");
    susp.corner_hardpoints().expect("its frame is known")
}

fn vehicle(inboard: bool) -> Vehicle {
    Vehicle {
        wheelbase: 1530.0,
        cg_height: 300.0,
        drive_bias: 1.0,
        drive_inboard: inboard,
        brake_bias: 0.4,
        brake_inboard: !inboard,
        sprung_mass: None,
        unsprung_mass: None,
    }
}

/// One design alone, written out as a user would.
fn alone(hp: &Hardpoints, axle: Axle, v: &Vehicle, travel: f64, at: TravelAt) -> DesignResult {
    let corner = Corner::new(hp, Side::Left, 210.0)?;
    let ctx = Context::new(&corner, axle, v);
    Ok(ctx.roll3(&corner, travel, at)?)
}

fn isas() -> impl Iterator<Item = Isa> {
    [Isa::Baseline, Isa::Avx2Fma]
        .into_iter()
        .filter(|i| i.is_available())
}

/// A VulpesR variant: `offsets` added to its 30 coordinates, and then broken as `defect` says
/// (0: not; 1: LCA2 on LCA1; 2: a lower arm too short for 30 mm of travel; 3: a NaN; 4:
/// WCN inboard of SPN).
fn design(offsets: &[f64], defect: u8) -> Hardpoints {
    let mut hp = vulpes();
    for (k, d) in offsets.iter().enumerate() {
        hp.coordinates_mut()[k] += d;
    }
    match defect {
        1 => hp[Hardpoint::Lca2] = hp[Hardpoint::Lca1],
        2 => {
            // A lower arm of 20 mm cannot lift its ball joint 30 mm.
            let mid = (hp[Hardpoint::Lca1] + hp[Hardpoint::Lca2]) / 2.0;
            hp[Hardpoint::Lca3] = mid + hardpoint_kinematics::Point::new(0.0, 0.0, 20.0);
        }
        3 => hp[Hardpoint::Tr1].y = f64::NAN,
        4 => hp[Hardpoint::Spn].y = hp[Hardpoint::Wcn].y + 10.0,
        _ => {}
    }
    hp
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(192))]
    #[test]
    fn every_design_gets_what_it_gets_alone(
        designs in prop::collection::vec(
            (prop::collection::vec(-30.0..30.0f64, 30), prop_oneof![6 => Just(0u8), 1 => 1..5u8]),
            0..11,
        ),
        travel in prop_oneof![Just(0.0), Just(30.0), -90.0..90.0f64],
        front in any::<bool>(),
        inboard in any::<bool>(),
        wheel_centre in any::<bool>(),
    ) {
        let designs: Vec<Hardpoints> = designs.iter().map(|(o, d)| design(o, *d)).collect();
        let axle = if front { Axle::Front } else { Axle::Rear };
        let at = if wheel_centre { TravelAt::WheelCentre } else { TravelAt::Lca3 };
        let v = vehicle(inboard);
        let batch = DesignBatch::new(Side::Left, 210.0, axle, &v);
        for isa in isas() {
            let out = simd::with_isa(isa, || batch.roll3_all(&designs, travel, at));
            prop_assert_eq!(out.len(), designs.len());
            for (i, (hp, got)) in designs.iter().zip(&out).enumerate() {
                let want = simd::with_isa(isa, || alone(hp, axle, &v, travel, at));
                // Debug text: exact (shortest round trip), equal for NaN, and for errors.
                prop_assert_eq!(format!("{got:?}"), format!("{want:?}"), "design {}, {:?}", i, isa);
            }
        }
    }
}

#[test]
fn four_valid_designs_take_the_four_lanes_and_a_broken_one_does_not() {
    let v = vehicle(true);
    let batch = DesignBatch::new(Side::Left, 210.0, Axle::Rear, &v);
    let offsets = |s: f64| {
        (0..30)
            .map(|k| s * f64::from(k % 7) - 3.0)
            .collect::<Vec<_>>()
    };
    let mut designs: Vec<Hardpoints> = (0..4).map(|i| design(&offsets(f64::from(i)), 0)).collect();
    let mut out = vec![
        Err(DesignError::Geometry(
            hardpoint_kinematics::GeometryError::WheelRadius(0.0)
        ));
        4
    ];
    for isa in isas() {
        let lanes = simd::with_isa(isa, || {
            batch.roll3_four(&designs, 30.0, TravelAt::Lca3, &mut out)
        });
        assert!(lanes, "{isa:?}: four valid designs take the four lanes");
        for (hp, got) in designs.iter().zip(&out) {
            let want = alone(hp, Axle::Rear, &v, 30.0, TravelAt::Lca3);
            assert_eq!(format!("{got:?}"), format!("{want:?}"), "{isa:?}");
        }
    }
    // Travel 0 (the reference is the input itself) and the wheel-centre travel: one by one.
    assert!(!batch.roll3_four(&designs, 0.0, TravelAt::Lca3, &mut out));
    assert!(!batch.roll3_four(&designs, 30.0, TravelAt::WheelCentre, &mut out));
    // A design that does not assemble: one by one, for its error.
    designs[2] = design(&offsets(2.0), 2);
    assert!(!batch.roll3_four(&designs, 30.0, TravelAt::Lca3, &mut out));
    let all = batch.roll3_all(&designs, 30.0, TravelAt::Lca3);
    assert!(all[2].is_err(), "{:?}", all[2]);
    assert!(all[0].is_ok() && all[1].is_ok() && all[3].is_ok());
    // Fewer than four: nothing.
    assert!(!batch.roll3_four(&designs[..3], 30.0, TravelAt::Lca3, &mut out));
}
