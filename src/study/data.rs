//! The analysis stage of one experiment: mesh stiffness, the simulated signals, noise,
//! residuals, indicators and spectra, and the contact analyses. Cases are streamed: each is
//! reduced to a [`CaseSummary`] as soon as it is simulated, and only the cases a figure draws
//! keep their signals ([`Needs::kept`]), so that memory does not grow with the number of cases
//! beyond the summaries. Outputs and claims only read from here.

use super::cache::{CaseCache, CaseKeys};
use super::error::StudyError;
use super::metric::{Metric, MetricSource, Quantity, ScalarMetric, SignalKind};
use super::needs::Needs;
pub use super::states::DistinctStates;
pub use super::summary::{CaseSummary, SignalCase, SignalSummary, case_indicators, noise_case_key};
use crate::contact::{self, ContactAnalysis, Fig5Cases, Fig5Study};
use crate::dynamics;
use crate::experiment::Experiment;
use crate::fe::tooth::{FeToothModel, MeshSettings};
use crate::params::StiffnessMethod;
use crate::signal::indicators::{self, Indicators};
use crate::signal::noise::{self, NoisyCase};
use crate::signal::spectrum::{FftBuffers, MinProminence, Spectrum, SpectrumAnalyzer};
use crate::stiffness::{FittedTeeth, MeshStiffness, PairTableCache, StiffnessModel};
use rayon::prelude::*;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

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

/// With `model.stiffness_method: finite_element`, the FE single-tooth stiffness fits of the
/// healthy gear tooth and of every distinct pinion crack state of the experiment, each solved
/// once (docs/model.md §3.5); `None` with the potential-energy method.
fn fe_fits(
    exp: &Experiment,
    model: &StiffnessModel,
    states: &DistinctStates,
) -> Result<Option<FittedTeeth>, StudyError> {
    if exp.model.stiffness_method != StiffnessMethod::FiniteElement {
        return Ok(None);
    }
    let lengths: Vec<f64> = states
        .first
        .iter()
        .flat_map(|&(sw, c)| exp.sweeps[sw].cases[c].cracks.lengths.iter().copied())
        .collect();
    let fe = FeToothModel::new(
        model,
        &exp.pair,
        &exp.crack_path,
        exp.operating.input_torque,
        MeshSettings::converged(),
    );
    Ok(Some(fe.fitted_teeth(&lengths)?))
}

/// Which distinct crack states a run computes: state `i` belongs to shard `i mod count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// The whole experiment.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn owns(&self, state: usize) -> bool {
        state % self.count == self.index
    }
}

/// CPU time (the working threads' own, summed) of the simulations and of the signal stage: on
/// a shared machine the wall time of a stage counts the time other processes take.
#[derive(Debug, Default)]
pub struct StageCpu {
    dynamics: AtomicU64,
    signals: AtomicU64,
}

/// The calling thread's CPU time (ns).
fn thread_cpu_ns() -> u64 {
    let t = rustix::time::clock_gettime(rustix::time::ClockId::ThreadCPUTime);
    (t.tv_sec as u64).saturating_mul(1_000_000_000) + t.tv_nsec as u64
}

impl StageCpu {
    fn add(counter: &AtomicU64, since: u64) {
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
struct Simulated {
    mesh_force_min: f64,
    mesh_force_max: f64,
    contact_loss: bool,
    clean: Arc<Vec<f64>>,
}

/// The noise reference of a sweep's healthy case (case 0, or in a parameter grid the healthy
/// case of one operating point): its clean signal with σ of n₂, and the RMS of its own noisy
/// signals (the indicators of every case it references are taken against them).
struct SweepRef<'c> {
    healthy: noise::HealthySignal<'c>,
    rms_original: Option<f64>,
    rms_residual: Option<f64>,
}

/// Per-thread working memory of the signal stage.
#[derive(Default)]
struct Buffers {
    original: Vec<f64>,
    residual: Vec<f64>,
    fft: FftBuffers,
    amplitude: Vec<f64>,
}

/// What the analysis of one case produced.
struct CaseOut {
    sweep: usize,
    case: usize,
    summary: CaseSummary,
    kept: Option<SignalCase>,
}

/// All computed data of one experiment.
pub struct StudyData<'a> {
    pub exp: &'a Experiment,
    pub model: Option<StiffnessModel>,
    /// `stiffness[sweep][case]`: kept for experiments without dynamics and for those whose
    /// outputs read K_T ([`Needs::stiffness_cases`]); empty otherwise.
    pub stiffness: Vec<Vec<StiffnessCase>>,
    /// `summaries[sweep][case]`, empty when the experiment needs no dynamics; None for a case
    /// another shard computes.
    pub summaries: Vec<Vec<Option<CaseSummary>>>,
    /// The full signals of the cases a figure draws.
    pub kept: HashMap<(usize, usize), SignalCase>,
    /// Bands of the peak counts in each [`SignalSummary`].
    pub peak_bands: Vec<[f64; 2]>,
    /// Simulations run (distinct crack states simulated, healthy references included).
    pub simulations: usize,
    /// Cases analysed here (not taken from the cache).
    pub computed: usize,
    pub cpu: StageCpu,
    /// Contact analyses by steps per revolution, in the order asked (paper Fig. 4).
    pub contacts: Vec<(u32, ContactAnalysis)>,
    /// Fig. 5 studies, in the order asked.
    pub ratio_studies: Vec<(Fig5Cases, Fig5Study)>,
    /// The indicators under re-drawn noise seeds, drawn when a claim asks.
    pub noise_band: super::noise_band::NoiseBand,
}

