//! Single-sided amplitude spectra and spectral peaks (docs/model.md §5.2).
//!
//! - DFT of the whole record, no window (the 2-revolution record is periodic, Δf = fs/N = 20 Hz).
//!   The FFT comes from rustfft's scalar planner (`FftPlannerScalar`), planned once per length,
//!   so results are bit-identical whatever SIMD the CPU has.
//! - Amplitude A_k for k = 0 … ⌊N/2⌋, at frequency k·fs/N: A_k = 2|X_k|/N for 0 < k < N/2; the
//!   DC bin A_0 = |X_0|/N = |mean x| and, for even N, the Nyquist bin A_{N/2} = |X_{N/2}|/N are
//!   not doubled (they have no mirror bin), so a sinusoid of amplitude a on any bin reads a.
//! - DC is kept in `amplitude[0]` but excluded from every band search and peak detection.
//! - Peaks are local maxima and their prominence as `scipy.signal.find_peaks` defines them (see
//!   [`find_peaks`]).

use std::ops::Range;
use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};
use serde::{Deserialize, Serialize};

/// Why a spectrum could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpectrumError {
    /// The record needs at least 2 samples.
    #[error("spectrum needs at least 2 samples, got {0}")]
    TooShort(usize),
    /// The sampling frequency must be finite and > 0.
    #[error("sampling frequency must be finite and > 0 Hz, got {0}")]
    InvalidSamplingFrequency(f64),
    /// The signal length differs from the planned one.
    #[error("analyser planned for {planned} samples, signal has {got}")]
    LengthMismatch { planned: usize, got: usize },
    /// A sample is NaN or infinite.
    #[error("signal sample {index} is not finite ({value})")]
    NonFiniteSample { index: usize, value: f64 },
}

/// Computes single-sided amplitude spectra of real records of one length; the FFT is planned
/// once and shared (the analyser is `Send + Sync`, so one instance can serve parallel cases).
#[derive(Clone)]
pub struct SpectrumAnalyzer {
    n: usize,
    fs: f64,
    fft: Arc<dyn Fft<f64>>,
}

impl std::fmt::Debug for SpectrumAnalyzer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpectrumAnalyzer")
            .field("n", &self.n)
            .field("fs", &self.fs)
            .finish_non_exhaustive()
    }
}

impl SpectrumAnalyzer {
    /// Plans the forward FFT of `n` samples (scalar planner) for sampling frequency `fs` (Hz).
    pub fn new(n: usize, fs: f64) -> Result<Self, SpectrumError> {
        if n < 2 {
            return Err(SpectrumError::TooShort(n));
        }
        if !(fs.is_finite() && fs > 0.0) {
            return Err(SpectrumError::InvalidSamplingFrequency(fs));
        }
        let fft = FftPlannerScalar::<f64>::new().plan_fft_forward(n);
        Ok(SpectrumAnalyzer { n, fs, fft })
    }

    /// Record length N.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false (N ≥ 2); for API symmetry with `len`.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Sampling frequency (Hz).
    pub fn fs(&self) -> f64 {
        self.fs
    }

    /// Frequency resolution Δf = fs/N (Hz).
    pub fn df(&self) -> f64 {
        self.fs / self.n as f64
    }

    /// Number of single-sided bins, ⌊N/2⌋ + 1.
    pub fn n_bins(&self) -> usize {
        self.n / 2 + 1
    }

    /// Frequency axis k·fs/N (Hz), k = 0 … ⌊N/2⌋ (docs/model.md §5.2).
    pub fn frequencies(&self) -> Vec<f64> {
        (0..self.n_bins())
            .map(|k| bin_frequency(k, self.n, self.fs))
            .collect()
    }

    /// Single-sided amplitude spectrum of `x` (docs/model.md §5.2, pitfall P4): A_k = 2|X_k|/N, DC and
    /// Nyquist not doubled (module documentation). Same unit as `x`.
    pub fn amplitude(&self, x: &[f64]) -> Result<Spectrum, SpectrumError> {
        let mut amplitude = Vec::new();
        self.amplitude_into(x, &mut FftBuffers::default(), &mut amplitude)?;
        Ok(Spectrum {
            n: self.n,
            fs: self.fs,
            amplitude,
        })
    }

