$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  WPFTS-open workflow configuration. Validated (and defaults filled in) when the workflow starts.
  Every key is explained in config/README.md.
type: object
additionalProperties: false
definitions:
  range:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  limit:
    type: array
    items: {type: [number, "null"]}
    minItems: 2
    maxItems: 2
  weight_case:
    type: object
    minProperties: 1
    description: objective -> weight; the objectives' names are those of src/wpfts/objectives.py (checked at start)
    propertyNames: {type: string}
    additionalProperties: {type: number, minimum: 0}
properties:
  run:
    type: object
    default: {}
    additionalProperties: false
    properties:
      name:
        type: string
        pattern: "^[A-Za-z0-9_.-]+$"
        default: S1002_60E2
        description: results go to results/{name}/, logs to logs/{name}/
  baseline:
    type: object
    default: {}
    additionalProperties: false
    properties:
      profile:
        type: string
        minLength: 1
        default: S1002
        description: a named wheel profile (S1002) or a profile file (.csv, .prw)
      step_mm:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.1
  rail:
    type: object
    default: {}
    additionalProperties: false
    properties:
      profile: {type: string, minLength: 1, default: 60E2}
      cant:
        type: string
        pattern: "^1:[0-9]+(\\.[0-9]+)?$"
        default: "1:40"
      gauge_mm: {type: number, minimum: 1000, maximum: 1700, default: 1435.0}
      gauge_depth_mm: {type: number, exclusiveMinimum: 0, maximum: 30, default: 14.0}
      mirror: {type: boolean, default: false}
  wheelset:
    type: object
    default: {}
    additionalProperties: false
    properties:
      flange_back_mm: {type: number, minimum: 1300, maximum: 1400, default: 1360.0}
      r0_mm: {type: number, minimum: 150, maximum: 700, default: 460.0}
  contact:
    type: object
    default: {}
    additionalProperties: false
    properties:
      creep_model: {enum: [table, fastsim, fastsim_modified, polach, kalker], default: table}
      polach_extension:
        default: null
        oneOf:
          - {type: "null"}
          - {enum: [dry, wet]}
          - type: object
            additionalProperties: false
            required: [kA, kS, mu0, A, B]
            properties:
              kA: {type: number, exclusiveMinimum: 0}
              kS: {type: number, exclusiveMinimum: 0}
              mu0: {type: number, exclusiveMinimum: 0, maximum: 1.5}
              A: {type: number, exclusiveMinimum: 0, maximum: 1}
              B: {type: number, minimum: 0}
      traction_bound: {enum: [parabolic, elliptic], default: parabolic}
      fastsim_grid:
        type: array
        items: {type: integer, minimum: 1, maximum: 400}
        minItems: 2
        maxItems: 2
        default: [20, 20]
      mu: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.3}
      E_GPa: {type: number, exclusiveMinimum: 0, default: 210.0}
      G_GPa: {type: number, exclusiveMinimum: 0, default: 82.0}
      nu: {type: number, minimum: 0, maximum: 0.5, default: 0.28}
  critical_speed:
    type: object
    default: {}
    additionalProperties: false
    properties:
      v0_kmh: {type: number, exclusiveMinimum: 0, default: 400.0}
      accel: {type: number, exclusiveMaximum: 0, minimum: -2, default: -0.1}
      v_low_kmh: {type: number, exclusiveMinimum: 1, default: 100.0}
      kick_amplitude_mm: {type: number, minimum: 0, maximum: 20, default: 4.0}
      kick_length_m: {type: number, exclusiveMinimum: 0, default: 30.0}
      kick_start_m: {type: number, minimum: 0, default: 50.0}
      threshold_mm: {type: number, exclusiveMinimum: 0, default: 0.5}
      hold_s: {type: number, minimum: 1, default: 10.0}
      settle_s: {type: number, minimum: 0, default: 3.0}
      output_hz: {type: number, minimum: 100, default: 100.0}
      linear_amplitude_mm: {type: number, exclusiveMinimum: 0, maximum: 10, default: 3.0}
      linear_speeds_kmh:
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [50.0, 600.0]
      check_delta_kmh: {type: number, minimum: 0, maximum: 50, default: 5.0}
      check_duration_s: {type: number, minimum: 5, default: 20.0}
      start_margin_kmh: {type: [number, "null"], minimum: 0, maximum: 300, default: 30.0}
  rd:
    type: object
    default: {}
    additionalProperties: false
    properties:
      speed_kmh: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      revolutions: {type: number, exclusiveMinimum: 0, maximum: 100, default: 10}
      settle_m: {type: number, minimum: 0, default: 4.0}
      oor_ramp_m: {type: number, minimum: 0, default: 2.0}
      dt_s: {type: number, minimum: 1.0e-6, maximum: 1.0e-3, default: 1.6e-4}
      wheelset_f_max_hz: {type: number, exclusiveMinimum: 0, default: 1280.0}
      track_f_max_hz: {type: number, exclusiveMinimum: 0, default: 600.0}
      wheelset_damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, default: 0.01}
      contact_damping_kNs_per_m: {type: number, minimum: 0, default: 0.0}
      wheelset_file: {type: [string, "null"], default: null}
      track_file: {type: [string, "null"], default: null}
      oor_file: {type: [string, "null"], default: null}
      bins: {type: integer, minimum: 36, maximum: 100000, default: 720}
      margin_m: {type: number, minimum: 2, default: 6.0}
  objectives:
    type: object
    default: {}
    additionalProperties: false
    properties:
      wear_include_spin: {type: boolean, default: false}
  cci:
    type: object
    default: {}
    additionalProperties: false
    properties:
      sigma_mm: {type: number, exclusiveMinimum: 0, maximum: 5, default: 2.5}
      window_mm: {type: number, minimum: 0.05, maximum: 1, default: 0.1}
  geometry:
    type: object
    default: {}
    additionalProperties: false
    properties:
      range_mm: {type: number, minimum: 8, maximum: 20, default: 15.0}
      step_mm: {type: number, exclusiveMinimum: 0, maximum: 0.05, default: 0.05}
      roll: {type: boolean, default: true}
      comparison_rails:
        type: array
        items: {type: string, minLength: 1}
        default: [60E1, 60E2]
  design:
    type: object
    default: {}
    additionalProperties: false
    properties:
      samples: {type: integer, minimum: 2, default: 79}
      file:
        type: [string, "null"]
        default: null
        description: a CSV design table (sid, alpha1, alpha2) to use instead of the Latin hypercube
      bounds:
        type: object
        default: {}
        additionalProperties: false
        properties:
          alpha1: {$ref: "#/definitions/range", default: [0.95, 1.05]}
          alpha2: {$ref: "#/definitions/range", default: [0.98, 1.02]}
  seeds:
    type: object
    default: {}
    additionalProperties: false
    properties:
      design: {type: integer, minimum: 0, default: 20210307}
      irregularities: {type: integer, minimum: 0, default: 15302}
      pso: {type: integer, minimum: 0, default: 12299}
  profiles:
    type: object
    default: {}
    additionalProperties: false
    properties:
      rsft_figure_alpha1: {type: number, exclusiveMinimum: 0.5, exclusiveMaximum: 1.5, default: 0.95}
      vcr_margin:
        description: >
          a profile is feasible only when its critical speed is at least this times the operating speed
          (vehicle.speed_kmh; with scenarios, in every scenario at its own speed), and the recommendations are
          held to it; e.g. 1.1 for a running-stability reserve of 10 % above the operating speed. null: no
          such limit (the paper's feasibility: EN 15313 and EN 14363 only)
        type: [number, "null"]
        minimum: 1
        default: null
      en15313_limits:
        type: object
        default: {}
        additionalProperties: false
        properties:
          Sh_mm: {$ref: "#/definitions/limit", default: [27.5, 36.0]}
          Sd_mm: {$ref: "#/definitions/limit", default: [22.0, 33.0]}
          qR_mm: {$ref: "#/definitions/limit", default: [6.5, null]}
  vehicle:
    type: object
    default: {}
    additionalProperties: false
    properties:
      speed_kmh: {type: number, exclusiveMinimum: 0, maximum: 500, default: 200.0}
      parameters: {type: ["string", "null"], default: null}
      dt_s: {type: number, minimum: 1.0e-6, maximum: 2.0e-3, default: 1.0e-3}
      output_hz: {type: number, minimum: 100, maximum: 10000, default: 500.0}
      contact_damping_kNs_per_m: {type: number, minimum: 0, maximum: 1000, default: 50.0}
      length_km: {type: ["number", "null"], exclusiveMinimum: 0, default: null}
      keep_runs:
        enum: [none, baseline, all]
        default: baseline
        description: which track runs' HDF5 files stay (baseline = the baseline and the recommendations); the others are temporary
  track:
    type: object
    default: {}
    additionalProperties: false
    properties:
      curves:
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [radius_m, transition_m, circular_m, superelevation_mm]
          properties:
            radius_m: {type: number, exclusiveMinimum: 0}
            transition_m: {type: number, minimum: 0}
            circular_m: {type: number, minimum: 0}
            superelevation_mm: {type: number, minimum: 0, maximum: 200}
      straight_m: {type: number, minimum: 0, default: 6600}
      transitions: {enum: [shared, each], default: shared}
      directions:
        type: [array, "null"]
        items: {enum: [left, right]}
        default: null
      irregularities:
        type: object
        default: {}
        additionalProperties: false
        properties:
          file: {type: [string, "null"], default: null}
          spectrum: {enum: [tbt3352, german_low, german_high], default: tbt3352}
          step_m: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.25}
          wavelengths_m:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 2
            maxItems: 2
            default: [2.0, 200.0]
  weights:
    type: object
    default: {}
    additionalProperties: false
    properties:
      cases:
        type: object
        default: {}
        propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
        additionalProperties: {$ref: "#/definitions/weight_case"}
      pareto:
        type: array
        items: {type: string}
        description: two objectives of src/wpfts/objectives.py (checked at start)
        minItems: 2
        maxItems: 2
        default: [vcr, fde]
      aggregate:
        description: >
          with scenarios, what the adaptive weights, the surrogate and PSO see of each objective: the
          weighted mean over the scenarios, the worst case, or a blend b in [0, 1] ((1 - b) mean + b worst)
        oneOf:
          - {enum: [mean, worst]}
          - {type: number, minimum: 0, maximum: 1}
        default: mean
      scenario_objective:
        description: >
          with scenarios, the objective o the surrogate and PSO minimise: of_aggregates = the method's o
          (Eq. 18: adaptive weights and min-max normalisation over the samples) of each objective's aggregate
          (weights.aggregate); per_scenario = the method's o in each scenario on its own values, then
          aggregated (docs/model.md "Operating scenarios")
        enum: [of_aggregates, per_scenario]
        default: of_aggregates
  report:
    type: object
    default: {}
    additionalProperties: false
    properties:
      profile_figures:
        enum: [baseline, all]
        default: baseline
        description: which profiles get their per-profile figures (baseline = the baseline and the recommendations)
  wear:
    type: object
    default: {}
    additionalProperties: false
    properties:
      profiles: {enum: [recommended, all, none], default: recommended}
      law: {enum: [archard, usfd], default: archard}
      slip:
        enum: [exact, fastsim]
        default: exact
        description: the slip field of the local law (exact = Kalker's theory, tabulated; fastsim = FASTSIM's cells, needed for usfd)
      hardness_GPa: {type: number, exclusiveMinimum: 0, default: 2.75}
      jendel_map:
        type: object
        default: {}
        additionalProperties: false
        properties:
          k1: {type: number, minimum: 0, default: 3.5e-2}
          k2: {type: number, minimum: 0, default: 5.5e-4}
          k3: {type: number, minimum: 0, default: 3.5e-3}
          k4: {type: number, minimum: 0, default: 5.5e-4}
          p_seizure_H: {type: number, exclusiveMinimum: 0, default: 0.8}
          seizure_band_H: {type: number, minimum: 0, default: 0.0}
          v1_m_s: {type: number, exclusiveMinimum: 0, default: 0.2}
          v2_m_s: {type: number, exclusiveMinimum: 0, default: 0.7}
      total_km: {type: number, exclusiveMinimum: 0, default: 150000.0}
      threshold_mm: {type: number, exclusiveMinimum: 0, default: 0.1}
      wheels: {enum: [all, leading], default: all}
      smoothing:
        type: object
        default: {}
        additionalProperties: false
        properties:
          moving_mm: {type: number, minimum: 0, default: 1.0}
          lowess_mm: {type: number, minimum: 0, default: 3.0}
      save_km:
        type: array
        items: {type: number, exclusiveMinimum: 0}
        default: [50000.0, 100000.0, 150000.0]
      sample_hz: {type: number, exclusiveMinimum: 0, default: 100.0}
      dt_s: {type: [number, "null"], minimum: 1.0e-6, maximum: 2.0e-3, default: 1.0e-3}
      conicity_limit: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      conicity_measure: {enum: [nominal_3mm, max_2_4mm], default: nominal_3mm}
      hollow_limit_mm: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      stop_at_reprofiling: {type: boolean, default: false}
      max_steps: {type: integer, minimum: 1, default: 300}
      step_tolerance_mm: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      max_step_km: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      substep_km: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      step_scheme: {enum: [explicit, implicit, heun], default: explicit}
      track_share: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0}
      realisations: {enum: [fixed, per_state, per_segment], default: fixed}
      segment_km: {type: [number, "null"], exclusiveMinimum: 0, default: null}
      implicit:
        type: object
        default: {}
        additionalProperties: false
        properties:
          tolerance_mm: {type: number, exclusiveMinimum: 0, default: 0.005}
          max_iterations: {type: integer, minimum: 1, default: 4}
  scenarios:
    type: [object, "null"]
    default: null
    description: >
      named operating scenarios, each a weight > 0 and the keys it overrides (rail.profile, rail.mirror,
      rail.cant, rail.gauge_mm, contact.mu, vehicle.speed_kmh, seeds.irregularities); checked by
      wpfts.scenarios
    additionalProperties: {type: object}
