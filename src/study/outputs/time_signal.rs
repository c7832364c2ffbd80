//! `time_signal`: the original or residual signal of one case, with its indicators (paper
//! Figs. 22, 29, 30).

use super::kind::{Built, Kind, Labels, Meta, capitalise, figure, series};
use crate::experiment::{InputError, ItemCheck};
use crate::format::{fixed, paper_sci};
use crate::results::{FigureKind, SeriesStyle};
use crate::signal::indicators::{Indicator, Indicators};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::metric::SignalKind;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    case: usize,
    signal: SignalKind,
}

#[derive(Debug, Clone, PartialEq)]
pub struct TimeSignal {
    sweep: usize,
    case: usize,
    signal: SignalKind,
}

impl Kind for TimeSignal {
    const NAME: &'static str = "time_signal";
    const LABELS: Labels = Labels::Figure;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        Ok(Self {
            sweep: s,
            case: cx.case(s, raw.case, "case")?,
            signal: raw.signal,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.keep_case(self.sweep, self.case, false);
    }

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let exp = d.exp;
        let sw = &exp.sweeps[self.sweep];
        let sc = d.kept(self.sweep, self.case)?;
        let summary = d
            .summary(self.sweep, self.case)
            .ok_or_else(|| StudyError::Internal("case not analysed".into()))?;
        let fs = exp.simulation_of(self.sweep, self.case).sample_rate;
        let y = sc.signal(self.signal);
        let word = capitalise(self.signal.word());
        let mut f = figure(
            m,
            FigureKind::TimeSeries,
            format!("{word} signal — {}, {}", sw.label, sw.cases[self.case].label),
            "Time (s)",
            match self.signal {
                SignalKind::Original => "Y pinion (µm)",
                SignalKind::Residual => "Y pinion R (µm)",
            },
        );
        f.series.push(series(
            format!("{word} signal"),
            SeriesStyle::Line,
            (0..y.len()).map(|i| i as f64 / fs).collect(),
            y.iter().map(|v| units::to_um(*v)).collect(),
        ));
        match &summary.signal(self.signal).indicators {
            Some(ind) => f.notes = indicator_notes(ind),
            None => f
                .notes
                .push("Indicators undefined for this signal (zero RMS).".into()),
        }
        Ok(Built {
            figures: vec![f],
            tables: Vec::new(),
        })
    }
}

/// The eight-indicator lines under a time-signal panel, as the paper prints them (Fig. 22).
fn indicator_notes(ind: &Indicators) -> Vec<String> {
    let g = |i: Indicator| i.get(ind);
    vec![
        format!(
            "Peak = {}   RMS = {}   KU = {}   CF = {}",
            paper_sci(g(Indicator::Peak)),
            paper_sci(g(Indicator::Rms)),
            fixed(g(Indicator::Ku), 2),
            fixed(g(Indicator::Cf), 2)
        ),
        format!(
            "SF = {}   IF = {}   Talaf = {}   Thikat = {}   (CF_std = max|x|/RMS = {})",
            fixed(g(Indicator::Sf), 2),
            fixed(g(Indicator::If), 2),
            fixed(g(Indicator::Talaf), 2),
            fixed(g(Indicator::Thikat), 2),
            fixed(g(Indicator::CfStd), 2)
        ),
    ]
}