    /// [`amplitude`](SpectrumAnalyzer::amplitude) into reused buffers: the FFT works in
    /// `buffers` (one per thread) and the ⌊N/2⌋ + 1 amplitudes overwrite `amplitude`. Same
    /// numbers as [`amplitude`](SpectrumAnalyzer::amplitude).
    pub fn amplitude_into(
        &self,
        x: &[f64],
        buffers: &mut FftBuffers,
        amplitude: &mut Vec<f64>,
    ) -> Result<(), SpectrumError> {
        if x.len() != self.n {
            return Err(SpectrumError::LengthMismatch {
                planned: self.n,
                got: x.len(),
            });
        }
        if let Some((index, &value)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(SpectrumError::NonFiniteSample { index, value });
        }
        let FftBuffers { buf, scratch } = buffers;
        buf.clear();
        buf.extend(x.iter().map(|&v| Complex::new(v, 0.0)));
        scratch.resize(self.fft.get_inplace_scratch_len(), Complex::new(0.0, 0.0));
        self.fft.process_with_scratch(buf, scratch);
        let n = self.n as f64;
        let last = self.n_bins() - 1;
        let nyquist_single = self.n.is_multiple_of(2);
        amplitude.clear();
        amplitude.extend(buf[..=last].iter().enumerate().map(|(k, c)| {
            let single = k == 0 || (nyquist_single && k == last);
            c.norm() * if single { 1.0 } else { 2.0 } / n
        }));
        Ok(())
    }
}

/// Working memory of [`SpectrumAnalyzer::amplitude_into`], reused from one call to the next.
#[derive(Debug, Clone, Default)]
pub struct FftBuffers {
    buf: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

fn bin_frequency(k: usize, n: usize, fs: f64) -> f64 {
    k as f64 * fs / n as f64
}

/// A single-sided amplitude spectrum: `amplitude[k]` at frequency k·fs/N, k = 0 … ⌊N/2⌋.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    /// Record length N.
    pub n: usize,
    /// Sampling frequency (Hz).
    pub fs: f64,
    /// A_k, in the signal's unit.
    pub amplitude: Vec<f64>,
}

/// The largest amplitude in a band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandPeak {
    /// Bin index k.
    pub bin: usize,
    /// k·fs/N (Hz).
    pub frequency: f64,
    /// A_k.
    pub amplitude: f64,
}

/// A local maximum of a spectrum with its prominence (scipy definition, [`find_peaks`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectralPeak {
    /// Bin index k.
    pub bin: usize,
    /// k·fs/N (Hz).
    pub frequency: f64,
    /// A_k.
    pub amplitude: f64,
    /// Prominence, in the amplitude's unit.
    pub prominence: f64,
}

/// A frequency as the nearest multiple of a fundamental (e.g. the 40 Hz shaft frequency of
/// paper Fig. 39).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Harmonic {
    /// n = round(f / f₀).
    pub order: u64,
    /// f − n·f₀ (Hz).
    pub deviation: f64,
}

/// The nearest harmonic of `fundamental` to `frequency` (both Hz, `fundamental` > 0).
pub fn nearest_harmonic(frequency: f64, fundamental: f64) -> Harmonic {
    let order = (frequency / fundamental).round().max(0.0);
    Harmonic {
        order: order as u64,
        deviation: frequency - order * fundamental,
    }
}

impl SpectralPeak {
    /// This peak's frequency as a multiple of `fundamental` (Hz).
    pub fn harmonic(&self, fundamental: f64) -> Harmonic {
        nearest_harmonic(self.frequency, fundamental)
    }
}

/// The minimum prominence a peak must have to count (kept when prominence ≥ threshold, as
/// scipy's `prominence=` argument).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum MinProminence {
    /// An absolute threshold in the amplitude's unit.
    Absolute(f64),
    /// A fraction of the largest amplitude in the searched band (DC excluded).
    RelativeToBandMax(f64),
}

impl Spectrum {
    /// Frequency resolution fs/N (Hz).
    pub fn df(&self) -> f64 {
        self.fs / self.n as f64
    }

    /// Frequency of bin k: k·fs/N (Hz) (docs/model.md §5.2).
    pub fn frequency(&self, k: usize) -> f64 {
        bin_frequency(k, self.n, self.fs)
    }

