//! Static equilibrium of the corner and its actuation under a load at the contact patch.
//!
//! The model (all in the corner frame, forces in N, lengths in mm):
//! * the **upright** is a rigid body (six equations) loaded by the case's force and moment,
//!   by the ball joints LCA3 and UCA3 (three unknown components each), the tie rod, and the
//!   rod or a direct-acting damper when they are mounted on it;
//! * each **arm** turns about its pivot axis: only the moment about that axis must vanish
//!   (the pivots' reactions do no work about it); it carries its ball joint and whatever is
//!   mounted on it (the rod, a direct-acting damper, the bar's drop link);
//! * the **rocker** likewise about its axis (rod, damper, drop link); the chassis's reaction
//!   at its pivot ([`PivotReaction`]) is what balances the links' forces on it;
//! * the tie rod, the rod, the spring-damper and the drop link are **two-force members**
//!   (pin-ended): one unknown axial force each, positive in tension;
//! * the **spring-damper** carries whatever balances the rest (its force is an unknown);
//! * the **anti-roll bar** carries the torque of its twist at the case's pose (zero at the
//!   reference; the case is one corner, and a bar twists only when the two sides differ), so its
//!   drop link's force is known before the solve.
//!
//! That is 9 unknowns and 9 equations with a rocker, 8 and 8 with a direct-acting damper (one
//! dense LU solve). Without an actuation the corner alone cannot carry a vertical load (it is
//! a mechanism): that is an error, as is any layout whose equations are singular.
//!
//! Longitudinal forces act where their torque is reacted (Milliken, ch. 17): braking at the
//! contact patch when the brakes are on the upright and at the wheel centre when they are
//! inboard; drive force likewise with hub motors / driveshafts. The case's force is applied at
//! the contact patch, its longitudinal component moved to the wheel centre where the file says
//! the torque goes inboard.
//!
//! A wishbone whose arm carries nothing but its ball joint is two two-force legs (rod ends or
//! bearings at the pivots): the ball joint's load splits along them, exactly, and each
//! pivot's reaction lies along its leg. On an arm that also carries a mount (the rod, a
//! damper, a drop link) the legs bend as well: the pivot reactions then follow from the arm's
//! equilibrium with their split along the pivot axis, statically indeterminate, taken as the
//! split closest to a truss (least squares of the reactions' components across their legs:
//! the legs carry what they can axially and bend only for the rest, and an arm loaded at its
//! ball joint alone gets the truss forces exactly), and a leg's reported axial force is its
//! pivot reaction's component along it.
//!
//! The bending moment of such a leg ([`MemberForce::bending`]) is that of a beam from its
//! pivot to the ball joint: at a section, the moment about it of the forces on the pivot side
//! — the pivot's reaction (a pinned pivot carries no moment) and each mount attached to the
//! leg before the section (at its point; a mount belongs to the leg nearest it and attaches at
//! its foot on the leg) — less its component along the leg (torsion). It is linear between
//! mounts, so its largest value is at a mount's foot or at the ball joint, where it is
//! reported.

use crate::arm::{ArmPose, MAX_MOUNTS};
use crate::case::LoadCase;
use hardpoint_kinematics::{
    Body, Corner, Hardpoint, LinkOn, Linkage, LinkagePose, Point, Pose, Vehicle,
};
use nalgebra::{SMatrix, SVector};

/// The equations: 9 × 9 (with a direct-acting damper the rod's unknown is pinned to 0).
type Matrix = SMatrix<f64, 9, 9>;
type Vector = SVector<f64, 9>;
use std::fmt;

/// A member of the corner, as the output names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Member {
    /// Lower wishbone, front leg LCA1–LCA3.
    LcaFront,
    /// Lower wishbone, rear leg LCA2–LCA3.
    LcaRear,
    /// Upper wishbone, front leg UCA1–UCA3.
    UcaFront,
    /// Upper wishbone, rear leg UCA2–UCA3.
    UcaRear,
    /// Tie rod TR1–TR2.
    TieRod,
    /// Push- or pullrod PR1–PR2.
    Rod,
    /// Spring-damper DM1–DM2.
    Damper,
    /// Anti-roll bar drop link AR1–AR2.
    DropLink,
}

