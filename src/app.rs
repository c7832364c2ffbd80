//! The commands behind the CLI: load and validate experiments, compute them, write the report.

use crate::experiment::{Experiment, InputError};
use crate::paths::{self, OutputError};
use crate::report::{self, RunMeta};
use crate::results::{StudyResults, Verdict};
use crate::study::{self, CaseCache, Compute, Shard, ShardPart, Timings};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::{Deserialize, Serialize};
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
    /// Compute only this shard of the cases and write its part into `out` (`--shard I/N`).
    pub shard: Option<Shard>,
    /// The results cache directory (`--cache DIR`).
    pub cache: Option<PathBuf>,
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
    /// Claims that differ only by steps inside the noise band (the scorecard's "within noise").
    pub claims_within_noise: usize,
    pub claims_differ: usize,
    pub seconds: f64,
    /// Cases analysed in this run (the rest came from the cache), of `cases` in all.
    pub cases_computed: usize,
    pub cases: usize,
    /// How the run used the cache, when it had one.
    pub cache: Option<study::CacheStats>,
    /// The shard whose part was written (`--shard`), instead of a report.
    pub shard: Option<Shard>,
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

/// Computes every experiment (simulations in parallel inside each); `tick` after each case.
pub fn compute(
    exps: &[Experiment],
    tick: &(dyn Fn() + Sync),
) -> Result<(StudyResults, ComputeTimings), AppError> {
    compute_with(exps, None, tick)
}

fn failure(e: &Experiment, err: study::StudyError) -> AppError {
    AppError::Failure(format!(
        "experiment `{}` ({}): {err}",
        e.id,
        e.source.display()
    ))
}

/// [`compute`], each case through the cache when one is given.
pub fn compute_with(
    exps: &[Experiment],
    cache: Option<&CaseCache>,
    tick: &(dyn Fn() + Sync),
) -> Result<(StudyResults, ComputeTimings), AppError> {
    let (results, timings, _) = compute_each(exps, cache, tick, false)?;
    Ok((results, timings))
}

