//! Runs one experiment: a preflight of what it asks for ([`plan`], [`preflight`]), the analysis
//! stage (the physics chain for every case and every analysis the outputs and claims need,
//! [`data`]), then the figures, tables and claims as plain results, built from the analysed data
//! only. Measurement (physics), analysis (here) and reporting (`report`) stay apart.

mod assumptions;
mod cache;
mod claims;
mod data;
mod error;
pub mod methods;
mod metric;
mod needs;
mod noise_band;
mod outputs;
mod pairs;
mod plan;
mod preflight;
mod shard;
mod signals;
mod states;
mod summary;

pub use cache::{CacheError, CacheStats, CaseCache};
pub use data::Shard;
pub use error::StudyError;
pub use noise_band::SEEDS as NOISE_BAND_SEEDS;
pub use shard::{ShardPart, fingerprint};

use crate::experiment::{self, Experiment, InputError};
use crate::format;
use crate::results::{ExperimentResult, Flag, FlagLevel, ParameterRow};
use data::StudyData;
use plan::Plan;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Wall time of each stage of a run.
#[derive(Debug, Clone, Copy, Default)]
pub struct Timings {
    pub stiffness: Duration,
    pub dynamics: Duration,
    /// Noise, residuals, indicators and spectra of every case.
    pub signals: Duration,
    pub outputs: Duration,
    pub claims: Duration,
    /// Cases analysed (not taken from the cache) and simulations run.
    pub cases_computed: usize,
    pub simulations: usize,
}

impl std::ops::AddAssign for Timings {
    fn add_assign(&mut self, o: Self) {
        self.stiffness += o.stiffness;
        self.dynamics += o.dynamics;
        self.signals += o.signals;
        self.outputs += o.outputs;
        self.claims += o.claims;
        self.cases_computed += o.cases_computed;
        self.simulations += o.simulations;
    }
}

/// Loads and validates experiment files, with the preflight of the physical models (the
/// `check` command refuses what this refuses); ids must be unique.
pub fn load_all(paths: &[PathBuf]) -> Result<Vec<Experiment>, InputError> {
    use rayon::prelude::*;
    let exps = experiment::load_all(paths)?;
    // the preflights side by side; the first refusal in file order is the one reported
    let checked: Vec<Result<(), InputError>> =
        exps.par_iter().map(|e| Plan::new(e).map(|_| ())).collect();
    checked.into_iter().collect::<Result<(), _>>()?;
    Ok(exps)
}

/// The JSON Schema of an experiment file (`gearcrack schema`, docs/experiment.schema.json).
pub fn schema() -> serde_json::Value {
    experiment::schema(outputs::NAMES, claims::NAMES)
}

/// What `check` does for one file's bytes, as if read from `path`: load, validate and preflight
/// (the entry of the fuzz target, fuzz/fuzz_targets/load.rs).
pub fn check_bytes(path: &Path, bytes: &[u8]) -> Result<Experiment, InputError> {
    let exp = experiment::load_bytes(path, bytes)?;
    Plan::new(&exp)?;
    Ok(exp)
}

/// Number of claims of the experiment's scorecard (a `values` item gives one per value).
pub fn claim_count(exp: &Experiment) -> usize {
    claims::parse_all(exp).map(|c| c.len()).unwrap_or(0)
}

/// As [`load_all`], with the validity warnings of each experiment (`gearcrack check` prints
/// them; they never refuse).
pub fn check_all(paths: &[PathBuf]) -> Result<Vec<(Experiment, Vec<String>)>, InputError> {
    let exps = experiment::load_all(paths)?;
    exps.into_iter()
        .map(|e| {
            let plan = Plan::new(&e)?;
            Ok((e, plan.warnings))
        })
        .collect()
}

/// Number of cases whose signals a shard of an experiment analyses (those of the simulations
/// it owns: one per distinct crack state and operating point), for progress bars.
pub fn case_count(exp: &Experiment, shard: Shard) -> usize {
    match Plan::needs(exp) {
        Ok(needs) if needs.dynamics => {
            let states = data::DistinctStates::simulations(exp);
            states
                .users()
                .iter()
                .enumerate()
                .filter(|(i, _)| shard.owns(*i))
                .map(|(_, u)| u.len())
                .sum()
        }
        _ => 0,
    }
}

