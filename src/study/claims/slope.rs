//! `slope`: the least-squares slope of a metric is larger in one sweep than in another.

use super::kind::{ClaimKind, Head, Parsed, list, need_metrics, series, signal, sweep_words};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::numerics::polyfit;
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    steeper: String,
    than: String,
    signal: Option<SignalKind>,
    metric: String,
    quantity: Option<Quantity>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Slope {
    pub steeper: usize,
    pub than: usize,
    pub signal: SignalKind,
    pub metric: Metric,
    pub quantity: Quantity,
}

impl ClaimKind for Slope {
    const NAME: &'static str = "slope";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let check = Slope {
            steeper: cx.sweep(&raw.steeper, "steeper")?,
            than: cx.sweep(&raw.than, "than")?,
            signal: signal(raw.signal),
            metric: metric::metric(cx, &raw.metric, "metric")?,
            quantity: raw.quantity.unwrap_or(Quantity::PercentChange),
        };
        let (a, b) = (sweep_words(cx, check.steeper), sweep_words(cx, check.than));
        Ok(head.one(check, || format!("steeper in {a} than in {b}")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &[self.metric]);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let slope = |s: usize| -> Option<(f64, Vec<f64>)> {
            let n = src.case_count(s);
            let y = series(src, s, self.signal, self.metric, self.quantity, 0..=n - 1)?;
            let x: Vec<f64> = (0..n).map(|c| src.x(s, c)).collect();
            Some((polyfit(&x, &y, 1)?[0], y))
        };
        let (a, ya) = slope(self.steeper)?;
        let (b, yb) = slope(self.than)?;
        Some((
            format!(
                "slope {} per unit in {} ({}) vs {} in {} ({})",
                format::sig(a, 3),
                src.sweep_id(self.steeper),
                list(&ya),
                format::sig(b, 3),
                src.sweep_id(self.than),
                list(&yb)
            ),
            a > b,
        ))
    }
}