/// [`compute_with`], and with `render` each experiment's figure files rendered as soon as it
/// is computed (so that its rendering overlaps the computation of the others).
fn compute_each(
    exps: &[Experiment],
    cache: Option<&CaseCache>,
    tick: &(dyn Fn() + Sync),
    render: bool,
) -> Result<(StudyResults, ComputeTimings, Vec<report::FigureFiles>), AppError> {
    // The experiments are independent: they run side by side on the worker threads (each
    // also parallel over its cases), and their results are taken in the given order, so the
    // report does not depend on the thread count; the first failing experiment in that order
    // is the one reported.
    use rayon::prelude::*;
    let computed: Vec<_> = exps
        .par_iter()
        .map(|e| {
            let start = Instant::now();
            let cx = Compute {
                shard: Shard::ALL,
                cache,
                tick,
            };
            let (r, st) = study::run_with(e, cx).map_err(|err| failure(e, err))?;
            let files = if render {
                let f = report::render_experiment(&r)
                    .map_err(|err| AppError::Failure(format!("experiment `{}`: {err}", e.id)))?;
                Some(f)
            } else {
                None
            };
            Ok::<_, AppError>((r, st, start.elapsed(), files))
        })
        .collect();
    let mut results = Vec::with_capacity(exps.len());
    let mut files = Vec::new();
    let mut t = ComputeTimings::default();
    for (e, c) in exps.iter().zip(computed) {
        let (r, st, elapsed, f) = c?;
        t.stages += st;
        t.experiments.push((e.id.clone(), elapsed));
        results.push(r);
        files.extend(f);
    }
    Ok((
        StudyResults {
            experiments: results,
            stiffness_methods: None,
        },
        t,
        files,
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
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} cases ({elapsed}, ETA {eta})")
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
        if opts.shard.is_some() && opts.stiffness_method.is_some() {
            return Err(AppError::Usage(
                "--shard and --stiffness-method cannot be combined: shard each method's run separately (set model.stiffness_method in the experiments)".into(),
            ));
        }
        let shard = opts.shard.unwrap_or(Shard::ALL);
        let runs = 1 + opts.stiffness_method.is_some() as usize;
        let total: usize = runs
            * exps
                .iter()
                .map(|e| study::case_count(e, shard))
                .sum::<usize>();
        let cache = opts
            .cache
            .as_deref()
            .map(CaseCache::open)
            .transpose()
            .map_err(|e| AppError::Usage(e.to_string()))?;
        let bar = progress_bar(total);
        bar.set_message(if opts.shard.is_some() {
            format!("shard {}/{}", shard.index, shard.count)
        } else {
            "analysing".into()
        });
        let tick = || bar.inc(1);
        if let Some(shard) = opts.shard {
            let r = write_shard(files, &exps, shard, cache.as_ref(), &tick, &out);
            bar.finish_and_clear();
            let (computed, cases) = r?;
            return Ok(RunSummary {
                experiments: exps.len(),
                figures: 0,
                tables: 0,
                claims_agree: 0,
                claims_within_noise: 0,
                claims_differ: 0,
                seconds: start.elapsed().as_secs_f64(),
                cases_computed: computed,
                cases,
                cache: cache.map(|c| c.stats()),
                shard: Some(shard),
            });
        }
        // the git commit is asked for while the experiments compute
        let commit_dir = files
            .first()
            .and_then(|f| f.parent())
            .map(|d| {
                if d.as_os_str().is_empty() {
                    PathBuf::from(".")
                } else {
                    d.to_path_buf()
                }
            });
        let commit_job = std::thread::spawn(move || commit_dir.and_then(|d| git_commit(&d)));
        let (results, timings, rendered) = match opts.stiffness_method {
            None => compute_each(&exps, cache.as_ref(), &tick, true)?,
            Some(m) => {
                let (own, _) = compute_with(&exps, cache.as_ref(), &tick)?;
                let over = study::methods::with_stiffness_method(&exps, m);
                let (mut results, timings) = compute_with(&over, cache.as_ref(), &tick)?;
                let own_method = match exps.first().map(|e| e.model.stiffness_method) {
                    Some(o) if exps.iter().all(|e| e.model.stiffness_method == o) => {
                        study::methods::method_name(o)
                    }
                    _ => "as written",
                };
                results.stiffness_methods =
                    Some(study::methods::compare(&own, &results, own_method, m));
                (results, timings, Vec::new())
            }
        };
        bar.finish_and_clear();
        let t_write = Instant::now();
        let commit = commit_job.join().unwrap_or(None);
        let meta = RunMeta {
            version: env!("CARGO_PKG_VERSION").to_string(),
            commit,
            run_seconds: start.elapsed().as_secs_f64(),
        };
        let written = if rendered.is_empty() {
            report::write_into(&results, &meta, &out)
        } else {
            report::write_rendered(&results, &rendered, &meta, &out)
        };
        written.map_err(|e| AppError::Failure(format!("{} ({})", e, opts.out.display())))?;
        let write = t_write.elapsed();
        let summary = summary_of(
            &results,
            start,
            timings.stages.cases_computed,
            total,
            cache.map(|c| c.stats()),
        );
        if opts.timings {
            print_timings(&timings, load, write, start.elapsed());
        }
        Ok(summary)
    })
}

/// The summary of a written report.
fn summary_of(
    results: &StudyResults,
    start: Instant,
    cases_computed: usize,
    cases: usize,
    cache: Option<study::CacheStats>,
) -> RunSummary {
    let count = |v: Verdict| {
        results
            .experiments
            .iter()
            .flat_map(|e| &e.claims)
            .filter(|c| c.verdict == v)
            .count()
    };
    RunSummary {
        experiments: results.experiments.len(),
        figures: results.experiments.iter().map(|e| e.figures.len()).sum(),
        tables: results.experiments.iter().map(|e| e.tables.len()).sum(),
        claims_agree: count(Verdict::Agrees),
        claims_within_noise: count(Verdict::WithinNoise),
        claims_differ: count(Verdict::Differs),
        seconds: start.elapsed().as_secs_f64(),
        cases_computed,
        cases,
        cache,
        shard: None,
    }
}

