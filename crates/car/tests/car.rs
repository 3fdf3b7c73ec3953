//! Validation of `hardpoint-car` against values computed here, independently of the code under
//! test: the road-wheel angles from the corner solver's own poses, Ackermann and the turning
//! radius from their definitions with the wheelbase and tracks taken from the corner files'
//! hardpoints, a parallel-steer front axle whose angles have a closed form, the mirror
//! symmetry of the axle, the roll balance from the ride model's rates, and the file errors.

mod support;

use hardpoint_car::{Car, CarFile};
use hardpoint_characteristics::Analyser;
use hardpoint_kinematics::{Corner, Hardpoint, Mode, Point, Pose, Side, Suspension};
use support::{TempCar, edit, example_car, example_text, load, temp_car};

/// Standard gravity (m/s²), as Milliken's g.
const G: f64 = 9.806_65;

/// The example's rack travel per steering-wheel turn (mm/rev), as written in `car.toml`.
const RACK_RATIO: f64 = 90.0;

/// Steering-wheel angles (deg) the steering tests visit: both directions, small to large.
const THETAS: [f64; 12] = [
    -180.0, -120.0, -90.0, -30.0, -5.0, -0.5, 0.5, 5.0, 30.0, 90.0, 120.0, 180.0,
];

/// The reference contact patch of a corner file in the vehicle ISO frame (x forward, y left,
/// z up), from the file's own WCN, SPN and wheel radius: the lowest point of the wheel circle.
fn contact_patch_iso(s: &Suspension) -> Point {
    let signs = s.frame.iso_signs();
    let iso = |h: Hardpoint| {
        let p = s.hardpoints[h];
        Point::new(p.x * signs[0], p.y * signs[1], p.z * signs[2])
    };
    let (wcn, spn) = (iso(Hardpoint::Wcn), iso(Hardpoint::Spn));
    let a = (wcn - spn).normalize();
    let down = Point::new(0.0, 0.0, -1.0);
    // The downward direction in the wheel plane (square to the spin axis).
    let radial = (down - a * down.dot(&a)).normalize();
    wcn + radial * s.wheel.radius
}

/// Wheelbase and front track (mm) from the corner files' hardpoints.
fn wheelbase_track(car: &Car) -> (f64, f64) {
    let f = contact_patch_iso(&car.file.front);
    let r = contact_patch_iso(&car.file.rear);
    (f.x - r.x, 2.0 * f.y.abs())
}

/// A corner-frame vector (x forward, y outboard, z up) of a wheel on `side` in the vehicle ISO
/// frame: the left wheel's outboard is ISO +y, the right wheel's ISO −y.
fn to_iso(v: &Point, side: Side) -> Point {
    match side {
        Side::Left => *v,
        Side::Right => Point::new(v.x, -v.y, v.z),
    }
}

/// The road-wheel angle (deg) of a wheel on `side` at `pose`, from its straight-ahead pose
/// `reference`: the signed top-view angle (ISO, so counter-clockwise seen from above = the
/// front of the wheel to the vehicle's left) from the reference heading to the heading.
///
/// The heading is the ground-plane direction square to the spin axis that points forward. In
/// ISO a left wheel's axis points to +y (outboard), so its heading is the axis turned −90°
/// about z: (a_y, −a_x); a right wheel's axis points to −y, its heading the axis turned +90°:
/// (−a_y, a_x). Either way it is ± (a_y, −a_x), the sign making x positive. A left wheel whose
/// front turns left has its axis tipped rearward (a_x < 0): heading y = −a_x > 0. A right wheel
/// whose front turns left has its axis (pointing right) tipped forward (a_x > 0; the corner
/// frame's x is the vehicle's): heading y = a_x > 0. Both give a positive angle from the
/// reference heading, counter-clockwise about ISO z.
fn road_wheel_angle(pose: &Pose, reference: &Pose, side: Side) -> f64 {
    let heading = |p: &Pose| {
        let a = to_iso(&p.axis, side);
        let h = [a.y, -a.x];
        if h[0] >= 0.0 { h } else { [-h[0], -h[1]] }
    };
    let (r, h) = (heading(reference), heading(pose));
    let cross = r[0] * h[1] - r[1] * h[0];
    let dot = r[0] * h[0] + r[1] * h[1];
    cross.atan2(dot).to_degrees()
}

