//! Independent reference methods for the guidance tests: they share no code with
//! `hardpoint-guidance` and call the public analysis directly.
#![allow(dead_code)]

use hardpoint_characteristics::{Analyser, Characteristic, RideCharacteristic};
use hardpoint_kinematics::{Hardpoint, Mode, Suspension, TravelAt};

/// Where a characteristic is read: travel (mm, rack centred), mode and travel measure.
#[derive(Clone, Copy, Debug)]
pub struct At {
    pub travel: f64,
    pub mode: Mode,
    pub at: TravelAt,
}

/// The characteristic `c` at `pos` of `susp` with coordinate `axis` of
/// `point` moved by `delta` mm (file frame), by `Analyser::position`.
pub fn characteristic_moved(
    susp: &Suspension,
    point: Hardpoint,
    axis: usize,
    delta: f64,
    c: Characteristic,
    pos: At,
) -> f64 {
    let mut hp = susp.hardpoints;
    hp[point][axis] += delta;
    let moved = susp.with_hardpoints(hp);
    Analyser::new(&moved)
        .expect("the moved corner builds")
        .position(pos.travel, 0.0, pos.mode, pos.at)
        .expect("the moved corner assembles")
        .characteristics
        .get(c)
        .expect("the characteristic is defined")
}

/// A plain central difference `(f(+h) − f(−h)) / 2h` of [`characteristic_moved`].
pub fn central(
    susp: &Suspension,
    point: Hardpoint,
    axis: usize,
    c: Characteristic,
    pos: At,
    h: f64,
) -> f64 {
    let f = |d| characteristic_moved(susp, point, axis, d, c, pos);
    (f(h) - f(-h)) / (2.0 * h)
}

/// Every hardpoint coordinate as `(point, axis)`, point then x, y, z.
pub fn coordinates() -> Vec<(Hardpoint, usize)> {
    Hardpoint::ALL
        .into_iter()
        .flat_map(|p| (0..3).map(move |a| (p, a)))
        .collect()
}

/// [`central`] with step `h` and the estimate of its own truncation error,
/// `|D(2h) − D(h)| / 3` (the `h²` term of the central difference): `(derivative, error)`.
pub fn central_with_error(
    susp: &Suspension,
    point: Hardpoint,
    axis: usize,
    c: Characteristic,
    pos: At,
    h: f64,
) -> (f64, f64) {
    let d = central(susp, point, axis, c, pos, h);
    let d2 = central(susp, point, axis, c, pos, 2.0 * h);
    (d, (d2 - d).abs() / 3.0)
}

/// The ride characteristic `r` at `pos` of `susp` with coordinate `axis` of `point` moved by
/// `delta` mm, by `Analyser::position` and `Analyser::ride`.
pub fn ride_moved(
    susp: &Suspension,
    point: Hardpoint,
    axis: usize,
    delta: f64,
    r: RideCharacteristic,
    pos: At,
) -> f64 {
    let mut hp = susp.hardpoints;
    hp[point][axis] += delta;
    let a = Analyser::new(&susp.with_hardpoints(hp)).expect("the moved corner builds");
    let p = a
        .position(pos.travel, 0.0, pos.mode, pos.at)
        .expect("the moved corner assembles");
    a.ride(&p)
        .expect("the suspension has a linkage")
        .expect("the linkage assembles")
        .ride
        .get(r)
        .expect("the ride characteristic is defined")
}

/// A plain central difference of [`ride_moved`] with step `h` and the estimate of its own
/// truncation error (as [`central_with_error`]).
pub fn central_ride_with_error(
    susp: &Suspension,
    point: Hardpoint,
    axis: usize,
    r: RideCharacteristic,
    pos: At,
    h: f64,
) -> (f64, f64) {
    let f = |d| ride_moved(susp, point, axis, d, r, pos);
    let d = (f(h) - f(-h)) / (2.0 * h);
    let d2 = (f(2.0 * h) - f(-2.0 * h)) / (4.0 * h);
    (d, (d2 - d).abs() / 3.0)
}
