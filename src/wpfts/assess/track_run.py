"""The eight track-run objectives of one profile (paper Sect. 3.2.1.1) from a stored run.

wt, wf (Eq. 7, first wheelset, tread/flange split at −26 mm), fsu (Eq. 8), Q, H, fde, eta (Eq. 9, EN 14363
processing) and Nmv (Eq. 10, EN 12299, the worst of the three floor positions), with their units, the
limit values and pass/fail flags; and the lateral displacement distribution of the first wheelset (for the
MBS-based CCI). The run is a file written by :func:`wpfts.vehicle.simulate.write_run`.

Conventions of the run (``docs/model.md`` §15): contact arrays (sample, wheelset, side [right, left],
patch); a patch that is not in contact has N = 0 and all its fields 0. Q, Y are the wheel's forces on the
rail (Q + down, Y + right, track frame); per wheel they are the sums over its patches.
"""

from __future__ import annotations

import numpy as np

from wpfts.assess.cci import displacement_density
from wpfts.assess.comfort import BLOCK_S, block_rms, weighted
from wpfts.assess.safety import (
    instability_limit,
    lowpass,
    running_instability,
    safety_limits,
    safety_objectives,
    sliding_mean,
)
from wpfts.assess.wear import FLANGE_BOUNDARY, surface_fatigue, wear_indices
from wpfts.errors import InputError
from wpfts.objectives import objectives
from wpfts.vehicle.simulate import StoredRun

CONTACT = ("N", "Fx", "Fy", "Mz", "xi", "eta", "spin", "s_wheel", "a", "b", "Q", "Y")
REQUIRED = ("time/t", "time/s", "wheelsets/y_rel", "floor/ax", "floor/ay", "floor/az") + tuple(
    f"contact/{c}" for c in CONTACT
)
#: the objectives :func:`track_row` computes (the registry's, :mod:`wpfts.objectives`), and the row's units
OBJECTIVES = tuple(o.name for o in objectives() if o.source == f"{__name__}:track_row")
UNITS = {
    **{o.name: o.unit for o in objectives() if o.name in OBJECTIVES},
    "wt_spin": "J",
    "wf_spin": "J",
    "Nmv_bogie1": "1",
    "Nmv_centre": "1",
    "Nmv_bogie2": "1",
    "Q0": "N",
    "Q_limit": "N",
    "H_limit": "N",
    "fde_limit": "1",
    "eta_limit": "1",
    "y1_rms": "m",
    "y1_max": "m",
    "distance": "m",
    "duration": "s",
    "run_dt_s": "s",
}
#: EN 12299 floor positions, in the order of the run's floor channels
POSITIONS = ("bogie1", "centre", "bogie2")


def _check(run: StoredRun, name: str, fs: float) -> None:
    missing = [r for r in REQUIRED if r not in run.data]
    if missing:
        raise InputError(f"track run '{name}': missing channel(s) {', '.join(missing)}")
    n = run["time/t"].size
    if run["floor/ay"].shape[1] != len(POSITIONS):
        raise InputError(
            f"track run '{name}': {run['floor/ay'].shape[1]} floor positions, expected "
            f"{len(POSITIONS)} ({', '.join(POSITIONS)})"
        )
    if n / fs < BLOCK_S:
        raise InputError(f"track run '{name}': {n / fs:.2f} s long, shorter than one {BLOCK_S:g} s EN 12299 block")


def _first_wheelset(run: StoredRun, name: str):
    """(s of wheelset 1 (m), output rate (Hz), its contact fields (n, side, patch), in-contact mask)."""
    fs = float(run.attrs.get("output_hz", 0.0))
    if not fs > 0:
        raise InputError(f"track run '{name}': no output rate (attribute output_hz)")
    _check(run, name, fs)
    # slice, then widen: the float32 channels of the first wheelset only, not all four's (the same numbers)
    c = {k: np.asarray(run[f"contact/{k}"][:, 0], float) for k in CONTACT}
    x0 = run.attrs["body_x"][run.attrs["wheelset_bodies"][0]] if "body_x" in run.attrs else 0.0
    return np.asarray(run["time/s"], float) + float(x0), fs, c, c["N"] > 0


