//! The paper's finite-element problem (paper §3, Figs. 8–11; docs/model.md §3.5): the whole gear,
//! every tooth from the `geometry` profile, the bore fixed ("fixed on the shaft"), a force normal
//! to the flank along the line of action at the angle-ratio positions of paper Fig. 11, applied
//! as a Hertzian semi-elliptic pressure, and K_i = F/δ_i (paper eq. (2)) for two deflections:
//!
//! - *load point*: the displacement of the centre of the loaded patch along the force (the
//!   paper's δ from δx, δy, Fig. 8);
//! - *centre line*: the displacement along the force of the point where the force's line of
//!   action crosses the tooth centre line; it leaves out the local contact deformation and is the
//!   one comparable with the potential-energy bending + shear + axial + foundation compliance.
//!
//! Frame: the loaded tooth is tooth 0 in its tooth frame (`geometry`): `y` along its centre line,
//! the loaded flank on the `+h` side, the gear centre at the origin. The crack is the path of
//! [`crate::crack::CrackPath`] as a traction-free slit through the face width.

use super::FeError;
use super::element::Material;
use super::mesh::{self, Domain, Mesh, RefineOptions, graded_polyline, polyline_distance};
use super::solve::{Factorised, add_edge_loads};
use crate::crack::CrackPath;
use crate::geometry::{ToothGeometry, ToothOutline};
use crate::params::{CrackPathParams, FeCrack, PairParams};
use crate::stiffness::{FittedTeeth, Gear, StiffnessModel, ToothFit};
use rayon::prelude::*;
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::sync::{Arc, Mutex, OnceLock};

/// Element sizes of the graded mesh (m). The size at a point is the smallest of the feature
/// sizes grown linearly with the distance from their feature, capped by the coarse sizes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSettings {
    /// At the loaded patches (within the Hertz half-width).
    pub load: f64,
    /// Along the root fillets of the loaded tooth and along the crack.
    pub root: f64,
    /// At the crack tip.
    pub crack_tip: f64,
    /// Largest size inside the loaded tooth.
    pub tooth: f64,
    /// On the boundaries of the other teeth.
    pub other_teeth: f64,
    /// Largest size in the gear body.
    pub body: f64,
    /// Growth of the size with the distance from a feature (m per m).
    pub growth: f64,
    /// Minimum angle of the refinement (degrees).
    pub min_angle_deg: f64,
}

impl MeshSettings {
    /// The mesh the FE stiffness uses: the convergence study (`fe_convergence`) shows its K at the
    /// pitch point within 0.5 % of the next refinement.
    pub fn converged() -> Self {
        Self {
            load: 0.02e-3,
            root: 0.05e-3,
            crack_tip: 0.01e-3,
            tooth: 0.15e-3,
            other_teeth: 0.4e-3,
            body: 1.0e-3,
            growth: 0.3,
            min_angle_deg: 30.0,
        }
    }

    /// Every size multiplied by `factor` (refinement levels of the convergence study).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            load: self.load * factor,
            root: self.root * factor,
            crack_tip: self.crack_tip * factor,
            tooth: self.tooth * factor,
            other_teeth: self.other_teeth * factor,
            body: self.body * factor,
            ..*self
        }
    }
}

/// The nominal contact of the mating flank: what the Hertz half-width needs (paper §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Total normal force F (N), e.g. F_N = T_p / R_b1 (docs/model.md §4.1).
    pub force: f64,
    /// Distance between the two base-circle tangency points along the line of action,
    /// L_FI = a sin α0 (m); the mating flank's radius of curvature is L_FI − R_b ε.
    pub line_of_action_length: f64,
    /// Smallest Hertz half-width used (m): at the base circle the flank's radius of curvature
    /// vanishes and so does b; below this floor the pressure is spread over ± `min_half_width`.
    pub min_half_width: f64,
}

/// One load position on the loaded flank.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadPosition {
    /// Angle ratio AR (paper Fig. 11).
    pub ar: f64,
    /// Load parameter α1 (rad): the force makes the angle α1 with the normal of the centre line.
    pub alpha1: f64,
    /// Radius of the load point (m).
    pub radius: f64,
    /// The load point (centre of the patch) on the involute (m).
    pub point: [f64; 2],
    /// Unit direction of the force on the tooth, −(cos α1, sin α1).
    pub direction: [f64; 2],
    /// Where the line of action crosses the centre line (m).
    pub centre_line_point: [f64; 2],
    /// Hertz half-width b of the pressure (m).
    pub half_width: f64,
}

/// The FE single-tooth stiffness at each load position, and what the mesh was.
#[derive(Debug, Clone, PartialEq)]
pub struct ToothFeResult {
    pub positions: Vec<LoadPosition>,
    /// K_i = F/δ_i with δ at the load point (N/m).
    pub load_point: Vec<f64>,
    /// K_i = F/δ_i with δ on the centre line (N/m).
    pub centre_line: Vec<f64>,
    /// Degrees of freedom of the mesh (2 per node) and of the solved system (bore removed).
    pub dofs: usize,
    pub free_dofs: usize,
    /// Smallest triangle angle (degrees).
    pub min_angle_deg: f64,
    /// The mesh (for drawing).
    pub mesh: Mesh,
}

/// Hertz half-width of two cylinders in line contact, b = sqrt(4 F R* / (π L E*)),
/// 1/R* = 1/R1 + 1/R2, 1/E* = 2(1 − ν²)/E (same material), docs/model.md §3.5.
pub fn hertz_half_width(force: f64, r1: f64, r2: f64, face_width: f64, e: f64, nu: f64) -> f64 {
    if r1 <= 0.0 || r2 <= 0.0 {
        return 0.0;
    }
    let r_star = r1 * r2 / (r1 + r2);
    let e_star = e / (2.0 * (1.0 - nu * nu));
    (4.0 * force * r_star / (std::f64::consts::PI * face_width * e_star)).sqrt()
}

