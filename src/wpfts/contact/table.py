"""The creep-force table of the vehicle loop: Kalker's exact theory (:mod:`wpfts.contact.exact`) solved once
over normalised creepages and the axis ratio, interpolated in the loop (Kalker's USETAB idea).

Similarity (Kalker 1990): for quasi-identical bodies and Hertzian pressure, Fx/(μN), Fy/(μN), Mz/(μN√(ab))
depend only on a/b, ν and the normalised creepages ξ* = Gξ/(μp0), η* = Gη/(μp0), φ* = Gφ√(ab)/(μp0), with
p0 = 3N/(2πab). The table covers every creepage by a compactifying map:

* the normalised creepage vector in spherical coordinates: its length R = √(ξ*² + η*² + φ*²) as
  u = R / (R + R0) ∈ [0, 1], the direction of (ξ*, η*) θ = atan2(|η*|, |ξ*|) ∈ [0, π/2], and the share of
  spin ψ = atan2(φ*, √(ξ*² + η*²)) ∈ [−π/2, π/2] — so that beyond full slip, where the forces depend on the
  direction of the creepage only, a node line of constant (θ, ψ) follows one saturating curve;
* a/b on a logarithmic grid over [0.1, 10];

and the symmetries of the elliptic contact (mirror in y: (ξ, η, φ) → (ξ, −η, −φ) gives (Fx, −Fy, −Mz); all
creepages reversed reverse all forces), so only ξ ≥ 0, η ≥ 0 are solved. The nodes at u = 1 are solved at
u = 1 − 10⁻⁴ (R = 10⁴ R0: full slip). In the loop the table is interpolated multilinearly in
(θ, ψ, u) and by 4-point Lagrange polynomials in log a/b (:func:`table_kernel`, compiled; outside
[0.1, 10] the values at the range's end are held); ν must be the table's.

The table is a versioned data file (``data/creep_table.npz``) shipped with the package and built by
``python -m wpfts.contact.build_table`` from this module (the grid, solver grid and ν are stored in it and checked
on loading against :data:`VERSION` and :data:`SPEC`).
"""

from __future__ import annotations

import contextlib
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from numba import njit

from wpfts.files import load_versioned_npz, write_versioned_npz

#: version of the table's definition (grid, map, solver); a file of another version is refused
VERSION = "wpfts-creep-table-2"
#: the table's definition
SPEC = {
    "nu": 0.28,
    "ab_range": (0.1, 10.0),
    "n_ab": 9,
    "n_theta": 9,
    "n_psi": 25,
    "n_u": 17,
    "r0": 1.0,
    "grid": 40,
    "edge": 1e-4,
}
FILE = Path(__file__).parent / "data" / "creep_table.npz"


def axes(spec=SPEC):
    """(log a/b, θ, ψ, u) node arrays of the table."""
    lab = np.linspace(np.log(spec["ab_range"][0]), np.log(spec["ab_range"][1]), spec["n_ab"])
    th = np.linspace(0.0, 0.5 * np.pi, spec["n_theta"])
    psi = np.linspace(-0.5 * np.pi, 0.5 * np.pi, spec["n_psi"])
    u = np.linspace(0.0, 1.0, spec["n_u"])
    return lab, th, psi, u


def _node_creepages(th, psi, u, spec=SPEC):
    """(ξ*, η*, φ*) of a node."""
    uu = min(u, 1.0 - spec["edge"])
    R = spec["r0"] * uu / (1.0 - uu)
    rho = R * np.cos(psi)
    return rho * np.cos(th), rho * np.sin(th), R * np.sin(psi)


def _solve_slice(args):
    """All (θ, ψ, u) nodes of one axis ratio (one worker's job)."""
    from wpfts.contact.exact import solve_normalised

    k, lab, spec = args
    _, th, psi, u = axes(spec)
    out = np.zeros((th.size, psi.size, u.size, 3))
    g = spec["grid"]
    ab = float(np.exp(lab))
    # square elements: nx/ny = a/b, about g² elements
    nx = max(8, int(round(g * np.sqrt(ab))))
    ny = max(8, int(round(g / np.sqrt(ab))))
    for i, t in enumerate(th):
        for m, ps_ in enumerate(psi):
            start = None
            for j, uu in enumerate(u):  # outwards along the creepage direction: each solution starts the next
                xs, es, ps = _node_creepages(t, ps_, uu, spec)
                fx, fy, mz, px, py, _, _, res = solve_normalised(ab, spec["nu"], xs, es, ps, nx, ny, start=start)
                if not res <= 1e-9:
                    raise RuntimeError(
                        f"creep table: node a/b {ab:.3g}, θ {t:.3f}, ψ {ps_:.3f}, u {uu:.3f} did "
                        f"not converge (residual {res:.2e})"
                    )
                out[i, m, j] = fx, fy, mz
                start = (px, py)
    return k, out


