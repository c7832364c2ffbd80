//! The paper's Table 5 time-domain indicators (docs/model.md §5.1).
//!
//! All indicators are computed on the signal exactly as given; [`indicators`] does **not** remove
//! the mean. RMS and KU subtract the sample mean because Table 5 writes them with `x(n) − x̄`;
//! Peak = ½(max − min) is shift-invariant; CF_std, SF and IF use `|x(n)|` of the given samples.
//! The pipeline passes the zero-mean original signal (docs/model.md §4.8, pitfall P6; see
//! [`crate::signal::noise::remove_mean`]) or the paper's residual r, whose mean is only the
//! sample mean of the noise.
//!
//! Units: the signal's own (metres in this project). Every indicator is dimensionless except Peak
//! and RMS, and Thikat, whose exponent `Peak` carries the signal's unit: with Peak in metres
//! (≈ 1e-6) `(RMS/RMS_h)^Peak ≈ 1` (docs/model.md P7, N11). Pass SI metres to match the paper.

use serde::{Deserialize, Serialize};

/// The paper's Table 5 indicators of one signal (docs/model.md §5.1). Every field of a value returned by
/// [`indicators`] is finite.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Indicators {
    /// ½ (max x − min x), in the signal's unit (paper Table 5).
    pub peak: f64,
    /// sqrt((1/N) Σ (x − x̄)²), a standard deviation, in the signal's unit (paper Table 5).
    pub rms: f64,
    /// Peak / RMS: the convention all six panels of the paper's Fig. 22 satisfy (docs/model.md §5.1, P5).
    pub cf: f64,
    /// max |x| / RMS: the crest factor as printed in Table 5 (docs/model.md §5.1, "CF_std").
    pub cf_std: f64,
    /// (1/N) Σ (x − x̄)⁴ / [(1/N) Σ (x − x̄)²]², non-excess (Gaussian = 3) (paper Table 5).
    pub ku: f64,
    /// RMS / ((1/N) Σ |x|) (paper Table 5).
    pub sf: f64,
    /// Peak / ((1/N) Σ |x|) = CF · SF (paper Table 5).
    pub impulse_factor: f64,
    /// ln[KU + RMS/RMS_h], natural log (docs/model.md §5.1, P7).
    pub talaf: f64,
    /// ln[KU^CF + (RMS/RMS_h)^Peak], natural log, Peak in the signal's unit (docs/model.md §5.1, P7).
    pub thikat: f64,
}

/// Why the indicators of a signal are undefined.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IndicatorError {
    /// The signal has no samples.
    #[error("indicators of an empty signal are undefined")]
    Empty,
    /// A sample is NaN or infinite.
    #[error("signal sample {index} is not finite ({value})")]
    NonFiniteSample { index: usize, value: f64 },
    /// The signal is constant (or its deviations underflow): RMS = 0, so CF, KU, SF, IF, Talaf and
    /// Thikat are undefined.
    #[error("signal is constant (RMS = 0): CF, KU, SF, IF, Talaf and Thikat are undefined")]
    ZeroRms,
    /// The healthy reference RMS_h must be finite and > 0.
    #[error("healthy reference RMS must be finite and > 0, got {0}")]
    InvalidReference(f64),
    /// An indicator overflowed (only for signals with magnitudes far outside any physical range).
    #[error("indicator {0} is not finite for this signal")]
    NonFiniteResult(&'static str),
}

