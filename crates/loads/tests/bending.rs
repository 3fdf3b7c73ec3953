//! The bending moment of the legs of an arm that carries a mount (`MemberForce::bending`),
//! rebuilt here from the *other* side of each section: at a section of a leg, the moment of
//! the forces on the ball-joint side (the upright's force at the ball joint, the other pivot's
//! reaction, the mount when it attaches beyond the section) about the section must be minus
//! that of the pivot side, which the library reports, because the arm is in equilibrium. The
//! reported value must be the largest along the leg: the leg is sampled densely here.
//!
//! Example: the VulpesR corner, its pushrod on the lower arm (the upper arm carries nothing
//! but its ball joint, so its legs do not bend); every default case and general cases at
//! several travels and steers. Forces on the arm follow from the reported members: a member
//! in tension pulls each end towards the other.

use hardpoint_kinematics::{Point, Suspension};
use hardpoint_loads::{Forces, LoadCase, Loads, Member, MemberForce};

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

fn unit(v: Point) -> Point {
    v / v.norm()
}

fn member(f: &Forces, m: Member) -> &MemberForce {
    f.get(m).unwrap_or_else(|| panic!("{m} is reported"))
}

/// The bending moment (N·m) at `x` on a leg along `e` from the forces `loads` (force, point).
fn moment_about(x: Point, e: Point, loads: &[(Point, Point)]) -> f64 {
    let m: Point = loads.iter().map(|(f, p)| (p - x).cross(f)).sum();
    (m - e * m.dot(&e)).norm() / 1000.0
}

fn cases(loads: &Loads) -> Vec<LoadCase> {
    let mut out = loads.cases().to_vec();
    for (travel, steer) in [(-20.0, 0.0), (15.0, 8.0), (25.0, -10.0)] {
        out.push(LoadCase {
            name: format!("general at {travel}, {steer}"),
            force: Point::new(-1200.0, -1500.0, 2500.0),
            moment: Point::new(3.0e4, -2.0e4, 5.0e4),
            travel,
            steer,
            roll: None,
        });
    }
    out
}

#[test]
fn the_lower_legs_bending_is_the_moment_of_the_joint_side_and_its_largest() {
    let susp = Suspension::load(EXAMPLE).unwrap();
    let loads = Loads::new(&susp).unwrap();
    let mut checked = 0;
    for case in cases(&loads) {
        let f = loads.solve(&case).unwrap().forces;
        let rod = member(&f, Member::Rod);
        // The rod on the arm at its outer end PR1 (`b`).
        let rod_force = (unit(rod.a - rod.b) * rod.axial, rod.b);
        let joint = member(&f, Member::LcaFront).b;
        for (k, m) in [Member::LcaFront, Member::LcaRear].into_iter().enumerate() {
            let leg = member(&f, m);
            let reported = leg.bending.expect("a leg of the arm with the rod bends");
            let (pivot, other) = (f.lca_pivots[k], f.lca_pivots[1 - k]);
            let other_at = member(&f, [Member::LcaRear, Member::LcaFront][k]).a;
            let e = unit(joint - leg.a);
            let length = (joint - leg.a).norm();
            // The rod belongs to the leg nearest it; its foot on that leg.
            let foot_on = |a: Point| {
                let d = joint - a;
                let s = ((rod.b - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
                ((a + d * s - rod.b).norm(), s * d.norm())
            };
            let (here, there) = (foot_on(leg.a), foot_on(other_at));
            let rod_foot = (here.0 <= there.0).then_some(here.1);
            // `just_after`: at a foot, the section just past the mount (it is then on the
            // pivot side: the moment jumps there by the mount's offset from the leg).
            let joint_side = |s: f64, just_after: bool| {
                let mut l = vec![(-f.lca3, joint), (other, other_at)];
                if rod_foot.is_none_or(|foot| foot > s || (foot == s && !just_after)) {
                    l.push(rod_force);
                }
                moment_about(leg.a + e * s, e, &l)
            };
            let pivot_side = |s: f64| {
                let mut l = vec![(pivot, leg.a)];
                if rod_foot.is_some_and(|foot| foot < s) {
                    l.push(rod_force);
                }
                moment_about(leg.a + e * s, e, &l)
            };
            let mut largest: f64 = 0.0;
            for i in 0..=2000 {
                let s = length * i as f64 / 2000.0;
                let (p, j) = (pivot_side(s), joint_side(s, false));
                assert!(
                    (p - j).abs() <= 1e-9 * (1.0 + p.abs()),
                    "{case}: {m} at {s:.1} mm: {p} vs {j}"
                );
                largest = largest.max(j);
            }
            if let Some(foot) = rod_foot {
                largest = largest
                    .max(joint_side(foot, false))
                    .max(joint_side(foot, true));
            }
            assert!(
                (reported - largest).abs() <= 1e-9 * largest.max(1.0),
                "{case}: {m}: reported {reported}, largest {largest}"
            );
            assert!(reported > 0.0, "{case}: {m} bends");
            checked += 1;
        }
        for m in [
            Member::UcaFront,
            Member::UcaRear,
            Member::TieRod,
            Member::Rod,
        ] {
            assert_eq!(member(&f, m).bending, None, "{case}: {m}");
        }
    }
    assert!(checked >= 18, "{checked}");
}
