"""Wheel out-of-roundness (OOR): radial deviation Δr(θ) around the circumference of the right and left wheels.

File format (CSV, ``#`` comment lines allowed): columns ``theta_deg`` (0 ≤ θ < 360, increasing, uniform or
not), ``right_mm`` and ``left_mm`` (radial deviation, + = larger radius). The curve is periodic; it is
resampled onto the model's uniform angular grid by periodic linear interpolation and its mean is removed
(a constant radius change is not out-of-roundness).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wpfts.errors import InputError
from wpfts.files import RESOURCES

DEFAULT_FILE = RESOURCES / "oor" / "initial_oor.csv"


@dataclass(frozen=True)
class OOR:
    theta: np.ndarray  # rad, uniform from 0
    dr: np.ndarray  # (2, n) m: right, left
    source: str

    def resampled(self, n: int) -> np.ndarray:
        """(2, n) radial deviation on θ_j = 2π j / n."""
        th = 2 * np.pi * np.arange(n) / n
        return np.vstack([np.interp(th, self.theta, d, period=2 * np.pi) for d in self.dr])


def read_oor(path: str | Path | None = None) -> OOR:
    path = Path(path) if path else DEFAULT_FILE
    try:
        lines = [ln for ln in path.read_text().splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
        head = [h.strip() for h in lines[0].split(",")]
        data = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
        cols = {h: data[:, i] for i, h in enumerate(head)}
        th, right, left = cols["theta_deg"], cols["right_mm"], cols["left_mm"]
    except (OSError, IndexError, KeyError, ValueError) as e:
        raise InputError(f"OOR file '{path}': needs CSV columns theta_deg, right_mm, left_mm ({e!r})") from e
    if th.size < 8 or not np.all(np.isfinite(data)):
        raise InputError(f"OOR file '{path}': at least 8 finite rows are needed")
    if th[0] < 0 or th[-1] >= 360 or np.any(np.diff(th) <= 0):
        raise InputError(f"OOR file '{path}': theta_deg must increase within 0 <= θ < 360")
    peak = np.abs(np.concatenate([right, left])).max()
    if peak > 5.0:
        raise InputError(f"OOR file '{path}': |Δr| above 5 mm is not out-of-roundness (values are in mm)")
    if 0 < peak < 1e-3:
        raise InputError(
            f"OOR file '{path}': the largest |Δr| is {peak:.3g} mm, below any measured out-of-"
            "roundness; the file looks like it holds metres in millimetre columns"
        )
    dr = np.vstack([right, left]) * 1e-3
    thr = np.radians(th)
    # remove the circumferential mean (periodic trapezoid)
    w = np.diff(np.concatenate([thr, [thr[0] + 2 * np.pi]]))
    wm = 0.5 * (w + np.roll(w, 1))
    dr = dr - (dr * wm).sum(axis=1, keepdims=True) / wm.sum()
    return OOR(thr, dr, str(path))


def harmonic_oor(orders, amplitudes_mm, seed: int, n: int = 360) -> np.ndarray:
    """(n, 3) rows θ (deg), right, left (mm): Σ A_k cos(k θ + φ_k) with independent uniform random phases
    per wheel from ``seed`` — the generator of ``src/wpfts/resources/oor/initial_oor.csv``."""
    orders = np.asarray(orders, int)
    amp = np.asarray(amplitudes_mm, float)
    if orders.shape != amp.shape or np.any(orders < 1):
        raise InputError("harmonic OOR: orders (>= 1) and amplitudes must have the same length")
    rng = np.random.default_rng(seed)
    th = 2 * np.pi * np.arange(n) / n
    out = [np.degrees(th)]
    for _ in range(2):
        ph = rng.uniform(0, 2 * np.pi, orders.size)
        out.append((amp[:, None] * np.cos(orders[:, None] * th[None, :] + ph[:, None])).sum(axis=0))
    return np.column_stack(out)
