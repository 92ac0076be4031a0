# Parse-time set-up shared by all rules: config validation, the design of experiments, paths.
# Config reaches jobs only through `params:` (so that Snakemake's rerun triggers see it).
import re
import sys
from pathlib import Path

import pandas as pd
import yaml

from snakemake.exceptions import WorkflowError

from wpfts.config import complete as complete_config
from wpfts.config import replace_whole as replace_whole_config
from wpfts.errors import InputError
from wpfts.geometry.layout import track_params
from wpfts.inputs import check_run, check_samples
from wpfts.resume import remove_stale_parts
from wpfts.optimise.design import check_bounds, latin_hypercube_design, read_design
from wpfts.flexible.oor import DEFAULT_FILE as OOR_FILE
from wpfts.flexible.track import DEFAULT_FILE as FLEXIBLE_TRACK_FILE
from wpfts.flexible.wheelset import DEFAULT_FILE as WHEELSET_FILE
from wpfts.profiles.formats import READERS
from wpfts.vehicle.parameters import DEFAULT_FILE as VEHICLE_FILE


def replace_whole(config):
    """The mappings wpfts.config replaces whole (weights.cases) as the last --configfile that sets them has
    them, not merged over config.yaml's: Snakemake merges mappings key by key, which would keep every
    inherited entry (config/README.md)."""
    for path in workflow.overwrite_configfiles:
        try:
            own = yaml.safe_load(Path(path).read_text()) or {}
        except (OSError, yaml.YAMLError) as e:
            raise WorkflowError(f"--configfile '{path}': cannot be read ({e})")
        if isinstance(own, dict):
            replace_whole_config(config, own)


# a small config names its own weight cases and drops the paper's seven
replace_whole(config)
try:
    complete_config(
        config, "the workflow's configuration (config/config.yaml and any --configfile)"
    )
except InputError as e:
    raise WorkflowError(str(e))

RUN = config["run"]["name"]
RES = f"results/{RUN}"
LOGS = f"logs/{RUN}"
BENCH = f"benchmarks/{RUN}"


def baseline_is_file():
    """True when config baseline.profile names a file rather than a named profile."""
    return Path(config["baseline"]["profile"]).suffix.lower() in READERS


def load_design():
    """The design table (sid, alpha1, alpha2): a user's file or the seeded Latin hypercube."""
    bounds = config["design"]["bounds"]
    check_bounds(bounds, "config design.bounds")
    if config["design"]["file"]:
        return read_design(config["design"]["file"], bounds)
    return latin_hypercube_design(config["design"]["samples"], bounds, config["seeds"]["design"])


try:
    DESIGN = load_design().set_index("sid")
except InputError as e:
    raise WorkflowError(f"Bad input in the configuration: {e}")

SIDS = [int(s) for s in DESIGN.index]
# profile ids: the baseline and one per sample
PIDS = ["baseline"] + [f"s{s}" for s in SIDS]

# the wheelset on the track, as every geometry-based rule sees it (mm, as in config)
TRACK_PARAMS = track_params(config)
# the vehicle keys a run at other than the design speed depends on (critical speed): not speed or length
VEHICLE_MODEL = {
    k: config["vehicle"][k] for k in ("parameters", "dt_s", "contact_damping_kNs_per_m")
}


def rail_files(*specs):
    """The rails of `specs` that are files (a named rail is none): inputs, so an edit re-runs the rule."""
    return [str(r) for r in specs if Path(str(r)).suffix.lower() in READERS]


# The data files the jobs read, as inputs of the rules that read them: an in-place edit re-runs exactly
# what depends on it (a file named in config, or the default in src/wpfts/resources/).
DATA = {
    "vehicle": config["vehicle"]["parameters"] or str(VEHICLE_FILE),
    "rail": rail_files(config["rail"]["profile"]),
    "comparison_rails": rail_files(*config["geometry"]["comparison_rails"]),
    "wheelset": config["rd"]["wheelset_file"] or str(WHEELSET_FILE),
    "flexible_track": config["rd"]["track_file"] or str(FLEXIBLE_TRACK_FILE),
    "oor": config["rd"]["oor_file"] or str(OOR_FILE),
}


try:
    # every input checked now, naming it, rather than in a job that first removes earlier results
    check_run(config, DESIGN, DATA)
except InputError as e:
    raise WorkflowError(f"Bad input in the configuration: {e}")


if workflow.is_main_process:
    # temporary files of jobs killed in an earlier run (never results); kept while another run is active here
    for part in remove_stale_parts(RES):
        print(f"removed {part}, the temporary file of an interrupted job", file=sys.stderr)


