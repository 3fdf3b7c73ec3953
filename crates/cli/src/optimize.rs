//! `hardpoint optimize` and `hardpoint compare`.

use crate::error::CliError;
use crate::output::{self, fixed, num};
use hardpoint_optim::{
    LocalProblem, MultiStart, Outcome, Problem, Progress, Registry, Run, SettingError, StopReason,
    SuspensionProblem, multistart, report,
};
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// Arguments of `hardpoint optimize`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Problem file (TOML).
    pub problem: PathBuf,
    /// Local method: slsqp-rs (SLSQP, the default: the best designs in the shortest time on
    /// the benchmark problems), cobyla (the thesis's method), nelder-mead, and with the
    /// `nlopt` feature slsqp (NLopt's SLSQP) and isres.
    #[arg(long, default_value = "slsqp-rs")]
    pub backend: String,
    #[command(flatten)]
    pub run: RunArgs,
    /// Stop when a feasible design reaches this objective.
    #[arg(long)]
    pub target: Option<f64>,
    /// Write every run as CSV (a spreadsheet opens it).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write every run as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write the best design as a suspension file that `hardpoint analyze` reads (for a car
    /// problem: a folder, with `car.toml`, `front.toml` and `rear.toml`).
    #[arg(long)]
    pub best: Option<PathBuf>,
    /// How many of the best runs the summary lists.
    #[arg(long, default_value_t = 5)]
    pub show: usize,
}

/// Budget and seed, shared by `optimize` and `compare`.
#[derive(clap::Args, Debug, Clone)]
pub struct RunArgs {
    /// Seconds to run (default 10, or unlimited when --starts is given).
    #[arg(long)]
    pub time: Option<f64>,
    /// Number of local runs (random starts); with a fixed seed the results do not depend on
    /// the thread count.
    #[arg(long)]
    pub starts: Option<usize>,
    /// Worker threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Seed of the random starts.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Evaluations per local run (default: the backend's).
    #[arg(long)]
    pub max_evals: Option<usize>,
    /// Keep a run that ends infeasible as the backend left it. By default one more run follows
    /// from its point that minimises the largest violation (in half-widths of each limit's
    /// band), and the run keeps the less violating design.
    #[arg(long)]
    pub no_restore: bool,
}

impl RunArgs {
    /// The settings, checked by [`MultiStart::check`]: its message, with `--` before the
    /// setting's name, for values out of range.
    pub(crate) fn config(&self, target: Option<f64>) -> Result<MultiStart, CliError> {
        let refused = |e: SettingError| CliError::input(format!("--{e}"));
        let time_limit = match (self.time, self.starts) {
            (Some(t), _) => Some(MultiStart::time_limit_secs(t).map_err(refused)?),
            (None, Some(_)) => None,
            (None, None) => Some(Duration::from_secs(10)),
        };
        let cfg = MultiStart {
            seed: self.seed,
            threads: self.threads,
            max_starts: self.starts,
            time_limit,
            target,
            max_evals: self.max_evals,
            restore: !self.no_restore,
        };
        cfg.check().map_err(refused)?;
        Ok(cfg)
    }
}

fn load(path: &Path) -> Result<SuspensionProblem, CliError> {
    let problem = Problem::load(path)?;
    for w in &problem.warnings {
        eprintln!("hardpoint: warning: {}: {w}", path.display());
    }
    SuspensionProblem::new(&problem)
        .map_err(|e| CliError::input(format!("{}: {e}", path.display())))
}

/// Ctrl-C sets the flag once; a second Ctrl-C exits at once.
pub(crate) fn stop_flag() -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let s = stop.clone();
    let _ = ctrlc::set_handler(move || {
        if s.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
        eprintln!("\nhardpoint: stopping after the runs under way (Ctrl-C again to quit now)");
    });
    stop
}

pub(crate) fn progress_bar(cfg: &MultiStart) -> indicatif::ProgressBar {
    let bar = match cfg.max_starts {
        Some(n) => indicatif::ProgressBar::new(n as u64),
        None => indicatif::ProgressBar::new_spinner(),
    };
    bar.set_draw_target(indicatif::ProgressDrawTarget::stderr_with_hz(10));
    let style =
        indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {pos} runs {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner());
    bar.set_style(style);
    bar
}

pub(crate) fn describe_progress(p: &Progress) -> String {
    match p.best_feasible {
        Some(b) => format!("· {} feasible · best {:.5}", p.feasible, b),
        None => format!(
            "· none feasible yet · least violation {:.4}",
            p.least_violation
        ),
    }
}

