//! Validation of the static equilibrium of `hardpoint-loads` (`Loads::solve`).
//!
//! No expected value below comes from the code under test; what is checked, against what:
//! 1. **Equilibrium residuals.** From the reported forces and member end points only (the end
//!    points checked against the kinematics' own `Corner::solve` and `Linkage::solve`), every
//!    body's balance is rebuilt here: the upright (six equations: the case's force, its
//!    longitudinal part at the wheel centre when the file's `brake_inboard` / `drive_inboard`
//!    says its torque goes inboard, the case's moment, the ball joints, the tie rod and
//!    whatever is mounted on it), each arm (six equations, with its pivot reactions), the
//!    rocker and the bar's lever (the moment about their axes). For the example's default
//!    cases and general cases at several travels and steers, for the rod on each of the three
//!    bodies, direct dampers on each body and the drop link on the rocker or an arm (variants
//!    made by editing the example's TOML text). Also: the `bends` flag of the legs against
//!    what each variant mounts on its arms.
//! 2. **Virtual work.** The damper's force against the power of the load over the upright's
//!    velocity field (`BodyMotion`) and the motion ratio (`Linkage::solve`): under a vertical
//!    load Fz at the contact patch the compression is `Fz · v_z(CP) / MR`; for a general
//!    load, `F·v + M·ω` plus the bar's power `τ · lever_rate`, with the bar's torque checked
//!    against `−k · (θ − θ_other)` from the file's rate and the two sides' lever angles.
//! 3. **A hand-worked planar corner** (the working is in the comments): every force of a
//!    symmetric corner in one y–z plane with a direct damper on the lower arm, from 2D statics.
//! 4. **Linearity and superposition** at the reference, and affinity (the bar's preload)
//!    away from it in roll mode.
//! 5. **Errors**: no spring, loads in g without `sprung_mass`, `fx` with `fx_g`, a tube wall
//!    thicker than its radius, an unknown member.
//! 6. **Safety factors** of one tube against σ_y·A/|F| and π²EI/(L²|F|) worked by hand.
//!
//! The legs of an arm with nothing mounted on it are two-force members: their axial forces are
//! checked against the truss split of the ball joint's load and, on the planar corner, by hand.
//!
//! Frames: the library's points and forces are in the corner frame (x forward, y outboard,
//! z up; mm, N, N·mm); the example file is SAE (z down), the planar file ISO (a left corner:
//! the corner frame itself).

use hardpoint_kinematics::{Body, BodyMotion, Corner, Hardpoint, Linkage, Point, Pose, Suspension};
use hardpoint_loads::{
    CaseError, Forces, LoadCase, LoadError, Loads, Member, MemberForce, StaticsError,
};
use std::f64::consts::PI;

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

/// Residuals relative to the applied load (N, and N·mm over the kingpin length).
const TOL: f64 = 1e-9;

fn example_text() -> String {
    std::fs::read_to_string(EXAMPLE).expect("the example is readable")
}

fn load(text: &str) -> Suspension {
    Suspension::from_toml_str(text, "edited.toml").unwrap_or_else(|e| panic!("{e}"))
}

