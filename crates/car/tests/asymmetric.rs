//! Asymmetric cars: a car file naming `front_left`/`front_right` (and `rear_left`/`rear_right`)
//! corner files. The right files are written here by this test's own mirroring of the
//! example's left files (every point's lateral coordinate negated), so that a car of the left
//! files and their mirror images must give what the symmetric car gives; a right file with its
//! tie rod moved must change that wheel alone, as its own corner solver says; and the keys'
//! errors name the keys.

mod support;

use hardpoint_car::{BalanceKey, Car, CarFile, CarKey, CarMotion, CarPosition};
use hardpoint_characteristics::{Analyser, Characteristic, RideCharacteristic};
use hardpoint_kinematics::{Mode, Pose, Side, Suspension};
use std::path::{Path, PathBuf};
use support::{edit, example_car, example_text};

/// The sections of a corner file that hold points.
const POINT_SECTIONS: [&str; 3] = ["hardpoints", "actuation", "anti_roll_bar"];

/// A corner file's text mirrored to the other side of the car: every point (a three-number
/// array in a point section) with its lateral coordinate negated and its longitudinal one
/// moved by `dx` (mm); `[packaging]`, which the car does not read, left out.
fn mirrored(text: &str, dx: f64) -> String {
    let mut table: toml::Table = toml::from_str(text).unwrap();
    table.remove("packaging");
    let num = |v: &toml::Value| {
        v.as_float()
            .or_else(|| v.as_integer().map(|i| i as f64))
            .unwrap()
    };
    for section in POINT_SECTIONS {
        let Some(toml::Value::Table(t)) = table.get_mut(section) else {
            continue;
        };
        for (_, v) in t.iter_mut() {
            if let toml::Value::Array(a) = v
                && a.len() == 3
                && a.iter().all(|x| x.is_float() || x.is_integer())
            {
                let (x, y, z) = (num(&a[0]), num(&a[1]), num(&a[2]));
                *a = vec![(x + dx).into(), (-y).into(), z.into()];
            }
        }
    }
    toml::to_string(&table).unwrap()
}

/// A folder with the example's car files and more.
struct Folder {
    dir: tempfile::TempDir,
}

impl Folder {
    /// The example's `front.toml` and `suspension.toml` with their mirror images
    /// `front-right.toml` and `rear-right.toml`.
    fn new() -> Folder {
        let dir = tempfile::tempdir().unwrap();
        let f = Folder { dir };
        let (front, rear) = (example_text("front.toml"), example_text("suspension.toml"));
        f.write("front.toml", &front);
        f.write("suspension.toml", &rear);
        f.write("front-right.toml", &mirrored(&front, 0.0));
        f.write("rear-right.toml", &mirrored(&rear, 0.0));
        f
    }

    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }
}

/// The example car file with its axle lines replaced by `front` and `rear`.
fn car_text(front: &str, rear: &str) -> String {
    let car = example_text("car.toml");
    let car = edit(&car, "front = \"front.toml\"", front);
    edit(&car, "rear = \"suspension.toml\"", rear)
}

const ASYMMETRIC_FRONT: &str = "front_left = \"front.toml\"\nfront_right = \"front-right.toml\"";
const ASYMMETRIC_REAR: &str = "rear_left = \"suspension.toml\"\nrear_right = \"rear-right.toml\"";

fn load(path: &Path) -> Car {
    Car::new(CarFile::load(path).unwrap()).unwrap()
}

/// `|a − b|` within 1e-9, relative to the larger magnitude where it exceeds 1.
fn near(what: &str, a: f64, b: f64) {
    let scale = a.abs().max(b.abs()).max(1.0);
    assert!(
        (a - b).abs() <= 1e-9 * scale,
        "{what}: {a} vs {b} (difference {:e})",
        (a - b).abs()
    );
}

fn near_opt(what: &str, a: Option<f64>, b: Option<f64>) {
    match (a, b) {
        (Some(a), Some(b)) => near(what, a, b),
        (None, None) => {}
        _ => panic!("{what}: {a:?} vs {b:?}"),
    }
}