/// The load positions at the given (AR, α1) pairs on `tooth` (α1 from
/// [`crate::stiffness::StiffnessModel::stiffness_ratio_curve`], so FE and PEM load the same points).
pub fn load_positions(
    tooth: &ToothGeometry,
    material: &Material,
    contact: &Contact,
    positions: &[(f64, f64)],
) -> Vec<LoadPosition> {
    positions
        .iter()
        .map(|&(ar, a)| {
            let point = tooth.involute_point(a);
            let (s, c) = a.sin_cos();
            let roll = tooth.base_radius * (a + tooth.alpha2);
            let b = hertz_half_width(
                contact.force,
                roll,
                contact.line_of_action_length - roll,
                material.thickness,
                material.youngs_modulus,
                material.poisson_ratio,
            );
            LoadPosition {
                ar,
                alpha1: a,
                radius: tooth.involute_radius(a),
                point,
                direction: [-c, -s],
                centre_line_point: [0.0, point[1] - point[0] * s / c],
                half_width: b.max(contact.min_half_width),
            }
        })
        .collect()
}

/// (x, y) rotated clockwise by g about the origin: polar angle β from +y grows by g.
fn rotate(p: [f64; 2], g: f64) -> [f64; 2] {
    let (s, c) = g.sin_cos();
    [p[0] * c + p[1] * s, -p[0] * s + p[1] * c]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Cumulative arc length of a polyline.
fn arc_lengths(line: &[[f64; 2]]) -> Vec<f64> {
    let mut s = Vec::with_capacity(line.len());
    let mut acc = 0.0;
    s.push(0.0);
    for w in line.windows(2) {
        acc += dist(w[0], w[1]);
        s.push(acc);
    }
    s
}

/// Arc length of the projection of p on a polyline.
fn project(line: &[[f64; 2]], cum: &[f64], p: [f64; 2]) -> f64 {
    let mut best = (f64::INFINITY, 0.0);
    for (j, w) in line.windows(2).enumerate() {
        let d = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
        let l2 = d[0] * d[0] + d[1] * d[1];
        let t = if l2 > 0.0 {
            (((p[0] - w[0][0]) * d[0] + (p[1] - w[0][1]) * d[1]) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = [w[0][0] + t * d[0], w[0][1] + t * d[1]];
        let e = dist(p, q);
        if e < best.0 {
            best = (e, cum[j] + t * (cum[j + 1] - cum[j]));
        }
    }
    best.1
}

/// Inserts vertices at the arc lengths `targets` (sorted) into a polyline; returns the new
/// polyline and the index of each inserted vertex.
fn insert_at(line: &[[f64; 2]], targets: &[f64]) -> (Vec<[f64; 2]>, Vec<usize>) {
    let cum = arc_lengths(line);
    let mut out = Vec::with_capacity(line.len() + targets.len());
    let mut idx = Vec::with_capacity(targets.len());
    let mut t = 0;
    for j in 0..line.len() {
        while t < targets.len() && j > 0 && targets[t] < cum[j] {
            let f = (targets[t] - cum[j - 1]) / (cum[j] - cum[j - 1]);
            let (a, b) = (line[j - 1], line[j]);
            if f > 1e-12 {
                idx.push(out.len());
                out.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]);
            } else {
                idx.push(out.len() - 1);
            }
            t += 1;
        }
        if t < targets.len() && (targets[t] - cum[j]).abs() <= 1e-15 {
            idx.push(out.len());
            t += 1;
        }
        out.push(line[j]);
    }
    (out, idx)
}

/// The size field of the graded mesh.
struct SizeField<'a> {
    settings: MeshSettings,
    patches: Vec<([f64; 2], f64)>,
    root_lines: Vec<Vec<[f64; 2]>>,
    crack: Option<&'a [[f64; 2]]>,
    tip: Option<[f64; 2]>,
    tooth: &'a ToothGeometry,
}

impl SizeField<'_> {
    fn at(&self, p: [f64; 2]) -> f64 {
        let s = &self.settings;
        let t = self.tooth;
        let r = p[0].hypot(p[1]);
        let beta = p[0].atan2(p[1]);
        let in_tooth =
            r > t.root_radius - t.whole_depth && beta.abs() < std::f64::consts::PI / t.teeth as f64;
        let mut h = if in_tooth { s.tooth } else { s.body };
        if dist(p, [0.0, t.pitch_radius]) > 4.0 * t.whole_depth {
            return h;
        }
        for &(c, b) in &self.patches {
            h = h.min(s.load + s.growth * (dist(p, c) - b).max(0.0));
        }
        for line in &self.root_lines {
            h = h.min(s.root + s.growth * polyline_distance(p, line).0);
        }
        if let Some(c) = self.crack {
            h = h.min(s.root + s.growth * polyline_distance(p, c).0);
        }
        if let Some(tip) = self.tip {
            h = h.min(s.crack_tip + s.growth * dist(p, tip));
        }
        h
    }
}

/// Points per outline part of the loaded tooth's reference polyline and of the other teeth.
const FINE_OUTLINE: usize = 400;
const COARSE_OUTLINE: usize = 24;

/// Everything the loads need about the loaded tooth's boundary.
struct LoadedBoundary {
    /// The final (resampled) polyline of tooth 0 from its left fillet foot to its right one.
    line: Vec<[f64; 2]>,
    cum: Vec<f64>,
    /// Arc length of each load point on `line`.
    centres: Vec<f64>,
    /// Distance (m) within which a node lies on `line` or at a load point.
    tol: f64,
}

/// Number of runs of a tooth outline from its left fillet foot to its right one: all but the
/// closing root arc (seven with radial flanks, five when the fillet meets the involute).
fn flank_runs(outline: &ToothOutline) -> usize {
    outline.runs.len() - 1
}

