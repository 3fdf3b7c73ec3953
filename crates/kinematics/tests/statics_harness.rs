//! The static-equilibrium harness (`support/statics.rs`) on corners whose motion ratio is
//! worked by hand, on frame changes, and against an instantaneous velocity analysis of a real
//! corner (the principle of virtual work: the equilibrium force per unit damper compression
//! equals `−dℓ/dz`).
//!
//! Conventions: corner frame (x forward, y outboard, z up, mm); `a` is the upward speed of the
//! wheel centre or of a ball joint as stated, ℓ the damper length, MR = −dℓ/dz (positive when
//! the damper shortens as the wheel moves up).

mod support {
    pub mod statics;
}

use nalgebra::{DMatrix, DVector};
use support::statics::{
    Body, Pose, Spring, wheel_force_along_per_damper_force, wheel_force_per_damper_force,
};

/// Agreement with a hand-worked or independently computed ratio.
const TOL: f64 = 1e-12;

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: V3) -> V3 {
    let n = dot(a, a).sqrt();
    [a[0] / n, a[1] / n, a[2] / n]
}

fn assert_close(got: f64, want: f64, what: &str) {
    assert!(
        (got - want).abs() <= TOL * want.abs().max(1.0),
        "{what}: got {got:.15}, want {want:.15}"
    );
}

fn ratio(pose: &Pose, spring: &Spring) -> f64 {
    wheel_force_per_damper_force(pose, spring).expect("the equilibrium system solves")
}

/// Parallel, equal, horizontal arms with pivot axes along x (radius 300 mm, 200 mm apart), a
/// vertical kingpin LCA3–UCA3 at x = 0, y = 300 and a horizontal tie rod along y.
///
/// Velocity of the corner when the lower arm turns at ω about x: LCA3 moves at
/// ω x̂ × (0, 300, 0) = (0, 0, 300ω) =: (0, 0, a), UCA3 likewise at (0, 0, 300ω_U). The upright
/// is rigid, so (v_UCA3 − v_LCA3) · (UCA3 − LCA3) = (300ω_U − a)·200 = 0: both joints rise at
/// a and the upright's angular velocity is along the kingpin (z). A steer rate ω_s about z moves
/// TR2 at ω_s ẑ × (TR2 − LCA3) = ω_s (0, −150, 0), along the tie rod, which forbids it: ω_s = 0.
/// The upright translates straight up at a, and so does every point on it (WCN included).
fn parallelogram() -> Pose {
    Pose {
        lca1: [-100.0, 0.0, 0.0],
        lca2: [100.0, 0.0, 0.0],
        lca3: [0.0, 300.0, 0.0],
        uca1: [-100.0, 0.0, 200.0],
        uca2: [100.0, 0.0, 200.0],
        uca3: [0.0, 300.0, 200.0],
        tr1: [-150.0, 0.0, 100.0],
        tr2: [-150.0, 300.0, 100.0],
        wcn: [0.0, 350.0, 100.0],
    }
}

/// Case 1: a vertical damper on the upright of the parallelogram corner. The upright translates
/// straight up, so DM1 rises with the wheel centre: with DM2 above, dℓ/dz = −1 and MR = 1; with
/// DM2 below, dℓ/dz = +1 and MR = −1.
#[test]
fn vertical_damper_on_a_translating_upright_has_ratio_one() {
    let pose = parallelogram();
    let above = Spring::Direct {
        damper_on: Body::Upright,
        dm1: [0.0, 250.0, 50.0],
        dm2: [0.0, 250.0, 400.0],
    };
    assert_close(ratio(&pose, &above), 1.0, "DM2 above DM1");
    let below = Spring::Direct {
        damper_on: Body::Upright,
        dm1: [0.0, 250.0, 50.0],
        dm2: [0.0, 250.0, -300.0],
    };
    assert_close(ratio(&pose, &below), -1.0, "DM2 below DM1");
    // A horizontal damper neither shortens nor lengthens: MR = 0.
    let across = Spring::Direct {
        damper_on: Body::Upright,
        dm1: [0.0, 250.0, 50.0],
        dm2: [0.0, -100.0, 50.0],
    };
    assert_close(ratio(&pose, &across), 0.0, "horizontal damper");
}

