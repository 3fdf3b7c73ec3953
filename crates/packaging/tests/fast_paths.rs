//! The check's shortcuts against the straightforward computation, on random designs (the
//! example with its hardpoints moved) and random poses: the linkage placed without its
//! velocities against [`Linkage::solve`].

use hardpoint_kinematics::{Hardpoint, LinkPoint, Point, Suspension, TravelAt};
use hardpoint_packaging::Packaging;
use hardpoint_packaging::layout::lp;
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
