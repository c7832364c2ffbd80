//! `fe_tooth_stiffness`: the pinion's single-tooth stiffness K_i = F/δ_i by the open 2-D
//! finite-element model (both deflection measures) beside the potential-energy model, at the
//! angle-ratio positions of paper Fig. 11 (paper §3, Figs. 8–11; docs/model.md §3.5).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::fe::tooth::{FeToothModel, MeshSettings, ToothComparison};
use crate::format;
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::study::data::StudyData;
use crate::study::error::StudyError;
use crate::study::needs::Needs;
use crate::units;
use rayon::prelude::*;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Vec<f64>,
    positions: Option<u32>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FeToothStiffness {
    crack_fractions: Vec<f64>,
    lengths: Vec<f64>,
    positions: u32,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

/// The FE model of the pair of `sweep` (None: the experiment's), at the converged mesh.
pub fn fe_model(d: &StudyData, sweep: Option<usize>) -> Result<FeToothModel, StudyError> {
    Ok(FeToothModel::new(
        d.model_at(sweep)?,
        d.pair_at(sweep),
        &d.exp.crack_path,
        d.exp.operating.input_torque,
        MeshSettings::converged(),
    ))
}

impl Kind for FeToothStiffness {
    const NAME: &'static str = "fe_tooth_stiffness";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = Vec<(f64, ToothComparison)>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let fr = cx.crack_fractions(&raw.clp_percent, "clp_percent")?;
        let n = cx.int(raw.positions.unwrap_or(9), "positions", 2, 17, "")?;
        let pl = cx.exp.crack_path.path_length;
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            lengths: fr.iter().map(|f| f * pl).collect(),
            crack_fractions: fr,
            positions: n,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
        n.crack_list("clp_percent", &self.lengths);
    }

    fn analyse(&self, d: &StudyData) -> Result<Self::Data, StudyError> {
        let model = fe_model(d, self.sweep)?;
        self.crack_fractions
            .par_iter()
            .zip(&self.lengths)
            .map(|(&f, &q)| Ok((f, model.pinion(q, self.positions as usize)?)))
            .collect()
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Self::Data) -> Result<Built, StudyError> {
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Single-tooth stiffness against angle ratio: finite elements and potential energy (pinion{})",
                d.pair_label(self.sweep)
            ),
            "AR (θ_i/θ_max)",
            "K_i (N/m)",
        );
        let mut t = table(
            m,
            "",
            "Single-tooth stiffness K_i = F/δ_i of the pinion by FE (two deflection measures) and by the PEM".into(),
            [
                "CLP (%)",
                "Position",
                "Angle ratio",
                "Radius (mm)",
                "K PEM (N/m)",
                "K FE load point (N/m)",
                "K FE centre line (N/m)",
            ]
            .map(String::from)
            .to_vec(),
        );
        let mut mesh = table(
            m,
            "mesh",
            "The FE meshes (6-node triangles, whole gear, bore fixed)".into(),
            ["CLP (%)", "Nodes", "Elements", "DOFs", "Free DOFs", "Smallest angle (°)"]
                .map(String::from)
                .to_vec(),
        );
        for (frac, c) in &data {
            let clp = units::to_percent(*frac);
            let label = format!("CLP {} %", format::num(clp));
            let ar: Vec<f64> = c.fe.positions.iter().map(|p| p.ar).collect();
            f.series.push(series(
                format!("{label} FE load point"),
                SeriesStyle::LineMarkers,
                ar.clone(),
                c.fe.load_point.clone(),
            ));
            f.series.push(series(
                format!("{label} FE centre line"),
                SeriesStyle::LineMarkers,
                ar.clone(),
                c.fe.centre_line.clone(),
            ));
            f.series.push(series(
                format!("{label} PEM"),
                SeriesStyle::Dashed,
                ar,
                c.pem.clone(),
            ));
            for (i, p) in c.fe.positions.iter().enumerate() {
                t.rows.push(vec![
                    clp.into(),
                    Cell::Number((i + 1) as f64),
                    p.ar.into(),
                    units::to_mm(p.radius).into(),
                    c.pem[i].into(),
                    c.fe.load_point[i].into(),
                    c.fe.centre_line[i].into(),
                ]);
            }
            mesh.rows.push(vec![
                clp.into(),
                Cell::Number(c.fe.mesh.nodes.len() as f64),
                Cell::Number(c.fe.mesh.elements.len() as f64),
                Cell::Number(c.fe.dofs as f64),
                Cell::Number(c.fe.free_dofs as f64),
                c.fe.min_angle_deg.into(),
            ]);
        }
        let note = "FE (docs/model.md §3.5): 2-D linear elasticity, 6-node triangles, the whole pinion \
            with its bore fixed, a Hertzian semi-elliptic pressure of half-width b (nominal load \
            F_N = T_p/R_b1, both flanks' curvatures; b ≥ 0.02 mm where the pinion's curvature radius \
            vanishes at the base circle) acting along the line of action, the crack a traction-free \
            slit along the paper's path. Load point: the displacement of the patch centre along the \
            force (the paper's δ); centre line: the displacement along the force where the line of \
            action crosses the tooth centre line, without the local contact deformation, the one \
            comparable with the PEM (bending + shear + axial + fillet foundation, no Hertz).";
        f.notes.push(note.into());
        t.notes.push(note.into());
        Ok(Built {
            figures: vec![f],
            tables: vec![t, mesh],
        })
    }
}
