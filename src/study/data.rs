//! The analysis stage of one experiment: mesh stiffness of every case, the simulated signals,
//! noise, residuals, indicators and spectra, and the contact analyses. Outputs and claims only
//! read from here.

use super::error::StudyError;
use super::metric::{Metric, MetricSource, ScalarMetric, SignalKind};
use super::needs::Needs;
use crate::contact::{self, ContactAnalysis, Fig5Cases, Fig5Study};
use crate::dynamics::{self, Response};
use crate::experiment::Experiment;
use crate::signal::indicators::{self, Indicators};
use crate::signal::noise::{self, NoisyCase};
use crate::signal::spectrum::{
    FftBuffers, MinProminence, SpectralPeak, Spectrum, SpectrumAnalyzer,
};
use crate::stiffness::{MeshStiffness, PairTableCache, StiffnessModel};
use rayon::prelude::*;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

/// Angular samples per revolution used for K_T statistics and stiffness figures (0.01°).
pub const KT_SAMPLES: usize = 36_000;

/// K_T(φ) sampled over one revolution, and its statistics.
#[derive(Debug, Clone)]
pub struct KtCurve {
    /// K_T at φ_i = 2π i / [`KT_SAMPLES`] (N/m).
    pub samples: Vec<f64>,
    pub min: f64,
    pub mean: f64,
    pub max: f64,
}

/// The mesh stiffness of one crack state; its sampled curve is computed on first use and shared
/// by every case with the same state.
#[derive(Debug, Clone)]
pub struct StiffnessCase {
    pub mesh: Arc<MeshStiffness>,
    curve: Arc<OnceLock<KtCurve>>,
}

impl StiffnessCase {
    fn new(mesh: Arc<MeshStiffness>) -> Self {
        Self {
            mesh,
            curve: Arc::new(OnceLock::new()),
        }
    }

    /// K_T over one revolution at [`KT_SAMPLES`] angles, with min, mean and max.
    pub fn curve(&self) -> &KtCurve {
        self.curve.get_or_init(|| {
            let samples: Vec<f64> = (0..KT_SAMPLES)
                .map(|i| self.mesh.total(2.0 * PI * i as f64 / KT_SAMPLES as f64))
                .collect();
            KtCurve {
                min: samples.iter().copied().fold(f64::INFINITY, f64::min),
                max: samples.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                mean: samples.iter().sum::<f64>() / KT_SAMPLES as f64,
                samples,
            }
        })
    }
}

/// Everything derived from one case's signal.
#[derive(Debug, Clone)]
pub struct SignalCase {
    /// The clean analysed signal y1 − mean(y1) (m).
    pub clean: Arc<Vec<f64>>,
    /// RMS of the clean signal (m).
    pub clean_rms: f64,
    /// Half the peak-to-peak range of the clean signal (m).
    pub clean_half_range: f64,
    /// Index into `StudyData::responses` of the simulation this case used.
    pub response: usize,
    /// The noisy original and the paper's residual, with the seed and streams used.
    pub noisy: NoisyCase,
    /// Table 5 indicators; None when undefined (e.g. a noiseless healthy residual is zero).
    pub original: Option<Indicators>,
    pub residual: Option<Indicators>,
    pub spectrum_original: Spectrum,
    pub spectrum_residual: Spectrum,
}

impl SignalCase {
    pub fn signal(&self, s: SignalKind) -> &[f64] {
        match s {
            SignalKind::Original => &self.noisy.original,
            SignalKind::Residual => &self.noisy.residual,
        }
    }

    pub fn indicators(&self, s: SignalKind) -> Option<&Indicators> {
        match s {
            SignalKind::Original => self.original.as_ref(),
            SignalKind::Residual => self.residual.as_ref(),
        }
    }

    pub fn spectrum(&self, s: SignalKind) -> &Spectrum {
        match s {
            SignalKind::Original => &self.spectrum_original,
            SignalKind::Residual => &self.spectrum_residual,
        }
    }
}

