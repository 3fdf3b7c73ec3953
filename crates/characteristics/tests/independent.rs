//! Every characteristic of `Analyser::position` against an independent scalar reference
//! (`support/reference.rs`, written from the documented definitions and sharing no code with
//! the library), on random perturbations of the VulpesR rear corner, written in a random
//! file frame on a random side, on either axle with random vehicle parameters, at random
//! travels (±30 mm) and rack positions (±10 mm), in roll and bump mode, with travel
//! measured at the wheel centre and at LCA3.
//!
//! The reference takes only the moving joints (LCA3, UCA3, TR1, TR2) of the library's poses
//! (both wheels); it checks those against the mechanism's link lengths and the rack, and
//! derives the wheel centre, spin axis and contact patch itself, which are also compared
//! with the library's.
//!
//! Run with `-- --nocapture` to see the largest disagreement per characteristic, and with
//! `PROPTEST_CASES=2000` for a longer search.

mod support {
    pub mod reference;
}

use hardpoint_characteristics::{Analyser, Characteristics};
use hardpoint_kinematics::{
    Analysis, Axle, Frame, Hardpoints, Mode, Pose, Suspension, TravelAt, Vehicle,
    Wheel as FileWheel,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestCaseResult, TestRunner};
use std::collections::BTreeMap;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use support::reference::{Car, Joints, RefCorner, V3, Values, Wheel};

/// Agreement of every characteristic: `|lib − ref| ≤ TOL · max(1, |lib|, |ref|)` (degrees,
/// millimetres, percent: absolute below one unit, relative above).
const TOL: f64 = 1e-9;
/// Link lengths and rack position of the library's poses (mm).
const CLOSURE_TOL: f64 = 1e-8;
/// The library's WCN, SPN, CP (mm) and spin axis against the reference's.
const POINT_TOL: f64 = 1e-9;
/// The wheel-centre travel solve's tolerance (mm), `hardpoint_kinematics::solver::TRAVEL_TOL`,
/// with room for the rounding of the comparison.
const TRAVEL_TOL: f64 = 1.5e-9;

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

/// The VulpesR hardpoints in the corner frame. The example is an SAE file (x forward, y
/// right, z down) of a left corner: forward, outboard (= left = −y), up (= −z).
fn vulpes_corner_frame() -> [V3; 10] {
    let s = Suspension::load(EXAMPLE).expect("the example loads");
    assert_eq!(s.frame, Frame::Sae);
    assert!(s.hardpoints.0[8].y < 0.0, "a left corner");
    s.hardpoints.0.map(|p| V3::new(p.x, -p.y, -p.z))
}

/// Corner-frame points `p` written in `frame` for a corner on the vehicle's left or right.
fn to_file(p: &V3, frame: Frame, left: bool) -> V3 {
    // ISO 8855 vehicle coordinates (x forward, y left, z up) first.
    let y_left = if left { p.y } else { -p.y };
    match frame {
        Frame::Iso => V3::new(p.x, y_left, p.z),
        Frame::Sae => V3::new(p.x, -y_left, -p.z),
        Frame::Lotus => V3::new(-p.x, -y_left, p.z),
    }
}

/// One random corner and the positions to check on it.
#[derive(Clone, Debug)]
struct Case {
    /// Perturbation scale (mm) and the unit offsets of the 30 coordinates.
    scale: f64,
    offsets: Vec<f64>,
    frame: Frame,
    left: bool,
    radius: f64,
    front: bool,
    drive_bias: f64,
    drive_inboard: bool,
    brake_bias: f64,
    brake_inboard: bool,
    /// (travel, steer) pairs.
    positions: Vec<(f64, f64)>,
}

fn bias() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 1 => Just(1.0), 3 => 0.0..1.0f64]
}

fn case() -> impl Strategy<Value = Case> {
    (
        (
            prop_oneof![Just(3.0), Just(12.0), Just(30.0)],
            prop::collection::vec(-1.0..1.0f64, 30),
            prop_oneof![Just(Frame::Sae), Just(Frame::Iso), Just(Frame::Lotus)],
            any::<bool>(),
            190.0..260.0f64,
        ),
        (any::<bool>(), bias(), any::<bool>(), bias(), any::<bool>()),
        prop::collection::vec((-30.0..30.0f64, -10.0..10.0f64), 3),
    )
        .prop_map(
            |(
                (scale, offsets, frame, left, radius),
                (front, drive_bias, drive_inboard, brake_bias, brake_inboard),
                mut positions,
            )| {
                // The reference pose, travel alone and rack alone too.
                let (t, s) = positions[0];
                positions.extend([(0.0, 0.0), (t, 0.0), (0.0, s)]);
                Case {
                    scale,
                    offsets,
                    frame,
                    left,
                    radius,
                    front,
                    drive_bias,
                    drive_inboard,
                    brake_bias,
                    brake_inboard,
                    positions,
                }
            },
        )
}

