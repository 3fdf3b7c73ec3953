//! Property tests of the optimisation problem and the multi-start driver: the objective lies
//! in [0, 1] (or is exactly `INFEASIBLE_OBJECTIVE`), weights sum to 1, bell terms lie in (0, 1],
//! multi-start is reproducible for any seed whatever the thread count, and no backend ever
//! evaluates a point outside the bounds, from any start and for any box.
//!
//! Case counts are modest so that the suite stays quick in debug builds.

use hardpoint_characteristics::Characteristic;
use hardpoint_optim::{
    Budget, INFEASIBLE_CONSTRAINT, INFEASIBLE_OBJECTIVE, LocalProblem, MultiStart, PositionSpec,
    Problem, Registry, SuspensionProblem, Term, bell, multistart,
};
use hardpoint_simd::{self as simd, Isa};
use proptest::prelude::*;
use std::sync::atomic::AtomicBool;
use std::sync::{Mutex, OnceLock};

fn load(name: &str) -> Problem {
    Problem::load(format!(
        "{}/../../examples/vulpes-r/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn wide() -> &'static Problem {
    static P: OnceLock<Problem> = OnceLock::new();
    P.get_or_init(|| load("wide"))
}

fn wide_sp() -> &'static SuspensionProblem {
    static P: OnceLock<SuspensionProblem> = OnceLock::new();
    P.get_or_init(|| SuspensionProblem::new(wide()).unwrap())
}

/// A point of the box from fractions in [0, 1] (the ends exactly the bounds).
fn in_box(sp: &SuspensionProblem, u: &[f64]) -> Vec<f64> {
    sp.lower()
        .iter()
        .zip(sp.upper())
        .zip(u)
        .map(|((&l, &h), &t)| {
            if t <= 0.0 {
                l
            } else if t >= 1.0 {
                h
            } else {
                (l + t * (h - l)).clamp(l, h)
            }
        })
        .collect()
}

/// Fractions in [0, 1] with the ends themselves likely.
fn fraction() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 1 => Just(1.0), 6 => 0.0..=1.0f64]
}

fn fractions(n: usize) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(fraction(), n)
}

/// Records every point a backend evaluates.
struct Recorder<'a> {
    inner: &'a SuspensionProblem,
    seen: Mutex<Vec<Vec<f64>>>,
}

impl LocalProblem for Recorder<'_> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn n_constraints(&self) -> usize {
        self.inner.n_constraints()
    }
    fn lower(&self) -> &[f64] {
        self.inner.lower()
    }
    fn upper(&self) -> &[f64] {
        self.inner.upper()
    }
    fn evaluate(&self, x: &[f64], g: &mut [f64]) -> f64 {
        self.seen.lock().unwrap().push(x.to_vec());
        self.inner.evaluate(x, g)
    }
    fn max_violation(&self, x: &[f64], g: &[f64]) -> f64 {
        self.inner.max_violation(x, g)
    }
    fn feasibility_tol(&self) -> f64 {
        self.inner.feasibility_tol()
    }
}

