//! `dynamics_summary`: mesh force and response level of every simulated case.

use super::kind::{Built, Kind, Labels, Meta, table};
use crate::experiment::{InputError, ItemCheck};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweeps: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct DynamicsSummary {
    sweeps: Vec<usize>,
}

impl Kind for DynamicsSummary {
    const NAME: &'static str = "dynamics_summary";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        Ok(Self {
            sweeps: cx.sweeps(&raw.sweeps, "sweeps")?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.dynamics = true;
    }

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let exp = d.exp;
        let mut t = table(
            m,
            "",
            "Mesh force and response level of every simulated case".into(),
            vec![
                "Sweep".into(),
                "Case".into(),
                "Min mesh force (N)".into(),
                "Max mesh force (N)".into(),
                "Contact loss (F_m < 0)".into(),
                "Clean RMS (µm)".into(),
                "Clean peak (µm)".into(),
            ],
        );
        for &s in &self.sweeps {
            for (c, case) in exp.sweeps[s].cases.iter().enumerate() {
                let sc = d
                    .summary(s, c)
                    .ok_or_else(|| StudyError::Internal("case not analysed".into()))?;
                t.rows.push(vec![
                    exp.sweeps[s].id.clone().into(),
                    case.label.clone().into(),
                    sc.mesh_force_min.into(),
                    sc.mesh_force_max.into(),
                    if sc.contact_loss { "yes" } else { "no" }.into(),
                    units::to_um(sc.clean_rms).into(),
                    units::to_um(sc.clean_half_range).into(),
                ]);
            }
        }
        t.notes.push("The linear mesh law of the paper has no separation: a negative mesh force is kept and flagged (docs/model.md P13).".into());
        Ok(Built {
            figures: Vec::new(),
            tables: vec![t],
        })
    }
}
