//! The commands behind the CLI: load and validate experiments, compute them, write the report.

use crate::experiment::{Experiment, InputError};
use crate::paths::{self, OutputError};
use crate::report::{self, RunMeta};
use crate::results::{StudyResults, Verdict};
use crate::study::{self, Timings};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// A failed command: bad input or a refused option (exit code 2), or anything else (exit code 1).
#[derive(Debug)]
pub enum AppError {
    Input(InputError),
    /// A command-line option refused before any work, e.g. an output directory that holds other
    /// files or too many worker threads; the message names the option.
    Usage(String),
    Failure(String),
}

impl AppError {
    /// The process exit code.
    pub fn exit_code(&self) -> i32 {
        match self {
            AppError::Input(_) | AppError::Usage(_) => 2,
            AppError::Failure(_) => 1,
        }
    }
}

impl From<OutputError> for AppError {
    fn from(e: OutputError) -> Self {
        match e {
            OutputError::Refused { .. } | OutputError::Busy { .. } => {
                AppError::Usage(e.to_string())
            }
            OutputError::Io { .. } => AppError::Failure(e.to_string()),
        }
    }
}

impl std::fmt::Display for AppError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AppError::Input(e) => write!(f, "{e}"),
            AppError::Usage(m) | AppError::Failure(m) => write!(f, "{m}"),
        }
    }
}

impl From<InputError> for AppError {
    fn from(e: InputError) -> Self {
        AppError::Input(e)
    }
}

/// Options of `report` and `run`.
#[derive(Debug, Clone)]
pub struct RunOptions {
    pub out: PathBuf,
    /// Worker threads; at most the number of CPUs unless `force_jobs`.
    pub jobs: Option<usize>,
    /// Allow `jobs` above the number of CPUs (up to [`MAX_JOBS`]).
    pub force_jobs: bool,
    pub timings: bool,
    /// Rerun every experiment with this `model.stiffness_method` and report that run, with each
    /// claim's verdict under both methods (docs/model.md §3.5).
    pub stiffness_method: Option<crate::params::StiffnessMethod>,
}

/// The most worker threads even with `--force-jobs`.
pub const MAX_JOBS: usize = 256;

/// The number of worker threads of a run (None: one per CPU), or why `--jobs` is refused.
pub fn worker_threads(jobs: Option<usize>, force: bool) -> Result<Option<usize>, AppError> {
    let Some(n) = jobs else { return Ok(None) };
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    if n == 0 {
        return Err(AppError::Usage(
            "`--jobs 0`: a run needs at least one worker thread\n  hint: leave --jobs out for one per CPU".into(),
        ));
    }
    if n > MAX_JOBS {
        return Err(AppError::Usage(format!(
            "`--jobs {n}` is more than the {MAX_JOBS} worker threads gearcrack starts\n  hint: use --jobs {cpus} (the CPUs of this machine) or leave --jobs out"
        )));
    }
    if n > cpus && !force {
        return Err(AppError::Usage(format!(
            "`--jobs {n}` is more than the {cpus} CPUs of this machine, which only slows the run down\n  hint: use --jobs {cpus} or fewer, or add --force-jobs"
        )));
    }
    Ok(Some(n))
}

/// What a successful run did.
#[derive(Debug, Clone)]
pub struct RunSummary {
    pub experiments: usize,
    pub figures: usize,
    pub tables: usize,
    pub claims_agree: usize,
    pub claims_differ: usize,
    pub seconds: f64,
}

/// Loads and validates experiment files (the `check` command), with each experiment's validity
/// warnings.
pub fn check(files: &[PathBuf]) -> Result<Vec<(Experiment, Vec<String>)>, AppError> {
    Ok(study::check_all(files)?)
}

/// Per-experiment and per-stage timings of a computation.
#[derive(Debug, Clone, Default)]
pub struct ComputeTimings {
    pub stages: Timings,
    pub experiments: Vec<(String, Duration)>,
}

/// Computes every experiment (simulations in parallel inside each); `tick` after each simulation.
pub fn compute(
    exps: &[Experiment],
    tick: &(dyn Fn() + Sync),
) -> Result<(StudyResults, ComputeTimings), AppError> {
    let mut results = Vec::with_capacity(exps.len());
    let mut t = ComputeTimings::default();
    for e in exps {
        let start = Instant::now();
        let (r, st) = study::run(e, tick).map_err(|err| {
            AppError::Failure(format!(
                "experiment `{}` ({}): {err}",
                e.id,
                e.source.display()
            ))
        })?;
        t.stages += st;
        t.experiments.push((e.id.clone(), start.elapsed()));
        results.push(r);
    }
    Ok((
        StudyResults {
            experiments: results,
            stiffness_methods: None,
        },
        t,
    ))
}

