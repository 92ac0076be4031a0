"""Study (issue 21): the wear model's cell slips against Kalker's exact theory, at the creepages the vehicle
reaches on the paper's track.

The wear (``wear/archard.py``) takes the slip of every FASTSIM cell, scaled to the patch's exact frictional
work, and picks Jendel's coefficient from the sliding velocity |s|·V (k2 below 0.2 m/s, k3 = 6.4 k2 up to
0.7 m/s). This script solves the same patches with the exact theory (``contact/exact.py``: the slip field of
Kalker's steady rolling, Hertz pressure) and applies the same map to its slips:

1. a few single patches (S1002's typical semi-axes and load; the run's median and 90th-percentile creepages);
2. ``--run N``: N patches drawn at random (``--seed``) from the contacts of one default track run of S1002
   (every patch in contact stands for the same distance run), the summed Jendel wear both ways.

    .venv/bin/python bench/study_wear_slip.py [--run 150] [--grid 80] [--seed 21] [--alpha A1 A2] [--coverage]
"""

import argparse
import time

import numpy as np

from wpfts.config import load as load_config
from wpfts.contact.fastsim import Creepage, FastsimCells, FastsimGrid, Patch, fastsim_kernel
from wpfts.contact.kalker import TABLE, kalker_kernel
from wpfts.wear.archard import (
    JENDEL_MAP,
    M_H,
    M_NX,
    M_NY,
    NPW,
    PW_A,
    PW_B,
    PW_ETA,
    PW_MU,
    PW_N,
    PW_PHI,
    PW_V,
    PW_XI,
    WearLaw,
    _level_points,
    _strip_depths,
    _strip_depths_exact,
)
from wpfts.wear.slip_table import direct_wear

G, NU, MU, V = 82e9, 0.28, 0.3, 200 / 3.6


_MAT, _WMAP = WearLaw(slip="fastsim").arrays()
H = _MAT[M_H]
_TMAT, _ = WearLaw().arrays()
_TABLES = WearLaw().tables()
_POINTS = _level_points(_TABLES)


def exact_wear(a, b, N, xi, eta, phi, grid):
    """(Jendel wear volume per metre rolled m³/m, share of the frictional work sliding above 0.2 m/s, work J/m,
    lateral centroid of the wear m) from the exact theory's slip field (the tabulated kernel's reference)."""
    vol, rows, y, work, fast = direct_wear(a, b, N, xi, eta, phi, V, MU, G, _WMAP, H, grid)
    return vol, fast, work, float(np.sum(rows * y) / np.sum(rows)) if vol > 0 else 0.0


def table_wear(a, b, N, xi, eta, phi):
    """(Jendel wear volume m³/m, its lateral centroid m) from the wear kernel's tabulated exact slip field."""
    pw = np.zeros(NPW)
    pw[[PW_A, PW_B, PW_N, PW_XI, PW_ETA, PW_PHI, PW_V, PW_MU]] = a, b, N, xi, eta, phi, V, MU
    depth = np.zeros(_TABLES[0].shape[4])
    volume = _strip_depths_exact(pw, _TMAT, _WMAP, _TABLES, np.zeros(_TABLES[0].shape[4:]), depth, _POINTS)
    y = -b + (np.arange(depth.size) + 0.5) * 2 * b / depth.size
    return float(volume), float(np.sum(depth * y) / np.sum(depth)) if volume > 0 else 0.0


def fastsim_wear(a, b, N, xi, eta, phi):
    """The same from FASTSIM's cells: the volume from the wear kernel's own patch function (parabolic bound,
    slips scaled to the exact work of FASTSIM's forces), the share from the cells it filled."""
    nx, ny = int(_MAT[M_NX]), int(_MAT[M_NY])
    pw = np.zeros(NPW)
    pw[[PW_A, PW_B, PW_N, PW_XI, PW_ETA, PW_PHI, PW_V, PW_MU]] = a, b, N, xi, eta, phi, V, MU
    cells = FastsimCells(*(np.zeros((ny, nx)) for _ in range(5)))
    volume = _strip_depths(pw, _MAT, _WMAP, cells, np.zeros(ny))
    c = kalker_kernel(a, b, NU, TABLE)
    Fx, Fy, Mz = fastsim_kernel(
        Patch(a, b, N, MU), Creepage(xi, eta, phi), G, (c[0], c[1], c[2]), FastsimGrid(nx, ny, 0, 1.0), False, cells
    )
    dy = 2 * b / ny
    yj = -b + (np.arange(ny) + 0.5) * dy
    dA = (2 * a * np.sqrt(np.clip(1 - (yj / b) ** 2, 0, None)) / nx * dy)[:, None]
    work = -(Fx * xi + Fy * eta + Mz * phi)
    w = cells.w * dA  # the scale of the kernel's slips is work / Σ w dA; the share does not depend on it ...
    s = np.hypot(cells.sx, cells.sy) * (work / np.sum(w) if np.sum(w) > 0 and work > 0 else 1.0)  # ... v does
    fast = float(np.sum(w[s * V > JENDEL_MAP["v1_m_s"]]) / np.sum(w)) if np.sum(w) > 0 else 0.0
    return float(volume), fast, float(work)


