"""The rigid bodies of a compiled model: the track look-up, each body's track frame, the suspension's forces
and moments, and the rigid-body accelerations (numba, ``cache=True``, allocation-free). Equations and sign
conventions: ``docs/model.md`` §15.

The scratch ``work`` holds per body [curvature, cant, heading, Yc, cant rate, curvature rate] (6 nb) and
then the forces and moments on each body (NQ nb), set by :func:`track_frames` and summed by the others.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from wpfts.dynamics.layout import B_APPROACH, B_FZ, B_HEIGHT, B_IX, B_IY, B_IZ, B_MASS, B_PITCH, B_R0, B_X, NQ


def work_size(nb: int) -> int:
    """Length of the bodies' scratch ``work`` for nb bodies."""
    return 6 * nb + NQ * nb


@njit(cache=True, inline="always")
def lookup(tab, ds, s, col):
    """Linear interpolation of column ``col`` of a uniform table at s: (value, slope)."""
    u = s / ds
    i = int(np.floor(u))
    n = tab.shape[0]
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    t = u - i
    v0 = tab[i, col]
    v1 = tab[i + 1, col]
    return v0 + t * (v1 - v0), (v1 - v0) / ds


@njit(cache=True, inline="always")
def track_frames(s, bodies, trk, trk_ds, work):
    """Track frame of every body at distance s on the track table ``trk`` (step ``trk_ds``) into
    work[6 b: 6 b + 6] (curvature, cant, heading, Yc, cant rate, curvature rate) and zeroed force slots
    work[6 nb + NQ b: …]."""
    nb = bodies.shape[0]
    fo = 6 * nb
    for b in range(nb):
        sb = s + bodies[b, B_X]
        work[6 * b + 0], work[6 * b + 5] = lookup(trk, trk_ds, sb, 0)
        work[6 * b + 1], work[6 * b + 4] = lookup(trk, trk_ds, sb, 1)
        work[6 * b + 2], _ = lookup(trk, trk_ds, sb, 2)
        work[6 * b + 3], _ = lookup(trk, trk_ds, sb, 3)
        for j in range(NQ):
            work[fo + NQ * b + j] = 0.0


