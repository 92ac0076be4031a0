# The long-term wear loop to compare profiles with (docs/model.md §18, "The sub-stepped loop"), over the
# paper's case. One profile: `.venv/bin/wpfts wear --wheel W --config config/wear_compare.yaml --out DIR`
# (S1002 to 150 000 km: about 35 min of one core). The workflow: `make run ARGS="--configfile
# config/wear_compare.yaml"` runs the case into results/S1002_60E2_wear_compare/ (the default case's results,
# worn on the paper's rule, are left alone) and wears the baseline and every recommendation on this loop.
#
# Why these settings: each state is a new run at most every 250 km of mileage, on its own realisation of the
# track's irregularity spectrum and a third of the track (each circular part and the straight, weighed back),
# and its step is worn in sub-steps of 62.5 km, each after the first at the rate of the state's run replayed on
# the profile as worn so far. S1002's largest depth at 150 000 km is then the 62.5 km loop's within 0.1 % from a
# quarter of its runs; thresholds 0.1 and 0.05 mm and two irregularity seeds agree within 5 %, but 125 km states
# end 7.7 % lower (docs/model.md §18: the four S1002 loops 3.05 mm ± 4 %). Since 2026-12-25 a step ends where a
# replayed sub-step would take its depth past threshold_mm (before, one 250 km step of total_wear-R1 wore
# 0.305 mm). A flange-wearing profile (the default case's oor_shape_stability R2/R3) costs about 3.9 s a state
# but its flange cuts each state to 60-100 km: 150 000 km would take about 1500 states, more than max_steps.
run:
  name: S1002_60E2_wear_compare
wear:
  max_step_km: 250.0
  substep_km: 62.5
  track_share: 0.3333333333
  realisations: per_state
  # 600-620 states to 150 000 km on tread-wearing profiles
  max_steps: 1400
