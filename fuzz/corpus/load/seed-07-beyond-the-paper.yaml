title: "Beyond the paper: standard gear condition indicators and noise sensitivity"
description: |
  Two questions the paper does not ask. First, how the standard condition indicators of the gear
  monitoring literature (FM0, FM4, M6A, M8A, NA4, NA4*, NB4, ER, SLF, SI; computed from the
  time-synchronous average with the regular, CI-residual and difference signals) respond to the
  same cracks. Note that this "residual" is the TSA minus its regular meshing components, not the
  paper's faulty-minus-healthy residual.

  Second, how much of each trend is noise: the paper's percentage changes of the residual are
  relative to a noise-only healthy residual, so they depend on the noise realisation. Here the
  noise is re-drawn with 20 seeds and each indicator is shown as its mean with the min–max band.
base: base/paper.yaml

sweeps:
  - id: clp
    single_crack: {tooth: 1, clp_percent: [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]}
  - id: s1
    scenario: {number: 1, clp_percent: 30, max_cracked_teeth: 7}
  - id: s2
    scenario: {number: 2, clp_percent: 30, max_cracked_teeth: 7}
  - id: s3
    scenario: {number: 3}
  - id: s4
    scenario: {number: 4}

outputs:
  - kind: condition_trend
    id: condition-clp
    sweeps: [clp]
    indicators: [fm0, fm4, m6a, er, slf, si]
    quantity: normalised
  - kind: condition_trend
    id: condition-clp-na4
    sweeps: [clp]
    indicators: [na4, na4_star, nb4, m8a]
    quantity: normalised
  - kind: condition_trend
    id: condition-scenario1
    sweeps: [s1]
    indicators: [fm0, fm4, m6a, er, slf, si]
    quantity: normalised
  - kind: condition_trend
    id: condition-scenario2
    sweeps: [s2]
    indicators: [fm0, fm4, m6a, er, slf, si]
    quantity: normalised
  - kind: condition_trend
    id: condition-scenario3
    sweeps: [s3]
    indicators: [fm0, fm4, m6a, er, slf, si]
    quantity: normalised
  - kind: condition_trend
    id: condition-scenario4
    sweeps: [s4]
    indicators: [fm0, fm4, m6a, er, slf, si]
    quantity: normalised
  - kind: condition_trend
    id: condition-all-na4
    sweeps: [s1, s2, s3, s4]
    indicators: [na4, nb4]
    quantity: normalised
  - kind: noise_sensitivity
    id: noise-clp-residual
    sweep: clp
    signal: residual
    quantity: percent_change
    seeds: 20
    indicators: [rms, ku, peak, thikat]
  - kind: noise_sensitivity
    id: noise-scenario2-residual
    sweep: s2
    signal: residual
    quantity: percent_change
    seeds: 20
    indicators: [rms, ku, cf, thikat]

