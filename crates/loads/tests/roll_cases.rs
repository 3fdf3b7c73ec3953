//! Load cases at a body roll angle (`roll = …` in a `[[load_case]]`): the roll-mode pose of
//! that angle, whatever the file's mode, with the anti-roll bar twisted by it.

use hardpoint_kinematics::{Mode, Point, Suspension, TravelAt};
use hardpoint_loads::{CaseResult, LoadCase, LoadError, Loads, Member};

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

fn example(mode: &str) -> Suspension {
    let text = std::fs::read_to_string(EXAMPLE).unwrap();
    assert!(text.contains("mode = \"roll\""));
    let text = text.replace("mode = \"roll\"", &format!("mode = \"{mode}\""));
    Suspension::from_toml_str(&text, EXAMPLE).unwrap()
}

fn case(travel: f64, steer: f64, roll: Option<f64>) -> LoadCase {
    LoadCase {
        name: "cornering".into(),
        force: Point::new(-300.0, -1400.0, 1800.0),
        moment: Point::zeros(),
        travel,
        steer,
        roll,
    }
}

/// Every member force and the bar's torque, for comparisons.
fn numbers(r: &CaseResult) -> Vec<f64> {
    let mut out: Vec<f64> = r.forces.members.iter().map(|m| m.axial).collect();
    out.push(r.forces.bar_torque / 100.0);
    out
}

fn assert_same(a: &CaseResult, b: &CaseResult, what: &str) {
    for (x, y) in numbers(a).iter().zip(numbers(b)) {
        assert!((x - y).abs() < 1e-9 * 2000.0, "{what}: {x} vs {y}");
    }
}

#[test]
fn a_roll_case_is_the_roll_mode_case_at_the_travel_of_that_roll() {
    let roll_mode = Loads::new(&example("roll")).unwrap();
    let bump_mode = Loads::new(&example("bump")).unwrap();
    let corner = example("roll").corner().unwrap();
    for (roll, steer) in [(1.5, 0.0), (-2.0, 0.0), (1.0, 8.0)] {
        let at_roll = roll_mode.solve(&case(0.0, steer, Some(roll))).unwrap();
        let travel = corner
            .solve_roll(roll, steer, TravelAt::Lca3)
            .unwrap()
            .travel;
        assert_eq!(at_roll.travel, travel);
        let at_travel = roll_mode.solve(&case(travel, steer, None)).unwrap();
        assert_same(&at_roll, &at_travel, &format!("roll {roll}, steer {steer}"));
        // In a bump-mode file a case at a travel leaves the bar untwisted; a roll case does not.
        let bump_travel = bump_mode.solve(&case(travel, steer, None)).unwrap();
        assert_eq!(bump_travel.forces.bar_torque, 0.0);
        let bump_roll = bump_mode.solve(&case(0.0, steer, Some(roll))).unwrap();
        assert_same(&bump_roll, &at_roll, &format!("bump mode, roll {roll}"));
        assert!(
            at_roll.forces.bar_torque.abs() > 1000.0,
            "the bar is twisted"
        );
    }
}

#[test]
fn the_bar_resists_the_roll() {
    // Rolled towards this wheel (it is in bump), the bar's torque on its lever does negative
    // work on this wheel's upward travel: torque × d(lever angle)/d(travel) < 0.
    let susp = example("roll");
    let loads = Loads::new(&susp).unwrap();
    let corner = susp.corner().unwrap();
    let linkage = susp.linkage(&corner).unwrap().unwrap();
    for roll in [-2.0, -0.5, 0.5, 2.0] {
        let r = loads.solve(&case(0.0, 0.0, Some(roll))).unwrap();
        let pose = corner.solve_roll(roll, 0.0, TravelAt::Lca3).unwrap().pose;
        let lever_rate = linkage
            .solve(&corner, &pose)
            .unwrap()
            .bar
            .unwrap()
            .lever_rate;
        let wheel_force = r.forces.bar_torque * lever_rate;
        assert!(wheel_force * roll < 0.0, "roll {roll}: {wheel_force} N");
        assert!(r.forces.get(Member::DropLink).unwrap().axial != 0.0);
    }
    assert_eq!(susp.analysis.mode, Mode::Roll);
}

#[test]
fn a_case_with_travel_and_roll_is_an_error_naming_it() {
    let text = std::fs::read_to_string(EXAMPLE).unwrap()
        + "\n[[load_case]]\nname = \"a\"\nfz = 1000.0\n\n[[load_case]]\nname = \"b\"\nfz = 1000.0\ntravel = 10.0\nroll = 1.0\n";
    let susp = Suspension::from_toml_str(&text, EXAMPLE).unwrap();
    match Loads::new(&susp) {
        Err(LoadError::Case(e)) => {
            assert_eq!(e.key, "load_case[2].roll");
            assert!(e.message.contains("travel or roll"), "{}", e.message);
        }
        other => panic!("{other:?}"),
    }
    // A roll beyond the stroke names the angle.
    let text = std::fs::read_to_string(EXAMPLE).unwrap()
        + "\n[[load_case]]\nname = \"far\"\nfz = 1000.0\nroll = 35.0\n";
    let loads = Loads::new(&Suspension::from_toml_str(&text, EXAMPLE).unwrap()).unwrap();
    let e = loads.solve(&loads.cases()[0]).unwrap_err().to_string();
    assert!(e.contains("35") || e.contains("cannot be assembled"), "{e}");
}
