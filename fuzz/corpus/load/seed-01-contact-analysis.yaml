title: "Contact analysis: contact points, contact ratio and the tooth profile (paper §2, Figs. 3–7, Table 1)"
description: |
  The paper's contact search (its Fig. 3 flowchart): the pinion is stepped over one revolution,
  the active flank of every tooth is intersected with the line of action by a numeric search on
  the involute parameter, and an intersection inside the contact segment counts as a contact
  point. The contact ratio is the mean number of contact points over the revolution.

  The Fig. 5 study repeats the analysis for 27 pairs (pinion 20, 40, 60 teeth; gear ratios 1 to 9,
  the spec's reading of "27 cases") and compares it with the textbook formula.
base: base/paper.yaml

outputs:
  - kind: contact_points
    id: contact-points
    paper_figure: "4"
    paper_table: "1"
    angle_steps: 36000

  - kind: contact_ratio_study
    id: contact-ratio-study
    paper_figure: "5"
    pinion_teeth: [20, 40, 60]
    gear_ratios: [1, 2, 3, 4, 5, 6, 7, 8, 9]

  - kind: tooth_drawing
    id: crack-paths
    paper_figure: "7"
    clp_percent: [0, 30, 50, 80]

claims:
  - kind: scalar
    id: contact-ratio-table-1
    statement: "The contact ratio of the 25/30 pair is 1.63 (Table 1)"
    paper_figure: "4"
    metric: contact_ratio
    expected: 1.63
    tolerance_percent: 0.5

  - kind: scalar
    id: contact-ratio-fig-5-error
    statement: "Code and formula agree within 0.2 % for all 27 cases (Fig. 5)"
    paper_figure: "5"
    metric: contact_ratio_study_max_error_percent
    at_most: 0.2
