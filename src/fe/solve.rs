//! Assembly of the global stiffness matrix and its sparse Cholesky factorisation (faer), one
//! factorisation for any number of load cases (docs/model.md §3.5).

use super::FeError;
use super::element::{self, Material};
use super::mesh::Mesh;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Mat, Side};

/// The factorised stiffness matrix of one mesh with some degrees of freedom fixed (u = 0).
#[derive(Debug)]
pub struct Factorised {
    /// Free-DOF index of every DOF, `usize::MAX` for a fixed one.
    free: Vec<usize>,
    free_count: usize,
    llt: Llt<usize, f64>,
}

/// Marks both DOFs of the nodes `nodes` as fixed, in a DOF mask of `mesh`.
pub fn fix_nodes(mesh: &Mesh, nodes: impl IntoIterator<Item = usize>) -> Vec<bool> {
    let mut fixed = vec![false; mesh.dofs()];
    for n in nodes {
        fixed[2 * n] = true;
        fixed[2 * n + 1] = true;
    }
    fixed
}

impl Factorised {
    /// Assembles K = Σ K_e over the free DOFs (lower triangle) and factorises it, K = L Lᵀ.
    /// `fixed[d]` is true for a DOF held at zero. Fails for an inverted element or a singular
    /// (under-constrained) system.
    pub fn new(mesh: &Mesh, material: &Material, fixed: &[bool]) -> Result<Self, FeError> {
        let ndof = mesh.dofs();
        if fixed.len() != ndof {
            return Err(FeError::Solve(format!(
                "the DOF mask has {} entries for {ndof} DOFs",
                fixed.len()
            )));
        }
        let mut free = vec![usize::MAX; ndof];
        let mut free_count = 0;
        for (d, &f) in fixed.iter().enumerate() {
            if !f {
                free[d] = free_count;
                free_count += 1;
            }
        }
        if free_count == 0 {
            return Err(FeError::Solve("every degree of freedom is fixed".into()));
        }
        // Lower-triangle pattern from the node adjacency, column by column (rows sorted).
        let mut adjacent: Vec<Vec<usize>> = vec![Vec::new(); mesh.nodes.len()];
        for el in &mesh.elements {
            for &a in el {
                adjacent[a].extend_from_slice(el);
            }
        }
        let mut col_ptr = Vec::with_capacity(free_count + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0usize);
        for (n, adj) in adjacent.iter_mut().enumerate() {
            adj.sort_unstable();
            adj.dedup();
            for a in 0..2 {
                let c = free[2 * n + a];
                if c == usize::MAX {
                    continue;
                }
                for &m in adj.iter() {
                    for b in 0..2 {
                        let r = free[2 * m + b];
                        if r != usize::MAX && r >= c {
                            row_idx.push(r);
                        }
                    }
                }
                col_ptr.push(row_idx.len());
            }
        }
        drop(adjacent);
        let mut values = vec![0.0; row_idx.len()];
        let d = material.d_matrix();
        for (e, el) in mesh.elements.iter().enumerate() {
            let k = element::stiffness(&mesh.element_nodes(e), &d, material.thickness)
                .ok_or_else(|| FeError::Mesh(format!("element {e} is inverted or degenerate")))?;
            let dofs: [usize; 12] = std::array::from_fn(|i| free[2 * el[i / 2] + i % 2]);
            for c in 0..12 {
                let gc = dofs[c];
                if gc == usize::MAX {
                    continue;
                }
                let rows = &row_idx[col_ptr[gc]..col_ptr[gc + 1]];
                for r in 0..12 {
                    let gr = dofs[r];
                    if gr != usize::MAX && gr >= gc {
                        // The pattern holds every element pair, so the row is there.
                        let at = rows.binary_search(&gr).map_err(|_| {
                            FeError::Solve("internal: the sparsity pattern misses an entry".into())
                        })?;
                        values[col_ptr[gc] + at] += k[r][c];
                    }
                }
            }
        }
        let symbolic =
            SymbolicSparseColMat::new_checked(free_count, free_count, col_ptr, None, row_idx);
        let matrix = SparseColMat::<usize, f64>::new(symbolic, values);
        let llt = matrix.sp_cholesky(Side::Lower).map_err(|e| {
            FeError::Solve(format!(
                "the stiffness matrix is not positive definite (is the body held?): {e:?}"
            ))
        })?;
        Ok(Self {
            free,
            free_count,
            llt,
        })
    }

