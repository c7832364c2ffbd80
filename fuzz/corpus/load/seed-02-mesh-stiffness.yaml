title: "Mesh stiffness of cracked pinions: single and multiple cracks (paper §3, Figs. 11–19, Tables 2, 6, 7)"
description: |
  The paper took single-tooth stiffness from a SolidWorks finite-element study. Here it comes from
  the potential-energy method over the real tooth profile (bending, shear, axial compression,
  fillet foundation after Sainsot et al. 2004, Hertz contact), with the paper's crack path: from
  the top of the root fillet at 20° to the normal of the centre line, CL = CLP × 3.8 mm.

  Each pinion tooth carries its own crack; the mesh stiffness sums the pairs in contact at every
  pinion angle (paper eqs. (3)–(4)). Each distinct crack state is tabulated once.
base: base/paper.yaml

sweeps:
  - id: table2
    single_crack: {tooth: 1, clp_percent: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
  - id: fig14
    label: "Healthy pinion and crack case 2 of ref. [9] (0.66 mm, 20°)"
    x_label: "Crack length (mm)"
    cases:
      - {label: healthy, x: 0}
      - {label: "crack 0.66 mm (CLP 17.4 %)", x: 0.66, cracks: [{tooth: 1, crack_length_mm: 0.66}]}
  - id: fig16
    label: "Scenario 1: two non-consecutive cracked teeth, CLP 30 %"
    cases:
      - {label: healthy}
      - {label: "teeth #1, #3 at 30 %", cracks: [{tooth: 1, clp_percent: 30}, {tooth: 3, clp_percent: 30}]}
  - id: fig17
    label: "Scenario 2: two consecutive cracked teeth, CLP 30 %"
    cases:
      - {label: healthy}
      - {label: "teeth #1, #2 at 30 %", cracks: [{tooth: 1, clp_percent: 30}, {tooth: 2, clp_percent: 30}]}
  - id: fig18
    label: "Four non-consecutive cracked teeth, CLP 20, 15, 10, 5 % (Fig. 18 caption)"
    cases:
      - {label: healthy}
      - label: "teeth #1, #3, #5, #7"
        cracks:
          - {tooth: 1, clp_percent: 20}
          - {tooth: 3, clp_percent: 15}
          - {tooth: 5, clp_percent: 10}
          - {tooth: 7, clp_percent: 5}
  - id: fig19
    label: "Four consecutive cracked teeth, CLP 20, 15, 10, 5 % (Fig. 19 caption)"
    cases:
      - {label: healthy}
      - label: "teeth #1–#4"
        cracks:
          - {tooth: 1, clp_percent: 20}
          - {tooth: 2, clp_percent: 15}
          - {tooth: 3, clp_percent: 10}
          - {tooth: 4, clp_percent: 5}
  - id: scenario3
    scenario: {number: 3}
  - id: scenario4
    scenario: {number: 4}

outputs:
  - kind: tooth_drawing
    id: crack-paths
    paper_figure: "7"
    clp_percent: [0, 15, 30, 45]
  - kind: stiffness_ratio
    id: stiffness-ratio
    paper_figure: "11"
    clp_percent: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]
    positions: 9
    fit_degree: 6
  - kind: mesh_stiffness
    id: tvms-healthy
    paper_figure: "13"
    sweep: table2
    cases: [0]
  - kind: mesh_stiffness
    id: tvms-fig14
    paper_figure: "14"
    sweep: fig14
    cases: [0, 1]
    x_axis: time_ms
    range: [0, 1.8]
  - kind: mesh_stiffness
    id: tvms-scenario1
    paper_figure: "16"
    sweep: fig16
    cases: [1]
  - kind: mesh_stiffness
    id: tvms-scenario2
    paper_figure: "17"
    sweep: fig17
    cases: [1]
  - kind: mesh_stiffness
    id: tvms-four-nonconsecutive
    paper_figure: "18"
    sweep: fig18
    cases: [1]
  - kind: mesh_stiffness
    id: tvms-four-consecutive
    paper_figure: "19"
    sweep: fig19
    cases: [1]
  - kind: crack_cases
    id: table2-cases
    paper_table: "2"
    sweep: table2
  - kind: crack_cases
    id: table6-cases
    paper_table: "6"
    sweep: scenario3
  - kind: crack_cases
    id: table7-cases
    paper_table: "7"
    sweep: scenario4
  - kind: stiffness_summary
    id: stiffness-summary
    sweeps: [table2, fig14, fig16, fig17, fig18, fig19, scenario3, scenario4]

claims:
  - kind: monotonic
    id: crack-lowers-stiffness
    statement: "The presence of a tooth crack lowers the gear mesh stiffness, more for a longer crack (Figs. 11, 14)"
    paper_figure: "14"
    sweep: table2
    metrics: [kt_min, kt_mean]
    direction: decreasing
  - kind: compare
    id: consecutive-lower-than-nonconsecutive
    statement: "For consecutive cracks the stiffness is lower than for non-consecutive ones (Figs. 16–17): largest drop of K_T below healthy"
    paper_figure: "17"
    left: fig17
    right: fig16
    relation: greater
    metric: kt_max_drop
    cases: [1]
  - kind: compare
    id: consecutive-lower-scenarios-3-4
    statement: "The same holds for the cracks of different lengths of Tables 6–7: the largest drop of K_T is larger in scenario 4 (consecutive) than in scenario 3"
    paper_figure: "19"
    left: scenario4
    right: scenario3
    relation: greater
    metric: kt_max_drop
    cases: [2, 4, 6, 8, 10]
