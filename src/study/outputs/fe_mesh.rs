//! `fe_mesh`: the FE mesh of the loaded pinion tooth with its crack (paper Fig. 10) and the load
//! positions (paper Fig. 9), docs/model.md §3.5.

use super::fe_tooth_stiffness::fe_model;
use super::kind::{Built, Kind, Labels, Meta, figure, series};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{FigureKind, SeriesStyle};
use crate::study::data::StudyData;
use crate::study::error::StudyError;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;
use std::collections::HashSet;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Option<f64>,
    positions: Option<u32>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct FeMesh {
    fraction: f64,
    length: f64,
    positions: u32,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

/// A polyline in metres.
type Line = Vec<[f64; 2]>;

pub struct Data {
    /// The element edges in the drawing window, one walk per connected part.
    walks: Vec<Line>,
    crack: Line,
    loads: Line,
    centre_line: Line,
    /// Nodes, elements, DOFs and the smallest angle (°) of the whole mesh.
    stats: (usize, usize, usize, f64),
}

/// One polyline per connected part that runs along every edge (depth first, each edge drawn
/// forth and back), so a mesh is one series instead of one per edge.
fn edge_walks(nodes: &[[f64; 2]], edges: &[(usize, usize)]) -> Vec<Line> {
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    for &(a, b) in edges {
        adj[a].push(b);
        adj[b].push(a);
    }
    let mut used: HashSet<(usize, usize)> = HashSet::with_capacity(edges.len());
    let mut next = vec![0usize; nodes.len()];
    let mut walks = Vec::new();
    for &(start, _) in edges {
        if next[start] >= adj[start].len() {
            continue;
        }
        let mut walk = vec![nodes[start]];
        let mut stack = vec![start];
        while let Some(&u) = stack.last() {
            let mut moved = false;
            while next[u] < adj[u].len() {
                let v = adj[u][next[u]];
                next[u] += 1;
                if used.insert((u.min(v), u.max(v))) {
                    walk.push(nodes[v]);
                    stack.push(v);
                    moved = true;
                    break;
                }
            }
            if !moved {
                stack.pop();
                if let Some(&w) = stack.last() {
                    walk.push(nodes[w]);
                }
            }
        }
        if walk.len() > 1 {
            walks.push(walk);
        }
    }
    walks
}

impl Kind for FeMesh {
    const NAME: &'static str = "fe_mesh";
    const LABELS: Labels = Labels::Figure;
    type Raw = Raw;
    type Data = Data;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let fr = cx.crack_fractions(&[raw.clp_percent.unwrap_or(0.0)], "clp_percent")?[0];
        let n = cx.int(raw.positions.unwrap_or(9), "positions", 2, 17, "")?;
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            fraction: fr,
            length: fr * cx.exp.crack_path.path_length,
            positions: n,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
        n.crack("clp_percent", self.length);
    }

    fn analyse(&self, d: &StudyData) -> Result<Data, StudyError> {
        let result = fe_model(d, self.sweep)?.pinion(self.length, self.positions as usize)?;
        let tooth = &d.model_at(self.sweep)?.mesh().pinion;
        let mesh = &result.fe.mesh;
        // The loaded tooth and the rim under it.
        let (half, bottom) = (1.6 * tooth.module, tooth.root_radius - 0.5 * tooth.module);
        let inside = |p: [f64; 2]| p[0].abs() <= half && p[1] >= bottom;
        let mut edges = Vec::new();
        for el in &mesh.elements {
            if (0..3).all(|k| inside(mesh.nodes[el[k]])) {
                for k in 0..3 {
                    let (a, b) = (el[k], el[(k + 1) % 3]);
                    edges.push((a.min(b), a.max(b)));
                }
            }
        }
        edges.sort_unstable();
        edges.dedup();
        let walks = edge_walks(&mesh.nodes, &edges);
        Ok(Data {
            walks,
            crack: if result.crack.is_healthy() {
                Vec::new()
            } else {
                result.crack.points()
            },
            loads: result.fe.positions.iter().map(|p| p.point).collect(),
            centre_line: result.fe.positions.iter().map(|p| p.centre_line_point).collect(),
            stats: (mesh.nodes.len(), mesh.elements.len(), result.fe.dofs, result.fe.min_angle_deg),
        })
    }

    fn build(&self, m: &Meta, _d: &StudyData, data: Data) -> Result<Built, StudyError> {
        let mm = |line: &Line| -> (Vec<f64>, Vec<f64>) {
            line.iter()
                .map(|p| (units::to_mm(p[0]), units::to_mm(p[1])))
                .unzip()
        };
        let clp = units::to_percent(self.fraction);
        let mut f = figure(
            m,
            FigureKind::Drawing,
            format!(
                "FE mesh of the loaded pinion tooth (CLP {} %) and the load positions",
                format::num(clp)
            ),
            "X (mm)",
            "Y (mm)",
        );
        for w in &data.walks {
            let (xs, ys) = mm(w);
            f.series.push(series("mesh", SeriesStyle::Thin, xs, ys));
        }
        if !data.crack.is_empty() {
            let (xs, ys) = mm(&data.crack);
            f.series.push(series(
                format!("crack, CLP {} %", format::num(clp)),
                SeriesStyle::Line,
                xs,
                ys,
            ));
        }
        let (xs, ys) = mm(&data.loads);
        f.series.push(series("load positions", SeriesStyle::Markers, xs, ys));
        let (xs, ys) = mm(&data.centre_line);
        f.series.push(series(
            "centre-line points",
            SeriesStyle::Markers,
            xs,
            ys,
        ));
        let (nodes, elements, dofs, min_angle) = data.stats;
        f.notes.push(format!(
            "Whole-gear mesh of 6-node triangles (drawn: the corner edges near the loaded tooth): {} nodes, {} elements, {} DOFs, smallest angle {}° (refinement bound 30°). Graded from 0.02 mm at the load patches to 1 mm in the body; the crack is a slit with duplicated nodes.",
            nodes,
            elements,
            dofs,
            format::num(min_angle),
        ));
        Ok(Built {
            figures: vec![f],
            tables: Vec::new(),
        })
    }
}
