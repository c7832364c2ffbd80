//! `condition_trend`: standard gear condition indicators (FM0, FM4, NA4, …) of the original
//! signal over some sweeps (beyond the paper; docs/model.md §5.3).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::signal::condition::{ConditionConfig, ConditionIndicators, condition_indicators_series};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::metric::Quantity;
use crate::study::needs::Needs;
use serde::Deserialize;

/// A standard condition indicator, by YAML name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConditionIndicator {
    Fm0,
    Fm4,
    M6a,
    M8a,
    Na4,
    Na4Star,
    Nb4,
    Er,
    Slf,
    Si,
}

impl ConditionIndicator {
    /// All ten, in the order of the report's columns.
    pub const ALL: [ConditionIndicator; 10] = [
        ConditionIndicator::Fm0,
        ConditionIndicator::Fm4,
        ConditionIndicator::M6a,
        ConditionIndicator::M8a,
        ConditionIndicator::Na4,
        ConditionIndicator::Na4Star,
        ConditionIndicator::Nb4,
        ConditionIndicator::Er,
        ConditionIndicator::Slf,
        ConditionIndicator::Si,
    ];

    /// The report's label ("FM0", "NA4*", …).
    pub fn label(self) -> &'static str {
        match self {
            ConditionIndicator::Fm0 => "FM0",
            ConditionIndicator::Fm4 => "FM4",
            ConditionIndicator::M6a => "M6A",
            ConditionIndicator::M8a => "M8A",
            ConditionIndicator::Na4 => "NA4",
            ConditionIndicator::Na4Star => "NA4*",
            ConditionIndicator::Nb4 => "NB4",
            ConditionIndicator::Er => "ER",
            ConditionIndicator::Slf => "SLF",
            ConditionIndicator::Si => "SI",
        }
    }

    /// Its value in `c`.
    pub fn get(self, c: &ConditionIndicators) -> f64 {
        match self {
            ConditionIndicator::Fm0 => c.fm0,
            ConditionIndicator::Fm4 => c.fm4,
            ConditionIndicator::M6a => c.m6a,
            ConditionIndicator::M8a => c.m8a,
            ConditionIndicator::Na4 => c.na4,
            ConditionIndicator::Na4Star => c.na4_star,
            ConditionIndicator::Nb4 => c.nb4,
            ConditionIndicator::Er => c.er,
            ConditionIndicator::Slf => c.slf,
            ConditionIndicator::Si => c.si,
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweeps: Vec<String>,
    indicators: Option<Vec<ConditionIndicator>>,
    quantity: Quantity,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ConditionTrend {
    sweeps: Vec<usize>,
    indicators: Vec<ConditionIndicator>,
    quantity: Quantity,
}

/// The configuration and, per requested sweep, the indicators of every case.
pub struct Data {
    cfg: ConditionConfig,
    series: Vec<Vec<ConditionIndicators>>,
}

impl Kind for ConditionTrend {
    const NAME: &'static str = "condition_trend";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    type Data = Data;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let sweeps = cx.sweeps(&raw.sweeps, "sweeps")?;
        let teeth = |s: usize| cx.exp.pair_of(s).pinion.teeth;
        for (i, &s) in sweeps.iter().enumerate() {
            cx.one_operating_point(s, &format!("sweeps[{i}]"))?;
            if teeth(s) != teeth(sweeps[0]) {
                return Err(cx.err(
                    &format!("sweeps[{i}]"),
                    format!(
                        "sweep `{}` has a {}-tooth pinion, sweep `{}` a {}-tooth one: the condition series are synchronous to one pinion",
                        raw.sweeps[i], teeth(s), raw.sweeps[0], teeth(sweeps[0])
                    ),
                    Some("one condition_trend per pinion tooth count".into()),
                ));
            }
        }
        let indicators = match raw.indicators {
            None => ConditionIndicator::ALL.to_vec(),
            Some(list) if list.is_empty() => {
                return Err(cx.err("indicators", "the list is empty", None));
            }
            Some(list) => {
                cx.list_len(list.len(), "indicators")?;
                list
            }
        };
        Ok(Self {
            sweeps,
            indicators,
            quantity: raw.quantity,
        })
    }

    fn needs(&self, n: &mut Needs) {
        for &s in &self.sweeps {
            n.keep_sweep(s);
        }
    }

    fn analyse(&self, d: &StudyData) -> Result<Data, StudyError> {
        let exp = d.exp;
        let per_rev = (exp.simulation.sample_rate / exp.operating.shaft_frequency).round() as usize;
        let cfg = ConditionConfig::new(
            exp.pair_of(self.sweeps[0]).pinion.teeth as usize,
            per_rev,
            exp.operating.shaft_frequency,
            exp.analysis.condition_max_frequency,
        )
        .map_err(|e| StudyError::Signal(e.to_string()))?;
        let series = self
            .sweeps
            .iter()
            .map(|&s| {
                let records: Vec<Vec<f64>> = (0..exp.sweeps[s].cases.len())
                    .map(|c| Ok(d.kept(s, c)?.noisy.original.clone()))
                    .collect::<Result<_, StudyError>>()?;
                condition_indicators_series(&records, &records[0], &cfg)
                    .map_err(|e| StudyError::Signal(e.to_string()))
            })
            .collect::<Result<_, _>>()?;
        Ok(Data { cfg, series })
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Data) -> Result<Built, StudyError> {
        let exp = d.exp;
        let quantity = self.quantity;
        let first = &exp.sweeps[self.sweeps[0]];
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Standard gear condition indicators (beyond the paper), {} — {}",
                quantity.label(),
                self.sweeps
                    .iter()
                    .map(|&s| exp.sweeps[s].label.as_str())
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
            &first.x_label,
            match quantity {
                Quantity::Value => "Indicator value",
                Quantity::Normalised => "Normalised to the healthy value",
                Quantity::PercentChange => "Percentage change (%)",
            },
        );
        let mut cols = vec!["Sweep".to_string(), "Case".to_string()];
        cols.extend(self.indicators.iter().map(|n| n.label().to_string()));
        let mut t = table(
            m,
            "",
            "Standard gear condition indicators of the original signal (TSA of the kept revolutions)"
                .into(),
            cols,
        );
        for (&s, series_ci) in self.sweeps.iter().zip(&data.series) {
            let sw = &exp.sweeps[s];
            let xs: Vec<f64> = sw.cases.iter().map(|c| c.x).collect();
            for &n in &self.indicators {
                let h = n.get(&series_ci[0]);
                let ys: Vec<f64> = series_ci
                    .iter()
                    .map(|c| quantity.apply_or_nan(n.get(c), Some(h)))
                    .collect();
                let name = if self.sweeps.len() > 1 {
                    format!("{} ({})", n.label(), sw.id)
                } else {
                    n.label().to_string()
                };
                f.series
                    .push(series(name, SeriesStyle::LineMarkers, xs.clone(), ys));
            }
            for (c, case) in sw.cases.iter().enumerate() {
                let mut row: Vec<Cell> = vec![sw.id.clone().into(), case.label.clone().into()];
                row.extend(
                    self.indicators
                        .iter()
                        .map(|n| Cell::Number(n.get(&series_ci[c]))),
                );
                t.rows.push(row);
            }
        }
        let mut defs = table(
            m,
            "definitions",
            "Definitions of the condition indicators (docs/model.md §5.3)".into(),
            vec!["Quantity".into(), "Definition".into()],
        );
        defs.rows = definition_lines(&data.cfg)
            .into_iter()
            .map(|(k, v)| vec![Cell::Text(k.to_string()), Cell::Text(v)])
            .collect();
        Ok(Built {
            figures: vec![f],
            tables: vec![t, defs],
        })
    }
}

