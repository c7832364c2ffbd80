//! Meshing: constrained Delaunay triangulation with Ruppert–Chew refinement (the `spade` crate),
//! traction-free slits by duplicated nodes, and quadratic (6-node) triangles (docs/model.md §3.5).
//!
//! Quality bound: spade's refinement keeps every triangle's minimum angle above the requested
//! limit (30° here, circumradius / shortest edge ≤ 1), except next to input angles between
//! constraint edges that are already smaller; [`Mesh::min_angle`] reports the angle reached.
//! Grading comes from the boundary: the caller discretises boundaries and slits with a size
//! function ([`graded_polyline`]), the refinement then grades the interior from those spacings up
//! to the largest allowed triangle area.

use super::FeError;
use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
};
use std::collections::{HashMap, VecDeque};

/// A mesh of 6-node triangles.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Node positions (m): the corner nodes first, then the midside nodes.
    pub nodes: Vec<[f64; 2]>,
    /// Elements: corners counter-clockwise, then the midside nodes of edges 0–1, 1–2, 2–0.
    pub elements: Vec<[usize; 6]>,
    /// Number of corner nodes (nodes `0..corners`).
    pub corners: usize,
}

/// A plane region to mesh: closed boundary loops and open slits.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Domain {
    /// Closed loops (the last point not repeated), any orientation: the outer boundary and the
    /// holes. A point is inside the domain when it is inside an odd number of loops.
    pub loops: Vec<Vec<[f64; 2]>>,
    /// Open polylines inside the domain that become traction-free slits: the first point (the
    /// mouth) lies on a loop and is duplicated with the rest, the last point (the tip) is shared.
    pub slits: Vec<Vec<[f64; 2]>>,
}

/// Refinement settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefineOptions {
    /// Minimum angle the refinement keeps (degrees, ≤ 30 for guaranteed termination).
    pub min_angle_deg: f64,
    /// Largest triangle area (m²).
    pub max_area: f64,
    /// Cap on the vertices the refinement may add.
    pub max_extra_vertices: usize,
}

/// Signed area ×2 of triangle (a, b, c), positive counter-clockwise.
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Distance from p to segment ab and the signed side (cross product sign, + = left of a→b).
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> (f64, f64) {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l2 = d[0] * d[0] + d[1] * d[1];
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = [a[0] + t * d[0], a[1] + t * d[1]];
    ((p[0] - q[0]).hypot(p[1] - q[1]), orient(a, b, p))
}

/// Distance from p to a polyline and the side of its nearest segment.
pub(crate) fn polyline_distance(p: [f64; 2], line: &[[f64; 2]]) -> (f64, f64) {
    line.windows(2)
        .map(|w| segment_distance(p, w[0], w[1]))
        .fold(
            (f64::INFINITY, 0.0),
            |best, x| if x.0 < best.0 { x } else { best },
        )
}

/// Even–odd point-in-polygon test of p against a closed loop.
fn inside_loop(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Resamples an open polyline (both end points kept) so that the spacing follows `size(x)`:
/// the points are equally spaced in τ = ∫ ds / size.
pub fn graded_polyline(line: &[[f64; 2]], size: impl Fn([f64; 2]) -> f64) -> Vec<[f64; 2]> {
    if line.len() < 2 {
        return line.to_vec();
    }
    // Cumulative τ at sub-points of every segment (midpoint rule on pieces ≤ size/8).
    let mut pts = vec![line[0]];
    let mut tau = vec![0.0];
    for w in line.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let h = size([(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]);
        let pieces = ((8.0 * len / h).ceil() as usize).max(1);
        for k in 1..=pieces {
            let f0 = (k as f64 - 0.5) / pieces as f64;
            let f1 = k as f64 / pieces as f64;
            let mid = [a[0] + f0 * (b[0] - a[0]), a[1] + f0 * (b[1] - a[1])];
            let t = tau.last().unwrap() + len / pieces as f64 / size(mid);
            pts.push([a[0] + f1 * (b[0] - a[0]), a[1] + f1 * (b[1] - a[1])]);
            tau.push(t);
        }
    }
    let total = *tau.last().unwrap();
    let n = (total.round() as usize).max(1);
    let mut out = Vec::with_capacity(n + 1);
    out.push(line[0]);
    let mut j = 0;
    for k in 1..n {
        let target = total * k as f64 / n as f64;
        while tau[j + 1] < target {
            j += 1;
        }
        let f = (target - tau[j]) / (tau[j + 1] - tau[j]);
        let (a, b) = (pts[j], pts[j + 1]);
        out.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]);
    }
    out.push(*line.last().unwrap());
    out
}

