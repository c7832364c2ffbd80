//! The potential-energy stiffness model of one gear pair (docs/model.md §2, §3): both healthy
//! teeth prepared once, cracked teeth, pairs, cached tables and the mesh stiffness.

use super::compliance::{ElasticConstants, FoundationCoefficients, hertz_stiffness};
use super::pair::{ModelKey, PairStiffness, PairTableCache, check_points};
use super::table::{MeshStiffness, PairStiffnessTable};
use super::tooth::{INTERVALS, SectionTable, ToothBase, ToothStiffness};
use super::validity::{CrackValidity, PairValidity};
use super::{Gear, MAX_GRID_POINTS, StiffnessError};
use crate::crack::{self, CrackError, CrackPath, EffectiveSection};
use crate::geometry::MeshGeometry;
use crate::params::{AngleRatio, CrackPathParams, CrackState, ModelOptions, PairParams};
use std::sync::Arc;

/// The single-tooth stiffness ratio curve (paper Fig. 11, docs/model.md §2.8).
#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessRatioCurve {
    /// AR definition used.
    pub angle_ratio: AngleRatio,
    /// Crack length of the pinion tooth (m).
    pub crack_length: f64,
    /// AR_i, equally spaced from 0 (start of the involute) to 1 (tip).
    pub ar: Vec<f64>,
    /// Load parameter α1 of each position (rad).
    pub alpha1: Vec<f64>,
    /// Single-tooth stiffness K_i (N/m), no Hertz.
    pub stiffness: Vec<f64>,
    /// SR_i = K_i / K_0 of this crack state (each curve starts at 1).
    pub sr_own: Vec<f64>,
    /// SR_i = K_i / K_0,healthy (the healthy tooth's K at the start of the involute).
    pub sr_healthy: Vec<f64>,
    /// K_0,healthy (N/m).
    pub healthy_reference: f64,
}

/// The potential-energy stiffness model of one gear pair, built once per experiment.
#[derive(Debug, Clone)]
pub struct StiffnessModel {
    pub(super) key: ModelKey,
    pub(super) mesh: Arc<MeshGeometry>,
    pub(super) pinion: Arc<ToothBase>,
    pub(super) gear: Arc<ToothBase>,
    pub(super) healthy_pinion: Arc<SectionTable>,
    pub(super) healthy_gear: Arc<SectionTable>,
    pub(super) hertz: f64,
    pub(super) options: ModelOptions,
}