/// Every definition and choice of this module in one line, with its source, filled with the
/// configuration's values: (name, statement) pairs for the report.
fn definition_lines(cfg: &ConditionConfig) -> Vec<(&'static str, String)> {
    let mut lines = signal_lines(cfg);
    lines.extend(indicator_lines(cfg));
    lines
}

/// The definitions of the signals the indicators are computed from (TSA … difference).
fn signal_lines(cfg: &ConditionConfig) -> Vec<(&'static str, String)> {
    let z = cfg.teeth;
    let h = cfg.mesh_harmonics;
    vec![
        (
            "TSA",
            format!(
                "sample-by-sample mean of the record's whole revolutions, N = {} samples per \
                 revolution; a record that is not a whole number of revolutions is rejected \
                 (docs/model.md §5.3)",
                cfg.samples_per_rev
            ),
        ),
        (
            "order spectrum",
            "DFT of one TSA revolution, bin k = shaft order k; amplitude A(k) = 2|X_k|/N, so a \
             cosine of amplitude a gives A = a (docs/model.md §5.2 scaling)"
                .to_string(),
        ),
        (
            "regular",
            format!(
                "TSA restricted to DC, shaft orders 1–{} and the mesh harmonics {z}·h, h = 1…{h} \
                 (orders up to {}) (docs/model.md §5.3; MATLAB tsaregular)",
                cfg.shaft_orders,
                z * h
            ),
        ),
        (
            "residual_ci",
            "TSA − regular; the CI literature's residual, not the paper's faulty − healthy \
             residual (docs/model.md §5.3, §7 P8; MATLAB tsaresidual)"
                .to_string(),
        ),
        (
            "difference",
            format!(
                "residual_ci minus the sidebands {z}·h ± 1…{}, h = 1…{h} (docs/model.md §5.3; MATLAB \
                 tsadifference, NumSidebands = {})",
                cfg.sidebands, cfg.sidebands
            ),
        ),
    ]
}

