//! The experiment file as written: serde structs in YAML units, every field optional so that an
//! experiment can override its base file field by field. Unknown fields are rejected by serde.

use crate::params::{
    AngleRatio, CrackModel, CrackOrientation, Elasticity, FeCrack, FrictionLoad, InitialConditions,
    RootAngle, RootFillet, StiffnessMethod, UncutSections,
};
use serde::{Deserialize, Serialize};

/// Defines a section struct whose fields are all optional, with a field-by-field merge.
macro_rules! section {
    ($(#[$meta:meta])* $name:ident { $($(#[$fmeta:meta])* $field:ident : $ty:ty),* $(,)? }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Default, Deserialize, Serialize, schemars::JsonSchema)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            $($(#[$fmeta])* #[serde(skip_serializing_if = "Option::is_none")] pub $field: Option<$ty>,)*
        }

        impl Merge for $name {
            fn merge(self, base: Self) -> Self {
                Self { $($field: Merge::merge(self.$field, base.$field),)* }
            }
        }
    };
}

/// Field-by-field override: `experiment.merge(base)` keeps what the experiment sets.
pub trait Merge {
    fn merge(self, base: Self) -> Self;
}

impl<T: MergeLeaf> Merge for Option<T> {
    fn merge(self, base: Self) -> Self {
        match (self, base) {
            (Some(a), Some(b)) => Some(a.merge_leaf(b)),
            (a, b) => a.or(b),
        }
    }
}

/// Values that merge as a whole (scalars) or recursively (sections).
pub trait MergeLeaf {
    fn merge_leaf(self, base: Self) -> Self;
}

macro_rules! leaf {
    ($($t:ty),*) => { $(impl MergeLeaf for $t { fn merge_leaf(self, _base: Self) -> Self { self } })* };
}
leaf!(
    f64,
    u32,
    u64,
    bool,
    [f64; 2],
    CrackModel,
    CrackOrientation,
    UncutSections,
    Elasticity,
    RootAngle,
    FrictionLoad,
    AngleRatio,
    InitialConditions,
    RootFillet,
    StiffnessMethod,
    FeCrack
);

macro_rules! section_leaf {
    ($($t:ty),*) => { $(impl MergeLeaf for $t { fn merge_leaf(self, base: Self) -> Self { self.merge(base) } })* };
}

section! {
    /// One gear (`gear_pair.pinion`, `gear_pair.gear`).
    RawGear {
        teeth: u32,
        fillet_radius_mm: f64,
        backup_ratio: f64,
        bore_radius_mm: f64,
        mass_kg: f64,
        inertia_kg_m2: f64,
        profile_shift_coefficient: f64,
    }
}

section! {
    /// `gear_pair`: paper Table 1.
    RawPair {
        module_mm: f64,
        pressure_angle_deg: f64,
        addendum_coefficient: f64,
        clearance_coefficient: f64,
        face_width_mm: f64,
        youngs_modulus_pa: f64,
        poisson_ratio: f64,
        rack_tip_radius_coefficient: f64,
        pinion: RawGear,
        gear: RawGear,
    }
}

section! {
    /// `crack_path`: paper Table 1, docs/model.md §3.1.
    RawCrackPath {
        path_length_mm: f64,
        angle_deg: f64,
    }
}

section! {
    /// `operating`: paper Table 4.
    RawOperating {
        input_torque_nm: f64,
        load_torque_nm: f64,
        shaft_frequency_hz: f64,
        friction_coefficient: f64,
        bearing_stiffness_n_per_m: f64,
        bearing_damping_n_s_per_m: f64,
        mesh_damping_n_s_per_m: f64,
    }
}

section! {
    /// `simulation`: docs/model.md §4.7–4.8.
    RawSimulation {
        sample_rate_hz: f64,
        revolutions: u32,
        kept_revolutions: u32,
        snr_db: f64,
        seed: u64,
        phase_offset_steps: f64,
        stiffness_grid_points: u32,
    }
}

section! {
    /// `model`: the modelling choices the paper leaves open (docs/model.md, marked) (a decision).
    RawModel {
        crack_model: CrackModel,
        crack_orientation: CrackOrientation,
        uncut_sections: UncutSections,
        elasticity: Elasticity,
        root_angle: RootAngle,
        root_fillet: RootFillet,
        friction_load: FrictionLoad,
        angle_ratio: AngleRatio,
        initial_conditions: InitialConditions,
        stiffness_method: StiffnessMethod,
        fe_crack: FeCrack,
    }
}

section! {
    /// `analysis`: signal-analysis settings shared by the outputs and claims.
    RawAnalysis {
        spectrum_band_khz: [f64; 2],
        peak_prominence_ratio: f64,
        condition_max_frequency_khz: f64,
    }
}

section_leaf!(
    RawGear,
    RawPair,
    RawCrackPath,
    RawOperating,
    RawSimulation,
    RawModel,
    RawAnalysis
);

/// The parameter sections, shared by base files and experiments.
#[derive(Debug, Clone, Default, Deserialize, Serialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawParams {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gear_pair: Option<RawPair>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crack_path: Option<RawCrackPath>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operating: Option<RawOperating>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub simulation: Option<RawSimulation>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<RawModel>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub analysis: Option<RawAnalysis>,
}

