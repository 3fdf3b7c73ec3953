//! Independent references for the CAD tests, sharing no code with `hardpoint-cad`.
//!
//! Frames are defined here by where their axes point in a world basis of (forward, left,
//! up) unit vectors, straight from their definitions (SAE J670, ISO 8855, Lotus, a car on
//! SolidWorks' default planes), and points are converted by projecting onto those axes —
//! not by the signed permutations the crate uses.

#![allow(dead_code)]

pub mod step_parser;

/// World basis: forward, left, up.
const FWD: [f64; 3] = [1.0, 0.0, 0.0];
const LEFT: [f64; 3] = [0.0, 1.0, 0.0];
const UP: [f64; 3] = [0.0, 0.0, 1.0];

fn neg(v: [f64; 3]) -> [f64; 3] {
    [-v[0], -v[1], -v[2]]
}

/// The world directions of a frame's x, y and z axes.
pub fn axes(frame: &str) -> [[f64; 3]; 3] {
    match frame {
        "sae" => [FWD, neg(LEFT), neg(UP)], // x forward, y right, z down
        "iso" => [FWD, LEFT, UP],           // x forward, y left, z up
        "lotus" => [neg(FWD), neg(LEFT), UP], // x rearward, y right, z up
        "solidworks" => [FWD, UP, neg(LEFT)], // x forward, y up, z right
        f => panic!("no frame {f}"),
    }
}

/// `p` (in `from`) expressed in `to`: to world, then projected on `to`'s axes.
pub fn convert(p: [f64; 3], from: &str, to: &str) -> [f64; 3] {
    let a = axes(from);
    let world: Vec<f64> = (0..3)
        .map(|k| (0..3).map(|i| p[i] * a[i][k]).sum())
        .collect();
    let b = axes(to);
    [0, 1, 2].map(|i| (0..3).map(|k| world[k] * b[i][k]).sum())
}

/// Millimetres per unit, from the unit definitions (1 in = 25.4 mm exactly).
pub fn mm_per(unit: &str) -> f64 {
    match unit {
        "mm" => 1.0,
        "m" => 1000.0,
        "in" => 25.4,
        u => panic!("no unit {u}"),
    }
}

pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

pub fn example(name: &str) -> String {
    format!(
        "{}/../../examples/vulpes-r/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}
