//! Standard gear condition indicators from the synchronous average (docs/model.md §5.3; beyond the paper).
//!
//! Pipeline of one record: [`tsa`] → DFT of one averaged revolution (bin k = shaft order k) →
//! [`OrderSignals`] (regular, CI-residual, difference) and the mesh-band Hilbert envelope
//! ([`RecordAnalysis`]) → [`ConditionIndicators`]. NA4 and NB4 need the run ensemble, ordered by
//! severity: [`condition_indicators_series`]. The report's one-line definitions live with the
//! `condition_trend` output (`study::outputs::condition_trend`).
//!
//! Naming (docs/model.md P8): `residual_ci` is the condition-indicator literature's residual (TSA minus
//! the regular meshing components), not the paper's faulty-minus-healthy residual.
//!
//! Degenerate inputs never panic: records shorter than one revolution, not a whole number of
//! revolutions, or a configuration whose orders do not fit below the Nyquist order are
//! [`ConditionError`]s; an indicator whose denominator is zero (e.g. a zero signal) is NaN
//! (serialised by serde_json as `null`). An empty run gives an empty series.
//!
//! All FFTs use rustfft's scalar planner, so results are bit-identical across CPUs.

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};
use serde::Serialize;
use std::sync::Arc;

/// Errors of the condition-indicator pipeline (all inputs that cannot be analysed).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ConditionError {
    /// `samples_per_rev` is zero.
    #[error("samples per revolution must be positive")]
    ZeroSamplesPerRev,
    /// The record holds less than one revolution.
    #[error("record of {len} samples is shorter than one revolution ({samples_per_rev} samples)")]
    TooShort { len: usize, samples_per_rev: usize },
    /// The record is not a whole number of revolutions.
    #[error(
        "record of {len} samples is not a whole number of revolutions of {samples_per_rev} samples"
    )]
    NotWholeRevolutions { len: usize, samples_per_rev: usize },
    /// A TSA whose length differs from the configuration's samples per revolution.
    #[error("TSA of {len} samples, the configuration expects {samples_per_rev}")]
    LengthMismatch { len: usize, samples_per_rev: usize },
    /// The configuration is inconsistent (see the message).
    #[error("invalid condition-indicator configuration: {0}")]
    InvalidConfig(String),
}

/// Parameters of the order-domain decomposition and of the indicators (docs/model.md §5.3).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ConditionConfig {
    /// Number of teeth Z of the monitored gear: the mesh is shaft order Z (pinion: 25).
    pub teeth: usize,
    /// Samples per revolution of the monitored shaft = length of the TSA (docs/model.md §4.7: 10 000).
    pub samples_per_rev: usize,
    /// H: the regular signal keeps the mesh harmonics Z·h, h = 1…H.
    pub mesh_harmonics: usize,
    /// The regular signal also keeps shaft orders 1…this (docs/model.md §5.3: 2).
    pub shaft_orders: usize,
    /// The difference signal also removes the sidebands Z·h ± s, s = 1…this (docs/model.md §5.3: 1).
    pub sidebands: usize,
    /// NB4 band: shaft orders Z − B … Z + B around the first mesh harmonic; this is B.
    pub nb4_half_band: usize,
}

impl ConditionConfig {
    /// Configuration with H = every mesh harmonic at or below `max_frequency_hz` (Z·h·f_s ≤ limit),
    /// shaft orders 1, 2, one sideband and the NB4 half-band B = ⌊(Z − 1)/2⌋ (docs/model.md §5.3).
    pub fn new(
        teeth: usize,
        samples_per_rev: usize,
        shaft_frequency_hz: f64,
        max_frequency_hz: f64,
    ) -> Result<Self, ConditionError> {
        if !(shaft_frequency_hz > 0.0 && shaft_frequency_hz.is_finite()) {
            return Err(ConditionError::InvalidConfig(format!(
                "shaft frequency {shaft_frequency_hz} Hz must be positive and finite"
            )));
        }
        if !(max_frequency_hz > 0.0 && max_frequency_hz.is_finite()) {
            return Err(ConditionError::InvalidConfig(format!(
                "frequency limit {max_frequency_hz} Hz must be positive and finite"
            )));
        }
        let mesh_hz = teeth as f64 * shaft_frequency_hz;
        // The relative 1e-9 keeps a limit that is an exact multiple (20 kHz / 1 kHz) inclusive.
        let harmonics = (max_frequency_hz / mesh_hz * (1.0 + 1e-9)).floor();
        let cfg = Self {
            teeth,
            samples_per_rev,
            mesh_harmonics: if harmonics.is_finite() {
                harmonics as usize
            } else {
                0
            },
            shaft_orders: 2,
            sidebands: 1,
            nb4_half_band: teeth.saturating_sub(1) / 2,
        };
        cfg.validate()?;
        Ok(cfg)
    }

    /// The paper's pinion (docs/model.md §4.7–4.8, §5.3): Z = 25, 10 000 samples per revolution at 40 Hz,
    /// mesh harmonics up to 20 kHz (H = 20), shaft orders 1–2, one sideband, NB4 band 13–37.
    pub fn paper() -> Self {
        Self::new(25, 10_000, 40.0, 20_000.0).expect("the paper's configuration is valid")
    }