/// Both front wheels `[FL, FR]` at steering-wheel angle `theta`, solved here: the file's
/// corner with `Corner::solve` at the vehicle's rack displacement, its mirror image (the other
/// wheel) with `Corner::solve_rack` in the same corner frame. The rack moving to the vehicle's
/// right by `rack` moves it inboard for a left wheel and outboard for a right one, so in the
/// corner frame the file's wheel has the displacement ∓rack and the mirrored one ±rack.
fn solve_front(car: &Car, theta: f64) -> ([Pose; 2], Side) {
    let s = &car.file.front;
    let corner: Corner = s.corner().unwrap();
    let side = s.side().unwrap();
    let at = s.analysis.travel_at;
    let rack = theta / 360.0 * car.file.rack_ratio;
    let this = corner.solve(0.0, rack, at).unwrap();
    let mirror_outboard = match side {
        Side::Left => rack, // the mirrored wheel is a right one: the rack moves outboard
        Side::Right => -rack, // the mirrored wheel is a left one: the rack moves inboard
    };
    let mirror = corner.solve_rack(0.0, mirror_outboard, at).unwrap();
    match side {
        Side::Left => ([this, mirror], side),
        Side::Right => ([mirror, this], side),
    }
}

/// `[δ_FL, δ_FR]` (deg) at `theta`, computed here.
fn angles_by_hand(car: &Car, theta: f64) -> [f64; 2] {
    let (poses, _) = solve_front(car, theta);
    let reference = car.file.front.corner().unwrap().reference_pose();
    [
        road_wheel_angle(&poses[0], &reference, Side::Left),
        road_wheel_angle(&poses[1], &reference, Side::Right),
    ]
}

/// Ackermann (%) of the angles `delta` `[FL, FR]` (deg) on an axle of wheelbase `l` and track
/// `t`: the inner wheel is the one on the side of the turn.
fn ackermann_by_hand(delta: [f64; 2], l: f64, t: f64) -> f64 {
    let left_turn = delta[0] + delta[1] > 0.0;
    let (inner, outer) = if left_turn {
        (delta[0], delta[1])
    } else {
        (delta[1], delta[0])
    };
    let (di, d_o) = (inner.abs().to_radians(), outer.abs().to_radians());
    // The inner wheel aimed at the turn centre the outer one gives, on the rear axle line:
    // the centre is l / tan δo from the outer wheel, so l / tan δo − t from the inner one.
    let ideal = (l / (l / d_o.tan() - t)).atan();
    100.0 * (di - d_o) / (ideal - d_o)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) -> f64 {
    let err = (got - want).abs();
    assert!(
        close(got, want, tol),
        "{what}: got {got}, want {want} (error {err:e}, tolerance {tol:e})"
    );
    err
}

// ---------------------------------------------------------------------------------------------
// 1. Road-wheel angles
// ---------------------------------------------------------------------------------------------

#[test]
fn road_wheel_angles_are_the_corner_solvers() {
    let car = example_car();
    assert_eq!(car.file.rack_ratio, RACK_RATIO);
    let mut worst: f64 = 0.0;
    for theta in THETAS {
        let s = car.steering(theta).unwrap();
        let rack = theta / 360.0 * RACK_RATIO;
        assert_close("rack", s.rack, rack, 1e-12);
        let (poses, _) = solve_front(&car, theta);
        let want = angles_by_hand(&car, theta);
        for i in 0..2 {
            worst = worst.max(assert_close(
                &format!("δ[{i}] at θ = {theta}"),
                s.road_wheel_angle[i],
                want[i],
                1e-9,
            ));
            // The wheels the car reports are those poses.
            let d = (s.wheels[i].pose.cp - poses[i].cp).norm();
            assert!(
                d < 1e-9,
                "wheel {i} at θ = {theta}: contact patch {d:e} mm away"
            );
        }
        // A left turn (θ > 0) turns both wheels left, with these sizes of angle.
        assert_eq!(want[0] > 0.0, theta > 0.0, "θ = {theta}: {want:?}");
        assert_eq!(want[1] > 0.0, theta > 0.0, "θ = {theta}: {want:?}");
    }
    eprintln!("road-wheel angles: worst error {worst:e} deg");
}

