//! What every output kind implements ([`Kind`]), and the helpers its build uses.

use crate::experiment::{InputError, ItemCheck};
use crate::results::{Figure, FigureKind, Series, SeriesStyle, Table};
use crate::study::data::StudyData;
use crate::study::error::StudyError;
use crate::study::needs::Needs;
use serde::de::DeserializeOwned;

/// The fields every output has.
#[derive(Debug, Clone, PartialEq)]
pub struct Meta {
    pub id: String,
    pub paper_figure: Option<String>,
    pub paper_table: Option<String>,
    pub title: Option<String>,
}

/// Which of `paper_figure` and `paper_table` a kind takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Labels {
    Figure,
    Table,
    Both,
}

impl Labels {
    pub fn figure(self) -> bool {
        self != Labels::Table
    }
    pub fn table(self) -> bool {
        self != Labels::Figure
    }
}

/// What one output produced.
#[derive(Default)]
pub struct Built {
    pub figures: Vec<Figure>,
    pub tables: Vec<Table>,
}

/// One output kind.
pub trait Kind: Sized {
    /// The YAML name (`kind: …`).
    const NAME: &'static str;
    const LABELS: Labels;
    /// The kind's own YAML fields (besides `kind`, `id`, `title`, `paper_figure`, `paper_table`).
    type Raw: DeserializeOwned;
    /// What the kind's analysis step computes for its build.
    type Data;
    /// The typed spec, checked against the experiment (sweeps, cases, ranges).
    fn validate(raw: Self::Raw, cx: &ItemCheck) -> Result<Self, InputError>;
    /// What the analysis stage must compute for it.
    fn needs(&self, n: &mut Needs);
    /// The kind's share of the analysis stage.
    fn analyse(&self, d: &StudyData) -> Result<Self::Data, StudyError>;
    /// The figures and tables, from the analysed data only.
    fn build(&self, m: &Meta, d: &StudyData, data: Self::Data) -> Result<Built, StudyError>;
}

/// An empty figure of an output; `title` unless the experiment gives one.
pub fn figure(m: &Meta, kind: FigureKind, title: String, x: &str, y: &str) -> Figure {
    Figure {
        id: m.id.clone(),
        paper_figure: m.paper_figure.clone(),
        kind,
        title: m.title.clone().unwrap_or(title),
        x_label: x.into(),
        y_label: y.into(),
        x_range: None,
        y_range: None,
        series: Vec::new(),
        annotations: Vec::new(),
        notes: Vec::new(),
        highlight: None,
    }
}

/// An empty table of an output; a non-empty `suffix` names a secondary table (`<id>-<suffix>`).
pub fn table(m: &Meta, suffix: &str, title: String, columns: Vec<String>) -> Table {
    let main = suffix.is_empty();
    Table {
        id: if main {
            m.id.clone()
        } else {
            format!("{}-{suffix}", m.id)
        },
        paper_table: if main { m.paper_table.clone() } else { None },
        title: if main {
            m.title.clone().unwrap_or(title)
        } else {
            title
        },
        columns,
        rows: Vec::new(),
        notes: Vec::new(),
    }
}

pub fn series(name: impl Into<String>, style: SeriesStyle, x: Vec<f64>, y: Vec<f64>) -> Series {
    Series {
        name: name.into(),
        style,
        x,
        y,
    }
}

/// The text with its first letter in upper case.
pub fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}
