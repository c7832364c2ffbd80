//! The vocabulary outputs and claims share: which signal, which quantity, which metric. Typed
//! enums with their YAML names, so that a missing arm is a compile error.

use crate::experiment::{InputError, ItemCheck, hint_names};
use crate::signal::indicators::Indicator;
use serde::Deserialize;

/// Which signal an output or claim uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SignalKind {
    /// The analysed pinion y-displacement with noise (docs/model.md §4.8).
    Original,
    /// The paper's residual: faulty + noise₁ − (healthy + noise₂).
    Residual,
}

impl SignalKind {
    /// "original" or "residual".
    pub fn word(self) -> &'static str {
        match self {
            SignalKind::Original => "original",
            SignalKind::Residual => "residual",
        }
    }
}

/// What a trend shows: the value, or the value relative to the healthy case 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Value,
    PercentChange,
    Normalised,
}

impl Quantity {
    /// The one transform figures, tables and claims use: `value` as is; the percentage change
    /// 100 (v − h)/h or the ratio v/h against the healthy value `h` (paper Figs. 23–28). The
    /// relative quantities are undefined (None) when the value or the healthy value is missing or
    /// not finite, the healthy value is zero, or the result is not finite.
    pub fn apply(self, value: f64, healthy: Option<f64>) -> Option<f64> {
        let defined = |r: f64, h: f64| {
            (value.is_finite() && h.is_finite() && h != 0.0 && r.is_finite()).then_some(r)
        };
        match self {
            Quantity::Value => Some(value),
            Quantity::PercentChange => {
                let h = healthy?;
                defined(100.0 * (value - h) / h, h)
            }
            Quantity::Normalised => {
                let h = healthy?;
                defined(value / h, h)
            }
        }
    }

    /// [`apply`](Quantity::apply), NaN where undefined (for plotted series).
    pub fn apply_or_nan(self, value: f64, healthy: Option<f64>) -> f64 {
        self.apply(value, healthy).unwrap_or(f64::NAN)
    }

    /// Lower-case label: "value", "percentage change (%)", "normalised to healthy".
    pub fn label(self) -> &'static str {
        match self {
            Quantity::Value => "value",
            Quantity::PercentChange => "percentage change (%)",
            Quantity::Normalised => "normalised to healthy",
        }
    }
}

/// What a claim or trend measures in each case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// A Table 5 indicator of the chosen signal.
    Indicator(Indicator),
    /// The largest spectral amplitude in the analysis band (docs/model.md §5.2).
    SpectralPeak,
    /// The smallest mesh force of the kept record (docs/model.md P13).
    MinMeshForce,
    /// Minimum, mean and maximum of K_T over a revolution.
    KtMin,
    KtMean,
    KtMax,
    /// The largest relative fall (%) of K_T below the healthy case 0 at the same angle.
    KtMaxDrop,
}

/// The metrics that are not indicators, by YAML name.
const OTHER_METRICS: [(&str, Metric); 6] = [
    ("spectral_peak", Metric::SpectralPeak),
    ("min_mesh_force", Metric::MinMeshForce),
    ("kt_min", Metric::KtMin),
    ("kt_mean", Metric::KtMean),
    ("kt_max", Metric::KtMax),
    ("kt_max_drop", Metric::KtMaxDrop),
];

impl Metric {
    /// The unit suffix its YAML name carries when given as a dimensional value (`peak_m`).
    pub fn unit_suffix(&self) -> Option<&'static str> {
        match self {
            Metric::Indicator(Indicator::Peak) | Metric::Indicator(Indicator::Rms) => Some("_m"),
            Metric::SpectralPeak => Some("_m"),
            Metric::MinMeshForce => Some("_n"),
            Metric::KtMin | Metric::KtMean | Metric::KtMax => Some("_n_per_m"),
            Metric::KtMaxDrop => Some("_percent"),
            Metric::Indicator(_) => None,
        }
    }

    /// The YAML name.
    pub fn name(&self) -> &'static str {
        match self {
            Metric::Indicator(i) => i.name(),
            Metric::SpectralPeak => "spectral_peak",
            Metric::MinMeshForce => "min_mesh_force",
            Metric::KtMin => "kt_min",
            Metric::KtMean => "kt_mean",
            Metric::KtMax => "kt_max",
            Metric::KtMaxDrop => "kt_max_drop",
        }
    }

    /// The label in observed texts: the paper's indicator label, else the YAML name.
    pub fn label(&self) -> &'static str {
        match self {
            Metric::Indicator(i) => i.label(),
            other => other.name(),
        }
    }

    /// The metric with this YAML name.
    pub fn from_name(name: &str) -> Option<Metric> {
        Indicator::from_name(name)
            .map(Metric::Indicator)
            .or_else(|| {
                OTHER_METRICS
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map(|(_, m)| *m)
            })
    }

    /// True when the metric needs a simulated signal.
    pub fn needs_signal(&self) -> bool {
        matches!(
            self,
            Metric::Indicator(_) | Metric::SpectralPeak | Metric::MinMeshForce
        )
    }
}