    /// Checks that every order used lies strictly between 0 and the Nyquist order N/2, that
    /// Z ≥ 2 (so the sideband Z − 1 exists), H ≥ 1 and B < Z.
    pub fn validate(&self) -> Result<(), ConditionError> {
        let n = self.samples_per_rev;
        if n == 0 {
            return Err(ConditionError::ZeroSamplesPerRev);
        }
        if self.teeth < 2 {
            return Err(ConditionError::InvalidConfig(format!(
                "{} teeth: at least 2 are needed for the sideband Z − 1",
                self.teeth
            )));
        }
        if self.mesh_harmonics == 0 {
            return Err(ConditionError::InvalidConfig(
                "no mesh harmonic below the frequency limit (H = 0)".into(),
            ));
        }
        if self.nb4_half_band >= self.teeth {
            return Err(ConditionError::InvalidConfig(format!(
                "NB4 half-band {} must be below the number of teeth {}",
                self.nb4_half_band, self.teeth
            )));
        }
        let highest = (self.teeth * self.mesh_harmonics + self.sidebands.max(1))
            .max(self.teeth + self.nb4_half_band)
            .max(self.shaft_orders);
        if 2 * highest >= n {
            return Err(ConditionError::InvalidConfig(format!(
                "order {highest} is not below the Nyquist order of {n} samples per revolution"
            )));
        }
        Ok(())
    }

    /// Class of order k (0 ≤ k ≤ N/2): regular (DC, shaft orders, mesh harmonics), a removed
    /// sideband, or neither.
    fn order_class(&self, k: usize) -> OrderClass {
        let z = self.teeth;
        let is_mesh = k > 0 && k.is_multiple_of(z) && k / z <= self.mesh_harmonics;
        if k == 0 || k <= self.shaft_orders || is_mesh {
            return OrderClass::Regular;
        }
        let is_sideband = (1..=self.mesh_harmonics).any(|h| {
            let m = z * h;
            (1..=self.sidebands).any(|s| k == m + s || (m > s && k == m - s))
        });
        if is_sideband {
            OrderClass::Sideband
        } else {
            OrderClass::Other
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum OrderClass {
    Regular,
    Sideband,
    Other,
}

/// Time-synchronous average: sample-by-sample mean of the record's whole revolutions
/// (docs/model.md §5.3). A record shorter than one revolution or not a whole number of revolutions is an
/// error (a mismatch signals a wrong `samples_per_rev`; nothing is silently discarded).
pub fn tsa(x: &[f64], samples_per_rev: usize) -> Result<Vec<f64>, ConditionError> {
    if samples_per_rev == 0 {
        return Err(ConditionError::ZeroSamplesPerRev);
    }
    let len = x.len();
    if len < samples_per_rev {
        return Err(ConditionError::TooShort {
            len,
            samples_per_rev,
        });
    }
    if !len.is_multiple_of(samples_per_rev) {
        return Err(ConditionError::NotWholeRevolutions {
            len,
            samples_per_rev,
        });
    }
    let revs = len / samples_per_rev;
    let mut avg = vec![0.0; samples_per_rev];
    for rev in x.chunks_exact(samples_per_rev) {
        for (a, v) in avg.iter_mut().zip(rev) {
            *a += v;
        }
    }
    let inv = 1.0 / revs as f64;
    avg.iter_mut().for_each(|a| *a *= inv);
    Ok(avg)
}

/// The three order-domain signals of one TSA revolution (docs/model.md §5.3), each N samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrderSignals {
    /// DC + shaft orders 1…`shaft_orders` + mesh harmonics Z·h, h = 1…H (MATLAB `tsaregular`).
    pub regular: Vec<f64>,
    /// TSA − regular: the CI literature's residual, not the paper's (docs/model.md P8).
    pub residual_ci: Vec<f64>,
    /// residual_ci minus the sidebands Z·h ± 1…`sidebands` (MATLAB `tsadifference`).
    pub difference: Vec<f64>,
}

/// Everything the indicators need from one record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordAnalysis {
    /// The TSA (one revolution, N samples).
    pub tsa: Vec<f64>,
    /// Regular, CI-residual and difference signals.
    pub signals: OrderSignals,
    /// NB4 envelope |b + iH[b]| of the TSA band-passed to orders Z − B … Z + B.
    pub envelope: Vec<f64>,
    /// Single-sided order amplitudes of the TSA, k = 0…N/2: A_0 = |X_0|/N, A_k = 2|X_k|/N
    /// (A_{N/2} = |X_{N/2}|/N for even N) (docs/model.md §5.2 scaling).
    pub amplitudes: Vec<f64>,
}

/// Forward and inverse scalar FFT plans of one length.
struct OrderFft {
    n: usize,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
}

impl OrderFft {
    fn new(n: usize) -> Self {
        let mut planner = FftPlannerScalar::<f64>::new();
        Self {
            n,
            forward: planner.plan_fft_forward(n),
            inverse: planner.plan_fft_inverse(n),
        }
    }

    fn spectrum(&self, x: &[f64]) -> Vec<Complex<f64>> {
        let mut buf: Vec<Complex<f64>> = x.iter().map(|&v| Complex::new(v, 0.0)).collect();
        self.forward.process(&mut buf);
        buf
    }

