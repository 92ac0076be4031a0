"""One contact patch of a compiled model: where the wheelset is in the contact table, the patch's
geometry there, its normal force (Hertz with Hunt–Crossley damping) and semi-axes, its forces in the track
frame, and what is recorded of it. The creep forces themselves are the configured law's
(:func:`wpfts.contact.creep.creep_kernel`), called by the model's contact loop.
Equations: ``docs/model.md`` §15 (forces on the wheel, Y right, Z down; ``sg`` = +1 right wheel, −1 left).

The helpers are inlined into the models' right-hand sides, which the integrator compiles without
reference counting (:mod:`wpfts.dynamics.rk4`), and so is the creep law
(:func:`wpfts.contact.creep.creep_kernel`, inlined with its tabulated law): the per-patch work has no
function call but those into libm (BENCHMARKS.md).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from wpfts.dynamics.layout import (
    CT_A1,
    CT_ARM,
    CT_B1,
    CT_COS,
    CT_GAP,
    CT_KH,
    CT_PRESENT,
    CT_R,
    CT_SIN,
    F_ETA,
    F_FX,
    F_FY,
    F_MZ,
    F_N,
    F_SPIN,
    F_XI,
)


@njit(cache=True, inline="always")
def table_row(yrel, y0, dy, ny):
    """(i, tt): the row of a contact table (ny rows from y0, step dy) below the lateral displacement
    ``yrel`` and the fraction towards the next one; i = −1 where ``yrel`` is outside the table."""
    u = (yrel - y0) / dy
    i = int(np.floor(u))
    if i < 0 or i > ny - 2:
        return -1, 0.0
    return i, u - i


@njit(cache=True, inline="always")
def table_value(ctab, i, tt, side, slot, col):
    """Column ``col`` of a patch slot, linearly interpolated between table rows i and i + 1 (fraction tt)."""
    return ctab[i, side, slot, col] + tt * (ctab[i + 1, side, slot, col] - ctab[i, side, slot, col])


@njit(cache=True, inline="always")
def slot_present(ctab, i, side, slot):
    """Whether the patch slot exists at both table rows around the wheelset's position."""
    return ctab[i, side, slot, CT_PRESENT] >= 0.5 and ctab[i + 1, side, slot, CT_PRESENT] >= 0.5


@njit(cache=True, inline="always")
def patch_geometry(ctab, i, tt, side, slot, ct_dy):
    """A patch slot's rigid gap and its slope along y, lateral arm, rolling radius and the unit contact-angle
    cosine and sine, interpolated in the table."""
    gap = table_value(ctab, i, tt, side, slot, CT_GAP)
    gaps = (ctab[i + 1, side, slot, CT_GAP] - ctab[i, side, slot, CT_GAP]) / ct_dy
    arm = table_value(ctab, i, tt, side, slot, CT_ARM)
    r = table_value(ctab, i, tt, side, slot, CT_R)
    cg = table_value(ctab, i, tt, side, slot, CT_COS)
    sn = table_value(ctab, i, tt, side, slot, CT_SIN)
    nn = np.sqrt(cg * cg + sn * sn)
    return gap, gaps, arm, r, cg / nn, sn / nn


@njit(cache=True, inline="always")
def normal_force(ctab, damping, at, delta, deltad):
    """Normal force of a patch at table position ``at`` = (i, tt, side, slot) with penetration ``delta``
    (> 0) and its rate: K_H δ^1.5 (1 + α δ̇) (may be ≤ 0 when the patch separates fast). δ^1.5 as δ√δ:
    a square root is one instruction, ``pow`` a library call (the two differ in the last bit)."""
    i, tt, side, slot = at
    KH = table_value(ctab, i, tt, side, slot, CT_KH)
    return KH * (delta * np.sqrt(delta)) * (1.0 + damping * deltad)


@njit(cache=True, inline="always")
def semi_axes(ctab, at, N):
    """Hertz semi-axes (a along the rolling direction, b) of a patch carrying N at table position ``at``
    (N^(1/3) by ``cbrt``, cheaper than ``pow``)."""
    i, tt, side, slot = at
    c3 = np.cbrt(N)
    return c3 * table_value(ctab, i, tt, side, slot, CT_A1), c3 * table_value(ctab, i, tt, side, slot, CT_B1)


@njit(cache=True, inline="always")
def track_frame_force(Fc, N, sg, cg, sn):
    """A patch's lateral (contact-plane) creep force Fc and normal force N as its lateral and vertical force on
    the wheel in the track frame (Fy, Fz)."""
    return Fc * cg - sg * N * sn, -sg * Fc * sn - N * cg


@njit(cache=True, inline="always")
def apply_to_wheelset(work, o, forces, sg, arm, r, cg):
    """Add a patch's forces (Fx, Fy, Fz, Mc) to the rigid wheelset's force slots work[o: o + NQ]: lateral,
    vertical, roll and yaw (the axle torque is the model's: it depends on how the model spins the wheel)."""
    Fx, Fy, Fz, Mc = forces
    work[o] += Fy
    work[o + 1] += Fz
    work[o + 2] += sg * arm * Fz - r * Fy
    work[o + 4] += -sg * arm * Fx + Mc * cg


@njit(cache=True, inline="always")
def record_creep(rec, q, N, forces, creepages):
    """The fields both models record of a patch from rec[q]: N, Fx, Fy (contact plane), Mz, ξ, η, spin."""
    Fx, Fc, Mc = forces
    xi, eta, spin = creepages
    rec[q + F_N] = N
    rec[q + F_FX] = Fx
    rec[q + F_FY] = Fc
    rec[q + F_MZ] = Mc
    rec[q + F_XI] = xi
    rec[q + F_ETA] = eta
    rec[q + F_SPIN] = spin
