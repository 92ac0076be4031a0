"""Wheel wear of a track run, per wheel and across the profile: Archard with Jendel's map on the exact theory's
slip field (default) or on FASTSIM's cells (Hertz–FASTSIM–Jendel, the paper's), or USFD on FASTSIM's cells.

For every recorded contact patch (ellipse a × b, normal force N, creepages ξ, η, spin φ, rolling speed V) the
slip field gives the local slip s (–):

* ``slip = "exact"``: Kalker's exact theory, tabulated (:mod:`wpfts.wear.slip_table`): per strip of the patch
  its share of the patch's frictional work −(Fx ξ + Fy η + Mz φ) (forces from the vehicle loop's creep table)
  by slip level and by pressure, so the map's coefficient is taken on the exact slip velocities;
* ``slip = "fastsim"``: FASTSIM's traction and slip of each cell (:mod:`wpfts.contact.fastsim`), the slips
  scaled to the exact work of FASTSIM's own forces. FASTSIM's trailing-edge slip is set by its traction bound,
  not by the creepage (about 16 μ p0 / (3 C11 G)), and puts most of the work above Jendel's first velocity
  bound where the exact theory puts little (docs/model.md §18).

Per cell, with p the Hertzian normal pressure 3N/(2πab)·√(1 − x²/a² − y²/b²) at the cell centre and the
sliding velocity v = |s|·V:

* **Archard** (default): depth removed as the cell passes, Δz = k(p, v)·p·|s|·Δx / H (Δx: the cell's length
  in the rolling direction, so |s|·Δx is its sliding distance), with Jendel's wear map (Jendel 2002,
  Wear 253:89–99, dry contact; :data:`JENDEL_MAP`): k1 for p > 0.8 H (seizure), else k2 for v < 0.2 m/s,
  k3 for 0.2 ≤ v < 0.7 m/s, k4 for v ≥ 0.7 m/s. H: wheel hardness.
* **USFD** (Braghin et al. 2006, :mod:`wpfts.assess.usfd`): Δz = K(w)·Δx/ρ with w = −τ·s the cell's
  frictional power per area and rolled distance (N/mm² as Tγ/A).

Each strip of the patch (lateral position y in the contact plane) sums its cells: the depth a wheel
surface element at that position loses in one passage. The strip is placed on the wheel profile at the arc
length σ_c + sgn·y from the contact point σ_c (sgn = +1 on the right wheel, −1 on the left: the contact
plane's y is the track's +Y, the wheel's own coordinate runs outwards on both sides), and spread around the
circumference: a sample that stands for a distance Δs of running adds depth × Δs/(2π r) (r the rolling
radius at the contact, one passage per revolution). The result is the wear depth normal to the profile
against the profile's arc length, per wheel, over the run.

Rail wear is not modelled: the rails keep their profile over the whole mileage (the virtual track is
renewed, or the rail's wear is spread over many more wheels than the wheel's is over rails).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from wpfts.assess.usfd import STEEL_DENSITY
from wpfts.contact.creep import BOUNDS
from wpfts.contact.fastsim import PARABOLIC, Creepage, FastsimCells, FastsimGrid, Patch, fastsim_kernel
from wpfts.contact.kalker import TABLE, kalker_kernel
from wpfts.contact.table import table_kernel
from wpfts.errors import InputError
from wpfts.wear.jendel import jendel_k, jendel_k_sliding, jendel_seized
from wpfts.wear.slip_table import SP_DLEV, SP_LEV0, SP_NP, slip_strips

#: Jendel's dry wear map (Jendel 2002, as quoted in ``shared/reference/vehicle_contact.md`` §3.3: ranges
#: k1 300–400, k2 1–10, k3 30–40, k4 1–10, all ×1e-4): the middle of each range, and the bounds p > 0.8 H,
#: v = 0.2 and 0.7 m/s. Order: k1, k2, k3, k4, pressure bound (× H), v12, v23 (m/s).
JENDEL_MAP = {"k1": 350e-4, "k2": 5.5e-4, "k3": 35e-4, "k4": 5.5e-4, "p_seizure_H": 0.8, "v1_m_s": 0.2, "v2_m_s": 0.7}
#: width of the seizure boundary's transition, × H (0: Jendel's sharp boundary; :mod:`wpfts.wear.jendel`)
SEIZURE_BAND_H = 0.0
#: wheel hardness, GPa: ER7 wheel steel (EN 13262: rim at least 245 HB; about 280 HV in service = 2.75 GPa)
HARDNESS_GPA = 2.75
LAWS = ("archard", "usfd")
#: the slip field the local law is applied to: Kalker's exact theory (tabulated, :mod:`wpfts.wear.slip_table`) or
#: FASTSIM's cells (Kalker's simplified theory, the paper's Hertz–FASTSIM–Jendel procedure)
SLIPS = ("exact", "fastsim")

# columns of the patch array given to the kernel
(PW_WHEEL, PW_A, PW_B, PW_N, PW_XI, PW_ETA, PW_PHI, PW_SIGN, PW_SIGMA, PW_DS, PW_V, PW_MU, PW_R) = range(13)
NPW = 13
# material array: G, nu, hardness (Pa), law (0 Archard, 1 USFD), FASTSIM nx, ny, traction bound, slip field
(M_G, M_NU, M_H, M_LAW, M_NX, M_NY, M_BOUND, M_SLIP) = range(8)


@dataclass(frozen=True)
class WearLaw:
    """The local wear law and the contact model it runs on (SI units)."""

    law: str = "archard"
    hardness: float = HARDNESS_GPA * 1e9
    k: tuple = (JENDEL_MAP["k1"], JENDEL_MAP["k2"], JENDEL_MAP["k3"], JENDEL_MAP["k4"])
    p_seizure_H: float = JENDEL_MAP["p_seizure_H"]
    seizure_band_H: float = SEIZURE_BAND_H
    v_bounds: tuple = (JENDEL_MAP["v1_m_s"], JENDEL_MAP["v2_m_s"])
    G: float = 82e9
    nu: float = 0.28
    nx: int = 20
    ny: int = 20
    bound: str = "parabolic"
    slip: str = "exact"

    def __post_init__(self):
        if self.law not in LAWS:
            raise InputError(f"wear.law '{self.law}': unknown (known: {', '.join(LAWS)})")
        if not (self.hardness > 0 and len(self.k) == 4 and all(k >= 0 for k in self.k)):
            raise InputError("wear.jendel_map / wear.hardness_GPa: need four wear coefficients >= 0 and a hardness > 0")
        if not (0 < self.v_bounds[0] < self.v_bounds[1] and self.p_seizure_H > 0):
            raise InputError("wear.jendel_map: need 0 < v1_m_s < v2_m_s and p_seizure_H > 0")
        if not (0 <= self.seizure_band_H < 2 * self.p_seizure_H):
            raise InputError(
                f"wear.jendel_map.seizure_band_H = {self.seizure_band_H}: need 0 <= band < 2 p_seizure_H "
                "(the transition must start above zero pressure)"
            )
        if self.bound not in BOUNDS or not (self.nx >= 2 and self.ny >= 2):
            raise InputError(f"wear: FASTSIM grid {self.nx} x {self.ny} / bound '{self.bound}' not usable")
        if self.slip not in SLIPS:
            raise InputError(f"wear.slip '{self.slip}': unknown (known: {', '.join(SLIPS)})")
        if self.law == "usfd" and self.slip != "fastsim":
            raise InputError(
                "wear.law usfd: its rate depends on each cell's frictional power, which the exact slip table does "
                "not keep (it keeps each strip's work by slip level); set wear.slip: fastsim"
            )

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """(material, map) arrays of the kernel."""
        mat = np.array(
            [
                *(self.G, self.nu, self.hardness, LAWS.index(self.law), self.nx, self.ny, BOUNDS[self.bound]),
                SLIPS.index(self.slip),
            ],
            float,
        )
        wmap = np.array(
            [*self.k, self.p_seizure_H * self.hardness, *self.v_bounds, self.seizure_band_H * self.hardness], float
        )
        return mat, wmap

    def tables(self) -> tuple:
        """(slip table values, log s̄, parameters, creep table values, parameters) of the exact slip field; small
        arrays of the same types for FASTSIM's, which the kernel does not read."""
        if self.slip == "fastsim":
            slip = (np.zeros((2, 2, 2, 2, 1, 1)), np.zeros((2, 2, 2, 2)), np.zeros(10))
            return (*slip, np.zeros((4, 2, 2, 2, 3)), np.zeros(8))
        from wpfts.contact.table import SPEC as CREEP_SPEC
        from wpfts.contact.table import load_table as load_creep
        from wpfts.wear.slip_table import SPEC as SLIP_SPEC
        from wpfts.wear.slip_table import load_table as load_slip

        for name, spec in (("creep", CREEP_SPEC), ("slip", SLIP_SPEC)):
            if abs(self.nu - spec["nu"]) > 1e-12:
                raise InputError(
                    f"contact.nu = {self.nu}: the exact-theory {name} table of the wear kernel is built for "
                    f"nu = {spec['nu']} (set wear.slip: fastsim, or rebuild the table)"
                )
        return (*load_slip(), *load_creep())


