"""One interface for every creep-force model: ``creep_forces(model, a, b, N, xi, eta, phi, ...)``.

Models (selectable by name, e.g. from config ``contact.creep_model``):

* ``kalker``: Kalker's linear theory (unbounded; valid at small creepage only);
* ``fastsim``: FASTSIM (Kalker 1982), parabolic or elliptic traction bound, nx × ny grid;
* ``fastsim_modified``: FASTSIM with the creep-slope reduction of Spiryagin et al. (2013);
* ``polach``: Polach's method with spin (1999); with ``polach_extension`` the 2005 law with falling friction;
* ``table``: Kalker's exact theory, tabulated (:mod:`wpfts.contact.table`) and interpolated.

Conventions (``docs/conventions.md``): creepages ξ (longitudinal), η (lateral) are the rigid slip velocity of
the wheel relative to the rail divided by the rolling speed; spin φ in 1/m; the returned Fx, Fy (N) and Mz
(N·m) are the forces and moment **the rail exerts on the wheel**, in the contact plane (x rolling direction,
y lateral); they oppose the creepages: at small creepage Fx = −G a b C11 ξ.
Inputs are checked here (positive a, b, N, μ, G; finite creepages); the compiled kernels assume checked input.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np
from numba import njit

from wpfts.contact.fastsim import (
    ELLIPTIC,
    PARABOLIC,
    Creepage,
    FastsimCells,
    FastsimGrid,
    Patch,
    fastsim_kernel,
    spiryagin_factor,
)
from wpfts.contact.kalker import TABLE, kalker_kernel
from wpfts.contact.polach import polach_kernel
from wpfts.contact.table import table_kernel
from wpfts.errors import InputError

CREEP_MODELS = ("kalker", "fastsim", "fastsim_modified", "polach", "table")
MODEL_ID = {name: k for k, name in enumerate(CREEP_MODELS)}
#: the compiled kernel's ids of the laws, by name (numba takes them as constants)
KALKER, FASTSIM, FASTSIM_MODIFIED, POLACH, TABLE_LAW = (MODEL_ID[name] for name in CREEP_MODELS)
_NO_TABLE = (np.zeros((2, 2, 2, 2, 3)), np.ones(8))
_TABLE_DATA: list = []


def check_table_nu(model: str, nu: float) -> None:
    """The tabulated law holds for the table's Poisson's ratio only."""
    if model == "table":
        from wpfts.contact.table import SPEC

        if abs(nu - SPEC["nu"]) > 1e-9:
            raise InputError(
                f"creep model 'table': built for Poisson's ratio {SPEC['nu']}, got nu = {nu!r}; use "
                f"another contact.creep_model or rebuild the table (python -m wpfts.contact.build_table)"
            )


def law_data(model: str) -> tuple:
    """The arrays the compiled laws read: (Kalker's coefficient table, creep-table values, creep-table axes);
    the exact-theory table is loaded (and checked) only for ``model == 'table'``."""
    if model != "table":
        return (TABLE, *_NO_TABLE)
    if not _TABLE_DATA:
        from wpfts.contact.table import load_table

        _TABLE_DATA.extend(load_table())
    return (TABLE, *_TABLE_DATA)


BOUNDS = {"parabolic": PARABOLIC, "elliptic": ELLIPTIC}

#: modified FASTSIM parameters k0, α∞, β (Spiryagin et al. 2013 via the CONTACT user guide)
SPIRYAGIN = (0.54, 0.02, 0.64)
#: Polach 2005 parameter sets k_A, k_S, μ0, A, B (as quoted; not verified against the paper)
POLACH_2005 = {"dry": (1.00, 0.40, 0.55, 0.40, 0.60), "wet": (0.30, 0.10, 0.30, 0.40, 0.20)}


def polach_set(ext) -> tuple:
    """(k_A, k_S, μ0, A, B) of Polach's 2005 extension: a published set by name ('dry', 'wet') or a user set
    {kA, kS, mu0, A, B} (B in s/m)."""
    if isinstance(ext, str):
        if ext not in POLACH_2005:
            raise InputError(
                f"contact.polach_extension '{ext}': one of {', '.join(POLACH_2005)}, a mapping "
                "{kA, kS, mu0, A, B}, or null"
            )
        return tuple(POLACH_2005[ext])
    keys = ("kA", "kS", "mu0", "A", "B")
    if not isinstance(ext, dict) or set(ext) != set(keys):
        raise InputError(f"contact.polach_extension {ext!r}: a user set needs exactly the keys {', '.join(keys)}")
    vals = tuple(float(ext[k]) for k in keys)
    if not (
        all(np.isfinite(vals))
        and vals[0] > 0
        and vals[1] > 0
        and 0 < vals[2] < 1.5
        and 0 < vals[3] <= 1
        and vals[4] >= 0
    ):
        raise InputError(f"contact.polach_extension {ext!r}: needs kA, kS > 0, 0 < mu0 < 1.5, 0 < A <= 1, B >= 0")
    return vals


def friction(contact: dict) -> float:
    """The friction coefficient the runs of the config's ``contact`` section use: ``mu``, or μ0 of the Polach
    2005 set when ``polach_extension`` is set (the law's own friction at zero slip velocity)."""
    ext = contact["polach_extension"]
    return float(polach_set(ext)[2] if ext else contact["mu"])


#: a creep law as the compiled loops take it (:func:`contact_law` builds it): model id (MODEL_ID), friction
#: coefficient μ (μ0 of the Polach 2005 set when extended), shear modulus G (Pa), Poisson's ratio ν, FASTSIM
#: grid nx × ny and traction bound (BOUNDS), whether Polach's 2005 extension is on and its set (k_A, k_S, μ0,
#: A, B), and :func:`law_data`'s arrays (Kalker's coefficients, creep-table values and axes)
ContactLaw = namedtuple("ContactLaw", "model mu G nu nx ny bound extended polach kalker values axes")


def contact_law(
    model: str, mu: float, G: float, nu: float, grid: tuple[int, int] = (20, 20), bound: str = "parabolic", polach=None
) -> ContactLaw:
    """The :class:`ContactLaw` of model ``model`` (a name of CREEP_MODELS); ``polach``: the 2005 set
    (k_A, k_S, μ0, A, B) or None (its μ0 is then the law's μ)."""
    extended = polach is not None
    pol = np.asarray(polach if extended else (1.0, 1.0, 0.0, 1.0, 0.0), dtype=float)
    kalker, values, axes = law_data(model)
    return ContactLaw(
        MODEL_ID[model],
        float(pol[2] if extended else mu),
        float(G),
        float(nu),
        int(grid[0]),
        int(grid[1]),
        BOUNDS[bound],
        extended,
        pol,
        kalker,
        values,
        axes,
    )


@njit(cache=True, inline="always")
def creep_kernel(law, a, b, N, mu, xi, eta, phi, V):
    """(Fx, Fy, Mz) of one contact under ``law`` (:class:`ContactLaw`) with friction coefficient ``mu``; for
    the compiled loops, inlined into them (a call here, with the reference counts of the law's arrays it
    brought, cost about a sixth of the rigid right-hand side: BENCHMARKS.md, 2026-12-18)."""
    model, G = law.model, law.G
    if model == TABLE_LAW:
        return table_kernel(a, b, N, mu, G, xi, eta, phi, law.values, law.axes)
    c = kalker_kernel(a, b, law.nu, law.kalker)
    if model == KALKER:
        ab = a * b
        r = np.sqrt(ab)
        return (
            -G * ab * c[0] * xi,
            -G * ab * (c[1] * eta + r * c[2] * phi),
            -G * ab * (-r * c[2] * eta + ab * c[3] * phi),
        )
    if model == POLACH:
        return polach_kernel(
            Patch(a, b, N, mu), Creepage(xi, eta, phi), G, (c[0], c[1], c[2], c[3]), V, law.polach, law.extended
        )
    kred = 1.0
    if model == FASTSIM_MODIFIED:
        kred = spiryagin_factor(a, b, N, mu, G, c[0], xi, eta, phi, 0.54, 0.02, 0.64)
    dummy = law.kalker[0]  # cells are not recorded here: any 2-D view will do (no allocation in the loops)
    return fastsim_kernel(
        Patch(a, b, N, mu),
        Creepage(xi, eta, phi),
        G,
        (c[0], c[1], c[2]),
        FastsimGrid(law.nx, law.ny, law.bound, kred),
        False,
        FastsimCells(dummy, dummy, dummy, dummy, dummy),
    )


@njit(cache=True)
def creep_batch(law, a, b, N, mu, xi, eta, phi, V, out):
    """:func:`creep_kernel` for arrays of contacts (each its own μ and V) into out[:, 0:3]."""
    for i in range(a.size):
        out[i, 0], out[i, 1], out[i, 2] = creep_kernel(law, a[i], b[i], N[i], mu[i], xi[i], eta[i], phi[i], V[i])


@dataclass
class CreepResult:
    """Creep forces (N) and spin moment (N·m) on the wheel; with distributions (FASTSIM only): tractions
    px, py (Pa), local slip sx, sy (–), frictional power density w (N/m²) on the (ny, nx) grid, the cell
    centres x, y (m) and the cell areas dA (m²)."""

    Fx: np.ndarray
    Fy: np.ndarray
    Mz: np.ndarray
    px: np.ndarray | None = None
    py: np.ndarray | None = None
    sx: np.ndarray | None = None
    sy: np.ndarray | None = None
    w: np.ndarray | None = None
    x: np.ndarray | None = None
    y: np.ndarray | None = None
    dA: np.ndarray | None = None

    @property
    def t_gamma_patch(self) -> float:
        """Σ w dA over the patch (N): the frictional work per rolled distance from the distributions."""
        return float(np.sum(self.w * self.dA))


def _checked(name, v, positive=True):
    v = np.atleast_1d(np.asarray(v, dtype=float))
    if not np.all(np.isfinite(v)):
        raise InputError(f"creep forces: {name} holds NaN or infinity")
    if positive and np.any(v <= 0):
        raise InputError(f"creep forces: {name} must be positive, got {v[v <= 0][:3]}")
    return v


LawSettings = namedtuple("LawSettings", "G nu nx ny bound polach_extension")


def law_settings(
    G: float = 82e9,
    nu: float = 0.28,
    nx: int = 20,
    ny: int = 20,
    bound: str = "parabolic",
    polach_extension: str | None = None,
) -> LawSettings:
    """The creep law's settings that :func:`creep_forces` takes as keywords, with their defaults: shear modulus
    G (Pa), Poisson's ratio nu, the FASTSIM grid nx × ny and traction ``bound`` (parabolic | elliptic),
    ``polach_extension`` = 'dry' | 'wet' or a user set {kA, kS, mu0, A, B} for Polach's 2005 law (None: the
    1999 method)."""
    return LawSettings(G, nu, nx, ny, bound, polach_extension)


def creep_forces(model: str, a, b, N, xi, eta, phi, mu=0.3, V=None, distributions: bool = False, **law) -> CreepResult:
    """Creep forces of ``model`` for one or many contacts (arrays broadcast together).

    Parameters: semi-axes a (rolling direction), b (m); normal force N (N); creepages xi, eta (–), spin phi
    (1/m); friction coefficient mu (with the Polach 2005 extension μ0 at zero slip velocity); rolling speed V
    (m/s, only for the Polach 2005 extension); ``law``: the keywords of :func:`law_settings` (G, nu, nx, ny,
    bound, polach_extension). ``distributions=True`` (FASTSIM, one contact) also returns the traction, slip and
    work distributions.
    """
    G, nu, nx, ny, bound, polach_extension = law_settings(**law)
    if model not in MODEL_ID:
        raise InputError(f"creep model '{model}': unknown (known: {', '.join(CREEP_MODELS)})")
    if bound not in BOUNDS:
        raise InputError(f"traction bound '{bound}': unknown (known: {', '.join(BOUNDS)})")
    if not (isinstance(nx, (int, np.integer)) and isinstance(ny, (int, np.integer)) and nx >= 1 and ny >= 1):
        raise InputError(f"FASTSIM grid {nx} x {ny}: needs positive integers")
    if not (np.isfinite(G) and G > 0):
        raise InputError(f"creep forces: G must be positive, got {G!r}")
    if not 0 <= nu <= 0.5:
        raise InputError(f"creep forces: Poisson's ratio must be in [0, 0.5], got {nu!r}")
    check_table_nu(model, nu)
    extended = polach_extension is not None
    if extended:
        if model != "polach":
            raise InputError(f"polach_extension {polach_extension!r}: only for model 'polach'")
        pset = polach_set(polach_extension)  # a published set by name or a user set {kA, kS, mu0, A, B}
        if V is None:
            raise InputError("creep forces: the Polach 2005 extension needs the rolling speed V")
    arrs = np.broadcast_arrays(
        _checked("a", a),
        _checked("b", b),
        _checked("N", N),
        _checked("mu", mu),
        _checked("xi", xi, False),
        _checked("eta", eta, False),
        _checked("phi", phi, False),
        _checked("V", 1.0 if V is None else V, False),
    )
    a_, b_, N_, mu_, xi_, eta_, phi_, V_ = (np.ascontiguousarray(x, dtype=float).ravel() for x in arrs)
    # creep_batch takes each contact's own μ; the law's μ is the first one's
    law = contact_law(model, float(mu_[0]), G, nu, (nx, ny), bound, pset if extended else None)
    out = np.empty((a_.size, 3))
    creep_batch(law, a_, b_, N_, mu_, xi_, eta_, phi_, V_, out)
    shape = arrs[0].shape
    res = CreepResult(out[:, 0].reshape(shape), out[:, 1].reshape(shape), out[:, 2].reshape(shape))
    if distributions:
        if model not in ("fastsim", "fastsim_modified") or a_.size != 1:
            raise InputError("creep forces: distributions are available for FASTSIM models and one contact")
        c = kalker_kernel(a_[0], b_[0], float(nu), TABLE)
        kred = 1.0
        if model == "fastsim_modified":
            kred = spiryagin_factor(a_[0], b_[0], N_[0], mu_[0], float(G), c[0], xi_[0], eta_[0], phi_[0], *SPIRYAGIN)
        grids = FastsimCells(*(np.zeros((ny, nx)) for _ in range(5)))
        fastsim_kernel(
            Patch(a_[0], b_[0], N_[0], mu_[0]),
            Creepage(xi_[0], eta_[0], phi_[0]),
            float(G),
            (c[0], c[1], c[2]),
            FastsimGrid(int(nx), int(ny), BOUNDS[bound], kred),
            True,
            grids,
        )
        dy = 2 * b_[0] / ny
        yc = -b_[0] + (np.arange(ny) + 0.5) * dy
        ay = a_[0] * np.sqrt(np.maximum(1 - (yc / b_[0]) ** 2, 0))
        dx = 2 * ay / nx
        xc = ay[:, None] - (np.arange(nx)[None, :] + 0.5) * dx[:, None]
        res.px, res.py, res.sx, res.sy, res.w = grids
        res.x, res.y = xc, np.repeat(yc[:, None], nx, axis=1)
        res.dA = np.repeat((dx * dy)[:, None], nx, axis=1)
    return res
