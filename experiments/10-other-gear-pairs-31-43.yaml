title: "Other gear pairs (3 of 4): a 31/43 pair at module 2.5 mm, face width 25 mm"
description: |
  One of four experiments on other gear pairs (08–11): the same crack on pinion tooth #1
  (CLP 0, 10, 25 %) in the paper's pair, a 20/60 pair, a 31/43 pair at module 2.5 mm and 25 mm
  face width, and the paper's pair with profile shift x1 = 0.4, x2 = −0.2. Side by side they show
  how the crack signature (the drop of K_T, the residual indicators) changes with the pair. Each
  has the ISO 6336-1 method B cross-check of its healthy stiffness. Masses and inertias are
  those of solid steel discs at the pitch radius (ρ = 7850 kg/m³: m = ρ π r_p² L, I = m r_p²/2),
  the rule behind the paper's Table 4; the operating data are the paper's (T1 = 50 N m, 40 Hz).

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
  - {kind: tooth_drawing, id: tooth, clp_percent: [0, 10, 25]}
  - {kind: mesh_stiffness, id: tvms, sweep: clp, cases: [0, 1, 2]}
  - {kind: stiffness_summary, id: stiffness-summary, sweeps: [clp]}
  - {kind: iso_6336_stiffness, id: iso-6336}
  - {kind: dynamics_summary, id: mesh-force, sweeps: [clp]}
  - {kind: indicator_trend, id: residual-trend, sweep: clp, signal: residual, quantity: percent_change}
