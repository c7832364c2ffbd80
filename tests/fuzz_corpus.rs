//! Replays the fuzz corpus (fuzz/corpus/load, seeded from experiments/ and grown by
//! `cargo +nightly fuzz run load`) through the fuzz target's path as a regular test: every input
//! gives an experiment or an input error, never a panic; the seeds from experiments/ are valid.

use std::path::PathBuf;

#[test]
fn every_corpus_input_loads_or_is_refused_without_a_panic() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    // the fuzz target's path: a file of experiments/, so that `base: base/paper.yaml` resolves
    let path = root.join("experiments/fuzz.yaml");
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(root.join("fuzz/corpus/load"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    inputs.sort();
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
