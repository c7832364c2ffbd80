//! The typed experiment: parameter sections in SI, sweeps of crack cases, and the outputs and
//! claims as located YAML items.

use super::error::InputError;
use super::locator::Locator;
use crate::params::{
    CrackPathParams, CrackState, ModelOptions, OperatingParams, PairParams, SimulationParams,
};
use std::path::PathBuf;
use std::sync::Arc;

/// Signal-analysis settings of an experiment (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisParams {
    /// Band (Hz) over which "the peak of the spectrum" is taken (docs/model.md §5.2).
    pub spectrum_band: [f64; 2],
    /// A spectral peak counts when its prominence is at least this fraction of the band maximum.
    pub peak_prominence_ratio: f64,
    /// Highest mesh harmonic frequency (Hz) kept in the regular signal (docs/model.md §5.3).
    pub condition_max_frequency: f64,
}

/// One crack configuration of the pinion, with the operating point it runs at.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub label: String,
    /// Abscissa of the case in trend plots (CLP in %, number of cracked teeth, case number…).
    pub x: f64,
    pub cracks: CrackState,
    /// Index (in its sweep) of the healthy case at the same operating point: the reference of
    /// its residual and of every % change. 0 except in parameter grids.
    pub reference: usize,
    /// The case's own operating and simulation parameters when a grid varies them; None: the
    /// experiment's.
    pub params: Option<Arc<CaseParams>>,
    /// The case's value on each of its sweep's grid axes (empty outside grids).
    pub coords: Vec<f64>,
}

impl Case {
    /// A case at the experiment's operating point, referenced to case 0.
    pub fn new(label: String, x: f64, cracks: CrackState) -> Self {
        Self {
            label,
            x,
            cracks,
            reference: 0,
            params: None,
            coords: Vec::new(),
        }
    }
}

/// The operating and simulation parameters of one grid case (SI), checked like the
/// experiment's own.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseParams {
    pub operating: OperatingParams,
    pub simulation: SimulationParams,
}

/// One axis of a parameter grid: the parameter it varies (its YAML name) and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// e.g. `operating.shaft_frequency_hz`, `crack.clp_percent`.
    pub parameter: String,
    /// Axis label with unit, e.g. "Shaft frequency (Hz)".
    pub label: String,
    /// The axis's distinct values, in the order of first appearance.
    pub values: Vec<f64>,
}

/// A named series of cases; case 0 is always healthy and the reference of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub id: String,
    pub label: String,
    pub x_label: String,
    pub cases: Vec<Case>,
    /// The axes of a parameter grid (`grid:` or `zip:`); empty for the other sweeps.
    pub axes: Vec<Axis>,
    /// The sweep's own gear pair and model (`sweeps[i].gear_pair`, `sweeps[i].model`, merged
    /// over the experiment's); None: the experiment's.
    pub params: Option<Arc<SweepParams>>,
}

/// The gear pair and modelling choices of a sweep that overrides the experiment's, with the
/// operating point they give (the load torque balances the sweep's ratio).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepParams {
    pub pair: PairParams,
    pub model: ModelOptions,
    pub operating: OperatingParams,
}

impl Sweep {
    /// The index of the axis that varies `parameter`.
    pub fn axis(&self, parameter: &str) -> Option<usize> {
        self.axes.iter().position(|a| a.parameter == parameter)
    }
}

/// A validated experiment, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    /// From the file name; used in output paths.
    pub id: String,
    pub title: String,
    pub description: String,
    pub source: PathBuf,
    pub pair: PairParams,
    pub crack_path: CrackPathParams,
    pub operating: OperatingParams,
    pub simulation: SimulationParams,
    pub model: ModelOptions,
    pub analysis: AnalysisParams,
    pub sweeps: Vec<Sweep>,
    /// The requested figures and tables, as located YAML (validated by `study`).
    pub outputs: Vec<Item>,
    /// The paper's claims to check, as located YAML (validated by `study`).
    pub claims: Vec<Item>,
    /// Every input value as written, with its origin (for the report's parameter table).
    pub parameters: Vec<InputValue>,
    /// The texts of the experiment and its base file, to locate errors found after loading.
    pub(super) locator: Locator,
}

impl Experiment {
    /// An error at `field` (a path such as `outputs[2].angle_steps`), located in the experiment
    /// if it sets the field, else in its base file, else at the closest enclosing field.
    pub fn error(
        &self,
        field: &str,
        message: impl Into<String>,
        hint: Option<String>,
    ) -> InputError {
        self.locator.err(field, message, hint)
    }

    /// The operating parameters of case `case` of sweep `sweep`: its own in a grid, else its
    /// sweep's (see [`Self::pair_of`]), else the experiment's.
    pub fn operating_of(&self, sweep: usize, case: usize) -> &OperatingParams {
        let sw = &self.sweeps[sweep];
        match (&sw.cases[case].params, &sw.params) {
            (Some(p), _) => &p.operating,
            (None, Some(p)) => &p.operating,
            (None, None) => &self.operating,
        }
    }

    /// The gear pair of sweep `sweep`: its own `gear_pair` merged over the experiment's, else
    /// the experiment's.
    pub fn pair_of(&self, sweep: usize) -> &PairParams {
        match &self.sweeps[sweep].params {
            Some(p) => &p.pair,
            None => &self.pair,
        }
    }

    /// The modelling choices of sweep `sweep` (see [`Self::pair_of`]).
    pub fn model_of(&self, sweep: usize) -> &ModelOptions {
        match &self.sweeps[sweep].params {
            Some(p) => &p.model,
            None => &self.model,
        }
    }

    /// The operating parameters of sweep `sweep` outside grid cases (see [`Self::pair_of`]).
    pub fn sweep_operating(&self, sweep: usize) -> &OperatingParams {
        match &self.sweeps[sweep].params {
            Some(p) => &p.operating,
            None => &self.operating,
        }
    }

    /// The simulation parameters of case `case` of sweep `sweep` (see [`Self::operating_of`]).
    pub fn simulation_of(&self, sweep: usize, case: usize) -> &SimulationParams {
        match &self.sweeps[sweep].cases[case].params {
            Some(p) => &p.simulation,
            None => &self.simulation,
        }
    }
}

/// One input value as written, with its origin (`experiment` or the base file's name).
#[derive(Debug, Clone, PartialEq)]
pub struct InputValue {
    pub field: String,
    pub value: String,
    pub origin: String,
}

/// One output or claim of an experiment file: its `kind`, its field path (`outputs[3]`) and its
/// other fields, not yet interpreted.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// `outputs[i]` or `claims[i]`.
    pub field: String,
    pub kind: String,
    /// Every field of the item except `kind`.
    pub body: serde_yaml::Mapping,
}

/// The typed parameter sections of an experiment (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    pub pair: PairParams,
    pub crack_path: CrackPathParams,
    pub operating: OperatingParams,
    pub simulation: SimulationParams,
    pub model: ModelOptions,
    pub analysis: AnalysisParams,
}

/// The most cases of one sweep (see docs/experiments.md, "Limits").
pub const MAX_CASES_PER_SWEEP: usize = 10_000;
/// The largest |x| of an explicit case: trend axes and polynomial fits stay finite.
pub const MAX_ABS_X: f64 = 1e6;