/// The suspension of a case (as a file would give it) and the reference's corner.
fn build(base: &[V3; 10], c: &Case) -> (Suspension, RefCorner) {
    let mut hp = *base;
    for (k, d) in c.offsets.iter().enumerate() {
        hp[k / 3][k % 3] += c.scale * d;
    }
    let vehicle = Vehicle {
        wheelbase: 1530.0,
        cg_height: 300.0,
        drive_bias: c.drive_bias,
        drive_inboard: c.drive_inboard,
        brake_bias: c.brake_bias,
        brake_inboard: c.brake_inboard,
        sprung_mass: None,
        unsprung_mass: None,
    };
    let susp = Suspension {
        name: None,
        frame: c.frame,
        axle: if c.front { Axle::Front } else { Axle::Rear },
        wheel: FileWheel {
            radius: c.radius,
            width: None,
            rim_radius: None,
            vertical_rate: None,
        },
        vehicle,
        hardpoints: Hardpoints(hp.map(|p| to_file(&p, c.frame, c.left))),
        analysis: Analysis::default(),
        actuation: None,
        anti_roll_bar: None,
        load_tables: Default::default(),
    };
    let reference = RefCorner {
        hp,
        radius: c.radius,
        left: c.left,
        car: Car {
            front_axle: c.front,
            wheelbase: vehicle.wheelbase,
            cg_height: vehicle.cg_height,
            drive_bias: vehicle.drive_bias,
            drive_inboard: vehicle.drive_inboard,
            brake_bias: vehicle.brake_bias,
            brake_inboard: vehicle.brake_inboard,
        },
    };
    (susp, reference)
}

fn joints(p: &Pose) -> Joints {
    Joints {
        lca3: p.lca3,
        uca3: p.uca3,
        tr1: p.tr1,
        tr2: p.tr2,
    }
}

/// Largest error per characteristic seen in checks that passed: (absolute, scaled).
static MAX_ERR: Mutex<BTreeMap<&'static str, (f64, f64)>> = Mutex::new(BTreeMap::new());
/// Positions per characteristic where both sides agreed on `None`.
static NONES: Mutex<BTreeMap<&'static str, usize>> = Mutex::new(BTreeMap::new());
static CORNERS: AtomicUsize = AtomicUsize::new(0);
static CORNERS_CHECKED: AtomicUsize = AtomicUsize::new(0);
static POSITIONS: AtomicUsize = AtomicUsize::new(0);
static POSITIONS_CHECKED: AtomicUsize = AtomicUsize::new(0);
/// Positions with a rack displacement checked in bump mode (where the roll-centre ground
/// line is tilted).
static BUMP_STEERED: AtomicUsize = AtomicUsize::new(0);

fn compare(name: &'static str, lib: f64, reference: f64, what: &str) -> TestCaseResult {
    let err = (lib - reference).abs();
    let scaled = err / 1f64.max(lib.abs()).max(reference.abs());
    if scaled.is_nan() || scaled > TOL {
        return Err(TestCaseError::fail(format!(
            "{name}: library {lib:?}, reference {reference:?} (error {err:e}), {what}"
        )));
    }
    let mut m = MAX_ERR.lock().unwrap();
    let e = m.entry(name).or_insert((0.0, 0.0));
    e.0 = e.0.max(err);
    e.1 = e.1.max(scaled);
    Ok(())
}

fn compare_opt(
    name: &'static str,
    lib: Option<f64>,
    reference: Option<f64>,
    what: &str,
) -> TestCaseResult {
    match (lib, reference) {
        (Some(l), Some(r)) => compare(name, l, r, what),
        (None, None) => {
            *NONES.lock().unwrap().entry(name).or_insert(0) += 1;
            Ok(())
        }
        _ => Err(TestCaseError::fail(format!(
            "{name}: library {lib:?}, reference {reference:?}, {what}"
        ))),
    }
}