    /// Unnormalised inverse FFT divided by N.
    fn inverse_scaled(&self, mut buf: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
        self.inverse.process(&mut buf);
        let inv = 1.0 / self.n as f64;
        buf.iter_mut().for_each(|c| *c *= inv);
        buf
    }

    /// Real signal made of the bins k and N − k of `spec` for which `keep(k)`, 0 ≤ k ≤ N/2.
    fn synthesize(&self, spec: &[Complex<f64>], keep: impl Fn(usize) -> bool) -> Vec<f64> {
        let n = self.n;
        let buf = (0..n)
            .map(|i| {
                if keep(i.min(n - i)) {
                    spec[i]
                } else {
                    Complex::new(0.0, 0.0)
                }
            })
            .collect();
        self.inverse_scaled(buf).iter().map(|c| c.re).collect()
    }
}

fn amplitudes_from_spectrum(spec: &[Complex<f64>]) -> Vec<f64> {
    let n = spec.len();
    (0..=n / 2)
        .map(|k| {
            let scale = if k == 0 || 2 * k == n { 1.0 } else { 2.0 };
            scale * spec[k].norm() / n as f64
        })
        .collect()
}

/// Single-sided amplitude spectrum of one revolution, bin k = shaft order k, k = 0…N/2:
/// A_k = 2|X_k|/N (A_0 and, for even N, A_{N/2} with factor 1), so a cosine of amplitude a on
/// order k gives A_k = a (docs/model.md §5.2 scaling).
#[cfg(test)]
pub fn order_amplitudes(tsa: &[f64]) -> Vec<f64> {
    if tsa.is_empty() {
        return Vec::new();
    }
    amplitudes_from_spectrum(&OrderFft::new(tsa.len()).spectrum(tsa))
}

/// Hilbert envelope |x + iH[x]| through the FFT analytic signal (weights 1 at DC, 2 on positive
/// frequencies, 1 at Nyquist for even N, 0 on negative frequencies; as MATLAB `hilbert`).
/// An empty input gives an empty output.
#[cfg(test)]
pub fn hilbert_envelope(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n == 0 {
        return Vec::new();
    }
    let fft = OrderFft::new(n);
    let mut spec = fft.spectrum(x);
    for (k, c) in spec.iter_mut().enumerate() {
        let w = if k == 0 || 2 * k == n {
            1.0
        } else if 2 * k < n {
            2.0
        } else {
            0.0
        };
        *c *= w;
    }
    fft.inverse_scaled(spec).iter().map(|c| c.norm()).collect()
}

fn analyse_with(
    fft: &OrderFft,
    tsa: &[f64],
    cfg: &ConditionConfig,
) -> Result<RecordAnalysis, ConditionError> {
    cfg.validate()?;
    if tsa.len() != cfg.samples_per_rev {
        return Err(ConditionError::LengthMismatch {
            len: tsa.len(),
            samples_per_rev: cfg.samples_per_rev,
        });
    }
    let spec = fft.spectrum(tsa);
    let classes: Vec<OrderClass> = (0..=tsa.len() / 2).map(|k| cfg.order_class(k)).collect();
    let regular = fft.synthesize(&spec, |k| classes[k] == OrderClass::Regular);
    let sidebands = fft.synthesize(&spec, |k| classes[k] == OrderClass::Sideband);
    let residual_ci: Vec<f64> = tsa.iter().zip(&regular).map(|(t, r)| t - r).collect();
    let difference = residual_ci
        .iter()
        .zip(&sidebands)
        .map(|(r, s)| r - s)
        .collect();

    // Analytic signal of the band Z − B … Z + B: twice the positive-order bins, nothing else.
    let (lo, hi) = (cfg.teeth - cfg.nb4_half_band, cfg.teeth + cfg.nb4_half_band);
    let band = (0..tsa.len())
        .map(|k| {
            if (lo..=hi).contains(&k) {
                spec[k] * 2.0
            } else {
                Complex::new(0.0, 0.0)
            }
        })
        .collect();
    let envelope = fft.inverse_scaled(band).iter().map(|c| c.norm()).collect();

    Ok(RecordAnalysis {
        tsa: tsa.to_vec(),
        signals: OrderSignals {
            regular,
            residual_ci,
            difference,
        },
        envelope,
        amplitudes: amplitudes_from_spectrum(&spec),
    })
}

/// Order-domain decomposition and NB4 envelope of one TSA revolution (docs/model.md §5.3); the TSA must
/// have `cfg.samples_per_rev` samples.
pub fn analyse_tsa(tsa: &[f64], cfg: &ConditionConfig) -> Result<RecordAnalysis, ConditionError> {
    cfg.validate()?;
    analyse_with(&OrderFft::new(cfg.samples_per_rev), tsa, cfg)
}

/// [`tsa`] of a record (whole revolutions of `cfg.samples_per_rev`) followed by [`analyse_tsa`].
#[cfg(test)]
pub fn analyse_record(x: &[f64], cfg: &ConditionConfig) -> Result<RecordAnalysis, ConditionError> {
    analyse_tsa(&tsa(x, cfg.samples_per_rev)?, cfg)
}

/// Regular, CI-residual and difference signals of one TSA revolution (docs/model.md §5.3).
#[cfg(test)]
pub fn order_signals(tsa: &[f64], cfg: &ConditionConfig) -> Result<OrderSignals, ConditionError> {
    Ok(analyse_tsa(tsa, cfg)?.signals)
}

/// Standard gear condition indicators of one record of a run (docs/model.md §5.3). Dimensionless.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ConditionIndicators {
    /// FM0 = (max TSA − min TSA) / Σ_{h=1}^{H} A(Z·h) (Stewart 1977).
    pub fm0: f64,
    /// FM4 = N Σ(d − d̄)⁴ / [Σ(d − d̄)²]², d = difference signal (Stewart 1977).
    pub fm4: f64,
    /// M6A = N² Σ(d − d̄)⁶ / [Σ(d − d̄)²]³ (Martin 1989).
    pub m6a: f64,
    /// M8A = N³ Σ(d − d̄)⁸ / [Σ(d − d̄)²]⁴ (Martin 1989; N³, not N²).
    pub m8a: f64,
    /// NA4 = N Σ(r_M − r̄_M)⁴ / {(1/M) Σ_{j≤M} Σ(r_j − r̄_j)²}², r = residual_ci (Zakrajsek 1994).
    pub na4: f64,
    /// NA4* = N Σ(r_M − r̄_M)⁴ / {Σ(r_h − r̄_h)²}², r_h of the healthy record (Decker 2002).
    pub na4_star: f64,
    /// NB4 = NA4 with r replaced by the mesh-band envelope E (Zakrajsek 1994).
    pub nb4: f64,
    /// ER = RMS(d) / RMS(regular), RMS about the mean (Swansson 1980).
    pub er: f64,
    /// SLF = [A(Z − 1) + A(Z + 1)] / RMS(TSA), RMS about the mean (MATLAB gearConditionMetrics).
    pub slf: f64,
    /// SI = [A(Z − 1) + A(Z + 1)] / 2 (MATLAB gearConditionMetrics).
    pub si: f64,
}

