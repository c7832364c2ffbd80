//! Plain serializable results: every number behind every figure, table and claim of the report.
//!
//! Studies fill these in display units (the units stated in the axis labels and column names);
//! the report renders them and computes nothing physical; `results.json` is their serialization.

use serde::Serialize;

/// The whole study: one entry per experiment file.
#[derive(Debug, Clone, Serialize)]
pub struct StudyResults {
    pub experiments: Vec<ExperimentResult>,
    /// Set by a run with a stiffness-method override: every claim's verdict under each method.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness_methods: Option<MethodComparison>,
}

/// The paper's claims under two single-tooth stiffness methods (docs/model.md §3.5): the
/// experiments as written and the whole study rerun with `model.stiffness_method` overridden.
#[derive(Debug, Clone, Serialize)]
pub struct MethodComparison {
    /// The two methods, as written in YAML: the experiments' own, then the override.
    pub methods: [String; 2],
    pub claims: Vec<ClaimByMethod>,
}

/// One claim's verdict under each method of [`MethodComparison::methods`].
#[derive(Debug, Clone, Serialize)]
pub struct ClaimByMethod {
    pub experiment: String,
    pub claim: String,
    pub statement: String,
    pub verdicts: [Verdict; 2],
    /// The verdicts differ: the paper's conclusion depends on the stiffness method.
    pub changed: bool,
}

/// Everything one experiment produced.
#[derive(Debug, Clone, Serialize)]
pub struct ExperimentResult {
    /// Identifier, from the file name (`single-crack.yaml` → `single-crack`).
    pub id: String,
    pub title: String,
    pub description: String,
    /// The experiment file, relative to the experiments directory where possible.
    pub source: String,
    /// Every input value, in the YAML's units, with where it came from.
    pub parameters: Vec<ParameterRow>,
    /// The modelling decisions the paper leaves open (docs/model.md §7), with the chosen value.
    pub assumptions: Vec<Assumption>,
    /// Facts the reader must know to trust the numbers (model validity, contact loss, …).
    pub flags: Vec<Flag>,
    pub figures: Vec<Figure>,
    pub tables: Vec<Table>,
    pub claims: Vec<Claim>,
}

/// One input value of an experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParameterRow {
    /// Field path in the YAML, e.g. `gear_pair.pinion.teeth`.
    pub field: String,
    /// The value as written (YAML units).
    pub value: String,
    /// "experiment" or the base file's name.
    pub origin: String,
}

/// A modelling decision that the paper leaves open (docs/model.md §7).
#[derive(Debug, Clone, Serialize)]
pub struct Assumption {
    /// YAML field, e.g. `model.crack_model`.
    pub field: String,
    pub value: String,
    /// What the choice means and where docs/model.md discusses it.
    pub meaning: String,
}

/// Severity of a flag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FlagLevel {
    Info,
    Warning,
}

/// A remark on the validity of results (e.g. docs/model.md P12, P13).
#[derive(Debug, Clone, Serialize)]
pub struct Flag {
    pub level: FlagLevel,
    pub message: String,
}

/// How a figure is drawn; the report has one plotting function per kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FigureKind {
    /// XY chart of a few curves or markers (trends, stiffness curves).
    Chart,
    /// Long uniformly sampled signal(s): decimated min/max per pixel column when drawn.
    TimeSeries,
    /// Amplitude spectrum.
    Spectrum,
    /// Geometry drawing with equal axis scales.
    Drawing,
    /// A value over two axes (`src/report/heatmap.rs`): each series is one row of cells, its
    /// name the row's y value, its x the column values and its y the cell values (NaN: none).
    HeatMap,
}

/// How one series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeriesStyle {
    Line,
    Dashed,
    Markers,
    LineMarkers,
    /// Piecewise constant, held until the next x.
    Step,
    /// Thin line, no legend entry (construction lines of drawings).
    Thin,
    /// Dashed line in the colour of the preceding series, no legend entry (min/max bands).
    Envelope,
    /// Solid line in the colour of the preceding series, no legend entry (fits of markers).
    Companion,
}

/// One named curve.
#[derive(Debug, Clone, Serialize)]
pub struct Series {
    pub name: String,
    pub style: SeriesStyle,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

/// A text label at a data point (e.g. peak labels of paper Fig. 39).
#[derive(Debug, Clone, Serialize)]
pub struct Annotation {
    pub x: f64,
    pub y: f64,
    pub text: String,
}

/// One figure of the report.
#[derive(Debug, Clone, Serialize)]
pub struct Figure {
    /// Identifier within the experiment, used for file names.
    pub id: String,
    /// The paper's figure number it reproduces ("5", "22a"), or null beyond the paper.
    pub paper_figure: Option<String>,
    pub kind: FigureKind,
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Fixed axis ranges (display units); None = from the data.
    pub x_range: Option<[f64; 2]>,
    pub y_range: Option<[f64; 2]>,
    pub series: Vec<Series>,
    pub annotations: Vec<Annotation>,
    /// Lines printed under the figure (e.g. the eight indicators under each Fig. 22 panel).
    pub notes: Vec<String>,
    /// An x band (display units) that the figure shades and repeats zoomed in below the plot:
    /// the band whose peaks a claim counts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub highlight: Option<[f64; 2]>,
}

/// A table cell: a number (display units) or text.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Cell {
    Number(f64),
    Text(String),
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Cell::Number(v)
    }
}

impl From<&str> for Cell {
    fn from(v: &str) -> Self {
        Cell::Text(v.to_string())
    }
}

impl From<String> for Cell {
    fn from(v: String) -> Self {
        Cell::Text(v)
    }
}

/// One table of the report.
#[derive(Debug, Clone, Serialize)]
pub struct Table {
    pub id: String,
    /// The paper's table number ("6"), or null beyond the paper.
    pub paper_table: Option<String>,
    pub title: String,
    /// Column names, with units.
    pub columns: Vec<String>,
    pub rows: Vec<Vec<Cell>>,
    /// Lines printed under the table.
    pub notes: Vec<String>,
}

/// Whether a claim of the paper reproduces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Agrees,
    Differs,
    /// Differs only by steps inside the noise band (docs/model.md §5.4).
    WithinNoise,
}

/// One of the paper's claims, checked against our numbers.
#[derive(Debug, Clone, Serialize)]
pub struct Claim {
    pub id: String,
    pub statement: String,
    pub paper_figure: Option<String>,
    /// What the paper states or prints.
    pub paper_value: String,
    /// What we measured, with the evidence.
    pub observed: String,
    pub verdict: Verdict,
    /// Set when the paper prints a number that this claim compares: both numbers in display
    /// units. Claims without one are the paper's conclusions (trends, rankings, counts).
    pub number: Option<ClaimNumber>,
}

/// A number the paper prints beside ours.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimNumber {
    /// What is compared, as labelled in the figures ("RMS", "contact ratio").
    pub quantity: String,
    pub paper: f64,
    pub ours: f64,
    /// Display unit of both numbers ("µm", "" for ratios).
    pub unit: String,
    /// (ours − paper) / |paper|, in percent.
    pub deviation_percent: f64,
    /// The claim's tolerance on the deviation, in percent.
    pub tolerance_percent: f64,
}
