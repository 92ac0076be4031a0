"""The package as a user installs it (``pip install .``, not editable): its resources (the default
configuration and schema, vehicle, track, wheelset and OOR data) ship inside it, so the CLI works from any
directory."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """``pip install --no-deps .`` into a fresh directory (pip builds the wheel in its own build environment);
    the dependencies are this environment's."""
    target = tmp_path_factory.mktemp("site")
    r = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(target), str(REPO)],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr
    return target


def _run(installed, cwd, *args):
    env = {**os.environ, "PYTHONPATH": str(installed)}
    return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=900)


def test_the_installed_package_carries_its_resources(installed, tmp_path):
    code = (
        "import json, wpfts, wpfts.config as c, wpfts.files as f\n"
        "cfg = c.load()\n"
        "print(json.dumps({'file': wpfts.__file__, 'resources': str(f.RESOURCES), 'run': cfg['run']['name'],"
        " 'cases': len(cfg['weights']['cases'])}))"
    )
    r = _run(installed, tmp_path, "-c", code)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert Path(out["file"]).is_relative_to(installed)  # the installed copy, not the repository's
    assert Path(out["resources"]).is_relative_to(installed)
    for name in ("config/config.yaml", "config/schema.yaml", "vehicle/manchester_vehicle1.yaml",
                 "wheelset/passenger_wheelset.yaml", "track/ballasted_track.yaml", "oor/initial_oor.csv"):  # fmt: skip
        assert (Path(out["resources"]) / name).is_file(), name
    assert out["cases"] == 7  # the paper's seven weight cases


def test_evaluate_from_an_empty_directory(installed, tmp_path):
    # the test config (short track, few revolutions) merged over the packaged paper's case
    shutil.copy(REPO / "config" / "test.yaml", tmp_path / "small.yaml")
    args = ("-m", "wpfts.cli", "evaluate", "--wheel", "S1002", "--rail", "60E2", "--config", "small.yaml")
    r = _run(installed, tmp_path, *args, "--out", "o.json")
    assert r.returncode == 0, r.stderr[-3000:]
    out = json.loads((tmp_path / "o.json").read_text())
    assert out["status"] == "ok" and len(out["objectives"]) == 11
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o.json", "small.yaml"]  # nothing else written here
