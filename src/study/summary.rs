//! What a case is reduced to ([`CaseSummary`], plain data that shards and the cache store), the
//! full signals of the cases a figure draws ([`SignalCase`]), and the two rules every case shares:
//! its noise stream key and its indicators against the healthy reference (docs/model.md §4.8, §5).

use super::error::StudyError;
use super::metric::SignalKind;
use crate::signal::indicators::{self, Indicators};
use crate::signal::noise::NoisyCase;
use crate::signal::spectrum::Spectrum;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// What the outputs and claims read of one signal (original or residual) of a case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SignalSummary {
    /// Table 5 indicators; None when undefined (e.g. a noiseless healthy residual is zero).
    pub indicators: Option<Indicators>,
    /// (amplitude, frequency) of the spectrum's largest bin in the analysis band; None when no
    /// output or claim asks for spectra, or the band has no bins.
    pub band_peak: Option<(f64, f64)>,
    /// Shaft-order peaks counted in each band of [`Needs::peak_bands`], in that order.
    pub peak_counts: Vec<usize>,
}

/// One case reduced to what the outputs and claims read: the simulation's scalars, the clean
/// signal's level and, per signal, indicators and spectral peaks. Plain data (it is what shards
/// and the cache store).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    /// Smallest and largest mesh force of the kept record (N).
    pub mesh_force_min: f64,
    pub mesh_force_max: f64,
    /// F_m < 0 somewhere (docs/model.md P13).
    pub contact_loss: bool,
    /// RMS of the clean signal (m).
    pub clean_rms: f64,
    /// Half the peak-to-peak range of the clean signal (m).
    pub clean_half_range: f64,
    pub original: SignalSummary,
    pub residual: SignalSummary,
}

impl CaseSummary {
    pub fn signal(&self, s: SignalKind) -> &SignalSummary {
        match s {
            SignalKind::Original => &self.original,
            SignalKind::Residual => &self.residual,
        }
    }
}

/// The full signals of a case a figure draws ([`Needs::kept`](super::needs::Needs::kept)).
#[derive(Debug, Clone)]
pub struct SignalCase {
    /// The clean analysed signal y1 − mean(y1) (m).
    pub clean: Arc<Vec<f64>>,
    /// The noisy original and the paper's residual, with the seed and streams used.
    pub noisy: NoisyCase,
    /// Spectra of both signals, where the output asks for them.
    pub spectrum_original: Option<Spectrum>,
    pub spectrum_residual: Option<Spectrum>,
}

impl SignalCase {
    pub fn signal(&self, s: SignalKind) -> &[f64] {
        match s {
            SignalKind::Original => &self.noisy.original,
            SignalKind::Residual => &self.noisy.residual,
        }
    }

    pub fn spectrum(&self, s: SignalKind) -> Result<&Spectrum, StudyError> {
        match s {
            SignalKind::Original => self.spectrum_original.as_ref(),
            SignalKind::Residual => self.spectrum_residual.as_ref(),
        }
        .ok_or_else(|| StudyError::Internal("spectrum of a case not kept".into()))
    }
}

/// The noise stream key of case `c` of sweep `s`: streams never repeat across sweeps.
pub fn noise_case_key(sweep: usize, case: usize) -> u32 {
    (sweep as u32) << 16 | case as u32
}

/// The indicators of a signal against its healthy reference (its moments computed once per
/// sweep); the healthy case (`is_reference`, `x` the signal `healthy` was built from) uses its
/// own RMS.
pub fn case_indicators(
    x: &[f64],
    healthy: &indicators::Reference,
    is_reference: bool,
) -> Option<Indicators> {
    if is_reference {
        healthy.indicators().ok()
    } else {
        let rms_h = healthy.rms().ok()?;
        indicators::indicators(x, rms_h).ok()
    }
}