// ---------------------------------------------------------------------------------------------
// 2. Ackermann
// ---------------------------------------------------------------------------------------------

#[test]
fn wheelbase_and_track_from_the_contact_patches() {
    let car = example_car();
    let (l, t) = wheelbase_track(&car);
    assert_close("wheelbase", car.wheelbase(), l, 1e-9);
    assert_close("front track", car.front.track(), t, 1e-9);
    // The example's front corner is its rear one moved forward by 1530 mm.
    assert_close("wheelbase of the example", l, 1530.0, 1e-9);
}

#[test]
fn ackermann_by_its_definition() {
    let car = example_car();
    let (l, t) = wheelbase_track(&car);
    let mut worst: f64 = 0.0;
    for theta in THETAS {
        let s = car.steering(theta).unwrap();
        let want = ackermann_by_hand(angles_by_hand(&car, theta), l, t);
        let got = s.ackermann.expect("Ackermann off the straight-ahead");
        worst = worst.max(assert_close(
            &format!("Ackermann at θ = {theta}"),
            got,
            want,
            1e-9 * want.abs().max(1.0),
        ));
    }
    eprintln!("Ackermann: worst error {worst:e} %");
}

/// The example's front corner with a vertical kingpin (UCA3 straight above LCA3) and the
/// steering arm along x: TR2 90 mm straight behind the kingpin, the tie rod lateral (TR1 at
/// TR2's x and z). The upright then turns about the vertical, so the road-wheel angle is the
/// steering arm's angle φ, a planar four-bar with a closed form (see `parallel_phi`).
const ARM: f64 = 90.0;
const PIN_X: f64 = -605.0;
const PIN_Y: f64 = 600.0; // outboard, corner frame
const TR1_Y: f64 = 411.45; // outboard, corner frame

fn parallel_front() -> String {
    let f = example_text("front.toml");
    let f = edit(
        &f,
        "UCA3 = [-623.00, -578.0, -315.0]",
        "UCA3 = [-605.00, -600.0, -315.0]",
    );
    let f = edit(
        &f,
        "TR1  = [-704.80, -411.45, -194.6]",
        "TR1  = [-695.00, -411.45, -220.0]",
    );
    edit(
        &f,
        "TR2  = [-695.00, -582.0, -220.0]",
        "TR2  = [-695.00, -600.0, -220.0]",
    )
}

/// The steering arm's angle (rad, counter-clockwise seen from above in the corner frame) at a
/// corner-frame rack displacement `rho` (mm, outboard) of the parallel-steer corner.
///
/// TR2 = K + d (−cos φ, −sin φ) on the circle of the arm d about the kingpin K; TR1 = (K_x − d,
/// y1 + ρ); the tie rod's length is ℓ = K_y − y1. |TR2 − TR1|² = ℓ² gives
/// d cos φ + (ℓ − ρ) sin φ = (2d² + (ℓ − ρ)² − ℓ²) / 2d, i.e. R cos(φ − α) = C with
/// R = hypot(d, ℓ − ρ), α = atan2(ℓ − ρ, d); the branch through φ = 0 at ρ = 0 is α − acos(C/R).
fn parallel_phi(rho: f64) -> f64 {
    let (d, l) = (ARM, PIN_Y - TR1_Y);
    let b = l - rho;
    let c = (2.0 * d * d + b * b - l * l) / (2.0 * d);
    b.atan2(d) - (c / d.hypot(b)).acos()
}

/// dφ/dρ (rad/mm) of [`parallel_phi`], by implicit differentiation of
/// F = d cos φ + (ℓ − ρ) sin φ − C(ρ).
fn parallel_dphi(rho: f64) -> f64 {
    let (d, l) = (ARM, PIN_Y - TR1_Y);
    let b = l - rho;
    let phi = parallel_phi(rho);
    let f_phi = -d * phi.sin() + b * phi.cos();
    let f_rho = -phi.sin() + b / d;
    -f_rho / f_phi
}

