title: "One growing crack: time response, indicators and spectra (paper §5, Figs. 22–26, 33–40)"
description: |
  A single crack on pinion tooth #1 grows from CLP 0 to 45 % (paper Table 2). For each case the
  six-DOF model with tooth friction is integrated by RK4 at 400 kHz over three pinion
  revolutions; the last two (20 000 samples) are analysed. The analysed signal is the pinion
  displacement along the line of action with its mean removed, plus white Gaussian noise at
  20 dB SNR. The residual is the faulty signal minus the healthy one, each with its own noise.

  Indicators are those of the paper's Table 5 (CF = Peak/RMS, the convention the paper's numbers
  satisfy; CF_std = max|x|/RMS is reported too). Spectra are single-sided amplitudes 2|X|/N of
  the 2-revolution record (20 Hz resolution), in µm.
base: base/paper.yaml

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}

outputs:
  - {kind: time_signal, id: fig22a-original-healthy, paper_figure: "22a", sweep: clp, case: 0, signal: original}
  - {kind: time_signal, id: fig22b-residual-healthy, paper_figure: "22b", sweep: clp, case: 0, signal: residual}
  - {kind: time_signal, id: fig22c-original-clp25, paper_figure: "22c", sweep: clp, case: 5, signal: original}
  - {kind: time_signal, id: fig22d-residual-clp25, paper_figure: "22d", sweep: clp, case: 5, signal: residual}
  - {kind: time_signal, id: fig22e-original-clp45, paper_figure: "22e", sweep: clp, case: 9, signal: original}
  - {kind: time_signal, id: fig22f-residual-clp45, paper_figure: "22f", sweep: clp, case: 9, signal: residual}
  - {kind: natural_frequencies, id: natural-frequencies}
  - {kind: dynamics_summary, id: mesh-force, sweeps: [clp]}
  - {kind: indicator_trend, id: fig23-original-trend, paper_figure: "23", sweep: clp, signal: original, quantity: percent_change}
  - {kind: indicator_trend, id: fig24-residual-trend, paper_figure: "24", sweep: clp, signal: residual, quantity: percent_change}
  - {kind: indicator_trend, id: fig25-residual-ku, paper_figure: "25", sweep: clp, signal: residual, quantity: normalised, indicators: [ku]}
  - {kind: indicator_trend, id: fig26-residual-cf, paper_figure: "26", sweep: clp, signal: residual, quantity: normalised, indicators: [cf, cf_std]}
  - {kind: spectrum, id: fig33-original-healthy, paper_figure: "33", sweep: clp, case: 0, signal: original}
  - {kind: spectrum, id: fig34-residual-healthy, paper_figure: "34", sweep: clp, case: 0, signal: residual}
  - {kind: spectrum, id: fig35-original-clp25, paper_figure: "35", sweep: clp, case: 5, signal: original}
  - {kind: spectrum, id: fig36-residual-clp25, paper_figure: "36", sweep: clp, case: 5, signal: residual}
  - {kind: spectrum, id: fig37-original-clp45, paper_figure: "37", sweep: clp, case: 9, signal: original}
  - {kind: spectrum, id: fig38-residual-clp45, paper_figure: "38", sweep: clp, case: 9, signal: residual}
  - {kind: spectrum, id: fig39-residual-clp45-zoom, paper_figure: "39", sweep: clp, case: 9, signal: residual, band_khz: [9.5, 13], label_peaks: 4, paper_peaks: [[10.80, 0.035], [11.48, 0.041], [11.96, 0.048], [12.12, 0.043]]}
  - {kind: spectral_peak_trend, id: fig40-spectral-peak, paper_figure: "40", sweeps: [clp], signal: residual, quantity: percent_change}

