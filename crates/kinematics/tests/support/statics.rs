//! An independent static-equilibrium model of a double-wishbone corner's actuation, used as
//! the reference the library's motion ratio is tested against.
//!
//! It shares nothing with `hardpoint_kinematics` (not the solver, not the actuation code, not
//! nalgebra): plain `[f64; 3]` arithmetic and its own Gaussian elimination.
//!
//! # Model: the statics of a linkage
//!
//! One solved pose of the corner is given, every point in one Cartesian frame. The chassis is
//! fixed. The bodies and members are:
//!
//! * **Two-force members** (pin-ended, the force along the member): the tie rod TR1–TR2, the
//!   push/pullrod PR1–PR2 and the spring-damper DM1–DM2. The tie rod and the rod carry an
//!   unknown *tension* (positive pulling their ends together); the spring-damper carries a
//!   known unit *compression* (1 N pushing its ends apart).
//! * **Rigid bodies on revolute joints to the chassis**: the lower arm (axis LCA1–LCA2), the
//!   upper arm (axis UCA1–UCA2) and the rocker (axis RKP–RKA). The pivot reactions do no work,
//!   so each contributes one equation: the moment of the other forces on it about its axis
//!   vanishes.
//! * **Spherical joints** LCA3 and UCA3 between the arms and the upright: three unknown force
//!   components each, acting on the upright and, reversed, on the arm (action–reaction).
//! * **The upright**, a free rigid body: six equations (the resultant force and the resultant
//!   moment vanish).
//!
//! The unknowns are the wheel-centre force (its component along the requested direction,
//! applied to the upright at WCN), the forces at LCA3 and UCA3 (3 each), the tie-rod tension
//! and, with a rocker, the rod tension: 9 unknowns against 6 + 1 + 1 + 1 = 9 equations with a
//! rocker; 8 against 8 with a direct-acting damper (the damper acts on the body it is mounted
//! on). The equilibrium matrix is the transpose of the linkage's velocity-constraint matrix, so
//! it is singular exactly where the linkage does not have one degree of freedom that moves the
//! wheel centre along the force (a toggle, a lock, a degenerate member).
//!
//! # Motion ratio by the principle of virtual work
//!
//! In equilibrium the virtual work of the active forces vanishes for every virtual motion the
//! joints allow (the pivot reactions and the internal forces of rigid bodies and members do
//! none). The active forces are the wheel-centre force `F` and the damper's unit compression,
//! whose virtual work is `+δℓ` (it pushes its ends apart, and `δℓ` is the change in the damper
//! length ℓ). So `F δz + δℓ = 0`, and
//!
//! ```text
//! F = −dℓ/dz = MR,
//! ```
//!
//! the motion ratio: positive when the damper shortens as the wheel centre moves up.
//!
//! Internally the origin is moved to the centroid of the points and the coordinates are
//! divided by their spread, so the moment equations have the size of the force equations and
//! the elimination's pivot test means the same for any corner.
#![allow(dead_code)]

/// Smallest pivot, relative to the largest entry of the equilibrium matrix, before the system
/// is reported singular.
pub const PIVOT_TOL: f64 = 1e-11;
/// Shortest member, axis or arm (relative to the spread of the points) before it is reported
/// degenerate.
pub const LENGTH_TOL: f64 = 1e-9;

type V3 = [f64; 3];

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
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
fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// A body of the corner a rod or a damper can be mounted on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Body {
    /// The lower control arm (turns about LCA1–LCA2).
    Lca,
    /// The upper control arm (turns about UCA1–UCA2).
    Uca,
    /// The upright (carries LCA3, UCA3, TR2 and WCN).
    Upright,
}

/// Every point of the corner at one pose, in one Cartesian frame (the corner frame: x forward,
/// y outboard, z up, mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Lower arm: pivot axis LCA1–LCA2 (chassis), ball joint LCA3 (upright).
    pub lca1: [f64; 3],
    pub lca2: [f64; 3],
    pub lca3: [f64; 3],
    /// Upper arm: pivot axis UCA1–UCA2 (chassis), ball joint UCA3 (upright).
    pub uca1: [f64; 3],
    pub uca2: [f64; 3],
    pub uca3: [f64; 3],
    /// Tie rod: TR1 on the chassis (the rack, fixed here), TR2 on the upright.
    pub tr1: [f64; 3],
    pub tr2: [f64; 3],
    /// Wheel centre (on the upright).
    pub wcn: [f64; 3],
}

