//! The `gearcrack` command line.

use clap::{Parser, Subcommand};
use gearcrack::app::{self, AppError, RunOptions};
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
    },
    /// Write the same report for the named experiment files only.
    Run {
        /// Experiment files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        #[command(flatten)]
        run: RunArgs,
    },
    /// Validate experiment files; writes nothing.
    Check {
        /// Experiment files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
}

#[derive(clap::Args)]
struct RunArgs {
    /// Output directory; replaced only when the whole report was written.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Print the time of each stage to stderr.
    #[arg(long)]
    timings: bool,
}

impl RunArgs {
    fn options(self) -> RunOptions {
        RunOptions {
            out: self.out,
            jobs: self.jobs,
            timings: self.timings,
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Report { experiments, run } => gearcrack::experiment::discover(&experiments)
            .map_err(AppError::from)
            .and_then(|files| {
                let opts = run.options();
                app::run(&files, &opts).map(|s| (s, opts.out))
            })
            .map(|(s, out)| print_summary(&s, &out)),
        Command::Run { files, run } => {
            let opts = run.options();
            app::run(&files, &opts).map(|s| print_summary(&s, &opts.out))
        }
        Command::Check { files } => app::check(&files).map(|exps| {
            for e in exps {
                println!(
                    "ok: {} — {} ({} sweeps, {} outputs, {} claims)",
                    e.source.display(),
                    e.title,
                    e.sweeps.len(),
                    e.outputs.len(),
                    gearcrack::study::claim_count(&e)
                );
            }
        }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}

fn print_summary(s: &app::RunSummary, out: &std::path::Path) {
    println!(
        "report written to {}: {} experiments, {} figures, {} tables; claims: {} agree, {} differ ({:.2} s)",
        out.join("index.html").display(),
        s.experiments,
        s.figures,
        s.tables,
        s.claims_agree,
        s.claims_differ,
        s.seconds
    );
}
