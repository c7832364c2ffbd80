//! The 6-node quadratic triangle (T6) of 2-D linear elasticity, plane stress or plane strain
//! (docs/model.md §3.5).
//!
//! Node order: corners 0, 1, 2 counter-clockwise, then the midside nodes of the edges 0–1, 1–2 and
//! 2–0. Natural coordinates (ξ, η) on the reference triangle (0,0), (1,0), (0,1); area
//! coordinates L0 = 1 − ξ − η, L1 = ξ, L2 = η. The element is isoparametric, so curved
//! (midside-node-displaced) edges are allowed.

use crate::params::Elasticity;

/// Elastic constants and thickness of a 2-D slice: plane stress with thickness = face width, or
/// plane strain (`model.elasticity`, docs/model.md §2.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio ν.
    pub poisson_ratio: f64,
    /// Out-of-plane thickness (m): the face width.
    pub thickness: f64,
    /// Plane stress or plane strain.
    pub elasticity: Elasticity,
}

impl Material {
    /// Constitutive matrix D with σ = D ε, ε = (ε_xx, ε_yy, γ_xy): plane stress
    /// E/(1−ν²)[1 ν 0; ν 1 0; 0 0 (1−ν)/2], plane strain E/((1+ν)(1−2ν))[1−ν ν 0; ν 1−ν 0;
    /// 0 0 (1−2ν)/2] (docs/model.md §2.6).
    pub fn d_matrix(&self) -> [[f64; 3]; 3] {
        let e = self.youngs_modulus;
        let nu = self.poisson_ratio;
        match self.elasticity {
            Elasticity::PlaneStress => {
                let c = e / (1.0 - nu * nu);
                [
                    [c, c * nu, 0.0],
                    [c * nu, c, 0.0],
                    [0.0, 0.0, c * (1.0 - nu) / 2.0],
                ]
            }
            Elasticity::PlaneStrain => {
                let c = e / ((1.0 + nu) * (1.0 - 2.0 * nu));
                [
                    [c * (1.0 - nu), c * nu, 0.0],
                    [c * nu, c * (1.0 - nu), 0.0],
                    [0.0, 0.0, c * (1.0 - 2.0 * nu) / 2.0],
                ]
            }
        }
    }
}

/// Six-point symmetric Gauss rule on the reference triangle, exact for polynomials of degree 4
/// (Dunavant 1985): (ξ, η, weight), the weights summing to the reference area 1/2.
pub const TRIANGLE_RULE: [(f64, f64, f64); 6] = {
    const A: f64 = 0.445_948_490_915_965;
    const WA: f64 = 0.223_381_589_678_011 / 2.0;
    const B: f64 = 0.091_576_213_509_771;
    const WB: f64 = 0.109_951_743_655_322 / 2.0;
    [
        (A, A, WA),
        (1.0 - 2.0 * A, A, WA),
        (A, 1.0 - 2.0 * A, WA),
        (B, B, WB),
        (1.0 - 2.0 * B, B, WB),
        (B, 1.0 - 2.0 * B, WB),
    ]
};

/// The six quadratic shape functions at (ξ, η).
pub fn shape(xi: f64, eta: f64) -> [f64; 6] {
    let l0 = 1.0 - xi - eta;
    let (l1, l2) = (xi, eta);
    [
        l0 * (2.0 * l0 - 1.0),
        l1 * (2.0 * l1 - 1.0),
        l2 * (2.0 * l2 - 1.0),
        4.0 * l0 * l1,
        4.0 * l1 * l2,
        4.0 * l2 * l0,
    ]
}

/// Derivatives of the shape functions: `[dN/dξ, dN/dη]`.
pub fn shape_derivatives(xi: f64, eta: f64) -> [[f64; 6]; 2] {
    let l0 = 1.0 - xi - eta;
    let (l1, l2) = (xi, eta);
    // dL/dξ = (−1, 1, 0), dL/dη = (−1, 0, 1).
    let d = |d0: f64, d1: f64, d2: f64| {
        [
            (4.0 * l0 - 1.0) * d0,
            (4.0 * l1 - 1.0) * d1,
            (4.0 * l2 - 1.0) * d2,
            4.0 * (l0 * d1 + l1 * d0),
            4.0 * (l1 * d2 + l2 * d1),
            4.0 * (l2 * d0 + l0 * d2),
        ]
    };
    [d(-1.0, 1.0, 0.0), d(-1.0, 0.0, 1.0)]
}

