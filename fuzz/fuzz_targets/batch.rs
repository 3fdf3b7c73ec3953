//! The batched evaluation against the single one, on arbitrary designs of the VulpesR wide or
//! narrow problem (parsed from memory, resolved against the VulpesR suspension, optionally
//! with another stroke): up to nine designs inside, near or far outside the bounds, wild
//! ones (NaN, ±inf, 1e300) and near copies of each other in one group of four.
//!
//! - `SuspensionProblem::evaluate_many` (four designs per `DesignBatch` call where the
//!   processor has AVX2) gives every design bit for bit (objective and every constraint,
//!   `to_bits`) what one `evaluate` gives it, from the first design and from a later one (so
//!   each design also sits in another lane), and `evaluate` gives the same bits in the
//!   baseline instruction set.
//! - `DesignBatch::roll3` gives each design what `DesignBatch::roll3_one` (`Corner::new`,
//!   `Context::new`, `Context::roll3`) gives it alone: every value's bits, or the same error.
//! - `DesignBatch::roll3_four` on every window of four either writes nothing and says so, or
//!   writes four results that are those of `roll3_one` and of `Context::roll3_values` of all
//!   78 (position, characteristic) slots, bit for bit.
#![no_main]

use arbitrary::Arbitrary;
use hardpoint_characteristics::{
    Characteristic, Characteristics, Context, DesignBatch, DesignError, DesignResult,
    Roll3Position, Roll3Request,
};
use hardpoint_simd::{self as simd, Isa};
use hardpoint_kinematics::{Corner, Hardpoints, PoseError, Suspension};
use hardpoint_optim::{LocalProblem, Problem, ProblemSpec, SuspensionProblem};
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

/// Most designs per input.
const MAX_DESIGNS: usize = 9;

/// The VulpesR wide and narrow problems, parsed and resolved once per process.
fn problems() -> &'static [Problem; 2] {
    static PROBLEMS: OnceLock<[Problem; 2]> = OnceLock::new();
    PROBLEMS.get_or_init(|| {
        let suspension = Suspension::from_toml_str(
            include_str!("../../examples/vulpes-r/suspension.toml"),
            "suspension.toml",
        )
        .expect("the VulpesR suspension loads");
        let problem = |text: &str, name: &str| {
            let spec = ProblemSpec::parse(text, name).expect("the example problem parses");
            let path = spec.suspension.clone();
            spec.resolve(name, path, suspension.clone())
        };
        [
            problem(include_str!("../../examples/vulpes-r/wide.toml"), "wide"),
            problem(
                include_str!("../../examples/vulpes-r/narrow.toml"),
                "narrow",
            ),
        ]
    })
}

/// The problems prepared for their own strokes.
fn prepared() -> &'static [SuspensionProblem; 2] {
    static PREPARED: OnceLock<[SuspensionProblem; 2]> = OnceLock::new();
    PREPARED.get_or_init(|| {
        problems()
            .each_ref()
            .map(|p| SuspensionProblem::new(p).expect("the example problem prepares"))
    })
}

#[derive(Arbitrary, Debug)]
enum Travel {
    /// The file's (30 mm).
    File,
    /// `0.01 · (1 + u)` mm: 0.01 to 655 mm.
    Scaled(u16),
    /// Any value (a file gives a finite one > 0; others are skipped).
    Any(f64),
}

#[derive(Arbitrary, Debug)]
enum Design {
    /// Inside the bounds: `lower + (upper − lower) · u / 65535` per coordinate (the values
    /// repeated over the coordinates; none: the centre).
    Inside(Vec<u16>),
    /// The start point, a corner of the bounds (lower, upper) or the centre, plus offsets of
    /// `d · 2^(scale − 8) / 1024` mm (up to ±8 m at the coarsest scale; none: the point).
    Near { base: u8, scale: u8, d: Vec<i16> },
    /// The start point with any values (NaN, ±inf, 1e300) written into a few coordinates.
    Wild(Vec<(u8, f64)>),
    /// An earlier design (or the start point) with a few coordinates moved by a few ulps.
    Nudge { of: u8, steps: Vec<(u8, i8)> },
}

#[derive(Arbitrary, Debug)]
struct Input {
    narrow: bool,
    travel: Travel,
    designs: Vec<Design>,
    /// The first design of the second `evaluate_many` call.
    shift: u8,
}

