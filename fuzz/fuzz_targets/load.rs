//! The whole path from the bytes of an experiment file to a validated experiment (loading,
//! merging over `experiments/base/paper.yaml`, validation, the study preflight), as `gearcrack
//! check` runs it: any input must give an experiment or an input error, never a panic, an abort
//! or unbounded work. The corpus (fuzz/corpus/load) is replayed by tests/fuzz_corpus.rs.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::LazyLock;

/// As if the input were a file of the repository's experiments/ folder (its base file resolves).
static PATH: LazyLock<PathBuf> =
    LazyLock::new(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../experiments/fuzz.yaml"));

fuzz_target!(|data: &[u8]| {
    let _ = gearcrack::study::check_bytes(&PATH, data);
});