/// The paper's Table 5 indicators of `x` (docs/model.md §5.1), with `rms_healthy` = RMS_h, the RMS of the
/// healthy signal of the same kind (original or residual) used by Talaf and Thikat.
///
/// Computed on `x` as given, without removing its mean (see the module documentation).
///
/// Degenerate inputs return an error, never a NaN or a panic: an empty signal
/// ([`IndicatorError::Empty`]), a NaN/infinite sample ([`IndicatorError::NonFiniteSample`]), a
/// constant signal or one whose squared deviations underflow to an RMS of 0
/// ([`IndicatorError::ZeroRms`]), and RMS_h that is not finite and positive
/// ([`IndicatorError::InvalidReference`]). A single sample is a constant signal.
///
/// Numerics: two passes (mean, then central moments); the deviations are scaled by a power of two
/// before the 2nd and 4th powers, which is exact and only prevents over/underflow; Thikat is
/// evaluated as a log-sum-exp so that KU^CF cannot overflow.
pub fn indicators(x: &[f64], rms_healthy: f64) -> Result<Indicators, IndicatorError> {
    if !(rms_healthy.is_finite() && rms_healthy > 0.0) {
        return Err(IndicatorError::InvalidReference(rms_healthy));
    }
    from_moments(&Moments::of(x)?, rms_healthy)
}

/// The indicators of a healthy (reference) signal, referenced to its own RMS: RMS/RMS_h = 1, so
/// Talaf_h = ln(KU_h + 1) and Thikat_h = ln(KU_h^CF_h + 1) (docs/model.md §5.1).
pub fn reference_indicators(x_healthy: &[f64]) -> Result<Indicators, IndicatorError> {
    let m = Moments::of(x_healthy)?;
    from_moments(&m, m.rms)
}

/// The healthy (reference) signal of a sweep, its moments computed once for every case that
/// is referenced to it: [`Reference::indicators`] is [`reference_indicators`] of the signal and
/// [`Reference::rms`] its [`rms`], with the same numbers and errors.
pub struct Reference {
    moments: Result<Moments, IndicatorError>,
}

impl Reference {
    pub fn new(x_healthy: &[f64]) -> Self {
        Self {
            moments: Moments::of(x_healthy),
        }
    }

    /// [`reference_indicators`] of the healthy signal.
    pub fn indicators(&self) -> Result<Indicators, IndicatorError> {
        let m = self.moments.as_ref().map_err(Clone::clone)?;
        from_moments(m, m.rms)
    }

    /// [`rms`] of the healthy signal.
    pub fn rms(&self) -> Result<f64, IndicatorError> {
        self.moments.as_ref().map(|m| m.rms).map_err(Clone::clone)
    }
}

fn from_moments(m: &Moments, rms_healthy: f64) -> Result<Indicators, IndicatorError> {
    let cf = m.peak / m.rms;
    let ind = Indicators {
        peak: m.peak,
        rms: m.rms,
        cf,
        cf_std: m.max_abs / m.rms,
        ku: m.ku,
        sf: m.rms / m.mean_abs,
        impulse_factor: m.peak / m.mean_abs,
        talaf: talaf(m.ku, m.rms, rms_healthy),
        thikat: thikat(m.ku, cf, m.peak, m.rms, rms_healthy),
    };
    for which in Indicator::ALL {
        if !which.get(&ind).is_finite() {
            return Err(IndicatorError::NonFiniteResult(which.name()));
        }
    }
    Ok(ind)
}

/// RMS as Table 5 defines it: sqrt((1/N) Σ (x − x̄)²), the standard deviation (paper Table 5).
/// Same errors as [`indicators`] for empty, non-finite or constant signals.
pub fn rms(x: &[f64]) -> Result<f64, IndicatorError> {
    Moments::of(x).map(|m| m.rms)
}

/// Talaf = ln[KU + RMS/RMS_h], natural log (docs/model.md §5.1, paper Table 5). Formula only, no validation.
pub fn talaf(ku: f64, rms: f64, rms_healthy: f64) -> f64 {
    (ku + rms / rms_healthy).ln()
}

/// Thikat = ln[KU^CF + (RMS/RMS_h)^Peak], natural log, Peak in the signal's unit (docs/model.md §5.1,
/// paper Table 5). Evaluated as ln(e^a + e^b), a = CF·ln KU, b = Peak·ln(RMS/RMS_h), by
/// log-sum-exp (equal to the direct form to rounding, but without overflow of KU^CF).
/// Formula only, no validation.
pub fn thikat(ku: f64, cf: f64, peak: f64, rms: f64, rms_healthy: f64) -> f64 {
    let a = cf * ku.ln();
    let b = peak * (rms / rms_healthy).ln();
    let (hi, lo) = if a >= b { (a, b) } else { (b, a) };
    hi + (lo - hi).exp().ln_1p()
}

