//! `indicator_trend`: the Table 5 indicators of a sweep, as values or relative to the healthy
//! case (paper Figs. 23–28, 31, 32).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::signal::indicators::Indicator;
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: SignalKind,
    quantity: Quantity,
    indicators: Option<Vec<String>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct IndicatorTrend {
    sweep: usize,
    signal: SignalKind,
    quantity: Quantity,
    indicators: Vec<Indicator>,
}

impl Kind for IndicatorTrend {
    const NAME: &'static str = "indicator_trend";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        Ok(Self {
            sweep: cx.sweep(&raw.sweep, "sweep")?,
            signal: raw.signal,
            quantity: raw.quantity,
            indicators: metric::indicators(cx, &raw.indicators, "indicators")?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.dynamics = true;
    }

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let (sweep, signal, quantity) = (self.sweep, self.signal, self.quantity);
        let sw = &d.exp.sweeps[sweep];
        let xs: Vec<f64> = sw.cases.iter().map(|c| c.x).collect();
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Time-domain indicators of the {} signal, {} — {}",
                signal.word(),
                quantity.label(),
                sw.label
            ),
            &sw.x_label,
            match quantity {
                Quantity::PercentChange => "Indicators' percentage change (%)",
                Quantity::Normalised => "Normalised to the healthy value",
                Quantity::Value => "Indicator value",
            },
        );
        let mut cols = vec!["Case".to_string(), sw.x_label.clone()];
        for i in &self.indicators {
            cols.push(format!("{} value", i.label()));
            if quantity != Quantity::Value {
                cols.push(format!("{} {}", i.label(), quantity.label()));
            }
        }
        let mut t = table(
            m,
            "values",
            format!(
                "Values behind the figure: {} signal — {}",
                signal.word(),
                sw.label
            ),
            cols,
        );
        let q = |c: usize, i: Indicator, q: Quantity| {
            d.quantity(sweep, c, signal, Metric::Indicator(i), q)
                .unwrap_or(f64::NAN)
        };
        for &i in &self.indicators {
            let ys: Vec<f64> = (0..sw.cases.len()).map(|c| q(c, i, quantity)).collect();
            f.series
                .push(series(i.label(), SeriesStyle::LineMarkers, xs.clone(), ys));
        }
        for (c, case) in sw.cases.iter().enumerate() {
            let mut row: Vec<Cell> = vec![case.label.clone().into(), case.x.into()];
            for &i in &self.indicators {
                row.push(q(c, i, Quantity::Value).into());
                if quantity != Quantity::Value {
                    row.push(q(c, i, quantity).into());
                }
            }
            t.rows.push(row);
        }
        Ok(Built {
            figures: vec![f],
            tables: vec![t],
        })
    }
}
