"""The configured rigid–flexible run of one wheel profile and its RD row — one builder for the workflow
(rule ``rd``) and the CLI (``wpfts evaluate``)."""

from __future__ import annotations

import numpy as np

from wpfts.errors import InputError
from wpfts.flexible.coupled import RDSettings, RigidFlexibleRun, radial_deviation
from wpfts.flexible.oor import read_oor
from wpfts.flexible.track import load_track
from wpfts.flexible.wheelset import DEFAULT_FILE as WHEELSET_FILE
from wpfts.flexible.wheelset import load_wheelset
from wpfts.profiles.profile import Profile
from wpfts.vehicle.run import vehicle_on_rails


def prepare_rd_run(
    wheel: Profile, track_params: dict, contact: dict, vehicle: dict, geometry: dict | None, rd: dict | None
) -> RigidFlexibleRun:
    """The rigid–flexible model of ``wheel`` (both wheels) on the configured rails (config sections as in
    the workflow: TRACK_PARAMS, contact, vehicle, geometry, rd)."""
    rd = rd or {}
    model, wrt, settings = vehicle_on_rails(wheel, track_params, contact, vehicle, geometry)
    return RigidFlexibleRun(
        model,
        wrt,
        settings,
        RDSettings.from_config(rd, vehicle),
        load_wheelset(rd["wheelset_file"] or WHEELSET_FILE),
        load_track(rd["track_file"]),
        read_oor(rd["oor_file"]),
    )


def rd_row(run: RigidFlexibleRun, log=None) -> tuple[dict, object, dict | None]:
    """Run and evaluate: (Parquet row with RD, its components, status and reason; the run; the RD details
    or None when the run ended early — then RD is NaN and the reason says why)."""
    res = run.run(log=log)
    base = {
        "rd_status": res.status,
        "rd_reason": res.reason,
        "rd_wall_time": res.wall_time,
        "rd_wheelset_modes": res.meta["wheelset_modes"],
        "rd_track_modes_vertical": res.meta["track_modes_vertical"],
        "rd_track_modes_lateral": res.meta["track_modes_lateral"],
    }
    if res.status != "ok":
        return {"RD": np.nan, **base}, res, None
    try:
        out = radial_deviation(res)
    except InputError as e:
        return {"RD": np.nan, **base, "rd_status": "incomplete", "rd_reason": str(e)}, res, None
    return {**out["row"], **base}, res, out