@njit(cache=True)
def usfd_rate(x):
    """USFD wear rate K, µg/(m·mm²), at Tγ/A = x N/mm² (the continuous form of :mod:`wpfts.assess.usfd`)."""
    if x < 10.4:
        return min(5.3 * x, 55.0)
    if x <= 77.2:
        return 55.0
    return max(55.0, 61.9 * x - 4778.7)


@njit(cache=True)
def _strip_depths(pw, mat, wmap, grids, depth):
    """FASTSIM on one patch, then the depth each strip removes in one passage into ``depth[ny]`` (m); returns
    the volume removed per metre rolled (m³/m, the cells' k p |s| dA / H summed)."""
    a, b, N, V = pw[PW_A], pw[PW_B], pw[PW_N], pw[PW_V]
    nx, ny = int(mat[M_NX]), int(mat[M_NY])
    c = kalker_kernel(a, b, mat[M_NU], TABLE)
    px, py, sx, sy, w = grids
    xi, eta, phi = pw[PW_XI], pw[PW_ETA], pw[PW_PHI]
    Fx, Fy, Mz = fastsim_kernel(
        Patch(a, b, N, pw[PW_MU]),
        Creepage(xi, eta, phi),
        mat[M_G],
        (c[0], c[1], c[2]),
        FastsimGrid(nx, ny, int(mat[M_BOUND]), 1.0),
        True,
        FastsimCells(px, py, sx, sy, w),
    )
    parabolic = int(mat[M_BOUND]) == PARABOLIC
    p0 = 2.0 * N / (np.pi * a * b) if parabolic else 3.0 * N / (2.0 * np.pi * a * b)
    dy = 2.0 * b / ny
    # The cells' slips sum to the patch's frictional work only as the grid is refined (O(1/nx): the slip zone
    # starts inside a cell); scale them to the exact work of FASTSIM's own forces, −(Fx ξ + Fy η + Mz φ).
    cells = 0.0
    for j in range(ny):
        ay = a * np.sqrt(max(1.0 - ((-b + (j + 0.5) * dy) / b) ** 2, 0.0))
        for k in range(nx):
            cells += w[j, k] * 2.0 * ay / nx * dy
    exact = -(Fx * xi + Fy * eta + Mz * phi)
    scale = exact / cells if cells > 0.0 and exact > 0.0 else 1.0
    vol = 0.0
    for j in range(ny):
        y = -b + (j + 0.5) * dy
        ay = a * np.sqrt(max(1.0 - (y / b) ** 2, 0.0))
        dx = 2.0 * ay / nx
        d = 0.0
        for k in range(nx):
            x = ay - (k + 0.5) * dx
            slip = scale * np.sqrt(sx[j, k] ** 2 + sy[j, k] ** 2)
            if mat[M_LAW] < 0.5:
                q = max(1.0 - (x / a) ** 2 - (y / b) ** 2, 0.0)
                p = p0 * q if parabolic else p0 * np.sqrt(q)
                d += jendel_k(p, slip * V, wmap) * p * slip * dx / mat[M_H]
            else:
                d += usfd_rate(max(scale * w[j, k], 0.0) * 1e-6) * dx * 1e-3 / STEEL_DENSITY  # µg/mm² -> kg/m² -> m
        depth[j] = d
        vol += d * dy
    return vol


