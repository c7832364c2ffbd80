# The paper's parameters (Mohamed, Sassi & Paurobally 2018, Tables 1 and 4) and the default
# simulation, model and analysis settings. Every experiment names this file as its `base` and may
# override any field. Field reference: docs/experiments.md.

gear_pair:                       # paper Table 1
  module_mm: 2.0
  pressure_angle_deg: 20.0
  addendum_coefficient: 1.0      # full-depth teeth: addendum = 1·m
  clearance_coefficient: 0.25    # dedendum = 1.25·m
  face_width_mm: 20.0
  youngs_modulus_pa: 2.0e11
  poisson_ratio: 0.3
  rack_tip_radius_coefficient: 0.38  # ρ_fP/m of the generating rack (ISO 53); used by model.root_fillet: rack_generated
  pinion:
    teeth: 25
    fillet_radius_mm: 0.4
    backup_ratio: 3.3            # bore radius = r_f − 3.3·h_t = 7.65 mm (docs/model.md §0.2)
    mass_kg: 0.3083              # Table 4
    inertia_kg_m2: 9.633e-5      # Table 4
    profile_shift_coefficient: 0.0 # x: the paper's standard tooth (docs/model.md §0.2)
  gear:
    teeth: 30
    fillet_radius_mm: 0.4
    backup_ratio: 3.3            # assumed equal to the pinion's (docs/model.md §0.2, P16)
    mass_kg: 0.4439
    inertia_kg_m2: 1.998e-4
    profile_shift_coefficient: 0.0

crack_path:                      # paper Table 1, eq. (1)
  path_length_mm: 3.8            # PL: CL = CLP × 3.8 mm (Table 2, docs/model.md P21)
  angle_deg: 20.0                # slope of each segment to the normal of the centre line

operating:                       # paper Table 4
  input_torque_nm: 50.0
  # load_torque_nm: 60.0         # Table 4; left out, it follows input_torque_nm × Zg/Zp (= 60 here)
  shaft_frequency_hz: 40.0
  friction_coefficient: 0.06
  bearing_stiffness_n_per_m: 6.56e8
  bearing_damping_n_s_per_m: 1.8e3
  mesh_damping_n_s_per_m: 67.0

simulation:                      # paper §5.1, docs/model.md §4.7–4.8
  sample_rate_hz: 400000.0       # RK4 step = 2.5 µs; 10 000 samples per pinion revolution
  revolutions: 3
  kept_revolutions: 2            # the first revolution carries the start-up transient
  snr_db: 20.0                   # white Gaussian noise on the AC power; .inf = no noise
  seed: 2018
  phase_offset_steps: 0.37       # sub-sample phase of the excitation (docs/model.md §4.7, P9)
  stiffness_grid_points: 801     # k_pair tabulated over [s_A, s_B] (docs/model.md §2.5)

model:                           # the decisions the paper leaves open (docs/model.md §7)
  crack_model: parallel          # parallel (model A) | oblique (model B), docs/model.md §3.2
  crack_orientation: downward    # downward | upward, docs/model.md §3.1, N4
  uncut_sections: reduced        # reduced | healthy, docs/model.md N3
  elasticity: plane_stress       # plane_stress | plane_strain, docs/model.md §2.6
  root_angle: geometric          # geometric | rack_cutter, docs/model.md §2.4, N12
  root_fillet: circular          # circular (the paper's) | rack_generated (trochoid of the rack tip), docs/model.md §1.2
  friction_load: static          # static (eq. (8): μ·LSR·F_N) | dynamic (μ·LSR·F_m), docs/model.md P2
  angle_ratio: roll              # roll | polar, the AR of Fig. 11, docs/model.md §2.8
  initial_conditions: zero       # zero | static, docs/model.md §4.7
  stiffness_method: potential_energy # potential_energy | finite_element (paper §3's route by FE), docs/model.md §3.5
  fe_crack: slit                 # slit | notch (0.01 mm), the crack in the FE model, docs/model.md §3.5

analysis:                        # docs/model.md §5.2–5.3
  spectrum_band_khz: [0.0, 20.0] # band of "the peak of the spectrum"
  peak_prominence_ratio: 0.1     # a spectral peak counts if its prominence ≥ 10 % of the band maximum
  condition_max_frequency_khz: 20.0  # mesh harmonics kept in the regular signal (docs/model.md §5.3)
