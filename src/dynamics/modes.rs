//! Natural frequencies of the linearised model and the sampling check (docs/model.md §4.6, §4.7, P14).

use super::DynamicsError;
use super::model::{Lumped, require};
use super::rk4::amplification;
use crate::geometry::MeshGeometry;
use crate::params::{OperatingParams, PairParams, SimulationParams};
use nalgebra::{Complex, SMatrix, SVD, Schur};
use serde::Serialize;
use std::f64::consts::TAU;

/// Minimum number of samples per period of the highest natural frequency (docs/model.md P14).
pub const MIN_SAMPLES_PER_PERIOD: f64 = 20.0;

/// |λ| below this fraction of the largest |λ| is the rigid-body rotation (a double zero
/// eigenvalue, which rounding spreads to about sqrt(ε)·‖A‖).
const RIGID_BODY_TOLERANCE: f64 = 1e-6;

/// What a mode mostly moves (largest share of the modal kinetic-energy weights m|v|², I|v|²).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// R_b1 θ1 = R_b2 θ2 rotation at zero frequency (docs/model.md §4.5).
    RigidBody,
    /// Pinion translation perpendicular to the line of action (√(K_B/m1)).
    PinionX,
    /// Gear translation perpendicular to the line of action (√(K_B/m2)).
    GearX,
    /// Coupled y–θ motion along the line of action (incl. the mesh mode).
    CoupledYTheta,
}

/// One mode of the linearised model (docs/model.md §4.6).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    pub kind: ModeKind,
    /// Eigenvalue λ of the state matrix (1/s), the one with Im λ ≥ 0.
    pub eigenvalue: (f64, f64),
    /// Damped natural frequency Im λ / 2π (Hz).
    pub damped_frequency_hz: f64,
    /// Undamped natural frequency |λ| / 2π (Hz).
    pub undamped_frequency_hz: f64,
    /// Damping ratio ζ = −Re λ / |λ|; `None` for the rigid-body mode.
    pub damping_ratio: Option<f64>,
    /// Normalised weights m_i|v_i|² of (x1, x2, y1, y2, θ1, θ2) in the eigenvector.
    pub participation: [f64; 6],
}

/// State matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]] of paper eqs. (15)–(20) corrected, linearised at
/// the mesh stiffness `k` (friction is external forcing), coordinates (x1, x2, y1, y2, θ1, θ2):
/// K = diag(K_B, K_B, K_B, K_B, 0, 0) + k g gᵀ, C likewise with C_B and C_T, g = ∂δ/∂(coords) =
/// (0, 0, −1, 1, R_b1, −R_b2) (docs/model.md §4.6).
pub(crate) fn state_matrix(m: &Lumped, k: f64) -> SMatrix<f64, 12, 12> {
    let g = [0.0, 0.0, -1.0, 1.0, m.rb1, -m.rb2];
    let mass = [m.m1, m.m2, m.m1, m.m2, m.i1, m.i2];
    let support = |i: usize, v: f64| if i < 4 { v } else { 0.0 };
    let mut a = SMatrix::<f64, 12, 12>::zeros();
    for i in 0..6 {
        a[(i, 6 + i)] = 1.0;
        for j in 0..6 {
            let diag = if i == j { 1.0 } else { 0.0 };
            let kij = diag * support(i, m.kb) + k * g[i] * g[j];
            let cij = diag * support(i, m.cb) + m.ct * g[i] * g[j];
            a[(6 + i, j)] = -kij / mass[i];
            a[(6 + i, 6 + j)] = -cij / mass[i];
        }
    }
    a
}