/// Percentage change 100 (I − I_h)/I_h relative to the healthy value of the same signal type
/// (docs/model.md §5.1; paper Figs. 23, 24, 27, 28, 31, 32). `None` when `healthy` is 0 or either value is
/// not finite.
#[cfg(test)]
pub fn percent_change(value: f64, healthy: f64) -> Option<f64> {
    finite_ratio(value - healthy, healthy).map(|r| 100.0 * r)
}

/// Normalised value I / I_h (docs/model.md §5.1; paper Figs. 25, 26). `None` when `healthy` is 0 or
/// either value is not finite.
#[cfg(test)]
pub fn normalised(value: f64, healthy: f64) -> Option<f64> {
    finite_ratio(value, healthy)
}

#[cfg(test)]
fn finite_ratio(num: f64, den: f64) -> Option<f64> {
    let r = num / den;
    (num.is_finite() && den.is_finite() && den != 0.0 && r.is_finite()).then_some(r)
}

/// One indicator, addressable by a stable name (serde uses the same snake_case name).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Indicator {
    Peak,
    Rms,
    Cf,
    CfStd,
    Ku,
    Sf,
    If,
    Talaf,
    Thikat,
}

impl Indicator {
    /// All nine indicators, in the order of the [`Indicators`] fields.
    pub const ALL: [Indicator; 9] = [
        Indicator::Peak,
        Indicator::Rms,
        Indicator::Cf,
        Indicator::CfStd,
        Indicator::Ku,
        Indicator::Sf,
        Indicator::If,
        Indicator::Talaf,
        Indicator::Thikat,
    ];

    /// The paper's eight indicators in the order of its figure legends (Figs. 23, 24, 27, 28, 31,
    /// 32, read row by row: "RMS KU / SF Talaf / Peak CF / IF Thikat"). CF is the Peak/RMS one.
    pub const PAPER: [Indicator; 8] = [
        Indicator::Rms,
        Indicator::Ku,
        Indicator::Sf,
        Indicator::Talaf,
        Indicator::Peak,
        Indicator::Cf,
        Indicator::If,
        Indicator::Thikat,
    ];

    /// Stable machine name (snake_case, as in serde): "peak", "rms", "cf", "cf_std", "ku", "sf",
    /// "if", "talaf", "thikat".
    pub fn name(self) -> &'static str {
        match self {
            Indicator::Peak => "peak",
            Indicator::Rms => "rms",
            Indicator::Cf => "cf",
            Indicator::CfStd => "cf_std",
            Indicator::Ku => "ku",
            Indicator::Sf => "sf",
            Indicator::If => "if",
            Indicator::Talaf => "talaf",
            Indicator::Thikat => "thikat",
        }
    }

    /// Display label: the paper's ("Peak", "RMS", "CF", "KU", "SF", "IF", "Talaf", "Thikat");
    /// "CF_std" for Table 5's max|x|/RMS, which the paper does not plot.
    pub fn label(self) -> &'static str {
        match self {
            Indicator::Peak => "Peak",
            Indicator::Rms => "RMS",
            Indicator::Cf => "CF",
            Indicator::CfStd => "CF_std",
            Indicator::Ku => "KU",
            Indicator::Sf => "SF",
            Indicator::If => "IF",
            Indicator::Talaf => "Talaf",
            Indicator::Thikat => "Thikat",
        }
    }

    /// The indicator with this stable [`name`](Indicator::name), if any.
    pub fn from_name(name: &str) -> Option<Indicator> {
        Indicator::ALL.into_iter().find(|i| i.name() == name)
    }

    /// This indicator's value in `ind`.
    pub fn get(self, ind: &Indicators) -> f64 {
        match self {
            Indicator::Peak => ind.peak,
            Indicator::Rms => ind.rms,
            Indicator::Cf => ind.cf,
            Indicator::CfStd => ind.cf_std,
            Indicator::Ku => ind.ku,
            Indicator::Sf => ind.sf,
            Indicator::If => ind.impulse_factor,
            Indicator::Talaf => ind.talaf,
            Indicator::Thikat => ind.thikat,
        }
    }
}

