title: "Other gear pairs (4 of 4): the paper's pair with profile shift x1 = 0.4, x2 = −0.2"
description: |
  Part of the series of experiment 08 (same crack, CLP 0, 10, 25 % on pinion tooth #1; solid-disc
  masses and inertias; the paper's operating data).

  This one: 25/30 teeth with x1 = 0.4, x2 = −0.2, at the working pressure angle and centre
  distance of zero backlash, the tips shortened to keep the standard clearance.
base: base/paper.yaml
gear_pair:
  pinion: {profile_shift_coefficient: 0.4}
  gear: {profile_shift_coefficient: -0.2}

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}

outputs:
  # K_T of every case is in the stiffness summary (the report's page-size budget leaves no room for its curve)
  - {kind: stiffness_summary, id: stiffness-summary, sweeps: [clp]}
  - {kind: iso_6336_stiffness, id: iso-6336}
  - {kind: indicator_trend, id: residual-trend, sweep: clp, signal: residual, quantity: percent_change, indicators: [rms, ku]}
