# A small experiment for the CLI and browser tests: three cases through the whole chain.
title: "Small test study: <b>three</b> cracks & a spectrum"
description: |
  Test fixture with <script>alert("x")</script> in its text, which the page must escape.
base: base/paper.yaml

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 25, 45]}

outputs:
  - {kind: time_signal, id: residual-45, paper_figure: "22f", sweep: clp, case: 2, signal: residual}
  - {kind: indicator_trend, id: trend, paper_figure: "24", sweep: clp, signal: residual, quantity: percent_change}
  - {kind: spectrum, id: spectrum-45, paper_figure: "38", sweep: clp, case: 2, signal: residual, label_peaks: 2}
  - {kind: crack_cases, id: cases, paper_table: "2", sweep: clp}

claims:
  - kind: monotonic
    id: ku-rises
    statement: "Residual KU rises with CLP"
    paper_figure: "24"
    sweep: clp
    metrics: [ku]
    direction: increasing
