//! Runs one experiment: a preflight of what it asks for ([`plan`], [`preflight`]), the analysis
//! stage (the physics chain for every case and every analysis the outputs and claims need,
//! [`data`]), then the figures, tables and claims as plain results, built from the analysed data
//! only. Measurement (physics), analysis (here) and reporting (`report`) stay apart.

mod claims;
mod data;
mod error;
pub mod methods;
mod metric;
mod needs;
mod outputs;
mod plan;
mod preflight;

pub use error::StudyError;

use crate::experiment::{self, Experiment, InputError};
use crate::format;
use crate::params::{
    AngleRatio, CrackModel, CrackOrientation, Elasticity, FrictionLoad, InitialConditions,
    RootAngle, RootFillet, StiffnessMethod, UncutSections,
};
use crate::results::{Assumption, ExperimentResult, Flag, FlagLevel, ParameterRow};
use crate::units;
use data::StudyData;
use plan::Plan;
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
}

impl std::ops::AddAssign for Timings {
    fn add_assign(&mut self, o: Self) {
        self.stiffness += o.stiffness;
        self.dynamics += o.dynamics;
        self.signals += o.signals;
        self.outputs += o.outputs;
        self.claims += o.claims;
    }
}

/// Loads and validates experiment files, with the preflight of the physical models (the
/// `check` command refuses what this refuses); ids must be unique.
pub fn load_all(paths: &[PathBuf]) -> Result<Vec<Experiment>, InputError> {
    let exps = experiment::load_all(paths)?;
    for e in &exps {
        Plan::new(e)?;
    }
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

/// Number of simulations an experiment runs (one per distinct crack state), for progress bars.
pub fn simulation_count(exp: &Experiment) -> usize {
    match Plan::new(exp) {
        Ok(p) if p.needs.dynamics => data::DistinctStates::of(exp).first.len(),
        _ => 0,
    }
}

/// Computes an experiment; `tick` is called once per finished simulation.
pub fn run(
    exp: &Experiment,
    tick: &(dyn Fn() + Sync),
) -> Result<(ExperimentResult, Timings), StudyError> {
    let plan = Plan::new(exp)?;
    let mut t = Timings::default();
    let start = Instant::now();
    let mut data = StudyData::new(exp, &plan.needs)?;
    t.stiffness = start.elapsed();
    if plan.needs.dynamics {
        let start = Instant::now();
        data.simulate(tick)?;
        t.dynamics = start.elapsed();
        let start = Instant::now();
        data.analyse()?;
        t.signals = start.elapsed();
    }
    // the outputs' own analysis steps, then the builds, which only read
    let start = Instant::now();
    let analysed = plan
        .outputs
        .iter()
        .map(|o| o.analyse(&data))
        .collect::<Result<Vec<_>, _>>()?;
    t.signals += start.elapsed();
    let start = Instant::now();
    let mut figures = Vec::new();
    let mut tables = Vec::new();
    for (o, a) in plan.outputs.iter().zip(analysed) {
        let b = o.build(&data, a)?;
        figures.extend(b.figures);
        tables.extend(b.tables);
    }
    t.outputs = start.elapsed();
    let start = Instant::now();
    let claims = plan
        .claims
        .iter()
        .map(|c| claims::evaluate(c, &data))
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
        assumptions: assumptions(exp),
        flags: flags(&data, &plan.warnings),
        figures,
        tables,
        claims,
    };
    Ok((result, t))
}