/// Every field of `lib` against `r`.
fn compare_all(lib: &Characteristics, r: &Values, what: &str) -> TestCaseResult {
    compare("camber", lib.camber, r.camber, what)?;
    compare("toe", lib.toe, r.toe, what)?;
    compare("caster", lib.caster, r.caster, what)?;
    compare("kingpin", lib.kingpin, r.kingpin, what)?;
    compare("caster_trail", lib.caster_trail, r.caster_trail, what)?;
    compare("scrub_radius", lib.scrub_radius, r.scrub_radius, what)?;
    compare_opt(
        "roll_centre_height",
        lib.roll_centre_height,
        r.roll_centre_height,
        what,
    )?;
    compare_opt(
        "roll_centre_lateral",
        lib.roll_centre_lateral,
        r.roll_centre_lateral,
        what,
    )?;
    compare_opt("anti_drive", lib.anti_drive, r.anti_drive, what)?;
    compare_opt("anti_brake", lib.anti_brake, r.anti_brake, what)?;
    compare(
        "half_track_change",
        lib.half_track_change,
        r.half_track_change,
        what,
    )?;
    compare(
        "wheelbase_change",
        lib.wheelbase_change,
        r.wheelbase_change,
        what,
    )?;
    compare(
        "lca3_free_radius",
        lib.lca3_free_radius,
        r.lca3_free_radius,
        what,
    )?;
    compare(
        "uca3_free_radius",
        lib.uca3_free_radius,
        r.uca3_free_radius,
        what,
    )?;
    compare(
        "tr2_free_radius",
        lib.tr2_free_radius,
        r.tr2_free_radius,
        what,
    )?;
    compare(
        "lca3_wcn_distance",
        lib.lca3_wcn_distance,
        r.lca3_wcn_distance,
        what,
    )?;
    compare(
        "uca3_wcn_distance",
        lib.uca3_wcn_distance,
        r.uca3_wcn_distance,
        what,
    )?;
    compare(
        "tr2_wcn_distance",
        lib.tr2_wcn_distance,
        r.tr2_wcn_distance,
        what,
    )?;
    compare("camber_body", lib.camber_body, r.camber_body, what)?;
    compare("kingpin_offset", lib.kingpin_offset, r.kingpin_offset, what)?;
    compare_opt("fvsa_length", lib.fvsa_length, r.fvsa_length, what)?;
    compare_opt("fvsa_height", lib.fvsa_height, r.fvsa_height, what)?;
    compare_opt("svsa_length", lib.svsa_length, r.svsa_length, what)?;
    compare_opt("svsa_height", lib.svsa_height, r.svsa_height, what)?;
    compare(
        "wheel_centre_travel",
        lib.wheel_centre_travel,
        r.wheel_centre_travel,
        what,
    )?;
    compare("lca3_travel", lib.lca3_travel, r.lca3_travel, what)?;
    Ok(())
}

/// The library's WCN, SPN, spin axis and CP of a pose against the reference's wheel.
fn compare_wheel(p: &Pose, w: &Wheel, what: &str) -> TestCaseResult {
    for (name, lib, r) in [
        ("WCN", p.wcn, w.wcn),
        ("SPN", p.spn, w.spn),
        ("spin axis", p.axis, w.axis),
        ("CP", p.cp, w.cp),
    ] {
        let err = (lib - r).norm();
        if err.is_nan() || err > POINT_TOL {
            return Err(TestCaseError::fail(format!(
                "{name}: library {lib:?}, reference {r:?} (error {err:e}), {what}"
            )));
        }
    }
    Ok(())
}

