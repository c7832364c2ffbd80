title: "Finite-element stiffness in the chain: the paper's Fig. 22 with the finite-element tooth stiffness"
description: |
  Experiment 03 at CLP 0, 25 and 45 % with the single-tooth stiffness by finite elements: the FE
  centre-line K_i of pinion and gear at AR = i/8, a sixth-degree fit, Hertz constant
  (docs/model.md §3.5). `gearcrack report --stiffness-method finite_element` reruns every claim.
base: base/paper.yaml

model:
  stiffness_method: finite_element

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 25, 45]}

outputs:
  - {kind: stiffness_summary, id: fe-stiffness-summary, sweeps: [clp]}

claims:
  # The residual numbers printed under Fig. 22f, as in experiment 03 (tolerance 25 %);
  # `gearcrack report --stiffness-method finite_element` checks every claim of the study.
  - {kind: values, id: fig22f-fe, statement: "Residual signal, CLP 45 % (Fig. 22f), FE stiffness", paper_figure: "22f", sweep: clp, case: 2, signal: residual, tolerance_percent: 25,
     expected: {peak_m: 2.49e-6, rms_m: 2.82e-7, ku: 34.14, cf: 8.85, sf: 2.14, if: 18.93, talaf: 3.62, thikat: 31.24}}
