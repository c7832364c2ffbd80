//! Helpers shared by the integration tests that write experiment files (each test crate uses
//! some of them).
#![allow(dead_code)]

use gearcrack::experiment::{Experiment, InputError};
use gearcrack::study;
use std::path::{Path, PathBuf};

/// Copies the paper's base file to `dir/base/paper.yaml`, for experiment files written in `dir`
/// (`base: base/paper.yaml`).
pub fn with_base(dir: &Path) {
    let base = dir.join("base");
    std::fs::create_dir_all(&base).unwrap();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    std::fs::copy(
        root.join("experiments/base/paper.yaml"),
        base.join("paper.yaml"),
    )
    .unwrap();
}

/// Writes `body` as `dir/name` next to a copy of the paper's base file (`base/paper.yaml`).
pub fn experiment_file(dir: &Path, name: &str, body: &str) -> PathBuf {
    with_base(dir);
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

/// Writes `body` as `dir/name` (with the base file) and loads it through the study, with the
/// preflight.
pub fn load(dir: &Path, name: &str, body: &str) -> Result<Experiment, InputError> {
    study::load_all(&[experiment_file(dir, name, body)]).map(|mut v| v.remove(0))
}
