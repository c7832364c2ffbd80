//! Mesh stiffness: potential-energy single-tooth compliances, cracked teeth, pair and mesh
//! stiffness (paper §3, eqs. (3)–(4); docs/model.md §2, §3).
//!
//! The tabulated pair stiffness and the mesh-stiffness assembly below are the interface the
//! dynamics consumes.
//!
//! # Model (docs/model.md §2)
//! Each tooth is a non-uniform cantilever along its centre line, clamped at the root circle
//! (`Profile::root_y`), loaded at the contact point of the involute. The bending, shear and axial
//! compliances are the general integrals of docs/model.md §2.1 over the actual flank (circular fillet,
//! radial line, involute; docs/model.md §1.2), with the section thickness t(y) = h(y) + e(y) of the crack
//! model (docs/model.md §3.2, [`crate::crack`]). The fillet-foundation compliance is Sainsot, Velex &
//! Duverger (2004) (docs/model.md §2.4) and ignores the crack (docs/model.md P12). Hertz is constant (docs/model.md §2.3).
//!
//! # Numerics
//! For a given crack state t(y) does not depend on the contact point, so the bending integrand
//! [cos α1 (y_c − y) − h_c sin α1]² / t³ is expanded in the moments ∫ y'^j / t³ dy (j = 0, 1, 2,
//! y' = y − y_root) and, with ∫ 1/t dy, accumulated once per crack state along the profile
//! (Gauss–Legendre of order 8 on small parameter intervals of each profile segment, with extra
//! nodes at the kinks of e(y)). A contact point then costs one prefix value plus one Gauss–Legendre
//! sum on the partial interval.

mod compliance;
mod model;
mod pair;
mod table;
mod tooth;
mod validity;

pub use compliance::{
    Compliances, ElasticConstants, FoundationCoefficients, PairCompliances, SAINSOT_H_FI_RANGE,
    SAINSOT_THETA_F_RANGE, hertz_stiffness,
};
pub use model::{StiffnessModel, StiffnessRatioCurve};
pub use pair::{PairStiffness, PairTableCache};
pub use table::{MeshStiffness, PairContact, PairStiffnessTable};
pub use tooth::ToothStiffness;
pub use validity::{CrackValidity, FoundationRange, PairValidity};

use crate::crack::CrackError;
use crate::geometry::GeometryError;

/// Grid points of a pair-stiffness table when the experiment does not say (docs/model.md §2.5: 801).
pub const DEFAULT_GRID_POINTS: usize = 801;

/// Largest accepted number of grid points of one table.
pub const MAX_GRID_POINTS: usize = 10_000_000;

/// Why a stiffness cannot be computed. Messages are user-facing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StiffnessError {
    /// The gear pair's geometry is invalid.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// The crack cannot be modelled (names the crack length, CLP and bound).
    #[error(transparent)]
    Crack(#[from] CrackError),
    /// A material or size parameter is unusable.
    #[error("stiffness model: {0}")]
    Parameters(String),
    /// A query outside the model's domain (load position, contact position, grid size, state).
    #[error("{0}")]
    OutOfRange(String),
}

/// Which gear of the pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Gear {
    /// The driving pinion (gear 1), the one that may be cracked.
    Pinion,
    /// The driven gear (gear 2).
    Gear,
}

#[cfg(test)]
mod tests;
