# Snakemake workflow profile for SLURM (snakemake-executor-plugin-slurm, `pip install .[cluster]`):
#   .venv/bin/snakemake --workflow-profile profiles/slurm [--configfile my.yaml]
# Every job is submitted with sbatch and re-runs this workflow for its own rule (Snakemake's job step).

executor: slurm
# at most this many jobs queued or running at once
jobs: 100
# cores a group job may use on its node: the jobs of one group run this many at a time, and the group asks
# SLURM for this many CPUs (set it to what your nodes offer; 2 fits the test cluster)
cores: 2
# files written on a compute node may appear late on the submit host's shared file system
latency-wait: 60
# a job that fails is not retried by Snakemake; SLURM requeue is off (a failed sample is a result to look at)
retries: 0
slurm-no-requeue: true
# This test cluster and many small sites have no accounts; a site that requires one: remove the next
# line and set `slurm_account` under default-resources.
slurm-no-account: true
# keep going with the other samples when one fails; the next run redoes only what is missing
keep-going: true
rerun-incomplete: true

# Resources of every job unless set below: runtime in minutes, memory in MB. Set your site's partition
# here (`slurm_partition: "<name>"`); without it SLURM uses its default partition.
default-resources:
  runtime: 10
  mem_mb: 1000
  cpus_per_task: 1

# Per rule, sized on the timings in benchmarks/{run}/ (all rules are single-threaded):
set-resources:
  design: {runtime: 5, mem_mb: 500}
  baseline_profile: {runtime: 5, mem_mb: 500}
  profile: {runtime: 5, mem_mb: 500}            # < 2 s per sample
  rsft_figure: {runtime: 5, mem_mb: 1000}
  profile_summary: {runtime: 10, mem_mb: 1500}  # reads every candidate, draws the overlay
  contact_table: {runtime: 10, mem_mb: 1000}    # < 1 s of compute per profile after numba's cache is warm
  conicity_summary: {runtime: 15, mem_mb: 2000}
  rail_comparison: {runtime: 10, mem_mb: 1000}
  track: {runtime: 10, mem_mb: 2000}             # 15 km at 0.25 m and the Fig. 3 PSDs
  track_run: {runtime: 15, mem_mb: 2000}         # 15 km at 200 km/h: 10-30 s, 95 MB of output
  track_run_nofig: {runtime: 15, mem_mb: 2000}   # the same run without its figure (report.profile_figures)
  track_run_objectives: {runtime: 15, mem_mb: 2000}        # a run not kept (vehicle.keep_runs) and its objectives
  track_run_objectives_nofig: {runtime: 15, mem_mb: 2000}
  track_objectives: {runtime: 10, mem_mb: 2000}  # reads the run's objective channels (2-4 s), then the CCI
  track_objectives_nofig: {runtime: 10, mem_mb: 2000}
  critical_speed: {runtime: 15, mem_mb: 1000}    # 5-30 s (400 km/h down to v_cr)
  critical_speed_nofig: {runtime: 15, mem_mb: 1000}
  rd: {runtime: 10, mem_mb: 1500}                # rigid-flexible run: 5-15 s (track modes, 10 revolutions)
  rd_nofig: {runtime: 10, mem_mb: 1500}
  objective_table: {runtime: 5, mem_mb: 1000}
  surrogates: {runtime: 10, mem_mb: 1000}        # the RBF fits (one batched leave-one-out for all objectives): ~2 s
  recommend: {runtime: 10, mem_mb: 1000}         # the weighted objective's RBF fit and PSO: a few s
  recommendations: {runtime: 5, mem_mb: 500}
  recommended_profile: {runtime: 5, mem_mb: 500}
  verification: {runtime: 5, mem_mb: 1000}
  pareto: {runtime: 10, mem_mb: 1000}
  report: {runtime: 10, mem_mb: 2000}
  # long-term wear: one job per profile worn, a track run per 0.1 mm step (10-40 s each); the Case I loops
  # took 229-270 steps for 77 000-129 000 km (README). A job your partition's time limit kills is not lost: the
  # next run's job goes on from the checkpoint of its last step (wear/<pid>/checkpoint.npz)
  wear: {runtime: 240, mem_mb: 2500}
  wear_comparison: {runtime: 10, mem_mb: 1500}
  # operating scenarios (config scenarios, rules/scenarios.smk): the same jobs in each scenario
  track_scenario: {runtime: 10, mem_mb: 2000}
  contact_table_scenario: {runtime: 10, mem_mb: 1000}
  track_run_objectives_scenario: {runtime: 15, mem_mb: 2000}
  critical_speed_scenario: {runtime: 15, mem_mb: 1000}
  rd_scenario: {runtime: 10, mem_mb: 1500}
  reference_table: {runtime: 5, mem_mb: 1000}
  surrogates_reference: {runtime: 10, mem_mb: 1000}
  recommend_reference: {runtime: 10, mem_mb: 1000}

# The per-sample jobs are small (seconds): a sample's profile and contact table form one group, and 10 such
# groups go into one SLURM job, so 80 profiles make 8 submissions instead of 160. Trade-off: if one job of a
# group fails, the whole group job fails and its other (cheap) samples are redone by the next run; use
# `--group-components sample=1` for one sample per job. Likewise the post-processing of the runs (track
# objectives with the CCI, a few seconds each) goes 10 to a job (`post`). Long simulation rules are not grouped.
groups:
  profile: sample
  contact_table: sample
  contact_table_scenario: sample
  track_objectives: post
  track_objectives_nofig: post
group-components:
  sample: 10
  post: 10