/// All eigenvalues of the state matrix at mesh stiffness `k`.
fn eigenvalues(m: &Lumped, k: f64) -> Result<Vec<Complex<f64>>, DynamicsError> {
    let a = state_matrix(m, k);
    let schur = Schur::try_new(a, f64::EPSILON, 100_000).ok_or_else(|| {
        DynamicsError::Numerical(format!(
            "the eigen-solution of the state matrix at K = {k:e} N/m did not converge"
        ))
    })?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// Normalised modal weights of an eigenvalue: null vector of (A − λI) by a complex SVD.
fn participation(m: &Lumped, k: f64, lambda: Complex<f64>) -> [f64; 6] {
    let a = state_matrix(m, k).map(|v| Complex::new(v, 0.0));
    let shifted = a - SMatrix::<Complex<f64>, 12, 12>::identity() * lambda;
    let mass = [m.m1, m.m2, m.m1, m.m2, m.i1, m.i2];
    let Some(svd) = SVD::try_new(shifted, false, true, f64::EPSILON, 100_000) else {
        return [f64::NAN; 6];
    };
    let Some(v_t) = svd.v_t else {
        return [f64::NAN; 6];
    };
    let row = v_t.row(11); // smallest singular value (sorted descending)
    let w: [f64; 6] = std::array::from_fn(|i| mass[i] * row[i].norm_sqr());
    let sum: f64 = w.iter().sum();
    w.map(|x| x / sum)
}

/// Modes of the linearised model at mesh stiffness `k` (docs/model.md §4.6), sorted by undamped
/// frequency, the rigid-body mode first.
pub(crate) fn modes(m: &Lumped, k: f64) -> Result<Vec<Mode>, DynamicsError> {
    let eig = eigenvalues(m, k)?;
    let scale = eig.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let mut out = Vec::new();
    let rigid: Vec<_> = eig
        .iter()
        .filter(|l| l.norm() <= RIGID_BODY_TOLERANCE * scale)
        .collect();
    if !rigid.is_empty() {
        out.push(Mode {
            kind: ModeKind::RigidBody,
            eigenvalue: (0.0, 0.0),
            damped_frequency_hz: 0.0,
            undamped_frequency_hz: 0.0,
            damping_ratio: None,
            participation: participation(m, k, Complex::new(0.0, 0.0)),
        });
    }
    for &l in eig
        .iter()
        .filter(|l| l.norm() > RIGID_BODY_TOLERANCE * scale && l.im >= 0.0)
    {
        let p = participation(m, k, l);
        let kind = if p[0] > 0.5 {
            ModeKind::PinionX
        } else if p[1] > 0.5 {
            ModeKind::GearX
        } else {
            ModeKind::CoupledYTheta
        };
        out.push(Mode {
            kind,
            eigenvalue: (l.re, l.im),
            damped_frequency_hz: l.im / TAU,
            undamped_frequency_hz: l.norm() / TAU,
            damping_ratio: Some(-l.re / l.norm()),
            participation: p,
        });
    }
    out.sort_by(|a, b| a.undamped_frequency_hz.total_cmp(&b.undamped_frequency_hz));
    Ok(out)
}

/// Natural frequencies and damping ratios of the model linearised at the mesh stiffness
/// `mesh_stiffness` (N/m, e.g. the mean K_T), from the eigen-solution of the 12×12 state matrix
/// (docs/model.md §4.6). Base radii come from `mesh` (docs/model.md N9).
pub fn natural_frequencies(
    pair: &PairParams,
    op: &OperatingParams,
    mesh: &MeshGeometry,
    mesh_stiffness: f64,
) -> Result<Vec<Mode>, DynamicsError> {
    let m = Lumped::new(pair, op, mesh)?;
    require(
        mesh_stiffness > 0.0 && mesh_stiffness.is_finite(),
        "mesh_stiffness",
        format!("must be positive and finite (got {mesh_stiffness} N/m)"),
    )?;
    modes(&m, mesh_stiffness)
}

/// Checks that the sample rate (= RK4 step rate) resolves the model at the maximum mesh
/// stiffness `max_mesh_stiffness` (docs/model.md §4.7, P14): every eigenvalue λ must satisfy the RK4
/// stability condition |R(λΔt)| ≤ 1, and the highest undamped natural frequency needs at least
/// [`MIN_SAMPLES_PER_PERIOD`] samples per period.
pub fn check_sampling(
    pair: &PairParams,
    op: &OperatingParams,
    sim: &SimulationParams,
    mesh: &MeshGeometry,
    max_mesh_stiffness: f64,
) -> Result<(), DynamicsError> {
    let m = Lumped::new(pair, op, mesh)?;
    super::check_sample_rate(sim)?;
    check_sampling_lumped(&m, sim.sample_rate, max_mesh_stiffness)
}

/// Largest stable RK4 step along the ray of λ (|R(λh)| ≤ 1), by bisection.
fn stable_step(lambda: Complex<f64>) -> f64 {
    let dir = lambda / lambda.norm();
    let stable = |t: f64| amplification(dir.re * t, dir.im * t) <= 1.0;
    let (mut lo, mut hi) = (0.0, 4.0); // the RK4 region lies inside |z| < 3
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) { lo = mid } else { hi = mid }
    }
    lo / lambda.norm()
}

