"""config/test.yaml with some keys changed: the starting point of every workflow test's config; the locks
that the pipeline tests share across pytest-xdist's workers."""

import fcntl
import os
from contextlib import contextmanager
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]


def changed_config(changes: dict) -> dict:
    """config/test.yaml with ``changes`` applied: dotted keys (``rail.cant``) to new values."""
    cfg = yaml.safe_load((REPO / "config" / "test.yaml").read_text())
    for dotted, value in changes.items():
        node = cfg
        *path, last = dotted.split(".")
        for k in path:
            node = node[k]
        node[last] = value
    return cfg


def session_root(tmp_path_factory) -> Path:
    """The directory every pytest-xdist worker of this session shares (the base of the workers' own), or
    the session's base directory without xdist."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


@contextmanager
def session_lock(root: Path, name: str, exclusive: bool = True):
    """A lock held across this session's processes (``fcntl.flock`` on ``root/name.lock``): exclusive, or
    shared with the other shared holders."""
    with open(root / f"{name}.lock", "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def package_files_lock(root: Path, exclusive: bool = False):
    """The lock on the package's data files: shared by every pipeline run, exclusive for the tests that
    edit those files in place (tests/test_pipeline.py)."""
    return session_lock(root, "package_files", exclusive=exclusive)
