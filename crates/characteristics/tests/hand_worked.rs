//! Corners whose characteristics are worked out on paper, built as suspension files, checked
//! against the library (`Analyser::position`) and against the independent reference
//! (`support/reference.rs`).
//!
//! Points are written here in the corner frame (x forward, y outboard, z up) and put into
//! the file in several frames and on both sides of the vehicle, which must not change any
//! characteristic.

mod support {
    pub mod reference;
}

use hardpoint_characteristics::{Analyser, Characteristics};
use hardpoint_kinematics::{Mode, Pose, Suspension, TravelAt};
use support::reference::{Car, Joints, RefCorner, V3, Values};

/// Agreement with the paper values: `|x − paper| ≤ TOL · max(1, |paper|)`.
const TOL: f64 = 1e-9;

/// The frames and sides each corner is written in.
const WRITINGS: [(&str, bool); 4] = [
    ("iso", true),
    ("sae", true),
    ("sae", false),
    ("lotus", false),
];

/// Corner-frame point `p` in `frame` for a corner on the vehicle's left (`left`) or right.
fn to_file(p: &V3, frame: &str, left: bool) -> V3 {
    // ISO 8855 vehicle coordinates (x forward, y left, z up) first.
    let y_left = if left { p.y } else { -p.y };
    match frame {
        "iso" => V3::new(p.x, y_left, p.z),
        "sae" => V3::new(p.x, -y_left, -p.z),
        "lotus" => V3::new(-p.x, -y_left, p.z),
        _ => unreachable!("a known frame"),
    }
}

const NAMES: [&str; 10] = [
    "LCA1", "LCA2", "LCA3", "UCA1", "UCA2", "UCA3", "TR1", "TR2", "WCN", "SPN",
];

/// The vehicle of every hand-worked corner: a rear axle, driven through driveshafts
/// (drive reacted at the WCN), brakes on the upright (reacted at the CP). The anti factor
/// is wheelbase / CG height · 100 = 510 %, times the bias.
const VEHICLE: &str = "[vehicle]
wheelbase = 1530.0
cg_height = 300.0
drive_bias = 1.0
drive_inboard = true
brake_bias = 0.4
brake_inboard = false
";
const ANTI_FACTOR: f64 = 1530.0 / 300.0 * 100.0;

/// A suspension file with corner-frame points `hp`.
fn toml(hp: &[V3; 10], radius: f64, frame: &str, left: bool) -> String {
    let mut s = format!(
        "name = \"hand-worked\"\nframe = \"{frame}\"\naxle = \"rear\"\n\n[wheel]\nradius = {radius:?}\n\n{VEHICLE}\n[hardpoints]\n"
    );
    for (name, p) in NAMES.iter().zip(hp) {
        let f = to_file(p, frame, left);
        s += &format!("{name} = [{:?}, {:?}, {:?}]\n", f.x, f.y, f.z);
    }
    s
}

fn reference_corner(hp: &[V3; 10], radius: f64, left: bool) -> RefCorner {
    RefCorner {
        hp: *hp,
        radius,
        left,
        car: Car {
            front_axle: false,
            wheelbase: 1530.0,
            cg_height: 300.0,
            drive_bias: 1.0,
            drive_inboard: true,
            brake_bias: 0.4,
            brake_inboard: false,
        },
    }
}

fn joints(p: &Pose) -> Joints {
    Joints {
        lca3: p.lca3,
        uca3: p.uca3,
        tr1: p.tr1,
        tr2: p.tr2,
    }
}

/// The library's and the reference's characteristics of one position of a corner, for
/// every writing of its file.
fn both(
    hp: &[V3; 10],
    radius: f64,
    travel: f64,
    steer: f64,
    mode: Mode,
    at: TravelAt,
) -> Vec<(String, Characteristics, Values)> {
    WRITINGS
        .iter()
        .map(|&(frame, left)| {
            let text = toml(hp, radius, frame, left);
            let susp = Suspension::from_toml_str(&text, "hand-worked.toml")
                .unwrap_or_else(|e| panic!("{e}\n{text}"));
            let a = Analyser::new(&susp).expect("assembles");
            let p = a
                .position(travel, steer, mode, at)
                .unwrap_or_else(|e| panic!("travel {travel} steer {steer} {mode} {at}: {e}"));
            let r = reference_corner(hp, radius, left);
            let values = r.values(
                &r.wheel(&joints(&p.pose)),
                &r.wheel(&joints(&p.other)),
                mode == Mode::Roll,
            );
            let what = format!(
                "{frame} {} travel {travel} steer {steer} {mode} {at}",
                if left { "left" } else { "right" }
            );
            (what, p.characteristics, values)
        })
        .collect()
}