/// The loaded tooth's fine boundary from its left fillet foot to its right one, with vertices at
/// the load points and the patch ends (± b); returns it, its hard points (run junctions, patch
/// points) and the crack mouth (the top of the right fillet).
fn loaded_tooth_line(
    fine: &ToothOutline,
    positions: &[LoadPosition],
) -> (Vec<[f64; 2]>, Vec<usize>, [f64; 2]) {
    let runs = &fine.runs[..flank_runs(fine)];
    // Tooth 0 from the left foot to the right foot (every run but the root arc), run junctions
    // as hard points.
    let right_fillet = runs[runs.len() - 1];
    let t0_end = right_fillet.last;
    let mut t0: Vec<[f64; 2]> = fine.points[..=t0_end].to_vec();
    let mut hard: Vec<usize> = runs.iter().map(|r| r.first).chain([t0_end]).collect();
    // Crack mouth = the top of the right fillet (where it meets the radial flank or involute).
    let mouth_index = right_fillet.first;
    // Load points, then the patch ends at ± b along the boundary.
    let cum = arc_lengths(&t0);
    let mut centres: Vec<(f64, usize)> = positions
        .iter()
        .enumerate()
        .map(|(i, p)| (project(&t0, &cum, p.point), i))
        .collect();
    centres.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut targets: Vec<f64> = centres.iter().map(|c| c.0).collect();
    for &(s, i) in &centres {
        let b = positions[i].half_width;
        targets.push((s - b).max(0.0));
        targets.push((s + b).min(*cum.last().unwrap()));
    }
    targets.sort_by(f64::total_cmp);
    targets.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    let (line, inserted) = insert_at(&t0, &targets);
    // Re-index the old hard points after the insertion and add the new ones.
    let remap = |old: usize| -> usize {
        let p = t0[old];
        line.iter().position(|q| *q == p).unwrap_or(old)
    };
    hard = hard.into_iter().map(remap).chain(inserted).collect();
    let mouth = line[remap(mouth_index)];
    t0 = line;
    // Exact load points on the involute.
    for p in positions {
        let k = t0
            .iter()
            .enumerate()
            .min_by(|a, b| dist(*a.1, p.point).total_cmp(&dist(*b.1, p.point)))
            .map(|x| x.0)
            .unwrap();
        t0[k] = p.point;
    }
    hard.sort_unstable();
    hard.dedup();
    (t0, hard, mouth)
}

/// The outer loop of the gear: the loaded tooth's boundary `t0`, then each root gap and every
/// other tooth (coarse outline, rotated), back to tooth 0's left foot.
fn outer_loop(
    tooth: &ToothGeometry,
    coarse: &ToothOutline,
    t0: &[[f64; 2]],
    field: &SizeField<'_>,
    settings: &MeshSettings,
) -> Vec<[f64; 2]> {
    let gamma = TAU / tooth.teeth as f64;
    let gap = |k: usize| -> Vec<[f64; 2]> {
        let (a0, a1) = (tooth.fillet_centre_angle, gamma - tooth.fillet_centre_angle);
        let raw: Vec<[f64; 2]> = (0..=16)
            .map(|i| {
                let b = a0 + (a1 - a0) * i as f64 / 16.0 + k as f64 * gamma;
                [tooth.root_radius * b.sin(), tooth.root_radius * b.cos()]
            })
            .collect();
        graded_polyline(&raw, |p| field.at(p).min(settings.other_teeth))
    };
    let mut outer: Vec<[f64; 2]> = t0.to_vec();
    for k in 0..tooth.teeth as usize {
        let g = gap(k);
        outer.extend_from_slice(&g[1..]);
        if k + 1 == tooth.teeth as usize {
            outer.pop(); // back at tooth 0's left foot
            break;
        }
        let rot = (k + 1) as f64 * gamma;
        for run in &coarse.runs[..flank_runs(coarse)] {
            let pts: Vec<[f64; 2]> = coarse
                .run_points(run)
                .iter()
                .map(|&p| rotate(p, rot))
                .collect();
            let piece = graded_polyline(&pts, |p| field.at(p).min(settings.other_teeth));
            outer.extend_from_slice(&piece[1..]);
        }
    }
    outer
}

/// Thickness of the notch crack model (m): the paper's 0.01 mm (paper §3).
pub const NOTCH_WIDTH: f64 = 0.01e-3;

fn unit(v: [f64; 2]) -> [f64; 2] {
    let l = v[0].hypot(v[1]);
    [v[0] / l, v[1] / l]
}

/// The loaded tooth's boundary `line` with a notch of width `w` cut along the crack polyline
/// `crack` (mouth = a vertex of `line`, then to the tip): the two flanks of the notch at ± w/2
/// from the path, a semicircular end whose far point is the crack tip (docs/model.md §3.5).
fn with_notch(
    line: &[[f64; 2]],
    crack: &[[f64; 2]],
    w: f64,
    size: impl Fn([f64; 2]) -> f64,
) -> Vec<[f64; 2]> {
    let h = 0.5 * w;
    let mouth = crack[0];
    let k = (0..line.len())
        .min_by(|&a, &b| dist(line[a], mouth).total_cmp(&dist(line[b], mouth)))
        .unwrap_or(0)
        .clamp(1, line.len() - 2);
    let tip = crack[crack.len() - 1];
    let d_tip = unit([
        tip[0] - crack[crack.len() - 2][0],
        tip[1] - crack[crack.len() - 2][1],
    ]);
    let centre = [tip[0] - h * d_tip[0], tip[1] - h * d_tip[1]];
    // The path from the mouth to the centre of the end, vertices closer than w to it dropped.
    let mut path: Vec<[f64; 2]> = crack[..crack.len() - 1]
        .iter()
        .copied()
        .filter(|&p| dist(p, centre) > w)
        .collect();
    path.push(centre);
    let normal = |i: usize| {
        let (a, b) = (path[i.saturating_sub(1)], path[(i + 1).min(path.len() - 1)]);
        let d = unit([b[0] - a[0], b[1] - a[1]]);
        [-d[1], d[0]]
    };
    let side = |sign: f64| -> Vec<[f64; 2]> {
        let pts: Vec<[f64; 2]> = (1..path.len())
            .map(|i| {
                let n = normal(i);
                [path[i][0] + sign * h * n[0], path[i][1] + sign * h * n[1]]
            })
            .collect();
        pts
    };
    // The mouth corners on the boundary, at distance w/2 from the path's first segment.
    let t = unit([
        line[k + 1][0] - line[k - 1][0],
        line[k + 1][1] - line[k - 1][1],
    ]);
    let n0 = normal(0);
    let along = h / (t[0] * n0[0] + t[1] * n0[1]).abs().max(0.1);
    let before = [mouth[0] - along * t[0], mouth[1] - along * t[1]];
    let after = [mouth[0] + along * t[0], mouth[1] + along * t[1]];
    // The flank on the side of `before` comes first.
    let first = if (before[0] - mouth[0]) * n0[0] + (before[1] - mouth[1]) * n0[1] > 0.0 {
        1.0
    } else {
        -1.0
    };
    let fine = |p: [f64; 2]| size(p).min(w);
    let mut down = vec![before];
    down.extend(side(first));
    let mut notch = graded_polyline(&down, fine);
    let nt = normal(path.len() - 1);
    let cap = (1..8).map(|j| {
        // From +first·n through the tip direction to −first·n.
        let a = std::f64::consts::PI * j as f64 / 8.0;
        let (s, c) = a.sin_cos();
        let r = [
            first * c * nt[0] + s * d_tip[0],
            first * c * nt[1] + s * d_tip[1],
        ];
        [centre[0] + h * r[0], centre[1] + h * r[1]]
    });
    notch.extend(cap);
    let mut up = side(-first);
    up.reverse();
    up.push(after);
    notch.extend(graded_polyline(&up, fine));
    let mut out = line[..k].to_vec();
    out.extend(notch);
    out.extend_from_slice(&line[k + 1..]);
    out
}