/// Triangulates `domain` (constrained Delaunay + refinement), opens the slits and adds the
/// midside nodes. Fails when constraint edges cross or the refinement runs out of vertices.
pub fn triangulate(domain: &Domain, opts: &RefineOptions) -> Result<Mesh, FeError> {
    let mut vertices: Vec<Point2<f64>> = Vec::new();
    let mut edges: Vec<[usize; 2]> = Vec::new();
    for lp in &domain.loops {
        let base = vertices.len();
        vertices.extend(lp.iter().map(|p| Point2::new(p[0], p[1])));
        let n = lp.len();
        edges.extend((0..n).map(|i| [base + i, base + (i + 1) % n]));
    }
    for sl in &domain.slits {
        let base = vertices.len();
        vertices.extend(sl.iter().map(|p| Point2::new(p[0], p[1])));
        edges.extend((1..sl.len()).map(|i| [base + i - 1, base + i]));
    }
    let mut conflicts = 0usize;
    let mut cdt: ConstrainedDelaunayTriangulation<Point2<f64>> =
        ConstrainedDelaunayTriangulation::try_bulk_load_cdt(vertices, edges, |_| conflicts += 1)
            .map_err(|e| FeError::Mesh(format!("triangulation failed: {e:?}")))?;
    if conflicts > 0 {
        return Err(FeError::Mesh(format!(
            "{conflicts} boundary or crack edges cross each other"
        )));
    }
    let result = cdt.refine(
        RefinementParameters::<f64>::new()
            .with_angle_limit(AngleLimit::from_deg(opts.min_angle_deg))
            .with_max_allowed_area(opts.max_area)
            .with_max_additional_vertices(opts.max_extra_vertices),
    );
    if !result.refinement_complete {
        return Err(FeError::Mesh(format!(
            "the mesh refinement needed more than {} extra vertices; coarsen the mesh",
            opts.max_extra_vertices
        )));
    }
    // Scale for the on-slit tolerance.
    let scale = domain
        .loops
        .iter()
        .flatten()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()));
    let tol = 1e-9 * scale.max(1e-300);
    let xy = |p: Point2<f64>| [p.x, p.y];
    let on_slit = |p: [f64; 2]| {
        domain
            .slits
            .iter()
            .position(|sl| polyline_distance(p, sl).0 <= tol)
    };
    // Components of faces connected across non-constraint and slit edges.
    let nf = cdt.num_inner_faces();
    let mut comp = vec![usize::MAX; nf];
    let mut inside_comp: Vec<bool> = Vec::new();
    for face in cdt.inner_faces() {
        let f0 = face.fix().index() - 1; // index 0 is the outer face
        if comp[f0] != usize::MAX {
            continue;
        }
        let c = inside_comp.len();
        let [a, b, cc] = face.positions();
        let centroid = [(a.x + b.x + cc.x) / 3.0, (a.y + b.y + cc.y) / 3.0];
        let count = domain
            .loops
            .iter()
            .filter(|lp| inside_loop(centroid, lp))
            .count();
        inside_comp.push(count % 2 == 1);
        comp[f0] = c;
        let mut queue = VecDeque::from([face]);
        while let Some(f) = queue.pop_front() {
            for e in f.adjacent_edges() {
                if e.is_constraint_edge() {
                    let [p, q] = e.positions().map(xy);
                    let slit = on_slit(p).is_some() && on_slit(q).is_some();
                    if !slit {
                        continue;
                    }
                }
                if let Some(g) = e.rev().face().as_inner() {
                    let gi = g.fix().index() - 1;
                    if comp[gi] == usize::MAX {
                        comp[gi] = c;
                        queue.push_back(g);
                    }
                }
            }
        }
    }
    // Corner nodes and triangles of the domain.
    let mut node_of = vec![usize::MAX; cdt.num_vertices()];
    let mut nodes: Vec<[f64; 2]> = Vec::new();
    let mut tris: Vec<[usize; 3]> = Vec::new();
    for face in cdt.inner_faces() {
        if !inside_comp[comp[face.fix().index() - 1]] {
            continue;
        }
        let vs = face.vertices();
        let mut t = [0usize; 3];
        for (k, v) in vs.iter().enumerate() {
            let vi = v.fix().index();
            if node_of[vi] == usize::MAX {
                node_of[vi] = nodes.len();
                nodes.push(xy(v.position()));
            }
            t[k] = node_of[vi];
        }
        tris.push(t);
    }
    if tris.is_empty() {
        return Err(FeError::Mesh("the domain has no area".into()));
    }
    open_slits(&domain.slits, tol, &mut nodes, &mut tris);
    Ok(with_midside_nodes(nodes, &tris))
}

