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
use super::domain::*;
pub use super::domain::{Contact, LoadPosition, MeshSettings};
use super::element::Material;
pub use super::memo::MEMO_CAPACITY;
use super::memo::Memo;
use super::mesh::{self, Mesh, RefineOptions};
use super::solve::Factorised;
use crate::crack::CrackPath;
use crate::geometry::ToothGeometry;
use crate::params::{CrackPathParams, FeCrack, PairParams};
use crate::stiffness::{FittedTeeth, Gear, StiffnessModel, ToothFit};
use rayon::prelude::*;
use std::sync::{Arc, LazyLock};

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

/// The FE solves of this process, by their inputs: each distinct tooth problem (gear, crack
/// state, mesh, load, positions) is solved once while the bounded memo holds it
/// ([`super::memo`], at most [`MEMO_CAPACITY`] results), whichever experiment or output asks
/// first (docs/model.md §3.5). A result is a pure function of its key.
static SOLVED: LazyLock<Memo<ToothFeResult>> = LazyLock::new(|| Memo::new(MEMO_CAPACITY));

fn memo(
    key: String,
    solve: impl FnOnce() -> Result<ToothFeResult, FeError>,
) -> Result<Arc<ToothFeResult>, FeError> {
    SOLVED.get_or_solve(key, solve)
}

/// Number of FE results the process-wide memo holds now (at most [`MEMO_CAPACITY`]).
pub fn memo_len() -> usize {
    SOLVED.len()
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

/// One tooth problem of a [`FeToothModel`]: the tooth, its (AR, α1) load positions, its crack.
struct Problem<'a> {
    geometry: &'a ToothGeometry,
    positions: Vec<(f64, f64)>,
    crack: Option<CrackPath>,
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
        let problem = self.problem(which, crack_length, positions)?;
        self.memo_solve(&problem)
    }

    /// The result of `problem` from the memo of the run, solved there unless held.
    fn memo_solve(&self, problem: &Problem<'_>) -> Result<Arc<ToothFeResult>, FeError> {
        // Everything the solve depends on; f64 Debug output round-trips, so equal keys are
        // equal inputs.
        let key = format!(
            "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
            problem.geometry,
            self.material,
            self.contact,
            problem.settings,
            problem.positions,
            problem.crack,
            self.pem.options().fe_crack
        );
        memo(key, || self.solve_problem(problem))
    }

    /// The same as [`Self::tooth`], always solved (mesh, assembly, factorisation, all positions),
    /// never taken from or put into the memo of the run.
    pub fn solve(
        &self,
        which: Gear,
        crack_length: f64,
        positions: usize,
    ) -> Result<ToothFeResult, FeError> {
        self.solve_problem(&self.problem(which, crack_length, positions)?)
    }

    fn problem(
        &self,
        which: Gear,
        crack_length: f64,
        positions: usize,
    ) -> Result<Problem<'_>, FeError> {
        let opts = self.pem.options();
        let (geometry, crack) = match which {
            Gear::Pinion => (
                &self.pem.mesh().pinion,
                Some(self.crack_path(crack_length)?),
            ),
            Gear::Gear => (&self.pem.mesh().gear, None),
        };
        Ok(Problem {
            geometry,
            positions: self.pem.ratio_positions(which, positions, opts.angle_ratio),
            crack,
            settings: self.settings,
        })
    }

    fn solve_problem(&self, p: &Problem<'_>) -> Result<ToothFeResult, FeError> {
        tooth_stiffness(
            p.geometry,
            &self.material,
            &self.contact,
            &p.positions,
            p.crack.as_ref().map(|c| (c, self.pem.options().fe_crack)),
            &p.settings,
        )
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
    /// size scaled by each of `factors`, the levels solved in parallel, each once per run (the
    /// memo).
    pub fn convergence(
        &self,
        crack_length: f64,
        factors: &[f64],
    ) -> Result<Vec<ConvergenceLevel>, FeError> {
        let mesh = self.pem.mesh();
        let pitch = mesh.pinion_alpha1(mesh.s_p);
        let crack = self.crack_path(crack_length)?;
        factors
            .par_iter()
            .map(|&factor| {
                let r = self.memo_solve(&Problem {
                    geometry: &mesh.pinion,
                    positions: vec![(f64::NAN, pitch)],
                    crack: Some(crack.clone()),
                    settings: self.settings.scaled(factor),
                })?;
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
    use crate::params::{Elasticity, ModelOptions};
    use std::sync::OnceLock;

    fn model_with(settings: MeshSettings, elasticity: Elasticity) -> FeToothModel {
        model_of(settings, |opts| opts.elasticity = elasticity)
    }

    /// The paper's FE tooth model with its model options edited by `edit`.
    fn model_of(settings: MeshSettings, edit: impl FnOnce(&mut ModelOptions)) -> FeToothModel {
        let exp = crate::experiment::paper();
        let mut opts = exp.model.clone();
        edit(&mut opts);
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
            model_of(MeshSettings::converged().scaled(2.0), |opts| {
                opts.fe_crack = fe_crack
            })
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
