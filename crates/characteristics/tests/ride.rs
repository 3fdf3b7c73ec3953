//! The ride characteristics (`Analyser::ride`) of the VulpesR example's pushrod, rocker and
//! anti-roll bar, checked against:
//! * hand numbers from the motion ratio and the file's rates (`wheel_rate`, `ride_rate`,
//!   `ride_frequency`, `wheel_hop_frequency`, `damper_stroke_used`), written out here rather
//!   than taken from the code under test;
//! * the bar's energy U(z) = ½ k Δ(z)², whose central second difference in roll gives
//!   `arb_wheel_rate`, and the symmetry of the twist (0 in bump, odd in roll);
//! * copies of the example in the other frames and as the right-hand corner, which must give
//!   the same values bit for bit;
//! * a pose so far in bump that the rocker cannot close: a `PoseError::Linkage` naming PR2,
//!   and finite values at every travel before it.

use hardpoint_characteristics::{Analyser, Ride, RideCharacteristic};
use hardpoint_kinematics::{Frame, LinkPoint, Mode, Point, PoseError, Side, Suspension, TravelAt};
use std::f64::consts::PI;

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

// The example file's rates and masses (examples/vulpes-r/suspension.toml).
const SPRING_RATE: f64 = 35.0; // [actuation] spring_rate, N/mm
const TYRE_RATE: f64 = 100.0; // [wheel] vertical_rate, N/mm
const SPRUNG_MASS: f64 = 65.0; // [vehicle] sprung_mass, kg
const UNSPRUNG_MASS: f64 = 11.0; // [vehicle] unsprung_mass, kg
const BAR_RATE: f64 = 3.0; // [anti_roll_bar] rate, Nm/deg
const DAMPER_LENGTH: (f64, f64) = (155.0, 222.0); // [actuation] damper_length, mm

fn vulpes() -> Suspension {
    Suspension::load(EXAMPLE).expect("the example loads")
}

fn analyser() -> Analyser {
    Analyser::new(&vulpes()).expect("the example assembles")
}

/// The ride characteristics at `travel`, `steer`.
fn ride(a: &Analyser, travel: f64, steer: f64, mode: Mode, at: TravelAt) -> Ride {
    let p = a
        .position(travel, steer, mode, at)
        .unwrap_or_else(|e| panic!("travel {travel}, steer {steer}: {e}"));
    a.ride(&p)
        .expect("the example has a ride model")
        .unwrap_or_else(|e| panic!("travel {travel}, steer {steer}: {e}"))
        .ride
}

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: got {got:.15}, want {want:.15}"
    );
}

/// At the reference, from the motion ratio MR and the file's numbers:
/// * wheel rate w = k_s MR² (35 N/mm spring);
/// * ride rate = w k_t / (w + k_t), the wheel rate in series with the 100 N/mm tyre;
/// * ride frequency = √(ride rate × 1000 / 65 kg) / 2π, wheel hop √((w + k_t) 1000 / 11) / 2π
///   (N/mm × 1000 = N/m);
/// * damper stroke used = (222 − 190) / (222 − 155) = 32/67: the damper is 190 mm long at the
///   reference (DM1 and DM2 differ by 190 mm in y only).
///
/// With MR ≈ 0.92952: w ≈ 35 × 0.86400 = 30.240 N/mm, ride rate ≈ 3024.0 / 130.24 = 23.219
/// N/mm, ride frequency ≈ √357.21 / 2π = 3.008 Hz, wheel hop ≈ √11840 / 2π = 17.318 Hz.
#[test]
fn rates_and_frequencies_by_hand_at_the_reference() {
    let r = ride(&analyser(), 0.0, 0.0, Mode::Roll, TravelAt::WheelCentre);
    let mr = r.motion_ratio.unwrap();
    let w = SPRING_RATE * mr * mr;
    let ride_rate = w * TYRE_RATE / (w + TYRE_RATE);
    let f_ride = (ride_rate * 1000.0 / SPRUNG_MASS).sqrt() / (2.0 * PI);
    let f_hop = ((w + TYRE_RATE) * 1000.0 / UNSPRUNG_MASS).sqrt() / (2.0 * PI);
    close(r.wheel_rate.unwrap(), w, 1e-14, "wheel rate");
    close(r.ride_rate.unwrap(), ride_rate, 1e-14, "ride rate");
    close(r.ride_frequency.unwrap(), f_ride, 1e-14, "ride frequency");
    close(
        r.wheel_hop_frequency.unwrap(),
        f_hop,
        1e-14,
        "wheel-hop frequency",
    );
    close(r.damper_length.unwrap(), 190.0, 1e-14, "damper length");
    let (compressed, extended) = DAMPER_LENGTH;
    close(
        r.damper_stroke_used.unwrap(),
        (extended - 190.0) / (extended - compressed),
        1e-14,
        "stroke used",
    );
    // The rounded hand numbers of the doc comment.
    for (got, want, what) in [
        (mr, 0.92952, "motion ratio"),
        (w, 30.240, "wheel rate"),
        (ride_rate, 23.219, "ride rate"),
        (f_ride, 3.008, "ride frequency"),
        (f_hop, 17.318, "wheel hop"),
    ] {
        close(got, want, 1e-4, what);
    }
    assert_eq!(r.rocker_angle, Some(0.0), "the rocker has not turned");
    assert_eq!(r.arb_twist, Some(0.0), "the bar is not twisted");
}

