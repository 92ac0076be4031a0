"""From accumulated wear to the next wheel profile: smoothing and the update of the profile along its normals.

* **Smoothing** (the paper: moving average and LOWESS, its Ref. 48): the wear depth on the uniform
  arc-length grid is first averaged over a window of ``moving_mm``, then smoothed by LOWESS (local linear
  regression with tricube weights over ``lowess_mm``, no robustness iterations: the depth has no outliers,
  only the cell noise of the contact patches). Both are convolutions with non-negative weights of unit
  sum, so they keep the worn area wherever the wear stays a window away from the profile's ends; the
  result is scaled to the area before smoothing all the same (smoothing moves material across the
  profile, it neither removes nor adds any), and :func:`smooth_wear` reports the factor it applied.
* **Update**: each profile point moves inwards along the profile's normal by the depth at its arc length;
  the moved points are put back on the profile's uniform lateral grid by the monotone piecewise-cubic
  (PCHIP, Fritsch–Carlson) interpolant through them. Where the flank is steep the moved points crowd
  together in y; a cubic spline through them overshoots there, raised the surface by up to 0.5 mm (added
  material) and folded the profile back within a few steps of flank wear (``tests/test_wear.py``); PCHIP
  does not overshoot its points.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import PchipInterpolator

from wpfts.errors import InputError
from wpfts.profiles.profile import Profile


def arc_length(profile: Profile) -> np.ndarray:
    """Arc length (m) along the profile at each of its points, from the first point."""
    seg = np.hypot(np.diff(profile.y), np.diff(profile.z))
    return np.concatenate(([0.0], np.cumsum(seg)))


def moving_average(d: np.ndarray, width: int) -> np.ndarray:
    """Centred moving average over ``width`` points (odd; zero beyond the ends, where a wheel never wears)."""
    if width <= 1:
        return d.copy()
    k = width | 1
    return np.convolve(d, np.ones(k) / k, mode="same")


def lowess(d: np.ndarray, width: int) -> np.ndarray:
    """LOWESS of a uniformly sampled signal, degree 1, tricube weights over ``width`` points (odd), no
    robustness iterations. On a uniform grid with a symmetric window the weighted line's value at the
    window's centre is the weighted mean, so this is a convolution with the normalised tricube weights;
    beyond the ends the signal is taken as zero (a wheel never wears at the ends of its profile)."""
    if width <= 2:
        return d.copy()
    h = (width | 1) // 2
    u = np.arange(-h, h + 1, dtype=float)
    w = (1.0 - (np.abs(u) / (h + 1)) ** 3) ** 3
    return np.convolve(d, w / w.sum(), mode="same")


def smooth_wear(
    depth: np.ndarray, step: float, moving_mm: float = 1.0, lowess_mm: float = 3.0
) -> tuple[np.ndarray, float]:
    """(smoothed depth, the factor applied to keep the worn area) of a depth on a grid of ``step`` (m)."""
    depth = np.asarray(depth, float)
    if not (moving_mm >= 0 and lowess_mm >= 0 and step > 0):
        raise InputError(f"wear smoothing: need moving_mm >= 0, lowess_mm >= 0 (got {moving_mm}, {lowess_mm})")
    area = float(depth.sum())
    out = lowess(moving_average(depth, int(round(moving_mm * 1e-3 / step))), int(round(lowess_mm * 1e-3 / step)))
    got = float(out.sum())
    factor = area / got if got > 0 else 1.0
    return out * factor, factor


def _lower_envelope(ys: np.ndarray, zs: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The lowest z of the polyline (ys, zs) at each lateral position ``at`` (inf where no segment spans it)."""
    y0, y1, z0, z1 = ys[:-1], ys[1:], zs[:-1], zs[1:]
    Y = at[:, None]
    span = (Y >= np.minimum(y0, y1)) & (Y <= np.maximum(y0, y1))
    dy = np.where(y1 != y0, y1 - y0, 1.0)
    seg = np.where(y1 != y0, z0 + (Y - y0) / dy * (z1 - z0), np.minimum(z0, z1))
    return np.where(span, seg, np.inf).min(axis=1)


def fold_window(y: np.ndarray, margin: int = 50) -> tuple[int, int] | None:
    """(lo, hi): the moved points from ``margin`` before the first to ``margin`` after the last place where
    they fold back in y (y[i + 1] <= y[i]); None where they do not."""
    bad = np.flatnonzero(np.diff(y) <= 0)
    if bad.size == 0:
        return None
    return max(int(bad[0]) - margin, 0), min(int(bad[-1]) + margin + 2, y.size)


def worn_profile(profile: Profile, sigma: np.ndarray, depth: np.ndarray, name: str, source: str) -> Profile:
    """``profile`` with ``depth`` (m, on the arc-length grid ``sigma``) removed along its normals, on its own
    lateral grid.

    Where the moved points fold back in y (:func:`fold_window`), the worn surface is the lowest of the
    overlapping branches (the material lies below the profile): the loop above it — the swallowtail of
    offsets whose normals converge, or the lip of a band worn into a steep flank, which a profile z(y)
    cannot hold — is removed with the wear, and the grid points there take the polyline's lower envelope.
    Raises if the points left still do not form a single-valued profile."""
    s = np.interp(arc_length(profile), sigma, depth, left=0.0, right=0.0)
    dz = profile.spline(profile.y, 1)
    norm = np.sqrt(1.0 + dz * dz)
    y = profile.y + s * dz / norm  # inward normal of z(y) (material below z): (dz, -1)/norm
    z = profile.z - s / norm
    win = fold_window(y)
    keep = np.ones(y.size, bool)
    if win is not None:
        lo, hi = win
        keep[lo:hi] = z[lo:hi] <= _lower_envelope(y[lo:hi], z[lo:hi], y[lo:hi]) + 1e-12
    yk, zk = y[keep], z[keep]
    if np.any(np.diff(yk) <= 0):
        i = int(np.flatnonzero(np.diff(yk) <= 0)[0])
        raise InputError(
            f"wheel profile '{profile.name}': the worn profile turns back near y = {yk[i] * 1e3:.2f} mm "
            "(the wear of one step is too uneven for the point spacing: lower wear.threshold_mm)"
        )
    on = (profile.y >= yk[0]) & (profile.y <= yk[-1])
    grid = profile.y[on]
    zg = PchipInterpolator(yk, zk)(grid)
    if win is not None:  # the envelope there, never above the surface before (a chord across a notch can be)
        inside = (grid >= y[lo:hi].min()) & (grid <= y[lo:hi].max())
        zg[inside] = np.minimum(_lower_envelope(y[lo:hi], z[lo:hi], grid[inside]), profile.z[on][inside])
    return Profile(grid, zg, name, source, profile.kind)
