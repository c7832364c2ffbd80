//! The partial results of a shard (`gearcrack run --shard I/N`): the summaries of the cases whose
//! crack states the shard owns, and the full signals of those a figure draws. `gearcrack merge`
//! puts the parts of every shard back into one experiment's analysed data and builds its
//! results from them, as an unsharded run does.

use super::data::{CaseSummary, Shard, SignalCase, StudyData};
use super::error::StudyError;
use crate::experiment::Experiment;
use crate::signal::noise::NoisyCase;
use crate::signal::spectrum::Spectrum;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::sync::Arc;

/// One shard's part of one experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardPart {
    pub experiment: String,
    /// [`fingerprint`] of the experiment the part was computed from.
    pub fingerprint: String,
    pub shard: usize,
    pub count: usize,
    pub cases: Vec<CaseEntry>,
    pub kept: Vec<KeptEntry>,
}

/// The summary of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseEntry {
    pub sweep: usize,
    pub case: usize,
    pub summary: CaseSummary,
}

/// The full signals of one case a figure draws.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KeptEntry {
    pub sweep: usize,
    pub case: usize,
    pub clean: Vec<f64>,
    pub noisy: NoisyCase,
    pub spectrum_original: Option<Spectrum>,
    pub spectrum_residual: Option<Spectrum>,
}

/// SHA-256 (hex) of everything of an experiment its results depend on: the parameters, the
/// sweeps, the outputs and claims as written, and the gearcrack version.
pub fn fingerprint(exp: &Experiment) -> String {
    let text = format!(
        "gearcrack {}\n{}\n{}\n{}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}",
        env!("CARGO_PKG_VERSION"),
        exp.id,
        exp.title,
        exp.description,
        exp.pair,
        exp.crack_path,
        exp.operating,
        exp.simulation,
        exp.model,
        exp.analysis,
        exp.sweeps,
        exp.outputs,
        exp.claims,
        exp.parameters,
    );
    Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl ShardPart {
    /// What `data` computed for `shard`.
    pub fn of(exp: &Experiment, data: &StudyData, shard: Shard) -> Self {
        let mut cases = Vec::new();
        for (s, row) in data.summaries.iter().enumerate() {
            for (c, summary) in row.iter().enumerate() {
                if let Some(summary) = summary {
                    cases.push(CaseEntry {
                        sweep: s,
                        case: c,
                        summary: summary.clone(),
                    });
                }
            }
        }
        let mut kept: Vec<KeptEntry> = data
            .kept
            .iter()
            .map(|(&(sweep, case), k)| KeptEntry {
                sweep,
                case,
                clean: k.clean.to_vec(),
                noisy: k.noisy.clone(),
                spectrum_original: k.spectrum_original.clone(),
                spectrum_residual: k.spectrum_residual.clone(),
            })
            .collect();
        kept.sort_by_key(|k| (k.sweep, k.case));
        Self {
            experiment: exp.id.clone(),
            fingerprint: fingerprint(exp),
            shard: shard.index,
            count: shard.count,
            cases,
            kept,
        }
    }
}

/// Puts the parts of every shard into `data`: every case must be covered exactly once.
pub fn fill(data: &mut StudyData, parts: &[ShardPart]) -> Result<(), StudyError> {
    let exp = data.exp;
    let mut summaries: Vec<Vec<Option<CaseSummary>>> = exp
        .sweeps
        .iter()
        .map(|sw| vec![None; sw.cases.len()])
        .collect();
    let bad = |m: String| StudyError::Internal(format!("merging `{}`: {m}", exp.id));
    for p in parts {
        for e in &p.cases {
            let slot = summaries
                .get_mut(e.sweep)
                .and_then(|r| r.get_mut(e.case))
                .ok_or_else(|| {
                    bad(format!(
                        "shard {} names a case that does not exist",
                        p.shard
                    ))
                })?;
            if slot.replace(e.summary.clone()).is_some() {
                return Err(bad(format!(
                    "case {} of sweep {} is in two shards",
                    e.case, e.sweep
                )));
            }
        }
        for k in &p.kept {
            data.kept.insert(
                (k.sweep, k.case),
                SignalCase {
                    clean: Arc::new(k.clean.clone()),
                    noisy: k.noisy.clone(),
                    spectrum_original: k.spectrum_original.clone(),
                    spectrum_residual: k.spectrum_residual.clone(),
                },
            );
        }
    }
    for (s, row) in summaries.iter().enumerate() {
        if let Some(c) = row.iter().position(Option::is_none) {
            return Err(bad(format!("no shard holds case {c} of sweep {s}")));
        }
    }
    data.summaries = summaries;
    Ok(())
}