    /// Frequency axis k·fs/N (Hz) of every bin.
    pub fn frequencies(&self) -> Vec<f64> {
        (0..self.amplitude.len())
            .map(|k| self.frequency(k))
            .collect()
    }

    /// Bins whose frequency lies in the closed band [f_lo, f_hi] (Hz), DC (k = 0) excluded.
    /// Edges are matched with a tolerance of 1e-9 bin, so [4000, 5000] Hz at Δf = 20 Hz is
    /// k = 200 … 250. Empty for an empty or NaN band; infinite edges are clamped.
    pub fn bins_in(&self, f_lo: f64, f_hi: f64) -> Range<usize> {
        if f_lo.is_nan() || f_hi.is_nan() || f_lo > f_hi {
            return 0..0;
        }
        let per_hz = self.n as f64 / self.fs;
        let lo = ((f_lo * per_hz - 1e-9).ceil().max(1.0)) as usize; // saturating cast
        let hi = ((f_hi * per_hz + 1e-9).floor().max(0.0) as usize).min(self.amplitude.len() - 1);
        if lo > hi { 0..0 } else { lo..hi + 1 }
    }

    /// The "peak of the spectrum": max A_k over the band [f_lo, f_hi], DC excluded, with its
    /// frequency (docs/model.md §5.2; paper Figs. 40, 43, 47). Ties go to the lowest frequency. `None` for
    /// a band without bins.
    pub fn band_peak(&self, f_lo: f64, f_hi: f64) -> Option<BandPeak> {
        let mut best: Option<BandPeak> = None;
        for k in self.bins_in(f_lo, f_hi) {
            let a = self.amplitude[k];
            if best.is_none_or(|b| a > b.amplitude) {
                best = Some(BandPeak {
                    bin: k,
                    frequency: self.frequency(k),
                    amplitude: a,
                });
            }
        }
        best
    }

    /// Local maxima of A_k whose bin lies in [f_lo, f_hi] and whose prominence ≥ the threshold,
    /// by increasing frequency (docs/model.md §5.2; paper Figs. 42, 44).
    ///
    /// Local maxima and prominences are those of `scipy.signal.find_peaks(A[1:])`, i.e. over
    /// the whole spectrum without DC (a band edge is neither a barrier nor a base), then filtered
    /// to the band. For [`MinProminence::RelativeToBandMax`] the threshold is the fraction times
    /// the band's largest A_k. Empty for a band without bins.
    pub fn peaks(&self, f_lo: f64, f_hi: f64, min_prominence: MinProminence) -> Vec<SpectralPeak> {
        let band = self.bins_in(f_lo, f_hi);
        let Some(threshold) = self.threshold(f_lo, f_hi, min_prominence) else {
            return Vec::new();
        };
        let y = &self.amplitude[1..];
        local_maxima(y)
            .into_iter()
            .map(|i| i + 1)
            .filter(|k| band.contains(k))
            .filter_map(|k| {
                let prominence = prominence(y, k - 1).prominence;
                (prominence >= threshold).then(|| SpectralPeak {
                    bin: k,
                    frequency: self.frequency(k),
                    amplitude: self.amplitude[k],
                    prominence,
                })
            })
            .collect()
    }

    /// Number of [`peaks`](Spectrum::peaks) in [f_lo, f_hi] (paper Figs. 42, 44: 4–5 kHz).
    #[cfg(test)]
    pub fn count_peaks(&self, f_lo: f64, f_hi: f64, min_prominence: MinProminence) -> usize {
        self.peaks(f_lo, f_hi, min_prominence).len()
    }