/// Builds the gear domain: the outer loop of all teeth, the bore, the crack slit.
fn gear_domain(
    tooth: &ToothGeometry,
    positions: &[LoadPosition],
    crack: Option<&CrackPath>,
    fe_crack: FeCrack,
    settings: &MeshSettings,
) -> Result<(Domain, LoadedBoundary), FeError> {
    let fine = tooth.outline(FINE_OUTLINE)?;
    let coarse = tooth.outline(COARSE_OUTLINE)?;
    let (t0, hard, mouth) = loaded_tooth_line(&fine, positions);
    // Size field.
    let crack_line: Option<Vec<[f64; 2]>> = crack.filter(|c| !c.is_healthy()).map(|c| {
        let mut pts = c.points();
        pts[0] = mouth;
        pts
    });
    let root_lines = [0usize, flank_runs(&coarse) - 1]
        .iter()
        .map(|&k| coarse.run_points(&coarse.runs[k]).to_vec())
        .collect();
    let field = SizeField {
        settings: *settings,
        patches: positions.iter().map(|p| (p.point, p.half_width)).collect(),
        root_lines,
        crack: crack_line.as_deref(),
        tip: crack_line.as_ref().map(|c| *c.last().unwrap()),
        tooth,
    };
    // Loaded tooth boundary, piece by piece between the hard points.
    let mut t0_final: Vec<[f64; 2]> = vec![t0[0]];
    for w in hard.windows(2) {
        let piece = graded_polyline(&t0[w[0]..=w[1]], |p| field.at(p));
        t0_final.extend_from_slice(&piece[1..]);
    }
    let graded_crack = crack_line
        .as_ref()
        .map(|c| graded_polyline(c, |p| field.at(p)));
    let (outer, slits) = match (graded_crack, fe_crack) {
        (Some(c), FeCrack::Notch) => {
            let notched = with_notch(&t0_final, &c, NOTCH_WIDTH, |p| field.at(p));
            (
                outer_loop(tooth, &coarse, &notched, &field, settings),
                vec![],
            )
        }
        (c, _) => (
            outer_loop(tooth, &coarse, &t0_final, &field, settings),
            c.into_iter().collect(),
        ),
    };
    // Bore.
    let n_bore = ((TAU * tooth.bore_radius / settings.body).ceil() as usize).max(32);
    let bore: Vec<[f64; 2]> = (0..n_bore)
        .map(|i| {
            let b = TAU * i as f64 / n_bore as f64;
            [tooth.bore_radius * b.sin(), tooth.bore_radius * b.cos()]
        })
        .collect();
    let cum = arc_lengths(&t0_final);
    let centres = positions
        .iter()
        .map(|p| project(&t0_final, &cum, p.point))
        .collect();
    Ok((
        Domain {
            loops: vec![outer, bore],
            slits,
        },
        LoadedBoundary {
            line: t0_final,
            cum,
            centres,
            tol: 1e-9 * tooth.tip_radius,
        },
    ))
}

/// The fixed degrees of freedom: every node of a boundary edge on the bore circle (the paper's
/// "fixed on the shaft"). The refinement may split bore edges: a node is on the bore when it is
/// on the bore polygon.
fn fixed_bore(
    mesh: &Mesh,
    edges: &[[usize; 3]],
    bore_loop: &[[f64; 2]],
    bore_radius: f64,
) -> Vec<bool> {
    let bore: Vec<[f64; 2]> = bore_loop.iter().chain(bore_loop.first()).copied().collect();
    let on_bore = |n: usize| polyline_distance(mesh.nodes[n], &bore).0 < 1e-9 * bore_radius;
    let mut fixed = vec![false; mesh.dofs()];
    for e in edges.iter().filter(|e| on_bore(e[0]) && on_bore(e[1])) {
        for &n in e {
            fixed[2 * n] = true;
            fixed[2 * n + 1] = true;
        }
    }
    fixed
}