/// Horizontal arms with pivot axes along x, the lower of radius 300 mm, the upper of radius
/// 200 mm, so the kingpin leans inboard: UCA3 − LCA3 = 100 K with K = (0, −1, 2). The tie rod
/// TR1–TR2 is inclined, d = TR2 − TR1 = (0, 300, 150), and the wheel centre sits 30 mm forward
/// of the kingpin.
///
/// Velocity: LCA3 and UCA3 both move vertically (horizontal arms), so (v_UCA3 − v_LCA3) · K =
/// 0 makes them rise at the same a, and the upright's angular velocity is along the kingpin:
/// ω K (unnormalised K). With r = TR2 − LCA3 = (−150, 0, 100), K × r = (−100, −300, −150), so
/// v_TR2 = (−100ω, −300ω, a − 150ω); the tie rod's length fixes d · v_TR2 = −90000ω + 150a −
/// 22500ω = 0, ω = a/750. With r = WCN − LCA3 = (30, 50, 100), (K × r)_z = 30, so the wheel
/// centre rises at a + 30ω = 1.04 a: the lever ratio of LCA3 to the wheel centre is 1/1.04.
fn leaning_kingpin() -> Pose {
    Pose {
        lca1: [-100.0, 0.0, 0.0],
        lca2: [100.0, 0.0, 0.0],
        lca3: [0.0, 300.0, 0.0],
        uca1: [-100.0, 0.0, 200.0],
        uca2: [100.0, 0.0, 200.0],
        uca3: [0.0, 200.0, 200.0],
        tr1: [-150.0, 0.0, -50.0],
        tr2: [-150.0, 300.0, 100.0],
        wcn: [30.0, 350.0, 100.0],
    }
}

/// Case 2: a damper on the lower arm at half its radius (DM1 = (0, 150, 0), 150 mm from the
/// axis). DM1 rises at a/2 while the wheel centre rises at 1.04 a.
///
/// * Vertical damper, DM2 above: dℓ/dt = −a/2, MR = 0.5 × (1/1.04) = 25/52.
/// * Damper along (0, −3, 4)/5 from DM1 (DM2 = DM1 + (0, 90, 120) — up and outboard): the unit
///   vector from DM2 to DM1 is (0, −0.6, −0.8), dℓ/dt = −0.8 × a/2, MR = 0.4/1.04 = 5/13.
#[test]
fn damper_on_the_lower_arm_at_half_radius() {
    let pose = leaning_kingpin();
    let vertical = Spring::Direct {
        damper_on: Body::Lca,
        dm1: [0.0, 150.0, 0.0],
        dm2: [0.0, 150.0, 300.0],
    };
    assert_close(ratio(&pose, &vertical), 25.0 / 52.0, "vertical");
    let inclined = Spring::Direct {
        damper_on: Body::Lca,
        dm1: [0.0, 150.0, 0.0],
        dm2: [0.0, 240.0, 120.0],
    };
    assert_close(ratio(&pose, &inclined), 5.0 / 13.0, "inclined");
    // The same vertical damper on the parallelogram corner (lever ratio 1): MR = 0.5.
    assert_close(ratio(&parallelogram(), &vertical), 0.5, "parallelogram");
}

/// A rocker on the parallelogram corner (wheel centre and upright rising at a), turning about
/// the axis along x through RKP = (0, 10, 170). Its arms are equal (50 mm) and at right angles:
/// PR2 − RKP = (0, 40, 30), DM1 − RKP = (0, −30, 40). The rod runs from PR1 = (0, 200, 0) along
/// e = (0, −3, 4)/5 to PR2 = (0, 50, 200), perpendicular to the first arm; the damper runs from
/// DM1 = (0, −20, 210) along −(0, 4, 3)/5 to DM2 = (0, −220, 60), perpendicular to the second.
///
/// Rocker: PR2 can only move at ω_r x̂ × (0, 40, 30) = 50ω_r e, along the rod, so the rod's
/// length makes 50ω_r = v_PR1 · e =: s (the rod motion). DM1 moves at ω_r x̂ × (0, −30, 40) =
/// −50ω_r (0, 4, 3)/5, straight at DM2, so the damper shortens at s: equal arms at right angles
/// pass the rod motion on unchanged, and MR = s/a.
fn rocker(rod_on: Body) -> Spring {
    Spring::Rocker {
        rod_on,
        pr1: [0.0, 200.0, 0.0],
        pr2: [0.0, 50.0, 200.0],
        rkp: [0.0, 10.0, 170.0],
        rka: [50.0, 10.0, 170.0],
        dm1: [0.0, -20.0, 210.0],
        dm2: [0.0, -220.0, 60.0],
    }
}