    /// The `k` largest [`peaks`](Spectrum::peaks) in [f_lo, f_hi], by decreasing amplitude (ties:
    /// lower frequency first), e.g. the labelled zoom of paper Fig. 39 with
    /// [`SpectralPeak::harmonic`] of the 40 Hz shaft frequency.
    #[cfg(test)]
    pub fn top_peaks(
        &self,
        f_lo: f64,
        f_hi: f64,
        k: usize,
        min_prominence: MinProminence,
    ) -> Vec<SpectralPeak> {
        let mut p = self.peaks(f_lo, f_hi, min_prominence);
        p.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude).then(a.bin.cmp(&b.bin)));
        p.truncate(k);
        p
    }

    /// Peaks of the shaft-order spectrum: the bins at multiples of `fundamental` only (a record
    /// of whole revolutions carries its deterministic content there; the bins in between hold
    /// noise), with the prominence rule of [`peaks`](Spectrum::peaks) applied to that sequence
    /// and the threshold relative to its largest value in the band (docs/model.md §5.2; paper Figs. 42, 44).
    /// Empty when `fundamental` is not a whole number of bins.
    pub fn harmonic_peaks(
        &self,
        fundamental: f64,
        f_lo: f64,
        f_hi: f64,
        min_prominence: MinProminence,
    ) -> Vec<SpectralPeak> {
        let step = fundamental / self.df();
        if step.is_nan() || step < 1.0 || (step - step.round()).abs() > 1e-9 {
            return Vec::new();
        }
        let step = step.round() as usize;
        let bins: Vec<usize> = (1..)
            .map(|h| h * step)
            .take_while(|&k| k < self.amplitude.len())
            .collect();
        let y: Vec<f64> = bins.iter().map(|&k| self.amplitude[k]).collect();
        let band = self.bins_in(f_lo, f_hi);
        let in_band = |k: usize| band.contains(&k);
        let top = bins
            .iter()
            .filter(|&&k| in_band(k))
            .map(|&k| self.amplitude[k])
            .fold(f64::NEG_INFINITY, f64::max);
        if !top.is_finite() {
            return Vec::new();
        }
        let threshold = match min_prominence {
            MinProminence::Absolute(t) => t,
            MinProminence::RelativeToBandMax(r) => r * top,
        };
        local_maxima(&y)
            .into_iter()
            .filter(|&i| in_band(bins[i]))
            .filter_map(|i| {
                let prominence = prominence(&y, i).prominence;
                (prominence >= threshold).then(|| SpectralPeak {
                    bin: bins[i],
                    frequency: self.frequency(bins[i]),
                    amplitude: self.amplitude[bins[i]],
                    prominence,
                })
            })
            .collect()
    }

    fn threshold(&self, f_lo: f64, f_hi: f64, min: MinProminence) -> Option<f64> {
        match min {
            MinProminence::Absolute(t) => Some(t),
            MinProminence::RelativeToBandMax(r) => {
                self.band_peak(f_lo, f_hi).map(|p| r * p.amplitude)
            }
        }
    }
}

/// A peak of a sequence: index, prominence and the indices of its left and right bases.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakIndex {
    /// Index of the peak sample.
    pub index: usize,
    /// `y[index] − max(y[left_base], y[right_base])`.
    pub prominence: f64,
    /// Index of the minimum between the peak and the first strictly higher sample on the left
    /// (or the start).
    pub left_base: usize,
    /// Same on the right (or the end).
    pub right_base: usize,
}

/// Local maxima of `y` as `scipy.signal.find_peaks` finds them: a sample strictly greater than
/// its left neighbour and than the first different sample on its right; a flat top (plateau)
/// gives one peak at its middle index ⌊(first + last)/2⌋. The first and last samples are never
/// peaks. Input should be finite (NaN compares false and is never a peak).
pub fn local_maxima(y: &[f64]) -> Vec<usize> {
    let mut peaks = Vec::new();
    if y.len() < 3 {
        return peaks;
    }
    let last = y.len() - 1;
    let mut i = 1;
    while i < last {
        if y[i - 1] < y[i] {
            let mut ahead = i + 1;
            while ahead < last && y[ahead] == y[i] {
                ahead += 1;
            }
            if y[ahead] < y[i] {
                peaks.push((i + ahead - 1) / 2);
                i = ahead;
            }
        }
        i += 1;
    }
    peaks
}

/// Prominence of the sample `peak` of `y`, as `scipy.signal.peak_prominences` (no window):
/// walk left from the peak until a sample strictly higher than the peak (or the start) and take
/// the minimum passed (the left base); the same to the right; prominence = `y[peak]` −
/// max(left minimum, right minimum). Panics if `peak` is out of range.
pub fn prominence(y: &[f64], peak: usize) -> PeakIndex {
    let h = y[peak];
    let (mut left_min, mut left_base) = (h, peak);
    let mut i = peak;
    loop {
        if y[i] > h {
            break;
        }
        if y[i] < left_min {
            left_min = y[i];
            left_base = i;
        }
        if i == 0 {
            break;
        }
        i -= 1;
    }
    let (mut right_min, mut right_base) = (h, peak);
    for (j, &v) in y.iter().enumerate().skip(peak) {
        if v > h {
            break;
        }
        if v < right_min {
            right_min = v;
            right_base = j;
        }
    }
    PeakIndex {
        index: peak,
        prominence: h - left_min.max(right_min),
        left_base,
        right_base,
    }
}

