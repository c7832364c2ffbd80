//! `constant`: a metric stays constant within a tolerance over a range of cases.

use super::kind::{ClaimKind, Head, Parsed, list, need_metrics, series, signal, words};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: Option<SignalKind>,
    metric: String,
    from_case: Option<usize>,
    to_case: Option<usize>,
    tolerance_percent: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Constant {
    pub sweep: usize,
    pub signal: SignalKind,
    pub metric: Metric,
    pub from_case: usize,
    pub to_case: usize,
    /// Largest spread (max − min) as a fraction of the mean.
    pub tolerance: f64,
}

impl ClaimKind for Constant {
    const NAME: &'static str = "constant";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let (a, b) = cx.range(s, raw.from_case, raw.to_case)?;
        let check = Constant {
            sweep: s,
            signal: signal(raw.signal),
            metric: metric::metric(cx, &raw.metric, "metric")?,
            from_case: a,
            to_case: b,
            tolerance: cx.tolerance(Some(raw.tolerance_percent), "tolerance_percent")?,
        };
        let metric = words(check.metric);
        Ok(head.one(check, || format!("{metric} stays constant")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &[self.metric]);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let (from_case, to_case) = (self.from_case, self.to_case);
        let v = series(
            src,
            self.sweep,
            self.signal,
            self.metric,
            Quantity::Value,
            from_case..=to_case,
        )?;
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let spread = (hi - lo) / mean.abs().max(f64::MIN_POSITIVE);
        Some((
            format!(
                "{} over cases {from_case}–{to_case}: {}; spread {} % of the mean (tolerance {} %)",
                self.metric.label(),
                list(&v),
                format::sig(100.0 * spread, 3),
                format::sig(100.0 * self.tolerance, 3)
            ),
            spread <= self.tolerance,
        ))
    }
}