/// The modelling choices the paper leaves open (decisions, docs/model.md §7), as stated in every
/// experiment's report section.
fn assumptions(exp: &Experiment) -> Vec<Assumption> {
    let m = &exp.model;
    let a = |field: &str, value: &str, meaning: &str| Assumption {
        field: field.into(),
        value: value.into(),
        meaning: meaning.into(),
    };
    let mut rows = vec![
        a(
            "model.crack_model",
            match m.crack_model {
                CrackModel::Parallel => "parallel",
                CrackModel::Oblique => "oblique",
            },
            match m.crack_model {
                CrackModel::Parallel => {
                    "Model A: material beyond the line through the crack tip parallel to the centre line carries no load (Tian, Wu et al., Chen & Shao; docs/model.md §3.2)."
                }
                CrackModel::Oblique => {
                    "Model B: the limiting line runs from the crack tip to the tooth tip (Ma et al. 2014; docs/model.md §3.2)."
                }
            },
        ),
        a(
            "model.crack_orientation",
            match m.crack_orientation {
                CrackOrientation::Downward => "downward",
                CrackOrientation::Upward => "upward",
            },
            "Direction of the first crack segment from the top of the root fillet towards the centre line (docs/model.md §3.1, N4).",
        ),
        a(
            "model.uncut_sections",
            match m.uncut_sections {
                UncutSections::Reduced => "reduced",
                UncutSections::Healthy => "healthy",
            },
            "Model A on sections below the crack's lowest point: reduced as written in docs/model.md §3.2, or kept healthy (docs/model.md N3).",
        ),
        a(
            "model.elasticity",
            match m.elasticity {
                Elasticity::PlaneStress => "plane_stress",
                Elasticity::PlaneStrain => "plane_strain",
            },
            "E for bending, axial and fillet-foundation energy; plane strain uses E/(1−ν²) (docs/model.md §2.6, P19).",
        ),
        a(
            "model.root_angle",
            match m.root_angle {
                RootAngle::Geometric => "geometric",
                RootAngle::RackCutter => "rack_cutter",
            },
            "Root half angle θ_f of the Sainsot fillet-foundation term: from the circular-fillet geometry, or the rack-cutter formula (docs/model.md §2.4, N12).",
        ),
        a(
            "model.root_fillet",
            match exp.pair.root_fillet {
                RootFillet::Circular => "circular",
                RootFillet::RackGenerated => "rack_generated",
            },
            &match exp.pair.root_fillet {
                RootFillet::Circular => format!(
                    "Circular root fillet of radius ρ_f (the paper's assumption): on a radial flank below the base circle while r_t < r_b (up to Z = {} here), else tangent to the involute itself (docs/model.md §1.2).",
                    crate::geometry::max_teeth_with_radial_flank(
                        exp.pair.module,
                        exp.pair.pressure_angle,
                        exp.pair.addendum_coefficient + exp.pair.clearance_coefficient,
                        exp.pair.pinion.profile_shift,
                        exp.pair.pinion.fillet_radius
                    )
                    .map_or("—".to_string(), |z| z.to_string())
                ),
                RootFillet::RackGenerated => format!(
                    "Trochoid fillet cut by a rack of tip radius {} m, with undercut where it occurs (docs/model.md §1.2).",
                    format::num(exp.pair.rack_tip_radius_coefficient)
                ),
            },
        ),
        a(
            "model.friction_load",
            match m.friction_load {
                FrictionLoad::Static => "static",
                FrictionLoad::Dynamic => "dynamic",
            },
            "Friction force μ·LSR·F_N with the static normal load (paper eq. (8)), or with the dynamic mesh force (docs/model.md §4.3, P2).",
        ),
        a(
            "model.angle_ratio",
            match m.angle_ratio {
                AngleRatio::Roll => "roll",
                AngleRatio::Polar => "polar",
            },
            "Angle of the stiffness-ratio curve of Fig. 11: roll angle α1 + α2, or polar angle of the load point (docs/model.md §2.8).",
        ),
        a(
            "model.initial_conditions",
            match m.initial_conditions {
                InitialConditions::Zero => "zero",
                InitialConditions::Static => "static",
            },
            "Start of the integration; the first revolution is discarded either way (docs/model.md §4.7).",
        ),
        a(
            "fixed",
            "—",
            "Potential-energy stiffness instead of the paper's SolidWorks FE study (unless model.stiffness_method says finite_element); Hertz stiffness πEL/(4(1−ν²)); gear tooth stiffness from the same model, healthy (P16); crack on the loaded flank of the driving pinion, uniform through the face width (docs/model.md §3.1); scenarios 1 and 3 crack teeth #1, #3, #5, … (docs/model.md §3.4); excitation at the nominal pinion angle (P11); eq. (18) with −F_m and eq. (20) with I2 (P1); linear mesh law without separation (P13); CF = Peak/RMS (P5), CF_std reported too; natural logarithm in Talaf and Thikat, Peak in metres (P7, N11).",
        ),
        a(
            "simulation.seed",
            &exp.simulation.seed.to_string(),
            "Noise: ChaCha20 keyed by the seed; stream = key·2³² + realisation with key = sweep·2¹⁶ + case; realisation 0 is added to the case's signal, 1 to the healthy signal its residual subtracts (docs/model.md §4.8).",
        ),
        a(
            "simulation.snr_db",
            &format::num(exp.simulation.snr_db),
            "White Gaussian noise at this SNR relative to the AC power of each clean signal (docs/model.md §4.8).",
        ),
        a(
            "simulation.sample_rate_hz",
            &format::num(exp.simulation.sample_rate),
            &format!(
                "Fixed-step RK4 at the sample rate over {} revolutions, keeping the last {} (docs/model.md §4.7).",
                exp.simulation.revolutions, exp.simulation.kept_revolutions
            ),
        ),
        a(
            "crack_path.path_length_mm",
            &format::num(units::to_mm(exp.crack_path.path_length)),
            "CL = CLP × PL, the Table 2 convention (docs/model.md P21).",
        ),
    ];
    // Shown where it is not the default, so that the shared appendix rows stay shared.
    if m.stiffness_method == StiffnessMethod::FiniteElement {
        rows.push(a(
            "model.stiffness_method",
            "finite_element",
            "Single-tooth stiffness of the chain as the paper took it: 2-D finite-element K_i = F/δ_i (centre-line deflection) at AR = i/8, sixth-degree fit of K_i/K_max against AR, Hertz added as a constant; pinion and gear both by FE (docs/model.md §3.5).",
        ));
    }
    rows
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
    if let Some(m) = &d.model {
        let mut lengths: Vec<f64> = exp
            .sweeps
            .iter()
            .flat_map(|s| {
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
                    "Beam-model limit (docs/model.md P12): for CLP {} % the crack tip lies below the root circle, inside the rim, where the cantilever is clamped; the fillet-foundation term ignores the crack. Treat these stiffnesses as approximate.",
                    below.join(", ")
                ),
            });
        }
        if !second.is_empty() {
            out.push(Flag {
                level: FlagLevel::Warning,
                message: format!(
                    "Crack on its second segment (CLP {} %): the beam model leaves its validity (docs/model.md P12).",
                    second.join(", ")
                ),
            });
        }
    }
    for (s, row) in d.signals.iter().enumerate() {
        let lost: Vec<String> = row
            .iter()
            .enumerate()
            .filter(|(_, sc)| d.responses[sc.response].contact_loss)
            .map(|(c, sc)| {
                format!(
                    "{} (min F_m = {} N)",
                    exp.sweeps[s].cases[c].label,
                    format::num(d.responses[sc.response].mesh_force_min)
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
    if !d.signals.is_empty() && exp.simulation.snr_db.is_infinite() {
        out.push(Flag {
            level: FlagLevel::Info,
            message: "No noise (snr_db = .inf): the healthy residual is zero, so residual indicators of the healthy case and percentage changes of the residual are undefined.".into(),
        });
    }
    out
}
