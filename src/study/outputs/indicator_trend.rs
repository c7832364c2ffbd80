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
    /// The sweep (or `sweeps:`, several drawn on the same axes).
    sweep: Option<String>,
    sweeps: Option<Vec<String>>,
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
    /// The sweeps drawn, each with its axes.
    sweeps: Vec<(usize, TrendAxes)>,
    /// Given as `sweeps:` of more than one sweep: series and rows name their sweep.
    overlay: bool,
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
        let ids = match (&raw.sweep, &raw.sweeps) {
            (Some(id), None) => vec![cx.sweep(id, "sweep")?],
            (None, Some(ids)) => cx.sweeps(ids, "sweeps")?,
            (Some(_), Some(_)) => {
                return Err(cx.err(
                    "sweeps",
                    "give `sweep:` or `sweeps:`, not both",
                    Some("`sweeps: [a, b]` draws several sweeps on the same axes".into()),
                ));
            }
            (None, None) => {
                return Err(cx.err(
                    "",
                    "missing field `sweep` (or `sweeps`)",
                    Some("name the sweep whose indicators are drawn".into()),
                ));
            }
        };
        let mut sweeps = Vec::with_capacity(ids.len());
        for (i, &s) in ids.iter().enumerate() {
            let axes = TrendAxes::validate(cx, s, &raw.x, &raw.series)?;
            if let Some(&(s0, a0)) = sweeps.first() {
                same_axes(cx, (s0, a0), (s, axes), i)?;
            }
            sweeps.push((s, axes));
        }
        Ok(Self {
            overlay: sweeps.len() > 1,
            sweeps,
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
        let (signal, quantity) = (self.signal, self.quantity);
        let (s0, axes0) = self.sweeps[0];
        let first = &d.exp.sweeps[s0];
        let x_label = axes0.x_label(first);
        let labels: Vec<&str> = self
            .sweeps
            .iter()
            .map(|&(s, _)| d.exp.sweeps[s].label.as_str())
            .collect();
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Time-domain indicators of the {} signal, {} — {}",
                signal.word(),
                quantity.label(),
                labels.join("; ")
            ),
            x_label,
            match quantity {
                Quantity::PercentChange => "Indicators' percentage change (%)",
                Quantity::Normalised => "Normalised to the healthy value",
                Quantity::Value => "Indicator value",
            },
        );
        let mut cols = vec!["Case".to_string(), x_label.to_string()];
        if self.overlay {
            cols.insert(0, "Sweep".into());
        }
        if let Some(s) = axes0.series {
            cols.push(first.axes[s].label.clone());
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
                labels.join("; ")
            ),
            cols,
        );
        for (k, &(sweep, axes)) in self.sweeps.iter().enumerate() {
            let sw = &d.exp.sweeps[sweep];
            let q = |c: usize, i: Indicator, q: Quantity| {
                d.quantity(sweep, c, signal, Metric::Indicator(i), q)
                    .unwrap_or(f64::NAN)
            };
            // the first sweep solid with markers, the ones drawn over it dashed
            let style = if k == 0 {
                SeriesStyle::LineMarkers
            } else {
                SeriesStyle::Dashed
            };
            for line in &axes.lines(sw) {
                let xs: Vec<f64> = line.points.iter().map(|p| p.0).collect();
                for &i in &self.indicators {
                    let ys: Vec<f64> =
                        line.points.iter().map(|&(_, c)| q(c, i, quantity)).collect();
                    let mut name = i.label().to_string();
                    if self.overlay {
                        name = format!("{name}, {}", sw.label);
                    }
                    if let Some(l) = &line.label {
                        name = format!("{name} — {l}");
                    }
                    f.series.push(series(name, style, xs.clone(), ys));
                }
            }
            for (c, case) in sw.cases.iter().enumerate() {
                let mut row: Vec<Cell> = vec![case.label.clone().into(), axes.x_of(sw, c).into()];
                if self.overlay {
                    row.insert(0, sw.id.clone().into());
                }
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
        }
        Ok(Built {
            figures: vec![f],
            tables: vec![t],
        })
    }
}

/// Sweeps drawn on the same axes must share the x axis (and the series axis): sweep `b`, the
/// `i`-th of the list, against the first, `a`.
fn same_axes(
    cx: &ItemCheck,
    (sa, a): (usize, TrendAxes),
    (sb, b): (usize, TrendAxes),
    i: usize,
) -> Result<(), InputError> {
    let sweeps = &cx.exp.sweeps;
    let (swa, swb) = (&sweeps[sa], &sweeps[sb]);
    let series = |sw: &crate::experiment::Sweep, t: TrendAxes| {
        t.series.map(|s| sw.axes[s].label.clone())
    };
    if a.x_label(swa) != b.x_label(swb) || series(swa, a) != series(swb, b) {
        return Err(cx.err(
            &format!("sweeps[{i}]"),
            format!(
                "sweep `{}` has the x axis \"{}\", but sweep `{}` has \"{}\": they cannot share one plot",
                swb.id,
                b.x_label(swb),
                swa.id,
                a.x_label(swa)
            ),
            Some("draw sweeps of the same x axis together, or give each its own indicator_trend".into()),
        ));
    }
    Ok(())
}
