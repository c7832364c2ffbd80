//! Experiment files: the only place YAML is parsed. An experiment is read, merged field by field
//! over its base file, its parameter sections and sweeps are validated and converted to SI exactly
//! once. Outputs and claims stay located YAML items ([`Item`]): `study` owns their kinds and
//! validates each with the [`ItemCheck`] helpers, so that every error carries file:line:column.
//!
//! A leaf: this module imports only `params` and `units`, no physics, results or signal types.

mod input;
mod locate;
mod params;
pub mod raw;
mod read;
mod refs;
mod sweeps;

pub use input::{MAX_DEPTH, MAX_EXPANDED_BYTES, MAX_FILE_BYTES, MAX_NODES};
pub use locate::locate;
pub use read::hint_names;
pub use refs::ItemCheck;

use crate::params::{
    CrackPathParams, CrackState, ModelOptions, OperatingParams, PairParams, SimulationParams,
};
use read::Locator;
use std::fmt;
use std::path::{Path, PathBuf};

/// A problem with an experiment file: where it is, what is wrong, and how to fix it.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError(Box<InputProblem>);

/// The parts of an [`InputError`].
#[derive(Debug, Clone, PartialEq)]
pub struct InputProblem {
    pub file: PathBuf,
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// Field path, e.g. `gear_pair.pinion.teeth`.
    pub field: Option<String>,
    pub message: String,
    pub hint: Option<String>,
}

impl From<InputProblem> for InputError {
    fn from(p: InputProblem) -> Self {
        InputError(Box::new(p))
    }
}

impl std::ops::Deref for InputError {
    type Target = InputProblem;
    fn deref(&self) -> &InputProblem {
        &self.0
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(col) = self.column {
                write!(f, ":{col}")?;
            }
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        write!(f, "{}", self.message)?;
        if let Some(hint) = &self.hint {
            write!(f, "\n  hint: {hint}")?;
        }
        Ok(())
    }
}

impl std::error::Error for InputError {}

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

/// One crack configuration of the pinion.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub label: String,
    /// Abscissa of the case in trend plots (CLP in %, number of cracked teeth, case number…).
    pub x: f64,
    pub cracks: CrackState,
}

/// A named series of cases; case 0 is always the healthy reference.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub id: String,
    pub label: String,
    pub x_label: String,
    pub cases: Vec<Case>,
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
    locator: Locator,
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

/// The paper's parameters (Tables 1 and 4) and the default settings, exactly as
/// `experiments/base/paper.yaml` defines them (the file is compiled in). Tests and benchmarks use
/// this instead of restating the values.
pub fn paper() -> Parameters {
    read::paper().expect("experiments/base/paper.yaml is a valid base file")
}

/// Reads, merges, validates and converts one experiment file.
pub fn load(path: &Path) -> Result<Experiment, InputError> {
    read::load(path)
}

/// Merges, validates and converts an experiment from its text, as if read from `path` (which
/// gives the id and the folder of its base file); the same limits as [`load`] apply.
pub fn load_text(path: &Path, text: &str) -> Result<Experiment, InputError> {
    read::load_text(path, text.to_string())
}

/// [`load_text`] from the bytes of a file (UTF-8, a byte-order mark dropped).
pub fn load_bytes(path: &Path, bytes: &[u8]) -> Result<Experiment, InputError> {
    read::load_text(path, read::decode(path, bytes)?)
}

/// The experiment files of a directory (`*.yaml`, `*.yml`, not recursive), sorted by name.
pub fn discover(dir: &Path) -> Result<Vec<PathBuf>, InputError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        InputError::from(InputProblem {
            file: dir.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: format!("cannot read the experiments directory: {e}"),
            hint: Some("pass --experiments DIR with a directory of experiment files".into()),
        })
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && matches!(
                    p.extension().and_then(|e| e.to_str()),
                    Some("yaml") | Some("yml")
                )
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(InputError::from(InputProblem {
            file: dir.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: "no experiment files (*.yaml) in this directory".into(),
            hint: Some("copy one of the repository's experiments/*.yaml here".into()),
        }));
    }
    Ok(files)
}

/// Loads several experiment files; ids must be unique.
pub fn load_all(paths: &[PathBuf]) -> Result<Vec<Experiment>, InputError> {
    let mut out: Vec<Experiment> = Vec::with_capacity(paths.len());
    for p in paths {
        let e = load(p)?;
        if let Some(prev) = out.iter().find(|x| x.id == e.id) {
            return Err(InputError::from(InputProblem {
                file: p.clone(),
                line: None,
                column: None,
                field: None,
                message: format!(
                    "experiment id `{}` is also the id of {}",
                    e.id,
                    prev.source.display()
                ),
                hint: Some("rename one of the files: the id is the file name".into()),
            }));
        }
        out.push(e);
    }
    Ok(out)
}
