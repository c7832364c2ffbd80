//! The `gearcrack` command line.

use clap::{Parser, Subcommand};
use gearcrack::app::{self, AppError, RunOptions};
use gearcrack::params::StiffnessMethod;
use std::path::PathBuf;
use std::process::ExitCode;

/// Reproduces Mohamed, Sassi & Paurobally (2018), "Model-Based Analysis of Spur Gears' Dynamic
/// Behavior in the Presence of Multiple Cracks", from YAML experiment files, as an HTML report.
#[derive(Parser)]
#[command(name = "gearcrack", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Regenerate the full report from every experiment file of a directory.
    Report {
        /// Directory of experiment files (*.yaml).
        #[arg(long, default_value = "experiments")]
        experiments: PathBuf,
        #[command(flatten)]
        run: RunArgs,
        #[command(flatten)]
        compute: ComputeArgs,
    },
    /// Write the same report for the named experiment files only.
    Run {
        /// Experiment files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        #[command(flatten)]
        run: RunArgs,
        #[command(flatten)]
        compute: ComputeArgs,
    },
    /// Build the full report from the directories of every shard of a run (`run --shard I/N`);
    /// its results.json is byte-identical to an unsharded run's.
    Merge {
        /// Shard directories (the --out of each `run --shard I/N`).
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        #[command(flatten)]
        run: RunArgs,
    },
    /// Print the JSON Schema of experiment files (for editors with a YAML language server).
    Schema,
    /// Validate experiment files; writes nothing.
    Check {
        /// Experiment files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
}

#[derive(clap::Args)]
struct RunArgs {
    /// Output directory: absent, empty, or a previous gearcrack report (never a directory of
    /// other files); replaced only when the whole report was written.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// Worker threads (default: one per CPU; at most the number of CPUs unless --force-jobs).
    #[arg(long)]
    jobs: Option<usize>,
    /// Allow --jobs above the number of CPUs (at most 256).
    #[arg(long)]
    force_jobs: bool,
    /// Print the time of each stage to stderr.
    #[arg(long)]
    timings: bool,
    /// Rerun every experiment with this single-tooth stiffness method and report that run; the
    /// scorecard then lists each claim's verdict under both methods.
    #[arg(long, value_parser = ["potential_energy", "finite_element"])]
    stiffness_method: Option<String>,
}

/// How the cases are computed (`report` and `run`).
#[derive(clap::Args)]
struct ComputeArgs {
    /// Compute only shard I of N (0 ≤ I < N) of the cases and write its part into --out, for
    /// `gearcrack merge` (docs/cluster.md).
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    shard: Option<gearcrack::study::Shard>,
    /// Reuse the cases computed before from this cache directory, and store the new ones there.
    #[arg(long, value_name = "DIR")]
    cache: Option<PathBuf>,
}

/// `I/N` with 0 ≤ I < N ≤ 1 000 000.
fn parse_shard(s: &str) -> Result<gearcrack::study::Shard, String> {
    let bad = || format!("`{s}` is not a shard I/N with 0 ≤ I < N (e.g. 0/4 … 3/4)");
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (index, count): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if count == 0 || index >= count || count > 1_000_000 {
        return Err(bad());
    }
    Ok(gearcrack::study::Shard { index, count })
}

impl RunArgs {
    fn options(self, compute: Option<ComputeArgs>) -> RunOptions {
        let (shard, cache) = compute.map_or((None, None), |c| (c.shard, c.cache));
        RunOptions {
            out: self.out,
            jobs: self.jobs,
            force_jobs: self.force_jobs,
            timings: self.timings,
            shard,
            cache,
            stiffness_method: self.stiffness_method.map(|m| match m.as_str() {
                "finite_element" => StiffnessMethod::FiniteElement,
                _ => StiffnessMethod::PotentialEnergy,
            }),
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if matches!(
        cli.command,
        Command::Report { .. } | Command::Run { .. } | Command::Merge { .. }
    ) && let Err(e) = gearcrack::paths::clean_up_on_signals()
    {
        eprintln!("error: cannot watch for signals: {e}");
        return ExitCode::from(1);
    }
    let result = match cli.command {
        Command::Report {
            experiments,
            run,
            compute,
        } => gearcrack::experiment::discover(&experiments)
            .map_err(AppError::from)
            .and_then(|files| {
                let opts = run.options(Some(compute));
                app::run(&files, &opts).map(|s| (s, opts.out))
            })
            .map(|(s, out)| print_summary(&s, &out)),
        Command::Run {
            files,
            run,
            compute,
        } => {
            let opts = run.options(Some(compute));
            app::run(&files, &opts).map(|s| print_summary(&s, &opts.out))
        }
        Command::Merge { dirs, run } => {
            let opts = run.options(None);
            app::merge(&dirs, &opts).map(|s| print_summary(&s, &opts.out))
        }
        Command::Schema => {
            println!(
                "{}",
                serde_json::to_string_pretty(&gearcrack::study::schema()).unwrap_or_default()
            );
            Ok(())
        }
        Command::Check { files } => app::check(&files).map(|exps| {
            for (e, warnings) in exps {
                println!(
                    "ok: {} — {} ({} sweeps, {} outputs, {} claims)",
                    printable(&e.source.display().to_string()),
                    printable(&e.title),
                    e.sweeps.len(),
                    e.outputs.len(),
                    gearcrack::study::claim_count(&e)
                );
                for w in warnings {
                    println!(
                        "warning: {}: {}",
                        printable(&e.source.display().to_string()),
                        printable(&w)
                    );
                }
            }
        }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", printable(&e.to_string()));
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

/// Text from an experiment file or a path, safe for a terminal: control characters (escape
/// sequences, carriage returns, …) other than line breaks are shown as `\u{1b}` and the like,
/// and a backslash as `\\`, so that the text shown reads back unambiguously (tests/properties.rs).
fn printable(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c == '\\' {
                "\\\\".to_string()
            } else if c.is_control() && c != '\n' {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

fn print_summary(s: &app::RunSummary, out: &std::path::Path) {
    if let Some(shard) = s.shard {
        println!(
            "shard {}/{} written to {}: {} experiments, {} cases ({} computed) ({:.2} s)",
            shard.index,
            shard.count,
            printable(&out.display().to_string()),
            s.experiments,
            s.cases,
            s.cases_computed,
            s.seconds
        );
        return;
    }
    if let Some(c) = s.cache {
        println!(
            "cache: {} cases reused, {} computed ({} entries rejected and recomputed)",
            c.reused, s.cases_computed, c.rejected
        );
    }
    println!(
        "report written to {}: {} experiments, {} figures, {} tables; claims: {} agree, {} within noise, {} differ ({:.2} s)",
        printable(&out.join("index.html").display().to_string()),
        s.experiments,
        s.figures,
        s.tables,
        s.claims_agree,
        s.claims_within_noise,
        s.claims_differ,
        s.seconds
    );
}
