"""The wear loop's checkpoint: what a loop that was stopped (killed, out of cluster time, or finished at a
shorter mileage) needs to go on exactly where it stopped.

``checkpoint.npz`` in the loop's output directory, written atomically after every step: the current and the
saved profiles at full precision, the cumulative depth, the rows, the mileage and the step, the stops of the
run (its saved mileages and its total) and a fingerprint of everything else the results depend on: the
package's source files and shipped data tables (creep and slip tables), the wheel, the loop's physical
settings (threshold, wheels, smoothing, sampling, wear law) and the configuration of the runs (track,
irregularities, contact, vehicle, geometry, CCI). A loop
whose fingerprint matches goes on from the checkpoint; its mileage may grow (``--km 150000`` after a
50 000 km run) as long as every stop the checkpoint's run made up to its mileage is a stop of the new run
and no other: the stops cap the steps, so the continued loop is then the same as one run from 0 km, bit for
bit. Anything else starts from 0 km, and the caller says why.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path

import numpy as np

from wpfts._numba_cache import source_hash
from wpfts.files import atomic_path
from wpfts.profiles.profile import Profile
from wpfts.wear.evolution import WearHistory, WearSettings

NAME = "checkpoint.npz"
#: the settings that only say how far the loop goes, not what a step does
_EXTENT = ("total_km", "save_km", "max_steps")


def file_hashes(*paths) -> dict:
    """sha256 of the input files among ``paths`` (names of built-in data are not files)."""
    return {
        str(p): hashlib.sha256(Path(p).read_bytes()).hexdigest()
        for p in paths
        if isinstance(p, (str, Path)) and Path(p).is_file()
    }


def _jsonable(x):
    """JSON for what ``json`` cannot write: numpy scalars as numbers, arrays by their hash, dataclasses by fields."""
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return hashlib.sha256(np.ascontiguousarray(x).tobytes()).hexdigest()
    if dataclasses.is_dataclass(x):
        return {f.name: getattr(x, f.name) for f in dataclasses.fields(x)}
    return str(x)


def fingerprint(wheel: Profile, settings: WearSettings, **inputs) -> str:
    """The hash of what a loop's steps depend on: sources and shipped data tables, ``wheel``, the physical
    ``settings`` and the ``inputs`` of its runs (dicts, arrays and dataclasses such as the irregularities)."""
    physics = {k: v for k, v in dataclasses.asdict(settings).items() if k not in _EXTENT}
    package = Path(__file__).resolve().parents[1]
    tables = hashlib.sha256()  # the generated tables the loop reads (creep and slip tables): a rebuilt one counts
    for f in sorted(package.glob("*/data/*.npz")):
        tables.update(f.relative_to(package).as_posix().encode() + b"\0" + f.read_bytes())
    doc = {
        "sources": source_hash(package, compiled_only=False, length=64),
        "tables": tables.hexdigest(),
        "wheel": [wheel.y, wheel.z],
        "settings": physics,
        "inputs": inputs,
    }
    return hashlib.sha256(json.dumps(doc, sort_keys=True, default=_jsonable).encode()).hexdigest()


def stops(settings: WearSettings) -> list[float]:
    """The mileages at which the loop's steps end by rule (saved mileages and the total)."""
    return sorted(set(float(k) for k in settings.save_km) | {float(settings.total_km)})


def save_checkpoint(path: str | Path, hist: WearHistory, key: str, settings: WearSettings) -> None:
    """Write ``hist`` (after a step, or at the end) as the checkpoint ``path``."""
    arrays = {"sigma": hist.sigma, "depth": hist.depth, "final_y": hist.final.y, "final_z": hist.final.z}
    saved = []
    for i, (km, p) in enumerate(sorted(hist.saved.items())):
        arrays[f"saved{i}_y"], arrays[f"saved{i}_z"] = p.y, p.z
        saved.append({"km": km, "name": p.name, "source": p.source})
    meta = {
        "fingerprint": key,
        "stops": stops(settings),
        "km": hist.km,
        "step": hist.step,
        "status": hist.status,
        "reason": hist.reason,
        "wall_time": hist.wall_time,
        "final": {"name": hist.final.name, "source": hist.final.source},
        "saved": saved,
        "rows": hist.rows,
    }
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            np.savez(f, meta=np.array(json.dumps(meta, default=_jsonable)), **arrays)


def load_checkpoint(path: str | Path, key: str, settings: WearSettings) -> tuple[WearHistory | None, str]:
    """The history to go on from, or None, with why (for the log)."""
    path = Path(path)
    if not path.exists():
        return None, f"no checkpoint in {path.parent}"
    try:
        with np.load(path) as f:
            meta = json.loads(str(f["meta"]))
            arrays = {k: f[k] for k in f.files if k != "meta"}
    except (OSError, ValueError, KeyError) as e:
        return None, f"{path} is not a readable checkpoint ({e})"
    if not isinstance(meta, dict) or meta.get("fingerprint") != key:  # the same fingerprint: the same code wrote it
        return None, f"{path} is from another wheel, configuration or version of the code"
    km = float(meta["km"])
    if km > settings.total_km + 1e-9:
        return None, f"{path} is at {km:.0f} km, beyond wear.total_km = {settings.total_km:.0f}"
    old = [s for s in meta["stops"] if s <= km + 1e-6]
    new = [s for s in stops(settings) if s <= km + 1e-6]
    if len(old) != len(new) or not np.allclose(old, new, rtol=0, atol=1e-6):
        return None, f"{path} stopped its steps at {old} km, this loop would at {new} km"
    final = Profile(arrays["final_y"], arrays["final_z"], **meta["final"])
    saved = {
        int(s["km"]): Profile(arrays[f"saved{i}_y"], arrays[f"saved{i}_z"], s["name"], s["source"])
        for i, s in enumerate(meta["saved"])
    }
    hist = WearHistory(
        rows=meta["rows"],
        saved=saved,
        sigma=arrays["sigma"],
        depth=arrays["depth"],
        final=final,
        status=meta["status"],
        reason=meta["reason"],
        wall_time=float(meta["wall_time"]),
        km=km,
        step=int(meta["step"]),
    )
    return hist, f"going on from {path} at {km:.0f} km (step {hist.step})"
