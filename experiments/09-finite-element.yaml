title: "Finite-element single-tooth stiffness: the paper's SolidWorks step, open (paper §3, Figs. 8–11)"
description: |
  The paper took the single-tooth stiffness from a finite-element study: the pinion fixed on its
  shaft, a force normal to the flank along the line of action at nine positions, K_i = F/δ_i.
  gearcrack replaces that step by the potential-energy method (PEM); this experiment runs the
  finite-element step itself, as an open 2-D model (docs/model.md §3.5), and sets it beside the
  PEM: the whole pinion in 6-node triangles with its bore fixed, plane stress with the face width
  as thickness, a Hertzian pressure at the nominal load, the crack a traction-free slit along the
  paper's path.

  Two deflections are reported. The load point (the paper's δ) includes the local contact
  deformation under the pressure; the centre line (where the line of action crosses the tooth
  centre line) leaves it out and is the one comparable with the PEM's bending, shear, axial and
  fillet-foundation compliance. For the healthy tooth the two methods agree within a few per
  cent. The crack is where they part: the PEM's foundation term ignores the crack
  (docs/model.md P12), so at the lowest load position a 45 % crack removes about 43 % of the
  stiffness by FE against about 20 % by the PEM.

  The K_T-level table sets both methods (healthy, CLP 45 %) beside ISO 6336-1 method B and three
  published PEM codes. Literature rows are quoted, not computed, and are for a 10 mm bore (here
  7.65 mm). The codes differ by decisions (clamp at the root or base circle, foundation term,
  fillet), not by the integrals. FE is about 8 % above gearcrack's PEM (its tooth is stiffer at
  every position) and within 0.1 % of ISO with C_M = 0.8.
base: base/paper.yaml

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 25, 45]}

outputs:
  - kind: fe_tooth_stiffness
    id: fe-tooth-stiffness
    paper_figure: "11"
    paper_table: "3"
    clp_percent: [0, 25, 45]
    positions: 9
  - {kind: fe_convergence, id: fe-convergence-healthy, clp_percent: 0}
  - {kind: fe_convergence, id: fe-convergence-clp45, clp_percent: 45}
  - {kind: stiffness_summary, id: pem-stiffness-summary, sweeps: [clp]}
  - kind: stiffness_methods
    id: kt-by-method
    clp_percent: [0, 45]
    # Literature values (10 mm bore, the paper's pair), quoted from the codes' publications as
    # gathered in gearcrack issue 11; they are not gearcrack outputs.
    literature:
      - {source: "public potential-energy code A", kt_min_n_per_m: 2.58e8, kt_mean_n_per_m: 3.81e8, kt_max_n_per_m: 4.56e8}
      - {source: "public potential-energy code B", kt_min_n_per_m: 2.60e8, kt_mean_n_per_m: 3.81e8, kt_max_n_per_m: 4.59e8}
      - {source: "public potential-energy code C", kt_min_n_per_m: 2.375e8, kt_mean_n_per_m: 3.555e8, kt_max_n_per_m: 4.269e8}