#[test]
fn parallel_steer_has_its_closed_form_and_no_ackermann_near_centre() {
    let front = parallel_front();
    let t = temp_car(
        &example_text("car.toml"),
        &front,
        &example_text("suspension.toml"),
    );
    let car = load(&t);
    // The constants of the closed form are the file's (corner frame).
    let hp = *car.file.front.corner().unwrap().reference();
    assert_eq!(
        [hp[Hardpoint::Lca3].x, hp[Hardpoint::Lca3].y],
        [PIN_X, PIN_Y]
    );
    assert_eq!(
        [hp[Hardpoint::Uca3].x, hp[Hardpoint::Uca3].y],
        [PIN_X, PIN_Y]
    );
    assert_eq!(hp[Hardpoint::Tr2].x, PIN_X - ARM);
    assert_eq!(hp[Hardpoint::Tr1].y, TR1_Y);
    let (l, track) = wheelbase_track(&car);
    let mut worst_angle: f64 = 0.0;
    let mut worst_ratio: f64 = 0.0;
    let mut last_ack = 0.0;
    for theta in [1.0, 2.0, 5.0, 10.0, 20.0, 45.0, 90.0, 180.0] {
        let s = car.steering(theta).unwrap();
        let rack = theta / 360.0 * RACK_RATIO;
        // The left wheel (the file's) sees the rack move inboard; the right one, the mirror
        // image, outboard, and its arm's counter-clockwise in its frame (y to the right) is
        // clockwise in the vehicle's.
        let want = [
            parallel_phi(-rack).to_degrees(),
            -parallel_phi(rack).to_degrees(),
        ];
        for (i, (&got, &want)) in s.road_wheel_angle.iter().zip(&want).enumerate() {
            worst_angle = worst_angle.max(assert_close(
                &format!("parallel steer δ[{i}] at θ = {theta}"),
                got,
                want,
                1e-9,
            ));
        }
        let ack_want = ackermann_by_hand(want, l, track);
        let ack = s.ackermann.unwrap();
        assert_close(
            &format!("parallel steer Ackermann at θ = {theta}"),
            ack,
            ack_want,
            1e-6 * ack_want.abs().max(1.0),
        );
        // Parallel steer: the two angles differ only at fourth order in φ, Ackermann ~ φ².
        if theta <= 20.0 {
            assert!(ack.abs() < 0.05, "Ackermann {ack} % at θ = {theta}");
            assert!(
                ack.abs() >= last_ack,
                "Ackermann grows with θ: {ack} after {last_ack}"
            );
            last_ack = ack.abs();
        }
        // Steering ratio: d θ / d(mean δ) from the closed form's derivative.
        let d_mean_dtheta =
            0.5 * (-parallel_dphi(-rack) - parallel_dphi(rack)) * RACK_RATIO / 360.0;
        let ratio = 1.0 / d_mean_dtheta.to_degrees();
        let got = s.steering_ratio.unwrap();
        worst_ratio = worst_ratio.max((got - ratio).abs() / ratio);
        assert_close(
            &format!("steering ratio at θ = {theta}"),
            got,
            ratio,
            1e-5 * ratio,
        );
    }
    eprintln!(
        "parallel steer: worst angle error {worst_angle:e} deg, worst steering-ratio error \
         {worst_ratio:e} relative, Ackermann at 20°: {last_ack:e} %"
    );
}

// ---------------------------------------------------------------------------------------------
// 3. Turning radius
// ---------------------------------------------------------------------------------------------

/// The turning radius (m) by the construction: from the outer wheel's contact patch P (ISO),
/// along its axis on the ground at road-wheel angle δ, n = (−sin δ, cos δ), to the rear axle
/// line x = x_rear.
fn turning_radius_by_hand(car: &Car, theta: f64) -> f64 {
    let (poses, _) = solve_front(car, theta);
    let delta = angles_by_hand(car, theta);
    let outer = if delta[0] + delta[1] > 0.0 { 1 } else { 0 };
    let side = [Side::Left, Side::Right][outer];
    let p = to_iso(&poses[outer].cp, side);
    let x_rear = contact_patch_iso(&car.file.rear).x;
    let d = delta[outer].to_radians();
    let n = [-d.sin(), d.cos()];
    let s = (x_rear - p.x) / n[0];
    let centre = [p.x + s * n[0], p.y + s * n[1]];
    (centre[0] - p.x).hypot(centre[1] - p.y) / 1000.0
}

