//! # hardpoint-optim
//!
//! The FS-BMK optimisation problem (thesis chapter 3) on hardpoint's exact kinematics: a
//! weighted sum of bell-shaped terms with targets, widths, flatness and significance
//! (eq. 164–166), hard limits on the characteristics (eq. 167–169) and bounds on the free
//! hardpoint coordinates; solved by multi-start local search in parallel behind the plugin
//! [`Optimiser`] trait.
//!
//! ```no_run
//! use hardpoint_optim::{MultiStart, Problem, Registry, SuspensionProblem, multistart};
//! use std::sync::atomic::AtomicBool;
//!
//! let problem = Problem::load("examples/vulpes-r/wide.toml")?;
//! let sp = SuspensionProblem::new(&problem)?;
//! let backend = Registry::builtin().create("slsqp-rs")?;
//! let cfg = MultiStart { max_starts: Some(200), time_limit: None, seed: 1, ..Default::default() };
//! let out = multistart(&sp, backend.as_ref(), &cfg, &AtomicBool::new(false), &|_, _| {});
//! let best = out.best().unwrap();
//! println!("best objective {} (feasible: {})", best.result.f, best.feasible);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

pub mod backends;
pub mod car_problem;
mod multistart;
mod objective;
mod optimiser;
mod problem;
pub mod report;
mod restore;

pub use backends::{Cobyla, NelderMead, SlsqpRs};
pub use car_problem::{CarProblem, CarRead, CarTerm, CarVariable, is_car_problem};
pub use multistart::{
    MultiStart, Outcome, Progress, Run, SettingError, StopReason, VIOLATION_RESOLUTION, multistart,
    sort_runs, start_point,
};
pub use objective::{
    Evaluation, EvaluationError, FEASIBILITY_TOL, INFEASIBLE_CONSTRAINT, INFEASIBLE_OBJECTIVE,
    SuspensionProblem, bell,
};
pub use optimiser::{
    BackendError, BackendInfo, Budget, Evaluator, Factory, LocalProblem, LocalResult, LocalStatus,
    Optimiser, Registry,
};
pub use problem::{
    Issue, PackagingSpec, PositionSpec, Problem, ProblemSpec, Term, TermKey, Variable,
};

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
