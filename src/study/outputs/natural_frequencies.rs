//! `natural_frequencies`: natural frequencies of the linearised model of the healthy pair.

use super::kind::{Built, Kind, Labels, Meta, table};
use crate::dynamics::Mode;
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {}

#[derive(Debug, Clone, PartialEq)]
pub struct NaturalFrequencies;

/// The modes at the mean, minimum and maximum healthy K_T.
pub struct Data {
    mean_kt: f64,
    at_mean: Vec<Mode>,
    at_min: Vec<Mode>,
    at_max: Vec<Mode>,
}

impl Kind for NaturalFrequencies {
    const NAME: &'static str = "natural_frequencies";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    type Data = Data;

    fn validate(_raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        if cx.exp.sweeps.is_empty() {
            return Err(cx.err(
                "",
                "natural frequencies need the healthy case of a sweep",
                Some("define a sweep under `sweeps:`".into()),
            ));
        }
        Ok(Self)
    }

    fn needs(&self, n: &mut Needs) {
        n.stiffness = true;
        n.stiffness_cases = true;
        n.dynamics = true;
    }

    fn analyse(&self, d: &StudyData) -> Result<Data, StudyError> {
        let exp = d.exp;
        let healthy = &d.stiffness[0][0];
        let modes = |k: f64| {
            crate::dynamics::natural_frequencies(
                exp.pair_of(0),
                exp.sweep_operating(0),
                &healthy.mesh.mesh,
                k,
            )
                .map_err(|e| StudyError::Internal(e.to_string()))
        };
        let c = healthy.curve();
        Ok(Data {
            mean_kt: c.mean,
            at_mean: modes(c.mean)?,
            at_min: modes(c.min)?,
            at_max: modes(c.max)?,
        })
    }

    fn build(&self, m: &Meta, _d: &StudyData, data: Data) -> Result<Built, StudyError> {
        let mut t = table(
            m,
            "",
            "Natural frequencies of the linearised model (healthy pair)".into(),
            vec![
                "Mode".into(),
                "Kind".into(),
                format!(
                    "Damped f at mean K_T = {} N/m (Hz)",
                    format::num(data.mean_kt)
                ),
                "Undamped f at min K_T (Hz)".into(),
                "Undamped f at max K_T (Hz)".into(),
                "Damping ratio ζ".into(),
            ],
        );
        let undamped = |modes: &[Mode], i: usize| {
            modes
                .get(i)
                .map(|x| x.undamped_frequency_hz)
                .unwrap_or(f64::NAN)
        };
        for (i, m) in data.at_mean.iter().enumerate() {
            t.rows.push(vec![
                ((i + 1) as f64).into(),
                format!("{:?}", m.kind).into(),
                m.damped_frequency_hz.into(),
                undamped(&data.at_min, i).into(),
                undamped(&data.at_max, i).into(),
                match m.damping_ratio {
                    Some(z) => z.into(),
                    None => "—".into(),
                },
            ]);
        }
        t.notes.push("Eigen-solution of the 12×12 state matrix of eqs. (15)–(20) (corrected, docs/model.md §4.4) at a constant mesh stiffness; friction acts as external forcing (docs/model.md §4.6).".into());
        Ok(Built {
            figures: Vec::new(),
            tables: vec![t],
        })
    }
}