/// `x` moved by `k` ulps (towards +inf for k > 0).
fn ulps(mut x: f64, k: i8) -> f64 {
    for _ in 0..k.unsigned_abs() {
        x = if k > 0 { x.next_up() } else { x.next_down() };
    }
    x
}

fn design(d: &Design, sp: &SuspensionProblem, earlier: &[Vec<f64>]) -> Vec<f64> {
    let (lo, hi) = (sp.lower(), sp.upper());
    let n = lo.len();
    let start = sp.start_point();
    match d {
        Design::Inside(u) => (0..n)
            .map(|i| {
                let t = u
                    .get(i % u.len().max(1))
                    .map_or(0.5, |&u| f64::from(u) / 65535.0);
                lo[i] + (hi[i] - lo[i]) * t
            })
            .collect(),
        Design::Near { base, scale, d } => {
            let mut x = match base % 4 {
                0 => start,
                1 => lo.to_vec(),
                2 => hi.to_vec(),
                _ => lo.iter().zip(hi).map(|(l, u)| 0.5 * l + 0.5 * u).collect(),
            };
            let s = 2f64.powi(i32::from(scale % 17) - 8) / 1024.0;
            for (xi, &di) in x.iter_mut().zip(d) {
                *xi += f64::from(di) * s;
            }
            x
        }
        Design::Wild(changes) => {
            let mut x = start;
            for &(i, v) in changes.iter().take(2 * n) {
                x[usize::from(i) % n] = v;
            }
            x
        }
        Design::Nudge { of, steps } => {
            let mut x = match earlier.len() {
                0 => start,
                k => earlier[usize::from(*of) % k].clone(),
            };
            for &(i, k) in steps.iter().take(2 * n) {
                let i = usize::from(i) % n;
                x[i] = ulps(x[i], k);
            }
            x
        }
    }
}

/// Two results of one design are the same: every value's bits (undefined alike), or errors
/// with the same Debug text (equal also where they carry a NaN).
fn same_result(a: &DesignResult, b: &DesignResult) -> bool {
    match (a, b) {
        (Ok(a), Ok(b)) => a.iter().zip(b).all(|(a, b)| same_characteristics(a, b)),
        (Err(a), Err(b)) => format!("{a:?}") == format!("{b:?}"),
        _ => false,
    }
}

fn same_characteristics(a: &Characteristics, b: &Characteristics) -> bool {
    a.iter()
        .zip(b.iter())
        .all(|((_, x), (_, y))| x.map(f64::to_bits) == y.map(f64::to_bits))
}

/// Every (position, characteristic) slot, for `Context::roll3_values`.
fn all_slots() -> &'static (Vec<(Roll3Position, Characteristic)>, Roll3Request) {
    static SLOTS: OnceLock<(Vec<(Roll3Position, Characteristic)>, Roll3Request)> = OnceLock::new();
    SLOTS.get_or_init(|| {
        let slots: Vec<_> = Roll3Position::ALL
            .into_iter()
            .flat_map(|p| Characteristic::ALL.into_iter().map(move |c| (p, c)))
            .collect();
        let request = Roll3Request::new(slots.iter().copied());
        (slots, request)
    })
}

