//! `spectral_peak_trend`: the peak of the spectrum over the cases of some sweeps, with an
//! optional polynomial fit (paper Figs. 41, 42).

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
}

#[derive(Debug, Clone, PartialEq)]
pub struct SpectralPeakTrend {
    sweeps: Vec<usize>,
    signal: SignalKind,
    quantity: Quantity,
    fit_degree: Option<u32>,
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
    fit: Option<Fit>,
}

impl Kind for SpectralPeakTrend {
    const NAME: &'static str = "spectral_peak_trend";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = Vec<Trend>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let ss = cx.sweeps(&raw.sweeps, "sweeps")?;
        if let Some(d) = raw.fit_degree {
            cx.degree(d, "fit_degree")?;
            let sweeps = &cx.exp.sweeps;
            let min_cases = ss.iter().map(|&s| sweeps[s].cases.len()).min().unwrap_or(0) as u32;
            if d >= min_cases {
                return Err(cx.err(
                    "fit_degree",
                    format!("a degree-{d} fit needs more than {d} cases"),
                    Some(format!("valid range: [1, {}]", min_cases.saturating_sub(1))),
                ));
            }
        }
        Ok(Self {
            sweeps: ss,
            signal: raw.signal,
            quantity: raw.quantity,
            fit_degree: raw.fit_degree,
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
            .map(|&s| {
                let sw = &d.exp.sweeps[s];
                let xs: Vec<f64> = sw.cases.iter().map(|c| c.x).collect();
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
                let fit = self.fit_degree.and_then(|deg| {
                    let coefficients = polyfit(&xs, &y, deg as usize)?;
                    let r2 = r_squared(&xs, &y, |x| polyval(&coefficients, x));
                    let (x0, x1) = (xs[0], xs[xs.len() - 1]);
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
                });
                Trend { y, fit }
            })
            .collect())
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Vec<Trend>) -> Result<Built, StudyError> {
        let exp = d.exp;
        let (signal, quantity) = (self.signal, self.quantity);
        let first = &exp.sweeps[self.sweeps[0]];
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Peak of the {} spectrum, {}",
                signal.word(),
                quantity.label()
            ),
            &first.x_label,
            match quantity {
                Quantity::PercentChange => "Peak of spectrum percentage change (%)",
                Quantity::Normalised => "Peak of spectrum / healthy",
                Quantity::Value => "Peak of spectrum (µm)",
            },
        );
        let mut t = table(
            m,
            "values",
            "Values behind the figure".into(),
            vec![
                "Sweep".into(),
                "Case".into(),
                "x".into(),
                "Peak amplitude (µm)".into(),
                "Peak frequency (kHz)".into(),
                quantity.label().into(),
            ],
        );
        let mut fits = table(
            m,
            "fit",
            "Polynomial fits of the spectral-peak trend (highest power first)".into(),
            vec!["Sweep".into(), "Coefficients".into(), "R²".into()],
        );
        for (&s, trend) in self.sweeps.iter().zip(data) {
            let sw = &exp.sweeps[s];
            let xs: Vec<f64> = sw.cases.iter().map(|c| c.x).collect();
            for (c, case) in sw.cases.iter().enumerate() {
                let (a, fr) = d
                    .spectral_peak(s, c, signal)
                    .unwrap_or((f64::NAN, f64::NAN));
                t.rows.push(vec![
                    sw.id.clone().into(),
                    case.label.clone().into(),
                    case.x.into(),
                    units::to_um(a).into(),
                    units::to_khz(fr).into(),
                    trend.y[c].into(),
                ]);
            }
            f.series.push(series(
                sw.label.clone(),
                SeriesStyle::LineMarkers,
                xs,
                trend.y,
            ));
            if let (Some(deg), Some(fit)) = (self.fit_degree, trend.fit) {
                f.series.push(series(
                    format!("degree-{deg} fit, {}", sw.id),
                    SeriesStyle::Envelope,
                    fit.x,
                    fit.y,
                ));
                fits.rows.push(vec![
                    sw.id.clone().into(),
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
