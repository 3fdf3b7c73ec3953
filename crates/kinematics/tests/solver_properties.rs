//! Properties of the closed-form pose solver, checked against an independent Newton solver
//! (`support/newton.rs`) over random perturbations of the VulpesR rear corner.
//!
//! Run with `-- --nocapture` to see the largest disagreement between the two solvers, and with
//! `PROPTEST_CASES=10000` for a longer search.

mod support {
    pub mod newton;
}

use hardpoint_kinematics::{
    Corner, Frame, Hardpoint, Hardpoints, Point, Pose, PoseError, Side, Suspension, TravelAt,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestCaseResult, TestRunner};
use std::cell::Cell;
use support::newton::{NewtonCorner, newton_pose, newton_pose_wheel_centre};

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/vulpes-r/suspension.toml"
);

/// Link lengths, upright rigidity and reproduction of the reference (mm).
const GEOMETRY_TOL: f64 = 1e-9;
/// Agreement of the library and the Newton solver (mm).
const AGREE_TOL: f64 = 1e-8;
/// Distance from the reach limit (mm of travel and of rack) inside which the library's
/// success must be matched by the Newton solver's.
const REACH_MARGIN: f64 = 2.0;

fn vulpes() -> Suspension {
    Suspension::load(EXAMPLE).expect("the example loads")
}

/// `cases` per property, or `PROPTEST_CASES` if set (for a longer search).
fn config(cases: u32) -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(cases),
        max_global_rejects: 10 * cases,
        failure_persistence: None,
        ..Config::default()
    }
}

/// Runs a property with proptest's runner (so the caller can report statistics afterwards).
fn run<S: Strategy>(name: &str, cases: u32, strategy: S, test: impl Fn(S::Value) -> TestCaseResult)
where
    S::Value: std::fmt::Debug,
{
    let mut runner = TestRunner::new(config(cases));
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{name}: {e}");
    }
}

/// Random offsets of ±10 mm on every coordinate of every hardpoint.
fn perturbation() -> impl Strategy<Value = [[f64; 3]; 10]> {
    prop::array::uniform10(prop::array::uniform3(-10.0f64..10.0))
}

/// The VulpesR corner-frame hardpoints moved by `d`, and its corner (rejecting the case if
/// the library refuses the geometry).
fn perturbed(
    base: &Hardpoints,
    radius: f64,
    d: &[[f64; 3]; 10],
) -> Result<(Hardpoints, Corner), TestCaseError> {
    let mut hp = *base;
    for (p, d) in hp.0.iter_mut().zip(d) {
        *p += Point::from(*d);
    }
    match Corner::new(&hp, Side::Left, radius) {
        Ok(c) => Ok((hp, c)),
        Err(e) => Err(TestCaseError::reject(format!("geometry refused: {e}"))),
    }
}

fn p3(a: &[f64; 3]) -> Point {
    Point::from(*a)
}

/// LCA3, UCA3, TR2, WCN, SPN, CP of a library pose.
fn six(p: &Pose) -> [[f64; 3]; 6] {
    [p.lca3, p.uca3, p.tr2, p.wcn, p.spn, p.cp].map(|q| [q.x, q.y, q.z])
}

const NAMES: [&str; 6] = ["LCA3", "UCA3", "TR2", "WCN", "SPN", "CP"];

/// Largest point distance between two six-point poses, and which point it is.
fn max_diff(a: &[[f64; 3]; 6], b: &[[f64; 3]; 6]) -> (f64, &'static str) {
    (0..6)
        .map(|i| ((p3(&a[i]) - p3(&b[i])).norm(), NAMES[i]))
        .fold((0.0, NAMES[0]), |m, x| if x.0 > m.0 { x } else { m })
}

/// The nine constraint equations and the ten pairwise upright distances of a pose hold to
/// [`GEOMETRY_TOL`].
fn check_geometry(
    who: &str,
    hp: &Hardpoints,
    pose: &[[f64; 3]; 6],
    lca3_travel: f64,
    rack_outboard: f64,
) -> TestCaseResult {
    use Hardpoint::*;
    let d = |a: Point, b: Point| (a - b).norm();
    let [l, u, t, w, s, _] = pose.map(|q| p3(&q));
    let tr1 = hp[Tr1] + Point::new(0.0, rack_outboard, 0.0);
    let links = [
        ("LCA3-LCA1", d(l, hp[Lca1]) - d(hp[Lca3], hp[Lca1])),
        ("LCA3-LCA2", d(l, hp[Lca2]) - d(hp[Lca3], hp[Lca2])),
        ("LCA3 height", l.z - (hp[Lca3].z + lca3_travel)),
        ("UCA3-UCA1", d(u, hp[Uca1]) - d(hp[Uca3], hp[Uca1])),
        ("UCA3-UCA2", d(u, hp[Uca2]) - d(hp[Uca3], hp[Uca2])),
        ("UCA3-LCA3", d(u, l) - d(hp[Uca3], hp[Lca3])),
        ("TR2-TR1'", d(t, tr1) - d(hp[Tr2], hp[Tr1])),
        ("TR2-LCA3", d(t, l) - d(hp[Tr2], hp[Lca3])),
        ("TR2-UCA3", d(t, u) - d(hp[Tr2], hp[Uca3])),
    ];
    for (what, r) in links {
        prop_assert!(r.abs() <= GEOMETRY_TOL, "{who}: {what} off by {r:e} mm");
    }
    let now = [l, u, t, w, s];
    let refs = [Lca3, Uca3, Tr2, Wcn, Spn];
    for i in 0..5 {
        for j in i + 1..5 {
            let r = d(now[i], now[j]) - d(hp[refs[i]], hp[refs[j]]);
            prop_assert!(
                r.abs() <= GEOMETRY_TOL,
                "{who}: upright distance {}-{} off by {r:e} mm",
                refs[i],
                refs[j]
            );
        }
    }
    Ok(())
}

