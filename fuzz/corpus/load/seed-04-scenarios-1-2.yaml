title: "Several cracks of the same length: scenarios 1 and 2 (paper §5, Figs. 27–28, 41–44)"
description: |
  Scenario 1 puts a 30 % crack on 1 to 7 non-consecutive pinion teeth (#1, #3, #5, …; the spec's
  reading of "nonconsecutive"); scenario 2 on 1 to 7 consecutive teeth (#1, #2, #3, …). Case 0 of
  each is the healthy pinion, the reference of the residual and of every percentage change.
base: base/paper.yaml

sweeps:
  - id: s1
    scenario: {number: 1, clp_percent: 30, max_cracked_teeth: 7}
  - id: s2
    scenario: {number: 2, clp_percent: 30, max_cracked_teeth: 7}

outputs:
  - {kind: indicator_trend, id: fig27-scenario1-trend, paper_figure: "27", sweep: s1, signal: residual, quantity: percent_change}
  - {kind: indicator_trend, id: fig28-scenario2-trend, paper_figure: "28", sweep: s2, signal: residual, quantity: percent_change}
  - {kind: spectrum, id: fig41-scenario1-two-teeth, paper_figure: "41", sweep: s1, case: 2, signal: residual}
  - {kind: spectrum, id: fig42-scenario2-two-teeth, paper_figure: "42", sweep: s2, case: 2, signal: residual, count_peaks_khz: [4, 5]}
  - {kind: spectrum, id: fig44-scenario2-seven-teeth, paper_figure: "44", sweep: s2, case: 7, signal: residual, count_peaks_khz: [4, 5]}
  - {kind: spectral_peak_trend, id: fig43-spectral-peak, paper_figure: "43", sweeps: [s1, s2], signal: residual, quantity: percent_change, fit_degree: 1}
  - {kind: dynamics_summary, id: mesh-force, sweeps: [s1, s2]}

claims:
  - kind: monotonic
    id: rms-rises-s1
    statement: "Scenario 1: the RMS keeps rising with the number of cracks (Fig. 27)"
    paper_figure: "27"
    sweep: s1
    metrics: [rms]
    direction: increasing
  - kind: monotonic
    id: rms-rises-s2
    statement: "Scenario 2: the RMS keeps rising with the number of cracks (Fig. 28)"
    paper_figure: "28"
    sweep: s2
    metrics: [rms]
    direction: increasing
  - kind: monotonic
    id: fall-after-first-s1
    statement: "Scenario 1: KU, SF, Talaf and Thikat fall after the first crack (Fig. 27)"
    paper_figure: "27"
    sweep: s1
    metrics: [ku, sf, talaf, thikat]
    direction: decreasing
    from_case: 1
  - kind: monotonic
    id: fall-after-first-s2
    statement: "Scenario 2: KU, SF, Talaf and Thikat fall after the first crack (Fig. 28)"
    paper_figure: "28"
    sweep: s2
    metrics: [ku, sf, talaf, thikat]
    direction: decreasing
    from_case: 1
  - kind: versus_healthy
    id: cf-if-below-healthy-s1
    statement: "Scenario 1: CF and IF drop below their healthy values with many cracks (Fig. 27)"
    paper_figure: "27"
    sweep: s1
    metrics: [cf, if]
    cases: [7]
    relation: less
  - kind: constant
    id: peak-constant-s2
    statement: "Scenario 2: the Peak is constant after three cracks (Fig. 28)"
    paper_figure: "28"
    sweep: s2
    metric: peak
    from_case: 3
    tolerance_percent: 10
  - kind: fit
    id: fig43-linear-s1
    statement: "Scenario 1: the residual spectral peak rises about linearly with the number of cracks (Fig. 43)"
    paper_figure: "43"
    sweep: s1
    metric: spectral_peak
    degree: 1
    min_r2: 0.9
  - kind: fit
    id: fig43-linear-s2
    statement: "Scenario 2: the residual spectral peak rises about linearly with the number of cracks (Fig. 43)"
    paper_figure: "43"
    sweep: s2
    metric: spectral_peak
    degree: 1
    min_r2: 0.9
  - kind: slope
    id: fig43-consecutive-faster
    statement: "The spectral peak rises faster for consecutive cracks (Fig. 43)"
    paper_figure: "43"
    steeper: s2
    than: s1
    metric: spectral_peak
  - kind: peak_count
    id: fig42-44-peaks-equal-cracks
    statement: "In scenario 2 the number of residual-spectrum peaks in 4–5 kHz equals the number of consecutive cracks (Figs. 42, 44)"
    paper_figure: "44"
    sweep: s2
    band_khz: [4, 5]
    cases: [1, 2, 3, 4, 5, 6, 7]
