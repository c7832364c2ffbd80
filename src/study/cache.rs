//! The results cache (`--cache DIR`): each case's [`CaseSummary`] stored under a SHA-256 of every
//! input that affects it — the experiment's pair, crack path, operating, simulation, model and
//! analysis parameters, the case and its sweep's healthy reference case, its noise stream key,
//! what the outputs ask of the spectra, the gearcrack version and the running executable — so
//! that a re-run after editing one experiment recomputes only the cases whose inputs changed.
//!
//! An entry is one file `<key[..2]>/<key>.case`: a header line `gearcrack-case-cache 1 <key>
//! <sha256 of the payload>`, then the summary as JSON. An entry whose header, key or checksum
//! does not match, or whose payload does not parse, is counted as rejected and recomputed, never
//! trusted. Entries are written atomically ([`crate::paths::write_file_atomically`]).

use super::needs::Needs;
use super::summary::{CaseSummary, noise_case_key};
use crate::experiment::Experiment;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

const HEADER: &str = "gearcrack-case-cache 1";
/// The marker of a cache directory: gearcrack writes only into a directory that is absent,
/// empty or holds it.
pub const CACHE_MARKER: &str = ".gearcrack-cache";

/// Why a cache directory cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum CacheError {
    #[error(
        "refusing to use `{}` as the cache: {reason}\n  hint: give --cache an absent or empty directory, or one gearcrack made a cache"
    , path.display())]
    Refused { path: PathBuf, reason: String },
}

/// How a run used the cache.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CacheStats {
    /// Cases taken from the cache.
    pub reused: usize,
    /// Entries found but rejected (corrupt or foreign) and recomputed.
    pub rejected: usize,
    /// Cases computed and stored.
    pub stored: usize,
}

/// A cache directory.
#[derive(Debug)]
pub struct CaseCache {
    dir: PathBuf,
    reused: AtomicUsize,
    rejected: AtomicUsize,
    stored: AtomicUsize,
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// SHA-256 of the running executable (the code the summaries come from), computed once.
fn executable_hash() -> &'static str {
    static HASH: OnceLock<String> = OnceLock::new();
    HASH.get_or_init(|| {
        std::env::current_exe()
            .and_then(std::fs::read)
            .map(|b| sha256_hex(&b))
            .unwrap_or_else(|_| "unknown executable".into())
    })
}

impl CaseCache {
    /// Opens (creating it if absent) the cache directory `dir`; a non-empty directory without
    /// the cache marker is refused.
    pub fn open(dir: &Path) -> Result<Self, CacheError> {
        let refused = |reason: String| CacheError::Refused {
            path: dir.to_path_buf(),
            reason,
        };
        match std::fs::read_dir(dir) {
            Ok(mut entries) => {
                let marked = dir.join(CACHE_MARKER).is_file();
                if !marked && entries.next().is_some() {
                    return Err(refused(
                        "the directory holds files and is not a gearcrack cache".into(),
                    ));
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(refused(e.to_string())),
        }
        std::fs::create_dir_all(dir).map_err(|e| refused(e.to_string()))?;
        let marker = dir.join(CACHE_MARKER);
        if !marker.is_file() {
            crate::paths::write_file_atomically(
                &marker,
                b"gearcrack results cache; gearcrack may replace any file here\n",
            )
            .map_err(|e| refused(e.to_string()))?;
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            reused: AtomicUsize::new(0),
            rejected: AtomicUsize::new(0),
            stored: AtomicUsize::new(0),
        })
    }

    pub fn stats(&self) -> CacheStats {
        CacheStats {
            reused: self.reused.load(Ordering::Relaxed),
            rejected: self.rejected.load(Ordering::Relaxed),
            stored: self.stored.load(Ordering::Relaxed),
        }
    }

    fn path(&self, key: &str) -> PathBuf {
        self.dir.join(&key[..2]).join(format!("{key}.case"))
    }

    /// The summary stored under `key`, if an entry exists and checks out.
    pub fn get(&self, key: &str) -> Option<CaseSummary> {
        let bytes = std::fs::read(self.path(key)).ok()?;
        match parse_entry(&bytes, key) {
            Some(s) => {
                self.reused.fetch_add(1, Ordering::Relaxed);
                Some(s)
            }
            None => {
                self.rejected.fetch_add(1, Ordering::Relaxed);
                None
            }
        }
    }

    /// Stores `summary` under `key` (a failed write only loses the entry).
    pub fn put(&self, key: &str, summary: &CaseSummary) {
        let Ok(payload) = serde_json::to_vec(summary) else {
            return;
        };
        let mut bytes = format!("{HEADER} {key} {}\n", sha256_hex(&payload)).into_bytes();
        bytes.extend_from_slice(&payload);
        let path = self.path(key);
        let written = path
            .parent()
            .map_or(Ok(()), std::fs::create_dir_all)
            .and_then(|()| crate::paths::write_file_atomically(&path, &bytes));
        if written.is_ok() {
            self.stored.fetch_add(1, Ordering::Relaxed);
        }
    }
}

/// The summary of an entry's bytes, if its header names `key` and its checksum matches.
fn parse_entry(bytes: &[u8], key: &str) -> Option<CaseSummary> {
    let nl = bytes.iter().position(|&b| b == b'\n')?;
    let header = std::str::from_utf8(&bytes[..nl]).ok()?;
    let payload = &bytes[nl + 1..];
    let rest = header.strip_prefix(HEADER)?.strip_prefix(' ')?;
    let (k, sum) = rest.split_once(' ')?;
    if k != key || sum != sha256_hex(payload) {
        return None;
    }
    serde_json::from_slice(payload).ok()
}

/// The cache keys of an experiment's cases.
pub struct CaseKeys<'a> {
    exp: &'a Experiment,
    /// Hash state of everything the cases share.
    common: Sha256,
}