impl std::fmt::Display for Indicator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

/// Sample statistics shared by the indicators.
struct Moments {
    peak: f64,
    rms: f64,
    ku: f64,
    max_abs: f64,
    mean_abs: f64,
}

impl Moments {
    fn of(x: &[f64]) -> Result<Moments, IndicatorError> {
        if x.is_empty() {
            return Err(IndicatorError::Empty);
        }
        let n = x.len() as f64;
        let (mut max, mut min, mut sum, mut sum_abs) = (f64::NEG_INFINITY, f64::INFINITY, 0.0, 0.0);
        let mut finite = true;
        for &v in x {
            finite &= v.is_finite();
            max = max.max(v);
            min = min.min(v);
            sum += v;
            sum_abs += v.abs();
        }
        if !finite {
            let (index, &value) = x
                .iter()
                .enumerate()
                .find(|(_, v)| !v.is_finite())
                .expect("a sample is not finite");
            return Err(IndicatorError::NonFiniteSample { index, value });
        }
        if max == min {
            return Err(IndicatorError::ZeroRms);
        }
        let mean = sum / n;
        let max_dev = (max - mean).abs().max((min - mean).abs());
        // Exact power-of-two scaling of the deviations (avoids over/underflow of d², d⁴).
        let scale = 2f64.powi(max_dev.log2().floor() as i32);
        let inv = 1.0 / scale;
        let (mut s2, mut s4) = (0.0, 0.0);
        for &v in x {
            let d = (v - mean) * inv;
            let d2 = d * d;
            s2 += d2;
            s4 += d2 * d2;
        }
        let m2 = s2 / n;
        let m4 = s4 / n;
        let rms = scale * m2.sqrt();
        if !(rms > 0.0 && rms.is_finite()) {
            return Err(IndicatorError::ZeroRms);
        }
        Ok(Moments {
            peak: 0.5 * (max - min),
            rms,
            ku: m4 / (m2 * m2),
            max_abs: max.abs().max(min.abs()),
            mean_abs: sum_abs / n,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, SQRT_2};

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(f64::MIN_POSITIVE)
    }

    #[track_caller]
    fn assert_close(a: f64, b: f64, rel: f64) {
        assert!(close(a, b, rel), "{a} vs {b} (rel tol {rel})");
    }

    #[test]
    fn hand_computed_zero_mean_sequence() {
        // x = [3, −1, −1, −1]: mean 0, max 3, min −1, Σx² = 12, Σx⁴ = 84, Σ|x| = 6.
        let x = [3.0, -1.0, -1.0, -1.0];
        let rms_h = 3f64.sqrt() / 2.0; // RMS/RMS_h = 2
        let i = indicators(&x, rms_h).unwrap();
        let r3 = 3f64.sqrt();
        assert_close(i.peak, 2.0, 1e-15);
        assert_close(i.rms, r3, 1e-15);
        assert_close(i.cf, 2.0 / r3, 1e-15);
        assert_close(i.cf_std, r3, 1e-15);
        assert_close(i.ku, 7.0 / 3.0, 1e-15); // (84/4) / 3²
        assert_close(i.sf, r3 / 1.5, 1e-15);
        assert_close(i.impulse_factor, 4.0 / 3.0, 1e-15);
        assert_close(i.talaf, (7.0 / 3.0 + 2.0f64).ln(), 1e-15);
        let thikat = ((7.0f64 / 3.0).powf(2.0 / r3) + 2f64.powf(2.0)).ln();
        assert_close(i.thikat, thikat, 1e-14);
    }

    #[test]
    fn hand_computed_sequence_with_mean_is_not_demeaned() {
        // x = [1, 2, 3, 6]: mean 3, deviations [−2, −1, 0, 3], Σd² = 14, Σd⁴ = 98, Σ|x| = 12.
        let x = [1.0, 2.0, 3.0, 6.0];
        let i = indicators(&x, 1.0).unwrap();
        let rms = 3.5f64.sqrt();
        assert_close(i.peak, 2.5, 1e-15);
        assert_close(i.rms, rms, 1e-15);
        assert_close(i.ku, (98.0 / 4.0) / (3.5 * 3.5), 1e-15);
        // |x| of the given samples, not of the deviations:
        assert_close(i.cf_std, 6.0 / rms, 1e-15);
        assert_close(i.sf, rms / 3.0, 1e-15);
        assert_close(i.impulse_factor, 2.5 / 3.0, 1e-15);
        assert_close(i.talaf, (i.ku + rms).ln(), 1e-15);
        assert_close(i.thikat, (i.ku.powf(i.cf) + rms.powf(2.5)).ln(), 1e-14);
    }

    #[test]
    fn sine_over_whole_periods() {
        // 8 periods of M = 100 samples: samples hit ±1, so Peak = 1 and max|x| = 1.
        let m = 100usize;
        let x: Vec<f64> = (0..8 * m)
            .map(|n| (2.0 * PI * n as f64 / m as f64).sin())
            .collect();
        let i = reference_indicators(&x).unwrap();
        assert_close(i.rms, 1.0 / SQRT_2, 1e-13);
        assert_close(i.cf, SQRT_2, 1e-13);
        assert_close(i.cf_std, SQRT_2, 1e-13);
        assert_close(i.ku, 1.5, 1e-13);
        // Sampled |sin| over a period averages (2/M) cot(π/M) exactly (M even); → 2/π as M → ∞.
        let mean_abs = 2.0 / m as f64 / (PI / m as f64).tan();
        assert_close(i.sf, (1.0 / SQRT_2) / mean_abs, 1e-13);
        assert_close(i.sf, PI / (2.0 * SQRT_2), 4e-4);
        assert_close(i.impulse_factor, i.cf * i.sf, 1e-14);
        assert_close(i.talaf, (1.5f64 + 1.0).ln(), 1e-14);
        assert_close(i.thikat, (1.5f64.powf(SQRT_2) + 1.0).ln(), 1e-13);
    }

    #[test]
    fn gaussian_noise_kurtosis_is_three() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, StandardNormal};
        let n = 200_000;
        let mut rng = rand_chacha::ChaCha20Rng::seed_from_u64(7);
        let x: Vec<f64> = (0..n).map(|_| StandardNormal.sample(&mut rng)).collect();
        let i = reference_indicators(&x).unwrap();
        // Standard errors for Gaussian samples: KU sqrt(24/N), RMS sqrt(1/(2N)) relative,
        // SF = sqrt(π/2) with a delta-method s.e. below 1/sqrt(N). Allow 4 s.e.
        let se_ku = (24.0 / n as f64).sqrt();
        assert!((i.ku - 3.0).abs() < 4.0 * se_ku, "KU = {}", i.ku);
        assert!(
            (i.rms - 1.0).abs() < 4.0 * (0.5 / n as f64).sqrt(),
            "RMS = {}",
            i.rms
        );
        let sf = (PI / 2.0).sqrt();
        assert!((i.sf - sf).abs() < 4.0 / (n as f64).sqrt(), "SF = {}", i.sf);
    }

    #[test]
    fn degenerate_inputs_are_errors_not_nan() {
        assert_eq!(indicators(&[], 1.0), Err(IndicatorError::Empty));
        assert_eq!(indicators(&[1.5], 1.0), Err(IndicatorError::ZeroRms));
        assert_eq!(indicators(&[0.1; 7], 1.0), Err(IndicatorError::ZeroRms));
        assert_eq!(indicators(&[0.0; 7], 1.0), Err(IndicatorError::ZeroRms));
        assert!(matches!(
            indicators(&[0.0, f64::NAN, 1.0], 1.0),
            Err(IndicatorError::NonFiniteSample { index: 1, .. })
        ));
        assert!(matches!(
            indicators(&[0.0, f64::INFINITY], 1.0),
            Err(IndicatorError::NonFiniteSample { index: 1, .. })
        ));
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                indicators(&[1.0, -1.0], bad),
                Err(IndicatorError::InvalidReference(_))
            ));
        }
        assert_eq!(reference_indicators(&[]), Err(IndicatorError::Empty));
        assert_eq!(rms(&[2.0, 2.0]), Err(IndicatorError::ZeroRms));
        assert_eq!(percent_change(1.0, 0.0), None);
        assert_eq!(percent_change(f64::NAN, 1.0), None);
        assert_eq!(normalised(1.0, 0.0), None);
        assert_eq!(normalised(1.0, f64::INFINITY), None);
    }

    #[test]
    fn extreme_magnitudes_stay_finite_and_scale_invariant() {
        let base = [3.0, -1.0, -1.0, -1.0, 0.5, 0.25];
        let ref_i = reference_indicators(&base).unwrap();
        for s in [1e-160, 1e-7, 1e150] {
            let x: Vec<f64> = base.iter().map(|v| v * s).collect();
            let i = reference_indicators(&x).unwrap();
            assert_close(i.rms, ref_i.rms * s, 1e-14);
            assert_close(i.ku, ref_i.ku, 1e-14);
            assert_close(i.cf, ref_i.cf, 1e-14);
        }
        // A lone impulse in 20 000 samples: KU ≈ N, CF ≈ √N/2; KU^CF ≈ 10^304 is handled in logs.
        let mut x = vec![0.0; 20_000];
        x[123] = 1.0;
        let i = reference_indicators(&x).unwrap();
        assert!(
            i.thikat.is_finite() && i.thikat > 690.0,
            "Thikat = {}",
            i.thikat
        );
        assert_close(i.thikat, i.cf * i.ku.ln(), 1e-12);
    }

    #[test]
    fn reference_indicators_use_their_own_rms() {
        let x = [3.0, -1.0, -1.0, -1.0, 0.5, 0.25];
        let r = rms(&x).unwrap();
        assert_eq!(
            reference_indicators(&x).unwrap(),
            indicators(&x, r).unwrap()
        );
        let i = reference_indicators(&x).unwrap();
        assert_close(i.talaf, (i.ku + 1.0).ln(), 1e-15);
    }

    #[test]
    fn percent_change_and_normalised() {
        assert_close(percent_change(34.14, 2.98).unwrap(), 1045.6, 1e-4); // docs/model.md §5.1 ≈ +1046 %
        assert_close(normalised(34.14, 2.98).unwrap(), 11.456, 1e-4); // docs/model.md §5.1 ≈ 11.5
        assert_eq!(percent_change(2.0, 2.0), Some(0.0));
        assert_close(percent_change(1.0, 4.0).unwrap(), -75.0, 1e-15);
    }

    #[test]
    fn names_labels_and_access() {
        let i = Indicators {
            peak: 1.0,
            rms: 2.0,
            cf: 3.0,
            cf_std: 4.0,
            ku: 5.0,
            sf: 6.0,
            impulse_factor: 7.0,
            talaf: 8.0,
            thikat: 9.0,
        };
        for (k, which) in Indicator::ALL.into_iter().enumerate() {
            assert_eq!(which.get(&i), (k + 1) as f64, "{which:?}");
            assert_eq!(Indicator::from_name(which.name()), Some(which));
            let json = serde_json::to_string(&which).unwrap();
            assert_eq!(json, format!("\"{}\"", which.name()));
        }
        let labels: Vec<&str> = Indicator::PAPER.iter().map(|i| i.label()).collect();
        assert_eq!(
            labels,
            ["RMS", "KU", "SF", "Talaf", "Peak", "CF", "IF", "Thikat"]
        );
        assert_eq!(Indicator::from_name("CF"), None);
        assert_eq!(Indicator::If.to_string(), "IF");
    }

    /// One panel of the paper's Fig. 22, values as printed (Peak and RMS in m).
    struct Panel {
        name: &'static str,
        peak: f64,
        rms: f64,
        ku: f64,
        cf: f64,
        sf: f64,
        impulse_factor: f64,
        talaf: f64,
        thikat: f64,
        rms_h: f64,
    }

    const RMS_H_ORIGINAL: f64 = 6.68e-7;
    const RMS_H_RESIDUAL: f64 = 9.26e-8;

    // CF = 3.14 in panel (c) is the paper's printed value, not π.
    #[rustfmt::skip]
    #[allow(clippy::approx_constant)]
    const FIG22: [Panel; 6] = [
        Panel { name: "a", peak: 1.73e-6, rms: 6.68e-7, ku: 4.07, cf: 2.59, sf: 1.32, impulse_factor: 3.42, talaf: 1.62, thikat: 3.67, rms_h: RMS_H_ORIGINAL },
        Panel { name: "b", peak: 3.63e-7, rms: 9.26e-8, ku: 2.98, cf: 3.92, sf: 1.25, impulse_factor: 4.92, talaf: 1.38, thikat: 4.30, rms_h: RMS_H_RESIDUAL },
        Panel { name: "c", peak: 2.13e-6, rms: 6.78e-7, ku: 4.07, cf: 3.14, sf: 1.32, impulse_factor: 4.13, talaf: 1.63, thikat: 4.42, rms_h: RMS_H_ORIGINAL },
        Panel { name: "d", peak: 9.90e-7, rms: 1.36e-7, ku: 10.59, cf: 7.25, sf: 1.46, impulse_factor: 10.62, talaf: 2.49, thikat: 17.11, rms_h: RMS_H_RESIDUAL },
        Panel { name: "e", peak: 2.57e-6, rms: 7.21e-7, ku: 5.34, cf: 3.56, sf: 1.34, impulse_factor: 4.78, talaf: 1.86, thikat: 5.97, rms_h: RMS_H_ORIGINAL },
        Panel { name: "f", peak: 2.49e-6, rms: 2.82e-7, ku: 34.14, cf: 8.85, sf: 2.14, impulse_factor: 18.93, talaf: 3.62, thikat: 31.24, rms_h: RMS_H_RESIDUAL },
    ];

    /// Half a unit in the last printed digit: 3 significant digits for Peak and RMS, 2 decimals
    /// for the rest.
    fn half_ulp_sig3(v: f64) -> f64 {
        0.5 * 10f64.powi(v.abs().log10().floor() as i32 - 2)
    }
    const HALF_ULP_2DP: f64 = 0.005;

    /// Range of `f` over the box `inputs[i] ± halfwidths[i]` (f is monotone in each input, so the
    /// corners bound it).
    fn range(f: impl Fn(&[f64]) -> f64, inputs: &[f64], halfwidths: &[f64]) -> (f64, f64) {
        let n = inputs.len();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for mask in 0..(1u32 << n) {
            let p: Vec<f64> = (0..n)
                .map(|i| {
                    inputs[i]
                        + if mask >> i & 1 == 1 {
                            halfwidths[i]
                        } else {
                            -halfwidths[i]
                        }
                })
                .collect();
            let v = f(&p);
            lo = lo.min(v);
            hi = hi.max(v);
        }
        (lo, hi)
    }

    /// True when the printed value (± half a unit of its last digit) is reachable from the
    /// printed inputs (± half a unit of theirs).
    fn consistent(
        f: impl Fn(&[f64]) -> f64,
        inputs: &[f64],
        halfwidths: &[f64],
        printed: f64,
        printed_half: f64,
    ) -> bool {
        let (lo, hi) = range(f, inputs, halfwidths);
        printed + printed_half >= lo && printed - printed_half <= hi
    }

    fn talaf_of(p: &[f64]) -> f64 {
        talaf(p[0], p[1], p[2])
    }
    fn thikat_of(p: &[f64]) -> f64 {
        thikat(p[0], p[1], p[2], p[3], p[4])
    }

    #[test]
    fn fig22_talaf_thikat_arithmetic_matches_the_paper() {
        // Spec §5.1 worked values (3 decimals) from the printed KU/CF/RMS/Peak.
        let near = |a: f64, b: f64| assert!((a - b).abs() <= 5e-4, "{a} vs {b}");
        near(talaf(4.07, 6.68e-7, 6.68e-7), 1.623);
        near(thikat(4.07, 2.59, 1.73e-6, 6.68e-7, 6.68e-7), 3.661);
        near(talaf(34.14, 2.82e-7, 9.26e-8), 3.616);
        near(thikat(34.14, 8.85, 2.49e-6, 2.82e-7, 9.26e-8), 31.245);
        // Every panel: the printed Talaf and Thikat follow from the printed KU, CF, Peak, RMS,
        // with RMS_h the printed healthy RMS of the same kind of signal.
        for p in &FIG22 {
            let hw = |v: f64| half_ulp_sig3(v);
            assert!(
                consistent(
                    talaf_of,
                    &[p.ku, p.rms, p.rms_h],
                    &[HALF_ULP_2DP, hw(p.rms), hw(p.rms_h)],
                    p.talaf,
                    HALF_ULP_2DP
                ),
                "Talaf panel ({}): {:?} vs {}",
                p.name,
                range(
                    talaf_of,
                    &[p.ku, p.rms, p.rms_h],
                    &[HALF_ULP_2DP, hw(p.rms), hw(p.rms_h)]
                ),
                p.talaf
            );
            let inputs = [p.ku, p.cf, p.peak, p.rms, p.rms_h];
            let hws = [
                HALF_ULP_2DP,
                HALF_ULP_2DP,
                hw(p.peak),
                hw(p.rms),
                hw(p.rms_h),
            ];
            assert!(
                consistent(thikat_of, &inputs, &hws, p.thikat, HALF_ULP_2DP),
                "Thikat panel ({}): {:?} vs {}",
                p.name,
                range(thikat_of, &inputs, &hws),
                p.thikat
            );
        }
    }

    #[test]
    fn fig22_log10_would_not_match() {
        // The same consistency check rejects the base-10 logarithm in every panel (docs/model.md §5.1),
        // so the check above can fail.
        for p in &FIG22 {
            let talaf10 = |q: &[f64]| (q[0] + q[1] / q[2]).log10();
            let hw = half_ulp_sig3;
            assert!(
                !consistent(
                    talaf10,
                    &[p.ku, p.rms, p.rms_h],
                    &[HALF_ULP_2DP, hw(p.rms), hw(p.rms_h)],
                    p.talaf,
                    HALF_ULP_2DP
                ),
                "panel ({})",
                p.name
            );
        }
    }

    #[test]
    fn fig22_cf_is_peak_over_rms_and_if_is_cf_times_sf() {
        for p in &FIG22 {
            let hw = half_ulp_sig3;
            assert!(
                consistent(
                    |q| q[0] / q[1],
                    &[p.peak, p.rms],
                    &[hw(p.peak), hw(p.rms)],
                    p.cf,
                    HALF_ULP_2DP
                ),
                "CF = Peak/RMS, panel ({})",
                p.name
            );
            assert!(
                consistent(
                    |q| q[0] * q[1],
                    &[p.cf, p.sf],
                    &[HALF_ULP_2DP, HALF_ULP_2DP],
                    p.impulse_factor,
                    HALF_ULP_2DP
                ),
                "IF = CF·SF, panel ({})",
                p.name
            );
        }
    }

    #[test]
    fn fig22_targets_of_spec() {
        // Spec §5.1 targets derived from Fig. 22: residual KU ratio 11.5, CF ratio 2.26,
        // original Thikat +62.7 %.
        let (b, f) = (&FIG22[1], &FIG22[5]);
        assert_close(normalised(f.ku, b.ku).unwrap(), 11.46, 1e-3);
        assert_close(normalised(f.cf, b.cf).unwrap(), 2.258, 1e-3);
        assert_close(
            percent_change(FIG22[4].thikat, FIG22[0].thikat).unwrap(),
            62.67,
            1e-3,
        );
    }
}