#[track_caller]
fn near(name: &str, lib: f64, reference: f64, paper: f64, what: &str) {
    let tol = TOL * paper.abs().max(1.0);
    assert!(
        (lib - paper).abs() <= tol,
        "{name}: library {lib}, paper {paper} ({what})"
    );
    assert!(
        (reference - paper).abs() <= tol,
        "{name}: reference {reference}, paper {paper} ({what})"
    );
}

#[track_caller]
fn near_opt(name: &str, lib: Option<f64>, reference: Option<f64>, paper: Option<f64>, what: &str) {
    match (lib, reference, paper) {
        (Some(l), Some(r), Some(p)) => near(name, l, r, p, what),
        (None, None, None) => {}
        _ => panic!("{name}: library {lib:?}, reference {reference:?}, paper {paper:?} ({what})"),
    }
}

/// Paper values of the characteristics a case checks (the others are not compared).
#[derive(Default)]
struct Paper {
    camber: Option<f64>,
    camber_body: Option<f64>,
    toe: Option<f64>,
    caster: Option<f64>,
    kingpin: Option<f64>,
    caster_trail: Option<f64>,
    scrub_radius: Option<f64>,
    kingpin_offset: Option<f64>,
    half_track_change: Option<f64>,
    wheelbase_change: Option<f64>,
    wheel_centre_travel: Option<f64>,
    lca3_travel: Option<f64>,
    free_radii: Option<[f64; 3]>,
    wcn_distances: Option<[f64; 3]>,
    /// Optional characteristics: `Some(None)` means "undefined on paper".
    roll_centre: Option<Option<(f64, f64)>>,
    fvsa: Option<Option<(f64, f64)>>,
    svsa: Option<Option<(f64, f64)>>,
    anti: Option<(Option<f64>, Option<f64>)>,
}

fn check(paper: &Paper, cases: &[(String, Characteristics, Values)]) {
    for (what, l, r) in cases {
        let w = what.as_str();
        let scalar = [
            ("camber", paper.camber, l.camber, r.camber),
            (
                "camber_body",
                paper.camber_body,
                l.camber_body,
                r.camber_body,
            ),
            ("toe", paper.toe, l.toe, r.toe),
            ("caster", paper.caster, l.caster, r.caster),
            ("kingpin", paper.kingpin, l.kingpin, r.kingpin),
            (
                "caster_trail",
                paper.caster_trail,
                l.caster_trail,
                r.caster_trail,
            ),
            (
                "scrub_radius",
                paper.scrub_radius,
                l.scrub_radius,
                r.scrub_radius,
            ),
            (
                "kingpin_offset",
                paper.kingpin_offset,
                l.kingpin_offset,
                r.kingpin_offset,
            ),
            (
                "half_track_change",
                paper.half_track_change,
                l.half_track_change,
                r.half_track_change,
            ),
            (
                "wheelbase_change",
                paper.wheelbase_change,
                l.wheelbase_change,
                r.wheelbase_change,
            ),
            (
                "wheel_centre_travel",
                paper.wheel_centre_travel,
                l.wheel_centre_travel,
                r.wheel_centre_travel,
            ),
            (
                "lca3_travel",
                paper.lca3_travel,
                l.lca3_travel,
                r.lca3_travel,
            ),
        ];
        for (name, p, lv, rv) in scalar {
            if let Some(p) = p {
                near(name, lv, rv, p, w);
            }
        }
        if let Some([a, b, c]) = paper.free_radii {
            near(
                "lca3_free_radius",
                l.lca3_free_radius,
                r.lca3_free_radius,
                a,
                w,
            );
            near(
                "uca3_free_radius",
                l.uca3_free_radius,
                r.uca3_free_radius,
                b,
                w,
            );
            near(
                "tr2_free_radius",
                l.tr2_free_radius,
                r.tr2_free_radius,
                c,
                w,
            );
        }
        if let Some([a, b, c]) = paper.wcn_distances {
            near(
                "lca3_wcn_distance",
                l.lca3_wcn_distance,
                r.lca3_wcn_distance,
                a,
                w,
            );
            near(
                "uca3_wcn_distance",
                l.uca3_wcn_distance,
                r.uca3_wcn_distance,
                b,
                w,
            );
            near(
                "tr2_wcn_distance",
                l.tr2_wcn_distance,
                r.tr2_wcn_distance,
                c,
                w,
            );
        }
        let pair =
            |name: [&str; 2], lv: [Option<f64>; 2], rv: [Option<f64>; 2], p: Option<(f64, f64)>| {
                near_opt(name[0], lv[0], rv[0], p.map(|p| p.0), w);
                near_opt(name[1], lv[1], rv[1], p.map(|p| p.1), w);
            };
        if let Some(p) = paper.roll_centre {
            pair(
                ["roll_centre_height", "roll_centre_lateral"],
                [l.roll_centre_height, l.roll_centre_lateral],
                [r.roll_centre_height, r.roll_centre_lateral],
                p,
            );
        }
        if let Some(p) = paper.fvsa {
            pair(
                ["fvsa_length", "fvsa_height"],
                [l.fvsa_length, l.fvsa_height],
                [r.fvsa_length, r.fvsa_height],
                p,
            );
        }
        if let Some(p) = paper.svsa {
            pair(
                ["svsa_length", "svsa_height"],
                [l.svsa_length, l.svsa_height],
                [r.svsa_length, r.svsa_height],
                p,
            );
        }
        if let Some((drive, brake)) = paper.anti {
            near_opt("anti_drive", l.anti_drive, r.anti_drive, drive, w);
            near_opt("anti_brake", l.anti_brake, r.anti_brake, brake, w);
        }
    }
}