#[test]
fn turning_radius_by_construction() {
    let car = example_car();
    let mut worst: f64 = 0.0;
    for theta in THETAS {
        let want = turning_radius_by_hand(&car, theta);
        let got = car.steering(theta).unwrap().turning_radius.unwrap();
        worst = worst.max(assert_close(
            &format!("turning radius at θ = {theta}"),
            got,
            want,
            1e-9,
        ));
    }
    // Plausible: a left turn at 180° of steering wheel is a few metres.
    let r = car.steering(180.0).unwrap().turning_radius.unwrap();
    assert!((2.0..20.0).contains(&r), "{r} m");
    eprintln!("turning radius: worst error {worst:e} m");
}

/// The docs define the turn centre by the outer wheel's axis. With static toe the axis is not
/// at δ from the lateral: the construction with the pose's own spin axis.
#[test]
fn turning_radius_follows_the_wheel_axis_with_static_toe() {
    // 1 mm of SPN forward on a 25 mm spin-axis base: about 2.3° of static toe-out.
    let front = edit(
        &example_text("front.toml"),
        "SPN  = [-613.60, -595.5, -219.34]",
        "SPN  = [-612.60, -595.5, -219.34]",
    );
    let t = temp_car(
        &example_text("car.toml"),
        &front,
        &example_text("suspension.toml"),
    );
    let car = load(&t);
    let x_rear = contact_patch_iso(&car.file.rear).x;
    for theta in [30.0, 90.0, 180.0] {
        let (poses, _) = solve_front(&car, theta);
        let delta = angles_by_hand(&car, theta);
        let outer = if delta[0] + delta[1] > 0.0 { 1 } else { 0 };
        let side = [Side::Left, Side::Right][outer];
        let p = to_iso(&poses[outer].cp, side);
        let a = to_iso(&poses[outer].axis, side);
        let s = (x_rear - p.x) / a.x;
        let want = (s * a.x).hypot(s * a.y) / 1000.0;
        let got = car.steering(theta).unwrap().turning_radius.unwrap();
        assert_close(&format!("radius with toe at θ = {theta}"), got, want, 1e-6);
    }
}

// ---------------------------------------------------------------------------------------------
// 4. Symmetry
// ---------------------------------------------------------------------------------------------

#[test]
fn straight_ahead_and_mirror_symmetry() {
    let car = example_car();
    let s = car.steering(0.0).unwrap();
    assert_eq!(s.road_wheel_angle, [0.0, 0.0]);
    assert_eq!(s.ackermann, None);
    assert_eq!(s.turning_radius, None);
    assert!(s.steering_ratio.unwrap() > 0.0);
    let mut worst: f64 = 0.0;
    for theta in THETAS {
        let left = car.steering(theta).unwrap();
        let right = car.steering(-theta).unwrap();
        for i in 0..2 {
            let err = (left.road_wheel_angle[i] + right.road_wheel_angle[1 - i]).abs();
            worst = worst.max(err);
            assert!(
                err <= 1e-12,
                "θ = {theta}: δ[{i}](θ) = {}, δ[{}](−θ) = {}",
                left.road_wheel_angle[i],
                1 - i,
                right.road_wheel_angle[1 - i]
            );
        }
        let (a, b) = (left.ackermann.unwrap(), right.ackermann.unwrap());
        assert!(close(a, b, 1e-9 * a.abs().max(1.0)), "Ackermann {a} vs {b}");
        let (a, b) = (left.turning_radius.unwrap(), right.turning_radius.unwrap());
        assert!(close(a, b, 1e-12), "turning radius {a} vs {b}");
        let (a, b) = (left.steering_ratio.unwrap(), right.steering_ratio.unwrap());
        assert!(close(a, b, 1e-9 * a), "steering ratio {a} vs {b}");
    }
    eprintln!("mirror symmetry: worst |δ_FL(θ) + δ_FR(−θ)| = {worst:e} deg");
}

// ---------------------------------------------------------------------------------------------
// 5. Roll balance
// ---------------------------------------------------------------------------------------------

/// What the roll balance needs of one axle, computed here.
struct AxleByHand {
    /// Contact patch, ISO (mm).
    cp: Point,
    /// Roll-centre height (mm).
    z_rc: f64,
    /// Roll stiffness (N·m/rad).
    k: f64,
    /// Both unsprung masses (kg).
    m_u: f64,
    /// Unsprung CG height (m).
    z_u: f64,
}

