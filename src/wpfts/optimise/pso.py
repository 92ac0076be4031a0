"""Particle swarm optimisation (Kennedy & Eberhart 1995, global best, inertia weight) on a surrogate, checked
against a dense grid, with one recommendation per separate optimal region.

Velocity update v ← w v + c1 r1 (p_best − x) + c2 r2 (g_best − x), with w = 0.7298, c1 = c2 = 1.49618 (the
constriction-equivalent coefficients of Clerc & Kennedy 2002), velocities clipped to 20 % of the box,
positions clipped to the bounds; seeded (numpy default_rng). Optimal regions: the connected components of
the set where the dense-grid response lies within ``tol`` of the response range above its minimum; each
region is recommended at its own minimum (PSO inside the region's bounding box, then the better of PSO and
the region's grid minimum).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

W_INERTIA, C1, C2 = 0.7298, 1.49618, 1.49618


def pso(f, lower, upper, seed: int, particles: int = 30, iterations: int = 120):
    """Minimise f (vectorised over rows of an (n, d) array) in the box [lower, upper]; returns (x, f(x))."""
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    rng = np.random.default_rng(seed)
    d = lower.size
    x = lower + (upper - lower) * rng.random((particles, d))
    vmax = 0.2 * (upper - lower)
    v = (rng.random((particles, d)) * 2 - 1) * vmax
    fx = f(x)
    pbest, pval = x.copy(), fx.copy()
    g = pbest[np.argmin(pval)].copy()
    for _ in range(iterations):
        r1, r2 = rng.random((particles, d)), rng.random((particles, d))
        v = W_INERTIA * v + C1 * r1 * (pbest - x) + C2 * r2 * (g - x)
        v = np.clip(v, -vmax, vmax)
        x = np.clip(x + v, lower, upper)
        fx = f(x)
        better = fx < pval
        pbest[better], pval[better] = x[better], fx[better]
        g = pbest[np.argmin(pval)].copy()
    return g, float(pval.min())


@dataclass(frozen=True)
class Recommendation:
    alpha1: float
    alpha2: float
    predicted: float
    region: int
    grid_alpha1: float
    grid_alpha2: float
    grid_value: float


def recommend(f, lower, upper, seed: int, grid: int = 401, tol: float = 0.05, feasible=None) -> list[Recommendation]:
    """Recommendations of the surrogate f over the box: one per separate optimal region (see module doc).

    ``feasible`` (vectorised like f, returning booleans): recommendations only where it holds; the grid's
    infeasible points leave the regions and the swarm sees them as +inf. No feasible grid point: none."""
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    a1 = np.linspace(lower[0], upper[0], grid)
    a2 = np.linspace(lower[1], upper[1], grid)
    G1, G2 = np.meshgrid(a1, a2, indexing="ij")
    P = np.column_stack([G1.ravel(), G2.ravel()])
    Z = f(P).reshape(grid, grid)
    if feasible is not None:
        Z = np.where(np.asarray(feasible(P), bool).reshape(grid, grid), Z, np.inf)
        f0 = f

        def f(x):
            return np.where(np.asarray(feasible(x), bool), f0(x), np.inf)

        if not np.isfinite(Z).any():
            return []
    zmin, zmax = Z.min(), Z[np.isfinite(Z)].max()
    level = zmin + tol * (zmax - zmin)
    labels, n = ndimage.label(Z <= level)
    recs = []
    for r in range(1, n + 1):
        m = labels == r
        i, j = np.unravel_index(np.argmin(np.where(m, Z, np.inf)), Z.shape)
        ii, jj = np.nonzero(m)
        lo = np.array([a1[max(ii.min() - 1, 0)], a2[max(jj.min() - 1, 0)]])
        hi = np.array([a1[min(ii.max() + 1, grid - 1)], a2[min(jj.max() + 1, grid - 1)]])
        x, fx = pso(f, lo, hi, seed + r)
        if fx > Z[i, j]:
            x, fx = np.array([a1[i], a2[j]]), float(Z[i, j])
        recs.append(Recommendation(float(x[0]), float(x[1]), float(fx), r, float(a1[i]), float(a2[j]), float(Z[i, j])))
    return sorted(recs, key=lambda q: q.predicted)