/// The noise stream key of case `c` of sweep `s`: streams never repeat across sweeps.
pub fn noise_case_key(sweep: usize, case: usize) -> u32 {
    (sweep as u32) << 16 | case as u32
}

/// The indicators of a signal against its healthy reference; the healthy case uses its own RMS.
pub fn case_indicators(x: &[f64], healthy: &[f64], is_reference: bool) -> Option<Indicators> {
    if is_reference {
        indicators::reference_indicators(x).ok()
    } else {
        let rms_h = indicators::rms(healthy).ok()?;
        indicators::indicators(x, rms_h).ok()
    }
}

/// One simulation's response (records emptied) and its clean signal.
type Simulated = (Response, Arc<Vec<f64>>);

/// All computed data of one experiment.
pub struct StudyData<'a> {
    pub exp: &'a Experiment,
    pub model: Option<StiffnessModel>,
    /// `stiffness[sweep][case]`.
    pub stiffness: Vec<Vec<StiffnessCase>>,
    /// One simulation per distinct crack state.
    /// The responses' scalars; their y1 and F_m records are emptied once the clean signal of
    /// each is taken (no output reads them), so that a sweep does not hold them all.
    pub responses: Vec<Response>,
    /// `clean[i]`: y1 − mean(y1) of `responses[i]` (m).
    clean: Vec<Arc<Vec<f64>>>,
    /// `case_response[sweep][case]`: index into `responses`.
    pub case_response: Vec<Vec<usize>>,
    /// `signals[sweep][case]`, empty when the experiment needs no dynamics.
    pub signals: Vec<Vec<SignalCase>>,
    pub analyzer: Option<SpectrumAnalyzer>,
    /// Contact analyses by steps per revolution, in the order asked (paper Fig. 4).
    pub contacts: Vec<(u32, ContactAnalysis)>,
    /// Fig. 5 studies, in the order asked.
    pub ratio_studies: Vec<(Fig5Cases, Fig5Study)>,
}

impl<'a> StudyData<'a> {
    /// Stiffness of every case (each distinct crack state tabulated once) and the contact
    /// analyses, as far as `needs` asks.
    pub fn new(exp: &'a Experiment, needs: &Needs) -> Result<Self, StudyError> {
        let mut data = Self {
            exp,
            model: None,
            stiffness: Vec::new(),
            responses: Vec::new(),
            clean: Vec::new(),
            case_response: Vec::new(),
            signals: Vec::new(),
            analyzer: None,
            contacts: Vec::new(),
            ratio_studies: Vec::new(),
        };
        let err = |e: contact::ContactError| StudyError::Contact(e.to_string());
        for &(_, steps) in &needs.contacts {
            if data.contacts.iter().all(|(s, _)| *s != steps) {
                let a = contact::analyse_contacts(&exp.pair, steps as usize).map_err(err)?;
                data.contacts.push((steps, a));
            }
        }
        for cases in &needs.ratio_studies {
            if data.ratio_studies.iter().all(|(c, _)| c != cases) {
                let study = contact::fig5_study(&exp.pair, cases).map_err(err)?;
                data.ratio_studies.push((cases.clone(), study));
            }
        }
        if !needs.stiffness {
            return Ok(data);
        }
        let model = StiffnessModel::new(&exp.pair, &exp.crack_path, &exp.model)?;
        let mut cache = PairTableCache::new();
        let points = exp.simulation.stiffness_grid_points;
        // each distinct crack state once (pair tables shared through the cache)
        let states = DistinctStates::of(exp);
        let cases: Vec<StiffnessCase> = states
            .first
            .iter()
            .map(|&(sw, c)| {
                let cracks = &exp.sweeps[sw].cases[c].cracks;
                Ok(StiffnessCase::new(Arc::new(
                    model.mesh_stiffness(cracks, points, &mut cache)?,
                )))
            })
            .collect::<Result<_, StudyError>>()?;
        data.stiffness = states
            .index
            .iter()
            .map(|row| row.iter().map(|&i| cases[i].clone()).collect())
            .collect();
        data.model = Some(model);
        Ok(data)
    }

