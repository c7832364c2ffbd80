//! The single-tooth stiffness as the paper put it into the chain (paper §3, Table 3;
//! docs/model.md §3.5): K_i at the angle-ratio positions of paper Fig. 11 (in gearcrack from the
//! finite-element model of [`crate::fe`]), a sixth-degree least-squares fit of K_i/K_max against
//! the angle ratio, and the pair stiffness k_pair = 1/(1/k_h + 1/K_p + 1/K_g) of two fitted teeth
//! with the constant Hertz stiffness (paper eq. (3)).

use super::StiffnessError;
use super::table::PairStiffnessTable;
use crate::geometry::{MeshGeometry, ToothGeometry};
use crate::params::AngleRatio;
use nalgebra::{DMatrix, DVector};
use std::collections::HashMap;
use std::sync::Arc;

/// Degree of the fit of K_i/K_max against the angle ratio (paper §3, Table 3).
pub const FIT_DEGREE: usize = 6;

/// The angle ratio AR of the involute point of roll angle ε on a tooth whose involute runs from
/// roll ε_start to ε_tip (docs/model.md §2.8): roll (ε − ε_0)/(ε_tip − ε_0), or polar with
/// θ = ε − atan ε in place of ε.
pub fn angle_ratio_of_roll(eps: f64, eps_start: f64, eps_tip: f64, ar: AngleRatio) -> f64 {
    let theta = |e: f64| match ar {
        AngleRatio::Roll => e,
        AngleRatio::Polar => e - e.atan(),
    };
    (theta(eps) - theta(eps_start)) / (theta(eps_tip) - theta(eps_start))
}

/// One tooth's single-tooth stiffness K(AR) = K_max Σ_j c_j AR^j, the sixth-degree
/// least-squares fit of K_i/K_max against the angle ratio (paper §3, Table 3).
#[derive(Debug, Clone, PartialEq)]
pub struct ToothFit {
    /// AR definition (`model.angle_ratio`).
    pub angle_ratio: AngleRatio,
    /// Largest K_i of the data (N/m).
    pub k_max: f64,
    /// c_0 … c_6.
    pub coefficients: [f64; FIT_DEGREE + 1],
    /// The fitted data: angle ratios and K_i (N/m).
    pub ar: Vec<f64>,
    pub k: Vec<f64>,
    /// Largest |K_fit(AR_i) − K_i| / K_i over the data.
    pub max_residual: f64,
    /// Roll angles of the start of the involute and of the tip, and the tooth's α2 (rad).
    eps_start: f64,
    eps_tip: f64,
    alpha2: f64,
}

impl ToothFit {
    /// Fits K_i/K_max against AR_i on `tooth` (at least seven positions, all K_i finite and
    /// positive), paper §3, Table 3.
    pub fn new(
        tooth: &ToothGeometry,
        angle_ratio: AngleRatio,
        ar: &[f64],
        k: &[f64],
    ) -> Result<Self, StiffnessError> {
        let n = ar.len();
        if n != k.len() || n < FIT_DEGREE + 1 {
            return Err(StiffnessError::OutOfRange(format!(
                "a sixth-degree stiffness fit needs at least {} positions (got {n})",
                FIT_DEGREE + 1
            )));
        }
        if let Some(bad) = k.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
            return Err(StiffnessError::Parameters(format!(
                "a single-tooth stiffness to fit is not finite and positive ({bad} N/m)"
            )));
        }
        let k_max = k.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let a = DMatrix::from_fn(n, FIT_DEGREE + 1, |i, j| ar[i].powi(j as i32));
        let b = DVector::from_iterator(n, k.iter().map(|v| v / k_max));
        let c = a
            .svd(true, true)
            .solve(&b, 1e-14)
            .map_err(|e| StiffnessError::Parameters(format!("stiffness fit: {e}")))?;
        let mut coefficients = [0.0; FIT_DEGREE + 1];
        coefficients
            .iter_mut()
            .zip(c.iter())
            .for_each(|(d, s)| *d = *s);
        let mut fit = Self {
            angle_ratio,
            k_max,
            coefficients,
            ar: ar.to_vec(),
            k: k.to_vec(),
            max_residual: 0.0,
            eps_start: tooth.involute_start_param + tooth.alpha2,
            eps_tip: tooth.tip_param + tooth.alpha2,
            alpha2: tooth.alpha2,
        };
        fit.max_residual = ar
            .iter()
            .zip(k)
            .map(|(&r, &v)| (fit.at_ratio(r) - v).abs() / v)
            .fold(0.0, f64::max);
        Ok(fit)
    }

    /// K at angle ratio AR (N/m), K_max Σ c_j AR^j (Horner), AR clamped to [0, 1].
    pub fn at_ratio(&self, ar: f64) -> f64 {
        let r = ar.clamp(0.0, 1.0);
        self.k_max
            * self
                .coefficients
                .iter()
                .rev()
                .fold(0.0, |acc, c| acc * r + c)
    }

    /// K at load parameter α1 (rad) of this tooth (N/m): AR of the roll angle α1 + α2.
    pub fn at_alpha1(&self, alpha1: f64) -> f64 {
        self.at_ratio(angle_ratio_of_roll(
            alpha1 + self.alpha2,
            self.eps_start,
            self.eps_tip,
            self.angle_ratio,
        ))
    }
}