/// Term parameters: (target shift, width, flatness, significance) for each term of the wide
/// problem, so the objective is checked on many problems, not only the file's.
fn term_params(n: usize) -> impl Strategy<Value = Vec<(f64, f64, f64, f64)>> {
    proptest::collection::vec(
        (
            -50.0..50.0f64,
            prop_oneof![1e-6..1e-3f64, 1e-3..1.0f64, 1.0..1e4f64],
            prop_oneof![Just(1.0), Just(2.0), 0.1..20.0f64],
            prop_oneof![Just(0.0), 0.0..100.0f64, 1e-3..1e6f64],
        ),
        n,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, ..ProptestConfig::default() })]

    /// Inside the bounds, the objective of a design that assembles is in [0, 1] and its
    /// constraints are finite; a design that does not is exactly INFEASIBLE_OBJECTIVE with the
    /// assembly constraint at −1. Over random targets, widths, flatness and significances.
    #[test]
    fn objective_in_unit_interval_or_infeasible(
        u in fractions(wide().variables.len()),
        params in term_params(wide().terms.len()),
    ) {
        let mut p = wide().clone();
        for (t, &(shift, width, flatness, s)) in p.terms.iter_mut().zip(&params) {
            t.target = t.target.map(|v| v + shift);
            t.width = width;
            t.flatness = flatness;
            t.significance = s;
        }
        // At least one term carries weight, as a loaded problem guarantees.
        p.terms[0].significance = p.terms[0].significance.max(1.0);
        let sp = SuspensionProblem::new(&p).unwrap();
        let x = in_box(&sp, &u);
        let mut g = vec![f64::NAN; sp.n_constraints()];
        let f = sp.evaluate(&x, &mut g);
        prop_assert!(g.iter().all(|v| v.is_finite()), "constraints {g:?}");
        match sp.values(&x) {
            Ok(values) => {
                prop_assert!(values.iter().all(|v| v.is_finite()), "values {values:?}");
                prop_assert!((0.0..=1.0).contains(&f), "objective {f}");
                prop_assert_eq!(g[0], 1.0);
                prop_assert_eq!(f, sp.objective_of(&values));
            }
            Err(_) => {
                prop_assert_eq!(f, INFEASIBLE_OBJECTIVE);
                prop_assert_eq!(g[0], -1.0);
                prop_assert!(g[1..].iter().all(|&v| v == INFEASIBLE_CONSTRAINT));
            }
        }
        let e = sp.evaluate_design(&x);
        prop_assert_eq!(e.objective, f);
        prop_assert!(e.max_violation >= 0.0);
        prop_assert_eq!(e.failure.is_some(), f == INFEASIBLE_OBJECTIVE);
    }

    /// One evaluation gives the same bits in every instruction set `simd::dispatch` can
    /// choose here (four lanes in one AVX2 register or in two SSE2 pairs), for random
    /// designs and for problems asking for random characteristics at random positions.
    #[test]
    fn evaluate_is_the_same_bits_in_every_instruction_set(
        u in fractions(wide().variables.len()),
        picks in proptest::collection::vec((0..3usize, 0..26usize), 1..24),
    ) {
        let mut p = wide().clone();
        let positions = [PositionSpec::Down, PositionSpec::Reference, PositionSpec::Up];
        let template = p.terms[0].clone();
        p.terms = picks
            .iter()
            .map(|&(pos, c)| Term {
                characteristic: hardpoint_optim::TermKey::Characteristic(Characteristic::ALL[c]),
                position: positions[pos],
                min: None,
                max: None,
                ..template.clone()
            })
            .collect();
        let sp = SuspensionProblem::new(&p).unwrap();
        let x = in_box(&sp, &u);
        let run = |isa| {
            let mut g = vec![f64::NAN; sp.n_constraints()];
            let f = simd::with_isa(isa, || sp.evaluate(&x, &mut g));
            (f.to_bits(), g.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
        };
        let baseline = run(Isa::Baseline);
        for isa in [Isa::Avx2Fma].into_iter().filter(|i| i.is_available()) {
            prop_assert_eq!(&run(isa), &baseline, "{:?}", isa);
        }
    }

    /// The weights of any significances (some zero, some huge, at least one positive) are
    /// finite, non-negative and sum to 1.
    #[test]
    fn weights_sum_to_one(
        s in proptest::collection::vec(
            prop_oneof![
                2 => Just(0.0),
                4 => 0.0..100.0f64,
                2 => 1e-300..1e-250f64,
                2 => 1e250..f64::MAX,
            ],
            1..30,
        ),
        first in prop_oneof![1e-300..1e-250f64, 1e-3..1e3f64, 1e250..f64::MAX],
    ) {
        let mut p = wide().clone();
        let template = p.terms[0].clone();
        p.terms = std::iter::once(first)
            .chain(s)
            .map(|significance| hardpoint_optim::Term { significance, ..template.clone() })
            .collect();
        let w = p.weights();
        prop_assert_eq!(w.len(), p.terms.len());
        prop_assert!(w.iter().all(|x| x.is_finite() && *x >= 0.0 && *x <= 1.0), "{w:?}");
        let sum: f64 = w.iter().sum();
        prop_assert!((sum - 1.0).abs() <= 1e-12, "sum {sum} of {w:?}");
        // Zero significance, zero weight (a tiny one beside a huge one may underflow to 0 too);
        // a larger significance never has a smaller weight.
        for (t, wi) in p.terms.iter().zip(&w) {
            if t.significance == 0.0 {
                prop_assert_eq!(*wi, 0.0);
            }
            for (u, wj) in p.terms.iter().zip(&w) {
                if t.significance > u.significance {
                    prop_assert!(wi >= wj);
                }
            }
        }
    }

    /// A bell term is in (0, 1] where `|x − t|^k / m` is representable, 1 at the target, and
    /// falls as x moves away from it; in [0, 1] for any finite arguments.
    #[test]
    fn bell_in_unit_interval(
        x in -1e3..1e3f64,
        target in -1e3..1e3f64,
        width in prop_oneof![1e-6..1.0f64, 1.0..1e6f64],
        flatness in prop_oneof![1 => Just(1.0), 1 => Just(2.0), 1 => Just(4.0), 3 => 0.05..20.0f64],
        extra in 0.0..10.0f64,
        any in proptest::num::f64::NORMAL,
    ) {
        let b = bell(x, target, width, flatness);
        prop_assert!((0.0..=1.0).contains(&b), "bell {b}");
        let p = (x - target).abs().powf(flatness) / width;
        if p < 700.0 {
            prop_assert!(b > 0.0, "bell {b} with exponent {p}");
        }
        prop_assert_eq!(bell(target, target, width, flatness), 1.0);
        // Moving further from the target never raises it.
        let further = if x >= target { x + extra } else { x - extra };
        prop_assert!(bell(further, target, width, flatness) <= b);
        // Any finite arguments (a width and flatness > 0, as a loaded problem has).
        let b = bell(any, target, width, flatness);
        prop_assert!((0.0..=1.0).contains(&b), "bell({any}) = {b}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, failure_persistence: None, ..ProptestConfig::default() })]

    /// For any seed, 1 and 2 threads give the same runs.
    #[test]
    fn multistart_reproducible_for_any_seed(seed in any::<u64>(), backend in 0usize..3) {
        let sp = wide_sp();
        let name = ["cobyla", "nelder-mead", "slsqp-rs"][backend];
        let b = Registry::builtin().create(name).unwrap();
        let run = |threads| {
            let cfg = MultiStart {
                max_starts: Some(4),
                time_limit: None,
                threads,
                seed,
                max_evals: Some(60),
                ..Default::default()
            };
            multistart(sp, b.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {})
        };
        let (one, two) = (run(1), run(2));
        prop_assert_eq!(one.runs.len(), 4);
        prop_assert_eq!(one.evaluations, two.evaluations);
        for (a, b) in one.runs.iter().zip(&two.runs) {
            prop_assert_eq!(a.start, b.start);
            prop_assert_eq!(&a.x0, &b.x0);
            prop_assert_eq!(&a.result, &b.result);
            prop_assert_eq!(a.feasible, b.feasible);
            prop_assert_eq!(a.max_violation.to_bits(), b.max_violation.to_bits());
        }
    }

    /// From any start (inside, on or outside the box) and for any sub-box of the wide bounds
    /// (some of zero width), every backend evaluates only points inside the bounds and returns
    /// one inside them.
    #[test]
    fn backends_never_leave_the_bounds(
        a in fractions(wide().variables.len()),
        b in fractions(wide().variables.len()),
        pinned in proptest::collection::vec(proptest::bool::weighted(0.2), wide().variables.len()),
        start in proptest::collection::vec(-0.5..1.5f64, wide().variables.len()),
        backend in 0usize..3,
    ) {
        let mut p = wide().clone();
        for (i, v) in p.variables.iter_mut().enumerate() {
            let (l, h) = (v.lower, v.upper);
            let (t0, t1) = if a[i] <= b[i] { (a[i], b[i]) } else { (b[i], a[i]) };
            let t1 = if pinned[i] { t0 } else { t1 };
            v.lower = (l + t0 * (h - l)).clamp(l, h);
            v.upper = (l + t1 * (h - l)).clamp(v.lower, h);
        }
        let sp = SuspensionProblem::new(&p).unwrap();
        let (lo, hi) = (sp.lower().to_vec(), sp.upper().to_vec());
        // The start may lie outside the box: backends clamp it.
        let x0: Vec<f64> = lo
            .iter()
            .zip(&hi)
            .zip(&start)
            .map(|((&l, &h), &t)| l + t * (h - l))
            .collect();
        let name = ["cobyla", "nelder-mead", "slsqp-rs"][backend];
        let opt = Registry::builtin().create(name).unwrap();
        let rec = Recorder { inner: &sp, seen: Mutex::new(Vec::new()) };
        let r = opt.minimise(&rec, &x0, &Budget::evals(80));
        let seen = rec.seen.into_inner().unwrap();
        prop_assert!(!seen.is_empty());
        prop_assert_eq!(r.evaluations, seen.len());
        for x in seen.iter().chain([&r.x]) {
            for i in 0..x.len() {
                prop_assert!(
                    x[i] >= lo[i] && x[i] <= hi[i],
                    "{}: variable {} = {} outside [{}, {}]", name, i, x[i], lo[i], hi[i]
                );
            }
        }
        prop_assert!(r.f.is_finite() && r.g.iter().all(|v| v.is_finite()));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, ..ProptestConfig::default() })]

    /// Terms with a band, a one-sided limit or none, in any order, and bells of integer and
    /// non-integer power: each term's value is the one the wide problem gives (limits change
    /// no value), each constraint is its limit's formula on its own term's value, in the
    /// documented order (bands, lower, upper limits, each in term order), and the objective
    /// is the weighted sum of `bell` term by term.
    #[test]
    fn every_limit_and_bell_reads_its_own_term(
        u in fractions(wide().variables.len()),
        kinds in proptest::collection::vec(0..4u8, wide().terms.len()),
        flatness in proptest::collection::vec(prop_oneof![Just(1.0), Just(2.0), Just(3.0), Just(5.0), Just(2.5)], wide().terms.len()),
    ) {
        let mut p = wide().clone();
        for ((t, &kind), &f) in p.terms.iter_mut().zip(&kinds).zip(&flatness) {
            let (lo, hi) = (t.min, t.max);
            (t.min, t.max) = match kind {
                0 => (lo, hi),
                1 => (lo, None),
                2 => (None, hi),
                _ => (None, None),
            };
            t.flatness = f;
        }
        let sp = SuspensionProblem::new(&p).unwrap();
        let x = in_box(&sp, &u);
        let Ok(values) = sp.values(&x) else {
            return Ok(());
        };
        prop_assert_eq!(&values, &wide_sp().values(&x).unwrap());
        let mut g = vec![f64::NAN; sp.n_constraints()];
        let f = sp.evaluate(&x, &mut g);
        let mut want = Vec::new();
        for (t, &v) in p.terms.iter().zip(&values) {
            if let (Some(lo), Some(hi)) = (t.min, t.max) {
                want.push(1.0 - (v - (0.5 * lo + 0.5 * hi)).abs() / (0.5 * (hi - lo)));
            }
        }
        let scale = |t: &Term| t.width.clamp(1e-9, 1.0);
        for (t, &v) in p.terms.iter().zip(&values) {
            if let (Some(lo), None) = (t.min, t.max) {
                want.push((v - lo) / scale(t));
            }
        }
        for (t, &v) in p.terms.iter().zip(&values) {
            if let (None, Some(hi)) = (t.min, t.max) {
                want.push((hi - v) / scale(t));
            }
        }
        prop_assert_eq!(g.len(), 1 + want.len());
        for (gi, w) in g[1..].iter().zip(&want) {
            prop_assert!((gi - w).abs() <= 1e-12 * w.abs().max(1.0), "{} vs {}", gi, w);
        }
        let by_hand: f64 = p
            .weights()
            .iter()
            .zip(&p.terms)
            .zip(&values)
            .filter_map(|((&w, t), &v)| t.target.map(|target| w * bell(v, target, t.width, t.flatness)))
            .sum();
        prop_assert!((f - (1.0 - by_hand).max(0.0)).abs() <= 1e-14, "{} vs {}", f, 1.0 - by_hand);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// `evaluate_many` (four designs per `DesignBatch` call, what finite differences use) gives every point bit for bit what `evaluate` gives it, for
    /// any number of points, in every instruction set: points of the whole box (some designs
    /// there do not assemble) and points near the start (which all do).
    #[test]
    fn evaluate_many_equals_evaluate(
        u in proptest::collection::vec(fractions(wide_sp().dim()), 0..10),
        near in any::<bool>(),
    ) {
        let sp = wide_sp();
        let (n, m) = (sp.dim(), sp.n_constraints());
        let start = sp.start_point();
        let xs: Vec<f64> = u
            .iter()
            .flat_map(|u| {
                if near {
                    // Within 2 % of the box of the start.
                    let x: Vec<f64> = start
                        .iter()
                        .zip(u)
                        .zip(sp.lower().iter().zip(sp.upper()))
                        .map(|((&s, &t), (&l, &h))| (s + 0.02 * (t - 0.5) * (h - l)).clamp(l, h))
                        .collect();
                    x
                } else {
                    in_box(sp, u)
                }
            })
            .collect();
        let k = u.len();
        for isa in [Isa::Baseline, Isa::Avx2Fma].into_iter().filter(|i| i.is_available()) {
            let (mut fs, mut gs) = (vec![0.0; k], vec![0.0; k * m]);
            simd::with_isa(isa, || sp.evaluate_many(&xs, &mut fs, &mut gs));
            for j in 0..k {
                let mut g = vec![0.0; m];
                let f = simd::with_isa(isa, || sp.evaluate(&xs[j * n..(j + 1) * n], &mut g));
                prop_assert_eq!(f.to_bits(), fs[j].to_bits(), "point {} of {}, {:?}", j, k, isa);
                let bits = |g: &[f64]| g.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                prop_assert_eq!(bits(&g), bits(&gs[j * m..(j + 1) * m]), "point {}, {:?}", j, isa);
            }
        }
    }
}