/// Case 3: the rocker driven from each body; MR = s/a with s = v_PR1 · e.
///
/// * Rod on the lower arm: PR1 is 200 mm from the axis (x through the origin), v_PR1 =
///   (0, 0, 200ω_L) = (0, 0, 2a/3), s = (2a/3)(4/5) = 8a/15: MR = 8/15.
/// * Rod on the upright: v_PR1 = (0, 0, a), s = 4a/5: MR = 4/5.
/// * Rod on the upper arm: PR1 − (0, 0, 200) = (0, 200, −200) from its axis, ω_U = a/300,
///   v_PR1 = ω_U x̂ × (0, 200, −200) = (0, 2a/3, 2a/3), s = (2a/3)(−3 + 4)/5 = 2a/15:
///   MR = 2/15.
#[test]
fn rocker_with_equal_arms_at_right_angles_passes_the_rod_motion_on() {
    let pose = parallelogram();
    assert_close(
        ratio(&pose, &rocker(Body::Lca)),
        8.0 / 15.0,
        "rod on the LCA",
    );
    assert_close(
        ratio(&pose, &rocker(Body::Upright)),
        0.8,
        "rod on the upright",
    );
    assert_close(
        ratio(&pose, &rocker(Body::Uca)),
        2.0 / 15.0,
        "rod on the UCA",
    );
}

/// A rod through the rocker axis (PR2 − RKP along the rod) cannot turn the rocker: no force at
/// the wheel balances the damper, and the system is singular.
#[test]
fn rod_through_the_rocker_axis_is_singular() {
    let spring = Spring::Rocker {
        rod_on: Body::Lca,
        pr1: [0.0, 200.0, 0.0],
        pr2: [0.0, 50.0, 200.0],
        rkp: [0.0, -100.0, 400.0],
        rka: [50.0, -100.0, 400.0],
        dm1: [0.0, -130.0, 440.0],
        dm2: [0.0, -330.0, 290.0],
    };
    assert!(wheel_force_per_damper_force(&parallelogram(), &spring).is_err());
}

/// Every point of the pose and the spring mapped by `f`.
fn map(pose: &Pose, spring: &Spring, f: impl Fn(V3) -> V3) -> (Pose, Spring) {
    let p = Pose {
        lca1: f(pose.lca1),
        lca2: f(pose.lca2),
        lca3: f(pose.lca3),
        uca1: f(pose.uca1),
        uca2: f(pose.uca2),
        uca3: f(pose.uca3),
        tr1: f(pose.tr1),
        tr2: f(pose.tr2),
        wcn: f(pose.wcn),
    };
    let s = match *spring {
        Spring::Rocker {
            rod_on,
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            dm2,
        } => Spring::Rocker {
            rod_on,
            pr1: f(pr1),
            pr2: f(pr2),
            rkp: f(rkp),
            rka: f(rka),
            dm1: f(dm1),
            dm2: f(dm2),
        },
        Spring::Direct {
            damper_on,
            dm1,
            dm2,
        } => Spring::Direct {
            damper_on,
            dm1: f(dm1),
            dm2: f(dm2),
        },
    };
    (p, s)
}

/// The rotation by `angle` about the unit `axis` (Rodrigues).
fn rotation(axis: V3, angle: f64) -> impl Fn(V3) -> V3 {
    let k = unit(axis);
    let (s, c) = angle.sin_cos();
    move |v: V3| {
        let kxv = cross(k, v);
        let kv = dot(k, v) * (1.0 - c);
        [
            v[0] * c + kxv[0] * s + k[0] * kv,
            v[1] * c + kxv[1] * s + k[1] * kv,
            v[2] * c + kxv[2] * s + k[2] * kv,
        ]
    }
}

