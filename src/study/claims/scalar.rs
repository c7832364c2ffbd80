//! `scalar`: an experiment-level number (contact ratio …) within a tolerance or below a bound.
//! The number is computed whether or not a figure of it is asked for.

use super::kind::{ClaimKind, Head, Parsed};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::ClaimNumber;
use crate::study::metric::{MetricSource, ScalarMetric};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    metric: ScalarMetric,
    expected: Option<f64>,
    tolerance_percent: Option<f64>,
    at_most: Option<f64>,
}

/// What the number must satisfy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// Within a relative tolerance (fraction) of the expected value.
    Near { expected: f64, tolerance: f64 },
    AtMost(f64),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Scalar {
    pub metric: ScalarMetric,
    pub bound: Bound,
}

impl ClaimKind for Scalar {
    const NAME: &'static str = "scalar";
    const PAPER_VALUE: bool = false;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let tolerance = match raw.tolerance_percent {
            Some(_) => cx.tolerance(raw.tolerance_percent, "tolerance_percent")?,
            None => 0.0,
        };
        let (bound, value) = match (raw.expected, raw.at_most) {
            (Some(e), None) => (
                    Bound::Near {
                        expected: e,
                        tolerance,
                    },
                format!("{e}"),
            ),
            (None, Some(b)) => (Bound::AtMost(b), format!("≤ {b}")),
            _ => {
                return Err(cx.err(
                    "expected",
                    "give either `expected` (with `tolerance_percent`) or `at_most`",
                    None,
                ));
            }
        };
        let check = Scalar {
            metric: raw.metric,
            bound,
        };
        Ok(head.one(check, || value))
    }

    fn needs(&self, n: &mut Needs) {
        match self.metric {
            ScalarMetric::ContactRatio | ScalarMetric::ContactRatioFormula => {
                n.any_contact("metric")
            }
            ScalarMetric::ContactRatioStudyMaxErrorPercent => n.any_ratio_study(),
        }
    }

    fn number(&self, src: &dyn MetricSource) -> Option<ClaimNumber> {
        let Bound::Near { expected, tolerance } = self.bound else {
            return None;
        };
        let v = src.scalar(self.metric)?;
        let (quantity, unit) = match self.metric {
            ScalarMetric::ContactRatio => ("contact ratio", ""),
            ScalarMetric::ContactRatioFormula => ("contact ratio (formula)", ""),
            ScalarMetric::ContactRatioStudyMaxErrorPercent => ("largest error of the study", "%"),
        };
        Some(ClaimNumber {
            quantity: quantity.into(),
            paper: expected,
            ours: v,
            unit: unit.into(),
            deviation_percent: 100.0 * (v - expected) / expected.abs().max(f64::MIN_POSITIVE),
            tolerance_percent: 100.0 * tolerance,
        })
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let v = src.scalar(self.metric)?;
        Some(match self.bound {
            Bound::Near {
                expected: e,
                tolerance: tol,
            } => {
                let dev = (v - e) / e.abs().max(f64::MIN_POSITIVE);
                (
                    format!(
                        "{} ({} vs paper; tolerance ±{} %)",
                        format::sig(v, 5),
                        format::percent(100.0 * dev),
                        format::sig(100.0 * tol, 3)
                    ),
                    dev.abs() <= tol,
                )
            }
            Bound::AtMost(b) => (format!("{} (bound {})", format::sig(v, 4), b), v <= b),
        })
    }
}