def objective_table_for_surrogates(wildcards):
    """The surrogates' input, after a check of the sample count: evaluated while the DAG is built, so too
    few samples stop the run before its first job, and only when the optimisation is asked for."""
    try:
        check_samples(DESIGN)
    except InputError as e:
        raise WorkflowError(f"Bad input in the configuration: {e}")
    return f"{RES}/objectives/table.parquet"


# the vehicle keys a track run depends on: all but which run files are kept
VEHICLE_RUN = {k: v for k, v in config["vehicle"].items() if k != "keep_runs"}
NEVER = "(?!x)x"  # a wildcard constraint no profile id matches
# the three kinds of profile id; vehicle.keep_runs and report.profile_figures each name a set of kinds
PID_KINDS = {"baseline": "baseline", "sample": r"s\d+", "recommendation": r"rec-[A-Za-z0-9_]+-R\d+"}
KIND_SETS = {"all": set(PID_KINDS), "baseline": {"baseline", "recommendation"}, "none": set()}
KEPT = KIND_SETS[config["vehicle"]["keep_runs"]]  # run files kept; the others are never written
# figures drawn (report.profile_figures); the rules' "_nofig" variants serve the others
FIGURED = KIND_SETS[config["report"]["profile_figures"]]


def pid_pattern(kept=None, figured=None):
    """A wildcard constraint matching the profile ids whose run file is kept (True) or not (False) and whose
    figures are drawn (True) or not (False); None: either."""
    kinds = set(PID_KINDS)
    if kept is not None:
        kinds &= KEPT if kept else set(PID_KINDS) - KEPT
    if figured is not None:
        kinds &= FIGURED if figured else set(PID_KINDS) - FIGURED
    return "|".join(PID_KINDS[k] for k in sorted(kinds)) or NEVER


KEPT_RUNS = pid_pattern(kept=True)


def kept_runs(pids):
    """The run files of `pids` that rule all asks for (vehicle.keep_runs)."""
    return [pid for pid in pids if re.fullmatch(KEPT_RUNS, pid)]


def design_value(key):
    """A params function: the design variable `key` of sample {sid}, as a plain float."""

    def get(wildcards):
        return float(DESIGN.at[int(wildcards.sid), key])

    return get


# ---- the optimisation's weight cases and, after the checkpoint `recommendations`, the recommended profiles
CASES = list(config["weights"]["cases"])


def recommended(wildcards):
    """The recommendations table (after the checkpoint), indexed by rid."""
    path = checkpoints.recommendations.get().output[0]
    return pd.read_csv(path, comment="#").set_index("rid")


def recommended_alpha(key):
    def get(wildcards):
        return float(recommended(wildcards).at[wildcards.rid, key])

    return get


def verification_inputs(wildcards):
    rids = [f"rec-{r}" for r in recommended(wildcards).index]
    return {
        "recommendations": checkpoints.recommendations.get().output[0],
        "profiles": expand(f"{RES}/profiles/{{pid}}.csv", pid=rids),
        "track": expand(f"{RES}/objectives/track/{{pid}}.parquet", pid=rids),
        "cci": expand(f"{RES}/objectives/cci/{{pid}}.parquet", pid=rids),
        "stability": expand(f"{RES}/objectives/stability/{{pid}}.parquet", pid=rids),
        "rd": expand(f"{RES}/objectives/rd/{{pid}}.parquet", pid=rids),
        "tables": expand(f"{RES}/geometry/{{pid}}.h5", pid=rids),
        "wear": expand(f"{RES}/wear/{{pid}}/summary.json", pid=rids) if ALL_WORN else [],
    }


def report_inputs(wildcards):
    rids = [f"rec-{r}" for r in recommended(wildcards).index]
    return {
        "rec_profiles": expand(f"{RES}/profiles/{{pid}}.csv", pid=rids),
        "rec_tables": expand(f"{RES}/geometry/{{pid}}.h5", pid=rids),
    }


# with wear.profiles: all, every sample's long-term wear is an objective a weight case can name
ALL_WORN = config["wear"]["profiles"] == "all"


def wear_inputs(wildcards):
    """The profiles worn over the mileage (config wear.profiles): the baseline and every recommendation
    (recommended), every sample too (all)."""
    pids = ["baseline"] + [f"rec-{r}" for r in recommended(wildcards).index]
    if ALL_WORN:
        pids += PIDS[1:]
    return {
        "summaries": expand(f"{RES}/wear/{{pid}}/summary.json", pid=pids),
        "evolutions": expand(f"{RES}/wear/{{pid}}/evolution.parquet", pid=pids),
        "depths": expand(f"{RES}/wear/{{pid}}/depth.csv", pid=pids),
        "worn": expand(f"{RES}/wear/{{pid}}/worn.csv", pid=pids),
        "new": expand(f"{RES}/profiles/{{pid}}.csv", pid=pids),
    }
