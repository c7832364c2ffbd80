//! The noise band of the claims: the noise of a sweep's cases re-drawn under [`SEEDS`] seeds
//! (noise and indicators only, the simulated clean signals as they are), so that a claim can
//! tell a step against its trend from the scatter of the noise where the claim lives
//! (docs/model.md §5.4, "within noise").
//!
//! Seed k is the experiment's seed + k, with the same streams per case and realisation as the
//! analysis (docs/model.md §4.8): seed 0 gives the indicators the report prints, seeds 1 … K−1
//! are new draws, as in the noise study of experiment 07. Each (sweep, signal, seed) is drawn
//! on first use and kept; `noise_sensitivity` reads the same draws where it would compute the
//! same numbers.

use super::metric::{Metric, Quantity, SignalKind};
use super::summary::{SignalCase, case_indicators, noise_case_key};
use crate::experiment::Experiment;
use crate::signal::indicators::{self, Indicators};
use crate::signal::noise;
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The number of noise seeds of the band (one for every claim, never tuned per claim).
pub const SEEDS: u64 = 10;

/// `[case]`: the indicators of every case of a sweep under one seed (None where undefined).
pub type SeedDraw = Vec<Option<Indicators>>;

/// One draw of the band: computed on first use (the inner None when the noise cannot be drawn).
type Cell = Arc<OnceLock<Option<Arc<SeedDraw>>>>;

/// The re-drawn indicators of each sweep, signal and seed, computed on first use and shared by
/// every claim and output that asks for them (`noise_sensitivity` draws the same seeds).
pub struct NoiseBand {
    /// `(sweep, signal slot, seed offset k)` → its draw.
    cells: Mutex<HashMap<(usize, usize, u64), Cell>>,
    /// `[sweep]`: per case, σ of the noise on its own clean signal and on its reference's at
    /// the case's own SNR, the same under every seed and for both signals.
    sigmas: Vec<OnceLock<Option<Vec<Sigmas>>>>,
}

/// The band's slot of a signal kind.
fn slot(signal: SignalKind) -> usize {
    match signal {
        SignalKind::Original => 0,
        SignalKind::Residual => 1,
    }
}

impl NoiseBand {
    /// An empty band for `sweeps` sweeps.
    pub fn new(sweeps: usize) -> Self {
        Self {
            cells: Mutex::new(HashMap::new()),
            sigmas: (0..sweeps).map(|_| OnceLock::new()).collect(),
        }
    }

    /// The metric of a case as quantity `q` (against the case's healthy reference under the
    /// same seed: case 0, or in a parameter grid the healthy case at its operating point)
    /// under each of the [`SEEDS`] seeds; None for a metric that is not an indicator or a sweep
    /// without signals. `kept(c)` gives the full signals of case `c` of the sweep, where they
    /// were kept.
    #[allow(clippy::too_many_arguments)]
    pub fn values<'a>(
        &self,
        exp: &Experiment,
        kept: &(dyn Fn(usize) -> Option<&'a SignalCase> + Sync),
        sweep: usize,
        case: usize,
        signal: SignalKind,
        metric: Metric,
        q: Quantity,
    ) -> Option<Vec<f64>> {
        let Metric::Indicator(ind) = metric else {
            return None;
        };
        let draws = self.draws(exp, kept, sweep, signal, SEEDS)?;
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

    /// The draws of seeds 0 … `seeds` − 1 of a sweep and signal (drawn side by side where not
    /// drawn before); None when the sweep has no kept signals or the noise cannot be drawn.
    pub fn draws<'a>(
        &self,
        exp: &Experiment,
        kept: &(dyn Fn(usize) -> Option<&'a SignalCase> + Sync),
        sweep: usize,
        signal: SignalKind,
        seeds: u64,
    ) -> Option<Vec<Arc<SeedDraw>>> {
        let sigmas = self
            .sigmas
            .get(sweep)?
            .get_or_init(|| reference_sigmas(exp, kept, sweep))
            .as_ref()?;
        let cells: Vec<Cell> = {
            let mut map = self.cells.lock().ok()?;
            (0..seeds)
                .map(|k| map.entry((sweep, slot(signal), k)).or_default().clone())
                .collect()
        };
        cells
            .par_iter()
            .enumerate()
            .map(|(k, cell)| {
                cell.get_or_init(|| draw(exp, kept, sweep, signal, sigmas, k as u64).map(Arc::new))
                    .clone()
            })
            .collect()
    }
}

/// `snr_db: .inf` means no noise, as in the analysis.
fn band_snr(exp: &Experiment, sweep: usize, c: usize) -> f64 {
    match exp.simulation_of(sweep, c).snr_db {
        f64::INFINITY => f64::MAX,
        snr => snr,
    }
}

/// σ of a case's noise n₁ and of the noise n₂ on its reference's clean signal.
#[derive(Debug, Clone, Copy)]
struct Sigmas {
    own: f64,
    reference: f64,
}

/// σ of the noise on each case's own and reference clean signals at the case's own SNR; None
/// when a case has no kept signals or the noise cannot be drawn.
fn reference_sigmas<'a>(
    exp: &Experiment,
    kept: &dyn Fn(usize) -> Option<&'a SignalCase>,
    sweep: usize,
) -> Option<Vec<Sigmas>> {
    let sw = exp.sweeps.get(sweep)?;
    (0..sw.cases.len())
        .map(|c| {
            let snr = band_snr(exp, sweep, c);
            let sigma = |s: &SignalCase| noise::noise_sigma(&s.clean, snr).ok();
            Some(Sigmas {
                own: sigma(kept(c)?)?,
                reference: sigma(kept(sw.cases[c].reference)?)?,
            })
        })
        .collect()
}

