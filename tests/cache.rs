//! The results cache (`--cache DIR`): a re-run after editing one case's parameter recomputes only
//! that case, with results byte-identical to a run without the cache; a cache entry with a
//! flipped byte is rejected and recomputed.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_gearcrack"))
}

fn experiment(dir: &Path, clps: &str) -> PathBuf {
    common::experiment_file(
        dir,
        "cached.yaml",
        &format!(
            "title: cache
base: base/paper.yaml
sweeps:
  - id: clp
    single_crack: {{clp_percent: [{clps}]}}
outputs:
  - {{kind: indicator_trend, id: trend, sweep: clp, signal: residual, quantity: percent_change}}
"
        ),
    )
}

/// (reused, computed, rejected) from the run summary, and the results.json.
fn run(file: &Path, out: &Path, cache: Option<&Path>) -> (Option<(usize, usize, usize)>, Vec<u8>) {
    let mut c = bin();
    c.arg("run").arg(file).arg("--out").arg(out);
    if let Some(dir) = cache {
        c.arg("--cache").arg(dir);
    }
    let o = c.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout).into_owned();
    let counts = stdout.lines().find_map(|l| {
        let rest = l.strip_prefix("cache: ")?;
        let n: Vec<usize> = rest
            .split(|c: char| !c.is_ascii_digit())
            .filter(|s| !s.is_empty())
            .map(|s| s.parse().unwrap())
            .collect();
        Some((n[0], n[1], n[2]))
    });
    (counts, std::fs::read(out.join("results.json")).unwrap())
}

fn cache_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(cache_files(&p));
        } else if p.extension().is_some_and(|x| x == "case") {
            out.push(p);
        }
    }
    out.sort();
    out
}

#[test]
fn editing_one_case_recomputes_only_that_case() {
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    let file = experiment(dir.path(), "0, 15, 30, 45");
    let (counts, _) = run(&file, &dir.path().join("r1"), Some(&cache));
    assert_eq!(counts, Some((0, 4, 0)));
    assert_eq!(cache_files(&cache).len(), 4);
    // the same again: everything from the cache
    let (counts, _) = run(&file, &dir.path().join("r2"), Some(&cache));
    assert_eq!(counts, Some((4, 0, 0)));
    // one crack length edited
    let file = experiment(dir.path(), "0, 15, 30, 40");
    let (counts, cached) = run(&file, &dir.path().join("r3"), Some(&cache));
    assert_eq!(counts, Some((3, 1, 0)));
    let (none, uncached) = run(&file, &dir.path().join("r4"), None);
    assert_eq!(none, None);
    assert!(
        cached == uncached,
        "results through the cache differ from a run without it"
    );
}

#[test]
fn a_flipped_byte_in_a_cache_entry_is_recomputed() {
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    let file = experiment(dir.path(), "0, 20, 45");
    let (_, first) = run(&file, &dir.path().join("r1"), Some(&cache));
    let files = cache_files(&cache);
    assert_eq!(files.len(), 3);
    let mut bytes = std::fs::read(&files[1]).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 0x04;
    std::fs::write(&files[1], &bytes).unwrap();
    let (counts, again) = run(&file, &dir.path().join("r2"), Some(&cache));
    assert_eq!(counts, Some((2, 1, 1)));
    assert!(first == again);
    // the entry was rewritten and is trusted again
    let (counts, _) = run(&file, &dir.path().join("r3"), Some(&cache));
    assert_eq!(counts, Some((3, 0, 0)));
}

#[test]
fn a_directory_of_other_files_is_not_used_as_a_cache() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "0, 45");
    let mine = dir.path().join("mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::write(mine.join("notes.txt"), "keep").unwrap();
    let o = bin()
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(dir.path().join("r"))
        .arg("--cache")
        .arg(&mine)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(mine.join("notes.txt")).unwrap(),
        "keep"
    );
}
