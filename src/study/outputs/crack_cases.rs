//! `crack_cases`: the crack cases of a sweep (paper Tables 2, 3, 6, 7).

use super::kind::{Built, Kind, Labels, Meta, table};
use crate::experiment::{InputError, ItemCheck};
use crate::results::Cell;
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct CrackCases {
    sweep: usize,
}

impl Kind for CrackCases {
    const NAME: &'static str = "crack_cases";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        Ok(Self {
            sweep: cx.sweep(&raw.sweep, "sweep")?,
        })
    }

    fn needs(&self, _n: &mut Needs) {}

    fn analyse(&self, _d: &StudyData) -> Result<(), StudyError> {
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let exp = d.exp;
        let sw = &exp.sweeps[self.sweep];
        let teeth: Vec<usize> = (0..exp.pair_of(self.sweep).pinion.teeth as usize)
            .filter(|&n| sw.cases.iter().any(|c| c.cracks.lengths[n] > 0.0))
            .collect();
        // the x column only when it says more than the case number
        let show_x = sw.cases.iter().enumerate().any(|(i, c)| c.x != i as f64);
        let mut cols = vec!["Case".to_string()];
        if show_x {
            cols.push(sw.x_label.clone());
        }
        let single = teeth.len() == 1;
        for &n in &teeth {
            cols.push(format!("CLP at tooth #{} (%)", n + 1));
            if single {
                cols.push(format!("Crack length at #{} (mm)", n + 1));
            }
        }
        let mut t = table(m, "", format!("Crack cases — {}", sw.label), cols);
        for case in &sw.cases {
            let mut row: Vec<Cell> = vec![case.label.clone().into()];
            if show_x {
                row.push(case.x.into());
            }
            for &n in &teeth {
                let q = case.cracks.lengths[n];
                let (clp, mm): (Cell, Cell) = if q > 0.0 {
                    (
                        units::to_percent(q / exp.crack_path.path_length).into(),
                        units::to_mm(q).into(),
                    )
                } else {
                    ("".into(), "".into())
                };
                row.push(clp);
                if single {
                    row.push(mm);
                }
            }
            t.rows.push(row);
        }
        Ok(Built {
            figures: Vec::new(),
            tables: vec![t],
        })
    }
}
