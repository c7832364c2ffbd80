title: "Other gear pairs (2 of 4): a 20/60 pair"
description: |
  Part of the series of experiment 08 (same crack, CLP 0, 10, 25 % on pinion tooth #1; solid-disc
  masses and inertias; the paper's operating data).

  This one: 20/60 teeth at module 2 mm; the gear's foundation ratio h_fi = r_f/r_int lies outside
  the fit range of the Sainsot coefficients (flagged).
base: base/paper.yaml
gear_pair:
  pinion: {teeth: 20, mass_kg: 0.19729, inertia_kg_m2: 3.9458e-5}
  gear: {teeth: 60, mass_kg: 1.7756, inertia_kg_m2: 3.1961e-3}

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}

outputs:
  - {kind: mesh_stiffness, id: tvms, sweep: clp, cases: [0, 2], range: [0, 40]}
  - {kind: stiffness_summary, id: stiffness-summary, sweeps: [clp]}
  - {kind: iso_6336_stiffness, id: iso-6336}
  - {kind: indicator_trend, id: residual-trend, sweep: clp, signal: residual, quantity: percent_change, indicators: [rms, ku]}