impl Member {
    /// Every member, in output order.
    pub const ALL: [Member; 8] = [
        Member::LcaFront,
        Member::LcaRear,
        Member::UcaFront,
        Member::UcaRear,
        Member::TieRod,
        Member::Rod,
        Member::Damper,
        Member::DropLink,
    ];

    /// The key in JSON and tables.
    pub const fn key(self) -> &'static str {
        match self {
            Member::LcaFront => "LCA_front",
            Member::LcaRear => "LCA_rear",
            Member::UcaFront => "UCA_front",
            Member::UcaRear => "UCA_rear",
            Member::TieRod => "tie_rod",
            Member::Rod => "rod",
            Member::Damper => "damper",
            Member::DropLink => "drop_link",
        }
    }
}

impl fmt::Display for Member {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// One member's axial force and its end points in the pose (corner frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MemberForce {
    /// Which member.
    pub member: Member,
    /// Axial force (N), positive in tension.
    pub axial: f64,
    /// One end (the chassis or inboard end).
    pub a: Point,
    /// The other end.
    pub b: Point,
    /// The leg is on an arm that carries a mount (rod, damper or drop link): it also bends, and
    /// `axial` is the pivot reaction's component along it.
    pub bends: bool,
    /// The largest bending moment along a leg that bends (N·m, magnitude; see the module
    /// docs); `None` for a member that only carries its axial force.
    pub bending: Option<f64>,
}

/// The reaction of the chassis on a body that turns about a fixed axis (the rocker): the
/// force at the pivot and the moment its bearings carry, which together balance the links'
/// forces on the body. The moment has no component along the axis (the body turns freely
/// about it); its split between two bearings depends on where they sit along the axis and is
/// not modelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PivotReaction {
    /// Where the reaction is taken: the pivot point (RKP, corner frame).
    pub at: Point,
    /// The force of the chassis on the body (N, corner frame).
    pub force: Point,
    /// The moment of the chassis on the body about [`PivotReaction::at`] (N·mm, corner
    /// frame), perpendicular to the axis.
    pub moment: Point,
}

/// The forces of one load case, in the corner frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Forces {
    /// Every member present, in [`Member::ALL`] order.
    pub members: Vec<MemberForce>,
    /// Force of the lower arm on the upright at LCA3 (N).
    pub lca3: Point,
    /// Force of the upper arm on the upright at UCA3 (N).
    pub uca3: Point,
    /// Reactions of the chassis on the lower arm at LCA1 and LCA2 (N).
    pub lca_pivots: [Point; 2],
    /// Reactions of the chassis on the upper arm at UCA1 and UCA2 (N).
    pub uca_pivots: [Point; 2],
    /// Torque of the anti-roll bar on this side's lever (N·mm), right-handed about the bar's
    /// axis ARP → ARA in the corner frame; 0 without a bar. The drop link's force balances it
    /// about that axis.
    pub bar_torque: f64,
    /// The chassis's reaction on the rocker at its pivot, if the corner has one.
    pub rocker: Option<PivotReaction>,
    /// The contact patch, where the case's force acts on the upright (its longitudinal part
    /// acts at the wheel centre instead when its torque goes inboard: see the module docs).
    pub point: Point,
}

impl Forces {
    /// The force of one member, if the corner has it.
    pub fn get(&self, m: Member) -> Option<&MemberForce> {
        self.members.iter().find(|f| f.member == m)
    }
}

/// Why a case has no static solution.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StaticsError {
    /// The corner has no spring: it is a mechanism and cannot carry a vertical load.
    #[error(
        "the corner has no [actuation]: without a spring it is a mechanism and carries no vertical load"
    )]
    NoSpring,
    /// The equations are singular: the members named cannot carry the load together.
    #[error("the linkage cannot carry the load: the equilibrium is singular ({members})")]
    Singular {
        /// The members and joints that take part in the singular direction.
        members: String,
    },
}

