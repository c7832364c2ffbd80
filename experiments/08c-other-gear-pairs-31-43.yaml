title: "Other gear pairs (3 of 4): a 31/43 pair at module 2.5 mm, face width 25 mm"
description: |
  Part of the series of experiment 08 (same crack, CLP 0, 10, 25 % on pinion tooth #1; solid-disc
  masses and inertias; the paper's operating data).

  This one: 31/43 teeth, module 2.5 mm, face width 25 mm, the paper's 0.4 mm fillet radius and
  backup ratio; the gear's fillet (Z = 43) meets the involute directly, above the radial-flank limit.
base: base/paper.yaml
gear_pair:
  module_mm: 2.5
  face_width_mm: 25.0
  pinion: {teeth: 31, mass_kg: 0.92577, inertia_kg_m2: 6.9505e-4}
  gear: {teeth: 43, mass_kg: 1.7812, inertia_kg_m2: 2.573e-3}

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}

outputs:
  - {kind: mesh_stiffness, id: tvms, sweep: clp, cases: [0, 2], range: [0, 40]}
  - {kind: stiffness_summary, id: stiffness-summary, sweeps: [clp]}
  - {kind: iso_6336_stiffness, id: iso-6336}
  - {kind: indicator_trend, id: residual-trend, sweep: clp, signal: residual, quantity: percent_change, indicators: [rms, ku]}
