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