/// The load vector of one position: a semi-elliptic pressure p(s) = p0 sqrt(1 − ((s − s_c)/b)²),
/// p0 = 2F/(π b L), along the boundary arc length s of the loaded tooth, acting in the force
/// direction (docs/model.md §3.5), normalised to carry exactly F.
fn pressure_load(
    mesh: &Mesh,
    edges: &[[usize; 3]],
    boundary: &LoadedBoundary,
    i: usize,
    lp: &LoadPosition,
    contact: &Contact,
    material: &Material,
) -> Result<Vec<f64>, FeError> {
    let (sc, b, tol) = (boundary.centres[i], lp.half_width, boundary.tol);
    let near = |p: [f64; 2]| dist(p, lp.point) <= 2.0 * b + tol;
    let patch: Vec<[usize; 3]> = edges
        .iter()
        .filter(|e| near(mesh.nodes[e[0]]) && near(mesh.nodes[e[1]]))
        .filter(|e| {
            e.iter()
                .all(|&n| polyline_distance(mesh.nodes[n], &boundary.line).0 <= tol)
        })
        .copied()
        .collect();
    let s_of: Vec<[f64; 2]> = patch
        .iter()
        .map(|e| {
            [
                project(&boundary.line, &boundary.cum, mesh.nodes[e[0]]) - sc,
                project(&boundary.line, &boundary.cum, mesh.nodes[e[1]]) - sc,
            ]
        })
        .collect();
    let p0 = 2.0 * contact.force / (std::f64::consts::PI * b * material.thickness);
    let mut f = vec![0.0; mesh.dofs()];
    add_edge_loads(
        mesh,
        &patch,
        material.thickness,
        12,
        &mut f,
        |k, _, frac, _| {
            let s = s_of[k][0] + frac * (s_of[k][1] - s_of[k][0]);
            let q = 1.0 - (s / b).powi(2);
            let p = if q > 0.0 { p0 * q.sqrt() } else { 0.0 };
            [p * lp.direction[0], p * lp.direction[1]]
        },
    );
    // Normalise away the quadrature error of the square-root ends: the total is F.
    let total: f64 = f
        .chunks(2)
        .map(|c| c[0] * lp.direction[0] + c[1] * lp.direction[1])
        .sum();
    // (12-point Gauss on edges no longer than b/2 is good to ~1e-4; 1 % means a lost edge.)
    if (total - contact.force).abs() >= 0.01 * contact.force || total.is_nan() {
        return Err(FeError::Mesh(format!(
            "the load patch at AR = {:.3} carries {total} N of {} N",
            lp.ar, contact.force
        )));
    }
    f.iter_mut().for_each(|v| *v *= contact.force / total);
    Ok(f)
}

/// Solves the paper's problem for one crack state: one mesh, one factorisation, all positions
/// as right-hand sides. `crack = None` (or a healthy path) is the healthy tooth.
pub fn tooth_stiffness(
    tooth: &ToothGeometry,
    material: &Material,
    contact: &Contact,
    positions: &[(f64, f64)],
    crack: Option<(&CrackPath, FeCrack)>,
    settings: &MeshSettings,
) -> Result<ToothFeResult, FeError> {
    if positions.is_empty() {
        return Err(FeError::Input("no load positions".into()));
    }
    if !(contact.force.is_finite() && contact.force > 0.0) {
        return Err(FeError::Input(format!(
            "the nominal force must be positive (got {} N)",
            contact.force
        )));
    }
    let loads = load_positions(tooth, material, contact, positions);
    let (path, fe_crack) = crack.map_or((None, FeCrack::Slit), |(p, f)| (Some(p), f));
    let (domain, boundary) = gear_domain(tooth, &loads, path, fe_crack, settings)?;
    let mesh = mesh::triangulate(
        &domain,
        &RefineOptions {
            min_angle_deg: settings.min_angle_deg,
            max_area: 3f64.sqrt() / 4.0 * settings.body * settings.body,
            max_extra_vertices: 2_000_000,
        },
    )?;
    let edges = mesh.boundary_edges();
    let fixed = fixed_bore(&mesh, &edges, &domain.loops[1], tooth.bore_radius);
    let fact = Factorised::new(&mesh, material, &fixed)?;
    let tol = boundary.tol;
    let mut rhs = Vec::with_capacity(loads.len());
    let mut load_nodes = Vec::with_capacity(loads.len());
    for (i, lp) in loads.iter().enumerate() {
        rhs.push(pressure_load(
            &mesh, &edges, &boundary, i, lp, contact, material,
        )?);
        let node = (0..mesh.corners)
            .find(|&n| dist(mesh.nodes[n], lp.point) <= tol)
            .ok_or_else(|| {
                FeError::Mesh(format!("no node at the load point of AR = {:.3}", lp.ar))
            })?;
        load_nodes.push(node);
    }
    let u = fact.solve(&rhs);
    let mut load_point = Vec::with_capacity(loads.len());
    let mut centre_line = Vec::with_capacity(loads.len());
    for (i, lp) in loads.iter().enumerate() {
        let n = load_nodes[i];
        let d = [u[i][2 * n], u[i][2 * n + 1]];
        load_point.push(contact.force / (d[0] * lp.direction[0] + d[1] * lp.direction[1]));
        let c = mesh
            .displacement_at(&u[i], lp.centre_line_point)
            .ok_or_else(|| {
                FeError::Mesh(format!(
                    "the centre-line point of AR = {:.3} is outside the mesh",
                    lp.ar
                ))
            })?;
        centre_line.push(contact.force / (c[0] * lp.direction[0] + c[1] * lp.direction[1]));
    }
    Ok(ToothFeResult {
        positions: loads,
        load_point,
        centre_line,
        dofs: mesh.dofs(),
        free_dofs: fact.free_dofs(),
        min_angle_deg: mesh.min_angle(),
        mesh,
    })
}

/// The FE solves of this run, by their inputs: each distinct tooth problem (gear, crack state,
/// mesh, load, positions) is solved once per run, whichever experiment or output asks first
/// (docs/model.md §3.5). A result is a pure function of its key.
fn memo(
    key: String,
    solve: impl FnOnce() -> Result<ToothFeResult, FeError>,
) -> Result<Arc<ToothFeResult>, FeError> {
    static SOLVED: OnceLock<Mutex<HashMap<String, Arc<ToothFeResult>>>> = OnceLock::new();
    let solved = SOLVED.get_or_init(Default::default);
    let lock = || solved.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(r) = lock().get(&key) {
        return Ok(r.clone());
    }
    let r = Arc::new(solve()?);
    lock().insert(key, r.clone());
    Ok(r)
}