def build_table(spec=SPEC, workers: int = 1, log=print) -> dict:
    """Solve every node of the table (Kalker's exact theory); ``workers`` processes over the axis ratios."""
    lab, th, psi, u = axes(spec)
    vals = np.zeros((lab.size, th.size, psi.size, u.size, 3))
    t0 = time.perf_counter()
    jobs = [(k, lab[k], spec) for k in range(lab.size)]
    with ProcessPoolExecutor(workers) if workers > 1 else contextlib.nullcontext() as ex:
        for k, out in (ex.map if ex else map)(_solve_slice, jobs):
            vals[k] = out
            log(f"a/b = {np.exp(lab[k]):.3g} done ({time.perf_counter() - t0:.0f} s)")
    return {"version": VERSION, "values": vals, "spec": spec}


def write_table(table: dict, path: Path = FILE) -> None:
    write_versioned_npz(path, table["version"], table["spec"], {"values": table["values"]})


def load_table(path: Path | str = FILE) -> tuple:
    """(values, axes-parameters) of the shipped table, checked against this code's version and definition."""
    (values,) = load_versioned_npz(
        Path(path), VERSION, SPEC, ("values",), "creep table", "python -m wpfts.contact.build_table"
    )
    lab, th, psi, u = axes()
    par = np.array([lab[0], lab[1] - lab[0], th[1] - th[0], psi[1] - psi[0], u[1] - u[0], SPEC["r0"], 0.0, SPEC["nu"]])
    return values, par


@njit(cache=True, inline="always")
def _cell(x, x0, dx, n):
    t = (x - x0) / dx
    i = int(np.floor(t))
    if i < 0:
        return 0, 0.0
    if i > n - 2:
        return n - 2, 1.0
    return i, t - i


@njit(cache=True, inline="always")
def _lagrange4(s, q):
    """Weight of node q (0 … 3) of the 4-point Lagrange polynomial at position s (nodes at 0, 1, 2, 3)."""
    w = 1.0
    for r in range(4):
        if r != q:
            w *= (s - r) / (q - r)
    return w


@njit(cache=True, inline="always")
def table_kernel(a, b, N, mu, G, xi, eta, phi, values, par):
    """(Fx, Fy, Mz) of the rail on the wheel from the exact-theory table (see the module)."""
    ab = a * b
    c = np.sqrt(ab)
    p0 = 3.0 * N / (2.0 * np.pi * ab)
    k = G / (mu * p0)
    xs = k * xi
    es = k * eta
    ps = k * phi * c
    sx = 1.0
    if xs < 0.0:  # (−ξ, η, φ) → (−Fx, Fy, Mz)
        xs = -xs
        sx = -1.0
    sy = 1.0
    if es < 0.0:  # (ξ, −η, −φ) → (Fx, −Fy, −Mz)
        es = -es
        ps = -ps
        sy = -1.0
    rho = np.sqrt(xs * xs + es * es)
    R = np.sqrt(rho * rho + ps * ps)
    th = np.arctan2(es, xs)
    psi = np.arctan2(ps, rho)
    u = R / (R + par[5])
    n0, n1, n2, n3 = values.shape[0], values.shape[1], values.shape[2], values.shape[3]
    # cubic (4-point Lagrange) in log a/b, linear in the creepage coordinates
    la = (np.log(a / b) - par[0]) / par[1]
    if la < 0.0:  # outside the table's a/b range its end values are held (no polynomial extrapolation)
        la = 0.0
    elif la > n0 - 1.0:
        la = n0 - 1.0
    j0 = int(np.floor(la)) - 1
    if j0 < 0:
        j0 = 0
    elif j0 > n0 - 4:
        j0 = n0 - 4
    s0 = la - j0  # position among the four nodes j0 … j0 + 3 (0 … 3)
    i1, t1 = _cell(th, 0.0, par[2], n1)
    i2, t2 = _cell(psi, -0.5 * np.pi, par[3], n2)
    i3, t3 = _cell(u, 0.0, par[4], n3)
    fx = 0.0
    fy = 0.0
    mz = 0.0
    for d0 in range(4):
        w0 = _lagrange4(s0, d0)
        for d1 in range(2):
            w1 = w0 * (t1 if d1 == 1 else 1.0 - t1)
            for d2 in range(2):
                w2 = w1 * (t2 if d2 == 1 else 1.0 - t2)
                for d3 in range(2):
                    w = w2 * (t3 if d3 == 1 else 1.0 - t3)
                    q = values[j0 + d0, i1 + d1, i2 + d2, i3 + d3]
                    fx += w * q[0]
                    fy += w * q[1]
                    mz += w * q[2]
    muN = mu * N
    return sx * fx * muN, sy * fy * muN, sy * mz * muN * c
