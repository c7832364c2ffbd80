//! The domain of the paper's finite-element problem (docs/model.md §3.5): the graded size field,
//! the loaded tooth's boundary with its load patches, the whole gear's outer loop, the crack as a
//! slit or a notch, the fixed bore and the Hertzian pressure loads.

use super::FeError;
use super::element::Material;
use super::mesh::{Domain, Mesh, graded_polyline, polyline_distance};
use super::solve::add_edge_loads;
use crate::crack::CrackPath;
use crate::geometry::{ToothGeometry, ToothOutline};
use crate::params::FeCrack;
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

/// (x, y) rotated clockwise by g about the origin: polar angle β from +y grows by g.
pub(super) fn rotate(p: [f64; 2], g: f64) -> [f64; 2] {
    let (s, c) = g.sin_cos();
    [p[0] * c + p[1] * s, -p[0] * s + p[1] * c]
}

pub(super) fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Cumulative arc length of a polyline.
pub(super) fn arc_lengths(line: &[[f64; 2]]) -> Vec<f64> {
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
pub(super) fn project(line: &[[f64; 2]], cum: &[f64], p: [f64; 2]) -> f64 {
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
pub(super) fn insert_at(line: &[[f64; 2]], targets: &[f64]) -> (Vec<[f64; 2]>, Vec<usize>) {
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
pub(super) struct SizeField<'a> {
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
pub(super) const FINE_OUTLINE: usize = 400;
pub(super) const COARSE_OUTLINE: usize = 24;

/// Everything the loads need about the loaded tooth's boundary.
pub(super) struct LoadedBoundary {
    /// The final (resampled) polyline of tooth 0 from its left fillet foot to its right one.
    pub(super) line: Vec<[f64; 2]>,
    pub(super) cum: Vec<f64>,
    /// Arc length of each load point on `line`.
    pub(super) centres: Vec<f64>,
    /// Distance (m) within which a node lies on `line` or at a load point.
    pub(super) tol: f64,
}

/// Number of runs of a tooth outline from its left fillet foot to its right one: all but the
/// closing root arc (seven with radial flanks, five when the fillet meets the involute).
pub(super) fn flank_runs(outline: &ToothOutline) -> usize {
    outline.runs.len() - 1
}

/// The loaded tooth's fine boundary from its left fillet foot to its right one, with vertices at
/// the load points and the patch ends (± b); returns it, its hard points (run junctions, patch
/// points) and the crack mouth (the top of the right fillet).
pub(super) fn loaded_tooth_line(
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
pub(super) fn outer_loop(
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

pub(super) fn unit(v: [f64; 2]) -> [f64; 2] {
    let l = v[0].hypot(v[1]);
    [v[0] / l, v[1] / l]
}

/// The loaded tooth's boundary `line` with a notch of width `w` cut along the crack polyline
/// `crack` (mouth = a vertex of `line`, then to the tip): the two flanks of the notch at ± w/2
/// from the path, a semicircular end whose far point is the crack tip (docs/model.md §3.5).
pub(super) fn with_notch(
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
pub(super) fn gear_domain(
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
pub(super) fn fixed_bore(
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
pub(super) fn pressure_load(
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