fn near_pose(what: &str, a: &Pose, b: &Pose) {
    for (name, p, q) in [
        ("LCA3", a.lca3, b.lca3),
        ("UCA3", a.uca3, b.uca3),
        ("TR2", a.tr2, b.tr2),
        ("WCN", a.wcn, b.wcn),
        ("CP", a.cp, b.cp),
        ("axis", a.axis, b.axis),
    ] {
        for k in 0..3 {
            near(&format!("{what} {name}[{k}]"), p[k], q[k]);
        }
    }
}

/// The motions compared: each body motion alone and combined, with the steering wheel.
fn motions() -> Vec<CarMotion> {
    let m = |heave, roll, pitch, steering_wheel| CarMotion {
        heave,
        roll,
        pitch,
        steering_wheel,
    };
    vec![
        m(0.0, 0.0, 0.0, 0.0),
        m(15.0, 0.0, 0.0, 0.0),
        m(0.0, 2.0, 0.0, 0.0),
        m(0.0, 0.0, -1.0, 0.0),
        m(0.0, 0.0, 0.0, 90.0),
        m(-10.0, 1.5, 0.5, -60.0),
        m(10.0, -2.0, -0.7, 120.0),
    ]
}

fn near_position(what: &str, a: &CarPosition, b: &CarPosition) {
    for k in CarKey::ALL {
        near_opt(&format!("{what} {k}"), k.get(a), k.get(b));
    }
    for (i, name) in hardpoint_car::WHEELS.iter().enumerate() {
        let (p, q) = (&a.wheels[i], &b.wheels[i]);
        let w = format!("{what} {name}");
        near(&format!("{w} travel"), p.travel, q.travel);
        // `steer` is in each file's convention (the vehicle's rack for the file's side): the
        // mirrored wheel's is the opposite of a right file's; the rack outboard is the same.
        near(&format!("{w} steer"), p.steer.abs(), q.steer.abs());
        near(
            &format!("{w} rack outboard"),
            p.pose.rack_outboard,
            q.pose.rack_outboard,
        );
        near_pose(&w, &p.pose, &q.pose);
        for ((c, u), (_, v)) in p.characteristics.iter().zip(q.characteristics.iter()) {
            near_opt(&format!("{w} {}", c.key()), u, v);
        }
    }
}

#[test]
fn a_car_of_left_files_and_their_mirror_images_is_the_symmetric_car() {
    let folder = Folder::new();
    let symmetric = example_car();
    for (front, rear) in [
        (ASYMMETRIC_FRONT, "rear = \"suspension.toml\""),
        ("front = \"front.toml\"", ASYMMETRIC_REAR),
        (ASYMMETRIC_FRONT, ASYMMETRIC_REAR),
    ] {
        let path = folder.write("car.toml", &car_text(front, rear));
        let car = load(&path);
        assert!(!car.is_symmetric());
        // A right file's wheel is its own corner; a symmetric axle's right wheel the mirror
        // image of the left file.
        let own = |asymmetric: bool| if asymmetric { Side::Right } else { Side::Left };
        assert_eq!(car.front.right().side, own(front == ASYMMETRIC_FRONT));
        assert_eq!(car.rear.right().side, own(rear == ASYMMETRIC_REAR));
        near("wheelbase", car.wheelbase(), symmetric.wheelbase());
        near("front track", car.front.track(), symmetric.front.track());
        near("rear track", car.rear.track(), symmetric.rear.track());
        for m in motions() {
            let (a, b) = (car.position(&m).unwrap(), symmetric.position(&m).unwrap());
            near_position(&format!("{front} / {rear} at {m:?}:"), &a, &b);
        }
        let (r, p) = (car.roll_balance().unwrap(), car.pitch_balance().unwrap());
        let (rs, ps) = (
            symmetric.roll_balance().unwrap(),
            symmetric.pitch_balance().unwrap(),
        );
        for k in BalanceKey::ROLL.into_iter().chain(BalanceKey::PITCH) {
            let (u, v) = (k.get(&r, &p), k.get(&rs, &ps));
            assert!(v.is_some(), "{k}: the example car has it");
            near_opt(&format!("{front} / {rear}: {k}"), u, v);
        }
    }
}

