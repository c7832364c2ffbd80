//! Structure-aware fuzzing of the typed experiment (the generator is fuzz/src/typed.rs): an
//! experiment generated with `arbitrary`, within and beyond the valid ranges, through loading,
//! validation and the physics preflight (`gearcrack check`, no dynamics). No panic, and every
//! refusal names a field. The corpus (fuzz/corpus/typed) is replayed by tests/fuzz_corpus.rs.
#![no_main]

#[path = "../src/typed.rs"]
mod typed;

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::LazyLock;

/// The repository's experiments/ folder (the generated file's `base: base/paper.yaml` resolves).
static EXPERIMENTS: LazyLock<PathBuf> =
    LazyLock::new(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../experiments"));

fuzz_target!(|data: &[u8]| {
    let _ = typed::check(&EXPERIMENTS, data);
});
