"""The objective table (Module II's output): one row per profile — the baseline (sid −1) and every sample —
with the design variables, the objectives, their feasibility flags and the status of the sample."""

from __future__ import annotations

import numpy as np
import pandas as pd

import wpfts.objectives as registry
from wpfts.assess.track_run import UNITS as TRACK_UNITS
from wpfts.errors import InputError

DIMENSIONS = ("Sh_mm", "Sd_mm", "qR_mm")
#: the paper's eleven in its order (Eq. 22) and the others (the simulated long-term wear of every sample,
#: ``wear.profiles: all``), from the registry :mod:`wpfts.objectives`; those not computed are left out
OBJECTIVE_ORDER = registry.names(paper=True)
EXTRA_OBJECTIVES = registry.names(paper=False)
#: wear-loop statuses of a completed loop: to the mileage, or to its reprofiling (``wear.stop_at_reprofiling``)
WEAR_DONE = ("ok", "reprofiled")
UNITS = {
    "alpha1": "1",
    "alpha2": "1",
    "wear_km": "km",
    "CCI_gauss": "1/mm",
    "vcr_lin": "km/h",
    "vcr_limit": "km/h",
    "vcr_reserve": "km/h",
    "Sh_mm": "mm",
    "Sd_mm": "mm",
    "qR_mm": "mm",
    "creep_step_p999": "1",
    **{k: TRACK_UNITS[k] for k in ("wt_spin", "wf_spin", "Nmv_bogie1", "Nmv_centre", "Nmv_bogie2")},
}


def _pid_to_sid(pid: str) -> int:
    return -1 if pid == "baseline" else int(pid[1:])


def with_stability_limit(rows: pd.DataFrame, limit_kmh: float | None) -> pd.DataFrame:
    """``rows`` (with ``vcr``) with the running-stability limit (config ``profiles.vcr_margin`` × the operating
    speed): ``vcr_limit``, the reserve ``vcr_reserve`` = vcr − vcr_limit (km/h) and ``stability_ok`` (reserve
    ≥ 0; False where v_cr was not computed). ``limit_kmh`` None: ``rows`` as they are."""
    if limit_kmh is None:
        return rows
    if "vcr" not in rows.columns:
        raise InputError("stability limit (profiles.vcr_margin): the rows have no critical speed vcr")
    out = rows.copy()
    out["vcr_limit"] = float(limit_kmh)
    out["vcr_reserve"] = out["vcr"].astype(float) - float(limit_kmh)
    out["stability_ok"] = (out["vcr_reserve"] >= 0.0).fillna(False).astype(bool)
    return out


def objective_table(
    profiles: pd.DataFrame, parts: dict[str, pd.DataFrame], vcr_limit_kmh: float | None = None
) -> pd.DataFrame:
    """Join the profile summary (sid, alpha1, alpha2, en15313_ok) with the per-profile objective rows
    (``parts``: name → DataFrame with a ``pid`` column). ``status`` is 'ok' when every part completed, else
    the first failure with its reason (a sample outside the limits is computed and stays 'ok': the
    surrogate uses it); ``feasible`` = EN 15313 dimensions and EN 14363 limits met, and with ``vcr_limit_kmh``
    (:func:`with_stability_limit`) the critical speed at or above it."""
    need = {"sid", "alpha1", "alpha2", "en15313_ok"}
    if not need <= set(profiles.columns):
        raise InputError(f"profile summary: missing column(s) {sorted(need - set(profiles.columns))}")
    t = profiles[["sid", "alpha1", "alpha2", *[c for c in DIMENSIONS if c in profiles.columns], "en15313_ok"]].copy()
    for name, df in parts.items():
        if "pid" not in df.columns:
            raise InputError(f"objective part '{name}': no pid column")
        d = df.copy()
        d["sid"] = [_pid_to_sid(p) for p in d.pop("pid")]
        missing = sorted(set(t.sid) - set(d.sid))
        if missing:
            raise InputError(f"objective part '{name}': no row for sample(s) {missing}")
        t = t.merge(d, on="sid", how="left", validate="one_to_one")
    status = []
    for _, r in t.iterrows():
        s = "ok"
        if "status" in t.columns and r["status"] != "ok":
            s = f"track run {r['status']}: {r.get('reason', '')}"
        elif "vcr_status" in t.columns and r["vcr_status"] in ("derailed", "diverged"):
            s = f"critical-speed run {r['vcr_status']}: {r.get('vcr_reason', '')}"
        elif "rd_status" in t.columns and r["rd_status"] != "ok":
            s = f"rigid–flexible run {r['rd_status']}: {r.get('rd_reason', '')}"
        elif "wear_status" in t.columns and r["wear_status"] not in WEAR_DONE:
            s = f"wear loop {r['wear_status']}: {r.get('wear_reason', '')}"
        status.append(s)
    t = t.drop(columns=[c for c in ("status", "reason") if c in t.columns])
    t.insert(3, "status", status)
    t = with_stability_limit(t, vcr_limit_kmh)
    safety = t["safety_ok"].fillna(False).astype(bool) if "safety_ok" in t.columns else True
    stable = t["stability_ok"] if "stability_ok" in t.columns else True
    t.insert(4, "feasible", t["en15313_ok"].astype(bool) & safety & stable)
    objs = [c for c in registry.names() if c in t.columns]
    # a profile whose run ended early has no objectives: its status says why, never beside a number
    t.loc[t["status"] != "ok", objs] = np.nan
    rest = [c for c in t.columns if c not in objs and c not in ("sid", "alpha1", "alpha2", "status", "feasible")]
    t = t[["sid", "alpha1", "alpha2", "status", "feasible", *objs, *rest]].sort_values("sid")
    return t.reset_index(drop=True)


def missing_objectives(table: pd.DataFrame) -> list[str]:
    """The objectives of the paper not (yet) in the table."""
    return [c for c in registry.names(paper=True) if c not in table.columns]


def table_units(table: pd.DataFrame, extra: dict[str, str] | None = None) -> dict[str, str]:
    u = {**UNITS, **(extra or {}), **registry.units()}
    # a scenario's column (<column>@<scenario>) has its column's unit
    return {c: u[c.split("@")[0]] for c in table.columns if c in u or c.split("@")[0] in u}


__all__ = ["objective_table", "missing_objectives", "table_units", "OBJECTIVE_ORDER", "EXTRA_OBJECTIVES"]
