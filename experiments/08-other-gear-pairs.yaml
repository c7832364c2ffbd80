title: "Other gear pairs: the paper's pair, 20/60, 31/43 and a shifted pair, with the ISO 6336-1 cross-check"
description: |
  The same crack on pinion tooth #1 (CLP 0, 10, 25 %) in four pairs, one sweep each, so that the
  crack signature (the drop of K_T, the residual indicators) can be compared across pairs: the
  paper's 25/30 pair, a 20/60 pair, a 31/43 pair at module 2.5 mm and 25 mm face width, and the
  paper's pair with profile shift x1 = 0.4, x2 = −0.2 (working pressure angle and centre
  distance of zero backlash, tips shortened to keep the standard clearance). Masses and inertias
  are those of solid steel discs at the pitch radius (ρ = 7850 kg/m³: m = ρ π r_p² L,
  I = m r_p²/2), the rule behind the paper's Table 4; the operating data are the paper's
  (T1 = 50 N m, 40 Hz). Each pair has the ISO 6336-1 method B cross-check of its healthy
  stiffness (for the paper's pair c'_th = 16.12 N/(mm·µm)).
base: base/paper.yaml

sweeps:
  - id: paper
    label: "25/30 (paper)"
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}
  - id: z20-60
    label: "20/60"
    gear_pair:
      pinion: {teeth: 20, mass_kg: 0.19729, inertia_kg_m2: 3.9458e-5}
      gear: {teeth: 60, mass_kg: 1.7756, inertia_kg_m2: 3.1961e-3}
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}
  - id: z31-43
    label: "31/43, m 2.5 mm, L 25 mm"
    gear_pair:
      module_mm: 2.5
      face_width_mm: 25.0
      pinion: {teeth: 31, mass_kg: 0.92577, inertia_kg_m2: 6.9505e-4}
      gear: {teeth: 43, mass_kg: 1.7812, inertia_kg_m2: 2.573e-3}
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}
  - id: shifted
    label: "25/30, x1 = 0.4, x2 = −0.2"
    gear_pair:
      pinion: {profile_shift_coefficient: 0.4}
      gear: {profile_shift_coefficient: -0.2}
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}

outputs:
  - {kind: stiffness_summary, id: stiffness-summary, sweeps: [paper, z20-60, z31-43, shifted]}
  - {kind: iso_6336_stiffness, id: iso-6336}
  - {kind: iso_6336_stiffness, id: iso-6336-20-60, sweep: z20-60}
  - {kind: iso_6336_stiffness, id: iso-6336-31-43, sweep: z31-43}
  - {kind: iso_6336_stiffness, id: iso-6336-shifted, sweep: shifted}
  - {kind: mesh_stiffness, id: tvms, sweep: paper, cases: [0, 2], range: [0, 40]}
  - {kind: mesh_stiffness, id: tvms-20-60, sweep: z20-60, cases: [0, 2], range: [0, 40]}
  - {kind: mesh_stiffness, id: tvms-31-43, sweep: z31-43, cases: [0, 2], range: [0, 40]}
  - {kind: mesh_stiffness, id: tvms-shifted, sweep: shifted, cases: [0, 2], range: [0, 40]}
  - {kind: indicator_trend, id: residual-trend, sweep: paper, signal: residual, quantity: percent_change, indicators: [rms, ku]}
  - {kind: indicator_trend, id: residual-trend-20-60, sweep: z20-60, signal: residual, quantity: percent_change, indicators: [rms, ku]}
  - {kind: indicator_trend, id: residual-trend-31-43, sweep: z31-43, signal: residual, quantity: percent_change, indicators: [rms, ku]}
  - {kind: indicator_trend, id: residual-trend-shifted, sweep: shifted, signal: residual, quantity: percent_change, indicators: [rms, ku]}