fn axle_by_hand(s: &Suspension, unsprung_cg: Option<f64>) -> AxleByHand {
    let a = Analyser::new(s).unwrap();
    let p = a
        .position(0.0, 0.0, Mode::Roll, s.analysis.travel_at)
        .unwrap();
    let ride = a.ride(&p).unwrap().unwrap().ride;
    // Spring and bar in parallel at the wheel, the tyre in series with both.
    let k_susp = ride.wheel_rate.unwrap_or(0.0) + ride.arb_wheel_rate.unwrap_or(0.0);
    let k_wheel = match s.wheel.vertical_rate {
        Some(tyre) => 1.0 / (1.0 / k_susp + 1.0 / tyre),
        None => k_susp,
    };
    let cp = contact_patch_iso(s);
    // A roll angle φ moves each wheel by ±(T/2)φ against k: moment 2 · k (T/2)² φ.
    let half_track = cp.y.abs() / 1000.0; // m
    let k = 2.0 * (k_wheel * 1000.0) * half_track * half_track;
    AxleByHand {
        cp,
        z_rc: p.characteristics.roll_centre_height.unwrap(),
        k,
        m_u: 2.0 * s.vehicle.unsprung_mass.unwrap_or(0.0),
        z_u: unsprung_cg.unwrap_or(s.wheel.radius) / 1000.0,
    }
}

struct RollByHand {
    stiffness: [f64; 2], // Nm/deg
    axis_at_cg: f64,     // mm
    gradient: f64,       // deg/g
    lltd: f64,           // %
    /// LLTD with the front roll stiffness infinite: all the elastic transfer at the front.
    lltd_front_rigid: f64,
}

fn roll_by_hand(car: &Car) -> RollByHand {
    let v = &car.file.vehicle;
    let f = axle_by_hand(&car.file.front, v.unsprung_cg_height);
    let r = axle_by_hand(&car.file.rear, v.unsprung_cg_height);
    let l = f.cp.x - r.cp.x;
    let x_cg = f.cp.x - (1.0 - v.weight_front) * l;
    // The roll axis through both roll centres, at the CG's x.
    let axis_at_cg = r.z_rc + (f.z_rc - r.z_rc) * (x_cg - r.cp.x) / (f.cp.x - r.cp.x);
    let m_s = v.mass - f.m_u - r.m_u;
    let w_s = m_s * G; // N per g
    let h = (v.cg_height - axis_at_cg) / 1000.0; // m
    // Equilibrium at 1 g: K φ = W_s h (φ + 1) for small φ (the CG's sideways shift adds
    // W_s h φ to the moment), so φ = W_s h / (K − W_s h).
    let phi = w_s * h / (f.k + r.k - w_s * h); // rad per g
    let (t_f, t_r) = (2.0 * f.cp.y.abs() / 1000.0, 2.0 * r.cp.y.abs() / 1000.0);
    let geometric = |share: f64, a: &AxleByHand| w_s * share * a.z_rc / 1000.0;
    let unsprung = |a: &AxleByHand| a.m_u * G * a.z_u;
    let front = (geometric(v.weight_front, &f) + f.k * phi + unsprung(&f)) / t_f;
    let rear = (geometric(1.0 - v.weight_front, &r) + r.k * phi + unsprung(&r)) / t_r;
    // Rigid front: the rear takes no elastic moment, the front all the roll moment W_s h.
    let front_rigid = (geometric(v.weight_front, &f) + w_s * h + unsprung(&f)) / t_f;
    let rear_rigid = (geometric(1.0 - v.weight_front, &r) + unsprung(&r)) / t_r;
    let nm_per_deg = |k: f64| k * std::f64::consts::PI / 180.0;
    RollByHand {
        stiffness: [nm_per_deg(f.k), nm_per_deg(r.k)],
        axis_at_cg,
        gradient: phi.to_degrees(),
        lltd: 100.0 * front / (front + rear),
        lltd_front_rigid: 100.0 * front_rigid / (front_rigid + rear_rigid),
    }
}

