//! Validation of the actuation model (`Linkage::solve`): push/pullrod → rocker → damper, the
//! direct-acting damper and the anti-roll bar.
//!
//! What is checked, and against what:
//! 1. **Exact rates vs central differences.** `damper_rate`, `rocker_rate` and `lever_rate`
//!    against central differences of `damper_length`, `rocker_angle` and `lever_angle` over
//!    the wheel-centre travel of poses solved at `t ± h` (the actual wheel-centre heights of
//!    the two poses, so the 1e-9 mm tolerance of the wheel-centre solve does not enter), at
//!    fixed rack, for the example and for random perturbations of it.
//! 2. **Virtual work.** MR = −damper_rate against the independent static-equilibrium harness
//!    (`support/statics.rs`, shares no code with the library) at the same pose, for rods on
//!    all three bodies and direct dampers on all three bodies, at several travels and steers.
//! 3. **Hand-worked corners** (the working is in the comments): a direct damper along the
//!    wheel centre's path, and a rocker with equal arms at right angles.
//! 4. **Rigidity.** Over random designs and poses, every link keeps its length, the rocker and
//!    the bar's lever stay rigid about their axes, and every point mounted on an arm or the
//!    upright keeps its distances to that body's joints.
//! 5. **Bad input.** The example file with one edit is refused with a message that names the
//!    file and the key, and never panics.
//!
//! Frames: the library's points are in the corner frame (x forward, y outboard, z up, mm);
//! the example file is SAE (z down).

mod support {
    pub mod statics;
}

use hardpoint_kinematics::{
    Actuation, Actuator, AntiRollBar, Body, Corner, Hardpoint, Hardpoints, LinkOn, Linkage,
    LinkagePose, Point, Pose, Side, Suspension, TravelAt,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestCaseResult, TestRunner};
use std::cell::Cell;
use support::statics as st;

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

/// Step of the central differences (mm of wheel-centre travel).
const H: f64 = 1e-3;
/// Agreement of an exact rate with its central difference (mm/mm or rad/mm).
const DIFF_TOL: f64 = 1e-6;
/// Relative agreement of the motion ratio with the statics harness.
const STATICS_TOL: f64 = 1e-9;
/// Lengths and distances kept by the linkage (mm).
const RIGID_TOL: f64 = 1e-9;

fn example_text() -> String {
    std::fs::read_to_string(EXAMPLE).expect("the example is readable")
}

fn vulpes() -> Suspension {
    Suspension::load(EXAMPLE).expect("the example loads")
}

/// `cases` per property, or `PROPTEST_CASES` if set.
fn config(cases: u32) -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(cases),
        max_global_rejects: 20 * cases,
        failure_persistence: None,
        ..Config::default()
    }
}

fn run<S: Strategy>(name: &str, cases: u32, strategy: S, test: impl Fn(S::Value) -> TestCaseResult)
where
    S::Value: std::fmt::Debug,
{
    let mut runner = TestRunner::new(config(cases));
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{name}: {e}");
    }
}