/// Central moments (1/N) Σ(x − x̄)^p for p = 2, 4, 6, 8 (two-pass; NaN for an empty slice).
#[derive(Debug, Clone, Copy)]
struct Moments {
    m2: f64,
    m4: f64,
    m6: f64,
    m8: f64,
}

impl Moments {
    fn of(x: &[f64]) -> Self {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let (mut s2, mut s4, mut s6, mut s8) = (0.0, 0.0, 0.0, 0.0);
        for v in x {
            let d2 = (v - mean) * (v - mean);
            let d4 = d2 * d2;
            s2 += d2;
            s4 += d4;
            s6 += d4 * d2;
            s8 += d4 * d4;
        }
        Self {
            m2: s2 / n,
            m4: s4 / n,
            m6: s6 / n,
            m8: s8 / n,
        }
    }
}

/// Indicators of every record of a run from its analyses, ordered by increasing severity; record
/// M (1-based) uses the CI-residual and envelope variances averaged over records 1…M for NA4 and
/// NB4, and the `healthy` record's CI-residual variance for NA4* (docs/model.md §5.3). All analyses must
/// come from the same `cfg`.
pub fn indicators_series(
    analyses: &[RecordAnalysis],
    healthy: &RecordAnalysis,
    cfg: &ConditionConfig,
) -> Vec<ConditionIndicators> {
    let healthy_r2 = Moments::of(&healthy.signals.residual_ci).m2;
    let (mut sum_r2, mut sum_e2) = (0.0, 0.0);
    analyses
        .iter()
        .enumerate()
        .map(|(j, a)| {
            let d = Moments::of(&a.signals.difference);
            let r = Moments::of(&a.signals.residual_ci);
            let e = Moments::of(&a.envelope);
            let regular = Moments::of(&a.signals.regular);
            let tsa = Moments::of(&a.tsa);
            sum_r2 += r.m2;
            sum_e2 += e.m2;
            let m = (j + 1) as f64;
            let (mean_r2, mean_e2) = (sum_r2 / m, sum_e2 / m);

            let amp = |k: usize| a.amplitudes.get(k).copied().unwrap_or(f64::NAN);
            let z = cfg.teeth;
            let mesh_sum: f64 = (1..=cfg.mesh_harmonics).map(|h| amp(z * h)).sum();
            let (max, min) = a
                .tsa
                .iter()
                .fold((f64::NEG_INFINITY, f64::INFINITY), |(hi, lo), &v| {
                    (hi.max(v), lo.min(v))
                });
            let sb = amp(z - 1) + amp(z + 1);

            ConditionIndicators {
                fm0: (max - min) / mesh_sum,
                fm4: d.m4 / (d.m2 * d.m2),
                m6a: d.m6 / (d.m2 * d.m2 * d.m2),
                m8a: d.m8 / (d.m2 * d.m2 * d.m2 * d.m2),
                na4: r.m4 / (mean_r2 * mean_r2),
                na4_star: r.m4 / (healthy_r2 * healthy_r2),
                nb4: e.m4 / (mean_e2 * mean_e2),
                er: (d.m2 / regular.m2).sqrt(),
                slf: sb / tsa.m2.sqrt(),
                si: sb / 2.0,
            }
        })
        .collect()
}