def _floor_rms(run: StoredRun, fs: float) -> dict:
    """5 s RMS values of the weighted floor accelerations: {(position, 'ax'|'ay'|'az'): array} (Wd, Wd, Wb)."""
    rms = {}
    for k, wname in (("ax", "Wd"), ("ay", "Wd"), ("az", "Wb")):
        a = np.asarray(run[f"floor/{k}"], float)
        for j, p in enumerate(POSITIONS):
            rms[(p, k)] = block_rms(weighted(a[:, j], fs, wname), fs)
    return rms


def prepared(run: StoredRun, name: str = "run") -> tuple:
    """What :func:`track_objectives` and :func:`run_series` both start from — the first wheelset's
    position, the output rate, its contact fields and in-contact mask, and the floor's 5 s RMS values —
    computed once when a caller needs both."""
    s, fs, c, on = _first_wheelset(run, name)
    return s, fs, c, on, _floor_rms(run, fs)


def track_objectives(
    run: StoredRun, static_wheel_load: float, name: str = "run", include_spin: bool = False, pre: tuple | None = None
) -> dict:
    """The objectives, limits and flags of a completed run (SI units, :data:`UNITS`).

    ``static_wheel_load``: Q0 (N) of the vehicle, for the EN 14363 limits. With ``include_spin`` the wear
    objectives include the spin work |Mz φ| (the paper's Eq. 7 does not; the columns ``wt_spin``,
    ``wf_spin`` always carry the variant with spin). ``pre``: :func:`prepared` of this run, if the caller
    has it.
    """
    s, fs, c, on, rms = prepared(run, name) if pre is None else pre
    n = on.shape[0]

    def patches(v):  # (n, side, patch) -> (n, 4), absent patches NaN (they count as zero)
        return np.where(on, v, np.nan).reshape(n, -1)

    yw = np.nan_to_num(patches(c["s_wheel"]))
    creep = [patches(c[k]) for k in ("Fx", "Fy", "xi", "eta")]
    w = wear_indices(s, *creep, yw)
    ws = wear_indices(s, *creep, yw, patches(c["Mz"]), patches(c["spin"]), include_spin=True)
    fsu = surface_fatigue(s, *(np.nan_to_num(patches(c[k])) for k in ("Fx", "Fy", "N", "a", "b")))

    Q, Y = c["Q"].sum(-1), c["Y"].sum(-1)  # (n, side [right, left]) per wheel
    Qb = np.asarray(run["contact/Q"][:, :2], float).sum(-1)  # the first bogie's wheelsets 1, 2: (n, 2, side)
    saf = safety_objectives(s, fs, Q[:, 1], Q[:, 0], Y[:, 1], Y[:, 0], Qb[:, :, 1].T, Qb[:, :, 0].T)
    lim = safety_limits(static_wheel_load)

    nmv = {
        p: float(6.0 * np.sqrt(sum(np.percentile(rms[(p, k)], 95) ** 2 for k in ("ax", "ay", "az")))) for p in POSITIONS
    }
    y1 = np.asarray(run["wheelsets/y_rel"][:, 0], float)
    wear = ws if include_spin else w
    out = {
        "wt": wear["wt"],
        "wf": wear["wf"],
        "fsu": fsu,
        **saf,
        "Nmv": max(nmv.values()),
        "wt_spin": ws["wt"],
        "wf_spin": ws["wf"],
        **{f"Nmv_{p}": v for p, v in nmv.items()},
        "Q0": float(static_wheel_load),
        **{f"{k}_limit": float(v) for k, v in lim.items()},
        **{f"{k}_ok": bool(saf[k] < lim[k]) for k in lim},
        "y1_rms": float(np.sqrt(np.mean(y1**2))),
        "y1_max": float(np.max(np.abs(y1))),
        "distance": float(s[-1] - s[0]),
        "duration": float(run["time/t"][-1] - run["time/t"][0]),
    }
    out["safety_ok"] = all(out[f"{k}_ok"] for k in lim)
    return out