/// The library assembles (travel at LCA3) everywhere within `m` mm, in travel and in steer,
/// of the straight path from `(t0, s0)` to `(t1, s1)`.
fn library_ok_near_path(
    corner: &Corner,
    (t0, s0): (f64, f64),
    (t1, s1): (f64, f64),
    m: f64,
) -> bool {
    let n = ((t1 - t0).abs().max((s1 - s0).abs()).ceil() as usize).max(1);
    (0..=n).all(|k| {
        let f = k as f64 / n as f64;
        let (t, s) = (t0 + f * (t1 - t0), s0 + f * (s1 - s0));
        [-m, 0.0, m].iter().all(|dt| {
            [-m, 0.0, m]
                .iter()
                .all(|ds| corner.solve(t + dt, s + ds, TravelAt::Lca3).is_ok())
        })
    })
}

/// Tracks the largest value seen.
struct Max(Cell<(f64, String)>);

impl Max {
    fn new() -> Self {
        Max(Cell::new((0.0, String::new())))
    }
    fn see(&self, v: f64, what: impl FnOnce() -> String) {
        let cur = self.0.take();
        self.0.set(if v > cur.0 { (v, what()) } else { cur });
    }
    fn get(&self) -> (f64, String) {
        let v = self.0.take();
        self.0.set(v.clone());
        v
    }
}

#[test]
fn library_agrees_with_newton_at_lca3_travel() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let worst = Max::new();
    let (both, neither, lib_only) = (Cell::new(0), Cell::new(0), Cell::new(0));
    run(
        "LCA3 travel",
        256,
        (perturbation(), -40.0f64..40.0, -15.0f64..15.0),
        |(d, t, steer)| {
            let (hp, corner) = perturbed(&base, r, &d)?;
            let rack = corner.rack_outboard(steer);
            prop_assert_eq!(
                rack,
                -steer,
                "a left corner's rack moves inboard for steer > 0"
            );
            let lib = corner.solve(t, steer, TravelAt::Lca3);
            let new = newton_pose(&hp.to_arrays(), r, t, rack);
            match (lib, new) {
                (Ok(p), Some(q)) => {
                    both.set(both.get() + 1);
                    prop_assert_eq!(p.lca3_travel, t);
                    prop_assert_eq!(p.rack_outboard, rack);
                    prop_assert_eq!(p.tr1, hp[Hardpoint::Tr1] + Point::new(0.0, rack, 0.0));
                    check_geometry("library", &hp, &six(&p), t, rack)?;
                    check_geometry("newton", &hp, &q, t, rack)?;
                    let (e, at) = max_diff(&six(&p), &q);
                    worst.see(e, || format!("{at} at travel {t}, steer {steer}"));
                    prop_assert!(
                        e <= AGREE_TOL,
                        "{at} differs by {e:e} mm:\nlibrary {:?}\nnewton  {:?}",
                        six(&p),
                        q
                    );
                }
                (Err(e), Some(q)) => {
                    prop_assert!(false, "Newton assembles ({q:?}) but the library says: {e}");
                }
                (Ok(p), None) => {
                    lib_only.set(lib_only.get() + 1);
                    prop_assert!(
                        !library_ok_near_path(&corner, (0.0, 0.0), (t, steer), REACH_MARGIN),
                        "the library assembles ({:?}) well inside its reach, Newton does not",
                        six(&p)
                    );
                }
                (Err(_), None) => neither.set(neither.get() + 1),
            }
            Ok(())
        },
    );
    let (e, at) = worst.get();
    eprintln!(
        "LCA3 travel: max |library - newton| = {e:.3e} mm ({at}); both assemble {}, neither {}, library only (near reach limit) {}",
        both.get(),
        neither.get(),
        lib_only.get()
    );
}

#[test]
fn library_agrees_with_newton_at_wheel_centre_travel() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let worst = Max::new();
    let (both, neither, lib_only) = (Cell::new(0), Cell::new(0), Cell::new(0));
    run(
        "wheel-centre travel",
        256,
        (perturbation(), -40.0f64..40.0, -15.0f64..15.0),
        |(d, travel, steer)| {
            let (hp, corner) = perturbed(&base, r, &d)?;
            let rack = corner.rack_outboard(steer);
            let wcn_z = hp[Hardpoint::Wcn].z;
            let lib = corner.solve(travel, steer, TravelAt::WheelCentre);
            let new = newton_pose_wheel_centre(&hp.to_arrays(), r, travel, rack);
            match (lib, new) {
                (Ok(p), Some((q, t_newton))) => {
                    both.set(both.get() + 1);
                    let dz = p.wcn.z - wcn_z - travel;
                    prop_assert!(dz.abs() <= GEOMETRY_TOL, "library WCN travel off by {dz:e}");
                    let dz = q[3][2] - wcn_z - travel;
                    prop_assert!(dz.abs() <= GEOMETRY_TOL, "newton WCN travel off by {dz:e}");
                    check_geometry("library", &hp, &six(&p), p.lca3_travel, rack)?;
                    check_geometry("newton", &hp, &q, t_newton, rack)?;
                    let (e, at) = max_diff(&six(&p), &q);
                    worst.see(e, || format!("{at} at travel {travel}, steer {steer}"));
                    prop_assert!(
                        e <= AGREE_TOL,
                        "{at} differs by {e:e} mm (LCA3 travel {} vs {t_newton}):\nlibrary {:?}\nnewton  {:?}",
                        p.lca3_travel,
                        six(&p),
                        q
                    );
                }
                (Err(e), Some((q, _))) => {
                    prop_assert!(false, "Newton assembles ({q:?}) but the library says: {e}");
                }
                (Ok(p), None) => {
                    lib_only.set(lib_only.get() + 1);
                    let m = REACH_MARGIN;
                    let inside = library_ok_near_path(&corner, (0.0, 0.0), (0.0, steer), m)
                        && library_ok_near_path(&corner, (0.0, steer), (p.lca3_travel, steer), m)
                        && [-m, 0.0, m].iter().all(|dt| {
                            [-m, 0.0, m].iter().all(|ds| {
                                corner
                                    .solve(travel + dt, steer + ds, TravelAt::WheelCentre)
                                    .is_ok()
                            })
                        });
                    prop_assert!(
                        !inside,
                        "the library assembles ({:?}) well inside its reach, Newton does not",
                        six(&p)
                    );
                }
                (Err(_), None) => neither.set(neither.get() + 1),
            }
            Ok(())
        },
    );
    let (e, at) = worst.get();
    eprintln!(
        "wheel-centre travel: max |library - newton| = {e:.3e} mm ({at}); both assemble {}, neither {}, library only (near reach limit) {}",
        both.get(),
        neither.get(),
        lib_only.get()
    );
}

