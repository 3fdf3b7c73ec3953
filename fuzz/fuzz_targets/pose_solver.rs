//! Arbitrary finite hardpoints, wheel radius, travel and steer: `Corner::new`, then `solve`
//! at both travel references and the characteristics of `Analyser`. Every `Ok` value must be
//! finite (an undefined characteristic is `None`); errors are fine; nothing may panic.
//!
//! Coordinates, the wheel radius and the vehicle's lengths are kept within the ranges a
//! suspension file may give (`MIN_LENGTH..=MAX_LENGTH` mm): beyond them products overflow
//! (the first finding: a wheel radius of 5e199 mm gave NaN characteristics), and the file
//! parser now rejects them. Travel and steer are any finite numbers.
#![no_main]

use arbitrary::Arbitrary;
use hardpoint_characteristics::{Analyser, Characteristic, Params, Roll3Position, Roll3Request};
use hardpoint_fuzz::{check_pose, check_position};
use hardpoint_kinematics::suspension::{MAX_LENGTH, MIN_LENGTH};
use hardpoint_kinematics::{
    Axle, Corner, Frame, Hardpoints, Mode, Side, Suspension, TravelAt, Vehicle, Wheel,
};
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

/// VulpesR rear left in the corner frame: most random geometries are far from working ones,
/// so offsets from a real corner reach the solver's deeper paths.
const VULPES: [[f64; 3]; 10] = [
    [-2038.67, 411.71, 132.32],
    [-2241.15, 408.20, 126.21],
    [-2135.0, 600.0, 140.0],
    [-2040.56, 416.25, 275.20],
    [-2241.48, 417.31, 270.74],
    [-2153.0, 578.0, 315.0],
    [-2234.8, 411.45, 194.6],
    [-2225.0, 582.0, 220.0],
    [-2143.6, 620.5, 220.07],
    [-2143.6, 595.5, 219.34],
];

#[derive(Arbitrary, Debug)]
enum Geometry {
    /// Any finite coordinates.
    Raw([[f64; 3]; 10]),
    /// VulpesR plus offsets of `d · 2^(scale − 8)` mm (so up to ±8 m at the coarsest scale).
    Offsets { scale: u8, d: [[i16; 3]; 10] },
    /// VulpesR with any finite values added to a few coordinates.
    Sparse(Vec<(u8, f64)>),
}

#[derive(Arbitrary, Debug)]
struct Input {
    geometry: Geometry,
    right: bool,
    radius: f64,
    travel: f64,
    steer: f64,
    front: bool,
    bump: bool,
    /// Wheelbase, cg height (mm), drive and brake bias (0..1, wrapped).
    vehicle: [f64; 4],
    drive_inboard: bool,
    brake_inboard: bool,
}

/// With `HARDPOINT_FUZZ_FILE_GEOMETRY` set, only corners a suspension file may hold are solved
/// (the parser also rejects geometries whose characteristics are undefined at the reference),
/// to fuzz what users' files can reach.
static FILE_GEOMETRY: OnceLock<bool> = OnceLock::new();

/// Whether a suspension file with these corner-frame hardpoints (a left corner in the ISO
/// frame: x forward, y left = outboard, z up) and wheel radius loads.
fn file_accepts(hp: &Hardpoints, radius: f64) -> bool {
    static VULPES_SUSPENSION: OnceLock<Suspension> = OnceLock::new();
    let vulpes = VULPES_SUSPENSION
        .get_or_init(|| Suspension::from_toml_str(VULPES_FILE, "vulpes.toml").unwrap())
        .clone();
    let s = Suspension {
        frame: Frame::Iso,
        hardpoints: *hp,
        wheel: Wheel {
            radius,
            width: None,
            rim_radius: None,
            vertical_rate: None,
        },
        ..vulpes
    };
    Suspension::from_toml_str(&s.to_toml_string(), "fuzz.toml").is_ok()
}

const VULPES_FILE: &str = include_str!("../../examples/vulpes-r/suspension.toml");

fn finite(x: f64, or: f64) -> f64 {
    if x.is_finite() { x } else { or }
}

fn hardpoints(g: &Geometry) -> Option<Hardpoints> {
    let mut p = VULPES;
    match g {
        Geometry::Raw(raw) => {
            if raw.iter().flatten().any(|c| !(c.abs() <= MAX_LENGTH)) {
                return None;
            }
            p = *raw;
        }
        Geometry::Offsets { scale, d } => {
            let s = 2f64.powi(i32::from(scale % 24) - 8) / 1024.0;
            for (pt, di) in p.iter_mut().zip(d) {
                for (c, &o) in pt.iter_mut().zip(di) {
                    *c += f64::from(o) * s;
                }
            }
        }
        Geometry::Sparse(changes) => {
            for &(i, v) in changes.iter().take(30) {
                if !(v.abs() <= MAX_LENGTH) {
                    return None;
                }
                let i = usize::from(i) % 30;
                p[i / 3][i % 3] += v;
            }
        }
    }
    Some(Hardpoints::from_arrays(p))
}

