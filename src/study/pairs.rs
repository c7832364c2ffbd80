//! The gear pairs and models of an experiment's sweeps: a sweep may carry its own `gear_pair`
//! and `model` (merged over the experiment's). Each distinct pair and model is one
//! configuration; configuration 0 is the experiment's own, the default of every output.

use crate::experiment::Experiment;
use crate::params::{ModelOptions, OperatingParams, PairParams};

/// The distinct (pair, model) configurations of an experiment.
#[derive(Debug, Clone)]
pub struct Pairs {
    /// `of_sweep[s]`: the configuration of sweep `s`.
    pub of_sweep: Vec<usize>,
    /// The sweep whose override defines each configuration (None for the experiment's own).
    pub first: Vec<Option<usize>>,
}

impl Pairs {
    pub fn of(exp: &Experiment) -> Self {
        let mut first: Vec<Option<usize>> = vec![None];
        let of_sweep = exp
            .sweeps
            .iter()
            .enumerate()
            .map(|(s, sw)| match &sw.params {
                None => 0,
                Some(p) => first
                    .iter()
                    .position(|f| f.and_then(|f| exp.sweeps[f].params.as_ref()) == Some(p))
                    .unwrap_or_else(|| {
                        first.push(Some(s));
                        first.len() - 1
                    }),
            })
            .collect();
        Self { of_sweep, first }
    }

    pub fn len(&self) -> usize {
        self.first.len()
    }

    /// The configuration an output reads: its `sweep`'s, else the experiment's.
    pub fn at(&self, sweep: Option<usize>) -> usize {
        sweep.map_or(0, |s| self.of_sweep[s])
    }

    pub fn pair<'e>(&self, exp: &'e Experiment, k: usize) -> &'e PairParams {
        self.first[k].map_or(&exp.pair, |s| exp.pair_of(s))
    }

    pub fn model<'e>(&self, exp: &'e Experiment, k: usize) -> &'e ModelOptions {
        self.first[k].map_or(&exp.model, |s| exp.model_of(s))
    }

    pub fn operating<'e>(&self, exp: &'e Experiment, k: usize) -> &'e OperatingParams {
        self.first[k].map_or(&exp.operating, |s| exp.sweep_operating(s))
    }

    /// The field that sets configuration `k`'s `section` (`gear_pair` or `model`): the
    /// experiment's, or the sweep's `sweeps[i].gear_pair` (errors at a field the sweep does not
    /// set are located at the closest enclosing one).
    pub fn field(&self, k: usize, section: &str) -> String {
        match self.first[k] {
            Some(s) => format!("sweeps[{s}].{section}"),
            None => section.to_string(),
        }
    }

    /// `sweep `id`: ` for a sweep's own configuration, empty for the experiment's.
    pub fn prefix(&self, exp: &Experiment, k: usize) -> String {
        match self.first[k] {
            Some(s) => format!("sweep `{}`: ", exp.sweeps[s].id),
            None => String::new(),
        }
    }
}
