//! Experiment files: the only place YAML is parsed. An experiment is read, merged field by field
//! over its base file, its parameter sections and sweeps are validated and converted to SI exactly
//! once. Outputs and claims stay located YAML items ([`Item`]): `study` owns their kinds and
//! validates each with the [`ItemCheck`] helpers, so that every error carries file:line:column.
//!
//! A leaf: this module imports only `params` and `units`, no physics, results or signal types.

mod error;
mod grid;
mod input;
mod locate;
mod locator;
mod params;
mod raw;
mod read;
mod refs;
mod sweeps;
mod types;

pub use error::{InputError, InputProblem};
pub use grid::GRID_PARAMETERS;
pub use input::{MAX_DEPTH, MAX_EXPANDED_BYTES, MAX_FILE_BYTES, MAX_NODES};
pub use locator::MAX_ID_LEN;
pub use locator::hint_names;
pub use raw::schema;
pub use read::{discover, load, load_all, load_bytes, load_text, paper};
pub use refs::ItemCheck;
pub use types::{
    AnalysisParams, Axis, Case, CaseParams, Experiment, InputValue, Item, Parameters, Sweep,
    SweepParams,
};