    /// Simulates every distinct crack state, [`dynamics::LANES`] states at a time in SIMD lanes
    /// ([`dynamics::simulate_batch`]) and the batches in parallel; `tick` is called after each
    /// simulation.
    pub fn simulate(&mut self, tick: &(dyn Fn() + Sync)) -> Result<(), StudyError> {
        let exp = self.exp;
        let DistinctStates {
            first: order,
            index: case_response,
        } = DistinctStates::simulations(exp);
        let batches: Vec<Vec<Result<Simulated, StudyError>>> = order
            .par_chunks(dynamics::LANES)
            .map(|chunk| {
                let cases: Vec<dynamics::Case<'_>> = chunk
                    .iter()
                    .map(|&(s, c)| dynamics::Case {
                        pair: &exp.pair,
                        op: exp.operating_of(s, c),
                        sim: exp.simulation_of(s, c),
                        opts: &exp.model,
                        stiffness: &self.stiffness[s][c].mesh,
                    })
                    .collect();
                let out = dynamics::simulate_batch(&cases);
                chunk.iter().for_each(|_| tick());
                out.into_iter()
                    .zip(chunk)
                    .map(|(r, &(s, c))| {
                        let mut r = r.map_err(|e| StudyError::Dynamics {
                            case: exp.sweeps[s].cases[c].label.clone(),
                            source: e,
                        })?;
                        let clean = Arc::new(noise::remove_mean(&r.y1));
                        r.y1 = Vec::new();
                        r.mesh_force = Vec::new();
                        Ok((r, clean))
                    })
                    .collect()
            })
            .collect();
        let (responses, clean): (Vec<Response>, Vec<Arc<Vec<f64>>>) = batches
            .into_iter()
            .flatten()
            .collect::<Result<Vec<_>, _>>()?
            .into_iter()
            .unzip();
        self.responses = responses;
        self.clean = clean;
        self.case_response = case_response;
        Ok(())
    }

