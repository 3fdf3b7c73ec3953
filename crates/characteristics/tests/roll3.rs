//! `Analyser::roll3` (the optimiser's fast path: both poses in one two-lane solve, each the
//! other's opposite wheel) gives bit for bit what three `Analyser::position` calls give —
//! values and errors — for random corners, travels and both travel measures; and
//! `Analyser::position` itself (both wheels in one two-lane solve) gives bit for bit what the
//! general path gives: two single solves and `Context::characteristics` of the two poses.
//! `roll3` and `roll3_values` are checked in every instruction set (`simd::with_isa`): four
//! lanes in one AVX2 register, or in two SSE2 pairs.

use hardpoint_characteristics::{
    Analyser, Characteristic, Characteristics, Params, Roll3Position, Roll3Request,
};
use hardpoint_kinematics::{
    Axle, Corner, Hardpoints, Mode, Pose, PoseError, Side, TravelAt, Vehicle,
};
use hardpoint_simd::{self as simd, Isa};

/// Every instruction set `simd::dispatch` can choose on this processor.
fn isas() -> impl Iterator<Item = Isa> {
    [Isa::Baseline, Isa::Avx2Fma]
        .into_iter()
        .filter(|i| i.is_available())
}
use proptest::prelude::*;

/// VulpesR rear (the shipped example) in the corner frame (x forward, y outboard, z up).
fn vulpes() -> [[f64; 3]; 10] {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    );
    let susp = hardpoint_kinematics::Suspension::load(path).expect("the example loads");
    susp.corner_hardpoints()
        .expect("its frame is known")
        .to_arrays()
}

fn params(axle: Axle, drive_inboard: bool) -> Params {
    Params {
        axle,
        vehicle: Vehicle {
            wheelbase: 1530.0,
            cg_height: 300.0,
            drive_bias: 1.0,
            drive_inboard,
            brake_bias: 0.4,
            brake_inboard: !drive_inboard,
            sprung_mass: None,
            unsprung_mass: None,
        },
    }
}

/// VulpesR with `offsets` (mm, 30 coordinates) added, on the front or rear axle, or `None`
/// when that corner does not assemble.
fn perturbed(offsets: &[f64], front: bool, inboard: bool) -> Option<Analyser> {
    let mut p = vulpes();
    for (k, d) in offsets.iter().enumerate() {
        p[k / 3][k % 3] += d;
    }
    let corner = Corner::new(&Hardpoints::from_arrays(p), Side::Left, 210.0).ok()?;
    let axle = if front { Axle::Front } else { Axle::Rear };
    Some(Analyser::from_corner(corner, params(axle, inboard)))
}

fn check(a: &Analyser, travel: f64, at: TravelAt) {
    for isa in isas() {
        check_in(a, travel, at, isa);
    }
}

fn check_in(a: &Analyser, travel: f64, at: TravelAt, isa: Isa) {
    let fast = simd::with_isa(isa, || a.roll3(travel, at));
    let slow: Result<Vec<_>, _> = [-travel, 0.0, travel]
        .iter()
        .map(|&t| {
            a.position(t, 0.0, Mode::Roll, at)
                .map(|p| p.characteristics)
        })
        .collect();
    match (fast, slow) {
        (Ok(f), Ok(s)) => {
            for (i, (f, s)) in f.iter().zip(&s).enumerate() {
                // Debug text: exact (shortest round trip) and equal for NaN.
                assert_eq!(
                    format!("{f:?}"),
                    format!("{s:?}"),
                    "position {i}, travel {travel}, {isa:?}"
                );
            }
        }
        (Err(f), Err(s)) => {
            // roll3 reports a pose that does not close as that pose's own error; the positions
            // report it as the opposite wheel of the position before it.
            let s = match s {
                PoseError::OppositeWheel {
                    joint,
                    travel,
                    steer,
                } => PoseError::Unreachable {
                    joint,
                    travel,
                    steer,
                },
                e => e,
            };
            assert_eq!(format!("{f:?}"), format!("{s:?}"), "travel {travel}")
        }
        (f, s) => panic!("travel {travel}: roll3 {f:?}, positions {s:?}"),
    }
}