pub fn run(args: Args) -> Result<(), CliError> {
    if std::fs::read_to_string(&args.problem).is_ok_and(|t| hardpoint_optim::is_car_problem(&t)) {
        return crate::optimize_car::run(&args);
    }
    let sp = load(&args.problem)?;
    let (outcome, cfg) = solve(&sp, &args)?;
    let file = args.problem.display().to_string();
    if let Some(p) = &args.out {
        output::write_file(p, report::csv(&sp, &outcome, &args.backend).as_bytes())?;
    }
    if let Some(p) = &args.json {
        let v = report::json(&file, &sp, &outcome, &args.backend, cfg.seed);
        let mut s =
            serde_json::to_string_pretty(&v).map_err(|e| CliError::Internal(e.to_string()))?;
        s.push('\n');
        output::write_file(p, s.as_bytes())?;
    }
    if let (Some(p), Some(best)) = (&args.best, outcome.best()) {
        let s = report::design_suspension(&sp, best);
        output::write_file(p, s.to_toml_string().as_bytes())?;
    }
    output::emit(
        None,
        &summary(&file, &sp, &outcome, &args.backend, args.show),
    )
}

/// Runs the multi-start of `args` (backend, settings, target) on `problem` with a progress
/// bar; Ctrl-C stops it with the runs so far. Returns the outcome and the settings it ran with.
pub(crate) fn solve(
    problem: &dyn LocalProblem,
    args: &Args,
) -> Result<(Outcome, MultiStart), CliError> {
    let registry = Registry::builtin();
    let backend = registry.create(&args.backend).map_err(CliError::input)?;
    let cfg = args.run.config(args.target)?;
    let stop = stop_flag();
    let bar = progress_bar(&cfg);
    let observe = |p: &Progress, _r: &Run| {
        bar.set_position(p.runs as u64);
        bar.set_message(describe_progress(p));
    };
    let outcome = multistart(problem, backend.as_ref(), &cfg, &stop, &observe);
    bar.finish_and_clear();
    Ok((outcome, cfg))
}

/// The first lines of a run's summary: how many local runs in how long on how many threads,
/// their speed, why the multi-start stopped, and how many runs meet every limit.
pub(crate) fn run_lines(file: &str, backend: &str, out: &Outcome) -> String {
    let reason = match out.stop_reason {
        StopReason::Starts => "all starts done",
        StopReason::Time => "time limit",
        StopReason::Target => "target reached",
        StopReason::User => "stopped by the user",
    };
    let feasible = out.runs.iter().filter(|r| r.feasible).count();
    format!(
        "{file}: {backend}, {} local runs in {:.2} s on {} threads ({:.0} runs/s, {:.0} evaluations/s; {reason})\n\
         {feasible} of {} runs meet every limit\n",
        out.runs.len(),
        out.elapsed_s,
        out.threads,
        out.runs.len() as f64 / out.elapsed_s.max(1e-9),
        out.evaluations as f64 / out.elapsed_s.max(1e-9),
        out.runs.len(),
    )
}

/// A term's limits as the summaries write them: `[a, b]`, `≥ a`, `≤ b`, or `—` for none.
pub(crate) fn limits_text(min: Option<f64>, max: Option<f64>) -> String {
    match (min, max) {
        (Some(a), Some(b)) => format!("[{a}, {b}]"),
        (Some(a), None) => format!("≥ {a}"),
        (None, Some(b)) => format!("≤ {b}"),
        (None, None) => "—".into(),
    }
}