fn deg_atan(x: f64) -> f64 {
    x.atan().to_degrees()
}

// ---------------------------------------------------------------------------------------
// 1. Parallelogram.
//
// Both arms have their pivot axes along x (y = 200) and reach L = 300 mm outboard to the
// ball joints, LCA3 (0, 500, 100) and UCA3 (0, 500, 300): equal, parallel and horizontal.
// The upright LCA3–UCA3 is vertical. The tie rod TR1 (−80, 200, 200) – TR2 (−80, 500, 200)
// is a third link of the same length, parallel to the arms. Wheel: WCN (0, 560, 200), spin
// axis along y (SPN (0, 530, 200)), radius 200, so CP = (0, 560, 0).
//
// Every link is a crank of length L about an axis along x at y = 200, so at LCA3 travel dz
// the three ball joints, and with them the whole upright, move by the same vector
// (0, L cos φ − L, L sin φ), sin φ = dz / L: the upright translates without turning.
// Hence, in the body frame: the spin axis stays (0, 1, 0) (camber_body 0, no bump steer:
// toe 0), the wheel centre rises by dz (wheel-centre travel = LCA3 travel = dz) and the CP
// moves to (0, Y, dz) with Y = 560 − δ, δ = L − √(L² − dz²): inboard, so the half-track
// change (positive outboard) is −δ in bump and in droop. Wheelbase change 0.
//
// Bump mode (ground = body horizontal): camber 0, caster 0, kingpin 0, trail 0; the kingpin
// axis, translated with the upright to y = 500 − δ, meets the ground 60 mm inboard of the
// CP: scrub = kingpin offset = 60.
//
// Roll mode: the opposite wheel, mirrored, is at −dz: CP_o = (0, −Y, −dz). The ground normal
// is x × (CP − CP_o) ∝ (0, −dz, Y): the ground is rolled by ρ = atan(dz / Y), with
// z_g = (0, −dz, Y)/h, y_g = z_g × x = (0, Y, dz)/h, h = √(Y² + dz²). Then
// camber = −asin(a·z_g) = asin(dz/h) = ρ, kingpin = atan2(−k·y_g, k·z_g) = −ρ with
// k = (0, 0, 200), toe = caster = trail = 0. The kingpin axis (y = 500 − δ = Y − 60) meets
// the ground at G = CP + 60 (0, −1, −dz/Y), so scrub = −(G − CP)·y_g = 60 h / Y; the same
// construction at the wheel centre's height gives the kingpin offset 60 h / Y.
//
// Instant centres: the arm planes are parallel in both views, so the front-view and
// side-view instant centres are at infinity (FVSA and SVSA undefined). In the side view
// both arm planes are horizontal lines, so the anti-feature lines are horizontal: 0 %.
// Front view, bump mode, dz ≠ 0: the CP–IC lines run along the arms, (cos φ, sin φ) from
// (Y, dz) and (−cos φ, sin φ) from (−Y, dz); they meet on the centreline at
// dz − Y tan φ, so the roll centre is −Y tan φ above the (horizontal) ground line, and
// tends to the ground as dz → 0. At dz = 0 both lines are the ground line itself: the roll
// centre is on the ground but not a single point, and it is undefined. Roll mode: both
// lines have the direction (cos φ, sin φ) (the opposite arm at −φ, mirrored), so they are
// parallel and the roll centre is undefined at every travel.
//
// Free radii: LCA3 and UCA3 are 100 mm below and above the spin axis and 60 mm inboard of
// the wheel plane, TR2 80 mm behind it: 100, 100, 80 and −60, −60, −60.

