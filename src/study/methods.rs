//! The paper's claims under both single-tooth stiffness methods (docs/model.md §3.5): the
//! experiments rerun with `model.stiffness_method` overridden, and the claim-by-claim comparison
//! of the verdicts as plain data for the report.

use crate::experiment::Experiment;
use crate::params::StiffnessMethod;
use crate::results::{ClaimByMethod, MethodComparison, StudyResults};

/// The YAML name of a method.
pub fn method_name(m: StiffnessMethod) -> &'static str {
    match m {
        StiffnessMethod::PotentialEnergy => "potential_energy",
        StiffnessMethod::FiniteElement => "finite_element",
    }
}

/// The experiments with every `model.stiffness_method` set to `method`.
pub fn with_stiffness_method(exps: &[Experiment], method: StiffnessMethod) -> Vec<Experiment> {
    exps.iter()
        .cloned()
        .map(|mut e| {
            e.model.stiffness_method = method;
            e
        })
        .collect()
}

/// Every claim of `own` (the experiments as written) beside the same claim in `overridden`
/// (rerun with `method`), matched by experiment and claim id.
pub fn compare(
    own: &StudyResults,
    overridden: &StudyResults,
    own_method: &str,
    method: StiffnessMethod,
) -> MethodComparison {
    let mut claims = Vec::new();
    for (a, b) in own.experiments.iter().zip(&overridden.experiments) {
        for c in &a.claims {
            if let Some(d) = b.claims.iter().find(|d| d.id == c.id) {
                claims.push(ClaimByMethod {
                    experiment: a.id.clone(),
                    claim: c.id.clone(),
                    statement: c.statement.clone(),
                    verdicts: [c.verdict, d.verdict],
                    changed: c.verdict != d.verdict,
                });
            }
        }
    }
    MethodComparison {
        methods: [own_method.into(), method_name(method).into()],
        claims,
    }
}