/// The summary table printed at the end.
fn summary(
    file: &str,
    sp: &SuspensionProblem,
    out: &Outcome,
    backend: &str,
    show: usize,
) -> String {
    let mut s = run_lines(file, backend, out);
    let feasible = out.runs.iter().filter(|r| r.feasible).count();
    let Some(best) = out.best() else {
        let _ = writeln!(s, "no run finished");
        return s;
    };
    if feasible == 0 {
        let _ = writeln!(
            s,
            "\nNo design meets every limit. The least-violating design (run {}, objective {:.6}) misses:",
            best.start, best.result.f
        );
        let missed = sp.missed_limits(&best.result.x);
        if missed.is_empty() {
            let e = sp.evaluate_design(&best.result.x);
            let _ = writeln!(
                s,
                "  {}",
                e.failure.unwrap_or_else(|| "(it does not assemble)".into())
            );
        }
        for (t, v, bound) in missed {
            let _ = writeln!(
                s,
                "  {}: {} (limits {}; misses {bound} by {})",
                t.label(),
                fixed(v, 4),
                limits_text(t.min, t.max),
                fixed((v - bound).abs(), 4)
            );
        }
    }
    let _ = writeln!(s, "\nbest runs:");
    let _ = writeln!(
        s,
        "{:>6} {:>10} {:>9} {:>11} {:>9} {:>7}",
        "start", "objective", "feasible", "violation", "found (s)", "evals"
    );
    for r in out.runs.iter().take(show) {
        let _ = writeln!(
            s,
            "{:>6} {:>10.6} {:>9} {:>11} {:>9.3} {:>7}",
            r.start,
            r.result.f,
            if r.feasible { "yes" } else { "no" },
            if r.max_violation.is_finite() {
                format!("{:.3e}", r.max_violation)
            } else {
                "no assembly".into()
            },
            r.found_at_s,
            r.result.evaluations
        );
    }
    let e = sp.evaluate_design(&best.result.x);
    let _ = writeln!(s, "\nbest design, term by term:");
    let _ = writeln!(
        s,
        "{:<32} {:>11} {:>11} {:>22}",
        "term", "value", "target", "limits"
    );
    for (t, v) in sp.problem().terms.iter().zip(&e.values) {
        let _ = writeln!(
            s,
            "{:<32} {:>11} {:>11} {:>22}",
            t.label(),
            v.map_or("—".into(), |v| fixed(v, 4)),
            t.target.map_or("—".into(), |v| fixed(v, 4)),
            limits_text(t.min, t.max)
        );
    }
    if let Some(margins) = sp.packaging_margins_of(&best.result.x) {
        let _ = writeln!(
            s,
            "\npackaging of the best design (worst margin over the grid, ≥ 0 passes):"
        );
        for (check, m) in margins {
            let _ = writeln!(
                s,
                "  {:<28} {:>11} {}",
                check.key(),
                fixed(m, 4),
                check.unit()
            );
        }
    }
    let _ = writeln!(
        s,
        "\nbest hardpoints ({} frame, mm):",
        sp.problem().suspension.frame
    );
    let hp = sp.hardpoints(&best.result.x);
    for (h, p) in hp.iter() {
        let free = sp.problem().variables.iter().any(|v| v.hardpoint == h);
        let _ = writeln!(
            s,
            "  {:<4} [{:>10}, {:>10}, {:>10}]{}",
            h.name(),
            fixed(p.x, 3),
            fixed(p.y, 3),
            fixed(p.z, 3),
            if free { "" } else { "  (fixed)" }
        );
    }
    s
}

/// Output format of `compare`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum CompareFormat {
    /// Aligned text.
    Table,
    /// A Markdown table (for BENCHMARKS.md).
    Markdown,
    /// JSON: a list of rows.
    Json,
}

/// Arguments of `hardpoint compare`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Columns: local runs finished and per second; evaluations per second; \
runs whose design meets every limit; the best objective among them, when the first was found, \
the best found within 1 s; and the least violation: the smallest, over the runs, of a run's \
largest limit violation in half-widths of the limit's band (a one-sided limit's in the \
term's width, at most 1), 0 when a run is feasible."
)]
pub struct CompareArgs {
    /// Problem file (TOML).
    pub problem: PathBuf,
    /// Backends to compare, comma separated (default: every backend in this build).
    #[arg(long, value_delimiter = ',')]
    pub backends: Vec<String>,
    #[command(flatten)]
    pub run: RunArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = CompareFormat::Table)]
    pub format: CompareFormat,
}

/// One row of `compare`.
struct Row {
    backend: String,
    local_runs: usize,
    evaluations_per_s: f64,
    feasible_runs: usize,
    best_feasible_objective: Option<f64>,
    first_feasible_s: Option<f64>,
    best_objective_1s: Option<f64>,
    /// Smallest over the runs of a run's largest violation relative to its limit band (0 if a
    /// run is feasible; `None` if no run's design assembles): how close a backend gets when
    /// nothing is feasible.
    least_violation: Option<f64>,
    elapsed_s: f64,
}