#[test]
fn vulpes_roll3_equals_positions() {
    let hp = Hardpoints::from_arrays(vulpes());
    let a = Analyser::from_corner(
        Corner::new(&hp, Side::Left, 210.0).unwrap(),
        params(Axle::Rear, true),
    );
    for travel in [30.0, -30.0, 0.0, -0.0, 1e-12, 12.5, 90.0, 250.0, f64::NAN] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            check(&a, travel, at);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn random_corners_roll3_equals_positions(
        offsets in prop::collection::vec(-40.0..40.0f64, 30),
        travel in prop_oneof![Just(0.0), -80.0..80.0f64],
        front in any::<bool>(),
        inboard in any::<bool>(),
        wheel_centre in any::<bool>(),
    ) {
        let Some(a) = perturbed(&offsets, front, inboard) else {
            return Ok(());
        };
        let at = if wheel_centre { TravelAt::WheelCentre } else { TravelAt::Lca3 };
        check(&a, travel, at);
    }
}

/// `Analyser::position` against the general path, written out: the pose and the opposite
/// wheel solved one by one, the characteristics of the two prepared poses.
fn check_position(a: &Analyser, travel: f64, steer: f64, mode: Mode, at: TravelAt) {
    let (corner, ctx) = (a.corner(), a.context());
    let general = || -> Result<(Pose, Pose, Characteristics), PoseError> {
        let pose = corner.solve(travel, steer, at)?;
        let other_travel = if mode == Mode::Roll { -travel } else { travel };
        let other = corner
            .solve_rack(other_travel, -corner.rack_outboard(steer), at)
            .map_err(|e| e.with_steer(steer))?;
        let c = ctx.characteristics(mode, &ctx.prepare(&pose), &ctx.prepare(&other));
        c.check(travel, steer)?;
        Ok((pose, other, c))
    };
    match (a.position(travel, steer, mode, at), general()) {
        (Ok(p), Ok((pose, other, c))) => {
            let what = format!("travel {travel}, steer {steer}, {mode:?}");
            assert_eq!(
                format!("{:?}", p.characteristics),
                format!("{c:?}"),
                "{what}"
            );
            assert_eq!(format!("{:?}", p.pose), format!("{pose:?}"), "{what}");
            // The opposite pose's points (its rack is −0 where the general path reuses a
            // pose solved at +0).
            let points = |q: &Pose| {
                format!(
                    "{:?}",
                    [q.lca3, q.uca3, q.tr1, q.tr2, q.wcn, q.spn, q.cp, q.axis]
                )
            };
            assert_eq!(points(&p.other), points(&other), "{what}");
        }
        // Errors: the position's own wording is tested elsewhere; both must fail.
        (Err(_), Err(_)) => {}
        (p, g) => panic!("travel {travel}, steer {steer}, {mode:?}: {p:?} vs {g:?}"),
    }
}