/// The largest value seen, and where.
struct Worst(Cell<(f64, &'static str)>);

impl Worst {
    fn new() -> Self {
        Worst(Cell::new((0.0, "-")))
    }
    fn see(&self, v: f64, what: &'static str) {
        if v > self.0.get().0 {
            self.0.set((v, what));
        }
    }
    fn get(&self) -> (f64, &'static str) {
        self.0.get()
    }
}

// ---------------------------------------------------------------------------------------
// Designs: the example, perturbed, with the rod or damper on any body.
// ---------------------------------------------------------------------------------------

/// What drives the spring-damper of a test design.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Layout {
    /// The example's rocker, with the rod's outer end PR1 on this body.
    Rocker(Body),
    /// A direct-acting damper from the example's PR1 (on this body) to its PR2 (chassis).
    Direct(Body),
}

const LAYOUTS: [Layout; 6] = [
    Layout::Rocker(Body::Lca),
    Layout::Rocker(Body::Uca),
    Layout::Rocker(Body::Upright),
    Layout::Direct(Body::Lca),
    Layout::Direct(Body::Uca),
    Layout::Direct(Body::Upright),
];

const LINK_ONS: [LinkOn; 3] = [LinkOn::Rocker, LinkOn::Lca, LinkOn::Uca];

/// A design and its prepared corner and linkage.
struct Design {
    susp: Suspension,
    corner: Corner,
    linkage: Linkage,
}

/// The example's rocker points, in the file frame: PR1, PR2, RKP, RKA, DM1, DM2.
fn example_rocker_points(susp: &Suspension) -> [Point; 6] {
    match susp.actuation.expect("the example has an actuation").layout {
        Actuator::Rocker {
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            dm2,
            ..
        } => [pr1, pr2, rkp, rka, dm1, dm2],
        Actuator::Direct { .. } => panic!("the example has a rocker"),
    }
}

/// The example with its hardpoints moved by `d_hp`, its linkage points (PR1, PR2, RKP, RKA,
/// DM1, DM2, AR1, AR2, ARP) by `d_link` (file frame, mm), the spring-damper driven as
/// `layout` and the drop link on `link_on` (on the lower arm when there is no rocker).
/// `None` if the library refuses the design.
fn design(
    d_hp: &[[f64; 3]; 10],
    d_link: &[[f64; 3]; 9],
    layout: Layout,
    link_on: LinkOn,
) -> Option<Design> {
    let base = vulpes();
    let mut hp = base.hardpoints;
    for (p, d) in hp.0.iter_mut().zip(d_hp) {
        *p += Point::from(*d);
    }
    let d = |i: usize| Point::from(d_link[i]);
    let [pr1, pr2, rkp, rka, dm1, dm2] = example_rocker_points(&base);
    let actuation = base.actuation.unwrap();
    let layout = match layout {
        Layout::Rocker(rod_on) => Actuator::Rocker {
            rod_on,
            pr1: pr1 + d(0),
            pr2: pr2 + d(1),
            rkp: rkp + d(2),
            rka: rka + d(3),
            dm1: dm1 + d(4),
            dm2: dm2 + d(5),
        },
        Layout::Direct(damper_on) => Actuator::Direct {
            damper_on,
            dm1: pr1 + d(0),
            dm2: pr2 + d(1),
        },
    };
    let bar = base.anti_roll_bar.expect("the example has a bar");
    let link_on = match (layout, link_on) {
        (Actuator::Direct { .. }, LinkOn::Rocker) => LinkOn::Lca,
        (_, on) => on,
    };
    let susp = Suspension {
        actuation: Some(Actuation {
            layout,
            ..actuation
        }),
        anti_roll_bar: Some(AntiRollBar {
            link_on,
            ar1: bar.ar1 + d(6),
            ar2: bar.ar2 + d(7),
            arp: bar.arp + d(8),
            ..bar
        }),
        ..base.with_hardpoints(hp)
    };
    let corner = susp.corner().ok()?;
    let linkage = susp.linkage(&corner).ok()??;
    Some(Design {
        susp,
        corner,
        linkage,
    })
}

fn example_design() -> Design {
    design(
        &[[0.0; 3]; 10],
        &[[0.0; 3]; 9],
        Layout::Rocker(Body::Lca),
        LinkOn::Rocker,
    )
    .expect("the example is a valid design")
}

/// The strategy of a random design: offsets of ±`mm` on every point, a layout and a link_on.
fn perturbation(mm: f64) -> impl Strategy<Value = ([[f64; 3]; 10], [[f64; 3]; 9], usize, usize)> {
    (
        prop::array::uniform10(prop::array::uniform3(-mm..mm)),
        prop::array::uniform9(prop::array::uniform3(-mm..mm)),
        0..LAYOUTS.len(),
        0..LINK_ONS.len(),
    )
}

fn solve(d: &Design, t: f64, steer: f64) -> Result<(Pose, LinkagePose), String> {
    let pose = d
        .corner
        .solve(t, steer, TravelAt::WheelCentre)
        .map_err(|e| e.to_string())?;
    let lp = d
        .linkage
        .solve(&d.corner, &pose)
        .map_err(|e| e.to_string())?;
    Ok((pose, lp))
}

// ---------------------------------------------------------------------------------------
// 1. Exact rates against central differences.
// ---------------------------------------------------------------------------------------

/// |exact − central difference| for the damper, rocker and lever rates at `t`, `steer`
/// (`None` for a part the design does not have); `Err` if a pose does not solve.
fn rate_errors(d: &Design, t: f64, steer: f64) -> Result<[Option<f64>; 3], String> {
    let (_, at) = solve(d, t, steer)?;
    let (up_pose, up) = solve(d, t + H, steer)?;
    let (down_pose, down) = solve(d, t - H, steer)?;
    // The wheel-centre heights the two poses actually have.
    let dz = up_pose.wcn.z - down_pose.wcn.z;
    assert!(
        (dz - 2.0 * H).abs() < 1e-8,
        "the poses are 2h apart in wheel-centre height: {dz}"
    );
    let diff = |f: &dyn Fn(&LinkagePose) -> Option<f64>| Some((f(&up)? - f(&down)?) / dz);
    let spring = at.spring.map(|s| {
        let num = diff(&|p| p.spring.map(|s| s.damper_length)).unwrap();
        (s.damper_rate - num).abs()
    });
    let rocker = at.spring.and_then(|s| s.rod).map(|r| {
        let num = diff(&|p| p.spring.and_then(|s| s.rod).map(|r| r.rocker_angle)).unwrap();
        (r.rocker_rate - num).abs()
    });
    let lever = at.bar.map(|b| {
        let num = diff(&|p| p.bar.map(|b| b.lever_angle)).unwrap();
        (b.lever_rate - num).abs()
    });
    Ok([spring, rocker, lever])
}

const RATE_NAMES: [&str; 3] = ["damper_rate", "rocker_rate", "lever_rate"];

/// Checks the three rates at `t`, `steer` (recording the worst error of each); `Ok(false)` if a
/// pose does not solve.
fn check_rates(d: &Design, t: f64, steer: f64, worst: &[Worst; 3]) -> Result<bool, TestCaseError> {
    let errs = match rate_errors(d, t, steer) {
        Ok(e) => e,
        Err(_) => return Ok(false),
    };
    for ((e, name), w) in errs.iter().zip(RATE_NAMES).zip(worst) {
        if let Some(e) = e {
            w.see(*e, name);
            prop_assert!(
                *e <= DIFF_TOL,
                "{name} differs from its central difference by {e:e} at travel {t}, steer {steer}"
            );
        }
    }
    Ok(true)
}

#[test]
fn rates_match_central_differences_on_the_example() {
    let d = example_design();
    let worst = [Worst::new(), Worst::new(), Worst::new()];
    for t in [-30.0, -12.5, 0.0, 7.0, 20.0, 30.0] {
        for steer in [-12.0, 0.0, 9.0] {
            let solved = check_rates(&d, t, steer, &worst).unwrap();
            assert!(solved, "the example solves at travel {t}, steer {steer}");
        }
    }
    for w in &worst {
        let (e, what) = w.get();
        println!("example: worst |exact − central difference| of {what}: {e:.3e}");
        assert!(what != "-", "every rate was compared");
    }
}

#[test]
fn rates_match_central_differences_on_random_designs() {
    let worst = [Worst::new(), Worst::new(), Worst::new()];
    let layouts = Cell::new([0usize; 6]);
    run(
        "rates vs central differences",
        128,
        (perturbation(4.0), -25.0f64..25.0, -10.0f64..10.0),
        |((d_hp, d_link, layout, link_on), t, steer)| {
            let Some(d) = design(&d_hp, &d_link, LAYOUTS[layout], LINK_ONS[link_on]) else {
                return Err(TestCaseError::reject("design refused"));
            };
            if !check_rates(&d, t, steer, &worst)? {
                return Err(TestCaseError::reject("pose does not solve"));
            }
            let mut l = layouts.get();
            l[layout] += 1;
            layouts.set(l);
            Ok(())
        },
    );
    for w in &worst {
        let (e, what) = w.get();
        println!("random designs: worst |exact − central difference| of {what}: {e:.3e}");
    }
    println!("random designs: cases per layout {:?}", layouts.get());
}

// ---------------------------------------------------------------------------------------
// 2. Virtual work: the statics harness at the same pose.
// ---------------------------------------------------------------------------------------

fn arr(p: &Point) -> [f64; 3] {
    [p.x, p.y, p.z]
}

fn st_body(b: Body) -> st::Body {
    match b {
        Body::Lca => st::Body::Lca,
        Body::Uca => st::Body::Uca,
        Body::Upright => st::Body::Upright,
    }
}

/// The harness's view of a solved pose: the pivots from the corner's reference, the moving
/// points from the pose, the moved linkage points from `lp` and the fixed ones (RKP, RKA,
/// DM2) from the file, mapped to the corner frame.
fn statics_model(d: &Design, pose: &Pose, lp: &LinkagePose) -> (st::Pose, st::Spring) {
    use Hardpoint::*;
    let r = d.corner.reference();
    let st_pose = st::Pose {
        lca1: arr(&r[Lca1]),
        lca2: arr(&r[Lca2]),
        lca3: arr(&pose.lca3),
        uca1: arr(&r[Uca1]),
        uca2: arr(&r[Uca2]),
        uca3: arr(&pose.uca3),
        tr1: arr(&pose.tr1),
        tr2: arr(&pose.tr2),
        wcn: arr(&pose.wcn),
    };
    let signs = d.susp.signs().expect("a side");
    let c = |p: &Point| arr(&signs.apply(p));
    let spring = lp.spring.expect("a spring-damper");
    let st_spring = match d.susp.actuation.unwrap().layout {
        Actuator::Rocker {
            rod_on,
            rkp,
            rka,
            dm2,
            ..
        } => {
            let rod = spring.rod.expect("a rod");
            st::Spring::Rocker {
                rod_on: st_body(rod_on),
                pr1: arr(&rod.pr1),
                pr2: arr(&rod.pr2),
                rkp: c(&rkp),
                rka: c(&rka),
                dm1: arr(&spring.dm1),
                dm2: c(&dm2),
            }
        }
        Actuator::Direct { damper_on, dm2, .. } => st::Spring::Direct {
            damper_on: st_body(damper_on),
            dm1: arr(&spring.dm1),
            dm2: c(&dm2),
        },
    };
    (st_pose, st_spring)
}

/// The example with the spring-damper replaced by `layout` (file frame) and no bar.
fn with_layout(layout: Actuator) -> Design {
    let base = vulpes();
    let susp = Suspension {
        actuation: Some(Actuation {
            layout,
            ..base.actuation.unwrap()
        }),
        anti_roll_bar: None,
        ..base
    };
    let corner = susp.corner().unwrap();
    let linkage = susp.linkage(&corner).unwrap().unwrap();
    Design {
        susp,
        corner,
        linkage,
    }
}

/// The example's rocker driven from each body, and direct dampers on each body (the harness
/// test's dampers on this corner, from its corner frame to SAE: (x, −y, −z)).
fn mountings() -> Vec<(String, Design)> {
    let [pr1, pr2, rkp, rka, dm1, dm2] = example_rocker_points(&vulpes());
    let mut out = vec![];
    for rod_on in [Body::Lca, Body::Uca, Body::Upright] {
        let layout = Actuator::Rocker {
            rod_on,
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            dm2,
        };
        out.push((format!("rod on {rod_on}"), with_layout(layout)));
    }
    let sae = |[x, y, z]: [f64; 3]| Point::new(x, -y, -z);
    for (damper_on, a, b) in [
        (Body::Lca, [-2130.0, 560.0, 150.0], [-2120.0, 500.0, 420.0]),
        (Body::Uca, [-2150.0, 520.0, 300.0], [-2160.0, 300.0, 360.0]),
        (
            Body::Upright,
            [-2150.0, 590.0, 260.0],
            [-2140.0, 450.0, 520.0],
        ),
    ] {
        let layout = Actuator::Direct {
            damper_on,
            dm1: sae(a),
            dm2: sae(b),
        };
        out.push((format!("damper on {damper_on}"), with_layout(layout)));
    }
    out
}

#[test]
fn motion_ratio_is_the_wheel_force_per_damper_force() {
    let mut worst: f64 = 0.0;
    for (name, d) in mountings() {
        for t in [-25.0, -10.0, 0.0, 12.0, 25.0] {
            for steer in [-10.0, 0.0, 8.0] {
                let (pose, lp) = solve(&d, t, steer)
                    .unwrap_or_else(|e| panic!("{name} at travel {t}, steer {steer}: {e}"));
                let mr = -lp.spring.unwrap().damper_rate;
                let (sp, ss) = statics_model(&d, &pose, &lp);
                let want = st::wheel_force_per_damper_force(&sp, &ss)
                    .unwrap_or_else(|e| panic!("{name}: the harness fails: {e}"));
                assert!(want.abs() > 0.05, "{name}: a ratio that tells signs apart");
                let rel = (mr - want).abs() / want.abs();
                worst = worst.max(rel);
                assert!(
                    rel <= STATICS_TOL,
                    "{name} at travel {t}, steer {steer}: MR {mr:.15}, statics {want:.15}"
                );
            }
        }
    }
    println!("virtual work: worst relative difference {worst:.3e}");
}

// ---------------------------------------------------------------------------------------
// 3. Hand-worked cases.
// ---------------------------------------------------------------------------------------

/// The parallelogram corner (corner frame), as in the characteristics' hand-worked tests:
/// equal, parallel, horizontal arms of length L = 300 about axes along x at y = 200 (z = 100
/// and 300), ball joints LCA3 (0, 500, 100) and UCA3 (0, 500, 300), a tie rod of the same
/// length parallel to them (TR1 (−80, 200, 200) – TR2 (−80, 500, 200)), WCN (0, 560, 200).
/// Every link is a crank of length L about an axis along x, so the upright translates without
/// turning: at LCA3 travel dz every point of it moves by (0, L cos φ − L, L sin φ) with
/// sin φ = dz / L, and at the reference (φ = 0) every upright point moves straight up at the
/// wheel centre's speed.
fn parallelogram() -> Corner {
    let hp = Hardpoints::from_arrays([
        [100.0, 200.0, 100.0],
        [-100.0, 200.0, 100.0],
        [0.0, 500.0, 100.0],
        [100.0, 200.0, 300.0],
        [-100.0, 200.0, 300.0],
        [0.0, 500.0, 300.0],
        [-80.0, 200.0, 200.0],
        [-80.0, 500.0, 200.0],
        [0.0, 560.0, 200.0],
        [0.0, 530.0, 200.0],
    ]);
    Corner::new(&hp, Side::Left, 200.0).expect("the parallelogram assembles")
}

/// A spring-damper layout in the corner frame, as an actuation.
fn actuation(layout: Actuator) -> Actuation {
    Actuation {
        layout,
        spring_rate: 35.0,
        damper_length: None,
    }
}

fn motion_ratio_at(corner: &Corner, layout: Actuator, t: f64) -> f64 {
    let linkage = Linkage::new(corner, Some(&actuation(layout)), None).expect("a valid layout");
    let pose = corner.solve(t, 0.0, TravelAt::WheelCentre).unwrap();
    -linkage
        .solve(corner, &pose)
        .unwrap()
        .spring
        .unwrap()
        .damper_rate
}

/// (a) A damper on the upright along the wheel centre's path.
///
/// Parallelogram: at the reference the upright translates straight up, so a vertical damper
/// from DM1 = (0, 520, 150) on the upright to DM2 = (0, 520, 450) above it shortens by exactly
/// the wheel-centre travel: dℓ/dz = −1, MR = 1. With DM2 below, DM1 moves away from it: −1.
///
/// Example corner: the wheel centre's unit tangent u at the reference is the direction of
/// WCN(+h) − WCN(−h) (poses from the solver, not the actuation code; the error of the
/// direction is O(h²)). A damper from DM1 = WCN along u shortens by the arc length s the
/// wheel centre travels, while the wheel centre rises by u_z s: MR = ds/dz = 1/u_z (1 per mm
/// of the path, more than 1 per mm of height when the path leans).
#[test]
fn damper_along_the_wheel_centre_path() {
    let c = parallelogram();
    let up = Actuator::Direct {
        damper_on: Body::Upright,
        dm1: Point::new(0.0, 520.0, 150.0),
        dm2: Point::new(0.0, 520.0, 450.0),
    };
    let mr = motion_ratio_at(&c, up, 0.0);
    assert!((mr - 1.0).abs() <= 1e-12, "parallelogram, DM2 above: {mr}");
    let down = Actuator::Direct {
        damper_on: Body::Upright,
        dm1: Point::new(0.0, 520.0, 150.0),
        dm2: Point::new(0.0, 520.0, -150.0),
    };
    let mr = motion_ratio_at(&c, down, 0.0);
    assert!((mr + 1.0).abs() <= 1e-12, "parallelogram, DM2 below: {mr}");

    let susp = vulpes();
    let c = susp.corner().unwrap();
    let h = 1e-3;
    let a = c.solve(h, 0.0, TravelAt::WheelCentre).unwrap().wcn;
    let b = c.solve(-h, 0.0, TravelAt::WheelCentre).unwrap().wcn;
    let u = (a - b).normalize();
    let wcn = c.reference()[Hardpoint::Wcn];
    let along = Actuator::Direct {
        damper_on: Body::Upright,
        dm1: wcn,
        dm2: wcn + u * 200.0,
    };
    let mr = motion_ratio_at(&c, along, 0.0);
    let want = 1.0 / u.z;
    println!("example: wheel-centre path u = {u:?}, MR {mr:.12}, 1/u_z {want:.12}");
    assert!(
        want > 1.0 + 1e-6,
        "the example's path leans: a case apart from 1"
    );
    assert!((mr - want).abs() <= 1e-9, "MR {mr}, want 1/u_z = {want}");
}

/// (b) A rocker with equal arms at right angles on the parallelogram corner (wheel centre and
/// upright rising at a = 1 per mm at the reference).
///
/// Rocker about x through RKP = (0, 290, 290). Arm 1: PR2 − RKP = (0, 40, 30) (50 mm); arm 2:
/// DM1 − RKP = (0, −30, 40) (50 mm, at right angles to arm 1). The rod runs along
/// e = (0, −3, 4)/5 into PR2 = (0, 330, 320) from PR1 = PR2 − 250 e = (0, 480, 120), square to
/// arm 1 (e · (0, 40, 30) = 0); the damper runs from DM1 = (0, 260, 330) along
/// −(0, 4, 3)/5 to DM2 = (0, 100, 210), square to arm 2.
///
/// PR2 moves at ω x̂ × (0, 40, 30) = 50ω e, along the rod, so the rod length gives
/// 50ω = e · v_PR1 =: s, the rod motion per wheel motion (the lever ratio). DM1 moves at
/// ω x̂ × (0, −30, 40) = 50ω (0, −4, −3)/5, straight at DM2: the damper shortens at s, MR = s.
///
/// * PR1 on the upright: v_PR1 = (0, 0, 1), s = 4/5.
/// * PR1 on the lower arm (axis x through (y, z) = (200, 100)): LCA3 = (0, 300, 0) from the
///   axis rises at 1, ω_L = 1/300; PR1 is (0, 280, 20) from it, v = ω_L (0, −20, 280),
///   s = (−3·(−20) + 4·280)/(5·300) = 1180/1500 = 59/75.
/// * PR1 on the upper arm (axis through (200, 300)): ω_U = 1/300 likewise; PR1 is
///   (0, 280, −180) from it, v = ω_U (0, 180, 280), s = (−3·180 + 4·280)/1500 = 29/75.
#[test]
fn rocker_with_equal_arms_at_right_angles_gives_the_lever_ratio() {
    let c = parallelogram();
    for (rod_on, want) in [
        (Body::Upright, 0.8),
        (Body::Lca, 59.0 / 75.0),
        (Body::Uca, 29.0 / 75.0),
    ] {
        let layout = Actuator::Rocker {
            rod_on,
            pr1: Point::new(0.0, 480.0, 120.0),
            pr2: Point::new(0.0, 330.0, 320.0),
            rkp: Point::new(0.0, 290.0, 290.0),
            rka: Point::new(60.0, 290.0, 290.0),
            dm1: Point::new(0.0, 260.0, 330.0),
            dm2: Point::new(0.0, 100.0, 210.0),
        };
        let mr = motion_ratio_at(&c, layout, 0.0);
        assert!(
            (mr - want).abs() <= 1e-12,
            "rod on {rod_on}: MR {mr:.15}, lever ratio {want:.15}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// 4. Rigidity of every part over random designs and poses.
// ---------------------------------------------------------------------------------------

/// Distance from `p` to the line through `a` with direction `a → b`.
fn to_line(p: &Point, a: &Point, b: &Point) -> f64 {
    let u = (b - a).normalize();
    let r = p - a;
    (r - u * r.dot(&u)).norm()
}

/// The points a body's mounted points keep their distances to, at the reference and in
/// `pose`.
fn anchors(corner: &Corner, pose: &Pose, body: Body) -> ([Point; 3], [Point; 3]) {
    use Hardpoint::*;
    let r = corner.reference();
    match body {
        Body::Lca => ([r[Lca1], r[Lca2], r[Lca3]], [r[Lca1], r[Lca2], pose.lca3]),
        Body::Uca => ([r[Uca1], r[Uca2], r[Uca3]], [r[Uca1], r[Uca2], pose.uca3]),
        Body::Upright => ([r[Lca3], r[Uca3], r[Tr2]], [pose.lca3, pose.uca3, pose.tr2]),
    }
}

/// Every distance the linkage must keep between the reference (`rest`) and `pose`, with a
/// label: |moved − reference| for each.
fn rigidity(d: &Design, pose: &Pose, lp: &LinkagePose) -> Vec<(&'static str, f64)> {
    let signs = d.susp.signs().unwrap();
    let c = |p: &Point| signs.apply(p);
    let rest = d.corner.reference_pose();
    let lp0 = d
        .linkage
        .solve(&d.corner, &rest)
        .expect("the reference solves");
    let mut out = vec![];
    let mut keep = |what: &'static str, now: f64, then: f64| out.push((what, (now - then).abs()));
    // A point mounted on `body` keeps its distances to the body's joints.
    let mounted = |keep: &mut dyn FnMut(&'static str, f64, f64),
                   what: &'static str,
                   body: Body,
                   now: &Point,
                   then: &Point| {
        let (a0, a1) = anchors(&d.corner, pose, body);
        for (p0, p1) in a0.iter().zip(&a1) {
            keep(what, (now - p1).norm(), (then - p0).norm());
        }
    };
    let (s, s0) = (lp.spring.unwrap(), lp0.spring.unwrap());
    let act = d.susp.actuation.unwrap().layout;
    // The rocker's points in the pose and at the reference, for the drop link too.
    let mut on_rocker: Vec<(Point, Point)> = vec![];
    match act {
        Actuator::Rocker {
            rod_on,
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            ..
        } => {
            let (rod, rod0) = (s.rod.unwrap(), s0.rod.unwrap());
            // The reference pose reproduces the file's points.
            keep("PR1 at the reference", (rod0.pr1 - c(&pr1)).norm(), 0.0);
            keep("PR2 at the reference", (rod0.pr2 - c(&pr2)).norm(), 0.0);
            keep("DM1 at the reference", (s0.dm1 - c(&dm1)).norm(), 0.0);
            keep(
                "rod length |PR2 − PR1|",
                (rod.pr2 - rod.pr1).norm(),
                (c(&pr2) - c(&pr1)).norm(),
            );
            mounted(&mut keep, "PR1 on its body", rod_on, &rod.pr1, &c(&pr1));
            on_rocker.push((rod.pr2, c(&pr2)));
            on_rocker.push((s.dm1, c(&dm1)));
            if let Some(b) = lp.bar
                && d.susp.anti_roll_bar.unwrap().link_on == LinkOn::Rocker
            {
                on_rocker.push((b.ar1, c(&d.susp.anti_roll_bar.unwrap().ar1)));
            }
            let (p, a) = (c(&rkp), c(&rka));
            for (i, (now, then)) in on_rocker.iter().enumerate() {
                keep(
                    "rocker point to the rocker axis",
                    to_line(now, &p, &a),
                    to_line(then, &p, &a),
                );
                keep("rocker point to RKP", (now - p).norm(), (then - p).norm());
                for (now2, then2) in &on_rocker[i + 1..] {
                    keep(
                        "distance between rocker points",
                        (now - now2).norm(),
                        (then - then2).norm(),
                    );
                }
            }
        }
        Actuator::Direct { damper_on, dm1, .. } => {
            keep("DM1 at the reference", (s0.dm1 - c(&dm1)).norm(), 0.0);
            mounted(&mut keep, "DM1 on its body", damper_on, &s.dm1, &c(&dm1));
        }
    }
    if let Some(b) = lp.bar {
        let bar = d.susp.anti_roll_bar.unwrap();
        let (ar1, ar2, arp) = (c(&bar.ar1), c(&bar.ar2), c(&bar.arp));
        keep(
            "drop-link length |AR2 − AR1|",
            (b.ar2 - b.ar1).norm(),
            (ar2 - ar1).norm(),
        );
        // The lateral bar axis: ARP and ARP + (0, 100, 0) in the corner frame.
        let ara = arp + Point::new(0.0, 100.0, 0.0);
        keep(
            "AR2 to the bar axis",
            to_line(&b.ar2, &arp, &ara),
            to_line(&ar2, &arp, &ara),
        );
        keep("AR2 to ARP", (b.ar2 - arp).norm(), (ar2 - arp).norm());
        match bar.link_on {
            LinkOn::Lca => mounted(&mut keep, "AR1 on its arm", Body::Lca, &b.ar1, &ar1),
            LinkOn::Uca => mounted(&mut keep, "AR1 on its arm", Body::Uca, &b.ar1, &ar1),
            LinkOn::Rocker => {}
        }
    }
    out
}

#[test]
fn links_keep_their_lengths_and_bodies_stay_rigid() {
    let worst = Worst::new();
    let layouts = Cell::new([0usize; 6]);
    run(
        "rigidity",
        160,
        (perturbation(5.0), -30.0f64..30.0, -12.0f64..12.0),
        |((d_hp, d_link, layout, link_on), t, steer)| {
            let Some(d) = design(&d_hp, &d_link, LAYOUTS[layout], LINK_ONS[link_on]) else {
                return Err(TestCaseError::reject("design refused"));
            };
            let Ok((pose, lp)) = solve(&d, t, steer) else {
                return Err(TestCaseError::reject("pose does not solve"));
            };
            for (what, e) in rigidity(&d, &pose, &lp) {
                worst.see(e, what);
                prop_assert!(
                    e <= RIGID_TOL,
                    "{what}: off by {e:e} mm at travel {t}, steer {steer}, {:?}",
                    LAYOUTS[layout]
                );
            }
            let mut l = layouts.get();
            l[layout] += 1;
            layouts.set(l);
            Ok(())
        },
    );
    let (e, what) = worst.get();
    println!(
        "rigidity: worst {e:.3e} mm ({what}); cases per layout {:?}",
        layouts.get()
    );
}

// ---------------------------------------------------------------------------------------
// 5. Bad input.
// ---------------------------------------------------------------------------------------

const FILE: &str = "edited-vulpes.toml";

/// The example's text with the line of `key` in `[table]` replaced by `line` (removed when
/// `line` is empty).
fn edit(table: &str, key: &str, line: &str) -> String {
    let mut out = String::new();
    let mut section = String::new();
    let mut edited = 0;
    for l in example_text().lines() {
        let t = l.trim_start();
        if t.starts_with('[') {
            section = t.to_string();
        } else if section == format!("[{table}]")
            && t.split_once('=').is_some_and(|(k, _)| k.trim() == key)
        {
            edited += 1;
            if !line.is_empty() {
                out.push_str(line);
                out.push('\n');
            }
            continue;
        }
        out.push_str(l);
        out.push('\n');
    }
    assert_eq!(edited, 1, "one line of {key} in [{table}]");
    out
}

/// The message `text` is refused with; it must name the file and `key`.
fn refused(text: &str, key: &str) -> String {
    let e = match Suspension::from_toml_str(text, FILE) {
        Ok(_) => panic!("accepted, but {key} is wrong"),
        Err(e) => e,
    };
    let msg = e.to_string();
    assert!(msg.contains(FILE), "names the file: {msg}");
    assert!(msg.contains(key), "names {key}: {msg}");
    println!("{msg}");
    msg
}

#[test]
fn rocker_axis_of_zero_length_is_refused() {
    let text = edit("actuation", "RKA", "RKA = [-2140.0, -260.0, -380.0]");
    let msg = refused(&text, "actuation.RKA");
    assert!(msg.contains("coincides with the pivot"), "{msg}");
}

#[test]
fn rod_of_zero_length_is_refused() {
    let text = edit("actuation", "PR2", "PR2 = [-2140.0, -570.0, -150.0]");
    let msg = refused(&text, "actuation.PR2");
    assert!(msg.contains("zero length"), "{msg}");
}

#[test]
fn rod_end_on_the_lower_arm_pivot_axis_is_refused() {
    // Halfway between LCA1 and LCA2: on the axis the lower arm turns about.
    let text = edit("actuation", "PR1", "PR1 = [-2139.91, -409.955, -129.265]");
    let msg = refused(&text, "actuation.PR1");
    assert!(msg.contains("cannot move"), "{msg}");
}

/// The rocker turns about x through RKP (y, z) = (−260, −380) (SAE). PR1 is at (−570, −150),
/// (−310, 230) = 5 × (−62, 46) from the axis; PR2 at (−322, −334) is (−62, 46) from it, on
/// the same line: the rod lies along the rocker arm and cannot turn it.
#[test]
fn rocker_at_its_toggle_point_at_the_reference_is_refused() {
    let text = edit("actuation", "PR2", "PR2 = [-2140.0, -322.0, -334.0]");
    let msg = refused(&text, "actuation.PR2");
    assert!(msg.contains("toggle point"), "{msg}");
}

#[test]
fn missing_damper_end_is_refused() {
    let text = edit("actuation", "DM2", "");
    let msg = refused(&text, "actuation.DM2");
    assert!(msg.contains("missing"), "{msg}");
}

#[test]
fn rod_and_direct_damper_together_are_refused() {
    let text = edit(
        "actuation",
        "rod_on",
        "rod_on = \"lca\"\ndamper_on = \"upright\"",
    );
    let msg = refused(&text, "actuation.damper_on");
    assert!(msg.contains("not both"), "{msg}");
}

#[test]
fn direct_damper_with_a_rod_point_is_refused() {
    let text = edit("actuation", "rod_on", "damper_on = \"lca\"");
    let msg = refused(&text, "actuation.PR1");
    assert!(msg.contains("no rod or rocker"), "{msg}");
}

#[test]
fn decreasing_damper_lengths_are_refused() {
    let text = edit(
        "actuation",
        "damper_length",
        "damper_length = [200.0, 150.0]",
    );
    let msg = refused(&text, "actuation.damper_length");
    assert!(msg.contains("increasing"), "{msg}");
}

#[test]
fn zero_nan_or_huge_spring_rate_is_refused() {
    for (value, says) in [
        ("0.0", "between 1e-6 and 1e6"),
        ("nan", "finite"),
        ("-35.0", "between 1e-6 and 1e6"),
        ("1e308", "between 1e-6 and 1e6"),
    ] {
        let text = edit(
            "actuation",
            "spring_rate",
            &format!("spring_rate = {value}"),
        );
        let msg = refused(&text, "actuation.spring_rate");
        assert!(msg.contains(says), "{value}: {msg}");
    }
}

/// A direct damper (the rocker's lines gone) with the drop link still on the rocker.
#[test]
fn drop_link_on_a_missing_rocker_is_refused() {
    let mut text = edit("actuation", "rod_on", "damper_on = \"lca\"");
    for key in ["PR1", "PR2", "RKP", "RKA"] {
        text = text
            .lines()
            .filter(|l| !l.starts_with(&format!("{key} ")))
            .map(|l| format!("{l}\n"))
            .collect();
    }
    // The error is keyed to AR1 (the point on the rocker that is not there) and says why.
    let msg = refused(&text, "anti_roll_bar.AR1");
    assert!(msg.contains("link_on = \"rocker\""), "{msg}");
}
