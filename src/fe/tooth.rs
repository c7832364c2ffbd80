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
use crate::geometry::ToothGeometry;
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
    // Size field.
    let crack_line: Option<Vec<[f64; 2]>> = crack.filter(|c| !c.is_healthy()).map(|c| {
        let mut pts = c.points();
        pts[0] = mouth;
        pts
    });
    let root_lines = [0usize, 6]
        .iter()
        .map(|&k| fine.run_points(&runs[k]).to_vec())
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
    let mut outer: Vec<[f64; 2]> = t0_final.clone();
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
        },
    ))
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
    // The bore: boundary edges with both corners on the bore circle, all three nodes fixed.
    let on_bore = |n: usize| {
        (mesh.nodes[n][0].hypot(mesh.nodes[n][1]) - tooth.bore_radius).abs()
            < 1e-9 * tooth.bore_radius
    };
    let mut fixed = vec![false; mesh.dofs()];
    for e in edges.iter().filter(|e| on_bore(e[0]) && on_bore(e[1])) {
        for &n in e {
            fixed[2 * n] = true;
            fixed[2 * n + 1] = true;
        }
    }
    let fact = Factorised::new(&mesh, material, &fixed)?;
    // Loads: a semi-elliptic pressure p(s) = p0 sqrt(1 − ((s − s_c)/b)²), p0 = 2F/(π b L),
    // along the boundary arc length s of the loaded tooth, acting in the force direction.
    let tol = 1e-9 * tooth.tip_radius;
    let mut rhs = Vec::with_capacity(loads.len());
    let mut load_nodes = Vec::with_capacity(loads.len());
    for (i, lp) in loads.iter().enumerate() {
        let (sc, b) = (boundary.centres[i], lp.half_width);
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
            &mesh,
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
        if !(total > 0.5 * contact.force) {
            return Err(FeError::Mesh(format!(
                "the load patch at AR = {:.3} carries {total} N of {} N",
                lp.ar, contact.force
            )));
        }
        f.iter_mut().for_each(|v| *v *= contact.force / total);
        rhs.push(f);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::MeshGeometry;
    use crate::stiffness::StiffnessModel;

    pub(crate) struct Paper {
        pub model: StiffnessModel,
        pub material: Material,
        pub contact: Contact,
    }

    pub(crate) fn paper() -> Paper {
        let exp = crate::experiment::paper();
        let model = StiffnessModel::new(&exp.pair, &exp.crack_path, &exp.model).unwrap();
        let mesh: &MeshGeometry = model.mesh();
        let material = Material {
            youngs_modulus: exp.pair.youngs_modulus,
            poisson_ratio: exp.pair.poisson_ratio,
            thickness: exp.pair.face_width,
            elasticity: exp.model.elasticity,
        };
        let contact = Contact {
            force: exp.operating.input_torque / mesh.pinion.base_radius,
            line_of_action_length: mesh.l_fi,
            min_half_width: 0.02e-3,
        };
        Paper {
            model,
            material,
            contact,
        }
    }

    #[test]
    fn healthy_pinion_nine_positions() {
        let p = paper();
        let curve = p
            .model
            .stiffness_ratio_curve(0.0, 9, p.model.options().angle_ratio)
            .unwrap();
        let pos: Vec<(f64, f64)> = curve
            .ar
            .iter()
            .copied()
            .zip(curve.alpha1.iter().copied())
            .collect();
        let t = std::time::Instant::now();
        let r = tooth_stiffness(
            &p.model.mesh().pinion,
            &p.material,
            &p.contact,
            &pos,
            None,
            &MeshSettings::converged(),
        )
        .unwrap();
        eprintln!(
            "{:?} dofs {} min angle {}",
            t.elapsed(),
            r.dofs,
            r.min_angle_deg
        );
        for i in 0..9 {
            eprintln!(
                "AR {:.3} r {:.4} b {:.4} PEM {:.4e} FE lp {:.4e} cl {:.4e}",
                r.positions[i].ar,
                r.positions[i].radius * 1e3,
                r.positions[i].half_width * 1e3,
                curve.stiffness[i],
                r.load_point[i],
                r.centre_line[i]
            );
        }
    }
}
