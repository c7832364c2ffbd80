//! `iso_6336_stiffness`: ISO 6336-1 method B single and mesh stiffness beside gearcrack's healthy
//! pitch-point pair stiffness and mean mesh stiffness, per mm of face width.

use super::kind::{Built, Kind, Labels, Meta, table};
use crate::experiment::{InputError, ItemCheck};
use crate::iso6336::{self, IsoRow};
use crate::results::Cell;
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    /// The sweep whose pair and model the output reads (default: the experiment's).
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Iso6336Stiffness {
    sweep: Option<usize>,
}

impl Kind for Iso6336Stiffness {
    const NAME: &'static str = "iso_6336_stiffness";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    type Data = Vec<IsoRow>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
    }

    fn analyse(&self, d: &StudyData) -> Result<Vec<IsoRow>, StudyError> {
        let model = d.model_at(self.sweep)?;
        Ok(iso6336::cross_check(model, d.pair_at(self.sweep))?.1)
    }

    fn build(&self, m: &Meta, d: &StudyData, rows: Vec<IsoRow>) -> Result<Built, StudyError> {
        let mut t = table(
            m,
            "",
            format!(
                "ISO 6336-1 method B tooth stiffness beside gearcrack (healthy pair{})",
                d.pair_label(self.sweep)
            ),
            vec![
                "Quantity".into(),
                "ISO 6336-1 method B".into(),
                "gearcrack".into(),
                "Difference (%)".into(),
            ],
        );
        let value = |r: &IsoRow, v: f64| {
            if r.is_stiffness {
                units::to_n_per_mm_um(v)
            } else {
                v
            }
        };
        for r in &rows {
            t.rows.push(vec![
                r.quantity.into(),
                value(r, r.iso).into(),
                r.gearcrack
                    .map_or(Cell::from("—"), |g| value(r, g).into()),
                r.difference_percent().map_or(Cell::from("—"), Cell::from),
            ]);
        }
        t.notes.push(
            "Stiffnesses in N/(mm·µm) per mm of face width. c'_th = 1/q', q' of ISO 6336-1 method B with each gear's z and x; \
             c' = c'_th·C_M·C_R·C_B with C_M = 0.8; c_gamma_alpha = c'(0.75 epsilon_alpha + 0.25). \
             C_R = 1: gearcrack's gears are solid discs (web as wide as the face). C_B from the basic rack dedendum h_a* + c*. \
             gearcrack: c' ↔ the healthy pair stiffness k_pair(s_P) at the pitch point / L; epsilon_alpha ↔ (s_B − s_A)/p_b; \
             c_gamma_alpha ↔ the mean healthy mesh stiffness K_T / L (paper eqs. (3)–(4)). Difference = (gearcrack − ISO)/ISO."
                .into(),
        );
        Ok(Built {
            figures: Vec::new(),
            tables: vec![t],
        })
    }
}