pub fn compare(args: CompareArgs) -> Result<(), CliError> {
    let sp = load(&args.problem)?;
    let registry = Registry::builtin();
    // Check every name before spending time on any.
    let names = if args.backends.is_empty() {
        registry.available()
    } else {
        args.backends.clone()
    };
    let backends = names
        .iter()
        .map(|b| registry.create(b.trim()).map(|o| (b.trim().to_string(), o)))
        .collect::<Result<Vec<_>, _>>()
        .map_err(CliError::input)?;
    let cfg = args.run.config(None)?;
    let stop = stop_flag();
    let mut rows = Vec::new();
    for (name, backend) in backends {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        eprintln!("hardpoint: running {name} …");
        let out = multistart(&sp, backend.as_ref(), &cfg, &stop, &|_, _| {});
        let feasible: Vec<&Run> = out.runs.iter().filter(|r| r.feasible).collect();
        rows.push(Row {
            backend: name,
            local_runs: out.runs.len(),
            evaluations_per_s: out.evaluations as f64 / out.elapsed_s.max(1e-9),
            feasible_runs: feasible.len(),
            best_feasible_objective: feasible.iter().map(|r| r.result.f).reduce(f64::min),
            first_feasible_s: feasible.iter().map(|r| r.found_at_s).reduce(f64::min),
            best_objective_1s: feasible
                .iter()
                .filter(|r| r.found_at_s <= 1.0)
                .map(|r| r.result.f)
                .reduce(f64::min),
            least_violation: out
                .runs
                .iter()
                .map(|r| if r.feasible { 0.0 } else { r.scaled_violation })
                .filter(|v| v.is_finite())
                .reduce(f64::min),
            elapsed_s: out.elapsed_s,
        });
    }
    let text = match args.format {
        CompareFormat::Json => {
            let v: Vec<Value> = rows
                .iter()
                .map(|r| {
                    json!({
                        "backend": r.backend,
                        "local_runs": r.local_runs,
                        "local_runs_per_s": num(r.local_runs as f64 / r.elapsed_s.max(1e-9)),
                        "evaluations_per_s": num(r.evaluations_per_s),
                        "feasible_runs": r.feasible_runs,
                        "best_feasible_objective": r.best_feasible_objective.map_or(Value::Null, num),
                        "first_feasible_s": r.first_feasible_s.map_or(Value::Null, num),
                        "best_feasible_objective_within_1s": r.best_objective_1s.map_or(Value::Null, num),
                        "least_scaled_violation": r.least_violation.map_or(Value::Null, num),
                        "elapsed_s": num(r.elapsed_s),
                    })
                })
                .collect();
            let mut s =
                serde_json::to_string_pretty(&v).map_err(|e| CliError::Internal(e.to_string()))?;
            s.push('\n');
            s
        }
        CompareFormat::Table | CompareFormat::Markdown => {
            let md = args.format == CompareFormat::Markdown;
            let head = [
                "backend",
                "local_runs",
                "runs/s",
                "evaluations_per_s",
                "feasible_runs",
                "best_feasible_objective",
                "first_feasible_s",
                "best ≤ 1 s",
                "least violation",
            ];
            let opt = |v: Option<f64>, d: usize| v.map_or("—".to_string(), |x| fixed(x, d));
            let body: Vec<[String; 9]> = rows
                .iter()
                .map(|r| {
                    [
                        r.backend.clone(),
                        r.local_runs.to_string(),
                        fixed(r.local_runs as f64 / r.elapsed_s.max(1e-9), 0),
                        fixed(r.evaluations_per_s, 0),
                        r.feasible_runs.to_string(),
                        opt(r.best_feasible_objective, 6),
                        opt(r.first_feasible_s, 3),
                        opt(r.best_objective_1s, 6),
                        opt(r.least_violation, 3),
                    ]
                })
                .collect();
            let mut s = String::new();
            if md {
                let _ = writeln!(s, "| {} |", head.join(" | "));
                let _ = writeln!(s, "|{}", "---|".repeat(head.len()));
                for r in &body {
                    let _ = writeln!(s, "| {} |", r.join(" | "));
                }
            } else {
                let widths: Vec<usize> = (0..head.len())
                    .map(|i| {
                        body.iter()
                            .map(|r| r[i].chars().count())
                            .chain([head[i].chars().count()])
                            .max()
                            .unwrap_or(0)
                    })
                    .collect();
                let line = |cells: Vec<&str>| {
                    cells
                        .iter()
                        .zip(&widths)
                        .enumerate()
                        .map(|(i, (c, w))| {
                            if i == 0 {
                                format!("{c:<w$}")
                            } else {
                                format!("{c:>w$}")
                            }
                        })
                        .collect::<Vec<_>>()
                        .join("  ")
                };
                let _ = writeln!(s, "{}", line(head.to_vec()));
                for r in &body {
                    let _ = writeln!(s, "{}", line(r.iter().map(|c| c.as_str()).collect()));
                }
            }
            s
        }
    };
    output::emit(None, &text)
}