/// The fitted teeth of one experiment: the healthy gear tooth and each distinct pinion crack
/// state, keyed by [`crate::stiffness::StiffnessModel::crack_key`].
#[derive(Debug, Clone)]
pub struct FittedTeeth {
    pub gear: Arc<ToothFit>,
    pub pinion: HashMap<i64, Arc<ToothFit>>,
}

/// k_pair(s) = 1/(1/k_h + 1/K_p(α1p(s)) + 1/K_g(α1g(s))) on `points` grid points over
/// [s_A, s_B] (paper eq. (3) with fitted single-tooth stiffnesses, docs/model.md §3.5).
pub(super) fn fitted_table(
    mesh: &MeshGeometry,
    hertz: f64,
    pinion: &ToothFit,
    gear: &ToothFit,
    points: usize,
) -> PairStiffnessTable {
    let (p, g) = (&mesh.pinion, &mesh.gear);
    PairStiffnessTable::tabulate(mesh.s_a, mesh.s_b, points, |s| {
        let ap = mesh
            .pinion_alpha1(s)
            .clamp(p.involute_start_param, p.tip_param);
        let ag = mesh
            .gear_alpha1(s)
            .clamp(g.involute_start_param, g.tip_param);
        1.0 / (1.0 / hertz + 1.0 / pinion.at_alpha1(ap) + 1.0 / gear.at_alpha1(ag))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::paper_pair;

    #[test]
    fn a_polynomial_of_degree_six_is_fitted_exactly() {
        let mesh = MeshGeometry::new(&paper_pair(), crate::params::RootAngle::Geometric).unwrap();
        let ar: Vec<f64> = (0..9).map(|i| i as f64 / 8.0).collect();
        let poly = |r: f64| 2.0e8 * (1.0 + 0.5 * r - 0.3 * r.powi(3) + 0.05 * r.powi(6));
        let k: Vec<f64> = ar.iter().map(|&r| poly(r)).collect();
        let fit = ToothFit::new(&mesh.pinion, AngleRatio::Roll, &ar, &k).unwrap();
        assert!(fit.max_residual < 1e-10, "{}", fit.max_residual);
        for r in [0.05, 0.33, 0.71, 0.99] {
            assert!((fit.at_ratio(r) / poly(r) - 1.0).abs() < 1e-10);
        }
        // α1 at the start of the involute is AR 0, at the tip AR 1.
        let t = &mesh.pinion;
        assert!((fit.at_alpha1(t.involute_start_param) / poly(0.0) - 1.0).abs() < 1e-10);
        assert!((fit.at_alpha1(t.tip_param) / poly(1.0) - 1.0).abs() < 1e-10);
        assert!(ToothFit::new(t, AngleRatio::Roll, &ar[..6], &k[..6]).is_err());
        let mut bad = k.clone();
        bad[3] = f64::NAN;
        assert!(ToothFit::new(t, AngleRatio::Roll, &ar, &bad).is_err());
    }

    #[test]
    fn polar_and_roll_ratios_run_from_zero_to_one() {
        for ar in [AngleRatio::Roll, AngleRatio::Polar] {
            assert_eq!(angle_ratio_of_roll(0.1, 0.1, 0.6, ar), 0.0);
            assert!((angle_ratio_of_roll(0.6, 0.1, 0.6, ar) - 1.0).abs() < 1e-15);
        }
    }
}
