//! Rated loads of the end bearings (`[members.NAME] rated_load`): the factor against loads
//! worked by hand on the planar corner of `tests/planar.toml`, the worst case when the rating
//! governs, and bad values as errors naming the member and key.
//!
//! The planar corner's forces, worked in `tests/statics.rs` (`planar_corner_by_hand`), under
//! Fz = 1000 N at the contact patch: the lower pivots' reactions (±55, −165, 250) N
//! (|R| = √92750; LCA_front's axial force 55000/√100000 = 173.9 N), each upper
//! leg −80·√58400/440 N (a two-force leg: its pivot reaction lies along it), the damper
//! −5·√92500 N.
//!
//! Under Fy = 400 N (outboard) at the contact patch CP = (0, 320, 0), all in the plane x = 0:
//! * tie rod 0 (the loads' moments about the kingpin, which lies in the plane, vanish);
//! * the upper arm's force on the upright is horizontal, (0, u, 0); moments about LCA3 =
//!   (0, 300, 100) (M_x = r_y F_z − r_z F_y): the load, r = (0, 20, −100): 100·Fy; UCA3,
//!   r = (0, −30, 250): −250·u ⇒ u = 0.4·Fy; so F_L = −(F_U + Fy ŷ) = (0, −1.4·Fy, 0);
//! * the lower arm about its axis (y = 0, z = 100): its joint load (0, 1.4·Fy, 0) at
//!   r = (0, 300, 0) has no moment, so the damper (at r = (0, 200, 0), along (0, −50, 300))
//!   carries 0;
//! * the lower pivots then carry the joint load back, (±a, −0.7·Fy, 0) = (±a, −280, 0) N, with
//!   a the split closest to a truss (as in `planar_corner_by_hand`): the part across the
//!   front leg (along (−100, 300, 0)/√100000 to the joint), a² + 280² − (a + 840)²/10, is least
//!   at a = 840/9, where it is 0: the arm is loaded in its plane, a truss, and the front
//!   leg's axial force is |R| = √((840/9)² + 280²) = 280·√10/3 = 295.15 N.

use hardpoint_kinematics::Suspension;
use hardpoint_loads::{CaseError, Factor, LoadError, Loads, Member, Safety, worst};

const PLANAR: &str = include_str!("planar.toml");

const LATERAL: &str = "\n[[load_case]]\nname = \"lateral 400 N\"\nfy = 400.0\n";