@njit(cache=True)
def _level_points(tables):
    """The four points of each slip-level bin of the slip table (``tables``: :meth:`WearLaw.tables`) at which
    the map is taken, as factors of a patch's slip level (the same for every patch: computed once per call)."""
    slip_par = tables[2]
    nl = tables[0].shape[5] - int(slip_par[SP_NP])
    f = np.empty((nl, 4))
    for q in range(nl):
        for m in range(4):
            f[q, m] = np.exp(slip_par[SP_LEV0] + (q + (m + 0.5) / 4.0) * slip_par[SP_DLEV])
    return f


@njit(cache=True)
def _strip_depths_exact(pw, mat, wmap, tables, strips, depth, points):
    """The same as :func:`_strip_depths` (Jendel's map) on the exact theory's slip field
    (:mod:`wpfts.wear.slip_table`): each strip's share of the patch's frictional work −(Fx ξ + Fy η + Mz φ)
    (forces from the creep table of the vehicle loop), split by slip level and by pressure; the map's
    coefficient averaged over each bin (at the four ``points`` of :func:`_level_points` a bin)."""
    slip_values, slip_log_mean, slip_par, creep_values, creep_par = tables
    a, b, N, V, mu, G = pw[PW_A], pw[PW_B], pw[PW_N], pw[PW_V], pw[PW_MU], mat[M_G]
    xi, eta, phi = pw[PW_XI], pw[PW_ETA], pw[PW_PHI]
    p0 = 3.0 * N / (2.0 * np.pi * a * b)
    k = G / (mu * p0)
    depth[:] = 0.0
    c = np.sqrt(a * b)
    level = slip_strips(a / b, k * xi, k * eta, k * phi * c, slip_values, slip_log_mean, slip_par, strips)
    if level == 0.0:
        return 0.0
    Fx, Fy, Mz = table_kernel(a, b, N, mu, G, xi, eta, phi, creep_values, creep_par)
    work = max(-(Fx * xi + Fy * eta + Mz * phi), 0.0)  # J per metre rolled
    ns, nb = strips.shape
    nl = nb - int(slip_par[SP_NP])
    npr = nb - nl
    kv = np.empty(nl)  # the map's coefficient of each level bin (below the seizure pressure)
    for q in range(nl):
        kk = 0.0
        for m in range(4):
            s = mu * p0 / G * level * points[q, m]
            kk += jendel_k_sliding(s * V, wmap)
        kv[q] = 0.25 * kk
    seized = np.empty(npr)  # share of each pressure bin in the seizure region
    for q in range(npr):
        n = 0.0
        for m in range(4):
            n += jendel_seized(p0 * (q + (m + 0.5) / 4.0) / npr, wmap)
        seized[q] = 0.25 * n
    dy = 2.0 * b / ns
    vol = 0.0
    for j in range(ns):
        wj = 0.0
        sliding = 0.0
        for q in range(nl):
            wj += strips[j, q]
            sliding += strips[j, q] * kv[q]
        if wj <= 0.0:
            continue
        z = 0.0
        for q in range(npr):
            z += strips[j, nl + q] * seized[q]
        z = min(z, wj)
        d = work * (wmap[0] * z + (1.0 - z / wj) * sliding) / (mu * mat[M_H] * dy)
        depth[j] = d
        vol += d * dy
    return vol