    /// Number of free DOFs (the size of the factorised system).
    pub fn free_dofs(&self) -> usize {
        self.free_count
    }

    /// Displacements (full DOF vectors, 0 at fixed DOFs) for each load vector (nodal forces,
    /// full DOF vectors; entries at fixed DOFs are reactions and ignored).
    pub fn solve(&self, loads: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let mut rhs = Mat::<f64>::zeros(self.free_count, loads.len());
        for (j, f) in loads.iter().enumerate() {
            for (d, &v) in f.iter().enumerate() {
                let i = self.free[d];
                if i != usize::MAX {
                    rhs[(i, j)] = v;
                }
            }
        }
        self.llt.solve_in_place(rhs.as_mut());
        loads
            .iter()
            .enumerate()
            .map(|(j, f)| {
                (0..f.len())
                    .map(|d| match self.free[d] {
                        usize::MAX => 0.0,
                        i => rhs[(i, j)],
                    })
                    .collect()
            })
            .collect()
    }
}

/// Adds the consistent nodal forces of a traction on boundary edges to `load` (full DOF vector).
/// `traction(edge index, x, s, tangent)` as in [`element::edge_forces`].
pub fn add_edge_loads(
    mesh: &Mesh,
    edges: &[[usize; 3]],
    thickness: f64,
    order: usize,
    load: &mut [f64],
    traction: impl Fn(usize, [f64; 2], f64, [f64; 2]) -> [f64; 2],
) {
    for (i, e) in edges.iter().enumerate() {
        let x = e.map(|n| mesh.nodes[n]);
        let f = element::edge_forces(&x, thickness, order, |p, s, t| traction(i, p, s, t));
        for k in 0..3 {
            load[2 * e[k]] += f[k][0];
            load[2 * e[k] + 1] += f[k][1];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::mesh::{Domain, RefineOptions, graded_polyline, triangulate};
    use crate::params::Elasticity;
    use std::f64::consts::FRAC_PI_2;

    fn steel(thickness: f64, elasticity: Elasticity) -> Material {
        Material {
            youngs_modulus: 2e11,
            poisson_ratio: 0.3,
            thickness,
            elasticity,
        }
    }

    fn rectangle(w: f64, h: f64, size: f64) -> Vec<[f64; 2]> {
        let c = [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]];
        let mut out = Vec::new();
        for k in 0..4 {
            let side = graded_polyline(&[c[k], c[(k + 1) % 4]], |_| size);
            out.extend_from_slice(&side[..side.len() - 1]);
        }
        out
    }

    fn mesh_of(loops: Vec<Vec<[f64; 2]>>, max_area: f64) -> Mesh {
        triangulate(
            &Domain {
                loops,
                slits: vec![],
            },
            &RefineOptions {
                min_angle_deg: 30.0,
                max_area,
                max_extra_vertices: 1_000_000,
            },
        )
        .unwrap()
    }

    /// Patch test: on an unstructured mesh, a linear displacement field imposed on the boundary
    /// is reproduced exactly inside, and the stress is the uniform one.
    #[test]
    fn patch_test_passes_to_round_off() {
        let mesh = mesh_of(vec![rectangle(2.0, 1.0, 0.25)], 0.05);
        assert!(mesh.elements.len() > 20);
        let m = steel(0.01, Elasticity::PlaneStress);
        let exact = |p: [f64; 2]| {
            [
                1e-3 * (0.3 + 2.0 * p[0] - 0.7 * p[1]),
                1e-3 * (-0.2 + 0.5 * p[0] + 1.1 * p[1]),
            ]
        };
        let on_boundary: Vec<bool> = {
            let mut b = vec![false; mesh.nodes.len()];
            for e in mesh.boundary_edges() {
                for n in e {
                    b[n] = true;
                }
            }
            b
        };
        // Prescribed boundary values enter as the load −K_fb u_b: build it with a full solve of
        // K (u_b + u_f) = 0 on the free part, i.e. load = −K u_b restricted to the free DOFs.
        let fixed: Vec<bool> = (0..mesh.dofs()).map(|d| on_boundary[d / 2]).collect();
        let fact = Factorised::new(&mesh, &m, &fixed).unwrap();
        let ub: Vec<f64> = (0..mesh.dofs())
            .map(|d| {
                if on_boundary[d / 2] {
                    exact(mesh.nodes[d / 2])[d % 2]
                } else {
                    0.0
                }
            })
            .collect();
        let mut load = vec![0.0; mesh.dofs()];
        let dm = m.d_matrix();
        for (e, el) in mesh.elements.iter().enumerate() {
            let k = element::stiffness(&mesh.element_nodes(e), &dm, m.thickness).unwrap();
            for r in 0..12 {
                let gr = 2 * el[r / 2] + r % 2;
                for c in 0..12 {
                    load[gr] -= k[r][c] * ub[2 * el[c / 2] + c % 2];
                }
            }
        }
        let u = &fact.solve(&[load])[0];
        let mut worst = 0.0f64;
        for (n, p) in mesh.nodes.iter().enumerate() {
            if !on_boundary[n] {
                let want = exact(*p);
                worst = worst
                    .max((u[2 * n] - want[0]).abs())
                    .max((u[2 * n + 1] - want[1]).abs());
            }
        }
        assert!(worst < 1e-15, "patch test error {worst:e}");
    }

    /// Uniform traction on a free block (held by three DOFs): the uniaxial stress state is exact.
    #[test]
    fn uniform_tension_is_exact() {
        let (w, h) = (2.0, 1.0);
        let mesh = mesh_of(vec![rectangle(w, h, 0.2)], 0.05);
        let m = steel(0.01, Elasticity::PlaneStrain);
        let corner = |x: f64, y: f64| {
            mesh.nodes
                .iter()
                .position(|p| (p[0] - x).abs() < 1e-12 && (p[1] - y).abs() < 1e-12)
                .unwrap()
        };
        let (o, r) = (corner(0.0, 0.0), corner(w, 0.0));
        let mut fixed = vec![false; mesh.dofs()];
        fixed[2 * o] = true;
        fixed[2 * o + 1] = true;
        fixed[2 * r + 1] = true;
        let fact = Factorised::new(&mesh, &m, &fixed).unwrap();
        let sigma = 1e8;
        let edges: Vec<[usize; 3]> = mesh
            .boundary_edges()
            .into_iter()
            .filter(|e| {
                e.iter().all(|&n| {
                    (mesh.nodes[n][0] - w).abs() < 1e-12 || (mesh.nodes[n][0]).abs() < 1e-12
                })
            })
            .collect();
        let mut load = vec![0.0; mesh.dofs()];
        // Outward normal of a counter-clockwise boundary edge with tangent t is (t_y, −t_x).
        add_edge_loads(&mesh, &edges, m.thickness, 3, &mut load, |_, _, _, t| {
            [sigma * t[1], -sigma * t[0]]
        });
        let u = &fact.solve(&[load])[0];
        let nu = m.poisson_ratio;
        let e_prime = m.youngs_modulus / (1.0 - nu * nu);
        let (ex, ey) = (sigma / e_prime, -nu / (1.0 - nu) * sigma / e_prime);
        for (n, p) in mesh.nodes.iter().enumerate() {
            assert!((u[2 * n] - ex * p[0]).abs() < 1e-12 * ex * w, "{n}");
            assert!((u[2 * n + 1] - ey * p[1]).abs() < 1e-12 * ex * w, "{n}");
        }
    }

    /// Cantilever of length ℓ, depth h, clamped at x = 0 (every node there fixed), parabolic
    /// shear load P at x = ℓ: tip deflection against Timoshenko's beam
    /// δ = Pℓ³/(3EI) + Pℓ/(κGA), κ = 5/6, within 1 %.
    #[test]
    fn cantilever_matches_timoshenko_within_one_percent() {
        let (l, h, t) = (10.0e-3, 1.0e-3, 2.0e-3);
        let mesh = mesh_of(vec![rectangle(l, h, 0.1e-3)], 0.02e-6);
        let m = steel(t, Elasticity::PlaneStress);
        let clamped = (0..mesh.nodes.len()).filter(|&n| mesh.nodes[n][0].abs() < 1e-12);
        let fact = Factorised::new(&mesh, &m, &fix_nodes(&mesh, clamped)).unwrap();
        let p = 100.0;
        let area = h * t;
        let end: Vec<[usize; 3]> = mesh
            .boundary_edges()
            .into_iter()
            .filter(|e| e.iter().all(|&n| (mesh.nodes[n][0] - l).abs() < 1e-12))
            .collect();
        let mut load = vec![0.0; mesh.dofs()];
        // τ_xy = 3P/(2A) (1 − (2y/h − 1)²), downwards.
        add_edge_loads(&mesh, &end, t, 4, &mut load, |_, x, _, _| {
            let s = 2.0 * x[1] / h - 1.0;
            [0.0, -1.5 * p / area * (1.0 - s * s)]
        });
        let total: f64 = load.iter().skip(1).step_by(2).sum();
        assert!((total + p).abs() < 1e-9 * p);
        let u = &fact.solve(&[load])[0];
        let tip = mesh.displacement_at(u, [l, h / 2.0]).unwrap();
        let e = m.youngs_modulus;
        let g = e / (2.0 * (1.0 + m.poisson_ratio));
        let i = t * h.powi(3) / 12.0;
        let want = p * l.powi(3) / (3.0 * e * i) + p * l / (5.0 / 6.0 * g * area);
        let err = (-tip[1] - want) / want;
        assert!(
            err.abs() < 0.01,
            "tip {} vs Timoshenko {want}: {:.3} %",
            -tip[1],
            err * 100.0
        );
    }

    /// Thick cylinder a = 10 mm, b = 20 mm under internal pressure p (quarter annulus with
    /// symmetry supports): the radial displacement against Lamé's solution within 0.2 %.
    #[test]
    fn thick_cylinder_matches_lame_within_0_2_percent() {
        let (a, b, p) = (10e-3, 20e-3, 100e6);
        for elasticity in [Elasticity::PlaneStress, Elasticity::PlaneStrain] {
            let arc = |r: f64, n: usize| -> Vec<[f64; 2]> {
                (0..=n)
                    .map(|i| {
                        let t = FRAC_PI_2 * i as f64 / n as f64;
                        [r * t.cos(), r * t.sin()]
                    })
                    .collect()
            };
            let mut lp = arc(b, 96);
            lp.extend(
                graded_polyline(&[[0.0, b], [0.0, a]], |_| 0.5e-3)
                    .into_iter()
                    .skip(1),
            );
            let mut inner = arc(a, 96);
            inner.reverse();
            lp.extend(inner.into_iter().skip(1));
            lp.extend(
                graded_polyline(&[[a, 0.0], [b, 0.0]], |_| 0.5e-3)
                    .into_iter()
                    .skip(1),
            );
            lp.pop();
            let mesh = mesh_of(vec![lp], 0.3e-6);
            let m = steel(1e-3, elasticity);
            let mut fixed = vec![false; mesh.dofs()];
            for (n, q) in mesh.nodes.iter().enumerate() {
                if q[1].abs() < 1e-12 {
                    fixed[2 * n + 1] = true;
                }
                if q[0].abs() < 1e-12 {
                    fixed[2 * n] = true;
                }
            }
            let fact = Factorised::new(&mesh, &m, &fixed).unwrap();
            let radius = |n: usize| mesh.nodes[n][0].hypot(mesh.nodes[n][1]);
            let bore: Vec<[usize; 3]> = mesh
                .boundary_edges()
                .into_iter()
                .filter(|e| e.iter().take(2).all(|&n| (radius(n) - a).abs() < 1e-9))
                .collect();
            let mut load = vec![0.0; mesh.dofs()];
            add_edge_loads(&mesh, &bore, m.thickness, 3, &mut load, |_, _, _, t| {
                [-p * t[1], p * t[0]]
            });
            let u = &fact.solve(&[load])[0];
            let (e, nu) = match elasticity {
                Elasticity::PlaneStress => (m.youngs_modulus, m.poisson_ratio),
                Elasticity::PlaneStrain => {
                    let nu = m.poisson_ratio;
                    (m.youngs_modulus / (1.0 - nu * nu), nu / (1.0 - nu))
                }
            };
            let lame = |r: f64| {
                let k = p * a * a / (b * b - a * a);
                ((1.0 - nu) * k * r + (1.0 + nu) * k * b * b / r) / e
            };
            let mut worst = 0.0f64;
            for (n, q) in mesh.nodes.iter().enumerate().take(mesh.corners) {
                let r = radius(n);
                if (r - a).abs() < 1e-9 || (r - b).abs() < 1e-9 {
                    let ur = (u[2 * n] * q[0] + u[2 * n + 1] * q[1]) / r;
                    worst = worst.max((ur - lame(r)).abs() / lame(r));
                }
            }
            assert!(
                worst < 0.002,
                "{elasticity:?}: Lamé error {:.4} %",
                worst * 100.0
            );
        }
    }
}