/// One position of a case: the library's poses are positions of the mechanism at the
/// requested travel and rack (both wheels), and every characteristic agrees.
fn check_position(
    a: &Analyser,
    r: &RefCorner,
    travel: f64,
    steer: f64,
    mode: Mode,
    at: TravelAt,
    what: &str,
) -> TestCaseResult {
    POSITIONS.fetch_add(1, Ordering::Relaxed);
    let Ok(p) = a.position(travel, steer, mode, at) else {
        return Ok(());
    };
    let what = &format!("travel {travel}, steer {steer}, {mode}, {at}: {what}");
    let other_travel = match mode {
        Mode::Roll => -travel,
        Mode::Bump => travel,
    };
    for (pose, rack, t, who) in [
        (&p.pose, r.rack_along_y(steer, false), travel, "this wheel"),
        (
            &p.other,
            r.rack_along_y(steer, true),
            other_travel,
            "opposite wheel",
        ),
    ] {
        let j = joints(pose);
        let closure = r.closure_error(&j, rack);
        if closure.is_nan() || closure > CLOSURE_TOL {
            return Err(TestCaseError::fail(format!(
                "{who}: the pose misses the mechanism by {closure:e} mm, {what}"
            )));
        }
        let w = r.wheel(&j);
        compare_wheel(pose, &w, &format!("{who}, {what}"))?;
        let (measured, tol) = match at {
            TravelAt::Lca3 => (w.lca3.z - r.hp[2].z, 1e-12 * (1.0 + t.abs())),
            TravelAt::WheelCentre => (w.wcn.z - r.hp[8].z, TRAVEL_TOL),
        };
        if (measured - t).is_nan() || (measured - t).abs() > tol {
            return Err(TestCaseError::fail(format!(
                "{who}: travel {measured} instead of {t}, {what}"
            )));
        }
    }
    let w = r.wheel(&joints(&p.pose));
    let o = r.wheel(&joints(&p.other));
    let values = r.values(&w, &o, mode == Mode::Roll);
    compare_all(&p.characteristics, &values, what)?;
    POSITIONS_CHECKED.fetch_add(1, Ordering::Relaxed);
    if mode == Mode::Bump && steer != 0.0 {
        BUMP_STEERED.fetch_add(1, Ordering::Relaxed);
    }
    Ok(())
}

fn config(cases: u32) -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(cases),
        failure_persistence: None,
        ..Config::default()
    }
}

#[test]
fn every_characteristic_matches_the_reference() {
    let base = vulpes_corner_frame();
    let cfg = config(400);
    let cases = cfg.cases as usize;
    let mut runner = TestRunner::new(cfg);
    let result = runner.run(&case(), |c| {
        CORNERS.fetch_add(1, Ordering::Relaxed);
        let (susp, r) = build(&base, &c);
        let Ok(a) = Analyser::new(&susp) else {
            return Ok(());
        };
        let before = POSITIONS_CHECKED.load(Ordering::Relaxed);
        for &(travel, steer) in &c.positions {
            for mode in [Mode::Roll, Mode::Bump] {
                for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
                    check_position(&a, &r, travel, steer, mode, at, &format!("{c:?}"))?;
                }
            }
        }
        if POSITIONS_CHECKED.load(Ordering::Relaxed) > before {
            CORNERS_CHECKED.fetch_add(1, Ordering::Relaxed);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }

    let corners = CORNERS.load(Ordering::Relaxed);
    let corners_checked = CORNERS_CHECKED.load(Ordering::Relaxed);
    let positions = POSITIONS.load(Ordering::Relaxed);
    let checked = POSITIONS_CHECKED.load(Ordering::Relaxed);
    let bump_steered = BUMP_STEERED.load(Ordering::Relaxed);
    eprintln!(
        "{corners_checked} of {corners} corners, {checked} of {positions} positions checked \
         ({bump_steered} steered in bump mode)"
    );
    eprintln!(
        "{:<22} {:>12} {:>12}",
        "characteristic", "max |error|", "max scaled"
    );
    for (name, (abs, scaled)) in MAX_ERR.lock().unwrap().iter() {
        eprintln!("{name:<22} {abs:>12.3e} {scaled:>12.3e}");
    }
    for (name, n) in NONES.lock().unwrap().iter() {
        eprintln!("{name}: None in both at {n} positions");
    }
    // Not vacuous: most corners assemble and most of their positions are reached.
    assert!(corners >= cases, "{corners} corners run of {cases}");
    assert!(
        corners_checked * 10 >= corners * 6,
        "only {corners_checked} of {corners} corners checked"
    );
    assert!(
        checked * 10 >= positions * 5,
        "only {checked} of {positions} positions checked"
    );
    assert!(
        bump_steered * 10 >= checked,
        "{bump_steered} steered bump positions"
    );
    // Every characteristic was compared with a value.
    assert_eq!(
        MAX_ERR.lock().unwrap().len(),
        26,
        "characteristics compared"
    );
}