def track_row(
    run: StoredRun, static_wheel_load: float, *, include_spin: bool = False, name: str = "run", pre: tuple | None = None
) -> dict:
    """One profile's row of track-run results, as the objective table holds it: the run's ``status`` and
    ``reason`` (its attributes), its creep forces' ``creep_step_p999`` and :func:`track_objectives` — every
    column of :data:`UNITS` NaN when the run did not complete (derailed, diverged), never a number from part
    of a run. The workflow's rule ``track_objectives`` and ``wpfts evaluate`` both build their row here."""
    status, reason = str(run.attrs.get("status", "ok")), str(run.attrs.get("reason", ""))
    # how near the run's step came to the creep forces' step limit (wpfts.vehicle.step_limit; > 1: the result
    # depends on the step), NaN for a run file written before 2026-12-21
    row = {
        "status": status,
        "reason": reason,
        "creep_step_p999": float(run.attrs.get("creep_step_p999", np.nan)),
        "run_dt_s": float(run.attrs.get("dt", np.nan)),  # below vehicle.dt_s: the step guard refined the run
    }
    if status == "ok":
        row.update(track_objectives(run, static_wheel_load, name=name, include_spin=include_spin, pre=pre))
    else:
        row.update({k: np.nan for k in UNITS})
    return row


def displacement_distribution(run: StoredRun, bin_mm: float = 0.1, extent_mm: float = 20.0):
    """(bin centres mm, density 1/mm, number of samples) of the first wheelset's lateral displacement."""
    if "wheelsets/y_rel" not in run.data:
        raise InputError("track run: missing channel wheelsets/y_rel")
    y = np.asarray(run["wheelsets/y_rel"][:, 0], float) * 1e3
    centres, dens = displacement_density(y, bin_mm, extent_mm)
    return centres, dens, y.size


def run_series(run: StoredRun, name: str = "run", pre: tuple | None = None) -> dict:
    """The processed signals behind the objectives, for figures: position of wheelset 1 (m), its Tγ on
    tread and flange (N), the 2 m sliding means (every 0.5 m, centres ``s2m``) of Y/Q per wheel and of ΣY
    (N), and the weighted floor accelerations' 5 s RMS values (per position and direction). ``pre``:
    :func:`prepared` of this run, if the caller has it."""
    s, fs, c, on, rms = prepared(run, name) if pre is None else pre
    tg = np.where(on, np.abs(c["Fx"] * c["xi"]) + np.abs(c["Fy"] * c["eta"]), 0.0)
    flange = c["s_wheel"] < FLANGE_BOUNDARY
    Q, Y = lowpass(c["Q"].sum(-1).T, fs), lowpass(c["Y"].sum(-1).T, fs)
    s2m, yq_r = sliding_mean(Y[0] / Q[0], s)
    return {
        "s": s,
        "tg_tread": np.where(flange, 0.0, tg).sum(axis=(1, 2)),
        "tg_flange": np.where(flange, tg, 0.0).sum(axis=(1, 2)),
        "s2m": s2m,
        "yq_right": yq_r,
        "yq_left": sliding_mean(Y[1] / Q[1], s)[1],
        "H": sliding_mean(Y[0] + Y[1], s)[1],
        "rms": rms,
        "fs": fs,
    }


def run_instability(run: StoredRun, static_wheel_load: float) -> dict:
    """EN 14363 running instability of a run (:func:`wpfts.assess.safety.running_instability`) for every
    wheelset; the worst: ``{"sumY_rms_kN", "sumY_f0_Hz", "sumY_wheelset"(1-based), "sumY_rms_limit_kN"}``."""
    fs = float(run.attrs.get("output_hz", 0.0))
    if not fs > 0:
        raise InputError("track run: no output rate (attribute output_hz)")
    sum_y = np.asarray(run["contact/Y"], float).sum(axis=(2, 3))  # (n, wheelset)
    s = np.asarray(run["time/s"], float)
    each = [running_instability(s, fs, sum_y[:, w]) for w in range(sum_y.shape[1])]
    w = int(np.argmax([e["sumY_rms"] for e in each]))
    return {
        "sumY_rms_kN": each[w]["sumY_rms"] * 1e-3,
        "sumY_f0_Hz": each[w]["f0"],
        "sumY_wheelset": w + 1,
        "sumY_rms_limit_kN": instability_limit(static_wheel_load) * 1e-3,
    }
