# The paper's case (Ye et al. 2021, Sects. 3-4): S1002 on 60E2 at 1:40, Manchester benchmark vehicle at
# 200 km/h on the 15 km virtual track of Table 1, 79 Latin-hypercube samples. Every key: config/README.md.
run:
  name: S1002_60E2

baseline:
  profile: S1002
  step_mm: 0.1

rail:
  profile: 60E2
  cant: "1:40"
  gauge_mm: 1435.0
  gauge_depth_mm: 14.0
  mirror: false

wheelset:
  flange_back_mm: 1360.0
  r0_mm: 460.0

contact:
  creep_model: table
  traction_bound: parabolic
  fastsim_grid: [20, 20]
  mu: 0.3
  E_GPa: 210.0
  G_GPa: 82.0
  nu: 0.28

critical_speed:               # the deceleration method (paper Sect. 3.2.1.2) and the linear analysis
  v0_kmh: 400.0               # initial speed
  accel: -0.1                 # m/s^2
  v_low_kmh: 100.0            # lowest speed simulated: still hunting there -> v_cr reported as <= v_low
  kick_amplitude_mm: 4.0      # lateral alignment excitation: one sine period of this amplitude
  kick_length_m: 30.0         # ... and length
  kick_start_m: 50.0          # ... from this track position
  threshold_mm: 0.5           # Hilbert-envelope threshold of the leading wheelset's lateral displacement
  hold_s: 10.0                # the envelope must stay below the threshold this long ("for good")
  settle_s: 3.0               # below it this soon after the excitation: no hunting at v0 (v_cr >= v0)
  output_hz: 100.0            # sampling of the decelerating run
  linear_amplitude_mm: 3.0    # amplitude of the harmonic linearisation (equivalent conicity) of the linear model
  linear_speeds_kmh: [50.0, 600.0]   # speed range of the linear stability scan
  check_delta_kmh: 5.0        # constant-speed check of the baseline and recommendations at v_cr +- this (0: none)
  check_duration_s: 20.0      # ... held this long at each speed
  start_margin_kmh: 30.0      # start at the linear critical speed + this, at most v0 (null: at v0); docs/model.md §16

rd:                           # rigid-flexible model: wheel out-of-roundness growth RD (paper Sect. 3.2.3)
  speed_kmh: null             # null = vehicle.speed_kmh
  revolutions: 10             # wheel revolutions over which the circumferential wear is integrated
  settle_m: 4.0               # distance run first (not counted), from the static state
  oor_ramp_m: 2.0             # the out-of-roundness fades in over this distance (within settle_m)
  dt_s: 1.6e-4                # fixed RK4 step, s: RD within 0.25 % of 4e-5 s (docs/model.md §17)
  wheelset_f_max_hz: 1280.0   # wheelset modes kept (the paper: below 1280 Hz)
  track_f_max_hz: 600.0       # track modes kept (the paper: below 600 Hz)
  wheelset_damping_ratio: 0.01  # modal damping of the wheelset's elastic modes
  contact_damping_kNs_per_m: 0.0  # normal contact damping (the track has its own pads and ballast)
  wheelset_file: null         # null = src/wpfts/resources/wheelset/passenger_wheelset.yaml
  track_file: null            # null = src/wpfts/resources/track/ballasted_track.yaml
  oor_file: null              # initial OOR, CSV theta_deg,right_mm,left_mm; null = src/wpfts/resources/oor/initial_oor.csv
  bins: 720                   # angular bins around the wheel
  margin_m: 6.0               # distance of the vehicle from the ends of the modelled rails

objectives:
  wear_include_spin: false   # wt, wf with the spin work |Mz·φ| (the paper's Eq. 7: without)

cci:
  sigma_mm: 2.5
  window_mm: 0.1

geometry:
  range_mm: 15.0
  step_mm: 0.05
  roll: true
  comparison_rails: [60E1, 60E2]

design:
  samples: 79
  file: null
  bounds:
    alpha1: [0.95, 1.05]
    alpha2: [0.98, 1.02]

seeds:
  design: 20210307
  irregularities: 15302
  pso: 12299

profiles:
  rsft_figure_alpha1: 0.95
  en15313_limits:
    Sh_mm: [27.5, 36.0]
    Sd_mm: [22.0, 33.0]
    qR_mm: [6.5, null]

vehicle:
  speed_kmh: 200.0
  parameters: null            # vehicle parameter file; null = the Manchester benchmark vehicle
  dt_s: 1.0e-3                # fixed RK4 step, s (docs/model.md §15: step study; runs in doubt refined to 1.25e-4)
  output_hz: 500.0            # sampling rate of the run's HDF5 output
  contact_damping_kNs_per_m: 50.0   # normal contact damping per wheel at the static load (track damping)
  length_km: null             # null = the whole track
  keep_runs: baseline         # run files kept: baseline (and the recommendations) | all | none; the others are deleted once processed