fn load(text: &str) -> Suspension {
    Suspension::from_toml_str(text, "rated.toml").unwrap_or_else(|e| panic!("{e}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn safety(r: &hardpoint_loads::CaseResult, m: Member) -> Safety {
    r.safety
        .iter()
        .find(|(k, _)| *k == m)
        .unwrap_or_else(|| panic!("{m} has no factors"))
        .1
}

#[test]
fn rated_factors_by_hand() {
    let text = format!(
        "{PLANAR}{LATERAL}\n[members.LCA_front]\nrated_load = 3000.0\n\
         [members.UCA_rear]\nrated_load = 100\n[members.damper]\nrated_load = 2000.0\n"
    );
    let loads = Loads::new(&load(&text)).unwrap();
    let r = loads.solve_all(loads.cases()).unwrap();
    let (vertical, lateral) = (&r[0], &r[1]);

    // A leg of the lower arm, which carries the damper: the bearing at LCA1 carries the whole
    // pivot reaction, not only its component along the leg.
    let want = 3000.0 / 92750.0_f64.sqrt();
    let got = safety(vertical, Member::LcaFront).rated_factor.unwrap();
    assert!(rel(got, want) < 1e-9, "LCA_front vertical: {got} vs {want}");
    let got = safety(lateral, Member::LcaFront).rated_factor.unwrap();
    let want = 3000.0 / (280.0 * 10.0_f64.sqrt() / 3.0);
    assert!(rel(got, want) < 1e-9, "LCA_front lateral: {got} vs {want}");
    // Not rated: no rated factor.
    assert_eq!(safety(vertical, Member::LcaRear).rated_factor, None);

    // A two-force upper leg (an integer rating is a number too): 100 N over |t|, below its
    // tube's factors (yield ≈ 438), so it governs.
    let t = 80.0 * 58400.0_f64.sqrt() / 440.0;
    let s = safety(vertical, Member::UcaRear);
    assert!(rel(s.rated_factor.unwrap(), 100.0 / t) < 1e-9, "{s:?}");
    assert_eq!(s.governing().unwrap().0, Factor::Rated);
    assert_eq!(s.min(), s.rated_factor);

    // The damper has no tube: its only factor is the rating, 2000 / (5·√92500) = 1.315, below
    // the target; under the lateral load it carries nothing, so it has no factor there.
    let s = safety(vertical, Member::Damper);
    assert_eq!((s.yield_factor, s.buckling_factor), (None, None));
    assert!(rel(s.rated_factor.unwrap(), 2000.0 / (5.0 * 92500.0_f64.sqrt())) < 1e-9);
    assert_eq!(safety(lateral, Member::Damper).rated_factor, None);
    let w = worst(r.iter().map(Some));
    let damper = w.iter().find(|w| w.member == Member::Damper).unwrap();
    assert_eq!((damper.case, damper.kind), (0, Factor::Rated));
    assert!(!damper.passes());
}

#[test]
fn the_worst_case_is_the_one_the_rating_picks_when_it_governs() {
    // LCA_front: its axial force is larger in the lateral case (295.15 N) than in the vertical
    // (55000/√100000 = 173.9 N), so its tube's factors (yield σA/|F|, buckling π²EI/(L²|F|),
    // the same tube and length in both cases) are smaller there: without a rating the lateral
    // case is its worst. The bearing load is larger in the vertical case (√92750 = 304.55 N
    // against 295.15 N), so with a rating small enough to govern the vertical case is the
    // worst.
    let unrated = Loads::new(&load(&format!("{PLANAR}{LATERAL}"))).unwrap();
    let r = unrated.solve_all(unrated.cases()).unwrap();
    let w = worst(r.iter().map(Some));
    let lca = w.iter().find(|w| w.member == Member::LcaFront).unwrap();
    assert_eq!(lca.case, 1, "{lca:?}");
    assert_ne!(lca.kind, Factor::Rated);

    let text = format!("{PLANAR}{LATERAL}\n[members.LCA_front]\nrated_load = 3000.0\n");
    let rated = Loads::new(&load(&text)).unwrap();
    let r = rated.solve_all(rated.cases()).unwrap();
    let w = worst(r.iter().map(Some));
    let lca = w.iter().find(|w| w.member == Member::LcaFront).unwrap();
    assert_eq!((lca.case, lca.kind), (0, Factor::Rated), "{lca:?}");
    let want = 3000.0 / 92750.0_f64.sqrt();
    assert!(rel(lca.factor, want) < 1e-9, "{} vs {want}", lca.factor);
    assert!(lca.passes(), "9.85 ≥ 2");
    // The other members are as they were without the rating.
    let w0 = worst(
        unrated
            .solve_all(unrated.cases())
            .unwrap()
            .iter()
            .map(Some)
            .collect::<Vec<_>>(),
    );
    for (a, b) in w.iter().zip(&w0) {
        if a.member != Member::LcaFront {
            assert_eq!(a, b);
        }
    }
}

fn error(text: &str) -> CaseError {
    match Loads::new(&load(text)).unwrap_err() {
        LoadError::Case(e) => e,
        e => panic!("not a case error: {e}"),
    }
}

#[test]
fn bad_ratings_are_errors_naming_the_member_and_key() {
    for (value, says) in [
        ("-5.0", "positive"),
        ("0", "positive"),
        ("nan", "positive"),
        ("inf", "positive"),
        ("\"12 kN\"", "number"),
        ("true", "number"),
        ("[1.0]", "number"),
    ] {
        let text = format!("{PLANAR}\n[members.tie_rod]\nrated_load = {value}\n");
        let e = error(&text);
        assert_eq!(e.key, "members.tie_rod.rated_load", "{value}: {e}");
        assert!(e.message.contains(says), "{value}: {e}");
    }
    // The damper's table takes only the rating.
    let e = error(&format!("{PLANAR}\n[members.damper]\nwall = 1.0\n"));
    assert_eq!(e.key, "members.damper.wall", "{e}");
    let e = error(&format!("{PLANAR}\n[members]\ndamper = 5\n"));
    assert_eq!(e.key, "members.damper", "{e}");
}