const L: f64 = 300.0;

fn parallelogram() -> [V3; 10] {
    [
        V3::new(100.0, 200.0, 100.0),
        V3::new(-100.0, 200.0, 100.0),
        V3::new(0.0, 500.0, 100.0),
        V3::new(100.0, 200.0, 300.0),
        V3::new(-100.0, 200.0, 300.0),
        V3::new(0.0, 500.0, 300.0),
        V3::new(-80.0, 200.0, 200.0),
        V3::new(-80.0, 500.0, 200.0),
        V3::new(0.0, 560.0, 200.0),
        V3::new(0.0, 530.0, 200.0),
    ]
}

#[test]
fn parallelogram_through_travel() {
    let hp = parallelogram();
    for dz in [-30.0, -12.5, -1.0, 0.0, 1.0, 7.0, 30.0] {
        let delta = L - (L * L - dz * dz).sqrt();
        let y = 560.0 - delta;
        let h = (y * y + dz * dz).sqrt();
        let tan_phi = dz / (L * L - dz * dz).sqrt();
        let rho = deg_atan(dz / y);
        let common = Paper {
            camber_body: Some(0.0),
            toe: Some(0.0),
            caster: Some(0.0),
            caster_trail: Some(0.0),
            half_track_change: Some(-delta),
            wheelbase_change: Some(0.0),
            wheel_centre_travel: Some(dz),
            lca3_travel: Some(dz),
            free_radii: Some([100.0, 100.0, 80.0]),
            wcn_distances: Some([-60.0, -60.0, -60.0]),
            fvsa: Some(None),
            svsa: Some(None),
            anti: Some((Some(0.0), Some(0.0))),
            ..Paper::default()
        };
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            let bump = Paper {
                camber: Some(0.0),
                kingpin: Some(0.0),
                scrub_radius: Some(60.0),
                kingpin_offset: Some(60.0),
                roll_centre: Some((dz != 0.0).then_some((-y * tan_phi, 0.0))),
                ..common
            };
            check(&bump, &both(&hp, 200.0, dz, 0.0, Mode::Bump, at));
            let roll = Paper {
                camber: Some(rho),
                kingpin: Some(-rho),
                scrub_radius: Some(60.0 * h / y),
                kingpin_offset: Some(60.0 * h / y),
                roll_centre: Some(None),
                ..common
            };
            check(&roll, &both(&hp, 200.0, dz, 0.0, Mode::Roll, at));
        }
    }
}

// Steering the parallelogram at travel 0. The kingpin axis is vertical through (0, 500), so
// the upright turns about it by ψ (counter-clockwise seen from above, x towards y): TR2 goes
// to (−80 cos ψ, 500 − 80 sin ψ, 200) and the spin axis to (−sin ψ, cos ψ, 0), toe
// atan2(a_x, a_y) = −ψ. The tie rod keeps its length 300 with TR1 at (−80, 200 − s, 200):
// (80 − 80 cos ψ)² + (300 + s − 80 sin ψ)² = 300², so ψ = 5° takes
// s = √(300² − (80 − 80 cos ψ)²) − 300 + 80 sin ψ, TR1 moved inboard by s: on a left corner,
// a rack displacement towards the vehicle's right (steer +s), on a right corner towards its
// left (steer −s). The wheel stays upright (rotation about the vertical), and both contact
// patches stay on z = 0 (the opposite wheel turns the other way about its own vertical
// axis), so the ground is the body horizontal in both modes: camber 0, toe −5° (toe-out:
// with the steering arm behind the axis, pulling TR2 inboard turns the front outboard).
#[test]
fn parallelogram_steered() {
    let hp = parallelogram();
    let psi = 5f64.to_radians();
    let s = (L * L - (80.0 - 80.0 * psi.cos()).powi(2)).sqrt() - L + 80.0 * psi.sin();
    let paper = Paper {
        camber: Some(0.0),
        camber_body: Some(0.0),
        toe: Some(-5.0),
        caster: Some(0.0),
        kingpin: Some(0.0),
        wheel_centre_travel: Some(0.0),
        lca3_travel: Some(0.0),
        ..Paper::default()
    };
    for mode in [Mode::Roll, Mode::Bump] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            let cases: Vec<_> = both(&hp, 200.0, 0.0, s, mode, at)
                .into_iter()
                .zip(both(&hp, 200.0, 0.0, -s, mode, at))
                .zip(WRITINGS)
                .map(
                    |((left_rack, right_rack), (_, left))| {
                        if left { left_rack } else { right_rack }
                    },
                )
                .collect();
            check(&paper, &cases);
        }
    }
}

