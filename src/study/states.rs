//! The distinct simulations of an experiment: the crack states (what the mesh stiffness depends
//! on) and, in a parameter grid, the operating points; every case maps to one of them, and the
//! study computes each once.

use super::pairs::Pairs;
use crate::experiment::{Case, Experiment};
use crate::params::CrackState;
use std::collections::HashMap;

fn crack_key(c: &CrackState) -> Vec<u64> {
    c.lengths.iter().map(|q| q.to_bits()).collect()
}

/// The distinct crack states of an experiment (bit-exact), in first-seen order.
pub struct DistinctStates {
    /// (sweep, case) of the first case with each distinct state.
    pub first: Vec<(usize, usize)>,
    /// `index[sweep][case]`: the distinct state of that case.
    pub index: Vec<Vec<usize>>,
}

impl DistinctStates {
    /// The distinct crack states (what the mesh stiffness depends on).
    pub fn of(exp: &Experiment) -> Self {
        Self::by(exp, |_, _, case| crack_key(&case.cracks))
    }

    /// The distinct simulations: the crack state and, for a grid case, its operating point
    /// (operating parameters and sampling, bit-exact; the noise settings do not count). Outside
    /// parameter grids the same states as [`Self::of`].
    pub fn simulations(exp: &Experiment) -> Self {
        Self::by(exp, |s, c, case| {
            let mut key = crack_key(&case.cracks);
            if case.params.is_some() {
                let (o, m) = (exp.operating_of(s, c), exp.simulation_of(s, c));
                key.extend(
                    [
                        o.input_torque,
                        o.load_torque,
                        o.shaft_frequency,
                        o.friction_coefficient,
                        o.bearing_stiffness,
                        o.bearing_damping,
                        o.mesh_damping,
                        m.sample_rate,
                        m.phase_offset,
                    ]
                    .map(f64::to_bits),
                );
                key.extend([m.revolutions, m.kept_revolutions].map(u64::from));
            }
            key
        })
    }

    /// States of different pairs or models (a sweep's own `gear_pair`, `model`) never merge.
    fn by(exp: &Experiment, key: impl Fn(usize, usize, &Case) -> Vec<u64>) -> Self {
        let pairs = Pairs::of(exp);
        let mut seen: HashMap<Vec<u64>, usize> = HashMap::new();
        let mut first = Vec::new();
        let index = exp
            .sweeps
            .iter()
            .enumerate()
            .map(|(s, sweep)| {
                sweep
                    .cases
                    .iter()
                    .enumerate()
                    .map(|(c, case)| {
                        let n = first.len();
                        let mut k = key(s, c, case);
                        k.push(pairs.of_sweep[s] as u64);
                        *seen.entry(k).or_insert_with(|| {
                            first.push((s, c));
                            n
                        })
                    })
                    .collect()
            })
            .collect();
        Self { first, index }
    }

    /// `users()[i]`: every (sweep, case) with distinct state `i`, in sweep and case order.
    pub fn users(&self) -> Vec<Vec<(usize, usize)>> {
        let mut users = vec![Vec::new(); self.first.len()];
        for (s, row) in self.index.iter().enumerate() {
            for (c, &i) in row.iter().enumerate() {
                users[i].push((s, c));
            }
        }
        users
    }
}