fn rel(what: &str, got: f64, want: f64) -> f64 {
    let e = (got - want).abs() / want.abs();
    assert!(
        e <= 1e-9,
        "{what}: got {got}, want {want} (relative error {e:e})"
    );
    e
}

#[test]
fn roll_balance_by_hand() {
    let car = example_car();
    let got = car.roll_balance().unwrap();
    let want = roll_by_hand(&car);
    let mut worst: f64 = 0.0;
    for i in 0..2 {
        worst = worst.max(rel(
            "roll stiffness",
            got.roll_stiffness[i].unwrap(),
            want.stiffness[i],
        ));
    }
    worst = worst.max(rel(
        "roll axis at the CG",
        got.roll_axis_height_at_cg.unwrap(),
        want.axis_at_cg,
    ));
    worst = worst.max(rel(
        "roll gradient",
        got.roll_gradient.unwrap(),
        want.gradient,
    ));
    worst = worst.max(rel("LLTD front", got.lltd_front.unwrap(), want.lltd));
    let m_s = 282.0 - 2.0 * 10.0 - 2.0 * 11.0;
    assert_close("sprung mass", got.sprung_mass, m_s, 1e-12);
    eprintln!(
        "roll balance: worst relative error {worst:e}; K = {:?} Nm/deg, gradient {} deg/g, \
         LLTD {} %",
        want.stiffness, want.gradient, want.lltd
    );
}

/// The example car with the front bar's rate `rate` (Nm/deg); without the front tyre's
/// vertical rate when `rigid_tyre`.
fn car_with_front_bar(rate: f64, rigid_tyre: bool) -> (TempCar, Car) {
    let mut front = edit(
        &example_text("front.toml"),
        "rate = 3.0  ",
        &format!("rate = {rate:?}  "),
    );
    if rigid_tyre {
        front = edit(&front, "vertical_rate = 100.0 ", "# no vertical rate ");
    }
    let t = temp_car(
        &example_text("car.toml"),
        &front,
        &example_text("suspension.toml"),
    );
    let car = load(&t);
    (t, car)
}

#[test]
fn a_stiff_front_bar_takes_the_elastic_transfer_to_the_front() {
    for rigid_tyre in [false, true] {
        let mut last: Option<f64> = None;
        let mut last_gap = f64::INFINITY;
        let mut last_lltd = 0.0;
        for rate in [3.0, 1e2, 1e4, 1e6] {
            let (_t, car) = car_with_front_bar(rate, rigid_tyre);
            let got = car.roll_balance().unwrap();
            let want = roll_by_hand(&car);
            rel("LLTD front", got.lltd_front.unwrap(), want.lltd);
            let lltd = got.lltd_front.unwrap();
            // The limit: with a tyre rate the front's wheel rate in roll tends to the tyre's,
            // not to infinity.
            let limit = if rigid_tyre {
                want.lltd_front_rigid
            } else {
                // The limit's K_f is T²/2 · tyre rate (N/mm → N/m).
                let f = axle_by_hand(&car.file.front, None);
                let k_tyre = 2.0 * 100.0 * 1000.0 * (f.cp.y.abs() / 1000.0).powi(2);
                lltd_with_front_stiffness(&car, k_tyre)
            };
            let gap = limit - lltd;
            assert!(
                gap > 0.0,
                "rate {rate}: LLTD {lltd} % beyond the limit {limit} %"
            );
            assert!(gap < last_gap, "rate {rate}: gap {gap} after {last_gap}");
            if let Some(prev) = last {
                assert!(lltd > prev, "rate {rate}: LLTD {lltd} after {prev}");
            }
            last = Some(lltd);
            last_gap = gap;
            last_lltd = lltd;
        }
        eprintln!(
            "stiff front bar (rigid tyre {rigid_tyre}): LLTD {last_lltd} %, {last_gap:e} % short \
             of the limit"
        );
        assert!(
            last_gap < 0.1,
            "the bar of 1e6 Nm/deg is {last_gap} % short"
        );
    }
}

