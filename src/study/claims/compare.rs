//! `compare`: a metric of one sweep compared with another sweep, case by case.

use super::kind::{ClaimKind, Head, Parsed, Relation, need_metrics, signal, sweep_words, words};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::study::metric::{self, Metric, MetricSource, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    left: String,
    right: String,
    relation: Relation,
    signal: Option<SignalKind>,
    metric: String,
    cases: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Compare {
    pub left: usize,
    pub right: usize,
    pub relation: Relation,
    pub signal: SignalKind,
    pub metric: Metric,
    pub cases: Vec<usize>,
}

impl ClaimKind for Compare {
    const NAME: &'static str = "compare";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let a = cx.sweep(&raw.left, "left")?;
        let b = cx.sweep(&raw.right, "right")?;
        let cases = cx.cases(a, &raw.cases, "cases")?;
        cx.cases(b, &raw.cases, "cases")?;
        let check = Compare {
            left: a,
            right: b,
            relation: raw.relation,
            signal: signal(raw.signal),
            metric: metric::metric(cx, &raw.metric, "metric")?,
            cases,
        };
        let op = match raw.relation {
            Relation::Greater => ">",
            Relation::Less => "<",
        };
        let (a, b) = (sweep_words(cx, check.left), sweep_words(cx, check.right));
        let op = match op {
            ">" => "higher",
            _ => "lower",
        };
        let m = words(check.metric);
        Ok(head.one(check, || format!("{m} {op} in {a} than in {b}")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &[self.metric]);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let mut ok = true;
        let mut parts = Vec::new();
        for &c in &self.cases {
            let a = src.value(self.left, c, self.signal, self.metric)?;
            let b = src.value(self.right, c, self.signal, self.metric)?;
            ok &= self.relation.holds(a, b);
            parts.push(format!(
                "case {c}: {} vs {}",
                format::sig(a, 3),
                format::sig(b, 3)
            ));
        }
        Some((
            format!(
                "{} in {} vs {}: {}",
                self.metric.label(),
                src.sweep_id(self.left),
                src.sweep_id(self.right),
                parts.join("; ")
            ),
            ok,
        ))
    }
}