pub(crate) fn check_sampling_lumped(
    m: &Lumped,
    sample_rate: f64,
    max_mesh_stiffness: f64,
) -> Result<(), DynamicsError> {
    require(
        max_mesh_stiffness > 0.0 && max_mesh_stiffness.is_finite(),
        "mesh_stiffness",
        format!("must be positive and finite (got {max_mesh_stiffness} N/m)"),
    )?;
    let k = max_mesh_stiffness;
    let eig = eigenvalues(m, k)?;
    let scale = eig.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let elastic = || {
        eig.iter()
            .filter(|l| l.norm() > RIGID_BODY_TOLERANCE * scale)
    };
    let dt = 1.0 / sample_rate;
    if let Some(&l) = elastic().find(|l| amplification(l.re * dt, l.im * dt) > 1.0) {
        let limit = stable_step(l);
        return Err(DynamicsError::Parameter {
            field: "simulation.sample_rate_hz",
            reason: format!(
                "{sample_rate} Hz makes the RK4 step unstable for the mode at {:.1} Hz \
                 (ζ = {:.3}) at the maximum mesh stiffness {k:.4e} N/m: |λ|Δt = {:.3} is beyond \
                 the stability limit {:.3} in its direction; need sample_rate_hz ≥ {:.0} Hz",
                l.norm() / TAU,
                -l.re / l.norm(),
                l.norm() * dt,
                limit * l.norm(),
                (1.0 / limit).ceil(),
            ),
        });
    }
    let f_max = elastic().map(|l| l.norm() / TAU).fold(0.0, f64::max);
    let per_period = sample_rate / f_max;
    require(
        per_period >= MIN_SAMPLES_PER_PERIOD,
        "simulation.sample_rate_hz",
        format!(
            "{sample_rate} Hz gives {per_period:.2} samples per period of the highest natural \
             frequency {f_max:.1} Hz (undamped, at the maximum mesh stiffness {k:.4e} N/m); at \
             least {MIN_SAMPLES_PER_PERIOD} are needed: sample_rate_hz ≥ {:.0} Hz",
            (MIN_SAMPLES_PER_PERIOD * f_max).ceil()
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::tests::{paper_model, paper_op};
    use crate::geometry::tests::paper_pair;
    use crate::params::RootAngle;

    #[test]
    fn natural_frequencies_match_model_4_6() {
        let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
        let modes = natural_frequencies(&paper_pair(), &paper_op(), &mesh, 3.44e8).unwrap();
        assert_eq!(modes.len(), 6, "{modes:#?}");
        assert_eq!(modes[0].kind, ModeKind::RigidBody);
        // Spec §4.6 mean column: the coupled modes as damped frequencies (N5), the x modes as
        // √(K_B/m_i), i.e. undamped (their damped values are 6109.8 and 7326.8 Hz).
        let want = [
            (ModeKind::CoupledYTheta, 4939.0, 0.037, true),
            (ModeKind::GearX, 6118.0, 0.053, false),
            (ModeKind::CoupledYTheta, 6729.0, 0.057, true),
            (ModeKind::PinionX, 7342.0, 0.063, false),
            (ModeKind::CoupledYTheta, 12398.0, 0.025, true),
        ];
        for (mode, (kind, f, zeta, damped)) in modes[1..].iter().zip(want) {
            assert_eq!(mode.kind, kind, "{mode:?}");
            let got = if damped {
                mode.damped_frequency_hz
            } else {
                mode.undamped_frequency_hz
            };
            assert!((got - f).abs() <= 1.0, "{got} vs {f}");
            // ζ = −Re λ/|λ|; the table's 0.057 for the second coupled mode is −Re λ/Im λ
            // (0.0566), ours 0.0565: compare to one unit of the table's last digit.
            let z = mode.damping_ratio.unwrap();
            assert!((z - zeta).abs() <= 1e-3, "ζ {z} vs {zeta}");
            assert!(mode.undamped_frequency_hz >= mode.damped_frequency_hz);
            assert!(mode.undamped_frequency_hz < mode.damped_frequency_hz * 1.003);
        }
    }

    #[test]
    fn coupled_ranges_match_model_4_6() {
        // Undamped coupled frequencies at the TVMS extremes; the ranges of docs/model.md §4.6 agree with ours
        // to 0.08 % (13408 vs 13401 Hz), less closely than its mean column (< 0.5 Hz).
        let m = paper_model();
        let coupled = |k| -> Vec<f64> {
            modes(&m, k)
                .unwrap()
                .into_iter()
                .filter(|md| md.kind == ModeKind::CoupledYTheta)
                .map(|md| md.undamped_frequency_hz)
                .collect()
        };
        let lo = coupled(2.33e8);
        let hi = coupled(4.13e8);
        for (got, want) in lo.iter().zip([4769.0, 6690.0, 10656.0]) {
            assert!((got - want).abs() <= 1e-3 * want, "{got} vs {want}");
        }
        for (got, want) in hi.iter().zip([4998.0, 6755.0, 13408.0]) {
            assert!((got - want).abs() <= 1e-3 * want, "{got} vs {want}");
        }
    }

    #[test]
    fn stable_step_brackets_the_boundary() {
        let l = Complex::new(0.0, 1.0);
        assert!((stable_step(l) - 2.0 * 2f64.sqrt()).abs() < 1e-9);
        let l = Complex::new(-1.0, 0.0);
        assert!((stable_step(l) - 2.785293563).abs() < 1e-6);
    }
}
