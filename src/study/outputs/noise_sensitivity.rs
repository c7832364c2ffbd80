//! `noise_sensitivity`: the indicators of a sweep over several noise seeds, and the first case
//! that stands out of the noise (beyond the paper; docs/model.md P18).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::signal::indicators::{self, Indicator};
use crate::signal::noise;
use crate::study::error::StudyError;
use crate::study::data::{StudyData, case_indicators, noise_case_key};
use crate::study::metric::{self, Quantity, SignalKind};
use crate::study::noise_band::SeedDraw;
use crate::study::needs::Needs;
use rayon::prelude::*;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: SignalKind,
    quantity: Quantity,
    seeds: u32,
    indicators: Option<Vec<String>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct NoiseSensitivity {
    sweep: usize,
    signal: SignalKind,
    quantity: Quantity,
    seeds: u32,
    indicators: Vec<Indicator>,
}

/// `x[k][c][i]`: seed k, case c, indicator i.
type PerSeed = Vec<Vec<Vec<f64>>>;

/// (mean, min, max) over the seeds of one case and indicator.
type Band = (f64, f64, f64);

/// The noise study of a sweep.
pub struct Data {
    /// The plotted quantity: mean, min, max over the seeds, `[indicator][case]`.
    plotted: Vec<Vec<Band>>,
    /// The raw values over the seeds, `[indicator][case]`.
    raw: Vec<Vec<Band>>,
    /// Per indicator: the first case whose raw values all lie outside the healthy band.
    first_apart: Vec<Option<usize>>,
}

/// (mean, min, max) of the finite values of `v[k][c][i]` over k.
fn band_of(v: &PerSeed, c: usize, i: usize) -> Band {
    let v: Vec<f64> = v
        .iter()
        .map(|s| s[c][i])
        .filter(|v| v.is_finite())
        .collect();
    let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (mean, lo, hi)
}

impl NoiseSensitivity {
    /// The chosen indicators of a case (NaN where undefined).
    fn pick(&self, ind: Option<&indicators::Indicators>) -> Vec<f64> {
        self.indicators
            .iter()
            .map(|i| ind.map(|v| i.get(v)).unwrap_or(f64::NAN))
            .collect()
    }

    /// The claims' noise band draws of this sweep and signal under seeds 0 … seeds − 1, where
    /// they are this output's computation: every case against case 0, at the experiment's seed
    /// and finite SNR. Then both read one draw per seed.
    fn shared_draws(&self, d: &StudyData) -> Option<Vec<std::sync::Arc<SeedDraw>>> {
        let exp = d.exp;
        let sim = &exp.simulation;
        let same = (0..exp.sweeps[self.sweep].cases.len()).all(|c| {
            let own = exp.simulation_of(self.sweep, c);
            exp.sweeps[self.sweep].cases[c].reference == 0
                && own.seed == sim.seed
                && own.snr_db.to_bits() == sim.snr_db.to_bits()
        });
        if !(same && sim.snr_db.is_finite()) {
            return None;
        }
        let kept = |case: usize| d.kept(self.sweep, case).ok();
        d.noise_band
            .draws(exp, &kept, self.sweep, self.signal, u64::from(self.seeds))
    }

    /// `raw[k][c][i]`: indicator i of case c with noise seed k, drawn here; as
    /// `case_indicators`: case 0 against its own RMS, the others against case 0's, whose
    /// moments are computed once.
    fn own_draws(&self, d: &StudyData) -> Result<PerSeed, StudyError> {
        let exp = d.exp;
        let (sweep, signal) = (self.sweep, self.signal);
        let snr = exp.simulation.snr_db;
        let base_seed = exp.simulation.seed;
        let cleans: Vec<&[f64]> = (0..exp.sweeps[sweep].cases.len())
            .map(|c| Ok(d.kept(sweep, c)?.clean.as_slice()))
            .collect::<Result<_, StudyError>>()?;
        let healthy = noise::HealthySignal::new(cleans[0], snr)
            .map_err(|e| StudyError::Signal(e.to_string()))?;
        let which = match signal {
            SignalKind::Original => noise::NoisySignal::Original,
            SignalKind::Residual => noise::NoisySignal::Residual,
        };
        // σ of each case's own noise, the same under every seed
        let sigmas: Vec<f64> = cleans
            .iter()
            .map(|x| noise::noise_sigma(x, snr).map_err(|e| StudyError::Signal(e.to_string())))
            .collect::<Result<_, _>>()?;
        (0..self.seeds as u64)
            .into_par_iter()
            .map(|k| -> Result<Vec<Vec<f64>>, StudyError> {
                let seed = base_seed.wrapping_add(k);
                let mut x = Vec::new();
                let mut reference: Option<indicators::Reference> = None;
                cleans
                    .iter()
                    .enumerate()
                    .map(|(c, clean)| {
                        let key = noise_case_key(sweep, c);
                        let sigma = sigmas[c];
                        noise::noisy_signal_with_sigma(
                            clean, sigma, &healthy, seed, key, which, &mut x,
                        )
                        .map_err(|e| StudyError::Signal(e.to_string()))?;
                        let r = reference.get_or_insert_with(|| indicators::Reference::new(&x));
                        Ok(self.pick(case_indicators(&x, r, c == 0).as_ref()))
                    })
                    .collect()
            })
            .collect()
    }
}

