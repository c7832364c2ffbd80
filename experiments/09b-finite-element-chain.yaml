title: "Finite-element stiffness in the chain: the paper's Fig. 22 with model.stiffness_method = finite_element"
description: |
  The same single-crack study as experiment 03 at CLP 0, 25 and 45 %, with the single-tooth
  stiffness taken as the paper took it (paper §3, Table 3): the finite-element K_i of experiment
  09 at the nine angle-ratio positions AR = i/8, a sixth-degree fit of K_i/K_max against AR, and
  the constant Hertz stiffness added in series (docs/model.md §3.5). The FE deflection used is the
  centre-line one: the load-point deflection contains the local contact deformation under the
  Hertzian pressure, which the constant Hertz stiffness already counts. The gear tooth is solved
  by FE too (healthy, its whole gear with the bore fixed), so both teeth of a pair come from the
  same method. Pair and mesh stiffness, dynamics, noise and indicators follow unchanged.

  The crack state that feeds every indicator is where the two methods differ most: the FE tooth
  loses far more stiffness to the crack near the root than the potential-energy model, whose
  fillet-foundation term ignores the crack (docs/model.md P12). Experiment 03 holds the same
  claims with the potential-energy stiffness.
base: base/paper.yaml

model:
  stiffness_method: finite_element

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 25, 45]}

outputs:
  - {kind: mesh_stiffness, id: fe-tvms, sweep: clp, cases: [0, 1, 2]}
  - {kind: stiffness_summary, id: fe-stiffness-summary, sweeps: [clp]}
  - {kind: indicator_trend, id: fe-fig22-residual-trend, paper_figure: "22", sweep: clp, signal: residual, quantity: value}

claims:
  # The numbers printed under the panels of Fig. 22, as in experiment 03 (tolerance 25 %).
  - {kind: values, id: fig22a-fe, statement: "Original signal, healthy (Fig. 22a), FE stiffness", paper_figure: "22a", sweep: clp, case: 0, signal: original, tolerance_percent: 25,
     expected: {peak_m: 1.73e-6, rms_m: 6.68e-7, ku: 4.07, cf: 2.59, sf: 1.32, if: 3.42, talaf: 1.62, thikat: 3.67}}
  - {kind: values, id: fig22b-fe, statement: "Residual signal, healthy (Fig. 22b), FE stiffness", paper_figure: "22b", sweep: clp, case: 0, signal: residual, tolerance_percent: 25,
     expected: {peak_m: 3.63e-7, rms_m: 9.26e-8, ku: 2.98, cf: 3.92, sf: 1.25, if: 4.92, talaf: 1.38, thikat: 4.30}}
  - {kind: values, id: fig22c-fe, statement: "Original signal, CLP 25 % (Fig. 22c), FE stiffness", paper_figure: "22c", sweep: clp, case: 1, signal: original, tolerance_percent: 25,
     expected: {peak_m: 2.13e-6, rms_m: 6.78e-7, ku: 4.07, cf: 3.14, sf: 1.32, if: 4.13, talaf: 1.63, thikat: 4.42}}
  - {kind: values, id: fig22d-fe, statement: "Residual signal, CLP 25 % (Fig. 22d), FE stiffness", paper_figure: "22d", sweep: clp, case: 1, signal: residual, tolerance_percent: 25,
     expected: {peak_m: 9.90e-7, rms_m: 1.36e-7, ku: 10.59, cf: 7.25, sf: 1.46, if: 10.62, talaf: 2.49, thikat: 17.11}}
  - {kind: values, id: fig22e-fe, statement: "Original signal, CLP 45 % (Fig. 22e), FE stiffness", paper_figure: "22e", sweep: clp, case: 2, signal: original, tolerance_percent: 25,
     expected: {peak_m: 2.57e-6, rms_m: 7.21e-7, ku: 5.34, cf: 3.56, sf: 1.34, if: 4.78, talaf: 1.86, thikat: 5.97}}
  - {kind: values, id: fig22f-fe, statement: "Residual signal, CLP 45 % (Fig. 22f), FE stiffness", paper_figure: "22f", sweep: clp, case: 2, signal: residual, tolerance_percent: 25,
     expected: {peak_m: 2.49e-6, rms_m: 2.82e-7, ku: 34.14, cf: 8.85, sf: 2.14, if: 18.93, talaf: 3.62, thikat: 31.24}}
