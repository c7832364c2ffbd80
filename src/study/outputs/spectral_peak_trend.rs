//! `spectral_peak_trend`: the peak of the spectrum over the cases of some sweeps, with an
//! optional polynomial fit (paper Figs. 41, 42). Over a parameter grid, `x:` and `series:` pick
//! the axes as in `indicator_trend` (one line per value of the series axis).

use super::axes::{Line, TrendAxes};
use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::numerics::{polyfit, polyval, r_squared};
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::metric::{Metric, MetricSource, Quantity, SignalKind};
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweeps: Vec<String>,
    signal: SignalKind,
    quantity: Quantity,
    fit_degree: Option<u32>,
    /// A grid axis along the plot (default: the cases' x), in every sweep.
    x: Option<String>,
    /// A second grid axis: one line per value, in every sweep.
    series: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SpectralPeakTrend {
    sweeps: Vec<usize>,
    signal: SignalKind,
    quantity: Quantity,
    fit_degree: Option<u32>,
    /// The axes of each sweep.
    axes: Vec<TrendAxes>,
}

/// A polynomial fit of a trend: coefficients (highest power first), R², and the fitted curve.
pub struct Fit {
    coefficients: Vec<f64>,
    r2: f64,
    x: Vec<f64>,
    y: Vec<f64>,
}

/// One sweep's trend.
pub struct Trend {
    /// The plotted value of each case (µm for `value`).
    y: Vec<f64>,
    /// The lines of the sweep, each with its fit.
    lines: Vec<(Line, Option<Fit>)>,
}

