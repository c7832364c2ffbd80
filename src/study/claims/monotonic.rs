//! `monotonic`: the metrics rise (or fall) monotonically over a range of cases.

use super::kind::{ClaimKind, Head, Parsed, need_metrics, noise_step, series, signal, words_list};
use crate::format;
use crate::experiment::{InputError, ItemCheck};
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

/// Direction of a monotonic trend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    Increasing,
    Decreasing,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: Option<SignalKind>,
    metrics: Vec<String>,
    direction: Direction,
    from_case: Option<usize>,
    to_case: Option<usize>,
    tolerance_percent: Option<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Monotonic {
    pub sweep: usize,
    pub signal: SignalKind,
    pub metrics: Vec<Metric>,
    pub direction: Direction,
    pub from_case: usize,
    pub to_case: usize,
    /// A step against the direction by at most this fraction of the previous value is allowed.
    pub tolerance: f64,
}

impl ClaimKind for Monotonic {
    const NAME: &'static str = "monotonic";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let (a, b) = cx.range(s, raw.from_case, raw.to_case)?;
        let word = match raw.direction {
            Direction::Increasing => "rise",
            Direction::Decreasing => "fall",
        };
        let check = Monotonic {
            sweep: s,
            signal: signal(raw.signal),
            metrics: metric::metrics(cx, &raw.metrics, "metrics")?,
            direction: raw.direction,
            from_case: a,
            to_case: b,
            tolerance: cx.tolerance(raw.tolerance_percent, "tolerance_percent")?,
        };
        let metrics = words_list(&check.metrics);
        Ok(head.one(check, || format!("{metrics} {word}")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &self.metrics);
        // the noise band re-draws the noise over the sweep's clean signals
        if self.metrics.iter().any(Metric::needs_signal) {
            n.keep_sweep(self.sweep);
        }
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        // the evidence in short: which metrics follow the trend, and for the others the first
        // step against it and its size (the values are in the table behind the figure)
        let (mut holds, mut against) = (Vec::new(), Vec::new());
        for &m in &self.metrics {
            let v = series(
                src,
                self.sweep,
                self.signal,
                m,
                Quantity::Value,
                self.from_case..=self.to_case,
            )?;
            let bad = self.against(&v).first().copied();
            match bad {
                None => holds.push(m.label().to_string()),
                Some(k) => against.push(format!(
                    "{} (case {} → {}: {})",
                    m.label(),
                    self.from_case + k,
                    self.from_case + k + 1,
                    format::percent(100.0 * (v[k + 1] - v[k]) / v[k].abs().max(f64::MIN_POSITIVE))
                )),
            }
        }
        let mut parts = Vec::new();
        if !against.is_empty() {
            parts.push(format!("a step against the trend: {}", against.join(", ")));
        }
        if !holds.is_empty() {
            parts.push(format!("monotonic: {}", holds.join(", ")));
        }
        Some((parts.join("; "), against.is_empty()))
    }

    /// Within noise when every step against the trend, of every metric, lies inside its noise
    /// band; the evidence lists each step beside its band (in % of the value it starts from).
    fn within_noise(&self, src: &dyn MetricSource) -> Option<String> {
        let mut steps = Vec::new();
        for &m in &self.metrics {
            let range = self.from_case..=self.to_case;
            let v = series(src, self.sweep, self.signal, m, Quantity::Value, range)?;
            for k in self.against(&v) {
                let cases = (self.from_case + k, self.from_case + k + 1);
                let n = noise_step(src, self.sweep, self.signal, m, Quantity::Value, cases)?;
                if !n.within() {
                    return None;
                }
                let pc = |x: f64| 100.0 * x / v[k].abs().max(f64::MIN_POSITIVE);
                steps.push(format!(
                    "{} case {} → {}: {} against ±{} %",
                    m.label(),
                    cases.0,
                    cases.1,
                    format::percent(pc(n.step)),
                    format::sig(pc(n.band), 2)
                ));
            }
        }
        (!steps.is_empty()).then(|| {
            format!(
                "every step against the trend lies inside the noise band (2σ of the step over {} noise seeds): {}",
                crate::study::noise_band::SEEDS,
                steps.join(", ")
            )
        })
    }
}

impl Monotonic {
    /// The steps (index k: case k → k + 1 of the range) that go the wrong way by more than the
    /// tolerance.
    fn against(&self, v: &[f64]) -> Vec<usize> {
        v.windows(2)
            .enumerate()
            .filter(|(_, w)| {
                let allowed = self.tolerance * w[0].abs();
                match self.direction {
                    Direction::Increasing => w[1] < w[0] - allowed,
                    Direction::Decreasing => w[1] > w[0] + allowed,
                }
            })
            .map(|(k, _)| k)
            .collect()
    }
}