/// The FR file: the mirror image of the front file with its tie rod's inner end 2 mm higher
/// (SAE z is down).
fn moved_tie_rod(front: &str) -> String {
    let line = front
        .lines()
        .find(|l| l.trim_start().starts_with("TR1"))
        .unwrap();
    let moved = edit(line, "-194.6]", "-196.6]");
    mirrored(&edit(front, line, &moved), 0.0)
}

#[test]
fn a_moved_tie_rod_changes_its_wheel_as_its_own_corner_says() {
    let folder = Folder::new();
    let front = example_text("front.toml");
    let moved_text = moved_tie_rod(&front);
    folder.write("front-right.toml", &moved_text);
    let path = folder.write(
        "car.toml",
        &car_text(ASYMMETRIC_FRONT, "rear = \"suspension.toml\""),
    );
    let car = load(&path);
    let symmetric = example_car();
    let moved = Suspension::load(folder.path("front-right.toml")).unwrap();
    let own = Analyser::new(&moved).unwrap();
    let at = moved.analysis.travel_at;
    let toe = Characteristic::Toe;

    // In heave at zero steering wheel: both front patches on the level ground, so the moved
    // wheel's toe is its corner's in bump mode at its travel with the rack centred (its
    // mirror image at the same travel: the same ground).
    for heave in [-20.0, -10.0, 10.0, 20.0] {
        let m = CarMotion {
            heave,
            ..CarMotion::default()
        };
        let (p, s) = (car.position(&m).unwrap(), symmetric.position(&m).unwrap());
        let fr = &p.wheels[1];
        let by_hand = own.position(fr.travel, 0.0, Mode::Bump, at).unwrap();
        let got = fr.characteristics.get(toe).unwrap();
        let want = by_hand.characteristics.get(toe).unwrap();
        assert!(
            (got - want).abs() < 1e-8,
            "heave {heave}: FR toe {got} vs its corner's {want}"
        );
        // Its pose is the corner solver's at that travel.
        near_pose(&format!("heave {heave} FR"), &fr.pose, &by_hand.pose);
        // The other wheels are the symmetric car's; the two front toes now differ.
        for i in [0, 2, 3] {
            let (a, b) = (
                p.wheels[i].characteristics.get(toe).unwrap(),
                s.wheels[i].characteristics.get(toe).unwrap(),
            );
            assert!((a - b).abs() < 1e-8, "heave {heave} wheel {i}: {a} vs {b}");
        }
        let fl = p.wheels[0].characteristics.get(toe).unwrap();
        assert!(
            (got - fl).abs() > 1e-3,
            "heave {heave}: FR toe {got} should differ from FL {fl}"
        );
    }

    // Steered at rest: each front wheel is its own corner's pose at the car's rack (a right
    // corner file takes the rack as it is), so FR's road-wheel angle is that pose's heading
    // from its reference; FL's is the symmetric car's.
    for theta in [-90.0, 45.0, 120.0] {
        let (p, s) = (
            car.steering(theta).unwrap(),
            symmetric.steering(theta).unwrap(),
        );
        let rack = theta / 360.0 * 90.0;
        let pose = own.corner().solve(0.0, rack, at).unwrap();
        near_pose(&format!("θ {theta} FR"), &p.wheels[1].pose, &pose);
        // A right wheel's heading about ISO z: its corner-frame axis (outboard = ISO −y)
        // turned to ISO is (a_x, −a_y); the wheel's front points along (−a_y·…): the angle of
        // the heading is atan2(a_x, a_y).
        let heading = |q: &Pose| q.axis.x.atan2(q.axis.y);
        let reference = own.corner().reference_pose();
        let want = (heading(&pose) - heading(&reference)).to_degrees();
        near(&format!("θ {theta} δ_FR"), p.road_wheel_angle[1], want);
        near(
            &format!("θ {theta} δ_FL"),
            p.road_wheel_angle[0],
            s.road_wheel_angle[0],
        );
        assert!((p.road_wheel_angle[1] - s.road_wheel_angle[1]).abs() > 1e-4);
    }
}