/// Case 4: frame independence. A rigid motion of every point leaves the motion ratio alone,
/// provided the wheel-centre force turns with the frame: a rotation about z (any translation)
/// keeps "vertical" vertical, so the hand-worked ratios of cases 2 and 3 must come out
/// unchanged from `wheel_force_per_damper_force`; under a general rotation the force is taken
/// along the rotated z with `wheel_force_along_per_damper_force`.
#[test]
fn ratio_is_frame_independent() {
    let cases: [(Pose, Spring, f64); 3] = [
        (
            leaning_kingpin(),
            Spring::Direct {
                damper_on: Body::Lca,
                dm1: [0.0, 150.0, 0.0],
                dm2: [0.0, 240.0, 120.0],
            },
            5.0 / 13.0,
        ),
        (parallelogram(), rocker(Body::Lca), 8.0 / 15.0),
        (parallelogram(), rocker(Body::Uca), 2.0 / 15.0),
    ];
    let shift = [-2143.6, 620.5, 220.07];
    for (pose, spring, want) in cases {
        for angle in [0.3, 2.0, -2.9] {
            let yaw = rotation([0.0, 0.0, 1.0], angle);
            let (p, s) = map(&pose, &spring, |v| {
                let r = yaw(v);
                [r[0] + shift[0], r[1] + shift[1], r[2] + shift[2]]
            });
            assert_close(ratio(&p, &s), want, "yaw and shift");

            let turn = rotation([1.0, -2.0, 0.5], angle);
            let (p, s) = map(&pose, &spring, |v| {
                let r = turn(v);
                [r[0] + shift[0], r[1] + shift[1], r[2] + shift[2]]
            });
            let up = turn([0.0, 0.0, 1.0]);
            let got = wheel_force_along_per_damper_force(&p, &s, up).expect("solves");
            assert_close(got, want, "general rotation and shift");
            // The vertical of the new frame is not the corner's vertical any more: the plain
            // ratio differs (the check can tell the two apart).
            assert!(
                (ratio(&p, &s) - want).abs() > 1e-6,
                "the z force is not invariant"
            );
        }
    }
}

/// The VulpesR rear left corner's hardpoints (examples/vulpes-r, converted from SAE to the
/// corner frame: (x, −y, −z)), a general corner with no symmetry.
fn vulpes() -> Pose {
    Pose {
        lca1: [-2038.67, 411.71, 132.32],
        lca2: [-2241.15, 408.20, 126.21],
        lca3: [-2135.0, 600.0, 140.0],
        uca1: [-2040.56, 416.25, 275.20],
        uca2: [-2241.48, 417.31, 270.74],
        uca3: [-2153.0, 578.0, 315.0],
        tr1: [-2234.8, 411.45, 194.6],
        tr2: [-2225.0, 582.0, 220.0],
        wcn: [-2143.6, 620.5, 220.07],
    }
}

/// Which moving body a point belongs to, for the velocity analysis.
#[derive(Clone, Copy)]
enum Mover {
    Lca,
    Uca,
    Upright,
    Rocker,
}

impl From<Body> for Mover {
    fn from(b: Body) -> Mover {
        match b {
            Body::Lca => Mover::Lca,
            Body::Uca => Mover::Uca,
            Body::Upright => Mover::Upright,
        }
    }
}

