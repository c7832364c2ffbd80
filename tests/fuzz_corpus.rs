//! Replays the fuzz corpora through the fuzz targets' paths as regular tests:
//! fuzz/corpus/load (seeded from experiments/ and grown by `cargo +nightly fuzz run load`) as
//! experiment files, and fuzz/corpus/typed (grown by `cargo +nightly fuzz run typed`) through the
//! structure-aware generator of fuzz/src/typed.rs. Every input gives an experiment or an input
//! error naming a field, never a panic; the seeds from experiments/ are valid.

#[path = "../fuzz/src/typed.rs"]
mod typed;

use std::path::{Path, PathBuf};

fn corpus(dir: &Path) -> Vec<PathBuf> {
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    inputs.sort();
    inputs
}

#[test]
fn every_corpus_input_loads_or_is_refused_without_a_panic() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    // the fuzz target's path: a file of experiments/, so that `base: base/paper.yaml` resolves
    let path = root.join("experiments/fuzz.yaml");
    let inputs = corpus(&root.join("fuzz/corpus/load"));
    assert!(inputs.len() >= 9, "the corpus holds the seeds");
    let mut valid = 0;
    for input in &inputs {
        let bytes = std::fs::read(input).unwrap();
        let result = gearcrack::study::check_bytes(&path, &bytes);
        let name = input.file_name().unwrap().to_string_lossy();
        if name.starts_with("seed-") && name != "seed-paper.yaml" {
            assert!(result.is_ok(), "{name}: {}", result.unwrap_err());
        }
        valid += usize::from(result.is_ok());
    }
    assert!(valid >= 8, "{valid} valid inputs");
}

#[test]
fn every_typed_corpus_input_is_checked_and_every_refusal_names_a_field() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let inputs = corpus(&root.join("fuzz/corpus/typed"));
    assert!(inputs.len() >= 100, "{} inputs", inputs.len());
    let (mut accepted, mut refused) = (0, 0);
    for input in &inputs {
        let bytes = std::fs::read(input).unwrap();
        // panics (with the YAML) when a refusal names no field
        match typed::check(&root.join("experiments"), &bytes) {
            Some(true) => accepted += 1,
            Some(false) => refused += 1,
            None => {}
        }
    }
    // the generator reaches both sides of the validation
    assert!(
        accepted >= 10 && refused >= 10,
        "{accepted} accepted, {refused} refused"
    );
}