/// The error of loading and building the car `car` in `folder`.
fn car_error(folder: &Folder, car: &str) -> String {
    let path = folder.write("car.toml", car);
    match CarFile::load(&path) {
        Err(e) => e.to_string(),
        Ok(file) => match Car::new(file) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("the car built: {car}"),
        },
    }
}

#[test]
fn mixed_and_missing_side_keys_name_the_keys() {
    let folder = Folder::new();
    let rear = "rear = \"suspension.toml\"";
    // The one key and a side key of one axle.
    let e = car_error(
        &folder,
        &car_text("front = \"front.toml\"\nfront_left = \"front.toml\"", rear),
    );
    assert!(e.contains("`front`") && e.contains("`front_left`"), "{e}");
    assert!(e.contains("car.toml"), "{e}");
    let e = car_error(
        &folder,
        &car_text(
            "front = \"front.toml\"",
            "rear = \"suspension.toml\"\nrear_right = \"rear-right.toml\"",
        ),
    );
    assert!(e.contains("`rear`") && e.contains("`rear_right`"), "{e}");
    // One side alone: the missing one named.
    let e = car_error(&folder, &car_text("front_left = \"front.toml\"", rear));
    assert!(e.contains("front_right") && e.contains("missing"), "{e}");
    let e = car_error(
        &folder,
        &car_text("front = \"front.toml\"", "rear_right = \"rear-right.toml\""),
    );
    assert!(e.contains("rear_left") && e.contains("missing"), "{e}");
    // No front key at all.
    let e = car_error(&folder, &car_text("", rear));
    assert!(e.contains("front") && e.contains("missing"), "{e}");
}

#[test]
fn a_side_key_naming_the_other_sides_corner() {
    let folder = Folder::new();
    // front_right names the left file.
    let e = car_error(
        &folder,
        &car_text(
            "front_left = \"front.toml\"\nfront_right = \"front.toml\"",
            "rear = \"suspension.toml\"",
        ),
    );
    assert!(
        e.contains("front_right") && e.contains("left corner") && e.contains("front.toml"),
        "{e}"
    );
    let e = car_error(
        &folder,
        &car_text(
            "front_left = \"front-right.toml\"\nfront_right = \"front-right.toml\"",
            "rear = \"suspension.toml\"",
        ),
    );
    assert!(
        e.contains("front_left") && e.contains("right corner"),
        "{e}"
    );
}

#[test]
fn the_two_contact_patches_of_an_axle_must_line_up() {
    let folder = Folder::new();
    let front = example_text("front.toml");
    let car = car_text(ASYMMETRIC_FRONT, "rear = \"suspension.toml\"");
    // 0.4 mm forward: within the tolerance, the wheelbase the mean of the two.
    folder.write("front-right.toml", &mirrored(&front, -0.4));
    let c = load(&folder.write("car.toml", &car));
    let symmetric = example_car();
    // The right patch 0.4 mm rearward (SAE x is forward) moves the axle's mean by 0.2 mm.
    let shift = c.front.right().contact_patch.x - c.front.left().contact_patch.x;
    assert!((shift.abs() - 0.4).abs() < 1e-9, "{shift}");
    near(
        "wheelbase",
        c.wheelbase(),
        symmetric.wheelbase() + 0.5 * shift,
    );
    // 1 mm: an error naming both keys and both values.
    folder.write("front-right.toml", &mirrored(&front, -1.0));
    let e = car_error(&folder, &car);
    let (l, r) = (
        symmetric.front.left().contact_patch.x,
        symmetric.front.left().contact_patch.x + shift / 0.4,
    );
    assert!(
        e.contains("front_left")
            && e.contains("front_right")
            && e.contains(&format!("{l:.3}"))
            && e.contains(&format!("{r:.3}")),
        "{e}"
    );
}