#[test]
fn vulpes_positions_equal_the_general_path() {
    let hp = Hardpoints::from_arrays(vulpes());
    let a = Analyser::from_corner(
        Corner::new(&hp, Side::Left, 210.0).unwrap(),
        params(Axle::Rear, true),
    );
    for travel in [30.0, -30.0, 0.0, -0.0, 1e-12, 12.5, 90.0, 250.0, f64::NAN] {
        for steer in [0.0, -0.0, 7.5, -20.0, 1e-13, f64::INFINITY] {
            for mode in [Mode::Roll, Mode::Bump] {
                check_position(&a, travel, steer, mode, TravelAt::Lca3);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn random_positions_equal_the_general_path(
        offsets in prop::collection::vec(-40.0..40.0f64, 30),
        travel in prop_oneof![Just(0.0), -80.0..80.0f64],
        steer in prop_oneof![Just(0.0), -30.0..30.0f64],
        front in any::<bool>(),
        inboard in any::<bool>(),
        bump in any::<bool>(),
    ) {
        let Some(a) = perturbed(&offsets, front, inboard) else {
            return Ok(());
        };
        let mode = if bump { Mode::Bump } else { Mode::Roll };
        check_position(&a, travel, steer, mode, TravelAt::Lca3);
    }
}

/// Every key at every position: `roll3_values` gives bit for bit what `roll3` gives, for any
/// subset of slots (so the groups it skips never change what it computes).
fn check_values(a: &Analyser, travel: f64, at: TravelAt, picks: &[(usize, usize)]) {
    for isa in isas() {
        simd::with_isa(isa, || check_values_in(a, travel, at, picks));
    }
}

fn check_values_in(a: &Analyser, travel: f64, at: TravelAt, picks: &[(usize, usize)]) {
    let ctx = a.context();
    let slots: Vec<(Roll3Position, Characteristic)> = picks
        .iter()
        .map(|&(p, c)| (Roll3Position::ALL[p % 3], Characteristic::ALL[c % 26]))
        .collect();
    let request = Roll3Request::new(slots.iter().copied());
    let mut out = vec![0.0; slots.len()];
    let got = ctx.roll3_values(a.corner(), travel, at, &request, &mut out);
    // roll3 in the baseline instruction set, whatever this one is.
    match simd::with_isa(Isa::Baseline, || ctx.roll3(a.corner(), travel, at)) {
        Ok(all) => {
            let want: Option<Vec<f64>> =
                slots.iter().map(|&(p, c)| all[p as usize].get(c)).collect();
            match want {
                // Every requested value defined in roll3: the same bits.
                Some(want) => {
                    got.unwrap();
                    for (k, (p, c)) in slots.iter().enumerate() {
                        let (o, w) = (out[k].to_bits(), want[k].to_bits());
                        assert_eq!(o, w, "{p:?} {c:?} travel {travel}, {:?}", simd::isa());
                    }
                }
                // One is undefined (`None`, e.g. parallel arms): an error naming one.
                None => assert!(matches!(got, Err(PoseError::Undefined { .. }))),
            }
        }
        // A pose that does not assemble fails both alike; roll3 may also fail on a value that
        // was not requested.
        Err(e @ (PoseError::Unreachable { .. } | PoseError::NotFinite { .. })) => {
            assert_eq!(format!("{:?}", got.unwrap_err()), format!("{e:?}"));
        }
        Err(_) => {}
    }
}

#[test]
fn vulpes_roll3_values_equal_roll3() {
    let hp = Hardpoints::from_arrays(vulpes());
    let a = Analyser::from_corner(
        Corner::new(&hp, Side::Left, 210.0).unwrap(),
        params(Axle::Rear, true),
    );
    let every: Vec<(usize, usize)> = (0..3).flat_map(|p| (0..26).map(move |c| (p, c))).collect();
    for travel in [30.0, 0.0, 12.5, 250.0] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            check_values(&a, travel, at, &every);
            for &one in &every {
                check_values(&a, travel, at, &[one]);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn random_roll3_values_equal_roll3(
        offsets in prop::collection::vec(-40.0..40.0f64, 30),
        travel in prop_oneof![Just(0.0), -80.0..80.0f64],
        picks in prop::collection::vec((0..3usize, 0..26usize), 1..30),
        front in any::<bool>(),
        wheel_centre in any::<bool>(),
    ) {
        let Some(a) = perturbed(&offsets, front, front) else {
            return Ok(());
        };
        let at = if wheel_centre { TravelAt::WheelCentre } else { TravelAt::Lca3 };
        check_values(&a, travel, at, &picks);
    }
}

/// Arms parallel to the ground at the reference: both CP–IC lines are horizontal, the roll
/// centre is undefined there (`None` in `roll3`), and `roll3_values` names it as an error.
#[test]
fn an_undefined_requested_value_is_an_error_naming_it() {
    let mut p = vulpes();
    for i in [0, 1, 2] {
        p[i][2] = 132.32; // LCA1, LCA2, LCA3 at one height
    }
    for i in [3, 4, 5] {
        p[i][2] = 275.2; // UCA1, UCA2, UCA3 at one height
    }
    let corner = Corner::new(&Hardpoints::from_arrays(p), Side::Left, 210.0).unwrap();
    let a = Analyser::from_corner(corner, params(Axle::Rear, true));
    let [_, reference, _] = a.roll3(30.0, TravelAt::Lca3).unwrap();
    assert_eq!(reference.roll_centre_height, None);
    let request = Roll3Request::new([
        (Roll3Position::Up, Characteristic::Camber),
        (Roll3Position::Reference, Characteristic::RollCentreHeight),
    ]);
    let mut out = [0.0; 2];
    let got = a
        .context()
        .roll3_values(a.corner(), 30.0, TravelAt::Lca3, &request, &mut out);
    assert_eq!(
        got,
        Err(PoseError::Undefined {
            characteristic: "roll_centre_height",
            travel: 0.0,
            steer: 0.0
        })
    );
    // Without it, the same design evaluates.
    let request = Roll3Request::new([(Roll3Position::Up, Characteristic::Camber)]);
    let mut out = [0.0; 1];
    a.context()
        .roll3_values(a.corner(), 30.0, TravelAt::Lca3, &request, &mut out)
        .unwrap();
    assert!(out[0].is_finite());
}

/// Lanes that need per-lane decisions (the roll centre at infinity at the reference, arms
/// parallel to the ground): the values requested elsewhere, the roll centre's at the ends
/// among them, are still roll3's bits, alone and all together, in every instruction set.
#[test]
fn values_beside_an_undefined_one_equal_roll3() {
    let mut p = vulpes();
    for i in [0, 1, 2] {
        p[i][2] = 132.32;
    }
    for i in [3, 4, 5] {
        p[i][2] = 275.2;
    }
    let corner = Corner::new(&Hardpoints::from_arrays(p), Side::Left, 210.0).unwrap();
    let a = Analyser::from_corner(corner, params(Axle::Rear, true));
    let all = a.roll3(30.0, TravelAt::Lca3).unwrap();
    assert_eq!(all[1].roll_centre_height, None);
    assert!(all[0].roll_centre_height.is_some() && all[2].roll_centre_height.is_some());
    // Every defined value, Characteristic::ALL[c] at position p.
    let defined: Vec<(usize, usize)> = (0..3)
        .flat_map(|p| (0..26).map(move |c| (p, c)))
        .filter(|&(p, c)| all[p].get(Characteristic::ALL[c]).is_some())
        .collect();
    assert!(defined.len() > 70, "{}", defined.len());
    check_values(&a, 30.0, TravelAt::Lca3, &defined);
    for &one in &defined {
        check_values(&a, 30.0, TravelAt::Lca3, &[one]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]
    /// A symmetric roll sweep at LCA3 (mirror pairs from one solve, two pairs at a time in
    /// four lanes) gives bit for bit the single positions, in every instruction set,
    /// for random corners and random symmetric travels: odd and even counts, the reference,
    /// and travels beyond the reach (whose pairs, or quads, fall back to single positions).
    #[test]
    fn random_symmetric_sweeps_equal_positions(
        offsets in prop::collection::vec(-40.0..40.0f64, 30),
        half in prop::collection::vec(prop_oneof![Just(0.0), 0.5..150.0f64], 0..9),
        odd in any::<bool>(),
        front in any::<bool>(),
    ) {
        let Some(a) = perturbed(&offsets, front, !front) else {
            return Ok(());
        };
        let mut travels: Vec<f64> = half.iter().map(|t| -t).collect();
        if odd {
            travels.push(0.0);
        }
        travels.extend(half.iter().rev());
        for isa in isas() {
            let sweep = simd::with_isa(isa, || a.sweep(&travels, 0.0, Mode::Roll, TravelAt::Lca3));
            for (got, &t) in sweep.iter().zip(&travels) {
                let want = simd::with_isa(Isa::Baseline, || a.position(t, 0.0, Mode::Roll, TravelAt::Lca3));
                prop_assert_eq!(format!("{got:?}"), format!("{want:?}"), "travel {} {:?}", t, isa);
            }
        }
    }
}