/// Load positions of the FE single-tooth stiffness in the chain: AR = i/8, the nine of paper
/// Fig. 11 (paper §3).
pub const CHAIN_POSITIONS: usize = 9;

/// Smallest Hertz half-width (m), where the pinion's radius of curvature vanishes (AR = 0 at the
/// base circle): the element size at the load patches, so that no patch is a point load.
pub const MIN_HALF_WIDTH: f64 = 0.02e-3;

/// One refinement level of a convergence study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvergenceLevel {
    /// Factor on every element size of [`MeshSettings`].
    pub factor: f64,
    /// Degrees of freedom of the mesh.
    pub dofs: usize,
    /// K at the load point (N/m).
    pub load_point: f64,
    /// K on the centre line (N/m).
    pub centre_line: f64,
}

/// The FE tooth of a gear pair next to its potential-energy model: the same tooth, crack path,
/// elasticity and load positions (paper Fig. 11), the nominal force F_N = T_p / R_b1.
#[derive(Debug, Clone)]
pub struct FeToothModel {
    pem: StiffnessModel,
    crack: CrackPathParams,
    material: Material,
    contact: Contact,
    settings: MeshSettings,
}

/// FE and PEM single-tooth stiffness of one crack state at the same positions.
#[derive(Debug, Clone, PartialEq)]
pub struct ToothComparison {
    /// The crack (a zero-length path when healthy).
    pub crack: CrackPath,
    /// PEM K_i = 1/(1/k_b + 1/k_s + 1/k_a + 1/k_f), no Hertz (docs/model.md §2.8), N/m.
    pub pem: Vec<f64>,
    /// The FE result.
    pub fe: Arc<ToothFeResult>,
}

impl FeToothModel {
    /// The model of the pair `pem` was built for; `input_torque` T_p (N m) sets F_N.
    pub fn new(
        pem: &StiffnessModel,
        pair: &PairParams,
        crack: &CrackPathParams,
        input_torque: f64,
        settings: MeshSettings,
    ) -> Self {
        let mesh = pem.mesh();
        Self {
            pem: pem.clone(),
            crack: crack.clone(),
            material: Material {
                youngs_modulus: pair.youngs_modulus,
                poisson_ratio: pair.poisson_ratio,
                thickness: pair.face_width,
                elasticity: pem.options().elasticity,
            },
            contact: Contact {
                force: input_torque / mesh.pinion.base_radius,
                line_of_action_length: mesh.l_fi,
                min_half_width: MIN_HALF_WIDTH,
            },
            settings,
        }
    }

    /// The mesh settings.
    pub fn settings(&self) -> &MeshSettings {
        &self.settings
    }

    /// The slab's material.
    pub fn material(&self) -> &Material {
        &self.material
    }

    /// The nominal contact.
    pub fn contact(&self) -> &Contact {
        &self.contact
    }

    fn crack_path(&self, crack_length: f64) -> Result<CrackPath, FeError> {
        Ok(CrackPath::new(
            &self.pem.mesh().pinion,
            &self.crack,
            self.pem.options().crack_orientation,
            crack_length,
        )?)
    }

    /// The pinion tooth with a crack of `crack_length` (m) at `positions` equally spaced angle
    /// ratios (paper Fig. 11), by FE and by the PEM.
    pub fn pinion(&self, crack_length: f64, positions: usize) -> Result<ToothComparison, FeError> {
        let curve = self.pem.stiffness_ratio_curve(
            crack_length,
            positions,
            self.pem.options().angle_ratio,
        )?;
        let crack = self.crack_path(crack_length)?;
        let fe = self.tooth(Gear::Pinion, crack_length, positions)?;
        Ok(ToothComparison {
            crack,
            pem: curve.stiffness,
            fe,
        })
    }

    /// A tooth of `which` at `positions` equally spaced angle ratios (paper Fig. 11): the pinion
    /// with a crack of `crack_length` (m), the gear healthy.
    pub fn tooth(
        &self,
        which: Gear,
        crack_length: f64,
        positions: usize,
    ) -> Result<Arc<ToothFeResult>, FeError> {
        let opts = self.pem.options();
        let pos = self.pem.ratio_positions(which, positions, opts.angle_ratio);
        let (geometry, crack) = match which {
            Gear::Pinion => (
                &self.pem.mesh().pinion,
                Some(self.crack_path(crack_length)?),
            ),
            Gear::Gear => (&self.pem.mesh().gear, None),
        };
        // Everything the solve depends on; f64 Debug output round-trips, so equal keys are
        // equal inputs.
        let key = format!(
            "{geometry:?}|{:?}|{:?}|{:?}|{pos:?}|{crack:?}|{:?}",
            self.material, self.contact, self.settings, opts.fe_crack
        );
        memo(key, || {
            tooth_stiffness(
                geometry,
                &self.material,
                &self.contact,
                &pos,
                crack.as_ref().map(|c| (c, opts.fe_crack)),
                &self.settings,
            )
        })
    }

    /// The single-tooth stiffness of a tooth of `which` as the chain uses it: the centre-line
    /// K_i at `positions` angle ratios and their sixth-degree fit (paper §3, Table 3;
    /// docs/model.md §3.5).
    pub fn fit(
        &self,
        which: Gear,
        crack_length: f64,
        positions: usize,
    ) -> Result<ToothFit, FeError> {
        let r = self.tooth(which, crack_length, positions)?;
        let ar: Vec<f64> = r.positions.iter().map(|p| p.ar).collect();
        let geometry = match which {
            Gear::Pinion => &self.pem.mesh().pinion,
            Gear::Gear => &self.pem.mesh().gear,
        };
        Ok(ToothFit::new(
            geometry,
            self.pem.options().angle_ratio,
            &ar,
            &r.centre_line,
        )?)
    }

