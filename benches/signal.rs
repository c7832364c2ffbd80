//! Signal-stage benchmarks: Table 5 indicators and spectra of a 20 000-sample record, and the
//! whole study's ~50 cases with one shared FFT plan (spec §4.8, §5.1, §5.2).

use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use gearcrack::signal::indicators::{Indicator, indicators, reference_indicators};
use gearcrack::signal::noise::{
    HealthySignal, NoiseSource, noisy_case, noisy_case_into, remove_mean,
};
use gearcrack::signal::spectrum::{FftBuffers, MinProminence, Spectrum, SpectrumAnalyzer};

const N: usize = 20_000;
const FS: f64 = 400e3;
const CASES: u32 = 50;

/// A gear-like clean signal (m): mesh harmonics of 1 kHz, a 40 Hz modulation and, for a faulty
/// case, one impulse response per revolution whose size grows with `severity`.
fn clean(severity: f64) -> Vec<f64> {
    let x: Vec<f64> = (0..N)
        .map(|i| {
            let t = i as f64 / FS;
            let mesh: f64 = (1..=13)
                .map(|h| {
                    0.5e-6 / h as f64 * (2.0 * PI * 1000.0 * h as f64 * t + 0.1 * h as f64).sin()
                })
                .sum();
            let shaft = 1.0 + 0.05 * (2.0 * PI * 40.0 * t).sin();
            let tr = (i % 10_000) as f64 / FS;
            let impulse = severity * 1e-6 * (-tr * 3000.0).exp() * (2.0 * PI * 11_700.0 * tr).sin();
            3.24e-6 + mesh * shaft + impulse
        })
        .collect();
    remove_mean(&x)
}

fn bench(c: &mut Criterion) {
    let healthy = clean(0.0);
    let faulty = clean(1.0);
    let mut src = NoiseSource::new(1, 0);
    let noisy: Vec<f64> = faulty
        .iter()
        .map(|v| v + 1e-8 * src.standard_normal())
        .collect();
    let rms_h = reference_indicators(&healthy).unwrap().rms;
    let analyzer = SpectrumAnalyzer::new(N, FS).unwrap();

    c.bench_function("indicators_20k", |b| {
        b.iter(|| indicators(black_box(&noisy), rms_h).unwrap())
    });
    c.bench_function("spectrum_20k_planned_once", |b| {
        b.iter(|| analyzer.amplitude(black_box(&noisy)).unwrap())
    });
    c.bench_function("spectrum_20k_with_planning", |b| {
        b.iter(|| {
            SpectrumAnalyzer::new(N, FS)
                .unwrap()
                .amplitude(black_box(&noisy))
                .unwrap()
        })
    });
    c.bench_function("noisy_case_20k", |b| {
        b.iter(|| noisy_case(black_box(&faulty), &healthy, 20.0, 2018, 7).unwrap())
    });
    let s = analyzer.amplitude(&noisy).unwrap();
    c.bench_function("peaks_4_5khz_and_top10_and_band_peak", |b| {
        b.iter(|| {
            let n = s
                .harmonic_peaks(40.0, 4000.0, 5000.0, MinProminence::RelativeToBandMax(0.1))
                .len();
            let top = s.peaks(9500.0, 13_000.0, MinProminence::Absolute(0.0));
            let p = s.band_peak(0.0, 20_000.0);
            (n, top, p)
        })
    });

    // The study: ~50 cases, each noise (n₁, n₂), indicators of the original and the residual,
    // both spectra, the spectrum peak, the 4–5 kHz peak count and a top-10 zoom.
    let signals: Vec<Vec<f64>> = (0..CASES).map(|c| clean(c as f64 / CASES as f64)).collect();
    c.bench_function("study_50_cases", |b| {
        b.iter(|| {
            let base = noisy_case(&healthy, &healthy, 20.0, 2018, 0).unwrap();
            let ref_orig = reference_indicators(&base.original).unwrap();
            let ref_res = reference_indicators(&base.residual).unwrap();
            let mut acc = 0.0;
            for (case, x) in signals.iter().enumerate() {
                let nc = noisy_case(x, &healthy, 20.0, 2018, case as u32).unwrap();
                let io = indicators(&nc.original, ref_orig.rms).unwrap();
                let ir = indicators(&nc.residual, ref_res.rms).unwrap();
                let so = analyzer.amplitude(&nc.original).unwrap();
                let sr = analyzer.amplitude(&nc.residual).unwrap();
                let peak = sr.band_peak(0.0, 20_000.0).unwrap();
                let count = sr
                    .harmonic_peaks(40.0, 4000.0, 5000.0, MinProminence::RelativeToBandMax(0.1))
                    .len();
                let top = sr.peaks(9500.0, 13_000.0, MinProminence::Absolute(0.0));
                acc += 100.0 * (Indicator::Thikat.get(&ir) - ref_res.thikat) / ref_res.thikat
                    + Indicator::Ku.get(&io)
                    + so.amplitude[50]
                    + peak.amplitude
                    + count as f64
                    + top.len() as f64;
            }
            black_box(acc)
        })
    });
    // The same work with what is shared computed once (σ and RMS of the healthy signals) and
    // every buffer reused from case to case, as the study's streaming analysis does.
    c.bench_function("study_50_cases_reused_buffers", |b| {
        let (mut original, mut residual) = (Vec::new(), Vec::new());
        let (mut fft, mut so) = (FftBuffers::default(), Vec::new());
        let mut sr = Spectrum {
            n: N,
            fs: FS,
            amplitude: Vec::new(),
        };
        b.iter(|| {
            let h = HealthySignal::new(&healthy, 20.0).unwrap();
            noisy_case_into(&healthy, &h, 20.0, 2018, 0, &mut original, &mut residual).unwrap();
            let ref_orig = reference_indicators(&original).unwrap();
            let ref_res = reference_indicators(&residual).unwrap();
            let mut acc = 0.0;
            for (case, x) in signals.iter().enumerate() {
                noisy_case_into(x, &h, 20.0, 2018, case as u32, &mut original, &mut residual)
                    .unwrap();
                let io = indicators(&original, ref_orig.rms).unwrap();
                let ir = indicators(&residual, ref_res.rms).unwrap();
                analyzer
                    .amplitude_into(&original, &mut fft, &mut so)
                    .unwrap();
                analyzer
                    .amplitude_into(&residual, &mut fft, &mut sr.amplitude)
                    .unwrap();
                let peak = sr.band_peak(0.0, 20_000.0).unwrap();
                let count = sr
                    .harmonic_peaks(40.0, 4000.0, 5000.0, MinProminence::RelativeToBandMax(0.1))
                    .len();
                let top = sr.peaks(9500.0, 13_000.0, MinProminence::Absolute(0.0));
                acc += 100.0 * (Indicator::Thikat.get(&ir) - ref_res.thikat) / ref_res.thikat
                    + Indicator::Ku.get(&io)
                    + so[50]
                    + peak.amplitude
                    + count as f64
                    + top.len() as f64;
            }
            black_box(acc)
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4));
    targets = bench
}
criterion_main!(benches);
