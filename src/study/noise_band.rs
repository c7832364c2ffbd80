//! The noise band of the claims: the noise of a sweep's cases re-drawn under [`SEEDS`] seeds
//! (noise and indicators only, the simulated clean signals as they are), so that a claim can
//! tell a step against its trend from the scatter of the noise where the claim lives
//! (docs/model.md §5.4, "within noise").
//!
//! Seed k is the experiment's seed + k, with the same streams per case and realisation as the
//! analysis (docs/model.md §4.8): seed 0 gives the indicators the report prints, seeds 1 … K−1
//! are new draws, as in the noise study of experiment 07. A sweep and signal are drawn on first
//! use and kept.

use super::metric::{Metric, Quantity, SignalKind};
use super::summary::{SignalCase, case_indicators, noise_case_key};
use crate::experiment::Experiment;
use crate::signal::indicators::Indicators;
use crate::signal::noise;
use rayon::prelude::*;
use std::sync::OnceLock;

/// The number of noise seeds of the band (one for every claim, never tuned per claim).
pub const SEEDS: u64 = 10;

/// `[seed][case]`: the indicators of every case under each seed (None where undefined).
type Draws = Vec<Vec<Option<Indicators>>>;

/// The re-drawn indicators of each sweep and signal, computed on first use.
pub struct NoiseBand {
    /// `[sweep][original, residual]`; the inner None when the noise cannot be drawn.
    draws: Vec<[OnceLock<Option<Draws>>; 2]>,
}

impl NoiseBand {
    /// An empty band for `sweeps` sweeps.
    pub fn new(sweeps: usize) -> Self {
        Self {
            draws: (0..sweeps).map(|_| Default::default()).collect(),
        }
    }

    /// The metric of a case as quantity `q` (against the case's healthy reference under the
    /// same seed: case 0, or in a parameter grid the healthy case at its operating point)
    /// under each seed; None for a metric that is not an indicator or a sweep without signals.
    /// `kept(c)` gives the full signals of case `c` of the sweep, where they were kept.
    #[allow(clippy::too_many_arguments)]
    pub fn values<'a>(
        &self,
        exp: &Experiment,
        kept: &dyn Fn(usize) -> Option<&'a SignalCase>,
        sweep: usize,
        case: usize,
        signal: SignalKind,
        metric: Metric,
        q: Quantity,
    ) -> Option<Vec<f64>> {
        let Metric::Indicator(ind) = metric else {
            return None;
        };
        let slot = match signal {
            SignalKind::Original => 0,
            SignalKind::Residual => 1,
        };
        let draws = self
            .draws
            .get(sweep)?
            .get(slot)?
            .get_or_init(|| draw(exp, kept, sweep, signal))
            .as_ref()?;
        let reference = exp.sweeps.get(sweep)?.cases.get(case)?.reference;
        draws
            .iter()
            .map(|cases| {
                let v = ind.get(cases.get(case)?.as_ref()?);
                let healthy = match q {
                    Quantity::Value => None,
                    _ => Some(ind.get(cases.get(reference)?.as_ref()?)),
                };
                q.apply(v, healthy)
            })
            .collect()
    }
}

/// The indicators of every case of a sweep under each seed (a healthy reference against its own
/// RMS, the others against the noisy signal of their reference under the same seed, as in the
/// analysis). Seed k adds k to each case's own seed; each case draws at its own SNR.
fn draw<'a>(
    exp: &Experiment,
    kept: &dyn Fn(usize) -> Option<&'a SignalCase>,
    sweep: usize,
    signal: SignalKind,
) -> Option<Draws> {
    // the claim kept the sweep's signals (its needs); a case without them gives no band
    let sw = exp.sweeps.get(sweep)?;
    let cases: Vec<_> = (0..sw.cases.len()).map(kept).collect::<Option<_>>()?;
    let reference = |c: usize| sw.cases[c].reference;
    // `snr_db: .inf` means no noise, as in the analysis
    let snr = |c: usize| match exp.simulation_of(sweep, c).snr_db {
        f64::INFINITY => f64::MAX,
        snr => snr,
    };
    (0..SEEDS)
        .into_par_iter()
        .map(|k| {
            let noisy: Vec<Vec<f64>> = cases
                .iter()
                .enumerate()
                .map(|(c, sc)| {
                    let seed = exp.simulation_of(sweep, c).seed.wrapping_add(k);
                    let healthy = &cases.get(reference(c))?.clean;
                    let n = noise::noisy_case(
                        &sc.clean,
                        healthy,
                        snr(c),
                        seed,
                        noise_case_key(sweep, c),
                    )
                    .ok()?;
                    Some(match signal {
                        SignalKind::Original => n.original,
                        SignalKind::Residual => n.residual,
                    })
                })
                .collect::<Option<_>>()?;
            noisy
                .iter()
                .enumerate()
                .map(|(c, x)| {
                    let r = reference(c);
                    Some(case_indicators(x, noisy.get(r)?, c == r))
                })
                .collect()
        })
        .collect()
}

/// The noise rule (docs/model.md §5.4), one for every claim: the standard deviation over the
/// seeds of the step `b − a` between two cases, from the two cases' values under each seed.
pub fn step_sigma(a: &[f64], b: &[f64]) -> Option<f64> {
    let steps: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
    if steps.len() < 2 || steps.len() != a.len() || a.len() != b.len() {
        return None;
    }
    let n = steps.len() as f64;
    let mean = steps.iter().sum::<f64>() / n;
    let var = steps.iter().map(|s| (s - mean).powi(2)).sum::<f64>() / (n - 1.0);
    var.is_finite().then(|| var.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_step_sigma_is_the_sample_deviation_of_the_paired_steps() {
        // steps 1, 2, 3: mean 2, sample variance 1
        let s = step_sigma(&[0.0, 0.0, 0.0], &[1.0, 2.0, 3.0]).unwrap();
        assert!((s - 1.0).abs() < 1e-12);
        // a common shift of both cases under a seed does not widen the band
        let s = step_sigma(&[1.0, 5.0, -2.0], &[2.0, 6.0, -1.0]).unwrap();
        assert_eq!(s, 0.0);
        assert_eq!(step_sigma(&[1.0], &[2.0]), None);
        assert_eq!(step_sigma(&[1.0, 2.0], &[2.0]), None);
    }
}