impl<'a> StudyData<'a> {
    /// Stiffness of every case (each distinct crack state tabulated once) and the contact
    /// analyses, as far as `needs` asks.
    pub fn new(exp: &'a Experiment, needs: &Needs) -> Result<Self, StudyError> {
        let mut data = Self {
            exp,
            model: None,
            stiffness: Vec::new(),
            summaries: Vec::new(),
            kept: HashMap::new(),
            peak_bands: needs.peak_bands.clone(),
            simulations: 0,
            computed: 0,
            cpu: StageCpu::default(),
            contacts: Vec::new(),
            ratio_studies: Vec::new(),
            noise_band: super::noise_band::NoiseBand::new(exp.sweeps.len()),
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
        // each distinct crack state once (pair tables shared through the cache)
        let states = DistinctStates::of(exp);
        let fits = fe_fits(exp, &model, &states)?;
        // FE-fitted teeth are tabulated here; the streamed path tabulates PEM states per batch
        if needs.stiffness_cases || !needs.dynamics || fits.is_some() {
            let mut cache = PairTableCache::new();
            let points = exp.simulation.stiffness_grid_points;
            let cases: Vec<StiffnessCase> = states
                .first
                .iter()
                .map(|&(sw, c)| {
                    let cracks = &exp.sweeps[sw].cases[c].cracks;
                    let mesh = match &fits {
                        Some(f) => model.mesh_stiffness_fitted(cracks, points, &mut cache, f)?,
                        None => model.mesh_stiffness(cracks, points, &mut cache)?,
                    };
                    Ok(StiffnessCase::new(Arc::new(mesh)))
                })
                .collect::<Result<_, StudyError>>()?;
            data.stiffness = states
                .index
                .iter()
                .map(|row| row.iter().map(|&i| cases[i].clone()).collect())
                .collect();
        }
        data.model = Some(model);
        Ok(data)
    }

    /// Simulates, analyses and reduces every case the shard owns, streaming: the distinct crack
    /// states are simulated [`dynamics::LANES`] at a time in SIMD lanes
    /// ([`dynamics::simulate_batch`]), the batches in parallel, and each case is reduced to its
    /// [`CaseSummary`] as soon as its state is simulated; only the cases of [`Needs::kept`] keep
    /// their signals. The healthy case of every sweep with a case to compute (in a parameter
    /// grid, the healthy case of every operating point) is simulated first (by every shard): its
    /// signal is the noise reference of the residuals. A case found in `cache` is not computed
    /// (unless a figure draws its signals); every computed case is stored there. `tick` is called
    /// after each case.
    pub fn run_cases(
        &mut self,
        needs: &Needs,
        shard: Shard,
        cache: Option<&CaseCache>,
        tick: &(dyn Fn() + Sync),
    ) -> Result<(), StudyError> {
        let exp = self.exp;
        let states = DistinctStates::simulations(exp);
        let users = states.users();
        let mut summaries: Vec<Vec<Option<CaseSummary>>> = exp
            .sweeps
            .iter()
            .map(|sw| vec![None; sw.cases.len()])
            .collect();
        // what the cache holds; the states and sweep references still to compute
        let keys = cache.map(|_| CaseKeys::new(exp, needs));
        let mut todo = vec![false; states.first.len()];
        let mut need_ref = vec![false; exp.sweeps.len()];
        for (state, list) in users.iter().enumerate() {
            if !shard.owns(state) {
                continue;
            }
            for &(s, c) in list {
                let hit = match (cache, &keys) {
                    (Some(cache), Some(k)) if needs.keeps(s, c).is_none() => {
                        cache.get(&k.key(s, c))
                    }
                    _ => None,
                };
                match hit {
                    Some(summary) => {
                        summaries[s][c] = Some(summary);
                        tick();
                    }
                    None => {
                        todo[state] = true;
                        need_ref[s] = true;
                    }
                }
            }
        }
        if !todo.contains(&true) {
            // everything from the cache, or a shard without cases
            self.summaries = summaries;
            return Ok(());
        }
        let missing = |s: usize, c: usize| summaries[s][c].is_none();
        // pair tables of the healthy teeth shared by every batch
        let mut base_cache = PairTableCache::new();
        if self.stiffness.is_empty() {
            let model = self.model()?;
            let points = exp.simulation.stiffness_grid_points;
            let z = exp.pair.pinion.teeth;
            model.mesh_stiffness(
                &crate::params::CrackState::healthy(z),
                points,
                &mut base_cache,
            )?;
        }
        // the healthy references (case 0 of every sweep with a case to compute; in a parameter
        // grid, the healthy case of every operating point), then every reference case
        let reference = |s: usize, c: usize| exp.sweeps[s].cases[c].reference;
        let ref_cases: Vec<(usize, usize)> = (0..exp.sweeps.len())
            .filter(|&s| need_ref[s])
            .flat_map(|s| {
                (0..exp.sweeps[s].cases.len())
                    .filter(move |&c| reference(s, c) == c)
                    .map(move |c| (s, c))
            })
            .collect();
        let mut healthy_states: Vec<usize> =
            ref_cases.iter().map(|&(s, c)| states.index[s][c]).collect();
        healthy_states.sort_unstable();
        healthy_states.dedup();
        let simulated = self.simulate_states(&healthy_states, &states, &base_cache)?;
        // one FFT plan per record length and sample rate (the experiment's first)
        let mut analyzers: Vec<SpectrumAnalyzer> = Vec::new();
        let n = simulated.first().map_or(0, |s| s.clean.len());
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
                analyzers.push(
                    SpectrumAnalyzer::new(n, fs).map_err(|e| StudyError::Signal(e.to_string()))?,
                );
            }
        }
        let cx = CaseCx {
            exp,
            needs,
            analyzers: &analyzers,
            peak_bands: &self.peak_bands,
            cpu: &self.cpu,
        };
        let mut refs: HashMap<(usize, usize), SweepRef<'_>> = HashMap::new();
        let mut outs = Vec::new();
        let mut bufs = Buffers::default();
        for &(s, c) in &ref_cases {
            let state = states.index[s][c];
            let k = healthy_states
                .binary_search(&state)
                .map_err(|_| StudyError::Internal("healthy reference not simulated".into()))?;
            let healthy = noise::HealthySignal::new(&simulated[k].clean, cx.snr(s, c))
                .map_err(|e| StudyError::Signal(e.to_string()))?;
            let (out, rms) = cx.case(s, c, &simulated[k], &healthy, None, &mut bufs)?;
            refs.insert(
                (s, c),
                SweepRef {
                    healthy,
                    rms_original: rms[0],
                    rms_residual: rms[1],
                },
            );
            if shard.owns(state) && missing(s, c) {
                tick();
                outs.push(out);
            }
        }
        let ref_of = |s: usize, c: usize| {
            refs.get(&(s, reference(s, c)))
                .ok_or_else(|| StudyError::Internal(format!("no reference for case {c}")))
        };
        // the other cases of the healthy states
        for (k, &state) in healthy_states.iter().enumerate() {
            if !shard.owns(state) {
                continue;
            }
            let more: Vec<CaseOut> = users[state]
                .par_iter()
                .filter(|&&(s, c)| reference(s, c) != c && missing(s, c))
                .map_init(Buffers::default, |b, &(s, c)| {
                    let r = ref_of(s, c)?;
                    let out = cx.case(s, c, &simulated[k], &r.healthy, Some(r), b)?.0;
                    tick();
                    Ok(out)
                })
                .collect::<Result<_, StudyError>>()?;
            outs.extend(more);
        }
        // every other state, streamed in batches
        let rest: Vec<usize> = (0..states.first.len())
            .filter(|&i| todo[i] && shard.owns(i) && healthy_states.binary_search(&i).is_err())
            .collect();
        let batches: Vec<Vec<CaseOut>> = rest
            .par_chunks(dynamics::LANES)
            .map_init(
                Buffers::default,
                |b, chunk| -> Result<Vec<CaseOut>, StudyError> {
                    let sims = self.simulate_states(chunk, &states, &base_cache)?;
                    let mut out = Vec::new();
                    for (&state, sim) in chunk.iter().zip(&sims) {
                        for &(s, c) in users[state].iter().filter(|&&(s, c)| missing(s, c)) {
                            let r = ref_of(s, c)?;
                            out.push(cx.case(s, c, sim, &r.healthy, Some(r), b)?.0);
                            tick();
                        }
                    }
                    Ok(out)
                },
            )
            .collect::<Result<_, _>>()?;
        self.simulations += healthy_states.len() + rest.len();
        for o in outs.into_iter().chain(batches.into_iter().flatten()) {
            if let (Some(cache), Some(k)) = (cache, &keys) {
                cache.put(&k.key(o.sweep, o.case), &o.summary);
            }
            summaries[o.sweep][o.case] = Some(o.summary);
            self.computed += 1;
            if let Some(k) = o.kept {
                self.kept.insert((o.sweep, o.case), k);
            }
        }
        self.summaries = summaries;
        Ok(())
    }

    /// Simulates the given distinct states (one batch of SIMD lanes per [`dynamics::LANES`]
    /// states), their stiffness from the kept cases or tabulated here and dropped after.
    fn simulate_states(
        &self,
        chunk: &[usize],
        states: &DistinctStates,
        base_cache: &PairTableCache,
    ) -> Result<Vec<Simulated>, StudyError> {
        let exp = self.exp;
        if chunk.len() > dynamics::LANES {
            return chunk
                .par_chunks(dynamics::LANES)
                .map(|c| self.simulate_states(c, states, base_cache))
                .collect::<Result<Vec<_>, _>>()
                .map(|v| v.into_iter().flatten().collect());
        }
        let start = thread_cpu_ns();
        let meshes: Vec<Arc<MeshStiffness>> = if self.stiffness.is_empty() {
            let model = self.model()?;
            let mut cache = base_cache.clone();
            chunk
                .iter()
                .map(|&i| {
                    let (s, c) = states.first[i];
                    let cracks = &exp.sweeps[s].cases[c].cracks;
                    Ok(Arc::new(model.mesh_stiffness(
                        cracks,
                        exp.simulation.stiffness_grid_points,
                        &mut cache,
                    )?))
                })
                .collect::<Result<_, StudyError>>()?
        } else {
            chunk
                .iter()
                .map(|&i| {
                    let (s, c) = states.first[i];
                    self.stiffness[s][c].mesh.clone()
                })
                .collect()
        };
        let cases: Vec<dynamics::Case<'_>> = meshes
            .iter()
            .zip(chunk)
            .map(|(m, &i)| {
                let (s, c) = states.first[i];
                dynamics::Case {
                    pair: &exp.pair,
                    op: exp.operating_of(s, c),
                    sim: exp.simulation_of(s, c),
                    opts: &exp.model,
                    stiffness: m,
                }
            })
            .collect();
        let out = dynamics::simulate_batch(&cases);
        let sims = out
            .into_iter()
            .zip(chunk)
            .map(|(r, &i)| {
                let (s, c) = states.first[i];
                let r = r.map_err(|e| StudyError::Dynamics {
                    case: exp.sweeps[s].cases[c].label.clone(),
                    source: e,
                })?;
                Ok(Simulated {
                    mesh_force_min: r.mesh_force_min,
                    mesh_force_max: r.mesh_force_max,
                    contact_loss: r.contact_loss,
                    clean: Arc::new(noise::remove_mean(&r.y1)),
                })
            })
            .collect();
        StageCpu::add(&self.cpu.dynamics, start);
        sims
    }

    /// The stiffness model (when the experiment needs stiffness).
    pub fn model(&self) -> Result<&StiffnessModel, StudyError> {
        self.model
            .as_ref()
            .ok_or_else(|| StudyError::Internal("stiffness model not built".into()))
    }

    /// The summary of a case (None when it was not computed).
    pub fn summary(&self, sweep: usize, case: usize) -> Option<&CaseSummary> {
        self.summaries.get(sweep)?.get(case)?.as_ref()
    }

    /// The full signals of a case an output declared in its needs ([`Needs::keep_case`]).
    pub fn kept(&self, sweep: usize, case: usize) -> Result<&SignalCase, StudyError> {
        self.kept.get(&(sweep, case)).ok_or_else(|| {
            StudyError::Internal(format!(
                "the signals of case {case} of sweep {sweep} were not kept"
            ))
        })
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
        self.summary(sweep, case)?.signal(s).band_peak
    }
}