/// How an experiment's cases are computed.
#[derive(Clone, Copy)]
pub struct Compute<'a> {
    /// The share of the cases to compute ([`Shard::ALL`] for a whole run).
    pub shard: Shard,
    pub cache: Option<&'a CaseCache>,
    /// Called once per case (computed or taken from the cache).
    pub tick: &'a (dyn Fn() + Sync),
}

/// Computes an experiment; `tick` is called once per analysed case.
pub fn run(
    exp: &Experiment,
    tick: &(dyn Fn() + Sync),
) -> Result<(ExperimentResult, Timings), StudyError> {
    run_with(
        exp,
        Compute {
            shard: Shard::ALL,
            cache: None,
            tick,
        },
    )
}

/// Computes an experiment, its cases through the cache when one is given.
pub fn run_with(exp: &Experiment, cx: Compute) -> Result<(ExperimentResult, Timings), StudyError> {
    if cx.shard != Shard::ALL {
        return Err(StudyError::Internal("a sharded run writes parts".into()));
    }
    let plan = Plan::new(exp)?;
    let (data, t) = analyse(exp, &plan, cx)?;
    finish(&plan, &data, t)
}

/// Computes one shard's part of an experiment: the cases of the crack states it owns.
pub fn run_shard(exp: &Experiment, cx: Compute) -> Result<(ShardPart, Timings), StudyError> {
    let plan = Plan::new(exp)?;
    let (data, t) = analyse(exp, &plan, cx)?;
    Ok((ShardPart::of(exp, &data, cx.shard), t))
}

/// Builds an experiment's results from the parts of all its shards (the same numbers as an
/// unsharded run).
pub fn merge(
    exp: &Experiment,
    parts: &[ShardPart],
) -> Result<(ExperimentResult, Timings), StudyError> {
    let plan = Plan::new(exp)?;
    let start = Instant::now();
    let mut data = StudyData::new(exp, &plan.needs)?;
    let mut t = Timings {
        stiffness: start.elapsed(),
        ..Timings::default()
    };
    if plan.needs.dynamics {
        let start = Instant::now();
        shard::fill(&mut data, parts)?;
        t.signals = start.elapsed();
    }
    finish(&plan, &data, t)
}

/// The analysis stage: stiffness and contact analyses, then every case of the shard.
fn analyse<'a>(
    exp: &'a Experiment,
    plan: &Plan,
    cx: Compute,
) -> Result<(StudyData<'a>, Timings), StudyError> {
    let mut t = Timings::default();
    let start = Instant::now();
    let mut data = StudyData::new(exp, &plan.needs)?;
    t.stiffness = start.elapsed();
    if plan.needs.dynamics {
        data.run_cases(&plan.needs, cx.shard, cx.cache, cx.tick)?;
        t.dynamics = data.cpu.dynamics();
        t.signals = data.cpu.signals();
        t.cases_computed = data.computed;
        t.simulations = data.simulations;
    }
    Ok((data, t))
}

/// The outputs and claims of analysed data, as the experiment's results.
fn finish(
    plan: &Plan,
    data: &StudyData,
    mut t: Timings,
) -> Result<(ExperimentResult, Timings), StudyError> {
    let exp = data.exp;
    // the outputs' own analysis steps (independent: in parallel, the first error in output
    // order reported), then the builds, which only read
    let start = Instant::now();
    let analysed = plan
        .outputs
        .par_iter()
        .map(|o| o.analyse(data))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    t.signals += start.elapsed();
    let start = Instant::now();
    let mut figures = Vec::new();
    let mut tables = Vec::new();
    for (o, a) in plan.outputs.iter().zip(analysed) {
        let b = o.build(data, a)?;
        figures.extend(b.figures);
        tables.extend(b.tables);
    }
    t.outputs = start.elapsed();
    let start = Instant::now();
    let claims = plan
        .claims
        .iter()
        .map(|c| claims::evaluate(c, data))
        .collect();
    t.claims = start.elapsed();
    let result = ExperimentResult {
        id: exp.id.clone(),
        title: exp.title.clone(),
        description: exp.description.clone(),
        source: exp
            .source
            .file_name()
            .map(|n| format!("experiments/{}", n.to_string_lossy()))
            .unwrap_or_default(),
        parameters: exp
            .parameters
            .iter()
            .map(|p| ParameterRow {
                field: p.field.clone(),
                value: p.value.clone(),
                origin: p.origin.clone(),
            })
            .collect(),
        assumptions: assumptions::assumptions(exp),
        flags: flags(data, &plan.warnings),
        figures,
        tables,
        claims,
    };
    Ok((result, t))
}

