"""One configuration path (wpfts.config): the paper's case with every default, a user's file merged over it
(weight cases replaced whole), and bad values named with their key and file."""

import pytest
import yaml

from wpfts.config import DEFAULT_FILE, SCHEMA_FILE, load
from wpfts.errors import InputError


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
