//! `contact_points`: number of contact points over one pinion revolution and the contact ratio
//! (paper Fig. 4, Table 1).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::{DEFAULT_CONTACT_STEPS, Needs};
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    angle_steps: Option<u32>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ContactPoints {
    angle_steps: u32,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

impl Kind for ContactPoints {
    const NAME: &'static str = "contact_points";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    /// The contact analysis is shared with the scalar claims: it lives in [`StudyData`].
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let steps = raw.angle_steps.unwrap_or(DEFAULT_CONTACT_STEPS);
        cx.int(steps, "angle_steps", 100, 10_000_000, " steps per revolution")?;
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?, angle_steps: steps })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.contact("angle_steps", self.angle_steps);
    }

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let steps = self.angle_steps;
        let a = d.contact(self.sweep, steps)?;
        let r = &a.ratio;
        let mut f = figure(
            m,
            FigureKind::TimeSeries,
            format!(
                "Contact points against pinion rotation, Zp = {}, Zg = {}",
                r.pinion_teeth, r.gear_teeth
            ),
            "Rotation angle (degrees)",
            "Number of contact points",
        );
        f.series.push(series(
            "contact points (code)",
            SeriesStyle::Step,
            a.angles.iter().map(|&x| units::to_deg(x)).collect(),
            a.counts.iter().map(|&c| c as f64).collect(),
        ));
        f.x_range = Some([0.0, 360.0]);
        f.y_range = Some([0.0, 2.5]);
        let runs = a.runs();
        let two = runs.iter().find(|x| x.count == 2 && x.first_step > 0);
        let one = runs.iter().find(|x| x.count == 1 && x.first_step > 0);
        let span = |x: Option<&crate::contact::CountRun>| {
            x.map(|x| format::num(units::to_deg(x.steps as f64 * a.step())))
                .unwrap_or_else(|| "—".into())
        };
        f.notes.push(format!(
            "{} angle steps of {}°; per mesh period: 2 pairs for {}°, 1 pair for {}° (step-resolution).",
            steps,
            format::sig(units::to_deg(a.step()), 3),
            span(two),
            span(one),
        ));
        let mut t = table(
            m,
            "",
            "Contact ratio of the pair".into(),
            vec![
                "Zp".into(),
                "Zg".into(),
                "Code (mean contact points)".into(),
                "Eq. (formula)".into(),
                "Relative error (%)".into(),
                "Discretisation bound (%)".into(),
            ],
        );
        t.rows.push(vec![
            Cell::Number(r.pinion_teeth as f64),
            Cell::Number(r.gear_teeth as f64),
            Cell::Text(format::sig(r.code, 6)),
            Cell::Text(format::sig(r.formula, 6)),
            Cell::Number(units::to_percent(r.relative_error)),
            Cell::Number(units::to_percent(r.error_bound)),
        ]);
        t.notes.push("The paper's Table 1 gives 1.63.".into());
        Ok(Built {
            figures: vec![f],
            tables: vec![t],
        })
    }
}
