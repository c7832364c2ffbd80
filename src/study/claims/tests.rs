//! The claim kinds against a fake [`MetricSource`].

use super::constant::Constant;
use super::fit::Fit;
use super::kind::Relation;
use super::monotonic::{Direction, Monotonic};
use super::peak_count::PeakCount;
use super::ranking::{Aggregate, Rank, Ranking};
use super::rise_then_fall::RiseThenFall;
use super::scalar::{Bound, Scalar};
use super::values::Values;
use super::*;
use crate::signal::indicators::Indicator;
use crate::study::metric::{Metric, Quantity, ScalarMetric, SignalKind};

/// One sweep; KU rises, SF falls, RMS is constant after case 2.
struct Fake;

impl MetricSource for Fake {
    fn value(&self, _s: usize, c: usize, _sig: SignalKind, m: Metric) -> Option<f64> {
        let c = c as f64;
        Some(match m {
            Metric::Indicator(Indicator::Ku) => 3.0 + c * c,
            Metric::Indicator(Indicator::Sf) => 1.3 - 0.01 * c,
            Metric::Indicator(Indicator::Rms) => {
                if c < 2.0 {
                    1.0 + c
                } else {
                    3.0
                }
            }
            Metric::Indicator(Indicator::Peak) => [1.0, 3.0, 2.0, 1.5][c as usize],
            _ => return None,
        })
    }
    fn case_count(&self, _s: usize) -> usize {
        4
    }
    fn x(&self, _s: usize, c: usize) -> f64 {
        c as f64
    }
    fn sweep_id(&self, _s: usize) -> &str {
        "s"
    }
    fn cracked_teeth(&self, _s: usize, c: usize) -> usize {
        c
    }
    fn peak_count(&self, _s: usize, c: usize, _sig: SignalKind, _b: [f64; 2]) -> Option<usize> {
        Some(if c == 3 { 2 } else { c })
    }
    fn scalar(&self, _m: ScalarMetric) -> Option<f64> {
        Some(1.6326)
    }
}

fn spec(check: Check) -> ClaimSpec {
    ClaimSpec {
        id: "c".into(),
        statement: "s".into(),
        paper_figure: None,
        paper_value: String::new(),
        check,
        item: 0,
    }
}

fn claim(check: Check) -> Verdict {
    evaluate(&spec(check), &Fake).verdict
}

const KU: Metric = Metric::Indicator(Indicator::Ku);
const SF: Metric = Metric::Indicator(Indicator::Sf);
const RMS: Metric = Metric::Indicator(Indicator::Rms);
const PEAK: Metric = Metric::Indicator(Indicator::Peak);
const R: SignalKind = SignalKind::Residual;

fn mono(metrics: Vec<Metric>, direction: Direction) -> Check {
    Check::Monotonic(Monotonic {
        sweep: 0,
        signal: R,
        metrics,
        direction,
        from_case: 0,
        to_case: 3,
        tolerance: 0.0,
    })
}

#[test]
fn monotonic_agrees_and_differs() {
    assert_eq!(
        claim(mono(vec![KU], Direction::Increasing)),
        Verdict::Agrees
    );
    assert_eq!(
        claim(mono(vec![KU, SF], Direction::Increasing)),
        Verdict::Differs
    );
    assert_eq!(
        claim(mono(vec![SF], Direction::Decreasing)),
        Verdict::Agrees
    );
}

#[test]
fn value_claims_use_the_relative_tolerance() {
    let v = |expected, tolerance| {
        Check::Values(Values {
            sweep: 0,
            case: 3,
            signal: R,
            metric: KU,
            quantity: Quantity::Value,
            expected,
            tolerance,
        })
    };
    assert_eq!(claim(v(12.0, 0.0)), Verdict::Agrees);
    assert_eq!(claim(v(10.0, 0.25)), Verdict::Agrees);
    assert_eq!(claim(v(10.0, 0.1)), Verdict::Differs);
}

#[test]
fn ranking_constant_rise_fall_and_peaks() {
    let rank = |expected, r| {
        Check::Ranking(Ranking {
            sweep: 0,
            signal: R,
            quantity: Quantity::PercentChange,
            candidates: vec![KU, SF, RMS],
            expected,
            rank: r,
            aggregate: Aggregate::MaxAbs,
            from_case: 1,
            to_case: 3,
        })
    };
    assert_eq!(claim(rank(KU, Rank::Largest)), Verdict::Agrees);
    assert_eq!(claim(rank(SF, Rank::Smallest)), Verdict::Agrees);
    assert_eq!(claim(rank(RMS, Rank::Smallest)), Verdict::Differs);
    let constant = |from_case| {
        Check::Constant(Constant {
            sweep: 0,
            signal: R,
            metric: RMS,
            from_case,
            to_case: 3,
            tolerance: 0.01,
        })
    };
    assert_eq!(claim(constant(2)), Verdict::Agrees);
    assert_eq!(claim(constant(0)), Verdict::Differs);
    let rtf = |m| {
        Check::RiseThenFall(RiseThenFall {
            sweep: 0,
            signal: R,
            metrics: vec![m],
            from_case: 0,
        })
    };
    assert_eq!(claim(rtf(PEAK)), Verdict::Agrees);
    assert_eq!(claim(rtf(KU)), Verdict::Differs);
    let pc = |cases| {
        Check::PeakCount(PeakCount {
            sweep: 0,
            signal: R,
            band: [4e3, 5e3],
            cases,
        })
    };
    assert_eq!(claim(pc(vec![1, 2])), Verdict::Agrees);
    assert_eq!(claim(pc(vec![1, 2, 3])), Verdict::Differs);
}