/// The git commit of the directory, where known (`-dirty` when the work tree has changes).
pub fn git_commit(dir: &Path) -> Option<String> {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .arg("-C")
            .arg(dir)
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let head = git(&["rev-parse", "--short=12", "HEAD"])?;
    let dirty = git(&["status", "--porcelain", "--untracked-files=no"])
        .map(|s| !s.is_empty())
        .unwrap_or(false);
    Some(if dirty { format!("{head}-dirty") } else { head })
}

fn progress_bar(total: usize) -> ProgressBar {
    let visible = std::io::stderr().is_terminal() && !crate::ci::is_ci();
    let bar = ProgressBar::with_draw_target(
        Some(total as u64),
        if visible {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    if let Ok(style) =
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} simulations ({elapsed})")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

fn ms(d: Duration) -> String {
    format!("{:>9.1} ms", d.as_secs_f64() * 1e3)
}

/// Loads, computes and writes the report for the given files (the `run` and `report` commands).
pub fn run(files: &[PathBuf], opts: &RunOptions) -> Result<RunSummary, AppError> {
    let start = Instant::now();
    let threads = worker_threads(opts.jobs, opts.force_jobs)?;
    // refused or locked output directories end the run before any work
    let out = paths::prepare_output(&opts.out)?;
    let pool = {
        let mut b = rayon::ThreadPoolBuilder::new();
        if let Some(n) = threads {
            b = b.num_threads(n);
        }
        b.build()
            .map_err(|e| AppError::Failure(format!("cannot start worker threads: {e}")))?
    };
    pool.install(|| {
        let t_load = Instant::now();
        let exps = study::load_all(files)?;
        let load = t_load.elapsed();
        let runs = 1 + opts.stiffness_method.is_some() as usize;
        let total: usize = runs * exps.iter().map(study::simulation_count).sum::<usize>();
        let bar = progress_bar(total);
        bar.set_message("simulating");
        let tick = || bar.inc(1);
        let (results, timings) = match opts.stiffness_method {
            None => compute(&exps, &tick)?,
            Some(m) => {
                let (own, _) = compute(&exps, &tick)?;
                let over = study::methods::with_stiffness_method(&exps, m);
                let (mut results, timings) = compute(&over, &tick)?;
                let own_method = match exps.first().map(|e| e.model.stiffness_method) {
                    Some(o) if exps.iter().all(|e| e.model.stiffness_method == o) => {
                        study::methods::method_name(o)
                    }
                    _ => "as written",
                };
                results.stiffness_methods =
                    Some(study::methods::compare(&own, &results, own_method, m));
                (results, timings)
            }
        };
        bar.finish_and_clear();
        let t_write = Instant::now();
        let commit = files
            .first()
            .and_then(|f| f.parent())
            .map(|d| {
                if d.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    d
                }
            })
            .and_then(git_commit);
        let meta = RunMeta {
            version: env!("CARGO_PKG_VERSION").to_string(),
            commit,
            run_seconds: start.elapsed().as_secs_f64(),
        };
        report::write_into(&results, &meta, &out)
            .map_err(|e| AppError::Failure(format!("{} ({})", e, opts.out.display())))?;
        let write = t_write.elapsed();
        let claims = results.experiments.iter().flat_map(|e| &e.claims);
        let agree = claims
            .clone()
            .filter(|c| c.verdict == Verdict::Agrees)
            .count();
        let summary = RunSummary {
            experiments: results.experiments.len(),
            figures: results.experiments.iter().map(|e| e.figures.len()).sum(),
            tables: results.experiments.iter().map(|e| e.tables.len()).sum(),
            claims_agree: agree,
            claims_differ: claims.count() - agree,
            seconds: start.elapsed().as_secs_f64(),
        };
        if opts.timings {
            let s = &timings.stages;
            eprintln!("stage timings ({} threads):", rayon::current_num_threads());
            eprintln!("  load + validate     {}", ms(load));
            eprintln!("  stiffness tables    {}", ms(s.stiffness));
            eprintln!("  dynamics (RK4)      {}", ms(s.dynamics));
            eprintln!("  noise + indicators + spectra {}", ms(s.signals));
            eprintln!("  figures + tables    {}", ms(s.outputs));
            eprintln!("  claims              {}", ms(s.claims));
            eprintln!("  render + write      {}", ms(write));
            eprintln!("  total               {}", ms(start.elapsed()));
            eprintln!("per experiment:");
            for (id, d) in &timings.experiments {
                eprintln!("  {id:<28}{}", ms(*d));
            }
        }
        Ok(summary)
    })
}