track:
  # Table 1 of the paper: one row per curve, then the straight
  curves:
    - {radius_m: 5000, transition_m: 360, circular_m: 600, superelevation_mm: 120}
    - {radius_m: 5500, transition_m: 360, circular_m: 1150, superelevation_mm: 165}
    - {radius_m: 7000, transition_m: 360, circular_m: 1200, superelevation_mm: 145}
    - {radius_m: 8000, transition_m: 340, circular_m: 1350, superelevation_mm: 120}
    - {radius_m: 9000, transition_m: 300, circular_m: 1184, superelevation_mm: 100}
    - {radius_m: 12000, transition_m: 220, circular_m: 1093, superelevation_mm: 80}
  straight_m: 6600
  transitions: shared
  directions: null
  irregularities:
    file: null
    spectrum: tbt3352
    step_m: 0.25
    wavelengths_m: [2.0, 200.0]

weights:
  # manual weight vectors W_m of Sect. 4, by objective; objectives not named weigh 0.
  # 'w' is the total wear index wt + wf (Eqs. 25-26).
  pareto: [vcr, fde]         # two objectives whose surrogate Pareto front is shown with the recommendations
  cases:
    all_equal: {wt: 1, wf: 1, fsu: 1, Q: 1, H: 1, fde: 1, eta: 1, vcr: 1, Nmv: 1, CCI: 1, RD: 1}
    shape_stability: {wt: 25, wf: 25, CCI: 50}
    total_wear: {w: 100}
    oor: {RD: 100}
    oor_shape_stability: {CCI: 50, RD: 50}
    stability_safety: {fde: 50, vcr: 50}
    stability_safety_shape: {fde: 33, vcr: 33, CCI: 33}

report:
  profile_figures: baseline   # per-profile figures (run, objectives, CCI, stability, RD): baseline (and the recommendations) | all

wear:                         # long-term wheel wear (paper Fig. 14): config/README.md, docs/model.md §wear
  profiles: recommended       # recommended (baseline and every recommendation) | all (every sample too) | none
  law: archard                # archard (Jendel's map) | usfd
  slip: exact                 # the slip field the law is applied to: exact (Kalker's theory, tabulated) | fastsim
  hardness_GPa: 2.75          # wheel hardness H (ER7, about 280 HV)
  jendel_map: {k1: 3.5e-2, k2: 5.5e-4, k3: 3.5e-3, k4: 5.5e-4, p_seizure_H: 0.8, v1_m_s: 0.2, v2_m_s: 0.7, seizure_band_H: 0.0}
  total_km: 150000.0          # mileage worn
  threshold_mm: 0.1           # largest depth of one update step
  step_tolerance_mm: null     # step error control, mm (null: the paper's rule; 0.01-0.02: see docs/model.md §18)
  max_step_km: null           # the longest step, km (null: none)
  substep_km: null            # sub-steps of each step, km: the state's run replayed on the profile as it wears (null: none; docs/model.md §18)
  step_scheme: explicit       # explicit (the paper's: a state's rate over its step) | implicit (the step's end's rate) | heun (their mean: docs/model.md §18)
  implicit: {tolerance_mm: 0.005, max_iterations: 4}   # the implicit step's equation solved to this residual, mm, in at most this many runs
  track_share: 1.0            # the loop's runs take this share of each circular part and of the straight, weighed back (docs/model.md §18)
  realisations: fixed         # fixed: every state on the track's irregularities | per_state: state k on its own realisation of their spectrum | per_segment: each segment_km of mileage on its own (docs/model.md §18)
  segment_km: null            # per_segment's segment, km (null: max_step_km; at least max_step_km)
  wheels: all                 # all (the eight wheels averaged) | leading (the first wheelset)
  smoothing: {moving_mm: 1.0, lowess_mm: 3.0}
  save_km: [50000.0, 100000.0, 150000.0]   # worn profiles written at these mileages
  sample_hz: 100.0            # run samples used for the wear (of output_hz)
  dt_s: 1.0e-3                # RK4 step of the loop's runs, s (null: vehicle.dt_s; its effect: docs/model.md §18)
  conicity_limit: null        # reprofiling also when the equivalent conicity at 3 mm exceeds this (or is undefined)
  conicity_measure: nominal_3mm  # ... the conicity held against it: nominal_3mm | max_2_4mm (the largest over 2-4 mm)
  hollow_limit_mm: null       # reprofiling also when the tread is worn hollow by more than this
  stop_at_reprofiling: false  # true: the loop ends at the first limit crossed (status reprofiled)
  max_steps: 300              # updates at most (tread-wearing profiles: 84-178); goes on from its checkpoint with more

# operating scenarios (issue 46; config/robust.yaml has an example set): null = the paper's single operating
# point. Read by `wpfts evaluate`; the workflow refuses a config with scenarios until it runs them
scenarios: null
