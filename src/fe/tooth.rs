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
use crate::params::{CrackPathParams, PairParams};
use crate::stiffness::StiffnessModel;
use std::f64::consts::TAU;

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

/// The loaded tooth's fine boundary from its left fillet foot to its right one, with vertices at
/// the load points and the patch ends (± b); returns it, its hard points (run junctions, patch
/// points) and the crack mouth (the top of the right fillet).
fn loaded_tooth_line(
    fine: &ToothOutline,
    positions: &[LoadPosition],
) -> (Vec<[f64; 2]>, Vec<usize>, [f64; 2]) {
    let runs = &fine.runs;
    // Tooth 0 from the left foot to the right foot (runs 0..=6), run junctions as hard points.
    let t0_end = runs[6].last;
    let mut t0: Vec<[f64; 2]> = fine.points[..=t0_end].to_vec();
    let mut hard: Vec<usize> = runs[..7].iter().map(|r| r.first).chain([t0_end]).collect();
    // Crack mouth = the junction of the right radial flank and fillet (the top of the fillet).
    let mouth_index = runs[6].first;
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
        for run in &coarse.runs[..7] {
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

/// Builds the gear domain: the outer loop of all teeth, the bore, the crack slit.
fn gear_domain(
    tooth: &ToothGeometry,
    positions: &[LoadPosition],
    crack: Option<&CrackPath>,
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
    let root_lines = [0usize, 6]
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
    let outer = outer_loop(tooth, &coarse, &t0_final, &field, settings);
    // Bore.
    let n_bore = ((TAU * tooth.bore_radius / settings.body).ceil() as usize).max(32);
    let bore: Vec<[f64; 2]> = (0..n_bore)
        .map(|i| {
            let b = TAU * i as f64 / n_bore as f64;
            [tooth.bore_radius * b.sin(), tooth.bore_radius * b.cos()]
        })
        .collect();
    let slits = crack_line
        .as_ref()
        .map(|c| vec![graded_polyline(c, |p| field.at(p))])
        .unwrap_or_default();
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
    crack: Option<&CrackPath>,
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
    let (domain, boundary) = gear_domain(tooth, &loads, crack, settings)?;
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
    pub fe: ToothFeResult,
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
        let pos: Vec<(f64, f64)> = curve
            .ar
            .iter()
            .copied()
            .zip(curve.alpha1.iter().copied())
            .collect();
        let crack = self.crack_path(crack_length)?;
        let fe = tooth_stiffness(
            &self.pem.mesh().pinion,
            &self.material,
            &self.contact,
            &pos,
            Some(&crack),
            &self.settings,
        )?;
        Ok(ToothComparison {
            crack,
            pem: curve.stiffness,
            fe,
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
                    Some(&crack),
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