@njit(cache=True)
def wear_kernel(patches, mat, wmap, tables, sigma0, dsigma, out, volume):
    """Accumulate the wear depth of every patch row (columns PW_*: PW_DS the distance run that the row stands
    for, PW_R the rolling radius at the contact) into ``out[wheel, grid]`` (m, normal to the profile, on the
    arc-length grid σ0 + i·dσ) and the volume removed per wheel into ``volume[wheel]`` (m³, summed over the
    cells before the spreading: Σ out·dσ·2πr must give it back). ``tables``: :meth:`WearLaw.tables`."""
    exact = mat[M_SLIP] < 0.5
    nx, ny = int(mat[M_NX]), int(mat[M_NY])
    grids = (np.zeros((ny, nx)), np.zeros((ny, nx)), np.zeros((ny, nx)), np.zeros((ny, nx)), np.zeros((ny, nx)))
    strips = np.zeros((tables[0].shape[4], tables[0].shape[5]))
    points = _level_points(tables)
    if exact:
        ny = strips.shape[0]
    depth = np.zeros(ny)
    ng = out.shape[1]
    for i in range(patches.shape[0]):
        pw = patches[i]
        if pw[PW_N] <= 0.0 or pw[PW_DS] <= 0.0:
            continue
        wheel = int(pw[PW_WHEEL])
        if exact:
            vol = _strip_depths_exact(pw, mat, wmap, tables, strips, depth, points)
        else:
            vol = _strip_depths(pw, mat, wmap, grids, depth)
        weight = pw[PW_DS] / (2.0 * np.pi * pw[PW_R])  # passages of one surface element over the distance
        b = pw[PW_B]
        dy = 2.0 * b / ny
        for j in range(ny):
            sig = pw[PW_SIGMA] + pw[PW_SIGN] * (-b + (j + 0.5) * dy)
            u = (sig - sigma0) / dsigma
            g = int(np.floor(u))
            if g < 0 or g >= ng - 1:
                continue  # off the profile (cannot happen for a contact on the wheel; kept safe)
            t = u - g
            amount = depth[j] * dy / dsigma * weight  # depth × strip width, spread on the grid's bins
            out[wheel, g] += (1.0 - t) * amount
            out[wheel, g + 1] += t * amount
        volume[wheel] += vol * pw[PW_DS]