impl Kind for SpectralPeakTrend {
    const NAME: &'static str = "spectral_peak_trend";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = Vec<Trend>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let ss = cx.sweeps(&raw.sweeps, "sweeps")?;
        let axes: Vec<TrendAxes> = ss
            .iter()
            .map(|&s| TrendAxes::validate(cx, s, &raw.x, &raw.series))
            .collect::<Result<_, _>>()?;
        if let Some(d) = raw.fit_degree {
            cx.degree(d, "fit_degree")?;
            let sweeps = &cx.exp.sweeps;
            let min_points = ss
                .iter()
                .zip(&axes)
                .flat_map(|(&s, a)| a.lines(&sweeps[s]).into_iter().map(|l| l.points.len()))
                .min()
                .unwrap_or(0) as u32;
            if d >= min_points {
                let per_line = if raw.series.is_some() { " per line" } else { "" };
                return Err(cx.err(
                    "fit_degree",
                    format!("a degree-{d} fit needs more than {d} cases{per_line}"),
                    Some(format!("valid range: [1, {}]", min_points.saturating_sub(1))),
                ));
            }
        }
        Ok(Self {
            sweeps: ss,
            signal: raw.signal,
            quantity: raw.quantity,
            fit_degree: raw.fit_degree,
            axes,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.dynamics = true;
        n.spectra = true;
    }

    fn analyse(&self, d: &StudyData) -> Result<Vec<Trend>, StudyError> {
        Ok(self
            .sweeps
            .iter()
            .zip(&self.axes)
            .map(|(&s, axes)| {
                let sw = &d.exp.sweeps[s];
                let y: Vec<f64> = (0..sw.cases.len())
                    .map(|c| {
                        let v = d
                            .quantity(s, c, self.signal, Metric::SpectralPeak, self.quantity)
                            .unwrap_or(f64::NAN);
                        if self.quantity == Quantity::Value {
                            units::to_um(v)
                        } else {
                            v
                        }
                    })
                    .collect();
                let lines = axes
                    .lines(sw)
                    .into_iter()
                    .map(|line| {
                        let xs: Vec<f64> = line.points.iter().map(|p| p.0).collect();
                        let ys: Vec<f64> = line.points.iter().map(|&(_, c)| y[c]).collect();
                        let fit = self.fit_degree.and_then(|deg| fit(&xs, &ys, deg));
                        (line, fit)
                    })
                    .collect();
                Trend { y, lines }
            })
            .collect())
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Vec<Trend>) -> Result<Built, StudyError> {
        let exp = d.exp;
        let (signal, quantity) = (self.signal, self.quantity);
        let first = &exp.sweeps[self.sweeps[0]];
        let several = self.sweeps.len() > 1;
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Peak of the {} spectrum, {}",
                signal.word(),
                quantity.label()
            ),
            self.axes[0].x_label(first),
            match quantity {
                Quantity::PercentChange => "Peak of spectrum percentage change (%)",
                Quantity::Normalised => "Peak of spectrum / healthy",
                Quantity::Value => "Peak of spectrum (µm)",
            },
        );
        let mut cols: Vec<String> = vec!["Sweep".into(), "Case".into(), "x".into()];
        if let Some(s) = self.axes[0].series {
            cols.push(first.axes[s].label.clone());
        }
        cols.extend([
            "Peak amplitude (µm)".into(),
            "Peak frequency (kHz)".into(),
            quantity.label().into(),
        ]);
        let mut t = table(m, "values", "Values behind the figure".into(), cols);
        let mut fits = table(
            m,
            "fit",
            "Polynomial fits of the spectral-peak trend (highest power first)".into(),
            vec!["Sweep".into(), "Coefficients".into(), "R²".into()],
        );
        for ((&s, axes), trend) in self.sweeps.iter().zip(&self.axes).zip(data) {
            let sw = &exp.sweeps[s];
            for (c, case) in sw.cases.iter().enumerate() {
                let (a, fr) = d
                    .spectral_peak(s, c, signal)
                    .unwrap_or((f64::NAN, f64::NAN));
                let mut row: Vec<Cell> = vec![
                    sw.id.clone().into(),
                    case.label.clone().into(),
                    axes.x_of(sw, c).into(),
                ];
                if let Some(a) = axes.series {
                    row.push(case.coords[a].into());
                }
                row.extend([
                    units::to_um(a).into(),
                    units::to_khz(fr).into(),
                    trend.y[c].into(),
                ]);
                t.rows.push(row);
            }
            for (line, fit) in trend.lines {
                let (xs, ys): (Vec<f64>, Vec<f64>) =
                    line.points.iter().map(|&(x, c)| (x, trend.y[c])).unzip();
                let (name, fit_name) = match &line.label {
                    None => (sw.label.clone(), sw.id.clone()),
                    Some(l) if several => (format!("{} — {l}", sw.label), format!("{}, {l}", sw.id)),
                    Some(l) => (l.clone(), format!("{}, {l}", sw.id)),
                };
                f.series
                    .push(series(name, SeriesStyle::LineMarkers, xs, ys));
                if let (Some(deg), Some(fit)) = (self.fit_degree, fit) {
                    f.series.push(series(
                        format!("degree-{deg} fit, {fit_name}"),
                        SeriesStyle::Envelope,
                        fit.x,
                        fit.y,
                    ));
                    fits.rows.push(vec![
                        fit_name.into(),
                        fit.coefficients
                            .iter()
                            .map(|c| format::sig(*c, 5))
                            .collect::<Vec<_>>()
                            .join(", ")
                            .into(),
                        Cell::Text(format::sig(fit.r2, 6)),
                    ]);
                }
            }
        }
        let mut tables = vec![t];
        if !fits.rows.is_empty() {
            tables.push(fits);
        }
        Ok(Built {
            figures: vec![f],
            tables,
        })
    }
}

/// The degree-`deg` polynomial fit of (xs, ys), with its curve over the x range.
fn fit(xs: &[f64], ys: &[f64], deg: u32) -> Option<Fit> {
    let coefficients = polyfit(xs, ys, deg as usize)?;
    let r2 = r_squared(xs, ys, |x| polyval(&coefficients, x));
    let (x0, x1) = (*xs.first()?, *xs.last()?);
    let x: Vec<f64> = (0..=100)
        .map(|i| x0 + (x1 - x0) * i as f64 / 100.0)
        .collect();
    let y = x.iter().map(|&x| polyval(&coefficients, x)).collect();
    Some(Fit {
        coefficients,
        r2,
        x,
        y,
    })
}