/// Unknown indices: LCA3 force (3), UCA3 force (3), tie rod, damper, rod.
const F_L: usize = 0;
const F_U: usize = 3;
const T_TIE: usize = 6;
const T_DAMPER: usize = 7;
const T_ROD: usize = 8;

fn unit(v: Point) -> Point {
    v / v.norm()
}

/// Solves the equilibrium of each of `cases` at `pose` (with the linkage's parts at `parts`,
/// the bar's twist `bar_twist` in rad and torsional rate `bar_rate` in N·mm/rad): one
/// factorisation for all of them (the cases' own travel and steer are not read).
#[allow(clippy::too_many_arguments)]
pub fn solve(
    corner: &Corner,
    vehicle: &Vehicle,
    linkage: Option<&Linkage>,
    pose: &Pose,
    parts: Option<&LinkagePose>,
    bar_twist: f64,
    bar_rate: f64,
    cases: &[&LoadCase],
) -> Result<Vec<Forces>, StaticsError> {
    solve_each(
        corner,
        vehicle,
        linkage,
        pose,
        parts,
        (bar_twist, bar_rate),
        cases,
        |f| f,
    )
}

/// [`solve`], each case's forces handed to `each` as they are found (`bar`: the twist and the
/// rate), its results in the order of `cases`: no list of [`Forces`] in between.
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_each<T>(
    corner: &Corner,
    vehicle: &Vehicle,
    linkage: Option<&Linkage>,
    pose: &Pose,
    parts: Option<&LinkagePose>,
    (bar_twist, bar_rate): (f64, f64),
    cases: &[&LoadCase],
    mut each: impl FnMut(Forces) -> T,
) -> Result<Vec<T>, StaticsError> {
    use Hardpoint::*;
    let r = corner.reference();
    let (Some(linkage), Some(parts)) = (linkage, parts) else {
        return Err(StaticsError::NoSpring);
    };
    let Some(spring) = &parts.spring else {
        return Err(StaticsError::NoSpring);
    };
    let rocker = spring.rod.as_ref().zip(linkage.rocker_axis());
    let n = if rocker.is_some() { 9 } else { 8 };
    // Equation rows: upright forces 0..3, upright moments 3..6 (about LCA3, scaled by
    // 1/scale), lower arm 6, upper arm 7, rocker 8.
    let scale = (pose.uca3 - pose.lca3).norm();
    let mut a = Matrix::zeros();
    let mut b = Vector::zeros();
    if n == 8 {
        a[(8, T_ROD)] = 1.0;
    }
    let o = pose.lca3;
    // A force of `dir` per unit of unknown `j` (or a known force when `j` is None) acting at
    // `at` on the upright.
    let on_upright = |a: &mut Matrix, b: &mut Vector, j: Option<usize>, dir: Point, at: Point| {
        let m = (at - o).cross(&dir) / scale;
        for k in 0..3 {
            match j {
                Some(j) => {
                    a[(k, j)] += dir[k];
                    a[(3 + k, j)] += m[k];
                }
                None => {
                    b[k] -= dir[k];
                    b[3 + k] -= m[k];
                }
            }
        }
    };
    // A force on an arm or the rocker turning about `pivot`–`axis`: its moment about the axis
    // into row `row`.
    let about = |pivot: &Point, axis: &Point, dir: &Point, at: &Point| {
        axis.dot(&(at - pivot).cross(dir)) / scale
    };

    // Ball joints: the arm's force on the upright, and its reverse on the arm.
    for k in 0..3 {
        let e = Point::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
        on_upright(&mut a, &mut b, Some(F_L + k), e, pose.lca3);
        on_upright(&mut a, &mut b, Some(F_U + k), e, pose.uca3);
    }
    let lca_axis = unit(r[Lca1] - r[Lca2]);
    let uca_axis = unit(r[Uca1] - r[Uca2]);
    for k in 0..3 {
        let e = Point::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
        a[(6, F_L + k)] += about(&r[Lca1], &lca_axis, &-e, &pose.lca3);
        a[(7, F_U + k)] += about(&r[Uca1], &uca_axis, &-e, &pose.uca3);
    }
    // Tie rod (tension pulls TR2 towards TR1).
    on_upright(
        &mut a,
        &mut b,
        Some(T_TIE),
        unit(pose.tr1 - pose.tr2),
        pose.tr2,
    );

    // The body a mount is on: its row and axis, or the upright.
    let arm_row = |body: Body| match body {
        Body::Lca => Some((6, r[Lca1], lca_axis)),
        Body::Uca => Some((7, r[Uca1], uca_axis)),
        Body::Upright => None,
    };
    // A force per unit of unknown `j` (or known) of direction `dir` at `at` on `body`.
    let on_body =
        |a: &mut Matrix, b: &mut Vector, body: Body, j: Option<usize>, dir: Point, at: Point| {
            match arm_row(body) {
                None => on_upright(a, b, j, dir, at),
                Some((row, pivot, axis)) => {
                    let m = about(&pivot, &axis, &dir, &at);
                    match j {
                        Some(j) => a[(row, j)] += m,
                        None => b[row] -= m,
                    }
                }
            }
        };

    // Spring-damper: compression pushes DM1 away from DM2 with force C (unknown T_DAMPER is
    // the tension, −C).
    let d_dir = unit(spring.dm2 - spring.dm1); // tension pulls DM1 towards DM2
    match rocker {
        Some((rod, (pivot, axis))) => {
            let body = linkage.rod_body().unwrap_or(Body::Upright);
            // Rod tension pulls PR1 towards PR2 and PR2 towards PR1.
            on_body(
                &mut a,
                &mut b,
                body,
                Some(T_ROD),
                unit(rod.pr2 - rod.pr1),
                rod.pr1,
            );
            a[(8, T_ROD)] += about(&pivot, &axis, &unit(rod.pr1 - rod.pr2), &rod.pr2);
            a[(8, T_DAMPER)] += about(&pivot, &axis, &d_dir, &spring.dm1);
        }
        None => {
            let body = linkage.damper_body().unwrap_or(Body::Upright);
            on_body(&mut a, &mut b, body, Some(T_DAMPER), d_dir, spring.dm1);
        }
    }

    // The bar: the drop link's force from the bar's torque on the lever (known).
    let mut drop = None;
    let mut bar_torque = 0.0;
    if let (Some(bar), Some((pivot, axis))) = (&parts.bar, linkage.bar_axis()) {
        // The bar resists the twist: torque −k·Δ on this lever about its axis. The link's
        // tension t pulls AR2 towards AR1: moment t·axis·((AR2 − pivot) × û) balances it.
        bar_torque = -bar_rate * bar_twist;
        let u = unit(bar.ar1 - bar.ar2);
        let arm = axis.dot(&(bar.ar2 - pivot).cross(&u));
        let tension = if arm.abs() > 0.0 {
            -bar_torque / arm
        } else {
            0.0
        };
        let tension = if tension.is_finite() { tension } else { 0.0 };
        drop = Some(tension);
        // On its body at AR1: pulls AR1 towards AR2.
        let f = unit(bar.ar2 - bar.ar1) * tension;
        match linkage.bar_link_on() {
            Some(LinkOn::Rocker) => {
                if let Some((pivot, axis)) = linkage.rocker_axis()
                    && n == 9
                {
                    b[8] -= about(&pivot, &axis, &f, &bar.ar1);
                }
            }
            Some(LinkOn::Lca) => {
                on_body(&mut a, &mut b, Body::Lca, None, f, bar.ar1);
            }
            Some(LinkOn::Uca) => {
                on_body(&mut a, &mut b, Body::Uca, None, f, bar.ar1);
            }
            None => {}
        }
    }

    // A known force `f` at `at` on the upright, into the right-hand side.
    let known_on_upright = |b: &mut Vector, f: Point, at: Point| {
        let m = (at - o).cross(&f) / scale;
        for k in 0..3 {
            b[k] -= f[k];
            b[3 + k] -= m[k];
        }
    };
    // Each arm's mounts: the point, the unit direction of the mount's force on the arm per
    // unit of its tension, and where that tension is in `[rod, damper, drop link]`.
    let mut arm_mounts = [[(Point::zeros(), Point::zeros(), 0); MAX_MOUNTS]; 2];
    let mut counts = [0; 2];
    let mut add_mount = |body: Body, at: Point, dir: Point, source: usize| {
        let k = match body {
            Body::Lca => 0,
            Body::Uca => 1,
            Body::Upright => return,
        };
        arm_mounts[k][counts[k]] = (at, dir, source);
        counts[k] += 1;
    };
    match rocker {
        Some((rod, _)) => {
            let body = linkage.rod_body().unwrap_or(Body::Upright);
            add_mount(body, rod.pr1, unit(rod.pr2 - rod.pr1), 0);
        }
        None => {
            let body = linkage.damper_body().unwrap_or(Body::Upright);
            add_mount(body, spring.dm1, d_dir, 1);
        }
    }
    if let (Some(bar), Some(_)) = (&parts.bar, drop) {
        let dir = unit(bar.ar2 - bar.ar1);
        match linkage.bar_link_on() {
            Some(LinkOn::Lca) => add_mount(Body::Lca, bar.ar1, dir, 2),
            Some(LinkOn::Uca) => add_mount(Body::Uca, bar.ar1, dir, 2),
            _ => {}
        }
    }
    let arm = |k: usize, p1: &Point, p2: &Point, joint: &Point| {
        let points = arm_mounts[k].map(|(at, _, _)| at);
        ArmPose::new(p1, p2, joint, &points[..counts[k]])
    };
    let arms = [
        arm(0, &r[Lca1], &r[Lca2], &pose.lca3),
        arm(1, &r[Uca1], &r[Uca2], &pose.uca3),
    ];

    let lu = factorise(a, n)?;
    let mut out = Vec::with_capacity(cases.len());
    for case in cases {
        let mut b = b;
        // The case's force: longitudinal part at the wheel centre where its torque goes inboard
        // (braking or drive, by its sign).
        let inboard = if case.force.x < 0.0 {
            vehicle.brake_inboard
        } else {
            vehicle.drive_inboard
        };
        let (fx, rest) = (
            Point::new(case.force.x, 0.0, 0.0),
            Point::new(0.0, case.force.y, case.force.z),
        );
        let point = pose.cp;
        known_on_upright(&mut b, rest, pose.cp);
        known_on_upright(&mut b, fx, if inboard { pose.wcn } else { pose.cp });
        for k in 0..3 {
            b[3 + k] -= case.moment[k] / scale;
        }

        if !lu.solve_mut(&mut b) {
            return Err(StaticsError::Singular {
                members: "every member".into(),
            });
        }
        let x = b;
        let f_l = Point::new(x[F_L], x[F_L + 1], x[F_L + 2]);
        let f_u = Point::new(x[F_U], x[F_U + 1], x[F_U + 2]);

        // The arms' statics, with their mounts' forces in this case.
        let values = [x[T_ROD], x[T_DAMPER], drop.unwrap_or(0.0)];
        let [lca, uca] = [(0, -f_l), (1, -f_u)].map(|(k, joint_load)| {
            let mut forces = [Point::zeros(); MAX_MOUNTS];
            for (f, (_, dir, source)) in forces.iter_mut().zip(&arm_mounts[k]) {
                *f = dir * values[*source];
            }
            arms[k].solve(joint_load, &forces[..counts[k]])
        });
        let (lca_pivots, uca_pivots) = (lca.pivots, uca.pivots);

        let mut members = Vec::with_capacity(Member::ALL.len());
        for (m, pivot, joint, axial, bending) in [
            (
                Member::LcaFront,
                r[Lca1],
                pose.lca3,
                lca.axial[0],
                lca.bending.map(|b| b[0]),
            ),
            (
                Member::LcaRear,
                r[Lca2],
                pose.lca3,
                lca.axial[1],
                lca.bending.map(|b| b[1]),
            ),
            (
                Member::UcaFront,
                r[Uca1],
                pose.uca3,
                uca.axial[0],
                uca.bending.map(|b| b[0]),
            ),
            (
                Member::UcaRear,
                r[Uca2],
                pose.uca3,
                uca.axial[1],
                uca.bending.map(|b| b[1]),
            ),
        ] {
            members.push(MemberForce {
                member: m,
                axial,
                a: pivot,
                b: joint,
                bends: bending.is_some(),
                bending,
            });
        }
        let two_force = |m: Member, axial: f64, a: Point, b: Point| MemberForce {
            member: m,
            axial,
            a,
            b,
            bends: false,
            bending: None,
        };
        members.push(two_force(Member::TieRod, x[T_TIE], pose.tr1, pose.tr2));
        if let Some((rod, _)) = rocker {
            members.push(two_force(Member::Rod, x[T_ROD], rod.pr2, rod.pr1));
        }
        members.push(two_force(
            Member::Damper,
            x[T_DAMPER],
            spring.dm2,
            spring.dm1,
        ));
        if let (Some(bar), Some(t)) = (&parts.bar, drop) {
            members.push(two_force(Member::DropLink, t, bar.ar2, bar.ar1));
        }
        // The rocker's loads: the rod at PR2, the damper at DM1, a drop link at AR1; the
        // chassis balances their sum at the pivot.
        let rocker_reaction = rocker.map(|(rod, (pivot, _))| {
            let mut loads = [
                (unit(rod.pr1 - rod.pr2) * x[T_ROD], rod.pr2),
                (d_dir * x[T_DAMPER], spring.dm1),
                (Point::zeros(), pivot),
            ];
            if let (Some(bar), Some(t), Some(LinkOn::Rocker)) =
                (&parts.bar, drop, linkage.bar_link_on())
            {
                loads[2] = (unit(bar.ar2 - bar.ar1) * t, bar.ar1);
            }
            let force: Point = loads.iter().map(|(f, _)| f).sum();
            let moment: Point = loads.iter().map(|(f, at)| (at - pivot).cross(f)).sum();
            PivotReaction {
                at: pivot,
                force: -force,
                moment: -moment,
            }
        });
        out.push(each(Forces {
            members,
            lca3: f_l,
            uca3: f_u,
            lca_pivots,
            uca_pivots,
            bar_torque,
            rocker: rocker_reaction,
            point,
        }));
    }
    Ok(out)
}

