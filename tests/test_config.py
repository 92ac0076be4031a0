"""One configuration path (wpfts.config): the paper's case with every default, a user's file merged over it
(weight cases replaced whole), and bad values named with their key and file."""

from pathlib import Path

import pytest
import yaml

from wpfts.config import DEFAULT_FILE, SCHEMA_FILE, load
from wpfts.errors import InputError
from wpfts.wear.evolution import WearSettings


def test_the_default_is_the_papers_case_with_the_schemas_defaults():
    cfg = load()
    own = yaml.safe_load(DEFAULT_FILE.read_text())
    schema = yaml.safe_load(SCHEMA_FILE.read_text())
    assert cfg["run"]["name"] == own["run"]["name"] and len(cfg["weights"]["cases"]) == 7
    # every top-level section of the schema is there, defaulted where config.yaml leaves it out
    assert set(schema["properties"]) <= set(cfg)
    missing = [k for k in schema["properties"] if k not in own]
    for k in missing:
        assert cfg[k] is not None


def test_a_users_file_is_merged_over_it(tmp_path):
    f = tmp_path / "my.yaml"
    f.write_text("design: {samples: 5}\nweights: {cases: {only_wear: {wt: 1, wf: 1}}}\n")
    cfg = load(f)
    base = load()
    assert cfg["design"]["samples"] == 5 and cfg["design"]["bounds"] == base["design"]["bounds"]
    assert list(cfg["weights"]["cases"]) == ["only_wear"]  # replaced whole, not merged
    assert cfg["track"] == base["track"]


@pytest.mark.parametrize("name", ["robust.yaml", "wear_compare.yaml"])
def test_the_example_configs_load_over_the_papers_case(name):
    # the overlays config/ offers (config/README.md) are valid and leave the paper's case where they do not speak
    cfg, base = load(Path(__file__).resolve().parents[1] / "config" / name), load()
    assert cfg["run"]["name"] != base["run"]["name"]  # their results go beside the default case's
    assert cfg["track"] == base["track"]
    WearSettings.from_config(cfg["wear"], cfg["contact"])  # the loop takes its wear section as it is


@pytest.mark.parametrize(
    "text,message",
    [
        ("design: {samples: many}", r"my\.yaml: design\.samples: 'many' is not of type 'integer'"),
        ("design: {sample: 4}", r"my\.yaml: design: .*'sample' was unexpected"),
        ("- a list", r"my\.yaml': holds a list"),
    ],
)
def test_bad_values_are_named(tmp_path, text, message):
    f = tmp_path / "my.yaml"
    f.write_text(text + "\n")
    with pytest.raises(InputError, match=message):
        load(f)


def test_every_cluster_job_has_its_slurm_resources():
    """A rule missing from the SLURM profile's set-resources gets the 10-minute default and is killed when
    it runs longer (the wear loop runs for hours): every rule that is not local has its entry."""
    import re

    root = Path(__file__).resolve().parents[1]
    text = "\n".join(p.read_text() for p in sorted((root / "rules").glob("*.smk")))
    blocks = re.split(r"^(?:rule|checkpoint) ", text, flags=re.M)[1:]
    rules = {b.split(":", 1)[0] for b in blocks if "localrule: True" not in b and not b.startswith("all:")}
    rules |= set(re.findall(r"^use rule \w+ as (\w+) with:", text, re.M))  # the variants (_nofig, _scenario)
    profile = yaml.safe_load((root / "profiles" / "slurm" / "profile.yaml").read_text())
    missing = rules - set(profile["set-resources"])
    assert rules and not missing, f"rules without SLURM resources: {sorted(missing)}"
    assert profile["set-resources"]["wear"]["runtime"] >= 120


def test_the_settings_objects_take_their_defaults_from_the_schema():
    """Every settings object built from a configuration reads its section by key, with no default of its own
    (a section missing a key is an error naming it), and the dataclass defaults that library callers get
    are the schema's: built from the schema's defaults, each equals its dataclass with no argument. So a
    default changed in the schema and not in the code (or back) fails here."""
    from wpfts.assess.stability import CriticalSpeedSettings
    from wpfts.config import schema_defaults
    from wpfts.errors import InputError
    from wpfts.flexible.coupled import RDSettings
    from wpfts.vehicle.run import settings_from_config
    from wpfts.vehicle.simulate import RunSettings
    from wpfts.wear.evolution import WearSettings

    d = schema_defaults()
    assert WearSettings.from_config(d["wear"], d["contact"]) == WearSettings()
    assert settings_from_config(d["contact"], d["vehicle"]) == RunSettings()
    assert RDSettings.from_config(d["rd"], d["vehicle"]) == RDSettings()
    cs = {k: v for k, v in d["critical_speed"].items()}
    assert CriticalSpeedSettings.from_config(cs) == CriticalSpeedSettings()
    for build, section, key in (
        (lambda w: WearSettings.from_config(w, d["contact"]), d["wear"], "threshold_mm"),
        (lambda c: settings_from_config(c, d["vehicle"]), d["contact"], "mu"),
        (lambda r: RDSettings.from_config(r, d["vehicle"]), d["rd"], "dt_s"),
        (CriticalSpeedSettings.from_config, d["critical_speed"], "hold_s"),
    ):
        partial = {k: v for k, v in section.items() if k != key}
        with pytest.raises(InputError, match=f"{key}: missing from the configuration"):
            build(partial)
