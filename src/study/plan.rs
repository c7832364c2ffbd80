//! What an experiment asks for, once its outputs and claims are validated: the typed specs and
//! what they need ([`Needs`]).

use super::claims::{self, ClaimSpec};
use super::needs::Needs;
use super::outputs::{self, Output};
use super::pairs::Pairs;
use super::preflight;
use crate::experiment::{Experiment, InputError};

/// A validated experiment: its typed outputs and claims, and what they need.
pub struct Plan {
    pub outputs: Vec<Output>,
    pub claims: Vec<ClaimSpec>,
    pub needs: Needs,
    /// Validity flags of the pair for what is computed (docs/model.md §8); never refusals.
    pub warnings: Vec<String>,
}

impl Plan {
    /// Validates the outputs and claims of an experiment and runs the preflight checks of the
    /// physical models; every error is located in the experiment file.
    pub fn new(exp: &Experiment) -> Result<Plan, InputError> {
        let pairs = Pairs::of(exp);
        let meshes = preflight::pairs(exp, &pairs)?;
        let (outputs, claims, needs) = Self::specs(exp)?;
        preflight::models(exp, &pairs, &meshes, &needs)?;
        let warnings = preflight::warnings(exp, &pairs, &meshes, &needs);
        Ok(Plan {
            outputs,
            claims,
            needs,
            warnings,
        })
    }

    /// What the outputs and claims of an experiment need, without the preflight of the
    /// physical models (for counting an experiment's cases).
    pub fn needs(exp: &Experiment) -> Result<Needs, InputError> {
        Ok(Self::specs(exp)?.2)
    }

    /// The typed outputs and claims and what they need.
    fn specs(exp: &Experiment) -> Result<(Vec<Output>, Vec<ClaimSpec>, Needs), InputError> {
        let outputs = outputs::parse_all(exp)?;
        let claims = claims::parse_all(exp)?;
        let mut needs = Needs {
            stiffness: !exp.sweeps.is_empty(),
            ..Needs::default()
        };
        for (o, item) in outputs.iter().zip(&exp.outputs) {
            needs.at = item.field.clone();
            needs.sweep = None;
            o.needs(&mut needs);
        }
        for c in &claims {
            needs.at = exp.claims[c.item].field.clone();
            needs.sweep = None;
            c.check.needs(&mut needs);
        }
        needs.at.clear();
        needs.sweep = None;
        Ok((outputs, claims, needs))
    }
}
