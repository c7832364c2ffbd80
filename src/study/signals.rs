//! The signal stage of one case: noise, residual, indicators and spectra of a simulated
//! crack state, reduced to its [`CaseSummary`] (docs/model.md §4.8, §5), and the CPU time of
//! the simulation and signal stages.

use super::error::StudyError;
use super::needs::Needs;
use super::summary::{CaseSummary, SignalCase, SignalSummary, noise_case_key};
use crate::experiment::Experiment;
use crate::signal::indicators::{self, Indicators};
use crate::signal::noise::{self, NoisyCase};
use crate::signal::spectrum::{FftBuffers, MinProminence, Spectrum, SpectrumAnalyzer};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

/// CPU time (the working threads' own, summed) of the simulations and of the signal stage: on
/// a shared machine the wall time of a stage counts the time other processes take.
#[derive(Debug, Default)]
pub struct StageCpu {
    pub(super) dynamics: AtomicU64,
    pub(super) signals: AtomicU64,
}

/// The calling thread's CPU time (ns).
pub(super) fn thread_cpu_ns() -> u64 {
    let t = rustix::time::clock_gettime(rustix::time::ClockId::ThreadCPUTime);
    (t.tv_sec as u64).saturating_mul(1_000_000_000) + t.tv_nsec as u64
}

impl StageCpu {
    pub(super) fn add(counter: &AtomicU64, since: u64) {
        counter.fetch_add(thread_cpu_ns().saturating_sub(since), Ordering::Relaxed);
    }
    pub fn dynamics(&self) -> Duration {
        Duration::from_nanos(self.dynamics.load(Ordering::Relaxed))
    }
    pub fn signals(&self) -> Duration {
        Duration::from_nanos(self.signals.load(Ordering::Relaxed))
    }
}

/// One simulated crack state: its response's scalars and its clean signal.
pub(super) struct Simulated {
    pub(super) mesh_force_min: f64,
    pub(super) mesh_force_max: f64,
    pub(super) contact_loss: bool,
    pub(super) clean: Arc<Vec<f64>>,
}

/// The noise reference of a sweep's healthy case (case 0, or in a parameter grid the healthy
/// case of one operating point): its clean signal with σ of n₂, and the RMS of its own noisy
/// signals (the indicators of every case it references are taken against them).
pub(super) struct SweepRef<'c> {
    pub(super) healthy: noise::HealthySignal<'c>,
    pub(super) rms_original: Option<f64>,
    pub(super) rms_residual: Option<f64>,
}

/// Per-thread working memory of the signal stage.
#[derive(Default)]
pub(super) struct Buffers {
    pub(super) original: Vec<f64>,
    pub(super) residual: Vec<f64>,
    pub(super) fft: FftBuffers,
    pub(super) amplitude: Vec<f64>,
}

/// What the analysis of one case produced.
pub(super) struct CaseOut {
    pub(super) sweep: usize,
    pub(super) case: usize,
    pub(super) summary: CaseSummary,
    pub(super) kept: Option<SignalCase>,
}

/// One FFT plan per record length and sample rate: the experiment's first (records of `n`
/// samples), then those of cases at their own operating point.
pub(super) fn analyzers(exp: &Experiment, n: usize) -> Result<Vec<SpectrumAnalyzer>, StudyError> {
    let mut analyzers: Vec<SpectrumAnalyzer> = Vec::new();
    let mut plans = vec![(n, exp.simulation.sample_rate)];
    for (s, sw) in exp.sweeps.iter().enumerate() {
        for c in (0..sw.cases.len()).filter(|&c| sw.cases[c].params.is_some()) {
            let sim = exp.simulation_of(s, c);
            let per_rev = (sim.sample_rate / exp.operating_of(s, c).shaft_frequency).round();
            let kept = per_rev as usize * sim.kept_revolutions as usize;
            plans.push((kept, sim.sample_rate));
        }
    }
    for (n, fs) in plans {
        if !analyzers
            .iter()
            .any(|a| a.len() == n && a.fs().to_bits() == fs.to_bits())
        {
            analyzers
                .push(SpectrumAnalyzer::new(n, fs).map_err(|e| StudyError::Signal(e.to_string()))?);
        }
    }
    Ok(analyzers)
}