fuzz_target!(|input: Input| {
    let Some(hp) = hardpoints(&input.geometry) else {
        return;
    };
    if !((MIN_LENGTH..=MAX_LENGTH).contains(&input.radius)
        && input.travel.is_finite()
        && input.steer.is_finite())
    {
        return;
    }
    if hp
        .0
        .iter()
        .any(|p| p.x.abs().max(p.y.abs()).max(p.z.abs()) > MAX_LENGTH)
    {
        return;
    }
    let side = if input.right { Side::Right } else { Side::Left };
    if *FILE_GEOMETRY.get_or_init(|| std::env::var_os("HARDPOINT_FUZZ_FILE_GEOMETRY").is_some())
        && !file_accepts(&hp, input.radius)
    {
        return;
    }
    let Ok(corner) = Corner::new(&hp, side, input.radius) else {
        return;
    };
    check_pose("reference pose", &corner.reference_pose());
    let [wb, cg, db, bb] = input.vehicle;
    let unit = |x: f64| finite(x, 0.5).abs().fract();
    let length = |x: f64, or: f64| finite(x, or).abs().clamp(MIN_LENGTH, MAX_LENGTH);
    let vehicle = Vehicle {
        wheelbase: length(wb, 1530.0),
        cg_height: length(cg, 300.0),
        drive_bias: unit(db),
        drive_inboard: input.drive_inboard,
        brake_bias: unit(bb),
        brake_inboard: input.brake_inboard,
        sprung_mass: None,
        unsprung_mass: None,
    };
    let axle = if input.front { Axle::Front } else { Axle::Rear };
    let mode = if input.bump { Mode::Bump } else { Mode::Roll };
    let analyser = Analyser::from_corner(corner, Params { axle, vehicle });
    let (t, s) = (input.travel, input.steer);
    for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
        if let Ok(p) = corner.solve(t, s, at) {
            check_pose(&format!("solve({t}, {s}, {at})"), &p);
        }
        if let Ok(p) = analyser.position(t, s, mode, at) {
            check_position(&format!("position({t}, {s}, {mode}, {at})"), &p);
        }
        if let Ok(p) = analyser.position(0.0, 0.0, mode, at) {
            check_position(&format!("reference position ({mode}, {at})"), &p);
        }
        let r3 = analyser.roll3(t.abs(), at);
        if let Ok(r3) = &r3 {
            for (i, c) in r3.iter().enumerate() {
                hardpoint_fuzz::check_characteristics(&format!("roll3({}, {at})[{i}]", t.abs()), c);
            }
        }
        // The fast paths give what single positions give: a symmetric roll sweep (values
        // equal, so ±0 alike; errors by their Debug text, equal also for NaN), and
        // roll3_values of every slot (bit for bit).
        let travels = [-t.abs(), 0.0, t.abs()];
        let sweep = analyser.sweep(&travels, 0.0, Mode::Roll, at);
        for (k, &tk) in travels.iter().enumerate() {
            let single = analyser.position(tk, 0.0, Mode::Roll, at);
            let same = match (&sweep[k], &single) {
                (Ok(a), Ok(b)) => a == b,
                (Err(a), Err(b)) => format!("{a:?}") == format!("{b:?}"),
                _ => false,
            };
            assert!(same, "sweep at {tk}, {at}: {:?} vs {single:?}", sweep[k]);
        }
        let slots: Vec<(Roll3Position, Characteristic)> = Roll3Position::ALL
            .into_iter()
            .flat_map(|p| Characteristic::ALL.into_iter().map(move |c| (p, c)))
            .collect();
        let request = Roll3Request::new(slots.iter().copied());
        let mut out = vec![0.0; slots.len()];
        let ctx = analyser.context();
        let values = ctx.roll3_values(analyser.corner(), t.abs(), at, &request, &mut out);
        if let Ok(r3) = &r3 {
            let want: Option<Vec<f64>> =
                slots.iter().map(|&(p, c)| r3[p as usize].get(c)).collect();
            match want {
                // Every value defined: the same values.
                Some(want) => {
                    assert!(
                        values.is_ok(),
                        "roll3_values failed where roll3 did not: {values:?}"
                    );
                    for (k, w) in want.iter().enumerate() {
                        assert_eq!(out[k].to_bits(), w.to_bits(), "roll3_values {:?}", slots[k]);
                    }
                }
                // A value roll3 reports as undefined (e.g. parallel arms) is an error here.
                None => assert!(values.is_err(), "roll3_values gave a value roll3 has not"),
            }
        }
    }
});
