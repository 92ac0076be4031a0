"""Wear indices and surface fatigue of a track run (paper Eqs. 7–8).

* Tγ = |Fx γx| + |Fy γy| (N = J/m) per contact patch and sample; with ``include_spin`` also |Mz φ|
  (not in the paper's Eq. 7: off by default). The wear index is its integral over the distance run,
  split by where the patch lies on the wheel: flange region y_wheel < −26 mm (H2–C1*, ``wf``), tread region
  y_wheel ≥ −26 mm (C1*–I, ``wt``); J.
* Surface fatigue (Ekberg et al. 2002): FI = μ − 2π a b k/(3 Fn), μ = √(Fx² + Fy²)/Fn, k = 300 MPa; the
  index f_su is the distance (m) over which FI > 0 for at least one patch of the wheel.
"""

from __future__ import annotations

import numpy as np

from wpfts.errors import InputError
from wpfts.profiles.en13715 import TREAD_FLANGE_BOUNDARY_M as FLANGE_BOUNDARY

K_SHEAR = 300e6  # Pa, yield limit in cyclic shear


def interval_weights(s):
    """Trapezoidal weights (m) of samples at increasing distances s (m): the distance each sample stands for."""
    s = np.asarray(s, float)
    if s.ndim != 1 or s.size < 2 or np.any(np.diff(s) <= 0):
        raise InputError("wear: the distance must be increasing with at least two samples")
    ds = np.diff(s)
    w = np.zeros_like(s)
    w[:-1] += 0.5 * ds
    w[1:] += 0.5 * ds
    return w  # trapezoidal weights


def wear_indices(s, Fx, Fy, gx, gy, y_wheel, Mz=None, phi=None, include_spin: bool = False) -> dict:
    """(wt, wf) in J: arrays (n,) or (n, patches) of forces (N), creepages (–), contact positions on the
    wheel (m, EN 13715); NaN force entries (a patch not in contact) count as zero."""
    w = interval_weights(s)
    Fx, Fy, gx, gy, yw = (
        np.atleast_2d(np.asarray(v, float).T).T if np.ndim(v) == 1 else np.asarray(v, float)
        for v in (Fx, Fy, gx, gy, y_wheel)
    )
    if not (Fx.shape == Fy.shape == gx.shape == gy.shape == yw.shape and Fx.shape[0] == w.size):
        raise InputError("wear: forces, creepages and contact positions must have the same shape (n, patches)")
    tg = np.abs(Fx * gx) + np.abs(Fy * gy)
    if include_spin:
        if Mz is None or phi is None:
            raise InputError("wear: include_spin needs Mz and phi")
        tg = tg + np.abs(np.asarray(Mz, float).reshape(tg.shape) * np.asarray(phi, float).reshape(tg.shape))
    tg = np.nan_to_num(tg)
    flange = yw < FLANGE_BOUNDARY
    return {
        "wt": float(np.sum(np.where(~flange, tg, 0.0).sum(axis=1) * w)),
        "wf": float(np.sum(np.where(flange, tg, 0.0).sum(axis=1) * w)),
    }


def fatigue_index(Fx, Fy, Fn, a, b, k: float = K_SHEAR) -> np.ndarray:
    """FI_surf = μ − 2πabk/(3Fn) per patch (NaN where Fn <= 0)."""
    Fx, Fy, Fn, a, b = (np.asarray(v, float) for v in (Fx, Fy, Fn, a, b))
    with np.errstate(divide="ignore", invalid="ignore"):
        fi = np.hypot(Fx, Fy) / Fn - 2 * np.pi * a * b * k / (3 * Fn)
    return np.where(Fn > 0, fi, np.nan)


def surface_fatigue(s, Fx, Fy, Fn, a, b, k: float = K_SHEAR) -> float:
    """f_su (m): distance over which FI > 0 for at least one patch (paper Eq. 8), trapezoidal in distance."""
    w = interval_weights(s)
    fi = (
        np.atleast_2d(fatigue_index(Fx, Fy, Fn, a, b, k).T).T
        if np.ndim(Fx) == 1
        else fatigue_index(Fx, Fy, Fn, a, b, k)
    )
    on = np.any(np.nan_to_num(fi, nan=-1.0) > 0, axis=1)
    return float(np.sum(w[on]))