impl Merge for RawParams {
    fn merge(self, base: Self) -> Self {
        Self {
            gear_pair: self.gear_pair.merge(base.gear_pair),
            crack_path: self.crack_path.merge(base.crack_path),
            operating: self.operating.merge(base.operating),
            simulation: self.simulation.merge(base.simulation),
            model: self.model.merge(base.model),
            analysis: self.analysis.merge(base.analysis),
        }
    }
}

/// An experiment file.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawExperiment {
    pub title: String,
    #[serde(default)]
    pub description: String,
    /// Base file, relative to this file.
    pub base: Option<String>,
    pub gear_pair: Option<RawPair>,
    pub crack_path: Option<RawCrackPath>,
    pub operating: Option<RawOperating>,
    pub simulation: Option<RawSimulation>,
    pub model: Option<RawModel>,
    pub analysis: Option<RawAnalysis>,
    #[serde(default)]
    pub sweeps: Vec<RawSweep>,
    /// Interpreted by `study`, one kind at a time.
    #[schemars(with = "Vec<RawItem>")]
    pub outputs: Vec<serde_yaml::Value>,
    #[serde(default)]
    #[schemars(with = "Vec<RawItem>")]
    pub claims: Vec<serde_yaml::Value>,
}

/// An output or claim as the schema describes it: a mapping with a `kind` and an `id`; the fields
/// of each kind are documented in docs/experiments.md and checked by `gearcrack check`.
#[derive(schemars::JsonSchema)]
#[allow(dead_code)]
struct RawItem {
    kind: String,
    id: String,
    #[serde(flatten)]
    fields: std::collections::BTreeMap<String, serde_json::Value>,
}

/// The JSON Schema of an experiment file, from the same types as the loader (`gearcrack
/// schema`); `output_kinds` and `claim_kinds` are the names of the kinds.
pub fn schema(output_kinds: &[&str], claim_kinds: &[&str]) -> serde_json::Value {
    let mut s = serde_json::to_value(schemars::schema_for!(RawExperiment)).unwrap_or_default();
    for (list, kinds) in [("outputs", output_kinds), ("claims", claim_kinds)] {
        if let Some(items) = s.pointer_mut(&format!("/properties/{list}/items")) {
            *items = serde_json::json!({"allOf": [items.clone(), {"properties": {"kind": {"enum": kinds}}}]});
        }
    }
    s
}

impl RawExperiment {
    /// The parameter sections of the experiment itself.
    pub fn params(&self) -> RawParams {
        RawParams {
            gear_pair: self.gear_pair.clone(),
            crack_path: self.crack_path.clone(),
            operating: self.operating.clone(),
            simulation: self.simulation.clone(),
            model: self.model.clone(),
            analysis: self.analysis.clone(),
        }
    }
}

/// A named series of cases; exactly one of `single_crack`, `scenario`, `cases`, `grid`, `zip`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawSweep {
    pub id: String,
    pub label: Option<String>,
    pub x_label: Option<String>,
    pub single_crack: Option<RawSingleCrack>,
    pub scenario: Option<RawScenario>,
    pub cases: Option<Vec<RawCase>>,
    /// A parameter grid: every combination of the axes' values, the last axis fastest.
    pub grid: Option<Vec<RawAxis>>,
    /// Zipped lists: case k takes the k-th value of every axis.
    pub zip: Option<Vec<RawAxis>>,
    /// This sweep's gear pair, merged field by field over the experiment's `gear_pair`.
    pub gear_pair: Option<RawPair>,
    /// This sweep's modelling choices, merged field by field over the experiment's `model`.
    pub model: Option<RawModel>,
}

/// One axis of a parameter grid: a parameter (`operating.shaft_frequency_hz`,
/// `crack.clp_percent`, … — docs/experiments.md) and its values, in the YAML unit of its name.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawAxis {
    pub parameter: String,
    pub values: Vec<f64>,
}

/// One tooth with a growing crack (paper Table 2).
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawSingleCrack {
    #[serde(default = "one")]
    pub tooth: u32,
    pub clp_percent: Vec<f64>,
}

fn one() -> u32 {
    1
}

/// The paper's scenario generators (docs/model.md §3.4).
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawScenario {
    /// 1…4.
    pub number: u32,
    /// Scenarios 1–2: CLP of every cracked tooth (default 30).
    pub clp_percent: Option<f64>,
    /// Scenarios 1–2: the largest number of cracked teeth (default 7).
    pub max_cracked_teeth: Option<u32>,
    /// Scenarios 3–4: CLP step between neighbouring cracks (default 3).
    pub step_percent: Option<f64>,
    /// Scenarios 3–4: the number of cases after the healthy case 0 (default 10).
    pub cases: Option<u32>,
}

/// One explicit case.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawCase {
    pub label: Option<String>,
    pub x: Option<f64>,
    #[serde(default)]
    pub cracks: Vec<RawCrack>,
}

/// One cracked tooth: `clp_percent` or `crack_length_mm`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RawCrack {
    pub tooth: u32,
    pub clp_percent: Option<f64>,
    pub crack_length_mm: Option<f64>,
}
