//! `stiffness_summary`: K_T statistics of every case of some sweeps, against each case's
//! healthy reference.

use super::kind::{Built, Kind, Labels, Meta, table};
use crate::experiment::{InputError, ItemCheck};
use crate::study::error::StudyError;
use crate::study::data::{KT_SAMPLES, StudyData, largest_drop};
use crate::study::metric::Quantity;
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweeps: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessSummary {
    sweeps: Vec<usize>,
}

impl Kind for StiffnessSummary {
    const NAME: &'static str = "stiffness_summary";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    /// The largest drop below healthy (%), `[sweep][case]`.
    type Data = Vec<Vec<f64>>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        Ok(Self {
            sweeps: cx.sweeps(&raw.sweeps, "sweeps")?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.stiffness = true;
        n.stiffness_cases = true;
    }

    fn analyse(&self, d: &StudyData) -> Result<Vec<Vec<f64>>, StudyError> {
        Ok(self
            .sweeps
            .iter()
            .map(|&s| {
                let (row, cases) = (&d.stiffness[s], &d.exp.sweeps[s].cases);
                row.iter()
                    .zip(cases)
                    .map(|(st, case)| largest_drop(&row[case.reference], st))
                    .collect()
            })
            .collect())
    }

    fn build(&self, m: &Meta, d: &StudyData, drops: Vec<Vec<f64>>) -> Result<Built, StudyError> {
        let exp = d.exp;
        let mut t = table(
            m,
            "",
            "Mesh stiffness over one pinion revolution for every case".into(),
            vec![
                "Sweep".into(),
                "Case".into(),
                "Cracked teeth".into(),
                "K_T min (N/m)".into(),
                "K_T mean (N/m)".into(),
                "K_T max (N/m)".into(),
                "Min vs healthy (%)".into(),
                "Largest drop vs healthy (%)".into(),
            ],
        );
        for (&s, drops) in self.sweeps.iter().zip(&drops) {
            for (c, case) in exp.sweeps[s].cases.iter().enumerate() {
                // the healthy case at the case's operating point (case 0 outside grids)
                let healthy = &d.stiffness[s][case.reference];
                let st = &d.stiffness[s][c];
                let drop = drops[c];
                t.rows.push(vec![
                    exp.sweeps[s].id.clone().into(),
                    case.label.clone().into(),
                    (case.cracks.cracked_teeth() as f64).into(),
                    st.curve().min.into(),
                    st.curve().mean.into(),
                    st.curve().max.into(),
                    Quantity::PercentChange
                        .apply_or_nan(st.curve().min, Some(healthy.curve().min))
                        .into(),
                    drop.into(),
                ]);
            }
        }
        t.notes.push(format!(
            "K_T sampled at {KT_SAMPLES} pinion angles per revolution; the drop is the largest relative fall of K_T(φ) below the healthy K_T(φ) at the same angle."
        ));
        Ok(Built {
            figures: Vec::new(),
            tables: vec![t],
        })
    }
}
