//! `indicator_map`: one indicator over two axes of a parameter grid, as a heat map and its
//! table (rows = the `y` axis, columns = the `x` axis, or one row per case).

use super::axes::value_label;
use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::scenarios::short_num;
use crate::signal::indicators::Indicator;
use crate::study::data::StudyData;
use crate::study::error::StudyError;
use crate::study::metric::{self, Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use serde::Deserialize;

/// How the table lays the cells out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Layout {
    /// Rows = the `y` axis, columns = the `x` axis.
    #[default]
    Matrix,
    /// One row per case: case, x, y, value.
    Long,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: SignalKind,
    indicator: String,
    /// The grid axis along the map's width.
    x: String,
    /// The grid axis along the map's height.
    y: String,
    quantity: Option<Quantity>,
    table: Option<Layout>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct IndicatorMap {
    sweep: usize,
    signal: SignalKind,
    indicator: Indicator,
    x: usize,
    y: usize,
    quantity: Quantity,
    layout: Layout,
    /// `cell[row][column]`: the case at (y value, x value), if the grid has one.
    cells: Vec<Vec<Option<usize>>>,
}

impl Kind for IndicatorMap {
    const NAME: &'static str = "indicator_map";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let sweep = cx.sweep(&raw.sweep, "sweep")?;
        let x = cx.axis(sweep, &raw.x, "x")?;
        let y = cx.axis(sweep, &raw.y, "y")?;
        let sw = &cx.exp.sweeps[sweep];
        if x == y {
            return Err(cx.err(
                "y",
                format!("`{}` is already the x axis", raw.y),
                Some("a map needs two different axes of the grid".into()),
            ));
        }
        let (xs, ys) = (&sw.axes[x].values, &sw.axes[y].values);
        let mut cells: Vec<Vec<Option<usize>>> = vec![vec![None; xs.len()]; ys.len()];
        for (k, c) in sw.cases.iter().enumerate() {
            let col = xs.iter().position(|v| v.to_bits() == c.coords[x].to_bits());
            let row = ys.iter().position(|v| v.to_bits() == c.coords[y].to_bits());
            let (Some(col), Some(row)) = (col, row) else {
                continue;
            };
            if let Some(first) = cells[row][col] {
                let others: Vec<&str> = (0..sw.axes.len())
                    .filter(|&j| j != x && j != y)
                    .map(|j| sw.axes[j].parameter.as_str())
                    .collect();
                return Err(cx.err(
                    "y",
                    format!(
                        "cases {first} ({}) and {k} ({}) fall in the same cell: the grid's other axes ({}) would mix into one map",
                        sw.cases[first].label,
                        c.label,
                        others.join(", ")
                    ),
                    Some("map a grid of these two axes only".into()),
                ));
            }
            cells[row][col] = Some(k);
        }
        Ok(Self {
            sweep,
            signal: raw.signal,
            indicator: metric::indicator(cx, &raw.indicator, "indicator")?,
            x,
            y,
            quantity: raw.quantity.unwrap_or(Quantity::Value),
            layout: raw.table.unwrap_or_default(),
            cells,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.dynamics = true;
    }

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let sw = &d.exp.sweeps[self.sweep];
        let (xa, ya) = (&sw.axes[self.x], &sw.axes[self.y]);
        let (i, quantity) = (self.indicator, self.quantity);
        let value = |c: usize| {
            d.quantity(self.sweep, c, self.signal, Metric::Indicator(i), quantity)
                .unwrap_or(f64::NAN)
        };
        let what = match quantity {
            Quantity::Value => format!("{} of the {} signal", i.label(), self.signal.word()),
            q => format!("{} of the {} signal, {}", i.label(), self.signal.word(), q.label()),
        };
        let mut f = figure(
            m,
            FigureKind::HeatMap,
            format!("{} — {}", super::kind::capitalise(&what), sw.label),
            &xa.label,
            &ya.label,
        );
        // one row of cells per y value: x = the x values, y = the cell values (NaN: no case)
        for (row, &yv) in self.cells.iter().zip(&ya.values) {
            let vals: Vec<f64> = row.iter().map(|c| c.map(value).unwrap_or(f64::NAN)).collect();
            f.series.push(series(
                value_label(&ya.label, yv),
                SeriesStyle::Markers,
                xa.values.clone(),
                vals,
            ));
        }
        f.notes.push(format!("Colour: {what}."));
        let title = format!("Values behind the map: {what} — {}", sw.label);
        let t = match self.layout {
            Layout::Matrix => {
                let mut cols = vec![format!("{} \\ {}", ya.label, xa.label)];
                cols.extend(xa.values.iter().map(|&v| short_num(v)));
                let mut t = table(m, "values", title, cols);
                for (row, &yv) in self.cells.iter().zip(&ya.values) {
                    let mut r: Vec<Cell> = vec![yv.into()];
                    r.extend(row.iter().map(|c| c.map(value).unwrap_or(f64::NAN).into()));
                    t.rows.push(r);
                }
                t
            }
            Layout::Long => {
                let cols = vec![
                    "Case".to_string(),
                    xa.label.clone(),
                    ya.label.clone(),
                    format!("{} {}", i.label(), quantity.label()),
                ];
                let mut t = table(m, "values", title, cols);
                for (k, c) in sw.cases.iter().enumerate() {
                    t.rows.push(vec![
                        c.label.clone().into(),
                        c.coords[self.x].into(),
                        c.coords[self.y].into(),
                        value(k).into(),
                    ]);
                }
                t
            }
        };
        Ok(Built {
            figures: vec![f],
            tables: vec![t],
        })
    }
}