#[test]
fn reference_position_is_reproduced() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    run("reference", 256, perturbation(), |d| {
        use Hardpoint::*;
        let (hp, corner) = perturbed(&base, r, &d)?;
        let want = [Lca3, Uca3, Tr2, Wcn, Spn].map(|h| hp[h]);
        let cp_ref = corner.reference_pose().cp;
        for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
            let p = corner
                .solve(0.0, 0.0, at)
                .map_err(|e| TestCaseError::fail(format!("{at}: {e}")))?;
            let got = [p.lca3, p.uca3, p.tr2, p.wcn, p.spn];
            for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                let e = (g - w).norm();
                prop_assert!(e <= GEOMETRY_TOL, "{at}: {} moved by {e:e}", NAMES[i]);
            }
            prop_assert!((p.tr1 - hp[Tr1]).norm() <= GEOMETRY_TOL);
            prop_assert!((p.cp - cp_ref).norm() <= GEOMETRY_TOL);
        }
        let q = newton_pose(&hp.to_arrays(), r, 0.0, 0.0).expect("the reference assembles");
        for (i, w) in want.iter().enumerate() {
            let e = (p3(&q[i]) - w).norm();
            prop_assert!(e <= GEOMETRY_TOL, "newton: {} moved by {e:e}", NAMES[i]);
        }
        let e = (p3(&q[5]) - cp_ref).norm();
        prop_assert!(
            e <= AGREE_TOL,
            "reference contact patch: library {cp_ref:?}, newton {:?}",
            q[5]
        );
        Ok(())
    });
}

#[test]
fn travel_sweep_never_flips_branch() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    // Largest movement of any point per 1 mm of LCA3 travel, and largest change of that
    // movement between consecutive steps (mm). VulpesR-like corners move ~1 mm/mm with a
    // curvature of ~1e-2 mm/mm²; the other assembly branch is tens of mm away.
    const STEP_BOUND: f64 = 3.0;
    const CURVATURE_BOUND: f64 = 0.25;
    let worst_step = Max::new();
    let worst_curv = Max::new();
    let worst_diff = Max::new();
    run(
        "sweep",
        128,
        (perturbation(), -15.0f64..15.0),
        |(d, steer)| {
            let (hp, corner) = perturbed(&base, r, &d)?;
            let newton = NewtonCorner::new(&hp.to_arrays(), r);
            let rack = corner.rack_outboard(steer);
            let start = corner
                .solve(0.0, steer, TravelAt::Lca3)
                .map_err(|_| TestCaseError::reject("does not steer that far"))?;
            let newton_start = newton.solve(0.0, rack);
            for dir in [1.0, -1.0] {
                let mut prev = six(&start);
                let mut prev_step: Option<[Point; 6]> = None;
                let mut state = newton_start;
                for k in 1..=40 {
                    let t = dir * k as f64;
                    let Ok(p) = corner.solve(t, steer, TravelAt::Lca3) else {
                        break;
                    };
                    let now = six(&p);
                    let step: [Point; 6] = std::array::from_fn(|i| p3(&now[i]) - p3(&prev[i]));
                    for (i, s) in step.iter().enumerate() {
                        worst_step.see(s.norm(), || format!("{} at travel {t}", NAMES[i]));
                        prop_assert!(
                            s.norm() <= STEP_BOUND,
                            "{} jumps by {} mm from travel {} to {t}",
                            NAMES[i],
                            s.norm(),
                            t - dir
                        );
                        if let Some(ps) = &prev_step {
                            let c = (s - ps[i]).norm();
                            worst_curv.see(c, || format!("{} at travel {t}", NAMES[i]));
                            prop_assert!(
                                c <= CURVATURE_BOUND,
                                "{} changes direction abruptly at travel {t}: step {s:?} after {:?}",
                                NAMES[i],
                                ps[i]
                            );
                        }
                    }
                    // The Newton solver, continued from the previous sweep position, stays on the
                    // branch continuous with the reference: the library must be there too.
                    if let Some(s) = state {
                        state = newton.track(&s, t, rack);
                        match state {
                            Some(s) => {
                                let (e, at) = max_diff(&now, &newton.pose(&s));
                                worst_diff.see(e, || format!("{at} at travel {t}, steer {steer}"));
                                prop_assert!(
                                    e <= AGREE_TOL,
                                    "{at} differs from Newton by {e:e} at travel {t}"
                                );
                            }
                            None => prop_assert!(
                                !library_ok_near_path(
                                    &corner,
                                    (t, steer),
                                    (t, steer),
                                    REACH_MARGIN
                                ),
                                "Newton loses the branch at travel {t}, well inside the library's reach"
                            ),
                        }
                    }
                    prev = now;
                    prev_step = Some(step);
                }
            }
            Ok(())
        },
    );
    eprintln!(
        "sweep: max step {:.4} mm ({}), max step change {:.4} mm ({}), max |library - newton| {:.3e} mm ({})",
        worst_step.get().0,
        worst_step.get().1,
        worst_curv.get().0,
        worst_curv.get().1,
        worst_diff.get().0,
        worst_diff.get().1
    );
}

