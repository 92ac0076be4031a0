"""The implicit wear step's equation, point by point: the increment x that the rate at the step's end wears over
the step, x = Δs · r(profile + x), i.e. the root of F(x) = x − Δs · r(x) at every point of the profile's
arc-length grid (each evaluation of r one track run).

Why point by point: the stiffness of the wear loop is local. A band that the contact wears fast relieves itself
within a few hundredths of a millimetre (its pressure falls, Jendel's seizure stops, the contact moves to the
band's edges: docs/model.md §18), so its rate falls steeply with its own depth; the rest of the profile wears
at a rate that hardly depends on the step. Where a point's rate falls with its depth, F is increasing and its
root lies between 0 (F = −Δs · r(start) ≤ 0) and the explicit step's depth Δs · r(start) (F ≥ 0): a bracket
that false position with the Illinois modification keeps and narrows. Where the rate rises (the load taken
from a relieved neighbour), F < 0 at the explicit depth: the fixed-point step x ← Δs · r(x) moves the point on
until it has a bracket. The points are coupled (a relieved band's load goes to its neighbours), so the
largest residual over the profile, not the brackets, decides when the equation is solved
(:func:`wpfts.wear.evolution._take_implicit_step`).
"""

from __future__ import annotations

import numpy as np


class PointRoots:
    """Illinois false position for F(x) = x − Δs · r(x) at every point, started at x = 0 (F = −Δs · r(start))."""

    def __init__(self, f_start: np.ndarray):
        n = f_start.size
        self.lo, self.f_lo = np.zeros(n), np.minimum(np.asarray(f_start, float), 0.0)
        self.hi, self.f_hi = np.full(n, np.nan), np.full(n, np.nan)
        self.side = np.zeros(n, np.int8)  # which end the last iterate replaced: −1 the lower, +1 the upper

    def next(self, x: np.ndarray, f: np.ndarray) -> np.ndarray:
        """The next iterate from the iterate ``x`` and its residual ``f`` (m)."""
        below = f <= 0.0
        out = self._below_only(x, f)
        again = np.where(below, -1, 1) == self.side  # the same end replaced twice: halve the other's residual
        self.f_hi[again & below] *= 0.5
        self.f_lo[again & ~below] *= 0.5
        self.lo[below], self.f_lo[below] = x[below], f[below]
        self.hi[~below], self.f_hi[~below] = x[~below], f[~below]
        self.side = np.where(below, -1, 1).astype(np.int8)
        span = self.f_hi - self.f_lo
        bracket = np.isfinite(self.hi) & (span > 0)
        out[bracket] = self.lo[bracket] - self.f_lo[bracket] * (self.hi[bracket] - self.lo[bracket]) / span[bracket]
        return np.maximum(out, 0.0)

    def _below_only(self, x: np.ndarray, f: np.ndarray) -> np.ndarray:
        """The next iterate of a point with no upper end: the secant through its lower end and this iterate
        where F rises between them (exact for a rate linear in the depth), else the fixed-point step Δs · r(x);
        never short of the fixed-point step, nor beyond four times its move."""
        dx, df = x - self.lo, f - self.f_lo
        fixed = x - f
        ok = (np.abs(dx) > 0) & (df * dx > 0)
        secant = np.where(ok, x - f * np.divide(dx, df, out=np.ones_like(dx), where=ok), fixed)
        return np.clip(secant, fixed, x - 4.0 * f)