/// The spring-damper and how it is driven, at the same pose and in the same frame as the
/// [`Pose`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spring {
    /// Push/pullrod: rod from PR1 (on body `rod_on`) to PR2 (on the rocker); rocker turns about
    /// the chassis axis through RKP and RKA; damper from DM1 (on the rocker) to DM2 (chassis).
    Rocker {
        rod_on: Body,
        pr1: [f64; 3],
        pr2: [f64; 3],
        rkp: [f64; 3],
        rka: [f64; 3],
        dm1: [f64; 3],
        dm2: [f64; 3],
    },
    /// Direct-acting damper from DM1 (on body `damper_on`) to DM2 (chassis).
    Direct {
        damper_on: Body,
        dm1: [f64; 3],
        dm2: [f64; 3],
    },
}

/// The vertical (z) force at the wheel centre WCN, applied to the upright, that holds the
/// linkage in static equilibrium against a unit COMPRESSIVE force in the spring-damper (the
/// damper pushing its two ends apart with 1 N). By the principle of virtual work this is the
/// motion ratio `MR = −d(damper length)/d(wheel-centre height)`: positive when the damper
/// shortens as the wheel moves up. `Err` on a singular system or a degenerate member.
pub fn wheel_force_per_damper_force(pose: &Pose, spring: &Spring) -> Result<f64, String> {
    wheel_force_along_per_damper_force(pose, spring, [0.0, 0.0, 1.0])
}

/// As [`wheel_force_per_damper_force`], with the wheel-centre force along `direction` (any
/// nonzero length; the force is reported as its component along the unit direction): equal to
/// `−dℓ/ds`, with `s` the wheel centre's displacement along that direction.
pub fn wheel_force_along_per_damper_force(
    pose: &Pose,
    spring: &Spring,
    direction: [f64; 3],
) -> Result<f64, String> {
    let mut points = vec![
        pose.lca1, pose.lca2, pose.lca3, pose.uca1, pose.uca2, pose.uca3, pose.tr1, pose.tr2,
        pose.wcn,
    ];
    match *spring {
        Spring::Rocker {
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            dm2,
            ..
        } => points.extend([pr1, pr2, rkp, rka, dm1, dm2]),
        Spring::Direct { dm1, dm2, .. } => points.extend([dm1, dm2]),
    }
    if !points
        .iter()
        .chain([&direction])
        .flatten()
        .all(|v| v.is_finite())
    {
        return Err("a point or the direction is not finite".into());
    }
    let centroid = scale(
        points.iter().fold([0.0; 3], |s, &p| add(s, p)),
        1.0 / points.len() as f64,
    );
    let spread = points
        .iter()
        .map(|&p| norm(sub(p, centroid)))
        .fold(0.0f64, f64::max);
    if spread <= 0.0 {
        return Err("all points coincide".into());
    }
    // Shifted, scaled coordinates: forces stay in N, moments come out in N × spread.
    let at = |p: V3| scale(sub(p, centroid), 1.0 / spread);
    let unit = |from: V3, to: V3, what: &str| -> Result<V3, String> {
        let d = sub(at(to), at(from));
        let n = norm(d);
        if n <= LENGTH_TOL {
            return Err(format!("{what} has no length"));
        }
        Ok(scale(d, 1.0 / n))
    };
    let dir_n = norm(direction);
    if dir_n == 0.0 {
        return Err("the wheel-force direction is zero".into());
    }
    let dir = scale(direction, 1.0 / dir_n);

    let lca_axis = unit(pose.lca1, pose.lca2, "the lower-arm axis LCA1–LCA2")?;
    let uca_axis = unit(pose.uca1, pose.uca2, "the upper-arm axis UCA1–UCA2")?;
    let tie_rod = unit(pose.tr2, pose.tr1, "the tie rod TR1–TR2")?;

    let rocker = matches!(spring, Spring::Rocker { .. });
    let n = if rocker { 9 } else { 8 };
    let mut sys = System {
        a: vec![vec![0.0; n]; n],
        b: vec![0.0; n],
        lca: (at(pose.lca1), lca_axis),
        uca: (at(pose.uca1), uca_axis),
        rocker: None,
    };

    // Unknown 0: the wheel-centre force along `dir`, on the upright at WCN.
    sys.force(On::Upright, at(pose.wcn), dir, Some(0));
    // Unknowns 1–3 and 4–6: the forces of the arms on the upright at the ball joints, and their
    // reactions on the arms.
    for k in 0..3 {
        let mut e = [0.0; 3];
        e[k] = 1.0;
        sys.force(On::Upright, at(pose.lca3), e, Some(1 + k));
        sys.force(On::Lca, at(pose.lca3), scale(e, -1.0), Some(1 + k));
        sys.force(On::Upright, at(pose.uca3), e, Some(4 + k));
        sys.force(On::Uca, at(pose.uca3), scale(e, -1.0), Some(4 + k));
    }
    // Unknown 7: the tie-rod tension, pulling TR2 towards TR1 (the chassis end takes the rest).
    sys.force(On::Upright, at(pose.tr2), tie_rod, Some(7));

    match *spring {
        Spring::Rocker {
            rod_on,
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            dm2,
        } => {
            let axis = unit(rkp, rka, "the rocker axis RKP–RKA")?;
            sys.rocker = Some((at(rkp), axis));
            // Unknown 8: the rod tension, pulling PR1 towards PR2 and PR2 towards PR1.
            let rod = unit(pr1, pr2, "the rod PR1–PR2")?;
            sys.force(On::from(rod_on), at(pr1), rod, Some(8));
            sys.force(On::Rocker, at(pr2), scale(rod, -1.0), Some(8));
            // The unit compression, pushing DM1 away from DM2.
            let push = unit(dm2, dm1, "the damper DM1–DM2")?;
            sys.force(On::Rocker, at(dm1), push, None);
        }
        Spring::Direct {
            damper_on,
            dm1,
            dm2,
        } => {
            let push = unit(dm2, dm1, "the damper DM1–DM2")?;
            sys.force(On::from(damper_on), at(dm1), push, None);
        }
    }
    let x = solve_dense(sys.a, sys.b)
        .ok_or_else(|| "the equilibrium system is singular".to_string())?;
    Ok(x[0])
}