/// Cartesian shape-function gradients and the Jacobian determinant at (ξ, η); `None` when the
/// mapping is not positive there (an inverted or degenerate element).
pub fn gradients(x: &[[f64; 2]; 6], xi: f64, eta: f64) -> Option<([[f64; 6]; 2], f64)> {
    let dn = shape_derivatives(xi, eta);
    let mut j = [[0.0; 2]; 2]; // j[a][b] = d x_b / d ξ_a
    for k in 0..6 {
        for a in 0..2 {
            j[a][0] += dn[a][k] * x[k][0];
            j[a][1] += dn[a][k] * x[k][1];
        }
    }
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if det.is_nan() || det <= 0.0 {
        return None;
    }
    let inv = [
        [j[1][1] / det, -j[0][1] / det],
        [-j[1][0] / det, j[0][0] / det],
    ];
    let mut g = [[0.0; 6]; 2];
    for k in 0..6 {
        // [dN/dx, dN/dy] = J⁻¹ [dN/dξ, dN/dη]
        g[0][k] = inv[0][0] * dn[0][k] + inv[0][1] * dn[1][k];
        g[1][k] = inv[1][0] * dn[0][k] + inv[1][1] * dn[1][k];
    }
    Some((g, det))
}

/// Element stiffness matrix K_e = ∫ Bᵀ D B t dA (12 × 12, DOFs u0, v0, u1, v1, …), by the
/// six-point rule (exact for straight-sided elements). `None` for an inverted element.
pub fn stiffness(x: &[[f64; 2]; 6], d: &[[f64; 3]; 3], thickness: f64) -> Option<[[f64; 12]; 12]> {
    let mut k = [[0.0; 12]; 12];
    for &(xi, eta, w) in &TRIANGLE_RULE {
        let (g, det) = gradients(x, xi, eta)?;
        // B columns: node n → (2n, 2n+1); rows ε_xx, ε_yy, γ_xy.
        let mut b = [[0.0; 12]; 3];
        for n in 0..6 {
            b[0][2 * n] = g[0][n];
            b[1][2 * n + 1] = g[1][n];
            b[2][2 * n] = g[1][n];
            b[2][2 * n + 1] = g[0][n];
        }
        let mut db = [[0.0; 12]; 3];
        for r in 0..3 {
            for c in 0..12 {
                db[r][c] = d[r][0] * b[0][c] + d[r][1] * b[1][c] + d[r][2] * b[2][c];
            }
        }
        let f = w * det * thickness;
        for r in 0..12 {
            for c in r..12 {
                let v = b[0][r] * db[0][c] + b[1][r] * db[1][c] + b[2][r] * db[2][c];
                k[r][c] += f * v;
            }
        }
    }
    for r in 1..12 {
        let (upper, lower) = k.split_at_mut(r);
        for (c, row) in upper.iter().enumerate() {
            lower[0][c] = row[r];
        }
    }
    Some(k)
}

