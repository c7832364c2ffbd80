//! `ranking`: one metric ranks first (largest or smallest) among candidates.

use super::kind::{ClaimKind, Head, Parsed, need_metrics, signal, words};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

/// Which end of a ranking.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rank {
    Largest,
    Smallest,
}

/// How a ranking aggregates over the cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Aggregate {
    /// The expected metric ranks first in every case of the range.
    EachCase,
    /// The expected metric ranks first by its largest |value| over the range.
    MaxAbs,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: Option<SignalKind>,
    quantity: Option<Quantity>,
    candidates: Vec<String>,
    expected: String,
    rank: Rank,
    aggregate: Option<Aggregate>,
    from_case: Option<usize>,
    to_case: Option<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ranking {
    pub sweep: usize,
    pub signal: SignalKind,
    pub quantity: Quantity,
    pub candidates: Vec<Metric>,
    pub expected: Metric,
    pub rank: Rank,
    pub aggregate: Aggregate,
    pub from_case: usize,
    pub to_case: usize,
}

impl ClaimKind for Ranking {
    const NAME: &'static str = "ranking";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let last = cx.exp.sweeps[s].cases.len() - 1;
        let a = cx.case(s, raw.from_case.unwrap_or(1), "from_case")?;
        let b = cx.case(s, raw.to_case.unwrap_or(last), "to_case")?;
        if b < a {
            return Err(cx.err("to_case", "to_case is before from_case", None));
        }
        let candidates = metric::metrics(cx, &raw.candidates, "candidates")?;
        let expected = metric::metric(cx, &raw.expected, "expected")?;
        if !candidates.contains(&expected) {
            return Err(cx.err(
                "expected",
                format!("`{}` is not among the candidates", raw.expected),
                Some("list it in `candidates`".into()),
            ));
        }
        let word = match raw.rank {
            Rank::Largest => "most",
            Rank::Smallest => "least",
        };
        let check = Ranking {
            sweep: s,
            signal: signal(raw.signal),
            quantity: raw.quantity.unwrap_or(Quantity::PercentChange),
            candidates,
            expected,
            rank: raw.rank,
            aggregate: raw.aggregate.unwrap_or(Aggregate::EachCase),
            from_case: a,
            to_case: b,
        };
        let expected = metric::metric(cx, &raw.expected, "expected").map_or(raw.expected.clone(), |m| words(m).to_string());
        Ok(head.one(check, || format!("{expected} is the {word} sensitive")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &self.candidates);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let (from_case, to_case, quantity) = (self.from_case, self.to_case, self.quantity);
        let scores = |c: usize| -> Option<Vec<f64>> {
            self.candidates
                .iter()
                .map(|&m| src.quantity(self.sweep, c, self.signal, m, quantity))
                .collect()
        };
        let pick = |v: &[f64]| -> usize {
            let mut best = 0;
            for i in 1..v.len() {
                let better = match self.rank {
                    Rank::Largest => v[i] > v[best],
                    Rank::Smallest => v[i] < v[best],
                };
                if better {
                    best = i;
                }
            }
            best
        };
        let want = self.candidates.iter().position(|&m| m == self.expected)?;
        match self.aggregate {
            Aggregate::EachCase => {
                let mut winners = Vec::new();
                let mut ok = true;
                for c in from_case..=to_case {
                    let v = scores(c)?;
                    let w = pick(&v);
                    ok &= w == want;
                    winners.push(format!(
                        "case {c}: {} ({})",
                        self.candidates[w].label(),
                        format::sig(v[w], 3)
                    ));
                }
                Some((format!("first by {quantity:?}: {}", winners.join(", ")), ok))
            }
            Aggregate::MaxAbs => {
                let mut agg = vec![0.0f64; self.candidates.len()];
                for c in from_case..=to_case {
                    for (a, v) in agg.iter_mut().zip(scores(c)?) {
                        *a = a.max(v.abs());
                    }
                }
                let w = pick(&agg);
                let table: Vec<String> = self
                    .candidates
                    .iter()
                    .zip(&agg)
                    .map(|(m, a)| format!("{} {}", m.label(), format::sig(*a, 3)))
                    .collect();
                Some((
                    format!(
                        "max |{quantity:?}| over cases {from_case}–{to_case}: {}; first: {}",
                        table.join(", "),
                        self.candidates[w].label()
                    ),
                    w == want,
                ))
            }
        }
    }
}