/// The body a force acts on, for the equations it enters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum On {
    Lca,
    Uca,
    Upright,
    Rocker,
}

impl From<Body> for On {
    fn from(b: Body) -> On {
        match b {
            Body::Lca => On::Lca,
            Body::Uca => On::Uca,
            Body::Upright => On::Upright,
        }
    }
}

/// Row of each equation.
const UPRIGHT_FORCE: usize = 0;
const UPRIGHT_MOMENT: usize = 3;
const LCA_MOMENT: usize = 6;
const UCA_MOMENT: usize = 7;
const ROCKER_MOMENT: usize = 8;

/// The equilibrium equations `a x = b` being assembled, and the pivot axes (a point and a unit
/// direction) of the bodies on revolute joints.
struct System {
    a: Vec<Vec<f64>>,
    b: Vec<f64>,
    lca: (V3, V3),
    uca: (V3, V3),
    rocker: Option<(V3, V3)>,
}

impl System {
    /// Adds a force `f` acting on `body` at `p`: with `Some(j)`, `f` per unit of unknown `j`;
    /// with `None`, a known force (moved to the right-hand side).
    fn force(&mut self, body: On, p: V3, f: V3, unknown: Option<usize>) {
        let mut put = |row: usize, v: f64| match unknown {
            Some(j) => self.a[row][j] += v,
            None => self.b[row] -= v,
        };
        let about_axis = |(q, axis): (V3, V3)| dot(cross(sub(p, q), f), axis);
        match body {
            On::Upright => {
                let m = cross(p, f);
                for k in 0..3 {
                    put(UPRIGHT_FORCE + k, f[k]);
                    put(UPRIGHT_MOMENT + k, m[k]);
                }
            }
            On::Lca => put(LCA_MOMENT, about_axis(self.lca)),
            On::Uca => put(UCA_MOMENT, about_axis(self.uca)),
            On::Rocker => {
                let r = self.rocker.expect("a rocker force needs the rocker axis");
                put(ROCKER_MOMENT, about_axis(r));
            }
        }
    }
}

/// Solves `a x = b` for a small dense system by Gaussian elimination with partial pivoting.
/// `None` if a pivot falls below [`PIVOT_TOL`] times the largest entry or the result is not
/// finite. (The equilibrium matrix's entries are unit force components and moments in the
/// scaled coordinates, all of order one, so the test is not fooled by a row of round-off.)
pub fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    assert!(a.len() == n && a.iter().all(|r| r.len() == n));
    let big = a
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    if big.is_nan() || big <= 0.0 {
        return None;
    }
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() <= big * PIVOT_TOL {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let pivot_row = a[col].clone();
        let pivot_b = b[col];
        for row in col + 1..n {
            let f = a[row][col] / pivot_row[col];
            if f != 0.0 {
                for (v, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                    *v -= f * p;
                }
                b[row] -= f * pivot_b;
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let s = (row + 1..n).fold(b[row], |s, k| s - a[row][k] * x[k]);
        x[row] = s / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
