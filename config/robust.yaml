# Operating scenarios of a fleet (issue 46), over the paper's case: `make run ARGS="--configfile
# config/robust.yaml"` (or `snakemake --cores 2 --configfile config/robust.yaml`) runs every
# profile in each scenario into results/S1002_60E2_robust/ (the default case's results are left alone),
# optimises each weight case on the weighted mean over the scenarios (weights.aggregate) and beside it on the
# first scenario alone, and verifies both kinds of recommendation in every scenario; `wpfts evaluate --wheel W
# --config config/robust.yaml --out W.json` evaluates one profile the same way. Keys a scenario may override:
# rail.profile, rail.mirror, rail.cant, rail.gauge_mm, contact.mu, vehicle.speed_kmh, seeds.irregularities,
# geometry.step_mm
# (config/README.md, "scenarios"). The weights stand for shares of the mileage; these are an example, set
# your fleet's own. The first scenario is the reference of the single-scenario optimisation.
run:
  name: S1002_60E2_robust
# the long-term wear runs in the base configuration only; `recommended` would wear the baseline and both kinds
# of recommendation (about twice the default case's loops, hours on two cores)
wear:
  profiles: none
# feasible only with a running-stability reserve of 10 % above the operating speed in every scenario
# (v_cr >= 1.1 x 200 km/h): the worn rail brings v_cr down to about 220-245 km/h
profiles:
  vcr_margin: 1.1
scenarios:
  # the paper's operating point: 60E2 at 1:40, standard gauge, dry rail (mu = 0.3)
  paper_60E2_dry: {weight: 4}
  # 60E1 lines (the paper's Fig. 11: the contact moves most between 60E1 and 60E2)
  60E1_dry: {weight: 3, rail: {profile: 60E1}}
  # wet or contaminated rail: a lower adhesion limit (mu = 0.2) saturates the creep forces earlier
  60E2_wet: {weight: 2, contact: {mu: 0.2}}
  # a tight gauge in service (1432 mm, 3 mm below nominal): the wheelset's lateral play shrinks
  60E2_tight_gauge: {weight: 1, rail: {gauge_mm: 1432.0}}
  # a measured worn rail (CONTACT's avg_low2.ban, a low rail with a flattened head and lipped faces; its
  # gauge face points to +X, hence mirror), laid on both rails of the whole track at 1:40: the wheel meets a
  # worn rail's contact geometry rather than a new one's
  # worn gauge corner at 1:40, with contact tables at half the default lateral step: on this rail the
  # contact jumps between two nearly equal gap minima, and at 0.05 mm where it jumps decides whether a
  # profile wears its tread or its flange (S1002: wf 2.3 kJ at 0.05 mm, 240 kJ at 0.025 mm; 0.025 and
  # 0.0125 mm agree within 0.2 %, docs/model.md §6); the new rails are converged at 0.05 mm
  worn_rail:
    weight: 2
    rail: {profile: src/wpfts/resources/rails/avg_low2.ban, mirror: true}
    geometry: {step_mm: 0.025}