/// Duplicates the nodes on each slit (all but its tip) for the triangles on its right-hand side.
fn open_slits(
    slits: &[Vec<[f64; 2]>],
    tol: f64,
    nodes: &mut Vec<[f64; 2]>,
    tris: &mut [[usize; 3]],
) {
    for sl in slits {
        let Some(&tip) = sl.last() else { continue };
        let n0 = nodes.len();
        let on: Vec<bool> = nodes
            .iter()
            .map(|&p| {
                polyline_distance(p, sl).0 <= tol && (p[0] - tip[0]).hypot(p[1] - tip[1]) > tol
            })
            .collect();
        let mut twin: HashMap<usize, usize> = HashMap::new();
        for t in tris.iter_mut() {
            if !t.iter().any(|&v| v < n0 && on[v]) {
                continue;
            }
            let c = [
                (nodes[t[0]][0] + nodes[t[1]][0] + nodes[t[2]][0]) / 3.0,
                (nodes[t[0]][1] + nodes[t[1]][1] + nodes[t[2]][1]) / 3.0,
            ];
            if polyline_distance(c, sl).1 >= 0.0 {
                continue;
            }
            for v in t.iter_mut() {
                if *v < n0 && on[*v] {
                    let p = nodes[*v];
                    let len = nodes.len();
                    let w = *twin.entry(*v).or_insert(len);
                    if w == len {
                        nodes.push(p);
                    }
                    *v = w;
                }
            }
        }
    }
}

/// Adds one midside node per edge (at the chord midpoint).
fn with_midside_nodes(mut nodes: Vec<[f64; 2]>, tris: &[[usize; 3]]) -> Mesh {
    let corners = nodes.len();
    let mut mid: HashMap<(usize, usize), usize> = HashMap::with_capacity(tris.len() * 2);
    let mut elements = Vec::with_capacity(tris.len());
    for t in tris {
        let mut m = [0usize; 3];
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let key = (a.min(b), a.max(b));
            m[k] = *mid.entry(key).or_insert_with(|| {
                let (p, q) = (nodes[a], nodes[b]);
                nodes.push([(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0]);
                nodes.len() - 1
            });
        }
        elements.push([t[0], t[1], t[2], m[0], m[1], m[2]]);
    }
    Mesh {
        nodes,
        elements,
        corners,
    }
}

impl Mesh {
    /// Degrees of freedom (two per node).
    pub fn dofs(&self) -> usize {
        2 * self.nodes.len()
    }

