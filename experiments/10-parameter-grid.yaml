title: "Residual kurtosis and RMS over shaft speed × crack size (a parameter grid)"
description: |
  A parameter grid beyond the paper: the pinion shaft frequency runs from 10 to 60 Hz and a
  single crack on tooth #1 from CLP 0 to 45 %, every combination one case (6 × 4 = 24
  simulations). Each case's residual, normalised indicators and spectral-peak change are
  taken against the healthy case at its own speed, so every speed's line starts from its own
  CLP 0. To keep the grid cheap the simulation is short (the base file's three revolutions,
  the last two analysed) at 268.2 kHz, the coarsest sample rate that is a whole multiple of
  every speed (600 Hz) and that RK4 resolves at the stiffest healthy mesh (at least
  268 039 Hz): 26 820 samples per revolution at 10 Hz, 4470 at 60 Hz.
base: base/paper.yaml

simulation:
  sample_rate_hz: 268200.0

sweeps:
  - id: speed-clp
    grid:
      - {parameter: operating.shaft_frequency_hz, values: [10, 20, 30, 40, 50, 60]}
      - {parameter: crack.clp_percent, values: [0, 15, 30, 45]}

outputs:
  - {kind: indicator_map, id: residual-ku-map, sweep: speed-clp, signal: residual, indicator: ku, x: operating.shaft_frequency_hz, y: crack.clp_percent}
  - {kind: indicator_map, id: residual-rms-map, sweep: speed-clp, signal: residual, indicator: rms, x: operating.shaft_frequency_hz, y: crack.clp_percent}
  - {kind: indicator_trend, id: residual-ku-over-clp, sweep: speed-clp, signal: residual, quantity: normalised, indicators: [ku], x: crack.clp_percent, series: operating.shaft_frequency_hz}
  - {kind: spectral_peak_trend, id: residual-peak-over-clp, sweeps: [speed-clp], signal: residual, quantity: percent_change, x: crack.clp_percent, series: operating.shaft_frequency_hz}