impl<'a> CaseKeys<'a> {
    pub fn new(exp: &'a Experiment, needs: &Needs) -> Self {
        let mut common = Sha256::new();
        common.update(format!(
            "{HEADER}\nversion {}\nexecutable {}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\nspectra {}\nbands {:?}\n",
            env!("CARGO_PKG_VERSION"),
            executable_hash(),
            exp.pair,
            exp.crack_path,
            exp.operating,
            exp.simulation,
            exp.model,
            exp.analysis,
            needs.spectra,
            needs.peak_bands,
        ));
        Self { exp, common }
    }

    /// The key of case `c` of sweep `s` (64 hex digits).
    pub fn key(&self, s: usize, c: usize) -> String {
        let sweep = &self.exp.sweeps[s];
        let mut h = self.common.clone();
        h.update(format!(
            "case {:?}\nreference {:?}\nnoise key {} reference {}\n",
            sweep.cases[c],
            sweep.cases[0],
            noise_case_key(s, c),
            c == 0
        ));
        // a sweep's own pair and model (never the cases of another pair)
        if let Some(p) = &sweep.params {
            h.update(format!("sweep pair {p:?}\n"));
        }
        hex(&h.finalize())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::summary::SignalSummary;

    fn summary() -> CaseSummary {
        let sig = SignalSummary {
            indicators: None,
            band_peak: Some((1.5e-7, 1000.0)),
            peak_counts: vec![3],
        };
        CaseSummary {
            mesh_force_min: 1.0 / 3.0,
            mesh_force_max: 2.0,
            contact_loss: false,
            clean_rms: 1e-6,
            clean_half_range: 0.1 + 0.2,
            original: sig.clone(),
            residual: sig,
        }
    }

    #[test]
    fn an_entry_reads_back_exactly_and_a_flipped_byte_is_rejected() {
        let dir = tempfile::tempdir().unwrap();
        let cache = CaseCache::open(&dir.path().join("c")).unwrap();
        let key = "ab".repeat(32);
        cache.put(&key, &summary());
        assert_eq!(cache.get(&key), Some(summary()));
        let path = cache.path(&key);
        let mut bytes = std::fs::read(&path).unwrap();
        let last = bytes.len() - 3;
        bytes[last] ^= 0x01;
        std::fs::write(&path, bytes).unwrap();
        assert_eq!(cache.get(&key), None);
        // an entry moved under another key is foreign
        let other = "cd".repeat(32);
        cache.put(&key, &summary());
        std::fs::create_dir_all(cache.path(&other).parent().unwrap()).unwrap();
        std::fs::copy(cache.path(&key), cache.path(&other)).unwrap();
        assert_eq!(cache.get(&other), None);
        assert_eq!(
            cache.stats(),
            CacheStats {
                reused: 1,
                rejected: 2,
                stored: 2
            }
        );
    }

    #[test]
    fn a_directory_of_other_files_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("notes.txt"), "mine").unwrap();
        assert!(CaseCache::open(dir.path()).is_err());
    }
}