/// `wheel_rate = spring_rate × MR²` at every travel and steer, not only at the reference.
#[test]
fn wheel_rate_is_spring_rate_times_motion_ratio_squared() {
    let a = analyser();
    for t in [-30.0, -10.0, 5.0, 25.0] {
        for steer in [-10.0, 0.0, 10.0] {
            for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
                let r = ride(&a, t, steer, Mode::Roll, at);
                let mr = r.motion_ratio.unwrap();
                close(
                    r.wheel_rate.unwrap(),
                    SPRING_RATE * mr * mr,
                    1e-14,
                    "wheel rate",
                );
            }
        }
    }
}

/// The bar's energy in roll: with this wheel at wheel-centre travel z and the opposite one at
/// −z, the bar is twisted by Δ(z) (`arb_twist`, in rad here) and stores U(z) = ½ k Δ(z)²,
/// k = 3 Nm/deg = 3 × 1000 × 180/π N·mm/rad. Split between the two wheels, each sees the rate
/// ½ d²U/dz², here by the central second difference (U(h) − 2 U(0) + U(−h)) / h² with
/// U(0) = 0 (O(h²) truncation: about 1e-6 relative at h = 0.1 mm).
#[test]
fn bar_wheel_rate_is_half_the_second_derivative_of_its_energy() {
    let a = analyser();
    let k = BAR_RATE * 1000.0 * 180.0 / PI;
    let energy = |z: f64| {
        let twist = ride(&a, z, 0.0, Mode::Roll, TravelAt::WheelCentre)
            .arb_twist
            .unwrap()
            .to_radians();
        0.5 * k * twist * twist
    };
    assert_eq!(energy(0.0), 0.0);
    let h = 0.1;
    let want = 0.5 * (energy(h) - 2.0 * energy(0.0) + energy(-h)) / (h * h);
    let got = ride(&a, 0.0, 0.0, Mode::Roll, TravelAt::WheelCentre)
        .arb_wheel_rate
        .unwrap();
    println!("arb_wheel_rate {got:.9} N/mm, ½ U'' by differences {want:.9} N/mm");
    assert!(want > 1.0, "the bar is doing something: {want}");
    close(got, want, 1e-4, "arb wheel rate");
}

/// In bump both wheels are in the same pose: the levers turn alike and the bar does not
/// twist. In roll the twist at −z is minus the twist at z (the two wheels swap).
#[test]
fn bar_twist_is_zero_in_bump_and_odd_in_roll() {
    let a = analyser();
    for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
        for t in [-30.0, -17.5, -3.0, 0.0, 0.5, 12.0, 30.0] {
            let bump = ride(&a, t, 0.0, Mode::Bump, at).arb_twist.unwrap();
            assert_eq!(bump, 0.0, "bump at {t} ({at}): twist {bump}");
            let up = ride(&a, t, 0.0, Mode::Roll, at).arb_twist.unwrap();
            let down = ride(&a, -t, 0.0, Mode::Roll, at).arb_twist.unwrap();
            assert_eq!(up, -down, "roll at ±{t} ({at})");
            if t != 0.0 {
                assert!(up.abs() > 0.1, "roll twists the bar at {t}: {up}");
            }
        }
    }
}

/// Every coordinate of `p` (SAE, left corner) in `frame`, on `side`: the mirror image is
/// SAE y → −y; SAE to ISO is (x, −y, −z), SAE to Lotus (−x, y, −z).
fn convert(p: &Point, frame: Frame, side: Side) -> Point {
    let y = if side == Side::Right { -p.y } else { p.y };
    match frame {
        Frame::Sae => Point::new(p.x, y, p.z),
        Frame::Iso => Point::new(p.x, -y, -p.z),
        Frame::Lotus => Point::new(-p.x, y, -p.z),
    }
}