    /// Element `e`'s node positions.
    pub fn element_nodes(&self, e: usize) -> [[f64; 2]; 6] {
        self.elements[e].map(|n| self.nodes[n])
    }

    /// Edges that belong to one element only, as (start, end, midside) with the element on the
    /// left (counter-clockwise around the material), slit faces included.
    pub fn boundary_edges(&self) -> Vec<[usize; 3]> {
        let mut count: HashMap<(usize, usize), (usize, [usize; 3])> = HashMap::new();
        for el in &self.elements {
            for k in 0..3 {
                let (a, b, m) = (el[k], el[(k + 1) % 3], el[3 + k]);
                count
                    .entry((a.min(b), a.max(b)))
                    .and_modify(|e| e.0 += 1)
                    .or_insert((1, [a, b, m]));
            }
        }
        let mut out: Vec<[usize; 3]> = count
            .into_values()
            .filter(|(c, _)| *c == 1)
            .map(|(_, e)| e)
            .collect();
        out.sort_unstable();
        out
    }

    /// The element containing `p` and the natural coordinates (ξ, η) of p in it (straight-sided
    /// elements), or `None` outside the mesh.
    pub fn locate(&self, p: [f64; 2]) -> Option<(usize, [f64; 2])> {
        let mut best: Option<(usize, [f64; 2], f64)> = None;
        for (e, el) in self.elements.iter().enumerate() {
            let (a, b, c) = (self.nodes[el[0]], self.nodes[el[1]], self.nodes[el[2]]);
            let det = orient(a, b, c);
            let xi = orient(a, p, c) / det;
            let eta = orient(a, b, p) / det;
            let worst = xi.min(eta).min(1.0 - xi - eta);
            if worst >= 0.0 {
                return Some((e, [xi, eta]));
            }
            if best.is_none_or(|b| worst > b.2) {
                best = Some((e, [xi, eta], worst));
            }
        }
        // On an edge, within round-off.
        best.filter(|b| b.2 > -1e-9).map(|b| (b.0, b.1))
    }

    /// Displacement at `p` from the nodal displacement vector `u` (u_x, u_y per node).
    pub fn displacement_at(&self, u: &[f64], p: [f64; 2]) -> Option<[f64; 2]> {
        let (e, [xi, eta]) = self.locate(p)?;
        let n = super::element::shape(xi, eta);
        let mut out = [0.0; 2];
        for (k, &node) in self.elements[e].iter().enumerate() {
            out[0] += n[k] * u[2 * node];
            out[1] += n[k] * u[2 * node + 1];
        }
        Some(out)
    }