/// LLTD front (%) of `car` with the front roll stiffness replaced by `k_f` (N·m/rad).
fn lltd_with_front_stiffness(car: &Car, k_f: f64) -> f64 {
    let v = &car.file.vehicle;
    let mut f = axle_by_hand(&car.file.front, v.unsprung_cg_height);
    f.k = k_f;
    let r = axle_by_hand(&car.file.rear, v.unsprung_cg_height);
    let l = f.cp.x - r.cp.x;
    let x_cg = f.cp.x - (1.0 - v.weight_front) * l;
    let axis = r.z_rc + (f.z_rc - r.z_rc) * (x_cg - r.cp.x) / l;
    let w_s = (v.mass - f.m_u - r.m_u) * G;
    let h = (v.cg_height - axis) / 1000.0;
    let phi = w_s * h / (f.k + r.k - w_s * h);
    let transfer = |share: f64, a: &AxleByHand| {
        (w_s * share * a.z_rc / 1000.0 + a.k * phi + a.m_u * G * a.z_u)
            / (2.0 * a.cp.y.abs() / 1000.0)
    };
    let (front, rear) = (
        transfer(v.weight_front, &f),
        transfer(1.0 - v.weight_front, &r),
    );
    100.0 * front / (front + rear)
}

// ---------------------------------------------------------------------------------------------
// 6. Errors
// ---------------------------------------------------------------------------------------------

fn car_error(car: &str, front: &str, rear: &str) -> String {
    let t = temp_car(car, front, rear);
    match CarFile::load(&t.path) {
        Err(e) => e.to_string(),
        Ok(file) => match Car::new(file) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("the car built"),
        },
    }
}

#[test]
fn a_corner_wheelbase_off_by_more_than_half_a_millimetre() {
    let (car, front, rear) = (
        example_text("car.toml"),
        example_text("front.toml"),
        example_text("suspension.toml"),
    );
    // Within the tolerance: builds.
    for wb in ["1530.4", "1529.6"] {
        let f = edit(&front, "wheelbase = 1530.0", &format!("wheelbase = {wb}"));
        let t = temp_car(&car, &f, &rear);
        load(&t);
    }
    let f = edit(&front, "wheelbase = 1530.0", "wheelbase = 1530.6");
    let e = car_error(&car, &f, &rear);
    assert!(
        e.contains("front") && e.contains("1530.6") && e.contains("1530.000"),
        "{e}"
    );
    let r = edit(&rear, "wheelbase = 1530.0", "wheelbase = 1500.0");
    let e = car_error(&car, &front, &r);
    assert!(
        e.contains("rear") && e.contains("1500") && e.contains("1530.000"),
        "{e}"
    );
}

#[test]
fn front_and_rear_swapped() {
    let (front, rear) = (example_text("front.toml"), example_text("suspension.toml"));
    // The files named the wrong way round: their axles say so.
    let swapped = edit(
        &edit(
            &example_text("car.toml"),
            "front = \"front.toml\"",
            "front = \"suspension.toml\"",
        ),
        "rear = \"suspension.toml\"",
        "rear = \"front.toml\"",
    );
    let e = car_error(&swapped, &front, &rear);
    assert!(e.contains("axle"), "{e}");
    // And with the axles relabelled too: the front contact patch is behind the rear one.
    let f = edit(&front, "axle = \"front\"", "axle = \"rear\"");
    let r = edit(&rear, "axle = \"rear\"", "axle = \"front\"");
    let e = car_error(&swapped, &f, &r);
    assert!(e.contains("swapped") && e.contains("1530.0"), "{e}");
}

#[test]
fn a_zero_rack_ratio() {
    let car = edit(
        &example_text("car.toml"),
        "rack_ratio = 90.0 ",
        "rack_ratio = 0.0 ",
    );
    let e = car_error(
        &car,
        &example_text("front.toml"),
        &example_text("suspension.toml"),
    );
    assert!(e.contains("steering.rack_ratio"), "{e}");
}

#[test]
fn a_missing_corner_file() {
    for (key, line) in [
        ("front", "front = \"front.toml\""),
        ("rear", "rear = \"suspension.toml\""),
    ] {
        let car = edit(
            &example_text("car.toml"),
            line,
            &format!("{key} = \"no-such-corner.toml\""),
        );
        let e = car_error(
            &car,
            &example_text("front.toml"),
            &example_text("suspension.toml"),
        );
        assert!(e.contains("no-such-corner.toml") && e.contains(key), "{e}");
    }
}