/// An experiment-level number (not per case). The variant names are the YAML names.
#[allow(clippy::enum_variant_names)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScalarMetric {
    /// Mean number of contact points of the pair, from the contact analysis (paper Table 1).
    ContactRatio,
    /// The closed-form contact ratio (docs/model.md §1.3).
    ContactRatioFormula,
    /// Largest |code − formula| / formula of the Fig. 5 study, in %.
    ContactRatioStudyMaxErrorPercent,
}

fn indicator_names() -> Vec<&'static str> {
    Indicator::ALL.iter().map(|i| i.name()).collect()
}

/// A Table 5 indicator by YAML name.
pub fn indicator(cx: &ItemCheck, name: &str, field: &str) -> Result<Indicator, InputError> {
    Indicator::from_name(name).ok_or_else(|| {
        cx.err(
            field,
            format!("unknown indicator `{name}`"),
            Some(hint_names(name, &indicator_names())),
        )
    })
}

/// A list of indicators (default: the paper's eight).
pub fn indicators(
    cx: &ItemCheck,
    names: &Option<Vec<String>>,
    field: &str,
) -> Result<Vec<Indicator>, InputError> {
    match names {
        None => Ok(Indicator::PAPER.to_vec()),
        Some(list) if list.is_empty() => Err(cx.err(field, "the list is empty", None)),
        Some(list) => {
            cx.list_len(list.len(), field)?;
            list.iter()
                .enumerate()
                .map(|(i, n)| indicator(cx, n, &format!("{field}[{i}]")))
                .collect()
        }
    }
}

/// A metric by YAML name.
pub fn metric(cx: &ItemCheck, name: &str, field: &str) -> Result<Metric, InputError> {
    Metric::from_name(name).ok_or_else(|| {
        let mut valid = indicator_names();
        valid.extend(OTHER_METRICS.iter().map(|(n, _)| *n));
        cx.err(
            field,
            format!("unknown metric `{name}`"),
            Some(hint_names(name, &valid)),
        )
    })
}

/// A non-empty list of metrics.
pub fn metrics(cx: &ItemCheck, names: &[String], field: &str) -> Result<Vec<Metric>, InputError> {
    if names.is_empty() {
        return Err(cx.err(field, "the list of metrics is empty", None));
    }
    cx.list_len(names.len(), field)?;
    names
        .iter()
        .enumerate()
        .map(|(i, n)| metric(cx, n, &format!("{field}[{i}]")))
        .collect()
}

/// Where claims and trends read their numbers from (the analysed data; a fake in tests).
pub trait MetricSource {
    /// Raw value of a metric at a case (None when not available).
    fn value(&self, sweep: usize, case: usize, signal: SignalKind, metric: Metric) -> Option<f64>;
    fn case_count(&self, sweep: usize) -> usize;
    fn x(&self, sweep: usize, case: usize) -> f64;
    /// The healthy case at the same operating point (case 0 outside parameter grids).
    fn reference(&self, _sweep: usize, _case: usize) -> usize {
        0
    }
    fn sweep_id(&self, sweep: usize) -> &str;
    fn cracked_teeth(&self, sweep: usize, case: usize) -> usize;
    /// Number of spectral peaks in a band (Hz) under the experiment's prominence rule.
    fn peak_count(
        &self,
        sweep: usize,
        case: usize,
        signal: SignalKind,
        band: [f64; 2],
    ) -> Option<usize>;
    fn scalar(&self, metric: ScalarMetric) -> Option<f64>;

    /// The metric as quantity `q` under each seed of the noise band (`study::noise_band`);
    /// None where it has none (metrics other than indicators).
    fn noise_values(
        &self,
        _sweep: usize,
        _case: usize,
        _signal: SignalKind,
        _metric: Metric,
        _q: Quantity,
    ) -> Option<Vec<f64>> {
        None
    }

    /// A metric as the requested quantity, relative to the healthy reference of the case (case
    /// 0 of its sweep outside parameter grids) ([`Quantity::apply`]).
    fn quantity(
        &self,
        sweep: usize,
        case: usize,
        signal: SignalKind,
        metric: Metric,
        q: Quantity,
    ) -> Option<f64> {
        let v = self.value(sweep, case, signal, metric)?;
        let healthy = match q {
            Quantity::Value => None,
            _ => self.value(sweep, self.reference(sweep, case), signal, metric),
        };
        q.apply(v, healthy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_rule_for_a_zero_or_missing_healthy_value() {
        assert_eq!(Quantity::PercentChange.apply(3.0, Some(2.0)), Some(50.0));
        assert_eq!(Quantity::Normalised.apply(3.0, Some(2.0)), Some(1.5));
        for q in [Quantity::PercentChange, Quantity::Normalised] {
            assert_eq!(q.apply(3.0, Some(0.0)), None);
            assert_eq!(q.apply(3.0, None), None);
            assert_eq!(q.apply(f64::NAN, Some(1.0)), None);
            assert!(q.apply_or_nan(3.0, Some(0.0)).is_nan());
        }
        assert_eq!(Quantity::Value.apply(3.0, None), Some(3.0));
    }
}