@dataclass
class RunWear:
    """Wear of one run: depth (m, normal to the profile) per wheel on the arc-length grid ``sigma`` (m, from the
    profile's first point), the volume removed per wheel (m³), the distance run (m) and the wheel order
    (wheelset, side) of the rows."""

    sigma: np.ndarray
    depth: np.ndarray
    volume: np.ndarray
    distance: float
    wheels: list

    def mean_depth(self, rows) -> np.ndarray:
        """Mean depth over the wheels ``rows`` (indices into :attr:`wheels`)."""
        return self.depth[list(rows)].mean(axis=0)


def patch_rows(run, sigma_of_y, radius_of_y, mu: float, ds: np.ndarray, every: int = 1) -> tuple[np.ndarray, list]:
    """The kernel's patch array of a stored run (every ``every``-th sample; each wheelset, side, patch in
    contact) and the wheel order. ``sigma_of_y``, ``radius_of_y``: the wheel's arc length and rolling radius
    (m) at its lateral coordinate y (m); ``ds``: the distance each of those samples stands for
    (:func:`sample_distances`)."""
    c = {k: np.asarray(run[f"contact/{k}"][::every], float) for k in ("N", "xi", "eta", "spin", "s_wheel", "a", "b")}
    n, nw = c["N"].shape[:2]
    V = np.asarray(run["time/V"][::every], float)
    on = c["N"] > 0
    idx = np.nonzero(on)  # (sample, wheelset, side, patch)
    sw = c["s_wheel"][on]
    rows = np.empty((sw.size, NPW))
    rows[:, PW_WHEEL] = idx[1] * 2 + idx[2]
    for col, key in ((PW_A, "a"), (PW_B, "b"), (PW_N, "N"), (PW_XI, "xi"), (PW_ETA, "eta"), (PW_PHI, "spin")):
        rows[:, col] = c[key][on]
    rows[:, PW_SIGN] = np.where(idx[2] == 0, 1.0, -1.0)
    rows[:, PW_SIGMA] = sigma_of_y(sw)
    rows[:, PW_DS] = ds[idx[0]]
    rows[:, PW_V] = V[idx[0]]
    rows[:, PW_MU] = mu
    rows[:, PW_R] = radius_of_y(sw)
    return rows, [(k, side) for k in range(nw) for side in ("right", "left")]


def sample_distances(run, every: int = 1, weight=None) -> np.ndarray:
    """The distance (m) each of a stored run's every ``every``-th sample stands for: half the way to each
    neighbour, times ``weight(s)`` at its track distance s if given."""
    from wpfts.assess.wear import interval_weights

    s = np.asarray(run["time/s"][::every], float)
    ds = interval_weights(s)
    return ds if weight is None else ds * weight(s)


def run_wear(
    run, profile, law: WearLaw, mu: float, r0: float, dsigma: float = 1e-4, every: int = 1, weight=None
) -> RunWear:
    """The wear of every wheel of a stored run (``run`` as :func:`wpfts.vehicle.simulate.read_run` returns it,
    or ``RunResult.stored()``) on the wheel profile ``profile`` with nominal rolling radius ``r0`` (m), from
    every ``every``-th sample (each standing for the distance to its neighbours, times ``weight(s)`` if given:
    the run's distance is then the distance its weighed samples stand for)."""
    from wpfts.wear.update import arc_length

    if not (0 < mu < 1.5 and r0 > 0 and dsigma > 0):
        raise InputError(f"wear: need 0 < mu < 1.5, r0 > 0, grid step > 0 (got {mu}, {r0}, {dsigma})")
    sig_pts = arc_length(profile)
    ds = sample_distances(run, every, weight)
    rows, wheels = patch_rows(
        run, lambda y: np.interp(y, profile.y, sig_pts), lambda y: r0 + profile.z_at(y), mu, ds, every
    )
    sigma = np.arange(0.0, sig_pts[-1] + 0.5 * dsigma, dsigma)
    out = np.zeros((len(wheels), sigma.size))
    volume = np.zeros(len(wheels))
    mat, wmap = law.arrays()
    wear_kernel(np.ascontiguousarray(rows), mat, wmap, law.tables(), 0.0, dsigma, out, volume)
    s = np.asarray(run["time/s"][::every], float)
    distance = float(s[-1] - s[0]) if weight is None else float(ds.sum())
    return RunWear(sigma, out, volume, distance, wheels)
