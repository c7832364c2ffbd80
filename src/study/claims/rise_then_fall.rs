//! `rise_then_fall`: the metrics first rise and then fall: the maximum lies strictly inside the
//! case range.

use super::kind::{ClaimKind, Head, Parsed, need_metrics, series, signal, words_list};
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
    metrics: Vec<String>,
    from_case: Option<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct RiseThenFall {
    pub sweep: usize,
    pub signal: SignalKind,
    pub metrics: Vec<Metric>,
    pub from_case: usize,
}

impl ClaimKind for RiseThenFall {
    const NAME: &'static str = "rise_then_fall";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let a = cx.case(s, raw.from_case.unwrap_or(0), "from_case")?;
        if cx.exp.sweeps[s].cases.len() - a < 3 {
            return Err(cx.err(
                "from_case",
                "rise-then-fall needs at least three cases",
                None,
            ));
        }
        let check = RiseThenFall {
            sweep: s,
            signal: signal(raw.signal),
            metrics: metric::metrics(cx, &raw.metrics, "metrics")?,
            from_case: a,
        };
        let metrics = words_list(&check.metrics);
        Ok(head.one(check, || format!("{metrics} rise, then fall")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &self.metrics);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let last = src.case_count(self.sweep) - 1;
        let mut ok = true;
        let mut parts = Vec::new();
        for &m in &self.metrics {
            let v = series(
                src,
                self.sweep,
                self.signal,
                m,
                Quantity::Value,
                self.from_case..=last,
            )?;
            let imax = v
                .iter()
                .enumerate()
                .fold(0, |b, (i, x)| if *x > v[b] { i } else { b });
            let inside = imax > 0 && imax < v.len() - 1;
            ok &= inside;
            parts.push(format!(
                "{}: maximum {} at case {}{}",
                m.label(),
                format::sig(v[imax], 3),
                self.from_case + imax,
                if inside {
                    ""
                } else {
                    " (at an end: no rise-then-fall)"
                }
            ));
        }
        Some((parts.join("; "), ok))
    }
}