/// Condition indicators of a run (docs/model.md §5.3): `records` are raw records (whole revolutions of
/// `cfg.samples_per_rev` samples) ordered by increasing severity, `healthy` the healthy record
/// for NA4*. Record M's NA4/NB4 use the variances averaged over records 1…M; for a single record
/// NA4 is the kurtosis of its CI-residual. Errors if any record cannot be averaged.
pub fn condition_indicators_series(
    records: &[Vec<f64>],
    healthy: &[f64],
    cfg: &ConditionConfig,
) -> Result<Vec<ConditionIndicators>, ConditionError> {
    cfg.validate()?;
    let fft = OrderFft::new(cfg.samples_per_rev);
    let analyse = |x: &[f64]| analyse_with(&fft, &tsa(x, cfg.samples_per_rev)?, cfg);
    let healthy = analyse(healthy)?;
    let analyses = records
        .iter()
        .map(|x| analyse(x))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(indicators_series(&analyses, &healthy, cfg))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};
    use std::f64::consts::PI;

    const N: usize = 10_000;

    /// One revolution of Σ a·cos(k θ + φ) over the (order, amplitude, phase) triples.
    fn orders(n: usize, comps: &[(usize, f64, f64)]) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let theta = 2.0 * PI * i as f64 / n as f64;
                comps
                    .iter()
                    .map(|&(k, a, p)| a * (k as f64 * theta + p).cos())
                    .sum()
            })
            .collect()
    }

    fn gaussian(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                let v: f64 = StandardNormal.sample(&mut rng);
                sigma * v
            })
            .collect()
    }

    fn add(a: &[f64], b: &[f64]) -> Vec<f64> {
        a.iter().zip(b).map(|(x, y)| x + y).collect()
    }

    fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
        assert_eq!(a.len(), b.len());
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// Independent kurtosis: (1/N)Σ(x−x̄)⁴ / [(1/N)Σ(x−x̄)²]².
    fn kurtosis(x: &[f64]) -> f64 {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let m2 = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
        let m4 = x.iter().map(|v| (v - mean).powi(4)).sum::<f64>() / n;
        m4 / (m2 * m2)
    }

    fn single(tsa: &[f64], cfg: &ConditionConfig) -> ConditionIndicators {
        let a = analyse_tsa(tsa, cfg).unwrap();
        indicators_series(std::slice::from_ref(&a), &a, cfg)[0]
    }

    #[test]
    fn paper_config_values() {
        let cfg = ConditionConfig::paper();
        assert_eq!(cfg.teeth, 25);
        assert_eq!(cfg.samples_per_rev, 10_000);
        assert_eq!(cfg.mesh_harmonics, 20);
        assert_eq!(cfg.shaft_orders, 2);
        assert_eq!(cfg.sidebands, 1);
        assert_eq!(cfg.nb4_half_band, 12);
        // 20.5 kHz still gives 20 harmonics, 19.99 kHz gives 19.
        assert_eq!(
            ConditionConfig::new(25, N, 40.0, 20_500.0)
                .unwrap()
                .mesh_harmonics,
            20
        );
        assert_eq!(
            ConditionConfig::new(25, N, 40.0, 19_990.0)
                .unwrap()
                .mesh_harmonics,
            19
        );
    }

    #[test]
    fn tsa_averages_whole_revolutions() {
        let x = [1.0, 2.0, 3.0, 3.0, 4.0, 5.0, 5.0, 6.0, 10.0];
        assert_eq!(tsa(&x, 3).unwrap(), vec![3.0, 4.0, 6.0]);
        assert_eq!(tsa(&x, 9).unwrap(), x.to_vec());
        assert_eq!(
            tsa(&x, 4),
            Err(ConditionError::NotWholeRevolutions {
                len: 9,
                samples_per_rev: 4
            })
        );
        assert_eq!(
            tsa(&x, 10),
            Err(ConditionError::TooShort {
                len: 9,
                samples_per_rev: 10
            })
        );
        assert_eq!(tsa(&x, 0), Err(ConditionError::ZeroSamplesPerRev));
        assert!(matches!(tsa(&[], 3), Err(ConditionError::TooShort { .. })));
    }

    #[test]
    fn order_amplitudes_scaling() {
        let x = orders(N, &[(0, 0.7, 0.0), (25, 1.5, 0.4), (3, 0.25, -1.0)]);
        let a = order_amplitudes(&x);
        assert_eq!(a.len(), N / 2 + 1);
        assert!((a[0] - 0.7).abs() < 1e-12);
        assert!((a[25] - 1.5).abs() < 1e-12);
        assert!((a[3] - 0.25).abs() < 1e-12);
        assert!(a[4] < 1e-12);
        assert!(order_amplitudes(&[]).is_empty());
    }

    #[test]
    fn decomposition_of_known_orders() {
        let cfg = ConditionConfig::paper();
        // Regular: DC, orders 1, 2, mesh harmonics 25, 50, 500 (= 25·20, the last one kept).
        let regular_c = [
            (0, 0.3, 0.0),
            (1, 0.8, 0.1),
            (2, 0.6, -0.7),
            (25, 1.0, 0.2),
            (50, 0.5, 1.1),
            (500, 0.2, -2.0),
        ];
        // First-order sidebands of harmonics 1, 2 and 20.
        let sideband_c = [
            (24, 0.11, 0.5),
            (26, 0.07, -0.3),
            (49, 0.05, 2.2),
            (51, 0.04, 0.9),
            (499, 0.03, 0.0),
            (501, 0.02, 1.0),
        ];
        // Neither: order 3, 23 and 27 (second sidebands), 40, 77, and the 21st mesh harmonic 525
        // (above 20 kHz) with its sideband 526.
        let other_c = [
            (3, 0.09, 0.3),
            (23, 0.06, 0.0),
            (27, 0.05, 1.0),
            (40, 0.08, -1.5),
            (77, 0.04, 0.2),
            (525, 0.3, 0.6),
            (526, 0.01, 0.1),
        ];
        let reg = orders(N, &regular_c);
        let sb = orders(N, &sideband_c);
        let other = orders(N, &other_c);
        let tsa = add(&add(&reg, &sb), &other);
        let s = order_signals(&tsa, &cfg).unwrap();

        assert!(max_abs_diff(&s.regular, &reg) < 1e-12);
        assert!(max_abs_diff(&s.residual_ci, &add(&sb, &other)) < 1e-12);
        assert!(max_abs_diff(&s.difference, &other) < 1e-12);
        assert!(max_abs_diff(&add(&s.regular, &s.residual_ci), &tsa) < 1e-12);

        // The difference has no ±1 sidebands of any kept mesh harmonic, and no regular order.
        let ad = order_amplitudes(&s.difference);
        for h in 1..=cfg.mesh_harmonics {
            for k in [25 * h - 1, 25 * h, 25 * h + 1] {
                assert!(ad[k] < 1e-12, "order {k}: {}", ad[k]);
            }
        }
        assert!(ad[0] < 1e-12 && ad[1] < 1e-12 && ad[2] < 1e-12);
        assert!((ad[525] - 0.3).abs() < 1e-12);
        // The regular signal contains exactly the mesh harmonics and orders 0, 1, 2.
        let ar = order_amplitudes(&s.regular);
        for (k, amp) in ar.iter().enumerate() {
            let expected = regular_c.iter().find(|c| c.0 == k).map_or(0.0, |c| c.1);
            assert!((amp - expected).abs() < 1e-12, "order {k}: {amp}");
        }
    }

    #[test]
    fn regular_plus_residual_is_tsa_on_noise() {
        let cfg = ConditionConfig::paper();
        let tsa = add(&orders(N, &[(25, 1.0, 0.0)]), &gaussian(N, 0.3, 11));
        let s = order_signals(&tsa, &cfg).unwrap();
        assert!(max_abs_diff(&add(&s.regular, &s.residual_ci), &tsa) < 1e-12);
    }

    #[test]
    fn fm0_hand_computed() {
        // 2 + cos 25θ + 0.5 cos 3θ: max 3.5 at θ = 0, min 0.5 at θ = π (both cosines −1, sample
        // N/2), p-p = 3; mesh amplitudes sum to 1 (order 3 is not a mesh harmonic) → FM0 = 3.
        let cfg = ConditionConfig::paper();
        let tsa = orders(N, &[(0, 2.0, 0.0), (25, 1.0, 0.0), (3, 0.5, 0.0)]);
        let ci = single(&tsa, &cfg);
        assert!((ci.fm0 - 3.0).abs() < 1e-12, "FM0 = {}", ci.fm0);
        // A pure mesh tone sampled at its extremes (order 50: n = 0 and n = 100): p-p 2a over a.
        let ci = single(&orders(N, &[(50, 0.4, 0.0)]), &cfg);
        assert!((ci.fm0 - 2.0).abs() < 1e-9, "FM0 = {}", ci.fm0);
    }

    #[test]
    fn er_of_regular_and_known_signals() {
        let cfg = ConditionConfig::paper();
        let regular = orders(
            N,
            &[(0, 5.0, 0.0), (1, 0.3, 0.2), (2, 0.2, 0.0), (25, 1.0, 0.4)],
        );
        let ci = single(&regular, &cfg);
        assert!(ci.er.abs() < 1e-12, "ER = {}", ci.er);
        // d = 0.5 cos 7θ, regular = cos 25θ (+ DC, which does not enter): ER = 0.5.
        let tsa = orders(N, &[(0, 5.0, 0.0), (25, 1.0, 0.0), (7, 0.5, 1.0)]);
        let ci = single(&tsa, &cfg);
        assert!((ci.er - 0.5).abs() < 1e-12, "ER = {}", ci.er);
    }

    #[test]
    fn slf_and_si_from_sideband_amplitudes() {
        let cfg = ConditionConfig::paper();
        let tsa = orders(
            N,
            &[
                (0, 1.0, 0.0),
                (25, 1.0, 0.0),
                (24, 0.2, 0.7),
                (26, 0.1, 0.3),
                (27, 0.5, 0.0),
            ],
        );
        let ci = single(&tsa, &cfg);
        assert!((ci.si - 0.15).abs() < 1e-12, "SI = {}", ci.si);
        let std = ((1.0 + 0.04 + 0.01 + 0.25) / 2.0_f64).sqrt();
        assert!((ci.slf - 0.3 / std).abs() < 1e-12, "SLF = {}", ci.slf);
    }

    #[test]
    fn na4_single_record_is_kurtosis_of_residual() {
        let cfg = ConditionConfig::paper();
        let mut noise = gaussian(N, 0.1, 5);
        noise[1234] += 2.0; // an impulse, so the kurtosis is far from 3
        let tsa = add(&orders(N, &[(25, 1.0, 0.0), (50, 0.3, 0.5)]), &noise);
        let a = analyse_tsa(&tsa, &cfg).unwrap();
        let ci = indicators_series(std::slice::from_ref(&a), &a, &cfg)[0];
        let k = kurtosis(&a.signals.residual_ci);
        assert!(k > 5.0, "kurtosis {k}");
        assert!((ci.na4 - k).abs() < 1e-10 * k, "NA4 {} vs {k}", ci.na4);
        assert!((ci.na4_star - k).abs() < 1e-10 * k);
        assert!((ci.nb4 - kurtosis(&a.envelope)).abs() < 1e-10 * ci.nb4);
    }

    #[test]
    fn na4_series_uses_running_variance() {
        // Records of two revolutions; CI-residual r_j = a_j cos 3θ with a = 1, 2, 3:
        // Σr⁴ = 3Na⁴/8, Σr² = Na²/2, so NA4_M = 1.5 a_M⁴ / (mean_{j≤M} a_j²)²:
        // 1.5, 1.5·16/2.5² = 3.84, 1.5·81/(14/3)² = 5.579 081 6…; NA4* (healthy a = 1) = 1.5 a⁴.
        let cfg = ConditionConfig::paper();
        let record = |a: f64| {
            let rev = orders(N, &[(25, 1.0, 0.0), (1, 0.2, 0.0), (3, a, 0.4)]);
            [rev.clone(), rev].concat()
        };
        let records: Vec<Vec<f64>> = [1.0, 2.0, 3.0].iter().map(|&a| record(a)).collect();
        let ci = condition_indicators_series(&records, &records[0], &cfg).unwrap();
        let na4 = [1.5, 3.84, 1.5 * 81.0 / (14.0_f64 / 3.0).powi(2)];
        let na4_star = [1.5, 24.0, 121.5];
        for m in 0..3 {
            assert!(
                (ci[m].na4 - na4[m]).abs() < 1e-10,
                "NA4[{m}] = {}",
                ci[m].na4
            );
            assert!(
                (ci[m].na4_star - na4_star[m]).abs() < 1e-9,
                "{}",
                ci[m].na4_star
            );
            // Order 3 is no sideband: FM4 of a sinusoid is 1.5 for every record.
            assert!((ci[m].fm4 - 1.5).abs() < 1e-10);
        }
    }

    #[test]
    fn nb4_series_uses_running_envelope_variance() {
        // TSA = (1 + m cos θ) cos 25θ: band 13–37 holds orders 24, 25, 26, envelope 1 + m cos θ,
        // so NB4 follows the NA4 arithmetic above with m = 0.1, 0.2, 0.3.
        let cfg = ConditionConfig::paper();
        let record = |m: f64| orders(N, &[(25, 1.0, 0.0), (24, m / 2.0, 0.0), (26, m / 2.0, 0.0)]);
        let records: Vec<Vec<f64>> = [0.1, 0.2, 0.3].iter().map(|&m| record(m)).collect();
        let ci = condition_indicators_series(&records, &records[0], &cfg).unwrap();
        let nb4 = [1.5, 3.84, 1.5 * 81.0 / (14.0_f64 / 3.0).powi(2)];
        for m in 0..3 {
            assert!(
                (ci[m].nb4 - nb4[m]).abs() < 1e-9,
                "NB4[{m}] = {}",
                ci[m].nb4
            );
        }
    }

    #[test]
    fn hilbert_envelope_recovers_modulation() {
        // (1 + 0.5 cos(2π·3n/N)) cos(2π·100n/N + 0.3), N = 1000 and an odd length 999.
        for n in [1000usize, 999] {
            let x: Vec<f64> = (0..n)
                .map(|i| {
                    let t = i as f64 / n as f64;
                    (1.0 + 0.5 * (2.0 * PI * 3.0 * t).cos()) * (2.0 * PI * 100.0 * t + 0.3).cos()
                })
                .collect();
            let env = hilbert_envelope(&x);
            let expected: Vec<f64> = (0..n)
                .map(|i| 1.0 + 0.5 * (2.0 * PI * 3.0 * i as f64 / n as f64).cos())
                .collect();
            assert!(max_abs_diff(&env, &expected) < 1e-12, "N = {n}");
        }
        assert!(hilbert_envelope(&[]).is_empty());
        // The mesh-band envelope of the TSA does the same, ignoring components outside 13–37.
        let cfg = ConditionConfig::paper();
        let tsa = orders(
            N,
            &[
                (25, 1.0, 0.0),
                (23, 0.2, 0.0),
                (27, 0.2, 0.0),
                (50, 3.0, 0.0),
                (5, 1.0, 0.0),
            ],
        );
        let a = analyse_tsa(&tsa, &cfg).unwrap();
        let expected = orders(N, &[(0, 1.0, 0.0), (2, 0.4, 0.0)]);
        assert!(max_abs_diff(&a.envelope, &expected) < 1e-12);
    }

    #[test]
    fn gaussian_difference_moments() {
        // Mesh harmonics (amplitude ≫ noise) plus white Gaussian noise: the difference is
        // Gaussian, so FM4 → 3, M6A → 15, M8A → 105. Standard errors per record of N samples
        // (delta method): √(24/N), √(6120/N), √(1 663 200/N) = 0.049, 0.78, 12.9; the test
        // averages R = 16 records and allows 4 standard errors of the mean.
        let cfg = ConditionConfig::paper();
        let mesh = orders(N, &[(25, 1.0, 0.0), (50, 0.6, 1.0), (75, 0.3, 2.0)]);
        let r = 16usize;
        let (mut fm4, mut m6a, mut m8a) = (0.0, 0.0, 0.0);
        for seed in 0..r as u64 {
            let tsa = add(&mesh, &gaussian(N, 0.05, 100 + seed));
            let ci = single(&tsa, &cfg);
            let se = (24.0 / N as f64).sqrt();
            assert!((ci.fm4 - 3.0).abs() < 4.0 * se, "FM4 = {}", ci.fm4);
            fm4 += ci.fm4 / r as f64;
            m6a += ci.m6a / r as f64;
            m8a += ci.m8a / r as f64;
        }
        let sqrt_rn = ((r * N) as f64).sqrt();
        assert!(
            (fm4 - 3.0).abs() < 4.0 * 24.0_f64.sqrt() / sqrt_rn,
            "FM4 {fm4}"
        );
        assert!(
            (m6a - 15.0).abs() < 4.0 * 6120.0_f64.sqrt() / sqrt_rn,
            "M6A {m6a}"
        );
        assert!(
            (m8a - 105.0).abs() < 4.0 * 1_663_200.0_f64.sqrt() / sqrt_rn,
            "M8A {m8a}"
        );
        eprintln!("Gaussian mean of {r}: FM4 {fm4:.4}, M6A {m6a:.3}, M8A {m8a:.2}");
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        let cfg = ConditionConfig::paper();
        // Zero signal: every ratio is 0/0 = NaN, SI (an amplitude) is 0.
        let zero = vec![0.0; 2 * N];
        let ci = condition_indicators_series(std::slice::from_ref(&zero), &zero, &cfg).unwrap();
        let c = ci[0];
        for v in [
            c.fm0, c.fm4, c.m6a, c.m8a, c.na4, c.na4_star, c.nb4, c.er, c.slf,
        ] {
            assert!(v.is_nan());
        }
        assert_eq!(c.si, 0.0);
        // Too short and not whole revolutions: errors.
        let short = vec![1.0; N - 1];
        assert!(matches!(
            condition_indicators_series(std::slice::from_ref(&short), &zero, &cfg),
            Err(ConditionError::TooShort { .. })
        ));
        assert!(matches!(
            condition_indicators_series(std::slice::from_ref(&zero), &short, &cfg),
            Err(ConditionError::TooShort { .. })
        ));
        assert!(matches!(
            analyse_record(&vec![1.0; N + 1], &cfg),
            Err(ConditionError::NotWholeRevolutions { .. })
        ));
        assert!(matches!(
            analyse_tsa(&vec![1.0; N / 2], &cfg),
            Err(ConditionError::LengthMismatch { .. })
        ));
        // Empty run: empty series.
        assert!(
            condition_indicators_series(&[], &zero, &cfg)
                .unwrap()
                .is_empty()
        );
        // Orders above Nyquist, no harmonic below the limit, too few teeth: configuration errors.
        assert!(matches!(
            ConditionConfig::new(25, 1000, 40.0, 20_000.0),
            Err(ConditionError::InvalidConfig(_))
        ));
        assert!(matches!(
            ConditionConfig::new(25, N, 40.0, 500.0),
            Err(ConditionError::InvalidConfig(_))
        ));
        assert!(ConditionConfig::new(1, N, 40.0, 20_000.0).is_err());
        assert!(ConditionConfig::new(25, 0, 40.0, 20_000.0).is_err());
        assert!(ConditionConfig::new(25, N, f64::NAN, 20_000.0).is_err());
        // A zero healthy record makes NA4* = +∞ (x/0), not a panic.
        let noisy = add(&orders(N, &[(25, 1.0, 0.0)]), &gaussian(N, 0.1, 3));
        let ci = condition_indicators_series(&[noisy], &vec![0.0; N], &cfg).unwrap();
        assert!(ci[0].na4.is_finite() && ci[0].na4_star == f64::INFINITY);
    }

    #[test]
    fn indicators_serialize() {
        let cfg = ConditionConfig::paper();
        let ci = single(&orders(N, &[(25, 1.0, 0.0), (7, 0.1, 0.0)]), &cfg);
        let json = serde_json::to_string(&ci).unwrap();
        for key in [
            "fm0", "fm4", "m6a", "m8a", "na4", "na4_star", "nb4", "er", "slf", "si",
        ] {
            assert!(json.contains(&format!("\"{key}\"")), "{json}");
        }
    }
}
