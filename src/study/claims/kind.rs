//! What every claim kind implements ([`ClaimKind`]), and the helpers its decision uses.

use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::ClaimNumber;
use crate::study::metric::{Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;
use serde::de::DeserializeOwned;

/// The fields every claim has, as written.
#[derive(Debug, Clone, Deserialize)]
pub struct Head {
    pub id: String,
    pub statement: String,
    pub paper_figure: Option<String>,
    pub paper_value: Option<String>,
}

/// One claim produced by a kind (the `values` kind produces one per expected value).
pub struct Parsed<K> {
    pub id: String,
    pub statement: String,
    pub paper_value: String,
    pub check: K,
}

impl Head {
    /// The single claim of this item, with the written `paper_value` or `default`.
    pub fn one<K>(&self, check: K, default: impl FnOnce() -> String) -> Vec<Parsed<K>> {
        vec![Parsed {
            id: self.id.clone(),
            statement: self.statement.trim().to_string(),
            paper_value: self.paper_value.clone().unwrap_or_else(default),
            check,
        }]
    }
}

/// One claim kind.
pub trait ClaimKind: Sized {
    /// The YAML name (`kind: …`).
    const NAME: &'static str;
    /// Whether the kind takes `paper_value` (the others state the paper's value themselves).
    const PAPER_VALUE: bool;
    /// The kind's own YAML fields (besides `kind`, `id`, `statement`, `paper_figure`,
    /// `paper_value`).
    type Raw: DeserializeOwned;
    /// The typed checks, validated against the experiment.
    fn validate(
        raw: Self::Raw,
        head: &Head,
        cx: &ItemCheck,
    ) -> Result<Vec<Parsed<Self>>, InputError>;
    /// What the analysis stage must compute for it.
    fn needs(&self, n: &mut Needs);
    /// (observed, holds), or None when a number is missing.
    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)>;
    /// The paper's printed number beside ours, for the kinds that compare one.
    fn number(&self, _src: &dyn MetricSource) -> Option<ClaimNumber> {
        None
    }
}

/// Comparison relation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Relation {
    Greater,
    Less,
}

impl Relation {
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Relation::Greater => a > b,
            Relation::Less => a < b,
        }
    }
}

/// The signal of a claim: the residual unless stated.
pub fn signal(s: Option<SignalKind>) -> SignalKind {
    s.unwrap_or(SignalKind::Residual)
}

/// Asks for the simulation when any of the metrics needs a signal.
pub fn need_metrics(n: &mut Needs, metrics: &[Metric]) {
    if metrics.iter().any(Metric::needs_signal) {
        n.dynamics = true;
    }
    if metrics.contains(&Metric::SpectralPeak) {
        n.spectra = true;
    }
    if metrics.iter().any(|m| !m.needs_signal()) {
        n.stiffness_cases = true;
    }
}

/// A metric over a range of cases as the quantity `q`.
pub fn series(
    src: &dyn MetricSource,
    sweep: usize,
    signal: SignalKind,
    m: Metric,
    q: Quantity,
    range: std::ops::RangeInclusive<usize>,
) -> Option<Vec<f64>> {
    range
        .map(|c| src.quantity(sweep, c, signal, m, q))
        .collect()
}

/// "a, b, c" of numbers.
pub fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format::num(*x))
        .collect::<Vec<_>>()
        .join(", ")
}
