# A tiny case for CI and for trying the workflow: 10 samples (the surrogate's minimum), a short track, the
# deceleration run started at 340 km/h (above the test profiles' critical speeds). Same keys as config.yaml.
run:
  name: test

baseline:
  profile: S1002
  step_mm: 0.1

rail:
  profile: 60E2
  cant: "1:40"
  gauge_mm: 1435.0
  gauge_depth_mm: 14.0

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
  v0_kmh: 340.0               # initial speed (the paper: 400; shorter for CI)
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

rd:                           # rigid-flexible model: wheel out-of-roundness growth RD (paper Sect. 3.2.3)
  speed_kmh: null             # null = vehicle.speed_kmh
  revolutions: 3              # wheel revolutions over which the wear is integrated (the paper: 10; shorter for CI)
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
  samples: 10
  file: null
  bounds:
    alpha1: [0.95, 1.05]
    alpha2: [0.98, 1.02]

seeds:
  design: 7
  irregularities: 7
  pso: 7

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
  keep_runs: all              # run files kept: all here (the tests read a sample's run); default baseline

track:
  curves:
    - {radius_m: 5000, transition_m: 100, circular_m: 200, superelevation_mm: 120}
  straight_m: 300
  transitions: shared
  directions: null
  irregularities:
    file: null
    spectrum: tbt3352
    step_m: 0.25
    wavelengths_m: [2.0, 200.0]

weights:
  pareto: [vcr, fde]         # two objectives whose surrogate Pareto front is shown with the recommendations
  cases:                     # a --configfile's cases replace config.yaml's whole: here the paper's seven
    all_equal: {wt: 1, wf: 1, fsu: 1, Q: 1, H: 1, fde: 1, eta: 1, vcr: 1, Nmv: 1, CCI: 1, RD: 1}
    shape_stability: {wt: 25, wf: 25, CCI: 50}
    total_wear: {w: 100}
    oor: {RD: 100}
    oor_shape_stability: {CCI: 50, RD: 50}
    stability_safety: {fde: 50, vcr: 50}
    stability_safety_shape: {fde: 33, vcr: 33, CCI: 33}

report:
  profile_figures: all        # per-profile figures: all here (the tests look at samples' figures); default baseline

wear:
  profiles: recommended
  total_km: 1500.0
  threshold_mm: 0.1
  save_km: [1500.0]