/// The indicators of every case of a sweep under seed offset `k` (a healthy reference against
/// its own RMS, the others against the noisy signal of their reference under the same seed, as
/// in the analysis). Seed k adds k to each case's own seed; each case draws at its own SNR.
fn draw<'a>(
    exp: &Experiment,
    kept: &dyn Fn(usize) -> Option<&'a SignalCase>,
    sweep: usize,
    signal: SignalKind,
    sigmas: &[Sigmas],
    k: u64,
) -> Option<SeedDraw> {
    // the claim kept the sweep's signals (its needs); a case without them gives no band
    let sw = exp.sweeps.get(sweep)?;
    let cases: Vec<_> = (0..sw.cases.len()).map(kept).collect::<Option<_>>()?;
    let reference = |c: usize| sw.cases[c].reference;
    let which = match signal {
        SignalKind::Original => noise::NoisySignal::Original,
        SignalKind::Residual => noise::NoisySignal::Residual,
    };
    // one noisy signal of case `c` under this seed into `x`, against its reference's clean
    // signal with the σ of its noise (as the analysis draws it)
    let draw_into = |c: usize, x: &mut Vec<f64>| -> Option<()> {
        let sc: &SignalCase = cases.get(c)?;
        let sigma = sigmas.get(c)?;
        let healthy =
            noise::HealthySignal::with_sigma(&cases.get(reference(c))?.clean, sigma.reference);
        let seed = exp.simulation_of(sweep, c).seed.wrapping_add(k);
        let key = noise_case_key(sweep, c);
        noise::noisy_signal_with_sigma(&sc.clean, sigma.own, &healthy, seed, key, which, x).ok()
    };
    // as `case_indicators`: a reference against its own RMS, the others against their
    // reference's noisy signal of this seed, whose moments are computed once
    let mut x = Vec::new();
    let mut references: Vec<Option<indicators::Reference>> =
        (0..cases.len()).map(|_| None).collect();
    for c in 0..cases.len() {
        let r = reference(c);
        if references.get(r)?.is_none() {
            draw_into(r, &mut x)?;
            references[r] = Some(indicators::Reference::new(&x));
        }
    }
    let mut out = Vec::with_capacity(cases.len());
    for c in 0..cases.len() {
        let r = reference(c);
        let healthy = references.get(r)?.as_ref()?;
        if c != r {
            draw_into(c, &mut x)?;
        }
        out.push(case_indicators(&x, healthy, c == r));
    }
    Some(out)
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
    fn each_case_is_drawn_against_its_own_healthy_reference() {
        use crate::signal::indicators::Indicator;
        use std::sync::Arc;
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        // cases (20 Hz, 0), (20 Hz, 30 %), (40 Hz, 0), (40 Hz, 30 %): references 0, 0, 2, 2
        let exp = crate::experiment::load_text(
            &root.join("experiments/noise-band-grid.yaml"),
            "title: t\nbase: base/paper.yaml\nsimulation: {sample_rate_hz: 268200.0}\nsweeps:\n  - id: g\n    grid:\n      - {parameter: operating.shaft_frequency_hz, values: [20, 40]}\n      - {parameter: crack.clp_percent, values: [0, 30]}\noutputs:\n  - {kind: crack_cases, id: t, sweep: g}\n",
        )
        .unwrap();
        let refs: Vec<usize> = exp.sweeps[0].cases.iter().map(|c| c.reference).collect();
        assert_eq!(refs, vec![0, 0, 2, 2]);
        // the 40 Hz records are shorter than the 20 Hz ones, and of another amplitude
        let signal = |n: usize, a: f64| -> SignalCase {
            let x: Vec<f64> = (0..n).map(|i| a * (0.3 * i as f64).sin()).collect();
            SignalCase {
                noisy: noise::noisy_case(&x, &x, 20.0, 1, 0).unwrap(),
                clean: Arc::new(x),
                spectrum_original: None,
                spectrum_residual: None,
            }
        };
        let cases = [
            signal(64, 1e-6),
            signal(64, 2e-6),
            signal(48, 5e-6),
            signal(48, 7e-6),
        ];
        let kept = |c: usize| cases.get(c);
        let band = NoiseBand::new(1);
        let rms = Metric::Indicator(Indicator::Rms);
        let values = |c: usize, q: Quantity| {
            band.values(&exp, &kept, 0, c, SignalKind::Original, rms, q)
                .unwrap()
        };
        assert!(values(2, Quantity::Normalised).iter().all(|&v| v == 1.0));
        let (v3, v2) = (values(3, Quantity::Value), values(2, Quantity::Value));
        let n3 = values(3, Quantity::Normalised);
        assert_eq!(n3.len(), SEEDS as usize);
        for k in 0..n3.len() {
            assert_eq!(n3[k], v3[k] / v2[k], "seed {k}");
        }
        // at 20 Hz, against case 0
        let (v1, v0) = (values(1, Quantity::Value), values(0, Quantity::Value));
        assert_eq!(values(1, Quantity::Normalised)[0], v1[0] / v0[0]);
    }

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