/// The example file's text with another frame and the hardpoints mapped by `f`.
fn rewrite(text: &str, frame: Frame, f: impl Fn([f64; 3]) -> [f64; 3]) -> String {
    let mut out = String::new();
    let mut section = "";
    let mut points = 0;
    for line in text.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with('[') {
            section = trimmed;
        } else if section.is_empty() && trimmed.starts_with("frame") {
            out.push_str(&format!("frame = \"{}\"\n", frame.name()));
            continue;
        } else if section.starts_with("[hardpoints]")
            && let Some((key, rest)) = line.split_once('=')
            && let Some((array, comment)) = rest
                .trim_start()
                .strip_prefix('[')
                .and_then(|r| r.split_once(']'))
        {
            let v: Vec<f64> = array
                .split(',')
                .map(|x| x.trim().parse().unwrap())
                .collect();
            let [x, y, z] = f([v[0], v[1], v[2]]);
            out.push_str(&format!("{key}= [{x:?}, {y:?}, {z:?}]{comment}\n"));
            points += 1;
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    assert_eq!(points, 10, "all ten hardpoints rewritten");
    out
}

fn bits(p: &Point) -> [u64; 3] {
    [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]
}

fn pose_bits(p: &Pose) -> Vec<u64> {
    let mut v: Vec<u64> = [p.lca3, p.uca3, p.tr1, p.tr2, p.wcn, p.spn, p.cp]
        .iter()
        .flat_map(bits)
        .collect();
    v.extend([p.lca3_travel.to_bits(), p.rack_outboard.to_bits()]);
    v
}

fn error_kind(e: &PoseError) -> String {
    match e {
        PoseError::Unreachable { joint, travel, .. } => {
            format!("unreachable {joint:?} at {travel}")
        }
        // Other errors carry the (mirrored) steer: compare the kind only.
        other => format!("{:?}", std::mem::discriminant(other)),
    }
}

#[test]
fn frames_and_sides_give_identical_corner_poses() {
    let text = std::fs::read_to_string(EXAMPLE).unwrap();
    let sae = Suspension::from_toml_str(&text, "sae").unwrap();
    assert_eq!(sae.frame, Frame::Sae);
    assert_eq!(sae.side().unwrap(), Side::Left);
    // Conversions of SAE file coordinates; the mirror image of the corner is y -> -y (SAE).
    type Map = fn([f64; 3]) -> [f64; 3];
    let to: [(Frame, Map); 3] = [
        (Frame::Sae, |p| p),
        (Frame::Iso, |[x, y, z]| [x, -y, -z]),
        (Frame::Lotus, |[x, y, z]| [-x, y, -z]),
    ];
    let mirror = |[x, y, z]: [f64; 3]| [x, -y, z];
    let mut variants = Vec::new();
    for (frame, conv) in to {
        for side in [Side::Left, Side::Right] {
            let map = move |p: [f64; 3]| {
                if side == Side::Right {
                    conv(mirror(p))
                } else {
                    conv(p)
                }
            };
            let s = Suspension::from_toml_str(&rewrite(&text, frame, map), "variant").unwrap();
            assert_eq!(s.frame, frame);
            assert_eq!(s.side().unwrap(), side, "{frame} {side}");
            let c = s.corner().unwrap();
            assert_eq!(c.side(), side);
            let cb: Vec<_> = s
                .corner_hardpoints()
                .unwrap()
                .0
                .iter()
                .flat_map(bits)
                .collect();
            let sb: Vec<_> = sae
                .corner_hardpoints()
                .unwrap()
                .0
                .iter()
                .flat_map(bits)
                .collect();
            assert_eq!(cb, sb, "{frame} {side}: corner-frame hardpoints differ");
            variants.push((frame, side, s, c, map));
        }
    }
    let sae_corner = sae.corner().unwrap();
    let sae_tr1_y = sae.hardpoints[Hardpoint::Tr1].y;
    run(
        "frames",
        256,
        (-40.0f64..40.0, -15.0f64..15.0, prop::bool::ANY),
        |(t, steer, at_wc)| {
            let at = if at_wc {
                TravelAt::WheelCentre
            } else {
                TravelAt::Lca3
            };
            let want = sae_corner.solve(t, steer, at);
            if let Ok(p) = &want {
                // Rack towards the vehicle's right moves the left corner's TR1 towards SAE +y.
                let dy = sae.to_file_frame(&p.tr1).y - sae_tr1_y;
                prop_assert!(
                    (dy - steer).abs() <= 1e-12,
                    "TR1 moved {dy} for steer {steer}"
                );
            }
            for (frame, side, s, c, map) in &variants {
                // Rack towards the vehicle's right is inboard for the left corner, outboard for
                // the right one: the right corner at -steer is the mirror image.
                let s_in = if *side == Side::Right { -steer } else { steer };
                let got = c.solve(t, s_in, at);
                match (&want, &got) {
                    (Ok(w), Ok(g)) => {
                        prop_assert_eq!(
                            pose_bits(w),
                            pose_bits(g),
                            "{} {}: corner-frame pose",
                            frame,
                            side
                        );
                        for (wp, gp) in [w.lca3, w.uca3, w.tr1, w.tr2, w.wcn, w.spn, w.cp]
                            .iter()
                            .zip([g.lca3, g.uca3, g.tr1, g.tr2, g.wcn, g.spn, g.cp])
                        {
                            let ws = sae.to_file_frame(wp);
                            let expect = Point::from(map([ws.x, ws.y, ws.z]));
                            prop_assert_eq!(
                                bits(&s.to_file_frame(&gp)),
                                bits(&expect),
                                "{} {}: file frame",
                                frame,
                                side
                            );
                        }
                        if *frame == Frame::Sae && *side == Side::Right {
                            let dy = s.to_file_frame(&g.tr1).y - s.hardpoints[Hardpoint::Tr1].y;
                            prop_assert!(
                                (dy - s_in).abs() <= 1e-12,
                                "right corner: TR1 moved {dy} (SAE y, right) for steer {s_in}"
                            );
                        }
                    }
                    (Err(a), Err(b)) => prop_assert_eq!(error_kind(a), error_kind(b)),
                    _ => prop_assert!(false, "{frame} {side}: {want:?} vs {got:?}"),
                }
            }
            Ok(())
        },
    );
}

/// Whether the wheel-centre height is strictly monotonic in LCA3 travel (library, 0.5 mm
/// samples) from the reference to the end of the lower arm's range (or of the assembly) in the
/// direction of `travel`.
fn wheel_centre_monotonic(corner: &Corner, steer: f64, travel: f64) -> bool {
    let (lo, hi) = corner.lca3_travel_range();
    let end = if travel >= 0.0 { hi } else { lo };
    let n = ((end.abs() / 0.5).ceil() as usize).max(1);
    let mut prev: Option<f64> = None;
    let mut trend = 0.0;
    for k in 0..=n {
        let t = end * k as f64 / n as f64;
        let Ok(p) = corner.solve(t, steer, TravelAt::Lca3) else {
            break;
        };
        if let Some(z) = prev {
            let d = (p.wcn.z - z).signum();
            if trend == 0.0 {
                trend = d;
            } else if d != trend {
                return false;
            }
        }
        prev = Some(p.wcn.z);
    }
    true
}

/// Far beyond the usual travel and steer, up to and past the reach limits (the lower arm
/// tops out near ±190 mm of LCA3 travel, the tie rod near 50 mm of rack towards the right):
/// the library and the Newton solver must agree on where the corner assembles, and on the
/// pose wherever both assemble.
#[test]
fn reach_limits_agree() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let worst = Max::new();
    let worst_inside = Max::new();
    let worst_root = Max::new();
    let counts: [Cell<u32>; 4] = Default::default();
    run(
        "reach limits",
        256,
        (
            perturbation(),
            -230.0f64..230.0,
            -70.0f64..70.0,
            prop::bool::ANY,
        ),
        |(d, travel, steer, at_wc)| {
            let (hp, corner) = perturbed(&base, r, &d)?;
            let rack = corner.rack_outboard(steer);
            let (lib, new) = if at_wc {
                (
                    corner.solve(travel, steer, TravelAt::WheelCentre),
                    newton_pose_wheel_centre(&hp.to_arrays(), r, travel, rack),
                )
            } else {
                (
                    corner.solve(travel, steer, TravelAt::Lca3),
                    newton_pose(&hp.to_arrays(), r, travel, rack).map(|q| (q, travel)),
                )
            };
            let count = |i: usize| counts[i].set(counts[i].get() + 1);
            match (lib, new) {
                (Ok(p), Some((q, t_newton))) => {
                    count(0);
                    check_geometry("library", &hp, &six(&p), p.lca3_travel, rack)?;
                    check_geometry("newton", &hp, &q, t_newton, rack)?;
                    if at_wc {
                        let z0 = hp[Hardpoint::Wcn].z;
                        let dz = p.wcn.z - z0 - travel;
                        prop_assert!(dz.abs() <= GEOMETRY_TOL, "library WCN travel off by {dz:e}");
                        let dz = q[3][2] - z0 - travel;
                        prop_assert!(dz.abs() <= GEOMETRY_TOL, "newton WCN travel off by {dz:e}");
                    }
                    let inside =
                        library_ok_near_path(&corner, (0.0, 0.0), (0.0, steer), REACH_MARGIN)
                            && library_ok_near_path(
                                &corner,
                                (0.0, steer),
                                (p.lca3_travel, steer),
                                REACH_MARGIN,
                            );
                    // The kinematics are compared at the library's own LCA3 travel. For
                    // wheel-centre travel the two root finds stop at slightly different LCA3
                    // travels: both meet the wheel-centre height to 1e-9 mm, but near the top
                    // of the lower arm's arc the wheel centre hardly rises with LCA3, so that
                    // is several 1e-9 mm of LCA3 travel and up to ~1e-7 mm at the joints.
                    let same_t = if at_wc {
                        let Some(q) = newton_pose(&hp.to_arrays(), r, p.lca3_travel, rack) else {
                            prop_assert!(
                                !inside,
                                "Newton does not assemble at the library's LCA3 travel {}",
                                p.lca3_travel
                            );
                            return Ok(());
                        };
                        q
                    } else {
                        q
                    };
                    let (e, at) = max_diff(&six(&p), &same_t);
                    let what =
                        || format!("{at} at travel {travel}, steer {steer}, wheel centre {at_wc}");
                    worst.see(e, what);
                    if inside {
                        worst_inside.see(e, what);
                    }
                    // Close to a fold the closed form loses digits (a square root of a small
                    // discriminant): agreement is required to full precision only inside.
                    let tol = if inside { AGREE_TOL } else { 1e-5 };
                    prop_assert!(
                        e <= tol,
                        "{at} differs by {e:e} mm at LCA3 travel {}:\nlibrary {:?}\nnewton  {:?}",
                        p.lca3_travel,
                        six(&p),
                        same_t
                    );
                    // Both wheel-centre solves found the same root.
                    let (e, at) = max_diff(&six(&p), &q);
                    if at_wc {
                        worst_root.see(e, || {
                            format!("{at} at wheel-centre travel {travel}, steer {steer}")
                        });
                    }
                    if e > 1e-6 {
                        prop_assert!(
                            !wheel_centre_monotonic(&corner, steer, travel),
                            "different wheel-centre roots: {at} differs by {e:e} mm (LCA3 travel {} vs {t_newton})",
                            p.lca3_travel
                        );
                        count(3);
                    }
                }
                (Err(e), Some((q, _))) => {
                    prop_assert!(false, "Newton assembles ({q:?}) but the library says: {e}");
                }
                (Ok(p), None) => {
                    count(1);
                    let m = REACH_MARGIN;
                    let inside = library_ok_near_path(&corner, (0.0, 0.0), (0.0, steer), m)
                        && library_ok_near_path(&corner, (0.0, steer), (p.lca3_travel, steer), m);
                    prop_assert!(
                        !inside,
                        "the library assembles ({:?}, LCA3 travel {}) well inside its reach, Newton does not",
                        six(&p),
                        p.lca3_travel
                    );
                }
                (Err(_), None) => count(2),
            }
            Ok(())
        },
    );
    eprintln!(
        "reach limits: max |library - newton| = {:.3e} mm ({}), {:.3e} mm at least {REACH_MARGIN} mm inside the reach ({}); both assemble {}, library only (near the limit) {}, neither {}",
        worst.get().0,
        worst.get().1,
        worst_inside.get().0,
        worst_inside.get().1,
        counts[0].get(),
        counts[1].get(),
        counts[2].get()
    );
    eprintln!(
        "reach limits: wheel-centre height not monotonic in LCA3 travel and the solvers found different roots or only Newton one: {}",
        counts[3].get()
    );
    eprintln!(
        "reach limits: max |library - newton| at wheel-centre travel, each solver's own root: {:.3e} mm ({})",
        worst_root.get().0,
        worst_root.get().1
    );
}

