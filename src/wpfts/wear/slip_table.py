"""The slip field of the wear kernel: Kalker's exact theory (:mod:`wpfts.contact.exact`) solved once over the
axis ratio and the normalised creepages, and interpolated per patch (as :mod:`wpfts.contact.table` does for
the creep forces).

Why: Jendel's wear map picks its coefficient from the sliding velocity |s|·V, so the wear depends on the slip
*field*, not only on the patch's frictional work. FASTSIM's cells slip at about 16 μ p0 / (3 C11 G) at the
trailing edge whatever the creepage (about 0.3–0.4 m/s at 200 km/h, in the map's k3 region); in the exact
theory the slip zone of a small creepage is thin and slow (docs/model.md §18).

What is stored. Kalker's similarity: for Hertzian pressure the traction in units of μ p0 and the slip in units
of μ p0 / G depend only on a/b, ν and ξ* = Gξ/(μp0), η* = Gη/(μp0), φ* = Gφ√(ab)/(μp0). Per node the patch
is cut into ``n_strip`` strips across (ŷ = y/b), and each strip's frictional work Σ|τ||s| dA (as a share of
the patch's) is stored twice, as two histograms:

* over the slip level: ``n_level`` bins of log(|s| / s̄) over ``level_range``, with |s| in units of μ p0 / G
  and s̄ the node's work-weighted geometric mean slip (stored per node and interpolated in log: the slip
  level of partial slip grows about as √R, of full slip as R, so a fixed normalisation would put the
  neighbouring nodes' levels apart by up to a bin); the map's velocity bounds fall inside a bin, not between
  coarse cells, so the share of work above a bound is resolved (per-cell mean slips moved a patch's Jendel
  wear by up to 30 % near the bound);
* over the pressure p/p0: ``n_pressure`` bins over [0, 1], for the map's seizure bound.

Both are additive over elements, so they are interpolated linearly between nodes. The kernel takes the two as
independent within a strip (the work above the seizure pressure is taken from each level bin alike; it
decides k1 whatever the velocity, so only patches with p0 above 0.8 H are affected). The solver's first-order
scheme dissipates part of the work numerically at small creepages (the slip zone starts inside an element);
the slips of every node are therefore scaled so that the elements' work equals the work of the solution's
own forces, −(Fx ξ + Fy η + Mz φ), as the wear kernel does with FASTSIM's cells.

Nodes: log a/b over [0.1, 10], θ = atan2(|η*|, ξ*) over [0, π/2], ψ = atan2(φ*, √(ξ*² + η*²)) over
[−π/2, π/2] and log R over [R_min, R_max]. Symmetries (the same as the creep table's): all creepages
reversed reverse the traction and the slip (|s| unchanged); the mirror y → −y maps (ξ, η, φ) to
(ξ, −η, −φ); so only ξ ≥ 0, η ≥ 0 are solved. Outside [R_min, R_max] the end node's shares are held; below
R_min the slip level follows Carter's small-creepage law (slip zone ∝ R, pressure in it ∝ √R, work ∝ R²,
so |s| ∝ √R and m ∝ 1/√R); above R_max the patch slides wholly and m is constant.

The table is a versioned data file (``data/slip_table.npz``) built by ``python -m wpfts.wear.slip_table
--workers 2`` (about 5 minutes on two cores); its definition is checked on loading.
"""

from __future__ import annotations

import contextlib
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from numba import njit

from wpfts.files import build_table_cli, load_versioned_npz, write_versioned_npz

#: version of the table's definition; a file of another version is refused
VERSION = "wpfts-slip-table-3"
SPEC = {
    "nu": 0.28,
    "ab_range": (0.1, 10.0),
    "n_ab": 7,
    "n_theta": 7,
    "n_psi": 13,
    "r_range": (0.03, 30.0),
    "n_r": 10,
    "n_strip": 16,
    "level_range": (0.005, 20.0),
    "n_level": 28,
    "n_pressure": 10,
    "grid": 48,
}
FILE = Path(__file__).parent / "data" / "slip_table.npz"
# layout of the parameter array given to the kernel
(SP_LAB0, SP_DLAB, SP_DTH, SP_DPSI, SP_LR0, SP_DLR, SP_NU, SP_LEV0, SP_DLEV, SP_NP) = range(10)


