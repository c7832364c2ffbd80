//! gearcrack: reproduces Mohamed, Sassi & Paurobally (2018), "Model-Based Analysis of Spur Gears'
//! Dynamic Behavior in the Presence of Multiple Cracks", from declarative experiment files.
//!
//! Data flows one way: `experiment` (YAML → typed SI parameters; a leaf) → physics (`geometry`,
//! `contact`, `crack`, `stiffness`, `dynamics`, `signal`) → `study` (preflight, analysis, then
//! builders that only read) → `results` (plain data) → `report` (SVG, HTML, CSV, JSON).

pub mod app;
pub mod ci;
pub mod contact;
pub mod crack;
pub mod dynamics;
pub mod experiment;
pub mod fe;
pub mod format;
pub mod geometry;
pub mod iso6336;
pub mod numerics;
pub mod params;
pub mod paths;
pub mod report;
pub mod results;
pub mod scenarios;
pub mod signal;
pub mod snapshot;
pub mod stiffness;
pub mod study;
pub mod units;
