//! `values`: the paper's printed values at one case, within a tolerance; dimensional metrics
//! carry their unit in the name when `quantity` is `value` (`peak_m`, `rms_m`,
//! `spectral_peak_m`, `min_mesh_force_n`). One claim per expected value.

use super::kind::{ClaimKind, Head, Parsed, need_metrics, signal, words};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::ClaimNumber;
use crate::units;
use crate::signal::indicators::Indicator;
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    case: usize,
    signal: Option<SignalKind>,
    quantity: Option<Quantity>,
    expected: BTreeMap<String, f64>,
    tolerance_percent: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Values {
    pub sweep: usize,
    pub case: usize,
    pub signal: SignalKind,
    pub metric: Metric,
    pub quantity: Quantity,
    pub expected: f64,
    /// Relative tolerance (fraction).
    pub tolerance: f64,
}

impl ClaimKind for Values {
    const NAME: &'static str = "values";
    const PAPER_VALUE: bool = false;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let case = cx.case(s, raw.case, "case")?;
        let q = raw.quantity.unwrap_or(Quantity::Value);
        let tol = cx.tolerance(Some(raw.tolerance_percent), "tolerance_percent")?;
        if raw.expected.is_empty() {
            return Err(cx.err(
                "expected",
                "no expected values",
                Some("e.g. `expected: {ku: 34.14, rms_m: 2.82e-7}`".into()),
            ));
        }
        let mut items: Vec<(String, Metric, f64)> = Vec::new();
        for (name, &v) in &raw.expected {
            let field = format!("expected.{name}");
            // dimensional values carry their unit in the name (`peak_m`), ratios do not
            let candidates = [
                name.as_str(),
                name.strip_suffix("_n_per_m").unwrap_or(""),
                name.strip_suffix("_percent").unwrap_or(""),
                name.strip_suffix("_m").unwrap_or(""),
                name.strip_suffix("_n").unwrap_or(""),
            ];
            let Some(metric) = candidates
                .iter()
                .filter(|c| !c.is_empty())
                .find_map(|c| Metric::from_name(c))
            else {
                return Err(metric::metric(cx, name, &field).unwrap_err());
            };
            let suffix = metric.unit_suffix().filter(|_| q == Quantity::Value);
            let want = format!("{}{}", metric.name(), suffix.unwrap_or(""));
            if *name != want {
                return Err(cx.err(
                    &field,
                    format!("`{name}` is not the name of this value"),
                    Some(match suffix {
                        Some(u) => format!(
                            "a dimensional value carries its SI unit: write `{want}` (unit {u})"
                        ),
                        None => format!(
                            "write `{want}`: a {} has no unit",
                            if q == Quantity::Value {
                                "ratio"
                            } else {
                                "relative quantity"
                            }
                        ),
                    }),
                ));
            }
            if !v.is_finite() {
                return Err(cx.err(&field, "the expected value must be a finite number", None));
            }
            items.push((name.clone(), metric, v));
        }
        let order = |m: &Metric| match m {
            Metric::Indicator(i) => Indicator::ALL.iter().position(|x| x == i).unwrap_or(0),
            _ => 100,
        };
        items.sort_by_key(|(_, m, _)| order(m));
        Ok(items
            .into_iter()
            .map(|(name, metric, v)| Parsed {
                id: format!("{}-{}", head.id, metric.name()),
                statement: format!("{} — {}", head.statement, words(metric))
                    .trim()
                    .to_string(),
                paper_value: format!("{name} = {v}"),
                check: Values {
                    sweep: s,
                    case,
                    signal: signal(raw.signal),
                    metric,
                    quantity: q,
                    expected: v,
                    tolerance: tol,
                },
            })
            .collect())
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &[self.metric]);
    }

    fn number(&self, src: &dyn MetricSource) -> Option<ClaimNumber> {
        let v = src.quantity(self.sweep, self.case, self.signal, self.metric, self.quantity)?;
        let e = self.expected;
        // values in metres are shown in µm, as on the figures
        let (scale, unit): (fn(f64) -> f64, &str) =
            match (self.metric.unit_suffix(), self.quantity) {
                (Some("_m"), Quantity::Value) => (units::to_um, "µm"),
                (Some("_percent"), _) | (_, Quantity::PercentChange) => (|x| x, "%"),
                (Some("_n"), Quantity::Value) => (|x| x, "N"),
                (Some("_n_per_m"), Quantity::Value) => (|x| x, "N/m"),
                _ => (|x| x, ""),
            };
        Some(ClaimNumber {
            quantity: self.metric.label().to_string(),
            paper: scale(e),
            ours: scale(v),
            unit: unit.into(),
            deviation_percent: 100.0 * if e != 0.0 { (v - e) / e.abs() } else { v },
            tolerance_percent: 100.0 * self.tolerance,
        })
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let v = src.quantity(self.sweep, self.case, self.signal, self.metric, self.quantity)?;
        let e = self.expected;
        let dev = if e != 0.0 { (v - e) / e.abs() } else { v };
        Some((
            format!(
                "{} = {} ({} vs paper; tolerance ±{} %)",
                self.metric.label(),
                format::sig(v, 3),
                format::percent(100.0 * dev),
                format::sig(100.0 * self.tolerance, 3)
            ),
            dev.abs() <= self.tolerance,
        ))
    }
}