/// A reachable wheel-centre travel the library reports as unreachable.
///
/// For this corner (VulpesR perturbed by a few mm) at steer 43.59 mm the wheel-centre height
/// rises with LCA3 travel up to 166.29 mm at LCA3 travel ~160 mm, then falls as the lower arm
/// tops out (range end 164.23 mm). The requested 164.697 mm is met on the rising side at LCA3
/// travel 157.0036 mm: the Newton solver finds it, and the library's own LCA3 solve confirms
/// it. The library's secant starts with the reference motion ratio (1.0446), jumps to LCA3
/// travel 161.75 mm, already past the peak, where the wheel centre is 0.03 mm short of the
/// target; it keeps the positive slope and walks to the end of the arm's range, then reports
/// `WheelCentreTravel` ("the wheel centre cannot move that far").
///
/// Regression test: the library now accepts a secant root only where the height still rises
/// through it, and otherwise brackets the first crossing by marching from the reference.
#[test]
fn wheel_centre_travel_near_its_peak() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let d = [
        [0.0, -2.3658234415631703, 6.039431796341699],
        [0.0, 6.55692631782331, -6.107022269022803],
        [6.973185074769593, -5.399683408876011, 8.814303760026636],
        [0.0, 0.0, 0.0],
        [0.0, -7.88825100894903, 6.7226683197568935],
        [0.0, 0.9205443314471442, 0.0],
        [0.0, 0.0, 0.0],
        [0.0, -6.329708590772819, 3.079500366888919],
        [0.0, 8.621233568733551, 0.0],
        [0.0, 0.0, 0.0],
    ];
    let (hp, corner) = perturbed(&base, r, &d).unwrap();
    let (travel, steer) = (164.69706645942105, 43.59120776675446);
    let rack = corner.rack_outboard(steer);
    let (_, t) = newton_pose_wheel_centre(&hp.to_arrays(), r, travel, rack).unwrap();
    assert!((t - 157.0036).abs() < 1e-3, "{t}");
    let at_t = corner.solve(t, steer, TravelAt::Lca3).unwrap();
    assert!((at_t.wcn.z - hp[Hardpoint::Wcn].z - travel).abs() <= 1e-9);
    let p = corner
        .solve(travel, steer, TravelAt::WheelCentre)
        .expect("the travel is reachable");
    assert!((p.lca3_travel - t).abs() < 1e-6);
}

