//! `stiffness_methods`: the levels of the mesh stiffness K_T over one pinion revolution by both single-tooth
//! stiffness methods (potential energy, docs/model.md §2; finite elements fitted as paper
//! Table 3, docs/model.md §3.5), healthy and with a crack on tooth #1, and a table of the K_T
//! levels beside ISO 6336-1 method B and literature values quoted in the experiment file.

use super::kind::{Built, Kind, Labels, Meta, table};
use crate::experiment::{InputError, ItemCheck};
use crate::fe::tooth::{FeToothModel, MeshSettings};
use crate::iso6336;
use crate::params::CrackState;
use crate::results::Cell;
use crate::study::data::{KT_SAMPLES, StudyData};
use crate::study::error::StudyError;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;
use std::f64::consts::PI;

/// One row of published K_T levels (N/m), quoted in the experiment file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Literature {
    source: String,
    kt_min_n_per_m: f64,
    kt_mean_n_per_m: f64,
    kt_max_n_per_m: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Vec<f64>,
    literature: Option<Vec<Literature>>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessMethods {
    crack_fractions: Vec<f64>,
    lengths: Vec<f64>,
    literature: Vec<Literature>,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

/// K_T of one method and crack state: samples over one revolution, min, mean, max (N/m).
pub struct Levels {
    method: &'static str,
    clp: f64,
    min: f64,
    mean: f64,
    max: f64,
}

fn levels(method: &'static str, clp: f64, mesh: &crate::stiffness::MeshStiffness) -> Levels {
    let samples: Vec<f64> = (0..KT_SAMPLES)
        .map(|i| mesh.total(2.0 * PI * i as f64 / KT_SAMPLES as f64))
        .collect();
    Levels {
        method,
        clp,
        min: samples.iter().copied().fold(f64::INFINITY, f64::min),
        max: samples.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        mean: samples.iter().sum::<f64>() / KT_SAMPLES as f64,
    }
}

impl Kind for StiffnessMethods {
    const NAME: &'static str = "stiffness_methods";
    const LABELS: Labels = Labels::Table;
    type Raw = Raw;
    /// Every (method, crack state), then the ISO 6336 K_T mean with and without C_M (N/m).
    type Data = (Vec<Levels>, [f64; 2]);

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let fr = cx.crack_fractions(&raw.clp_percent, "clp_percent")?;
        let literature = raw.literature.unwrap_or_default();
        for (i, l) in literature.iter().enumerate() {
            for (name, v) in [
                ("kt_min_n_per_m", l.kt_min_n_per_m),
                ("kt_mean_n_per_m", l.kt_mean_n_per_m),
                ("kt_max_n_per_m", l.kt_max_n_per_m),
            ] {
                cx.num(v, &format!("literature[{i}].{name}"), 0.0, 1e12, true)?;
            }
        }
        let pl = cx.exp.crack_path.path_length;
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            lengths: fr.iter().map(|f| f * pl).collect(),
            crack_fractions: fr,
            literature,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
        n.crack_list("clp_percent", &self.lengths);
    }

    fn analyse(&self, d: &StudyData) -> Result<Self::Data, StudyError> {
        let model = d.model_at(self.sweep)?;
        let exp = d.exp;
        let fe = FeToothModel::new(
            model,
            d.pair_at(self.sweep),
            &exp.crack_path,
            exp.operating.input_torque,
            MeshSettings::converged(),
        );
        let fits = fe.fitted_teeth(&self.lengths)?;
        let points = exp.simulation.stiffness_grid_points;
        let mut cache = crate::stiffness::PairTableCache::new();
        let mut out = Vec::new();
        for (&f, &q) in self.crack_fractions.iter().zip(&self.lengths) {
            let mut state = CrackState::healthy(model.mesh().pinion.teeth);
            state.lengths[0] = q;
            let clp = units::to_percent(f);
            let pem = model.mesh_stiffness(&state, points, &mut cache)?;
            out.push(levels("potential energy", clp, &pem));
            let fitted = model.mesh_stiffness_fitted(&state, points, &mut cache, &fits)?;
            out.push(levels("finite element", clp, &fitted));
        }
        let (iso, _) = iso6336::cross_check(model, d.pair_at(self.sweep))?;
        let b = d.pair_at(self.sweep).face_width;
        Ok((
            out,
            [iso.mesh * b / iso6336::CORRECTION_FACTOR, iso.mesh * b],
        ))
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Self::Data) -> Result<Built, StudyError> {
        let (levels, iso) = data;
        let mut t = table(
            m,
            "",
            format!(
                "K_T levels by method, beside ISO 6336-1 and published potential-energy codes{}",
                d.pair_label(self.sweep)
            ),
            [
                "Source",
                "CLP (%)",
                "K_T min (N/m)",
                "K_T mean (N/m)",
                "K_T max (N/m)",
            ]
            .map(String::from)
            .to_vec(),
        );
        for l in &levels {
            t.rows.push(vec![
                Cell::Text(format!("gearcrack, {}", l.method)),
                l.clp.into(),
                l.min.into(),
                l.mean.into(),
                l.max.into(),
            ]);
        }
        let text = |s: &str| Cell::Text(s.into());
        let dash = || text("—");
        t.rows.push(vec![
            text("ISO 6336-1 method B, c_γα·b (theoretical, C_M = 1)"),
            0.0.into(),
            dash(),
            iso[0].into(),
            dash(),
        ]);
        t.rows.push(vec![
            text("ISO 6336-1 method B, c_γα·b (C_M = 0.8)"),
            0.0.into(),
            dash(),
            iso[1].into(),
            dash(),
        ]);
        for l in &self.literature {
            t.rows.push(vec![
                Cell::Text(format!("literature (quoted, not computed): {}", l.source)),
                0.0.into(),
                l.kt_min_n_per_m.into(),
                l.kt_mean_n_per_m.into(),
                l.kt_max_n_per_m.into(),
            ]);
        }
        t.notes.push(
            "Literature rows: quoted in the experiment file, not gearcrack outputs. FE: \
             docs/model.md §3.5."
                .into(),
        );
        Ok(Built {
            figures: vec![],
            tables: vec![t],
        })
    }
}