@njit(cache=True, inline="always")
def suspension_forces(x, V, bodies, eli, elf, rof, bump, work, elforce):
    """Forces and moments of the suspension elements (the :class:`~wpfts.dynamics.arrays.VehicleArrays`
    ``elements``, ``element_data``, ``rotational``, ``bump_stops``) on the bodies, added into work's force
    slots; with ``elforce`` of three entries per element, each element's force on its child (x, y, z; parent
    frame) is kept there (an empty array: nothing kept). Arrays, not the named tuple: numba counts a
    reference for every array of a named tuple handed to an inlined function."""
    nb = bodies.shape[0]
    nbq = nb * NQ
    fo = 6 * nb
    keep = elforce.size == 3 * eli.shape[0]
    for e in range(eli.shape[0]):
        P = eli[e, 0]
        C = eli[e, 1]
        kind = eli[e, 2]
        yawonly = eli[e, 3]
        pPx, pPy, pPz = elf[e, 0], elf[e, 1], elf[e, 2]
        pCx, pCy, pCz = elf[e, 3], elf[e, 4], elf[e, 5]
        iP = P * NQ
        iC = C * NQ
        yP, zP, fP, cP, sP = x[iP], x[iP + 1], x[iP + 2], x[iP + 3], x[iP + 4]
        vyP, vzP, wfP, wcP, wsP = x[nbq + iP], x[nbq + iP + 1], x[nbq + iP + 2], x[nbq + iP + 3], x[nbq + iP + 4]
        yC, zC, fC, cC, sC = x[iC], x[iC + 1], x[iC + 2], x[iC + 3], x[iC + 4]
        vyC, vzC, wfC, wcC, wsC = x[nbq + iC], x[nbq + iC + 1], x[nbq + iC + 2], x[nbq + iC + 3], x[nbq + iC + 4]
        rotP = bodies[P, B_PITCH] > 1.5  # a wheelset's rotation about its axle: not a suspension coordinate
        rotC = bodies[C, B_PITCH] > 1.5
        if rotP:
            cP = 0.0
            wcP = 0.0
        if rotC:
            cC = 0.0
            wcC = 0.0
        # attachment displacements u = (y, z) + θ × p (small rotations), and their rates
        if yawonly == 1:
            uPx = -sP * pPy
            vPx = -wsP * pPy
            uCx = -sC * pCy
            vCx = -wsC * pCy
        else:
            uPx = cP * pPz - sP * pPy
            vPx = wcP * pPz - wsP * pPy
            uCx = cC * pCz - sC * pCy
            vCx = wcC * pCz - wsC * pCy
        uPy = yP + sP * pPx - fP * pPz
        uPz = zP + fP * pPy - cP * pPx
        vPy = vyP + wsP * pPx - wfP * pPz
        vPz = vzP + wfP * pPy - wcP * pPx
        uCy = yC + sC * pCx - fC * pCz
        uCz = zC + fC * pCy - cC * pCx
        vCy = vyC + wsC * pCx - wfC * pCz
        vCz = vzC + wfC * pCy - wcC * pCx
        # the child's track frame seen from the parent's: lateral offset, yaw and roll (cant) differences
        dsCP = bodies[C, B_X] - bodies[P, B_X]
        kP, thP, YP = work[6 * P], work[6 * P + 2], work[6 * P + 3]
        kC, thC, YC = work[6 * C], work[6 * C + 2], work[6 * C + 3]
        Dy = YC - YP - thP * dsCP
        Dth = thC - thP
        Dph = work[6 * C + 1] - work[6 * P + 1]
        Dyd = V * (thC - thP - kP * dsCP)
        Dthd = V * (kC - kP)
        Dphd = V * (work[6 * C + 4] - work[6 * P + 4])
        qz = pCz - bodies[C, B_HEIGHT]  # attachment height relative to the child's frame origin (rail level)
        dX = uCx - Dth * pCy - uPx
        dY = uCy + Dy + Dth * pCx - Dph * qz - uPy
        dZ = uCz + Dph * pCy - uPz
        dXd = vCx - Dthd * pCy - vPx
        dYd = vCy + Dyd + Dthd * pCx - Dphd * qz - vPy
        dZd = vCz + Dphd * pCy - vPz
        if kind == 0:
            Fx = -elf[e, 6] * dX - elf[e, 9] * dXd + elf[e, 12]
            Fy = -elf[e, 7] * dY - elf[e, 10] * dYd + elf[e, 13]
            Fz = -elf[e, 8] * dZ - elf[e, 11] * dZd + elf[e, 14]
        else:  # lateral bump stop: force table beyond the clearance, symmetric
            ad = abs(dY)
            f = 0.0
            nbt = bump.shape[0]
            if ad > bump[0, 0]:
                if ad >= bump[nbt - 1, 0]:
                    f = bump[nbt - 1, 1] + (ad - bump[nbt - 1, 0]) * (bump[nbt - 1, 1] - bump[nbt - 2, 1]) / (
                        bump[nbt - 1, 0] - bump[nbt - 2, 0]
                    )
                else:
                    for k in range(nbt - 1):
                        if ad < bump[k + 1, 0]:
                            f = bump[k, 1] + (ad - bump[k, 0]) * (bump[k + 1, 1] - bump[k, 1]) / (
                                bump[k + 1, 0] - bump[k, 0]
                            )
                            break
            Fx = 0.0
            Fz = 0.0
            Fy = -f if dY > 0 else f
        if keep:
            elforce[3 * e] = Fx
            elforce[3 * e + 1] = Fy
            elforce[3 * e + 2] = Fz
        # forces and moments (displaced attachment points, so preloads give the gravitational stiffness)
        rx = pCx + (cC * pCz - sC * pCy)
        ry = pCy + (sC * pCx - fC * pCz)
        rz = pCz + (fC * pCy - cC * pCx)
        o = fo + iC
        work[o] += Fy
        work[o + 1] += Fz
        work[o + 2] += ry * Fz - rz * Fy
        if not rotC:
            work[o + 3] += rz * Fx - rx * Fz
        work[o + 4] += rx * Fy - ry * Fx
        rx = pPx + (cP * pPz - sP * pPy)
        ry = pPy + (sP * pPx - fP * pPz)
        rz = pPz + (fP * pPy - cP * pPx)
        o = fo + iP
        work[o] -= Fy
        work[o + 1] -= Fz
        work[o + 2] -= ry * Fz - rz * Fy
        if not rotP:
            work[o + 3] -= rz * Fx - rx * Fz
        work[o + 4] -= rx * Fy - ry * Fx
    # rotational elements (anti-roll bar, secondary yaw stiffness)
    for e in range(rof.shape[0]):
        P = int(rof[e, 0])
        C = int(rof[e, 1])
        iP = P * NQ
        iC = C * NQ
        Dth = work[6 * C + 2] - work[6 * P + 2]
        Dph = work[6 * C + 1] - work[6 * P + 1]
        Dthd = V * (work[6 * C] - work[6 * P])
        Dphd = V * (work[6 * C + 4] - work[6 * P + 4])
        Mx = -rof[e, 2] * (x[iC + 2] + Dph - x[iP + 2]) - rof[e, 4] * (x[nbq + iC + 2] + Dphd - x[nbq + iP + 2])
        Mz = -rof[e, 3] * (x[iC + 4] + Dth - x[iP + 4]) - rof[e, 5] * (x[nbq + iC + 4] + Dthd - x[nbq + iP + 4])
        work[fo + iC + 2] += Mx
        work[fo + iC + 4] += Mz
        work[fo + iP + 2] -= Mx
        work[fo + iP + 4] -= Mz


