//! `versus_healthy`: metrics at some cases relative to their healthy reference (case 0 of the
//! sweep; in a parameter grid, the healthy case at each case's operating point).

use super::kind::{ClaimKind, Head, Parsed, Relation, list, need_metrics, signal, words_list};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::study::metric::{self, Metric, MetricSource, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: Option<SignalKind>,
    metrics: Vec<String>,
    cases: Vec<usize>,
    relation: Relation,
}

#[derive(Debug, Clone, PartialEq)]
pub struct VersusHealthy {
    pub sweep: usize,
    pub signal: SignalKind,
    pub metrics: Vec<Metric>,
    pub cases: Vec<usize>,
    pub relation: Relation,
}

impl ClaimKind for VersusHealthy {
    const NAME: &'static str = "versus_healthy";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let cases = cx.cases(s, &raw.cases, "cases")?;
        let check = VersusHealthy {
            sweep: s,
            signal: signal(raw.signal),
            metrics: metric::metrics(cx, &raw.metrics, "metrics")?,
            cases,
            relation: raw.relation,
        };
        let word = match raw.relation {
            Relation::Greater => "above",
            Relation::Less => "below",
        };
        let metrics = words_list(&check.metrics);
        Ok(head.one(check, || format!("{metrics} {word} their healthy values")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &self.metrics);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let mut ok = true;
        let mut parts = Vec::new();
        for &m in &self.metrics {
            let (mut hs, mut vals) = (Vec::new(), Vec::new());
            for &c in &self.cases {
                let r = src.reference(self.sweep, c);
                hs.push(src.value(self.sweep, r, self.signal, m)?);
                vals.push(src.value(self.sweep, c, self.signal, m)?);
            }
            for (&v, &h) in vals.iter().zip(&hs) {
                ok &= self.relation.holds(v, h);
            }
            // one healthy value when every case shares its reference (always outside grids)
            let healthy = match hs.first() {
                Some(h) if hs.iter().all(|x| x.to_bits() == h.to_bits()) => format::sig(*h, 3),
                _ => format!("[{}]", list(&hs)),
            };
            parts.push(format!(
                "{}: healthy {healthy}, cases {:?}: {}",
                m.label(),
                self.cases,
                list(&vals)
            ));
        }
        Some((parts.join("; "), ok))
    }
}
