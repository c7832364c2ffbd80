//! Open 2-D finite-element tooth stiffness (docs/model.md §3.5): the paper's SolidWorks step
//! (paper §3, Figs. 8–11, Table 3), run on the whole pinion as the paper ran it, and the referee
//! of the potential-energy model of [`crate::stiffness`].
//!
//! - [`element`]: 6-node quadratic triangles, plane stress (thickness = face width) or plane
//!   strain.
//! - [`mesh`]: constrained Delaunay triangulation with refinement (spade), graded boundaries,
//!   cracks as traction-free slits (duplicated nodes).
//! - [`solve`]: assembly and sparse Cholesky (faer), one factorisation for all load cases.
//! - [`memo`]: the bounded memo of FE results (least recently used dropped first).
//! - [`tooth`]: the paper's problem: the whole gear with the bore fixed, a Hertzian pressure along
//!   the line of action at the angle-ratio positions of paper Fig. 11, two deflection measures.

mod domain;
pub mod element;
pub mod memo;
pub mod mesh;
pub mod solve;
pub mod tooth;

/// Why a finite-element computation failed. Messages are user-facing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FeError {
    /// The mesh could not be built.
    #[error("finite-element mesh: {0}")]
    Mesh(String),
    /// The linear system could not be assembled or solved.
    #[error("finite-element solve: {0}")]
    Solve(String),
    /// Bad inputs (a message with numbers).
    #[error("finite-element model: {0}")]
    Input(String),
    #[error(transparent)]
    Geometry(#[from] crate::geometry::GeometryError),
    #[error(transparent)]
    Crack(#[from] crate::crack::CrackError),
    #[error(transparent)]
    Stiffness(#[from] crate::stiffness::StiffnessError),
}
