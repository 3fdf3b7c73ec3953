//! The check's shortcuts against the straightforward computation, on random designs (the
//! example with its hardpoints moved) and random poses: the linkage placed without its
//! velocities against [`Linkage::solve`], and a check over many poses (which skips the
//! values of parts that did not move since the previous pose) against the worst of checks of
//! one pose each.

use hardpoint_kinematics::{Hardpoint, LinkPoint, Point, Suspension, TravelAt};
use hardpoint_packaging::layout::lp;
use hardpoint_packaging::{Check, Item, Packaging, Report};
use proptest::prelude::*;

fn vulpes() -> Suspension {
    Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    ))
    .unwrap()
}

/// The example with every hardpoint moved by up to ±`mm` in each coordinate.
fn design(mm: f64) -> impl Strategy<Value = Suspension> {
    prop::collection::vec(-mm..mm, 30).prop_map(|d| {
        let mut susp = vulpes();
        for (i, h) in Hardpoint::ALL.into_iter().enumerate() {
            let p = susp.hardpoints[h];
            susp.hardpoints[h] = p + Point::new(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
        }
        susp
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn the_linkage_is_placed_where_its_solve_puts_it(
        susp in design(4.0),
        poses in prop::collection::vec((-35.0..35.0f64, -22.0..22.0f64), 1..6),
    ) {
        let packaging = Packaging::new(&susp);
        prop_assume!(packaging.is_ok());
        let packaging = packaging.unwrap();
        let corner = susp.corner().unwrap();
        let linkage = susp.linkage(&corner).unwrap().unwrap();
        for (travel, steer) in poses {
            let Ok(pose) = corner.solve(travel, steer, TravelAt::Lca3) else { continue };
            let Ok(solved) = linkage.solve(&corner, &pose) else { continue };
            let placed = packaging.place(travel, steer).unwrap();
            let spring = solved.spring.unwrap();
            let rod = spring.rod.unwrap();
            let bar = solved.bar.unwrap();
            for (p, want) in [
                (LinkPoint::Dm1, spring.dm1),
                (LinkPoint::Pr1, rod.pr1),
                (LinkPoint::Pr2, rod.pr2),
                (LinkPoint::Ar1, bar.ar1),
                (LinkPoint::Ar2, bar.ar2),
            ] {
                let d = (placed.at[lp(p)] - want).norm();
                prop_assert!(d < 1e-9, "{p:?} at ({travel}, {steer}): {d} mm from the solve");
            }
        }
    }
}

/// An item's identity across reports: its check and parts (for a keep-out volume or a
/// chassis-side plane, its name only: the part named is the worst one's).
fn identity(item: &Item) -> (Check, Vec<String>) {
    let parts = match item.check {
        Check::KeepOut | Check::ChassisSide => item.parts[..1].to_vec(),
        _ => item.parts.clone(),
    };
    (item.check, parts)
}

/// The worst item of each identity over `reports` (one per pose, in order): the first of the
/// largest value, or of the smallest for a check of a minimum.
fn worst_of(reports: &[Report]) -> Vec<Item> {
    let mut worst: Vec<Item> = vec![];
    for item in reports.iter().flat_map(|r| &r.items) {
        match worst.iter_mut().find(|w| identity(w) == identity(item)) {
            None => worst.push(item.clone()),
            Some(w) => {
                let worse = if item.check.is_minimum() {
                    item.worst < w.worst
                } else {
                    item.worst > w.worst
                };
                if worse {
                    *w = item.clone();
                }
            }
        }
    }
    worst
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_check_over_poses_is_the_worst_of_the_checks_of_each_pose(
        susp in design(4.0),
        travels in prop::collection::vec(-35.0..35.0f64, 1..5),
        racks in prop::collection::vec(-22.0..22.0f64, 1..5),
        at_wheel_centre in any::<bool>(),
    ) {
        let mut susp = susp;
        if at_wheel_centre {
            susp.analysis.travel_at = TravelAt::WheelCentre;
        }
        let packaging = Packaging::new(&susp);
        prop_assume!(packaging.is_ok());
        let packaging = packaging.unwrap();
        // A grid, travel-major as the check's own: the arms and the actuation do not move
        // along a row of racks.
        let poses: Vec<(f64, f64)> = travels
            .iter()
            .flat_map(|&t| racks.iter().map(move |&s| (t, s)))
            .collect();
        let one_each: Result<Vec<Report>, _> =
            poses.iter().map(|&p| packaging.check_poses(&[p])).collect();
        prop_assume!(one_each.is_ok());
        let want = worst_of(&one_each.unwrap());
        let got = packaging.check_poses(&poses).unwrap().items;
        prop_assert_eq!(got.len(), want.len());
        for item in &got {
            let w = want.iter().find(|w| identity(w) == identity(item)).unwrap();
            prop_assert_eq!(item, w);
        }
    }
}