def single_patches(grid):
    # the medians of S1002's default track run over its patches in contact (all wheels): a, b, N, |ξ|, |η|, |φ|;
    # then their 90th percentiles; then larger creepages (curving, flange)
    a, b, N = 5.53e-3, 5.33e-3, 54.5e3
    print(f"one patch a = {a * 1e3} mm, b = {b * 1e3} mm, N = {N / 1e3:g} kN, V = 200 km/h, exact grid {grid}²:")
    print(
        "| ξ | η | φ 1/m | work J/m exact / FASTSIM | work above 0.2 m/s exact / FASTSIM "
        "| Jendel wear mm³/km exact / FASTSIM | ratio | kernel's table / exact | centroid mm exact / table |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for xi, eta, phi in (
        (7.4e-5, 9.2e-5, 0.059),
        (3.5e-4, 4.3e-4, 0.10),
        (1e-4, 1e-4, 0.0),
        (1e-3, 0.0, 0.0),
        (2e-3, 1e-3, 0.1),
    ):
        we, fe, ke, ce = exact_wear(a, b, N, xi, eta, phi, grid)
        wf, ff, kf = fastsim_wear(a, b, N, xi, eta, phi)
        wt, ct = table_wear(a, b, N, xi, eta, phi)
        print(
            f"| {xi:g} | {eta:g} | {phi:g} | {ke:.3g} / {kf:.3g} | {fe:.0%} / {ff:.0%} "
            f"| {we * 1e12:.3g} / {wf * 1e12:.3g} | {wf / we:.1f} | {wt / we:.3f} | {ce * 1e3:.2f} / {ct * 1e3:.2f} |"
        )


def table_coverage(c):
    """Where the run's patches lie in the slip table (normalised creepage R, a/b) and the share of the kernel's
    wear from those below R_min (Carter's extrapolation) and below R = 0.1, every patch standing for 1 m."""
    from wpfts.wear.archard import PW_DS, PW_R, wear_kernel
    from wpfts.wear.slip_table import SPEC

    on = c["N"] > 0
    a, b, N = (np.asarray(c[k][on], float) for k in ("a", "b", "N"))
    xi, eta, phi = (np.asarray(c[k][on], float) for k in ("xi", "eta", "spin"))
    k = G / (MU * 3 * N / (2 * np.pi * a * b))
    R = k * np.sqrt(xi**2 + eta**2 + (phi * np.sqrt(a * b)) ** 2)
    rows = np.zeros((R.size, NPW))
    rows[:, [PW_A, PW_B, PW_N, PW_XI, PW_ETA, PW_PHI, PW_V, PW_MU, PW_DS, PW_R]] = np.column_stack(
        [a, b, N, xi, eta, phi, np.full(R.size, V), np.full(R.size, MU), np.ones(R.size), np.full(R.size, 0.46)]
    )

    def volume(mask):
        out, vol = np.zeros((1, 10)), np.zeros(1)
        wear_kernel(np.ascontiguousarray(rows[mask]), _TMAT, _WMAP, _TABLES, -1.0, 1.0, out, vol)
        return vol[0]

    total = volume(np.ones(R.size, bool))
    pc = np.percentile(R, [1, 10, 50, 90, 99])
    print(
        f"\nthe run's {R.size} patches in the slip table: R percentiles 1/10/50/90/99 "
        f"{' / '.join(f'{v:.3g}' for v in pc)}, a/b {(a / b).min():.3g} … {(a / b).max():.3g} (table "
        f"{SPEC['ab_range'][0]:g} … {SPEC['ab_range'][1]:g}, R from {SPEC['r_range'][0]:g}); below R = "
        f"{SPEC['r_range'][0]:g}: {np.mean(R < SPEC['r_range'][0]):.2%} of the patches, "
        f"{volume(R < SPEC['r_range'][0]) / total:.2%} of the wear; below R = 0.1: {np.mean(R < 0.1):.1%}, "
        f"{volume(R < 0.1) / total:.1%}"
    )