claims:
  # The numbers printed under the panels of Fig. 22 (tolerance 25 %: the paper's FE stiffness and
  # unknown details differ from our potential-energy model; see the docs/model.md §4.9).
  - kind: values
    id: fig22a
    statement: "Original signal, healthy (Fig. 22a)"
    paper_figure: "22a"
    sweep: clp
    case: 0
    signal: original
    tolerance_percent: 25
    expected: {peak_m: 1.73e-6, rms_m: 6.68e-7, ku: 4.07, cf: 2.59, sf: 1.32, if: 3.42, talaf: 1.62, thikat: 3.67}
  - kind: values
    id: fig22b
    statement: "Residual signal, healthy (Fig. 22b)"
    paper_figure: "22b"
    sweep: clp
    case: 0
    signal: residual
    tolerance_percent: 25
    expected: {peak_m: 3.63e-7, rms_m: 9.26e-8, ku: 2.98, cf: 3.92, sf: 1.25, if: 4.92, talaf: 1.38, thikat: 4.30}
  - kind: values
    id: fig22c
    statement: "Original signal, CLP 25 % (Fig. 22c)"
    paper_figure: "22c"
    sweep: clp
    case: 5
    signal: original
    tolerance_percent: 25
    expected: {peak_m: 2.13e-6, rms_m: 6.78e-7, ku: 4.07, cf: 3.14, sf: 1.32, if: 4.13, talaf: 1.63, thikat: 4.42}
  - kind: values
    id: fig22d
    statement: "Residual signal, CLP 25 % (Fig. 22d)"
    paper_figure: "22d"
    sweep: clp
    case: 5
    signal: residual
    tolerance_percent: 25
    expected: {peak_m: 9.90e-7, rms_m: 1.36e-7, ku: 10.59, cf: 7.25, sf: 1.46, if: 10.62, talaf: 2.49, thikat: 17.11}
  - kind: values
    id: fig22e
    statement: "Original signal, CLP 45 % (Fig. 22e)"
    paper_figure: "22e"
    sweep: clp
    case: 9
    signal: original
    tolerance_percent: 25
    expected: {peak_m: 2.57e-6, rms_m: 7.21e-7, ku: 5.34, cf: 3.56, sf: 1.34, if: 4.78, talaf: 1.86, thikat: 5.97}
  - kind: values
    id: fig22f
    statement: "Residual signal, CLP 45 % (Fig. 22f)"
    paper_figure: "22f"
    sweep: clp
    case: 9
    signal: residual
    tolerance_percent: 25
    expected: {peak_m: 2.49e-6, rms_m: 2.82e-7, ku: 34.14, cf: 8.85, sf: 2.14, if: 18.93, talaf: 3.62, thikat: 31.24}

  - kind: monotonic
    id: fig23-original-rise
    statement: "Time-domain indicators of the original signal rise with CLP (Fig. 23)"
    paper_figure: "23"
    sweep: clp
    signal: original
    metrics: [rms, ku, sf, talaf, peak, cf, if, thikat]
    direction: increasing
  - kind: ranking
    id: fig23-sf-least-sensitive
    statement: "On the original signal SF is the least sensitive indicator (Fig. 23)"
    paper_figure: "23"
    sweep: clp
    signal: original
    candidates: [rms, ku, sf, talaf, peak, cf, if, thikat]
    expected: sf
    rank: smallest
    aggregate: max_abs
  - kind: monotonic
    id: fig24-residual-rise
    statement: "On the residual signal all indicators rise with CLP (Fig. 24)"
    paper_figure: "24"
    sweep: clp
    signal: residual
    metrics: [rms, ku, sf, talaf, peak, cf, if, thikat]
    direction: increasing
  - kind: ranking
    id: fig24-thikat-leads-small
    statement: "On the residual, Thikat has the largest % change for small cracks, CLP 5–25 % (Fig. 24)"
    paper_figure: "24"
    sweep: clp
    signal: residual
    candidates: [rms, ku, sf, talaf, peak, cf, if, thikat]
    expected: thikat
    rank: largest
    from_case: 1
    to_case: 5
  - kind: ranking
    id: fig24-ku-leads-large
    statement: "On the residual, KU has the largest % change above CLP 25 % (Fig. 24)"
    paper_figure: "24"
    sweep: clp
    signal: residual
    candidates: [rms, ku, sf, talaf, peak, cf, if, thikat]
    expected: ku
    rank: largest
    from_case: 6
    to_case: 9
  - kind: values
    id: fig25-26-ratios
    statement: "Normalised residual indicators at CLP 45 % (Figs. 25–26, from the Fig. 22 values)"
    paper_figure: "25"
    sweep: clp
    case: 9
    signal: residual
    quantity: normalised
    tolerance_percent: 25
    expected: {ku: 11.46, cf: 2.26}
  - kind: values
    id: fig39-peak
    statement: "Largest residual spectral peak at CLP 45 %: 0.048 µm at 11.96 kHz (Fig. 39)"
    paper_figure: "39"
    sweep: clp
    case: 9
    signal: residual
    tolerance_percent: 25
    expected: {spectral_peak_m: 4.8e-8}
  - kind: values
    id: fig40-peak-change
    statement: "Residual spectral peak at CLP 45 % ≈ +1000 % of healthy (Fig. 40)"
    paper_figure: "40"
    sweep: clp
    case: 9
    signal: residual
    quantity: percent_change
    tolerance_percent: 30
    expected: {spectral_peak: 1000}
  - kind: monotonic
    id: fig40-peak-rises
    statement: "The residual spectral peak rises with CLP (Fig. 40)"
    paper_figure: "40"
    sweep: clp
    signal: residual
    metrics: [spectral_peak]
    direction: increasing
