//! A tooth pair (paper eq. (3)) and the cache of pair-stiffness tables shared by the cases of an
//! experiment (docs/model.md §2.5).

use super::compliance::PairCompliances;
use super::table::PairStiffnessTable;
use super::tooth::ToothStiffness;
use super::{MAX_GRID_POINTS, StiffnessError};
use crate::geometry::MeshGeometry;
use crate::params::{
    CrackModel, CrackOrientation, CrackPathParams, Elasticity, PairParams, RootAngle, UncutSections,
};
use std::collections::HashMap;
use std::sync::Arc;

/// A tooth pair: the pinion tooth in its crack state and a healthy gear tooth (paper eq. (3)).
#[derive(Debug, Clone)]
pub struct PairStiffness {
    pub(super) mesh: Arc<MeshGeometry>,
    pub(super) pinion: ToothStiffness,
    pub(super) gear: ToothStiffness,
    pub(super) hertz: f64,
}

impl PairStiffness {
    /// The pinion tooth.
    pub fn pinion(&self) -> &ToothStiffness {
        &self.pinion
    }

    /// The gear tooth.
    pub fn gear(&self) -> &ToothStiffness {
        &self.gear
    }

    pub(super) fn check_s(&self, s: f64) -> Result<f64, StiffnessError> {
        let (lo, hi) = (self.mesh.s_a, self.mesh.s_b);
        let tol = 1e-9 * (hi - lo);
        if !(s.is_finite() && s >= lo - tol && s <= hi + tol) {
            return Err(StiffnessError::OutOfRange(format!(
                "contact position s = {} mm is outside the contact segment [s_A, s_B] = [{:.4}, {:.4}] mm",
                s * 1e3,
                lo * 1e3,
                hi * 1e3
            )));
        }
        Ok(s.clamp(lo, hi))
    }

    pub(super) fn compliances_in_range(&self, s: f64) -> PairCompliances {
        let clamp = |t: &ToothStiffness, a: f64| {
            let g = &t.base.geometry;
            a.clamp(g.involute_start_param, g.tip_param)
        };
        let ap = clamp(&self.pinion, self.mesh.pinion_alpha1(s));
        let ag = clamp(&self.gear, self.mesh.gear_alpha1(s));
        PairCompliances {
            hertz: 1.0 / self.hertz,
            pinion: self.pinion.compliances_in_range(ap, false),
            gear: self.gear.compliances_in_range(ag, false),
        }
    }

    /// All compliances of the pair at contact position s (m from F), docs/model.md §1.4, §2.5.
    pub fn compliances(&self, s: f64) -> Result<PairCompliances, StiffnessError> {
        Ok(self.compliances_in_range(self.check_s(s)?))
    }

    /// k_pair(s) = 1/(1/k_h + Σ_{p,g} (1/k_b + 1/k_s + 1/k_a + 1/k_f)) (paper eq. (3), docs/model.md §2.5).
    pub fn at(&self, s: f64) -> Result<f64, StiffnessError> {
        Ok(self.compliances(s)?.stiffness())
    }

    /// k_pair tabulated at `points` equally spaced positions over [s_A, s_B] (docs/model.md §2.5).
    pub fn table(&self, points: usize) -> Result<PairStiffnessTable, StiffnessError> {
        check_points(points)?;
        Ok(self.table_with(points, &self.hertz_and_gear(points)))
    }

    /// 1/k_h + gear-tooth compliance at the grid points of a `points` table; it does not depend on
    /// the pinion's crack state, so a cache computes it once per grid.
    pub(super) fn hertz_and_gear(&self, points: usize) -> Vec<f64> {
        let (sa, sb) = (self.mesh.s_a, self.mesh.s_b);
        let g = &self.gear.base.geometry;
        (0..points)
            .map(|i| {
                let s = sa + (sb - sa) * i as f64 / (points - 1) as f64;
                let a = self
                    .mesh
                    .gear_alpha1(s)
                    .clamp(g.involute_start_param, g.tip_param);
                1.0 / self.hertz + self.gear.compliances_in_range(a, false).total()
            })
            .collect()
    }

    /// The table from the Hertz + gear compliances at its grid points (paper eq. (3)).
    pub(super) fn table_with(&self, points: usize, hertz_and_gear: &[f64]) -> PairStiffnessTable {
        let (sa, sb) = (self.mesh.s_a, self.mesh.s_b);
        let g = &self.pinion.base.geometry;
        PairStiffnessTable::tabulate(sa, sb, points, |s| {
            // `tabulate` evaluates exactly at s_A + (s_B − s_A) i/(n − 1): recover i.
            let i = (((s - sa) / (sb - sa)) * (points - 1) as f64).round() as usize;
            let a = self
                .mesh
                .pinion_alpha1(s)
                .clamp(g.involute_start_param, g.tip_param);
            let pinion = self.pinion.compliances_in_range(a, false).total();
            1.0 / (hertz_and_gear[i.min(points - 1)] + pinion)
        })
    }
}

pub(super) fn check_points(points: usize) -> Result<(), StiffnessError> {
    if !(2..=MAX_GRID_POINTS).contains(&points) {
        return Err(StiffnessError::OutOfRange(format!(
            "a stiffness table needs between 2 and {MAX_GRID_POINTS} grid points (got {points})"
        )));
    }
    Ok(())
}

/// Everything a cached table depends on.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ModelKey {
    pub(super) pair: PairParams,
    pub(super) crack: CrackPathParams,
    pub(super) crack_model: CrackModel,
    pub(super) orientation: CrackOrientation,
    pub(super) uncut: UncutSections,
    pub(super) elasticity: Elasticity,
    pub(super) root_angle: RootAngle,
}

/// Pair-stiffness tables already built, keyed by crack length and grid size, to be shared by all
/// cases of an experiment. A cache follows one model: used with a model of different parameters
/// it empties itself first.
#[derive(Debug, Clone, Default)]
pub struct PairTableCache {
    pub(super) owner: Option<ModelKey>,
    pub(super) tables: HashMap<(i64, usize), Arc<PairStiffnessTable>>,
    /// 1/k_h + healthy gear compliance per grid size.
    pub(super) hertz_and_gear: HashMap<usize, Arc<Vec<f64>>>,
}

impl PairTableCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of tables held.
    pub fn len(&self) -> usize {
        self.tables.len()
    }

    /// True when no table is held.
    pub fn is_empty(&self) -> bool {
        self.tables.is_empty()
    }

    /// Drops every table.
    pub fn clear(&mut self) {
        self.tables.clear();
        self.hertz_and_gear.clear();
        self.owner = None;
    }
}