/// Validity remarks: the pair's model ranges (docs/model.md §8), beam-model limits of crack
/// states (docs/model.md P12), contact loss (P13), noise.
fn flags(d: &StudyData, pair_warnings: &[String]) -> Vec<Flag> {
    let exp = d.exp;
    let mut out: Vec<Flag> = pair_warnings
        .iter()
        .map(|w| Flag {
            level: FlagLevel::Warning,
            message: format!("Model range (docs/model.md §8): {w}."),
        })
        .collect();
    for k in 0..d.models.len() {
        out.extend(crack_flags(d, k));
    }
    for (s, row) in d.summaries.iter().enumerate() {
        let lost: Vec<String> = row
            .iter()
            .enumerate()
            .filter_map(|(c, sc)| sc.as_ref().map(|sc| (c, sc)))
            .filter(|(_, sc)| sc.contact_loss)
            .map(|(c, sc)| {
                format!(
                    "{} (min F_m = {} N)",
                    exp.sweeps[s].cases[c].label,
                    format::num(sc.mesh_force_min)
                )
            })
            .collect();
        if !lost.is_empty() {
            out.push(Flag {
                level: FlagLevel::Warning,
                message: format!(
                    "Contact loss in sweep `{}`: the linear mesh force turns negative for {}; the paper's model has no separation law, so it is kept linear (docs/model.md P13).",
                    exp.sweeps[s].id,
                    lost.join(", ")
                ),
            });
        }
    }
    if !d.summaries.is_empty() && exp.simulation.snr_db.is_infinite() {
        out.push(Flag {
            level: FlagLevel::Info,
            message: "No noise (snr_db = .inf): the healthy residual is zero, so residual indicators of the healthy case and percentage changes of the residual are undefined.".into(),
        });
    }
    out
}

/// The beam-model flags of the crack states of configuration `k` (docs/model.md P12); a sweep's
/// own pair's flags name the sweep.
fn crack_flags(d: &StudyData, k: usize) -> Vec<Flag> {
    let exp = d.exp;
    let m = &d.models[k];
    let who = d.pairs.prefix(exp, k);
    let mut out = Vec::new();
    let mut lengths: Vec<f64> = exp
        .sweeps
        .iter()
        .enumerate()
        .filter(|(s, _)| d.pairs.of_sweep[*s] == k)
        .flat_map(|(_, s)| {
            s.cases
                .iter()
                .flat_map(|c| c.cracks.lengths.iter().copied())
        })
        .filter(|&q| q > 0.0)
        .collect();
    lengths.sort_by(f64::total_cmp);
    lengths.dedup();
    let mut below = Vec::new();
    let mut second = Vec::new();
    for q in lengths {
        if let Ok(v) = m.crack_validity(q) {
            let clp = format::num(v.clp);
            if v.tip_below_root_circle {
                below.push(clp.clone());
            }
            if v.on_second_segment {
                second.push(clp);
            }
        }
    }
    if !below.is_empty() {
        out.push(Flag {
            level: FlagLevel::Warning,
            message: format!(
                "{who}Beam-model limit (docs/model.md P12): for CLP {} % the crack tip lies below the root circle, inside the rim, where the cantilever is clamped; the fillet-foundation term ignores the crack. Treat these stiffnesses as approximate.",
                below.join(", "),
                who = who,
            ),
        });
    }
    if !second.is_empty() {
        out.push(Flag {
            level: FlagLevel::Warning,
            message: format!(
                "{who}Crack on its second segment (CLP {} %): the beam model leaves its validity (docs/model.md P12).",
                second.join(", "),
                who = who,
            ),
        });
    }
    out
}