// ---------------------------------------------------------------------------------------
// 2. A steering axis and arm planes chosen on paper.
//
// Kingpin axis LCA3 (10, 590, 120) → UCA3 (−14, 560, 320): k = (−24, −30, 200). The top
// leans rearward and inboard: caster = atan(24/200) = atan 0.12, kingpin = atan(30/200) =
// atan 0.15. Wheel: WCN (0, 620, 210), spin axis along y (SPN (0, 590, 210)), radius 210:
// CP = (0, 620, 0), camber 0, toe 0. With the rack centred and both wheels at travel 0 the
// ground is z = 0 in both modes.
//
// The axis meets the ground at LCA3 + t k with 120 + 200 t = 0, t = −0.6:
// G = (10 + 14.4, 590 + 18, 0) = (24.4, 608, 0): trail = G_x − CP_x = 24.4 (ahead),
// scrub = CP_y − G_y = 12 (inboard). At the wheel centre's height, t = 0.45:
// K = (−0.8, 576.5, 210), kingpin offset = 620 − 576.5 = 43.5.
//
// The arm planes are chosen first and the pivots put on them:
// lower z = 120 + 0.1 (x − 10) + 0.04 (y − 590): LCA1 (150, 250, 120.4), LCA2 (−150, 250, 90.4);
// upper z = 320 + 0.02 (x + 14) + 0.2 (y − 560): UCA1 (120, 280, 266.68), UCA2 (−130, 280, 261.68).
// Front view at x = 0 (both CPs): lower z = 95.4 + 0.04 y, upper z = 208.28 + 0.2 y, meeting
// at IC (−705.5, 67.18): FVSA length 620 + 705.5 = 1325.5, height 67.18. The CP–IC line
// reaches the centreline (where the mirrored line from the other side meets it) at height
// 620 · 67.18 / 1325.5: the roll centre, laterally 0.
// Side view at y = 620: lower z = 120.2 + 0.1 x, upper z = 332.28 + 0.02 x, meeting at
// IC (2651, 385.3): SVSA length 2651, height 385.3. Anti-squat (rear, drive inboard: from the
// WCN at height 210) = (385.3 − 210)/2651 · 510 %; anti-lift (brakes outboard: from the CP)
// = 385.3/2651 · 0.4 · 510 %.
// Free radii and distances from the wheel plane (axis y through WCN): LCA3 − WCN =
// (10, −30, −90): √8200 and −30; UCA3 − WCN = (−14, −60, 110): √12296 and −60; TR2
// (−80, 575, 230) − WCN = (−80, −45, 20): √6800 and −45.

fn steering_axis() -> [V3; 10] {
    [
        V3::new(150.0, 250.0, 120.4),
        V3::new(-150.0, 250.0, 90.4),
        V3::new(10.0, 590.0, 120.0),
        V3::new(120.0, 280.0, 266.68),
        V3::new(-130.0, 280.0, 261.68),
        V3::new(-14.0, 560.0, 320.0),
        V3::new(-90.0, 260.0, 200.0),
        V3::new(-80.0, 575.0, 230.0),
        V3::new(0.0, 620.0, 210.0),
        V3::new(0.0, 590.0, 210.0),
    ]
}

