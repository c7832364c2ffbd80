//! The analysis stage of one experiment: mesh stiffness, the simulated signals, noise,
//! residuals, indicators and spectra, and the contact analyses. Cases are streamed: each is
//! reduced to a [`CaseSummary`] as soon as it is simulated, and only the cases a figure draws
//! keep their signals ([`Needs::kept`]), so that memory does not grow with the number of cases
//! beyond the summaries. Outputs and claims only read from here.

use super::cache::{CaseCache, CaseKeys};
use super::error::StudyError;
use super::metric::{Metric, MetricSource, Quantity, ScalarMetric, SignalKind};
use super::needs::Needs;
use super::pairs::Pairs;
pub use super::signals::StageCpu;
use super::signals::{Buffers, CaseCx, CaseOut, Simulated, SweepRef, analyzers, thread_cpu_ns};
pub use super::states::DistinctStates;
pub use super::summary::{CaseSummary, SignalCase, case_indicators, noise_case_key};
use crate::contact::{self, ContactAnalysis, Fig5Cases, Fig5Study};
use crate::dynamics;
use crate::experiment::Experiment;
use crate::fe::tooth::{FeToothModel, MeshSettings};
use crate::params::{ModelOptions, PairParams, StiffnessMethod};
use crate::signal::noise;
use crate::stiffness::{FittedTeeth, MeshStiffness, PairTableCache, StiffnessModel};
use rayon::prelude::*;
use std::collections::HashMap;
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
            let samples = self.mesh.totals(KT_SAMPLES);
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
    pairs: &Pairs,
    k: usize,
    model: &StiffnessModel,
    states: &DistinctStates,
) -> Result<Option<FittedTeeth>, StudyError> {
    if pairs.model(exp, k).stiffness_method != StiffnessMethod::FiniteElement {
        return Ok(None);
    }
    let lengths: Vec<f64> = states
        .first
        .iter()
        .filter(|&&(sw, _)| pairs.of_sweep[sw] == k)
        .flat_map(|&(sw, c)| exp.sweeps[sw].cases[c].cracks.lengths.iter().copied())
        .collect();
    let fe = FeToothModel::new(
        model,
        pairs.pair(exp, k),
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

/// All computed data of one experiment.
pub struct StudyData<'a> {
    pub exp: &'a Experiment,
    /// The pair and model of each sweep (a sweep's own `gear_pair`, `model`).
    pub pairs: Pairs,
    /// The stiffness model of each configuration of [`Self::pairs`] (empty when the experiment
    /// needs no stiffness).
    pub models: Vec<StiffnessModel>,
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
    /// Contact analyses by configuration and steps per revolution, in the order asked (paper
    /// Fig. 4).
    pub contacts: Vec<(usize, u32, ContactAnalysis)>,
    /// Fig. 5 studies by configuration, in the order asked.
    pub ratio_studies: Vec<(usize, Fig5Cases, Fig5Study)>,
    /// The indicators under re-drawn noise seeds, drawn when a claim asks.
    pub noise_band: super::noise_band::NoiseBand,
}

impl<'a> StudyData<'a> {
    /// Stiffness of every case (each distinct crack state tabulated once) and the contact
    /// analyses, as far as `needs` asks.
    pub fn new(exp: &'a Experiment, needs: &Needs) -> Result<Self, StudyError> {
        let mut data = Self {
            exp,
            pairs: Pairs::of(exp),
            models: Vec::new(),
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
        data.contact_analyses(needs)?;
        if !needs.stiffness {
            return Ok(data);
        }
        data.models = (0..data.pairs.len())
            .map(|k| {
                let (pair, model) = (data.pairs.pair(exp, k), data.pairs.model(exp, k));
                StiffnessModel::new(pair, &exp.crack_path, model)
            })
            .collect::<Result<_, _>>()?;
        // each distinct crack state once (pair tables shared through the cache)
        let states = DistinctStates::of(exp);
        let fits = (0..data.pairs.len())
            .map(|k| fe_fits(exp, &data.pairs, k, &data.models[k], &states))
            .collect::<Result<Vec<_>, _>>()?;
        // FE-fitted teeth are tabulated here; the streamed path tabulates PEM states per batch
        if needs.stiffness_cases || !needs.dynamics || fits.iter().any(Option::is_some) {
            let mut caches = vec![PairTableCache::new(); data.pairs.len()];
            let points = exp.simulation.stiffness_grid_points;
            let cases: Vec<StiffnessCase> = states
                .first
                .iter()
                .map(|&(sw, c)| {
                    let k = data.pairs.of_sweep[sw];
                    let (model, cache) = (&data.models[k], &mut caches[k]);
                    let cracks = &exp.sweeps[sw].cases[c].cracks;
                    let mesh = match &fits[k] {
                        Some(f) => model.mesh_stiffness_fitted(cracks, points, cache, f)?,
                        None => model.mesh_stiffness(cracks, points, cache)?,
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
        Ok(data)
    }

    /// The contact analyses and Fig. 5 studies the outputs and claims ask for, each of its
    /// configuration's pair, each once.
    fn contact_analyses(&mut self, needs: &Needs) -> Result<(), StudyError> {
        let exp = self.exp;
        let err = |e: contact::ContactError| StudyError::Contact(e.to_string());
        for &(_, sweep, steps) in &needs.contacts {
            let k = self.pairs.at(sweep);
            if self.contacts.iter().all(|(q, s, _)| (*q, *s) != (k, steps)) {
                let pair = self.pairs.pair(exp, k);
                let a = contact::analyse_contacts(pair, steps as usize).map_err(err)?;
                self.contacts.push((k, steps, a));
            }
        }
        for (sweep, cases) in &needs.ratio_studies {
            let k = self.pairs.at(*sweep);
            if self
                .ratio_studies
                .iter()
                .all(|(q, c, _)| *q != k || c != cases)
            {
                let study = contact::fig5_study(self.pairs.pair(exp, k), cases).map_err(err)?;
                self.ratio_studies.push((k, cases.clone(), study));
            }
        }
        Ok(())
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
        // what the cache holds; the states and sweep references still to compute
        let keys = cache.map(|_| CaseKeys::new(exp, needs));
        let todo = Todo::of(exp, needs, shard, &users, cache.zip(keys.as_ref()), tick);
        let Todo {
            mut summaries,
            states: todo,
            need_ref,
        } = todo;
        if !todo.contains(&true) {
            // everything from the cache, or a shard without cases
            self.summaries = summaries;
            return Ok(());
        }
        let missing = |s: usize, c: usize| summaries[s][c].is_none();
        let base_caches = self.base_caches()?;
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
        let simulated = self.simulate_states(&healthy_states, &states, &base_caches)?;
        let n = simulated.first().map_or(0, |s| s.clean.len());
        let analyzers = analyzers(exp, n)?;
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
            let (out, r) = cx.reference_case(s, c, &simulated[k], &mut bufs)?;
            refs.insert((s, c), r);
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
                    let sims = self.simulate_states(chunk, &states, &base_caches)?;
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
        let computed = outs.into_iter().chain(batches.into_iter().flatten());
        self.store(computed, &mut summaries, cache.zip(keys.as_ref()));
        self.summaries = summaries;
        Ok(())
    }

    /// Keeps the computed cases' summaries (and the cache's copies) and kept signals.
    fn store(
        &mut self,
        computed: impl Iterator<Item = CaseOut>,
        summaries: &mut [Vec<Option<CaseSummary>>],
        cache: Option<(&CaseCache, &CaseKeys)>,
    ) {
        for o in computed {
            if let Some((cache, k)) = cache {
                cache.put(&k.key(o.sweep, o.case), &o.summary);
            }
            summaries[o.sweep][o.case] = Some(o.summary);
            self.computed += 1;
            if let Some(k) = o.kept {
                self.kept.insert((o.sweep, o.case), k);
            }
        }
    }

    /// Pair tables of the healthy teeth of every configuration a sweep uses, shared by every
    /// batch (empty caches when the kept stiffness cases serve the simulations).
    fn base_caches(&self) -> Result<Vec<PairTableCache>, StudyError> {
        let mut caches = vec![PairTableCache::new(); self.pairs.len()];
        if !self.stiffness.is_empty() {
            return Ok(caches);
        }
        let points = self.exp.simulation.stiffness_grid_points;
        for (k, cache) in caches.iter_mut().enumerate() {
            if !self.pairs.of_sweep.contains(&k) {
                continue;
            }
            let z = self.pairs.pair(self.exp, k).pinion.teeth;
            let healthy = crate::params::CrackState::healthy(z);
            self.model_of(k)?.mesh_stiffness(&healthy, points, cache)?;
        }
        Ok(caches)
    }

    /// Simulates the given distinct states (one batch of SIMD lanes per [`dynamics::LANES`]
    /// states), their stiffness from the kept cases or tabulated here and dropped after; each
    /// state with its sweep's pair and model.
    fn simulate_states(
        &self,
        chunk: &[usize],
        states: &DistinctStates,
        base_caches: &[PairTableCache],
    ) -> Result<Vec<Simulated>, StudyError> {
        let exp = self.exp;
        if chunk.len() > dynamics::LANES {
            return chunk
                .par_chunks(dynamics::LANES)
                .map(|c| self.simulate_states(c, states, base_caches))
                .collect::<Result<Vec<_>, _>>()
                .map(|v| v.into_iter().flatten().collect());
        }
        let start = thread_cpu_ns();
        let meshes: Vec<Arc<MeshStiffness>> = if self.stiffness.is_empty() {
            let mut caches: Vec<Option<PairTableCache>> = vec![None; base_caches.len()];
            chunk
                .iter()
                .map(|&i| {
                    let (s, c) = states.first[i];
                    let k = self.pairs.of_sweep[s];
                    let cache = caches[k].get_or_insert_with(|| base_caches[k].clone());
                    let cracks = &exp.sweeps[s].cases[c].cracks;
                    Ok(Arc::new(self.model_of(k)?.mesh_stiffness(
                        cracks,
                        exp.simulation.stiffness_grid_points,
                        cache,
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
                    pair: exp.pair_of(s),
                    op: exp.operating_of(s, c),
                    sim: exp.simulation_of(s, c),
                    opts: exp.model_of(s),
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

    /// The stiffness model of the experiment's own pair and model (when the experiment needs
    /// stiffness).
    pub fn model(&self) -> Result<&StiffnessModel, StudyError> {
        self.model_of(0)
    }

    /// The stiffness model of configuration `k` of [`Self::pairs`].
    pub fn model_of(&self, k: usize) -> Result<&StiffnessModel, StudyError> {
        self.models
            .get(k)
            .ok_or_else(|| StudyError::Internal("stiffness model not built".into()))
    }

    /// The stiffness model an output reads: its `sweep`'s, else the experiment's.
    pub fn model_at(&self, sweep: Option<usize>) -> Result<&StiffnessModel, StudyError> {
        self.model_of(self.pairs.at(sweep))
    }

    /// The gear pair an output reads: its `sweep`'s, else the experiment's.
    pub fn pair_at(&self, sweep: Option<usize>) -> &'a PairParams {
        sweep.map_or(&self.exp.pair, |s| self.exp.pair_of(s))
    }

    /// The modelling choices an output reads: its `sweep`'s, else the experiment's.
    pub fn opts_at(&self, sweep: Option<usize>) -> &'a ModelOptions {
        sweep.map_or(&self.exp.model, |s| self.exp.model_of(s))
    }

    /// `, <sweep label>: Zp/Zg` (the tooth counts unless the label has them) for an output of a
    /// sweep's pair, empty for the experiment's.
    pub fn pair_label(&self, sweep: Option<usize>) -> String {
        match sweep {
            Some(s) => {
                let p = self.exp.pair_of(s);
                let (label, teeth) = (
                    &self.exp.sweeps[s].label,
                    format!("{}/{}", p.pinion.teeth, p.gear.teeth),
                );
                if label.contains(&teeth) {
                    format!(", {label}")
                } else {
                    format!(", {label}: {teeth}")
                }
            }
            None => String::new(),
        }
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

    /// The contact analysis at `steps` per revolution of the pair of `sweep` (None: the
    /// experiment's).
    pub fn contact(
        &self,
        sweep: Option<usize>,
        steps: u32,
    ) -> Result<&ContactAnalysis, StudyError> {
        let k = self.pairs.at(sweep);
        self.contacts
            .iter()
            .find(|(q, s, _)| (*q, *s) == (k, steps))
            .map(|(_, _, a)| a)
            .ok_or_else(|| StudyError::Internal(format!("no contact analysis at {steps} steps")))
    }

    /// The Fig. 5 study of `cases` of the pair of `sweep` (None: the experiment's).
    pub fn ratio_study(
        &self,
        sweep: Option<usize>,
        cases: &Fig5Cases,
    ) -> Result<&Fig5Study, StudyError> {
        let k = self.pairs.at(sweep);
        self.ratio_studies
            .iter()
            .find(|(q, c, _)| *q == k && c == cases)
            .map(|(_, _, s)| s)
            .ok_or_else(|| StudyError::Internal("no contact ratio study of these cases".into()))
    }

    /// The spectrum peak (amplitude, frequency) of a case in the analysis band.
    pub fn spectral_peak(&self, sweep: usize, case: usize, s: SignalKind) -> Option<(f64, f64)> {
        self.summary(sweep, case)?.signal(s).band_peak
    }
}

/// What a shard still computes: the summaries found in the cache, the distinct states with a
/// case to compute and the sweeps whose reference that needs.
struct Todo {
    summaries: Vec<Vec<Option<CaseSummary>>>,
    states: Vec<bool>,
    need_ref: Vec<bool>,
}

impl Todo {
    fn of(
        exp: &Experiment,
        needs: &Needs,
        shard: Shard,
        users: &[Vec<(usize, usize)>],
        cache: Option<(&CaseCache, &CaseKeys)>,
        tick: &(dyn Fn() + Sync),
    ) -> Self {
        let mut t = Todo {
            summaries: exp
                .sweeps
                .iter()
                .map(|sw| vec![None; sw.cases.len()])
                .collect(),
            states: vec![false; users.len()],
            need_ref: vec![false; exp.sweeps.len()],
        };
        for (state, list) in users.iter().enumerate() {
            if !shard.owns(state) {
                continue;
            }
            for &(s, c) in list {
                let hit = match cache {
                    Some((cache, k)) if needs.keeps(s, c).is_none() => cache.get(&k.key(s, c)),
                    _ => None,
                };
                match hit {
                    Some(summary) => {
                        t.summaries[s][c] = Some(summary);
                        tick();
                    }
                    None => {
                        t.states[state] = true;
                        t.need_ref[s] = true;
                    }
                }
            }
        }
        t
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
        let ratio = || self.contacts.first().map(|(_, _, a)| &a.ratio);
        match metric {
            ScalarMetric::ContactRatio => ratio().map(|r| r.code),
            ScalarMetric::ContactRatioFormula => ratio().map(|r| r.formula),
            ScalarMetric::ContactRatioStudyMaxErrorPercent => self
                .ratio_studies
                .first()
                .map(|(_, _, s)| crate::units::to_percent(s.max_relative_error())),
        }
    }
}
