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
from wpfts.objectives import stability_limit_kmh
from wpfts.inputs import check_run, check_samples
from wpfts.resume import remove_stale_parts
from wpfts.scenarios import same_jobs, scenario_config, scenarios_of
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

# ---- the params of the per-profile simulation rules, from a config: the base's, and each scenario's
# (rules/scenarios.smk), built by the same functions


def vehicle_model(cfg):
    """The vehicle keys a run at other than the design speed depends on (critical speed): not speed or length."""
    return {k: cfg["vehicle"][k] for k in ("parameters", "dt_s", "contact_damping_kNs_per_m")}


def track_rule_params(cfg):
    """Rule track's: the layout and the synthesised irregularities."""
    tc, irr = cfg["track"], cfg["track"]["irregularities"]
    return dict(
        curves=tc["curves"],
        straight_m=tc["straight_m"],
        transitions=tc["transitions"],
        directions=tc["directions"],
        spectrum=irr["spectrum"],
        step_m=irr["step_m"],
        wavelengths_m=irr["wavelengths_m"],
        seed=cfg["seeds"]["irregularities"],
    )


def contact_table_params(cfg):
    g = cfg["geometry"]
    return dict(
        track=track_params(cfg), range_mm=g["range_mm"], step_mm=g["step_mm"], roll=g["roll"]
    )


def track_run_params(cfg):
    """The track run's: all vehicle keys but which run files are kept."""
    return dict(
        track=track_params(cfg),
        track_cfg=cfg["track"],
        contact=cfg["contact"],
        vehicle={k: v for k, v in cfg["vehicle"].items() if k != "keep_runs"},
        geometry=cfg["geometry"],
    )


def track_objectives_params(cfg):
    return dict(
        vehicle_file=cfg["vehicle"]["parameters"],
        include_spin=cfg["objectives"]["wear_include_spin"],
        cci=cfg["cci"],
        rail=f"{cfg['rail']['profile']} {cfg['rail']['cant']}",
    )


def critical_speed_params(cfg):
    return dict(
        track=track_params(cfg),
        contact=cfg["contact"],
        vehicle=vehicle_model(cfg),
        geometry=cfg["geometry"],
        critical_speed=cfg["critical_speed"],
    )


def rd_params(cfg):
    return dict(
        track=track_params(cfg),
        contact=cfg["contact"],
        vehicle={**vehicle_model(cfg), "speed_kmh": cfg["vehicle"]["speed_kmh"]},
        geometry=cfg["geometry"],
        rd=cfg["rd"],
    )


# the wheelset on the track, as every geometry-based rule sees it (mm, as in config)
TRACK_PARAMS = track_params(config)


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
    # the operating scenarios (config scenarios; [] for the paper's single one), each checked, its rail read
    SCENARIOS = scenarios_of(config)
    SCENARIO_CFG = {sc.name: scenario_config(config, sc) for sc in SCENARIOS}
except InputError as e:
    raise WorkflowError(f"Bad input in the configuration: {e}")


def scenario_res(kind, scn):
    """Where scenario `scn`'s jobs of `kind` (wpfts.scenarios.DEPENDS) write: the base's own results when
    the scenario changes none of the keys they read (they are the same jobs), else its own directory.
    """
    if same_jobs(config, SCENARIO_CFG[scn], kind):
        return RES
    return f"{RES}/scenarios/{scn}"


def of_scenario(params_of):
    """The params `params_of(cfg)` of the job's scenario {scn}, each a function of the wildcards."""
    return {k: (lambda w, k=k: params_of(SCENARIO_CFG[w.scn])[k]) for k in params_of(config)}


def scenario_rail_files(w):
    """The rail files of scenario {scn} (inputs: an edit re-runs its jobs)."""
    return rail_files(SCENARIO_CFG[w.scn]["rail"]["profile"])


def scenario_file(kind, path):
    """An input function: `path` (under the results, with {pid}) where scenario {scn}'s jobs of `kind` write."""
    return lambda w: f"{scenario_res(kind, w.scn)}/{path}".format(**w)


def per_scenario_inputs(pids, wear=False):
    """The objective rows of `pids` in every scenario, named `<part>@<scenario>` (the base's without
    scenarios: track, cci, stability, rd), and the base's long-term wear with `wear`."""
    kinds = {"track": "run", "cci": "run", "stability": "stability", "rd": "rd"}
    if not SCENARIOS:
        out = {part: expand(f"{RES}/objectives/{part}/{{pid}}.parquet", pid=pids) for part in kinds}
    else:
        out = {
            f"{part}@{sc.name}": expand(
                f"{scenario_res(kind, sc.name)}/objectives/{part}/{{pid}}.parquet",
                pid=pids,
            )
            for sc in SCENARIOS
            for part, kind in kinds.items()
        }
    out["wear"] = expand(f"{RES}/wear/{{pid}}/summary.json", pid=pids) if wear else []
    return out


# what the objective table's and the verification's scripts need to join the scenarios (none without)
SCENARIO_PARAMS = (
    {
        "scenarios": [{"name": sc.name, "weight": sc.weight} for sc in SCENARIOS],
        "aggregate": config["weights"]["aggregate"],
    }
    if SCENARIOS
    else {}
)

# the running-stability limit (profiles.vcr_margin x each scenario's speed, km/h; "" the base) the objective
# table and the verification hold v_cr to; none (and no param) when the margin is null
STABILITY_PARAMS = (
    {}
    if stability_limit_kmh(config) is None
    else {
        "vcr_limits": {
            name: stability_limit_kmh(c)
            for name, c in (SCENARIO_CFG.items() if SCENARIOS else [("", config)])
        }
    }
)

# what the recommend rule needs to minimise the method's objective over the scenarios (none without)
OBJECTIVE_PARAMS = (
    {
        "scenarios": SCENARIO_PARAMS["scenarios"],
        "weights": {k: config["weights"][k] for k in ("aggregate", "scenario_objective")},
    }
    if SCENARIOS
    else {}
)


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
        **per_scenario_inputs(rids, wear=ALL_WORN),
        "tables": expand(f"{RES}/geometry/{{pid}}.h5", pid=rids),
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