/// MR = −dℓ/dz by an instantaneous velocity analysis (nalgebra's LU, no statics): unknowns the
/// arm rates ω_L, ω_U about their unit axes, the upright's twist (v at WCN, ω) and, with a
/// rocker, its rate ω_r; equations the ball joints' velocities agreeing between arm and
/// upright (3 + 3), the tie rod's and the rod's lengths constant (1 + 1) and the wheel centre
/// rising at 1 mm/s (1). Then MR = −ê · v_DM1 with ê the unit vector from DM2 to DM1.
fn velocity_ratio(pose: &Pose, spring: &Spring) -> f64 {
    const N: usize = 9;
    let a_l = unit(sub(pose.lca2, pose.lca1));
    let a_u = unit(sub(pose.uca2, pose.uca1));
    let rocker_axis = match *spring {
        Spring::Rocker { rkp, rka, .. } => Some((rkp, unit(sub(rka, rkp)))),
        Spring::Direct { .. } => None,
    };
    // The velocity of point p on `body` as a 3 × N map of the unknowns.
    let vel = |body: Mover, p: V3| -> [[f64; N]; 3] {
        let mut m = [[0.0; N]; 3];
        let mut col = |j: usize, c: V3| (0..3).for_each(|i| m[i][j] = c[i]);
        match body {
            Mover::Lca => col(0, cross(a_l, sub(p, pose.lca1))),
            Mover::Uca => col(1, cross(a_u, sub(p, pose.uca1))),
            Mover::Upright => {
                let r = sub(p, pose.wcn);
                for k in 0..3 {
                    let mut e = [0.0; 3];
                    e[k] = 1.0;
                    col(2 + k, e);
                    col(5 + k, cross(e, r));
                }
            }
            Mover::Rocker => {
                let (q, a) = rocker_axis.expect("a rocker");
                col(8, cross(a, sub(p, q)));
            }
        }
        m
    };
    let along = |d: V3, m: [[f64; N]; 3]| -> [f64; N] {
        std::array::from_fn(|j| d[0] * m[0][j] + d[1] * m[1][j] + d[2] * m[2][j])
    };
    let minus = |a: [[f64; N]; 3], b: [[f64; N]; 3]| -> [[f64; N]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] - b[i][j]))
    };
    let mut rows: Vec<[f64; N]> = Vec::new();
    rows.extend(minus(
        vel(Mover::Upright, pose.lca3),
        vel(Mover::Lca, pose.lca3),
    ));
    rows.extend(minus(
        vel(Mover::Upright, pose.uca3),
        vel(Mover::Uca, pose.uca3),
    ));
    rows.push(along(
        sub(pose.tr2, pose.tr1),
        vel(Mover::Upright, pose.tr2),
    ));
    let (dm_body, dm1, dm2) = match *spring {
        Spring::Rocker {
            rod_on,
            pr1,
            pr2,
            dm1,
            dm2,
            ..
        } => {
            rows.push(along(
                sub(pr2, pr1),
                minus(vel(Mover::Rocker, pr2), vel(rod_on.into(), pr1)),
            ));
            (Mover::Rocker, dm1, dm2)
        }
        Spring::Direct {
            damper_on,
            dm1,
            dm2,
        } => (damper_on.into(), dm1, dm2),
    };
    rows.push(along([0.0, 0.0, 1.0], vel(Mover::Upright, pose.wcn)));
    let n = rows.len();
    let a = DMatrix::from_fn(n, n, |i, j| rows[i][j]);
    let mut b = DVector::zeros(n);
    b[n - 1] = 1.0;
    let x = a.lu().solve(&b).expect("the velocity analysis solves");
    let x: [f64; N] = std::array::from_fn(|j| if j < n { x[j] } else { 0.0 });
    let rate = along(unit(sub(dm1, dm2)), vel(dm_body, dm1));
    -rate.iter().zip(&x).map(|(r, v)| r * v).sum::<f64>()
}

/// Springs on the VulpesR corner: direct dampers on each body and a rocker driven from each.
fn vulpes_springs() -> Vec<Spring> {
    let mut springs: Vec<Spring> = [
        (Body::Lca, [-2130.0, 560.0, 150.0], [-2120.0, 500.0, 420.0]),
        (Body::Uca, [-2150.0, 520.0, 300.0], [-2160.0, 300.0, 360.0]),
        (
            Body::Upright,
            [-2150.0, 590.0, 260.0],
            [-2140.0, 450.0, 520.0],
        ),
    ]
    .into_iter()
    .map(|(damper_on, dm1, dm2)| Spring::Direct {
        damper_on,
        dm1,
        dm2,
    })
    .collect();
    for (rod_on, pr1) in [
        (Body::Lca, [-2140.0, 560.0, 150.0]),
        (Body::Uca, [-2145.0, 540.0, 305.0]),
        (Body::Upright, [-2150.0, 585.0, 170.0]),
    ] {
        springs.push(Spring::Rocker {
            rod_on,
            pr1,
            pr2: [-2135.0, 300.0, 420.0],
            rkp: [-2150.0, 280.0, 400.0],
            rka: [-2100.0, 285.0, 390.0],
            dm1: [-2140.0, 250.0, 450.0],
            dm2: [-2135.0, 0.0, 470.0],
        });
    }
    springs
}

/// The principle of virtual work on a general corner: the equilibrium force equals the motion
/// ratio from the velocity analysis, for every mounting.
#[test]
fn ratio_matches_a_velocity_analysis_on_a_real_corner() {
    let pose = vulpes();
    for spring in vulpes_springs() {
        let want = velocity_ratio(&pose, &spring);
        assert!(want.abs() > 0.05, "a case that tells signs apart: {want}");
        let got = ratio(&pose, &spring);
        assert!(
            (got - want).abs() <= 1e-9 * want.abs(),
            "{spring:?}: statics {got:.15}, velocity analysis {want:.15}"
        );
    }
}