@njit(cache=True, inline="always")
def accelerations(x, dx, V, acc, g, bodies, work):
    """Rigid-body accelerations from the forces in work (gravity, centripetal and track-frame terms); a
    rotor's pitch slot (β) takes its axle torque less the nominal rotation's own acceleration (acc / r0)."""
    nb = bodies.shape[0]
    nbq = nb * NQ
    fo = 6 * nb
    for b in range(nb):
        m = bodies[b, B_MASS]
        kap = work[6 * b]
        pht = work[6 * b + 1]
        ac = V * V * kap
        ib = b * NQ
        o = fo + ib
        Fy = work[o] + m * (g * np.sin(pht) - ac * np.cos(pht))
        Fz = work[o + 1] + m * (g * np.cos(pht) + ac * np.sin(pht)) + bodies[b, B_FZ]
        Mz = work[o + 4] - bodies[b, B_IZ] * (V * V * work[6 * b + 5] + acc * kap)
        for j in range(NQ):
            dx[ib + j] = x[nbq + ib + j]
        dx[nbq + ib] = Fy / m
        dx[nbq + ib + 1] = Fz / m
        dx[nbq + ib + 2] = work[o + 2] / bodies[b, B_IX]
        if bodies[b, B_PITCH] > 1.5:  # rotor: Ω̇ = torque / Iy and Ω = V/r0 + β̇
            dx[nbq + ib + 3] = work[o + 3] / bodies[b, B_IY] - acc / bodies[b, B_R0]
        elif bodies[b, B_PITCH] > 0.5:
            dx[nbq + ib + 3] = work[o + 3] / bodies[b, B_IY]
        else:
            dx[ib + 3] = 0.0
            dx[nbq + ib + 3] = 0.0
        dx[nbq + ib + 4] = Mz / bodies[b, B_IZ]


@njit(cache=True, inline="always")
def wheelset_on_rails(x, b, s, V, bodies, trk, trk_ds, work):
    """The rigid wheelset (body b) relative to the rails at distance s: lateral displacement and rate, height
    and roll and their rates, and the yaw rate in the track frame (arrays, not named tuples: this runs per
    wheelset inside the contact loop)."""
    nbq = bodies.shape[0] * NQ
    ib = b * NQ
    sb = s + bodies[b, B_X]
    yi, dyi = lookup(trk, trk_ds, sb, 4)
    zi, dzi = lookup(trk, trk_ds, sb, 5)
    ri, dri = lookup(trk, trk_ds, sb, 6)
    yrel = x[ib] - yi
    yreld = x[nbq + ib] - V * dyi
    Dz = x[ib + 1] + bodies[b, B_APPROACH] - zi  # wheelset height and roll relative to the rails
    Dzd = x[nbq + ib + 1] - V * dzi
    Dp = x[ib + 2] - ri
    Dpd = x[nbq + ib + 2] - V * dri
    psit = x[nbq + ib + 4] + V * work[6 * b]
    return yrel, yreld, Dz, Dzd, Dp, Dpd, psit
