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
    /// For a claim that does not hold: the evidence that it fails only by steps inside the
    /// noise band ([`noise_step`]), or None (trend kinds implement it; the others never are
    /// within noise).
    fn within_noise(&self, _src: &dyn MetricSource) -> Option<String> {
        None
    }
}

/// A step of a metric between two cases and its noise band.
pub struct NoiseStep {
    /// The step `b − a` of the reported values.
    pub step: f64,
    /// Twice the standard deviation of the same step over the noise band's seeds.
    pub band: f64,
}

impl NoiseStep {
    /// The rule, one for every claim (docs/model.md §5.4): a step is within noise when it is
    /// smaller than twice the standard deviation of that step over the re-drawn seeds.
    pub fn within(&self) -> bool {
        self.step.abs() < self.band
    }
}

/// The step of metric `m` from case `a` to case `b` and its noise band; None when the metric
/// has no noise band.
pub fn noise_step(
    src: &dyn MetricSource,
    sweep: usize,
    signal: SignalKind,
    m: Metric,
    q: Quantity,
    (a, b): (usize, usize),
) -> Option<NoiseStep> {
    let va = src.noise_values(sweep, a, signal, m, q)?;
    let vb = src.noise_values(sweep, b, signal, m, q)?;
    let sigma = crate::study::noise_band::step_sigma(&va, &vb)?;
    Some(NoiseStep {
        step: src.quantity(sweep, b, signal, m, q)? - src.quantity(sweep, a, signal, m, q)?,
        band: 2.0 * sigma,
    })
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

/// A metric in plain words for the scorecard's "Paper" column: the paper's indicator labels
/// ("RMS", "KU"), the other metrics described.
pub fn words(m: Metric) -> &'static str {
    match m {
        Metric::Indicator(_) => m.label(),
        Metric::SpectralPeak => "the spectral peak",
        Metric::MinMeshForce => "the smallest mesh force",
        Metric::KtMin => "the minimum of K_T",
        Metric::KtMean => "the mean of K_T",
        Metric::KtMax => "the maximum of K_T",
        Metric::KtMaxDrop => "the largest drop of K_T",
    }
}

/// Metrics in plain words: "RMS, KU and SF".
pub fn words_list(ms: &[Metric]) -> String {
    let w: Vec<&str> = ms.iter().map(|m| words(*m)).collect();
    match w.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        Some((last, _)) => last.to_string(),
        None => String::new(),
    }
}

/// A sweep in plain words: its label up to the first colon ("Scenario 2"), or the whole label.
pub fn sweep_words(cx: &ItemCheck, sweep: usize) -> String {
    let label = &cx.exp.sweeps[sweep].label;
    label.split(':').next().unwrap_or(label).trim().to_string()
}
