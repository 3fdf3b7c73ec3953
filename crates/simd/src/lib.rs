//! # hardpoint-simd
//!
//! **Internal to the hardpoint crates**, with no stability promise: the lane arithmetic and
//! the run-time choice of the instruction set that `hardpoint-kinematics`,
//! `hardpoint-characteristics` and `hardpoint-optim` share for their hot paths. Other
//! projects use those crates' documented fast paths (`Context::roll3_values`,
//! `DesignBatch`, `SuspensionProblem`), which run this code.
//!
//! [`lanes`]: one, two or four `f64` lanes behind one trait, so that one generic routine
//! solves and evaluates one pose, two or four at once, each lane bit for bit the one-lane
//! result.
//!
//! [`dispatch`]: the instruction set of the hot paths, chosen when the program runs.
//! The default build is portable x86-64 (SSE2). Where the processor has AVX2 and FMA (every
//! x86-64 since 2013–2015), [`dispatch`] runs a computation compiled for them instead: the
//! same arithmetic in three-operand VEX instructions, which saves the register copies that
//! two-operand SSE2 needs, and the four-lane computations ([`Isa::four_lanes`]: the
//! characteristics' three positions and sweeps, batches of four designs, the optimiser's
//! bells, constraints and coordinates) in one 256-bit register instead of two SSE2 pairs. No
//! FMA is ever formed (Rust does not contract `a * b + c`, and the code never asks for it)
//! and every operation stays the IEEE operation of each lane, so every instruction set gives
//! the same results **bit for bit**; the tests check it on every hot path. BENCHMARKS.md has
//! the instruction counts of both.
//!
//! `Context::roll3`, `Context::roll3_values` and the analyser's symmetric sweeps dispatch
//! themselves; the optimiser's evaluation and `hardpoint bench` run whole in [`dispatch`]. To
//! get the same in your own loop, wrap it whole (see [`dispatch`]). Setting the environment
//! variable `HARDPOINT_SIMD=baseline` before the first dispatch keeps a process on SSE2 (for
//! comparisons); [`with_isa`] does so for one computation.
//!
//! ```
//! use hardpoint_simd::{self as simd, Isa};
//! let sum = |v: &[f64]| simd::dispatch(|_| v.iter().sum::<f64>());
//! let v = [0.1, 0.2, 0.3];
//! assert_eq!(sum(&v), simd::with_isa(Isa::Baseline, || sum(&v)));
//! ```

mod dispatch;
pub mod lanes;

pub use dispatch::{Isa, dispatch, isa, with_isa};

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