    /// The fitted teeth of an experiment: the healthy gear tooth and the pinion in each distinct
    /// crack state of `lengths` (m), each solved once, in parallel (docs/model.md §3.5).
    pub fn fitted_teeth(&self, lengths: &[f64]) -> Result<FittedTeeth, FeError> {
        let mut keys: Vec<(i64, f64)> = lengths
            .iter()
            .map(|&q| Ok((self.pem.crack_key(q)?, q)))
            .collect::<Result<_, FeError>>()?;
        keys.sort_by_key(|k| k.0);
        keys.dedup_by_key(|k| k.0);
        let jobs: Vec<(Gear, f64)> = std::iter::once((Gear::Gear, 0.0))
            .chain(keys.iter().map(|&(_, q)| (Gear::Pinion, q)))
            .collect();
        let mut fits = jobs
            .par_iter()
            .map(|&(which, q)| self.fit(which, q, CHAIN_POSITIONS).map(Arc::new))
            .collect::<Result<Vec<_>, FeError>>()?
            .into_iter();
        let gear = fits.next().expect("the gear job is first");
        Ok(FittedTeeth {
            gear,
            pinion: keys.iter().map(|k| k.0).zip(fits).collect(),
        })
    }

    /// h-convergence of K at the pitch point for a crack of `crack_length`: the mesh with every
    /// size scaled by each of `factors`.
    pub fn convergence(
        &self,
        crack_length: f64,
        factors: &[f64],
    ) -> Result<Vec<ConvergenceLevel>, FeError> {
        let mesh = self.pem.mesh();
        let pitch = mesh.pinion_alpha1(mesh.s_p);
        let crack = self.crack_path(crack_length)?;
        factors
            .iter()
            .map(|&factor| {
                let r = tooth_stiffness(
                    &mesh.pinion,
                    &self.material,
                    &self.contact,
                    &[(f64::NAN, pitch)],
                    Some((&crack, self.pem.options().fe_crack)),
                    &self.settings.scaled(factor),
                )?;
                Ok(ConvergenceLevel {
                    factor,
                    dofs: r.dofs,
                    load_point: r.load_point[0],
                    centre_line: r.centre_line[0],
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Elasticity;
    use std::sync::OnceLock;

    fn model_with(settings: MeshSettings, elasticity: Elasticity) -> FeToothModel {
        let exp = crate::experiment::paper();
        let mut opts = exp.model.clone();
        opts.elasticity = elasticity;
        let pem = StiffnessModel::new(&exp.pair, &exp.crack_path, &opts).unwrap();
        FeToothModel::new(
            &pem,
            &exp.pair,
            &exp.crack_path,
            exp.operating.input_torque,
            settings,
        )
    }

    fn model() -> FeToothModel {
        model_with(MeshSettings::converged(), Elasticity::PlaneStress)
    }

    /// The paper's pinion at CLP 0, 25 and 45 %, nine positions, computed once for all tests.
    fn paper_states() -> &'static [ToothComparison; 3] {
        static STATES: OnceLock<[ToothComparison; 3]> = OnceLock::new();
        STATES.get_or_init(|| {
            let m = model();
            let pl = crate::experiment::paper().crack_path.path_length;
            [0.0, 25.0, 45.0].map(|clp| m.pinion(clp / 100.0 * pl, 9).unwrap())
        })
    }

    #[test]
    fn a_notch_of_0_01_mm_and_a_slit_give_close_stiffness() {
        // The same path as a slit and as the paper's 0.01 mm notch, pitch point, coarse mesh
        // (sizes × 2; the notch flanks are meshed at ≤ 0.01 mm either way).
        let exp = crate::experiment::paper();
        let pl = exp.crack_path.path_length;
        let with = |fe_crack: FeCrack| {
            let mut opts = exp.model.clone();
            opts.fe_crack = fe_crack;
            let pem = StiffnessModel::new(&exp.pair, &exp.crack_path, &opts).unwrap();
            FeToothModel::new(
                &pem,
                &exp.pair,
                &exp.crack_path,
                exp.operating.input_torque,
                MeshSettings::converged().scaled(2.0),
            )
        };
        let (slit, notch) = (with(FeCrack::Slit), with(FeCrack::Notch));
        for clp in [25.0, 45.0] {
            let q = clp / 100.0 * pl;
            let s = slit.convergence(q, &[1.0]).unwrap()[0];
            let n = notch.convergence(q, &[1.0]).unwrap()[0];
            // The notch removes a sliver of material: a little softer, within 1 %.
            assert!(n.centre_line <= s.centre_line * 1.001, "CLP {clp}");
            assert!(
                (n.centre_line / s.centre_line - 1.0).abs() < 0.01,
                "CLP {clp}"
            );
            assert!(
                (n.load_point / s.load_point - 1.0).abs() < 0.01,
                "CLP {clp}"
            );
        }
    }

    #[test]
    fn the_gear_tooth_and_the_chain_fits_come_from_the_same_fe_problem() {
        // A coarse mesh (every size × 2): the gear's healthy tooth against its PEM, the fits of
        // the chain, one solve per distinct crack state.
        let m = model_with(
            MeshSettings::converged().scaled(2.0),
            Elasticity::PlaneStress,
        );
        let pl = crate::experiment::paper().crack_path.path_length;
        let fits = m.fitted_teeth(&[0.0, 0.25 * pl, 0.0, 0.25 * pl]).unwrap();
        assert_eq!(fits.pinion.len(), 2);
        let gear = m.pem.tooth(Gear::Gear, 0.0).unwrap();
        for (&r, &k) in fits.gear.ar.iter().zip(&fits.gear.k) {
            let a = m
                .pem
                .ratio_positions(Gear::Gear, 9, m.pem.options().angle_ratio)
                [(r * 8.0).round() as usize]
                .1;
            let pem = gear.stiffness(a).unwrap();
            assert!(
                (k - pem).abs() < 0.15 * pem,
                "gear AR {r}: FE {k:e} PEM {pem:e}"
            );
        }
        for f in fits.pinion.values().chain([&fits.gear]) {
            assert!(f.max_residual < 0.01, "{}", f.max_residual);
        }
        let healthy = &fits.pinion[&m.pem.crack_key(0.0).unwrap()];
        let cracked = &fits.pinion[&m.pem.crack_key(0.25 * pl).unwrap()];
        assert!(cracked.at_ratio(0.0) < healthy.at_ratio(0.0));
    }

    #[test]
    fn load_positions_follow_the_stiffness_ratio_curve() {
        let [healthy, ..] = paper_states();
        let m = model();
        let tooth = &m.pem.mesh().pinion;
        let p = &healthy.fe.positions;
        assert_eq!(p.len(), 9);
        assert!((p[0].radius - tooth.base_radius).abs() < 1e-12);
        assert!((p[8].radius - tooth.tip_radius).abs() < 1e-12);
        for (i, lp) in p.iter().enumerate() {
            assert!((lp.ar - i as f64 / 8.0).abs() < 1e-15);
            // The centre-line point is on the line of action through the load point.
            let v = [
                lp.centre_line_point[0] - lp.point[0],
                lp.centre_line_point[1] - lp.point[1],
            ];
            assert!((v[0] * lp.direction[1] - v[1] * lp.direction[0]).abs() < 1e-15);
            assert_eq!(lp.centre_line_point[0], 0.0);
            assert!(lp.half_width >= MIN_HALF_WIDTH && lp.half_width < 0.1e-3);
        }
        // The pitch-point Hertz half-width: b = sqrt(4 F R*/(π L E*)) by hand.
        let mesh = m.pem.mesh();
        let (r1, r2) = (mesh.s_p, mesh.l_fi - mesh.s_p);
        let b = hertz_half_width(m.contact.force, r1, r2, 0.02, 2e11, 0.3);
        let by_hand = (4.0 * 2128.36 * (r1 * r2 / (r1 + r2)) * 2.0 * 0.91
            / (std::f64::consts::PI * 0.02 * 2e11))
            .sqrt();
        assert!((b - by_hand).abs() < 1e-5 * b, "{b} vs {by_hand}");
    }

    #[test]
    fn healthy_tooth_agrees_with_the_potential_energy_model() {
        let [healthy, ..] = paper_states();
        let fe = &healthy.fe;
        assert!(fe.min_angle_deg >= 29.9, "{}", fe.min_angle_deg);
        for i in 0..9 {
            let (pem, cl, lp) = (healthy.pem[i], fe.centre_line[i], fe.load_point[i]);
            // Same problem (bending + shear + axial + foundation): within 10 %.
            assert!(
                (cl - pem).abs() < 0.1 * pem,
                "AR {i}/8: FE {cl:e} PEM {pem:e}"
            );
            // The load point adds the local contact deformation.
            assert!(lp < cl, "AR {i}/8");
        }
        // From AR = 1/8 to the tip the tooth softens.
        assert!(fe.centre_line[1..].windows(2).all(|w| w[1] < w[0]));
    }

    #[test]
    fn cracks_soften_the_tooth_more_by_fe_than_by_the_pem_near_the_root() {
        let [h, c25, c45] = paper_states();
        for i in 0..9 {
            let measures: [fn(&ToothFeResult, usize) -> f64; 2] =
                [|r, i| r.centre_line[i], |r, i| r.load_point[i]];
            for f in measures {
                assert!(
                    f(&c45.fe, i) < f(&c25.fe, i) && f(&c25.fe, i) < f(&h.fe, i),
                    "AR {i}/8"
                );
            }
        }
        // The PEM's foundation term ignores the crack (docs/model.md P12): at the lowest position
        // the FE loses more stiffness.
        let fe_drop = 1.0 - c45.fe.centre_line[0] / h.fe.centre_line[0];
        let pem_drop = 1.0 - c45.pem[0] / h.pem[0];
        assert!(fe_drop > pem_drop, "FE {fe_drop} PEM {pem_drop}");
        // The slit opens: the cracked mesh has more nodes at the same positions.
        assert!(c45.fe.dofs > h.fe.dofs);
    }

    #[test]
    fn stiffness_at_the_pitch_point_is_converged() {
        let m = model();
        let pl = crate::experiment::paper().crack_path.path_length;
        for clp in [0.0, 45.0] {
            let levels = m
                .convergence(clp / 100.0 * pl, &[1.0, std::f64::consts::FRAC_1_SQRT_2])
                .unwrap();
            assert!(levels[1].dofs > levels[0].dofs);
            let measures: [fn(&ConvergenceLevel) -> f64; 2] = [|l| l.load_point, |l| l.centre_line];
            for k in measures {
                let change = (k(&levels[1]) - k(&levels[0])).abs() / k(&levels[1]);
                assert!(
                    change < 0.005,
                    "CLP {clp}: last refinement changes K by {:.3} %",
                    change * 100.0
                );
            }
        }
    }

    #[test]
    fn plane_strain_is_stiffer_than_plane_stress() {
        let coarse = MeshSettings::converged().scaled(2.0);
        let stress = model_with(coarse, Elasticity::PlaneStress)
            .pinion(0.0, 2)
            .unwrap();
        let strain = model_with(coarse, Elasticity::PlaneStrain)
            .pinion(0.0, 2)
            .unwrap();
        for i in 0..2 {
            let ratio = strain.fe.centre_line[i] / stress.fe.centre_line[i];
            // Stiffer, but by less than the bending modulus ratio 1/(1 − ν²) = 1.099: the
            // shear modulus is the same in both.
            assert!(ratio > 1.02 && ratio < 1.099, "{ratio}");
        }
    }

    #[test]
    fn bad_inputs_are_errors() {
        let m = model();
        let tooth = &m.pem.mesh().pinion;
        let none: [(f64, f64); 0] = [];
        assert!(tooth_stiffness(tooth, &m.material, &m.contact, &none, None, &m.settings).is_err());
        let mut c = m.contact;
        c.force = 0.0;
        assert!(tooth_stiffness(tooth, &m.material, &c, &[(0.5, 0.3)], None, &m.settings).is_err());
    }
}
