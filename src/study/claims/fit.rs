//! `fit`: a polynomial of the given degree fits the metric against the case x with R² ≥ min_r2.

use super::kind::{ClaimKind, Head, Parsed, list, need_metrics, series, signal};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::numerics::{polyfit, polyval, r_squared};
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: Option<SignalKind>,
    metric: String,
    quantity: Option<Quantity>,
    degree: u32,
    min_r2: f64,
    from_case: Option<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub sweep: usize,
    pub signal: SignalKind,
    pub metric: Metric,
    pub quantity: Quantity,
    pub degree: u32,
    pub min_r2: f64,
    pub from_case: usize,
}

impl ClaimKind for Fit {
    const NAME: &'static str = "fit";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let a = cx.case(s, raw.from_case.unwrap_or(0), "from_case")?;
        let n = cx.exp.sweeps[s].cases.len() - a;
        let degree = cx.degree(raw.degree, "degree")?;
        if degree as usize + 1 >= n {
            return Err(cx.err(
                "degree",
                format!("a degree-{degree} fit over {n} cases proves nothing"),
                Some(format!("use a degree below {}", n.saturating_sub(1))),
            ));
        }
        cx.num(raw.min_r2, "min_r2", 0.0, 1.0, false)?;
        let check = Fit {
            sweep: s,
            signal: signal(raw.signal),
            metric: metric::metric(cx, &raw.metric, "metric")?,
            quantity: raw.quantity.unwrap_or(Quantity::PercentChange),
            degree,
            min_r2: raw.min_r2,
            from_case: a,
        };
        let shape = match degree {
            1 => "a straight line".to_string(),
            2 => "a quadratic".to_string(),
            3 => "a cubic".to_string(),
            d => format!("a polynomial of degree {d}"),
        };
        Ok(head.one(check, || format!("{shape} over the cases")))
    }

    fn needs(&self, n: &mut Needs) {
        need_metrics(n, &[self.metric]);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let (sweep, degree, min_r2) = (self.sweep, self.degree, self.min_r2);
        let last = src.case_count(sweep) - 1;
        let y = series(
            src,
            sweep,
            self.signal,
            self.metric,
            self.quantity,
            self.from_case..=last,
        )?;
        let x: Vec<f64> = (self.from_case..=last).map(|c| src.x(sweep, c)).collect();
        let c = polyfit(&x, &y, degree as usize)?;
        let r2 = r_squared(&x, &y, |t| polyval(&c, t));
        let lin = polyfit(&x, &y, 1).map(|l| r_squared(&x, &y, |t| polyval(&l, t)));
        Some((
            format!(
                "degree-{degree} fit R² = {}{} (threshold {min_r2}); values {}",
                format::sig(r2, 4),
                lin.filter(|_| degree != 1)
                    .map(|l| format!(", linear R² = {}", format::sig(l, 4)))
                    .unwrap_or_default(),
                list(&y)
            ),
            r2 >= min_r2,
        ))
    }
}
