//! The STL tubes read back by the tests' own binary STL reader: closed solids (every edge
//! once each way), outward normals, and the enclosed volume of the prisms worked from the
//! file's points and the documented tube sizes.

mod support;

use hardpoint_cad::export::{ExportOptions, PoseKind, geometry};
use hardpoint_cad::{CadFrame, Unit, stl};
use hardpoint_kinematics::Suspension;
use std::collections::HashMap;
use std::f64::consts::PI;
use support::{dist, example};

fn read(bytes: &[u8]) -> Vec<[[f32; 3]; 4]> {
    assert!(
        !bytes.starts_with(b"solid"),
        "a binary STL must not start like an ASCII one"
    );
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n);
    (0..n)
        .map(|t| {
            let rec = &bytes[84 + 50 * t..];
            let f = |k: usize| f32::from_le_bytes(rec[4 * k..4 * k + 4].try_into().unwrap());
            [0, 1, 2, 3].map(|v| [f(3 * v), f(3 * v + 1), f(3 * v + 2)])
        })
        .collect()
}

/// Volume of a regular `n`-gon prism inscribed in a cylinder of radius r, length l.
fn prism_volume(n: f64, r: f64, l: f64) -> f64 {
    n / 2.0 * r * r * (2.0 * PI / n).sin() * l
}

#[test]
fn the_tubes_and_tyre_are_closed_outward_and_of_the_right_volume() {
    let s = Suspension::load(example("suspension.toml")).unwrap();
    let opts = ExportOptions {
        frame: CadFrame::Sae,
        unit: Unit::Mm,
        steer: 20.0,
    };
    let sets = geometry(&s, &[PoseKind::Ride], &opts).unwrap();
    let tris = read(&stl::binary(
        &stl::solids(&s, &sets, 1.0).unwrap(),
        "VulpesR rear",
    ));

    let mut edges: HashMap<([u32; 3], [u32; 3]), i32> = HashMap::new();
    let key = |p: [f32; 3]| p.map(f32::to_bits);
    let mut volume = 0.0;
    for [n, a, b, c] in &tris {
        for (p, q) in [(a, b), (b, c), (c, a)] {
            *edges.entry((key(*p), key(*q))).or_default() += 1;
        }
        let v = |p: &[f32; 3]| p.map(f64::from);
        let (a, b, c) = (v(a), v(b), v(c));
        let cross = [
            (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
            (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
            (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]),
        ];
        let dot: f64 = (0..3).map(|k| cross[k] * f64::from(n[k])).sum();
        assert!(dot > 0.0, "the stored normal agrees with the corner order");
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]))
            / 6.0;
    }
    for ((p, q), n) in &edges {
        assert_eq!(*n, 1, "edge {p:?}-{q:?} used {n} times one way");
        assert_eq!(
            edges.get(&(*q, *p)),
            Some(&1),
            "edge {p:?}-{q:?} has no twin: not closed"
        );
    }

    // Tubes (README: 15.875 mm wishbone legs, 12.7 mm links) and the 210 × 180 mm tyre.
    let p = |n: &str| {
        let h = match n {
            "PR1" | "PR2" | "AR1" | "AR2" => None,
            _ => Some(s.hardpoints[n.parse::<hardpoint_kinematics::Hardpoint>().unwrap()]),
        };
        let q = h.unwrap_or_else(|| sets[0].points.iter().find(|q| q.name == n).unwrap().at);
        [q.x, q.y, q.z]
    };
    let mut want = 0.0;
    for (a, b, d) in [
        ("LCA1", "LCA3", 15.875),
        ("LCA2", "LCA3", 15.875),
        ("UCA1", "UCA3", 15.875),
        ("UCA2", "UCA3", 15.875),
        ("TR1", "TR2", 12.7),
        ("PR1", "PR2", 12.7),
        ("AR1", "AR2", 12.7),
    ] {
        want += prism_volume(24.0, d / 2.0, dist(p(a), p(b)));
    }
    want += prism_volume(48.0, 210.0, 180.0);
    assert!(
        (volume - want).abs() < 1e-5 * want,
        "volume {volume} vs {want} mm³"
    );
    assert_eq!(tris.len(), 7 * 4 * 24 + 4 * 48);
}
