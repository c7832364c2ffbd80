//! Why an experiment could not be computed.

use crate::experiment::InputError;

/// Why an experiment could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error("{0}")]
    Input(#[from] InputError),
    #[error("stiffness: {0}")]
    Stiffness(#[from] crate::stiffness::StiffnessError),
    #[error("dynamics of case `{case}`: {source}")]
    Dynamics {
        case: String,
        source: crate::dynamics::DynamicsError,
    },
    #[error("contact analysis: {0}")]
    Contact(String),
    #[error("signal analysis: {0}")]
    Signal(String),
    #[error("{0}")]
    FiniteElement(#[from] crate::fe::FeError),
    #[error("internal error: {0}")]
    Internal(String),
}
