"""docs/architecture.md's floor table kept true: every module of the package stands on a floor of the table, and
imports (at the top or inside a function) only modules of lower floors or of its own package."""

import ast
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SRC = REPO / "src" / "wpfts"


def _floors() -> dict[str, int]:
    doc = (REPO / "docs" / "architecture.md").read_text()
    floors = {}
    for m in re.finditer(r"^\| (\d) \| ([^|]+) \|", doc, re.M):
        for name in re.findall(r"`([a-z_]+)/?`", m.group(2)):
            floors[name] = int(m.group(1))
    return floors


def _imported(tree) -> list[str]:
    """The top-level names under wpfts that a module imports (``wpfts.X...`` and ``from wpfts import X``)."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "wpfts":
            parts = node.module.split(".")
            out += [parts[1]] if len(parts) > 1 else [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            out += [a.name.split(".")[1] for a in node.names if a.name.startswith("wpfts.")]
    return [n for n in out if n != "__version__"]


def test_every_import_runs_down_the_floor_table():
    floors = _floors()
    assert len(floors) >= 20, floors
    unplaced, upward = set(), []
    for f in sorted(SRC.rglob("*.py")):
        rel = f.relative_to(SRC)
        top = rel.parts[0].removesuffix(".py")
        if top == "__init__":
            continue
        if top not in floors:
            unplaced.add(top)
            continue
        for name in _imported(ast.parse(f.read_text())):
            if name == top:
                continue
            if name not in floors:
                unplaced.add(name)
            elif floors[name] >= floors[top]:
                upward.append(f"{rel} (floor {floors[top]}) imports {name} (floor {floors[name]})")
    assert not unplaced, f"modules without a row in docs/architecture.md's floor table: {sorted(unplaced)}"
    assert not upward, upward


def test_the_optimisation_imports_no_simulation_package():
    """The surrogate, weights and PSO read tables and the objective registry (issue 45): nothing of the vehicle,
    the contact mechanics, the assessment of runs, the wear or the flexible model."""
    sim = {"vehicle", "contact", "assess", "wear", "flexible", "dynamics", "geometry", "track"}
    for f in (SRC / "optimise").glob("*.py"):
        assert not sim & set(_imported(ast.parse(f.read_text()))), f.name