/// The inputs of the per-case signal stage.
pub(super) struct CaseCx<'x> {
    pub(super) exp: &'x Experiment,
    pub(super) needs: &'x Needs,
    /// One FFT plan per record length and sample rate.
    pub(super) analyzers: &'x [SpectrumAnalyzer],
    pub(super) peak_bands: &'x [[f64; 2]],
    pub(super) cpu: &'x StageCpu,
}

impl CaseCx<'_> {
    /// The SNR of the noise step: `snr_db: .inf` means no noise (docs/experiments.md): at the
    /// largest finite SNR, 10^(SNR/10) overflows, σ = 0 and the noise step adds exactly zero.
    pub(super) fn snr(&self, s: usize, c: usize) -> f64 {
        match self.exp.simulation_of(s, c).snr_db {
            f64::INFINITY => f64::MAX,
            snr => snr,
        }
    }

    /// The reference case `c` of sweep `s` (its own RMS is the indicators' reference) and the
    /// noise reference it gives the cases that reference it.
    pub(super) fn reference_case<'h>(
        &self,
        s: usize,
        c: usize,
        sim: &'h Simulated,
        b: &mut Buffers,
    ) -> Result<(CaseOut, SweepRef<'h>), StudyError> {
        let healthy = noise::HealthySignal::new(&sim.clean, self.snr(s, c))
            .map_err(|e| StudyError::Signal(e.to_string()))?;
        let (out, rms) = self.case(s, c, sim, &healthy, None, b)?;
        Ok((
            out,
            SweepRef {
                healthy,
                rms_original: rms[0],
                rms_residual: rms[1],
            },
        ))
    }

    /// Noise, residual, indicators and (where asked) spectra of case `c` of sweep `s`, reduced
    /// to its summary (docs/model.md §4.8, §5). `against` is None for the sweep's reference
    /// case 0, whose indicators use its own RMS; the RMS of its noisy original and residual is
    /// returned.
    pub(super) fn case(
        &self,
        s: usize,
        c: usize,
        sim: &Simulated,
        healthy: &noise::HealthySignal<'_>,
        against: Option<&SweepRef<'_>>,
        b: &mut Buffers,
    ) -> Result<(CaseOut, [Option<f64>; 2]), StudyError> {
        let start = thread_cpu_ns();
        let exp = self.exp;
        let x = &sim.clean;
        let fs = exp.simulation_of(s, c).sample_rate;
        let analyzer = self
            .analyzers
            .iter()
            .find(|a| a.len() == x.len() && a.fs().to_bits() == fs.to_bits())
            .ok_or_else(|| StudyError::Internal(format!("no FFT plan for {} samples", x.len())))?;
        let info = noise::noisy_case_into(
            x,
            healthy,
            self.snr(s, c),
            exp.simulation_of(s, c).seed,
            noise_case_key(s, c),
            &mut b.original,
            &mut b.residual,
        )
        .map_err(|e| StudyError::Signal(e.to_string()))?;
        let (ind_o, ind_r, rms) = case_indicators_of(b, against);
        let keep = self.needs.keeps(s, c);
        let sp = SpectrumCx {
            analyzer,
            with_spectra: self.needs.spectra || keep == Some(true),
            keep: keep == Some(true),
            shaft: exp.operating_of(s, c).shaft_frequency,
        };
        let original_signal = std::mem::take(&mut b.original);
        let residual_signal = std::mem::take(&mut b.residual);
        let spectra = self
            .signal_summary(&sp, &original_signal, ind_o, b)
            .and_then(|o| Ok((o, self.signal_summary(&sp, &residual_signal, ind_r, b)?)));
        b.original = original_signal;
        b.residual = residual_signal;
        let ((original, spectrum_original), (residual, spectrum_residual)) = spectra?;
        let (lo, hi) = x
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let summary = CaseSummary {
            mesh_force_min: sim.mesh_force_min,
            mesh_force_max: sim.mesh_force_max,
            contact_loss: sim.contact_loss,
            clean_rms: (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt(),
            clean_half_range: 0.5 * (hi - lo),
            original,
            residual,
        };
        let kept = keep.map(|_| SignalCase {
            clean: x.clone(),
            noisy: NoisyCase {
                original: b.original.clone(),
                residual: b.residual.clone(),
                seed: info.seed,
                stream_case: info.stream_case,
                stream_healthy: info.stream_healthy,
                sigma_case: info.sigma_case,
                sigma_healthy: info.sigma_healthy,
            },
            spectrum_original,
            spectrum_residual,
        });
        StageCpu::add(&self.cpu.signals, start);
        let out = CaseOut {
            sweep: s,
            case: c,
            summary,
            kept,
        };
        Ok((out, rms))
    }

    /// The summary of one signal of a case: its indicators and, where asked, the peak in the
    /// analysis band and the peak counts (its spectrum returned when the case keeps it).
    pub(super) fn signal_summary(
        &self,
        sp: &SpectrumCx<'_>,
        v: &[f64],
        indicators: Option<Indicators>,
        b: &mut Buffers,
    ) -> Result<(SignalSummary, Option<Spectrum>), StudyError> {
        let mut summary = SignalSummary {
            indicators,
            band_peak: None,
            peak_counts: Vec::new(),
        };
        if !sp.with_spectra {
            return Ok((summary, None));
        }
        let analyzer = sp.analyzer;
        analyzer
            .amplitude_into(v, &mut b.fft, &mut b.amplitude)
            .map_err(|e| StudyError::Signal(e.to_string()))?;
        let spec = Spectrum {
            n: analyzer.len(),
            fs: analyzer.fs(),
            amplitude: std::mem::take(&mut b.amplitude),
        };
        let band = self.exp.analysis.spectrum_band;
        let prominence = MinProminence::RelativeToBandMax(self.exp.analysis.peak_prominence_ratio);
        summary.band_peak = spec
            .band_peak(band[0], band[1])
            .map(|p| (p.amplitude, p.frequency));
        summary.peak_counts = self
            .peak_bands
            .iter()
            .map(|pb| {
                spec.harmonic_peaks(sp.shaft, pb[0], pb[1], prominence)
                    .len()
            })
            .collect();
        if sp.keep {
            Ok((summary, Some(spec)))
        } else {
            b.amplitude = spec.amplitude;
            Ok((summary, None))
        }
    }
}

/// How the spectra of one case are reduced.
pub(super) struct SpectrumCx<'a> {
    pub(super) analyzer: &'a SpectrumAnalyzer,
    pub(super) with_spectra: bool,
    /// The case keeps its spectra.
    pub(super) keep: bool,
    pub(super) shaft: f64,
}

/// The indicators of a case's noisy original and residual (in `b`): against its reference's
/// RMS, or for the reference itself (`against` None) against its own, with that RMS.
pub(super) fn case_indicators_of(
    b: &Buffers,
    against: Option<&SweepRef<'_>>,
) -> (Option<Indicators>, Option<Indicators>, [Option<f64>; 2]) {
    match against {
        None => (
            indicators::reference_indicators(&b.original).ok(),
            indicators::reference_indicators(&b.residual).ok(),
            [
                indicators::rms(&b.original).ok(),
                indicators::rms(&b.residual).ok(),
            ],
        ),
        Some(r) => {
            let ind = |x: &[f64], rms_h: Option<f64>| {
                rms_h.and_then(|h| indicators::indicators(x, h).ok())
            };
            (
                ind(&b.original, r.rms_original),
                ind(&b.residual, r.rms_residual),
                [None, None],
            )
        }
    }
}