def default_run(alpha=None):
    """(contact channels of one default track run of S1002 or of its RSFT candidate α, the wheel's name)."""
    from wpfts.geometry.layout import track_params
    from wpfts.profiles import wheel_profile
    from wpfts.track.irregularities import configured_irregularities
    from wpfts.track.layout import design_layout
    from wpfts.vehicle.run import prepare_track_run

    cfg = load_config(None)
    tc = cfg["track"]
    layout = design_layout(tc["curves"], tc["straight_m"], tc["transitions"], tc["directions"])
    irr, _ = configured_irregularities(tc["irregularities"], layout.length, cfg["seeds"]["irregularities"])
    wheel = wheel_profile("S1002", 1e-4)
    if alpha is not None:  # an RSFT candidate of S1002 (e.g. a recommendation's α1, α2)
        from wpfts.profiles import rsft

        wheel = rsft(wheel, *alpha, step=1e-4, name=f"S1002 RSFT {alpha[0]:g}, {alpha[1]:g}")
    sim = prepare_track_run(wheel, track_params(cfg), tc, irr, cfg["contact"], cfg["vehicle"], cfg["geometry"])
    r = sim.run().stored()
    return {k: np.asarray(r[f"contact/{k}"]) for k in ("N", "a", "b", "xi", "eta", "spin")}, wheel.name


def run_patches(n, grid, seed, alpha=None):
    c, name = default_run(alpha)
    table_coverage(c)
    idx = np.argwhere(c["N"] > 0)
    pick = idx[np.random.default_rng(seed).choice(len(idx), size=n, replace=False)]
    t0 = time.perf_counter()
    tot_e = tot_f = tot_t = 0.0
    per = []
    for i in pick:
        i = tuple(i)
        args = (c["a"][i], c["b"][i], c["N"][i], c["xi"][i], c["eta"][i], c["spin"][i])
        e, _, _, ce = exact_wear(*args, grid)
        t, ct = table_wear(*args)
        tot_e += e
        tot_t += t
        tot_f += fastsim_wear(*args)[0]
        per.append((e, t, abs(ce - ct) / args[1]))
    print(
        f"\n{n} patches drawn from the {len(idx)} in contact of {name}'s default track run "
        f"(all wheels; seed {seed}): "
        f"summed Jendel wear {tot_e * 1e12:.4g} mm³/km from the exact theory's slips against {tot_f * 1e12:.4g} from "
        f"FASTSIM's cells, ratio {tot_f / tot_e:.2f} ({time.perf_counter() - t0:.0f} s)"
    )
    e, t, dc = np.array(per).T
    big = e >= np.sort(e)[::-1][np.searchsorted(np.cumsum(np.sort(e)[::-1]), 0.9 * e.sum())]
    print(
        f"the wear kernel's table: summed {tot_t * 1e12:.4g} mm³/km, {tot_t / tot_e:.3f} of the direct solutions'; "
        f"per patch, over the {big.sum()} patches that make 90 % of the wear: table / direct median "
        f"{np.median(t[big] / e[big]):.3f}, range {np.min(t[big] / e[big]):.3f} … {np.max(t[big] / e[big]):.3f}; "
        f"lateral centroid of the wear apart by at most {np.max(dc[big]):.3f} b (median {np.median(dc[big]):.3f} b)"
    )


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", type=int, default=0, help="patches drawn from a default track run (0: none)")
    ap.add_argument("--grid", type=int, default=80, help="exact theory's elements each way")
    ap.add_argument("--seed", type=int, default=21, help="of the patches drawn")
    ap.add_argument("--alpha", type=float, nargs=2, help="run an RSFT candidate of S1002 instead (α1 α2)")
    ap.add_argument("--coverage", action="store_true", help="only where the run's patches lie in the slip table")
    args = ap.parse_args()
    if args.coverage:
        table_coverage(default_run(args.alpha)[0])
        raise SystemExit(0)
    single_patches(args.grid)
    if args.run:
        run_patches(args.run, args.grid, args.seed, args.alpha)