fn bits(r: &Ride) -> Vec<(RideCharacteristic, Option<u64>)> {
    r.iter().map(|(c, v)| (c, v.map(f64::to_bits))).collect()
}

/// The example written in every frame and as the right-hand corner (points mapped exactly,
/// the file written by `to_toml_string` and read back) gives the same ride values bit for
/// bit: the frame map only flips signs. The right-hand corner at rack −s is the mirror image
/// of the left-hand one at s.
#[test]
fn frames_and_mirror_image_give_identical_ride_values() {
    let sae = vulpes();
    let a = Analyser::new(&sae).unwrap();
    let mut copies = vec![];
    for frame in [Frame::Sae, Frame::Iso, Frame::Lotus] {
        for side in [Side::Left, Side::Right] {
            let f = |p: &Point| convert(p, frame, side);
            let copy = Suspension {
                frame,
                hardpoints: sae.hardpoints.map(f),
                actuation: sae.actuation.map(|x| x.map(f)),
                anti_roll_bar: sae.anti_roll_bar.map(|x| x.map(f)),
                ..sae.clone()
            };
            let text = copy.to_toml_string();
            let read = Suspension::from_toml_str(&text, "copy.toml")
                .unwrap_or_else(|e| panic!("{frame} {side}: {e}\n{text}"));
            assert_eq!(read, copy, "{frame} {side}: the file reads back");
            assert_eq!(read.side().unwrap(), side);
            copies.push((frame, side, Analyser::new(&read).unwrap()));
        }
    }
    let mut compared = 0;
    for mode in [Mode::Roll, Mode::Bump] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            for t in [-30.0, -11.0, 0.0, 4.5, 30.0] {
                for steer in [-12.0, 0.0, 7.0] {
                    let want = ride(&a, t, steer, mode, at);
                    for (frame, side, c) in &copies {
                        let s = if *side == Side::Right { -steer } else { steer };
                        let got = ride(c, t, s, mode, at);
                        assert_eq!(
                            bits(&got),
                            bits(&want),
                            "{frame} {side} at {t}, steer {steer}, {mode}, {at}"
                        );
                        compared += 1;
                    }
                }
            }
        }
    }
    assert_eq!(compared, 2 * 2 * 5 * 3 * 6);
}

/// Far in bump the rod pushes the rocker past its toggle point: the ride is refused with a
/// `PoseError::Linkage` naming PR2 (the rod's end on the rocker) at that travel, while every
/// value at every travel before it is finite (no NaN on the way, also just short of the
/// toggle point, approached by bisection).
#[test]
fn rocker_that_cannot_close_is_an_error_naming_the_point() {
    let a = analyser();
    let attempt = |t: f64| -> Result<Ride, PoseError> {
        let p = a
            .position(t, 0.0, Mode::Bump, TravelAt::WheelCentre)
            .unwrap_or_else(|e| panic!("the corner itself solves at {t}: {e}"));
        a.ride(&p).unwrap().map(|r| r.ride)
    };
    let finite = |r: &Ride, t: f64| {
        for (c, v) in r.iter() {
            let v = v.unwrap_or_else(|| panic!("{c} given at {t}"));
            assert!(v.is_finite(), "{c} = {v} at travel {t}");
        }
    };
    let mut t = 0.0;
    let failed_at = loop {
        match attempt(t) {
            Ok(r) => finite(&r, t),
            Err(_) => break t,
        }
        t += 0.5;
        assert!(t < 150.0, "the rocker closes everywhere up to 150 mm");
    };
    assert!(failed_at > 30.0, "the example works over its ±30 mm");
    // Bisect towards the toggle point.
    let (mut ok, mut bad) = (failed_at - 0.5, failed_at);
    for _ in 0..40 {
        let mid = 0.5 * (ok + bad);
        match attempt(mid) {
            Ok(r) => {
                finite(&r, mid);
                ok = mid;
            }
            Err(_) => bad = mid,
        }
    }
    for t in [bad, failed_at, failed_at + 1.0] {
        match attempt(t) {
            Err(e @ PoseError::Linkage { point, travel, .. }) => {
                assert_eq!(point, LinkPoint::Pr2, "{e}");
                assert_eq!(travel, t);
                let msg = e.to_string();
                assert!(msg.contains("PR2") && msg.contains("toggle"), "{msg}");
            }
            other => panic!("at {t}: {other:?}"),
        }
    }
    println!(
        "the rocker closes up to {ok:.9} mm of bump, not at {bad:.9} mm: {}",
        attempt(bad).unwrap_err()
    );
}
