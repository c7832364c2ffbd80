//! The sweep benchmark (docs/benchmarks.md): N single-crack cases (CLP 0–45 % on tooth #1) with
//! one `indicator_trend`, computed and written as a report as `gearcrack run` does; prints the
//! wall time, the process CPU time and the peak resident memory (VmHWM).
//!
//! `cargo bench --bench sweep -- 100000` (default 10 000 cases). Up to 10 000 cases (the most
//! one sweep may hold) the cases are those of benches/data/sweep-10k.yaml; beyond, the sweep is
//! repeated as further sweeps, each with its crack lengths scaled by a factor just below 1, so
//! that every case is its own crack state (its own simulation) and its own noise stream.

use gearcrack::{app, report, study};
use std::path::PathBuf;
use std::time::Instant;

fn status_kb(field: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(field))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// User + system CPU seconds of this process (/proc/self/stat, clock ticks of 1/100 s).
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/stat").ok()?;
    let after = &s[s.rfind(')')? + 2..];
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn main() {
    let n: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(10_000);
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let file = root.join("benches/data/sweep-10k.yaml");
    let mut exps = study::load_all(&[file]).expect("the benchmark experiment loads");
    let exp = &mut exps[0];
    let template = exp.sweeps[0].clone();
    exp.sweeps.clear();
    let mut left = n;
    let mut k = 0;
    while left > 0 {
        let mut sw = template.clone();
        sw.id = if k == 0 {
            "clp".into()
        } else {
            format!("clp-{k}")
        };
        sw.cases.truncate(left.min(template.cases.len()));
        let scale = 1.0 - 1e-6 * k as f64;
        for c in &mut sw.cases {
            c.cracks.lengths.iter_mut().for_each(|q| *q *= scale);
        }
        left -= sw.cases.len();
        exp.sweeps.push(sw);
        k += 1;
    }
    let cases: usize = exp.sweeps.iter().map(|s| s.cases.len()).sum();
    let start = Instant::now();
    let (results, timings) = app::compute(&exps, &|| {}).expect("the sweep computes");
    let computed = start.elapsed();
    let out = tempfile::tempdir().expect("a temporary directory");
    let meta = report::RunMeta {
        version: env!("CARGO_PKG_VERSION").into(),
        commit: None,
        run_seconds: 0.0,
    };
    report::write(&results, &meta, &out.path().join("report")).expect("the report is written");
    let wall = start.elapsed();
    println!(
        "sweep of {cases} cases ({} sweeps, {} simulations): compute {:.2} s, with the report {:.2} s wall; CPU {:.2} s (dynamics {:.2} s, signals {:.2} s); peak RSS {} MB",
        exps[0].sweeps.len(),
        timings.stages.simulations,
        computed.as_secs_f64(),
        wall.as_secs_f64(),
        cpu_seconds().unwrap_or(f64::NAN),
        timings.stages.dynamics.as_secs_f64(),
        timings.stages.signals.as_secs_f64(),
        status_kb("VmHWM:").map_or(0, |kb| kb / 1024)
    );
}