def axes(spec=SPEC):
    """(log a/b, θ, ψ, log R) node arrays."""
    lab = np.linspace(np.log(spec["ab_range"][0]), np.log(spec["ab_range"][1]), spec["n_ab"])
    th = np.linspace(0.0, 0.5 * np.pi, spec["n_theta"])
    psi = np.linspace(-0.5 * np.pi, 0.5 * np.pi, spec["n_psi"])
    lr = np.linspace(np.log(spec["r_range"][0]), np.log(spec["r_range"][1]), spec["n_r"])
    return lab, th, psi, lr


def node_fields(ab, nu, xs, es, ps, spec=SPEC, start=None):
    """(fields (n_strip, n_level + n_pressure), log s̄, the solver's tractions, scale) of one patch in normalised
    form: each strip's work shares by slip level and by pressure, and the level's reference (see the module),
    from the exact solution on a ``grid``² element grid."""
    from wpfts.contact.exact import solve_normalised

    g = spec["grid"]
    fx, fy, mz, px, py, op, _, res = solve_normalised(ab, nu, xs, es, ps, g, g, start=start)
    if not res <= 1e-9:
        raise RuntimeError(f"slip table: a/b {ab:.3g}, creepages ({xs:.3g}, {es:.3g}, {ps:.3g}) did not converge")
    bx, by = op.apply(px, py)
    tau = np.hypot(px, py)
    slip = np.hypot(np.pi * (xs - ps * op.Y) - bx, np.pi * (es + ps * op.X) - by)  # in μ p0 / (π G)
    slip = np.where(op.inside & (tau >= op.g * (1 - 1e-6)), slip, 0.0) / np.pi  # in μ p0 / G; adhesion: 0
    w = tau * slip  # work density, (μ p0)² / G
    cells = float(w.sum()) * op.dx * op.dy
    force_work = -(fx * xs + fy * es + mz * ps) * (2 * np.pi / 3)  # the same units (Σ g dA = 2π/3)
    scale = force_work / cells if cells > 0 and force_work > 0 else 1.0
    ns, nl, npr = spec["n_strip"], spec["n_level"], spec["n_pressure"]
    out = np.zeros((ns, nl + npr))
    total = float(w.sum())
    log_mean = 0.0
    if total > 0:
        on = w > 0
        log_s = np.log(slip[on] * scale)
        log_mean = float(np.sum(w[on] * log_s) / total)
        js = np.clip(((op.Y[on] / op.bh + 1) * 0.5 * ns).astype(int), 0, ns - 1)
        lo, hi = np.log(spec["level_range"][0]), np.log(spec["level_range"][1])
        lev = np.clip(((log_s - log_mean - lo) / (hi - lo) * nl).astype(int), 0, nl - 1)
        pn = 1 - (op.X[on] / op.ah) ** 2 - (op.Y[on] / op.bh) ** 2
        pb = np.clip((np.sqrt(np.clip(pn, 0, None)) * npr).astype(int), 0, npr - 1)
        np.add.at(out, (js, lev), w[on] / total)
        np.add.at(out, (js, nl + pb), w[on] / total)
    return out, log_mean, (px, py), scale


def _node_creepages(th, psi, lr):
    R = np.exp(lr)
    rho = R * np.cos(psi)
    return rho * np.cos(th), rho * np.sin(th), R * np.sin(psi)