/// Checks a wheel-centre travel `travel` at `steer` that the corner `d` (VulpesR perturbed)
/// meets just below a peak of the wheel-centre height: the Newton solver's heights at the
/// LCA3 travels of `samples` lie above the target or not as given (the peak between them),
/// both solvers find the first crossing, near LCA3 travel `first` (to 1e-3 mm), at the
/// requested height, and the Newton solver's LCA3 solve confirms the library's pose. Returns
/// the corner for further checks.
fn assert_first_crossing_below_a_peak(
    d: &[[f64; 3]; 10],
    travel: f64,
    steer: f64,
    samples: [(f64, bool); 3],
    first: f64,
) -> Corner {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let (hp, corner) = perturbed(&base, r, d).unwrap();
    let (hp3, rack, z0) = (
        hp.to_arrays(),
        corner.rack_outboard(steer),
        hp[Hardpoint::Wcn].z,
    );
    for (t, above) in samples {
        let q = newton_pose(&hp3, r, t, rack).unwrap();
        assert_eq!(q[3][2] - z0 > travel, above, "LCA3 travel {t}");
    }
    let (q, t) = newton_pose_wheel_centre(&hp3, r, travel, rack)
        .expect("the Newton solver finds the crossing below the peak");
    assert!((t - first).abs() < 1e-3, "{t}");
    assert!((q[3][2] - z0 - travel).abs() <= GEOMETRY_TOL);
    let p = corner
        .solve(travel, steer, TravelAt::WheelCentre)
        .expect("the travel is reachable");
    assert!((p.lca3_travel - t).abs() < 1e-6, "{} vs {t}", p.lca3_travel);
    assert!((p.wcn.z - z0 - travel).abs() <= GEOMETRY_TOL);
    let at_lib = newton_pose(&hp3, r, p.lca3_travel, rack).unwrap();
    let (e, at) = max_diff(&six(&p), &at_lib);
    assert!(e <= AGREE_TOL, "{at} differs by {e:e} mm");
    corner
}