/// The inputs of the per-case signal stage.
struct CaseCx<'x> {
    exp: &'x Experiment,
    needs: &'x Needs,
    /// One FFT plan per record length and sample rate.
    analyzers: &'x [SpectrumAnalyzer],
    peak_bands: &'x [[f64; 2]],
    cpu: &'x StageCpu,
}

impl CaseCx<'_> {
    /// The SNR of the noise step: `snr_db: .inf` means no noise (docs/experiments.md): at the
    /// largest finite SNR, 10^(SNR/10) overflows, σ = 0 and the noise step adds exactly zero.
    fn snr(&self, s: usize, c: usize) -> f64 {
        match self.exp.simulation_of(s, c).snr_db {
            f64::INFINITY => f64::MAX,
            snr => snr,
        }
    }

    /// Noise, residual, indicators and (where asked) spectra of case `c` of sweep `s`, reduced
    /// to its summary (docs/model.md §4.8, §5). `against` is None for the sweep's reference
    /// case 0, whose indicators use its own RMS; the RMS of its noisy original and residual is
    /// returned.
    fn case(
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
        let signal_err = |e: &dyn std::fmt::Display| StudyError::Signal(e.to_string());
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
        .map_err(|e| signal_err(&e))?;
        let (ind_o, ind_r, rms) = match against {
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
        };
        let keep = self.needs.keeps(s, c);
        let with_spectra = self.needs.spectra || keep == Some(true);
        let band = exp.analysis.spectrum_band;
        let shaft = exp.operating_of(s, c).shaft_frequency;
        let prominence = MinProminence::RelativeToBandMax(exp.analysis.peak_prominence_ratio);
        let mut spectrum = |v: &[f64],
                            ind: Option<Indicators>|
         -> Result<(SignalSummary, Option<Spectrum>), StudyError> {
            let mut summary = SignalSummary {
                indicators: ind,
                band_peak: None,
                peak_counts: Vec::new(),
            };
            if !with_spectra {
                return Ok((summary, None));
            }
            analyzer
                .amplitude_into(v, &mut b.fft, &mut b.amplitude)
                .map_err(|e| signal_err(&e))?;
            let spec = Spectrum {
                n: analyzer.len(),
                fs: analyzer.fs(),
                amplitude: std::mem::take(&mut b.amplitude),
            };
            summary.band_peak = spec
                .band_peak(band[0], band[1])
                .map(|p| (p.amplitude, p.frequency));
            summary.peak_counts = self
                .peak_bands
                .iter()
                .map(|pb| spec.harmonic_peaks(shaft, pb[0], pb[1], prominence).len())
                .collect();
            if keep == Some(true) {
                Ok((summary, Some(spec)))
            } else {
                b.amplitude = spec.amplitude;
                Ok((summary, None))
            }
        };
        let (original, spectrum_original) = spectrum(&b.original, ind_o)?;
        let (residual, spectrum_residual) = spectrum(&b.residual, ind_r)?;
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
        Ok((
            CaseOut {
                sweep: s,
                case: c,
                summary,
                kept,
            },
            rms,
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

impl MetricSource for StudyData<'_> {
    fn value(&self, sweep: usize, case: usize, signal: SignalKind, metric: Metric) -> Option<f64> {
        match metric {
            Metric::Indicator(i) => {
                let ind = self
                    .summary(sweep, case)?
                    .signal(signal)
                    .indicators
                    .as_ref()?;
                Some(i.get(ind))
            }
            Metric::SpectralPeak => self.spectral_peak(sweep, case, signal).map(|p| p.0),
            Metric::MinMeshForce => Some(self.summary(sweep, case)?.mesh_force_min),
            Metric::KtMin => Some(self.stiffness.get(sweep)?.get(case)?.curve().min),
            Metric::KtMean => Some(self.stiffness.get(sweep)?.get(case)?.curve().mean),
            Metric::KtMax => Some(self.stiffness.get(sweep)?.get(case)?.curve().max),
            Metric::KtMaxDrop => {
                let row = self.stiffness.get(sweep)?;
                let healthy = row.get(self.reference(sweep, case))?;
                Some(largest_drop(healthy, row.get(case)?))
            }
        }
    }

    fn noise_values(
        &self,
        sw: usize,
        c: usize,
        s: SignalKind,
        m: Metric,
        q: Quantity,
    ) -> Option<Vec<f64>> {
        let kept = |case: usize| self.kept(sw, case).ok();
        self.noise_band.values(self.exp, &kept, sw, c, s, m, q)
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
        let k = self.peak_bands.iter().position(|b| *b == band)?;
        self.summary(sweep, case)?
            .signal(signal)
            .peak_counts
            .get(k)
            .copied()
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