def _solve_slice(args):
    """All (ψ, R) nodes of one axis ratio and creepage direction θ (one worker's job)."""
    k, i, spec = args
    lab, th, psi, lr = axes(spec)
    out = np.zeros((psi.size, lr.size, spec["n_strip"], spec["n_level"] + spec["n_pressure"]), np.float32)
    log_mean = np.zeros((psi.size, lr.size))
    ab = float(np.exp(lab[k]))
    for m, ps_ in enumerate(psi):
        start = None
        for j, r in enumerate(lr):  # outwards along the creepage direction: each solution starts the next
            out[m, j], log_mean[m, j], start, _ = node_fields(
                ab, spec["nu"], *_node_creepages(th[i], ps_, r), spec, start
            )
    return k, i, out, log_mean


def build_table(spec=SPEC, workers: int = 1, log=print) -> dict:
    lab, th, psi, lr = axes(spec)
    shape = (lab.size, th.size, psi.size, lr.size, spec["n_strip"], spec["n_level"] + spec["n_pressure"])
    vals = np.zeros(shape, np.float32)
    log_mean = np.zeros(shape[:4])
    t0 = time.perf_counter()
    jobs = [(k, i, spec) for k in range(lab.size) for i in range(th.size)]
    with ProcessPoolExecutor(workers) if workers > 1 else contextlib.nullcontext() as ex:
        for k, i, out, lm in (ex.map if ex else map)(_solve_slice, jobs):
            vals[k, i] = out
            log_mean[k, i] = lm
            if i == th.size - 1:
                log(f"a/b = {np.exp(lab[k]):.3g} done ({time.perf_counter() - t0:.0f} s)")
    return {"version": VERSION, "values": vals, "log_mean": log_mean, "spec": spec}


def write_table(table: dict, path: Path = FILE) -> None:
    arrays = {"values": table["values"], "log_mean": table["log_mean"]}
    write_versioned_npz(path, table["version"], table["spec"], arrays)


_LOADED: dict = {}


def load_table(path: Path | str = FILE) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(values, log s̄, parameters) of the shipped slip table, checked against this code's version and definition."""
    path = Path(path)
    if path not in _LOADED:
        values, log_mean = load_versioned_npz(
            path, VERSION, SPEC, ("values", "log_mean"), "slip table", "python -m wpfts.wear.slip_table"
        )
        lab, th, psi, lr = axes()
        lev = np.log(SPEC["level_range"])
        par = np.array(
            [lab[0], lab[1] - lab[0], th[1] - th[0], psi[1] - psi[0], lr[0], lr[1] - lr[0], SPEC["nu"], lev[0]]
            + [(lev[1] - lev[0]) / SPEC["n_level"], SPEC["n_pressure"]]
        )
        _LOADED[path] = (values, log_mean, par)
    return _LOADED[path]


@njit(cache=True, inline="always")
def _lin(x, x0, dx, n):
    """(lower node, weight of the upper) of x on a uniform axis, held at its ends."""
    t = (x - x0) / dx
    if t <= 0.0:
        return 0, 0.0
    if t >= n - 1.0:
        return n - 2, 1.0
    i = int(np.floor(t))
    return i, t - i