/// `scipy.signal.find_peaks(y, prominence=min_prominence)`: the [`local_maxima`] of `y` whose
/// [`prominence`] is ≥ `min_prominence`, by increasing index.
pub fn find_peaks(y: &[f64], min_prominence: f64) -> Vec<PeakIndex> {
    local_maxima(y)
        .into_iter()
        .map(|i| prominence(y, i))
        .filter(|p| p.prominence >= min_prominence)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const FS: f64 = 400e3;
    const N: usize = 20_000;

    fn sines(n: usize, comps: &[(usize, f64, f64)]) -> Vec<f64> {
        (0..n)
            .map(|i| {
                comps
                    .iter()
                    .map(|&(k, a, phi)| a * (2.0 * PI * (k * i % n) as f64 / n as f64 + phi).sin())
                    .sum()
            })
            .collect()
    }

    #[test]
    fn frequency_axis() {
        let an = SpectrumAnalyzer::new(N, FS).unwrap();
        assert_eq!(an.df(), 20.0);
        assert_eq!(an.n_bins(), 10_001);
        let f = an.frequencies();
        assert_eq!(f.len(), 10_001);
        assert_eq!(f[0], 0.0);
        assert_eq!(f[2], 40.0);
        assert_eq!(f[540], 10_800.0);
        assert_eq!(f[10_000], 200_000.0);
        let odd = SpectrumAnalyzer::new(5, 10.0).unwrap();
        assert_eq!(odd.frequencies(), vec![0.0, 2.0, 4.0]);
    }

    #[test]
    fn sines_on_bins_give_exact_amplitudes() {
        // µm-scale amplitudes on bins 50 (1 kHz), 250 (5 kHz), 541 (10.82 kHz), with phases.
        let comps = [(50, 1.2e-6, 0.0), (250, 0.4e-6, 1.1), (541, 3.5e-8, -2.0)];
        let mut x = sines(N, &comps);
        // Plus DC and a Nyquist component, which are not doubled.
        for (i, v) in x.iter_mut().enumerate() {
            *v += 2e-7 + if i % 2 == 0 { 5e-8 } else { -5e-8 };
        }
        let s = SpectrumAnalyzer::new(N, FS).unwrap().amplitude(&x).unwrap();
        assert_eq!(s.amplitude.len(), N / 2 + 1);
        for &(k, a, _) in &comps {
            assert!(
                (s.amplitude[k] / a - 1.0).abs() < 1e-12,
                "bin {k}: {}",
                s.amplitude[k]
            );
        }
        assert!((s.amplitude[0] / 2e-7 - 1.0).abs() < 1e-12);
        assert!((s.amplitude[N / 2] / 5e-8 - 1.0).abs() < 1e-12);
        let others = (1..N / 2).filter(|k| ![50, 250, 541].contains(k));
        let leak = others.map(|k| s.amplitude[k]).fold(0.0, f64::max);
        assert!(leak < 1e-12 * 1.2e-6, "leakage {leak}");
    }

    #[test]
    fn band_peak_and_bins() {
        let x = sines(N, &[(50, 1.0, 0.0), (540, 0.3, 0.0), (600, 0.5, 0.0)]);
        let s = SpectrumAnalyzer::new(N, FS).unwrap().amplitude(&x).unwrap();
        assert_eq!(s.bins_in(4000.0, 5000.0), 200..251);
        assert_eq!(s.bins_in(0.0, 20_000.0), 1..1001);
        assert_eq!(s.bins_in(4010.0, 4030.0), 201..202);
        assert_eq!(s.bins_in(4001.0, 4019.0), 0..0);
        assert_eq!(s.bins_in(5.0, 1.0), 0..0);
        assert_eq!(s.bins_in(f64::NAN, 1.0), 0..0);
        assert_eq!(s.bins_in(f64::NEG_INFINITY, f64::INFINITY), 1..10_001);
        let p = s.band_peak(0.0, 20_000.0).unwrap();
        assert_eq!((p.bin, p.frequency), (50, 1000.0));
        assert!((p.amplitude - 1.0).abs() < 1e-12);
        let p = s.band_peak(9500.0, 13_000.0).unwrap();
        assert_eq!((p.bin, p.frequency), (600, 12_000.0));
        assert!(s.band_peak(4001.0, 4019.0).is_none());
        // DC is never the band peak.
        let dc: Vec<f64> = x.iter().map(|v| v + 10.0).collect();
        let s = SpectrumAnalyzer::new(N, FS)
            .unwrap()
            .amplitude(&dc)
            .unwrap();
        assert_eq!(s.band_peak(0.0, 20_000.0).unwrap().bin, 50);
    }

    #[test]
    fn local_maxima_like_scipy() {
        // Plateau [2, 2, 2] at 3..=5 → middle 4; edge samples are not peaks; a plateau running
        // into the end is not a peak; plateau of two → lower middle.
        let y = [5.0, 1.0, 1.0, 2.0, 2.0, 2.0, 0.0, 3.0, 3.0, 1.0, 4.0, 4.0];
        assert_eq!(local_maxima(&y), vec![4, 7]);
        assert!(local_maxima(&[1.0, 2.0]).is_empty());
        assert!(local_maxima(&[]).is_empty());
        assert_eq!(local_maxima(&[0.0, 1.0, 0.0]), vec![1]);
    }

    #[test]
    fn prominences_of_a_synthetic_spectrum() {
        //            0    1    2    3    4    5    6    7    8    9   10   11   12
        let y = [
            0.0, 5.0, 1.0, 3.0, 2.0, 4.0, 0.5, 10.0, 6.0, 7.0, 0.2, 1.2, 0.0,
        ];
        // Peaks at 1, 3, 5, 7, 9, 11.
        // 1 (5.0): left min 0 (idx 0); right until 7 (10 > 5): min 0.5 (idx 6) → 5 − 0.5 = 4.5.
        // 3 (3.0): left until 1: min 1 (idx 2); right until 5 (4 > 3): min 2 (idx 4) → 1.
        // 5 (4.0): left until 1 (5 > 4): min 1 (idx 2); right until 7: min 0.5 → 4 − 1 = 3.
        // 7 (10):  left to start: 0; right to end: 0 → 10.
        // 9 (7.0): left until 7: min 6 (idx 8); right to end: 0 → 7 − 6 = 1.
        // 11 (1.2): left until 9: min 0.2 (idx 10); right to end: 0 (idx 12) → 1.0.
        let expect = [
            (1, 4.5, 0, 6),
            (3, 1.0, 2, 4),
            (5, 3.0, 2, 6),
            (7, 10.0, 0, 12),
            (9, 1.0, 8, 12),
            (11, 1.0, 10, 12),
        ];
        let all = find_peaks(&y, 0.0);
        assert_eq!(all.len(), expect.len());
        for (p, &(i, prom, lb, rb)) in all.iter().zip(&expect) {
            assert_eq!((p.index, p.left_base, p.right_base), (i, lb, rb), "{p:?}");
            assert!((p.prominence - prom).abs() < 1e-12, "{p:?}");
        }
        let idx: Vec<usize> = find_peaks(&y, 3.0).iter().map(|p| p.index).collect();
        assert_eq!(idx, vec![1, 5, 7]); // ≥ threshold is kept (peak 5 has exactly 3)
        let idx: Vec<usize> = find_peaks(&y, 4.6).iter().map(|p| p.index).collect();
        assert_eq!(idx, vec![7]);
        // Equal-height neighbour peak: the walk passes over equal samples (scipy: stop only at a
        // strictly higher one).
        let y = [0.0, 2.0, 1.0, 2.0, 0.0];
        let p = find_peaks(&y, 0.0);
        assert_eq!(
            p.iter().map(|p| p.prominence).collect::<Vec<_>>(),
            vec![2.0, 2.0]
        );
    }

    /// A spectrum with peaks of known shape: triangles of height h_j on a floor.
    fn synthetic_spectrum() -> Spectrum {
        let n = 20_000;
        let mut a = vec![0.01; n / 2 + 1];
        // (bin, height): 4–5 kHz is bins 200..=250.
        for &(k, h) in &[
            (205usize, 0.5),
            (215, 0.2),
            (230, 0.08),
            (245, 0.6),
            (300, 1.0),
        ] {
            a[k] = h;
            a[k - 1] = 0.01 + 0.5 * (h - 0.01);
            a[k + 1] = 0.01 + 0.5 * (h - 0.01);
        }
        Spectrum {
            n,
            fs: FS,
            amplitude: a,
        }
    }

    #[test]
    fn spectral_peak_detection_and_counting() {
        let s = synthetic_spectrum();
        let p = s.peaks(4000.0, 5000.0, MinProminence::Absolute(0.0));
        let bins: Vec<usize> = p.iter().map(|p| p.bin).collect();
        assert_eq!(bins, vec![205, 215, 230, 245]);
        for p in &p {
            assert!((p.prominence - (p.amplitude - 0.01)).abs() < 1e-12);
            assert_eq!(p.frequency, 20.0 * p.bin as f64);
        }
        // Relative to the band max 0.6: 10 % → 0.06 keeps all four, 20 % → 0.12 drops 230,
        // 50 % → 0.30 keeps 205 (0.49) and 245 (0.59).
        assert_eq!(
            s.count_peaks(4000.0, 5000.0, MinProminence::RelativeToBandMax(0.1)),
            4
        );
        assert_eq!(
            s.count_peaks(4000.0, 5000.0, MinProminence::RelativeToBandMax(0.2)),
            3
        );
        assert_eq!(
            s.count_peaks(4000.0, 5000.0, MinProminence::RelativeToBandMax(0.5)),
            2
        );
        // The 1.0 peak at 6 kHz is outside 4–5 kHz, so it does not raise that band's threshold;
        // in 4–6 kHz it does (0.5 → 0.50 drops 205).
        let bins = |lo, hi, r| -> Vec<usize> {
            s.peaks(lo, hi, MinProminence::RelativeToBandMax(r))
                .iter()
                .map(|p| p.bin)
                .collect()
        };
        assert_eq!(bins(4000.0, 5000.0, 0.5), vec![205, 245]);
        assert_eq!(bins(4000.0, 6000.0, 0.5), vec![245, 300]);
        assert_eq!(
            s.count_peaks(4001.0, 4019.0, MinProminence::RelativeToBandMax(0.5)),
            0
        );
    }

    #[test]
    fn top_peaks_with_harmonic_labels() {
        // Residual-like zoom of paper Fig. 39: harmonics of 40 Hz at 10.80, 11.48, 11.96,
        // 12.12 kHz (bins 540, 574, 598, 606) plus smaller ones.
        let comps = [
            (540, 0.035, 0.2),
            (574, 0.041, 0.0),
            (598, 0.048, 1.0),
            (606, 0.039, -0.5),
            (520, 0.01, 0.0),
            (640, 0.02, 0.0),
        ];
        let x = sines(N, &comps);
        let s = SpectrumAnalyzer::new(N, FS).unwrap().amplitude(&x).unwrap();
        let top = s.top_peaks(9500.0, 13_000.0, 4, MinProminence::Absolute(0.0));
        let bins: Vec<usize> = top.iter().map(|p| p.bin).collect();
        assert_eq!(bins, vec![598, 574, 606, 540]);
        let orders: Vec<u64> = top.iter().map(|p| p.harmonic(40.0).order).collect();
        assert_eq!(orders, vec![299, 287, 303, 270]);
        assert!(top.iter().all(|p| p.harmonic(40.0).deviation == 0.0));
        // The FFT round-off floor (~1e-18) may have local maxima; a tiny absolute prominence
        // leaves the six components.
        assert_eq!(
            s.top_peaks(9500.0, 13_000.0, 100, MinProminence::Absolute(1e-9))
                .len(),
            6
        );
        assert_eq!(
            nearest_harmonic(10_810.0, 40.0),
            Harmonic {
                order: 270,
                deviation: 10.0
            }
        );
    }

    #[test]
    fn harmonic_peaks_ignore_the_bins_between_harmonics() {
        // tones on the 40 Hz harmonics 100 and 104 (4.0 and 4.16 kHz) with a weaker one between
        // them at harmonic 102, and a strong line on an odd 20 Hz bin that must not count
        let fs = 400_000.0;
        let n = 20_000;
        let tone = |f: f64, a: f64| move |i: usize| a * (2.0 * PI * f * i as f64 / fs).cos();
        let (t1, t2, t3, odd) = (
            tone(4000.0, 1.0),
            tone(4160.0, 0.8),
            tone(4080.0, 0.2),
            tone(4220.0, 5.0),
        );
        let x: Vec<f64> = (0..n).map(|i| t1(i) + t2(i) + t3(i) + odd(i)).collect();
        let s = SpectrumAnalyzer::new(n, fs).unwrap().amplitude(&x).unwrap();
        let p = s.harmonic_peaks(40.0, 3900.0, 4300.0, MinProminence::RelativeToBandMax(0.1));
        let f: Vec<f64> = p.iter().map(|p| p.frequency).collect();
        assert_eq!(f, vec![4000.0, 4080.0, 4160.0]);
        // the odd bin dominates the plain peak search
        assert!(
            s.peaks(3900.0, 4300.0, MinProminence::RelativeToBandMax(0.1))
                .iter()
                .any(|p| p.frequency == 4220.0)
        );
        // a fundamental that is not a whole number of bins gives nothing
        assert!(
            s.harmonic_peaks(30.0, 3900.0, 4300.0, MinProminence::Absolute(0.0))
                .is_empty()
        );
    }

    #[test]
    fn degenerate_inputs() {
        assert_eq!(
            SpectrumAnalyzer::new(0, FS).unwrap_err(),
            SpectrumError::TooShort(0)
        );
        assert_eq!(
            SpectrumAnalyzer::new(1, FS).unwrap_err(),
            SpectrumError::TooShort(1)
        );
        assert!(SpectrumAnalyzer::new(8, 0.0).is_err());
        assert!(SpectrumAnalyzer::new(8, f64::NAN).is_err());
        let an = SpectrumAnalyzer::new(8, 8.0).unwrap();
        assert_eq!(
            an.amplitude(&[0.0; 7]).unwrap_err(),
            SpectrumError::LengthMismatch { planned: 8, got: 7 }
        );
        assert!(matches!(
            an.amplitude(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]),
            Err(SpectrumError::NonFiniteSample { index: 2, .. })
        ));
        let zero = an.amplitude(&[0.0; 8]).unwrap();
        assert!(zero.amplitude.iter().all(|&a| a == 0.0));
        assert_eq!(
            zero.peaks(0.0, 4.0, MinProminence::RelativeToBandMax(0.5))
                .len(),
            0
        );
        assert_eq!(zero.band_peak(0.0, 4.0).unwrap().bin, 1);
        let two = SpectrumAnalyzer::new(2, 2.0)
            .unwrap()
            .amplitude(&[1.0, -1.0])
            .unwrap();
        assert_eq!(two.amplitude, vec![0.0, 1.0]);
        assert!(two.peaks(0.0, 1.0, MinProminence::Absolute(0.0)).is_empty());
        assert!(find_peaks(&[], 0.0).is_empty());
    }

    #[test]
    fn amplitude_into_reused_buffers_matches_amplitude() {
        let mut buffers = FftBuffers::default();
        let mut out = vec![1.0; 3];
        for n in [N, 5, 8] {
            let an = SpectrumAnalyzer::new(n, FS).unwrap();
            for phase in [0.3, 1.7] {
                let x = sines(n, &[(1, 1.0, phase), (2 % n, 0.25, 0.0)]);
                an.amplitude_into(&x, &mut buffers, &mut out).unwrap();
                assert_eq!(out, an.amplitude(&x).unwrap().amplitude, "n = {n}");
            }
        }
        let an = SpectrumAnalyzer::new(8, 8.0).unwrap();
        assert!(
            an.amplitude_into(&[0.0; 7], &mut buffers, &mut out)
                .is_err()
        );
    }

    #[test]
    fn analyser_reuse_is_deterministic() {
        let an = SpectrumAnalyzer::new(N, FS).unwrap();
        let x = sines(N, &[(77, 1.0, 0.3), (901, 0.1, 0.0)]);
        let a = an.amplitude(&x).unwrap();
        let b = an.clone().amplitude(&x).unwrap();
        let c = SpectrumAnalyzer::new(N, FS).unwrap().amplitude(&x).unwrap();
        assert_eq!(a, b);
        assert_eq!(a, c);
    }
}
