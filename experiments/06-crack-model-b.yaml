title: "Sensitivity to the crack model: the oblique limiting line (model B)"
description: |
  The paper does not say how its finite-element crack reduces the tooth section, and the
  potential-energy literature has two limiting lines: the line through the crack tip parallel to
  the centre line (model A, the default of every other experiment) and the line from the crack
  tip to the tooth tip (model B, Ma et al. 2014). This experiment repeats the single-crack study
  with model B so that the reader can see which conclusions depend on that choice; the figures
  draw model B (dashed, or the second colour) over model A, run with the same CLPs.
base: base/paper.yaml
model:
  crack_model: oblique

sweeps:
  # model B stays sweep 0: the noise streams are keyed by sweep index
  - id: clp
    label: "Model B (oblique line)"
    single_crack: {tooth: 1, clp_percent: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
  - id: model-a
    label: "Model A (parallel line)"
    model: {crack_model: parallel}
    single_crack: {tooth: 1, clp_percent: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}

outputs:
  - {kind: stiffness_ratio, id: stiffness-ratio-model-b, paper_figure: "11", clp_percent: [0, 15, 30, 45], positions: 9, fit_degree: 6}
  - {kind: stiffness_summary, id: stiffness-summary-model-b, sweeps: [model-a, clp]}
  - {kind: time_signal, id: residual-clp45-model-b, paper_figure: "22f", sweep: clp, case: 9, signal: residual}
  - {kind: indicator_trend, id: residual-trend-model-b, paper_figure: "24", sweeps: [model-a, clp], signal: residual, quantity: percent_change}
  - {kind: spectral_peak_trend, id: spectral-peak-model-b, paper_figure: "40", sweeps: [model-a, clp], signal: residual, quantity: percent_change}

claims:
  - kind: values
    id: fig22f-model-b
    statement: "Model B: residual signal, CLP 45 % (Fig. 22f)"
    paper_figure: "22f"
    sweep: clp
    case: 9
    signal: residual
    tolerance_percent: 25
    expected: {peak_m: 2.49e-6, rms_m: 2.82e-7, ku: 34.14, cf: 8.85, sf: 2.14, if: 18.93, talaf: 3.62, thikat: 31.24}
  - kind: monotonic
    id: residual-rise-model-b
    statement: "Model B: on the residual signal all indicators rise with CLP (Fig. 24)"
    paper_figure: "24"
    sweep: clp
    signal: residual
    metrics: [rms, ku, sf, talaf, peak, cf, if, thikat]
    direction: increasing
