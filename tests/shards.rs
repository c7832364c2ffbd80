//! Shards for a cluster: `gearcrack run FILE --shard I/N --out DIR` in separate processes, then
//! `gearcrack merge DIR... --out OUT`, whose results.json must be byte-identical to an unsharded
//! run's; a missing or a duplicate shard is refused by name (exit code 2).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_gearcrack"))
}

/// A sweep of seven crack states with a time signal, a spectrum and a trend: kept signals and
/// summaries both cross the shards.
const SWEEPS: &str = "title: shards
base: base/paper.yaml
sweeps:
  - id: clp
    single_crack: {clp_percent: [0, 10, 20, 25, 30, 40, 45]}
  - id: again
    single_crack: {clp_percent: [0, 25, 45]}
outputs:
  - {kind: time_signal, id: sig, sweep: clp, case: 5, signal: residual}
  - {kind: spectrum, id: spec, sweep: again, case: 2, signal: residual, count_peaks_khz: [4, 5]}
  - {kind: indicator_trend, id: trend, sweep: clp, signal: residual, quantity: percent_change}
  - {kind: spectral_peak_trend, id: peaks, sweeps: [clp, again], signal: residual, quantity: value}
  - {kind: dynamics_summary, id: forces, sweeps: [clp, again]}
claims:
  - {kind: monotonic, id: ku, statement: KU rises, sweep: clp, metrics: [ku], direction: increasing}
  - {kind: peak_count, id: count, statement: peaks, sweep: again, signal: residual, band_khz: [4, 5], cases: [1, 2]}
";

fn experiment(dir: &Path) -> PathBuf {
    common::experiment_file(dir, "shards.yaml", SWEEPS)
}

fn ok(o: Output) -> Output {
    assert!(
        o.status.success(),
        "gearcrack failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn shard(file: &Path, i: usize, n: usize, out: &Path) -> std::process::Child {
    bin()
        .arg("run")
        .arg(file)
        .arg("--shard")
        .arg(format!("{i}/{n}"))
        .arg("--out")
        .arg(out)
        .arg("--jobs")
        .arg("1")
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("gearcrack starts")
}

/// The four shard directories of a run, computed by four processes at once.
fn four_shards(dir: &Path, file: &Path) -> Vec<PathBuf> {
    let outs: Vec<PathBuf> = (0..4).map(|i| dir.join(format!("shard-{i}"))).collect();
    let children: Vec<_> = outs
        .iter()
        .enumerate()
        .map(|(i, o)| shard(file, i, 4, o))
        .collect();
    for mut c in children {
        assert!(c.wait().unwrap().success());
    }
    outs
}

fn merge(dirs: &[&Path], out: &Path) -> Output {
    bin()
        .arg("merge")
        .args(dirs)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn four_shards_merge_into_the_unsharded_results_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path());
    let full = dir.path().join("full");
    ok(bin()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(&full)
        .output()
        .unwrap());
    let shards = four_shards(dir.path(), &file);
    for s in &shards {
        assert!(s.join("gearcrack-shard.json").is_file());
        assert!(
            s.join(".gearcrack-report").is_file(),
            "written through src/paths"
        );
    }
    let merged = dir.path().join("merged");
    // any order of the directories
    let order: Vec<&Path> = [2, 0, 3, 1].iter().map(|&i| shards[i].as_path()).collect();
    ok(merge(&order, &merged));
    let a = std::fs::read(full.join("results.json")).unwrap();
    let b = std::fs::read(merged.join("results.json")).unwrap();
    assert!(a == b, "merged results.json differs from the unsharded run");
    // the figures too
    for f in [
        "figures/shards/sig.svg",
        "figures/shards/spec.svg",
        "data/shards/trend.csv",
    ] {
        assert_eq!(
            std::fs::read(full.join(f)).unwrap(),
            std::fs::read(merged.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn a_missing_or_a_duplicate_shard_is_named_and_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path());
    let shards = four_shards(dir.path(), &file);
    let out = dir.path().join("merged");
    let o = merge(&[&shards[0], &shards[1], &shards[3]], &out);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("shard 2/4 missing"), "{err}");
    assert!(!out.exists(), "nothing written");

    let o = merge(
        &[&shards[0], &shards[1], &shards[1], &shards[2], &shards[3]],
        &out,
    );
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("shard 1/4 is given twice"), "{err}");
    assert!(err.contains("shard-1"), "{err}");
    assert!(!out.exists(), "nothing written");

    // a directory that is no shard
    let o = merge(&[&shards[0], dir.path()], &out);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a gearcrack shard directory"));
}

#[test]
fn a_bad_shard_option_is_a_usage_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path());
    for bad in ["4/4", "1", "a/b", "0/0"] {
        let o = bin()
            .arg("run")
            .arg(&file)
            .arg("--shard")
            .arg(bad)
            .arg("--out")
            .arg(dir.path().join("x"))
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{bad}");
    }
}
