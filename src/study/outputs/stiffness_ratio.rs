//! `stiffness_ratio`: single-tooth stiffness ratio against angle ratio, with polynomial fits
//! (paper Fig. 11, docs/model.md §2.8).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::numerics::{polyfit, polyval, r_squared};
use crate::params::AngleRatio;
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::stiffness::StiffnessRatioCurve;
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

/// Normalisation of the stiffness ratio (docs/model.md §2.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RatioNormalisation {
    /// K_i / K_max of the healthy tooth.
    Healthy,
    /// K_i / K_max of the same crack state.
    Own,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Vec<f64>,
    positions: Option<u32>,
    fit_degree: Option<u32>,
    normalise: Option<RatioNormalisation>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessRatio {
    crack_fractions: Vec<f64>,
    /// The crack length of each fraction (m).
    lengths: Vec<f64>,
    positions: u32,
    fit_degree: u32,
    normalise: RatioNormalisation,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

/// One crack state's curve, its SR values and their fit.
pub struct Curve {
    fraction: f64,
    curve: StiffnessRatioCurve,
    sr: Vec<f64>,
    /// Coefficients (highest power first), R², and the fitted SR at AR = 0, 0.01, …, 1.
    fit: Option<(Vec<f64>, f64, Vec<f64>)>,
}

/// The angle ratios at which a fit is drawn.
fn fit_ar() -> Vec<f64> {
    (0..=100).map(|i| i as f64 / 100.0).collect()
}

impl Kind for StiffnessRatio {
    const NAME: &'static str = "stiffness_ratio";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = Vec<Curve>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let fr = cx.crack_fractions(&raw.clp_percent, "clp_percent")?;
        let n = cx.int(raw.positions.unwrap_or(9), "positions", 2, 1000, "")?;
        let d = raw.fit_degree.unwrap_or(6);
        if d >= n || d > 12 {
            return Err(cx.err(
                "fit_degree",
                format!("a degree-{d} fit needs more than {d} positions and at most degree 12"),
                Some(format!("valid range: [0, {}]", (n - 1).min(12))),
            ));
        }
        let pl = cx.exp.crack_path.path_length;
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            lengths: fr.iter().map(|f| f * pl).collect(),
            crack_fractions: fr,
            positions: n,
            fit_degree: d,
            normalise: raw.normalise.unwrap_or(RatioNormalisation::Healthy),
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
        for (k, &q) in self.lengths.iter().enumerate() {
            n.crack(&format!("clp_percent[{k}]"), q);
        }
    }

    fn analyse(&self, d: &StudyData) -> Result<Vec<Curve>, StudyError> {
        let m = d.model_at(self.sweep)?;
        let ar = d.opts_at(self.sweep).angle_ratio;
        self.crack_fractions
            .iter()
            .zip(&self.lengths)
            .map(|(&fraction, &q)| {
                let curve = m
                    .stiffness_ratio_curve(q, self.positions as usize, ar)
                    .map_err(StudyError::Stiffness)?;
                let sr = match self.normalise {
                    RatioNormalisation::Healthy => curve.sr_healthy.clone(),
                    RatioNormalisation::Own => curve.sr_own.clone(),
                };
                let fit = polyfit(&curve.ar, &sr, self.fit_degree as usize).map(|c| {
                    let r2 = r_squared(&curve.ar, &sr, |x| polyval(&c, x));
                    let fy = fit_ar().iter().map(|&x| polyval(&c, x)).collect();
                    (c, r2, fy)
                });
                Ok(Curve {
                    fraction,
                    curve,
                    sr,
                    fit,
                })
            })
            .collect()
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Vec<Curve>) -> Result<Built, StudyError> {
        let (positions, degree) = (self.positions, self.fit_degree);
        let ar = d.opts_at(self.sweep).angle_ratio;
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Single-tooth stiffness ratio against angle ratio (pinion{})",
                d.pair_label(self.sweep)
            ),
            "AR (θ_i/θ_max)",
            match self.normalise {
                RatioNormalisation::Healthy => "SR (K_i / K_max of the healthy tooth)",
                RatioNormalisation::Own => "SR (K_i / K_max of the same tooth)",
            },
        );
        let mut cols = vec!["CLP (%)".to_string()];
        cols.extend((0..=degree).rev().map(|p| format!("a{p}")));
        cols.push("R²".into());
        let mut coeffs = table(
            m,
            "",
            format!("Degree-{degree} polynomial fits SR(AR), highest power first"),
            cols,
        );
        let mut cols = vec!["CLP (%)".to_string()];
        cols.extend(
            (0..positions).map(|i| format!("AR {}", format::num(i as f64 / (positions - 1) as f64))),
        );
        let mut values = table(
            m,
            "values",
            "Single-tooth stiffness K_i (N/m) at the load positions".into(),
            cols,
        );
        for c in data {
            let clp = units::to_percent(c.fraction);
            let label = format!("CLP {} %", format::num(clp));
            f.series.push(series(
                label.clone(),
                SeriesStyle::Markers,
                c.curve.ar.clone(),
                c.sr.clone(),
            ));
            let mut row: Vec<Cell> = vec![clp.into()];
            if let Some((coef, r2, fy)) = &c.fit {
                f.series.push(series(
                    format!("{label} fit"),
                    SeriesStyle::Companion,
                    fit_ar(),
                    fy.clone(),
                ));
                row.extend(coef.iter().map(|v| Cell::Number(*v)));
                row.push(Cell::Text(format::sig(*r2, 6)));
            }
            coeffs.rows.push(row);
            let mut vrow: Vec<Cell> = vec![clp.into()];
            vrow.extend(c.curve.stiffness.iter().map(|v| Cell::Number(*v)));
            values.rows.push(vrow);
        }
        f.notes.push(format!(
            "Potential-energy single-tooth stiffness (bending, shear, axial, fillet foundation; no Hertz) at {positions} load positions of equal {} angle from the start of the involute to the tip (AR definition `model.angle_ratio`: {}; docs/model.md §2.8). The paper used a SolidWorks FE model here.",
            match ar { AngleRatio::Roll => "roll", AngleRatio::Polar => "polar" },
            match ar { AngleRatio::Roll => "θ = roll angle α1 + α2", AngleRatio::Polar => "θ = polar angle inv(α_r)" },
        ));
        coeffs.notes.push(
            "The degree-6 fit is ill-conditioned (docs/model.md N8): compare fitted values, not coefficients."
                .into(),
        );
        Ok(Built {
            figures: vec![f],
            tables: vec![coeffs, values],
        })
    }
}