/// The definitions of the indicators themselves (FM0 … SI).
fn indicator_lines(cfg: &ConditionConfig) -> Vec<(&'static str, String)> {
    let z = cfg.teeth;
    let h = cfg.mesh_harmonics;
    let b = cfg.nb4_half_band;
    vec![
        (
            "FM0",
            format!("(max TSA − min TSA) / Σ_{{h=1}}^{{{h}}} A({z}·h) (docs/model.md §5.3; Stewart 1977)"),
        ),
        (
            "FM4",
            "N Σ(d − d̄)⁴ / [Σ(d − d̄)²]², d = difference signal (docs/model.md §5.3; Stewart 1977)"
                .to_string(),
        ),
        (
            "M6A",
            "N² Σ(d − d̄)⁶ / [Σ(d − d̄)²]³ (docs/model.md §5.3; Martin 1989)".to_string(),
        ),
        (
            "M8A",
            "N³ Σ(d − d̄)⁸ / [Σ(d − d̄)²]⁴, N³ and not the N² of one public code (docs/model.md §5.3; \
             Martin 1989)"
                .to_string(),
        ),
        (
            "NA4",
            "N Σ(r_M − r̄_M)⁴ / {(1/M) Σ_{j=1}^{M} Σ(r_j − r̄_j)²}², r = residual_ci, records \
             ordered by increasing severity, M = 1-based index of the record (docs/model.md §5.3; \
             Zakrajsek, Handschuh & Decker 1994)"
                .to_string(),
        ),
        (
            "NA4*",
            "NA4 with the denominator {Σ(r_h − r̄_h)²}² of the healthy record (docs/model.md §5.3; \
             Decker 2002)"
                .to_string(),
        ),
        (
            "NB4 envelope",
            format!(
                "E = |b + i·H[b]|, b = TSA band-passed to shaft orders {}–{} (mesh order {z} ± \
                 {b}, B = ⌊(Z − 1)/2⌋: the widest band whose neighbouring mesh-harmonic bands \
                 do not overlap), analytic signal by FFT (docs/model.md §5.3; Zakrajsek et al. 1994)",
                z - b,
                z + b
            ),
        ),
        (
            "NB4",
            "NA4 with r replaced by the envelope E: N Σ(E_M − Ē_M)⁴ / {(1/M) Σ_{j=1}^{M} \
             Σ(E_j − Ē_j)²}² (docs/model.md §5.3; Zakrajsek et al. 1994)"
                .to_string(),
        ),
        (
            "ER",
            "RMS(d) / RMS(regular), RMS about the mean (standard deviation, as docs/model.md §5.1), so \
             the DC of the regular signal does not enter (docs/model.md §5.3; Swansson 1980)"
                .to_string(),
        ),
        (
            "SLF",
            format!(
                "[A({}) + A({})] / RMS(TSA), first-order sidebands of the first mesh harmonic, \
                 RMS about the mean (docs/model.md §5.3; MATLAB gearConditionMetrics)",
                z - 1,
                z + 1
            ),
        ),
        (
            "SI",
            format!(
                "[A({}) + A({})] / 2 (docs/model.md §5.3; MATLAB gearConditionMetrics)",
                z - 1,
                z + 1
            ),
        ),
        (
            "degenerate inputs",
            "an indicator whose denominator is zero (e.g. a zero signal) is not a number (n/a); \
             records shorter than one revolution or not whole revolutions are errors"
                .to_string(),
        ),
    ]
}


#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_definition_has_a_line() {
        let cfg = ConditionConfig::paper();
        assert_eq!(definition_lines(&cfg).len(), 17);
    }
}