impl Kind for NoiseSensitivity {
    const NAME: &'static str = "noise_sensitivity";
    const LABELS: Labels = Labels::Figure;
    type Raw = Raw;
    type Data = Data;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let sweep = cx.sweep(&raw.sweep, "sweep")?;
        cx.one_operating_point(sweep, "sweep")?;
        let seeds = cx.int(raw.seeds, "seeds", 2, 1000, "")?;
        Ok(Self {
            sweep,
            signal: raw.signal,
            quantity: raw.quantity,
            seeds,
            indicators: metric::indicators(cx, &raw.indicators, "indicators")?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.keep_sweep(self.sweep);
    }

    fn analyse(&self, d: &StudyData) -> Result<Data, StudyError> {
        let exp = d.exp;
        let sweep = self.sweep;
        let raw: PerSeed = match self.shared_draws(d) {
            Some(draws) => draws
                .iter()
                .map(|cases| {
                    cases
                        .iter()
                        .map(|ind| self.pick(ind.as_ref()))
                        .collect()
                })
                .collect(),
            None => self.own_draws(d)?,
        };
        // the plotted quantity, each seed against its own healthy case (docs/model.md P18)
        let values: PerSeed = raw
            .iter()
            .map(|seed| {
                seed.iter()
                    .map(|case| {
                        case.iter()
                            .zip(&seed[0])
                            .map(|(&x, &h0)| self.quantity.apply_or_nan(x, Some(h0)))
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let cases = exp.sweeps[sweep].cases.len();
        let per = |v: &PerSeed| -> Vec<Vec<Band>> {
            (0..self.indicators.len())
                .map(|i| (0..cases).map(|c| band_of(v, c, i)).collect())
                .collect()
        };
        let (plotted, raw) = (per(&values), per(&raw));
        // which changes stand out of the noise: the first case whose band of raw values clears
        // the healthy band (percentage changes cannot tell: each seed's healthy case is 0 %)
        let first_apart = raw
            .iter()
            .map(|bands| {
                let (_, h_lo, h_hi) = bands[0];
                (1..cases).find(|&c| {
                    let (_, lo, hi) = bands[c];
                    lo > h_hi || hi < h_lo
                })
            })
            .collect();
        Ok(Data {
            plotted,
            raw,
            first_apart,
        })
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Data) -> Result<Built, StudyError> {
        let exp = d.exp;
        let sw = &exp.sweeps[self.sweep];
        let (seeds, quantity) = (self.seeds, self.quantity);
        let base_seed = exp.simulation.seed;
        let xs: Vec<f64> = sw.cases.iter().map(|c| c.x).collect();
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Noise sensitivity: {} signal indicators over {seeds} noise seeds — {}",
                self.signal.word(),
                sw.label
            ),
            &sw.x_label,
            match quantity {
                Quantity::PercentChange => "Indicators' percentage change (%)",
                Quantity::Normalised => "Normalised to the healthy value",
                Quantity::Value => "Indicator value",
            },
        );
        let mut cols = vec!["Case".to_string()];
        for i in &self.indicators {
            for s in ["mean", "min", "max"] {
                cols.push(format!("{} {s}", i.label()));
            }
        }
        let mut t = table(
            m,
            "",
            format!("Spread over {seeds} noise seeds ({})", quantity.label()),
            cols,
        );
        for (ind, s) in self.indicators.iter().zip(&data.plotted) {
            for (what, style, pick) in [
                ("mean", SeriesStyle::LineMarkers, 0),
                ("min", SeriesStyle::Envelope, 1),
                ("max", SeriesStyle::Envelope, 2),
            ] {
                let y = s
                    .iter()
                    .map(|v| [v.0, v.1, v.2][pick])
                    .collect();
                f.series.push(series(
                    format!("{} {what}", ind.label()),
                    style,
                    xs.clone(),
                    y,
                ));
            }
        }
        for (c, case) in sw.cases.iter().enumerate() {
            let mut row: Vec<Cell> = vec![case.label.clone().into()];
            for s in &data.plotted {
                let (mean, lo, hi) = s[c];
                row.extend([Cell::Number(mean), Cell::Number(lo), Cell::Number(hi)]);
            }
            t.rows.push(row);
        }
        f.notes.push(format!(
            "Seeds {base_seed} … {}: seed k re-draws both noise realisations of every case (docs/model.md P18). Dashed lines: min and max over the seeds.",
            base_seed.wrapping_add(seeds as u64 - 1)
        ));
        let mut sep = table(
            m,
            "separation",
            format!("First case that stands out of the noise over all {seeds} seeds"),
            vec![
                "Indicator".into(),
                "Healthy values over the seeds (min … max)".into(),
                "First case whose values all lie outside that band".into(),
                "Its values (min … max)".into(),
            ],
        );
        let band = |(_, lo, hi): Band| format!("{} … {}", format::num(lo), format::num(hi));
        for ((ind, raw), first) in self.indicators.iter().zip(&data.raw).zip(&data.first_apart) {
            sep.rows.push(vec![
                ind.label().into(),
                band(raw[0]).into(),
                match first {
                    Some(c) => sw.cases[*c].label.clone().into(),
                    None => "none".into(),
                },
                match first {
                    Some(c) => band(raw[*c]).into(),
                    None => "—".into(),
                },
            ]);
        }
        Ok(Built {
            figures: vec![f],
            tables: vec![t, sep],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::indicators::Indicator;
    use crate::study::{Compute, Shard, analyse, plan::Plan};

    /// The indicators of every seed and case as bits (NaN compares equal to NaN).
    fn bits(v: &PerSeed) -> Vec<Vec<Vec<u64>>> {
        v.iter()
            .map(|s| s.iter().map(|c| c.iter().map(|x| x.to_bits()).collect()).collect())
            .collect()
    }

    #[test]
    fn the_shared_band_draws_are_this_outputs_own_computation() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let exp = crate::experiment::load_text(
            &root.join("experiments/noise-sensitivity-shared.yaml"),
            "title: t\nbase: base/paper.yaml\nsimulation: {sample_rate_hz: 268200.0}\nsweeps:\n  - id: clp\n    single_crack: {tooth: 1, clp_percent: [0, 20, 40]}\noutputs:\n  - {kind: noise_sensitivity, id: n, sweep: clp, signal: residual, quantity: percent_change, seeds: 3, indicators: [rms, ku]}\n",
        )
        .unwrap();
        let plan = Plan::new(&exp).unwrap();
        let cx = Compute {
            shard: Shard::ALL,
            cache: None,
            tick: &|| {},
        };
        let (data, _) = analyse(&exp, &plan, cx).unwrap();
        for signal in [SignalKind::Original, SignalKind::Residual] {
            let ns = NoiseSensitivity {
                sweep: 0,
                signal,
                quantity: Quantity::PercentChange,
                seeds: 3,
                indicators: vec![Indicator::Rms, Indicator::Ku, Indicator::Peak],
            };
            let shared: PerSeed = ns
                .shared_draws(&data)
                .expect("a crack-only sweep at the experiment's seed shares the band")
                .iter()
                .map(|cases| cases.iter().map(|i| ns.pick(i.as_ref())).collect())
                .collect();
            let own = ns.own_draws(&data).unwrap();
            assert_eq!(own.len(), 3);
            assert_eq!(bits(&shared), bits(&own), "{signal:?}");
            // the seeds differ, so equal draws are not trivially equal
            assert_ne!(bits(&own)[0], bits(&own)[1]);
        }
    }
}
