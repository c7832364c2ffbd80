//! `fe_convergence`: h-convergence of the FE single-tooth stiffness at the pitch point (the
//! paper accepted a 2 % change; docs/model.md §3.5).

use super::fe_tooth_stiffness::fe_model;
use super::kind::{Built, Kind, Labels, Meta, table};
use crate::experiment::{InputError, ItemCheck};
use crate::fe::tooth::ConvergenceLevel;
use crate::format;
use crate::results::Cell;
use crate::study::data::StudyData;
use crate::study::error::StudyError;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

/// Element-size factors of the refinement levels; 1 is the mesh the FE stiffness uses.
const FACTORS: [f64; 4] = [2.0, std::f64::consts::SQRT_2, 1.0, std::f64::consts::FRAC_1_SQRT_2];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Option<f64>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FeConvergence {
    fraction: f64,
    length: f64,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

impl Kind for FeConvergence {
    const NAME: &'static str = "fe_convergence";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    type Data = Vec<ConvergenceLevel>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let fr = cx.crack_fractions(&[raw.clp_percent.unwrap_or(0.0)], "clp_percent")?[0];
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            fraction: fr,
            length: fr * cx.exp.crack_path.path_length,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
        n.crack("clp_percent", self.length);
    }

    fn analyse(&self, d: &StudyData) -> Result<Self::Data, StudyError> {
        Ok(fe_model(d, self.sweep)?.convergence(self.length, &FACTORS)?)
    }

    fn build(&self, m: &Meta, _d: &StudyData, data: Self::Data) -> Result<Built, StudyError> {
        let mut t = table(
            m,
            "",
            format!(
                "h-convergence of the FE single-tooth stiffness at the pitch point (CLP {} %)",
                format::num(units::to_percent(self.fraction))
            ),
            [
                "Level",
                "Size factor",
                "DOFs",
                "K load point (N/m)",
                "K centre line (N/m)",
                "Change load point (%)",
                "Change centre line (%)",
            ]
            .map(String::from)
            .to_vec(),
        );
        let mut prev: Option<&ConvergenceLevel> = None;
        for (i, l) in data.iter().enumerate() {
            let change = |a: f64, b: f64| Cell::Number(units::to_percent((a - b) / b));
            let (c1, c2) = match prev {
                Some(p) => (change(l.load_point, p.load_point), change(l.centre_line, p.centre_line)),
                None => (Cell::Text("—".into()), Cell::Text("—".into())),
            };
            t.rows.push(vec![
                Cell::Number(i as f64),
                l.factor.into(),
                Cell::Number(l.dofs as f64),
                l.load_point.into(),
                l.centre_line.into(),
                c1,
                c2,
            ]);
            prev = Some(l);
        }
        t.notes.push(
            "Every element size of the graded mesh scaled by the factor; factor 1 is the mesh the FE \
             stiffness uses (0.02 mm at the load patches, 0.05 mm at the root fillets and along the \
             crack, 0.01 mm at the crack tip, ≤ 0.15 mm in the loaded tooth, ≤ 1 mm in the body). \
             The change is against the previous (coarser) level; the paper accepted 2 %."
                .into(),
        );
        Ok(Built {
            figures: Vec::new(),
            tables: vec![t],
        })
    }
}