/// `text` with the line of `key` in `[table]` replaced by `line` (removed when empty).
fn edit(text: &str, table: &str, key: &str, line: &str) -> String {
    let mut out = String::new();
    let mut section = String::new();
    let mut edited = 0;
    for l in text.lines() {
        let t = l.trim_start();
        if t.starts_with('[') {
            section = t.split('#').next().unwrap().trim().to_string();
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

/// `text` with the whole `[table]` (header to the next header) replaced by `block`.
fn replace_table(text: &str, table: &str, block: &str) -> String {
    let mut out = String::new();
    let mut inside = false;
    let mut found = false;
    for l in text.lines() {
        let t = l.trim_start();
        if t.starts_with('[') {
            inside = t.split('#').next().unwrap().trim() == format!("[{table}]");
            if inside {
                found = true;
                out.push_str(block);
                out.push('\n');
            }
        }
        if !inside {
            out.push_str(l);
            out.push('\n');
        }
    }
    assert!(found, "[{table}] in the text");
    out
}

// ---------------------------------------------------------------------------------------
// Variants of the example, and what each mounts where (known here, not asked of the library).
// ---------------------------------------------------------------------------------------

/// A body a link end is mounted on.
#[derive(Clone, Copy, Debug, PartialEq)]
enum On {
    Lca,
    Uca,
    Upright,
    Rocker,
}

struct Variant {
    name: String,
    text: String,
    /// The rod's outer end PR1 (rocker layouts).
    rod: Option<On>,
    /// The damper's moving end DM1.
    damper: On,
    /// The drop link's lower end AR1.
    drop_link: On,
}

/// Direct dampers on each body (the kinematics tests' ones, SAE file frame).
const DIRECT: [(On, &str, [f64; 3], [f64; 3]); 3] = [
    (
        On::Lca,
        "lca",
        [-2130.0, -560.0, -150.0],
        [-2120.0, -500.0, -420.0],
    ),
    (
        On::Uca,
        "uca",
        [-2150.0, -520.0, -300.0],
        [-2160.0, -300.0, -360.0],
    ),
    (
        On::Upright,
        "upright",
        [-2150.0, -590.0, -260.0],
        [-2140.0, -450.0, -520.0],
    ),
];

fn variants() -> Vec<Variant> {
    let base = example_text();
    let mut out = vec![];
    for (on, key) in [(On::Lca, "lca"), (On::Uca, "uca"), (On::Upright, "upright")] {
        out.push(Variant {
            name: format!("rod on {key}, bar on rocker"),
            text: edit(&base, "actuation", "rod_on", &format!("rod_on = \"{key}\"")),
            rod: Some(on),
            damper: On::Rocker,
            drop_link: On::Rocker,
        });
    }
    out.push(Variant {
        name: "rod on lca, bar on uca".into(),
        text: edit(&base, "anti_roll_bar", "link_on", "link_on = \"uca\""),
        rod: Some(On::Lca),
        damper: On::Rocker,
        drop_link: On::Uca,
    });
    for (on, key, a, b) in DIRECT {
        let block = format!(
            "[actuation]\ndamper_on = \"{key}\"\nDM1 = {a:?}\nDM2 = {b:?}\nspring_rate = 35.0\n"
        );
        let text = replace_table(&base, "actuation", &block);
        out.push(Variant {
            name: format!("damper on {key}, bar on lca"),
            text: edit(&text, "anti_roll_bar", "link_on", "link_on = \"lca\""),
            rod: None,
            damper: on,
            drop_link: On::Lca,
        });
    }
    // The longitudinal force's point of action from the other flags, and bump mode.
    out.push(Variant {
        name: "inboard brakes, hub drive".into(),
        text: edit(
            &edit(&base, "vehicle", "brake_inboard", "brake_inboard = true"),
            "vehicle",
            "drive_inboard",
            "drive_inboard = false",
        ),
        rod: Some(On::Lca),
        damper: On::Rocker,
        drop_link: On::Rocker,
    });
    out.push(Variant {
        name: "bump mode, travel at the wheel centre".into(),
        text: edit(
            &edit(&base, "analysis", "mode", "mode = \"bump\""),
            "analysis",
            "travel_at",
            "travel_at = \"wheel_centre\"",
        ),
        rod: Some(On::Lca),
        damper: On::Rocker,
        drop_link: On::Rocker,
    });
    out
}

/// A suspension ready for tests: the library's loads, and the kinematics' corner and linkage.
struct Setup {
    susp: Suspension,
    loads: Loads,
    corner: Corner,
    linkage: Linkage,
}

fn setup(text: &str) -> Setup {
    let susp = load(text);
    let loads = Loads::new(&susp).unwrap_or_else(|e| panic!("{e}"));
    let corner = susp.corner().unwrap();
    let linkage = susp.linkage(&corner).unwrap().expect("a linkage");
    Setup {
        susp,
        loads,
        corner,
        linkage,
    }
}

impl Setup {
    /// The case's pose: at its travel, or the roll-mode pose at its roll angle.
    fn pose(&self, case: &LoadCase) -> Pose {
        let at = self.susp.analysis.travel_at;
        match case.roll {
            None => self.corner.solve(case.travel, case.steer, at).unwrap(),
            Some(roll) => self.corner.solve_roll(roll, case.steer, at).unwrap().pose,
        }
    }

    fn solve(&self, case: &LoadCase) -> Forces {
        self.loads
            .solve(case)
            .unwrap_or_else(|e| panic!("{case}: {e}"))
            .forces
    }

    /// Where the longitudinal part of a force acts, by the file's flags: the wheel centre
    /// when its torque goes inboard (inboard brakes for a rearward force, driveshafts for a
    /// forward one).
    fn fx_at(&self, fx: f64, pose: &Pose) -> Point {
        let v = &self.susp.vehicle;
        let inboard = if fx < 0.0 {
            v.brake_inboard
        } else {
            v.drive_inboard
        };
        if inboard { pose.wcn } else { pose.cp }
    }
}

fn member(f: &Forces, m: Member) -> &MemberForce {
    f.get(m).unwrap_or_else(|| panic!("{m} is reported"))
}

fn unit(v: Point) -> Point {
    v / v.norm()
}

/// The member's force on the body at its end `b` (tension pulls it towards `a`), and there.
fn at_b(m: &MemberForce) -> (Point, Point) {
    (unit(m.a - m.b) * m.axial, m.b)
}

/// The member's force on the body at its end `a`, and there.
fn at_a(m: &MemberForce) -> (Point, Point) {
    (unit(m.b - m.a) * m.axial, m.a)
}

/// Resultant force and moment about `o` of `loads` (force, point) plus a free moment.
fn resultant(loads: &[(Point, Point)], o: &Point, free: Point) -> (Point, Point) {
    let f = loads.iter().map(|(f, _)| f).sum();
    let m = loads.iter().map(|(f, p)| (p - o).cross(f)).sum::<Point>() + free;
    (f, m)
}

fn close(a: &Point, b: &Point, tol: f64) -> bool {
    (a - b).norm() <= tol
}

/// The worst relative residual seen, and where.
#[derive(Default)]
struct Worst(f64, String);

impl Worst {
    fn see(&mut self, v: f64, what: impl FnOnce() -> String) {
        assert!(v.is_finite(), "{}: not finite", what());
        if v > self.0 {
            *self = Worst(v, what());
        }
    }
}

/// General cases (corner frame) at several poses: a braking one and a driving one, with a
/// moment.
fn general_cases() -> Vec<LoadCase> {
    let mut out = vec![];
    for (travel, steer) in [(0.0, 0.0), (-20.0, 0.0), (15.0, 8.0), (25.0, -10.0)] {
        for (name, f, m) in [
            (
                "braking",
                [-1200.0, -1500.0, 2500.0],
                [3.0e4, -2.0e4, 5.0e4],
            ),
            ("driving", [900.0, 700.0, 1800.0], [-1.0e4, 4.0e4, 0.0]),
        ] {
            out.push(LoadCase {
                name: format!("{name} at travel {travel}, steer {steer}"),
                force: Point::from(f),
                moment: Point::from(m),
                travel,
                steer,
                roll: None,
            });
        }
    }
    // Roll-mode poses given by their body roll angle, the bar twisted.
    for (roll, steer) in [(1.5, 0.0), (-2.0, 6.0)] {
        out.push(LoadCase {
            name: format!("cornering at roll {roll}, steer {steer}"),
            force: Point::new(-400.0, -1500.0, 1900.0),
            moment: Point::new(1.0e4, 0.0, -2.0e4),
            travel: 0.0,
            steer,
            roll: Some(roll),
        });
    }
    out
}

// ---------------------------------------------------------------------------------------
// 1. Equilibrium residuals.
// ---------------------------------------------------------------------------------------

/// Every body's balance for one case: the worst relative force and moment residual.
fn residuals(s: &Setup, v: &Variant, case: &LoadCase) -> (f64, f64) {
    use Hardpoint::*;
    let f = s.solve(case);
    let pose = s.pose(case);
    let lp = s.linkage.solve(&s.corner, &pose).unwrap();
    let spring = lp.spring.unwrap();
    let r = s.corner.reference();
    let load = case.force.norm();
    let len = (pose.uca3 - pose.lca3).norm();

    // The end points are the pose's (from the kinematics, not the loads crate).
    let exact = |a: &Point, b: &Point, what: &str| {
        assert!(
            close(a, b, 1e-9),
            "{}, {case}: {what} {a:?} vs {b:?}",
            v.name
        )
    };
    exact(&f.point, &pose.cp, "the force's point");
    let tie = member(&f, Member::TieRod);
    exact(&tie.a, &pose.tr1, "TR1");
    exact(&tie.b, &pose.tr2, "TR2");
    for (m, pivot, joint) in [
        (Member::LcaFront, r[Lca1], pose.lca3),
        (Member::LcaRear, r[Lca2], pose.lca3),
        (Member::UcaFront, r[Uca1], pose.uca3),
        (Member::UcaRear, r[Uca2], pose.uca3),
    ] {
        exact(&member(&f, m).a, &pivot, "a leg's pivot");
        exact(&member(&f, m).b, &joint, "a leg's joint");
    }
    let damper = member(&f, Member::Damper);
    exact(&damper.a, &spring.dm2, "DM2");
    exact(&damper.b, &spring.dm1, "DM1");
    let rod = f.get(Member::Rod);
    assert_eq!(rod.is_some(), v.rod.is_some(), "{}: the rod", v.name);
    if let (Some(rod), Some(rp)) = (rod, spring.rod) {
        exact(&rod.a, &rp.pr2, "PR2");
        exact(&rod.b, &rp.pr1, "PR1");
    }
    let drop = member(&f, Member::DropLink);
    let bar = lp.bar.unwrap();
    exact(&drop.a, &bar.ar2, "AR2");
    exact(&drop.b, &bar.ar1, "AR1");

    // The `bends` flags: a leg bends exactly when its arm carries a mount.
    let mounts = |on: On| v.rod == Some(on) || v.damper == on || v.drop_link == on;
    for (m, on) in [
        (Member::LcaFront, On::Lca),
        (Member::LcaRear, On::Lca),
        (Member::UcaFront, On::Uca),
        (Member::UcaRear, On::Uca),
    ] {
        assert_eq!(member(&f, m).bends, mounts(on), "{}: {m}.bends", v.name);
    }
    for m in [Member::TieRod, Member::Damper, Member::DropLink] {
        assert!(
            !member(&f, m).bends,
            "{}: {m} is a two-force member",
            v.name
        );
    }

    // The loads on each body.
    let on_body = |on: On| {
        let mut l: Vec<(Point, Point)> = vec![];
        if let Some(rod) = rod
            && v.rod == Some(on)
        {
            l.push(at_b(rod));
        }
        if v.damper == on {
            l.push(at_b(damper));
        }
        if v.drop_link == on {
            l.push(at_b(drop));
        }
        l
    };
    let fx = Point::new(case.force.x, 0.0, 0.0);
    let rest = case.force - fx;
    let mut upright = vec![
        (rest, pose.cp),
        (fx, s.fx_at(case.force.x, &pose)),
        (f.lca3, pose.lca3),
        (f.uca3, pose.uca3),
        at_b(tie),
    ];
    upright.extend(on_body(On::Upright));
    let mut lca = vec![
        (-f.lca3, pose.lca3),
        (f.lca_pivots[0], r[Lca1]),
        (f.lca_pivots[1], r[Lca2]),
    ];
    lca.extend(on_body(On::Lca));
    let mut uca = vec![
        (-f.uca3, pose.uca3),
        (f.uca_pivots[0], r[Uca1]),
        (f.uca_pivots[1], r[Uca2]),
    ];
    uca.extend(on_body(On::Uca));

    let (mut worst_f, mut worst_m) = (0.0_f64, 0.0_f64);
    for (loads, o, free) in [
        (&upright, pose.lca3, case.moment),
        (&lca, r[Lca1], Point::zeros()),
        (&uca, r[Uca1], Point::zeros()),
    ] {
        let (rf, rm) = resultant(loads, &o, free);
        worst_f = worst_f.max(rf.norm() / load);
        worst_m = worst_m.max(rm.norm() / (load * len));
    }
    // The rocker: the rod at PR2, the damper at DM1, the drop link at AR1 when on it, and
    // the chassis's reaction at the pivot, whose moment has no part along the axis.
    assert_eq!(
        f.rocker.is_some(),
        s.linkage.rocker_axis().is_some(),
        "{}: the rocker's reaction",
        v.name
    );
    if let (Some((pivot, axis)), Some(reaction)) = (s.linkage.rocker_axis(), f.rocker) {
        exact(&reaction.at, &pivot, "the rocker's pivot");
        let mut l = vec![at_a(rod.unwrap()), (reaction.force, pivot)];
        l.extend(on_body(On::Rocker));
        let (rf, rm) = resultant(&l, &pivot, reaction.moment);
        worst_f = worst_f.max(rf.norm() / load);
        worst_m = worst_m.max(rm.norm() / (load * len));
        worst_m = worst_m.max(reaction.moment.dot(&axis).abs() / (load * len));
    }
    // The bar's lever: the drop link at AR2 and the bar's torque.
    let (pivot, axis) = s.linkage.bar_axis().unwrap();
    let (_, m) = resultant(&[at_a(drop)], &pivot, Point::zeros());
    worst_m = worst_m.max((m.dot(&axis) + f.bar_torque).abs() / (load * len));
    (worst_f, worst_m)
}

#[test]
fn every_body_is_in_equilibrium() {
    let (mut wf, mut wm) = (Worst::default(), Worst::default());
    let mut count = 0;
    for v in variants() {
        let s = setup(&v.text);
        let mut cases = s.loads.cases().to_vec();
        assert!(cases.len() >= 6, "{}: the default cases", v.name);
        cases.extend(general_cases());
        for case in &cases {
            let (f, m) = residuals(&s, &v, case);
            wf.see(f, || format!("{}: {case}", v.name));
            wm.see(m, || format!("{}: {case}", v.name));
            count += 1;
        }
    }
    println!(
        "{count} cases; worst force residual {:.3e} ({}), moment {:.3e} ({})",
        wf.0, wf.1, wm.0, wm.1
    );
    assert!(wf.0 < TOL, "force residual {:.3e} at {}", wf.0, wf.1);
    assert!(wm.0 < TOL, "moment residual {:.3e} at {}", wm.0, wm.1);
}

/// The legs of an arm with nothing mounted on it are two-force members: the force of the
/// upright on the arm at the ball joint decomposes along the two legs (a 3×2 system, solved
/// here by its normal equations; its residual is zero because the arm's moment about its axis
/// vanishes), and each leg's reported axial force must be that component.
fn truss_legs(joint_load: &Point, joint: &Point, p1: &Point, p2: &Point) -> (f64, f64, f64) {
    // Chassis on the arm: t1·e1 + t2·e2 = −joint_load (tension pulls towards the pivots).
    let (e1, e2) = (unit(p1 - joint), unit(p2 - joint));
    let rhs = -joint_load;
    let (a11, a12, a22) = (e1.dot(&e1), e1.dot(&e2), e2.dot(&e2));
    let (b1, b2) = (e1.dot(&rhs), e2.dot(&rhs));
    let det = a11 * a22 - a12 * a12;
    let t1 = (b1 * a22 - a12 * b2) / det;
    let t2 = (a11 * b2 - a12 * b1) / det;
    let residual = (e1 * t1 + e2 * t2 - rhs).norm();
    (t1, t2, residual)
}

#[test]
fn legs_of_an_unmounted_arm_carry_the_truss_forces() {
    use Hardpoint::*;
    let mut worst = Worst::default();
    for v in variants() {
        let s = setup(&v.text);
        let r = s.corner.reference();
        let mut cases = s.loads.cases().to_vec();
        cases.extend(general_cases());
        for case in &cases {
            let f = s.solve(case);
            let pose = s.pose(case);
            let load = case.force.norm();
            for (on, joint_load, joint, p1, p2, m1, m2) in [
                (
                    On::Lca,
                    -f.lca3,
                    pose.lca3,
                    r[Lca1],
                    r[Lca2],
                    Member::LcaFront,
                    Member::LcaRear,
                ),
                (
                    On::Uca,
                    -f.uca3,
                    pose.uca3,
                    r[Uca1],
                    r[Uca2],
                    Member::UcaFront,
                    Member::UcaRear,
                ),
            ] {
                if v.rod == Some(on) || v.damper == on || v.drop_link == on {
                    continue;
                }
                let (t1, t2, res) = truss_legs(&joint_load, &joint, &p1, &p2);
                assert!(
                    res < TOL * load,
                    "{}: {case}: not in the arm's plane",
                    v.name
                );
                for (m, t) in [(m1, t1), (m2, t2)] {
                    let got = member(&f, m).axial;
                    worst.see((got - t).abs() / load, || {
                        format!("{}: {case}: {m} {got} N, truss {t} N", v.name)
                    });
                }
            }
        }
    }
    println!("worst leg error {:.3e} of the load ({})", worst.0, worst.1);
    assert!(worst.0 < TOL, "{:.3e}: {}", worst.0, worst.1);
}

// ---------------------------------------------------------------------------------------
// 2. Virtual work.
// ---------------------------------------------------------------------------------------

/// Torsional rate of the file's bar (N·mm/rad), from its `rate` in Nm/deg.
fn bar_rate(s: &Setup) -> f64 {
    s.susp.anti_roll_bar.unwrap().rate * 1000.0 / (PI / 180.0)
}

#[test]
fn vertical_load_damper_force_is_fz_times_cp_velocity_over_motion_ratio() {
    // Bump mode: both sides at the same travel, the bar untwisted at every travel (and at the
    // reference in roll mode too).
    let mut worst = Worst::default();
    for text in [
        example_text(),
        edit(&example_text(), "analysis", "mode", "mode = \"bump\""),
    ] {
        let s = setup(&text);
        let bump = s.susp.analysis.mode == hardpoint_kinematics::Mode::Bump;
        let travels: &[f64] = if bump {
            &[-25.0, -10.0, 0.0, 12.0, 25.0]
        } else {
            &[0.0]
        };
        for &travel in travels {
            let fz = 2237.0;
            let case = LoadCase {
                name: format!("Fz at travel {travel}"),
                force: Point::new(0.0, 0.0, fz),
                moment: Point::zeros(),
                travel,
                steer: 0.0,
                roll: None,
            };
            let f = s.solve(&case);
            let pose = s.pose(&case);
            let motion = BodyMotion::new(&s.corner, &pose).unwrap();
            let mr = -s
                .linkage
                .solve(&s.corner, &pose)
                .unwrap()
                .spring
                .unwrap()
                .damper_rate;
            let vz = motion.velocity(Body::Upright, &pose.cp).z;
            let want = fz * vz / mr; // compression
            let got = -member(&f, Member::Damper).axial;
            assert_eq!(f.bar_torque, 0.0, "travel {travel}: the bar is untwisted");
            assert_eq!(member(&f, Member::DropLink).axial, 0.0);
            worst.see((got - want).abs() / want.abs(), || {
                format!("bump {bump}, travel {travel}: {got} N vs {want} N")
            });
        }
    }
    println!("worst relative error {:.3e} ({})", worst.0, worst.1);
    assert!(worst.0 < TOL, "{:.3e}: {}", worst.0, worst.1);
}

#[test]
fn damper_force_is_the_virtual_work_of_any_load() {
    // Over the upright's velocity field per mm of wheel-centre travel (at fixed rack):
    // F·v(point) + M·ω + τ·lever_rate − T·damper_rate = 0, T the damper's tension, τ the
    // bar's torque on this side's lever (its power over the lever's rate).
    let mut worst = Worst::default();
    let mut worst_bar = Worst::default();
    for v in variants() {
        let s = setup(&v.text);
        let at = s.susp.analysis.travel_at;
        let roll = s.susp.analysis.mode == hardpoint_kinematics::Mode::Roll;
        let mut cases = s.loads.cases().to_vec();
        cases.extend(general_cases());
        for case in &cases {
            let f = s.solve(case);
            let pose = s.pose(case);
            let motion = BodyMotion::new(&s.corner, &pose).unwrap();
            let lp = s.linkage.solve(&s.corner, &pose).unwrap();
            let up = motion.twist(Body::Upright);
            let fx = Point::new(case.force.x, 0.0, 0.0);
            let rest = case.force - fx;
            let bar = lp.bar.unwrap();
            let power = rest.dot(&up.velocity_of(&pose.cp))
                + fx.dot(&up.velocity_of(&s.fx_at(fx.x, &pose)))
                + case.moment.dot(&up.angular)
                + f.bar_torque * bar.lever_rate;
            let want = power / lp.spring.unwrap().damper_rate;
            let got = member(&f, Member::Damper).axial;
            worst.see((got - want).abs() / case.force.norm(), || {
                format!("{}: {case}: {got} N vs {want} N", v.name)
            });
            // The bar's torque: −k (θ − θ_other), the other side (this corner's mirror image)
            // at the opposite travel in roll mode (and in a case given by its roll angle), the
            // same in bump mode; the rack moves it the other way in its own frame (towards the
            // vehicle's right is outboard there).
            let other = match case.roll {
                Some(r) => s.corner.solve_roll(r, case.steer, at).unwrap().other,
                None => {
                    let other_travel = if roll { -case.travel } else { case.travel };
                    s.corner
                        .solve_rack(other_travel, -s.corner.rack_outboard(case.steer), at)
                        .unwrap()
                }
            };
            let ob = s.linkage.solve(&s.corner, &other).unwrap().bar.unwrap();
            let want = -bar_rate(&s) * (bar.lever_angle - ob.lever_angle);
            worst_bar.see((f.bar_torque - want).abs() / (1.0 + want.abs()), || {
                format!("{}: {case}: {} vs {want} N·mm", v.name, f.bar_torque)
            });
            if (roll && case.travel != 0.0) || case.roll.is_some() {
                assert!(want.abs() > 1e3, "the bar is twisted at {case}");
            }
        }
    }
    println!(
        "worst damper error {:.3e} of the load ({})",
        worst.0, worst.1
    );
    println!(
        "worst bar torque error {:.3e} ({})",
        worst_bar.0, worst_bar.1
    );
    assert!(worst.0 < TOL, "{:.3e}: {}", worst.0, worst.1);
    assert!(worst_bar.0 < TOL, "{:.3e}: {}", worst_bar.0, worst_bar.1);
}

// ---------------------------------------------------------------------------------------
// 3. A hand-worked planar corner.
// ---------------------------------------------------------------------------------------

/// A left corner in the ISO frame (the corner frame itself: x forward, y outboard, z up).
/// Everything lies in the plane x = 0 except the arms' pivots, at x = ±100 (so each arm is a
/// symmetric A-arm about that plane), and the tie rod, 80 mm behind it.
const PLANAR: &str = include_str!("planar.toml");

#[test]
fn planar_corner_by_hand() {
    // Fz = 1000 N up at the contact patch CP = WCN − (0, 0, 250) = (0, 320, 0) (zero camber).
    // Moments in the y–z plane about the x axis: M = r_y F_z − r_z F_y.
    //
    // Tie rod: the kingpin LCA3–UCA3 lies in the plane x = 0, and so do the load and the ball
    // joints' lines of action through it; the tie rod (along y, at x = −80) has a moment
    // about the kingpin, so its force is 0.
    //
    // Upper arm: nothing but its ball joint, so its force on the upright at UCA3 lies in the
    // arm's plane (z = 350): horizontal, F_U = (0, u, 0).
    // Upright, moments about LCA3 = (0, 300, 100):
    //   load at CP: r = (0, 20, −100): 20·Fz;   F_U at UCA3: r = (0, −30, 250): −250·u
    //   ⇒ u = 20·Fz/250 = 0.08·Fz = 80 N (the arm pushes the upright outboard).
    // Forces: F_L = −(F_U + Fz ẑ) = (0, −80, −1000) N at LCA3.
    //
    // Upper legs (two-force members): UCA3 → UCA1,2 = (±100, −220, 0), length √58400. The
    // arm's joint carries −F_U = (0, −80, 0), so t(e1 + e2) = (0, 80, 0) with
    // e1 + e2 = (0, −440/√58400, 0): t = −80·√58400/440 = −43.938 N each (compression).
    //
    // Lower arm: about its axis (x through y = 0, z = 100): −F_L = (0, 80, 1000) at
    // r = (0, 300, 0): 300·1000 = 3e5 N·mm; the damper, tension T along
    // DM1 → DM2 = (0, −50, 300)/√92500 at r = (0, 200, 0): 200·300·T/√92500
    //   ⇒ T = −3e5·√92500/(200·300) = −5·√92500 = −1520.69 N (compression).
    // The damper's force on the arm: T·(0, −50, 300)/√92500 = (0, 250, −1500) N.
    // Pivot reactions: the loads on the lower arm sum to (0, 330, −500) N and lie in x = 0, so
    // each pivot carries (±a, −165, 250) N (+a at LCA1, x = +100), a the split along the pivot
    // axis closest to a truss: LCA1's leg runs along e = (−100, 300, 0)/√100000 to the joint,
    // and the reaction's part across it, |R|² − (R·e)² = a² + 165² + 250² − (a + 495)²/10, is
    // least at a = 55 (LCA2's the mirror image). The upper arm's legs are two-force
    // members, so each pivot's reaction lies along its leg: t·e_i with e_1,2 =
    // (±100, −220, 0)/√58400 and t = −43.938 N: (∓80·100/440, 80·220/440, 0) =
    // (∓18.1818, 40, 0) N at UCA1 (x = +100) and UCA2.
    let s = load(PLANAR);
    let loads = Loads::new(&s).unwrap();
    let case = &loads.cases()[0];
    assert_eq!(case.force, Point::new(0.0, 0.0, 1000.0));
    let f = loads.solve(case).unwrap().forces;
    let tol = TOL * 1000.0;
    let check = |what: &str, got: &Point, want: Point| {
        assert!(close(got, &want, tol), "{what}: {got:?} vs {want:?}");
    };
    check("CP", &f.point, Point::new(0.0, 320.0, 0.0));
    check("F_U", &f.uca3, Point::new(0.0, 80.0, 0.0));
    check("F_L", &f.lca3, Point::new(0.0, -80.0, -1000.0));
    check("LCA1", &f.lca_pivots[0], Point::new(55.0, -165.0, 250.0));
    check("LCA2", &f.lca_pivots[1], Point::new(-55.0, -165.0, 250.0));
    // A leg's axial force is its reaction's component along it, towards its pivot:
    // (55·100 + 165·300)/√100000 = 55000/√100000 N, tension.
    let lca_leg = 55000.0 / 100000.0_f64.sqrt();
    for m in [Member::LcaFront, Member::LcaRear] {
        assert!((member(&f, m).axial - lca_leg).abs() < tol, "{m}");
    }
    check(
        "UCA1",
        &f.uca_pivots[0],
        Point::new(-8000.0 / 440.0, 40.0, 0.0),
    );
    check(
        "UCA2",
        &f.uca_pivots[1],
        Point::new(8000.0 / 440.0, 40.0, 0.0),
    );
    let axial = |m: Member| member(&f, m).axial;
    assert!(
        axial(Member::TieRod).abs() < tol,
        "{}",
        axial(Member::TieRod)
    );
    let t = -5.0 * 92500.0_f64.sqrt();
    assert!(
        (axial(Member::Damper) - t).abs() < tol,
        "{}",
        axial(Member::Damper)
    );
    assert!(f.get(Member::Rod).is_none() && f.get(Member::DropLink).is_none());
    assert!(member(&f, Member::LcaFront).bends && !member(&f, Member::UcaFront).bends);
}

#[test]
fn planar_corner_upper_legs_by_hand() {
    // The working of `planar_corner_by_hand`: each upper leg carries t = −80·√58400/440 N.
    let s = load(PLANAR);
    let loads = Loads::new(&s).unwrap();
    let f = loads.solve(&loads.cases()[0]).unwrap().forces;
    let t = -80.0 * 58400.0_f64.sqrt() / 440.0;
    for m in [Member::UcaFront, Member::UcaRear] {
        let got = member(&f, m).axial;
        assert!((got - t).abs() < 1e-6, "{m}: {got} N vs {t} N");
    }
}

// ---------------------------------------------------------------------------------------
// 4. Linearity and superposition.
// ---------------------------------------------------------------------------------------

/// Every reported force of `f` as one list (members' axial forces, joints, pivots, bar).
fn all_forces(f: &Forces) -> Vec<f64> {
    let mut out: Vec<f64> = f.members.iter().map(|m| m.axial).collect();
    for p in [f.lca3, f.uca3, f.lca_pivots[0], f.lca_pivots[1]]
        .iter()
        .chain(&[f.uca_pivots[0], f.uca_pivots[1]])
    {
        out.extend(p.iter());
    }
    out.push(f.bar_torque / 100.0);
    out
}

fn case_of(force: [f64; 3], moment: [f64; 3], travel: f64, steer: f64) -> LoadCase {
    LoadCase {
        name: format!("{force:?} {moment:?} at {travel}, {steer}"),
        force: Point::from(force),
        moment: Point::from(moment),
        travel,
        steer,
        roll: None,
    }
}

#[test]
fn forces_are_linear_at_the_reference_and_affine_away_from_it() {
    let mut worst = Worst::default();
    for v in variants() {
        let s = setup(&v.text);
        let roll = s.susp.analysis.mode == hardpoint_kinematics::Mode::Roll;
        // The longitudinal components of a pair share a sign: a rearward (braking) and a
        // forward (drive) force act at different points when one of their torques goes
        // inboard, so a braking and a driving case do not superpose (by design).
        for (travel, steer, fx) in [
            (0.0, 0.0, -1.0),
            (0.0, 0.0, 1.0),
            (20.0, 0.0, -1.0),
            (20.0, 0.0, 1.0),
            (-15.0, 6.0, -1.0),
            (-15.0, 6.0, 1.0),
        ] {
            let a = case_of(
                [800.0 * fx, -1400.0, 2200.0],
                [2e4, 0.0, -3e4],
                travel,
                steer,
            );
            let b = case_of([300.0 * fx, 900.0, 1500.0], [0.0, 1e4, 2e4], travel, steer);
            let zero = case_of([0.0; 3], [0.0; 3], travel, steer);
            let twice = LoadCase {
                force: a.force * 2.0,
                moment: a.moment * 2.0,
                ..a.clone()
            };
            let sum = LoadCase {
                force: a.force + b.force,
                moment: a.moment + b.moment,
                ..a.clone()
            };
            let [fa, fb, f0, f2, fs] =
                [&a, &b, &zero, &twice, &sum].map(|c| all_forces(&s.solve(c)));
            // The bar's torque is a load of its own (the twist of the pose), the same in every
            // case at a pose: the response is affine, f(c) = f0 + L c. At the reference, and
            // everywhere in bump mode without steer, f0 = 0.
            if travel == 0.0 || (!roll && steer == 0.0) {
                let max = f0.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                assert!(
                    max < 1e-9,
                    "{}: no load, no force at {travel}: {max}",
                    v.name
                );
            }
            let scale = a.force.norm() + b.force.norm();
            for i in 0..fa.len() {
                let lin = (f2[i] - f0[i]) - 2.0 * (fa[i] - f0[i]);
                let sup = (fs[i] - f0[i]) - (fa[i] - f0[i]) - (fb[i] - f0[i]);
                worst.see(lin.abs().max(sup.abs()) / scale, || {
                    format!("{}: force {i} at travel {travel}, steer {steer}", v.name)
                });
            }
        }
    }
    println!(
        "worst linearity error {:.3e} of the load ({})",
        worst.0, worst.1
    );
    assert!(worst.0 < TOL, "{:.3e}: {}", worst.0, worst.1);
}

// ---------------------------------------------------------------------------------------
// 5. Errors.
// ---------------------------------------------------------------------------------------

fn case_error(text: &str) -> CaseError {
    match Loads::new(&load(text)) {
        Err(LoadError::Case(e)) => e,
        Err(e) => panic!("not a case error: {e}"),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn a_corner_without_a_spring_is_an_error_not_nan() {
    // No actuation and no bar: no linkage at all. No actuation but a bar on the lower arm:
    // a linkage without a spring.
    let base = replace_table(&example_text(), "actuation", "");
    let no_linkage = replace_table(&base, "anti_roll_bar", "");
    let bar_only = edit(&base, "anti_roll_bar", "link_on", "link_on = \"lca\"");
    for text in [no_linkage, bar_only] {
        let loads = Loads::new(&load(&text)).unwrap();
        for case in loads.cases() {
            assert_eq!(
                loads.solve(case),
                Err(LoadError::Statics(StaticsError::NoSpring)),
                "{case}"
            );
        }
    }
}

#[test]
fn loads_in_g_need_the_sprung_mass() {
    let base = edit(&example_text(), "vehicle", "sprung_mass", "");
    // The default cases are in g.
    let e = case_error(&base);
    assert_eq!(e.key, "vehicle.sprung_mass", "{e}");
    // A case in g.
    let text = format!(
        "{base}\n[[load_case]]\nname = \"in N\"\nfz = 1000.0\n\n[[load_case]]\nname = \"bump\"\nfz_g = 3.0\n"
    );
    let e = case_error(&text);
    assert!(e.key.starts_with("load_case[2]"), "{e}");
    assert!(e.to_string().contains("sprung_mass"), "{e}");
    // In N only: fine, and exactly the N given (SAE: z down, so fz = −1000 pushes up).
    let text = format!("{base}\n[[load_case]]\nname = \"in N\"\nfz = -1000.0\nmx = 2.0\n");
    let loads = Loads::new(&load(&text)).unwrap();
    assert_eq!(loads.cases()[0].force, Point::new(0.0, 0.0, 1000.0));
    // A moment about x (N·m, SAE) is the same axial vector in the corner frame (x kept).
    assert_eq!(loads.cases()[0].moment, Point::new(2000.0, 0.0, 0.0));
}

#[test]
fn a_component_in_n_and_in_g_is_an_error() {
    let text = format!(
        "{}\n[[load_case]]\nname = \"both\"\nfx = 100.0\nfx_g = 1.0\n",
        example_text()
    );
    let e = case_error(&text);
    assert_eq!(e.key, "load_case[1].fx_g", "{e}");
    assert!(e.message.contains("fx"), "{e}");
}

#[test]
fn bad_member_tables_are_errors() {
    let text = format!("{}\n[members.tie_rod]\nwall = 10.0\n", example_text());
    let e = case_error(&text);
    assert_eq!(e.key, "members.tie_rod.wall", "{e}");
    let text = format!("{}\n[members.wishbone]\nwall = 1.0\n", example_text());
    let e = case_error(&text);
    assert_eq!(e.key, "members.wishbone", "{e}");
    assert!(e.message.contains("unknown"), "{e}");
}

// ---------------------------------------------------------------------------------------
// 6. Safety factors.
// ---------------------------------------------------------------------------------------

#[test]
fn rod_safety_factors_by_hand() {
    // A 16 × 1.5 mm tube, E = 200 GPa, σ_y = 500 MPa: r_o = 8, r_i = 6.5 mm,
    //   A = π (64 − 42.25) = 21.75 π = 68.3296 mm²,
    //   I = π/4 (4096 − 1785.0625) = 577.734375 π = 1815.0 mm⁴.
    // Yield: σ_y A / |F| = 10875 π / |F|; buckling (pin-ended, L = |PR1 − PR2|):
    //   π² E I / (L² |F|) = 1.1554687e8 π³ / (L² |F|).
    let text = format!(
        "{}\n[members.rod]\nouter_diameter = 16.0\nwall = 1.5\nyoungs_modulus = 200000.0\nyield_strength = 500.0\n",
        example_text()
    );
    let loads = Loads::new(&load(&text)).unwrap();
    let tube = loads
        .tubes()
        .iter()
        .find(|(m, _)| *m == Member::Rod)
        .unwrap()
        .1;
    assert!((tube.area() - 21.75 * PI).abs() < 1e-12);
    assert!((tube.second_moment() - 577.734375 * PI).abs() < 1e-9);
    let bump = &loads.cases()[0];
    let result = loads.solve(bump).unwrap();
    let rod = member(&result.forces, Member::Rod);
    assert!(rod.axial < 0.0, "the pushrod is compressed in bump");
    let f = rod.axial.abs();
    // The example's rod: PR1 = (−2140, −570, −150), PR2 = (−2140, −300, −420) (SAE), so
    // L = 270·√2 = 381.84 mm at the reference.
    let l = 270.0 * 2.0_f64.sqrt();
    assert!(((rod.b - rod.a).norm() - l).abs() < 1e-9);
    let safety = result
        .safety
        .iter()
        .find(|(m, _)| *m == Member::Rod)
        .unwrap()
        .1;
    let want_yield = 10875.0 * PI / f;
    let want_buckling = 1.155_468_75e8 * PI.powi(3) / (l * l * f);
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(rel(safety.yield_factor.unwrap(), want_yield) < 1e-12);
    assert!(rel(safety.buckling_factor.unwrap(), want_buckling) < 1e-12);
    println!("rod {f:.1} N: yield {want_yield:.3}, buckling {want_buckling:.3} (L = {l:.2} mm)");
    // A member in tension has no buckling factor; the damper has no tube.
    for (m, sf) in &result.safety {
        if member(&result.forces, *m).axial > 0.0 {
            assert_eq!(sf.buckling_factor, None, "{m}");
        }
        assert_ne!(*m, Member::Damper);
    }
}
