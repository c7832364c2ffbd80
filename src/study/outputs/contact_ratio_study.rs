//! `contact_ratio_study`: contact ratio from the contact analysis and from the formula for
//! every pair of the study (paper Fig. 5).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::contact::Fig5Cases;
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

/// The most angle steps of the contact searches of one study, summed over its pairs at ε = 1
/// (docs/experiments.md, "Limits"): the paper's 27 cases take 6.75·10⁵.
pub const MAX_STUDY_STEPS: f64 = 2e7;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    pinion_teeth: Vec<u32>,
    gear_ratios: Vec<u32>,
    step_margin: Option<f64>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ContactRatioStudy {
    cases: Fig5Cases,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

impl Kind for ContactRatioStudy {
    const NAME: &'static str = "contact_ratio_study";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    /// The study is shared with the scalar claims: it lives in [`StudyData`].
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        if raw.pinion_teeth.is_empty() || raw.gear_ratios.is_empty() {
            return Err(cx.err(
                "pinion_teeth",
                "pinion_teeth and gear_ratios must not be empty",
                None,
            ));
        }
        cx.list_len(raw.pinion_teeth.len(), "pinion_teeth")?;
        cx.list_len(raw.gear_ratios.len(), "gear_ratios")?;
        for (k, &zp) in raw.pinion_teeth.iter().enumerate() {
            cx.int(zp, &format!("pinion_teeth[{k}]"), 5, 1000, "")?;
        }
        for (k, &u) in raw.gear_ratios.iter().enumerate() {
            cx.int(u, &format!("gear_ratios[{k}]"), 1, 50, "")?;
        }
        let mut cases = Fig5Cases::paper();
        cases.pinion_teeth = raw.pinion_teeth;
        cases.gear_ratios = raw.gear_ratios;
        if let Some(m) = raw.step_margin {
            cases.step_margin = cx.num(m, "step_margin", 1.0, 100.0, false)?;
        }
        // every pair is searched at step_margin · Z_p / (0.002 ε) steps per revolution, ε ≥ 1
        // (docs/model.md N10): the whole study is bounded in time
        let teeth: f64 = cases.pinion_teeth.iter().map(|&z| f64::from(z)).sum();
        let steps = teeth * cases.gear_ratios.len() as f64 * cases.step_margin
            / crate::contact::PAPER_RELATIVE_ERROR_BOUND;
        if steps > MAX_STUDY_STEPS {
            return Err(cx.err(
                "pinion_teeth",
                format!(
                    "the study searches up to {steps:.3e} angle steps over all its pairs, more than the {MAX_STUDY_STEPS:e} one study may take"
                ),
                Some("use fewer or smaller pinions, fewer gear ratios or a smaller step_margin (the paper's 27 cases take 6.75e5)".into()),
            ));
        }
        Ok(Self {
            cases,
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.ratio_studies.push((n.sweep, self.cases.clone()));
    }

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let cases = &self.cases;
        let study = d.ratio_study(self.sweep, cases)?;
        let mut f = figure(
            m,
            FigureKind::Chart,
            "Contact ratio against gear ratio: formula (Eq.) and contact analysis (Code)".into(),
            "Gear ratio",
            "Contact ratio",
        );
        f.x_range = Some([
            0.0,
            10.0f64.max(*cases.gear_ratios.iter().max().unwrap_or(&9) as f64 + 1.0),
        ]);
        for &p in &cases.pinion_teeth {
            let c: Vec<_> = study.cases.iter().filter(|c| c.pinion_teeth == p).collect();
            let x: Vec<f64> = c.iter().map(|c| c.gear_ratio).collect();
            f.series.push(series(
                format!("Eq. (Zp = {p})"),
                SeriesStyle::Line,
                x.clone(),
                c.iter().map(|c| c.formula).collect(),
            ));
            f.series.push(series(
                format!("Code (Zp = {p})"),
                SeriesStyle::Markers,
                x,
                c.iter().map(|c| c.code).collect(),
            ));
        }
        let mut t = table(
            m,
            "",
            "Contact ratio of every case".into(),
            vec![
                "Zp".into(),
                "Zg".into(),
                "Gear ratio".into(),
                "Angle steps".into(),
                "Code".into(),
                "Eq.".into(),
                "Relative error (%)".into(),
            ],
        );
        for c in &study.cases {
            t.rows.push(vec![
                Cell::Number(c.pinion_teeth as f64),
                Cell::Number(c.gear_teeth as f64),
                Cell::Number(c.gear_ratio),
                Cell::Number(c.steps as f64),
                Cell::Text(format::sig(c.code, 6)),
                Cell::Text(format::sig(c.formula, 6)),
                Cell::Number(units::to_percent(c.relative_error)),
            ]);
        }
        let max = units::to_percent(study.max_relative_error());
        t.notes.push(format!(
            "Largest relative error {} % (paper: below 0.2 %). Steps per revolution: the minimum that keeps the counting error Z_p/N below the bound (docs/model.md N10), times {}.",
            format::sig(max, 3),
            format::num(cases.step_margin)
        ));
        Ok(Built {
            figures: vec![f],
            tables: vec![t],
        })
    }
}