    /// Smallest interior angle of the corner triangles (degrees).
    pub fn min_angle(&self) -> f64 {
        let mut min = f64::INFINITY;
        for el in &self.elements {
            let p = [self.nodes[el[0]], self.nodes[el[1]], self.nodes[el[2]]];
            for k in 0..3 {
                let (a, b, c) = (p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
                let u = [b[0] - a[0], b[1] - a[1]];
                let v = [c[0] - a[0], c[1] - a[1]];
                let cos = (u[0] * v[0] + u[1] * v[1]) / (u[0].hypot(u[1]) * v[0].hypot(v[1]));
                min = min.min(cos.clamp(-1.0, 1.0).acos().to_degrees());
            }
        }
        min
    }

    /// Total area of the mesh (m²), from the corner triangles.
    pub fn area(&self) -> f64 {
        self.elements
            .iter()
            .map(|el| orient(self.nodes[el[0]], self.nodes[el[1]], self.nodes[el[2]]) / 2.0)
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(n: usize) -> Vec<[f64; 2]> {
        let side = |a: [f64; 2], b: [f64; 2]| {
            (0..n).map(move |i| {
                let f = i as f64 / n as f64;
                [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
            })
        };
        side([0.0, 0.0], [1.0, 0.0])
            .chain(side([1.0, 0.0], [1.0, 1.0]))
            .chain(side([1.0, 1.0], [0.0, 1.0]))
            .chain(side([0.0, 1.0], [0.0, 0.0]))
            .collect()
    }

    fn opts() -> RefineOptions {
        RefineOptions {
            min_angle_deg: 30.0,
            max_area: 0.01,
            max_extra_vertices: 100_000,
        }
    }

    #[test]
    fn square_with_a_hole_meets_the_quality_bound() {
        let hole: Vec<[f64; 2]> = (0..32)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 32.0;
                [0.5 + 0.2 * a.cos(), 0.5 + 0.2 * a.sin()]
            })
            .collect();
        let d = Domain {
            loops: vec![square(8), hole.clone()],
            slits: vec![],
        };
        let m = triangulate(&d, &opts()).unwrap();
        let poly_hole: f64 = (0..32)
            .map(|i| {
                let (a, b) = (hole[i], hole[(i + 1) % 32]);
                (a[0] * b[1] - b[0] * a[1]) / 2.0
            })
            .sum();
        assert!((m.area() - (1.0 - poly_hole)).abs() < 1e-12, "{}", m.area());
        assert!(m.min_angle() >= 30.0 - 1e-9, "{}", m.min_angle());
        assert!(
            m.elements
                .iter()
                .all(|el| el.iter().all(|&n| n < m.nodes.len()))
        );
        // Every corner node is used; midside nodes sit at chord midpoints.
        for el in &m.elements {
            for k in 0..3 {
                let (a, b, c) = (m.nodes[el[k]], m.nodes[el[(k + 1) % 3]], m.nodes[el[3 + k]]);
                assert!((c[0] - (a[0] + b[0]) / 2.0).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn a_slit_duplicates_all_nodes_but_the_tip() {
        let slit = graded_polyline(&[[0.0, 0.5], [0.5, 0.5]], |_| 0.05);
        assert_eq!(slit.len(), 11);
        let d = Domain {
            loops: vec![square(10)],
            slits: vec![slit.clone()],
        };
        let m = triangulate(&d, &opts()).unwrap();
        // Nodes at the same position as a slit corner node: twice except the tip.
        let corner_twins = |p: [f64; 2]| {
            m.nodes[..m.corners]
                .iter()
                .chain(&m.nodes[m.corners..])
                .filter(|q| (q[0] - p[0]).abs() < 1e-12 && (q[1] - p[1]).abs() < 1e-12)
                .count()
        };
        for p in &slit[..slit.len() - 1] {
            assert_eq!(corner_twins(*p), 2, "{p:?}");
        }
        assert_eq!(corner_twins(slit[slit.len() - 1]), 1);
        // The slit faces are boundary edges: the outer square (4 × 1 m) plus both slit faces.
        let len: f64 = m
            .boundary_edges()
            .iter()
            .map(|e| {
                let (a, b) = (m.nodes[e[0]], m.nodes[e[1]]);
                (a[0] - b[0]).hypot(a[1] - b[1])
            })
            .sum();
        assert!((len - 5.0).abs() < 1e-12, "{len}");
    }

    #[test]
    fn graded_polyline_follows_the_size() {
        let line = [[0.0, 0.0], [1.0, 0.0]];
        let pts = graded_polyline(&line, |p| 0.01 + 0.2 * p[0]);
        assert_eq!(pts.first(), Some(&[0.0, 0.0]));
        assert_eq!(pts.last(), Some(&[1.0, 0.0]));
        let first = pts[1][0] - pts[0][0];
        let last = pts[pts.len() - 1][0] - pts[pts.len() - 2][0];
        assert!(first < 0.015 && last > 0.15, "{first} {last}");
    }

    #[test]
    fn crossing_constraints_are_an_error() {
        let d = Domain {
            loops: vec![square(4)],
            slits: vec![vec![[0.6, -0.5], [0.6, 0.5]]],
        };
        assert!(triangulate(&d, &opts()).is_err());
    }
}