fuzz_target!(|input: Input| {
    let k = usize::from(input.narrow);
    let travel = match input.travel {
        Travel::File => None,
        Travel::Scaled(u) => Some(0.01 * (1.0 + f64::from(u))),
        Travel::Any(t) => Some(t),
    };
    let own;
    let sp = match travel {
        None => &prepared()[k],
        Some(travel) => {
            if !(travel.is_finite() && travel > 0.0) {
                return;
            }
            let problem = Problem {
                travel,
                ..problems()[k].clone()
            };
            own = SuspensionProblem::new(&problem).expect("the example problem prepares");
            &own
        }
    };
    let problem = sp.problem();
    let (n, m) = (sp.dim(), sp.n_constraints());
    let mut xs: Vec<Vec<f64>> = Vec::new();
    for d in input.designs.iter().take(MAX_DESIGNS) {
        let x = design(d, sp, &xs);
        xs.push(x);
    }

    // evaluate, one design at a time, in the processor's best instruction set and in the
    // baseline one.
    let mut single_f = Vec::new();
    let mut single_g = Vec::new();
    for x in &xs {
        let mut g = vec![0.0; m];
        let f = sp.evaluate(x, &mut g);
        let mut gb = vec![0.0; m];
        let fb = simd::with_isa(Isa::Baseline, || sp.evaluate(x, &mut gb));
        assert_eq!(
            f.to_bits(),
            fb.to_bits(),
            "baseline objective {fb} vs {f} at {x:?}"
        );
        for (c, (a, b)) in g.iter().zip(&gb).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "baseline constraint {c}: {b} vs {a} at {x:?}"
            );
        }
        single_f.push(f);
        single_g.push(g);
    }

    // evaluate_many from design 0 and from design `shift`.
    let shift = if xs.is_empty() {
        0
    } else {
        usize::from(input.shift) % xs.len()
    };
    for from in [0, shift] {
        let count = xs.len() - from;
        let flat: Vec<f64> = xs[from..].concat();
        let mut fs = vec![f64::NAN; count];
        let mut gs = vec![f64::NAN; count * m];
        sp.evaluate_many(&flat, &mut fs, &mut gs);
        for j in 0..count {
            let (i, x) = (from + j, &xs[from + j]);
            assert_eq!(
                fs[j].to_bits(),
                single_f[i].to_bits(),
                "evaluate_many (from {from}) objective {} vs evaluate {} of design {i}: {x:?}",
                fs[j],
                single_f[i]
            );
            for (c, (a, b)) in gs[j * m..(j + 1) * m].iter().zip(&single_g[i]).enumerate() {
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "evaluate_many (from {from}) constraint {c} {a} vs evaluate {b} of design {i}: {x:?}"
                );
            }
        }
        assert_eq!(n * count, flat.len());
    }

    // DesignBatch directly, on the corner-frame hardpoints of the designs.
    let s = &problem.suspension;
    let Ok(signs) = s.signs() else {
        return;
    };
    let side = s.side().expect("the suspension has a side");
    let hps: Vec<Hardpoints> = xs
        .iter()
        .map(|x| sp.hardpoints(x).map(|p| signs.apply(p)))
        .collect();
    let (travel, at) = (problem.travel, problem.travel_at);
    let batch = DesignBatch::new(side, s.wheel.radius, s.axle, &s.vehicle);
    let alone: Vec<DesignResult> = hps
        .iter()
        .map(|hp| batch.roll3_one(hp, travel, at))
        .collect();
    let together = batch.roll3_all(&hps, travel, at);
    for (i, (a, b)) in together.iter().zip(&alone).enumerate() {
        assert!(
            same_result(a, b),
            "DesignBatch::roll3 of design {i} {a:?} vs roll3_one {b:?}: {:?}",
            xs[i]
        );
    }
    let (slots, request) = all_slots();
    let sentinel = || -> DesignResult {
        Err(DesignError::Pose(PoseError::NotFinite {
            travel: -12345.0,
            steer: 0.0,
        }))
    };
    for w in 0..hps.len().saturating_sub(3) {
        let mut out: [DesignResult; 4] = std::array::from_fn(|_| sentinel());
        let lanes = batch.roll3_four(&hps[w..w + 4], travel, at, &mut out);
        for (d, r) in out.iter().enumerate() {
            let i = w + d;
            if !lanes {
                assert!(
                    same_result(r, &sentinel()),
                    "roll3_four said false but wrote design {i}: {r:?}"
                );
                continue;
            }
            assert!(
                same_result(r, &alone[i]),
                "roll3_four of design {i} {r:?} vs roll3_one {:?}: {:?}",
                alone[i],
                xs[i]
            );
            let ch = r.as_ref().expect("roll3_four wrote an error with true");
            // The single path of `SuspensionProblem::evaluate`: roll3_values.
            let corner = Corner::new(&hps[i], side, s.wheel.radius)
                .expect("a design of the lanes is a corner");
            let ctx = Context::new(&corner, s.axle, &s.vehicle);
            let mut values = vec![0.0; slots.len()];
            ctx.roll3_values(&corner, travel, at, request, &mut values)
                .unwrap_or_else(|e| panic!("roll3_values of lane design {i} failed: {e:?}"));
            for (v, &(p, c)) in values.iter().zip(slots) {
                let lane = ch[p as usize].get(c);
                assert_eq!(
                    lane.map(f64::to_bits),
                    Some(v.to_bits()),
                    "roll3_four {p:?} {c:?} {lane:?} vs roll3_values {v} of design {i}"
                );
            }
        }
    }
});