#[test]
fn a_car_file_of_side_keys_is_a_car_file_and_names_each_wheels_file() {
    assert!(hardpoint_car::is_car_file(&car_text(
        ASYMMETRIC_FRONT,
        ASYMMETRIC_REAR
    )));
    assert!(hardpoint_car::is_car_file("front_right = \"a.toml\""));
    assert!(!hardpoint_car::is_car_file("frontage = 1\nfront_lefty = 2"));
    let folder = Folder::new();
    let file = CarFile::load(folder.write(
        "car.toml",
        &car_text(ASYMMETRIC_FRONT, "rear = \"suspension.toml\""),
    ))
    .unwrap();
    let right = Suspension::load(folder.path("front-right.toml")).unwrap();
    let rear = Suspension::load(folder.path("suspension.toml")).unwrap();
    assert_eq!(file.wheel_file(1), &right);
    assert_eq!(file.front_right.as_ref(), Some(&right));
    assert_eq!(file.wheel_file(2), &rear);
    assert_eq!(file.wheel_file(3), &rear);
    assert!(file.rear_right.is_none() && !file.is_symmetric());
}

#[test]
fn the_bar_twists_between_each_wheels_own_lever() {
    // FR's drop link meets its bar lever 3 mm lower (SAE z down): in heave its lever turns
    // otherwise than FL's, so the bar twists; the twist is each lever's angle less the other
    // one's, so FL's is FR's negated — which needs FR's lever from FR's own linkage.
    let folder = Folder::new();
    let front = example_text("front.toml");
    let line = front
        .lines()
        .find(|l| l.trim_start().starts_with("AR2"))
        .unwrap();
    let moved = edit(line, "-300.0]", "-297.0]");
    folder.write(
        "front-right.toml",
        &mirrored(&edit(&front, line, &moved), 0.0),
    );
    let car = load(&folder.write(
        "car.toml",
        &car_text(ASYMMETRIC_FRONT, "rear = \"suspension.toml\""),
    ));
    let symmetric = example_car();
    let twist = |car: &Car, p: &CarPosition, i: usize| {
        car.ride(i, &p.wheels[i])
            .unwrap()
            .unwrap()
            .ride
            .get(RideCharacteristic::ArbTwist)
            .unwrap()
    };
    for heave in [-15.0, 15.0] {
        let m = CarMotion {
            heave,
            ..CarMotion::default()
        };
        let (p, s) = (car.position(&m).unwrap(), symmetric.position(&m).unwrap());
        let (fl, fr) = (twist(&car, &p, 0), twist(&car, &p, 1));
        assert!(fl.abs() > 1e-3, "heave {heave}: FL twist {fl}");
        assert!((fl + fr).abs() < 1e-9, "heave {heave}: FL {fl}, FR {fr}");
        // The symmetric car's bar does not twist in heave; its rear still does not.
        assert!(twist(&symmetric, &s, 0).abs() < 1e-9);
        assert!(twist(&car, &p, 2).abs() < 1e-9);
    }
}

/// `Car::rides` shares each wheel's linkage solve with the other wheel of its axle; it must
/// give what `Car::ride` gives wheel by wheel (which solves the other wheel's linkage again
/// from `Position::other`), on the symmetric example and on an axle whose right corner has
/// its own linkage (moved tie rod, so its poses and its lever differ from the left's).
#[test]
fn the_rides_of_a_position_are_each_wheels_ride() {
    let folder = Folder::new();
    folder.write(
        "front-right.toml",
        &moved_tie_rod(&example_text("front.toml")),
    );
    let path = folder.write(
        "car.toml",
        &car_text(ASYMMETRIC_FRONT, "rear = \"suspension.toml\""),
    );
    for car in [example_car(), load(&path)] {
        for m in motions() {
            let p = car.position(&m).unwrap();
            let rides = car.rides(&p.wheels);
            for (i, ride) in rides.iter().enumerate() {
                let one = car.ride(i, &p.wheels[i]);
                assert!(one.is_some(), "{m:?}: wheel {i} has a ride model");
                assert_eq!(ride, &one, "{m:?}: wheel {i}");
            }
        }
    }
}