    /// Adds noise to every case and computes its residual, indicators and spectra (one FFT plan
    /// per record length and sample rate). Each case's residual and indicators are taken
    /// against its healthy reference (case 0 outside parameter grids), at its own SNR and seed.
    pub fn analyse(&mut self) -> Result<(), StudyError> {
        let exp = self.exp;
        let case_response = &self.case_response;
        let clean = &self.clean;
        let signal_err = |e: &dyn std::fmt::Display| StudyError::Signal(e.to_string());
        // one analyzer per (record length, sample rate); the experiment's first, as before
        let mut analyzers: Vec<SpectrumAnalyzer> = Vec::new();
        let first_len = clean.first().map(|c| c.len()).unwrap_or(0);
        let mut wanted = vec![(first_len, exp.simulation.sample_rate)];
        for (s, row) in case_response.iter().enumerate() {
            for (c, &ri) in row.iter().enumerate() {
                wanted.push((clean[ri].len(), exp.simulation_of(s, c).sample_rate));
            }
        }
        for (n, fs) in wanted {
            if !analyzers
                .iter()
                .any(|a| a.len() == n && a.fs().to_bits() == fs.to_bits())
            {
                analyzers.push(SpectrumAnalyzer::new(n, fs).map_err(|e| signal_err(&e))?);
            }
        }
        let analyzer_of = |n: usize, fs: f64| {
            analyzers
                .iter()
                .find(|a| a.len() == n && a.fs().to_bits() == fs.to_bits())
                .ok_or_else(|| StudyError::Internal(format!("no FFT plan for {n} samples")))
        };
        // `snr_db: .inf` means no noise (docs/experiments.md): at the largest finite SNR,
        // 10^(SNR/10) overflows, σ = 0 and the noise step adds exactly zero
        let snr_of = |s: usize, c: usize| match exp.simulation_of(s, c).snr_db {
            f64::INFINITY => f64::MAX,
            snr => snr,
        };
        let mut signals = Vec::new();
        for (s, row) in case_response.iter().enumerate() {
            let sweep = &exp.sweeps[s];
            // σ of n₂ once per (healthy reference, SNR); outside grids, once per sweep
            let mut healthy: Vec<(usize, u64, noise::HealthySignal<'_>)> = Vec::new();
            for c in 0..row.len() {
                let (r, snr) = (sweep.cases[c].reference, snr_of(s, c));
                if !healthy
                    .iter()
                    .any(|(hr, hs, _)| *hr == r && *hs == snr.to_bits())
                {
                    let h = noise::HealthySignal::new(&clean[row[r]], snr)
                        .map_err(|e| signal_err(&e))?;
                    healthy.push((r, snr.to_bits(), h));
                }
            }
            let one = |c: usize| -> Result<SignalCase, StudyError> {
                let ri = row[c];
                let x = &clean[ri];
                let (r, snr) = (sweep.cases[c].reference, snr_of(s, c));
                let h = healthy
                    .iter()
                    .find(|(hr, hs, _)| *hr == r && *hs == snr.to_bits())
                    .map(|(_, _, h)| h)
                    .ok_or_else(|| StudyError::Internal("no healthy reference".into()))?;
                let sim = exp.simulation_of(s, c);
                let analyzer = analyzer_of(x.len(), sim.sample_rate)?;
                let (mut original, mut residual) = (Vec::new(), Vec::new());
                let info = noise::noisy_case_into(
                    x,
                    h,
                    snr,
                    sim.seed,
                    noise_case_key(s, c),
                    &mut original,
                    &mut residual,
                )
                .map_err(|e| signal_err(&e))?;
                let mut fft = FftBuffers::default();
                let mut spec = |v: &[f64]| -> Result<Spectrum, StudyError> {
                    let mut amplitude = Vec::new();
                    analyzer
                        .amplitude_into(v, &mut fft, &mut amplitude)
                        .map_err(|e| signal_err(&e))?;
                    Ok(Spectrum {
                        n: analyzer.len(),
                        fs: analyzer.fs(),
                        amplitude,
                    })
                };
                let (lo, hi) = x
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
                Ok(SignalCase {
                    clean_rms: (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt(),
                    clean_half_range: 0.5 * (hi - lo),
                    clean: x.clone(),
                    response: ri,
                    original: None,
                    residual: None,
                    spectrum_original: spec(&original)?,
                    spectrum_residual: spec(&residual)?,
                    noisy: NoisyCase {
                        original,
                        residual,
                        seed: info.seed,
                        stream_case: info.stream_case,
                        stream_healthy: info.stream_healthy,
                        sigma_case: info.sigma_case,
                        sigma_healthy: info.sigma_healthy,
                    },
                })
            };
            let mut cases: Vec<SignalCase> = (0..row.len())
                .into_par_iter()
                .map(one)
                .collect::<Result<_, StudyError>>()?;
            // case_indicators' reference: the RMS of the healthy case's noisy signals (None:
            // undefined); a healthy reference takes its own RMS
            let rms: Vec<(Option<f64>, Option<f64>)> = cases
                .iter()
                .enumerate()
                .map(|(c, sc)| match sweep.cases[c].reference == c {
                    true => (
                        indicators::rms(&sc.noisy.original).ok(),
                        indicators::rms(&sc.noisy.residual).ok(),
                    ),
                    false => (None, None),
                })
                .collect();
            let against = |x: &[f64], rms_h: Option<f64>| {
                rms_h.and_then(|r| indicators::indicators(x, r).ok())
            };
            cases.par_iter_mut().enumerate().for_each(|(c, case)| {
                let r = sweep.cases[c].reference;
                if r == c {
                    case.original = indicators::reference_indicators(&case.noisy.original).ok();
                    case.residual = indicators::reference_indicators(&case.noisy.residual).ok();
                } else {
                    case.original = against(&case.noisy.original, rms[r].0);
                    case.residual = against(&case.noisy.residual, rms[r].1);
                }
            });
            signals.push(cases);
        }
        self.signals = signals;
        self.analyzer = analyzers.into_iter().next();
        Ok(())
    }

    /// The stiffness model (when the experiment needs stiffness).
    pub fn model(&self) -> Result<&StiffnessModel, StudyError> {
        self.model
            .as_ref()
            .ok_or_else(|| StudyError::Internal("stiffness model not built".into()))
    }

    /// The contact analysis at `steps` per revolution.
    pub fn contact(&self, steps: u32) -> Result<&ContactAnalysis, StudyError> {
        self.contacts
            .iter()
            .find(|(s, _)| *s == steps)
            .map(|(_, a)| a)
            .ok_or_else(|| StudyError::Internal(format!("no contact analysis at {steps} steps")))
    }

    /// The Fig. 5 study of `cases`.
    pub fn ratio_study(&self, cases: &Fig5Cases) -> Result<&Fig5Study, StudyError> {
        self.ratio_studies
            .iter()
            .find(|(c, _)| c == cases)
            .map(|(_, s)| s)
            .ok_or_else(|| StudyError::Internal("no contact ratio study of these cases".into()))
    }

    /// The spectrum peak (amplitude, frequency) of a case in the analysis band.
    pub fn spectral_peak(&self, sweep: usize, case: usize, s: SignalKind) -> Option<(f64, f64)> {
        let band = self.exp.analysis.spectrum_band;
        let p = self
            .signals
            .get(sweep)?
            .get(case)?
            .spectrum(s)
            .band_peak(band[0], band[1])?;
        Some((p.amplitude, p.frequency))
    }

    /// The peaks of the shaft-order spectrum in `band` (Hz) under the experiment's prominence
    /// rule (docs/model.md §5.2).
    pub fn band_peaks(
        &self,
        sweep: usize,
        case: usize,
        s: SignalKind,
        band: [f64; 2],
    ) -> Option<Vec<SpectralPeak>> {
        let spec = self.signals.get(sweep)?.get(case)?.spectrum(s);
        Some(spec.harmonic_peaks(
            self.exp.operating_of(sweep, case).shaft_frequency,
            band[0],
            band[1],
            MinProminence::RelativeToBandMax(self.exp.analysis.peak_prominence_ratio),
        ))
    }
}

/// The largest relative fall (%) of K_T below the healthy K_T at the same angle.
pub fn largest_drop(healthy: &StiffnessCase, st: &StiffnessCase) -> f64 {
    healthy
        .curve()
        .samples
        .iter()
        .zip(st.curve().samples.iter())
        .map(|(h, k)| 100.0 * (h - k) / h)
        .fold(0.0, f64::max)
}

/// The distinct crack states of an experiment (bit-exact), in first-seen order.
pub struct DistinctStates {
    /// (sweep, case) of the first case with each distinct state.
    pub first: Vec<(usize, usize)>,
    /// `index[sweep][case]`: the distinct state of that case.
    pub index: Vec<Vec<usize>>,
}

impl DistinctStates {
    /// The distinct crack states (what the mesh stiffness depends on).
    pub fn of(exp: &Experiment) -> Self {
        Self::by(exp, |_, _, case| {
            case.cracks.lengths.iter().map(|q| q.to_bits()).collect()
        })
    }

    /// The distinct simulations: crack state and the case's operating point (the operating
    /// parameters and the simulation's sampling), bit-exact; the noise settings do not count.
    pub fn simulations(exp: &Experiment) -> Self {
        Self::by(exp, |s, c, case| {
            let mut key: Vec<u64> = case.cracks.lengths.iter().map(|q| q.to_bits()).collect();
            if case.params.is_some() {
                let (o, m) = (exp.operating_of(s, c), exp.simulation_of(s, c));
                key.extend(
                    [
                        o.input_torque,
                        o.load_torque,
                        o.shaft_frequency,
                        o.friction_coefficient,
                        o.bearing_stiffness,
                        o.bearing_damping,
                        o.mesh_damping,
                        m.sample_rate,
                        m.phase_offset,
                    ]
                    .map(f64::to_bits),
                );
                key.extend([m.revolutions, m.kept_revolutions].map(u64::from));
            }
            key
        })
    }

    fn by(
        exp: &Experiment,
        key: impl Fn(usize, usize, &crate::experiment::Case) -> Vec<u64>,
    ) -> Self {
        let mut seen: HashMap<Vec<u64>, usize> = HashMap::new();
        let mut first = Vec::new();
        let index = exp
            .sweeps
            .iter()
            .enumerate()
            .map(|(s, sweep)| {
                sweep
                    .cases
                    .iter()
                    .enumerate()
                    .map(|(c, case)| {
                        let n = first.len();
                        *seen.entry(key(s, c, case)).or_insert_with(|| {
                            first.push((s, c));
                            n
                        })
                    })
                    .collect()
            })
            .collect();
        Self { first, index }
    }
}

impl MetricSource for StudyData<'_> {
    fn value(&self, sweep: usize, case: usize, signal: SignalKind, metric: Metric) -> Option<f64> {
        match metric {
            Metric::Indicator(i) => {
                let ind = self.signals.get(sweep)?.get(case)?.indicators(signal)?;
                Some(i.get(ind))
            }
            Metric::SpectralPeak => self.spectral_peak(sweep, case, signal).map(|p| p.0),
            Metric::MinMeshForce => {
                let sc = self.signals.get(sweep)?.get(case)?;
                Some(self.responses[sc.response].mesh_force_min)
            }
            Metric::KtMin => Some(self.stiffness.get(sweep)?.get(case)?.curve().min),
            Metric::KtMean => Some(self.stiffness.get(sweep)?.get(case)?.curve().mean),
            Metric::KtMax => Some(self.stiffness.get(sweep)?.get(case)?.curve().max),
            Metric::KtMaxDrop => {
                let row = self.stiffness.get(sweep)?;
                Some(largest_drop(row.first()?, row.get(case)?))
            }
        }
    }

    fn case_count(&self, sweep: usize) -> usize {
        self.exp.sweeps[sweep].cases.len()
    }

    fn x(&self, sweep: usize, case: usize) -> f64 {
        self.exp.sweeps[sweep].cases[case].x
    }

    fn reference(&self, sweep: usize, case: usize) -> usize {
        self.exp.sweeps[sweep].cases[case].reference
    }

    fn sweep_id(&self, sweep: usize) -> &str {
        &self.exp.sweeps[sweep].id
    }

    fn cracked_teeth(&self, sweep: usize, case: usize) -> usize {
        self.exp.sweeps[sweep].cases[case].cracks.cracked_teeth()
    }

    fn peak_count(
        &self,
        sweep: usize,
        case: usize,
        signal: SignalKind,
        band: [f64; 2],
    ) -> Option<usize> {
        self.band_peaks(sweep, case, signal, band).map(|p| p.len())
    }

    /// The experiment's scalars: from the first contact analysis and Fig. 5 study asked for.
    fn scalar(&self, metric: ScalarMetric) -> Option<f64> {
        let ratio = || self.contacts.first().map(|(_, a)| &a.ratio);
        match metric {
            ScalarMetric::ContactRatio => ratio().map(|r| r.code),
            ScalarMetric::ContactRatioFormula => ratio().map(|r| r.formula),
            ScalarMetric::ContactRatioStudyMaxErrorPercent => self
                .ratio_studies
                .first()
                .map(|(_, s)| crate::units::to_percent(s.max_relative_error())),
        }
    }
}