/// Consistent nodal forces of a traction on one quadratic boundary edge (start, end, midside),
/// f_i = ∫ N_i t thickness |dx/dξ| dξ by `order`-point Gauss–Legendre. `traction(x, s, tangent)`
/// gets the point, the fraction s ∈ [0, 1] from start to end (the edge parameter) and the unit
/// tangent (start → end), and returns the traction vector (Pa).
pub fn edge_forces(
    x: &[[f64; 2]; 3],
    thickness: f64,
    order: usize,
    traction: impl Fn([f64; 2], f64, [f64; 2]) -> [f64; 2],
) -> [[f64; 2]; 3] {
    let (pts, wts) = crate::numerics::gauss_legendre(order);
    let mut f = [[0.0; 2]; 3];
    for (&r, &w) in pts.iter().zip(&wts) {
        // 1-D quadratic: N_start = r(r−1)/2, N_end = r(r+1)/2, N_mid = 1 − r², r ∈ [−1, 1].
        let n = [r * (r - 1.0) / 2.0, r * (r + 1.0) / 2.0, 1.0 - r * r];
        let dn = [r - 0.5, r + 0.5, -2.0 * r];
        let mut p = [0.0; 2];
        let mut dp = [0.0; 2];
        for k in 0..3 {
            p[0] += n[k] * x[k][0];
            p[1] += n[k] * x[k][1];
            dp[0] += dn[k] * x[k][0];
            dp[1] += dn[k] * x[k][1];
        }
        let len = dp[0].hypot(dp[1]);
        let t = traction(p, (r + 1.0) / 2.0, [dp[0] / len, dp[1] / len]);
        for k in 0..3 {
            f[k][0] += w * n[k] * t[0] * len * thickness;
            f[k][1] += w * n[k] * t[1] * len * thickness;
        }
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_functions_interpolate_and_sum_to_one() {
        let nodes = [
            (0.0, 0.0),
            (1.0, 0.0),
            (0.0, 1.0),
            (0.5, 0.0),
            (0.5, 0.5),
            (0.0, 0.5),
        ];
        for (i, &(xi, eta)) in nodes.iter().enumerate() {
            let n = shape(xi, eta);
            for (j, v) in n.iter().enumerate() {
                assert!((v - f64::from(u8::from(i == j))).abs() < 1e-15);
            }
        }
        for &(xi, eta, _) in &TRIANGLE_RULE {
            assert!((shape(xi, eta).iter().sum::<f64>() - 1.0).abs() < 1e-15);
            let d = shape_derivatives(xi, eta);
            assert!(d[0].iter().sum::<f64>().abs() < 1e-14);
            assert!(d[1].iter().sum::<f64>().abs() < 1e-14);
        }
        let area: f64 = TRIANGLE_RULE.iter().map(|r| r.2).sum();
        assert!((area - 0.5).abs() < 1e-15);
    }

    #[test]
    fn stiffness_has_three_rigid_body_modes() {
        let x = [
            [0.0, 0.0],
            [2.0, 0.3],
            [0.4, 1.5],
            [1.0, 0.15],
            [1.2, 0.9],
            [0.2, 0.75],
        ];
        let m = Material {
            youngs_modulus: 2e11,
            poisson_ratio: 0.3,
            thickness: 0.02,
            elasticity: Elasticity::PlaneStress,
        };
        let k = stiffness(&x, &m.d_matrix(), m.thickness).unwrap();
        let rot: Vec<f64> = x.iter().flat_map(|p| [-p[1], p[0]]).collect();
        let tx: Vec<f64> = x.iter().flat_map(|_| [1.0, 0.0]).collect();
        let ty: Vec<f64> = x.iter().flat_map(|_| [0.0, 1.0]).collect();
        let scale = k[0][0];
        for mode in [rot, tx, ty] {
            for row in &k {
                let f: f64 = row.iter().zip(&mode).map(|(a, b)| a * b).sum();
                assert!(f.abs() < 1e-12 * scale, "{f}");
            }
        }
        // Inverting the element is refused.
        let mut bad = x;
        bad.swap(1, 2);
        assert!(stiffness(&bad, &m.d_matrix(), 1.0).is_none());
    }

    #[test]
    fn edge_forces_of_a_uniform_traction_are_one_sixth_two_thirds() {
        let x = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]];
        let f = edge_forces(&x, 0.5, 3, |_, _, _| [0.0, 3.0]);
        // total 3 Pa × 2 m × 0.5 m = 3 N: 1/6, 1/6, 2/3.
        assert!((f[0][1] - 0.5).abs() < 1e-14 && (f[1][1] - 0.5).abs() < 1e-14);
        assert!((f[2][1] - 2.0).abs() < 1e-14 && f[0][0] == 0.0);
    }
}
