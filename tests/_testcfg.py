"""config/test.yaml with some keys changed: the starting point of every workflow test's config."""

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