impl StiffnessModel {
    /// Validates the parameters and prepares both healthy teeth.
    pub fn new(
        pair: &PairParams,
        crack: &CrackPathParams,
        opts: &ModelOptions,
    ) -> Result<Self, StiffnessError> {
        let e = pair.youngs_modulus;
        let nu = pair.poisson_ratio;
        let l = pair.face_width;
        if !(e.is_finite() && e > 0.0) {
            return Err(StiffnessError::Parameters(format!(
                "Young's modulus must be finite and positive (got {e} Pa)"
            )));
        }
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(StiffnessError::Parameters(format!(
                "Poisson's ratio must be in (−1, 0.5) (got {nu})"
            )));
        }
        if !(l.is_finite() && l > 0.0) {
            return Err(StiffnessError::Parameters(format!(
                "the face width must be finite and positive (got {l} m)"
            )));
        }
        for (what, v) in [
            ("module", pair.module),
            ("pressure angle", pair.pressure_angle),
            ("addendum coefficient", pair.addendum_coefficient),
            ("clearance coefficient", pair.clearance_coefficient),
            ("pinion fillet radius", pair.pinion.fillet_radius),
            ("gear fillet radius", pair.gear.fillet_radius),
            ("pinion backup ratio", pair.pinion.backup_ratio),
            ("gear backup ratio", pair.gear.backup_ratio),
            ("pinion bore radius", pair.pinion.bore_radius.unwrap_or(0.0)),
            ("gear bore radius", pair.gear.bore_radius.unwrap_or(0.0)),
        ] {
            if !v.is_finite() {
                return Err(StiffnessError::Parameters(format!(
                    "the {what} must be finite (got {v})"
                )));
            }
        }
        if !(pair.pressure_angle > 0.0 && pair.pressure_angle < std::f64::consts::FRAC_PI_2) {
            return Err(StiffnessError::Parameters(format!(
                "the pressure angle must be in (0°, 90°) (got {:.4}°)",
                pair.pressure_angle.to_degrees()
            )));
        }
        crack::check_path_params(crack)?;
        let mesh = MeshGeometry::new(pair, opts.root_angle)?;
        let elastic = ElasticConstants::new(e, nu, opts.elasticity);
        let pinion = Arc::new(ToothBase::new(mesh.pinion.clone(), l, elastic, "pinion")?);
        let gear = Arc::new(ToothBase::new(mesh.gear.clone(), l, elastic, "gear")?);
        let healthy = |b: &ToothBase| {
            SectionTable::build(b, EffectiveSection::Healthy, INTERVALS).map_err(|(t, y)| {
                StiffnessError::Parameters(format!(
                    "{}: the healthy tooth has a section of thickness {t} m at y = {y} m",
                    b.name
                ))
            })
        };
        let healthy_pinion = Arc::new(healthy(&pinion)?);
        let healthy_gear = Arc::new(healthy(&gear)?);
        Ok(Self {
            key: ModelKey {
                pair: pair.clone(),
                crack: crack.clone(),
                crack_model: opts.crack_model,
                orientation: opts.crack_orientation,
                uncut: opts.uncut_sections,
                elasticity: opts.elasticity,
                root_angle: opts.root_angle,
            },
            mesh: Arc::new(mesh),
            pinion,
            gear,
            healthy_pinion,
            healthy_gear,
            hertz: hertz_stiffness(e, nu, l),
            options: opts.clone(),
        })
    }

    /// The pair's line of action and teeth.
    pub fn mesh(&self) -> &MeshGeometry {
        &self.mesh
    }

    /// The options the model was built with.
    pub fn options(&self) -> &ModelOptions {
        &self.options
    }

    /// Hertzian contact stiffness k_h (N/m), docs/model.md §2.3.
    pub fn hertz(&self) -> f64 {
        self.hertz
    }

    /// Moduli of the compliance terms (docs/model.md §2.6).
    pub fn elastic(&self) -> ElasticConstants {
        self.pinion.elastic
    }

    /// The validity of the pair's models as data (docs/model.md §1.3, §2.4).
    pub fn validity(&self) -> PairValidity {
        PairValidity::of(&self.mesh)
    }

    /// Sainsot coefficients of one gear (docs/model.md §2.4).
    pub fn foundation(&self, which: Gear) -> FoundationCoefficients {
        self.base(which).foundation
    }

    pub(super) fn base(&self, which: Gear) -> &Arc<ToothBase> {
        match which {
            Gear::Pinion => &self.pinion,
            Gear::Gear => &self.gear,
        }
    }

    /// The crack of length `crack_length` (m) on a tooth of `which` (docs/model.md §3.1).
    pub fn crack_path_of(
        &self,
        which: Gear,
        crack_length: f64,
    ) -> Result<CrackPath, StiffnessError> {
        Ok(CrackPath::new(
            &self.base(which).geometry,
            &self.key.crack,
            self.key.orientation,
            crack_length,
        )?)
    }

    /// The pinion crack of length `crack_length` (m), for drawing (paper Fig. 7), docs/model.md §3.1.
    pub fn crack_path(&self, crack_length: f64) -> Result<CrackPath, StiffnessError> {
        self.crack_path_of(Gear::Pinion, crack_length)
    }

    /// One tooth of `which` with a crack of length `crack_length` (m; 0 = healthy), docs/model.md §3.
    pub fn tooth(&self, which: Gear, crack_length: f64) -> Result<ToothStiffness, StiffnessError> {
        let base = self.base(which).clone();
        let path = self.crack_path_of(which, crack_length)?;
        let healthy = match which {
            Gear::Pinion => &self.healthy_pinion,
            Gear::Gear => &self.healthy_gear,
        };
        if path.is_healthy() {
            return Ok(ToothStiffness {
                base,
                table: healthy.clone(),
                crack: None,
            });
        }
        let section =
            EffectiveSection::new(&path, &base.geometry, self.key.crack_model, self.key.uncut)?;
        let table = SectionTable::build(&base, section, INTERVALS).map_err(|(t, y)| {
            CrackError::NonPositiveThickness {
                length: path.length,
                clp: path.clp,
                thickness: t,
                y,
            }
        })?;
        Ok(ToothStiffness {
            base,
            table: Arc::new(table),
            crack: Some(path),
        })
    }

    /// The pair of a pinion tooth with crack `crack_length` and a healthy gear tooth (paper eq. (3)).
    pub fn pair(&self, crack_length: f64) -> Result<PairStiffness, StiffnessError> {
        Ok(PairStiffness {
            mesh: self.mesh.clone(),
            pinion: self.tooth(Gear::Pinion, crack_length)?,
            gear: self.tooth(Gear::Gear, 0.0)?,
            hertz: self.hertz,
        })
    }

    /// k_pair of one crack state on `points` grid points over [s_A, s_B] (docs/model.md §2.5).
    pub fn pair_table(
        &self,
        crack_length: f64,
        points: usize,
    ) -> Result<PairStiffnessTable, StiffnessError> {
        check_points(points)?;
        self.pair(crack_length)?.table(points)
    }

    /// As [`Self::pair_table`], through the cache: each distinct crack state is built once.
    pub fn pair_table_cached(
        &self,
        crack_length: f64,
        points: usize,
        cache: &mut PairTableCache,
    ) -> Result<Arc<PairStiffnessTable>, StiffnessError> {
        check_points(points)?;
        if cache.owner.as_ref() != Some(&self.key) {
            cache.clear();
            cache.owner = Some(self.key.clone());
        }
        let path = self.crack_path(crack_length)?;
        // Key: the modelled (clipped) length, to the picometre.
        let key = ((path.effective_length * 1e12).round() as i64, points);
        if let Some(t) = cache.tables.get(&key) {
            return Ok(t.clone());
        }
        let pair = self.pair(crack_length)?;
        let hg = cache
            .hertz_and_gear
            .entry(points)
            .or_insert_with(|| Arc::new(pair.hertz_and_gear(points)))
            .clone();
        let table = Arc::new(pair.table_with(points, &hg));
        cache.tables.insert(key, table.clone());
        Ok(table)
    }

    /// The mesh stiffness of a whole crack state: every pinion tooth its own pair table, identical
    /// states sharing one table (paper eq. (4), docs/model.md §2.5, §3.4).
    pub fn mesh_stiffness(
        &self,
        state: &CrackState,
        points: usize,
        cache: &mut PairTableCache,
    ) -> Result<MeshStiffness, StiffnessError> {
        let z = self.mesh.pinion.teeth as usize;
        if state.lengths.len() != z {
            return Err(StiffnessError::OutOfRange(format!(
                "the crack state lists {} teeth but the pinion has {z}",
                state.lengths.len()
            )));
        }
        let pairs = state
            .lengths
            .iter()
            .enumerate()
            .map(|(n, &q)| {
                self.pair_table_cached(q, points, cache)
                    .map_err(|e| match e {
                        StiffnessError::Crack(CrackError::Length { .. }) => {
                            StiffnessError::OutOfRange(format!("pinion tooth #{}: {e}", n + 1))
                        }
                        e => e,
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(MeshStiffness {
            mesh: (*self.mesh).clone(),
            pairs,
        })
    }

    /// Validity flags of a pinion crack (docs/model.md P12). Errors only for a length that is not a finite
    /// number ≥ 0; a crack the model refuses is reported in `refused`.
    pub fn crack_validity(&self, crack_length: f64) -> Result<CrackValidity, StiffnessError> {
        let path = self.crack_path(crack_length)?;
        let refused = match self.tooth(Gear::Pinion, crack_length) {
            Ok(_) => None,
            Err(e) => Some(e.to_string()),
        };
        Ok(CrackValidity {
            crack_length: path.length,
            clp: path.clp,
            clipped: path.is_clipped(),
            tip_below_root_circle: !path.is_healthy()
                && path.tip_radius() < self.pinion.geometry.root_radius,
            tip_below_clamp: !path.is_healthy() && path.tip[1] < self.pinion.y_ref,
            on_second_segment: path.on_second_segment(),
            refused,
        })
    }

    /// The pinion's single-tooth stiffness at `positions` equally spaced angle ratios from the
    /// start of the involute (AR = 0) to the tip (AR = 1), paper Fig. 11, docs/model.md §2.8:
    /// roll AR = (ε − ε_0)/(ε_tip − ε_0) with ε = α1 + α2, or polar AR = (θ − θ_0)/(θ_tip − θ_0),
    /// θ = ε − atan ε; ε_0 = 0 when the involute starts on the base circle.
    pub fn stiffness_ratio_curve(
        &self,
        crack_length: f64,
        positions: usize,
        ar: AngleRatio,
    ) -> Result<StiffnessRatioCurve, StiffnessError> {
        if !(2..=MAX_GRID_POINTS).contains(&positions) {
            return Err(StiffnessError::OutOfRange(format!(
                "a stiffness-ratio curve needs between 2 and {MAX_GRID_POINTS} positions (got {positions})"
            )));
        }
        let g = &self.pinion.geometry;
        let eps_start = g.involute_start_param + g.alpha2;
        let eps_tip = g.tip_param + g.alpha2;
        let ars: Vec<f64> = (0..positions)
            .map(|i| i as f64 / (positions - 1) as f64)
            .collect();
        let alpha1: Vec<f64> = ars
            .iter()
            .map(|&r| angle_ratio_to_roll(r, eps_start, eps_tip, ar) - g.alpha2)
            .collect();
        let tooth = self.tooth(Gear::Pinion, crack_length)?;
        let healthy = self.tooth(Gear::Pinion, 0.0)?;
        let stiffness = alpha1
            .iter()
            .map(|&a| tooth.stiffness(a))
            .collect::<Result<Vec<_>, _>>()?;
        let healthy_reference = healthy.stiffness(alpha1[0])?;
        let k0 = stiffness[0];
        Ok(StiffnessRatioCurve {
            angle_ratio: ar,
            crack_length,
            sr_own: stiffness.iter().map(|k| k / k0).collect(),
            sr_healthy: stiffness.iter().map(|k| k / healthy_reference).collect(),
            ar: ars,
            alpha1,
            stiffness,
            healthy_reference,
        })
    }
}

/// Roll angle ε of the involute point at angle ratio `r` (docs/model.md §2.8), the ratio running
/// from the start of the involute ε_start (0 at the base circle) to the tip.
pub(super) fn angle_ratio_to_roll(r: f64, eps_start: f64, eps_tip: f64, ar: AngleRatio) -> f64 {
    match ar {
        AngleRatio::Roll => eps_start + r * (eps_tip - eps_start),
        AngleRatio::Polar => {
            // θ(ε) = ε − atan ε is increasing (θ' = ε²/(1+ε²)); solve
            // θ(ε) = θ(ε_start) + r (θ(ε_tip) − θ(ε_start)).
            let theta = |e: f64| e - e.atan();
            let target = theta(eps_start) + r * (theta(eps_tip) - theta(eps_start));
            let (mut lo, mut hi) = (eps_start, eps_tip);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if m == lo || m == hi {
                    break;
                }
                if m - m.atan() < target {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        }
    }
}