fn print_timings(timings: &ComputeTimings, load: Duration, write: Duration, total: Duration) {
    {
        {
            let s = &timings.stages;
            eprintln!("stage timings ({} threads):", rayon::current_num_threads());
            eprintln!("  load + validate     {}", ms(load));
            eprintln!("  stiffness tables    {}", ms(s.stiffness));
            eprintln!("  dynamics (RK4, CPU) {}", ms(s.dynamics));
            eprintln!("  noise + indicators + spectra (CPU) {}", ms(s.signals));
            eprintln!("  figures + tables    {}", ms(s.outputs));
            eprintln!("  claims              {}", ms(s.claims));
            eprintln!("  render + write      {}", ms(write));
            eprintln!("  total               {}", ms(total));
            eprintln!("per experiment:");
            for (id, d) in &timings.experiments {
                eprintln!("  {id:<28}{}", ms(*d));
            }
        }
    }
}

/// The manifest of a shard directory (`gearcrack run --shard I/N --out DIR`).
#[derive(Debug, Serialize, Deserialize)]
struct ShardManifest {
    format: String,
    gearcrack: String,
    shard: usize,
    count: usize,
    experiments: Vec<ManifestEntry>,
}

#[derive(Debug, Serialize, Deserialize)]
struct ManifestEntry {
    id: String,
    /// The experiment file, as an absolute path (the merge reads it again).
    source: PathBuf,
    fingerprint: String,
    /// The part's file, relative to the shard directory.
    part: PathBuf,
}

const SHARD_FORMAT: &str = "gearcrack-shard 1";

/// Computes one shard's part of every experiment and writes the parts with their manifest into
/// `out` (replaced atomically, like a report); returns (cases computed, cases of the shard).
fn write_shard(
    files: &[PathBuf],
    exps: &[Experiment],
    shard: Shard,
    cache: Option<&CaseCache>,
    tick: &(dyn Fn() + Sync),
    out: &paths::OutputGuard,
) -> Result<(usize, usize), AppError> {
    let mut parts = Vec::with_capacity(exps.len());
    let mut computed = 0;
    let mut cases = 0;
    for e in exps {
        let cx = Compute { shard, cache, tick };
        let (part, t) = study::run_shard(e, cx).map_err(|err| failure(e, err))?;
        computed += t.cases_computed;
        cases += part.cases.len();
        parts.push(part);
    }
    let mut manifest = ShardManifest {
        format: SHARD_FORMAT.into(),
        gearcrack: env!("CARGO_PKG_VERSION").into(),
        shard: shard.index,
        count: shard.count,
        experiments: Vec::new(),
    };
    for (f, (e, p)) in files.iter().zip(exps.iter().zip(&parts)) {
        let source = std::fs::canonicalize(f)
            .map_err(|err| AppError::Failure(format!("cannot resolve `{}`: {err}", f.display())))?;
        manifest.experiments.push(ManifestEntry {
            id: e.id.clone(),
            source,
            fingerprint: p.fingerprint.clone(),
            part: paths::shard_part(&e.id),
        });
    }
    out.write(|dir| -> Result<(), std::io::Error> {
        for (m, p) in manifest.experiments.iter().zip(&parts) {
            let path = dir.join(&m.part);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent)?;
            }
            std::fs::write(path, serde_json::to_vec(p).map_err(std::io::Error::other)?)?;
        }
        std::fs::write(
            paths::shard_manifest(dir),
            serde_json::to_vec_pretty(&manifest).map_err(std::io::Error::other)?,
        )
    })
    .map_err(|e| AppError::Failure(format!("cannot write the shard: {e}")))?;
    Ok((computed, cases))
}

/// One shard directory given to `merge`.
struct GivenShard {
    dir: PathBuf,
    manifest: ShardManifest,
}

