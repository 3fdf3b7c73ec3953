//! `Loads::solve_all` shares a pose's solve and factorisation between the cases at that pose:
//! its results must be those of solving each case alone (`Loads::solve`), in the order given,
//! whether all cases share one pose or the poses are interleaved.

use hardpoint_kinematics::Suspension;
use hardpoint_loads::{LoadCase, Loads};

fn example() -> Loads {
    let susp = Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    ))
    .unwrap();
    Loads::new(&susp).unwrap()
}

fn each_alone(loads: &Loads, cases: &[LoadCase]) {
    let all = loads.solve_all(cases).unwrap();
    assert_eq!(all.len(), cases.len());
    for (c, r) in cases.iter().zip(&all) {
        assert_eq!(
            r,
            &loads.solve(c).unwrap(),
            "{} at {}, {}",
            c.name,
            c.travel,
            c.steer
        );
    }
}

#[test]
fn one_pose_and_interleaved_poses_give_each_case_alone() {
    let loads = example();
    let defaults = loads.cases().to_vec();
    each_alone(&loads, &defaults);
    // The defaults at three poses, interleaved: reference, 10 mm bump, 10 mm bump with 5 mm
    // of rack.
    let mut mixed = vec![];
    for (i, c) in defaults.iter().enumerate() {
        for (travel, steer) in [(0.0, 0.0), (10.0, 0.0), (10.0, 5.0)] {
            let mut c = c.clone();
            c.name = format!("{} #{i}", c.name);
            c.travel = travel;
            c.steer = steer;
            mixed.push(c);
        }
    }
    each_alone(&loads, &mixed);
    assert_eq!(loads.solve_all(&[]).unwrap(), vec![]);
}