@njit(cache=True)
def slip_strips(ab, xs, es, ps, values, log_mean, par, out):
    """Into ``out[n_strip, n_level + n_pressure]``: the work shares of a patch with axis ratio ``ab`` and
    normalised creepages (ξ*, η*, φ*) by strip (from y = −b to +b) and slip level, then by strip and pressure
    (each part summing to 1). Returns the level's reference s̄ (|s| = s̄ exp(bin position), in units of μ p0 /
    G; below R_min by the small-creepage law s̄ ∝ √R), or 0 for a patch without creepage (``out`` untouched)."""
    if xs < 0.0:  # all creepages reversed: the same |s| field
        xs, es, ps = -xs, -es, -ps
    mirror = es < 0.0
    if mirror:  # y → −y: (ξ, −η, −φ)
        es, ps = -es, -ps
    rho = np.sqrt(xs * xs + es * es)
    R = np.sqrt(rho * rho + ps * ps)
    if not R > 0.0:
        return 0.0
    n0, n1, n2, n3, ns, nb = values.shape
    i0, t0 = _lin(np.log(ab), par[SP_LAB0], par[SP_DLAB], n0)
    i1, t1 = _lin(np.arctan2(es, xs), 0.0, par[SP_DTH], n1)
    i2, t2 = _lin(np.arctan2(ps, rho), -0.5 * np.pi, par[SP_DPSI], n2)
    lr = np.log(R)
    i3, t3 = _lin(lr, par[SP_LR0], par[SP_DLR], n3)
    out[:] = 0.0
    lm = 0.0
    for d0 in range(2):
        w0 = t0 if d0 == 1 else 1.0 - t0
        for d1 in range(2):
            w1 = w0 * (t1 if d1 == 1 else 1.0 - t1)
            for d2 in range(2):
                w2 = w1 * (t2 if d2 == 1 else 1.0 - t2)
                for d3 in range(2):
                    w = w2 * (t3 if d3 == 1 else 1.0 - t3)
                    if w == 0.0:
                        continue
                    v = values[i0 + d0, i1 + d1, i2 + d2, i3 + d3]
                    lm += w * log_mean[i0 + d0, i1 + d1, i2 + d2, i3 + d3]
                    for j in range(ns):
                        for q in range(nb):
                            out[j, q] += w * v[j, q]
    if mirror:
        for j in range(ns // 2):
            for q in range(nb):
                tmp = out[j, q]
                out[j, q] = out[ns - 1 - j, q]
                out[ns - 1 - j, q] = tmp
    # Carter's small-creepage law below the table: slip zone ∝ R, its pressure ∝ √R, work ∝ R², so |s| ∝ √R
    return np.exp(lm + (0.0 if lr >= par[SP_LR0] else 0.5 * (lr - par[SP_LR0])))


def direct_wear(a, b, N, xi, eta, phi, V, mu, G, wmap, hardness, grid=80):
    """The reference of the tabulated kernel: Jendel wear of one patch straight from the exact solution on a
    ``grid``² element grid (no table, no cells): (volume per metre rolled m³/m, depth per passage of each row of
    elements m, their y m, the frictional work J/m, its share sliding faster than the map's first velocity
    bound). The slips are scaled to the work of the solution's own forces, as the table's."""
    from wpfts.contact.exact import exact_rolling
    from wpfts.wear.jendel import jendel_k

    ex = exact_rolling(a, b, N, xi, eta, phi, mu=mu, G=G, nu=SPEC["nu"], grid=(grid, grid))
    dx, dy = ex.x[1] - ex.x[0], ex.y[1] - ex.y[0]
    s, tau = np.hypot(ex.sx, ex.sy), np.hypot(ex.px, ex.py)
    X, Y = np.meshgrid(ex.x, ex.y)
    p = 3 * N / (2 * np.pi * a * b) * np.sqrt(np.clip(1 - (X / a) ** 2 - (Y / b) ** 2, 0, None)) * ex.inside
    cells, work = float(np.sum(tau * s)) * dx * dy, -(ex.Fx * xi + ex.Fy * eta + ex.Mz * phi)
    s = s * (work / cells if cells > 0 and work > 0 else 1.0)
    k = np.array([[jendel_k(pp, ss * V, wmap) for pp, ss in zip(pr, sr)] for pr, sr in zip(p, s)])
    rows = (k * p * s).sum(axis=1) * dx / hardness
    fast = float(np.sum((tau * s)[s * V >= wmap[5]]) / np.sum(tau * s)) if work > 0 and cells > 0 else 0.0
    return float(rows.sum() * dy), rows, ex.y, float(work), fast


def main(argv=None) -> int:
    return build_table_cli(
        argv,
        "python -m wpfts.wear.slip_table",
        "Build the exact-theory slip table of the wear kernel.",
        FILE,
        build_table,
        write_table,
        lambda t: int(np.prod(t["values"].shape[:4])),
    )


if __name__ == "__main__":
    raise SystemExit(main())