fn read_manifest(dir: &Path) -> Result<ShardManifest, AppError> {
    let path = paths::shard_manifest(dir);
    let bytes = std::fs::read(&path).map_err(|e| {
        AppError::Usage(format!(
            "`{}` is not a gearcrack shard directory: cannot read `{}` ({e})\n  hint: give the --out directories of `gearcrack run --shard I/N`",
            dir.display(),
            path.display()
        ))
    })?;
    let m: ShardManifest = serde_json::from_slice(&bytes).map_err(|e| {
        AppError::Usage(format!("`{}`: not a shard manifest ({e})", path.display()))
    })?;
    if m.format != SHARD_FORMAT || m.gearcrack != env!("CARGO_PKG_VERSION") {
        return Err(AppError::Usage(format!(
            "`{}` was written by gearcrack {} ({}); this is gearcrack {} ({SHARD_FORMAT})\n  hint: compute every shard with the same gearcrack",
            path.display(),
            m.gearcrack,
            m.format,
            env!("CARGO_PKG_VERSION")
        )));
    }
    Ok(m)
}

/// Checks that the shard directories hold every shard of one run exactly once; the shards in
/// index order.
fn check_shards(mut given: Vec<GivenShard>) -> Result<Vec<GivenShard>, AppError> {
    let Some(first) = given.first() else {
        return Err(AppError::Usage(
            "`merge` needs at least one shard directory".into(),
        ));
    };
    let count = first.manifest.count;
    let name = |g: &GivenShard| format!("{}/{}", g.manifest.shard, g.manifest.count);
    if let Some(g) = given.iter().find(|g| g.manifest.count != count) {
        return Err(AppError::Usage(format!(
            "shard {} in `{}` belongs to a run of {} shards, shard {} in `{}` to one of {count}\n  hint: merge the shards of one run",
            name(g),
            g.dir.display(),
            g.manifest.count,
            name(first),
            first.dir.display()
        )));
    }
    let ids = |g: &GivenShard| -> Vec<(String, String)> {
        g.manifest
            .experiments
            .iter()
            .map(|e| (e.id.clone(), e.fingerprint.clone()))
            .collect()
    };
    if let Some(g) = given.iter().find(|g| ids(g) != ids(first)) {
        return Err(AppError::Usage(format!(
            "shard {} in `{}` computed other experiments (or other versions of them) than shard {} in `{}`\n  hint: compute every shard from the same experiment files",
            name(g),
            g.dir.display(),
            name(first),
            first.dir.display()
        )));
    }
    given.sort_by_key(|g| g.manifest.shard);
    for w in given.windows(2) {
        if w[0].manifest.shard == w[1].manifest.shard {
            return Err(AppError::Usage(format!(
                "shard {} is given twice: `{}` and `{}`\n  hint: give each shard's directory once",
                name(&w[0]),
                w[0].dir.display(),
                w[1].dir.display()
            )));
        }
    }
    let missing: Vec<String> = (0..count)
        .filter(|i| given.iter().all(|g| g.manifest.shard != *i))
        .map(|i| format!("{i}/{count}"))
        .collect();
    if !missing.is_empty() {
        return Err(AppError::Usage(format!(
            "shard{} {} missing: the merge needs all {count} shards\n  hint: run `gearcrack run … --shard I/{count}` for the missing ones and give their directories",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", ")
        )));
    }
    Ok(given)
}