#[test]
fn steering_axis_at_the_reference() {
    let hp = steering_axis();
    let paper = Paper {
        camber: Some(0.0),
        camber_body: Some(0.0),
        toe: Some(0.0),
        caster: Some(deg_atan(0.12)),
        kingpin: Some(deg_atan(0.15)),
        caster_trail: Some(24.4),
        scrub_radius: Some(12.0),
        kingpin_offset: Some(43.5),
        half_track_change: Some(0.0),
        wheelbase_change: Some(0.0),
        wheel_centre_travel: Some(0.0),
        lca3_travel: Some(0.0),
        free_radii: Some([8200f64.sqrt(), 12296f64.sqrt(), 6800f64.sqrt()]),
        wcn_distances: Some([-30.0, -60.0, -45.0]),
        roll_centre: Some(Some((620.0 * 67.18 / 1325.5, 0.0))),
        fvsa: Some(Some((1325.5, 67.18))),
        svsa: Some(Some((2651.0, 385.3))),
        anti: Some((
            Some((385.3 - 210.0) / 2651.0 * ANTI_FACTOR),
            Some(385.3 / 2651.0 * 0.4 * ANTI_FACTOR),
        )),
    };
    for mode in [Mode::Roll, Mode::Bump] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            check(&paper, &both(&hp, 210.0, 0.0, 0.0, mode, at));
        }
    }
}

// The same corner with the spin axis tilted: SPN = WCN − (0, 42, 2.9), so the unit axis is
// a = (0, 420, 29)/421 (42² + 2.9² = 42.1²): outboard and up, the top of the wheel leans
// inboard: camber = −asin(29/421). The lowest point of the wheel is along the projection of
// −z on the wheel plane, (0, 29, −420)/421; with radius 210.5 = 421/2 the CP is
// WCN + (0, 14.5, −210) = (0, 634.5, 0). Scrub = 634.5 − 608 = 26.5, trail 24.4 and the
// kingpin offset (at the WCN) 43.5 as before. Front view: FVSA length 634.5 + 705.5 = 1340,
// height 67.18, roll centre 634.5 · 67.18 / 1340. Side view at y = 634.5: lower
// z = 120.78 + 0.1 x, upper z = 335.18 + 0.02 x, IC (2680, 388.78).
#[test]
fn steering_axis_with_camber() {
    let mut hp = steering_axis();
    hp[9] = hp[8] - V3::new(0.0, 42.0, 2.9);
    let paper = Paper {
        camber: Some(-(29.0f64 / 421.0).asin().to_degrees()),
        camber_body: Some(-(29.0f64 / 421.0).asin().to_degrees()),
        toe: Some(0.0),
        caster: Some(deg_atan(0.12)),
        kingpin: Some(deg_atan(0.15)),
        caster_trail: Some(24.4),
        scrub_radius: Some(26.5),
        kingpin_offset: Some(43.5),
        roll_centre: Some(Some((634.5 * 67.18 / 1340.0, 0.0))),
        fvsa: Some(Some((1340.0, 67.18))),
        svsa: Some(Some((2680.0, 388.78))),
        anti: Some((
            Some((388.78 - 210.0) / 2680.0 * ANTI_FACTOR),
            Some(388.78 / 2680.0 * 0.4 * ANTI_FACTOR),
        )),
        ..Paper::default()
    };
    for mode in [Mode::Roll, Mode::Bump] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            check(&paper, &both(&hp, 210.5, 0.0, 0.0, mode, at));
        }
    }
}

// The same corner with toe: SPN = WCN − (1.5, 30, 0), a = (1.5, 30, 0)/|…| points outboard
// and forward, so the wheel's rolling direction a × z = (30, −1.5, 0)/|…| points forward and
// inboard: toe-in, toe = atan(1.5/30) = atan 0.05. The axis is horizontal, so the CP is
// straight below the WCN, (0, 620, 0), and camber, scrub, trail and offset are those of the
// first corner.
#[test]
fn steering_axis_with_toe() {
    let mut hp = steering_axis();
    hp[9] = hp[8] - V3::new(1.5, 30.0, 0.0);
    let paper = Paper {
        camber: Some(0.0),
        toe: Some(deg_atan(0.05)),
        caster: Some(deg_atan(0.12)),
        kingpin: Some(deg_atan(0.15)),
        caster_trail: Some(24.4),
        scrub_radius: Some(12.0),
        kingpin_offset: Some(43.5),
        roll_centre: Some(Some((620.0 * 67.18 / 1325.5, 0.0))),
        ..Paper::default()
    };
    for mode in [Mode::Roll, Mode::Bump] {
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            check(&paper, &both(&hp, 210.0, 0.0, 0.0, mode, at));
        }
    }
}