#[test]
fn fits_and_scalars() {
    let fit = |degree, min_r2| {
        Check::Fit(Fit {
            sweep: 0,
            signal: R,
            metric: KU,
            quantity: Quantity::Value,
            degree,
            min_r2,
            from_case: 0,
        })
    };
    assert_eq!(claim(fit(2, 0.999)), Verdict::Agrees);
    assert_eq!(claim(fit(1, 0.999)), Verdict::Differs);
    let s = |expected, tolerance| {
        Check::Scalar(Scalar {
            metric: ScalarMetric::ContactRatio,
            bound: Bound::Near {
                expected,
                tolerance,
            },
        })
    };
    assert_eq!(claim(s(1.63, 0.005)), Verdict::Agrees);
    assert_eq!(claim(s(1.5, 0.005)), Verdict::Differs);
}

/// [`Fake`] with a noise band: each case's value under seed k scattered by `amp` (a different
/// pattern per case, so that steps scatter too).
struct Noisy(f64);

impl MetricSource for Noisy {
    fn value(&self, s: usize, c: usize, sig: SignalKind, m: Metric) -> Option<f64> {
        Fake.value(s, c, sig, m)
    }
    fn noise_values(
        &self,
        s: usize,
        c: usize,
        sig: SignalKind,
        m: Metric,
        q: Quantity,
    ) -> Option<Vec<f64>> {
        let v = self.quantity(s, c, sig, m, q)?;
        Some(
            (0..10)
                .map(|k| v + self.0 * (((k * 7 + c * 3) % 5) as f64 - 2.0))
                .collect(),
        )
    }
    fn case_count(&self, s: usize) -> usize {
        Fake.case_count(s)
    }
    fn x(&self, s: usize, c: usize) -> f64 {
        Fake.x(s, c)
    }
    fn sweep_id(&self, _s: usize) -> &str {
        "s"
    }
    fn cracked_teeth(&self, s: usize, c: usize) -> usize {
        Fake.cracked_teeth(s, c)
    }
    fn peak_count(&self, s: usize, c: usize, sig: SignalKind, b: [f64; 2]) -> Option<usize> {
        Fake.peak_count(s, c, sig, b)
    }
    fn scalar(&self, m: ScalarMetric) -> Option<f64> {
        Fake.scalar(m)
    }
}

#[test]
fn a_trend_failing_only_inside_the_noise_band_is_within_noise() {
    // Peak 1, 3, 2, 1.5: two steps against a rise (−1 and −0.5)
    let rise = || mono(vec![PEAK], Direction::Increasing);
    let wide = evaluate(&spec(rise()), &Noisy(1.0));
    assert_eq!(wide.verdict, Verdict::WithinNoise, "{}", wide.observed);
    assert!(wide.observed.contains("noise band"), "{}", wide.observed);
    // a narrow band: the same steps differ
    assert_eq!(
        evaluate(&spec(rise()), &Noisy(0.01)).verdict,
        Verdict::Differs
    );
    // no band at all (the plain fake): differs; a claim that holds stays agreeing
    assert_eq!(claim(rise()), Verdict::Differs);
    assert_eq!(
        evaluate(&spec(mono(vec![KU], Direction::Increasing)), &Noisy(1.0)).verdict,
        Verdict::Agrees
    );
}

/// A 2 × 2 grid: operating points A (cases 0, 1) and B (cases 2, 3), healthy cases 0 and 2.
/// Case 3 is above case 0 but below its own healthy case 2.
struct Grid;

impl MetricSource for Grid {
    fn value(&self, _s: usize, c: usize, _sig: SignalKind, m: Metric) -> Option<f64> {
        (m == KU).then(|| [3.0, 4.0, 10.0, 5.0][c])
    }
    fn case_count(&self, _s: usize) -> usize {
        4
    }
    fn x(&self, _s: usize, c: usize) -> f64 {
        (c % 2) as f64
    }
    fn reference(&self, _s: usize, c: usize) -> usize {
        2 * (c / 2)
    }
    fn sweep_id(&self, _s: usize) -> &str {
        "g"
    }
    fn cracked_teeth(&self, _s: usize, c: usize) -> usize {
        c % 2
    }
    fn peak_count(&self, _s: usize, _c: usize, _sig: SignalKind, _b: [f64; 2]) -> Option<usize> {
        None
    }
    fn scalar(&self, _m: ScalarMetric) -> Option<f64> {
        None
    }
}

#[test]
fn versus_healthy_takes_each_cases_own_healthy_reference() {
    let vs = |cases: Vec<usize>, relation| {
        evaluate(
            &spec(Check::VersusHealthy(versus_healthy::VersusHealthy {
                sweep: 0,
                signal: R,
                metrics: vec![KU],
                cases,
                relation,
            })),
            &Grid,
        )
    };
    // against case 0 (KU 3) case 3 (KU 5) would be above; against its own case 2 (KU 10) it is below
    assert_eq!(vs(vec![1, 3], Relation::Greater).verdict, Verdict::Differs);
    assert_eq!(vs(vec![3], Relation::Less).verdict, Verdict::Agrees);
    let c = vs(vec![1, 3], Relation::Less);
    assert_eq!(c.verdict, Verdict::Differs);
    assert!(c.observed.contains("healthy [3, 10]"), "{}", c.observed);
    // one reference: one healthy value, as outside grids
    assert!(vs(vec![3], Relation::Less).observed.contains("healthy 10,"));
    // the quantity transform divides by the same reference
    let q = |c, q| Grid.quantity(0, c, R, KU, q);
    assert_eq!(q(3, Quantity::PercentChange), Some(-50.0));
    assert_eq!(q(1, Quantity::Normalised), Some(4.0 / 3.0));
    assert_eq!(q(2, Quantity::Normalised), Some(1.0));
}
