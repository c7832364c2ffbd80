title: "Other gear pairs (1 of 4): the paper's 25/30 pair as the reference, with the ISO 6336-1 cross-check"
description: |
  One of four experiments on other gear pairs (08–11): the same crack on pinion tooth #1
  (CLP 0, 10, 25 %) in the paper's pair, a 20/60 pair, a 31/43 pair at module 2.5 mm and 25 mm
  face width, and the paper's pair with profile shift x1 = 0.4, x2 = −0.2. Side by side they show
  how the crack signature (the drop of K_T, the residual indicators) changes with the pair. Each
  has the ISO 6336-1 method B cross-check of its healthy stiffness. Masses and inertias are
  those of solid steel discs at the pitch radius (ρ = 7850 kg/m³: m = ρ π r_p² L, I = m r_p²/2),
  the rule behind the paper's Table 4; the operating data are the paper's (T1 = 50 N m, 40 Hz).

  This one is the paper's pair itself (ISO 6336-1: c'_th = 16.12 N/(mm·µm) for z 25/30, x = 0).
base: base/paper.yaml

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 10, 25]}

outputs:
  # The paper's pair's TVMS and residual indicators are experiments 02 and 03 (same cracks).
  - {kind: iso_6336_stiffness, id: iso-6336}
  - {kind: stiffness_summary, id: stiffness-summary, sweeps: [clp]}