/// The LU factorisation of the equations, or an error naming what cannot carry a load (the
/// unknowns of the singular direction, from the SVD) when they are singular.
fn factorise(
    a: Matrix,
    n: usize,
) -> Result<nalgebra::LU<f64, nalgebra::U9, nalgebra::U9>, StaticsError> {
    let max = a.as_slice().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let lu = a.lu();
    let u = lu.u();
    let min_pivot = (0..n)
        .map(|i| u[(i, i)].abs())
        .fold(f64::INFINITY, f64::min);
    if min_pivot > 1e-10 * max && max.is_finite() {
        return Ok(lu);
    }
    let names = [
        "LCA3", "LCA3", "LCA3", "UCA3", "UCA3", "UCA3", "tie_rod", "damper", "rod",
    ];
    let svd = a.svd(false, true);
    let mut members: Vec<&str> = vec![];
    if let Some(vt) = svd.v_t {
        let (k, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |(bk, bv), (k, &v)| if v < bv { (k, v) } else { (bk, bv) },
                );
        for j in 0..n {
            if vt[(k, j)].abs() > 0.2 && !members.contains(&names[j]) {
                members.push(names[j]);
            }
        }
    }
    Err(StaticsError::Singular {
        members: if members.is_empty() {
            "every member".into()
        } else {
            members.join(", ")
        },
    })
}

#[cfg(test)]
mod tests {
    use super::Member;

    /// `Loads` walks a case's members and its strength list together, both in `Member::ALL`
    /// order, comparing members by `Ord`: the two orders must agree.
    #[test]
    fn member_all_is_in_the_order_of_member() {
        assert!(Member::ALL.is_sorted());
    }
}