/// Builds the full report from the parts of every shard (`gearcrack merge DIR... --out OUT`);
/// its `results.json` is byte-identical to an unsharded run's.
pub fn merge(dirs: &[PathBuf], opts: &RunOptions) -> Result<RunSummary, AppError> {
    let start = Instant::now();
    let given = dirs
        .iter()
        .map(|d| {
            Ok(GivenShard {
                dir: d.clone(),
                manifest: read_manifest(d)?,
            })
        })
        .collect::<Result<Vec<_>, AppError>>()?;
    let given = check_shards(given)?;
    let out = paths::prepare_output(&opts.out)?;
    let sources: Vec<PathBuf> = given[0]
        .manifest
        .experiments
        .iter()
        .map(|e| e.source.clone())
        .collect();
    let exps = study::load_all(&sources)?;
    let mut results = Vec::with_capacity(exps.len());
    let mut timings = ComputeTimings::default();
    for (k, e) in exps.iter().enumerate() {
        let entry = &given[0].manifest.experiments[k];
        if study::fingerprint(e) != entry.fingerprint {
            return Err(AppError::Usage(format!(
                "`{}` changed since the shards were computed\n  hint: compute the shards again",
                e.source.display()
            )));
        }
        let parts = given
            .iter()
            .map(|g| {
                let path = g.dir.join(&g.manifest.experiments[k].part);
                let bytes = std::fs::read(&path).map_err(|err| {
                    AppError::Usage(format!(
                        "cannot read the shard part `{}`: {err}",
                        path.display()
                    ))
                })?;
                let p: ShardPart = serde_json::from_slice(&bytes).map_err(|err| {
                    AppError::Usage(format!("`{}`: not a shard part ({err})", path.display()))
                })?;
                if p.experiment != e.id
                    || p.shard != g.manifest.shard
                    || p.count != g.manifest.count
                {
                    return Err(AppError::Usage(format!(
                        "`{}` is not the part of `{}` of shard {}/{}",
                        path.display(),
                        e.id,
                        g.manifest.shard,
                        g.manifest.count
                    )));
                }
                Ok(p)
            })
            .collect::<Result<Vec<_>, AppError>>()?;
        let t0 = Instant::now();
        let (r, st) = study::merge(e, &parts).map_err(|err| failure(e, err))?;
        timings.stages += st;
        timings.experiments.push((e.id.clone(), t0.elapsed()));
        results.push(r);
    }
    let results = StudyResults {
        experiments: results,
        stiffness_methods: None,
    };
    let t_write = Instant::now();
    let meta = RunMeta {
        version: env!("CARGO_PKG_VERSION").to_string(),
        commit: sources
            .first()
            .and_then(|f| f.parent())
            .and_then(git_commit),
        run_seconds: start.elapsed().as_secs_f64(),
    };
    report::write_into(&results, &meta, &out)
        .map_err(|e| AppError::Failure(format!("{} ({})", e, opts.out.display())))?;
    if opts.timings {
        print_timings(&timings, Duration::ZERO, t_write.elapsed(), start.elapsed());
    }
    Ok(summary_of(&results, start, 0, 0, None))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::{Claim, ExperimentResult};

    fn claim(id: &str, verdict: Verdict) -> Claim {
        Claim {
            id: id.into(),
            statement: format!("claim {id}"),
            paper_figure: None,
            paper_value: "rises".into(),
            observed: "rises".into(),
            verdict,
            number: None,
        }
    }

    #[test]
    fn the_summary_counts_within_noise_apart_as_the_scorecard_does() {
        let claims = vec![
            claim("a", Verdict::Agrees),
            claim("b", Verdict::WithinNoise),
            claim("c", Verdict::WithinNoise),
            claim("d", Verdict::Differs),
            claim("e", Verdict::Agrees),
        ];
        let results = StudyResults {
            stiffness_methods: None,
            experiments: vec![ExperimentResult {
                id: "e".into(),
                title: "t".into(),
                description: String::new(),
                source: "experiments/e.yaml".into(),
                parameters: Vec::new(),
                assumptions: Vec::new(),
                flags: Vec::new(),
                figures: Vec::new(),
                tables: Vec::new(),
                claims,
            }],
        };
        let s = summary_of(&results, Instant::now(), 0, 0, None);
        assert_eq!(
            (s.claims_agree, s.claims_within_noise, s.claims_differ),
            (2, 2, 1)
        );
        // the page's headline counts the same claims the same way
        let meta = RunMeta {
            version: "0".into(),
            commit: None,
            run_seconds: 0.0,
        };
        let html = report::html::render(&results, &[Vec::new()], &meta).unwrap();
        assert!(
            html.contains("2 of 5 reproduce, 2 within noise"),
            "headline not found"
        );
    }
}