/// A wheel-centre travel just below the peak of the wheel centre's rise, which the test's
/// own solver used to miss.
///
/// For this corner (VulpesR perturbed by a few mm) at steer −50.56 mm the wheel-centre height
/// rises with LCA3 travel to ~165.2752 mm near LCA3 travel 173 mm and then falls. The requested
/// 165.27412 mm is met twice, at LCA3 travel 172.8712 mm and a few tenths of a millimetre
/// later. The Newton solver's scan, in 2 mm steps, went from 172 mm (0.063 mm short) to
/// 174 mm (0.074 mm short) with no sign change, walked on to the end of the arm's range and
/// found nothing, while the library gave the first crossing: `reach_limits_agree` failed once
/// in CI with "the library assembles ... well inside its reach, Newton does not".
///
/// Regression test: the scan now also reads the height's slope and looks for the extremum
/// where the height stops approaching the target. Both solvers now give the first crossing,
/// and the Newton solver's LCA3 solve confirms the library's pose.
#[test]
fn wheel_centre_travel_just_below_its_peak() {
    let d = [
        [-4.6268322026776465, -2.4752976857893274, 8.315285189006802],
        [-5.02194922633388, 8.625072926696934, 5.120608583884671],
        [0.0, -4.084348059361748, -6.871198836901884],
        [0.0, 0.7932706272666338, 7.262563658275803],
        [-8.508868688165936, 0.2836309006096203, -5.327728036043604],
        [-7.1017113451505836, 2.219096299298547, -8.501815179407732],
        [3.834699048771879, -1.9870335709273086, -6.412679352110038],
        [-6.951125663076684, 4.653434137499237, -6.209820934391144],
        [5.888379496092425, -6.126926687236174, -6.826749161215541],
        [0.0, 0.0, 0.0],
    ];
    // The height at 172 and 174 mm of LCA3 travel is below the target, and above it at 173.
    let samples = [(172.0, false), (173.0, true), (174.0, false)];
    assert_first_crossing_below_a_peak(
        &d,
        165.27412031341152,
        -50.56480013469908,
        samples,
        172.8712,
    );
}

/// A reachable wheel-centre travel the library reported as unreachable: its march stepped
/// over a narrow peak.
///
/// For this corner (VulpesR perturbed by a few mm) at steer −63.37 mm the wheel-centre height
/// peaks ~0.065 mm above the requested 168.2284 mm, between LCA3 travels 161.82 mm and
/// ~163.05 mm, and the lower arm's range ends at ~168.4 mm. The secant path does not converge
/// on the rising side; the march, in 64 steps of ~2.6 mm over the range, saw only heights
/// below the target and returned "the lower arm cannot lift the ball joint that far". Found by
/// `reach_limits_agree` with `PROPTEST_CASES=60000`.
///
/// Regression test: the march now also reads the height's slope at each sample and looks for
/// the extremum where the height stops approaching the target.
#[test]
fn wheel_centre_travel_below_a_narrow_peak() {
    let d = [
        [0.0, -6.230708865592448, 8.866055950633001],
        [4.262105348442419, 6.615236823249757, 1.5641867277231765],
        [0.0, -6.310726660164736, 9.459264285373065],
        [0.0, -3.447487930993336, 6.723531535161877],
        [0.0, 0.0, 5.315559372429559],
        [3.073111255425394, 2.9860868520200663, -0.9489885785221974],
        [0.0, -8.75587434338398, -1.4309109172701127],
        [0.0, 4.861710990801932, 0.7553676323627078],
        [-3.160266416605914, 6.65092768676569, 0.2965895452514192],
        [0.0, 0.0, 0.0],
    ];
    // Below the target at 161.5 and 163.5 mm of LCA3 travel, above it at 162.5 mm.
    let samples = [(161.5, false), (162.5, true), (163.5, false)];
    assert_first_crossing_below_a_peak(
        &d,
        168.2284491903818,
        -63.372241064188835,
        samples,
        161.8215,
    );
}

/// The same as [`wheel_centre_travel_below_a_narrow_peak`] with the peak at the very end of
/// the lower arm's range, where the slope cannot be probed ahead.
///
/// For this corner (VulpesR perturbed by a few mm, no steer) the wheel-centre height rises
/// to ~0.25 mm above the requested 169.0589 mm near LCA3 travel 160.5 mm and falls below it
/// again before the range ends (~161 mm): the march's last sample, at the end, was below the
/// target, and its slope probe ahead did not assemble. Found by `reach_limits_agree` with
/// `PROPTEST_CASES=60000`. The slope is now probed behind where it cannot be probed ahead.
#[test]
fn wheel_centre_travel_below_a_peak_at_the_end_of_the_range() {
    let d = [
        [-6.10392061748328, 8.96827675160834, -9.84586597223346],
        [0.0, 0.0, 9.218315115442827],
        [0.0, -8.474668157682759, 2.8022752745478536],
        [0.0, -7.83611471332867, 7.315415954449009],
        [0.0, -1.4934949093605712, 2.535606696846459],
        [0.0, 2.681259335765042, -9.232364233985534],
        [0.0, 0.0, 0.0],
        [0.0, 9.560764746183002, 0.0],
        [0.0, 9.064320435749226, 0.0],
        [0.0, 0.0, 0.0],
    ];
    let samples = [(160.0, false), (160.5, true), (161.0, false)];
    let corner = assert_first_crossing_below_a_peak(&d, 169.05892245684038, 0.0, samples, 160.1458);
    // The lower arm's range ends before 161.5 mm.
    assert!(corner.solve(161.5, 0.0, TravelAt::Lca3).is_err());
}

