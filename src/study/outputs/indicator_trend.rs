//! `indicator_trend`: the Table 5 indicators of a sweep, as values or relative to the healthy
//! case (paper Figs. 23–28, 31, 32).

use super::axes::TrendAxes;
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
    /// A grid axis along the plot (default: the cases' x).
    x: Option<String>,
    /// A second grid axis: one line per value.
    series: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct IndicatorTrend {
    sweep: usize,
    signal: SignalKind,
    quantity: Quantity,
    indicators: Vec<Indicator>,
    axes: TrendAxes,
}

impl Kind for IndicatorTrend {
    const NAME: &'static str = "indicator_trend";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let sweep = cx.sweep(&raw.sweep, "sweep")?;
        Ok(Self {
            sweep,
            axes: TrendAxes::validate(cx, sweep, &raw.x, &raw.series)?,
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
        let axes = self.axes;
        let x_label = axes.x_label(sw);
        let lines = axes.lines(sw);
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Time-domain indicators of the {} signal, {} — {}",
                signal.word(),
                quantity.label(),
                sw.label
            ),
            x_label,
            match quantity {
                Quantity::PercentChange => "Indicators' percentage change (%)",
                Quantity::Normalised => "Normalised to the healthy value",
                Quantity::Value => "Indicator value",
            },
        );
        let mut cols = vec!["Case".to_string(), x_label.to_string()];
        if let Some(s) = axes.series {
            cols.push(sw.axes[s].label.clone());
        }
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
        for line in &lines {
            let xs: Vec<f64> = line.points.iter().map(|p| p.0).collect();
            for &i in &self.indicators {
                let ys: Vec<f64> = line.points.iter().map(|&(_, c)| q(c, i, quantity)).collect();
                let name = match &line.label {
                    Some(l) => format!("{} — {l}", i.label()),
                    None => i.label().to_string(),
                };
                f.series
                    .push(series(name, SeriesStyle::LineMarkers, xs.clone(), ys));
            }
        }
        for (c, case) in sw.cases.iter().enumerate() {
            let mut row: Vec<Cell> = vec![case.label.clone().into(), axes.x_of(sw, c).into()];
            if let Some(s) = axes.series {
                row.push(case.coords[s].into());
            }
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
