title: "Several cracks of different lengths: scenarios 3 and 4 (paper §5, Tables 6–7, Figs. 29–32, 45–47)"
description: |
  Scenario 3 (Table 6) and scenario 4 (Table 7): in case c the k-th cracked tooth has CLP
  3·(c − k + 1) %, on teeth #1, #3, #5, … (non-consecutive) or #1, #2, #3, … (consecutive).
  Case 0 is the healthy pinion.
base: base/paper.yaml

sweeps:
  - id: s3
    scenario: {number: 3}
  - id: s4
    scenario: {number: 4}

outputs:
  - {kind: crack_cases, id: table6, paper_table: "6", sweep: s3}
  - {kind: crack_cases, id: table7, paper_table: "7", sweep: s4}
  - {kind: time_signal, id: fig29-scenario3-case7, paper_figure: "29", sweep: s3, case: 7, signal: residual}
  - {kind: time_signal, id: fig30-scenario4-case7, paper_figure: "30", sweep: s4, case: 7, signal: residual}
  - {kind: indicator_trend, id: fig31-scenario3-trend, paper_figure: "31", sweep: s3, signal: residual, quantity: percent_change}
  - {kind: indicator_trend, id: fig32-scenario4-trend, paper_figure: "32", sweep: s4, signal: residual, quantity: percent_change}
  - {kind: spectrum, id: fig45-scenario3-case7, paper_figure: "45", sweep: s3, case: 7, signal: residual}
  - {kind: spectrum, id: fig46-scenario4-case7, paper_figure: "46", sweep: s4, case: 7, signal: residual}
  - {kind: spectral_peak_trend, id: fig47-spectral-peak, paper_figure: "47", sweeps: [s3, s4], signal: residual, quantity: percent_change, fit_degree: 3}
  - {kind: dynamics_summary, id: mesh-force, sweeps: [s3, s4]}

claims:
  - kind: rise_then_fall
    id: rise-then-fall-s3
    statement: "Scenario 3: KU, CF and IF rise first and then fall as the number of cracks grows (Fig. 31)"
    paper_figure: "31"
    sweep: s3
    metrics: [ku, cf, if]
  - kind: rise_then_fall
    id: rise-then-fall-s4
    statement: "Scenario 4: KU, CF, IF and Thikat rise first and then fall (Fig. 32)"
    paper_figure: "32"
    sweep: s4
    metrics: [ku, cf, if, thikat]
  - kind: monotonic
    id: rms-peak-rise-s3
    statement: "Scenario 3: RMS and Peak keep rising (Fig. 31)"
    paper_figure: "31"
    sweep: s3
    metrics: [rms, peak]
    direction: increasing
  - kind: monotonic
    id: rms-peak-rise-s4
    statement: "Scenario 4: RMS and Peak keep rising (Fig. 32)"
    paper_figure: "32"
    sweep: s4
    metrics: [rms, peak]
    direction: increasing
  - kind: monotonic
    id: thikat-falls-s3
    statement: "Scenario 3: \"in Cases (8) and above, the value of Thikat starts decreasing\" — Thikat decreases over cases 8–10 (Fig. 31)"
    paper_figure: "31"
    sweep: s3
    metrics: [thikat]
    direction: decreasing
    from_case: 8
  - kind: ranking
    id: peak-thikat-lead-s3
    statement: "Scenario 3: Peak and Thikat are the most sensitive indicators (Fig. 31): Peak has the largest % change"
    paper_figure: "31"
    sweep: s3
    candidates: [rms, ku, sf, talaf, peak, cf, if, thikat]
    expected: peak
    rank: largest
    aggregate: max_abs
  - kind: compare
    id: s4-more-sensitive
    statement: "Sensitivity is higher in scenario 4 than in scenario 3 (Figs. 31–32): RMS of the residual"
    paper_figure: "32"
    left: s4
    right: s3
    relation: greater
    metric: rms
    cases: [2, 4, 6, 8, 10]
  - kind: compare
    id: fig45-46-s3-higher
    statement: "The scenario 3 spectra have higher peaks than scenario 4 (Figs. 45–46, case 7)"
    paper_figure: "45"
    left: s3
    right: s4
    relation: greater
    metric: spectral_peak
    cases: [7]
  - kind: fit
    id: fig47-cubic-s3
    statement: "Scenario 3: the spectral-peak % change follows a cubic trend against the case (Fig. 47)"
    paper_figure: "47"
    sweep: s3
    metric: spectral_peak
    degree: 3
    min_r2: 0.95
  - kind: fit
    id: fig47-cubic-s4
    statement: "Scenario 4: the spectral-peak % change follows a cubic trend against the case (Fig. 47)"
    paper_figure: "47"
    sweep: s4
    metric: spectral_peak
    degree: 3
    min_r2: 0.95