/// A pose past a gap where the corner does not assemble, which the test's own solver used to
/// reach on the other tie-rod branch.
///
/// For this corner (VulpesR perturbed by a few mm) the straight path from the reference to
/// LCA3 travel 132.12 mm and steer 69.94 mm leaves the tie rod's reach at steer ~64.6 mm
/// (travel ~122.1 mm) and comes back into it at ~65.2 mm, short of the end. The closed form
/// gives a pose at the end (where both branches exist; the library cannot know how a user got
/// there); the Newton
/// solver's 2 mm continuation steps jumped the gap and landed on the other branch, TR2 15 mm
/// away, and `reach_limits_agree` failed on the difference. Found with
/// `PROPTEST_CASES=60000`.
///
/// Regression test: a continuation step is now accepted only if two half steps reach the same
/// solution, so the Newton solver stops at the gap.
#[test]
fn newton_continuation_does_not_jump_a_gap() {
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let d = [
        [-3.7356210481124332, 1.3205068806649178, -7.440391958989103],
        [-7.709116207174132, 0.5883718958638999, 6.059988302254784],
        [-0.7341304282043752, 3.0957296078790866, 4.951183283043194],
        [3.8416936471807874, -5.590118388091246, -5.2299017479345755],
        [-2.5887880368789378, 0.5208797169351247, 4.2198598571042805],
        [4.674419131888874, 2.8650988032445452, 3.105214035550872],
        [-8.64567591989563, 6.8992507238878815, 7.87215481231914],
        [-1.5490504549371282, -9.524798253253936, -4.878879365438888],
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0],
    ];
    let (hp, corner) = perturbed(&base, r, &d).unwrap();
    let (travel, steer) = (132.12098207259876, 69.94398984992226);
    let rack = corner.rack_outboard(steer);
    let (hp3, f) = (hp.to_arrays(), travel / steer);
    // Along the straight path both solvers agree up to the gap; neither assembles in it.
    for s in [10.0, 40.0, 62.0] {
        let p = corner.solve(s * f, s, TravelAt::Lca3).unwrap();
        let q = newton_pose(&hp3, r, s * f, corner.rack_outboard(s)).unwrap();
        let (e, at) = max_diff(&six(&p), &q);
        assert!(e <= AGREE_TOL, "{at} differs by {e:e} mm at steer {s}");
    }
    let gap = 64.9;
    assert!(corner.solve(gap * f, gap, TravelAt::Lca3).is_err());
    assert!(newton_pose(&hp3, r, gap * f, corner.rack_outboard(gap)).is_none());
    // Past the gap the closed form assembles, the continuation does not.
    assert!(corner.solve(travel, steer, TravelAt::Lca3).is_ok());
    assert!(newton_pose(&hp3, r, travel, rack).is_none());
}

#[test]
fn vulpes_known_answers() {
    let susp = vulpes();
    let corner = susp.corner().unwrap();
    let hp = susp.corner_hardpoints().unwrap().to_arrays();
    // The droop value originally quoted for this test, (-2134.0834, -599.3000, -110.0), is
    // 9e-4 mm from what both solvers give and is not a position of the lower arm to that
    // precision: it changes |LCA3 - LCA1| by 7.8e-4 mm (both solvers keep it to 1e-13 mm). It
    // is presumably from a single-precision solver; the double-precision value is used here.
    let cases = [
        (30.0, [-2135.8344, -595.9133, -170.0000]),
        (-30.0, [-2134.0826, -599.2995, -110.0000]),
    ];
    for (t, want) in cases {
        let want = Point::from(want);
        let lib = susp.to_file_frame(&corner.solve(t, 0.0, TravelAt::Lca3).unwrap().lca3);
        assert!(
            (lib - want).norm() < 1e-4,
            "library at {t}: {lib:?}, want {want:?}"
        );
        let new = newton_pose(&hp, susp.wheel.radius, t, corner.rack_outboard(0.0)).unwrap();
        let new = susp.to_file_frame(&p3(&new[0]));
        assert!(
            (new - want).norm() < 1e-4,
            "newton at {t}: {new:?}, want {want:?}"
        );
    }
}

/// `CornerLanes` (the corner preparation written once for lanes) gives each lane bit for bit
/// what `Corner::new` (written for one corner, with its errors) gives: the reference contact
/// patch and spin axis and the solved poses; and it declines exactly where `Corner::new`
/// refuses one of the corners.
#[test]
fn corner_lanes_equal_single_corners() {
    use hardpoint_kinematics::CornerLanes;
    use hardpoint_simd::lanes::F64x2;
    let susp = vulpes();
    let base = susp.corner_hardpoints().unwrap();
    let r = susp.wheel.radius;
    let big = prop::array::uniform10(prop::array::uniform3(-60.0f64..60.0));
    let strategy = (perturbation(), big, -40.0f64..40.0, -15.0f64..15.0);
    run("corner lanes", 512, strategy, |(a, b, t, rack)| {
        let mut hp = [base, base];
        for (h, d) in hp.iter_mut().zip([&a, &b]) {
            for (p, d) in h.0.iter_mut().zip(d) {
                *p += Point::from(*d);
            }
        }
        let single = hp.map(|h| Corner::new(&h, Side::Left, r));
        let lanes = CornerLanes::<F64x2>::new(&hp, r);
        let (Ok(c0), Ok(c1), Some(lanes)) = (&single[0], &single[1], &lanes) else {
            prop_assert!(
                lanes.is_none() && single.iter().any(Result::is_err),
                "lanes {}, single {:?}",
                lanes.is_some(),
                single.iter().map(Result::is_ok).collect::<Vec<_>>()
            );
            return Ok(());
        };
        for (i, c) in [c0, c1].into_iter().enumerate() {
            let reference = c.reference_pose();
            prop_assert_eq!(bits(&lanes.reference_cp().get(i)), bits(&reference.cp));
            prop_assert_eq!(bits(&lanes.reference_axis().get(i)), bits(&reference.axis));
        }
        let (t2, rack2) = (F64x2::new([t, -t]), F64x2::new([rack, 0.5 * rack]));
        let got = lanes.solve_lca3(t2, rack2);
        let want = [
            c0.solve_lca3_lanes(t, rack).map(|p| p.get(0, t, rack)),
            c1.solve_lca3_lanes(-t, 0.5 * rack)
                .map(|p| p.get(0, -t, 0.5 * rack)),
        ];
        match (got, want) {
            (Ok(g), [Ok(w0), Ok(w1)]) => {
                prop_assert_eq!(pose_bits(&g.get(0, t, rack)), pose_bits(&w0));
                prop_assert_eq!(pose_bits(&g.get(1, -t, 0.5 * rack)), pose_bits(&w1));
            }
            (Err(_), w) => prop_assert!(w.iter().any(Result::is_err)),
            (Ok(_), w) => prop_assert!(false, "lanes assemble, single corners {w:?}"),
        }
        Ok(())
    });
}
